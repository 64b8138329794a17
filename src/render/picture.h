/*
 * picture.h: one picture of a scene at an instant, drawn by the renderer:
 * what `bacillaria render`, `bacillaria movie` and the explorer's render key
 * show (docs/model.md section 7).
 *
 * bac_picture_new computes the scene's period once (bac_period_compute) and
 * opens a renderer of the given size; bac_picture_draw(t) then solves the
 * instant t (bac_instant_at), computes the mid-plane flow speed on a grid
 * (one node per 6 pixels), evenly spaced streamlines (separation 1/28 of
 * the view's width), the centre-of-mass trajectory since t = 0, and draws
 * them with the rods and two arrows (velocity, green; rotation, orange),
 * each streamline with an arrowhead at its middle (the flow's direction),
 * on one speed scale for every frame (bac_picture_color_range; a triangle
 * on the colour bar's top when the frame has faster flow, drawn at the top
 * colour), with the text: in the upper band, left, the panel's label and
 * the time, then the scene's parameters (split into lines that fit); the
 * colour bar's values and label at the right; a scale bar in the lower
 * left corner.
 * The view follows the centre of mass and holds every rod whole, clear of
 * the frame's edges, the colour bar's column, the text's band and the
 * scale bar's corner, at every instant of its span (one period unless
 * bac_picture_fit says more). The colony anchored above a wall (scene
 * wall on) is drawn in side view, the lab frame fixed: the wall at the
 * bottom (a grey line, a dark grey strip hatched below it over which
 * nothing of the flow is drawn), the flow above it from the wall kernel,
 * no path and no arrows (it does not move); the view frames the colony
 * (bac_picture_set_view).
 * Times of the last draw's stages are reported for benchmarks.
 *
 * One thread per picture (its renderer is one OpenGL context). Nothing
 * prints. Units L_c, T. Colony only: body flagellum is refused
 * (BAC_EINPUT "render: body flagellum is not supported, only the colony").
 */
#ifndef BAC_PICTURE_H
#define BAC_PICTURE_H

#include "core/bac_err.h"
#include "period/period.h"
#include "model/scene.h"
#include "render/render.h"

typedef struct bac_picture bac_picture;

typedef struct {
    double solve, field, streamlines, draw; /* seconds */
} bac_picture_times;

bac_picture *bac_picture_new(const bac_scene *scene, int width, int height,
                             const char *shader_dir, const char *colormap_csv, bac_err *err);
void bac_picture_free(bac_picture *p); /* NULL is a no-op */

/* Colour the rods by the sliding force between neighbouring cells (on: 1)
 * instead of one colour: rod n by interface n's S_x (the top rod by its
 * lower neighbour's reaction), blue -S_max .. base colour 0 .. red +S_max
 * of the period, one scale for every frame, its key a second colour bar
 * under the speed's (BAC_PICTURE_FORCE_LABEL). The view does not change:
 * the colour bar's column has room for the key either way. */
void bac_picture_set_color_by_force(bac_picture *p, int on);

/* The view for the instants [0, t_end] (in T; default 1): the box the
 * rods sweep around the centre of mass in the lab frame, their ends and
 * radius included, sampled 64 times a period (at most 4096 instants,
 * evenly), as large as the frame's free part holds and centred in it:
 * inside a 4% margin, left of the colour bar's column (its ticks, values
 * and label, with room for the force's key whether drawn or not:
 * bac_render_colorbar_key_column, some 10% of the width), below the
 * text's band (the label and time, and at least 2 lines of parameters, so
 * that a caption that fits them never changes the view) and, the box
 * centred up and down, as far above the bottom (where the scale bar
 * goes). A colony that turns sweeps a disc over the periods. The frame's
 * aspect ratio is kept: the tighter of the two directions sets the scale.
 * A held body's view: bac_picture_set_view. */
bac_status bac_picture_fit(bac_picture *p, double t_end, bac_err *err);
/* The view's half width (L_c); set it larger to show several pictures of
 * one frame size at one scale (movie --grid: the largest of the panels'). */
double bac_picture_half_width(const bac_picture *p);
void bac_picture_set_half_width(bac_picture *p, double half_w);

/* The speed colour scale (0 .. vmax, L_c/T), one for every frame of the
 * picture: the one set (bac_picture_set_color_max), else the period's,
 * computed once on the first call (or draw) after the view is set: the
 * largest of 0.6 x the peak speed of the frames at 16 evenly spaced
 * instants of the period (each frame's grid and view): within 1.4% of the
 * largest over 48 frames for N_lambda 0, 0.2, 0.6 and 1, where 8 instants
 * missed N_lambda 0's by 23% (its peak is brief). */
bac_status bac_picture_color_range(bac_picture *p, double *vmax, bac_err *err);
/* Fix the scale's top (L_c/T; > 0), e.g. the user's --color-max or the
 * largest of a grid's panels; <= 0: back to the period's. */
void bac_picture_set_color_max(bac_picture *p, double vmax);
/* The scale's top of the last draw (0 before any). */
double bac_picture_last_color_max(const bac_picture *p);

/* A panel's label, first in the upper band: "(a) N_lambda = 0" (copied;
 * NULL or "" none). */
void bac_picture_set_label(bac_picture *p, const char *label);

/* The colour bar's label of the speed, and of the key to the rods'
 * colours under it with --color-by force (the sliding force S_x). */
#define BAC_PICTURE_SPEED_LABEL "|u|\n(L_c/T)"
#define BAC_PICTURE_FORCE_LABEL "force\nS_x (mu\nL_c^2/T)"

/* What the view of the colony anchored above the wall frames (a free
 * colony's is always the box its rods sweep): COLONY (the default) the
 * box its rods sweep over the period, as large as the frame's free part
 * holds (the text's band above, the colour bar's column at the right, the
 * wall's strip below); FLOW that with a fifth of its size of fluid on each
 * side and above (the eddies of the mean flow whole). */
typedef enum { BAC_PICTURE_VIEW_COLONY, BAC_PICTURE_VIEW_FLOW } bac_picture_view;
/* Set it before bac_picture_fit (which a new picture has done for the
 * default). */
void bac_picture_set_view(bac_picture *p, bac_picture_view view);

/* The speed's colour bar label on the log scale (--color-scale log). */
#define BAC_PICTURE_SPEED_LOG_LABEL "|u|, log\n(L_c/T)"

/* The scale bar in micrometres (render --units): lc_metres the length L_c
 * in metres (N h); <= 0: in L_c, the default. Its length is 1, 2 or 5
 * times a power of ten of the unit, about a fifth of the view. */
void bac_picture_set_units(bac_picture *p, double lc_metres);

/* The speed on a logarithmic colour scale (on: 1): four decades, the top
 * the first decade at or above the period's peak speed (the linear
 * scale's top / 0.6) or at or above the top set (bac_picture_set_color_max:
 * --color-max, or a grid's largest peak); the colour bar's five ticks are
 * the decades, written 0.001 .. 10. Speeds below the lowest decade are
 * drawn as the low end. */
void bac_picture_set_color_log(bac_picture *p, int on);
/* The scale's bottom of the last draw: 0 on the linear scale, the lowest
 * decade on the log one (with bac_picture_last_color_max its top). */
double bac_picture_last_color_min(const bac_picture *p);

/* The VTK files' node grid (render --vtk-grid): nx x nz nodes (each >= 2)
 * over the frame's view; 0: the frame's own (one node per 6 pixels). */
void bac_picture_set_vtk_grid(bac_picture *p, int nx, int nz);

/* The picture's renderer (its pixels, text boxes, colour bar column). */
bac_renderer *bac_picture_renderer(bac_picture *p);

/* Draw the instant t (in T); times may be NULL. */
bac_status bac_picture_draw(bac_picture *p, double t, bac_picture_times *times, bac_err *err);

/* The period-averaged flow (docs/model.md section 10: the steady streaming of
 * the anchored colony; any colony in its own frame would need its motion
 * taken out, so this is for a body that does not move): the mean of the
 * velocity over the period's samples at every node (one solve each), its
 * speed and streamlines, the rods at t = 0. Where the rods pass during the
 * period the Eulerian mean mixes rod and fluid: for a held body that
 * region (each rod's stadium from its leftmost to its rightmost place,
 * 256 instants) is masked, drawn flat grey and said in the first line. */
bac_status bac_picture_mean_flow(bac_picture *p, bac_err *err);
/* The same as VTK XML (render --vtk --mean-flow): DIR/STEM.vts (the mean
 * velocity and its speed on the VTK grid, L_c/T; 0 below a wall),
 * STEM_rods.vtp (the rods at t = 0) and STEM_lines.vtp (the mean flow's
 * streamlines), written together or not at all. */
bac_status bac_picture_mean_flow_vtk(bac_picture *p, const char *dir, const char *stem,
                                     bac_err *err);

/* The instant t as VTK XML for ParaView (src/io/vtk.h), what a frame
 * shows: DIR/STEM.vts (the flow on the frame's node grid in the mid-plane
 * y = 0: velocity and speed, L_c/T), STEM_rods.vtp (each rod a segment,
 * L_c), STEM_blobs.vtp (the blobs and their forces, mu L_c^2/T) and
 * STEM_lines.vtp (the streamlines), written together or not at all. */
bac_status bac_picture_vtk(bac_picture *p, double t, const char *dir, const char *stem,
                           bac_err *err);

/* RGBA, top row first, width * height * 4; valid until the next draw. */
const unsigned char *bac_picture_pixels(const bac_picture *p);

/* Mirror-symmetric instants tm (the shape symmetric about the colony's
 * mid-plane) and centrally symmetric instants tc, in [0, 1) T (see
 * picture.c for the derivation from the sliding law). */
void bac_picture_symmetric_instants(const bac_scene *scene, double tm[2], double tc[2]);

/* The chronophotograph (docs/model.md section 8.3, the seed paper's figure 3):
 * snapshots of the colony at `instants` (1..64) evenly spaced phases of
 * the period and at its four symmetric instants, sorted by phase, snapshot
 * i taken at time t_i = phase_i + i periods (stride periods apart instead
 * when the colony moves less than a quarter of its reach in a period, at
 * most 8), so they lie along the path of the centre of mass (grey) and
 * each shows the shape at its phase. The lab frame is turned so that the
 * net displacement points right, and seen from a frame moving left at the
 * least speed V that keeps 4 px between any two snapshots' rods (snapshot
 * i moved right by V (t_i - t_0); V = 0 when they do not cross anyway),
 * said in the text. A light frame (white, for print); rods coloured by
 * the phase t/T (viridis, with the colour bar as the legend); the
 * mirror-symmetric snapshots marked by their mirror axis (red) and the
 * centrally symmetric ones by a black cross at their centre; each
 * snapshot labelled with its t/T ("(mirror)", "(central)" for the marked),
 * placed where it is nearest its own rods and clear of every rod, line and
 * other text; the title (with the quality when not standard), the legend
 * and the scene's parameters in the upper band, a scale bar in the lower
 * left. The view holds every snapshot. */
bac_status bac_picture_chrono(bac_picture *p, int instants, bac_err *err);

/* For a test of the chronophotograph: bac_picture_chrono, and which
 * snapshot covers each pixel, into owner (width * height bytes, top row
 * first): 0 none, j + 1 snapshot j (in phase order) alone, 255 two or more
 * (each snapshot's rods drawn alone in the figure's layout; a pixel not
 * white is covered). lab_frame 1: the snapshots at their lab-frame places,
 * no moving frame (the figure as it was, a control). The pixels and text
 * boxes are then the figure's. */
bac_status bac_picture_chrono_owners(bac_picture *p, int instants, int lab_frame,
                                     unsigned char *owner, bac_err *err);

/* The period the picture computed. */
const bac_period *bac_picture_period(const bac_picture *p);

#endif
