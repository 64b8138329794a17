/*
 * stability.c: the four stability studies of stability.h.
 *
 * (a) reuses bac_period_compute once, at K_ref samples, and integrates
 * subsampled copies of its body-frame series both ways; (b), (c) assemble
 * small dense matrices (3n x 3n for a line of n blobs) and ask LAPACKE about
 * them (the RPY of the registry's default and the Stokeslet, its kernel
 * without BAC_MOB_ALWAYS_SPD: mobility.h); (d) runs src/core/cg.c twice on
 * the same colony shape. Nothing here
 * prints; all memory is freed before returning.
 */
#include "study/stability.h"

#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/bac_clock.h"
#include "core/blas_guard.h"
#include "core/cg.h"
#include "core/mobility.h"
#include "model/body.h"
#include "model/frame.h"
#include "period/period.h"

/* ---- (a) --------------------------------------------------------------- */

bac_status bac_stability_integrate(bac_step_method method, int K, int stride,
                                   const double *Ux, const double *Uz, const double *Omega,
                                   bac_stability_swim *out, bac_err *err)
{
    if (K < 2 || stride < 1)
        return bac_fail(err, BAC_EINPUT, "stability: need K >= 2 and stride >= 1, got %d, %d",
                        K, stride);
    const double T = 1.0, dt = T / K;
    double ez[2], D[2] = {0.0, 0.0};
    double *om = calloc(2 * (size_t)K, sizeof *om);
    if (!om)
        return bac_fail(err, BAC_ENOMEM, "stability: out of memory for %d samples", K);
    double *th = om + K;
    for (int k = 0; k < K; k++)
        om[k] = Omega[(size_t)k * stride];
    if (method == BAC_STEP_EULER) {
        th[0] = 0.0;
        for (int k = 1; k < K; k++)
            th[k] = th[k - 1] + om[k - 1] * dt;
    } else {
        bac_spectral_integrate(K, T, om, th);
    }
    for (int k = 0; k < K; k++) {
        double u = Ux[(size_t)k * stride], w = Uz[(size_t)k * stride];
        double c = cos(th[k]), sn = sin(th[k]);
        /* the mean velocity (rectangle rule for Euler, trapezoidal for the
         * spectral path: the same sum) times the period */
        D[0] += (c * u + sn * w) * dt;
        D[1] += (-sn * u + c * w) * dt;
    }
    bac_mean_frame(K, th, 0.0, ez);
    free(om);
    out->D[0] = D[0];
    out->D[1] = D[1];
    out->U_swim = (D[0] * ez[0] + D[1] * ez[1]) / T;
    return BAC_OK;
}

bac_status bac_stability_euler_study(const bac_scene *scene, int K_min, int K_max, int K_ref,
                                     int threads, bac_stability_euler *out, bac_err *err)
{
    memset(out, 0, sizeof *out);
    double t0 = bac_clock_seconds();
    if (K_min < 2 || K_max < K_min || K_ref < 2 * K_max)
        return bac_fail(err, BAC_EINPUT,
                        "stability: need 2 <= K_min <= K_max <= K_ref / 2, got %d, %d, %d",
                        K_min, K_max, K_ref);
    int nK = 0;
    for (int K = K_min; K <= K_max; K *= 2) {
        if (nK == BAC_STABILITY_MAXK)
            return bac_fail(err, BAC_EINPUT, "stability: more than %d values of K from %d to %d",
                            BAC_STABILITY_MAXK, K_min, K_max);
        if (K_ref % K)
            return bac_fail(err, BAC_EINPUT, "stability: K_ref %d is not a multiple of K %d",
                            K_ref, K);
        out->K[nK++] = K;
    }
    if (out->K[nK - 1] != K_max)
        return bac_fail(err, BAC_EINPUT, "stability: K_max %d is not K_min %d times a power of 2",
                        K_max, K_min);
    if (K_ref % (2 * K_max))
        return bac_fail(err, BAC_EINPUT, "stability: K_ref %d is not a multiple of 2 K_max = %d",
                        K_ref, 2 * K_max);
    out->nK = nK;

    bac_scene sc = *scene;
    sc.samples = K_ref;
    bac_period_opts o;
    bac_period_opts_default(&o);
    o.threads = threads;
    bac_period p;
    bac_status st = bac_period_compute(&sc, &o, &p, err);
    if (st)
        return st;
    bac_stability_swim ref, half;
    st = bac_stability_integrate(BAC_STEP_SPECTRAL, K_ref, 1, p.Ux, p.Uz, p.Omega, &ref, err);
    if (!st)
        st = bac_stability_integrate(BAC_STEP_SPECTRAL, K_ref / 2, 2, p.Ux, p.Uz, p.Omega, &half,
                                     err);
    double Dn = hypot(ref.D[0], ref.D[1]);
    for (int i = 0; i < nK && !st; i++) {
        int stride = K_ref / out->K[i];
        bac_stability_swim e, q;
        st = bac_stability_integrate(BAC_STEP_EULER, out->K[i], stride, p.Ux, p.Uz, p.Omega, &e,
                                     err);
        if (!st)
            st = bac_stability_integrate(BAC_STEP_SPECTRAL, out->K[i], stride, p.Ux, p.Uz,
                                         p.Omega, &q, err);
        if (st)
            break;
        out->U_euler[i] = e.U_swim;
        out->U_spec[i] = q.U_swim;
        out->err_U_euler[i] = fabs(e.U_swim - ref.U_swim) / fabs(ref.U_swim);
        out->err_U_spec[i] = fabs(q.U_swim - ref.U_swim) / fabs(ref.U_swim);
        out->err_D_euler[i] = hypot(e.D[0] - ref.D[0], e.D[1] - ref.D[1]) / Dn;
        out->err_D_spec[i] = hypot(q.D[0] - ref.D[0], q.D[1] - ref.D[1]) / Dn;
    }
    if (!st) {
        out->K_ref = K_ref;
        out->U_ref = ref.U_swim;
        out->D_ref[0] = ref.D[0];
        out->D_ref[1] = ref.D[1];
        out->ref_change = fabs(half.U_swim - ref.U_swim) / fabs(ref.U_swim);
        out->Omega0 = p.Omega[0];
        out->blobs = p.blobs;
        out->solves = p.solves;
    }
    bac_period_free(&p);
    out->wall_seconds = bac_clock_seconds() - t0;
    return st;
}

/* ---- (b), (c) ---------------------------------------------------------- */

static void line_positions(int n, double s, double *pos)
{
    for (int i = 0; i < n; i++) {
        pos[3 * i] = (i - 0.5 * (n - 1)) * s;
        pos[3 * i + 1] = 0.0;
        pos[3 * i + 2] = 0.0;
    }
}

/* Eigenvalues (ascending, into ev) of the lower triangle A, m x m; W is
 * overwritten. */
static bac_status eigenvalues(int m, const double *A, double *W, double *ev, bac_err *err)
{
    memcpy(W, A, (size_t)m * m * sizeof *W);
    lapack_int info = LAPACKE_dsyev(LAPACK_COL_MAJOR, 'N', 'L', m, W, m, ev);
    if (info)
        return bac_fail(err, BAC_ENUM, "lapack: dsyev failed (info %d) on the %d x %d mobility",
                        (int)info, m, m);
    return BAC_OK;
}

static bac_status check_line(int nblobs, double a, double s, bac_err *err)
{
    if (nblobs < 2 || nblobs > 2000 || !(a > 0.0) || !(s > 0.0) || !isfinite(a) ||
        !isfinite(s))
        return bac_fail(err, BAC_EINPUT,
                        "stability: a line needs 2..2000 blobs and a, s > 0, got %d, %g, %g",
                        nblobs, a, s);
    return BAC_OK;
}

bac_status bac_stability_line_point(int nblobs, double a, double s, bac_stability_line *out,
                                    bac_err *err)
{
    memset(out, 0, sizeof *out);
    bac_status st = check_line(nblobs, a, s, err);
    if (st)
        return st;
    /* the model's kernel and the registry's kernel that is not always
     * positive definite (the Stokeslet), found by their flags */
    const bac_mobility *rpy = bac_mobility_default(), *sk = bac_mobility_not_spd();
    if (!sk)
        return bac_fail(err, BAC_EINPUT,
                        "stability: no registered kernel lacks BAC_MOB_ALWAYS_SPD "
                        "(src/core/mobility.c)");
    const int m = 3 * nblobs;
    const size_t mm = (size_t)m * m;
    double *A = malloc((2 * mm + 6 * (size_t)m) * sizeof *A);
    if (!A)
        return bac_fail(err, BAC_ENOMEM, "stability: out of memory for %d blobs", nblobs);
    if ((st = bac_blas_enter(err))) {
        free(A);
        return st;
    }
    double *W = A + mm, *ev = W + mm, *x = ev + m, *b = x + m, *pos = b + m; /* pos: 3n = m */
    out->nblobs = nblobs;
    out->s_over_a = s / a;
    line_positions(nblobs, s, pos);

    /* RPY: spectrum, condition, forward error. */
    rpy->assemble(rpy, (size_t)nblobs, pos, a, 1.0, A, (size_t)m);
    if ((st = eigenvalues(m, A, W, ev, err)))
        goto done;
    out->lmin_rpy = ev[0];
    out->lmax_rpy = ev[m - 1];
    out->cond2_rpy = ev[0] > 0.0 ? ev[m - 1] / ev[0] : INFINITY;
    /* A known x with components of every sign and size (fixed LCG). */
    unsigned long long r = 12345u;
    for (int i = 0; i < m; i++) {
        r = r * 6364136223846793005ull + 1442695040888963407ull;
        x[i] = (double)(r >> 11) / 9007199254740992.0 * 2.0 - 1.0;
    }
    cblas_dsymv(CblasColMajor, CblasLower, m, 1.0, A, m, x, 1, 0.0, b, 1);
    memcpy(W, A, mm * sizeof *W);
    double anorm = LAPACKE_dlansy(LAPACK_COL_MAJOR, '1', 'L', m, W, m);
    lapack_int info = LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', m, W, m);
    out->potrf_rpy = (int)info;
    out->cond1_rpy = INFINITY;
    out->fwd_err_rpy = INFINITY;
    if (info == 0) {
        double rcond = 0.0;
        if (!LAPACKE_dpocon(LAPACK_COL_MAJOR, 'L', m, W, m, anorm, &rcond) && rcond > 0.0)
            out->cond1_rpy = 1.0 / rcond;
        if (!LAPACKE_dpotrs(LAPACK_COL_MAJOR, 'L', m, 1, W, m, b, m)) {
            double e = 0.0, xn = 0.0;
            for (int i = 0; i < m; i++) {
                e = fmax(e, fabs(b[i] - x[i]));
                xn = fmax(xn, fabs(x[i]));
            }
            out->fwd_err_rpy = e / xn;
        }
    }

    /* Stokeslet: spectrum and whether Cholesky goes through. */
    sk->assemble(sk, (size_t)nblobs, pos, a, 1.0, A, (size_t)m);
    if ((st = eigenvalues(m, A, W, ev, err)))
        goto done;
    out->lmin_stokeslet = ev[0];
    memcpy(W, A, mm * sizeof *W);
    out->potrf_stokeslet = (int)LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', m, W, m);
done:
    bac_blas_leave();
    free(A);
    return st;
}

static bac_status stokeslet_lmin(int nblobs, double a, double s, double *lmin, bac_err *err)
{
    bac_stability_line l;
    bac_status st = bac_stability_line_point(nblobs, a, s, &l, err);
    *lmin = l.lmin_stokeslet;
    return st;
}

bac_status bac_stability_stokeslet_zero(int nblobs, double a, double s_lo, double s_hi,
                                        double *s_zero, bac_err *err)
{
    bac_status st = check_line(nblobs, a, s_lo, err);
    if (st)
        return st;
    double flo, fhi;
    if ((st = stokeslet_lmin(nblobs, a, s_lo, &flo, err)) ||
        (st = stokeslet_lmin(nblobs, a, s_hi, &fhi, err)))
        return st;
    if (!(flo < 0.0 && fhi > 0.0))
        return bac_fail(err, BAC_EINPUT,
                        "stability: Stokeslet lambda_min must be < 0 at s = %g (got %g) and > 0 "
                        "at s = %g (got %g)",
                        s_lo, flo, s_hi, fhi);
    while (s_hi - s_lo > 1e-10 * a) {
        double mid = 0.5 * (s_lo + s_hi), f;
        if ((st = stokeslet_lmin(nblobs, a, mid, &f, err)))
            return st;
        if (f < 0.0)
            s_lo = mid;
        else
            s_hi = mid;
    }
    *s_zero = 0.5 * (s_lo + s_hi);
    return BAC_OK;
}

/* ---- (d) --------------------------------------------------------------- */

/* One solve from X = 0. Non-convergence within maxit is a result. */
static bac_status cg_once(bac_cg *cg, int block, size_t n, const double *pos, const double *B,
                          double *X, double tol, int maxit, bac_cg_stats *stats, double *sec,
                          bac_err *err)
{
    bac_cg_set_blocks(cg, block);
    memset(X, 0, 2 * n * 4 * sizeof *X);
    double t0 = bac_clock_seconds();
    bac_status st = bac_cg_solve(cg, n, pos, 2, 4, B, X, tol, maxit, stats, err);
    *sec = bac_clock_seconds() - t0;
    if (st == BAC_ENUM && stats->iterations_max >= maxit && isfinite(stats->residual_max))
        st = BAC_OK; /* no convergence: stats->converged says so */
    return st;
}

bac_status bac_stability_cg_point(int nrods, double t, double tol, int maxit,
                                  bac_stability_cg *out, bac_err *err)
{
    memset(out, 0, sizeof *out);
    if (!(tol > 0.0) || maxit < 1)
        return bac_fail(err, BAC_EINPUT, "stability: need tol > 0 and maxit >= 1, got %g, %d",
                        tol, maxit);
    bac_scene sc;
    bac_scene_defaults(&sc);
    sc.nrods = nrods;
    bac_body col;
    bac_status st = bac_body_init(&col, &sc, err);
    if (st)
        return st;
    const size_t n = (size_t)bac_body_blobs(&col), m = 2 * n;
    double *pos = malloc((6 * n + 3 * 4 * m) * sizeof *pos);
    bac_cg *cg = pos ? bac_cg_new(n, col.layout.blob_radius, 1.0, err) : NULL;
    if (!pos || !cg) {
        free(pos);
        return pos ? BAC_ENOMEM /* bac_cg_new filled err */
                   : bac_fail(err, BAC_ENOMEM, "stability: out of memory for %zu blobs", n);
    }
    double *w = pos + 3 * n, *B = w + 3 * n, *Xp = B + 4 * m, *Xq = Xp + 4 * m;
    bac_body_shape(&col, t, pos, w);
    bac_body_free(&col);
    /* The planar free-swimmer right-hand sides: K's columns for U'_x, U'_z,
     * Omega_y (Omega e_y x r = (z, 0, -x)), then w. Column-major m x 4. */
    for (size_t i = 0; i < n; i++) {
        double x = pos[3 * i], z = pos[3 * i + 2];
        B[0 * m + 2 * i] = 1.0;
        B[0 * m + 2 * i + 1] = 0.0;
        B[1 * m + 2 * i] = 0.0;
        B[1 * m + 2 * i + 1] = 1.0;
        B[2 * m + 2 * i] = z;
        B[2 * m + 2 * i + 1] = -x;
        B[3 * m + 2 * i] = w[3 * i];
        B[3 * m + 2 * i + 1] = w[3 * i + 2];
    }
    out->nrods = nrods;
    out->blobs = (int)n;
    out->unknowns = (int)m;
    out->block = col.layout.blobs_per_rod;
    bac_cg_stats sp, sq;
    st = cg_once(cg, 0, n, pos, B, Xp, tol, maxit, &sp, &out->sec_plain, err);
    if (!st)
        st = cg_once(cg, out->block, n, pos, B, Xq, tol, maxit, &sq, &out->sec_prec, err);
    if (!st) {
        out->it_plain = sp.iterations_max;
        out->it_prec = sq.iterations_max;
        out->total_plain = sp.iterations_total;
        out->total_prec = sq.iterations_total;
        out->res_plain = sp.residual_max;
        out->res_prec = sq.residual_max;
        out->conv_plain = sp.converged;
        out->conv_prec = sq.converged;
        double d = 0.0, xm = 0.0;
        for (size_t i = 0; i < 4 * m; i++) {
            d = fmax(d, fabs(Xp[i] - Xq[i]));
            xm = fmax(xm, fabs(Xq[i]));
        }
        out->rel_diff = xm > 0.0 ? d / xm : d;
    }
    bac_cg_free(cg);
    free(pos);
    return st;
}
