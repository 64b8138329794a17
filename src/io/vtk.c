/*
 * vtk.c: VTK XML text (.vts, .vtp, .pvd) built in memory; see vtk.h for
 * the layouts. One growing buffer per file, appended with printf; every
 * value is checked finite before anything is appended, so a refused input
 * costs no allocation.
 */
#include "io/vtk.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    char *s;
    size_t len, cap;
    int oom; /* an append failed: the text is incomplete */
} vbuf;

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static void put(vbuf *b, const char *fmt, ...)
{
    if (b->oom)
        return;
    for (;;) {
        size_t room = b->cap - b->len;
        va_list ap;
        va_start(ap, fmt);
        int n = b->s ? vsnprintf(b->s + b->len, room, fmt, ap) : -2;
        va_end(ap);
        if (n == -1) { /* an encoding error: cannot happen for our formats */
            b->oom = 1;
            return;
        }
        if (n >= 0 && (size_t)n < room) {
            b->len += (size_t)n;
            return;
        }
        size_t want = b->cap ? 2 * b->cap : 4096;
        while (n >= 0 && want - b->len <= (size_t)n)
            want *= 2;
        char *t = realloc(b->s, want);
        if (!t) {
            b->oom = 1;
            return;
        }
        b->s = t;
        b->cap = want;
    }
}

static bac_status finish(vbuf *b, char **text, size_t *len, bac_err *err)
{
    if (b->oom || !b->s) {
        free(b->s);
        return bac_fail(err, BAC_ENOMEM, "vtk: out of memory");
    }
    *text = b->s;
    *len = b->len;
    return BAC_OK;
}

static bac_status start(char **text, size_t *len, bac_err *err)
{
    if (!text || !len)
        return bac_fail(err, BAC_EINPUT, "vtk: no place for the text (NULL)");
    *text = NULL;
    *len = 0;
    return BAC_OK;
}

static void head(vbuf *b, const char *type)
{
    put(b, "<?xml version=\"1.0\"?>\n<VTKFile type=\"%s\" version=\"0.1\" "
           "byte_order=\"LittleEndian\">\n",
        type);
}

static void array_open(vbuf *b, const char *type, const char *name, int ncomp)
{
    put(b, "<DataArray type=\"%s\"", type);
    if (name)
        put(b, " Name=\"%s\"", name);
    if (ncomp > 1)
        put(b, " NumberOfComponents=\"%d\"", ncomp);
    put(b, " format=\"ascii\">\n");
}

/* One Float64 value as a FieldData array of one tuple. */
static void field_value(vbuf *b, const char *name, double v)
{
    put(b, "<DataArray type=\"Float64\" Name=\"%s\" NumberOfTuples=\"1\" "
           "format=\"ascii\">\n%.17g\n</DataArray>\n",
        name, v);
}

/* The Verts or Lines element of cells with counts[c] points each (NULL:
 * all of size `each`), points numbered in order. */
static void cells(vbuf *b, const char *elem, int ncells, const int *counts, int each)
{
    put(b, "<%s>\n", elem);
    array_open(b, "Int64", "connectivity", 1);
    long long p = 0;
    for (int c = 0; c < ncells; c++) {
        int m = counts ? counts[c] : each;
        for (int k = 0; k < m; k++)
            put(b, k ? " %lld" : "%lld", p++);
        put(b, "\n");
    }
    put(b, "</DataArray>\n");
    array_open(b, "Int64", "offsets", 1);
    p = 0;
    for (int c = 0; c < ncells; c++) {
        p += counts ? counts[c] : each;
        put(b, "%lld\n", p);
    }
    put(b, "</DataArray>\n</%s>\n", elem);
}

static void index_array(vbuf *b, const char *name, int n)
{
    array_open(b, "Int64", name, 1);
    for (int i = 0; i < n; i++)
        put(b, "%d\n", i);
    put(b, "</DataArray>\n");
}

static bac_status not_finite(bac_err *err, const char *what, long long i, double v)
{
    return bac_fail(err, BAC_ENUM, "vtk: %s %lld is not finite (%g): not written", what, i, v);
}

bac_status bac_vtk_field_text(const bac_field *f, double y, char **text, size_t *len,
                              bac_err *err)
{
    bac_status st = start(text, len, err);
    if (st)
        return st;
    if (!f || !f->ux || !f->uz || !f->speed)
        return bac_fail(err, BAC_EINPUT, "vtk: field: no grid (NULL)");
    if (f->nx < 2 || f->nz < 2)
        return bac_fail(err, BAC_EINPUT, "vtk: field: grid must be at least 2 x 2 nodes, got %d x %d",
                        f->nx, f->nz);
    if (!isfinite(f->x0) || !isfinite(f->z0) || !isfinite(f->dx) || !isfinite(f->dz) ||
        !isfinite(y))
        return bac_fail(err, BAC_ENUM,
                        "vtk: field: grid geometry not finite (x0 %g z0 %g dx %g dz %g y %g)",
                        f->x0, f->z0, f->dx, f->dz, y);
    const int nx = f->nx, nz = f->nz;
    const size_t n = (size_t)nx * (size_t)nz;
    for (size_t k = 0; k < n; k++) {
        const char *what = !isfinite(f->ux[k]) ? "ux" : !isfinite(f->uz[k]) ? "uz"
                           : !isfinite(f->speed[k]) ? "speed" : NULL;
        if (what)
            return bac_fail(err, BAC_ENUM,
                            "vtk: field: %s at node (%d, %d) is not finite: not written", what,
                            (int)(k % (size_t)nx), (int)(k / (size_t)nx));
    }
    vbuf b = {0};
    head(&b, "StructuredGrid");
    put(&b, "<StructuredGrid WholeExtent=\"0 %d 0 0 0 %d\">\n", nx - 1, nz - 1);
    put(&b, "<Piece Extent=\"0 %d 0 0 0 %d\">\n", nx - 1, nz - 1);
    put(&b, "<PointData Vectors=\"velocity\" Scalars=\"speed\">\n");
    array_open(&b, "Float32", "velocity", 3);
    for (size_t k = 0; k < n; k++)
        put(&b, "%.9g 0 %.9g\n", (double)f->ux[k], (double)f->uz[k]);
    put(&b, "</DataArray>\n");
    array_open(&b, "Float32", "speed", 1);
    for (size_t k = 0; k < n; k++)
        put(&b, "%.9g\n", (double)f->speed[k]);
    put(&b, "</DataArray>\n</PointData>\n<Points>\n");
    array_open(&b, "Float64", "Points", 3);
    for (int j = 0; j < nz; j++)
        for (int i = 0; i < nx; i++)
            put(&b, "%.17g %.17g %.17g\n", f->x0 + i * f->dx, y, f->z0 + j * f->dz);
    put(&b, "</DataArray>\n</Points>\n</Piece>\n</StructuredGrid>\n</VTKFile>\n");
    return finish(&b, text, len, err);
}

bac_status bac_vtk_rods_text(const bac_instant *in, char **text, size_t *len, bac_err *err)
{
    bac_status st = start(text, len, err);
    if (st)
        return st;
    if (!in || in->nrods < 1 || !in->rod_x || !in->rod_z || !in->rod_ax || !in->rod_az)
        return bac_fail(err, BAC_EINPUT, "vtk: rods: no rods (NULL or nrods %d)",
                        in ? in->nrods : 0);
    const double L = in->rod_length, r = in->rod_radius;
    if (!(isfinite(L) && isfinite(r) && L > 0 && r > 0))
        return bac_fail(err, BAC_EINPUT, "vtk: rods: length and radius must be > 0, got %g, %g",
                        L, r);
    if (!isfinite(in->t))
        return not_finite(err, "rods: time", 0, in->t);
    const int N = in->nrods;
    for (int n = 0; n < N; n++) {
        const double v[4] = {in->rod_x[n], in->rod_z[n], in->rod_ax[n], in->rod_az[n]};
        for (int c = 0; c < 4; c++)
            if (!isfinite(v[c]))
                return not_finite(err, "rods: centre or axis of rod", n, v[c]);
    }
    vbuf b = {0};
    head(&b, "PolyData");
    put(&b, "<PolyData>\n<FieldData>\n");
    field_value(&b, "TimeValue", in->t);
    put(&b, "</FieldData>\n");
    put(&b, "<Piece NumberOfPoints=\"%d\" NumberOfVerts=\"0\" NumberOfLines=\"%d\" "
            "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
        2 * N, N);
    put(&b, "<Points>\n");
    array_open(&b, "Float64", "Points", 3);
    for (int n = 0; n < N; n++) {
        const double hx = 0.5 * L * in->rod_ax[n], hz = 0.5 * L * in->rod_az[n];
        put(&b, "%.17g 0 %.17g\n%.17g 0 %.17g\n", in->rod_x[n] - hx, in->rod_z[n] - hz,
            in->rod_x[n] + hx, in->rod_z[n] + hz);
    }
    put(&b, "</DataArray>\n</Points>\n");
    cells(&b, "Lines", N, NULL, 2);
    put(&b, "<CellData Scalars=\"rod\">\n");
    index_array(&b, "rod", N);
    array_open(&b, "Float64", "radius", 1);
    for (int n = 0; n < N; n++)
        put(&b, "%.17g\n", r);
    put(&b, "</DataArray>\n</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n");
    return finish(&b, text, len, err);
}

bac_status bac_vtk_blobs_text(const bac_instant *in, char **text, size_t *len, bac_err *err)
{
    bac_status st = start(text, len, err);
    if (st)
        return st;
    if (!in || in->nblobs < 1 || !in->pos || !in->lambda)
        return bac_fail(err, BAC_EINPUT, "vtk: blobs: no blobs (NULL or nblobs %d)",
                        in ? in->nblobs : 0);
    if (!isfinite(in->t))
        return not_finite(err, "blobs: time", 0, in->t);
    if (!isfinite(in->blob_radius))
        return not_finite(err, "blobs: radius", 0, in->blob_radius);
    const int nb = in->nblobs;
    for (int k = 0; k < 3 * nb; k++) {
        if (!isfinite(in->pos[k]))
            return not_finite(err, "blobs: position of blob", k / 3, in->pos[k]);
        if (!isfinite(in->lambda[k]))
            return not_finite(err, "blobs: force of blob", k / 3, in->lambda[k]);
    }
    vbuf b = {0};
    head(&b, "PolyData");
    put(&b, "<PolyData>\n<FieldData>\n");
    field_value(&b, "TimeValue", in->t);
    field_value(&b, "blob_radius", in->blob_radius);
    put(&b, "</FieldData>\n");
    put(&b, "<Piece NumberOfPoints=\"%d\" NumberOfVerts=\"%d\" NumberOfLines=\"0\" "
            "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
        nb, nb);
    put(&b, "<PointData Vectors=\"force\">\n");
    array_open(&b, "Float64", "force", 3);
    for (int k = 0; k < nb; k++)
        put(&b, "%.17g %.17g %.17g\n", in->lambda[3 * k], in->lambda[3 * k + 1],
            in->lambda[3 * k + 2]);
    put(&b, "</DataArray>\n</PointData>\n<Points>\n");
    array_open(&b, "Float64", "Points", 3);
    for (int k = 0; k < nb; k++)
        put(&b, "%.17g %.17g %.17g\n", in->pos[3 * k], in->pos[3 * k + 1], in->pos[3 * k + 2]);
    put(&b, "</DataArray>\n</Points>\n");
    cells(&b, "Verts", nb, NULL, 1);
    put(&b, "</Piece>\n</PolyData>\n</VTKFile>\n");
    return finish(&b, text, len, err);
}

bac_status bac_vtk_lines_text(const bac_streamlines *sl, double y, char **text, size_t *len,
                              bac_err *err)
{
    bac_status st = start(text, len, err);
    if (st)
        return st;
    if (!sl || sl->count < 0 || (sl->count > 0 && !sl->lines))
        return bac_fail(err, BAC_EINPUT, "vtk: lines: no lines (NULL or count %d)",
                        sl ? sl->count : 0);
    if (!isfinite(y))
        return not_finite(err, "lines: plane y", 0, y);
    long long total = 0;
    int *counts = NULL;
    if (sl->count > 0 && !(counts = malloc((size_t)sl->count * sizeof *counts)))
        return bac_fail(err, BAC_ENOMEM, "vtk: out of memory");
    for (int l = 0; l < sl->count; l++) {
        const bac_polyline *pl = &sl->lines[l];
        if (pl->n < 1 || !pl->x || !pl->z) {
            free(counts);
            return bac_fail(err, BAC_EINPUT, "vtk: lines: line %d has no points (n %d)", l,
                            pl->n);
        }
        for (int k = 0; k < pl->n; k++)
            if (!isfinite(pl->x[k]) || !isfinite(pl->z[k])) {
                free(counts);
                return bac_fail(err, BAC_ENUM,
                                "vtk: lines: point %d of line %d is not finite: not written", k,
                                l);
            }
        counts[l] = pl->n;
        total += pl->n;
    }
    vbuf b = {0};
    head(&b, "PolyData");
    put(&b, "<PolyData>\n");
    put(&b, "<Piece NumberOfPoints=\"%lld\" NumberOfVerts=\"0\" NumberOfLines=\"%d\" "
            "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
        total, sl->count);
    put(&b, "<Points>\n");
    array_open(&b, "Float64", "Points", 3);
    for (int l = 0; l < sl->count; l++)
        for (int k = 0; k < sl->lines[l].n; k++)
            put(&b, "%.17g %.17g %.17g\n", sl->lines[l].x[k], y, sl->lines[l].z[k]);
    put(&b, "</DataArray>\n</Points>\n");
    cells(&b, "Lines", sl->count, counts, 0);
    free(counts);
    put(&b, "<CellData Scalars=\"line\">\n");
    index_array(&b, "line", sl->count);
    put(&b, "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n");
    return finish(&b, text, len, err);
}

/* 0 when s is valid UTF-8 (no overlong forms, surrogates or code points
 * past U+10FFFF) without control characters that XML 1.0 cannot hold;
 * otherwise 1 + the offending byte's offset. */
static size_t bad_name(const char *s)
{
    const unsigned char *u = (const unsigned char *)s;
    size_t i = 0;
    while (u[i]) {
        unsigned c = u[i];
        if (c < 0x80) {
            if (c < 0x20 || c == 0x7f)
                return i + 1;
            i++;
            continue;
        }
        int more = (c & 0xe0) == 0xc0 ? 1 : (c & 0xf0) == 0xe0 ? 2 : (c & 0xf8) == 0xf0 ? 3 : -1;
        if (more < 0)
            return i + 1;
        unsigned long cp = c & (0x3fu >> more);
        for (int k = 1; k <= more; k++) {
            if ((u[i + k] & 0xc0) != 0x80)
                return i + 1;
            cp = (cp << 6) | (u[i + k] & 0x3fu);
        }
        static const unsigned long least[4] = {0, 0x80, 0x800, 0x10000};
        if (cp < least[more] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff) ||
            (cp >= 0x80 && cp < 0xa0) || cp == 0xfffe || cp == 0xffff)
            return i + 1;
        i += (size_t)more + 1;
    }
    return 0;
}

static void put_escaped(vbuf *b, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '&': put(b, "&amp;"); break;
        case '<': put(b, "&lt;"); break;
        case '>': put(b, "&gt;"); break;
        case '"': put(b, "&quot;"); break;
        case '\'': put(b, "&apos;"); break;
        default: put(b, "%c", *s);
        }
    }
}

bac_status bac_vtk_pvd_text(int n, const double *times, const char *const *files, int nparts,
                            char **text, size_t *len, bac_err *err)
{
    bac_status st = start(text, len, err);
    if (st)
        return st;
    if (n < 0 || nparts < 1 || (n > 0 && (!times || !files)))
        return bac_fail(err, BAC_EINPUT,
                        "vtk: collection: bad size (%d steps of %d parts) or no times/files", n,
                        nparts);
    for (int k = 0; k < n; k++) {
        if (!isfinite(times[k]))
            return not_finite(err, "collection: time of step", k, times[k]);
        for (int p = 0; p < nparts; p++) {
            const char *name = files[(size_t)k * (size_t)nparts + (size_t)p];
            if (!name)
                continue;
            size_t at = bad_name(name);
            if (!name[0] || at)
                return bac_fail(err, BAC_EINPUT,
                                "vtk: collection: file name of step %d part %d %s (byte %zu)", k,
                                p, name[0] ? "is not UTF-8 text without control characters"
                                           : "is empty",
                                at ? at - 1 : 0);
        }
    }
    vbuf b = {0};
    head(&b, "Collection");
    put(&b, "<Collection>\n");
    for (int k = 0; k < n; k++)
        for (int p = 0; p < nparts; p++) {
            const char *name = files[(size_t)k * (size_t)nparts + (size_t)p];
            if (!name)
                continue;
            put(&b, "<DataSet timestep=\"%.17g\" group=\"\" part=\"%d\" file=\"", times[k], p);
            put_escaped(&b, name);
            put(&b, "\"/>\n");
        }
    put(&b, "</Collection>\n</VTKFile>\n");
    return finish(&b, text, len, err);
}

/* Every value of n triples finite, or the error naming what and which. */
static bac_status check_triples(size_t n, const double *v, const char *what, bac_err *err)
{
    for (size_t k = 0; v && k < 3 * n; k++)
        if (!isfinite(v[k]))
            return not_finite(err, what, (long long)(k / 3), v[k]);
    return BAC_OK;
}

bac_status bac_vtk_points_text(const bac_vtk_points *pt, char **text, size_t *len, bac_err *err)
{
    bac_status st = start(text, len, err);
    if (st)
        return st;
    if (!pt || (pt->n > 0 && !pt->xyz))
        return bac_fail(err, BAC_EINPUT, "vtk: points: no points array");
    if (!isfinite(pt->t))
        return not_finite(err, "points: time", 0, pt->t);
    if ((st = check_triples(pt->n, pt->xyz, "points: position of point", err)) ||
        (st = check_triples(pt->n, pt->vec, "points: vector of point", err)))
        return st;
    vbuf b = {0};
    head(&b, "PolyData");
    put(&b, "<PolyData>\n<FieldData>\n");
    field_value(&b, "TimeValue", pt->t);
    if (pt->radius > 0)
        field_value(&b, "blob_radius", pt->radius);
    put(&b, "</FieldData>\n");
    put(&b, "<Piece NumberOfPoints=\"%zu\" NumberOfVerts=\"%zu\" NumberOfLines=\"0\" "
            "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
        pt->n, pt->n);
    put(&b, "<PointData Scalars=\"%s\"%s%s%s>\n", pt->id_name, pt->vec ? " Vectors=\"" : "",
        pt->vec ? pt->vec_name : "", pt->vec ? "\"" : "");
    array_open(&b, "Int64", pt->id_name, 1);
    for (size_t k = 0; k < pt->n; k++)
        put(&b, "%lld\n", pt->ids ? (long long)pt->ids[k] : (long long)k + 1);
    put(&b, "</DataArray>\n");
    if (pt->vec) {
        array_open(&b, "Float64", pt->vec_name, 3);
        for (size_t k = 0; k < pt->n; k++)
            put(&b, "%.17g %.17g %.17g\n", pt->vec[3 * k], pt->vec[3 * k + 1], pt->vec[3 * k + 2]);
        put(&b, "</DataArray>\n");
    }
    put(&b, "</PointData>\n<Points>\n");
    array_open(&b, "Float64", "Points", 3);
    for (size_t k = 0; k < pt->n; k++)
        put(&b, "%.17g %.17g %.17g\n", pt->xyz[3 * k], pt->xyz[3 * k + 1], pt->xyz[3 * k + 2]);
    put(&b, "</DataArray>\n</Points>\n");
    cells(&b, "Verts", (int)pt->n, NULL, 1);
    put(&b, "</Piece>\n</PolyData>\n</VTKFile>\n");
    return finish(&b, text, len, err);
}
