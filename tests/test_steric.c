/*
 * test_steric.c: the steric repulsion (src/evolve/steric.h; docs/model.md
 * section 13). Tolerances are what was measured times a margin, both stated
 * at each check.
 *
 * - The law: two one-blob bodies at gaps d_0 + k delta repel with
 *   F_0 e^-k along r_i - r_j; at d_0 and below, overlap and coincidence
 *   included, with F_0 (finite, a direction); at the cutoff and beyond 0.
 * - Newton's third law: for three bodies of random blobs the forces sum to
 *   zero, and so do their torques about the origin (central pairs).
 * - No force between blobs of one body, however close.
 * - The wall: along +z only, the law in z - a; nothing with wall = 0.
 * - The smallest gap and its place, for configurations made for it; exact
 *   when the bodies are beyond the cutoff; +INFINITY with one body and no
 *   wall; the forces and gaps equal a brute-force sum over every pair for
 *   random scenes (so the bounding spheres skip nothing they should not).
 * - A body's load against a hand computation.
 * - bac_steric_check refuses each bad field, naming its value.
 * - The defaults against their measurement: F_0 over the default colony's
 *   largest blob force |lambda_i| over a period (the ratio printed).
 * - Timings (printed, not asserted).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/bac_clock.h"
#include "evolve/bodies.h"
#include "evolve/steric.h"
#include "model/body.h"
#include "model/scene.h"
#include "test_util.h"

static const double A = 0.5; /* blob radius of the made scenes, h */

static double urand(unsigned *state)
{
    *state = *state * 1103515245u + 12345u;
    return ((*state >> 8) & 0xffffff) / (double)0x1000000;
}

static double norm3(const double *v) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

/* Two one-blob bodies, blob 0 at the origin and blob 1 at x e (e a unit
 * vector): the force on each. */
static void one_pair(const bac_steric *s, double x, const double e[3], double f[6],
                     bac_steric_gap *g)
{
    double pos[6] = {0, 0, 0, x * e[0], x * e[1], x * e[2]};
    size_t first[2] = {0, 1}, count[2] = {1, 1};
    bac_steric_forces(s, A, 2, pos, 2, first, count, 0, f, g);
}

static void test_law(void **state)
{
    (void)state;
    bac_steric s;
    bac_steric_default(&s);
    const double ex[3] = {1, 0, 0};
    double f[6];
    bac_steric_gap g;
    /* Two contact gaps: the default 0 and 0.05 h. Measured: the largest
     * relative error of |F| against F_0 e^-k over k = 0 .. 19.5 is 3.7e-15
     * (round-off of the gap, about 1e-16 h, over delta): tolerance 1e-14. */
    for (int c = 0; c < 2; c++) {
        s.contact = c ? 0.05 : 0.0;
        double worst = 0.0;
        for (int k2 = 0; k2 < 40; k2++) {
            double k = 0.5 * k2;
            double d = s.contact + k * s.range;
            if (d >= s.cutoff)
                break;
            one_pair(&s, 2 * A + d, ex, f, &g);
            double want = s.strength * exp(-k);
            /* On blob 0 along r_0 - r_1 = -x, on blob 1 the opposite. */
            ASSERT_REL(-f[0], want, 1e-14);
            ASSERT_REL(f[3], want, 1e-14);
            assert_true(f[1] == 0.0 && f[2] == 0.0 && f[4] == 0.0 && f[5] == 0.0);
            worst = fmax(worst, fabs(f[3] - want) / want);
            assert_int_equal(g.kind, BAC_STERIC_GAP_PAIR);
            ASSERT_ABS(g.gap, d, 1e-15);
        }
        printf("law, d_0 = %g h: largest relative error of |F| %.2g\n", s.contact, worst);
    }
    s.contact = 0.05;
    /* A slanted pair: along r_i - r_j to round-off (measured below 1e-16
     * of F_0, printed): tolerance 1e-14 F_0. */
    const double e[3] = {0.48, -0.6, 0.64};
    one_pair(&s, 2 * A + s.contact + 3 * s.range, e, f, &g);
    double slant = 0.0;
    for (int k = 0; k < 3; k++) {
        slant = fmax(slant, fabs(f[3 + k] - s.strength * exp(-3.0) * e[k]) / s.strength);
        ASSERT_ABS(f[3 + k], s.strength * exp(-3.0) * e[k], 1e-14 * s.strength);
        assert_true(f[k] == -f[3 + k]);
    }
    printf("law, slanted pair: largest error %.2g of F_0\n", slant);
    /* At d_0 and below, touching, overlapping and at one point: F_0. */
    const double below[] = {s.contact, 0.5 * s.contact, 0.0, -0.3, -2 * A + 1e-9};
    for (size_t k = 0; k < sizeof below / sizeof below[0]; k++) {
        one_pair(&s, 2 * A + below[k], ex, f, &g);
        ASSERT_REL(f[3], s.strength, 1e-15);
        ASSERT_ABS(g.gap, below[k], 1e-15);
    }
    one_pair(&s, 0.0, ex, f, &g);
    /* Coincident one-blob bodies: their centres coincide too, so along z,
     * the first body up. */
    assert_true(f[0] == 0.0 && f[1] == 0.0 && f[2] == s.strength);
    assert_true(f[3] == 0.0 && f[4] == 0.0 && f[5] == -s.strength);
    ASSERT_ABS(g.gap, -2 * A, 1e-15);
    /* Coincident blobs of two-blob bodies with centres at x = -0.5 and
     * 0.5: along the centres' line. Blob 0 (body 0, at the origin) gets
     * -F_0 e_x from its twin and -F_0 e_x from blob 3 (x = 1, gap 0). */
    {
        double pos[12] = {0, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0}, f4[12];
        size_t first[2] = {0, 2}, count[2] = {2, 2};
        bac_steric_forces(&s, A, 4, pos, 2, first, count, 0, f4, &g);
        assert_true(f4[0] == -2 * s.strength && f4[1] == 0.0 && f4[2] == 0.0);
        assert_true(f4[6] == 2 * s.strength && f4[7] == 0.0 && f4[8] == 0.0);
        for (int i = 0; i < 12; i++)
            assert_true(isfinite(f4[i]));
    }
    /* The cutoff: a force just inside, exactly 0 at it and beyond. */
    one_pair(&s, 2 * A + s.cutoff * (1 - 1e-9), ex, f, &g);
    assert_true(f[3] > 0.0);
    const double beyond[] = {s.cutoff, 1.5 * s.cutoff, 100.0};
    for (size_t k = 0; k < sizeof beyond / sizeof beyond[0]; k++) {
        one_pair(&s, 2 * A + beyond[k], ex, f, &g);
        for (int i = 0; i < 6; i++)
            assert_true(f[i] == 0.0);
        ASSERT_ABS(g.gap, beyond[k], 1e-13);
    }
    assert_true(bac_steric_law(&s, s.cutoff) == 0.0);
    assert_true(bac_steric_law(&s, -1e300) == s.strength);
}

/* nb bodies of m random blobs each in cubes of side `side`, their corners
 * `step` apart along x (and alternately up in y). */
static void random_bodies(unsigned *seed, size_t nb, size_t m, double side, double step,
                          double *pos, size_t *first, size_t *count)
{
    for (size_t b = 0; b < nb; b++) {
        first[b] = b * m;
        count[b] = m;
        for (size_t i = 0; i < m; i++) {
            double *p = pos + 3 * (b * m + i);
            p[0] = b * step + side * urand(seed);
            p[1] = (b % 2) * 0.5 * step + side * urand(seed);
            p[2] = 1.0 + side * urand(seed);
        }
    }
}

static void test_newton(void **state)
{
    (void)state;
    bac_steric s;
    bac_steric_default(&s);
    enum { NB = 3, M = 40, N = NB * M };
    double pos[3 * N], f[3 * N];
    size_t first[NB], count[NB];
    unsigned seed = 7;
    double worst_f = 0.0, worst_t = 0.0;
    for (int trial = 0; trial < 20; trial++) {
        random_bodies(&seed, NB, M, 3.0, 2.0, pos, first, count);
        bac_steric_forces(&s, A, N, pos, NB, first, count, 0, f, NULL);
        double sum[3] = {0}, torque[3] = {0}, fscale = 0.0, tscale = 0.0;
        int pushed = 0;
        for (size_t i = 0; i < N; i++) {
            const double *r = pos + 3 * i, *fi = f + 3 * i;
            double t[3] = {r[1] * fi[2] - r[2] * fi[1], r[2] * fi[0] - r[0] * fi[2],
                           r[0] * fi[1] - r[1] * fi[0]};
            for (int k = 0; k < 3; k++) {
                sum[k] += fi[k];
                torque[k] += t[k];
            }
            fscale += norm3(fi);
            tscale += norm3(r) * norm3(fi);
            pushed += norm3(fi) > 0.0;
        }
        /* The bodies overlap: most blobs are pushed (so the sums are not
         * trivially 0). */
        assert_true(pushed > N / 4);
        /* Measured: |sum| / sum |f| up to 1.3e-16, |torque| / sum |r||f|
         * up to 1.2e-16: tolerance 1e-14. */
        worst_f = fmax(worst_f, norm3(sum) / fscale);
        worst_t = fmax(worst_t, norm3(torque) / tscale);
        assert_true(norm3(sum) <= 1e-14 * fscale);
        assert_true(norm3(torque) <= 1e-14 * tscale);
    }
    printf("newton: |sum F| / sum |f| <= %.2g, |sum r x f| / sum |r||f| <= %.2g\n", worst_f,
           worst_t);
}

static void test_same_body(void **state)
{
    (void)state;
    bac_steric s;
    bac_steric_default(&s);
    /* One body of 30 blobs 0.01 h apart, overlapping each other; another
     * body far away: no force at all, and only the far pair's gap. */
    enum { N = 31 };
    double pos[3 * N], f[3 * N];
    for (size_t i = 0; i < 30; i++) {
        pos[3 * i] = 0.01 * i;
        pos[3 * i + 1] = 0.0;
        pos[3 * i + 2] = 5.0;
    }
    pos[90] = 50.0, pos[91] = 0.0, pos[92] = 5.0;
    size_t first[2] = {0, 30}, count[2] = {30, 1};
    bac_steric_gap g;
    bac_steric_forces(&s, A, 30, pos, 1, first, count, 0, f, &g);
    for (size_t i = 0; i < 3 * 30; i++)
        assert_true(f[i] == 0.0);
    assert_int_equal(g.kind, BAC_STERIC_GAP_NONE);
    assert_true(isinf(g.gap) && g.gap > 0);
    bac_steric_forces(&s, A, N, pos, 2, first, count, 0, f, &g);
    for (size_t i = 0; i < 3 * N; i++)
        assert_true(f[i] == 0.0);
    assert_int_equal(g.kind, BAC_STERIC_GAP_PAIR);
    ASSERT_ABS(g.gap, 50.0 - 0.29 - 2 * A, 1e-13);
}

static void test_wall(void **state)
{
    (void)state;
    bac_steric s;
    bac_steric_default(&s);
    s.contact = 0.02;
    /* One body of blobs at gaps d_0 + k delta from the wall, at random x, y;
     * and some below the wall. */
    enum { N = 30 };
    double pos[3 * N], f[3 * N], gap[N];
    unsigned seed = 3;
    for (size_t i = 0; i < N; i++) {
        gap[i] = i < 25 ? s.contact + i * s.range : -0.1 * (i - 24);
        pos[3 * i] = 40 * urand(&seed);
        pos[3 * i + 1] = 40 * urand(&seed);
        pos[3 * i + 2] = A + gap[i];
    }
    size_t first = 0, count = N;
    bac_steric_gap g;
    bac_steric_forces(&s, A, N, pos, 1, &first, &count, 1, f, &g);
    double werr = 0.0;
    for (size_t i = 0; i < N; i++) {
        assert_true(f[3 * i] == 0.0 && f[3 * i + 1] == 0.0);
        double want = gap[i] >= s.cutoff  ? 0.0
                      : gap[i] <= s.contact ? s.strength
                                            : s.strength * exp(-(gap[i] - s.contact) / s.range);
        /* Measured relative error up to 3.5e-15 (the gap's round-off over
         * delta): tolerance 1e-14. */
        if (want == 0.0) {
            assert_true(f[3 * i + 2] == 0.0);
        } else {
            ASSERT_REL(f[3 * i + 2], want, 1e-14);
            werr = fmax(werr, fabs(f[3 * i + 2] - want) / want);
        }
    }
    printf("wall: largest relative error of F %.2g\n", werr);
    assert_int_equal(g.kind, BAC_STERIC_GAP_WALL);
    assert_int_equal(g.one.blob, N - 1);
    ASSERT_ABS(g.gap, gap[N - 1], 1e-15);
    /* the wall alone for one body (what evolve uses for its free bodies):
     * the same forces and gap, added to what force holds */
    double fw[3 * N];
    memset(fw, 0, sizeof fw);
    bac_steric_gap gw = {.gap = INFINITY, .kind = BAC_STERIC_GAP_NONE};
    bac_steric_wall(&s, A, pos, 0, first, count, fw, &gw);
    assert_memory_equal(fw, f, sizeof fw);
    assert_true(gw.kind == g.kind && gw.gap == g.gap && gw.one.blob == g.one.blob);
    bac_steric_forces(&s, A, N, pos, 1, &first, &count, 0, f, &g);
    for (size_t i = 0; i < 3 * N; i++)
        assert_true(f[i] == 0.0);
    assert_int_equal(g.kind, BAC_STERIC_GAP_NONE);
}

/* A body of m blobs on a line along x from (x0, y, z), spacing 0.6 h. */
static void line(double *pos, size_t first, size_t m, double x0, double y, double z)
{
    for (size_t i = 0; i < m; i++) {
        pos[3 * (first + i)] = x0 + 0.6 * i;
        pos[3 * (first + i) + 1] = y;
        pos[3 * (first + i) + 2] = z;
    }
}

static void test_min_gap(void **state)
{
    (void)state;
    bac_steric s;
    bac_steric_default(&s);
    /* Three lines of 8 blobs: body 0 high and far, body 1 at y = 0 and
     * body 2 at y = 1.03 + its blob 4 nudged towards body 1's blob 2 (the
     * closest pair: gap 0.01 h), every blob 1 h above the wall (gap 0.5). */
    enum { M = 8, N = 3 * M };
    double pos[3 * N], f[3 * N];
    size_t first[3] = {0, M, 2 * M}, count[3] = {M, M, M};
    line(pos, 0, M, 0.0, 20.0, 1.0);
    line(pos, M, M, 0.0, 0.0, 1.0);
    line(pos, 2 * M, M, 0.0, 1.03, 1.0);
    pos[3 * (2 * M + 4)] = pos[3 * (M + 2)];
    pos[3 * (2 * M + 4) + 1] = 1.01;
    bac_steric_gap g;
    char text[128];
    bac_steric_forces(&s, A, N, pos, 3, first, count, 1, f, &g);
    assert_int_equal(g.kind, BAC_STERIC_GAP_PAIR);
    ASSERT_ABS(g.gap, 0.01, 1e-15);
    assert_int_equal(g.one.body, 1);
    assert_int_equal(g.one.index, 2);
    assert_int_equal(g.one.blob, M + 2);
    assert_int_equal(g.other.body, 2);
    assert_int_equal(g.other.index, 4);
    assert_int_equal(g.other.blob, 2 * M + 4);
    assert_string_equal(bac_steric_gap_text(&g, text, sizeof text),
                        "0.01 h between blob 3 of body 2 and blob 5 of body 3");
    /* Body 0's blob 6 lowered to 0.005 h above the wall: the wall's. */
    pos[3 * 6 + 2] = A + 0.005;
    bac_steric_forces(&s, A, N, pos, 3, first, count, 1, f, &g);
    assert_int_equal(g.kind, BAC_STERIC_GAP_WALL);
    ASSERT_ABS(g.gap, 0.005, 1e-15);
    assert_int_equal(g.one.body, 0);
    assert_int_equal(g.one.index, 6);
    assert_string_equal(bac_steric_gap_text(&g, text, sizeof text),
                        "0.005 h between blob 7 of body 1 and the wall");
    /* Without the wall, the pair again. */
    bac_steric_forces(&s, A, N, pos, 3, first, count, 0, f, &g);
    assert_int_equal(g.kind, BAC_STERIC_GAP_PAIR);
    ASSERT_ABS(g.gap, 0.01, 1e-15);
    /* Bodies beyond the cutoff (body 0 alone with body 1 moved 10 h away):
     * no force, the gap still exact. */
    line(pos, M, M, 0.0, 30.0, 1.0);
    bac_steric_forces(&s, A, 2 * M, pos, 2, first, count, 0, f, &g);
    for (size_t i = 0; i < 3 * 2 * M; i++)
        assert_true(f[i] == 0.0);
    assert_int_equal(g.kind, BAC_STERIC_GAP_PAIR);
    ASSERT_ABS(g.gap, 10.0 - 2 * A, 1e-13);
    /* One body, no wall: nothing to measure. */
    bac_steric_forces(&s, A, M, pos, 1, first, count, 0, f, &g);
    assert_int_equal(g.kind, BAC_STERIC_GAP_NONE);
    assert_true(isinf(g.gap) && g.gap > 0);
    assert_string_equal(bac_steric_gap_text(&g, text, sizeof text),
                        "none (no two bodies and no wall)");
}

/* Every pair of blobs of different bodies and every blob with the wall,
 * no bounding spheres: the reference the module must equal. */
static void brute_force(const bac_steric *s, size_t n, const double *pos, size_t nb,
                        const size_t *first, const size_t *count, int wall, double *f,
                        double *gap)
{
    memset(f, 0, 3 * n * sizeof *f);
    *gap = INFINITY;
    for (size_t i = 0; wall && i < n; i++) {
        *gap = fmin(*gap, pos[3 * i + 2] - A);
        f[3 * i + 2] += bac_steric_law(s, pos[3 * i + 2] - A);
    }
    for (size_t b = 0; b < nb; b++)
        for (size_t c = b + 1; c < nb; c++)
            for (size_t i = first[b]; i < first[b] + count[b]; i++)
                for (size_t j = first[c]; j < first[c] + count[c]; j++) {
                    double dx[3], r = 0.0;
                    for (int k = 0; k < 3; k++) {
                        dx[k] = pos[3 * i + k] - pos[3 * j + k];
                        r += dx[k] * dx[k];
                    }
                    r = sqrt(r);
                    *gap = fmin(*gap, r - 2 * A);
                    double F = bac_steric_law(s, r - 2 * A);
                    for (int k = 0; k < 3; k++) {
                        f[3 * i + k] += F * dx[k] / r;
                        f[3 * j + k] -= F * dx[k] / r;
                    }
                }
}

static void test_against_brute_force(void **state)
{
    (void)state;
    bac_steric s;
    bac_steric_default(&s);
    enum { NB = 5, M = 12, N = NB * M };
    double pos[3 * N], f[3 * N], ref[3 * N], gap;
    size_t first[NB], count[NB];
    unsigned seed = 11;
    /* Bodies 2 h wide, their corners 1.5 h to 6 h apart: some pairs
     * overlap, some are within the cutoff, some beyond. */
    double worst = 0.0;
    for (int trial = 0; trial < 60; trial++) {
        double step = 1.5 + 4.5 * (trial % 10) / 9.0;
        random_bodies(&seed, NB, M, 2.0, step, pos, first, count);
        int wall = trial % 2;
        bac_steric_gap g;
        bac_steric_forces(&s, A, N, pos, NB, first, count, wall, f, &g);
        brute_force(&s, N, pos, NB, first, count, wall, ref, &gap);
        /* Measured: 3e-16 of the largest force (the same sums in the
         * same order, F dx / r rounded otherwise): tolerance 1e-14. */
        double fmaxv = 0.0, err = 0.0;
        for (size_t i = 0; i < 3 * N; i++) {
            fmaxv = fmax(fmaxv, fabs(ref[i]));
            err = fmax(err, fabs(f[i] - ref[i]));
        }
        worst = fmax(worst, fmaxv > 0 ? err / fmaxv : err);
        assert_true(err <= 1e-14 * fmaxv);
        assert_true(g.gap == gap);
    }
    printf("against every pair: largest force difference %.2g of the largest force\n", worst);
}

static void test_body_load(void **state)
{
    (void)state;
    /* Blob 0 is not of the body; blobs 1 and 2 are:
     * r_1 - c = (1, 0, -1), f_1 = (0, 1, 0): r x f = (1, 0, 1);
     * r_2 - c = (0, 2, -1), f_2 = (0, 0, 3): r x f = (6, 0, 0). */
    const double pos[9] = {9, 9, 9, 1, 0, 0, 0, 2, 0};
    const double force[9] = {5, 5, 5, 0, 1, 0, 0, 0, 3};
    const double c[3] = {0, 0, 1};
    double F[3], T[3];
    bac_steric_body_load(pos, force, 1, 2, c, F, T);
    const double wantF[3] = {0, 1, 3}, wantT[3] = {7, 0, 1};
    for (int k = 0; k < 3; k++) {
        assert_true(F[k] == wantF[k]);
        assert_true(T[k] == wantT[k]);
    }
}

static void refused(const bac_steric *s, const char *words)
{
    bac_err err = {{0}};
    assert_int_equal(bac_steric_check(s, &err), BAC_EINPUT);
    if (!strstr(err.msg, words)) {
        print_error("message \"%s\" lacks \"%s\"\n", err.msg, words);
        fail();
    }
}

static void test_check(void **state)
{
    (void)state;
    bac_steric d, s;
    bac_err err;
    bac_steric_default(&d);
    assert_int_equal(bac_steric_check(&d, &err), BAC_OK);
    s = d, s.strength = 0.0, refused(&s, "strength F_0 must be finite and > 0 (mu h^2/T), got 0");
    s = d, s.strength = -3.5, refused(&s, "got -3.5");
    s = d, s.strength = INFINITY, refused(&s, "strength F_0 must be finite and > 0 (mu h^2/T), got inf");
    s = d, s.range = 0.0, refused(&s, "range delta must be finite and > 0 (h), got 0");
    s = d, s.range = NAN, refused(&s, "range delta must be finite and > 0 (h), got nan");
    s = d, s.contact = -0.01, refused(&s, "contact gap d_0 must be finite and >= 0 (h), got -0.01");
    s = d, s.cutoff = s.contact, refused(&s, "cutoff must be finite and > the contact gap 0 h, got 0 h");
    s = d, s.contact = 0.5, s.cutoff = 0.25,
    refused(&s, "cutoff must be finite and > the contact gap 0.5 h, got 0.25 h");
    s = d, s.cutoff = INFINITY, refused(&s, "got inf h");
    refused(&(bac_steric){0}, "steric: strength");
}

/* The default colony at time t (body frame, centred): its blobs. */
typedef struct {
    bac_body body;
    size_t n;
    double a;
    double *pos, *w;
} colony;

static void colony_make(colony *c)
{
    bac_scene s;
    bac_scene_defaults(&s);
    bac_err err;
    assert_int_equal(bac_body_init(&c->body, &s, &err), BAC_OK);
    c->n = (size_t)bac_body_blobs(&c->body);
    c->a = c->body.layout.blob_radius;
    c->pos = malloc(3 * c->n * sizeof *c->pos);
    c->w = malloc(3 * c->n * sizeof *c->w);
    assert_non_null(c->pos);
    assert_non_null(c->w);
    bac_body_shape(&c->body, 0.0, c->pos, c->w);
}

static void colony_free(colony *c)
{
    bac_body_free(&c->body);
    free(c->pos);
    free(c->w);
}

/* The defaults' measurement: the default colony's largest blob force over
 * a period (32 instants, each solved free in free space). F_0 was chosen
 * 3.0 times it (steric.h): the check holds it within "a few times" (2 to
 * 5), so that a change of the default scene's forces shows here. */
static void test_defaults(void **state)
{
    (void)state;
    colony c;
    colony_make(&c);
    bac_err err;
    bac_bodies *h = bac_bodies_new(c.n, 1, c.a, 1.0, &err);
    assert_non_null(h);
    double *lambda = malloc(3 * c.n * sizeof *lambda);
    assert_non_null(lambda);
    double largest = 0.0, when = 0.0;
    for (int k = 0; k < 32; k++) {
        bac_body_shape(&c.body, k / 32.0, c.pos, c.w);
        bac_bodies_body b = {.first = 0, .count = c.n, .motion = BAC_BODIES_FREE};
        assert_int_equal(bac_bodies_solve(h, c.n, c.pos, c.w, NULL, 1, &b, lambda, &err), BAC_OK);
        for (size_t i = 0; i < c.n; i++)
            if (norm3(lambda + 3 * i) > largest) {
                largest = norm3(lambda + 3 * i);
                when = k / 32.0;
            }
    }
    bac_steric s;
    bac_steric_default(&s);
    printf("defaults: the default colony's largest blob force %.4g mu h^2/T (t = %.4g T); "
           "F_0 = %g is %.2f times it\n", largest, when, s.strength, s.strength / largest);
    assert_true(s.strength >= 2.0 * largest && s.strength <= 5.0 * largest);
    ASSERT_REL(s.range, 0.1, 0.0);
    assert_true(s.contact == 0.0);
    ASSERT_REL(s.cutoff, 20 * s.range, 1e-15);
    free(lambda);
    bac_bodies_free(h);
    colony_free(&c);
}

/* Seconds a call of bac_steric_forces takes (the mean of reps). */
static double time_forces(const bac_steric *s, double a, size_t n, const double *pos, size_t nb,
                          const size_t *first, const size_t *count, int wall, double *f,
                          bac_steric_gap *g, int reps)
{
    double t0 = bac_clock_seconds();
    for (int r = 0; r < reps; r++)
        bac_steric_forces(s, a, n, pos, nb, first, count, wall, f, g);
    return (bac_clock_seconds() - t0) / reps;
}

static void test_timings(void **state)
{
    (void)state;
    colony c;
    colony_make(&c);
    bac_steric s;
    bac_steric_default(&s);
    size_t n = c.n, N = 2 * n;
    double *pos = malloc(3 * N * sizeof *pos), *f = malloc(3 * N * sizeof *f);
    assert_non_null(pos);
    assert_non_null(f);
    /* Two colonies in their plane y = 0, the second moved along z (the
     * stacking) and along x so that its first rod lies over the first
     * colony's last, 1 h apart (surface to surface); then the second moved
     * along y instead, the planes 1 h apart, face to face (every blob a
     * partner within the cutoff: the search's worst case). */
    double zlo = INFINITY, zhi = -INFINITY, xlo = 0.0, xhi = 0.0;
    for (size_t i = 0; i < n; i++) {
        zlo = fmin(zlo, c.pos[3 * i + 2]);
        zhi = fmax(zhi, c.pos[3 * i + 2]);
    }
    for (size_t i = 0; i < n; i++) {
        xlo += c.pos[3 * i + 2] == zlo ? c.pos[3 * i] : 0.0;
        xhi += c.pos[3 * i + 2] == zhi ? c.pos[3 * i] : 0.0;
    }
    size_t per_rod = (size_t)c.body.layout.blobs_per_rod;
    const double shift[2][3] = {{(xhi - xlo) / per_rod, 0.0, zhi - zlo + 2 * c.a + 1.0},
                                {0.0, 2 * c.a + 1.0, 0.0}};
    const char *what[2] = {"in their plane", "face to face"};
    size_t first[2] = {0, n}, count[2] = {n, n};
    bac_steric_gap g;
    char text[128];
    memcpy(pos, c.pos, 3 * n * sizeof *pos);
    for (int v = 0; v < 2; v++) {
        for (size_t i = 0; i < n; i++)
            for (int k = 0; k < 3; k++)
                pos[3 * (n + i) + k] = c.pos[3 * i + k] + shift[v][k];
        double t = time_forces(&s, c.a, N, pos, 2, first, count, 0, f, &g, 200);
        printf("timing: two default colonies (%zu blobs each) side by side %s, 1 h apart: "
               "%.3g ms a call (smallest gap %s)\n",
               n, what[v], 1e3 * t, bac_steric_gap_text(&g, text, sizeof text));
        ASSERT_ABS(g.gap, 1.0, 1e-12);
    }
    /* One colony lying flat above the wall (its plane z = const), its
     * lowest blobs 0.05 h above it. */
    for (size_t i = 0; i < n; i++) {
        pos[3 * i + 1] = c.pos[3 * i + 2];
        pos[3 * i + 2] = c.pos[3 * i + 1] + c.a + 0.05;
    }
    double t = time_forces(&s, c.a, n, pos, 1, first, count, 1, f, &g, 2000);
    printf("timing: the default colony flat above the wall: %.3g ms a call (smallest gap %s)\n",
           1e3 * t, bac_steric_gap_text(&g, text, sizeof text));
    ASSERT_ABS(g.gap, 0.05, 1e-12);
    free(pos);
    free(f);
    colony_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_law),
        cmocka_unit_test(test_newton),
        cmocka_unit_test(test_same_body),
        cmocka_unit_test(test_wall),
        cmocka_unit_test(test_min_gap),
        cmocka_unit_test(test_against_brute_force),
        cmocka_unit_test(test_body_load),
        cmocka_unit_test(test_check),
        cmocka_unit_test(test_defaults),
        cmocka_unit_test(test_timings),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
