# stability.gp: the figure of `bacillaria bench --stability --out DIR`, where
# each method breaks, from DIR/stability_{euler,kernel,cg}.csv
# (src/cli/cmd_stability.c writes them and runs this script).
#   gnuplot -e "dir='DIR'" assets/gnuplot/stability.gp
# writes DIR/stability.png (pngcairo) and DIR/stability.pdf (pdfcairo).
# Panels:
#   (a) relative error of U_swim and of the net displacement D over a period
#       against the samples K: explicit Euler against the spectral quadrature
#       (docs/model.md section 5), with K^-1, K^-2, K^-3 guides;
#   (b) smallest eigenvalue of the mobility of a line of 20 blobs against the
#       spacing s/a, RPY and the singular Stokeslet (|lambda_min| on a log axis,
#       negative values drawn as open circles; shaded: Cholesky fails);
#   (c) RPY conditioning: forward error of the Cholesky solve next to
#       kappa_1 eps (left axis), kappa_1 itself on the right axis;
#   (d) CG iterations against the number of rods N, plain and preconditioned.
# Columns are read by their header names (columns.gp checks them first).
# Restyle freely; the numbers are in the CSVs.
if (!exists("dir")) dir = "screenshots"
fe = dir."/stability_euler.csv"
fk = dir."/stability_kernel.csv"
fc = dir."/stability_cg.csv"
gpdir = "."
do for [i = strlen(ARG0):1:-1] { if (ARG0[i:i] eq "/") { gpdir = ARG0[1:i-1]; break } }
hint = "bacillaria bench --stability --out DIR writes them"
call gpdir."/columns.gp" "stability.gp" fe "K err_U_euler err_U_quad err_D_euler err_D_quad" hint
call gpdir."/columns.gp" "stability.gp" fk "s_over_a lambda_min_rpy lambda_min_stokeslet fwd_err_rpy cond1_eps_rpy" hint
call gpdir."/columns.gp" "stability.gp" fc "nrods it_plain it_prec" hint
set datafile separator ","
set datafile columnheaders
eps = 2.220446049250313e-16

# Anchors of the guide lines (last rows of the Euler table).
stats fe using (column("K")) nooutput
Kmax = STATS_max
Kmin = STATS_min
stats fe using (column("K") == Kmax ? column("err_D_euler") : NaN) nooutput
eD = STATS_max
stats fe using (column("K") == Kmax ? column("err_U_euler") : NaN) nooutput
eU = STATS_max
stats fe using (column("K") == Kmax ? column("err_U_quad") : NaN) nooutput
eQ = STATS_max
# Where the Stokeslet's lambda_min changes sign (first negative on the grid).
stats fk using (column("lambda_min_stokeslet") < 0 ? column("s_over_a") : NaN) nooutput
s_fail = STATS_max

do for [fmt in "png pdf"] {
  if (fmt eq "png") {
    set terminal pngcairo size 1400,1000 font "DejaVu Sans,11" enhanced
  } else {
    set terminal pdfcairo size 14in,10in font "DejaVu Sans,11" enhanced
  }
  set output dir."/stability.".fmt
  set multiplot layout 2,2 title "bacillaria bench --stability: where each method breaks" font ",14"
  set grid
  set mxtics 10

  # (a) -------------------------------------------------------------------
  set title "(a) one period from K body-frame samples, default scene (N = 16, L_r/h = 8.7)"
  set logscale xy
  set xlabel "samples per period K"
  set ylabel "relative error against K_{ref} = 1024"
  set xrange [Kmin / 1.2 : Kmax * 1.35]
  set yrange [1e-9 : 1]
  set format y "10^{%L}"
  set xtics (8, 16, 32, 64, 128, 256, 512)
  set key bottom left box opaque font ",10"
  g = 0.3  # guides drawn a factor g below the data they follow
  set label 11 "K^{-1}" at first Kmax * 1.05, first g * eD left font ",9" tc rgb "gray20"
  set label 12 "K^{-2}" at first Kmax * 1.05, first g * eU left font ",9" tc rgb "gray20"
  set label 13 "K^{-3}" at first Kmax * 1.05, first g * eQ left font ",9" tc rgb "gray20"
  plot fe using (column("K")):(column("err_D_euler")) with linespoints lw 2 pt 7 lc rgb "#d62728" title "Euler, net displacement D", \
       fe using (column("K")):(column("err_U_euler")) with linespoints lw 2 pt 5 dt 2 lc rgb "#d62728" title "Euler, U_{swim}", \
       fe using (column("K")):(column("err_D_quad")) with linespoints lw 2 pt 7 lc rgb "#1f77b4" title "quadrature, D", \
       fe using (column("K")):(column("err_U_quad")) with linespoints lw 2 pt 5 dt 2 lc rgb "#1f77b4" title "quadrature, U_{swim}", \
       [x=24:Kmax] g * eD * Kmax / x with lines lw 1.5 dt 3 lc rgb "gray20" title "slopes K^{-1}, K^{-2}, K^{-3}", \
       [x=24:Kmax] g * eU * (Kmax / x)**2 with lines lw 1.5 dt 3 lc rgb "gray20" notitle, \
       [x=48:Kmax] g * eQ * (Kmax / x)**3 with lines lw 1.5 dt 3 lc rgb "gray20" notitle
  unset label 11
  unset label 12
  unset label 13
  unset xtics
  set xtics
  unset xrange

  # (b) -------------------------------------------------------------------
  set title "(b) line of 20 blobs, a = 1: smallest eigenvalue of the mobility"
  set logscale xy
  set xlabel "blob spacing s / a"
  set ylabel "|{/Symbol l}_{min}|  (1 / ({/Symbol m} a))"
  set xrange [0.009 : 4.4]
  set yrange [1e-5 : 100]
  set xtics (0.01, 0.03, 0.1, 0.3, 1, 2, 4)
  set object 1 rect from graph 0, graph 0 to first s_fail, graph 1 behind fc rgb "#fde0dd" fs solid 1.0 noborder
  set label 1 sprintf("Stokeslet: indefinite, Cholesky fails\n(grid s/a = 4, 3.95, ...: first at s = %.2f a)", s_fail) \
      at first 0.011, first 30 left font ",10"
  set key bottom right box opaque font ",10"
  plot fk using (column("s_over_a")):(column("lambda_min_rpy")) with linespoints lw 2 pt 7 ps 0.6 lc rgb "#1f77b4" title "RPY ({/Symbol l}_{min} > 0)", \
       fk using (column("s_over_a")):(column("lambda_min_stokeslet") > 0 ? column("lambda_min_stokeslet") : NaN) with linespoints lw 2 pt 7 ps 0.6 lc rgb "#d62728" title "Stokeslet, {/Symbol l}_{min} > 0", \
       fk using (column("s_over_a")):(column("lambda_min_stokeslet") < 0 ? -column("lambda_min_stokeslet") : NaN) with linespoints lw 2 pt 6 ps 0.8 dt 2 lc rgb "#d62728" title "Stokeslet, {/Symbol l}_{min} < 0 (magnitude)"
  unset object 1
  unset label 1

  # (c) -------------------------------------------------------------------
  set title "(c) RPY mobility of the same line: conditioning and the Cholesky solve"
  set logscale xy
  set logscale y2
  set xlabel "blob spacing s / a"
  set ylabel "relative forward error ||x̂ - x||_∞ / ||x||_∞"
  set y2label "{/Symbol k}_1 (1-norm condition number, dpocon)"
  ylo = 1e-16; yhi = 1e-10
  set yrange [ylo : yhi]
  set y2range [ylo / eps : yhi / eps]  # kappa_1 = (kappa_1 eps) / eps: one curve reads on both
  set y2tics format "10^{%L}"
  set ytics nomirror
  set key top right box opaque font ",10"
  plot fk using (column("s_over_a")):(column("cond1_eps_rpy")) with lines lw 2 lc rgb "#2ca02c" title "{/Symbol k}_1 {/Symbol e} (right axis: {/Symbol k}_1)", \
       fk using (column("s_over_a")):(column("fwd_err_rpy")) with points pt 7 ps 0.7 lc rgb "#1f77b4" title "forward error of the solve"
  unset y2range
  unset y2tics
  unset y2label
  unset logscale y2
  set ytics mirror
  unset xrange
  set xtics

  # (d) -------------------------------------------------------------------
  set title "(d) CG on the planar colony mobility, tol 10^{-8}, 4 right-hand sides"
  set logscale x
  unset logscale y
  set xlabel "number of rods N (16 blobs each, L_r/h = 8.7)"
  set ylabel "CG iterations (slowest right-hand side)"
  set format y "%g"
  set xrange [3.5 : 72]
  set yrange [0 : 100]
  set xtics (4, 8, 16, 32, 64)
  set key bottom right box opaque font ",10"
  plot fc using (column("nrods")):(column("it_plain")) with linespoints lw 2 pt 7 lc rgb "#d62728" title "plain CG", \
       fc using (column("nrods")):(column("it_prec")) with linespoints lw 2 pt 5 lc rgb "#1f77b4" title "rod block-diagonal preconditioner", \
       fc using (column("nrods")):(column("it_plain")):(sprintf("%d", column("it_plain"))) with labels offset 0,1 font ",9" notitle, \
       fc using (column("nrods")):(column("it_prec")):(sprintf("%d", column("it_prec"))) with labels offset 0,1 font ",9" notitle
  unset multiplot
  unset output
  unset xrange
  unset yrange
  set format y "% h"
}
