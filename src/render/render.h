/*
 * render.h: the headless renderer. Draws one frame of a scene seen from above
 * (the x-z plane of the lab frame: x to the right, z up in the image) into an
 * offscreen RGBA buffer with OSMesa (Mesa's software OpenGL: llvmpipe or
 * softpipe; no GPU, no display), and writes it as a PNG.
 *
 * What it draws, back to front:
 *   - a clear to the colormap's low end;
 *   - the scalar field (e.g. the flow speed, docs/model.md section 7) given on a
 *     node grid over the view rectangle, as a float texture (R32F, bilinear
 *     between nodes) mapped through the colormap (assets/colormap_viridis.csv)
 *     in the fragment shader;
 *   - the lines that go under the rods;
 *   - the rods, as lit capped cylinders seen from above (each a quad whose
 *     fragment shader computes the cylinder normal across its width and the
 *     hemispherical caps at its ends; diffuse + specular lighting); rods
 *     of their own colours at least 5 px across, so the colour shows;
 *   - polylines of a given pixel width (streamlines, trajectories), expanded
 *     to mitred quads on the CPU, antialiased across their width, with an
 *     arrowhead at the middle if asked (a streamline's direction); each
 *     under or over the rods, as it asks;
 *   - arrows (a shaft and a triangular head), over everything but the bar;
 *   - optionally a vertical colour bar at the right edge with a frame and five
 *     tick marks (vmin, quarters, vmax), each tick's value written to its
 *     left (three significant digits of vmax, one number of decimals for
 *     all) and the bar's label (colorbar_label, '\n' between lines) above
 *     it, clear of the top value; a triangle on top when the field goes
 *     above vmax (clipped to the top colour); optionally a second bar under
 *     it, the key to the rods' colours (bac_render_key): all of it inside
 *     the right column of bac_render_colorbar_column (or _key_column)
 *     pixels, which a caller's camera keeps free;
 *   - optionally a scale bar in the lower left corner, scalebar world units
 *     long, its label (scalebar_label, e.g. "0.5 L_c") above it;
 *   - the caller's strings (texts), each anchored at a pixel of the frame.
 *
 * Text (text.h): FreeType, DejaVu Sans, composited on the CPU onto the
 * read-back frame (why: text.h), white with a dark one-pixel halo over a
 * veil that dims what is under its box to 60% (black, no halo or veil, on
 * a light frame), at bac_render_text_px pixels unless a
 * string asks another size: 18 px at 1280 x 720, 14 px (the least, still
 * legible in a movie frame) at 640 x 360 and below. Every box of text drawn is kept
 * (bac_render_text_boxes) so tests can check what lies under it. Where
 * text goes is the caller's choice, except the colour bar's (its column)
 * and the scale bar's (the lower left corner, bac_render_scalebar_box);
 * bacillaria's pictures (picture.h) put the time, the scene's parameters
 * and a panel's label in the upper left band their camera keeps free.
 *
 * What it does not do: compute anything physical (the caller gives the field
 * values, streamlines and rod poses), nor keep scene data: bac_render_draw
 * copies what it needs to the GL and keeps no pointer into the scene.
 *
 * Units: world coordinates are the caller's (L_c in bacillaria); the view
 * rectangle [x0,x1] x [z0,z1] is shown whole and centred with equal scale on
 * both axes (square pixels): the shorter direction gets more world shown than
 * asked. Widths of lines are in pixels; everything else in world units.
 *
 * Ownership: bac_render_new allocates the renderer (GL context, buffers);
 * bac_render_free releases all of it (NULL is a no-op). bac_render_pixels
 * returns the renderer's own buffer, valid until the next draw or free.
 * A renderer makes its context current on the calling thread in each call:
 * use one renderer from one thread at a time.
 *
 * A light frame (scene light 1: a figure for print) clears to white and
 * draws the colour bar's frame, ticks, scale bar and text in black.
 *
 * Files: shader_dir holds field.vert/.frag, rod.vert/.frag, line.vert/.frag
 * (GLSL 330 core), read and compiled by bac_render_new; errors name the file
 * and give the GLSL compiler's log. (The 3D view, render3d.h, adds its own
 * sphere, wall and slice programs to a renderer's context.)
 *
 * The context has a 24-bit depth buffer for the 3D view; this top view
 * never enables the depth test.
 */
#ifndef BAC_RENDER_H
#define BAC_RENDER_H

#include "core/bac_err.h"

/* Largest width or height accepted (OSMesa's own limit). */
#define BAC_RENDER_MAX_SIZE 16384

/* The rods' base colour (light tan, sRGB in [0,1]); lit, the centre of a rod
 * (normal towards the viewer) comes out within a few percent of it. */
#define BAC_RENDER_ROD_R 0.87f
#define BAC_RENDER_ROD_G 0.76f
#define BAC_RENDER_ROD_B 0.56f

typedef struct bac_renderer bac_renderer;

/* A polyline: n points (x[i], z[i]) in world units, drawn rgb (in [0,1]) with
 * width_px pixels. A non-finite point breaks the line there. over_rods 0:
 * drawn under the rods (streamlines: the fluid, the bodies above it), 1: over
 * them (a trajectory of the centre of mass, which lies inside the colony). */
typedef struct {
    int n;
    const double *x, *z;
    float rgb[3];
    float width_px;
    int over_rods;
    /* > 0: an arrowhead this many pixels long (a filled triangle, as wide
     * as it is long, of the line's colour) at the middle of the line's
     * length, pointing the way its points run (a streamline's direction);
     * none on a line shorter than 3 heads. */
    float head_px;
} bac_render_line;

/* A second colour bar, the key to the rods' own colours (rod_rgb, e.g. the
 * sliding force): ncolors colours (sRGB, 3 each, 2 to 16) spaced evenly
 * from vmin (bottom) to vmax (top), linear between; drawn in the colour
 * bar's column under the first bar (which then takes the column's upper
 * part), with its five tick values and label the same way. */
typedef struct {
    int ncolors;
    const float *rgb;
    double vmin, vmax;
    const char *label;
} bac_render_key;

/* A string in the frame: its anchor (x, y) in pixels from the frame's
 * upper left corner; align 0: x is the text's left end, 1: its middle,
 * 2: its right end; valign 0: y is the top of the line's box, 1: its
 * bottom. size_px 0: bac_render_text_px. ASCII. */
typedef struct {
    const char *text;
    double x, y;
    int align, valign;
    int size_px;
} bac_render_text;

typedef struct {
    /* The view, world units: x0 < x1, z0 < z1 (aspect kept, see above). */
    double x0, x1, z0, z1;
    /* The scalar field on field_nx x field_nz nodes spanning the view
     * rectangle exactly: node (i, j) at x = x0 + i (x1-x0)/(nx-1),
     * z = z0 + j (z1-z0)/(nz-1), value field[j * field_nx + i] (x fastest).
     * Mapped linearly vmin -> colormap low end, vmax -> high end, clamped;
     * non-finite values are drawn as vmin. field NULL: no field. nx, nz >= 2. */
    int field_nx, field_nz;
    const float *field;
    float vmin, vmax;
    /* nrods rods, centre (rod_x[k], rod_z[k]), axis direction (rod_ax[k],
     * rod_az[k]) in the plane (any non-zero length; normalised here).
     * rod_length is the whole length, tip to tip, caps included; rod_radius
     * the radius of the cylinder and of its caps (world units). */
    int nrods;
    const double *rod_x, *rod_z, *rod_ax, *rod_az;
    double rod_length, rod_radius;
    /* Each rod's colour (sRGB in [0,1], 3 nrods), or NULL: the base colour
     * BAC_RENDER_ROD_*. Lit the same way. */
    const float *rod_rgb;
    /* Polylines, drawn in order, under or over the rods as each asks. */
    int nlines;
    const bac_render_line *lines;
    /* Arrows, 4 doubles each in arrow_xz: tail x, z and vector dx, dz (world);
     * arrow_rgb 3 floats each (NULL: white). Shaft 3 px wide, head 14 px long
     * (at most 45% of the arrow). */
    int narrows;
    const double *arrow_xz;
    const float *arrow_rgb;
    /* 1: draw the colour bar (field range vmin..vmax, bottom to top), its
     * tick values and colorbar_label (may be NULL) above it; 2: the bar and
     * its ticks alone (a thumbnail too small for text); 0: none. */
    int colorbar;
    const char *colorbar_label;
    /* Non-zero: the field has values above vmax, drawn at the top colour:
     * a triangle of that colour on top of the bar says so. */
    int colorbar_extend;
    /* The key to rod_rgb under the colour bar, or NULL (colorbar 1 only). */
    const bac_render_key *rod_key;
    /* NULL: the five ticks' values written as numbers; else five strings
     * written instead, bottom up (a log scale's decades). */
    const char *const *colorbar_ticks;
    /* > 0: a scale bar this long (world units) in the lower left corner,
     * with scalebar_label above it. */
    double scalebar;
    const char *scalebar_label;
    /* Strings drawn last, over everything. */
    int ntexts;
    const bac_render_text *texts;
    /* Non-zero: a light frame (white, black ink), see above. */
    int light;
} bac_render_scene;

/* A renderer of width x height pixels (each in 1..BAC_RENDER_MAX_SIZE) with
 * the shaders of shader_dir and the colormap of colormap_csv (lines "r,g,b"
 * in [0,1], 2 to 4096 rows, '#' comments and one header line allowed).
 * NULL with err filled: BAC_EINPUT for a bad size or a missing or invalid
 * file (the message names it), BAC_EIO when OSMesa cannot make an OpenGL 3.3
 * core context (the message gives the version it got), BAC_ENOMEM.
 * bac_render_open is the same returning the status (*out NULL on failure). */
bac_renderer *bac_render_new(int width, int height, const char *shader_dir,
                             const char *colormap_csv, bac_err *err);
bac_status bac_render_open(bac_renderer **out, int width, int height, const char *shader_dir,
                           const char *colormap_csv, bac_err *err);
void bac_render_free(bac_renderer *r);

/* Draw the scene (glFinish included); then bac_render_pixels holds it.
 * BAC_EINPUT for an invalid scene (names the field and value), BAC_EIO for
 * a GL error. */
bac_status bac_render_draw(bac_renderer *r, const bac_render_scene *s, bac_err *err);

/* The last frame drawn: width * height * 4 bytes RGBA, top row first, alpha
 * 255. Owned by the renderer, valid until the next draw or free. */
const unsigned char *bac_render_pixels(const bac_renderer *r);
int bac_render_width(const bac_renderer *r);
int bac_render_height(const bac_renderer *r);

/* The size text is drawn at by default in this frame (pixels, the em):
 * min(W, H) / 40, at least BAC_RENDER_MIN_TEXT_PX. */
#define BAC_RENDER_MIN_TEXT_PX 14
int bac_render_text_px(const bac_renderer *r);
/* The width of s at px pixels (0: the default) and the height of its line
 * (ascent + descent), pixels. */
void bac_render_text_size(bac_renderer *r, int px, const char *s, int *width, int *height);
/* The pixels the colour bar takes at the right edge, its tick values (at
 * most 6 characters: three significant digits) and its label included,
 * for a label of that text ('\n' between lines; NULL none). */
int bac_render_colorbar_column(bac_renderer *r, const char *label);
/* The same for a column that holds a key under the bar (bac_render_key)
 * with that label: the wider of the two. */
int bac_render_colorbar_key_column(bac_renderer *r, const char *label, const char *key_label);
/* The lower left box the scale bar and its label take: its width w and
 * height h in pixels from the frame's lower left corner, for a label. */
void bac_render_scalebar_box(bac_renderer *r, const char *label, int *w, int *h);
/* The boxes of text the last draw put in the frame, 4 ints each (x0, y0,
 * x1, y1: columns x0..x1-1, rows y0..y1-1 from the top), halo included;
 * *boxes owned by the renderer, valid until the next draw. Returns how many. */
int bac_render_text_boxes(const bac_renderer *r, const int **boxes);
/* The colormap at v in [0, 1] (clamped), linear between its rows, sRGB. */
void bac_render_colormap(const bac_renderer *r, double v, float rgb[3]);

/* The GL_VERSION and GL_RENDERER strings of the context (owned by GL). */
const char *bac_render_gl_version(const bac_renderer *r);
const char *bac_render_gl_renderer(const bac_renderer *r);

/* Write the last frame as an 8-bit RGBA PNG at path, atomically (a temporary
 * file beside it, renamed over it). BAC_EIO names the path on failure. */
bac_status bac_render_write_png(const bac_renderer *r, const char *path, bac_err *err);

#endif
