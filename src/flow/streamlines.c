/*
 * streamlines.c: evenly spaced streamlines (Jobard & Lefer 1997), see
 * streamlines.h for the method and its stopping rules.
 *
 * Every accepted point goes into one growing point store (x, z, line, arc
 * coordinate s) threaded into per-cell singly linked lists of a background
 * grid of cell size dsep (head insertion). A line's points are stored as
 * they are made, so the line can test itself for spiralling; a line that
 * ends up too short is popped off again in reverse order, which restores
 * every cell head exactly. Arc coordinate s is 0 at the seed, +k step
 * forward, -k step backward: "far along the line" is |s - s'| > 2 dtest.
 *
 * Memory: the store, the two half-line buffers and the output grow by
 * doubling; on any failure everything is freed and *out left zeroed.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "flow/streamlines.h"

/* Stagnation: |u| below this fraction of the grid's largest speed. */
static const double VMIN_REL = 1e-4;
/* Seed acceptance "farther than dsep", forgiving the rounding of a
 * candidate placed at exactly dsep from its parent point. */
static const double SEED_SLACK = 1e-9;
static const double MAX_CELLS = 1e8;

typedef struct {
    double *x, *z;
    size_t n, cap;
} buf2;

typedef struct {
    const bac_field *f;
    double xmin, xmax, zmin, zmax, vmin;
    double dsep, dtest, h, selfwin;
    size_t max_steps;
    int ncx, ncz;
    int *head;                 /* ncx * ncz, -1 empty */
    double *px, *pz, *ps;      /* point store */
    int *pline, *pnext;
    size_t np, cap;
    buf2 fw, bw;               /* the half lines being traced */
    bac_polyline *lines;
    int count, capl;
} ctx;

static int grow(void **p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap)
        return 1;
    size_t c = *cap ? *cap : 64;
    while (c < need) {
        if (c > SIZE_MAX / 2 / elem)
            return 0;
        c *= 2;
    }
    void *q = realloc(*p, c * elem);
    if (q == NULL)
        return 0;
    *p = q;
    *cap = c;
    return 1;
}

static int buf_push(buf2 *b, double x, double z)
{
    if (b->n == b->cap) {
        size_t c = b->cap;
        void *px = b->x, *pz = b->z;
        if (!grow(&px, &c, b->n + 1, sizeof(double)))
            return 0;
        b->x = px;
        c = b->cap;
        if (!grow(&pz, &c, b->n + 1, sizeof(double)))
            return 0;
        b->z = pz;
        b->cap = c;
    }
    b->x[b->n] = x;
    b->z[b->n] = z;
    b->n++;
    return 1;
}

static int inside(const ctx *c, double x, double z)
{
    return x >= c->xmin && x <= c->xmax && z >= c->zmin && z <= c->zmax;
}

/* Unit direction of the flow (times sign) at (x, z); 0 where stagnant or
 * outside. */
static int direction(const ctx *c, double x, double z, double sign, double *tx, double *tz)
{
    if (!inside(c, x, z))
        return 0;
    double ux, uz;
    bac_field_sample(c->f, x, z, &ux, &uz);
    double sp = sqrt(ux * ux + uz * uz);
    if (!(sp >= c->vmin)) /* NaN too */
        return 0;
    *tx = sign * ux / sp;
    *tz = sign * uz / sp;
    return 1;
}

/* One classic RK4 step of arc length h along the normalised field. */
static int rk4(const ctx *c, double x, double z, double sign, double *xn, double *zn)
{
    double h = c->h, k1x, k1z, k2x, k2z, k3x, k3z, k4x, k4z;
    if (!direction(c, x, z, sign, &k1x, &k1z) ||
        !direction(c, x + 0.5 * h * k1x, z + 0.5 * h * k1z, sign, &k2x, &k2z) ||
        !direction(c, x + 0.5 * h * k2x, z + 0.5 * h * k2z, sign, &k3x, &k3z) ||
        !direction(c, x + h * k3x, z + h * k3z, sign, &k4x, &k4z))
        return 0;
    *xn = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    *zn = z + h / 6.0 * (k1z + 2.0 * k2z + 2.0 * k3z + k4z);
    return inside(c, *xn, *zn);
}

static size_t cell_of(const ctx *c, double x, double z)
{
    int i = (int)((x - c->xmin) / c->dsep), j = (int)((z - c->zmin) / c->dsep);
    i = i < 0 ? 0 : (i >= c->ncx ? c->ncx - 1 : i);
    j = j < 0 ? 0 : (j >= c->ncz ? c->ncz - 1 : j);
    return (size_t)j * (size_t)c->ncx + (size_t)i;
}

/* Is a stored point within r (<= dsep) of (x, z)? Points of other lines
 * always count; points of `line` itself only if self and farther than the
 * self window along it. line = -1: every point counts. */
static int near(const ctx *c, double x, double z, double r, int line, double s, int self)
{
    int ci = (int)((x - c->xmin) / c->dsep), cj = (int)((z - c->zmin) / c->dsep);
    double r2 = r * r;
    for (int j = cj - 1; j <= cj + 1; j++) {
        if (j < 0 || j >= c->ncz)
            continue;
        for (int i = ci - 1; i <= ci + 1; i++) {
            if (i < 0 || i >= c->ncx)
                continue;
            for (int k = c->head[(size_t)j * (size_t)c->ncx + (size_t)i]; k >= 0;
                 k = c->pnext[k]) {
                double dx = c->px[k] - x, dz = c->pz[k] - z;
                if (dx * dx + dz * dz >= r2)
                    continue;
                if (c->pline[k] != line)
                    return 1;
                if (self && fabs(c->ps[k] - s) > c->selfwin)
                    return 1;
            }
        }
    }
    return 0;
}

static int store_point(ctx *c, double x, double z, int line, double s)
{
    if (c->np == c->cap) {
        if (c->np >= (size_t)INT32_MAX)
            return 0;
        size_t cap = c->cap;
        void *p[5] = {c->px, c->pz, c->ps, c->pline, c->pnext};
        size_t el[5] = {sizeof(double), sizeof(double), sizeof(double), sizeof(int),
                        sizeof(int)};
        for (int q = 0; q < 5; q++) {
            cap = c->cap;
            if (!grow(&p[q], &cap, c->np + 1, el[q])) {
                /* Keep what did grow: the pointers are valid either way. */
                c->px = p[0], c->pz = p[1], c->ps = p[2], c->pline = p[3], c->pnext = p[4];
                return 0;
            }
        }
        c->px = p[0], c->pz = p[1], c->ps = p[2], c->pline = p[3], c->pnext = p[4];
        c->cap = cap;
    }
    size_t k = c->np++, cell = cell_of(c, x, z);
    c->px[k] = x;
    c->pz[k] = z;
    c->ps[k] = s;
    c->pline[k] = line;
    c->pnext[k] = c->head[cell];
    c->head[cell] = (int)k;
    return 1;
}

/* Drop the store's points from index `from` on (most recent first, so each
 * cell head goes back to what it was). */
static void pop_points(ctx *c, size_t from)
{
    while (c->np > from) {
        size_t k = --c->np;
        c->head[cell_of(c, c->px[k], c->pz[k])] = c->pnext[k];
    }
}

/* One half of the line through the seed (sx, sz): forward (sign +1) or
 * backward (-1), every point stored under `line` with arc coordinate
 * s = sign k h and pushed onto b. Forward (closed not NULL), it watches for
 * the return to the seed: once back within dtest of it, farther than two
 * self windows along, its own points no longer stop it, and at the closest
 * approach it stops with *closed = 1. 0 for out of memory. */
static int trace_half(ctx *c, double sx, double sz, int line, double sign, buf2 *b,
                      int *closed)
{
    int closing = 0;
    double x = sx, z = sz, s = 0.0, dprev = 0.0;
    for (size_t k = 0; k < c->max_steps; k++) {
        double xn, zn;
        if (!rk4(c, x, z, sign, &xn, &zn))
            break;
        s += sign * c->h;
        double ds = 0.0;
        if (closed) {
            ds = hypot(xn - sx, zn - sz);
            if (closing) {
                if (ds >= dprev) {
                    *closed = 1;
                    break;
                }
            } else if (s > 2.0 * c->selfwin && ds < c->dtest) {
                closing = 1;
            }
        }
        if (near(c, xn, zn, c->dtest, line, s, !closing))
            break;
        if (!store_point(c, xn, zn, line, s) || !buf_push(b, xn, zn))
            return 0;
        x = xn, z = zn, dprev = ds;
    }
    return 1;
}

/* The traced line, n points, appended to c->lines: the backward half
 * reversed, the seed, the forward half, and the seed again if closed.
 * 0 for out of memory. */
static int keep_line(ctx *c, size_t n, double sx, double sz, int closed)
{
    if (n > INT32_MAX)
        return 0;
    size_t capl = (size_t)c->capl;
    void *pl = c->lines;
    if (!grow(&pl, &capl, (size_t)c->count + 1, sizeof(bac_polyline)))
        return 0;
    c->lines = pl;
    c->capl = (int)capl;
    bac_polyline *L = &c->lines[c->count];
    L->n = (int)n;
    L->x = malloc(n * sizeof *L->x);
    L->z = malloc(n * sizeof *L->z);
    if (L->x == NULL || L->z == NULL) {
        free(L->x);
        free(L->z);
        return 0;
    }
    size_t m = 0;
    for (size_t k = c->bw.n; k-- > 0; m++)
        L->x[m] = c->bw.x[k], L->z[m] = c->bw.z[k];
    L->x[m] = sx, L->z[m] = sz, m++;
    for (size_t k = 0; k < c->fw.n; k++, m++)
        L->x[m] = c->fw.x[k], L->z[m] = c->fw.z[k];
    if (closed)
        L->x[m] = sx, L->z[m] = sz;
    c->count++;
    return 1;
}

/* Trace the line through seed (sx, sz); *accepted says whether it was
 * kept (appended to c->lines). Fails only for memory. */
static bac_status trace(ctx *c, double sx, double sz, int *accepted, bac_err *err)
{
    int line = c->count, closed = 0;
    size_t start = c->np;
    *accepted = 0;
    c->fw.n = c->bw.n = 0;
    if (!store_point(c, sx, sz, line, 0.0) ||
        !trace_half(c, sx, sz, line, 1.0, &c->fw, &closed) ||
        (!closed && !trace_half(c, sx, sz, line, -1.0, &c->bw, NULL)))
        goto nomem;
    size_t n = c->bw.n + 1 + c->fw.n + (size_t)closed;
    if (n < 3) {
        pop_points(c, start);
        return BAC_OK;
    }
    if (!keep_line(c, n, sx, sz, closed))
        goto nomem;
    *accepted = 1;
    return BAC_OK;
nomem:
    return bac_fail(err, BAC_ENOMEM, "streamlines: out of memory after %zu points", c->np);
}

/* The line through seed (x, z) if the seed is taken: the flow moves there
 * and no point of any line is closer than dsep. *accepted says whether a
 * line was kept. Fails only for memory. */
static bac_status try_seed(ctx *c, double x, double z, int *accepted, bac_err *err)
{
    double tx, tz;
    *accepted = 0;
    if (!direction(c, x, z, 1.0, &tx, &tz) ||
        near(c, x, z, c->dsep * (1.0 - SEED_SLACK), -1, 0.0, 0))
        return BAC_OK;
    return trace(c, x, z, accepted, err);
}

static void ctx_free(ctx *c)
{
    free(c->head);
    free(c->px);
    free(c->pz);
    free(c->ps);
    free(c->pline);
    free(c->pnext);
    free(c->fw.x);
    free(c->fw.z);
    free(c->bw.x);
    free(c->bw.z);
}

/* The arguments within the ranges of streamlines.h (err names the first
 * that is not). */
static bac_status check_args(const bac_field *f, double dsep, double dtest_ratio, double step,
                             int max_lines, bac_err *err)
{
    if (f == NULL || f->ux == NULL || f->uz == NULL || f->nx < 2 || f->nz < 2)
        return bac_fail(err, BAC_EINPUT, "streamlines: the field is empty (no bac_field_new?)");
    if (!(isfinite(dsep) && dsep > 0.0))
        return bac_fail(err, BAC_EINPUT, "streamlines: dsep must be > 0, got %g", dsep);
    if (!(dtest_ratio > 0.0 && dtest_ratio <= 1.0))
        return bac_fail(err, BAC_EINPUT, "streamlines: dtest_ratio must be in (0, 1], got %g",
                        dtest_ratio);
    if (!(step > 0.0 && step <= dsep))
        return bac_fail(err, BAC_EINPUT, "streamlines: step must be in (0, dsep = %g], got %g",
                        dsep, step);
    if (max_lines < 1)
        return bac_fail(err, BAC_EINPUT, "streamlines: max_lines must be >= 1, got %d",
                        max_lines);
    return BAC_OK;
}

/* c zeroed, then its domain (the field's node rectangle), background grid
 * and distances; nothing allocated. BAC_EINPUT when dsep makes too many
 * background cells. */
static bac_status ctx_init(ctx *c, const bac_field *f, double dsep, double dtest_ratio,
                           double step, bac_err *err)
{
    memset(c, 0, sizeof *c);
    c->f = f;
    c->xmin = f->x0;
    c->zmin = f->z0;
    c->xmax = f->x0 + (f->nx - 1) * f->dx;
    c->zmax = f->z0 + (f->nz - 1) * f->dz;
    double lx = c->xmax - c->xmin, lz = c->zmax - c->zmin;
    double ncx = floor(lx / dsep) + 1.0, ncz = floor(lz / dsep) + 1.0;
    if (ncx * ncz > MAX_CELLS)
        return bac_fail(err, BAC_EINPUT,
                        "streamlines: dsep = %g is too small for a %g x %g domain "
                        "(%.3g background cells, at most %.3g)",
                        dsep, lx, lz, ncx * ncz, MAX_CELLS);
    c->ncx = (int)ncx;
    c->ncz = (int)ncz;
    c->dsep = dsep;
    c->dtest = dtest_ratio * dsep;
    c->h = step;
    c->selfwin = 2.0 * c->dtest;
    /* Safety cap only: evenly spaced lines cannot be longer in total than
     * about area / dtest plus the boundary. */
    double steps = 2.0 * lx * lz / (c->dtest * step) + 4.0 * (lx + lz) / step + 16.0;
    c->max_steps = steps < 1e9 ? (size_t)steps : (size_t)1e9;
    return BAC_OK;
}

/* The grid's largest speed (0 where nothing flows; NaN never wins), and in
 * *kfast the first node that has it. */
static double fastest_node(const bac_field *f, size_t *kfast)
{
    size_t m = (size_t)f->nx * (size_t)f->nz;
    double vmax = 0.0;
    *kfast = 0;
    for (size_t k = 0; k < m; k++) {
        double sp = hypot(f->ux[k], f->uz[k]);
        if (sp > vmax)
            vmax = sp, *kfast = k;
    }
    return vmax;
}

/* The first line: seeded at the domain centre or, if no line is kept
 * there, at the fastest node kfast. */
static bac_status first_line(ctx *c, size_t kfast, bac_err *err)
{
    const bac_field *f = c->f;
    int acc;
    double cx = 0.5 * (c->xmin + c->xmax), cz = 0.5 * (c->zmin + c->zmax);
    bac_status st = try_seed(c, cx, cz, &acc, err);
    if (st == BAC_OK && !acc) {
        double fx = f->x0 + (double)(kfast % (size_t)f->nx) * f->dx;
        double fz = f->z0 + (double)(kfast / (size_t)f->nx) * f->dz;
        st = try_seed(c, fx, fz, &acc, err);
    }
    return st;
}

/* The queue: every accepted line, in order, offers seeds on both sides
 * of each of its points, until max_lines. */
static bac_status seed_along_lines(ctx *c, int max_lines, bac_err *err)
{
    bac_status st = BAC_OK;
    int acc;
    for (int li = 0; st == BAC_OK && li < c->count && c->count < max_lines; li++) {
        for (int i = 0; st == BAC_OK && i < c->lines[li].n && c->count < max_lines; i++) {
            const bac_polyline *L = &c->lines[li];
            int i0 = i > 0 ? i - 1 : i, i1 = i + 1 < L->n ? i + 1 : i;
            double tx = L->x[i1] - L->x[i0], tz = L->z[i1] - L->z[i0];
            double tl = hypot(tx, tz);
            if (!(tl > 0.0))
                continue;
            double nx = -tz / tl, nz = tx / tl, px = L->x[i], pz = L->z[i];
            for (int side = -1; side <= 1 && st == BAC_OK && c->count < max_lines;
                 side += 2) {
                double qx = px + side * c->dsep * nx, qz = pz + side * c->dsep * nz;
                st = try_seed(c, qx, qz, &acc, err);
            }
        }
    }
    return st;
}

bac_status bac_streamlines_compute(const bac_field *f, double dsep, double dtest_ratio,
                                   double step, int max_lines, bac_streamlines *out,
                                   bac_err *err)
{
    memset(out, 0, sizeof *out);
    bac_status st = check_args(f, dsep, dtest_ratio, step, max_lines, err);
    if (st != BAC_OK)
        return st;
    ctx c;
    if ((st = ctx_init(&c, f, dsep, dtest_ratio, step, err)) != BAC_OK)
        return st;
    size_t kfast;
    double vmax = fastest_node(f, &kfast);
    if (!(vmax > 0.0 && isfinite(vmax)))
        return BAC_OK; /* nothing flows: no lines */
    c.vmin = VMIN_REL * vmax;

    c.head = malloc((size_t)c.ncx * (size_t)c.ncz * sizeof *c.head);
    if (c.head == NULL) {
        ctx_free(&c);
        return bac_fail(err, BAC_ENOMEM, "streamlines: out of memory for %d x %d cells", c.ncx,
                        c.ncz);
    }
    for (size_t k = 0; k < (size_t)c.ncx * (size_t)c.ncz; k++)
        c.head[k] = -1;

    st = first_line(&c, kfast, err);
    if (st == BAC_OK)
        st = seed_along_lines(&c, max_lines, err);
    /* The lines are the caller's; on failure none are. */
    out->lines = c.lines;
    out->count = c.count;
    if (st != BAC_OK)
        bac_streamlines_free(out);
    ctx_free(&c);
    return st;
}

void bac_streamlines_free(bac_streamlines *s)
{
    if (s == NULL)
        return;
    for (int i = 0; i < s->count; i++) {
        free(s->lines[i].x);
        free(s->lines[i].z);
    }
    free(s->lines);
    memset(s, 0, sizeof *s);
}
