/*
 * steric.h: the steric repulsion between bodies and between a body and the
 * wall (docs/model.md section 13): the external forces of a scene that
 * evolves in time, so that blobs never overlap the wall or another body's
 * blobs by more than the model allows.
 *
 * The law. Every pair of blobs of DIFFERENT bodies, at gap
 * d = |r_i - r_j| - 2a, and, with the wall (the plane z = 0, fluid above),
 * every blob, at gap d = z_i - a, repel with
 *     F(d) = F_0                          d <= d_0 (the cap; overlap too)
 *          = F_0 exp(-(d - d_0) / delta)  d_0 < d < cutoff
 *          = 0                            d >= cutoff
 * along r_i - r_j on blob i and the opposite on blob j (central, so the
 * pairs' forces sum to zero and so do their torques about any point), and
 * along +z from the wall. Blobs of one body never repel each other. This is
 * RigidMultiblobsWall's wall repulsion (an exponential of the gap, capped
 * at contact) applied to body pairs as well. The force jumps by
 * F_0 exp(-(cutoff - d_0) / delta) at the cutoff: 2.1e-9 F_0 with the
 * default 20 delta. Two blobs at the same point (a gap of -2a, which only
 * a failed step reaches) have no direction between them: they are pushed
 * apart along the line between their bodies' bounding-sphere centres, or
 * along z (the lower-numbered body's blob up) when those coincide too,
 * still with F_0 (never NaN).
 *
 * The defaults (bac_steric_default), measured on the default colony
 * (bac_scene_defaults: 16 rods of 16 blobs, a = 0.516 h, N h = 16 h), each
 * instant solved free (evolve/bodies.h, RPY in free space, the wall
 * kernel above the wall) at 32 times of a period: the largest blob force
 * |lambda_i| is 1671 mu h^2/T in free space (at t = 15/32 T); lying flat
 * above the wall it grows to 1902 with its lowest blob's centre 3 h up,
 * 2575 at 1 h and 3418 at 0.6 h (a gap of 0.084 h). The force along z that
 * would hold the flat colony still (its U_z at no load over its mobility
 * M_zz, one more solve) is at most 3150, 3745 and 3967 at those heights.
 *   F_0    = 5000 mu h^2/T: 3.0 times the free colony's largest blob force,
 *            and above the largest hold measured, so that one blob at
 *            contact can hold the whole colony off the wall; the gap a load
 *            L on n blobs at one height holds is delta ln(n F_0 / L): 0.023 h
 *            for one blob under 3967, 0.30 h for one rod's 16, 0.58 h for
 *            the flat colony's 256 (the reach of the repulsion);
 *   delta  = 0.1 h, a fifth of a: short against the blob, so that the
 *            repulsion leaves the hydrodynamics of bodies a blob apart alone;
 *   d_0    = 0: the cap from contact down;
 *   cutoff = 20 delta = 2 h (F there is 2.1e-9 F_0, 1e-5 mu h^2/T).
 * For a scene whose sliding is faster or slower, F_0 scales with its
 * largest blob force (tests/test_steric.c measures the ratio).
 * Stiffness: where the repulsion holds a body that approaches at speed V,
 * the gap relaxes at a rate of about V / delta, so an explicit step should
 * stay under about 2 delta / V (the integrator's stability, integrate.h).
 * Lying flat above the wall, the default colony's blobs move normal to it
 * at up to 0.78 h/T at a gap of 0.084 h and 6.7 h/T 3 h up (T / 34 then);
 * in free space its blobs' rigid speeds reach 193 h/T (its turning), which
 * would ask for T / 1000 where it meets another body edge on.
 *
 * The pairs: each body's bounding sphere (the centre of its blobs' box and
 * the largest distance of a blob from it) first; a pair of bodies whose
 * spheres' gap exceeds the cutoff has no force and is skipped, unless it
 * could hold a smaller gap than the smallest met so far, when only the
 * gaps are measured. So the smallest gap reported is exact whatever the
 * cutoff, and the cost is the blob pairs of the bodies within reach: O(n^2)
 * at worst (every body near every other), each pair a distance, and an
 * exponential within the cutoff; the bounding spheres cost O(n) for every
 * body of a pair, O(n nbodies) in all. Nothing is allocated, nothing
 * printed; positions must be finite (evolve/bodies.h refuses others).
 *
 * Units: lengths (a, positions, gaps, delta, d_0, cutoff) in h; forces in
 * mu h^2 / T (mu = 1, times in T); torques in mu h^3 / T.
 */
#ifndef BAC_STERIC_H
#define BAC_STERIC_H

#include <stddef.h>

#include "core/bac_err.h"

typedef struct {
    double strength; /* F_0, mu h^2/T: the force at contact and below (the cap), > 0 */
    double range;    /* delta, h: the e-folding length, > 0 */
    double contact;  /* d_0, h: the gap at and below which the force is F_0, >= 0 */
    double cutoff;   /* h: no force at this gap and beyond, > contact */
} bac_steric;

/* The defaults above: F_0 = 5000, delta = 0.1, d_0 = 0, cutoff = 2. */
#define BAC_STERIC_STRENGTH 5000.0
#define BAC_STERIC_RANGE 0.1
#define BAC_STERIC_CONTACT 0.0
#define BAC_STERIC_CUTOFF (20.0 * BAC_STERIC_RANGE)

void bac_steric_default(bac_steric *s);

/* BAC_EINPUT naming the field and its value for a strength or range not
 * > 0, a contact < 0, a cutoff not > contact, or any of them not finite. */
bac_status bac_steric_check(const bac_steric *s, bac_err *err);

/* The force of repulsion F(d) of the law above at gap d (h). */
double bac_steric_law(const bac_steric *s, double d);

typedef enum {
    BAC_STERIC_GAP_NONE = 0, /* nothing to measure: one body (or none) and no wall */
    BAC_STERIC_GAP_PAIR = 1, /* blob `one` and blob `other` of two bodies */
    BAC_STERIC_GAP_WALL = 2  /* blob `one` and the wall */
} bac_steric_gap_kind;

/* A blob: its body (0-based, an index of first/count), its index among all
 * blobs (of pos) and its index within its body (blob - first[body]). */
typedef struct {
    size_t body, blob, index;
} bac_steric_site;

/* The smallest gap met by a call, and where. With kind NONE, gap is
 * +INFINITY and the sites are zero; with WALL, `other` is zero. Of equal
 * gaps the first met is kept (the wall's before any pair's). */
typedef struct {
    double gap; /* h: below 0 for an overlap */
    bac_steric_gap_kind kind;
    bac_steric_site one, other; /* PAIR: one is of the lower-numbered body */
} bac_steric_gap;

/* The forces of repulsion on every blob into force (3 nblobs, packed xyz,
 * overwritten: blobs of no body get 0), pos 3 nblobs (lab, packed xyz),
 * blobs of radius a. Bodies b < nbodies are the ranges [first[b],
 * first[b] + count[b]) of the blobs, disjoint; wall nonzero: the wall at
 * z = 0 acts too. The smallest gap and its place into *min_gap (NULL: not
 * wanted). s must pass bac_steric_check. */
void bac_steric_forces(const bac_steric *s, double a, size_t nblobs, const double *pos,
                       size_t nbodies, const size_t *first, const size_t *count, int wall,
                       double *force, bac_steric_gap *min_gap);

/* The wall alone on body `body`'s blobs [first, first + count) (of pos,
 * packed xyz over all blobs): its repulsion added into force, and the
 * smallest gap kept in *min_gap (replaced where one of these blobs is
 * nearer the wall). For a caller whose bodies do not all feel the wall:
 * the anchored colony sits on it by design (evolve/evolve.c), so the
 * pairs come from bac_steric_forces with wall 0 and the wall from this for
 * the free bodies. */
void bac_steric_wall(const bac_steric *s, double a, const double *pos, size_t body,
                     size_t first, size_t count, double *force, bac_steric_gap *min_gap);

/* A body's total load from its blobs [first, first + count): F the sum of
 * force_i, T the sum of (r_i - c) x force_i, about the point c; pos and
 * force packed xyz over all blobs. What bac_bodies_body.force and .torque
 * take (evolve/bodies.h). */
void bac_steric_body_load(const double *pos, const double *force, size_t first, size_t count,
                          const double c[3], double F[3], double T[3]);

/* The gap in words into buf (len bytes, always terminated when len > 0),
 * bodies and blobs numbered from 1 as trajectory.csv numbers bodies:
 * "0.0123 h between blob 5 of body 1 and blob 12 of body 2",
 * "-0.002 h between blob 3 of body 1 and the wall", or "none (no two bodies
 * and no wall)". Returns buf. */
char *bac_steric_gap_text(const bac_steric_gap *g, char *buf, size_t len);

#endif
