/*
 * flow.c: the fluid velocity at tracer points and on the mid-plane grid
 * (flow.h; docs/model.md sections 2 and 7).
 *
 * The velocity at a point is the mobility kernel's tracer velocity
 * (src/core/mobility.h; the registry's default, RPY, unless the caller names another), the
 * blob-point mobility times the blob forces, written once in the kernel's
 * file; both the point API and the grid call it, so they agree to rounding
 * (tests/test_flow.c). Work is O(points x blobs); parallel over
 * points with OpenMP once that product passes 1e5 (below, thread start-up
 * costs more than it saves). Nothing allocates in the compute paths;
 * nothing prints.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/mobility.h"
#include "flow/flow.h"

static const bac_mobility *or_default(const bac_mobility *kernel)
{
    return kernel ? kernel : bac_mobility_default();
}

void bac_flow_velocity(const bac_mobility *kernel, size_t nblobs, const double *pos,
                       const double *lambda, double a, double mu, size_t npts,
                       const double *pts, double *u)
{
    const bac_mobility *k = or_default(kernel);
    long n = (long)npts;
#pragma omp parallel for if ((double)npts * (double)nblobs > 1e5)
    for (long i = 0; i < n; i++)
        k->velocity(k, nblobs, pos, lambda, a, mu, pts + 3 * i, u + 3 * i);
}

bac_status bac_field_new(bac_field *f, int nx, int nz, double x0, double x1, double z0,
                         double z1, bac_err *err)
{
    memset(f, 0, sizeof *f);
    if (nx < 2 || nz < 2)
        return bac_fail(err, BAC_EINPUT, "flow: grid needs nx, nz >= 2, got %d x %d", nx, nz);
    if (!(isfinite(x0) && isfinite(x1) && x1 > x0))
        return bac_fail(err, BAC_EINPUT, "flow: grid needs x1 > x0, got [%g, %g]", x0, x1);
    if (!(isfinite(z0) && isfinite(z1) && z1 > z0))
        return bac_fail(err, BAC_EINPUT, "flow: grid needs z1 > z0, got [%g, %g]", z0, z1);
    if ((size_t)nx > SIZE_MAX / sizeof(float) / (size_t)nz)
        return bac_fail(err, BAC_EINPUT, "flow: grid %d x %d is too large", nx, nz);
    size_t m = (size_t)nx * (size_t)nz;
    f->ux = calloc(m, sizeof *f->ux);
    f->uz = calloc(m, sizeof *f->uz);
    f->speed = calloc(m, sizeof *f->speed);
    if (f->ux == NULL || f->uz == NULL || f->speed == NULL) {
        bac_field_free(f);
        return bac_fail(err, BAC_ENOMEM, "flow: out of memory for a %d x %d grid", nx, nz);
    }
    f->nx = nx;
    f->nz = nz;
    f->x0 = x0;
    f->z0 = z0;
    f->dx = (x1 - x0) / (nx - 1);
    f->dz = (z1 - z0) / (nz - 1);
    return BAC_OK;
}

void bac_field_compute(bac_field *f, const bac_mobility *kernel, size_t nblobs,
                       const double *pos, const double *lambda, double a, double mu)
{
    const bac_mobility *kk = or_default(kernel);
    long nx = f->nx, m = (long)f->nx * f->nz;
#pragma omp parallel for if ((double)m * (double)nblobs > 1e5)
    for (long k = 0; k < m; k++) {
        double x[3] = {f->x0 + (double)(k % nx) * f->dx, 0.0, f->z0 + (double)(k / nx) * f->dz};
        double u[3];
        kk->velocity(kk, nblobs, pos, lambda, a, mu, x, u);
        f->ux[k] = (float)u[0];
        f->uz[k] = (float)u[2];
        f->speed[k] = (float)sqrt(u[0] * u[0] + u[2] * u[2]);
    }
}

void bac_field_sample(const bac_field *f, double x, double z, double *ux, double *uz)
{
    double s = (x - f->x0) / f->dx, t = (z - f->z0) / f->dz;
    *ux = *uz = 0.0;
    /* The negated test also sends NaN outside. */
    if (!(s >= 0.0 && s <= f->nx - 1 && t >= 0.0 && t <= f->nz - 1))
        return;
    int i = (int)s, j = (int)t;
    if (i > f->nx - 2)
        i = f->nx - 2;
    if (j > f->nz - 2)
        j = f->nz - 2;
    double fs = s - i, ft = t - j;
    double w00 = (1 - fs) * (1 - ft), w10 = fs * (1 - ft), w01 = (1 - fs) * ft, w11 = fs * ft;
    size_t k = (size_t)j * (size_t)f->nx + (size_t)i, k1 = k + (size_t)f->nx;
    *ux = w00 * f->ux[k] + w10 * f->ux[k + 1] + w01 * f->ux[k1] + w11 * f->ux[k1 + 1];
    *uz = w00 * f->uz[k] + w10 * f->uz[k + 1] + w01 * f->uz[k1] + w11 * f->uz[k1 + 1];
}

void bac_field_free(bac_field *f)
{
    if (f == NULL)
        return;
    free(f->ux);
    free(f->uz);
    free(f->speed);
    memset(f, 0, sizeof *f);
}
