# evolve_wall.gp: a colony above the wall in time (docs/model.md section
# 13), from `bacillaria evolve --above-wall --centre 0,0,H ... --out
# DIR/hH` for each start height H (scripts/make-evolve-wall-figure):
# DIR/hH/trajectory.csv (columns read by name, checked first by columns.gp:
# t in T, z in L_c, the quaternion qw qx qy qz). Two panels against t: the
# centre's height above the wall, and the tilt of the colony's plane (the
# body's x-z plane) against the wall, acos |n . e_z| with n = R e_y, in
# degrees (0 lying flat, 90 standing).
# runs: the folders under DIR ("h1 h2 h4 standing"); nl: N_lambda for the
# title.
#   gnuplot -e "dir='screenshots/evolve_wall'; out='screenshots/evolve_wall.png'" assets/gnuplot/evolve_wall.gp
if (!exists("dir")) dir = "screenshots/evolve_wall"
if (!exists("out")) out = dir.".png"
if (!exists("runs")) runs = "h1 h2 h4 standing"
if (!exists("nl")) nl = "0.2"
gpdir = "."
do for [i = strlen(ARG0):1:-1] { if (ARG0[i:i] eq "/") { gpdir = ARG0[1:i-1]; break } }
do for [R in runs] {
    call gpdir."/columns.gp" "evolve_wall.gp" dir."/".R."/trajectory.csv" \
         "t body z qw qx qy qz" "make it with scripts/make-evolve-wall-figure"
}
f(R) = dir."/".R."/trajectory.csv"
label(R) = R eq "standing" ? "standing" : sprintf("flat at %s L_c", R[2:])
# n_z = (R e_y)_z = 2 (qy qz + qw qx)
tilt(w, x, y, z) = acos(abs(2 * (y * z + w * x)) > 1 ? 1 : abs(2 * (y * z + w * x))) * 180 / pi
colours = "#1f77b4 #d62728 #2ca02c #9467bd #ff7f0e"
set datafile separator ","
set datafile columnheaders
set terminal pngcairo size 1200,900 font "DejaVu Sans,13"
set output out
set multiplot layout 2,1 title sprintf("The default colony above the wall, starting flat or standing on it (N = 16, L_r/h = 8.7, N_{/Symbol l} = %s, alpha = 0.84)\nrkck, tol 1e-6; the repulsion's defaults", nl) font ",14"
set grid lc rgb "#dddddd"
set border lw 1.2
set key outside right top box opaque title "start"
set xlabel "t / T"
set title "(a) the centre's height above the wall"
set ylabel "height of the centre / L_c"
set yrange [0:*]
plot for [i = 1:words(runs)] f(word(runs, i)) using (column("t")):(column("z")) \
     with lines lw 2.5 lc rgb word(colours, i) title label(word(runs, i))
set title "(b) the tilt of its plane against the wall (0 flat, 90 standing)"
set ylabel "tilt of its plane / degrees"
set yrange [-3:93]
set ytics 15
plot for [i = 1:words(runs)] f(word(runs, i)) \
     using (column("t")):(tilt(column("qw"), column("qx"), column("qy"), column("qz"))) \
     with lines lw 2.5 lc rgb word(colours, i) title label(word(runs, i))
unset multiplot
