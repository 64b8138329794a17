# gait.gp: the figure of `bacillaria gait --out DIR` (issue 15): the best gait
# of the search against the best travelling sine wave, and the search itself
# (src/cli/gait_figure.c runs this script after the search).
#   gnuplot -e "dir='DIR'; family='phases'; objective='eta'; baseline=0.00985; \
#               best=0.0102; nlambda=0.1936; alpha=0.6; nrods=16" assets/gnuplot/gait.gp
# writes DIR/gait.png (pngcairo) and DIR/gait.pdf (pdfcairo).
# Variables: family (step|phases|harmonics|interfaces), objective
# (eta|speed|turn|pumping|epsilon|pareto), baseline and best (the sine's and
# the best gait's objective values; NaN if unknown), nlambda (the sine's
# N_lambda), alpha (A / L_r: |L_n| <= alpha L_r), nrods (N; N - 1 interfaces).
# Reads:
#   DIR/gait_curves.csv  header t,interface,L_best,L_baseline: t in periods
#                        (0..1), interface n = 1..N-1, L_n(t) / L_r of the
#                        best gait and of the sine wave; rows by interface
#                        then t, one blank line between interfaces
#   DIR/gait.csv         header evaluation,start,objective,seconds,eta,...: one
#                        row per evaluation in order (further columns ignored)
# Columns are read by their header names (columns.gp checks them first).
# The objective's unit on (c)'s axis: eta and epsilon 1, pumping |<Q>| L_c^3/T
# (Q_mean of run --wall), speed L_c/T, turn rad a period.
# objective='pareto' (--pareto W): start k is the weighted run k, weight
# w = 1 - k / (W - 1) on log eta (from eta alone to speed alone); the
# objective column is the weighted objective, so panel (c) draws the column
# eta instead, and best and baseline are eta values (the most efficient front
# member and the sine's best eta).
# Panels:
#   (a) the best gait, L_n(t) / L_r as a heat map (t / T against interface n);
#   (b) the baseline sine wave (the best sine for eta and speed), same colour scale (symmetric, [-alpha, alpha]);
#   (c) the search history: every evaluation (colour: start), the best so far,
#       (pareto: eta of every evaluation, colour: run),
#       the baseline (dashed); linear from a floor near the baseline (values
#       under it drawn on it as open triangles), or, when the sine gives ~0,
#       a log axis if the values span > 1.5 decades;
#   (d) L_n(t) of the first, middle and last interface, best and sine.
# Restyle freely; the numbers are in the CSVs.
if (!exists("dir")) dir = "screenshots"
if (!exists("family")) family = "?"
if (!exists("objective")) objective = "eta"
if (!exists("baseline")) baseline = NaN
if (!exists("best")) best = NaN
if (!exists("nlambda")) nlambda = NaN
if (!exists("alpha")) alpha = 1.0
if (!exists("nrods")) nrods = 16
fc = dir."/gait_curves.csv"
fh = dir."/gait.csv"
pareto = objective eq "pareto" ? 1 : 0
ocol = pareto ? "eta" : "objective"
gpdir = "."
do for [i = strlen(ARG0):1:-1] { if (ARG0[i:i] eq "/") { gpdir = ARG0[1:i-1]; break } }
call gpdir."/columns.gp" "gait.gp" fc "t interface L_best L_baseline" "bacillaria gait --out DIR writes it"
call gpdir."/columns.gp" "gait.gp" fh "evaluation start ".ocol "bacillaria gait --out DIR writes it"
set datafile separator ","
set datafile columnheaders
set datafile missing "nan"
ni = nrods - 1

objlabel = objective eq "eta" ? "{/Symbol h}" : \
           objective eq "pumping" ? "|<Q>|  (L_c^3/T)" : \
           objective eq "speed" ? "|U_{swim}| at the sine's power  (L_c/T)" : \
           objective eq "turn" ? "|{/Symbol D}{/Symbol q}| per period  (rad)" : \
           objective eq "epsilon" ? "{/Symbol e}" : \
           pareto ? "{/Symbol h} of each evaluation" : objective
objname = objective eq "eta" ? "{/Symbol h}" : \
          objective eq "pumping" ? "|<Q>|" : \
          objective eq "speed" ? "speed" : \
          objective eq "turn" ? "turning" : \
          objective eq "epsilon" ? "{/Symbol e}" : \
          pareto ? "Pareto" : objective
zero_base = (baseline == baseline && best == best) ? (baseline == 0 || abs(baseline) < 1e-9 * abs(best)) : 0
gain = (baseline == baseline && best == best && !zero_base) ? \
       sprintf(pareto ? "{/Symbol h} of the most efficient front member / sine = %.4g / %.4g = %.4gx" \
                      : "best / sine = %.4g / %.4g = %.4gx", best, baseline, best / baseline) : \
       zero_base ? sprintf("best %.4g; the sine gives 0", best) : "gain unknown"
figtitle = sprintf("bacillaria gait: family %s, objective %s, N = %d:  %s", family, objname, nrods, gain)

# The history: how many starts, the range of the objective (log axis if wide).
stats fh using (column("start")) nooutput
nstart = int(STATS_max) + 1
stats fh using (column("evaluation")) nooutput
emax = STATS_max
stats fh using (column(ocol)) nooutput
omin = STATS_min
omax = STATS_max
# The axis of (c). With a baseline: linear, from a floor near it (the gain
# is often a few per cent while random starts lie decades below), the
# evaluations under the floor drawn on it as open triangles. Without one
# (the sine gives ~0): a log axis when the values span > 1.5 decades.
# A band at the bottom is left free for the key.
topv = (best == best && best > omax) ? best : omax
havebase = (baseline == baseline && baseline > 0 && !zero_base) ? 1 : 0
if (havebase) {
  ycut = baseline - 10 * abs(topv - baseline)
  if (ycut < 0.5 * baseline) { ycut = 0.5 * baseline }
  if (ycut < omin) { ycut = omin }
  logy = 0
} else {
  ycut = omin
  logy = (omin > 0 && omax / omin > 30) ? 1 : 0
}
stats fh using (column(ocol) < ycut ? 1 : 0) nooutput
nbelow = int(STATS_sum)
krows = (nstart > 6 ? 1 : nstart) + 2 + (nbelow > 0 ? 1 : 0)
kf = 0.075 * krows + 0.04
if (logy) {
  la = log10(ycut); lb = log10(topv); ls = lb - la
  ylo = 10**(la - kf / (1 - kf) * 1.08 * ls - 0.02 * ls); yhi = 10**(lb + 0.06 * ls)
} else {
  span = topv - ycut
  if (span <= 0) { span = (topv != 0) ? 0.1 * abs(topv) : 1 }
  ylo = ycut - kf / (1 - kf) * 1.08 * span - 0.02 * span; yhi = topv + 0.06 * span
}
startcol(s) = word("#1f77b4 #d62728 #2ca02c #ff7f0e #9467bd #8c564b #e377c2 #17becf #bcbd22 #7f7f7f", s % 10 + 1)
runw(s) = nstart > 1 ? 1.0 - s / (nstart - 1.0) : 1.0
starttitle(s) = pareto ? \
                (nstart > 6 ? (s == 0 ? sprintf("evaluations (runs 0..%d, w = 1..0)", nstart - 1) : "") : \
                 sprintf("run %d, w = %.3g%s", s, runw(s), s == 0 ? start0 : "")) : \
                nstart > 6 ? (s == 0 ? sprintf("evaluations (starts 0..%d)", nstart - 1) : "") : \
                s == 0 ? "start 0".start0 : sprintf("start %d (random)", s)
start0 = (exists("from") && from) ? " (from --from's best)" : " (from the sine)"
runmax(v) = (v == v && v > bsf) ? (bsf = v) : bsf

# Three interfaces for panel (d).
sel1 = 1
sel2 = int((ni + 1) / 2)
sel3 = ni
selcol(i) = word("#1f77b4 #d62728 #2ca02c", i)

do for [fmt in "png pdf"] {
  if (fmt eq "png") {
    set terminal pngcairo size 1500,1050 font "DejaVu Sans,12" enhanced
  } else {
    set terminal pdfcairo size 10in,7in font "DejaVu Sans,10" enhanced
  }
  set output dir."/gait.".fmt
  set multiplot title figtitle font ",15"

  # (a), (b): heat maps, one colour bar ---------------------------------
  set palette defined (-1 "#053061", -0.6 "#2166ac", -0.3 "#92c5de", 0 "#f7f7f7", \
                       0.3 "#f4a582", 0.6 "#b2182b", 1 "#67001f")
  set cbrange [-alpha : alpha]
  set xrange [0 : 1]
  set yrange [0.5 : ni + 0.5]
  set xtics 0.2
  set mxtics 2
  if (ni <= 16) { set ytics 1 } else { set ytics autofreq }
  set format y "%g"
  set xlabel "t / T"
  set ylabel "interface n"
  set xtics out nomirror
  set ytics out nomirror
  set border lw 1
  set tmargin at screen 0.89
  set bmargin at screen 0.58

  set title pareto ? "(a) the most efficient front member" : "(a) the best gait found"
  set lmargin at screen 0.07
  set rmargin at screen 0.44
  unset colorbox
  plot fc using (column("t")):(column("interface")):(column("L_best")) with image notitle

  set title sprintf("(b) the baseline sine wave, N_{/Symbol l} = %.4g", nlambda)
  set lmargin at screen 0.52
  set rmargin at screen 0.89
  set colorbox user origin screen 0.905, screen 0.58 size screen 0.015, screen 0.31
  set cbtics format "%.2g"
  set cblabel "L_n / L_r" offset 0.5,0
  plot fc using (column("t")):(column("interface")):(column("L_baseline")) with image notitle
  unset colorbox

  # (c) the search history ----------------------------------------------
  set xtics in mirror
  set ytics in mirror
  set grid
  set tmargin at screen 0.46
  set bmargin at screen 0.08
  set lmargin at screen 0.07
  set rmargin at screen 0.44
  set title pareto ? "(c) the search: {/Symbol h} of each evaluation (the weighted runs, w on log {/Symbol h})" \
                   : "(c) the search"
  set xlabel "evaluation"
  set ylabel objlabel
  set xrange [0 : emax + 1]
  set xtics autofreq
  set mxtics default
  set ytics autofreq
  if (logy) {
    set logscale y
    set format y "10^{%L}"
  } else {
    unset logscale y
    set format y "%.3g"
    # numbers only from the floor up: the band under it is the key's, not values
    yst = 10.0**floor(log10(span))
    if (span / yst < 2) { yst = yst / 5.0 } else { if (span / yst < 4) { yst = yst / 2.0 } }
    set ytics ceil(ycut / yst) * yst, yst
  }
  set yrange [ylo : yhi]
  set key bottom right box opaque font ",10" samplen 2 spacing 1.1
  if (nbelow > 0) {
    set arrow 3 from graph 0, first ycut to graph 1, first ycut nohead lw 1 dt 3 lc rgb "gray40"
  }
  bsf = -1e300
  plot fh using (column("evaluation")):(runmax(column(ocol))) with steps lw 2 lc rgb "black" \
           title (pareto ? "highest {/Symbol h} so far" : "best so far"), \
       for [s=0:nstart-1] fh using (column("evaluation")):(column("start") == s && column(ocol) >= ycut ? column(ocol) : NaN) with points pt 7 ps 0.45 \
           lc rgb startcol(s) title starttitle(s), \
       for [s=0:nstart-1] fh using (column("evaluation")):(column("start") == s && column(ocol) < ycut ? ycut : NaN) with points pt 10 ps 0.6 \
           lc rgb startcol(s) title (s == 0 && nbelow > 0 ? sprintf("%d below %.3g (on the dotted line)", nbelow, ycut) : ""), \
       (baseline == baseline && !(logy && (baseline <= 0 || zero_base))) ? baseline : NaN \
           with lines dt 2 lw 2 lc rgb "gray30" \
           title (logy && zero_base) ? "the sine wave: 0, by symmetry (off the log axis)" \
                 : (logy && baseline <= 0) ? sprintf("the sine wave: %.3g (off the log axis)", baseline) \
                                         : zero_base ? "the sine wave (0, by symmetry)" \
                                         : sprintf(pareto ? "the sine wave's best {/Symbol h} (%.4g)" \
                                                          : "the sine wave (%.4g)", baseline)
  unset logscale y
  unset arrow 3

  # (d) a few interfaces ------------------------------------------------
  set lmargin at screen 0.52
  set rmargin at screen 0.89
  set title pareto ? "(d) L_n(t): most efficient front member (solid) and sine (dashed)" \
                   : "(d) L_n(t): best (solid) and sine (dashed)"
  set xlabel "t / T"
  set ylabel "L_n / L_r"
  set xrange [0 : 1]
  set xtics 0.2
  set mxtics 2
  set yrange [-1.2 * alpha : 1.55 * alpha]
  set format y "%.2g"
  set ytics autofreq
  set key top center horizontal box opaque font ",10" samplen 2 width 1
  set arrow 1 from 0, alpha to 1, alpha nohead lw 1 dt 3 lc rgb "gray50"
  set arrow 2 from 0, -alpha to 1, -alpha nohead lw 1 dt 3 lc rgb "gray50"
  plot for [i=1:3] fc using (column("t")):(column("interface") == (i == 1 ? sel1 : i == 2 ? sel2 : sel3) ? column("L_best") : NaN) \
           with lines lw 2 lc rgb selcol(i) title sprintf("n = %d", i == 1 ? sel1 : i == 2 ? sel2 : sel3), \
       for [i=1:3] fc using (column("t")):(column("interface") == (i == 1 ? sel1 : i == 2 ? sel2 : sel3) ? column("L_baseline") : NaN) \
           with lines lw 1.5 dt 2 lc rgb selcol(i) notitle
  unset arrow 1
  unset arrow 2
  unset grid
  unset multiplot
  unset output
}
