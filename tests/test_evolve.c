/*
 * test_evolve.c: a scene integrated in time (src/evolve/evolve.h) against
 * the period analysis.
 *
 * One free colony in free space: P periods of evolve must be the period
 * analysis (`bacillaria run`'s numbers) composed P times: after period p
 * the centre is sum_{k<p} R(k dtheta) d and the orientation p dtheta
 * about y, d the centre's displacement over the first period and dtheta
 * the turn per period (bac_instant_com, bac_period.dtheta). The colonies:
 * a straight swimmer (the default law, mirror-symmetric: dtheta = 0) and
 * a turning one (waveform 1:1:0,2:0.3:45). Measured here: the error at K
 * and 2K steps a period and its order, for rk4 and midpoint, and rkck's
 * error at its tolerance; the motion stays in the plane y = 0.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "evolve/bodies.h"
#include "evolve/evolve.h"
#include "model/body.h"
#include "period/instant.h"
#include "period/period.h"

static void set(bac_scene *s, const char *name, const char *text)
{
    bac_err err;
    assert_int_equal(bac_scene_set(s, bac_param_find(name), text, &err), BAC_OK);
}

static void colony(bac_scene *s, int turning)
{
    bac_scene_defaults(s);
    set(s, "nrods", "6");
    set(s, "quality", "preview");
    set(s, "nlambda", "0.6");
    if (turning) {
        set(s, "amplitude", "0.6");
        set(s, "waveform", "1:1:0,2:0.3:45");
    }
}

/* The pose after P periods, from the period analysis. */
static void composed(const bac_period *p, int P, bac_pose *out)
{
    double dx, dz;
    bac_instant_com(p, 1.0, &dx, &dz);
    memset(out, 0, sizeof *out);
    for (int k = 0; k < P; k++) {
        double c = cos(k * p->dtheta), s = sin(k * p->dtheta);
        out->x[0] += c * dx + s * dz;
        out->x[2] += -s * dx + c * dz;
    }
    out->q[0] = cos(0.5 * P * p->dtheta);
    out->q[2] = sin(0.5 * P * p->dtheta);
}

static double pose_error(const bac_pose *a, const bac_pose *b)
{
    double e = 0.0, sp = 0.0, sm = 0.0;
    for (int i = 0; i < 3; i++)
        e = fmax(e, fabs(a->x[i] - b->x[i]));
    for (int i = 0; i < 4; i++) {
        sp = fmax(sp, fabs(a->q[i] - b->q[i]));
        sm = fmax(sm, fabs(a->q[i] + b->q[i]));
    }
    return fmax(e, fmin(sp, sm));
}

/* Evolve P periods at K steps a period; the error of the last pose. */
static double evolve_error(const bac_scene *s, const bac_period *p, bac_integrator_method m,
                           int K, int P, bac_evolve_result *keep)
{
    bac_evolve_body b = {.scene = *s, .start = {{0, 0, 0}, {1, 0, 0, 0}}};
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    o.method = m;
    o.steps = K;
    o.periods = P;
    o.tol = 1e-9;
    bac_evolve_result r;
    bac_err err;
    assert_int_equal(bac_evolve_run(&b, 1, &o, &r, &err), BAC_OK);
    assert_int_equal(r.nrows, (size_t)(K * P + 1));
    assert_true(r.t[r.nrows - 1] == P);
    bac_pose want;
    composed(p, P, &want);
    const bac_pose *last = &r.pose[r.nrows - 1];
    for (size_t i = 0; i < r.nrows; i++) /* in the plane */
        assert_true(r.pose[i].x[1] == 0.0 && r.pose[i].q[1] == 0.0 && r.pose[i].q[3] == 0.0);
    assert_true(r.planar);
    double e = pose_error(last, &want);
    if (keep)
        *keep = r;
    else
        bac_evolve_result_free(&r);
    return e;
}

static void check_against_period(int turning)
{
    bac_scene s;
    colony(&s, turning);
    bac_period_opts po;
    bac_period_opts_default(&po);
    bac_period p, half;
    bac_err err;
    /* the reference at 512 samples a period, where its own error (the
     * spectral integral of the samples) is far under the integrators':
     * measured against 256 samples below */
    bac_scene fine = s, coarse = s;
    set(&fine, "samples", "4096");
    set(&coarse, "samples", "2048");
    assert_int_equal(bac_period_compute(&fine, &po, &p, &err), BAC_OK);
    assert_int_equal(bac_period_compute(&coarse, &po, &half, &err), BAC_OK);
    bac_pose a, b;
    composed(&p, 3, &a);
    composed(&half, 3, &b);
    print_message("  the reference's own error (4096 against 2048 samples): %.1e\n",
                  pose_error(&a, &b));
    bac_period_free(&half);
    double d[2];
    bac_instant_com(&p, 1.0, &d[0], &d[1]);
    print_message("%s colony: a period moves it (%.6f, %.6f) L_c, turns it %.6f rad\n",
                  turning ? "turning" : "straight", d[0], d[1], p.dtheta);
    assert_true(turning ? fabs(p.dtheta) > 1e-2 : p.dtheta == 0.0);
    const int P = 3;
    double e[2];
    for (int i = 0; i < 2; i++) {
        int K = 384 << i;
        e[i] = evolve_error(&s, &p, BAC_INTEGRATOR_RK4, K, P, NULL);
        print_message("  rk4, %d steps a period, %d periods: %.3e from the composed period\n",
                      K, P, e[i]);
    }
    print_message("  rk4 order %.2f\n", log2(e[0] / e[1]));
    assert_true(fabs(log2(e[0] / e[1]) - 4.0) < 0.7);
    double m[2];
    for (int i = 0; i < 2; i++)
        m[i] = evolve_error(&s, &p, BAC_INTEGRATOR_MIDPOINT, 384 << i, P, NULL);
    print_message("  midpoint, 384 and 768 steps: %.3e, %.3e, order %.2f\n", m[0], m[1],
                  log2(m[0] / m[1]));
    assert_true(fabs(log2(m[0] / m[1]) - 2.0) < 0.2);
    bac_evolve_result r;
    double ck = evolve_error(&s, &p, BAC_INTEGRATOR_RKCK, 24, P, &r);
    print_message("  rkck tol 1e-9: %.3e in %ld steps (%ld rate calls)\n", ck, r.stats.steps,
                  r.stats.rates);
    assert_true(ck < 1e-7);
    bac_evolve_result_free(&r);
    bac_period_free(&p);
}

static void test_straight_colony(void **state)
{
    (void)state;
    check_against_period(0);
}

static void test_turning_colony(void **state)
{
    (void)state;
    check_against_period(1);
}

/* One run of bodies (nb) over P periods at K rk4 steps; the last poses. */
static void run_bodies(const bac_evolve_body *b, size_t nb, const bac_evolve_opts *o0, int K,
                       double P, bac_pose *last)
{
    bac_evolve_opts o = *o0;
    o.steps = K;
    o.periods = P;
    bac_evolve_result r;
    bac_err err;
    bac_status st = bac_evolve_run(b, nb, &o, &r, &err);
    if (st)
        print_message("%s\n", err.msg);
    assert_int_equal(st, BAC_OK);
    memcpy(last, r.pose + (r.nrows - 1) * nb, nb * sizeof *last);
    bac_evolve_result_free(&r);
}

static bac_evolve_body at(const bac_scene *s, double x, double y, double z, const double q[4])
{
    bac_evolve_body b = {.scene = *s, .start = {{x, y, z}, {q[0], q[1], q[2], q[3]}}};
    return b;
}

static const double ID[4] = {1, 0, 0, 0};

/* The lab-frame solve of every body (bodies.h) gives one free body the
 * motion of the body-frame shortcut, turned and placed anywhere. */
static void test_lab_frame_equals_shortcut(void **state)
{
    (void)state;
    bac_scene s;
    colony(&s, 1);
    const double q0[4] = {0.5, 0.5, -0.5, 0.5}; /* turned out of the plane */
    bac_evolve_body b = at(&s, 0.3, -2.0, 1.5, q0);
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    bac_pose fast, lab;
    run_bodies(&b, 1, &o, 48, 1.0, &fast);
    o.lab_frame = 1;
    run_bodies(&b, 1, &o, 48, 1.0, &lab);
    double e = pose_error(&fast, &lab);
    print_message("one turning colony, lab frame against the shortcut: %.1e\n", e);
    assert_true(e < 1e-11);
}

/* The frame callback: called at every output time in order, the start
 * included, with the bodies placed by their poses (the blobs' mean is
 * the centre of mass: the default colony's blobs are all alike) and,
 * with frame_forces, blob forces of a force-free body (they sum to 0).
 * A status it returns stops the run there, the rows reached kept. */
typedef struct {
    size_t calls, stop_at;
    double centre_err, force_sum;
    bac_pose last;
} frames_seen;

static bac_status on_frame(void *ctx, const bac_evolve_frame *f, bac_err *err)
{
    frames_seen *fs = ctx;
    assert_int_equal(f->row, fs->calls);
    assert_int_equal(f->nbodies, 1);
    assert_int_equal(f->bodies[0].count, f->nblobs);
    double m[3] = {0}, F[3] = {0}, Fabs = 0.0;
    for (size_t j = 0; j < f->nblobs; j++)
        for (int i = 0; i < 3; i++) {
            m[i] += f->pos[3 * j + i] / f->nblobs;
            F[i] += f->force ? f->force[3 * j + i] : 0.0;
            Fabs += f->force ? fabs(f->force[3 * j + i]) : 0.0;
        }
    for (int i = 0; i < 3; i++) {
        fs->centre_err = fmax(fs->centre_err, fabs(m[i] / f->length - f->pose[0].x[i]));
        fs->force_sum = fmax(fs->force_sum, fabs(F[i]) / Fabs);
    }
    fs->last = f->pose[0];
    if (fs->calls++ == fs->stop_at)
        return bac_fail(err, BAC_EIO, "frames: stopped at row %zu", f->row);
    return BAC_OK;
}

static void test_frames(void **state)
{
    (void)state;
    bac_scene s;
    colony(&s, 1);
    const double q0[4] = {0.5, 0.5, -0.5, 0.5};
    bac_evolve_body b = at(&s, 0.3, -2.0, 1.5, q0);
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    o.steps = 12;
    frames_seen fs = {.stop_at = (size_t)-1};
    o.frame = on_frame;
    o.frame_ctx = &fs;
    o.frame_forces = 1;
    bac_evolve_result r;
    bac_err err;
    assert_int_equal(bac_evolve_run(&b, 1, &o, &r, &err), BAC_OK);
    print_message("frames: %zu calls of %zu rows; blob mean - centre %.1e L_c, force sum %.1e "
                  "of the forces\n",
                  fs.calls, r.nrows, fs.centre_err, fs.force_sum);
    assert_int_equal(fs.calls, r.nrows);
    assert_true(pose_error(&fs.last, &r.pose[r.nrows - 1]) == 0.0);
    assert_true(fs.centre_err < 1e-12 && fs.force_sum < 1e-10);
    bac_evolve_result_free(&r);
    /* stopped by the callback at row 3: its status and words, 4 rows kept */
    fs = (frames_seen){.stop_at = 3};
    o.frame_forces = 0;
    assert_int_equal(bac_evolve_run(&b, 1, &o, &r, &err), BAC_EIO);
    assert_string_equal(err.msg, "frames: stopped at row 3");
    assert_int_equal(r.nrows, 4);
    assert_true(pose_error(&fs.last, &r.pose[3]) == 0.0);
    bac_evolve_result_free(&r);
}

/* The matrix-free solve (opts.matrix_free, --solver cg) integrates the
 * same path as the dense one: a 6-rod colony flat 1 L_c above the wall,
 * one period of rk4 at 24 steps; measured 2.3e-11 L_c apart (CG to
 * 1e-10); tolerance 1e-8. */
static void test_matrix_free_path(void **state)
{
    (void)state;
    bac_scene s;
    colony(&s, 0);
    const double flat[4] = {1, -1, 0, 0};
    bac_evolve_body b = at(&s, 0, 0, 1.0, flat);
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    o.above_wall = 1;
    bac_pose dense, cg;
    run_bodies(&b, 1, &o, 24, 1.0, &dense);
    o.matrix_free = 1;
    run_bodies(&b, 1, &o, 24, 1.0, &cg);
    double e = pose_error(&dense, &cg);
    print_message("above the wall, matrix-free against dense after a period: %.1e L_c\n", e);
    assert_true(e < 1e-8);
}

/* Two colonies, mirror images across x = 0 (a planar body's mirror image
 * is it turned by pi about z): their motion stays mirrored. */
static void test_mirror_pair(void **state)
{
    (void)state;
    bac_scene s;
    colony(&s, 0);
    const double flip[4] = {0, 0, 0, 1};
    bac_evolve_body b[2] = {at(&s, 3.0, 0, 0, ID), at(&s, -3.0, 0, 0, flip)};
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    bac_pose p[2];
    run_bodies(b, 2, &o, 48, 1.0, p);
    double dx = fabs(p[0].x[0] + p[1].x[0]), dz = fabs(p[0].x[2] - p[1].x[2]);
    double moved = fabs(p[0].x[2]) + fabs(p[0].x[0] - 3.0);
    double y = fmax(fabs(p[0].x[1]), fabs(p[1].x[1]));
    print_message("mirror pair 6 L_c apart: moved %.4f L_c; |x1 + x2| %.1e, |z1 - z2| %.1e, "
                  "|y| %.1e\n",
                  moved, dx, dz, y);
    /* measured 0, 2.8e-17 and 5.2e-17 here (at 1.6 L_c apart, without the
     * repulsion, 2.7e-13, 4.9e-14 and 9.4e-12 out of the plane: the 3D solve's
     * round-off turns the bodies off y = 0 by ~1e-13 rad a step, and the
     * turn grows with the path) */
    assert_true(moved > 0.1 && dx < 1e-12 && dz < 1e-12 && y < 1e-10);
}

/* Two colonies far apart move as each alone. One instant's disturbance of
 * a force-free swimmer falls like a stresslet's, 1/d^2; the difference in
 * a period's motion measured here falls faster, like d^-3.06 between 20
 * and 40 L_c: the check is that rate, within 0.25. */
static void test_far_pair(void **state)
{
    (void)state;
    bac_scene s;
    colony(&s, 0);
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    bac_pose alone;
    bac_evolve_body one = at(&s, 0, 0, 0, ID);
    run_bodies(&one, 1, &o, 24, 1.0, &alone);
    double e[2], d[2] = {20.0, 40.0};
    for (int i = 0; i < 2; i++) {
        bac_evolve_body b[2] = {at(&s, 0, 0, 0, ID), at(&s, d[i], 0, 0, ID)};
        bac_pose p[2];
        run_bodies(b, 2, &o, 24, 1.0, p);
        e[i] = pose_error(&p[0], &alone);
        print_message("two colonies %g L_c apart: body 1 off its lone path by %.2e\n", d[i], e[i]);
    }
    double slope = log(e[1] / e[0]) / log(d[1] / d[0]);
    print_message("  slope %.2f\n", slope);
    assert_true(fabs(slope + 3.06) < 0.25 && e[0] < 1e-3);
}

/* A passive colony (amplitude 0: a rigid stack of rods) in a rigid
 * rotation of the fluid, u = Omega x r, turns with it about the origin:
 * X(t) = R(Omega t) X0, q(t) = exp(Omega t / 2) q0. */
static void test_rotating_flow(void **state)
{
    (void)state;
    bac_scene s;
    colony(&s, 0);
    set(&s, "amplitude", "0");
    const double w = 2.0 * 3.14159265358979323846 * 0.3; /* about y */
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    o.grad[2] = w;  /* u_x = w z */
    o.grad[6] = -w; /* u_z = -w x */
    bac_evolve_body b = at(&s, 1.0, 0.0, 0.5, ID);
    double c = cos(w), sn = sin(w), e[2];
    bac_pose want = {{c * 1.0 + sn * 0.5, 0.0, -sn * 1.0 + c * 0.5},
                     {cos(0.5 * w), 0.0, sin(0.5 * w), 0.0}};
    for (int i = 0; i < 2; i++) {
        bac_pose p;
        run_bodies(&b, 1, &o, 24 << i, 1.0, &p);
        e[i] = pose_error(&p, &want);
        print_message("passive colony in a rotating fluid, one period, %d rk4 steps: %.2e\n",
                      24 << i, e[i]);
    }
    /* the rates are smooth here: rk4's order at once */
    assert_true(fabs(log2(e[0] / e[1]) - 4.0) < 0.2 && e[1] < 1e-7);
}

/* Flat above the wall (rods along x, stacked along y: its plane parallel
 * to the wall) at height H, a colony tends to its free-space motion. */
static void test_wall_far(void **state)
{
    (void)state;
    bac_scene s;
    colony(&s, 0);
    const double flat[4] = {sqrt(0.5), -sqrt(0.5), 0, 0}; /* body z -> lab y */
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    bac_pose free_p, p;
    bac_evolve_body b = at(&s, 0, 0, 0, flat);
    run_bodies(&b, 1, &o, 24, 1.0, &free_p);
    o.above_wall = 1;
    double e[2], H[2] = {4.0, 8.0};
    for (int i = 0; i < 2; i++) {
        b = at(&s, 0, 0, H[i], flat);
        run_bodies(&b, 1, &o, 24, 1.0, &p);
        p.x[2] -= H[i];
        e[i] = pose_error(&p, &free_p);
        print_message("flat colony %g L_c above the wall: off its free-space period by %.2e\n",
                      H[i], e[i]);
    }
    double slope = log(e[1] / e[0]) / log(H[1] / H[0]);
    print_message("  slope %.2f\n", slope);
    /* measured -3.72 between 4 and 8 L_c */
    assert_true(fabs(slope + 3.72) < 0.5 && e[1] < 1e-3);
}

/* Tracers. In a rigidly rotating fluid around a passive colony turning
 * with it, they turn with the fluid exactly (the blobs exert no force).
 * Beside a swimming colony the flow is incompressible: four tracers
 * spanning a small tetrahedron keep its volume (to first order in its
 * size). */
static void test_tracers(void **state)
{
    (void)state;
    bac_scene s;
    colony(&s, 0);
    set(&s, "amplitude", "0");
    const double w = 2.0 * 3.14159265358979323846 * 0.3;
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    o.grad[2] = w;
    o.grad[6] = -w;
    const double pts[6] = {2.0, 0.5, 0.0, -1.0, -0.3, 1.5};
    o.ntracers = 2;
    o.tracers = pts;
    o.steps = 48;
    bac_evolve_body b = at(&s, 1.0, 0.0, 0.5, ID);
    bac_evolve_result r;
    bac_err err;
    assert_int_equal(bac_evolve_run(&b, 1, &o, &r, &err), BAC_OK);
    assert_int_equal(r.ntracers, 2);
    double e = 0.0, c = cos(w), sn = sin(w);
    for (int j = 0; j < 2; j++) {
        const double *x0 = pts + 3 * j, *x = r.tracer + 3 * ((r.nrows - 1) * 2 + j);
        double want[3] = {c * x0[0] + sn * x0[2], x0[1], -sn * x0[0] + c * x0[2]};
        for (int i = 0; i < 3; i++)
            e = fmax(e, fabs(x[i] - want[i]));
    }
    print_message("tracers in the rotating fluid, one period at 48 steps: %.1e from exact\n", e);
    assert_true(e < 1e-7);
    bac_evolve_result_free(&r);

    colony(&s, 0); /* swimming, at rest */
    bac_evolve_opts_default(&o);
    const double h = 1e-4;
    const double tet[12] = {0.3, 0.2, 0.1, 0.3 + h, 0.2, 0.1, 0.3, 0.2 + h, 0.1, 0.3, 0.2, 0.1 + h};
    o.ntracers = 4;
    o.tracers = tet;
    o.steps = 96;
    b = at(&s, 0, 0, 0, ID);
    assert_int_equal(bac_evolve_run(&b, 1, &o, &r, &err), BAC_OK);
    const double *x = r.tracer + 3 * 4 * (r.nrows - 1);
    double d[3][3];
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < 3; i++)
            d[k][i] = (x[3 * (k + 1) + i] - x[i]) / h;
    double det = d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) -
                 d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
                 d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
    double moved = fabs(x[0] - tet[0]) + fabs(x[2] - tet[2]);
    print_message("a tetrahedron of tracers beside the colony: moved %.3f L_c, volume ratio "
                  "%.6f\n",
                  moved, det);
    /* measured 1 - 2.1e-4 at h = 1e-4 L_c and 1 - 2.0e-3 at 1e-3, the same at
     * 96 and 384 steps: the tetrahedron's size, not the integration */
    assert_true(moved > 1e-3 && fabs(det - 1.0) < 5e-4);
    bac_evolve_result_free(&r);
}

/* The steric repulsion keeps a colony off the wall. Standing on its
 * edge (its plane normal to the wall), lowest rod 0.18 h above it, a
 * 6-rod colony (N_lambda 0.6) rocks its lower edge into the wall:
 * without the repulsion its blobs reach -0.455 h (overlapping the wall
 * by most of their radius), with it they stay 0.127 h off (measured). */
static void test_steric_wall(void **state)
{
    (void)state;
    bac_scene s;
    colony(&s, 0);
    double gap[2], path[2];
    for (int off = 0; off < 2; off++) {
        bac_evolve_opts o;
        bac_evolve_opts_default(&o);
        o.above_wall = 1;
        o.steps = 96;
        o.no_steric = off;
        bac_evolve_body b = at(&s, 0, 0, 0.53, ID);
        bac_evolve_result r;
        bac_err err;
        assert_int_equal(bac_evolve_run(&b, 1, &o, &r, &err), BAC_OK);
        assert_int_equal(r.min_gap.kind, BAC_STERIC_GAP_WALL);
        assert_int_equal(r.path_gap.kind, BAC_STERIC_GAP_WALL);
        gap[off] = r.min_gap.gap;
        path[off] = r.path_gap.gap;
        char where[160];
        print_message("standing colony, repulsion %s: smallest gap %s at t = %.3f T\n",
                      off ? "off" : "on", bac_steric_gap_text(&r.min_gap, where, sizeof where),
                      r.min_gap_t);
        bac_evolve_result_free(&r);
    }
    /* on the path (the output times) the gaps are the solves' to within
     * a step's motion: measured below */
    print_message("on the path: %.4f h with the repulsion, %.4f without\n", path[0], path[1]);
    assert_true(gap[0] > 0.05 && gap[1] < -0.3);
    assert_true(path[0] >= gap[0] && path[0] < gap[0] + 0.05 && path[1] < -0.3);
}

/* Jeffery: a passive rod (of rings: a line of blobs follows the flow)
 * in the shear u = G z e_x tumbles in the shear plane with the period
 * T_J = (2 pi / G)(r_e + 1 / r_e), r_e = sqrt((1 + B) / (1 - B)), where
 * Bretherton's B comes from one solve of the same rod in pure strain
 * u = e (z, 0, x): lying along x it turns at Omega_y = -B e. The rod's
 * rings (6 blobs each) make it transversely isotropic, so the law holds
 * for it exactly; what is left is the integrator's error. */
/* The passive rod of rings and its Bretherton constant B, from one solve
 * in pure strain u = e (z, 0, x): lying along x it turns at
 * Omega_y = -B e. */
static double rod_of_rings(bac_scene *s)
{
    bac_scene_defaults(s);
    set(s, "body", "rod");
    set(s, "aspect", "4");
    set(s, "rod-model", "rings");
    set(s, "quality", "preview");
    bac_err err;
    assert_int_equal(bac_scene_layout(s, NULL, &err), BAC_OK);
    bac_body body;
    assert_int_equal(bac_body_init(&body, s, &err), BAC_OK);
    size_t n = (size_t)bac_body_blobs(&body);
    double pos[3 * 512], w[3 * 512];
    assert_true(n <= 512);
    bac_body_shape(&body, 0.0, pos, w);
    bac_bodies *h = bac_bodies_new(n, 1, body.layout.blob_radius, 1.0, &err);
    assert_non_null(h);
    const double strain[9] = {0, 0, 1, 0, 0, 0, 1, 0, 0};
    bac_bodies_body one = {.first = 0, .count = n, .motion = BAC_BODIES_FREE};
    assert_int_equal(bac_bodies_solve(h, n, pos, w, strain, 1, &one, NULL, &err), BAC_OK);
    bac_bodies_free(h);
    bac_body_free(&body);
    return -one.Omega[1];
}

static void test_jeffery(void **state)
{
    (void)state;
    bac_scene s;
    double B = rod_of_rings(&s);
    bac_err err;
    double re = sqrt((1 + B) / (1 - B)), TJ = 2 * 3.14159265358979323846 * (re + 1 / re);
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    o.grad[2] = 1.0; /* G = 1/T */
    o.steps = 8;
    o.periods = ceil(0.6 * TJ);
    bac_evolve_body b = at(&s, 0, 0, 0, ID);
    bac_evolve_result r;
    assert_int_equal(bac_evolve_run(&b, 1, &o, &r, &err), BAC_OK);
    /* the axis's angle in the shear plane, unwrapped; half a period turns
     * it by pi (a rod's ends are alike) */
    double prev = 0.0, phi = 0.0, half = NAN;
    const double ex[3] = {1, 0, 0};
    for (size_t i = 1; i < r.nrows && isnan(half); i++) {
        double a[3];
        bac_quat_rotate(r.pose[i].q, ex, a);
        double ang = atan2(-a[2], a[0]), d = ang - prev;
        d -= 2 * 3.14159265358979323846 * round(d / (2 * 3.14159265358979323846));
        double next = phi + d;
        if (fabs(next) >= 3.14159265358979323846) /* crossed: interpolate */
            half = r.t[i - 1] + (r.t[i] - r.t[i - 1]) * (3.14159265358979323846 - fabs(phi)) /
                                    (fabs(next) - fabs(phi));
        phi = next;
        prev = ang;
    }
    print_message("rod of rings, B = %.6f: Jeffery's period %.6f T, evolve's %.6f T (%.1e)\n", B,
                  TJ, 2 * half, fabs(2 * half - TJ) / TJ);
    assert_true(B > 0.5 && B < 1.0);
    assert_true(fabs(2 * half - TJ) < 1e-5 * TJ); /* measured 4.7e-7 */
    bac_evolve_result_free(&r);
}

/* The same rod in the planar extension u = E (x, 0, -z) (--extension):
 * its axis at angle theta from x in the x-z plane turns as
 * d theta/dt = -B E sin 2 theta, so tan theta = tan theta_0 exp(-2 B E t),
 * and its centre at the origin stays there (the flow's stagnation point). */
static void test_extension(void **state)
{
    (void)state;
    bac_scene s;
    double B = rod_of_rings(&s), E = 0.5, th0 = 60.0 * 3.14159265358979323846 / 180.0;
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    o.grad[0] = E;
    o.grad[8] = -E;
    o.steps = 16;
    o.periods = 2.0;
    const double q0[4] = {cos(0.5 * th0), 0, -sin(0.5 * th0), 0}; /* x -> (cos, 0, sin) */
    bac_evolve_body b = at(&s, 0, 0, 0, q0);
    bac_evolve_result r;
    bac_err err;
    assert_int_equal(bac_evolve_run(&b, 1, &o, &r, &err), BAC_OK);
    double worst = 0.0, moved = 0.0, th = th0;
    const double ex[3] = {1, 0, 0};
    for (size_t i = 0; i < r.nrows; i++) {
        double a[3];
        bac_quat_rotate(r.pose[i].q, ex, a);
        th = atan2(a[2], a[0]);
        double law = atan(tan(th0) * exp(-2.0 * B * E * r.t[i]));
        worst = fmax(worst, fabs(th - law));
        for (int k = 0; k < 3; k++)
            moved = fmax(moved, fabs(r.pose[i].x[k]));
    }
    print_message("rod of rings in planar extension E = %.1f: theta %.1f -> %.2f deg, the law's "
                  "error %.1e rad; the centre moved %.1e L_c\n",
                  E, th0 * 180 / 3.14159265358979323846, th * 180 / 3.14159265358979323846,
                  worst, moved);
    assert_true(th < 0.5 * th0);
    assert_true(worst < 1e-6 && moved < 1e-12);
    bac_evolve_result_free(&r);
}

/* The cargo sphere (body sphere, R = 2 h at standard: 192 blobs of
 * radius 0.275 h): its drag and its spin under a torque give hydrodynamic
 * radii between R and R + a (Stokes: F = 6 pi R_h U, T = 8 pi R_r^3
 * Omega; measured 2.106 and 2.095 h), and in the shear u = G z e_x it
 * spins at G/2 (measured 0.99981 of it: its lattice is not quite
 * symmetric) and hardly moves. */
static void test_cargo_sphere(void **state)
{
    (void)state;
    bac_scene s;
    bac_scene_defaults(&s);
    set(&s, "body", "sphere");
    bac_err err;
    assert_int_equal(bac_scene_layout(&s, NULL, &err), BAC_OK);
    bac_body body;
    assert_int_equal(bac_body_init(&body, &s, &err), BAC_OK);
    size_t n = (size_t)bac_body_blobs(&body);
    double a = body.layout.blob_radius, R = 2.0, pos[3 * 256];
    assert_true(n == 192 && fabs(a - 0.275) < 1e-12);
    bac_body_shape(&body, 0.0, pos, NULL);
    bac_bodies *h = bac_bodies_new(n, 1, a, 1.0, &err);
    assert_non_null(h);
    const double PI = 3.14159265358979323846, shear[9] = {0, 0, 1, 0, 0, 0, 0, 0, 0};
    bac_bodies_body f = {.count = n, .force = {1, 0, 0}}, t = {.count = n, .torque = {0, 1, 0}},
                    g = {.count = n};
    assert_int_equal(bac_bodies_solve(h, n, pos, NULL, NULL, 1, &f, NULL, &err), BAC_OK);
    assert_int_equal(bac_bodies_solve(h, n, pos, NULL, NULL, 1, &t, NULL, &err), BAC_OK);
    assert_int_equal(bac_bodies_solve(h, n, pos, NULL, shear, 1, &g, NULL, &err), BAC_OK);
    double Rh = 1.0 / (6 * PI * f.U[0]), Rr = cbrt(1.0 / (8 * PI * t.Omega[1]));
    double drift = fabs(g.U[0]) + fabs(g.U[1]) + fabs(g.U[2]);
    print_message("cargo sphere R = %g h, %zu blobs of %.3f h: R_h %.4f h, R_rot %.4f h; in shear "
                  "Omega_y = %.6f G/2, drift %.1e G R\n",
                  R, n, a, Rh, Rr, g.Omega[1] / 0.5, drift / R);
    assert_true(Rh > R && Rh < R + a && Rr > R && Rr < R + a && fabs(Rh - Rr) < 0.01 * R);
    assert_true(fabs(g.Omega[1] / 0.5 - 1.0) < 1e-3 && drift < 1e-3 * R);
    bac_bodies_free(h);
    bac_body_free(&body);
}

static void test_refused(void **state)
{
    (void)state;
    bac_scene s;
    colony(&s, 0);
    bac_evolve_body b[1] = {at(&s, 0, 0, 0, ID)};
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    bac_evolve_result r;
    bac_err err;
    assert_int_equal(bac_evolve_run(b, 0, &o, &r, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "bodies must be 1 to 64, got 0"));
    o.steps = 1;
    assert_int_equal(bac_evolve_run(b, 1, &o, &r, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "steps must be in [2, 100000], got 1"));
    bac_evolve_opts_default(&o);
    b[0].start.q[0] = 0.0;
    assert_int_equal(bac_evolve_run(b, 1, &o, &r, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "not a rotation"));
    b[0].start.q[0] = 1.0;
    o.grad[0] = 1.0; /* a gradient with a trace: not incompressible */
    assert_int_equal(bac_evolve_run(b, 1, &o, &r, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "not incompressible"));
    o.grad[0] = 0.0;
    o.grad[6] = 1.0; /* u_z = x above the wall: not no-slip there */
    o.above_wall = 1;
    b[0].start.x[2] = 3.0;
    assert_int_equal(bac_evolve_run(b, 1, &o, &r, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "a shear along it"));
    o.grad[6] = 0.0;
    o.above_wall = 0;
    b[0].start.x[2] = 0.0;
    bac_evolve_body two[2] = {b[0], at(&s, 0.05, 0, 0, ID)}; /* one in the other */
    assert_int_equal(bac_evolve_run(two, 2, &o, &r, &err), BAC_EINPUT);
    print_message("overlapping: %s\n", err.msg);
    assert_non_null(strstr(err.msg, "at the start the bodies overlap: a gap of -"));
    assert_non_null(strstr(err.msg, "of body 1 and blob"));
    o.above_wall = 1;
    b[0].start.x[2] = 0.0; /* through the wall */
    assert_int_equal(bac_evolve_run(b, 1, &o, &r, &err), BAC_EINPUT);
    print_message("through the wall: %s\n", err.msg);
    assert_non_null(strstr(err.msg, "at the start: "));
    bac_evolve_result_free(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_straight_colony),
        cmocka_unit_test(test_turning_colony),
        cmocka_unit_test(test_lab_frame_equals_shortcut),
        cmocka_unit_test(test_frames),
        cmocka_unit_test(test_matrix_free_path),
        cmocka_unit_test(test_mirror_pair),
        cmocka_unit_test(test_far_pair),
        cmocka_unit_test(test_rotating_flow),
        cmocka_unit_test(test_wall_far),
        cmocka_unit_test(test_tracers),
        cmocka_unit_test(test_steric_wall),
        cmocka_unit_test(test_jeffery),
        cmocka_unit_test(test_extension),
        cmocka_unit_test(test_cargo_sphere),
        cmocka_unit_test(test_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
