/*
 * cmd_bench.c: `bacillaria bench`, what a period costs and what it is worth.
 *
 * For each benchmark scene: blobs, unknowns, time per solved sample, time
 * per period (best of several runs), for both threading strategies where
 * the scene is small enough to try both, and the accuracy the time bought
 * (|U_swim(K) - U_swim(2K)| / |U_swim(2K)|, the sampling error estimate).
 * Then the GFLOP/s of one Cholesky factorisation (m^3/3 flops) of the
 * scene's mobility, next to the machine's DGEMM rate (2 n^3 flops, n =
 * 2000) measured here, with all threads. Then (also alone, --kernels) the
 * dense assembly of each mobility kernel per blob pair, the wall kernel
 * against RPY. Timings are wall clock.
 */
#include <cblas.h>
#include <jansson.h>
#include <limits.h>
#include <unistd.h>
#include <stddef.h>
#include <lapacke.h>
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd/cmd.h"
#include "evolve/evolve.h"
#include "core/bac_clock.h"
#include "core/mobility.h"
#include "core/solver.h"
#include "model/body.h"
#include "io/datapath.h"
#include "io/output.h"
#include "render/load.h"
#include "period/period.h"
#include "study/gait.h"

static double dgemm_rate(int n, int threads)
{
    double *a = malloc(3 * (size_t)n * n * sizeof *a);
    if (!a)
        return NAN;
    double *b = a + (size_t)n * n, *c = b + (size_t)n * n;
    for (size_t i = 0; i < (size_t)n * n; i++) {
        a[i] = 1.0 / (1.0 + (double)(i % 97));
        b[i] = 1.0 / (2.0 + (double)(i % 89));
    }
    bac_blas_set_threads(threads);
    bac_err err;
    if (bac_blas_enter(&err)) { /* no room for OpenBLAS's buffers: no rate */
        free(a);
        return NAN;
    }
    double best = 1e30;
    for (int r = 0; r < 3; r++) {
        double t0 = bac_clock_seconds();
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, n, n, n, 1.0, a, n, b, n, 0.0,
                    c, n);
        best = fmin(best, bac_clock_seconds() - t0);
    }
    bac_blas_leave();
    free(a);
    return 2.0 * n * (double)n * n / best * 1e-9;
}

/* GFLOP/s of dpotrf on the scene's planar mobility at t = 0.1 T. */
static double potrf_rate(const bac_scene *sc, int threads, double *seconds)
{
    bac_body col;
    bac_err err;
    if (bac_body_init(&col, sc, &err))
        return NAN;
    int n = bac_body_blobs(&col);
    size_t m = 2 * (size_t)n;
    double *pos = malloc(6 * (size_t)n * sizeof *pos), *A = malloc(m * m * sizeof *A);
    double rate = NAN;
    bac_blas_set_threads(threads);
    if (pos && A && bac_blas_enter(&err) == BAC_OK) {
        bac_body_shape(&col, 0.1, pos, pos + 3 * n);
        double best = 1e30;
        for (int r = 0; r < 3; r++) {
            const bac_mobility *rpy = bac_mobility_default();
            rpy->assemble_planar(rpy, (size_t)n, pos, col.layout.blob_radius, 1.0, A, m);
            double t0 = bac_clock_seconds();
            if (LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'L', (lapack_int)m, A, (lapack_int)m))
                break;
            best = fmin(best, bac_clock_seconds() - t0);
        }
        bac_blas_leave();
        *seconds = best;
        rate = (double)m * m * m / 3.0 / best * 1e-9;
    }
    free(pos);
    free(A);
    bac_body_free(&col);
    return rate;
}

typedef struct {
    const char *name;
    int nrods;
    double aspect;
    int nb;
    double a, s;
    int reps;
    int try_both;
} bench_scene;

static int bench_one(const bench_scene *b, int threads, double dgemm)
{
    bac_scene sc;
    bac_scene_defaults(&sc);
    sc.nrods = b->nrods;
    bac_rods_of(&sc)->aspect = b->aspect;
    sc.blobs_per_rod = b->nb;
    sc.blob_radius = b->a;
    sc.blob_spacing = b->s;
    bac_err err;
    printf("\n%s: --nrods %d --aspect %g", b->name, b->nrods, b->aspect);
    if (b->nb)
        printf(" --blobs-per-rod %d --blob-radius %g --blob-spacing %g", b->nb, b->a, b->s);
    printf(" (nlambda %g, samples auto)\n", sc.nlambda);
    /* Both strategies where a scene is cheap enough, else the automatic one. */
    bac_parallel pars[2] = {BAC_PAR_SAMPLES, BAC_PAR_BLAS};
    if (!b->try_both)
        pars[0] = BAC_PAR_AUTO;
    double Uref = NAN;
    int K = 0;
    for (int i = 0; i < (b->try_both ? 2 : 1); i++) {
        bac_period_opts o;
        bac_period_opts_default(&o);
        o.threads = threads;
        o.parallel = pars[i];
        double best = 1e30;
        bac_period p;
        for (int r = 0; r < b->reps; r++) {
            bac_status st = bac_period_compute(&sc, &o, &p, &err);
            if (st)
                return bac_cli_error("bench", st, err.msg);
            best = fmin(best, p.wall_seconds);
            Uref = p.U_swim;
            K = p.samples;
            if (r + 1 < b->reps)
                bac_period_free(&p);
        }
        printf("  %-42s blobs %5d  unknowns %5d  %8.3f ms/sample  %9.3f ms/period\n",
               bac_parallel_name(p.parallel), p.blobs, p.unknowns, 1e3 * best / p.solves,
               1e3 * best);
        bac_period_free(&p);
    }
    /* The accuracy of that time: the sampling error estimate. */
    bac_scene s2 = sc;
    s2.samples = 2 * K;
    bac_period p2;
    bac_status st = bac_period_compute(&s2, NULL, &p2, &err);
    if (st)
        return bac_cli_error("bench", st, err.msg);
    printf("  U_swim = %.10e L_c/T; |U_swim(K) - U_swim(2K)| / |U_swim(2K)| = %.2e (K = %d)\n",
           Uref, fabs(Uref - p2.U_swim) / fabs(p2.U_swim), K);
    bac_period_free(&p2);
    double secs = NAN, rate = potrf_rate(&sc, threads, &secs);
    printf("  factorisation (dpotrf, %d threads): %.3f ms, %.1f GFLOP/s = %.0f%% of DGEMM\n",
           threads, 1e3 * secs, rate, 100.0 * rate / dgemm);
    return 0;
}

/* A 1280x720 frame, stage by stage (src/render/picture.h). */
static int bench_render(void)
{
    char shaders[4096], cmap[4096];
    if (!bac_data_find("shaders", shaders, sizeof shaders) ||
        !bac_data_find("assets/colormap_viridis.csv", cmap, sizeof cmap))
        return bac_cli_error("bench", BAC_EINPUT, "cannot find shaders/ and assets/ (set BAC_DATA)");
    bac_err lerr;
    const bac_render_api *gl = bac_render_load(&lerr);
    if (!gl)
        return bac_cli_error("bench", BAC_EINPUT, lerr.msg);
    printf("1280x720 frames, mean of 8 (s): solve, field, streamlines, drawing, total\n");
    const int ns[2] = {16, 60};
    for (int i = 0; i < 2; i++) {
        bac_scene sc;
        bac_scene_defaults(&sc);
        sc.nrods = ns[i];
        bac_err err;
        bac_picture *pic = gl->picture_new(&sc, 1280, 720, shaders, cmap, &err);
        if (!pic)
            return bac_cli_error("bench", BAC_EIO, err.msg);
        bac_picture_times sum = {0, 0, 0, 0}, t;
        for (int k = 0; k < 8; k++) {
            bac_status st = gl->picture_draw(pic, 0.1 + k / 8.0, &t, &err);
            if (st) {
                gl->picture_free(pic);
                return bac_cli_error("bench", st, err.msg);
            }
            sum.solve += t.solve / 8;
            sum.field += t.field / 8;
            sum.streamlines += t.streamlines / 8;
            sum.draw += t.draw / 8;
        }
        printf("  --nrods %2d: %.4f  %.4f  %.4f  %.4f  = %.4f s a frame\n", ns[i], sum.solve,
               sum.field, sum.streamlines, sum.draw,
               sum.solve + sum.field + sum.streamlines + sum.draw);
        gl->picture_free(pic);
    }
    return BAC_EXIT_OK;
}

/* ns per blob pair of the dense assemblies (3D and planar) of RPY and of
 * the wall kernel, best of 7 taken in turns, for a stack of 40 rods of 50
 * blobs above the wall (radius 1, spacing 0.9, rod n at height 1 + 2n and shifted 3n in x,
 * as the anchored colony of docs/model.md section 10 stands): 2000 blobs,
 * n(n+1)/2 blocks. With all threads and with one. */
static int bench_kernels(void)
{
    enum { RODS = 40, PER_ROD = 50, NBLOB = RODS * PER_ROD };
    const size_t n = NBLOB, m = 3 * n;
    double *pos = malloc(3 * n * sizeof *pos), *A = malloc(m * m * sizeof *A);
    if (!pos || !A) {
        free(pos);
        free(A);
        return bac_cli_error("bench", BAC_ENOMEM, "no memory for the 6000 x 6000 matrix");
    }
    for (int r = 0; r < RODS; r++)
        for (int b = 0; b < PER_ROD; b++) {
            double *p = pos + 3 * (r * PER_ROD + b);
            p[0] = 3.0 * r + 0.9 * (b - 0.5 * (PER_ROD - 1));
            p[1] = 0.0;
            p[2] = 1.0 + 2.0 * r;
        }
    /* the model's kernel and the wall's (the first with a half space) */
    const bac_mobility *kinds[2] = {bac_mobility_default(),
                                    bac_mobility_with(BAC_MOB_HALF_SPACE, 0)};
    if (!kinds[1]) {
        free(pos);
        free(A);
        return bac_cli_error("bench", BAC_EINPUT, "no registered kernel has a wall");
    }
    const double pairs = 0.5 * (double)n * (double)(n + 1);
    int all = omp_get_max_threads();
    printf("\nkernels: dense assembly of %zu blobs (%d rods above the wall), ns per blob pair, "
           "best of 7\n",
           n, RODS);
    const int team[2] = {all, 1};
    for (int t = 0; t < (all > 1 ? 2 : 1); t++) {
        int threads = team[t];
        omp_set_num_threads(threads);
        for (int planar = 0; planar < 2; planar++) {
            double best[2] = {1e30, 1e30}, ns[2];
            for (int r = 0; r < 7; r++) /* interleaved: both see the same load */
                for (int k = 0; k < 2; k++) {
                    const bac_mobility *kk = kinds[k];
                    double t0 = bac_clock_seconds();
                    if (planar)
                        kk->assemble_planar(kk, n, pos, 1.0, 1.0, A, 2 * n);
                    else
                        kk->assemble(kk, n, pos, 1.0, 1.0, A, m);
                    best[k] = fmin(best[k], bac_clock_seconds() - t0);
                }
            for (int k = 0; k < 2; k++)
                ns[k] = 1e9 * best[k] / pairs;
            printf("  %-6s %d thread%s  rpy %6.2f  wall %6.2f  wall/rpy %.2f\n",
                   planar ? "planar" : "3D", threads, threads > 1 ? "s" : " ", ns[0], ns[1],
                   ns[1] / ns[0]);
        }
    }
    omp_set_num_threads(all);
    free(pos);
    free(A);
    return BAC_EXIT_OK;
}

/* What bench's flags set. */
typedef struct {
    int quick, stability, pareto, render, kernels, wall, gait, evolve;
    const char *out;
} bench_settings;

#define S(f) offsetof(bench_settings, f)
static const bac_param bench_opts[] = {
    {.name = "quick", .type = BAC_PARAM_FLAG, .offset = S(quick), .group = "flags",
     .help = "leave out the largest paper scene (with --pareto:\nfewer, cheaper points)"},
    {.name = "stability", .type = BAC_PARAM_FLAG, .offset = S(stability),
     .help = "where each method breaks (explicit Euler against the\n"
             "quadrature, the singular Stokeslet, conditioning\n"
             "against blob spacing, CG iterations with and without\n"
             "the preconditioner), as CSV and a figure in DIR"},
    {.name = "pareto", .type = BAC_PARAM_FLAG, .offset = S(pareto),
     .help = "relative error of U_swim and eta against a converged\n"
             "reference and wall time per period, for blob\n"
             "resolution, samples, CG tolerance, the rings model,\n"
             "the quality presets and RFT, for N = 16 and N = 50:\n"
             "DIR/pareto.csv and the chart DIR/pareto.png, .pdf"},
    {.name = "render", .type = BAC_PARAM_FLAG, .offset = S(render),
     .help = "time of a 1280x720 frame for N = 16 and N = 60, split\n"
             "into solve, flow field, streamlines and drawing (mean\n"
             "of 8 frames)"},
    {.name = "kernels", .type = BAC_PARAM_FLAG, .offset = S(kernels),
     .help = "ns per blob pair of the dense assembly, the wall\n"
             "kernel against RPY, 2000 blobs (also at the end of\n"
             "the default benchmark)"},
    {.name = "wall", .type = BAC_PARAM_FLAG, .offset = S(wall),
     .help = "ms a period of the anchored colony (--wall) and the\n"
             "accuracy its samples buy (also at the end of the\n"
             "default benchmark)"},
    {.name = "evolve", .type = BAC_PARAM_FLAG, .offset = S(evolve),
     .help = "the default colony lying flat 2 L_c above the wall,\n"
             "integrated 10 periods by ab4 at 96 steps a period (about\n"
             "1e-4 L_c a period): solves per second, their GFLOP/s\n"
             "against DGEMM's, and the time 100 periods would take"},
    {.name = "gait", .type = BAC_PARAM_FLAG, .offset = S(gait),
     .help = "the gait search of issue 15's target: 2 (N - 1) - 1\n"
             "parameters (family interfaces, one harmonic), N 16,\n"
             "standard quality, 3 starts of 1500 evaluations, in\n"
             "a new folder in DIR; its evaluations and time\n"
             "against the 15 minutes"},
    {.name = "out", .metavar = "DIR", .type = BAC_PARAM_STR, .offset = S(out),
     .def_text = "bench-out", .help = "where --stability, --pareto and --gait write (the\n"
                                "project's committed ones: --out screenshots)"},
    {.name = "help", .type = BAC_PARAM_HELP},
    {0}};
#undef S

static const bac_cli_cmd bench_cmd = {
    .name = "bench",
    .usage = "usage: bacillaria bench [--quick]\n"
             "       bacillaria bench --stability [--out DIR]\n"
             "       bacillaria bench --pareto [--quick] [--out DIR]\n"
             "       bacillaria bench --render\n"
             "       bacillaria bench --kernels\n"
             "       bacillaria bench --wall\n"
             "       bacillaria bench --evolve\n"
             "       bacillaria bench --gait [--out DIR]\n\n"
             "Times one period of the benchmark scenes (default scene, the 10-rod\n"
             "scene, and with no --quick the largest paper scene N = 60, L_r/h =\n"
             "20.85), both threading strategies where sensible, the sampling error\n"
             "bought, and the factorisation rate against the machine's DGEMM rate.\n",
    .scene = BAC_CLI_SCENE_NONE,
    .opts = bench_opts};

/* The main benchmark: the scenes, the crossover, dense against iterative. */
static int bench_solver(int quick);
static int bench_wall(void);
static int bench_gait(const char *out);
static int bench_evolve(void);

int bac_cmd_bench(int argc, char **argv)
{
    bench_settings bs = {.quick = 0};
    int status = bac_cli_parse(&bench_cmd, argc, argv, &bs, NULL);
    if (status != BAC_CLI_GO)
        return status;
    /* one study a run: two are a conflict, said, not one silently dropped */
    int modes = bs.stability + bs.render + bs.pareto + bs.kernels + bs.wall + bs.gait +
                bs.evolve;
    if (modes > 1)
        return bac_cli_error("bench", BAC_EINPUT,
                             "--stability, --render, --pareto, --kernels, --wall, --gait and "
                             "--evolve are one study each: give one");
    if (bs.quick && (bs.stability || bs.render || bs.kernels || bs.wall || bs.gait || bs.evolve))
        return bac_cli_error("bench", BAC_EINPUT,
                             "--quick is for the default benchmark and --pareto only");
    setvbuf(stdout, NULL, _IOLBF, 0); /* progress as it goes, also into a file */
    if (bs.stability)
        return bac_bench_stability(bs.out);
    if (bs.render)
        return bench_render();
    if (bs.pareto)
        return bac_bench_pareto(bs.out, bs.quick);
    if (bs.kernels)
        return bench_kernels();
    if (bs.wall)
        return bench_wall();
    if (bs.gait)
        return bench_gait(bs.out);
    if (bs.evolve)
        return bench_evolve();
    return bench_solver(bs.quick);
}

/* Issue 23's target: the default colony above the wall, 100 periods at
 * about 1e-4 L_c a period (ab4 at 96 steps: 9.2e-5 against rk4 at 96,
 * docs/performance.md) in under 60 s. Here 10 periods, timed; a solve's
 * flops counted as the Cholesky's m^3/3 (the assembly and the solves'
 * O(m^2) left out), against DGEMM at the same m. */
static int bench_evolve(void)
{
    bac_scene sc;
    bac_scene_defaults(&sc);
    bac_err err;
    bac_status st = bac_scene_layout(&sc, NULL, &err);
    if (st)
        return bac_cli_error("bench", st, err.msg);
    bac_evolve_body b = {.scene = sc,
                         .start = {{0, 0, 2.0}, {sqrt(0.5), -sqrt(0.5), 0, 0}}};
    bac_evolve_opts o;
    bac_evolve_opts_default(&o);
    o.above_wall = 1;
    o.method = BAC_INTEGRATOR_AB4;
    o.steps = 96;
    o.periods = 10;
    bac_evolve_result r;
    if ((st = bac_evolve_run(&b, 1, &o, &r, &err)))
        return bac_cli_error("bench", st, err.msg);
    int m = r.unknowns, threads = r.threads;
    double rate = (double)r.stats.rates / r.seconds;
    double gflops = rate * (double)m * m * m / 3.0 / 1e9, g = dgemm_rate(m, threads);
    printf("evolve: the default colony flat 2 L_c above the wall, ab4 at 96 steps a period\n");
    printf("  %g periods: %ld solves of %d unknowns in %.2f s, %.1f solves/s (%.2f ms each)\n",
           o.periods, r.stats.rates, m, r.seconds, rate, 1e3 / rate);
    printf("  the solves' Cholesky alone at %.1f GFLOP/s = %.0f%% of DGEMM (n = %d, %d "
           "threads: %.1f GFLOP/s)\n",
           gflops, 100.0 * gflops / g, m, threads, g);
    printf("  100 periods: about %.0f s (target 60 s); smallest gap to the wall %.3f h\n",
           r.seconds * 100.0 / o.periods, r.min_gap.gap);
    bac_evolve_result_free(&r);
    return BAC_EXIT_OK;
}

/* Issue 15's target: a search of 2 (N - 1) - 1 parameters at standard
 * quality under 15 minutes on this machine. The gait search of `gait`
 * (bac_cli_gait, its files and lines), in a folder of its own
 * (DIR/gait-XXXXXX), and what its gait.json says. */
static int bench_gait(const char *out)
{
    bac_err err;
    if (bac_out_prepare_dir(out, &err))
        return bac_cli_error("bench", BAC_EINPUT, err.msg);
    char dir[PATH_MAX];
    if (snprintf(dir, sizeof dir, "%s/gait-XXXXXX", out) >= (int)sizeof dir || !mkdtemp(dir))
        return bac_cli_error("bench", BAC_EINPUT, "output: cannot make a folder for the search");
    rmdir(dir); /* the search makes it, and wants it new */
    bac_cli_gait_settings gs = {.family = BAC_GAIT_INTERFACES, .harmonics = 1,
                                .objective = BAC_GAIT_ETA, .starts = 3, .maxeval = 1500,
                                .seed = 1, .out = dir};
    bac_scene scene;
    bac_scene_defaults(&scene);
    if (bac_scene_set(&scene, bac_param_find("quality"), "standard", &err) ||
        bac_scene_kind_defaults(&scene, &err))
        return bac_cli_error("bench", BAC_EINPUT, err.msg);
    /* the command that makes the same search, for the record */
    char *words[] = {"gait", "--family", "interfaces", "--harmonics", "1", "--quality",
                     "standard", "--starts", "3", "--maxeval", "1500", "--out", dir, NULL};
    char *line = bac_cli_join_args((int)(sizeof words / sizeof words[0]) - 1, words);
    printf("gait: %s\n", line ? line : "bacillaria gait");
    int status = bac_cli_gait("gait", &scene, &gs, line ? line : "bacillaria gait");
    free(line);
    if (status)
        return status;
    char path[PATH_MAX + 16];
    snprintf(path, sizeof path, "%s/gait.json", dir);
    json_error_t je;
    json_t *j = json_load_file(path, 0, &je);
    if (!j)
        return bac_cli_error("bench", BAC_EIO, "bench: the search wrote no gait.json");
    double sec = json_number_value(json_object_get(j, "seconds"));
    long ev = (long)json_integer_value(json_object_get(j, "evaluations"));
    size_t np = json_array_size(json_object_get(j, "parameters"));
    printf("\ngait search: %zu parameters, %ld evaluations (periods) in %.1f s, %.1f ms an "
           "evaluation; eta %.6g, %.4gx the best sine; target under 15 minutes: %s\n",
           np, ev, sec, 1e3 * sec / (double)(ev > 0 ? ev : 1),
           json_number_value(json_object_get(j, "best")),
           json_number_value(json_object_get(j, "gain")), sec < 900 ? "met" : "NOT met");
    json_decref(j);
    return BAC_EXIT_OK;
}

/* ms per solved sample of both threading strategies around the crossover. */
static int bench_crossover(int threads)
{
    printf("\ncrossover: ms per solved sample, 16 samples, best of 3\n");
    const int cs[][2] = {{30, 0}, {50, 0}, {30, 1}, {45, 1}, {60, 1}};
    for (size_t i = 0; i < sizeof cs / sizeof cs[0]; i++) {
        bac_scene sc;
        bac_scene_defaults(&sc);
        sc.nrods = cs[i][0];
        bac_rods_of(&sc)->aspect = cs[i][1] ? 20.85 : 8.7;
        sc.samples = 16;
        double best[2] = {1e30, 1e30};
        int unknowns = 0;
        for (int k = 0; k < 2; k++) {
            bac_period_opts o;
            bac_period_opts_default(&o);
            o.threads = threads;
            o.parallel = k ? BAC_PAR_BLAS : BAC_PAR_SAMPLES;
            for (int r = 0; r < 3; r++) {
                bac_period p;
                bac_err err;
                bac_status st = bac_period_compute(&sc, &o, &p, &err);
                if (st)
                    return bac_cli_error("bench", st, err.msg);
                best[k] = fmin(best[k], p.wall_seconds / p.solves);
                unknowns = p.unknowns;
                bac_period_free(&p);
            }
        }
        printf("  --nrods %2d --aspect %-5g  unknowns %5d  samples in parallel %8.1f  "
               "threaded BLAS %8.1f  (%s)\n",
               sc.nrods, bac_rods_of(&sc)->aspect, unknowns, 1e3 * best[0], 1e3 * best[1],
               best[0] <= best[1] ? "samples faster" : "BLAS faster");
    }
    return BAC_EXIT_OK;
}

/* Dense against iterative, same scenes, same answer to the tolerance. */
static int bench_iterative(int threads)
{
    printf("\ndense against iterative (CG, tol 1e-8): ms per solved sample, 8 samples\n");
    const int ns[] = {16, 60, 120};
    for (size_t i = 0; i < sizeof ns / sizeof ns[0]; i++) {
        bac_scene sc;
        bac_scene_defaults(&sc);
        sc.nrods = ns[i];
        sc.samples = 8;
        double t[2] = {0, 0}, U[2] = {0, 0}, iters = 0;
        int unknowns = 0;
        for (int k = 0; k < 2; k++) {
            bac_period_opts o;
            bac_period_opts_default(&o);
            o.threads = threads;
            o.solver = k ? BAC_SOLVER_ITERATIVE : BAC_SOLVER_DENSE;
            bac_period p;
            bac_err err;
            bac_status st = bac_period_compute(&sc, &o, &p, &err);
            if (st)
                return bac_cli_error("bench", st, err.msg);
            t[k] = p.wall_seconds / p.solves;
            U[k] = p.U_swim;
            unknowns = p.unknowns;
            if (k)
                iters = p.iterations_mean;
            bac_period_free(&p);
        }
        printf("  --nrods %3d  unknowns %5d  dense %9.1f  iterative %9.1f (%.0f iterations)  "
               "|dU_swim|/|U_swim| %.1e  (%s faster)\n",
               ns[i], unknowns, 1e3 * t[0], 1e3 * t[1], iters,
               fabs(U[1] - U[0]) / fabs(U[0]), t[0] <= t[1] ? "dense" : "iterative");
    }
    return BAC_EXIT_OK;
}

/* The anchored colony (--wall, docs/model.md section 10): ms a period, best of
 * 10, and what its default samples buy against 384 (Q_mean, Q_amplitude,
 * P_swim), for the pure sine (which pumps nothing: the half-period
 * shortcut) and a second harmonic (the whole period). */
static int bench_wall(void)
{
    printf("\nanchored colony (--wall, N 16, L_r/h 8.7, standard): best of 10\n");
    static const char *waves[2][2] = {{"1:1:0", "0.84"}, {"1:1:0,2:0.3:0", "0.6"}};
    for (int w = 0; w < 2; w++) {
        bac_scene sc;
        bac_scene_defaults(&sc);
        sc.wall = 1;
        bac_err err;
        if (bac_scene_set(&sc, bac_param_find("waveform"), waves[w][0], &err) ||
            bac_scene_set(&sc, bac_param_find("amplitude"), waves[w][1], &err))
            return bac_cli_error("bench", BAC_EINPUT, err.msg);
        double best = 1e30;
        bac_period p, ref;
        for (int r = 0; r < 10; r++) {
            bac_status st = bac_period_compute(&sc, NULL, &p, &err);
            if (st)
                return bac_cli_error("bench", st, err.msg);
            best = fmin(best, p.wall_seconds);
            if (r < 9)
                bac_period_free(&p);
        }
        bac_scene fine = sc;
        fine.samples = 384;
        bac_status st = bac_period_compute(&fine, NULL, &ref, &err);
        if (st) {
            bac_period_free(&p);
            return bac_cli_error("bench", st, err.msg);
        }
        printf("  waveform %-14s alpha %s: %6.1f ms/period, K %d (%d solved); against K 384: "
               "Q_mean %.1e of Q_amplitude, Q_amplitude %.1e, P_swim %.1e\n",
               waves[w][0], waves[w][1], 1e3 * best, p.samples, p.solves,
               fabs(p.Q_mean - ref.Q_mean) / ref.Q_amplitude,
               fabs(p.Q_amplitude / ref.Q_amplitude - 1.0), fabs(p.P_swim / ref.P_swim - 1.0));
        bac_period_free(&p);
        bac_period_free(&ref);
    }
    return BAC_EXIT_OK;
}

static int bench_solver(int quick)
{
    int threads = omp_get_max_threads();
    int saved = bac_blas_get_threads();
    double g = dgemm_rate(2000, threads);
    printf("machine: %d threads; DGEMM (n = 2000) %.1f GFLOP/s; BLAS %s\n", threads, g,
           "OpenBLAS");
    const bench_scene scenes[] = {
        {"default scene", 16, 8.7, 0, 0, 0, 20, 1},
        {"10-rod scene", 10, 6.075, 14, 0.5, 0.405, 50, 1},
        {"largest paper scene", 60, 20.85, 0, 0, 0, 1, 0},
    };
    int n = quick ? 2 : 3;
    for (int i = 0; i < n; i++) {
        int st = bench_one(&scenes[i], threads, g);
        if (st)
            return st;
    }
    int st = quick ? BAC_EXIT_OK : bench_crossover(threads);
    if (!st && !quick)
        st = bench_iterative(threads);
    if (!st)
        st = bench_kernels();
    if (!st)
        st = bench_wall();
    if (st)
        return st;
    printf("\nfactorisation rates are to be read against DGEMM %.1f GFLOP/s\n", g);
    bac_blas_set_threads(saved);
    return BAC_EXIT_OK;
}
