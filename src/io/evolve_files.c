/*
 * evolve_files.c: the files of `bacillaria evolve --out DIR`, see
 * evolve_files.h. The per-period numbers (displacement, turn, height,
 * tilt, the means) are the library's (src/evolve/periods.h); here they
 * are written.
 */
#include "io/evolve_files.h"

#include "core/param.h"
#include "io/run_opts.h"
#include "io/scene_file.h"
#include "io/text.h"

#include <jansson.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void bac_evolve_settings_default(bac_evolve_settings *s)
{
    memset(s, 0, sizeof *s);
    bac_evolve_opts_default(&s->eo);
    s->orientation[0] = 1.0;
}

void bac_evolve_settings_flow(bac_evolve_settings *s)
{
    s->eo.grad[2] = s->shear;
    s->eo.grad[0] = s->extension;
    s->eo.grad[8] = -s->extension;
}

/* --centre and --orientation, read as a [body]'s keys are (scene_file.h). */
static bac_status parse_centre(const char *s, void *field, bac_err *err)
{
    return bac_scene_parse_numbers(s, 3, "--centre", field, err);
}

static bac_status parse_orientation(const char *s, void *field, bac_err *err)
{
    return bac_scene_parse_orientation(s, "--orientation", field, err);
}

_Static_assert(sizeof(bac_integrator_method) == sizeof(int), "enum stored as int");

#define S(f) offsetof(bac_evolve_settings, f)
const bac_param bac_evolve_rows[] = {
    {.name = "periods", .metavar = "P", .type = BAC_PARAM_DOUBLE, .offset = S(eo.periods),
     .min = 0, .min_open = 1, .max = 1e6, .why = "(in T)", .group = "flags",
     .help = "integrate over P sliding periods (default 1)"},
    {.name = "steps", .metavar = "K", .type = BAC_PARAM_INT, .offset = S(eo.steps), .min = 2,
     .max = 100000, .help = "steps a period (midpoint, rk4, ab4) and output times\n"
                            "a period (all; default 48)"},
    {.name = "integrator", .type = BAC_PARAM_INT, .offset = S(eo.method),
     .choices = "midpoint|rk4|rkck|ab4",
     .help = "midpoint (order 2), rk4 (order 4, default), rkck\n"
             "(GSL's Cash-Karp 4(5) pair, its step under --tol), or\n"
             "ab4 (Adams-Bashforth, order 4, one solve a step)"},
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
    {.name = "extension", .metavar = "E", .type = BAC_PARAM_DOUBLE, .offset = S(extension),
     .min = -1e6, .max = 1e6, .why = "(1/T)",
     .help = "a planar extension u = E (x, 0, -z) of the fluid, 1/T\n(default 0; free space "
             "only, with --shear added)"},
    {.name = "above-wall", .type = BAC_PARAM_FLAG, .offset = S(eo.above_wall),
     .help = "the no-slip wall z = 0 under the free body (its blobs\nmust start above "
             "it: --centre with z > 0)"},
    {.name = "steric-strength", .metavar = "F0", .type = BAC_PARAM_DOUBLE,
     .offset = S(eo.steric.strength), .min = 0, .min_open = 1, .max = 1e12,
     .why = "(mu h^2/T)",
     .help = "the repulsion at contact and below, mu h^2/T (default\n5000: 3 times the "
             "default colony's largest blob force)"},
    {.name = "steric-range", .metavar = "D", .type = BAC_PARAM_DOUBLE,
     .offset = S(eo.steric.range), .min = 0, .min_open = 1, .max = 100, .why = "(h)",
     .help = "its e-folding length, h (default 0.1); none beyond 20 D"},
    {.name = "no-steric", .type = BAC_PARAM_FLAG, .offset = S(eo.no_steric),
     .help = "no repulsion between bodies or from the wall (the\nsmallest gap is still "
             "measured)"},
    {BAC_ROW_THREADS, .offset = S(eo.threads),
     .help = "threads of the solves (default: OpenMP's, OMP_NUM_THREADS\nor the cores); "
             "the last bits depend on it"},
    {.name = "solver", .type = BAC_PARAM_INT, .offset = S(eo.matrix_free), .choices = "dense|cg",
     .help = "dense (default: the mobility assembled and factorised)\nor cg (matrix-free, "
             "to 1e-10, the matrix never stored:\nwhere it would not fit; docs/performance.md)"},
    {.name = "lab-frame", .type = BAC_PARAM_FLAG, .offset = S(eo.lab_frame),
     .help = "solve in the lab frame even where the body frame would\ndo (a check)"},
    {.name = NULL}};
#undef S

const char *const bac_out_evolve_files[5] = {"trajectory.csv", "periods.csv", "tracers.csv",
                                             "drift.csv", "summary.json"};

static int evolve_owns(const char *name)
{
    for (size_t i = 0; i < 5; i++)
        if (!strcmp(name, bac_out_evolve_files[i]))
            return 1;
    return 0;
}

const bac_out_kind bac_out_evolve_kind = {.seal = "summary.json", .owns = evolve_owns};

static const bac_pose *pose_at(const bac_evolve_result *r, size_t row, size_t b)
{
    return &r->pose[row * r->nbodies + b];
}

/* The stream's text once closed (open_memstream sets buf and size at
 * fclose), NULL on failure. */
static char *close_text(FILE *f, char **buf, size_t *size, size_t *len)
{
    if (fclose(f) != 0) {
        free(*buf);
        return NULL;
    }
    *len = *size;
    return *buf;
}

/* One line of a tracer file into p[3]: 1 a point, 0 nothing (blank,
 * comment, the header), or the error. */
static bac_status tracer_line(const char *path, int line, char *s, double p[3], int *got,
                              bac_err *err)
{
    *got = 0;
    char *hash = strchr(s, '#');
    if (hash)
        *hash = '\0';
    s[strcspn(s, "\r\n")] = '\0';
    if (s[strspn(s, " \t")] == '\0')
        return BAC_OK;
    char *c[4];
    int k = bac_text_split(s, ',', c, 4);
    if (line == 1 && k == 3 && strstr(c[0], "x") && strstr(c[1], "y") && strstr(c[2], "z"))
        return BAC_OK;
    if (k != 3)
        return bac_fail(err, BAC_EINPUT, "%s:%d: a tracer is x,y,z (3 numbers), got %d cells",
                        path, line, k);
    for (int i = 0; i < 3; i++) {
        bac_err e;
        if (bac_parse_double(c[i], "x", &p[i], &e))
            return bac_fail(err, BAC_EINPUT, "%s:%d: not a number: '%.40s'", path, line, c[i]);
    }
    *got = 1;
    return BAC_OK;
}

/* One axis of a grid: "a" (one value) or "a:b:n" (n >= 2 values evenly
 * from a to b, both included). */
static bac_status grid_axis(const char *spec, char *s, double *lo, double *hi, long *count,
                            bac_err *err)
{
    char *c[4];
    int k = bac_text_split(s, ':', c, 4);
    bac_err e;
    *count = 1;
    if (k != 1 && k != 3)
        return bac_fail(err, BAC_EINPUT, "--tracers: an axis of '%.80s' is a value or "
                                         "from:to:count, got '%.40s'", spec, c[0]);
    for (int i = 0; i < (k == 1 ? 1 : 2); i++)
        if (bac_parse_double(c[i], "x", i ? hi : lo, &e))
            return bac_fail(err, BAC_EINPUT, "--tracers: not a number in '%.80s': '%.40s'",
                            spec, c[i]);
    if (k == 1) {
        *hi = *lo;
        return BAC_OK;
    }
    char *end;
    *count = strtol(c[2], &end, 10);
    if (*end || end == c[2] || *count < 2 || *count > BAC_EVOLVE_TRACERS_MAX)
        return bac_fail(err, BAC_EINPUT, "--tracers: a count in '%.80s' must be 2 to %d, "
                                         "got '%.40s'", spec, BAC_EVOLVE_TRACERS_MAX, c[2]);
    return BAC_OK;
}

/* "grid:X,Y,Z", each axis a value or from:to:count: the points x fastest. */
static bac_status tracers_grid(const char *spec, double **pts, size_t *n, bac_err *err)
{
    char buf[512], *ax[4];
    if (strlen(spec) >= sizeof buf)
        return bac_fail(err, BAC_EINPUT, "--tracers: the grid '%.60s...' is too long", spec);
    strcpy(buf, spec + 5);
    if (bac_text_split(buf, ',', ax, 4) != 3)
        return bac_fail(err, BAC_EINPUT, "--tracers: a grid is grid:X,Y,Z (three axes), got "
                                         "'%.80s'", spec);
    double lo[3], hi[3];
    long m[3];
    for (int i = 0; i < 3; i++) {
        bac_status st = grid_axis(spec, ax[i], &lo[i], &hi[i], &m[i], err);
        if (st)
            return st;
    }
    if ((double)m[0] * m[1] * m[2] > BAC_EVOLVE_TRACERS_MAX)
        return bac_fail(err, BAC_EINPUT, "--tracers: the grid '%.80s' has %.0f points, more "
                                         "than %d", spec, (double)m[0] * m[1] * m[2],
                        BAC_EVOLVE_TRACERS_MAX);
    *n = (size_t)(m[0] * m[1] * m[2]);
    *pts = malloc(3 * *n * sizeof **pts);
    if (!*pts)
        return bac_fail(err, BAC_ENOMEM, "--tracers: out of memory for %zu points", *n);
    size_t j = 0;
    for (long c = 0; c < m[2]; c++)
        for (long b = 0; b < m[1]; b++)
            for (long a = 0; a < m[0]; a++, j++) {
                const long idx[3] = {a, b, c};
                for (int i = 0; i < 3; i++)
                    (*pts)[3 * j + i] = m[i] == 1 ? lo[i]
                                                  : lo[i] + (hi[i] - lo[i]) * idx[i] / (m[i] - 1);
            }
    return BAC_OK;
}

bac_status bac_tracers_read(const char *path, double **pts, size_t *n, bac_err *err)
{
    *pts = NULL;
    *n = 0;
    if (!strncmp(path, "grid:", 5))
        return tracers_grid(path, pts, n, err);
    FILE *f;
    bac_status st = bac_text_open_regular(path, "tracers", BAC_EINPUT, &f, err);
    if (st)
        return st;
    size_t cap = 0;
    char buf[1024];
    for (int line = 1; !st && fgets(buf, sizeof buf, f); line++) {
        double p[3];
        int got;
        st = tracer_line(path, line, buf, p, &got, err);
        if (st || !got)
            continue;
        if (*n == BAC_EVOLVE_TRACERS_MAX) {
            st = bac_fail(err, BAC_EINPUT, "%s:%d: more than %d tracers", path, line,
                          BAC_EVOLVE_TRACERS_MAX);
            break;
        }
        if (*n == cap) {
            cap = cap ? 2 * cap : 64;
            double *np = realloc(*pts, 3 * cap * sizeof *np);
            if (!np) {
                st = bac_fail(err, BAC_ENOMEM, "tracers: out of memory reading '%s'", path);
                break;
            }
            *pts = np;
        }
        memcpy(*pts + 3 * *n, p, sizeof p);
        ++*n;
    }
    fclose(f);
    if (!st && *n == 0)
        st = bac_fail(err, BAC_EINPUT, "%s: no tracer in it", path);
    if (st) {
        free(*pts);
        *pts = NULL;
        *n = 0;
    }
    return st;
}

char *bac_evolve_tracers_csv(const bac_evolve_result *r, size_t *len)
{
    char *buf = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&buf, &size);
    if (!f)
        return NULL;
    fprintf(f, "t,tracer,x,y,z\n");
    for (size_t row = 0; row < r->nrows; row++)
        for (size_t j = 0; j < r->ntracers; j++) {
            const double *x = r->tracer + 3 * (row * r->ntracers + j);
            fprintf(f, "%.17g,%zu,%.17g,%.17g,%.17g\n", r->t[row], j + 1, x[0], x[1], x[2]);
        }
    return close_text(f, &buf, &size, len);
}

char *bac_evolve_drift_csv(const bac_evolve_result *r, int steps, size_t *len)
{
    char *buf = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&buf, &size);
    if (!f)
        return NULL;
    fprintf(f, "tracer,period,x,y,z,dx,dy,dz\n");
    int W = bac_evolve_whole_periods(r, steps);
    for (size_t j = 0; j < r->ntracers; j++)
        for (int k = 0; k < W; k++) {
            const double *a = r->tracer + 3 * ((size_t)k * steps * r->ntracers + j);
            const double *b = r->tracer + 3 * ((size_t)(k + 1) * steps * r->ntracers + j);
            fprintf(f, "%zu,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", j + 1, k + 1, a[0], a[1],
                    a[2], b[0] - a[0], b[1] - a[1], b[2] - a[2]);
        }
    return close_text(f, &buf, &size, len);
}

char *bac_evolve_trajectory_csv(const bac_evolve_result *r, size_t *len)
{
    char *buf = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&buf, &size);
    if (!f)
        return NULL;
    fprintf(f, "t,body,x,y,z,qw,qx,qy,qz\n");
    for (size_t row = 0; row < r->nrows; row++)
        for (size_t b = 0; b < r->nbodies; b++) {
            const bac_pose *p = pose_at(r, row, b);
            fprintf(f, "%.17g,%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", r->t[row],
                    b + 1, p->x[0], p->x[1], p->x[2], p->q[0], p->q[1], p->q[2], p->q[3]);
        }
    return close_text(f, &buf, &size, len);
}

char *bac_evolve_periods_csv(const bac_evolve_result *r, int steps, size_t *len)
{
    char *buf = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&buf, &size);
    if (!f)
        return NULL;
    fprintf(f, "body,period,dx,dy,dz,dx_body,dy_body,dz_body,turn,axis_x,axis_y,axis_z%s\n",
            r->wall ? ",height,tilt" : "");
    int W = bac_evolve_whole_periods(r, steps);
    for (size_t b = 0; b < r->nbodies; b++)
        for (int k = 0; k < W; k++) {
            double d[3], db[3], ax[3];
            double turn = bac_evolve_period_motion(r, steps, b, k, d, db, ax);
            fprintf(f, "%zu,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g", b + 1,
                    k + 1, d[0], d[1], d[2], db[0], db[1], db[2], turn, ax[0], ax[1], ax[2]);
            double height, tilt;
            bac_evolve_period_end(r, steps, b, k + 1, &height, &tilt);
            if (r->wall)
                fprintf(f, ",%.17g,%.17g", height, tilt);
            fputc('\n', f);
        }
    return close_text(f, &buf, &size, len);
}

static json_t *vec(const double *v, int n)
{
    json_t *a = json_array();
    for (int i = 0; i < n; i++)
        json_array_append_new(a, json_real(v[i]));
    return a;
}

static json_t *pose_json(const bac_pose *p)
{
    json_t *o = json_object();
    json_object_set_new(o, "centre", vec(p->x, 3));
    json_object_set_new(o, "quaternion", vec(p->q, 4));
    return o;
}

/* One body: its poses, and its means over the whole periods (null when
 * there is none). */
static json_t *body_json(const bac_evolve_result *r, int steps, size_t b)
{
    json_t *o = json_object();
    json_object_set_new(o, "start", pose_json(pose_at(r, 0, b)));
    json_object_set_new(o, "end", pose_json(pose_at(r, r->nrows - 1, b)));
    int W = bac_evolve_whole_periods(r, steps);
    double v[3] = {0, 0, 0}, turn = bac_evolve_mean_turn(r, steps, b);
    bac_evolve_mean_velocity(r, steps, b, v);
    json_object_set_new(o, "mean_velocity", W ? vec(v, 3) : json_null());
    json_object_set_new(o, "mean_turn_per_period", W ? json_real(turn) : json_null());
    if (r->wall) { /* where the height and tilt held over the last half (periods.h) */
        bac_evolve_settled st;
        bac_evolve_settle(r, steps, b, &st);
        json_t *set = json_null();
        if (W >= 2) {
            set = json_object();
            json_object_set_new(set, "periods", json_integer(st.last));
            json_object_set_new(set, "height", json_real(st.height));
            json_object_set_new(set, "height_drift", json_real(st.height_drift));
            json_object_set_new(set, "tilt", json_real(st.tilt));
            json_object_set_new(set, "tilt_drift", json_real(st.tilt_drift));
        }
        json_object_set_new(o, "settled", set);
    }
    return o;
}

static json_t *gap_json(const bac_steric_gap *g, double t)
{
    if (g->kind == BAC_STERIC_GAP_NONE)
        return json_null();
    char where[160];
    json_t *gap = json_object();
    json_object_set_new(gap, "gap_h", json_real(g->gap));
    json_object_set_new(gap, "t", json_real(t));
    json_object_set_new(gap, "where", json_string(bac_steric_gap_text(g, where, sizeof where)));
    return gap;
}

static json_t *integrator_json(const bac_evolve_result *r, const bac_evolve_opts *o)
{
    json_t *in = json_object();
    json_object_set_new(in, "method", json_string(bac_integrator_name(o->method)));
    json_object_set_new(in, "steps_per_period", json_integer(o->steps));
    json_object_set_new(in, "periods", json_real(o->periods));
    json_object_set_new(in, "tol", o->method == BAC_INTEGRATOR_RKCK ? json_real(o->tol)
                                                                     : json_null());
    json_object_set_new(in, "steps", json_integer(r->stats.steps));
    json_object_set_new(in, "rejected", json_integer(r->stats.rejected));
    json_object_set_new(in, "rate_calls", json_integer(r->stats.rates));
    return in;
}

char *bac_evolve_summary_json(const bac_evolve_result *r, const bac_evolve_opts *o,
                              const char *command)
{
    json_t *root = json_object();
    json_object_set_new(root, "integrator", integrator_json(r, o));
    json_t *bodies = json_array();
    for (size_t b = 0; b < r->nbodies; b++)
        json_array_append_new(bodies, body_json(r, o->steps, b));
    json_object_set_new(root, "bodies", bodies);
    json_object_set_new(root, "tracers", json_integer((json_int_t)r->ntracers));
    json_object_set_new(root, "smallest_gap", gap_json(&r->min_gap, r->min_gap_t));
    json_object_set_new(root, "smallest_gap_on_path", gap_json(&r->path_gap, r->path_gap_t));
    json_object_set_new(root, "steric", json_boolean(!o->no_steric));
    json_object_set_new(root, "length_unit_h", json_real(r->length));
    json_object_set_new(root, "wall_seconds", json_real(r->seconds));
    json_t *run = json_object();
    json_object_set_new(run, "program", json_string("bacillaria"));
    json_object_set_new(run, "version", json_string(BAC_VERSION));
    json_object_set_new(run, "commit", json_string(BAC_GIT));
    if (command)
        json_object_set_new(run, "command", json_string(command));
    json_object_set_new(run, "threads", json_integer(r->threads));
    json_object_set_new(run, "blobs", json_integer(r->blobs));
    json_object_set_new(run, "unknowns", json_integer(r->unknowns));
    json_object_set_new(run, "path", json_string(r->planar ? "planar (x, z block)" : "3D"));
    json_object_set_new(root, "run", run);
    char *text = json_dumps(root, JSON_INDENT(2) | JSON_REAL_PRECISION(17));
    json_decref(root);
    return text;
}
