# gait_pareto.gp: the Pareto figure of `bacillaria gait --pareto --out DIR`
# (issue 15): swimming speed against efficiency for every member the search
# evaluated, its non-dominated front, and the travelling sine waves
# (src/cli/gait_figure.c runs this script after the search).
#   gnuplot -e "dir='DIR'; family='phases'; nrods=16" assets/gnuplot/gait_pareto.gp
# writes DIR/pareto.png (pngcairo) and DIR/pareto.pdf (pdfcairo). The other
# variables gait_figure.c passes (objective, baseline, best, nlambda, alpha)
# are not used here.
# Reads (columns by their header names; others are ignored):
#   DIR/gait.csv         evaluation,start,objective,seconds,eta,U_swim,x1,...:
#                        every evaluated member, eta (1), U_swim (L_c/T,
#                        signed: |U_swim| is drawn)
#   DIR/pareto.csv       eta,speed,weight,evaluation: the non-dominated members,
#                        speed = |U_swim| (L_c/T), sorted by eta
#   DIR/pareto_sine.csv  nlambda,eta,speed: the travelling sine waves over a
#                        range of N_lambda, in order of N_lambda
# Drawn: the members as small light-grey points, the front as a coloured line
# with points, the sine family as a black line with the rows nearest
# N_lambda = 0.1, 0.2, 0.5, 1 marked and labelled. Restyle freely.
if (!exists("dir")) dir = "screenshots"
if (!exists("family")) family = "?"
if (!exists("nrods")) nrods = 16
fh = dir."/gait.csv"
fp = dir."/pareto.csv"
fs = dir."/pareto_sine.csv"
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

frontcol = "#d62728"
do for [fmt in "png pdf"] {
  if (fmt eq "png") {
    set terminal pngcairo size 1000,750 font "DejaVu Sans,12" enhanced
  } else {
    set terminal pdfcairo size 6.5in,4.9in font "DejaVu Sans,10" enhanced
  }
  set output dir."/pareto.".fmt
  set title sprintf("speed against efficiency: gait family %s, N = %d", family, nrods) font ",14"
  set xlabel "{/Symbol h}"
  set ylabel "|U_{swim}|  (L_c/T)"
  set format x "%.3g"
  set format y "%.3g"
  set xrange [0:*]
  set yrange [0:*]
  set offsets 0, graph 0.04, graph 0.06, 0
  set grid
  set key top right box opaque font ",11" samplen 2.5 spacing 1.2
  plot fh using (column("eta")):(abs(column("U_swim"))) with points pt 7 ps 0.4 \
           lc rgb "#c8c8c8" title "every member evaluated", \
       fs using (column("eta")):(column("speed")) with lines lw 2 lc rgb "black" \
           title "travelling sine waves (N_{/Symbol l} marked)", \
       fs using (near(column("nlambda")) ? column("eta") : NaN):(column("speed")) \
           with points pt 7 ps 0.8 lc rgb "black" notitle, \
       fs using (near(column("nlambda")) ? column("eta") : NaN):(column("speed")): \
           (sprintf("N_{/Symbol l} = %.2g", column("nlambda"))) \
           with labels left offset 0.8, 0.5 font ",10" tc rgb "black" notitle, \
       fp using (column("eta")):(column("speed")) with linespoints lw 2 pt 7 ps 0.8 \
           lc rgb frontcol title "the Pareto front of the search"
  unset output
}
