# The frames of `./workbook simulate`: the springs (blue) and the pinned vertices (red) of every
# frame, on the same axes (the whole run's box), in the style of plots/07_hanging_cloth.gp.
# Variables: datadir, build, frames, outprefix, fps, name, method, parameters, xlo ... zhi, tic.
set view 66, 58, 1.2, 1.0
set view equal xyz
set xrange [xlo:xhi]; set yrange [ylo:yhi]; set zrange [zlo:zhi]
set xyplane at zlo
set xlabel "x"; set ylabel "y"; set zlabel "z" offset 1,0
set xtics tic offset 0,-0.3; set ytics tic; set ztics tic
unset key
do for [f = 0:frames - 1] {
  set output sprintf('%s%04d.png', outprefix, f)
  set title sprintf("%s   t = %.2f s (%s)\n%s\n%s", name, f * 1.0 / fps, build, method, parameters) noenhanced
  splot datadir.'springs.dat' index f u 1:2:3:4:5:6 w vectors nohead lw 1 lc rgb '#1f77b4', \
        datadir.'pins.dat' index f u 1:2:3 w p pt 7 ps 1.8 lc rgb '#d62728'
}
