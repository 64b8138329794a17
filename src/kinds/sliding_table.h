/*
 * sliding_table.h: sliding given as data, one period of L_1..L_{N-1} at
 * times t_j (docs/model.md section 9), e.g. measured on video.
 *
 * A table holds rows samples, 0 <= t_0 < t_1 < ... < t_{rows-1} < 1 (in T),
 * and L[j * interfaces + n] = L_{n+1}(t_j) in h. The data close over the
 * period: a row at t = 1 in a file is the closing row, equal to the first
 * one (the reader checks it and drops it). The law "table"
 * (sliding_table.c) interpolates periodically: trigonometric interpolation
 * when the times are uniform (t_j = t_0 + j / rows to 1e-9), a periodic
 * cubic spline otherwise; the rates are the interpolant's derivative. The
 * solver's samples per period are the colony's rule, not the file's rows.
 *
 * Who frees a table: the data type and its ownership are model/sliding_data.h's
 * (bac_sliding_data: made once by bac_sliding_data_new, immutable after,
 * counted by bac_sliding_data_retain / bac_sliding_data_release). A scene
 * owns one reference to its sliding_table (src/model/scene.h: copies by
 * value borrow it, bac_scene_copy / bac_scene_clear take and drop one); the
 * law's instance here only borrows it from the scene it was made from.
 */
#ifndef BAC_SLIDING_TABLE_H
#define BAC_SLIDING_TABLE_H

#include <limits.h>

#include "core/bac_err.h"
#include "model/sliding_data.h"

/* The most rows sliding data may have: the colony's rule solves at least 4
 * samples a row (src/kinds/colony.c), and a period has at most 20000
 * samples (the scene's samples range), so more rows could not be resolved;
 * the readers refuse them (resample the data) as soon as they see one too
 * many, so that a huge file costs no more than this to refuse. */
#define BAC_SLIDING_ROWS_MAX 5000

/* Whether the times are uniform (to 1e-9 of a step). */
int bac_sliding_data_uniform(const bac_sliding_data *tab);

#endif
