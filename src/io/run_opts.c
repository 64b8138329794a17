/*
 * run_opts.c: the rows run and the library's API share (run_opts.h).
 */
#include "io/run_opts.h"

#include <float.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/units.h"
#include "model/scene.h"

const bac_param bac_sliding_rows[] = {
    {.name = "sliding", .metavar = "FILE", .type = BAC_PARAM_STR,
     .offset = offsetof(bac_sliding_opts, path),
     .help = "sliding data (sliding law table): CSV with a header\n"
             "t,L1,...,L{N-1} (it fixes N: no --nrods needed),\n"
             "one period of rows, t in periods\n"
             "(or seconds with --period), L in L_r (or h with\n"
             "--sliding-units h); interpolated periodically;\n"
             "a folder means its best_sliding.csv (a gait's\n"
             "--out DIR)"},
    {.name = "period", .metavar = "S", .type = BAC_PARAM_DOUBLE,
     .offset = offsetof(bac_sliding_opts, period), .min = 0, .min_open = 1, .max = DBL_MAX,
     .why = "(seconds)", .help = "the sliding data's period in seconds (t in s)"},
    {.name = "sliding-units", .type = BAC_PARAM_INT, .choices = "L_r|h", .max = 1,
     .offset = offsetof(bac_sliding_opts, units_h), .def_text = "L_r",
     .help = "the unit of the sliding data's L"},
    {0}};

bac_status bac_units_row_parse(const char *text, void *field, bac_err *err)
{
    return bac_units_parse(text, "--units", field, err);
}

bac_status bac_shard_row_parse(const char *text, void *field, bac_err *err)
{
    int *km = field;
    char *end;
    long k = strtol(text, &end, 10), m = 0;
    if (end != text && *end == '/')
        m = strtol(end + 1, &end, 10);
    if (*end || k < 1 || m < 1 || k > m || m > 100000)
        return bac_fail(err, BAC_EINPUT, "--shard must be K/M with 1 <= K <= M, got '%.40s'",
                        text);
    km[0] = (int)k;
    km[1] = (int)m;
    return BAC_OK;
}

bac_status bac_coarse_row_parse(const char *text, void *field, bac_err *err)
{
    int *quality = field;
    if (!strcmp(text, "same")) {
        *quality = -1;
        return BAC_OK;
    }
    bac_scene probe;
    bac_scene_defaults(&probe);
    if (bac_scene_set(&probe, bac_param_find("quality"), text, err)) {
        char why[BAC_ERR_LEN];
        snprintf(why, sizeof why, "%s", err->msg);
        return bac_fail(err, BAC_EINPUT, "--coarse-quality: %.400s (or same)", why);
    }
    *quality = probe.quality;
    return BAC_OK;
}
