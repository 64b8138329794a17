/*
 * test_vtk.c: the VTK XML files of src/io/vtk.c, read back with an
 * independent XML parser (expat, Debian libexpat1-dev), not with our code.
 *
 * Every file must be well-formed XML (expat parses it to the end with no
 * error) with a VTKFile root of the right type, and hold what was given:
 * - field (.vts): a 4 x 3 node grid with known float values: the extents
 *   are "0 3 0 0 0 2", velocity (Float32, 3 components) reads back as
 *   (ux, 0, uz) and speed as speed, each float exactly (%.9g round-trips a
 *   float), the points exactly x0 + i dx, y, z0 + j dz with x fastest
 *   (point j * nx + i is node (i, j)); the edges are the domain's;
 * - rods (.vtp): each line cell's two points have the rod's centre as
 *   midpoint and are rod_length apart along its axis, in y = 0 (1e-15);
 *   connectivity 0..2N-1, offsets 2, 4, ..; cell data rod = index, radius;
 *   TimeValue = t exactly;
 * - blobs (.vtp): points and force (lambda) exactly, one vertex a blob;
 * - a real instant (the default colony at t = 0.37 T): every blob centre
 *   written lies within rod_radius of a rod segment written, between its
 *   tips, and each rod holds nblobs / nrods of them (measured: the centres
 *   lie on the axes, 4e-15 rod radii off), so centre +- (L/2) axis is the
 *   rod the solver saw;
 * - lines (.vtp): points exactly, offsets the running counts, cell data
 *   line = index; no lines is a valid empty file;
 * - collection (.pvd): one DataSet a step and part given (a NULL part left
 *   out), timestep exactly, part, file decoded by expat equal to the name
 *   given (with &, quotes and UTF-8);
 * - refusals: a NaN node, an infinite force, a 1-node grid, a file name
 *   with a newline or bad UTF-8 give BAC_ENUM / BAC_EINPUT with words, and
 *   *text NULL.
 * Elements are checked where they must sit (DataArray velocity inside
 * PointData inside Piece inside StructuredGrid inside VTKFile).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "test_util.h"
#include <expat.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/vtk.h"
#include "period/period.h"
#include "model/scene.h"

/* ---- a small tree of the document, built by expat's callbacks ---- */

typedef struct {
    char *name;
    char **attrs; /* key, value, ..., NULL */
    int parent;   /* -1 for the root */
    char *text;   /* character data directly inside, concatenated */
    size_t tlen;
} xnode;

typedef struct {
    xnode *v;
    int n, cap, cur;
} xdoc;

static char *dup(const char *s, size_t n)
{
    char *d = malloc(n + 1);
    assert_non_null(d);
    memcpy(d, s, n);
    d[n] = 0;
    return d;
}

static void on_start(void *ud, const XML_Char *name, const XML_Char **atts)
{
    xdoc *d = ud;
    if (d->n == d->cap) {
        d->cap = d->cap ? 2 * d->cap : 64;
        d->v = realloc(d->v, (size_t)d->cap * sizeof *d->v);
        assert_non_null(d->v);
    }
    xnode *x = &d->v[d->n];
    memset(x, 0, sizeof *x);
    x->name = dup(name, strlen(name));
    int na = 0;
    while (atts[na])
        na++;
    x->attrs = calloc((size_t)na + 1, sizeof *x->attrs);
    assert_non_null(x->attrs);
    for (int k = 0; k < na; k++)
        x->attrs[k] = dup(atts[k], strlen(atts[k]));
    x->parent = d->cur;
    d->cur = d->n++;
}

static void on_end(void *ud, const XML_Char *name)
{
    xdoc *d = ud;
    (void)name;
    d->cur = d->v[d->cur].parent;
}

static void on_text(void *ud, const XML_Char *s, int len)
{
    xdoc *d = ud;
    if (d->cur < 0)
        return;
    xnode *x = &d->v[d->cur];
    x->text = realloc(x->text, x->tlen + (size_t)len + 1);
    assert_non_null(x->text);
    memcpy(x->text + x->tlen, s, (size_t)len);
    x->tlen += (size_t)len;
    x->text[x->tlen] = 0;
}

/* Parse text (the well-formedness check: expat must reach the end with no
 * error) into d. */
static void parse(const char *text, size_t len, xdoc *d)
{
    assert_non_null(text);
    assert_int_equal(strlen(text), len);
    memset(d, 0, sizeof *d);
    d->cur = -1;
    XML_Parser p = XML_ParserCreate("UTF-8");
    assert_non_null(p);
    XML_SetUserData(p, d);
    XML_SetElementHandler(p, on_start, on_end);
    XML_SetCharacterDataHandler(p, on_text);
    if (XML_Parse(p, text, (int)len, 1) != XML_STATUS_OK) {
        print_error("expat: %s at line %lu\n", XML_ErrorString(XML_GetErrorCode(p)),
                    (unsigned long)XML_GetCurrentLineNumber(p));
        fail();
    }
    XML_ParserFree(p);
    assert_true(d->n > 0);
    assert_int_equal(d->v[0].parent, -1);
    assert_string_equal(d->v[0].name, "VTKFile");
}

static void xdoc_free(xdoc *d)
{
    for (int i = 0; i < d->n; i++) {
        free(d->v[i].name);
        for (char **a = d->v[i].attrs; *a; a++)
            free(*a);
        free(d->v[i].attrs);
        free(d->v[i].text);
    }
    free(d->v);
}

static const char *attr(const xnode *x, const char *key)
{
    for (char **a = x->attrs; *a; a += 2)
        if (!strcmp(a[0], key))
            return a[1];
    return NULL;
}

/* The element at the path "A/B/C" from the root (the root's name first),
 * the last one's Name attribute equal to name when name is not NULL; it
 * must be the only such element. */
static const xnode *at(const xdoc *d, const char *path, const char *name)
{
    const xnode *found = NULL;
    for (int i = 0; i < d->n; i++) {
        /* the chain of names from the root down to i, as a path */
        char chain[512] = "";
        int idx[32], m = 0;
        for (int j = i; j >= 0 && m < 32; j = d->v[j].parent)
            idx[m++] = j;
        for (int k = m - 1; k >= 0; k--) {
            strcat(chain, d->v[idx[k]].name);
            if (k)
                strcat(chain, "/");
        }
        if (strcmp(chain, path))
            continue;
        const char *nm = attr(&d->v[i], "Name");
        if (name && (!nm || strcmp(nm, name)))
            continue;
        if (found) {
            print_error("two elements %s Name=%s\n", path, name ? name : "(any)");
            fail();
        }
        found = &d->v[i];
    }
    if (!found) {
        print_error("no element %s Name=%s\n", path, name ? name : "(any)");
        fail();
    }
    return found;
}

static int count(const xdoc *d, const char *elem)
{
    int c = 0;
    for (int i = 0; i < d->n; i++)
        c += !strcmp(d->v[i].name, elem);
    return c;
}

static void assert_attr(const xnode *x, const char *key, const char *want)
{
    const char *got = attr(x, key);
    if (!got || strcmp(got, want)) {
        print_error("<%s %s=\"%s\">, want \"%s\"\n", x->name, key, got ? got : "(none)", want);
        fail();
    }
}

/* The numbers of a DataArray, by strtod (strtof for Float32: a float
 * printed with %.9g reads back as that float); *n their count. The whole
 * text must be numbers and blanks. */
static double *numbers(const xnode *x, int *n)
{
    const char *type = attr(x, "type");
    assert_non_null(type);
    assert_attr(x, "format", "ascii");
    int f32 = !strcmp(type, "Float32");
    int cap = 16, k = 0;
    double *v = malloc((size_t)cap * sizeof *v);
    assert_non_null(v);
    const char *s = x->text ? x->text : "";
    for (;;) {
        while (*s == ' ' || *s == '\n' || *s == '\t' || *s == '\r')
            s++;
        if (!*s)
            break;
        char *e;
        double d = f32 ? (double)strtof(s, &e) : strtod(s, &e);
        if (e == s) {
            print_error("not a number in DataArray: '%.20s'\n", s);
            fail();
        }
        s = e;
        if (k == cap) {
            cap *= 2;
            v = realloc(v, (size_t)cap * sizeof *v);
            assert_non_null(v);
        }
        v[k++] = d;
    }
    *n = k;
    return v;
}

/* The DataArray's type and components checked, and its ntuples tuples
 * (malloc'd). */
static double *array(const xnode *x, const char *type, int ncomp, int ntuples)
{
    assert_attr(x, "type", type);
    const char *nc = attr(x, "NumberOfComponents");
    assert_int_equal(nc ? atoi(nc) : 1, ncomp);
    int n;
    double *v = numbers(x, &n);
    assert_int_equal(n, ncomp * ntuples);
    return v;
}

static void assert_ints(const double *v, const long long *want, int n)
{
    for (int i = 0; i < n; i++)
        if (v[i] != (double)want[i]) {
            print_error("value %d = %g, want %lld\n", i, v[i], want[i]);
            fail();
        }
}

/* ---- the files ---- */

static void test_field_reads_back(void **state)
{
    (void)state;
    bac_field f;
    bac_err err;
    const int nx = 4, nz = 3;
    assert_int_equal(bac_field_new(&f, nx, nz, -1.0, 2.0, 0.5, 1.5, &err), BAC_OK);
    for (int j = 0; j < nz; j++)
        for (int i = 0; i < nx; i++) {
            int k = j * nx + i;
            f.ux[k] = (float)(0.1 * i - 0.37 * j + 1.0 / 3.0);
            f.uz[k] = (float)(1e-3 * sin(i + 2.0 * j) - 1e-8 * i);
            f.speed[k] = sqrtf(f.ux[k] * f.ux[k] + f.uz[k] * f.uz[k]);
        }
    const double y = 0.25;
    char *text = NULL;
    size_t len = 0;
    assert_int_equal(bac_vtk_field_text(&f, y, &text, &len, &err), BAC_OK);
    xdoc d;
    parse(text, len, &d);
    assert_attr(&d.v[0], "type", "StructuredGrid");
    assert_attr(at(&d, "VTKFile/StructuredGrid", NULL), "WholeExtent", "0 3 0 0 0 2");
    assert_attr(at(&d, "VTKFile/StructuredGrid/Piece", NULL), "Extent", "0 3 0 0 0 2");
    const xnode *pd = at(&d, "VTKFile/StructuredGrid/Piece/PointData", NULL);
    assert_attr(pd, "Vectors", "velocity");
    assert_attr(pd, "Scalars", "speed");
    const int np = nx * nz;
    double *vel = array(at(&d, "VTKFile/StructuredGrid/Piece/PointData/DataArray", "velocity"),
                        "Float32", 3, np);
    double *spd = array(at(&d, "VTKFile/StructuredGrid/Piece/PointData/DataArray", "speed"),
                        "Float32", 1, np);
    double *pts = array(at(&d, "VTKFile/StructuredGrid/Piece/Points/DataArray", NULL),
                        "Float64", 3, np);
    for (int j = 0; j < nz; j++)
        for (int i = 0; i < nx; i++) {
            int k = j * nx + i;
            assert_true(vel[3 * k] == (double)f.ux[k]);
            assert_true(vel[3 * k + 1] == 0.0);
            assert_true(vel[3 * k + 2] == (double)f.uz[k]);
            assert_true(spd[k] == (double)f.speed[k]);
            /* speed is the in-plane |velocity| of the same point (float rounding) */
            ASSERT_REL(spd[k], hypot(vel[3 * k], vel[3 * k + 2]), 2e-7);
            assert_true(pts[3 * k] == f.x0 + i * f.dx);
            assert_true(pts[3 * k + 1] == y);
            assert_true(pts[3 * k + 2] == f.z0 + j * f.dz);
        }
    /* the first and last nodes lie on the domain's edges */
    ASSERT_ABS(pts[0], -1.0, 1e-15);
    ASSERT_ABS(pts[3 * (nx - 1)], 2.0, 1e-15);
    ASSERT_ABS(pts[2], 0.5, 1e-15);
    ASSERT_ABS(pts[3 * (np - 1) + 2], 1.5, 1e-15);
    free(vel);
    free(spd);
    free(pts);
    xdoc_free(&d);
    free(text);
    bac_field_free(&f);
}

/* A synthetic instant: 3 rods at angle th, 5 blobs. */
static void make_instant(bac_instant *in, double *buf)
{
    memset(in, 0, sizeof *in);
    const double th = 0.3;
    in->t = 0.3;
    in->nrods = 3;
    in->rod_length = 4.0;
    in->rod_radius = 0.125;
    in->rod_x = buf;
    in->rod_z = buf + 3;
    in->rod_ax = buf + 6;
    in->rod_az = buf + 9;
    for (int n = 0; n < 3; n++) {
        in->rod_x[n] = 0.1 * n + 1.0 / 7.0;
        in->rod_z[n] = -0.2 + 1.0 / 3.0 * n;
        in->rod_ax[n] = cos(th);
        in->rod_az[n] = -sin(th);
    }
    in->nblobs = 5;
    in->blob_radius = 0.0625;
    in->pos = buf + 12;
    in->lambda = buf + 27;
    for (int k = 0; k < 15; k++) {
        in->pos[k] = sin(1.0 + k) / 3.0;
        in->lambda[k] = cos(2.0 * k) * 1e-5 / 7.0;
    }
}

static void test_rods_read_back(void **state)
{
    (void)state;
    bac_instant in;
    double buf[42];
    make_instant(&in, buf);
    char *text;
    size_t len;
    bac_err err;
    assert_int_equal(bac_vtk_rods_text(&in, &text, &len, &err), BAC_OK);
    xdoc d;
    parse(text, len, &d);
    assert_attr(&d.v[0], "type", "PolyData");
    const xnode *piece = at(&d, "VTKFile/PolyData/Piece", NULL);
    assert_attr(piece, "NumberOfPoints", "6");
    assert_attr(piece, "NumberOfLines", "3");
    assert_attr(piece, "NumberOfVerts", "0");
    assert_attr(piece, "NumberOfPolys", "0");
    assert_attr(piece, "NumberOfStrips", "0");
    double *pts = array(at(&d, "VTKFile/PolyData/Piece/Points/DataArray", NULL), "Float64", 3, 6);
    for (int n = 0; n < 3; n++) {
        const double *a = pts + 6 * n, *b = a + 3;
        ASSERT_ABS(0.5 * (a[0] + b[0]), in.rod_x[n], 1e-15);
        ASSERT_ABS(0.5 * (a[2] + b[2]), in.rod_z[n], 1e-15);
        assert_true(a[1] == 0.0 && b[1] == 0.0);
        ASSERT_REL(hypot(b[0] - a[0], b[2] - a[2]), in.rod_length, 1e-15);
        /* from the first point to the second along the axis */
        ASSERT_ABS((b[0] - a[0]) / in.rod_length, in.rod_ax[n], 1e-15);
        ASSERT_ABS((b[2] - a[2]) / in.rod_length, in.rod_az[n], 1e-15);
    }
    double *con = array(at(&d, "VTKFile/PolyData/Piece/Lines/DataArray", "connectivity"),
                        "Int64", 1, 6);
    double *off = array(at(&d, "VTKFile/PolyData/Piece/Lines/DataArray", "offsets"), "Int64", 1, 3);
    assert_ints(con, (const long long[]){0, 1, 2, 3, 4, 5}, 6);
    assert_ints(off, (const long long[]){2, 4, 6}, 3);
    assert_attr(at(&d, "VTKFile/PolyData/Piece/CellData", NULL), "Scalars", "rod");
    double *rod = array(at(&d, "VTKFile/PolyData/Piece/CellData/DataArray", "rod"), "Int64", 1, 3);
    double *rad = array(at(&d, "VTKFile/PolyData/Piece/CellData/DataArray", "radius"), "Float64",
                        1, 3);
    assert_ints(rod, (const long long[]){0, 1, 2}, 3);
    for (int n = 0; n < 3; n++)
        assert_true(rad[n] == in.rod_radius);
    const xnode *tv = at(&d, "VTKFile/PolyData/FieldData/DataArray", "TimeValue");
    assert_attr(tv, "NumberOfTuples", "1");
    double *t = array(tv, "Float64", 1, 1);
    assert_true(t[0] == in.t);
    assert_int_equal(count(&d, "Verts"), 0);
    free(t);
    free(pts);
    free(con);
    free(off);
    free(rod);
    free(rad);
    xdoc_free(&d);
    free(text);
}

static void test_blobs_read_back(void **state)
{
    (void)state;
    bac_instant in;
    double buf[42];
    make_instant(&in, buf);
    char *text;
    size_t len;
    bac_err err;
    assert_int_equal(bac_vtk_blobs_text(&in, &text, &len, &err), BAC_OK);
    xdoc d;
    parse(text, len, &d);
    assert_attr(&d.v[0], "type", "PolyData");
    const xnode *piece = at(&d, "VTKFile/PolyData/Piece", NULL);
    assert_attr(piece, "NumberOfPoints", "5");
    assert_attr(piece, "NumberOfVerts", "5");
    assert_attr(piece, "NumberOfLines", "0");
    double *pts = array(at(&d, "VTKFile/PolyData/Piece/Points/DataArray", NULL), "Float64", 3, 5);
    assert_attr(at(&d, "VTKFile/PolyData/Piece/PointData", NULL), "Vectors", "force");
    double *frc = array(at(&d, "VTKFile/PolyData/Piece/PointData/DataArray", "force"), "Float64",
                        3, 5);
    for (int k = 0; k < 15; k++) {
        assert_true(pts[k] == in.pos[k]);
        assert_true(frc[k] == in.lambda[k]);
    }
    double *con = array(at(&d, "VTKFile/PolyData/Piece/Verts/DataArray", "connectivity"),
                        "Int64", 1, 5);
    double *off = array(at(&d, "VTKFile/PolyData/Piece/Verts/DataArray", "offsets"), "Int64", 1, 5);
    assert_ints(con, (const long long[]){0, 1, 2, 3, 4}, 5);
    assert_ints(off, (const long long[]){1, 2, 3, 4, 5}, 5);
    double *r = array(at(&d, "VTKFile/PolyData/FieldData/DataArray", "blob_radius"), "Float64", 1,
                      1);
    double *t = array(at(&d, "VTKFile/PolyData/FieldData/DataArray", "TimeValue"), "Float64", 1,
                      1);
    assert_true(r[0] == in.blob_radius);
    assert_true(t[0] == in.t);
    free(r);
    free(t);
    free(pts);
    free(frc);
    free(con);
    free(off);
    xdoc_free(&d);
    free(text);
}

/* evolve's points (bac_vtk_points_text): the blobs with their bodies and
 * forces, every value read back exactly; tracers numbered from 1 without
 * ids; no points a valid empty file; a non-finite position refused. */
static void test_points_read_back(void **state)
{
    (void)state;
    const double xyz[9] = {0.1, -2, 3.25, 1e-17, 4, 5, -6.5, 7, 0.3};
    const double vec[9] = {1, 2, 3, -4, 5, -6, 7e-9, 8, 9};
    const long ids[3] = {1, 1, 2};
    bac_vtk_points pt = {.n = 3, .xyz = xyz, .id_name = "body", .ids = ids, .vec_name = "force",
                         .vec = vec, .t = 0.125, .radius = 0.03};
    char *text;
    size_t len;
    bac_err err;
    assert_int_equal(bac_vtk_points_text(&pt, &text, &len, &err), BAC_OK);
    xdoc d;
    parse(text, len, &d);
    const xnode *piece = at(&d, "VTKFile/PolyData/Piece", NULL);
    assert_attr(piece, "NumberOfPoints", "3");
    assert_attr(piece, "NumberOfVerts", "3");
    assert_attr(at(&d, "VTKFile/PolyData/Piece/PointData", NULL), "Scalars", "body");
    double *p = array(at(&d, "VTKFile/PolyData/Piece/Points/DataArray", NULL), "Float64", 3, 3);
    double *f = array(at(&d, "VTKFile/PolyData/Piece/PointData/DataArray", "force"), "Float64",
                      3, 3);
    double *b = array(at(&d, "VTKFile/PolyData/Piece/PointData/DataArray", "body"), "Int64", 1, 3);
    for (int k = 0; k < 9; k++)
        assert_true(p[k] == xyz[k] && f[k] == vec[k]);
    assert_ints(b, (const long long[]){1, 1, 2}, 3);
    double *r = array(at(&d, "VTKFile/PolyData/FieldData/DataArray", "blob_radius"), "Float64", 1,
                      1);
    assert_true(r[0] == 0.03);
    free(p), free(f), free(b), free(r);
    xdoc_free(&d);
    free(text);
    /* tracers: numbered 1.. without ids, no vectors, no radius */
    pt = (bac_vtk_points){.n = 3, .xyz = xyz, .id_name = "tracer", .t = 1};
    assert_int_equal(bac_vtk_points_text(&pt, &text, &len, &err), BAC_OK);
    parse(text, len, &d);
    b = array(at(&d, "VTKFile/PolyData/Piece/PointData/DataArray", "tracer"), "Int64", 1, 3);
    assert_ints(b, (const long long[]){1, 2, 3}, 3);
    assert_null(strstr(text, "blob_radius"));
    free(b);
    xdoc_free(&d);
    free(text);
    pt.n = 0;
    assert_int_equal(bac_vtk_points_text(&pt, &text, &len, &err), BAC_OK);
    assert_non_null(strstr(text, "NumberOfPoints=\"0\""));
    free(text);
    double bad[3] = {0, NAN, 0};
    pt = (bac_vtk_points){.n = 1, .xyz = bad, .id_name = "tracer", .t = 1};
    assert_int_equal(bac_vtk_points_text(&pt, &text, &len, &err), BAC_ENUM);
    assert_non_null(strstr(err.msg, "point 0"));
    assert_null(text);
}

/* A real instant (the default colony, t = 0.37 T): the rods written as
 * segments from centre, axis and length hold the blobs written beside
 * them: every blob centre lies within rod_radius of a segment, between its
 * tips, and each rod holds the same number of blobs. */
static void test_rods_hold_their_blobs(void **state)
{
    (void)state;
    bac_scene s;
    bac_scene_defaults(&s);
    s.samples = 24;
    bac_period p;
    bac_instant in;
    bac_err err;
    assert_int_equal(bac_period_compute(&s, NULL, &p, &err), BAC_OK);
    assert_int_equal(bac_instant_at(&s, &p, 0.37, &in, &err), BAC_OK);
    char *rt, *bt;
    size_t rl, bl;
    assert_int_equal(bac_vtk_rods_text(&in, &rt, &rl, &err), BAC_OK);
    assert_int_equal(bac_vtk_blobs_text(&in, &bt, &bl, &err), BAC_OK);
    xdoc rd, bd;
    parse(rt, rl, &rd);
    parse(bt, bl, &bd);
    const int N = in.nrods, nb = in.nblobs;
    double *seg = array(at(&rd, "VTKFile/PolyData/Piece/Points/DataArray", NULL), "Float64", 3,
                        2 * N);
    double *rad = array(at(&rd, "VTKFile/PolyData/Piece/CellData/DataArray", "radius"),
                        "Float64", 1, N);
    double *pos = array(at(&bd, "VTKFile/PolyData/Piece/Points/DataArray", NULL), "Float64", 3,
                        nb);
    int *held = calloc((size_t)N, sizeof *held);
    assert_non_null(held);
    double worst = 0;
    for (int k = 0; k < nb; k++) {
        const double *q = pos + 3 * k;
        double best = INFINITY;
        int who = -1;
        for (int n = 0; n < N; n++) {
            const double *a = seg + 6 * n, *b = a + 3;
            double ab[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
            double aq[3] = {q[0] - a[0], q[1] - a[1], q[2] - a[2]};
            double L2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
            double u = (aq[0] * ab[0] + aq[1] * ab[1] + aq[2] * ab[2]) / L2;
            if (u < -1e-12 || u > 1 + 1e-12)
                continue; /* beyond this rod's tips */
            double c[3] = {aq[0] - u * ab[0], aq[1] - u * ab[1], aq[2] - u * ab[2]};
            double dist = sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
            if (dist < best) {
                best = dist;
                who = n;
            }
        }
        assert_true(who >= 0);
        worst = fmax(worst, best / rad[who]);
        held[who]++;
    }
    print_message("%d rods, %d blobs: farthest blob centre %.3g rod radii from its rod's axis\n",
                  N, nb, worst);
    assert_true(worst <= 1 + 1e-9);
    for (int n = 0; n < N; n++)
        assert_int_equal(held[n], nb / N);
    free(held);
    free(seg);
    free(rad);
    free(pos);
    xdoc_free(&rd);
    xdoc_free(&bd);
    free(rt);
    free(bt);
    bac_instant_free(&in);
    bac_period_free(&p);
}

static void test_lines_read_back(void **state)
{
    (void)state;
    /* an open line of 3 points and a closed one of 4 (first == last) */
    double x0[3] = {0.1, 0.2 + 1e-17, 1.0 / 3.0}, z0[3] = {-1.0 / 7.0, 0.0, 2.5};
    double x1[4] = {1, 2, 1, 1}, z1[4] = {0, 1, 2.0 / 3.0, 0};
    bac_polyline pl[2] = {{3, x0, z0}, {4, x1, z1}};
    bac_streamlines sl = {2, pl};
    char *text;
    size_t len;
    bac_err err;
    const double y = -0.5;
    assert_int_equal(bac_vtk_lines_text(&sl, y, &text, &len, &err), BAC_OK);
    xdoc d;
    parse(text, len, &d);
    assert_attr(&d.v[0], "type", "PolyData");
    const xnode *piece = at(&d, "VTKFile/PolyData/Piece", NULL);
    assert_attr(piece, "NumberOfPoints", "7");
    assert_attr(piece, "NumberOfLines", "2");
    assert_attr(piece, "NumberOfVerts", "0");
    double *pts = array(at(&d, "VTKFile/PolyData/Piece/Points/DataArray", NULL), "Float64", 3, 7);
    for (int k = 0; k < 7; k++) {
        const bac_polyline *p = k < 3 ? &pl[0] : &pl[1];
        int i = k < 3 ? k : k - 3;
        assert_true(pts[3 * k] == p->x[i]);
        assert_true(pts[3 * k + 1] == y);
        assert_true(pts[3 * k + 2] == p->z[i]);
    }
    double *con = array(at(&d, "VTKFile/PolyData/Piece/Lines/DataArray", "connectivity"),
                        "Int64", 1, 7);
    double *off = array(at(&d, "VTKFile/PolyData/Piece/Lines/DataArray", "offsets"), "Int64", 1, 2);
    double *id = array(at(&d, "VTKFile/PolyData/Piece/CellData/DataArray", "line"), "Int64", 1, 2);
    assert_ints(con, (const long long[]){0, 1, 2, 3, 4, 5, 6}, 7);
    assert_ints(off, (const long long[]){3, 7}, 2);
    assert_ints(id, (const long long[]){0, 1}, 2);
    free(pts);
    free(con);
    free(off);
    free(id);
    xdoc_free(&d);
    free(text);

    /* no lines (a still fluid): a valid empty file */
    bac_streamlines none = {0, NULL};
    assert_int_equal(bac_vtk_lines_text(&none, 0.0, &text, &len, &err), BAC_OK);
    parse(text, len, &d);
    piece = at(&d, "VTKFile/PolyData/Piece", NULL);
    assert_attr(piece, "NumberOfPoints", "0");
    assert_attr(piece, "NumberOfLines", "0");
    pts = array(at(&d, "VTKFile/PolyData/Piece/Points/DataArray", NULL), "Float64", 3, 0);
    free(pts);
    xdoc_free(&d);
    free(text);
}

static void test_collection_lists_the_series(void **state)
{
    (void)state;
    const double times[3] = {0.0, 0.1, 1.0 / 3.0};
    /* two parts a step; the second step has no lines (NULL) */
    const char *files[6] = {"field_0000.vts", "lines & \"more\" <0>.vtp",
                            "field_0001.vts", NULL,
                            "field_0002.vts", "lignes_\xc3\xa9t\xc3\xa9_0002.vtp"};
    char *text;
    size_t len;
    bac_err err;
    assert_int_equal(bac_vtk_pvd_text(3, times, files, 2, &text, &len, &err), BAC_OK);
    xdoc d;
    parse(text, len, &d);
    assert_attr(&d.v[0], "type", "Collection");
    assert_int_equal(count(&d, "DataSet"), 5);
    int seen = 0;
    for (int i = 0; i < d.n; i++) {
        if (strcmp(d.v[i].name, "DataSet"))
            continue;
        const xnode *x = &d.v[i];
        assert_string_equal(d.v[x->parent].name, "Collection");
        assert_int_equal(d.v[x->parent].parent, 0);
        /* the entries in order: step k part p, skipping the NULL */
        static const int step[5] = {0, 0, 1, 2, 2}, part[5] = {0, 1, 0, 0, 1};
        int k = step[seen], p = part[seen];
        assert_true(strtod(attr(x, "timestep"), NULL) == times[k]);
        assert_int_equal(atoi(attr(x, "part")), p);
        assert_attr(x, "group", "");
        assert_attr(x, "file", files[2 * k + p]); /* expat decoded the escapes */
        seen++;
    }
    assert_int_equal(seen, 5);
    xdoc_free(&d);
    free(text);

    /* no steps: an empty collection, still a valid file */
    assert_int_equal(bac_vtk_pvd_text(0, NULL, NULL, 1, &text, &len, &err), BAC_OK);
    parse(text, len, &d);
    assert_int_equal(count(&d, "DataSet"), 0);
    at(&d, "VTKFile/Collection", NULL);
    xdoc_free(&d);
    free(text);
}

static void test_refusals(void **state)
{
    (void)state;
    bac_err err;
    char *text = (char *)"x";
    size_t len = 7;

    bac_field f;
    assert_int_equal(bac_field_new(&f, 4, 3, 0, 1, 0, 1, &err), BAC_OK);
    f.uz[1 * 4 + 2] = NAN;
    assert_int_equal(bac_vtk_field_text(&f, 0.0, &text, &len, &err), BAC_ENUM);
    assert_null(text);
    assert_int_equal(len, 0);
    print_message("NaN node: %s\n", err.msg);
    assert_non_null(strstr(err.msg, "uz at node (2, 1)"));
    f.uz[6] = 0;
    f.nx = 1;
    assert_int_equal(bac_vtk_field_text(&f, 0.0, &text, &len, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "vtk: field"));
    f.nx = 4;
    assert_int_equal(bac_vtk_field_text(&f, INFINITY, &text, &len, &err), BAC_ENUM);
    assert_int_equal(bac_vtk_field_text(&f, 0.0, NULL, &len, &err), BAC_EINPUT);
    bac_field_free(&f);

    bac_instant in;
    double buf[42];
    make_instant(&in, buf);
    in.lambda[7] = INFINITY;
    assert_int_equal(bac_vtk_blobs_text(&in, &text, &len, &err), BAC_ENUM);
    assert_null(text);
    print_message("infinite force: %s\n", err.msg);
    assert_non_null(strstr(err.msg, "force of blob 2"));
    in.rod_length = 0;
    assert_int_equal(bac_vtk_rods_text(&in, &text, &len, &err), BAC_EINPUT);
    assert_int_equal(bac_vtk_rods_text(NULL, &text, &len, &err), BAC_EINPUT);

    bac_polyline empty = {0, NULL, NULL};
    bac_streamlines sl = {1, &empty};
    assert_int_equal(bac_vtk_lines_text(&sl, 0.0, &text, &len, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "line 0"));

    const double t[1] = {0.5};
    const char *nl[1] = {"a\nb.vts"}, *bad[1] = {"a\xff.vts"}, *over[1] = {"\xc0\xaf.vts"},
               *blank[1] = {""};
    assert_int_equal(bac_vtk_pvd_text(1, t, nl, 1, &text, &len, &err), BAC_EINPUT);
    print_message("newline in a name: %s\n", err.msg);
    assert_non_null(strstr(err.msg, "byte 1"));
    assert_int_equal(bac_vtk_pvd_text(1, t, bad, 1, &text, &len, &err), BAC_EINPUT);
    assert_int_equal(bac_vtk_pvd_text(1, t, over, 1, &text, &len, &err), BAC_EINPUT);
    assert_int_equal(bac_vtk_pvd_text(1, t, blank, 1, &text, &len, &err), BAC_EINPUT);
    const double tn[1] = {NAN};
    const char *ok[1] = {"a.vts"};
    assert_int_equal(bac_vtk_pvd_text(1, tn, ok, 1, &text, &len, &err), BAC_ENUM);
    assert_int_equal(bac_vtk_pvd_text(1, t, ok, 0, &text, &len, &err), BAC_EINPUT);
    assert_null(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_field_reads_back),
        cmocka_unit_test(test_rods_read_back),
        cmocka_unit_test(test_blobs_read_back),
        cmocka_unit_test(test_points_read_back),
        cmocka_unit_test(test_rods_hold_their_blobs),
        cmocka_unit_test(test_lines_read_back),
        cmocka_unit_test(test_collection_lists_the_series),
        cmocka_unit_test(test_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
