/*
 * text.h: what the readers of small text formats share (scene files,
 * sliding data, tracks, --units): trim blanks in place, split at a
 * separator in place (neither allocates), and open a file that must be a
 * regular one.
 */
#ifndef BAC_TEXT_H
#define BAC_TEXT_H

#include <stdio.h>

#include "core/bac_err.h"

/* s without its leading and trailing white space (isspace), in place. */
char *bac_text_trim(char *s);

/* Split s at every sep into cells (at most cap stored, each trimmed);
 * returns the number of cells s has, which may exceed cap. */
int bac_text_split(char *s, char sep, char **cells, int cap);

/* path opened for reading into *out, which must be a regular file: opened
 * without blocking first (a FIFO would wait for a writer forever, a
 * device such as /dev/zero never ends), then checked. Errors name the
 * layer (what) and the path: "what: 'PATH' is not a regular file"
 * (BAC_EINPUT), "what: cannot read 'PATH': REASON" (cannot_open, the
 * caller's status for that). */
bac_status bac_text_open_regular(const char *path, const char *what, bac_status cannot_open,
                                 FILE **out, bac_err *err);

#endif
