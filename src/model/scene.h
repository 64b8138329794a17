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
 * aspect, rod-model and ring-blobs are the rods' (model/rod.h:
 * bac_rod_params, read by bac_rods_of), amplitude and sliding-law the
 * sliding's (model/sliding.h: bac_sliding_params, bac_sliding_of): shared
 * row sets that the colony and its anchored form read, each a block of
 * bac_scene.kinds and not a field of bac_scene; the flagellum ignores
 * aspect and amplitude and refuses rod-model rings.
 *
 * Wall (docs/model.md section 10): wall on puts the body above the no-slip wall
 * z = 0, anchored (the colony only: its kind's above_wall form, kinds.h),
 * wall-gap g the gap between rod 1's surface and the wall in h.
 *
 * Sliding (docs/model.md section 9): sliding-law names the colony's law in the
 * registry (kinds.h: wave, tapered, table; bac_sliding_of(scene)->sliding_law),
 * waveform its shape g as text
 * "k:c:p,..." (BAC_PARAM_WAVEFORM; the travelling-wave laws' own row,
 * src/model/sliding.c, read by bac_scene_waveform), and sliding_table (not a parameter:
 * read by src/io/sliding_file.h) the data of the law table.
 *
 * Who owns the sliding data (model/sliding.h: counted, immutable). A scene
 * that a maker fills owns one reference to its sliding_table: the CLI's
 * parse (bac_cli_parse: the command clears its scene at the end), the
 * scene-file reader, the API's handle (src/api/api.c), the explorer's
 * worker and its snapshots (src/tui/tui_worker.c). Such a scene is given
 * its data by bac_scene_take_sliding and drops them with bac_scene_clear.
 * A copy by value (bac_scene b = a) is a borrow: valid while a keeps its
 * reference, never cleared; every study, period, body and sweep row copies
 * its scene so, inside the call that was handed it. A copy that must
 * outlive the scene it came from, or that another thread holds while the
 * original may change, is made by bac_scene_copy and cleared by its holder.
 * A scene from bac_scene_defaults owns nothing (no data).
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
#include "core/param.h"
#include "model/rod.h"

/* The most parameters the table may have, the common rows and every
 * kind's own (bac_scene.given), and the bytes of every kind's own
 * parameters together (bac_scene.kinds): the table is built from the
 * registries once and stops the program with an assertion when a kind
 * would pass either (tests/test_kind_params.c, test_room_is_checked). */
#define BAC_SCENE_PARAMS_MAX 256
#define BAC_SCENE_KINDS_BYTES 1024

struct bac_sliding_data; /* model/sliding_data.h */

typedef struct bac_scene {
    int nrods;            /* N >= 2 */
    double nlambda;       /* N_lambda = (N - 1) dphi / (2 pi) */
    int samples;          /* time samples per period, >= 2; 0 = auto */
    int blobs_per_rod;    /* n_b, 0 = auto */
    double blob_radius;   /* a / h, 0 = auto */
    double blob_spacing;  /* s / h, 0 = auto */
    int quality;          /* bac_quality: the automatic resolution and samples */
    int body;             /* index of the body kind in the registry (kinds.h) */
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
    /* The kinds' own parameters (a kind's `own` rows, kinds.h) and the
     * shared row sets' (param.h: bac_row_set; the rods', bac_rods_of, and
     * the sliding's, bac_sliding_of in sliding.h): one block for each kind
     * or set that declares any, laid out when the table is built, read
     * through bac_scene_block and bac_scene_set_block. Plain bytes, so a
     * scene copies by value with every kind's parameters in it. */
    union {
        unsigned char bytes[BAC_SCENE_KINDS_BYTES];
        double align_double;
        long long align_ll;
        void *align_ptr;
    } kinds;
} bac_scene;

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

/* The rows (bac_param) are param.h's: the one row type of every setting. */

/* The table, its length in *count. Static storage, never freed. */
const bac_param *bac_params(size_t *count);

/* Look up by name (accepts '_' for '-'); NULL if unknown. */
const bac_param *bac_param_find(const char *name);

/* The kind (a bac_body_kind or bac_sliding_kind table) whose own row p is,
 * NULL for a common row. */
const void *bac_param_owner(const bac_param *p);

/* The block of a shared row set's parameters in scene (its struct, as its
 * rows' offsets describe it): every scene has one for each set. */
const void *bac_scene_set_block(const bac_scene *scene, const bac_row_set *set);
void *bac_scene_set_block_mut(bac_scene *scene, const bac_row_set *set);

/* The rods' parameters of scene (rod.h: bac_rod_params), const for a const
 * scene: bac_rods_of(scene)->aspect. */
#define bac_rods_of(scene)                                                                         \
    _Generic((scene), const bac_scene *: (const bac_rod_params *)bac_scene_set_block(             \
                                            (const bac_scene *)(scene), &bac_rod_set),             \
             default: (bac_rod_params *)bac_scene_set_block_mut((bac_scene *)(scene), &bac_rod_set))

/* The sliding's parameters, read by the kinds whose rods slide (the colony
 * and its anchored form) and by every law: a shared row set (param.h:
 * bac_row_set, its rows in model/sliding.c), so they live in a block of the
 * scene, not in bac_scene itself. bac_sliding_of(scene) is the block, const
 * for a const scene. */
typedef struct bac_sliding_params {
    double amplitude; /* alpha = A / L_r, in [0, 1) */
    int sliding_law;  /* index of the sliding law in the registry (kinds.h) */
    /* the law table's data (src/kinds/sliding_table.h), one reference of
     * the scene's or borrowed (the ownership rule in scene.h); not a row */
    const struct bac_sliding_data *sliding_table;
} bac_sliding_params;

extern const bac_row_set bac_sliding_set;

#define bac_sliding_of(scene)                                                                      \
    _Generic((scene), const bac_scene *: (const bac_sliding_params *)bac_scene_set_block(         \
                                            (const bac_scene *)(scene), &bac_sliding_set),         \
             default: (bac_sliding_params *)bac_scene_set_block_mut((bac_scene *)(scene),          \
                                                                    &bac_sliding_set))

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
/* The scene's waveform, the travelling-wave laws' own parameter (the row
 * of src/model/sliding.c, in the block the laws wave and tapered share):
 * the pointer is into scene, writable when scene is (as strchr's). */
bac_waveform *bac_scene_waveform(const bac_scene *scene);
int bac_scene_put(bac_scene *scene, const char *name, double v);

/* Every parameter at its default. */
void bac_scene_defaults(bac_scene *scene);

/* The ownership of the sliding data (the rule in the header comment).
 * bac_scene_copy: *dst = *src, and dst takes a reference of its own (dst
 * holds none before: fresh storage, or cleared). bac_scene_clear: the
 * scene's reference dropped, sliding_table NULL (the rest kept).
 * bac_scene_take_sliding: the caller's reference to tab (new data from a
 * reader) handed to the scene, which drops the one it held, and the law
 * becomes one that reads data (bac_sliding_kind_for_data). */
void bac_scene_copy(bac_scene *dst, const bac_scene *src);
void bac_scene_clear(bac_scene *scene);
void bac_scene_take_sliding(bac_scene *scene, const struct bac_sliding_data *tab);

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
 * the parameter's bare value, for a flag given alone): bac_param_set at
 * the scene, and p noted as given.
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

#endif
