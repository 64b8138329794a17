/*
 * cmd_evolve.c: `bacillaria evolve`, a scene integrated in time
 * (docs/model.md section 13; the engine src/evolve/evolve.h, the files
 * src/io/evolve_files.h).
 *
 * Flags as run's for the scene, then the integration's own; everything is
 * checked and the output folder made before the first solve. The text
 * summary says the integrator's work and each body's mean motion; --out
 * writes trajectory.csv, periods.csv and summary.json as one result.
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd/cmd.h"
#include "evolve/evolve.h"
#include "io/evolve_files.h"
#include "io/output.h"

typedef struct {
    bac_evolve_opts eo;
    const char *out;
    double centre[3];
    double orientation[4];
    double phase;
    double shear; /* --shear G: u = G z e_x, 1/T */
    const char *tracers; /* --tracers FILE */
} evolve_settings;

_Static_assert(sizeof(bac_integrator_method) == sizeof(int), "enum stored as int");

/* n numbers separated by commas into field: --centre, --orientation. */
static bac_status parse_numbers(const char *s, int n, const char *flag, double *field,
                                bac_err *err)
{
    char what[32];
    snprintf(what, sizeof what, "--%s", flag);
    char buf[256];
    if (strlen(s) >= sizeof buf)
        return bac_fail(err, BAC_EINPUT, "--%s: too long, got '%.40s...'", flag, s);
    strcpy(buf, s);
    char *cell = buf;
    for (int i = 0; i < n; i++) {
        char *comma = strchr(cell, ',');
        if ((comma == NULL) != (i == n - 1))
            return bac_fail(err, BAC_EINPUT, "--%s must be %d numbers a,b%s, got '%s'", flag,
                            n, n == 3 ? ",c" : ",c,d", s);
        if (comma)
            *comma = '\0';
        if (bac_parse_double(cell, what, &field[i], err))
            return BAC_EINPUT;
        cell = comma ? comma + 1 : cell;
    }
    return BAC_OK;
}

static bac_status parse_centre(const char *s, void *field, bac_err *err)
{
    return parse_numbers(s, 3, "centre", field, err);
}

static bac_status parse_orientation(const char *s, void *field, bac_err *err)
{
    double *q = field;
    bac_status st = parse_numbers(s, 4, "orientation", q, err);
    double n = st ? 0 : sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!st && !(n > 0 && isfinite(n)))
        return bac_fail(err, BAC_EINPUT, "--orientation: the quaternion '%s' has length 0",
                        s);
    return st;
}

#define S(f) offsetof(evolve_settings, f)
static const bac_param evolve_opts[] = {
    {.name = "periods", .metavar = "P", .type = BAC_PARAM_DOUBLE, .offset = S(eo.periods),
     .min = 0, .min_open = 1, .max = 1e6, .why = "(in T)", .group = "flags",
     .help = "integrate over P sliding periods (default 1)"},
    {.name = "steps", .metavar = "K", .type = BAC_PARAM_INT, .offset = S(eo.steps), .min = 2,
     .max = 100000, .help = "steps a period (midpoint, rk4) and output times a\n"
                            "period (all; default 48)"},
    {.name = "integrator", .type = BAC_PARAM_INT, .offset = S(eo.method),
     .choices = "midpoint|rk4|rkck",
     .help = "midpoint (order 2), rk4 (order 4, default), or rkck\n"
             "(GSL's Cash-Karp 4(5) pair, its step under --tol)"},
    {.name = "tol", .metavar = "T", .type = BAC_PARAM_DOUBLE, .offset = S(eo.tol), .min = 0,
     .min_open = 1, .max = 1e-2,
     .help = "rkck: the error allowed in a step, on every pose\ncomponent (default 1e-8)"},
    {.name = "centre", .metavar = "X,Y,Z", .type = BAC_PARAM_CUSTOM, .offset = S(centre),
     .parse = parse_centre, .help = "the body's centre of mass at t = 0, L_c (default 0,0,0)"},
    {.name = "orientation", .metavar = "W,X,Y,Z", .type = BAC_PARAM_CUSTOM,
     .offset = S(orientation), .parse = parse_orientation,
     .help = "the quaternion from the body's frame to the lab's at\nt = 0, normalised "
             "(default 1,0,0,0)"},
    {.name = "phase", .metavar = "S", .type = BAC_PARAM_DOUBLE, .offset = S(phase), .min = -1e6,
     .max = 1e6, .why = "(in T)", .help = "the sliding's time at t = 0 (default 0)"},
    {.name = "shear", .metavar = "G", .type = BAC_PARAM_DOUBLE, .offset = S(shear), .min = -1e6,
     .max = 1e6, .why = "(1/T)",
     .help = "a simple shear u = G z e_x of the fluid, 1/T (default 0:\nat rest; with "
             "--above-wall the shear along the wall)"},
    {.name = "above-wall", .type = BAC_PARAM_FLAG, .offset = S(eo.above_wall),
     .help = "the no-slip wall z = 0 under the free body (its blobs\nmust start above "
             "it: --centre with z > 0)"},
    {.name = "lab-frame", .type = BAC_PARAM_FLAG, .offset = S(eo.lab_frame),
     .help = "solve in the lab frame even where the body frame would\ndo (a check)"},
    {.name = "tracers", .metavar = "FILE", .type = BAC_PARAM_STR, .offset = S(tracers),
     .help = "points carried by the fluid, one x,y,z a line (L_c,\nt = 0): their paths in "
             "DIR/tracers.csv"},
    {.name = "out", .metavar = "DIR", .type = BAC_PARAM_STR, .offset = S(out),
     .help = "write trajectory.csv, periods.csv, tracers.csv (with\n--tracers) and "
             "summary.json into DIR"},
    {.name = "help", .type = BAC_PARAM_HELP},
    {0}};
#undef S

static const bac_cli_cmd evolve_cmd = {
    .name = "evolve",
    .usage = "usage: bacillaria evolve [scene flags] [--periods P] [--steps K]\n"
             "       [--integrator midpoint|rk4|rkck] [--tol T] [--centre X,Y,Z]\n"
             "       [--orientation W,X,Y,Z] [--phase S] [--shear G] [--above-wall]\n"
             "       [--lab-frame] [--tracers FILE] [--out DIR]\n\n"
             "The scene's body integrated in time: its pose (centre and orientation)\n"
             "advanced from the instant solves, each made where the body is: in free\n"
             "space, above the wall, in a shear. Lengths in L_c, times in T. Scene\n"
             "flags as for bacillaria run (see bacillaria run --help); --wall is the\n"
             "anchored colony, held where it is.\n",
    .scene = BAC_CLI_SCENE_UNLISTED,
    .opts = evolve_opts};

typedef struct {
    bac_cli_bar bar;
    int steps;
} evolve_progress;

static void on_time(void *ctx, double t, double t_end)
{
    (void)t_end;
    evolve_progress *ep = ctx;
    bac_cli_bar_step(&ep->bar, (int)lround(t * ep->steps) - 1, -1.0);
}

static int write_files(const char *cmd, const char *dir, const bac_evolve_result *r,
                       const bac_evolve_opts *o, const char *command)
{
    bac_err err;
    char *text[4] = {NULL, NULL, NULL, NULL};
    size_t len[4] = {0, 0, 0, 0};
    text[0] = bac_evolve_trajectory_csv(r, &len[0]);
    text[1] = bac_evolve_periods_csv(r, o->steps, &len[1]);
    if (r->ntracers)
        text[2] = bac_evolve_tracers_csv(r, &len[2]);
    text[3] = bac_evolve_summary_json(r, o, command);
    if (text[3])
        len[3] = strlen(text[3]);
    bac_status s = BAC_OK;
    bac_out_result *res = NULL;
    if (!text[0] || !text[1] || (r->ntracers && !text[2]) || !text[3])
        s = bac_fail(&err, BAC_ENOMEM, "out of memory writing the results");
    else
        s = bac_out_result_begin(dir, &bac_out_evolve_kind, &res, &err);
    for (int i = 0; i < 4 && !s; i++)
        if (text[i])
            s = bac_out_result_write(res, bac_out_evolve_files[i], text[i], len[i], &err);
    if (s)
        bac_out_result_abort(res);
    else
        s = bac_out_result_commit(res, &err);
    for (int i = 0; i < 4; i++)
        free(text[i]);
    return s ? bac_cli_error(cmd, s, err.msg) : BAC_EXIT_OK;
}

static void print_summary(const bac_evolve_result *r, const bac_evolve_opts *o)
{
    printf("evolve     %zu body, %s, %d steps a period, %g periods: %ld steps, %ld solves "
           "(%s, %d unknowns), %.2f s\n",
           r->nbodies, bac_integrator_name(o->method), o->steps, o->periods, r->stats.steps,
           r->stats.rates, r->planar ? "planar" : "3D", r->unknowns, r->seconds);
    int W = bac_evolve_whole_periods(r, o->steps);
    for (size_t b = 0; b < r->nbodies; b++) {
        const bac_pose *s = &r->pose[b], *e = &r->pose[(r->nrows - 1) * r->nbodies + b];
        if (W > 0) {
            const bac_pose *w = &r->pose[(size_t)W * o->steps * r->nbodies + b];
            printf("body %zu     mean velocity (%.6g, %.6g, %.6g) L_c/T over %d periods\n",
                   b + 1, (w->x[0] - s->x[0]) / W, (w->x[1] - s->x[1]) / W,
                   (w->x[2] - s->x[2]) / W, W);
        }
        printf("end        centre (%.6g, %.6g, %.6g) L_c, orientation (%.6g, %.6g, %.6g, "
               "%.6g)\n",
               e->x[0], e->x[1], e->x[2], e->q[0], e->q[1], e->q[2], e->q[3]);
    }
}

static int evolve_scene(int argc, char **argv, bac_scene *scene)
{
    const char *cmd = "evolve";
    evolve_settings es = {.orientation = {1, 0, 0, 0}};
    bac_evolve_opts_default(&es.eo);
    int status = bac_cli_parse(&evolve_cmd, argc, argv, &es, scene);
    if (status != BAC_CLI_GO)
        return status;
    bac_err err;
    bac_status st;
    if ((st = bac_scene_layout(scene, NULL, &err)))
        return bac_cli_error(cmd, st, err.msg);
    double *tracers = NULL;
    size_t ntr = 0;
    if (es.tracers && (st = bac_tracers_read(es.tracers, &tracers, &ntr, &err)))
        return bac_cli_error(cmd, st, err.msg);
    es.eo.tracers = tracers;
    es.eo.ntracers = ntr;
    if (es.out && (st = bac_out_result_prepare(es.out, &err))) {
        free(tracers);
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);
    }
    es.eo.grad[2] = es.shear; /* u_x = G z */
    bac_evolve_body body = {.scene = *scene, .phase = es.phase};
    memcpy(body.start.x, es.centre, sizeof es.centre);
    memcpy(body.start.q, es.orientation, sizeof es.orientation);
    evolve_progress ep = {.steps = es.eo.steps};
    bac_cli_bar_begin(&ep.bar, "steps", (int)ceil(es.eo.periods * es.eo.steps), NULL);
    es.eo.progress = on_time;
    es.eo.progress_ctx = &ep;
    bac_evolve_result r;
    st = bac_evolve_run(&body, 1, &es.eo, &r, &err);
    bac_cli_bar_end(&ep.bar);
    free(tracers);
    if (st) {
        bac_evolve_result_free(&r);
        return bac_cli_error(cmd, st, err.msg);
    }
    print_summary(&r, &es.eo);
    char *command = bac_cli_join_args(argc, argv);
    status = es.out ? write_files(cmd, es.out, &r, &es.eo, command) : BAC_EXIT_OK;
    if (es.out && status == BAC_EXIT_OK)
        printf("wrote      %s/trajectory.csv, %s/periods.csv%s%s%s, %s/summary.json\n", es.out,
               es.out, r.ntracers ? ", " : "", r.ntracers ? es.out : "",
               r.ntracers ? "/tracers.csv" : "", es.out);
    free(command);
    bac_evolve_result_free(&r);
    return status;
}

/* The scene owns the sliding data the parse read (src/model/scene.h). */
int bac_cmd_evolve(int argc, char **argv)
{
    bac_scene scene;
    bac_scene_defaults(&scene);
    int status = evolve_scene(argc, argv, &scene);
    bac_scene_clear(&scene);
    return status;
}
