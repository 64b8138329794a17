/*
 * render_gl.h: what the 3D view (render3d.c) shares of the renderer's GL
 * (render.c), inside src/render only: the context made current and
 * cleared with a depth buffer, the shader loader, the colormap's texture,
 * and the 2D passes (lines in pixels, the colour bar, the text) drawn
 * over what the GL holds, then the frame read back, and the scratch
 * buffers' growth. Not in the module's
 * table: no caller outside src/render sees it.
 */
#ifndef BAC_RENDER_GL_H
#define BAC_RENDER_GL_H

#include <stddef.h>

#include "core/bac_err.h"
#include "render/render.h"

/* Make r's context current, viewport the whole frame, clear colour (rgb)
 * and depth (to 1), blend straight alpha over. 0 if not current. */
int bac_render_gl_begin(bac_renderer *r, const float rgb[3]);

/* Make r's context current (before deleting GL objects); 0 if not. */
int bac_render_gl_current(bac_renderer *r);

/* The program of dir/base.vert and dir/base.frag (GLSL 330 core), or 0
 * with err naming the file (render.c's loader). */
unsigned bac_render_gl_program(const char *dir, const char *base, bac_err *err);

/* The colormap, an n x 1 RGB32F texture (linear between rows). */
unsigned bac_render_gl_colormap(const bac_renderer *r);

/* overlay's 2D passes over the frame as the GL holds it (no clear; depth
 * test off): its lines (in its view's coordinates: x0 = 0, x1 = width, z0
 * = 0, z1 = height makes them pixels from the lower left corner), the
 * colour bar, the scale bar; then the frame read back and overlay's text
 * put on it, as bac_render_draw ends. */
bac_status bac_render_gl_finish(bac_renderer *r, const bac_render_scene *overlay, bac_err *err);

/* Scratch *buf of *cap elements of elem bytes, grown to exactly need if it
 * holds fewer (so a steady stream of frames stops reallocating); 0 when out
 * of memory (*buf then kept). */
int bac_render_fit(void **buf, size_t *cap, size_t need, size_t elem);

#endif
