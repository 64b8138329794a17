/*
 * mobility.c: the registry of mobility kernels and the generic methods built
 * from a kernel's pair block (mobility.h).
 *
 * The registry is the one list of kernels: bac_mobility_find, the --kernel
 * error message and --help read it. The generic assemblies write exactly
 * what a pair block says, entry by entry, so a kernel that uses them has the
 * same dense matrix as its pair function (tests/test_mobility.c checks every
 * registered kernel). Kernels of a library's or a test's join the list at
 * run time (bac_mobility_register) until the first scene fixes it.
 * Nothing allocates or prints.
 */
#include "core/mobility.h"

#include <pthread.h>
#include <stdio.h>
#include <string.h>

/* Below this many blobs the generic assembly runs on one thread (rpy.c's
 * measurement: waking a team costs more than small assemblies). */
#define BAC_MOB_PAR_BLOBS 1024

/* The registry: one line per kernel; the first is the default. Room for
 * the kernels registered at run time after them (bac_mobility_register). */
extern const bac_mobility bac_mobility_rpy, bac_mobility_stokeslet, bac_mobility_wall;
#define BUILT_IN &bac_mobility_rpy, &bac_mobility_stokeslet, &bac_mobility_wall
static const bac_mobility *const built_in[] = {BUILT_IN};
static const bac_mobility *kinds[BAC_MOB_KINDS_MAX] = {BUILT_IN};
static size_t nkinds = sizeof built_in / sizeof built_in[0];
static pthread_mutex_t registry_lock = PTHREAD_MUTEX_INITIALIZER;
static int frozen;

bac_status bac_mobility_register(const bac_mobility *kernel, bac_err *err)
{
    bac_status st = BAC_OK;
    pthread_mutex_lock(&registry_lock);
    if (frozen)
        st = bac_fail(err, BAC_EINPUT, "kernel %s: registered after the first scene was made",
                      kernel->name);
    else if (bac_mobility_find(kernel->name))
        st = bac_fail(err, BAC_EINPUT, "kernel %s: the name is taken", kernel->name);
    else if (nkinds == BAC_MOB_KINDS_MAX)
        st = bac_fail(err, BAC_EINPUT, "kernel %s: the registry holds %d kernels already",
                      kernel->name, BAC_MOB_KINDS_MAX);
    else
        kinds[nkinds++] = kernel;
    pthread_mutex_unlock(&registry_lock);
    return st;
}

void bac_mobility_freeze(void)
{
    pthread_mutex_lock(&registry_lock);
    frozen = 1;
    pthread_mutex_unlock(&registry_lock);
}

size_t bac_mobility_count(void) { return nkinds; }

const bac_mobility *bac_mobility_at(size_t i)
{
    return i < bac_mobility_count() ? kinds[i] : NULL;
}

const bac_mobility *bac_mobility_find(const char *name)
{
    for (size_t i = 0; name && i < bac_mobility_count(); i++)
        if (strcmp(kinds[i]->name, name) == 0)
            return kinds[i];
    return NULL;
}

const bac_mobility *bac_mobility_default(void) { return kinds[0]; }

const bac_mobility *bac_mobility_with(unsigned has, unsigned lacks)
{
    for (size_t i = 0; i < bac_mobility_count(); i++)
        if ((kinds[i]->flags & has) == has && !(kinds[i]->flags & lacks))
            return kinds[i];
    return NULL;
}

const bac_mobility *bac_mobility_not_spd(void)
{
    return bac_mobility_with(0, BAC_MOB_ALWAYS_SPD | BAC_MOB_HALF_SPACE);
}

void bac_mobility_names(char *buf, size_t size, const char *sep, const char *last)
{
    if (size == 0)
        return;
    buf[0] = '\0';
    size_t used = 0, count = bac_mobility_count();
    for (size_t i = 0; i < count && used < size; i++) {
        const char *glue = i == 0 ? "" : i + 1 == count ? last : sep;
        int k = snprintf(buf + used, size - used, "%s%s", glue, kinds[i]->name);
        if (k < 0)
            break;
        used += (size_t)k;
    }
}

void bac_mobility_assemble_pairs(const bac_mobility *self, size_t n, const double *pos,
                                 double a, double mu, double *mat, size_t ld)
{
    long nn = (long)n;
#pragma omp parallel for schedule(dynamic, 16) if (n >= BAC_MOB_PAR_BLOBS)
    for (long j = 0; j < nn; j++) {
        for (long i = j; i < nn; i++) {
            double m[9];
            self->pair(self, pos + 3 * i, pos + 3 * j, a, mu, m);
            for (int q = 0; q < 3; q++) {
                double *col = mat + (size_t)(3 * j + q) * ld + 3 * (size_t)i;
                for (int p = 0; p < 3; p++) {
                    if (i == j && p < q)
                        continue; /* upper triangle of the diagonal block */
                    col[p] = m[3 * p + q];
                }
            }
        }
    }
}

void bac_mobility_assemble_planar_pairs(const bac_mobility *self, size_t n, const double *pos,
                                        double a, double mu, double *mat, size_t ld)
{
    long nn = (long)n;
#pragma omp parallel for schedule(dynamic, 16) if (n >= BAC_MOB_PAR_BLOBS)
    for (long j = 0; j < nn; j++) {
        const double rj[3] = {pos[3 * j], 0.0, pos[3 * j + 2]};
        double *colx = mat + (size_t)(2 * j) * ld;
        double *colz = colx + ld;
        for (long i = j; i < nn; i++) {
            const double ri[3] = {pos[3 * i], 0.0, pos[3 * i + 2]};
            double m[9];
            self->pair(self, ri, rj, a, mu, m);
            colx[2 * i] = m[0];     /* row x of blob i, column x of blob j */
            colx[2 * i + 1] = m[6]; /* z, x */
            if (i > j)
                colz[2 * i] = m[2]; /* x, z */
            colz[2 * i + 1] = m[8]; /* z, z */
        }
    }
}
