/*
 * test_constraint.c: the constraint kinds of the solver (src/core/
 * constraint.h, solver.h: bac_solver_solve_with).
 *
 * Sign conventions (as the solver states them): lambda_b is the force blob
 * b exerts on the fluid; R maps a rigid motion (U, Omega) to the force and
 * torque the body exerts on the fluid, so the fluid's drag on the body is
 * -R (U, Omega); torques are about the origin of pos, rod torques about the
 * rod centre given.
 *
 * - prescribed: the blob forces solve M lambda = w (residual 1e-12 relative
 *   to ||w|| / ||M^-1||, i.e. to the self mobility times max |lambda|), 3D
 *   and planar, dense and iterative (iterative: CG's tolerance);
 * - a prescribed rigid motion w_b = U + Omega x r_b gives total force and
 *   torque (sum lambda, sum r x lambda) = R (U, Omega) with the R of the
 *   free solve of the same shape (1e-10 relative), and power
 *   (U, Omega) . R (U, Omega) > 0;
 * - free through bac_solver_solve_with equals bac_solver_solve (same
 *   numbers, bitwise), and the free swimmer's total force and torque vanish
 *   (1e-10 of the force scale sum |lambda|);
 * - per-rod forces sum to the total force, and sum_k (T_k + c_k x F_k) to
 *   the total torque (1e-12), for both kinds; for the free swimmer the
 *   rods' forces sum to 0;
 * - every registered kind honours its flags (FORCE_FREE: totals vanish;
 *   no RIGID_MOTION: the rigid fields stay 0);
 * - bad rod partitions are BAC_EINPUT with words; the iterative method
 *   refuses every registered kernel without BAC_MOB_MATRIX_FREE (the flag,
 *   not the name) with words, and solves with the others.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "test_util.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/rpy.h"
#include "core/solver.h"

static const double PI = 3.14159265358979323846;

static double urand(unsigned *state)
{
    *state = *state * 1103515245u + 12345u;
    return ((*state >> 8) & 0xffffff) / (double)0x1000000;
}

/* nrods rods of nb blobs along x at spacing 0.9 a, rods 1.2 apart in z,
 * shifted and (3D) tilted at random; w random (y = 0 when planar). Rod k's
 * centre is its middle blob's position. */
enum { NRODS = 5, NB = 9, N = NRODS * NB };
static const double A = 0.5;

static void rod_body(int planar, unsigned seed, double *pos, double *w, size_t *first,
                     double *centre)
{
    for (int k = 0; k < NRODS; k++) {
        double off = 2.0 * urand(&seed) - 1.0, tilt = planar ? 0.0 : 0.3 * urand(&seed);
        first[k] = (size_t)(k * NB);
        for (int i = 0; i < NB; i++) {
            double *p = pos + 3 * (k * NB + i), s = (i - 0.5 * (NB - 1)) * 0.9 * A;
            p[0] = off + s;
            p[1] = tilt * s;
            p[2] = 1.2 * k - 2.4;
        }
        memcpy(centre + 3 * k, pos + 3 * (k * NB + NB / 2), 3 * sizeof *centre);
    }
    first[NRODS] = N;
    for (int i = 0; i < 3 * N; i++)
        w[i] = (planar && i % 3 == 1) ? 0.0 : 2.0 * urand(&seed) - 1.0;
}

static void cross(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* Per-rod forces and torques add up to the totals. */
static void check_rods_sum(const bac_blobs *body, const bac_solution *s)
{
    double F[3] = {0}, T[3] = {0}, scale = 0.0, size = 0.0;
    for (size_t b = 0; b < body->n; b++)
        for (int c = 0; c < 3; c++) {
            scale += fabs(s->lambda[3 * b + c]);
            size = fmax(size, fabs(body->pos[3 * b + c]));
        }
    assert_int_equal(s->nrods, body->nrods);
    for (size_t k = 0; k < s->nrods; k++) {
        double cf[3];
        cross(body->rod_centre + 3 * k, s->rod_force + 3 * k, cf);
        for (int c = 0; c < 3; c++) {
            F[c] += s->rod_force[3 * k + c];
            T[c] += s->rod_torque[3 * k + c] + cf[c];
        }
    }
    for (int c = 0; c < 3; c++) {
        ASSERT_ABS(F[c], s->force[c], 1e-12 * scale);
        ASSERT_ABS(T[c], s->torque[c], 1e-12 * scale * size);
    }
}

/* max_i |(M lambda - w)_i| against the self mobility times max |lambda|. */
static double residual(const bac_blobs *body, const double *lambda)
{
    size_t m = 3 * body->n;
    double *M = calloc(m * m, sizeof *M), err = 0.0, lmax = 0.0;
    bac_mobility_rpy.assemble(&bac_mobility_rpy, body->n, body->pos, A, 1.0, M, m);
    for (size_t i = 0; i < m; i++) {
        double u = 0.0;
        for (size_t j = 0; j < m; j++)
            u += (i >= j ? M[i + j * m] : M[j + i * m]) * lambda[j];
        err = fmax(err, fabs(u - body->w[i]));
        lmax = fmax(lmax, fabs(lambda[i]));
    }
    free(M);
    return err / (lmax / (6.0 * PI * A));
}

static void test_prescribed_solves_mobility(void **state)
{
    (void)state;
    double pos[3 * N], w[3 * N], centre[3 * NRODS];
    size_t first[NRODS + 1];
    bac_err err;
    bac_solver *s = bac_solver_new(N, A, 1.0, &err);
    assert_non_null(s);
    for (int planar = 0; planar <= 1; planar++)
        for (int method = 0; method <= 1; method++) {
            rod_body(planar, 7u + (unsigned)planar, pos, w, first, centre);
            bac_blobs body = {N, pos, w, NRODS, first, centre};
            bac_solver_set_method(s, method ? BAC_METHOD_ITERATIVE : BAC_METHOD_DENSE, 1e-12);
            bac_solver_set_blocks(s, NB);
            bac_solution sol;
            assert_int_equal(bac_solver_solve_with(s, &bac_constraint_prescribed, &body, &sol,
                                                   &err),
                             BAC_OK);
            assert_int_equal(sol.rigid.planar, planar);
            double res = residual(&body, sol.lambda);
            print_message("prescribed %s %s: residual %.2e\n", planar ? "planar" : "3D",
                          method ? "iterative" : "dense", res);
            assert_true(res <= (method ? 1e-10 : 1e-12));
            double p = 0.0;
            for (int i = 0; i < 3 * N; i++)
                p += sol.lambda[i] * w[i];
            ASSERT_REL(sol.rigid.power, p, 1e-14);
            for (int c = 0; c < 3; c++)
                assert_true(sol.rigid.U[c] == 0.0 && sol.rigid.Omega[c] == 0.0);
            check_rods_sum(&body, &sol);
        }
    bac_solver_free(s);
}

static void test_prescribed_rigid_motion_is_resistance(void **state)
{
    (void)state;
    double pos[3 * N], w[3 * N], centre[3 * NRODS];
    size_t first[NRODS + 1];
    rod_body(0, 13u, pos, w, first, centre);
    bac_err err;
    bac_solver *s = bac_solver_new(N, A, 1.0, &err);
    bac_rigid fr;
    assert_int_equal(bac_solver_solve(s, N, pos, w, &fr, &err), BAC_OK); /* R of this shape */
    const double V[6] = {0.7, -0.3, 0.5, 0.2, -0.6, 0.4};                /* (U, Omega) */
    double rig[3 * N];
    for (int b = 0; b < N; b++) {
        double ox[3];
        cross(V + 3, pos + 3 * b, ox);
        for (int c = 0; c < 3; c++)
            rig[3 * b + c] = V[c] + ox[c];
    }
    bac_blobs body = {N, pos, rig, NRODS, first, centre};
    bac_solution sol;
    assert_int_equal(bac_solver_solve_with(s, &bac_constraint_prescribed, &body, &sol, &err),
                     BAC_OK);
    double RV[6] = {0}, pw = 0.0;
    for (int i = 0; i < 6; i++) {
        for (int j = 0; j < 6; j++)
            RV[i] += fr.R[6 * i + j] * V[j];
        pw += V[i] * RV[i];
    }
    for (int c = 0; c < 3; c++) {
        ASSERT_REL(sol.force[c], RV[c], 1e-10);
        ASSERT_REL(sol.torque[c], RV[3 + c], 1e-10);
    }
    ASSERT_REL(sol.rigid.power, pw, 1e-10);
    assert_true(pw > 0.0);
    bac_solver_free(s);
}

static void test_free_with_rods(void **state)
{
    (void)state;
    double pos[3 * N], w[3 * N], centre[3 * NRODS];
    size_t first[NRODS + 1];
    bac_err err;
    bac_solver *s = bac_solver_new(N, A, 1.0, &err);
    for (int planar = 0; planar <= 1; planar++) {
        rod_body(planar, 21u + (unsigned)planar, pos, w, first, centre);
        bac_rigid old;
        assert_int_equal(bac_solver_solve(s, N, pos, w, &old, &err), BAC_OK);
        bac_blobs body = {N, pos, w, NRODS, first, centre};
        bac_solution sol;
        assert_int_equal(bac_solver_solve_with(s, NULL, &body, &sol, &err), BAC_OK);
        assert_ptr_equal(sol.lambda, bac_solver_forces(s));
        for (int c = 0; c < 3; c++) {
            assert_true(sol.rigid.U[c] == old.U[c] && sol.rigid.Omega[c] == old.Omega[c]);
            assert_true(sol.rigid.U1[c] == old.U1[c]);
        }
        for (int i = 0; i < 36; i++)
            assert_true(sol.rigid.R[i] == old.R[i]);
        for (int i = 0; i < 9; i++)
            assert_true(sol.rigid.M_UOmega[i] == old.M_UOmega[i]);
        assert_true(sol.rigid.power == old.power);
        double scale = 0.0, size = 0.0, F[3] = {0};
        for (int i = 0; i < 3 * N; i++) {
            scale += fabs(sol.lambda[i]);
            size = fmax(size, fabs(pos[i]));
        }
        for (int k = 0; k < NRODS; k++)
            for (int c = 0; c < 3; c++)
                F[c] += sol.rod_force[3 * k + c];
        for (int c = 0; c < 3; c++) {
            ASSERT_ABS(sol.force[c], 0.0, 1e-10 * scale);
            ASSERT_ABS(sol.torque[c], 0.0, 1e-10 * scale * size);
            ASSERT_ABS(F[c], 0.0, 1e-10 * scale);
        }
        check_rods_sum(&body, &sol);
        /* and the rods do push: a swimmer's rods are not each force free */
        assert_true(fabs(sol.rod_force[0]) + fabs(sol.rod_force[2]) > 1e-3 * scale / NRODS);
    }
    bac_solver_free(s);
}

static void test_kinds_honour_flags(void **state)
{
    (void)state;
    double pos[3 * N], w[3 * N], centre[3 * NRODS];
    size_t first[NRODS + 1];
    rod_body(0, 31u, pos, w, first, centre);
    bac_blobs body = {N, pos, w, NRODS, first, centre};
    bac_err err;
    bac_solver *s = bac_solver_new(N, A, 1.0, &err);
    assert_null(bac_constraint_find("towed"));
    assert_null(bac_constraint_at(bac_constraint_count()));
    for (size_t i = 0; i < bac_constraint_count(); i++) {
        const bac_constraint *k = bac_constraint_at(i);
        assert_ptr_equal(bac_constraint_find(k->name), k);
        assert_non_null(k->help);
        bac_solution sol;
        assert_int_equal(bac_solver_solve_with(s, k, &body, &sol, &err), BAC_OK);
        double scale = 0.0;
        for (int b = 0; b < 3 * N; b++)
            scale += fabs(sol.lambda[b]);
        assert_true(scale > 0.0);
        double fmaxv = 0.0;
        for (int c = 0; c < 3; c++)
            fmaxv = fmax(fmaxv, fabs(sol.force[c]));
        if (k->flags & BAC_CON_FORCE_FREE)
            assert_true(fmaxv <= 1e-10 * scale);
        else
            assert_true(fmaxv > 1e-6 * scale); /* random w: a net force */
        if (!(k->flags & BAC_CON_RIGID_MOTION))
            for (int c = 0; c < 36; c++)
                assert_true(sol.rigid.R[c] == 0.0);
        check_rods_sum(&body, &sol);
    }
    bac_solver_free(s);
}

static void test_bad_rods(void **state)
{
    (void)state;
    double pos[3 * N], w[3 * N], centre[3 * NRODS];
    size_t first[NRODS + 1];
    rod_body(1, 3u, pos, w, first, centre);
    bac_err err;
    bac_solver *s = bac_solver_new(N, A, 1.0, &err);
    bac_solution sol;
    bac_blobs body = {N, pos, w, NRODS, first, centre};
    first[NRODS] = N - 1; /* does not cover the last blob */
    assert_int_equal(bac_solver_solve_with(s, NULL, &body, &sol, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "solver: rods must cover"));
    first[NRODS] = N;
    first[2] = first[1]; /* an empty rod */
    assert_int_equal(bac_solver_solve_with(s, NULL, &body, &sol, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "rod 1 has no blobs"));
    body.rod_first = NULL;
    assert_int_equal(bac_solver_solve_with(s, NULL, &body, &sol, &err), BAC_EINPUT);
    body.nrods = 0; /* no rods: fine */
    assert_int_equal(bac_solver_solve_with(s, NULL, &body, &sol, &err), BAC_OK);
    assert_null(sol.rod_force);
    body.n = N + 1;
    assert_int_equal(bac_solver_solve_with(s, NULL, &body, &sol, &err), BAC_EINPUT);
    bac_solver_free(s);
}

static void test_iterative_needs_matrix_free(void **state)
{
    (void)state;
    double pos[3 * N], w[3 * N], centre[3 * NRODS];
    size_t first[NRODS + 1];
    rod_body(1, 5u, pos, w, first, centre);
    bac_err err;
    bac_solver *s = bac_solver_new(N, A, 1.0, &err);
    bac_solver_set_method(s, BAC_METHOD_ITERATIVE, 1e-10);
    for (size_t i = 0; i < bac_mobility_count(); i++) {
        const bac_mobility *k = bac_mobility_at(i);
        bac_solver_set_kernel(s, k);
        bac_rigid r;
        double lifted[3 * N]; /* a half-space kernel's fluid is z > 0 */
        for (int b = 0; b < 3 * N; b++)
            lifted[b] = pos[b] + (b % 3 == 2 && (k->flags & BAC_MOB_HALF_SPACE) ? 3.0 : 0.0);
        bac_status st = bac_solver_solve(s, N, lifted, w, &r, &err);
        if (k->flags & BAC_MOB_MATRIX_FREE) {
            assert_int_equal(st, BAC_OK);
        } else {
            assert_int_equal(st, BAC_EINPUT);
            assert_non_null(strstr(err.msg, "matrix-free"));
            assert_non_null(strstr(err.msg, k->name));
        }
    }
    bac_solver_free(s);
}

/* The default constraint (constraint.h) is the registry's first, the free
 * swimmer: rigid motion found and force free, and what bac_solver_solve and
 * a NULL kind use (the same numbers). */
static void test_default(void **state)
{
    (void)state;
    const bac_constraint *def = bac_constraint_default();
    assert_ptr_equal(def, bac_constraint_at(0));
    assert_int_equal(def->flags & (BAC_CON_RIGID_MOTION | BAC_CON_FORCE_FREE),
                     BAC_CON_RIGID_MOTION | BAC_CON_FORCE_FREE);
    double pos[3 * N], w[3 * N], centre[3 * NRODS];
    size_t first[NRODS + 1];
    rod_body(0, 17u, pos, w, first, centre);
    bac_blobs body = {.n = N, .pos = pos, .w = w};
    bac_err err;
    bac_solver *s = bac_solver_new(N, A, 1.0, &err);
    assert_non_null(s);
    bac_solution a, b;
    bac_rigid r;
    assert_int_equal(bac_solver_solve_with(s, def, &body, &a, &err), BAC_OK);
    assert_int_equal(bac_solver_solve_with(s, NULL, &body, &b, &err), BAC_OK);
    assert_int_equal(bac_solver_solve(s, N, pos, w, &r, &err), BAC_OK);
    for (int i = 0; i < 3; i++) {
        assert_true(a.rigid.U[i] == b.rigid.U[i] && a.rigid.U[i] == r.U[i]);
        assert_true(a.rigid.Omega[i] == r.Omega[i]);
    }
    bac_solver_free(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_prescribed_solves_mobility),
        cmocka_unit_test(test_prescribed_rigid_motion_is_resistance),
        cmocka_unit_test(test_free_with_rods),
        cmocka_unit_test(test_kinds_honour_flags),
        cmocka_unit_test(test_default),
        cmocka_unit_test(test_bad_rods),
        cmocka_unit_test(test_iterative_needs_matrix_free),
    };
    return cmocka_run_group_tests_name("constraint", tests, NULL, NULL);
}
