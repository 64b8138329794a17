/*
 * scene.h: the parameters of one bacillaria scene and the one table that
 * names them (MODEL.md section 1 and 2).
 *
 * The parameter table (bac_params) is the single source of truth for every
 * scene parameter: its name (the long CLI flag and the scene-file key), unit,
 * range, default and help text. The CLI builds its getopt_long options from
 * it, the scene-file reader (src/io/scene_file.c) looks keys up in it, and
 * later the TUI sliders will read their ranges from it.
 *
 * Units: lengths of the cell and of the blob layout are in units of the rod
 * diameter h; the amplitude is A / L_r; nlambda is the number of wavelengths
 * along the colony (or along the flagellum); wave-angle is in degrees.
 *
 * Bodies (MODEL.md section 6): body colony is the sliding colony of section
 * 1; body flagellum is a slender filament of diameter h and length
 * L = nrods h carrying a sine-generated travelling wave of nlambda
 * wavelengths and peak tangent angle wave-angle (src/model/flagellum.h).
 * aspect, amplitude, rod-model and ring-blobs are the colony's; the
 * flagellum ignores aspect and amplitude and refuses rod-model rings.
 *
 * Blob layout: blobs_per_rod, blob_radius and blob_spacing are "auto" (0)
 * unless the user set them. bac_scene_layout() resolves them with the
 * provisional rule documented there (until the calibration issue lands).
 *
 * Nothing here prints; errors come back in bac_err.
 */
#ifndef BAC_SCENE_H
#define BAC_SCENE_H

#include <stddef.h>

#include "../core/bac_err.h"

typedef struct {
    int nrods;            /* N >= 2 */
    double aspect;        /* L_r / h */
    double nlambda;       /* N_lambda = (N - 1) dphi / (2 pi) */
    double amplitude;     /* alpha = A / L_r, in [0, 1) */
    int samples;          /* time samples per period, >= 2; 0 = auto */
    int blobs_per_rod;    /* n_b, 0 = auto */
    double blob_radius;   /* a / h, 0 = auto */
    double blob_spacing;  /* s / h, 0 = auto */
    int rod_model;        /* bac_rod_model: line of blobs, or rings on the surface */
    int ring_blobs;       /* rings model: blobs per ring, 0 = auto (6) */
    int quality;          /* bac_quality: the automatic resolution and samples */
    int body;             /* bac_body: the colony, or a flagellum */
    double wave_angle;    /* flagellum: peak tangent angle psi0, degrees, (0, 90) */
} bac_scene;

typedef enum { BAC_BODY_COLONY = 0, BAC_BODY_FLAGELLUM = 1 } bac_body;

/* BAC_EINPUT "<what>: body flagellum is not supported, only the colony"
 * unless scene is a colony: for the parts that draw or model rods (render,
 * movie, tui, rft, instant, live). */
bac_status bac_scene_require_colony(const bac_scene *scene, const char *what, bac_err *err);

typedef enum { BAC_QUALITY_PREVIEW = 0, BAC_QUALITY_STANDARD = 1, BAC_QUALITY_FINE = 2 } bac_quality;

/* What a preset sets where the user did not: the spacing target of the
 * calibrated line (h) and the samples rule K = 8 ceil((k0 + k1 alpha n) / 8)
 * (n the stations along a rod); for the flagellum
 * K = 8 ceil((kf0 + kf1 |N_lambda|) / 8). Measured errors in the README
 * and in scene.c. */
typedef struct {
    double spacing, k0, k1;
    double kf0, kf1;
} bac_preset;

bac_preset bac_quality_preset(int quality);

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

typedef enum { BAC_PARAM_INT, BAC_PARAM_DOUBLE } bac_param_type;

typedef struct {
    const char *name;     /* long flag and scene-file key, e.g. "blobs-per-rod" */
    const char *metavar;  /* e.g. "N", "P" (for --help) */
    const char *unit;     /* e.g. "h", "1", "L_r" */
    bac_param_type type;
    double min, max;      /* allowed closed range [min, max] ... */
    int min_open;         /* ... except min excluded when set (e.g. aspect > 0) */
    int max_open;         /* ... max excluded when set (e.g. amplitude < 1) */
    double def;           /* default; for layout params 0 means "auto" */
    int auto_allowed;     /* default is "auto" (layout parameters) */
    const char *help;     /* one line */
    const char *why_range;/* reason shown when out of range, may be NULL */
    size_t offset;        /* offsetof(bac_scene, field) */
    const char *choices;  /* int parameters named by words, "line|rings"; else NULL */
} bac_param;

/* The table, its length in *count. Static storage, never freed. */
const bac_param *bac_params(size_t *count);

/* Look up by name (accepts '_' for '-'); NULL if unknown. */
const bac_param *bac_param_find(const char *name);

/* Every parameter at its default. */
void bac_scene_defaults(bac_scene *scene);

/* Parse text as the value of parameter p and store it in scene.
 * Errors (BAC_EINPUT) name the parameter and the text:
 *   "nrods must be >= 2, got 1", "aspect: not a number: 'abc'". */
bac_status bac_scene_set(bac_scene *scene, const bac_param *p, const char *text,
                         bac_err *err);

/* Check the whole scene (cross-parameter rules, e.g. the blob line must fit
 * in the rod) and resolve the blob layout into *layout (may be NULL). */
bac_status bac_scene_layout(const bac_scene *scene, bac_layout *layout,
                            bac_err *err);

/* Time samples per period: scene->samples if set, else the automatic rule
 * (documented in scene.c) that keeps U_swim accurate to 1e-4 relative. */
int bac_scene_samples(const bac_scene *scene, const bac_layout *layout);

/* Strict number parsers: the whole text must be one finite number
 * (leading/trailing blanks allowed). what names the value in the message. */
bac_status bac_parse_double(const char *text, const char *what, double *out,
                            bac_err *err);
bac_status bac_parse_int(const char *text, const char *what, int *out,
                         bac_err *err);

#endif
