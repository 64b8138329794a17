/*
 * streamlines.h: evenly spaced streamlines of a bac_field (docs/model.md
 * section 7), after Jobard & Lefer (1997), "Creating evenly-spaced
 * streamlines of arbitrary density", Visualization in Scientific Computing
 * '97, pp. 43-55.
 *
 * What: polylines in the x-z plane that follow the in-plane velocity of a
 * bac_field (bilinear, flow.h), spaced about dsep apart everywhere the flow
 * is not stagnant, instead of a fixed rake of seeds.
 *
 * Method:
 *  - a line is integrated with classic RK4 on the NORMALISED direction
 *    u / |u| (so the step is arc length, in the field's length unit), both
 *    ways from its seed;
 *  - it stops at the domain edge, where |u| < 1e-4 of the grid's largest
 *    speed (stagnation), when it closes on itself (it comes back within
 *    dtest = dtest_ratio * dsep of its seed: it is then run up to its
 *    closest approach and joined to the seed, first point == last point),
 *    when a new point would be closer than dtest to another line, or closer
 *    than dtest to a part of itself more than 2 dtest away along it (a
 *    spiral winding onto itself);
 *  - distances are to the lines' points (the paper's choice), found through a
 *    uniform background grid of cell size dsep, so each query visits 3 x 3
 *    cells;
 *  - seeds: the first at the domain centre (or, if the flow is stagnant
 *    there, the fastest node); then, line by line in the order accepted, the
 *    candidates at distance dsep on either side (along the normal) of every
 *    point of the line; a candidate is taken if no point of any line is
 *    closer than dsep. Lines shorter than two steps are dropped.
 * Every point of a line is at least dtest from every point of every other
 * line (tests/test_flow.c checks it).
 *
 * What not: no tapering of line ends, no arrows, no 3D; the field is not
 * copied (it must outlive the call only).
 *
 * Ownership: bac_streamlines_compute fills *out with malloc'd lines that the
 * caller releases with bac_streamlines_free (a zeroed struct, as left on
 * failure, is a no-op to free). Nothing prints.
 */
#ifndef BAC_STREAMLINES_H
#define BAC_STREAMLINES_H

#include "core/bac_err.h"
#include "flow/flow.h"

typedef struct {
    int n;        /* points */
    double *x, *z; /* n each, in the direction of the flow */
} bac_polyline;

typedef struct {
    int count;
    bac_polyline *lines;
} bac_streamlines;

/* dsep > 0 the separation; dtest_ratio in (0, 1] (0.5 is the paper's);
 * step in (0, dsep] the RK4 arc-length step; max_lines >= 1 a cap on the
 * number of lines. A field with no flowing node gives count = 0 and BAC_OK. */
bac_status bac_streamlines_compute(const bac_field *f, double dsep, double dtest_ratio,
                                   double step, int max_lines, bac_streamlines *out,
                                   bac_err *err);

void bac_streamlines_free(bac_streamlines *s);

#endif
