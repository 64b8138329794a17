/*
 * picture.c: one picture of a scene, see picture.h. The view is fixed for
 * the scene (it holds the whole stroke) and follows the centre of mass.
 */
#include "render/picture.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/bac_clock.h"
#include "model/body.h"
#include "model/flow.h"
#include "model/instant.h"
#include "model/streamlines.h"

/* One panel: the scene, its period, a renderer of the panel's size. */
struct bac_picture {
    bac_scene scene;
    bac_period period;
    bac_renderer *r;
    double half_w, half_h; /* view half extents, L_c */
};
typedef bac_picture panel;

static bac_status panel_init(panel *pn, const bac_scene *scene, int w, int h,
                             const char *shaders, const char *cmap, bac_err *err)
{
    memset(pn, 0, sizeof *pn);
    pn->scene = *scene;
    bac_status st = bac_scene_require(scene, BAC_KIND_RODS, "render", err);
    if (st)
        return st;
    st = bac_period_compute(scene, NULL, &pn->period, err);
    if (st)
        return st;
    pn->r = bac_render_new(w, h, shaders, cmap, err);
    if (!pn->r)
        return BAC_EIO;
    /* A fixed view, centred on the centre of mass, that holds the whole
     * stroke along its width: 85% of the largest distance of a rod end from
     * the centre over the period (body frame; the extreme staircase of a
     * full stroke may be cropped at the frame's top and bottom). */
    bac_body col;
    if ((st = bac_body_init(&col, scene, err)))
        return st;
    int N = scene->nrods;
    double *xr = malloc((size_t)N * sizeof *xr), reach = 0.0;
    if (!xr) {
        bac_body_free(&col);
        return bac_fail(err, BAC_ENOMEM, "render: out of memory");
    }
    for (int k = 0; k < 64; k++) {
        bac_body_rods(&col, k / 64.0, xr, NULL);
        for (int n = 0; n < N; n++)
            reach = fmax(reach, hypot(fabs(xr[n]) + 0.5 * scene->aspect, n - 0.5 * (N - 1)));
    }
    free(xr);
    reach /= bac_body_length(&col); /* L_c */
    bac_body_free(&col);
    double aspect = (double)w / h;
    pn->half_w = 0.85 * reach * fmax(1.0, 1.0 / aspect);
    pn->half_h = pn->half_w / aspect;
    return BAC_OK;
}

static void panel_free(panel *pn)
{
    bac_render_free(pn->r);
    bac_period_free(&pn->period);
}

/* Draw the panel's colony at time t. */
static bac_status panel_draw(panel *pn, double t, bac_picture_times *tm, bac_err *err)
{
    double c0 = bac_clock_seconds();
    bac_instant in;
    bac_status st = bac_instant_at(&pn->scene, &pn->period, t, &in, err);
    if (st)
        return st;
    double cx = in.com_x, cz = in.com_z;
    double x0 = cx - pn->half_w, x1 = cx + pn->half_w, z0 = cz - pn->half_h, z1 = cz + pn->half_h;
    int W = bac_render_width(pn->r), H = bac_render_height(pn->r);
    int nx = W / 6 < 16 ? 16 : W / 6, nz = H / 6 < 16 ? 16 : H / 6;
    bac_field f;
    bac_streamlines sl = {0, NULL};
    double *traj = NULL;
    bac_render_line *lines = NULL;
    if ((st = bac_field_new(&f, nx, nz, x0, x1, z0, z1, err)))
        goto done;
    double c1 = bac_clock_seconds();
    bac_field_compute(&f, (size_t)in.nblobs, in.pos, in.lambda, in.blob_radius, 1.0);
    double c2 = bac_clock_seconds();
    double dsep = (x1 - x0) / 28.0;
    if ((st = bac_streamlines_compute(&f, dsep, 0.5, dsep / 4.0, 400, &sl, err)))
        goto done;
    double c3 = bac_clock_seconds();
    /* the trajectory of the centre of mass from t = 0 */
    int nt = 200;
    traj = malloc(2 * (size_t)(nt + 1) * sizeof *traj);
    lines = malloc((size_t)(sl.count + 1) * sizeof *lines);
    if (!traj || !lines) {
        st = bac_fail(err, BAC_ENOMEM, "render: out of memory");
        goto done;
    }
    for (int i = 0; i <= nt; i++)
        bac_instant_com(&pn->period, t * i / nt, &traj[i], &traj[nt + 1 + i]);
    for (int i = 0; i < sl.count; i++)
        lines[i] = (bac_render_line){.n = sl.lines[i].n, .x = sl.lines[i].x,
                                     .z = sl.lines[i].z, .rgb = {1.0f, 1.0f, 1.0f},
                                     .width_px = 1.2f, .over_rods = 0};
    lines[sl.count] = (bac_render_line){.n = nt + 1, .x = traj, .z = traj + nt + 1,
                                        .rgb = {0.9f, 0.1f, 0.1f}, .width_px = 2.5f,
                                        .over_rods = 1};
    /* speed colour range: robust upper end (the field near the rods is
     * large), fixed per frame */
    float vmax = 0.0f;
    for (int i = 0; i < nx * nz; i++)
        if (isfinite(f.speed[i]) && f.speed[i] > vmax)
            vmax = f.speed[i];
    vmax = vmax > 0 ? 0.6f * vmax : 1.0f;
    /* arrows: velocity at the centre of mass; rotation at the last rod */
    double sc = 0.25 * pn->half_h / fmax(hypot(in.U[0], in.U[1]), 1e-12);
    double vlen = hypot(in.U[0], in.U[1]) * sc;
    if (vlen > 0.5 * pn->half_h)
        sc *= 0.5 * pn->half_h / vlen;
    int last = in.nrods - 1;
    double ex = -in.rod_az[last], ez = in.rod_ax[last]; /* across the rods (e'_z) */
    double tipx = in.rod_x[last] + 0.1 * ex, tipz = in.rod_z[last] + 0.1 * ez;
    /* rotation arrow: along the leading rod, its length the rate relative to
     * the period's peak (a full-length arrow at Omega_max) */
    double om = in.Omega / fmax(pn->period.Omega_max, 1e-12) * 0.35 * pn->half_h;
    double arrows[8] = {cx, cz, in.U[0] * sc, in.U[1] * sc, tipx, tipz, om * in.rod_ax[last],
                        om * in.rod_az[last]};
    float argb[6] = {0.2f, 0.9f, 0.3f, 1.0f, 0.6f, 0.1f};
    bac_render_scene rs = {
        .x0 = x0, .x1 = x1, .z0 = z0, .z1 = z1,
        .field_nx = nx, .field_nz = nz, .field = f.speed, .vmin = 0.0f, .vmax = vmax,
        .nrods = in.nrods, .rod_x = in.rod_x, .rod_z = in.rod_z, .rod_ax = in.rod_ax,
        .rod_az = in.rod_az, .rod_length = in.rod_length, .rod_radius = in.rod_radius,
        .nlines = sl.count + 1, .lines = lines,
        .narrows = 2, .arrow_xz = arrows, .arrow_rgb = argb,
        .colorbar = 1, .colorbar_label = "|u| (L_c/T)",
    };
    st = bac_render_draw(pn->r, &rs, err);
    if (tm) {
        tm->solve = c1 - c0;
        tm->field = c2 - c1;
        tm->streamlines = c3 - c2;
        tm->draw = bac_clock_seconds() - c3;
    }
done:
    free(traj);
    free(lines);
    bac_streamlines_free(&sl);
    bac_field_free(&f);
    bac_instant_free(&in);
    return st;
}


bac_picture *bac_picture_new(const bac_scene *scene, int width, int height,
                             const char *shader_dir, const char *colormap_csv, bac_err *err)
{
    bac_picture *pn = calloc(1, sizeof *pn);
    if (!pn) {
        bac_fail(err, BAC_ENOMEM, "render: out of memory");
        return NULL;
    }
    bac_status st = panel_init(pn, scene, width, height, shader_dir, colormap_csv, err);
    if (st) {
        bac_picture_free(pn);
        return NULL;
    }
    return pn;
}

void bac_picture_free(bac_picture *p)
{
    if (!p)
        return;
    panel_free(p);
    free(p);
}

bac_status bac_picture_draw(bac_picture *p, double t, bac_picture_times *times, bac_err *err)
{
    return panel_draw(p, t, times, err);
}

const unsigned char *bac_picture_pixels(const bac_picture *p) { return bac_render_pixels(p->r); }

const bac_period *bac_picture_period(const bac_picture *p) { return &p->period; }

/* The sliding law's symmetric instants (sliding.h); the registered laws
 * all have them. */
void bac_picture_symmetric_instants(const bac_scene *scene, double tm[2], double tc[2])
{
    bac_sliding law;
    bac_err err;
    tm[0] = tm[1] = tc[0] = tc[1] = 0.0;
    if (bac_sliding_init(&law, scene, &err) == BAC_OK) {
        bac_sliding_symmetric_instants(&law, tm, tc);
        bac_sliding_free(&law);
    }
}

bac_status bac_picture_chrono(bac_picture *pn, int instants, bac_err *err)
{
    const bac_period *p = &pn->period;
    const int N = pn->scene.nrods;
    double tm[2], tc[2];
    bac_picture_symmetric_instants(&pn->scene, tm, tc);
    int M = instants + 4;
    double *times = malloc((size_t)M * sizeof *times);
    double *rods = malloc(4 * (size_t)N * M * sizeof *rods);
    double *marks = malloc(16 * sizeof *marks); /* 4 marks, two end points each */
    bac_render_line lines[5];
    int nt = 200;
    double *traj = malloc(2 * (size_t)(nt + 1) * sizeof *traj);
    bac_status st = BAC_OK;
    if (!times || !rods || !marks || !traj) {
        st = bac_fail(err, BAC_ENOMEM, "render: out of memory");
        goto done;
    }
    for (int j = 0; j < instants; j++)
        times[j] = (double)j / instants;
    times[instants] = tm[0];
    times[instants + 1] = tm[1];
    times[instants + 2] = tc[0];
    times[instants + 3] = tc[1];
    /* the mean frame: rotate the lab by -thbar, origin at com(0) = 0 */
    double thb = atan2(p->e_z[0], p->e_z[1]), c = cos(thb), s = sin(thb);
    /* lab (x, z) -> mean frame: R(thbar)^T applied, R(th) = [[c, s], [-s, c]] */
#define TO_MEAN(X, Z, OX, OZ)                                                              \
    do {                                                                                   \
        double x_ = (X), z_ = (Z);                                                         \
        OX = c * x_ - s * z_;                                                              \
        OZ = s * x_ + c * z_;                                                              \
    } while (0)
    double *rx = rods, *rz = rods + (size_t)N * M, *ax = rz + (size_t)N * M, *az = ax + (size_t)N * M;
    double lo_x = 1e30, hi_x = -1e30, lo_z = 1e30, hi_z = -1e30;
    double rod_len = 0, rod_rad = 0;
    for (int j = 0; j < M; j++) {
        bac_instant in;
        if ((st = bac_instant_at(&pn->scene, p, times[j], &in, err)))
            goto done;
        rod_len = in.rod_length;
        rod_rad = in.rod_radius;
        for (int n = 0; n < N; n++) {
            size_t q = (size_t)j * N + n;
            TO_MEAN(in.rod_x[n], in.rod_z[n], rx[q], rz[q]);
            TO_MEAN(in.rod_ax[n], in.rod_az[n], ax[q], az[q]);
            lo_x = fmin(lo_x, rx[q] - 0.5 * rod_len);
            hi_x = fmax(hi_x, rx[q] + 0.5 * rod_len);
            lo_z = fmin(lo_z, rz[q]);
            hi_z = fmax(hi_z, rz[q]);
        }
        if (j >= instants) { /* marks: a mirror axis, or a cross at the centre */
            double *m = marks + 4 * (j - instants);
            double mx, mz, ux, uz;
            TO_MEAN(in.com_x, in.com_z, mx, mz);
            TO_MEAN(in.rod_ax[0], in.rod_az[0], ux, uz);
            double hl = j < instants + 2 ? 0.5 * rod_len + 0.6 : 0.25;
            m[0] = mx - hl * ux;
            m[1] = mz - hl * uz;
            m[2] = mx + hl * ux;
            m[3] = mz + hl * uz;
        }
        bac_instant_free(&in);
    }
    for (int i = 0; i <= nt; i++) {
        double x, z;
        bac_instant_com(p, (double)i / nt, &x, &z);
        TO_MEAN(x, z, traj[i], traj[nt + 1 + i]);
    }
#undef TO_MEAN
    double lx[4][2], lz[4][2]; /* each mark as a two-point line */
    for (int k = 0; k < 4; k++) {
        lx[k][0] = marks[4 * k];
        lz[k][0] = marks[4 * k + 1];
        lx[k][1] = marks[4 * k + 2];
        lz[k][1] = marks[4 * k + 3];
    }
    lines[0] = (bac_render_line){.n = nt + 1, .x = traj, .z = traj + nt + 1,
                                 .rgb = {0.9f, 0.1f, 0.1f}, .width_px = 2.5f, .over_rods = 1};
    for (int k = 0; k < 4; k++)
        lines[1 + k] = (bac_render_line){.n = 2, .x = lx[k], .z = lz[k],
                                         .rgb = {k < 2 ? 0.2f : 1.0f, k < 2 ? 0.9f : 0.2f, 1.0f},
                                         .width_px = 3.0f, .over_rods = 1};
    double cxv = 0.5 * (lo_x + hi_x), czv = 0.5 * (lo_z + hi_z);
    int W = bac_render_width(pn->r), H = bac_render_height(pn->r);
    double hw = 0.55 * (hi_x - lo_x) + 0.3, hh = 0.55 * (hi_z - lo_z) + 0.3;
    if (hw / hh < (double)W / H)
        hw = hh * W / H;
    else
        hh = hw * H / W;
    bac_render_scene rs = {
        .x0 = cxv - hw, .x1 = cxv + hw, .z0 = czv - hh, .z1 = czv + hh,
        .nrods = N * M, .rod_x = rx, .rod_z = rz, .rod_ax = ax, .rod_az = az,
        .rod_length = rod_len, .rod_radius = rod_rad,
        .nlines = 5, .lines = lines,
    };
    st = bac_render_draw(pn->r, &rs, err);
done:
    free(times);
    free(rods);
    free(marks);
    free(traj);
    return st;
}
