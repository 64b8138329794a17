/*
 * test_bodies.c: several rigid bodies at one instant in the lab frame
 * (src/evolve/bodies.h; docs/model.md section 13). Tolerances are what was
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
 *   about its axis, and moves with the fluid (Bretherton's B = 1 exactly,
 *   along z and along x); a rod of rings of blobs has one B in (0, 1) from
 *   both orientations. The threshold BAC_BODIES_RCOND: a line bent by 1e-4
 *   of its spacing is bent, one bent by 1e-8 is a line.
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
#include "evolve/bodies.h"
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

static const double IDENTITY[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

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

/* Blob i of body b mirrored (x -> -x) is blob i of body 1 - b. */
static void mirror(const double *v, double *out, int pseudo)
{
    /* A vector's x changes sign; a pseudovector's (Omega) y and z do. */
    out[0] = pseudo ? v[0] : -v[0];
    out[1] = pseudo ? -v[1] : v[1];
    out[2] = pseudo ? -v[2] : v[2];
}

static double max_abs(size_t k, const double *v)
{
    double m = 0.0;
    for (size_t i = 0; i < k; i++)
        m = fmax(m, fabs(v[i]));
    return m;
}

/* 3. A colony turned at random at (0.75 L, 0.3, -0.2) and its mirror image
 * across x = 0 (no blob of either crosses it). Measured: the mirrored
 * velocities agree to 1.1e-15 of |U|, 4.9e-16 of |Omega|, lambda to 5.3e-15
 * of its largest; tolerance 1e-13. */
static void test_mirror_pair(void **state)
{
    (void)state;
    colony c;
    colony_make(&c, 4, 0.37);
    size_t n = c.n;
    unsigned seed = 5u;
    double R[9], X[3] = {0.75 * c.length, 0.3, -0.2}, Xm[3];
    random_rotation(&seed, R);
    mirror(X, Xm, 0);
    double *pos = malloc(6 * n * sizeof *pos), *w = malloc(6 * n * sizeof *w);
    double *lam = malloc(6 * n * sizeof *lam);
    colony_place(&c, R, X, pos, w, 0);
    for (size_t i = 0; i < n; i++) {
        mirror(pos + 3 * i, pos + 3 * (n + i), 0);
        mirror(w + 3 * i, w + 3 * (n + i), 0);
    }
    bac_bodies_body b[2] = {free_body(0, n, X), free_body(n, n, Xm)};
    bac_bodies *h = handle(2 * n, 2, c.a);
    solve_ok(h, 2 * n, pos, w, NULL, 2, b, lam);
    double U[3], Om[3], dU[3], dO[3], dl = 0.0;
    mirror(b[0].U, U, 0);
    mirror(b[0].Omega, Om, 1);
    for (int k = 0; k < 3; k++) {
        dU[k] = b[1].U[k] - U[k];
        dO[k] = b[1].Omega[k] - Om[k];
    }
    for (size_t i = 0; i < n; i++) {
        double l[3];
        mirror(lam + 3 * i, l, 0);
        for (int k = 0; k < 3; k++)
            dl = fmax(dl, fabs(lam[3 * (n + i) + (size_t)k] - l[k]));
    }
    double lmax = max_abs(6 * n, lam);
    printf("mirror pair: dU %.2g, dOmega %.2g, dlambda %.2g (relative)\n", norm3(dU) / norm3(U),
           norm3(dO) / norm3(Om), dl / lmax);
    assert_true(norm3(dU) <= 1e-13 * norm3(U));
    assert_true(norm3(dO) <= 1e-13 * norm3(Om));
    assert_true(dl <= 1e-13 * lmax);
    bac_bodies_free(h);
    free(pos);
    free(w);
    free(lam);
    colony_free(&c);
}

/* 4. Two single-blob bodies under forces (sedimentation): lambda = F and
 * U_i = M_ii F_i + M_ij F_j from the kernel's pair, apart (2.5 a, a, -0.5 a)
 * and overlapping (0.9 a apart). Measured: 3.1e-16 of |U|; tolerance 1e-13. */
static void check_two_blobs(const double *d, double a)
{
    const bac_mobility *k = bac_mobility_default();
    double pos[6] = {0.3, -0.2, 1.1, 0.3 + d[0], -0.2 + d[1], 1.1 + d[2]};
    double F[6] = {0.4, -1.1, 2.0, -0.7, 0.2, 0.9}, lam[6];
    bac_bodies_body b[2] = {free_body(0, 1, pos), free_body(1, 1, pos + 3)};
    memcpy(b[0].force, F, sizeof b[0].force);
    memcpy(b[1].force, F + 3, sizeof b[1].force);
    bac_bodies *h = handle(2, 2, a);
    solve_ok(h, 2, pos, NULL, NULL, 2, b, lam);
    double worst = 0.0;
    for (int i = 0; i < 2; i++) {
        double want[3] = {0.0, 0.0, 0.0};
        for (int j = 0; j < 2; j++) {
            double m[9];
            k->pair(k, pos + 3 * i, pos + 3 * j, a, 1.0, m);
            for (int p = 0; p < 3; p++)
                for (int q = 0; q < 3; q++)
                    want[p] += m[3 * p + q] * F[3 * j + q];
        }
        double dU[3] = {b[i].U[0] - want[0], b[i].U[1] - want[1], b[i].U[2] - want[2]};
        worst = fmax(worst, norm3(dU) / norm3(want));
        assert_true(norm3(b[i].Omega) == 0.0); /* a blob at its centre: no spin */
        for (int c = 0; c < 3; c++)
            ASSERT_ABS(lam[3 * i + c], F[3 * i + c], 1e-13 * norm3(F + 3 * i));
    }
    printf("two blobs %.2g a apart: U against the kernel %.2g relative\n", norm3(d) / a, worst);
    assert_true(worst <= 1e-13);
    bac_bodies_free(h);
}

static void test_sedimenting_blobs(void **state)
{
    (void)state;
    double a = 0.4, apart[3] = {2.5 * a, a, -0.5 * a}, close[3] = {0.6 * a, 0.6 * a, 0.3 * a};
    check_two_blobs(apart, a);
    check_two_blobs(close, a);
}

/* The velocity gradient of the rigid rotation u = Om x r (row-major). */
static void rotation_gradient(const double *Om, double *G)
{
    double M[9] = {0.0, -Om[2], Om[1], Om[2], 0.0, -Om[0], -Om[1], Om[0], 0.0};
    memcpy(G, M, sizeof M);
}

/* Check a free rigid body co-rotating with u_inf = Om x r: U = Om x c,
 * Omega = want, lambda = 0 (to tol of 6 pi a |u| at the body). */
static void check_corotating(size_t n, const double *pos, const double *c, const double *Om,
                             const double *want, double a, const char *what)
{
    double G[9], Uc[3], *lam = malloc(3 * n * sizeof *lam);
    rotation_gradient(Om, G);
    cross(Om, c, Uc);
    bac_bodies_body b = free_body(0, n, c);
    bac_bodies *h = handle(n, 1, a);
    solve_ok(h, n, pos, NULL, G, 1, &b, lam);
    double dU[3], dO[3];
    for (int k = 0; k < 3; k++) {
        dU[k] = b.U[k] - Uc[k];
        dO[k] = b.Omega[k] - want[k];
    }
    double scale = 6.0 * M_PI * a * norm3(Uc);
    printf("%s in a rotation: dU %.2g, dOmega %.2g (relative), |lambda| %.2g of 6 pi a |U|\n",
           what, norm3(dU) / norm3(Uc), norm3(dO) / norm3(Om), max_abs(3 * n, lam) / scale);
    assert_true(norm3(dU) <= 1e-13 * norm3(Uc));
    assert_true(norm3(dO) <= 1e-13 * norm3(Om));
    assert_true(max_abs(3 * n, lam) <= 1e-13 * scale);
    bac_bodies_free(h);
    free(lam);
}

/* 5. Background flow. A blob in shear u = G z e_x moves at (G z, 0, 0) with
 * lambda = 0; a cube of 27 blobs and a line of 8 along (1, 2, 2)/3 in a pure
 * rotation co-rotate, the line without its axial spin. Measured: the
 * velocities within 4.3e-16 (relative), lambda within 1.5e-15 of
 * 6 pi a |U|; tolerance 1e-13. */
static void test_background_flow(void **state)
{
    (void)state;
    double a = 0.5, Gs = 0.7, G[9] = {0, 0, Gs, 0, 0, 0, 0, 0, 0};
    double pos[3] = {0.3, -1.2, 2.0}, lam[3];
    bac_bodies_body b = free_body(0, 1, pos);
    bac_bodies *h = handle(1, 1, a);
    solve_ok(h, 1, pos, NULL, G, 1, &b, lam);
    ASSERT_REL(b.U[0], Gs * pos[2], 1e-13);
    ASSERT_ABS(b.U[1], 0.0, 1e-13 * Gs * pos[2]);
    ASSERT_ABS(b.U[2], 0.0, 1e-13 * Gs * pos[2]);
    assert_true(max_abs(3, lam) <= 1e-13 * 6.0 * M_PI * a * Gs * pos[2]);
    bac_bodies_free(h);

    double c[3] = {1.5, -0.7, 2.2}, Om[3] = {0.3, -0.5, 0.8}, cube[81];
    for (int i = 0; i < 27; i++) {
        cube[3 * i] = c[0] + 2.2 * a * (i % 3 - 1);
        cube[3 * i + 1] = c[1] + 2.2 * a * ((i / 3) % 3 - 1);
        cube[3 * i + 2] = c[2] + 2.2 * a * (i / 9 - 1);
    }
    check_corotating(27, cube, c, Om, Om, a, "cube");
    double e[3] = {1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0}, line[24], off[3];
    for (int i = 0; i < 8; i++)
        for (int k = 0; k < 3; k++)
            line[3 * i + k] = c[k] + 1.62 * a * (i - 3.5) * e[k];
    double axial = Om[0] * e[0] + Om[1] * e[1] + Om[2] * e[2];
    for (int k = 0; k < 3; k++)
        off[k] = Om[k] - axial * e[k];
    check_corotating(8, line, c, Om, off, a, "line");
}

/* A line of n blobs, spacing s, along e through c (its centre). */
static void make_line(size_t n, double s, const double *e, const double *c, double *pos)
{
    for (size_t i = 0; i < n; i++)
        for (int k = 0; k < 3; k++)
            pos[3 * i + k] = c[k] + s * ((double)i - 0.5 * (double)(n - 1)) * e[k];
}

/* A free body of n blobs with centre c in shear u = G z e_x. */
static bac_bodies_body in_shear(size_t n, const double *pos, const double *c, double G,
                                double a)
{
    double grad[9] = {0, 0, G, 0, 0, 0, 0, 0, 0};
    bac_bodies_body b = free_body(0, n, c);
    bac_bodies *h = handle(n, 1, a);
    solve_ok(h, n, pos, NULL, grad, 1, &b, NULL);
    bac_bodies_free(h);
    return b;
}

/* A thick rod along z through c: 10 rings of 6 blobs (ring radius 1.5 a,
 * rings 1.62 a apart), turned about y by 90 degrees (along x) if along_x. */
static void ring_rod(const double *c, double a, int along_x, double *pos)
{
    for (int k = 0; k < 10; k++)
        for (int j = 0; j < 6; j++) {
            double phi = M_PI * j / 3.0, z = 1.62 * a * (k - 4.5);
            double p[3] = {1.5 * a * cos(phi), 1.5 * a * sin(phi), z};
            double *q = pos + 3 * (6 * k + j);
            q[0] = c[0] + (along_x ? p[2] : p[0]);
            q[1] = c[1] + p[1];
            q[2] = c[2] + (along_x ? -p[0] : p[2]);
        }
}

/* 6. The axial-spin trap: a line of 10 blobs (spacing 1.62 a) in shear
 * u = G z e_x (vorticity G e_y) solves, with its axial spin exactly 0.
 * Jeffery: Omega = (1/2) curl u + B e x (E e), so along z Omega_y =
 * (G/2)(1 + B), along x (G/2)(1 - B), the other components 0 and U =
 * u_inf(c). A line of blobs has B = 1 exactly: the flow along the line,
 * u(c) + s G e, is matched by a rigid motion whenever G e is normal to e
 * (the slip is imposed at the blob centres only), so the line moves with
 * the fluid, lambda = 0. B < 1 needs thickness: a rod of 6-blob rings.
 * Measured: the line's B = 1 to round-off both ways (Omega_y = G and 0),
 * its axial spins exactly 0; the ring rod's B = 0.851665 along z and x,
 * equal to 1e-15.
 * Tolerances 1e-12 (B), 1e-13 (the rest). */
static void test_axial_spin_trap(void **state)
{
    (void)state;
    double a = 0.5, G = 1.3, c[3] = {0.4, -0.3, 1.7}, pos[180];
    double ez[3] = {0, 0, 1}, ex[3] = {1, 0, 0};
    make_line(10, 1.62 * a, ez, c, pos);
    bac_bodies_body z = in_shear(10, pos, c, G, a);
    make_line(10, 1.62 * a, ex, c, pos);
    bac_bodies_body x = in_shear(10, pos, c, G, a);
    double Bz = 2.0 * z.Omega[1] / G - 1.0, Bx = 1.0 - 2.0 * x.Omega[1] / G;
    printf("line in shear: B %.15g (along z), %.15g (along x); axial spins %.2g, %.2g\n", Bz,
           Bx, z.Omega[2], x.Omega[0]);
    ASSERT_REL(Bz, 1.0, 1e-12);
    ASSERT_REL(Bx, 1.0, 1e-12);
    assert_true(z.Omega[2] == 0.0 && x.Omega[0] == 0.0);
    ASSERT_ABS(z.Omega[0], 0.0, 1e-13 * G);
    ASSERT_ABS(x.Omega[2], 0.0, 1e-13 * G);
    ASSERT_REL(z.U[0], G * c[2], 1e-13);
    ASSERT_REL(x.U[0], G * c[2], 1e-13);
    ASSERT_ABS(z.U[1], 0.0, 1e-13 * G * c[2]);
    ASSERT_ABS(z.U[2], 0.0, 1e-13 * G * c[2]);

    ring_rod(c, a, 0, pos);
    z = in_shear(60, pos, c, G, a);
    ring_rod(c, a, 1, pos);
    x = in_shear(60, pos, c, G, a);
    Bz = 2.0 * z.Omega[1] / G - 1.0;
    Bx = 1.0 - 2.0 * x.Omega[1] / G;
    printf("ring rod in shear: B %.15g (along z), %.15g (along x)\n", Bz, Bx);
    assert_true(Bz > 0.0 && Bz < 1.0);
    ASSERT_REL(Bx, Bz, 1e-12);
    ASSERT_ABS(z.Omega[0], 0.0, 1e-13 * G);
    ASSERT_ABS(z.Omega[2], 0.0, 1e-13 * G);
    ASSERT_ABS(x.Omega[0], 0.0, 1e-13 * G);
    ASSERT_ABS(x.Omega[2], 0.0, 1e-13 * G);
    ASSERT_REL(x.U[0], G * c[2], 1e-13);
}

/* A line of 10 blobs along y with its last blob moved by delta (in units
 * of the spacing) along z, free in shear u = G z e_x: its Omega_y. */
static double bent_line_spin(double delta, double G, double a)
{
    double pos[30], e[3] = {0, 1, 0}, o[3] = {0, 0, 0}, c[3] = {0, 0, 0};
    make_line(10, 1.62 * a, e, o, pos);
    pos[29] += delta * 1.62 * a;
    for (int i = 0; i < 10; i++)
        for (int k = 0; k < 3; k++)
            c[k] += pos[3 * i + k] / 10.0;
    return in_shear(10, pos, c, G, a).Omega[1];
}

/* The threshold (BAC_BODIES_RCOND, 1e-12 of the largest eigenvalue of the
 * body's scaled geometry G_b). A line along the vorticity, bent by delta in
 * the plane y z, co-rotates with the fluid exactly (Omega_y = G, lambda = 0:
 * the flow on the bent line is a rigid motion) however small delta is,
 * while its spin mode's eigenvalue falls like delta^2 / 82 (10 blobs);
 * below the threshold the bend is not seen and the spin is 0, the
 * straight line's (which moves the blobs by delta G s less than the fluid:
 * what dropping a mode costs is its singular value times ell |Omega|).
 * Measured: Omega_y / G - 1 = -2e-16 at delta 1e-2, 0 at 1e-4; Omega_y / G
 * = 4e-13 at 1e-5 (eigenvalue about 1.2e-12: just dropped) and 4e-19 at
 * 1e-8. Checked: within 1e-10 (delta 1e-2), 1e-6 (1e-4); below 1e-12 G
 * (1e-8). */
static void test_threshold(void **state)
{
    (void)state;
    double a = 0.5, G = 1.3;
    double s2 = bent_line_spin(1e-2, G, a), s4 = bent_line_spin(1e-4, G, a);
    double s5 = bent_line_spin(1e-5, G, a), s8 = bent_line_spin(1e-8, G, a);
    printf("bent line: Omega_y / G - 1 = %.3g (1e-2), %.3g (1e-4); Omega_y / G %.3g (1e-5), "
           "%.3g (1e-8)\n",
           s2 / G - 1.0, s4 / G - 1.0, s5 / G, s8 / G);
    ASSERT_REL(s2, G, 1e-10);
    ASSERT_REL(s4, G, 1e-6);
    assert_true(fabs(s8) < 1e-12 * G);
}

/* The full symmetric mobility of n blobs (3n x 3n, column-major). */
static double *full_mobility(size_t n, const double *pos, double a)
{
    size_t m = 3 * n;
    double *A = calloc(m * m, sizeof *A);
    const bac_mobility *k = bac_mobility_default();
    k->assemble(k, n, pos, a, 1.0, A, m);
    for (size_t j = 0; j < m; j++)
        for (size_t i = 0; i < j; i++)
            A[i + j * m] = A[j + i * m];
    return A;
}

/* The largest |M lambda - w + u_inf - (U + Omega x (r - c))| over body b's
 * blobs (A the full mobility, m rows). */
static double slip_error(size_t m, const double *A, const double *lam, const double *pos,
                         const double *w, const double *grad, const bac_bodies_body *b)
{
    double worst = 0.0;
    for (size_t i = b->first; i < b->first + b->count; i++) {
        const double *x = pos + 3 * i;
        double p[3] = {x[0] - b->centre[0], x[1] - b->centre[1], x[2] - b->centre[2]}, rot[3];
        cross(b->Omega, p, rot);
        for (int c = 0; c < 3; c++) {
            size_t row = 3 * i + (size_t)c;
            double u = 0.0;
            for (size_t j = 0; j < m; j++)
                u += A[row + j * m] * lam[j];
            double flow = grad[3 * c] * x[0] + grad[3 * c + 1] * x[1] + grad[3 * c + 2] * x[2];
            worst = fmax(worst, fabs(u - w[row] + flow - b->U[c] - rot[c]));
        }
    }
    return worst;
}

/* Body b's load on the fluid, K_b^T lambda: force F and torque T. */
static void load_of(const double *lam, const double *pos, const bac_bodies_body *b, double *F,
                    double *T)
{
    memset(F, 0, 3 * sizeof *F);
    memset(T, 0, 3 * sizeof *T);
    for (size_t i = b->first; i < b->first + b->count; i++) {
        const double *x = pos + 3 * i;
        double p[3] = {x[0] - b->centre[0], x[1] - b->centre[1], x[2] - b->centre[2]}, t[3];
        cross(p, lam + 3 * i, t);
        for (int c = 0; c < 3; c++) {
            F[c] += lam[3 * i + c];
            T[c] += t[c];
        }
    }
}

/* 7. A prescribed colony (given U, Omega) beside a free one under a load,
 * both sliding, in shear. Measured: the free one's balance to 2e-16 of
 * sum |lambda| (force) and of that times L (torque); every blob's slip
 * (M lambda - w + u_inf = K Y) to 2e-15 of the largest blob velocity; the
 * prescribed one's reported load equal to K_p^T lambda. Tolerance 1e-10. */
static void test_prescribed_beside_free(void **state)
{
    (void)state;
    colony c;
    colony_make(&c, 4, 0.21);
    size_t n = c.n, m = 6 * n;
    unsigned seed = 3u;
    double R0[9], R1[9], X0[3] = {0.0, 0.0, 0.0}, X1[3] = {0.2, 1.3 * c.length, 0.4};
    random_rotation(&seed, R0);
    random_rotation(&seed, R1);
    double *pos = malloc(m * sizeof *pos), *w = malloc(m * sizeof *w);
    double *lam = malloc(m * sizeof *lam), grad[9] = {0, 0, 0.5, 0, 0, 0, 0, 0, 0};
    colony_place(&c, R0, X0, pos, w, 0);
    colony_place(&c, R1, X1, pos, w, n);
    bac_bodies_body b[2] = {free_body(0, n, X0), free_body(n, n, X1)};
    b[0].motion = BAC_BODIES_PRESCRIBED;
    double U0[3] = {0.05, -0.02, 0.01}, O0[3] = {0.01, 0.03, -0.02};
    double F1[3] = {10.0, -5.0, 20.0}, T1[3] = {30.0, 10.0, -20.0};
    memcpy(b[0].U, U0, sizeof U0);
    memcpy(b[0].Omega, O0, sizeof O0);
    memcpy(b[1].force, F1, sizeof F1);
    memcpy(b[1].torque, T1, sizeof T1);
    bac_bodies *h = handle(2 * n, 2, c.a);
    solve_ok(h, 2 * n, pos, w, grad, 2, b, lam);
    for (int k = 0; k < 3; k++) {
        assert_true(b[0].U[k] == U0[k] && b[0].Omega[k] == O0[k]); /* left as given */
    }
    double F[3], T[3], lsum = 0.0;
    for (size_t i = n; i < 2 * n; i++)
        lsum += norm3(lam + 3 * i);
    load_of(lam, pos, b + 1, F, T);
    double dF[3] = {F[0] - F1[0], F[1] - F1[1], F[2] - F1[2]};
    double dT[3] = {T[0] - T1[0], T[1] - T1[1], T[2] - T1[2]};
    double *A = full_mobility(2 * n, pos, c.a);
    double vmax = max_abs(m, w) + norm3(b[1].U) + norm3(b[1].Omega) * c.length;
    double e0 = slip_error(m, A, lam, pos, w, grad, b);
    double e1 = slip_error(m, A, lam, pos, w, grad, b + 1);
    printf("prescribed beside free: balance %.2g (force), %.2g (torque); slip %.2g, %.2g of "
           "the largest velocity\n",
           norm3(dF) / lsum, norm3(dT) / (lsum * c.length), e0 / vmax, e1 / vmax);
    assert_true(norm3(dF) <= 1e-10 * lsum);
    assert_true(norm3(dT) <= 1e-10 * lsum * c.length);
    assert_true(e0 <= 1e-10 * vmax && e1 <= 1e-10 * vmax);
    load_of(lam, pos, b, F, T);
    for (int k = 0; k < 3; k++) {
        ASSERT_ABS(b[0].force[k], F[k], 1e-12 * norm3(F));
        ASSERT_ABS(b[0].torque[k], T[k], 1e-12 * norm3(T));
    }
    free(A);
    bac_bodies_free(h);
    free(pos);
    free(w);
    free(lam);
    colony_free(&c);
}

/* 8. The wall kernel: a single-blob body at height 3.4 a under a force
 * moves at the wall's self mobility (its pair at ri == rj) times the force;
 * at or below z = 0 it is refused. Measured: equal to 2e-16 of the
 * mobility times the force (0.682 and 0.838 of the free blob's, normal and
 * parallel: docs/model.md section 10's 1 - 9/(8H) and 1 - 9/(16H) and
 * their higher terms); tolerance 1e-13. */
static void test_wall(void **state)
{
    (void)state;
    const bac_mobility *k = bac_mobility_with(BAC_MOB_HALF_SPACE, 0);
    assert_non_null(k);
    double a = 0.5, pos[6] = {0.2, -0.4, 1.7, 3.0, 0.0, 2.0}, m[9];
    k->pair(k, pos, pos, a, 1.0, m);
    bac_bodies *h = handle(2, 2, a);
    bac_bodies_set_kernel(h, k);
    double forces[2][3] = {{0.0, 0.0, 2.0}, {1.5, 0.0, 0.0}};
    for (int f = 0; f < 2; f++) {
        bac_bodies_body b = free_body(0, 1, pos);
        memcpy(b.force, forces[f], sizeof b.force);
        solve_ok(h, 1, pos, NULL, NULL, 1, &b, NULL);
        double worst = 0.0, mu0 = 1.0 / (6.0 * M_PI * a);
        for (int p = 0; p < 3; p++) {
            double want = 0.0;
            for (int q = 0; q < 3; q++)
                want += m[3 * p + q] * forces[f][q];
            worst = fmax(worst, fabs(b.U[p] - want) / (m[0] * norm3(forces[f])));
            ASSERT_ABS(b.U[p], want, 1e-13 * m[0] * norm3(forces[f]));
        }
        /* The wall slows it: below the free-space 1/(6 pi mu a) F. */
        int axis = f == 0 ? 2 : 0;
        printf("wall: force along %c, U %.15g (%.3g of the free blob's), against the pair %.2g\n",
               "xyz"[axis], b.U[axis], b.U[axis] / (mu0 * forces[f][axis]), worst);
        assert_true(b.U[axis] < mu0 * forces[f][axis]);
    }
    double heights[2] = {-0.5, 0.0};
    for (int t = 0; t < 2; t++) {
        pos[5] = heights[t];
        bac_bodies_body b[2] = {free_body(0, 1, pos), free_body(1, 1, pos + 3)};
        bac_err err = {""};
        assert_int_equal(bac_bodies_solve(h, 2, pos, NULL, NULL, 2, b, NULL, &err), BAC_EINPUT);
        char want[128];
        snprintf(want, sizeof want, "blob 1 (body 1) is at height z = %g, not above the wall",
                 heights[t]);
        assert_non_null(strstr(err.msg, want));
    }
    bac_bodies_free(h);
}

/* 8b. The matrix-free solve (bac_bodies_new_cg) gives the dense one's
 * answer: two 4-rod colonies turned at random above the wall in a shear
 * along it, one free and one held, and the same pair in free space, CG to
 * 1e-10 with a rod's blobs a block. Measured: the forces 1.6e-10 and
 * 4.2e-10 (free space, the wall), the free body's velocity 1.1e-10 and
 * 2.3e-10 of their sizes, in 29 and 30 iterations; tolerance 1e-8. */
static void test_matrix_free(void **state)
{
    (void)state;
    colony c;
    colony_make(&c, 4, 0.21);
    size_t n = c.n, m = 6 * n;
    unsigned seed = 5u;
    double R0[9], R1[9], X0[3] = {0.0, 0.0, 1.2 * c.length},
                         X1[3] = {0.2, 1.3 * c.length, 1.5 * c.length};
    random_rotation(&seed, R0);
    random_rotation(&seed, R1);
    double *pos = malloc(m * sizeof *pos), *w = malloc(m * sizeof *w);
    double *ld = malloc(m * sizeof *ld), *lc = malloc(m * sizeof *lc);
    double grad[9] = {0, 0, 0.5, 0, 0, 0, 0, 0, 0};
    colony_place(&c, R0, X0, pos, w, 0);
    colony_place(&c, R1, X1, pos, w, n);
    bac_err err;
    for (int wall = 0; wall < 2; wall++) {
        bac_bodies *hd = handle(2 * n, 2, c.a);
        bac_bodies *hc = bac_bodies_new_cg(2 * n, 2, c.a, 1.0, 1e-10,
                                           c.body.layout.blobs_per_rod, &err);
        assert_non_null(hc);
        const bac_mobility *k = wall ? bac_mobility_with(BAC_MOB_HALF_SPACE, 0) : NULL;
        bac_bodies_set_kernel(hd, k);
        bac_bodies_set_kernel(hc, k);
        bac_bodies_body bd[2] = {free_body(0, n, X0), free_body(n, n, X1)};
        bd[0].motion = BAC_BODIES_PRESCRIBED;
        bd[0].U[0] = 0.05;
        bd[0].Omega[2] = 0.02;
        bd[1].force[2] = 10.0;
        bac_bodies_body bc[2] = {bd[0], bd[1]};
        solve_ok(hd, 2 * n, pos, w, wall ? grad : NULL, 2, bd, ld);
        solve_ok(hc, 2 * n, pos, w, wall ? grad : NULL, 2, bc, lc);
        double dl = 0.0, dv = 0.0;
        for (size_t i = 0; i < m; i++)
            dl = fmax(dl, fabs(ld[i] - lc[i]));
        for (int q = 0; q < 3; q++)
            dv = fmax(dv, fmax(fabs(bd[1].U[q] - bc[1].U[q]),
                               c.length * fabs(bd[1].Omega[q] - bc[1].Omega[q])));
        double vs = norm3(bd[1].U) + c.length * norm3(bd[1].Omega);
        printf("matrix-free %s: forces %.2g of the largest, velocity %.2g, %d CG iterations\n",
               wall ? "above the wall" : "in free space", dl / max_abs(m, ld), dv / vs,
               bac_bodies_iterations(hc));
        assert_true(dl <= 1e-8 * max_abs(m, ld) && dv <= 1e-8 * vs);
        assert_true(bac_bodies_iterations(hc) > 0 && bac_bodies_iterations(hd) == 0);
        bac_bodies_free(hd);
        bac_bodies_free(hc);
    }
    free(pos);
    free(w);
    free(ld);
    free(lc);
    colony_free(&c);
}

/* Solve must refuse the bodies with a message containing want. */
static void refused(bac_bodies *h, size_t n, size_t nb, bac_bodies_body *b, const char *want)
{
    double pos[3 * 12] = {0};
    for (size_t i = 0; i < 12; i++)
        pos[3 * i] = 3.0 * (double)i;
    bac_err err = {""};
    assert_int_equal(bac_bodies_solve(h, n, pos, NULL, NULL, nb, b, NULL, &err), BAC_EINPUT);
    if (!strstr(err.msg, want))
        print_error("message '%s' lacks '%s'\n", err.msg, want);
    assert_non_null(strstr(err.msg, want));
}

/* 9. Bad input: each refused with words naming it; a factorisation that
 * fails is BAC_ENUM naming its column. */
static void test_bad_input(void **state)
{
    (void)state;
    bac_err err;
    assert_null(bac_bodies_new(10, 11, 0.5, 1.0, &err));
    assert_non_null(strstr(err.msg, "bodies: need 0 < bodies <= blobs"));
    assert_null(bac_bodies_new(10, 2, -0.5, 1.0, &err));
    bac_bodies_free(NULL);
    bac_bodies *h = handle(10, 2, 0.5);
    double o[3] = {0.0, 0.0, 0.0};
    bac_bodies_body b[3] = {free_body(0, 6, o), free_body(5, 5, o), free_body(0, 1, o)};
    refused(h, 10, 2, b, "bodies: blob 5 belongs to body 0 and to body 1");
    b[1] = free_body(4, 8, o);
    refused(h, 10, 2, b, "bodies: body 1 has blobs 4 to 11, beyond the 10 blobs given");
    b[0] = free_body(0, 4, o);
    b[1] = free_body(5, 5, o);
    refused(h, 10, 2, b, "bodies: blob 4 belongs to no body");
    b[1] = free_body(4, 0, o);
    refused(h, 10, 2, b, "bodies: body 1 has no blobs");
    b[1] = free_body(4, 3, o);
    b[2] = free_body(7, 3, o);
    refused(h, 10, 3, b, "bodies: 3 bodies, the handle holds 1 to 2");
    refused(h, 11, 2, b, "bodies: 11 blobs, the handle holds 1 to 10");
    b[1] = free_body(4, 6, o);
    b[1].motion = (bac_bodies_motion)7;
    refused(h, 10, 2, b, "bodies: body 1 has motion 7");
    b[1].motion = BAC_BODIES_FREE;
    b[1].force[2] = NAN;
    refused(h, 10, 2, b, "bodies: body 1's centre or force and torque is not finite");
    bac_bodies_free(h);

    /* A numerical failure: the Stokeslet's matrix is not positive definite
     * for blobs 0.5 a apart, and the factorisation names the column. */
    h = handle(2, 2, 0.5);
    bac_bodies_set_kernel(h, bac_mobility_not_spd());
    double pos[6] = {0.0, 0.0, 0.0, 0.25, 0.0, 0.0};
    b[0] = free_body(0, 1, pos);
    b[1] = free_body(1, 1, pos + 3);
    bac_err e2 = {""};
    assert_int_equal(bac_bodies_solve(h, 2, pos, NULL, NULL, 2, b, NULL, &e2), BAC_ENUM);
    assert_non_null(strstr(e2.msg, "lapack: dpotrf failed at column 4 of 6 (blob 1"));
    bac_bodies_free(h);
}

/* The seconds of the fastest of 5 calls of f(arg). */
static double best_of(void (*f)(void *), void *arg)
{
    double best = INFINITY;
    for (int k = 0; k < 5; k++) {
        double t0 = bac_clock_seconds();
        f(arg);
        best = fmin(best, bac_clock_seconds() - t0);
    }
    return best;
}

typedef struct {
    bac_bodies *h;
    bac_solver *sv;
    size_t n, nb;
    double *pos, *w;
    bac_bodies_body b[2];
} timing;

static void time_bodies(void *arg)
{
    timing *t = arg;
    solve_ok(t->h, t->n, t->pos, t->w, NULL, t->nb, t->b, NULL);
}

static void time_solver(void *arg)
{
    timing *t = arg;
    bac_rigid r;
    bac_err err;
    assert_int_equal(bac_solver_solve(t->sv, t->n, t->pos, t->w, &r, &err), BAC_OK);
}

/* Timings (printed): the default colony alone and two side by side, against
 * bac_solver's 3D path for one (the same dense Cholesky of 3n unknowns). */
static void test_timing(void **state)
{
    (void)state;
    colony c;
    colony_make(&c, 0, 0.1);
    size_t n = c.n;
    bac_err err;
    timing t = {.h = handle(2 * n, 2, c.a), .sv = bac_solver_new(n, c.a, 1.0, &err)};
    assert_non_null(t.sv);
    bac_solver_set_path(t.sv, BAC_PATH_3D);
    t.pos = malloc(6 * n * sizeof *t.pos);
    t.w = malloc(6 * n * sizeof *t.w);
    double X0[3] = {0.0, 0.0, 0.0}, X1[3] = {0.0, 1.2 * c.length, 0.0};
    colony_place(&c, IDENTITY, X0, t.pos, t.w, 0);
    colony_place(&c, IDENTITY, X1, t.pos, t.w, n);
    t.b[0] = free_body(0, n, X0);
    t.b[1] = free_body(n, n, X1);
    t.n = n;
    t.nb = 1;
    double one = best_of(time_bodies, &t);
    double ref = best_of(time_solver, &t);
    t.n = 2 * n;
    t.nb = 2;
    double two = best_of(time_bodies, &t);
    printf("timing (best of 5, %d BLAS threads): default colony %zu blobs (%zu unknowns): "
           "bodies %.2f ms, solver 3D %.2f ms; two colonies: bodies %.2f ms\n",
           bac_blas_get_threads(), n, 3 * n, 1e3 * one, 1e3 * ref, 1e3 * two);
    bac_bodies_free(t.h);
    bac_solver_free(t.sv);
    free(t.pos);
    free(t.w);
    colony_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_one_body_agrees_with_solver),
        cmocka_unit_test(test_far_apart),
        cmocka_unit_test(test_mirror_pair),
        cmocka_unit_test(test_sedimenting_blobs),
        cmocka_unit_test(test_background_flow),
        cmocka_unit_test(test_axial_spin_trap),
        cmocka_unit_test(test_threshold),
        cmocka_unit_test(test_prescribed_beside_free),
        cmocka_unit_test(test_wall),
        cmocka_unit_test(test_matrix_free),
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_timing),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
