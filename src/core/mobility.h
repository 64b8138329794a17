/*
 * mobility.h: the blob mobility as a kind (docs/hacking.md "kinds as tables"). A kernel is a
 * const table of functions with a name; mobility.c holds the registry
 * (bac_mobility_find for the user's --kernel word; by role, bac_mobility_default
 * and bac_mobility_with). Kernels today: rpy (rpy.c, the model, docs/model.md
 * section 2) and stokeslet (stokeslet.c, the singular Oseen tensor, for the
 * stability study) and wall (wall.c, RPY above a no-slip wall at z = 0,
 * section 10: BAC_MOB_HALF_SPACE, blobs above the wall only; the anchored
 * colony's, named by its body kind). The solver (solver.h), CG (cg.h), the flow field
 * (flow/flow.c) and the studies call a kernel only through its table and
 * never ask which kernel it is: what a kernel cannot do is a flag, and a
 * kernel with a role is found by its flags (scripts/check-kind-names).
 *
 * What a kernel computes, for n blobs of one radius a in viscosity mu at
 * positions pos (packed xyz triples, 3n), lambda the force each blob exerts
 * on the fluid and u = M lambda the blob velocities:
 *   pair      the 3x3 block M(ri, rj), row-major: m[3p + q] is velocity
 *             component p of the blob at ri per unit force component q on
 *             the blob at rj. Both positions are given (a wall kernel
 *             depends on the heights, not only on ri - rj); ri == rj (the
 *             same three numbers) is the self mobility of a blob at ri.
 *   assemble  the lower triangle of the 3n x 3n matrix, column-major with
 *             leading dimension ld: row and column 3i + c are component c
 *             (x y z) of blob i. Only the lower triangle is written (what
 *             Cholesky, dpotrf 'L', reads).
 *   assemble_planar  the same for blobs taken in y = 0 (y is not read):
 *             2n x 2n, row 2i is x of blob i, 2i + 1 its z. Exact when the
 *             kernel has BAC_MOB_KEEPS_PLANE_Y0; NULL otherwise.
 *   apply     Q = M P without storing M, for ncol vectors at once (what CG
 *             needs). Vectors are row-interleaved: P[row * ld + k] is row
 *             `row` of vector k, k < ncol <= ld, rows as in assemble
 *             (ncomp 3) or assemble_planar (ncomp 2). NULL unless
 *             BAC_MOB_MATRIX_FREE.
 *   velocity  the fluid velocity u[3] at a tracer point x (radius 0) from
 *             the blob forces lambda (3n).
 * Every method gets the kernel's own table first (so generic methods such
 * as bac_mobility_assemble_pairs can call the kernel's pair).
 *
 * Units: whatever the caller uses consistently; M has units 1/(mu length).
 * Nothing here allocates or prints. Methods may run OpenMP-parallel inside
 * (each kernel's file says when); called from inside a parallel region they
 * run on the calling thread.
 *
 * Adding a kernel: one new file defining `const bac_mobility
 * bac_mobility_NAME = {...}` and one line in mobility.c's registry (a
 * library's or a test's kernel: bac_mobility_register before the first
 * scene). A kernel without a fast dense assembly uses the generic ones
 * below, built from its pair block.
 *
 * Parameters: a kernel may declare rows of its own (own, own_size, as a
 * body kind's: src/model/kinds.h); the scene's table lists them after its
 * common rows, and a body solving with a registered kernel that has rows
 * uses an instance of it, the table with data = the rows' block in the
 * body's scene (src/model/body.h). No built-in kernel has a parameter
 * today: rpy, stokeslet and wall declare none and are used as registered.
 */
#ifndef BAC_MOBILITY_H
#define BAC_MOBILITY_H

#include <stddef.h>

#include "core/bac_err.h"

struct bac_param;

/* What a caller may rely on (bac_mobility.flags). */
#define BAC_MOB_TRANSLATION_INVARIANT 0x1u /* M(ri + d, rj + d) = M(ri, rj): CG
                                              reuses one block factor for
                                              translated rods */
#define BAC_MOB_KEEPS_PLANE_Y0 0x2u /* blobs and forces in y = 0 move in y = 0
                                       (the xy and zy entries vanish there), so
                                       the planar 2n x 2n problem is exact */
#define BAC_MOB_ALWAYS_SPD 0x4u     /* M is positive definite for any distinct
                                       positions: Cholesky cannot fail, and
                                       mixed precision is allowed */
#define BAC_MOB_MATRIX_FREE 0x8u    /* apply is provided: the iterative solver
                                       can use this kernel */
#define BAC_MOB_HALF_SPACE 0x10u    /* the fluid is z > 0 only (a wall at z = 0):
                                       blobs must sit above it, so only a body
                                       placed there may use the kernel */

typedef struct bac_mobility bac_mobility;

struct bac_mobility {
    const char *name; /* as --kernel spells it */
    const char *help; /* one line for --help */
    unsigned flags;   /* BAC_MOB_* */
    void (*pair)(const bac_mobility *self, const double ri[3], const double rj[3], double a,
                 double mu, double m[9]);
    void (*assemble)(const bac_mobility *self, size_t n, const double *pos, double a,
                     double mu, double *mat, size_t ld);
    void (*assemble_planar)(const bac_mobility *self, size_t n, const double *pos, double a,
                            double mu, double *mat, size_t ld);
    void (*apply)(const bac_mobility *self, size_t n, const double *pos, double a, double mu,
                  int ncomp, int ncol, const double *P, double *Q, size_t ld);
    void (*velocity)(const bac_mobility *self, size_t n, const double *pos,
                     const double *lambda, double a, double mu, const double x[3],
                     double u[3]);
    /* An instance's data, which its methods read through self (a wall's
     * height, a shear rate, a box); NULL in the registered tables. An
     * instance is a copy of a kind's table with data set, owned by whoever
     * made it and alive as long as the solves that use it
     * (tests/test_kind_params.c makes two of one kernel). */
    const void *data;
    /* Its own parameters (NULL: none): rows (core/param.h) ended by a row
     * whose name is NULL, each offset an offsetof into the kernel's struct
     * of parameters (own_size bytes), the struct an instance's data. */
    const struct bac_param *own;
    size_t own_size;
};

/* The kernel called name (the user's --kernel word), NULL if none. */
const bac_mobility *bac_mobility_find(const char *name);
/* The model's kernel, the first registered (RPY, docs/model.md section 2):
 * every solver's, CG's and the flow field's when none is named. */
const bac_mobility *bac_mobility_default(void);
/* The first registered kernel with every flag of has and none of lacks,
 * NULL if none (bac_mobility_with(BAC_MOB_HALF_SPACE, 0): a wall's). */
const bac_mobility *bac_mobility_with(unsigned has, unsigned lacks);
/* The stability study's counterexample: the first free-space kernel that
 * is not always positive definite (without BAC_MOB_ALWAYS_SPD and
 * BAC_MOB_HALF_SPACE: the Stokeslet), NULL if none. */
const bac_mobility *bac_mobility_not_spd(void);
/* Registered kernels, in registry order: i < bac_mobility_count(); NULL past
 * the end. */
size_t bac_mobility_count(void);
const bac_mobility *bac_mobility_at(size_t i);
/* The names joined by sep, the last two by last ("rpy or stokeslet" with
 * ", " and " or "; "rpy|stokeslet" with "|" and "|"), truncated to fit size
 * (always terminated when size > 0). */
void bac_mobility_names(char *buf, size_t size, const char *sep, const char *last);

/* A kernel of a library's or a test's, after the registered ones: only
 * before the first scene is made (the scene's table lists the kernels'
 * rows once, then the registry is fixed by bac_mobility_freeze):
 * BAC_EINPUT then, or when the name is taken or the registry is full
 * (BAC_MOB_KINDS_MAX kernels). Registration and the freeze are behind a
 * lock; the readers above read a registry that no longer changes. */
#define BAC_MOB_KINDS_MAX 16
bac_status bac_mobility_register(const bac_mobility *kernel, bac_err *err);
void bac_mobility_freeze(void);

/* Generic methods from self->pair, for kernels without faster ones: the
 * lower triangle of the 3D and of the planar matrix (the planar one calls
 * pair with y = 0). OpenMP-parallel over columns from 1024 blobs. */
void bac_mobility_assemble_pairs(const bac_mobility *self, size_t n, const double *pos,
                                 double a, double mu, double *mat, size_t ld);
void bac_mobility_assemble_planar_pairs(const bac_mobility *self, size_t n, const double *pos,
                                        double a, double mu, double *mat, size_t ld);

#endif
