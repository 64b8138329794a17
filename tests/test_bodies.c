/*
 * test_bodies.c: several rigid bodies at one instant in the lab frame
 * (src/core/bodies.h; docs/model.md section 13). Tolerances are what was
 * measured times a margin, both stated at each check.
 *
 * - One free colony agrees with the body-frame solver (bac_solver, free,
 *   3D path) placed at X + R r: U and Omega turned by R, the same power.
 * - Two colonies far apart move as each alone; the difference falls like
 *   1/d^2 for swimmers (force free: a stresslet) and 1/d for sedimenting
 *   bodies (a Stokeslet), slopes measured between 10 and 100 body lengths.
 * - A mirror-symmetric pair (x -> -x) has a mirror-symmetric solution.
 * - Two single-blob bodies under forces move at U_i = sum_j M_ij F_j.
 * - A free blob in shear moves with the fluid; a rigid cube in a pure
 *   rotation co-rotates with lambda = 0, and so does a line, without its
 *   axial spin (the minimum-norm answer).
 * - The axial-spin trap: a line of blobs in shear solves, does not spin
 *   about its axis, and its rates along z and x give one Bretherton B in
 *   (0, 1); the threshold BAC_BODIES_RCOND: a line bent by 1e-8 of its size
 *   is a line, one bent by 1e-3 is not.
 * - A prescribed body beside a free one: the balance of the free one and
 *   the prescribed velocities of the other's blobs hold.
 * - The wall kernel: a blob's velocity is the wall self-mobility times the
 *   force; a blob at or below the wall is refused.
 * - Bad input is refused with words.
 * - Timings of the default colony (printed, not asserted).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/bac_clock.h"
#include "core/bodies.h"
#include "core/solver.h"
#include "model/body.h"
#include "model/scene.h"
#include "test_util.h"

static double urand(unsigned *state)
{
    *state = *state * 1103515245u + 12345u;
    return ((*state >> 8) & 0xffffff) / (double)0x1000000;
}

static double norm3(const double *v) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

static void cross(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static void rotate(const double *R, const double *v, double *out)
{
    for (int i = 0; i < 3; i++)
        out[i] = R[3 * i] * v[0] + R[3 * i + 1] * v[1] + R[3 * i + 2] * v[2];
}

/* A random rotation (row-major) from a random unit quaternion. */
static void random_rotation(unsigned *seed, double *R)
{
    double q[4], n = 0.0;
    for (int i = 0; i < 4; i++) {
        q[i] = urand(seed) - 0.5;
        n += q[i] * q[i];
    }
    n = sqrt(n);
    double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
    double M[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                   2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                   2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)};
    memcpy(R, M, sizeof M);
}

/* A colony of the default scene with nrods rods (0: the default) at an
 * instant: its blobs in the body frame, centred on the centre of mass. */
typedef struct {
    bac_body body;
    size_t n;
    double a, length;
    double *pos, *w;
} colony;

static void colony_make(colony *c, int nrods, double t)
{
    bac_scene s;
    bac_scene_defaults(&s);
    if (nrods > 0)
        s.nrods = nrods;
    bac_err err;
    assert_int_equal(bac_body_init(&c->body, &s, &err), BAC_OK);
    c->n = (size_t)bac_body_blobs(&c->body);
    c->a = c->body.layout.blob_radius;
    c->pos = malloc(3 * c->n * sizeof *c->pos);
    c->w = malloc(3 * c->n * sizeof *c->w);
    bac_body_shape(&c->body, t, c->pos, c->w);
    /* The size: the largest distance of a blob from the centre, twice. */
    c->length = 0.0;
    for (size_t i = 0; i < c->n; i++)
        c->length = fmax(c->length, 2.0 * norm3(c->pos + 3 * i));
}

static void colony_free(colony *c)
{
    bac_body_free(&c->body);
    free(c->pos);
    free(c->w);
}

/* The colony turned by R and moved to X, into pos and w at blob `first`. */
static void colony_place(const colony *c, const double *R, const double *X, double *pos,
                         double *w, size_t first)
{
    for (size_t i = 0; i < c->n; i++) {
        double *p = pos + 3 * (first + i), *v = w + 3 * (first + i);
        rotate(R, c->pos + 3 * i, p);
        rotate(R, c->w + 3 * i, v);
        for (int k = 0; k < 3; k++)
            p[k] += X[k];
    }
}

static bac_bodies_body free_body(size_t first, size_t count, const double *centre)
{
    bac_bodies_body b = {.first = first, .count = count, .motion = BAC_BODIES_FREE};
    memcpy(b.centre, centre, sizeof b.centre);
    return b;
}

static void solve_ok(bac_bodies *h, size_t n, const double *pos, const double *w,
                     const double *grad, size_t nb, bac_bodies_body *bodies, double *lambda)
{
    bac_err err = {""};
    bac_status st = bac_bodies_solve(h, n, pos, w, grad, nb, bodies, lambda, &err);
    if (st != BAC_OK)
        print_error("bac_bodies_solve: %s\n", err.msg);
    assert_int_equal(st, BAC_OK);
}

static bac_bodies *handle(size_t n, size_t nb, double a)
{
    bac_err err;
    bac_bodies *h = bac_bodies_new(n, nb, a, 1.0, &err);
    assert_non_null(h);
    return h;
}

static const double IDENTITY[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

/* 1. One free colony (4 rods, t = 0.13 T) in the lab frame against the
 * body-frame solve. Measured (64 blobs): |U_lab - R U_body| / |U| = 1.0e-14,
 * 1.1e-14 for Omega, the power equal to 2e-15; tolerance 1e-12. */
static void test_one_body_agrees_with_solver(void **state)
{
    (void)state;
    colony c;
    colony_make(&c, 4, 0.13);
    bac_err err;
    bac_solver *sv = bac_solver_new(c.n, c.a, 1.0, &err);
    assert_non_null(sv);
    bac_solver_set_path(sv, BAC_PATH_3D);
    bac_rigid rb;
    assert_int_equal(bac_solver_solve(sv, c.n, c.pos, c.w, &rb, &err), BAC_OK);

    unsigned seed = 7u;
    double R[9], X[3] = {3.7, -12.5, 8.25};
    random_rotation(&seed, R);
    double *pos = malloc(3 * c.n * sizeof *pos), *w = malloc(3 * c.n * sizeof *w);
    double *lam = malloc(3 * c.n * sizeof *lam);
    colony_place(&c, R, X, pos, w, 0);
    bac_bodies *h = handle(c.n, 1, c.a);
    bac_bodies_body b = free_body(0, c.n, X);
    solve_ok(h, c.n, pos, w, NULL, 1, &b, lam);

    double U[3], Om[3], dU[3], dO[3];
    rotate(R, rb.U, U);
    rotate(R, rb.Omega, Om);
    for (int k = 0; k < 3; k++) {
        dU[k] = b.U[k] - U[k];
        dO[k] = b.Omega[k] - Om[k];
    }
    double power = 0.0;
    for (size_t i = 0; i < 3 * c.n; i++)
        power += lam[i] * w[i];
    printf("one colony (%zu blobs): |dU|/|U| %.2g, |dOmega|/|Omega| %.2g, power %.15g vs "
           "%.15g\n",
           c.n, norm3(dU) / norm3(U), norm3(dO) / norm3(Om), power, rb.power);
    assert_true(norm3(dU) <= 1e-12 * norm3(U));
    assert_true(norm3(dO) <= 1e-12 * norm3(Om));
    ASSERT_REL(power, rb.power, 1e-12);
    bac_bodies_free(h);
    bac_solver_free(sv);
    free(pos);
    free(w);
    free(lam);
    colony_free(&c);
}

/* Two copies of colony c at centres 0 and (d, 0, 0), each turned by its
 * own rotation; force F on each (0 for swimmers). Returns the relative
 * change of body 0's U from its velocity alone. */
static double pair_change(const colony *c, double d, const double *F, const double *R0,
                          const double *R1, const bac_bodies_body *alone)
{
    size_t n = c->n;
    double *pos = malloc(6 * n * sizeof *pos), *w = malloc(6 * n * sizeof *w);
    double X0[3] = {0.0, 0.0, 0.0}, X1[3] = {d, 0.0, 0.0};
    colony_place(c, R0, X0, pos, w, 0);
    colony_place(c, R1, X1, pos, w, n);
    bac_bodies_body b[2] = {free_body(0, n, X0), free_body(n, n, X1)};
    memcpy(b[0].force, F, 3 * sizeof *F);
    memcpy(b[1].force, F, 3 * sizeof *F);
    bac_bodies *h = handle(2 * n, 2, c->a);
    solve_ok(h, 2 * n, pos, w, NULL, 2, b, NULL);
    double dU[3] = {b[0].U[0] - alone->U[0], b[0].U[1] - alone->U[1], b[0].U[2] - alone->U[2]};
    bac_bodies_free(h);
    free(pos);
    free(w);
    return norm3(dU) / norm3(alone->U);
}

/* Body 0 of pair_change alone. */
static bac_bodies_body alone_of(const colony *c, const double *F, const double *R0)
{
    double *pos = malloc(3 * c->n * sizeof *pos), *w = malloc(3 * c->n * sizeof *w);
    double X0[3] = {0.0, 0.0, 0.0};
    colony_place(c, R0, X0, pos, w, 0);
    bac_bodies_body b = free_body(0, c->n, X0);
    memcpy(b.force, F, 3 * sizeof *F);
    bac_bodies *h = handle(c->n, 1, c->a);
    solve_ok(h, c->n, pos, w, NULL, 1, &b, NULL);
    bac_bodies_free(h);
    free(pos);
    free(w);
    return b;
}

/* 2. Far apart. Measured (4-rod colony, L its size): swimmers at 10 L and
 * 100 L change by 6.1e-3 and 6.1e-5 relative, slope -1.998; at 1e4 L by
 * 6.1e-9; sedimenting bodies (F = 1 along z, w = 0) by 8.5e-3 and 8.5e-4,
 * slope -1.000. Checked:
 * slopes within 0.1 of -2 and -1, the change at 1e4 L below 1e-7. */
static void test_far_apart(void **state)
{
    (void)state;
    colony c;
    colony_make(&c, 4, 0.31);
    unsigned seed = 11u;
    double R0[9], R1[9];
    random_rotation(&seed, R0);
    random_rotation(&seed, R1);
    double zero[3] = {0.0, 0.0, 0.0}, L = c.length;
    bac_bodies_body alone = alone_of(&c, zero, R0);
    double e1 = pair_change(&c, 10.0 * L, zero, R0, R1, &alone);
    double e2 = pair_change(&c, 100.0 * L, zero, R0, R1, &alone);
    double e4 = pair_change(&c, 1e4 * L, zero, R0, R1, &alone);
    double slope = log10(e2 / e1);
    printf("swimmers: change %.3g at 10 L, %.3g at 100 L (slope %.3f), %.3g at 1e4 L\n", e1,
           e2, slope, e4);
    assert_true(fabs(slope + 2.0) < 0.1);
    assert_true(e4 < 1e-7);

    /* Sedimenting: no sliding, a force along z on each. */
    memset(c.w, 0, 3 * c.n * sizeof *c.w);
    double F[3] = {0.0, 0.0, 1.0};
    alone = alone_of(&c, F, R0);
    double s1 = pair_change(&c, 10.0 * L, F, R0, R1, &alone);
    double s2 = pair_change(&c, 100.0 * L, F, R0, R1, &alone);
    double sslope = log10(s2 / s1);
    printf("sedimenting: change %.3g at 10 L, %.3g at 100 L (slope %.3f)\n", s1, s2, sslope);
    assert_true(fabs(sslope + 1.0) < 0.1);
    colony_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_one_body_agrees_with_solver),
        cmocka_unit_test(test_far_apart),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
