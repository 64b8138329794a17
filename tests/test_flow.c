/*
 * test_flow.c: the flow field and its evenly spaced streamlines
 * (src/flow/flow.c, src/flow/streamlines.c; docs/model.md section 7).
 *
 * - bac_flow_velocity is the section-2 blob-point sum: equal to
 *   a reference written here from docs/model.md section 2 (the 3x3 blob-point
 *   block formed, then applied) for one blob and for 40 random blobs, at points inside
 *   and outside the blobs, to 1e-14 relative to |u| (measured: 1.4e-15 max,
 *   from cancellation among the 40 terms; 1e-16 for one blob);
 *   the float grid equals it to float rounding (2e-7 of the largest speed);
 * - far field: a force-free set of blobs (a pusher pair, and 5 random forces
 *   summing to zero) decays like a force dipole, speed(r)/speed(2r) in
 *   [3.9, 4.1] at r = 40 and 400 along three directions (measured 3.966 ..
 *   4.007); a net force decays like a Stokeslet, ratio in [1.99, 2.01]
 *   (measured 1.9998 .. 2.0002);
 * - the integrator follows an analytic flow: a rotlet u = (z, -x)/r^3
 *   (torque along y) sampled on a 201 x 201 node grid over [-1, 1]^2,
 *   centred at (-0.4, 0); the line seeded at the domain centre (radius 0.4)
 *   closes on itself (253 points, step 0.01) and stays on its circle to 1e-4
 *   relative (measured 6.9e-6), clockwise as u says, each step 0.01 long to 1e-3;
 * - Jobard-Lefer spacing on a blob flow: every point is at least
 *   dtest = 0.5 dsep from every point of every other line (exact: the stop
 *   test is on points), and the lines cover the domain: more than 10 lines
 *   and every centre of a 40 x 40 cell check grid within 2 dsep of a line
 *   (measured: 37 lines, 4198 points, closest pair 0.10004 = 1.0002 dtest,
 *   farthest check point 0.95 dsep);
 * - misuse gives BAC_EINPUT with the layer's name; a still field gives no
 *   lines; bilinear sampling is exact for a linear field and 0 outside.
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

#include "flow/flow.h"
#include "flow/streamlines.h"

static double urand(unsigned *state)
{
    *state = *state * 1103515245u + 12345u;
    return ((*state >> 8) & 0xffffff) / (double)0x1000000;
}

/* u(x) = sum_j M_bp(x - r_j) lambda_j with the block formed explicitly:
 * another order of the arithmetic than the kernel's (src/core/rpy.c). */
static void ref_velocity(size_t nb, const double *pos, const double *lam, double a, double mu,
                         const double x[3], double u[3])
{
    const double pi = 3.14159265358979323846;
    u[0] = u[1] = u[2] = 0.0;
    for (size_t j = 0; j < nb; j++) {
        double d[3] = {x[0] - pos[3 * j], x[1] - pos[3 * j + 1], x[2] - pos[3 * j + 2]};
        double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2], c1, c2;
        if (d2 < a * a) {
            c1 = 1.0 / (6.0 * pi * mu * a);
            c2 = 0.0;
        } else {
            double f = 1.0 / (8.0 * pi * mu * sqrt(d2)), q = a * a / d2;
            c1 = f * (1.0 + q / 3.0);
            c2 = f * (1.0 - q) / d2;
        }
        for (int p = 0; p < 3; p++)
            for (int q = 0; q < 3; q++)
                u[p] += ((p == q ? c1 : 0.0) + c2 * d[p] * d[q]) * lam[3 * j + (size_t)q];
    }
}

static double norm3(const double *v)
{
    return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

static void check_direct_sum(size_t nb, const double *pos, const double *lam, double a,
                             double mu, size_t np, const double *pts)
{
    double *u = malloc(3 * np * sizeof *u);
    bac_flow_velocity(NULL, nb, pos, lam, a, mu, np, pts, u);
    for (size_t k = 0; k < np; k++) {
        double w[3];
        ref_velocity(nb, pos, lam, a, mu, pts + 3 * k, w);
        double e[3] = {u[3 * k] - w[0], u[3 * k + 1] - w[1], u[3 * k + 2] - w[2]};
        ASSERT_ABS(norm3(e) / norm3(w), 0.0, 1e-14);
    }
    free(u);
}

static void test_equals_direct_sum(void **state)
{
    (void)state;
    unsigned seed = 11;
    double a = 0.3, mu = 1.7;
    /* One blob; points at 0.1 a .. 10 a, inside and outside. */
    double p1[3] = {0.2, -0.1, 0.3}, l1[3] = {1.0, -2.0, 0.5};
    double pts[3 * 60];
    for (int k = 0; k < 60; k++) {
        double r = a * (0.1 + 10.0 * urand(&seed));
        double th = 6.283185307179586 * urand(&seed), c = 2.0 * urand(&seed) - 1.0;
        double s = sqrt(1.0 - c * c);
        pts[3 * k] = p1[0] + r * s * cos(th);
        pts[3 * k + 1] = p1[1] + r * s * sin(th);
        pts[3 * k + 2] = p1[2] + r * c;
    }
    check_direct_sum(1, p1, l1, a, mu, 60, pts);

    /* 40 random blobs in a box of 4, points anywhere around. */
    enum { NB = 40 };
    double pos[3 * NB], lam[3 * NB];
    for (int i = 0; i < 3 * NB; i++) {
        pos[i] = 4.0 * urand(&seed) - 2.0;
        lam[i] = 2.0 * urand(&seed) - 1.0;
    }
    for (int k = 0; k < 3 * 60; k++)
        pts[k] = 6.0 * urand(&seed) - 3.0;
    for (int k = 0; k < 3; k++) /* one point inside blob 0 */
        pts[k] = pos[k] + 0.1 * a;
    check_direct_sum(NB, pos, lam, a, mu, 60, pts);

    /* Large enough to take the OpenMP path: same answer. */
    enum { NP = 3000 };
    double *many = malloc(3 * NP * sizeof *many);
    for (int k = 0; k < 3 * NP; k++)
        many[k] = 6.0 * urand(&seed) - 3.0;
    check_direct_sum(NB, pos, lam, a, mu, NP, many);
    free(many);

    /* The float grid at y = 0 equals the point values at its nodes. */
    for (int i = 0; i < NB; i++)
        pos[3 * i + 1] = 0.0, lam[3 * i + 1] = 0.0;
    bac_field f;
    bac_err err;
    assert_int_equal(bac_field_new(&f, 31, 21, -3.0, 3.0, -2.0, 2.0, &err), BAC_OK);
    bac_field_compute(&f, NULL, NB, pos, lam, a, mu);
    double vmax = 0.0;
    for (int k = 0; k < f.nx * f.nz; k++)
        vmax = fmax(vmax, f.speed[k]);
    for (int j = 0; j < f.nz; j += 5)
        for (int i = 0; i < f.nx; i += 3) {
            double x[3] = {-3.0 + 0.2 * i, 0.0, -2.0 + 0.2 * j}, w[3];
            ref_velocity(NB, pos, lam, a, mu, x, w);
            int k = j * f.nx + i;
            ASSERT_ABS(f.ux[k], w[0], 2e-7 * vmax);
            ASSERT_ABS(f.uz[k], w[2], 2e-7 * vmax);
            ASSERT_ABS(f.speed[k], hypot(w[0], w[2]), 2e-7 * vmax);
        }
    bac_field_free(&f);
}

/* speed(r) / speed(2r) along direction dir from the origin. */
static double decay_ratio(size_t nb, const double *pos, const double *lam, double r,
                          const double dir[3])
{
    double pts[6], u[6];
    for (int c = 0; c < 3; c++) {
        pts[c] = r * dir[c];
        pts[3 + c] = 2.0 * r * dir[c];
    }
    bac_flow_velocity(NULL, nb, pos, lam, 0.25, 1.0, 2, pts, u);
    return norm3(u) / norm3(u + 3);
}

static void test_far_field_decay(void **state)
{
    (void)state;
    /* Not (1, 1, 1)/sqrt 3: on the pair's axis that is the magic angle
     * (3 cos^2 = 1) where the dipole term vanishes and 1/r^4 is left. */
    const double dirs[3][3] = {{1, 0, 0}, {0, 0, 1}, {0.6, 0.48, 0.64}};
    /* A pusher pair: equal and opposite forces pushing the fluid apart. */
    double pos2[6] = {-0.5, 0, 0, 0.5, 0, 0}, push[6] = {-1, 0, 0, 1, 0, 0};
    double drag[6] = {1, 0, 0, 1, 0, 0};
    /* Five random forces with the mean taken out (zero net force). */
    unsigned seed = 5;
    double pos5[15], lam5[15], mean[3] = {0, 0, 0};
    for (int i = 0; i < 15; i++) {
        pos5[i] = 2.0 * urand(&seed) - 1.0;
        lam5[i] = 2.0 * urand(&seed) - 1.0;
        mean[i % 3] += lam5[i] / 5.0;
    }
    for (int i = 0; i < 15; i++)
        lam5[i] -= mean[i % 3];
    double qlo = INFINITY, qhi = 0, nlo = INFINITY, nhi = 0;
    for (int d = 0; d < 3; d++)
        for (double r = 40.0; r < 500.0; r *= 10.0) {
            double q = decay_ratio(2, pos2, push, r, dirs[d]);
            qlo = fmin(qlo, q), qhi = fmax(qhi, q);
            if (!(q > 3.5 && q < 4.5)) {
                print_error("pusher pair: speed(%g)/speed(%g) = %g, want ~4\n", r, 2 * r, q);
                fail();
            }
            q = decay_ratio(5, pos5, lam5, r, dirs[d]);
            qlo = fmin(qlo, q), qhi = fmax(qhi, q);
            if (!(q > 3.5 && q < 4.5)) {
                print_error("zero-sum forces: speed ratio %g at r = %g, want ~4\n", q, r);
                fail();
            }
            q = decay_ratio(2, pos2, drag, r, dirs[d]);
            nlo = fmin(nlo, q), nhi = fmax(nhi, q);
            if (!(q > 1.9 && q < 2.1)) {
                print_error("net force: speed ratio %g at r = %g, want ~2\n", q, r);
                fail();
            }
        }
    /* Measured: dipole 3.966 .. 4.007, net force 1.9998 .. 2.0002. */
    assert_true(qlo > 3.9 && qhi < 4.1 && nlo > 1.99 && nhi < 2.01);
}

/* Rotlet of torque +y at (xc, 0): u = T x r / r^3 = (z, -x)/r^3 in y = 0,
 * zero inside r < hole (the singularity). */
static void rotlet_field(bac_field *f, double xc, double hole)
{
    for (int j = 0; j < f->nz; j++)
        for (int i = 0; i < f->nx; i++) {
            double x = f->x0 + i * f->dx - xc, z = f->z0 + j * f->dz, r = hypot(x, z);
            int k = j * f->nx + i;
            double ux = 0.0, uz = 0.0;
            if (r >= hole) {
                ux = z / (r * r * r);
                uz = -x / (r * r * r);
            }
            f->ux[k] = (float)ux;
            f->uz[k] = (float)uz;
            f->speed[k] = (float)hypot(ux, uz);
        }
}

static void test_rotlet_circle(void **state)
{
    (void)state;
    bac_field f;
    bac_err err;
    const double xc = -0.4, R = 0.4;
    assert_int_equal(bac_field_new(&f, 201, 201, -1.0, 1.0, -1.0, 1.0, &err), BAC_OK);
    rotlet_field(&f, xc, 0.05);
    bac_streamlines s;
    assert_int_equal(bac_streamlines_compute(&f, 0.1, 0.5, 0.01, 1, &s, &err), BAC_OK);
    assert_int_equal(s.count, 1);
    const bac_polyline *L = &s.lines[0];
    /* A closed loop: about 2 pi R / step points, first == last. */
    if (!(L->n > 240 && L->n < 260)) {
        print_error("loop has %d points, want ~ 2 pi R / step = 251\n", L->n);
        fail();
    }
    assert_true(L->x[0] == L->x[L->n - 1] && L->z[0] == L->z[L->n - 1]);
    double emax = 0.0, turn = 0.0;
    for (int i = 0; i < L->n; i++) {
        emax = fmax(emax, fabs(hypot(L->x[i] - xc, L->z[i]) / R - 1.0));
        if (i > 0) { /* clockwise in (x, z): cross product of radius and step < 0 */
            double rx = L->x[i - 1] - xc, rz = L->z[i - 1];
            double tx = L->x[i] - L->x[i - 1], tz = L->z[i] - L->z[i - 1];
            turn += rx * tz - rz * tx;
            if (i < L->n - 1) /* the joining chord may be short */
                ASSERT_REL(hypot(tx, tz), 0.01, 1e-3);
        }
    }
    ASSERT_ABS(emax, 0.0, 1e-4); /* measured 6.9e-6 */
    assert_true(turn < 0.0);
    bac_streamlines_free(&s);
    bac_field_free(&f);
}

static void test_even_spacing_and_cover(void **state)
{
    (void)state;
    /* Three blobs in the plane: a net force, a dipole, some rotation. */
    double pos[9] = {-0.6, 0, 0.1, 0.5, 0, -0.3, 0.1, 0, 0.7};
    double lam[9] = {1.0, 0, 0.3, -0.4, 0, 0.8, 0.2, 0, -0.5};
    bac_field f;
    bac_err err;
    assert_int_equal(bac_field_new(&f, 161, 161, -2.0, 2.0, -2.0, 2.0, &err), BAC_OK);
    bac_field_compute(&f, NULL, 3, pos, lam, 0.2, 1.0);
    const double dsep = 0.2, ratio = 0.5, step = 0.02;
    bac_streamlines s;
    assert_int_equal(bac_streamlines_compute(&f, dsep, ratio, step, 10000, &s, &err), BAC_OK);
    if (!(s.count > 10)) {
        print_error("%d lines\n", s.count);
        fail();
    }
    double dmin = INFINITY;
    for (int a = 0; a < s.count; a++)
        for (int b = a + 1; b < s.count; b++)
            for (int i = 0; i < s.lines[a].n; i++)
                for (int j = 0; j < s.lines[b].n; j++)
                    dmin = fmin(dmin, hypot(s.lines[a].x[i] - s.lines[b].x[j],
                                            s.lines[a].z[i] - s.lines[b].z[j]));
    if (!(dmin >= ratio * dsep * (1.0 - 1e-12))) {
        print_error("two lines come %g close, dtest = %g\n", dmin, ratio * dsep);
        fail();
    }
    double worst = 0.0;
    for (int j = 0; j < 40; j++)
        for (int i = 0; i < 40; i++) {
            double x = -2.0 + 0.1 * (i + 0.5), z = -2.0 + 0.1 * (j + 0.5), d = INFINITY;
            for (int a = 0; a < s.count; a++)
                for (int k = 0; k < s.lines[a].n; k++)
                    d = fmin(d, hypot(s.lines[a].x[k] - x, s.lines[a].z[k] - z));
            worst = fmax(worst, d);
        }
    if (!(worst < 2.0 * dsep)) {
        print_error("a point is %g from every line (%g dsep)\n", worst, worst / dsep);
        fail();
    }
    /* Lines run with the flow: the tangent has u . t > 0. */
    for (int a = 0; a < s.count; a++)
        for (int k = 0; k + 1 < s.lines[a].n; k++) {
            const bac_polyline *L = &s.lines[a];
            double ux, uz, mx = 0.5 * (L->x[k] + L->x[k + 1]), mz = 0.5 * (L->z[k] + L->z[k + 1]);
            bac_field_sample(&f, mx, mz, &ux, &uz);
            if (hypot(L->x[k + 1] - L->x[k], L->z[k + 1] - L->z[k]) > 0.5 * step)
                assert_true(ux * (L->x[k + 1] - L->x[k]) + uz * (L->z[k + 1] - L->z[k]) > 0.0);
        }
    bac_streamlines_free(&s);
    bac_field_free(&f);
}

static void test_misuse_and_sampling(void **state)
{
    (void)state;
    bac_field f;
    bac_err err;
    assert_int_equal(bac_field_new(&f, 1, 5, 0, 1, 0, 1, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "flow"));
    assert_null(f.ux);
    assert_int_equal(bac_field_new(&f, 5, 5, 1, 1, 0, 1, &err), BAC_EINPUT);
    bac_field_free(&f); /* zeroed: no-op */
    bac_field_free(NULL);

    assert_int_equal(bac_field_new(&f, 11, 6, -1.0, 1.0, 0.0, 1.0, &err), BAC_OK);
    bac_streamlines s;
    /* Still fluid: no lines, no error. */
    assert_int_equal(bac_streamlines_compute(&f, 0.1, 0.5, 0.01, 100, &s, &err), BAC_OK);
    assert_int_equal(s.count, 0);
    bac_streamlines_free(&s);
    /* Bilinear is exact for a linear field; 0 outside. */
    for (int j = 0; j < f.nz; j++)
        for (int i = 0; i < f.nx; i++) {
            double x = f.x0 + i * f.dx, z = f.z0 + j * f.dz;
            f.ux[j * f.nx + i] = (float)(0.5 + 0.25 * x - 0.5 * z);
            f.uz[j * f.nx + i] = (float)(0.25 * z);
        }
    double ux, uz;
    bac_field_sample(&f, 0.33, 0.71, &ux, &uz);
    ASSERT_ABS(ux, 0.5 + 0.25 * 0.33 - 0.5 * 0.71, 1e-7);
    ASSERT_ABS(uz, 0.25 * 0.71, 1e-7);
    bac_field_sample(&f, 1.0, 1.0, &ux, &uz); /* the far corner is inside */
    ASSERT_ABS(ux, 0.25, 1e-7);
    bac_field_sample(&f, 1.01, 0.5, &ux, &uz);
    assert_true(ux == 0.0 && uz == 0.0);
    bac_field_sample(&f, NAN, 0.5, &ux, &uz);
    assert_true(ux == 0.0 && uz == 0.0);

    assert_int_equal(bac_streamlines_compute(&f, 0.0, 0.5, 0.01, 100, &s, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "streamlines: dsep"));
    assert_int_equal(bac_streamlines_compute(&f, 0.1, 1.5, 0.01, 100, &s, &err), BAC_EINPUT);
    assert_int_equal(bac_streamlines_compute(&f, 0.1, 0.5, 0.2, 100, &s, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "step"));
    assert_int_equal(bac_streamlines_compute(&f, 0.1, 0.5, 0.01, 0, &s, &err), BAC_EINPUT);
    assert_int_equal(bac_streamlines_compute(&f, 1e-6, 0.5, 1e-7, 10, &s, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "too small"));
    assert_int_equal(s.count, 0);
    assert_int_equal(bac_streamlines_compute(&f, 0.1, 0.5, 0.01, 3, &s, &err), BAC_OK);
    assert_true(s.count >= 1 && s.count <= 3); /* max_lines caps */
    bac_streamlines_free(&s);
    bac_field_free(&f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_equals_direct_sum),
        cmocka_unit_test(test_far_field_decay),
        cmocka_unit_test(test_rotlet_circle),
        cmocka_unit_test(test_even_spacing_and_cover),
        cmocka_unit_test(test_misuse_and_sampling),
    };
    return cmocka_run_group_tests_name("flow", tests, NULL, NULL);
}
