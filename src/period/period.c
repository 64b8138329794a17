/*
 * period.c: the period analysis of docs/model.md section 5, see period.h.
 *
 * Internal units: h = 1, T = 1, mu = 1; the summary and the time series are
 * converted to L_c, the body's length scale (bac_body_length: N h for both
 * bodies), at the end: velocities and lengths / L_c, power / L_c^3.
 */
#include "period/period.h"

#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "core/bac_clock.h"
#include "model/body.h"
#include "period/cell_forces.h"
#include "model/frame.h"
#include "period/period_held.h"
#include "period/period_samples.h"


void bac_period_opts_default(bac_period_opts *opts)
{
    memset(opts, 0, sizeof *opts);
}

void bac_period_free(bac_period *p)
{
    if (!p)
        return;
    double **arrs[] = {&p->t,    &p->Ux,   &p->Uz,   &p->Omega,     &p->theta,
                       &p->com_x, &p->com_z, &p->U1x, &p->U1z,       &p->MUOx,
                       &p->MUOz, &p->gamma_dot, &p->P, &p->Q, &p->F_anchor_x,
                       &p->F_anchor_z, &p->T_anchor};
    for (size_t i = 0; i < sizeof arrs / sizeof arrs[0]; i++) {
        free(*arrs[i]);
        *arrs[i] = NULL;
    }
    free(p->S_x); /* S_z and S_M share its block */
    p->S_x = p->S_z = p->S_M = NULL;
    p->forces = 0;
}

double bac_physical_memory(void)
{
    long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    return pages > 0 && size > 0 ? (double)pages * (double)size : 0.0;
}

/* The least of b and a positive limit v (0 or less: none). */
static double least(double b, double v)
{
    return v > 0 && (b <= 0 || v < b) ? v : b;
}

double bac_memory_budget(void)
{
    double b = bac_physical_memory();
    struct rlimit rl;
    if (getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY)
        b = least(b, (double)rl.rlim_cur);
    if (getrlimit(RLIMIT_DATA, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY)
        b = least(b, (double)rl.rlim_cur);
    /* cgroup v2 (memory.max) or v1 (memory.limit_in_bytes) */
    const char *files[] = {"/sys/fs/cgroup/memory.max",
                           "/sys/fs/cgroup/memory/memory.limit_in_bytes"};
    for (int i = 0; i < 2; i++) {
        FILE *f = fopen(files[i], "r");
        if (!f)
            continue;
        double v = 0;
        if (fscanf(f, "%lf", &v) == 1 && v > 0 && v < 1e18)
            b = least(b, v);
        fclose(f);
    }
    return b;
}

/* ---- the solves -------------------------------------------------------- */

typedef bac_sample sample;

void bac_sample_take(bac_sample *s, const bac_rigid *r)
{
    s->Ux = r->U[0];
    s->Uz = r->U[2];
    s->Om = r->Omega[1];
    s->U1x = r->U1[0];
    s->U1z = r->U1[2];
    s->MUOx = r->M_UOmega[0 * 3 + 1];
    s->MUOz = r->M_UOmega[2 * 3 + 1];
    s->P = r->power;
    s->Rxx = r->R[0 * 6 + 0];
    s->Rxz = r->R[0 * 6 + 2];
    s->Rzz = r->R[2 * 6 + 2];
}

void bac_sample_take_held(bac_sample *s, size_t n, const double *pos, const double *lambda)
{
    double qz = 0.0, fx = 0.0, fz = 0.0, ty = 0.0;
    for (size_t b = 0; b < n; b++) {
        const double *r = pos + 3 * b, *l = lambda + 3 * b;
        qz += r[2] * l[0];
        fx += l[0];
        fz += l[2];
        ty += r[2] * l[0] - r[0] * l[2]; /* (r x lambda)_y */
    }
    s->Qz = qz;
    s->Fx = fx;
    s->Fz = fz;
    s->Ty = ty;
}

typedef struct {
    const bac_body *body;
    const bac_constraint *constraint; /* NULL: free (bac_solver_solve) */
    int K, nsolve, nblobs;
    bac_path path;
    const bac_mobility *kernel;
    bac_method method;
    double tol;
    int block;
    long iterations; /* summed over solves */
    int mixed;
    int iterations_max;
    void (*progress)(void *ctx, int done, int total);
    void *progress_ctx;
    int done;        /* solves finished, for progress */
    sample *out;
    double *loads; /* 3 nrods a sample (bac_body_rod_loads), or NULL */
    int planar; /* and of all samples */
    bac_status st;
    bac_err err;
} solve_job;

/* Solve samples k = first, first + stride, ... with one solver. */
static void solve_range(solve_job *job, int first, int stride)
{
    bac_err err;
    bac_solver *s = bac_solver_new((size_t)job->nblobs,
                                   job->body->layout.blob_radius, 1.0, &err);
    double *pos = malloc(6 * (size_t)job->nblobs * sizeof *pos);
    bac_status st = BAC_OK;
    if (!s || !pos) {
        st = s ? bac_fail(&err, BAC_ENOMEM, "period: out of memory for %d blobs",
                          job->nblobs)
               : BAC_ENOMEM; /* bac_solver_new filled err */
    } else {
        bac_solver_set_path(s, job->path);
        bac_solver_set_kernel(s, job->kernel);
        bac_solver_set_method(s, job->method, job->tol);
        bac_solver_set_blocks(s, job->block);
        double *w = pos + 3 * job->nblobs;
        for (int k = first; k < job->nsolve; k += stride) {
            int failed;
#pragma omp atomic read
            failed = job->st;
            if (failed)
                break;
            bac_rigid r;
            bac_body_shape(job->body, (double)k / job->K, pos, w);
            if (job->constraint) {
                bac_blobs blobs = {.n = (size_t)job->nblobs, .pos = pos, .w = w};
                bac_solution sol;
                st = bac_solver_solve_with(s, job->constraint, &blobs, &sol, &err);
                r = sol.rigid;
            } else {
                st = bac_solver_solve(s, (size_t)job->nblobs, pos, w, &r, &err);
            }
            if (st)
                break;
            bac_sample_take(&job->out[k], &r);
            if (job->constraint)
                bac_sample_take_held(&job->out[k], (size_t)job->nblobs, pos,
                                     bac_solver_forces(s));
            if (job->loads)
                bac_body_rod_loads(job->body, (double)k / job->K, pos, bac_solver_forces(s),
                                   job->loads + 3 * (size_t)job->body->scene.nrods * k);
            if (job->progress) {
#pragma omp critical(bac_period_progress)
                {
                    job->done++;
                    job->progress(job->progress_ctx, job->done, job->nsolve);
                }
            }
#pragma omp atomic
            job->iterations += r.iterations;
#pragma omp critical(bac_period_iter)
            if (r.iterations > job->iterations_max)
                job->iterations_max = r.iterations;
            if (!r.planar) {
#pragma omp atomic write
                job->planar = 0;
            }
            if (r.mixed) {
#pragma omp atomic write
                job->mixed = 1;
            }
        }
    }
    if (st) {
#pragma omp critical(bac_period_err)
        if (!job->st) {
            job->err = err;
            job->st = st;
        }
    }
    free(pos);
    bac_solver_free(s);
}

static bac_status alloc_series(bac_period *p, int K, bac_err *err)
{
    double **arrs[] = {&p->t,    &p->Ux,   &p->Uz,   &p->Omega,     &p->theta,
                       &p->com_x, &p->com_z, &p->U1x, &p->U1z,       &p->MUOx,
                       &p->MUOz, &p->gamma_dot, &p->P};
    for (size_t i = 0; i < sizeof arrs / sizeof arrs[0]; i++) {
        *arrs[i] = calloc((size_t)K, sizeof(double));
        if (!*arrs[i]) {
            bac_period_free(p);
            return bac_fail(err, BAC_ENOMEM, "period: out of memory for %d samples", K);
        }
    }
    return BAC_OK;
}

/* Period means and the centre of mass, internal units (h, T). */
typedef struct {
    double Ub[2], U1b[2], U2b[2]; /* mean lab velocity, subproblems 1 and 2 */
    double Rl[3];                 /* <R^FU>_lab: xx, xz, zz */
    double Pm;                    /* mean power */
    double ez[2];                 /* the mean frame's e_z */
} means;

/* No net rotation (the mirror symmetry holds, so dtheta = 0): every
 * integrand is periodic, the sample mean is the trapezoidal rule and the
 * centre of mass is the spectral integral of the lab velocity. */
static void means_periodic(int K, const bac_sample *raw, bac_period *out, double *Vx,
                           double *Vz, means *m)
{
    for (int k = 0; k < K; k++) {
        const sample *s = &raw[k];
        double c = cos(out->theta[k]), sn = sin(out->theta[k]);
        Vx[k] = c * s->Ux + sn * s->Uz;
        Vz[k] = -sn * s->Ux + c * s->Uz;
        /* Subproblem 2 on its own: U2' = M_UOmega Omega (not U' - U1'), so
         * U_swim = U1_swim + U2_swim is a check, not an identity. */
        double u2x = s->MUOx * s->Om, u2z = s->MUOz * s->Om;
        m->U2b[0] += (c * u2x + sn * u2z) / K;
        m->U2b[1] += (-sn * u2x + c * u2z) / K;
        m->Ub[0] += Vx[k] / K;
        m->Ub[1] += Vz[k] / K;
        m->U1b[0] += (c * s->U1x + sn * s->U1z) / K;
        m->U1b[1] += (-sn * s->U1x + c * s->U1z) / K;
        /* R(th) Rb R(th)^T with R(th) = [[c, sn], [-sn, c]] on (x, z). */
        double a = s->Rxx, b = s->Rxz, d = s->Rzz;
        m->Rl[0] += (c * c * a + 2 * c * sn * b + sn * sn * d) / K;
        m->Rl[1] += (-c * sn * a + (c * c - sn * sn) * b + sn * c * d) / K;
        m->Rl[2] += (sn * sn * a - 2 * sn * c * b + c * c * d) / K;
        m->Pm += s->P / K;
    }
    bac_mean_frame(K, out->theta, 0.0, m->ez);
    bac_spectral_integrate(K, 1.0, Vx, out->com_x);
    bac_spectral_integrate(K, 1.0, Vz, out->com_z);
}

/* With a net rotation dtheta per period (docs/model.md section 9), theta(t) =
 * dtheta t + theta_p(t), theta_p periodic: a lab vector e^{-i theta} b(t)
 * is e^{-i dtheta t} times the periodic e^{-i theta_p} b, and the
 * deviatoric part D = (a - d)/2 + i b of the resistance turns as
 * e^{-2 i theta} D; frame.h integrates both exactly for the interpolant. */
static bac_status means_drift(int K, const bac_sample *raw, double dtheta, bac_period *out,
                              double *g, means *m, bac_err *err)
{
    double *gr = g, *gi = g + K, *hr = g + 2 * K, *hi = g + 3 * K;
    double *jr = g + 4 * K, *ji = g + 5 * K, *dr = g + 6 * K, *di = g + 7 * K;
    double tr = 0.0;
    for (int k = 0; k < K; k++) {
        const sample *s = &raw[k];
        double tp = out->theta[k] - dtheta * k / K, c = cos(tp), sn = sin(tp);
        double u2x = s->MUOx * s->Om, u2z = s->MUOz * s->Om;
        /* e^{-i tp} (x + i z) = (c x + sn z) + i (-sn x + c z) */
        gr[k] = c * s->Ux + sn * s->Uz;
        gi[k] = -sn * s->Ux + c * s->Uz;
        hr[k] = c * s->U1x + sn * s->U1z;
        hi[k] = -sn * s->U1x + c * s->U1z;
        jr[k] = c * u2x + sn * u2z;
        ji[k] = -sn * u2x + c * u2z;
        double p = 0.5 * (s->Rxx - s->Rzz), q = s->Rxz, c2 = cos(2 * tp), s2 = sin(2 * tp);
        dr[k] = c2 * p + s2 * q;
        di[k] = -s2 * p + c2 * q;
        tr += (s->Rxx + s->Rzz) / K;
        m->Pm += s->P / K;
    }
    double D[2];
    bac_status st;
    if ((st = bac_drift_mean(K, gr, gi, dtheta, m->Ub, err)) ||
        (st = bac_drift_mean(K, hr, hi, dtheta, m->U1b, err)) ||
        (st = bac_drift_mean(K, jr, ji, dtheta, m->U2b, err)) ||
        (st = bac_drift_mean(K, dr, di, 2.0 * dtheta, D, err)) ||
        (st = bac_drift_integrate(K, gr, gi, dtheta, out->com_x, out->com_z, err)))
        return st;
    m->Rl[0] = 0.5 * tr + D[0];
    m->Rl[1] = D[1];
    m->Rl[2] = 0.5 * tr - D[0];
    bac_mean_frame(K, out->theta, dtheta, m->ez);
    return BAC_OK;
}

/* The summary from the period's means (internal units) in output units. */
static void summary_from_means(const bac_body *body, int K, const means *m, double dtheta,
                               bac_period *out)
{
    const double *ez = m->ez, ex[2] = {m->ez[1], -m->ez[0]};
    const double *Ub = m->Ub, *Rl = m->Rl, Pm = m->Pm;
    double Ppull = Ub[0] * (Rl[0] * Ub[0] + Rl[1] * Ub[1]) +
                   Ub[1] * (Rl[1] * Ub[0] + Rl[2] * Ub[1]);
    const double L = bac_body_length(body), L3 = L * L * L; /* L_c in h */
    out->U_swim = (Ub[0] * ez[0] + Ub[1] * ez[1]) / L;
    out->U_x = (Ub[0] * ex[0] + Ub[1] * ex[1]) / L;
    out->U1_swim = (m->U1b[0] * ez[0] + m->U1b[1] * ez[1]) / L;
    out->U2_swim = (m->U2b[0] * ez[0] + m->U2b[1] * ez[1]) / L;
    out->P_swim = Pm / L3;
    out->P_pull = Ppull / L3;
    out->eta = Pm > 0.0 ? Ppull / Pm : 0.0; /* amplitude 0: no stroke, no swimming */
    out->Omega_max = bac_trig_absmax(K, out->Omega, &out->t_Omega_max);
    out->dtheta = dtheta;
    out->half_mirror = body->half_mirror;
    /* the centre of mass moves by d = U_bar T a period and turns by dtheta:
     * a circle of radius |d| / (2 |sin(dtheta / 2)|) */
    out->R_circle = fabs(dtheta) > BAC_DTHETA_STRAIGHT
                        ? hypot(out->U_swim, out->U_x) / (2.0 * fabs(sin(0.5 * dtheta)))
                        : NAN;
    out->e_z[0] = ez[0];
    out->e_z[1] = ez[1];
}

/* The time series in output units; returns the largest velocity of the
 * samples, L_c/T: the colony's |U'(t_k)| or a rod's sliding speed (a pair
 * of rods slides but its centre does not move). */
static double series_output_units(const bac_body *body, int K, const bac_sample *raw,
                                  bac_period *out)
{
    const int N = body->scene.nrods;
    const double L = bac_body_length(body), L3 = L * L * L;
    double vr[1000], vmax = 0.0; /* the rods' largest sliding speed, h/T */
    for (int k = 0; k < K; k++) {
        const sample *s = &raw[k];
        out->t[k] = (double)k / K;
        bac_body_rods(body, out->t[k], NULL, vr);
        out->gamma_dot[k] = (vr[N - 1] - vr[0]) / (N - 1);
        for (int n = 0; n < N; n++)
            vmax = fmax(vmax, fabs(vr[n]));
        out->Ux[k] = s->Ux / L;
        out->Uz[k] = s->Uz / L;
        out->U1x[k] = s->U1x / L;
        out->U1z[k] = s->U1z / L;
        out->MUOx[k] = s->MUOx / L;
        out->MUOz[k] = s->MUOz / L;
        out->P[k] = s->P / L3;
        out->com_x[k] /= L;
        out->com_z[k] /= L;
    }
    double umax = vmax / L;
    for (int k = 0; k < K; k++)
        umax = fmax(umax, hypot(out->Ux[k], out->Uz[k]));
    return umax;
}

/* Which numbers are below the solve's round-off (period.h), given the
 * period's largest sample velocity umax. */
static void flag_roundoff(double umax, bac_period *out)
{
#define ROUNDOFF(v, scale) ((scale) > 0.0 && fabs(v) <= BAC_ROUNDOFF_REL * (scale))
    out->U_swim_roundoff = ROUNDOFF(out->U_swim, umax);
    out->U1_swim_roundoff = ROUNDOFF(out->U1_swim, umax);
    out->U2_swim_roundoff = ROUNDOFF(out->U2_swim, umax);
    out->U_x_roundoff = ROUNDOFF(out->U_x, umax);
    out->eta_roundoff = out->U_swim_roundoff;
    out->dtheta_roundoff = out->dtheta != 0.0 && ROUNDOFF(out->dtheta, out->Omega_max);
#undef ROUNDOFF
    if (out->dtheta_roundoff)
        out->R_circle = NAN; /* a straight path */
}

bac_status bac_period_finish_samples(const bac_body *body, int K, const bac_sample *raw,
                                     const double *loads, bac_period *out, bac_err *err)
{
    if (bac_body_held(body)) {
        bac_status held = bac_period_finish_held(body, K, raw, loads, out, err);
        if (held)
            bac_period_free(out);
        return held;
    }
    out->S_x = out->S_z = out->S_M = NULL; /* until interface_forces */
    out->forces = out->S_max_interface = 0;
    out->S_max = out->S_rms = out->t_S_max = out->S_N_max = 0.0;
    bac_status st = alloc_series(out, K, err);
    if (st)
        return st;
    double *work = calloc(8 * (size_t)K, sizeof *work);
    if (!work) {
        bac_period_free(out);
        return bac_fail(err, BAC_ENOMEM, "period: out of memory for %d samples", K);
    }

    /* Orientation (with its drift: the spectral integral keeps the mean of
     * Omega), lab velocities, mean frame, averages (internal units). */
    for (int k = 0; k < K; k++)
        out->Omega[k] = raw[k].Om;
    bac_spectral_integrate(K, 1.0, out->Omega, out->theta);
    double dtheta = 0.0;
    if (!body->half_mirror)
        for (int k = 0; k < K; k++)
            dtheta += out->Omega[k] / K;
    means m = {{0, 0}, {0, 0}, {0, 0}, {0, 0, 0}, 0.0, {0, 0}};
    if (body->half_mirror)
        means_periodic(K, raw, out, work, work + K, &m);
    else if ((st = means_drift(K, raw, dtheta, out, work, &m, err))) {
        free(work);
        bac_period_free(out);
        return st;
    }
    free(work);
    summary_from_means(body, K, &m, dtheta, out);
    flag_roundoff(series_output_units(body, K, raw, out), out);
    const double L = bac_body_length(body);
    out->scene = body->scene;
    out->layout = body->layout;
    out->samples = K;
    out->length = L;
    if (loads && (st = bac_period_interface_forces(body, K, loads, L, out, err))) {
        bac_period_free(out);
        return st;
    }
    int finite = isfinite(out->U_swim) && isfinite(out->U_x) && isfinite(out->eta) &&
                 isfinite(out->P_swim) && isfinite(out->Omega_max) &&
                 isfinite(out->U1_swim) && isfinite(out->U2_swim) && isfinite(dtheta);
    if (!finite) {
        double u = out->U_swim, e = out->eta;
        bac_period_free(out);
        return bac_fail(err, BAC_ENUM, "period: non-finite summary (U_swim %g, eta %g)", u, e);
    }
    return BAC_OK;
}

bac_status bac_period_compute(const bac_scene *scene, const bac_period_opts *opts,
                              bac_period *out, bac_err *err)
{
    double t_start = bac_clock_seconds();
    memset(out, 0, sizeof *out);
    bac_body body;
    bac_status st = bac_body_init(&body, scene, err);
    if (st)
        return st;
    st = bac_period_compute_body(&body, opts, out, err);
    bac_body_free(&body);
    if (st)
        return st;
    out->wall_seconds = bac_clock_seconds() - t_start;
    return BAC_OK;
}

/* How a period is solved: method and threads, chosen by size. */
typedef struct {
    int threads;
    bac_method method;
    bac_parallel par;
    int fitted; /* threads fewer than asked: the address space holds no more */
} solve_plan;

/* Dense while one matrix fits in half the memory (measured: dense is
 * faster at every size that fits, see solver.h), else iterative; samples
 * in parallel unless one matrix per thread would not fit (period.h). */
/* The address space a period's solves will add, in bytes: OpenBLAS's new
 * work buffers (core/blas_guard.h), the matrices, and for each thread
 * started a stack and a malloc arena (glibc reserves 64 MiB a thread). */
static double address_need(bac_method method, bac_parallel par, int threads, int nsolve,
                           double mat_bytes, int unknowns)
{
    int nt = par == BAC_PAR_SAMPLES ? (threads < nsolve ? threads : nsolve) : 1;
    int blas = par == BAC_PAR_SAMPLES ? 1 : threads;
    struct rlimit rl;
    double stack = getrlimit(RLIMIT_STACK, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY
                       ? (double)rl.rlim_cur
                       : 8388608.0;
    double per_thread = stack + 67108864.0;
    double mats = method == BAC_METHOD_DENSE ? nt * mat_bytes : 8.0 * 20.0 * unknowns * nt;
    int started = par == BAC_PAR_SAMPLES ? nt - 1 : 2 * (threads - 1); /* BLAS: OpenMP too */
    return bac_blas_growth_bytes(nt, blas) + mats + started * per_thread + 16e6;
}

static bac_status plan_solves(const bac_period_opts *opts, int nblobs, int unknowns, int nsolve,
                              solve_plan *plan, bac_err *err)
{
    int threads = opts->threads > 0 ? opts->threads : omp_get_max_threads();
    int cores = omp_get_num_procs();
    if (cores > 0 && threads > cores)
        threads = cores; /* more threads than cores do not help: each is a matrix */
    double mat_bytes = 8.0 * unknowns * (double)unknowns;
    double ram = bac_memory_budget();
    bac_method method = opts->solver == BAC_SOLVER_ITERATIVE ? BAC_METHOD_ITERATIVE
                        : opts->solver == BAC_SOLVER_DENSE    ? BAC_METHOD_DENSE
                        : (ram > 0 && mat_bytes > 0.5 * ram) ? BAC_METHOD_ITERATIVE
                                                             : BAC_METHOD_DENSE;
    if (method == BAC_METHOD_DENSE && ram > 0 && mat_bytes > 0.9 * ram) {
        return bac_fail(err, BAC_EINPUT,
                        "scene: %d blobs need a %.1f GB mobility matrix, more than the "
                        "%.1f GB of memory this process may use (use the iterative solver)",
                        nblobs, mat_bytes / 1e9, ram / 1e9);
    }
    bac_parallel par = opts->parallel;
    if (par == BAC_PAR_AUTO) {
        par = unknowns > BAC_PAR_CROSSOVER_UNKNOWNS ? BAC_PAR_BLAS : BAC_PAR_SAMPLES;
        /* one matrix per thread must fit in half the memory */
        if (method == BAC_METHOD_DENSE && ram > 0 && threads * mat_bytes > 0.5 * ram)
            par = BAC_PAR_BLAS;
        if (method == BAC_METHOD_ITERATIVE)
            par = BAC_PAR_SAMPLES; /* O(n) memory a thread */
    }
    if (threads == 1 || nsolve == 1)
        par = BAC_PAR_BLAS;
    /* fewer threads when the address space would not hold them */
    double room = bac_address_room(), need;
    int fitted = 0;
    while (room >= 0 && (need = address_need(method, par, threads, nsolve, mat_bytes,
                                             unknowns)) > room) {
        if (threads == 1)
            return bac_fail(err, BAC_ENOMEM,
                            "period: %d unknowns need %.0f MB more address space (OpenBLAS's "
                            "work buffers of %.0f MB, the matrix) and this process may map "
                            "%.0f MB more (ulimit -v, ulimit -d)",
                            unknowns, need / 1e6, BAC_BLAS_BUFFER_BYTES / 1e6, room / 1e6);
        threads--;
        fitted = 1;
        if (threads == 1)
            par = BAC_PAR_BLAS;
    }
    int nt = threads < nsolve ? threads : nsolve;
    if (par == BAC_PAR_SAMPLES && method == BAC_METHOD_DENSE && ram > 0 &&
        nt * mat_bytes > 0.9 * ram)
        return bac_fail(err, BAC_EINPUT,
                        "--parallel samples: %d threads with a %.1f GB matrix each need more "
                        "than the %.1f GB of memory this process may use (--parallel blas, or "
                        "fewer --threads)",
                        nt, mat_bytes / 1e9, ram / 1e9);
    *plan = (solve_plan){.threads = threads, .method = method, .par = par, .fitted = fitted};
    return BAC_OK;
}

/* The solves of a body's period: samples, how many are solved, unknowns
 * and the plan. */
static bac_status plan_period(const bac_body *body, const bac_period_opts *opts, int *K,
                              int *nsolve, int *unknowns, solve_plan *plan, bac_err *err)
{
    *K = bac_body_samples(body);
    const int nblobs = bac_body_blobs(body);
    const int half = !opts->full_period && *K % 2 == 0 && body->half_mirror;
    *nsolve = half ? *K / 2 : *K;
    int flat = opts->path != BAC_PATH_3D && body->layout.model == BAC_ROD_LINE;
    *unknowns = (flat ? 2 : 3) * nblobs;
    *plan = (solve_plan){.threads = 1, .method = BAC_METHOD_DENSE, .par = BAC_PAR_BLAS};
    return plan_solves(opts, nblobs, *unknowns, *nsolve, plan, err);
}

bac_status bac_period_estimate_scene(const bac_scene *scene, const bac_period_opts *opts_in,
                                     bac_period_estimate *out, bac_err *err)
{
    bac_period_opts opts;
    if (opts_in)
        opts = *opts_in;
    else
        bac_period_opts_default(&opts);
    memset(out, 0, sizeof *out);
    bac_body body;
    bac_status st = bac_body_init(&body, scene, err);
    if (st)
        return st;
    int K, nsolve, m;
    solve_plan plan;
    st = plan_period(&body, &opts, &K, &nsolve, &m, &plan, err);
    out->blobs = bac_body_blobs(&body);
    bac_body_free(&body);
    if (st)
        return st;
    out->unknowns = m;
    out->samples = K;
    out->solves = nsolve;
    out->threads = plan.threads;
    out->threads_fitted = plan.fitted;
    out->threads_asked = opts.threads > 0 ? opts.threads : omp_get_max_threads();
    out->method = plan.method;
    out->parallel = plan.par;
    out->budget = bac_memory_budget();
    double mat = 8.0 * m * (double)m, n = out->blobs;
    int nt = plan.threads < nsolve ? plan.threads : nsolve;
    if (plan.method == BAC_METHOD_ITERATIVE) {
        out->bytes = 8.0 * 20.0 * m * (plan.par == BAC_PAR_SAMPLES ? nt : 1); /* O(n) vectors */
        out->seconds = -1.0;
        return BAC_OK;
    }
    /* the factorisation and the assembly of each solve */
    double fact = (double)m * m * m / 3.0 / (BAC_EST_GFLOPS * 1e9);
    double asmb = 0.5 * n * n * BAC_EST_NS_PAIR * 1e-9;
    if (plan.par == BAC_PAR_SAMPLES) {
        out->bytes = mat * nt;
        out->seconds = ceil((double)nsolve / nt) * (fact + asmb);
    } else {
        out->bytes = mat;
        out->seconds = nsolve * (fact / plan.threads + asmb);
    }
    return BAC_OK;
}

/* The job's samples, in parallel (1 BLAS thread each) or in turn. */
static void run_solves(solve_job *job, const solve_plan *plan)
{
    int blas_saved = bac_blas_get_threads();
    if (plan->par == BAC_PAR_SAMPLES) {
        int nt = plan->threads < job->nsolve ? plan->threads : job->nsolve;
        bac_blas_set_threads(1);
#pragma omp parallel num_threads(nt)
        solve_range(job, omp_get_thread_num(), omp_get_num_threads());
    } else {
        int omp_saved = omp_get_max_threads();
        bac_blas_set_threads(plan->threads);
        omp_set_num_threads(plan->threads); /* for the assembly loop */
        solve_range(job, 0, 1);
        omp_set_num_threads(omp_saved);
    }
    bac_blas_set_threads(blas_saved);
}

/* The second half period from the first by the mirror x' -> -x' (period.h
 * lists which quantities change sign; every rod keeps its index, and its
 * F_x and T_y change sign). */
static void mirror_half(sample *raw, double *loads, int nrods, int nsolve)
{
    for (size_t i = 0; loads && i < 3 * (size_t)nrods * (size_t)nsolve; i++)
        loads[3 * (size_t)nrods * (size_t)nsolve + i] = i % 3 == 1 ? loads[i] : -loads[i];
    for (int k = 0; k < nsolve; k++) {
        const sample *s = &raw[k];
        raw[k + nsolve] = (sample){.Ux = -s->Ux, .Uz = s->Uz, .Om = -s->Om,
                                   .U1x = -s->U1x, .U1z = s->U1z,
                                   .MUOx = s->MUOx, .MUOz = -s->MUOz,
                                   .P = s->P, .Rxx = s->Rxx, .Rxz = -s->Rxz,
                                   .Rzz = s->Rzz, .Qz = -s->Qz, .Fx = -s->Fx,
                                   .Fz = s->Fz, .Ty = -s->Ty};
    }
}

bac_status bac_period_compute_body(bac_body *body, const bac_period_opts *opts_in,
                                   bac_period *out, bac_err *err)
{
    double t_start = bac_clock_seconds();
    bac_period_opts opts;
    if (opts_in)
        opts = *opts_in;
    else
        bac_period_opts_default(&opts);
    memset(out, 0, sizeof *out);
    const int nblobs = bac_body_blobs(body);
    int K, nsolve, unknowns;
    solve_plan plan;
    bac_status st = plan_period(body, &opts, &K, &nsolve, &unknowns, &plan, err);
    if (st)
        return st;
    const int half = nsolve < K;
    const int N = body->scene.nrods;
    sample *raw = calloc((size_t)K, sizeof *raw);
    double *loads = bac_body_has(body, BAC_KIND_RODS)
                        ? malloc(3 * (size_t)N * (size_t)K * sizeof *loads)
                        : NULL;
    if (!raw || (!loads && bac_body_has(body, BAC_KIND_RODS))) {
        free(raw);
        free(loads);
        return bac_fail(err, BAC_ENOMEM, "period: out of memory for %d samples", K);
    }
    /* the body's kernel (the anchored colony: wall; body.h) */
    const bac_mobility *kernel;
    if ((st = bac_body_solve_kernel(body, opts.kernel, &kernel, err))) {
        free(raw);
        free(loads);
        return st;
    }
    solve_job job = {.body = body, .K = K, .nsolve = nsolve, .nblobs = nblobs, .loads = loads,
                     .constraint = bac_body_held(body),
                     .path = opts.path, .kernel = kernel, .method = plan.method,
                     .tol = opts.tol > 0 ? opts.tol : 1e-8,
                     .block = bac_body_block(body), .out = raw, .planar = 1,
                     .progress = opts.progress, .progress_ctx = opts.progress_ctx,
                     .st = BAC_OK};
    int callers = plan.par == BAC_PAR_SAMPLES && plan.threads < nsolve ? plan.threads
                  : plan.par == BAC_PAR_SAMPLES                      ? nsolve
                                                                     : 1;
    bac_blas_set_threads(plan.par == BAC_PAR_SAMPLES ? 1 : plan.threads);
    if ((st = bac_blas_reserve(callers, err))) {
        free(raw);
        free(loads);
        return st;
    }
    run_solves(&job, &plan);
    if (job.st) {
        free(raw);
        free(loads);
        if (err)
            *err = job.err;
        return job.st;
    }
    if (half)
        mirror_half(raw, loads, N, nsolve);
    st = bac_period_finish_samples(body, K, raw, loads, out, err);
    free(raw);
    free(loads);
    if (st)
        return st;

    out->blobs = nblobs;
    out->unknowns = (job.planar ? 2 : 3) * nblobs;
    out->solves = nsolve;
    out->planar = job.planar;
    out->threads = plan.threads;
    out->parallel = plan.par;
    out->method = plan.method;
    out->mixed = job.mixed;
    out->tol = job.tol;
    out->iterations_mean = (double)job.iterations / nsolve;
    out->iterations_max = job.iterations_max;
    out->wall_seconds = bac_clock_seconds() - t_start;
    return BAC_OK;
}
