/*
 * test_tui_e2e.c: the explorer as a user sees it. The real program
 * (build/bacillaria, or $BAC_BIN) runs `tui` inside a detached tmux
 * session on a private socket (tmux -L bac_test_<pid>, no config), 100x30;
 * keys go in with send-keys, the screen comes out with capture-pane.
 *
 * Checked: the controls and a period summary appear; raising N_lambda
 * shows the new value and a new summary; the help overlay opens and
 * closes; 'w' writes summary.json and timeseries.csv where --out says; 'a'
 * puts the colony above the wall (side view, Q(t) plotted, Q_mean in the
 * summary) and takes it off again (U_swim back); a gait's folder
 * (--sliding DIR) runs the law table, says so with the file, keeps N fixed
 * and swims at run's U_swim; a
 * too small window says so and recovers; c2 raised with the keys is 0.15
 * on screen and in summary.json, whose recorded `bacillaria run` command
 * gives the same summary (free and anchored, S_max written), and the
 * messages of g and w pressed together are each shown; the evolve mode (--evolve, key
 * e) shows the colony's height above the wall changing live, the height and tilt
 * it shows at the time it shows are `bacillaria evolve`'s for the same scene and
 * start, and a slider change starts again from the start height; q quits with status 0, SIGTERM
 * with 143; after either the terminal is back (alternate screen off,
 * cursor on) and nothing was printed on stderr.
 *
 * Every wait polls every 100 ms and is bounded; the tmux server is killed
 * at the end of each test, pass or fail (cmocka teardown). tmux is a
 * dependency (scripts/install-deps): if it is missing this fails, saying so.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <jansson.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "test_util.h"

static char sock[64];
static char tmpdir[64];

static const char *bin(void)
{
    const char *b = getenv("BAC_BIN");
    return b ? b : "build/bacillaria";
}

/* Run a tmux command on our socket; its stdout into out (may be NULL).
 * Returns the exit status. */
static int tmux(char *out, size_t cap, const char *fmt, ...)
{
    char args[2048], cmd[2304];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(args, sizeof args, fmt, ap);
    va_end(ap);
    snprintf(cmd, sizeof cmd, "tmux -L %s -f /dev/null %s 2>/dev/null", sock, args);
    FILE *p = popen(cmd, "r");
    if (!p)
        return -1;
    size_t n = 0;
    char buf[4096];
    size_t r;
    while ((r = fread(buf, 1, sizeof buf, p)) > 0) {
        if (out && n + 1 < cap) {
            size_t k = r < cap - 1 - n ? r : cap - 1 - n;
            memcpy(out + n, buf, k);
            n += k;
        }
    }
    if (out)
        out[n] = '\0';
    int st = pclose(p);
    return st;
}

static char screen[65536];

static const char *capture(void)
{
    tmux(screen, sizeof screen, "capture-pane -p -t bac");
    return screen;
}

static void nap(double s)
{
    struct timespec ts = {(time_t)s, (long)((s - (time_t)s) * 1e9)};
    nanosleep(&ts, NULL);
}

/* Poll the screen until it contains needle (and, if not NULL, lacks
 * absent), up to seconds. */
static int wait_screen(const char *needle, const char *absent, double seconds)
{
    for (int i = 0; i < (int)(seconds * 10) + 1; i++) {
        capture();
        if (strstr(screen, needle) && !(absent && strstr(screen, absent)))
            return 1;
        nap(0.1);
    }
    return 0;
}

#define EXPECT_SCREEN(needle, absent, seconds)                                              \
    do {                                                                                    \
        if (!wait_screen(needle, absent, seconds)) {                                        \
            print_error("screen never showed '%s'%s%s within %g s; it shows:\n%s\n", needle, \
                        absent ? " without " : "", absent ? absent : "", (double)seconds,    \
                        screen);                                                            \
            fail();                                                                         \
        }                                                                                   \
    } while (0)

/* The line of the screen that contains key (copied into line). */
static void line_of(const char *key, char *line, size_t cap)
{
    const char *p = strstr(screen, key);
    line[0] = '\0';
    if (!p)
        return;
    const char *b = p, *e = strchr(p, '\n');
    while (b > screen && b[-1] != '\n')
        b--;
    size_t n = e ? (size_t)(e - b) : strlen(b);
    if (n >= cap)
        n = cap - 1;
    memcpy(line, b, n);
    line[n] = '\0';
}

static int setup(void **state)
{
    (void)state;
    if (system("tmux -V >/dev/null 2>&1") != 0) {
        print_error("tmux is not installed: it is a test dependency (scripts/install-deps "
                    "installs it); cannot drive the explorer without it\n");
        return -1;
    }
    if (access(bin(), X_OK) != 0) {
        print_error("no program at %s (make first, or set BAC_BIN)\n", bin());
        return -1;
    }
    snprintf(sock, sizeof sock, "bac_test_%ld", (long)getpid());
    snprintf(tmpdir, sizeof tmpdir, "/tmp/bac_tui_e2eXXXXXX");
    if (!mkdtemp(tmpdir))
        return -1;
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    tmux(NULL, 0, "kill-server");
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", tmpdir);
    if (system(cmd) != 0)
        return -1;
    return 0;
}

/* Start `bacillaria tui ARGS` in session "bac"; the shell around it prints
 * BAC_EXIT=<status> when it ends and keeps the pane for a while. */
static void start(const char *args)
{
    char cmd[1024];
    snprintf(cmd, sizeof cmd,
             "new-session -d -s bac -x 100 -y 30 -e LC_ALL=C.UTF-8 "
             "\"%s tui %s --out %s/out 2>%s/stderr; echo BAC_EXIT=\\$?; sleep 20\"",
             bin(), args, tmpdir, tmpdir);
    assert_int_equal(tmux(NULL, 0, "%s", cmd), 0);
}

static void expect_restored_and_quiet(void)
{
    char out[256];
    tmux(out, sizeof out, "display-message -p -t bac '#{alternate_on} #{cursor_flag}'");
    if (strncmp(out, "0 1", 3)) {
        print_error("terminal not restored: alternate_on, cursor_flag = '%s' (want 0 1)\n", out);
        fail();
    }
    char path[128], err[4096] = "";
    snprintf(path, sizeof path, "%s/stderr", tmpdir);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    size_t n = fread(err, 1, sizeof err - 1, f);
    err[n] = '\0';
    fclose(f);
    if (n) {
        print_error("the explorer printed on stderr: %s\n", err);
        fail();
    }
    assert_null(strstr(screen, "error"));
}

static void test_explore_and_quit(void **state)
{
    (void)state;
    start("--nrods 6 --aspect 4 --quality preview");
    EXPECT_SCREEN("controls", NULL, 5);
    EXPECT_SCREEN("N_lambda 0.2", NULL, 2);
    EXPECT_SCREEN("period 1 summary", NULL, 5);
    EXPECT_SCREEN("U_swim", NULL, 1);
    char before[256];
    line_of("U_swim ", before, sizeof before);
    assert_true(strlen(before) > 0);
    char *v0 = strstr(before, "U_swim");

    /* select N_lambda (down and up again), raise it by four fine steps */
    tmux(NULL, 0, "send-keys -t bac Down Up Right Right Right Right");
    EXPECT_SCREEN("N_lambda 0.4", NULL, 3);
    /* the summary of the new scene: a different U_swim */
    int changed = 0;
    for (int i = 0; i < 50 && !changed; i++) {
        capture();
        char now[256];
        line_of("U_swim ", now, sizeof now);
        char *v1 = strstr(now, "U_swim");
        changed = strstr(screen, "N_lambda 0.4") && v1 && v0 &&
                  strncmp(v0, v1, 24) != 0 && strstr(screen, "period 1 summary");
        if (!changed)
            nap(0.1);
    }
    if (!changed) {
        print_error("U_swim did not change after raising N_lambda (was '%s'):\n%s\n", v0, screen);
        fail();
    }

    /* help opens and any key closes it */
    tmux(NULL, 0, "send-keys -t bac '?'");
    EXPECT_SCREEN("this help; any key closes it", NULL, 2);
    tmux(NULL, 0, "send-keys -t bac Escape");
    EXPECT_SCREEN("controls", "any key closes", 2);

    /* write */
    tmux(NULL, 0, "send-keys -t bac w");
    EXPECT_SCREEN("wrote", NULL, 3);
    char path[128];
    struct stat st;
    snprintf(path, sizeof path, "%s/out/summary.json", tmpdir);
    assert_int_equal(stat(path, &st), 0);
    snprintf(path, sizeof path, "%s/out/timeseries.csv", tmpdir);
    assert_int_equal(stat(path, &st), 0);

    /* too small, then large again */
    tmux(NULL, 0, "resize-window -t bac -x 60 -y 20");
    EXPECT_SCREEN("terminal too small", NULL, 3);
    tmux(NULL, 0, "resize-window -t bac -x 100 -y 30");
    EXPECT_SCREEN("controls", "too small", 3);

    tmux(NULL, 0, "send-keys -t bac q");
    EXPECT_SCREEN("BAC_EXIT=0", NULL, 4);
    assert_null(strstr(screen, "controls")); /* the explorer's screen is gone */
    expect_restored_and_quiet();
}

/* a: the anchored scene, live; a again: the free colony. */
static void test_anchored_scene(void **state)
{
    (void)state;
    start("--nrods 6 --aspect 4 --quality preview --waveform 1:1:0,2:0.3:45 --amplitude 0.6");
    EXPECT_SCREEN("period 1 summary", NULL, 5);
    EXPECT_SCREEN("U_swim", NULL, 1);
    tmux(NULL, 0, "send-keys -t bac a");
    EXPECT_SCREEN("side view above the wall", NULL, 3);
    EXPECT_SCREEN("Q(t) L_c^3/T", "Omega(t)", 3);
    EXPECT_SCREEN("Q_mean", "U_swim", 5);
    EXPECT_SCREEN("Q_amp ", NULL, 1);
    EXPECT_SCREEN("epsilon", NULL, 1);
    EXPECT_SCREEN("P_swim", NULL, 1);
    EXPECT_SCREEN("gap      0 h", NULL, 1);
    /* the gap moves now, and the scene restarts lifted off the wall */
    tmux(NULL, 0, "send-keys -t bac Up Up Right");
    EXPECT_SCREEN("gap      0.05 h", NULL, 3);
    EXPECT_SCREEN("gap 0.05 h", NULL, 3);
    EXPECT_SCREEN("Q_mean", NULL, 5);
    tmux(NULL, 0, "send-keys -t bac a");
    EXPECT_SCREEN("colony, lab frame", "side view", 3);
    EXPECT_SCREEN("U_swim", "Q_mean", 5);
    EXPECT_SCREEN("gap      off", NULL, 1);
    tmux(NULL, 0, "send-keys -t bac q");
    EXPECT_SCREEN("BAC_EXIT=0", NULL, 4);
    expect_restored_and_quiet();
}

/* issue 15, "the explorer can load a gait file and run it": a gait made by
 * the real program (bacillaria gait --out DIR), loaded as --sliding DIR;
 * the controls say the law is the table of best_sliding.csv, the
 * wave's sliders are unused, N refuses to move with a message, and the
 * period summary's U_swim is run --sliding DIR/best_sliding.csv's to the
 * digits shown. */
static void test_gait_file(void **state)
{
    (void)state;
    char cmd[1024], file[160], want[64];
    snprintf(cmd, sizeof cmd,
             "%s gait --quality preview --maxeval 20 --starts 1 --out %s/g >/dev/null 2>&1",
             bin(), tmpdir);
    assert_int_equal(system(cmd), 0);
    snprintf(file, sizeof file, "%s/g/best_sliding.csv", tmpdir);
    snprintf(cmd, sizeof cmd, "%s run --sliding %s --quality preview 2>&1", bin(), file);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    char line[512];
    double u = NAN;
    while (fgets(line, sizeof line, p))
        if (!strncmp(line, "U_swim ", 7))
            u = strtod(line + 7, NULL);
    assert_int_equal(pclose(p), 0);
    assert_true(isfinite(u));
    snprintf(want, sizeof want, "U_swim     %+.5e L_c/T", u); /* the summary's format */

    char args[256];
    snprintf(args, sizeof args, "--sliding %s/g --quality preview", tmpdir);
    start(args);
    EXPECT_SCREEN("controls: table (best_sliding.csv)", NULL, 5);
    EXPECT_SCREEN("N_lambda -            unused (table)", NULL, 1);
    EXPECT_SCREEN("N        16           fixed by data", NULL, 1);
    EXPECT_SCREEN("period 1 summary", NULL, 5);
    EXPECT_SCREEN(want, NULL, 1);
    tmux(NULL, 0, "send-keys -t bac Down Down Right");
    EXPECT_SCREEN("N = 16 is fixed by best_sliding.csv (L1..L15)", NULL, 2);
    EXPECT_SCREEN(want, "no scene", 2); /* still running the same scene */
    tmux(NULL, 0, "send-keys -t bac q");
    EXPECT_SCREEN("BAC_EXIT=0", NULL, 4);
    expect_restored_and_quiet();
}

/* The text of a file (static buffer), or "" if it cannot be read. */
static const char *slurp(const char *path)
{
    static char text[1 << 16];
    text[0] = '\0';
    FILE *f = fopen(path, "r");
    if (!f)
        return text;
    size_t n = fread(text, 1, sizeof text - 1, f);
    text[n] = '\0';
    fclose(f);
    return text;
}

/* Press w until out/summary.json is the scene whose waveform is want (the
 * new scene's first period can take a moment); the summary, parsed. */
static json_t *write_until(const char *want_waveform, int want_wall)
{
    char path[160];
    snprintf(path, sizeof path, "%s/out/summary.json", tmpdir);
    for (int i = 0; i < 100; i++) {
        unlink(path);
        tmux(NULL, 0, "send-keys -t bac w");
        for (int j = 0; j < 10 && access(path, R_OK) != 0; j++)
            nap(0.05);
        json_t *j = json_loads(slurp(path), 0, NULL);
        const char *w = json_string_value(json_object_get(j, "waveform"));
        int wall = json_is_true(json_object_get(j, "wall"));
        if (w && !strcmp(w, want_waveform) && wall == want_wall)
            return j;
        json_decref(j);
        nap(0.1);
    }
    print_error("no summary.json of waveform %s, wall %d was written; the screen:\n%s\n",
                want_waveform, want_wall, capture());
    fail();
    return NULL;
}

/* Run the command a summary records (with the program under test) into
 * DIR/name; its summary, parsed. */
static json_t *run_recorded(json_t *sum, const char *name)
{
    const char *cmd = json_string_value(json_object_get(json_object_get(sum, "run"), "command"));
    assert_non_null(cmd);
    const char *head = "bacillaria run";
    if (strncmp(cmd, head, strlen(head))) {
        print_error("the recorded command is not a run: '%s'\n", cmd);
        fail();
    }
    char line[2048], path[160];
    snprintf(line, sizeof line, "%s%s --out %s/%s >%s/%s.log 2>&1", bin(), cmd + strlen("bacillaria"),
             tmpdir, name, tmpdir, name);
    int st = system(line);
    if (st != 0) {
        print_error("'%s' failed (%d)\n", line, st);
        fail();
    }
    snprintf(path, sizeof path, "%s/%s/summary.json", tmpdir, name);
    json_t *j = json_loads(slurp(path), 0, NULL);
    assert_non_null(j);
    return j;
}

/* Every number of the explorer's summary against run's: the same period
 * (live solves each sample as run does; tolerance below), strings equal;
 * run's own record (times, threads, solves) and wall_seconds aside.
 * Returns the largest relative difference. */
static double compare_summaries(json_t *tui, json_t *run)
{
    const char *key;
    json_t *v;
    double worst = 0.0;
    json_object_foreach(tui, key, v) {
        if (!strcmp(key, "run") || !strcmp(key, "wall_seconds"))
            continue;
        json_t *r = json_object_get(run, key);
        if (!r) {
            print_error("run's summary has no %s\n", key);
            fail();
        }
        if (json_is_real(v) && json_is_real(r)) {
            double a = json_real_value(v), b = json_real_value(r);
            double d = fabs(a - b);
            if (!(d <= 1e-10 * fabs(b) + 1e-13)) {
                print_error("%s: the explorer wrote %.17g, run gives %.17g\n", key, a, b);
                fail();
            }
            if (fabs(b) > 1e-10)
                worst = fmax(worst, d / fabs(b));
        } else if (!json_equal(v, r)) {
            char *x = json_dumps(v, JSON_ENCODE_ANY), *y = json_dumps(r, JSON_ENCODE_ANY);
            print_error("%s: the explorer wrote %s, run gives %s\n", key, x, y);
            free(x);
            free(y);
            fail();
        }
    }
    return worst;
}

/* Issue 20, section 5: c2 raised with the arrow keys shows, captions and
 * writes 0.15 (not 0.15000000000000002); summary.json records the
 * `bacillaria run` command of the scene on screen, and running it gives
 * the same summary, free and anchored; anchored, S_max is written (not
 * null); a g and a w pressed together each get their message on screen. */
static void test_written_command(void **state)
{
    (void)state;
    start("--nrods 6 --aspect 4 --quality preview --waveform 1:1:0,2:0.1:0 --amplitude 0.6");
    EXPECT_SCREEN("period 1 summary", NULL, 5);
    tmux(NULL, 0, "send-keys -t bac Down Down Down Down Down Right");
    EXPECT_SCREEN("c2       0.15 ", NULL, 3);

    json_t *tui = write_until("1:1:0,2:0.15:0", 0);
    EXPECT_SCREEN("wrote", NULL, 3);
    char path[160];
    snprintf(path, sizeof path, "%s/out/summary.json", tmpdir);
    assert_null(strstr(slurp(path), "0000000")); /* no round-off digits in what was set */
    assert_true(json_is_real(json_object_get(tui, "S_max")));
    const char *cmd = json_string_value(json_object_get(json_object_get(tui, "run"), "command"));
    assert_string_equal(cmd, "bacillaria run --nrods 6 --aspect 4 --amplitude 0.6 --quality "
                             "preview --waveform 1:1:0,2:0.15:0");
    json_t *run = run_recorded(tui, "run_free");
    double d = compare_summaries(tui, run);
    print_message("free colony: the explorer's summary against run's, largest relative "
                  "difference %.2g\n", d);
    json_decref(tui);
    json_decref(run);

    /* anchored: the same, and the forces between cells are written */
    tmux(NULL, 0, "send-keys -t bac a");
    EXPECT_SCREEN("side view above the wall", NULL, 3);
    tui = write_until("1:1:0,2:0.15:0", 1);
    assert_true(json_is_real(json_object_get(tui, "S_max")));
    assert_true(json_is_real(json_object_get(tui, "S_rms")));
    cmd = json_string_value(json_object_get(json_object_get(tui, "run"), "command"));
    assert_non_null(strstr(cmd, " --waveform 1:1:0,2:0.15:0 --wall"));
    run = run_recorded(tui, "run_wall");
    d = compare_summaries(tui, run);
    print_message("anchored: largest relative difference %.2g\n", d);
    json_decref(tui);
    json_decref(run);

    /* g and w at once (the last write's message still up): the render's
     * message comes and stays to be read, then the write's */
    tmux(NULL, 0, "send-keys -t bac g w");
    EXPECT_SCREEN("rendered ", NULL, 20);
    EXPECT_SCREEN("wrote", "rendered ", 8);
    tmux(NULL, 0, "send-keys -t bac q");
    EXPECT_SCREEN("BAC_EXIT=0", NULL, 4);
    expect_restored_and_quiet();
}

/* The number after prefix on the screen (the evolve mode's "now" box),
 * NAN if it is not there. */
static double screen_number(const char *prefix)
{
    const char *p = strstr(screen, prefix);
    return p ? strtod(p + strlen(prefix), NULL) : NAN;
}

/* Wait until the screen's height readout differs from z0 by more than
 * 1e-3 L_c at t > 0.2 T; the height seen. */
static double wait_height_changes(double z0, double seconds)
{
    for (int i = 0; i < (int)(seconds * 10); i++) {
        capture();
        double t = screen_number("│ t       "), z = screen_number("│ height  ");
        if (t > 0.2 && fabs(z - z0) > 1e-3)
            return z;
        nap(0.1);
    }
    print_error("the height never left %g L_c; the screen:\n%s\n", z0, screen);
    fail();
    return NAN;
}

/* Issue 23, item 6: the explorer runs the near-wall colony and shows its
 * height and path live while the solver steps. Paused, the time and height
 * it shows are `bacillaria evolve`'s (the same scene and start, the same
 * integrator and thread count) at that output time to the 6 digits shown,
 * the tilt to the 2 decimals shown; z0 and N_lambda, changed while paused,
 * start it again from t = 0 at z0. */
static void test_evolve_mode(void **state)
{
    (void)state;
    start("--evolve --threads 1 --speed 30");
    EXPECT_SCREEN("height of the centre above the wall, z (L_c)", NULL, 5);
    EXPECT_SCREEN("tilt of the colony's plane to the wall (deg)", NULL, 1);
    EXPECT_SCREEN("path of the centre from the side, x-z (L_c)", NULL, 1);
    EXPECT_SCREEN("z0       1 L_c", NULL, 1);
    EXPECT_SCREEN("quality  preview", NULL, 1);
    wait_height_changes(1.0, 20);

    /* paused: one frame stays; its numbers against the command's */
    tmux(NULL, 0, "send-keys -t bac Space");
    EXPECT_SCREEN("evolve: paused", NULL, 3);
    nap(0.3);
    capture();
    double t = screen_number("│ t       "), z = screen_number("│ height  ");
    double tilt = screen_number("│ tilt    ");
    assert_true(t > 0.2 && isfinite(z) && isfinite(tilt));
    long row = lround(t * 24);
    char cmd[1024], path[160], line[512];
    snprintf(cmd, sizeof cmd,
             "%s evolve --quality preview --above-wall --centre 0,0,1 --orientation 1,-1,0,0 "
             "--integrator rkck --tol 1e-6 --steps 24 --threads 1 --periods %ld --out %s/ev "
             ">%s/ev.log 2>&1",
             bin(), row / 24 + 1, tmpdir, tmpdir);
    assert_int_equal(system(cmd), 0);
    snprintf(path, sizeof path, "%s/ev/trajectory.csv", tmpdir);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    double want_z = NAN, want_tilt = NAN, ct = NAN;
    while (fgets(line, sizeof line, f)) {
        double x, y, zz, qw, qx, qy, qz;
        int body;
        if (sscanf(line, "%lf,%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &ct, &body, &x, &y, &zz, &qw, &qx,
                   &qy, &qz) == 9 &&
            lround(ct * 24) == row) {
            want_z = zz;
            /* the plane's normal, the body's y axis turned: its z is 2 (qy qz + qw qx) */
            double nz = 2 * (qy * qz + qw * qx) / (qw * qw + qx * qx + qy * qy + qz * qz);
            want_tilt = acos(fmin(fabs(nz), 1.0)) * 180.0 / M_PI;
            break;
        }
    }
    fclose(f);
    assert_true(isfinite(want_z));
    print_message("evolve mode: t = %.4f T shows height %.6g L_c, tilt %.2f deg; evolve gives "
                  "%.9g L_c, %.5f deg\n", t, z, tilt, want_z, want_tilt);
    ASSERT_ABS(t, (double)row / 24, 5e-5); /* shown with 4 decimals */
    ASSERT_REL(z, want_z, 5e-6);           /* 6 digits */
    ASSERT_ABS(tilt, want_tilt, 5e-3 + 1e-9); /* 2 decimals */

    /* z0 up a step while paused: from t = 0 at 1.1 L_c, flat */
    tmux(NULL, 0, "send-keys -t bac Up Up Right");
    EXPECT_SCREEN("z0       1.1 L_c", NULL, 3);
    EXPECT_SCREEN("│ t       0.0000 T", NULL, 5);
    EXPECT_SCREEN("│ height  1.1 L_c", NULL, 1);
    EXPECT_SCREEN("│ tilt    0.00 deg", NULL, 1);
    tmux(NULL, 0, "send-keys -t bac Space");
    wait_height_changes(1.1, 20);
    /* N_lambda too (paused again): from t = 0, at the same z0 */
    tmux(NULL, 0, "send-keys -t bac Space Down Down Right");
    EXPECT_SCREEN("N_lambda 0.25", NULL, 3);
    EXPECT_SCREEN("│ t       0.0000 T", NULL, 5);
    EXPECT_SCREEN("│ height  1.1 L_c", NULL, 1);
    /* e: the period explorer, and back */
    tmux(NULL, 0, "send-keys -t bac e");
    EXPECT_SCREEN("colony, lab frame", NULL, 5);
    tmux(NULL, 0, "send-keys -t bac e");
    EXPECT_SCREEN("height of the centre above the wall", NULL, 5);
    tmux(NULL, 0, "send-keys -t bac q");
    EXPECT_SCREEN("BAC_EXIT=0", NULL, 4);
    expect_restored_and_quiet();
}

/* The program (the pane shell's child) killed by sig: the terminal is
 * restored and the exit status is 128 + sig. */
static void signal_restores(int sig)
{
    start("--nrods 6 --aspect 4 --quality preview");
    EXPECT_SCREEN("controls", NULL, 5);
    /* the program is the pane shell's child */
    char out[64], path[128], kids[256] = "";
    tmux(out, sizeof out, "display-message -p -t bac '#{pane_pid}'");
    long sh = atol(out);
    assert_true(sh > 0);
    snprintf(path, sizeof path, "/proc/%ld/task/%ld/children", sh, sh);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    if (!fgets(kids, sizeof kids, f))
        kids[0] = '\0';
    fclose(f);
    long pid = atol(kids);
    assert_true(pid > 0);
    assert_int_equal(kill((pid_t)pid, sig), 0);
    char want[32];
    snprintf(want, sizeof want, "BAC_EXIT=%d", 128 + sig);
    EXPECT_SCREEN(want, NULL, 4);
    expect_restored_and_quiet();
}

static void test_sigterm_restores(void **state)
{
    (void)state;
    signal_restores(SIGTERM);
}

/* issue 13: SIGQUIT (by kill, and Ctrl-\ at the keyboard) and SIGHUP too */
static void test_sigquit_sighup_restore(void **state)
{
    (void)state;
    signal_restores(SIGQUIT);
    tmux(NULL, 0, "kill-session -t bac");
    signal_restores(SIGHUP);
    tmux(NULL, 0, "kill-session -t bac");
    start("--nrods 6 --aspect 4 --quality preview");
    EXPECT_SCREEN("controls", NULL, 5);
    tmux(NULL, 0, "send-keys -t bac C-\\\\");
    EXPECT_SCREEN("BAC_EXIT=131", NULL, 4);
    expect_restored_and_quiet();
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_explore_and_quit, setup, teardown),
        cmocka_unit_test_setup_teardown(test_anchored_scene, setup, teardown),
        cmocka_unit_test_setup_teardown(test_gait_file, setup, teardown),
        cmocka_unit_test_setup_teardown(test_written_command, setup, teardown),
        cmocka_unit_test_setup_teardown(test_evolve_mode, setup, teardown),
        cmocka_unit_test_setup_teardown(test_sigterm_restores, setup, teardown),
        cmocka_unit_test_setup_teardown(test_sigquit_sighup_restore, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
