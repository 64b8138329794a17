/*
 * evolve.c: a scene of bodies integrated in time, see evolve.h.
 *
 * Two ways to a rate call. The body-frame shortcut, for one free body in
 * free space at rest: its shape at its own time t + phase (model/body.h,
 * body frame), the free-swimmer solve there (core/solver.h, planar where
 * the body is), (U, Omega) turned into the lab by the pose. The lab-frame
 * solve (bodies.h) for everything else: every body's blobs placed by its
 * pose (a held body, the anchored colony, where its kind puts it: its
 * frame is the wall's), its sliding turned with it, one solve of all of
 * them with the background flow and the kernel (the wall's above the
 * wall), every free body force- and torque-free. Lengths inside are in h
 * (the bodies' unit), the poses in L_c of the first body. Planned once: a
 * rate call allocates nothing.
 */
#include "evolve/evolve.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <omp.h>

#include "core/bac_clock.h"
#include "core/blas_guard.h"
#include "core/solver.h"
#include "evolve/bodies.h"
#include "flow/flow.h"
#include "model/body.h"

typedef struct {
    bac_body body;
    double phase;
    size_t first, count; /* its blobs in the lab arrays */
    int held;            /* prescribed: the anchored colony */
} engine_body;

typedef struct {
    size_t nb;
    engine_body *b;
    double length;        /* L_c of the first body, in h */
    double grad[9];       /* u_inf = G r, 1/T */
    int flow;             /* grad not all 0 */
    const bac_mobility *kernel; /* NULL: RPY */
    bac_solver *solver;   /* the shortcut's */
    bac_bodies *bodies;   /* the lab frame's */
    bac_bodies_body *bb;
    double *body_pos, *body_w; /* one body's shape, 3 x its blobs each */
    double *pos, *w;      /* every blob, lab frame, h */
    double *lambda;       /* every blob's force on the fluid (tracers) */
    size_t nblobs;
    double a;             /* the blob radius, h */
    size_t ntr;           /* tracers, after the bodies in the state */
    int steric;           /* the repulsion acts (lab frame) */
    bac_steric law;
    size_t *first, *count; /* the bodies' blob ranges, for steric.h */
    double *rep;          /* 3 nblobs: each blob's repulsion */
    bac_steric_gap gap;   /* the smallest so far */
    double gap_t;
    double *tr_pts, *tr_u; /* 3 ntr each, h and h/T */
    int planar;           /* every solve planar (the shortcut's) */
    bac_evolve_frame_body *fb; /* the frame's view of the bodies (with opts.frame) */
} engine;

void bac_evolve_opts_default(bac_evolve_opts *opts)
{
    memset(opts, 0, sizeof *opts);
    opts->method = BAC_INTEGRATOR_RK4;
    opts->steps = 48;
    opts->periods = 1.0;
    opts->tol = 1e-8;
}

static bac_status rate_body_frame(engine *e, double t, const bac_pose *poses, double *vel,
                                  bac_err *err)
{
    engine_body *b = &e->b[0];
    bac_body_shape(&b->body, t + b->phase, e->body_pos, e->body_w);
    bac_rigid r;
    bac_status st = bac_solver_solve(e->solver, b->count, e->body_pos, e->body_w, &r, err);
    if (st)
        return st;
    e->planar &= r.planar;
    double u[3];
    for (int i = 0; i < 3; i++)
        u[i] = r.U[i] / e->length;
    bac_quat_rotate(poses[0].q, u, vel);
    bac_quat_rotate(poses[0].q, r.Omega, vel + 3);
    return BAC_OK;
}

/* Body k's blobs and sliding into the lab arrays, placed by its pose. */
static void place(engine *e, size_t k, double t, const bac_pose *pose)
{
    engine_body *b = &e->b[k];
    bac_body_shape(&b->body, t + b->phase, e->body_pos, e->body_w);
    bac_bodies_body *bb = &e->bb[k];
    memset(bb, 0, sizeof *bb);
    bb->first = b->first;
    bb->count = b->count;
    bb->motion = b->held ? BAC_BODIES_PRESCRIBED : BAC_BODIES_FREE;
    for (int i = 0; i < 3 && !b->held; i++)
        bb->centre[i] = pose->x[i] * e->length;
    for (size_t j = 0; j < b->count; j++) {
        double *p = e->pos + 3 * (b->first + j), *w = e->w + 3 * (b->first + j);
        if (b->held) {
            memcpy(p, e->body_pos + 3 * j, 3 * sizeof *p);
            memcpy(w, e->body_w + 3 * j, 3 * sizeof *w);
            continue;
        }
        bac_quat_rotate(pose->q, e->body_pos + 3 * j, p);
        bac_quat_rotate(pose->q, e->body_w + 3 * j, w);
        for (int i = 0; i < 3; i++)
            p[i] += bb->centre[i];
    }
}

/* The tracers' velocities (their poses' U; Omega 0): the background flow
 * and the blobs' at each point. */
static void tracer_rates(engine *e, const bac_pose *tr, double *vel)
{
    if (e->ntr == 0)
        return;
    for (size_t j = 0; j < e->ntr; j++)
        for (int i = 0; i < 3; i++)
            e->tr_pts[3 * j + i] = tr[j].x[i] * e->length;
    bac_flow_velocity(e->kernel, e->nblobs, e->pos, e->lambda, e->a, 1.0, e->ntr, e->tr_pts,
                      e->tr_u);
    for (size_t j = 0; j < e->ntr; j++) {
        const double *x = e->tr_pts + 3 * j;
        for (int i = 0; i < 3; i++) {
            double u = e->tr_u[3 * j + i];
            for (int k = 0; e->flow && k < 3; k++)
                u += e->grad[3 * i + k] * x[k];
            vel[6 * j + i] = u / e->length;
            vel[6 * j + 3 + i] = 0.0;
        }
    }
}

/* The smallest gap of the blobs as placed (the repulsion's forces into
 * e->rep on the way). */
static bac_steric_gap placed_gap(engine *e)
{
    bac_steric_gap g, w = {.gap = INFINITY, .kind = BAC_STERIC_GAP_NONE};
    bac_steric_forces(&e->law, e->a, e->nblobs, e->pos, e->nb, e->first, e->count, 0, e->rep,
                      &g);
    /* the wall for the free bodies only: a held body (the anchored colony)
     * sits on it by design, its lowest blobs within their radius of it
     * (the wall kernel damps them, docs/model.md section 10) */
    for (size_t k = 0; e->kernel && k < e->nb; k++)
        if (!e->b[k].held)
            bac_steric_wall(&e->law, e->a, e->pos, k, e->b[k].first, e->b[k].count, e->rep,
                            &w);
    if (w.kind != BAC_STERIC_GAP_NONE && (g.kind == BAC_STERIC_GAP_NONE || w.gap <= g.gap))
        g = w; /* of equal gaps the wall's, as steric.h keeps them */
    return g;
}

/* The smallest gap, and with the repulsion on its load on every free
 * body. */
static void repel(engine *e, double t)
{
    bac_steric_gap g = placed_gap(e);
    if (g.kind != BAC_STERIC_GAP_NONE && (e->gap.kind == BAC_STERIC_GAP_NONE || g.gap < e->gap.gap)) {
        e->gap = g;
        e->gap_t = t;
    }
    for (size_t k = 0; e->steric && k < e->nb; k++)
        if (!e->b[k].held)
            bac_steric_body_load(e->pos, e->rep, e->b[k].first, e->b[k].count, e->bb[k].centre,
                                 e->bb[k].force, e->bb[k].torque);
}

static bac_status rate_lab(engine *e, double t, const bac_pose *poses, double *vel,
                           bac_err *err)
{
    for (size_t k = 0; k < e->nb; k++)
        place(e, k, t, &poses[k]);
    bac_steric_gap was = e->gap;
    double was_t = e->gap_t;
    repel(e, t);
    bac_status st = bac_bodies_solve(e->bodies, e->nblobs, e->pos, e->w,
                                     e->flow ? e->grad : NULL, e->nb, e->bb, e->lambda, err);
    if (st) { /* a stage that could not be solved (retried shorter, or the end) */
        e->gap = was;
        e->gap_t = was_t;
        return st;
    }
    e->planar = 0;
    for (size_t k = 0; k < e->nb; k++)
        for (int i = 0; i < 3; i++) {
            vel[6 * k + i] = e->b[k].held ? 0.0 : e->bb[k].U[i] / e->length;
            vel[6 * k + 3 + i] = e->b[k].held ? 0.0 : e->bb[k].Omega[i];
        }
    tracer_rates(e, poses + e->nb, vel + 6 * e->nb);
    return BAC_OK;
}

static bac_status rate(void *ctx, double t, const bac_pose *poses, double *vel, bac_err *err)
{
    engine *e = ctx;
    return e->solver ? rate_body_frame(e, t, poses, vel, err) : rate_lab(e, t, poses, vel, err);
}

static bac_status check_body(const bac_evolve_body *b, size_t k, bac_err *err)
{
    if (!isfinite(b->phase))
        return bac_fail(err, BAC_EINPUT, "evolve: body %zu: phase must be finite, got %g",
                        k + 1, b->phase);
    double q[4];
    memcpy(q, b->start.q, sizeof q);
    if (bac_quat_normalise(q))
        return bac_fail(err, BAC_EINPUT, "evolve: body %zu: the start orientation is not a "
                                         "rotation (quaternion of length 0 or not finite)",
                        k + 1);
    for (int i = 0; i < 3; i++)
        if (!isfinite(b->start.x[i]))
            return bac_fail(err, BAC_EINPUT, "evolve: body %zu: the start centre is not finite",
                            k + 1);
    return BAC_OK;
}

static bac_status check(const bac_evolve_body *bodies, size_t nbodies, const bac_evolve_opts *o,
                        bac_err *err)
{
    if (nbodies < 1 || nbodies > BAC_EVOLVE_BODIES_MAX)
        return bac_fail(err, BAC_EINPUT, "evolve: bodies must be 1 to %d, got %zu",
                        BAC_EVOLVE_BODIES_MAX, nbodies);
    if (o->threads < 0 || o->threads > 1024)
        return bac_fail(err, BAC_EINPUT, "evolve: threads must be in [0, 1024], got %d",
                        o->threads);
    if (o->steps < 2 || o->steps > 100000)
        return bac_fail(err, BAC_EINPUT, "evolve: steps must be in [2, 100000], got %d",
                        o->steps);
    if (!(o->periods > 0.0) || !(o->periods <= 1e6))
        return bac_fail(err, BAC_EINPUT, "evolve: periods must be in (0, 1e6], got %g",
                        o->periods);
    if (o->ntracers > BAC_EVOLVE_TRACERS_MAX || (o->ntracers && !o->tracers))
        return bac_fail(err, BAC_EINPUT, "evolve: tracers must be at most %d, got %zu",
                        BAC_EVOLVE_TRACERS_MAX, o->ntracers);
    for (size_t j = 0; j < 3 * o->ntracers; j++)
        if (!isfinite(o->tracers[j]))
            return bac_fail(err, BAC_EINPUT, "evolve: tracer %zu's position is not finite",
                            j / 3 + 1);
    double tr = o->grad[0] + o->grad[4] + o->grad[8];
    for (int i = 0; i < 9; i++)
        if (!isfinite(o->grad[i]))
            return bac_fail(err, BAC_EINPUT, "evolve: the background flow is not finite");
    if (fabs(tr) > 1e-12 * (1.0 + fabs(o->grad[0]) + fabs(o->grad[4]) + fabs(o->grad[8])))
        return bac_fail(err, BAC_EINPUT, "evolve: the background flow's gradient has trace %g: "
                                         "not incompressible",
                        tr);
    for (size_t k = 0; k < nbodies; k++) {
        bac_status st = check_body(&bodies[k], k, err);
        if (st)
            return st;
    }
    return BAC_OK;
}

/* The wall's: a body's kind names it (the anchored colony), or the
 * caller asks for it (free bodies above the substrate). */
static bac_status choose_kernel(engine *e, const bac_evolve_opts *o, bac_err *err)
{
    const bac_mobility *wall = bac_mobility_with(BAC_MOB_HALF_SPACE, 0);
    int want_wall = o->above_wall;
    for (size_t k = 0; k < e->nb; k++)
        want_wall |= e->b[k].held || bac_body_kernel(&e->b[k].body) != NULL;
    for (size_t k = 0; k < e->nb; k++) {
        const bac_mobility *own = bac_body_kernel(&e->b[k].body);
        if (own && own != wall)
            return bac_fail(err, BAC_EINPUT, "evolve: body %zu needs the %s kernel, which the "
                                             "others cannot share",
                            k + 1, own->name);
    }
    e->kernel = want_wall ? wall : NULL;
    if (want_wall && !wall)
        return bac_fail(err, BAC_EINPUT, "evolve: no wall kernel is built in");
    /* above the wall only u = (G_xz z, G_yz z, 0), a shear along it, is
     * no-slip there: entries 2 and 5 of the row-major gradient */
    for (int i = 0; want_wall && i < 9; i++)
        if (i != 2 && i != 5 && o->grad[i] != 0.0)
            return bac_fail(err, BAC_EINPUT, "evolve: above the wall the background flow must "
                                             "be a shear along it, u = (a z, b z, 0): the "
                                             "gradient's entry (%d, %d) is %g",
                            i / 3 + 1, i % 3 + 1, o->grad[i]);
    return BAC_OK;
}

/* The bodies made, the lab arrays sized, the solver of the way chosen. */
static bac_status engine_plan(engine *e, const bac_evolve_opts *o, bac_err *err)
{
    size_t most = 0;
    double a = e->b[0].body.layout.blob_radius;
    for (size_t k = 0; k < e->nb; k++) {
        engine_body *b = &e->b[k];
        b->held = bac_body_held(&b->body) != NULL;
        b->count = (size_t)bac_body_blobs(&b->body);
        b->first = e->nblobs;
        e->nblobs += b->count;
        most = b->count > most ? b->count : most;
        if (fabs(b->body.layout.blob_radius - a) > 1e-12 * a)
            return bac_fail(err, BAC_EINPUT, "evolve: body %zu's blobs have radius %g h, body "
                                             "1's %g h: one radius for all",
                            k + 1, b->body.layout.blob_radius, a);
    }
    bac_status st = choose_kernel(e, o, err);
    if (st)
        return st;
    memcpy(e->grad, o->grad, sizeof e->grad);
    for (int i = 0; i < 9; i++)
        e->flow |= e->grad[i] != 0.0;
    e->planar = 1;
    e->a = a;
    e->ntr = o->ntracers;
    e->body_pos = malloc(6 * most * sizeof *e->body_pos);
    e->pos = malloc((9 * e->nblobs + 6 * e->ntr) * sizeof *e->pos);
    e->bb = calloc(e->nb, sizeof *e->bb);
    e->first = calloc(2 * e->nb, sizeof *e->first);
    e->rep = malloc(3 * e->nblobs * sizeof *e->rep);
    e->fb = o->frame ? calloc(e->nb, sizeof *e->fb) : NULL;
    if (!e->body_pos || !e->pos || !e->bb || !e->first || !e->rep || (o->frame && !e->fb))
        return bac_fail(err, BAC_ENOMEM, "evolve: out of memory for %zu blobs", e->nblobs);
    e->count = e->first + e->nb;
    for (size_t k = 0; k < e->nb; k++) {
        e->first[k] = e->b[k].first;
        e->count[k] = e->b[k].count;
    }
    bac_steric d;
    bac_steric_default(&d);
    e->law = o->steric; /* its fields left 0: the defaults (the cutoff 20 ranges) */
    if (e->law.strength == 0.0)
        e->law.strength = d.strength;
    if (e->law.range == 0.0)
        e->law.range = d.range;
    if (e->law.cutoff == 0.0)
        e->law.cutoff = e->law.contact + 20.0 * e->law.range;
    if ((st = bac_steric_check(&e->law, err)))
        return st;
    e->steric = !o->no_steric;
    e->gap.kind = BAC_STERIC_GAP_NONE;
    e->gap.gap = INFINITY;
    e->body_w = e->body_pos + 3 * most;
    e->w = e->pos + 3 * e->nblobs;
    e->lambda = e->w + 3 * e->nblobs;
    e->tr_pts = e->lambda + 3 * e->nblobs;
    e->tr_u = e->tr_pts + 3 * e->ntr;
    int shortcut = e->nb == 1 && !e->kernel && !e->flow && !e->b[0].held && !o->lab_frame &&
                   e->ntr == 0 && !(o->frame && o->frame_forces) && !o->matrix_free;
    if (shortcut) {
        e->solver = bac_solver_new(e->nblobs, a, 1.0, err);
        if (e->solver)
            bac_solver_set_blocks(e->solver, bac_body_block(&e->b[0].body));
        return e->solver ? BAC_OK : BAC_ENOMEM;
    }
    int block = bac_body_block(&e->b[0].body); /* a rod's blobs, if every body's */
    for (size_t k = 1; k < e->nb; k++)
        block = bac_body_block(&e->b[k].body) == block ? block : 0;
    e->bodies = o->matrix_free ? bac_bodies_new_cg(e->nblobs, e->nb, a, 1.0, 1e-10, block, err)
                               : bac_bodies_new(e->nblobs, e->nb, a, 1.0, err);
    if (!e->bodies)
        return BAC_ENOMEM;
    bac_bodies_set_kernel(e->bodies, e->kernel);
    return BAC_OK;
}

static void engine_free(engine *e)
{
    bac_solver_free(e->solver);
    bac_bodies_free(e->bodies);
    free(e->body_pos);
    free(e->pos);
    free(e->bb);
    free(e->first);
    free(e->rep);
    free(e->fb);
    for (size_t k = 0; e->b && k < e->nb; k++)
        bac_body_free(&e->b[k].body);
    free(e->b);
}

static bac_status engine_init(engine *e, const bac_evolve_body *bodies, size_t nb,
                              const bac_evolve_opts *o, bac_err *err)
{
    memset(e, 0, sizeof *e);
    e->b = calloc(nb, sizeof *e->b);
    if (!e->b)
        return bac_fail(err, BAC_ENOMEM, "evolve: out of memory for %zu bodies", nb);
    for (size_t k = 0; k < nb; k++) {
        bac_status st = bac_body_init(&e->b[k].body, &bodies[k].scene, err);
        if (st) {
            memset(&e->b[k].body, 0, sizeof e->b[k].body); /* nothing of it to free */
            return st;
        }
        e->nb = k + 1;
        e->b[k].phase = bodies[k].phase;
    }
    e->length = bac_body_length(&e->b[0].body);
    return engine_plan(e, o, err);
}

static bac_status result_alloc(bac_evolve_result *out, size_t nbodies, size_t ntr,
                               size_t nrows, bac_err *err)
{
    out->nbodies = nbodies;
    out->ntracers = ntr;
    out->nrows = nrows;
    out->t = malloc(nrows * sizeof *out->t);
    out->pose = malloc(nrows * nbodies * sizeof *out->pose);
    out->tracer = ntr ? malloc(3 * nrows * ntr * sizeof *out->tracer) : NULL;
    if (!out->t || !out->pose || (ntr && !out->tracer)) {
        bac_evolve_result_free(out);
        return bac_fail(err, BAC_ENOMEM, "evolve: out of memory for %zu output times", nrows);
    }
    return BAC_OK;
}

/* The state at output row r into the result: the bodies' poses, the
 * tracers' points. */
static void record(bac_evolve_result *out, size_t r, const bac_pose *state)
{
    memcpy(out->pose + r * out->nbodies, state, out->nbodies * sizeof *state);
    for (size_t j = 0; j < out->ntracers; j++)
        memcpy(out->tracer + 3 * (r * out->ntracers + j), state[out->nbodies + j].x,
               3 * sizeof(double));
}

/* The start is checked by one rate call there: bodies through the wall,
 * or blobs of two bodies (or of a body and the wall) that overlap, are bad
 * input; later, a blob through the wall is a failure of the integration
 * (the repulsion did not keep it off, or was off), at its time. */
static bac_status check_start(engine *e, const bac_pose *state, bac_err *err)
{
    for (size_t j = 0; e->kernel && j < e->ntr; j++) /* the fluid is above the wall */
        if (!(state[e->nb + j].x[2] >= 0.0))
            return bac_fail(err, BAC_EINPUT, "evolve: tracer %zu starts below the wall, at "
                                             "z = %g L_c",
                            j + 1, state[e->nb + j].x[2]);
    double *vel = malloc(6 * (e->nb + e->ntr) * sizeof *vel);
    if (!vel)
        return bac_fail(err, BAC_ENOMEM, "evolve: out of memory");
    bac_err inner;
    bac_status st = rate(e, 0.0, state, vel, &inner);
    free(vel);
    if (st)
        return bac_fail(err, st, "evolve: at the start: %s", inner.msg);
    if (e->gap.kind != BAC_STERIC_GAP_NONE && e->gap.gap < 0.0) {
        char where[160];
        return bac_fail(err, BAC_EINPUT, "evolve: at the start the bodies overlap: a gap of %s",
                        bac_steric_gap_text(&e->gap, where, sizeof where));
    }
    return BAC_OK;
}

/* The smallest gap on the path: at the state of output row r (a step's
 * stages are not on it), kept in the result. */
static void path_gap(engine *e, bac_evolve_result *out, size_t r, const bac_pose *state)
{
    if (e->nb == 1 && !e->kernel)
        return;
    for (size_t k = 0; k < e->nb; k++)
        place(e, k, out->t[r], &state[k]);
    bac_steric_gap g = placed_gap(e);
    if (g.kind != BAC_STERIC_GAP_NONE &&
        (out->path_gap.kind == BAC_STERIC_GAP_NONE || g.gap < out->path_gap.gap)) {
        out->path_gap = g;
        out->path_gap_t = out->t[r];
    }
}

/* The scene at output row r to the caller's frame callback: the bodies
 * placed at the state, with the forces of a solve there if asked. */
static bac_status show(engine *e, const bac_evolve_opts *o, const bac_evolve_result *out,
                       size_t r, const bac_pose *state, bac_err *err)
{
    double t = out->t[r];
    if (o->frame_forces) {
        double *vel = malloc(6 * (e->nb + e->ntr) * sizeof *vel);
        if (!vel)
            return bac_fail(err, BAC_ENOMEM, "evolve: out of memory");
        bac_status st = rate_lab(e, t, state, vel, err);
        free(vel);
        if (st)
            return st;
    } else {
        for (size_t k = 0; k < e->nb; k++)
            place(e, k, t, &state[k]);
    }
    for (size_t k = 0; k < e->nb; k++)
        e->fb[k] = (bac_evolve_frame_body){.body = &e->b[k].body, .time = t + e->b[k].phase,
                                           .first = e->b[k].first, .count = e->b[k].count,
                                           .held = e->b[k].held};
    bac_evolve_frame f = {.row = r, .t = t, .nbodies = e->nb, .pose = state, .bodies = e->fb,
                          .nblobs = e->nblobs, .pos = e->pos,
                          .force = o->frame_forces ? e->lambda : NULL, .blob_radius = e->a,
                          .length = e->length, .grad = e->grad, .kernel = e->kernel,
                          .ntracers = out->ntracers,
                          .tracer = out->tracer ? out->tracer + 3 * r * out->ntracers : NULL};
    return o->frame(o->frame_ctx, &f, err);
}

/* Integrate the state from row 0 to the last; the rows reached are kept
 * on failure (out->nrows says how many). */
static bac_status integrate(engine *e, const bac_evolve_opts *o, bac_pose *state,
                            bac_evolve_result *out, bac_err *err)
{
    bac_integrator_opts io = {.method = o->method, .dt = 1.0 / o->steps, .tol = o->tol,
                              .dt_min = 1e-9 / o->steps};
    bac_integrator *in;
    bac_status st = bac_integrator_new(&io, e->nb + e->ntr, rate, e, &in, err);
    if (st)
        return st;
    double t = 0.0, t_end = out->t[out->nrows - 1];
    size_t r = 1;
    bac_err inner;
    out->path_gap.kind = BAC_STERIC_GAP_NONE;
    out->path_gap.gap = INFINITY;
    path_gap(e, out, 0, state);
    bac_status shown = o->frame ? show(e, o, out, 0, state, err) : BAC_OK;
    for (; r < out->nrows && !st && !shown; r++) {
        st = bac_integrator_advance(in, &t, out->t[r], state, &inner);
        record(out, r, state);
        if (!st)
            path_gap(e, out, r, state);
        if (o->progress)
            o->progress(o->progress_ctx, t, t_end);
        if (!st && o->frame)
            shown = show(e, o, out, r, state, err);
    }
    if (st) /* what failed inside a step is the integration's failure */
        bac_fail(err, BAC_ENUM, "evolve: at t = %g T: %s", t, inner.msg);
    out->nrows = st ? r - 1 : shown ? r : out->nrows;
    out->stats = bac_integrator_stats_of(in);
    bac_integrator_free(in);
    return st ? BAC_ENUM : shown;
}

/* The start: every body's pose (normalised), then every tracer's point. */
static bac_pose *start_state(const bac_evolve_body *bodies, size_t nb, const bac_evolve_opts *o,
                             bac_err *err)
{
    bac_pose *state = malloc((nb + o->ntracers) * sizeof *state);
    if (!state) {
        bac_fail(err, BAC_ENOMEM, "evolve: out of memory for %zu tracers", o->ntracers);
        return NULL;
    }
    for (size_t k = 0; k < nb; k++) {
        state[k] = bodies[k].start;
        bac_quat_normalise(state[k].q);
    }
    for (size_t j = 0; j < o->ntracers; j++)
        state[nb + j] = (bac_pose){{o->tracers[3 * j], o->tracers[3 * j + 1],
                                    o->tracers[3 * j + 2]},
                                   {1, 0, 0, 0}};
    return state;
}

bac_status bac_evolve_run(const bac_evolve_body *bodies, size_t nbodies,
                          const bac_evolve_opts *opts, bac_evolve_result *out, bac_err *err)
{
    memset(out, 0, sizeof *out);
    bac_status st = check(bodies, nbodies, opts, err);
    if (st)
        return st;
    engine e;
    st = engine_init(&e, bodies, nbodies, opts, err);
    size_t nrows = (size_t)ceil(opts->periods * opts->steps * (1.0 - 1e-12)) + 1;
    bac_pose *state = st ? NULL : start_state(bodies, nbodies, opts, err);
    if (!st && !state)
        st = BAC_ENOMEM;
    if (!st)
        st = result_alloc(out, nbodies, opts->ntracers, nrows, err);
    if (!st) {
        for (size_t r = 0; r < nrows; r++)
            out->t[r] = r + 1 == nrows ? opts->periods : (double)r / opts->steps;
        record(out, 0, state);
        st = check_start(&e, state, err);
    }
    if (!st) {
        out->length = e.length;
        out->blobs = (int)e.nblobs;
        int blas_saved = bac_blas_get_threads(), omp_saved = omp_get_max_threads();
        int nt = opts->threads > 0 ? opts->threads : omp_saved;
        bac_blas_set_threads(nt);
        omp_set_num_threads(nt);
        out->threads = nt;
        double t0 = bac_clock_seconds();
        st = integrate(&e, opts, state, out, err);
        out->seconds = bac_clock_seconds() - t0;
        omp_set_num_threads(omp_saved);
        bac_blas_set_threads(blas_saved);
        out->planar = e.planar;
        out->wall = e.kernel != NULL;
        out->min_gap = e.gap;
        out->min_gap_t = e.gap_t;
        out->unknowns = (e.planar ? 2 : 3) * (int)e.nblobs;
    } else {
        bac_evolve_result_free(out);
    }
    free(state);
    engine_free(&e);
    return st;
}

void bac_evolve_result_free(bac_evolve_result *r)
{
    if (!r)
        return;
    free(r->t);
    free(r->pose);
    free(r->tracer);
    r->t = NULL;
    r->pose = NULL;
    r->tracer = NULL;
}
