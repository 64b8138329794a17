/*
 * test_golden.c: every number the program printed before the redesign of
 * issue 10 is printed again. For each scene of tests/data/golden/cases.txt
 * the real program (build/bacillaria or $BAC_BIN) runs `run --threads 2
 * FLAGS --out DIR`, and every number of DIR/summary.json and
 * DIR/timeseries.csv is compared with the recorded one under
 * tests/data/golden/NAME/ (scripts/golden-record wrote them at commit
 * f473064):
 *
 *     |got - want| <= 1e-12 |want| + 1e-14
 *
 * (the absolute floor for values that are round-off around zero, such as
 * U_x ~ 1e-16). Strings must be equal, except those that describe the
 * machine or the invocation (commit, command, BLAS build, wall time). Keys
 * the program adds later are allowed; a recorded key that disappears is a
 * failure.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include <sys/wait.h>
#include <unistd.h>

#define GOLDEN "tests/data/golden"
#define REL_TOL 1e-12
#define ABS_TOL 1e-14

static const char *bin(void)
{
    const char *b = getenv("BAC_BIN");
    return b ? b : "build/bacillaria";
}

static int ignored(const char *key)
{
    static const char *const keys[] = {"wall_seconds", "commit", "command", "blas",
                                       "blas_core", "seconds", NULL};
    for (int i = 0; keys[i]; i++)
        if (strcmp(key, keys[i]) == 0)
            return 1;
    return 0;
}

static int close_enough(double got, double want)
{
    return fabs(got - want) <= REL_TOL * fabs(want) + ABS_TOL;
}

/* Compare want (recorded) with got (new) recursively; count mismatches. */
static int compare(const char *scene, const char *path, json_t *want, json_t *got)
{
    if (json_is_object(want)) {
        if (!json_is_object(got)) {
            print_error("%s: %s is no longer an object\n", scene, path);
            return 1;
        }
        int bad = 0;
        const char *key;
        json_t *v;
        json_object_foreach(want, key, v) {
            if (ignored(key))
                continue;
            char sub[256];
            snprintf(sub, sizeof sub, "%s.%s", path, key);
            json_t *g = json_object_get(got, key);
            if (!g) {
                print_error("%s: key %s missing\n", scene, sub);
                bad++;
                continue;
            }
            bad += compare(scene, sub, v, g);
        }
        return bad;
    }
    if (json_is_number(want)) {
        if (!json_is_number(got)) {
            print_error("%s: %s is no longer a number\n", scene, path);
            return 1;
        }
        double w = json_number_value(want), g = json_number_value(got);
        if (!close_enough(g, w)) {
            print_error("%s: %s = %.17g, recorded %.17g (diff %.3g)\n", scene, path, g, w,
                        fabs(g - w));
            return 1;
        }
        return 0;
    }
    if (!json_equal(want, got)) {
        char *ws = json_dumps(want, JSON_ENCODE_ANY), *gs = json_dumps(got, JSON_ENCODE_ANY);
        print_error("%s: %s = %s, recorded %s\n", scene, path, gs ? gs : "?", ws ? ws : "?");
        free(ws);
        free(gs);
        return 1;
    }
    return 0;
}

/* timeseries.csv: the same header and, cell by cell, the same numbers. */
static int compare_csv(const char *scene, const char *want_path, const char *got_path)
{
    char *w = test_slurp(want_path), *g = test_slurp(got_path);
    if (!w || !g) {
        print_error("%s: cannot read %s or %s\n", scene, want_path, got_path);
        free(w);
        free(g);
        return 1;
    }
    int bad = 0, line = 1;
    char *sw, *sg;
    char *lw = strtok_r(w, "\n", &sw), *lg = strtok_r(g, "\n", &sg);
    if (!lw || !lg || strcmp(lw, lg) != 0) {
        print_error("%s: timeseries header changed: '%s' against '%s'\n", scene,
                    lg ? lg : "", lw ? lw : "");
        bad++;
    }
    while (!bad) {
        lw = strtok_r(NULL, "\n", &sw);
        lg = strtok_r(NULL, "\n", &sg);
        line++;
        if (!lw || !lg) {
            if (lw || lg) {
                print_error("%s: timeseries has %s rows than recorded (line %d)\n", scene,
                            lw ? "fewer" : "more", line);
                bad++;
            }
            break;
        }
        char *pw = lw, *pg = lg;
        for (int col = 1;; col++) {
            char *ew, *eg;
            double vw = strtod(pw, &ew), vg = strtod(pg, &eg);
            if (ew == pw || eg == pg || !close_enough(vg, vw)) {
                print_error("%s: timeseries line %d column %d: %.17g, recorded %.17g\n", scene,
                            line, col, vg, vw);
                bad++;
                break;
            }
            if (*ew != *eg) {
                print_error("%s: timeseries line %d: column count changed\n", scene, line);
                bad++;
                break;
            }
            if (*ew != ',')
                break;
            pw = ew + 1;
            pg = eg + 1;
        }
    }
    free(w);
    free(g);
    return bad;
}

static int run_scene(const char *name, char *flags, const char *dir)
{
    char *argv[64];
    int n = 0;
    argv[n++] = (char *)bin();
    argv[n++] = "run";
    argv[n++] = "--threads";
    argv[n++] = "2";
    for (char *sv, *tok = strtok_r(flags, " \t", &sv); tok && n < 60;
         tok = strtok_r(NULL, " \t", &sv))
        argv[n++] = tok;
    argv[n++] = "--out";
    argv[n++] = (char *)dir;
    argv[n] = NULL;
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        if (!freopen("/dev/null", "w", stdout))
            _exit(126);
        execv(argv[0], argv);
        _exit(127);
    }
    int st;
    waitpid(pid, &st, 0);
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
        print_error("%s: bacillaria run exited with status %d\n", name,
                    WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st));
        return 1;
    }
    return 0;
}

static void test_every_recorded_number(void **state)
{
    (void)state;
    FILE *f = fopen(GOLDEN "/cases.txt", "r");
    assert_non_null(f);
    char tmp[] = "/tmp/bac_goldenXXXXXX";
    assert_non_null(mkdtemp(tmp));
    char line[1024];
    int scenes = 0, bad = 0;
    while (fgets(line, sizeof line, f)) {
        line[strcspn(line, "\n")] = '\0';
        if (line[0] == '#' || line[0] == '\0')
            continue;
        char *flags = line + strcspn(line, " ");
        if (*flags)
            *flags++ = '\0';
        char dir[1100], want[1200], got[1200];
        snprintf(dir, sizeof dir, "%s/%s", tmp, line);
        if (run_scene(line, flags, dir)) {
            bad++;
            continue;
        }
        snprintf(want, sizeof want, GOLDEN "/%s/summary.json", line);
        snprintf(got, sizeof got, "%s/summary.json", dir);
        json_error_t je;
        json_t *jw = json_load_file(want, 0, &je), *jg = json_load_file(got, 0, &je);
        assert_non_null(jw);
        if (!jg) {
            print_error("%s: %s: %s\n", line, got, je.text);
            bad++;
        } else {
            bad += compare(line, "summary", jw, jg);
        }
        json_decref(jw);
        json_decref(jg);
        snprintf(want, sizeof want, GOLDEN "/%s/timeseries.csv", line);
        snprintf(got, sizeof got, "%s/timeseries.csv", dir);
        bad += compare_csv(line, want, got);
        unlink(got);
        snprintf(got, sizeof got, "%s/summary.json", dir);
        unlink(got);
        rmdir(dir);
        scenes++;
    }
    fclose(f);
    rmdir(tmp);
    print_message("golden: %d scenes compared, %d mismatches\n", scenes, bad);
    assert_true(scenes >= 25);
    assert_int_equal(bad, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_recorded_number),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
