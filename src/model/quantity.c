/*
 * quantity.c: the rows of quantity.h. Units as docs/model.md section 1
 * defines them: L_c = N h (for the flagellum its length), T the sliding
 * period, mu the viscosity; forces mu L_c^2/T, moments mu L_c^3/T, power
 * mu L_c^3/T^2, the anchored colony's flux L_c^3/T (docs/model.md section
 * 10). Aliases are the text summary's short names (Q_amp, F_anchor, ...) and
 * the figures' names for the same numbers, as they read once gnuplot's
 * markup is taken off ({/Symbol W} is Omega, U_{swim} is U_swim).
 */
#include "model/quantity.h"

#include <string.h>

static const bac_quantity rows[] = {
    /* the free colony's period (summary.json, the text summary) */
    {"U_swim", "L_c/T", "m/s", "|U_swim|", "mean swimming speed along the mean axis e_z'"},
    {"U_x", "L_c/T", "m/s", "", "mean velocity across the mean frame"},
    {"U1_swim", "L_c/T", "m/s", "U1", "swimming speed with the rotation suppressed"},
    {"U2_swim", "L_c/T", "m/s", "", "the part of U_swim that comes from the rotation"},
    {"Omega_max", "1/T", "1/s", "", "largest |Omega(t)| over the period"},
    {"P_swim", "mu L_c^3/T^2", "W", "", "mean power the colony spends"},
    {"P_pull", "mu L_c^3/T^2", "W", "", "power to pull the rigid colony at U_swim"},
    {"eta", "1", "1", "eta_max", "swimming efficiency P_pull / P_swim"},
    {"dtheta", "rad", "rad", "", "net rotation a period"},
    {"R_circle", "L_c", "m", "", "radius of the circle a turning colony runs on"},
    {"S_max", "mu L_c^2/T", "N", "", "largest sliding force between neighbouring cells"},
    {"S_rms", "mu L_c^2/T", "N", "", "rms sliding force between neighbouring cells"},
    {"t_S_max", "T", "s", "", "when S_max is reached"},
    {"t_Omega_max", "T", "s", "", "when Omega_max is reached"},
    {"wall_seconds", "s", "s", "wall", "wall time of the period computation"},
    /* the anchored colony's period */
    {"Q_mean", "L_c^3/T", "m^3/s", "<Q>;|<Q>|;|Q_mean|", "net pumping along +x"},
    {"Q_amplitude", "L_c^3/T", "m^3/s", "Q_amp", "largest |Q(t)|"},
    {"t_Q_max", "T", "s", "", "when |Q(t)| is largest"},
    {"epsilon", "1", "1", "", "pumping efficiency mu Q_mean^2 / (P_swim L_c^3)"},
    {"F_anchor_max", "mu L_c^2/T", "N", "F_anchor", "largest |force| the anchor holds"},
    {"T_anchor_max", "mu L_c^3/T", "N m", "", "largest |torque| the anchor holds, about e_y"},
    /* timeseries.csv, the free colony */
    {"t", "T", "s", "t/T", "time"},
    {"U'_x", "L_c/T", "m/s", "U'_z;U_x';U_z'", "colony velocity in the body frame"},
    {"Omega", "1/T", "1/s", "Omega(t)", "rotation rate about e_y"},
    {"theta", "rad", "rad", "", "orientation angle"},
    {"com_x", "L_c", "m", "com_z;x;z", "centre of mass in the lab frame"},
    {"U1'_x", "L_c/T", "m/s", "U1'_z", "rotation-suppressed velocity, body frame"},
    {"M_UOmega_x", "L_c", "m", "M_UOmega_z;M_UOmega,x;M_UOmega,z",
     "coupling -(R^FU)^-1 R^FOmega, body frame"},
    {"gamma_dot", "1/T", "1/s", "<dgamma/dt>(t);<dgamma/dt>", "mean shear of the colony"},
    {"P", "mu L_c^3/T^2", "W", "P(t)", "dissipated power"},
    /* timeseries.csv, the anchored colony */
    {"Q", "L_c^3/T", "m^3/s", "Q(t)", "flux through any half-plane x = X"},
    {"F_anchor_x", "mu L_c^2/T", "N", "F_anchor_z", "force the anchor holds"},
    {"T_anchor", "mu L_c^3/T", "N m", "", "torque the anchor holds, about e_y"},
    /* forces.csv */
    {"S_x", "mu L_c^2/T", "N", "S_z;S_n,x;S_n,z", "force rod n+1 exerts on rod n"},
    {"M", "mu L_c^3/T", "N m", "", "moment between neighbouring cells"},
    /* the sliding itself (sliding files, the gait figures) */
    {"L_n", "L_r", "m", "L_n(t)", "sliding displacement of interface n"},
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

const char *bac_quantity_unit(const char *name)
{
    const bac_quantity *q = bac_quantity_find(name);
    return q ? q->unit : NULL;
}
