/*
 * constraint_free.c: the constraint kind `free` (constraint.h), the free
 * swimmer of docs/model.md section 4.
 *
 * Blobs at body-frame positions r_b (relative to the point about which
 * torques and rotations are taken, normally the centre of mass) move at
 * U + Omega x r_b + w_b, with w_b the prescribed deformation velocity and
 * (U, Omega) unknown; the body is force and torque free. With K (m x nd)
 * mapping the rigid degrees of freedom kept (Ux Uz Omy planar, all six
 * otherwise) to blob velocities, the right-hand sides are [K | w] (4 or 7
 * columns) and from X = M^-1 [K | w]:
 *     R = K^T M^-1 K             (resistance of the frozen shape)
 *     (U, Omega) = -R^+ K^T M^-1 w
 *     lambda = M^-1 (K (U, Omega) + w)
 * R^+ is the pseudo-inverse: a straight line of blobs cannot resist spinning
 * about its own axis, and that null mode gets zero spin. Decomposition:
 * U1 = -(R^FU)^-1 K_U^T M^-1 w (subproblem 1, Omega = 0, force free) and
 * M_UOmega = -(R^FU)^-1 R^FOmega, so that U = U1 + M_UOmega Omega.
 *
 * Sign convention: lambda is the force on the fluid, so R maps (U, Omega)
 * to the force and torque the body exerts on the fluid; the fluid's drag
 * on the body is -R (U, Omega). Every reported quantity is a small dense
 * product of X; nothing allocates or prints.
 */
#include <string.h>

#include "core/constraint.h"
#include "core/solver.h"

static const int dofs_planar[3] = {0, 2, 4}, dofs_3d[6] = {0, 1, 2, 3, 4, 5};

/* Rigid degrees of freedom kept: nd of them, the first nt translations. */
static const int *dofs_of(const bac_system *sys, int *nd, int *nt)
{
    *nd = sys->planar ? 3 : 6;
    *nt = sys->planar ? 2 : 3;
    return sys->planar ? dofs_planar : dofs_3d;
}

/* Velocity component c (0..2) of blob at r for unit rigid dof d (0..5). */
static double kcol(int d, int c, const double *r)
{
    if (d < 3)
        return d == c ? 1.0 : 0.0;
    /* (e_{d-3} x r)_c */
    int ax = d - 3;
    int c1 = (ax + 1) % 3, c2 = (ax + 2) % 3;
    if (c == c1)
        return -r[c2];
    if (c == c2)
        return r[c1];
    return 0.0;
}

static int free_columns(const bac_constraint *self, const bac_system *sys)
{
    (void)self;
    int nd, nt;
    dofs_of(sys, &nd, &nt);
    return nd + 1;
}

static void free_rhs(const bac_constraint *self, const bac_system *sys, double *B)
{
    (void)self;
    int nd, nt;
    const int *dofs = dofs_of(sys, &nd, &nt);
    size_t m = sys->m;
    for (size_t b = 0; b < sys->n; b++)
        for (int c = 0; c < sys->nc; c++) {
            size_t row = (size_t)sys->nc * b + (size_t)c;
            for (int d = 0; d < nd; d++)
                B[row + (size_t)d * m] = kcol(dofs[d], sys->comps[c], sys->pos + 3 * b);
            B[row + (size_t)nd * m] = sys->w[3 * b + (size_t)sys->comps[c]];
        }
}

/* Rs = K^T X (nd x nd, symmetrised), F = K^T X_w (X = M^-1 K, X_w = M^-1 w). */
static void free_products(const bac_system *sys, const int *dofs, int nd, const double *X,
                          double *Rs, double *F)
{
    size_t m = sys->m;
    for (int d1 = 0; d1 < nd; d1++) {
        for (int d2 = 0; d2 <= nd; d2++) {
            const double *x = X + (size_t)d2 * m;
            double sum = 0.0;
            for (size_t b = 0; b < sys->n; b++)
                for (int c = 0; c < sys->nc; c++) {
                    double k = kcol(dofs[d1], sys->comps[c], sys->pos + 3 * b);
                    if (k != 0.0)
                        sum += k * x[(size_t)sys->nc * b + (size_t)c];
                }
            if (d2 < nd)
                Rs[d1 * nd + d2] = sum;
            else
                F[d1] = sum;
        }
    }
    /* Symmetrise: R is symmetric exactly, the products only to round-off. */
    for (int i = 0; i < nd; i++)
        for (int j = 0; j < i; j++)
            Rs[i * nd + j] = Rs[j * nd + i] = 0.5 * (Rs[i * nd + j] + Rs[j * nd + i]);
}

/* Subproblem 1 and the coupling from the translational block R^FU
 * (nt x nt): U1s = -(R^FU)^-1 F_U, Ms = -(R^FU)^-1 R^FOmega (nt x nr). */
static bac_status free_decompose(int nd, int nt, const double *Rs, const double *negF,
                                 double *U1s, double *Ms, bac_err *err)
{
    double RFU[9];
    for (int i = 0; i < nt; i++)
        for (int j = 0; j < nt; j++)
            RFU[i * nt + j] = Rs[i * nd + j];
    bac_status st = bac_sym_pinv_solve(nt, RFU, negF, U1s, 1e-14, err);
    if (st)
        return st;
    int nr = nd - nt; /* rotational dofs kept */
    for (int j = 0; j < nr; j++) {
        double col[3], sol[3];
        for (int i = 0; i < nt; i++)
            col[i] = -Rs[i * nd + nt + j];
        st = bac_sym_pinv_solve(nt, RFU, col, sol, 1e-14, err);
        if (st)
            return st;
        for (int i = 0; i < nt; i++)
            Ms[i * nr + j] = sol[i];
    }
    return BAC_OK;
}

static bac_status free_finish(const bac_constraint *self, const bac_system *sys,
                              const double *X, double *lambda, bac_rigid *out, bac_err *err)
{
    (void)self;
    int nd, nt;
    const int *dofs = dofs_of(sys, &nd, &nt);
    size_t m = sys->m;
    double Rs[36], F[6], Y[6], negF[6], U1s[3], Ms[9];
    free_products(sys, dofs, nd, X, Rs, F);
    for (int i = 0; i < nd; i++)
        negF[i] = -F[i];
    bac_status st = bac_sym_pinv_solve(nd, Rs, negF, Y, 1e-12, err);
    if (st || (st = free_decompose(nd, nt, Rs, negF, U1s, Ms, err)))
        return st;

    /* Forces lambda = X Y + X_w. */
    memset(lambda, 0, 3 * sys->n * sizeof *lambda);
    for (size_t b = 0; b < sys->n; b++)
        for (int c = 0; c < sys->nc; c++) {
            size_t row = (size_t)sys->nc * b + (size_t)c;
            double l = X[row + (size_t)nd * m];
            for (int d = 0; d < nd; d++)
                l += X[row + (size_t)d * m] * Y[d];
            lambda[3 * b + (size_t)sys->comps[c]] = l;
        }

    int nr = nd - nt;
    for (int d = 0; d < nd; d++) {
        int gd = dofs[d];
        if (gd < 3)
            out->U[gd] = Y[d];
        else
            out->Omega[gd - 3] = Y[d];
        for (int e = 0; e < nd; e++)
            out->R[gd * 6 + dofs[e]] = Rs[d * nd + e];
    }
    for (int i = 0; i < nt; i++) {
        out->U1[dofs[i]] = U1s[i];
        for (int j = 0; j < nr; j++)
            out->M_UOmega[dofs[i] * 3 + (dofs[nt + j] - 3)] = Ms[i * nr + j];
    }
    return BAC_OK; /* the solver checks that the results are finite */
}

const bac_constraint bac_constraint_free = {
    .name = "free",
    .help = "free swimmer: force and torque free, rigid (U, Omega) unknown",
    .flags = BAC_CON_RIGID_MOTION | BAC_CON_FORCE_FREE,
    .columns = free_columns,
    .rhs = free_rhs,
    .finish = free_finish,
};
