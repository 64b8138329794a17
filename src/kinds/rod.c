/*
 * rod.c: one rigid rod, passive (docs/model.md section 13): a body that
 * only the fluid and the other bodies move, such as a particle in a shear
 * (its Jeffery orbit) or cargo. Its blobs are the colony's rod (the rods'
 * parameters aspect, rod-model, ring-blobs: the calibrated line, or rings
 * on its surface), along e'_x and centred on the origin; nothing slides
 * (its deformation velocities are 0), so a period of it swims nowhere. Its
 * length L_c is the rod's, L_r = aspect h; nrods and the sliding are not
 * read.
 *
 * A line of blobs follows any linear flow with no force (its Bretherton
 * constant is 1: no slip is imposed only at the blob centres), so a rod
 * that should tumble needs --rod-model rings.
 *
 * Nothing here allocates or prints.
 */
#include <stdio.h>
#include <string.h>

#include "model/body.h"
#include "model/layout.h"

static bac_status rod_layout(const bac_scene *scene, bac_layout *layout, bac_err *err)
{
    const bac_layout_target rod = {.len = bac_rods_of(scene)->aspect, .what = "rod L_r",
                                   .symbol = "L_r", .refine = 1.0, .long_rule = 0};
    return bac_layout_resolve(scene, &rod, layout, err);
}

/* Nothing moves within it: two samples say so. */
static int rod_samples(const bac_scene *scene, const bac_layout *layout)
{
    (void)scene;
    (void)layout;
    return 2;
}

static int rod_blobs(const bac_body *self) { return self->layout.blobs_per_rod; }

static double rod_length(const bac_body *self) { return bac_rods_of(&self->scene)->aspect; }

static void rod_shape(const bac_body *self, double t, double *pos, double *w)
{
    (void)t;
    int n = self->layout.blobs_per_rod;
    for (int b = 0; b < n; b++)
        bac_rod_blob(&self->layout, b, pos + 3 * b);
    if (w)
        memset(w, 0, 3 * (size_t)n * sizeof *w);
}

static void rod_describe(const bac_scene *scene, char *buf, size_t cap)
{
    const bac_rod_params *r = bac_rods_of(scene);
    snprintf(buf, cap, "one rigid rod, L_r/h = %g, %s (passive)", r->aspect,
             r->rod_model == BAC_ROD_RINGS ? "rings" : "line");
}

static const char *const rod_params[] = {"aspect", NULL};

const bac_body_kind bac_body_rod = {
    .name = "rod",
    .help = "one rigid rod, passive (moved only by the fluid)",
    .params = rod_params,
    .layout = rod_layout,
    .samples = rod_samples,
    .blobs = rod_blobs,
    .block = rod_blobs,
    .length = rod_length,
    .shape = rod_shape,
    .describe = rod_describe,
    .blobs_where = "in the rod",
};
