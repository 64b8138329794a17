/*
 * cg.c: preconditioned conjugate gradients for a blob mobility, see cg.h.
 *
 * Layout: inside the solver every vector of the nrhs columns is stored
 * row-interleaved (element (row, k) at row * nrhs + k), so the product's
 * inner loop, for one blob pair, runs over the columns through contiguous
 * memory. B and X are converted at entry and exit (O(m nrhs), nothing next
 * to one product).
 *
 * Kernel: the product is the kernel's matrix-free apply (mobility.h; RPY
 * by default, rpy.c), which takes exactly this interleaved layout, and the
 * preconditioner's blocks are the kernel's own dense assembly. test_cg
 * checks the CG solution against the dense Cholesky one.
 *
 * Converged columns: when a column converges its slot is swapped with the
 * last active slot (a permutation remembers which column lives where), so
 * the product and the preconditioner touch only the first nact slots.
 *
 * Convergence is judged on the recursively updated residual r, which drifts
 * from b - M x only by rounding (M is well conditioned after the block
 * preconditioner: tens of iterations); the test compares with the dense
 * solution to make sure.
 */
#include "core/cg.h"
#include "core/blas_guard.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/mobility.h"

/* Relative position tolerance for two blocks to share one factor. */
#define BAC_CG_SAME_BLOCK 1e-12

/* One cached block factorisation: the block's shape (positions relative to
 * its first blob) and the Cholesky factor of its self mobility. */
typedef struct {
    int valid, used; /* used: some block of the current solve maps here */
    int ncomp;
    size_t nb;     /* blobs */
    double scale;  /* max |relative coordinate|: the block's size */
    double base[3]; /* the first blob (kernels that are not translation invariant) */
    double *rel;   /* 3 block */
    double *chol;  /* (3 block)^2; lower triangle of (ncomp nb)^2, ld ncomp nb */
} cg_factor;

struct bac_cg {
    size_t cap; /* blobs */
    double a, mu;
    const bac_mobility *kernel; /* has BAC_MOB_MATRIX_FREE */

    /* CG workspace, sized for mcap rows x rcap columns. */
    size_t mcap;
    int rcap;
    double *x, *r, *z, *p, *q;
    double *bb, *rz, *res; /* per slot: ||b||^2, r.z, ||r||/||b|| */
    double *rr, *al;       /* per slot: ||r||^2; alpha, then the new r.z, beta */
    int *col, *iters;      /* per slot: column held, iterations done */

    /* Preconditioner. */
    int block;
    size_t nfac;       /* slots in fac (ceil(cap / block)) */
    cg_factor *fac;
    int *map;          /* block -> factor slot, per solve */
    double *scratch;   /* 3 block x rcap, column-major for dpotrs */
    long nfactorised;
};

bac_cg *bac_cg_new(size_t nblobs_max, double a, double mu, bac_err *err)
{
    if (nblobs_max == 0 || !(a > 0.0) || !(mu > 0.0) || !isfinite(a) || !isfinite(mu)) {
        bac_fail(err, BAC_EINPUT,
                 "cg: need blobs > 0, radius > 0, mu > 0 (got %zu, %g, %g)",
                 nblobs_max, a, mu);
        return NULL;
    }
    bac_cg *s = calloc(1, sizeof *s);
    if (!s) {
        bac_fail(err, BAC_ENOMEM, "cg: out of memory");
        return NULL;
    }
    s->cap = nblobs_max;
    s->a = a;
    s->mu = mu;
    s->kernel = bac_mobility_default();
    /* Planar with up to 4 right-hand sides, the colony's case, up front. */
    s->mcap = 2 * nblobs_max;
    s->rcap = 4;
    size_t len = s->mcap * (size_t)s->rcap;
    s->x = malloc(len * sizeof *s->x);
    s->r = malloc(len * sizeof *s->r);
    s->z = malloc(len * sizeof *s->z);
    s->p = malloc(len * sizeof *s->p);
    s->q = malloc(len * sizeof *s->q);
    s->bb = malloc((size_t)s->rcap * sizeof *s->bb);
    s->rz = malloc((size_t)s->rcap * sizeof *s->rz);
    s->res = malloc((size_t)s->rcap * sizeof *s->res);
    s->rr = malloc((size_t)s->rcap * sizeof *s->rr);
    s->al = malloc((size_t)s->rcap * sizeof *s->al);
    s->col = malloc((size_t)s->rcap * sizeof *s->col);
    s->iters = malloc((size_t)s->rcap * sizeof *s->iters);
    if (!s->x || !s->r || !s->z || !s->p || !s->q || !s->bb || !s->rz || !s->res ||
        !s->rr || !s->al || !s->col || !s->iters) {
        bac_cg_free(s);
        bac_fail(err, BAC_ENOMEM, "cg: out of memory for %zu blobs", nblobs_max);
        return NULL;
    }
    return s;
}

static void drop_factors(bac_cg *s)
{
    for (size_t i = 0; i < s->nfac; i++) {
        free(s->fac[i].rel);
        free(s->fac[i].chol);
    }
    free(s->fac);
    free(s->map);
    free(s->scratch);
    s->fac = NULL;
    s->map = NULL;
    s->scratch = NULL;
    s->nfac = 0;
}

void bac_cg_free(bac_cg *self)
{
    if (!self)
        return;
    drop_factors(self);
    free(self->x);
    free(self->r);
    free(self->z);
    free(self->p);
    free(self->q);
    free(self->bb);
    free(self->rz);
    free(self->res);
    free(self->rr);
    free(self->al);
    free(self->col);
    free(self->iters);
    free(self);
}

bac_status bac_cg_set_kernel(bac_cg *self, const bac_mobility *kernel, bac_err *err)
{
    if (!kernel)
        kernel = bac_mobility_default();
    if (!(kernel->flags & BAC_MOB_MATRIX_FREE) || !kernel->apply)
        return bac_fail(err, BAC_EINPUT,
                        "cg: the %s kernel has no matrix-free product (the iterative solver "
                        "needs one)",
                        kernel->name);
    if (kernel != self->kernel)
        drop_factors(self); /* the cached blocks were the old kernel's */
    self->kernel = kernel;
    return BAC_OK;
}

void bac_cg_set_blocks(bac_cg *self, int block)
{
    if (block < 0)
        block = 0;
    if (block == self->block)
        return;
    drop_factors(self);
    self->block = block;
}

long bac_cg_factorisations(const bac_cg *self) { return self->nfactorised; }

static int grow_array(double **p, size_t len)
{
    double *q = realloc(*p, len * sizeof *q);
    if (!q)
        return 0;
    *p = q;
    return 1;
}

/* Workspace for m rows and nrhs columns, and the preconditioner's tables. */
static bac_status grow(bac_cg *s, size_t m, int nrhs, bac_err *err)
{
    if (m > s->mcap || nrhs > s->rcap) {
        size_t mc = m > s->mcap ? m : s->mcap;
        int rc = nrhs > s->rcap ? nrhs : s->rcap;
        size_t len = mc * (size_t)rc;
        if (!grow_array(&s->x, len) || !grow_array(&s->r, len) ||
            !grow_array(&s->z, len) || !grow_array(&s->p, len) ||
            !grow_array(&s->q, len) || !grow_array(&s->bb, (size_t)rc) ||
            !grow_array(&s->rz, (size_t)rc) || !grow_array(&s->res, (size_t)rc) ||
            !grow_array(&s->rr, (size_t)rc) || !grow_array(&s->al, (size_t)rc))
            return bac_fail(err, BAC_ENOMEM, "cg: out of memory for %zu x %d", mc, rc);
        int *c = realloc(s->col, (size_t)rc * sizeof *c);
        if (!c)
            return bac_fail(err, BAC_ENOMEM, "cg: out of memory for %d columns", rc);
        s->col = c;
        c = realloc(s->iters, (size_t)rc * sizeof *c);
        if (!c)
            return bac_fail(err, BAC_ENOMEM, "cg: out of memory for %d columns", rc);
        s->iters = c;
        s->mcap = mc;
        s->rcap = rc;
        free(s->scratch); /* sized by rcap: reallocated below */
        s->scratch = NULL;
    }
    if (s->block > 0) {
        size_t bl = (size_t)s->block;
        if (!s->fac) {
            s->nfac = (s->cap + bl - 1) / bl;
            s->fac = calloc(s->nfac, sizeof *s->fac);
            s->map = malloc(s->nfac * sizeof *s->map);
            if (!s->fac || !s->map) {
                drop_factors(s);
                return bac_fail(err, BAC_ENOMEM, "cg: out of memory for %zu blocks",
                                (s->cap + bl - 1) / bl);
            }
        }
        if (!s->scratch) {
            s->scratch = malloc(3 * bl * (size_t)s->rcap * sizeof *s->scratch);
            if (!s->scratch)
                return bac_fail(err, BAC_ENOMEM, "cg: out of memory for block %zu", bl);
        }
    }
    return BAC_OK;
}

/* Q = M P on the first nact of ld interleaved columns: the kernel's
 * matrix-free product (for RPY, rpy.c). */
static void product(const bac_cg *s, size_t n, const double *pos, int ncomp, int ld,
                    int nact, const double *P, double *Q)
{
    s->kernel->apply(s->kernel, n, pos, s->a, s->mu, ncomp, nact, P, Q, (size_t)ld);
}

/* Does the block of nb blobs at bp (packed xyz) have factor f's shape? For a
 * kernel that is not translation invariant it must also be in the same
 * place. */
static int same_shape(const bac_cg *s, const cg_factor *f, int ncomp, size_t nb,
                      const double *bp)
{
    if (!f->valid || f->ncomp != ncomp || f->nb != nb)
        return 0;
    double tol = BAC_CG_SAME_BLOCK * f->scale;
    int moved = !(s->kernel->flags & BAC_MOB_TRANSLATION_INVARIANT);
    for (int c = 0; c < 3 && moved; c++)
        if ((ncomp == 3 || c != 1) && !(fabs(bp[c] - f->base[c]) <= tol))
            return 0;
    for (size_t i = 0; i < nb; i++)
        for (int c = 0; c < 3; c++) {
            if (ncomp == 2 && c == 1)
                continue; /* the planar kernel never reads y */
            if (!(fabs(bp[3 * i + (size_t)c] - bp[c] - f->rel[3 * i + (size_t)c]) <= tol))
                return 0;
        }
    return 1;
}

/* Map every block to a factor slot, factorising the shapes not yet cached.
 * Pass 1 keeps every cached factor some block still matches; pass 2 gives
 * the other blocks slots that no block of this solve wants. */
static bac_status prepare_blocks(bac_cg *s, size_t n, const double *pos, int ncomp,
                                 bac_err *err)
{
    size_t bl = (size_t)s->block, nblk = (n + bl - 1) / bl;
    for (size_t e = 0; e < s->nfac; e++)
        s->fac[e].used = 0;
    int last = -1;
    for (size_t b = 0; b < nblk; b++) {
        size_t start = b * bl, nb = start + bl <= n ? bl : n - start;
        const double *bp = pos + 3 * start;
        s->map[b] = -1;
        if (last >= 0 && same_shape(s, &s->fac[last], ncomp, nb, bp)) {
            s->map[b] = last;
            continue;
        }
        for (size_t e = 0; e < s->nfac; e++)
            if (same_shape(s, &s->fac[e], ncomp, nb, bp)) {
                s->map[b] = (int)e;
                s->fac[e].used = 1;
                last = (int)e;
                break;
            }
    }
    size_t free_slot = 0;
    for (size_t b = 0; b < nblk; b++) {
        if (s->map[b] >= 0)
            continue;
        size_t start = b * bl, nb = start + bl <= n ? bl : n - start;
        const double *bp = pos + 3 * start;
        for (size_t e = 0; e < s->nfac && s->map[b] < 0; e++)
            if (s->fac[e].used && same_shape(s, &s->fac[e], ncomp, nb, bp))
                s->map[b] = (int)e;
        if (s->map[b] >= 0)
            continue;
        while (s->fac[free_slot].used) /* a free slot exists: slots >= blocks */
            free_slot++;
        cg_factor *f = &s->fac[free_slot];
        if (!f->rel) {
            f->rel = malloc(3 * bl * sizeof *f->rel);
            f->chol = malloc(9 * bl * bl * sizeof *f->chol);
            if (!f->rel || !f->chol)
                return bac_fail(err, BAC_ENOMEM, "cg: out of memory for block %zu", b);
        }
        f->valid = 0;
        f->ncomp = ncomp;
        f->nb = nb;
        f->scale = 0.0;
        for (size_t i = 0; i < nb; i++)
            for (int c = 0; c < 3; c++) {
                double d = bp[3 * i + (size_t)c] - bp[c];
                f->rel[3 * i + (size_t)c] = d;
                if (ncomp == 3 || c != 1)
                    f->scale = fmax(f->scale, fabs(d));
            }
        size_t mb = (size_t)ncomp * nb;
        for (int c = 0; c < 3; c++)
            f->base[c] = bp[c];
        if (ncomp == 2)
            s->kernel->assemble_planar(s->kernel, nb, bp, s->a, s->mu, f->chol, mb);
        else
            s->kernel->assemble(s->kernel, nb, bp, s->a, s->mu, f->chol, mb);
        bac_status st = bac_blas_enter(err);
        if (st)
            return st;
        lapack_int info = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'L', (lapack_int)mb,
                                              f->chol, (lapack_int)mb);
        bac_blas_leave();
        s->nfactorised++;
        if (info != 0)
            return bac_fail(err, BAC_ENUM,
                            "cg: preconditioner block %zu (blobs %zu..%zu): dpotrf failed "
                            "(info %d, not positive definite)",
                            b, start, start + nb - 1, (int)info);
        f->valid = 1;
        f->used = 1;
        s->map[b] = (int)free_slot;
    }
    return BAC_OK;
}

/* Z = P^-1 R on the first nact interleaved columns. */
static bac_status precondition(bac_cg *s, size_t n, int ncomp, int ld, int nact,
                               const double *R, double *Z, bac_err *err)
{
    size_t m = (size_t)ncomp * n;
    if (s->block <= 0) {
        for (size_t i = 0; i < m; i++)
            memcpy(Z + i * (size_t)ld, R + i * (size_t)ld, (size_t)nact * sizeof *Z);
        return BAC_OK;
    }
    size_t bl = (size_t)s->block, nblk = (n + bl - 1) / bl;
    double *W = s->scratch;
    for (size_t b = 0; b < nblk; b++) {
        const cg_factor *f = &s->fac[s->map[b]];
        size_t mb = (size_t)ncomp * f->nb, r0 = (size_t)ncomp * b * bl;
        for (size_t i = 0; i < mb; i++)
            for (int k = 0; k < nact; k++)
                W[i + (size_t)k * mb] = R[(r0 + i) * (size_t)ld + (size_t)k];
        bac_status st = bac_blas_enter(err);
        if (st)
            return st;
        lapack_int info = LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'L', (lapack_int)mb, nact,
                                              f->chol, (lapack_int)mb, W, (lapack_int)mb);
        bac_blas_leave();
        if (info != 0)
            return bac_fail(err, BAC_ENUM, "cg: dpotrs failed on block %zu (info %d)", b,
                            (int)info);
        for (size_t i = 0; i < mb; i++)
            for (int k = 0; k < nact; k++)
                Z[(r0 + i) * (size_t)ld + (size_t)k] = W[i + (size_t)k * mb];
    }
    return BAC_OK;
}

/* Per-slot dot products of the first nact columns. */
static void dots(size_t m, int ld, int nact, const double *u, const double *v, double *out)
{
    for (int k = 0; k < nact; k++)
        out[k] = 0.0;
    for (size_t i = 0; i < m; i++)
        for (int k = 0; k < nact; k++)
            out[k] += u[i * (size_t)ld + (size_t)k] * v[i * (size_t)ld + (size_t)k];
}

static void swap_d(double *u, int i, int j)
{
    double t = u[i];
    u[i] = u[j];
    u[j] = t;
}

/* Exchange slots i and j in every per-slot array. */
static void swap_slots(bac_cg *s, size_t m, int ld, int i, int j)
{
    if (i == j)
        return;
    double *arr[5] = {s->x, s->r, s->z, s->p, s->q};
    for (int a = 0; a < 5; a++)
        for (size_t row = 0; row < m; row++)
            swap_d(arr[a] + row * (size_t)ld, i, j);
    swap_d(s->bb, i, j);
    swap_d(s->rz, i, j);
    swap_d(s->res, i, j);
    swap_d(s->rr, i, j);
    int t = s->col[i];
    s->col[i] = s->col[j];
    s->col[j] = t;
    t = s->iters[i];
    s->iters[i] = s->iters[j];
    s->iters[j] = t;
}

/* Move every converged slot among the first *nact past the active ones. */
static void retire(bac_cg *s, size_t m, int ld, int *nact, double tol)
{
    for (int k = 0; k < *nact;) {
        double res = s->bb[k] > 0.0 ? sqrt(s->rr[k] / s->bb[k]) : 0.0;
        s->res[k] = res;
        if (res <= tol) {
            (*nact)--;
            swap_slots(s, m, ld, k, *nact);
        } else {
            k++;
        }
    }
}

static void write_back(const bac_cg *s, size_t m, int nrhs, double *X)
{
    for (int k = 0; k < nrhs; k++) {
        double *xc = X + (size_t)s->col[k] * m;
        for (size_t i = 0; i < m; i++)
            xc[i] = s->x[i * (size_t)nrhs + (size_t)k];
    }
}

static void fill_stats(const bac_cg *s, int nrhs, int converged, bac_cg_stats *stats)
{
    if (!stats)
        return;
    memset(stats, 0, sizeof *stats);
    for (int k = 0; k < nrhs; k++) {
        if (s->iters[k] > stats->iterations_max)
            stats->iterations_max = s->iters[k];
        stats->iterations_total += s->iters[k];
        stats->residual_max = fmax(stats->residual_max, s->res[k]);
    }
    stats->converged = converged;
}

/* The arguments of bac_cg_solve, checked. */
static bac_status check_args(const bac_cg *self, size_t n, const double *pos, int ncomp,
                             int nrhs, double tol, int maxit, bac_err *err)
{
    if (n == 0 || n > self->cap)
        return bac_fail(err, BAC_EINPUT, "cg: %zu blobs, capacity %zu", n, self->cap);
    if (ncomp != 2 && ncomp != 3)
        return bac_fail(err, BAC_EINPUT, "cg: ncomp must be 2 or 3, got %d", ncomp);
    if (nrhs < 1)
        return bac_fail(err, BAC_EINPUT, "cg: nrhs must be >= 1, got %d", nrhs);
    if (!(tol > 0.0) || !(maxit >= 0))
        return bac_fail(err, BAC_EINPUT, "cg: need tol > 0 and maxit >= 0 (got %g, %d)",
                        tol, maxit);
    for (size_t i = 0; i < 3 * n; i++)
        if (!isfinite(pos[i]))
            return bac_fail(err, BAC_ENUM, "cg: non-finite position of blob %zu", i / 3);
    return BAC_OK;
}

/* The columns of B and the guesses X, interleaved into r and x; *any_guess
 * says whether some guess is not zero. */
static bac_status load_columns(bac_cg *self, size_t m, int nrhs, const double *B,
                               const double *X, int *any_guess, bac_err *err)
{
    const int ld = nrhs;
    double *x = self->x, *r = self->r;
    *any_guess = 0;
    for (int k = 0; k < nrhs; k++) {
        self->col[k] = k;
        self->iters[k] = 0;
        self->res[k] = 0.0;
        double bb = 0.0;
        for (size_t i = 0; i < m; i++) {
            double bv = B[i + (size_t)k * m];
            bb += bv * bv;
            x[i * (size_t)ld + (size_t)k] = X[i + (size_t)k * m];
            r[i * (size_t)ld + (size_t)k] = bv;
        }
        if (!isfinite(bb))
            return bac_fail(err, BAC_ENUM, "cg: non-finite right-hand side in column %d", k);
        self->bb[k] = bb;
        for (size_t i = 0; i < m; i++) {
            double *xi = x + i * (size_t)ld + (size_t)k;
            if (bb == 0.0)
                *xi = 0.0; /* M x = 0 has only x = 0 */
            else if (*xi != 0.0)
                *any_guess = 1;
        }
    }
    return BAC_OK;
}

/* The preconditioned CG iterations on the *nact active columns, from the
 * residuals in r; columns retire as they converge. */
static bac_status iterate(bac_cg *self, size_t n, const double *pos, int ncomp, int ld,
                          int *nact_io, double tol, int maxit, bac_err *err)
{
    const size_t m = (size_t)ncomp * n;
    double *x = self->x, *r = self->r, *z = self->z, *p = self->p, *q = self->q;
    double *rr = self->rr, *pq = self->al;
    int nact = *nact_io;
    bac_status st = BAC_OK;
    for (int it = 0; it < maxit && nact > 0; it++) {
        product(self, n, pos, ncomp, ld, nact, p, q);
        dots(m, ld, nact, p, q, pq);
        for (int k = 0; k < nact; k++) {
            if (!(pq[k] > 0.0) || !isfinite(pq[k]) || !isfinite(self->rz[k])) {
                st = bac_fail(err, BAC_ENUM,
                              "cg: breakdown in column %d at iteration %d (p.Mp = %g, r.z = %g)",
                              self->col[k], it + 1, pq[k], self->rz[k]);
                goto out;
            }
            pq[k] = self->rz[k] / pq[k]; /* alpha */
            self->iters[k]++;
        }
        for (size_t i = 0; i < m; i++) {
            double *xi = x + i * (size_t)ld, *ri = r + i * (size_t)ld;
            const double *pi = p + i * (size_t)ld, *qi = q + i * (size_t)ld;
            for (int k = 0; k < nact; k++) {
                xi[k] += pq[k] * pi[k];
                ri[k] -= pq[k] * qi[k];
            }
        }
        dots(m, ld, nact, r, r, rr);
        retire(self, m, ld, &nact, tol);
        if (nact == 0)
            break;
        if ((st = precondition(self, n, ncomp, ld, nact, r, z, err)))
            goto out;
        dots(m, ld, nact, r, z, pq); /* new r.z */
        for (int k = 0; k < nact; k++) {
            double beta = pq[k] / self->rz[k];
            self->rz[k] = pq[k];
            pq[k] = beta;
        }
        for (size_t i = 0; i < m; i++) {
            double *pi = p + i * (size_t)ld;
            const double *zi = z + i * (size_t)ld;
            for (int k = 0; k < nact; k++)
                pi[k] = zi[k] + pq[k] * pi[k];
        }
    }
out:
    *nact_io = nact;
    return st;
}

/* Columns still active after maxit iterations: the worst one, in words. */
static bac_status unconverged(const bac_cg *self, int nact, double tol, int maxit, bac_err *err)
{
    int worst = 0;
    for (int k = 1; k < nact; k++)
        if (!(self->res[k] <= self->res[worst]))
            worst = k;
    if (!isfinite(self->res[worst]))
        return bac_fail(err, BAC_ENUM, "cg: non-finite residual in column %d after %d iterations",
                        self->col[worst], self->iters[worst]);
    return bac_fail(err, BAC_ENUM,
                    "cg: no convergence in %d iterations (residual %.3g > tol %.3g, column %d)",
                    maxit, self->res[worst], tol, self->col[worst]);
}

bac_status bac_cg_solve(bac_cg *self, size_t n, const double *pos, int ncomp,
                        int nrhs, const double *B, double *X, double tol,
                        int maxit, bac_cg_stats *stats, bac_err *err)
{
    if (stats)
        memset(stats, 0, sizeof *stats);
    bac_status st = check_args(self, n, pos, ncomp, nrhs, tol, maxit, err);
    if (st)
        return st;
    size_t m = (size_t)ncomp * n;
    if ((st = grow(self, m, nrhs, err)))
        return st;
    if (self->block > 0 && (st = prepare_blocks(self, n, pos, ncomp, err)))
        return st;

    const int ld = nrhs;
    double *x = self->x, *r = self->r, *z = self->z, *p = self->p, *q = self->q;
    int any_guess;
    if ((st = load_columns(self, m, nrhs, B, X, &any_guess, err)))
        return st;
    /* r = b - M x, skipping the product for a zero initial guess. */
    if (any_guess) {
        product(self, n, pos, ncomp, ld, nrhs, x, q);
        for (size_t i = 0; i < m * (size_t)ld; i++)
            r[i] -= q[i];
    }

    int nact = nrhs;
    dots(m, ld, nact, r, r, self->rr);
    for (int k = 0; k < nact; k++)
        if (!isfinite(self->rr[k]))
            return bac_fail(err, BAC_ENUM, "cg: non-finite initial residual in column %d", k);
    retire(self, m, ld, &nact, tol);
    if (nact > 0) {
        if ((st = precondition(self, n, ncomp, ld, nact, r, z, err)))
            goto out;
        dots(m, ld, nact, r, z, self->rz);
        for (size_t i = 0; i < m; i++)
            memcpy(p + i * (size_t)ld, z + i * (size_t)ld, (size_t)nact * sizeof *p);
    }
    if ((st = iterate(self, n, pos, ncomp, ld, &nact, tol, maxit, err)))
        goto out;
    if (nact > 0)
        st = unconverged(self, nact, tol, maxit, err);
out:
    write_back(self, m, nrhs, X);
    fill_stats(self, nrhs, st == BAC_OK && nact == 0, stats);
    return st;
}
