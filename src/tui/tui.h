/*
 * tui.h: the terminal explorer (`bacillaria tui`), in three parts that
 * can be used and tested apart.
 *
 * 1. Keys and sliders (tui_keys.c): a tui_state holds the scene being
 *    explored and the explorer's own settings (selected control, pause,
 *    speed, help). tui_handle_key(state, key) changes it and returns what
 *    changed as TUI_ACT_* bits; the main loop acts on them. Pure logic: no
 *    curses, no threads, keys are plain ints (ASCII, or the TUI_KEY_* codes
 *    below, which tui.c maps from curses' KEY_*). Slider ranges and units
 *    come from the parameter table (bac_params, src/model/scene.h); a
 *    change the scene would refuse (bac_scene_layout) is not made and says
 *    why in state->message.
 *
 * 2. The worker (tui_worker.c): one thread that owns a bac_live
 *    (src/period/live.h) and steps it at a target rate, rebuilding it at
 *    once when told of a new scene. After every step it publishes a
 *    tui_snapshot under its mutex; any other thread reads a copy with
 *    tui_worker_snapshot, which never waits for a solve (the lock is held
 *    only to copy a few kilobytes). Requests (scene, speed, pause, step,
 *    write) are posted under the same mutex and wake the worker.
 *
 * 3. The screen (tui.c): ncursesw, braille for the colony and the plots,
 *    a steady frame rate, the terminal restored on every way out.
 *
 * 4. The evolve mode (tui_evolve.c, its screen tui_evolve_screen.c; key e
 *    or `tui --evolve`): the free colony above the wall integrated in time
 *    (bac_evolve_run, src/evolve/evolve.h) on a worker thread of its own,
 *    its height, tilt and path shown live; the same keys and sliders, the
 *    gap's row the start height.
 *
 * Units are bac_live's: lengths L_c = N h, times T.
 */
#ifndef BAC_TUI_H
#define BAC_TUI_H

#include <stddef.h>

#include "core/bac_err.h"
#include "evolve/evolve.h"
#include "period/live.h"
#include "period/period.h"
#include "model/scene.h"

/* ---- keys and sliders (tui_keys.c) ---- */

/* Keys that are not characters. tui.c maps curses' KEY_* onto these, so
 * tui_keys.c and its tests need no curses. */
enum {
    TUI_KEY_UP = 0x110000, /* above every Unicode code point */
    TUI_KEY_DOWN,
    TUI_KEY_LEFT,
    TUI_KEY_RIGHT,
    TUI_KEY_SLEFT,  /* shift-left: coarse decrease */
    TUI_KEY_SRIGHT, /* shift-right: coarse increase */
    TUI_KEY_PPAGE,  /* page up: coarse increase */
    TUI_KEY_NPAGE,  /* page down: coarse decrease */
    TUI_KEY_HOME,   /* the selected control to its default */
    TUI_KEY_RESIZE,
    TUI_KEY_CTRL_C = 3,
    TUI_KEY_ESC = 27
};

/* What a key changed (bits). */
enum {
    TUI_ACT_NONE = 0,
    TUI_ACT_PARAM = 1 << 0,   /* a control's value changed */
    TUI_ACT_RESTART = 1 << 1, /* the worker must rebuild with state->scene */
    TUI_ACT_PAUSE = 1 << 2,   /* state->paused toggled */
    TUI_ACT_STEP = 1 << 3,    /* solve one sample */
    TUI_ACT_QUIT = 1 << 4,
    TUI_ACT_WRITE = 1 << 5,   /* write the last period's files */
    TUI_ACT_HELP = 1 << 6,    /* state->help toggled */
    TUI_ACT_REDRAW = 1 << 7,  /* selection, message or size changed */
    TUI_ACT_SPEED = 1 << 8,   /* state->speed changed (no rebuild) */
    TUI_ACT_RENDER = 1 << 9,  /* render the current instant to PNG */
    TUI_ACT_MODE = 1 << 10    /* state->evolve toggled: the other worker and screen */
};

/* The live controls, top to bottom. */
typedef enum {
    TUI_CTL_NLAMBDA = 0,
    TUI_CTL_ASPECT,
    TUI_CTL_NRODS,
    TUI_CTL_AMPLITUDE,
    TUI_CTL_QUALITY,
    TUI_CTL_HARM2,  /* the waveform's second harmonic: relative amplitude c2 */
    TUI_CTL_PHASE2, /* ... and its phase p2, degrees (docs/model.md section 9) */
    TUI_CTL_GAP,    /* wall-gap g (h): with the wall on (key a) only; in the
                       evolve mode the start height z0 (L_c) instead */
    TUI_CTL_SPEED,
    TUI_NCTL
} tui_control;

typedef struct {
    bac_scene scene;   /* what the worker should be stepping */
    int selected;      /* a tui_control */
    int paused;
    int speed;         /* index into the speed ladder (tui_speed_value) */
    int help;          /* help overlay shown */
    double wall_gap;   /* the gap kept while the wall is off (the scene's
                          wall_gap must then be 0), restored by a */
    int evolve;        /* the evolve mode (key e): the free colony above the wall in time */
    double height;     /* its start height, the centre's z, L_c (TUI_EVO_HEIGHT) */
    int view_top;      /* evolve mode: the path seen from above (x-y), else from the side (x-z) */
    char message[BAC_ERR_LEN + 64]; /* why the last change was refused, or "" */
} tui_state;

/* Default speed: 60 solver steps per second (over a period a second for
 * the default scene's 48 samples; watchable). */
void tui_state_init(tui_state *s, const bac_scene *scene);

/* Handle one key; returns TUI_ACT_* bits. Key a (A) toggles the anchored
 * scene: the scene's wall on or off (docs/model.md section 10), a restart; the
 * gap control moves only while it is on, and its value is kept while off.
 * Key e (E) toggles the evolve mode (TUI_ACT_MODE; the anchored wall goes
 * off on the way in, its gap kept); there the gap's row is the start
 * height z0 (L_c, [TUI_EVO_HEIGHT_MIN, TUI_EVO_HEIGHT_MAX], a restart), v
 * turns the path's view (side, top), and a, w and g are refused with a
 * message. */
unsigned tui_handle_key(tui_state *s, int key);

/* The mouse, where the terminal reports it: a click on control `row`
 * (0 .. TUI_NCTL-1; anything else is ignored) selects it; the wheel over a
 * control (wheel +1 up, -1 down; 0 for a click) also changes it by a fine
 * step, as Right and Left do. Returns TUI_ACT_* bits. */
unsigned tui_handle_click(tui_state *s, int row, int wheel);

/* The speed ladder: steps per second; 0 means as fast as possible. */
int tui_speed_count(void);
double tui_speed_value(int index);
int tui_speed_index(double steps_per_second); /* nearest rung; 0 -> the max rung */

/* A control's label ("N_lambda"), value ("0.2"), unit ("L_r", "" for none),
 * range ("[-100, 100]"), help line; from the parameter table. */
typedef struct {
    const char *label;
    char value[32];
    const char *unit;
    char range[48];
    const char *help;
    int inactive; /* without effect in this scene (sliding data: N_lambda...) */
} tui_control_text;

/* With sliding data (law table) N_lambda, alpha, c2 and p2 are inactive
 * ("-", "unused (table)") and N, L_r/h "fixed by data"; changing any of
 * them is refused with a message (tui_keys.c says why). */
void tui_describe(const tui_state *s, int control, tui_control_text *out);

/* The sliding law, for the controls' title: "table (best_sliding.csv)"
 * for sliding data (the file's name), "law tapered" for another law than
 * the default, "" for the default. */
void tui_law_text(const tui_state *s, char *buf, size_t cap);

/* Fine and coarse steps of a numeric control (1 and 1 for words). */
void tui_control_steps(int control, double *fine, double *coarse);

/* ---- what the panes say (tui_text.c) ---- */

/* One row of the period summary: "U_swim  +1.23e-02 L_c/T". */
typedef struct {
    const char *name;
    double value;
    const char *unit;
    int bold; /* the headline number */
    const char *zero_by; /* NULL, or why it is shown as 0 ("round-off": period.h) */
} tui_row;

/* The summary rows for a live state, at most cap; returns the count.
 * A free colony with a period: U_swim, eta, Omega_max, U1_swim, U2_swim,
 * dtheta (none before the first period). A held one (anchored, st->held):
 * Q_mean, Q_amplitude, epsilon, P_swim, F_anchor_max and the current Q(t)
 * with a period; before it only Q(t). Pure: no curses. */
int tui_summary_rows(const bac_live_state *st, tui_row *rows, int cap);

/* The `bacillaria run` command that computes the period of scene: "bacillaria
 * run" and the scene's flags (bac_scene_flags: every parameter off its
 * default, numbers in their shortest exact form), then extra (the flags
 * the scene cannot say itself: --sliding FILE ..., may be NULL). What 'w'
 * records as summary.json's run.command. malloc'd (NULL: out of memory). */
char *tui_run_command(const bac_scene *scene, const char *extra);

/* ---- the worker (tui_worker.c) ---- */

enum {
    TUI_BUSY_IDLE = 0,
    TUI_BUSY_STEP = 1,
    TUI_BUSY_BUILD = 2,
    TUI_BUSY_WRITE = 3, /* w: summary.json, timeseries.csv */
    TUI_BUSY_RENDER = 4 /* g: a picture (a period, the flow: seconds for a large scene) */
};

/* w and g asked for and not yet begun (tui_snapshot.jobs, bits). */
enum { TUI_JOB_WRITE = 1, TUI_JOB_RENDER = 2 };

/* The results of w and g kept (the message line shows each in turn). */
#define TUI_MESSAGE_KEEP 4
#define TUI_MESSAGE_LEN (BAC_ERR_LEN + 512)

#define TUI_TRAIL_MAX 4096 /* centre-of-mass points kept */

/* What the worker published, copied. Arrays are owned by the snapshot
 * (grown as needed by tui_worker_snapshot; tui_snapshot_free frees them). */
typedef struct {
    unsigned long seq;        /* publishes so far */
    unsigned long generation; /* builds so far (scene changes and resets) */
    int have_live;            /* a bac_live exists; else see error */
    bac_scene scene;          /* the scene of this generation (its own reference to
                               * the sliding data: tui_snapshot_free drops it) */
    bac_live_state st;        /* valid when have_live */
    long steps;               /* steps in this generation */
    double rate;              /* steps per second achieved, recent */
    int busy;                 /* TUI_BUSY_*: what the worker is doing now */
    double busy_since;        /* tui_now() when it started */
    int paused;
    double target;            /* steps per second asked, 0: as fast as possible */
    int K, nrods;
    double *omega, *uz;       /* K each: Omega(t_j), U'_z(t_j) (live.h) */
    double *q, *power;        /* K each: a held body's Q(t_j), P(t_j) (live.h) */
    double *rod_x, *rod_z, *rod_ax, *rod_az; /* nrods each, lab frame, L_c */
    int trail_n;              /* centre-of-mass points, oldest first */
    double *trail_x, *trail_z;
    char error[BAC_ERR_LEN];  /* the last failure (build or step), or "" */
    int jobs;                 /* TUI_JOB_* asked and not yet begun */
    /* The results of w and g ("wrote ...", "rendered ...", or why not):
     * message_seq of them so far; the last TUI_MESSAGE_KEEP are kept,
     * number n (1 .. message_seq) at messages[(n - 1) % TUI_MESSAGE_KEEP]
     * (tui_snapshot_message). */
    char messages[TUI_MESSAGE_KEEP][TUI_MESSAGE_LEN];
    unsigned long message_seq;
    /* capacities of the arrays (private to tui_worker.c) */
    int cap_K, cap_rods, cap_trail;
} tui_snapshot;

typedef struct tui_worker tui_worker;

/* Monotonic clock, seconds. */
double tui_now(void);

/* Start the thread; it builds scene at once (a failure shows in the
 * snapshot's error, not here). NULL with err only if the thread or memory
 * could not be had. opts may be NULL (defaults). Signals are blocked in
 * the worker (they go to the UI thread). */
tui_worker *tui_worker_start(const bac_scene *scene, const bac_period_opts *opts,
                             double steps_per_second, int paused, bac_err *err);

/* Requests: each returns at once. */
void tui_worker_set_scene(tui_worker *w, const bac_scene *scene); /* rebuild now */
void tui_worker_reset(tui_worker *w);                             /* rebuild, same scene */
void tui_worker_set_speed(tui_worker *w, double steps_per_second);
void tui_worker_set_paused(tui_worker *w, int paused);
void tui_worker_step(tui_worker *w); /* one sample (when paused) */
/* Write the last completed period's summary.json and timeseries.csv to dir
 * (created if missing); the result comes back as the snapshot's next
 * message. summary.json records as its command the `bacillaria run` that
 * computes that period (tui_run_command of the period's scene and extra,
 * which may be NULL). */
void tui_worker_write(tui_worker *w, const char *dir, const char *extra);

/* Render the current instant with the headless renderer (src/render) into
 * DIR/frame_<t>.png, 1280x720; the next message says where (or why not). */
void tui_worker_render(tui_worker *w, const char *dir);

/* Message n of the snapshot (1 .. message_seq), or NULL when there is none
 * or it is no longer kept. */
const char *tui_snapshot_message(const tui_snapshot *s, unsigned long n);

/* The message line's results, shown one after the other (pure logic, no
 * curses; tui.c draws what it returns). A result stays at least
 * TUI_MESSAGE_MIN seconds before the next replaces it, so one that comes
 * right after another (w pressed while g renders) is read too; the last
 * stays TUI_MESSAGE_HOLD seconds, or TUI_MESSAGE_MIN once another w or g
 * is in hand (its progress is then shown). Zero the struct first. */
#define TUI_MESSAGE_MIN 3.0
#define TUI_MESSAGE_HOLD 10.0
typedef struct {
    unsigned long shown; /* the message number on the line, 0: none yet */
    double since;        /* when it came on the line (tui_now) */
} tui_message_line;

/* The result to show at time now, or NULL (then the line shows the job in
 * hand, or the selected control's help). */
const char *tui_message_pick(tui_message_line *m, const tui_snapshot *sn, double now);

/* Copy the published state into *out (zero it before the first call). */
void tui_worker_snapshot(tui_worker *w, tui_snapshot *out);
void tui_snapshot_free(tui_snapshot *s);

/* Ask the thread to finish and wait up to timeout seconds for it (a step
 * in progress is not interrupted). Returns 0 when joined and freed; 1 if
 * it is still in a long solve: it is then detached and left to finish, and
 * the process may exit under it. NULL is a no-op (0). */
int tui_worker_stop(tui_worker *w, double timeout);

/* ---- the evolve mode's worker (tui_evolve.c) ---- */

/* The integration (docs/commands.md, tui): the scene's colony lying flat
 * (its plane, the body frame's x-z, parallel to the wall: orientation
 * 1,-1,0,0) with its centre at (0, 0, z0) above the wall z = 0, free,
 * with the steric repulsion's defaults; rkck at tol TUI_EVO_TOL with
 * TUI_EVO_STEPS output times a period, each one frame on screen; run in
 * spans of TUI_EVO_SPAN periods, each continuing from the last one's end
 * pose and phase, so it goes on until stopped. The first span is exactly
 * `bacillaria evolve --above-wall --centre 0,0,z0 --orientation 1,-1,0,0
 * --integrator rkck --tol 1e-6 --steps 24 --periods 100` with the scene's
 * flags and the same --threads (tests/test_tui_e2e.c runs it). */
#define TUI_EVO_STEPS 24
#define TUI_EVO_TOL 1e-6
#define TUI_EVO_SPAN 100
#define TUI_EVO_HEIGHT 1.0 /* the default start height, L_c */
#define TUI_EVO_HEIGHT_MIN 0.1
#define TUI_EVO_HEIGHT_MAX 10.0
#define TUI_EVO_HISTORY 4096 /* points kept (every frame, then every 2nd, 4th...) */

enum { TUI_EVO_PLANNING = 0, TUI_EVO_RUNNING = 1, TUI_EVO_FAILED = 2 };

/* What the evolve worker published, copied (arrays owned by the snapshot,
 * grown by tui_evolver_snapshot, freed by tui_evo_snapshot_free). Lengths
 * in L_c, times in T, angles in degrees. */
typedef struct tui_evo_snapshot {
    unsigned long seq;        /* frames published so far */
    unsigned long generation; /* starts so far (scene or height changes) */
    int state;                /* TUI_EVO_* */
    bac_scene scene;          /* of this generation (its own sliding reference) */
    double height;            /* its start height z0 */
    int paused;
    double target;            /* frames a second asked, 0: as fast as possible */
    double rate;              /* frames a second achieved, recent */
    long frames;              /* in this generation */
    double t;                 /* the frame's time */
    double x[3], q[4];        /* the pose: centre, orientation body -> lab */
    double tilt;              /* bac_evolve_tilt: 0 lying flat, 90 standing */
    double gap;               /* the lowest blob's surface above the wall, h */
    double length;            /* L_c in h */
    double blob_radius;       /* L_c */
    int nblobs;
    double *blob;             /* 3 nblobs: the blob centres in the lab frame, L_c */
    int n;                    /* history points, oldest first, the frame's the last */
    double *ht, *hx, *hy, *hz, *htilt;
    char error[BAC_ERR_LEN];  /* why the integration stopped (state FAILED), or "" */
    int cap_blobs, cap_n;     /* private to tui_evolve.c */
} tui_evo_snapshot;

typedef struct tui_evolver tui_evolver;

/* The start pose for height z0 (the orientation not normalised: the engine
 * does it, as for --orientation 1,-1,0,0). */
void tui_evolve_start(double height, bac_pose *p);
/* The integration's options (as above), threads as --threads (0: default). */
void tui_evolve_opts(bac_evolve_opts *o, int threads);

/* Start the thread (it starts integrating at once; a failure shows in the
 * snapshot's error). NULL with err only for memory or the thread. */
tui_evolver *tui_evolver_start(const bac_scene *scene, double height, int threads,
                               double frames_per_second, int paused, bac_err *err);
/* Requests, each returning at once: the integration stops at its next
 * frame and starts again from t = 0 (scene, height), or goes on. */
void tui_evolver_set_scene(tui_evolver *w, const bac_scene *scene, double height);
void tui_evolver_set_speed(tui_evolver *w, double frames_per_second);
void tui_evolver_set_paused(tui_evolver *w, int paused);
void tui_evolver_step(tui_evolver *w); /* one frame (when paused) */
void tui_evolver_snapshot(tui_evolver *w, tui_evo_snapshot *out); /* zero out first */
void tui_evo_snapshot_free(tui_evo_snapshot *s);
/* Stop at the next frame and join (as tui_worker_stop: 1 if a solve was
 * still in hand after timeout seconds, the thread then detached). */
int tui_evolver_stop(tui_evolver *w, double timeout);

/* ---- the screen (tui.c) ---- */

typedef struct {
    bac_scene scene;
    bac_period_opts opts;
    double steps_per_second; /* initial speed, 0: as fast as possible */
    const char *out_dir;     /* where 'w' writes, default "bacillaria-out" */
    const char *run_extra;   /* appended to the reproducing `bacillaria run`
                                command (tui_run_command): --sliding FILE ..., or NULL */
    int evolve;              /* start in the evolve mode (--evolve) */
    double height;           /* its start height z0, L_c (--z0; 0: TUI_EVO_HEIGHT) */
} tui_options;

/* Run the explorer until the user quits or a signal (SIGINT, SIGTERM,
 * SIGHUP) arrives; the terminal is restored before it returns. BAC_EINPUT
 * with err when there is no terminal to run in. */
bac_status bac_tui_run(const tui_options *o, bac_err *err);

/* The signal that ended the last bac_tui_run, or 0 (the user quit). */
int bac_tui_signal(void);

#endif
