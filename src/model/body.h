/*
 * body.h: a body made from a scene, through its kind (kinds.h).
 *
 * bac_body_init checks the scene's ranges, resolves the blob layout with
 * the kind's rule, lets the kind set itself up (the colony makes its
 * sliding law, sliding.h) and verifies the declared symmetry; the other
 * calls go through the kind's table. Callers never ask which kind a body
 * is; they ask what it has (bac_body_has).
 *
 * Units: lengths in h (the rod diameter), times in T, mu = 1, the body
 * frame centred on the centre of mass. bac_body_length is the length
 * scale L_c in h: output lengths are in L_c (docs/model.md section 1), and this
 * is the one place that says what L_c is.
 *
 * Symmetry. A kind with BAC_KIND_HALF_MIRROR declares that its shape at
 * t + T/2 is the mirror image x' -> -x' of its shape at t (the colony only
 * when its sliding law declares L_n(t + T/2) = -L_n(t); the flagellum
 * always). bac_body_init verifies that on four instants to 1e-12 of the
 * body's size (rod centres and sliding velocities for a body of rods, every
 * blob otherwise), refuses a declaration that does not hold (BAC_EINPUT)
 * and sets half_mirror; the period analysis takes the half-period shortcut
 * only then, and otherwise integrates the whole period.
 *
 * Memory: a bac_body is a value the caller owns; bac_body_free releases
 * what its law allocated (a zeroed body is a no-op). Nothing prints.
 */
#ifndef BAC_BODY_H
#define BAC_BODY_H

#include "core/bac_err.h"
#include "core/constraint.h"
#include "core/mobility.h"
#include "model/kinds.h"
#include "model/rod.h"
#include "model/scene.h"
#include "model/sliding.h"

typedef struct bac_body {
    const bac_body_kind *kind;
    bac_scene scene;      /* what it was made from */
    bac_layout layout;
    bac_sliding law;      /* kinds that slide (the colony); else zeroed */
    int half_mirror;      /* mirror symmetry declared and verified */
    double rod_z0;        /* kinds with rods: rod n (0-based) has its axis at
                             z'_n = rod_z0 + n (h): -(N - 1)/2 for the colony
                             (centred), 1/2 + g above the wall when anchored */
    void *state;          /* what the kind's init made from its parameters (kinds.h),
                             released by its release; NULL for kinds without */
    /* The instances of a kernel and a constraint that declare rows of their
     * own (core/mobility.h, constraint.h: own): the registered table with
     * data = its rows' block in scene above, made by bac_body_init (the
     * kind's constraint and kernel) and bac_body_solve_kernel (the asked
     * kernel); zeroed (name NULL) when unused. Valid while the body lives,
     * where it was made (a bac_body moved by value keeps pointing at the
     * old one's). */
    bac_mobility kernel_inst;
    bac_constraint constraint_inst;
} bac_body;

/* The kind a scene names, NULL if its index is outside the registry. */
const bac_body_kind *bac_scene_body_kind(const bac_scene *scene);

bac_status bac_body_init(bac_body *self, const bac_scene *scene, bac_err *err);
void bac_body_free(bac_body *self);
/* Give a sliding body (the colony) a law of any kind, registered or not
 * (a library's, a test's), and verify its symmetry again. */
bac_status bac_body_set_law(bac_body *self, const bac_sliding_kind *kind, bac_err *err);

/* The body kind's own parameters (its struct: kinds.h, own), NULL when it
 * declares none: bac_scene_block of the scene it was made from. */
const void *bac_body_own(const bac_body *self);

int bac_body_blobs(const bac_body *self);
int bac_body_block(const bac_body *self);
/* Samples per period: the scene's, else the kind's rule. */
int bac_body_samples(const bac_body *self);
double bac_body_length(const bac_body *self);
void bac_body_shape(const bac_body *self, double t, double *pos, double *w);
/* Rod centres and velocities; zeros (nrods each) for a body without rods
 * (so the mean shear of a period is 0 there: it is a colony quantity). */
void bac_body_rods(const bac_body *self, double t, double *x, double *v);
/* Whether the body's kind has every flag of `flags`. */
int bac_body_has(const bac_body *self, unsigned flags);

/* For a body with rods (BAC_KIND_RODS: its blobs laid out rod by rod,
 * layout.blobs_per_rod each): the load each rod puts on the fluid from the
 * blob forces lambda (3 blobs) at time t, in the plane: loads[3n + 0..2] =
 * (F_x, F_z, T_y) of rod n, the torque about the rod centre (x'_n(t), 0,
 * z'_n). Units those of lambda (and lambda times h). */
void bac_body_rod_loads(const bac_body *self, double t, const double *pos,
                        const double *lambda, double *loads);
/* For kinds of rods: the blobs of rods at x'_n = xr[n], z'_n = rod_z0 + n
 * sliding at vr[n] along e'_x (the layout's blobs of each rod, rod by
 * rod) into pos and w (3 blobs each; w may be NULL). */
void bac_body_place_rods(const bac_body *self, const double *xr, const double *vr, double *pos,
                         double *w);

/* The body's constraint when it holds the body (no rigid motion: the
 * anchored colony's prescribed), else NULL: a free swimmer. */
const bac_constraint *bac_body_held(const bac_body *self);

/* The kernel a solve of the body uses, given the one the caller asks for
 * (NULL: the default, RPY): a kind that names a kernel (the anchored
 * colony: wall) gets it, and an asked one must then be that one; a
 * half-space kernel is only for such a body. A registered kernel that
 * declares rows of its own and carries no data comes back as the body's
 * instance of it (kernel_inst: its data the rows' block in the body's
 * scene); one that carries data is an instance already (the caller's) and
 * comes back as it is; a kernel without rows comes back as asked (rpy,
 * stokeslet, wall). BAC_EINPUT with words, also for a kernel with rows
 * that is not registered (its rows are in no scene). */
bac_status bac_body_solve_kernel(bac_body *self, const bac_mobility *asked,
                                 const bac_mobility **kernel, bac_err *err);

/* The constraint kind and the mobility kernel the body's kind names
 * (kinds.h), found in the core's registries; NULL: free, and the caller's
 * kernel (RPY). One that declares rows of its own is the body's instance
 * of it (constraint_inst, kernel_inst), made by bac_body_init. */
const bac_constraint *bac_body_constraint(const bac_body *self);
const bac_mobility *bac_body_kernel(const bac_body *self);


/* BAC_EINPUT "<what>: body <name> is not supported, only the <names of the
 * kinds that have them>" unless the scene's body kind has every flag of
 * `flags` (render, movie, tui, RFT: BAC_KIND_RODS). */
bac_status bac_scene_require(const bac_scene *scene, unsigned flags, const char *what,
                             bac_err *err);

#endif
