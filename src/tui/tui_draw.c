/*
 * tui_draw.c: the drawing primitives of the explorer's screens (tui_draw.h):
 * text at a place, boxes with titles, a braille canvas. Used by tui.c (the
 * period explorer) and tui_evolve_screen.c (the evolve mode); with them the
 * only files of bacillaria that include curses.
 */
#include "tui/tui_draw.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <wchar.h>

int tui_colors_ok;

attr_t tui_attr(int pair)
{
    return tui_colors_ok ? (attr_t)COLOR_PAIR(pair) : 0;
}

/* ---- text ---- */

/* Display width of the first n wide chars. */
static int wwidth(const wchar_t *w, int n)
{
    int c = 0;
    for (int i = 0; i < n && w[i]; i++) {
        int d = wcwidth(w[i]);
        c += d > 0 ? d : 0;
    }
    return c;
}

int tui_put(int y, int x, int maxw, attr_t attr, const char *fmt, ...)
{
    if (maxw <= 0 || y < 0 || y >= LINES || x < 0 || x >= COLS)
        return 0;
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    wchar_t w[1024];
    size_t n = mbstowcs(w, buf, 1023);
    if (n == (size_t)-1) {
        /* not valid in this locale: show it byte by byte */
        for (n = 0; buf[n] && n < 1023; n++)
            w[n] = (unsigned char)buf[n] < 128 ? (wchar_t)buf[n] : L'?';
    }
    w[n] = 0;
    if (maxw > COLS - x)
        maxw = COLS - x;
    int cols = 0, len = 0;
    while (w[len]) {
        int d = wcwidth(w[len]);
        if (d < 0)
            d = 0;
        if (cols + d > maxw)
            break;
        cols += d;
        len++;
    }
    attron(attr);
    mvaddnwstr(y, x, w, len);
    attroff(attr);
    return cols;
}

/* A box with a title in its top border (and an optional note in the
 * bottom border, right-aligned). */
void tui_box(tui_rect r, const char *title, const char *note)
{
    if (r.w < 2 || r.h < 2)
        return;
    attr_t a = tui_attr(PAIR_TITLE);
    attron(a);
    for (int x = 1; x < r.w - 1; x++) {
        mvaddstr(r.y, r.x + x, "─");
        mvaddstr(r.y + r.h - 1, r.x + x, "─");
    }
    for (int y = 1; y < r.h - 1; y++) {
        mvaddstr(r.y + y, r.x, "│");
        mvaddstr(r.y + y, r.x + r.w - 1, "│");
    }
    mvaddstr(r.y, r.x, "┌");
    mvaddstr(r.y, r.x + r.w - 1, "┐");
    mvaddstr(r.y + r.h - 1, r.x, "└");
    mvaddstr(r.y + r.h - 1, r.x + r.w - 1, "┘");
    attroff(a);
    if (title && *title)
        tui_put(r.y, r.x + 2, r.w - 4, A_BOLD, " %s ", title);
    if (note && *note) {
        wchar_t w[256];
        size_t n = mbstowcs(w, note, 255);
        int cols = n == (size_t)-1 ? (int)strlen(note) : wwidth(w, (int)n);
        int x = r.x + r.w - 3 - cols;
        if (x < r.x + 2)
            x = r.x + 2;
        tui_put(r.y + r.h - 1, x - 1, r.w - 4, 0, " %s ", note);
    }
}

/* ---- braille canvas: 2 x 4 dots a cell ---- */

int tui_canvas_init(tui_canvas *c, int w, int h)
{
    c->w = w > 0 ? w : 0;
    c->h = h > 0 ? h : 0;
    size_t n = (size_t)c->w * c->h;
    c->bits = calloc(n ? n : 1, 3);
    if (!c->bits)
        return -1;
    c->pair = c->bits + (n ? n : 1);
    c->bold = c->pair + (n ? n : 1);
    return 0;
}

void tui_canvas_free(tui_canvas *c)
{
    free(c->bits);
    c->bits = NULL;
}

void tui_dot(tui_canvas *c, int px, int py, int pair, int bold)
{
    if (px < 0 || py < 0 || px >= 2 * c->w || py >= 4 * c->h)
        return;
    static const unsigned char bit[2][4] = {{0x01, 0x02, 0x04, 0x40}, {0x08, 0x10, 0x20, 0x80}};
    size_t i = (size_t)(py / 4) * c->w + px / 2;
    c->bits[i] |= bit[px % 2][py % 4];
    c->pair[i] = (unsigned char)pair;
    c->bold[i] = (unsigned char)bold;
}

/* A line between dot coordinates (clipped to a sane length). */
void tui_line(tui_canvas *c, double x0, double y0, double x1, double y1, int pair, int bold)
{
    if (!isfinite(x0) || !isfinite(y0) || !isfinite(x1) || !isfinite(y1))
        return;
    double dx = x1 - x0, dy = y1 - y0;
    double len = fmax(fabs(dx), fabs(dy));
    if (len > 4.0 * (c->w * 2 + c->h * 4))
        return; /* far off the tui_canvas */
    int n = (int)ceil(len);
    if (n < 1)
        n = 1;
    for (int i = 0; i <= n; i++) {
        double t = (double)i / n;
        tui_dot(c, (int)lround(x0 + t * dx), (int)lround(y0 + t * dy), pair, bold);
    }
}

void tui_canvas_blit(const tui_canvas *c, int y, int x)
{
    for (int r = 0; r < c->h; r++)
        for (int q = 0; q < c->w; q++) {
            size_t i = (size_t)r * c->w + q;
            if (!c->bits[i])
                continue;
            wchar_t wc[2] = {(wchar_t)(0x2800 + c->bits[i]), 0};
            cchar_t cc;
            attr_t a = c->bold[i] == 1 ? A_BOLD : c->bold[i] == 2 ? A_DIM : A_NORMAL;
            setcchar(&cc, wc, a, tui_colors_ok ? (short)c->pair[i] : 0, NULL);
            mvadd_wch(y + r, x + q, &cc);
        }
}
