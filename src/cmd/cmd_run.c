/*
 * cmd_run.c: `bacillaria run`, one scene, one period (docs/model.md section 5).
 *
 * Flags are read in order: the scene parameters come from the one table in
 * src/model/scene.c (so --help, the flags and the scene-file keys always
 * agree); --scene FILE applies the file where it stands, so flags after it
 * override it. Everything is validated, and the output folder created and
 * checked, before the period is computed: bad input never costs a solve and
 * never touches existing files. Files are replaced atomically.
 */
#include <stddef.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cmd/cmd.h"
#include "core/bac_clock.h"
#include "model/body.h"
#include "io/output.h"
#include "io/scene_file.h"
#include "io/track_file.h"
#include "io/units.h"
#include "period/track.h"
#include "model/scene.h"

#include "io/version.h"

/* What run's own flags set. */
typedef struct {
    bac_period_opts popts;
    const char *out; /* NULL: no files */
    int json;        /* --format: 0 text, 1 json */
    bac_units units; /* --units: all zero when not given */
    int periods;     /* --periods: periods of DIR/path.csv */
    const char *track; /* --track FILE, or NULL */
} run_settings;

/* CHOICE rows store an int into these enums. */
_Static_assert(sizeof(bac_parallel) == sizeof(int) && sizeof(bac_path) == sizeof(int) &&
                   sizeof(bac_solver_choice) == sizeof(int),
               "enums stored as int");

/* --kernel: a name of the mobility registry (src/core/mobility.h); the
 * metavar and the message list the registered names. */
static char kernel_words[128];

static bac_status parse_kernel(const char *text, void *field, bac_err *err)
{
    const bac_mobility **k = field;
    *k = bac_mobility_find(text);
    if (*k)
        return BAC_OK;
    char names[128];
    bac_mobility_names(names, sizeof names, ", ", " or ");
    return bac_fail(err, BAC_EINPUT, "--kernel must be %s, got '%s'", names, text);
}

#define S(f) offsetof(run_settings, f)
static const bac_param run_opts[] = {
    {.name = "format", .type = BAC_PARAM_INT, .offset = S(json), .choices = "text|json",
     .group = "output", .help = "summary on standard output (default text)"},
    {.name = "out", .metavar = "DIR", .type = BAC_PARAM_STR, .offset = S(out),
     .help = "write DIR/summary.json, DIR/timeseries.csv and (colony) DIR/forces.csv"},
    {BAC_ROW_UNITS, .offset = S(units),
     .help = "the summary in SI as well: viscosity mu in Pa s,\n"
             "cell height h in m, sliding period in s (water,\n"
             "6 um cells, 20 s: mu=1e-3,h=6e-6,period=20)"},
    {.name = "track", .metavar = "FILE", .type = BAC_PARAM_STR, .offset = S(track),
     .help = "the colony's measured centre and orientation, CSV t,x,z,theta (t in T, x z\n"
             "in L_c, theta in rad; with --units t in s and x z in m): predicted minus\n"
             "measured displacement and rotation a period"},
    {.name = "periods", .metavar = "P", .type = BAC_PARAM_INT, .offset = S(periods), .min = 1,
     .max = 10000, .def_text = "1",
     .help = "with --out, DIR/path.csv follows the centre of mass and the orientation over P\n"
             "periods (a colony that turns runs on a circle)"},
    {BAC_ROW_THREADS, .offset = S(popts.threads), .group = "solver",
     .help = "threads (default: OMP_NUM_THREADS or all cores)"},
    {.name = "parallel", .type = BAC_PARAM_INT, .offset = S(popts.parallel),
     .choices = "auto|samples|blas",
     .help = "solve samples in parallel (1 BLAS thread each) or in\n"
             "turn with threaded BLAS (default auto: by size)"},
    {.name = "full-period", .type = BAC_PARAM_FLAG, .offset = S(popts.full_period),
     .help = "solve every sample (default: solve half a period and\n"
             "use the mirror symmetry, when samples is even)"},
    {.name = "path", .type = BAC_PARAM_INT, .offset = S(popts.path), .choices = "auto|3d",
     .help = "3d forces the general path (default: planar when planar)"},
    {.name = "solver", .type = BAC_PARAM_INT, .offset = S(popts.solver),
     .choices = "auto|dense|iterative",
     .help = "dense Cholesky, or matrix-free CG with the rod\n"
             "block-diagonal preconditioner (default auto: dense\n"
             "while its matrix fits in half the memory; measured\n"
             "faster at every size that fits)"},
    {.name = "tol", .metavar = "T", .type = BAC_PARAM_DOUBLE, .offset = S(popts.tol),
     .min = 1e-15, .max = 1e-2, .help = "iterative: CG relative residual (default 1e-8)"},
    {.name = "kernel", .metavar = kernel_words, .type = BAC_PARAM_CUSTOM,
     .offset = S(popts.kernel), .parse = parse_kernel,
     .help = "pair kernel (default rpy); the singular Stokeslet is for\n"
             "showing what regularisation prevents: with close blobs\n"
             "its matrix is not positive definite (exit status 3)"},
    {.name = "help", .type = BAC_PARAM_HELP},
    {.name = "version", .type = BAC_PARAM_VERSION},
    {0}};
#undef S

static const bac_cli_cmd run_cmd = {
    .name = "run",
    .usage = "usage: bacillaria run [flags]\n\n"
             "One period of a sliding colony (or, with --body flagellum, of a flagellum\n"
             "carrying a travelling wave): swimming speed, rotation, power, efficiency.\n\n",
    .scene = BAC_CLI_SCENE_FULL,
    .opts = run_opts,
    .epilogue =
        "\n"
        "  --help, --version\n"
        "\n"
        "Units: lengths L_c = N h, times T (the sliding period), forces mu L_c^2/T,\n"
        "power mu L_c^3/T^2; blob layout in rod diameters h. The flagellum (length\n"
        "L = N h, diameter h) uses the same units, L_c = L, T the wave's period; its\n"
        "gamma_dot column is 0 (the mean shear is the colony's). With --units the\n"
        "summary adds the same numbers in SI (m/s, 1/s, W, N, m). Exit status 2 for\n"
        "bad input, 3 for a numerical failure.\n"};

/* Progress of a long period on a terminal: samples solved, time left. */
typedef struct {
    double t0;
} run_progress;

static void on_progress(void *ctx, int done, int total)
{
    const run_progress *rp = ctx;
    double el = bac_clock_seconds() - rp->t0, left = done ? el * (total - done) / done : 0.0;
    char tail[64];
    snprintf(tail, sizeof tail, "%.0f s, %.0f s left", el, left);
    bac_cli_progress(done, total, "samples solved", tail);
}

/* Before a large period: what it will take, on stderr; and a progress bar
 * on a terminal. 0, or the exit status of a scene refused for its size. */
static int announce(const char *cmd, const bac_scene *scene, bac_period_opts *popts,
                    run_progress *rp)
{
    bac_period_estimate e;
    bac_err err;
    bac_status st = bac_period_estimate_scene(scene, popts, &e, &err);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    if (e.threads_fitted)
        fprintf(stderr,
                "bacillaria %s: note: %d thread%s of %d, what this process's address "
                "space holds (ulimit -v, ulimit -d)\n",
                cmd, e.threads, e.threads == 1 ? "" : "s", e.threads_asked);
    else if (popts->threads > 0 && e.threads < popts->threads)
        fprintf(stderr, "bacillaria %s: note: --threads %d: using %d, the machine's cores (each "
                "thread more costs memory and no time)\n",
                cmd, popts->threads, e.threads);
    int big = bac_cli_say_large(cmd, &e, e.seconds, "");
    if (big || e.seconds > 2.0 || e.seconds < 0) { /* a bar, or in a log a line every 5 s */
        rp->t0 = bac_clock_seconds();
        popts->progress = on_progress;
        popts->progress_ctx = rp;
    }
    return BAC_EXIT_OK;
}

static void print_text(const bac_period *p, const bac_units *units)
{
    const bac_scene *s = &p->scene;
    const bac_body_kind *kind = bac_scene_body_kind(s);
    char what[256];
    kind->describe(s, what, sizeof what);
    printf("bacillaria %s: %s\n", BAC_VERSION, what);
    static const char *rules[] = {"calibrated", "calibrated for this n_b", "given",
                                  "uncalibrated", "a, s calibrated at L/h = 30"};
    const bac_layout *l = &p->layout;
    int rule = l->rule >= 0 && l->rule < (int)(sizeof rules / sizeof rules[0]) ? (int)l->rule
                                                                                 : 3;
    printf("layout     %d blobs %s, a = %.6g h, s = %.6g h (%s)\n", l->blobs_per_rod,
           kind->blobs_where, l->blob_radius, l->blob_spacing,
           rules[rule]);
    if (isfinite(l->err_par))
        printf("           %s friction against the cylinder: parallel %+.2f%%, "
               "perpendicular %+.2f%%, rotation %+.2f%%\n",
               (kind->flags & BAC_KIND_RODS) ? "rod" : "straight line's",
               100 * l->err_par, 100 * l->err_perp, 100 * l->err_rot);
    printf("solve      %d blobs, %d unknowns (%s), %d samples per period, %d solved%s\n",
           p->blobs, p->unknowns, p->planar ? "planar" : "3D", p->samples, p->solves,
           p->solves * 2 == p->samples ? " (half-period mirror symmetry)" : "");
    printf("           %s; %d threads, %s\n", bac_period_solver_description(p), p->threads,
           bac_parallel_name(p->parallel));
    if (p->method == BAC_METHOD_ITERATIVE)
        printf("           CG tolerance %.1e: %.1f iterations a solve on average, %d at most\n",
               p->tol, p->iterations_mean, p->iterations_max);
    bac_summary_text(stdout, p, units); /* the numbers, from the quantity table */
}

/* The files run --out writes, summary.json the seal (bac_out_kind,
 * src/io/output.h): only these names are ever replaced or removed in DIR. */

/* Write DIR/timeseries.csv, DIR/forces.csv (bodies of rods), DIR/path.csv
 * (bodies that move) and DIR/summary.json as one result (bac_out_result,
 * src/io/output.h): all written first into a private folder (a full disk
 * shows there, and then nothing is replaced), then in one step in place
 * of the last result, whose files of another kind go with it. 0 or the
 * exit status. */
static int write_files(const char *cmd, const char *out_dir, const bac_period *p, int periods,
                       const char *summary)
{
    bac_err err;
    char *text[3] = {NULL, NULL, NULL};
    size_t len[3] = {0, 0, 0};
    text[0] = bac_timeseries_csv(p, &len[0]);
    if (p->forces)
        text[1] = bac_forces_csv(p, &len[1]);
    if (!p->held)
        text[2] = bac_path_csv(p, periods, &len[2]);
    bac_status s = BAC_OK;
    bac_out_result *res = NULL;
    if (!text[0] || (p->forces && !text[1]) || (!p->held && !text[2]))
        s = bac_fail(&err, BAC_ENOMEM, "out of memory writing the results");
    else
        s = bac_out_result_begin(out_dir, &bac_out_run_kind, &res, &err);
    for (int i = 0; i < 3 && !s; i++)
        if (text[i])
            s = bac_out_result_write(res, bac_out_run_files[i], text[i], len[i], &err);
    if (!s)
        s = bac_out_result_write(res, "summary.json", summary, strlen(summary), &err);
    if (s)
        bac_out_result_abort(res);
    else
        s = bac_out_result_commit(res, &err);
    for (int i = 0; i < 3; i++)
        free(text[i]);
    return s ? bac_cli_error(cmd, s, err.msg) : BAC_EXIT_OK;
}

static int run_scene(int argc, char **argv, bac_scene *scene)
{
    const char *cmd = "run";
    run_settings rs = {.out = NULL};
    bac_period_opts_default(&rs.popts);
    bac_mobility_names(kernel_words, sizeof kernel_words, "|", "|");
    int status = bac_cli_parse(&run_cmd, argc, argv, &rs, scene);
    if (status != BAC_CLI_GO)
        return status;
    const char *out_dir = rs.out;
    bac_err err;
    bac_status st;
    if ((st = bac_scene_layout(scene, NULL, &err)))
        return bac_cli_error(cmd, st, err.msg);
    if (out_dir && (st = bac_out_result_prepare(out_dir, &err)))
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);

    const bac_units *units = rs.units.mu > 0 ? &rs.units : NULL;
    if (rs.track && scene->wall)
        return bac_cli_error(cmd, BAC_EINPUT,
                             "--track: the anchored colony (--wall) does not move; a track is "
                             "for a free colony");
    /* --track is read before the solve: a bad file costs nothing */
    int tn = 0;
    double *tt = NULL, *tx = NULL, *tz = NULL, *tth = NULL;
    if (rs.track && (st = bac_track_file_read(rs.track, units ? units->period : 0.0,
                                              units ? scene->nrods * units->h : 0.0, &tn, &tt,
                                              &tx, &tz, &tth, &err)))
        return bac_cli_error(cmd, st, err.msg);

    run_progress rp;
    if ((status = announce(cmd, scene, &rs.popts, &rp))) {
        free(tt);
        return status;
    }
    bac_period p;
    if ((st = bac_period_compute(scene, &rs.popts, &p, &err))) {
        free(tt);
        return bac_cli_error(cmd, st, err.msg);
    }
    bac_track_result track;
    if (rs.track && (st = bac_track_compare(&p, tn, tt, tx, tz, tth, &track, &err))) {
        free(tt);
        bac_period_free(&p);
        return bac_cli_error(cmd, st, err.msg);
    }
    free(tt);

    char *command = bac_cli_join_args(argc, argv); /* argv[0] is "run" */
    bac_provenance prov = {.command = command, .track = rs.track ? &track : NULL,
                           .track_file = rs.track};
    status = BAC_EXIT_OK;
    char *summary = bac_summary_json_si(&p, &prov, units);
    if (!summary) {
        status = bac_cli_error(cmd, BAC_ENOMEM, "out of memory writing the summary");
        goto done;
    }
    if (out_dir && (status = write_files(cmd, out_dir, &p, rs.periods, summary)))
        goto done;
    if (rs.json)
        fputs(summary, stdout);
    else
        print_text(&p, units);
    if (rs.track && !rs.json)
        printf("track      %d periods of %s: displacement measured (%.6g, %.6g), predicted "
               "(%.6g, %.6g) L_c a period, off by %.4g L_c; rotation measured %.6g, "
               "predicted %.6g rad, off by %.4g\n",
               track.periods, rs.track, track.d_measured[0], track.d_measured[1],
               track.d_predicted[0], track.d_predicted[1], track.d_error,
               track.dtheta_measured, p.dtheta, track.dtheta_error);
    if (out_dir && !rs.json)
        printf("wrote      %s/summary.json, %s/timeseries.csv%s%s%s%s%s%s\n", out_dir, out_dir,
               p.forces ? ", " : "", p.forces ? out_dir : "", p.forces ? "/forces.csv" : "",
               p.held ? "" : ", ", p.held ? "" : out_dir, p.held ? "" : "/path.csv");
done:
    free(summary);
    free(command);
    bac_period_free(&p);
    return status;
}

/* The scene owns the sliding data the parse read (src/model/scene.h). */
int bac_cmd_run(int argc, char **argv)
{
    bac_scene scene;
    bac_scene_defaults(&scene);
    int status = run_scene(argc, argv, &scene);
    bac_scene_clear(&scene);
    return status;
}
