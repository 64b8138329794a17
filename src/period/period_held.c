/*
 * period_held.c: the period of a held body (period.h): the colony anchored
 * above a no-slip wall (docs/model.md section 10), whose every blob velocity is
 * prescribed, so that nothing swims and what the period reports is what
 * the rods do to the fluid and what the anchor must hold.
 *
 * From the K samples' sums (bac_sample_take_held, internal units h, T,
 * mu = 1):
 *   Q(t)   = (1/pi) sum_b z_b lambda_b,x: a blob with force f_x at height
 *            z above the wall pumps f_x z / (pi mu) through every
 *            half-plane x = X (Blake 1971; the regularisation and the
 *            damping do not change it), so this is the colony's flux;
 *   P(t)   = sum_b lambda_b . w_b, the power the rods spend sliding;
 *   F_anchor = -sum_b lambda_b (x, z), T_anchor = -sum_b (r_b x lambda_b)_y
 *            about the origin (on the wall under rod 1's centre).
 * Period means are the sample means (trapezoidal rule, spectrally
 * accurate for the smooth periodic integrands); Q_amplitude is the peak of
 * |Q|'s trigonometric interpolant; the anchor's peaks are over the samples.
 * epsilon = mu Q_mean^2 / (P_swim L_c^3) (Osterman & Vilfan's form of a
 * pumping efficiency, with L_c). Output units: L_c = N h, T, mu.
 *
 * Nothing prints; a non-finite result is BAC_ENUM with the numbers named,
 * and on any failure the caller frees out (what was filled).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "period/period_held.h"

#include "period/cell_forces.h"
#include "period/spectral.h"

static const double PI = 3.14159265358979323846;

double bac_sample_flux(const bac_sample *s, double L)
{
    return s->Qz / PI / (L * L * L);
}

bac_status bac_period_finish_held(const bac_body *body, int K, const bac_sample *raw,
                                  const double *loads, bac_period *out, bac_err *err)
{
    out->S_x = out->S_z = out->S_M = NULL;
    out->forces = out->S_max_interface = 0;
    out->S_max = out->S_rms = out->t_S_max = out->S_N_max = 0.0;
    out->t = malloc((size_t)K * sizeof *out->t);
    out->P = malloc((size_t)K * sizeof *out->P);
    out->Q = malloc((size_t)K * sizeof *out->Q);
    out->F_anchor_x = malloc((size_t)K * sizeof *out->F_anchor_x);
    out->F_anchor_z = malloc((size_t)K * sizeof *out->F_anchor_z);
    out->T_anchor = malloc((size_t)K * sizeof *out->T_anchor);
    if (!out->t || !out->P || !out->Q || !out->F_anchor_x || !out->F_anchor_z ||
        !out->T_anchor)
        return bac_fail(err, BAC_ENOMEM, "period: out of memory for %d samples", K);
    const double L = bac_body_length(body), L2 = L * L, L3 = L2 * L;
    double Qm = 0.0, Pm = 0.0, Fmax = 0.0, Tmax = 0.0;
    for (int k = 0; k < K; k++) {
        const bac_sample *s = &raw[k];
        out->t[k] = (double)k / K;
        out->Q[k] = bac_sample_flux(s, L);
        out->P[k] = s->P / L3;
        out->F_anchor_x[k] = -s->Fx / L2;
        out->F_anchor_z[k] = -s->Fz / L2;
        out->T_anchor[k] = -s->Ty / L3;
        Qm += out->Q[k] / K;
        Pm += out->P[k] / K;
        Fmax = fmax(Fmax, hypot(out->F_anchor_x[k], out->F_anchor_z[k]));
        Tmax = fmax(Tmax, fabs(out->T_anchor[k]));
    }
    out->held = 1;
    out->Q_mean = Qm;
    out->Q_amplitude = bac_trig_absmax(K, out->Q, &out->t_Q_max);
    out->P_swim = Pm;
    out->epsilon = Pm > 0.0 ? Qm * Qm / Pm : 0.0; /* output units: mu = L_c = 1 */
    out->F_anchor_max = Fmax;
    out->T_anchor_max = Tmax;
    out->dtheta = 0.0;
    out->half_mirror = body->half_mirror;
    out->R_circle = NAN;
    out->e_z[0] = 0.0;
    out->e_z[1] = 1.0;
    out->scene = body->scene;
    out->layout = body->layout;
    out->samples = K;
    out->length = L;
    bac_status st;
    if (loads && (st = bac_period_interface_forces(body, K, loads, L, out, err)))
        return st;
    if (!(isfinite(Qm) && isfinite(Pm) && isfinite(out->Q_amplitude) && isfinite(Fmax) &&
          isfinite(Tmax))) {
        return bac_fail(err, BAC_ENUM, "period: non-finite pumping (Q_mean %g, P %g)", Qm, Pm);
    }
    return BAC_OK;
}
