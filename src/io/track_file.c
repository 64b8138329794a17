/*
 * track_file.c: measured motion from CSV, see track_file.h. Plain stdio and
 * the scene table's strict number parser, as for sliding data.
 */
#include "io/track_file.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/text.h"
#include "model/scene.h"

static bac_status read_rows(const char *path, FILE *f, double t_scale, double x_scale,
                            double *v, int cap, int *n, bac_err *err)
{
    char line[4096];
    int lineno = 0, header = 0;
    *n = 0;
    while (fgets(line, sizeof line, f)) {
        lineno++;
        char *s = bac_text_trim(line), *c[4];
        if (!*s || *s == '#')
            continue;
        int k = bac_text_split(s, ',', c, 4);
        if (!header) {
            /* also run's own path.csv (t,com_x,com_z,theta) */
            int xz = k == 4 && ((!strcmp(c[1], "x") && !strcmp(c[2], "z")) ||
                                (!strcmp(c[1], "com_x") && !strcmp(c[2], "com_z")));
            if (!xz || strcmp(c[0], "t") || strcmp(c[3], "theta"))
                return bac_fail(err, BAC_EINPUT,
                                "%s:%d: the header must be t,x,z,theta (or t,com_x,com_z,theta)",
                                path, lineno);
            header = 1;
            continue;
        }
        if (k != 4)
            return bac_fail(err, BAC_EINPUT, "%s:%d: %d columns, need 4 (t,x,z,theta)", path,
                            lineno, k);
        if (*n == cap)
            return bac_fail(err, BAC_EINPUT, "%s:%d: more than %d rows", path, lineno, cap);
        double *r = v + 4 * (size_t)*n;
        for (int i = 0; i < 4; i++) {
            char what[64];
            snprintf(what, sizeof what, "%s:%d: column %d", path, lineno, i + 1);
            bac_status st = bac_parse_double(c[i], what, &r[i], err);
            if (st)
                return st;
        }
        r[0] /= t_scale;
        r[1] /= x_scale;
        r[2] /= x_scale;
        if (*n && !(r[0] > r[-4]))
            return bac_fail(err, BAC_EINPUT, "%s:%d: t does not increase", path, lineno);
        (*n)++;
    }
    if (!header)
        return bac_fail(err, BAC_EINPUT, "%s: empty (need a header t,x,z,theta and rows)", path);
    if (*n < 2)
        return bac_fail(err, BAC_EINPUT, "%s: %d rows, need at least 2", path, *n);
    return BAC_OK;
}

bac_status bac_track_file_read(const char *path, double period_s, double L_c_m, int *n,
                               double **t, double **x, double **z, double **theta,
                               bac_err *err)
{
    enum { CAP = 1000000 };
    FILE *f;
    bac_status ost = bac_text_open_regular(path, "track", BAC_EINPUT, &f, err);
    if (ost)
        return ost;
    int cap = 4096;
    double *v = NULL;
    bac_status st;
    for (;;) { /* read, growing the buffer if the file has more rows */
        double *nv = realloc(v, 4 * (size_t)cap * sizeof *nv);
        if (!nv) {
            st = bac_fail(err, BAC_ENOMEM, "track: out of memory reading '%s'", path);
            break;
        }
        v = nv;
        rewind(f);
        st = read_rows(path, f, period_s > 0 ? period_s : 1.0, L_c_m > 0 ? L_c_m : 1.0, v, cap,
                       n, err);
        if (st == BAC_OK || cap >= CAP || !err || !strstr(err->msg, "more than"))
            break;
        cap *= 4;
    }
    fclose(f);
    if (st) {
        free(v);
        return st;
    }
    double *blk = malloc(4 * (size_t)*n * sizeof *blk);
    if (!blk) {
        free(v);
        return bac_fail(err, BAC_ENOMEM, "track: out of memory reading '%s'", path);
    }
    for (int i = 0; i < *n; i++)
        for (int c = 0; c < 4; c++)
            blk[(size_t)c * *n + i] = v[4 * (size_t)i + c];
    free(v);
    *t = blk;
    *x = blk + *n;
    *z = blk + 2 * (size_t)*n;
    *theta = blk + 3 * (size_t)*n;
    return BAC_OK;
}
