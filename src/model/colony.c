/*
 * colony.c: rod sliding law and blob layout of the colony, see colony.h
 * (MODEL.md sections 1 and 2).
 */
#include "model/colony.h"

#include <math.h>

static const double PI = 3.14159265358979323846;

bac_status bac_colony_init(bac_colony *self, const bac_scene *scene, bac_err *err)
{
    bac_status st = bac_scene_layout(scene, &self->layout, err);
    if (st)
        return st;
    self->nrods = scene->nrods;
    self->aspect = scene->aspect;
    self->nlambda = scene->nlambda;
    self->amplitude = scene->amplitude;
    return BAC_OK;
}

int bac_colony_blobs(const bac_colony *self)
{
    return self->nrods * self->layout.blobs_per_rod;
}

void bac_colony_rods(const bac_colony *self, double t, double *x, double *v)
{
    int N = self->nrods;
    double A = self->amplitude * self->aspect;
    double dphi = 2.0 * PI * self->nlambda / (N - 1);
    /* Cumulative sums from rod 1, then subtract the mean. */
    double xs = 0.0, vs = 0.0, xsum = 0.0, vsum = 0.0;
    for (int n = 0; n < N; n++) {
        if (x)
            x[n] = xs;
        if (v)
            v[n] = vs;
        xsum += xs;
        vsum += vs;
        if (n + 1 < N) {
            double ph = 2.0 * PI * t + n * dphi;
            xs += A * sin(ph);
            vs += A * 2.0 * PI * cos(ph);
        }
    }
    for (int n = 0; n < N; n++) {
        if (x)
            x[n] -= xsum / N;
        if (v)
            v[n] -= vsum / N;
    }
}

void bac_colony_shape(const bac_colony *self, double t, double *pos, double *w)
{
    int N = self->nrods, nb = self->layout.blobs_per_rod;
    double s = self->layout.blob_spacing;
    double xr[N], vr[N]; /* N <= 1000 by the parameter table */
    bac_colony_rods(self, t, xr, vr);
    for (int n = 0; n < N; n++) {
        double z = n - 0.5 * (N - 1);
        for (int i = 0; i < nb; i++) {
            int b = n * nb + i;
            pos[3 * b] = xr[n] + (i - 0.5 * (nb - 1)) * s;
            pos[3 * b + 1] = 0.0;
            pos[3 * b + 2] = z;
            if (w) {
                w[3 * b] = vr[n];
                w[3 * b + 1] = 0.0;
                w[3 * b + 2] = 0.0;
            }
        }
    }
}
