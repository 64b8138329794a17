/*
 * units.h: the summary in SI units, beside the non-dimensional one
 * (`bacillaria run --units "mu=1e-3,h=6e-6,period=20"`, issue 11).
 *
 * The model computes in the units of docs/model.md section 1: lengths in
 * L_c = N h (bac_period.length is L_c in h), times in the sliding period T,
 * forces in mu L_c^2/T. Given the viscosity mu (Pa s), the cell height h
 * (the rod diameter, m) and the period T (s), each output unit is a number
 * of SI units:
 *
 *   length   L_c = N h                 m
 *   velocity L_c / T                   m/s
 *   rate     1 / T                     1/s    (Omega)
 *   force    mu L_c^2 / T              N
 *   moment   mu L_c^3 / T              N m
 *   power    mu L_c^3 / T^2            W
 *
 * and an SI value is the non-dimensional one times its unit (angles stay in
 * radians). This module parses the --units text and makes those factors;
 * it does not print (src/cli does) and holds no state.
 */
#ifndef BAC_UNITS_H
#define BAC_UNITS_H

#include "core/bac_err.h"
#include "period/quantity.h"

/* What the user gives: all three positive and finite. */
typedef struct {
    double mu;     /* viscosity, Pa s (water at 20 C: 1.0e-3) */
    double h;      /* cell height = rod diameter, m */
    double period; /* sliding period T, s */
} bac_units;

/* bac_si_scale, the SI value of one output unit: period/quantity.h. */

/* Parse "mu=VALUE,h=VALUE,period=VALUE" (keys in any order, each exactly
 * once, blanks around keys and values allowed) into *out. On bad text
 * BAC_EINPUT and one line in err naming what (e.g. "--units"), and the key
 * or value at fault; *out is then unchanged. */
bac_status bac_units_parse(const char *text, const char *what, bac_units *out,
                           bac_err *err);

/* The SI factors for units u and a length scale of length_h cell heights
 * (bac_period.length: N for the colony and for the flagellum). */
bac_si_scale bac_units_scale(const bac_units *u, double length_h);

#endif
