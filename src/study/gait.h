/*
 * gait.h: families of sliding laws to search for better gaits than a
 * travelling sine wave (docs/model.md section 11), and the objective of one
 * member. The search itself (NLopt) is src/study/gait_search.h; this is
 * what it evaluates.
 *
 * A member is a parameter vector x; it becomes sliding data (a uniform
 * table, src/kinds/sliding_table.h, read by the law "table" with
 * trigonometric interpolation, exact for these band-limited laws when the
 * rows are at least 2 k_max + 1), so the best member is written as a
 * `--sliding` file that `run` reads back and gives the same numbers.
 * Every family keeps neighbouring cells overlapping by construction:
 * max_t |L_n(t)| = alpha L_r for every interface.
 *
 *   step      one parameter, the phase step dphi between neighbouring
 *             interfaces of the sine wave: L_n = A sin(2 pi t + (n - 1)
 *             dphi), the seed study's family (N_lambda = (N - 1) dphi /
 *             (2 pi)); what `optimize` searches, for checking the search.
 *   phases    N - 2 parameters, every interface's own phase (the first is
 *             0: a common shift is a shift in time): L_n = A sin(2 pi t +
 *             phi_n).
 *   harmonics the travelling wave of section 9 with K_h harmonics: the phase
 *             step dphi, then for k = 2..K_h a relative amplitude and a
 *             phase (2 K_h - 1 parameters), the waveform scaled to peak 1.
 *   interfaces every interface its own waveform of K_h harmonics (issue
 *             15's family c): its peak r_n (a fraction of alpha L_r, in
 *             [0.05, 1]: the constraint max |L_n| <= alpha L_r as the
 *             inequality it is), its phase phi_n (the first is 0), and for
 *             k = 2..K_h a relative amplitude c_nk and phase p_nk:
 *             L_n = r_n A w_n(t) / max|w_n|, w_n = sin(2 pi t + phi_n) +
 *             sum_k c_nk sin(2 pi k t + p_nk); 2 K_h (N - 1) - 1
 *             parameters, laid out r_1..r_{N-1}, phi_2..phi_{N-1}, then
 *             interface by interface c_n2, p_n2, ..., c_nK, p_nK. With
 *             K_h = 1: amplitude and phase of every interface, 2 (N - 1) - 1.
 *
 * Units: lengths h, times T; x in radians (phases) and 1 (amplitudes).
 * Nothing prints.
 */
#ifndef BAC_GAIT_H
#define BAC_GAIT_H

#include "core/bac_err.h"
#include "period/period.h"
#include "model/scene.h"
#include "kinds/sliding_table.h"

/* The families' names, in the order of bac_gait_family (a choice list:
 * bac_choice_word, the option --family). */
#define BAC_GAIT_FAMILIES "step|phases|harmonics|interfaces"

typedef enum {
    BAC_GAIT_STEP,
    BAC_GAIT_PHASES,
    BAC_GAIT_HARMONICS,
    BAC_GAIT_INTERFACES
} bac_gait_family;

typedef enum {
    BAC_GAIT_ETA,     /* eta (free colony) */
    BAC_GAIT_SPEED,   /* |U_swim| at the power p_ref: |U| sqrt(p_ref / P) */
    BAC_GAIT_TURN,    /* |dtheta| a period */
    BAC_GAIT_PUMPING, /* |Q_mean| (--wall) */
    BAC_GAIT_EPSILON  /* epsilon (--wall) */
} bac_gait_objective;

typedef struct {
    bac_gait_family family;
    int harmonics;  /* K_h, families harmonics and interfaces */
    bac_gait_objective objective;
    double p_ref;   /* BAC_GAIT_SPEED: the power to compare at */
} bac_gait;

/* Parameters of the family for N rods. */
int bac_gait_nparams(const bac_gait *g, int nrods);

/* The family's box (lo, hi) and the sine wave of phase step dphi as its
 * member x0 (phases wrapped into (-pi, pi], inside the box). */
void bac_gait_bounds(const bac_gait *g, int nrods, double dphi, double *lo, double *hi,
                     double *x0);

/* The member xf of family `from` as the same member xt of family `to`
 * (the sliding law itself unchanged, e.g. a harmonics member as an
 * interfaces member of as many harmonics or more: its phases k (n - 1)
 * dphi + p_k written per interface), for a search that goes on from another
 * family's best. BAC_EINPUT when `to` does not hold `from`'s members. */
bac_status bac_gait_embed(const bac_gait *from, const double *xf, const bac_gait *to,
                          int nrods, double *xt, bac_err *err);

/* The member x as a uniform table of `rows` rows (>= 2 k_max + 1; 0: the
 * default, 2 k_max + 1 and at least 4, so that the samples per period stay the
 * colony's rule and the step family is the sine law at the same samples),
 * L in h for the scene's amplitude and aspect.
 * Owned by the caller (bac_gait_table_free); *out is the caller's struct,
 * not a counted table, so a scene may only borrow it (scene.h: the scene
 * does not own it, and bac_scene_copy must not be asked to keep it). */
bac_status bac_gait_table(const bac_gait *g, const bac_scene *scene, const double *x, int rows,
                          bac_sliding_data *out, bac_err *err);
void bac_gait_table_free(bac_sliding_data *tab);

/* The objective of member x for the scene (its size, shape, quality,
 * wall): one period of the law table; *value is to be maximised. p (may be
 * NULL) gets the period (caller frees). */
bac_status bac_gait_value(const bac_gait *g, const bac_scene *scene, const double *x,
                          double *value, bac_period *p, bac_err *err);

/* The objective's value from a computed period. */
double bac_gait_objective_of(const bac_gait *g, const bac_period *p);

#endif
