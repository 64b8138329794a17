/*
 * study_text.h: the texts of the studies over many periods that a command
 * prints and the API returns alike, so the two are the same bytes.
 */
#ifndef BAC_IO_STUDY_TEXT_H
#define BAC_IO_STUDY_TEXT_H

#include <jansson.h>

#include "model/scene.h"
#include "study/gait_search.h"
#include "study/optimize.h"

/* `bacillaria optimize --format json`'s object (malloc'd, no final
 * newline; NULL on ENOMEM): nlambda_eta_max, eta_max, nlambda_speed_max,
 * U_swim_at_speed_max, evaluations, coarse_evaluations, nrods, aspect,
 * seconds, numbers to 17 digits. */
char *bac_optimum_json(const bac_scene *scene, const bac_optimum *o);

/* gait.json's object for a finished search r with options o (the caller
 * dumps and frees it): family, harmonics, objective, baseline,
 * baseline_nlambda, best, best_again_from_file (only when again is not
 * NULL: the best's objective run again from the written sliding file),
 * gain (null when the baseline is 0), with pareto the front's and the
 * sine's extremes, parameters, the counts, starts, seconds and the sliding
 * file's name. `bacillaria gait` writes it; bac_api_gait returns it with
 * the evaluations and curves added. NULL on ENOMEM. */
json_t *bac_gait_json(const bac_gait_result *r, const bac_gait_search_opts *o,
                      const double *again);

#endif
