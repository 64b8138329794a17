/*
 * body.c: a body made from a scene through its kind, see body.h.
 */
#include "model/body.h"

#include "core/solver.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;


const bac_body_kind *bac_scene_body_kind(const bac_scene *scene)
{
    const bac_body_kind *kind = bac_scene_kind(scene);
    return kind ? kind : bac_body_kind_at(scene->body);
}

/* |a + s b| over n values at stride 1, largest. */
static double worst(int n, const double *a, const double *b, double sign)
{
    double m = 0.0;
    for (int i = 0; i < n; i++)
        m = fmax(m, fabs(a[i] + sign * b[i]));
    return m;
}

static double largest(int n, const double *a)
{
    double m = 0.0;
    for (int i = 0; i < n; i++)
        m = fmax(m, fabs(a[i]));
    return m;
}

/* Shape at t + 1/2 against the mirror x' -> -x' of the shape at t: for a
 * body of rods the rod centres and velocities change sign; otherwise every
 * blob's x and w_x change sign and the other components stay. Returns the
 * largest mismatch relative to the body's size, or -1 without memory. */
static double mirror_mismatch(const bac_body *self)
{
    int rods = bac_body_has(self, BAC_KIND_RODS);
    int n = rods ? self->scene.nrods : 3 * bac_body_blobs(self);
    double *buf = malloc(4 * (size_t)n * sizeof *buf);
    if (!buf)
        return -1.0;
    double *x0 = buf, *v0 = buf + n, *x1 = buf + 2 * n, *v1 = buf + 3 * n;
    double bad = 0.0, size = 0.0, speed = 0.0;
    for (int c = 0; c < BAC_SYMMETRY_CHECKS; c++) {
        double t = bac_symmetry_instants[c];
        if (rods) {
            bac_body_rods(self, t, x0, v0);
            bac_body_rods(self, t + 0.5, x1, v1);
            bad = fmax(bad, worst(n, x0, x1, 1.0) + worst(n, v0, v1, 1.0) / (2.0 * PI));
        } else {
            bac_body_shape(self, t, x0, v0);
            bac_body_shape(self, t + 0.5, x1, v1);
            for (int i = 0; i < n; i++) {
                double s = i % 3 == 0 ? 1.0 : -1.0; /* x flips, y and z stay */
                bad = fmax(bad, fabs(x0[i] + s * x1[i]) + fabs(v0[i] + s * v1[i]) / (2.0 * PI));
            }
        }
        size = fmax(size, largest(n, x0));
        speed = fmax(speed, largest(n, v0) / (2.0 * PI));
    }
    free(buf);
    double scale = fmax(size, speed);
    return scale > 0.0 ? bad / scale : bad;
}

static bac_status verify_mirror(bac_body *self, bac_err *err)
{
    int declared = (self->kind->flags & BAC_KIND_HALF_MIRROR) &&
                   (!self->law.kind || bac_sliding_half_antisymmetric(&self->law));
    if (!declared)
        return BAC_OK;
    double m = mirror_mismatch(self);
    if (m < 0.0)
        return bac_fail(err, BAC_ENOMEM, "body: out of memory checking its symmetry");
    if (m > BAC_SYMMETRY_TOL)
        return bac_fail(err, BAC_EINPUT,
                        "body %s declares the half-period mirror symmetry, but its shape at "
                        "t + T/2 differs from the mirror image by %.3g of its size",
                        self->kind->name, m);
    self->half_mirror = 1;
    return BAC_OK;
}

/* Whether a kernel's or constraint's rows call for an instance: it
 * declares some and carries no data of its own. */
static int wants_instance(const struct bac_param *own, const void *data)
{
    return own && own->name && !data;
}

/* The body's instance of kernel k (its data the block of k's rows in the
 * body's scene), or k itself when it needs none. */
static bac_status kernel_instance(bac_body *self, const bac_mobility *k,
                                  const bac_mobility **out, bac_err *err)
{
    *out = k;
    if (!k || !wants_instance(k->own, k->data))
        return BAC_OK;
    const void *data = bac_scene_block(&self->scene, k);
    if (!data)
        return bac_fail(err, BAC_EINPUT,
                        "kernel %s: has parameters but is not registered "
                        "(bac_mobility_register before the first scene)",
                        k->name);
    self->kernel_inst = *k;
    self->kernel_inst.data = data;
    *out = &self->kernel_inst;
    return BAC_OK;
}

/* The instances of the constraint and the kernel the body's kind names
 * (registered: their rows are in every scene). */
static bac_status make_instances(bac_body *self, bac_err *err)
{
    const char *cn = self->kind->constraint, *kn = self->kind->kernel;
    const bac_constraint *con = cn ? bac_constraint_find(cn) : NULL;
    if (con && wants_instance(con->own, con->data)) {
        self->constraint_inst = *con;
        self->constraint_inst.data = bac_scene_block(&self->scene, con);
    }
    const bac_mobility *k;
    return kernel_instance(self, kn ? bac_mobility_find(kn) : NULL, &k, err);
}

bac_status bac_body_init(bac_body *self, const bac_scene *scene, bac_err *err)
{
    memset(self, 0, sizeof *self);
    bac_status st = bac_scene_layout(scene, &self->layout, err);
    if (st)
        return st;
    self->kind = bac_scene_body_kind(scene);
    self->scene = *scene;
    self->rod_z0 = -0.5 * (scene->nrods - 1);
    if ((st = make_instances(self, err)))
        return st;
    if (self->kind->init && (st = self->kind->init(self, scene, err))) {
        bac_body_free(self);
        return st;
    }
    if ((st = verify_mirror(self, err)))
        bac_body_free(self);
    return st;
}

bac_status bac_body_set_law(bac_body *self, const bac_sliding_kind *kind, bac_err *err)
{
    if (!self->law.kind)
        return bac_fail(err, BAC_EINPUT, "body %s has no sliding law to replace",
                        self->kind->name);
    bac_sliding law;
    bac_status st = bac_sliding_init_kind(&law, kind, &self->scene, err);
    if (st)
        return st;
    bac_sliding_free(&self->law);
    self->law = law;
    self->half_mirror = 0;
    return verify_mirror(self, err);
}

void bac_body_free(bac_body *self)
{
    if (!self)
        return;
    bac_sliding_free(&self->law);
    if (self->kind && self->kind->release && self->state)
        self->kind->release(self);
    self->state = NULL;
}

const void *bac_body_own(const bac_body *self) { return bac_scene_block(&self->scene, self->kind); }

int bac_body_blobs(const bac_body *self) { return self->kind->blobs(self); }

int bac_body_block(const bac_body *self) { return self->kind->block(self); }

int bac_body_samples(const bac_body *self)
{
    if (self->scene.samples > 0)
        return self->scene.samples;
    return self->kind->samples(&self->scene, &self->layout);
}

double bac_body_length(const bac_body *self) { return self->kind->length(self); }

void bac_body_shape(const bac_body *self, double t, double *pos, double *w)
{
    self->kind->shape(self, t, pos, w);
}

void bac_body_rods(const bac_body *self, double t, double *x, double *v)
{
    if (self->kind->rods) {
        self->kind->rods(self, t, x, v);
        return;
    }
    for (int n = 0; n < self->scene.nrods; n++) {
        if (x)
            x[n] = 0.0;
        if (v)
            v[n] = 0.0;
    }
}

int bac_body_has(const bac_body *self, unsigned flags)
{
    return (self->kind->flags & flags) == flags;
}

void bac_body_rod_loads(const bac_body *self, double t, const double *pos,
                        const double *lambda, double *loads)
{
    const int N = self->scene.nrods, nb = self->layout.blobs_per_rod;
    size_t first[N + 1]; /* N <= 1000 by the parameter table */
    double centre[3 * N], x[N], F[3 * N], T[3 * N];
    bac_body_rods(self, t, x, NULL);
    for (int n = 0; n <= N; n++)
        first[n] = (size_t)n * (size_t)nb;
    for (int n = 0; n < N; n++) {
        centre[3 * n] = x[n];
        centre[3 * n + 1] = 0.0;
        centre[3 * n + 2] = self->rod_z0 + n;
    }
    bac_blobs blobs = {.n = (size_t)N * (size_t)nb, .pos = pos, .nrods = (size_t)N,
                       .rod_first = first, .rod_centre = centre};
    bac_blobs_rod_forces(&blobs, lambda, F, T);
    for (int n = 0; n < N; n++) {
        loads[3 * n] = F[3 * n];
        loads[3 * n + 1] = F[3 * n + 2];
        loads[3 * n + 2] = T[3 * n + 1];
    }
}

void bac_body_place_rods(const bac_body *self, const double *xr, const double *vr, double *pos,
                         double *w)
{
    const int N = self->scene.nrods, nb = self->layout.blobs_per_rod;
    for (int n = 0; n < N; n++) {
        double z = self->rod_z0 + n;
        for (int i = 0; i < nb; i++) {
            int b = n * nb + i;
            double rel[3];
            bac_rod_blob(&self->layout, i, rel);
            pos[3 * b] = xr[n] + rel[0];
            pos[3 * b + 1] = rel[1];
            pos[3 * b + 2] = z + rel[2];
            if (w) {
                w[3 * b] = vr[n];
                w[3 * b + 1] = 0.0;
                w[3 * b + 2] = 0.0;
            }
        }
    }
}

const bac_constraint *bac_body_held(const bac_body *self)
{
    const bac_constraint *con = bac_body_constraint(self);
    return con && !(con->flags & BAC_CON_RIGID_MOTION) ? con : NULL;
}

bac_status bac_body_solve_kernel(bac_body *self, const bac_mobility *asked,
                                 const bac_mobility **kernel, bac_err *err)
{
    *kernel = asked;
    if (self->kind->kernel) {
        const bac_mobility *need = bac_body_kernel(self);
        const char *kn = self->kind->kernel;
        if (!need)
            return bac_fail(err, BAC_EINPUT, "kernel %s is not built in", kn);
        if (asked && asked != need && asked != bac_mobility_find(kn))
            return bac_fail(err, BAC_EINPUT, "kernel: this body needs the %s kernel, not %s",
                            kn, asked->name);
        *kernel = need;
    } else if (asked && (asked->flags & BAC_MOB_HALF_SPACE)) {
        return bac_fail(err, BAC_EINPUT,
                        "kernel %s: only for a body above its wall (the anchored colony, "
                        "--wall)",
                        asked->name);
    } else {
        return kernel_instance(self, asked, kernel, err);
    }
    return BAC_OK;
}

const bac_constraint *bac_body_constraint(const bac_body *self)
{
    if (self->constraint_inst.name)
        return &self->constraint_inst;
    return self->kind->constraint ? bac_constraint_find(self->kind->constraint) : NULL;
}

const bac_mobility *bac_body_kernel(const bac_body *self)
{
    if (!self->kind->kernel)
        return NULL;
    return self->kernel_inst.name ? &self->kernel_inst : bac_mobility_find(self->kind->kernel);
}

bac_status bac_scene_require(const bac_scene *scene, unsigned flags, const char *what,
                             bac_err *err)
{
    const bac_body_kind *kind = bac_scene_body_kind(scene);
    if (kind && (kind->flags & flags) == flags)
        return BAC_OK;
    char names[256] = "";
    for (int i = 0; bac_body_kind_at(i); i++) {
        const bac_body_kind *k = bac_body_kind_at(i);
        if ((k->flags & flags) != flags)
            continue;
        if (names[0])
            strncat(names, ", ", sizeof names - strlen(names) - 1);
        strncat(names, "the ", sizeof names - strlen(names) - 1);
        strncat(names, k->name, sizeof names - strlen(names) - 1);
    }
    return bac_fail(err, BAC_EINPUT, "%s: body %s is not supported, only %s", what,
                    kind ? kind->name : "?", names);
}
