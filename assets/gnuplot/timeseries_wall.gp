# timeseries_wall.gp: one period of the colony anchored above a wall,
# `bacillaria run --wall --out DIR`, from DIR/timeseries.csv (a free
# colony's is drawn by timeseries.gp; given one, this script says so and
# stops).
#   gnuplot -e "dir='DIR'; out='DIR/timeseries.png'" assets/gnuplot/timeseries_wall.gp
# Columns read by name (columns.gp checks them first): t (T), Q (the flux
# through any plane x = X, L_c^3/T), P (mu L_c^3/T^2), F_anchor_x,
# F_anchor_z (the force the anchor holds, mu L_c^2/T), T_anchor (its torque
# about the wall under rod 1, mu L_c^3/T). Panels: (a) Q(t) and its mean
# over the samples (the summary's Q_mean), (b) P(t), (c) the anchor force,
# its components and magnitude, (d) the anchor torque. The keys sit under
# their panels, off the curves. Restyle freely.
if (!exists("dir")) dir = "."
if (!exists("out")) out = dir."/timeseries.png"
gpdir = "."
do for [i = strlen(ARG0):1:-1] { if (ARG0[i:i] eq "/") { gpdir = ARG0[1:i-1]; break } }
f = dir."/timeseries.csv"
call gpdir."/columns.gp" "timeseries_wall.gp" f "t Q P F_anchor_x F_anchor_z T_anchor" \
     "a free colony's (run without --wall) is drawn by assets/gnuplot/timeseries.gp"
set datafile separator ","
set datafile columnheaders
stats f using (column("Q")) nooutput
qmean = STATS_mean
# a mean at round-off of the flux amplitude (the sine: zero by its mirror
# symmetry) is said to be so, not printed as a number
qamp = STATS_max > -STATS_min ? STATS_max : -STATS_min
qtext = abs(qmean) < 1e-9 * qamp ? sprintf("mean 0 to round-off (%.1e)", qmean) : \
        sprintf("mean %.4g L_c^3/T", qmean)
set terminal pngcairo size 1200,900 font "DejaVu Sans,11"
set output out
set multiplot layout 2,2 title "bacillaria run --wall: one period of the anchored colony (".dir.")" font ",13"
set grid
set xlabel "t / T"
set xrange [0:1]
set title "(a) flux through a plane x = X across the wall, ".qtext
set ylabel "Q (L_c^3/T)"
set key below horizontal samplen 3 width 1
set bmargin 5.5
plot f using (column("t")):(column("Q")) with lines lw 2 lc rgb "#1f77b4" title "Q(t)", \
     qmean with lines lw 2 dt 2 lc rgb "#d62728" title "<Q> = Q_{mean}", \
     0 with lines lw 1 lc rgb "black" notitle
set title "(b) power the rods spend to slide"
set ylabel "P (mu L_c^3/T^2)"
unset key
plot f using (column("t")):(column("P")) with lines lw 2 lc rgb "#9467bd"
set title "(c) force the anchor holds (x along the wall, z normal to it)"
set ylabel "F_{anchor} (mu L_c^2/T)"
set key below horizontal samplen 3 width 1
plot f using (column("t")):(column("F_anchor_x")) with lines lw 2 lc rgb "#1f77b4" title "F_x", \
     f using (column("t")):(column("F_anchor_z")) with lines lw 2 lc rgb "#2ca02c" title "F_z", \
     f using (column("t")):(sqrt(column("F_anchor_x")**2 + column("F_anchor_z")**2)) \
       with lines lw 2 dt 2 lc rgb "black" title "|F|", \
     0 with lines lw 1 lc rgb "black" notitle
set title "(d) torque the anchor holds, about the wall under rod 1"
set ylabel "T_{anchor} (mu L_c^3/T)"
unset key
plot f using (column("t")):(column("T_anchor")) with lines lw 2 lc rgb "#d62728", \
     0 with lines lw 1 lc rgb "black"
unset multiplot
