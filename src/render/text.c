/*
 * text.c: FreeType text composited onto RGBA pixels, see text.h.
 */
#include "render/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

struct bac_font {
    FT_Library lib;
    FT_Face face;
    int px; /* the size set on the face, 0 none yet */
    char path[1024];
};

/* Where Debian (fonts-dejavu-core), Arch and a local install put it. */
static const char *const font_dirs[] = {
    "/usr/share/fonts/truetype/dejavu", "/usr/share/fonts/TTF", "/usr/share/fonts/dejavu",
    "/usr/local/share/fonts", "/usr/share/fonts/truetype"};

bac_status bac_font_open(bac_font **out, bac_err *err)
{
    *out = NULL;
    bac_font *f = calloc(1, sizeof *f);
    if (!f)
        return bac_fail(err, BAC_ENOMEM, "render: out of memory for the font");
    const char *env = getenv("BAC_FONT");
    if (env && *env) {
        snprintf(f->path, sizeof f->path, "%s", env);
        if (access(f->path, R_OK) != 0) {
            free(f);
            return bac_fail(err, BAC_EINPUT, "render: no font at BAC_FONT='%s'", env);
        }
    } else {
        int found = 0;
        for (size_t i = 0; i < sizeof font_dirs / sizeof font_dirs[0] && !found; i++) {
            snprintf(f->path, sizeof f->path, "%s/DejaVuSans.ttf", font_dirs[i]);
            found = access(f->path, R_OK) == 0;
        }
        if (!found) {
            free(f);
            return bac_fail(err, BAC_EINPUT, "render: font DejaVuSans.ttf not found in "
                                             "/usr/share/fonts/truetype/dejavu (install the "
                                             "Debian package fonts-dejavu-core, or set "
                                             "BAC_FONT to a .ttf)");
        }
    }
    if (FT_Init_FreeType(&f->lib)) {
        free(f);
        return bac_fail(err, BAC_EIO, "render: FreeType does not start");
    }
    if (FT_New_Face(f->lib, f->path, 0, &f->face)) {
        bac_status st = bac_fail(err, BAC_EINPUT, "render: FreeType cannot read the font "
                                 "'%s'", f->path);
        FT_Done_FreeType(f->lib);
        free(f);
        return st;
    }
    *out = f;
    return BAC_OK;
}

void bac_font_free(bac_font *f)
{
    if (!f)
        return;
    FT_Done_Face(f->face);
    FT_Done_FreeType(f->lib);
    free(f);
}

const char *bac_font_path(const bac_font *f) { return f->path; }

static void set_size(bac_font *f, int px)
{
    if (px < 4)
        px = 4;
    if (f->px != px) {
        FT_Set_Pixel_Sizes(f->face, 0, (FT_UInt)px);
        f->px = px;
    }
}

static FT_ULong code_of(unsigned char c) { return c >= 32 && c < 127 ? c : '?'; }

void bac_font_measure(bac_font *f, int px, const char *s, int *width, int *ascent,
                      int *descent)
{
    set_size(f, px);
    long adv = 0;
    for (const unsigned char *p = (const unsigned char *)s; *p; p++)
        if (!FT_Load_Char(f->face, code_of(*p), FT_LOAD_DEFAULT))
            adv += f->face->glyph->advance.x;
    FT_Size_Metrics *m = &f->face->size->metrics;
    *width = (int)((adv + 63) >> 6);
    *ascent = (int)((m->ascender + 63) >> 6);
    *descent = (int)((-m->descender + 63) >> 6);
}

/* Blend coverage a (0..255) of colour c into pixel p. */
static void blend(unsigned char *p, int a, const unsigned char c[3])
{
    for (int k = 0; k < 3; k++)
        p[k] = (unsigned char)((p[k] * (255 - a) + c[k] * a + 127) / 255);
}

static void put_bitmap(const FT_Bitmap *b, int left, int top, unsigned char *rgba, int W,
                       int H, const unsigned char c[3], int dx, int dy)
{
    for (unsigned r = 0; r < b->rows; r++) {
        int y = top + (int)r + dy;
        if (y < 0 || y >= H)
            continue;
        const unsigned char *row = b->buffer + (long)r * b->pitch;
        for (unsigned q = 0; q < b->width; q++) {
            int x = left + (int)q + dx, a = row[q];
            if (a && x >= 0 && x < W)
                blend(rgba + ((size_t)y * W + x) * 4, a, c);
        }
    }
}

void bac_font_draw(bac_font *f, int px, const char *s, unsigned char *rgba, int W, int H,
                   int x, int baseline, const unsigned char ink[3], const unsigned char *halo)
{
    set_size(f, px);
    for (int pass = halo ? 0 : 1; pass < 2; pass++) {
        long pen = (long)x << 6;
        for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
            if (FT_Load_Char(f->face, code_of(*p), FT_LOAD_RENDER))
                continue;
            FT_GlyphSlot g = f->face->glyph;
            int left = (int)(pen >> 6) + g->bitmap_left, top = baseline - g->bitmap_top;
            if (pass == 0) {
                for (int dy = -1; dy <= 1; dy++)
                    for (int dx = -1; dx <= 1; dx++)
                        if (dx || dy)
                            put_bitmap(&g->bitmap, left, top, rgba, W, H, halo, dx, dy);
            } else {
                put_bitmap(&g->bitmap, left, top, rgba, W, H, ink, 0, 0);
            }
            pen += g->advance.x;
        }
    }
}
