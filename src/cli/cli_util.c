/*
 * cli_util.c: what several subcommands share that is not option parsing:
 * the one-line error and its exit status (0 success, 2 bad input or output
 * that cannot be written, 3 numerical failure, 4 out of memory), the command line for the record, the gnuplot runner,
 * data-file lookup, the progress bar and the folder/name split of an output
 * path, a folder's lock and a whole-line append. It depends on no cmd_*.c file, so none depends on another through
 * it. Option tables are src/cli/cli_opts.c; scene flags src/cli/scene_flags.c.
 */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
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

/* (see cli.h) The folder's lock, DIR/NAME (.sweep.lock, .gait.lock): an advisory write lock (fcntl
 * F_SETLK, which also holds on NFS) taken before the folder's record or CSV
 * is read or written, and held until the process ends, so two runs (new
 * or --resume) on one folder never run at once: the second is refused,
 * naming the first's pid. The file stays (it holds that pid as text, for a
 * person looking); a lock dies with its process, kill -9 included. *fd
 * gets the file, kept open. 0 or the exit status. */
int bac_cli_lock_folder(const char *cmd, const char *out, const char *name, const char *what,
                        int *fd)
{
    char path[PATH_MAX + 32], msg[PATH_MAX + 160];
    snprintf(path, sizeof path, "%s/%s", out, name);
    *fd = open(path, O_RDWR | O_CREAT, 0666);
    if (*fd < 0) {
        int e = errno;
        snprintf(msg, sizeof msg, "output: cannot lock '%s': %s", path, strerror(e));
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    struct flock fl = {.l_type = F_WRLCK, .l_whence = SEEK_SET, .l_start = 0, .l_len = 0};
    if (fcntl(*fd, F_SETLK, &fl) != 0) {
        int e = errno;
        if (e == EACCES || e == EAGAIN) {
            struct flock who = {.l_type = F_WRLCK, .l_whence = SEEK_SET};
            char pid[48] = "";
            if (fcntl(*fd, F_GETLK, &who) == 0 && who.l_type != F_UNLCK)
                snprintf(pid, sizeof pid, " (pid %ld)", (long)who.l_pid);
            snprintf(msg, sizeof msg,
                     "'%s' is in use by another %s%s; nothing changed (wait for it, or "
                     "use another folder)",
                     out, what, pid);
        } else {
            snprintf(msg, sizeof msg, "output: cannot lock '%s': %s", path, strerror(e));
        }
        close(*fd);
        *fd = -1;
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    char text[32];
    int n = snprintf(text, sizeof text, "%ld\n", (long)getpid());
    if (ftruncate(*fd, 0) == 0 && pwrite(*fd, text, (size_t)n, 0) == n) {
        /* the pid for a person; the lock itself is what counts */
    }
    return BAC_EXIT_OK;
}

int bac_cli_write_whole(int fd, const char *data, size_t len, int sync, char *why, size_t cap)
{
    off_t before = lseek(fd, 0, SEEK_END);
    if (before < 0) {
        snprintf(why, cap, "%s", strerror(errno));
        return -1;
    }
    size_t put = 0;
    int e = 0; /* errno of the failing call, saved before any other call */
    const char *call = "";
    while (put < len) {
        ssize_t w = write(fd, data + put, len - put);
        if (w < 0 && errno == EINTR)
            continue;
        if (w < 0)
            e = errno;
        if (w <= 0)
            break;
        put += (size_t)w;
    }
    if (put == len) {
        if (!sync || fsync(fd) == 0)
            return 0;
        e = errno;
        call = "fsync: ";
    }
    int n = 0;
    if (e && put > 0 && put < len)
        n = snprintf(why, cap, "%s (wrote %zu of %zu bytes)", strerror(e), put, len);
    else if (e)
        n = snprintf(why, cap, "%s%s", call, strerror(e));
    else
        n = snprintf(why, cap, "wrote %zu of %zu bytes", put, len);
    if (put > 0 && ftruncate(fd, before) != 0 && n >= 0 && (size_t)n < cap)
        snprintf(why + n, cap - (size_t)n, "; and cutting the part written back failed: %s",
                 strerror(errno));
    return -1;
}

void bac_cli_gnuplot_figure(const char *script, const char *expr, const char *lead,
                            const char *dir, const char *name)
{
    int rc = bac_cli_gnuplot(script, expr);
    if (rc == -1 || rc == 127)
        printf("%sfigure: SKIPPED (gnuplot is not installed or could not be started); "
               "the CSVs are written\n",
               lead);
    else if (rc != 0)
        printf("%sfigure: FAILED (gnuplot exited %d on %s); the CSVs are written\n", lead, rc,
               script);
    else
        printf("%sfigure: %s/%s.png and %s/%s.pdf\n", lead, dir, name, dir, name);
}
