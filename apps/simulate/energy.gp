# The energies of a `./workbook simulate` run over time: kinetic T, springs' V, gravity's V_g
# (zero where the mesh started) and the total, in the style of plots/07_cloth_energy.gp.
# Variables: datadir, build, name, method, parameters.
set title sprintf("Energy of %s (%s)\n%s\n%s", name, build, method, parameters) noenhanced
set xlabel "time t (s)"
set ylabel "energy (J)"
set grid lc rgb '#dddddd'
set key outside right top box
set yzeroaxis
plot datadir.'energy.dat' u 1:2 w l lw 2 lc rgb '#2ca02c' t "T (kinetic)", \
     '' u 1:3 w l lw 2 lc rgb '#9467bd' t "V (springs)", \
     '' u 1:4 w l lw 2 lc rgb '#8c564b' t "V_g (gravity)", \
     '' u 1:5 w l lw 3 lc rgb '#000000' t "T + V + V_g"
