/*
 * period.h: one period of the colony's swimming (docs/model.md section 5).
 *
 * K uniform samples t_k = k T / K. At each the core solves the free-swimmer
 * problem (src/core/solver.h) for the body-frame U'(t), Omega(t), U1'(t),
 * M_UOmega(t), P(t) and the frozen-shape resistance R^FU(t).
 *
 * Half-period shortcut (K even, on by default, and only for a body whose
 * half-period mirror symmetry is declared and verified, src/model/body.h:
 * the colony under a law with L_n(t + T/2) = -L_n(t), the flagellum): the
 * shape at t + T/2 is the mirror x' -> -x' of the shape at t. Then
 *   U'_x, Omega, U1'_x, M_UOmega_z, gamma_dot, R^FU_xz  change sign,
 *   U'_z, U1'_z, M_UOmega_x, P, R^FU_xx, R^FU_zz        do not,
 * and only the first K/2 samples are solved, and the colony turns by no
 * net angle. Otherwise every sample is solved and theta(t) = dtheta t +
 * a periodic part, dtheta = int_0^T Omega dt the net rotation per period
 * (docs/model.md section 9); the period means and the centre of mass are then
 * integrated with that drift exactly for the samples' interpolant
 * (src/model/frame.h). gamma_dot is 0 for a body without rods (a colony
 * quantity).
 *
 * Integration: the integrands are smooth and T-periodic, so the period mean
 * is the trapezoidal rule (the sample mean, spectrally accurate), and
 * theta(t) = int_0^t Omega and the centre of mass int_0^t R(theta) U' are
 * integrated spectrally from the samples' discrete Fourier series (a direct
 * O(K^2) DFT: K solves of O(n^3) dwarf it, and it keeps FFTW out of the
 * dependencies). R(theta) rotates about e_y: a body vector (x, z) is
 * (cos th x + sin th z, -sin th x + cos th z) in the lab.
 *
 * A body held by its constraint (no rigid motion: the anchored colony of
 * docs/model.md section 10) reports its pumping and the anchor's load instead
 * (the held fields below); the half-period mirror then flips Q, F_x and
 * T_y and keeps P and F_z.
 *
 * Mean frame (frame.h, the one place it is computed): e_z = normalised
 * mean of e'_z(t), e_x likewise. Reported (output units: lengths L_c, the
 * body's length scale (body.h: N h for both bodies), times T, forces
 * mu L_c^2/T, power mu L_c^3/T^2):
 *   U_swim  = Ubar . e_z, U_x = Ubar . e_x  (Ubar the mean lab velocity)
 *   U1_swim, U2_swim: the same for R(theta) U1', R(theta) U2' (U2' = M_UOmega Omega)
 *   Omega_max = max over t of |Omega| of the trigonometric interpolant
 *   P_swim = mean P, P_pull = Ubar . <R(theta) R^FU R(theta)^T> . Ubar,
 *   eta = P_pull / P_swim.
 *
 * Threads: samples are solved in parallel, one BLAS thread each, up to
 * BAC_PAR_CROSSOVER_UNKNOWNS; beyond, in turn with a threaded factorisation
 * (the measurements are under that constant and in `make bench`). The core never prints; neither
 * does this.
 */
#ifndef BAC_PERIOD_H
#define BAC_PERIOD_H

#include "core/solver.h"
#include "period/period_types.h"
#include "model/scene.h"
#include "period/spectral.h"

void bac_period_opts_default(bac_period_opts *opts);

/* Compute one period. out is filled and owns its arrays (bac_period_free).
 * BAC_EINPUT for a bad scene, BAC_ENUM for a numerical failure. */
bac_status bac_period_compute(const bac_scene *scene, const bac_period_opts *opts,
                              bac_period *out, bac_err *err);

/* The same for a body already made (body.h): for a body whose law is not
 * in the registry (bac_body_set_law). Not const: the body keeps the
 * instance of a kernel with rows of its own (bac_body_solve_kernel). */
struct bac_body;
bac_status bac_period_compute_body(struct bac_body *body, const bac_period_opts *opts,
                                   bac_period *out, bac_err *err);

void bac_period_free(bac_period *p); /* frees the arrays; NULL is a no-op */

/* Physical memory of this machine in bytes (0 if unknown). */
double bac_physical_memory(void);

/* The memory this process may use, in bytes (0 if unknown): the least of
 * the physical memory, the address-space and data limits (ulimit -v, -d)
 * and the cgroup's memory.max. A scene whose mobility matrix (8 m^2 bytes
 * for m unknowns) would not fit in 90% of it is refused as bad input before
 * anything is allocated, and the samples run in parallel only while one
 * matrix per thread fits in half of it. Under ulimit -v or -d the threads
 * are also fitted to the address space left, and a period that does not
 * fit on one thread is BAC_ENOMEM (core/blas_guard.h). */
double bac_memory_budget(void);

/* What a period will cost, before it runs: the sizes, the plan (method,
 * threads, strategy), the memory of the matrices and a time at a
 * measured rate (BAC_EST_GFLOPS per thread for the factorisations and
 * BAC_EST_NS_PAIR per blob pair for the assembly; 2 vCPU AMD EPYC: dpotrf
 * ran at 85 to 91 GFLOP/s on 2 threads, the planar assembly at 4.7 ns a
 * pair); the iterative method's time is not estimated (seconds < 0). The
 * same refusals as bac_period_compute (BAC_EINPUT). Threads are capped at
 * the machine's cores: more do not help (threads_asked says what was
 * asked), and fewer when the address space would not hold their buffers
 * (threads_fitted; core/blas_guard.h). */
#define BAC_EST_GFLOPS 40.0
#define BAC_EST_NS_PAIR 6.0
typedef struct {
    int blobs, unknowns, samples, solves, threads, threads_asked, threads_fitted;
    bac_method method;
    bac_parallel parallel;
    double bytes;   /* the matrices (one a thread when samples run in parallel) */
    double budget;  /* bac_memory_budget() */
    double seconds; /* estimated wall time, or -1 */
} bac_period_estimate;
bac_status bac_period_estimate_scene(const bac_scene *scene, const bac_period_opts *opts,
                                     bac_period_estimate *out, bac_err *err);

#endif
