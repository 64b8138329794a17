# turning.gp: the centre-of-mass path over many periods for several
# waveforms (docs/model.md section 9), from `bacillaria run --waveform W
# --periods P --out DIR` (DIR/path.csv: t, com_x, com_z, theta).
#   gnuplot -e "dir='screenshots/turning'; out='screenshots/turning.png'" assets/gnuplot/turning.gp
# Odd harmonics keep the half-period symmetry and swim straight; an even
# harmonic turns the colony by dtheta a period, onto a circle.
set datafile separator ","
set terminal pngcairo size 1000,900 font "DejaVu Sans,13" noenhanced
set output out
set title "Centre-of-mass path over 16 periods, by waveform\nN = 16, L_r/h = 8.7, N_lambda = 0.2, alpha = 0.6, standard quality"
set xlabel "x / L_c (lab frame)"
set ylabel "z / L_c (lab frame)"
set size ratio -1
set grid lc rgb "#dddddd"
set key inside right bottom box opaque spacing 1.3
set xrange [-6:10]
set yrange [-8:4]
set border lw 1.2
plot dir."/1_1_0/path.csv" using 2:3 with lines lw 2.5 lc rgb "#1f77b4" \
       title "1:1:0 (sine): straight, dtheta 0", \
     dir."/1_1_0-3_0.3_40/path.csv" using 2:3 with lines lw 2.5 lc rgb "#2ca02c" \
       title "1:1:0,3:0.3:40: straight, dtheta 0", \
     dir."/1_1_0-2_0.3_45/path.csv" using 2:3 with lines lw 2.5 lc rgb "#d62728" \
       title "1:1:0,2:0.3:45: dtheta 0.432, R 1.64 L_c", \
     dir."/1_1_0-2_0.3_-45/path.csv" using 2:3 with lines lw 2.5 dt 2 lc rgb "#9467bd" \
       title "1:1:0,2:0.3:-45: dtheta 0.432, R 1.67 L_c", \
     dir."/1_1_0-2_0.3_45/path.csv" every 56 using 2:3 with points pt 7 ps 0.9 lc rgb "#d62728" \
       title "  (one dot a period)"
