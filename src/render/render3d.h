/*
 * render3d.h: the renderer's 3D view: a camera (perspective or
 * orthographic) and what a scene of bodies in space shows, drawn into a
 * renderer's frame (render.h) with a depth buffer.
 *
 * What it draws, in this order:
 *   - a clear to the background colour;
 *   - the plane: the wall z = plane_z as a slab (its top face light grey
 *     with grid lines every grid_step world units at multiples of it, its
 *     sides darker, slab thick below it), or a grid plane (free space: a
 *     reference the reader reads positions from; dark, its slab too), or
 *     nothing;
 *   - the slice, if any: a scalar field on a plane quad through the
 *     colormap (shaders/slice.*), at opacity 0.85 over the plane, hidden
 *     where the plane is in front of it but writing no depth: a backdrop
 *     the bodies, drawn next, show whole in front of (a body half behind
 *     the plane would be half hidden by it, and a body's place is what
 *     the picture is for);
 *   - the spheres, each a camera-facing quad whose fragment shader
 *     ray-casts the sphere and writes its depth (shaders/sphere.*): lit,
 *     exact silhouettes, overlapping as in space. Why spheres and not rods
 *     as capsules: the blobs are what the solver moves and what every body
 *     kind has (a colony's rods, a flagellum, a cargo sphere, a ring
 *     rod), at every orientation; a colony's rods of blobs a blob radius
 *     apart read as rods;
 *   - the points (tracers) as small spheres point_px pixels in radius at
 *     their depth, hidden by what is in front of them;
 *   - the paths (3D polylines, projected on the CPU and drawn as the
 *     top view's antialiased lines, over the bodies: the path of a centre
 *     lies inside its body), broken where a point is behind the eye;
 *   - the overlay: a 2D scene of render.h in pixels (view x0 = 0, x1 =
 *     width, z0 = 0, z1 = height, from the lower left), its lines, colour
 *     bar and text over everything (the grid's numbers, the time, the
 *     parameters, a colour bar for the slice).
 *
 * The camera: an eye and an orthonormal frame (right, up, back: back
 * points from the scene towards the eye), view coordinates (x, y, z) =
 * ((p - eye).right, (p - eye).up, (p - eye).back), depth d = -z > 0 in
 * front. A point's pixel (from the lower left corner): perspective
 * (cx + f x / d, cy + f y / d), orthographic (cx + f x, cy + f y); f in
 * pixels (at unit depth, or per world unit). bac_camera3d_fit chooses f,
 * cx, cy so that given points fill a pixel rectangle (a lens shift: the
 * rectangle need not be centred in the frame). Positions are turned into
 * view coordinates in double on the CPU, so a scene far from the origin
 * keeps float precision.
 *
 * Units: world units are the caller's (L_c in bacillaria); pixel sizes
 * (point_px, line widths) are pixels. Nothing physical is computed here.
 *
 * Ownership: bac_view3d_new makes the programs and buffers in a renderer's
 * context (the renderer must outlive the view); bac_view3d_free releases
 * them (NULL: a no-op). bac_view3d_draw copies what it needs and keeps no
 * pointer into the scene. One thread at a time, the renderer's.
 */
#ifndef BAC_RENDER3D_H
#define BAC_RENDER3D_H

#include "core/bac_err.h"
#include "render/render.h"

typedef struct {
    double eye[3];
    double right[3], up[3], back[3]; /* orthonormal */
    int perspective;                 /* 1 perspective, 0 orthographic */
    double f;                        /* pixels at unit depth (perspective) or a world unit */
    double cx, cy;                   /* the principal point, pixels from the lower left */
    double znear, zfar;              /* depths kept (> 0), from bac_camera3d_fit */
} bac_camera3d;

/* The camera looking along dir (any non-zero length) at target from
 * distance (world units) with up (not along dir) as the image's up as
 * nearly as it can; f = 1, cx = cy = 0, depths 1e-3 .. 1e6 until fitted. */
void bac_camera3d_look(bac_camera3d *c, const double target[3], const double dir[3],
                       const double up[3], double distance, int perspective);

/* p's pixel (from the lower left) and depth; 0 when p is not in front of
 * the eye (depth <= 0: px not set). */
int bac_camera3d_project(const bac_camera3d *c, const double p[3], double px[2],
                         double *depth);

/* f, cx, cy so that the n points' projections (3 doubles each, all in
 * front of the eye) fill the rectangle [x0, x1] x [y0, y1] (pixels from the
 * lower left) as far as the tighter direction allows, centred in it; and
 * the depths kept: the points' with a margin of their range on each side. */
void bac_camera3d_fit(bac_camera3d *c, int n, const double *pts, double x0, double y0,
                      double x1, double y1);

/* A path: n points (3 each, world), width_px wide; a non-finite point
 * breaks it. */
typedef struct {
    int n;
    const double *xyz;
    float rgb[3];
    float width_px;
} bac_render_path3d;

typedef enum { BAC_PLANE_NONE, BAC_PLANE_WALL, BAC_PLANE_GRID } bac_render_plane;

typedef struct {
    bac_camera3d cam;
    float background[3];
    /* Spheres: centres (3 each), radii (one each, or NULL: radius for
     * all), colours (3 each, sRGB in [0, 1], or NULL: BAC_RENDER_ROD_*). */
    int nspheres;
    const double *sphere_xyz, *sphere_radius;
    double radius;
    const float *sphere_rgb;
    /* Points (tracers): 3 each, drawn point_px pixels in radius. */
    int npoints;
    const double *point_xyz;
    float point_rgb[3];
    double point_px;
    int npaths;
    const bac_render_path3d *paths;
    /* The plane z = plane_z over [box[0], box[1]] x [box[2], box[3]] in x
     * and y, its grid every grid_step (> 0) at multiples of it; its slab
     * reaches slab (>= 0) below it. */
    bac_render_plane plane;
    double plane_z, plane_box[4], grid_step, slab;
    /* The slice: slice_nu x slice_nv values (u fastest, each >= 2) on the
     * parallelogram slice_origin + s slice_u + t slice_v, s, t in [0, 1];
     * mapped vmin .. vmax through the colormap. NULL: none. */
    int slice_nu, slice_nv;
    const float *slice;
    double slice_origin[3], slice_u[3], slice_v[3];
    float vmin, vmax;
    /* Drawn over everything, in pixels (its view is set here: x0 = 0,
     * x1 = width, z0 = 0, z1 = height; its field ignored). */
    bac_render_scene overlay;
} bac_render_scene3d;

typedef struct bac_view3d bac_view3d;

/* The 3D view's programs (shader_dir's sphere, wall and slice) in r's
 * context. NULL with err (a shader that does not compile names its file). */
bac_view3d *bac_view3d_new(bac_renderer *r, const char *shader_dir, bac_err *err);
void bac_view3d_free(bac_view3d *v);

/* Draw s into the renderer's frame (bac_render_pixels then holds it).
 * BAC_EINPUT for a bad scene (names the field), BAC_EIO for a GL error. */
bac_status bac_view3d_draw(bac_view3d *v, const bac_render_scene3d *s, bac_err *err);

#endif
