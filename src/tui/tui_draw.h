/*
 * tui_draw.h: the explorer's drawing primitives (tui_draw.c), shared by its
 * two screens: tui.c (a period, live) and tui_evolve_screen.c (the evolve
 * mode). Internal to src/tui; curses is included here, so only the screens
 * include this header (tui.h, the keys, text and workers stay curses-free).
 */
#ifndef BAC_TUI_DRAW_H
#define BAC_TUI_DRAW_H

#define NCURSES_WIDECHAR 1
#include <curses.h>

enum {
    PAIR_ROD = 1,
    PAIR_ROD1,
    PAIR_ROD2,
    PAIR_TRAIL,
    PAIR_OMEGA,
    PAIR_UZ,
    PAIR_TITLE,
    PAIR_ERROR,
    PAIR_GOOD,
    PAIR_WARN,
    PAIR_SELECT
};

typedef struct {
    int y, x, h, w;
} tui_rect;

/* Colours were started (init_colors in tui.c); else attributes only. */
extern int tui_colors_ok;

/* The attribute of a colour pair (0 without colours). */
attr_t tui_attr(int pair);

/* Print formatted UTF-8 text at (y, x), at most maxw columns. Returns the
 * columns written. */
int tui_put(int y, int x, int maxw, attr_t attr, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* A box with a title in its top border (and an optional note in the
 * bottom border, right-aligned). */
void tui_box(tui_rect r, const char *title, const char *note);

/* A braille canvas: w x h cells, 2 x 4 dots each; a dot's colour pair and
 * weight (1 bold, 2 dim, 0 normal) are its cell's. */
typedef struct {
    int w, h;           /* cells */
    unsigned char *bits;
    unsigned char *pair;
    unsigned char *bold;
} tui_canvas;

int tui_canvas_init(tui_canvas *c, int w, int h); /* 0, or -1 out of memory */
void tui_canvas_free(tui_canvas *c);
void tui_dot(tui_canvas *c, int px, int py, int pair, int bold);
/* A line between dot coordinates (clipped to a sane length). */
void tui_line(tui_canvas *c, double x0, double y0, double x1, double y1, int pair, int bold);
/* The canvas's cells onto the screen, its top left at (y, x). */
void tui_canvas_blit(const tui_canvas *c, int y, int x);

/* The evolve mode's panes (tui_evolve_screen.c): the path of the centre
 * from the side (x-z) or from above (top), with the blobs; the strip
 * charts of height and tilt against t; the current numbers; what is
 * integrated. */
struct tui_evo_snapshot; /* tui.h */
void tui_evo_draw_path(tui_rect r, const struct tui_evo_snapshot *sn, int top);
void tui_evo_draw_charts(tui_rect height, tui_rect tilt, const struct tui_evo_snapshot *sn);
void tui_evo_draw_now(tui_rect r, const struct tui_evo_snapshot *sn);
void tui_evo_draw_info(tui_rect r, const struct tui_evo_snapshot *sn);

#endif
