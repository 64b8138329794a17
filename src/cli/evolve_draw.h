/*
 * evolve_draw.h: what `bacillaria evolve` draws and writes while it
 * integrates (docs/commands.md, evolve's --frames, --movie, --vtk): the
 * engine's frame callback (bac_evolve_opts.frame, evolve/evolve.h) at
 * every output time, the start included.
 *
 *   --frames DIR    DIR/frame_00000.png, ... one a row of trajectory.csv
 *                   (each written whole: a temporary and a rename)
 *   --movie F.mp4   the same pictures piped to ffmpeg as they are drawn
 *                   (raw RGBA on its standard input; H.264, yuv420p, fps
 *                   frames a second, the size padded to even), into a
 *                   temporary file beside F, checked whole (mp4_check.h)
 *                   and renamed over F at the end; a run that fails
 *                   leaves F as it was
 *   --vtk DIR       DIR/blobs_00000.vtp, ... (every blob, L_c, its body
 *                   from 1; its force when the frames carry forces),
 *                   DIR/tracers_00000.vtp, ... (with tracers) and the
 *                   series DIR/evolve.pvd: one result (io/output.h),
 *                   replacing the last as a whole at the end
 *
 * The pictures are render/evolve_picture.h's, drawn by the renderer
 * module, which is loaded only for --frames or --movie (--vtk alone
 * writes text and loads nothing). Everything is checked before the first
 * solve (bac_evolve_draw_open): the folders made and writable, the movie's
 * name and folder, ffmpeg on PATH, the module, the shaders. A write that
 * fails during the run stops it (BAC_EIO naming the path: exit status 2).
 * Prints the "wrote" lines at the end; errors through bac_cli_error.
 */
#ifndef BAC_CLI_EVOLVE_DRAW_H
#define BAC_CLI_EVOLVE_DRAW_H

#include "evolve/evolve.h"

typedef struct {
    const char *frames; /* --frames DIR, or NULL */
    const char *movie;  /* --movie FILE.mp4, or NULL */
    const char *vtk;    /* --vtk DIR, or NULL */
    int view;           /* bac_evolve_view: 0 perspective, 1 top, 2 side */
    int width, height;  /* --size */
    int fps;            /* --fps */
    int slice;          /* --flow-slice: the frames need the blob forces */
    const char *caption;
} bac_evolve_draw_opts;

typedef struct bac_evolve_draw bac_evolve_draw;

/* Is anything to be drawn or written? */
int bac_evolve_draw_wanted(const bac_evolve_draw_opts *o);

/* Check and prepare every output, load what draws: 0 and *out, or the
 * exit status (bac_cli_error has spoken; *out NULL). */
int bac_evolve_draw_open(const char *cmd, const bac_evolve_draw_opts *o, bac_evolve_draw **out);

/* The engine's frame callback (ctx the bac_evolve_draw). */
bac_status bac_evolve_draw_frame(void *ctx, const bac_evolve_frame *f, bac_err *err);

/* The end: ok 1, the movie finished and moved into place, the VTK series
 * committed, the "wrote" lines printed; ok 0 (the run failed), the movie
 * and the series abandoned, nothing replaced. Frees d (NULL: a no-op).
 * Returns the exit status. */
int bac_evolve_draw_close(const char *cmd, bac_evolve_draw *d, int ok);

/* Is prog an executable on PATH? (movie's ffmpeg and ffprobe too) */
int bac_cli_on_path(const char *prog);

#endif
