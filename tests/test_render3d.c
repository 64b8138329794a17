/*
 * test_render3d.c: the renderer's 3D view (src/render/render3d.h), the
 * pictures of an evolving scene (src/render/evolve_picture.h) and
 * `bacillaria evolve`'s drawing flags (issue 23 item 6; src/cli/evolve_draw.c).
 *
 * - the camera: points project where the pinhole and the orthographic
 *   formulas say (to 1e-12 px), and a fit puts the points' box on the
 *   rectangle asked, centred, in the tighter direction (to 1e-9 px);
 * - spheres: a sphere's pixels lie where its centre projects, lit (the
 *   colour at the centre is the Lambert factor of the light times its
 *   colour, 0.84, within 4/255), as wide as 2 r f (orthographic) and 2 r
 *   f / d (perspective) within 2 px; the nearer of two overlapping spheres
 *   covers the other whichever is drawn first (the depth written);
 * - the wall: a point of the plate off the grid lines is the wall's grey
 *   (within 4/255), a point on a grid line is darker by at least 40/255,
 *   the slab's front face is the darker side grey, and a point beyond the
 *   plate is the background (within 2/255);
 * - a path's pixel at the projection of its midpoint is the path's colour;
 *   a tracer dot is drawn at its projection, and not where a sphere in
 *   front hides it; the slice's colour at a node is the colormap's there,
 *   at the slice's opacity over the background (within 6/255);
 * - the pictures of the engine's frames (bac_evolve_run's callback, a 4
 *   rod colony above the wall and a 6 rod colony in free space, the three
 *   views at 640 x 360): an end blob is drawn in the body's colour at its
 *   projection, the plate's grey (or the slab's in the side view) where
 *   the plate projects, the tracer white at its place, the path's colour
 *   at the start centre in the last frame (the colony swam away from it),
 *   no two boxes of text meet and every one is inside the frame;
 * - the command: --frames writes one PNG per output row, of --size;
 *   --movie a whole MP4 (mp4_check) of as many frames (ffprobe, if there);
 *   --vtk an evolve.pvd listing every blobs_*.vtp, each holding every
 *   blob (the summary's count); bad values and outputs exit 2 with one
 *   line naming them (--size 10x10, --view diagonal, --fps 0, a movie not
 *   .mp4, an unwritable --frames folder, ffmpeg not on PATH, --fps
 *   without --movie), and nothing is loaded or written for them.
 *
 * Before this code none of it could be built (no render3d.h, no
 * evolve_picture.h) and `evolve --frames` was refused as an unknown flag
 * (exit 2). While it was written, the pictures' test failed on a camera
 * fitted to the start's blobs alone (a colony's staircase unfolds within
 * the period: its end blobs went below the grid plane), and on the axes'
 * numbers meeting each other and the titles. Run from the project root.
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
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "evolve/evolve.h"
#include "io/mp4_check.h"
#include "io/png.h"
#include "render/evolve_picture.h"
#include "render/render.h"
#include "render/render3d.h"

#define SHADERS "shaders"
#define CMAP "assets/colormap_viridis.csv"

/* ---- pixels ---- */

/* The pixel under (x, y), pixels from the lower left corner. */
static const unsigned char *pixel_at(const unsigned char *px, int W, int H, double x, double y)
{
    int c = (int)floor(x), r = H - 1 - (int)floor(y);
    assert_true(c >= 0 && c < W && r >= 0 && r < H);
    return px + ((size_t)r * W + c) * 4;
}

static void expect_rgb(const unsigned char *p, double r, double g, double b, double tol,
                       const char *what)
{
    double d = fmax(fabs(p[0] - 255 * r), fmax(fabs(p[1] - 255 * g), fabs(p[2] - 255 * b)));
    if (d > tol) {
        print_error("%s: got (%d, %d, %d), want (%.0f, %.0f, %.0f) within %g\n", what, p[0], p[1],
                    p[2], 255 * r, 255 * g, 255 * b, tol);
        fail();
    }
}

static const float bg[3] = {0.1f, 0.1f, 0.1f};

static bac_renderer *new_renderer(int W, int H)
{
    bac_err err;
    bac_renderer *r = bac_render_new(W, H, SHADERS, CMAP, &err);
    if (!r)
        print_error("%s\n", err.msg);
    assert_non_null(r);
    return r;
}

/* A scene with the background and the camera, nothing else. */
static bac_render_scene3d empty_scene(const bac_camera3d *c)
{
    bac_render_scene3d s;
    memset(&s, 0, sizeof s);
    s.cam = *c;
    memcpy(s.background, bg, sizeof bg);
    return s;
}

/* ---- the camera ---- */

static void test_camera(void **state)
{
    (void)state;
    bac_camera3d c;
    const double t[3] = {1, 2, 0}, down[3] = {0, 0, -1}, north[3] = {0, 1, 0};
    bac_camera3d_look(&c, t, down, north, 10, 0);
    c.f = 50;
    c.cx = 160;
    c.cy = 120;
    double px[2], d;
    const double p1[3] = {1, 2, 0}, p2[3] = {2, 2, 0}, p3[3] = {1, 3, 5};
    assert_true(bac_camera3d_project(&c, p1, px, &d));
    ASSERT_ABS(px[0], 160, 1e-12);
    ASSERT_ABS(px[1], 120, 1e-12);
    ASSERT_ABS(d, 10, 1e-12);
    bac_camera3d_project(&c, p2, px, NULL);
    ASSERT_ABS(px[0], 210, 1e-12);
    bac_camera3d_project(&c, p3, px, &d);
    ASSERT_ABS(px[1], 170, 1e-12);
    ASSERT_ABS(d, 5, 1e-12);
    /* perspective: the eye at (0, -5, 0) looking along +y */
    const double o[3] = {0, 0, 0}, along[3] = {0, 1, 0}, zup[3] = {0, 0, 1};
    bac_camera3d_look(&c, o, along, zup, 5, 1);
    c.f = 100;
    c.cx = c.cy = 0;
    const double q1[3] = {1, 0, 0}, q2[3] = {0, 5, 2}, behind[3] = {0, -6, 0};
    bac_camera3d_project(&c, q1, px, NULL);
    ASSERT_ABS(px[0], 20, 1e-12);
    bac_camera3d_project(&c, q2, px, &d);
    ASSERT_ABS(px[1], 20, 1e-12);
    ASSERT_ABS(d, 10, 1e-12);
    assert_false(bac_camera3d_project(&c, behind, px, NULL));
    /* a fit: the box of the points' projections on the rectangle */
    const double pts[12] = {-1, 0, -1, 2, 1, 0.5, 0, 3, 1, 1, -1, 2};
    bac_camera3d_fit(&c, 4, pts, 10, 20, 310, 220);
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (int i = 0; i < 4; i++) {
        bac_camera3d_project(&c, pts + 3 * i, px, NULL);
        x0 = fmin(x0, px[0]), x1 = fmax(x1, px[0]), y0 = fmin(y0, px[1]), y1 = fmax(y1, px[1]);
    }
    ASSERT_ABS(0.5 * (x0 + x1), 160, 1e-9);
    ASSERT_ABS(0.5 * (y0 + y1), 120, 1e-9);
    assert_true(fabs(x1 - x0 - 300) < 1e-9 || fabs(y1 - y0 - 200) < 1e-9);
    assert_true(x1 - x0 <= 300 + 1e-9 && y1 - y0 <= 200 + 1e-9);
}

/* ---- spheres ---- */

/* The width of the run of non-background pixels through row y. */
static int run_width(const unsigned char *px, int W, int H, double y)
{
    int n = 0;
    for (int x = 0; x < W; x++) {
        const unsigned char *p = pixel_at(px, W, H, x + 0.5, y);
        n += abs(p[0] - (int)lround(255 * bg[0])) > 3 || abs(p[2] - (int)lround(255 * bg[2])) > 3;
    }
    return n;
}

/* The lit colour (shaders/sphere.frag: ambient 0.35 + diffuse 0.7 n.l +
 * specular 0.22 (n.h)^60, the light l along (-0.4, 0.6, 0.7) in view
 * space) of a sphere seen orthographically at the pixel (x, y), its centre
 * projected at (cx, cy), rpx pixels in radius: the normal from the pixel's
 * centre. */
static void expect_lit(const unsigned char *px, int W, int H, double x, double y, double cx,
                       double cy, double rpx, const float rgb[3], const char *what)
{
    double l[3] = {-0.4, 0.6, 0.7}, ll = sqrt(0.16 + 0.36 + 0.49);
    double nx = (floor(x) + 0.5 - cx) / rpx, ny = (floor(y) + 0.5 - cy) / rpx;
    double n[3] = {nx, ny, sqrt(fmax(0, 1 - nx * nx - ny * ny))};
    double hv[3] = {l[0] / ll, l[1] / ll, l[2] / ll + 1}, hl = sqrt(hv[0] * hv[0] +
                                                                    hv[1] * hv[1] + hv[2] * hv[2]);
    double diff = fmax(0, (n[0] * l[0] + n[1] * l[1] + n[2] * l[2]) / ll);
    double spec = 0.22 * pow(fmax(0, (n[0] * hv[0] + n[1] * hv[1] + n[2] * hv[2]) / hl), 60);
    double f = 0.35 + 0.7 * diff;
    expect_rgb(pixel_at(px, W, H, x, y), fmin(1, rgb[0] * f + spec), fmin(1, rgb[1] * f + spec),
               fmin(1, rgb[2] * f + spec), 4, what);
}

static void test_spheres(void **state)
{
    (void)state;
    const int W = 320, H = 240;
    bac_renderer *r = new_renderer(W, H);
    bac_err err;
    bac_view3d *v = bac_view3d_new(r, SHADERS, &err);
    assert_non_null(v);
    bac_camera3d c;
    const double o[3] = {0, 0, 0}, down[3] = {0, 0, -1}, north[3] = {0, 1, 0};
    /* a blob of radius 1/32 (of 1/16 L_c) 140 from the orthographic eye,
     * as in a picture (20 stage sizes away), 40 px in radius */
    const double rho = 1.0 / 32, t0[3] = {0.3137, -0.2718, 0.1};
    bac_camera3d_look(&c, t0, down, north, 140.123, 0);
    c.f = 40 / rho, c.cx = 160, c.cy = 120, c.znear = 130, c.zfar = 150;
    /* red at t0, blue nearer the viewer (z + rho) and to the right */
    double xyz[6] = {t0[0], t0[1], t0[2], t0[0] + rho, t0[1], t0[2] + rho};
    float rgb[6] = {0.8f, 0.2f, 0.2f, 0.2f, 0.2f, 0.8f};
    bac_render_scene3d s = empty_scene(&c);
    s.nspheres = 2, s.sphere_xyz = xyz, s.radius = rho, s.sphere_rgb = rgb;
    assert_int_equal(bac_view3d_draw(v, &s, &err), BAC_OK);
    const unsigned char *px = bac_render_pixels(r);
    expect_lit(px, W, H, 160 - 25, 120, 160, 120, 40, rgb, "the red sphere, left of the overlap");
    expect_lit(px, W, H, 160 + 40, 120.5, 200, 120, 40, rgb + 3, "the blue sphere's centre");
    expect_lit(px, W, H, 160 - 10, 135, 160, 120, 40, rgb, "the red sphere, up left");
    expect_rgb(pixel_at(px, W, H, 160 + 22, 120.5), 0.2, 0.2, 0.8, 60, "the overlap: blue");
    assert_true(abs(run_width(px, W, H, 120.5) - 120) <= 2); /* 2 r f + r f: 40 + 80 */
    /* drawn the other way round: the same pixels (the depth decides) */
    double xyz2[6] = {xyz[3], xyz[4], xyz[5], xyz[0], xyz[1], xyz[2]};
    float rgb2[6] = {0.2f, 0.2f, 0.8f, 0.8f, 0.2f, 0.2f};
    s.sphere_xyz = xyz2, s.sphere_rgb = rgb2;
    assert_int_equal(bac_view3d_draw(v, &s, &err), BAC_OK);
    expect_rgb(pixel_at(px, W, H, 160 + 22, 120.5), 0.2, 0.2, 0.8, 60, "the overlap: blue");
    /* perspective: the eye 10 away along -y, a sphere of 0.5 at (1, 0, 0.5) */
    const double along[3] = {0, 1, 0}, zup[3] = {0, 0, 1};
    bac_camera3d_look(&c, o, along, zup, 10, 1);
    c.f = 200, c.cx = 160, c.cy = 120, c.znear = 1, c.zfar = 100;
    double one[3] = {1, 0, 0.5}, pp[2];
    s = empty_scene(&c);
    s.nspheres = 1, s.sphere_xyz = one, s.radius = 0.5;
    assert_int_equal(bac_view3d_draw(v, &s, &err), BAC_OK);
    assert_true(bac_camera3d_project(&c, one, pp, NULL));
    ASSERT_ABS(pp[0], 180, 1e-9);
    const unsigned char *q = pixel_at(px, W, H, pp[0], pp[1]);
    assert_true(q[0] > 150 && q[0] > q[2] + 40); /* the rods' tan, lit */
    assert_true(abs(run_width(px, W, H, pp[1]) - 20) <= 2);
    bac_view3d_free(v);
    bac_render_free(r);
}

/* ---- the wall, paths, points, the slice ---- */

/* An oblique perspective camera fitted to the plate [-2, 2]^2, z in -0.2 .. 1. */
static bac_camera3d oblique(int W, int H)
{
    bac_camera3d c;
    const double o[3] = {0, 0, 0.3}, dir[3] = {0.45, 1.0, -0.62}, zup[3] = {0, 0, 1};
    bac_camera3d_look(&c, o, dir, zup, 12, 1);
    double pts[24];
    for (int k = 0; k < 8; k++) {
        pts[3 * k] = (k & 1) ? 2 : -2;
        pts[3 * k + 1] = (k & 2) ? 2 : -2;
        pts[3 * k + 2] = (k & 4) ? 1 : -0.2;
    }
    bac_camera3d_fit(&c, 8, pts, 20, 20, W - 20, H - 20);
    return c;
}

static void test_wall(void **state)
{
    (void)state;
    const int W = 400, H = 300;
    bac_renderer *r = new_renderer(W, H);
    bac_err err;
    bac_view3d *v = bac_view3d_new(r, SHADERS, &err);
    assert_non_null(v);
    bac_camera3d c = oblique(W, H);
    bac_render_scene3d s = empty_scene(&c);
    s.plane = BAC_PLANE_WALL, s.plane_z = 0, s.grid_step = 1, s.slab = 0.2;
    s.plane_box[0] = s.plane_box[2] = -2, s.plane_box[1] = s.plane_box[3] = 2;
    assert_int_equal(bac_view3d_draw(v, &s, &err), BAC_OK);
    const unsigned char *px = bac_render_pixels(r);
    double p[2];
    const double cell[3] = {0.5, 0.5, 0}, line[3] = {1.0, 0.5, 0}, out[3] = {3.5, 0, 0};
    const double front[3] = {0.5, -2, -0.1};
    bac_camera3d_project(&c, cell, p, NULL);
    expect_rgb(pixel_at(px, W, H, p[0], p[1]), 0.58, 0.60, 0.64, 4, "the plate off the lines");
    bac_camera3d_project(&c, line, p, NULL);
    assert_true(pixel_at(px, W, H, p[0], p[1])[0] < 0.58 * 255 - 40); /* a grid line */
    bac_camera3d_project(&c, front, p, NULL);
    expect_rgb(pixel_at(px, W, H, p[0], p[1]), 0.58 * 0.62, 0.60 * 0.62, 0.64 * 0.62, 4,
               "the slab's front face");
    bac_camera3d_project(&c, out, p, NULL);
    expect_rgb(pixel_at(px, W, H, p[0], p[1]), bg[0], bg[1], bg[2], 2, "beyond the plate");
    bac_view3d_free(v);
    bac_render_free(r);
}

static void test_paths_points_slice(void **state)
{
    (void)state;
    const int W = 400, H = 300;
    bac_renderer *r = new_renderer(W, H);
    bac_err err;
    bac_view3d *v = bac_view3d_new(r, SHADERS, &err);
    assert_non_null(v);
    bac_camera3d c = oblique(W, H);
    double path[6] = {-1, -1, 0.5, 1, 1, 0.5}, p[2];
    bac_render_path3d pa = {.n = 2, .xyz = path, .rgb = {1, 0, 0}, .width_px = 3};
    /* a dot in the open, one behind a sphere (further along the view) */
    double ball[3] = {-1, 1, 0.4};
    double dots[6] = {1, -1, 0.3, ball[0] + 0.8 * c.back[0] * -1, 0, 0};
    for (int i = 0; i < 3; i++)
        dots[3 + i] = ball[i] - 1.0 * c.back[i]; /* 1 behind the ball's centre */
    bac_render_scene3d s = empty_scene(&c);
    s.npaths = 1, s.paths = &pa;
    s.npoints = 2, s.point_xyz = dots, s.point_px = 4, s.point_rgb[0] = s.point_rgb[1] =
                                                           s.point_rgb[2] = 1.0f;
    s.nspheres = 1, s.sphere_xyz = ball, s.radius = 0.3;
    assert_int_equal(bac_view3d_draw(v, &s, &err), BAC_OK);
    const unsigned char *px = bac_render_pixels(r);
    const double mid[3] = {0, 0, 0.5};
    bac_camera3d_project(&c, mid, p, NULL);
    expect_rgb(pixel_at(px, W, H, p[0], p[1]), 1, 0, 0, 30, "the path's midpoint");
    bac_camera3d_project(&c, dots, p, NULL);
    const unsigned char *dot = pixel_at(px, W, H, p[0], p[1]);
    assert_true(dot[0] > 200 && abs(dot[0] - dot[1]) <= 3 && abs(dot[0] - dot[2]) <= 3);
    bac_camera3d_project(&c, dots + 3, p, NULL);
    const unsigned char *q = pixel_at(px, W, H, p[0], p[1]);
    assert_true(q[0] > q[2] + 40); /* the ball's tan, not the dot's white */
    /* the slice: a ramp 0 .. 1 along u on the plane y = 0 */
    float ramp[2 * 5];
    for (int i = 0; i < 10; i++)
        ramp[i] = (float)(i % 5) / 4.0f;
    s = empty_scene(&c);
    s.slice = ramp, s.slice_nu = 5, s.slice_nv = 2, s.vmin = 0, s.vmax = 1;
    const double so[3] = {-2, 0, 0}, su[3] = {4, 0, 0}, sv[3] = {0, 0, 1};
    memcpy(s.slice_origin, so, sizeof so), memcpy(s.slice_u, su, sizeof su);
    memcpy(s.slice_v, sv, sizeof sv);
    assert_int_equal(bac_view3d_draw(v, &s, &err), BAC_OK);
    const double node[3] = {1, 0, 0.5}; /* u = 3/4: the fourth node */
    bac_camera3d_project(&c, node, p, NULL);
    float cm[3];
    bac_render_colormap(r, 0.75, cm);
    expect_rgb(pixel_at(px, W, H, p[0], p[1]), 0.85 * cm[0] + 0.15 * bg[0],
               0.85 * cm[1] + 0.15 * bg[1], 0.85 * cm[2] + 0.15 * bg[2], 6, "the slice at 0.75");
    bac_view3d_free(v);
    bac_render_free(r);
}

/* ---- evolve's pictures of the engine's frames ---- */

typedef struct {
    bac_evolve_picture *pic;
    size_t calls;
    double start[3];      /* the first frame's centre */
    double hist[1024][3]; /* every frame's */
    int wall, checked_path;
} picture_run;

static int is_tan(const unsigned char *p) { return p[0] > 120 && p[0] > p[2] + 40; }

static int is_grey(const unsigned char *p)
{
    int lo = p[0] < p[1] ? p[0] : p[1], hi = p[0] > p[1] ? p[0] : p[1];
    lo = lo < p[2] ? lo : p[2];
    hi = hi > p[2] ? hi : p[2];
    return hi - lo <= 30 && lo >= 40 && hi <= 200; /* the plates and their grid lines */
}

/* The blob farthest from the centre: an end of the colony, off its path. */
static size_t end_blob(const bac_evolve_frame *f)
{
    size_t best = 0;
    double far = -1;
    for (size_t i = 0; i < f->nblobs; i++) {
        double d = 0;
        for (int k = 0; k < 3; k++)
            d += pow(f->pos[3 * i + k] / f->length - f->pose[0].x[k], 2);
        if (d > far)
            far = d, best = i;
    }
    return best;
}

/* No two text boxes meet; each is inside the frame. */
static void expect_text_apart(bac_renderer *r)
{
    const int *b;
    int n = bac_render_text_boxes(r, &b), W = bac_render_width(r), H = bac_render_height(r);
    assert_true(n >= 4);
    for (int i = 0; i < n; i++) {
        assert_true(b[4 * i] >= 0 && b[4 * i + 1] >= 0 && b[4 * i + 2] <= W &&
                    b[4 * i + 3] <= H);
        for (int j = 0; j < i; j++) {
            const int *p = b + 4 * i, *q = b + 4 * j;
            if (p[0] < q[2] && q[0] < p[2] && p[1] < q[3] && q[1] < p[3]) {
                print_error("text boxes %d (%d %d %d %d) and %d (%d %d %d %d) meet\n", i, p[0],
                            p[1], p[2], p[3], j, q[0], q[1], q[2], q[3]);
                bac_render_write_png(r, "/tmp/bac_r3d_meet.png", NULL);
                fail();
            }
        }
    }
}

/* A property of a frame, or the frame written and the test failed. */
static void frame_holds(int ok, bac_renderer *r, const bac_evolve_frame *f, const char *what,
                        const double p[2])
{
    if (ok)
        return;
    bac_render_write_png(r, "/tmp/bac_r3d_frame.png", NULL);
    print_error("row %zu: %s at (%.1f, %.1f) (the frame: /tmp/bac_r3d_frame.png)\n", f->row, what,
                p[0], p[1]);
    fail();
}

/* Each frame: drawn, the end blob in the body's colour, the plate's grey
 * where it projects, the tracer white, the text apart; from the last
 * frames on, the path's colour at its middle. */
static bac_status on_frame(void *ctx, const bac_evolve_frame *f, bac_err *err)
{
    picture_run *pr = ctx;
    bac_status st = bac_evolve_picture_draw(pr->pic, f, err);
    if (st)
        return st;
    if (pr->calls == 0)
        memcpy(pr->start, f->pose[0].x, sizeof pr->start);
    if (pr->calls < 1024)
        memcpy(pr->hist[pr->calls], f->pose[0].x, sizeof pr->hist[0]);
    pr->calls++;
    bac_renderer *r = bac_evolve_picture_renderer(pr->pic);
    const bac_camera3d *c = bac_evolve_picture_camera(pr->pic);
    const unsigned char *px = bac_evolve_picture_pixels(pr->pic);
    int W = bac_render_width(r), H = bac_render_height(r);
    double p[2], q[3], box[4], z;
    size_t e = end_blob(f);
    for (int k = 0; k < 3; k++)
        q[k] = f->pos[3 * e + k] / f->length;
    assert_true(bac_camera3d_project(c, q, p, NULL));
    frame_holds(is_tan(pixel_at(px, W, H, p[0], p[1])), r, f, "the end blob's colour", p);
    bac_evolve_picture_plate(pr->pic, box, &z);
    int side = c->up[2] > 0.99; /* the side view: the plate edge-on */
    /* the plate's front right part, clear of the bodies and the numbers
     * (its grid lines are grey too); the side view: the slab's face just
     * under the wall, above the numbers in it */
    double w = box[1] - box[0];
    double xc = box[0] + 0.75 * w, yc = box[2] + 0.2 * w;
    double on[3] = {xc, side ? box[2] : yc, side ? z - 1e-3 : z};
    assert_true(bac_camera3d_project(c, on, p, NULL));
    frame_holds(is_grey(pixel_at(px, W, H, p[0], p[1])), r, f, "the plate's grey", p);
    if (f->ntracers) {
        assert_true(bac_camera3d_project(c, f->tracer, p, NULL));
        const unsigned char *t = pixel_at(px, W, H, p[0], p[1]);
        /* white lit: grey levels alike, brighter than the plates (a 2 px dot: its
         * pixel's normal need not face the light) */
        frame_holds(t[0] > 140 && abs(t[0] - t[1]) <= 4 && abs(t[0] - t[2]) <= 4, r, f,
                    "the tracer's white", p);
    }
    expect_text_apart(r);
    double now[2];
    assert_true(bac_camera3d_project(c, f->pose[0].x, now, NULL));
    assert_true(bac_camera3d_project(c, pr->start, p, NULL));
    if (hypot(now[0] - p[0], now[1] - p[1]) > 8 && pr->calls <= 1024) {
        /* the path 8 px long: at its middle vertex (whole under the line,
         * its ends half) its colour */
        assert_true(bac_camera3d_project(c, pr->hist[pr->calls / 2], p, NULL));
        const unsigned char *a = pixel_at(px, W, H, p[0], p[1]);
        frame_holds(a[0] > 180 && a[1] < 130, r, f, "the path's colour at its middle", p);
        pr->checked_path = 1;
    }
    return BAC_OK;
}

static void picture_case(bac_evolve_view view, int wall, double periods)
{
    bac_scene s;
    bac_err err;
    bac_scene_defaults(&s);
    assert_int_equal(bac_scene_set(&s, bac_param_find("nrods"), wall ? "4" : "6", &err), BAC_OK);
    assert_int_equal(bac_scene_set(&s, bac_param_find("quality"), "preview", &err), BAC_OK);
    bac_evolve_body b = {.scene = s, .start = {{0, 0, wall ? 0.6 : 0}, {1, 0, 0, 0}}};
    if (wall) { /* lying flat: its plane the wall's */
        b.start.q[0] = b.start.q[1] = -sqrt(0.5);
        b.start.q[0] = sqrt(0.5);
    }
    double tracer[3] = {0.2, -1.0, 1.3}; /* in front of the bodies in every view */
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    o.steps = 8;
    o.periods = periods;
    o.above_wall = wall;
    o.ntracers = 1;
    o.tracers = tracer;
    bac_evolve_picture_opts po = {.view = view, .caption = "N = 4; a test"};
    picture_run pr = {.wall = wall};
    pr.pic = bac_evolve_picture_new(640, 360, SHADERS, CMAP, &po, &err);
    assert_non_null(pr.pic);
    o.frame = on_frame;
    o.frame_ctx = &pr;
    bac_evolve_result r;
    assert_int_equal(bac_evolve_run(&b, 1, &o, &r, &err), BAC_OK);
    assert_int_equal(pr.calls, r.nrows);
    if (!wall && view == BAC_EVOLVE_VIEW_SIDE)
        assert_true(pr.checked_path);
    bac_evolve_result_free(&r);
    bac_evolve_picture_free(pr.pic);
}

static void test_evolve_pictures(void **state)
{
    (void)state;
    for (int v = 0; v < 3; v++) {
        picture_case((bac_evolve_view)v, 1, 0.25);
        picture_case((bac_evolve_view)v, 0, 3.0);
    }
}

/* ---- the command ---- */

static const char *bin(void)
{
    const char *b = getenv("BAC_BIN");
    return b ? b : "build/bacillaria";
}

typedef struct {
    int status;
    char out[16384], err[4096];
} result;

static void drain(FILE *f, char *buf, size_t cap)
{
    rewind(f);
    size_t n = fread(buf, 1, cap - 1, f);
    buf[n] = '\0';
    fclose(f);
}

/* Run the program with args (NULL-terminated); path: PATH for it (NULL
 * as ours). */
static void run(result *res, const char *path, const char *const *args)
{
    char *argv[48];
    int n = 0;
    argv[n++] = (char *)bin();
    while (args[n - 1] && n < 47) {
        argv[n] = (char *)args[n - 1];
        n++;
    }
    argv[n] = NULL;
    FILE *fo = tmpfile(), *fe = tmpfile();
    assert_true(fo && fe);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        dup2(fileno(fo), 1);
        dup2(fileno(fe), 2);
        if (path)
            setenv("PATH", path, 1);
        execv(argv[0], argv);
        _exit(127);
    }
    int st;
    waitpid(pid, &st, 0);
    res->status = WIFEXITED(st) ? WEXITSTATUS(st) : 128;
    drain(fo, res->out, sizeof res->out);
    drain(fe, res->err, sizeof res->err);
}

static int count_files(const char *dir, const char *prefix, const char *suffix)
{
    DIR *d = opendir(dir);
    if (!d)
        return -1;
    int n = 0;
    size_t ls = strlen(suffix);
    for (struct dirent *e; (e = readdir(d));) {
        size_t l = strlen(e->d_name);
        n += !strncmp(e->d_name, prefix, strlen(prefix)) && l >= ls &&
             !strcmp(e->d_name + l - ls, suffix);
    }
    closedir(d);
    return n;
}

#define SMALL "--nrods", "4", "--quality", "preview", "--periods", "0.25", "--steps", "8"
#define ROWS 3 /* 0.25 x 8 + 1 */

static void test_command_frames(void **state)
{
    (void)state;
    char dir[] = "/tmp/bac_r3d_XXXXXX", frames[64], movie[64], vtk[64], out[64];
    assert_non_null(mkdtemp(dir));
    snprintf(frames, sizeof frames, "%s/f", dir);
    snprintf(movie, sizeof movie, "%s/m.mp4", dir);
    snprintf(vtk, sizeof vtk, "%s/v", dir);
    snprintf(out, sizeof out, "%s/o", dir);
    result r;
    run(&r, NULL, (const char *const[]){"evolve", SMALL, "--frames", frames, "--movie", movie,
                                        "--fps", "10", "--vtk", vtk, "--out", out, "--size",
                                        "160x90", "--view", "side", NULL});
    if (r.status)
        print_error("%s\n", r.err);
    assert_int_equal(r.status, 0);
    assert_int_equal(count_files(frames, "frame_", ".png"), ROWS);
    char path[128];
    snprintf(path, sizeof path, "%s/frame_%05d.png", frames, ROWS - 1);
    int w, h;
    unsigned char *img = NULL;
    bac_err err;
    assert_int_equal(bac_png_read_rgba(path, &w, &h, &img, &err), BAC_OK);
    assert_int_equal(w, 160);
    assert_int_equal(h, 90);
    free(img);
    char why[256];
    assert_true(bac_mp4_whole(movie, why, sizeof why));
    if (system("command -v ffprobe > /dev/null") == 0) { /* its frames counted */
        char cmd[256];
        snprintf(cmd, sizeof cmd, "ffprobe -v error -count_packets -show_entries "
                 "stream=nb_read_packets -of csv=p=0 '%s'", movie);
        FILE *pf = popen(cmd, "r");
        int nf = -1;
        assert_non_null(pf);
        assert_int_equal(fscanf(pf, "%d", &nf), 1);
        pclose(pf);
        assert_int_equal(nf, ROWS);
    }
    /* the series: every blobs file listed, each holding every blob */
    snprintf(path, sizeof path, "%s/summary.json", out);
    char *sum = test_slurp(path), *pvd, *b;
    assert_non_null(sum);
    assert_non_null(b = strstr(sum, "\"blobs\":"));
    int blobs = atoi(b + 8);
    assert_true(blobs > 0);
    snprintf(path, sizeof path, "%s/evolve.pvd", vtk);
    assert_non_null(pvd = test_slurp(path));
    assert_int_equal(count_files(vtk, "blobs_", ".vtp"), ROWS);
    for (int k = 0; k < ROWS; k++) {
        char name[64], want[64];
        snprintf(name, sizeof name, "blobs_%05d.vtp", k);
        assert_non_null(strstr(pvd, name));
        snprintf(path, sizeof path, "%s/%s", vtk, name);
        char *v = test_slurp(path);
        assert_non_null(v);
        snprintf(want, sizeof want, "NumberOfPoints=\"%d\"", blobs);
        assert_non_null(strstr(v, want));
        free(v);
    }
    free(pvd);
    free(sum);
    snprintf(path, sizeof path, "rm -rf '%s'", dir);
    assert_int_equal(system(path), 0);
}

/* Exit 2, one line on stderr naming what, nothing written. */
static void expect_refused(const char *path, const char *what, const char *const *args)
{
    result r;
    run(&r, path, args);
    const char *nl = strchr(r.err, '\n');
    if (r.status != 2 || !nl || nl[1] || !strstr(r.err, what)) {
        print_error("status %d, stderr '%s'; want 2 and one line naming '%s'\n", r.status, r.err,
                    what);
        fail();
    }
}

static void test_command_refuses(void **state)
{
    (void)state;
    char dir[] = "/tmp/bac_r3d_XXXXXX", frames[64];
    assert_non_null(mkdtemp(dir));
    snprintf(frames, sizeof frames, "%s/f", dir);
    expect_refused(NULL, "10x10", (const char *const[]){"evolve", SMALL, "--frames", frames,
                                                        "--size", "10x10", NULL});
    expect_refused(NULL, "diagonal", (const char *const[]){"evolve", SMALL, "--frames", frames,
                                                           "--view", "diagonal", NULL});
    expect_refused(NULL, "fps", (const char *const[]){"evolve", SMALL, "--movie", "m.mp4",
                                                      "--fps", "0", NULL});
    expect_refused(NULL, "m.avi", (const char *const[]){"evolve", SMALL, "--movie", "m.avi",
                                                        NULL});
    expect_refused(NULL, "/proc/nope",
                   (const char *const[]){"evolve", SMALL, "--frames", "/proc/nope/f", NULL});
    expect_refused(NULL, "--fps", (const char *const[]){"evolve", SMALL, "--fps", "10", NULL});
    expect_refused(NULL, "--view", (const char *const[]){"evolve", SMALL, "--view", "top", NULL});
    char movie[64];
    snprintf(movie, sizeof movie, "%s/m.mp4", dir);
    expect_refused("/nonexistent", "ffmpeg",
                   (const char *const[]){"evolve", SMALL, "--movie", movie, NULL});
    assert_int_equal(count_files(dir, "", ""), 2); /* . and ..: nothing written */
    rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_camera),
        cmocka_unit_test(test_spheres),
        cmocka_unit_test(test_wall),
        cmocka_unit_test(test_paths_points_slice),
        cmocka_unit_test(test_evolve_pictures),
        cmocka_unit_test(test_command_frames),
        cmocka_unit_test(test_command_refuses),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
