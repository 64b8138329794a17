/*
 * study_text.h: the texts of the studies over many periods that a command
 * prints and the API returns alike, so the two are the same bytes.
 */
#ifndef BAC_IO_STUDY_TEXT_H
#define BAC_IO_STUDY_TEXT_H

#include "model/scene.h"
#include "study/optimize.h"

/* `bacillaria optimize --format json`'s object (malloc'd, no final
 * newline; NULL on ENOMEM): nlambda_eta_max, eta_max, nlambda_speed_max,
 * U_swim_at_speed_max, evaluations, coarse_evaluations, nrods, aspect,
 * seconds, numbers to 17 digits. */
char *bac_optimum_json(const bac_scene *scene, const bac_optimum *o);

#endif
