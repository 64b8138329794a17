/*
 * bodies.c: several rigid bodies at one instant in the lab frame, dense
 * (bodies.h; docs/model.md section 13).
 *
 * A solve, in order: check_input() (sizes, the blob ranges' partition,
 * finite numbers, the wall); body_basis() for every free body, the
 * eigenvectors of its geometric 6x6 G_b kept above BAC_BODIES_RCOND, so
 * that its r_b reduced columns are K_b' Q_b; fill_columns() the right-hand
 * sides [K_red | v] (3n x (r + 1), column-major, a body's columns zero
 * outside its rows) and reduced_loads() Q_b^T (F_b, T_b / ell_b);
 * factor_and_solve() M = L L^T (kernel assembly, dpotrf), W = L^-1 [K_red |
 * v] (one dtrsm), the reduced Schur complement N = W_K^T W_K (dsyrk, so
 * symmetric by construction) and its right side F' - W_K^T W_v, N's own
 * Cholesky, and lambda = L^-T (W_v + W_K y) (dgemv, dtrsv); finish() the
 * velocities Y_b = D_b^-1 Q_b y_b, the prescribed bodies' loads and the
 * finiteness check. One triangular solve with r + 1 columns replaces
 * dpotrs's two; the cost beyond the factorisation is 3n r (r + 1) flops.
 *
 * Signs: lambda is the force on the fluid; v = K_p Y_p + w - u_inf(r) is what
 * is known of M lambda - K_f Y_f, so lambda = M^-1 (v + K_f Y_f) and the
 * balance K_f^T lambda = F gives N Y_f = F - K_f^T M^-1 v.
 */
#include "evolve/bodies.h"

#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/blas_guard.h"
#include "core/cg.h"

struct bac_bodies {
    size_t nmax, bmax;
    size_t cmax;          /* right-hand sides B holds: reduced columns + 1 */
    double a, mu;
    const bac_mobility *kernel; /* never NULL */
    double *mat;          /* 3 nmax x 3 nmax: M, then its Cholesky factor */
    double *B;            /* 3 nmax x cmax: [K_red | v], then X = M^-1 B */
    double *N;            /* (cmax - 1) x cmax: [N | K_red^T X_v], then N's factor */
    double *y;            /* cmax - 1: the reduced velocities */
    size_t *owner;        /* nmax: the body of each blob (checking the partition) */
    double *Q;            /* 36 bmax: a free body's kept eigenvectors, 6 x rank */
    double *ell;          /* bmax: a free body's size (the rotations' scale) */
    int *rank;            /* bmax: its kept modes (0 for prescribed bodies) */
    size_t *col;          /* bmax: its first reduced column */
    bac_cg *cg;           /* matrix-free (bac_bodies_new_cg): M never stored */
    double *X;            /* 3 nmax x cmax: M^-1 B, the next solve's start */
    double tol;
    int iterations;
};

static bac_bodies *bodies_alloc(size_t nblobs_max, size_t nbodies_max, double a, double mu,
                                int dense, bac_err *err);

bac_bodies *bac_bodies_new(size_t nblobs_max, size_t nbodies_max, double a, double mu,
                           bac_err *err)
{
    return bodies_alloc(nblobs_max, nbodies_max, a, mu, 1, err);
}

bac_bodies *bac_bodies_new_cg(size_t nblobs_max, size_t nbodies_max, double a, double mu,
                              double tol, int block, bac_err *err)
{
    if (!(tol > 0.0 && tol < 1.0)) {
        bac_fail(err, BAC_EINPUT, "bodies: the CG tolerance must be in (0, 1), got %g", tol);
        return NULL;
    }
    bac_bodies *s = bodies_alloc(nblobs_max, nbodies_max, a, mu, 0, err);
    if (!s)
        return NULL;
    s->tol = tol;
    s->cg = bac_cg_new(nblobs_max, a, mu, err);
    s->X = calloc(3 * nblobs_max * s->cmax, sizeof *s->X);
    if (!s->cg || !s->X) {
        bac_bodies_free(s);
        bac_fail(err, BAC_ENOMEM, "bodies: out of memory for the CG solver of %zu blobs",
                 nblobs_max);
        return NULL;
    }
    bac_cg_set_blocks(s->cg, block);
    return s;
}

int bac_bodies_iterations(const bac_bodies *self) { return self->iterations; }

static bac_bodies *bodies_alloc(size_t nblobs_max, size_t nbodies_max, double a, double mu,
                                int dense, bac_err *err)
{
    if (nblobs_max == 0 || nbodies_max == 0 || nbodies_max > nblobs_max || !(a > 0.0) ||
        !(mu > 0.0) || !isfinite(a) || !isfinite(mu)) {
        bac_fail(err, BAC_EINPUT,
                 "bodies: need 0 < bodies <= blobs, radius > 0, mu > 0 (got %zu bodies, "
                 "%zu blobs, %g, %g)",
                 nbodies_max, nblobs_max, a, mu);
        return NULL;
    }
    bac_bodies *s = calloc(1, sizeof *s);
    if (!s) {
        bac_fail(err, BAC_ENOMEM, "bodies: out of memory");
        return NULL;
    }
    size_t m = 3 * nblobs_max;
    /* K has 3n rows: at most min(6 bodies, 3n) independent columns. */
    size_t r = 6 * nbodies_max < m ? 6 * nbodies_max : m;
    s->nmax = nblobs_max;
    s->bmax = nbodies_max;
    s->cmax = r + 1;
    s->a = a;
    s->mu = mu;
    s->kernel = bac_mobility_default();
    s->mat = dense ? malloc(m * m * sizeof *s->mat) : NULL;
    s->B = malloc(m * s->cmax * sizeof *s->B);
    s->N = malloc(r * s->cmax * sizeof *s->N);
    s->y = malloc(r * sizeof *s->y);
    s->owner = malloc(nblobs_max * sizeof *s->owner);
    s->Q = malloc(36 * nbodies_max * sizeof *s->Q);
    s->ell = malloc(nbodies_max * sizeof *s->ell);
    s->rank = malloc(nbodies_max * sizeof *s->rank);
    s->col = malloc(nbodies_max * sizeof *s->col);
    if ((dense && !s->mat) || !s->B || !s->N || !s->y || !s->owner || !s->Q || !s->ell ||
        !s->rank || !s->col) {
        bac_bodies_free(s);
        bac_fail(err, BAC_ENOMEM, "bodies: out of memory for %zu blobs (a %zu x %zu matrix)",
                 nblobs_max, m, m);
        return NULL;
    }
    return s;
}

void bac_bodies_free(bac_bodies *self)
{
    if (!self)
        return;
    free(self->mat);
    free(self->B);
    free(self->N);
    free(self->y);
    free(self->owner);
    free(self->Q);
    free(self->ell);
    free(self->rank);
    free(self->col);
    bac_cg_free(self->cg);
    free(self->X);
    free(self);
}

void bac_bodies_set_kernel(bac_bodies *self, const bac_mobility *kernel)
{
    self->kernel = kernel ? kernel : bac_mobility_default();
}

static int finite3(const double *v) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

/* The bodies' ranges partition [0, nblobs): each blob in exactly one. */
static bac_status check_ranges(bac_bodies *s, size_t nblobs, size_t nbodies,
                               const bac_bodies_body *bodies, bac_err *err)
{
    for (size_t i = 0; i < nblobs; i++)
        s->owner[i] = SIZE_MAX;
    for (size_t b = 0; b < nbodies; b++) {
        const bac_bodies_body *B = bodies + b;
        if (B->count == 0)
            return bac_fail(err, BAC_EINPUT, "bodies: body %zu has no blobs", b);
        if (B->first >= nblobs || B->count > nblobs - B->first)
            return bac_fail(err, BAC_EINPUT,
                            "bodies: body %zu has blobs %zu to %zu, beyond the %zu blobs given",
                            b, B->first, B->first + B->count - 1, nblobs);
        for (size_t i = B->first; i < B->first + B->count; i++) {
            if (s->owner[i] != SIZE_MAX)
                return bac_fail(err, BAC_EINPUT,
                                "bodies: blob %zu belongs to body %zu and to body %zu", i,
                                s->owner[i], b);
            s->owner[i] = b;
        }
    }
    for (size_t i = 0; i < nblobs; i++)
        if (s->owner[i] == SIZE_MAX)
            return bac_fail(err, BAC_EINPUT, "bodies: blob %zu belongs to no body", i);
    return BAC_OK;
}

/* Every number given is finite, and each body's motion is known. */
static bac_status check_finite(size_t nblobs, const double *pos, const double *w,
                               const double *grad, size_t nbodies,
                               const bac_bodies_body *bodies, bac_err *err)
{
    for (size_t i = 0; i < nblobs; i++) {
        if (!finite3(pos + 3 * i))
            return bac_fail(err, BAC_EINPUT, "bodies: blob %zu's position is not finite", i);
        if (w && !finite3(w + 3 * i))
            return bac_fail(err, BAC_EINPUT, "bodies: blob %zu's velocity w is not finite", i);
    }
    for (int k = 0; grad && k < 9; k++)
        if (!isfinite(grad[k]))
            return bac_fail(err, BAC_EINPUT, "bodies: the flow gradient's entry %d is not finite",
                            k);
    for (size_t b = 0; b < nbodies; b++) {
        const bac_bodies_body *B = bodies + b;
        if (B->motion != BAC_BODIES_FREE && B->motion != BAC_BODIES_PRESCRIBED)
            return bac_fail(err, BAC_EINPUT, "bodies: body %zu has motion %d, not free (0) or "
                                             "prescribed (1)",
                            b, (int)B->motion);
        int given = B->motion == BAC_BODIES_FREE
                        ? finite3(B->force) && finite3(B->torque)
                        : finite3(B->U) && finite3(B->Omega);
        if (!finite3(B->centre) || !given)
            return bac_fail(err, BAC_EINPUT, "bodies: body %zu's centre or %s is not finite", b,
                            B->motion == BAC_BODIES_FREE ? "force and torque" : "U and Omega");
    }
    return BAC_OK;
}

static bac_status check_input(bac_bodies *s, size_t nblobs, const double *pos, const double *w,
                              const double *grad, size_t nbodies,
                              const bac_bodies_body *bodies, bac_err *err)
{
    if (nblobs == 0 || nblobs > s->nmax)
        return bac_fail(err, BAC_EINPUT, "bodies: %zu blobs, the handle holds 1 to %zu", nblobs,
                        s->nmax);
    if (nbodies == 0 || nbodies > s->bmax)
        return bac_fail(err, BAC_EINPUT, "bodies: %zu bodies, the handle holds 1 to %zu",
                        nbodies, s->bmax);
    if (!pos || !bodies)
        return bac_fail(err, BAC_EINPUT, "bodies: no %s given", pos ? "bodies" : "positions");
    bac_status st = check_finite(nblobs, pos, w, grad, nbodies, bodies, err);
    if (st || (st = check_ranges(s, nblobs, nbodies, bodies, err)))
        return st;
    if (s->kernel->flags & BAC_MOB_HALF_SPACE)
        for (size_t i = 0; i < nblobs; i++)
            if (!(pos[3 * i + 2] > 0.0))
                return bac_fail(err, BAC_EINPUT,
                                "bodies: blob %zu (body %zu) is at height z = %g, not above "
                                "the wall at z = 0 (kernel %s)",
                                i, s->owner[i], pos[3 * i + 2], s->kernel->name);
    return BAC_OK;
}

/* Velocity component c of a blob at p (from the centre) for unit scaled
 * rigid dof d: U_d for d < 3, else ((e_{d-3} / ell) x p)_c. */
static double kcol(int d, int c, const double *p, double inv_ell)
{
    if (d < 3)
        return d == c ? 1.0 : 0.0;
    int ax = d - 3, c1 = (ax + 1) % 3, c2 = (ax + 2) % 3;
    if (c == c1)
        return -p[c2] * inv_ell;
    if (c == c2)
        return p[c1] * inv_ell;
    return 0.0;
}

/* A free body's size ell (rms distance of its blobs from the centre, at
 * least a) and the eigenvectors of G = K'^T K' (6x6, rotations scaled by
 * 1/ell) above BAC_BODIES_RCOND of the largest eigenvalue: Q (6 x rank,
 * column j at Q + 6j). */
static bac_status body_basis(const bac_bodies *s, const double *pos, const bac_bodies_body *B,
                             double *Q, int *rank, double *ell, bac_err *err)
{
    double r2 = 0.0;
    for (size_t i = B->first; i < B->first + B->count; i++)
        for (int c = 0; c < 3; c++)
            r2 += (pos[3 * i + c] - B->centre[c]) * (pos[3 * i + c] - B->centre[c]);
    *ell = fmax(s->a, sqrt(r2 / (double)B->count));
    double G[36] = {0.0}, ev[6], work[64], inv = 1.0 / *ell;
    for (size_t i = B->first; i < B->first + B->count; i++) {
        double p[3];
        for (int c = 0; c < 3; c++)
            p[c] = pos[3 * i + c] - B->centre[c];
        for (int d1 = 0; d1 < 6; d1++)
            for (int d2 = 0; d2 <= d1; d2++)
                for (int c = 0; c < 3; c++)
                    G[6 * d1 + d2] += kcol(d1, c, p, inv) * kcol(d2, c, p, inv);
    }
    bac_status st = bac_blas_enter(err);
    if (st)
        return st;
    /* Lower triangle, row-major: LAPACK's 'U' of the column-major view. */
    lapack_int info = LAPACKE_dsyev_work(LAPACK_COL_MAJOR, 'V', 'U', 6, G, 6, ev, work, 64);
    bac_blas_leave();
    if (info != 0)
        return bac_fail(err, BAC_ENUM, "lapack: dsyev failed (info %d) on a body's 6x6 geometry",
                        (int)info);
    /* At most 3 count independent modes (K_b has 3 count rows). */
    int cap = B->count < 2 ? 3 : 6, k = 0;
    for (int e = 5; e >= 0 && k < cap; e--)
        if (ev[e] > BAC_BODIES_RCOND * ev[5])
            memcpy(Q + 6 * k++, G + 6 * e, 6 * sizeof *Q);
    *rank = k;
    return BAC_OK;
}

/* [K_red | v] into B (3n x (r + 1), column-major, ld 3n). */
static void fill_columns(bac_bodies *s, size_t nblobs, const double *pos, const double *w,
                         const double *grad, size_t nbodies, const bac_bodies_body *bodies,
                         size_t r)
{
    size_t m = 3 * nblobs;
    memset(s->B, 0, m * r * sizeof *s->B);
    double *v = s->B + m * r;
    for (size_t b = 0; b < nbodies; b++) {
        const bac_bodies_body *B = bodies + b;
        int prescribed = B->motion == BAC_BODIES_PRESCRIBED;
        const double *Q = s->Q + 36 * b;
        double inv = prescribed ? 0.0 : 1.0 / s->ell[b];
        for (size_t i = B->first; i < B->first + B->count; i++) {
            const double *x = pos + 3 * i;
            double p[3] = {x[0] - B->centre[0], x[1] - B->centre[1], x[2] - B->centre[2]};
            double rigid[3] = {B->U[0] + B->Omega[1] * p[2] - B->Omega[2] * p[1],
                               B->U[1] + B->Omega[2] * p[0] - B->Omega[0] * p[2],
                               B->U[2] + B->Omega[0] * p[1] - B->Omega[1] * p[0]};
            for (int c = 0; c < 3; c++) {
                size_t row = 3 * i + (size_t)c;
                double u = grad ? grad[3 * c] * x[0] + grad[3 * c + 1] * x[1] +
                                      grad[3 * c + 2] * x[2]
                                : 0.0;
                v[row] = (w ? w[row] : 0.0) - u + (prescribed ? rigid[c] : 0.0);
                for (int j = 0; j < s->rank[b]; j++) {
                    double k = 0.0;
                    for (int d = 0; d < 6; d++)
                        k += kcol(d, c, p, inv) * Q[6 * j + d];
                    s->B[row + (s->col[b] + (size_t)j) * m] = k;
                }
            }
        }
    }
}


/* The free bodies' loads in the reduced basis: y_j = Q_b^T (F, T / ell). */
static void reduced_loads(bac_bodies *s, size_t nbodies, const bac_bodies_body *bodies)
{
    for (size_t b = 0; b < nbodies; b++) {
        const bac_bodies_body *B = bodies + b;
        const double *Q = s->Q + 36 * b;
        double F[6] = {B->force[0], B->force[1], B->force[2], B->torque[0] / s->ell[b],
                       B->torque[1] / s->ell[b], B->torque[2] / s->ell[b]};
        for (int j = 0; j < s->rank[b]; j++) {
            double sum = 0.0;
            for (int d = 0; d < 6; d++)
                sum += Q[6 * j + d] * F[d];
            s->y[s->col[b] + (size_t)j] = sum;
        }
    }
}

/* Inside OpenBLAS, with L L^T = M: W = L^-1 [K_red | v], N = W_K^T W_K, and
 * N y = F' - W_K^T W_v (y holds F' on entry, the velocities on return);
 * then L^-T (W_v + W_K y) = lambda in B's last column. */
static bac_status factor_and_solve(bac_bodies *s, size_t nblobs, size_t r, bac_err *err)
{
    size_t m = 3 * nblobs;
    lapack_int info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'L', (lapack_int)m, s->mat,
                                          (lapack_int)m);
    if (info > 0)
        return bac_fail(err, BAC_ENUM,
                        "lapack: dpotrf failed at column %d of %zu (blob %d: the mobility is "
                        "not positive definite)",
                        (int)info, m, ((int)info - 1) / 3);
    if (info < 0)
        return bac_fail(err, BAC_ENUM, "lapack: dpotrf argument %d invalid", (int)-info);
    int im = (int)m, ir = (int)r;
    double *Wv = s->B + m * r;
    cblas_dtrsm(CblasColMajor, CblasLeft, CblasLower, CblasNoTrans, CblasNonUnit, im, ir + 1,
                1.0, s->mat, im, s->B, im);
    if (r > 0) {
        cblas_dsyrk(CblasColMajor, CblasLower, CblasTrans, ir, im, 1.0, s->B, im, 0.0, s->N, ir);
        cblas_dgemv(CblasColMajor, CblasTrans, im, ir, -1.0, s->B, im, Wv, 1, 1.0, s->y, 1);
        info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'L', (lapack_int)r, s->N, (lapack_int)r);
        if (info != 0)
            return bac_fail(err, BAC_ENUM,
                            "lapack: dpotrf failed (info %d) on the free bodies' %zu x %zu "
                            "reduced resistance",
                            (int)info, r, r);
        info = LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'L', (lapack_int)r, 1, s->N,
                                   (lapack_int)r, s->y, (lapack_int)r);
        if (info != 0)
            return bac_fail(err, BAC_ENUM, "lapack: dpotrs failed (info %d)", (int)info);
        cblas_dgemv(CblasColMajor, CblasNoTrans, im, ir, 1.0, s->B, im, s->y, 1, 1.0, Wv, 1);
    }
    cblas_dtrsv(CblasColMajor, CblasLower, CblasTrans, CblasNonUnit, im, s->mat, im, Wv, 1);
    return BAC_OK;
}

/* Matrix-free: X = M^-1 [K_red | v] by CG, N = K_red^T X_K (symmetrised),
 * N y = F' - K_red^T X_v, and lambda = X_v + X_K y into B's last column. */
static bac_status cg_solve(bac_bodies *s, size_t nblobs, const double *pos, size_t r,
                           bac_err *err)
{
    size_t m = 3 * nblobs;
    int im = (int)m, ir = (int)r;
    /* the CG solve brackets its own calls into OpenBLAS (blas_guard.h) */
    bac_status st = bac_cg_set_kernel(s->cg, s->kernel, err);
    bac_cg_stats cs;
    if (!st)
        st = bac_cg_solve(s->cg, nblobs, pos, 3, ir + 1, s->B, s->X, s->tol, 5000, &cs, err);
    if (st || (st = bac_blas_enter(err)))
        return st;
    s->iterations = cs.iterations_max;
    double *Xv = s->X + m * r, *lam = s->B + m * r;
    if (r > 0) {
        cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, ir, ir, im, 1.0, s->B, im, s->X, im,
                    0.0, s->N, ir);
        for (size_t i = 0; i < r; i++)
            for (size_t j = 0; j < i; j++)
                s->N[i + r * j] = s->N[j + r * i] = 0.5 * (s->N[i + r * j] + s->N[j + r * i]);
        cblas_dgemv(CblasColMajor, CblasTrans, im, ir, -1.0, s->B, im, Xv, 1, 1.0, s->y, 1);
        lapack_int info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'L', (lapack_int)r, s->N,
                                              (lapack_int)r);
        if (info == 0)
            info = LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'L', (lapack_int)r, 1, s->N,
                                       (lapack_int)r, s->y, (lapack_int)r);
        if (info != 0) {
            bac_blas_leave();
            return bac_fail(err, BAC_ENUM,
                            "lapack: the free bodies' %zu x %zu reduced resistance failed "
                            "(info %d)",
                            r, r, (int)info);
        }
    }
    memcpy(lam, Xv, m * sizeof *lam);
    if (r > 0)
        cblas_dgemv(CblasColMajor, CblasNoTrans, im, ir, 1.0, s->X, im, s->y, 1, 1.0, lam, 1);
    bac_blas_leave();
    return BAC_OK;
}

/* The free bodies' U, Omega from y; the prescribed ones' loads from lambda
 * (Wv); BAC_ENUM if anything is not finite. */
static bac_status finish(bac_bodies *s, size_t nblobs, const double *pos, size_t nbodies,
                         bac_bodies_body *bodies, const double *lam, bac_err *err)
{
    for (size_t b = 0; b < nbodies; b++) {
        bac_bodies_body *B = bodies + b;
        if (B->motion == BAC_BODIES_FREE) {
            double Y[6] = {0.0};
            for (int j = 0; j < s->rank[b]; j++)
                for (int d = 0; d < 6; d++)
                    Y[d] += s->Q[36 * b + 6 * (size_t)j + (size_t)d] * s->y[s->col[b] + (size_t)j];
            for (int c = 0; c < 3; c++) {
                B->U[c] = Y[c];
                B->Omega[c] = Y[3 + c] / s->ell[b];
            }
            continue;
        }
        double F[3] = {0.0}, T[3] = {0.0};
        for (size_t i = B->first; i < B->first + B->count; i++) {
            const double *l = lam + 3 * i, *x = pos + 3 * i;
            double p[3] = {x[0] - B->centre[0], x[1] - B->centre[1], x[2] - B->centre[2]};
            for (int c = 0; c < 3; c++)
                F[c] += l[c];
            T[0] += p[1] * l[2] - p[2] * l[1];
            T[1] += p[2] * l[0] - p[0] * l[2];
            T[2] += p[0] * l[1] - p[1] * l[0];
        }
        memcpy(B->force, F, sizeof F);
        memcpy(B->torque, T, sizeof T);
    }
    for (size_t i = 0; i < 3 * nblobs; i++)
        if (!isfinite(lam[i]))
            return bac_fail(err, BAC_ENUM, "bodies: blob %zu's force is not finite", i / 3);
    for (size_t b = 0; b < nbodies; b++)
        if (!finite3(bodies[b].U) || !finite3(bodies[b].Omega))
            return bac_fail(err, BAC_ENUM, "bodies: body %zu's velocity is not finite", b);
    return BAC_OK;
}

bac_status bac_bodies_solve(bac_bodies *self, size_t nblobs, const double *pos,
                            const double *w, const double *grad, size_t nbodies,
                            bac_bodies_body *bodies, double *lambda, bac_err *err)
{
    bac_status st = check_input(self, nblobs, pos, w, grad, nbodies, bodies, err);
    if (st)
        return st;
    size_t r = 0;
    for (size_t b = 0; b < nbodies; b++) {
        self->col[b] = r;
        self->rank[b] = 0;
        self->ell[b] = 1.0;
        if (bodies[b].motion == BAC_BODIES_PRESCRIBED)
            continue;
        st = body_basis(self, pos, bodies + b, self->Q + 36 * b, self->rank + b, self->ell + b,
                        err);
        if (st)
            return st;
        r += (size_t)self->rank[b];
    }
    fill_columns(self, nblobs, pos, w, grad, nbodies, bodies, r);
    reduced_loads(self, nbodies, bodies);
    size_t m = 3 * nblobs;
    if (self->cg) {
        st = cg_solve(self, nblobs, pos, r, err);
    } else {
        self->kernel->assemble(self->kernel, nblobs, pos, self->a, self->mu, self->mat, m);
        if ((st = bac_blas_enter(err)))
            return st;
        st = factor_and_solve(self, nblobs, r, err);
        bac_blas_leave();
    }
    if (st)
        return st;
    const double *lam = self->B + m * r;
    if ((st = finish(self, nblobs, pos, nbodies, bodies, lam, err)))
        return st;
    if (lambda)
        memcpy(lambda, lam, m * sizeof *lambda);
    return BAC_OK;
}
