/*
 * evolve_picture.h: the pictures of `bacillaria evolve` (docs/commands.md,
 * evolve's --frames, --movie): a scene of bodies at one output time of the
 * integration (bac_evolve_frame, evolve/evolve.h), drawn in 3D by the
 * renderer's 3D view (render3d.h) as the integration reaches it.
 *
 * What a frame shows: every blob as a lit sphere of the blob radius (each
 * body its own colour: the first the rods' tan, then blue, salmon, green,
 * lilac, ...), the path of each body's centre so far (a line of a
 * stronger shade of its colour, over the bodies: it lies inside them),
 * the tracers as white dots (in the perspective view, where a height
 * does not show, also each path's shadow on the plate, dark, and a line
 * from each centre down to it); the wall z = 0 as a grey slab with grid lines
 * (no wall: a dark grid plane under the bodies, a reference), numbered in
 * L_c along its front and left edges (x, y) and on a height ruler (z; side
 * and perspective views), each axis titled with its unit; in the upper
 * band the time t (T), the view, and the caller's caption (the scene's
 * parameters, split at "; " into lines that fit). With slice 1 also the
 * flow speed |u| (L_c/T: the bodies' flow from the frame's blob forces,
 * bac_flow_velocity with the frame's kernel, plus the background flow
 * G r) on a plane through the bodies' mean centre, y = const (side,
 * perspective) or z = const (top), over the plate, behind the bodies
 * (render3d.h), with a colour bar: one
 * scale for every frame, 0 .. 0.6 x the first frame's peak speed on the
 * plane (a triangle on the bar when a frame is faster).
 *
 * The views: BAC_EVOLVE_VIEW_PERSPECTIVE looks at the bodies from the
 * front left and above (39 degrees), in perspective; TOP looks down -z
 * (x right, y up), SIDE along +y (x right, z up: the wall at the bottom,
 * where a body's height shows), both orthographic.
 *
 * The camera: chosen at the first frame (the start) and then only moved
 * with the bodies: it follows the mean of the bodies' centres along the
 * wall (x and y; with no wall in x, y and z), its direction and scale
 * fixed, and so does the plate. How far the bodies reach: each free
 * body's largest distance from its centre over its first period (its
 * shape at 16 instants, so whatever it turns by within it) about its
 * start centre; a held body's blobs at those instants, placed by its
 * fixed pose. The plate (the part of
 * the wall drawn) is a square centred on the mean centre, its half width
 * 1.15 times that reach in x and y plus 0.3 L_c, its grid step 1, 2 or 5
 * times a power of ten, at least a sixth of the plate; the height shown is the reach's top plus a quarter
 * of the plate's half width (with no wall the grid plane lies a tenth of
 * it below the reach's bottom). The camera frames the plate, the slab and that
 * height (bac_camera3d_fit) inside the frame less the text band at the
 * top, the numbers' margins at the left and bottom and the colour bar's
 * column (with a slice). A body that climbs higher than that or moves
 * away from the others further than the plate leaves the frame.
 *
 * Units L_c and T (the frame's blobs are in h: divided by its length).
 * Nothing prints. One thread per picture (its renderer is one OpenGL
 * context).
 */
#ifndef BAC_EVOLVE_PICTURE_H
#define BAC_EVOLVE_PICTURE_H

#include "core/bac_err.h"
#include "evolve/evolve.h"
#include "render/render.h"
#include "render/render3d.h"

typedef enum {
    BAC_EVOLVE_VIEW_PERSPECTIVE = 0,
    BAC_EVOLVE_VIEW_TOP = 1,
    BAC_EVOLVE_VIEW_SIDE = 2
} bac_evolve_view;

typedef struct {
    bac_evolve_view view;
    int slice;           /* 1: the flow speed on a slice (the frame needs its forces) */
    const char *caption; /* the scene's parameters, "; " between items (copied); NULL none */
} bac_evolve_picture_opts;

typedef struct bac_evolve_picture bac_evolve_picture;

/* A picture of width x height pixels (render.h's limits) with the shaders
 * of shader_dir and the colormap of colormap_csv. NULL with err as
 * bac_render_new says. */
bac_evolve_picture *bac_evolve_picture_new(int width, int height, const char *shader_dir,
                                           const char *colormap_csv,
                                           const bac_evolve_picture_opts *opts, bac_err *err);
void bac_evolve_picture_free(bac_evolve_picture *p); /* NULL is a no-op */

/* Draw the frame f (the first call chooses the camera from it; the paths
 * grow by each call's centres). BAC_EINPUT for a frame without what the
 * picture needs (no blobs; a slice without forces), BAC_ENOMEM, BAC_EIO
 * for a GL error. */
bac_status bac_evolve_picture_draw(bac_evolve_picture *p, const bac_evolve_frame *f,
                                   bac_err *err);

/* RGBA, top row first, width * height * 4; valid until the next draw. */
const unsigned char *bac_evolve_picture_pixels(const bac_evolve_picture *p);
bac_renderer *bac_evolve_picture_renderer(bac_evolve_picture *p);
/* The camera of the last draw (a point's pixel: bac_camera3d_project, from
 * the lower left), and the plate's box (x0, x1, y0, y1, L_c) and the
 * height of its top face (0 on the wall). */
const bac_camera3d *bac_evolve_picture_camera(const bac_evolve_picture *p);
void bac_evolve_picture_plate(const bac_evolve_picture *p, double box[4], double *z);
/* The slice's colour scale's top (L_c/T; 0 before the first draw or
 * without a slice). */
double bac_evolve_picture_color_max(const bac_evolve_picture *p);

#endif
