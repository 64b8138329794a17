/*
 * cmd_gait.c: `bacillaria gait`, a search of a family of sliding laws for
 * a better gait than the best travelling sine wave (docs/model.md section 11;
 * the families and objectives are src/study/gait.h).
 *
 *   bacillaria gait [scene flags] [--family step|phases|harmonics|interfaces]
 *                   [--harmonics K] [--objective eta|speed|turn|pumping|epsilon]
 *                   [--pareto W] [--starts S] [--maxeval M] [--seed S]
 *                   [--resume] --out DIR
 *
 * The search is NLopt's (Debian libnlopt-dev; derivative-free: BOBYQA, or
 * COBYLA for one parameter), from S starts: the baseline mapped into the
 * family, then random members (seeded), each at most M evaluations, one
 * period each. The baseline: for eta and speed the best sine wave of
 * `optimize` (its N_lambda), else the scene's own sine; speed compares at
 * the baseline's power.
 *
 * --pareto W: the front of |U_swim| against eta over the family. W runs
 * (each of S starts), run k maximising w log(eta / eta_b) + (1 - w)
 * log(|U_swim| / U_b), w = 1 - k / (W - 1) from eta alone to speed alone,
 * eta_b and U_b the best sine waves'; the first start of each run is the
 * best member of the run before (the eta-best sine for the first). The
 * front is the members no other evaluated member beats in both.
 *
 * Written: DIR/gait_search.json (the search: settings, scene, columns; a
 * --resume must match it), DIR/gait.csv (every evaluation as it is made:
 * its number, start, objective, seconds since the search began, then eta
 * and U_swim, or Q_mean and epsilon with --wall, then the parameters),
 * DIR/best_sliding.csv (the best member as a --sliding file, t in periods,
 * L in L_r, which `run --sliding` reads back: checked here, the objective
 * again; its period's summary, as `run` writes it, DIR/best_summary.json),
 * DIR/gait_curves.csv (the best member's and the baseline's L_n(t)
 * on 201 instants, for the figure), DIR/gait.json (family, objective,
 * baseline, best, gain, the parameters, evaluations and time), the figure
 * DIR/gait.png/.pdf (src/cli/gait_figure.c); with --pareto also
 * DIR/pareto.csv, DIR/front/eNNNNNN.csv (every front member's sliding file),
 * DIR/pareto_sine.csv and pareto.png/.pdf. Progress on stderr.
 *
 * Restart: every evaluation is appended to gait.csv as one whole line (a
 * single write; fsync'd at most once a second: a killed process loses no
 * written line, only a machine crash could). --resume reads the lines back
 * and runs the same search again, answering NLopt from the record while
 * it asks for the recorded members (bitwise: %.17g reads back exactly), so
 * the search retraces its path at no cost and goes on computing where the
 * record ends. A record that is not this search's is refused; a cut last
 * line or a line that is not a record ends the record there. One search a
 * folder: DIR/.gait.lock.
 *
 * What the record answers is checked (issue 21): when the replay ends (the
 * search asks past the record, asks another member than the one recorded,
 * or ends before the record does), and before anything is cut off or
 * appended to gait.csv, the lines the results can come from are run again:
 * the best so far and the last line met (the one that steered the search
 * last), with --pareto every member of the front of the lines met (the
 * final front's members from the record are among them). Each must
 * reproduce its objective and its two numbers within RERUN_TOL, else the
 * run is refused, naming file:line and both values (exit 2, nothing
 * changed). Then every line not replayed is dropped, a note naming the file,
 * the lines and why. The best is run again at the end from the file
 * written (best_sliding.csv, staged: the result's files are replaced
 * together, gait.json last, only once it reproduces).
 */
#include <errno.h>
#include <fcntl.h>
#include <jansson.h>
#include <limits.h>
#include <math.h>
#include <nlopt.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/cli.h"
#include "cli/gait_figure.h"
#include "cli/sweep.h"
#include "core/bac_clock.h"
#include "io/output.h"
#include "io/sliding_file.h"
#include "model/body.h"
#include "study/gait.h"
#include "model/kinds.h"
#include "study/optimize.h"
#include "model/sliding.h"

static const double PI = 3.14159265358979323846;

/* How closely a line of gait.csv must reproduce when run again (relative,
 * the largest over the objective and the line's two numbers; the weighted
 * objective of --pareto, a sum of logarithms, absolutely). Measured: an
 * honest resume runs every line again bitwise (0: all 120 lines of a
 * phases search at N = 6, preview, and all 8 at N = 16, standard, with 1 or
 * 2 threads: one thread a sample and one BLAS thread each, so no sum changes
 * order), and the best read back from best_sliding.csv to 4e-16 to 1e-15
 * (the file's %.17g of L / L_r); 1e-10 is five decades above that, for
 * another build's round-off, and the printed objective's tenth digit. */
#define RERUN_TOL 1e-10

typedef struct {
    int family, harmonics, objective, pareto, starts, maxeval, seed, resume;
    const char *out, *from;
} gait_settings;

#define S(f) offsetof(gait_settings, f)
static const bac_opt gait_opts[] = {
    {.name = "family", .type = BAC_OPT_CHOICE, .offset = S(family),
     .choices = BAC_GAIT_FAMILIES, .def = "phases", .group = "search",
     .help = "step: the sine wave's phase step (what optimize\n"
             "searches); phases: every interface's own phase;\n"
             "harmonics: a travelling wave of K harmonics;\n"
             "interfaces: every interface its own peak, phase\n"
             "and K harmonics (2 K (N - 1) - 1 parameters)"},
    {.name = "harmonics", .metavar = "K", .type = BAC_OPT_INT, .offset = S(harmonics), .min = 1,
     .max = 8, .def = "3", .help = "harmonics of the families harmonics and\ninterfaces"},
    {.name = "objective", .type = BAC_OPT_CHOICE, .offset = S(objective),
     .choices = "eta|speed|turn|pumping|epsilon", .def = "eta",
     .help = "what to maximise: eta; |U_swim| at the baseline's\n"
             "power; |dtheta|; with --wall |Q_mean| or epsilon"},
    {.name = "pareto", .metavar = "W", .type = BAC_OPT_INT, .offset = S(pareto), .min = 0,
     .max = 101, .def = "0",
     .help = "the front of |U_swim| against eta instead: W runs\n"
             "from eta alone to speed alone (W >= 2; 0: off)"},
    {.name = "starts", .metavar = "S", .type = BAC_OPT_INT, .offset = S(starts), .min = 1,
     .max = 100, .def = "3", .help = "starts (a run): the baseline, then random members"},
    {.name = "maxeval", .metavar = "M", .type = BAC_OPT_INT, .offset = S(maxeval), .min = 2,
     .max = 100000, .def = "200", .help = "evaluations (periods) a start at most"},
    {.name = "seed", .metavar = "S", .type = BAC_OPT_INT, .offset = S(seed), .min = 0,
     .max = 1000000000, .def = "1", .help = "the random starts' seed"},
    {.name = "from", .metavar = "DIR", .type = BAC_OPT_STR, .offset = S(from),
     .help = "the first start is the best member of the gait\n"
             "search in DIR (its gait.json), in this family\n"
             "(step in any; phases, harmonics in interfaces)"},
    {.name = "resume", .type = BAC_OPT_FLAG, .offset = S(resume), .group = "flags",
     .help = "go on with the search in DIR after a kill"},
    {.name = "out", .metavar = "DIR", .type = BAC_OPT_STR, .offset = S(out),
     .help = "where the search's files go; required"},
    {.name = "help", .type = BAC_OPT_HELP},
    {0}};
#undef S

static const bac_cli_cmd gait_cmd = {
    .name = "gait",
    .usage = "usage: bacillaria gait [scene flags] [--family F] [--objective O | --pareto W] "
             "[--resume] --out DIR\n\n"
             "Search a family of sliding laws for a better gait than the best sine wave\n"
             "(NLopt, derivative-free, several starts), one period an evaluation; the best\n"
             "as DIR/best_sliding.csv for run --sliding, the history in DIR/gait.csv\n"
             "(--resume goes on from it after a kill).\n",
    .scene = BAC_CLI_SCENE_UNLISTED,
    .opts = gait_opts};

/* One evaluation: its run, objective, seconds and two of the period's
 * numbers (eta and U_swim; Q_mean and epsilon for --wall); its parameters
 * are row i of the search's X. */
typedef struct {
    int start;
    double obj, secs, a, b;
} record;

typedef struct {
    bac_gait g;
    bac_scene scene;
    int n, wall;
    int W, starts;            /* runs (--pareto W, else 1) and starts a run */
    double w, eta_ref, u_ref; /* --pareto: the run's weight, the references */
    int fd;
    char cpath[PATH_MAX + 32];
    double t0, soff, synced;
    record *R; /* every evaluation so far, replayed ones first */
    double *X;
    long nrec, cap;
    long nreplay; /* records read back; R[pos..nreplay) still to be met */
    long pos;
    off_t *ends;  /* byte offset in gait.csv where record i ends */
    off_t header_end;
    unsigned char *checked; /* record i was run again and reproduced */
    long ncheck;            /* lines run again */
    double check_max;       /* their largest difference (RERUN_TOL's measure) */
    int replay_over;        /* the record is checked and cut to what was met */
    /* --resume: gait.csv's tail after the last whole record (its lines
     * tail_first..tail_last), and why it is no record (NULL: no tail) */
    long tail_first, tail_last;
    const char *tail_why;
    int start, total;
    bac_cli_bar bar; /* over the evaluations to compute (total less those on record) */
    long ibest, irun; /* the best so far, and the best of this run */
    nlopt_opt opt;
    bac_status st;
    char msg[PATH_MAX + 1024];
} search;

/* --pareto W: run k's weight on log eta, from 1 (eta alone) to 0 (speed). */
static double run_weight(int k, int W) { return W > 1 ? 1.0 - (double)k / (W - 1) : 1.0; }

static double *xrow(const search *s, long i) { return s->X + (size_t)i * (size_t)s->n; }

static double scalarised(const search *s, double w, double eta, double u)
{
    return w * log(fmax(eta, 1e-300) / s->eta_ref) +
           (1 - w) * log(fmax(fabs(u), 1e-300) / s->u_ref);
}

static int grow(search *s)
{
    if (s->nrec < s->cap)
        return 0;
    long cap = s->cap ? 2 * s->cap : 1024;
    record *R = realloc(s->R, (size_t)cap * sizeof *R);
    if (R)
        s->R = R;
    double *X = realloc(s->X, (size_t)cap * (size_t)(s->n ? s->n : 1) * sizeof *X);
    if (X)
        s->X = X;
    off_t *E = realloc(s->ends, (size_t)cap * sizeof *E);
    if (E)
        s->ends = E;
    unsigned char *C = realloc(s->checked, (size_t)cap);
    if (C) {
        memset(C + s->cap, 0, (size_t)(cap - s->cap));
        s->checked = C;
    }
    if (!R || !X || !E || !C)
        return -1;
    s->cap = cap;
    return 0;
}

static void note_best(search *s, long i)
{
    if (s->ibest < 0 || s->R[i].obj > s->R[s->ibest].obj)
        s->ibest = i;
    if (s->irun < 0 || s->R[i].obj > s->R[s->irun].obj)
        s->irun = i;
}

static double fail(search *s, bac_status st)
{
    s->st = st;
    nlopt_force_stop(s->opt);
    return -HUGE_VAL;
}

/* Record i (line i + 2 of gait.csv) run again: its member's period, and
 * the objective of its run's weight. BAC_EINPUT, naming the line and both
 * values, when it does not reproduce within RERUN_TOL. */
static bac_status check_line(search *s, long i)
{
    if (s->checked[i])
        return BAC_OK;
    bac_err err;
    double v = 0.0;
    bac_period p;
    bac_status st = bac_gait_value(&s->g, &s->scene, xrow(s, i), &v, &p, &err);
    if (st) {
        snprintf(s->msg, sizeof s->msg, "--resume: %s:%ld: evaluation %ld run again: %s",
                 s->cpath, i + 2, i + 1, err.msg);
        return st;
    }
    const record *r = &s->R[i];
    double a = s->wall ? p.Q_mean : p.eta, b = s->wall ? p.epsilon : p.U_swim;
    bac_period_free(&p);
    int weighted = s->W > 1; /* --pareto: a sum of logarithms, compared absolutely */
    if (weighted)
        v = scalarised(s, run_weight(r->start / s->starts, s->W), a, b);
    const char *names[3] = {"objective", s->wall ? "Q_mean" : "eta",
                            s->wall ? "epsilon" : "U_swim"};
    const double rec[3] = {r->obj, r->a, r->b}, again[3] = {v, a, b};
    int worst = 0;
    double dmax = -1.0;
    for (int k = 0; k < 3; k++) {
        double scale = k == 0 && weighted ? 1.0 : fmax(fabs(rec[k]), fabs(again[k]));
        double d = rec[k] == again[k] ? 0.0 : fabs(rec[k] - again[k]) / scale;
        if (!(d <= dmax)) { /* NaN is the worst */
            dmax = d;
            worst = k;
        }
    }
    s->ncheck++;
    if (!(dmax <= RERUN_TOL)) {
        snprintf(s->msg, sizeof s->msg,
                 "--resume: %s:%ld: evaluation %ld does not reproduce: %s %.10g on record, "
                 "%.10g run again (%s difference %.1e, tolerance %.0e): the file was edited, or "
                 "written by another build; nothing changed",
                 s->cpath, i + 2, i + 1, names[worst], rec[worst], again[worst],
                 worst == 0 && weighted ? "absolute" : "relative", dmax, RERUN_TOL);
        return BAC_EINPUT;
    }
    s->check_max = fmax(s->check_max, dmax);
    s->checked[i] = 1;
    return BAC_OK;
}

static long front(const search *s, long m, long *idx);

/* The replay is over (why: the reason the records not met are dropped):
 * the lines met that a result can come from are run again (the best, the
 * last, with --pareto the front), then gait.csv is cut to the lines met, a
 * note naming every line dropped and why. Once; 0, or the search's status
 * set (nothing changed in the file). */
static int end_replay(search *s, const char *why)
{
    if (s->replay_over)
        return 0;
    s->replay_over = 1;
    long m = s->pos < s->nreplay ? s->pos : s->nreplay;
    if (m > 0) {
        long ib = 0;
        for (long i = 1; i < m; i++)
            if (s->R[i].obj > s->R[ib].obj)
                ib = i;
        bac_status st = check_line(s, ib);
        if (!st)
            st = check_line(s, m - 1);
        if (!st && s->W > 1) { /* the front of the lines met */
            long *idx = malloc((size_t)m * sizeof *idx);
            long nf = idx ? front(s, m, idx) : -1;
            if (nf < 0) {
                snprintf(s->msg, sizeof s->msg, "out of memory for the front");
                st = BAC_ENOMEM;
            }
            for (long k = 0; !st && k < nf; k++)
                st = check_line(s, idx[k]);
            free(idx);
        }
        if (st) {
            s->st = st;
            return -1;
        }
        fprintf(stderr,
                "bacillaria gait: resume: %ld of the %ld evaluations replayed run again: they "
                "reproduce (largest relative difference %.1e, tolerance %.0e)\n",
                s->ncheck, m, s->check_max, RERUN_TOL);
    }
    if (m < s->nreplay) {
        if (s->nreplay - m > 1)
            fprintf(stderr, "bacillaria gait: resume: %s lines %ld-%ld dropped (evaluations "
                            "%ld-%ld): %s; the search computes what it asks\n",
                    s->cpath, m + 2, s->nreplay + 1, m + 1, s->nreplay, why);
        else
            fprintf(stderr, "bacillaria gait: resume: %s line %ld dropped (evaluation %ld): %s\n",
                    s->cpath, m + 2, m + 1, why);
    }
    if (s->tail_why) {
        if (s->tail_last > s->tail_first)
            fprintf(stderr, "bacillaria gait: resume: %s lines %ld-%ld dropped: line %ld is %s\n",
                    s->cpath, s->tail_first, s->tail_last, s->tail_first, s->tail_why);
        else
            fprintf(stderr, "bacillaria gait: resume: %s line %ld dropped: it is %s\n", s->cpath,
                    s->tail_first, s->tail_why);
    }
    if (m < s->nreplay || s->tail_why) {
        off_t at = m ? s->ends[m - 1] : s->header_end;
        if (ftruncate(s->fd, at) != 0) {
            snprintf(s->msg, sizeof s->msg, "output: cannot cut '%s': %s", s->cpath,
                     strerror(errno));
            s->st = BAC_EIO;
            return -1;
        }
    }
    s->nreplay = s->nrec = m;
    return 0;
}

static double objective(unsigned n, const double *x, double *grad, void *data)
{
    (void)grad;
    search *s = data;
    if (s->st)
        return -HUGE_VAL;
    if (s->pos < s->nreplay) { /* the record answers, while it is this path */
        const record *r = &s->R[s->pos];
        if (r->start == s->start && !memcmp(xrow(s, s->pos), x, n * sizeof *x)) {
            note_best(s, s->pos);
            return s->R[s->pos++].obj;
        }
    }
    if (!s->replay_over) {
        char why[160];
        snprintf(why, sizeof why,
                 "at evaluation %ld the search asks for another member than the one recorded "
                 "(another build of the program or of NLopt, or the line was edited)",
                 s->pos + 1);
        if (end_replay(s, why))
            return fail(s, s->st);
    }
    bac_err err;
    double v = 0.0;
    bac_period p;
    bac_status st = bac_gait_value(&s->g, &s->scene, x, &v, &p, &err);
    if (st) {
        snprintf(s->msg, sizeof s->msg, "%s", err.msg);
        return fail(s, st);
    }
    double a = s->wall ? p.Q_mean : p.eta, b = s->wall ? p.epsilon : p.U_swim;
    bac_period_free(&p);
    if (!isfinite(a) || !isfinite(b)) {
        snprintf(s->msg, sizeof s->msg, "gait: evaluation %ld: %s is not finite", s->nrec + 1,
                 !isfinite(a) ? (s->wall ? "Q_mean" : "eta") : (s->wall ? "epsilon" : "U_swim"));
        return fail(s, BAC_ENUM);
    }
    if (s->w >= 0)
        v = scalarised(s, s->w, a, b);
    if (grow(s)) {
        snprintf(s->msg, sizeof s->msg, "out of memory for the search's record");
        return fail(s, BAC_ENOMEM);
    }
    double now = bac_clock_seconds(), el = s->soff + (now - s->t0);
    long i = s->nrec++;
    s->R[i] = (record){.start = s->start, .obj = v, .secs = el, .a = a, .b = b};
    memcpy(xrow(s, i), x, n * sizeof *x);
    char *line = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&line, &len);
    if (!f) {
        snprintf(s->msg, sizeof s->msg, "out of memory for a line of gait.csv");
        return fail(s, BAC_ENOMEM);
    }
    fprintf(f, "%ld,%d,%.17g,%.3f,%.17g,%.17g", i + 1, s->start, v, el, a, b);
    for (unsigned k = 0; k < n; k++)
        fprintf(f, ",%.17g", x[k]);
    fprintf(f, "\n");
    fclose(f);
    char why[256];
    int sync = now - s->synced > 1.0;
    int bad = bac_cli_write_whole(s->fd, line, len, sync, why, sizeof why);
    free(line);
    if (bad) {
        snprintf(s->msg, sizeof s->msg, "output: cannot append to '%s': %s", s->cpath, why);
        return fail(s, BAC_EIO);
    }
    if (sync)
        s->synced = now;
    s->ends[i] = lseek(s->fd, 0, SEEK_END);
    s->pos = s->nrec;
    note_best(s, i);
    /* every evaluation costs alike (one period of one scene): NLopt may
     * stop before the total, so the time left is at most what is said */
    snprintf(s->bar.note, sizeof s->bar.note, "best %.6g", s->R[s->ibest].obj);
    bac_cli_bar_step(&s->bar, (int)(i - s->nreplay), -1.0);
    return v;
}

/* The member as the text of sliding data (*buf malloc'd), L in L_r, the
 * closing row at t = 1 (the reader's rule). */
static bac_status sliding_text(const bac_sliding_data *tab, double Lr, char **buf, size_t *size,
                               bac_err *err)
{
    *buf = NULL;
    *size = 0;
    FILE *f = open_memstream(buf, size);
    if (!f)
        return bac_fail(err, BAC_ENOMEM, "gait: out of memory for the sliding file");
    fprintf(f, "t");
    for (int n = 0; n < tab->interfaces; n++)
        fprintf(f, ",L%d", n + 1);
    fprintf(f, "\n");
    for (int j = 0; j <= tab->rows; j++) {
        int r = j % tab->rows;
        fprintf(f, "%.17g", j == tab->rows ? 1.0 : tab->t[r]);
        for (int n = 0; n < tab->interfaces; n++)
            fprintf(f, ",%.17g", tab->L[(size_t)r * tab->interfaces + n] / Lr);
        fprintf(f, "\n");
    }
    fclose(f);
    return BAC_OK;
}

/* The member x of g as the text of sliding data (*buf malloc'd). */
static bac_status member_text(const bac_gait *g, const bac_scene *sc, const double *x,
                              char **buf, size_t *size, bac_err *err)
{
    bac_sliding_data tab;
    bac_status st = bac_gait_table(g, sc, x, 0, &tab, err);
    *buf = NULL;
    if (!st)
        st = sliding_text(&tab, sc->aspect, buf, size, err);
    bac_gait_table_free(&tab);
    return st;
}

/* The member x of g as sliding data in DIR/NAME. */
static bac_status write_member(const bac_gait *g, const bac_scene *sc, const double *x,
                               const char *dir, const char *name, bac_err *err)
{
    char *buf;
    size_t size;
    bac_status st = member_text(g, sc, x, &buf, &size, err);
    if (!st)
        st = bac_out_write_atomic(dir, name, buf, size, err);
    free(buf);
    return st;
}

/* gait_curves.csv, staged in DIR: L_n(t) / L_r of the best member (the
 * law table the solver reads, trigonometric interpolation) and of the
 * baseline sine, 201 instants an interface, a blank line between interfaces
 * (gnuplot's grid blocks). */
static bac_status stage_curves(const bac_gait *g, const bac_scene *sc, const double *x,
                               double dphi, const char *dir, bac_out_staged *stg, bac_err *err)
{
    bac_sliding_data tab;
    bac_status st = bac_gait_table(g, sc, x, 0, &tab, err);
    if (st)
        return st;
    bac_scene tsc = *sc, ssc = *sc;
    tsc.sliding_table = &tab;
    tsc.sliding_law = bac_sliding_kind_for_data(-1);
    ssc.sliding_law = bac_sliding_kind_default(); /* the baseline: the sine wave */
    ssc.nlambda = dphi * (sc->nrods - 1) / (2 * PI);
    bac_waveform_parse("1:1:0", &ssc.waveform, err);
    bac_sliding lb = {0}, ls = {0};
    const int I = sc->nrods - 1;
    double *L = malloc(2 * (size_t)I * sizeof *L);
    char *buf = NULL;
    size_t size = 0;
    FILE *f = NULL;
    if (!L || !(f = open_memstream(&buf, &size)))
        st = bac_fail(err, BAC_ENOMEM, "gait: out of memory for the curves");
    if (!st && !(st = bac_sliding_init(&lb, &tsc, err)) && !(st = bac_sliding_init(&ls, &ssc, err))) {
        fprintf(f, "t,interface,L_best,L_baseline\n");
        double *Lb = L, *Ls = L + I;
        for (int n = 0; n < I; n++) {
            if (n)
                fprintf(f, "\n");
            for (int j = 0; j <= 200; j++) {
                double t = j / 200.0;
                bac_sliding_eval(&lb, t, Lb, NULL);
                bac_sliding_eval(&ls, t, Ls, NULL);
                fprintf(f, "%.4f,%d,%.10g,%.10g\n", t, n + 1, Lb[n] / sc->aspect,
                        Ls[n] / sc->aspect);
            }
        }
    }
    if (f)
        fclose(f);
    if (!st)
        st = bac_out_stage(dir, "gait_curves.csv", buf, size, stg, err);
    free(buf);
    free(L);
    bac_sliding_free(&lb);
    bac_sliding_free(&ls);
    bac_gait_table_free(&tab);
    return st;
}

/* The baselines: the best sine of optimize for eta and speed (--pareto:
 * both), else the scene's own; the phase step, value and power of the one
 * the search starts from. */
typedef struct {
    double dphi, value, power, nlambda;
    double eta_max, nl_eta, speed_max, nl_speed; /* --pareto */
} base_line;

static int baseline(const char *cmd, const bac_gait *g, const bac_scene *sc, int pareto,
                    base_line *bl)
{
    bac_err err;
    bac_status st;
    bac_scene b = *sc;
    if (pareto || g->objective == BAC_GAIT_ETA || g->objective == BAC_GAIT_SPEED) {
        bac_optimize_opts oo;
        bac_optimize_opts_default(&oo);
        if (pareto)
            oo.speed = 1;
        bac_optimum o;
        if ((st = bac_optimize(sc, &oo, &o, &err)))
            return bac_cli_error(cmd, st, err.msg);
        b.nlambda = g->objective == BAC_GAIT_SPEED ? o.nlambda_speed_max : o.nlambda_eta_max;
        bl->eta_max = o.eta_max;
        bl->nl_eta = o.nlambda_eta_max;
        bl->speed_max = fabs(o.U_swim_at_speed_max);
        bl->nl_speed = o.nlambda_speed_max;
    }
    bl->nlambda = b.nlambda;
    bl->dphi = 2 * PI * b.nlambda / (sc->nrods - 1);
    bac_gait step = *g;
    step.family = BAC_GAIT_STEP;
    bac_period p;
    if ((st = bac_gait_value(&step, &b, &bl->dphi, &bl->value, &p, &err)))
        return bac_cli_error(cmd, st, err.msg);
    bl->power = p.P_swim;
    bac_period_free(&p);
    return BAC_EXIT_OK;
}

/* Whether the family reads --harmonics (step and phases are sines). */
static int uses_harmonics(const gait_settings *gs)
{
    return gs->family == BAC_GAIT_HARMONICS || gs->family == BAC_GAIT_INTERFACES;
}

/* gait_search.json: what makes this search this search. */
static char *search_record(const gait_settings *gs, const bac_scene *sc, const char *header,
                           const json_t *from)
{
    char fw[16], ow[16];
    json_t *o = json_object();
    json_object_set_new(o, "program", json_string("bacillaria gait"));
    json_object_set_new(o, "family",
                        json_string(bac_choice_word(gait_opts[0].choices, gs->family, fw, sizeof fw)));
    json_object_set_new(o, "harmonics", json_integer(uses_harmonics(gs) ? gs->harmonics : 1));
    json_object_set_new(o, "objective", gs->pareto ? json_string("pareto")
                                                   : json_string(bac_choice_word(
                                                         gait_opts[2].choices, gs->objective, ow,
                                                         sizeof ow)));
    json_object_set_new(o, "pareto", json_integer(gs->pareto));
    json_object_set_new(o, "starts", json_integer(gs->starts));
    json_object_set_new(o, "maxeval", json_integer(gs->maxeval));
    json_object_set_new(o, "seed", json_integer(gs->seed));
    json_object_set_new(o, "columns", json_string(header));
    json_object_set_new(o, "scene", bac_sweep_scene_record(sc, 0, 0));
    if (from)
        json_object_set(o, "from", (json_t *)from);
    char *t = json_dumps(o, JSON_INDENT(2) | JSON_SORT_KEYS | JSON_REAL_PRECISION(17));
    json_decref(o);
    return t;
}

/* --resume: the records of gait.csv (text, its header known), as far as
 * they are whole, valid and in order; the rest (s->tail_*) is cut off the
 * file when the replay ends (end_replay), after the check. */
static int read_records(const char *cmd, search *s, const char *text, size_t len,
                        const char *header, int runs)
{
    size_t hl = strlen(header);
    if (len < hl + 1 || memcmp(text, header, hl) || text[hl] != '\n') {
        char msg[PATH_MAX + 96];
        snprintf(msg, sizeof msg, "--resume: '%s' does not begin with this search's header",
                 s->cpath);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    size_t at = hl + 1;
    s->header_end = (off_t)at;
    long line = 1;
    const char *why = NULL;
    while (at < len) {
        const char *nl = memchr(text + at, '\n', len - at);
        line++;
        if (!nl) {
            why = "cut short (no newline)";
            break;
        }
        if (grow(s)) {
            return bac_cli_error(cmd, BAC_ENOMEM, "out of memory for the search's record");
        }
        char *end;
        const char *p = text + at;
        long e = strtol(p, &end, 10);
        record r = {0};
        int ok = end != p && *end == ',' && e == s->nrec + 1;
        if (ok) {
            p = end + 1;
            long st = strtol(p, &end, 10);
            ok = end != p && *end == ',' && st >= 0 && st < runs &&
                 (s->nrec == 0 || st >= s->R[s->nrec - 1].start);
            r.start = (int)st;
        }
        double *dst[4] = {&r.obj, &r.secs, &r.a, &r.b};
        for (int k = 0; ok && k < 4 + s->n; k++) {
            p = end + 1;
            double v = strtod(p, &end);
            ok = end != p && isfinite(v) && (*end == ',' || (*end == '\n' && k == 3 + s->n));
            if (k < 4)
                *dst[k] = v;
            else
                xrow(s, s->nrec)[k - 4] = v;
        }
        ok = ok && end == nl;
        if (!ok) {
            why = "a line that is not a record";
            break;
        }
        s->R[s->nrec] = r;
        at = (size_t)(nl - text) + 1;
        s->ends[s->nrec++] = (off_t)at;
    }
    if (why) { /* dropped once the record is checked (end_replay), not before */
        long lines = 0; /* the lines from the bad one on, a last one without newline too */
        for (size_t k = at; k < len; k++)
            lines += text[k] == '\n';
        lines += text[len - 1] != '\n';
        s->tail_first = line;
        s->tail_last = line + lines - 1;
        s->tail_why = why;
    }
    s->nreplay = s->nrec;
    s->soff = s->nrec ? s->R[s->nrec - 1].secs : 0.0;
    return BAC_EXIT_OK;
}

/* The folder: its lock, its record (new, or the same for --resume), the
 * CSV opened for appending (records read back for --resume). */
static int open_search(const char *cmd, const gait_settings *gs, search *s, const char *header,
                       int runs, const json_t *from, int *lock)
{
    int status = bac_cli_lock_folder(cmd, gs->out, ".gait.lock", "gait search", lock);
    if (status)
        return status;
    char mpath[PATH_MAX + 32], msg[PATH_MAX + 160];
    snprintf(mpath, sizeof mpath, "%s/gait_search.json", gs->out);
    snprintf(s->cpath, sizeof s->cpath, "%s/gait.csv", gs->out);
    char *now = search_record(gs, &s->scene, header, from);
    size_t hlen = 0, clen = 0;
    char *have = bac_sweep_read_all(mpath, &hlen);
    char *csv = bac_sweep_read_all(s->cpath, &clen);
    msg[0] = '\0';
    if (!now)
        status = bac_cli_error(cmd, BAC_ENOMEM, "out of memory");
    else if (gs->resume && !have)
        snprintf(msg, sizeof msg, "--resume: no gait search in '%s' (no gait_search.json)",
                 gs->out);
    else if (gs->resume && strcmp(have, now) != 0)
        snprintf(msg, sizeof msg,
                 "--resume: '%s' was made with other settings or another scene; nothing "
                 "changed",
                 mpath);
    else if (!gs->resume && (have || csv))
        snprintf(msg, sizeof msg,
                 "'%s' already holds a gait search (use --resume, or another folder); nothing "
                 "changed",
                 gs->out);
    if (msg[0])
        status = bac_cli_error(cmd, BAC_EINPUT, msg);
    bac_err err;
    if (!status && !gs->resume &&
        bac_out_write_atomic(gs->out, "gait_search.json", now, strlen(now), &err))
        status = bac_cli_error(cmd, BAC_EINPUT, err.msg);
    size_t hl = strlen(header);
    if (csv && clen <= hl && !memcmp(csv, header, clen)) { /* killed before the header was
                                                              whole: no record yet */
        free(csv);
        csv = NULL;
    }
    if (!status && gs->resume && csv)
        status = read_records(cmd, s, csv, clen, header, runs);
    free(now);
    free(have);
    if (!status) {
        s->fd = open(s->cpath, O_WRONLY | O_CREAT | O_APPEND | (csv ? 0 : O_TRUNC), 0666);
        if (s->fd < 0) {
            snprintf(msg, sizeof msg, "output: cannot write '%s': %s", s->cpath,
                     strerror(errno));
            status = bac_cli_error(cmd, BAC_EINPUT, msg);
        } else if (!(gs->resume && csv)) {
            char line[1024], why[256];
            int n = snprintf(line, sizeof line, "%s\n", header);
            if (bac_cli_write_whole(s->fd, line, (size_t)n, 1, why, sizeof why)) {
                snprintf(s->msg, sizeof s->msg, "output: cannot write '%s': %s", s->cpath, why);
                status = bac_cli_error(cmd, BAC_EINPUT, s->msg);
            }
            s->header_end = (off_t)n;
        }
    }
    free(csv);
    return status;
}

/* --from DIR: the best member of the search in DIR/gait.json as a member
 * of g (x), and what the record keeps of it (*rec: family, harmonics,
 * parameters). 0 or the exit status. */
static int read_from(const char *cmd, const char *dir, const bac_gait *g, int nrods, double *x,
                     json_t **rec)
{
    char path[PATH_MAX + 32], msg[2 * PATH_MAX + 400];
    snprintf(path, sizeof path, "%s/gait.json", dir);
    json_error_t je;
    json_t *j = json_load_file(path, 0, &je);
    if (!j) {
        snprintf(msg, sizeof msg, "--from: cannot read '%s': %s", path, je.text);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    const char *fam = json_string_value(json_object_get(j, "family"));
    json_t *h = json_object_get(j, "harmonics"), *pa = json_object_get(j, "parameters");
    bac_gait from = {.harmonics = json_is_integer(h) ? (int)json_integer_value(h) : h ? -1 : 1};
    char w[16];
    int f = -1;
    for (int i = 0; fam && i < 4; i++)
        if (!strcmp(fam, bac_choice_word(gait_opts[0].choices, i, w, sizeof w)))
            f = i;
    from.family = (bac_gait_family)(f < 0 ? 0 : f);
    int n = f < 0 ? 0 : bac_gait_nparams(&from, nrods);
    if (f < 0 || !json_is_array(pa) || from.harmonics < 1 || from.harmonics > 8) {
        snprintf(msg, sizeof msg,
                 "--from: '%s' is not a gait search's (it needs a family, harmonics an integer "
                 "1 to 8 and the parameters; family '%s')",
                 path, fam ? fam : "none");
        json_decref(j);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    if ((int)json_array_size(pa) != n) {
        snprintf(msg, sizeof msg,
                 "--from: '%s' has %zu parameters, and the family %s holds %d for N = %d (another "
                 "N?)",
                 path, json_array_size(pa), fam, n, nrods);
        json_decref(j);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    double *xf = malloc((size_t)n * sizeof *xf);
    if (!xf) {
        json_decref(j);
        return bac_cli_error(cmd, BAC_ENOMEM, "out of memory");
    }
    for (int i = 0; i < n; i++) {
        json_t *v = json_array_get(pa, (size_t)i);
        xf[i] = json_is_number(v) ? json_number_value(v) : NAN;
        if (!isfinite(xf[i])) {
            snprintf(msg, sizeof msg, "--from: '%s': parameter %d is not a finite number", path,
                     i + 1);
            free(xf);
            json_decref(j);
            return bac_cli_error(cmd, BAC_EINPUT, msg);
        }
    }
    bac_err err;
    bac_status st = bac_gait_embed(&from, xf, g, nrods, x, &err);
    free(xf);
    if (st) {
        snprintf(msg, sizeof msg, "--from '%s': %s", dir, err.msg);
        json_decref(j);
        return bac_cli_error(cmd, st, msg);
    }
    *rec = json_pack("{s:s, s:i, s:O}", "family", fam, "harmonics", from.harmonics,
                     "parameters", pa);
    json_decref(j);
    return BAC_EXIT_OK;
}

/* The front of the first m records: members no other of them beats in
 * both eta (a) and |U_swim| (b), by eta ascending. idx gets their indices;
 * their count, -1 out of memory. */
static const search *sort_ctx; /* qsort has no context argument */
static int by_eta(const void *pa, const void *pb) /* eta descending, then speed */
{
    const record *a = &sort_ctx->R[*(const long *)pa], *b = &sort_ctx->R[*(const long *)pb];
    if (a->a != b->a)
        return a->a < b->a ? 1 : -1;
    if (fabs(a->b) != fabs(b->b))
        return fabs(a->b) < fabs(b->b) ? 1 : -1;
    long ia = *(const long *)pa, ib = *(const long *)pb; /* a member met twice: its first */
    return ia < ib ? -1 : ia > ib;
}

static long front(const search *s, long nr, long *idx)
{
    long *all = malloc((size_t)(nr ? nr : 1) * sizeof *all);
    if (!all)
        return -1;
    for (long i = 0; i < nr; i++)
        all[i] = i;
    sort_ctx = s;
    qsort(all, (size_t)nr, sizeof *all, by_eta); /* eta descending */
    long m = 0;
    double umax = -1.0;
    for (long k = 0; k < nr; k++) { /* on the front: faster than every more efficient one */
        double u = fabs(s->R[all[k]].b);
        if (u > umax) {
            idx[m++] = all[k];
            umax = u;
        }
    }
    free(all);
    for (long k = 0; k < m / 2; k++) { /* eta ascending */
        long t = idx[k];
        idx[k] = idx[m - 1 - k];
        idx[m - 1 - k] = t;
    }
    return m;
}

/* The pareto files: pareto.csv, front/eNNNNNN.csv, pareto_sine.csv. */
static int write_pareto(const char *cmd, const search *s, const char *dir, int W, int S,
                        long *nfront)
{
    bac_err err;
    long *idx = malloc((size_t)(s->nrec ? s->nrec : 1) * sizeof *idx);
    long m = idx ? front(s, s->nrec, idx) : -1;
    if (m < 0) {
        free(idx);
        return bac_cli_error(cmd, BAC_ENOMEM, "out of memory for the front");
    }
    *nfront = m;
    char fdir[PATH_MAX + 32];
    snprintf(fdir, sizeof fdir, "%s/front", dir);
    bac_status st = bac_out_prepare_dir(fdir, &err);
    char *buf = NULL;
    size_t size = 0;
    FILE *f = st ? NULL : open_memstream(&buf, &size);
    if (!st && !f)
        st = bac_fail(&err, BAC_ENOMEM, "out of memory for pareto.csv");
    if (f)
        fprintf(f, "eta,speed,weight,evaluation,sliding_file\n");
    for (long k = 0; !st && k < m; k++) {
        const record *r = &s->R[idx[k]];
        int run = r->start / S;
        double w = run_weight(run, W);
        char name[32];
        snprintf(name, sizeof name, "e%06ld.csv", idx[k] + 1);
        fprintf(f, "%.17g,%.17g,%.4f,%ld,front/%s\n", r->a, fabs(r->b), w, idx[k] + 1, name);
        st = write_member(&s->g, &s->scene, xrow(s, idx[k]), fdir, name, &err);
    }
    if (f)
        fclose(f);
    if (!st)
        st = bac_out_write_atomic(dir, "pareto.csv", buf, size, &err);
    free(buf);
    free(idx);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    /* the sine waves over optimize's N_lambda range, for comparison */
    bac_optimize_opts oo;
    bac_optimize_opts_default(&oo);
    buf = NULL;
    f = open_memstream(&buf, &size);
    if (!f)
        return bac_cli_error(cmd, BAC_ENOMEM, "out of memory for pareto_sine.csv");
    fprintf(f, "nlambda,eta,speed\n");
    bac_gait step = s->g;
    step.family = BAC_GAIT_STEP;
    for (int k = 0; k <= 60 && !st; k++) {
        double nl = oo.lo + (oo.hi - oo.lo) * k / 60.0, dphi = 2 * PI * nl / (s->scene.nrods - 1),
               v;
        bac_period p;
        if (!(st = bac_gait_value(&step, &s->scene, &dphi, &v, &p, &err))) {
            fprintf(f, "%.4f,%.10g,%.10g\n", nl, p.eta, fabs(p.U_swim));
            bac_period_free(&p);
        }
    }
    fclose(f);
    if (!st)
        st = bac_out_write_atomic(dir, "pareto_sine.csv", buf, size, &err);
    free(buf);
    return st ? bac_cli_error(cmd, st, err.msg) : BAC_EXIT_OK;
}

/* What a search holds, freed, and the exit status passed through. */
static int finish(search *s, double *mem, int status)
{
    free(mem);
    free(s->R);
    free(s->X);
    free(s->ends);
    free(s->checked);
    return status;
}

/* The search itself: every run and start, NLopt asking, the record
 * answering while it can. */
static void run_search(search *s, const gait_settings *gs, const double *lo, const double *hi,
                       const double *x0)
{
    const int W = gs->pareto ? gs->pareto : 1;
    double *x = calloc((size_t)(s->n ? s->n : 1), sizeof *x);
    double *warm = calloc((size_t)(s->n ? s->n : 1), sizeof *warm);
    if (!x || !warm) {
        s->st = BAC_ENOMEM;
        snprintf(s->msg, sizeof s->msg, "out of memory");
        free(x);
        free(warm);
        return;
    }
    memcpy(warm, x0, (size_t)s->n * sizeof *warm);
    srand((unsigned)gs->seed);
    for (int k = 0; k < W && !s->st; k++) {
        s->w = gs->pareto ? run_weight(k, W) : -1.0;
        s->irun = -1;
        s->ibest = gs->pareto ? -1 : s->ibest; /* --pareto: a run's own best */
        for (int j = 0; j < gs->starts && !s->st; j++) {
            for (int i = 0; i < s->n; i++)
                x[i] = j == 0 ? warm[i] : lo[i] + (hi[i] - lo[i]) * rand() / (double)RAND_MAX;
            s->start = k * gs->starts + j;
            s->opt = nlopt_create(s->n >= 2 ? NLOPT_LN_BOBYQA : NLOPT_LN_COBYLA, (unsigned)s->n);
            nlopt_set_lower_bounds(s->opt, lo);
            nlopt_set_upper_bounds(s->opt, hi);
            nlopt_set_max_objective(s->opt, objective, s);
            nlopt_set_maxeval(s->opt, gs->maxeval);
            nlopt_set_xtol_abs1(s->opt, 1e-4);
            double fx;
            nlopt_optimize(s->opt, x, &fx);
            nlopt_destroy(s->opt);
            s->opt = NULL;
        }
        if (s->irun >= 0) /* the next weight starts from this one's best */
            memcpy(warm, xrow(s, s->irun), (size_t)s->n * sizeof *warm);
    }
    free(x);
    free(warm);
}

/* The refusals of a search's flags, before anything is written: 0, or the
 * exit status (said). The scene's layout is made here. */
static int check_request(const char *cmd, const gait_settings *gs, bac_scene *scene)
{
    bac_err err;
    bac_status st;
    if (!gs->out)
        return bac_cli_error(cmd, BAC_EINPUT, "--out DIR is required");
    if ((st = bac_scene_layout(scene, NULL, &err)))
        return bac_cli_error(cmd, st, err.msg);
    if (!bac_body_kind_uses(bac_scene_body_kind(scene), "sliding-law"))
        return bac_cli_error(cmd, BAC_EINPUT, "gait: the body has no sliding law (the colony)");
    int wallobj = gs->objective == BAC_GAIT_PUMPING || gs->objective == BAC_GAIT_EPSILON;
    /* the family gives the sliding: a law, a waveform or data of the scene's
     * would be ignored, or worse, be the baseline */
    if (scene->sliding_table || scene->sliding_law != bac_sliding_kind_default() ||
        !bac_waveform_is_sine(&scene->waveform))
        return bac_cli_error(cmd, BAC_EINPUT,
                             scene->sliding_table
                                 ? "--sliding: a search makes its own sliding (its family's); to "
                                   "start from a gait, --from its search's folder"
                                 : "--sliding-law and --waveform: a search makes its own sliding "
                                   "(its family's) and compares it with the sine wave; leave them "
                                   "at the default");
    if (gs->pareto == 1)
        return bac_cli_error(cmd, BAC_EINPUT, "--pareto 1: a front needs 2 runs or more (W >= 2)");
    if (gs->pareto && scene->wall)
        return bac_cli_error(cmd, BAC_EINPUT,
                             "--pareto is the front of speed against eta, the free colony's: "
                             "drop --wall");
    if (!gs->pareto && wallobj != scene->wall)
        return bac_cli_error(cmd, BAC_EINPUT,
                             wallobj ? "--objective pumping and epsilon are the anchored "
                                       "colony's: add --wall"
                                     : "--wall: the anchored colony's objectives are pumping "
                                       "and epsilon");
    /* a family of sines (any phases, peaks) keeps L_n(t + T/2) = -L_n(t): the
     * colony's mirror half a period on, so nothing turns or pumps, by symmetry */
    int odd = gs->family == BAC_GAIT_STEP || gs->family == BAC_GAIT_PHASES || gs->harmonics == 1;
    if (!gs->pareto && odd &&
        (wallobj || gs->objective == BAC_GAIT_TURN)) {
        char fw[16], ow[16], msg[400];
        snprintf(msg, sizeof msg,
                 "--objective %s: every member of the family %s%s is half-period "
                 "antisymmetric (L_n(t + T/2) = -L_n(t)), which %s by symmetry; search "
                 "--family harmonics or interfaces with --harmonics 2 or more",
                 bac_choice_word(gait_opts[2].choices, gs->objective, ow, sizeof ow),
                 bac_choice_word(gait_opts[0].choices, gs->family, fw, sizeof fw),
                 gs->family >= BAC_GAIT_HARMONICS ? " with --harmonics 1" : "",
                 gs->objective == BAC_GAIT_TURN ? "never turns (dtheta = 0)"
                                               : "pumps nothing (Q_mean = 0)");
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    return BAC_EXIT_OK;
}

/* What a finished search found (bac_cmd_gait): the best member, its
 * re-run, the baseline and the counts, for gait.json and the summary. */
typedef struct {
    const base_line *bl;
    const double *xbest;
    long ib, nfront, replayed;
    double best, again, again_rel, base, umax, seconds;
    int has_gain;
    char fw[16], ow[16];
} outcome;

/* gait.json's object (the caller dumps and frees it). */
static json_t *result_json(const search *s, const gait_settings *gs, const outcome *o)
{
    json_t *j = json_object(), *xa = json_array();
    for (int i = 0; i < s->n; i++)
        json_array_append_new(xa, json_real(o->xbest[i]));
    json_object_set_new(j, "family", json_string(o->fw));
    json_object_set_new(j, "harmonics", json_integer(uses_harmonics(gs) ? gs->harmonics : 1));
    json_object_set_new(j, "objective", json_string(o->ow));
    json_object_set_new(j, "baseline", json_real(o->base));
    json_object_set_new(j, "baseline_nlambda",
                        json_real(gs->pareto ? o->bl->nl_eta : o->bl->nlambda));
    json_object_set_new(j, "best", json_real(o->best));
    json_object_set_new(j, "best_again_from_file", json_real(o->again));
    json_object_set_new(j, "gain", o->has_gain ? json_real(o->best / o->base) : json_null());
    if (gs->pareto) {
        json_object_set_new(j, "front_members", json_integer(o->nfront));
        json_object_set_new(j, "sine_eta_max", json_real(o->bl->eta_max));
        json_object_set_new(j, "sine_nlambda_eta_max", json_real(o->bl->nl_eta));
        json_object_set_new(j, "sine_speed_max", json_real(o->bl->speed_max));
        json_object_set_new(j, "sine_nlambda_speed_max", json_real(o->bl->nl_speed));
        json_object_set_new(j, "speed_max", json_real(o->umax));
        json_object_set_new(j, "speed_gain", json_real(o->umax / o->bl->speed_max));
    }
    json_object_set_new(j, "parameters", xa);
    json_object_set_new(j, "evaluation_of_best", json_integer(o->ib + 1));
    json_object_set_new(j, "evaluations", json_integer(s->nrec));
    json_object_set_new(j, "evaluations_replayed", json_integer(o->replayed));
    json_object_set_new(j, "evaluations_checked", json_integer(s->ncheck));
    json_object_set_new(j, "checked_max_relative", json_real(s->check_max));
    json_object_set_new(j, "starts", json_integer(gs->starts));
    json_object_set_new(j, "seconds", json_real(o->seconds));
    json_object_set_new(j, "sliding_file", json_string(BAC_SLIDING_GAIT_FILE));
    return j;
}

/* The search's lines on stdout and its figures (gait_figure.c). */
static void print_outcome(const search *s, const gait_settings *gs, const bac_scene *scene,
                          const outcome *o)
{
    char gain[64];
    if (o->has_gain)
        snprintf(gain, sizeof gain, "gain %.4gx", o->best / o->base);
    else
        snprintf(gain, sizeof gain, "the sine gives 0 (by symmetry)");
    printf("gait %s, objective %s: best %.10g, baseline (sine, N_lambda %.4f) %.10g, %s; %ld "
           "evaluations in %.1f s; %s/best_sliding.csv runs again to %.10g (relative %.1e)\n",
           o->fw, gs->pareto ? "eta (pareto)" : o->ow, o->best,
           gs->pareto ? o->bl->nl_eta : o->bl->nlambda, o->base, gain, s->nrec, o->seconds,
           gs->out, o->again, o->again_rel);
    if (gs->pareto)
        printf("pareto: %ld members on the front of %ld evaluated; fastest |U_swim| %.6g (the "
               "fastest sine %.6g, N_lambda %.4f)\n",
               o->nfront, s->nrec, o->umax, o->bl->speed_max, o->bl->nl_speed);
    bac_gait_figure fig = {.family = o->fw, .objective = o->ow, .baseline = o->base,
                           .best = o->best,
                           .nlambda = gs->pareto ? o->bl->nl_eta : o->bl->nlambda,
                           .alpha = scene->amplitude, .nrods = scene->nrods, .pareto = gs->pareto,
                           .from = gs->from != NULL};
    bac_gait_figures(gs->out, &fig);
    if (o->replayed)
        printf("resumed: %ld evaluations from the record (%ld of them run again: they "
               "reproduce to %.1e), %ld computed now\n",
               o->replayed, s->ncheck, s->check_max, s->nrec - o->replayed);
}

/* Stage the best member's files in out (best_sliding.csv, the curves,
 * best_summary.json: stg[0 .. *nst - 1]) and run it again from the
 * sliding file as written: *again its objective then. BAC_OK or the
 * failure (err); what is staged the caller commits or discards. */
static bac_status stage_best(const search *s, const bac_scene *scene, const double *xbest,
                             double dphi, const char *out, int argc, char **argv,
                             bac_out_staged *stg, int *nst, double *again, bac_err *err)
{
    bac_status st;
    char *text = NULL;
    size_t tlen = 0;
    if (!(st = member_text(&s->g, scene, xbest, &text, &tlen, err)))
        st = bac_out_stage(out, BAC_SLIDING_GAIT_FILE, text, tlen, &stg[(*nst)++], err);
    free(text);
    if (!st)
        st = stage_curves(&s->g, scene, xbest, dphi, out, &stg[(*nst)++], err);
    bac_sliding_data *back = NULL;
    bac_period p;
    *again = NAN;
    if (!st && (st = bac_sliding_file_read(stg[0].tmp, scene->nrods, scene->aspect, 0.0, 0, &back,
                                           err)) == 0) {
        bac_scene sc = *scene;
        sc.sliding_table = back;
        sc.sliding_law = bac_sliding_kind_for_data(-1);
        if ((st = bac_period_compute(&sc, NULL, &p, err)) == 0) {
            *again = bac_gait_objective_of(&s->g, &p);
            char *cl = bac_cli_join_args(argc, argv);
            bac_provenance prov = {.command = cl};
            char *sum = bac_summary_json(&p, &prov);
            st = sum ? bac_out_stage(out, "best_summary.json", sum, strlen(sum), &stg[(*nst)++],
                                     err)
                     : bac_fail(err, BAC_ENOMEM, "out of memory for best_summary.json");
            free(sum);
            free(cl);
            bac_period_free(&p);
        }
        bac_sliding_file_free(back);
    }
    return st;
}

int bac_cmd_gait(int argc, char **argv)
{
    const char *cmd = "gait";
    bac_scene scene;
    bac_scene_defaults(&scene);
    gait_settings gs = {.out = NULL};
    int status = bac_cli_parse(&gait_cmd, argc, argv, &gs, &scene);
    if (status != BAC_CLI_GO)
        return status;
    if ((status = check_request(cmd, &gs, &scene)))
        return status;
    bac_err err;
    bac_status st;
    /* at most maxeval evaluations a start, a period each, and the baseline
     * and the best's re-run: said first when that is long */
    if ((status = bac_cli_announce_periods(
             cmd, &scene, NULL,
             (double)(gs.pareto ? gs.pareto : 1) * gs.starts * gs.maxeval + 2.0, 1)))
        return status;
    if (bac_out_prepare_dir(gs.out, &err))
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);
    search s = {.g = {.family = gs.family, .harmonics = gs.harmonics,
                      .objective = gs.pareto ? BAC_GAIT_ETA : gs.objective},
                .scene = scene, .wall = scene.wall, .w = -1.0, .fd = -1, .ibest = -1,
                .irun = -1, .st = BAC_OK, .W = gs.pareto ? gs.pareto : 1,
                .starts = gs.starts};
    s.n = bac_gait_nparams(&s.g, scene.nrods);
    if (s.n < 1)
        return bac_cli_error(cmd, BAC_EINPUT, "gait: the family has no parameters for this N");
    const int W = gs.pareto ? gs.pareto : 1, runs = W * gs.starts;
    char header[1024];
    int hl = snprintf(header, sizeof header, "evaluation,start,objective,seconds,%s",
                      scene.wall ? "Q_mean,epsilon" : "eta,U_swim");
    for (int i = 0; i < s.n && hl < (int)sizeof header - 8; i++)
        hl += snprintf(header + hl, sizeof header - (size_t)hl, ",x%d", i + 1);
    if (hl >= (int)sizeof header - 8)
        return bac_cli_error(cmd, BAC_EINPUT, "gait: too many parameters for gait.csv's header");
    double *mem = calloc(4 * (size_t)s.n, sizeof *mem);
    if (!mem)
        return bac_cli_error(cmd, BAC_ENOMEM, "out of memory");
    double *lo = mem, *hi = mem + s.n, *x0 = mem + 2 * s.n, *xfrom = mem + 3 * s.n;
    json_t *from = NULL;
    if (gs.from && (status = read_from(cmd, gs.from, &s.g, scene.nrods, xfrom, &from)))
        return finish(&s, mem, status);
    int lock = -1;
    status = open_search(cmd, &gs, &s, header, runs, from, &lock);
    json_decref(from);
    base_line bl = {0};
    if (status || (status = baseline(cmd, &s.g, &scene, gs.pareto, &bl)))
        return finish(&s, mem, status);
    s.g.p_ref = bl.power;
    s.eta_ref = bl.eta_max;
    s.u_ref = bl.speed_max;
    bac_gait_bounds(&s.g, scene.nrods, bl.dphi, lo, hi, x0);
    if (gs.from) /* the other search's best, inside the box */
        for (int i = 0; i < s.n; i++)
            x0[i] = fmin(hi[i], fmax(lo[i], xfrom[i]));
    s.t0 = s.synced = bac_clock_seconds();
    s.total = runs * gs.maxeval;
    if (s.nreplay)
        fprintf(stderr, "bacillaria gait: resume: %ld evaluations on record (%.0f s)\n",
                s.nreplay, s.soff);
    bac_cli_bar_begin(&s.bar, "evaluations (at most)",
                      s.total > s.nreplay ? (int)(s.total - s.nreplay) : 1, NULL);
    run_search(&s, &gs, lo, hi, x0);
    if (!s.st) /* the search is over before the record: checked, and the rest dropped */
        end_replay(&s, "the search ended before it asked for them");
    bac_cli_bar_end(&s.bar);
    if (s.fd >= 0) {
        fsync(s.fd);
        close(s.fd);
    }
    double seconds = s.soff + bac_clock_seconds() - s.t0;
    long replayed = s.nreplay < s.pos ? s.nreplay : s.pos;
    if (!s.st && s.ibest < 0) {
        s.st = BAC_ENUM;
        snprintf(s.msg, sizeof s.msg, "gait: the search evaluated nothing");
    }
    if (s.st)
        return finish(&s, mem, bac_cli_error(cmd, s.st, s.msg));
    /* the best (--pareto: the most efficient member) */
    long ib = s.ibest;
    if (gs.pareto)
        for (long i = 0; i < s.nrec; i++)
            if (s.R[i].a > s.R[ib].a)
                ib = i;
    /* a best from the record was run again when the replay ended (end_replay);
     * so it is, whatever the path to here */
    if (ib < replayed && (st = check_line(&s, ib)))
        return finish(&s, mem, bac_cli_error(cmd, st, s.msg));
    const double *xbest = xrow(&s, ib);
    double best = gs.pareto ? s.R[ib].a : s.R[ib].obj;
    /* the result's files, staged (replaced together, once the best reproduces):
     * the best as a --sliding file, read back and run again */
    bac_out_staged stg[4];
    for (int k = 0; k < 4; k++)
        stg[k].tmp[0] = '\0'; /* nothing staged (a step may fail before its stage) */
    int nst = 0;
    double again;
    st = stage_best(&s, &scene, xbest, bl.dphi, gs.out, argc, argv, stg, &nst, &again, &err);
    double again_rel = fabs(again - best) / fmax(fabs(best), 1e-300);
    if (!st && !(again_rel <= RERUN_TOL))
        st = bac_fail(&err, BAC_ENUM,
                      "gait: the best member (%s:%ld, evaluation %ld, %.10g) written as %s runs "
                      "again to %.10g (relative difference %.1e, tolerance %.0e); nothing changed",
                      s.cpath, ib + 2, ib + 1, best, BAC_SLIDING_GAIT_FILE, again, again_rel,
                      RERUN_TOL);
    if (st) {
        bac_out_discard(stg, nst);
        return finish(&s, mem, bac_cli_error(cmd, st, err.msg));
    }
    long nfront = 0;
    if (gs.pareto && (status = write_pareto(cmd, &s, gs.out, W, gs.starts, &nfront))) {
        bac_out_discard(stg, nst);
        return finish(&s, mem, status);
    }
    char fw[16], ow[16];
    bac_choice_word(gait_opts[0].choices, gs.family, fw, sizeof fw);
    if (gs.pareto)
        snprintf(ow, sizeof ow, "pareto");
    else
        bac_choice_word(gait_opts[2].choices, gs.objective, ow, sizeof ow);
    double base = gs.pareto ? bl.eta_max : bl.value;
    int has_gain = fabs(base) > 1e-9 * fabs(best); /* the sine pumps nothing: no ratio */
    double umax = 0.0; /* --pareto: the fastest member */
    for (long i = 0; i < s.nrec; i++)
        umax = fmax(umax, fabs(s.R[i].b));
    outcome oc = {.bl = &bl, .xbest = xbest, .ib = ib, .nfront = nfront, .replayed = replayed,
                  .best = best, .again = again, .again_rel = again_rel, .base = base, .umax = umax,
                  .seconds = seconds, .has_gain = has_gain};
    snprintf(oc.fw, sizeof oc.fw, "%s", fw);
    snprintf(oc.ow, sizeof oc.ow, "%s", ow);
    json_t *j = result_json(&s, &gs, &oc);
    char *text = json_dumps(j, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    json_decref(j);
    st = text ? bac_out_stage(gs.out, "gait.json", text, strlen(text), &stg[nst++], &err)
              : bac_fail(&err, BAC_ENOMEM, "out of memory");
    free(text);
    if (st) /* gait.json last: a reader that sees it sees the files it names */
        bac_out_discard(stg, nst);
    else
        st = bac_out_commit(stg, nst, &err);
    finish(&s, mem, BAC_EXIT_OK);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    print_outcome(&s, &gs, &scene, &oc);
    (void)lock; /* held until exit */
    return BAC_EXIT_OK;
}
