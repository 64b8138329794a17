/*
 * constraint.c: the registry of constraint kinds (constraint.h). Nothing
 * allocates or prints.
 */
#include "core/constraint.h"

#include <string.h>

/* The registry: one line per kind; the first is the default. */
static const bac_constraint *const kinds[] = {&bac_constraint_free, &bac_constraint_prescribed};

size_t bac_constraint_count(void) { return sizeof kinds / sizeof kinds[0]; }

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
