# pareto.gp: the speed-accuracy chart of `bacillaria bench --pareto`.
#   gnuplot -e "dir='DIR'" assets/gnuplot/pareto.gp   (reads DIR/pareto.csv)
# Relative error of U_swim (left) and eta (right) against the line
# reference (n_b = 52, K = 192) versus wall time of one period, log-log.
# Filled markers: N = 16 (default scene); open markers: N = 50. RFT has no
# eta; the rings model's distance from the line reference is the line
# model's model error, not a discretisation error.
# Columns read by name (columns.gp checks them first): scene (N), family,
# wall_seconds (s), err_U, err_eta (1).
# The dashed line is the 1e-3 target of the standard preset. Restyle freely.
if (!exists("dir")) dir = "screenshots"
f = dir."/pareto.csv"
gpdir = "."
do for [i = strlen(ARG0):1:-1] { if (ARG0[i:i] eq "/") { gpdir = ARG0[1:i-1]; break } }
call gpdir."/columns.gp" "pareto.gp" f "scene family wall_seconds err_U err_eta" \
     "bacillaria bench --pareto --out DIR writes it"
set datafile separator ","
set datafile columnheaders
set datafile missing "nan"
fams = "line\\ n_b samples\\ K CG\\ tol rings\\ m quality RFT"
fam(i) = word("line_n_b samples_K CG_tol rings_m quality RFT", i)
famname(i) = i == 1 ? "line n_b" : i == 2 ? "samples K" : i == 3 ? "CG tol" : i == 4 ? "rings m" : i == 5 ? "quality" : "RFT"
pt_full(i) = i == 1 ? 7 : i == 2 ? 5 : i == 3 ? 9 : i == 4 ? 11 : i == 5 ? 13 : 15
pt_open(i) = pt_full(i) - 1
col(i) = word("#8e24aa #00897b #1e88e5 #e65100 #c0a000 #d81b60", i)
sel(i, n, col) = (strcol("family") eq famname(i) && column("scene") == n) ? column(col) : NaN
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set grid
set xlabel "wall time of one period (s)"
set key outside right top box opaque font ",10"
do for [term in "pngcairo pdfcairo"] {
    if (term eq "pngcairo") {
        set terminal pngcairo size 1500,620 font "DejaVu Sans,12"
        set output dir."/pareto.png"
    } else {
        set terminal pdfcairo size 11in,4.5in font "DejaVu Sans,10"
        set output dir."/pareto.pdf"
    }
    set multiplot layout 1,2 title "bacillaria: speed against accuracy (L_r/h = 8.7, N_{/Symbol l} = 0.2; 2 cores)"
    set ylabel "relative error of U_{swim}"
    unset key
    set label 1 "RFT: U1 with rotation suppressed" at graph 0.03, graph 0.95 font ",10" tc rgb col(6)
    set label 2 "rings: the model error\nof the line model" at graph 0.70, graph 0.80 font ",10" tc rgb col(4)
    plot for [i=1:6] f using (sel(i,16,"wall_seconds")):(sel(i,16,"err_U")) with points pt pt_full(i) ps 1.4 lc rgb col(i) title famname(i)." (N = 16)", \
         for [i=1:6] f using (sel(i,50,"wall_seconds")):(sel(i,50,"err_U")) with points pt pt_open(i) ps 1.4 lc rgb col(i) title famname(i)." (N = 50)", \
         1e-3 with lines dt 2 lc "black" title "1e-3"
    unset label 1
    unset label 2
    set ylabel "relative error of {/Symbol h}"
    set key outside right top box opaque font ",10"
    plot for [i=1:6] f using (sel(i,16,"wall_seconds")):(sel(i,16,"err_eta")) with points pt pt_full(i) ps 1.4 lc rgb col(i) title famname(i)." (N = 16)", \
         for [i=1:6] f using (sel(i,50,"wall_seconds")):(sel(i,50,"err_eta")) with points pt pt_open(i) ps 1.4 lc rgb col(i) title famname(i)." (N = 50)", \
         1e-3 with lines dt 2 lc "black" title "1e-3"
    unset multiplot
}
