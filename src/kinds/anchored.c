/*
 * anchored.c: the colony anchored above a no-slip wall (docs/model.md section
 * 10) as a body kind (kinds.h): the colony's above_wall form, what a scene
 * with wall on is made of.
 *
 * Internal units: lengths in h, times in T, mu = 1; the body frame is the
 * lab frame, the wall the plane z = 0, the fluid z > 0. The N rods of the
 * colony (length L_r = aspect h, one diameter apart) lie parallel to the
 * wall along e_x, stacked along its normal: rod n (n = 1..N) has its axis
 * at height
 *     z_n = h/2 + g h + (n - 1) h          (g: the scene's wall-gap),
 * so rod 1's surface is g h above the wall. Rod 1 is clamped, its centre at
 * x = 0; the others slide with the colony's sliding law (sliding.h):
 * x_{n+1} = x_n + L_n(t). Every blob velocity is prescribed, w_b = dx_n/dt
 * e_x, and the blob forces solve M lambda = w with the wall mobility
 * (constraint prescribed, kernel wall, src/core); the anchor holds the net
 * force and torque. The blob layout, the qualities, the samples per period
 * and the sliding laws are the free colony's (colony.c), and so is the
 * length scale L_c = N h.
 *
 * Symmetry: under a law with L_n(t + T/2) = -L_n(t) the rods' x_n change
 * sign half a period later, and the wall is mirror symmetric in x, so the
 * kind declares the half-period mirror like the colony (body.c verifies
 * it); the pumping Q then changes sign too and its mean vanishes (a test
 * says so).
 *
 * The blobs must sit above the wall: a layout whose lowest blob centre is
 * on or below z = 0, or with two blobs one above the other both within a
 * blob radius of the wall (the wall kernel cannot tell them apart), is
 * refused, naming the heights. The line model (blobs on the axis, h/2 up)
 * and the rings (inside the rod's surface) pass at every gap >= 0.
 */
#include <math.h>
#include <stdio.h>

#include "model/body.h"

extern const bac_body_kind bac_body_anchored;

/* The anchored form's own parameter (its row below; bac_scene_block). */
typedef struct {
    double wall_gap; /* g: rod 1's surface above the wall, h */
} anchored_own;

static const bac_param anchored_rows[] = {
    {.name = "wall-gap", .metavar = "G", .unit = "h", .type = BAC_PARAM_DOUBLE,
     .min = 0, .max = 100, .def = 0,
     .help = "with --wall: the gap between rod 1's surface and the wall",
     .offset = offsetof(anchored_own, wall_gap), .quiet = 1},
    {.name = NULL},
};

static double gap_of(const bac_scene *scene)
{
    return ((const anchored_own *)bac_scene_block(scene, &bac_body_anchored))->wall_gap;
}

/* The free colony, whose above_wall form this is (the registry finds it):
 * its layout, rules and law. */
static const bac_body_kind *colony(void)
{
    return bac_body_kind_free_form(&bac_body_anchored);
}

static bac_status anchored_init(bac_body *self, const bac_scene *scene, bac_err *err)
{
    bac_status st = colony()->init(self, scene, err);
    if (st)
        return st;
    self->rod_z0 = 0.5 + gap_of(scene);
    /* rod 1's blobs (the others are at least h higher) must sit above the
     * wall, and two of them below z = a must not share (x, y): the wall
     * kernel damps both onto one effective position, a singular matrix
     * (src/core/wall.h) */
    const int nb = self->layout.blobs_per_rod;
    const double a = self->layout.blob_radius;
    double low = INFINITY;
    for (int i = 0; i < nb; i++) {
        double ri[3];
        bac_rod_blob(&self->layout, i, ri);
        double zi = self->rod_z0 + ri[2];
        low = fmin(low, zi);
        for (int j = 0; j < i && zi < a; j++) {
            double rj[3];
            bac_rod_blob(&self->layout, j, rj);
            if (self->rod_z0 + rj[2] < a && fabs(ri[0] - rj[0]) < 1e-12 &&
                fabs(ri[1] - rj[1]) < 1e-12) {
                bac_sliding_free(&self->law);
                return bac_fail(err, BAC_EINPUT,
                                "wall: two of rod 1's blobs lie one above the other within "
                                "a blob radius of the wall (heights %.3g and %.3g h, a = %.3g "
                                "h), which the wall's mobility cannot tell apart: give "
                                "--wall-gap >= %.3g",
                                zi, self->rod_z0 + rj[2], a, a - self->rod_z0 - fmin(ri[2], rj[2]) + gap_of(&self->scene));
            }
        }
    }
    if (!(low > 0.0)) {
        bac_sliding_free(&self->law);
        return bac_fail(err, BAC_EINPUT,
                        "wall: rod 1's lowest blobs would sit %.3g h above the wall, on or "
                        "below it: give --wall-gap > %.3g",
                        low, gap_of(&self->scene) - low);
    }
    return BAC_OK;
}

/* x_1 = 0, x_{n+1} = x_n + L_n, and the rates likewise (no mean taken
 * out: rod 1 is held). */
static void anchored_rods(const bac_body *self, double t, double *x, double *v)
{
    const int N = self->scene.nrods;
    double L[N], dL[N]; /* N <= 1000 by the parameter table */
    bac_sliding_eval(&self->law, t, x ? L : NULL, v ? dL : NULL);
    double xs = 0.0, vs = 0.0;
    for (int n = 0; n < N; n++) {
        if (x)
            x[n] = xs;
        if (v)
            v[n] = vs;
        if (n + 1 < N) {
            if (x)
                xs += L[n];
            if (v)
                vs += dL[n];
        }
    }
}

static void anchored_shape(const bac_body *self, double t, double *pos, double *w)
{
    const int N = self->scene.nrods;
    double xr[N], vr[N];
    anchored_rods(self, t, xr, vr);
    bac_body_place_rods(self, xr, vr, pos, w);
}

static void anchored_describe(const bac_scene *s, char *buf, size_t cap)
{
    colony()->describe(s, buf, cap);
    size_t n = 0;
    while (n < cap && buf[n])
        n++;
    if (n < cap)
        snprintf(buf + n, cap - n, ", anchored above a wall (gap %g h)", gap_of(s));
}

static const char *const anchored_params[] = {"aspect",   "nlambda",  "amplitude",
                                              "sliding-law", "waveform", "wall", NULL};

static int colony_samples(const bac_scene *scene, const bac_layout *layout)
{
    return colony()->samples(scene, layout);
}

static int colony_blobs(const bac_body *self) { return colony()->blobs(self); }

static int colony_block(const bac_body *self) { return colony()->block(self); }

static double colony_length(const bac_body *self) { return colony()->length(self); }

static bac_status colony_layout(const bac_scene *scene, bac_layout *layout, bac_err *err)
{
    return colony()->layout(scene, layout, err);
}

const bac_body_kind bac_body_anchored = {
    .name = "colony",
    .help = "the sliding colony anchored by rod 1 above a no-slip wall",
    .flags = BAC_KIND_RODS | BAC_KIND_HALF_MIRROR,
    .params = anchored_params,
    .own = anchored_rows,
    .own_size = sizeof(anchored_own),
    .layout = colony_layout,
    .init = anchored_init,
    .samples = colony_samples,
    .blobs = colony_blobs,
    .block = colony_block,
    .length = colony_length,
    .shape = anchored_shape,
    .rods = anchored_rods,
    .describe = anchored_describe,
    .blobs_where = "per rod",
    .constraint = "prescribed",
    .kernel = "wall",
};
