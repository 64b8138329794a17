/*
 * scene.h: the parameters of one bacillaria scene and the one table that
 * names them (docs/model.md section 1 and 2).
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
 * Bodies (docs/model.md section 6): body colony is the sliding colony of section
 * 1; body flagellum is a slender filament of diameter h and length
 * L = nrods h carrying a sine-generated travelling wave of nlambda
 * wavelengths and peak tangent angle wave-angle (src/kinds/flagellum.h),
 * a parameter of the flagellum's own: its row is in src/kinds/flagellum.c,
 * its value in the scene's block of the flagellum (bac_scene_block).
 * aspect, amplitude, rod-model and ring-blobs are the colony's; the
 * flagellum ignores aspect and amplitude and refuses rod-model rings.
 *
 * Wall (docs/model.md section 10): wall on puts the body above the no-slip wall
 * z = 0, anchored (the colony only: its kind's above_wall form, kinds.h),
 * wall-gap g the gap between rod 1's surface and the wall in h.
 *
 * Sliding (docs/model.md section 9): sliding-law names the colony's law in the
 * registry (kinds.h: wave, tapered, table), waveform its shape g as text
 * "k:c:p,..." (BAC_PARAM_WAVEFORM), and sliding_table (not a parameter:
 * set by whoever read the data, src/io/sliding_file.h) the data of the
 * law table.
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

#include "core/bac_err.h"
#include "model/rod.h"

/* A periodic waveform g(s) = sum_j c_j sin(2 pi k_j s + p_j) of at most
 * BAC_WAVEFORM_MAX harmonics (docs/model.md section 9); phases p_j in degrees.
 * The scene's text "k:c:p,..." (bac_waveform_parse); the default, the pure
 * sine, is "1:1:0". */
#define BAC_WAVEFORM_MAX 8
/* The most parameters the table may have, the common rows and every
 * kind's own (bac_scene.given), and the bytes of every kind's own
 * parameters together (bac_scene.kinds): the table is built from the
 * registries once and stops the program with an assertion when a kind
 * would pass either (tests/test_kind_params.c builds it). */
#define BAC_SCENE_PARAMS_MAX 256
#define BAC_SCENE_KINDS_BYTES 1024

typedef struct {
    int n;
    int k[BAC_WAVEFORM_MAX];
    double c[BAC_WAVEFORM_MAX], p[BAC_WAVEFORM_MAX];
} bac_waveform;

typedef struct bac_scene {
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
    int body;             /* index of the body kind in the registry (kinds.h) */
    int sliding_law;      /* colony: index of the sliding law in the registry */
    bac_waveform waveform;/* colony: the travelling wave's shape (sliding laws wave, tapered) */
    /* colony, sliding law "table": the data (src/kinds/sliding_table.h),
     * owned by whoever read them; not a parameter of the table below. */
    const struct bac_sliding_data *sliding_table;
    /* docs/model.md section 10: the colony anchored by rod 1 above the no-slip
     * wall z = 0 (its body kind's above_wall form, kinds.h); rod 1's
     * surface is wall-gap h above the wall, a parameter of the anchored
     * form's own (src/kinds/anchored.c). */
    int wall;             /* 0 off, 1 on */
    /* The parameters given explicitly (by bac_scene_set: a flag, a scene
     * file's key), one bit each by index in the table: a body kind's own
     * defaults fill only the others, and a given one the kind ignores is
     * noted (bac_scene_kind_defaults, bac_scene_unused). Room for
     * BAC_SCENE_PARAMS_MAX parameters: scene.c fails to compile with more
     * in its table (it was a 64-bit mask that a 65th would have passed by
     * silently). */
    unsigned long long given[BAC_SCENE_PARAMS_MAX / 64];
    /* The kinds' own parameters (a kind's `own` rows, kinds.h): one block
     * for each kind that declares any, laid out when the table is built,
     * read through bac_scene_block. Plain bytes, so a scene copies by
     * value with every kind's parameters in it. */
    union {
        unsigned char bytes[BAC_SCENE_KINDS_BYTES];
        double align_double;
        long long align_ll;
        void *align_ptr;
    } kinds;
} bac_scene;

/* Parse "k:c:p,..." (harmonic k an integer in 1..64, relative amplitude c
 * and phase p in degrees finite numbers; at most BAC_WAVEFORM_MAX terms, no
 * harmonic twice, not every c zero) into *w. BAC_EINPUT naming the term. */
bac_status bac_waveform_parse(const char *text, bac_waveform *w, bac_err *err);
/* The text of w ("1:1:0,2:0.3:45"), shortest round-tripping numbers. */
void bac_waveform_format(const bac_waveform *w, char *buf, size_t cap);
/* Whether w is the pure sine "1:1:0". */
int bac_waveform_is_sine(const bac_waveform *w);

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

typedef enum { BAC_PARAM_INT, BAC_PARAM_DOUBLE, BAC_PARAM_WAVEFORM } bac_param_type;

/* A row that chooses a kind (body, sliding-law, wall): the own rows of the
 * kinds it chooses among follow it in the table (bac_params). */
typedef enum {
    BAC_PARAM_SELECTS_NONE = 0,
    BAC_PARAM_SELECTS_BODY,     /* the registry's body kinds */
    BAC_PARAM_SELECTS_LAW,      /* the registry's sliding laws */
    BAC_PARAM_SELECTS_WALL_FORM /* the body kinds' above_wall forms */
} bac_param_selects;

/* One parameter. The common rows are scene.c's, with offsets into
 * bac_scene; a kind's own rows (kinds.h: own) are written with offsets into
 * its own struct of parameters, and the table built from them carries
 * offsets into the scene (into bac_scene.kinds), so every reader of the
 * table (flags, scene files, Python, the explorer) treats both alike. */
typedef struct bac_param {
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
    const char *def_text; /* BAC_PARAM_WAVEFORM: the default as text ("1:1:0") */
    const char *bare;     /* the value of the flag given alone (--wall: "on"), or NULL:
                             a value is required */
    int quiet;            /* left out of records (summary.json's scene, sweep.json)
                             while at its default: parameters added later, so that
                             the records of scenes without them stay as they were */
    bac_param_selects selects; /* a row that chooses a kind, else 0 */
} bac_param;

/* The table, its length in *count. Static storage, never freed. */
const bac_param *bac_params(size_t *count);

/* Look up by name (accepts '_' for '-'); NULL if unknown. */
const bac_param *bac_param_find(const char *name);

/* The kind (a bac_body_kind or bac_sliding_kind table) whose own row p is,
 * NULL for a common row. */
const void *bac_param_owner(const bac_param *p);

/* The block of kind's own parameters in scene (its struct, as its own rows'
 * offsets describe it), NULL when the kind declares none. kind is a
 * bac_body_kind or bac_sliding_kind table. */
const void *bac_scene_block(const bac_scene *scene, const void *kind);
void *bac_scene_block_mut(bac_scene *scene, const void *kind);

/* The value of a number parameter p in scene (an int's exactly). */
double bac_scene_value(const bac_scene *scene, const bac_param *p);
/* By name: the value of the number parameter called name, NAN when there
 * is none; and v written into its field as a hand-filled scene has it (no
 * range check: bac_scene_layout checks), 0, or -1 when there is none. For
 * a kind's own parameter read or set from outside the kind (the sweep's
 * wall-gap column, the explorer's gap). */
double bac_scene_get(const bac_scene *scene, const char *name);
int bac_scene_put(bac_scene *scene, const char *name, double v);

/* Every parameter at its default. */
void bac_scene_defaults(bac_scene *scene);

/* The body kind of the scene: its body parameter's registered kind, or
 * that kind's above_wall form when the scene's wall is on (NULL when the
 * kind has none: bac_scene_layout refuses such a scene). */
const struct bac_body_kind *bac_scene_kind(const bac_scene *scene);

/* The scene's body kind's own defaults (kinds.h: the flagellum's length
 * and wave) for every parameter not given; BAC_OK or a message. */
bac_status bac_scene_kind_defaults(bac_scene *scene, bac_err *err);
/* The given parameters the scene's body kind does not read (and another
 * kind does: "aspect" for the flagellum), as "--aspect, --amplitude" in buf
 * (empty: none). */
void bac_scene_unused(const bac_scene *scene, char *buf, size_t cap);
/* Whether parameter name was given explicitly (a flag, a scene file's key):
 * sliding data whose header fixes N refuse a given nrods that differs. */
int bac_scene_given(const bac_scene *scene, const char *name);

/* The flags that make scene from the defaults, as `bacillaria run` reads
 * them, each after a blank: " --nlambda 0.25 --waveform 1:1:0,2:0.15:0
 * --wall" ("" for the default scene). Every parameter whose value differs
 * from its default (the body kind's own default where the kind has one),
 * in table order; numbers in their shortest exact form (bac_format_double),
 * words as words, a flag that may stand alone as --name or --name=value.
 * The sliding data (sliding_table) are not a parameter: the file read is
 * the caller's to name (--sliding FILE), and sliding-law is then left
 * out. Returns the length the text needs (as snprintf; cut at cap). */
int bac_scene_flags(const bac_scene *scene, char *buf, size_t cap);

/* Parse text as the value of parameter p and store it in scene (text NULL:
 * the parameter's bare value, for a flag given alone).
 * Errors (BAC_EINPUT) name the parameter and the text:
 *   "nrods must be >= 2, got 1", "aspect: not a number: 'abc'". */
bac_status bac_scene_set(bac_scene *scene, const bac_param *p, const char *text,
                         bac_err *err);

/* Check the whole scene (every range, then the body kind's layout rule,
 * e.g. the blob line must fit in the rod) and resolve the blob layout into
 * *layout (may be NULL). */
bac_status bac_scene_layout(const bac_scene *scene, bac_layout *layout,
                            bac_err *err);

/* Time samples per period: scene->samples if set, else the body kind's
 * automatic rule (the presets above; measured in scene.c). */
int bac_scene_samples(const bac_scene *scene, const bac_layout *layout);

/* Word n (from 0) of a choice list "a|b|c" into buf (the last word for an
 * n past the end): what an int parameter with choices, or any option of
 * words, stores as n. Returns buf. */
const char *bac_choice_word(const char *choices, int n, char *buf, size_t cap);

/* Shortest "%.*g" of v that reads back as v (15 digits usually do), in
 * the C locale. The one form of every number a person sets (a flag, a
 * scene file's key, an explorer slider) wherever it is printed: frame
 * captions, summary.json's scene record, the explorer's text, the
 * reproducing command (bac_scene_flags). Returns buf. */
const char *bac_format_double(char buf[32], double v);

/* Strict number parsers: the whole text must be one finite number
 * (leading/trailing blanks allowed). what names the value in the message. */
bac_status bac_parse_double(const char *text, const char *what, double *out,
                            bac_err *err);
bac_status bac_parse_int(const char *text, const char *what, int *out,
                         bac_err *err);

#endif
