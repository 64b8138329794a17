# figures.gp: the sweep figures of MODEL.md section 8 from DIR/sweep.csv
# (`bacillaria figures`, or by hand):
#   gnuplot -e "dir='DIR'; out='OUT'" assets/gnuplot/figures.gp
# Writes OUT/fig1_omega_max.{png,pdf}, fig2_u_swim.{png,pdf},
# fig3_decomposition.{png,pdf}, fig4_eta.{png,pdf}. Columns of sweep.csv:
# 1 row, 2 nrods, 3 aspect, 4 amplitude, 5 nlambda, 6 U_swim, 7 U_x,
# 8 U1_swim, 9 U2_swim, 10 eta, 11 P_swim, 12 P_pull, 13 Omega_max, ...,
# 19 U1_rft. One curve per colony size N, coloured along a scale. Restyle
# freely.
if (!exists("dir")) dir = "."
if (!exists("out")) out = dir
f = dir."/sweep.csv"
set datafile separator ","
set key autotitle columnhead
# the colony sizes in the sweep, in order
stats f using 2 nooutput
Nmin = STATS_min; Nmax = STATS_max
sizes = system(sprintf("tail -n +2 '%s' | cut -d, -f2 | sort -n | uniq | tr '\\n' ' '", f))
nN = words(sizes)
col(i) = nN > 1 ? hsv2rgb(0.75 * (i - 1) / (nN - 1), 0.85, 0.85) : rgb(40, 80, 200)
rgb(r, g, b) = 65536 * int(r) + 256 * int(g) + int(b)
sel(n, c) = ($2 == n && $3 == 8.7) ? column(c) : NaN
set grid
set xlabel "N_{/Symbol l} (wavelengths along the colony)"
set xrange [0:2]
set key outside right top title "N" box
do for [term in "pngcairo pdfcairo"] {
    ext = term eq "pngcairo" ? ".png" : ".pdf"
    if (term eq "pngcairo") { set terminal pngcairo size 1000,600 font "DejaVu Sans,12" } else { set terminal pdfcairo size 7in,4.2in font "DejaVu Sans,10" }

    set output out."/fig1_omega_max".ext
    set ylabel "{/Symbol W}_{max} (1/T)"
    set title "peak rotation rate (L_r/h = 8.7)"
    plot for [i=1:nN] f using 5:(sel(word(sizes, i) + 0, 13)) with linespoints pt 7 ps 0.6 lw 2 lc rgb col(i) title word(sizes, i)

    set output out."/fig2_u_swim".ext
    set ylabel "U_{swim} (L_c / T)"
    set title "swimming speed: backward (< 0, with the wave) and forward (L_r/h = 8.7)"
    set object 1 rect from graph 0, first -1e3 to graph 1, first 0 behind fc rgb "#f3e0e0" fs solid noborder
    set object 2 rect from graph 0, first 0 to graph 1, first 1e3 behind fc rgb "#e0ecf6" fs solid noborder
    plot for [i=1:nN] f using 5:(sel(word(sizes, i) + 0, 6)) with linespoints pt 7 ps 0.6 lw 2 lc rgb col(i) title word(sizes, i), \
         0 with lines lc "black" dt 2 notitle
    unset object 1
    unset object 2

    set output out."/fig3_decomposition".ext
    set ylabel "velocity (L_c / T)"
    set title "U_{swim} = U1_{swim} + U2_{swim} and RFT's U1 (N = 16, L_r/h = 8.7)"
    set key inside top right title "" box opaque
    plot f using 5:(sel(16, 6)) with linespoints pt 7 ps 0.6 lw 2 lc rgb "#222222" title "U_{swim}", \
         f using 5:(sel(16, 8)) with linespoints pt 5 ps 0.6 lw 2 lc rgb "#1e88e5" title "U1_{swim} (rotation suppressed)", \
         f using 5:(sel(16, 9)) with linespoints pt 9 ps 0.6 lw 2 lc rgb "#e65100" title "U2_{swim} (from the rotation)", \
         f using 5:(sel(16, 19)) with lines dt 3 lw 2 lc rgb "#8e24aa" title "U1 by RFT", \
         0 with lines lc "black" dt 2 notitle
    set key outside right top title "N" box noopaque

    set output out."/fig4_eta".ext
    set ylabel "{/Symbol h} = P_{pull} / P_{swim}"
    set title "efficiency (L_r/h = 8.7)"
    plot for [i=1:nN] f using 5:(sel(word(sizes, i) + 0, 10)) with linespoints pt 7 ps 0.6 lw 2 lc rgb col(i) title word(sizes, i)
}
