/*
 * test_memory.c: under an address-space limit (ulimit -v, ulimit -d) a
 * period either runs or fails as out of memory, in bounded time (issue 21,
 * item 1; docs/hacking.md, "Memory"). OpenBLAS 0.3.21 retries a failed map
 * of its work buffer forever, and the old program hung there: `ulimit -v
 * 700000; bacillaria run` never finished, and neither did 300000.
 *
 * In this process: the guard refuses before OpenBLAS would map (a limit
 * just above what is mapped now), the same process runs a period once the
 * limit is lifted, and a period whose second thread would not fit runs on
 * one with the same numbers. Through the program: the default scene runs
 * at 600 MB (the old floor was 730 MB: measured 2026-12-21, the new one
 * 394 MB; 204 MB since the program maps no GL, issue 22 item 7), and at
 * 150 MB, or with 100 MB of data, it exits 4 naming the limit; at 41
 * limits from 210 to 530 MB each run ends (a worker of OpenBLAS taking a
 * grown buffer hung about one run in five between 440 and 530 MB). Each
 * child is killed (by its pid) after 60 s, and that fails.
 *
 * AddressSanitizer maps terabytes of shadow memory: under make check no
 * limit can be set, so these cases are skipped there, saying so.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include <fcntl.h>
#include <signal.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "core/blas_guard.h"
#include "period/period.h"
#include "model/scene.h"
#include "test_util.h"

#if defined(__SANITIZE_ADDRESS__)
#define UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define UNDER_ASAN 1
#endif
#endif
#ifndef UNDER_ASAN
#define UNDER_ASAN 0
#endif

static int skip_asan(void)
{
    if (UNDER_ASAN)
        print_message("skipped: AddressSanitizer's shadow memory leaves no address-space "
                      "limit to test\n");
    return UNDER_ASAN;
}

static const char *bin(void)
{
    const char *b = getenv("BAC_BIN");
    return b ? b : "build/bacillaria";
}

/* What this process has mapped now, in bytes (/proc/self/status VmSize). */
static double mapped_now(void)
{
    FILE *f = fopen("/proc/self/status", "r");
    assert_non_null(f);
    char line[256];
    double v = -1;
    while (fgets(line, sizeof line, f))
        if (strncmp(line, "VmSize:", 7) == 0)
            v = 1024.0 * strtod(line + 7, NULL);
    fclose(f);
    assert_true(v > 0);
    return v;
}

static void set_as(rlim_t soft)
{
    struct rlimit rl;
    assert_int_equal(getrlimit(RLIMIT_AS, &rl), 0);
    rl.rlim_cur = soft;
    assert_int_equal(setrlimit(RLIMIT_AS, &rl), 0);
}

/* A small scene (8 rods, preview) on one thread. */
static void small_scene(bac_scene *s, bac_period_opts *o)
{
    bac_scene_defaults(s);
    s->nrods = 8;
    s->quality = BAC_QUALITY_PREVIEW;
    bac_period_opts_default(o);
    o->threads = 1;
}

/* Room for less than one buffer: the guard says out of memory at once
 * (OpenBLAS would have spun), and with the limit lifted the same process
 * computes a period: nothing was left stuck. */
static void test_guard_refuses_then_recovers(void **state)
{
    (void)state;
    if (skip_asan())
        return;
    bac_scene s;
    bac_period_opts o;
    small_scene(&s, &o);
    bac_err err;
    if (bac_blas_growth_bytes(1, 1) == 0) {
        print_message("skipped: the pool already holds a buffer\n");
        return;
    }
    set_as((rlim_t)(mapped_now() + 40e6));
    double room = bac_address_room();
    assert_true(room >= 0 && room < BAC_BLAS_BUFFER_BYTES);
    double t0 = (double)time(NULL);
    bac_period p;
    bac_status st = bac_period_compute(&s, &o, &p, &err);
    set_as(RLIM_INFINITY);
    assert_int_equal(st, BAC_ENOMEM);
    assert_non_null(strstr(err.msg, "ulimit -v"));
    assert_true((double)time(NULL) - t0 < 10);
    assert_true(bac_address_room() < 0);
    assert_int_equal(bac_period_compute(&s, &o, &p, &err), BAC_OK);
    assert_true(isfinite(p.U_swim) && p.U_swim != 0.0);
    bac_period_free(&p);
}

/* Two threads asked, room for one more buffer and not two: the period
 * runs on one thread (threads_fitted) with the numbers of one thread. */
static void test_threads_fitted(void **state)
{
    (void)state;
    if (skip_asan())
        return;
    bac_scene s;
    bac_period_opts o;
    small_scene(&s, &o);
    bac_err err;
    bac_period one;
    assert_int_equal(bac_period_compute(&s, &o, &one, &err), BAC_OK);
    /* the pool now holds a buffer for one caller; a second needs one more */
    o.threads = 2;
    double need2 = bac_blas_growth_bytes(2, 1);
    if (need2 == 0) {
        print_message("skipped: the pool already holds two buffers\n");
        bac_period_free(&one);
        return;
    }
    set_as((rlim_t)(mapped_now() + 0.5 * need2));
    bac_period_estimate e;
    assert_int_equal(bac_period_estimate_scene(&s, &o, &e, &err), BAC_OK);
    bac_period two;
    bac_status st = bac_period_compute(&s, &o, &two, &err);
    set_as(RLIM_INFINITY);
    assert_int_equal(st, BAC_OK);
    assert_int_equal(e.threads, 1);
    assert_int_equal(e.threads_fitted, 1);
    ASSERT_REL(two.U_swim, one.U_swim, 1e-12);
    bac_period_free(&one);
    bac_period_free(&two);
}

typedef struct {
    int status;
    double seconds;
    char err[4096];
} child;

/* The program with args under a limit (resource, kB); killed by its pid
 * after 60 s (status 124). */
static void run_limited(int resource, long kb, const char *const *args, child *c)
{
    char terr[] = "/tmp/bac_mem_errXXXXXX";
    int fe = mkstemp(terr);
    assert_true(fe >= 0);
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        struct rlimit rl = {.rlim_cur = (rlim_t)kb * 1024, .rlim_max = (rlim_t)kb * 1024};
        if (setrlimit(resource, &rl) != 0)
            _exit(126);
        int dn = open("/dev/null", O_WRONLY);
        dup2(dn, 1);
        dup2(fe, 2);
        char *argv[16];
        int n = 0;
        argv[n++] = (char *)bin();
        for (int i = 0; args[i] && n < 15; i++)
            argv[n++] = (char *)args[i];
        argv[n] = NULL;
        execv(argv[0], argv);
        _exit(127);
    }
    int st = 0;
    c->status = -1;
    for (int k = 0; k < 600; k++) {
        pid_t w = waitpid(pid, &st, WNOHANG);
        if (w == pid) {
            c->status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
            break;
        }
        struct timespec d = {0, 100000000};
        nanosleep(&d, NULL);
    }
    if (c->status < 0) {
        kill(pid, SIGKILL);
        waitpid(pid, &st, 0);
        c->status = 124;
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    c->seconds = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    lseek(fe, 0, SEEK_SET);
    ssize_t r = read(fe, c->err, sizeof c->err - 1);
    c->err[r > 0 ? r : 0] = '\0';
    close(fe);
    unlink(terr);
}

static void test_program_under_limits(void **state)
{
    (void)state;
    if (skip_asan())
        return;
    const char *const def[] = {"run", NULL};
    child c;
    /* runs at 600 MB (hung below 730 MB), and at every limit of the band
     * where OpenBLAS's worker is counted (440 to 530 MB: a worker taking a
     * grown buffer hung about one run in five there) and of the one thread
     * below it, each once */
    long limits[64];
    int nl = 0;
    limits[nl++] = 600000;
    for (long kb = 210000; kb <= 530000 && nl < 64; kb += 8000)
        limits[nl++] = kb;
    for (int i = 0; i < nl; i++) {
        run_limited(RLIMIT_AS, limits[i], def, &c);
        if (c.status != 0)
            print_error("ulimit -v %ld: status %d after %.1f s: %s\n", limits[i], c.status,
                        c.seconds, c.err);
        assert_int_equal(c.status, 0);
    }
    /* out of memory, said in one line, at 150 MB and with 100 MB of data
     * (the program without the renderer's libraries, issue 22 item 7, runs
     * down to 205 MB and says it from 200 MB to below 80 MB; it ran down to
     * 393 MB with them, so this limit was 300 MB) */
    const struct {
        int resource;
        long kb;
    } low[] = {{RLIMIT_AS, 150000}, {RLIMIT_DATA, 100000}};
    for (int i = 0; i < 2; i++) {
        run_limited(low[i].resource, low[i].kb, def, &c);
        if (c.status != 4)
            print_error("limit %d, %ld kB: status %d after %.1f s: %s\n", low[i].resource,
                        low[i].kb, c.status, c.seconds, c.err);
        assert_int_equal(c.status, 4);
        assert_non_null(strstr(c.err, "out of memory"));
        assert_non_null(strstr(c.err, "ulimit -v"));
        char *nl = strchr(c.err, '\n');
        assert_true(nl && nl[1] == '\0');
        assert_true(c.seconds < 30);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_guard_refuses_then_recovers),
        cmocka_unit_test(test_threads_fitted),
        cmocka_unit_test(test_program_under_limits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
