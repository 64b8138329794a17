/*
 * quantity.c: the rows of quantity.h. Units as docs/model.md section 1
 * defines them: L_c = N h (for the flagellum its length), T the sliding
 * period, mu the viscosity; forces mu L_c^2/T, moments mu L_c^3/T, power
 * mu L_c^3/T^2, the anchored colony's flux L_c^3/T (docs/model.md section
 * 10). Aliases are the text summary's short names (Q_amp, F_anchor, ...) and
 * the figures' names for the same numbers, as they read once gnuplot's
 * markup is taken off ({/Symbol W} is Omega, U_{swim} is U_swim). A row's
 * LINE is its line in `bacillaria run`'s text summary (bac_quantity_text):
 * the free body's and the held body's lines share one numbering.
 */
#include "period/quantity.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/body.h"
#include "period/period.h"

/* The summary numbers and why each is 0 when it is. */
#define GET(name, expr)                                                      \
    static double name(const bac_period *p) { return (expr); }
GET(u_swim, p->U_swim)
GET(u_x, p->U_x)
GET(u1_swim, p->U1_swim)
GET(u2_swim, p->U2_swim)
GET(eta, p->eta)
GET(p_swim, p->P_swim)
GET(p_pull, p->P_pull)
GET(p_cell, p->forces ? p->P_swim / p->scene.nrods : NAN) /* a body of rods: its cells */
GET(omega_max, p->Omega_max)
GET(dtheta, p->dtheta)
GET(r_circle, p->R_circle)
GET(s_max, p->S_max)
GET(s_rms, p->S_rms)
GET(s_max_interface, p->S_max_interface)
GET(t_s_max, p->t_S_max)
GET(wall_seconds, p->wall_seconds)
/* the peak of the colony's mean shear (docs/model.md section 5), of the
 * samples' trigonometric interpolant; a body without rods has none */
GET(gamma_dot_max, p->forces ? bac_trig_absmax(p->samples, p->gamma_dot, NULL) : NAN)
GET(q_mean, p->Q_mean) /* the held body's */
GET(q_amplitude, p->Q_amplitude)
GET(t_q_max, p->t_Q_max)
GET(epsilon, p->epsilon)
GET(f_anchor_max, p->F_anchor_max)
GET(t_anchor_max, p->T_anchor_max)
#undef GET

static const char *why(int mirror, int roundoff)
{
    return mirror ? BAC_ZERO_BY_MIRROR : roundoff ? BAC_ZERO_BY_ROUNDOFF : NULL;
}
static const char *u_swim_zero(const bac_period *p) { return why(0, p->U_swim_roundoff); }
static const char *u_x_zero(const bac_period *p) { return why(p->half_mirror, p->U_x_roundoff); }
static const char *u1_zero(const bac_period *p) { return why(0, p->U1_swim_roundoff); }
static const char *u2_zero(const bac_period *p) { return why(0, p->U2_swim_roundoff); }
static const char *eta_zero(const bac_period *p) { return why(0, p->eta_roundoff); }
static const char *dtheta_zero(const bac_period *p)
{
    return why(p->half_mirror, p->dtheta_roundoff);
}
static const char *mirror_zero(const bac_period *p) { return why(p->half_mirror, 0); }
/* The text's reasons where they differ from summary.json's: the text
 * prints U_x's and dtheta's computed round-off under the mirror (U_x's
 * note says "0 by symmetry" instead), and U_x's round-off only on a
 * turning path. */
static const char *u_x_said_zero(const bac_period *p)
{
    return why(0, p->U_x_roundoff && p->dtheta != 0.0);
}
static const char *dtheta_said_zero(const bac_period *p) { return why(0, p->dtheta_roundoff); }

/* The text summary's notes that depend on the period (bac_quantity_text). */
static void u_swim_note(const bac_period *p, const bac_si_scale *si, char *buf, size_t cap)
{
    const bac_scene *s = &p->scene;
    const bac_body_kind *kind = bac_scene_body_kind(s);
    const bac_sliding_kind *law = bac_sliding_kind_at(bac_sliding_of(s)->sliding_law);
    /* what U_swim's sign means: along -e_z or +e_z, and for a travelling
     * wave of the sliding law (N_lambda != 0: the wave travels towards
     * -e_z when N_lambda > 0, rod n's phase leading rod n+1's) backward,
     * with the wave, or forward, against it */
    int wave = bac_body_kind_uses(kind,
                                  "sliding-law") && !bac_sliding_of(s)->sliding_table && law &&
               bac_body_kind_uses(kind, "nlambda") && s->nlambda != 0.0;
    const char *dir = p->U_swim < 0 ? "along -e_z" : "along +e_z";
    int with = (p->U_swim < 0) == (s->nlambda > 0);
    if (si)
        snprintf(buf, cap, "%s", "");
    else if (p->U_swim_roundoff)
        snprintf(buf, cap, "(no net motion: |U_swim| %.2g is below %g of the largest sample "
                 "velocity)", fabs(p->U_swim), BAC_ROUNDOFF_REL);
    else if (p->U_swim == 0.0)
        snprintf(buf, cap, "(no net motion)");
    else if (!wave)
        snprintf(buf, cap, "(%s)", dir);
    else
        snprintf(buf, cap, "(%s: %s)", dir, with ? "backward, the way the wave goes"
                                                 : "forward, against the wave");
}
static void u_x_note(const bac_period *p, const bac_si_scale *si, char *buf, size_t cap)
{
    if (si)
        snprintf(buf, cap, "%s", "");
    else
        snprintf(buf, cap, "(across the mean frame%s)", p->dtheta == 0.0 ? "; 0 by symmetry" : "");
}
static void omega_max_note(const bac_period *p, const bac_si_scale *si, char *buf, size_t cap)
{
    if (si)
        snprintf(buf, cap, "%s", "");
    else
        snprintf(buf, cap, "(at t = %.6f T)", p->t_Omega_max);
}
static void dtheta_note(const bac_period *p, const bac_si_scale *si, char *buf, size_t cap)
{
    if (isfinite(p->R_circle) && !p->dtheta_roundoff)
        snprintf(buf, cap, "(a circle of radius %.6g %s)",
                 si ? p->R_circle * si->length : p->R_circle, si ? "m" : "L_c");
    else
        snprintf(buf, cap, "(a straight path)");
}
static void s_max_note(const bac_period *p, const bac_si_scale *si, char *buf, size_t cap)
{
    if (si)
        snprintf(buf, cap, "(rms %.4e N)", p->S_rms * si->force);
    else
        snprintf(buf, cap, "(sliding force, interface %d at t = %g T; rms %.4e)",
                 p->S_max_interface, p->t_S_max, p->S_rms);
}
static void q_amp_note(const bac_period *p, const bac_si_scale *si, char *buf, size_t cap)
{
    if (si)
        snprintf(buf, cap, "%s", "");
    else
        snprintf(buf, cap, "(max |Q(t)|, at t = %.6f T)", p->t_Q_max);
}

enum {
    FREE = BAC_IN_FREE,
    HELD = BAC_IN_HELD,
    SI = BAC_IN_SI,
    FORCES = BAC_IN_FORCES,
    SWEEP = BAC_IN_SWEEP,
    TURN = BAC_IN_SWEEP_TURN,
    TXT_SI = BAC_TEXT_SI
};

/* Text lines: the free body's and the held body's in one order. */
#define LINE(n, ...) .text = {.line = (n), __VA_ARGS__}

static const bac_quantity rows[] = {
    /* the summaries' numbers: summary.json in this order (the free body's
     * rows FREE, the held body's HELD), the text summary in LINE's */
    {"U_swim", "L_c/T", "m/s", "|U_swim|", "mean swimming speed along the mean axis e_z'",
     .value = u_swim, .zero_by = u_swim_zero, .in = SWEEP | FREE | SI,
     LINE(1, .note = u_swim_note, .flags = TXT_SI)},
    {"U_x", "L_c/T", "m/s", "", "mean velocity across the mean frame", .value = u_x,
     .zero_by = u_x_zero, .in = SWEEP | FREE | SI,
     LINE(4, .note = u_x_note, .zero_by = u_x_said_zero, .flags = TXT_SI)},
    {"U1_swim", "L_c/T", "m/s", "U1", "swimming speed with the rotation suppressed",
     .value = u1_swim, .zero_by = u1_zero, .in = SWEEP | FREE | SI,
     LINE(2, .remark = "(rotation suppressed)", .flags = TXT_SI)},
    {"U2_swim", "L_c/T", "m/s", "", "the part of U_swim that comes from the rotation",
     .value = u2_swim, .zero_by = u2_zero, .in = SWEEP | FREE | SI,
     LINE(3, .remark = "(from the rotation)", .flags = TXT_SI)},
    {"eta", "1", "1", "eta_max", "swimming efficiency P_pull / P_swim", .value = eta,
     .zero_by = eta_zero, .in = SWEEP | FREE, LINE(10, .unit = "")},
    {"Q_mean", "L_c^3/T", "m^3/s", "<Q>;|<Q>|;|Q_mean|", "net pumping along +x",
     .value = q_mean, .zero_by = mirror_zero, .in = HELD | SI,
     LINE(6, .remark = "(net pumping along +x; the flux through any x = X)", .flags = TXT_SI)},
    {"Q_amplitude", "L_c^3/T", "m^3/s", "Q_amp", "largest |Q(t)|", .value = q_amplitude,
     .in = HELD | SI, LINE(7, .label = "Q_amp", .note = q_amp_note, .flags = TXT_SI)},
    {"t_Q_max", "T", "s", "", "when |Q(t)| is largest", .value = t_q_max, .in = HELD},
    {"P_swim", "mu L_c^3/T^2", "W", "", "mean power the colony spends", .value = p_swim,
     .in = SWEEP | FREE | HELD | SI, LINE(8, .flags = TXT_SI)},
    {"epsilon", "1", "1", "", "pumping efficiency mu Q_mean^2 / (P_swim L_c^3)",
     .value = epsilon, .zero_by = mirror_zero, .in = HELD,
     LINE(12, .unit = "", .remark = "(mu Q_mean^2 / (P_swim L_c^3))")},
    {"F_anchor_max", "mu L_c^2/T", "N", "F_anchor", "largest |force| the anchor holds",
     .value = f_anchor_max, .in = HELD | SI,
     LINE(13, .label = "F_anchor", .remark = "(largest |force| the anchor holds)",
          .flags = TXT_SI)},
    {"T_anchor_max", "mu L_c^3/T", "N m", "", "largest |torque| the anchor holds, about e_y",
     .value = t_anchor_max, .in = HELD | SI,
     LINE(14, .label = "T_anchor", .remark = "(largest |torque|, about the wall under rod 1)",
          .flags = TXT_SI)},
    {"P_pull", "mu L_c^3/T^2", "W", "", "power to pull the rigid colony at U_swim",
     .value = p_pull, .zero_by = eta_zero, .in = SWEEP | FREE | SI, LINE(9, .flags = TXT_SI)},
    {"P_cell", "mu L_c^3/T^2", "W", "", "mean power a cell spends, P_swim / N", .value = p_cell,
     .in = FREE | SI | BAC_IN_NULLABLE},
    {"Omega_max", "1/T", "1/s", "", "largest |Omega(t)| over the period", .value = omega_max,
     .in = SWEEP | FREE | SI, LINE(5, .note = omega_max_note, .flags = TXT_SI)},
    {"gamma_dot_max", "1/T", "1/s", "", "largest |gamma_dot(t)|, the peak mean shear",
     .value = gamma_dot_max, .in = FREE | SI | BAC_IN_NULLABLE},
    {"dtheta", "rad", "rad", "", "net rotation a period", .value = dtheta,
     .zero_by = dtheta_zero, .in = TURN | FREE | SI,
     LINE(11, .unit = "rad a period", .si = "rad a period", .note = dtheta_note,
          .zero_by = dtheta_said_zero, .flags = TXT_SI)},
    {"R_circle", "L_c", "m", "", "radius of the circle a turning colony runs on",
     .value = r_circle, .in = TURN | FREE | SI | BAC_IN_NULLABLE},
    {"S_max", "mu L_c^2/T", "N", "", "largest sliding force between neighbouring cells",
     .value = s_max, .in = FREE | HELD | SI | FORCES,
     LINE(15, .note = s_max_note, .flags = TXT_SI)},
    {"S_rms", "mu L_c^2/T", "N", "", "rms sliding force between neighbouring cells",
     .value = s_rms, .in = FREE | HELD | SI | FORCES},
    {"S_max_interface", "1", "1", "", "the interface where S_max is reached",
     .value = s_max_interface, .in = FREE | HELD | FORCES | BAC_IN_INTEGER},
    {"t_S_max", "T", "s", "", "when S_max is reached", .value = t_s_max,
     .in = FREE | HELD | FORCES},
    {"t_Omega_max", "T", "s", "", "when Omega_max is reached", .in = 0},
    {"wall_seconds", "s", "s", "wall", "wall time of the period computation",
     .value = wall_seconds, LINE(16, .label = "wall", .fmt = "%.4f s", .unit = "",
                                 .flags = BAC_TEXT_LAST)},
    /* timeseries.csv, the free colony */
    {"t", "T", "s", "t/T", "time", .in = 0},
    {"U'_x", "L_c/T", "m/s", "U'_z;U_x';U_z'", "colony velocity in the body frame", .in = 0},
    {"Omega", "1/T", "1/s", "Omega(t)", "rotation rate about e_y", .in = 0},
    {"theta", "rad", "rad", "", "orientation angle", .in = 0},
    {"com_x", "L_c", "m", "com_z;x;z", "centre of mass in the lab frame", .in = 0},
    {"U1'_x", "L_c/T", "m/s", "U1'_z", "rotation-suppressed velocity, body frame", .in = 0},
    {"M_UOmega_x", "L_c", "m", "M_UOmega_z;M_UOmega,x;M_UOmega,z",
     "coupling -(R^FU)^-1 R^FOmega, body frame", .in = 0},
    {"gamma_dot", "1/T", "1/s", "<dgamma/dt>(t);<dgamma/dt>",
     "mean shear of the colony", .in = 0},
    {"P", "mu L_c^3/T^2", "W", "P(t)", "dissipated power", .in = 0},
    /* timeseries.csv, the anchored colony */
    {"Q", "L_c^3/T", "m^3/s", "Q(t)", "flux through any half-plane x = X", .in = 0},
    {"F_anchor_x", "mu L_c^2/T", "N", "F_anchor_z", "force the anchor holds", .in = 0},
    {"T_anchor", "mu L_c^3/T", "N m", "", "torque the anchor holds, about e_y", .in = 0},
    /* forces.csv */
    {"S_x", "mu L_c^2/T", "N", "S_z;S_n,x;S_n,z", "force rod n+1 exerts on rod n", .in = 0},
    {"M", "mu L_c^3/T", "N m", "", "moment between neighbouring cells", .in = 0},
    /* the sliding itself (sliding files, the gait figures) */
    {"L_n", "L_r", "m", "L_n(t)", "sliding displacement of interface n", .in = 0},
};
#undef LINE

const bac_quantity *bac_quantities(int *n)
{
    *n = (int)(sizeof rows / sizeof rows[0]);
    return rows;
}

/* Is name one of the ';'-separated words of list? */
static int in_list(const char *list, const char *name)
{
    size_t len = strlen(name);
    for (const char *p = list; *p;) {
        const char *end = strchr(p, ';');
        size_t w = end ? (size_t)(end - p) : strlen(p);
        if (w == len && strncmp(p, name, len) == 0)
            return 1;
        if (!end)
            break;
        p = end + 1;
    }
    return 0;
}

const bac_quantity *bac_quantity_at(int i)
{
    int n = (int)(sizeof rows / sizeof rows[0]);
    return i >= 0 && i < n ? &rows[i] : NULL;
}

const bac_quantity *bac_quantity_find(const char *name)
{
    int n;
    const bac_quantity *q = bac_quantities(&n);
    for (int i = 0; i < n; i++)
        if (strcmp(q[i].key, name) == 0)
            return &q[i];
    for (int i = 0; i < n; i++)
        if (in_list(q[i].aliases, name))
            return &q[i];
    return NULL;
}

int bac_quantity_absent(const bac_quantity *q, const bac_period *p, double v)
{
    return ((q->in & BAC_IN_FORCES) && !p->forces) ||
           ((q->in & BAC_IN_NULLABLE) && !isfinite(v));
}

void bac_quantity_keys(unsigned want, char *buf, size_t cap)
{
    size_t n = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < sizeof rows / sizeof rows[0] && n < cap; i++)
        if (rows[i].value && (rows[i].in & want) == want)
            n += (size_t)snprintf(buf + n, cap - n, ",%s", rows[i].key);
}

void bac_quantity_values(unsigned want, const bac_period *p, char *buf, size_t cap)
{
    size_t n = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < sizeof rows / sizeof rows[0] && n < cap; i++) {
        if (!rows[i].value || (rows[i].in & want) != want)
            continue;
        double v = rows[i].value(p);
        if (bac_quantity_absent(&rows[i], p, v))
            n += (size_t)snprintf(buf + n, cap - n, ",");
        else
            n += (size_t)snprintf(buf + n, cap - n, ",%.17g", v);
    }
}

const char *bac_quantity_label(const bac_quantity *q)
{
    return q->text.label ? q->text.label : q->key;
}

const char *bac_quantity_printed_unit(const bac_quantity *q, int si)
{
    if (si)
        return q->text.si ? q->text.si : q->si;
    return q->text.unit ? q->text.unit : q->unit;
}

const char *bac_quantity_unit(const char *name)
{
    const bac_quantity *q = bac_quantity_find(name);
    return q ? q->unit : NULL;
}
