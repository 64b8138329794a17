/*
 * text.h: text for the frames, rasterised with FreeType from a packaged
 * TrueType font (DejaVu Sans, Debian fonts-dejavu-core) and composited on
 * the CPU onto an RGBA image (top row first), after the GL has drawn and
 * the frame has been read back.
 *
 * Why on the CPU and not as an alpha texture in the GL: a frame carries a
 * few dozen short strings (some hundred glyphs); FreeType's 8-bit coverage
 * bitmaps blended straight into the read-back pixels cost well under a
 * millisecond, need no glyph atlas, no fourth shader program and no texture
 * upload per string, land on exact pixels (no resampling blur), and the
 * boxes they cover are known exactly on the CPU, which is what the camera
 * test checks rods against.
 *
 * The font: $BAC_FONT if set, else DejaVuSans.ttf in the usual folders
 * (/usr/share/fonts/truetype/dejavu first). Missing: BAC_EINPUT with words
 * naming the package. Text is ASCII (other bytes are drawn as '?').
 *
 * Ownership: bac_font_open allocates; bac_font_free releases (NULL is a
 * no-op). One font per renderer, one thread at a time.
 */
#ifndef BAC_TEXT_H
#define BAC_TEXT_H

#include "core/bac_err.h"

typedef struct bac_font bac_font;

/* *out NULL on failure. */
bac_status bac_font_open(bac_font **out, bac_err *err);
void bac_font_free(bac_font *f);

/* The path of the font file opened. */
const char *bac_font_path(const bac_font *f);

/* The box of s at px pixels (the em size): its advance width, and the
 * line's ascent and descent (the font's, not the string's, so lines of one
 * size line up). Pixels. */
void bac_font_measure(bac_font *f, int px, const char *s, int *width, int *ascent,
                      int *descent);

/* Draw s at px pixels with its baseline at row `baseline` starting at column
 * x, ink rgb (0..255) over the image; halo non-NULL: a one-pixel outline in
 * that colour first (legible over any background). Clipped to the image. */
void bac_font_draw(bac_font *f, int px, const char *s, unsigned char *rgba, int W, int H,
                   int x, int baseline, const unsigned char ink[3], const unsigned char *halo);

#endif
