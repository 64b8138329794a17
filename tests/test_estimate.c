/*
 * test_estimate.c: every command that can take long says what it will
 * take before it starts (issue 21, item 2). The old program said it for
 * `run` alone; `gait`, `sweep`, `optimize`, `render` and `movie` on a
 * scene of minutes said nothing. Each command here gets a scene estimated at minutes; its first
 * line on stderr must be the estimate ("a large scene: ... about T on N
 * threads for ..."), within 30 s, and then the child is killed by its pid.
 * The estimate's accuracy is docs/commands.md's (conservative by 1.6x).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>

#include <cmocka.h>

#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

static const char *bin(void)
{
    const char *b = getenv("BAC_BIN");
    return b ? b : "build/bacillaria";
}

/* The first line the program writes on stderr with args (NULL-terminated;
 * "DIR" is replaced by a fresh folder), within 30 s, or "" when none came;
 * the child is then killed and reaped. */
static void first_line(const char *const *args, char *line, size_t cap)
{
    char dir[] = "/tmp/bac_estXXXXXX";
    assert_non_null(mkdtemp(dir));
    char out[64];
    snprintf(out, sizeof out, "%s/out", dir);
    int fd[2];
    assert_int_equal(pipe(fd), 0);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        close(fd[0]);
        dup2(fd[1], 2);
        if (!freopen("/dev/null", "w", stdout))
            _exit(126);
        char *argv[32];
        int n = 0;
        argv[n++] = (char *)bin();
        for (int i = 0; args[i] && n < 31; i++)
            argv[n++] = !strcmp(args[i], "DIR")       ? out
                        : !strcmp(args[i], "DIR.mp4") ? strcat(out, ".mp4")
                                                      : (char *)args[i];
        argv[n] = NULL;
        execv(argv[0], argv);
        _exit(127);
    }
    close(fd[1]);
    size_t n = 0;
    line[0] = '\0';
    struct pollfd p = {.fd = fd[0], .events = POLLIN};
    while (n + 1 < cap && !strchr(line, '\n') && poll(&p, 1, 30000) > 0) {
        ssize_t r = read(fd[0], line + n, cap - 1 - n);
        if (r <= 0)
            break;
        n += (size_t)r;
        line[n] = '\0';
    }
    char *nl = strchr(line, '\n');
    if (nl)
        nl[1] = '\0';
    kill(pid, SIGKILL);
    waitpid(pid, NULL, 0);
    close(fd[0]);
    char rm[96];
    snprintf(rm, sizeof rm, "rm -rf '%s'", dir);
    assert_int_equal(system(rm), 0);
}

static void expect_estimate(const char *const *args, const char *cmd, const char *tail)
{
    char line[4096];
    first_line(args, line, sizeof line);
    char head[64];
    snprintf(head, sizeof head, "bacillaria %s: a large scene: ", cmd);
    if (strncmp(line, head, strlen(head)) || !strstr(line, " about ") ||
        !strstr(line, " threads") || (tail && !strstr(line, tail)))
        print_error("%s: first line on stderr: '%s'\n", cmd, line);
    assert_true(strncmp(line, head, strlen(head)) == 0);
    assert_non_null(strstr(line, " about "));
    if (tail)
        assert_non_null(strstr(line, tail));
}

static void test_long_commands_say_so(void **state)
{
    (void)state;
    expect_estimate((const char *const[]){"run", "--nrods", "400", NULL}, "run", NULL);
    expect_estimate((const char *const[]){"gait", "--nrods", "200", "--family", "harmonics",
                                          "--out", "DIR", NULL},
                    "gait", "for at most 602 periods");
    expect_estimate((const char *const[]){"sweep", "--nrods", "100:400:100", "--out", "DIR",
                                          NULL},
                    "sweep", "for 4 rows");
    expect_estimate((const char *const[]){"optimize", "--nrods", "300", NULL}, "optimize",
                    "periods");
    expect_estimate((const char *const[]){"render", "--nrods", "400", "--frames", "1", "--out",
                                          "DIR", NULL},
                    "render", NULL);
    expect_estimate((const char *const[]){"movie", "--nrods", "400", "--frames", "2", "--out",
                                          "DIR.mp4", NULL},
                    "movie", NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_long_commands_say_so),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
