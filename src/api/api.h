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
 * parameters (bacillaria run --help lists them) four of run's flags:
 *   threads  threads of the period (default: OMP_NUM_THREADS or all cores;
 *            the numbers do not depend on it)
 *   units    "mu=PA_S,h=M,period=S": the summary's "si" object, as --units
 *            (in the JSON form: in the list form its commas start pairs)
 *   period, sliding_units   the units of sliding data (bac_api_period_new's
 *            array), as --period S and --sliding-units L_r|h
 * Not here: --scene files (read them with src/io and call
 * bac_period_compute), --track and path.csv.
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

/*
 * A computed period held for more questions (plan, then ask: the texts,
 * the flow at any instant), for Python's bacillaria.run and its Result.
 *
 * bac_api_period_new: params as bac_api_run's; sliding (NULL: none) the
 * sliding data as numbers, rows x cols doubles row-major, each row
 * t, L1..L{N-1} exactly as a --sliding file's rows (t in T, or in seconds
 * with the key period=S; L in L_r, or in h with sliding_units=h), checked
 * as a file is (src/io/sliding_file.h: bac_sliding_data_from_array; a
 * message names the row, "sliding data[3]: t = 0.2 does not increase
 * (the row before: 0.25)"). The colony then slides by the law "table", and
 * nrods is cols (a different nrods among params is refused); the record's
 * command says --sliding 'ARRAY(rowsxcols)'. The same data through a file
 * give the same numbers bit for bit (tests/test_api.c). Returns a
 * bac_status; on BAC_OK *out is the handle (free it with
 * bac_api_period_free; NULL is a no-op), else *out is NULL and errmsg has
 * the line.
 *
 * bac_api_period_texts: what `bacillaria run --out DIR` writes, as
 * bac_api_run returns it, and DIR/forces.csv (the forces between cells:
 * t,interface,S_x,S_z,M, one row a sample and interface; docs/commands.md
 * "forces.csv"): *forces_csv is NULL for a body without rods (the
 * flagellum), and so is any output given as NULL. Free each with
 * bac_api_free.
 *
 * bac_api_flow: the fluid velocity u (3 npts doubles, L_c/T) at npts
 * points pts (3 each, x y z, L_c) at time t (T, any t >= 0) of the
 * period: one solve at t, then the tracer velocity of the body's kernel
 * (src/flow/flow.h: bac_flow_velocity; RPY, or Blake's images above the
 * wall) from the blob forces, exactly as `bacillaria render` computes its
 * field (src/period/instant.h). Points and velocities are in the frame of
 * render's pictures: the lab frame, the colony's centre of mass at the
 * origin at t = 0, still fluid at infinity; for the colony anchored above
 * the wall (wall=on) the body frame, the wall the plane z = 0, and a point
 * below it is refused. The colony only (the flagellum is refused).
 */
typedef struct bac_api_period bac_api_period;

int bac_api_period_new(const char *params, const double *sliding, int rows, int cols,
                       bac_api_period **out, char *errmsg, size_t cap);
int bac_api_period_texts(const bac_api_period *h, char **summary_json, char **timeseries_csv,
                         char **forces_csv, char *errmsg, size_t cap);
int bac_api_flow(const bac_api_period *h, double t, size_t npts, const double *pts, double *u,
                 char *errmsg, size_t cap);
void bac_api_period_free(bac_api_period *h);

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

/*
 * The gait search (src/api/api_gait.c; src/study/gait_search.h), for
 * Python's bacillaria.gait: `bacillaria gait` without the folder.
 *
 * params: a JSON object (NULL or "": the defaults) of the search's
 * settings, as gait's flags (family "step|phases|harmonics|interfaces",
 * harmonics 1-8, objective "eta|speed|turn|pumping|epsilon", pareto 0 or
 * 2-101, starts 1-100, maxeval 2-100000, seed; the CLI's defaults), and
 * scene parameters as bac_api_run's JSON form. prior (NULL, rows 0: none):
 * a resumed search's earlier evaluations as the numbers of gait.csv's
 * rows (rows x cols doubles row-major: evaluation, start, objective,
 * seconds, the two numbers, the parameters), replayed and checked as
 * `gait --resume` does. On BAC_OK *result_json (bac_api_free) is a JSON
 * object: gait.json's family, harmonics, objective, baseline,
 * baseline_nlambda, best, gain, parameters, evaluation_of_best,
 * evaluations_replayed, evaluations_checked, checked_max_relative, starts,
 * seconds and speed_max (not best_again_from_file: no file is written
 * here); sine_baseline (the baselines: dphi, value, power, nlambda,
 * eta_max, nlambda_eta_max, speed_max, nlambda_speed_max); evaluations
 * (gait.csv's columns by name as arrays, and "columns", their names in
 * order); with pareto front (pareto.csv's evaluation, eta, speed, weight)
 * and sine (pareto_sine.csv's nlambda, eta, speed). Numbers at 17 digits:
 * they read back as the doubles gait.csv and gait.json hold. Errors as
 * bac_api_run's (a prior evaluation that does not reproduce: BAC_EINPUT).
 */
int bac_api_gait(const char *params, const double *prior, int rows, int cols, char **result_json,
                 char *errmsg, size_t cap);

#endif

/* ---- Studies over many periods (src/api/api_study.c): a sweep and an
 * optimum, as the texts `bacillaria sweep` and `bacillaria optimize` give;
 * what python/bacillaria's sweep() and optimize() call. ---- */
#ifndef BAC_API_STUDY_H
#define BAC_API_STUDY_H

#include <stddef.h>

/*
 * params: NULL or blanks (the defaults), or a JSON object: the scene's
 * parameters as bac_api_run's JSON form takes them ({"nrods": 8, "wall":
 * true, "quality": "preview"}; '_' may stand for '-'), and the command's
 * own keys:
 *   bac_api_sweep: the swept parameters of `bacillaria sweep` (nrods,
 *     aspect, amplitude, nlambda, wall_gap, harmonic_amplitude,
 *     harmonic_phase), each a range's text ("0:2:0.05", "10,16,20:60:10"),
 *     one number, or an array of numbers; harmonic (an integer K), optimize
 *     and eta_only (true/false), shard ("K/M"). Unswept as the command's:
 *     nrods 16 (or the N of the sliding data), aspect 8.7, amplitude 0.84,
 *     nlambda 0.2. evolve (true/false): each row in time, as `sweep
 *     --evolve`, with evolve's keys as bac_api_evolve takes them (periods,
 *     steps, integrator, tol, centre, orientation, phase, shear, extension,
 *     above_wall, steric_strength, steric_range, no_steric, threads,
 *     lab_frame; refused without evolve) and height a swept range (the
 *     start height above the wall, L_c); every row's start is checked
 *     before any row runs.
 *   bac_api_optimize: coarse_quality (a quality's word, or "same") and tol
 *     (in (0, 0.5]), as optimize's --coarse-quality and --tol.
 * On BAC_OK: *csv is the text `sweep --out DIR` writes to DIR/sweep.csv
 * (DIR/optimize.csv with optimize): its header and the rows of the shard in
 * row order, every number the same bytes (wall_seconds and the optimum's
 * seconds are times); *json is what `optimize --format json` prints
 * without its final newline. Free either with bac_api_free. On an error
 * NULL, a bac_status, and errmsg (cap bytes; may be NULL) one line naming
 * the parameter and the value ("--nlambda: step must be > 0 in '0:2:0'").
 * Nothing prints, no file is written (so no --series, --resume). The rows
 * run one after another; a long sweep returns when all are done.
 */
int bac_api_sweep(const char *params, char **csv, char *errmsg, size_t cap);
int bac_api_optimize(const char *params, char **json, char *errmsg, size_t cap);

#endif

/* ---- Scenes that evolve in time (src/api/api_evolve.c): what
 * python/bacillaria's evolve() calls. ---- */
#ifndef BAC_API_EVOLVE_H
#define BAC_API_EVOLVE_H

#include <stddef.h>

/*
 * bac_api_evolve: `bacillaria evolve` without its folder. params: NULL or
 * blanks (the defaults), or a JSON object: the scene's parameters as
 * bac_api_run's JSON form; evolve's own keys as its flags ('_' for '-':
 * periods, steps, integrator, tol, centre and orientation (a text "x,y,z"
 * or an array of numbers), phase, shear, above_wall, steric_strength,
 * steric_range, no_steric, lab_frame); and bodies, a list of 1 to 64
 * objects, each of scene keys and centre, orientation, phase, applied over
 * the top level's (several bodies: without it, one body of the top level's
 * scene and start). tracers (NULL, or ntracers points x,y,z in L_c, 3
 * doubles each): points carried by the fluid, as --tracers gives them.
 * On BAC_OK the texts `evolve --out DIR` writes: *trajectory_csv,
 * *periods_csv, *tracers_csv (NULL without tracers; tracers_csv itself may
 * be NULL: not wanted) and *summary_json (without run.command), every
 * number the same bytes but wall_seconds; free each with bac_api_free. On
 * an error all NULL, a bac_status, and errmsg (cap bytes; may be NULL) one
 * line naming the parameter and the value.
 */
int bac_api_evolve(const char *params, const double *tracers, size_t ntracers,
                   char **trajectory_csv, char **periods_csv, char **tracers_csv,
                   char **summary_json, char *errmsg, size_t cap);

/*
 * bac_api_transport: the volume the fluid carries across the half-plane
 * x = X (z > 0) over the span, from tracers seeded on it
 * (src/evolve/transport.h: n nodes a side of the map y0 = scale tan(pi u/2)
 * up to u_max; mirror_y: the scene is its own mirror image y -> -y, seed
 * y >= 0 only). params as bac_api_evolve's (the scene must be above the
 * wall; no tracers of its own). On BAC_OK *json_text (free with
 * bac_api_free) holds the plane and volume, patch, linear, inside (the
 * far field's share in the patch), reach, tracers, wall_seconds; on an
 * error NULL and errmsg.
 */
int bac_api_transport(const char *params, double x, int n, double scale, double u_max,
                      int mirror_y, char **json_text, char *errmsg, size_t cap);

#endif
