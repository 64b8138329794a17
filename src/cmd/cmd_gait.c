/*
 * cmd_gait.c: `bacillaria gait`, a search of a family of sliding laws for
 * a better gait than the best travelling sine wave (docs/model.md section 11;
 * the families and objectives are src/study/gait.h, the search itself
 * src/study/gait_search.h). The command parses, calls the search and
 * writes its files:
 *
 *   bacillaria gait [scene flags] [--family step|phases|harmonics|interfaces]
 *                   [--harmonics K] [--objective eta|speed|turn|pumping|epsilon]
 *                   [--pareto W] [--starts S] [--maxeval M] [--seed S]
 *                   [--resume] --out DIR
 *
 * What is searched, from which starts, against which baseline, and the
 * --pareto W front: gait_search.h.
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
 * single write, from the search's callback; fsync'd at most once a second:
 * a killed process loses no written line, only a machine crash could).
 * --resume reads the lines back and hands them to the search as its prior
 * evaluations, which it replays and checks (gait_search.h); a record that
 * is not this search's is refused; a cut last line or a line that is not a
 * record ends the record there. When the replay ends (before anything is
 * appended) gait.csv is cut to the lines kept, a note naming the file, the
 * lines and why; a line that does not reproduce is refused naming
 * file:line and both values (exit 2, nothing changed). The best is run
 * again at the end from the file written (best_sliding.csv, staged: the
 * result's files are replaced together, gait.json last, only once it
 * reproduces). One search a folder: DIR/.gait.lock.
 */
#include <errno.h>
#include <fcntl.h>
#include <jansson.h>
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cmd/cmd.h"
#include "cli/gait_figure.h"
#include "cli/sweep.h"
#include "core/bac_clock.h"
#include "io/output.h"
#include "io/sliding_file.h"
#include "io/study_text.h"
#include "model/kinds.h"
#include "model/sliding.h"
#include "study/gait.h"
#include "study/gait_search.h"

static const double PI = 3.14159265358979323846;

#define S(f) offsetof(bac_cli_gait_settings, f)
static const bac_param gait_opts[] = {
    {.name = "family", .type = BAC_PARAM_INT, .offset = S(family),
     .choices = BAC_GAIT_FAMILIES, .def_text = "phases", .group = "search",
     .help = "step: the sine wave's phase step (what optimize\n"
             "searches); phases: every interface's own phase;\n"
             "harmonics: a travelling wave of K harmonics;\n"
             "interfaces: every interface its own peak, phase\n"
             "and K harmonics (2 K (N - 1) - 1 parameters)"},
    {.name = "harmonics", .metavar = "K", .type = BAC_PARAM_INT, .offset = S(harmonics), .min = 1,
     .max = 8, .def_text = "3", .help = "harmonics of the families harmonics and\ninterfaces"},
    {.name = "objective", .type = BAC_PARAM_INT, .offset = S(objective),
     .choices = BAC_GAIT_OBJECTIVES, .def_text = "eta",
     .help = "what to maximise: eta; |U_swim| at the baseline's\n"
             "power; |dtheta|; with --wall |Q_mean| or epsilon"},
    {.name = "pareto", .metavar = "W", .type = BAC_PARAM_INT, .offset = S(pareto), .min = 0,
     .max = 101, .def_text = "0",
     .help = "the front of |U_swim| against eta instead: W runs\n"
             "from eta alone to speed alone (W >= 2; 0: off)"},
    {.name = "starts", .metavar = "S", .type = BAC_PARAM_INT, .offset = S(starts), .min = 1,
     .max = 100, .def_text = "3", .help = "starts (a run): the baseline, then random members"},
    {.name = "maxeval", .metavar = "M", .type = BAC_PARAM_INT, .offset = S(maxeval), .min = 2,
     .max = 100000, .def_text = "200", .help = "evaluations (periods) a start at most"},
    {.name = "seed", .metavar = "S", .type = BAC_PARAM_INT, .offset = S(seed), .min = 0,
     .max = 1000000000, .def_text = "1", .help = "the random starts' seed"},
    {.name = "from", .metavar = "DIR", .type = BAC_PARAM_STR, .offset = S(from),
     .help = "the first start is the best member of the gait\n"
             "search in DIR (its gait.json), in this family\n"
             "(step in any; phases, harmonics in interfaces)"},
    {.name = "resume", .type = BAC_PARAM_FLAG, .offset = S(resume), .group = "flags",
     .help = "go on with the search in DIR after a kill"},
    {.name = "out", .metavar = "DIR", .type = BAC_PARAM_STR, .offset = S(out),
     .help = "where the search's files go; required"},
    {.name = "help", .type = BAC_PARAM_HELP},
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

/* The command's side of a search: gait.csv (its prior records for
 * --resume, where each ends, what follows the last whole one) and the
 * progress bar, which the search's callbacks write and draw. */
typedef struct {
    const bac_cli_gait_settings *gs;
    int n, fd;
    char cpath[PATH_MAX + 32];
    double synced;
    bac_gait_eval *R; /* --resume: the records read back */
    double *X;
    off_t *ends; /* byte offset in gait.csv where record i ends */
    long nrec, cap;
    off_t header_end;
    /* gait.csv's tail after the last whole record (its lines
     * tail_first..tail_last), and why it is no record (NULL: no tail) */
    long tail_first, tail_last;
    const char *tail_why;
    long kept; /* records kept when the replay ended */
    int total, barred;
    bac_cli_bar bar; /* over the evaluations to compute (total less those on record) */
} gait_file;

static int grow(gait_file *f)
{
    if (f->nrec < f->cap)
        return 0;
    long cap = f->cap ? 2 * f->cap : 1024;
    bac_gait_eval *R = realloc(f->R, (size_t)cap * sizeof *R);
    if (R)
        f->R = R;
    double *X = realloc(f->X, (size_t)cap * (size_t)(f->n ? f->n : 1) * sizeof *X);
    if (X)
        f->X = X;
    off_t *E = realloc(f->ends, (size_t)cap * sizeof *E);
    if (E)
        f->ends = E;
    if (!R || !X || !E)
        return -1;
    f->cap = cap;
    return 0;
}

/* The search begins (its baseline made): the record's size said, the bar. */
static bac_status on_begin(void *ctx, const bac_gait_baseline *base, bac_err *err)
{
    (void)base;
    (void)err;
    gait_file *f = ctx;
    f->synced = bac_clock_seconds();
    if (f->nrec)
        fprintf(stderr, "bacillaria gait: resume: %ld evaluations on record (%.0f s)\n", f->nrec,
                f->R[f->nrec - 1].secs);
    bac_cli_bar_begin(&f->bar, "evaluations (at most)",
                      f->total > f->nrec ? (int)(f->total - f->nrec) : 1, NULL);
    f->barred = 1;
    return BAC_OK;
}

/* The replay is over: what was checked, which lines are dropped and why,
 * and gait.csv cut to the lines kept. */
static bac_status on_replay_end(void *ctx, const bac_gait_replay *r, bac_err *err)
{
    gait_file *f = ctx;
    long m = r->kept;
    if (m > 0)
        fprintf(stderr,
                "bacillaria gait: resume: %ld of the %ld evaluations replayed run again: they "
                "reproduce (largest relative difference %.1e, tolerance %.0e)\n",
                r->ncheck, m, r->check_max, BAC_GAIT_RERUN_TOL);
    if (m < r->nprior) {
        if (r->nprior - m > 1)
            fprintf(stderr, "bacillaria gait: resume: %s lines %ld-%ld dropped (evaluations "
                            "%ld-%ld): %s; the search computes what it asks\n",
                    f->cpath, m + 2, r->nprior + 1, m + 1, r->nprior, r->why);
        else
            fprintf(stderr, "bacillaria gait: resume: %s line %ld dropped (evaluation %ld): %s\n",
                    f->cpath, m + 2, m + 1, r->why);
    }
    if (f->tail_why) {
        if (f->tail_last > f->tail_first)
            fprintf(stderr, "bacillaria gait: resume: %s lines %ld-%ld dropped: line %ld is %s\n",
                    f->cpath, f->tail_first, f->tail_last, f->tail_first, f->tail_why);
        else
            fprintf(stderr, "bacillaria gait: resume: %s line %ld dropped: it is %s\n", f->cpath,
                    f->tail_first, f->tail_why);
    }
    if ((m < r->nprior || f->tail_why) && ftruncate(f->fd, m ? f->ends[m - 1] : f->header_end))
        return bac_fail(err, BAC_EIO, "output: cannot cut '%s': %s", f->cpath, strerror(errno));
    f->kept = m;
    return BAC_OK;
}

/* An evaluation computed: its line appended to gait.csv, the bar stepped. */
static bac_status on_eval(void *ctx, long i, const bac_gait_eval *e, const double *x, double best,
                          bac_err *err)
{
    gait_file *f = ctx;
    char *line = NULL;
    size_t len = 0;
    FILE *mf = open_memstream(&line, &len);
    if (!mf)
        return bac_fail(err, BAC_ENOMEM, "out of memory for a line of gait.csv");
    fprintf(mf, "%ld,%d,%.17g,%.3f,%.17g,%.17g", i + 1, e->start, e->obj, e->secs, e->a, e->b);
    for (int k = 0; k < f->n; k++)
        fprintf(mf, ",%.17g", x[k]);
    fprintf(mf, "\n");
    fclose(mf);
    char why[256];
    double now = bac_clock_seconds();
    int sync = now - f->synced > 1.0;
    int bad = bac_cli_write_whole(f->fd, line, len, sync, why, sizeof why);
    free(line);
    if (bad)
        return bac_fail(err, BAC_EIO, "output: cannot append to '%s': %s", f->cpath, why);
    if (sync)
        f->synced = now;
    /* every evaluation costs alike (one period of one scene): NLopt may
     * stop before the total, so the time left is at most what is said */
    snprintf(f->bar.note, sizeof f->bar.note, "best %.6g", best);
    bac_cli_bar_step(&f->bar, (int)(i - f->kept), -1.0);
    return BAC_OK;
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
        st = sliding_text(&tab, bac_rods_of(sc)->aspect, buf, size, err);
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
    bac_sliding_of(&tsc)->sliding_table = &tab;
    bac_sliding_of(&tsc)->sliding_law = bac_sliding_kind_for_data(-1);
    /* the baseline: the sine wave */
    bac_sliding_of(&ssc)->sliding_law = bac_sliding_kind_default();
    ssc.nlambda = dphi * (sc->nrods - 1) / (2 * PI);
    bac_waveform_parse("1:1:0", bac_scene_waveform(&ssc), err);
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
                fprintf(f, "%.4f,%d,%.10g,%.10g\n", t, n + 1, Lb[n] / bac_rods_of(sc)->aspect,
                        Ls[n] / bac_rods_of(sc)->aspect);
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

/* Whether the family reads --harmonics (step and phases are sines). */
static int uses_harmonics(const bac_cli_gait_settings *gs)
{
    return gs->family == BAC_GAIT_HARMONICS || gs->family == BAC_GAIT_INTERFACES;
}

/* gait_search.json: what makes this search this search. */
static char *search_record(const bac_cli_gait_settings *gs, const bac_scene *sc, const char *header,
                           const json_t *from)
{
    char fw[16], ow[16];
    json_t *o = json_object();
    json_object_set_new(o, "program", json_string("bacillaria gait"));
    json_object_set_new(o, "family",
                        json_string(bac_choice_word(BAC_GAIT_FAMILIES, gs->family, fw, sizeof fw)));
    json_object_set_new(o, "harmonics", json_integer(uses_harmonics(gs) ? gs->harmonics : 1));
    json_object_set_new(o, "objective", gs->pareto ? json_string("pareto")
                                                   : json_string(bac_choice_word(
                                                         BAC_GAIT_OBJECTIVES, gs->objective, ow,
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
        if (!strcmp(fam, bac_choice_word(BAC_GAIT_FAMILIES, i, w, sizeof w)))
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

/* One record of gait.csv at p (its line ends at nl): 1 and *r, x filled
 * when it is whole, numbered e, of a start in order and below runs. */
static int parse_record(const gait_file *f, const char *p, const char *nl, int runs,
                        bac_gait_eval *r, double *x)
{
    char *end;
    long e = strtol(p, &end, 10);
    int ok = end != p && *end == ',' && e == f->nrec + 1;
    if (ok) {
        p = end + 1;
        long st = strtol(p, &end, 10);
        ok = end != p && *end == ',' && st >= 0 && st < runs &&
             (f->nrec == 0 || st >= f->R[f->nrec - 1].start);
        r->start = (int)st;
    }
    double *dst[4] = {&r->obj, &r->secs, &r->a, &r->b};
    for (int k = 0; ok && k < 4 + f->n; k++) {
        p = end + 1;
        double v = strtod(p, &end);
        ok = end != p && isfinite(v) && (*end == ',' || (*end == '\n' && k == 3 + f->n));
        if (k < 4)
            *dst[k] = v;
        else
            x[k - 4] = v;
    }
    return ok && end == nl;
}

/* --resume: the records of gait.csv (text, its header known), as far as
 * they are whole, valid and in order; the rest (f->tail_*) is cut off the
 * file when the replay ends (on_replay_end), after the search's check. */
static int read_records(const char *cmd, gait_file *f, const char *text, size_t len,
                        const char *header, int runs)
{
    size_t hl = strlen(header);
    if (len < hl + 1 || memcmp(text, header, hl) || text[hl] != '\n') {
        char msg[PATH_MAX + 96];
        snprintf(msg, sizeof msg, "--resume: '%s' does not begin with this search's header",
                 f->cpath);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    size_t at = hl + 1;
    f->header_end = (off_t)at;
    long line = 1;
    const char *why = NULL;
    while (at < len) {
        const char *nl = memchr(text + at, '\n', len - at);
        line++;
        if (!nl) {
            why = "cut short (no newline)";
            break;
        }
        if (grow(f))
            return bac_cli_error(cmd, BAC_ENOMEM, "out of memory for the search's record");
        bac_gait_eval r = {0};
        if (!parse_record(f, text + at, nl, runs, &r, f->X + (size_t)f->nrec * (size_t)f->n)) {
            why = "a line that is not a record";
            break;
        }
        f->R[f->nrec] = r;
        at = (size_t)(nl - text) + 1;
        f->ends[f->nrec++] = (off_t)at;
    }
    if (why) { /* dropped once the record is checked (on_replay_end), not before */
        long lines = 0; /* the lines from the bad one on, a last one without newline too */
        for (size_t k = at; k < len; k++)
            lines += text[k] == '\n';
        lines += text[len - 1] != '\n';
        f->tail_first = line;
        f->tail_last = line + lines - 1;
        f->tail_why = why;
    }
    return BAC_EXIT_OK;
}

/* gait.csv opened for appending (its header written when it is new). */
static int open_csv(const char *cmd, gait_file *f, const char *header, int have)
{
    char msg[PATH_MAX + 320];
    f->fd = open(f->cpath, O_WRONLY | O_CREAT | O_APPEND | (have ? 0 : O_TRUNC), 0666);
    if (f->fd < 0) {
        snprintf(msg, sizeof msg, "output: cannot write '%s': %s", f->cpath, strerror(errno));
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    if (have)
        return BAC_EXIT_OK;
    char line[1024], why[256];
    int n = snprintf(line, sizeof line, "%s\n", header);
    if (bac_cli_write_whole(f->fd, line, (size_t)n, 1, why, sizeof why)) {
        snprintf(msg, sizeof msg, "output: cannot write '%s': %s", f->cpath, why);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    f->header_end = (off_t)n;
    return BAC_EXIT_OK;
}

/* The folder: its lock, its record (new, or the same for --resume), the
 * CSV opened for appending (records read back for --resume). */
static int open_search(const char *cmd, const bac_scene *scene, gait_file *f,
                       const char *header, int runs, const json_t *from, int *lock)
{
    const bac_cli_gait_settings *gs = f->gs;
    int status = bac_cli_lock_folder(cmd, gs->out, ".gait.lock", "gait search", lock);
    if (status)
        return status;
    char mpath[PATH_MAX + 32], msg[PATH_MAX + 160];
    snprintf(mpath, sizeof mpath, "%s/gait_search.json", gs->out);
    snprintf(f->cpath, sizeof f->cpath, "%s/gait.csv", gs->out);
    char *now = search_record(gs, scene, header, from);
    size_t hlen = 0, clen = 0;
    char *have = bac_sweep_read_all(mpath, &hlen);
    char *csv = bac_sweep_read_all(f->cpath, &clen);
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
        status = read_records(cmd, f, csv, clen, header, runs);
    if (!status)
        status = open_csv(cmd, f, header, gs->resume && csv);
    free(now);
    free(have);
    free(csv);
    return status;
}

/* The pareto files: pareto.csv, front/eNNNNNN.csv, pareto_sine.csv. */
static int write_pareto(const char *cmd, const bac_gait *g, const bac_scene *scene,
                        const bac_gait_result *res, const char *dir, int W, int S)
{
    bac_err err;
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
    for (long k = 0; !st && k < res->nfront; k++) {
        long i = res->front[k];
        const bac_gait_eval *r = &res->evals[i];
        double w = bac_gait_run_weight(r->start / S, W);
        char name[32];
        snprintf(name, sizeof name, "e%06ld.csv", i + 1);
        fprintf(f, "%.17g,%.17g,%.4f,%ld,front/%s\n", r->a, fabs(r->b), w, i + 1, name);
        st = write_member(g, scene, res->x + (size_t)i * (size_t)res->nparams, fdir, name, &err);
    }
    if (f)
        fclose(f);
    if (!st)
        st = bac_out_write_atomic(dir, "pareto.csv", buf, size, &err);
    free(buf);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    /* the sine waves over optimize's N_lambda range, for comparison */
    buf = NULL;
    f = open_memstream(&buf, &size);
    if (!f)
        return bac_cli_error(cmd, BAC_ENOMEM, "out of memory for pareto_sine.csv");
    fprintf(f, "nlambda,eta,speed\n");
    for (int k = 0; k < BAC_GAIT_SINE_POINTS; k++)
        fprintf(f, "%.4f,%.10g,%.10g\n", res->sine[3 * k], res->sine[3 * k + 1],
                res->sine[3 * k + 2]);
    fclose(f);
    st = bac_out_write_atomic(dir, "pareto_sine.csv", buf, size, &err);
    free(buf);
    return st ? bac_cli_error(cmd, st, err.msg) : BAC_EXIT_OK;
}

/* The search's options from the command's settings. */
static void search_opts(const bac_cli_gait_settings *gs, bac_gait_search_opts *o)
{
    bac_gait_search_opts_default(o);
    o->family = (bac_gait_family)gs->family;
    o->harmonics = gs->harmonics;
    o->objective = (bac_gait_objective)gs->objective;
    o->pareto = gs->pareto;
    o->starts = gs->starts;
    o->maxeval = gs->maxeval;
    o->seed = gs->seed;
}

/* The refusals of a search's flags, before anything is written: 0, or the
 * exit status (said). The scene's layout is made here. */
static int check_request(const char *cmd, const bac_cli_gait_settings *gs, bac_scene *scene)
{
    bac_err err;
    bac_status st;
    if (!gs->out)
        return bac_cli_error(cmd, BAC_EINPUT, "--out DIR is required");
    if ((st = bac_scene_layout(scene, NULL, &err)))
        return bac_cli_error(cmd, st, err.msg);
    bac_gait_search_opts o;
    search_opts(gs, &o);
    if ((st = bac_gait_search_check(scene, &o, &err)))
        return bac_cli_error(cmd, st, err.msg);
    return BAC_EXIT_OK;
}

/* What a finished search found: the best member, its re-run, the baseline
 * and the counts, for gait.json and the summary. */
typedef struct {
    const bac_gait_result *res;
    const double *xbest;
    double again, again_rel, base;
    int has_gain;
    char fw[16], ow[16];
} outcome;

/* The search's lines on stdout and its figures (gait_figure.c). */
static void print_outcome(const bac_cli_gait_settings *gs, const bac_scene *scene,
                          const outcome *o)
{
    const bac_gait_result *r = o->res;
    const bac_gait_baseline *bl = &r->base;
    char gain[64];
    if (o->has_gain)
        snprintf(gain, sizeof gain, "gain %.4gx", r->best / o->base);
    else
        snprintf(gain, sizeof gain, "the sine gives 0 (by symmetry)");
    printf("gait %s, objective %s: best %.10g, baseline (sine, N_lambda %.4f) %.10g, %s; %ld "
           "evaluations in %.1f s; %s/best_sliding.csv runs again to %.10g (relative %.1e)\n",
           o->fw, gs->pareto ? "eta (pareto)" : o->ow, r->best,
           gs->pareto ? bl->nl_eta : bl->nlambda, o->base, gain, r->n, r->seconds, gs->out,
           o->again, o->again_rel);
    if (gs->pareto)
        printf("pareto: %ld members on the front of %ld evaluated; fastest |U_swim| %.6g (the "
               "fastest sine %.6g, N_lambda %.4f)\n",
               r->nfront, r->n, r->umax, bl->speed_max, bl->nl_speed);
    bac_gait_figure fig = {.family = o->fw, .objective = o->ow, .baseline = o->base,
                           .best = r->best, .nlambda = gs->pareto ? bl->nl_eta : bl->nlambda,
                           .alpha = bac_sliding_of(scene)->amplitude, .nrods = scene->nrods,
                           .pareto = gs->pareto,
                           .from = gs->from != NULL};
    bac_gait_figures(gs->out, &fig);
    if (r->replayed)
        printf("resumed: %ld evaluations from the record (%ld of them run again: they "
               "reproduce to %.1e), %ld computed now\n",
               r->replayed, r->ncheck, r->check_max, r->n - r->replayed);
}

/* Stage the best member's files in out (best_sliding.csv, the curves,
 * best_summary.json: stg[0 .. *nst - 1]) and run it again from the
 * sliding file as written: *again its objective then. BAC_OK or the
 * failure (err); what is staged the caller commits or discards. */
static bac_status stage_best(const bac_gait *g, const bac_scene *scene, const double *xbest,
                             double dphi, const char *out, const char *command,
                             bac_out_staged *stg, int *nst, double *again, bac_err *err)
{
    bac_status st;
    char *text = NULL;
    size_t tlen = 0;
    if (!(st = member_text(g, scene, xbest, &text, &tlen, err)))
        st = bac_out_stage(out, BAC_SLIDING_GAIT_FILE, text, tlen, &stg[(*nst)++], err);
    free(text);
    if (!st)
        st = stage_curves(g, scene, xbest, dphi, out, &stg[(*nst)++], err);
    bac_sliding_data *back = NULL;
    bac_period p;
    *again = NAN;
    if (!st && (st = bac_sliding_file_read(stg[0].tmp, scene->nrods, bac_rods_of(scene)->aspect,
                                           0.0, 0, &back,
                                           err)) == 0) {
        bac_scene sc = *scene;
        bac_sliding_of(&sc)->sliding_table = back;
        bac_sliding_of(&sc)->sliding_law = bac_sliding_kind_for_data(-1);
        if ((st = bac_period_compute(&sc, NULL, &p, err)) == 0) {
            *again = bac_gait_objective_of(g, &p);
            bac_provenance prov = {.command = command};
            char *sum = bac_summary_json(&p, &prov);
            st = sum ? bac_out_stage(out, "best_summary.json", sum, strlen(sum), &stg[(*nst)++],
                                     err)
                     : bac_fail(err, BAC_ENOMEM, "out of memory for best_summary.json");
            free(sum);
            bac_period_free(&p);
        }
        bac_sliding_data_release(back); /* ours; sc and p only borrowed it */
    }
    return st;
}

/* The result's files, staged and committed together (gait.json last, once
 * the best reproduces from its file), then the lines and figures. */
static int write_results(const char *cmd, const bac_cli_gait_settings *gs, const bac_scene *scene,
                         const bac_gait *g, const gait_file *f, const bac_gait_result *res,
                         const char *command)
{
    bac_err err;
    bac_gait gp = *g; /* the speed objective compares at the baseline's power */
    gp.p_ref = res->base.power;
    g = &gp;
    outcome oc = {.res = res, .xbest = res->x + (size_t)res->ibest * (size_t)res->nparams};
    bac_out_staged stg[4];
    for (int k = 0; k < 4; k++)
        stg[k].tmp[0] = '\0'; /* nothing staged (a step may fail before its stage) */
    int nst = 0;
    bac_status st = stage_best(g, scene, oc.xbest, res->base.dphi, gs->out, command, stg, &nst,
                               &oc.again, &err);
    oc.again_rel = fabs(oc.again - res->best) / fmax(fabs(res->best), 1e-300);
    if (!st && !(oc.again_rel <= BAC_GAIT_RERUN_TOL))
        st = bac_fail(&err, BAC_ENUM,
                      "gait: the best member (%s:%ld, evaluation %ld, %.10g) written as %s runs "
                      "again to %.10g (relative difference %.1e, tolerance %.0e); nothing changed",
                      f->cpath, res->ibest + 2, res->ibest + 1, res->best, BAC_SLIDING_GAIT_FILE,
                      oc.again, oc.again_rel, BAC_GAIT_RERUN_TOL);
    int status = st ? bac_cli_error(cmd, st, err.msg) : BAC_EXIT_OK;
    if (!status && gs->pareto)
        status = write_pareto(cmd, g, scene, res, gs->out, gs->pareto, gs->starts);
    if (status) {
        bac_out_discard(stg, nst);
        return status;
    }
    bac_choice_word(BAC_GAIT_FAMILIES, gs->family, oc.fw, sizeof oc.fw);
    if (gs->pareto)
        snprintf(oc.ow, sizeof oc.ow, "pareto");
    else
        bac_choice_word(BAC_GAIT_OBJECTIVES, gs->objective, oc.ow, sizeof oc.ow);
    bac_gait_search_opts so;
    search_opts(gs, &so);
    oc.base = bac_gait_baseline_of(res, &so, &oc.has_gain);
    json_t *j = bac_gait_json(res, &so, &oc.again);
    char *text =
        j ? json_dumps(j, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17)) : NULL;
    json_decref(j);
    st = text ? bac_out_stage(gs->out, "gait.json", text, strlen(text), &stg[nst++], &err)
              : bac_fail(&err, BAC_ENOMEM, "out of memory");
    free(text);
    if (st) /* gait.json last: a reader that sees it sees the files it names */
        bac_out_discard(stg, nst);
    else
        st = bac_out_commit(stg, nst, &err);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    print_outcome(gs, scene, &oc);
    return BAC_EXIT_OK;
}

/* The search's failure said: a record that does not reproduce named by
 * its file and line. */
static int search_failed(const char *cmd, const gait_file *f, const bac_gait_result *res,
                         bac_status st, const bac_err *err)
{
    if (res->bad < 0)
        return bac_cli_error(cmd, st, err->msg);
    char msg[PATH_MAX + 1400];
    snprintf(msg, sizeof msg, "--resume: %s:%ld: %s%s", f->cpath, res->bad + 2, err->msg,
             res->bad_ran ? ""
                          : ": the file was edited, or written by another build; nothing "
                            "changed");
    return bac_cli_error(cmd, st, msg);
}

/* gait.csv's header for n parameters into buf; 0, or -1 when too long. */
static int csv_header(const bac_scene *scene, int n, char *buf, size_t cap)
{
    int hl = snprintf(buf, cap, "evaluation,start,objective,seconds,%s",
                      bac_gait_pair_names(scene->wall));
    for (int i = 0; i < n && hl < (int)cap - 8; i++)
        hl += snprintf(buf + hl, cap - (size_t)hl, ",x%d", i + 1);
    return hl >= (int)cap - 8 ? -1 : 0;
}

/* The folder made ready for the search (its lock held until exit), the
 * search run with gait.csv written as it goes, the results written. */
static int gait_in_folder(const char *cmd, bac_scene *scene, const bac_cli_gait_settings *gs,
                          const char *command, bac_gait_search_opts *o, const bac_gait *g,
                          gait_file *f)
{
    char header[1024];
    if (csv_header(scene, f->n, header, sizeof header))
        return bac_cli_error(cmd, BAC_EINPUT, "gait: too many parameters for gait.csv's header");
    double *xfrom = calloc((size_t)f->n, sizeof *xfrom);
    if (!xfrom)
        return bac_cli_error(cmd, BAC_ENOMEM, "out of memory");
    json_t *from = NULL;
    int lock = -1, status = 0;
    if (gs->from && (status = read_from(cmd, gs->from, g, scene->nrods, xfrom, &from))) {
        free(xfrom);
        return status;
    }
    status = open_search(cmd, scene, f, header, o->starts * (gs->pareto ? gs->pareto : 1), from,
                         &lock);
    json_decref(from);
    bac_gait_result res;
    bac_err err;
    bac_status st = BAC_OK;
    if (!status) {
        o->x_from = gs->from ? xfrom : NULL;
        o->nprior = f->nrec;
        o->prior = f->R;
        o->prior_x = f->X;
        st = bac_gait_search(scene, o, &res, &err);
        if (f->barred)
            bac_cli_bar_end(&f->bar);
        if (f->fd >= 0) {
            fsync(f->fd);
            close(f->fd);
        }
        status = st ? search_failed(cmd, f, &res, st, &err)
                    : write_results(cmd, gs, scene, g, f, &res, command);
        bac_gait_result_free(&res);
    }
    free(xfrom);
    (void)lock; /* held until exit */
    return status;
}

int bac_cli_gait(const char *cmd, bac_scene *scene, const bac_cli_gait_settings *gs,
                 const char *command)
{
    int status = check_request(cmd, gs, scene);
    if (status)
        return status;
    /* at most maxeval evaluations a start, a period each, and the baseline
     * and the best's re-run: said first when that is long */
    if ((status = bac_cli_announce_periods(
             cmd, scene, NULL,
             (double)(gs->pareto ? gs->pareto : 1) * gs->starts * gs->maxeval + 2.0, 1)))
        return status;
    bac_err err;
    if (bac_out_prepare_dir(gs->out, &err))
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);
    bac_gait_search_opts o;
    search_opts(gs, &o);
    bac_gait g = {.family = o.family, .harmonics = o.harmonics,
                  .objective = gs->pareto ? BAC_GAIT_ETA : o.objective};
    gait_file f = {.gs = gs, .fd = -1, .n = bac_gait_nparams(&g, scene->nrods),
                   .total = (gs->pareto ? gs->pareto : 1) * gs->starts * gs->maxeval};
    if (f.n < 1)
        return bac_cli_error(cmd, BAC_EINPUT, "gait: the family has no parameters for this N");
    o.on_begin = on_begin;
    o.on_replay_end = on_replay_end;
    o.on_eval = on_eval;
    o.ctx = &f;
    status = gait_in_folder(cmd, scene, gs, command, &o, &g, &f);
    free(f.R);
    free(f.X);
    free(f.ends);
    return status;
}

static int gait_scene(int argc, char **argv, bac_scene *scene)
{
    bac_cli_gait_settings gs = {.out = NULL};
    int status = bac_cli_parse(&gait_cmd, argc, argv, &gs, scene);
    if (status != BAC_CLI_GO)
        return status;
    char *command = bac_cli_join_args(argc, argv);
    status = bac_cli_gait("gait", scene, &gs, command);
    free(command);
    return status;
}

/* The scene owns the sliding data the parse read (src/model/scene.h). */
int bac_cmd_gait(int argc, char **argv)
{
    bac_scene scene;
    bac_scene_defaults(&scene);
    int status = gait_scene(argc, argv, &scene);
    bac_scene_clear(&scene);
    return status;
}
