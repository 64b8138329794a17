/*
 * output.c: summary.json, timeseries.csv and forces.csv, written
 * atomically, and result folders replaced as a whole; see output.h.
 */
#define _GNU_SOURCE /* renameat2 and RENAME_EXCHANGE (glibc 2.28, Linux 3.15) */
#include "io/output.h"
#include "core/bac_clock.h"
#include "model/body.h"
#include "period/instant.h"
#include "period/quantity.h"
#include "period/track.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <jansson.h>
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "io/version.h"

/* OpenBLAS's own description of its build (threading, kernel). */
extern char *openblas_get_config(void);
extern char *openblas_get_corename(void);

const char *bac_parallel_name(bac_parallel par)
{
    switch (par) {
    case BAC_PAR_SAMPLES: return "samples in parallel, 1 BLAS thread each";
    case BAC_PAR_BLAS: return "samples in turn, threaded BLAS";
    default: return "auto";
    }
}

const char *bac_solver_description(bac_method method, int mixed)
{
    if (method == BAC_METHOD_DENSE && mixed)
        return "dense mixed-precision Cholesky (LAPACKE dsposv: spotrf refined to double "
               "precision, on [K | w])";
    if (method == BAC_METHOD_ITERATIVE)
        return "matrix-free preconditioned CG on [K | w] (rod block-diagonal preconditioner, "
               "warm start from the previous sample)";
    return "dense Cholesky (LAPACKE dpotrf, one factorisation, dpotrs on [K | w])";
}

const char *bac_period_solver_description(const bac_period *p)
{
    if (!p->held)
        return bac_solver_description(p->method, p->mixed);
    /* a held body: one right-hand side, the prescribed velocities w */
    if (p->method == BAC_METHOD_DENSE && p->mixed)
        return "dense mixed-precision Cholesky (LAPACKE dsposv: spotrf refined to double "
               "precision, on w)";
    if (p->method == BAC_METHOD_ITERATIVE)
        return "matrix-free preconditioned CG on w (rod block-diagonal preconditioner, warm "
               "start from the previous sample)";
    return "dense Cholesky (LAPACKE dpotrf, dpotrs on the prescribed velocities w)";
}

bac_status bac_out_prepare_dir(const char *dir, bac_err *err)
{
    if (!dir || !*dir)
        return bac_fail(err, BAC_EIO, "output: empty folder name");
    char path[4096];
    if (strlen(dir) >= sizeof path)
        return bac_fail(err, BAC_EIO, "output: folder name too long: '%.40s...'", dir);
    strcpy(path, dir);
    /* mkdir -p */
    for (char *p = path + 1;; p++) {
        if (*p == '/' || *p == '\0') {
            char c = *p;
            *p = '\0';
            if (mkdir(path, 0777) != 0 && errno != EEXIST)
                return bac_fail(err, BAC_EIO, "output: cannot create folder '%s': %s",
                                path, strerror(errno));
            *p = c;
            if (c == '\0')
                break;
        }
    }
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode))
        return bac_fail(err, BAC_EIO, "output: '%s' is not a folder", dir);
    if (access(dir, W_OK | X_OK) != 0)
        return bac_fail(err, BAC_EIO, "output: cannot write to '%s': %s", dir,
                        strerror(errno));
    return BAC_OK;
}

/* All of data to fd: 0, or -1 with errno (a short write without one is
 * reported as ENOSPC, what it means on a local disk). */
static int write_all(int fd, const char *data, size_t len)
{
    while (len > 0) {
        errno = 0;
        ssize_t w = write(fd, data, len);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0) {
            if (errno == 0)
                errno = ENOSPC;
            return -1;
        }
        data += w;
        len -= (size_t)w;
    }
    return 0;
}

bac_status bac_out_stage(const char *dir, const char *name, const char *data, size_t len,
                         bac_out_staged *st, bac_err *err)
{
    st->tmp[0] = '\0';
    if (snprintf(st->dst, sizeof st->dst, "%s/%s", dir, name) >= (int)sizeof st->dst ||
        snprintf(st->tmp, sizeof st->tmp, "%s/.%s.tmpXXXXXX", dir, name) >= (int)sizeof st->tmp) {
        st->tmp[0] = '\0';
        return bac_fail(err, BAC_EIO, "output: path too long for '%s'", name);
    }
    int fd = mkstemp(st->tmp);
    if (fd < 0) {
        int e = errno;
        st->tmp[0] = '\0';
        return bac_fail(err, BAC_EIO, "output: cannot write to '%s': %s", dir, strerror(e));
    }
    mode_t um = umask(0); /* mkstemp makes 0600; give the usual 0666 & ~umask */
    umask(um);
    fchmod(fd, 0666 & ~um);
    int e = 0;
    if (write_all(fd, data, len) != 0 || fsync(fd) != 0)
        e = errno;
    if (close(fd) != 0 && !e)
        e = errno;
    if (e) {
        unlink(st->tmp);
        st->tmp[0] = '\0';
        return bac_fail(err, BAC_EIO, "output: cannot write '%s': %s", st->dst, strerror(e));
    }
    return BAC_OK;
}

bac_status bac_out_write_plain(const char *path, const char *data, size_t len, bac_err *err)
{
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if (fd < 0)
        return bac_fail(err, BAC_EIO, "output: cannot write '%s': %s", path, strerror(errno));
    int e = write_all(fd, data, len) != 0 ? errno : 0;
    if (close(fd) != 0 && !e)
        e = errno;
    return e ? bac_fail(err, BAC_EIO, "output: cannot write '%s': %s", path, strerror(e))
             : BAC_OK;
}

void bac_out_discard(bac_out_staged *st, int n)
{
    for (int i = 0; i < n; i++)
        if (st[i].tmp[0]) {
            unlink(st[i].tmp);
            st[i].tmp[0] = '\0';
        }
}

bac_status bac_out_commit(bac_out_staged *st, int n, bac_err *err)
{
    for (int i = 0; i < n; i++) {
        if (!st[i].tmp[0])
            continue;
        if (rename(st[i].tmp, st[i].dst) != 0) {
            int e = errno;
            bac_out_discard(st + i, n - i);
            return bac_fail(err, BAC_EIO, "output: cannot write '%s': %s", st[i].dst,
                            strerror(e));
        }
        st[i].tmp[0] = '\0';
    }
    /* the renames themselves to disk: fsync the folder (of the first) */
    if (n > 0) {
        char dir[sizeof st[0].dst];
        snprintf(dir, sizeof dir, "%s", st[0].dst);
        char *slash = strrchr(dir, '/');
        if (slash) {
            *slash = '\0';
            int dfd = open(dir[0] ? dir : "/", O_RDONLY | O_DIRECTORY);
            if (dfd >= 0) {
                fsync(dfd);
                close(dfd);
            }
        }
    }
    return BAC_OK;
}

bac_status bac_out_check_dir(const char *dir, bac_err *err)
{
    struct stat sb;
    if (stat(dir, &sb) != 0)
        return bac_fail(err, BAC_EIO, "output: folder '%s': %s", dir, strerror(errno));
    if (!S_ISDIR(sb.st_mode))
        return bac_fail(err, BAC_EIO, "output: '%s' is not a folder", dir);
    if (access(dir, W_OK | X_OK) != 0)
        return bac_fail(err, BAC_EIO, "output: cannot write to '%s': %s", dir, strerror(errno));
    return BAC_OK;
}

bac_status bac_out_write_atomic(const char *dir, const char *name, const char *data,
                                size_t len, bac_err *err)
{
    bac_out_staged st;
    bac_status s = bac_out_stage(dir, name, data, len, &st, err);
    return s ? s : bac_out_commit(&st, 1, err);
}

/* ---- A result folder, replaced as a whole (output.h) ------------------ */

#define MARKER ".bacillaria-out"
#define STAGE_IN ".bacillaria-stage-"  /* + 6 of mkdtemp's characters, inside DIR */
#define STAGE_BESIDE ".bacillaria-"     /* .NAME + this + 6, beside DIR */
#define LOCK_WAIT_S 10.0

static const char marker_text[] =
    "This folder was made by bacillaria. The next run (or render --vtk) into it\n"
    "replaces it whole, in one step, while it holds nothing but bacillaria's own\n"
    "files; put other files here and bacillaria replaces its own files in place\n"
    "instead (docs/commands.md, run --out).\n";

struct bac_out_result {
    const bac_out_kind *kind;
    char dir[PATH_MAX];        /* DIR as given, without trailing slashes */
    char parent[PATH_MAX];     /* its folder ("." for a bare name) */
    const char *name;          /* its last component, in dir */
    char stage[PATH_MAX];      /* the private folder the files are written to */
    int stage_fd;              /* flock'd while this process lives: not dead */
    int beside;                /* stage is PARENT/.NAME.bacillaria-XXXXXX */
};

/* name is mkdtemp's XXXXXX after prefix: the stage's pattern. */
static int is_stage_name(const char *name, const char *prefix)
{
    size_t pl = strlen(prefix);
    return strncmp(name, prefix, pl) == 0 && strlen(name + pl) == 6;
}

/* A temporary of bac_out_stage (".NAME.tmpXXXXXX") for a name the kind
 * writes: what runs before this scheme left in DIR, and what a kill
 * leaves of bac_out_write_atomic. */
static int is_kind_tmp(const bac_out_kind *kind, const char *name)
{
    size_t n = strlen(name);
    if (n < 1 + 4 + 6 + 1 || name[0] != '.' || strncmp(name + n - 10, ".tmp", 4) != 0)
        return 0;
    char base[NAME_MAX + 1];
    size_t bl = n - 1 - 10;
    if (bl == 0 || bl > NAME_MAX)
        return 0;
    memcpy(base, name + 1, bl);
    base[bl] = '\0';
    return kind->owns(base);
}

/* In the folder at fd: the files bacillaria may have put there: with a
 * kind, its files, their temporaries and the marker; with NULL (a staging
 * folder: bacillaria's alone, a mkdtemp folder under a bacillaria name)
 * every file and link. Folders in it stay. */
static void remove_files(int fd, const bac_out_kind *kind)
{
    int dfd = openat(fd, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC); /* its own offset */
    DIR *d = dfd >= 0 ? fdopendir(dfd) : NULL;
    if (!d) {
        if (dfd >= 0)
            close(dfd);
        return;
    }
    struct dirent *e;
    while ((e = readdir(d))) {
        struct stat sb;
        if (fstatat(fd, e->d_name, &sb, AT_SYMLINK_NOFOLLOW) != 0 ||
            !(S_ISREG(sb.st_mode) || S_ISLNK(sb.st_mode)))
            continue;
        if (!kind || kind->owns(e->d_name) || is_kind_tmp(kind, e->d_name) ||
            !strcmp(e->d_name, MARKER))
            unlinkat(fd, e->d_name, 0);
    }
    closedir(d);
}

/* Remove a staging folder whose process is gone (nobody holds its flock);
 * a live one is left alone. */
static void remove_dead_stage(const char *path)
{
    int fd = open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0)
        return;
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) { /* else its run is live */
        remove_files(fd, NULL);
        rmdir(path);
    }
    close(fd);
}

/* What dead runs left: staging folders beside DIR and inside it, and the
 * kind's temporaries in DIR. */
static void clean_dead(const bac_out_result *r)
{
    char prefix[NAME_MAX + 32], path[PATH_MAX + NAME_MAX + 2];
    snprintf(prefix, sizeof prefix, ".%s" STAGE_BESIDE, r->name);
    DIR *d = opendir(r->parent);
    struct dirent *e;
    while (d && (e = readdir(d)))
        if (is_stage_name(e->d_name, prefix)) {
            snprintf(path, sizeof path, "%s/%s", r->parent, e->d_name);
            remove_dead_stage(path);
        }
    if (d)
        closedir(d);
    d = opendir(r->dir);
    while (d && (e = readdir(d))) {
        snprintf(path, sizeof path, "%s/%s", r->dir, e->d_name);
        if (is_stage_name(e->d_name, STAGE_IN))
            remove_dead_stage(path);
        else if (is_kind_tmp(r->kind, e->d_name))
            unlink(path);
    }
    if (d)
        closedir(d);
}

/* DIR can be replaced whole: a folder (not a link) bacillaria made (its
 * marker) holding nothing but the kind's files, on its parent's file
 * system, not the current folder, its parent writable. */
static int swappable(const bac_out_result *r)
{
    struct stat ds, ps, cs, ms;
    char path[PATH_MAX + NAME_MAX + 2];
    if (!strcmp(r->name, ".") || !strcmp(r->name, "..") || !strcmp(r->name, "/"))
        return 0;
    if (lstat(r->dir, &ds) != 0 || !S_ISDIR(ds.st_mode) || stat(r->parent, &ps) != 0 ||
        ps.st_dev != ds.st_dev || access(r->parent, W_OK | X_OK) != 0)
        return 0;
    if (stat(".", &cs) == 0 && cs.st_dev == ds.st_dev && cs.st_ino == ds.st_ino)
        return 0;
    snprintf(path, sizeof path, "%s/" MARKER, r->dir);
    if (lstat(path, &ms) != 0 || !S_ISREG(ms.st_mode))
        return 0;
    DIR *d = opendir(r->dir);
    if (!d)
        return 0;
    int ok = 1;
    struct dirent *e;
    while (ok && (e = readdir(d))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..") || !strcmp(e->d_name, MARKER))
            continue;
        struct stat sb;
        snprintf(path, sizeof path, "%s/%s", r->dir, e->d_name);
        ok = lstat(path, &sb) == 0 && S_ISREG(sb.st_mode) &&
             (r->kind->owns(e->d_name) || is_kind_tmp(r->kind, e->d_name));
    }
    closedir(d);
    return ok;
}

/* Make the staging folder (its path in r->stage, open and flock'd in
 * r->stage_fd): beside DIR when DIR can be replaced whole, else inside. A
 * folder removed by another run's clean_dead between mkdtemp and flock
 * (it looked dead) is made again. */
static bac_status make_stage(bac_out_result *r, bac_err *err)
{
    for (int attempt = 0; attempt < 8; attempt++) {
        int n = r->beside ? snprintf(r->stage, sizeof r->stage, "%s/.%s" STAGE_BESIDE "XXXXXX",
                                     r->parent, r->name)
                          : snprintf(r->stage, sizeof r->stage, "%s/" STAGE_IN "XXXXXX", r->dir);
        if (n >= (int)sizeof r->stage)
            return bac_fail(err, BAC_EIO, "output: path too long: '%.40s...'", r->dir);
        if (!mkdtemp(r->stage)) {
            if (r->beside) { /* the parent refuses: write inside DIR instead */
                r->beside = 0;
                continue;
            }
            return bac_fail(err, BAC_EIO, "output: cannot write to '%s': %s", r->dir,
                            strerror(errno));
        }
        r->stage_fd = open(r->stage, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        struct stat a, b;
        if (r->stage_fd >= 0 && flock(r->stage_fd, LOCK_EX | LOCK_NB) == 0 &&
            fstat(r->stage_fd, &a) == 0 && stat(r->stage, &b) == 0 && a.st_dev == b.st_dev &&
            a.st_ino == b.st_ino)
            return BAC_OK;
        if (r->stage_fd >= 0)
            close(r->stage_fd);
        r->stage_fd = -1;
    }
    return bac_fail(err, BAC_EIO, "output: cannot make a private folder for '%s'", r->dir);
}

/* One period's result: run --out's files, and the explorer's w (its
 * timeseries.csv and summary.json: a run's forces.csv and path.csv beside
 * them would be another period's, so they go). */
const char *const bac_out_run_files[4] = {"timeseries.csv", "forces.csv", "path.csv",
                                          "summary.json"};

static int run_owns(const char *name)
{
    for (size_t i = 0; i < 4; i++)
        if (!strcmp(name, bac_out_run_files[i]))
            return 1;
    return 0;
}

const bac_out_kind bac_out_run_kind = {.seal = "summary.json", .owns = run_owns};

bac_status bac_out_result_prepare(const char *dir, bac_err *err)
{
    struct stat sb;
    int existed = dir && *dir && lstat(dir, &sb) == 0;
    bac_status st = bac_out_prepare_dir(dir, err);
    if (st || existed)
        return st;
    char path[PATH_MAX];
    if (snprintf(path, sizeof path, "%s/" MARKER, dir) >= (int)sizeof path)
        return bac_fail(err, BAC_EIO, "output: folder name too long: '%.40s...'", dir);
    return bac_out_write_plain(path, marker_text, sizeof marker_text - 1, err);
}

bac_status bac_out_result_begin(const char *dir, const bac_out_kind *kind, bac_out_result **res,
                                bac_err *err)
{
    *res = NULL;
    if (!dir || !*dir)
        return bac_fail(err, BAC_EIO, "output: empty folder name");
    bac_out_result *r = calloc(1, sizeof *r);
    if (!r)
        return bac_fail(err, BAC_ENOMEM, "output: out of memory");
    r->kind = kind;
    r->stage_fd = -1;
    if (strlen(dir) >= sizeof r->dir) {
        free(r);
        return bac_fail(err, BAC_EIO, "output: folder name too long: '%.40s...'", dir);
    }
    strcpy(r->dir, dir);
    size_t n = strlen(r->dir);
    while (n > 1 && r->dir[n - 1] == '/')
        r->dir[--n] = '\0';
    char *slash = strrchr(r->dir, '/');
    if (!slash) {
        strcpy(r->parent, ".");
        r->name = r->dir;
    } else {
        size_t pl = slash == r->dir ? 1 : (size_t)(slash - r->dir);
        memcpy(r->parent, r->dir, pl);
        r->parent[pl] = '\0';
        r->name = slash[1] ? slash + 1 : "/";
    }
    clean_dead(r);
    r->beside = swappable(r);
    bac_status st = make_stage(r, err);
    if (!st && r->beside) /* the folder that replaces DIR is bacillaria's too */
        st = bac_out_result_write(r, MARKER, marker_text, sizeof marker_text - 1, err);
    if (st) {
        bac_out_result_abort(r);
        return st;
    }
    *res = r;
    return BAC_OK;
}

const char *bac_out_result_dir(const bac_out_result *r) { return r->stage; }

bac_status bac_out_result_write(bac_out_result *r, const char *name, const char *data,
                                size_t len, bac_err *err)
{
    int fd = openat(r->stage_fd, name, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    int e = fd < 0 ? errno : 0;
    if (!e && (write_all(fd, data, len) != 0 || fsync(fd) != 0))
        e = errno;
    if (fd >= 0 && close(fd) != 0 && !e)
        e = errno;
    return e ? bac_fail(err, BAC_EIO, "output: cannot write '%s/%s': %s", r->dir, name,
                        strerror(e))
             : BAC_OK;
}

static void fsync_dir(const char *path)
{
    int fd = open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        fsync(fd);
        close(fd);
    }
}

/* The commit lock: a flock on DIR, held while files move (milliseconds),
 * so that two commits into one folder do not interleave. DIR replaced
 * while we waited is opened again. -1 when DIR cannot be opened (then no
 * lock: nothing else can either); *busy when another holds it past
 * LOCK_WAIT_S (a stopped process). */
static int lock_dir(const char *dir, int *busy)
{
    double t0 = bac_clock_seconds();
    *busy = 0;
    for (;;) {
        int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (fd < 0)
            return -1;
        while (flock(fd, LOCK_EX | LOCK_NB) != 0) {
            if (errno != EWOULDBLOCK && errno != EINTR) {
                close(fd);
                return -1;
            }
            if (bac_clock_seconds() - t0 > LOCK_WAIT_S) {
                close(fd);
                *busy = 1;
                return -1;
            }
            nanosleep(&(struct timespec){0, 10000000}, NULL);
        }
        struct stat a, b;
        if (fstat(fd, &a) == 0 && stat(dir, &b) == 0 && a.st_dev == b.st_dev &&
            a.st_ino == b.st_ino)
            return fd;
        close(fd);
    }
}

/* Replace DIR (open at dfd) by the stage in one step (renameat2
 * RENAME_EXCHANGE), then remove the old folder, now at the stage's name.
 * -1 when the file system cannot exchange (nothing changed: replace in
 * place instead), else BAC_OK or an error after the exchange. */
static int swap_in(bac_out_result *r, int dfd, bac_err *err)
{
    struct stat ds;
    if (fstat(dfd, &ds) != 0)
        return -1;
    fchmod(r->stage_fd, ds.st_mode & 07777); /* the folder keeps its permissions */
    if (renameat2(AT_FDCWD, r->stage, AT_FDCWD, r->dir, RENAME_EXCHANGE) != 0)
        return -1;
    /* the stage is DIR now: nothing of it is removed from here on */
    char old[sizeof r->stage];
    memcpy(old, r->stage, sizeof old);
    r->stage[0] = '\0';
    fsync_dir(r->parent);
    /* the old folder (dfd) held the kind's files and the marker alone */
    remove_files(dfd, r->kind);
    if (rmdir(old) != 0 && errno != ENOENT)
        return bac_fail(err, BAC_EIO, "output: '%s' is replaced; the folder it replaced holds "
                        "files bacillaria did not write and is kept as '%s'", r->dir, old);
    return BAC_OK;
}

/* The names of the kind's regular files in the folder at fd (malloc'd
 * array of malloc'd names, *n of them; NULL with *n 0 when there are none). */
static char **kind_files(int fd, const bac_out_kind *kind, int *n, int *oom)
{
    *n = 0;
    int dfd = openat(fd, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC); /* its own offset */
    DIR *d = dfd >= 0 ? fdopendir(dfd) : NULL;
    if (!d) {
        if (dfd >= 0)
            close(dfd);
        return NULL;
    }
    char **names = NULL;
    int cap = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        struct stat sb;
        if (!kind->owns(e->d_name) || fstatat(fd, e->d_name, &sb, AT_SYMLINK_NOFOLLOW) != 0 ||
            !S_ISREG(sb.st_mode))
            continue;
        if (*n == cap) {
            cap = cap ? 2 * cap : 16;
            char **t = realloc(names, (size_t)cap * sizeof *t);
            if (!t)
                break;
            names = t;
        }
        if (!(names[*n] = strdup(e->d_name)))
            break;
        (*n)++;
    }
    *oom = e != NULL;
    closedir(d);
    return names;
}

static void free_names(char **names, int n)
{
    for (int i = 0; i < n; i++)
        free(names[i]);
    free(names);
}

/* Replace the kind's files in DIR (open at dfd) one by one, the seal
 * last: the seal is removed first, then the kind's files the stage does
 * not have (stale, of an earlier result), then the staged files are moved
 * in, then the seal. Whenever the seal is there, the kind's files beside
 * it are its result's. */
static bac_status replace_in_place(bac_out_result *r, int dfd, bac_err *err)
{
    const char *seal = r->kind->seal;
    int ns = 0, nd = 0, oom_s = 0, oom_d = 0;
    char **staged = kind_files(r->stage_fd, r->kind, &ns, &oom_s);
    char **old = kind_files(dfd, r->kind, &nd, &oom_d);
    bac_status st = BAC_OK;
    if (oom_s || oom_d) {
        st = bac_fail(err, BAC_ENOMEM, "output: out of memory");
        goto done;
    }
    if (unlinkat(dfd, seal, 0) != 0 && errno != ENOENT) {
        st = bac_fail(err, BAC_EIO, "output: cannot replace '%s/%s': %s", r->dir, seal,
                      strerror(errno));
        goto done;
    }
    fsync(dfd);
    for (int i = 0; i < nd; i++) {
        struct stat sb; /* stale: a file of the kind this result does not have */
        if (strcmp(old[i], seal) && fstatat(r->stage_fd, old[i], &sb, AT_SYMLINK_NOFOLLOW))
            unlinkat(dfd, old[i], 0);
    }
    int have_seal = 0;
    for (int i = 0; i < ns && !st; i++) {
        if (!strcmp(staged[i], seal)) {
            have_seal = 1;
            continue;
        }
        if (renameat(r->stage_fd, staged[i], dfd, staged[i]) != 0)
            st = bac_fail(err, BAC_EIO, "output: cannot write '%s/%s': %s (the folder has no "
                          "%s now: its result is not whole)", r->dir, staged[i],
                          strerror(errno), seal);
    }
    fsync(dfd);
    if (!st && have_seal && renameat(r->stage_fd, seal, dfd, seal) != 0)
        st = bac_fail(err, BAC_EIO, "output: cannot write '%s/%s': %s", r->dir, seal,
                      strerror(errno));
    fsync(dfd);
done:
    free_names(staged, ns);
    free_names(old, nd);
    return st;
}

bac_status bac_out_result_commit(bac_out_result *r, bac_err *err)
{
    int busy;
    int dfd = lock_dir(r->dir, &busy);
    bac_status st = BAC_OK;
    if (busy) {
        st = bac_fail(err, BAC_EIO, "output: '%s' is being written by another bacillaria "
                      "(locked for %.0f s); nothing replaced", r->dir, LOCK_WAIT_S);
    } else if (dfd < 0) {
        st = bac_fail(err, BAC_EIO, "output: cannot open '%s': %s", r->dir, strerror(errno));
    } else {
        fsync(r->stage_fd); /* the stage's entries on disk before they are seen */
        int s = r->beside && swappable(r) ? swap_in(r, dfd, err) : -1;
        /* else replace in place (from a stage beside or inside alike) */
        st = s < 0 ? replace_in_place(r, dfd, err) : (bac_status)s;
    }
    bac_out_result_abort(r); /* the stage's leftovers, the locks */
    if (dfd >= 0)
        close(dfd);
    return st;
}

void bac_out_result_abort(bac_out_result *r)
{
    if (!r)
        return;
    if (r->stage[0] && r->stage_fd >= 0) { /* stage[0] 0: it became DIR */
        remove_files(r->stage_fd, NULL);
        rmdir(r->stage);
    }
    if (r->stage_fd >= 0)
        close(r->stage_fd);
    free(r);
}

static json_t *real_or_null(double v) { return isfinite(v) ? json_real(v) : json_null(); }

/* The scene's quality as its word ("standard"), from the parameter table. */
static json_t *quality_word(int q)
{
    char w[32];
    return json_string(bac_choice_word(bac_param_find("quality")->choices, q, w, sizeof w));
}

/* The summary numbers of the quantity table (period/quantity.h) whose
 * places (BAC_IN_*) include all of want, in the table's order: KEY: value
 * (null for a force between cells of a body without rods, and for a
 * nullable one that is not finite), and KEY_zero_by for a row that can be
 * 0 for a reason (null when it is a number). */
static void summary_rows(json_t *o, const bac_period *p, unsigned want)
{
    int n;
    const bac_quantity *q = bac_quantities(&n);
    char key[96];
    for (int i = 0; i < n; i++) {
        if (!q[i].value || (q[i].in & want) != want)
            continue;
        double v = q[i].value(p);
        int none = bac_quantity_absent(&q[i], p, v);
        json_object_set_new(o, q[i].key,
                            none                            ? json_null()
                            : (q[i].in & BAC_IN_INTEGER) ? json_integer((json_int_t)v)
                                                            : json_real(v));
        if (q[i].zero_by) {
            const char *why = q[i].zero_by(p);
            snprintf(key, sizeof key, "%s_zero_by", q[i].key);
            json_object_set_new(o, key, why ? json_string(why) : json_null());
        }
    }
}

/* The units of the summary's numbers. */
/* run --track: measured against predicted, per period (src/period/track.h). */
static json_t *summary_track(const bac_period *p, const bac_provenance *prov)
{
    const bac_track_result *r = prov->track;
    json_t *t = json_object();
    json_object_set_new(t, "file", json_string(prov->track_file ? prov->track_file : ""));
    json_object_set_new(t, "periods", json_integer(r->periods));
    json_object_set_new(t, "d_measured", json_pack("[ff]", r->d_measured[0], r->d_measured[1]));
    json_object_set_new(t, "d_predicted",
                        json_pack("[ff]", r->d_predicted[0], r->d_predicted[1]));
    json_object_set_new(t, "d_error", json_real(r->d_error));
    json_object_set_new(t, "dtheta_measured", json_real(r->dtheta_measured));
    json_object_set_new(t, "dtheta_predicted", json_real(p->dtheta));
    json_object_set_new(t, "dtheta_error", json_real(r->dtheta_error));
    return t;
}

static json_t *summary_units(void)
{
    json_t *units = json_object();
    json_object_set_new(units, "length", json_string("L_c = N h"));
    json_object_set_new(units, "time", json_string("T"));
    json_object_set_new(units, "velocity", json_string("L_c/T"));
    json_object_set_new(units, "Omega_max", json_string("1/T"));
    json_object_set_new(units, "power", json_string("mu L_c^3/T^2"));
    json_object_set_new(units, "blob_layout", json_string("h"));
    json_object_set_new(units, "dtheta", json_string("rad"));
    json_object_set_new(units, "force", json_string("mu L_c^2/T"));
    json_object_set_new(units, "moment", json_string("mu L_c^3/T"));
    return units;
}

/* An SI object's head, both summaries': the units given and L_c in m. */
static json_t *si_head(const bac_units *u, const bac_si_scale *si)
{
    json_t *o = json_object();
    json_object_set_new(o, "mu_Pa_s", json_real(u->mu));
    json_object_set_new(o, "h_m", json_real(u->h));
    json_object_set_new(o, "period_s", json_real(u->period));
    json_object_set_new(o, "L_c_m", json_real(si->length));
    return o;
}

/* The SI object's key of a quantity: KEY_ and its SI unit with '/' and
 * ' ' as '_' and '^' dropped (m/s: U_swim_m_s; m^3/s: Q_mean_m3_s). */
static void si_key(const char *key, const char *si, char *out, size_t cap)
{
    size_t n = (size_t)snprintf(out, cap, "%s_", key);
    for (const char *c = si; *c && n + 1 < cap; c++)
        if (*c != '^')
            out[n++] = *c == '/' || *c == ' ' ? '_' : *c;
    out[n] = '\0';
}

/* The factor from a unit of the program's (quantity.h) to SI. */
static double si_factor(const char *unit, const bac_si_scale *si)
{
    static const struct {
        const char *unit;
        size_t offset;
    } by[] = {{"L_c/T", offsetof(bac_si_scale, velocity)},
              {"1/T", offsetof(bac_si_scale, rate)},
              {"mu L_c^3/T^2", offsetof(bac_si_scale, power)},
              {"mu L_c^2/T", offsetof(bac_si_scale, force)},
              {"mu L_c^3/T", offsetof(bac_si_scale, moment)},
              {"L_c^3/T", offsetof(bac_si_scale, flux)},
              {"L_c", offsetof(bac_si_scale, length)}};
    for (size_t i = 0; i < sizeof by / sizeof by[0]; i++)
        if (!strcmp(unit, by[i].unit))
            return *(const double *)((const char *)si + by[i].offset);
    return 1.0; /* rad, and pure numbers */
}

/* The SI object: the units given, L_c, then the summary keys of the body's
 * summary (BAC_IN_FREE or BAC_IN_HELD) in SI, each named with its unit
 * (units.h has the factors). */
static json_t *summary_si(const bac_period *p, const bac_units *u, unsigned body)
{
    const bac_si_scale si = bac_units_scale(u, p->length);
    json_t *o = si_head(u, &si);
    int n;
    const bac_quantity *q = bac_quantities(&n);
    for (int i = 0; i < n; i++) {
        if (!q[i].value || !(q[i].in & body) || !(q[i].in & BAC_IN_SI))
            continue;
        char key[96];
        si_key(q[i].key, q[i].si, key, sizeof key);
        double v = q[i].value(p), f = si_factor(q[i].unit, &si);
        int none = bac_quantity_absent(&q[i], p, v);
        json_object_set_new(o, key, none ? json_null() : json_real(v * f));
    }
    return o;
}

/* What makes the run reproducible: program, command, solver, sizes,
 * threads, BLAS, the blob layout's rule and its friction error. */
static json_t *summary_run(const bac_period *p, const bac_provenance *prov)
{
    json_t *run = json_object();
    json_object_set_new(run, "program", json_string("bacillaria"));
    json_object_set_new(run, "version", json_string(BAC_VERSION));
    json_object_set_new(run, "commit", json_string(BAC_GIT));
    if (prov && prov->command)
        json_object_set_new(run, "command", json_string(prov->command));
    json_object_set_new(run, "solver", json_string(bac_period_solver_description(p)));
    if (p->method == BAC_METHOD_ITERATIVE) {
        json_object_set_new(run, "cg_tolerance", json_real(p->tol));
        json_object_set_new(run, "cg_iterations_mean", json_real(p->iterations_mean));
        json_object_set_new(run, "cg_iterations_max", json_integer(p->iterations_max));
    }
    json_object_set_new(run, "path", json_string(p->planar ? "planar (x, z block)" : "3D"));
    json_object_set_new(run, "blobs", json_integer(p->blobs));
    json_object_set_new(run, "unknowns", json_integer(p->unknowns));
    json_object_set_new(run, "solves", json_integer(p->solves));
    json_object_set_new(run, "half_period_symmetry", json_boolean(p->solves * 2 == p->samples));
    json_object_set_new(run, "threads", json_integer(p->threads));
    json_object_set_new(run, "parallel", json_string(bac_parallel_name(p->parallel)));
    json_object_set_new(run, "blas", json_string(openblas_get_config()));
    json_object_set_new(run, "blas_core", json_string(openblas_get_corename()));
    json_object_set_new(run, "layout_rule", json_string(bac_layout_rule_name(p->layout.rule)));
    /* (blob - cylinder) / cylinder friction; null outside the reference */
    json_t *fe = json_object();
    json_object_set_new(fe, "par", real_or_null(p->layout.err_par));
    json_object_set_new(fe, "perp", real_or_null(p->layout.err_perp));
    json_object_set_new(fe, "rot", real_or_null(p->layout.err_rot));
    json_object_set_new(run, "layout_friction_error", fe);
    json_object_set_new(run, "t_Omega_max", json_real(p->t_Omega_max));
    return run;
}

/* The keys whose numbers a person sets: the scene's (flags, scene files,
 * the explorer's sliders) and the SI units given (--units). */
static const char *const set_keys[] = {"aspect",   "nlambda", "amplitude", "wave_angle",
                                       "wall_gap", "mu_Pa_s", "h_m",       "period_s",
                                       NULL};

/* In jansson's text, each number of a set_keys key in its shortest exact
 * form (bac_format_double, scene.h: "aspect": 8.7, where 17 digits say
 * 8.6999999999999993; the same double either way), kept a real (8.0, not
 * 8, as jansson writes a whole real). In place: the text only shrinks. */
static void shorten_set_numbers(char *text)
{
    for (int k = 0; set_keys[k]; k++) {
        char pat[64];
        int pl = snprintf(pat, sizeof pat, "\"%s\": ", set_keys[k]);
        for (char *at = strstr(text, pat); at; at = strstr(at + 1, pat)) {
            if (at == text || (at[-1] != ' ' && at[-1] != '\n'))
                continue; /* inside a string, not a key */
            char *num = at + pl, *end = num;
            while (*end && strchr("+-.0123456789eE", *end))
                end++;
            char tok[64], out[40];
            size_t len = (size_t)(end - num);
            if (len == 0 || len >= sizeof tok)
                continue;
            memcpy(tok, num, len);
            tok[len] = '\0';
            double v;
            if (bac_parse_double(tok, set_keys[k], &v, NULL) != BAC_OK)
                continue;
            bac_format_double(out, v);
            char *e = strchr(out, 'e');
            if (e) { /* jansson's exponent: no '+', no leading zeros (6e-6) */
                char *d = e + 1 + (e[1] == '-');
                char *from = e[1] == '+' ? e + 2 : d;
                while (*from == '0' && from[1])
                    from++;
                memmove(d, from, strlen(from) + 1);
            } else if (!strchr(out, '.')) { /* a whole real stays a real: 8.0 */
                strcat(out, ".0");
            }
            size_t ol = strlen(out);
            if (ol > len)
                continue;
            memcpy(num, out, ol);
            memmove(num + ol, end, strlen(end) + 1);
        }
    }
}

/* o as JSON text, keys in order, 17 digits (the numbers a person set in
 * their shortest exact form), with a final newline (malloc'd), or NULL; o
 * is released either way. */
static char *dump_text(json_t *o)
{
    char *text = json_dumps(o, JSON_INDENT(2) | JSON_PRESERVE_ORDER | JSON_REAL_PRECISION(17));
    json_decref(o);
    if (!text)
        return NULL;
    shorten_set_numbers(text);
    /* jansson's allocator is malloc by default; add the final newline. */
    size_t n = strlen(text);
    char *out = realloc(text, n + 2);
    if (!out) {
        free(text);
        return NULL;
    }
    out[n] = '\n';
    out[n + 1] = '\0';
    return out;
}

/* The scene's keys both summaries share: size, shape, the sliding. */
static void summary_scene(json_t *o, const bac_period *p)
{
    const bac_scene *s = &p->scene;
    json_object_set_new(o, "nrods", json_integer(s->nrods));
    json_object_set_new(o, "aspect", json_real(bac_rods_of(s)->aspect));
    json_object_set_new(o, "nlambda", json_real(s->nlambda));
    json_object_set_new(o, "amplitude", json_real(bac_sliding_of(s)->amplitude));
}

/* A held body's summary (the colony anchored above the wall, period.h):
 * its pumping, power and the anchor's load instead of the swimming. */

/* The body kind's own parameters (kinds.h: own), keys with '_' for '-':
 * the flagellum's "wave_angle" (degrees). */
static void scene_own_json(json_t *o, const bac_scene *s, const bac_body_kind *kind)
{
    for (const bac_param *r = kind->own; r && r->name; r++) {
        const bac_param *p = bac_param_find(r->name);
        char key[64];
        snprintf(key, sizeof key, "%s", r->name);
        for (char *c = key; *c; c++)
            *c = *c == '-' ? '_' : *c;
        double v = bac_scene_value(s, p);
        json_object_set_new(o, key, p->type == BAC_PARAM_INT ? json_integer((json_int_t)v)
                                                             : json_real(v));
    }
}

static char *summary_held(const bac_period *p, const bac_provenance *prov,
                          const bac_units *units)
{
    const bac_scene *s = &p->scene;
    json_t *o = json_object();
    if (!o)
        return NULL;
    summary_rows(o, p, BAC_IN_HELD); /* the quantity table's */
    summary_scene(o, p);
    json_object_set_new(o, "body", json_string(bac_scene_body_kind(s)->name));
    json_object_set_new(o, "quality", quality_word(s->quality));
    const bac_sliding_kind *law = bac_sliding_kind_at(bac_sliding_of(s)->sliding_law);
    char w[256];
    bac_waveform_format(bac_scene_waveform(s), w, sizeof w);
    json_object_set_new(o, "sliding_law", json_string(law ? law->name : "?"));
    json_object_set_new(o, "waveform", json_string(w));
    json_object_set_new(o, "wall", json_true());
    json_object_set_new(o, "wall_gap", json_real(bac_scene_get(s, "wall-gap")));
    json_object_set_new(o, "samples", json_integer(p->samples));
    json_object_set_new(o, "blobs_per_rod", json_integer(p->layout.blobs_per_rod));
    json_object_set_new(o, "blob_radius", json_real(p->layout.blob_radius));
    json_object_set_new(o, "blob_spacing", json_real(p->layout.blob_spacing));
    json_object_set_new(o, "wall_seconds", json_real(p->wall_seconds));
    json_t *u = summary_units();
    json_object_set_new(u, "flux", json_string("L_c^3/T"));
    json_object_set_new(u, "wall_gap", json_string("h"));
    json_object_set_new(o, "units", u);
    if (units)
        json_object_set_new(o, "si", summary_si(p, units, BAC_IN_HELD));
    json_object_set_new(o, "run", summary_run(p, prov));
    return dump_text(o);
}

/* One line of the text summary (quantity.h, bac_quantity_text): in the
 * program's units (si NULL) or in SI. */
static void text_line(FILE *f, const bac_quantity *q, const bac_period *p,
                      const bac_si_scale *si)
{
    const bac_quantity_text *t = &q->text;
    const char *why = t->zero_by ? t->zero_by(p) : q->zero_by ? q->zero_by(p) : NULL;
    char value[64], note[256] = "";
    if (why)
        snprintf(value, sizeof value, " 0 (%s)", why);
    else
        snprintf(value, sizeof value, t->fmt ? t->fmt : "% .10e",
                 si ? q->value(p) * si_factor(q->unit, si) : q->value(p));
    if (t->note)
        t->note(p, si, note, sizeof note);
    else if (t->remark && !si)
        snprintf(note, sizeof note, "%s", t->remark);
    const char *label = bac_quantity_label(q);
    const char *unit = bac_quantity_printed_unit(q, si != NULL);
    if (si)
        fprintf(f, "           %-10s%s", label, value);
    else
        fprintf(f, "%-11s%s", label, value);
    if (note[0] && unit[0])
        fprintf(f, si ? "  %s %s" : "  %-7s %s", unit, note);
    else if (unit[0] || note[0])
        fprintf(f, "  %s", unit[0] ? unit : note);
    fputc('\n', f);
}

/* The lines of the body's summary in the order of their line numbers: the
 * ones after the SI block (BAC_TEXT_LAST) or the others, in SI (si) only
 * those that are in the SI block. */
static void text_lines(FILE *f, const bac_period *p, const bac_si_scale *si, int last)
{
    int n;
    const bac_quantity *q = bac_quantities(&n);
    unsigned body = p->held ? BAC_IN_HELD : BAC_IN_FREE;
    for (int line = 1; line <= n; line++)
        for (int i = 0; i < n; i++) {
            const bac_quantity_text *t = &q[i].text;
            int is_last = (t->flags & BAC_TEXT_LAST) != 0;
            if (t->line != line || !q[i].value || is_last != last ||
                (!is_last && !(q[i].in & body)) || (si && !(t->flags & BAC_TEXT_SI)) ||
                bac_quantity_absent(&q[i], p, q[i].value(p)))
                continue;
            text_line(f, &q[i], p, si);
        }
}

void bac_summary_text(FILE *f, const bac_period *p, const bac_units *units)
{
    text_lines(f, p, NULL, 0);
    if (units) {
        const bac_si_scale si = bac_units_scale(units, p->length);
        fprintf(f, "SI         mu = %g Pa s, h = %g m, T = %g s: L_c = %g h = %.6g m\n",
                units->mu, units->h, units->period, p->length, si.length);
        text_lines(f, p, &si, 0);
    }
    text_lines(f, p, NULL, 1);
}

char *bac_summary_json(const bac_period *p, const bac_provenance *prov)
{
    return bac_summary_json_si(p, prov, NULL);
}

char *bac_summary_json_si(const bac_period *p, const bac_provenance *prov,
                          const bac_units *units)
{
    if (p->held)
        return summary_held(p, prov, units);
    const bac_scene *s = &p->scene;
    json_t *o = json_object();
    if (!o)
        return NULL;
    /* The summary keys, flat, in output units: the quantity table's. */
    summary_rows(o, p, BAC_IN_FREE);
    json_object_set_new(o, "nrods", json_integer(s->nrods));
    json_object_set_new(o, "aspect", json_real(bac_rods_of(s)->aspect));
    json_object_set_new(o, "nlambda", json_real(s->nlambda));
    json_object_set_new(o, "amplitude", json_real(bac_sliding_of(s)->amplitude));
    /* body "colony" or "flagellum"; the flagellum's wave angle (degrees)
     * only where it applies (aspect and amplitude are then unused). */
    const bac_body_kind *kind = bac_scene_body_kind(s);
    json_object_set_new(o, "body", json_string(kind->name));
    json_object_set_new(o, "quality", quality_word(s->quality));
    if (bac_body_kind_uses(kind, "sliding-law")) {
        const bac_sliding_kind *law = bac_sliding_kind_at(bac_sliding_of(s)->sliding_law);
        char w[256];
        bac_waveform_format(bac_scene_waveform(s), w, sizeof w);
        json_object_set_new(o, "sliding_law", json_string(law ? law->name : "?"));
        json_object_set_new(o, "waveform", json_string(w));
    }
    scene_own_json(o, s, kind);
    json_object_set_new(o, "samples", json_integer(p->samples));
    json_object_set_new(o, "blobs_per_rod", json_integer(p->layout.blobs_per_rod));
    json_object_set_new(o, "blob_radius", json_real(p->layout.blob_radius));
    json_object_set_new(o, "blob_spacing", json_real(p->layout.blob_spacing));
    json_object_set_new(o, "wall_seconds", json_real(p->wall_seconds));
    json_object_set_new(o, "units", summary_units());
    if (units)
        json_object_set_new(o, "si", summary_si(p, units, BAC_IN_FREE));
    if (prov && prov->track)
        json_object_set_new(o, "track", summary_track(p, prov));
    json_object_set_new(o, "run", summary_run(p, prov));
    return dump_text(o);
}

char *bac_forces_csv(const bac_period *p, size_t *len)
{
    if (!p->forces)
        return NULL;
    char *buf = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&buf, &size);
    if (!f)
        return NULL;
    const int I = p->scene.nrods - 1;
    fprintf(f, "t,interface,S_x,S_z,M\n");
    for (int k = 0; k < p->samples; k++)
        for (int n = 0; n < I; n++) {
            size_t i = (size_t)k * I + n;
            fprintf(f, "%.17g,%d,%.17g,%.17g,%.17g\n", p->t[k], n + 1, p->S_x[i], p->S_z[i],
                    p->S_M[i]);
        }
    if (fclose(f) != 0) {
        free(buf);
        return NULL;
    }
    *len = size;
    return buf;
}

char *bac_path_csv(const bac_period *p, int periods, size_t *len)
{
    char *buf = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&buf, &size);
    if (!f)
        return NULL;
    fprintf(f, "t,com_x,com_z,theta\n");
    const int K = p->samples;
    const long n_pts = (long)periods * K + 1;
    /* the interpolant prepared once for every point (O(K) each, not O(K^2)) */
    double *t = malloc(3 * (size_t)n_pts * sizeof *t);
    if (!t || n_pts > INT_MAX) {
        free(t);
        fclose(f);
        free(buf);
        return NULL;
    }
    double *x = t + n_pts, *z = x + n_pts;
    for (long i = 0; i < n_pts; i++)
        t[i] = (double)i / K;
    int ok = bac_instant_com_path(p, (int)n_pts, t, x, z, NULL) == BAC_OK;
    for (long i = 0; ok && i < n_pts; i++) {
        long n = i / K;
        double th = i % K == 0 ? n * p->dtheta : p->theta[i % K] + n * p->dtheta;
        fprintf(f, "%.17g,%.17g,%.17g,%.17g\n", t[i], x[i], z[i], th);
    }
    free(t);
    if (fclose(f) != 0 || !ok) {
        free(buf);
        return NULL;
    }
    *len = size;
    return buf;
}

char *bac_timeseries_csv(const bac_period *p, size_t *len)
{
    char *buf = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&buf, &size);
    if (!f)
        return NULL;
    if (p->held) { /* the anchored colony: pumping and the anchor's load */
        fprintf(f, "t,Q,P,F_anchor_x,F_anchor_z,T_anchor\n");
        for (int k = 0; k < p->samples; k++)
            fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", p->t[k], p->Q[k], p->P[k],
                    p->F_anchor_x[k], p->F_anchor_z[k], p->T_anchor[k]);
    }
    if (!p->held)
        fprintf(f, "t,U'_x,U'_z,Omega,theta,com_x,com_z,U1'_x,U1'_z,M_UOmega_x,"
                   "M_UOmega_z,gamma_dot,P\n");
    for (int k = 0; !p->held && k < p->samples; k++)
        fprintf(f,
                "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                "%.17g,%.17g\n",
                p->t[k], p->Ux[k], p->Uz[k], p->Omega[k], p->theta[k], p->com_x[k],
                p->com_z[k], p->U1x[k], p->U1z[k], p->MUOx[k], p->MUOz[k],
                p->gamma_dot[k], p->P[k]);
    if (fclose(f) != 0) {
        free(buf);
        return NULL;
    }
    *len = size;
    return buf;
}
