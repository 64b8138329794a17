# gait_pareto.gp: the Pareto figure of `bacillaria gait --pareto --out DIR`
# (issue 15): swimming speed against efficiency for every member the search
# evaluated, its non-dominated front, and the travelling sine waves
# (src/cli/gait_figure.c runs this script after the search).
#   gnuplot -e "dir='DIR'; family='phases'; nrods=16" assets/gnuplot/gait_pareto.gp
# writes DIR/pareto.png (pngcairo) and DIR/pareto.pdf (pdfcairo). The other
# variables gait_figure.c passes (objective, baseline, best, nlambda, alpha)
# are not used here.
# Reads (columns by their header names, checked first by columns.gp; others
# are ignored):
#   DIR/gait.csv         evaluation,start,objective,seconds,eta,U_swim,x1,...:
#                        every evaluated member, eta (1), U_swim (L_c/T,
#                        signed: |U_swim| is drawn)
#   DIR/pareto.csv       eta,speed,weight,evaluation: the non-dominated members,
#                        speed = |U_swim| (L_c/T), sorted by eta
#   DIR/pareto_sine.csv  nlambda,eta,speed: the travelling sine waves over a
#                        range of N_lambda, in order of N_lambda
# Drawn, two panels side by side:
#   (a) the overview: the members as small light-grey points, the front as a
#       red line with points, the sine family as a black line with the rows
#       nearest N_lambda = 0.1, 0.2, 0.5, 1 marked and labelled, and a thin
#       blue rectangle: the window of (b);
#   (b) a zoom on the front and the best sine waves: the window frames the
#       front's members and the two best sines of pareto_sine.csv (the most
#       efficient, max eta, and the fastest, max speed: best of the N_lambda
#       grid, so approximate) with 10% margins; the members inside it, the
#       sine curve through it, the front, and the two best sines marked.
# The keys sit under the panels. Restyle freely.
if (!exists("dir")) dir = "screenshots"
if (!exists("family")) family = "?"
if (!exists("nrods")) nrods = 16
fh = dir."/gait.csv"
fp = dir."/pareto.csv"
fs = dir."/pareto_sine.csv"
gpdir = "."
do for [i = strlen(ARG0):1:-1] { if (ARG0[i:i] eq "/") { gpdir = ARG0[1:i-1]; break } }
hint = "bacillaria gait --pareto W --out DIR writes it"
call gpdir."/columns.gp" "gait_pareto.gp" fh "eta U_swim" hint
call gpdir."/columns.gp" "gait_pareto.gp" fp "eta speed" hint
call gpdir."/columns.gp" "gait_pareto.gp" fs "nlambda eta speed" hint
set datafile separator ","
set datafile columnheaders
set datafile missing "nan"

# The sine rows to label: the nearest to each target, if it is near (10%).
array tg[4] = [0.1, 0.2, 0.5, 1.0]
array dm[4]
do for [i=1:4] {
  stats fs using (abs(column("nlambda") - tg[i])) nooutput
  dm[i] = STATS_min <= 0.1 * tg[i] ? STATS_min : -1
}
near(v) = (abs(v - tg[1]) == dm[1] || abs(v - tg[2]) == dm[2] || \
           abs(v - tg[3]) == dm[3] || abs(v - tg[4]) == dm[4])
# N_lambda 0.5 and 1 lie close together on the sines' way back: 0.5's label
# goes below right of its point, the others above right
below(v) = abs(v - tg[3]) == dm[3]

frontcol = "#d62728"
zoomcol = "#1f4e9c"

# The window of (b): the front's members and the best sines, 10% margins.
stats fp using (column("eta")) nooutput
fxlo = STATS_min; fxhi = STATS_max
nfront = STATS_records
stats fp using (column("speed")) nooutput
fylo = STATS_min; fyhi = STATS_max
stats fs using (column("eta")) nooutput
se_eta = STATS_max
stats fs using (column("eta") == se_eta ? column("speed") : NaN) nooutput
se_speed = STATS_max
stats fs using (column("eta") == se_eta ? column("nlambda") : NaN) nooutput
se_nl = STATS_max
stats fs using (column("speed")) nooutput
ss_speed = STATS_max
stats fs using (column("speed") == ss_speed ? column("eta") : NaN) nooutput
ss_eta = STATS_max
stats fs using (column("speed") == ss_speed ? column("nlambda") : NaN) nooutput
ss_nl = STATS_max
min2(a, b) = a < b ? a : b
max2(a, b) = a > b ? a : b
zx0 = min2(fxlo, min2(se_eta, ss_eta)); zx1 = max2(fxhi, max2(se_eta, ss_eta))
zy0 = min2(fylo, min2(se_speed, ss_speed)); zy1 = max2(fyhi, max2(se_speed, ss_speed))
zdx = zx1 - zx0; if (zdx <= 0) { zdx = 0.05 * abs(zx1) + 1e-12 }
zdy = zy1 - zy0; if (zdy <= 0) { zdy = 0.05 * abs(zy1) + 1e-12 }
zx0 = zx0 - 0.1 * zdx; zx1 = zx1 + 0.1 * zdx
zy0 = zy0 - 0.1 * zdy; zy1 = zy1 + 0.1 * zdy
same = (se_nl == ss_nl)
setitle = sprintf("most efficient sine, best of the N_{/Symbol l} grid (N_{/Symbol l} = %.3g)", se_nl)
sstitle = sprintf("fastest sine, best of the N_{/Symbol l} grid (N_{/Symbol l} = %.3g%s)", ss_nl, \
                  same ? ", the same row" : "")

do for [fmt in "png pdf"] {
  if (fmt eq "png") {
    set terminal pngcairo size 1600,760 font "DejaVu Sans,12" enhanced
  } else {
    set terminal pdfcairo size 11in,5.2in font "DejaVu Sans,9" enhanced
  }
  set output dir."/pareto.".fmt
  set multiplot title sprintf("speed against efficiency: gait family %s, N = %d", family, nrods) font ",15"
  set xlabel "{/Symbol h}"
  set ylabel "|U_{swim}|  (L_c/T)"
  set grid
  set tmargin at screen 0.88
  set bmargin at screen 0.33

  # (a) the overview ------------------------------------------------------
  set lmargin at screen 0.06
  set rmargin at screen 0.47
  set title "(a) every member, the sine waves and the front"
  set format x "%.3g"
  set format y "%.3g"
  set xrange [0:*]
  set yrange [0:*]
  set offsets 0, graph 0.04, graph 0.06, 0
  set object 1 rect from zx0, zy0 to zx1, zy1 fs empty border lc rgb zoomcol lw 1.5 front
  set label 1 "(b)" at zx0, zy1 right offset -0.5, 0.6 tc rgb zoomcol font ",11" front
  set key at screen 0.265, screen 0.165 center center box font ",11" samplen 2.5 spacing 1.15 maxcols 1
  plot fh using (column("eta")):(abs(column("U_swim"))) with points pt 7 ps 0.4 \
           lc rgb "#c8c8c8" title "every member evaluated", \
       fs using (column("eta")):(column("speed")) with lines lw 2 lc rgb "black" \
           title "travelling sine waves (N_{/Symbol l} marked)", \
       fs using (near(column("nlambda")) ? column("eta") : NaN):(column("speed")) \
           with points pt 7 ps 0.8 lc rgb "black" notitle, \
       fs using (near(column("nlambda")) && !below(column("nlambda")) ? column("eta") : NaN): \
           (column("speed")):(sprintf("N_{/Symbol l} = %.2g", column("nlambda"))) \
           with labels left offset 0.8, 0.5 font ",10" tc rgb "black" notitle, \
       fs using (below(column("nlambda")) ? column("eta") : NaN):(column("speed")): \
           (sprintf("N_{/Symbol l} = %.2g", column("nlambda"))) \
           with labels left offset 1.0, -1.0 font ",10" tc rgb "black" notitle, \
       fp using (column("eta")):(column("speed")) with linespoints lw 2 pt 7 ps 0.8 \
           lc rgb frontcol title sprintf("the Pareto front of the search (%d members)", nfront), \
       NaN with lines lw 1.5 lc rgb zoomcol title "the window of (b)"
  unset object 1
  unset label 1

  # (b) the zoom ------------------------------------------------------------
  set lmargin at screen 0.57
  set rmargin at screen 0.98
  set title "(b) zoom: the front and the best sine waves"
  set format x "%.4g"
  set format y "%.4g"
  set xrange [zx0:zx1]
  set yrange [zy0:zy1]
  set offsets 0, 0, 0, 0
  set xtics autofreq
  set key at screen 0.775, screen 0.165 center center box font ",11" samplen 2.5 spacing 1.15 maxcols 1
  plot fh using (column("eta")):(abs(column("U_swim"))) with points pt 7 ps 0.5 \
           lc rgb "#b4b4b4" title "members evaluated", \
       fs using (column("eta")):(column("speed")) with linespoints lw 2 pt 7 ps 0.5 lc rgb "black" \
           title "travelling sine waves (points: the N_{/Symbol l} grid)", \
       fp using (column("eta")):(column("speed")) with linespoints lw 2 pt 7 ps 0.7 \
           lc rgb frontcol title "the Pareto front", \
       "+" using (se_eta):(se_speed) every ::0::0 with points pt 4 ps 3 lw 2.5 lc rgb "#2ca02c" \
           title setitle, \
       "+" using (ss_eta):(ss_speed) every ::0::0 with points pt 8 ps 2 lw 2.5 lc rgb "#9467bd" \
           title sstitle
  unset multiplot
  unset output
}
