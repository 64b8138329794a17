# drift.gp: the Lagrangian drift of tracers over a period (docs/model.md
# section 13), from `bacillaria evolve ... --tracers GRID --out DIR`
# (scripts/make-drift-figure): DIR/drift.csv (columns read by name, checked
# first by columns.gp: x, z the tracer's start, dx, dz its displacement
# over period 1, L_c). One arrow a tracer in the x-z plane, all `cell`
# long (0.8 of the grid's spacing) in the drift's direction, coloured by its
# length on a log scale (drifts span decades: tracers the rods sweep move
# by L_c, those above by far less); the wall z = 0 drawn. What the mean-flow picture of the anchored
# colony (render --wall --mean-flow) cannot show: where fluid actually goes.
#   gnuplot -e "dir='screenshots/drift'; out='screenshots/drift.png'" assets/gnuplot/drift.gp
if (!exists("dir")) dir = "screenshots/drift"
if (!exists("out")) out = dir.".png"
if (!exists("cell")) cell = 0.125
if (!exists("what")) what = "the anchored colony, waveform 1:1:0,2:0.3:0, alpha 0.6, N_{/Symbol l} = 0.2"
gpdir = "."
do for [i = strlen(ARG0):1:-1] { if (ARG0[i:i] eq "/") { gpdir = ARG0[1:i-1]; break } }
call gpdir."/columns.gp" "drift.gp" dir."/drift.csv" "period x z dx dz" \
     "make it with scripts/make-drift-figure"
f = dir."/drift.csv"
set datafile separator ","
set datafile columnheaders
len(x, z) = sqrt(x * x + z * z)
stats f using (len(column("dx"), column("dz"))) nooutput
dmax = STATS_max > 0 ? STATS_max : 1
dmin = STATS_min > 0 ? STATS_min : dmax * 1e-6
ux(x, z) = len(x, z) > 0 ? 0.8 * cell * x / len(x, z) : 0
lg(x, z) = log10(len(x, z) > dmin ? len(x, z) : dmin)
set terminal pngcairo size 1300,720 font "DejaVu Sans,13"
set output out
set title sprintf("Drift of tracers over one period, in the plane y = 0\n%s\narrows: its direction; colour: its length, from %.2g to %.2g L_c", what, dmin, dmax)
set xlabel "x / L_c"
set ylabel "z / L_c (height above the wall)"
set size ratio -1
set grid lc rgb "#eeeeee"
set border lw 1.2
set cblabel "log_{10} of the drift a period / L_c"
set palette defined (0 "#fde725", 0.35 "#35b779", 0.7 "#31688e", 1 "#440154")
set cbrange [log10(dmin):log10(dmax)]
set object 1 rect from graph 0, first -0.12 to graph 1, first 0 fc rgb "#bbbbbb" fs solid noborder
set label 1 "wall z = 0" at graph 0.01, first -0.06 front font ",11" tc rgb "#000000"
set yrange [-0.12:*]
set offsets graph 0.03, graph 0.03, 0, graph 0.03
plot f using (column("x") - 0.5 * ux(column("dx"), column("dz"))): \
       (column("z") - 0.5 * ux(column("dz"), column("dx"))): \
       (ux(column("dx"), column("dz"))):(ux(column("dz"), column("dx"))): \
       (lg(column("dx"), column("dz"))) \
     with vectors head filled size screen 0.005,20 lw 1.6 lc palette notitle
