/*
 * quantity.h: the one place that owns the unit of every reported number.
 *
 * Every quantity the program reports (the period summaries of the free and
 * the anchored colony, the columns of timeseries.csv, forces.csv and
 * path.csv) is one row: its key as summary.json and the CSV headers spell
 * it, its unit in the program's units (docs/model.md section 1: lengths
 * L_c = N h, times the sliding period T, viscosity mu; "1" for a pure
 * number), its SI unit (what --units converts it to), the other names the
 * same number goes by (the text summary's short names, the figures'
 * symbols after gnuplot's markup is stripped) and a line of meaning.
 *
 * The text summary, summary.json's `units`, the gnuplot figures' axes and
 * the docs' column tables are checked against these rows by
 * tests/test_quantities.c, so a label that says h^3/T for a number in
 * L_c^3/T (a factor N^3) fails a test. Nothing here prints; the strings are
 * static.
 */
#ifndef BAC_QUANTITY_H
#define BAC_QUANTITY_H

typedef struct {
    const char *key;     /* summary.json key or CSV column */
    const char *unit;    /* in the program's units; "1" for a pure number */
    const char *si;      /* its SI unit ("1" for a pure number) */
    const char *aliases; /* other names, separated by ";", or "" */
    const char *meaning;
} bac_quantity;

/* The rows, in no particular order; n set to their number. */
const bac_quantity *bac_quantities(int *n);

/* The row whose key or one of whose aliases is name exactly, or NULL. */
const bac_quantity *bac_quantity_find(const char *name);

/* The unit of the quantity named name (key or alias), or NULL. */
const char *bac_quantity_unit(const char *name);

#endif
