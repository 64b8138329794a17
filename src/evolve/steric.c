/*
 * steric.c: the steric repulsion, see steric.h.
 *
 * Three passes over the bodies: the wall (every blob, O(n)); the pairs of
 * bodies whose bounding spheres come within the cutoff (forces and gaps);
 * then the pairs beyond it whose spheres' gap is below the smallest gap met
 * so far (gaps only), which keeps the smallest gap exact without paying
 * for far pairs once a near one, or the wall, is known. The spheres are
 * recomputed for every pair rather than stored, so that nothing is
 * allocated: O(n) a pair, small beside its blob pairs.
 */
#include "evolve/steric.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void bac_steric_default(bac_steric *s)
{
    s->strength = BAC_STERIC_STRENGTH;
    s->range = BAC_STERIC_RANGE;
    s->contact = BAC_STERIC_CONTACT;
    s->cutoff = BAC_STERIC_CUTOFF;
}

bac_status bac_steric_check(const bac_steric *s, bac_err *err)
{
    if (!(isfinite(s->strength) && s->strength > 0.0))
        return bac_fail(err, BAC_EINPUT,
                        "steric: strength F_0 must be finite and > 0 (mu h^2/T), got %g",
                        s->strength);
    if (!(isfinite(s->range) && s->range > 0.0))
        return bac_fail(err, BAC_EINPUT, "steric: range delta must be finite and > 0 (h), got %g",
                        s->range);
    if (!(isfinite(s->contact) && s->contact >= 0.0))
        return bac_fail(err, BAC_EINPUT,
                        "steric: contact gap d_0 must be finite and >= 0 (h), got %g", s->contact);
    if (!(isfinite(s->cutoff) && s->cutoff > s->contact))
        return bac_fail(err, BAC_EINPUT,
                        "steric: cutoff must be finite and > the contact gap %g h, got %g h",
                        s->contact, s->cutoff);
    return BAC_OK;
}

double bac_steric_law(const bac_steric *s, double d)
{
    if (d >= s->cutoff)
        return 0.0;
    if (d <= s->contact)
        return s->strength;
    return s->strength * exp(-(d - s->contact) / s->range);
}

/* A body's blobs inside a sphere: the centre of their box, and the largest
 * distance of a blob's centre from it. */
typedef struct {
    double c[3], r;
} sphere;

static sphere body_sphere(const double *pos, size_t first, size_t count)
{
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t i = first; i < first + count; i++)
        for (int k = 0; k < 3; k++) {
            lo[k] = fmin(lo[k], pos[3 * i + k]);
            hi[k] = fmax(hi[k], pos[3 * i + k]);
        }
    sphere s = {{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])}, 0.0};
    double r2 = 0.0;
    for (size_t i = first; i < first + count; i++) {
        double dx = pos[3 * i] - s.c[0], dy = pos[3 * i + 1] - s.c[1], dz = pos[3 * i + 2] - s.c[2];
        r2 = fmax(r2, dx * dx + dy * dy + dz * dz);
    }
    s.r = sqrt(r2);
    return s;
}

/* The smallest gap any blob pair of two bodies can have, from their
 * spheres, less a margin for the round-off of the bound itself (so that a
 * pair is never skipped for a bound that rounding pushed past the truth),
 * and the unit vector from c's centre to b's (e_z when they coincide). */
static double spheres_gap(const sphere *sb, const sphere *sc, double a, double unit[3])
{
    double d[3] = {sb->c[0] - sc->c[0], sb->c[1] - sc->c[1], sb->c[2] - sc->c[2]};
    double dist = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int k = 0; k < 3; k++)
        unit[k] = dist > 0.0 ? d[k] / dist : (k == 2);
    double scale = dist + sb->r + sc->r + 2.0 * a;
    return dist - sb->r - sc->r - 2.0 * a - 1e-12 * scale;
}

/* What a pass over the blob pairs of two bodies needs. */
typedef struct {
    const bac_steric *s;
    double a;
    const double *pos;
    double *force; /* NULL: gaps only */
    bac_steric_gap *best;
} pair_pass;

static void keep_gap(bac_steric_gap *best, double d, bac_steric_gap_kind kind,
                     bac_steric_site one, bac_steric_site other)
{
    if (d < best->gap) {
        best->gap = d;
        best->kind = kind;
        best->one = one;
        best->other = other;
    }
}

/* Bodies b (blobs [fb, fb + nb)) and c ([fc, fc + nc)): every blob pair's
 * gap, and with p->force the repulsion, along r_i - r_j or, for blobs at
 * one point, along `unit` (c's centre to b's). */
static void pair_bodies(const pair_pass *p, size_t b, size_t fb, size_t nb, size_t c, size_t fc,
                        size_t nc, const double unit[3])
{
    const double *pos = p->pos;
    for (size_t i = fb; i < fb + nb; i++)
        for (size_t j = fc; j < fc + nc; j++) {
            double dx[3] = {pos[3 * i] - pos[3 * j], pos[3 * i + 1] - pos[3 * j + 1],
                            pos[3 * i + 2] - pos[3 * j + 2]};
            double r = sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
            double d = r - 2.0 * p->a;
            if (d < p->best->gap)
                keep_gap(p->best, d, BAC_STERIC_GAP_PAIR,
                         (bac_steric_site){.body = b, .blob = i, .index = i - fb},
                         (bac_steric_site){.body = c, .blob = j, .index = j - fc});
            if (!p->force || d >= p->s->cutoff)
                continue;
            double f = bac_steric_law(p->s, d);
            for (int k = 0; k < 3; k++) {
                double fk = f * (r > 0.0 ? dx[k] / r : unit[k]);
                p->force[3 * i + k] += fk;
                p->force[3 * j + k] -= fk;
            }
        }
}

/* The wall on every blob of body b, [first, first + count). */
static void wall_body(const pair_pass *p, size_t b, size_t first, size_t count)
{
    for (size_t i = first; i < first + count; i++) {
        double d = p->pos[3 * i + 2] - p->a;
        keep_gap(p->best, d, BAC_STERIC_GAP_WALL,
                 (bac_steric_site){.body = b, .blob = i, .index = i - first},
                 (bac_steric_site){0});
        p->force[3 * i + 2] += bac_steric_law(p->s, d);
    }
}

/* The wall on every blob of every body. */
static void wall_pass(const pair_pass *p, size_t nbodies, const size_t *first,
                      const size_t *count)
{
    for (size_t b = 0; b < nbodies; b++)
        wall_body(p, b, first[b], count[b]);
}

void bac_steric_wall(const bac_steric *s, double a, const double *pos, size_t body,
                     size_t first, size_t count, double *force, bac_steric_gap *min_gap)
{
    pair_pass p = {.s = s, .a = a, .pos = pos, .force = force, .best = min_gap};
    wall_body(&p, body, first, count);
}

/* Every pair of bodies b < c: with near, those whose spheres come within
 * the cutoff, forces and gaps; without, the others whose spheres could
 * still hold a gap below the best so far, gaps only. */
static void body_pairs(pair_pass *p, size_t nbodies, const size_t *first, const size_t *count,
                       int near)
{
    double *force = p->force;
    for (size_t b = 0; b < nbodies; b++) {
        if (count[b] == 0)
            continue;
        sphere sb = body_sphere(p->pos, first[b], count[b]);
        for (size_t c = b + 1; c < nbodies; c++) {
            if (count[c] == 0)
                continue;
            sphere sc = body_sphere(p->pos, first[c], count[c]);
            double unit[3];
            double bound = spheres_gap(&sb, &sc, p->a, unit);
            int within = bound < p->s->cutoff;
            if (near != within || (!near && bound >= p->best->gap))
                continue;
            p->force = near ? force : NULL;
            pair_bodies(p, b, first[b], count[b], c, first[c], count[c], unit);
        }
    }
    p->force = force;
}

void bac_steric_forces(const bac_steric *s, double a, size_t nblobs, const double *pos,
                       size_t nbodies, const size_t *first, const size_t *count, int wall,
                       double *force, bac_steric_gap *min_gap)
{
    bac_steric_gap best = {.gap = INFINITY, .kind = BAC_STERIC_GAP_NONE};
    memset(force, 0, 3 * nblobs * sizeof *force);
    pair_pass p = {.s = s, .a = a, .pos = pos, .force = force, .best = &best};
    if (wall)
        wall_pass(&p, nbodies, first, count);
    body_pairs(&p, nbodies, first, count, 1);
    body_pairs(&p, nbodies, first, count, 0);
    if (min_gap)
        *min_gap = best;
}

void bac_steric_body_load(const double *pos, const double *force, size_t first, size_t count,
                          const double c[3], double F[3], double T[3])
{
    for (int k = 0; k < 3; k++)
        F[k] = T[k] = 0.0;
    for (size_t i = first; i < first + count; i++) {
        const double *f = force + 3 * i;
        double r[3] = {pos[3 * i] - c[0], pos[3 * i + 1] - c[1], pos[3 * i + 2] - c[2]};
        for (int k = 0; k < 3; k++)
            F[k] += f[k];
        T[0] += r[1] * f[2] - r[2] * f[1];
        T[1] += r[2] * f[0] - r[0] * f[2];
        T[2] += r[0] * f[1] - r[1] * f[0];
    }
}

char *bac_steric_gap_text(const bac_steric_gap *g, char *buf, size_t len)
{
    if (len == 0)
        return buf;
    switch (g->kind) {
    case BAC_STERIC_GAP_PAIR:
        snprintf(buf, len, "%.4g h between blob %zu of body %zu and blob %zu of body %zu", g->gap,
                 g->one.index + 1, g->one.body + 1, g->other.index + 1, g->other.body + 1);
        break;
    case BAC_STERIC_GAP_WALL:
        snprintf(buf, len, "%.4g h between blob %zu of body %zu and the wall", g->gap,
                 g->one.index + 1, g->one.body + 1);
        break;
    default:
        snprintf(buf, len, "none (no two bodies and no wall)");
    }
    return buf;
}
