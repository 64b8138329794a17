/*
 * evolve.c: a scene of bodies integrated in time, see evolve.h.
 *
 * The rate of one free body in free space: its shape at its own time
 * t + phase (model/body.h, body frame), the free-swimmer solve there
 * (core/solver.h: the body frame's U and Omega), and the pose turns them
 * into the lab's. The solver is planned once; a rate call allocates
 * nothing.
 */
#include "evolve/evolve.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/bac_clock.h"
#include "core/solver.h"
#include "model/body.h"

typedef struct {
    bac_body body;
    bac_solver *solver;
    double *pos, *w; /* 3 nblobs each */
    double phase;
    double length;   /* L_c in h */
    int nblobs;
    int planar;      /* every solve so far planar */
} engine;

void bac_evolve_opts_default(bac_evolve_opts *opts)
{
    memset(opts, 0, sizeof *opts);
    opts->method = BAC_INTEGRATOR_RK4;
    opts->steps = 48;
    opts->periods = 1.0;
    opts->tol = 1e-8;
}

static bac_status rate(void *ctx, double t, const bac_pose *poses, double *vel, bac_err *err)
{
    engine *e = ctx;
    bac_body_shape(&e->body, t + e->phase, e->pos, e->w);
    bac_rigid r;
    bac_status st = bac_solver_solve(e->solver, (size_t)e->nblobs, e->pos, e->w, &r, err);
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

static bac_status check(const bac_evolve_body *bodies, size_t nbodies, const bac_evolve_opts *o,
                        bac_err *err)
{
    if (nbodies != 1)
        return bac_fail(err, BAC_EINPUT,
                        "evolve: %zu bodies: several bodies need the coupled lab-frame solve "
                        "(docs/model.md section 13), not built yet; one body for now",
                        nbodies);
    if (o->steps < 2 || o->steps > 100000)
        return bac_fail(err, BAC_EINPUT, "evolve: steps must be in [2, 100000], got %d",
                        o->steps);
    if (!(o->periods > 0.0) || !(o->periods <= 1e6))
        return bac_fail(err, BAC_EINPUT, "evolve: periods must be in (0, 1e6], got %g",
                        o->periods);
    if (!isfinite(bodies[0].phase))
        return bac_fail(err, BAC_EINPUT, "evolve: phase must be finite, got %g",
                        bodies[0].phase);
    double q[4];
    memcpy(q, bodies[0].start.q, sizeof q);
    if (bac_quat_normalise(q))
        return bac_fail(err, BAC_EINPUT, "evolve: the start orientation is not a rotation "
                                         "(quaternion of length 0 or not finite)");
    for (int i = 0; i < 3; i++)
        if (!isfinite(bodies[0].start.x[i]))
            return bac_fail(err, BAC_EINPUT, "evolve: the start centre is not finite");
    return BAC_OK;
}

static bac_status engine_init(engine *e, const bac_evolve_body *b, bac_err *err)
{
    memset(e, 0, sizeof *e);
    bac_status st = bac_body_init(&e->body, &b->scene, err);
    if (st) {
        memset(&e->body, 0, sizeof e->body); /* nothing of it to free */
        return st;
    }
    if (bac_body_held(&e->body) || bac_body_kernel(&e->body))
        return bac_fail(err, BAC_EINPUT,
                        "evolve: this body is held or needs its own kernel (the anchored "
                        "colony above the wall): the wall needs the coupled lab-frame solve "
                        "(docs/model.md section 13), not built yet");
    e->phase = b->phase;
    e->length = bac_body_length(&e->body);
    e->nblobs = bac_body_blobs(&e->body);
    e->planar = 1;
    e->solver = bac_solver_new((size_t)e->nblobs, e->body.layout.blob_radius, 1.0, err);
    if (!e->solver)
        return BAC_ENOMEM;
    bac_solver_set_blocks(e->solver, bac_body_block(&e->body));
    e->pos = malloc(6 * (size_t)e->nblobs * sizeof *e->pos);
    if (!e->pos)
        return bac_fail(err, BAC_ENOMEM, "evolve: out of memory for %d blobs", e->nblobs);
    e->w = e->pos + 3 * e->nblobs;
    return BAC_OK;
}

static void engine_free(engine *e)
{
    bac_solver_free(e->solver);
    free(e->pos);
    bac_body_free(&e->body);
}

static bac_status result_alloc(bac_evolve_result *out, size_t nbodies, size_t nrows,
                               bac_err *err)
{
    out->nbodies = nbodies;
    out->nrows = nrows;
    out->t = malloc(nrows * sizeof *out->t);
    out->pose = malloc(nrows * nbodies * sizeof *out->pose);
    if (!out->t || !out->pose) {
        bac_evolve_result_free(out);
        return bac_fail(err, BAC_ENOMEM, "evolve: out of memory for %zu output times", nrows);
    }
    return BAC_OK;
}

/* Integrate from row 0 (filled) to the last; the rows reached are kept on
 * failure (out->nrows says how many). */
static bac_status integrate(engine *e, const bac_evolve_opts *o, bac_evolve_result *out,
                            bac_err *err)
{
    bac_integrator_opts io = {.method = o->method, .dt = 1.0 / o->steps, .tol = o->tol,
                              .dt_min = 1e-9 / o->steps};
    bac_integrator *in;
    bac_status st = bac_integrator_new(&io, out->nbodies, rate, e, &in, err);
    if (st)
        return st;
    bac_pose p = out->pose[0];
    double t = 0.0, t_end = out->t[out->nrows - 1];
    size_t r = 1;
    for (; r < out->nrows && !st; r++) {
        st = bac_integrator_advance(in, &t, out->t[r], &p, err);
        out->pose[r] = p;
        if (o->progress)
            o->progress(o->progress_ctx, t, t_end);
    }
    out->nrows = st ? r - 1 : out->nrows;
    out->stats = bac_integrator_stats_of(in);
    bac_integrator_free(in);
    return st;
}

bac_status bac_evolve_run(const bac_evolve_body *bodies, size_t nbodies,
                          const bac_evolve_opts *opts, bac_evolve_result *out, bac_err *err)
{
    memset(out, 0, sizeof *out);
    bac_status st = check(bodies, nbodies, opts, err);
    if (st)
        return st;
    engine e;
    st = engine_init(&e, &bodies[0], err);
    size_t nrows = (size_t)ceil(opts->periods * opts->steps * (1.0 - 1e-12)) + 1;
    if (!st)
        st = result_alloc(out, nbodies, nrows, err);
    if (st) {
        engine_free(&e);
        return st;
    }
    for (size_t r = 0; r < nrows; r++)
        out->t[r] = r + 1 == nrows ? opts->periods : (double)r / opts->steps;
    out->pose[0] = bodies[0].start;
    bac_quat_normalise(out->pose[0].q);
    out->length = e.length;
    out->blobs = e.nblobs;
    double t0 = bac_clock_seconds();
    st = integrate(&e, opts, out, err);
    out->seconds = bac_clock_seconds() - t0;
    out->planar = e.planar;
    out->unknowns = (e.planar ? 2 : 3) * e.nblobs;
    engine_free(&e);
    return st;
}

void bac_evolve_result_free(bac_evolve_result *r)
{
    if (!r)
        return;
    free(r->t);
    free(r->pose);
    r->t = NULL;
    r->pose = NULL;
}
