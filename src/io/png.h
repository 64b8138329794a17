/*
 * png.h: 8-bit RGBA PNG files with libpng (Debian libpng-dev).
 *
 * Writing encodes the whole image in memory, then hands the bytes to
 * bac_out_write_atomic (src/io/output.h): a temporary file beside the
 * target, flushed, renamed over it, so a reader never sees half a PNG and an
 * interrupted write never destroys the previous file. Reading is for tests
 * and tools that check what was written; it accepts any PNG libpng reads
 * (palette, grey, 16-bit) and converts it to 8-bit RGBA.
 *
 * Pixels are width * height * 4 bytes, RGBA, top row first, no padding.
 * Nothing here prints; errors come back in a bac_err naming the file.
 */
#ifndef BAC_PNG_H
#define BAC_PNG_H

#include "core/bac_err.h"

/* Write rgba (width x height, each >= 1) to path atomically. BAC_EINPUT for a
 * bad size, BAC_EIO when the file cannot be written, BAC_ENOMEM. */
bac_status bac_png_write_rgba(const char *path, int width, int height,
                              const unsigned char *rgba, bac_err *err);

/* The same written straight to path, no temporary file beside it: for
 * files in a private folder that nothing reads before they are whole (a
 * movie's frames, whose names alone then say what to remove). */
bac_status bac_png_write_rgba_in_place(const char *path, int width, int height,
                                       const unsigned char *rgba, bac_err *err);

/* Read path into *rgba (malloc'd, caller frees) and its size into *width,
 * *height. BAC_EIO when the file cannot be read or is not a PNG. */
bac_status bac_png_read_rgba(const char *path, int *width, int *height,
                             unsigned char **rgba, bac_err *err);

#endif
