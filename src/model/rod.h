/*
 * rod.h: one rod's blob layout, the geometry shared by every body made of
 * blobs on a straight axis (docs/model.md sections 2 and 3).
 *
 * A layout says how many blobs a rod has, their radius and spacing (units
 * of the rod diameter h), the rod model (a line of blobs on the axis, or
 * rings of blobs on the surface), how the layout was made (the rule) and
 * how far its frictions are from the cylinder's. bac_rod_blob places blob b
 * relative to the rod centre. Which layout a scene gets is decided by its
 * body kind (src/model/layout.h has the rules the colony and the flagellum
 * share); this file only describes a layout.
 *
 * A leaf of the model: it includes nothing of the model, so the calibration
 * (which builds rods to fit them) and the bodies can both use it without a
 * cycle. Nothing here allocates or prints.
 */
#ifndef BAC_ROD_H
#define BAC_ROD_H

typedef enum { BAC_ROD_LINE = 0, BAC_ROD_RINGS = 1 } bac_rod_model;

typedef enum {
    BAC_LAYOUT_CALIBRATED = 0, /* the calibrated default (calibrate.h) */
    BAC_LAYOUT_CALIBRATED_NB,  /* n_b given, a and s calibrated */
    BAC_LAYOUT_GIVEN,          /* all three given */
    BAC_LAYOUT_FALLBACK,       /* radius or spacing given, or aspect outside
                                  the reference: uncalibrated rule */
    BAC_LAYOUT_FLAGELLUM_LONG  /* flagellum longer than the reference's 30 h:
                                  a and s of the calibrated line at L/h = 30,
                                  n_b = round(L / s) */
} bac_layout_rule;

/* The resolved blob layout of one rod, in units of h, with how it was made
 * and how far its frictions are from the cylinder's ((blob - cylinder) /
 * cylinder; NaN where the aspect is outside the reference's 2..30). For
 * the flagellum the "rod" is the whole flagellum (aspect L/h = nrods):
 * blobs_per_rod is its blob count, blob_spacing the arclength between
 * neighbouring blobs, and the frictions are those of the straight line. */
typedef struct {
    int blobs_per_rod;   /* all blobs of one rod */
    double blob_radius;
    double blob_spacing; /* along the axis: between blobs (line) or rings */
    bac_layout_rule rule;
    double err_par, err_perp, err_rot;
    bac_rod_model model;
    int rings;           /* stations along the axis: n_b (line) or rings */
    int ring_blobs;      /* blobs per ring (1 for the line) */
    double ring_radius;  /* radius of the rings' blob centres (0 for the line) */
} bac_layout;

/* Position of blob b (0 .. blobs_per_rod - 1) relative to the rod centre,
 * rod axis along x. Line: x = (b - (n_b - 1)/2) s. Rings: blob 0 and the
 * last blob cap the ends on the axis, in the end rings' planes; blob
 * 1 + i m + j sits on ring i at x = (i - (n_r - 1)/2) s, angle 2 pi j / m
 * from e_z about the axis (y = R sin, z = R cos), so every rod is symmetric
 * under x -> -x and y -> -y. */
void bac_rod_blob(const bac_layout *layout, int b, double rel[3]);

/* One line naming a layout rule. */
const char *bac_layout_rule_name(bac_layout_rule rule);

/* The rods' parameters, read by the kinds made of rods that slide (the
 * colony and its anchored form; the flagellum reads rod-model to refuse
 * rings): a shared row set (core/param.h: bac_row_set), so they live in
 * a block of the scene (bac_rods_of, scene.h), not in bac_scene itself.
 * Its rows, with their ranges and help, are in rod.c. */
typedef struct bac_rod_params {
    double aspect;  /* L_r / h */
    int rod_model;  /* bac_rod_model: line of blobs, or rings on the surface */
    int ring_blobs; /* rings model: blobs per ring, 0 = auto (6) */
} bac_rod_params;

extern const struct bac_row_set bac_rod_set;
#endif
