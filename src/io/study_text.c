/*
 * study_text.c: the texts of the studies (see study_text.h).
 */
#include "io/study_text.h"

#include <jansson.h>

char *bac_optimum_json(const bac_scene *scene, const bac_optimum *o)
{
    json_t *j = json_object();
    json_object_set_new(j, "nlambda_eta_max", json_real(o->nlambda_eta_max));
    json_object_set_new(j, "eta_max", json_real(o->eta_max));
    json_object_set_new(j, "nlambda_speed_max", json_real(o->nlambda_speed_max));
    json_object_set_new(j, "U_swim_at_speed_max", json_real(o->U_swim_at_speed_max));
    json_object_set_new(j, "evaluations", json_integer(o->evaluations));
    json_object_set_new(j, "coarse_evaluations", json_integer(o->coarse_evaluations));
    json_object_set_new(j, "nrods", json_integer(scene->nrods));
    json_object_set_new(j, "aspect", json_real(scene->aspect));
    json_object_set_new(j, "seconds", json_real(o->seconds_coarse + o->seconds_refine));
    char *t = json_dumps(j, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    json_decref(j);
    return t;
}
