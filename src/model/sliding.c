/*
 * sliding.c: a sliding law made from the scene and checked, see sliding.h.
 */
#include "model/sliding.h"

#include <stddef.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double PI = BAC_SLIDING_PI;

const double bac_symmetry_instants[BAC_SYMMETRY_CHECKS] = {0.0, 0.1234567, 0.3779, 0.6180339};

/* The sliding's rows (sliding.h: bac_sliding_params); the scene's common
 * table says where in the table each appears (src/model/scene.c). The
 * law's help (its registry's words) is filled in when the table is built. */
static const bac_param sliding_rows[] = {
    {.name = "amplitude", .metavar = "ALPHA", .unit = "L_r", .type = BAC_PARAM_DOUBLE,
     .min = 0, .max = 1, .max_open = 1, .def = 0.84,
     .help = "sliding amplitude A between neighbouring rods",
     .why_range = "neighbours would no longer overlap",
     .offset = offsetof(bac_sliding_params, amplitude)},
    {.name = "sliding-law", .metavar = "LAW", .unit = "1", .type = BAC_PARAM_INT,
     .min = 0, .max = 0, .def = 0,
     .offset = offsetof(bac_sliding_params, sliding_law), .selects = BAC_PARAM_SELECTS_LAW},
    {.name = NULL},
};

const bac_row_set bac_sliding_set = {.rows = sliding_rows, .size = sizeof(bac_sliding_params)};

const bac_param bac_travelling_rows[] = {
    {.name = "waveform", .metavar = "k:c:p,...", .unit = "1", .type = BAC_PARAM_WAVEFORM,
     .help = "colony: the travelling wave's shape g(s) = sum c sin(2 pi k s + p), harmonic k, "
             "relative amplitude c, phase p in degrees (A = alpha L_r scales it all)",
     .offset = offsetof(bac_travelling_own, waveform), .def_text = "1:1:0"},
    {.name = NULL},
};

/* |L_n(t + 1/2) + L_n(t)| and the same for the rates, within tol of the
 * amplitude, at the check instants. */
static bac_status check_antisymmetry(const bac_sliding *self, bac_err *err)
{
    int n = self->interfaces;
    double *buf = malloc(4 * (size_t)n * sizeof *buf);
    if (!buf)
        return bac_fail(err, BAC_ENOMEM, "sliding: out of memory for %d interfaces", n);
    double *L0 = buf, *d0 = buf + n, *L1 = buf + 2 * n, *d1 = buf + 3 * n;
    double scale = fmax(self->amplitude, 1e-300);
    bac_status st = BAC_OK;
    for (int c = 0; c < BAC_SYMMETRY_CHECKS && !st; c++) {
        bac_sliding_eval(self, bac_symmetry_instants[c], L0, d0);
        bac_sliding_eval(self, bac_symmetry_instants[c] + 0.5, L1, d1);
        for (int i = 0; i < n && !st; i++) {
            double jump = fabs(L1[i] + L0[i]), rate = fabs(d1[i] + d0[i]) / (2.0 * PI);
            if (jump > BAC_SYMMETRY_TOL * scale || rate > BAC_SYMMETRY_TOL * scale)
                st = bac_fail(err, BAC_EINPUT,
                              "sliding law %s declares L_n(t + T/2) = -L_n(t), but at "
                              "interface %d, t = %g T: L_n(t) + L_n(t + T/2) = %.3g h, "
                              "rates %.3g h/T",
                              self->kind->name, i + 1, bac_symmetry_instants[c], L1[i] + L0[i],
                              d1[i] + d0[i]);
        }
    }
    free(buf);
    return st;
}

bac_status bac_sliding_init_kind(bac_sliding *self, const bac_sliding_kind *kind,
                                 const bac_scene *scene, bac_err *err)
{
    memset(self, 0, sizeof *self);
    self->kind = kind;
    self->interfaces = scene->nrods - 1;
    self->amplitude = bac_sliding_of(scene)->amplitude * bac_rods_of(scene)->aspect;
    self->dphi = 2.0 * PI * scene->nlambda / (scene->nrods - 1);
    self->nlambda = scene->nlambda;
    self->waveform = *bac_scene_waveform(scene);
    self->pure_sine = bac_waveform_is_sine(&self->waveform);
    for (int j = 0; j < self->waveform.n; j++)
        self->phase[j] = self->waveform.p[j] * PI / 180.0;
    bac_status st = kind->init ? kind->init(self, scene, err) : BAC_OK;
    if (!st && bac_sliding_half_antisymmetric(self))
        st = check_antisymmetry(self, err);
    if (!st && kind->peak) {
        double peak = kind->peak(self);
        if (!(peak < bac_rods_of(scene)->aspect))
            st = bac_fail(err, BAC_EINPUT,
                          "sliding law %s: the largest |L_n| is %.6g L_r: neighbouring cells "
                          "would no longer overlap (need < 1; lower amplitude or the waveform)",
                          kind->name, peak / bac_rods_of(scene)->aspect);
    }
    if (st)
        bac_sliding_free(self);
    return st;
}

const struct bac_sliding_data *bac_scene_sliding_data(const struct bac_scene *scene)
{
    const bac_sliding_kind *k = bac_sliding_kind_at(bac_sliding_of(scene)->sliding_law);
    return k && (k->flags & BAC_SLIDING_DATA) ? bac_sliding_of(scene)->sliding_table : NULL;
}

bac_status bac_sliding_init(bac_sliding *self, const bac_scene *scene, bac_err *err)
{
    const bac_sliding_kind *kind = bac_sliding_kind_at(bac_sliding_of(scene)->sliding_law);
    if (!kind) {
        memset(self, 0, sizeof *self);
        return bac_fail(err, BAC_EINPUT, "sliding-law must be one of %s, got index %d",
                        bac_sliding_words(), bac_sliding_of(scene)->sliding_law);
    }
    return bac_sliding_init_kind(self, kind, scene, err);
}

void bac_sliding_free(bac_sliding *self)
{
    if (!self || !self->kind)
        return;
    if (self->kind->release)
        self->kind->release(self);
    self->data = NULL;
}

void bac_sliding_eval(const bac_sliding *self, double t, double *L, double *dL)
{
    self->kind->eval(self, t, L, dL);
}

int bac_sliding_symmetric_instants(const bac_sliding *self, double tm[2], double tc[2])
{
    return self->kind->symmetric_instants && self->kind->symmetric_instants(self, tm, tc);
}

int bac_sliding_travelling_instants(const bac_sliding *self, double tm[2], double tc[2])
{
    const bac_waveform *w = &self->waveform;
    if (w->n != 1 || w->k[0] != 1)
        return 0;
    const int N = self->interfaces + 1;
    double c = -self->nlambda * (N - 2) / (double)(N - 1);
    double shift = self->pure_sine ? 0.0 : -self->phase[0] / (2.0 * PI);
    for (int k = 0; k < 2; k++) {
        double a = 0.5 * c + 0.5 * k + shift, b = a + 0.25;
        tm[k] = a - floor(a);
        tc[k] = b - floor(b);
    }
    return 1;
}

void bac_sliding_waveform(const bac_sliding *self, double ph, double *g, double *dg)
{
    if (self->pure_sine) {
        *g = sin(ph);
        *dg = cos(ph);
        return;
    }
    const bac_waveform *w = &self->waveform;
    double s = 0.0, d = 0.0;
    for (int j = 0; j < w->n; j++) {
        double a = w->k[j] * ph + self->phase[j];
        s += w->c[j] * sin(a);
        d += w->k[j] * w->c[j] * cos(a);
    }
    *g = s;
    *dg = d;
}

double bac_sliding_waveform_peak(const bac_sliding *self)
{
    if (self->pure_sine)
        return 1.0;
    const int M = 4096;
    double best = 0.0, at = 0.0, g, dg;
    for (int i = 0; i < M; i++) {
        bac_sliding_waveform(self, 2.0 * PI * i / M, &g, &dg);
        if (fabs(g) > best) {
            best = fabs(g);
            at = 2.0 * PI * i / M;
        }
    }
    /* golden section on |g| within a sample step either side */
    const double gr = 0.5 * (sqrt(5.0) - 1.0);
    double lo = at - 2.0 * PI / M, hi = at + 2.0 * PI / M;
    for (int it = 0; it < 60; it++) {
        double x1 = hi - gr * (hi - lo), x2 = lo + gr * (hi - lo), g1, g2;
        bac_sliding_waveform(self, x1, &g1, &dg);
        bac_sliding_waveform(self, x2, &g2, &dg);
        if (fabs(g1) > fabs(g2))
            hi = x2;
        else
            lo = x1;
    }
    bac_sliding_waveform(self, 0.5 * (lo + hi), &g, &dg);
    return fmax(best, fabs(g));
}

int bac_sliding_waveform_odd(const bac_sliding *self)
{
    const bac_waveform *w = &self->waveform;
    for (int j = 0; j < w->n; j++)
        if (w->c[j] != 0.0 && w->k[j] % 2 == 0)
            return 0;
    return 1;
}

int bac_sliding_half_antisymmetric(const bac_sliding *self)
{
    if (!self->kind)
        return 0;
    if (self->kind->antisymmetric)
        return self->kind->antisymmetric(self);
    return (self->kind->flags & BAC_SLIDING_HALF_ANTISYMMETRIC) != 0;
}
