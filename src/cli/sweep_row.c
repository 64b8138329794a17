/*
 * sweep_row.c: one row of a sweep (src/cli/sweep.h): its scene from the
 * plan, its period (or, with --optimize, its N_lambda optimum) computed,
 * formatted as one CSV line, its time series written when --series asks,
 * and the line appended to the CSV whole (one write(2) on an O_APPEND file,
 * then fsync; a write that fails part-way, e.g. a full disk, is cut back
 * off the file, so the CSV still ends with a whole row, and the error
 * named is the failing call's). Which rows run, and in what order, is the
 * driver's.
 */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli/cli.h"
#include "cli/sweep.h"
#include "core/bac_clock.h"
#include "io/output.h"
#include "model/body.h"
#include "study/optimize.h"
#include "period/period.h"
#include "period/quantity.h"
#include "period/rft.h"

/* The columns after the base ones (sweep_plan.c's header): the swept
 * harmonic's amplitude and phase in the row, and dtheta, R_circle (empty for a straight path) of the
 * period p when the plan's rows can turn. */
static void extra_fields(const bac_sweep_plan *plan, long row, const bac_period *p, char *buf,
                         size_t cap)
{
    int n = 0;
    buf[0] = '\0';
    if (plan->harmonic) {
        double c, ph;
        bac_sweep_plan_harmonic(plan, row, &c, &ph);
        n += snprintf(buf + n, cap - (size_t)n, ",%.12g,%.12g", c, ph);
    }
    if (plan->turning && p && !plan->held) /* dtheta, R_circle (empty: straight) */
        bac_quantity_values(BAC_IN_SWEEP_TURN, p, buf + n, cap - (size_t)n);
}

/* --optimize: the row's optimum over N_lambda. */
static bac_status optimum_line(const bac_sweep_plan *plan, const bac_scene *sc, long row,
                               char *line, size_t cap, int *len, char *msg, size_t msgcap)
{
    bac_optimum o;
    bac_optimize_opts oo;
    bac_optimize_opts_default(&oo);
    oo.speed = plan->optimize != 2; /* 2: --eta-only */
    bac_err err;
    bac_status so = bac_optimize(sc, &oo, &o, &err);
    if (so) {
        snprintf(msg, msgcap, "row %ld (nrods %d, aspect %g, amplitude %g): %s", row, sc->nrods,
                 sc->aspect, sc->amplitude, err.msg);
        return so;
    }
    char speed[80] = ","; /* not asked (--eta-only): empty fields, not numbers */
    if (oo.speed)
        snprintf(speed, sizeof speed, "%.17g,%.17g", o.nlambda_speed_max, o.U_swim_at_speed_max);
    char extra[96], words[64];
    extra_fields(plan, row, NULL, extra, sizeof extra);
    bac_sweep_plan_words(plan, sc, words, sizeof words);
    *len = snprintf(line, cap, "%ld,%d,%.12g,%.12g,%.17g,%.17g,%s,%d,%d,%.6g,%.6g%s%s\n", row,
                    sc->nrods, sc->aspect, sc->amplitude, o.nlambda_eta_max, o.eta_max, speed,
                    o.evaluations, o.coarse_evaluations, o.seconds_coarse, o.seconds_refine,
                    extra, words);
    return BAC_OK;
}

/* DIR/series/row_R.csv: the row's time series. */
static bac_status write_series(const char *dir, long row, const bac_period *p, bac_err *err)
{
    char sdir[PATH_MAX], name[64];
    snprintf(sdir, sizeof sdir, "%s/series", dir);
    snprintf(name, sizeof name, "row_%ld.csv", row);
    size_t clen = 0;
    char *csv = bac_timeseries_csv(p, &clen);
    bac_status st = !csv ? bac_fail(err, BAC_ENOMEM, "out of memory for the time series")
                         : bac_out_prepare_dir(sdir, err);
    if (!st)
        st = bac_out_write_atomic(sdir, name, csv, clen, err);
    free(csv);
    return st;
}

/* The anchored colony's row: its pumping, power and the anchor's load. */
static int held_line(const bac_sweep_plan *plan, const bac_scene *sc, const bac_period *p,
                     long row, char *line, size_t cap)
{
    char extra[128], words[64];
    extra_fields(plan, row, p, extra, sizeof extra);
    bac_sweep_plan_words(plan, sc, words, sizeof words);
    return snprintf(line, cap,
                    "%ld,%d,%.12g,%.12g,%.12g,%.12g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                    "%d,%d,%.17g,%.17g,%.6g%s%s\n",
                    row, sc->nrods, sc->aspect, sc->amplitude, sc->nlambda, sc->wall_gap,
                    p->Q_mean, p->Q_amplitude, p->P_swim, p->epsilon, p->F_anchor_max,
                    p->T_anchor_max, p->S_max, p->samples, p->layout.blobs_per_rod,
                    p->layout.blob_radius, p->layout.blob_spacing, p->wall_seconds, extra,
                    words);
}

/* The period's numbers (and the colony's RFT U1) as the row's line. */
static bac_status period_line(const bac_sweep_plan *plan, const bac_scene sc, long row,
                              char *line, size_t cap, int *len, char *msg, size_t msgcap)
{
    bac_period p;
    bac_err err;
    double u1_rft = NAN;
    bac_status st = bac_period_compute(&sc, NULL, &p, &err);
    /* U1_rft is the colony's RFT: left empty for body flagellum */
    char rft[32] = "";
    if (st == BAC_OK && !p.held && (bac_scene_body_kind(&sc)->flags & BAC_KIND_RODS)) {
        st = bac_rft_u1(&sc, p.samples, BAC_RFT_RATIO, p.theta, NULL, NULL, &u1_rft, &err);
        if (st)
            bac_period_free(&p);
        else
            snprintf(rft, sizeof rft, "%.17g", u1_rft);
    }
    if (st == BAC_OK && plan->series && plan->series[row] &&
        (st = write_series(plan->out, row, &p, &err)))
        bac_period_free(&p);
    if (st) {
        snprintf(msg, msgcap, "row %ld (nrods %d, aspect %g, amplitude %g, nlambda %g): %s", row,
                 sc.nrods, sc.aspect, sc.amplitude, sc.nlambda, err.msg);
        return st;
    }
    if (p.held) {
        *len = held_line(plan, &sc, &p, row, line, cap);
        bac_period_free(&p);
        return BAC_OK;
    }
    char extra[128], words[64], results[512];
    extra_fields(plan, row, &p, extra, sizeof extra);
    bac_sweep_plan_words(plan, &sc, words, sizeof words);
    bac_quantity_values(BAC_IN_SWEEP, &p, results, sizeof results); /* the header's */
    *len = snprintf(line, cap, "%ld,%d,%.12g,%.12g,%.12g%s,%d,%d,%.17g,%.17g,%.6g,%s%s%s\n",
                    row, sc.nrods, sc.aspect, sc.amplitude, sc.nlambda, results, p.samples,
                    p.layout.blobs_per_rod, p.layout.blob_radius, p.layout.blob_spacing,
                    p.wall_seconds, rft, extra, words);
    bac_period_free(&p);
    return BAC_OK;
}

bac_status bac_sweep_row_line(const bac_sweep_plan *plan, long row, char *line, size_t cap,
                              int *len, char *msg, size_t msgcap)
{
    bac_scene sc = bac_sweep_plan_scene(plan, row);
    if (plan->optimize)
        return optimum_line(plan, &sc, row, line, cap, len, msg, msgcap);
    return period_line(plan, sc, row, line, cap, len, msg, msgcap);
}

bac_status bac_sweep_row_append(bac_sweep_csv *csv, const char *line, int len, char *msg,
                                size_t msgcap)
{
    char why[256];
    if (bac_cli_write_whole(csv->fd, line, (size_t)len, 1, why, sizeof why)) {
        snprintf(msg, msgcap, "output: cannot append to '%s': %s", csv->path, why);
        return BAC_EIO;
    }
    csv->ndone++;
    if (csv->rows) { /* the line starts with its row: the bar's item */
        long row = strtol(line, NULL, 10), lo = 0, hi = csv->bar.total - 1;
        while (lo < hi) {
            long mid = (lo + hi) / 2;
            if (csv->rows[mid] < row)
                lo = mid + 1;
            else
                hi = mid;
        }
        bac_cli_bar_step(&csv->bar, (int)lo, -1.0);
    }
    return BAC_OK;
}

void bac_sweep_csv_bar(bac_sweep_csv *csv, const bac_sweep_plan *plan,
                       const unsigned char *done)
{
    long n = 0;
    for (long row = 0; row < plan->total; row++)
        n += !done[row] && bac_sweep_plan_mine(plan, row);
    csv->rows = n > 0 ? malloc((size_t)n * sizeof *csv->rows) : NULL;
    double *size = n > 0 ? malloc((size_t)n * sizeof *size) : NULL;
    if (!csv->rows || !size) {
        free(csv->rows);
        free(size);
        csv->rows = NULL;
        return;
    }
    n = 0;
    double all = 0.0, most = 0.0;
    long big = -1;
    for (long row = 0; row < plan->total; row++)
        if (!done[row] && bac_sweep_plan_mine(plan, row)) {
            csv->rows[n] = row;
            size[n] = bac_sweep_plan_row_size(plan, row);
            all += size[n];
            if (size[n] > most) {
                most = size[n];
                big = row;
            }
            n++;
        }
    /* what it will take, when that is long: the rows' periods estimated
     * (bac_period_estimate_scene), the largest one's scene */
    bac_period_estimate e;
    bac_err err;
    bac_scene sc;
    if (big >= 0 && (sc = bac_sweep_plan_scene(plan, big), 1) &&
        bac_period_estimate_scene(&sc, NULL, &e, &err) == BAC_OK) {
        char what[96];
        snprintf(what, sizeof what, "for %ld rows (the largest row's scene)", n);
        bac_cli_say_large("sweep", &e, e.seconds < 0 ? -1.0 : all, what);
    }
    bac_cli_bar_begin(&csv->bar, "rows", (int)n, size);
    free(size);
}

void bac_sweep_csv_end(bac_sweep_csv *csv)
{
    if (csv->rows)
        bac_cli_bar_end(&csv->bar);
    free(csv->rows);
    csv->rows = NULL;
}
