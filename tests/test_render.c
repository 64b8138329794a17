/*
 * test_render.c: the headless renderer (src/render) and the PNG files
 * (src/io/png.c), with no GPU and no display (OSMesa llvmpipe/softpipe).
 *
 * - a 160 x 120 frame renders; in it the centre of a rod has the rod colour
 *   (lit: within 8/255 of BAC_RENDER_ROD_*, measured 4/255 above it from the
 *   specular highlight), a far pixel where the field is vmin has the
 *   colormap's low end (to 1/255), a pixel on a 3 px white line is white,
 *   and the picture is the right way up (z up, x right);
 * - the PNG written reads back (libpng) with the same size and pixels, and
 *   leaves no temporary file beside it;
 * - bad input gives BAC_EINPUT with a message naming the value or the file:
 *   width or height 0 or 100000, a missing shader folder, a missing colormap,
 *   a shader that does not compile (the GLSL log is quoted), a bad view;
 *   writing into a missing folder gives BAC_EIO naming the path;
 * - a 640 x 360 synthetic scene (rods, field, streamlines, trajectory,
 *   arrow, colour bar) renders; with BAC_RENDER_SAMPLE=path it is also
 *   written there (tests/data/render_sample.png is made so).
 *
 * - the camera (src/render/picture.c): over the frames of a period (the
 *   default scene, N_lambda 1, a tall 360 x 640 frame) and of
 *   three periods of a colony that turns, no rod pixel is on the frame's
 *   border or in the colour bar's column, and the rods are there (their
 *   pixels counted); the same frames at half the view's width do put rods
 *   on the border, so the check can fail; nor is any rod pixel under a box
 *   of text (the time, the parameters, the scale bar, the colour bar's
 *   numbers and label), at 640 x 360 and 1280 x 720 too;
 * - text: the strings and the colour bar's numbers are drawn where asked,
 *   in white, 14 px (the least) at 640 x 360 and 18 px at 1280 x 720; a missing font
 *   (BAC_FONT pointing nowhere) is BAC_EINPUT naming it;
 * - one speed scale: two instants of a picture have the same colour-bar
 *   range, the period's; a scale set (--color-max) is the one drawn;
 * - streamlines' arrowheads point the way the line runs; the colour bar's
 *   top triangle (field above vmax) and the key to the rods' colours are
 *   drawn, every box of text apart from every other;
 * - the anchored colony (issue 20 section 3): framed by default (its rods
 *   over the period span >= half the width, none clipped or under text),
 *   nothing but the wall below the wall line, the mean flow's mask covers
 *   every pixel a rod takes over the period;
 * - a longer caption (the force key, a panel label) leaves the view as it
 *   is; a coloured rod is drawn at least 5 px across;
 * - the chronophotograph (issue 20), the default scene at 1280 x 720 and
 *   N_lambda 0.6 at 1200 x 900 (what the figures use): every one of its
 *   12 snapshots is drawn, no two of them share a rod pixel (each drawn
 *   alone in the figure's layout), no text box meets another or a rod
 *   pixel, every box is inside the frame, and every snapshot carries a
 *   label (the boxes counted); drawn at their lab-frame places instead
 *   (no moving frame, as before) the snapshots do share pixels, so the
 *   check can fail;
 * - --units: the scale bar, read off the pixels (its white run in the
 *   lower left), is 1, 2 or 5 times a power of ten micrometres long
 *   (L_c = N h), and without units as many L_c, the two lengths apart;
 * - --color-scale log: the range drawn is four decades, its top the first
 *   decade above the period's peak; the far field, at the colour map's
 *   low end in most of a linear frame, is lifted off it in the log one.
 *
 * Run from the project root (shaders/ and assets/ are read from there).
 * Under `make check`, Mesa's own allocations that it never frees are not
 * ours: __lsan_default_suppressions below tells LeakSanitizer so
 * (tests/lsan.supp holds the same lines for other programs).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "test_util.h"
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "io/png.h"
#include "render/picture.h"
#include "render/render.h"

#define SHADERS "shaders"
#define CMAP "assets/colormap_viridis.csv"

/* Read by LeakSanitizer at start-up when the program is built with it. */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
    return "leak:libOSMesa.so\nleak:libgallium\n";
}

static const unsigned char *px_at(const bac_renderer *r, int col, int row)
{
    return bac_render_pixels(r) + ((size_t)row * (size_t)bac_render_width(r) + (size_t)col) * 4;
}

static void assert_rgb_near(const unsigned char *p, double r, double g, double b, double tol,
                            const char *what)
{
    double want[3] = {r * 255, g * 255, b * 255};
    for (int c = 0; c < 3; c++)
        if (!(fabs(p[c] - want[c]) <= tol)) {
            print_error("%s: pixel (%d, %d, %d), want (%.1f, %.1f, %.1f) to %.1f\n", what, p[0],
                        p[1], p[2], want[0], want[1], want[2], tol);
            fail();
        }
}

/* The viridis low end, as in assets/colormap_viridis.csv. */
#define LOW_R 0.267004
#define LOW_G 0.004874
#define LOW_B 0.329415

/* 160 x 120, view [-2, 2] x [-1.5, 1.5]: 0.025 world units per pixel, so
 * world (x, z) is at column (x + 2) / 0.025, row (1.5 - z) / 0.025. */
typedef struct {
    float field[41 * 31];
    double rx[1], rz[1], rax[1], raz[1];
    double lx[2], lz[2], ux[2], uz[2], ox[2], oz[2];
    bac_render_line line, lines[3];
    bac_render_scene s;
} small_scene;

static void make_small(small_scene *m)
{
    memset(m, 0, sizeof *m);
    /* (m->lines[0] is set from m->line at the end.) */
    /* A bump at (1.2, 0.8) in the upper right; vmin (0) elsewhere to 1e-50. */
    for (int j = 0; j < 31; j++)
        for (int i = 0; i < 41; i++) {
            double x = -2 + 0.1 * i, z = -1.5 + 0.1 * j;
            m->field[j * 41 + i] = (float)exp(-((x - 1.2) * (x - 1.2) + (z - 0.8) * (z - 0.8)) / 0.1);
        }
    m->rx[0] = -0.5;
    m->rz[0] = 0.0;
    m->rax[0] = 2.0; /* not unit: the renderer normalises */
    m->raz[0] = 0.0;
    m->lx[0] = -1.5;
    m->lx[1] = 1.5;
    m->lz[0] = m->lz[1] = -1.0125; /* on the centres of row 100 */
    m->line = (bac_render_line){.n = 2, .x = m->lx, .z = m->lz, .rgb = {1, 1, 1}, .width_px = 3};
    /* Vertical lines across the rod: one under it (column 48), one over it
     * (column 72). */
    m->ux[0] = m->ux[1] = -0.7875;
    m->ox[0] = m->ox[1] = -0.1875;
    m->uz[0] = m->oz[0] = -0.5;
    m->uz[1] = m->oz[1] = 0.5;
    m->lines[1] = (bac_render_line){.n = 2, .x = m->ux, .z = m->uz, .rgb = {1, 1, 1},
                                    .width_px = 3};
    m->lines[2] = (bac_render_line){.n = 2, .x = m->ox, .z = m->oz, .rgb = {1, 1, 1},
                                    .width_px = 3, .over_rods = 1};
    m->s = (bac_render_scene){.x0 = -2, .x1 = 2, .z0 = -1.5, .z1 = 1.5,
                              .field_nx = 41, .field_nz = 31, .field = m->field,
                              .vmin = 0, .vmax = 1,
                              .nrods = 1, .rod_x = m->rx, .rod_z = m->rz, .rod_ax = m->rax,
                              .rod_az = m->raz, .rod_length = 1.6, .rod_radius = 0.2,
                              .nlines = 3, .lines = m->lines};
    m->lines[0] = m->line;
}

static void test_small_frame(void **state)
{
    (void)state;
    bac_err err = {{0}};
    bac_renderer *r = bac_render_new(160, 120, SHADERS, CMAP, &err);
    if (!r) {
        print_error("%s\n", err.msg);
        fail();
    }
    const char *ver = bac_render_gl_version(r);
    int major = 0, minor = 0;
    assert_int_equal(sscanf(ver, "%d.%d", &major, &minor), 2);
    assert_true(major * 10 + minor >= 33);
    small_scene m;
    make_small(&m);
    if (bac_render_draw(r, &m.s, &err) != BAC_OK) {
        print_error("%s\n", err.msg);
        fail();
    }
    /* Rod centre (-0.5, 0): column 60, row 60. */
    assert_rgb_near(px_at(r, 60, 60), BAC_RENDER_ROD_R, BAC_RENDER_ROD_G, BAC_RENDER_ROD_B, 8,
                    "rod centre");
    /* The rod's far edge: darker than its centre (lit as a cylinder). */
    assert_true(px_at(r, 60, 52)[0] < px_at(r, 60, 60)[0]);
    /* Far from the bump the field is vmin: the colormap's low end. */
    assert_rgb_near(px_at(r, 5, 5), LOW_R, LOW_G, LOW_B, 1, "far field (upper left)");
    assert_rgb_near(px_at(r, 150, 115), LOW_R, LOW_G, LOW_B, 1, "far field (lower right)");
    /* The bump's top (1.2, 0.8): column 128, row 28, near the high end. */
    assert_true(px_at(r, 128, 28)[1] > 200);
    /* The white line at z = -1.0125: row 100 (z up: near the bottom). */
    assert_rgb_near(px_at(r, 80, 100), 1, 1, 1, 1, "line");
    assert_rgb_near(px_at(r, 80, 20), LOW_R, LOW_G, LOW_B, 1, "above the line");
    /* Where a line crosses the rod: under it the rod shows, over it the line. */
    assert_rgb_near(px_at(r, 48, 60), BAC_RENDER_ROD_R, BAC_RENDER_ROD_G, BAC_RENDER_ROD_B, 8,
                    "line under the rod");
    assert_rgb_near(px_at(r, 72, 60), 1, 1, 1, 1, "line over the rod");
    assert_rgb_near(px_at(r, 48, 75), 1, 1, 1, 1, "line under the rod, outside it");
    /* Alpha is opaque everywhere. */
    assert_int_equal(px_at(r, 0, 0)[3], 255);
    /* x to the right: the mirror image of the rod centre is field, not rod. */
    assert_true(abs((int)px_at(r, 100, 60)[0] - (int)(LOW_R * 255)) <= 1);
    /* A rod of its own colour (--color-by force): lit the same way, its
     * centre comes out at that colour. */
    const float red[3] = {0.9f, 0.2f, 0.1f};
    m.s.rod_rgb = red;
    assert_int_equal(bac_render_draw(r, &m.s, &err), BAC_OK);
    assert_rgb_near(px_at(r, 60, 60), 0.9, 0.2, 0.1, 8, "a coloured rod's centre");
    /* a coloured rod thinner than 5 px (radius 0.8 px) is drawn 5 px
     * across: its colour shows at its centre (measured 16/255 darker than
     * asked, the lighting of a 2.5 px radius) and 1.5 px off it */
    m.s.rod_radius = 0.02;
    assert_int_equal(bac_render_draw(r, &m.s, &err), BAC_OK);
    assert_rgb_near(px_at(r, 60, 60), 0.9, 0.2, 0.1, 22, "a thin coloured rod's centre");
    assert_true(px_at(r, 60, 58)[0] > 150 && px_at(r, 60, 61)[0] > 150);
    bac_render_free(r);
}

static int count_entries(const char *dir)
{
    DIR *d = opendir(dir);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));)
        n += strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
    if (d)
        closedir(d);
    return n;
}

static void test_png_roundtrip(void **state)
{
    (void)state;
    bac_err err = {{0}};
    bac_renderer *r = bac_render_new(160, 120, SHADERS, CMAP, &err);
    assert_non_null(r);
    small_scene m;
    make_small(&m);
    assert_int_equal(bac_render_draw(r, &m.s, &err), BAC_OK);
    char dir[] = "/tmp/bac_render_XXXXXX", path[64];
    assert_non_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/frame.png", dir);
    if (bac_render_write_png(r, path, &err) != BAC_OK) {
        print_error("%s\n", err.msg);
        fail();
    }
    /* Twice: the second replaces the first atomically. */
    assert_int_equal(bac_render_write_png(r, path, &err), BAC_OK);
    assert_int_equal(count_entries(dir), 1);
    int w = 0, h = 0;
    unsigned char *back = NULL;
    if (bac_png_read_rgba(path, &w, &h, &back, &err) != BAC_OK) {
        print_error("%s\n", err.msg);
        fail();
    }
    assert_int_equal(w, 160);
    assert_int_equal(h, 120);
    assert_memory_equal(back, bac_render_pixels(r), (size_t)w * h * 4);
    free(back);
    /* Not a PNG: a clear error naming the file. */
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs("not a png\n", f);
    fclose(f);
    assert_int_equal(bac_png_read_rgba(path, &w, &h, &back, &err), BAC_EIO);
    assert_non_null(strstr(err.msg, path));
    assert_null(back);
    unlink(path);
    rmdir(dir);
    bac_render_free(r);
}

static void expect_new_fails(int w, int h, const char *shaders, const char *cmap,
                             bac_status want, const char *needle1, const char *needle2)
{
    bac_err err = {{0}};
    bac_renderer *r = NULL;
    bac_status st = bac_render_open(&r, w, h, shaders, cmap, &err);
    if (r || st == BAC_OK) {
        bac_render_free(r);
        print_error("bac_render_open(%d, %d, %s, %s) succeeded\n", w, h, shaders, cmap);
        fail();
    }
    if (st != want) {
        print_error("status %d, want %d (%s)\n", (int)st, (int)want, err.msg);
        fail();
    }
    if (!strstr(err.msg, needle1) || (needle2 && !strstr(err.msg, needle2))) {
        print_error("message '%s' lacks '%s' / '%s'\n", err.msg, needle1, needle2 ? needle2 : "");
        fail();
    }
    /* bac_render_new: the same, as a NULL. */
    assert_null(bac_render_new(w, h, shaders, cmap, &err));
}

static void copy_file(const char *from, const char *to)
{
    FILE *a = fopen(from, "rb"), *b = fopen(to, "wb");
    assert_non_null(a);
    assert_non_null(b);
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, a)) > 0)
        assert_int_equal(fwrite(buf, 1, n, b), n);
    fclose(a);
    fclose(b);
}

static void test_bad_input(void **state)
{
    (void)state;
    expect_new_fails(0, 120, SHADERS, CMAP, BAC_EINPUT, "width", "got 0");
    expect_new_fails(100000, 120, SHADERS, CMAP, BAC_EINPUT, "width", "100000");
    expect_new_fails(160, 0, SHADERS, CMAP, BAC_EINPUT, "height", "got 0");
    expect_new_fails(160, 100000, SHADERS, CMAP, BAC_EINPUT, "height", "100000");
    expect_new_fails(160, 120, "no/such/dir", CMAP, BAC_EINPUT, "no/such/dir/field.vert",
                     "No such file");
    expect_new_fails(160, 120, SHADERS, "no/such.csv", BAC_EINPUT, "no/such.csv", NULL);

    /* A shader that does not compile: the file and the GLSL log are named. */
    char dir[] = "/tmp/bac_shaders_XXXXXX", from[64], to[96];
    assert_non_null(mkdtemp(dir));
    const char *names[] = {"field.vert", "field.frag", "rod.vert", "rod.frag", "line.vert",
                           "line.frag"};
    for (int i = 0; i < 6; i++) {
        snprintf(from, sizeof from, SHADERS "/%s", names[i]);
        snprintf(to, sizeof to, "%s/%s", dir, names[i]);
        copy_file(from, to);
    }
    snprintf(to, sizeof to, "%s/rod.frag", dir);
    FILE *f = fopen(to, "w");
    assert_non_null(f);
    fputs("#version 330 core\nout vec4 o;\nvoid main() { o = undefined_thing; }\n", f);
    fclose(f);
    expect_new_fails(160, 120, dir, CMAP, BAC_EINPUT, "rod.frag", "does not compile");
    /* A colormap with a bad row. */
    snprintf(to, sizeof to, "%s/bad.csv", dir);
    f = fopen(to, "w");
    assert_non_null(f);
    fputs("r,g,b\n0,0,0\n0.5,2,0.5\n", f);
    fclose(f);
    expect_new_fails(160, 120, SHADERS, to, BAC_EINPUT, "line 3", "outside [0, 1]");
    for (int i = 0; i < 6; i++) {
        snprintf(to, sizeof to, "%s/%s", dir, names[i]);
        unlink(to);
    }
    snprintf(to, sizeof to, "%s/bad.csv", dir);
    unlink(to);
    rmdir(dir);

    /* Bad scenes and a bad output path. */
    bac_err err = {{0}};
    bac_renderer *r = bac_render_new(32, 24, SHADERS, CMAP, &err);
    assert_non_null(r);
    small_scene m;
    make_small(&m);
    m.s.x1 = m.s.x0;
    assert_int_equal(bac_render_draw(r, &m.s, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "x0 < x1"));
    make_small(&m);
    m.s.field_nx = 1;
    assert_int_equal(bac_render_draw(r, &m.s, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "field grid"));
    make_small(&m);
    m.rax[0] = m.raz[0] = 0;
    assert_int_equal(bac_render_draw(r, &m.s, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "rod 0 has a zero axis"));
    make_small(&m);
    m.lines[0].width_px = 0;
    assert_int_equal(bac_render_draw(r, &m.s, &err), BAC_EINPUT);
    assert_non_null(strstr(err.msg, "line 0"));
    make_small(&m);
    assert_int_equal(bac_render_draw(r, &m.s, &err), BAC_OK);
    assert_int_equal(bac_render_write_png(r, "/nonexistent/dir/x.png", &err), BAC_EIO);
    assert_non_null(strstr(err.msg, "/nonexistent/dir"));
    bac_render_free(r);
    bac_render_free(NULL);
}

/* A synthetic scene: a colony of 8 rods in a sheared stack, a smooth field
 * (the speed of a point force's far field, capped), streamlines of a
 * rotational flow, a red trajectory, an arrow and the colour bar. */
static void test_sample_scene(void **state)
{
    (void)state;
    enum { W = 640, H = 360, NX = 129, NZ = 73, NR = 8, NS = 6, NP = 200 };
    bac_err err = {{0}};
    bac_renderer *r = bac_render_new(W, H, SHADERS, CMAP, &err);
    if (!r) {
        print_error("%s\n", err.msg);
        fail();
    }
    double x0 = -1.6, x1 = 1.6, z0 = -0.9, z1 = 0.9;
    float *field = malloc(sizeof(float) * NX * NZ);
    assert_non_null(field);
    for (int j = 0; j < NZ; j++)
        for (int i = 0; i < NX; i++) {
            double x = x0 + (x1 - x0) * i / (NX - 1), z = z0 + (z1 - z0) * j / (NZ - 1);
            double rr = sqrt(x * x / 0.8 + z * z / 0.4 + 0.02);
            field[j * NX + i] = (float)(1.0 / (1.0 + 4 * rr * rr) + 0.05 * sin(3 * x) * cos(2 * z));
        }
    double rx[NR], rz[NR], rax[NR], raz[NR];
    double h = 1.0 / NR, L = 8.7 * h;
    for (int n = 0; n < NR; n++) {
        rz[n] = (n - (NR - 1) / 2.0) * h;
        rx[n] = 0.84 * L * 0.5 * sin(2 * M_PI * 0.3 * n);
        rax[n] = 1;
        raz[n] = 0;
    }
    double sx[NS][NP], sz[NS][NP], tx[NP], tz[NP];
    bac_render_line lines[NS + 1];
    for (int k = 0; k < NS; k++) {
        double a = 0.45 + 0.13 * k;
        for (int p = 0; p < NP; p++) {
            double t = 2 * M_PI * p / (NP - 1);
            sx[k][p] = 1.7 * a * cos(t);
            sz[k][p] = a * sin(t);
        }
        lines[k] = (bac_render_line){.n = NP, .x = sx[k], .z = sz[k], .rgb = {1, 1, 1},
                                     .width_px = 1.5f};
    }
    for (int p = 0; p < NP; p++) {
        double t = (double)p / (NP - 1);
        tx[p] = -1.0 + 1.2 * t;
        tz[p] = 0.1 + 0.05 * sin(4 * M_PI * t);
    }
    lines[NS] = (bac_render_line){.n = NP, .x = tx, .z = tz, .rgb = {0.9f, 0.1f, 0.1f},
                                  .over_rods = 1,
                                  .width_px = 3};
    double arrow[4] = {0.0, -0.7, 0.6, 0.0};
    float arrow_rgb[3] = {1, 0.3f, 0.2f};
    bac_render_scene s = {.x0 = x0, .x1 = x1, .z0 = z0, .z1 = z1, .field_nx = NX,
                          .field_nz = NZ, .field = field, .vmin = 0, .vmax = 1,
                          .nrods = NR, .rod_x = rx, .rod_z = rz, .rod_ax = rax, .rod_az = raz,
                          .rod_length = L, .rod_radius = 0.5 * h,
                          .nlines = NS + 1, .lines = lines,
                          .narrows = 1, .arrow_xz = arrow, .arrow_rgb = arrow_rgb,
                          .colorbar = 1, .colorbar_label = "|u|"};
    if (bac_render_draw(r, &s, &err) != BAC_OK) {
        print_error("%s\n", err.msg);
        fail();
    }
    /* The colour bar's top is the high end, its bottom the low end. */
    int bw = W / 40, margin = W / 60, cx = W - margin - bw / 2;
    assert_rgb_near(px_at(r, cx, (int)(0.15 * H) + 3), 0.993248, 0.906157, 0.143936, 10,
                    "colour bar top");
    assert_rgb_near(px_at(r, cx, (int)(0.85 * H) - 3), LOW_R, LOW_G, LOW_B, 10,
                    "colour bar bottom");
    const char *out = getenv("BAC_RENDER_SAMPLE");
    if (out && *out && bac_render_write_png(r, out, &err) != BAC_OK) {
        print_error("%s\n", err.msg);
        fail();
    }
    free(field);
    bac_render_free(r);
}

/* A rod pixel: the lit tan of the rods (BAC_RENDER_ROD_*: R - G 28/255,
 * G - B 51/255 at full light; darker towards the edges), told from
 * everything else drawn: viridis (R < G, or B < 50), white lines over the
 * field's yellow (R - G <= 19 and G > 200 where B > 50), the red path
 * (G - B < 20), the arrows (B < 50 or R < G), the colour bar's top
 * triangle's edge over its yellow (B < 0.45 G; the rods' B/G is 0.74). */
static int rod_pixel(const unsigned char *p)
{
    int r = p[0], g = p[1], b = p[2];
    return r > 100 && b > 50 && g - b > 20 && 100 * b > 45 * g &&
           (r - g > 19 || (r - g > 10 && g < 180));
}

/* Is (col, row) inside one of the frame's text boxes? */
static int under_text(const bac_renderer *r, int col, int row)
{
    const int *b;
    int n = bac_render_text_boxes(r, &b);
    for (int i = 0; i < n; i++, b += 4)
        if (col >= b[0] && col < b[2] && row >= b[1] && row < b[3])
            return 1;
    return 0;
}

/* Frames of the picture at `frames` instants over [0, span): rod pixels
 * on the border (the outermost pixel all round), in the colour bar's
 * column (its ticks, numbers and label to the right edge) or under any
 * box of text into *bad, all rod pixels into *rods. */
static void camera_frames(bac_picture *pic, int W, int H, int frames, double span, long *bad,
                          long *rods)
{
    bac_err err;
    bac_renderer *r = bac_picture_renderer(pic);
    int bar = W - bac_render_colorbar_column(r, BAC_PICTURE_SPEED_LABEL);
    *bad = *rods = 0;
    for (int k = 0; k < frames; k++) {
        if (bac_picture_draw(pic, span * k / frames, NULL, &err) != BAC_OK) {
            print_error("%s\n", err.msg);
            fail();
        }
        const unsigned char *px = bac_picture_pixels(pic);
        for (int row = 0; row < H; row++)
            for (int col = 0; col < W; col++) {
                if (!rod_pixel(px + ((size_t)row * W + col) * 4))
                    continue;
                (*rods)++;
                int b = row == 0 || row == H - 1 || col == 0 || col >= bar ||
                        under_text(r, col, row);
                *bad += b;
            }
    }
}

static void camera_case(const char *what, const char *waveform, double nlambda, int W, int H,
                        int periods)
{
    bac_scene sc;
    bac_scene_defaults(&sc);
    sc.quality = BAC_QUALITY_PREVIEW;
    sc.nlambda = nlambda;
    bac_err err;
    if (waveform) {
        assert_int_equal(bac_scene_set(&sc, bac_param_find("waveform"), waveform, &err), BAC_OK);
        bac_sliding_of(&sc)->amplitude = 0.6;
    }
    bac_picture *pic = bac_picture_new(&sc, W, H, SHADERS, CMAP, &err);
    if (!pic) {
        print_error("%s\n", err.msg);
        fail();
    }
    assert_int_equal(bac_picture_fit(pic, periods, &err), BAC_OK);
    /* the speed scale is not what this checks: a set one skips the
     * period's pass (16 field evaluations) */
    bac_picture_set_color_max(pic, 10.0);
    long bad, rods;
    int frames = 12 * periods;
    camera_frames(pic, W, H, frames, periods, &bad, &rods);
    print_message("camera, %s (%dx%d, %d periods): %ld rod pixels a frame, %ld on the border "
                  "or the bar or under text\n",
                  what, W, H, periods, rods / frames, bad);
    assert_int_equal(bad, 0);
    assert_true(rods / frames > 300); /* the rods are there, drawn */
    /* the control: at half the width the same frames do cross the border */
    bac_picture_set_half_width(pic, 0.5 * bac_picture_half_width(pic));
    camera_frames(pic, W, H, frames, periods, &bad, &rods);
    print_message("  at half the view: %ld rod pixels on the border, the bar or under text\n",
                  bad);
    assert_true(bad > 0);
    bac_picture_free(pic);
}

static void test_camera_keeps_rods_in_view(void **state)
{
    (void)state;
    camera_case("default", NULL, 0.2, 640, 360, 1);
    camera_case("N_lambda 1", NULL, 1.0, 640, 360, 1);
    camera_case("tall frame", NULL, 0.6, 360, 640, 1);
    camera_case("turning, 1:1:0,2:0.3:45", "1:1:0,2:0.3:45", 0.2, 640, 360, 3);
    camera_case("1280 x 720", NULL, 0.2, 1280, 720, 1);
}

/* Text is drawn: the frame's strings and the colour bar's numbers have
 * boxes, inside the frame, with white ink in them; at 640 x 360 the text
 * is 14 px (the least, legible in a movie), at 1280 x 720 18 px. A missing font is an error with
 * words. */
static void test_text(void **state)
{
    (void)state;
    bac_err err = {{0}};
    bac_renderer *r = bac_render_new(640, 360, SHADERS, CMAP, &err);
    assert_non_null(r);
    assert_int_equal(bac_render_text_px(r), BAC_RENDER_MIN_TEXT_PX);
    small_scene m;
    make_small(&m);
    bac_render_text tx[2] = {{.text = "t = 0.300 T", .x = 8, .y = 8},
                             {.text = "right", .x = 632, .y = 352, .align = 2, .valign = 1}};
    m.s.texts = tx;
    m.s.ntexts = 2;
    m.s.colorbar = 1;
    m.s.colorbar_label = "|u|\n(L_c/T)";
    m.s.scalebar = 0.5;
    m.s.scalebar_label = "0.5 L_c";
    assert_int_equal(bac_render_draw(r, &m.s, &err), BAC_OK);
    const int *b;
    int n = bac_render_text_boxes(r, &b);
    /* 5 tick values, 2 label lines, the scale bar's label, 2 strings */
    assert_int_equal(n, 10);
    for (int i = 0; i < n; i++) {
        const int *q = b + 4 * i;
        assert_true(q[0] >= 0 && q[1] >= 0 && q[2] <= 640 && q[3] <= 360);
        assert_true(q[2] - q[0] > 4 && q[3] - q[1] >= BAC_RENDER_MIN_TEXT_PX);
        int white = 0;
        for (int y = q[1]; y < q[3]; y++)
            for (int x = q[0]; x < q[2]; x++)
                white += px_at(r, x, y)[0] > 240 && px_at(r, x, y)[2] > 240;
        assert_true(white > 5);
    }
    /* the first string's box at its anchor */
    assert_true(abs(b[4 * 8] - 5) <= 1 && abs(b[4 * 8 + 1] - 7) <= 1);
    /* the second's right end and bottom at its anchor */
    assert_true(abs(b[4 * 9 + 2] - 635) <= 1 && abs(b[4 * 9 + 3] - 353) <= 1);
    bac_render_free(r);
    r = bac_render_new(1280, 720, SHADERS, CMAP, &err);
    assert_non_null(r);
    assert_int_equal(bac_render_text_px(r), 18);
    bac_render_free(r);
    setenv("BAC_FONT", "/no/such/font.ttf", 1);
    expect_new_fails(160, 120, SHADERS, CMAP, BAC_EINPUT, "font", "/no/such/font.ttf");
    unsetenv("BAC_FONT");
}

/* One speed scale for every frame of a picture: two instants give the
 * same colour bar range (the period's, bac_picture_color_range); a scale
 * set (--color-max) is the one drawn, and a tiny one saturates the field. */
static void test_color_scale_fixed(void **state)
{
    (void)state;
    bac_scene sc;
    bac_scene_defaults(&sc);
    sc.quality = BAC_QUALITY_PREVIEW;
    bac_err err;
    bac_picture *pic = bac_picture_new(&sc, 320, 180, SHADERS, CMAP, &err);
    if (!pic) {
        print_error("%s\n", err.msg);
        fail();
    }
    double period_max;
    assert_int_equal(bac_picture_color_range(pic, &period_max, &err), BAC_OK);
    assert_true(period_max > 0);
    assert_int_equal(bac_picture_draw(pic, 0.1, NULL, &err), BAC_OK);
    double a = bac_picture_last_color_max(pic);
    assert_int_equal(bac_picture_draw(pic, 0.6, NULL, &err), BAC_OK);
    double b = bac_picture_last_color_max(pic);
    print_message("speed scale: %.4f at t = 0.1 and %.4f at t = 0.6 (period's %.4f)\n", a, b,
                  period_max);
    assert_true(a == b && a == period_max);
    bac_picture_set_color_max(pic, 2.5);
    assert_int_equal(bac_picture_draw(pic, 0.3, NULL, &err), BAC_OK);
    assert_true(bac_picture_last_color_max(pic) == 2.5);
    /* a scale far under the flow's speeds: most of the field at the top
     * (yellow) end */
    bac_picture_set_color_max(pic, 1e-4);
    assert_int_equal(bac_picture_draw(pic, 0.3, NULL, &err), BAC_OK);
    const unsigned char *px = bac_picture_pixels(pic);
    long yellow = 0;
    for (long i = 0; i < 320L * 180; i++)
        yellow += px[4 * i] > 200 && px[4 * i + 1] > 200 && px[4 * i + 2] < 100;
    assert_true(yellow > 320L * 180 / 2);
    bac_picture_free(pic);
}

/* A streamline's arrowhead (bac_render_line.head_px): a line along x at
 * row 60 of the 160 x 120 frame, its middle at column 80; the head (12 px
 * long, 9.6 px wide) is wide at its base, behind the middle, and narrow at
 * its tip, ahead of it, the way the line's points run: 3 px off the line
 * it is white 4 px behind the middle and not 4 px ahead; drawn the other
 * way round, the other way. Without head_px, neither. */
static void test_arrowheads(void **state)
{
    (void)state;
    bac_err err = {{0}};
    bac_renderer *r = bac_render_new(160, 120, SHADERS, CMAP, &err);
    assert_non_null(r);
    double x[2] = {-1.5, 1.5}, z[2] = {-0.0125, -0.0125}, xb[2] = {1.5, -1.5};
    bac_render_line l = {.n = 2, .x = x, .z = z, .rgb = {1, 1, 1}, .width_px = 1.2f,
                         .head_px = 12};
    bac_render_scene s = {.x0 = -2, .x1 = 2, .z0 = -1.5, .z1 = 1.5, .nlines = 1, .lines = &l};
    assert_int_equal(bac_render_draw(r, &s, &err), BAC_OK);
    const unsigned char *behind = px_at(r, 76, 57), *ahead = px_at(r, 84, 57);
    print_message("arrowhead: 3 px off the line, %d behind its middle, %d ahead\n", behind[1],
                  ahead[1]);
    assert_true(behind[1] > 200 && ahead[1] < 60);
    l.x = xb; /* right to left */
    assert_int_equal(bac_render_draw(r, &s, &err), BAC_OK);
    assert_true(px_at(r, 84, 57)[1] > 200 && px_at(r, 76, 57)[1] < 60);
    l.head_px = 0;
    assert_int_equal(bac_render_draw(r, &s, &err), BAC_OK);
    assert_true(px_at(r, 84, 57)[1] < 60 && px_at(r, 76, 57)[1] < 60);
    bac_render_free(r);
}

/* Do two of the frame's boxes of text intersect? How many pairs. */
static int overlapping_boxes(const bac_renderer *r)
{
    const int *b;
    int n = bac_render_text_boxes(r, &b), pairs = 0;
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++) {
            const int *p = b + 4 * i, *q = b + 4 * j;
            if (p[0] < q[2] && q[0] < p[2] && p[1] < q[3] && q[1] < p[3]) {
                print_message("  text boxes %d (%d,%d)-(%d,%d) and %d (%d,%d)-(%d,%d) meet\n", i,
                              p[0], p[1], p[2], p[3], j, q[0], q[1], q[2], q[3]);
                pairs++;
            }
        }
    return pairs;
}

/* The colour bar's marks: with colorbar_extend a triangle of the top
 * colour sits on the bar's top (without it, the field there); a key under
 * the bar (bac_render_key) shows its colours, blue at its bottom and red at
 * its top; every box of text (both bars' values and labels, the scale
 * bar's) is apart from every other, at 640 x 360 and at a movie panel's
 * 400 x 450. */
static void test_colorbar_marks(void **state)
{
    (void)state;
    static const int sizes[2][2] = {{640, 360}, {400, 450}};
    for (int k = 0; k < 2; k++) {
        int W = sizes[k][0], H = sizes[k][1];
        bac_err err = {{0}};
        bac_renderer *r = bac_render_new(W, H, SHADERS, CMAP, &err);
        assert_non_null(r);
        small_scene m;
        make_small(&m);
        m.s.colorbar = 1;
        m.s.colorbar_label = BAC_PICTURE_SPEED_LABEL;
        m.s.scalebar = 0.5;
        m.s.scalebar_label = "0.5 L_c";
        double bw = fmax(8, W / 40.0), margin = fmax(6, W / 60.0);
        int cx = (int)(W - margin - 0.5 * bw), above = (int)(0.15 * H) - 3;
        assert_int_equal(bac_render_draw(r, &m.s, &err), BAC_OK);
        unsigned char plain[3];
        memcpy(plain, px_at(r, cx, above), 3);
        assert_int_equal(overlapping_boxes(r), 0);
        m.s.colorbar_extend = 1;
        assert_int_equal(bac_render_draw(r, &m.s, &err), BAC_OK);
        assert_rgb_near(px_at(r, cx, above), 0.993248, 0.906157, 0.143936, 12,
                        "the extend triangle");
        assert_true(abs(plain[0] - px_at(r, cx, above)[0]) > 60);
        assert_int_equal(overlapping_boxes(r), 0);
        static const float rgb[9] = {0.1f, 0.2f, 1.0f, 0.8f, 0.8f, 0.8f, 1.0f, 0.1f, 0.1f};
        bac_render_key key = {.ncolors = 3, .rgb = rgb, .vmin = -35.3, .vmax = 35.3,
                              .label = BAC_PICTURE_FORCE_LABEL};
        m.s.rod_key = &key;
        assert_int_equal(bac_render_draw(r, &m.s, &err), BAC_OK);
        const int *b;
        int n = bac_render_text_boxes(r, &b);
        /* 5 + 2 the bar's, 5 + 3 the key's, the scale bar's */
        assert_int_equal(n, 16);
        assert_int_equal(overlapping_boxes(r), 0);
        /* the key's bottom (blue) and top (red): 4 px inside its ends, found
         * as the last box's rows: the key's lowest value is box 11 */
        int bottom = (int)(0.85 * H) - 4;
        const unsigned char *lo = px_at(r, cx, bottom);
        print_message("key at %dx%d: bottom pixel %d %d %d\n", W, H, lo[0], lo[1], lo[2]);
        assert_true(lo[2] > 200 && lo[0] < 80);
        int top_row = b[4 * 11 + 1] + (b[4 * 11 + 3] - b[4 * 11 + 1]) / 2 + 4;
        const unsigned char *hi = px_at(r, cx, top_row);
        assert_true(hi[0] > 200 && hi[2] < 80);
        /* every box inside the frame */
        for (int i = 0; i < n; i++)
            assert_true(b[4 * i] >= 0 && b[4 * i + 1] >= 0 && b[4 * i + 2] <= W &&
                        b[4 * i + 3] <= H);
        bac_render_free(r);
    }
}

/* The anchored colony of docs/model.md's pictures (waveform 1:1:0,2:0.3:0,
 * alpha 0.6), at preview quality. */
static bac_scene anchored_scene(void)
{
    bac_scene sc;
    bac_scene_defaults(&sc);
    sc.quality = BAC_QUALITY_PREVIEW;
    sc.wall = 1;
    bac_sliding_of(&sc)->amplitude = 0.6;
    bac_err err;
    assert_int_equal(bac_scene_set(&sc, bac_param_find("waveform"), "1:1:0,2:0.3:0", &err),
                     BAC_OK);
    return sc;
}

/* The wall line's lowest row: the last row most of whose pixels are its
 * grey (0.72); -1 if none. */
static int wall_row(const unsigned char *px, int W, int H)
{
    int last = -1;
    for (int row = 0; row < H; row++) {
        int n = 0;
        for (int col = 0; col < W; col++) {
            const unsigned char *p = px + ((size_t)row * W + col) * 4;
            n += abs(p[0] - 184) <= 12 && abs(p[1] - 184) <= 12 && abs(p[2] - 184) <= 12;
        }
        if (n > 0.8 * W)
            last = row;
    }
    return last;
}

/* Pixels below the wall line (a row under its lowest, for its soft edge)
 * that are not the wall's (neutral grey, R = G = B to 3, at most 200: its
 * strip, hatching, line; white streamlines and the field's colours are
 * not), outside the scale bar's corner (its white bar and label, as wide
 * as a fifth of the frame) and the text's boxes. */
static long below_wall(const bac_renderer *r, const unsigned char *px, int W, int H)
{
    int wr = wall_row(px, W, H), sbw, sbh;
    if (wr < 0)
        return -1;
    bac_render_scalebar_box((bac_renderer *)r, "2 L_c", &sbw, &sbh);
    double corner = fmax(6, W / 60.0) + 0.2 * W + 4;
    long bad = 0;
    for (int row = wr + 2; row < H; row++)
        for (int col = 0; col < W; col++) {
            const unsigned char *p = px + ((size_t)row * W + col) * 4;
            if ((col < corner && row >= H - sbh) || under_text(r, col, row))
                continue;
            bad += !(abs(p[0] - p[1]) <= 3 && abs(p[1] - p[2]) <= 3 && p[0] <= 200);
        }
    return bad;
}

/* Frames of an anchored picture at `frames` instants of the period: the
 * columns its rod pixels span (*lo..*hi), rod pixels on the border, in the
 * colour bar's column or under text, pairs of text boxes that meet (*bad),
 * pixels below the wall not the wall's (*below); the rod pixels of all
 * the frames into swept (W * H, may be NULL): 2 those of t = 0, 1 the
 * others'. */
static void wall_frames(bac_picture *pic, int W, int H, int frames, int *lo, int *hi,
                        long *bad, long *below, unsigned char *swept)
{
    bac_err err;
    bac_renderer *r = bac_picture_renderer(pic);
    int bar = W - bac_render_colorbar_column(r, BAC_PICTURE_SPEED_LABEL);
    *lo = W;
    *hi = -1;
    *bad = *below = 0;
    for (int k = 0; k < frames; k++) {
        assert_int_equal(bac_picture_draw(pic, (double)k / frames, NULL, &err), BAC_OK);
        const unsigned char *px = bac_picture_pixels(pic);
        for (int row = 0; row < H; row++)
            for (int col = 0; col < W; col++) {
                if (!rod_pixel(px + ((size_t)row * W + col) * 4))
                    continue;
                *lo = col < *lo ? col : *lo;
                *hi = col > *hi ? col : *hi;
                *bad += row == 0 || row == H - 1 || col == 0 || col >= bar ||
                        under_text(r, col, row);
                if (swept && swept[(size_t)row * W + col] != 2)
                    swept[(size_t)row * W + col] = k == 0 ? 2 : 1;
            }
        *bad += overlapping_boxes(r);
        long b = below_wall(r, px, W, H);
        assert_true(b >= 0); /* the wall line is found */
        *below += b;
    }
}

/* The anchored colony's pictures (issue 20 section 3), 1280 x 720:
 * - by default (--view colony) the rods' pixels over the period span at
 *   least half the frame's width, none on the border, in the colour bar's
 *   column or under text; --view flow shows more fluid (a narrower span);
 * - nothing of the flow below the wall: every pixel below the wall line is
 *   the wall's grey, in the frames and in the mean flow;
 * - the mean flow's mask: every pixel a rod took in 24 frames of the
 *   period is, in the mean flow's picture, the mask's grey or a rod (at
 *   t = 0), and the mask is not much more than that (under 2x the pixels:
 *   it is drawn a node spacing wider than the rods' stadiums). */
static void test_wall_pictures(void **state)
{
    (void)state;
    enum { W = 1280, H = 720 };
    bac_scene sc = anchored_scene();
    bac_err err;
    bac_picture *pic = bac_picture_new(&sc, W, H, SHADERS, CMAP, &err);
    if (!pic) {
        print_error("%s\n", err.msg);
        fail();
    }
    bac_picture_set_color_max(pic, 30.0); /* skip the period's pass */
    unsigned char *swept = calloc((size_t)W * H, 1);
    assert_non_null(swept);
    int lo, hi;
    long bad, below;
    wall_frames(pic, W, H, 24, &lo, &hi, &bad, &below, swept);
    print_message("anchored, --view colony: rods span columns %d..%d of %d (%.0f%%), %ld on the "
                  "border, bar or under text or boxes meeting, %ld pixels below the wall not "
                  "the wall's\n", lo, hi, W, 100.0 * (hi - lo + 1) / W, bad, below);
    assert_true(hi - lo + 1 >= W / 2);
    assert_int_equal(bad, 0);
    assert_int_equal(below, 0);
    bac_picture_set_view(pic, BAC_PICTURE_VIEW_FLOW);
    assert_int_equal(bac_picture_fit(pic, 1.0, &err), BAC_OK);
    int flo, fhi;
    wall_frames(pic, W, H, 6, &flo, &fhi, &bad, &below, NULL);
    print_message("anchored, --view flow: rods span columns %d..%d (%.0f%%), %ld bad, %ld below "
                  "the wall\n", flo, fhi, 100.0 * (fhi - flo + 1) / W, bad, below);
    assert_true(fhi - flo < hi - lo);
    assert_int_equal(bad, 0);
    assert_int_equal(below, 0);
    /* the mean flow, in the default view */
    bac_picture_set_view(pic, BAC_PICTURE_VIEW_COLONY);
    assert_int_equal(bac_picture_fit(pic, 1.0, &err), BAC_OK);
    bac_picture_set_color_max(pic, 0.0);
    assert_int_equal(bac_picture_mean_flow(pic, &err), BAC_OK);
    const unsigned char *px = bac_picture_pixels(pic);
    bac_renderer *r = bac_picture_renderer(pic);
    long uncovered = 0, nswept = 0, nmask = 0;
    for (size_t q = 0; q < (size_t)W * H; q++) {
        const unsigned char *p = px + 4 * q;
        int grey = abs(p[0] - 153) <= 6 && abs(p[1] - 153) <= 6 && abs(p[2] - 153) <= 6;
        nmask += grey;
        if (!swept[q])
            continue;
        nswept++;
        /* the rods of t = 0 are drawn over the mask: their soft, shaded
         * edges and caps (2 px) are neither */
        int col = (int)(q % W), row = (int)(q / W), near0 = 0;
        for (int dy = -2; dy <= 2 && !near0; dy++)
            for (int dx = -2; dx <= 2 && !near0; dx++) {
                int c = col + dx, w = row + dy;
                near0 = c >= 0 && c < W && w >= 0 && w < H && swept[(size_t)w * W + c] == 2;
            }
        if (near0)
            continue;
        if (!grey && !rod_pixel(p) && uncovered < 12)
            print_message("  not masked (%d, %d): %d %d %d\n", col, row, p[0], p[1], p[2]);
        uncovered += !grey && !rod_pixel(p);
    }
    below = below_wall(r, px, W, H);
    print_message("mean flow: %ld pixels swept by the rods, %ld of them not masked; %ld mask "
                  "pixels; %ld below the wall not the wall's; boxes meeting %d\n", nswept,
                  uncovered, nmask, below, overlapping_boxes(r));
    assert_true(nswept > 1000);
    assert_int_equal(uncovered, 0);
    assert_true(nmask < 2 * nswept);
    assert_int_equal(below, 0);
    assert_int_equal(overlapping_boxes(r), 0);
    free(swept);
    bac_picture_free(pic);
}

/* A longer caption never changes the view (issue 20 section 4): the
 * default colony with --color-by force (its key a second colour bar) and
 * a panel's label has the same half width (so zoom and scale bar) as
 * without, at 1280 x 720, 960 x 540 and a 1600 x 450 movie's 400 x 450
 * panel; the frames' text boxes are apart from each other, the key's
 * included. */
static void test_caption_keeps_view(void **state)
{
    (void)state;
    static const int sizes[3][2] = {{1280, 720}, {960, 540}, {400, 450}};
    for (int k = 0; k < 3; k++) {
        int W = sizes[k][0], H = sizes[k][1];
        bac_scene sc;
        bac_scene_defaults(&sc);
        sc.quality = BAC_QUALITY_PREVIEW;
        sc.nlambda = 1.0;
        bac_err err;
        bac_picture *a = bac_picture_new(&sc, W, H, SHADERS, CMAP, &err);
        bac_picture *b = bac_picture_new(&sc, W, H, SHADERS, CMAP, &err);
        assert_non_null(a);
        assert_non_null(b);
        bac_picture_set_color_by_force(b, 1);
        bac_picture_set_label(b, "(d) N_lambda = 1");
        assert_int_equal(bac_picture_fit(a, 1.0, &err), BAC_OK);
        assert_int_equal(bac_picture_fit(b, 1.0, &err), BAC_OK);
        double ha = bac_picture_half_width(a), hb = bac_picture_half_width(b);
        bac_picture_set_color_max(b, 6.0);
        assert_int_equal(bac_picture_draw(b, 0.3, NULL, &err), BAC_OK);
        bac_renderer *r = bac_picture_renderer(b);
        const int *box;
        int n = bac_render_text_boxes(r, &box), meet = overlapping_boxes(r);
        print_message("%dx%d: half width %.6f L_c plain, %.6f with the force key and a label; "
                      "%d text boxes, %d pairs meeting\n", W, H, ha, hb, n, meet);
        assert_true(ha == hb);
        assert_true(n >= 17); /* time, parameters, 5 + 2 and 5 + 3 the bars' */
        assert_int_equal(meet, 0);
        bac_picture_free(a);
        bac_picture_free(b);
    }
}

/* The chronophotograph's rod pixels and text boxes: covered pixels shared
 * by two snapshots into *shared, under a box of text into *under; the
 * pairs of boxes that meet into *meet; every snapshot's own pixels at
 * least `least`. */
static void chrono_case(const char *what, double nlambda, int W, int H)
{
    bac_scene sc;
    bac_scene_defaults(&sc);
    sc.quality = BAC_QUALITY_PREVIEW;
    sc.nlambda = nlambda;
    bac_err err;
    bac_picture *pic = bac_picture_new(&sc, W, H, SHADERS, CMAP, &err);
    if (!pic) {
        print_error("%s\n", err.msg);
        fail();
    }
    unsigned char *owner = malloc((size_t)W * H);
    assert_non_null(owner);
    if (bac_picture_chrono_owners(pic, 8, 0, owner, &err) != BAC_OK) {
        print_error("%s\n", err.msg);
        fail();
    }
    const int M = 12;
    long own[13] = {0}, shared = 0, under = 0, edge = 0;
    bac_renderer *r = bac_picture_renderer(pic);
    int bar = W - bac_render_colorbar_column(r, "t/T");
    for (int row = 0; row < H; row++)
        for (int col = 0; col < W; col++) {
            unsigned char o = owner[(size_t)row * W + col];
            if (!o)
                continue;
            shared += o == 255;
            if (o <= M)
                own[o]++;
            under += under_text(r, col, row);
            edge += row == 0 || row == H - 1 || col == 0 || col >= bar;
        }
    const int *b;
    int n = bac_render_text_boxes(r, &b), meet = 0, outside = 0;
    for (int i = 0; i < n; i++) {
        const int *p = b + 4 * i;
        outside += p[0] < 0 || p[1] < 0 || p[2] > W || p[3] > H;
        for (int k = i + 1; k < n; k++) {
            const int *q = b + 4 * k;
            int m2 = p[0] < q[2] && q[0] < p[2] && p[1] < q[3] && q[1] < p[3];
            if (m2)
                print_message("  boxes %d (%d %d %d %d) and %d (%d %d %d %d) meet\n", i, p[0],
                              p[1], p[2], p[3], k, q[0], q[1], q[2], q[3]);
            meet += m2;
        }
    }
    long least = own[1];
    for (int j = 1; j <= M; j++)
        least = own[j] < least ? own[j] : least;
    print_message("chronophotograph, %s (%dx%d): %d text boxes, %d pairs meeting, %d outside; "
                  "rod pixels: %ld shared by two snapshots, %ld under text, %ld on the border "
                  "or the bar; the least a snapshot has %ld\n",
                  what, W, H, n, meet, outside, shared, under, edge, least);
    /* the band's lines: the topmost box and those below it at its left,
     * a line (and the 2 px boxes take beyond it) apart */
    int first = 0, lw, lh, band = 0;
    for (int i = 1; i < n; i++)
        first = b[4 * i + 1] < b[4 * first + 1] ? i : first;
    bac_render_text_size(r, 0, "Ag", &lw, &lh);
    /* the band's lines: boxes at the first's left, each a line pitch below
     * the one before (more than half the renderer's default line, at most
     * three: the picture's text is larger at larger frames) */
    int band_end = b[4 * first + 1];
    band = 1;
    for (int again = 1; again;) {
        again = 0;
        for (int i = 0; i < n; i++)
            if (b[4 * i] == b[4 * first] && b[4 * i + 1] > band_end + lh / 2 &&
                b[4 * i + 1] <= band_end + 3 * lh) {
                band++;
                band_end = b[4 * i + 1];
                again = 1;
            }
    }
    /* the colour bar's 5 values and label, the scale bar's label, the
     * band's lines and the 12 snapshots' labels */
    /* each label (not the band, the colour bar's or the scale bar's text)
     * sits by a snapshot: within two lines of a rod pixel */
    int sbw, sbh, far = 0;
    bac_render_scalebar_box(r, "2 L_c", &sbw, &sbh);
    for (int i = 0; i < n; i++) {
        const int *p = b + 4 * i;
        if ((p[0] == b[4 * first] && p[1] <= band_end) ||
            p[2] > bar || p[1] >= H - sbh)
            continue;
        int reach = 2 * lh, near = 0;
        for (int row = p[1] - reach; row < p[3] + reach && !near; row++)
            for (int col = p[0] - reach; col < p[2] + reach && !near; col++)
                near = row >= 0 && col >= 0 && row < H && col < W &&
                       owner[(size_t)row * W + col] != 0;
        far += !near;
    }
    print_message("  %d lines in the band, %d labels, %d of them farther than two lines from "
                  "any rod\n", band, n - 7 - band, far);
    assert_int_equal(far, 0);
    assert_true(band >= 4);
    assert_int_equal(n, 5 + 1 + 1 + band + M);
    assert_int_equal(meet, 0);
    assert_int_equal(outside, 0);
    assert_int_equal(shared, 0);
    assert_int_equal(under, 0);
    assert_int_equal(edge, 0);
    assert_true(least > 100);
    /* the control: at their lab-frame places they cross */
    assert_int_equal(bac_picture_chrono_owners(pic, 8, 1, owner, &err), BAC_OK);
    shared = 0;
    for (size_t i = 0; i < (size_t)W * H; i++)
        shared += owner[i] == 255;
    print_message("  at the lab-frame places: %ld rod pixels shared\n", shared);
    assert_true(shared > 200);
    free(owner);
    bac_picture_free(pic);
}

/* The scale bar's length in pixels: the longest run of white pixels in
 * the rows of the lower left corner where the renderer draws it. */
static int scalebar_px(const bac_picture *pic, int W, int H)
{
    const unsigned char *px = bac_picture_pixels(pic);
    int best = 0;
    for (int row = H - 30; row < H; row++) {
        int run = 0;
        for (int col = 0; col < W / 2; col++) {
            const unsigned char *q = px + ((size_t)row * W + col) * 4;
            run = q[0] > 240 && q[1] > 240 && q[2] > 240 ? run + 1 : 0;
            best = run > best ? run : best;
        }
    }
    return best;
}

/* x is 1, 2 or 5 times a power of ten, to tol relative. */
static int one_two_five(double x, double tol)
{
    double p = pow(10.0, floor(log10(x) + 1e-9)), m = x / p;
    return fabs(m - 1) < tol || fabs(m - 2) < 2 * tol || fabs(m - 5) < 5 * tol ||
           fabs(m - 10) < 10 * tol;
}

static void test_units_scale_bar(void **state)
{
    (void)state;
    enum { W = 1280, H = 720 };
    bac_scene sc;
    bac_scene_defaults(&sc);
    sc.quality = BAC_QUALITY_PREVIEW;
    bac_err err;
    bac_picture *pic = bac_picture_new(&sc, W, H, SHADERS, CMAP, &err);
    assert_non_null(pic);
    bac_picture_set_color_max(pic, 10.0);
    double lc = sc.nrods * 6e-6; /* h = 6 um */
    double um_per_px = 2.0 * bac_picture_half_width(pic) / W * lc * 1e6;
    assert_int_equal(bac_picture_draw(pic, 0.3, NULL, &err), BAC_OK);
    int plain = scalebar_px(pic, W, H);
    bac_picture_set_units(pic, lc);
    assert_int_equal(bac_picture_draw(pic, 0.3, NULL, &err), BAC_OK);
    int si = scalebar_px(pic, W, H);
    double um = si * um_per_px, in_lc = plain * um_per_px / (lc * 1e6);
    print_message("scale bar: %d px = %.4g L_c without units, %d px = %.4g um with h = 6 um "
                  "(L_c = %.0f um, %.4f um a pixel)\n",
                  plain, in_lc, si, um, lc * 1e6, um_per_px);
    /* to a pixel and a half of some 160 (measured: 0.2%) */
    assert_true(one_two_five(um, 0.01));
    assert_true(one_two_five(in_lc, 0.01));
    assert_true(abs(si - plain) >= 4);
    bac_picture_free(pic);
}

/* The fraction of a frame's pixels within 12/255 of the colour map's low
 * end. */
static double low_end_fraction(const bac_picture *pic, int W, int H)
{
    const unsigned char *px = bac_picture_pixels(pic);
    long n = 0;
    for (long i = 0; i < (long)W * H; i++)
        n += fabs(px[4 * i] - LOW_R * 255) < 12 && fabs(px[4 * i + 1] - LOW_G * 255) < 12 &&
             fabs(px[4 * i + 2] - LOW_B * 255) < 12;
    return (double)n / ((double)W * H);
}

static void test_log_color_scale(void **state)
{
    (void)state;
    enum { W = 320, H = 180 };
    bac_scene sc;
    bac_scene_defaults(&sc);
    sc.quality = BAC_QUALITY_PREVIEW;
    bac_err err;
    bac_picture *pic = bac_picture_new(&sc, W, H, SHADERS, CMAP, &err);
    assert_non_null(pic);
    double top;
    assert_int_equal(bac_picture_color_range(pic, &top, &err), BAC_OK);
    assert_int_equal(bac_picture_draw(pic, 0.3, NULL, &err), BAC_OK);
    double lin_low = low_end_fraction(pic, W, H);
    assert_true(bac_picture_last_color_min(pic) == 0.0);
    bac_picture_set_color_log(pic, 1);
    assert_int_equal(bac_picture_draw(pic, 0.3, NULL, &err), BAC_OK);
    double log_low = low_end_fraction(pic, W, H);
    double lo = bac_picture_last_color_min(pic), hi = bac_picture_last_color_max(pic);
    double peak = top / 0.6;
    print_message("log scale: %g .. %g L_c/T (the period's peak %.4g); pixels at the low end: "
                  "%.1f%% linear, %.1f%% log\n",
                  lo, hi, peak, 100 * lin_low, 100 * log_low);
    ASSERT_REL(hi / lo, 1e4, 1e-12);
    ASSERT_ABS(log10(hi), round(log10(hi)), 1e-12);
    assert_true(hi >= peak && hi < 10 * peak);
    assert_true(lin_low > 0.3);
    assert_true(log_low < 0.5 * lin_low);
    bac_picture_free(pic);
}

static void test_chronophotograph(void **state)
{
    (void)state;
    chrono_case("default", 0.2, 1280, 720);
    chrono_case("N_lambda 0.6", 0.6, 1200, 900);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_small_frame),
        cmocka_unit_test(test_png_roundtrip),
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_sample_scene),
        cmocka_unit_test(test_camera_keeps_rods_in_view),
        cmocka_unit_test(test_text),
        cmocka_unit_test(test_color_scale_fixed),
        cmocka_unit_test(test_arrowheads),
        cmocka_unit_test(test_colorbar_marks),
        cmocka_unit_test(test_wall_pictures),
        cmocka_unit_test(test_caption_keeps_view),
        cmocka_unit_test(test_chronophotograph),
        cmocka_unit_test(test_units_scale_bar),
        cmocka_unit_test(test_log_color_scale),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
