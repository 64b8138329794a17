/*
 * cli_util.c: what several subcommands share that is not option parsing:
 * the one-line error and its exit status (0 success, 2 bad input or output
 * that cannot be written, 3 numerical failure, 4 out of memory), the command line for the record, the gnuplot runner,
 * data-file lookup, the progress bars (with the cost model of their time
 * left, cli.h) and the folder/name split of an output
 * path, a folder's lock and a whole-line append. It depends on no cmd_*.c file, so none depends on another through
 * it. Option tables are src/cli/cli_opts.c; scene flags src/cli/scene_flags.c.
 */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <pthread.h>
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

/* ---- Progress bars with a time left from the measured cost (cli.h) ---- */

#define BAR_AFTER 1.0  /* s: a terminal's bar once the job has run this long */
#define BAR_EVERY 0.2  /* s: redrawn at most this often */
#define BAR_WIDTH 30

bac_cli_cost bac_cli_cost_fit(int n, const double *size, const double *secs)
{
    bac_cli_cost c = {0.0, 1.0, 0};
    /* weighted by the seconds: the costly items, like those left, steer
     * the exponent, and a fixed overhead of the small ones much less */
    double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    int m = 0;
    for (int i = 0; i < n; i++) {
        if (!(size[i] > 0.0 && secs[i] > 0.0))
            continue;
        double x = log(size[i]), y = log(secs[i]), w = secs[i];
        sw += w;
        sx += w * x;
        sy += w * y;
        sxx += w * x * x;
        sxy += w * x * y;
        m++;
    }
    if (m == 0) { /* nothing measurable (zero times): no estimate yet */
        for (int i = 0; i < n; i++)
            c.n += secs[i] >= 0.0;
        return c;
    }
    double var = sxx / sw - (sx / sw) * (sx / sw);
    if (m > 1 && var > 1e-9) {
        c.p = (sxy / sw - sx / sw * sy / sw) / var;
        c.p = c.p < 0.0 ? 0.0 : c.p > 3.0 ? 3.0 : c.p;
    }
    double num = 0, den = 0;
    for (int i = 0; i < n; i++)
        if (size[i] > 0.0 && secs[i] >= 0.0) {
            num += secs[i];
            den += pow(size[i], c.p);
        }
    c.a = den > 0.0 ? num / den : 0.0;
    c.n = m;
    return c;
}

double bac_cli_cost_predict(const bac_cli_cost *c, int m, const double *size)
{
    double t = 0.0;
    for (int i = 0; c->n > 0 && i < m; i++)
        if (size[i] > 0.0)
            t += c->a * pow(size[i], c->p);
    return t;
}

/* "1.5 s", "12 s", "3.5 min", "1.2 h" */
static void say_time(double s, char *buf, size_t n)
{
    if (s < 9.95)
        snprintf(buf, n, "%.1f s", s);
    else if (s < 100)
        snprintf(buf, n, "%.0f s", s);
    else if (s < 6000)
        snprintf(buf, n, "%.1f min", s / 60);
    else
        snprintf(buf, n, "%.1f h", s / 3600);
}

/* One bar or log line: fill in [0, 1]; done < 0: no count. */
static void bar_draw(int tty, double fill, int done, int total, const char *what, double el,
                     double left, int end, const char *note)
{
    char count[64] = "", e[32], l[128] = "";
    if (done >= 0)
        snprintf(count, sizeof count, "%d/%d ", done, total);
    say_time(el, e, sizeof e);
    if (left >= 0 && !end) {
        char t[32];
        say_time(left, t, sizeof t);
        snprintf(l, sizeof l, ", about %s left", t);
    }
    if (note && *note) {
        size_t u = strlen(l);
        snprintf(l + u, sizeof l - u, ", %.64s", note);
    }
    if (!tty) {
        fprintf(stderr, "  %s%s, %s%s\n", count, what, e, l);
        return;
    }
    int k = (int)(fill * BAR_WIDTH + 0.5);
    k = k < 0 ? 0 : k > BAR_WIDTH ? BAR_WIDTH : k;
    fprintf(stderr, "\r  [%.*s%*s] %s%s, %s%s\033[K", k,
            "##############################", BAR_WIDTH - k, "", count, what, e, l);
    if (end)
        fputc('\n', stderr);
    fflush(stderr);
}

void bac_cli_bar_begin(bac_cli_bar *b, const char *what, int total, const double *size)
{
    memset(b, 0, sizeof *b);
    b->what = what;
    b->total = total > 0 ? total : 0;
    b->tty = isatty(2);
    b->t0 = b->t_last = b->t_drawn = bac_clock_seconds();
    const char *after = getenv("BAC_PROGRESS_AFTER"); /* tests: a bar at once */
    b->after = after && atof(after) >= 0 ? atof(after) : BAR_AFTER;
    if (b->total > 0) {
        b->size = malloc((size_t)b->total * sizeof *b->size);
        b->secs = malloc((size_t)b->total * sizeof *b->secs);
    }
    if (!b->size || !b->secs) {
        free(b->size);
        free(b->secs);
        b->size = b->secs = NULL;
        return;
    }
    b->items = b->total;
    for (int i = 0; i < b->items; i++) {
        b->size[i] = size ? size[i] : 1.0;
        b->secs[i] = -1.0;
    }
}

double bac_cli_bar_left(const bac_cli_bar *b)
{
    if (!b->size || b->done == 0)
        return -1.0;
    int n = b->items;
    double *left = malloc((size_t)n * sizeof *left);
    if (!left)
        return -1.0;
    int m = 0;
    for (int i = 0; i < n; i++)
        if (b->secs[i] < 0.0)
            left[m++] = b->size[i];
    bac_cli_cost c = bac_cli_cost_fit(n, b->size, b->secs);
    double t = c.n > 0 ? bac_cli_cost_predict(&c, m, left) : -1.0;
    free(left);
    return t;
}

static void bar_now(bac_cli_bar *b, double now, int end)
{
    b->t_drawn = now;
    b->drawn = 1;
    b->drawn_done = b->done;
    int all = b->done >= b->total; /* nothing left to foretell */
    bar_draw(b->tty, b->total ? (double)b->done / b->total : 1.0, b->done, b->total, b->what,
             now - b->t0, end || all ? -1.0 : bac_cli_bar_left(b), end, b->note);
}

void bac_cli_bar_step(bac_cli_bar *b, int i, double secs)
{
    double now = bac_clock_seconds();
    if (secs < 0.0)
        secs = now - b->t_last;
    b->t_last = now;
    if (b->secs && i >= 0 && i < b->items && b->secs[i] < 0.0)
        b->secs[i] = secs;
    if (++b->done > b->total) /* more than foreseen (a search that goes on) */
        b->total = b->done;
    if (b->tty ? now - b->t0 < b->after || (b->drawn && now - b->t_drawn < BAR_EVERY)
               : now - b->t_drawn < LOG_EVERY)
        return;
    bar_now(b, now, 0);
}

void bac_cli_bar_end(bac_cli_bar *b)
{
    /* the last state, and the line ended (a log's line only if new) */
    if (b->drawn && (b->tty || b->drawn_done != b->done))
        bar_now(b, bac_clock_seconds(), 1);
    free(b->size);
    free(b->secs);
    b->size = b->secs = NULL;
    b->drawn = 0;
}

struct bac_cli_busy {
    pthread_t thread;
    pthread_mutex_t lock;
    pthread_cond_t wake;
    int stop;
    const char *what;
    double expected, t0, after;
};

static void *busy_loop(void *arg)
{
    bac_cli_busy *b = arg;
    struct timespec ts;
    int drawn = 0;
    pthread_mutex_lock(&b->lock);
    do { /* once at least, however soon the work ends */
        double el = bac_clock_seconds() - b->t0;
        if (el >= b->after) {
            /* past the estimate the bar waits short of full and says
             * nothing of the time left */
            double fill = b->expected > 0 ? fmin(el / b->expected, 0.97) : 0.0;
            double left = b->expected > el ? b->expected - el : -1.0;
            bar_draw(1, fill, -1, 0, b->what, el, left, 0, NULL);
            drawn = 1;
        }
        clock_gettime(CLOCK_REALTIME, &ts);
        ts.tv_nsec += 250000000L;
        if (ts.tv_nsec >= 1000000000L) {
            ts.tv_sec++;
            ts.tv_nsec -= 1000000000L;
        }
        if (!b->stop)
            pthread_cond_timedwait(&b->wake, &b->lock, &ts);
    } while (!b->stop);
    if (drawn)
        bar_draw(1, 1.0, -1, 0, b->what, bac_clock_seconds() - b->t0, -1.0, 1, NULL);
    pthread_mutex_unlock(&b->lock);
    return NULL;
}

bac_cli_busy *bac_cli_busy_start(const char *what, double expected)
{
    if (!isatty(2))
        return NULL;
    bac_cli_busy *b = calloc(1, sizeof *b);
    if (!b)
        return NULL;
    b->what = what;
    b->expected = expected;
    b->t0 = bac_clock_seconds();
    const char *after = getenv("BAC_PROGRESS_AFTER");
    b->after = after && atof(after) >= 0 ? atof(after) : BAR_AFTER;
    pthread_mutex_init(&b->lock, NULL);
    pthread_cond_init(&b->wake, NULL);
    if (pthread_create(&b->thread, NULL, busy_loop, b)) {
        pthread_mutex_destroy(&b->lock);
        pthread_cond_destroy(&b->wake);
        free(b);
        return NULL;
    }
    return b;
}

void bac_cli_busy_stop(bac_cli_busy *b)
{
    if (!b)
        return;
    pthread_mutex_lock(&b->lock);
    b->stop = 1;
    pthread_cond_signal(&b->wake);
    pthread_mutex_unlock(&b->lock);
    pthread_join(b->thread, NULL);
    pthread_mutex_destroy(&b->lock);
    pthread_cond_destroy(&b->wake);
    free(b);
}

/* render --wall --mean-flow's cost a blob-node pair, including the solve a
 * sample: 2 vCPU AMD EPYC, shared (load ~10), 2026-12-21: 29.3 s for 48
 * samples x 256 blobs x 213 x 120 nodes (standard, 1280x720): 93 ns. */
#define MEAN_FLOW_NS_PAIR_WALL 93.0

double bac_cli_mean_flow_seconds(int samples, int blobs, int width, int height, int wall)
{
    int nx = width / 6 < 16 ? 16 : width / 6, nz = height / 6 < 16 ? 16 : height / 6;
    double ns = wall ? MEAN_FLOW_NS_PAIR_WALL : MEAN_FLOW_NS_PAIR_WALL / 4;
    return (double)samples * blobs * nx * nz * ns * 1e-9;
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

/* ---- What long work will take, said before it starts (cli.h) ---- */

int bac_cli_say_large(const char *cmd, const bac_period_estimate *e, double seconds,
                      const char *for_what)
{
    if (!(seconds > 10.0 || (seconds < 0 && e->unknowns > 20000)))
        return 0;
    char when[64];
    if (seconds < 0)
        snprintf(when, sizeof when, "a time the iterative solver does not foretell");
    else if (seconds < 120)
        snprintf(when, sizeof when, "about %.0f s", seconds);
    else if (seconds < 7200)
        snprintf(when, sizeof when, "about %.0f min", seconds / 60);
    else
        snprintf(when, sizeof when, "about %.1f h", seconds / 3600);
    fprintf(stderr,
            "bacillaria %s: a large scene: %d blobs, %d unknowns, %d samples (%d solved), "
            "%.2g GB of matrices of the %.3g GB this process may use; %s on %d threads%s%s\n",
            cmd, e->blobs, e->unknowns, e->samples, e->solves, e->bytes / 1e9, e->budget / 1e9,
            when, e->threads, for_what && *for_what ? " " : "", for_what ? for_what : "");
    return 1;
}

int bac_cli_announce_periods(const char *cmd, const bac_scene *scene,
                             const bac_period_opts *popts, double n, int at_most)
{
    bac_period_estimate e;
    bac_err err;
    bac_status st = bac_period_estimate_scene(scene, popts, &e, &err);
    if (st)
        return bac_cli_error(cmd, st, err.msg);
    char what[64] = "";
    if (n != 1 || at_most)
        snprintf(what, sizeof what, "for %s%.0f period%s", at_most ? "at most " : "", n,
                 n == 1 ? "" : "s");
    bac_cli_say_large(cmd, &e, e.seconds < 0 ? -1.0 : e.seconds * n, what);
    return BAC_EXIT_OK;
}
