/*
 * cell_forces.h: the forces between cells of a period (docs/model.md
 * section 9.2) from the rods' loads on the fluid at each sample: S_x, S_z
 * and the moment S_M at every interface, their peak and rms, in output
 * units (mu L_c^2/T; moment mu L_c^3/T). Shared by the free and the held
 * period (period.c, period_held.c).
 */
#ifndef BAC_CELL_FORCES_H
#define BAC_CELL_FORCES_H

#include "model/body.h"
#include "period/period_types.h"

/* From K samples of loads (3 nrods each: F_x, F_z, T_y about the rod
 * centre), L = L_c in h: fills out's S_* arrays (owned by out) and peaks. */
bac_status bac_period_interface_forces(const bac_body *body, int K, const double *loads,
                                       double L, bac_period *out, bac_err *err);

#endif
