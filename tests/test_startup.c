/*
 * test_startup.c: a command that draws nothing loads nothing of the GL
 * stack (issue 22, item 7). The program ($BAC_BIN) needs no OSMesa, LLVM,
 * FreeType or GL library (readelf -d); `--version` and the 10-rod `run`
 * map none of them while they run (the dynamic loader's own list of the
 * files it opens, LD_DEBUG=files), while `render` does, through the
 * renderer module bacillaria-render.so beside the program, and writes its
 * frame. A program without its module renders nothing and says what it
 * tried (exit 2, one line), and still runs a scene.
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

static const char *bin(void)
{
    const char *b = getenv("BAC_BIN");
    return b ? b : "build/bacillaria";
}

/* The exit status of sh -c cmd and what it wrote (stdout and stderr, as
 * cmd redirects them) in out, cap bytes. */
static int capture(const char *cmd, char *out, size_t cap)
{
    FILE *p = popen(cmd, "r");
    assert_non_null(p);
    size_t n = 0, r;
    while (n + 1 < cap && (r = fread(out + n, 1, cap - 1 - n, p)) > 0)
        n += r;
    out[n] = '\0';
    char sink[4096];
    while (fread(sink, 1, sizeof sink, p) > 0) /* the rest, unread */
        ;
    int st = pclose(p);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* The files of the GL stack a process can map. */
static const char *const gl_libs[] = {"libOSMesa", "libLLVM", "libfreetype", "libGL",
                                      "bacillaria-render.so"};

static void assert_no_gl(const char *what, const char *text)
{
    for (size_t i = 0; i < sizeof gl_libs / sizeof *gl_libs; i++)
        if (strstr(text, gl_libs[i])) {
            print_error("%s loads %s\n", what, gl_libs[i]);
            fail();
        }
}

static char big[1 << 20];

/* readelf -d: the program's NEEDED libraries hold nothing of GL. */
static void test_program_needs_no_gl(void **state)
{
    (void)state;
    char cmd[512];
    snprintf(cmd, sizeof cmd, "readelf -d '%s' 2>&1", bin());
    assert_int_equal(capture(cmd, big, sizeof big), 0);
    assert_non_null(strstr(big, "(NEEDED)")); /* readelf read it */
    assert_non_null(strstr(big, "libopenblas")); /* and its libraries are listed */
    assert_no_gl("the program (readelf -d)", big);
}

/* --version and a 10-rod run: the loader opens no file of the GL stack. */
static void test_run_maps_no_gl(void **state)
{
    (void)state;
    char dir[] = "/tmp/bac_startupXXXXXX", cmd[1024];
    assert_non_null(mkdtemp(dir));
    snprintf(cmd, sizeof cmd, "LD_DEBUG=files '%s' --version 2>&1", bin());
    assert_int_equal(capture(cmd, big, sizeof big), 0);
    assert_non_null(strstr(big, "file=libopenblas")); /* LD_DEBUG did list the files */
    assert_non_null(strstr(big, "bacillaria 0."));
    assert_no_gl("--version", big);
    snprintf(cmd, sizeof cmd, "LD_DEBUG=files '%s' run --nrods 10 --out %s/run 2>&1", bin(),
             dir);
    assert_int_equal(capture(cmd, big, sizeof big), 0);
    assert_non_null(strstr(big, "file=libopenblas"));
    assert_non_null(strstr(big, "U_swim"));
    assert_no_gl("run --nrods 10", big);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

/* render loads the module and OSMesa (the check above would see them) and
 * writes a PNG of the size asked. */
static void test_render_loads_module(void **state)
{
    (void)state;
    char dir[] = "/tmp/bac_startupXXXXXX", cmd[1024], png[128];
    assert_non_null(mkdtemp(dir));
    snprintf(cmd, sizeof cmd,
             "LD_DEBUG=files '%s' render --time 0.3 --size 160x90 --quality preview "
             "--out %s/f 2>&1",
             bin(), dir);
    assert_int_equal(capture(cmd, big, sizeof big), 0);
    assert_non_null(strstr(big, "bacillaria-render.so"));
    assert_non_null(strstr(big, "libOSMesa"));
    snprintf(png, sizeof png, "%s/f/frame.png", dir);
    FILE *f = fopen(png, "rb");
    assert_non_null(f);
    unsigned char h[24];
    assert_int_equal(fread(h, 1, sizeof h, f), sizeof h);
    fclose(f);
    assert_memory_equal(h, "\x89PNG\r\n\x1a\n", 8);
    assert_memory_equal(h + 16, "\0\0\0\xa0\0\0\0\x5a", 8); /* IHDR: 160 x 90 */
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

/* The program alone in a folder (no module beside it, none in ../lib):
 * render fails with one line naming both places tried, exit 2, and makes
 * no folder; run still works. BAC_RENDER_MODULE naming a missing file: the
 * same, naming it. */
static void test_missing_module(void **state)
{
    (void)state;
    char dir[] = "/tmp/bac_startupXXXXXX", cmd[1024], want[256];
    assert_non_null(mkdtemp(dir));
    snprintf(cmd, sizeof cmd, "cp '%s' %s/bacillaria", bin(), dir);
    assert_int_equal(system(cmd), 0);
    snprintf(cmd, sizeof cmd,
             "cd / && BAC_DATA=\"$OLDPWD\" %s/bacillaria render --time 0.3 --size 160x90 "
             "--out %s/f 2>&1 >/dev/null",
             dir, dir);
    assert_int_equal(capture(cmd, big, sizeof big), 2);
    print_message("%s", big);
    assert_non_null(strstr(big, "bacillaria render: error: renderer module"));
    snprintf(want, sizeof want, "%s/bacillaria-render.so (not found)", dir);
    assert_non_null(strstr(big, want));
    snprintf(want, sizeof want, "%s/../lib/bacillaria/bacillaria-render.so (not found)", dir);
    assert_non_null(strstr(big, want));
    assert_non_null(strstr(big, "BAC_RENDER_MODULE"));
    assert_ptr_equal(strchr(big, '\n'), big + strlen(big) - 1); /* one line */
    struct stat sb;
    snprintf(want, sizeof want, "%s/f", dir);
    assert_int_not_equal(stat(want, &sb), 0);

    snprintf(cmd, sizeof cmd, "%s/bacillaria run --nrods 4 --quality preview 2>&1", dir);
    assert_int_equal(capture(cmd, big, sizeof big), 0);
    assert_non_null(strstr(big, "U_swim"));

    snprintf(cmd, sizeof cmd,
             "BAC_RENDER_MODULE=%s/none.so '%s' render --time 0.3 --size 160x90 "
             "--out %s/f 2>&1 >/dev/null",
             dir, bin(), dir);
    assert_int_equal(capture(cmd, big, sizeof big), 2);
    snprintf(want, sizeof want, "tried BAC_RENDER_MODULE=%s/none.so (not found)", dir);
    assert_non_null(strstr(big, want));
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_program_needs_no_gl),
        cmocka_unit_test(test_run_maps_no_gl),
        cmocka_unit_test(test_render_loads_module),
        cmocka_unit_test(test_missing_module),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
