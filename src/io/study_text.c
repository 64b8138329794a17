/*
 * study_text.c: the texts of the studies (see study_text.h).
 */
#include "io/study_text.h"

#include <jansson.h>

#include "io/sliding_file.h"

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
    json_object_set_new(j, "aspect", json_real(bac_rods_of(scene)->aspect));
    json_object_set_new(j, "seconds", json_real(o->seconds_coarse + o->seconds_refine));
    char *t = json_dumps(j, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    json_decref(j);
    return t;
}

/* The pareto search's extremes: the front's and the sine's. */
static void gait_pareto_json(json_t *j, const bac_gait_result *r)
{
    const bac_gait_baseline *bl = &r->base;
    json_object_set_new(j, "front_members", json_integer(r->nfront));
    json_object_set_new(j, "sine_eta_max", json_real(bl->eta_max));
    json_object_set_new(j, "sine_nlambda_eta_max", json_real(bl->nl_eta));
    json_object_set_new(j, "sine_speed_max", json_real(bl->speed_max));
    json_object_set_new(j, "sine_nlambda_speed_max", json_real(bl->nl_speed));
    json_object_set_new(j, "speed_max", json_real(r->umax));
    json_object_set_new(j, "speed_gain", json_real(r->umax / bl->speed_max));
}

json_t *bac_gait_json(const bac_gait_result *r, const bac_gait_search_opts *o,
                      const double *again)
{
    const bac_gait_baseline *bl = &r->base;
    char fw[16], ow[16];
    int harm = o->family == BAC_GAIT_HARMONICS || o->family == BAC_GAIT_INTERFACES;
    int has_gain;
    double base = bac_gait_baseline_of(r, o, &has_gain);
    json_t *j = json_object(), *xa = json_array();
    if (!j || !xa) {
        json_decref(j);
        json_decref(xa);
        return NULL;
    }
    for (int i = 0; i < r->nparams; i++)
        json_array_append_new(xa, json_real(r->x[(size_t)r->ibest * (size_t)r->nparams + i]));
    json_object_set_new(j, "family",
                        json_string(bac_choice_word(BAC_GAIT_FAMILIES, o->family, fw, sizeof fw)));
    json_object_set_new(j, "harmonics", json_integer(harm ? o->harmonics : 1));
    if (o->pareto)
        snprintf(ow, sizeof ow, "pareto");
    else
        bac_choice_word(BAC_GAIT_OBJECTIVES, o->objective, ow, sizeof ow);
    json_object_set_new(j, "objective", json_string(ow));
    json_object_set_new(j, "baseline", json_real(base));
    json_object_set_new(j, "baseline_nlambda", json_real(o->pareto ? bl->nl_eta : bl->nlambda));
    json_object_set_new(j, "best", json_real(r->best));
    if (again)
        json_object_set_new(j, "best_again_from_file", json_real(*again));
    json_object_set_new(j, "gain", has_gain ? json_real(r->best / base) : json_null());
    if (o->pareto)
        gait_pareto_json(j, r);
    json_object_set_new(j, "parameters", xa);
    json_object_set_new(j, "evaluation_of_best", json_integer(r->ibest + 1));
    json_object_set_new(j, "evaluations", json_integer(r->n));
    json_object_set_new(j, "evaluations_replayed", json_integer(r->replayed));
    json_object_set_new(j, "evaluations_checked", json_integer(r->ncheck));
    json_object_set_new(j, "checked_max_relative", json_real(r->check_max));
    json_object_set_new(j, "starts", json_integer(o->starts));
    json_object_set_new(j, "seconds", json_real(r->seconds));
    json_object_set_new(j, "sliding_file", json_string(BAC_SLIDING_GAIT_FILE));
    return j;
}
