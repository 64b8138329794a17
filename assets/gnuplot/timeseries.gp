# timeseries.gp: one period of the free colony, `bacillaria run --out DIR`,
# from DIR/timeseries.csv (an anchored run's, `run --wall`, is drawn by
# timeseries_wall.gp; given one, this script says so and stops).
#   gnuplot -e "dir='DIR'; out='DIR/timeseries.png'" assets/gnuplot/timeseries.gp
# Columns read by name (columns.gp checks them first): t (T), U'_x, U'_z,
# U1'_x, U1'_z (L_c/T), Omega, gamma_dot (1/T), P (mu L_c^3/T^2), com_x,
# com_z (L_c). Panels: (a) body-frame velocity U'(t) with its
# rotation-suppressed part U1'(t), (b) rotation rate Omega(t) with the mean
# shear <gamma_dot>(t), (c) power P(t), (d) the centre-of-mass path in the
# lab frame. The keys sit under their panels, off the curves. Restyle freely.
if (!exists("dir")) dir = "."
if (!exists("out")) out = dir."/timeseries.png"
gpdir = "."
do for [i = strlen(ARG0):1:-1] { if (ARG0[i:i] eq "/") { gpdir = ARG0[1:i-1]; break } }
f = dir."/timeseries.csv"
call gpdir."/columns.gp" "timeseries.gp" f "t U'_x U'_z U1'_x U1'_z Omega gamma_dot P com_x com_z" \
     "an anchored run's (run --wall) is drawn by assets/gnuplot/timeseries_wall.gp"
set terminal pngcairo size 1200,900 font "DejaVu Sans,11"
set output out
set datafile separator ","
set datafile columnheaders
set multiplot layout 2,2 title "bacillaria run: one period of the free colony (".dir.")" font ",13"
set grid
set xlabel "t / T"
set xrange [0:1]
set key below horizontal samplen 3 width 1
set bmargin 5.5
set title "(a) velocity in the body frame (dashed: U1', rotation suppressed)"
set ylabel "velocity (L_c/T)"
plot f using (column("t")):(column("U'_x")) with lines lw 2 title "U'_x", \
     f using (column("t")):(column("U'_z")) with lines lw 2 title "U'_z", \
     f using (column("t")):(column("U1'_x")) with lines dt 2 lw 2 title "U1'_x", \
     f using (column("t")):(column("U1'_z")) with lines dt 2 lw 2 title "U1'_z"
set title "(b) rotation rate and mean shear"
set ylabel "{/Symbol W} and <d{/Symbol g}/dt> (1/T)"
plot f using (column("t")):(column("Omega")) with lines lw 2 title "{/Symbol W}", \
     f using (column("t")):(column("gamma_dot")) with lines lw 2 title "<d{/Symbol g}/dt>"
unset key
unset bmargin
set title "(c) power the rods spend to slide"
set ylabel "P (mu L_c^3/T^2)"
plot f using (column("t")):(column("P")) with lines lw 2
set title "(d) centre of mass over the period, lab frame"
set xlabel "com_x (L_c)"
set ylabel "com_z (L_c)"
set autoscale x
set size ratio -1
set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05
set xtics 0.2
set ytics 0.2
set format x "%.1f"
set format y "%.1f"
plot f using (column("com_x")):(column("com_z")) with lines lw 2 lc rgb "red"
unset multiplot
