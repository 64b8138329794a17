/*
 * cmd_evolve.c: `bacillaria evolve`, a scene integrated in time
 * (docs/model.md section 13; the engine src/evolve/evolve.h, the files
 * src/io/evolve_files.h).
 *
 * Flags as run's for the scene, then the integration's own; everything is
 * checked and the output folder made before the first solve. One body
 * from the flags, or the bodies of a --scene file's [body] sections
 * (scene_files below; src/io/scene_file.h), each its own scene. The text
 * summary says the integrator's work and each body's mean motion; --out
 * writes trajectory.csv, periods.csv and summary.json as one result.
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/evolve_draw.h"
#include "cmd/cmd.h"
#include "evolve/evolve.h"
#include "evolve/transport.h"
#include "io/evolve_files.h"
#include "io/output.h"
#include "io/scene_file.h"
#include "model/body.h"
#include "model/rod.h"
#include "model/sliding.h"

/* --scene FILE here: a scene file whose [body] sections, if any, are the
 * bodies (src/io/scene_file.h). argv is read once for the scene (the
 * file's [scene] onto it, as in every command, its bodies kept), then once
 * more for each body (replay k): where the bodies' file stands, body k's
 * scene takes the scene's place, so the flags before the file give way
 * to it and the flags after it apply to every body, as they apply to the
 * scene after a --scene file. */
typedef struct {
    bac_scene *scene;        /* the scene this parse fills */
    bac_scene_bodies bodies; /* the bodies' file's (the first parse's; the caller clears) */
    const char *path;        /* that file */
    int at;                  /* which --scene of argv it is, from 0 */
    int seen;                /* --scene files read so far in this parse */
    int replay;              /* -1: the first parse; else the body it makes */
} scene_files;

/* evolve's own settings (io/evolve_files.h: their rows there, the API's
 * too), centre, orientation and phase NAN until given (their defaults
 * then 0,0,0, 1,0,0,0 and 0), and the command's. */
typedef struct {
    int width, height;
} frame_size;

typedef struct {
    bac_evolve_settings c;
    const char *out;
    const char *tracers;     /* --tracers FILE */
    double transport;        /* --transport X, NAN until given */
    scene_files *files;      /* --scene FILE */
    /* what is drawn and written while it integrates (cli/evolve_draw.h) */
    const char *frames, *movie, *vtk;
    int view;                /* 0 perspective, 1 top, 2 side (bac_evolve_view) */
    frame_size size;         /* 0 x 0 until given */
    int fps;                 /* 0 until given */
    int flow_slice;
} evolve_settings;

/* --size WxH, 16 <= W, H <= 8192 (as render's). */
static bac_status parse_size(const char *s, void *field, bac_err *err)
{
    frame_size *fs = field;
    char *end;
    long a = strtol(s, &end, 10), b = 0;
    int ok = end != s && (*end == 'x' || *end == 'X');
    if (ok) {
        const char *q = end + 1;
        b = strtol(q, &end, 10);
        ok = end != q && !*end && a >= 16 && b >= 16 && a <= 8192 && b <= 8192;
    }
    if (!ok)
        return bac_fail(err, BAC_EINPUT, "--size must be WxH with 16 <= W, H <= 8192, got '%s'",
                        s);
    fs->width = (int)a;
    fs->height = (int)b;
    return BAC_OK;
}

/* --scene FILE: applied to the scene where it stands; the bodies' file
 * kept (the first parse) or, in a replay, its body put in the scene. */
static bac_status parse_scene(const char *s, void *field, bac_err *err)
{
    scene_files *sf = *(scene_files **)field;
    int at = sf->seen++;
    if (sf->replay >= 0 && at == sf->at) {
        bac_scene_clear(sf->scene); /* what the flags before made gives way */
        bac_scene_copy(sf->scene, &sf->bodies.body[sf->replay].scene);
        return BAC_OK;
    }
    bac_scene_bodies b;
    bac_status st = bac_scene_read_bodies_file(s, BAC_EVOLVE_BODIES_MAX, sf->scene, &b, err);
    if (st)
        return st == BAC_EIO ? BAC_EINPUT : st;
    if (b.n && (sf->replay >= 0 || sf->bodies.n)) {
        bac_scene_bodies_clear(&b);
        return bac_fail(err, BAC_EINPUT,
                        "--scene: '%.200s' has [body] sections, and so has '%.200s': one file "
                        "of bodies",
                        s, sf->path ? sf->path : s);
    }
    if (b.n) {
        sf->bodies = b;
        sf->path = s;
        sf->at = at;
    }
    return BAC_OK;
}

#define S(f) offsetof(evolve_settings, f)
/* The command's rows after evolve's (bac_evolve_rows), which the table
 * copies in at their offsets in evolve_settings (build_opts). */
static const bac_param cli_rows[] = {
    {.name = "scene", .metavar = "FILE", .type = BAC_PARAM_CUSTOM, .offset = S(files),
     .parse = parse_scene,
     .help = "read scene parameters from an INI file; flags after it\noverride it. "
             "Several bodies: a [body] section each,\nfrom the file's [scene], with its own "
             "keys and\ncentre, orientation, phase (docs/commands.md)"},
    {.name = "tracers", .metavar = "FILE|grid:X,Y,Z", .type = BAC_PARAM_STR, .offset = S(tracers),
     .help = "points carried by the fluid, one x,y,z a line (L_c,\nt = 0), or a grid, each "
             "axis a value or\nfrom:to:count: their paths in DIR/tracers.csv"},
    {.name = "transport", .metavar = "X", .type = BAC_PARAM_DOUBLE, .offset = S(transport),
     .min = -1e6, .max = 1e6, .why = "(L_c)",
     .help = "instead of the files, the volume the fluid carries\nacross the half-plane x = X, "
             "z > 0 over the span,\nfrom tracers seeded on it (above the wall; Q_mean T\nfor "
             "the anchored colony over a period)"},
    {.name = "out", .metavar = "DIR", .type = BAC_PARAM_STR, .offset = S(out),
     .help = "write trajectory.csv, periods.csv, tracers.csv and\ndrift.csv (with --tracers) and "
             "summary.json into DIR"},
    {.name = "frames", .metavar = "DIR", .type = BAC_PARAM_STR, .offset = S(frames),
     .help = "a picture at every output time, the start included,\nas DIR/frame_00000.png, ... "
             "(3D: the blobs, the\nwall and its grid in L_c, the paths, the tracers)"},
    {.name = "movie", .metavar = "FILE.mp4", .type = BAC_PARAM_STR, .offset = S(movie),
     .help = "the same pictures as a movie (H.264, yuv420p, ffmpeg)"},
    {.name = "vtk", .metavar = "DIR", .type = BAC_PARAM_STR, .offset = S(vtk),
     .help = "every output time's blobs (and tracers) as .vtp and\ntheir series evolve.pvd for "
             "ParaView, into DIR"},
    {.name = "view", .type = BAC_PARAM_INT, .offset = S(view), .choices = "perspective|top|side",
     .help = "the pictures' camera (default perspective): from the\nfront left above; top looking "
             "down -z; side along +y\n(the wall at the bottom: the height shows)"},
    {.name = "size", .metavar = "WxH", .type = BAC_PARAM_CUSTOM, .offset = S(size),
     .parse = parse_size, .help = "the pictures' size in pixels (default 1280x720)"},
    {.name = "fps", .metavar = "F", .type = BAC_PARAM_INT, .offset = S(fps), .min = 1,
     .max = 120, .help = "--movie: frames a second (default 30)"},
    {.name = "flow-slice", .type = BAC_PARAM_FLAG, .offset = S(flow_slice),
     .help = "the pictures show the flow speed |u| on a plane through\nthe bodies (y = const; "
             "top view z = const), one more\nsolve an output time"},
    {.name = "help", .type = BAC_PARAM_HELP},
    {0}};
#undef S

static bac_param evolve_opts[56];

/* The table: evolve's rows moved to c's offset, then the command's. */
static void build_opts(void)
{
    size_t n = 0;
    for (const bac_param *p = bac_evolve_rows; p->name; p++) {
        evolve_opts[n] = *p;
        evolve_opts[n++].offset += offsetof(evolve_settings, c);
    }
    for (const bac_param *p = cli_rows; p->name; p++)
        evolve_opts[n++] = *p;
    memset(&evolve_opts[n], 0, sizeof evolve_opts[n]);
}

static const bac_cli_cmd evolve_cmd = {
    .name = "evolve",
    .usage = "usage: bacillaria evolve [scene flags] [--scene FILE] [--periods P]\n"
             "       [--steps K] [--integrator midpoint|rk4|rkck|ab4] [--tol T]\n"
             "       [--centre X,Y,Z] [--orientation W,X,Y,Z] [--phase S] [--shear G]\n"
             "       [--extension E] [--above-wall] [--steric-strength F0]\n"
             "       [--steric-range D] [--no-steric] [--threads T] [--solver dense|cg]\n"
             "       [--lab-frame] [--tracers FILE|grid:X,Y,Z] [--transport X]\n"
             "       [--out DIR] [--frames DIR] [--movie FILE.mp4] [--vtk DIR]\n"
             "       [--view perspective|top|side] [--size WxH] [--fps F] [--flow-slice]\n\n"
             "The scene's body integrated in time: its pose (centre and orientation)\n"
             "advanced from the instant solves, each made where the body is: in free\n"
             "space, above the wall, in a shear or an extension. Lengths in L_c, times in T. Scene\n"
             "flags as for bacillaria run (see bacillaria run --help); --wall is the\n"
             "anchored colony, held where it is. Several bodies: a --scene file with\n"
             "a [body] section each.\n",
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

/* The progress bar begun over o's steps and hooked to its progress. */
static void progress_begin(evolve_progress *ep, bac_evolve_opts *o)
{
    *ep = (evolve_progress){.steps = o->steps};
    bac_cli_bar_begin(&ep->bar, "steps", (int)ceil(o->periods * o->steps), NULL);
    o->progress = on_time;
    o->progress_ctx = ep;
}

static int write_files(const char *cmd, const char *dir, const bac_evolve_result *r,
                       const bac_evolve_opts *o, const char *command)
{
    bac_err err;
    char *text[5] = {NULL, NULL, NULL, NULL, NULL};
    size_t len[5] = {0, 0, 0, 0, 0};
    text[0] = bac_evolve_trajectory_csv(r, &len[0]);
    text[1] = bac_evolve_periods_csv(r, o->steps, &len[1]);
    if (r->ntracers) {
        text[2] = bac_evolve_tracers_csv(r, &len[2]);
        text[3] = bac_evolve_drift_csv(r, o->steps, &len[3]);
    }
    text[4] = bac_evolve_summary_json(r, o, command);
    if (text[4])
        len[4] = strlen(text[4]);
    bac_status s = BAC_OK;
    bac_out_result *res = NULL;
    if (!text[0] || !text[1] || (r->ntracers && (!text[2] || !text[3])) || !text[4])
        s = bac_fail(&err, BAC_ENOMEM, "out of memory writing the results");
    else
        s = bac_out_result_begin(dir, &bac_out_evolve_kind, &res, &err);
    for (int i = 0; i < 5 && !s; i++)
        if (text[i])
            s = bac_out_result_write(res, bac_out_evolve_files[i], text[i], len[i], &err);
    if (s)
        bac_out_result_abort(res);
    else
        s = bac_out_result_commit(res, &err);
    for (int i = 0; i < 5; i++)
        free(text[i]);
    return s ? bac_cli_error(cmd, s, err.msg) : BAC_EXIT_OK;
}

static void print_summary(const bac_evolve_result *r, const bac_evolve_opts *o)
{
    printf("evolve     %zu %s, %s, %d steps a period, %g periods: %ld steps, %ld solves "
           "(%s, %d unknowns), %.2f s\n",
           r->nbodies, r->nbodies == 1 ? "body" : "bodies", bac_integrator_name(o->method),
           o->steps, o->periods, r->stats.steps, r->stats.rates, r->planar ? "planar" : "3D",
           r->unknowns, r->seconds);
    for (size_t b = 0; b < r->nbodies; b++) {
        const bac_pose *e = &r->pose[(r->nrows - 1) * r->nbodies + b];
        double v[3];
        int W = bac_evolve_mean_velocity(r, o->steps, b, v);
        if (W > 0)
            printf("body %zu     mean velocity (%.6g, %.6g, %.6g) L_c/T over %d periods\n",
                   b + 1, v[0], v[1], v[2], W);
        printf("end        centre (%.6g, %.6g, %.6g) L_c, orientation (%.6g, %.6g, %.6g, "
               "%.6g)\n",
               e->x[0], e->x[1], e->x[2], e->q[0], e->q[1], e->q[2], e->q[3]);
    }
    if (r->min_gap.kind != BAC_STERIC_GAP_NONE) {
        char where[160];
        printf("gap        smallest %s, at t = %.4g T%s\n",
               bac_steric_gap_text(&r->min_gap, where, sizeof where), r->min_gap_t,
               o->no_steric ? " (no repulsion)" : "");
    }
    if (r->path_gap.kind != BAC_STERIC_GAP_NONE) {
        char where[160];
        printf("           on the path (the output times) %s, at t = %.4g T\n",
               bac_steric_gap_text(&r->path_gap, where, sizeof where), r->path_gap_t);
    }
}

/* --transport X: the tracers' transport across the half-plane
 * (evolve/transport.h), printed; nothing written. */
static int transport(const evolve_settings *es, const bac_evolve_body *bodies, size_t nb)
{
    const char *cmd = "evolve";
    const char *clash = es->out ? "--out" : es->tracers ? "--tracers" : es->frames ? "--frames"
                        : es->movie ? "--movie" : es->vtk ? "--vtk" : NULL;
    char msg[200];
    if (clash) {
        snprintf(msg, sizeof msg, "--transport prints the transport and writes nothing: not "
                                  "with %s (the plane's tracers are its own)", clash);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    bac_transport_plane p;
    bac_transport_plane_default(&p);
    p.x = es->transport;
    bac_evolve_opts o = es->c.eo;
    evolve_progress ep;
    progress_begin(&ep, &o);
    bac_transport t;
    bac_err err;
    bac_status st = bac_evolve_transport(bodies, nb, &o, &p, &t, &err);
    bac_cli_bar_end(&ep.bar);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    printf("transport  across x = %g L_c (z > 0, all y) over %g periods: %.6g L_c^3\n", p.x,
           o.periods, t.volume);
    printf("           the patch's %.6g (its linear term %.6g) over the far field's share "
           "%.6f inside %.0f L_c; %zu tracers, %.2f s\n",
           t.patch, t.linear, t.inside, t.reach, t.tracers, t.seconds);
    return BAC_EXIT_OK;
}

/* The start of the one body of the command line: --centre, --orientation
 * and --phase, or their defaults. */
static void one_body(const evolve_settings *es, const bac_scene *scene, bac_evolve_body *b)
{
    static const double q1[4] = {1, 0, 0, 0};
    *b = (bac_evolve_body){.scene = *scene, .phase = isnan(es->c.phase) ? 0.0 : es->c.phase};
    if (!isnan(es->c.centre[0]))
        memcpy(b->start.x, es->c.centre, sizeof es->c.centre);
    memcpy(b->start.q, isnan(es->c.orientation[0]) ? q1 : es->c.orientation, sizeof q1);
}

/* The bodies of a --scene file (sf, its bodies read by the first parse):
 * argv read again for each into scenes[k] (cleared by the caller), its
 * layout checked, its start the file's. BAC_CLI_GO or the exit status. */
static int file_bodies(const char *cmd, int argc, char **argv, const evolve_settings *given,
                       const scene_files *sf, bac_scene *scenes, bac_evolve_body *bodies)
{
    const char *flag = !isnan(given->c.centre[0])        ? "--centre"
                       : !isnan(given->c.orientation[0]) ? "--orientation"
                       : !isnan(given->c.phase)          ? "--phase"
                                                       : NULL;
    char msg[BAC_ERR_LEN + 400];
    if (flag) {
        snprintf(msg, sizeof msg,
                 "%s is the start of one body; the bodies of '%.300s' start where their [body] "
                 "sections say (centre, orientation, phase)",
                 flag, sf->path);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    for (size_t k = 0; k < sf->bodies.n; k++) {
        const bac_scene_body *fb = &sf->bodies.body[k];
        scene_files rf = *sf;
        rf.scene = &scenes[k];
        rf.replay = (int)k;
        rf.seen = 0;
        evolve_settings es = {.files = &rf};
        bac_evolve_settings_default(&es.c);
        bac_scene_defaults(&scenes[k]);
        int status = bac_cli_parse(&evolve_cmd, argc, argv, &es, &scenes[k]);
        if (status != BAC_CLI_GO)
            return status;
        bac_err err;
        bac_status st = bac_scene_layout(&scenes[k], NULL, &err);
        if (st) {
            snprintf(msg, sizeof msg, "body %zu (%.300s:%d): %s", k + 1, sf->path, fb->line,
                     err.msg);
            return bac_cli_error(cmd, st, msg);
        }
        bodies[k] = (bac_evolve_body){.scene = scenes[k], .phase = fb->phase};
        memcpy(bodies[k].start.x, fb->centre, sizeof fb->centre);
        memcpy(bodies[k].start.q, fb->orientation, sizeof fb->orientation);
    }
    return BAC_CLI_GO;
}

/* The pictures' caption: the bodies, the first one's parameters (a
 * colony's by their symbols, another kind's as its flags), the wall, the
 * background flow and the integrator, "; " between items. */
static void caption_of(const evolve_settings *es, const bac_evolve_body *bodies, size_t nb,
                       char *buf, size_t cap)
{
    const bac_scene *sc = &bodies[0].scene;
    char ar[32], nl[32], al[32], g[32], e[32], flags[256];
    bac_err err;
    int n = nb > 1 ? snprintf(buf, cap, "%zu bodies, the first: ", nb) : 0;
    if (bac_scene_require(sc, BAC_KIND_RODS, "evolve", &err) == BAC_OK)
        n += snprintf(buf + n, cap - (size_t)n, "N = %d, L_r/h = %s, N_lambda = %s, alpha = %s",
                      sc->nrods, bac_format_double(ar, bac_rods_of(sc)->aspect),
                      bac_format_double(nl, sc->nlambda),
                      bac_format_double(al, bac_sliding_of(sc)->amplitude));
    else if (bac_scene_flags(sc, flags, sizeof flags) > 0)
        n += snprintf(buf + n, cap - (size_t)n, "scene%s", flags);
    else
        n += snprintf(buf + n, cap - (size_t)n, "the default scene");
    if (es->c.eo.above_wall || sc->wall)
        n += snprintf(buf + n, cap - (size_t)n, "; %s", sc->wall ? "held above the wall" :
                                                                   "above the wall z = 0");
    if (es->c.shear != 0)
        n += snprintf(buf + n, cap - (size_t)n, "; shear G = %s/T",
                      bac_format_double(g, es->c.shear));
    if (es->c.extension != 0)
        n += snprintf(buf + n, cap - (size_t)n, "; extension E = %s/T",
                      bac_format_double(e, es->c.extension));
    snprintf(buf + n, cap - (size_t)n, "; %s, %d steps a period", bac_integrator_name(es->c.eo.method),
             es->c.eo.steps);
}

/* The drawing flags' options (defaults filled), or the exit status of
 * flags that shape pictures none is drawn of. */
static int draw_options(const evolve_settings *es, bac_evolve_draw_opts *d)
{
    int pictures = es->frames || es->movie;
    const char *clash = !pictures && es->size.width ? "--size is the pictures': give --frames "
                                                      "DIR or --movie FILE.mp4"
                        : !pictures && es->view ? "--view is the pictures' camera: give --frames "
                                                  "DIR or --movie FILE.mp4"
                        : !pictures && es->flow_slice ? "--flow-slice is drawn in the pictures: "
                                                        "give --frames DIR or --movie FILE.mp4"
                        : !es->movie && es->fps ? "--fps is the movie's: give --movie FILE.mp4"
                                                : NULL;
    if (clash)
        return bac_cli_error("evolve", BAC_EINPUT, clash);
    *d = (bac_evolve_draw_opts){.frames = es->frames, .movie = es->movie, .vtk = es->vtk,
                                .view = es->view, .width = es->size.width ? es->size.width : 1280,
                                .height = es->size.width ? es->size.height : 720,
                                .fps = es->fps ? es->fps : 30, .slice = es->flow_slice};
    return BAC_EXIT_OK;
}

/* The drawing's outputs opened (d NULL when nothing is drawn): 0 or the
 * exit status. */
static int open_drawing(const evolve_settings *es, const bac_evolve_body *bodies, size_t nb,
                        char *caption, size_t cap, bac_evolve_draw **draw)
{
    bac_evolve_draw_opts dopt;
    int status = draw_options(es, &dopt);
    *draw = NULL;
    if (status || !bac_evolve_draw_wanted(&dopt))
        return status;
    caption_of(es, bodies, nb, caption, cap);
    dopt.caption = caption;
    return bac_evolve_draw_open("evolve", &dopt, draw);
}

/* The integration of nb bodies and what it prints and writes. */
static int integrate(int argc, char **argv, evolve_settings *es, const bac_evolve_body *bodies,
                     size_t nb)
{
    const char *cmd = "evolve";
    bac_err err;
    bac_status st;
    double *tracers = NULL;
    size_t ntr = 0;
    bac_evolve_draw *draw = NULL;
    char caption[640];
    int status = draw_options(es, &(bac_evolve_draw_opts){0});
    if (status)
        return status;
    bac_evolve_settings_flow(&es->c); /* the shear and extension into the gradient */
    if (!isnan(es->transport))
        return transport(es, bodies, nb);
    if (es->tracers && (st = bac_tracers_read(es->tracers, &tracers, &ntr, &err)))
        return bac_cli_error(cmd, st, err.msg);
    es->c.eo.tracers = tracers;
    es->c.eo.ntracers = ntr;
    if (es->out && (st = bac_out_result_prepare(es->out, &err))) {
        free(tracers);
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);
    }
    if ((status = open_drawing(es, bodies, nb, caption, sizeof caption, &draw))) {
        free(tracers);
        return status;
    }
    es->c.eo.frame = draw ? bac_evolve_draw_frame : NULL;
    es->c.eo.frame_ctx = draw;
    es->c.eo.frame_forces = draw && es->flow_slice;
    evolve_progress ep;
    progress_begin(&ep, &es->c.eo);
    bac_evolve_result r;
    st = bac_evolve_run(bodies, nb, &es->c.eo, &r, &err);
    bac_cli_bar_end(&ep.bar);
    free(tracers);
    if (st) {
        bac_evolve_draw_close(cmd, draw, 0);
        bac_evolve_result_free(&r);
        return bac_cli_error(cmd, st, err.msg);
    }
    print_summary(&r, &es->c.eo);
    char *command = bac_cli_join_args(argc, argv);
    status = es->out ? write_files(cmd, es->out, &r, &es->c.eo, command) : BAC_EXIT_OK;
    if (es->out && status == BAC_EXIT_OK)
        printf("wrote      %s/trajectory.csv, %s/periods.csv%s%s%s%s%s, %s/summary.json\n",
               es->out, es->out, r.ntracers ? ", " : "", r.ntracers ? es->out : "",
               r.ntracers ? "/tracers.csv, " : "", r.ntracers ? es->out : "",
               r.ntracers ? "/drift.csv" : "", es->out);
    int dstatus = bac_evolve_draw_close(cmd, draw, status == BAC_EXIT_OK);
    free(command);
    bac_evolve_result_free(&r);
    return status ? status : dstatus;
}

/* scenes: room for BAC_EVOLVE_BODIES_MAX, the bodies' (the caller clears). */
static int evolve_scene(int argc, char **argv, bac_scene *scene, scene_files *files,
                        bac_scene *scenes)
{
    const char *cmd = "evolve";
    evolve_settings es = {.files = files};
    bac_evolve_settings_default(&es.c);
    es.c.centre[0] = es.c.orientation[0] = es.c.phase = es.transport = NAN; /* until given */
    int status = bac_cli_parse(&evolve_cmd, argc, argv, &es, scene);
    if (status != BAC_CLI_GO)
        return status;
    bac_evolve_body bodies[BAC_EVOLVE_BODIES_MAX];
    size_t nb = files->bodies.n;
    if (nb) {
        status = file_bodies(cmd, argc, argv, &es, files, scenes, bodies);
        if (status != BAC_CLI_GO)
            return status;
    } else {
        bac_err err;
        bac_status st = bac_scene_layout(scene, NULL, &err);
        if (st)
            return bac_cli_error(cmd, st, err.msg);
        one_body(&es, scene, &bodies[0]);
        nb = 1;
    }
    return integrate(argc, argv, &es, bodies, nb);
}

/* The scene owns the sliding data the parse read (src/model/scene.h), and
 * so do the bodies' scenes and the file's bodies: all cleared here. */
int bac_cmd_evolve(int argc, char **argv)
{
    build_opts();
    bac_scene scene;
    bac_scene_defaults(&scene);
    scene_files files = {.scene = &scene, .replay = -1};
    bac_scene *scenes = calloc(BAC_EVOLVE_BODIES_MAX, sizeof *scenes);
    if (!scenes)
        return bac_cli_error("evolve", BAC_ENOMEM, "out of memory");
    int status = evolve_scene(argc, argv, &scene, &files, scenes);
    for (size_t k = 0; k < BAC_EVOLVE_BODIES_MAX; k++)
        bac_scene_clear(&scenes[k]);
    free(scenes);
    bac_scene_bodies_clear(&files.bodies);
    bac_scene_clear(&scene);
    return status;
}
