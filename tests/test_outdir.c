/*
 * test_outdir.c: a result folder holds one whole result (issue 21, items 7
 * and 8), run as a user runs the program (build/bacillaria, or $BAC_BIN).
 *
 * run --out DIR: runs of different kinds (free, --wall, --body flagellum)
 * one after another into one folder leave exactly the last run's files
 * (no path.csv of a free run beside a wall run's summary, no forces.csv
 * beside a flagellum's); files of the user's own are kept; the same into
 * the current folder (--out .).
 *
 * Killed runs: the run is killed (SIGKILL, by strace's syscall injection:
 * `strace -e inject=SYSCALL:signal=SIGKILL:when=K`) at the first and
 * last of its calls of each of rename, renameat, renameat2 and unlinkat,
 * and the middle one of the renames (counted by a run under strace first;
 * strace counts each syscall apart). In a folder bacillaria made, what is left is
 * always one whole result, the old or the new: summary.json and the CSV
 * files beside it from the same run (its samples and nrods against the
 * rows of each file) and no file of the other run. In the user's own
 * folder summary.json is the seal: absent, or whole with exactly its
 * run's files beside it; the user's file is untouched. The next run
 * removes what the killed one left (no hidden temporary in the folder,
 * no staging folder beside it).
 *
 * render --vtk: the same for a series (frames.pvd names exactly the VTK
 * files in the folder, each file whole, one rod count in all of them, a
 * shorter series after a longer one leaves no stale frame) and for the
 * mean flow's three files (the grid of mean_flow.vts and the rods of
 * mean_flow_rods.vtp from one run).
 *
 * A staging folder that a live bacillaria holds (its flock) is left alone
 * by another run; once released it is removed, as are the temporaries
 * (.NAME.tmpXXXXXX) that earlier versions left of run's names.
 *
 * Without strace (Debian package strace) the killed-run tests are skipped
 * and say so. The runs are at --quality preview, a few samples: about 0.2 s
 * each.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <dirent.h>
#include <fcntl.h>
#include <jansson.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "test_util.h"

static char bin_path[PATH_MAX];
static char root[256]; /* this program's folder under /tmp */
static int have_strace;

static const char *bin(void)
{
    if (!bin_path[0]) {
        const char *b = getenv("BAC_BIN");
        if (!realpath(b ? b : "build/bacillaria", bin_path))
            snprintf(bin_path, sizeof bin_path, "%s", b ? b : "build/bacillaria");
    }
    return bin_path;
}

/* In a child about to run under strace: LeakSanitizer cannot work under
 * ptrace (make check's build; it says so and exits 1), so a traced run
 * checks no leaks; the untraced runs still do. */
static void no_leak_check_under_ptrace(void)
{
    const char *o = getenv("ASAN_OPTIONS");
    char buf[1024];
    snprintf(buf, sizeof buf, "%s%sdetect_leaks=0", o ? o : "", o && *o ? ":" : "");
    setenv("ASAN_OPTIONS", buf, 1);
}

/* Run the program with args in folder cwd (NULL: here), under strace with
 * the injection inject (strace's -e inject=..., on the syscall trace) when
 * given. Output to /dev/null. The exit status, or 128 + the signal that
 * ended it. */
static int run_traced(const char *cwd, const char *trace, const char *inject,
                      const char *const *args)
{
    char *argv[80];
    int n = 0;
    char tr[64], in[128];
    if (inject) {
        snprintf(tr, sizeof tr, "trace=%s", trace);
        snprintf(in, sizeof in, "inject=%s", inject);
        const char *pre[] = {"strace", "-f", "-qq", "-o", "/dev/null", "-e", tr, "-e", in};
        for (size_t i = 0; i < sizeof pre / sizeof pre[0]; i++)
            argv[n++] = (char *)pre[i];
    }
    argv[n++] = (char *)bin();
    for (int i = 0; args[i] && n < 79; i++)
        argv[n++] = (char *)args[i];
    argv[n] = NULL;
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        int nul = open("/dev/null", O_WRONLY);
        dup2(nul, 1);
        dup2(nul, 2);
        if (cwd && chdir(cwd) != 0)
            _exit(126);
        if (inject)
            no_leak_check_under_ptrace();
        execvp(argv[0], argv);
        _exit(127);
    }
    int st;
    assert_int_equal(waitpid(pid, &st, 0), pid);
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

/* The same killed (SIGKILL) at the k-th call of the syscall sc, when sc. */
static int runv(const char *cwd, const char *sc, int k, const char *const *args)
{
    char in[128];
    if (sc)
        snprintf(in, sizeof in, "%s:signal=SIGKILL:when=%d", sc, k);
    return run_traced(cwd, sc, sc ? in : NULL, args);
}

static void sh(const char *fmt, ...)
{
    char cmd[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd, fmt, ap);
    va_end(ap);
    assert_int_equal(system(cmd), 0);
}

static int exists(const char *dir, const char *name)
{
    char p[PATH_MAX];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    return access(p, F_OK) == 0;
}

/* Data rows of DIR/name (lines after the header), -1 if it is not there. */
static int rows(const char *dir, const char *name)
{
    char p[PATH_MAX];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    char *s = test_slurp(p);
    if (!s)
        return -1;
    int n = 0;
    for (char *c = s; *c; c++)
        n += *c == '\n';
    free(s);
    return n - 1;
}

/* A free folder to work in: ROOT/name, removed and made again. */
static const char *fresh(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", root, name);
    sh("rm -rf '%s' && mkdir -p '%s'", buf, root);
    return buf;
}

/* No leftovers of a killed run: in DIR no hidden name but the marker
 * bacillaria's own folders carry (.bacillaria-out) and the user's
 * (.notes), beside DIR no hidden folder named after it. */
static void no_leftovers(const char *dir)
{
    DIR *d = opendir(dir);
    assert_non_null(d);
    struct dirent *e;
    while ((e = readdir(d)))
        if (e->d_name[0] == '.' && strcmp(e->d_name, ".") && strcmp(e->d_name, "..") &&
            strcmp(e->d_name, ".bacillaria-out") && strcmp(e->d_name, ".notes")) {
            print_error("%s: left over: %s\n", dir, e->d_name);
            fail();
        }
    closedir(d);
    char parent[PATH_MAX], prefix[300];
    snprintf(parent, sizeof parent, "%s", dir);
    char *slash = strrchr(parent, '/');
    assert_non_null(slash);
    snprintf(prefix, sizeof prefix, ".%s.", slash + 1);
    *slash = '\0';
    d = opendir(parent);
    assert_non_null(d);
    while ((e = readdir(d)))
        if (!strncmp(e->d_name, prefix, strlen(prefix))) {
            print_error("%s: left over beside it: %s\n", dir, e->d_name);
            fail();
        }
    closedir(d);
}

/* The user's own files in a folder, and the check that they are as made. */
static void user_files(const char *dir)
{
    sh("mkdir -p '%s' && printf 'my notes\\n' > '%s/notes.txt' && printf 'x\\n' > '%s/.notes'",
       dir, dir, dir);
}

static void user_files_kept(const char *dir)
{
    char p[PATH_MAX];
    snprintf(p, sizeof p, "%s/notes.txt", dir);
    char *s = test_slurp(p);
    assert_non_null(s);
    assert_string_equal(s, "my notes\n");
    free(s);
    snprintf(p, sizeof p, "%s/.notes", dir);
    s = test_slurp(p);
    assert_non_null(s);
    assert_string_equal(s, "x\n");
    free(s);
}

/* What identifies a run's result: its samples and rods, and its kind. */
typedef struct {
    int samples, nrods, held, forces;
} run_id;

/* DIR holds one whole result of run --out with --periods 1: summary.json
 * reads (whole JSON) and every file beside it is its run's (rows against
 * its samples and nrods), and exactly the files of its kind are there.
 * 1 with *id; 0 when there is no summary.json; a mix fails. */
static int check_run(const char *dir, run_id *id)
{
    char p[PATH_MAX];
    snprintf(p, sizeof p, "%s/summary.json", dir);
    if (access(p, F_OK) != 0)
        return 0;
    json_error_t je;
    json_t *j = json_load_file(p, 0, &je);
    if (!j) {
        print_error("%s: not whole JSON: %s\n", p, je.text);
        fail();
    }
    id->samples = (int)json_integer_value(json_object_get(j, "samples"));
    id->nrods = (int)json_integer_value(json_object_get(j, "nrods"));
    id->held = json_is_true(json_object_get(j, "wall"));
    id->forces = !json_is_null(json_object_get(j, "S_max"));
    json_decref(j);
    int ts = rows(dir, "timeseries.csv"), fc = rows(dir, "forces.csv"),
        pa = rows(dir, "path.csv");
    int want_fc = id->forces ? id->samples * (id->nrods - 1) : -1;
    int want_pa = id->held ? -1 : id->samples + 1;
    if (ts != id->samples || fc != want_fc || pa != want_pa) {
        print_error("%s: a mix: summary.json says %d samples, %d rods%s%s; timeseries.csv has "
                    "%d rows (want %d), forces.csv %d (want %d), path.csv %d (want %d; -1: "
                    "none)\n",
                    dir, id->samples, id->nrods, id->held ? ", held" : "",
                    id->forces ? ", forces" : "", ts, id->samples, fc, want_fc, pa, want_pa);
        fail();
    }
    return 1;
}

static int same_run(const run_id *a, const run_id *b)
{
    return a->samples == b->samples && a->nrods == b->nrods && a->held == b->held &&
           a->forces == b->forces;
}

/* A run that completed: its result is there, and nothing left over. */
static void expect_run(const char *dir, int samples, int nrods, int held, int forces)
{
    run_id id;
    assert_int_equal(check_run(dir, &id), 1);
    run_id want = {samples, nrods, held, forces};
    if (!same_run(&id, &want)) {
        print_error("%s: result of %d samples, %d rods (held %d, forces %d); want %d, %d (%d, "
                    "%d)\n",
                    dir, id.samples, id.nrods, id.held, id.forces, samples, nrods, held,
                    forces);
        fail();
    }
    no_leftovers(dir);
}

/* Runs of each kind into one folder: exactly the last one's files. where:
 * "made" (bacillaria makes the folder), "user" (the user's folder with
 * files of their own), "cwd" (the same as the current folder, --out .). */
static void kinds_in(const char *where)
{
    char d[512];
    fresh(d, sizeof d, where);
    int user = strcmp(where, "made") != 0, cwd = !strcmp(where, "cwd");
    if (user)
        user_files(d);
    const char *out = cwd ? "." : d, *in = cwd ? d : NULL;
    const char *const free_run[] = {"run", "--quality", "preview", "--nrods", "4", "--samples",
                                    "12", "--out", out, NULL};
    const char *const wall_run[] = {"run", "--wall", "--quality", "preview", "--nrods", "6",
                                    "--samples", "16", "--out", out, NULL};
    const char *const flag_run[] = {"run", "--body", "flagellum", "--quality", "preview",
                                    "--samples", "12", "--out", out, NULL};
    assert_int_equal(runv(in, NULL, 0, free_run), 0);
    expect_run(d, 12, 4, 0, 1);
    assert_int_equal(runv(in, NULL, 0, wall_run), 0);
    expect_run(d, 16, 6, 1, 1); /* the free run's path.csv is gone */
    assert_int_equal(runv(in, NULL, 0, flag_run), 0);
    expect_run(d, 12, 50, 0, 0); /* the wall run's forces.csv is gone */
    assert_int_equal(runv(in, NULL, 0, free_run), 0);
    expect_run(d, 12, 4, 0, 1);
    if (user)
        user_files_kept(d);
}

static void test_run_kinds(void **state)
{
    (void)state;
    kinds_in("made");
    kinds_in("user");
    kinds_in("cwd");
}

/* The syscalls a kill is injected at: every rename (the staged files, the
 * exchange, the moves in place) and every removal (the seal, stale files,
 * the old folder after an exchange). */
static const char *const syscalls[] = {"rename", "renameat", "renameat2", "unlinkat"};
#define NSYSCALLS (int)(sizeof syscalls / sizeof syscalls[0])

/* A result A, then B killed at its K-th call of a syscall: which result
 * is there. state() says 'a', 'b', or 0 (no seal: allowed in the user's
 * folder only) and fails on a mix. */
typedef struct {
    const char *where, *dir;
    const char *const *a, *const *b; /* the old result's command, the killed one's */
    void (*expect_a)(const char *dir); /* A whole, nothing left over */
    void (*expect_b)(const char *dir);
    int (*state)(const char *dir);
    int allow_none;
} kill_case;

/* B's calls of each syscall, counted by one run of it under strace (which
 * is then B run whole). */
static void count_calls(const kill_case *kc, int *n)
{
    char log[PATH_MAX], trace[128];
    snprintf(log, sizeof log, "%s/strace.log", root);
    snprintf(trace, sizeof trace, "trace=%s,%s,%s,%s", syscalls[0], syscalls[1], syscalls[2],
             syscalls[3]);
    char *argv[80];
    int m = 0;
    const char *pre[] = {"strace", "-f", "-qq", "-o", log, "-e", trace};
    for (size_t i = 0; i < sizeof pre / sizeof pre[0]; i++)
        argv[m++] = (char *)pre[i];
    argv[m++] = (char *)bin();
    for (int i = 0; kc->b[i] && m < 79; i++)
        argv[m++] = (char *)kc->b[i];
    argv[m] = NULL;
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        int nul = open("/dev/null", O_WRONLY);
        dup2(nul, 1);
        dup2(nul, 2);
        no_leak_check_under_ptrace();
        execvp(argv[0], argv);
        _exit(127);
    }
    int st;
    assert_int_equal(waitpid(pid, &st, 0), pid);
    assert_true(WIFEXITED(st) && WEXITSTATUS(st) == 0);
    kc->expect_b(kc->dir);
    char *text = test_slurp(log);
    assert_non_null(text);
    for (int s = 0; s < NSYSCALLS; s++) {
        char pat[32];
        snprintf(pat, sizeof pat, " %s(", syscalls[s]);
        n[s] = 0;
        for (const char *at = strstr(text, pat); at; at = strstr(at + 1, pat))
            n[s]++;
    }
    free(text);
    unlink(log);
}

/* Kill B at its first and last call of each syscall (and the middle one of
 * rename and renameat), A restored before each (which also removes what
 * the killed B left). */
static void kill_points(const kill_case *kc)
{
    int n[NSYSCALLS], kills = 0, olds = 0, news = 0, none = 0;
    assert_int_equal(runv(NULL, NULL, 0, kc->a), 0);
    kc->expect_a(kc->dir);
    count_calls(kc, n);
    char counts[128] = "";
    for (int s = 0; s < NSYSCALLS; s++) {
        size_t l = strlen(counts);
        snprintf(counts + l, sizeof counts - l, "%s%s %d", s ? ", " : "", syscalls[s], n[s]);
        /* the middle too for the renames: a series half moved in */
        int mid = strncmp(syscalls[s], "rename", 6) == 0 && strcmp(syscalls[s], "renameat2");
        int pts[3] = {1, mid ? (n[s] + 1) / 2 : 1, n[s]};
        for (int p = 0; p < 3; p++) {
            if (n[s] == 0 || (p > 0 && pts[p] == pts[p - 1]) || (p == 2 && pts[2] == pts[0]))
                continue;
            assert_int_equal(runv(NULL, NULL, 0, kc->a), 0);
            kc->expect_a(kc->dir);
            int rc = runv(NULL, syscalls[s], pts[p], kc->b);
            if (rc != 128 + SIGKILL) {
                print_error("%s: B at %s #%d of %d: status %d, want killed\n", kc->dir,
                            syscalls[s], pts[p], n[s], rc);
                fail();
            }
            kills++;
            int got = kc->state(kc->dir);
            if (!got && !kc->allow_none) {
                print_error("%s: killed at %s #%d: no result at all\n", kc->dir, syscalls[s],
                            pts[p]);
                fail();
            }
            olds += got == 'a';
            news += got == 'b';
            none += !got;
        }
    }
    print_message("%s %s %s ..., %s folder (calls: %s): %d kills left the old result %d "
                  "times, the new %d, none %d\n",
                  kc->b[0], kc->b[1], kc->b[2], kc->where, counts, kills, olds, news, none);
    assert_true(kills >= 2); /* kills happened: the test can fail */
    /* the next run removes what the last kill left */
    assert_int_equal(runv(NULL, NULL, 0, kc->a), 0);
    kc->expect_a(kc->dir);
}

static const run_id run_a = {12, 4, 0, 1}, run_b = {16, 6, 1, 1};
static void expect_run_a(const char *dir) { expect_run(dir, 12, 4, 0, 1); }
static void expect_run_b(const char *dir) { expect_run(dir, 16, 6, 1, 1); }

static int state_run(const char *dir)
{
    run_id id;
    if (!check_run(dir, &id))
        return 0;
    if (same_run(&id, &run_a))
        return 'a';
    if (same_run(&id, &run_b))
        return 'b';
    print_error("%s: a result of neither run\n", dir);
    fail();
    return -1;
}

/* A free run A, then a wall run B (another kind: no path.csv) killed. */
static void killed_in(const char *where)
{
    char d[512];
    fresh(d, sizeof d, where);
    int user = strcmp(where, "made") != 0;
    if (user)
        user_files(d);
    const char *const a[] = {"run", "--quality", "preview", "--nrods", "4", "--samples", "12",
                             "--out", d, NULL};
    const char *const b[] = {"run", "--wall", "--quality", "preview", "--nrods", "6",
                             "--samples", "16", "--out", d, NULL};
    kill_case kc = {where, d, a, b, expect_run_a, expect_run_b, state_run, user};
    kill_points(&kc);
    /* a file system that cannot exchange two folders (renameat2 EINVAL):
     * the files are put in place one by one instead, summary.json last */
    assert_int_equal(run_traced(NULL, "renameat2", "renameat2:error=EINVAL", b), 0);
    expect_run_b(d);
    if (user)
        user_files_kept(d);
}

static void test_run_killed(void **state)
{
    (void)state;
    if (!have_strace) {
        print_message("test_run_killed: strace not found (Debian package strace): skipped\n");
        skip();
    }
    killed_in("made");
    killed_in("user");
}

/* frames.pvd's file names (malloc'd strings into names, at most cap). */
static int pvd_files(const char *text, char **names, int cap)
{
    int n = 0;
    for (const char *at = strstr(text, "file=\""); at && n < cap;
         at = strstr(at + 1, "file=\"")) {
        const char *s = at + 6, *e = strchr(s, '"');
        assert_non_null(e);
        names[n++] = strndup(s, (size_t)(e - s));
    }
    return n;
}

/* A VTK file is whole: it ends its root element. */
static int vtk_whole(const char *text)
{
    size_t n = strlen(text);
    return n > 12 && !strcmp(text + n - 11, "</VTKFile>\n");
}

/* The integer value of attribute attr="..." first in text, or -1. */
static int attr_int(const char *text, const char *attr)
{
    char pat[64];
    snprintf(pat, sizeof pat, "%s=\"", attr);
    const char *at = strstr(text, pat);
    return at ? atoi(at + strlen(pat)) : -1;
}

static int is_series_name(const char *s)
{
    if (!strcmp(s, "frames.pvd"))
        return 1;
    if (strncmp(s, "frame", 5))
        return 0;
    size_t n = strlen(s);
    return n > 4 && (!strcmp(s + n - 4, ".vts") || !strcmp(s + n - 4, ".vtp"));
}

/* DIR holds one whole VTK series: frames.pvd names exactly the VTK files
 * there are, each whole, the rods files all with one rod count. 1 with
 * *frames and *nrods; 0 when there is no frames.pvd; a mix fails. */
static int check_series(const char *dir, int *frames, int *nrods)
{
    char p[PATH_MAX];
    snprintf(p, sizeof p, "%s/frames.pvd", dir);
    char *pvd = test_slurp(p);
    if (!pvd)
        return 0;
    if (!vtk_whole(pvd)) {
        print_error("%s: not whole\n", p);
        fail();
    }
    char *names[64];
    int n = pvd_files(pvd, names, 64);
    free(pvd);
    assert_true(n > 0 && n % 4 == 0);
    *frames = n / 4;
    *nrods = -1;
    for (int i = 0; i < n; i++) {
        snprintf(p, sizeof p, "%s/%s", dir, names[i]);
        char *t = test_slurp(p);
        if (!t || !vtk_whole(t)) {
            print_error("%s: named by frames.pvd, %s\n", p, t ? "not whole" : "missing");
            fail();
        }
        size_t l = strlen(names[i]);
        if (l > 9 && !strcmp(names[i] + l - 9, "_rods.vtp")) {
            int r = attr_int(t, "NumberOfLines");
            if (*nrods >= 0 && r != *nrods) {
                print_error("%s: %d rods, another frame of the series has %d: a mix\n", p, r,
                            *nrods);
                fail();
            }
            *nrods = r;
        }
        free(t);
    }
    /* no VTK file of the series family that frames.pvd does not name */
    DIR *d = opendir(dir);
    assert_non_null(d);
    struct dirent *e;
    while ((e = readdir(d))) {
        if (!is_series_name(e->d_name) || !strcmp(e->d_name, "frames.pvd"))
            continue;
        int named = 0;
        for (int i = 0; i < n && !named; i++)
            named = !strcmp(names[i], e->d_name);
        if (!named) {
            print_error("%s/%s: not in frames.pvd (%d frames): a stale frame\n", dir,
                        e->d_name, *frames);
            fail();
        }
    }
    closedir(d);
    for (int i = 0; i < n; i++)
        free(names[i]);
    return 1;
}

static void expect_series(const char *dir, int frames, int nrods)
{
    int f, r;
    assert_int_equal(check_series(dir, &f, &r), 1);
    if (f != frames || r != nrods) {
        print_error("%s: a series of %d frames of %d rods; want %d of %d\n", dir, f, r, frames,
                    nrods);
        fail();
    }
    no_leftovers(dir);
}

static void expect_series_a(const char *dir) { expect_series(dir, 3, 6); }
static void expect_series_b(const char *dir) { expect_series(dir, 2, 8); }

static int state_series(const char *dir)
{
    int f, r;
    if (!check_series(dir, &f, &r))
        return 0;
    if (f == 3 && r == 6)
        return 'a';
    if (f == 2 && r == 8)
        return 'b';
    print_error("%s: %d frames of %d rods: neither series\n", dir, f, r);
    fail();
    return -1;
}

/* A series of 3 frames of 6 rods (A), one of 2 frames of 8 (B), each
 * killed (kill_points); the folder holds A or B whole (or, in the user's
 * folder, no frames.pvd). Between, --time (one frame.* file set)
 * after a series leaves no frame_NNNNN behind. */
static void series_in(const char *where)
{
    char d[512];
    fresh(d, sizeof d, where);
    int user = strcmp(where, "made") != 0;
    if (user)
        user_files(d);
    const char *const a[] = {"render", "--vtk", "--frames", "3", "--nrods", "6", "--quality",
                             "preview", "--size", "160x90", "--out", d, NULL};
    const char *const b[] = {"render", "--vtk", "--frames", "2", "--nrods", "8", "--quality",
                             "preview", "--size", "160x90", "--out", d, NULL};
    const char *const one[] = {"render", "--vtk", "--time", "0.25", "--nrods", "6",
                               "--quality", "preview", "--size", "160x90", "--out", d, NULL};
    assert_int_equal(runv(NULL, NULL, 0, a), 0);
    expect_series(d, 3, 6);
    assert_int_equal(runv(NULL, NULL, 0, one), 0);
    expect_series(d, 1, 6);
    assert_true(exists(d, "frame.vts") && !exists(d, "frame_00000.vts"));
    assert_int_equal(runv(NULL, NULL, 0, b), 0);
    expect_series(d, 2, 8);
    assert_true(!exists(d, "frame.vts") && !exists(d, "frame_00002.vts"));
    if (have_strace) {
        kill_case kc = {where, d, a, b, expect_series_a, expect_series_b, state_series, user};
        kill_points(&kc);
    } else {
        print_message("render --vtk: strace not found (Debian package strace): killed "
                      "series not tested\n");
    }
    if (user)
        user_files_kept(d);
}

static void test_vtk_series(void **state)
{
    (void)state;
    series_in("made");
    series_in("user");
}

/* The mean flow's three files of one run: 1 with the grid's nx and the
 * rods; 0 when mean_flow.vts is not there; a file not whole fails. */
static int check_mean_flow(const char *dir, int *nx, int *nrods)
{
    const char *names[] = {"mean_flow.vts", "mean_flow_rods.vtp", "mean_flow_lines.vtp"};
    char *t[3];
    if (!exists(dir, names[0]))
        return 0;
    for (int i = 0; i < 3; i++) {
        char p[PATH_MAX];
        snprintf(p, sizeof p, "%s/%s", dir, names[i]);
        t[i] = test_slurp(p);
        if (!t[i] || !vtk_whole(t[i])) {
            print_error("%s: %s\n", p, t[i] ? "not whole" : "missing");
            fail();
        }
    }
    const char *ext = strstr(t[0], "WholeExtent=\"");
    assert_non_null(ext);
    *nx = atoi(ext + 15) + 1; /* "0 NX-1 0 0 0 NZ-1" */
    *nrods = attr_int(t[1], "NumberOfLines");
    for (int i = 0; i < 3; i++)
        free(t[i]);
    return 1;
}

static int state_mean(const char *dir)
{
    int nx, nr;
    if (!check_mean_flow(dir, &nx, &nr))
        return 0;
    if (nx == 21 && nr == 6)
        return 'a';
    if (nx == 11 && nr == 8)
        return 'b';
    print_error("%s: a grid of %d nodes with %d rods: a mix\n", dir, nx, nr);
    fail();
    return -1;
}

static void expect_mean_a(const char *dir)
{
    assert_int_equal(state_mean(dir), 'a');
    no_leftovers(dir);
}

static void expect_mean_b(const char *dir)
{
    assert_int_equal(state_mean(dir), 'b');
    no_leftovers(dir);
}

/* The mean flow of 6 rods on 21x9 nodes (A), then of 8 on 11x5 (B) killed
 * (kill_points): A or B whole, never A's grid with B's rods; a series
 * in the same folder is another result and stays. */
static void test_mean_flow(void **state)
{
    (void)state;
    char d[512];
    fresh(d, sizeof d, "mean");
    const char *const a[] = {"render", "--vtk", "--mean-flow", "--wall", "--nrods", "6",
                             "--samples", "8", "--vtk-grid", "21x9", "--quality", "preview",
                             "--size", "160x90", "--out", d, NULL};
    const char *const b[] = {"render", "--vtk", "--mean-flow", "--wall", "--nrods", "8",
                             "--samples", "8", "--vtk-grid", "11x5", "--quality", "preview",
                             "--size", "160x90", "--out", d, NULL};
    int nx, nr;
    assert_int_equal(runv(NULL, NULL, 0, a), 0);
    assert_int_equal(check_mean_flow(d, &nx, &nr), 1);
    assert_true(nx == 21 && nr == 6);
    if (have_strace) {
        kill_case kc = {"made", d, a, b, expect_mean_a, expect_mean_b, state_mean, 0};
        kill_points(&kc);
    }
    /* a series beside it is another result: both stay */
    const char *const ser[] = {"render", "--vtk", "--frames", "2", "--nrods", "6", "--quality",
                               "preview", "--size", "160x90", "--out", d, NULL};
    assert_int_equal(runv(NULL, NULL, 0, ser), 0);
    expect_series(d, 2, 6);
    assert_int_equal(runv(NULL, NULL, 0, a), 0);
    assert_int_equal(check_mean_flow(d, &nx, &nr), 1);
    assert_true(nx == 21 && nr == 6);
    expect_series(d, 2, 6);
}

/* A staging folder a live bacillaria holds is not removed by another run
 * into the same folder; once its holder is gone (here: the lock
 * released), the next run removes it, and the temporaries of run's names
 * that earlier versions left. */
static void test_live_staging(void **state)
{
    (void)state;
    char d[512], stage[512], file[600];
    fresh(d, sizeof d, "live");
    const char *const a[] = {"run", "--quality", "preview", "--nrods", "4", "--samples", "12",
                             "--out", d, NULL};
    assert_int_equal(runv(NULL, NULL, 0, a), 0);
    snprintf(stage, sizeof stage, "%s/.live.bacillaria-LIVE01", root);
    assert_int_equal(mkdir(stage, 0700), 0);
    snprintf(file, sizeof file, "%s/timeseries.csv", stage);
    FILE *f = fopen(file, "w");
    assert_non_null(f);
    fputs("t\n", f);
    fclose(f);
    int fd = open(stage, O_RDONLY | O_DIRECTORY);
    assert_true(fd >= 0);
    assert_int_equal(flock(fd, LOCK_EX | LOCK_NB), 0);
    assert_int_equal(runv(NULL, NULL, 0, a), 0);
    assert_int_equal(access(file, F_OK), 0); /* a live run's: kept */
    close(fd);                                /* its holder is gone */
    /* and the temporaries earlier versions left (.NAME.tmpXXXXXX) of the
     * names run writes; one of another name is not run's and stays */
    char tmp[600], other[600];
    snprintf(tmp, sizeof tmp, "%s/.summary.json.tmpAb12Cd", d);
    snprintf(other, sizeof other, "%s/.notes.txt.tmpAb12Cd", d);
    sh("printf '{' > '%s' && printf 'mine' > '%s'", tmp, other);
    assert_int_equal(runv(NULL, NULL, 0, a), 0);
    assert_true(access(stage, F_OK) != 0);
    assert_true(access(tmp, F_OK) != 0);
    assert_int_equal(access(other, F_OK), 0);
    assert_int_equal(unlink(other), 0);
    expect_run(d, 12, 4, 0, 1);
}

static int setup(void **state)
{
    (void)state;
    snprintf(root, sizeof root, "/tmp/bac_outdir_%d", (int)getpid());
    have_strace = system("command -v strace > /dev/null 2>&1") == 0;
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[400];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", root);
    return system(cmd) == 0 ? 0 : -1;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_run_kinds),
        cmocka_unit_test(test_run_killed),
        cmocka_unit_test(test_vtk_series),
        cmocka_unit_test(test_mean_flow),
        cmocka_unit_test(test_live_staging),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
