/*
 * evolve.h: a scene of bodies integrated in time (docs/model.md section 13).
 *
 * Each body is made from a scene (its kind, its sliding, its blobs) and
 * starts from a pose: its centre of mass and its orientation, a unit
 * quaternion from the body's frame (model/body.h: the frame its shape is
 * given in, centred on the centre of mass) to the lab's, and a phase (the
 * time of its sliding at t = 0, in periods). The poses are advanced by an
 * integrator (integrate.h) whose rates are the instant solves: at each
 * rate call every body's shape at its time, its rigid velocity from the
 * mobility problem, turned into the lab frame.
 *
 * Two ways to a rate call. One free body in free space at rest: its
 * problem does not depend on where it is or how it is turned (section 4),
 * so it is solved in the body's frame, planar where the body is, and
 * (U, Omega) turned by the pose. Anything else (several bodies, the wall,
 * a background flow, or lab_frame asked): the lab-frame solve of every
 * body at once (bodies.h), each free body force- and torque-free, a held
 * body (the anchored colony: its frame is the wall's, its pose fixed)
 * prescribed; also with tracers, a frame callback that wants forces, or
 * matrix_free. The steric repulsion (steric.h) keeps the bodies off each
 * other and the wall; a free body's blob through the wall at the start is
 * bad input (BAC_EINPUT), later a failure of the integration (BAC_ENUM, at
 * the time; rkck first retries the step shorter, integrate.h).
 *
 * Units: lengths in L_c of the first body (bac_body_length: N h for the
 * colony), times in the sliding period T, as `bacillaria run` reports
 * them. The result's trajectory is the poses at every output time
 * t_k = k / steps (k = 0 .. periods x steps).
 *
 * Memory: bac_evolve_run fills a result the caller frees with
 * bac_evolve_result_free. Nothing prints; progress through the callback.
 */
#ifndef BAC_EVOLVE_H
#define BAC_EVOLVE_H

#include <stddef.h>

#include "core/bac_err.h"
#include "core/mobility.h"
#include "evolve/integrate.h"
#include "evolve/steric.h"
#include "model/body.h"
#include "model/scene.h"

#define BAC_EVOLVE_BODIES_MAX 64
#define BAC_EVOLVE_TRACERS_MAX 100000

typedef struct {
    bac_scene scene; /* a borrow (scene.h): its sliding data live as long as the run */
    bac_pose start;  /* centre in L_c, orientation body -> lab */
    double phase;    /* the sliding's time at t = 0, in T */
} bac_evolve_body;

/* What the caller sees at each output time (bac_evolve_opts.frame): the
 * bodies placed there, in the lab frame. Everything is the engine's and
 * valid only during the call. */
typedef struct {
    const bac_body *body; /* its kind, layout and sliding (bac_body_rods at `time`) */
    double time;          /* its sliding's time: t + its phase, T */
    size_t first, count;  /* its blobs in pos and force */
    int held;             /* prescribed (the anchored colony: its frame the wall's) */
} bac_evolve_frame_body;

typedef struct {
    size_t row;                        /* the output row, 0 the start */
    double t;                          /* T */
    size_t nbodies;
    const bac_pose *pose;              /* nbodies poses (centres in L_c) */
    const bac_evolve_frame_body *bodies;
    size_t nblobs;
    const double *pos;                 /* 3 nblobs: every blob, lab frame, h */
    const double *force;               /* 3 nblobs: each blob's force on the fluid
                                          (mu = 1, h, T), from a solve at this
                                          state; NULL unless frame_forces */
    double blob_radius, length;        /* h; L_c in h */
    const double *grad;                /* the background flow's gradient (1/T) */
    const bac_mobility *kernel;        /* of the solves: NULL RPY, else the wall's */
    size_t ntracers;
    const double *tracer;              /* 3 ntracers, L_c */
} bac_evolve_frame;

typedef struct {
    bac_integrator_method method;
    int steps;       /* output times (and fixed-step steps) a period, >= 2 */
    double periods;  /* the span, in T, > 0 */
    double tol;      /* rkck: the error allowed in a step (integrate.h) */
    double grad[9];  /* background flow u_inf = G r, row-major (u_i = G_ij r_j), 1/T,
                        lab frame, r from the origin; traceless; all 0: at rest.
                        Above the wall only G_xz and G_yz (a shear along it) */
    int above_wall;  /* the no-slip wall z = 0 under the bodies (the wall kernel);
                        implied by a held body */
    int lab_frame;   /* 1: the lab-frame solve even for one free body (a check of
                        the shortcut) */
    int matrix_free; /* 1: the lab-frame solve by CG to 1e-10, the mobility never
                        stored (bodies.h, bac_bodies_new_cg): for scenes whose dense
                        matrix does not fit; the shortcut is not taken */
    /* The steric repulsion between blobs of different bodies and from the
     * wall (steric.h): its law's parameters, a field left 0 steric.h's
     * default (the cutoff: contact + 20 ranges); no_steric 1: none (the
     * smallest gap is measured all the same). Each free body's load is
     * its blobs' repulsion, about its centre. */
    bac_steric steric;
    int no_steric;
    /* Threads of the solves (OpenBLAS's and the kernels' assembly), 0:
     * OpenMP's default. The numbers depend on it in their last bits (a
     * threaded factorisation adds in another order). */
    int threads;
    /* Tracers: points (radius 0) carried by the fluid, dx/dt = u_inf(x) +
     * the bodies' flow at x (the kernel's tracer velocity of the blob
     * forces, docs/model.md section 7); ntracers points, 3 each, L_c, lab
     * frame, at t = 0. A tracer asks for the lab-frame solve. */
    size_t ntracers;
    const double *tracers;
    /* After every output time: t reached of t_end (from the calling
     * thread). NULL: none. */
    void (*progress)(void *ctx, double t, double t_end);
    void *progress_ctx;
    /* At every output time, the start included, from the calling thread,
     * after progress: the scene there (bac_evolve_frame). frame_forces 1:
     * with the blob forces of one more solve at that state (the lab
     * frame's, so the body-frame shortcut is not taken: its numbers are
     * the same to round-off, docs/model.md section 13). A status other
     * than BAC_OK, the callback's err filled, stops the run there with
     * it (the rows reached are kept): a movie's write that failed, an
     * explorer that starts again. NULL: none. */
    bac_status (*frame)(void *ctx, const bac_evolve_frame *f, bac_err *err);
    void *frame_ctx;
    int frame_forces;
} bac_evolve_opts;

typedef struct {
    size_t nbodies;
    size_t nrows;              /* output times: periods x steps + 1 */
    double *t;                 /* nrows, in T */
    bac_pose *pose;            /* nrows x nbodies: row r, body b at [r nbodies + b] */
    size_t ntracers;
    double *tracer;            /* nrows x ntracers x 3: row r, tracer j at
                                  [3 (r ntracers + j)], L_c; NULL without */
    double length;             /* the length unit L_c, in h */
    int blobs, unknowns;       /* of the bodies together; unknowns of one solve */
    int planar;                /* every solve took the planar path */
    int wall;                  /* the bodies were above the wall z = 0 */
    int threads;               /* of the solves */
    bac_steric_gap min_gap;    /* the smallest gap between bodies or to the wall
                                  at any solve (steps' stages included), h;
                                  kind NONE with one body and no wall */
    double min_gap_t;          /* when, in T */
    bac_steric_gap path_gap;   /* the smallest gap on the path: at the output
                                  times only, the integrated states (a step's
                                  trial stages, which min_gap counts, can
                                  overlap where the path does not); kind NONE
                                  as min_gap's */
    double path_gap_t;         /* when, in T */
    bac_integrator_stats stats;
    double seconds;            /* wall time of the integration */
} bac_evolve_result;

void bac_evolve_opts_default(bac_evolve_opts *opts);

bac_status bac_evolve_run(const bac_evolve_body *bodies, size_t nbodies,
                          const bac_evolve_opts *opts, bac_evolve_result *out, bac_err *err);

void bac_evolve_result_free(bac_evolve_result *r); /* NULL or zeroed: a no-op */

#endif
