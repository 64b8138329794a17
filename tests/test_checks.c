/*
 * test_checks.c: the architecture checks that `make test` runs can fail
 * (issue 22, item 6). scripts/check-layers refuses an include from a lower
 * layer to a higher one (core < model < io < render < tui < cli), and
 * scripts/check-includes a cycle between two source files, and
 * scripts/check-functions a function of over 80 lines; each is run on
 * a small tree made here that breaks its rule (it must exit 1 and name
 * the file) and on one that keeps it (exit 0), and check-layers on the
 * project itself.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

static char root[] = "/tmp/bac_checksXXXXXX";

static void put(const char *rel, const char *text)
{
    char path[256];
    snprintf(path, sizeof path, "%s/%s", root, rel);
    char dir[256];
    snprintf(dir, sizeof dir, "%s", path);
    *strrchr(dir, '/') = '\0';
    char mk[300];
    snprintf(mk, sizeof mk, "mkdir -p '%s'", dir);
    assert_int_equal(system(mk), 0);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

/* The script's exit status and its output, run on the tree (check-layers
 * takes the tree as its argument; check-includes runs where it lies, so it
 * is copied into the tree's scripts/). */
static int run(const char *script, char *out, size_t cap)
{
    char cmd[512];
    if (strcmp(script, "check-includes"))
        snprintf(cmd, sizeof cmd, "scripts/%s '%s' 2>&1", script, root);
    else
        snprintf(cmd, sizeof cmd,
                 "mkdir -p '%s/scripts' && cp scripts/%s '%s/scripts/' && '%s/scripts/%s' 2>&1",
                 root, script, root, root, script);
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    size_t n = fread(out, 1, cap - 1, p);
    out[n] = '\0';
    int st = pclose(p);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static void fresh(void)
{
    char rm[96];
    snprintf(rm, sizeof rm, "rm -rf '%s'", root);
    assert_int_equal(system(rm), 0);
    assert_int_equal(mkdir(root, 0700), 0);
}

static void test_layers(void **state)
{
    (void)state;
    char out[4096];
    fresh();
    put("src/core/a.h", "int a(void);\n");
    put("src/core/a.c", "#include \"core/a.h\"\n#include \"model/b.h\"\n");
    put("src/model/b.h", "#include \"core/a.h\"\n");
    put("src/model/b.c", "#include \"model/b.h\"\n");
    assert_int_equal(run("check-layers", out, sizeof out), 1);
    assert_non_null(strstr(out, "src/core/a.c (core) includes model/"));
    put("src/core/a.c", "#include \"core/a.h\"\n");
    assert_int_equal(run("check-layers", out, sizeof out), 0);
    /* and the project keeps the order */
    FILE *p = popen("scripts/check-layers 2>&1", "r");
    assert_non_null(p);
    size_t n = fread(out, 1, sizeof out - 1, p);
    out[n] = '\0';
    assert_int_equal(pclose(p), 0);
    assert_non_null(strstr(out, "every include downward"));
}

static void test_cycles(void **state)
{
    (void)state;
    char out[4096];
    fresh();
    put("src/model/x.h", "int x(void);\n");
    put("src/model/x.c", "#include \"model/x.h\"\n#include \"model/y.h\"\n");
    put("src/model/y.h", "int y(void);\n");
    put("src/model/y.c", "#include \"model/y.h\"\n#include \"model/x.h\"\n");
    assert_int_equal(run("check-includes", out, sizeof out), 1);
    assert_non_null(strstr(out, "cycle"));
    put("src/model/y.c", "#include \"model/y.h\"\n");
    assert_int_equal(run("check-includes", out, sizeof out), 0);
    char rm[96];
    snprintf(rm, sizeof rm, "rm -rf '%s'", root);
    assert_int_equal(system(rm), 0);
}

/* A function's body of 81 lines fails, of 80 passes. */
static void test_function_length(void **state)
{
    (void)state;
    char out[4096];
    for (int body = 81; body >= 80; body--) {
        fresh();
        char text[8192];
        int n = snprintf(text, sizeof text, "static int f(void)\n{\n");
        for (int i = 0; i < body - 1; i++)
            n += snprintf(text + n, sizeof text - (size_t)n, "    (void)0;\n");
        snprintf(text + n, sizeof text - (size_t)n, "    return 0;\n}\n");
        put("src/model/f.c", text);
        int st = run("check-functions", out, sizeof out);
        if (body == 81) {
            assert_int_equal(st, 1);
            assert_non_null(strstr(out, "src/model/f.c:f is 81 lines, over 80"));
        } else {
            assert_int_equal(st, 0);
        }
    }
}

int main(void)
{
    if (!mkdtemp(root))
        return 1;
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_layers),
        cmocka_unit_test(test_cycles),
        cmocka_unit_test(test_function_length),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
