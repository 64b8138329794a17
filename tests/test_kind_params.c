/*
 * test_kind_params.c: a kind owns its parameters (issue 22, item 1;
 * docs/hacking.md "Adding a kind").
 *
 * A throwaway body kind, the three-sphere swimmer of Najafi and
 * Golestanian (three blobs on a line, the two arms stretching and
 * shrinking out of phase), is defined in this one file with three
 * parameters of its own (arm, stroke, lag) and joins the registry with
 * one line (bac_body_kind_register in main). Nothing else in src/ knows
 * it. The tests check that its rows are rows of the one table (found by
 * name, defaults, range messages, flags, unused-parameter notes), that its
 * init makes an instance from them, and that the period it swims obeys
 * the laws of a three-sphere swimmer:
 *   - the scallop theorem: with lag 0 the stroke is reciprocal and the net
 *     speed is zero (to round-off: the samples' velocities are odd in t);
 *   - U(-lag) = -U(lag) (the mirror image of the stroke);
 *   - U ~ stroke^2 at small strokes (the leading order of the swimmer's
 *     speed is the product of the two arms' amplitudes).
 * The flagellum's wave-angle, the first real kind's own parameter, is
 * checked the same way through the table. A throwaway sliding law
 * (standing, with its own row mode) joins the same way, and a kernel
 * gets instances: two copies of one kernel's table with data of their own
 * (a factor on RPY), used in one process, give a free swimmer the same
 * kinematics and powers in the ratio of the factors. The same kernel,
 * registered with a row of its own (kernel-scale), gets its factor from
 * the scene through the instance the body makes; a constraint registered
 * with a row (tether-length) is checked for its row, block and instance.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <setjmp.h>
#include <cmocka.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/constraint.h"
#include "core/mobility.h"
#include "model/body.h"
#include "model/kinds.h"
#include "model/scene.h"
#include "model/sliding.h"
#include "period/period.h"

/* ---- the throwaway kind: this file and one registry line --------------- */

typedef struct {
    double arm;    /* rest length of each arm, h */
    double stroke; /* relative amplitude of each arm's change */
    double lag;    /* phase of the second arm behind the first, degrees */
} spheres_own;

static const bac_param spheres_rows[] = {
    {.name = "arm", .metavar = "L", .unit = "h", .type = BAC_PARAM_DOUBLE,
     .min = 1, .max = 100, .def = 4,
     .help = "three spheres: rest length of each arm",
     .offset = offsetof(spheres_own, arm)},
    {.name = "stroke", .metavar = "E", .unit = "1", .type = BAC_PARAM_DOUBLE,
     .min = 0, .max = 0.5, .max_open = 1, .def = 0.1,
     .help = "three spheres: relative amplitude of each arm's stroke",
     .offset = offsetof(spheres_own, stroke)},
    {.name = "lag", .metavar = "PHI", .unit = "deg", .type = BAC_PARAM_DOUBLE,
     .min = -180, .max = 180, .def = 90,
     .help = "three spheres: phase lag of the second arm",
     .offset = offsetof(spheres_own, lag)},
    {.name = NULL},
};

extern const bac_body_kind spheres_kind;

/* The instance: what init makes from the parameters (radians, h). */
typedef struct {
    double arm, amp, lag_rad;
} spheres_state;

static int inits, releases;

static bac_status spheres_layout(const bac_scene *scene, bac_layout *layout, bac_err *err)
{
    (void)scene;
    (void)err;
    if (layout) {
        memset(layout, 0, sizeof *layout);
        layout->blobs_per_rod = 3;
        layout->blob_radius = 0.5;
        layout->rings = 3;
        layout->ring_blobs = 1;
    }
    return BAC_OK;
}

static bac_status spheres_init(bac_body *self, const bac_scene *scene, bac_err *err)
{
    const spheres_own *own = bac_scene_block(scene, &spheres_kind);
    if (own->arm * (1.0 - own->stroke) < 1.0)
        return bac_fail(err, BAC_EINPUT, "three spheres: arm %g with stroke %g: the spheres touch",
                        own->arm, own->stroke);
    spheres_state *s = malloc(sizeof *s);
    if (!s)
        return bac_fail(err, BAC_ENOMEM, "three spheres: out of memory");
    s->arm = own->arm;
    s->amp = own->stroke * own->arm;
    s->lag_rad = own->lag * M_PI / 180.0;
    self->state = s;
    inits++;
    return BAC_OK;
}

static void spheres_release(bac_body *self)
{
    free(self->state);
    releases++;
}

static int spheres_samples(const bac_scene *scene, const bac_layout *layout)
{
    (void)scene;
    (void)layout;
    return 64;
}

static int spheres_blobs(const bac_body *self)
{
    (void)self;
    return 3;
}

static double spheres_length(const bac_body *self)
{
    return 2.0 * ((const spheres_state *)self->state)->arm;
}

/* Spheres at z = -(L + A cos 2 pi t), 0, L + A cos(2 pi t - lag): along
 * e_z, the direction U_swim is measured in (docs/model.md section 5). */
static void spheres_shape(const bac_body *self, double t, double *pos, double *w)
{
    const spheres_state *s = self->state;
    double a1 = 2 * M_PI * t, a2 = 2 * M_PI * t - s->lag_rad;
    memset(pos, 0, 9 * sizeof *pos);
    pos[2] = -(s->arm + s->amp * cos(a1));
    pos[8] = s->arm + s->amp * cos(a2);
    if (w) {
        memset(w, 0, 9 * sizeof *w);
        w[2] = 2 * M_PI * s->amp * sin(a1);
        w[8] = -2 * M_PI * s->amp * sin(a2);
    }
}

static void spheres_describe(const bac_scene *scene, char *buf, size_t cap)
{
    const spheres_own *own = bac_scene_block(scene, &spheres_kind);
    snprintf(buf, cap, "three spheres, arms %g h, stroke %g, lag %g deg", own->arm, own->stroke,
             own->lag);
}

const bac_body_kind spheres_kind = {
    .name = "spheres",
    .help = "three spheres on a line, the arms stroking out of phase",
    .own = spheres_rows,
    .own_size = sizeof(spheres_own),
    .layout = spheres_layout,
    .init = spheres_init,
    .release = spheres_release,
    .samples = spheres_samples,
    .blobs = spheres_blobs,
    .block = spheres_blobs,
    .length = spheres_length,
    .shape = spheres_shape,
    .describe = spheres_describe,
    .blobs_where = "in all",
};

/* ---- a throwaway sliding law with a parameter of its own ----------------- */

/* A standing wave L_n = A sin(2 pi t) cos(pi q (n - 1/2) / (N - 1)) of mode
 * q (n = 1..N-1): every interface slides in phase, so the stroke goes
 * back and forth along one path. */
typedef struct {
    int mode;
} standing_own;

static const bac_param standing_rows[] = {
    {.name = "mode", .metavar = "Q", .unit = "1", .type = BAC_PARAM_INT,
     .min = 0, .max = 10, .def = 1,
     .help = "standing law: the mode q of the standing wave",
     .offset = offsetof(standing_own, mode)},
    {.name = NULL},
};

extern const bac_sliding_kind standing_law;

static bac_status standing_init(bac_sliding *self, const bac_scene *scene, bac_err *err)
{
    (void)err;
    const standing_own *own = bac_scene_block(scene, &standing_law);
    double *q = malloc(sizeof *q);
    if (!q)
        return bac_fail(err, BAC_ENOMEM, "standing: out of memory");
    *q = own->mode;
    self->data = q;
    return BAC_OK;
}

static void standing_eval(const bac_sliding *self, double t, double *L, double *dL)
{
    double q = *(const double *)self->data, m = self->interfaces;
    for (int n = 0; n < self->interfaces; n++) {
        double c = self->amplitude * cos(M_PI * q * (n + 0.5) / m);
        if (L)
            L[n] = c * sin(2 * M_PI * t);
        if (dL)
            dL[n] = c * 2 * M_PI * cos(2 * M_PI * t);
    }
}

static void standing_release(bac_sliding *self) { free(self->data); }

static double standing_peak(const bac_sliding *self) { return self->amplitude; }

const bac_sliding_kind standing_law = {
    .name = "standing",
    .help = "a standing wave of mode q",
    .flags = BAC_SLIDING_HALF_ANTISYMMETRIC,
    .own = standing_rows,
    .own_size = sizeof(standing_own),
    .init = standing_init,
    .eval = standing_eval,
    .release = standing_release,
    .peak = standing_peak,
};

/* ---- a kernel with instance data ----------------------------------------- */

/* RPY times a factor s, the instance's data: the mobility of a fluid of
 * viscosity mu / s. Its methods read s through self->data; the base
 * kernel is the registry's default. It declares s as a row of its own
 * (kernel-scale) and joins the kernels' registry in main, so a solve with
 * the registered table gets an instance whose data is the row's block in
 * the body's scene (body.h); a copy given data of its own by the caller
 * is an instance already and is used as it is. */
typedef struct {
    double scale;
} scaled_own;

static const bac_param scaled_rows[] = {
    {.name = "kernel-scale", .metavar = "S", .unit = "1", .type = BAC_PARAM_DOUBLE,
     .min = 0, .max = 100, .min_open = 1, .def = 1,
     .help = "scaled kernel: the factor on RPY (the fluid's viscosity mu / S)",
     .offset = offsetof(scaled_own, scale)},
    {.name = NULL},
};

static double scale_of(const bac_mobility *self)
{
    return ((const scaled_own *)self->data)->scale;
}

static void scaled_pair(const bac_mobility *self, const double ri[3], const double rj[3],
                        double a, double mu, double m[9])
{
    const bac_mobility *base = bac_mobility_default();
    base->pair(base, ri, rj, a, mu, m);
    for (int k = 0; k < 9; k++)
        m[k] *= scale_of(self);
}

static void scale_block(double *mat, size_t rows, size_t ld, double s)
{
    for (size_t j = 0; j < rows; j++)
        for (size_t i = 0; i < rows; i++)
            mat[j * ld + i] *= s;
}

static void scaled_assemble(const bac_mobility *self, size_t n, const double *pos, double a,
                            double mu, double *mat, size_t ld)
{
    const bac_mobility *base = bac_mobility_default();
    base->assemble(base, n, pos, a, mu, mat, ld);
    scale_block(mat, 3 * n, ld, scale_of(self));
}

static void scaled_assemble_planar(const bac_mobility *self, size_t n, const double *pos,
                                   double a, double mu, double *mat, size_t ld)
{
    const bac_mobility *base = bac_mobility_default();
    base->assemble_planar(base, n, pos, a, mu, mat, ld);
    scale_block(mat, 2 * n, ld, scale_of(self));
}

static const bac_mobility scaled_kind = {
    .name = "scaled",
    .help = "RPY times the instance's factor",
    .flags = BAC_MOB_TRANSLATION_INVARIANT | BAC_MOB_KEEPS_PLANE_Y0 | BAC_MOB_ALWAYS_SPD,
    .pair = scaled_pair,
    .assemble = scaled_assemble,
    .assemble_planar = scaled_assemble_planar,
    .own = scaled_rows,
    .own_size = sizeof(scaled_own),
};

/* ---- a constraint with a row of its own ---------------------------------- */

/* A free swimmer (the default constraint's methods) with a row, tether-length,
 * that its methods do not read: what is tested is the registration, the
 * row's place and owner, its block in the scene and the instance a body
 * whose kind names the constraint gets (its data: that block), not an
 * effect on the solve. */
typedef struct {
    double length;
} tether_own;

static const bac_param tether_rows[] = {
    {.name = "tether-length", .metavar = "L", .unit = "h", .type = BAC_PARAM_DOUBLE,
     .min = 0, .max = 1000, .def = 10,
     .help = "tether constraint: the tether's length",
     .offset = offsetof(tether_own, length)},
    {.name = NULL},
};

static bac_constraint tether; /* the free constraint's methods, filled in main */
static bac_body_kind tethered_spheres; /* the spheres, held by the tether: main */

/* ---- helpers ------------------------------------------------------------ */

static void set(bac_scene *s, const char *name, const char *text)
{
    bac_err err;
    const bac_param *p = bac_param_find(name);
    assert_non_null(p);
    if (bac_scene_set(s, p, text, &err)) {
        print_error("%s = %s: %s\n", name, text, err.msg);
        fail();
    }
}

static bac_scene spheres(const char *stroke, const char *lag)
{
    bac_scene s;
    bac_scene_defaults(&s);
    set(&s, "body", "spheres");
    set(&s, "stroke", stroke);
    set(&s, "lag", lag);
    return s;
}

static double u_swim(const bac_scene *s)
{
    bac_period_opts o;
    bac_period_opts_default(&o);
    bac_period p;
    bac_err err;
    if (bac_period_compute(s, &o, &p, &err)) {
        print_error("%s\n", err.msg);
        fail();
    }
    double u = p.U_swim;
    bac_period_free(&p);
    return u;
}

/* ---- the table ---------------------------------------------------------- */

/* The kind's rows are rows of the one table, after the row that chooses
 * the body, with the kind as their owner; the scene holds their defaults
 * in the kind's block, and bac_scene_set writes there. */
static void test_rows_in_the_table(void **state)
{
    (void)state;
    size_t n = 0;
    const bac_param *table = bac_params(&n);
    size_t body = n, arm = n;
    for (size_t i = 0; i < n; i++) {
        if (strcmp(table[i].name, "body") == 0)
            body = i;
        if (strcmp(table[i].name, "arm") == 0)
            arm = i;
    }
    assert_true(body < n && arm < n && arm > body);
    const bac_param *p = bac_param_find("arm");
    assert_ptr_equal(p, &table[arm]);
    assert_ptr_equal(bac_param_owner(p), &spheres_kind);
    assert_null(bac_param_owner(bac_param_find("nrods")));
    assert_string_equal(p->unit, "h");
    /* the body row's words come from the registry, the new kind among them */
    assert_non_null(strstr(bac_param_find("body")->choices, "spheres"));

    bac_scene s;
    bac_scene_defaults(&s);
    const spheres_own *own = bac_scene_block(&s, &spheres_kind);
    assert_non_null(own);
    assert_true(own->arm == 4.0 && own->stroke == 0.1 && own->lag == 90.0);
    set(&s, "arm", "6.5");
    set(&s, "lag", "-30");
    own = bac_scene_block(&s, &spheres_kind);
    assert_true(own->arm == 6.5 && own->lag == -30.0);
    assert_true(bac_scene_value(&s, p) == 6.5);
    assert_true(bac_scene_given(&s, "arm"));
    /* a copy of the scene carries the kind's parameters */
    bac_scene copy = s;
    assert_true(((const spheres_own *)bac_scene_block(&copy, &spheres_kind))->arm == 6.5);
    /* a kind without own rows has no block */
    assert_null(bac_scene_block(&s, bac_body_kind_at(0)));
}

/* Range checks and messages come from the kind's rows. */
static void test_range_messages(void **state)
{
    (void)state;
    bac_scene s;
    bac_scene_defaults(&s);
    bac_err err;
    assert_int_equal(bac_scene_set(&s, bac_param_find("arm"), "0.5", &err), BAC_EINPUT);
    assert_string_equal(err.msg, "arm must be >= 1, got 0.5");
    assert_int_equal(bac_scene_set(&s, bac_param_find("stroke"), "0.5", &err), BAC_EINPUT);
    assert_string_equal(err.msg, "stroke must be < 0.5, got 0.5");
    assert_int_equal(bac_scene_set(&s, bac_param_find("lag"), "x", &err), BAC_EINPUT);
    assert_string_equal(err.msg, "lag: not a number: 'x'");
    /* a library user's scene filled by hand is checked by the same rows */
    set(&s, "body", "spheres");
    ((spheres_own *)bac_scene_block_mut(&s, &spheres_kind))->stroke = 0.7;
    bac_layout layout;
    assert_int_equal(bac_scene_layout(&s, &layout, &err), BAC_EINPUT);
    assert_string_equal(err.msg, "stroke must be < 0.5, got 0.7");
}

/* The flags that give a scene name the kind's parameters that differ from
 * the defaults; one given to another kind is noted as unused. */
static void test_flags_and_unused(void **state)
{
    (void)state;
    bac_scene s = spheres("0.2", "90");
    char buf[512];
    bac_scene_flags(&s, buf, sizeof buf);
    assert_non_null(strstr(buf, " --stroke 0.2"));
    assert_null(strstr(buf, "--lag"));
    bac_scene_unused(&s, buf, sizeof buf);
    assert_string_equal(buf, "");

    bac_scene c;
    bac_scene_defaults(&c);
    set(&c, "arm", "5");
    set(&c, "wave-angle", "30");
    bac_scene_unused(&c, buf, sizeof buf);
    assert_string_equal(buf, "--wave-angle, --arm");
}

/* The instance: init makes it from the parameters, bac_body_free releases
 * it, and an init that refuses the parameters leaves nothing behind. */
static void test_instance(void **state)
{
    (void)state;
    bac_scene s = spheres("0.1", "90");
    set(&s, "arm", "3");
    bac_body b;
    bac_err err;
    int i0 = inits, r0 = releases;
    assert_int_equal(bac_body_init(&b, &s, &err), BAC_OK);
    assert_int_equal(inits, i0 + 1);
    const spheres_state *st = b.state;
    assert_true(st->arm == 3.0 && fabs(st->amp - 0.3) < 1e-15);
    assert_true(bac_body_length(&b) == 6.0);
    bac_body_free(&b);
    assert_int_equal(releases, r0 + 1);

    set(&s, "arm", "1.5");
    set(&s, "stroke", "0.4");
    assert_int_equal(bac_body_init(&b, &s, &err), BAC_EINPUT);
    assert_string_equal(err.msg, "three spheres: arm 1.5 with stroke 0.4: the spheres touch");
    assert_int_equal(releases, r0 + 1);
}

/* The period it swims. Measured here (64 samples, RPY, a = h/2, arms 4 h):
 * U(lag 90) = 1.228e-3 L_c/T; U(lag 0) = 2e-19 (the scallop theorem: the
 * tolerance is 1e-14 of U(90), round-off of 64 terms); U(-90) + U(90) =
 * 1.9e-17 (tolerance 1e-12 of U(90)); U(0.1) / U(0.05) = 4.0215 and
 * U(0.05) / U(0.025) = 4.0054: U = c stroke^2 (1 + d stroke^2), the
 * ratios' distance from 4 shrinking fourfold with each halving (4.02
 * measured; 3.8 to 4.2 accepted) and the second within 1e-2 of 4. */
static void test_three_sphere_laws(void **state)
{
    (void)state;
    bac_scene s = spheres("0.1", "90");
    double u90 = u_swim(&s), u0, um90, u_half;
    s = spheres("0.1", "0");
    u0 = u_swim(&s);
    s = spheres("0.1", "-90");
    um90 = u_swim(&s);
    s = spheres("0.05", "90");
    u_half = u_swim(&s);
    s = spheres("0.025", "90");
    double u_quarter = u_swim(&s);
    print_message("three spheres: U(lag 90) = %.6e, U(0) = %.1e, U(-90) + U(90) = %.1e, "
                  "U(0.1) / U(0.05) = %.6f, U(0.05) / U(0.025) = %.6f\n",
                  u90, u0, um90 + u90, u90 / u_half, u_half / u_quarter);
    assert_true(fabs(u90) > 1e-4);
    assert_true(fabs(u0) < 1e-14 * fabs(u90));
    assert_true(fabs(um90 + u90) < 1e-12 * fabs(u90));
    double r1 = u90 / u_half - 4.0, r2 = u_half / u_quarter - 4.0;
    assert_true(fabs(r2) < 1e-2);
    assert_true(r1 / r2 > 3.8 && r1 / r2 < 4.2);
}

/* The flagellum's wave-angle is its own row too: the table finds it after
 * the body row, the default is in the flagellum's block, and the summary
 * text of its scene says it. */
static void test_flagellum_wave_angle(void **state)
{
    (void)state;
    const bac_param *p = bac_param_find("wave-angle");
    assert_non_null(p);
    const bac_body_kind *owner = bac_param_owner(p);
    assert_non_null(owner);
    assert_true(bac_body_kind_uses(owner, "wave-angle"));
    bac_scene s;
    bac_scene_defaults(&s);
    assert_true(bac_scene_value(&s, p) == 45.0);
    set(&s, "body", "flagellum");
    set(&s, "wave-angle", "30");
    char buf[256];
    owner->describe(&s, buf, sizeof buf);
    assert_non_null(strstr(buf, "psi0 = 30 deg"));
}

/* A sliding law's own row follows the sliding-law row; the colony's law
 * reads it; and the standing stroke, reciprocal, swims nowhere: measured
 * (N = 6, mode 1) U_swim = -8e-18 against |U(t)| up to 2.1 L_c/T, the
 * tolerance 1e-12 of the largest sample speed (the round-off test of
 * docs/commands.md). Mode 2 is symmetric about the mid-plane and does
 * not move along e_z at any instant (|U(t)| ~ 1e-15), so mode 1. */
static void test_sliding_law_own_row(void **state)
{
    (void)state;
    size_t n = 0;
    const bac_param *table = bac_params(&n);
    const bac_param *mode = bac_param_find("mode");
    assert_non_null(mode);
    assert_ptr_equal(bac_param_owner(mode), &standing_law);
    /* among the laws' rows: after the sliding-law row, before the wall's */
    size_t law = n, wall = n;
    for (size_t i = 0; i < n; i++) {
        if (strcmp(table[i].name, "sliding-law") == 0)
            law = i;
        if (strcmp(table[i].name, "wall") == 0)
            wall = i;
    }
    assert_true(law < (size_t)(mode - table) && (size_t)(mode - table) < wall);

    bac_scene s;
    bac_scene_defaults(&s);
    set(&s, "nrods", "6");
    set(&s, "sliding-law", "standing");
    set(&s, "mode", "1");
    bac_body b;
    bac_err err;
    assert_int_equal(bac_body_init(&b, &s, &err), BAC_OK);
    double L[5];
    bac_sliding_eval(&b.law, 0.25, L, NULL);
    double A = bac_sliding_of(&s)->amplitude * bac_rods_of(&s)->aspect;
    for (int k = 0; k < 5; k++)
        assert_true(fabs(L[k] - A * cos(M_PI * (k + 0.5) / 5)) < 1e-14 * A);
    bac_body_free(&b);

    bac_period_opts o;
    bac_period_opts_default(&o);
    bac_period p;
    assert_int_equal(bac_period_compute(&s, &o, &p, &err), BAC_OK);
    double umax = 0;
    for (int k = 0; k < p.samples; k++)
        umax = fmax(umax, hypot(p.Ux[k], p.Uz[k]));
    print_message("standing law, mode 1: U_swim = %.1e, largest |U(t)| = %.2e\n", p.U_swim,
                  umax);
    assert_true(umax > 1e-4);
    assert_true(fabs(p.U_swim) < 1e-12 * umax);
    bac_period_free(&p);
}

/* Two instances of one kernel, each with its own data, in one process: a
 * free swimmer's kinematics do not depend on the viscosity (the velocities
 * are those of the shape's change), its power does, as mu. With M times s
 * (mu / s): U_swim, eta and Omega_max equal, P_swim divided by s. Measured
 * (N = 6, s = 2 and 0.5, dense solver): relative differences ~1e-15 in U
 * and in s P; tolerance 1e-12. */
static void test_kernel_instances(void **state)
{
    (void)state;
    static const double two = 2.0, half = 0.5;
    bac_mobility k2 = scaled_kind, k_half = scaled_kind;
    k2.data = &two;
    k_half.data = &half;
    bac_scene s;
    bac_scene_defaults(&s);
    set(&s, "nrods", "6");
    bac_period_opts o;
    bac_period_opts_default(&o);
    bac_period p[3];
    bac_err err;
    const bac_mobility *kernels[3] = {NULL, &k2, &k_half};
    for (int i = 0; i < 3; i++) {
        o.kernel = kernels[i];
        assert_int_equal(bac_period_compute(&s, &o, &p[i], &err), BAC_OK);
    }
    const double scale[3] = {1.0, 2.0, 0.5};
    for (int i = 1; i < 3; i++) {
        double du = fabs(p[i].U_swim - p[0].U_swim) / fabs(p[0].U_swim);
        double dp = fabs(scale[i] * p[i].P_swim - p[0].P_swim) / p[0].P_swim;
        print_message("kernel x %g: U_swim off by %.1e, s P_swim off by %.1e\n", scale[i], du,
                      dp);
        assert_true(du < 1e-12 && dp < 1e-12);
        assert_true(fabs(p[i].eta - p[0].eta) < 1e-12 * p[0].eta);
        assert_true(fabs(p[i].Omega_max - p[0].Omega_max) < 1e-12 * p[0].Omega_max);
    }
    for (int i = 0; i < 3; i++)
        bac_period_free(&p[i]);
}

/* A registered kernel's own row is a row of the one table, after every
 * common row, owned by the kernel; a period computed with the registered
 * table reads its factor from the scene (the instance the body makes):
 * with kernel-scale 2, U_swim as with RPY and 2 P_swim = P_swim(RPY), to
 * 1e-12 as test_kernel_instances measured (~1e-15). */
static void test_kernel_own_row(void **state)
{
    (void)state;
    size_t n = 0;
    const bac_param *table = bac_params(&n);
    const bac_param *p = bac_param_find("kernel-scale");
    assert_non_null(p);
    assert_ptr_equal(bac_param_owner(p), &scaled_kind);
    for (size_t i = 0; i < n; i++)
        if (bac_param_owner(&table[i]) == NULL)
            assert_true(i < (size_t)(p - table));
    assert_ptr_equal(bac_mobility_find("scaled"), &scaled_kind);
    assert_ptr_equal(bac_mobility_at(bac_mobility_count() - 1), &scaled_kind);
    char names[256];
    bac_mobility_names(names, sizeof names, "|", "|");
    assert_non_null(strstr(names, "|scaled"));

    bac_scene s;
    bac_scene_defaults(&s);
    set(&s, "nrods", "6");
    const scaled_own *own = bac_scene_block(&s, &scaled_kind);
    assert_non_null(own);
    assert_true(own->scale == 1.0);
    bac_err err;
    assert_int_equal(bac_scene_set(&s, p, "0", &err), BAC_EINPUT);
    assert_string_equal(err.msg, "kernel-scale must be > 0, got 0");
    bac_period_opts o;
    bac_period_opts_default(&o);
    bac_period p0, p2;
    assert_int_equal(bac_period_compute(&s, &o, &p0, &err), BAC_OK);
    set(&s, "kernel-scale", "2");
    assert_true(((const scaled_own *)bac_scene_block(&s, &scaled_kind))->scale == 2.0);
    o.kernel = bac_mobility_find("scaled");
    assert_int_equal(bac_period_compute(&s, &o, &p2, &err), BAC_OK);
    double du = fabs(p2.U_swim - p0.U_swim) / fabs(p0.U_swim);
    double dp = fabs(2.0 * p2.P_swim - p0.P_swim) / p0.P_swim;
    print_message("registered kernel, kernel-scale 2: U_swim off by %.1e, 2 P_swim off by "
                  "%.1e\n", du, dp);
    assert_true(du < 1e-12 && dp < 1e-12);
    bac_period_free(&p0);
    bac_period_free(&p2);
}

/* A registered constraint's own row follows the kernels' rows; a body whose
 * kind names the constraint gets an instance of it whose data is the row's
 * block in the body's scene; the registered table itself carries none. */
static void test_constraint_own_row(void **state)
{
    (void)state;
    const bac_param *p = bac_param_find("tether-length");
    assert_non_null(p);
    assert_ptr_equal(bac_param_owner(p), &tether);
    assert_true(p > bac_param_find("kernel-scale"));
    assert_ptr_equal(bac_constraint_find("tether"), &tether);
    assert_ptr_equal(bac_constraint_at(bac_constraint_count() - 1), &tether);
    bac_scene s;
    bac_scene_defaults(&s);
    assert_true(((const tether_own *)bac_scene_block(&s, &tether))->length == 10.0);
    set(&s, "body", "spheres-tethered");
    set(&s, "tether-length", "3.5");
    bac_body b;
    bac_err err;
    assert_int_equal(bac_body_init(&b, &s, &err), BAC_OK);
    const bac_constraint *con = bac_body_constraint(&b);
    assert_non_null(con);
    assert_true(con != &tether && tether.data == NULL);
    assert_string_equal(con->name, "tether");
    assert_ptr_equal(con->data, bac_scene_block(&b.scene, &tether));
    assert_true(((const tether_own *)con->data)->length == 3.5);
    assert_null(bac_body_held(&b)); /* a free swimmer's flags */
    bac_body_free(&b);
}

/* The registries of kernels and constraints are bounded: a child process
 * registers kernels until one is refused, with words, before its first
 * scene (the child's exit status: how many it took). */
static void test_kernel_registry_full(void **state)
{
    (void)state;
    int fd[2];
    assert_int_equal(pipe(fd), 0);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        close(fd[0]);
        static bac_mobility k[64];
        static char name[64][16];
        bac_err err = {0};
        int i = 0;
        for (; i < 64; i++) {
            snprintf(name[i], sizeof name[i], "extra%d", i);
            k[i] = scaled_kind;
            k[i].name = name[i];
            if (bac_mobility_register(&k[i], &err))
                break;
        }
        ssize_t w = write(fd[1], err.msg, strlen(err.msg));
        (void)w;
        _exit(i);
    }
    close(fd[1]);
    char out[512] = "";
    ssize_t got = read(fd[0], out, sizeof out - 1);
    out[got > 0 ? got : 0] = '\0';
    close(fd[0]);
    int status = 0;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    assert_true(WIFEXITED(status));
    print_message("kernels registered in the child: %d more (%s)\n", WEXITSTATUS(status), out);
    assert_true(WEXITSTATUS(status) > 0 && WEXITSTATUS(status) < 64);
    assert_non_null(strstr(out, "the registry holds"));
}

/* A duplicate name is refused (main tries it, before the first scene). */
static bac_status dup_kernel, dup_constraint;
static char dup_kernel_msg[BAC_ERR_LEN], dup_constraint_msg[BAC_ERR_LEN];

static void test_duplicate_names(void **state)
{
    (void)state;
    assert_int_equal(dup_kernel, BAC_EINPUT);
    assert_string_equal(dup_kernel_msg, "kernel scaled: the name is taken");
    assert_int_equal(dup_constraint, BAC_EINPUT);
    assert_string_equal(dup_constraint_msg, "constraint free: the name is taken");
}

/* The room of a scene is checked where the table is built (scene.h): a
 * kind with more rows than bac_scene.given has bits, or a block larger
 * than bac_scene.kinds, stops a child process with the assertion that
 * names it. Runs first, before this process builds its own table. */
static void room_child(int rows, size_t size, int fd)
{
    static bac_body_kind big;
    bac_param *r = calloc((size_t)rows + 1, sizeof *r);
    for (int i = 0; i < rows; i++)
        r[i] = (bac_param){.name = "big", .unit = "1", .type = BAC_PARAM_DOUBLE, .max = 1};
    big = spheres_kind;
    big.name = "big";
    big.own = r;
    big.own_size = size;
    dup2(fd, 2);
    bac_err err;
    if (bac_body_kind_register(&big, &err))
        _exit(3);
    size_t n;
    bac_params(&n);
    _exit(0); /* the table was built: the room was not checked */
}

static void expect_room_refused(int rows, size_t size, const char *words)
{
    int fd[2];
    assert_int_equal(pipe(fd), 0);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        close(fd[0]);
        room_child(rows, size, fd[1]);
    }
    close(fd[1]);
    char out[2048] = "";
    size_t got = 0;
    ssize_t k;
    while ((k = read(fd[0], out + got, sizeof out - 1 - got)) > 0)
        got += (size_t)k;
    out[got] = '\0';
    close(fd[0]);
    int status = 0;
    assert_int_equal(waitpid(pid, &status, 0), pid);
    print_message("%d rows, %zu bytes: %s", rows, size,
                  WIFSIGNALED(status) ? strsignal(WTERMSIG(status)) : "exit");
    print_message(" (%s)\n", strstr(out, words) ? words : "?");
    assert_true(WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT);
    assert_non_null(strstr(out, words));
}

static void test_room_is_checked(void **state)
{
    (void)state;
    expect_room_refused(BAC_SCENE_PARAMS_MAX, sizeof(double),
                        "more parameters than bac_scene.given holds");
    expect_room_refused(1, BAC_SCENE_KINDS_BYTES + 1, "the kinds' parameters pass bac_scene.kinds");
}

/* Kinds that name the same rows share one block: the travelling-wave laws'
 * waveform is one row, after sliding-law, owned by the first of them, and
 * every law naming those rows reads the scene's one waveform. */
static void test_shared_rows(void **state)
{
    (void)state;
    bac_scene s;
    bac_scene_defaults(&s);
    set(&s, "waveform", "1:1:0,2:0.25:30");
    const bac_sliding_kind *first = bac_sliding_kind_at(bac_sliding_kind_default());
    assert_non_null(first->own);
    const void *block = bac_scene_block(&s, first);
    assert_ptr_equal(block, bac_scene_waveform(&s));
    assert_ptr_equal(bac_param_owner(bac_param_find("waveform")), first);
    int sharing = 0;
    for (int k = 0; bac_sliding_kind_at(k); k++) {
        const bac_sliding_kind *law = bac_sliding_kind_at(k);
        if (law->own != first->own)
            continue;
        sharing++;
        assert_ptr_equal(bac_scene_block(&s, law), block);
    }
    assert_true(sharing >= 2); /* wave and tapered */
    assert_int_equal(bac_scene_waveform(&s)->n, 2);
    assert_true(bac_scene_waveform(&s)->c[1] == 0.25);
    size_t n = 0, count = 0;
    const bac_param *t = bac_params(&n);
    for (size_t i = 0; i < n; i++)
        count += strcmp(t[i].name, "waveform") == 0;
    assert_int_equal(count, 1);
}

/* The shared row sets (the rods', the sliding's): their rows keep the
 * places the common table gives them (the order of --help and of every
 * recorded command), they are no kind's own, and each is a block of its
 * own in the scene, apart from the kinds' blocks and from each other. */
static void test_row_sets(void **state)
{
    (void)state;
    static const char *const order[] = {"nrods", "aspect", "nlambda", "amplitude", "samples",
                                        "blobs-per-rod", "blob-radius", "blob-spacing",
                                        "rod-model", "ring-blobs", "quality", "body"};
    size_t n = 0;
    const bac_param *t = bac_params(&n);
    assert_true(n > 12);
    for (size_t i = 0; i < 12; i++)
        assert_string_equal(t[i].name, order[i]);
    const bac_param *law = bac_param_find("sliding-law");
    assert_string_equal(law[1].name, "waveform"); /* the law's rows after the law */
    assert_null(bac_param_owner(bac_param_find("aspect")));
    assert_null(bac_param_owner(law));
    bac_scene s;
    bac_scene_defaults(&s);
    assert_true(bac_rods_of(&s)->aspect == 8.7 && bac_sliding_of(&s)->amplitude == 0.84);
    set(&s, "aspect", "12.5");
    set(&s, "rod-model", "rings");
    set(&s, "ring-blobs", "9");
    set(&s, "amplitude", "0.3");
    set(&s, "sliding-law", "tapered");
    set(&s, "waveform", "1:1:0,3:0.5:10");
    set(&s, "wall-gap", "2.5");
    const bac_scene c = s; /* a copy carries every block */
    const bac_rod_params *r = bac_rods_of(&c);
    const bac_sliding_params *sl = bac_sliding_of(&c);
    assert_ptr_equal(r, bac_scene_set_block(&c, &bac_rod_set));
    assert_true(r->aspect == 12.5 && r->rod_model == BAC_ROD_RINGS && r->ring_blobs == 9);
    assert_true(sl->amplitude == 0.3 && sl->sliding_table == NULL);
    assert_string_equal(bac_sliding_kind_at(sl->sliding_law)->name, "tapered");
    assert_true(bac_scene_waveform(&c)->n == 2 && bac_scene_get(&c, "wall-gap") == 2.5);
    assert_true(bac_scene_get(&c, "aspect") == 12.5 && bac_scene_get(&c, "amplitude") == 0.3);
    /* apart: the blocks do not overlap */
    const char *rb = (const char *)r, *sb = (const char *)sl;
    assert_true(rb + sizeof *r <= sb || sb + sizeof *sl <= rb);
    bac_rods_of(&s)->aspect = 3.0; /* the mutable accessor writes the scene's */
    assert_true(bac_scene_get(&s, "aspect") == 3.0 && bac_rods_of(&c)->aspect == 12.5);
}

/* Too late: the table is built, the registry is fixed. */
static void test_register_after_first_scene(void **state)
{
    (void)state;
    static const bac_body_kind late = {.name = "late"};
    bac_err err;
    assert_int_equal(bac_body_kind_register(&late, &err), BAC_EINPUT);
    assert_string_equal(err.msg, "body kind late: registered after the first scene was made");
    static const bac_mobility late_kernel = {.name = "late"};
    assert_int_equal(bac_mobility_register(&late_kernel, &err), BAC_EINPUT);
    assert_string_equal(err.msg, "kernel late: registered after the first scene was made");
    assert_null(bac_mobility_find("late"));
    static const bac_constraint late_con = {.name = "late"};
    assert_int_equal(bac_constraint_register(&late_con, &err), BAC_EINPUT);
    assert_string_equal(err.msg, "constraint late: registered after the first scene was made");
    assert_null(bac_constraint_find("late"));
}

/* The lines of main that make and register the tether and its body. */
static bac_status register_tether(bac_err *err)
{
    const bac_constraint *free_con = bac_constraint_default();
    tether = *free_con;
    tether.name = "tether";
    tether.help = "a free swimmer with a tether-length row";
    tether.own = tether_rows;
    tether.own_size = sizeof(tether_own);
    tethered_spheres = spheres_kind;
    tethered_spheres.name = "spheres-tethered";
    tethered_spheres.constraint = "tether";
    bac_status st = bac_constraint_register(&tether, err);
    return st ? st : bac_body_kind_register(&tethered_spheres, err);
}

static void try_duplicates(void)
{
    bac_err err = {0};
    static bac_mobility again;
    again = scaled_kind;
    dup_kernel = bac_mobility_register(&again, &err);
    snprintf(dup_kernel_msg, sizeof dup_kernel_msg, "%s", err.msg);
    static bac_constraint free_again;
    free_again = *bac_constraint_default();
    dup_constraint = bac_constraint_register(&free_again, &err);
    snprintf(dup_constraint_msg, sizeof dup_constraint_msg, "%s", err.msg);
}

int main(void)
{
    bac_err err;
    /* the one registry line of each throwaway kind */
    if (bac_body_kind_register(&spheres_kind, &err) ||
        bac_sliding_kind_register(&standing_law, &err) ||
        bac_mobility_register(&scaled_kind, &err) || register_tether(&err)) {
        fprintf(stderr, "%s\n", err.msg);
        return 1;
    }
    try_duplicates();
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_room_is_checked), /* first: before this process's table */
        cmocka_unit_test(test_kernel_registry_full), /* so is this */
        cmocka_unit_test(test_rows_in_the_table),
        cmocka_unit_test(test_range_messages),
        cmocka_unit_test(test_flags_and_unused),
        cmocka_unit_test(test_instance),
        cmocka_unit_test(test_three_sphere_laws),
        cmocka_unit_test(test_flagellum_wave_angle),
        cmocka_unit_test(test_sliding_law_own_row),
        cmocka_unit_test(test_kernel_instances),
        cmocka_unit_test(test_kernel_own_row),
        cmocka_unit_test(test_constraint_own_row),
        cmocka_unit_test(test_duplicate_names),
        cmocka_unit_test(test_shared_rows),
        cmocka_unit_test(test_row_sets),
        cmocka_unit_test(test_register_after_first_scene),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
