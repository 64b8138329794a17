/*
 * test_mobility.c: every registered mobility kernel (src/core/mobility.h)
 * against itself and against its flags. Nothing is registered here: the
 * tests iterate the registry, so a new kernel is tested by being added.
 *
 * For every kernel:
 * - the registry finds it by name, its table is complete, and what it
 *   cannot do is a flag (no planar assembly without KEEPS_PLANE_Y0, no
 *   apply without MATRIX_FREE); the --kernel message lists the names;
 * - the pair block is the transpose of the swapped pair (M is symmetric),
 *   and with TRANSLATION_INVARIANT it does not change when both blobs move
 *   by the same vector (1e-14 of the self mobility);
 * - the dense 3D assembly equals the pair blocks entry by entry (1e-14 of
 *   the self mobility) for 30 random blobs, some overlapping;
 * - with KEEPS_PLANE_Y0, for blobs in y = 0 the xy and zy entries of the 3D
 *   matrix are 0 and the planar assembly equals the (x, z) rows and columns
 *   of the 3D one (1e-14 relative to the self mobility: RPY computes them
 *   in different floating-point orders, rpy.c);
 * - with MATRIX_FREE, the matrix-free product equals the dense matrix
 *   times 3 vectors stored interleaved with a leading dimension of 5, 3D
 *   and planar, to 1e-13 relative;
 * - the tracer velocity 1e4 a from a blob equals that blob's column of the
 *   blob mobility (pair block with the tracer as the other blob) to 1e-7
 *   relative (RPY: they differ by a^2/(3 r^2) = 3e-9);
 * - with ALWAYS_SPD the matrix of 60 blobs of radius 1 in a box of side 3
 *   (almost every pair overlapping) and of 40 random blobs factorises
 *   (dpotrf).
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

static const double PI = 3.14159265358979323846;

static double urand(unsigned *state)
{
    *state = *state * 1103515245u + 12345u;
    return ((*state >> 8) & 0xffffff) / (double)0x1000000;
}

static void random_blobs(size_t n, double box, int planar, unsigned seed, double *pos)
{
    for (size_t i = 0; i < 3 * n; i++)
        pos[i] = (planar && i % 3 == 1) ? 0.0 : box * urand(&seed);
}

static void test_registry(void **state)
{
    (void)state;
    size_t n = bac_mobility_count();
    assert_true(n >= 2);
    assert_ptr_equal(bac_mobility_find("rpy"), &bac_mobility_rpy);
    assert_non_null(bac_mobility_find("stokeslet"));
    assert_null(bac_mobility_find("oseen"));
    assert_null(bac_mobility_find(NULL));
    assert_null(bac_mobility_at(n));
    for (size_t i = 0; i < n; i++) {
        const bac_mobility *k = bac_mobility_at(i);
        assert_non_null(k);
        assert_ptr_equal(bac_mobility_find(k->name), k);
        assert_non_null(k->help);
        assert_non_null(k->pair);
        assert_non_null(k->assemble);
        assert_non_null(k->velocity);
        assert_int_equal(k->assemble_planar != NULL, (k->flags & BAC_MOB_KEEPS_PLANE_Y0) != 0);
        assert_int_equal(k->apply != NULL, (k->flags & BAC_MOB_MATRIX_FREE) != 0);
    }
    char buf[128];
    bac_mobility_names(buf, sizeof buf, ", ", " or ");
    assert_string_equal(buf, "rpy, stokeslet or wall");
    bac_mobility_names(buf, 6, "|", "|");
    assert_string_equal(buf, "rpy|s"); /* truncated, terminated */
}

static void test_pair_symmetry_translation(void **state)
{
    (void)state;
    const double a = 0.4, mu = 1.3, self = 1.0 / (6.0 * PI * mu * a);
    unsigned seed = 3;
    for (size_t kk = 0; kk < bac_mobility_count(); kk++) {
        const bac_mobility *k = bac_mobility_at(kk);
        for (int t = 0; t < 50; t++) {
            double ri[3], rj[3], d[3], si[3], sj[3], m[9], mt[9], ms[9];
            for (int c = 0; c < 3; c++) {
                ri[c] = 3.0 * urand(&seed);
                rj[c] = 3.0 * urand(&seed);
                d[c] = 10.0 * urand(&seed) - 5.0;
                si[c] = ri[c] + d[c];
                sj[c] = rj[c] + d[c];
            }
            k->pair(k, ri, rj, a, mu, m);
            k->pair(k, rj, ri, a, mu, mt);
            k->pair(k, si, sj, a, mu, ms);
            for (int p = 0; p < 3; p++)
                for (int q = 0; q < 3; q++) {
                    ASSERT_ABS(m[3 * p + q], mt[3 * q + p], 1e-14 * self);
                    if (k->flags & BAC_MOB_TRANSLATION_INVARIANT)
                        ASSERT_ABS(ms[3 * p + q], m[3 * p + q], 1e-14 * self);
                }
        }
    }
}

static void test_assembly_equals_pairs(void **state)
{
    (void)state;
    const double a = 0.5, mu = 0.8, self = 1.0 / (6.0 * PI * mu * a);
    enum { N = 30, M = 3 * N };
    double pos[3 * N], m[9];
    random_blobs(N, 4.0, 0, 17u, pos);
    double *A = malloc(M * M * sizeof *A);
    for (size_t kk = 0; kk < bac_mobility_count(); kk++) {
        const bac_mobility *k = bac_mobility_at(kk);
        for (size_t i = 0; i < M * M; i++)
            A[i] = NAN; /* the upper triangle stays unwritten */
        k->assemble(k, N, pos, a, mu, A, M);
        for (size_t i = 0; i < N; i++)
            for (size_t j = 0; j <= i; j++) {
                k->pair(k, pos + 3 * i, pos + 3 * j, a, mu, m);
                for (int p = 0; p < 3; p++)
                    for (int q = 0; q < 3; q++) {
                        size_t row = 3 * i + (size_t)p, col = 3 * j + (size_t)q;
                        if (row < col)
                            continue;
                        ASSERT_ABS(A[row + col * M], m[3 * p + q], 1e-14 * self);
                    }
            }
    }
    free(A);
}

static void test_planar_equals_3d_rows(void **state)
{
    (void)state;
    const double a = 0.45, mu = 1.0, self = 1.0 / (6.0 * PI * mu * a);
    enum { N = 40, M3 = 3 * N, M2 = 2 * N };
    double pos[3 * N];
    random_blobs(N, 5.0, 1, 29u, pos);
    double *A3 = calloc(M3 * M3, sizeof *A3), *A2 = calloc(M2 * M2, sizeof *A2);
    static const int comp[2] = {0, 2};
    for (size_t kk = 0; kk < bac_mobility_count(); kk++) {
        const bac_mobility *k = bac_mobility_at(kk);
        if (!(k->flags & BAC_MOB_KEEPS_PLANE_Y0))
            continue;
        k->assemble(k, N, pos, a, mu, A3, M3);
        k->assemble_planar(k, N, pos, a, mu, A2, M2);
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
                        ASSERT_ABS(A2[r2 + c2 * M2], A3[r3 + c3 * M3], 1e-14 * self);
                    }
            }
    }
    free(A3);
    free(A2);
}

/* Dense y = A x from the lower triangle (column-major, ld m). */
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
    const double a = 0.5, mu = 1.1;
    enum { N = 300, NCOL = 3, LD = 5 }; /* N >= 256: the parallel product */
    double *pos = malloc(3 * N * sizeof *pos);
    double *A = malloc(9 * N * N * sizeof *A), *P = malloc(3 * N * LD * sizeof *P),
           *Q = malloc(3 * N * LD * sizeof *Q), *x = malloc(3 * N * sizeof *x),
           *y = malloc(3 * N * sizeof *y);
    unsigned seed = 5;
    for (size_t kk = 0; kk < bac_mobility_count(); kk++) {
        const bac_mobility *k = bac_mobility_at(kk);
        if (!(k->flags & BAC_MOB_MATRIX_FREE))
            continue;
        for (int ncomp = 2; ncomp <= 3; ncomp++) {
            size_t m = (size_t)ncomp * N;
            random_blobs(N, 12.0, ncomp == 2, 41u + (unsigned)ncomp, pos);
            if (ncomp == 2)
                k->assemble_planar(k, N, pos, a, mu, A, m);
            else
                k->assemble(k, N, pos, a, mu, A, m);
            for (size_t i = 0; i < m * LD; i++)
                P[i] = 2.0 * urand(&seed) - 1.0;
            for (size_t i = 0; i < m * LD; i++)
                Q[i] = 7.0; /* columns NCOL.. must be left alone */
            k->apply(k, N, pos, a, mu, ncomp, NCOL, P, Q, LD);
            for (int c = 0; c < NCOL; c++) {
                for (size_t i = 0; i < m; i++)
                    x[i] = P[i * LD + (size_t)c];
                sym_lower_times(m, A, x, y);
                double err = 0.0, scale = 0.0;
                for (size_t i = 0; i < m; i++) {
                    err = fmax(err, fabs(Q[i * LD + (size_t)c] - y[i]));
                    scale = fmax(scale, fabs(y[i]));
                }
                if (!(err <= 1e-13 * scale)) {
                    print_error("%s apply, ncomp %d, column %d: %g > 1e-13 of %g\n", k->name,
                                ncomp, c, err, scale);
                    fail();
                }
            }
            for (size_t i = 0; i < m; i++)
                for (int c = NCOL; c < LD; c++)
                    assert_true(Q[i * LD + (size_t)c] == 7.0);
        }
    }
    free(pos);
    free(A);
    free(P);
    free(Q);
    free(x);
    free(y);
}

static void test_tracer_far_equals_blob_column(void **state)
{
    (void)state;
    const double a = 0.3, mu = 0.9, R = 1e4 * a;
    const double rj[3] = {0.2, -0.4, 1.0}, dir[3] = {0.48, -0.6, 0.64};
    double x[3];
    for (int c = 0; c < 3; c++)
        x[c] = rj[c] + R * dir[c];
    for (size_t kk = 0; kk < bac_mobility_count(); kk++) {
        const bac_mobility *k = bac_mobility_at(kk);
        double m[9];
        k->pair(k, x, rj, a, mu, m);
        double scale = 1.0 / (8.0 * PI * mu * R);
        for (int q = 0; q < 3; q++) {
            double lam[3] = {0.0, 0.0, 0.0}, u[3];
            lam[q] = 1.0;
            k->velocity(k, 1, rj, lam, a, mu, x, u);
            for (int p = 0; p < 3; p++)
                ASSERT_ABS(u[p], m[3 * p + q], 1e-7 * scale);
        }
    }
}

static void check_factorises(const bac_mobility *k, size_t n, const double *pos, double a)
{
    size_t m = 3 * n;
    double *A = calloc(m * m, sizeof *A);
    k->assemble(k, n, pos, a, 1.0, A, m);
    lapack_int info = LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', (lapack_int)m, A, (lapack_int)m);
    if (info != 0) {
        print_error("%s: dpotrf failed at column %d of %zu\n", k->name, (int)info, m);
        fail();
    }
    free(A);
}

static void test_always_spd(void **state)
{
    (void)state;
    double pos[3 * 60];
    for (size_t kk = 0; kk < bac_mobility_count(); kk++) {
        const bac_mobility *k = bac_mobility_at(kk);
        if (!(k->flags & BAC_MOB_ALWAYS_SPD))
            continue;
        random_blobs(60, 3.0, 0, 11u, pos);
        check_factorises(k, 60, pos, 1.0);
        random_blobs(40, 10.0, 0, 7u, pos);
        check_factorises(k, 40, pos, 0.5);
    }
}

/* Kernels by role (mobility.h): the default is the model's, positive
 * definite; bac_mobility_with honours both masks in registry order; the
 * stability study's counterexample is a free-space kernel without
 * BAC_MOB_ALWAYS_SPD, and its dense matrix of two overlapping blobs is
 * indeed not positive definite where RPY's is. */
static void test_roles(void **state)
{
    (void)state;
    const bac_mobility *def = bac_mobility_default();
    assert_ptr_equal(def, bac_mobility_at(0));
    assert_true(def->flags & BAC_MOB_ALWAYS_SPD);
    assert_ptr_equal(bac_mobility_with(0, 0), def);
    assert_null(bac_mobility_with(~0u, 0));
    const bac_mobility *wall = bac_mobility_with(BAC_MOB_HALF_SPACE, 0);
    assert_non_null(wall);
    assert_true(wall->flags & BAC_MOB_HALF_SPACE);
    for (size_t i = 0; bac_mobility_at(i) != wall; i++)
        assert_false(bac_mobility_at(i)->flags & BAC_MOB_HALF_SPACE);
    const bac_mobility *sk = bac_mobility_not_spd();
    assert_non_null(sk);
    assert_false(sk->flags & (BAC_MOB_ALWAYS_SPD | BAC_MOB_HALF_SPACE));
    /* a line of 8 blobs at spacing 0.5 a: the singular kernel fails Cholesky */
    enum { NB = 8, M = 3 * NB };
    double pos[3 * NB], A[M * M];
    for (int b = 0; b < NB; b++) {
        pos[3 * b] = 0.5 * b;
        pos[3 * b + 1] = pos[3 * b + 2] = 0.0;
    }
    sk->assemble(sk, NB, pos, 1.0, 1.0, A, M);
    assert_true(LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', M, A, M) > 0);
    def->assemble(def, NB, pos, 1.0, 1.0, A, M);
    assert_int_equal(LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', M, A, M), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_registry),
        cmocka_unit_test(test_roles),
        cmocka_unit_test(test_pair_symmetry_translation),
        cmocka_unit_test(test_assembly_equals_pairs),
        cmocka_unit_test(test_planar_equals_3d_rows),
        cmocka_unit_test(test_apply_equals_dense),
        cmocka_unit_test(test_tracer_far_equals_blob_column),
        cmocka_unit_test(test_always_spd),
    };
    return cmocka_run_group_tests_name("mobility", tests, NULL, NULL);
}
