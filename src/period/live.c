/*
 * live.c: the colony stepped one sample at a time, see live.h.
 *
 * Lab-frame state for drawing: theta and the centre of mass advance by the
 * trapezoidal rule between consecutive samples (the view's smooth motion);
 * the period's reported numbers come from bac_period_finish_samples, the
 * same spectral analysis as `bacillaria run`, once the K-th sample is in.
 * The lab frame is not reset at period ends, so the trail is continuous.
 *
 * A held body (live.h) is solved as period.c's solve_range solves it: the
 * body's constraint and kernel through bac_solver_solve_with, then
 * bac_sample_take and bac_sample_take_held fill the raw sample, and
 * bac_period_finish_samples dispatches to the held finish. Nothing moves,
 * so the lab-frame stepping is skipped; the free colony's path is the one
 * it always was.
 *
 * Each sample's rod loads are kept (bac_body_rod_loads, as period.c keeps
 * them), so the finished period has the forces between cells (S_max,
 * S_rms: period.h) that `bacillaria run` reports, free or held.
 */
#include "period/live.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/bac_clock.h"
#include "core/solver.h"
#include "model/body.h"
#include "period/period_held.h"
#include "period/period_samples.h"

struct bac_live {
    bac_scene scene;
    bac_body body;
    double length;   /* L_c, h */
    bac_solver *solver;
    const bac_constraint *held; /* the constraint of a held body, else NULL (free) */
    int K, nblobs, unknowns;
    int k;           /* next sample */
    int periods;
    double t;        /* running time of the last solved sample */
    double theta, com_x, com_z; /* lab, internal units (h) */
    double last_vx, last_vz, last_om; /* lab velocity and rate at the last sample */
    int have_last;
    bac_sample *raw; /* K: this period's samples */
    double *omega, *uz; /* K: series for the view (output units) */
    double *q, *power;  /* K: a held body's Q(t_j), P(t_j) (output units) */
    double *loads;   /* 3 nrods K: the rods' loads on the fluid (bac_body_rod_loads),
                        for the forces between cells as run reports them */
    double *pos;     /* 6 nblobs: positions and w */
    double *xr;      /* nrods: rod centres x' */
    double step_seconds;
    bac_period period; /* the last completed period */
    int have_period;
};

bac_live *bac_live_new(const bac_scene *scene, const bac_period_opts *opts, bac_err *err)
{
    bac_live *l = calloc(1, sizeof *l);
    if (!l) {
        bac_fail(err, BAC_ENOMEM, "live: out of memory");
        return NULL;
    }
    l->scene = *scene;
    if (bac_scene_require(scene, BAC_KIND_RODS, "live", err) ||
        bac_body_init(&l->body, scene, err)) {
        free(l);
        return NULL;
    }
    /* the body's kernel, as bac_period_compute_body takes it (body.h) */
    const bac_mobility *kernel;
    if (bac_body_solve_kernel(&l->body, opts ? opts->kernel : NULL, &kernel, err)) {
        bac_body_free(&l->body);
        free(l);
        return NULL;
    }
    l->held = bac_body_held(&l->body);
    l->length = bac_body_length(&l->body);
    l->K = bac_body_samples(&l->body);
    l->nblobs = bac_body_blobs(&l->body);
    int flat = l->body.layout.model == BAC_ROD_LINE && (!opts || opts->path != BAC_PATH_3D);
    l->unknowns = (flat ? 2 : 3) * l->nblobs;
    l->solver = bac_solver_new((size_t)l->nblobs, l->body.layout.blob_radius, 1.0, err);
    l->raw = calloc((size_t)l->K, sizeof *l->raw);
    l->omega = calloc(4 * (size_t)l->K, sizeof *l->omega);
    l->pos = malloc(6 * (size_t)l->nblobs * sizeof *l->pos);
    l->xr = malloc((size_t)scene->nrods * sizeof *l->xr);
    l->loads = malloc(3 * (size_t)scene->nrods * (size_t)l->K * sizeof *l->loads);
    if (!l->solver || !l->raw || !l->omega || !l->pos || !l->xr || !l->loads) {
        if (l->solver)
            bac_fail(err, BAC_ENOMEM, "live: out of memory for %d blobs", l->nblobs);
        bac_live_free(l);
        return NULL;
    }
    l->uz = l->omega + l->K;
    l->q = l->uz + l->K;
    l->power = l->q + l->K;
    if (opts) {
        bac_solver_set_path(l->solver, opts->path);
        if (opts->solver == BAC_SOLVER_ITERATIVE)
            bac_solver_set_method(l->solver, BAC_METHOD_ITERATIVE, opts->tol);
    }
    if (opts || kernel)
        bac_solver_set_kernel(l->solver, kernel);
    bac_solver_set_blocks(l->solver, bac_body_block(&l->body));
    bac_body_rods(&l->body, 0.0, l->xr, NULL);
    return l;
}

void bac_live_free(bac_live *self)
{
    if (!self)
        return;
    bac_solver_free(self->solver);
    free(self->raw);
    free(self->omega);
    free(self->pos);
    free(self->xr);
    free(self->loads);
    bac_body_free(&self->body);
    if (self->have_period)
        bac_period_free(&self->period);
    free(self);
}

/* A free body's lab frame: a trapezoidal step from the last sample to s
 * (internal units). */
static void step_lab(bac_live *self, const bac_sample *s)
{
    double c = cos(self->theta), sn = sin(self->theta);
    double vx = c * s->Ux + sn * s->Uz, vz = -sn * s->Ux + c * s->Uz;
    if (self->have_last) {
        double dt = 1.0 / self->K;
        self->theta += 0.5 * (self->last_om + s->Om) * dt;
        /* re-rotate with the new angle for the end point of the step */
        c = cos(self->theta);
        sn = sin(self->theta);
        vx = c * s->Ux + sn * s->Uz;
        vz = -sn * s->Ux + c * s->Uz;
        self->com_x += 0.5 * (self->last_vx + vx) * dt;
        self->com_z += 0.5 * (self->last_vz + vz) * dt;
        self->t += dt;
    }
    self->last_vx = vx;
    self->last_vz = vz;
    self->last_om = s->Om;
    self->have_last = 1;
}

bac_status bac_live_step(bac_live *self, bac_err *err)
{
    double t0 = bac_clock_seconds();
    const int K = self->K;
    const double L = self->length;
    double tk = (double)self->k / K;
    double *w = self->pos + 3 * self->nblobs;
    bac_body_shape(&self->body, tk, self->pos, w);
    bac_rigid r;
    bac_status st;
    if (self->held) {
        bac_blobs blobs = {.n = (size_t)self->nblobs, .pos = self->pos, .w = w};
        bac_solution sol;
        st = bac_solver_solve_with(self->solver, self->held, &blobs, &sol, err);
        r = sol.rigid;
    } else {
        st = bac_solver_solve(self->solver, (size_t)self->nblobs, self->pos, w, &r, err);
    }
    if (st)
        return st;
    bac_sample *s = &self->raw[self->k];
    bac_sample_take(s, &r);
    self->omega[self->k] = s->Om;
    self->uz[self->k] = s->Uz / L;
    if (self->held) {
        /* nothing moves: the lab frame is the wall's, the running time the
         * sample's */
        bac_sample_take_held(s, (size_t)self->nblobs, self->pos, bac_solver_forces(self->solver));
        self->q[self->k] = bac_sample_flux(s, L);
        self->power[self->k] = s->P / (L * L * L);
        self->unknowns = (r.planar ? 2 : 3) * self->nblobs;
        self->t = self->periods + tk;
    } else {
        step_lab(self, s);
    }
    bac_body_rod_loads(&self->body, tk, self->pos, bac_solver_forces(self->solver),
                       self->loads + 3 * (size_t)self->scene.nrods * self->k);
    bac_body_rods(&self->body, tk, self->xr, NULL);

    if (++self->k == K) {
        bac_period p = {0};
        st = bac_period_finish_samples(&self->body, K, self->raw, self->loads, &p, err);
        if (st)
            return st;
        p.blobs = self->nblobs;
        p.unknowns = self->unknowns;
        p.solves = K;
        p.planar = r.planar;
        p.threads = 1;
        p.parallel = BAC_PAR_BLAS;
        p.method = r.iterations > 0 ? BAC_METHOD_ITERATIVE : BAC_METHOD_DENSE;
        p.mixed = r.mixed;
        if (self->have_period)
            bac_period_free(&self->period);
        self->period = p;
        self->have_period = 1;
        self->periods++;
        self->k = 0;
    }
    self->step_seconds = bac_clock_seconds() - t0;
    return BAC_OK;
}

void bac_live_get(const bac_live *self, bac_live_state *o)
{
    const double L = self->length;
    memset(o, 0, sizeof *o);
    o->k = self->k;
    o->K = self->K;
    o->periods = self->periods;
    o->t = self->t;
    o->theta = self->theta;
    o->com_x = self->com_x / L;
    o->com_z = self->com_z / L;
    int last = (self->k + self->K - 1) % self->K;
    o->Ux = self->raw[last].Ux / L;
    o->Uz = self->raw[last].Uz / L;
    o->Omega = self->raw[last].Om;
    o->step_seconds = self->step_seconds;
    o->nrods = self->scene.nrods;
    o->blobs = self->nblobs;
    o->layout = self->body.layout;
    o->unknowns = self->unknowns;
    o->have_period = self->have_period;
    if (self->have_period) {
        const bac_period *p = &self->period;
        o->U_swim = p->U_swim;
        o->U1_swim = p->U1_swim;
        o->U2_swim = p->U2_swim;
        o->eta = p->eta;
        o->Omega_max = p->Omega_max;
        o->P_swim = p->P_swim;
        o->dtheta = p->dtheta;
        o->U_swim_roundoff = p->U_swim_roundoff;
        o->U1_swim_roundoff = p->U1_swim_roundoff;
        o->U2_swim_roundoff = p->U2_swim_roundoff;
        o->eta_roundoff = p->eta_roundoff;
        o->dtheta_roundoff = p->dtheta_roundoff;
    }
    if (self->held) {
        o->held = 1;
        const bac_sample *s = &self->raw[last];
        o->Q = self->q[last];
        o->P = self->power[last];
        o->F_anchor_x = -s->Fx / (L * L); /* the anchor holds the opposite */
        o->F_anchor_z = -s->Fz / (L * L);
        if (self->have_period) {
            const bac_period *p = &self->period;
            o->Q_mean = p->Q_mean;
            o->Q_amplitude = p->Q_amplitude;
            o->epsilon = p->epsilon;
            o->F_anchor_max = p->F_anchor_max;
            o->T_anchor_max = p->T_anchor_max;
        }
    }
}

const double *bac_live_omega(const bac_live *self) { return self->omega; }

const double *bac_live_uz(const bac_live *self) { return self->uz; }

const double *bac_live_q(const bac_live *self) { return self->q; }

const double *bac_live_power(const bac_live *self) { return self->power; }

void bac_live_rods(const bac_live *self, double *x, double *z, double *ax, double *az)
{
    const int N = self->scene.nrods;
    const double L = self->length;
    if (self->held) {
        for (int n = 0; n < N; n++) {
            x[n] = self->xr[n] / L;
            z[n] = (self->body.rod_z0 + n) / L;
            ax[n] = 1.0;
            az[n] = 0.0;
        }
        return;
    }
    double c = cos(self->theta), sn = sin(self->theta);
    for (int n = 0; n < N; n++) {
        double bx = self->xr[n], bz = n - 0.5 * (N - 1); /* body frame, h */
        x[n] = (self->com_x + c * bx + sn * bz) / L;
        z[n] = (self->com_z - sn * bx + c * bz) / L;
        ax[n] = c; /* the rod axis e'_x in the lab */
        az[n] = -sn;
    }
}

const bac_period *bac_live_period(const bac_live *self)
{
    return self->have_period ? &self->period : NULL;
}
