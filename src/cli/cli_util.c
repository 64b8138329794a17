/*
 * cli_util.c: what several subcommands share that is not option parsing:
 * the one-line error and its exit status (0 success, 2 bad input or output
 * that cannot be written, 3 numerical failure, 4 out of memory), the command line for the record, the gnuplot runner,
 * data-file lookup, the progress bar and the folder/name split of an output
 * path. It depends on no cmd_*.c file, so none depends on another through
 * it. Option tables are src/cli/cli_opts.c; scene flags src/cli/scene_flags.c.
 */
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli/cli.h"
#include "core/bac_clock.h"
#include "io/datapath.h"

extern char **environ;

int bac_cli_exit_status(bac_status st)
{
    switch (st) {
    case BAC_OK: return BAC_EXIT_OK;
    case BAC_EINPUT:
    case BAC_EIO: return BAC_EXIT_INPUT;
    case BAC_ENOMEM: return BAC_EXIT_MEMORY;
    default: return BAC_EXIT_NUMERIC;
    }
}

int bac_cli_error(const char *cmd, bac_status st, const char *msg)
{
    const char *kind = st == BAC_ENUM ? "numerical failure"
                       : st == BAC_ENOMEM ? "out of memory"
                                          : "error";
    fprintf(stderr, "bacillaria %s: %s: %s\n", cmd, kind, msg);
    return bac_cli_exit_status(st);
}

char *bac_cli_join_args(int argc, char **argv)
{
    size_t n = 16;
    for (int i = 0; i < argc; i++)
        n += strlen(argv[i]) + 1;
    char *s = malloc(n);
    if (!s)
        return NULL;
    strcpy(s, "bacillaria");
    for (int i = 0; i < argc; i++) {
        strcat(s, " ");
        strcat(s, argv[i]);
    }
    return s;
}

int bac_cli_find_data(const char *rel, char *path, size_t n)
{
    return bac_data_find(rel, path, n);
}

int bac_cli_gnuplot(const char *script, const char *expr)
{
    char *argv[] = {"gnuplot", "-e", (char *)expr, (char *)script, NULL};
    pid_t pid;
    if (posix_spawnp(&pid, "gnuplot", NULL, NULL, argv, environ))
        return -1;
    int ws;
    if (waitpid(pid, &ws, 0) < 0)
        return -1;
    return WIFEXITED(ws) ? WEXITSTATUS(ws) : -1;
}

/* In a log (stderr not a terminal): a line every LOG_EVERY seconds, the
 * first after that long, so short work prints nothing. */
#define LOG_EVERY 5.0

void bac_cli_progress(int done, int total, const char *what, const char *tail)
{
    if (!isatty(2)) {
        static double t_first = -1.0, t_last = -1.0;
        double now = bac_clock_seconds();
        if (t_first < 0 || done <= 1)
            t_first = t_last = now;
        if (now - t_last >= LOG_EVERY || (done == total && now - t_first >= LOG_EVERY)) {
            fprintf(stderr, "  %d/%d %s, %s\n", done, total, what, tail);
            t_last = now;
        }
        return;
    }
    int width = 40, fill = total ? done * width / total : width;
    fprintf(stderr, "\r  [%.*s%*s] %d/%d %s, %s ", fill,
            "########################################", width - fill, "", done, total, what,
            tail);
    if (done == total)
        fputc('\n', stderr);
    fflush(stderr);
}

const char *bac_cli_split_path(const char *path, char *dir, size_t n)
{
    const char *slash = strrchr(path, '/');
    snprintf(dir, n, "%.*s", slash ? (int)(slash - path) : 1, slash ? path : ".");
    if (slash == path)
        snprintf(dir, n, "/");
    return slash ? slash + 1 : path;
}
