/*
 * evolve_draw.c: evolve's pictures, movie and VTK series while it
 * integrates; see evolve_draw.h.
 *
 * The movie: ffmpeg reads raw RGBA frames on its standard input
 * (-f rawvideo), so no frame goes to the disk and each is encoded as it
 * is drawn. SIGPIPE is ignored while it runs: an ffmpeg that dies shows
 * as a failed write (EPIPE), an error naming the movie, not a killed
 * program. A signal that ends the program (SIGINT, SIGTERM, SIGHUP,
 * SIGQUIT) stops ffmpeg and removes the temporary movie first.
 */
#include "cli/evolve_draw.h"

#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli/cli.h"
#include "io/mp4_check.h"
#include "io/output.h"
#include "io/png.h"
#include "io/vtk.h"
#include "render/load.h"

struct bac_evolve_draw {
    bac_evolve_draw_opts o;
    const bac_render_api *gl;
    bac_evolve_picture *pic;
    size_t frames; /* drawn */
    /* the movie */
    char movie_tmp[PATH_MAX + 64];
    pid_t ffmpeg;
    int pipe_fd;
    /* the VTK series */
    bac_out_result *res;
    double *times;
    size_t ntimes, times_cap;
    int tracers; /* the frames carry tracers */
};

int bac_cli_on_path(const char *prog)
{
    const char *path = getenv("PATH");
    char buf[PATH_MAX];
    for (const char *p = path ? path : ""; *p;) {
        size_t l = strcspn(p, ":");
        snprintf(buf, sizeof buf, "%.*s/%s", (int)l, p, prog);
        if (access(buf, X_OK) == 0)
            return 1;
        p += l;
        if (*p == ':')
            p++;
    }
    return 0;
}

int bac_evolve_draw_wanted(const bac_evolve_draw_opts *o)
{
    return o->frames || o->movie || o->vtk;
}

/* ---- signals: the temporary movie removed ---- */

static char sig_movie[PATH_MAX + 64];
static volatile pid_t sig_child;

static void on_signal(int sig)
{
    pid_t c = sig_child;
    if (c > 0) {
        kill(c, SIGTERM);
        waitpid(c, NULL, 0);
    }
    if (sig_movie[0])
        unlink(sig_movie);
    signal(sig, SIG_DFL);
    raise(sig);
}

static void catch_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
        sigaction(sigs[i], &sa, NULL);
    signal(SIGPIPE, SIG_IGN);
}

/* ---- the movie ---- */

/* --movie FILE.mp4: a file name ending .mp4, its folder there, ffmpeg. */
static int check_movie(const char *cmd, const char *out, char *tmp, size_t cap)
{
    char msg[PATH_MAX + 128], dir[PATH_MAX];
    size_t ol = strlen(out);
    struct stat sb;
    if (ol == 0 || out[ol - 1] == '/' || (stat(out, &sb) == 0 && S_ISDIR(sb.st_mode))) {
        snprintf(msg, sizeof msg, "--movie '%s' is a folder: give the movie's file, FILE.mp4",
                 out);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    if (ol < 4 || strcmp(out + ol - 4, ".mp4") != 0) {
        snprintf(msg, sizeof msg, "--movie '%s': a movie is H.264 in MP4, name it FILE.mp4", out);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    if (!bac_cli_on_path("ffmpeg"))
        return bac_cli_error(cmd, BAC_EINPUT, "--movie: ffmpeg not found on PATH (Debian "
                                              "package ffmpeg)");
    bac_err err;
    bac_cli_split_path(out, dir, sizeof dir);
    if (bac_out_check_dir(dir, &err))
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);
    snprintf(tmp, cap, "%s/.bacillaria-movie-%ld.mp4", dir, (long)getpid());
    return BAC_EXIT_OK;
}

/* ffmpeg reading W x H RGBA frames on a pipe into d->movie_tmp. */
static bac_status start_ffmpeg(bac_evolve_draw *d, bac_err *err)
{
    int fd[2];
    if (pipe(fd) != 0)
        return bac_fail(err, BAC_EIO, "--movie: cannot make a pipe to ffmpeg: %s",
                        strerror(errno));
    char size[32], rate[16];
    snprintf(size, sizeof size, "%dx%d", d->o.width, d->o.height);
    snprintf(rate, sizeof rate, "%d", d->o.fps);
    pid_t pid = fork();
    if (pid < 0) {
        close(fd[0]);
        close(fd[1]);
        return bac_fail(err, BAC_EIO, "--movie: cannot start ffmpeg: %s", strerror(errno));
    }
    if (pid == 0) {
        dup2(fd[0], 0);
        close(fd[0]);
        close(fd[1]);
        execlp("ffmpeg", "ffmpeg", "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt",
               "rgba", "-s", size, "-framerate", rate, "-i", "-", "-c:v", "libx264", "-pix_fmt",
               "yuv420p", "-movflags", "+faststart", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
               "-f", "mp4", d->movie_tmp, (char *)NULL);
        _exit(127);
    }
    close(fd[0]);
    d->ffmpeg = sig_child = pid;
    d->pipe_fd = fd[1];
    snprintf(sig_movie, sizeof sig_movie, "%s", d->movie_tmp);
    return BAC_OK;
}

/* The frame's pixels to ffmpeg. */
static bac_status pipe_frame(bac_evolve_draw *d, const unsigned char *px, bac_err *err)
{
    size_t n = (size_t)d->o.width * d->o.height * 4, done = 0;
    while (done < n) {
        ssize_t w = write(d->pipe_fd, px + done, n - done);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0)
            return bac_fail(err, BAC_EIO, "--movie '%s': ffmpeg stopped taking frames (%s)",
                            d->o.movie, w < 0 ? strerror(errno) : "no progress");
        done += (size_t)w;
    }
    return BAC_OK;
}

/* ffmpeg's end: its status, and 0 when it was not running. */
static int stop_ffmpeg(bac_evolve_draw *d)
{
    if (d->pipe_fd >= 0)
        close(d->pipe_fd);
    d->pipe_fd = -1;
    if (d->ffmpeg <= 0)
        return 0;
    int status = 0;
    pid_t w;
    while ((w = waitpid(d->ffmpeg, &status, 0)) < 0 && errno == EINTR)
        ;
    d->ffmpeg = sig_child = 0;
    return w < 0 ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* The movie finished: ffmpeg's status, the file whole, moved into place. */
static int finish_movie(const char *cmd, bac_evolve_draw *d)
{
    char msg[2 * PATH_MAX + 160], why[256];
    int rc = stop_ffmpeg(d);
    if (rc != 0) {
        snprintf(msg, sizeof msg, "--movie: ffmpeg failed (status %d) making '%s'; nothing "
                 "replaced", rc, d->o.movie);
        return bac_cli_error(cmd, BAC_EIO, msg);
    }
    if (!bac_mp4_whole(d->movie_tmp, why, sizeof why)) {
        snprintf(msg, sizeof msg, "--movie: ffmpeg exited 0 but its movie is broken (%s); '%s' "
                 "not replaced", why, d->o.movie);
        return bac_cli_error(cmd, BAC_EIO, msg);
    }
    if (rename(d->movie_tmp, d->o.movie) != 0) {
        snprintf(msg, sizeof msg, "output: cannot write '%s': %s", d->o.movie, strerror(errno));
        return bac_cli_error(cmd, BAC_EIO, msg);
    }
    sig_movie[0] = '\0';
    return BAC_EXIT_OK;
}

/* ---- the VTK series ---- */

static int series_owns(const char *name)
{
    if (!strcmp(name, "evolve.pvd"))
        return 1;
    const char *s = !strncmp(name, "blobs_", 6) ? name + 6 : !strncmp(name, "tracers_", 8) ? name + 8
                                                                                        : NULL;
    if (!s || !(*s >= '0' && *s <= '9'))
        return 0;
    while (*s >= '0' && *s <= '9')
        s++;
    return !strcmp(s, ".vtp");
}

static const bac_out_kind series_kind = {.seal = "evolve.pvd", .owns = series_owns};

/* One frame's blobs (and tracers) as .vtp files in the stage. */
static bac_status vtk_frame(bac_evolve_draw *d, const bac_evolve_frame *f, bac_err *err)
{
    double *xyz = malloc(3 * (f->nblobs ? f->nblobs : 1) * sizeof *xyz);
    long *ids = malloc((f->nblobs ? f->nblobs : 1) * sizeof *ids);
    double *vec = f->force ? malloc(3 * (f->nblobs ? f->nblobs : 1) * sizeof *vec) : NULL;
    if (!xyz || !ids || (f->force && !vec)) {
        free(xyz), free(ids), free(vec);
        return bac_fail(err, BAC_ENOMEM, "--vtk: out of memory");
    }
    double L = f->length;
    for (size_t i = 0; i < 3 * f->nblobs; i++) {
        xyz[i] = f->pos[i] / L;
        if (vec) /* mu = 1, h, T: a force h^2/T is L_c^2/T over L^2 */
            vec[i] = f->force[i] / (L * L);
    }
    for (size_t b = 0; b < f->nbodies; b++)
        for (size_t i = f->bodies[b].first; i < f->bodies[b].first + f->bodies[b].count; i++)
            ids[i] = (long)b + 1;
    bac_vtk_points pt = {.n = f->nblobs, .xyz = xyz, .id_name = "body", .ids = ids,
                         .vec_name = "force", .vec = vec, .t = f->t, .radius = f->blob_radius / L};
    char name[64], *text = NULL;
    size_t len = 0;
    snprintf(name, sizeof name, "blobs_%05zu.vtp", f->row);
    bac_status st = bac_vtk_points_text(&pt, &text, &len, err);
    if (!st)
        st = bac_out_result_write(d->res, name, text, len, err);
    free(text);
    free(xyz), free(ids), free(vec);
    if (st || !f->ntracers)
        return st;
    pt = (bac_vtk_points){.n = f->ntracers, .xyz = f->tracer, .id_name = "tracer", .t = f->t};
    snprintf(name, sizeof name, "tracers_%05zu.vtp", f->row);
    if (!(st = bac_vtk_points_text(&pt, &text, &len, err)))
        st = bac_out_result_write(d->res, name, text, len, err);
    free(text);
    d->tracers = 1;
    return st;
}

/* The series' index and the commit. */
static int finish_vtk(const char *cmd, bac_evolve_draw *d)
{
    size_t n = d->ntimes, parts = d->tracers ? 2 : 1;
    char (*names)[48] = malloc((n ? n : 1) * parts * sizeof *names);
    const char **files = malloc((n ? n : 1) * parts * sizeof *files);
    bac_err err;
    bac_status st = names && files ? BAC_OK : bac_fail(&err, BAC_ENOMEM, "--vtk: out of memory");
    for (size_t k = 0; !st && k < n; k++) {
        snprintf(names[parts * k], sizeof names[0], "blobs_%05zu.vtp", k);
        if (parts == 2)
            snprintf(names[parts * k + 1], sizeof names[0], "tracers_%05zu.vtp", k);
        for (size_t p = 0; p < parts; p++)
            files[parts * k + p] = names[parts * k + p];
    }
    char *pvd = NULL;
    size_t len = 0;
    if (!st)
        st = bac_vtk_pvd_text((int)n, d->times, files, (int)parts, &pvd, &len, &err);
    if (!st)
        st = bac_out_result_write(d->res, "evolve.pvd", pvd, len, &err);
    if (st)
        bac_out_result_abort(d->res);
    else
        st = bac_out_result_commit(d->res, &err);
    d->res = NULL;
    free(pvd);
    free(names);
    free(files);
    return st ? bac_cli_error(cmd, st, err.msg) : BAC_EXIT_OK;
}

/* ---- open, frame, close ---- */

/* The picture (the module loaded, the shaders found). */
static int open_picture(const char *cmd, bac_evolve_draw *d)
{
    bac_err err;
    if (!(d->gl = bac_render_load(&err)))
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);
    char shaders[PATH_MAX], cmap[PATH_MAX];
    if (!bac_cli_find_data("shaders", shaders, sizeof shaders) ||
        !bac_cli_find_data("assets/colormap_viridis.csv", cmap, sizeof cmap))
        return bac_cli_error(cmd, BAC_EINPUT, "cannot find shaders/ and "
                                              "assets/colormap_viridis.csv (set BAC_DATA to the "
                                              "project folder)");
    bac_evolve_picture_opts po = {.view = (bac_evolve_view)d->o.view, .slice = d->o.slice,
                                  .caption = d->o.caption};
    d->pic = d->gl->evolve_picture_new(d->o.width, d->o.height, shaders, cmap, &po, &err);
    return d->pic ? BAC_EXIT_OK : bac_cli_error(cmd, BAC_EIO, err.msg);
}

/* The outputs' checks and preparations, in the order a reader fixes them. */
static int open_outputs(const char *cmd, bac_evolve_draw *d)
{
    bac_err err;
    int status;
    if (d->o.frames && bac_out_prepare_dir(d->o.frames, &err))
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);
    if (d->o.movie &&
        (status = check_movie(cmd, d->o.movie, d->movie_tmp, sizeof d->movie_tmp)))
        return status;
    if (d->o.vtk && (bac_out_result_prepare(d->o.vtk, &err) ||
                     bac_out_result_begin(d->o.vtk, &series_kind, &d->res, &err)))
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);
    if ((d->o.frames || d->o.movie) && (status = open_picture(cmd, d)))
        return status;
    catch_signals();
    bac_status st = d->o.movie ? start_ffmpeg(d, &err) : BAC_OK;
    return st ? bac_cli_error(cmd, st, err.msg) : BAC_EXIT_OK;
}

int bac_evolve_draw_open(const char *cmd, const bac_evolve_draw_opts *o, bac_evolve_draw **out)
{
    *out = NULL;
    bac_evolve_draw *d = calloc(1, sizeof *d);
    if (!d)
        return bac_cli_error(cmd, BAC_ENOMEM, "out of memory");
    d->o = *o;
    d->pipe_fd = -1;
    int status = open_outputs(cmd, d);
    if (status) {
        bac_evolve_draw_close(cmd, d, 0);
        return status;
    }
    *out = d;
    return BAC_EXIT_OK;
}

bac_status bac_evolve_draw_frame(void *ctx, const bac_evolve_frame *f, bac_err *err)
{
    bac_evolve_draw *d = ctx;
    bac_status st = BAC_OK;
    if (d->pic) {
        if ((st = d->gl->evolve_picture_draw(d->pic, f, err)))
            return st;
        const unsigned char *px = d->gl->evolve_picture_pixels(d->pic);
        char path[PATH_MAX + 32];
        if (d->o.frames) {
            snprintf(path, sizeof path, "%s/frame_%05zu.png", d->o.frames, f->row);
            if ((st = bac_png_write_rgba(path, d->o.width, d->o.height, px, err)))
                return st;
        }
        if (d->o.movie && (st = pipe_frame(d, px, err)))
            return st;
    }
    if (d->res) {
        if ((st = vtk_frame(d, f, err)))
            return st;
        if (d->ntimes >= d->times_cap) {
            size_t cap = d->times_cap ? 2 * d->times_cap : 256;
            double *t = realloc(d->times, cap * sizeof *t);
            if (!t)
                return bac_fail(err, BAC_ENOMEM, "--vtk: out of memory");
            d->times = t;
            d->times_cap = cap;
        }
        d->times[d->ntimes++] = f->t;
    }
    d->frames++;
    return BAC_OK;
}

/* What was written, one line each. */
static void say_wrote(const bac_evolve_draw *d)
{
    if (d->o.frames)
        printf("wrote      %zu frames (%dx%d) to %s/\n", d->frames, d->o.width, d->o.height,
               d->o.frames);
    if (d->o.movie)
        printf("wrote      %s (%zu frames, %dx%d, %d fps)\n", d->o.movie, d->frames,
               d->o.width, d->o.height, d->o.fps);
    if (d->o.vtk)
        printf("wrote      %zu time steps as VTK to %s/ (evolve.pvd: open it in ParaView)\n",
               d->ntimes, d->o.vtk);
}

int bac_evolve_draw_close(const char *cmd, bac_evolve_draw *d, int ok)
{
    if (!d)
        return BAC_EXIT_OK;
    int status = BAC_EXIT_OK;
    if (d->o.movie && d->ffmpeg > 0) {
        if (ok)
            status = finish_movie(cmd, d);
        else
            stop_ffmpeg(d);
    }
    if (d->movie_tmp[0] && (!ok || status))
        unlink(d->movie_tmp);
    sig_movie[0] = '\0';
    if (d->res) {
        if (ok && !status)
            status = finish_vtk(cmd, d);
        else
            bac_out_result_abort(d->res);
    }
    if (ok && !status)
        say_wrote(d);
    if (d->pic)
        d->gl->evolve_picture_free(d->pic);
    free(d->times);
    free(d);
    return status;
}
