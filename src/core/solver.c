/*
 * solver.c: the blob solve of one instant, see solver.h (docs/model.md sections
 * 4 and 10).
 *
 * A path is a list of the blob velocity components it keeps (x z, or
 * x y z): bac_system. The constraint kind (constraint.h) fills the
 * right-hand sides for those rows; solve_linear() solves M X = B for all of
 * them at once (dense: assemble, dpotrf or dsposv, dpotrs; iterative: CG
 * warm started from the previous solve); the kind turns X into the blob
 * forces, and report() adds what every kind reports (power, totals, rods).
 */
#include "core/solver.h"

#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/cg.h"
#include "core/mobility.h"

struct bac_solver {
    size_t cap;     /* blobs */
    double a, mu;
    bac_path path;
    const bac_mobility *kernel; /* never NULL */
    bac_method method;
    double tol;     /* iterative: relative residual per column */
    int block;      /* iterative: blobs per rigid block (preconditioner) */
    size_t rcap;    /* rows rhs and x hold (m x BAC_CON_MAX_COLUMNS each) */
    size_t mcap;    /* rows the dense matrix holds (mcap x mcap), 0 until used */
    double *mat;    /* dense path: the mobility, then its Cholesky factor */
    double *rhs;    /* [K | w], then (dense) the solutions */
    double *x;      /* iterative path: solutions, kept as the next warm start */
    size_t xcap;    /* rows x holds (m x BAC_CON_MAX_COLUMNS) */
    size_t x_rows;  /* rows of the warm start in x (0: none) */
    int x_cols;
    const bac_constraint *x_kind; /* whose right-hand sides x solves */
    bac_cg *cg;
    float *swork;   /* mixed precision: the single-precision factor and rhs */
    double *dwork;  /* mixed precision: refinement workspace, 2m x BAC_CON_MAX_COLUMNS */
    int mixed;      /* mixed precision allowed (default on) */
    double *forces; /* 3 cap */
    size_t rods_cap;  /* rods rod_force and rod_torque hold */
    double *rod_force, *rod_torque; /* 3 rods_cap each */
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
    s->kernel = bac_mobility_default();
    s->tol = 1e-8;
    s->mixed = 1;
    s->rcap = 2 * nblobs;
    s->rhs = malloc(s->rcap * BAC_CON_MAX_COLUMNS * sizeof *s->rhs);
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
    free(self->rod_force);
    free(self->rod_torque);
    free(self);
}

void bac_solver_set_path(bac_solver *self, bac_path path) { self->path = path; }

void bac_solver_set_kernel(bac_solver *self, const bac_mobility *kernel)
{
    self->kernel = kernel ? kernel : bac_mobility_default();
}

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
    int iterative = s->method == BAC_METHOD_ITERATIVE;
    if (m <= s->rcap && (!iterative || s->xcap >= s->rcap))
        return BAC_OK;
    size_t rows = m > s->rcap ? m : s->rcap;
    if (rows > s->rcap) {
        double *rhs = realloc(s->rhs, rows * BAC_CON_MAX_COLUMNS * sizeof *rhs);
        if (!rhs)
            return bac_fail(err, BAC_ENOMEM, "solver: out of memory for %zu unknowns", m);
        s->rhs = rhs;
        s->rcap = rows;
    }
    if (iterative && s->xcap < rows) {
        double *x = realloc(s->x, rows * BAC_CON_MAX_COLUMNS * sizeof *x);
        if (!x)
            return bac_fail(err, BAC_ENOMEM, "solver: out of memory for %zu unknowns", m);
        s->x = x;
        s->xcap = rows;
    }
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
        float *sw = realloc(s->swork, m * (m + BAC_CON_MAX_COLUMNS) * sizeof *sw);
        double *dw = sw ? realloc(s->dwork, 2 * m * BAC_CON_MAX_COLUMNS * sizeof *dw) : NULL;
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

bac_status bac_sym_pinv_solve(int k, const double *A, const double *b,
                              double *x, double rcond, bac_err *err)
{
    double v[36], ev[6], work[64];
    memcpy(v, A, (size_t)(k * k) * sizeof *v);
    bac_status st = bac_blas_enter(err);
    if (st)
        return st;
    lapack_int info = LAPACKE_dsyev_work(LAPACK_ROW_MAJOR, 'V', 'U', k, v, k, ev,
                                         work, 64);
    bac_blas_leave();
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

/* Iterative: X = M^-1 B by CG, warm started from the previous solve when it
 * had the same rows, columns and kind. B is overwritten with X. */
static bac_status solve_iterative(bac_solver *s, const bac_system *sys,
                                  const bac_constraint *kind, int ncols, double *B,
                                  int *iterations, bac_err *err)
{
    if (!(s->kernel->flags & BAC_MOB_MATRIX_FREE))
        return bac_fail(err, BAC_EINPUT,
                        "solver: the iterative solver needs a kernel with a matrix-free "
                        "product; %s has none",
                        s->kernel->name);
    if (!s->cg) {
        s->cg = bac_cg_new(s->cap, s->a, s->mu, err);
        if (!s->cg)
            return BAC_ENOMEM;
        bac_cg_set_blocks(s->cg, s->block);
    }
    bac_status st = bac_cg_set_kernel(s->cg, s->kernel, err);
    if (st)
        return st;
    size_t m = sys->m;
    if (s->x_rows != m || s->x_cols != ncols || s->x_kind != kind)
        memset(s->x, 0, m * (size_t)ncols * sizeof *s->x);
    bac_cg_stats cs;
    st = bac_cg_solve(s->cg, sys->n, sys->pos, sys->nc, ncols, B, s->x, s->tol, 2000, &cs, err);
    if (st) {
        s->x_rows = 0;
        return st;
    }
    s->x_rows = m;
    s->x_cols = ncols;
    s->x_kind = kind;
    *iterations = cs.iterations_max;
    memcpy(B, s->x, m * (size_t)ncols * sizeof *B);
    return BAC_OK;
}

static bac_status factor_solve(bac_solver *s, size_t m, int ncols, double *A, double *B,
                               int *mixed, bac_err *err);

/* Dense: assemble M (lower triangle), Cholesky, solve in place in B. */
static bac_status solve_dense(bac_solver *s, const bac_system *sys, int ncols, double *B,
                              int *mixed, bac_err *err)
{
    size_t m = sys->m;
    bac_status st = grow_mat(s, m, err);
    if (st)
        return st;
    double *A = s->mat;
    const bac_mobility *k = s->kernel;
    if (sys->planar)
        k->assemble_planar(k, sys->n, sys->pos, s->a, s->mu, A, m);
    else
        k->assemble(k, sys->n, sys->pos, s->a, s->mu, A, m);
    if ((st = bac_blas_enter(err)))
        return st;
    st = factor_solve(s, m, ncols, A, B, mixed, err);
    bac_blas_leave();
    return st;
}

/* The factorisation and the solve of solve_dense, inside OpenBLAS. */
static bac_status factor_solve(bac_solver *s, size_t m, int ncols, double *A, double *B,
                               int *mixed, bac_err *err)
{
    const bac_mobility *k = s->kernel;
    if (s->mixed && m >= BAC_MIXED_MIN_UNKNOWNS && (k->flags & BAC_MOB_ALWAYS_SPD)) {
        /* Single-precision Cholesky refined to double (LAPACK dsposv): the
         * factorisation at twice the rate, the solution to double
         * precision; dsposv itself falls back to dpotrf if refinement does
         * not converge. */
        double *X = s->dwork, *work = s->dwork + m * BAC_CON_MAX_COLUMNS;
        lapack_int iter = 0;
        lapack_int info = LAPACKE_dsposv_work(LAPACK_COL_MAJOR, 'L', (lapack_int)m, ncols, A,
                                              (lapack_int)m, B, (lapack_int)m, X,
                                              (lapack_int)m, work, s->swork, &iter);
        if (info > 0)
            return bac_fail(err, BAC_ENUM,
                            "lapack: dsposv failed at column %d of %zu (matrix not positive "
                            "definite)",
                            (int)info, m);
        if (info < 0)
            return bac_fail(err, BAC_ENUM, "lapack: dsposv argument %d invalid", (int)-info);
        memcpy(B, X, m * (size_t)ncols * sizeof *B);
        *mixed = iter >= 0; /* iter < 0: dsposv fell back to double */
        return BAC_OK;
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
    info = LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'L', (lapack_int)m, ncols, A, (lapack_int)m,
                               B, (lapack_int)m);
    if (info != 0)
        return bac_fail(err, BAC_ENUM, "lapack: dpotrs failed (info %d)", (int)info);
    return BAC_OK;
}

/* The linear-algebra step: M X = B for ncols right-hand sides (m x ncols,
 * column-major), X in place of B, by the solver's method. */
static bac_status solve_linear(bac_solver *s, const bac_system *sys, const bac_constraint *kind,
                               int ncols, double *B, int *iterations, int *mixed, bac_err *err)
{
    *iterations = 0;
    *mixed = 0;
    if (s->method == BAC_METHOD_ITERATIVE)
        return solve_iterative(s, sys, kind, ncols, B, iterations, err);
    return solve_dense(s, sys, ncols, B, mixed, err);
}

void bac_blobs_rod_forces(const bac_blobs *body, const double *lambda, double *F, double *T)
{
    for (size_t k = 0; k < body->nrods; k++) {
        const double *c = body->rod_centre + 3 * k;
        double f[3] = {0.0, 0.0, 0.0}, t[3] = {0.0, 0.0, 0.0};
        for (size_t b = body->rod_first[k]; b < body->rod_first[k + 1]; b++) {
            const double *l = lambda + 3 * b, *p = body->pos + 3 * b;
            double r[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
            for (int i = 0; i < 3; i++)
                f[i] += l[i];
            t[0] += r[1] * l[2] - r[2] * l[1];
            t[1] += r[2] * l[0] - r[0] * l[2];
            t[2] += r[0] * l[1] - r[1] * l[0];
        }
        memcpy(F + 3 * k, f, sizeof f);
        memcpy(T + 3 * k, t, sizeof t);
    }
}

/* Sizes and the rod partition; the per-rod buffers, grown once. */
static bac_status check_body(bac_solver *s, const bac_blobs *body, bac_err *err)
{
    if (body->n == 0 || body->n > s->cap)
        return bac_fail(err, BAC_EINPUT, "solver: %zu blobs, capacity %zu", body->n, s->cap);
    if (body->nrods == 0)
        return BAC_OK;
    if (!body->rod_first || !body->rod_centre)
        return bac_fail(err, BAC_EINPUT, "solver: %zu rods need rod_first and rod_centre",
                        body->nrods);
    if (body->rod_first[0] != 0 || body->rod_first[body->nrods] != body->n)
        return bac_fail(err, BAC_EINPUT,
                        "solver: rods must cover blobs 0 .. %zu (rod_first[0] = %zu, "
                        "rod_first[%zu] = %zu)",
                        body->n - 1, body->rod_first[0], body->nrods,
                        body->rod_first[body->nrods]);
    for (size_t k = 0; k < body->nrods; k++)
        if (body->rod_first[k + 1] <= body->rod_first[k])
            return bac_fail(err, BAC_EINPUT, "solver: rod %zu has no blobs (first %zu, next %zu)",
                            k, body->rod_first[k], body->rod_first[k + 1]);
    if (body->nrods > s->rods_cap) {
        double *f = realloc(s->rod_force, 3 * body->nrods * sizeof *f);
        if (f)
            s->rod_force = f;
        double *t = f ? realloc(s->rod_torque, 3 * body->nrods * sizeof *t) : NULL;
        if (!t)
            return bac_fail(err, BAC_ENOMEM, "solver: out of memory for %zu rods", body->nrods);
        s->rod_torque = t;
        s->rods_cap = body->nrods;
    }
    return BAC_OK;
}

/* What every kind reports: power, total force and torque, rods. */
static bac_status report(bac_solver *s, const bac_blobs *body, bac_solution *out, bac_err *err)
{
    const double *lam = s->forces;
    double power = 0.0;
    for (size_t b = 0; b < body->n; b++) {
        const double *l = lam + 3 * b, *r = body->pos + 3 * b;
        for (int c = 0; c < 3; c++) {
            power += l[c] * body->w[3 * b + (size_t)c];
            out->force[c] += l[c];
        }
        out->torque[0] += r[1] * l[2] - r[2] * l[1];
        out->torque[1] += r[2] * l[0] - r[0] * l[2];
        out->torque[2] += r[0] * l[1] - r[1] * l[0];
    }
    out->rigid.power = power;
    out->lambda = lam;
    out->nrods = body->nrods;
    if (body->nrods > 0) {
        bac_blobs_rod_forces(body, lam, s->rod_force, s->rod_torque);
        out->rod_force = s->rod_force;
        out->rod_torque = s->rod_torque;
    }
    const bac_rigid *r = &out->rigid;
    int finite = isfinite(power);
    for (int i = 0; i < 3; i++)
        finite = finite && isfinite(r->U[i]) && isfinite(r->Omega[i]) && isfinite(r->U1[i]) &&
                 isfinite(out->force[i]) && isfinite(out->torque[i]);
    if (!finite)
        return bac_fail(err, BAC_ENUM, "solver: non-finite rigid velocity or power (%zu blobs)",
                        body->n);
    return BAC_OK;
}

bac_status bac_solver_solve_with(bac_solver *self, const bac_constraint *kind,
                                 const bac_blobs *body, bac_solution *out, bac_err *err)
{
    if (!kind)
        kind = bac_constraint_default();
    bac_status st = check_body(self, body, err);
    if (st)
        return st;
    static const int comps_planar[2] = {0, 2}, comps_3d[3] = {0, 1, 2};
    int planar = self->path == BAC_PATH_AUTO && (self->kernel->flags & BAC_MOB_KEEPS_PLANE_Y0) &&
                 is_planar(body->n, body->pos, body->w);
    bac_system sys = {.n = body->n, .pos = body->pos, .w = body->w, .planar = planar,
                      .nc = planar ? 2 : 3, .comps = planar ? comps_planar : comps_3d};
    sys.m = (size_t)sys.nc * sys.n;
    int ncols = kind->columns(kind, &sys);
    if (ncols < 1 || ncols > BAC_CON_MAX_COLUMNS)
        return bac_fail(err, BAC_EINPUT, "solver: constraint %s asks for %d right-hand sides "
                                         "(1 to %d)",
                        kind->name, ncols, BAC_CON_MAX_COLUMNS);
    if ((st = grow_rhs(self, sys.m, err)))
        return st;
    double *B = self->rhs;
    kind->rhs(kind, &sys, B);
    int iterations, mixed;
    if ((st = solve_linear(self, &sys, kind, ncols, B, &iterations, &mixed, err)))
        return st;
    memset(out, 0, sizeof *out);
    if ((st = kind->finish(kind, &sys, B, self->forces, &out->rigid, err)))
        return st;
    out->rigid.planar = planar;
    out->rigid.iterations = iterations;
    out->rigid.mixed = mixed;
    return report(self, body, out, err);
}

bac_status bac_solver_solve(bac_solver *self, size_t n, const double *pos,
                            const double *w, bac_rigid *out, bac_err *err)
{
    bac_blobs body = {.n = n, .pos = pos, .w = w};
    bac_solution sol;
    bac_status st = bac_solver_solve_with(self, bac_constraint_default(), &body, &sol, err);
    if (st == BAC_OK)
        *out = sol.rigid;
    return st;
}

