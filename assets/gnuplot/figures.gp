# figures.gp: the figures of docs/model.md section 8 from the sweep folders that
# `bacillaria figures` computes (or by hand, after `bacillaria figures`):
#   gnuplot -e "dir='DIR'; out='OUT'" assets/gnuplot/figures.gp
# or with each folder named (what `bacillaria figures` passes; '' for one
# that is not there: the figures that need it are left out), its quality
# (said in the titles when not standard) and the L_r/h of the sweep family:
#   gnuplot -e "dsweep='D1'; dseries=''; daspect=''; dflag=''; dmap=''; out='OUT'; quality='preview'; aspect0=8.7" ...
# Reads DIR/sweep/sweep.csv (N family at L_r/h = 8.7), DIR/series/ (N = 16,
# N_lambda 0..1, time series in series/row_R.csv), DIR/aspect/sweep.csv
# (N = 50, five shapes), DIR/flagellum/sweep.csv, DIR/map/grid.csv and
# DIR/map/region.csv (made by `bacillaria figures` from map/optimize.csv).
# Writes OUT/fig1_omega_max, fig2_u_swim, fig3_decomposition, fig4_eta,
# fig4_aspect, fig4_map (.png and .pdf).
# Columns are read by their header names (columns.gp checks them first):
# sweep.csv nrods, aspect (L_r/h), nlambda, U_swim, U1_swim, U2_swim,
# U1_rft (L_c/T), eta (1), Omega_max (1/T); the time series t (T), Omega,
# gamma_dot (1/T), M_UOmega_x, M_UOmega_z (L_c); grid.csv nrods, aspect,
# eta_max, nrods_lo, nrods_hi, aspect_lo, aspect_hi; region.csv nrods,
# aspect_at_max, band_lo, band_hi, aspect_mean, aspect_std. Families of
# curves are coloured along one scale (blue to red as the parameter grows).
# The keys sit outside the axes. Restyle freely.
if (!exists("dir")) dir = "."
if (!exists("out")) out = dir
if (!exists("region_mean")) region_mean = NaN
if (!exists("region_std")) region_std = NaN
if (!exists("region_cells")) region_cells = 0
if (!exists("dsweep")) dsweep = dir."/sweep"
if (!exists("dseries")) dseries = dir."/series"
if (!exists("daspect")) daspect = dir."/aspect"
if (!exists("dflag")) dflag = dir."/flagellum"
if (!exists("dmap")) dmap = dir."/map"
if (!exists("quality")) quality = "standard"
if (!exists("aspect0")) aspect0 = 8.7
# which figures: each needs its folders
hsweep = strlen(dsweep) > 0
hseries = strlen(dseries) > 0
haspect = strlen(daspect) > 0 && strlen(dflag) > 0
hmap = strlen(dmap) > 0
qtag = quality eq "standard" ? "" : sprintf(" [%s quality]", quality)
f = dsweep."/sweep.csv"
fs = dseries."/sweep.csv"
fa = daspect."/sweep.csv"
ff = dflag."/sweep.csv"
fg = dmap."/grid.csv"
fr = dmap."/region.csv"
gpdir = "."
do for [i = strlen(ARG0):1:-1] { if (ARG0[i:i] eq "/") { gpdir = ARG0[1:i-1]; break } }
hint = "bacillaria figures computes these folders"
scols = "nrods aspect nlambda U_swim U1_swim U2_swim U1_rft eta Omega_max"
if (hsweep) { call gpdir."/columns.gp" "figures.gp" f scols hint }
if (hseries) {
    call gpdir."/columns.gp" "figures.gp" fs "nlambda" hint
    call gpdir."/columns.gp" "figures.gp" dseries."/series/row_0.csv" "t Omega gamma_dot M_UOmega_x M_UOmega_z" hint
}
if (haspect) {
    call gpdir."/columns.gp" "figures.gp" fa "aspect nlambda eta" hint
    call gpdir."/columns.gp" "figures.gp" ff "nlambda eta" hint
}
if (hmap) {
    call gpdir."/columns.gp" "figures.gp" fg "nrods aspect eta_max nrods_lo nrods_hi aspect_lo aspect_hi" hint
    call gpdir."/columns.gp" "figures.gp" fr "nrods aspect_at_max band_lo band_hi aspect_mean aspect_std" hint
}
set datafile separator ","
set datafile columnheaders
set datafile missing ""

rgb(r, g, b) = 65536 * int(r) + 256 * int(g) + int(b)
# one colour scale for every family: 0 -> blue, 1 -> red
scale(x) = hsv2rgb(0.66 * (1 - x), 0.85, 0.85)
# the distinct values of column NAME of a CSV, in increasing order
uniq(file, name) = system(sprintf("awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == \"%s\") c = i; next } { print $c }' '%s' | sort -g | uniq | tr '\\n' ' '", name, file))

sizes = hsweep ? uniq(f, "nrods") : ""
nN = words(sizes)
col(i) = nN > 1 ? scale((i - 1.0) / (nN - 1)) : rgb(40, 80, 200)
sel(n, c) = (column("nrods") == n && abs(column("aspect") - aspect0) < 1e-9) ? column(c) : NaN

# the series rows and their N_lambda
nS = hseries ? words(uniq(fs, "row")) : 0
snl(i) = real(system(sprintf("awk -F, 'NR == 1 { for (j = 1; j <= NF; j++) if ($j == \"nlambda\") c = j } NR == %d { print $c }' '%s'", i + 2, fs)))
sfile(i) = sprintf("%s/series/row_%d.csv", dseries, i)
scol(i) = nS > 1 ? scale(i / (nS - 1.0)) : rgb(40, 80, 200)

shapes = haspect ? uniq(fa, "aspect") : ""
nP = words(shapes)
pcol(i) = nP > 1 ? scale((i - 1.0) / (nP - 1)) : rgb(40, 80, 200)
asel(p, c) = (abs(column("aspect") - p) < 1e-9) ? column(c) : NaN

# per-N maxima of eta and |U_swim| (figure 4's inset)
array emax[nN > 0 ? nN : 1]
array umax[nN > 0 ? nN : 1]
do for [i=1:nN] {
    n = word(sizes, i) + 0
    stats f using (sel(n, "eta")) nooutput
    emax[i] = STATS_max
    stats f using (abs(sel(n, "U_swim"))) nooutput
    umax[i] = STATS_max
}

set grid
nlabel = "N_{/Symbol l} (wavelengths along the colony)"

do for [term in "pngcairo pdfcairo"] {
    ext = term eq "pngcairo" ? ".png" : ".pdf"
    if (term eq "pngcairo") { set terminal pngcairo size 1400,700 font "DejaVu Sans,12" } else { set terminal pdfcairo size 10in,5in font "DejaVu Sans,10" }

    # ---- figure 1: Omega_max, with Omega(t) and <gamma_dot>(t) for N = 16
    if (hsweep && hseries) {
    set output out."/fig1_omega_max".ext
    set multiplot
    set origin 0, 0
    set size 0.6, 1
    set xrange [0:2]
    set xlabel nlabel
    set ylabel "{/Symbol W}_{max} (1/T)"
    set title sprintf("peak rotation rate (L_r/h = %g)", aspect0).qtag
    set key outside right top title "N" box width 1
    plot for [i=1:nN] f using (column("nlambda")):(sel(word(sizes, i) + 0, "Omega_max")) with linespoints pt 7 ps 0.5 lw 2 lc rgb col(i) title word(sizes, i)
    set key outside right top title "N_{/Symbol l}" box font ",9" samplen 1.5 width 1
    set xrange [0:1]
    set xlabel "t / T"
    set rmargin at screen 0.92
    set origin 0.6, 0.5
    set size 0.4, 0.5
    set title "N = 16: rotation rate" font ",11"
    set ylabel "{/Symbol W}(t) (1/T)"
    plot for [i=0:nS-1] sfile(i) using (column("t")):(column("Omega")) with lines lw 2 lc rgb scol(i) title sprintf("%.1f", snl(i))
    set origin 0.6, 0
    set title "N = 16: mean shear" font ",11"
    set ylabel "<d{/Symbol g}/dt>(t) (1/T)"
    set key off
    plot for [i=0:nS-1] sfile(i) using (column("t")):(column("gamma_dot")) with lines lw 2 lc rgb scol(i) notitle
    unset multiplot
    set origin 0, 0
    set size 1, 1
    unset rmargin
    set title font ""
    }
    set xrange [0:2]
    set xlabel nlabel

    # ---- figure 2: U_swim with the backward and forward ranges shaded
    if (hsweep) {
    set output out."/fig2_u_swim".ext
    set key outside right top title "N" box noopaque font "" width 1
    set ylabel "U_{swim} (L_c/T)"
    set title sprintf("swimming speed: backward (< 0, with the wave, red) and forward (blue) (L_r/h = %g)", aspect0).qtag
    set object 1 rect from graph 0, first -1e3 to graph 1, first 0 behind fc rgb "#f3e0e0" fs solid noborder
    set object 2 rect from graph 0, first 0 to graph 1, first 1e3 behind fc rgb "#e0ecf6" fs solid noborder
    plot for [i=1:nN] f using (column("nlambda")):(sel(word(sizes, i) + 0, "U_swim")) with linespoints pt 7 ps 0.5 lw 2 lc rgb col(i) title word(sizes, i), \
         0 with lines lc "black" dt 2 notitle
    unset object 1
    unset object 2
    }

    # ---- figure 3: the decomposition, and M_UOmega(t), Omega(t) for N = 16
    if (hsweep && hseries) {
    set output out."/fig3_decomposition".ext
    set multiplot layout 2, 2 title sprintf("N = 16, L_r/h = %g", aspect0).qtag
    set ylabel "velocity (L_c/T)"
    set title "(a) U_{swim} = U1_{swim} + U2_{swim}, and RFT's U1"
    set key inside bottom right title "" box opaque font ",9"
    plot f using (column("nlambda")):(sel(16, "U_swim")) with linespoints pt 7 ps 0.5 lw 2 lc rgb "#222222" title "U_{swim}", \
         f using (column("nlambda")):(sel(16, "U1_swim")) with linespoints pt 5 ps 0.5 lw 2 lc rgb "#1e88e5" title "U1_{swim} (rotation suppressed)", \
         f using (column("nlambda")):(sel(16, "U2_swim")) with linespoints pt 9 ps 0.5 lw 2 lc rgb "#e65100" title "U2_{swim} (from the rotation)", \
         f using (column("nlambda")):(sel(16, "U1_rft")) with lines dt 3 lw 2 lc rgb "#8e24aa" title "U1 by RFT", \
         0 with lines lc "black" dt 2 notitle
    set xrange [0:1]
    set xlabel "t / T"
    set key outside right top title "N_{/Symbol l}" box font ",9" samplen 1.5 width 1
    set title "(b) coupling M_{U{/Symbol W},z}(t)"
    set ylabel "M_{U{/Symbol W},z} (L_c)"
    plot for [i=0:nS-1] sfile(i) using (column("t")):(column("M_UOmega_z")) with lines lw 2 lc rgb scol(i) title sprintf("%.1f", snl(i))
    set key off
    set title "(c) coupling M_{U{/Symbol W},x}(t)"
    set ylabel "M_{U{/Symbol W},x} (L_c)"
    plot for [i=0:nS-1] sfile(i) using (column("t")):(column("M_UOmega_x")) with lines lw 2 lc rgb scol(i) notitle
    set title "(d) rotation rate {/Symbol W}(t)"
    set ylabel "{/Symbol W} (1/T)"
    plot for [i=0:nS-1] sfile(i) using (column("t")):(column("Omega")) with lines lw 2 lc rgb scol(i) notitle
    unset multiplot
    }
    set xrange [0:2]
    set xlabel nlabel

    # ---- figure 4a: eta, inset eta / max versus U_swim / max
    if (hsweep) {
    set output out."/fig4_eta".ext
    set multiplot
    set origin 0, 0
    set size 1, 1
    set ylabel "{/Symbol h} = P_{pull} / P_{swim}"
    set title sprintf("efficiency (L_r/h = %g)", aspect0).qtag
    set key outside right top title "N" box noopaque font "" width 1
    plot for [i=1:nN] f using (column("nlambda")):(sel(word(sizes, i) + 0, "eta")) with linespoints pt 7 ps 0.5 lw 2 lc rgb col(i) title word(sizes, i)
    set origin 0.43, 0.42
    set size 0.36, 0.5
    set object 3 rect from graph 0, graph 0 to graph 1, graph 1 behind fc rgb "white" fs solid
    set title "{/Symbol h} / {/Symbol h}_{max} against U_{swim} / |U_{swim}|_{max}" font ",10"
    set xlabel "U_{swim} / |U_{swim}|_{max}" font ",10"
    set ylabel "{/Symbol h} / {/Symbol h}_{max}" font ",10"
    set xrange [-1.05:1.05]
    set yrange [0:1.05]
    set key off
    plot for [i=1:nN] f using (sel(word(sizes, i) + 0, "U_swim") / umax[i]):(sel(word(sizes, i) + 0, "eta") / emax[i]) with lines lw 1.5 lc rgb col(i) notitle
    unset object 3
    unset multiplot
    }
    set origin 0, 0
    set size 1, 1
    set title font ""
    set xlabel nlabel font ""
    set ylabel font ""
    set xrange [0:2]
    set autoscale y

    # ---- figure 4b: eta against N_lambda for five shapes at N = 50, and the flagellum
    if (haspect) {
    set output out."/fig4_aspect".ext
    set key outside right top title "L_r/h" box font "" width 1
    set ylabel "{/Symbol h} = P_{pull} / P_{swim}"
    set title "efficiency of the 50-cell colony by cell shape, and of a flagellum as long (50 h, diameter h)".qtag
    plot for [i=1:nP] fa using (column("nlambda")):(asel(word(shapes, i) + 0, "eta")) with linespoints pt 7 ps 0.5 lw 2 lc rgb pcol(i) title word(shapes, i), \
         ff using (column("nlambda")):(column("eta")) with linespoints pt 6 ps 0.6 lw 2 dt 2 lc rgb "black" title "flagellum"
    }

    # ---- figure 4c, 4d: the eta_max map and the shapes within 15% of each N's best
    if (hmap) {
    set output out."/fig4_map".ext
    set multiplot
    set origin 0, 0
    set size 0.62, 1
    set logscale y
    set ytics (2, 2.5, 3, 4, 5, 6, 8, 10, 12, 15, 20)
    set xrange [*:*]
    set yrange [*:*]
    stats fg using (column("nrods_lo")) nooutput
    xlo = STATS_min
    stats fg using (column("nrods_hi")) nooutput
    xhi = STATS_max
    set xrange [xlo:xhi]
    stats fg using (column("aspect_lo")) nooutput
    ylo = STATS_min
    stats fg using (column("aspect_hi")) nooutput
    set yrange [ylo:STATS_max]
    set xlabel "N (cells in the colony)"
    set ylabel "L_r / h"
    set cblabel "{/Symbol h}_{max} = max over N_{/Symbol l} of {/Symbol h}"
    set palette defined (0 '#440154', 0.125 '#472d7b', 0.25 '#3b528b', 0.375 '#2c728e', 0.5 '#21918c', 0.625 '#28ae80', 0.75 '#5ec962', 0.875 '#addc30', 1 '#fde725')  # viridis
    set title "(c) {/Symbol h}_{max}; white: the band within 15% of each N's best, x: the best shape".qtag
    set key below box font ",11" title "" samplen 2 width 1
    set bmargin 6
    plot fg using (column("nrods")):(column("aspect")):(column("nrods_lo")):(column("nrods_hi")):(column("aspect_lo")):(column("aspect_hi")):(column("eta_max")) with boxxyerror fs solid 1.0 noborder lc palette notitle, \
         fr using (column("nrods")):(column("band_lo")) with linespoints lw 2.5 pt 7 ps 0.6 lc rgb "white" notitle, \
         fr using (column("nrods")):(column("band_hi")) with linespoints lw 2.5 pt 7 ps 0.6 lc rgb "white" notitle, \
         fr using (column("nrods")):(column("aspect_at_max")) with points pt 2 ps 1.6 lw 2.5 lc rgb "#ff4081" title "best L_r/h for each N"
    unset logscale y
    set ytics autofreq
    set origin 0.65, 0
    set size 0.35, 1
    set autoscale y
    set xrange [xlo:xhi]
    set offsets 0, 0, 1, 1
    set title sprintf("(d) L_r/h inside the 15%% band\nmean %.2f, s.d. %.2f (%d cells)", region_mean, region_std, region_cells) font ",11"
    set ylabel "L_r / h"
    set key below box font ",11" title "" samplen 2 width 1 maxcols 1
    set object 4 rect from graph 0, first region_mean - region_std to graph 1, first region_mean + region_std behind fc rgb "#e8e8f4" fs solid noborder
    plot fr using (column("nrods")):(column("aspect_mean")):(column("aspect_std")) with yerrorbars pt 7 ps 0.8 lw 2 lc rgb "#3949ab" title "mean {/Symbol \261} s.d. for each N", \
         region_mean with lines lw 2 dt 2 lc rgb "#222222" title "over all N (shaded: {/Symbol \261} s.d.)"
    unset object 4
    set offsets 0, 0, 0, 0
    unset bmargin
    unset multiplot
    }
    set origin 0, 0
    set size 1, 1
    set title font ""
    set autoscale
}
