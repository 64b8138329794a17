/*
 * periods.c: a result's whole periods (src/evolve/periods.h): the
 * displacement and turn of each, the height and tilt at its end, the
 * means, and the settled values. evolve's files (src/io/evolve_files.c)
 * and the sweep's rows (src/study/sweep_evolve.c) read them from here, so
 * the two say the same doubles.
 */
#include "evolve/periods.h"

#include <math.h>

int bac_evolve_whole_periods(const bac_evolve_result *r, int steps)
{
    return r->nrows ? (int)((r->nrows - 1) / (size_t)steps) : 0;
}

int bac_evolve_mean_velocity(const bac_evolve_result *r, int steps, size_t b, double v[3])
{
    int W = bac_evolve_whole_periods(r, steps);
    const bac_pose *s = &r->pose[b], *e = &r->pose[(size_t)W * steps * r->nbodies + b];
    for (int i = 0; i < 3; i++)
        v[i] = W > 0 ? (e->x[i] - s->x[i]) / W : 0.0;
    return W;
}

static const bac_pose *pose_at(const bac_evolve_result *r, size_t row, size_t b)
{
    return &r->pose[row * r->nbodies + b];
}

/* The rotation from a to b (b = d a): its angle in [0, pi] and lab axis. */
static double turn_between(const double a[4], const double b[4], double axis[3])
{
    double ai[4] = {a[0], -a[1], -a[2], -a[3]}, d[4];
    bac_quat_mul(b, ai, d);
    if (d[0] < 0)
        for (int i = 0; i < 4; i++)
            d[i] = -d[i];
    double s = sqrt(d[1] * d[1] + d[2] * d[2] + d[3] * d[3]);
    for (int i = 0; i < 3; i++)
        axis[i] = s > 0 ? d[1 + i] / s : 0.0;
    return 2.0 * atan2(s, d[0]);
}

double bac_evolve_period_motion(const bac_evolve_result *r, int steps, size_t b, int k,
                                double d[3], double db[3], double axis[3])
{
    const bac_pose *p0 = pose_at(r, (size_t)k * steps, b),
                   *p1 = pose_at(r, (size_t)(k + 1) * steps, b);
    for (int i = 0; i < 3; i++)
        d[i] = p1->x[i] - p0->x[i];
    double inv[4] = {p0->q[0], -p0->q[1], -p0->q[2], -p0->q[3]};
    bac_quat_rotate(inv, d, db);
    return turn_between(p0->q, p1->q, axis);
}

double bac_evolve_mean_turn(const bac_evolve_result *r, int steps, size_t b)
{
    int W = bac_evolve_whole_periods(r, steps);
    double turn = 0.0, d[3], db[3], ax[3];
    for (int k = 0; k < W; k++)
        turn += bac_evolve_period_motion(r, steps, b, k, d, db, ax) / W;
    return turn;
}

double bac_evolve_tilt(const bac_pose *p)
{
    const double ey[3] = {0, 1, 0};
    double n[3];
    bac_quat_rotate(p->q, ey, n);
    double c = fabs(n[2]) > 1.0 ? 1.0 : fabs(n[2]);
    return acos(c) * 180.0 / 3.14159265358979323846;
}

void bac_evolve_period_end(const bac_evolve_result *r, int steps, size_t b, int k,
                           double *height, double *tilt)
{
    const bac_pose *end = pose_at(r, (size_t)k * steps, b);
    *height = end->x[2];
    *tilt = bac_evolve_tilt(end);
}

/* The means over whole periods from..to (from 1, inclusive) of the
 * height and tilt at their ends, summed in order. */
static void mean_ends(const bac_evolve_result *r, int steps, size_t b, int from, int to,
                      double *height, double *tilt)
{
    double sh = 0.0, st = 0.0;
    for (int k = from; k <= to; k++) {
        double h, t;
        bac_evolve_period_end(r, steps, b, k, &h, &t);
        sh += h;
        st += t;
    }
    *height = sh / (to - from + 1);
    *tilt = st / (to - from + 1);
}

void bac_evolve_settle(const bac_evolve_result *r, int steps, size_t b, bac_evolve_settled *s)
{
    int W = bac_evolve_whole_periods(r, steps);
    *s = (bac_evolve_settled){.whole = W, .height = NAN, .height_drift = NAN, .tilt = NAN,
                              .tilt_drift = NAN};
    if (W < 2)
        return;
    s->last = W / 2;
    s->quarter = W / 4 > 1 ? W / 4 : 1;
    int q = s->quarter;
    double h_late, t_late, h_early, t_early;
    mean_ends(r, steps, b, W - s->last + 1, W, &s->height, &s->tilt);
    mean_ends(r, steps, b, W - q + 1, W, &h_late, &t_late);
    mean_ends(r, steps, b, W - 2 * q + 1, W - q, &h_early, &t_early);
    s->height_drift = h_late - h_early;
    s->tilt_drift = t_late - t_early;
}
