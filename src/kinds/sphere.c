/*
 * sphere.c: a rigid sphere of blobs, passive (docs/model.md section 13):
 * cargo that a colony's flow carries, free, force- and torque-free unless
 * something pushes it (the repulsion).
 *
 * Its parameter of its own, sphere-radius R (h), is the radius of the
 * blobs' centres. The blobs cover that sphere on a Fibonacci lattice,
 * n = max(12, round(4 pi R^2 / (sqrt(3)/2 s^2))) of them at about the
 * quality preset's spacing s (0.55 h at standard: a hexagonal lattice of
 * that spacing has that area a blob), each of radius s / 2, so
 * neighbours about touch. Nothing slides; L_c is its diameter 2 R. Its
 * hydrodynamic radius, from the drag of one solve, is in docs/model.md
 * section 13 and tests/test_evolve.c.
 *
 * Nothing here prints; init allocates the lattice (released by release).
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/body.h"

static const double PI = 3.14159265358979323846;

typedef struct {
    double radius; /* R, h */
} sphere_own;

static const bac_param sphere_rows[] = {
    {.name = "sphere-radius", .metavar = "R", .unit = "h", .type = BAC_PARAM_DOUBLE,
     .min = 0.5, .max = 100, .def = 2,
     .help = "body sphere: the radius of its blobs' centres",
     .offset = offsetof(sphere_own, radius), .quiet = 1},
    {.name = NULL},
};

extern const bac_body_kind bac_body_sphere;

static double radius_of(const bac_scene *scene)
{
    return ((const sphere_own *)bac_scene_block(scene, &bac_body_sphere))->radius;
}

static int count_for(double R, double s)
{
    int n = (int)lround(4.0 * PI * R * R / (0.5 * sqrt(3.0) * s * s));
    return n < 12 ? 12 : n;
}

static bac_status sphere_layout(const bac_scene *scene, bac_layout *layout, bac_err *err)
{
    (void)err;
    /* a given blob radius a (--blob-radius: to share one radius with a
     * colony in one scene) sets the spacing 2a; else the preset's */
    double s = scene->blob_radius > 0.0 ? 2.0 * scene->blob_radius
                                        : bac_quality_preset(scene->quality).spacing;
    double R = radius_of(scene);
    if (layout) {
        memset(layout, 0, sizeof *layout);
        layout->blobs_per_rod = count_for(R, s);
        layout->blob_radius = 0.5 * s;
        layout->blob_spacing = s;
        layout->rings = layout->blobs_per_rod;
        layout->ring_blobs = 1;
        layout->rule = BAC_LAYOUT_GIVEN;
        layout->err_par = layout->err_perp = layout->err_rot = NAN;
    }
    return BAC_OK;
}

/* The Fibonacci lattice on the sphere of radius R: point k at height
 * z = 1 - (2k + 1)/n, turned by the golden angle from the last. */
static bac_status sphere_init(bac_body *self, const bac_scene *scene, bac_err *err)
{
    int n = self->layout.blobs_per_rod;
    double R = radius_of(scene), *p = malloc(3 * (size_t)n * sizeof *p);
    if (!p)
        return bac_fail(err, BAC_ENOMEM, "sphere: out of memory for %d blobs", n);
    const double golden = PI * (3.0 - sqrt(5.0));
    for (int k = 0; k < n; k++) {
        double z = 1.0 - (2.0 * k + 1.0) / n, r = sqrt(1.0 - z * z), phi = golden * k;
        p[3 * k] = R * r * cos(phi);
        p[3 * k + 1] = R * r * sin(phi);
        p[3 * k + 2] = R * z;
    }
    self->state = p;
    return BAC_OK;
}

static void sphere_release(bac_body *self) { free(self->state); }

static int sphere_samples(const bac_scene *scene, const bac_layout *layout)
{
    (void)scene;
    (void)layout;
    return 2;
}

static int sphere_blobs(const bac_body *self) { return self->layout.blobs_per_rod; }

static double sphere_length(const bac_body *self) { return 2.0 * radius_of(&self->scene); }

static void sphere_shape(const bac_body *self, double t, double *pos, double *w)
{
    (void)t;
    size_t n = (size_t)self->layout.blobs_per_rod;
    memcpy(pos, self->state, 3 * n * sizeof *pos);
    if (w)
        memset(w, 0, 3 * n * sizeof *w);
}

static void sphere_describe(const bac_scene *scene, char *buf, size_t cap)
{
    snprintf(buf, cap, "a rigid sphere of blobs, R = %g h (passive)", radius_of(scene));
}

const bac_body_kind bac_body_sphere = {
    .name = "sphere",
    .help = "a rigid sphere of blobs, passive (cargo)",
    .own = sphere_rows,
    .own_size = sizeof(sphere_own),
    .layout = sphere_layout,
    .init = sphere_init,
    .release = sphere_release,
    .samples = sphere_samples,
    .blobs = sphere_blobs,
    .block = sphere_blobs,
    .length = sphere_length,
    .shape = sphere_shape,
    .describe = sphere_describe,
    .blobs_where = "on the sphere",
};
