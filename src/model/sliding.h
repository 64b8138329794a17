/*
 * sliding.h: a sliding law of the colony, as an instance of a law kind of
 * kinds.h (docs/model.md sections 1 and 9).
 *
 * A law gives, for every interface n = 1..N-1 (between rods n and n+1), the
 * relative displacement L_n(t) = x'_{n+1}(t) - x'_n(t) and its rate, with
 * period T. Internal units: lengths in h, times in T.
 *
 * The fields every law has are filled by bac_sliding_init from the scene
 * before the kind's own init: the number of interfaces, the amplitude
 * A = alpha L_r and the phase step dphi = 2 pi N_lambda / (N - 1) (what a
 * travelling wave uses; a law may ignore them). A kind keeps anything else
 * it needs in data, which it owns.
 *
 * Symmetry: a law whose kind declares BAC_SLIDING_HALF_ANTISYMMETRIC is
 * checked by bac_sliding_init on four instants, |L_n(t + T/2) + L_n(t)| and
 * the same for the rates within 1e-12 of the amplitude; a declaration that
 * does not hold is refused (BAC_EINPUT, naming the law, the interface and
 * the jump). bac_sliding_half_antisymmetric says whether it holds.
 */
#ifndef BAC_SLIDING_H
#define BAC_SLIDING_H

#include "core/bac_err.h"
#include "model/kinds.h"
#include "model/scene.h"

#define BAC_SLIDING_PI 3.14159265358979323846

/* Where a declared half-period symmetry is checked (laws here, bodies in
 * body.c): four irregular instants (in T), so that no harmonic hides
 * between them, and the tolerance relative to the amplitude or size. */
#define BAC_SYMMETRY_CHECKS 4
extern const double bac_symmetry_instants[BAC_SYMMETRY_CHECKS];
#define BAC_SYMMETRY_TOL 1e-12

typedef struct bac_sliding {
    const bac_sliding_kind *kind;
    int interfaces;   /* N - 1 */
    double amplitude; /* A = alpha L_r, h */
    double dphi;      /* phase step between neighbouring interfaces, rad */
    double nlambda;   /* the scene's N_lambda = (N - 1) dphi / (2 pi) */
    bac_waveform waveform; /* the scene's (travelling-wave laws) */
    double phase[BAC_WAVEFORM_MAX]; /* its phases in radians */
    int pure_sine;    /* the waveform is "1:1:0" */
    void *data;       /* the kind's own, freed by its release */
} bac_sliding;

/* The scene's law (its sliding-law parameter), set up and verified. */
bac_status bac_sliding_init(bac_sliding *self, const struct bac_scene *scene, bac_err *err);
/* A law of a given kind (a kind not in the registry: tests, libraries). */
bac_status bac_sliding_init_kind(bac_sliding *self, const bac_sliding_kind *kind,
                                 const struct bac_scene *scene, bac_err *err);
void bac_sliding_free(bac_sliding *self); /* NULL and a zeroed law are no-ops */

/* The sliding data the scene's law is (a kind with BAC_SLIDING_DATA and the
 * scene's sliding_table), or NULL for a law of parameters. */
const struct bac_sliding_data *bac_scene_sliding_data(const struct bac_scene *scene);

/* L_n(t) and dL_n/dt into L[0..N-2], dL[0..N-2] (either may be NULL). */
void bac_sliding_eval(const bac_sliding *self, double t, double *L, double *dL);

/* The law's symmetric instants (kinds.h): 1 and tm, tc filled, or 0 when
 * the law has none. */
int bac_sliding_symmetric_instants(const bac_sliding *self, double tm[2], double tc[2]);

/* The travelling-wave laws' own parameter, the waveform (docs/model.md
 * section 9): one row, which the laws wave and tapered both name as their
 * own (kinds.h: own), so they share one block of the scene
 * (bac_scene_waveform reads it). */
typedef struct {
    bac_waveform waveform;
} bac_travelling_own;
extern const struct bac_param bac_travelling_rows[];

/* For travelling-wave laws: the waveform g = sum c sin(k ph + p) and its
 * derivative dg/dph at the phase angle ph (rad); the pure sine is sin(ph)
 * and cos(ph) exactly. */
void bac_sliding_waveform(const bac_sliding *self, double ph, double *g, double *dg);
/* max over s of |g(s)| (the pure sine: 1; else from 4096 phases, then
 * refined by golden section around the largest). */
double bac_sliding_waveform_peak(const bac_sliding *self);
/* Every harmonic with c != 0 odd: g(s + 1/2) = -g(s). */
int bac_sliding_waveform_odd(const bac_sliding *self);

/* The symmetric instants of a travelling wave L_n = A_n g(t + (n - 1) dphi
 * / (2 pi)) with A_n = A_{N-n} and g one harmonic, g = c sin(2 pi s + p)
 * (the wave law and the tapered one share it; 0 for other waveforms): at
 * phase p = 0, with c = -N_lambda (N-2)/(N-1) the shape at
 * c - t is the top-bottom mirror (z' -> -z') of the shape at t, and at
 * t + 1/2 its left-right mirror (x' -> -x'); so the shape is mirror
 * symmetric about the mid-plane z' = 0 at t = c/2 (mod 1/2) and centrally
 * symmetric at t = c/2 + 1/4 (mod 1/2); a phase p shifts them by
 * -p / (2 pi). */
int bac_sliding_travelling_instants(const bac_sliding *self, double tm[2], double tc[2]);

/* The kind declares the half-period antisymmetry (and init verified it). */
int bac_sliding_half_antisymmetric(const bac_sliding *self);

#endif
