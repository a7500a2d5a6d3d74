# tools/accuracy/sin_histogram.gp — renders the CSV of `accuracy --histogram FILE` as a PNG:
# the distribution of the ULP error of double math::sin (rotkit) and std::sin (glibc) over the
# same inputs, in bins of 0.01 ULP, counts on a log scale.
#   gnuplot -e "in='sin_hist.csv'; out='docs/img/sin_double_ulp_histogram.png'; n='7000000'" \
#           tools/accuracy/sin_histogram.gp
# (tools/accuracy/histogram.sh runs the measurement and this script.) Needs gnuplot with the
# pngcairo terminal (Debian: gnuplot-nox); a documentation tool, not a build dependency.
if (!exists("in")) in = 'sin_hist.csv'
if (!exists("out")) out = 'sin_double_ulp_histogram.png'
if (!exists("n")) n = ''
set terminal pngcairo size 1000,560 font ",11"
set output out
set datafile separator ","
set key top right
set logscale y
set yrange [0.8:*]
set xrange [0:0.8]
set xtics 0.05
set grid ytics xtics lc rgb "#dddddd"
set xlabel "error of double sin against MPFR (ULP), bins of 0.01 ULP"
set ylabel "inputs per bin (log scale)"
set title sprintf("double sin: distribution of the ULP error, %s inputs (tools/accuracy, seed 20240601)", n)
set arrow from 0.5, graph 0 to 0.5, graph 1 nohead dt 2 lc rgb "#888888"
set label "0.5 ULP: correctly rounded to the left" at 0.505, graph 0.80 tc rgb "#555555"
set boxwidth 0.01 absolute
set style fill transparent solid 0.45 border
# boxes, not steps: on a log scale an empty bin (count 0) is simply not drawn
plot in every ::1 using (($1 + $2) / 2):($3 > 0 ? $3 : 1/0) with boxes lc rgb "#1f77b4" title "rotkit math::sin", \
     in every ::1 using (($1 + $2) / 2):($4 > 0 ? $4 : 1/0) with boxes fs empty border rgb "#d62728" lc rgb "#d62728" lw 1.5 \
        title "glibc std::sin"
