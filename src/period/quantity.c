/*
 * quantity.c: the rows of quantity.h. Units as docs/model.md section 1
 * defines them: L_c = N h (for the flagellum its length), T the sliding
 * period, mu the viscosity; forces mu L_c^2/T, moments mu L_c^3/T, power
 * mu L_c^3/T^2, the anchored colony's flux L_c^3/T (docs/model.md section
 * 10). Aliases are the text summary's short names (Q_amp, F_anchor, ...) and
 * the figures' names for the same numbers, as they read once gnuplot's
 * markup is taken off ({/Symbol W} is Omega, U_{swim} is U_swim).
 */
#include "period/quantity.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "period/period.h"

/* The free body's summary numbers and why each is 0 when it is. */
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

enum {
    FREE = BAC_IN_FREE,
    SI = BAC_IN_SI,
    FORCES = BAC_IN_FORCES,
    SWEEP = BAC_IN_SWEEP,
    TURN = BAC_IN_SWEEP_TURN
};

static const bac_quantity rows[] = {
    /* the free colony's period: summary.json in this order, the text summary */
    {"U_swim", "L_c/T", "m/s", "|U_swim|", "mean swimming speed along the mean axis e_z'",
     .value = u_swim, .zero_by = u_swim_zero, .in = SWEEP | FREE | SI},
    {"U_x", "L_c/T", "m/s", "", "mean velocity across the mean frame", .value = u_x,
     .zero_by = u_x_zero, .in = SWEEP | FREE | SI},
    {"U1_swim", "L_c/T", "m/s", "U1", "swimming speed with the rotation suppressed",
     .value = u1_swim, .zero_by = u1_zero, .in = SWEEP | FREE | SI},
    {"U2_swim", "L_c/T", "m/s", "", "the part of U_swim that comes from the rotation",
     .value = u2_swim, .zero_by = u2_zero, .in = SWEEP | FREE | SI},
    {"eta", "1", "1", "eta_max", "swimming efficiency P_pull / P_swim", .value = eta,
     .zero_by = eta_zero, .in = SWEEP | FREE},
    {"P_swim", "mu L_c^3/T^2", "W", "", "mean power the colony spends", .value = p_swim,
     .in = SWEEP | FREE | SI},
    {"P_pull", "mu L_c^3/T^2", "W", "", "power to pull the rigid colony at U_swim",
     .value = p_pull, .zero_by = eta_zero, .in = SWEEP | FREE | SI},
    {"P_cell", "mu L_c^3/T^2", "W", "", "mean power a cell spends, P_swim / N", .value = p_cell,
     .in = FREE | SI | BAC_IN_NULLABLE},
    {"Omega_max", "1/T", "1/s", "", "largest |Omega(t)| over the period", .value = omega_max,
     .in = SWEEP | FREE | SI},
    {"dtheta", "rad", "rad", "", "net rotation a period", .value = dtheta,
     .zero_by = dtheta_zero, .in = TURN | FREE | SI},
    {"R_circle", "L_c", "m", "", "radius of the circle a turning colony runs on",
     .value = r_circle, .in = TURN | FREE | SI | BAC_IN_NULLABLE},
    {"S_max", "mu L_c^2/T", "N", "", "largest sliding force between neighbouring cells",
     .value = s_max, .in = FREE | SI | FORCES},
    {"S_rms", "mu L_c^2/T", "N", "", "rms sliding force between neighbouring cells",
     .value = s_rms, .in = FREE | SI | FORCES},
    {"S_max_interface", "1", "1", "", "the interface where S_max is reached",
     .value = s_max_interface, .in = FREE | FORCES | BAC_IN_INTEGER},
    {"t_S_max", "T", "s", "", "when S_max is reached", .value = t_s_max, .in = FREE | FORCES},
    {"t_Omega_max", "T", "s", "", "when Omega_max is reached", NULL, NULL, 0},
    {"wall_seconds", "s", "s", "wall", "wall time of the period computation", NULL, NULL, 0},
    /* the anchored colony's period */
    {"Q_mean", "L_c^3/T", "m^3/s", "<Q>;|<Q>|;|Q_mean|", "net pumping along +x", NULL, NULL, 0},
    {"Q_amplitude", "L_c^3/T", "m^3/s", "Q_amp", "largest |Q(t)|", NULL, NULL, 0},
    {"t_Q_max", "T", "s", "", "when |Q(t)| is largest", NULL, NULL, 0},
    {"epsilon", "1", "1", "", "pumping efficiency mu Q_mean^2 / (P_swim L_c^3)", NULL, NULL, 0},
    {"F_anchor_max", "mu L_c^2/T", "N", "F_anchor",
     "largest |force| the anchor holds", NULL, NULL, 0},
    {"T_anchor_max", "mu L_c^3/T", "N m", "",
     "largest |torque| the anchor holds, about e_y", NULL, NULL, 0},
    /* timeseries.csv, the free colony */
    {"t", "T", "s", "t/T", "time", NULL, NULL, 0},
    {"U'_x", "L_c/T", "m/s", "U'_z;U_x';U_z'", "colony velocity in the body frame", NULL, NULL, 0},
    {"Omega", "1/T", "1/s", "Omega(t)", "rotation rate about e_y", NULL, NULL, 0},
    {"theta", "rad", "rad", "", "orientation angle", NULL, NULL, 0},
    {"com_x", "L_c", "m", "com_z;x;z", "centre of mass in the lab frame", NULL, NULL, 0},
    {"U1'_x", "L_c/T", "m/s", "U1'_z", "rotation-suppressed velocity, body frame", NULL, NULL, 0},
    {"M_UOmega_x", "L_c", "m", "M_UOmega_z;M_UOmega,x;M_UOmega,z",
     "coupling -(R^FU)^-1 R^FOmega, body frame", NULL, NULL, 0},
    {"gamma_dot", "1/T", "1/s", "<dgamma/dt>(t);<dgamma/dt>",
     "mean shear of the colony", NULL, NULL, 0},
    {"P", "mu L_c^3/T^2", "W", "P(t)", "dissipated power", NULL, NULL, 0},
    /* timeseries.csv, the anchored colony */
    {"Q", "L_c^3/T", "m^3/s", "Q(t)", "flux through any half-plane x = X", NULL, NULL, 0},
    {"F_anchor_x", "mu L_c^2/T", "N", "F_anchor_z", "force the anchor holds", NULL, NULL, 0},
    {"T_anchor", "mu L_c^3/T", "N m", "", "torque the anchor holds, about e_y", NULL, NULL, 0},
    /* forces.csv */
    {"S_x", "mu L_c^2/T", "N", "S_z;S_n,x;S_n,z", "force rod n+1 exerts on rod n", NULL, NULL, 0},
    {"M", "mu L_c^3/T", "N m", "", "moment between neighbouring cells", NULL, NULL, 0},
    /* the sliding itself (sliding files, the gait figures) */
    {"L_n", "L_r", "m", "L_n(t)", "sliding displacement of interface n", NULL, NULL, 0},
};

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

const char *bac_quantity_unit(const char *name)
{
    const bac_quantity *q = bac_quantity_find(name);
    return q ? q->unit : NULL;
}
