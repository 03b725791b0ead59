# The class-wide mistake report (grade-all --report): the most common diagnosed mistakes.
# Variables: datafile (rows: label <TAB> submissions), n (rows), students.
set datafile separator "\t"
set style fill solid 0.85 border rgb "#444444"
set boxwidth 0.7
set yrange [-0.6:n - 0.4]
set xrange [0:students]
xstep = students <= 10 ? 1 : ceil(students / 10.0)
set xtics xstep
set xlabel sprintf("submissions (of %d) whose failed tests show the mistake", students)
set ytics nomirror font ",10" noenhanced
set xtics nomirror format "%.0f"
set grid xtics lc rgb "#dddddd"
set border 3
set title "Most common mistakes, diagnosed from the tests' numbers"
set lmargin 40
plot datafile using ($2 * 0.5):($0):($2 * 0.5):(0.35):yticlabels(1) with boxxyerror \
     lc rgb "#4477aa" notitle, \
     datafile using ($2):($0):(sprintf(" %d", $2)) with labels left notitle
