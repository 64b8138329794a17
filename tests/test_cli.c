/*
 * test_cli.c: the real program, run as a user runs it (build/bacillaria,
 * or $BAC_BIN). Every bad input of issue 2 gives a one-line error naming
 * the flag (or file, line and key) and the value, and exit status 2; a
 * numerical failure gives exit status 3 and no number; nothing already
 * written is lost; a good run writes summary.json (every key) and
 * timeseries.csv (one row per sample, 13 columns); bad --units texts are
 * refused like bad flags (test_units.c checks the SI numbers); --body
 * flagellum runs and sweeps, and the commands that only know the colony
 * refuse it; every gnuplot script of assets/gnuplot draws from a real
 * folder and refuses a folder of the other kind (issue 20).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <fcntl.h>
#include <jansson.h>

#include "io/png.h"
#include "study/optimize.h"
#include "test_util.h"
#include "model/scene.h"
#include "model/kinds.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static const char *bin(void)
{
    const char *b = getenv("BAC_BIN");
    return b ? b : "build/bacillaria";
}

typedef struct {
    int status;
    char out[65536];
    char err[8192];
} result;

static void drain(int fd, char *buf, size_t cap)
{
    size_t n = 0;
    ssize_t r;
    while ((r = read(fd, buf + n, cap - 1 - n)) > 0 && n < cap - 1)
        n += (size_t)r;
    buf[n] = '\0';
}

/* Run argv[0] (a path, or a name found on PATH) with argv, capture stdout
 * and stderr. */
static void spawn(result *res, char *const *argv)
{
    char tout[] = "/tmp/bac_cli_outXXXXXX", terr[] = "/tmp/bac_cli_errXXXXXX";
    int fo = mkstemp(tout), fe = mkstemp(terr);
    assert_true(fo >= 0 && fe >= 0);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        dup2(fo, 1);
        dup2(fe, 2);
        execvp(argv[0], argv);
        _exit(127);
    }
    int st;
    waitpid(pid, &st, 0);
    res->status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    lseek(fo, 0, SEEK_SET);
    lseek(fe, 0, SEEK_SET);
    drain(fo, res->out, sizeof res->out);
    drain(fe, res->err, sizeof res->err);
    close(fo);
    close(fe);
    unlink(tout);
    unlink(terr);
}

/* Run bin() with args (NULL-terminated), capture stdout and stderr. */
static void run(result *res, const char *const *args)
{
    char *argv[64];
    int n = 0;
    argv[n++] = (char *)bin();
    for (; args[n - 1] && n < 63; n++)
        argv[n] = (char *)args[n - 1];
    argv[n] = NULL;
    spawn(res, argv);
}

static int one_line(const char *s)
{
    const char *nl = strchr(s, '\n');
    return nl && nl[1] == '\0';
}

/* Exit status 2, one line on stderr containing every needle, nothing on
 * stdout. */
static void expect_bad(const char *const *args, const char *n1, const char *n2)
{
    result r;
    run(&r, args);
    if (r.status != 2 || !one_line(r.err) || (n1 && !strstr(r.err, n1)) ||
        (n2 && !strstr(r.err, n2)) || r.out[0]) {
        print_error("args '%s ...': status %d, stderr '%s', stdout '%.80s'; want 2 and '%s' '%s'\n",
                    args[1] ? args[1] : "", r.status, r.err, r.out, n1 ? n1 : "",
                    n2 ? n2 : "");
        fail();
    }
}

#define BAD(n1, n2, ...) expect_bad((const char *const[]){"run", __VA_ARGS__, NULL}, n1, n2)

static const char *tmpdir(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "/tmp/bac_cli_%d_%s", (int)getpid(), name);
    return buf;
}

static void test_bad_flags(void **state)
{
    (void)state;
    BAD("--nrods", "got 1", "--nrods", "1");
    BAD("--aspect", "0", "--aspect", "0");
    BAD("--aspect", "nan", "--aspect", "nan");
    BAD("--nlambda", "abc", "--nlambda", "abc");
    BAD("--amplitude", "1.5", "--amplitude", "1.5");
    BAD("overlap", NULL, "--amplitude", "1.5");
    BAD("--samples", "got 1", "--samples", "1");
    BAD("--blob-radius", "0", "--blob-radius", "0");
    BAD("--blob-radius", "-1", "--blob-radius", "-1");
    BAD("--blob-spacing", "0", "--blob-spacing", "0");
    BAD("--blob-spacing", "-0.5", "--blob-spacing", "-0.5");
    BAD("--blobs-per-rod", "0.5", "--blobs-per-rod", "0.5");
    /* centre line longer than the rod: (20 - 1) * 1 = 19 > 8.7 */
    BAD("longer than the rod", "blob-spacing 1", "--blobs-per-rod", "20", "--blob-spacing", "1");
    BAD("unknown flag", "--frobnicate", "--frobnicate");
    BAD("needs a value", "--nrods", "--nrods");
    BAD("--format", "xml", "--format", "xml");
    BAD("unexpected argument", "extra", "extra");
    BAD("--threads", "0", "--threads", "0");
    /* a scene whose matrix cannot fit in memory is refused before any allocation */
    BAD("memory", "200000 blobs", "--nrods", "1000", "--aspect", "100", "--solver", "dense");
    BAD("--solver", "lu", "--solver", "lu");
    BAD("--tol", "0.5", "--tol", "0.5");
    /* issue 13: one number grammar; conflicting flags are refused */
    BAD("not a decimal number", "0x10", "--aspect", "0x10");
    BAD("not an integer", "0x10", "--nrods", "0x10");
    expect_bad((const char *const[]){"render", "--time", "0.3", "--chronophotograph", NULL},
               "--chronophotograph or --time", NULL);
    expect_bad((const char *const[]){"bench", "--pareto", "--stability", NULL}, "one study",
               NULL);
    /* issue 13: a failed run makes no folders; a file's folder must exist */
    char fig[256], tab[300];
    tmpdir(fig, sizeof fig, "figs_never");
    expect_bad((const char *const[]){"figures", "--from", "/nonexistent", "--out", fig, NULL},
               "no figure can be drawn", NULL);
    assert_true(access(fig, F_OK) != 0);
    expect_bad((const char *const[]){"figures", "--from", "", "--out", fig, NULL}, "--from",
               "empty");
    snprintf(tab, sizeof tab, "%s/sub/table.csv", fig);
    expect_bad((const char *const[]){"calibrate", "--table", tab, NULL}, "No such file", NULL);
    assert_true(access(fig, F_OK) != 0);
    expect_bad((const char *const[]){"frobnicate", NULL}, "unknown command", "frobnicate");
}

/* --units (issue 11): every bad text is refused before any solve, one line
 * naming the key or the value, exit status 2. */
static void test_bad_units(void **state)
{
    (void)state;
    BAD("--units", "empty", "--units", "");
    BAD("--units", "empty", "--units", "  ");
    BAD("--units", "period (s) missing", "--units", "mu=1e-3,h=6e-6");
    BAD("--units", "mu (Pa s) missing", "--units", "h=6e-6,period=20");
    BAD("unknown key 'nu'", "mu, h, period", "--units", "nu=1e-6,h=6e-6,period=20");
    BAD("unknown key 'T'", NULL, "--units", "mu=1e-3,h=6e-6,T=20");
    BAD("--units", "mu given twice", "--units", "mu=1e-3,mu=1e-3,h=6e-6,period=20");
    BAD("--units", "h must be > 0 (m), got -6e-6", "--units", "mu=1e-3,h=-6e-6,period=20");
    BAD("--units", "period must be > 0 (s), got 0", "--units", "mu=1e-3,h=6e-6,period=0");
    BAD("--units mu", "not a number: 'water'", "--units", "mu=water,h=6e-6,period=20");
    BAD("--units mu", "not a number: '1e-3Pa'", "--units", "mu=1e-3Pa,h=6e-6,period=20");
    BAD("--units h", "not a number: ''", "--units", "mu=1e-3,h=,period=20");
    BAD("--units period", "not a finite number: 'inf'", "--units", "mu=1e-3,h=6e-6,period=inf");
    BAD("--units mu", "not a finite number: 'nan'", "--units", "mu=nan,h=6e-6,period=20");
    BAD("--units", "'mu' is not KEY=VALUE", "--units", "mu,h=6e-6,period=20");
    BAD("--units", "empty item", "--units", "mu=1e-3,,h=6e-6,period=20");
    BAD("--units", "empty item", "--units", "mu=1e-3,h=6e-6,period=20,");
    BAD("needs a value", "--units", "--units");
}

/* render and movie: bad sizes, an unwritable folder and a missing ffmpeg
 * are refused before any work, exit 2, one line. */
static void test_render_bad_input(void **state)
{
    (void)state;
    expect_bad((const char *const[]){"render", "--size", "0x0", NULL}, "--size", "0x0");
    expect_bad((const char *const[]){"render", "--size", "100000x100000", NULL}, "--size",
               "100000");
    expect_bad((const char *const[]){"movie", "--size", "abc", "--out", "/tmp/x.mp4", NULL},
               "--size", "abc");
    expect_bad((const char *const[]){"render", "--time", "0", "--out", "/proc/bacillaria", NULL},
               "output", "/proc/bacillaria");
    expect_bad((const char *const[]){"render", "--frames", "0", NULL}, "--frames", "0");
    expect_bad((const char *const[]){"movie", "--grid", "nlambda=a", "--out", "/tmp/x.mp4", NULL},
               "--grid", "nlambda=a");
    expect_bad((const char *const[]){"movie", NULL}, "--out", NULL);
    /* issue 14: --fps, --color-max, and --grid for any numeric scene
     * parameter, its values checked by the scene table */
    expect_bad((const char *const[]){"movie", "--fps", "0", "--out", "/tmp/x.mp4", NULL},
               "--fps", "0");
    expect_bad((const char *const[]){"movie", "--fps", "121", "--out", "/tmp/x.mp4", NULL},
               "--fps", "121");
    expect_bad((const char *const[]){"render", "--color-max", "0", NULL}, "--color-max", "0");
    expect_bad((const char *const[]){"movie", "--color-max", "-1", "--out", "/tmp/x.mp4", NULL},
               "--color-max", "-1");
    expect_bad((const char *const[]){"movie", "--grid", "nrods=10,1", "--out", "/tmp/x.mp4",
                                     NULL},
               "--grid", "nrods must be >= 2");
    expect_bad((const char *const[]){"movie", "--grid", "wall=1", "--out", "/tmp/x.mp4", NULL},
               "--grid", "not a numeric scene parameter");
    expect_bad((const char *const[]){"movie", "--grid", "nosuch=1", "--out", "/tmp/x.mp4", NULL},
               "--grid", "nosuch");
    expect_bad((const char *const[]){"movie", "--grid", "aspect=1,2,3,4,5,6,7,8,9", "--out",
                                     "/tmp/x.mp4", NULL},
               "--grid", "at most 8");
    /* ffmpeg missing: PATH without it */
    const char *old = getenv("PATH");
    char *saved = old ? strdup(old) : NULL;
    setenv("PATH", "/nonexistent", 1);
    expect_bad((const char *const[]){"movie", "--out", "/tmp/x.mp4", NULL}, "ffmpeg", NULL);
    if (saved) {
        setenv("PATH", saved, 1);
        free(saved);
    }
}

/* A small frame renders headless and reads back with the asked size. */
static void test_render_small_frame(void **state)
{
    (void)state;
    char dir[256], png[300];
    snprintf(dir, sizeof dir, "/tmp/bac_cli_%d_render", (int)getpid());
    snprintf(png, sizeof png, "%s/frame.png", dir);
    result r;
    run(&r, (const char *const[]){"render", "--nrods", "4", "--aspect", "3", "--time", "0.25",
                                  "--size", "96x64", "--out", dir, NULL});
    if (r.status != 0)
        print_error("render: status %d, stderr %s\n", r.status, r.err);
    assert_int_equal(r.status, 0);
    int w = 0, h = 0;
    unsigned char *px = NULL;
    bac_err err;
    assert_int_equal(bac_png_read_rgba(png, &w, &h, &px, &err), BAC_OK);
    assert_int_equal(w, 96);
    assert_int_equal(h, 64);
    free(px);
    unlink(png);
    rmdir(dir);
}

/* figures: every figure from the five data folders (tiny sweeps at preview
 * here), PNG and PDF, the chronophotograph and the map's region; bad input
 * exits 2. */
static void test_figures(void **state)
{
    (void)state;
    char d[128], fig[160], path[320], sub[200];
    snprintf(d, sizeof d, "/tmp/bac_cli_%d_figdata", (int)getpid());
    snprintf(fig, sizeof fig, "%s/out", d);
    result r;
    const char *const sweeps[][14] = {
        {"--nlambda", "0:1:0.5", "--nrods", "5,16", "--aspect", "8.7", NULL},
        {"--nlambda", "0:1:0.5", "--nrods", "16", "--series", "all", NULL},
        {"--nlambda", "0:1:0.5", "--nrods", "6", "--aspect", "2.2,8.7", NULL},
        {"--body", "flagellum", "--nlambda", "0:1:0.5", "--nrods", "20", NULL},
        {"--optimize", "--eta-only", "--nrods", "6,8", "--aspect", "2.2,4,8.7", NULL},
    };
    const char *subs[] = {"sweep", "series", "aspect", "flagellum", "map"};
    for (int i = 0; i < 5; i++) {
        const char *a[24];
        int k = 0;
        a[k++] = "sweep";
        for (int j = 0; sweeps[i][j]; j++)
            a[k++] = sweeps[i][j];
        snprintf(sub, sizeof sub, "%s/%s", d, subs[i]);
        a[k++] = "--quality";
        a[k++] = "preview";
        a[k++] = "--out";
        a[k++] = sub;
        a[k] = NULL;
        run(&r, a);
        assert_int_equal(r.status, 0);
    }
    run(&r, (const char *const[]){"figures", "--from", d, "--quality", "preview", "--out", fig,
                                  NULL});
    if (r.status != 0)
        print_error("figures: %s\n", r.err);
    assert_int_equal(r.status, 0);
    const char *names[] = {"fig1_omega_max.png", "fig2_u_swim.pdf", "fig3_decomposition.png",
                           "fig4_eta.pdf", "fig4_aspect.png", "fig4_map.png",
                           "fig4_map.pdf", "fig3_chronophotograph.png"};
    for (int i = 0; i < 8; i++) {
        struct stat sb;
        snprintf(path, sizeof path, "%s/%s", fig, names[i]);
        assert_int_equal(stat(path, &sb), 0);
        assert_true(sb.st_size > 1000);
    }
    /* the region: one row per N, the best cell inside its own band */
    snprintf(path, sizeof path, "%s/map/region.csv", d);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char line[512];
    assert_non_null(fgets(line, sizeof line, f));
    int rows = 0;
    while (fgets(line, sizeof line, f)) {
        int n, in;
        double e, pbest, nl, lo, hi, mean, sd;
        assert_int_equal(sscanf(line, "%d,%lf,%lf,%lf,%lf,%lf,%d,%lf,%lf", &n, &e, &pbest, &nl,
                                &lo, &hi, &in, &mean, &sd),
                         9);
        assert_true(lo <= pbest && pbest <= hi && in >= 1 && sd >= 0 && e > 0);
        rows++;
    }
    fclose(f);
    assert_int_equal(rows, 2);
    expect_bad((const char *const[]){"figures", NULL}, "--out", NULL);
    expect_bad((const char *const[]){"figures", "--from", "/nonexistent", "--out", fig, NULL},
               "no figure can be drawn", "/nonexistent");
    expect_bad((const char *const[]){"figures", "--quality", "best", "--out", fig, NULL},
               "--quality", "best");
    /* issue 14: any sweep folder draws what it supports and lists the rest */
    char one[200], fig1[220], cmd[700];
    snprintf(one, sizeof one, "%s/sweep", d);
    snprintf(fig1, sizeof fig1, "%s/out_one", d);
    run(&r, (const char *const[]){"figures", "--from", one, "--out", fig1, NULL});
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.out, "fig2_u_swim fig4_eta (.png, .pdf)"));
    assert_non_null(strstr(r.out, "preview quality"));
    assert_non_null(strstr(r.err, "not drawn: fig1_omega_max (no series/ data"));
    assert_non_null(strstr(r.err, "not drawn: fig4_map (no map/ data"));
    snprintf(path, sizeof path, "%s/fig2_u_swim.png", fig1);
    assert_int_equal(access(path, R_OK), 0);
    snprintf(path, sizeof path, "%s/fig1_omega_max.png", fig1);
    assert_true(access(path, F_OK) != 0);
    /* one figure set, one quality: a standard folder among preview ones */
    snprintf(sub, sizeof sub, "%s/aspect", d);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", sub);
    assert_int_equal(system(cmd), 0);
    run(&r, (const char *const[]){"sweep", "--nlambda", "0,1", "--nrods", "4", "--aspect",
                                  "2.2,8.7", "--out", sub, NULL});
    assert_int_equal(r.status, 0);
    snprintf(fig1, sizeof fig1, "%s/out_mixed", d);
    expect_bad((const char *const[]){"figures", "--from", d, "--out", fig1, NULL},
               "mix qualities", "standard");
    assert_true(access(fig1, F_OK) != 0);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", d);
    assert_int_equal(system(cmd), 0);
}


/* gnuplot -e EXPR assets/gnuplot/SCRIPT, as a user draws a figure. */
static void gnuplot(result *r, const char *script, const char *expr)
{
    char path[128];
    snprintf(path, sizeof path, "assets/gnuplot/%s", script);
    char *argv[] = {"gnuplot", "-e", (char *)expr, path, NULL};
    spawn(r, argv);
}

/* SCRIPT drew PNG: exit 0, nothing on stderr, a PNG of w x h pixels. */
static void expect_drawn(const char *script, const char *expr, const char *png, int w, int h)
{
    result r;
    unlink(png);
    gnuplot(&r, script, expr);
    if (r.status != 0 || r.err[0])
        print_error("gnuplot %s (%s): status %d, stderr '%s'\n", script, expr, r.status, r.err);
    assert_int_equal(r.status, 0);
    assert_string_equal(r.err, "");
    int pw = 0, ph = 0;
    unsigned char *px = NULL;
    bac_err err;
    assert_int_equal(bac_png_read_rgba(png, &pw, &ph, &px, &err), BAC_OK);
    assert_int_equal(pw, w);
    assert_int_equal(ph, h);
    free(px);
}

/* SCRIPT refused its data: exit 2, one line on stderr with both needles,
 * and no picture. */
static void expect_refused(const char *script, const char *expr, const char *png,
                           const char *n1, const char *n2)
{
    result r;
    unlink(png);
    gnuplot(&r, script, expr);
    if (r.status != 2 || !one_line(r.err) || !strstr(r.err, n1) || (n2 && !strstr(r.err, n2)))
        print_error("gnuplot %s (%s): status %d, stderr '%s'; want 2 and '%s' '%s'\n", script,
                    expr, r.status, r.err, n1, n2 ? n2 : "");
    assert_int_equal(r.status, 2);
    assert_true(one_line(r.err));
    assert_non_null(strstr(r.err, n1));
    if (n2)
        assert_non_null(strstr(r.err, n2));
    assert_true(access(png, F_OK) != 0);
}

/* Issue 20: every gnuplot script reads its columns by name and draws from a
 * real folder (free and --wall runs, turning paths, pumping sweeps at
 * preview; the committed bench CSVs for stability and pareto); a folder of
 * the other kind (a free run's for the wall script, a --wall run's for the
 * free one, a free sweep for the pumping figure) is refused with one line
 * naming the missing columns and the script to use, and no picture. */
static void write_file(const char *path, const char *text);

static void test_gnuplot_scripts(void **state)
{
    (void)state;
    char d[128], sub[200], png[240], expr[700], cmd[700];
    tmpdir(d, sizeof d, "gnuplot");
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s'", d, d);
    assert_int_equal(system(cmd), 0);
    result r;
    /* the time series of a free and an anchored run */
    snprintf(sub, sizeof sub, "%s/free", d);
    run(&r, (const char *const[]){"run", "--quality", "preview", "--out", sub, NULL});
    assert_int_equal(r.status, 0);
    snprintf(sub, sizeof sub, "%s/wall", d);
    run(&r, (const char *const[]){"run", "--wall", "--quality", "preview", "--out", sub, NULL});
    assert_int_equal(r.status, 0);
    snprintf(png, sizeof png, "%s/free/timeseries.png", d);
    snprintf(expr, sizeof expr, "dir='%s/free'", d);
    expect_drawn("timeseries.gp", expr, png, 1200, 900);
    snprintf(png, sizeof png, "%s/wall/timeseries.png", d);
    snprintf(expr, sizeof expr, "dir='%s/wall'", d);
    expect_drawn("timeseries_wall.gp", expr, png, 1200, 900);
    expect_refused("timeseries.gp", expr, png, "has no column U'_x", "timeseries_wall.gp");
    snprintf(png, sizeof png, "%s/free/timeseries.png", d);
    snprintf(expr, sizeof expr, "dir='%s/free'", d);
    expect_refused("timeseries_wall.gp", expr, png, "has no column Q,", "timeseries.gp");
    snprintf(png, sizeof png, "%s/none.png", d);
    snprintf(expr, sizeof expr, "dir='%s/none'; out='%s'", d, png);
    expect_refused("timeseries.gp", expr, png, "cannot read", "none/timeseries.csv");
    /* a colony above the wall in time (evolve), and a run's folder in its place */
    snprintf(sub, sizeof sub, "%s/evolve/h2", d);
    run(&r, (const char *const[]){"evolve", "--above-wall", "--centre", "0,0,2", "--orientation",
                                  "1,-1,0,0", "--nrods", "4", "--quality", "preview", "--steps",
                                  "4", "--out", sub, NULL});
    assert_int_equal(r.status, 0);
    snprintf(png, sizeof png, "%s/evolve.png", d);
    snprintf(expr, sizeof expr, "dir='%s/evolve'; runs='h2'; out='%s'", d, png);
    expect_drawn("evolve_wall.gp", expr, png, 1200, 900);
    snprintf(expr, sizeof expr, "dir='%s'; runs='h2'; out='%s'", d, png);
    expect_refused("evolve_wall.gp", expr, png, "cannot read", "h2/trajectory.csv");
    /* the drift of tracers around the anchored colony (evolve --wall --tracers) */
    char grid[240];
    snprintf(grid, sizeof grid, "%s/grid.csv", d);
    write_file(grid, "x,y,z\n-1,0,1.5\n0,0,1.5\n1,0,1.5\n-1,0,2\n0,0,2\n1,0,2\n");
    snprintf(sub, sizeof sub, "%s/drift", d);
    run(&r, (const char *const[]){"evolve", "--wall", "--nrods", "4", "--quality", "preview",
                                  "--steps", "4", "--tracers", grid, "--out", sub, NULL});
    assert_int_equal(r.status, 0);
    snprintf(png, sizeof png, "%s/drift.png", d);
    snprintf(expr, sizeof expr, "dir='%s/drift'; out='%s'", d, png);
    expect_drawn("drift.gp", expr, png, 1300, 720);
    snprintf(expr, sizeof expr, "dir='%s/free'; out='%s'", d, png);
    expect_refused("drift.gp", expr, png, "cannot read", "make-drift-figure");
    /* the turning paths: four waveforms, two periods each */
    const char *waves[] = {"1:1:0", "1:1:0,3:0.3:40", "1:1:0,2:0.3:45", "1:1:0,2:0.3:-45"};
    const char *folders[] = {"1_1_0", "1_1_0-3_0.3_40", "1_1_0-2_0.3_45", "1_1_0-2_0.3_-45"};
    for (int i = 0; i < 4; i++) {
        snprintf(sub, sizeof sub, "%s/turning/%s", d, folders[i]);
        run(&r, (const char *const[]){"run", "--waveform", waves[i], "--amplitude", "0.6",
                                      "--periods", "2", "--quality", "preview", "--out", sub,
                                      NULL});
        assert_int_equal(r.status, 0);
    }
    snprintf(png, sizeof png, "%s/turning.png", d);
    snprintf(expr, sizeof expr, "dir='%s/turning'", d);
    expect_drawn("turning.gp", expr, png, 1000, 900);
    /* the pumping sweeps (--wall), and a free sweep in their place */
    const char *const pump[][16] = {
        {"sweep", "--wall", "--amplitude", "0.6", "--nlambda", "0,0.2", "--harmonic-amplitude",
         "0.15,0.3", "--harmonic-phase", "0,90", "--quality", "preview", "--out", "nlambda", NULL},
        {"sweep", "--wall", "--amplitude", "0.6", "--wall-gap", "0,1", "--harmonic-amplitude",
         "0.3", "--harmonic-phase", "0", "--quality", "preview", "--out", "gap", NULL},
        {"sweep", "--amplitude", "0.6", "--nlambda", "0,0.2", "--harmonic-amplitude", "0.3",
         "--harmonic-phase", "0", "--quality", "preview", "--out", "free/nlambda", NULL},
    };
    for (int i = 0; i < 3; i++) {
        const char *a[16];
        int k = 0;
        for (; pump[i][k]; k++)
            a[k] = pump[i][k];
        snprintf(sub, sizeof sub, "%s/pumping/%s", d, pump[i][k - 1]);
        a[k - 1] = sub;
        a[k] = NULL;
        run(&r, a);
        if (r.status != 0)
            print_error("%s: %s\n", sub, r.err);
        assert_int_equal(r.status, 0);
    }
    snprintf(png, sizeof png, "%s/pumping.png", d);
    snprintf(expr, sizeof expr, "dir='%s/pumping'", d);
    expect_drawn("pumping.gp", expr, png, 1500, 620);
    snprintf(expr, sizeof expr, "dir='%s/pumping/free'; out='%s'", d, png);
    expect_refused("pumping.gp", expr, png, "has no column Q_mean, epsilon", "sweep --wall");
    /* stability and pareto: the CSVs bench wrote for screenshots/ */
    snprintf(cmd, sizeof cmd,
             "mkdir -p '%s/bench' && cp screenshots/stability_euler.csv "
             "screenshots/stability_kernel.csv screenshots/stability_cg.csv "
             "screenshots/pareto.csv '%s/bench/'",
             d, d);
    assert_int_equal(system(cmd), 0);
    snprintf(png, sizeof png, "%s/bench/stability.png", d);
    snprintf(expr, sizeof expr, "dir='%s/bench'", d);
    expect_drawn("stability.gp", expr, png, 1400, 1000);
    snprintf(png, sizeof png, "%s/bench/pareto.png", d);
    expect_drawn("pareto.gp", expr, png, 1500, 620);
    /* a table of the wrong kind in its place */
    snprintf(cmd, sizeof cmd, "cp '%s/bench/stability_euler.csv' '%s/bench/stability_cg.csv'", d,
             d);
    assert_int_equal(system(cmd), 0);
    snprintf(png, sizeof png, "%s/bench/stability.png", d);
    expect_refused("stability.gp", expr, png, "stability_cg.csv has no column nrods", NULL);
    /* gait.gp given a run's folder */
    snprintf(png, sizeof png, "%s/free/gait.png", d);
    snprintf(expr, sizeof expr, "dir='%s/free'", d);
    expect_refused("gait.gp", expr, png, "cannot read", "gait_curves.csv");
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", d);
    assert_int_equal(system(cmd), 0);
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static void test_scene_file_errors(void **state)
{
    (void)state;
    char path[256];
    tmpdir(path, sizeof path, "scene.ini");
    write_file(path, "[scene]\nnrods = 10\nnrod = 3\n");
    BAD(":3:", "nrod", "--scene", path);
    write_file(path, "[scene]\n# comment\nnrods = 1\n");
    BAD(":3:", "nrods", "--scene", path);
    write_file(path, "[scene]\naspect 4\n");
    BAD(":2:", "malformed", "--scene", path);
    BAD("cannot read", "/nonexistent/scene.ini", "--scene", "/nonexistent/scene.ini");
    unlink(path);
}

static void test_scene_file_then_flags(void **state)
{
    (void)state;
    char path[256];
    tmpdir(path, sizeof path, "good.ini");
    write_file(path, "[scene]\nnrods = 5\naspect = 3\nsamples = 8\n");
    result r;
    run(&r, (const char *const[]){"run", "--scene", path, "--nrods", "4", "--format", "json",
                                  NULL});
    assert_int_equal(r.status, 0);
    json_error_t je;
    json_t *j = json_loads(r.out, 0, &je);
    assert_non_null(j);
    assert_int_equal(json_integer_value(json_object_get(j, "nrods")), 4); /* flag after */
    assert_int_equal(json_integer_value(json_object_get(j, "samples")), 8); /* file */
    assert_true(json_real_value(json_object_get(j, "aspect")) == 3.0);
    json_decref(j);
    unlink(path);
}

static int file_equals(const char *path, const char *text)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    char buf[256] = {0};
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    return n == strlen(text) && !memcmp(buf, text, n);
}

static void test_output_files(void **state)
{
    (void)state;
    char dir[256], sj[300], ts[300];
    tmpdir(dir, sizeof dir, "out/nested");
    snprintf(sj, sizeof sj, "%s/summary.json", dir);
    snprintf(ts, sizeof ts, "%s/timeseries.csv", dir);
    result r;
    run(&r, (const char *const[]){"run", "--nrods", "4", "--aspect", "3", "--samples", "12",
                                  "--out", dir, NULL});
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.out, "U_swim"));

    json_error_t je;
    json_t *j = json_load_file(sj, 0, &je);
    assert_non_null(j);
    const char *keys[] = {"U_swim", "U_x", "U1_swim", "U2_swim", "eta", "P_swim", "P_pull",
                          "Omega_max", "nrods", "aspect", "nlambda", "amplitude", "samples",
                          "blobs_per_rod", "blob_radius", "blob_spacing", "wall_seconds"};
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        json_t *v = json_object_get(j, keys[i]);
        if (!v || !json_is_number(v)) {
            print_error("summary.json: key %s missing or not a number\n", keys[i]);
            fail();
        }
    }
    json_t *run_info = json_object_get(j, "run");
    assert_non_null(json_object_get(run_info, "version"));
    assert_non_null(json_object_get(run_info, "solver"));
    assert_non_null(json_object_get(run_info, "threads"));
    assert_true(json_number_value(json_object_get(j, "wall_seconds")) > 0.0);
    json_decref(j);

    FILE *f = fopen(ts, "r");
    assert_non_null(f);
    char line[4096];
    int rows = 0;
    assert_non_null(fgets(line, sizeof line, f));
    assert_string_equal(line, "t,U'_x,U'_z,Omega,theta,com_x,com_z,U1'_x,U1'_z,M_UOmega_x,"
                              "M_UOmega_z,gamma_dot,P\n");
    while (fgets(line, sizeof line, f)) {
        int commas = 0;
        for (char *c = line; *c; c++)
            commas += *c == ',';
        assert_int_equal(commas, 12);
        rows++;
    }
    fclose(f);
    assert_int_equal(rows, 12);

    /* Bad input afterwards: nothing written is lost or changed. */
    write_file(sj, "keep me\n");
    BAD("--nrods", "1", "--nrods", "1", "--out", dir);
    assert_true(file_equals(sj, "keep me\n"));
}

static void test_unwritable_output(void **state)
{
    (void)state;
    char file[256], sub[300];
    tmpdir(file, sizeof file, "plainfile");
    write_file(file, "x\n");
    BAD("output", file, "--samples", "4", "--out", file);
    snprintf(sub, sizeof sub, "%s/below", file);
    BAD("output", sub, "--samples", "4", "--out", sub);
    BAD("output", "/proc/bacillaria", "--samples", "4", "--out", "/proc/bacillaria");
    assert_true(file_equals(file, "x\n"));
    unlink(file);
}

/* Nearly coincident large blobs: the RPY matrix is positive definite in
 * exact arithmetic but not to round-off, Cholesky fails, and the program
 * says so (exit 3) instead of printing numbers. */
static void test_numerical_failure(void **state)
{
    (void)state;
    result r;
    run(&r, (const char *const[]){"run", "--nrods", "2", "--aspect", "2", "--blob-radius", "100",
                                  "--blobs-per-rod", "400", "--blob-spacing", "1e-12",
                                  "--samples", "4", NULL});
    assert_int_equal(r.status, 3);
    assert_true(one_line(r.err));
    assert_non_null(strstr(r.err, "numerical failure"));
    assert_non_null(strstr(r.err, "dpotrf"));
    assert_null(strstr(r.out, "U_swim"));

    /* The singular Stokeslet on the default scene: neighbouring rods are
     * one diameter apart, closer than the blobs' 2a; Cholesky fails. */
    run(&r, (const char *const[]){"run", "--kernel", "stokeslet", "--samples", "8", NULL});
    assert_int_equal(r.status, 3);
    assert_true(one_line(r.err));
    assert_non_null(strstr(r.err, "not positive definite"));
    assert_null(strstr(r.out, "U_swim"));
}

/* --sliding-law: every law of the registry runs as a user runs it, in text
 * (which names a law other than the default) and in JSON, exit 0; an
 * unknown law is refused with the registry's words. */
/* --track: a colony's own predicted path (run --periods 3, a turning
 * colony) read back as a measurement agrees with the prediction to
 * round-off (the comparison turns every period's displacement into the
 * colony's frame at its start: periods 2 and 3 are turned by dtheta and
 * 2 dtheta; measured 1e-16, asserted 1e-12); the same track in seconds and
 * metres with --units gives the same; a track whose lengths are scaled by
 * 1.1 is off by 0.1 of the displacement; bad tracks exit 2. */
static double track_number(const char *json, const char *key)
{
    json_error_t je;
    json_t *j = json_loads(json, 0, &je);
    assert_non_null(j);
    json_t *tr = json_object_get(j, "track");
    assert_non_null(tr);
    double v = json_number_value(json_object_get(tr, key));
    json_decref(j);
    return v;
}

static void test_track(void **state)
{
    (void)state;
    char dir[256], path[300], si[300], scaled[300];
    tmpdir(dir, sizeof dir, "track");
    snprintf(path, sizeof path, "%s/path.csv", dir);
    snprintf(si, sizeof si, "%s/si.csv", dir);
    snprintf(scaled, sizeof scaled, "%s/scaled.csv", dir);
    const char *scene[] = {"--waveform", "1:1:0,2:0.3:45", "--amplitude", "0.6", "--nrods", "8",
                           "--quality", "preview"};
    result r;
    run(&r, (const char *const[]){"run", scene[0], scene[1], scene[2], scene[3], scene[4],
                                  scene[5], scene[6], scene[7], "--periods", "3", "--out", dir,
                                  NULL});
    assert_int_equal(r.status, 0);
    /* the same path in seconds (T = 20 s) and metres (L_c = 8 x 6e-6 m), and scaled */
    FILE *in = fopen(path, "r"), *fs = fopen(si, "w"), *fx = fopen(scaled, "w");
    assert_true(in && fs && fx);
    char line[512];
    assert_non_null(fgets(line, sizeof line, in));
    fputs("t,x,z,theta\n", fs);
    fputs("t,x,z,theta\n", fx);
    double t, x, z, th;
    while (fscanf(in, "%lf,%lf,%lf,%lf", &t, &x, &z, &th) == 4) {
        fprintf(fs, "%.17g,%.17g,%.17g,%.17g\n", 20 * t, 48e-6 * x, 48e-6 * z, th);
        fprintf(fx, "%.17g,%.17g,%.17g,%.17g\n", t, 1.1 * x, 1.1 * z, th);
    }
    fclose(in);
    fclose(fs);
    fclose(fx);
    run(&r, (const char *const[]){"run", scene[0], scene[1], scene[2], scene[3], scene[4],
                                  scene[5], scene[6], scene[7], "--track", path, "--format",
                                  "json", NULL});
    assert_int_equal(r.status, 0);
    assert_true(track_number(r.out, "periods") == 3);
    assert_true(track_number(r.out, "d_error") <= 1e-12);
    assert_true(fabs(track_number(r.out, "dtheta_error")) <= 1e-12);
    run(&r, (const char *const[]){"run", scene[0], scene[1], scene[2], scene[3], scene[4],
                                  scene[5], scene[6], scene[7], "--track", si, "--units",
                                  "mu=1e-3,h=6e-6,period=20", "--format", "json", NULL});
    assert_int_equal(r.status, 0);
    assert_true(track_number(r.out, "d_error") <= 1e-12);
    run(&r, (const char *const[]){"run", scene[0], scene[1], scene[2], scene[3], scene[4],
                                  scene[5], scene[6], scene[7], "--track", scaled, "--format",
                                  "json", NULL});
    assert_int_equal(r.status, 0);
    json_error_t je;
    json_t *j = json_loads(r.out, 0, &je);
    json_t *dp = json_object_get(json_object_get(j, "track"), "d_predicted");
    double d = hypot(json_number_value(json_array_get(dp, 0)),
                     json_number_value(json_array_get(dp, 1)));
    json_decref(j);
    ASSERT_REL(track_number(r.out, "d_error"), 0.1 * d, 1e-9);

    char bad[300];
    snprintf(bad, sizeof bad, "%s/bad.csv", dir);
    write_file(bad, "t,x,y,theta\n0,0,0,0\n1,1,1,0\n");
    BAD("bad.csv:1: the header must be t,x,z,theta", NULL, "--track", bad);
    write_file(bad, "t,x,z,theta\n0,0,0,0\n0.5,1,1,0\n0.4,1,1,0\n");
    BAD("bad.csv:4: t does not increase", NULL, "--track", bad);
    write_file(bad, "t,x,z,theta\n0,0,0,0\n0.5,1,1,0\n");
    BAD("no whole period", NULL, "--track", bad);
    write_file(bad, "t,x,z,theta\n0,0,0,0\n");
    BAD("1 rows, need at least 2", NULL, "--track", bad);
    BAD("track: cannot read", NULL, "--track", "/nonexistent/track.csv");
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

static void test_sliding_laws(void **state)
{
    (void)state;
    const bac_param *p = bac_param_find("sliding-law");
    assert_non_null(p);
    char words[256];
    snprintf(words, sizeof words, "%s", p->choices);
    int laws = 0;
    for (char *sv, *w = strtok_r(words, "|", &sv); w; w = strtok_r(NULL, "|", &sv), laws++) {
        result r;
        if (!strcmp(w, "table")) { /* the law of sliding data: the sampled sine */
            run(&r, (const char *const[]){"run", "--sliding", "assets/sliding/sine24_n16.csv",
                                          "--quality", "preview", NULL});
            if (r.status != 0)
                print_error("run --sliding: status %d, stderr %s\n", r.status, r.err);
            assert_int_equal(r.status, 0);
            assert_non_null(strstr(r.out, "sliding data sine24_n16.csv (24 rows)"));
            BAD("sliding-law table needs sliding data", NULL, "--sliding-law", "table");
            BAD("nrods 6 conflicts with the sliding data", "fixes N = 16", "--sliding",
                "assets/sliding/sine24_n16.csv", "--nrods", "6");
            BAD("--sliding-units: sliding-units must be one of L_r|h, got 'cm'", NULL,
                "--sliding-units", "cm");
            BAD("--period: period must be > 0 (seconds), got -2", NULL, "--period", "-2");
            BAD("describe a --sliding FILE", NULL, "--period", "20");
            continue;
        }
        run(&r, (const char *const[]){"run", "--sliding-law", w, "--nrods", "6", "--quality",
                                      "preview", NULL});
        if (r.status != 0)
            print_error("run --sliding-law %s: status %d, stderr %s\n", w, r.status, r.err);
        assert_int_equal(r.status, 0);
        assert_non_null(strstr(r.out, "U_swim"));
        if (laws > 0) {
            char want[64];
            snprintf(want, sizeof want, "sliding %s", w);
            assert_non_null(strstr(r.out, want));
        }
        run(&r, (const char *const[]){"run", "--sliding-law", w, "--nrods", "6", "--quality",
                                      "preview", "--format", "json", NULL});
        assert_int_equal(r.status, 0);
        assert_non_null(strstr(r.out, "\"U_swim\""));
    }
    assert_true(laws >= 2);
    BAD("--sliding-law", p->choices, "--sliding-law", "wobbly");
    /* --waveform: malformed terms, and a wave whose cells would part */
    BAD("--waveform", "not k:c:p", "--waveform", "1:1");
    BAD("--waveform", "given twice", "--waveform", "1:1:0,1:0.5:0");
    BAD("--waveform", "not a number: 'x'", "--waveform", "1:x:0");
    BAD("sliding law wave", "would no longer overlap", "--waveform", "1:1:0,2:1:0");
    expect_bad((const char *const[]){"render", "--color-by", "speed", NULL}, "--color-by",
               "must be one of none|force, got 'speed'");
}

/* --body flagellum: run writes its summary with body "flagellum"; the
 * commands that draw or model rods refuse it (exit 2, one line); a sweep
 * leaves the colony's U1_rft column empty; bad wave angles and the rings
 * model are refused. */
static void test_flagellum(void **state)
{
    (void)state;
    char dir[256], sj[300];
    tmpdir(dir, sizeof dir, "flagellum");
    snprintf(sj, sizeof sj, "%s/summary.json", dir);
    result r;
    run(&r, (const char *const[]){"run", "--body", "flagellum", "--nrods", "50", "--nlambda", "1",
                                  "--out", dir, NULL});
    if (r.status != 0)
        print_error("run --body flagellum: status %d, stderr %s\n", r.status, r.err);
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.out, "flagellum L = 50 h"));
    json_error_t je;
    json_t *j = json_load_file(sj, 0, &je);
    assert_non_null(j);
    assert_string_equal(json_string_value(json_object_get(j, "body")), "flagellum");
    assert_true(json_number_value(json_object_get(j, "wave_angle")) == 45.0);
    assert_true(json_number_value(json_object_get(j, "U_swim")) > 0.0);
    assert_int_equal(json_integer_value(json_object_get(j, "blobs_per_rod")), 365);
    json_decref(j);

    const char *refuse = "body flagellum is not supported, only the colony";
    expect_bad((const char *const[]){"render", "--body", "flagellum", "--out", dir, NULL},
               "render:", refuse);
    expect_bad((const char *const[]){"movie", "--body", "flagellum", "--out", "/tmp/x.mp4",
                                     NULL},
               "movie:", refuse);
    expect_bad((const char *const[]){"tui", "--body", "flagellum", NULL}, "tui:", refuse);
    BAD("--wave-angle", "must be > 0", "--body", "flagellum", "--wave-angle", "0");
    BAD("--wave-angle", "must be < 90", "--body", "flagellum", "--wave-angle", "90");
    BAD("--body", bac_body_words(), "--body", "worm");
    BAD("flagellum", "rings", "--body", "flagellum", "--rod-model", "rings");

    char sw[256], csv[300];
    tmpdir(sw, sizeof sw, "flagellum_sweep");
    snprintf(csv, sizeof csv, "%s/sweep.csv", sw);
    run(&r, (const char *const[]){"sweep", "--body", "flagellum", "--nrods", "20", "--nlambda",
                                  "0.5,1", "--out", sw, NULL});
    if (r.status != 0)
        print_error("sweep --body flagellum: status %d, stderr %s\n", r.status, r.err);
    assert_int_equal(r.status, 0);
    FILE *f = fopen(csv, "r");
    assert_non_null(f);
    char line[4096];
    int rows = 0;
    assert_non_null(fgets(line, sizeof line, f)); /* header */
    while (fgets(line, sizeof line, f)) {
        size_t n = strlen(line);
        /* U1_rft empty, then the quality and body words */
        const char *tail = ",,standard,flagellum\n";
        assert_true(n > strlen(tail) && !strcmp(line + n - strlen(tail), tail));
        rows++;
    }
    fclose(f);
    assert_int_equal(rows, 2);
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s'", dir, sw);
    assert_int_equal(system(cmd), 0);
}

/* The anchored colony (issue 12): run --wall writes its own summary and
 * time series (no path), the SI object has the flux, and every bad
 * combination exits 2 with the words. */
static void test_wall(void **state)
{
    (void)state;
    char dir[256], sj[300], ts[300], pc[300];
    tmpdir(dir, sizeof dir, "wall");
    snprintf(sj, sizeof sj, "%s/summary.json", dir);
    snprintf(ts, sizeof ts, "%s/timeseries.csv", dir);
    snprintf(pc, sizeof pc, "%s/path.csv", dir);
    result r;
    run(&r, (const char *const[]){"run", "--wall", "--nrods", "6", "--quality", "preview",
                                  "--units", "mu=1e-3,h=6e-6,period=20", "--out", dir, NULL});
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.out, "anchored above a wall"));
    assert_non_null(strstr(r.out, "Q_mean"));
    assert_null(strstr(r.out, "U_swim"));
    json_error_t je;
    json_t *j = json_load_file(sj, 0, &je);
    assert_non_null(j);
    const char *keys[] = {"Q_mean", "Q_amplitude", "t_Q_max", "P_swim", "epsilon",
                          "F_anchor_max", "T_anchor_max", "S_max", "wall_gap"};
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
        if (!json_is_number(json_object_get(j, keys[i]))) {
            print_error("summary.json (--wall): key %s missing or not a number\n", keys[i]);
            fail();
        }
    assert_true(json_is_true(json_object_get(j, "wall")));
    assert_null(json_object_get(j, "U_swim"));
    /* the sine's mirror makes Q_mean and epsilon 0 (issue 20): the words in
     * the text, the computed round-off and the flag in the JSON */
    assert_non_null(strstr(r.out, "Q_mean      0 (mirror symmetry)  L_c^3/T"));
    assert_non_null(strstr(r.out, "epsilon     0 (mirror symmetry)"));
    assert_non_null(strstr(r.out, "Q_mean     0 (mirror symmetry)  m^3/s"));
    assert_true(fabs(json_number_value(json_object_get(j, "Q_mean"))) <
                1e-12 * json_number_value(json_object_get(j, "Q_amplitude")));
    assert_string_equal(json_string_value(json_object_get(j, "Q_mean_zero_by")),
                        "mirror symmetry");
    assert_string_equal(json_string_value(json_object_get(j, "epsilon_zero_by")),
                        "mirror symmetry");
    /* SI: the flux is L_c^3 / T, L_c = 6 h */
    json_t *si = json_object_get(j, "si");
    double Lc = 6 * 6e-6, q = json_number_value(json_object_get(j, "Q_amplitude"));
    ASSERT_REL(json_number_value(json_object_get(si, "Q_amplitude_m3_s")), q * Lc * Lc * Lc / 20,
               1e-14);
    json_decref(j);
    FILE *f = fopen(ts, "r");
    assert_non_null(f);
    char line[1024];
    assert_non_null(fgets(line, sizeof line, f));
    assert_string_equal(line, "t,Q,P,F_anchor_x,F_anchor_z,T_anchor\n");
    fclose(f);
    assert_true(access(pc, F_OK) != 0); /* nothing moves: no path */
    /* an even harmonic breaks the mirror: numbers, and null flags */
    run(&r, (const char *const[]){"run", "--wall", "--nrods", "6", "--quality", "preview",
                                  "--amplitude", "0.6", "--waveform", "1:1:0,2:0.3:45",
                                  "--out", dir, NULL});
    assert_int_equal(r.status, 0);
    assert_null(strstr(r.out, "mirror symmetry)"));
    j = json_load_file(sj, 0, &je);
    assert_non_null(j);
    assert_true(json_is_null(json_object_get(j, "Q_mean_zero_by")));
    assert_true(json_is_null(json_object_get(j, "epsilon_zero_by")));
    assert_true(fabs(json_number_value(json_object_get(j, "Q_mean"))) >
                1e-3 * json_number_value(json_object_get(j, "Q_amplitude")));
    json_decref(j);
    BAD("cannot be anchored", "flagellum", "--wall", "--body", "flagellum");
    BAD("wall-gap", "-1", "--wall", "--wall-gap", "-1");
    BAD("only with the wall", "wall-gap", "--wall-gap", "1");
    BAD("kernel wall", "--wall", "--kernel", "wall");
    BAD("needs the wall kernel", "stokeslet", "--wall", "--kernel", "stokeslet");
    BAD("--track", "does not move", "--wall", "--track", "no-such-track.csv");
    BAD("--wall", "maybe", "--wall=maybe");
    expect_bad((const char *const[]){"render", "--mean-flow", NULL}, "--mean-flow", "--wall");
    expect_bad((const char *const[]){"render", "--wall", "--chronophotograph", NULL},
               "--chronophotograph", "does not move");
    expect_bad((const char *const[]){"sweep", "--wall-gap", "0,1", "--out", dir, NULL},
               "--wall-gap", "only with the wall");
    expect_bad((const char *const[]){"sweep", "--wall", "--optimize", "--out", dir, NULL},
               "--optimize", "anchored");
}

/* A fake ffmpeg on PATH (issue 13, items 1 and 7): a shell script in a
 * folder of the test's put before the real PATH. mode "copy SRC": copy SRC
 * to the output and exit 0 (a tool that says it succeeded); mode "sleep":
 * touch a marker and wait. */
static void fake_ffmpeg(const char *dir, const char *body)
{
    char path[512], cmd[700];
    snprintf(cmd, sizeof cmd, "mkdir -p '%s'", dir);
    assert_int_equal(system(cmd), 0);
    snprintf(path, sizeof path, "%s/ffmpeg", dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "#!/bin/sh\nfor a; do last=$a; done\n%s\n", body);
    fclose(f);
    assert_int_equal(chmod(path, 0755), 0);
}

/* The program with PATH = dir:PATH and args, in the background. */
static pid_t spawn_with_path(const char *dir, const char *const *args)
{
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        char p[4096];
        snprintf(p, sizeof p, "%s:%s", dir, getenv("PATH") ? getenv("PATH") : "/usr/bin:/bin");
        setenv("PATH", p, 1);
        if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "w", stderr))
            _exit(126);
        char *argv[32];
        int k = 0;
        argv[k++] = (char *)bin();
        for (; args[k - 1] && k < 31; k++)
            argv[k] = (char *)args[k - 1];
        argv[k] = NULL;
        execv(argv[0], argv);
        _exit(127);
    }
    return pid;
}

/* Any .bacillaria-frames-* folder left in dir? */
static int frames_left(const char *dir)
{
    char cmd[600];
    snprintf(cmd, sizeof cmd, "ls -A '%s' | grep -q bacillaria-frames", dir);
    return system(cmd) == 0;
}

static void test_movie_verified_and_cleaned(void **state)
{
    (void)state;
    char fake[256], out[300], src[300], cmd[1200], base[256];
    tmpdir(base, sizeof base, "movie");
    tmpdir(fake, sizeof fake, "movie/bin");
    snprintf(out, sizeof out, "%s/m.mp4", base);
    snprintf(src, sizeof src, "%s/src.mp4", base);
    snprintf(cmd, sizeof cmd, "mkdir -p '%s'", base);
    assert_int_equal(system(cmd), 0);
    write_file(out, "the old movie\n");
    /* what ffmpeg "made", exit 0 each time: text; a cut-off MP4 (ftyp, then
     * a moov box that claims 1000 bytes with 8 there); an MP4 without its
     * index (ftyp and mdat, no moov) */
    static const unsigned char ftyp[16] = {0, 0, 0, 16, 'f', 't', 'y', 'p',
                                           'i', 's', 'o', 'm', 0, 0, 2, 0};
    static const unsigned char cut[8] = {0, 0, 3, 0xe8, 'm', 'o', 'o', 'v'};
    static const unsigned char mdat[16] = {0, 0, 0, 16, 'm', 'd', 'a', 't', 1, 2, 3, 4, 5, 6, 7, 8};
    const char *why[3] = {"not an MP4", "cut off", "no index"};
    for (int c = 0; c < 3; c++) {
        FILE *f = fopen(src, "wb");
        assert_non_null(f);
        if (c == 0)
            fputs("not a movie\n", f);
        else {
            fwrite(ftyp, 1, sizeof ftyp, f);
            fwrite(c == 1 ? cut : mdat, 1, c == 1 ? sizeof cut : sizeof mdat, f);
        }
        fclose(f);
        char body[400];
        snprintf(body, sizeof body, "cp '%s' \"$last\"; exit 0", src);
        fake_ffmpeg(fake, body);
        pid_t pid = spawn_with_path(fake, (const char *const[]){"movie", "--frames", "2",
                                                                "--size", "64x48", "--quality",
                                                                "preview", "--out", out, NULL});
        int st;
        waitpid(pid, &st, 0);
        assert_true(WIFEXITED(st) && WEXITSTATUS(st) == 2);
        assert_true(file_equals(out, "the old movie\n")); /* not replaced */
        assert_false(frames_left(base));
        print_message("fake ffmpeg case %d (%s): refused, the old movie kept\n", c, why[c]);
    }
    /* the message says why: run once more in the foreground for stderr */
    {
        char line[1600];
        snprintf(line, sizeof line,
                 "PATH='%s':\"$PATH\" '%s' movie --frames 2 --size 64x48 --quality preview "
                 "--out '%s' 2>&1 | grep -q 'no index'",
                 fake, bin(), out);
        assert_int_equal(system(line), 0);
    }
    /* every signal that ends the program removes the frames: while frames
     * are drawn (SIGINT, SIGTERM, SIGHUP, SIGQUIT), and while ffmpeg runs
     * (which is stopped too) */
    char marker[320];
    snprintf(marker, sizeof marker, "%s/ffmpeg-started", base);
    /* the fake ffmpeg is the sleep itself (exec), its pid in a file: the
     * movie stops it, and whatever outlives the test is signalled by that
     * pid, never by name */
    char pidfile[340];
    snprintf(pidfile, sizeof pidfile, "%s/ffmpeg-pid", base);
    char body[800];
    snprintf(body, sizeof body, "echo $$ > '%s'; touch '%s'; exec sleep 30", pidfile, marker);
    fake_ffmpeg(fake, body);
    const int sigs[4] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
    for (int i = 0; i < 5; i++) {
        remove(marker);
        int frames = i < 4 ? 400 : 3;
        char fr[16];
        snprintf(fr, sizeof fr, "%d", frames);
        pid_t pid = spawn_with_path(fake, (const char *const[]){"movie", "--frames", fr, "--size",
                                                                "64x48", "--quality", "preview",
                                                                "--out", out, NULL});
        /* wait for frames on disk (or ffmpeg started), at most 30 s */
        for (int t = 0; t < 300; t++) {
            usleep(100000);
            if (i < 4 ? frames_left(base) : access(marker, F_OK) == 0)
                break;
        }
        usleep(300000);
        int sig = i < 4 ? sigs[i] : SIGTERM;
        kill(pid, sig);
        int st;
        waitpid(pid, &st, 0);
        print_message("movie killed by signal %d %s: %s, frames left: %s\n", sig,
                      i < 4 ? "while drawing" : "while ffmpeg ran",
                      WIFSIGNALED(st) ? "died of it" : "exited", frames_left(base) ? "yes" : "no");
        assert_true(WIFSIGNALED(st) && WTERMSIG(st) == sig);
        assert_false(frames_left(base));
        assert_true(file_equals(out, "the old movie\n"));
    }
    FILE *pf = fopen(pidfile, "r");
    long fpid = 0;
    if (pf) {
        if (fscanf(pf, "%ld", &fpid) != 1)
            fpid = 0;
        fclose(pf);
    }
    if (fpid > 0 && kill((pid_t)fpid, 0) == 0)
        kill((pid_t)fpid, SIGKILL); /* a fake ffmpeg the movie did not stop */
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", base);
    assert_int_equal(system(cmd), 0);
    expect_bad((const char *const[]){"movie", "--out", "/tmp/bac_dir_out/", NULL}, "--out",
               "is a folder");
    assert_true(access("/tmp/bac_dir_out", F_OK) != 0); /* nothing made */
    expect_bad((const char *const[]){"movie", "--out", "/tmp/x.avi", NULL}, "--out", "FILE.mp4");
}

/* Huge scenes (issue 13, item 11): under a memory limit a matrix that does
 * not fit is refused at once with the numbers (OpenBLAS could spin without
 * its buffers), a large scene says what it will take before it starts,
 * and threads beyond the cores are capped with a note. */
static void test_huge_scenes(void **state)
{
    (void)state;
    char cmd[1024], out[2048];
    FILE *p;
    size_t n;
#if defined(__SANITIZE_ADDRESS__)
    /* AddressSanitizer's shadow memory needs terabytes of address space:
     * an address-space limit stops the program before main. make test (no
     * sanitizer) checks the refusal; here only the rest. */
    print_message("under AddressSanitizer: the ulimit -v part is make test's\n");
#else
    /* 3 GB of address space: the 8.2 GB matrix of 1000 rods is refused */
    snprintf(cmd, sizeof cmd,
             "(ulimit -v 3000000; '%s' run --nrods 1000 --solver dense) 2>&1; echo rc=$?",
             bin());
    p = popen(cmd, "r");
    assert_non_null(p);
    n = fread(out, 1, sizeof out - 1, p);
    out[n] = '\0';
    pclose(p);
    print_message("ulimit -v 3 GB, 1000 rods: %s", out);
    assert_non_null(strstr(out, "8.2 GB mobility matrix"));
    assert_non_null(strstr(out, "may use"));
    assert_non_null(strstr(out, "rc=2"));
#endif
    /* without a limit: the announcement comes before any solve */
    snprintf(cmd, sizeof cmd, "timeout -s KILL 4 '%s' run --nrods 1000 2>&1 | head -1", bin());
    p = popen(cmd, "r");
    assert_non_null(p);
    n = fread(out, 1, sizeof out - 1, p);
    out[n] = '\0';
    pclose(p);
    print_message("1000 rods: %s", out);
    assert_non_null(strstr(out, "a large scene: 16000 blobs, 32000 unknowns"));
    assert_non_null(strstr(out, "GB of matrices"));
    /* --threads beyond the cores: capped, said */
    result r;
    run(&r, (const char *const[]){"run", "--nrods", "4", "--quality", "preview", "--threads",
                                  "512", NULL});
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.err, "--threads 512: using"));
}

/* issue 14: the flagellum's own defaults (L = 50 h, one wavelength) where
 * nothing was given, a note for flags a body ignores, and U_swim's note
 * from its sign and the wave's direction. */
static void test_body_defaults_and_notes(void **state)
{
    (void)state;
    result r;
    run(&r, (const char *const[]){"run", "--body", "flagellum", "--aspect", "5", "--quality",
                                  "preview", NULL});
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.out, "flagellum L = 50 h, diameter h, N_lambda = 1,"));
    assert_non_null(strstr(r.err, "note: body flagellum does not use --aspect"));
    run(&r, (const char *const[]){"run", "--body", "flagellum", "--nrods", "30", "--nlambda",
                                  "0.5", "--quality", "preview", NULL});
    assert_non_null(strstr(r.out, "flagellum L = 30 h, diameter h, N_lambda = 0.5,"));
    assert_null(strstr(r.err, "note"));
    const char *cases[][2] = {{"0.2", "(along -e_z: backward, the way the wave goes)"},
                              {"0.8", "(along +e_z: forward, against the wave)"},
                              {"-0.2", "(along +e_z: backward, the way the wave goes)"}};
    for (int i = 0; i < 3; i++) {
        run(&r, (const char *const[]){"run", "--nlambda", cases[i][0], "--nrods", "8",
                                      "--quality", "preview", NULL});
        assert_int_equal(r.status, 0);
        if (!strstr(r.out, cases[i][1])) {
            print_error("N_lambda %s: want '%s' in\n%s\n", cases[i][0], cases[i][1], r.out);
            fail();
        }
    }
}

/* render/movie --vtk (issue 14): the frame's files and their series, read
 * back by an independent XML reader (Debian's python3 xml.etree): the .pvd
 * names four files a step that are there, the grid's extent gives its
 * points and each has a 3-component velocity, the rods file one line a rod. */
static void test_vtk_output(void **state)
{
    (void)state;
    char d[256], cmd[2048];
    tmpdir(d, sizeof d, "vtk");
    result r;
    run(&r, (const char *const[]){"movie", "--vtk", "--frames", "2", "--nrods", "6", "--quality",
                                  "preview", "--size", "160x90", "--out", d, NULL});
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.out, "frames.pvd"));
    snprintf(cmd, sizeof cmd,
             "/usr/bin/python3 - '%s' <<'EOF'\n"
             "import sys, os, xml.etree.ElementTree as ET\n"
             "d = sys.argv[1]\n"
             "ds = ET.parse(os.path.join(d, 'frames.pvd')).getroot().find('Collection').findall('DataSet')\n"
             "assert len(ds) == 8, len(ds)\n"
             "assert sorted({float(e.get('timestep')) for e in ds}) == [0.0, 0.5]\n"
             "for e in ds: assert os.path.exists(os.path.join(d, e.get('file'))), e.get('file')\n"
             "g = ET.parse(os.path.join(d, 'frame_00001.vts')).getroot()\n"
             "ext = [int(v) for v in g.find('StructuredGrid').get('WholeExtent').split()]\n"
             "npts = (ext[1] + 1) * (ext[3] + 1) * (ext[5] + 1)\n"
             "piece = g.find('StructuredGrid').find('Piece')\n"
             "assert piece.get('Extent') == g.find('StructuredGrid').get('WholeExtent')\n"
             "vel = [a for a in piece.find('PointData') if a.get('Name') == 'velocity'][0]\n"
             "assert vel.get('NumberOfComponents') == '3' and len(vel.text.split()) == 3 * npts\n"
             "rods = ET.parse(os.path.join(d, 'frame_00001_rods.vtp')).getroot().find('PolyData').find('Piece')\n"
             "assert rods.get('NumberOfLines') == '6', rods.attrib\n"
             "print('vtk ok', npts)\n"
             "EOF",
             d);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    char out[256] = "";
    size_t n = fread(out, 1, sizeof out - 1, p);
    out[n] = '\0';
    int rc = pclose(p);
    print_message("python xml.etree: %s", out);
    assert_int_equal(rc, 0);
    assert_non_null(strstr(out, "vtk ok"));
    expect_bad((const char *const[]){"movie", "--vtk", "--grid", "nlambda=0,1", "--out", d, NULL},
               "--vtk", "--grid");
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", d);
    assert_int_equal(system(cmd), 0);
}

/* render --vtk --mean-flow (issue 20): mean_flow.vts on the --vtk-grid
 * asked is the mean of the frames' flows at the period's samples (the
 * same instants, render --vtk --frames K), read back by python3's
 * xml.etree: to float rounding (measured ~1e-9 of the largest speed),
 * while the first frame alone is far from it; --vtk-grid without --vtk
 * and a 1-node grid are refused. */
static void test_vtk_mean_flow(void **state)
{
    (void)state;
    char d[256], dm[300], df[300], cmd[4096];
    tmpdir(d, sizeof d, "vtkmean");
    snprintf(dm, sizeof dm, "%s/mean", d);
    snprintf(df, sizeof df, "%s/frames", d);
    result r;
    run(&r, (const char *const[]){"render", "--wall", "--nrods", "4", "--quality", "preview",
                                  "--samples", "8", "--vtk", "--mean-flow", "--vtk-grid", "21x9",
                                  "--out", dm, NULL});
    if (r.status != 0)
        print_error("%s", r.err);
    assert_int_equal(r.status, 0);
    const char *k = strstr(r.out, "averaged over ");
    assert_non_null(k);
    int K = atoi(k + strlen("averaged over "));
    assert_int_equal(K, 8); /* --samples 8: eight solves, not the preset's 32 */
    char frames[16];
    snprintf(frames, sizeof frames, "%d", K);
    run(&r, (const char *const[]){"render", "--wall", "--nrods", "4", "--quality", "preview",
                                  "--samples", "8", "--vtk", "--frames", frames, "--vtk-grid",
                                  "21x9", "--out", df, NULL});
    assert_int_equal(r.status, 0);
    snprintf(cmd, sizeof cmd,
             "/usr/bin/python3 - '%s' '%s' %d <<'EOF'\n"
             "import sys, os, xml.etree.ElementTree as ET\n"
             "dm, df, K = sys.argv[1], sys.argv[2], int(sys.argv[3])\n"
             "def read(path):\n"
             "    g = ET.parse(path).getroot().find('StructuredGrid')\n"
             "    piece = g.find('Piece')\n"
             "    v = [a for a in piece.find('PointData') if a.get('Name') == 'velocity'][0]\n"
             "    pts = piece.find('Points').find('DataArray').text.split()\n"
             "    return g.get('WholeExtent'), [float(x) for x in v.text.split()], pts\n"
             "ext, mean, pts = read(os.path.join(dm, 'mean_flow.vts'))\n"
             "assert ext == '0 20 0 0 0 8', ext\n"
             "assert len(mean) == 3 * 21 * 9\n"
             "for f in ('mean_flow_rods.vtp', 'mean_flow_lines.vtp'):\n"
             "    ET.parse(os.path.join(dm, f))\n"
             "names = sorted(f for f in os.listdir(df) if f.endswith('.vts'))\n"
             "assert len(names) == K, len(names)\n"
             "acc = [0.0] * len(mean)\n"
             "for n in names:\n"
             "    e, v, p = read(os.path.join(df, n))\n"
             "    assert e == ext and p == pts, n\n"
             "    acc = [a + x / K for a, x in zip(acc, v)]\n"
             "big = max(abs(x) for x in mean)\n"
             "err = max(abs(a - b) for a, b in zip(acc, mean))\n"
             "first = read(os.path.join(df, names[0]))[1]\n"
             "off = max(abs(a - b) for a, b in zip(first, mean))\n"
             "print('mean ok: largest %%.4g, mean of the frames off by %%.3g, the first frame by %%.3g' %% (big, err, off))\n"
             "assert big > 0 and err <= 1e-6 * big and off > 0.1 * big\n"
             "EOF",
             dm, df, K);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    char out[512] = "";
    size_t n = fread(out, 1, sizeof out - 1, p);
    out[n] = '\0';
    int rc = pclose(p);
    print_message("python xml.etree: %s", out);
    assert_int_equal(rc, 0);
    assert_non_null(strstr(out, "mean ok"));
    expect_bad((const char *const[]){"render", "--vtk-grid", "8x8", "--out", d, NULL},
               "--vtk-grid", "--vtk");
    expect_bad((const char *const[]){"render", "--vtk", "--vtk-grid", "1x8", "--out", d, NULL},
               "--vtk-grid", "1x8");
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", d);
    assert_int_equal(system(cmd), 0);
}

/* A rod's lit tan (tests/test_render.c's rod_pixel): told from viridis,
 * white streamlines, the red path and the arrows. */
static int rod_pixel(const unsigned char *p)
{
    int r = p[0], g = p[1], b = p[2];
    return r > 100 && b > 50 && g - b > 20 && (r - g > 19 || (r - g > 10 && g < 180));
}

/* render --grid (issue 20): two panels side by side in one frame of the
 * size asked, each with its rods (counted in the middle of each half); a
 * single scene's frame has rods in one of those two places at most, so the
 * check can fail; refused
 * with --chronophotograph. */
static void test_render_grid(void **state)
{
    (void)state;
    char d[256], png[300];
    tmpdir(d, sizeof d, "rgrid");
    snprintf(png, sizeof png, "%s/frame.png", d);
    long half[2][2] = {{0, 0}, {0, 0}}; /* [grid or not][left quarter, right quarter] */
    for (int g = 0; g < 2; g++) {
        result r;
        if (g)
            run(&r, (const char *const[]){"render", "--grid", "nlambda=0,1", "--time", "0.3",
                                          "--nrods", "6", "--quality", "preview", "--size",
                                          "640x240", "--out", d, NULL});
        else
            run(&r, (const char *const[]){"render", "--time", "0.3", "--nrods", "6", "--quality",
                                          "preview", "--size", "640x240", "--out", d, NULL});
        if (r.status != 0)
            print_error("%s", r.err);
        assert_int_equal(r.status, 0);
        int w = 0, h = 0;
        unsigned char *px = NULL;
        bac_err err;
        assert_int_equal(bac_png_read_rgba(png, &w, &h, &px, &err), BAC_OK);
        assert_int_equal(w, 640);
        assert_int_equal(h, 240);
        /* the middles of the two halves: columns 80..240 and 400..560 */
        for (int row = 0; row < h; row++)
            for (int col = 0; col < w; col++)
                if (((col >= 80 && col < 240) || (col >= 400 && col < 560)) &&
                    rod_pixel(px + ((size_t)row * w + col) * 4))
                    half[g][col >= 320]++;
        free(px);
    }
    print_message("render --grid nlambda=0,1: rod pixels %ld left, %ld right; one scene: %ld, "
                  "%ld\n", half[1][0], half[1][1], half[0][0], half[0][1]);
    assert_true(half[1][0] > 30 && half[1][1] > 30);
    /* one scene (drawn left of its colour bar's column) has rods in one
     * of the two places at most */
    assert_true(half[0][0] < 30 || half[0][1] < 30);
    expect_bad((const char *const[]){"render", "--grid", "nlambda=0,1", "--chronophotograph",
                                     "--out", d, NULL},
               "--chronophotograph", "--grid");
    unlink(png);
    rmdir(d);
}

/* A number of DIR/gait.json, the file and the number asserted there. */
static double gait_number(const char *dir, const char *key)
{
    char path[320];
    snprintf(path, sizeof path, "%s/gait.json", dir);
    json_error_t je;
    json_t *j = json_load_file(path, 0, &je);
    assert_non_null(j);
    json_t *v = json_object_get(j, key);
    assert_true(json_is_number(v));
    double x = json_number_value(v);
    json_decref(j);
    return x;
}

/* bacillaria gait (issue 15, first step): a short search of the phases
 * family starts from the best sine wave and cannot end below it; its best
 * member written as a --sliding file runs again through the library to the
 * reported objective (the issue's 1e-6; measured 4e-16), the history has a
 * line an evaluation; an objective of the other body is refused. */
static void test_gait(void **state)
{
    (void)state;
    char d[256], path[320];
    tmpdir(d, sizeof d, "gait");
    result r;
    run(&r, (const char *const[]){"gait", "--family", "phases", "--nrods", "6", "--quality",
                                  "preview", "--starts", "1", "--maxeval", "30", "--out", d,
                                  NULL});
    assert_int_equal(r.status, 0);
    /* gait.gp drew its figure (a failing gnuplot is reported, not fatal) */
    char want[600];
    snprintf(want, sizeof want, "figure: %s/gait.png and %s/gait.pdf\n", d, d);
    assert_non_null(strstr(r.out, want));
    snprintf(path, sizeof path, "%s/gait.json", d);
    json_error_t je;
    json_t *j = json_load_file(path, 0, &je);
    assert_non_null(j);
    double best = json_number_value(json_object_get(j, "best"));
    double base = json_number_value(json_object_get(j, "baseline"));
    double again = json_number_value(json_object_get(j, "best_again_from_file"));
    int evals = (int)json_integer_value(json_object_get(j, "evaluations"));
    print_message("gait phases N 6: best %.6g, baseline %.6g, again %.6g, %d evaluations\n",
                  best, base, again, evals);
    assert_true(best >= base);
    ASSERT_REL(again, best, 1e-6);
    json_decref(j);
    snprintf(path, sizeof path, "%s/gait.csv", d);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    int lines = 0, c;
    while ((c = fgetc(f)) != EOF)
        lines += c == '\n';
    fclose(f);
    assert_int_equal(lines, evals + 1);
    /* the written file through the program's --sliding */
    snprintf(path, sizeof path, "%s/best_sliding.csv", d);
    run(&r, (const char *const[]){"run", "--nrods", "6", "--quality", "preview", "--sliding",
                                  path, "--format", "json", NULL});
    assert_int_equal(r.status, 0);
    json_t *sj = json_loads(r.out, 0, &je);
    assert_non_null(sj);
    ASSERT_REL(json_number_value(json_object_get(sj, "eta")), best, 1e-6);
    json_decref(sj);
    /* restricted to equal phase steps of a sine, the search finds optimize's
     * eta maximum (the issue's 1e-3; measured 1.1e-5 at N 16, 0 at N 8:
     * the same law at the same samples); a new search needs a new folder */
    expect_bad((const char *const[]){"gait", "--family", "step", "--nrods", "8", "--out", d,
                                     NULL},
               "already holds", "--resume");
    char cmd[400];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", d);
    assert_int_equal(system(cmd), 0);
    run(&r, (const char *const[]){"gait", "--family", "step", "--nrods", "8", "--quality",
                                  "preview", "--starts", "1", "--maxeval", "60", "--out", d,
                                  NULL});
    assert_int_equal(r.status, 0);
    double step_best = gait_number(d, "best");
    bac_scene sc;
    bac_scene_defaults(&sc);
    sc.nrods = 8;
    sc.quality = BAC_QUALITY_PREVIEW;
    bac_optimize_opts oo;
    bac_optimize_opts_default(&oo);
    bac_optimum o;
    bac_err err;
    assert_int_equal(bac_optimize(&sc, &oo, &o, &err), BAC_OK);
    print_message("gait step N 8: eta %.9g, optimize %.9g\n", step_best, o.eta_max);
    assert_true(step_best >= o.eta_max * (1 - 1e-12)); /* it starts there */
    ASSERT_REL(step_best, o.eta_max, 1e-3);
    expect_bad((const char *const[]){"gait", "--objective", "pumping", "--out", d, NULL},
               "pumping", "--wall");
    /* a family of sines cannot pump or turn (the half-period mirror): refused,
     * saying why (measured: 1000 members of phases, step and interfaces
     * with one harmonic all gave |Q_mean| < 7e-15 h^3/T, of Q_amplitude 50) */
    expect_bad((const char *const[]){"gait", "--wall", "--objective", "pumping", "--family",
                                     "phases", "--out", d, NULL},
               "antisymmetric", "pumps nothing");
    expect_bad((const char *const[]){"gait", "--objective", "turn", "--family", "interfaces",
                                     "--harmonics", "1", "--out", d, NULL},
               "antisymmetric", "never turns");
    /* the family gives the sliding: the scene's own would be ignored */
    expect_bad((const char *const[]){"gait", "--waveform", "1:1:0,2:0.2:0", "--out", d, NULL},
               "--waveform", "default");
    snprintf(path, sizeof path, "%s/best_sliding.csv", d);
    expect_bad((const char *const[]){"gait", "--sliding", path, "--out", d, NULL}, "--sliding",
               "--from");
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", d);
    assert_int_equal(system(cmd), 0);
}

/* The whole file at path into a malloc'd string (NULL if unreadable). */
static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *buf = malloc(1 << 20);
    size_t n = buf ? fread(buf, 1, (1 << 20) - 1, f) : 0;
    fclose(f);
    if (buf)
        buf[n] = '\0';
    return buf;
}

/* gait.csv without its seconds column (the one field a resumed search may
 * differ in): the text of every other field, line by line. */
static char *without_seconds(const char *text)
{
    char *out = malloc(strlen(text) + 1), *o = out;
    int field = 0;
    for (const char *p = text; *p; p++) {
        if (*p == '\n')
            field = 0;
        else if (*p == ',' && ++field == 3) { /* skip ",seconds" */
            while (p[1] && p[1] != ',' && p[1] != '\n')
                p++;
            field++;
            continue;
        }
        *o++ = *p;
    }
    *o = '\0';
    return out;
}

/* gait --resume (issue 15): a search killed with SIGKILL once 40
 * evaluations are on record, a cut line appended, then resumed, has the same
 * gait.csv as the search run in one go, every field but the seconds, and
 * the same best; it replayed the record rather than computing it again.
 * Refused (exit 2, nothing changed): --resume with other settings, a new
 * search into its folder, --resume where there is none.
 * --pareto: every member of pareto.csv is one no evaluated member beats in
 * both eta and |U_swim|, the most efficient and the fastest are on it, the
 * front starts from the best sine (its eta at least the sine's), and a
 * member's sliding file runs again through `run --sliding` to its eta
 * (1e-6). */
static void test_gait_resume_and_pareto(void **state)
{
    (void)state;
    char a[256], b[256], pa[320], pb[320], cmd[700];
    tmpdir(a, sizeof a, "gait_a");
    tmpdir(b, sizeof b, "gait_b");
    const char *args[] = {"gait", "--family", "phases", "--nrods", "8", "--quality",
                          "preview", "--starts", "2", "--maxeval", "150", "--out", NULL, NULL};
    result r;
    args[12] = a;
    run(&r, args);
    assert_int_equal(r.status, 0);
    args[12] = b;
    pid_t pid = spawn_with_path("/nonexistent", args);
    snprintf(pb, sizeof pb, "%s/gait.csv", b);
    int lines = 0;
    for (int i = 0; i < 20000 && lines < 41; i++) {
        struct timespec ts = {0, 500000};
        nanosleep(&ts, NULL);
        char *t = slurp(pb);
        lines = 0;
        for (char *q = t; q && *q; q++)
            lines += *q == '\n';
        free(t);
    }
    kill(pid, SIGKILL);
    int ws;
    waitpid(pid, &ws, 0);
    print_message("gait killed with %d lines of gait.csv\n", lines);
    assert_true(WIFSIGNALED(ws));
    FILE *f = fopen(pb, "a");
    assert_non_null(f);
    fputs("999,0,0.01", f); /* a line cut short */
    fclose(f);
    const char *resume[] = {"gait", "--family", "phases", "--nrods", "8", "--quality", "preview",
                            "--starts", "2", "--maxeval", "150", "--resume", "--out", b, NULL};
    run(&r, resume);
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.err, "cut short"));
    snprintf(pa, sizeof pa, "%s/gait.csv", a);
    char *ta = slurp(pa), *tb = slurp(pb);
    char *sa = without_seconds(ta), *sb = without_seconds(tb);
    assert_string_equal(sa, sb);
    free(ta), free(tb), free(sa), free(sb);
    assert_true(gait_number(a, "best") == gait_number(b, "best"));
    double rep = gait_number(b, "evaluations_replayed");
    print_message("resumed: %.0f of %.0f evaluations replayed, %.0f run again: largest relative "
                  "difference %.3g\n",
                  rep, gait_number(b, "evaluations"), gait_number(b, "evaluations_checked"),
                  gait_number(b, "checked_max_relative"));
    assert_true(rep >= 40);
    /* the replayed lines run again reproduce (issue 21, item 6; measured 0) */
    assert_true(gait_number(b, "evaluations_checked") >= 1);
    assert_true(gait_number(b, "checked_max_relative") <= 1e-10);
    /* killed before the header was whole: an empty gait.csv is no record, and
     * the search resumes from nothing to the same end */
    snprintf(cmd, sizeof cmd, "rm -f '%s/gait.json' && : > '%s/gait.csv'", b, b);
    assert_int_equal(system(cmd), 0);
    run(&r, resume);
    assert_int_equal(r.status, 0);
    assert_true(gait_number(a, "best") == gait_number(b, "best"));
    /* refused */
    resume[10] = "100";
    expect_bad(resume, "other settings", NULL);
    args[12] = b;
    expect_bad(args, "already holds", NULL);
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s'", a, b);
    assert_int_equal(system(cmd), 0);
    resume[10] = "150";
    expect_bad(resume, "no gait search", NULL);
    /* --pareto */
    run(&r, (const char *const[]){"gait", "--family", "phases", "--nrods", "6", "--quality",
                                  "preview", "--pareto", "3", "--starts", "1", "--maxeval", "40",
                                  "--out", a, NULL});
    assert_int_equal(r.status, 0);
    snprintf(cmd, sizeof cmd, "figure: %s/pareto.png and %s/pareto.pdf\n", a, a);
    assert_non_null(strstr(r.out, cmd));
    snprintf(pa, sizeof pa, "%s/gait.csv", a);
    char *all = slurp(pa);
    assert_non_null(all);
    double ev[400][2];
    int ne = 0;
    for (char *q = strchr(all, '\n'); q && q[1] && ne < 400; q = strchr(q + 1, '\n')) {
        double e, u;
        assert_int_equal(sscanf(q + 1, "%*d,%*d,%*g,%*g,%lg,%lg", &e, &u), 2);
        ev[ne][0] = e;
        ev[ne++][1] = fabs(u);
    }
    free(all);
    snprintf(pa, sizeof pa, "%s/pareto.csv", a);
    f = fopen(pa, "r");
    assert_non_null(f);
    char line[512], first_file[128] = "";
    double first_eta = 0.0, emax = 0.0, umax = 0.0;
    int members = 0;
    assert_non_null(fgets(line, sizeof line, f));
    while (fgets(line, sizeof line, f)) {
        double e, u, w;
        int k;
        char file[128];
        assert_int_equal(sscanf(line, "%lg,%lg,%lg,%d,%127s", &e, &u, &w, &k, file), 5);
        for (int i = 0; i < ne; i++)
            assert_false(ev[i][0] > e && ev[i][1] > u);
        emax = fmax(emax, e);
        umax = fmax(umax, u);
        if (!members++) {
            first_eta = e;
            snprintf(first_file, sizeof first_file, "%s", file);
        }
    }
    fclose(f);
    double e_all = 0.0, u_all = 0.0;
    for (int i = 0; i < ne; i++) {
        e_all = fmax(e_all, ev[i][0]);
        u_all = fmax(u_all, ev[i][1]);
    }
    print_message("pareto: %d members of %d evaluated\n", members, ne);
    assert_true(members >= 2);
    assert_true(emax == e_all && umax == u_all);
    assert_true(emax >= gait_number(a, "sine_eta_max") * (1 - 1e-12));
    snprintf(pa, sizeof pa, "%s/%s", a, first_file);
    run(&r, (const char *const[]){"run", "--nrods", "6", "--quality", "preview", "--sliding", pa,
                                  "--format", "json", NULL});
    assert_int_equal(r.status, 0);
    json_error_t je;
    json_t *sj = json_loads(r.out, 0, &je);
    assert_non_null(sj);
    ASSERT_REL(json_number_value(json_object_get(sj, "eta")), first_eta, 1e-6);
    json_decref(sj);
    /* --from: a search of the interfaces family goes on from the harmonics
     * family's best, its first evaluation that member (1e-12) */
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", a);
    assert_int_equal(system(cmd), 0);
    run(&r, (const char *const[]){"gait", "--family", "harmonics", "--harmonics", "2", "--nrods",
                                  "6", "--quality", "preview", "--starts", "1", "--maxeval", "30",
                                  "--out", a, NULL});
    assert_int_equal(r.status, 0);
    double hbest = gait_number(a, "best");
    run(&r, (const char *const[]){"gait", "--family", "interfaces", "--harmonics", "2", "--from",
                                  a, "--nrods", "6", "--quality", "preview", "--starts", "1",
                                  "--maxeval", "40", "--out", b, NULL});
    assert_int_equal(r.status, 0);
    snprintf(pb, sizeof pb, "%s/gait.csv", b);
    tb = slurp(pb);
    assert_non_null(tb);
    double first = 0.0;
    assert_int_equal(sscanf(strchr(tb, '\n') + 1, "1,0,%lg,", &first), 1);
    free(tb);
    double ibest = gait_number(b, "best");
    print_message("--from: harmonics best %.12g, interfaces first %.12g, best %.12g\n", hbest,
                  first, ibest);
    ASSERT_REL(first, hbest, 1e-12);
    assert_true(ibest >= hbest * (1 - 1e-12));
    expect_bad((const char *const[]){"gait", "--family", "phases", "--from", a, "--out", b, NULL},
               "--from", "does not hold");
    /* a gait.json whose parameters are not numbers is not a start */
    snprintf(pa, sizeof pa, "%s/gait.json", a);
    json_t *ja = json_load_file(pa, 0, &je);
    assert_non_null(ja);
    json_array_set_new(json_object_get(ja, "parameters"), 0, json_string("a"));
    assert_int_equal(json_dump_file(ja, pa, 0), 0);
    json_decref(ja);
    expect_bad((const char *const[]){"gait", "--family", "interfaces", "--harmonics", "2",
                                     "--from", a, "--nrods", "6", "--out", b, NULL},
               "parameter 1", "not a finite number");
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s'", a, b);
    assert_int_equal(system(cmd), 0);
}

/* Field `field` (from 0) of line `line` (from 1) of the CSV file at path
 * set to the text `value`; the rest of the file unchanged. */
static void csv_set(const char *path, int line, int field, const char *value)
{
    char *t = slurp(path);
    assert_non_null(t);
    char *out = malloc(strlen(t) + strlen(value) + 1), *o = out;
    int ln = 1, fd = 0, done = 0;
    for (const char *p = t; *p; p++) {
        if (ln == line && fd == field && !done) {
            o += sprintf(o, "%s", value);
            while (*p && *p != ',' && *p != '\n')
                p++;
            done = 1;
            if (!*p)
                break;
        }
        *o++ = *p;
        if (*p == '\n')
            ln++, fd = 0;
        else if (*p == ',')
            fd++;
    }
    *o = '\0';
    assert_true(done);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(out, f);
    fclose(f);
    free(out);
    free(t);
}

/* Field `field` of line `line` of the CSV file at path, as a number. */
static double csv_get(const char *path, int line, int field)
{
    char *t = slurp(path), *p = t;
    assert_non_null(t);
    for (int ln = 1; ln < line; ln++) {
        p = strchr(p, '\n');
        assert_non_null(p);
        p++;
    }
    for (int k = 0; k < field; k++) {
        p = strchr(p, ',');
        assert_non_null(p);
        p++;
    }
    double v = strtod(p, NULL);
    free(t);
    return v;
}

/* Whether the files NAME of folders a and b are the same bytes. */
static int same_file(const char *a, const char *b, const char *name)
{
    char pa[320], pb[320];
    snprintf(pa, sizeof pa, "%s/%s", a, name);
    snprintf(pb, sizeof pb, "%s/%s", b, name);
    char *ta = slurp(pa), *tb = slurp(pb);
    int same = ta && tb && !strcmp(ta, tb);
    free(ta);
    free(tb);
    return same;
}

/* Folder from copied to folder to, afresh. */
static void copy_dir(const char *from, const char *to)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && cp -a '%s' '%s'", to, from, to);
    assert_int_equal(system(cmd), 0);
}

/* gait --resume checks what it trusts (issue 21, item 6). A search in one go
 * (a), its folder copied and edited, resumed:
 *  - evaluation 50's objective and eta set to 0.5 (the issue's edit; the
 *    search goes another way after it): exit 2 naming gait.csv:51, with the
 *    recorded and the re-run value; gait.csv, gait.json and best_sliding.csv
 *    as they were;
 *  - the last evaluation's objective and eta raised by 1e-8 relative (the
 *    search never goes past it): exit 2 naming its line (the tolerance is
 *    1e-10; an honest resume measured 0);
 *  - with --pareto, the fastest member's U_swim made ten times larger (its
 *    objective kept, so the search retraces its path and the member would
 *    lead the front): exit 2 naming its line;
 *  - an evaluation's parameters changed: the search asks another member
 *    there, the lines from there on are dropped, saying which and why, and
 *    computed again to the one-go search's gait.csv and best;
 *  - a line past the search's end: dropped, saying so;
 *  - nothing edited: exit 0, the one-go search's best, the lines run again
 *    all reproduce (gait.json's evaluations_checked, checked_max_relative).
 * Each was accepted with exit 0 before (the best 0.5 in gait.json; lines
 * dropped without a word, or kept). */
static void test_gait_resume_check(void **state)
{
    (void)state;
    char a[256], b[256], c[256], pa[320], pb[320], want[400];
    tmpdir(a, sizeof a, "gchk_a");
    tmpdir(b, sizeof b, "gchk_b");
    tmpdir(c, sizeof c, "gchk_c");
    const char *args[] = {"gait", "--family", "phases", "--nrods", "6", "--quality", "preview",
                          "--starts", "2", "--maxeval", "60", "--resume", "--out", NULL, NULL};
    const char *fresh[] = {"gait", "--family", "phases", "--nrods", "6", "--quality", "preview",
                           "--starts", "2", "--maxeval", "60", "--out", a, NULL};
    result r;
    run(&r, fresh);
    assert_int_equal(r.status, 0);
    int evals = (int)gait_number(a, "evaluations");
    double best = gait_number(a, "best");
    assert_true(evals > 80);
    snprintf(pa, sizeof pa, "%s/gait.csv", a);
    snprintf(pb, sizeof pb, "%s/gait.csv", b);
    args[13] = b;

    /* the issue's edit */
    copy_dir(a, b);
    csv_set(pb, 51, 2, "0.5");
    csv_set(pb, 51, 4, "0.5");
    copy_dir(b, c); /* what the folder held */
    run(&r, args);
    print_message("evaluation 50 edited: status %d, %s", r.status, r.err);
    assert_int_equal(r.status, 2);
    snprintf(want, sizeof want, "%s:51: evaluation 50", pb);
    assert_non_null(strstr(r.err, want));
    assert_non_null(strstr(r.err, "does not reproduce"));
    assert_non_null(strstr(r.err, "0.5 on record"));
    assert_true(same_file(b, c, "gait.csv") && same_file(b, c, "gait.json") &&
                same_file(b, c, "best_sliding.csv"));

    /* the last line, by 1e-8 */
    copy_dir(a, b);
    char v[64];
    snprintf(v, sizeof v, "%.17g", csv_get(pb, evals + 1, 2) * (1 + 1e-8));
    csv_set(pb, evals + 1, 2, v);
    csv_set(pb, evals + 1, 4, v);
    copy_dir(b, c);
    run(&r, args);
    assert_int_equal(r.status, 2);
    snprintf(want, sizeof want, "%s:%d: evaluation %d", pb, evals + 1, evals);
    assert_non_null(strstr(r.err, want));
    assert_true(same_file(b, c, "gait.csv") && same_file(b, c, "gait.json"));

    /* parameters edited: dropped from there, said, computed again */
    copy_dir(a, b);
    csv_set(pb, 81, 6, "0.1");
    run(&r, args);
    print_message("evaluation 80's x1 edited: status %d, %s", r.status, r.err);
    assert_int_equal(r.status, 0);
    snprintf(want, sizeof want, "%s lines 81-%d dropped", pb, evals + 1);
    assert_non_null(strstr(r.err, want));
    assert_non_null(strstr(r.err, "asks for another member"));
    char *ta = slurp(pa), *tb = slurp(pb);
    char *sa = without_seconds(ta), *sb = without_seconds(tb);
    assert_string_equal(sa, sb);
    free(ta), free(tb), free(sa), free(sb);
    assert_true(gait_number(b, "best") == best);

    /* a line past the end */
    copy_dir(a, b);
    ta = slurp(pa);
    char *last = ta + strlen(ta) - 1;
    while (last > ta && last[-1] != '\n')
        last--;
    FILE *f = fopen(pb, "a");
    assert_non_null(f);
    fprintf(f, "%d%s", evals + 1, strchr(last, ','));
    fclose(f);
    run(&r, args);
    assert_int_equal(r.status, 0);
    snprintf(want, sizeof want, "%s line %d dropped", pb, evals + 2);
    assert_non_null(strstr(r.err, want));
    assert_non_null(strstr(r.err, "ended before"));
    tb = slurp(pb);
    assert_string_equal(ta, tb); /* nothing computed: the same bytes */
    free(ta), free(tb);
    assert_true(gait_number(b, "evaluations") == evals);

    /* nothing edited */
    copy_dir(a, b);
    run(&r, args);
    assert_int_equal(r.status, 0);
    assert_true(gait_number(b, "best") == best);
    double checked = gait_number(b, "evaluations_checked"),
           rel = gait_number(b, "checked_max_relative");
    print_message("honest resume: %.0f lines run again, largest relative difference %.3g\n",
                  checked, rel);
    assert_true(checked >= 2);
    assert_true(rel <= 1e-10);

    /* --pareto: a front member's U_swim */
    const char *par[] = {"gait", "--family", "phases", "--nrods", "6", "--quality", "preview",
                         "--pareto", "3", "--starts", "1", "--maxeval", "30", "--out", a,
                         NULL, NULL}; /* [15]: --resume */
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", a);
    assert_int_equal(system(cmd), 0);
    run(&r, par);
    assert_int_equal(r.status, 0);
    copy_dir(a, b);
    int pevals = (int)gait_number(a, "evaluations"), fast = 0;
    double umax = 0.0;
    for (int i = 2; i <= pevals + 1; i++)
        if (fabs(csv_get(pb, i, 5)) > umax)
            umax = fabs(csv_get(pb, i, 5)), fast = i;
    snprintf(v, sizeof v, "%.17g", 10 * csv_get(pb, fast, 5));
    csv_set(pb, fast, 5, v);
    copy_dir(b, c);
    par[14] = b;
    par[15] = "--resume";
    run(&r, par);
    print_message("pareto, the fastest member's U_swim edited: status %d, %s", r.status, r.err);
    assert_int_equal(r.status, 2);
    snprintf(want, sizeof want, "%s:%d: evaluation %d", pb, fast, fast - 1);
    assert_non_null(strstr(r.err, want));
    assert_non_null(strstr(r.err, "U_swim"));
    assert_true(same_file(b, c, "gait.csv") && same_file(b, c, "gait.json") &&
                same_file(b, c, "pareto.csv"));
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s' '%s'", a, b, c);
    assert_int_equal(system(cmd), 0);
}

/* A full disk (issue 13, items 4 and 6): on a small tmpfs, a run whose
 * results do not fit exits 2 naming the real reason, the previous result's
 * files stay as they were, together, and no temporary file is left; and
 * standard output that cannot be written (/dev/full) is an error, for
 * run, calibrate and --version alike. Needs root for the mount. */
static void test_full_disk(void **state)
{
    (void)state;
    if (geteuid() != 0) {
        print_message("test_full_disk: not root, cannot mount a tmpfs: skipped\n");
        skip();
    }
    char mnt[256], out[300], sj[320], ts[320], cmd[2048];
    tmpdir(mnt, sizeof mnt, "full");
    snprintf(out, sizeof out, "%s/r", mnt);
    snprintf(sj, sizeof sj, "%s/summary.json", out);
    snprintf(ts, sizeof ts, "%s/timeseries.csv", out);
    assert_int_equal(mkdir(mnt, 0755), 0);
    snprintf(cmd, sizeof cmd, "mount -t tmpfs -o size=96k tmpfs '%s'", mnt);
    assert_int_equal(system(cmd), 0);
    result r;
    run(&r, (const char *const[]){"run", "--nrods", "4", "--samples", "12", "--quality",
                                  "preview", "--out", out, NULL});
    assert_int_equal(r.status, 0);
    char *sum0 = slurp(sj), *ts0 = slurp(ts);
    assert_non_null(sum0);
    assert_non_null(ts0);
    /* fill the disk but for a few kB */
    snprintf(cmd, sizeof cmd,
             "dd if=/dev/zero of='%s/filler' bs=1k count=1000 2>/dev/null; "
             "rm -f '%s/filler'; dd if=/dev/zero of='%s/filler' bs=1k count=$(( $(df -k "
             "--output=avail '%s' | tail -1) - 6 )) 2>/dev/null; true",
             mnt, mnt, mnt, mnt);
    assert_int_equal(system(cmd), 0);
    run(&r, (const char *const[]){"run", "--nrods", "12", "--samples", "64", "--quality",
                                  "preview", "--out", out, NULL});
    print_message("full disk: status %d, '%s'\n", r.status, r.err);
    assert_int_equal(r.status, 2);
    assert_non_null(strstr(r.err, "No space left on device"));
    char *sum1 = slurp(sj), *ts1 = slurp(ts);
    assert_non_null(sum1);
    assert_non_null(ts1);
    assert_string_equal(sum1, sum0); /* the old pair, whole and together */
    assert_string_equal(ts1, ts0);
    free(sum0);
    free(ts0);
    free(sum1);
    free(ts1);
    snprintf(cmd, sizeof cmd, "ls -A '%s' | grep -c tmp", out);
    FILE *ls = popen(cmd, "r");
    int ntmp = -1;
    assert_non_null(ls);
    assert_int_equal(fscanf(ls, "%d", &ntmp), 1);
    pclose(ls);
    assert_int_equal(ntmp, 0);
    snprintf(cmd, sizeof cmd, "umount '%s' && rmdir '%s'", mnt, mnt);
    assert_int_equal(system(cmd), 0);
    /* standard output on a full device */
    const char *outs[][3] = {{"run --nrods 4 --samples 12 --quality preview --format json", "run"},
                             {"calibrate --help", "calibrate"},
                             {"--version", "--version"}};
    for (int i = 0; i < 3; i++) {
        char err[300];
        tmpdir(err, sizeof err, "stderr.txt");
        snprintf(cmd, sizeof cmd, "'%s' %s > /dev/full 2> '%s'", bin(), outs[i][0], err);
        int st = system(cmd);
        char *e = slurp(err);
        print_message("%s > /dev/full: status %d, '%s'\n", outs[i][0], WEXITSTATUS(st), e);
        assert_true(WIFEXITED(st) && WEXITSTATUS(st) == 2);
        assert_non_null(strstr(e, "cannot write standard output: No space left on device"));
        free(e);
        remove(err);
    }
}

static void test_help_and_version(void **state)
{
    (void)state;
    result r;
    run(&r, (const char *const[]){"run", "--help", NULL});
    assert_int_equal(r.status, 0);
    const char *flags[] = {"--nrods", "--aspect", "--nlambda", "--amplitude", "--samples",
                           "--blobs-per-rod", "--blob-radius", "--blob-spacing", "--format",
                           "--out", "--scene", "--body", "--wave-angle", "--units"};
    for (size_t i = 0; i < sizeof flags / sizeof flags[0]; i++)
        assert_non_null(strstr(r.out, flags[i]));
    run(&r, (const char *const[]){"--version", NULL});
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.out, "bacillaria"));
    /* figures --help says what each quality costs (issue 20) */
    run(&r, (const char *const[]){"figures", "--help", NULL});
    assert_int_equal(r.status, 0);
    const char *times[] = {"preview about ", "standard about ", "fine about "};
    for (size_t i = 0; i < sizeof times / sizeof times[0]; i++)
        if (!strstr(r.out, times[i])) {
            print_error("figures --help says no '%s...' time:\n%s\n", times[i], r.out);
            fail();
        }
}

/* A mistyped flag is answered with the nearest one, for every command
 * (issue 20): a swap of two letters, a letter left out; a flag far from
 * every name is only unknown. */
static void test_did_you_mean(void **state)
{
    (void)state;
    const char *cmds[] = {"run",   "figures", "optimize",  "sweep", "gait",
                          "render", "movie",  "calibrate", "bench", "tui"};
    for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++)
        expect_bad((const char *const[]){cmds[i], "--hepl", NULL},
                   "unknown flag '--hepl': did you mean --help?", cmds[i]);
    /* the scene's flags, in every command that takes a scene */
    const char *scene_cmds[] = {"run", "optimize", "sweep", "gait", "render", "movie", "tui"};
    for (size_t i = 0; i < sizeof scene_cmds / sizeof scene_cmds[0]; i++)
        expect_bad((const char *const[]){scene_cmds[i], "--nlamda", "0.3", NULL},
                   "unknown flag '--nlamda': did you mean --nlambda?", NULL);
    BAD("'--amplitdue=0.5': did you mean --amplitude?", NULL, "--amplitdue=0.5");
    expect_bad((const char *const[]){"sweep", "--reusme", "--out", "x", NULL},
               "did you mean --resume?", NULL);
    expect_bad((const char *const[]){"figures", "--qualty", "preview", NULL},
               "did you mean --quality?", NULL);
    result r;
    run(&r, (const char *const[]){"run", "--frobnicate", NULL});
    assert_int_equal(r.status, 2);
    assert_null(strstr(r.err, "did you mean"));
}

/* The sliding data's header fixes N (issue 20): no --nrods is needed, a
 * --nrods that differs is refused, for every command that takes a scene
 * and for a scene file's [sliding] file; t in seconds without --period is
 * refused with the advice to give it. */
static void test_sliding_header_fixes_n(void **state)
{
    (void)state;
    const char *F = "assets/sliding/fast_slow_n8.csv";
    result r;
    run(&r, (const char *const[]){"run", "--sliding", F, "--period", "20", "--quality",
                                  "preview", NULL});
    if (r.status != 0) {
        print_error("run --sliding %s: status %d, %s\n", F, r.status, r.err);
        fail();
    }
    assert_non_null(strstr(r.out, "N = 8 rods"));
    run(&r, (const char *const[]){"run", "--sliding", F, "--period", "20", "--nrods", "8",
                                  "--quality", "preview", NULL});
    assert_int_equal(r.status, 0);
    expect_bad((const char *const[]){"optimize", "--sliding", F, "--period", "20", "--nrods", "6",
                                     NULL},
               "nrods 6 conflicts with the sliding data", "t,L1,...,L7 fixes N = 8");
    const char *cmds[] = {"run", "sweep", "render", "movie", "tui"};
    for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++) {
        expect_bad((const char *const[]){cmds[i], "--sliding", F, "--period", "20", "--nrods",
                                         "6", "--out", "/tmp/bac_cli_unused", NULL},
                   "nrods 6 conflicts with the sliding data", "t,L1,...,L7 fixes N = 8");
        expect_bad((const char *const[]){cmds[i], "--sliding", F, "--out", "/tmp/bac_cli_unused",
                                         NULL},
                   "fast_slow_n8.csv:5: t = 1.38439 is outside one period [0, 1]",
                   "give the period in seconds (--period S");
    }
    /* sweep: the rows take the header's N */
    char d[256], cmd[1024], ini[300];
    tmpdir(d, sizeof d, "slidingn");
    run(&r, (const char *const[]){"sweep", "--sliding", F, "--period", "20", "--quality",
                                  "preview", "--amplitude", "0.5", "--out", d, NULL});
    if (r.status != 0) {
        print_error("sweep --sliding %s: status %d, %s\n", F, r.status, r.err);
        fail();
    }
    char path[300];
    snprintf(path, sizeof path, "%s/sweep.csv", d);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char line[4096];
    assert_non_null(fgets(line, sizeof line, f));
    assert_non_null(fgets(line, sizeof line, f));
    fclose(f);
    assert_true(strncmp(line, "0,8,", 4) == 0);
    /* a scene file's [sliding] file: N from its header too */
    snprintf(ini, sizeof ini, "%s/scene.ini", d);
    f = fopen(ini, "w");
    assert_non_null(f);
    fprintf(f, "[scene]\nquality = preview\n[sliding]\nfile = %s/%s\nperiod = 20\n",
            getcwd(line, sizeof line), F);
    fclose(f);
    run(&r, (const char *const[]){"run", "--scene", ini, NULL});
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.out, "N = 8 rods"));
    BAD("nrods 6 conflicts with the sliding data", "fixes N = 8", "--nrods", "6", "--scene", ini);
    BAD("nrods 6 conflicts with the scene file's sliding data", "fixes N = 8", "--scene", ini,
        "--nrods", "6");
    f = fopen(ini, "w");
    assert_non_null(f);
    fprintf(f, "[scene]\nnrods = 6\n[sliding]\nfile = %s/%s\nperiod = 20\n", line, F);
    fclose(f);
    BAD("nrods 6 conflicts with the sliding data", "fixes N = 8", "--scene", ini);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", d);
    assert_int_equal(system(cmd), 0);
}

/* Run bin() ARGS with stderr on a terminal (script(1) gives it a pty) and
 * $BAC_PROGRESS_AFTER=0 (the bar at once, not after 1 s: the test's jobs
 * are short); what the terminal showed into out. 0, or -1 without script. */
static int on_tty(const char *args, char *out, size_t cap)
{
    if (system("command -v script > /dev/null 2>&1") != 0)
        return -1;
    char ts[] = "/tmp/bac_cli_ttyXXXXXX", cmd[2048];
    int fd = mkstemp(ts);
    assert_true(fd >= 0);
    snprintf(cmd, sizeof cmd,
             "script -qec \"env BAC_PROGRESS_AFTER=0 %s %s\" %s > /dev/null 2>&1", bin(), args,
             ts);
    int rc = system(cmd);
    drain(fd, out, cap);
    close(fd);
    unlink(ts);
    if (rc != 0) {
        print_error("on a tty: %s: status %d\n%s\n", args, rc, out);
        fail();
    }
    return 0;
}

/* Progress (issue 20): on a terminal every long job shows a bar (done/total,
 * the time, the time left), in each command that runs many steps; with
 * stderr in a file, no bar (and for jobs under 5 s no line either). */
static void test_progress_bars(void **state)
{
    (void)state;
    char d[256], args[1024], cmd[1024];
    static char out[65536];
    tmpdir(d, sizeof d, "bars");
    struct {
        const char *args, *what;
    } jobs[] = {
        {"sweep --nrods 4:12:4 --quality preview --out %s/sw", "] 3/3 rows, "},
        {"sweep --optimize --eta-only --nrods 4,6 --quality preview --out %s/op", "/2 rows, "},
        {"calibrate --scan --aspect 3", "/8 layouts, "},
        {"optimize --nrods 6 --quality preview", " periods, "},
        {"gait --nrods 6 --quality preview --starts 1 --maxeval 12 --out %s/g",
         " evaluations (at most), "},
        {"render --nrods 6 --quality preview --frames 3 --size 160x90 --out %s/r",
         "] 3/3 frames, "},
        {"render --wall --nrods 6 --quality preview --mean-flow --size 320x180 --out %s/mf",
         "] the mean flow, "},
    };
    for (size_t i = 0; i < sizeof jobs / sizeof jobs[0]; i++) {
        snprintf(args, sizeof args, jobs[i].args, d);
        if (on_tty(args, out, sizeof out) < 0) {
            print_message("script(1) not found: the terminal half skipped\n");
            break;
        }
        if (!strstr(out, "\r  [") || !strstr(out, jobs[i].what)) {
            print_error("%s on a tty: no bar with '%s' in:\n%s\n", args, jobs[i].what, out);
            fail();
        }
    }
    /* the same with stderr in a file: no bar */
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", d);
    assert_int_equal(system(cmd), 0);
    char sw[300];
    snprintf(sw, sizeof sw, "%s/sw", d);
    setenv("BAC_PROGRESS_AFTER", "0", 1);
    result r;
    run(&r, (const char *const[]){"sweep", "--nrods", "4:12:4", "--quality", "preview", "--out",
                                  sw, NULL});
    run(&r, (const char *const[]){"calibrate", "--scan", "--aspect", "3", NULL});
    unsetenv("BAC_PROGRESS_AFTER");
    assert_int_equal(r.status, 0);
    assert_null(strchr(r.err, '\r'));
    assert_null(strstr(r.err, "[#"));
    assert_string_equal(r.err, "");
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", d);
    assert_int_equal(system(cmd), 0);
}

/* The text summary without its timing line ("wall ... s"). */
static void drop_wall_line(char *out)
{
    char *w = strstr(out, "\nwall ");
    if (w) {
        char *e = strchr(w + 1, '\n');
        memmove(w + 1, e ? e + 1 : w + strlen(w), strlen(e ? e + 1 : w + strlen(w)) + 1);
    }
}

/* --sliding DIR (issue 15: the explorer loads a gait): a folder stands for
 * the best_sliding.csv that bacillaria gait --out DIR writes, the same
 * summary as the file named; a folder without one is a one-line error
 * naming the folder, exit 2, for every command that takes --sliding. */
static void test_sliding_folder(void **state)
{
    (void)state;
    char d[256], empty[256], file[320], cmd[1024];
    tmpdir(d, sizeof d, "gaitdir");
    tmpdir(empty, sizeof empty, "nogait");
    snprintf(file, sizeof file, "%s/best_sliding.csv", d);
    snprintf(cmd, sizeof cmd, "mkdir -p '%s' '%s' && cp assets/sliding/sine24_n16.csv '%s'", d,
             empty, file);
    assert_int_equal(system(cmd), 0);
    static result by_file, by_dir;
    run(&by_file, (const char *const[]){"run", "--sliding", file, "--quality", "preview", NULL});
    assert_int_equal(by_file.status, 0);
    assert_non_null(strstr(by_file.out, "sliding data best_sliding.csv (24 rows)"));
    run(&by_dir, (const char *const[]){"run", "--sliding", d, "--quality", "preview", NULL});
    if (by_dir.status != 0)
        print_error("run --sliding DIR: status %d, stderr %s\n", by_dir.status, by_dir.err);
    assert_int_equal(by_dir.status, 0);
    drop_wall_line(by_file.out);
    drop_wall_line(by_dir.out);
    assert_string_equal(by_dir.out, by_file.out);
    /* a trailing slash is the same folder */
    char slash[300];
    snprintf(slash, sizeof slash, "%s/", d);
    run(&by_dir, (const char *const[]){"run", "--sliding", slash, "--quality", "preview", NULL});
    assert_int_equal(by_dir.status, 0);
    drop_wall_line(by_dir.out);
    assert_string_equal(by_dir.out, by_file.out);
    /* the data's own errors name the file in the folder */
    BAD("nrods 6 conflicts with the sliding data", "best_sliding.csv", "--sliding", d, "--nrods",
        "6");
    /* a folder without the gait file */
    BAD("has no best_sliding.csv", empty, "--sliding", empty);
    expect_bad((const char *const[]){"tui", "--sliding", empty, NULL}, "has no best_sliding.csv",
               empty);
    expect_bad((const char *const[]){"render", "--sliding", empty, NULL},
               "has no best_sliding.csv", empty);
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s'", d, empty);
    assert_int_equal(system(cmd), 0);
}

/* The lines of a text file and the cells of its line k (0: the header). */
static int count_lines(const char *path)
{
    char *t = test_slurp(path);
    assert_non_null(t);
    int n = 0;
    for (const char *c = t; *c; c++)
        n += *c == '\n';
    free(t);
    return n;
}

/* Cell col (0-based) of line k of a CSV file, as a number. */
static double csv_cell(const char *path, int k, int col)
{
    char *t = test_slurp(path);
    assert_non_null(t);
    char *line = t;
    for (int i = 0; i < k && line; i++)
        line = strchr(line, '\n') ? strchr(line, '\n') + 1 : NULL;
    assert_non_null(line);
    for (int i = 0; i < col && line; i++)
        line = strchr(line, ',') ? strchr(line, ',') + 1 : NULL;
    assert_non_null(line);
    double v = strtod(line, NULL);
    free(t);
    return v;
}

/* bacillaria evolve (issue 23): its three files, their rows and columns,
 * the period it integrates against run's path (at 512 samples, whose own
 * error is 7e-8: tests/test_evolve.c), and its bad input. */
static void test_evolve_command(void **state)
{
    (void)state;
    char d[256], rd[256], f[320];
    tmpdir(d, sizeof d, "evolve");
    tmpdir(rd, sizeof rd, "evolve_run");
    result r;
    run(&r, (const char *const[]){"evolve", "--nrods", "6", "--quality", "preview", "--periods",
                                  "2", "--steps", "192", "--out", d, NULL});
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.out, "evolve     1 body, rk4, 192 steps a period, 2 periods: 384 "
                                  "steps, 1536 solves (planar"));
    snprintf(f, sizeof f, "%s/trajectory.csv", d);
    assert_int_equal(count_lines(f), 1 + 2 * 192 + 1);
    char *t = test_slurp(f);
    assert_true(strncmp(t, "t,body,x,y,z,qw,qx,qy,qz\n0,1,0,0,0,1,0,0,0\n", 43) == 0);
    free(t);
    assert_true(csv_cell(f, 385, 0) == 2.0);
    snprintf(f, sizeof f, "%s/periods.csv", d);
    assert_int_equal(count_lines(f), 3);
    double dx = csv_cell(f, 1, 2), dz = csv_cell(f, 1, 4);
    snprintf(f, sizeof f, "%s/summary.json", d);
    json_error_t je;
    json_t *j = json_load_file(f, 0, &je);
    assert_non_null(j);
    json_t *in = json_object_get(j, "integrator");
    assert_int_equal(json_integer_value(json_object_get(in, "steps")), 384);
    assert_int_equal(json_integer_value(json_object_get(in, "rate_calls")), 1536);
    json_t *v = json_object_get(json_array_get(json_object_get(j, "bodies"), 0), "mean_velocity");
    assert_int_equal(json_array_size(v), 3);
    json_decref(j);
    run(&r, (const char *const[]){"run", "--nrods", "6", "--quality", "preview", "--samples",
                                  "512", "--out", rd, NULL});
    assert_int_equal(r.status, 0);
    snprintf(f, sizeof f, "%s/path.csv", rd);
    double rx = csv_cell(f, 513, 1), rz = csv_cell(f, 513, 2);
    assert_true(csv_cell(f, 513, 0) == 1.0);
    print_message("evolve's first period (%.9f, %.9f) L_c, run's (%.9f, %.9f)\n", dx, dz, rx, rz);
    assert_true(fabs(dx - rx) < 1e-6 && fabs(dz - rz) < 1e-6);
#define EBAD(n1, n2, ...) expect_bad((const char *const[]){"evolve", __VA_ARGS__, NULL}, n1, n2)
    EBAD("steps must be <= 100000", "got 200000", "--steps", "200000");
    EBAD("--integrator", "euler", "--integrator", "euler");
    EBAD("--centre must be 3 numbers", "'1,2'", "--centre", "1,2");
    EBAD("--centre", "'x'", "--centre", "1,x,2");
    EBAD("--orientation: the quaternion '0,0,0,0' has length 0", NULL, "--orientation",
         "0,0,0,0");
    EBAD("periods must be > 0", "got 0", "--periods", "0");
    EBAD("evolve: at the start: bodies: blob", "not above the wall", "--above-wall", "--nrods",
         "4");
    EBAD("--shear: shear must be <= 1000000 (1/T), got 2000000", NULL, "--shear", "2e6");
    /* above the wall: periods.csv says the height and the tilt; flat
     * (the colony's plane parallel to the wall: body z along lab y) */
    run(&r, (const char *const[]){"evolve", "--nrods", "4", "--quality", "preview", "--above-wall",
                                  "--centre", "0,0,2", "--orientation", "1,-1,0,0", "--steps", "12",
                                  "--out", d, NULL});
    assert_int_equal(r.status, 0);
    snprintf(f, sizeof f, "%s/periods.csv", d);
    t = test_slurp(f);
    assert_non_null(strstr(t, "axis_z,height,tilt\n"));
    free(t);
    double height = csv_cell(f, 1, 12), tilt = csv_cell(f, 1, 13);
    snprintf(f, sizeof f, "%s/trajectory.csv", d);
    print_message("flat above the wall at 2 L_c: after a period at %.4f L_c, tilted %.2f deg\n",
                  height, tilt);
    assert_true(height == csv_cell(f, 13, 4) && tilt >= 0.0 && tilt < 90.0);
    /* over 4 periods summary.json's settled height and tilt are the last
     * two periods' mean, their drifts the last less the one before */
    run(&r, (const char *const[]){"evolve", "--nrods", "4", "--quality", "preview", "--above-wall",
                                  "--centre", "0,0,2", "--orientation", "1,-1,0,0", "--steps", "12",
                                  "--periods", "4", "--out", d, NULL});
    assert_int_equal(r.status, 0);
    snprintf(f, sizeof f, "%s/periods.csv", d);
    double h3 = csv_cell(f, 3, 12), h4 = csv_cell(f, 4, 12), t3 = csv_cell(f, 3, 13),
           t4 = csv_cell(f, 4, 13);
    snprintf(f, sizeof f, "%s/summary.json", d);
    json_t *sj = json_load_file(f, 0, &je);
    assert_non_null(sj);
    json_t *set = json_object_get(json_array_get(json_object_get(sj, "bodies"), 0), "settled");
    assert_int_equal(json_integer_value(json_object_get(set, "periods")), 2);
    assert_true(json_real_value(json_object_get(set, "height")) == (h3 + h4) / 2);
    assert_true(json_real_value(json_object_get(set, "height_drift")) == h4 - h3);
    assert_true(json_real_value(json_object_get(set, "tilt")) == (t3 + t4) / 2);
    assert_true(json_real_value(json_object_get(set, "tilt_drift")) == t4 - t3);
    json_decref(sj);
    /* tracers: their file, their paths, and a later result without them
     * takes tracers.csv away with the rest of the old one */
    char tf[300], bad[300];
    snprintf(tf, sizeof tf, "%s/tr.csv", rd);
    snprintf(bad, sizeof bad, "%s/bad.csv", rd);
    write_file(tf, "x,y,z\n0.3,0.2,0.1\n# a comment\n\n-1,0,0.5\n");
    write_file(bad, "0.3,0.2,0.1\n1,2\n");
    run(&r, (const char *const[]){"evolve", "--nrods", "6", "--quality", "preview", "--tracers",
                                  tf, "--out", d, NULL});
    assert_int_equal(r.status, 0);
    snprintf(f, sizeof f, "%s/tracers.csv", d);
    assert_int_equal(count_lines(f), 1 + 2 * 49);
    assert_true(csv_cell(f, 2, 2) == -1.0 && csv_cell(f, 97, 1) == 1.0);
    run(&r, (const char *const[]){"evolve", "--nrods", "6", "--quality", "preview", "--out", d,
                                  NULL});
    assert_int_equal(r.status, 0);
    assert_int_equal(access(f, F_OK), -1);
    EBAD("bad.csv:2: a tracer is x,y,z (3 numbers), got 2 cells", NULL, "--tracers", bad);
    EBAD("tracers: '/dev/zero' is not a regular file", NULL, "--tracers", "/dev/zero");
    /* a grid instead of a file: 3 x 1 x 2 points, x fastest */
    run(&r, (const char *const[]){"evolve", "--nrods", "6", "--quality", "preview", "--tracers",
                                  "grid:-1:1:3,0.5,0:2:2", "--steps", "4", "--out", d, NULL});
    assert_int_equal(r.status, 0);
    assert_int_equal(count_lines(f), 1 + 6 * 5);
    assert_true(csv_cell(f, 1, 2) == -1.0 && csv_cell(f, 3, 2) == 1.0 &&
                csv_cell(f, 3, 3) == 0.5 && csv_cell(f, 4, 4) == 2.0);
    EBAD("--tracers: a grid is grid:X,Y,Z (three axes), got 'grid:1,2'", NULL, "--tracers",
         "grid:1,2");
    EBAD("--tracers: a count in 'grid:0:1:1,0,0' must be 2 to 100000, got '1'", NULL,
         "--tracers", "grid:0:1:1,0,0");
    EBAD("--tracers: not a number in 'grid:0:x:3,0,0': 'x'", NULL, "--tracers",
         "grid:0:x:3,0,0");
    EBAD("--tracers: the grid 'grid:0:1:100,0:1:100,0:1:100' has 1000000 points, more than "
         "100000", NULL, "--tracers", "grid:0:1:100,0:1:100,0:1:100");
    EBAD("--extension: extension must be <= 1000000 (1/T), got 2000000", NULL, "--extension",
         "2e6");
    EBAD("evolve: tracer 2 starts below the wall, at z = -0.5 L_c", NULL, "--wall", "--nrods",
         "4", "--quality", "preview", "--tracers", "grid:1,0,0.5:-0.5:2");
#undef EBAD
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s'", d, rd);
    assert_int_equal(system(cmd), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_flags),
        cmocka_unit_test(test_bad_units),
        cmocka_unit_test(test_scene_file_errors),
        cmocka_unit_test(test_scene_file_then_flags),
        cmocka_unit_test(test_output_files),
        cmocka_unit_test(test_flagellum),
        cmocka_unit_test(test_sliding_laws),
        cmocka_unit_test(test_sliding_folder),
        cmocka_unit_test(test_track),
        cmocka_unit_test(test_unwritable_output),
        cmocka_unit_test(test_numerical_failure),
        cmocka_unit_test(test_wall),
        cmocka_unit_test(test_movie_verified_and_cleaned),
        cmocka_unit_test(test_full_disk),
        cmocka_unit_test(test_huge_scenes),
        cmocka_unit_test(test_body_defaults_and_notes),
        cmocka_unit_test(test_vtk_output),
        cmocka_unit_test(test_gait),
        cmocka_unit_test(test_gait_resume_and_pareto),
        cmocka_unit_test(test_gait_resume_check),
        cmocka_unit_test(test_help_and_version),
        cmocka_unit_test(test_did_you_mean),
        cmocka_unit_test(test_sliding_header_fixes_n),
        cmocka_unit_test(test_progress_bars),
        cmocka_unit_test(test_render_bad_input),
        cmocka_unit_test(test_render_small_frame),
        cmocka_unit_test(test_render_grid),
        cmocka_unit_test(test_vtk_mean_flow),
        cmocka_unit_test(test_figures),
        cmocka_unit_test(test_gnuplot_scripts),
        cmocka_unit_test(test_evolve_command),
    };
    return cmocka_run_group_tests_name("cli", tests, NULL, NULL);
}
