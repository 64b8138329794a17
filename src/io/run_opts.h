/*
 * run_opts.h: the flags of `bacillaria run` that the library's API takes
 * as keys too (src/api/api.c: threads, units, period, sliding_units), as
 * rows (src/core/param.h), so the command line and the API parse and
 * check them alike and say the same message ("period must be > 0
 * (seconds), got -1"; run says it after "--period: ").
 *
 * The sliding data's rows are one table, bac_sliding_rows, with offsets
 * into bac_sliding_opts: the command line's parser reads --sliding FILE,
 * --period S and --sliding-units L_r|h through it (src/cli/cli_opts.c,
 * after every command's own rows and the scene's), and --help prints them
 * from it; the API reads period and sliding_units through the same rows
 * (its sliding data are an array, not a FILE). threads and units sit in
 * each command's own table, where their offsets are: BAC_ROW_THREADS and
 * BAC_ROW_UNITS are the rows' fields but the offset and the help (which
 * says what the command does with them). The studies' flags that the
 * API's sweep and optimize take (src/api/api_study.c: shard, tol,
 * coarse-quality) are rows' fields the same way (BAC_ROW_SHARD, ...).
 */
#ifndef BAC_RUN_OPTS_H
#define BAC_RUN_OPTS_H

#include "core/bac_err.h"
#include "core/param.h"

/* The sliding data's options: the file (NULL: none), its period in s (0:
 * t in periods) and whether its L are in h (else L_r). */
typedef struct {
    const char *path;
    double period;
    int units_h;
} bac_sliding_opts;

/* sliding FILE, period S, sliding-units L_r|h; a row with name NULL ends. */
extern const bac_param bac_sliding_rows[];

/* The threads of a period (bac_period_opts.threads): 1 to 1024. */
#define BAC_ROW_THREADS .name = "threads", .metavar = "T", .type = BAC_PARAM_INT, .min = 1, .max = 1024

/* "mu=PA_S,h=M,period=S" into a bac_units (src/io/units.h). */
bac_status bac_units_row_parse(const char *text, void *field, bac_err *err);
#define BAC_ROW_UNITS                                                                              \
    .name = "units", .metavar = "mu=PA_S,h=M,period=S", .type = BAC_PARAM_CUSTOM,                  \
    .parse = bac_units_row_parse

/* --shard K/M, 1 <= K <= M <= 100000, into int[2] (K, M). */
bac_status bac_shard_row_parse(const char *text, void *field, bac_err *err);
#define BAC_ROW_SHARD                                                                              \
    .name = "shard", .metavar = "K/M", .type = BAC_PARAM_CUSTOM, .parse = bac_shard_row_parse,    \
    .def_text = "1/1"

/* optimize's tolerance on N_lambda, relative: (0, 0.5]. */
#define BAC_ROW_TOL                                                                                \
    .name = "tol", .metavar = "REL", .type = BAC_PARAM_DOUBLE, .min = 0, .max = 0.5, .min_open = 1

/* --coarse-quality: a word of the scene's quality row, or same (-1: the
 * scene's own), into an int. */
bac_status bac_coarse_row_parse(const char *text, void *field, bac_err *err);
#define BAC_ROW_COARSE_QUALITY                                                                     \
    .name = "coarse-quality", .metavar = "preview|standard|fine|same", .type = BAC_PARAM_CUSTOM,  \
    .parse = bac_coarse_row_parse

#endif
