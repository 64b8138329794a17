/*
 * cmd_pareto.c: `bacillaria bench --pareto [--quick] [--out DIR]`, the
 * speed-accuracy chart.
 *
 * For the default scene (N = 16, L_r/h = 8.7, N_lambda = 0.2) and a large
 * one (N = 50), every method point is one period computed with
 * bac_period_compute: its wall time (best of a few runs for cheap points)
 * and the relative errors of U_swim and eta against a reference. Families:
 *   line n_b     the calibrated line model at several resolutions
 *   samples K    the default line at several samples per period
 *   CG tol       the iterative solver at several tolerances
 *   rings m      the surface model (blobs per ring)
 *   quality      the presets --quality preview|standard|fine
 *   RFT          resistive force theory (U1 with rotation suppressed, as its
 *                estimate of U_swim; it has no eta)
 * References: two, both in the CSV. "rings": the finest rings model (m = 8,
 * default scene only: at N = 50 it would take hours); "line": the line model
 * at n_b = 52 (6 L_r/h, s = 0.17 h) with 192 samples, the converged limit of the
 * model the program uses by default. The chart plots errors against the
 * line reference (the discretisation error of the default model) and
 * prints the rings comparison (the model error) beside it: see the README
 * for why the two differ, above all in eta (the rods touch, and the
 * lubrication between sliding surfaces is resolved only by surface blobs).
 *
 * Output: DIR/pareto.csv (one row per point), DIR/pareto.png and .pdf
 * (gnuplot, assets/gnuplot/pareto.gp). DIR defaults to screenshots.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd/cmd.h"
#include "core/bac_clock.h"
#include "io/output.h"
#include "model/calibrate.h"
#include "period/period.h"
#include "period/rft.h"
#include "model/scene.h"

typedef struct {
    const char *family, *label;
    bac_scene scene;
    bac_period_opts opts;
    int reps;
    int rft;
} point;

typedef struct {
    double wall, U, eta, U1;
    int blobs, unknowns, samples;
} result;

static int run_point(const point *pt, result *r)
{
    bac_err err;
    if (pt->rft) {
        /* time the RFT estimate itself: best of several */
        double best = 1e30, u = NAN;
        for (int k = 0; k < 20; k++) {
            double t0 = bac_clock_seconds();
            bac_layout l;
            bac_scene_layout(&pt->scene, &l, &err);
            int K = bac_scene_samples(&pt->scene, &l);
            bac_status st = bac_rft_u1(&pt->scene, K, BAC_RFT_RATIO, NULL, NULL, NULL, &u, &err);
            double t1 = bac_clock_seconds();
            if (st)
                return bac_cli_error("bench", st, err.msg);
            best = fmin(best, t1 - t0);
            r->samples = K;
        }
        r->wall = best;
        r->U = r->U1 = u;
        r->eta = NAN;
        r->blobs = pt->scene.nrods;
        r->unknowns = 0;
        return 0;
    }
    double best = 1e30;
    for (int k = 0; k < pt->reps; k++) {
        bac_period p;
        bac_status st = bac_period_compute(&pt->scene, &pt->opts, &p, &err);
        if (st)
            return bac_cli_error("bench", st, err.msg);
        best = fmin(best, p.wall_seconds);
        r->U = p.U_swim;
        r->eta = p.eta;
        r->U1 = p.U1_swim;
        r->blobs = p.blobs;
        r->unknowns = p.unknowns;
        r->samples = p.samples;
        bac_period_free(&p);
    }
    r->wall = best;
    return 0;
}

static bac_scene base_scene(int nrods)
{
    bac_scene s;
    bac_scene_defaults(&s);
    s.nrods = nrods;
    return s;
}

/* Points of one scene into pts (returns how many). */
static int make_points(int nrods, int quick, point *pts)
{
    int n = 0;
    const double p = 8.7;
    const int reps = nrods <= 16 ? 3 : 1;
    static const int nbs[] = {6, 8, 11, 16, 22, 32};
    static const int Ks[] = {16, 24, 32, 48, 72, 96};
    static const double tols[] = {1e-2, 1e-4, 1e-6, 1e-8};
    static const char *nb_labels[] = {"n_b 6", "n_b 8", "n_b 11", "n_b 16", "n_b 22", "n_b 32"};
    static const char *K_labels[] = {"K 16", "K 24", "K 32", "K 48", "K 72", "K 96"};
    static const char *tol_labels[] = {"tol 1e-2", "tol 1e-4", "tol 1e-6", "tol 1e-8"};
    static const char *q_labels[] = {"preview", "standard", "fine"};
    for (int i = 0; i < 6; i++) {
        if (quick && nrods > 16 && nbs[i] > 16)
            continue;
        point *pt = &pts[n++];
        *pt = (point){"line n_b", nb_labels[i], base_scene(nrods), {0}, reps, 0};
        pt->scene.blobs_per_rod = nbs[i];
    }
    for (int i = 0; i < 6; i++) {
        point *pt = &pts[n++];
        *pt = (point){"samples K", K_labels[i], base_scene(nrods), {0}, reps, 0};
        pt->scene.samples = Ks[i];
    }
    for (int i = 0; i < 4; i++) {
        if (quick && i == 0)
            continue;
        point *pt = &pts[n++];
        *pt = (point){"CG tol", tol_labels[i], base_scene(nrods), {0}, 1, 0};
        pt->opts.solver = BAC_SOLVER_ITERATIVE;
        pt->opts.tol = tols[i];
    }
    for (int q = 0; q < 3; q++) {
        point *pt = &pts[n++];
        *pt = (point){"quality", q_labels[q], base_scene(nrods), {0}, reps, 0};
        pt->scene.quality = q;
    }
    if (nrods <= 16 && !quick) {
        point *pt = &pts[n++];
        *pt = (point){"rings m", "rings m 6", base_scene(nrods), {0}, 1, 0};
        bac_rods_of(&pt->scene)->rod_model = BAC_ROD_RINGS;
        bac_rods_of(&pt->scene)->ring_blobs = 6;
    }
    point *pt = &pts[n++];
    *pt = (point){"RFT", "RFT", base_scene(nrods), {0}, 1, 1};
    (void)p;
    return n;
}

static int write_and_plot(const char *dir, const char *csv)
{
    bac_err err;
    bac_status st = bac_out_write_atomic(dir, "pareto.csv", csv, strlen(csv), &err);
    if (st)
        return bac_cli_error("bench", st, err.msg);
    char script[4096], expr[4200];
    snprintf(expr, sizeof expr, "dir='%s'", dir);
    int rc = bac_cli_find_data("assets/gnuplot/pareto.gp", script, sizeof script)
                 ? bac_cli_gnuplot(script, expr)
                 : -1;
    if (rc != 0) {
        printf("figure skipped: gnuplot failed or is missing (status %d); %s/pareto.csv "
               "written\n",
               rc, dir);
        return 0;
    }
    printf("wrote %s/pareto.csv, %s/pareto.png, %s/pareto.pdf\n", dir, dir, dir);
    return 0;
}

int bac_bench_pareto(const char *out_dir, int quick)
{
    bac_err err;
    bac_status st = bac_out_prepare_dir(out_dir, &err);
    if (st)
        return bac_cli_error("bench", BAC_EINPUT, err.msg);
    char *buf = NULL;
    size_t size = 0;
    FILE *f = open_memstream(&buf, &size);
    if (!f)
        return bac_cli_error("bench", BAC_ENOMEM, "out of memory");
    fprintf(f, "# bacillaria bench --pareto: one period per row; errors relative to the line "
               "reference (n_b = 52 = 6 L_r/h, K = 192)\n"
               "# and, for the default scene, to the rings reference (m = 8)\n"
               "scene,family,label,blobs,unknowns,samples,wall_seconds,U_swim,eta,err_U,"
               "err_eta,err_U_rings,err_eta_rings\n");
    const int sizes[2] = {16, 50};
    for (int si = 0; si < 2; si++) {
        int nrods = sizes[si];
        printf("\nscene --nrods %d --aspect 8.7 --nlambda 0.2\n", nrods);
        /* references */
        point ref_line = {"reference", "line n_b 52 K 192", base_scene(nrods), {0}, 1, 0};
        ref_line.scene.blobs_per_rod = 52;
        ref_line.scene.samples = 192;
        result rl, rr = {.U = NAN, .eta = NAN};
        if (run_point(&ref_line, &rl)) {
            fclose(f);
            free(buf);
            return BAC_EXIT_NUMERIC;
        }
        printf("  reference line  n_b 52, K 192: U_swim %.9f eta %.9f (%.1f s)\n", rl.U, rl.eta,
               rl.wall);
        fprintf(f, "%d,reference,line n_b 52 K 192,%d,%d,%d,%.6e,%.12e,%.12e,0,0,,\n", nrods,
                rl.blobs, rl.unknowns, rl.samples, rl.wall, rl.U, rl.eta);
        if (nrods <= 16 && !quick) {
            point ref_rings = {"reference", "rings m 8", base_scene(nrods), {0}, 1, 0};
            bac_rods_of(&ref_rings.scene)->rod_model = BAC_ROD_RINGS;
            bac_rods_of(&ref_rings.scene)->ring_blobs = 8;
            if (run_point(&ref_rings, &rr)) {
                fclose(f);
                free(buf);
                return BAC_EXIT_NUMERIC;
            }
            printf("  reference rings m 8: U_swim %.9f eta %.9f (%.1f s)\n", rr.U, rr.eta,
                   rr.wall);
            fprintf(f, "%d,reference,rings m 8,%d,%d,%d,%.6e,%.12e,%.12e,%.6e,%.6e,0,0\n", nrods,
                    rr.blobs, rr.unknowns, rr.samples, rr.wall, rr.U, rr.eta,
                    fabs(rr.U - rl.U) / fabs(rl.U), fabs(rr.eta - rl.eta) / rl.eta);
        }
        point pts[40];
        int np = make_points(nrods, quick, pts);
        printf("  %-10s %-10s %6s %6s %4s %11s %10s %10s %10s %10s\n", "family", "point", "blobs",
               "unkn", "K", "wall (s)", "err U", "err eta", "err U rng", "err eta rng");
        for (int i = 0; i < np; i++) {
            result r;
            if (run_point(&pts[i], &r)) {
                fclose(f);
                free(buf);
                return BAC_EXIT_NUMERIC;
            }
            double eu = fabs(r.U - rl.U) / fabs(rl.U), ee = fabs(r.eta - rl.eta) / rl.eta;
            double eur = fabs(r.U - rr.U) / fabs(rr.U), eer = fabs(r.eta - rr.eta) / rr.eta;
            printf("  %-10s %-10s %6d %6d %4d %11.4f %10.2e %10.2e %10.2e %10.2e\n",
                   pts[i].family, pts[i].label, r.blobs, r.unknowns, r.samples, r.wall, eu, ee,
                   eur, eer);
            fprintf(f, "%d,%s,%s,%d,%d,%d,%.6e,%.12e,%.12e,%.6e,%.6e,%.6e,%.6e\n", nrods,
                    pts[i].family, pts[i].label, r.blobs, r.unknowns, r.samples, r.wall, r.U,
                    r.eta, eu, ee, eur, eer);
        }
    }
    fclose(f);
    int rc = write_and_plot(out_dir, buf);
    free(buf);
    return rc;
}
