/*
 * cmd_render.c: `bacillaria render` and `bacillaria movie`, frames of the
 * colony swimming (docs/model.md sections 7 and 8.5).
 *
 *   bacillaria render [scene flags] [--frames K] [--periods P] [--size WxH]
 *                     [--view colony|flow] [--color-max V] [--time t] [--out DIR]
 *   bacillaria movie  [scene flags] [--frames K] [--periods P] [--size WxH]
 *                     [--view colony|flow] [--color-max V] [--fps F]
 *                     [--grid PARAM=a,b,...] --out FILE.mp4
 *
 * One period is computed first (bac_period_compute); each frame at time t
 * then costs one solve (bac_instant_at): blobs and forces in the lab frame,
 * the fluid velocity on a grid in the mid-plane (bac_field_compute, OpenMP),
 * evenly spaced streamlines of it (bac_streamlines_compute), the
 * centre-of-mass trajectory so far, an arrow for the colony velocity
 * (green) and one for its rotation (orange, at the leading rod end, across
 * the colony, length proportional to |Omega|). The view follows the centre
 * of mass with a fixed extent that holds every rod, whole, in every frame
 * (over all --periods: a turning colony sweeps a disc), clear of the colour
 * bar, so the fluid moves past (the anchored colony, --wall: a fixed side
 * view of what its rods sweep, --view colony, or of the flow round it,
 * --view flow); --grid panels share the largest one's
 * zoom and one speed scale (the largest panel's period scale, or
 * --color-max), each labelled "(a) N_lambda = 0", ... with its value of
 * the gridded scene parameter (any numeric one of the scene table, set
 * with bac_scene_set: its ranges and errors). Drawing is OpenGL
 * 3.3 core through OSMesa (src/render), frames are PNG, a movie is H.264
 * yuv420p by ffmpeg (plays in a browser). K is frames per period.
 *
 * Bad input (size 0 or above 8192, frames out of range, an output folder
 * that cannot be written, ffmpeg missing for a movie) is refused before any
 * work with exit status 2; nothing already written is overwritten except
 * the frames and movie asked for, each replaced atomically.
 */
#include <errno.h>
#include <stddef.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli/evolve_draw.h" /* bac_cli_on_path */
#include "cmd/cmd.h"
#include "model/body.h"
#include "core/bac_clock.h"
#include "io/output.h"
#include "io/mp4_check.h"
#include "io/png.h"
#include "io/units.h"
#include "io/vtk.h"
#include "period/period.h"
#include "render/load.h"

/* The renderer module's functions (render/module.h), loaded by render_main
 * once the flags are checked: a command refused for its flags loads nothing. */
static const bac_render_api *gl;

#define MAX_SIZE 8192
#define MAX_GRID 8

typedef struct {
    int width, height;
} frame_size;

/* --grid PARAM=a,b,...: the scene parameter and its values as given (each
 * applied with bac_scene_set, so ranges and errors are the table's). */
typedef struct {
    int n;
    const bac_param *param;
    char value[MAX_GRID][32];
} grid_list;

/* What render's and movie's own flags set. */
typedef struct {
    int frames, periods;
    frame_size size;
    double time; /* < 0: not given */
    const char *out;
    grid_list grid;
    int chrono;
    int mean_flow; /* --mean-flow: the period-averaged flow */
    int vtk;       /* --vtk: VTK XML files for ParaView instead of pictures */
    int color_by; /* --color-by: 0 none, 1 force */
    int view;     /* --view: 0 colony, 1 flow (bac_picture_view) */
    double color_max; /* --color-max: the speed scale's top, L_c/T; 0 the period's */
    int fps;          /* movie --fps */
    bac_units units;  /* --units: the scale bar in micrometres; all zero when not given */
    int color_log;    /* --color-scale: 0 linear, 1 log */
    frame_size vtk_grid; /* --vtk-grid NXxNZ: the VTK files' nodes; 0 the frame's */
} render_opts;

/* Place panel pixels side by side into one RGBA image. */
static void composite(bac_picture **pns, int n, unsigned char *img, int W, int H)
{
    int pw = W / n;
    for (int p = 0; p < n; p++) {
        const unsigned char *src = gl->picture_pixels(pns[p]);
        for (int y = 0; y < H; y++)
            memcpy(img + ((size_t)y * W + (size_t)p * pw) * 4, src + (size_t)y * pw * 4,
                   (size_t)pw * 4);
    }
}

/* "AxB" with lo <= A, B <= hi into *fs; 0 if s is not that. */
static int parse_pair(const char *s, long lo, long hi, frame_size *fs)
{
    char *end;
    long a = strtol(s, &end, 10), b = 0;
    int ok = end != s && (*end == 'x' || *end == 'X');
    if (ok) {
        const char *p = end + 1;
        b = strtol(p, &end, 10);
        ok = end != p && !*end && a >= lo && b >= lo && a <= hi && b <= hi;
    }
    if (ok) {
        fs->width = (int)a;
        fs->height = (int)b;
    }
    return ok;
}

/* --size WxH, 16 <= W, H <= MAX_SIZE. */
static bac_status parse_size(const char *s, void *field, bac_err *err)
{
    if (!parse_pair(s, 16, MAX_SIZE, field))
        return bac_fail(err, BAC_EINPUT, "--size must be WxH with 16 <= W, H <= %d, got '%s'",
                        MAX_SIZE, s);
    return BAC_OK;
}

/* --vtk-grid NXxNZ: the VTK files' node grid, 2 <= NX, NZ <= MAX_VTK_GRID. */
#define MAX_VTK_GRID 4096
static bac_status parse_vtk_grid(const char *s, void *field, bac_err *err)
{
    if (!parse_pair(s, 2, MAX_VTK_GRID, field))
        return bac_fail(err, BAC_EINPUT, "--vtk-grid must be NXxNZ nodes with 2 <= NX, NZ <= %d, "
                        "got '%s'", MAX_VTK_GRID, s);
    return BAC_OK;
}


/* --grid PARAM=a,b,...: PARAM a numeric scene parameter (by its flag's
 * name, '_' for '-', or N_lambda), 1 to MAX_GRID values, each checked
 * against the table on a default scene. */
static bac_status parse_grid(const char *s, void *field, bac_err *err)
{
    grid_list *g = field;
    const char *eq = strchr(s, '=');
    char name[48];
    if (!eq || eq == s || (size_t)(eq - s) >= sizeof name)
        return bac_fail(err, BAC_EINPUT, "--grid must be PARAM=a,b,... (e.g. nlambda=0,0.2 or "
                                         "nrods=10,20), got '%s'", s);
    snprintf(name, sizeof name, "%.*s", (int)(eq - s), s);
    const bac_param *p = strcmp(name, "N_lambda") ? bac_param_find(name)
                                                  : bac_param_find("nlambda");
    if (!p)
        return bac_fail(err, BAC_EINPUT, "--grid: no scene parameter '%s' (see run --help)",
                        name);
    if ((p->type != BAC_PARAM_INT && p->type != BAC_PARAM_DOUBLE) || p->choices)
        return bac_fail(err, BAC_EINPUT, "--grid: '%s' is not a numeric scene parameter", name);
    g->param = p;
    g->n = 0;
    for (const char *v = eq + 1;;) {
        size_t l = strcspn(v, ",");
        if (l == 0)
            return bac_fail(err, BAC_EINPUT, "--grid %s: an empty value in '%s'", p->name, s);
        if (g->n >= MAX_GRID)
            return bac_fail(err, BAC_EINPUT, "--grid %s: at most %d values, got more in '%s'",
                            p->name, MAX_GRID, s);
        if (l >= sizeof g->value[0])
            return bac_fail(err, BAC_EINPUT, "--grid %s: value too long: '%.40s'", p->name, v);
        snprintf(g->value[g->n], sizeof g->value[0], "%.*s", (int)l, v);
        bac_scene sc;
        bac_scene_defaults(&sc);
        bac_err e;
        if (bac_scene_set(&sc, p, g->value[g->n], &e))
            return bac_fail(err, BAC_EINPUT, "--grid '%.80s': %s", s, e.msg);
        g->n++;
        v += l;
        if (!*v)
            break;
        v++;
    }
    return BAC_OK;
}

/* A panel's label: "(a) N_lambda = 0", the parameter by its symbol. */
static void grid_label(const grid_list *g, int i, char *buf, size_t cap)
{
    static const char *const sym[][2] = {
        {"nlambda", "N_lambda"}, {"nrods", "N"}, {"aspect", "L_r/h"}, {"amplitude", "alpha"}};
    const char *name = g->param->name;
    for (size_t k = 0; k < sizeof sym / sizeof sym[0]; k++)
        if (!strcmp(name, sym[k][0]))
            name = sym[k][1];
    snprintf(buf, cap, "(%c) %s = %s", 'a' + i, name, g->value[i]);
}

#define S(f) offsetof(render_opts, f)
/* The rows render and movie share. */
#define GRID_ROW                                                                               \
    {.name = "grid", .metavar = "PARAM=a,b,...", .type = BAC_PARAM_CUSTOM, .offset = S(grid),    \
     .parse = parse_grid,                                                                      \
     .help = "1 to 8 values of a numeric scene parameter side by side, like the\n"             \
             "paper's panels: nlambda=0,0.2,0.6,1, nrods=10,20,40, aspect=..."}
#define FRAME_ROWS                                                                             \
    {.name = "frames", .metavar = "K", .type = BAC_PARAM_INT, .offset = S(frames), .min = 1,     \
     .max = 10000, .def_text = "48", .group = "frames", .help = "frames per period"},               \
        {.name = "periods", .metavar = "P", .type = BAC_PARAM_INT, .offset = S(periods),         \
         .min = 1, .max = 1000, .def_text = "1", .help = "periods"},                                \
        {.name = "size", .metavar = "WxH", .type = BAC_PARAM_CUSTOM, .offset = S(size),         \
         .parse = parse_size, .def_text = "1280x720", .help = "frame size in pixels"},              \
        {.name = "color-by", .type = BAC_PARAM_INT, .offset = S(color_by),                    \
         .choices = "none|force", .def_text = "none",                                               \
         .help = "force: each rod coloured by the sliding force between it and the\n"          \
                 "next (blue -S_max .. red +S_max of the period)"},                             \
        {.name = "view", .type = BAC_PARAM_INT, .offset = S(view), .choices = "colony|flow", \
         .def_text = "colony",                                                                      \
         .help = "with --wall: colony frames what the rods sweep over the period,\n"           \
                 "as large as the frame holds; flow adds a fifth of that of fluid\n"          \
                 "on each side and above"},                                                    \
        {.name = "color-max", .metavar = "V", .type = BAC_PARAM_DOUBLE, .offset = S(color_max),  \
         .min = 0, .min_open = 1, .max = 1e12, .why = "(L_c/T)",                               \
         .help = "the speed colour scale's top, L_c/T, for every frame (default: the\n"       \
                 "period's, 0.6 x the largest peak of 16 instants)"},                          \
        {.name = "vtk", .type = BAC_PARAM_FLAG, .offset = S(vtk),                                \
         .help = "instead of pictures, each frame's flow (.vts), rods, blobs and\n"            \
                 "streamlines (.vtp) for ParaView, and their series\n"                         \
                 "frames.pvd, into the folder --out (movie too); with\n"                       \
                 "--mean-flow the period-averaged flow, mean_flow.vts"},                         \
        {.name = "vtk-grid", .metavar = "NXxNZ", .type = BAC_PARAM_CUSTOM, .offset = S(vtk_grid), \
         .parse = parse_vtk_grid,                                                              \
         .help = "with --vtk: the flow on NX x NZ nodes over the frame's view\n"               \
                 "(default: one node per 6 pixels of --size)"},                                 \
        {.name = "color-scale", .type = BAC_PARAM_INT, .offset = S(color_log),                \
         .choices = "linear|log", .def_text = "linear",                                             \
         .help = "log: the speed on four decades, the colour bar's ticks the\n"               \
                 "decades, its top the first at or above the peak (or --color-max)"},           \
        {BAC_ROW_UNITS, .offset = S(units),                                                   \
         .help = "the scale bar in micrometres, L_c = N h (as for run --units)"},              \
        GRID_ROW

static const bac_param render_table[] = {
    FRAME_ROWS,
    {.name = "time", .metavar = "t", .type = BAC_PARAM_DOUBLE, .offset = S(time), .min = 0,
     .max = 1e6, .why = "(in T)", .help = "render the one instant t (in T) to DIR/frame.png"},
    {.name = "chronophotograph", .type = BAC_PARAM_FLAG, .offset = S(chrono),
     .help = "12 snapshots along the path, one a period, at 8 phases\n"
             "and the 4 symmetric instants (marked), coloured by the\n"
             "phase t/T and labelled with it, spaced apart by a frame\n"
             "moving left where they would cross, to\n"
             "DIR/chronophotograph.png"},
    {.name = "mean-flow", .type = BAC_PARAM_FLAG, .offset = S(mean_flow),
     .help = "with --wall: the flow averaged over the period (the\n"
             "steady streaming), one solve a sample, to\nDIR/mean_flow.png; "
             "where the rods pass is masked (grey)"},
    {.name = "out", .metavar = "DIR", .type = BAC_PARAM_STR, .offset = S(out), .def_text = "frames",
     .help = "where frame_00000.png, ... go"},
    {.name = "help", .type = BAC_PARAM_HELP},
    {0}};

static const bac_param movie_table[] = {
    FRAME_ROWS,
    {.name = "fps", .metavar = "F", .type = BAC_PARAM_INT, .offset = S(fps), .min = 1, .max = 120,
     .def_text = "30", .help = "frames a second of the movie"},
    {.name = "out", .metavar = "FILE.mp4", .type = BAC_PARAM_STR, .offset = S(out),
     .help = "the movie; required"},
    {.name = "help", .type = BAC_PARAM_HELP},
    {0}};
#undef S

#define PICTURE_TEXT                                                                           \
    "Frames of the colony in the lab frame: the fluid speed in the mid-plane as\n"             \
    "colour (viridis, with a colour bar), evenly spaced streamlines (white, an\n"              \
    "arrowhead each), the centre-of-mass trajectory (red), arrows for the colony\n"           \
    "velocity (green) and rotation (orange). With --wall, the anchored colony in\n"           \
    "side view: the wall at the bottom, the flow above it.\n"

static const bac_cli_cmd render_cmd = {
    .name = "render",
    .usage = "usage: bacillaria render [scene flags as for run] [--frames K] [--periods P]\n"
             "       [--size WxH] [--view colony|flow] [--color-max V] [--color-scale linear|log]\n"
             "       [--units U] [--grid PARAM=a,b,...] [--vtk [--vtk-grid NXxNZ]]\n"
             "       [--time t | --chronophotograph | --mean-flow] [--out DIR]\n\n"
             PICTURE_TEXT,
    .scene = BAC_CLI_SCENE_UNLISTED,
    .opts = render_table};

static const bac_cli_cmd movie_cmd = {
    .name = "movie",
    .usage = "usage: bacillaria movie [scene flags as for run] [--frames K] [--periods P]\n"
             "       [--size WxH] [--view colony|flow] [--color-max V] [--color-scale linear|log]\n"
             "       [--units U] [--fps F] [--grid PARAM=a,b,...] --out FILE.mp4\n\n" PICTURE_TEXT
             "A movie is H.264, yuv420p, --fps frames a second (ffmpeg).\n",
    .scene = BAC_CLI_SCENE_UNLISTED,
    .opts = movie_table};

static int have_ffmpeg(void) { return bac_cli_on_path("ffmpeg"); }

/* The child running now (ffmpeg, ffprobe), for the signal handler. */
static volatile pid_t child_pid;

/* ffprobe's count of the video frames of path and their size: 0, or -1 if
 * it could not be run or said nothing usable. */
static int probe_frames(const char *path, long *frames, long *w, long *h)
{
    int fd[2];
    if (pipe(fd) != 0)
        return -1;
    pid_t pid = fork();
    if (pid < 0) {
        close(fd[0]);
        close(fd[1]);
        return -1;
    }
    if (pid == 0) {
        dup2(fd[1], 1);
        close(fd[0]);
        close(fd[1]);
        execlp("ffprobe", "ffprobe", "-v", "error", "-select_streams", "v:0", "-count_packets",
               "-show_entries", "stream=width,height,nb_read_packets", "-of",
               "default=noprint_wrappers=1", path, (char *)NULL);
        _exit(127);
    }
    child_pid = pid;
    close(fd[1]);
    char buf[512];
    size_t n = 0;
    ssize_t r;
    while (n + 1 < sizeof buf && (r = read(fd[0], buf + n, sizeof buf - 1 - n)) > 0)
        n += (size_t)r;
    buf[n] = '\0';
    close(fd[0]);
    int status;
    waitpid(pid, &status, 0);
    child_pid = 0;
    *frames = *w = *h = -1;
    for (char *line = strtok(buf, "\n"); line; line = strtok(NULL, "\n")) {
        sscanf(line, "width=%ld", w);
        sscanf(line, "height=%ld", h);
        sscanf(line, "nb_read_packets=%ld", frames);
    }
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 && *frames >= 0 ? 0 : -1;
}

static int run_ffmpeg(const char *dir, const char *out_tmp, int fps)
{
    char pattern[PATH_MAX + 128], rate[16];
    snprintf(pattern, sizeof pattern, "%s/frame_%%05d.png", dir);
    snprintf(rate, sizeof rate, "%d", fps);
    pid_t pid = fork();
    if (pid < 0)
        return -1;
    if (pid == 0) {
        execlp("ffmpeg", "ffmpeg", "-y", "-loglevel", "error", "-framerate", rate, "-i",
               pattern, "-c:v", "libx264", "-pix_fmt", "yuv420p", "-movflags", "+faststart",
               "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-f", "mp4", out_tmp, (char *)NULL);
        _exit(127);
    }
    child_pid = pid;
    int status;
    pid_t w;
    while ((w = waitpid(pid, &status, 0)) < 0 && errno == EINTR)
        ;
    child_pid = 0;
    if (w < 0)
        return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* A movie's temporary frames are removed on every signal that ends the
 * program (SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE): the handler stops a
 * running ffmpeg, unlinks the frames and the partial movie, removes the
 * folder and dies of the signal. Only async-signal-safe calls; the paths
 * are built by hand from a prefix made before. */
static char sig_prefix[PATH_MAX + 96]; /* "TMPDIR/frame_" */
static char sig_movie[PATH_MAX + 96];  /* "TMPDIR/movie.mp4" */
static char sig_dir[PATH_MAX + 64];
static volatile int sig_frames;        /* frames that may exist */

static void movie_signal(int sig)
{
    pid_t c = child_pid;
    if (c > 0) {
        kill(c, SIGTERM);
        waitpid(c, NULL, 0);
    }
    char path[sizeof sig_prefix + 16];
    size_t pl = strlen(sig_prefix);
    memcpy(path, sig_prefix, pl);
    for (int k = 0; k <= sig_frames; k++) {
        char d[8];
        int v = k;
        for (int i = 4; i >= 0; i--) {
            d[i] = (char)('0' + v % 10);
            v /= 10;
        }
        memcpy(path + pl, d, 5);
        memcpy(path + pl + 5, ".png", 5);
        unlink(path);
    }
    unlink(sig_movie);
    rmdir(sig_dir);
    signal(sig, SIG_DFL);
    raise(sig);
}

static void movie_cleanup_on_signals(const char *tmpdir, int frames)
{
    snprintf(sig_prefix, sizeof sig_prefix, "%s/frame_", tmpdir);
    snprintf(sig_movie, sizeof sig_movie, "%s/movie.mp4", tmpdir);
    snprintf(sig_dir, sizeof sig_dir, "%s", tmpdir);
    sig_frames = frames;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = movie_signal;
    sigemptyset(&sa.sa_mask);
    const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE};
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
        sigaddset(&sa.sa_mask, sigs[i]);
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
        sigaction(sigs[i], &sa, NULL);
}

/* One render or movie: its options, the pictures and where they go. */
typedef struct {
    const char *cmd;
    int movie;
    render_opts o;
    bac_scene scene;
    const char *out;            /* the folder (render) or the movie file */
    char dir[PATH_MAX];         /* where the files go */
    char tmpdir[PATH_MAX + 64]; /* movie: the frames, removed at the end */
    int npan, W, H;
    bac_picture *pns[MAX_GRID];
    unsigned char *img;
} render_job;

/* Output checks before any work: 0 or the exit status. */
static int prepare_output(render_job *j)
{
    bac_err err;
    if (!j->movie || j->o.vtk) { /* a folder: render's, or a VTK series */
        if (!j->out)
            return bac_cli_error(j->cmd, BAC_EINPUT, "--out DIR is required");
        snprintf(j->dir, sizeof j->dir, "%s", j->out);
        /* a VTK series is a result replaced whole (write_vtk): a folder
         * made for it is marked as bacillaria's */
        bac_status st = j->o.vtk ? bac_out_result_prepare(j->dir, &err)
                                 : bac_out_prepare_dir(j->dir, &err);
        return st ? bac_cli_error(j->cmd, BAC_EINPUT, err.msg) : BAC_EXIT_OK;
    }
    if (!j->out)
        return bac_cli_error(j->cmd, BAC_EINPUT, "--out FILE.mp4 is required");
    size_t ol = strlen(j->out);
    struct stat sb;
    if (ol == 0 || j->out[ol - 1] == '/' || (stat(j->out, &sb) == 0 && S_ISDIR(sb.st_mode))) {
        char msg[PATH_MAX + 96];
        snprintf(msg, sizeof msg, "--out '%s' is a folder: give the movie's file, FILE.mp4",
                 j->out);
        return bac_cli_error(j->cmd, BAC_EINPUT, msg);
    }
    if (ol < 4 || strcmp(j->out + ol - 4, ".mp4") != 0) {
        char msg[PATH_MAX + 96];
        snprintf(msg, sizeof msg, "--out '%s': a movie is H.264 in MP4, name it FILE.mp4",
                 j->out);
        return bac_cli_error(j->cmd, BAC_EINPUT, msg);
    }
    if (!have_ffmpeg())
        return bac_cli_error(j->cmd, BAC_EINPUT,
                             "ffmpeg not found on PATH (Debian package ffmpeg)");
    bac_cli_split_path(j->out, j->dir, sizeof j->dir);
    if (bac_out_check_dir(j->dir, &err)) /* a file's folder must be there */
        return bac_cli_error(j->cmd, BAC_EINPUT, err.msg);
    snprintf(j->tmpdir, sizeof j->tmpdir, "%s/.bacillaria-frames-XXXXXX", j->dir);
    if (!mkdtemp(j->tmpdir)) {
        char msg[PATH_MAX + 128];
        snprintf(msg, sizeof msg, "output: cannot write to '%s': %s", j->dir, strerror(errno));
        j->tmpdir[0] = '\0';
        return bac_cli_error(j->cmd, BAC_EINPUT, msg);
    }
    movie_cleanup_on_signals(j->tmpdir, j->o.frames * j->o.periods);
    return BAC_EXIT_OK;
}

/* A picture per panel and the frame they are put into: 0 or the exit status. */
static int make_pictures(render_job *j)
{
    char shaders[PATH_MAX], cmap[PATH_MAX];
    bac_err err;
    if (!bac_cli_find_data("shaders", shaders, sizeof shaders) ||
        !bac_cli_find_data("assets/colormap_viridis.csv", cmap, sizeof cmap))
        return bac_cli_error(j->cmd, BAC_EINPUT,
                             "cannot find shaders/ and assets/colormap_viridis.csv (set "
                             "BAC_DATA to the project folder)");
    /* the periods (one a panel, each computed first): said when long */
    int said = bac_cli_announce_periods(j->cmd, &j->scene, NULL, j->npan, 0);
    if (said)
        return said;
    int pw = j->o.size.width / j->npan;
    for (int p = 0; p < j->npan; p++) {
        bac_scene sp = j->scene;
        char label[96] = "";
        bac_status st;
        if (j->o.grid.n) {
            /* the value was checked alone; the scene with it checked whole */
            if ((st = bac_scene_set(&sp, j->o.grid.param, j->o.grid.value[p], &err)) ||
                (st = bac_scene_layout(&sp, NULL, &err)))
                return bac_cli_error(j->cmd, st, err.msg);
            grid_label(&j->o.grid, p, label, sizeof label);
        }
        if (!(j->pns[p] = gl->picture_new(&sp, pw, j->o.size.height, shaders, cmap, &err)))
            return bac_cli_error(j->cmd, BAC_EIO, err.msg);
        gl->picture_set_color_by_force(j->pns[p], j->o.color_by);
        gl->picture_set_view(j->pns[p], j->o.view ? BAC_PICTURE_VIEW_FLOW
                                                  : BAC_PICTURE_VIEW_COLONY);
        gl->picture_set_label(j->pns[p], label);
        gl->picture_set_color_log(j->pns[p], j->o.color_log);
        gl->picture_set_vtk_grid(j->pns[p], j->o.vtk_grid.width, j->o.vtk_grid.height);
        if (j->o.units.mu > 0) { /* L_c = N h of the panel's scene */
            double n_h = gl->picture_period(j->pns[p])->length;
            gl->picture_set_units(j->pns[p], bac_units_scale(&j->o.units, n_h).length);
        }
    }
    /* every rod in view over the frames drawn, every panel at one scale */
    double span = j->o.time >= 0 ? j->o.time : (double)j->o.periods, hw = 0.0;
    for (int p = 0; p < j->npan; p++) {
        bac_status st = gl->picture_fit(j->pns[p], span, &err);
        if (st)
            return bac_cli_error(j->cmd, st, err.msg);
        hw = fmax(hw, gl->picture_half_width(j->pns[p]));
    }
    for (int p = 0; p < j->npan; p++)
        gl->picture_set_half_width(j->pns[p], hw);
    /* one speed scale for every frame and panel: --color-max, or the
     * largest of the panels' period scales (at the shared zoom) */
    double vmax = j->o.color_max;
    for (int p = 0; !(j->o.color_max > 0) && !j->o.chrono && !j->o.mean_flow && p < j->npan;
         p++) {
        double v;
        bac_status st = gl->picture_color_range(j->pns[p], &v, &err);
        if (st)
            return bac_cli_error(j->cmd, st, err.msg);
        vmax = fmax(vmax, v);
    }
    if (j->o.color_log && !(j->o.color_max > 0))
        vmax /= 0.6; /* a top given to the log scale is its peak (bac_picture_set_color_log) */
    for (int p = 0; p < j->npan && vmax > 0; p++)
        if (j->o.color_max > 0 || j->npan > 1)
            gl->picture_set_color_max(j->pns[p], vmax);
    j->W = pw * j->npan;
    j->H = j->o.size.height;
    j->img = malloc((size_t)j->W * j->H * 4);
    if (!j->img)
        return bac_cli_error(j->cmd, BAC_ENOMEM, "out of memory for the frame");
    return BAC_EXIT_OK;
}

/* --chronophotograph: 8 instants overlaid into DIR/chronophotograph.png. */
static int draw_chrono(render_job *j)
{
    bac_err err;
    bac_status st;
    if ((st = gl->picture_chrono(j->pns[0], 8, &err)))
        return bac_cli_error(j->cmd, st, err.msg);
    char path[PATH_MAX + 96];
    snprintf(path, sizeof path, "%s/chronophotograph.png", j->dir);
    if ((st = bac_png_write_rgba(path, j->W, j->H, gl->picture_pixels(j->pns[0]), &err)))
        return bac_cli_error(j->cmd, BAC_EINPUT, err.msg);
    double tm[2], tc[2];
    gl->picture_symmetric_instants(&j->scene, tm, tc);
    printf("wrote %s: 8 phases of the period and the 4 symmetric ones, a snapshot a "
           "period along the path; mirror-symmetric at t = %.4f, %.4f T (red "
           "axes), centrally symmetric at t = %.4f, %.4f T (black crosses)\n",
           path, tm[0], tm[1], tc[0], tc[1]);
    return BAC_EXIT_OK;
}

/* --mean-flow: the period-averaged flow into DIR/mean_flow.png. */
static int draw_mean_flow(render_job *j)
{
    bac_err err;
    bac_status st;
    double t0 = bac_clock_seconds();
    /* one library call a panel, a solve and a field a sample: a bar by
     * the clock (cli.h), against the samples' measured cost */
    double expected = 0.0;
    for (int p = 0; p < j->npan; p++) {
        const bac_period *pp = gl->picture_period(j->pns[p]);
        const bac_renderer *r = gl->picture_renderer(j->pns[p]);
        expected += bac_cli_mean_flow_seconds(pp->samples, pp->blobs, gl->render_width(r),
                                              gl->render_height(r), 1);
    }
    bac_cli_busy *bar = bac_cli_busy_start("the mean flow", expected);
    st = BAC_OK;
    for (int p = 0; p < j->npan && !st; p++)
        st = gl->picture_mean_flow(j->pns[p], &err);
    bac_cli_busy_stop(bar);
    if (st)
        return bac_cli_error(j->cmd, st, err.msg);
    composite(j->pns, j->npan, j->img, j->W, j->H);
    char path[PATH_MAX + 96];
    snprintf(path, sizeof path, "%s/mean_flow.png", j->dir);
    if ((st = bac_png_write_rgba(path, j->W, j->H, j->img, &err)))
        return bac_cli_error(j->cmd, BAC_EINPUT, err.msg);
    printf("wrote %s: the flow averaged over %d samples of the period (%.1f s)\n", path,
           gl->picture_period(j->pns[0])->samples, bac_clock_seconds() - t0);
    return BAC_EXIT_OK;
}

/* The VTK results (bac_out_kind, src/io/output.h): a series, frames.pvd
 * (its seal) and frame_NNNNN.vts, frame_NNNNN_{rods,blobs,lines}.vtp or
 * (--time) frame.*; the mean flow's three files, mean_flow.vts its seal.
 * Only these names are replaced or removed in DIR: a shorter series
 * leaves no frame of a longer one. */
static const char *const frame_ext[4] = {".vts", "_rods.vtp", "_blobs.vtp", "_lines.vtp"};

static int series_owns(const char *name)
{
    if (!strcmp(name, "frames.pvd"))
        return 1;
    if (strncmp(name, "frame", 5))
        return 0;
    const char *s = name + 5;
    if (*s == '_' && s[1] >= '0' && s[1] <= '9')
        for (s++; *s >= '0' && *s <= '9'; s++)
            ;
    for (int i = 0; i < 4; i++)
        if (!strcmp(s, frame_ext[i]))
            return 1;
    return 0;
}

static int mean_flow_owns(const char *name)
{
    return !strcmp(name, "mean_flow.vts") || !strcmp(name, "mean_flow_rods.vtp") ||
           !strcmp(name, "mean_flow_lines.vtp");
}

static const bac_out_kind series_kind = {.seal = "frames.pvd", .owns = series_owns};
static const bac_out_kind mean_flow_kind = {.seal = "mean_flow.vts", .owns = mean_flow_owns};

/* --vtk --mean-flow: the period-averaged flow as DIR/mean_flow.vts, its
 * rods and streamlines, the three replacing the last three as a whole. */
static int write_mean_flow_vtk(render_job *j)
{
    bac_err err;
    bac_status st;
    double t0 = bac_clock_seconds();
    const bac_period *pp = gl->picture_period(j->pns[0]);
    bac_out_result *res;
    if ((st = bac_out_result_begin(j->dir, &mean_flow_kind, &res, &err)))
        return bac_cli_error(j->cmd, st, err.msg);
    bac_cli_busy *bar = bac_cli_busy_start(
        "the mean flow", bac_cli_mean_flow_seconds(pp->samples, pp->blobs, j->W, j->H, 1));
    st = gl->picture_mean_flow_vtk(j->pns[0], bac_out_result_dir(res), "mean_flow", &err);
    bac_cli_busy_stop(bar);
    if (st)
        bac_out_result_abort(res);
    else
        st = bac_out_result_commit(res, &err);
    if (st)
        return bac_cli_error(j->cmd, st, err.msg);
    printf("wrote %s/mean_flow.vts, mean_flow_rods.vtp and mean_flow_lines.vtp: the flow "
           "averaged over %d samples of the period (%.1f s)\n",
           j->dir, gl->picture_period(j->pns[0])->samples, bac_clock_seconds() - t0);
    return BAC_EXIT_OK;
}

/* Every frame (or the one at --time) as PNG; the drawing time in *t_draw. */
static int draw_frames(render_job *j, int total, double *t_draw)
{
    bac_err err;
    bac_status st;
    bac_cli_bar bar; /* frames cost alike */
    bac_cli_bar_begin(&bar, "frames", total, NULL);
    for (int k = 0; k < total; k++) {
        double t = j->o.time >= 0 ? j->o.time : (double)k / j->o.frames;
        double td = bac_clock_seconds();
        for (int p = 0; p < j->npan; p++)
            if ((st = gl->picture_draw(j->pns[p], t, NULL, &err))) {
                bac_cli_bar_end(&bar);
                return bac_cli_error(j->cmd, st, err.msg);
            }
        *t_draw += bac_clock_seconds() - td;
        composite(j->pns, j->npan, j->img, j->W, j->H);
        char path[PATH_MAX + 96];
        if (j->o.time >= 0)
            snprintf(path, sizeof path, "%s/frame.png", j->dir);
        else
            snprintf(path, sizeof path, "%s/frame_%05d.png", j->movie ? j->tmpdir : j->dir, k);
        /* a movie's frames go to its private folder by their names alone
         * (what the signal handler removes); render's frames atomically */
        st = j->movie ? bac_png_write_rgba_in_place(path, j->W, j->H, j->img, &err)
                      : bac_png_write_rgba(path, j->W, j->H, j->img, &err);
        if (st) {
            bac_cli_bar_end(&bar);
            return bac_cli_error(j->cmd, BAC_EINPUT, err.msg);
        }
        bac_cli_bar_step(&bar, k, -1.0);
    }
    bac_cli_bar_end(&bar);
    return BAC_EXIT_OK;
}

/* The frames in tmpdir into the movie, moved into place. */
static int make_movie(render_job *j)
{
    char tmp[PATH_MAX + 96], msg[2 * PATH_MAX + 128];
    snprintf(tmp, sizeof tmp, "%s/movie.mp4", j->tmpdir);
    int rc = run_ffmpeg(j->tmpdir, tmp, j->o.fps > 0 ? j->o.fps : 30);
    if (rc != 0) {
        snprintf(msg, sizeof msg, "ffmpeg failed (status %d) making '%s'; nothing replaced", rc,
                 j->out);
        return bac_cli_error(j->cmd, BAC_EIO, msg);
    }
    /* what ffmpeg wrote, checked before it replaces anything: a whole MP4
     * (it can exit 0 after a late write error), and with ffprobe the
     * frames counted */
    char why[256];
    if (!bac_mp4_whole(tmp, why, sizeof why)) {
        snprintf(msg, sizeof msg, "ffmpeg exited 0 but its movie is broken (%s); '%s' not "
                 "replaced", why, j->out);
        return bac_cli_error(j->cmd, BAC_EIO, msg);
    }
    long nf, fw, fh;
    int total = j->o.frames * j->o.periods;
    if (bac_cli_on_path("ffprobe") && probe_frames(tmp, &nf, &fw, &fh) == 0 &&
        (nf != total || fw != j->W + (j->W & 1) || fh != j->H + (j->H & 1))) {
        snprintf(msg, sizeof msg, "ffmpeg's movie has %ld frames of %ldx%ld, want %d of %dx%d; "
                 "'%s' not replaced", nf, fw, fh, total, j->W + (j->W & 1), j->H + (j->H & 1),
                 j->out);
        return bac_cli_error(j->cmd, BAC_EIO, msg);
    }
    if (rename(tmp, j->out) != 0) {
        snprintf(msg, sizeof msg, "output: cannot write '%s': %s", j->out, strerror(errno));
        return bac_cli_error(j->cmd, BAC_EINPUT, msg);
    }
    return BAC_EXIT_OK;
}

/* Free the pictures; remove the movie's frames and its temporary folder. */
static void job_free(render_job *j)
{
    free(j->img);
    for (int p = 0; p < j->npan; p++)
        gl->picture_free(j->pns[p]);
    if (!j->tmpdir[0])
        return;
    for (int k = 0;; k++) {
        char path[PATH_MAX + 96];
        snprintf(path, sizeof path, "%s/frame_%05d.png", j->tmpdir, k);
        if (unlink(path) != 0)
            break;
    }
    char tmp[PATH_MAX + 96];
    snprintf(tmp, sizeof tmp, "%s/movie.mp4", j->tmpdir);
    unlink(tmp);
    rmdir(j->tmpdir);
}

/* --vtk: each frame's files (bac_picture_vtk, each written whole by a
 * temporary and a rename) and the series index DIR/frames.pvd, all into a
 * private folder first, then in one step in place of the last series
 * (bac_out_result, src/io/output.h): a kill leaves the old series or the
 * new one, never a mix; 0 or the exit status. */
static int write_vtk(render_job *j, int total)
{
    bac_err err;
    bac_status st;
    double *times = malloc((size_t)total * sizeof *times);
    char (*names)[64] = malloc((size_t)total * 4 * sizeof *names);
    const char **files = malloc((size_t)total * 4 * sizeof *files);
    if (!times || !names || !files) {
        free(times);
        free(names);
        free(files);
        return bac_cli_error(j->cmd, BAC_ENOMEM, "out of memory for the VTK series");
    }
    bac_out_result *res = NULL;
    int status = BAC_EXIT_OK;
    if ((st = bac_out_result_begin(j->dir, &series_kind, &res, &err)))
        status = bac_cli_error(j->cmd, st, err.msg);
    double t0 = bac_clock_seconds();
    for (int k = 0; k < total && !status; k++) {
        double t = j->o.time >= 0 ? j->o.time : (double)k / j->o.frames;
        char stem[32];
        snprintf(stem, sizeof stem, j->o.time >= 0 ? "frame" : "frame_%05d", k);
        if ((st = gl->picture_vtk(j->pns[0], t, bac_out_result_dir(res), stem, &err))) {
            status = bac_cli_error(j->cmd, st, err.msg);
            break;
        }
        times[k] = t;
        for (int p = 0; p < 4; p++) {
            snprintf(names[4 * k + p], sizeof names[0], "%s%s", stem, frame_ext[p]);
            files[4 * k + p] = names[4 * k + p];
        }
        double el = bac_clock_seconds() - t0;
        char tail[64];
        snprintf(tail, sizeof tail, "%.1f s, %.0f s left", el, el * (total - k - 1) / (k + 1));
        bac_cli_progress(k + 1, total, "frames", tail);
    }
    char *pvd = NULL;
    size_t len = 0;
    if (!status && (st = bac_vtk_pvd_text(total, times, files, 4, &pvd, &len, &err)))
        status = bac_cli_error(j->cmd, st, err.msg);
    if (!status && (st = bac_out_result_write(res, "frames.pvd", pvd, len, &err)))
        status = bac_cli_error(j->cmd, st, err.msg);
    if (status)
        bac_out_result_abort(res);
    else if ((st = bac_out_result_commit(res, &err)))
        status = bac_cli_error(j->cmd, st, err.msg);
    if (!status)
        printf("wrote %d frame%s as VTK to %s/ (frames.pvd: open it in ParaView)\n", total,
               total > 1 ? "s" : "", j->dir);
    free(pvd);
    free(times);
    free(names);
    free(files);
    return status;
}

/* The frames, the chronophotograph or the movie of a prepared job. */
static int render_job_run(render_job *j)
{
    int status;
    if ((status = make_pictures(j)))
        return status;
    if (j->o.vtk && j->o.mean_flow)
        return write_mean_flow_vtk(j);
    if (j->o.vtk)
        return write_vtk(j, j->o.time >= 0 ? 1 : j->o.frames * j->o.periods);
    if (j->o.chrono)
        return draw_chrono(j);
    if (j->o.mean_flow)
        return draw_mean_flow(j);
    int total = j->o.time >= 0 ? 1 : j->o.frames * j->o.periods;
    double t_draw = 0.0;
    if ((status = draw_frames(j, total, &t_draw)) || (j->movie && (status = make_movie(j))))
        return status;
    if (j->movie)
        printf("wrote %s (%d frames, %dx%d, %.1f s drawing)\n", j->out, total, j->W, j->H,
               t_draw);
    else
        printf("wrote %d frame%s to %s/ (%dx%d, %.3f s a frame)\n", total, total > 1 ? "s" : "",
               j->dir, j->W, j->H, t_draw / total);
    return BAC_EXIT_OK;
}

static int render_scene(int argc, char **argv, int movie, bac_scene *scene)
{
    static render_job j; /* large (paths); one a process */
    memset(&j, 0, sizeof j);
    const char *cmd = movie ? "movie" : "render";
    j.o.time = -1.0;
    int status = bac_cli_parse(movie ? &movie_cmd : &render_cmd, argc, argv, &j.o, scene);
    if (status != BAC_CLI_GO)
        return status;
    bac_err err;
    bac_status st;
    if ((st = bac_scene_layout(scene, NULL, &err)) ||
        (st = bac_scene_require(scene, BAC_KIND_RODS, cmd, &err)))
        return bac_cli_error(cmd, st, err.msg);
    const char *clash = j.o.mean_flow && !scene->wall       ? "--mean-flow needs --wall (the "
                                                             "anchored colony does not move)"
                        : j.o.mean_flow && j.o.chrono     ? "--mean-flow or --chronophotograph, "
                                                            "not both"
                        : j.o.mean_flow && j.o.time >= 0 ? "--mean-flow or --time, not both"
                        : j.o.vtk && j.o.chrono
                            ? "--vtk writes the frames' data: not with --chronophotograph"
                        : j.o.vtk && j.o.grid.n ? "--vtk: one scene a series (not --grid)"
                        : j.o.vtk_grid.width && !j.o.vtk ? "--vtk-grid sets the VTK files' grid: "
                                                           "give --vtk"
                        : j.o.chrono && j.o.grid.n ? "--chronophotograph: one scene (not --grid)"
                        : j.o.chrono && j.o.color_log ? "--color-scale: the chronophotograph is "
                                                        "coloured by the phase, not the speed"
                        : j.o.chrono && j.o.time >= 0     ? "--chronophotograph or --time, not "
                                                            "both"
                        : j.o.chrono && scene->wall        ? "--chronophotograph: the anchored "
                                                            "colony does not move (use --time)"
                                                          : NULL;
    if (clash)
        return bac_cli_error(cmd, BAC_EINPUT, clash);
    if (!(gl = bac_render_load(&err)))
        return bac_cli_error(cmd, BAC_EINPUT, err.msg);
    j.cmd = cmd;
    j.movie = movie;
    j.scene = *scene; /* a borrow: the job ends before the scene */
    j.out = j.o.out;
    if ((status = prepare_output(&j)))
        return status;
    j.npan = j.o.grid.n ? j.o.grid.n : 1;
    if (j.o.size.width / j.npan < 16) {
        char msg[128];
        snprintf(msg, sizeof msg, "--size %dx%d is too narrow for %d panels", j.o.size.width,
                 j.o.size.height, j.npan);
        status = bac_cli_error(j.cmd, BAC_EINPUT, msg);
    } else {
        status = render_job_run(&j);
    }
    job_free(&j);
    return status;
}

/* The scene owns the sliding data the parse read (src/model/scene.h). */
static int render_main(int argc, char **argv, int movie)
{
    bac_scene scene;
    bac_scene_defaults(&scene);
    int status = render_scene(argc, argv, movie, &scene);
    bac_scene_clear(&scene);
    return status;
}

int bac_cmd_render(int argc, char **argv) { return render_main(argc, argv, 0); }

int bac_cmd_movie(int argc, char **argv) { return render_main(argc, argv, 1); }
