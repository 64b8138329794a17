/*
 * sliding_file.h: sliding data from a CSV file (docs/model.md section 9), for
 * the sliding law "table" (src/kinds/sliding_table.h).
 *
 * Format: a header t,L1,...,L{N-1} (N = nrods; blanks around names
 * allowed), then one row per instant of one period: t in units of the
 * period, in [0, 1] (or in seconds, in [0, period], when a period in
 * seconds is given), strictly increasing; L in units of L_r (or of h).
 * The header fixes N: bac_sliding_file_read_for takes it from there. Data
 * whose t runs past 1 without a period in seconds are refused with the
 * advice to give one (--period S, or period = S in [sliding]).
 * A last row at t = the period is the closing row: it must equal the first
 * row (to 1e-9 of the largest |L|) and is dropped. Without one, the data
 * must still close: for every interface the step from the last row back to
 * the first may be at most 4 times its largest step between rows. Every |L_n| < L_r
 * (neighbouring cells keep overlapping), at least 4 rows.
 *
 * A folder given as the path stands for the gait file in it,
 * FOLDER/best_sliding.csv (what `bacillaria gait --out FOLDER` writes); a
 * folder without one is an error naming the folder. Messages about the
 * data then name FOLDER/best_sliding.csv.
 *
 * Every problem is BAC_EINPUT with "file:line: what, the value"; nothing
 * is returned from a file that failed. *out is a new table
 * (bac_sliding_data_new, src/model/sliding.h) whose one reference is the
 * caller's: hand it to a scene (bac_scene_take_sliding) or drop it
 * (bac_sliding_data_release). A file's table records how it was read
 * (its from: path, period_s, aspect, units_h).
 */
#ifndef BAC_SLIDING_FILE_H
#define BAC_SLIDING_FILE_H

#include "core/bac_err.h"
#include "model/scene.h"
#include "kinds/sliding_table.h"

#define BAC_SLIDING_GAIT_FILE "best_sliding.csv" /* in a gait's --out folder */

/* period_s > 0: t in seconds over that period; 0: t in periods. units_h:
 * L in h (else in L_r = aspect h). */
bac_status bac_sliding_file_read(const char *path, int nrods, double aspect, double period_s,
                                 int units_h, bac_sliding_data **out, bac_err *err);

/* The same data given as numbers (a program's own, Python's array through
 * src/api/api.h): rows x cols values, row-major, each row t, L1..L{N-1}
 * with N = cols the number of rods, in the units of a file (t in periods,
 * or in seconds over period_s > 0; L in L_r, or in h with units_h). The
 * same checks as a file's rows (a closing row, the wrap, |L_n| < L_r, at
 * least 4 rows), and every value finite; messages name the row as
 * "sliding data[j]" (j from 0). The table's source is "array", its
 * from.path ""; *out as a file's (the caller's reference). */
bac_status bac_sliding_data_from_array(const double *v, int rows, int cols, double aspect,
                                       double period_s, int units_h,
                                       bac_sliding_data **out, bac_err *err);

/* The N the file's header fixes (t,L1,...,L{N-1}: N columns), so that N
 * need not be given again: the header checked as the reader checks it, a
 * folder standing for its best_sliding.csv. */
bac_status bac_sliding_file_nrods(const char *path, int *nrods, bac_err *err);

/* Sliding data read for a scene: N from the header (a given nrods that
 * differs is refused: "nrods 6 conflicts with FILE, whose header
 * t,L1,...,L7 fixes N = 8"), then the data for the scene's aspect. The
 * scene's nrods becomes the header's; *out as bac_sliding_file_read. */
bac_status bac_sliding_file_read_for(const char *path, bac_scene *scene, double period_s,
                                     int units_h, bac_sliding_data **out, bac_err *err);

#endif
