/*
 * gait.c: families of sliding laws and their objective, see gait.h.
 */
#include "model/gait.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/kinds.h"

static const double PI = 3.14159265358979323846;

int bac_gait_nparams(const bac_gait *g, int nrods)
{
    switch (g->family) {
    case BAC_GAIT_STEP: return 1;
    case BAC_GAIT_PHASES: return nrods - 2 > 0 ? nrods - 2 : 0;
    case BAC_GAIT_HARMONICS: return 2 * (g->harmonics > 1 ? g->harmonics : 1) - 1;
    }
    return 0;
}

static int kmax(const bac_gait *g)
{
    return g->family == BAC_GAIT_HARMONICS && g->harmonics > 1 ? g->harmonics : 1;
}

/* The harmonics family's waveform at phase s (in periods), unscaled. */
static double waveform(const bac_gait *g, const double *x, double s)
{
    double v = sin(2 * PI * s);
    for (int k = 2; k <= g->harmonics; k++)
        v += x[2 * k - 3] * sin(2 * PI * k * s + x[2 * k - 2]);
    return v;
}

void bac_gait_table_free(bac_sliding_data *tab)
{
    if (!tab)
        return;
    free(tab->t);
    free(tab->L);
    tab->t = tab->L = NULL;
}

bac_status bac_gait_table(const bac_gait *g, const bac_scene *scene, const double *x, int rows,
                          bac_sliding_data *out, bac_err *err)
{
    memset(out, 0, sizeof *out);
    const int I = scene->nrods - 1, km = kmax(g);
    if (rows <= 0) /* the fewest that hold it exactly: the solver's samples stay the
                      colony's rule (the table's rule asks 4 a row) */
        rows = 2 * km + 1 > 4 ? 2 * km + 1 : 4; /* the table law takes 4 rows at least */
    if (rows < 2 * km + 1)
        return bac_fail(err, BAC_EINPUT, "gait: %d rows cannot hold harmonic %d", rows, km);
    out->rows = rows;
    out->interfaces = I;
    out->t = malloc((size_t)rows * sizeof *out->t);
    out->L = malloc((size_t)rows * (size_t)I * sizeof *out->L);
    if (!out->t || !out->L) {
        bac_gait_table_free(out);
        return bac_fail(err, BAC_ENOMEM, "gait: out of memory for a table");
    }
    snprintf(out->source, sizeof out->source, "gait");
    const double A = scene->amplitude * scene->aspect;
    /* the harmonics family's peak over a fine grid, so max |L_n| = A */
    double peak = 1.0;
    if (g->family == BAC_GAIT_HARMONICS) {
        peak = 0.0;
        for (int i = 0; i < 4096; i++)
            peak = fmax(peak, fabs(waveform(g, x, i / 4096.0)));
        if (!(peak > 0.0)) {
            bac_gait_table_free(out);
            return bac_fail(err, BAC_EINPUT, "gait: a waveform that is zero everywhere");
        }
    }
    for (int j = 0; j < rows; j++) {
        double t = (double)j / rows;
        out->t[j] = t;
        for (int n = 0; n < I; n++) {
            double v;
            if (g->family == BAC_GAIT_STEP)
                v = sin(2 * PI * t + n * x[0]);
            else if (g->family == BAC_GAIT_PHASES)
                v = sin(2 * PI * t + (n ? x[n - 1] : 0.0));
            else
                v = waveform(g, x, t + n * x[0] / (2 * PI)) / peak;
            out->L[(size_t)j * I + n] = A * v;
        }
    }
    return BAC_OK;
}

double bac_gait_objective_of(const bac_gait *g, const bac_period *p)
{
    switch (g->objective) {
    case BAC_GAIT_ETA: return p->eta;
    case BAC_GAIT_SPEED:
        return p->P_swim > 0 ? fabs(p->U_swim) * sqrt(g->p_ref / p->P_swim) : 0.0;
    case BAC_GAIT_TURN: return fabs(p->dtheta);
    case BAC_GAIT_PUMPING: return fabs(p->Q_mean);
    case BAC_GAIT_EPSILON: return p->epsilon;
    }
    return 0.0;
}

bac_status bac_gait_value(const bac_gait *g, const bac_scene *scene, const double *x,
                          double *value, bac_period *p, bac_err *err)
{
    bac_sliding_data tab;
    bac_status st = bac_gait_table(g, scene, x, 0, &tab, err);
    if (st)
        return st;
    bac_scene sc = *scene;
    sc.sliding_table = &tab;
    sc.sliding_law = bac_sliding_kind_find("table");
    bac_period local, *out = p ? p : &local;
    st = bac_period_compute(&sc, NULL, out, err);
    bac_gait_table_free(&tab);
    if (st)
        return st;
    out->scene.sliding_table = NULL; /* the table is gone; the period keeps its numbers */
    *value = bac_gait_objective_of(g, out);
    if (!p)
        bac_period_free(&local);
    return isfinite(*value) ? BAC_OK
                            : bac_fail(err, BAC_ENUM, "gait: the objective is not finite");
}
