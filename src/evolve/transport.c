/*
 * transport.c: the volume carried across a half-plane, from tracers
 * seeded on it (transport.h; docs/model.md section 13).
 */
#include "evolve/transport.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

void bac_transport_plane_default(bac_transport_plane *p)
{
    *p = (bac_transport_plane){.x = 8.0, .scale = 6.0, .n = 40, .u_max = 0.99, .mirror_y = 0};
}

static bac_status check_plane(const bac_transport_plane *p, const bac_evolve_opts *o,
                              bac_err *err)
{
    if (!isfinite(p->x))
        return bac_fail(err, BAC_EINPUT, "transport: the plane x = %g is not finite", p->x);
    if (!(p->scale > 0.0 && p->scale < 1e6))
        return bac_fail(err, BAC_EINPUT, "transport: the map's scale must be in (0, 1e6) L_c, "
                                         "got %g", p->scale);
    if (p->n < 8 || p->n > 400)
        return bac_fail(err, BAC_EINPUT, "transport: nodes along each side must be 8 to 400, "
                                         "got %d", p->n);
    if (!(p->u_max > 0.0 && p->u_max < 1.0))
        return bac_fail(err, BAC_EINPUT, "transport: the map's reach u_max must be in (0, 1), "
                                         "got %g", p->u_max);
    if (o->ntracers)
        return bac_fail(err, BAC_EINPUT, "transport: the plane's tracers are seeded here; "
                                         "the scene's own (%zu) must be none", o->ntracers);
    return BAC_OK;
}

/* Node i of the map along one side: its coordinate and d(coordinate)/du. */
static double node(const bac_transport_plane *p, double u, double *du)
{
    double c = cos(0.5 * PI * u);
    *du = p->scale * 0.5 * PI / (c * c);
    return p->scale * tan(0.5 * PI * u);
}

/* The second-order difference along a line of m values spaced h apart,
 * f[k * stride], at k. */
static double diff(const double *f, size_t stride, int m, int k, double h)
{
    if (k == 0)
        return (-3 * f[0] + 4 * f[stride] - f[2 * stride]) / (2 * h);
    if (k == m - 1)
        return (3 * f[k * stride] - 4 * f[(k - 1) * stride] + f[(k - 2) * stride]) / (2 * h);
    return (f[(k + 1) * stride] - f[(k - 1) * stride]) / (2 * h);
}

/* The far field's share inside the patch |y| <= R, 0 <= z <= R of the
 * flux density q = (3/2) z X^2 / r^5 (its whole integral 1): over y in
 * closed form, int_{-R}^{R} (a^2 + y^2)^{-5/2} dy = 2R (2R^2 + 3a^2) /
 * (3 a^4 (a^2 + R^2)^{3/2}), a^2 = X^2 + z^2; over z by Simpson's rule
 * in z = |X| tan(theta) (20000 intervals: converged to 1e-12). */
static double inside_share(double X, double R)
{
    X = fabs(X);
    if (X == 0.0)
        return 1.0; /* the plane through the forces: no far-field tail of this form */
    const int m = 20000;
    double th1 = atan(R / X), h = th1 / m, s = 0.0;
    for (int k = 0; k <= m; k++) {
        double th = k * h, z = X * tan(th), dz = X / (cos(th) * cos(th));
        double a2 = X * X + z * z;
        double iy = 2 * R * (2 * R * R + 3 * a2) / (3 * a2 * a2 * pow(a2 + R * R, 1.5));
        double f = 1.5 * z * X * X * iy * dz;
        s += f * (k == 0 || k == m ? 1 : k % 2 ? 4 : 2);
    }
    return s * h / 3.0;
}

typedef struct {
    int ny, nz;           /* nodes along y (both signs unless mirrored) and z */
    double hu;            /* the spacing in u and in v */
    double *y, *yu, *z, *zv; /* the nodes and the map's derivatives */
} plane_grid;

static bac_status grid_make(const bac_transport_plane *p, plane_grid *g, bac_err *err)
{
    g->nz = p->n;
    g->ny = p->mirror_y ? p->n : 2 * p->n - 1;
    g->hu = p->u_max / (p->n - 1);
    g->y = malloc(2 * (size_t)(g->ny + g->nz) * sizeof *g->y);
    if (!g->y)
        return bac_fail(err, BAC_ENOMEM, "transport: out of memory");
    g->yu = g->y + g->ny;
    g->z = g->yu + g->ny;
    g->zv = g->z + g->nz;
    int off = p->mirror_y ? 0 : p->n - 1;
    for (int i = 0; i < g->ny; i++)
        g->y[i] = node(p, (i - off) * g->hu, &g->yu[i]);
    for (int k = 0; k < g->nz; k++)
        g->z[k] = node(p, k * g->hu, &g->zv[k]);
    return BAC_OK;
}

/* The volume from the displacements d (3 a node, z-major: node (k, i)
 * at k ny + i): the linear term and the whole. */
static void integrate_plane(const plane_grid *g, const double *d, double *linear, double *whole)
{
    double sl = 0.0, sw = 0.0;
    size_t ny = (size_t)g->ny;
    for (int k = 0; k < g->nz; k++)
        for (int i = 0; i < g->ny; i++) {
            const double *row = d + 3 * (k * ny), *col = d + 3 * i;
            double yy = diff(row + 1, 3, g->ny, i, g->hu) / g->yu[i];
            double zy = diff(row + 2, 3, g->ny, i, g->hu) / g->yu[i];
            double yz = diff(col + 1, 3 * ny, g->nz, k, g->hu) / g->zv[k];
            double zz = diff(col + 2, 3 * ny, g->nz, k, g->hu) / g->zv[k];
            double J = (1 + yy) * (1 + zz) - yz * zy;
            double w = g->yu[i] * g->zv[k] * (i == 0 || i == g->ny - 1 ? 0.5 : 1.0) *
                       (k == 0 || k == g->nz - 1 ? 0.5 : 1.0);
            double xi = d[3 * (k * ny + i)];
            sl += w * xi;
            sw += w * xi * J;
        }
    *linear = sl * g->hu * g->hu;
    *whole = sw * g->hu * g->hu;
}

bac_status bac_evolve_transport(const bac_evolve_body *bodies, size_t nbodies,
                                const bac_evolve_opts *opts, const bac_transport_plane *plane,
                                bac_transport *out, bac_err *err)
{
    memset(out, 0, sizeof *out);
    bac_status st = check_plane(plane, opts, err);
    plane_grid g = {0};
    if (st || (st = grid_make(plane, &g, err)))
        return st;
    size_t m = (size_t)g.ny * g.nz;
    double *pts = malloc(3 * m * sizeof *pts), *d = malloc(3 * m * sizeof *d);
    if (!pts || !d) {
        free(pts);
        free(d);
        free(g.y);
        return bac_fail(err, BAC_ENOMEM, "transport: out of memory for %zu tracers", m);
    }
    for (int k = 0; k < g.nz; k++)
        for (int i = 0; i < g.ny; i++) {
            double *p = pts + 3 * ((size_t)k * g.ny + i);
            p[0] = plane->x;
            p[1] = g.y[i];
            p[2] = g.z[k];
        }
    bac_evolve_opts o = *opts;
    o.tracers = pts;
    o.ntracers = m;
    bac_evolve_result r;
    st = bac_evolve_run(bodies, nbodies, &o, &r, err);
    if (!st && !r.wall)
        st = bac_fail(err, BAC_EINPUT, "transport: the half-plane x = %g, z > 0 needs the "
                                       "wall (--above-wall or the anchored colony)",
                      plane->x);
    if (!st) {
        const double *first = r.tracer, *last = r.tracer + 3 * (r.nrows - 1) * m;
        for (size_t j = 0; j < 3 * m; j++)
            d[j] = last[j] - first[j];
        integrate_plane(&g, d, &out->linear, &out->patch);
        double twice = plane->mirror_y ? 2.0 : 1.0;
        out->linear *= twice;
        out->patch *= twice;
        out->reach = g.z[g.nz - 1];
        out->inside = inside_share(plane->x, out->reach);
        out->volume = out->patch / out->inside;
        out->tracers = m;
        out->seconds = r.seconds;
    }
    bac_evolve_result_free(&r);
    free(pts);
    free(d);
    free(g.y);
    return st;
}
