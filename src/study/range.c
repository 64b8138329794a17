/*
 * range.c: sweep ranges, see range.h.
 */
#include "study/range.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model/scene.h"

static bac_status push(double **v, int *n, int *cap, double x, const char *name, bac_err *err)
{
    if (*n >= BAC_RANGE_MAX)
        return bac_fail(err, BAC_EINPUT, "%s: more than %d values", name, BAC_RANGE_MAX);
    if (*n == *cap) {
        int c = *cap ? 2 * *cap : 16;
        double *nv = realloc(*v, (size_t)c * sizeof *nv);
        if (!nv)
            return bac_fail(err, BAC_ENOMEM, "%s: out of memory", name);
        *v = nv;
        *cap = c;
    }
    (*v)[(*n)++] = x;
    return BAC_OK;
}

bac_status bac_range_parse(const char *text, const char *name, double **values, int *n,
                           bac_err *err)
{
    *values = NULL;
    *n = 0;
    if (!text || !*text)
        return bac_fail(err, BAC_EINPUT, "%s: empty list", name);
    size_t len = strlen(text);
    char *copy = malloc(len + 1);
    if (!copy)
        return bac_fail(err, BAC_ENOMEM, "%s: out of memory", name);
    memcpy(copy, text, len + 1);
    int cap = 0;
    bac_status st = BAC_OK;
    /* strtok would skip empty items: walk the commas by hand */
    for (char *item = copy;; ) {
        char *comma = strchr(item, ',');
        if (comma)
            *comma = '\0';
        if (!*item) {
            st = bac_fail(err, BAC_EINPUT, "%s: empty item in '%s'", name, text);
            break;
        }
        char *c1 = strchr(item, ':');
        if (!c1) {
            double x;
            if ((st = bac_parse_double(item, name, &x, err)))
                break;
            if ((st = push(values, n, &cap, x, name, err)))
                break;
        } else {
            char *c2 = strchr(c1 + 1, ':');
            if (!c2 || strchr(c2 + 1, ':')) {
                st = bac_fail(err, BAC_EINPUT, "%s: a range is start:stop:step, got '%s'", name,
                              item);
                break;
            }
            *c1 = *c2 = '\0';
            double a, b, s;
            if ((st = bac_parse_double(item, name, &a, err)) ||
                (st = bac_parse_double(c1 + 1, name, &b, err)) ||
                (st = bac_parse_double(c2 + 1, name, &s, err)))
                break;
            if (!(s > 0.0)) {
                st = bac_fail(err, BAC_EINPUT, "%s: step must be > 0 in '%s'", name, text);
                break;
            }
            if (b < a) {
                st = bac_fail(err, BAC_EINPUT, "%s: stop %g is below start %g in '%s'", name, b,
                              a, text);
                break;
            }
            double count = floor((b - a) / s + 1e-9);
            if (count + 1 > BAC_RANGE_MAX) {
                st = bac_fail(err, BAC_EINPUT, "%s: more than %d values in '%s'", name,
                              BAC_RANGE_MAX, text);
                break;
            }
            for (long k = 0; k <= (long)count && !st; k++)
                st = push(values, n, &cap, a + k * s, name, err);
            if (st)
                break;
        }
        if (!comma)
            break;
        item = comma + 1;
    }
    free(copy);
    if (st) {
        free(*values);
        *values = NULL;
        *n = 0;
    }
    return st;
}
