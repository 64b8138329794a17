/*
 * kinds.h: the kinds of body and of sliding law as tables of functions
 * (docs/hacking.md "kinds as tables"), and the one registry of each.
 *
 * A body kind says what a swimmer made of blobs must say so that the core
 * can solve it (docs/model.md sections 1, 4 and 6): the core
 * (src/core/solver.h) takes blob positions and deformation velocities in
 * the body frame at time t and knows nothing else; the period analysis,
 * the pictures, RFT and the forces between cells ask the body through its
 * table (src/model/body.h wraps it). A sliding law gives, for every
 * interface n = 1..N-1 between rods n and n+1, the relative displacement
 * L_n(t) and its rate (docs/model.md section 9; src/model/sliding.h wraps it).
 *
 * Nothing outside the registries tests which kind a body or a law is:
 * what a kind can or cannot do is a flag in its table, the scene
 * parameters a body kind reads are listed in its table, and a kind with a
 * role (the default law, the law that takes data) is found by a registry
 * function below, never by its name (scripts/check-kind-names, run by
 * `make test`, holds src/ to this). Adding a kind is
 * one new file defining its table and its name in the registry's list
 * (kinds.c); the words of the scene's body and sliding-law parameters are
 * made from the registries, in their order.
 *
 * This header includes no other model header (the tables only point to
 * the structs they work on), so the parameter table (scene.c) can read the
 * registries' words without an include cycle.
 */
#ifndef BAC_KINDS_H
#define BAC_KINDS_H

#include <stddef.h>

#include "core/bac_err.h"
#include "model/rod.h"

struct bac_scene;
struct bac_body;
struct bac_sliding;
struct bac_param;

/* ---- body kinds ------------------------------------------------------ */

enum {
    BAC_KIND_RODS = 1 << 0,       /* made of nrods rigid rods of one layout: they can be
                                     drawn, modelled by RFT and have forces between them */
    BAC_KIND_HALF_MIRROR = 1 << 1 /* declares the half-period mirror symmetry (the colony:
                                     when its sliding law declares it too) */
};

typedef struct bac_body_kind {
    const char *name; /* the word of the scene's body parameter */
    const char *help; /* one line */
    unsigned flags;
    /* Scene parameters this kind reads beyond nrods, the layout, the
     * samples and its own: names of the parameter table (scene.h),
     * NULL-terminated. */
    const char *const *params;
    /* Its own parameters (NULL: none): rows of the parameter table
     * (scene.h: name, unit, range, default, help), ended by a row whose
     * name is NULL, each row's offset an offsetof into the kind's struct of
     * parameters (own_size bytes). The table lists them after the row that
     * chooses the kind; every scene holds the block (bac_scene_block). */
    const struct bac_param *own;
    size_t own_size;
    /* The blob layout for the scene (ranges already checked); layout may be
     * NULL (check only). */
    bac_status (*layout)(const struct bac_scene *scene, bac_layout *layout, bac_err *err);
    /* Kind-specific set-up once the layout is known (the colony makes its
     * sliding law): what it allocates from its parameters goes in
     * self->state, released by release (called when state is not NULL);
     * either may be NULL. */
    bac_status (*init)(struct bac_body *self, const struct bac_scene *scene, bac_err *err);
    void (*release)(struct bac_body *self);
    /* Time samples per period when the scene does not set them. */
    int (*samples)(const struct bac_scene *scene, const bac_layout *layout);
    int (*blobs)(const struct bac_body *self);
    /* Blobs per block of the iterative solver's block preconditioner. */
    int (*block)(const struct bac_body *self);
    /* The length scale L_c, in h. */
    double (*length)(const struct bac_body *self);
    /* Blob positions and deformation velocities (3 blobs() each, body
     * frame, packed xyz) at t (T); w may be NULL. */
    void (*shape)(const struct bac_body *self, double t, double *pos, double *w);
    /* BAC_KIND_RODS kinds (else NULL): rod centres x'_n(t) along e'_x (rod
     * n sits at z'_n = rod_z0 + n, body.h) and sliding velocities, nrods each
     * (either may be NULL). */
    void (*rods)(const struct bac_body *self, double t, double *x, double *v);
    /* The scene in one line for a report ("N = 16 rods, L_r/h = 8.7, ...")
     * and the words for where the layout's blobs are ("per rod"). */
    void (*describe)(const struct bac_scene *scene, char *buf, size_t cap);
    const char *blobs_where;
    /* How the body is held and in which fluid (docs/model.md sections 4 and 10):
     * the constraint kind's and the mobility kernel's registry names
     * (src/core/constraint.h, mobility.h); NULL: free, and the kernel the
     * period's options give (RPY). */
    const char *constraint;
    const char *kernel;
    /* The same body anchored above the no-slip wall z = 0 (the scene's
     * wall on), or NULL when the kind has no such form. */
    const struct bac_body_kind *above_wall;
    /* The kind's own defaults, "name=value", NULL-terminated (NULL: the
     * table's): applied to the parameters the user did not give. */
    const char *const *defaults;
} bac_body_kind;

/* ---- sliding-law kinds ----------------------------------------------- */

enum {
    BAC_SLIDING_HALF_ANTISYMMETRIC = 1 << 0, /* declares L_n(t + T/2) = -L_n(t) for every n
                                                (odd harmonics only); verified at set-up */
    BAC_SLIDING_DATA = 1 << 1 /* its L_n(t) are given as data, the scene's sliding_table:
                                 nlambda, amplitude and the waveform are unused, the data's
                                 columns fix nrods (and, read in L_r, the aspect they were read
                                 with); whoever loads sliding data sets the scene's law to
                                 bac_sliding_kind_for_data(its law) */
};

typedef struct bac_sliding_kind {
    const char *name; /* the word of the scene's sliding-law parameter */
    const char *help; /* one line */
    unsigned flags;
    /* Its own parameters, as a body kind's (own, own_size above). */
    const struct bac_param *own;
    size_t own_size;
    /* Set up the law for the scene (amplitude A, the wave...); may be NULL.
     * What it allocates goes in self->data and is freed by release. */
    bac_status (*init)(struct bac_sliding *self, const struct bac_scene *scene, bac_err *err);
    /* L_n(t) (h) and dL_n/dt (h / T) for n = 1..N-1 into L[0..N-2] and
     * dL[0..N-2]; either may be NULL. */
    void (*eval)(const struct bac_sliding *self, double t, double *L, double *dL);
    void (*release)(struct bac_sliding *self); /* may be NULL */
    /* Whether this law (with its parameters) declares the half-period
     * antisymmetry; NULL: the flag BAC_SLIDING_HALF_ANTISYMMETRIC says. */
    int (*antisymmetric)(const struct bac_sliding *self);
    /* max over t and n of |L_n(t)| (h), for the overlap check (neighbours
     * must keep overlapping: < L_r); NULL: not checked. */
    double (*peak)(const struct bac_sliding *self);
    /* Instants (in [0, 1) T) where the colony's shape is mirror symmetric
     * about its mid-plane (tm) and centrally symmetric (tc), two each:
     * returns 1, or 0 when this law has none; NULL: none. */
    int (*symmetric_instants)(const struct bac_sliding *self, double tm[2], double tc[2]);
    /* The fewest time samples per period the scene's law needs (a law of
     * data: 4 a row), which a body kind's samples rule takes as a floor;
     * NULL: none of its own. */
    int (*samples)(const struct bac_scene *scene);
    /* The law in the words of a body's one-line description, in place of
     * the travelling wave's N_lambda and alpha ("sliding data FILE (40
     * rows)"): returns 1 when it wrote them, 0 to leave the parameters to
     * the body; NULL: 0. */
    int (*describe)(const struct bac_scene *scene, char *buf, size_t cap);
} bac_sliding_kind;

/* ---- the registries -------------------------------------------------- */

/* Kinds by index in the order of the parameter's words; NULL outside. */
const bac_body_kind *bac_body_kind_at(int index);
const bac_sliding_kind *bac_sliding_kind_at(int index);
/* The index of the law called name (the scene's sliding_law), -1 if none:
 * for the user's word (--sliding-law, a scene file), never a literal. */
int bac_sliding_kind_find(const char *name);
/* Kinds by role, from the registry's order and flags:
 * - the default law, the first registered (the travelling sine wave of
 *   docs/model.md section 1): the scene's default sliding-law and the
 *   reference a gait search compares with;
 * - the law sliding data are read with: chosen when it takes data
 *   (BAC_SLIDING_DATA: the user named such a law), else the first
 *   registered law that does; -1 if none (pass -1 for the registry's);
 * - whether the law at index has every flag of flags (0 outside). */
int bac_sliding_kind_default(void);
int bac_sliding_kind_for_data(int chosen);
int bac_sliding_kind_has(int index, unsigned flags);
/* The registered body kind whose above_wall form is form (the free colony
 * for the anchored one), NULL if none: what a kind's wall form reuses of
 * its free form goes through that table. */
const bac_body_kind *bac_body_kind_free_form(const bac_body_kind *form);
/* A kind of a library's or a test's, after the registered ones: one line
 * of the caller's, as a line of the lists in kinds.c is for the kinds of
 * src/kinds. Only before the first scene is made (the parameter table and
 * the words are built from the registries once, then fixed): BAC_EINPUT
 * then, or when the name is taken or the registry is full. */
bac_status bac_body_kind_register(const bac_body_kind *kind, bac_err *err);
bac_status bac_sliding_kind_register(const bac_sliding_kind *kind, bac_err *err);
/* Fix the registries (the parameter table calls it when it is built). */
void bac_kinds_freeze(void);
/* Whether a body kind reads scene parameter name: one of its params or of
 * its own rows (e.g. "wave-angle"). */
int bac_body_kind_uses(const bac_body_kind *kind, const char *name);
/* "colony|flagellum", "wave|tapered": static storage. */
const char *bac_body_words(void);
const char *bac_sliding_words(void);
/* "wave: <its help>; tapered: <its help>": static storage. */
const char *bac_sliding_helps(void);

/* The kinds are defined each in its own file (bac_body_colony in
 * colony.c, bac_sliding_wave in sliding_wave.c, ...) and named only by
 * the registry. */

#endif
