/*
 * solver.c: dense free-swimmer solve, see solver.h (MODEL.md section 4).
 *
 * The planar and the 3D path share one code path: a path is a list of the
 * blob velocity components it keeps (x z, or x y z) and of the rigid degrees
 * of freedom it keeps (Ux Uz Omy, or all six). The right-hand sides are the
 * columns of K for those degrees of freedom plus w; after one dpotrf and one
 * dpotrs every reported quantity is a small dense product.
 */
#include "core/solver.h"

#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/cg.h"
#include "core/rpy.h"

struct bac_solver {
    size_t cap;     /* blobs */
    double a, mu;
    bac_path path;
    bac_kernel kernel;
    bac_method method;
    double tol;     /* iterative: relative residual per column */
    int block;      /* iterative: blobs per rigid block (preconditioner) */
    size_t rcap;    /* rows rhs and x hold (m x 7 each) */
    size_t mcap;    /* rows the dense matrix holds (mcap x mcap), 0 until used */
    double *mat;    /* dense path: the mobility, then its Cholesky factor */
    double *rhs;    /* [K | w], then (dense) the solutions */
    double *x;      /* iterative path: solutions, kept as the next warm start */
    size_t x_rows;  /* rows of the warm start in x (0: none) */
    int x_cols;
    bac_cg *cg;
    float *swork;   /* mixed precision: the single-precision factor and rhs */
    double *dwork;  /* mixed precision: refinement workspace, m x 7 */
    int mixed;      /* mixed precision allowed (default on) */
    double *forces; /* 3 cap */
};

bac_solver *bac_solver_new(size_t nblobs, double a, double mu, bac_err *err)
{
    if (nblobs == 0 || !(a > 0.0) || !(mu > 0.0)) {
        bac_fail(err, BAC_EINPUT,
                 "solver: need blobs > 0, radius > 0, mu > 0 (got %zu, %g, %g)",
                 nblobs, a, mu);
        return NULL;
    }
    bac_solver *s = calloc(1, sizeof *s);
    if (!s) {
        bac_fail(err, BAC_ENOMEM, "solver: out of memory");
        return NULL;
    }
    s->cap = nblobs;
    s->a = a;
    s->mu = mu;
    s->tol = 1e-8;
    s->mixed = 1;
    s->rcap = 2 * nblobs;
    s->rhs = malloc(s->rcap * 7 * sizeof *s->rhs);
    s->forces = malloc(3 * nblobs * sizeof *s->forces);
    if (!s->rhs || !s->forces) {
        bac_solver_free(s);
        bac_fail(err, BAC_ENOMEM, "solver: out of memory for %zu blobs", nblobs);
        return NULL;
    }
    return s;
}

void bac_solver_free(bac_solver *self)
{
    if (!self)
        return;
    free(self->mat);
    free(self->rhs);
    free(self->x);
    free(self->swork);
    free(self->dwork);
    bac_cg_free(self->cg);
    free(self->forces);
    free(self);
}

void bac_solver_set_path(bac_solver *self, bac_path path) { self->path = path; }

void bac_solver_set_kernel(bac_solver *self, bac_kernel kernel) { self->kernel = kernel; }

void bac_solver_set_method(bac_solver *self, bac_method method, double tol)
{
    self->method = method;
    if (tol > 0.0)
        self->tol = tol;
}

void bac_solver_set_mixed(bac_solver *self, int mixed) { self->mixed = mixed; }

void bac_solver_set_blocks(bac_solver *self, int block)
{
    self->block = block;
    if (self->cg)
        bac_cg_set_blocks(self->cg, block);
}

const double *bac_solver_forces(const bac_solver *self) { return self->forces; }

/* Right-hand sides for m rows (and, iterative, the solutions). */
static bac_status grow_rhs(bac_solver *s, size_t m, bac_err *err)
{
    if (m <= s->rcap && (s->method != BAC_METHOD_ITERATIVE || s->x))
        return BAC_OK;
    size_t rows = m > s->rcap ? m : s->rcap;
    double *rhs = realloc(s->rhs, rows * 7 * sizeof *rhs);
    if (!rhs)
        return bac_fail(err, BAC_ENOMEM, "solver: out of memory for %zu unknowns", m);
    s->rhs = rhs;
    if (s->method == BAC_METHOD_ITERATIVE) {
        double *x = realloc(s->x, rows * 7 * sizeof *x);
        if (!x)
            return bac_fail(err, BAC_ENOMEM, "solver: out of memory for %zu unknowns", m);
        s->x = x;
    }
    s->rcap = rows;
    return BAC_OK;
}

/* The dense matrix, m x m, allocated on the first dense solve. */
static bac_status grow_mat(bac_solver *s, size_t m, bac_err *err)
{
    if (m <= s->mcap)
        return BAC_OK;
    double *mat = realloc(s->mat, m * m * sizeof *mat);
    if (!mat)
        return bac_fail(err, BAC_ENOMEM, "solver: out of memory for a %zu x %zu matrix", m, m);
    s->mat = mat;
    if (m >= BAC_MIXED_MIN_UNKNOWNS) {
        float *sw = realloc(s->swork, m * (m + 7) * sizeof *sw);
        double *dw = sw ? realloc(s->dwork, 2 * m * 7 * sizeof *dw) : NULL;
        if (sw)
            s->swork = sw;
        if (dw)
            s->dwork = dw;
        if (!sw || !dw)
            return bac_fail(err, BAC_ENOMEM, "solver: out of memory for a %zu x %zu matrix",
                            m, m);
    }
    s->mcap = m;
    return BAC_OK;
}

static int is_planar(size_t n, const double *pos, const double *w)
{
    double scale = 0.0, wscale = 0.0;
    for (size_t i = 0; i < 3 * n; i++) {
        scale = fmax(scale, fabs(pos[i]));
        wscale = fmax(wscale, fabs(w[i]));
    }
    for (size_t b = 0; b < n; b++)
        if (fabs(pos[3 * b + 1]) > 1e-14 * scale || fabs(w[3 * b + 1]) > 1e-14 * wscale)
            return 0;
    return 1;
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

bac_status bac_sym_pinv_solve(int k, const double *A, const double *b,
                              double *x, double rcond, bac_err *err)
{
    double v[36], ev[6], work[64];
    memcpy(v, A, (size_t)(k * k) * sizeof *v);
    lapack_int info = LAPACKE_dsyev_work(LAPACK_ROW_MAJOR, 'V', 'U', k, v, k, ev,
                                         work, 64);
    if (info != 0)
        return bac_fail(err, BAC_ENUM, "lapack: dsyev failed (info %d) on a %dx%d body matrix",
                        (int)info, k, k);
    double emax = 0.0;
    for (int i = 0; i < k; i++)
        emax = fmax(emax, fabs(ev[i]));
    for (int i = 0; i < k; i++)
        x[i] = 0.0;
    for (int e = 0; e < k; e++) {
        if (!(fabs(ev[e]) > rcond * emax))
            continue;
        double proj = 0.0;
        for (int i = 0; i < k; i++)
            proj += v[i * k + e] * b[i];
        proj /= ev[e];
        for (int i = 0; i < k; i++)
            x[i] += v[i * k + e] * proj;
    }
    return BAC_OK;
}

bac_status bac_solver_solve(bac_solver *self, size_t n, const double *pos,
                            const double *w, bac_rigid *out, bac_err *err)
{
    if (n == 0 || n > self->cap)
        return bac_fail(err, BAC_EINPUT, "solver: %zu blobs, capacity %zu", n, self->cap);
    int planar = self->path == BAC_PATH_AUTO && is_planar(n, pos, w);
    static const int comps_planar[2] = {0, 2}, comps_3d[3] = {0, 1, 2};
    static const int dofs_planar[3] = {0, 2, 4}, dofs_3d[6] = {0, 1, 2, 3, 4, 5};
    const int nc = planar ? 2 : 3, nd = planar ? 3 : 6, nt = planar ? 2 : 3;
    const int *comps = planar ? comps_planar : comps_3d;
    const int *dofs = planar ? dofs_planar : dofs_3d;
    size_t m = (size_t)nc * n;
    bac_status st = grow_rhs(self, m, err);
    if (st)
        return st;

    double *B = self->rhs;
    for (size_t b = 0; b < n; b++)
        for (int c = 0; c < nc; c++) {
            size_t row = (size_t)nc * b + (size_t)c;
            for (int d = 0; d < nd; d++)
                B[row + (size_t)d * m] = kcol(dofs[d], comps[c], pos + 3 * b);
            B[row + (size_t)nd * m] = w[3 * b + (size_t)comps[c]];
        }

    int iterations = 0, mixed = 0;
    if (self->method == BAC_METHOD_ITERATIVE) {
        if (self->kernel != BAC_KERNEL_RPY)
            return bac_fail(err, BAC_EINPUT, "solver: the iterative solver supports the RPY "
                                             "kernel only");
        if (!self->cg) {
            self->cg = bac_cg_new(self->cap, self->a, self->mu, err);
            if (!self->cg)
                return BAC_ENOMEM;
            bac_cg_set_blocks(self->cg, self->block);
        }
        /* Warm start from the previous solve when it had the same shape. */
        if (self->x_rows != m || self->x_cols != nd + 1)
            memset(self->x, 0, m * (size_t)(nd + 1) * sizeof *self->x);
        bac_cg_stats cs;
        st = bac_cg_solve(self->cg, n, pos, nc, nd + 1, B, self->x, self->tol, 2000, &cs, err);
        if (st) {
            self->x_rows = 0;
            return st;
        }
        self->x_rows = m;
        self->x_cols = nd + 1;
        iterations = cs.iterations_max;
        memcpy(B, self->x, m * (size_t)(nd + 1) * sizeof *B);
    } else {
        if ((st = grow_mat(self, m, err)))
            return st;
        double *A = self->mat;
        bac_mobility_assemble(self->kernel, planar, n, pos, self->a, self->mu, A, m);
        if (self->mixed && m >= BAC_MIXED_MIN_UNKNOWNS && self->kernel == BAC_KERNEL_RPY) {
            /* Single-precision Cholesky refined to double (LAPACK dsposv):
             * the factorisation at twice the rate, the solution to double
             * precision; dsposv itself falls back to dpotrf if refinement
             * does not converge. */
            double *X = self->dwork, *work = self->dwork + m * 7;
            lapack_int iter = 0;
            lapack_int info = LAPACKE_dsposv_work(LAPACK_COL_MAJOR, 'L', (lapack_int)m, nd + 1, A,
                                                  (lapack_int)m, B, (lapack_int)m, X,
                                                  (lapack_int)m, work, self->swork, &iter);
            if (info > 0)
                return bac_fail(err, BAC_ENUM,
                                "lapack: dsposv failed at column %d of %zu (matrix not positive "
                                "definite)",
                                (int)info, m);
            if (info < 0)
                return bac_fail(err, BAC_ENUM, "lapack: dsposv argument %d invalid", (int)-info);
            memcpy(B, X, m * (size_t)(nd + 1) * sizeof *B);
            mixed = iter >= 0; /* iter < 0: dsposv fell back to double */
            goto solved;
        }
        lapack_int info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'L', (lapack_int)m, A,
                                              (lapack_int)m);
        if (info > 0)
            return bac_fail(err, BAC_ENUM,
                            "lapack: dpotrf failed at column %d of %zu (matrix not positive "
                            "definite)",
                            (int)info, m);
        if (info < 0)
            return bac_fail(err, BAC_ENUM, "lapack: dpotrf argument %d invalid", (int)-info);
        info = LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'L', (lapack_int)m, nd + 1, A,
                                   (lapack_int)m, B, (lapack_int)m);
        if (info != 0)
            return bac_fail(err, BAC_ENUM, "lapack: dpotrs failed (info %d)", (int)info);
    }
solved:

    /* Small products: Rs = K^T X, F = K^T X_w (X = M^-1 K, X_w = M^-1 w). */
    double Rs[36], F[6];
    for (int d1 = 0; d1 < nd; d1++) {
        for (int d2 = 0; d2 <= nd; d2++) {
            const double *x = B + (size_t)d2 * m;
            double sum = 0.0;
            for (size_t b = 0; b < n; b++)
                for (int c = 0; c < nc; c++) {
                    double k = kcol(dofs[d1], comps[c], pos + 3 * b);
                    if (k != 0.0)
                        sum += k * x[(size_t)nc * b + (size_t)c];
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

    double Y[6], negF[6];
    for (int i = 0; i < nd; i++)
        negF[i] = -F[i];
    st = bac_sym_pinv_solve(nd, Rs, negF, Y, 1e-12, err);
    if (st)
        return st;

    /* Subproblem 1 and the coupling: the translational block R^FU (nt x nt). */
    double RFU[9], U1s[3], Ms[9];
    for (int i = 0; i < nt; i++)
        for (int j = 0; j < nt; j++)
            RFU[i * nt + j] = Rs[i * nd + j];
    st = bac_sym_pinv_solve(nt, RFU, negF, U1s, 1e-14, err);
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

    /* Forces lambda = X Y + X_w, power = lambda . w. */
    memset(self->forces, 0, 3 * n * sizeof *self->forces);
    double power = 0.0;
    for (size_t b = 0; b < n; b++)
        for (int c = 0; c < nc; c++) {
            size_t row = (size_t)nc * b + (size_t)c;
            double l = B[row + (size_t)nd * m];
            for (int d = 0; d < nd; d++)
                l += B[row + (size_t)d * m] * Y[d];
            self->forces[3 * b + (size_t)comps[c]] = l;
            power += l * w[3 * b + (size_t)comps[c]];
        }

    memset(out, 0, sizeof *out);
    out->planar = planar;
    out->iterations = iterations;
    out->mixed = mixed;
    out->power = power;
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

    int finite = isfinite(power);
    for (int i = 0; i < 3; i++)
        finite = finite && isfinite(out->U[i]) && isfinite(out->Omega[i]) &&
                 isfinite(out->U1[i]);
    if (!finite)
        return bac_fail(err, BAC_ENUM, "solver: non-finite rigid velocity or power (%zu blobs)", n);
    return BAC_OK;
}

void bac_blas_set_threads(int threads) { openblas_set_num_threads(threads); }

int bac_blas_get_threads(void) { return openblas_get_num_threads(); }
