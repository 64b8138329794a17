/*
 * test_wall.c: the blob mobility above a no-slip wall (src/core/wall.h,
 * docs/model.md section 10). Every tolerance is printed with the measured value
 * it was chosen from.
 *
 * - Peers: libMobility's stored reference values (docs/model.md section 10,
 *   a = 1, in units of mu_0 = 1/(6 pi mu a)): the self mobility at z = a,
 *   4.8 a, 9.6 a and the coupling block of two blobs at height a, 3a apart,
 *   to 1e-9 (they are printed to 12 and 10 digits; measured: agree to
 *   the last printed digit, below 5e-11).
 * - Symmetric (pair(i, j) = pair(j, i)^T, 1e-15 mu_0; measured 2e-16) and
 *   positive definite (dpotrf) for random sets at heights 1e-3 a .. 6 a,
 *   overlapping the wall and each other; not for two blobs at one (x, y)
 *   below a (they share an effective position: the reason for no
 *   BAC_MOB_ALWAYS_SPD). The dense 3D assembly equals the pair blocks, the
 *   planar one the (x, z) rows and columns of the 3D one (xy, zy entries
 *   exactly 0), and the matrix-free product the dense matrix times vectors
 *   (1e-13 relative, as tests/test_mobility.c).
 * - Far from the wall it is free-space RPY: the self correction is
 *   9/(16 H) mu_0 parallel and 9/(8 H) normal, to 1/H^2; the whole matrix
 *   of a cloud of blobs lifted to height H differs from RPY's by
 *   (9/8) mu_0 a/H at most (measured 1.093/H at H = 10 a, 1.122/H at 100 a,
 *   1.125/H beyond).
 * - The tracer velocity vanishes on z = 0 to round-off, and far from a
 *   blob equals that blob's column of the blob mobility with the target at
 *   the tracer, the difference being the target's finite-radius terms:
 *   (a/d)^2 relative going away from the wall, a^2/(h d) relative along
 *   it at fixed heights (h the source height).
 * - The flux of u_x through a half-plane x = X (all y, z > 0) of one blob
 *   with force f is f_x z / (pi mu) (Blake 1971), also for a damped blob
 *   below z = a, to 1e-7 (a mapped trapezoid rule; measured 7e-9, and
 *   3e-8 with other truncations).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "test_util.h"
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/mobility.h"
#include "core/rpy.h"
#include "core/wall.h"

static const double PI = 3.14159265358979323846;
static const bac_mobility *const K = &bac_mobility_wall;

static double urand(unsigned *state)
{
    *state = *state * 1103515245u + 12345u;
    return ((*state >> 8) & 0xffffff) / (double)0x1000000;
}

/* n blobs in a box of side `box` in x, y, heights zlo .. zlo + zrange. */
static void random_blobs(size_t n, double box, double zlo, double zrange, int planar,
                         unsigned seed, double *pos)
{
    for (size_t i = 0; i < n; i++) {
        pos[3 * i] = box * urand(&seed);
        pos[3 * i + 1] = planar ? 0.0 : box * urand(&seed);
        pos[3 * i + 2] = zlo + zrange * urand(&seed);
    }
}

static void test_flags(void **state)
{
    (void)state;
    assert_string_equal(K->name, "wall");
    assert_true(K->flags & BAC_MOB_KEEPS_PLANE_Y0);
    assert_true(K->flags & BAC_MOB_MATRIX_FREE);
    assert_false(K->flags & BAC_MOB_TRANSLATION_INVARIANT);
    assert_false(K->flags & BAC_MOB_ALWAYS_SPD);
    assert_non_null(K->pair);
    assert_non_null(K->assemble);
    assert_non_null(K->assemble_planar);
    assert_non_null(K->apply);
    assert_non_null(K->velocity);
}

static void test_peer_values(void **state)
{
    (void)state;
    const double a = 1.0, mu = 1.0, mu0 = 1.0 / (6.0 * PI * mu * a), tol = 1e-9;
    static const double z[3] = {1.0, 4.8, 9.6};
    static const double want[3][2] = {
        {0.5, 0.25}, {0.883918252011, 0.770097065364}, {0.941546768563, 0.883376107294}};
    double worst = 0.0, m[9];
    for (int t = 0; t < 3; t++) {
        double r[3] = {0.7, -1.3, z[t] * a};
        K->pair(K, r, r, a, mu, m);
        print_message("self at z = %.1f a: M_xx %.12f M_yy %.12f M_zz %.12f (mu_0)\n", z[t],
                      m[0] / mu0, m[4] / mu0, m[8] / mu0);
        ASSERT_ABS(m[0] / mu0, want[t][0], tol);
        ASSERT_ABS(m[4] / mu0, want[t][0], tol);
        ASSERT_ABS(m[8] / mu0, want[t][1], tol);
        worst = fmax(worst, fmax(fabs(m[0] / mu0 - want[t][0]), fabs(m[8] / mu0 - want[t][1])));
        for (int c = 0; c < 9; c++)
            if (c % 4 != 0)
                assert_true(m[c] == 0.0);
    }
    static const double m12[9] = {0.1354905816, 0.0, -0.0347549456, 0.0, 0.0272416068,
                                  0.0, 0.0347549456, 0.0, -0.0138544898};
    const double r1[3] = {1.5 * a, 0.0, a}, r2[3] = {-1.5 * a, 0.0, a};
    K->pair(K, r1, r2, a, mu, m);
    for (int c = 0; c < 9; c++) {
        ASSERT_ABS(m[c] / mu0, m12[c], tol);
        worst = fmax(worst, fabs(m[c] / mu0 - m12[c]));
    }
    print_message("M_12 (mu_0): [%.10f %.10f %.10f; %.10f %.10f %.10f; %.10f %.10f %.10f]\n",
                  m[0] / mu0, m[1] / mu0, m[2] / mu0, m[3] / mu0, m[4] / mu0, m[5] / mu0,
                  m[6] / mu0, m[7] / mu0, m[8] / mu0);
    print_message("peer values: worst difference %.2e mu_0 (tolerance %.0e)\n", worst, tol);
}

static void test_symmetric(void **state)
{
    (void)state;
    const double a = 0.4, mu = 1.3, mu0 = 1.0 / (6.0 * PI * mu * a), tol = 1e-15 * mu0;
    unsigned seed = 3;
    double worst = 0.0;
    for (int t = 0; t < 2000; t++) {
        double ri[3], rj[3], m[9], mt[9];
        for (int c = 0; c < 3; c++) {
            ri[c] = 3.0 * urand(&seed);
            rj[c] = 3.0 * urand(&seed);
        }
        if (t % 4 == 0) /* both below a at nearby (x, y) */
            ri[2] = a * urand(&seed), rj[2] = a * urand(&seed);
        K->pair(K, ri, rj, a, mu, m);
        K->pair(K, rj, ri, a, mu, mt);
        for (int p = 0; p < 3; p++)
            for (int q = 0; q < 3; q++) {
                worst = fmax(worst, fabs(m[3 * p + q] - mt[3 * q + p]));
                ASSERT_ABS(m[3 * p + q], mt[3 * q + p], tol);
            }
    }
    print_message("pair(i, j) - pair(j, i)^T: worst %.2e mu_0 over 2000 pairs (tol 1e-15)\n",
                  worst / mu0);
}

/* The lower triangle's dpotrf status, and its smallest and largest
 * eigenvalues relative to mu_0 (when lmin is given). */
static int factorise(size_t n, const double *pos, double a, double *lmin, double *lmax)
{
    size_t m = 3 * n;
    double *A = calloc(m * m, sizeof *A), *w = malloc(m * sizeof *w);
    K->assemble(K, n, pos, a, 1.0, A, m);
    double *B = malloc(m * m * sizeof *B);
    memcpy(B, A, m * m * sizeof *B);
    int info = (int)LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', (lapack_int)m, A, (lapack_int)m);
    if (lmin) {
        LAPACKE_dsyev(LAPACK_COL_MAJOR, 'N', 'L', (lapack_int)m, B, (lapack_int)m, w);
        double mu0 = 1.0 / (6.0 * PI * a);
        *lmin = w[0] / mu0;
        *lmax = w[m - 1] / mu0;
    }
    free(A);
    free(B);
    free(w);
    return info;
}

static void test_positive_definite(void **state)
{
    (void)state;
    enum { NMAX = 60 };
    double pos[3 * NMAX];
    unsigned seed = 101;
    /* (box side, lowest height, height range), radius 1: from a dense clump
     * touching the wall to a loose cloud several a up */
    static const double sets[][3] = {{0.5, 1e-3, 0.5}, {1.0, 1e-3, 1.0}, {2.0, 1e-3, 2.0},
                                     {3.0, 1e-3, 6.0}, {3.0, 1.0, 2.0},  {0.5, 1.0, 0.5},
                                     {6.0, 1e-3, 0.99}, {10.0, 0.5, 5.0}};
    int cases = 0;
    double worst = INFINITY;
    for (size_t s = 0; s < sizeof sets / sizeof sets[0]; s++)
        for (int rep = 0; rep < 8; rep++) {
            size_t n = 5 + (size_t)(urand(&seed) * (NMAX - 5));
            random_blobs(n, sets[s][0], sets[s][1], sets[s][2], 0, seed + (unsigned)rep, pos);
            double lmin, lmax;
            int info = factorise(n, pos, 1.0, &lmin, &lmax);
            if (info != 0 || !(lmin > 0.0)) {
                print_error("set %zu rep %d (%zu blobs): dpotrf %d, lambda_min %g\n", s, rep, n,
                            info, lmin);
                fail();
            }
            worst = fmin(worst, lmin / lmax);
            cases++;
        }
    print_message("positive definite: %d random sets (5..60 blobs, heights 1e-3 a .. 7 a, "
                  "overlapping), dpotrf succeeded; smallest lambda_min/lambda_max %.2e\n",
                  cases, worst);
    /* Why no BAC_MOB_ALWAYS_SPD: two blobs at one (x, y), both below a,
     * share the effective position (x, y, a): M is singular. */
    const double two[6] = {0.3, 0.2, 0.3, 0.3, 0.2, 0.6};
    double lmin, lmax;
    factorise(2, two, 1.0, &lmin, &lmax);
    print_message("two blobs at one (x, y), heights 0.3 a and 0.6 a: lambda_min/lambda_max "
                  "%.2e (singular: tol 1e-14)\n",
                  lmin / lmax);
    assert_true(fabs(lmin / lmax) <= 1e-14);
}

static void test_assembly_equals_pairs(void **state)
{
    (void)state;
    const double a = 0.5, mu = 0.8, mu0 = 1.0 / (6.0 * PI * mu * a), tol = 1e-15 * mu0;
    enum { N = 40, M = 3 * N };
    double pos[3 * N], m[9], worst = 0.0;
    random_blobs(N, 3.0, 1e-3, 3.0, 0, 17u, pos);
    double *A = malloc(M * M * sizeof *A);
    for (size_t i = 0; i < M * M; i++)
        A[i] = NAN; /* the upper triangle stays unwritten */
    K->assemble(K, N, pos, a, mu, A, M);
    for (size_t i = 0; i < N; i++)
        for (size_t j = 0; j <= i; j++) {
            K->pair(K, pos + 3 * i, pos + 3 * j, a, mu, m);
            for (int p = 0; p < 3; p++)
                for (int q = 0; q < 3; q++) {
                    size_t row = 3 * i + (size_t)p, col = 3 * j + (size_t)q;
                    if (row < col) {
                        assert_true(isnan(A[row + col * M]));
                        continue;
                    }
                    worst = fmax(worst, fabs(A[row + col * M] - m[3 * p + q]));
                    ASSERT_ABS(A[row + col * M], m[3 * p + q], tol);
                }
        }
    print_message("assembly - pair blocks: worst %.2e mu_0 (tol 1e-15)\n", worst / mu0);
    free(A);
}

static void test_planar_equals_3d_rows(void **state)
{
    (void)state;
    const double a = 0.45, mu = 1.0, mu0 = 1.0 / (6.0 * PI * mu * a), tol = 1e-15 * mu0;
    enum { N = 40, M3 = 3 * N, M2 = 2 * N };
    double pos[3 * N], worst = 0.0;
    random_blobs(N, 5.0, 1e-3, 3.0, 1, 29u, pos);
    double *A3 = calloc(M3 * M3, sizeof *A3), *A2 = calloc(M2 * M2, sizeof *A2);
    static const int comp[2] = {0, 2};
    K->assemble(K, N, pos, a, mu, A3, M3);
    K->assemble_planar(K, N, pos, a, mu, A2, M2);
    for (size_t i = 0; i < N; i++)
        for (size_t j = 0; j <= i; j++) {
            for (int p = 0; p < 3; p++) /* y decouples exactly */
                for (int q = 0; q < 3; q++)
                    if ((p == 1) != (q == 1) && 3 * i + (size_t)p >= 3 * j + (size_t)q)
                        assert_true(A3[3 * i + (size_t)p + (3 * j + (size_t)q) * M3] == 0.0);
            for (int p = 0; p < 2; p++)
                for (int q = 0; q < 2; q++) {
                    size_t r2 = 2 * i + (size_t)p, c2 = 2 * j + (size_t)q;
                    size_t r3 = 3 * i + (size_t)comp[p], c3 = 3 * j + (size_t)comp[q];
                    if (r2 < c2)
                        continue;
                    worst = fmax(worst, fabs(A2[r2 + c2 * M2] - A3[r3 + c3 * M3]));
                    ASSERT_ABS(A2[r2 + c2 * M2], A3[r3 + c3 * M3], tol);
                }
        }
    print_message("planar - (x, z) of 3D: worst %.2e mu_0 (tol 1e-15); xy, zy entries 0\n",
                  worst / mu0);
    free(A3);
    free(A2);
}

static void sym_lower_times(size_t m, const double *A, const double *x, double *y)
{
    for (size_t i = 0; i < m; i++) {
        double s = 0.0;
        for (size_t j = 0; j < m; j++)
            s += (i >= j ? A[i + j * m] : A[j + i * m]) * x[j];
        y[i] = s;
    }
}

static void test_apply_equals_dense(void **state)
{
    (void)state;
    const double a = 0.5, mu = 1.1, tol = 1e-13;
    enum { N = 300, NCOL = 3, LD = 5 }; /* N >= 256: the parallel product */
    double *pos = malloc(3 * N * sizeof *pos), *A = malloc(9 * N * N * sizeof *A),
           *P = malloc(3 * N * LD * sizeof *P), *Q = malloc(3 * N * LD * sizeof *Q),
           *x = malloc(3 * N * sizeof *x), *y = malloc(3 * N * sizeof *y);
    unsigned seed = 5;
    double worst = 0.0;
    for (int ncomp = 2; ncomp <= 3; ncomp++) {
        size_t m = (size_t)ncomp * N;
        random_blobs(N, 12.0, 1e-3, 4.0, ncomp == 2, 41u + (unsigned)ncomp, pos);
        if (ncomp == 2)
            K->assemble_planar(K, N, pos, a, mu, A, m);
        else
            K->assemble(K, N, pos, a, mu, A, m);
        for (size_t i = 0; i < m * LD; i++)
            P[i] = 2.0 * urand(&seed) - 1.0;
        for (size_t i = 0; i < m * LD; i++)
            Q[i] = 7.0; /* columns NCOL.. must be left alone */
        K->apply(K, N, pos, a, mu, ncomp, NCOL, P, Q, LD);
        for (int c = 0; c < NCOL; c++) {
            for (size_t i = 0; i < m; i++)
                x[i] = P[i * LD + (size_t)c];
            sym_lower_times(m, A, x, y);
            double err = 0.0, scale = 0.0;
            for (size_t i = 0; i < m; i++) {
                err = fmax(err, fabs(Q[i * LD + (size_t)c] - y[i]));
                scale = fmax(scale, fabs(y[i]));
            }
            worst = fmax(worst, err / scale);
            if (!(err <= tol * scale)) {
                print_error("apply, ncomp %d, column %d: %g > 1e-13 of %g\n", ncomp, c, err,
                            scale);
                fail();
            }
        }
        for (size_t i = 0; i < m; i++)
            for (int c = NCOL; c < LD; c++)
                assert_true(Q[i * LD + (size_t)c] == 7.0);
    }
    print_message("apply - dense product: worst %.2e relative (tol 1e-13), 3D and planar\n",
                  worst);
    free(pos);
    free(A);
    free(P);
    free(Q);
    free(x);
    free(y);
}

static void test_far_from_wall_is_rpy(void **state)
{
    (void)state;
    const double a = 1.0, mu = 1.0, mu0 = 1.0 / (6.0 * PI * mu * a);
    const bac_mobility *rpy = &bac_mobility_rpy;
    /* Self: (1 - M_xx/mu_0) 16H/9 = 1 - 2/(9H^2) + ..., likewise normal. */
    for (double H = 8.0; H <= 8192.0; H *= 4.0) {
        double r[3] = {0.0, 0.0, H * a}, m[9];
        K->pair(K, r, r, a, mu, m);
        double px = (1.0 - m[0] / mu0) * 16.0 * H / 9.0;
        double pz = (1.0 - m[8] / mu0) * 8.0 * H / 9.0;
        print_message("H %6.0f: self correction / (9/(16H)) %.10f, normal / (9/(8H)) %.10f "
                      "(tol 1/H^2 = %.1e)\n",
                      H, px, pz, 1.0 / (H * H));
        ASSERT_ABS(px, 1.0, 1.0 / (H * H)); /* measured 2/(9H^2) */
        ASSERT_ABS(pz, 1.0, 1.0 / (H * H)); /* measured 4/(9H^2) */
    }
    /* The self block is the pair formula with the blob's own image (wall.c):
     * it equals the closed form of wall.h, also below a (z' = a, b = z/a). */
    double worst = 0.0;
    for (double z = 0.05; z < 50.0; z *= 1.7) {
        double r[3] = {0.4, 0.3, z * a}, m[9];
        K->pair(K, r, r, a, mu, m);
        double H = fmax(z, 1.0), b = fmin(z, 1.0);
        double px = b * b * (1.0 - (9.0 / H - 2.0 / pow(H, 3) + 1.0 / pow(H, 5)) / 16.0);
        double pz = b * b * (1.0 - (9.0 / H - 4.0 / pow(H, 3) + 1.0 / pow(H, 5)) / 8.0);
        worst = fmax(worst, fmax(fabs(m[0] / mu0 - px), fabs(m[8] / mu0 - pz)));
        ASSERT_ABS(m[0] / mu0, px, 1e-14);
        ASSERT_ABS(m[4] / mu0, px, 1e-14);
        ASSERT_ABS(m[8] / mu0, pz, 1e-14);
    }
    print_message("self block - closed form of wall.h: worst %.1e mu_0 (tol 1e-14)\n", worst);
    /* A cloud of blobs lifted to height H: max |M_wall - M_rpy| ~ c/H mu_0,
     * c -> 9/8 (the normal self correction is the largest entry). */
    enum { N = 12, M = 3 * N };
    double base[3 * N], pos[3 * N], Aw[M * M], Ar[M * M], prev = 0.0;
    random_blobs(N, 3.0, 0.0, 3.0, 0, 77u, base);
    for (double H = 10.0; H <= 1e5; H *= 10.0) {
        memcpy(pos, base, sizeof pos);
        for (int i = 0; i < N; i++)
            pos[3 * i + 2] += H * a;
        memset(Aw, 0, sizeof Aw);
        memset(Ar, 0, sizeof Ar);
        K->assemble(K, N, pos, a, mu, Aw, M);
        rpy->assemble(rpy, N, pos, a, mu, Ar, M);
        double d = 0.0;
        for (int i = 0; i < M * M; i++)
            d = fmax(d, fabs(Aw[i] - Ar[i]));
        double cH = d / mu0 * H;
        print_message("cloud at height %6.0f a: max |M_wall - M_rpy| = %.3e mu_0, times H/a "
                      "%.6f\n",
                      H, d / mu0, cH);
        /* measured 1.0929 at H = 10 a, 1.1221 at 100 a, 1.1247 at 1000 a */
        assert_true(cH > 1.05 && cH <= 1.125 + 1e-9);
        if (prev > 0.0) /* the rate is 1/H: cH settles, 3% then < 0.1% steps */
            ASSERT_REL(cH, prev, 0.05);
        prev = cH;
    }
}

static void test_tracer_vanishes_on_wall(void **state)
{
    (void)state;
    const double a = 0.8, mu = 1.2;
    enum { NS = 5 };
    /* sources above a, at a, and two overlapping the wall (damped) */
    const double src[3 * NS] = {0.3, 0.1, 2.0, -1.0, 2.0, 3.1, 0.5, -0.7, 0.8,
                                1.1, 0.4, 0.3, -0.2, -0.5, 0.05};
    const double lam[3 * NS] = {0.7, -0.2, 0.5, -0.3, 0.9, 0.4, 1.0, 0.0, 0.0,
                                0.2, -0.6, 0.8, -0.4, 0.3, -1.0};
    double on = 0.0, above = 0.0;
    unsigned seed = 9;
    for (int t = 0; t < 500; t++) {
        double x[3] = {8.0 * urand(&seed) - 4.0, 8.0 * urand(&seed) - 4.0, 0.0}, u[3];
        if (t < 5) /* right under a source */
            x[0] = src[3 * t], x[1] = src[3 * t + 1];
        K->velocity(K, NS, src, lam, a, mu, x, u);
        for (int c = 0; c < 3; c++)
            on = fmax(on, fabs(u[c]));
        x[2] = 0.5 * a;
        K->velocity(K, NS, src, lam, a, mu, x, u);
        for (int c = 0; c < 3; c++)
            above = fmax(above, fabs(u[c]));
    }
    print_message("tracer on z = 0: max |u| %.2e, %.2e of max |u| at z = a/2 (tol 1e-13)\n", on,
                  on / above);
    assert_true(on <= 1e-13 * above);
}

/* max over the 9 entries of |tracer column - pair block| / max |pair|, for
 * the source at rj and the tracer (target blob) at x. */
static double tracer_vs_pair(const double rj[3], const double x[3], double a)
{
    double m[9], err = 0.0, scale = 0.0;
    K->pair(K, x, rj, a, 1.0, m);
    for (int q = 0; q < 3; q++) {
        double lam[3] = {0.0, 0.0, 0.0}, u[3];
        lam[q] = 1.0;
        K->velocity(K, 1, rj, lam, a, 1.0, x, u);
        for (int p = 0; p < 3; p++) {
            err = fmax(err, fabs(u[p] - m[3 * p + q]));
            scale = fmax(scale, fabs(m[3 * p + q]));
        }
    }
    return err / scale;
}

static void test_tracer_far_is_blob_column(void **state)
{
    (void)state;
    const double a = 1.0, rj[3] = {0.2, -0.4, 2.0}, up[3] = {0.48, -0.6, 0.64};
    double prev = 0.0;
    /* away from the wall: relative difference ~ c (a/d)^2 */
    for (double d = 64.0; d <= 4096.0; d *= 4.0) {
        double x[3];
        for (int c = 0; c < 3; c++)
            x[c] = rj[c] + d * up[c];
        double e = tracer_vs_pair(rj, x, a), c2 = e * d * d / (a * a);
        print_message("upward, d = %5.0f a: relative difference %.3e, times (d/a)^2 %.4f\n", d,
                      e, c2);
        assert_true(c2 > 1.0 && c2 < 1.4); /* measured 1.15 .. 1.25 */
        if (prev > 0.0) {
            double order = log(prev / e) / log(4.0);
            print_message("  order %.3f (want 2 +- 0.1)\n", order);
            ASSERT_ABS(order, 2.0, 0.1);
        }
        prev = e;
    }
    /* along the wall at fixed heights: the point-force field is screened to
     * ~h z/d^3 but the target's a^2 term is ~a^2 z/d^4, so the relative
     * difference is ~ a^2/(h d) */
    prev = 0.0;
    for (double d = 256.0; d <= 16384.0; d *= 4.0) {
        double x[3] = {rj[0] + 0.6 * d, rj[1] + 0.8 * d, 3.0 * a};
        double e = tracer_vs_pair(rj, x, a), c1 = e * d / a;
        print_message("along the wall, d = %5.0f a: relative difference %.3e, times d/a %.4f\n",
                      d, e, c1);
        assert_true(c1 > 0.1 && c1 < 0.2); /* measured 0.136 .. 0.139 */
        if (prev > 0.0) {
            double order = log(prev / e) / log(4.0);
            print_message("  order %.3f (want 1 +- 0.05)\n", order);
            ASSERT_ABS(order, 1.0, 0.05);
        }
        prev = e;
    }
}

/* Flux of u_x through x = X, z > 0, all y, by the trapezoid rule in s, t
 * with y = c sinh(s), z = c exp(t), |s|, |t| <= S, step h: the integrand
 * then decays exponentially in s and t (u_x falls off algebraically).
 * Measured: S = 14, 18, 22 give 1.3e-6, 2.5e-8, < 1e-8 (the tail is
 * ~e^-S; beyond 22 round-off in the cancelling far field grows, 2e-5 at
 * S = 30); h = 0.25 and 0.2 agree to 1e-8. */
static double flux_x(const double *src, const double *lam, double a, double mu, double X,
                     double c)
{
    const double h = 0.2, S = 20.0;
    int n = (int)ceil(S / h);
    double q = 0.0;
    for (int i = -n; i <= n; i++) {
        double s = i * h, y = c * sinh(s), wy = c * cosh(s);
        for (int j = -n; j <= n; j++) {
            double z = c * exp(j * h), x[3] = {X, y, z}, u[3];
            K->velocity(K, 1, src, lam, a, mu, x, u);
            q += u[0] * wy * z;
        }
    }
    return q * h * h;
}

static void test_flux_is_blake(void **state)
{
    (void)state;
    const double a = 1.0, mu = 0.7, tol = 1e-7;
    static const double heights[3] = {0.4, 1.0, 2.5}; /* 0.4: damped, b = 0.4 */
    static const double planes[2] = {2.0, 8.0};
    double worst = 0.0;
    for (int t = 0; t < 3; t++) {
        double src[3] = {0.1, -0.3, heights[t] * a}, lam[3] = {1.0, 0.3, -0.7};
        double want = lam[0] * src[2] / (PI * mu);
        for (int p = 0; p < 2; p++) {
            double q = flux_x(src, lam, a, mu, src[0] + planes[p] * a, fmax(src[2], a));
            double e = fabs(q - want) / want;
            print_message("flux, blob at z = %.1f a, plane %.0f a away: %.12f, f_x z/(pi mu) "
                          "%.12f, rel %.1e (tol %.0e)\n",
                          heights[t], planes[p], q, want, e, tol);
            ASSERT_REL(q, want, tol);
            worst = fmax(worst, e);
        }
    }
    print_message("flux: worst relative difference %.1e\n", worst);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_flags),
        cmocka_unit_test(test_peer_values),
        cmocka_unit_test(test_symmetric),
        cmocka_unit_test(test_positive_definite),
        cmocka_unit_test(test_assembly_equals_pairs),
        cmocka_unit_test(test_planar_equals_3d_rows),
        cmocka_unit_test(test_apply_equals_dense),
        cmocka_unit_test(test_far_from_wall_is_rpy),
        cmocka_unit_test(test_tracer_vanishes_on_wall),
        cmocka_unit_test(test_tracer_far_is_blob_column),
        cmocka_unit_test(test_flux_is_blake),
    };
    return cmocka_run_group_tests_name("wall", tests, NULL, NULL);
}
