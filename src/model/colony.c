/*
 * colony.c: rod sliding law and blob layout of the colony, see colony.h
 * (MODEL.md sections 1 and 2).
 */
#include "model/colony.h"

#include <math.h>

#include "model/flagellum.h"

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
    self->body = scene->body;
    self->wave_angle = scene->wave_angle * PI / 180.0;
    return BAC_OK;
}

int bac_colony_blobs(const bac_colony *self)
{
    if (self->body == BAC_BODY_FLAGELLUM)
        return self->layout.blobs_per_rod;
    return self->nrods * self->layout.blobs_per_rod;
}

int bac_colony_block(const bac_colony *self)
{
    int nb = self->layout.blobs_per_rod;
    if (self->body == BAC_BODY_FLAGELLUM && nb > BAC_FLAGELLUM_BLOCK)
        return BAC_FLAGELLUM_BLOCK;
    return nb;
}

void bac_colony_rods(const bac_colony *self, double t, double *x, double *v)
{
    int N = self->nrods;
    if (self->body == BAC_BODY_FLAGELLUM) {
        for (int n = 0; n < N; n++) {
            if (x)
                x[n] = 0.0;
            if (v)
                v[n] = 0.0;
        }
        return;
    }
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

void bac_rod_blob(const bac_layout *l, int b, double rel[3])
{
    if (l->model != BAC_ROD_RINGS) {
        rel[0] = (b - 0.5 * (l->blobs_per_rod - 1)) * l->blob_spacing;
        rel[1] = rel[2] = 0.0;
        return;
    }
    double half = 0.5 * (l->rings - 1) * l->blob_spacing;
    if (b == 0 || b == l->blobs_per_rod - 1) { /* end caps, on the axis */
        rel[0] = b == 0 ? -half : half;
        rel[1] = rel[2] = 0.0;
        return;
    }
    int i = (b - 1) / l->ring_blobs, j = (b - 1) % l->ring_blobs;
    double ang = 2.0 * PI * j / l->ring_blobs;
    rel[0] = -half + i * l->blob_spacing;
    rel[1] = l->ring_radius * sin(ang);
    rel[2] = l->ring_radius * cos(ang);
    if (fabs(rel[1]) < 1e-15 * l->ring_radius)
        rel[1] = 0.0; /* exactly in the plane where it should be */
}

void bac_colony_shape(const bac_colony *self, double t, double *pos, double *w)
{
    int N = self->nrods, nb = self->layout.blobs_per_rod;
    if (self->body == BAC_BODY_FLAGELLUM) {
        bac_flagellum_shape(nb, self->layout.blob_spacing, (double)N, self->nlambda,
                            self->wave_angle, t, pos, w);
        return;
    }
    double xr[N], vr[N]; /* N <= 1000 by the parameter table */
    bac_colony_rods(self, t, xr, vr);
    for (int n = 0; n < N; n++) {
        double z = n - 0.5 * (N - 1);
        for (int i = 0; i < nb; i++) {
            int b = n * nb + i;
            double rel[3];
            bac_rod_blob(&self->layout, i, rel);
            pos[3 * b] = xr[n] + rel[0];
            pos[3 * b + 1] = rel[1];
            pos[3 * b + 2] = z + rel[2];
            if (w) {
                w[3 * b] = vr[n];
                w[3 * b + 1] = 0.0;
                w[3 * b + 2] = 0.0;
            }
        }
    }
}
