/*
 * api.h: a flat entry point into bacillaria for foreign callers (Python's
 * ctypes, other languages' FFIs): plain C strings in, plain C strings out,
 * no struct to lay out. It lives in libbacillaria.so (the shared library
 * of src/core, src/model and src/io) and is what python/bacillaria calls.
 *
 * bac_api_run is `bacillaria run --out DIR` without the folder: it starts
 * from the default scene, applies each parameter with bac_scene_set (so the
 * names, ranges and messages are those of the CLI's flags and the scene
 * files' keys: one table, src/model/scene.c), checks the scene
 * (bac_scene_layout), computes one period (bac_period_compute) and returns
 * the text run writes to DIR/summary.json (bac_summary_json_si) and to
 * DIR/timeseries.csv (bac_timeseries_csv), byte for byte the same numbers.
 * Two keys differ by nature: "wall_seconds" (a time) and run's "command",
 * which here is the `bacillaria run` command line that gives the same
 * numbers (e.g. "bacillaria run --nrods 8 --nlambda 0.6").
 *
 * params, one of:
 *   - NULL or blanks: the default scene;
 *   - "key=value,key=value,...": a key is a parameter's name ('_' may
 *     stand for '-': blob_radius), a value its text as on the command line
 *     ("0.6", "auto", "rings", "1:1:0,2:0.3:45"); a key alone is the flag
 *     given alone ("wall" is "wall=on"). A ',' starts the next pair only
 *     where a name follows (a letter first, then letters, digits, '-' or
 *     '_', then '=', ',' or the end), so a waveform's own commas stay in its
 *     value. Blanks around keys and values are dropped;
 *   - a JSON object {"nrods": 8, "nlambda": 0.6, "wall": true}: strings as
 *     texts, numbers as their shortest round-trip text (so a double arrives
 *     exactly), true "on", false "off", null "auto".
 * Later keys override earlier ones, as flags do. Besides the scene
 * parameters (bacillaria run --help lists them) two of run's flags:
 *   threads  threads of the period (default: OMP_NUM_THREADS or all cores;
 *            the numbers do not depend on it)
 *   units    "mu=PA_S,h=M,period=S": the summary's "si" object, as --units
 * Not here: --scene and --sliding files (read them with src/io and call
 * bac_period_compute), --track, forces.csv and path.csv.
 *
 * Returns a bac_status (0 BAC_OK; BAC_EINPUT for bad parameters, BAC_ENUM
 * for a numerical failure, BAC_ENOMEM). On BAC_OK *summary_json and
 * *timeseries_csv (either pointer may be NULL: not wanted) are malloc'd
 * NUL-terminated texts that the caller releases with bac_api_free; on an
 * error both are NULL and errmsg (cap bytes; may be NULL) holds one line
 * naming the parameter and the value, e.g. "nrods must be >= 2, got 1",
 * "unknown parameter 'nrod'". Nothing prints. Calls from several threads
 * at once are not tested, so not promised; the Python module holds a lock
 * around each call.
 */
#ifndef BAC_API_H
#define BAC_API_H

#include <stddef.h>

int bac_api_run(const char *params, char **summary_json, char **timeseries_csv, char *errmsg,
                size_t cap);

/* Release a text returned by this API; NULL is a no-op. */
void bac_api_free(char *text);

/* The library's version, "0.1.0" (static storage). */
const char *bac_api_version(void);

/* The parameter table as a JSON array (malloc'd, bac_api_free), one object
 * a parameter: name, unit, type ("int", "double", "waveform"), min, max,
 * min_open, max_open, default (a number, or the text for words and
 * waveforms; "auto" for the layout's automatic values), choices (or null),
 * help. NULL on ENOMEM. */
char *bac_api_params(void);

#endif
