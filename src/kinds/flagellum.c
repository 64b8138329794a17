/*
 * flagellum.c: the sine-generated flagellum's shape and deformation
 * velocities, see flagellum.h.
 */
#include "kinds/flagellum.h"

#include <math.h>
#include <stdio.h>

#include "model/body.h"
#include "model/layout.h"

static const double PI = 3.14159265358979323846;

/* 8-point Gauss-Legendre nodes and weights on [-1, 1], positive half. */
static const double GL_X[4] = {0.1834346424956498, 0.5255324099163290,
                               0.7966664774136267, 0.9602898564975363};
static const double GL_W[4] = {0.3626837833783620, 0.3137066458778873,
                               0.2223810344533745, 0.1012285362903763};

/* Longest quadrature piece, in units of 1/k: 8 points are then exact to
 * round-off for the harmonics of sin(psi0 sin(k s)) that matter (n k with
 * J_n(psi0) above 1e-16, n <= 14 at psi0 = pi/2). */
#define PIECE_K 0.25

typedef struct {
    double k, phase, psi0;
} wave;

/* Add int_a^b of (sin psi, cos psi) to r and of psi_t (cos psi, -sin psi)
 * to rd. */
static void integrate(const wave *wv, double a, double b, double r[2], double rd[2])
{
    double len = b - a;
    if (!(len > 0.0))
        return;
    int pieces = 1;
    if (wv->k > 0.0)
        pieces += (int)(len * wv->k / PIECE_K);
    double h = len / pieces;
    for (int p = 0; p < pieces; p++) {
        double mid = a + (p + 0.5) * h, half = 0.5 * h;
        for (int g = 0; g < 8; g++) {
            double x = g < 4 ? -GL_X[g] : GL_X[g - 4], wt = GL_W[g < 4 ? g : g - 4];
            double s = mid + half * x, ph = wv->k * s + wv->phase;
            double psi = wv->psi0 * sin(ph), psit = 2.0 * PI * wv->psi0 * cos(ph);
            double sp = sin(psi), cp = cos(psi);
            r[0] += half * wt * sp;
            r[1] += half * wt * cp;
            rd[0] += half * wt * psit * cp;
            rd[1] -= half * wt * psit * sp;
        }
    }
}

void bac_flagellum_shape(int nblobs, double spacing, double length, double nlambda,
                         double psi0, double t, double *pos, double *w)
{
    const int n = nblobs;
    const double first = -0.5 * (n - 1) * spacing; /* arclength of blob 0 */
    if (nlambda == 0.0) {
        /* straight at every instant; the frame follows its tilt */
        for (int i = 0; i < n; i++) {
            pos[3 * i] = pos[3 * i + 1] = 0.0;
            pos[3 * i + 2] = first + i * spacing;
            if (w)
                w[3 * i] = w[3 * i + 1] = w[3 * i + 2] = 0.0;
        }
        return;
    }
    wave wv = {2.0 * PI * nlambda / length, 2.0 * PI * (t - floor(t)), psi0};

    /* r and dr/dt from the end s = -L/2 (r = 0 there), blob by blob. */
    double r[2] = {0.0, 0.0}, rd[2] = {0.0, 0.0}, s = -0.5 * length;
    for (int i = 0; i < n; i++) {
        double si = first + i * spacing;
        integrate(&wv, s, si, r, rd);
        s = si > s ? si : s;
        pos[3 * i] = r[0];
        pos[3 * i + 2] = r[1];
        if (w) {
            w[3 * i] = rd[0];
            w[3 * i + 2] = rd[1];
        }
    }
    integrate(&wv, s, 0.5 * length, r, rd);
    const double cx = r[0], cz = r[1], cdx = rd[0], cdz = rd[1]; /* the chord */

    const double beta = atan2(cx, cz), cb = cos(beta), sb = sin(beta);
    const double bdot = (cz * cdx - cx * cdz) / (cx * cx + cz * cz);
    double mq[2] = {0.0, 0.0}, mw[2] = {0.0, 0.0};
    for (int i = 0; i < n; i++) {
        double x = pos[3 * i], z = pos[3 * i + 2];
        double qx = cb * x - sb * z, qz = sb * x + cb * z;
        pos[3 * i] = qx;
        pos[3 * i + 1] = 0.0;
        pos[3 * i + 2] = qz;
        mq[0] += qx / n;
        mq[1] += qz / n;
        if (w) {
            double vx = w[3 * i], vz = w[3 * i + 2];
            double wx = -bdot * qz + cb * vx - sb * vz, wz = bdot * qx + sb * vx + cb * vz;
            w[3 * i] = wx;
            w[3 * i + 1] = 0.0;
            w[3 * i + 2] = wz;
            mw[0] += wx / n;
            mw[1] += wz / n;
        }
    }
    for (int i = 0; i < n; i++) {
        pos[3 * i] -= mq[0];
        pos[3 * i + 2] -= mq[1];
        if (w) {
            w[3 * i] -= mw[0];
            w[3 * i + 2] -= mw[1];
        }
    }
}

/* ---- the flagellum as a body kind (kinds.h) ---------------------------- */

/* The blob line's target: the whole length L = N h, a quarter of the
 * preset's spacing (BAC_FLAGELLUM_REFINE, measured in layout.c's comment),
 * and the rule for lines longer than the cylinder reference. */
#define BAC_FLAGELLUM_REFINE 4.0

static bac_status flagellum_layout(const bac_scene *scene, bac_layout *layout, bac_err *err)
{
    if (bac_rods_of(scene)->rod_model == BAC_ROD_RINGS)
        return bac_fail(err, BAC_EINPUT,
                        "body flagellum: rod-model rings is for the colony's rods; the "
                        "flagellum is a line of blobs (rod-model line)");
    const bac_layout_target line = {.len = (double)scene->nrods, .what = "flagellum L",
                                    .symbol = "L", .refine = BAC_FLAGELLUM_REFINE,
                                    .long_rule = 1};
    return bac_layout_resolve(scene, &line, layout, err);
}

/* No blob passes another, so the series converge faster than the
 * colony's: K = 8 ceil((kf0 + kf1 |N_lambda|) / 8) (measured in scene.c). */
static int flagellum_samples(const bac_scene *scene, const bac_layout *layout)
{
    (void)layout;
    bac_preset q = bac_quality_preset(scene->quality);
    double need = q.kf0 + q.kf1 * fabs(scene->nlambda);
    return 8 * (int)ceil(need / 8.0);
}

static int flagellum_blobs(const bac_body *self) { return self->layout.blobs_per_rod; }

static int flagellum_block(const bac_body *self)
{
    int nb = self->layout.blobs_per_rod;
    return nb > BAC_FLAGELLUM_BLOCK ? BAC_FLAGELLUM_BLOCK : nb;
}

static double flagellum_length(const bac_body *self) { return self->scene.nrods; }

extern const bac_body_kind bac_body_flagellum; /* named by the registry, kinds.c */

/* The flagellum's own parameters (its rows below): the scene holds them,
 * bac_body_own and bac_scene_block find them. */
typedef struct {
    double wave_angle; /* psi0, degrees, (0, 90) */
} flagellum_own;

static const bac_param flagellum_rows[] = {
    {.name = "wave-angle", .metavar = "PSI", .unit = "deg", .type = BAC_PARAM_DOUBLE,
     .min = 0, .max = 90, .min_open = 1, .max_open = 1, .def = 45,
     .help = "flagellum only: peak tangent angle psi0 of the wave psi = psi0 sin(k s + 2 pi t)",
     .offset = offsetof(flagellum_own, wave_angle)},
    {.name = NULL},
};

static void flagellum_body_shape(const bac_body *self, double t, double *pos, double *w)
{
    const bac_scene *s = &self->scene;
    const flagellum_own *own = bac_body_own(self);
    bac_flagellum_shape(self->layout.blobs_per_rod, self->layout.blob_spacing,
                        (double)s->nrods, s->nlambda, own->wave_angle * PI / 180.0, t, pos, w);
}

static void flagellum_describe(const bac_scene *s, char *buf, size_t cap)
{
    const flagellum_own *own = bac_scene_block(s, &bac_body_flagellum);
    snprintf(buf, cap, "flagellum L = %d h, diameter h, N_lambda = %g, psi0 = %g deg",
             s->nrods, s->nlambda, own->wave_angle);
}

static const char *const flagellum_params[] = {"nlambda", NULL};

/* Its own defaults: a flagellum 50 h long (aspect 50, a sperm tail's) with
 * one wavelength along it, where the colony's 16 h and 0.2 would be a
 * short filament that barely swims. */
static const char *const flagellum_defaults[] = {"nrods=50", "nlambda=1", NULL};

const bac_body_kind bac_body_flagellum = {
    .name = "flagellum",
    .help = "a flagellum of length nrods h and diameter h with a sine-generated wave",
    .flags = BAC_KIND_HALF_MIRROR,
    .params = flagellum_params,
    .own = flagellum_rows,
    .own_size = sizeof(flagellum_own),
    .layout = flagellum_layout,
    .samples = flagellum_samples,
    .blobs = flagellum_blobs,
    .block = flagellum_block,
    .length = flagellum_length,
    .shape = flagellum_body_shape,
    .describe = flagellum_describe,
    .blobs_where = "along the flagellum",
    .defaults = flagellum_defaults,
};
