/*
 * instant.c: the colony at any instant of a computed period, see instant.h.
 */
#include "period/instant.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "core/solver.h"
#include "model/body.h"

/* The mean lab velocity U_bar (L_c/T): U_swim along the mean axis e_z and
 * U_x across it (both from bac_period, exact for the spectral series, in
 * the period's one mean frame), so com(t) - U_bar t is periodic and can be
 * interpolated. */
static void drift(const bac_period *p, double *ux, double *uz)
{
    const double *ez = p->e_z, ex[2] = {p->e_z[1], -p->e_z[0]};
    *ux = p->U_swim * ez[0] + p->U_x * ex[0];
    *uz = p->U_swim * ez[1] + p->U_x * ex[1];
}

/* com(t) - U_bar t over the first period, prepared once (instant.h). */
typedef struct {
    double ux, uz;
    bac_trig x, z;
} com_interp;

static bac_status com_prepare(const bac_period *p, com_interp *ci, bac_err *err)
{
    int K = p->samples;
    drift(p, &ci->ux, &ci->uz);
    ci->x.a = ci->z.a = NULL;
    double *px = malloc(2 * (size_t)K * sizeof *px);
    if (!px)
        return bac_fail(err, BAC_ENOMEM, "instant: out of memory for %d samples", K);
    double *pz = px + K;
    for (int k = 0; k < K; k++) {
        px[k] = p->com_x[k] - ci->ux * p->t[k];
        pz[k] = p->com_z[k] - ci->uz * p->t[k];
    }
    bac_status st = bac_trig_prepare(&ci->x, K, px, err);
    if (!st && (st = bac_trig_prepare(&ci->z, K, pz, err)))
        bac_trig_free(&ci->x);
    free(px);
    return st;
}

/* A colony that turns by dtheta a period (docs/model.md section 9): the motion
 * of period n is that of the first one turned by n dtheta and moved to
 * where the earlier periods took it, com(t + n) = sum_{j<n} R(j dtheta) d +
 * R(n dtheta) com(t), d = com(T). Within the first period com(t) - d t is
 * interpolated (continuous over the wrap, not smooth: enough for pictures). */
static void com_turning(const bac_period *p, const com_interp *ci, double t, double *x,
                        double *z)
{
    const double ux = ci->ux, uz = ci->uz;
    double n = floor(t), tau = t - n;
    double cx = ux * tau + bac_trig_eval(&ci->x, tau), cz = uz * tau + bac_trig_eval(&ci->z, tau);
    /* R(phi) (x, z) = (cos x + sin z, -sin x + cos z), as the body frame turns */
    double ox = 0.0, oz = 0.0;
    for (long j = 0; j < (long)n; j++) {
        double c = cos(j * p->dtheta), s = sin(j * p->dtheta);
        ox += c * ux + s * uz;
        oz += -s * ux + c * uz;
    }
    double c = cos(n * p->dtheta), s = sin(n * p->dtheta);
    *x = ox + c * cx + s * cz;
    *z = oz - s * cx + c * cz;
}

static void com_at(const bac_period *p, const com_interp *ci, double t, double *x, double *z)
{
    if (p->dtheta != 0.0) {
        com_turning(p, ci, t, x, z);
        return;
    }
    *x = bac_trig_eval(&ci->x, t) + ci->ux * t;
    *z = bac_trig_eval(&ci->z, t) + ci->uz * t;
}

bac_status bac_instant_com_path(const bac_period *p, int n, const double *t, double *x,
                                double *z, bac_err *err)
{
    com_interp ci;
    bac_status st = com_prepare(p, &ci, err);
    if (st)
        return st;
    for (int i = 0; i < n; i++)
        com_at(p, &ci, t[i], &x[i], &z[i]);
    bac_trig_free(&ci.x);
    bac_trig_free(&ci.z);
    return BAC_OK;
}

/* theta(t) = dtheta t + a periodic part (0 drift under the mirror symmetry). */
double bac_instant_theta(const bac_period *p, double t)
{
    int K = p->samples;
    double tp = t - floor(t);
    if (p->dtheta == 0.0)
        return bac_trig_interp(K, p->theta, tp);
    double *th = malloc((size_t)K * sizeof *th);
    if (!th)
        return p->dtheta * t;
    for (int k = 0; k < K; k++)
        th[k] = p->theta[k] - p->dtheta * p->t[k];
    double v = bac_trig_interp(K, th, tp) + p->dtheta * t;
    free(th);
    return v;
}

void bac_instant_com(const bac_period *p, double t, double *x, double *z)
{
    if (bac_instant_com_path(p, 1, &t, x, z, NULL)) { /* no memory: the drift alone */
        double ux, uz;
        drift(p, &ux, &uz);
        *x = ux * t;
        *z = uz * t;
    }
}

void bac_instant_free(bac_instant *in)
{
    if (!in)
        return;
    free(in->pos);
    free(in->rod_x);
    free(in->kernel_copy);
    in->kernel_copy = NULL;
    in->pos = in->lambda = NULL;
    in->rod_x = in->rod_z = in->rod_ax = in->rod_az = NULL;
}

/* The instant's kernel, the body's (body.h), kept past the body: an
 * instance (a kernel with rows of its own, its data in the body's scene)
 * is copied with its data into memory the instant owns. */
static bac_status keep_kernel(const bac_body *col, bac_instant *out, bac_err *err)
{
    const bac_mobility *k = bac_body_kernel(col);
    out->kernel = k;
    if (!k || k != &col->kernel_inst)
        return BAC_OK;
    const size_t align = sizeof(max_align_t);
    const size_t head = (sizeof *k + align - 1) / align * align;
    unsigned char *mem = malloc(head + k->own_size);
    if (!mem)
        return bac_fail(err, BAC_ENOMEM, "instant: out of memory for kernel %s", k->name);
    bac_mobility *copy = (bac_mobility *)(void *)mem;
    *copy = *k;
    memcpy(mem + head, k->data, k->own_size);
    copy->data = mem + head;
    out->kernel_copy = mem;
    out->kernel = copy;
    return BAC_OK;
}

/* The body's solve at the instant (blobs at out->pos, velocities w): the
 * rigid motion r, the forces in the solver; a held body (the anchored
 * colony) by its constraint and kernel. */
static bac_status solve_instant(const bac_body *col, bac_solver *s, double *w,
                                bac_instant *out, bac_rigid *r, bac_err *err)
{
    const int nb = bac_body_blobs(col);
    const bac_constraint *con = bac_body_held(col);
    bac_status st = keep_kernel(col, out, err);
    if (st)
        return st;
    bac_solver_set_kernel(s, out->kernel);
    if (!con)
        return bac_solver_solve(s, (size_t)nb, out->pos, w, r, err);
    bac_blobs blobs = {.n = (size_t)nb, .pos = out->pos, .w = w};
    bac_solution sol;
    st = bac_solver_solve_with(s, con, &blobs, &sol, err);
    *r = sol.rigid;
    return st;
}

/* Body frame (h) to lab (L_c): rotate about e_y by theta, scale by L,
 * translate to the centre of mass (cx, cz): the blobs, their forces f and
 * the rods at body-frame x xr. */
static void to_lab(const bac_body *col, const double *f, const double *xr, double th,
                   double cx, double cz, bac_instant *out)
{
    const int nb = bac_body_blobs(col), N = col->scene.nrods;
    const double L = bac_body_length(col), c = cos(th), sn = sin(th);
    for (int b = 0; b < nb; b++) {
        double *q = out->pos + 3 * b, *l = out->lambda + 3 * b;
        double bx = q[0], by = q[1], bz = q[2];
        q[0] = cx + (c * bx + sn * bz) / L;
        q[1] = by / L;
        q[2] = cz + (-sn * bx + c * bz) / L;
        const double *fb = f + 3 * b;
        l[0] = (c * fb[0] + sn * fb[2]) / (L * L);
        l[1] = fb[1] / (L * L);
        l[2] = (-sn * fb[0] + c * fb[2]) / (L * L);
    }
    for (int n = 0; n < N; n++) {
        double bx = xr[n], bz = col->rod_z0 + n;
        out->rod_x[n] = cx + (c * bx + sn * bz) / L;
        out->rod_z[n] = cz + (-sn * bx + c * bz) / L;
        out->rod_ax[n] = c;
        out->rod_az[n] = -sn;
    }
}

bac_status bac_instant_at(const bac_scene *scene, const bac_period *p, double t,
                          bac_instant *out, bac_err *err)
{
    memset(out, 0, sizeof *out);
    bac_status st = bac_scene_require(scene, BAC_KIND_RODS, "instant", err);
    if (st)
        return st;
    bac_body col;
    if ((st = bac_body_init(&col, scene, err)))
        return st;
    const int N = scene->nrods, nb = bac_body_blobs(&col);
    const double L = bac_body_length(&col);
    out->pos = malloc(9 * (size_t)nb * sizeof *out->pos);
    out->rod_x = malloc(5 * (size_t)N * sizeof *out->rod_x);
    bac_solver *s = out->pos && out->rod_x
                        ? bac_solver_new((size_t)nb, col.layout.blob_radius, 1.0, err)
                        : NULL;
    if (!s) {
        bac_instant_free(out);
        bac_body_free(&col);
        return bac_fail(err, BAC_ENOMEM, "instant: out of memory for %d blobs", nb);
    }
    out->lambda = out->pos + 3 * nb;
    double *w = out->lambda + 3 * nb, *xr = out->rod_x + 4 * N;
    out->rod_z = out->rod_x + N;
    out->rod_ax = out->rod_z + N;
    out->rod_az = out->rod_ax + N;
    double tp = t - floor(t);
    bac_body_shape(&col, tp, out->pos, w);
    bac_rigid r;
    if ((st = solve_instant(&col, s, w, out, &r, err))) {
        bac_solver_free(s);
        bac_instant_free(out);
        bac_body_free(&col);
        return st;
    }
    /* a held body's lab frame is its body frame (no rotation, no drift) */
    double th = 0.0, cx = 0.0, cz = 0.0;
    if (!bac_body_held(&col)) {
        th = bac_instant_theta(p, t);
        bac_instant_com(p, t, &cx, &cz);
    }
    bac_body_rods(&col, tp, xr, NULL);
    to_lab(&col, bac_solver_forces(s), xr, th, cx, cz, out);
    double c = cos(th), sn = sin(th);
    out->t = t;
    out->theta = th;
    out->com_x = cx;
    out->com_z = cz;
    out->U[0] = (c * r.U[0] + sn * r.U[2]) / L;
    out->U[1] = (-sn * r.U[0] + c * r.U[2]) / L;
    out->Omega = r.Omega[1];
    out->nblobs = nb;
    out->blob_radius = col.layout.blob_radius / L;
    out->nrods = N;
    out->rod_length = bac_rods_of(scene)->aspect / L;
    out->rod_radius = 0.5 / L;
    bac_solver_free(s);
    bac_body_free(&col);
    return BAC_OK;
}
