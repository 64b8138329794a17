# turning.gp: the centre-of-mass path over many periods for several
# waveforms (docs/model.md section 9), from `bacillaria run --waveform W
# --periods P --out DIR` (scripts/make-turning-figure): DIR/NAME/path.csv
# (columns read by name, checked first by columns.gp: t in periods, com_x,
# com_z in L_c) and DIR/NAME/summary.json (dtheta, rad a period, and
# R_circle, L_c, for the key).
#   gnuplot -e "dir='screenshots/turning'; out='screenshots/turning.png'" assets/gnuplot/turning.gp
# Odd harmonics keep the half-period symmetry and swim straight; an even
# harmonic turns the colony by dtheta a period, onto a circle.
if (!exists("dir")) dir = "screenshots/turning"
if (!exists("out")) out = dir.".png"
gpdir = "."
do for [i = strlen(ARG0):1:-1] { if (ARG0[i:i] eq "/") { gpdir = ARG0[1:i-1]; break } }
# the waveforms; each one's folder is its name with ':' -> '_', ',' -> '-'
# (as scripts/make-turning-figure names them)
waves = "1:1:0 1:1:0,3:0.3:40 1:1:0,2:0.3:45 1:1:0,2:0.3:-45"
folder(w) = system(sprintf("echo '%s' | tr ':,' '_-'", w))
names = ""
do for [w in waves] { names = names.folder(w)." " }
do for [n in names] {
    call gpdir."/columns.gp" "turning.gp" dir."/".n."/path.csv" "t com_x com_z" \
         "make it with scripts/make-turning-figure"
}
# a number of DIR/NAME/summary.json (its first "key": value), or NaN for null
jnum(n, key) = real(system(sprintf("sed -n 's/^ *\"%s\": *\\([-+0-9.eE]*\\).*/\\1/p' '%s/%s/summary.json' | head -n 1 | sed 's/^$/NaN/'", key, dir, n)))
# the key of waveform i: straight, or its turn a period and the circle's radius
keyof(i) = jnum(word(names, i), "dtheta") == 0 ? sprintf("%s: straight, d{/Symbol q} 0", word(waves, i)) : \
           sprintf("%s: d{/Symbol q} %.3f rad a period, R %.2f L_c", word(waves, i), \
                   jnum(word(names, i), "dtheta"), jnum(word(names, i), "R_circle"))
p(i) = dir."/".word(names, i)."/path.csv"
set datafile separator ","
set datafile columnheaders
set terminal pngcairo size 1000,900 font "DejaVu Sans,13"
set output out
set title "Centre-of-mass path over 16 periods, by waveform\nN = 16, L_r/h = 8.7, N_{/Symbol l} = 0.2, alpha = 0.6, standard quality"
set xlabel "x / L_c (lab frame)"
set ylabel "z / L_c (lab frame)"
set size ratio -1
set grid lc rgb "#dddddd"
set key inside right bottom box opaque spacing 1.3
set xrange [-6:10]
set yrange [-8:4]
set border lw 1.2
# a dot at the end of every period (t an integer)
whole(t) = abs(t - floor(t + 0.5)) < 1e-9
plot p(1) using (column("com_x")):(column("com_z")) with lines lw 2.5 lc rgb "#1f77b4" \
       title keyof(1), \
     p(2) using (column("com_x")):(column("com_z")) with lines lw 2.5 lc rgb "#2ca02c" \
       title keyof(2), \
     p(3) using (column("com_x")):(column("com_z")) with lines lw 2.5 lc rgb "#d62728" \
       title keyof(3), \
     p(4) using (column("com_x")):(column("com_z")) with lines lw 2.5 dt 2 lc rgb "#9467bd" \
       title keyof(4), \
     p(3) using (column("com_x")):(whole(column("t")) ? column("com_z") : NaN) \
       with points pt 7 ps 0.9 lc rgb "#d62728" title "  (one dot a period)"
