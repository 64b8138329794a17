/*
 * cmd_figures.c: `bacillaria figures [--from DIR] [--quality Q] --out DIR`,
 * every figure of docs/model.md section 8 (PNG and PDF) drawn by gnuplot from
 * sweep data with assets/gnuplot/figures.gp (restyle it there), plus the
 * chronophotograph of figure 3 from the renderer.
 *
 * The data, one sweep folder each (with --from, DIR holds them as a previous
 * run left them in OUT; without, they are computed into OUT first at the
 * given quality, each restartable like any sweep):
 *   sweep/     N_lambda 0:2:0.05 for N = 10, 16, 20..60 step 10, L_r/h = 8.7
 *              (figures 1, 2, 3a, 4a)
 *   series/    N = 16, L_r/h = 8.7, N_lambda 0:1:0.2 with every row's time
 *              series (the insets of figure 1, figure 3b-d)
 *   aspect/    N = 50, N_lambda 0:2:0.05, L_r/h = 2.2, 4, 8.7, 12.8, 20.85
 *              (figure 4b)
 *   flagellum/ the flagellum as long as the 50-cell colony, N_lambda
 *              0:2:0.05 (figure 4b's comparison curve)
 *   map/       the eta_max map, sweep --optimize --eta-only over N 10..60
 *              step 5 and 12 shapes L_r/h 2.2..20.85 (figure 4c, 4d)
 * From map/optimize.csv this command derives map/grid.csv (each cell with
 * its rectangle for the picture and eta_max over the best of its N) and
 * map/region.csv: for each N the largest eta_max, the cells within 15% of it
 * (eta_max >= 0.85 max_N), the boundary of the connected band around the
 * best cell (interpolated linearly in ln(L_r/h) where the ratio crosses
 * 0.85), and the mean and standard deviation of L_r/h over the cells inside
 * (every grid cell counts once: a statistic of the grid as computed, stated
 * as such). The mean and deviation over all N are printed and drawn.
 * The fastest backward mode of figure 3 (N = 16, L_r/h = 8.7) is located by
 * bac_optimize to 1% of N_lambda and rendered as a chronophotograph.
 */
#include <jansson.h>
#include <limits.h>
#include <stddef.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cmd/cmd.h"
#include "cli/sweep.h"
#include "io/output.h"
#include "study/optimize.h"

#define MAP_MAX 4096

/* One data folder: what its sweep sweeps (NULL: the sweep's default) and
 * its fixed scene's body (NULL: the colony). */
typedef struct {
    const char *sub, *nlambda, *nrods, *aspect, *body, *series;
    int optimize; /* 2: --optimize --eta-only */
} data_set;

/* The sweep of set into DIR/sub at the quality, resuming what is there,
 * through the sweep's driver (src/cli/sweep.h) as `bacillaria sweep`
 * with those flags runs it: the same files and lines. */
static int run_sweep(const char *data, const data_set *set, const char *quality)
{
    char dir[PATH_MAX], json[PATH_MAX + 32];
    snprintf(dir, sizeof dir, "%s/%s", data, set->sub);
    snprintf(json, sizeof json, "%s/%s.json", dir, set->optimize ? "optimize" : "sweep");
    struct stat sb;
    bac_sweep_args args = {.out = dir, .resume = stat(json, &sb) == 0};
    args.spec.ranges[BAC_SW_NLAMBDA] = set->nlambda;
    args.spec.ranges[BAC_SW_NRODS] = set->nrods;
    args.spec.ranges[BAC_SW_ASPECT] = set->aspect ? set->aspect : "8.7"; /* sweep's defaults */
    args.spec.ranges[BAC_SW_AMPLITUDE] = "0.84";
    args.spec.series = set->series;
    args.spec.optimize = set->optimize != 0;
    args.spec.eta_only = set->optimize == 2;
    args.spec.shard[0] = args.spec.shard[1] = 1;
    bac_scene fixed;
    bac_err err;
    bac_status st;
    bac_scene_defaults(&fixed);
    if ((set->body && (st = bac_scene_set(&fixed, bac_param_find("body"), set->body, &err))) ||
        (st = bac_scene_set(&fixed, bac_param_find("quality"), quality, &err)) ||
        (st = bac_scene_kind_defaults(&fixed, &err)))
        return bac_cli_error("sweep", st, err.msg);
    fprintf(stderr, "figures: data %s\n", dir);
    return bac_sweep_drive("sweep", &args, &fixed);
}

typedef struct {
    int nrods;
    double aspect, eta, nlambda;
} cell;

static int by_cell(const void *a, const void *b)
{
    const cell *x = a, *y = b;
    if (x->nrods != y->nrods)
        return x->nrods - y->nrods;
    return (x->aspect > y->aspect) - (x->aspect < y->aspect);
}

/* The cells of path (sweep --optimize rows) into c, sorted by N, then
 * L_r/h; their number, or 0 with the message in msg. */
static int read_cells(const char *path, cell *c, char *msg, size_t cap)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(msg, cap, "cannot read '%s'", path);
        return 0;
    }
    int n = 0, lineno = 0;
    char line[2048];
    while (fgets(line, sizeof line, f)) {
        if (++lineno == 1)
            continue;
        long row;
        double amp;
        if (n >= MAP_MAX || sscanf(line, "%ld,%d,%lf,%lf,%lf,%lf", &row, &c[n].nrods,
                                   &c[n].aspect, &amp, &c[n].nlambda, &c[n].eta) != 6) {
            fclose(f);
            snprintf(msg, cap, "%s:%d: not a row of sweep --optimize (or more than %d rows)",
                     path, lineno, MAP_MAX);
            return 0;
        }
        n++;
    }
    fclose(f);
    if (n == 0)
        snprintf(msg, cap, "%s: no rows", path);
    qsort(c, (size_t)n, sizeof *c, by_cell);
    return n;
}

/* The sums over the cells inside (eta_max >= 0.85 max_N). */
typedef struct {
    double s1, s2; /* sum of L_r/h, of its square */
    int k;         /* cells */
} inside_sums;

/* One N's cells c[i0 .. i1-1] (sorted by aspect): their rows of grid.csv
 * (nlo, nhi: the cells' extent along N) and the N's row of region.csv. */
static inside_sums region_block(FILE *g, FILE *r, const cell *c, int i0, int i1, double nlo,
                                double nhi)
{
    int best = i0;
    for (int i = i0; i < i1; i++)
        if (c[i].eta > c[best].eta)
            best = i;
    double mx = c[best].eta;
    inside_sums in = {0, 0, 0};
    for (int i = i0; i < i1; i++) {
        double ratio = mx > 0 ? c[i].eta / mx : 0;
        int ins = ratio >= 0.85;
        /* geometric midpoints between neighbouring shapes */
        double plo = i > i0 ? sqrt(c[i - 1].aspect * c[i].aspect)
                            : c[i].aspect / (i + 1 < i1 ? sqrt(c[i + 1].aspect / c[i].aspect) : 1.1);
        double phi = i + 1 < i1 ? sqrt(c[i].aspect * c[i + 1].aspect)
                                : c[i].aspect * (i > i0 ? sqrt(c[i].aspect / c[i - 1].aspect) : 1.1);
        fprintf(g, "%d,%.12g,%.17g,%.17g,%.12g,%.12g,%.12g,%.12g,%d,%.17g\n", c[i].nrods,
                c[i].aspect, c[i].eta, ratio, nlo, nhi, plo, phi, ins, c[i].nlambda);
        if (ins) {
            in.s1 += c[i].aspect;
            in.s2 += c[i].aspect * c[i].aspect;
            in.k++;
        }
    }
    /* the connected band around the best cell, its ends interpolated */
    int lo = best, hi = best;
    while (lo > i0 && c[lo - 1].eta >= 0.85 * mx)
        lo--;
    while (hi < i1 - 1 && c[hi + 1].eta >= 0.85 * mx)
        hi++;
    double blo = c[lo].aspect, bhi = c[hi].aspect;
    if (lo > i0) {
        double ra = c[lo - 1].eta / mx, rb = c[lo].eta / mx, w = (0.85 - ra) / (rb - ra);
        blo = exp(log(c[lo - 1].aspect) + w * (log(c[lo].aspect) - log(c[lo - 1].aspect)));
    }
    if (hi < i1 - 1) {
        double ra = c[hi].eta / mx, rb = c[hi + 1].eta / mx, w = (ra - 0.85) / (ra - rb);
        bhi = exp(log(c[hi].aspect) + w * (log(c[hi + 1].aspect) - log(c[hi].aspect)));
    }
    double mean_n = in.s1 / in.k, var = in.s2 / in.k - mean_n * mean_n;
    fprintf(r, "%d,%.17g,%.12g,%.17g,%.12g,%.12g,%d,%.12g,%.12g\n", c[i0].nrods, mx,
            c[best].aspect, c[best].nlambda, blo, bhi, in.k, mean_n, sqrt(var > 0 ? var : 0));
    fprintf(g, "\n"); /* a blank line between the N blocks */
    return in;
}

/* Every N's block of grid.csv (g) and region.csv (r) from the n cells c. */
static inside_sums region_all(FILE *g, FILE *r, const cell *c, int n)
{
    fprintf(g, "nrods,aspect,eta_max,ratio,nrods_lo,nrods_hi,aspect_lo,aspect_hi,inside,"
               "nlambda_eta_max\n");
    fprintf(r, "nrods,eta_max_N,aspect_at_max,nlambda_at_max,band_lo,band_hi,inside,"
               "aspect_mean,aspect_std\n");
    /* the N values, for the cells' widths along N */
    static int Ns[MAP_MAX];
    int nN = 0;
    for (int i = 0; i < n; i++)
        if (nN == 0 || Ns[nN - 1] != c[i].nrods)
            Ns[nN++] = c[i].nrods;
    inside_sums all = {0, 0, 0};
    for (int in = 0, i0 = 0; in < nN; in++) {
        int i1 = i0;
        while (i1 < n && c[i1].nrods == Ns[in])
            i1++;
        double nlo = in > 0 ? 0.5 * (Ns[in - 1] + Ns[in]) : Ns[in] - 0.5 * (nN > 1 ? Ns[1] - Ns[0] : 1);
        double nhi = in < nN - 1 ? 0.5 * (Ns[in] + Ns[in + 1])
                                 : Ns[in] + 0.5 * (nN > 1 ? Ns[nN - 1] - Ns[nN - 2] : 1);
        inside_sums b = region_block(g, r, c, i0, i1, nlo, nhi);
        all.s1 += b.s1;
        all.s2 += b.s2;
        all.k += b.k;
        i0 = i1;
    }
    return all;
}

/* map/grid.csv and map/region.csv from map/optimize.csv; the mean and
 * deviation of L_r/h over every cell inside, and the cells inside. */
static int map_region(const char *mapdir, double *mean, double *sd, int *inside, char *msg,
                      size_t cap)
{
    char path[PATH_MAX + 32];
    snprintf(path, sizeof path, "%s/optimize.csv", mapdir);
    static cell c[MAP_MAX];
    int n = read_cells(path, c, msg, cap);
    if (n == 0)
        return BAC_EXIT_INPUT;
    char *grid = NULL, *reg = NULL;
    size_t glen = 0, rlen = 0;
    FILE *g = open_memstream(&grid, &glen), *r = open_memstream(&reg, &rlen);
    if (!g || !r) {
        if (g)
            fclose(g);
        free(grid);
        snprintf(msg, cap, "out of memory");
        return -1;
    }
    inside_sums all = region_all(g, r, c, n);
    fclose(g);
    fclose(r);
    bac_err err;
    int st = bac_out_write_atomic(mapdir, "grid.csv", grid, glen, &err);
    if (!st)
        st = bac_out_write_atomic(mapdir, "region.csv", reg, rlen, &err);
    free(grid);
    free(reg);
    if (st) {
        snprintf(msg, cap, "%s", err.msg);
        return BAC_EXIT_INPUT;
    }
    *mean = all.s1 / all.k;
    double var = all.s2 / all.k - *mean * *mean;
    *sd = sqrt(var > 0 ? var : 0);
    *inside = all.k;
    return BAC_EXIT_OK;
}

/* What figures' flags set. */
typedef struct {
    const char *from, *out, *quality;
} figures_settings;

#define S(f) offsetof(figures_settings, f)
static const bac_param figures_opts[] = {
    {.name = "from", .metavar = "DIR", .type = BAC_PARAM_STR, .offset = S(from), .group = "flags",
     .help = "read the five sweep folders from DIR (as a previous\nrun left them in its OUT)"},
    {.name = "quality", .metavar = "preview|standard|fine", .type = BAC_PARAM_STR,
     .offset = S(quality), .def_text = "standard",
     .help = "the quality of the sweeps computed into OUT"},
    {.name = "out", .metavar = "DIR", .type = BAC_PARAM_STR, .offset = S(out),
     .help = "where the figures (and the data, without --from) go;\nrequired"},
    {.name = "help", .type = BAC_PARAM_HELP},
    {0}};
#undef S

static const bac_cli_cmd figures_cmd = {
    .name = "figures",
    .usage = "usage: bacillaria figures [--from DIR] [--quality preview|standard|fine] "
             "--out DIR\n\n"
             "Every figure of the model's section 8 as PNG and PDF, drawn by gnuplot with\n"
             "assets/gnuplot/figures.gp, and the chronophotograph of the fastest backward\n"
             "mode. The data are five sweep folders (sweep, series, aspect, flagellum,\n"
             "map): read from DIR (--from, as a previous run left them in its OUT), or\n"
             "computed first into OUT at --quality (default standard; restartable: run\n"
             "the same command again after a kill; each sweep shows its progress bar).\n"
             "Time on 2 idle cores: preview about 4 minutes, standard about 20 (14 of\n"
             "them the eta_max map), fine about 2.7 hours.\n",
    .scene = BAC_CLI_SCENE_NONE,
    .opts = figures_opts};

/* The five sweep folders into data, each resumed where it stopped. */
static int compute_data(const char *data, const char *quality)
{
    static const data_set sets[] = {
        {.sub = "sweep", .nlambda = "0:2:0.05", .nrods = "10,16,20:60:10", .aspect = "8.7"},
        {.sub = "series", .nlambda = "0:1:0.2", .nrods = "16", .aspect = "8.7",
         .series = "all"},
        {.sub = "aspect", .nlambda = "0:2:0.05", .nrods = "50",
         .aspect = "2.2,4,8.7,12.8,20.85"},
        {.sub = "flagellum", .body = "flagellum", .nlambda = "0:2:0.05", .nrods = "50"},
        {.sub = "map", .optimize = 2, .nrods = "10:60:5",
         .aspect = "2.2,2.7,3.3,4,4.8,5.8,7,8.7,10.5,12.8,16,20.85"}};
    for (size_t i = 0; i < sizeof sets / sizeof sets[0]; i++) {
        int st = run_sweep(data, &sets[i], quality);
        if (st)
            return st;
    }
    return BAC_EXIT_OK;
}

/* The data folders the figures read, found in DIR: the five of a
 * figures run (DIR/sweep, series, aspect, flagellum, map), or DIR itself a
 * sweep folder (DIR/sweep.csv: the sweep figures from it). Each one there,
 * its folder ('' when absent) and its quality word. */
enum { D_SWEEP, D_SERIES, D_ASPECT, D_FLAG, D_MAP, ND };
static const char *const dnames[ND] = {"sweep", "series", "aspect", "flagellum", "map"};

typedef struct {
    char dir[ND][PATH_MAX];
    char quality[ND][16];
    double aspect0; /* the L_r/h of the sweep family drawn */
} found_data;

/* The quality a sweep folder's record names ("standard"; the earlier
 * records' number 0, 1, 2 read as its word), or "" if unreadable. */
static void folder_quality(const char *dir, const char *base, char *q, size_t cap)
{
    static const char *const words[3] = {"preview", "standard", "fine"};
    char path[PATH_MAX + 32];
    snprintf(path, sizeof path, "%s/%s.json", dir, base);
    q[0] = '\0';
    json_error_t je;
    json_t *j = json_load_file(path, 0, &je);
    json_t *v = j ? json_object_get(json_object_get(j, "fixed"), "quality") : NULL;
    if (json_is_string(v))
        snprintf(q, cap, "%s", json_string_value(v));
    else if (json_is_integer(v) && json_integer_value(v) >= 0 && json_integer_value(v) <= 2)
        snprintf(q, cap, "%s", words[json_integer_value(v)]);
    json_decref(j);
}

static int readable(const char *path) { return access(path, R_OK) == 0; }

static void find_data(const char *data, found_data *fd)
{
    memset(fd, 0, sizeof *fd);
    fd->aspect0 = 8.7;
    char p[PATH_MAX + 64];
    snprintf(p, sizeof p, "%s/sweep.csv", data);
    if (readable(p)) { /* DIR is one sweep folder */
        snprintf(fd->dir[D_SWEEP], sizeof fd->dir[0], "%s", data);
        FILE *f = fopen(p, "r");
        char line[4096];
        if (f && fgets(line, sizeof line, f) && fgets(line, sizeof line, f)) {
            double a;
            if (sscanf(line, "%*d,%*d,%lf", &a) == 1)
                fd->aspect0 = a;
        }
        if (f)
            fclose(f);
    } else {
        for (int d = 0; d < ND; d++) {
            const char *file = d == D_MAP ? "optimize.csv" : "sweep.csv";
            snprintf(p, sizeof p, "%s/%s/%s", data, dnames[d], file);
            if (d == D_SERIES && readable(p)) /* and its time series */
                snprintf(p, sizeof p, "%s/series/series/row_0.csv", data);
            if (readable(p))
                snprintf(fd->dir[d], sizeof fd->dir[0], "%s/%s", data, dnames[d]);
        }
    }
    for (int d = 0; d < ND; d++)
        if (fd->dir[d][0])
            folder_quality(fd->dir[d], d == D_MAP ? "optimize" : "sweep", fd->quality[d],
                           sizeof fd->quality[0]);
}

/* The figures and the data each needs. */
static const struct {
    const char *name;
    int need[2]; /* data folders, -1: none */
} figs[] = {
    {"fig1_omega_max", {D_SWEEP, D_SERIES}}, {"fig2_u_swim", {D_SWEEP, -1}},
    {"fig3_decomposition", {D_SWEEP, D_SERIES}}, {"fig4_eta", {D_SWEEP, -1}},
    {"fig4_aspect", {D_ASPECT, D_FLAG}}, {"fig4_map", {D_MAP, -1}},
};
enum { NFIGS = sizeof figs / sizeof figs[0] };

static int fig_possible(const found_data *fd, int i)
{
    for (int k = 0; k < 2; k++)
        if (figs[i].need[k] >= 0 && !fd->dir[figs[i].need[k]][0])
            return 0;
    return 1;
}

/* Which figures the data support (said on stderr for the others), one
 * quality for all of them (into quality). 0, or the exit status when no
 * figure can be drawn or the qualities differ; nothing is made then. */
static int check_data(const char *cmd, const char *data, const found_data *fd, char *quality,
                      size_t cap, int say)
{
    int any = 0;
    for (int i = 0; i < NFIGS; i++)
        any |= fig_possible(fd, i);
    if (!any) {
        char msg[2 * PATH_MAX];
        snprintf(msg, sizeof msg,
                 "no figure can be drawn from '%s': it holds neither a sweep folder's "
                 "sweep.csv nor the folders sweep/, series/, aspect/, flagellum/, map/ of a "
                 "figures run (run figures without --from to compute them)",
                 data);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    quality[0] = '\0';
    int first = -1;
    for (int d = 0; d < ND; d++) {
        if (!fd->dir[d][0] || !fd->quality[d][0])
            continue;
        if (first < 0) {
            first = d;
            snprintf(quality, cap, "%s", fd->quality[d]);
        } else if (strcmp(fd->quality[d], quality) != 0) {
            char msg[3 * PATH_MAX];
            snprintf(msg, sizeof msg,
                     "the data mix qualities: %s is %s, %s is %s (one figure set has one "
                     "quality)",
                     fd->dir[first], quality, fd->dir[d], fd->quality[d]);
            return bac_cli_error(cmd, BAC_EINPUT, msg);
        }
    }
    if (!quality[0])
        snprintf(quality, cap, "standard");
    for (int i = 0; i < NFIGS && say; i++) {
        if (fig_possible(fd, i))
            continue;
        char why[256] = "";
        for (int k = 0; k < 2; k++)
            if (figs[i].need[k] >= 0 && !fd->dir[figs[i].need[k]][0]) {
                size_t n = strlen(why);
                snprintf(why + n, sizeof why - n, "%s%s/", n ? " and " : "",
                         dnames[figs[i].need[k]]);
            }
        fprintf(stderr, "bacillaria %s: not drawn: %s (no %s data in '%s')\n", cmd,
                figs[i].name, why, data);
    }
    return BAC_EXIT_OK;
}

/* Figure 3's chronophotograph: the fastest backward mode of sc (N = 16),
 * located by bac_optimize, rendered into out/fig3_chronophotograph.png. */
static int chronophotograph(const char *cmd, const bac_scene *sc, const char *quality,
                            const char *out, bac_optimum *o)
{
    bac_optimize_opts oo;
    bac_optimize_opts_default(&oo);
    bac_err err;
    int st;
    /* a few seconds at standard: the elapsed time on a terminal meanwhile */
    bac_cli_busy *bar = bac_cli_busy_start("figure 3: the fastest backward mode", 0.0);
    st = bac_optimize(sc, &oo, o, &err);
    bac_cli_busy_stop(bar);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    char nl[32], chrono[PATH_MAX + 16];
    snprintf(nl, sizeof nl, "%.6f", o->nlambda_speed_max);
    snprintf(chrono, sizeof chrono, "%s/chrono", out);
    char *rargs[] = {"render", "--chronophotograph", "--nlambda", nl, "--quality",
                     (char *)quality, "--size", "1200x900", "--out", chrono, NULL};
    if ((st = bac_cmd_render(10, rargs)))
        return st;
    char src[PATH_MAX + 64], dst[PATH_MAX + 64], msg[3 * PATH_MAX];
    snprintf(src, sizeof src, "%s/chronophotograph.png", chrono);
    snprintf(dst, sizeof dst, "%s/fig3_chronophotograph.png", out);
    if (rename(src, dst) != 0) {
        snprintf(msg, sizeof msg, "cannot move '%s' to '%s'", src, dst);
        return bac_cli_error(cmd, BAC_EIO, msg);
    }
    rmdir(chrono);
    return BAC_EXIT_OK;
}

/* gnuplot draws every figure from data into out; 0 or the exit status. */
static int plot(const char *cmd, const found_data *fd, const char *quality, const char *out,
                double rmean, double rsd, int rin, double nl_back)
{
    char script[PATH_MAX];
    if (!bac_cli_find_data("assets/gnuplot/figures.gp", script, sizeof script))
        return bac_cli_error(cmd, BAC_EINPUT,
                             "cannot find assets/gnuplot/figures.gp (set BAC_DATA)");
    char expr[7 * PATH_MAX + 512], rm[32] = "NaN", rs[32] = "NaN"; /* gnuplot's NaN */
    if (isfinite(rmean))
        snprintf(rm, sizeof rm, "%.6g", rmean);
    if (isfinite(rsd))
        snprintf(rs, sizeof rs, "%.6g", rsd);
    snprintf(expr, sizeof expr,
             "dsweep='%s'; dseries='%s'; daspect='%s'; dflag='%s'; dmap='%s'; out='%s'; "
             "quality='%s'; aspect0=%.12g; region_mean=%s; region_std=%s; "
             "region_cells=%d; nl_back=%.6g",
             fd->dir[D_SWEEP], fd->dir[D_SERIES], fd->dir[D_ASPECT], fd->dir[D_FLAG],
             fd->dir[D_MAP], out, quality, fd->aspect0, rm, rs, rin, nl_back);
    int code = bac_cli_gnuplot(script, expr);
    if (code != 0) {
        char msg[128];
        /* not started: gnuplot is missing; started and failed: its own
         * messages above say what (the data or the script) */
        if (code == -1 || code == 127)
            snprintf(msg, sizeof msg, "gnuplot could not be run (not installed? "
                                      "scripts/install-deps)");
        else
            snprintf(msg, sizeof msg, "gnuplot failed (status %d): its messages above say why",
                     code);
        return bac_cli_error(cmd, code == -1 || code == 127 ? BAC_EINPUT : BAC_EIO, msg);
    }
    return BAC_EXIT_OK;
}

static int figures_in(const char *cmd, const figures_settings *fsp, const bac_scene *scp);

int bac_cmd_figures(int argc, char **argv)
{
    const char *cmd = "figures";
    figures_settings fs = {.from = NULL};
    int st = bac_cli_parse(&figures_cmd, argc, argv, &fs, NULL);
    if (st != BAC_CLI_GO)
        return st;
    if (!fs.out)
        return bac_cli_error(cmd, BAC_EINPUT, "--out DIR is required");
    /* the quality's words come from the scene table, as for every command */
    bac_scene sc;
    bac_scene_defaults(&sc);
    bac_err err;
    if (bac_scene_set(&sc, bac_param_find("quality"), fs.quality, &err)) {
        char msg[BAC_ERR_LEN + 16];
        snprintf(msg, sizeof msg, "--quality: %s", err.msg);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    if (fs.from && !*fs.from)
        return bac_cli_error(cmd, BAC_EINPUT, "--from: empty folder name");
    /* --from's data are checked before OUT is touched; an OUT this run made
     * is removed again if it fails and leaves it empty */
    found_data fd;
    char quality[16];
    if (fs.from) {
        find_data(fs.from, &fd);
        if ((st = check_data(cmd, fs.from, &fd, quality, sizeof quality, 1)))
            return st;
    }
    struct stat sb;
    int made = stat(fs.out, &sb) != 0;
    if (bac_out_prepare_dir(fs.out, &err))
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);
    st = figures_in(cmd, &fs, &sc);
    if (st && made)
        rmdir(fs.out); /* only if empty */
    return st;
}

/* The figures into fs->out, the folder there; 0 or the exit status. */
static int figures_in(const char *cmd, const figures_settings *fsp, const bac_scene *scp)
{
    figures_settings fs = *fsp;
    bac_scene sc = *scp;
    int st;
    const char *data = fs.from ? fs.from : fs.out;
    if (!fs.from && (st = compute_data(data, fs.quality)))
        return st;
    found_data fd;
    char quality[16];
    find_data(data, &fd);
    if ((st = check_data(cmd, data, &fd, quality, sizeof quality, !fs.from)))
        return st;
    /* the chronophotograph at the data's quality: one set, one quality */
    bac_err err;
    if (bac_scene_set(&sc, bac_param_find("quality"), quality, &err))
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);
    char msg[3 * PATH_MAX];
    double rmean = NAN, rsd = NAN;
    int rin = 0;
    if (fd.dir[D_MAP][0] && (st = map_region(fd.dir[D_MAP], &rmean, &rsd, &rin, msg, sizeof msg)))
        return bac_cli_error(cmd, st < 0 ? BAC_ENOMEM : BAC_EINPUT, msg);
    bac_optimum o;
    if ((st = chronophotograph(cmd, &sc, quality, fs.out, &o)) ||
        (st = plot(cmd, &fd, quality, fs.out, rmean, rsd, rin, o.nlambda_speed_max)))
        return st;
    printf("wrote in %s:", fs.out);
    for (int i = 0; i < NFIGS; i++)
        if (fig_possible(&fd, i))
            printf(" %s", figs[i].name);
    printf(" (.png, .pdf) and fig3_chronophotograph.png (N_lambda %.4f, U_swim %.4f L_c/T), "
           "%s quality, from %s\n",
           o.nlambda_speed_max, o.U_swim_at_speed_max, quality, data);
    if (fd.dir[D_MAP][0])
        printf("eta_max map: L_r/h within 15%% of each N's best: mean %.3g, standard deviation "
               "%.3g (%d cells)\n",
               rmean, rsd, rin);
    return BAC_EXIT_OK;
}
