/*
 * constraint.c: the registry of constraint kinds (constraint.h), built-in
 * and registered at run time. Nothing allocates or prints.
 */
#include "core/constraint.h"

#include <pthread.h>
#include <string.h>

/* The registry: one line per kind; the first is the default. Room after
 * them for the kinds registered at run time (bac_constraint_register),
 * under the lock until the freeze, as the kernels' (mobility.c). */
#define BUILT_IN &bac_constraint_free, &bac_constraint_prescribed
static const bac_constraint *const built_in[] = {BUILT_IN};
static const bac_constraint *kinds[BAC_CON_KINDS_MAX] = {BUILT_IN};
static size_t nkinds = sizeof built_in / sizeof built_in[0];
static pthread_mutex_t registry_lock = PTHREAD_MUTEX_INITIALIZER;
static int frozen;

bac_status bac_constraint_register(const bac_constraint *kind, bac_err *err)
{
    bac_status st = BAC_OK;
    pthread_mutex_lock(&registry_lock);
    if (frozen)
        st = bac_fail(err, BAC_EINPUT, "constraint %s: registered after the first scene was made",
                      kind->name);
    else if (bac_constraint_find(kind->name))
        st = bac_fail(err, BAC_EINPUT, "constraint %s: the name is taken", kind->name);
    else if (nkinds == BAC_CON_KINDS_MAX)
        st = bac_fail(err, BAC_EINPUT, "constraint %s: the registry holds %d kinds already",
                      kind->name, BAC_CON_KINDS_MAX);
    else
        kinds[nkinds++] = kind;
    pthread_mutex_unlock(&registry_lock);
    return st;
}

void bac_constraint_freeze(void)
{
    pthread_mutex_lock(&registry_lock);
    frozen = 1;
    pthread_mutex_unlock(&registry_lock);
}

size_t bac_constraint_count(void) { return nkinds; }

const bac_constraint *bac_constraint_at(size_t i)
{
    return i < bac_constraint_count() ? kinds[i] : NULL;
}

const bac_constraint *bac_constraint_default(void) { return kinds[0]; }

const bac_constraint *bac_constraint_find(const char *name)
{
    for (size_t i = 0; name && i < bac_constraint_count(); i++)
        if (strcmp(kinds[i]->name, name) == 0)
            return kinds[i];
    return NULL;
}
