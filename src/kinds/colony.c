/*
 * colony.c: the Bacillaria colony of docs/model.md section 1 as a body kind
 * (kinds.h).
 *
 * Internal units: lengths in rod diameters h, times in periods T, mu = 1.
 * N rods of length L_r = aspect h stacked along e'_z one diameter apart,
 *     z'_n = (n - 1 - (N - 1)/2) h,
 * sliding along e'_x with the relative displacements L_n(t) = x'_{n+1} -
 * x'_n of the scene's sliding law (sliding.h; the default is the sine of
 * section 1). The rods' x'_n are the cumulative sums of L_n from rod 1,
 * minus their mean, so the centre of mass (the mean of the rod centres) is
 * the origin at all times and the sliding velocities v_n have zero mean.
 * Each rod is the line of n_b blobs x = x'_n + (i - (n_b - 1)/2) s on its
 * axis, or (rings model) rings of blobs on its surface (bac_rod_blob,
 * rod.h); the blob layout is the rule of layout.h for a rod of length L_r.
 * L_c = N h.
 *
 * Samples per period (the presets of scene.h): each rod end passes over the
 * blobs of its neighbours about 4 alpha n times a period (n stations along
 * a rod), which sets how many samples resolve the stroke:
 * K = 8 ceil((k0 + k1 alpha n) / 8).
 *
 * Symmetry: the kind declares the half-period mirror; body.c holds it to
 * that only when the law declares L_n(t + T/2) = -L_n(t) (then x'_n(t + T/2)
 * = -x'_n(t)), and verifies it.
 *
 * Nothing here allocates except the law's own data; the caller passes the
 * arrays.
 */
#include <math.h>
#include <stdio.h>

#include "model/body.h"
#include "model/layout.h"

static bac_status colony_layout(const bac_scene *scene, bac_layout *layout, bac_err *err)
{
    const bac_layout_target rod = {.len = bac_rods_of(scene)->aspect, .what = "rod L_r",
                                   .symbol = "L_r", .refine = 1.0, .long_rule = 0};
    return bac_layout_resolve(scene, &rod, layout, err);
}

static bac_status colony_init(bac_body *self, const bac_scene *scene, bac_err *err)
{
    return bac_sliding_init(&self->law, scene, err);
}

/* The stroke's time scale shrinks with the highest harmonic k_max of the
 * waveform, so the k1 term grows with it (k_max = 1 for the pure sine: the
 * presets' rule). Measured (default colony, standard, alpha 0.6, against
 * K = 320): waveform 1:1:0,2:0.3:45 gets K = 56 (U_swim 2e-6, dtheta 4e-6;
 * K = 40 would give 2.4e-4 and 2e-3); 1:1:0,3:0.5:0 gets K = 80 (1e-4).
 *
 * A law may need more (its kind's samples, kinds.h): sliding data
 * (sliding_table.c) resolve features down to their row spacing, at least
 * 4 samples a row. Measured on
 * assets/sliding/fast_slow_n8.csv (40 rows, a stroke with dwell; N = 8,
 * standard, against K = 384): K 48 gives U_swim 6e-3 and dtheta 78% off,
 * 96: 3e-4 and 5e-2, 160 (the rule): 2e-5 and 2e-3, 192: 2e-5 and 5e-4. */
static int colony_samples(const bac_scene *scene, const bac_layout *layout)
{
    bac_preset q = bac_quality_preset(scene->quality);
    int kmax = 1;
    const bac_waveform *wf = bac_scene_waveform(scene);
    for (int j = 0; j < wf->n; j++)
        if (wf->c[j] != 0.0 && wf->k[j] > kmax)
            kmax = wf->k[j];
    double need = q.k0 + q.k1 * bac_sliding_of(scene)->amplitude * layout->rings * kmax;
    const bac_sliding_kind *law = bac_sliding_kind_at(bac_sliding_of(scene)->sliding_law);
    if (law && law->samples)
        need = fmax(need, law->samples(scene));
    return 8 * (int)ceil(need / 8.0);
}

static int colony_blobs(const bac_body *self)
{
    return self->scene.nrods * self->layout.blobs_per_rod;
}

static int colony_block(const bac_body *self) { return self->layout.blobs_per_rod; }

static double colony_length(const bac_body *self) { return self->scene.nrods; }

static void colony_rods(const bac_body *self, double t, double *x, double *v)
{
    const int N = self->scene.nrods;
    double L[N], dL[N]; /* N <= 1000 by the parameter table */
    bac_sliding_eval(&self->law, t, x ? L : NULL, v ? dL : NULL);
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
            if (x)
                xs += L[n];
            if (v)
                vs += dL[n];
        }
    }
    for (int n = 0; n < N; n++) {
        if (x)
            x[n] -= xsum / N;
        if (v)
            v[n] -= vsum / N;
    }
}

static void colony_shape(const bac_body *self, double t, double *pos, double *w)
{
    const int N = self->scene.nrods;
    double xr[N], vr[N];
    colony_rods(self, t, xr, vr);
    bac_body_place_rods(self, xr, vr, pos, w);
}

static void colony_describe(const bac_scene *s, char *buf, size_t cap)
{
    /* the numbers a person set, in their shortest exact form (scene.h) */
    char ar[32], nl[32], al[32];
    bac_format_double(ar, bac_rods_of(s)->aspect);
    const bac_sliding_kind *kind = bac_sliding_kind_at(bac_sliding_of(s)->sliding_law);
    int head = snprintf(buf, cap, "N = %d rods, L_r/h = %s, ", s->nrods, ar);
    if (head > 0 && (size_t)head < cap && kind && kind->describe &&
        kind->describe(s, buf + head, cap - (size_t)head))
        return; /* the law's own words (sliding data) */
    int n = snprintf(buf, cap, "N = %d rods, L_r/h = %s, N_lambda = %s, alpha = %s", s->nrods,
                     ar, bac_format_double(nl, s->nlambda),
                     bac_format_double(al, bac_sliding_of(s)->amplitude));
    const bac_param *law = bac_param_find("sliding-law");
    if (n > 0 && (size_t)n < cap && bac_sliding_of(s)->sliding_law != (int)law->def && kind)
        n += snprintf(buf + n, cap - (size_t)n, ", sliding %s", kind->name);
    if (n > 0 && (size_t)n < cap && !bac_waveform_is_sine(bac_scene_waveform(s))) {
        char w[256];
        bac_waveform_format(bac_scene_waveform(s), w, sizeof w);
        snprintf(buf + n, cap - (size_t)n, ", waveform %s", w);
    }
}

static const char *const colony_params[] = {"aspect", "nlambda", "amplitude", "sliding-law",
                                            "waveform", NULL};

extern const bac_body_kind bac_body_colony; /* named by the registry, kinds.c */
extern const bac_body_kind bac_body_anchored; /* anchored.c: above a wall */

const bac_body_kind bac_body_colony = {
    .name = "colony",
    .help = "the sliding colony of N rods",
    .flags = BAC_KIND_RODS | BAC_KIND_HALF_MIRROR,
    .params = colony_params,
    .layout = colony_layout,
    .init = colony_init,
    .samples = colony_samples,
    .blobs = colony_blobs,
    .block = colony_block,
    .length = colony_length,
    .shape = colony_shape,
    .rods = colony_rods,
    .describe = colony_describe,
    .blobs_where = "per rod",
    .above_wall = &bac_body_anchored,
};
