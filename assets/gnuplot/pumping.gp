# pumping.gp: what the colony anchored above a no-slip wall pumps (docs/model.md
# section 10), from two `bacillaria sweep --wall` folders (scripts/
# make-pumping-figure): DIR/nlambda/sweep.csv over N_lambda, the second
# harmonic's amplitude c2 and phase p2; DIR/gap/sweep.csv over the gap.
#   gnuplot -e "dir='screenshots/pumping'; out='screenshots/pumping.png'" assets/gnuplot/pumping.gp
# Columns of sweep.csv (--wall), read by name (columns.gp checks them
# first): nlambda, wall_gap (h), Q_mean (L_c^3/T), epsilon (1), c2, p2
# (degrees). The keys sit under the panels, off the curves.
if (!exists("dir")) dir = "screenshots/pumping"
if (!exists("out")) out = dir.".png"
gpdir = "."
do for [i = strlen(ARG0):1:-1] { if (ARG0[i:i] eq "/") { gpdir = ARG0[1:i-1]; break } }
f = dir."/nlambda/sweep.csv"
g = dir."/gap/sweep.csv"
call gpdir."/columns.gp" "pumping.gp" f "nlambda Q_mean epsilon c2 p2" \
     "make it with scripts/make-pumping-figure (sweep --wall with --harmonic-amplitude)"
call gpdir."/columns.gp" "pumping.gp" g "wall_gap Q_mean epsilon" \
     "make it with scripts/make-pumping-figure (sweep --wall)"
set datafile separator ","
set datafile columnheaders
set terminal pngcairo size 1500,620 font "DejaVu Sans,13" noenhanced
set output out
set multiplot layout 1,3 title "The anchored colony's net pumping: N = 16, L_r/h = 8.7, alpha = 0.6, waveform 1:1:0 + c2 sin(4 pi s + p2), standard quality"
set grid lc rgb "#dddddd"
set border lw 1.2
set key below horizontal maxcols 2 box spacing 1.2 samplen 3
set bmargin 7
set xtics 0.5
sel(c, p, v) = (column("c2") == c && column("p2") == p) ? v : NaN

set title "(a) net pumping, gap 0"
set xlabel "N_lambda"
set ylabel "Q_mean (L_c^3/T)"
set xzeroaxis lt -1 lw 1
plot f using (column("nlambda")):(sel(0.3, 0, column("Q_mean"))) with linespoints lw 2 pt 7 ps 0.8 lc rgb "#d62728" title "c2 0.3, p2 0", \
     f using (column("nlambda")):(sel(0.15, 0, column("Q_mean"))) with linespoints lw 2 pt 7 ps 0.8 lc rgb "#ff9896" title "c2 0.15, p2 0", \
     f using (column("nlambda")):(sel(0.3, 90, column("Q_mean"))) with linespoints lw 2 pt 5 ps 0.8 lc rgb "#1f77b4" title "c2 0.3, p2 90", \
     f using (column("nlambda")):(sel(0.15, 90, column("Q_mean"))) with linespoints lw 2 pt 5 ps 0.8 lc rgb "#aec7e8" title "c2 0.15, p2 90"

set title "(b) efficiency mu Q_mean^2/(P_swim L_c^3), gap 0"
set ylabel "epsilon (x 1e-4)"
plot f using (column("nlambda")):(sel(0.3, 0, 1e4 * column("epsilon"))) with linespoints lw 2 pt 7 ps 0.8 lc rgb "#d62728" title "c2 0.3, p2 0", \
     f using (column("nlambda")):(sel(0.15, 0, 1e4 * column("epsilon"))) with linespoints lw 2 pt 7 ps 0.8 lc rgb "#ff9896" title "c2 0.15, p2 0", \
     f using (column("nlambda")):(sel(0.3, 90, 1e4 * column("epsilon"))) with linespoints lw 2 pt 5 ps 0.8 lc rgb "#1f77b4" title "c2 0.3, p2 90", \
     f using (column("nlambda")):(sel(0.15, 90, 1e4 * column("epsilon"))) with linespoints lw 2 pt 5 ps 0.8 lc rgb "#aec7e8" title "c2 0.15, p2 90"

set title "(c) the gap: N_lambda 0.2, c2 0.3, p2 0"
set xlabel "gap between rod 1 and the wall (h)"
set xtics 1
set ylabel "Q_mean (L_c^3/T)"
set y2label "epsilon"
set ytics nomirror
set y2tics
plot g using (column("wall_gap")):(column("Q_mean")) with linespoints lw 2 pt 7 lc rgb "#d62728" axes x1y1 title "Q_mean (left axis)", \
     g using (column("wall_gap")):(column("epsilon")) with linespoints lw 2 pt 5 lc rgb "#2ca02c" axes x1y2 title "epsilon (right axis)"
unset multiplot
