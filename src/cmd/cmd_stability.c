/*
 * cmd_stability.c: `bacillaria bench --stability [--out DIR]`, where each
 * method breaks, with numbers (the studies are src/study/stability.h; this
 * file only runs them, prints a short table of each, writes the CSVs and
 * draws the figure).
 *
 * Writes, atomically (src/io/output.h), into DIR (default screenshots):
 *   stability_euler.csv   K, U_swim of both integrators, relative errors of
 *                         U_swim and of the net displacement D over a period
 *                         (default scene, reference K_ref = 1024 spectral)
 *   stability_kernel.csv  a line of 20 blobs (a = 1, mu = 1) against s/a:
 *                         lambda_min of RPY and of the singular Stokeslet
 *                         (1/(mu a)), kappa_1 of RPY (dpocon), the forward
 *                         error of its Cholesky solve, kappa_1 eps, ...
 *   stability_cg.csv      CG iterations (tol 1e-8, 4 right-hand sides,
 *                         planar) plain and rod block-preconditioned against
 *                         the number of rods N, default layout, t = 0.1 T
 * then runs gnuplot on assets/gnuplot/stability.gp (found through
 * $BAC_ASSETS, ./assets, or <program dir>/../assets) for DIR/stability.png
 * and DIR/stability.pdf. Without gnuplot the CSVs are written and the
 * output says the figure was skipped (exit 0).
 *
 * It also shows the program's own report of the Stokeslet failure: the
 * default scene's period with --kernel stokeslet, as `bacillaria run` says it.
 * Exit status: 0, 2 for an unusable DIR, 3 for an unexpected numerical
 * failure of a study.
 */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cmd/cmd.h"
#include "core/bac_clock.h"
#include "io/output.h"
#include "study/stability.h"


/* s/a = 4.00, 3.95, ..., 0.25 (the Stokeslet's failure is near 2), then a
 * tail down to 0.01 to see where the RPY solve would lose digits. */
enum { LINE_BLOBS = 20, NGRID = 76, NTAIL = 8, NSPACING = NGRID + NTAIL };
static const double TAIL[NTAIL] = {0.2, 0.15, 0.1, 0.07, 0.05, 0.03, 0.02, 0.01};

static double spacing(int i)
{
    return i < NGRID ? 4.0 - 0.05 * i : TAIL[i - NGRID];
}
static const int CG_RODS[] = {4, 8, 16, 32, 64};
#define CG_N ((int)(sizeof CG_RODS / sizeof CG_RODS[0]))

/* Write the text gathered in a memstream to DIR/name. */
static bac_status write_stream(const char *dir, const char *name, FILE *f, char **buf,
                               size_t *len, bac_err *err)
{
    if (fclose(f))
        return bac_fail(err, BAC_ENOMEM, "output: cannot build %s", name);
    bac_status st = bac_out_write_atomic(dir, name, *buf, *len, err);
    free(*buf);
    *buf = NULL;
    return st;
}

static double slope(double k0, double e0, double k1, double e1)
{
    return log(e1 / e0) / log(k1 / k0);
}

static int study_euler(const char *dir, bac_err *err, bac_status *st)
{
    bac_scene sc;
    bac_scene_defaults(&sc);
    bac_stability_euler e;
    printf("\n(a) explicit Euler against the quadrature of docs/model.md section 5, default scene\n");
    *st = bac_stability_euler_study(&sc, 8, 256, 1024, 0, &e, err);
    if (*st)
        return 1;
    printf("    %d blobs, one period at K_ref = %d (%d solves, %.1f s); U_ref = %.10e L_c/T,\n"
           "    D_ref = (%.3e, %.3e) L_c; reference's own change from K_ref/2: %.1e\n",
           e.blobs, e.K_ref, e.solves, e.wall_seconds, e.U_ref, e.D_ref[0], e.D_ref[1],
           e.ref_change);
    printf("    %5s %17s %17s %10s %10s %10s %10s %7s\n", "K", "U_swim Euler", "U_swim quad",
           "err U Eul", "err U quad", "err D Eul", "err D quad", "ratio");
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) {
        *st = bac_fail(err, BAC_ENOMEM, "output: out of memory");
        return 1;
    }
    fprintf(f, "K,U_swim_euler,U_swim_quad,err_U_euler,err_U_quad,err_D_euler,err_D_quad\n");
    for (int i = 0; i < e.nK; i++) {
        char ratio[16] = "";
        if (i > 0)
            snprintf(ratio, sizeof ratio, "%.2f", e.err_U_euler[i - 1] / e.err_U_euler[i]);
        printf("    %5d %17.10e %17.10e %10.2e %10.2e %10.2e %10.2e %7s\n", e.K[i], e.U_euler[i],
               e.U_spec[i], e.err_U_euler[i], e.err_U_spec[i], e.err_D_euler[i],
               e.err_D_spec[i], ratio);
        fprintf(f, "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", e.K[i], e.U_euler[i],
                e.U_spec[i], e.err_U_euler[i], e.err_U_spec[i], e.err_D_euler[i],
                e.err_D_spec[i]);
    }
    int l = e.nK - 1;
    printf("    Euler: D error ~ K^%.2f from K = %d to %d: first order. It is the rotation\n"
           "    Omega(0) dt/2 of Euler's orientation (theta_k = theta(t_k - dt/2) + Omega(0) dt/2):\n"
           "    |Omega(0)| / (2K) = %.2e at K = %d, measured %.2e. The mean frame turns with it,\n"
           "    so U_swim's error is second order: ~ K^%.2f from K = %d to %d.\n",
           slope(e.K[2], e.err_D_euler[2], e.K[l], e.err_D_euler[l]), e.K[2], e.K[l],
           fabs(e.Omega0) / (2.0 * e.K[l]), e.K[l], e.err_D_euler[l],
           slope(e.K[l - 1], e.err_U_euler[l - 1], e.K[l], e.err_U_euler[l]), e.K[l - 1],
           e.K[l]);
    printf("    Quadrature: error ~ K^%.2f (U) from K = %d to %d (the RPY kernel is C^1, not\n"
           "    C^2, at r = 2a: an algebraic tail after the exponential start).\n",
           slope(e.K[l - 2], e.err_U_spec[l - 2], e.K[l], e.err_U_spec[l]), e.K[l - 2], e.K[l]);
    *st = write_stream(dir, "stability_euler.csv", f, &buf, &len, err);
    return *st ? 1 : 0;
}

/* The scan's table on stdout (every 5th point, and around the Stokeslet's
 * first failure) and every point into f; the first failing point, or -1. */
static int kernel_table(const bac_stability_line *L, FILE *f)
{
    const double eps = DBL_EPSILON;
    printf("    %5s %12s %13s %10s %10s %10s %10s %s\n", "s/a", "lmin RPY", "lmin Stokes",
           "kappa_1", "kappa_1 e", "fwd err", "kappa_2", "Cholesky (Stokeslet)");
    int first_fail = -1;
    fprintf(f, "s_over_a,lambda_min_rpy,lambda_min_stokeslet,cond1_rpy,fwd_err_rpy,"
               "cond1_eps_rpy,lambda_max_rpy,cond2_rpy,potrf_rpy,potrf_stokeslet\n");
    for (int i = 0; i < NSPACING; i++) {
        const bac_stability_line *p = &L[i];
        int fails = p->potrf_stokeslet != 0;
        int show = (i < NGRID ? i % 5 == 0 : i % 2 == 1) || (fails && first_fail < 0) || (i + 1 < NSPACING && !fails &&
                                                             L[i + 1].potrf_stokeslet);
        if (fails && first_fail < 0)
            first_fail = i;
        if (show) {
            char chol[48];
            if (fails)
                snprintf(chol, sizeof chol, "fails at column %d", p->potrf_stokeslet);
            else
                snprintf(chol, sizeof chol, "ok");
            printf("    %5.2f %12.4e %13.4e %10.3e %10.2e %10.2e %10.3e %s\n", p->s_over_a,
                   p->lmin_rpy, p->lmin_stokeslet, p->cond1_rpy, p->cond1_rpy * eps,
                   p->fwd_err_rpy, p->cond2_rpy, chol);
        }
        fprintf(f, "%.4f,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d\n", p->s_over_a,
                p->lmin_rpy, p->lmin_stokeslet, p->cond1_rpy, p->fwd_err_rpy,
                p->cond1_rpy * eps, p->lmax_rpy, p->cond2_rpy, p->potrf_rpy,
                p->potrf_stokeslet);
    }
    return first_fail;
}

/* What the scan shows: RPY stays definite, where the Stokeslet stops
 * being, and how the RPY solve's error follows kappa_1 eps. */
static int kernel_summary(const bac_stability_line *L, int first_fail, bac_err *err,
                          bac_status *st)
{
    const double eps = DBL_EPSILON;
    double lmin_rpy = INFINITY;
    int rpy_fail = 0;
    for (int i = 0; i < NSPACING; i++) {
        lmin_rpy = fmin(lmin_rpy, L[i].lmin_rpy);
        rpy_fail |= L[i].potrf_rpy != 0;
    }
    printf("    RPY: smallest eigenvalue over the scan %.3e > 0, Cholesky %s at every spacing.\n",
           lmin_rpy, rpy_fail ? "FAILED somewhere" : "succeeds");
    if (first_fail > 0) {
        double s0;
        if ((*st = bac_stability_stokeslet_zero(LINE_BLOBS, 1.0, L[first_fail].s_over_a,
                                                L[first_fail - 1].s_over_a, &s0, err)))
            return 1;
        printf("    Stokeslet: Cholesky first fails at s = %.2fa on this grid; lambda_min = 0 at\n"
               "    s = %.6fa (bisection); below it the mobility is indefinite.\n",
               L[first_fail].s_over_a, s0);
    } else {
        printf("    Stokeslet: Cholesky never failed on this grid (unexpected).\n");
    }
    /* How the forward error follows kappa_1 eps. */
    double rlo = INFINITY, rhi = 0.0;
    for (int i = 0; i < NSPACING; i++) {
        double r = L[i].fwd_err_rpy / (L[i].cond1_rpy * eps);
        rlo = fmin(rlo, r);
        rhi = fmax(rhi, r);
    }
    const bac_stability_line *l0 = &L[0], *l1 = &L[NSPACING - 1];
    printf("    RPY solve: kappa_1 %.3g -> %.3g and forward error %.1e -> %.1e from s = %ga to\n"
           "    %ga; forward error / (kappa_1 eps) stays in [%.2f, %.2f]: the solve loses the\n"
           "    digits the conditioning predicts, no more (about %.0f at s = %ga).\n",
           l0->cond1_rpy, l1->cond1_rpy, l0->fwd_err_rpy, l1->fwd_err_rpy, l0->s_over_a,
           l1->s_over_a, rlo, rhi, log10(l1->fwd_err_rpy / eps), l1->s_over_a);
    return 0;
}

/* What the program says when asked to use the Stokeslet for a colony. */
static void kernel_run_report(void)
{
    bac_scene sc;
    bac_scene_defaults(&sc);
    sc.samples = 8;
    bac_period_opts o;
    bac_period_opts_default(&o);
    o.kernel = bac_mobility_not_spd(); /* the Stokeslet */
    if (!o.kernel)
        return; /* no such kernel registered: nothing to show */
    bac_period p;
    bac_err e2;
    bac_status s2 = bac_period_compute(&sc, &o, &p, &e2);
    if (s2 == BAC_OK) {
        printf("    bacillaria run --kernel %s --samples 8: no failure, U_swim = %g "
               "(unexpected)\n", o.kernel->name, p.U_swim);
        bac_period_free(&p);
    } else {
        printf("    bacillaria run --kernel %s --samples 8 (default colony) exits %d:\n"
               "      \"%s: %s\"\n",
               o.kernel->name, bac_cli_exit_status(s2),
               s2 == BAC_ENUM ? "numerical failure" : "error", e2.msg);
    }
}

static int study_kernel(const char *dir, bac_err *err, bac_status *st)
{
    printf("\n(b, c) a line of %d blobs, a = 1, mu = 1, full 3n x 3n mobility, against s/a\n"
           "    (kappa_1: 1-norm condition number, dpocon; fwd err: ||x^ - x||_inf / ||x||_inf of\n"
           "    the Cholesky solve of M x = M x_known; e = DBL_EPSILON)\n",
           LINE_BLOBS);
    static bac_stability_line L[NSPACING];
    for (int i = 0; i < NSPACING; i++) {
        double s = spacing(i);
        if ((*st = bac_stability_line_point(LINE_BLOBS, 1.0, s, &L[i], err)))
            return 1;
    }
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) {
        *st = bac_fail(err, BAC_ENOMEM, "output: out of memory");
        return 1;
    }
    int first_fail = kernel_table(L, f);
    if (kernel_summary(L, first_fail, err, st)) {
        fclose(f);
        free(buf);
        return 1;
    }
    *st = write_stream(dir, "stability_kernel.csv", f, &buf, &len, err);
    if (*st)
        return 1;
    kernel_run_report();
    return 0;
}

static int study_cg(const char *dir, bac_err *err, bac_status *st)
{
    printf("\n(d) CG on the planar mobility (tol 1e-8, 4 right-hand sides: K for U'_x, U'_z,\n"
           "    Omega_y, and w), default layout (L_r/h = 8.7), colony at t = 0.1 T\n");
    printf("    %5s %6s %8s %11s %11s %12s %12s %10s\n", "N", "blobs", "unknowns", "it plain",
           "it precond", "s plain", "s precond", "|dX|/|X|");
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) {
        *st = bac_fail(err, BAC_ENOMEM, "output: out of memory");
        return 1;
    }
    fprintf(f, "nrods,blobs,unknowns,it_plain,it_prec,total_plain,total_prec,conv_plain,"
               "conv_prec,sec_plain,sec_prec\n");
    for (int i = 0; i < CG_N; i++) {
        bac_stability_cg c;
        if ((*st = bac_stability_cg_point(CG_RODS[i], 0.1, 1e-8, 20000, &c, err))) {
            fclose(f);
            free(buf);
            return 1;
        }
        printf("    %5d %6d %8d %8d%3s %8d%3s %12.3f %12.3f %10.1e\n", c.nrods, c.blobs,
               c.unknowns, c.it_plain, c.conv_plain ? "" : "(!)", c.it_prec,
               c.conv_prec ? "" : "(!)", c.sec_plain, c.sec_prec, c.rel_diff);
        fprintf(f, "%d,%d,%d,%d,%d,%d,%d,%d,%d,%.6g,%.6g\n", c.nrods, c.blobs, c.unknowns,
                c.it_plain, c.it_prec, c.total_plain, c.total_prec, c.conv_plain, c.conv_prec,
                c.sec_plain, c.sec_prec);
    }
    printf("    (iterations of the slowest right-hand side; (!) = not converged)\n");
    *st = write_stream(dir, "stability_cg.csv", f, &buf, &len, err);
    return *st ? 1 : 0;
}

/* The gnuplot script, found like every data file (bac_cli_find_data;
 * $BAC_ASSETS is still honoured for the assets folder). */
static int find_script(char *path, size_t n)
{
    const char *env = getenv("BAC_ASSETS");
    struct stat sb;
    if (env && *env) {
        snprintf(path, n, "%s/gnuplot/stability.gp", env);
        if (!stat(path, &sb))
            return 1;
    }
    return bac_cli_find_data("assets/gnuplot/stability.gp", path, n);
}


static void figure(const char *dir)
{
    char script[PATH_MAX + 64];
    if (strchr(dir, '\'')) {
        printf("\nfigure: SKIPPED (the folder name contains a quote gnuplot cannot take); "
               "the CSVs are written\n");
        return;
    }
    if (!find_script(script, sizeof script)) {
        printf("\nfigure: SKIPPED (assets/gnuplot/stability.gp not found; set BAC_ASSETS); "
               "the CSVs are written\n");
        return;
    }
    char expr[PATH_MAX + 16];
    snprintf(expr, sizeof expr, "dir='%s'", dir);
    bac_cli_gnuplot_figure(script, expr, "\n", dir, "stability");
}

int bac_bench_stability(const char *out_dir)
{
    bac_err err;
    bac_status st = bac_out_prepare_dir(out_dir, &err);
    if (st)
        return bac_cli_error("bench", st, err.msg);
    double t0 = bac_clock_seconds();
    printf("bacillaria bench --stability: where each method breaks (output in %s)\n", out_dir);
    if (study_euler(out_dir, &err, &st) || study_kernel(out_dir, &err, &st) ||
        study_cg(out_dir, &err, &st))
        return bac_cli_error("bench", st, err.msg);
    printf("\nCSV: %s/stability_euler.csv, %s/stability_kernel.csv, %s/stability_cg.csv\n",
           out_dir, out_dir, out_dir);
    figure(out_dir);
    printf("stability study: %.1f s\n", bac_clock_seconds() - t0);
    return BAC_EXIT_OK;
}
