/*
 * cmd_optimize.c: `bacillaria optimize`, the N_lambda that maximises eta and
 * the one that maximises |U_swim| for a colony (src/study/optimize.h): a
 * coarse scan of [0, 2] in 20 steps at preview quality (--coarse-quality),
 * then, at the scene's quality, a bracket on that grid and Brent's method
 * until the maximum is located to 1% of N_lambda (--tol), instead of a
 * dense grid. Every reported number is at the scene's quality.
 */
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd/cmd.h"
#include "io/run_opts.h"
#include "io/study_text.h"
#include "study/optimize.h"

/* What optimize's own flags set. */
typedef struct {
    bac_optimize_opts oo;
    int json; /* --format: 0 text, 1 json */
} optimize_settings;

#define S(f) offsetof(optimize_settings, f)
static const bac_param optimize_opts[] = {
    {BAC_ROW_COARSE_QUALITY, .offset = S(oo.coarse_quality), .group = "flags",
     .help = "the quality of the coarse scan (default preview;\nsame: the scene's --quality)"},
    {BAC_ROW_TOL, .offset = S(oo.tol_rel),
     .help = "locate the maxima to REL of N_lambda (default 0.01)"},
    {.name = "format", .type = BAC_PARAM_INT, .offset = S(json), .choices = "text|json",
     .help = "output format (default text)"},
    {.name = "help", .type = BAC_PARAM_HELP},
    {0}};
#undef S

static const bac_cli_cmd optimize_cmd = {
    .name = "optimize",
    .usage = "usage: bacillaria optimize [scene flags, e.g. --nrods N --aspect P] "
             "[--coarse-quality preview|standard|fine|same] [--tol REL] [--format text|json]\n\n"
             "The N_lambda in [0, 2] that maximises eta, and the one that maximises\n"
             "|U_swim|: a scan in 20 steps at the coarse quality (default preview; same:\n"
             "the scene's), then at the scene's --quality a bracket on that grid and\n"
             "Brent's method until the maximum is located to REL of N_lambda (default\n"
             "0.01). JSON keys: nlambda_eta_max, eta_max, nlambda_speed_max,\n"
             "U_swim_at_speed_max, evaluations, coarse_evaluations, nrods, aspect, seconds.\n"
             "Scene flags as for bacillaria run (see bacillaria run --help).\n",
    .scene = BAC_CLI_SCENE_UNLISTED,
    .opts = optimize_opts};

/* The optimum as JSON on standard output (src/io/study_text.h, as
 * Python's bacillaria.optimize reads it). */
static void print_json(const bac_scene *scene, const bac_optimum *o)
{
    char *t = bac_optimum_json(scene, o);
    if (t)
        printf("%s\n", t);
    free(t);
}

/* The bar over the periods: the scan's at the coarse quality, then about
 * REFINE_EXPECTED at the scene's (the bracket and Brent's steps for both
 * objectives: 31 periods in all at preview, 21 of them the grid), each
 * sized by its period's estimate, so the scan's measured cost foretells
 * the refinement's. Brent may take more: the count then runs past the
 * total and the time left says 0. */
#define REFINE_EXPECTED 12

typedef struct {
    bac_cli_bar bar;
    int ncoarse, nrefine, coarse_seen, refine_seen;
} optimize_progress;

static void on_period(void *ctx, int coarse)
{
    optimize_progress *op = ctx;
    int i = coarse ? op->coarse_seen++ : op->ncoarse + op->refine_seen++;
    bac_cli_bar_step(&op->bar, i < op->ncoarse + op->nrefine ? i : -1, -1.0);
}

static void progress_begin(optimize_progress *op, const bac_scene *scene,
                           bac_optimize_opts *oo)
{
    bac_scene coarse = *scene;
    if (oo->coarse_quality >= 0)
        coarse.quality = oo->coarse_quality;
    int same = coarse.quality == scene->quality;
    memset(op, 0, sizeof *op);
    op->ncoarse = same ? 0 : oo->coarse + 1;
    op->nrefine = (same ? oo->coarse + 1 : 0) + REFINE_EXPECTED;
    bac_period_estimate ec, ef;
    bac_err err;
    double sc = bac_period_estimate_scene(&coarse, NULL, &ec, &err) == BAC_OK ? ec.seconds : 1;
    double sf = bac_period_estimate_scene(scene, NULL, &ef, &err) == BAC_OK ? ef.seconds : 1;
    int total = op->ncoarse + op->nrefine;
    if (bac_period_estimate_scene(scene, NULL, &ef, &err) == BAC_OK) { /* said when long */
        char what[96];
        snprintf(what, sizeof what, "for about %d periods (%d at the coarse quality)", total,
                 op->ncoarse);
        bac_cli_say_large("optimize", &ef,
                          sc < 0 || sf < 0 ? -1.0 : op->ncoarse * sc + op->nrefine * sf, what);
    }
    double *size = malloc((size_t)total * sizeof *size);
    for (int i = 0; size && i < total; i++)
        size[i] = i < op->ncoarse ? (sc > 0 ? sc : 1) : (sf > 0 ? sf : 1);
    bac_cli_bar_begin(&op->bar, "periods", total, size);
    free(size);
    oo->progress = on_period;
    oo->progress_ctx = op;
}

static int optimize_scene(int argc, char **argv, bac_scene *scene)
{
    const char *cmd = "optimize";
    optimize_settings os = {.json = 0};
    bac_optimize_opts_default(&os.oo);
    int status = bac_cli_parse(&optimize_cmd, argc, argv, &os, scene);
    if (status != BAC_CLI_GO)
        return status;
    bac_err err;
    bac_status st;
    if ((st = bac_scene_layout(scene, NULL, &err)))
        return bac_cli_error(cmd, st, err.msg);
    bac_optimum o;
    optimize_progress op;
    progress_begin(&op, scene, &os.oo);
    st = bac_optimize(scene, &os.oo, &o, &err);
    bac_cli_bar_end(&op.bar);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    if (os.json) {
        print_json(scene, &o);
    } else {
        printf("N = %d, L_r/h = %g: eta is largest, %.6e, at N_lambda = %.4f; |U_swim| is "
               "largest, U_swim = %.6e L_c/T, at N_lambda = %.4f (%d periods computed, %d of "
               "them at the coarse quality; %.2f s)\n",
               scene->nrods, bac_rods_of(scene)->aspect, o.eta_max, o.nlambda_eta_max,
               o.U_swim_at_speed_max, o.nlambda_speed_max, o.evaluations, o.coarse_evaluations,
               o.seconds_coarse + o.seconds_refine);
    }
    return BAC_EXIT_OK;
}

/* The scene owns the sliding data the parse read (src/model/scene.h). */
int bac_cmd_optimize(int argc, char **argv)
{
    bac_scene scene;
    bac_scene_defaults(&scene);
    int status = optimize_scene(argc, argv, &scene);
    bac_scene_clear(&scene);
    return status;
}
