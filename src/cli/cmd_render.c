/*
 * cmd_render.c: `bacillaria render` and `bacillaria movie`, frames of the
 * colony swimming (MODEL.md sections 7 and 8.5).
 *
 *   bacillaria render [scene flags] [--frames K] [--periods P] [--size WxH]
 *                     [--time t] [--out DIR]
 *   bacillaria movie  [scene flags] [--frames K] [--periods P] [--size WxH]
 *                     [--grid nlambda=a,b,...] --out FILE.mp4
 *
 * One period is computed first (bac_period_compute); each frame at time t
 * then costs one solve (bac_instant_at): blobs and forces in the lab frame,
 * the fluid velocity on a grid in the mid-plane (bac_field_compute, OpenMP),
 * evenly spaced streamlines of it (bac_streamlines_compute), the
 * centre-of-mass trajectory so far, an arrow for the colony velocity
 * (green) and one for its rotation (orange, at the leading rod end, across
 * the colony, length proportional to |Omega|). The view follows the centre
 * of mass with a fixed extent so the fluid moves past. Drawing is OpenGL
 * 3.3 core through OSMesa (src/render), frames are PNG, a movie is H.264
 * yuv420p by ffmpeg (plays in a browser). K is frames per period.
 *
 * Bad input (size 0 or above 8192, frames out of range, an output folder
 * that cannot be written, ffmpeg missing for a movie) is refused before any
 * work with exit status 2; nothing already written is overwritten except
 * the frames and movie asked for, each replaced atomically.
 */
#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli/cli.h"
#include "model/body.h"
#include "core/bac_clock.h"
#include "io/output.h"
#include "io/png.h"
#include "model/period.h"
#include "render/picture.h"

#define MAX_SIZE 8192
#define MAX_GRID 8

typedef struct {
    int frames, periods, width, height;
    double time; /* < 0: not given */
    const char *out;
    int ngrid;
    double grid_nlambda[MAX_GRID];
    int chrono;
} render_opts;

static void progress(int done, int total, double t0)
{
    if (!isatty(2))
        return;
    int width = 40, fill = total ? done * width / total : width;
    double el = bac_clock_seconds() - t0, left = done ? el * (total - done) / done : 0.0;
    fprintf(stderr, "\r  [%.*s%*s] %d/%d frames, %.1f s, %.0f s left ", fill,
            "########################################", width - fill, "", done, total, el, left);
    if (done == total)
        fputc('\n', stderr);
    fflush(stderr);
}

/* Place panel pixels side by side into one RGBA image. */
static void composite(bac_picture **pns, int n, unsigned char *img, int W, int H)
{
    int pw = W / n;
    for (int p = 0; p < n; p++) {
        const unsigned char *src = bac_picture_pixels(pns[p]);
        for (int y = 0; y < H; y++)
            memcpy(img + ((size_t)y * W + (size_t)p * pw) * 4, src + (size_t)y * pw * 4,
                   (size_t)pw * 4);
    }
}

static int parse_size(const char *s, int *w, int *h)
{
    char *end;
    long a = strtol(s, &end, 10);
    if (end == s || (*end != 'x' && *end != 'X'))
        return 0;
    const char *p = end + 1;
    long b = strtol(p, &end, 10);
    if (end == p || *end)
        return 0;
    if (a < 16 || b < 16 || a > MAX_SIZE || b > MAX_SIZE)
        return 0;
    *w = (int)a;
    *h = (int)b;
    return 1;
}

static int parse_grid(const char *s, render_opts *o)
{
    /* the parameter by its flag name or its symbol: nlambda= or N_lambda= */
    if (!strncmp(s, "nlambda=", 8))
        s += 8;
    else if (!strncmp(s, "N_lambda=", 9))
        s += 9;
    else
        return 0;
    o->ngrid = 0;
    while (*s) {
        char *end;
        double v = strtod(s, &end);
        if (end == s || !isfinite(v) || fabs(v) > 100 || o->ngrid >= MAX_GRID)
            return 0;
        o->grid_nlambda[o->ngrid++] = v;
        s = end;
        if (*s == ',')
            s++;
        else if (*s)
            return 0;
    }
    return o->ngrid > 0;
}

/* ffmpeg on PATH? */
static int have_ffmpeg(void)
{
    const char *path = getenv("PATH");
    if (!path)
        return 0;
    char buf[PATH_MAX];
    for (const char *p = path; *p;) {
        size_t l = strcspn(p, ":");
        snprintf(buf, sizeof buf, "%.*s/ffmpeg", (int)l, p);
        if (access(buf, X_OK) == 0)
            return 1;
        p += l;
        if (*p == ':')
            p++;
    }
    return 0;
}

static int run_ffmpeg(const char *dir, const char *out_tmp)
{
    char pattern[PATH_MAX + 128];
    snprintf(pattern, sizeof pattern, "%s/frame_%%05d.png", dir);
    pid_t pid = fork();
    if (pid < 0)
        return -1;
    if (pid == 0) {
        execlp("ffmpeg", "ffmpeg", "-y", "-loglevel", "error", "-framerate", "30", "-i",
               pattern, "-c:v", "libx264", "-pix_fmt", "yuv420p", "-movflags", "+faststart",
               "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-f", "mp4", out_tmp, (char *)NULL);
        _exit(127);
    }
    int status;
    if (waitpid(pid, &status, 0) < 0)
        return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static int render_main(int argc, char **argv, int movie)
{
    const char *cmd = movie ? "movie" : "render";
    enum { O_FRAMES = BAC_CLI_OPT_OWN, O_PERIODS, O_SIZE, O_TIME, O_OUT, O_GRID, O_HELP, O_CHRONO };
    struct option opts[64];
    size_t no = bac_cli_scene_options(opts, 48);
    opts[no++] = (struct option){"frames", required_argument, NULL, O_FRAMES};
    opts[no++] = (struct option){"periods", required_argument, NULL, O_PERIODS};
    opts[no++] = (struct option){"size", required_argument, NULL, O_SIZE};
    opts[no++] = (struct option){"out", required_argument, NULL, O_OUT};
    opts[no++] = (struct option){"help", no_argument, NULL, O_HELP};
    if (movie)
        opts[no++] = (struct option){"grid", required_argument, NULL, O_GRID};
    else {
        opts[no++] = (struct option){"time", required_argument, NULL, O_TIME};
        opts[no++] = (struct option){"chronophotograph", no_argument, NULL, O_CHRONO};
    }
    opts[no++] = (struct option){NULL, 0, NULL, 0};

    bac_scene scene;
    bac_scene_defaults(&scene);
    render_opts o = {.frames = 48, .periods = 1, .width = 1280, .height = 720, .time = -1.0};
    char msg[PATH_MAX + BAC_ERR_LEN + 128];
    bac_err err;
    bac_status st;
    bac_cli_getopt_start();
    int c, fst;
    while ((c = bac_cli_next(cmd, argc, argv, opts, &scene, &fst)) != -1) {
        if (c == BAC_CLI_FAIL)
            return fst;
        switch (c) {
        case O_FRAMES:
            if (bac_parse_int(optarg, "frames", &o.frames, &err) || o.frames < 1 ||
                o.frames > 10000) {
                snprintf(msg, sizeof msg, "--frames must be an integer in [1, 10000], got '%s'",
                         optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            break;
        case O_PERIODS:
            if (bac_parse_int(optarg, "periods", &o.periods, &err) || o.periods < 1 ||
                o.periods > 1000) {
                snprintf(msg, sizeof msg, "--periods must be an integer in [1, 1000], got '%s'",
                         optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            break;
        case O_SIZE:
            if (!parse_size(optarg, &o.width, &o.height)) {
                snprintf(msg, sizeof msg,
                         "--size must be WxH with 16 <= W, H <= %d, got '%s'", MAX_SIZE, optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            break;
        case O_TIME:
            if (bac_parse_double(optarg, "time", &o.time, &err) || o.time < 0 || o.time > 1e6) {
                snprintf(msg, sizeof msg, "--time must be a number in [0, 1e6] (in T), got '%s'",
                         optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            break;
        case O_OUT:
            o.out = optarg;
            break;
        case O_CHRONO:
            o.chrono = 1;
            break;
        case O_GRID:
            if (!parse_grid(optarg, &o)) {
                snprintf(msg, sizeof msg,
                         "--grid must be nlambda=a,b,... or N_lambda=a,b,... (1 to %d values in "
                         "[-100, 100]), got '%s'",
                         MAX_GRID, optarg);
                return bac_cli_error(cmd, BAC_EINPUT, msg);
            }
            break;
        case O_HELP:
            printf("usage: bacillaria %s [scene flags as for run] [--frames K] [--periods P]\n"
                   "       [--size WxH] %s\n\n"
                   "Frames of the colony in the lab frame: the fluid speed in the mid-plane as\n"
                   "colour (viridis, with a colour bar), evenly spaced streamlines (white), the\n"
                   "centre-of-mass trajectory (red), arrows for the colony velocity (green)\n"
                   "and rotation (orange). K frames per period (default 48), P periods\n"
                   "(default 1), 1280x720 by default.\n%s",
                   cmd, movie ? "[--grid nlambda=a,b,...] --out FILE.mp4" : "[--time t | --chronophotograph] [--out DIR]",
                   movie ? "A movie is H.264, yuv420p, 30 frames a second (ffmpeg); --grid lays\n"
                           "several N_lambda side by side, like the paper's panels.\n"
                         : "--out DIR (default frames) gets frame_00000.png, ...; --time t\n"
                           "renders the one instant t (in T) to DIR/frame.png;\n"
                           "--chronophotograph draws 8 instants of one period overlaid in the\n"
                           "mean frame, with the symmetric instants marked, to\n"
                           "DIR/chronophotograph.png.\n");
            return BAC_EXIT_OK;
        }
    }
    if ((st = bac_scene_layout(&scene, NULL, &err)) ||
        (st = bac_scene_require(&scene, BAC_KIND_RODS, cmd, &err)))
        return bac_cli_error(cmd, st, err.msg);

    /* Output checks before any work. */
    char dir[PATH_MAX], tmpdir[PATH_MAX + 64] = "";
    const char *out = o.out ? o.out : (movie ? NULL : "frames");
    if (movie) {
        if (!out)
            return bac_cli_error(cmd, BAC_EINPUT, "--out FILE.mp4 is required");
        if (!have_ffmpeg())
            return bac_cli_error(cmd, BAC_EINPUT,
                                 "ffmpeg not found on PATH (Debian package ffmpeg)");
        const char *slash = strrchr(out, '/');
        snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - out) : 1, slash ? out : ".");
        if (slash == out)
            strcpy(dir, "/");
        if ((st = bac_out_prepare_dir(dir, &err)))
            return bac_cli_error(cmd, BAC_EINPUT, err.msg);
        snprintf(tmpdir, sizeof tmpdir, "%s/.bacillaria-frames-XXXXXX", dir);
        if (!mkdtemp(tmpdir)) {
            snprintf(msg, sizeof msg, "output: cannot write to '%s': %s", dir, strerror(errno));
            return bac_cli_error(cmd, BAC_EINPUT, msg);
        }
    } else {
        snprintf(dir, sizeof dir, "%s", out);
        if ((st = bac_out_prepare_dir(dir, &err)))
            return bac_cli_error(cmd, BAC_EINPUT, err.msg);
    }

    int npan = movie && o.ngrid ? o.ngrid : 1;
    int pw = o.width / npan;
    if (pw < 16) {
        snprintf(msg, sizeof msg, "--size %dx%d is too narrow for %d panels", o.width, o.height,
                 npan);
        return bac_cli_error(cmd, BAC_EINPUT, msg);
    }
    bac_picture *pns[MAX_GRID] = {NULL};
    int status = BAC_EXIT_OK;
    unsigned char *img = NULL;
    char shaders[PATH_MAX], cmap[PATH_MAX];
    if (!bac_cli_find_data("shaders", shaders, sizeof shaders) ||
        !bac_cli_find_data("assets/colormap_viridis.csv", cmap, sizeof cmap)) {
        status = bac_cli_error(cmd, BAC_EINPUT,
                               "cannot find shaders/ and assets/colormap_viridis.csv (set "
                               "BAC_DATA to the project folder)");
        goto cleanup;
    }
    for (int p = 0; p < npan; p++) {
        bac_scene sp = scene;
        if (movie && o.ngrid)
            sp.nlambda = o.grid_nlambda[p];
        if (!(pns[p] = bac_picture_new(&sp, pw, o.height, shaders, cmap, &err))) {
            status = bac_cli_error(cmd, BAC_EIO, err.msg);
            goto cleanup;
        }
    }
    int W = pw * npan, H = o.height;
    img = malloc((size_t)W * H * 4);
    if (!img) {
        status = bac_cli_error(cmd, BAC_ENOMEM, "out of memory for the frame");
        goto cleanup;
    }
    if (o.chrono) {
        if ((st = bac_picture_chrono(pns[0], 8, &err))) {
            status = bac_cli_error(cmd, st, err.msg);
            goto cleanup;
        }
        char path[PATH_MAX + 96];
        snprintf(path, sizeof path, "%s/chronophotograph.png", dir);
        if ((st = bac_png_write_rgba(path, W, H, bac_picture_pixels(pns[0]), &err))) {
            status = bac_cli_error(cmd, BAC_EINPUT, err.msg);
            goto cleanup;
        }
        double tm[2], tc[2];
        bac_picture_symmetric_instants(&scene, tm, tc);
        printf("wrote %s: 8 instants of one period in the mean frame; mirror-symmetric at "
               "t = %.4f, %.4f T (cyan axes), centrally symmetric at t = %.4f, %.4f T "
               "(magenta bars)\n",
               path, tm[0], tm[1], tc[0], tc[1]);
        goto cleanup;
    }
    int total = o.time >= 0 ? 1 : o.frames * o.periods;
    double t0 = bac_clock_seconds(), t_draw = 0.0;
    for (int k = 0; k < total; k++) {
        double t = o.time >= 0 ? o.time : (double)k / o.frames;
        double td = bac_clock_seconds();
        for (int p = 0; p < npan; p++)
            if ((st = bac_picture_draw(pns[p], t, NULL, &err))) {
                status = bac_cli_error(cmd, st, err.msg);
                goto cleanup;
            }
        t_draw += bac_clock_seconds() - td;
        composite(pns, npan, img, W, H);
        char path[PATH_MAX + 96];
        if (o.time >= 0)
            snprintf(path, sizeof path, "%s/frame.png", dir);
        else
            snprintf(path, sizeof path, "%s/frame_%05d.png", movie ? tmpdir : dir, k);
        if ((st = bac_png_write_rgba(path, W, H, img, &err))) {
            status = bac_cli_error(cmd, BAC_EINPUT, err.msg);
            goto cleanup;
        }
        progress(k + 1, total, t0);
    }
    if (movie) {
        char tmp[PATH_MAX + 96];
        snprintf(tmp, sizeof tmp, "%s/movie.mp4", tmpdir);
        int rc = run_ffmpeg(tmpdir, tmp);
        if (rc != 0) {
            snprintf(msg, sizeof msg, "ffmpeg failed (status %d) making '%s'", rc, out);
            status = bac_cli_error(cmd, BAC_EIO, msg);
            goto cleanup;
        }
        if (rename(tmp, out) != 0) {
            snprintf(msg, sizeof msg, "output: cannot write '%s': %s", out, strerror(errno));
            status = bac_cli_error(cmd, BAC_EINPUT, msg);
            goto cleanup;
        }
        printf("wrote %s (%d frames, %dx%d, %.1f s drawing)\n", out, total, W, H, t_draw);
    } else {
        printf("wrote %d frame%s to %s/ (%dx%d, %.3f s a frame)\n", total, total > 1 ? "s" : "",
               dir, W, H, t_draw / total);
    }
cleanup:
    free(img);
    for (int p = 0; p < npan; p++)
        bac_picture_free(pns[p]);
    if (tmpdir[0]) {
        /* remove the frames and the temporary folder */
        for (int k = 0;; k++) {
            char path[PATH_MAX + 96];
            snprintf(path, sizeof path, "%s/frame_%05d.png", tmpdir, k);
            if (unlink(path) != 0)
                break;
        }
        char tmp[PATH_MAX + 96];
        snprintf(tmp, sizeof tmp, "%s/movie.mp4", tmpdir);
        unlink(tmp);
        rmdir(tmpdir);
    }
    return status;
}

int bac_cmd_render(int argc, char **argv) { return render_main(argc, argv, 0); }

int bac_cmd_movie(int argc, char **argv) { return render_main(argc, argv, 1); }
