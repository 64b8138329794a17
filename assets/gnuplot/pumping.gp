# pumping.gp: what the colony anchored above a no-slip wall pumps (docs/model.md
# section 10), from two `bacillaria sweep --wall` folders (scripts/
# make-pumping-figure): DIR/nlambda/sweep.csv over N_lambda, the second
# harmonic's amplitude c2 and phase p2; DIR/gap/sweep.csv over the gap.
#   gnuplot -e "dir='screenshots/pumping'; out='screenshots/pumping.png'" assets/gnuplot/pumping.gp
# Columns of sweep.csv (--wall): 5 nlambda, 6 wall_gap, 7 Q_mean,
# 8 Q_amplitude, 9 P_swim, 10 epsilon, 19 c2, 20 p2.
set datafile separator ","
set terminal pngcairo size 1500,520 font "DejaVu Sans,13" noenhanced
set output out
set multiplot layout 1,3 title "The anchored colony's net pumping: N = 16, L_r/h = 8.7, alpha = 0.6, waveform 1:1:0 + c2 sin(4 pi s + p2), standard quality"
set grid lc rgb "#dddddd"
set border lw 1.2
set key top right box opaque spacing 1.2
set xtics 0.5
sel(c, p, v) = ($19 == c && $20 == p) ? v : 1/0
f = dir."/nlambda/sweep.csv"

set title "(a) net pumping, gap 0"
set xlabel "N_lambda"
set ylabel "Q_mean (L_c^3/T)"
set xzeroaxis lt -1 lw 1
plot f using 5:(sel(0.3, 0, $7)) skip 1 with linespoints lw 2 pt 7 ps 0.8 lc rgb "#d62728" title "c2 0.3, p2 0", \
     f using 5:(sel(0.15, 0, $7)) skip 1 with linespoints lw 2 pt 7 ps 0.8 lc rgb "#ff9896" title "c2 0.15, p2 0", \
     f using 5:(sel(0.3, 90, $7)) skip 1 with linespoints lw 2 pt 5 ps 0.8 lc rgb "#1f77b4" title "c2 0.3, p2 90", \
     f using 5:(sel(0.15, 90, $7)) skip 1 with linespoints lw 2 pt 5 ps 0.8 lc rgb "#aec7e8" title "c2 0.15, p2 90"

set title "(b) pumping efficiency, gap 0"
set ylabel "epsilon = mu Q_mean^2 / (P L_c^3)  (x 1e-4)"
plot f using 5:(sel(0.3, 0, 1e4 * $10)) skip 1 with linespoints lw 2 pt 7 ps 0.8 lc rgb "#d62728" title "c2 0.3, p2 0", \
     f using 5:(sel(0.15, 0, 1e4 * $10)) skip 1 with linespoints lw 2 pt 7 ps 0.8 lc rgb "#ff9896" title "c2 0.15, p2 0", \
     f using 5:(sel(0.3, 90, 1e4 * $10)) skip 1 with linespoints lw 2 pt 5 ps 0.8 lc rgb "#1f77b4" title "c2 0.3, p2 90", \
     f using 5:(sel(0.15, 90, 1e4 * $10)) skip 1 with linespoints lw 2 pt 5 ps 0.8 lc rgb "#aec7e8" title "c2 0.15, p2 90"

set title "(c) the gap: N_lambda 0.2, c2 0.3, p2 0"
set xlabel "gap between rod 1 and the wall (h)"
set xtics 1
set ylabel "Q_mean (L_c^3/T)"
set y2label "epsilon"
set ytics nomirror
set y2tics
set key bottom right
g = dir."/gap/sweep.csv"
plot g using 6:7 skip 1 with linespoints lw 2 pt 7 lc rgb "#d62728" axes x1y1 title "Q_mean", \
     g using 6:10 skip 1 with linespoints lw 2 pt 5 lc rgb "#2ca02c" axes x1y2 title "epsilon"
unset multiplot
