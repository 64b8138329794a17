/*
 * period.c: the period analysis of MODEL.md section 5, see period.h.
 *
 * Internal units: h = 1, T = 1, mu = 1; the summary and the time series are
 * converted to L_c = N h at the end (velocities / N, lengths / N, power and
 * forces x length / N^3).
 */
#include "model/period.h"

#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/bac_clock.h"
#include "model/colony.h"
#include "model/period_samples.h"

static const double PI = 3.14159265358979323846;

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
                       &p->MUOz, &p->gamma_dot, &p->P};
    for (size_t i = 0; i < sizeof arrs / sizeof arrs[0]; i++) {
        free(*arrs[i]);
        *arrs[i] = NULL;
    }
}

double bac_physical_memory(void)
{
    long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    return pages > 0 && size > 0 ? (double)pages * (double)size : 0.0;
}

/* ---- trigonometric series of K uniform samples over period 1 ---------- */

/* Real Fourier coefficients: f = a[0] + sum_{m=1}^{K/2} a[m] cos(2 pi m t)
 * + b[m] sin(2 pi m t), with the Nyquist term (K even) halved so that the
 * series interpolates the samples. The phases e^{2 pi i m k / K} come from a
 * complex recurrence reseeded exactly every 32 steps (error ~32 eps). */
static void trig_coeffs(int K, const double *f, double *a, double *b)
{
    int M = K / 2;
    for (int m = 0; m <= M; m++) {
        double sa = 0.0, sb = 0.0, c = 1.0, s = 0.0;
        double dc = cos(2.0 * PI * m / K), ds = sin(2.0 * PI * m / K);
        for (int k = 0; k < K; k++) {
            if (k % 32 == 0) {
                double ph = 2.0 * PI * (double)(((long)m * k) % K) / K;
                c = cos(ph);
                s = sin(ph);
            }
            sa += f[k] * c;
            sb += f[k] * s;
            double cn = c * dc - s * ds;
            s = s * dc + c * ds;
            c = cn;
        }
        double scale = (m == 0 || (2 * m == K)) ? 1.0 / K : 2.0 / K;
        a[m] = sa * scale;
        b[m] = (2 * m == K) ? 0.0 : sb * scale;
    }
}

static double trig_eval(int K, const double *a, const double *b, double t)
{
    int M = K / 2;
    double v = a[0];
    double dc = cos(2.0 * PI * t), ds = sin(2.0 * PI * t), c = 1.0, s = 0.0;
    for (int m = 1; m <= M; m++) {
        if (m % 32 == 0) {
            c = cos(2.0 * PI * m * t);
            s = sin(2.0 * PI * m * t);
        } else {
            double cn = c * dc - s * ds;
            s = s * dc + c * ds;
            c = cn;
        }
        v += a[m] * c + b[m] * s;
    }
    return v;
}

double bac_trig_interp(int K, const double *f, double t)
{
    int M = K / 2;
    double *a = malloc(2 * (size_t)(M + 1) * sizeof *a);
    if (!a) { /* nearest sample */
        long k = lround((t - floor(t)) * K) % K;
        return f[k];
    }
    double *b = a + M + 1;
    trig_coeffs(K, f, a, b);
    double v = trig_eval(K, a, b, t - floor(t));
    free(a);
    return v;
}

void bac_spectral_integrate(int K, double T, const double *f, double *F)
{
    int M = K / 2;
    double *a = malloc(2 * (size_t)(M + 1) * sizeof *a);
    if (!a) { /* fall back to the trapezoidal rule, second order */
        F[0] = 0.0;
        for (int k = 1; k < K; k++)
            F[k] = F[k - 1] + 0.5 * (f[k - 1] + f[k]) * T / K;
        return;
    }
    double *b = a + M + 1;
    trig_coeffs(K, f, a, b);
    /* int_0^t: a0 t + sum a_m sin(w t)/w + b_m (1 - cos(w t))/w, w = 2 pi m.
     * The Nyquist cosine integrates to sin(pi K t_k) = 0 at the samples.
     * Phases by recurrence in m, reseeded exactly every 32 steps. */
    int top = (K % 2 == 0) ? M - 1 : M;
    for (int k = 0; k < K; k++) {
        double t = (double)k / K, v = a[0] * t;
        double dc = cos(2.0 * PI * t), ds = sin(2.0 * PI * t), c = 1.0, s = 0.0;
        for (int m = 1; m <= top; m++) {
            if (m % 32 == 0) {
                double ph = 2.0 * PI * (double)(((long)m * k) % K) / K;
                c = cos(ph);
                s = sin(ph);
            } else {
                double cn = c * dc - s * ds;
                s = s * dc + c * ds;
                c = cn;
            }
            v += (a[m] * s + b[m] * (1.0 - c)) / (2.0 * PI * m);
        }
        F[k] = v * T;
    }
    free(a);
}

/* Golden-section search for the maximum of |f| on [lo, hi]. */
static double refine_max(int K, const double *a, const double *b, double lo, double hi,
                         double *tbest)
{
    const double gr = 0.5 * (sqrt(5.0) - 1.0);
    double x1 = hi - gr * (hi - lo), x2 = lo + gr * (hi - lo);
    double f1 = fabs(trig_eval(K, a, b, x1)), f2 = fabs(trig_eval(K, a, b, x2));
    for (int it = 0; it < 80 && hi - lo > 1e-15; it++) {
        if (f1 > f2) {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - gr * (hi - lo);
            f1 = fabs(trig_eval(K, a, b, x1));
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + gr * (hi - lo);
            f2 = fabs(trig_eval(K, a, b, x2));
        }
    }
    *tbest = 0.5 * (lo + hi);
    return fabs(trig_eval(K, a, b, *tbest));
}

double bac_trig_absmax(int K, const double *f, double *tmax)
{
    int M = K / 2;
    double best = 0.0, tb = 0.0;
    for (int k = 0; k < K; k++)
        if (fabs(f[k]) > best) {
            best = fabs(f[k]);
            tb = (double)k / K;
        }
    double *a = malloc(2 * (size_t)(M + 1) * sizeof *a);
    if (!a) {
        if (tmax)
            *tmax = tb;
        return best;
    }
    double *b = a + M + 1;
    trig_coeffs(K, f, a, b);
    /* The interpolant's maximum lies within a sample interval of a local
     * maximum of the samples (the series is resolved: that is what the
     * samples rule is for). Refine around the four largest local maxima:
     * 16 points per neighbouring interval, then golden section. Cost
     * O(K) per evaluation, a few hundred evaluations. */
    int cand[4] = {-1, -1, -1, -1};
    for (int k = 0; k < K; k++) {
        double v = fabs(f[k]);
        if (v < fabs(f[(k + K - 1) % K]) || v < fabs(f[(k + 1) % K]))
            continue;
        for (int c = 0; c < 4; c++)
            if (cand[c] < 0 || v > fabs(f[cand[c]])) {
                for (int d = 3; d > c; d--)
                    cand[d] = cand[d - 1];
                cand[c] = k;
                break;
            }
    }
    for (int c = 0; c < 4 && cand[c] >= 0; c++) {
        double tc = (double)cand[c] / K, h = 1.0 / K, gbest = -1.0, tg = tc;
        for (int g = -16; g <= 16; g++) {
            double t = tc + g * h / 16.0, v = fabs(trig_eval(K, a, b, t));
            if (v > gbest) {
                gbest = v;
                tg = t;
            }
        }
        double tr, vr = refine_max(K, a, b, tg - h / 16.0, tg + h / 16.0, &tr);
        if (gbest > best) {
            best = gbest;
            tb = tg;
        }
        if (vr > best) {
            best = vr;
            tb = tr;
        }
    }
    free(a);
    if (tmax)
        *tmax = tb - floor(tb);
    return best;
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

typedef struct {
    const bac_colony *col;
    int K, nsolve, nblobs;
    bac_path path;
    const bac_mobility *kernel;
    bac_method method;
    double tol;
    int block;
    long iterations; /* summed over solves */
    int mixed;
    int iterations_max;
    sample *out;
    int planar; /* and of all samples */
    bac_status st;
    bac_err err;
} solve_job;

/* Solve samples k = first, first + stride, ... with one solver. */
static void solve_range(solve_job *job, int first, int stride)
{
    bac_err err;
    bac_solver *s = bac_solver_new((size_t)job->nblobs,
                                   job->col->layout.blob_radius, 1.0, &err);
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
            bac_colony_shape(job->col, (double)k / job->K, pos, w);
            st = bac_solver_solve(s, (size_t)job->nblobs, pos, w, &r, &err);
            if (st)
                break;
            bac_sample_take(&job->out[k], &r);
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

bac_status bac_period_finish_samples(const bac_colony *col, const bac_scene *scene, int K,
                                     const bac_sample *raw, bac_period *out, bac_err *err)
{
    const int N = scene->nrods;
    bac_status st = alloc_series(out, K, err);
    if (st)
        return st;
    double *Vx = calloc(4 * (size_t)K, sizeof *Vx);
    if (!Vx) {
        bac_period_free(out);
        return bac_fail(err, BAC_ENOMEM, "period: out of memory for %d samples", K);
    }
    double *Vz = Vx + K, *V1x = Vz + K, *V1z = V1x + K;

    /* Orientation, lab velocities, mean frame, averages (internal units). */
    for (int k = 0; k < K; k++)
        out->Omega[k] = raw[k].Om;
    bac_spectral_integrate(K, 1.0, out->Omega, out->theta);
    double ez[2] = {0, 0}, ex[2] = {0, 0}, Ub[2] = {0, 0}, U1b[2] = {0, 0}, U2b[2] = {0, 0};
    double Rl[3] = {0, 0, 0}, Pm = 0.0; /* <R^FU>_lab: xx, xz, zz */
    for (int k = 0; k < K; k++) {
        const sample *s = &raw[k];
        double c = cos(out->theta[k]), sn = sin(out->theta[k]);
        Vx[k] = c * s->Ux + sn * s->Uz;
        Vz[k] = -sn * s->Ux + c * s->Uz;
        V1x[k] = c * s->U1x + sn * s->U1z;
        V1z[k] = -sn * s->U1x + c * s->U1z;
        /* Subproblem 2 on its own: U2' = M_UOmega Omega (not U' - U1'), so
         * U_swim = U1_swim + U2_swim is a check, not an identity. */
        double u2x = s->MUOx * s->Om, u2z = s->MUOz * s->Om;
        U2b[0] += (c * u2x + sn * u2z) / K;
        U2b[1] += (-sn * u2x + c * u2z) / K;
        ez[0] += sn / K;
        ez[1] += c / K;
        ex[0] += c / K;
        ex[1] -= sn / K;
        Ub[0] += Vx[k] / K;
        Ub[1] += Vz[k] / K;
        U1b[0] += V1x[k] / K;
        U1b[1] += V1z[k] / K;
        /* R(th) Rb R(th)^T with R(th) = [[c, sn], [-sn, c]] on (x, z). */
        double a = s->Rxx, b = s->Rxz, d = s->Rzz;
        Rl[0] += (c * c * a + 2 * c * sn * b + sn * sn * d) / K;
        Rl[1] += (-c * sn * a + (c * c - sn * sn) * b + sn * c * d) / K;
        Rl[2] += (sn * sn * a - 2 * sn * c * b + c * c * d) / K;
        Pm += s->P / K;
    }
    double nz = hypot(ez[0], ez[1]), nx = hypot(ex[0], ex[1]);
    ez[0] /= nz;
    ez[1] /= nz;
    ex[0] /= nx;
    ex[1] /= nx;
    bac_spectral_integrate(K, 1.0, Vx, out->com_x);
    bac_spectral_integrate(K, 1.0, Vz, out->com_z);

    double Ppull = Ub[0] * (Rl[0] * Ub[0] + Rl[1] * Ub[1]) +
                   Ub[1] * (Rl[1] * Ub[0] + Rl[2] * Ub[1]);
    const double L = N, L3 = (double)N * N * N; /* L_c in h */
    out->U_swim = (Ub[0] * ez[0] + Ub[1] * ez[1]) / L;
    out->U_x = (Ub[0] * ex[0] + Ub[1] * ex[1]) / L;
    out->U1_swim = (U1b[0] * ez[0] + U1b[1] * ez[1]) / L;
    out->U2_swim = (U2b[0] * ez[0] + U2b[1] * ez[1]) / L;
    out->P_swim = Pm / L3;
    out->P_pull = Ppull / L3;
    out->eta = Pm > 0.0 ? Ppull / Pm : 0.0; /* amplitude 0: no stroke, no swimming */
    out->Omega_max = bac_trig_absmax(K, out->Omega, &out->t_Omega_max);

    double vr[1000];
    for (int k = 0; k < K; k++) {
        const sample *s = &raw[k];
        out->t[k] = (double)k / K;
        bac_colony_rods(col, out->t[k], NULL, vr);
        out->gamma_dot[k] = (vr[N - 1] - vr[0]) / (N - 1);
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
    free(Vx);
    out->scene = *scene;
    out->layout = col->layout;
    out->samples = K;
    int finite = isfinite(out->U_swim) && isfinite(out->U_x) && isfinite(out->eta) &&
                 isfinite(out->P_swim) && isfinite(out->Omega_max) &&
                 isfinite(out->U1_swim) && isfinite(out->U2_swim);
    if (!finite) {
        double u = out->U_swim, e = out->eta;
        bac_period_free(out);
        return bac_fail(err, BAC_ENUM, "period: non-finite summary (U_swim %g, eta %g)", u, e);
    }
    return BAC_OK;
}

bac_status bac_period_compute(const bac_scene *scene, const bac_period_opts *opts_in,
                              bac_period *out, bac_err *err)
{
    double t_start = bac_clock_seconds();
    bac_period_opts opts;
    if (opts_in)
        opts = *opts_in;
    else
        bac_period_opts_default(&opts);
    memset(out, 0, sizeof *out);

    bac_colony col;
    bac_status st = bac_colony_init(&col, scene, err);
    if (st)
        return st;
    const int K = bac_scene_samples(scene, &col.layout);
    const int nblobs = bac_colony_blobs(&col);
    const int half = !opts.full_period && K % 2 == 0;
    const int nsolve = half ? K / 2 : K;
    int threads = opts.threads > 0 ? opts.threads : omp_get_max_threads();
    int flat = opts.path != BAC_PATH_3D && col.layout.model == BAC_ROD_LINE;
    int unknowns = (flat ? 2 : 3) * nblobs;
    /* Dense while one matrix fits in half the memory (measured: dense is
     * faster at every size that fits, see solver.h); else iterative. */
    double mat_bytes = 8.0 * unknowns * (double)unknowns;
    double ram = bac_physical_memory();
    bac_method method = opts.solver == BAC_SOLVER_ITERATIVE ? BAC_METHOD_ITERATIVE
                        : opts.solver == BAC_SOLVER_DENSE    ? BAC_METHOD_DENSE
                        : (ram > 0 && mat_bytes > 0.5 * ram) ? BAC_METHOD_ITERATIVE
                                                             : BAC_METHOD_DENSE;
    if (method == BAC_METHOD_DENSE && ram > 0 && mat_bytes > 0.9 * ram) {
        return bac_fail(err, BAC_EINPUT,
                        "scene: %d blobs need a %.1f GB mobility matrix, more than this "
                        "machine's %.1f GB memory (use the iterative solver)",
                        nblobs, mat_bytes / 1e9, ram / 1e9);
    }
    bac_parallel par = opts.parallel;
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

    sample *raw = calloc((size_t)K, sizeof *raw);
    if (!raw)
        return bac_fail(err, BAC_ENOMEM, "period: out of memory for %d samples", K);
    solve_job job = {.col = &col, .K = K, .nsolve = nsolve, .nblobs = nblobs,
                     .path = opts.path, .kernel = opts.kernel, .method = method,
                     .tol = opts.tol > 0 ? opts.tol : 1e-8,
                     .block = bac_colony_block(&col), .out = raw, .planar = 1,
                     .st = BAC_OK};
    int blas_saved = bac_blas_get_threads();
    if (par == BAC_PAR_SAMPLES) {
        int nt = threads < nsolve ? threads : nsolve;
        bac_blas_set_threads(1);
#pragma omp parallel num_threads(nt)
        solve_range(&job, omp_get_thread_num(), omp_get_num_threads());
    } else {
        int omp_saved = omp_get_max_threads();
        bac_blas_set_threads(threads);
        omp_set_num_threads(threads); /* for the assembly loop */
        solve_range(&job, 0, 1);
        omp_set_num_threads(omp_saved);
    }
    bac_blas_set_threads(blas_saved);
    if (job.st) {
        free(raw);
        if (err)
            *err = job.err;
        return job.st;
    }
    if (half)
        for (int k = 0; k < nsolve; k++) {
            const sample *s = &raw[k];
            raw[k + nsolve] = (sample){.Ux = -s->Ux, .Uz = s->Uz, .Om = -s->Om,
                                       .U1x = -s->U1x, .U1z = s->U1z,
                                       .MUOx = s->MUOx, .MUOz = -s->MUOz,
                                       .P = s->P, .Rxx = s->Rxx, .Rxz = -s->Rxz,
                                       .Rzz = s->Rzz};
        }

    st = bac_period_finish_samples(&col, scene, K, raw, out, err);
    free(raw);
    if (st)
        return st;

    out->blobs = nblobs;
    out->unknowns = (job.planar ? 2 : 3) * nblobs;
    out->solves = nsolve;
    out->planar = job.planar;
    out->threads = threads;
    out->parallel = par;
    out->method = method;
    out->mixed = job.mixed;
    out->tol = job.tol;
    out->iterations_mean = (double)job.iterations / nsolve;
    out->iterations_max = job.iterations_max;
    out->wall_seconds = bac_clock_seconds() - t_start;
    return BAC_OK;
}
