/*
 * constraint.h: how a body's blobs are held, as a kind (docs/hacking.md "kinds as tables"):
 * a const table of functions with a name, found in one registry
 * (constraint.c). The solver (solver.h) sets up the blob mobility M, asks
 * the kind for the right-hand sides, solves M X = B once for all of them
 * (dense Cholesky or CG) and hands X back to the kind, which turns it into
 * the blob forces lambda (force on the fluid) and whatever else it finds.
 * The solver then reports, for every kind, the power sum lambda . w, the
 * total force and torque on the fluid and the force and torque per rod.
 *
 * Kinds (docs/model.md sections 4 and 10):
 *   free        constraint_free.c: a free swimmer. Blob velocities
 *               U + Omega x r_b + w_b with (U, Omega) unknown, force and
 *               torque free; (U, Omega) = -R^+ K^T M^-1 w with the
 *               resistance R = K^T M^-1 K, and the decomposition U1,
 *               M_UOmega (bac_rigid). w is the deformation velocity.
 *   prescribed  constraint_prescribed.c: every blob velocity is given,
 *               lambda = M^-1 w (a colony anchored to a wall, a body towed
 *               at a known velocity). The rigid fields stay 0.
 *
 * Rows: a solve keeps nc velocity components per blob (x z when the
 * problem is planar, x y z otherwise, bac_system.comps); row nc b + i of
 * every column is component comps[i] of blob b; B and X are column-major
 * m x columns with leading dimension m. A kind needs at most
 * BAC_CON_MAX_COLUMNS right-hand sides.
 *
 * Adding a kind: one new file defining `const bac_constraint
 * bac_constraint_NAME = {...}` and one line in constraint.c's registry (a
 * library's or a test's: bac_constraint_register before the first scene).
 * A kind may declare parameter rows of its own (own, own_size), as a
 * kernel may (mobility.h): the scene's table lists them after the
 * kernels', and a body whose kind names a constraint with rows is held by
 * an instance (data = the rows' block in the body's scene,
 * src/model/body.h). free and prescribed have no parameter and declare
 * none. Nothing here allocates or prints.
 */
#ifndef BAC_CONSTRAINT_H
#define BAC_CONSTRAINT_H

#include <stddef.h>

#include "core/bac_err.h"

/* Result of one solve. Indices of 6-vectors: Ux Uy Uz Omx Omy Omz. The
 * rigid fields (U to R) are filled by kinds with BAC_CON_RIGID_MOTION and
 * are 0 otherwise; power, planar, iterations and mixed by every solve. */
typedef struct {
    double U[3], Omega[3]; /* rigid velocity of the body frame */
    double U1[3];          /* subproblem 1 (Omega = 0, force free) */
    double M_UOmega[9];    /* -(R^FU)^-1 R^FOmega, row-major: [U_i][Omega_j] */
    double R[36];          /* resistance (F, T) = R (U, Omega), row-major: the
                              force and torque the body exerts on the fluid
                              when it moves rigidly at (U, Omega). Planar
                              path: only rows/columns 0, 2, 4 are computed,
                              the others are left 0. */
    double power;          /* P = sum_b lambda_b . w_b */
    int planar;            /* 1 if the planar path was taken */
    int iterations;        /* iterative method: CG iterations (0 for dense) */
    int mixed;             /* dense: solved in mixed precision (dsposv) */
} bac_rigid;

/* The linear system of one solve, as a kind sees it. */
typedef struct {
    size_t n;          /* blobs */
    const double *pos; /* 3n, packed xyz; torques are about the origin */
    const double *w;   /* 3n, the prescribed velocities (packed xyz) */
    int planar;        /* every blob and w_b in y = 0, and the kernel keeps
                          that plane: only x and z rows */
    int nc;            /* components kept per blob: 2 or 3 */
    const int *comps;  /* which: {0, 2} or {0, 1, 2} */
    size_t m;          /* rows: nc n */
} bac_system;

#define BAC_CON_MAX_COLUMNS 7

/* What a kind finds (bac_constraint.flags). */
#define BAC_CON_RIGID_MOTION 0x1u /* the body's (U, Omega) and resistance: the
                                     rigid fields of bac_rigid */
#define BAC_CON_FORCE_FREE 0x2u   /* total force and torque on the fluid are 0 */

typedef struct bac_constraint bac_constraint;
struct bac_param;

struct bac_constraint {
    const char *name; /* "free", "prescribed" */
    const char *help; /* one line */
    unsigned flags;   /* BAC_CON_* */
    /* Right-hand sides needed, <= BAC_CON_MAX_COLUMNS. */
    int (*columns)(const bac_constraint *self, const bac_system *sys);
    /* Fill B (m x columns). */
    void (*rhs)(const bac_constraint *self, const bac_system *sys, double *B);
    /* From X = M^-1 B: the blob forces lambda (3n, packed xyz; components
     * the system does not keep are 0) and the kind's fields of out (which
     * the solver zeroed). BAC_ENUM with words on failure. */
    bac_status (*finish)(const bac_constraint *self, const bac_system *sys, const double *X,
                         double *lambda, bac_rigid *out, bac_err *err);
    /* An instance's data, as a kernel's (mobility.h): read by the methods
     * through self; NULL in the registered tables. */
    const void *data;
    /* Its own parameters (NULL: none), as a kernel's (mobility.h). */
    const struct bac_param *own;
    size_t own_size;
};

/* The kind called name, NULL if none. */
const bac_constraint *bac_constraint_find(const char *name);
/* The default, the first registered: the free swimmer (BAC_CON_RIGID_MOTION
 * and BAC_CON_FORCE_FREE), a body's when its kind names none and
 * bac_solver_solve's. */
const bac_constraint *bac_constraint_default(void);
/* Registered kinds in registry order: i < bac_constraint_count(); NULL past
 * the end. */
size_t bac_constraint_count(void);
const bac_constraint *bac_constraint_at(size_t i);

/* A kind of a library's or a test's, after the registered ones, as
 * bac_mobility_register (mobility.h): only before the first scene
 * (bac_constraint_freeze), for a free name, BAC_CON_KINDS_MAX in all;
 * BAC_EINPUT otherwise. */
#define BAC_CON_KINDS_MAX 16
bac_status bac_constraint_register(const bac_constraint *kind, bac_err *err);
void bac_constraint_freeze(void);

/* The kinds' tables, for the registry and the tests of each kind (elsewhere
 * they are found by role or name: scripts/check-kind-names). */
extern const bac_constraint bac_constraint_free, bac_constraint_prescribed;

#endif
