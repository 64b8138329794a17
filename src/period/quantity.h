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

#include <stddef.h>

#include "period/period_types.h"

/* Where a summary number is reported (bac_quantity.in). */
enum {
    BAC_IN_FREE = 1,     /* the free body's summary.json, in table order */
    BAC_IN_SI = 2,       /* and its "si" object, as KEY_SIUNIT (m/s: _m_s) */
    BAC_IN_FORCES = 4,   /* a force between cells: null for a body without rods */
    BAC_IN_NULLABLE = 8, /* null when not finite (R_circle of a straight path) */
    BAC_IN_INTEGER = 16, /* an integer (an interface's index) */
    BAC_IN_SWEEP = 32,   /* a column of a free body's sweep.csv, in table order */
    BAC_IN_SWEEP_TURN = 64 /* ... and of a sweep whose rows can turn, at its end */
};

typedef struct {
    const char *key;     /* summary.json key or CSV column */
    const char *unit;    /* in the program's units; "1" for a pure number */
    const char *si;      /* its SI unit ("1" for a pure number) */
    const char *aliases; /* other names, separated by ";", or "" */
    const char *meaning;
    /* A number of a period's summary (NULL for a time series' column): its
     * value in the program's units, why it is 0 when it is (NULL, or a
     * function giving NULL for a number, else "mirror symmetry" or
     * "round-off": period.h; summary.json's KEY_zero_by), and where it is
     * reported (BAC_IN_*). The summary's writers read these rows, so a new
     * result is one row here (docs/hacking.md). */
    double (*value)(const bac_period *p);
    const char *(*zero_by)(const bac_period *p);
    unsigned in;
} bac_quantity;

/* The rows, in no particular order; n set to their number. */
const bac_quantity *bac_quantities(int *n);

/* The row whose key or one of whose aliases is name exactly, or NULL. */
const bac_quantity *bac_quantity_find(const char *name);

/* Whether row q's number is absent for the period p, reported as null (an
 * empty CSV field): a force between cells of a body without rods
 * (BAC_IN_FORCES), a nullable one that is not finite (BAC_IN_NULLABLE). */
int bac_quantity_absent(const bac_quantity *q, const bac_period *p, double v);

/* The keys of the rows reported in all of the places want (BAC_IN_*), in
 * table order, each after a comma (",U_swim,U_x"): a CSV header's part. */
void bac_quantity_keys(unsigned want, char *buf, size_t cap);

/* Their values for the period p, each after a comma as %.17g (a nullable
 * one that is not finite: empty): the same CSV row's part. */
void bac_quantity_values(unsigned want, const bac_period *p, char *buf, size_t cap);

/* The unit of the quantity named name (key or alias), or NULL. */
const char *bac_quantity_unit(const char *name);

#endif
