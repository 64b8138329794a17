/*
 * rod.c: blob positions in a rod and the names of the layout rules, see
 * rod.h.
 */
#include "model/rod.h"

#include <math.h>
#include <stddef.h>

#include "core/param.h"

static const double PI = 3.14159265358979323846;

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

const char *bac_layout_rule_name(bac_layout_rule rule)
{
    switch (rule) {
    case BAC_LAYOUT_FLAGELLUM_LONG:
        return "flagellum longer than the cylinder reference (30 h): a and s of the calibrated "
               "line at L/h = 30, n_b = max(2, round(L / s)), (n_b - 1) s <= L";
    case BAC_LAYOUT_CALIBRATED:
        return "calibrated default: n_b = max(2, ceil(L_r / 0.55 h)) (fewer where that "
               "misses the cylinder by > 2%), a and s fitted to the cylinder frictions";
    case BAC_LAYOUT_CALIBRATED_NB:
        return "calibrated for the given blobs-per-rod: a and s fitted to the cylinder "
               "frictions";
    case BAC_LAYOUT_GIVEN:
        return "given";
    default:
        return "uncalibrated fallback for the unset values: a = 0.5 h, "
               "n_b = max(1, round(L_r / a)), s = L_r / n_b";
    }
}

/* The rods' rows (rod.h: bac_rod_params); the scene's common table says
 * where in the table each appears (src/model/scene.c). */
static const bac_param rod_rows[] = {
    {.name = "aspect", .metavar = "P", .unit = "1", .type = BAC_PARAM_DOUBLE,
     .min = 0, .max = 1000, .min_open = 1, .def = 8.7,
     .help = "aspect ratio L_r / h of one rod",
     .offset = offsetof(bac_rod_params, aspect)},
    {.name = "rod-model", .metavar = "line|rings", .unit = "1", .type = BAC_PARAM_INT,
     .min = 0, .max = 1, .def = 0,
     .help = "rod model: a line of blobs on the axis, or rings of blobs on the surface",
     .offset = offsetof(bac_rod_params, rod_model), .choices = "line|rings"},
    {.name = "ring-blobs", .metavar = "m", .unit = "1", .type = BAC_PARAM_INT,
     .min = 3, .max = 64, .def = 0, .auto_allowed = 1,
     .help = "rings model: blobs per ring (auto: 6)",
     .offset = offsetof(bac_rod_params, ring_blobs)},
    {.name = NULL},
};

const bac_row_set bac_rod_set = {.rows = rod_rows, .size = sizeof(bac_rod_params)};
