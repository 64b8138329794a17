/*
 * sweep_evolve.c: a sweep's rows in time (src/study/sweep.h, spec->evolve;
 * docs/commands.md "sweep"): each row's one body integrated from its start
 * (src/evolve/evolve.h) and its summary put in the plan's columns, from
 * the library's per-period numbers (src/evolve/periods.h), the same
 * doubles `bacillaria evolve` writes to summary.json and periods.csv; and
 * every row's start checked before any row runs. Nothing prints.
 *
 * A row's run that fails numerically (BAC_ENUM: a blob through the wall,
 * a factorisation that fails) is a result: status "failed", the time
 * reached, the work done, every summary column empty (never a number).
 * Any other failure (memory, bad input the start check let through) is
 * the call's.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "evolve/evolve.h"
#include "evolve/periods.h"
#include "model/body.h"
#include "model/kinds.h"
#include "study/sweep.h"

static void put(bac_sweep_row *r, double v, int empty)
{
    if (r->ncols < BAC_SWEEP_COLS_MAX) {
        r->empty[r->ncols] = (unsigned char)empty;
        r->v[r->ncols++] = empty ? NAN : v;
    }
}

/* The row's body and its options: the plan's, the start the row's. */
static void row_body(const bac_sweep_plan *plan, const bac_scene *sc, long row,
                     bac_evolve_body *b, bac_evolve_opts *o)
{
    *b = (bac_evolve_body){.scene = *sc, .start = bac_sweep_plan_start(plan, row),
                           .phase = plan->ev.phase};
    *o = plan->ev.opts;
    o->progress = NULL;
    o->frame = NULL;
    o->ntracers = 0;
    o->tracers = NULL;
}

/* The row's words and what names it in messages. */
static void row_name(const bac_sweep_plan *plan, const bac_scene *sc, long row, char *buf,
                     size_t cap)
{
    int n = snprintf(buf, cap, "row %ld (nrods %d, aspect %g, amplitude %g, nlambda %g", row,
                     sc->nrods, bac_rods_of(sc)->aspect, bac_sliding_of(sc)->amplitude,
                     sc->nlambda);
    if (plan->ev.opts.above_wall && n > 0 && (size_t)n < cap)
        n += snprintf(buf + n, cap - (size_t)n, ", height %g",
                      bac_sweep_plan_start(plan, row).x[2]);
    if (n > 0 && (size_t)n < cap)
        snprintf(buf + n, cap - (size_t)n, ")");
}

/* The columns after the scene's (the header's order, sweep.c). */
static void put_run(const bac_sweep_plan *plan, const bac_evolve_result *res, int failed,
                    bac_sweep_row *r)
{
    int steps = plan->ev.opts.steps;
    put(r, res->nrows ? res->t[res->nrows - 1] : 0.0, 0); /* t_end */
    double v[3] = {NAN, NAN, NAN}, turn = NAN;
    if (!failed) {
        bac_evolve_mean_velocity(res, steps, 0, v);
        turn = bac_evolve_mean_turn(res, steps, 0);
    }
    for (int i = 0; i < 3; i++)
        put(r, v[i], failed);
    put(r, turn, failed);
    if (plan->ev.opts.above_wall) {
        bac_evolve_settled s = {.height = NAN};
        if (!failed)
            bac_evolve_settle(res, steps, 0, &s);
        put(r, s.height, failed);
        put(r, s.height_drift, failed);
        put(r, s.tilt, failed);
        put(r, s.tilt_drift, failed);
        put(r, res->min_gap.gap, failed);
        put(r, res->min_gap_t, failed);
    }
    put(r, (double)res->stats.steps, 0);
    put(r, (double)res->stats.rates, 0);
    put(r, res->seconds, 0);
}

bac_status bac_sweep_evolve_row(const bac_sweep_plan *plan, const bac_scene *sc, long row,
                                bac_sweep_row *r, bac_evolve_result *keep, bac_err *err)
{
    bac_evolve_body b;
    bac_evolve_opts o;
    row_body(plan, sc, row, &b, &o);
    bac_evolve_result res;
    bac_err e;
    char name[256];
    bac_status st = bac_evolve_run(&b, 1, &o, &res, &e);
    row_name(plan, sc, row, name, sizeof name);
    if (st && st != BAC_ENUM) {
        bac_evolve_result_free(&res);
        return bac_fail(err, st, "%s: %s", name, e.msg);
    }
    int failed = st == BAC_ENUM;
    r->status = failed ? "failed" : "ok";
    if (failed)
        snprintf(r->failure, sizeof r->failure, "%s: %s", name, e.msg);
    put(r, (double)row, 0);
    put(r, sc->nrods, 0);
    put(r, bac_rods_of(sc)->aspect, 0);
    put(r, bac_sliding_of(sc)->amplitude, 0);
    put(r, sc->nlambda, 0);
    if (plan->ev.opts.above_wall)
        put(r, b.start.x[2], 0);
    put(r, NAN, 1); /* status: the word */
    put_run(plan, &res, failed, r);
    if (keep)
        *keep = res; /* the caller's now */
    else
        bac_evolve_result_free(&res);
    return BAC_OK;
}

/* The start check's frame callback: called at row 0 only once the start
 * has passed every check; it stops the run there. */
static bac_status stop_at_start(void *ctx, const bac_evolve_frame *f, bac_err *err)
{
    (void)f;
    *(int *)ctx = 1;
    return bac_fail(err, BAC_EIO, "sweep: the start checked");
}

bac_status bac_sweep_plan_check_starts(const bac_sweep_plan *plan, bac_err *err)
{
    for (long row = 0; plan->evolve && row < plan->total; row++) {
        if (!bac_sweep_plan_mine(plan, row))
            continue;
        bac_scene sc = bac_sweep_plan_scene(plan, row);
        bac_evolve_body b;
        bac_evolve_opts o;
        row_body(plan, &sc, row, &b, &o);
        int passed = 0;
        o.frame = stop_at_start;
        o.frame_ctx = &passed;
        bac_evolve_result res;
        bac_err e;
        bac_status st = bac_evolve_run(&b, 1, &o, &res, &e);
        bac_evolve_result_free(&res);
        if (passed)
            continue;
        char name[256];
        row_name(plan, &sc, row, name, sizeof name);
        return bac_fail(err, st ? st : BAC_EINPUT, "%s: %s", name, st ? e.msg : "not checked");
    }
    return BAC_OK;
}
