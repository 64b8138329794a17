/*
 * sweep_row.c: one row of a sweep (src/study/sweep.h): its scene from the
 * plan, its period (or, with optimize, its N_lambda optimum) computed, its
 * values put in the plan's columns in order, and the row formatted as the
 * CSV line sweep.csv holds (a row in time: sweep_evolve.c). Which rows
 * run, in what order, and where the line goes is the caller's. Nothing
 * prints.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/body.h"
#include "model/kinds.h"
#include "period/period.h"
#include "period/quantity.h"
#include "period/rft.h"
#include "study/optimize.h"
#include "study/sweep.h"

/* The next column's value (empty: an empty field). */
static void put(bac_sweep_row *r, double v)
{
    if (r->ncols < BAC_SWEEP_COLS_MAX) {
        r->empty[r->ncols] = 0;
        r->v[r->ncols++] = v;
    }
}

static void put_empty(bac_sweep_row *r)
{
    if (r->ncols < BAC_SWEEP_COLS_MAX) {
        r->empty[r->ncols] = 1;
        r->v[r->ncols++] = NAN;
    }
}

/* The quantity table's numbers reported in want (period/quantity.h), in
 * table order: the columns bac_quantity_keys names. */
static void put_quantities(bac_sweep_row *r, unsigned want, const bac_period *p)
{
    int n;
    const bac_quantity *q = bac_quantities(&n);
    for (int i = 0; i < n; i++) {
        if (!q[i].value || (q[i].in & want) != want)
            continue;
        double v = q[i].value(p);
        if (bac_quantity_absent(&q[i], p, v))
            put_empty(r);
        else
            put(r, v);
    }
}

/* The first columns of every row: its number and its colony. */
static void put_scene(bac_sweep_row *r, long row, const bac_scene *sc)
{
    put(r, (double)row);
    put(r, sc->nrods);
    put(r, bac_rods_of(sc)->aspect);
    put(r, bac_sliding_of(sc)->amplitude);
}

/* The columns after the body's own: the swept harmonic's amplitude and
 * phase, and dtheta, R_circle of the period p when the plan's rows can
 * turn; then the words (quality, body). */
static void put_tail(const bac_sweep_plan *plan, long row, const bac_scene *sc,
                     const bac_period *p, bac_sweep_row *r)
{
    if (plan->harmonic) {
        double c, ph;
        bac_sweep_plan_harmonic(plan, row, &c, &ph);
        put(r, c);
        put(r, ph);
    }
    if (plan->turning && p && !plan->held) /* dtheta, R_circle (empty: straight) */
        put_quantities(r, BAC_IN_SWEEP_TURN, p);
    const bac_param *qp = bac_param_find("quality");
    const bac_body_kind *k = bac_scene_body_kind(sc);
    char q[32];
    snprintf(r->quality, sizeof r->quality, "%s",
             bac_choice_word(qp->choices, sc->quality, q, sizeof q));
    r->body = k ? k->name : "?";
    if (!plan->legacy) { /* their values: the quality's number, the body's none */
        put(r, sc->quality);
        put_empty(r);
    }
}

/* The layout's columns and the period's wall time. */
static void put_layout(bac_sweep_row *r, const bac_period *p)
{
    put(r, p->samples);
    put(r, p->layout.blobs_per_rod);
    put(r, p->layout.blob_radius);
    put(r, p->layout.blob_spacing);
    put(r, p->wall_seconds);
}

/* optimize: the row's optimum over N_lambda. */
static bac_status optimum_row(const bac_sweep_plan *plan, const bac_scene *sc, long row,
                              bac_sweep_row *r, bac_err *err)
{
    bac_optimum o;
    bac_optimize_opts oo;
    bac_optimize_opts_default(&oo);
    oo.speed = plan->optimize != 2; /* 2: eta only */
    bac_err e;
    bac_status st = bac_optimize(sc, &oo, &o, &e);
    if (st)
        return bac_fail(err, st, "row %ld (nrods %d, aspect %g, amplitude %g): %s", row,
                        sc->nrods, bac_rods_of(sc)->aspect, bac_sliding_of(sc)->amplitude, e.msg);
    put_scene(r, row, sc);
    put(r, o.nlambda_eta_max);
    put(r, o.eta_max);
    if (oo.speed) {
        put(r, o.nlambda_speed_max);
        put(r, o.U_swim_at_speed_max);
    } else { /* not asked: empty fields, not numbers */
        put_empty(r);
        put_empty(r);
    }
    put(r, o.evaluations);
    put(r, o.coarse_evaluations);
    put(r, o.seconds_coarse);
    put(r, o.seconds_refine);
    put_tail(plan, row, sc, NULL, r);
    return BAC_OK;
}

/* The anchored colony's row: its pumping, power and the anchor's load. */
static void held_row(const bac_sweep_plan *plan, const bac_scene *sc, const bac_period *p,
                     long row, bac_sweep_row *r)
{
    put_scene(r, row, sc);
    put(r, sc->nlambda);
    put(r, bac_scene_get(sc, "wall-gap"));
    const double v[] = {p->Q_mean, p->Q_amplitude, p->P_swim,  p->epsilon,
                        p->F_anchor_max, p->T_anchor_max, p->S_max};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        put(r, v[i]);
    put_layout(r, p);
    put_tail(plan, row, sc, p, r);
}

/* The free body's row: the period's numbers and the colony's RFT U1
 * (empty for a body without rods). */
static void free_row(const bac_sweep_plan *plan, const bac_scene *sc, const bac_period *p,
                     long row, int rods, double u1_rft, bac_sweep_row *r)
{
    put_scene(r, row, sc);
    put(r, sc->nlambda);
    put_quantities(r, BAC_IN_SWEEP, p); /* the header's */
    put_layout(r, p);
    if (rods)
        put(r, u1_rft);
    else
        put_empty(r);
    put_tail(plan, row, sc, p, r);
}

/* The period's row; the period kept in series when the plan asks. */
static bac_status period_row(const bac_sweep_plan *plan, const bac_scene *sc, long row,
                             bac_sweep_row *r, bac_period *series, int *kept, bac_err *err)
{
    bac_period p;
    bac_err e;
    double u1_rft = NAN;
    bac_status st = bac_period_compute(sc, NULL, &p, &e);
    int rods = st == BAC_OK && !p.held && (bac_scene_body_kind(sc)->flags & BAC_KIND_RODS);
    if (rods && (st = bac_rft_u1(sc, p.samples, BAC_RFT_RATIO, p.theta, NULL, NULL, &u1_rft, &e)))
        bac_period_free(&p);
    if (st)
        return bac_fail(err, st, "row %ld (nrods %d, aspect %g, amplitude %g, nlambda %g): %s",
                        row, sc->nrods, bac_rods_of(sc)->aspect, bac_sliding_of(sc)->amplitude,
                        sc->nlambda, e.msg);
    if (p.held)
        held_row(plan, sc, &p, row, r);
    else
        free_row(plan, sc, &p, row, rods, u1_rft, r);
    if (series && plan->series && plan->series[row]) {
        *series = p;
        *kept = 1;
    } else {
        bac_period_free(&p);
    }
    return BAC_OK;
}

/* Row `row` into out: a period (series, kept: bac_sweep_row_compute's) or
 * in time (run: bac_sweep_row_compute_run's). */
static bac_status row_compute(const bac_sweep_plan *plan, long row, bac_sweep_row *out,
                              bac_period *series, bac_evolve_result *run, int *kept,
                              bac_err *err)
{
    if (kept)
        *kept = 0;
    if (row < 0 || row >= plan->total)
        return bac_fail(err, BAC_EINPUT, "sweep: row %ld is not in the sweep (0 to %ld)", row,
                        plan->total - 1);
    memset(out, 0, sizeof *out);
    out->row = row;
    bac_scene sc = bac_sweep_plan_scene(plan, row);
    bac_status st;
    if (plan->evolve) { /* in time (sweep_evolve.c), then the harmonic and the words */
        int keep = run && kept && plan->series && plan->series[row];
        if (!(st = bac_sweep_evolve_row(plan, &sc, row, out, keep ? run : NULL, err))) {
            put_tail(plan, row, &sc, NULL, out);
            if (keep)
                *kept = 1;
        }
    } else {
        st = plan->optimize ? optimum_row(plan, &sc, row, out, err)
                            : period_row(plan, &sc, row, out, kept ? series : NULL, kept, err);
    }
    if (!st && out->ncols != plan->ncols) { /* the writer and the header disagree */
        if (kept && *kept) {
            if (plan->evolve)
                bac_evolve_result_free(run);
            else
                bac_period_free(series);
            *kept = 0;
        }
        return bac_fail(err, BAC_EINPUT, "sweep: row %ld has %d values for the %d columns",
                        row, out->ncols, plan->ncols);
    }
    return st;
}

bac_status bac_sweep_row_compute(const bac_sweep_plan *plan, long row, bac_sweep_row *out,
                                 bac_period *series, int *kept, bac_err *err)
{
    return row_compute(plan, row, out, plan->evolve ? NULL : series, NULL, kept, err);
}

bac_status bac_sweep_row_compute_run(const bac_sweep_plan *plan, long row, bac_sweep_row *out,
                                     bac_evolve_result *run, int *kept, bac_err *err)
{
    return row_compute(plan, row, out, NULL, plan->evolve ? run : NULL, kept, err);
}

int bac_sweep_row_format(const bac_sweep_plan *plan, const bac_sweep_row *r, char *line,
                         size_t cap)
{
    size_t n = 0;
    for (int i = 0; i < r->ncols && i < plan->ncols; i++) {
        size_t room = n < cap ? cap - n : 0;
        char *at = n < cap ? line + n : NULL;
        const char *sep = i ? "," : "";
        double v = r->v[i];
        int k;
        if (plan->cols[i].format == BAC_SWEEP_WORD)
            k = snprintf(at, room, "%s%s", sep,
                         plan->cols[i].role == BAC_SWEEP_STATUS      ? r->status
                         : strcmp(plan->cols[i].name, "body") ? r->quality
                                                              : r->body);
        else if (r->empty[i])
            k = snprintf(at, room, "%s", sep);
        else if (plan->cols[i].format == BAC_SWEEP_INT)
            k = snprintf(at, room, "%s%ld", sep, (long)v);
        else if (plan->cols[i].format == BAC_SWEEP_PARAM)
            k = snprintf(at, room, "%s%.12g", sep, v);
        else if (plan->cols[i].format == BAC_SWEEP_SHORT)
            k = snprintf(at, room, "%s%.6g", sep, v);
        else
            k = snprintf(at, room, "%s%.17g", sep, v);
        n += (size_t)k;
    }
    size_t room = n < cap ? cap - n : 0;
    n += (size_t)snprintf(n < cap ? line + n : NULL, room, "\n");
    return (int)n;
}
