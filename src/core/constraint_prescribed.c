/*
 * constraint_prescribed.c: the constraint kind `prescribed` (constraint.h):
 * every blob velocity w_b is given, and the blob forces solve M lambda = w
 * (docs/model.md section 10: the colony anchored above a wall, whose rods slide
 * at known velocities). One right-hand side, w itself; lambda = X. The
 * solver then reports the power sum lambda . w and the force and torque on
 * the fluid (whatever holds the body, an anchor, takes the opposite). A
 * rigid translation w_b = U gives sum lambda = R^FU U, the free swimmer's
 * resistance (tests/test_constraint.c). Nothing allocates or prints.
 */
#include <string.h>

#include "core/constraint.h"

static int prescribed_columns(const bac_constraint *self, const bac_system *sys)
{
    (void)self;
    (void)sys;
    return 1;
}

static void prescribed_rhs(const bac_constraint *self, const bac_system *sys, double *B)
{
    (void)self;
    for (size_t b = 0; b < sys->n; b++)
        for (int c = 0; c < sys->nc; c++)
            B[(size_t)sys->nc * b + (size_t)c] = sys->w[3 * b + (size_t)sys->comps[c]];
}

static bac_status prescribed_finish(const bac_constraint *self, const bac_system *sys,
                                    const double *X, double *lambda, bac_rigid *out,
                                    bac_err *err)
{
    (void)self;
    (void)out;
    (void)err;
    memset(lambda, 0, 3 * sys->n * sizeof *lambda);
    for (size_t b = 0; b < sys->n; b++)
        for (int c = 0; c < sys->nc; c++)
            lambda[3 * b + (size_t)sys->comps[c]] = X[(size_t)sys->nc * b + (size_t)c];
    return BAC_OK;
}

const bac_constraint bac_constraint_prescribed = {
    .name = "prescribed",
    .help = "every blob velocity given: M lambda = w (an anchored or towed body)",
    .flags = 0,
    .columns = prescribed_columns,
    .rhs = prescribed_rhs,
    .finish = prescribed_finish,
};
