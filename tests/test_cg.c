/*
 * test_cg.c: the matrix-free conjugate-gradient mobility solve (src/core/cg.c).
 *
 * - CG at tol 1e-10 equals the dense Cholesky solution of the assembled
 *   RPY mobility (rpy.c) to 1e-8 relative, planar and 3D, for a colony-like
 *   set of parallel rods (with and without a shorter last block) and for
 *   random blobs, with and without the preconditioner;
 * - the block preconditioner needs far fewer iterations than plain CG, and
 *   its count stays nearly flat from 4 to 16 rods while plain CG's grows;
 * - a warm start from the solution converges at once;
 * - identical rods share one factorisation, across solves of translated
 *   colonies; a different rod gets its own;
 * - inside an OpenMP parallel region (serial product) the result is the
 *   same as outside (parallel product);
 * - too few iterations, non-finite input, bad arguments: errors with words.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "test_util.h"
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/cg.h"
#include "core/rpy.h"

static double urand(unsigned *state)
{
    *state = *state * 1103515245u + 12345u;
    return ((*state >> 8) & 0xffffff) / (double)0x1000000;
}

/* nrods parallel rods (along x, in y = 0) of nb blobs at spacing sp, rods
 * dz apart in z, rod k shifted in x by xoff[k]. */
static void colony(int nrods, int nb, double sp, double dz, const double *xoff,
                   double *pos)
{
    for (int k = 0; k < nrods; k++)
        for (int i = 0; i < nb; i++) {
            double *p = pos + 3 * (size_t)(k * nb + i);
            p[0] = xoff[k] + (i - 0.5 * (nb - 1)) * sp;
            p[1] = 0.0;
            p[2] = (k - 0.5 * (nrods - 1)) * dz;
        }
}

static void random_rhs(size_t len, unsigned seed, double *B)
{
    for (size_t i = 0; i < len; i++)
        B[i] = 2.0 * urand(&seed) - 1.0;
}

/* Dense reference: X = M^-1 B by assemble, dpotrf, dpotrs. */
static void dense_solve(size_t n, const double *pos, int ncomp, int nrhs, double a,
                        const double *B, double *X)
{
    size_t m = (size_t)ncomp * n;
    double *A = calloc(m * m, sizeof *A);
    if (ncomp == 2)
        bac_mobility_rpy.assemble_planar(&bac_mobility_rpy, n, pos, a, 1.0, A, m);
    else
        bac_mobility_rpy.assemble(&bac_mobility_rpy, n, pos, a, 1.0, A, m);
    for (size_t j = 0; j < m; j++) /* full-symmetrise (only L is read) */
        for (size_t i = 0; i < j; i++)
            A[i + j * m] = A[j + i * m];
    assert_int_equal(LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', (lapack_int)m, A, (lapack_int)m), 0);
    memcpy(X, B, m * (size_t)nrhs * sizeof *X);
    assert_int_equal(LAPACKE_dpotrs(LAPACK_COL_MAJOR, 'L', (lapack_int)m, nrhs, A,
                                    (lapack_int)m, X, (lapack_int)m), 0);
    free(A);
}

/* max |x - y| / max |y| */
static double max_rel(size_t len, const double *x, const double *y)
{
    double d = 0.0, s = 0.0;
    for (size_t i = 0; i < len; i++) {
        d = fmax(d, fabs(x[i] - y[i]));
        s = fmax(s, fabs(y[i]));
    }
    return d / s;
}

/* Solve with CG (block given) from zero and compare with dense; returns the
 * relative difference and the iterations of the slowest column. */
static double cg_vs_dense(size_t n, const double *pos, int ncomp, int block, double a,
                          int *iters)
{
    const int nrhs = 3;
    size_t m = (size_t)ncomp * n;
    double *B = malloc(m * nrhs * sizeof *B), *X = calloc(m * nrhs, sizeof *X),
           *Xd = malloc(m * nrhs * sizeof *Xd);
    random_rhs(m * nrhs, 5u, B);
    dense_solve(n, pos, ncomp, nrhs, a, B, Xd);
    bac_err err;
    bac_cg *cg = bac_cg_new(n, a, 1.0, &err);
    assert_non_null(cg);
    bac_cg_set_blocks(cg, block);
    bac_cg_stats st;
    bac_status s = bac_cg_solve(cg, n, pos, ncomp, nrhs, B, X, 1e-10, 2000, &st, &err);
    if (s != BAC_OK)
        print_error("%s\n", err.msg);
    assert_int_equal(s, BAC_OK);
    assert_true(st.converged);
    assert_true(st.residual_max <= 1e-10);
    double e = max_rel(m * nrhs, X, Xd);
    if (iters)
        *iters = st.iterations_max;
    free(B);
    free(X);
    free(Xd);
    bac_cg_free(cg);
    return e;
}

/* 6 rods of 12 blobs, a = 0.5, spacing 0.5, 1.0 apart in z, offset in x.
 * Measured differences at tol 1e-10: 2.5e-11 to 7.9e-11. Asserted 1e-8:
 * CG's error is about cond(M) tol, and cond(M) is a few hundred here. */
static void test_cg_equals_dense_colony(void **state)
{
    (void)state;
    const double xoff[6] = {0.0, 0.7, -0.4, 1.3, -1.1, 0.25};
    double pos[3 * 77];
    colony(6, 12, 0.5, 1.0, xoff, pos);
    for (int ncomp = 2; ncomp <= 3; ncomp++) {
        int blocks[3] = {12, 0, 7}; /* rods, none, blocks that cut rods */
        for (int b = 0; b < 3; b++) {
            int it;
            double e = cg_vs_dense(72, pos, ncomp, blocks[b], 0.5, &it);
            print_message("colony ncomp %d block %2d: %3d iterations, rel diff %.2e\n",
                          ncomp, blocks[b], it, e);
            ASSERT_ABS(e, 0.0, 1e-8);
        }
        /* 5 more blobs: a shorter last block of its own */
        for (int i = 0; i < 5; i++) {
            pos[3 * (72 + i)] = 4.0 + 0.5 * i;
            pos[3 * (72 + i) + 1] = 0.0;
            pos[3 * (72 + i) + 2] = 3.3;
        }
        int it;
        double e = cg_vs_dense(77, pos, ncomp, 12, 0.5, &it);
        print_message("colony+5 ncomp %d block 12: %3d iterations, rel diff %.2e\n", ncomp,
                      it, e);
        ASSERT_ABS(e, 0.0, 1e-8);
    }
}

/* 80 blobs of radius 0.4 in a box of side 6 (many overlap), planar and 3D,
 * plain CG and blocks of 5 (arbitrary groups: correct, no faster).
 * Measured differences 2.1e-11 to 1.0e-10; asserted 1e-8 as above. */
static void test_cg_equals_dense_random(void **state)
{
    (void)state;
    unsigned seed = 17;
    double pos[3 * 80];
    for (int planar = 1; planar >= 0; planar--) {
        for (int i = 0; i < 80; i++)
            for (int c = 0; c < 3; c++)
                pos[3 * i + c] = (planar && c == 1) ? 0.0 : 6.0 * urand(&seed);
        for (int block = 0; block <= 5; block += 5) {
            int it;
            double e = cg_vs_dense(80, pos, planar ? 2 : 3, block, 0.4, &it);
            print_message("random ncomp %d block %d: %3d iterations, rel diff %.2e\n",
                          planar ? 2 : 3, block, it, e);
            ASSERT_ABS(e, 0.0, 1e-8);
        }
    }
}

/* The colony of the timing study: rods of 17 blobs, a = 0.5, spacing
 * 8.7/17, 1 apart in z, x offsets random in +-3. */
static void study_colony(int nrods, unsigned seed, double *pos)
{
    double xoff[128];
    for (int k = 0; k < nrods; k++)
        xoff[k] = 6.0 * urand(&seed) - 3.0;
    colony(nrods, 17, 8.7 / 17, 1.0, xoff, pos);
}

static int iterations(int nrods, int block, double dz)
{
    size_t n = 17 * (size_t)nrods, m = 2 * n;
    const int nrhs = 4;
    double *pos = malloc(3 * n * sizeof *pos), *B = malloc(m * nrhs * sizeof *B),
           *X = calloc(m * nrhs, sizeof *X);
    study_colony(nrods, 3u, pos);
    for (size_t i = 0; i < n; i++)
        pos[3 * i + 2] *= dz;
    random_rhs(m * nrhs, 9u, B);
    bac_err err;
    bac_cg *cg = bac_cg_new(n, 0.5, 1.0, &err);
    bac_cg_set_blocks(cg, block);
    bac_cg_stats st;
    assert_int_equal(bac_cg_solve(cg, n, pos, 2, nrhs, B, X, 1e-8, 5000, &st, &err), BAC_OK);
    free(pos);
    free(B);
    free(X);
    bac_cg_free(cg);
    return st.iterations_max;
}

/* Measured (tol 1e-8, 4 right-hand sides), rods touching (1 apart = 2a):
 *    4 rods: 35 with the block preconditioner, 64 without
 *    8 rods: 51                                82
 *   16 rods: 68                               105
 * The preconditioner removes the ill-conditioning within a rod (condition
 * number of M 392 -> 131 at 16 rods), not the collective modes of the whole
 * colony, whose mobility grows with its size: both counts grow like about
 * N^0.5. With rods 3 apart the coupling is weaker and the preconditioned
 * count is nearly flat (see the second table printed). Asserted: at least
 * 1.3x fewer iterations (measured 1.5-1.8x touching, more when apart), and
 * preconditioned growth from 4 to 16 rods at most 2.5x (measured 1.9x). */
static void test_preconditioner_iterations(void **state)
{
    (void)state;
    int rods[3] = {4, 8, 16};
    for (int sep = 1; sep <= 3; sep += 2) {
        int with[3], without[3];
        for (int i = 0; i < 3; i++) {
            with[i] = iterations(rods[i], 17, sep);
            without[i] = iterations(rods[i], 0, sep);
            print_message("rods %g apart, %2d rods: %3d iterations with the block "
                          "preconditioner, %4d without\n",
                          (double)sep, rods[i], with[i], without[i]);
            assert_true(1.3 * with[i] <= without[i]);
        }
        assert_true(with[2] <= 2.5 * with[0]);
        assert_true(without[2] > without[0]);
    }
}

static void test_warm_start(void **state)
{
    (void)state;
    const double xoff[6] = {0.0, 0.7, -0.4, 1.3, -1.1, 0.25};
    double pos[3 * 72];
    colony(6, 12, 0.5, 1.0, xoff, pos);
    for (int ncomp = 2; ncomp <= 3; ncomp++) {
        size_t m = (size_t)ncomp * 72;
        double *B = malloc(2 * m * sizeof *B), *X = malloc(2 * m * sizeof *X);
        random_rhs(2 * m, 21u, B);
        dense_solve(72, pos, ncomp, 2, 0.5, B, X);
        bac_err err;
        bac_cg *cg = bac_cg_new(72, 0.5, 1.0, &err);
        bac_cg_set_blocks(cg, 12);
        bac_cg_stats st;
        assert_int_equal(bac_cg_solve(cg, 72, pos, ncomp, 2, B, X, 1e-10, 100, &st, &err),
                         BAC_OK);
        print_message("warm start ncomp %d: %d iterations, residual %.1e\n", ncomp,
                      st.iterations_max, st.residual_max);
        assert_true(st.iterations_max <= 1); /* measured 0 */
        free(B);
        free(X);
        bac_cg_free(cg);
    }
}

static void test_shared_factorisation(void **state)
{
    (void)state;
    const int nrods = 10;
    size_t n = 17 * nrods, m = 2 * n;
    double *pos = malloc(3 * n * sizeof *pos), *B = malloc(m * sizeof *B),
           *X = calloc(m, sizeof *X), *Xd = malloc(m * sizeof *Xd);
    study_colony(nrods, 5u, pos);
    random_rhs(m, 2u, B);
    bac_err err;
    bac_cg *cg = bac_cg_new(n, 0.5, 1.0, &err);
    bac_cg_set_blocks(cg, 17);
    assert_int_equal(bac_cg_solve(cg, n, pos, 2, 1, B, X, 1e-10, 500, NULL, &err), BAC_OK);
    assert_int_equal(bac_cg_factorisations(cg), 1);
    /* Next time step: the whole colony moved, rods slid along themselves. */
    unsigned seed = 8;
    for (int k = 0; k < nrods; k++) {
        double dx = 3.7 + urand(&seed) - 0.5;
        for (int i = 0; i < 17; i++) {
            pos[3 * (17 * k + i)] += dx;
            pos[3 * (17 * k + i) + 2] -= 1.2;
        }
    }
    memset(X, 0, m * sizeof *X);
    assert_int_equal(bac_cg_solve(cg, n, pos, 2, 1, B, X, 1e-10, 500, NULL, &err), BAC_OK);
    assert_int_equal(bac_cg_factorisations(cg), 1);
    dense_solve(n, pos, 2, 1, 0.5, B, Xd);
    ASSERT_ABS(max_rel(m, X, Xd), 0.0, 1e-8);
    /* One rod bent: it alone gets a factor of its own. */
    pos[3 * (17 * 4 + 16) + 2] += 0.2;
    memset(X, 0, m * sizeof *X);
    assert_int_equal(bac_cg_solve(cg, n, pos, 2, 1, B, X, 1e-10, 500, NULL, &err), BAC_OK);
    assert_int_equal(bac_cg_factorisations(cg), 2);
    dense_solve(n, pos, 2, 1, 0.5, B, Xd);
    ASSERT_ABS(max_rel(m, X, Xd), 0.0, 1e-8);
    /* Solving the same again reuses both. */
    assert_int_equal(bac_cg_solve(cg, n, pos, 2, 1, B, X, 1e-10, 500, NULL, &err), BAC_OK);
    assert_int_equal(bac_cg_factorisations(cg), 2);
    free(pos);
    free(B);
    free(X);
    free(Xd);
    bac_cg_free(cg);
}

/* 306 blobs: above the threshold, so the product is parallel outside a
 * parallel region and serial inside one. Same sums in the same order:
 * the results agree to the last bit (asserted to 1e-14). */
static void test_inside_parallel_region(void **state)
{
    (void)state;
    const int nrods = 18;
    size_t n = 17 * nrods, m = 2 * n;
    double *pos = malloc(3 * n * sizeof *pos), *B = malloc(2 * m * sizeof *B),
           *X = calloc(2 * m, sizeof *X), *Y = calloc(4 * m, sizeof *Y);
    study_colony(nrods, 4u, pos);
    random_rhs(2 * m, 6u, B);
    bac_err err;
    bac_cg *cg = bac_cg_new(n, 0.5, 1.0, &err);
    bac_cg_set_blocks(cg, 17);
    assert_int_equal(bac_cg_solve(cg, n, pos, 2, 2, B, X, 1e-9, 500, NULL, &err), BAC_OK);
    bac_cg_free(cg);
    int fails = 0;
#pragma omp parallel for num_threads(2) reduction(+ : fails)
    for (int t = 0; t < 2; t++) {
        bac_err e;
        bac_cg *c = bac_cg_new(n, 0.5, 1.0, &e);
        bac_cg_set_blocks(c, 17);
        fails += bac_cg_solve(c, n, pos, 2, 2, B, Y + 2 * m * (size_t)t, 1e-9, 500, NULL,
                              &e) != BAC_OK;
        bac_cg_free(c);
    }
    assert_int_equal(fails, 0);
    ASSERT_ABS(max_rel(2 * m, Y, X), 0.0, 1e-14);
    ASSERT_ABS(max_rel(2 * m, Y + 2 * m, X), 0.0, 1e-14);
    free(pos);
    free(B);
    free(X);
    free(Y);
}

static void test_errors(void **state)
{
    (void)state;
    const double xoff[6] = {0.0, 0.7, -0.4, 1.3, -1.1, 0.25};
    double pos[3 * 72], B[2 * 72 * 2], X[2 * 72 * 2] = {0};
    colony(6, 12, 0.5, 1.0, xoff, pos);
    random_rhs(2 * 72 * 2, 1u, B);
    bac_err err;
    bac_cg *cg = bac_cg_new(72, 0.5, 1.0, &err);
    assert_non_null(cg);
    bac_cg_set_blocks(cg, 12);
    bac_cg_stats st;
    assert_int_equal(bac_cg_solve(cg, 72, pos, 2, 2, B, X, 1e-10, 3, &st, &err), BAC_ENUM);
    print_message("%s\n", err.msg);
    assert_non_null(strstr(err.msg, "cg: no convergence in 3 iterations"));
    assert_false(st.converged);
    assert_int_equal(st.iterations_max, 3);

    assert_int_equal(bac_cg_solve(cg, 73, pos, 2, 2, B, X, 1e-10, 100, NULL, &err),
                     BAC_EINPUT);
    assert_non_null(strstr(err.msg, "cg"));
    assert_int_equal(bac_cg_solve(cg, 72, pos, 4, 2, B, X, 1e-10, 100, NULL, &err),
                     BAC_EINPUT);
    B[5] = NAN;
    assert_int_equal(bac_cg_solve(cg, 72, pos, 2, 2, B, X, 1e-10, 100, NULL, &err), BAC_ENUM);
    assert_non_null(strstr(err.msg, "non-finite"));
    B[5] = 0.1;
    pos[7] = INFINITY;
    assert_int_equal(bac_cg_solve(cg, 72, pos, 2, 2, B, X, 1e-10, 100, NULL, &err), BAC_ENUM);
    assert_non_null(strstr(err.msg, "non-finite"));
    /* (A preconditioner block that dpotrf rejects cannot be made with RPY:
     * even two coincident blobs, a singular block, passed dpotrf by
     * rounding; CG then failed as "no convergence", residual 1e16.) */
    bac_cg_free(cg);
    assert_null(bac_cg_new(0, 0.5, 1.0, &err));
    assert_non_null(strstr(err.msg, "cg"));
    assert_null(bac_cg_new(10, 0.5, -1.0, &err));
    bac_cg_free(NULL); /* no-op */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cg_equals_dense_colony),
        cmocka_unit_test(test_cg_equals_dense_random),
        cmocka_unit_test(test_preconditioner_iterations),
        cmocka_unit_test(test_warm_start),
        cmocka_unit_test(test_shared_factorisation),
        cmocka_unit_test(test_inside_parallel_region),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests_name("cg", tests, NULL, NULL);
}
