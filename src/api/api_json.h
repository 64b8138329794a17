/*
 * api_json.h: what the API's entries share in reading their JSON objects
 * (src/api/api.c, api_gait.c, api_study.c). Not installed.
 */
#ifndef BAC_API_JSON_H
#define BAC_API_JSON_H

#include <jansson.h>

#include "core/bac_err.h"

/* A JSON value as the text of its flag: strings as they are, numbers in
 * their shortest exact form (into num), true "on", false "off", null
 * "auto"; an array or object is BAC_EINPUT naming key. */
bac_status bac_api_value_text(const char *key, const json_t *v, char num[64], const char **text,
                              bac_err *err);

/* A JSON array of numbers as their shortest exact forms joined by ',' into
 * buf (cap bytes): [8, 10.5] "8,10.5" (a sweep's list, an evolve centre).
 * BAC_EINPUT naming key for an empty array, an element that is not a
 * number ("key[2]: not a number") or a text longer than cap. */
bac_status bac_api_numbers_text(const char *key, const json_t *v, char *buf, size_t cap,
                                bac_err *err);

#endif
