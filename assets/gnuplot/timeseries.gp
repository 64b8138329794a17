# timeseries.gp: one period of `bacillaria run --out DIR`, from DIR/timeseries.csv.
#   gnuplot -e "dir='DIR'; out='DIR/timeseries.png'" assets/gnuplot/timeseries.gp
# Panels: body-frame velocity U'(t) with its rotation-suppressed part U1'(t),
# rotation rate Omega(t) with the mean shear <gamma_dot>(t), power P(t), and
# the centre-of-mass path in the lab frame. Restyle freely.
if (!exists("dir")) dir = "."
if (!exists("out")) out = dir."/timeseries.png"
set terminal pngcairo size 1200,900 font "DejaVu Sans,11"
set output out
set datafile separator ","
set key autotitle columnhead
f = dir."/timeseries.csv"
set multiplot layout 2,2 title "bacillaria run: one period (".dir.")"
set grid
set xlabel "t / T"
set ylabel "velocity (L_c / T)"
set key top right
plot f using 1:2 with lines lw 2 title "U'_x", \
     f using 1:3 with lines lw 2 title "U'_z", \
     f using 1:8 with lines dt 2 lw 2 title "U1'_x", \
     f using 1:9 with lines dt 2 lw 2 title "U1'_z"
set ylabel "rate (1 / T)"
plot f using 1:4 with lines lw 2 title "{/Symbol W}", \
     f using 1:12 with lines lw 2 title "<d{/Symbol g}/dt>"
set ylabel "P (mu L_c^3 / T^2)"
plot f using 1:13 with lines lw 2 title "P"
set xlabel "com_x (L_c)"
set ylabel "com_z (L_c)"
set size ratio -1
set format x "%.1f"
set xtics 0.2
set format y "%.1f"
plot f using 6:7 with lines lw 2 lc rgb "red" title "centre of mass, lab frame"
unset multiplot
