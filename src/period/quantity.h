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
 * A summary number's row also says how `bacillaria run`'s text summary
 * prints it (bac_quantity_text); summary.json, the text summary, the
 * sweep's columns and its resume check are written from the rows, and the
 * rows are checked against the docs' tables of outputs, the gnuplot
 * figures' axes and the Python module's result by tests/test_quantities.c
 * and python/tests/test_rows.py, so a label that says h^3/T for a number
 * in L_c^3/T (a factor N^3), or a row without its line in the docs, fails
 * a test. Nothing here prints; the strings are static.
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
    BAC_IN_SWEEP_TURN = 64, /* ... and of a sweep whose rows can turn, at its end */
    BAC_IN_HELD = 128    /* the held body's summary.json, in table order (BAC_IN_SI:
                            and its "si" object) */
};

/* The SI value of one output unit of a body whose length scale is L_c
 * (src/io/units.h makes it from the --units given). */
typedef struct {
    double length;   /* L_c, m */
    double velocity; /* L_c/T, m/s */
    double rate;     /* 1/T, 1/s */
    double force;    /* mu L_c^2/T, N */
    double moment;   /* mu L_c^3/T, N m */
    double power;    /* mu L_c^3/T^2, W */
    double flux;     /* L_c^3/T, m^3/s (the anchored colony's pumping) */
} bac_si_scale;

/* Where a text line is printed (bac_quantity_text.flags). */
enum {
    BAC_TEXT_SI = 1,  /* in the SI block too (--units) */
    BAC_TEXT_LAST = 2 /* after the SI block, for every body (the wall time) */
};

/* How a summary number reads in `bacillaria run`'s text summary: the line
 *   LABEL      VALUE  UNIT    NOTE      (LABEL padded to 11, UNIT to 7)
 * and in the SI block (BAC_TEXT_SI)
 *              LABEL     VALUE  SI_UNIT NOTE
 * VALUE "% .10e" (or fmt), or " 0 (WHY)" when zero_by (else the row's)
 * gives a reason; no UNIT nor NOTE when both are empty. A body prints the
 * lines of its summary (BAC_IN_FREE or BAC_IN_HELD) in the order of line,
 * a number absent for it (bac_quantity_absent) not at all. */
typedef struct {
    int line;           /* its place among the lines, from 1; 0: not printed */
    const char *label;  /* its name there (NULL: the key) */
    const char *unit;   /* the unit as printed (NULL: the row's; "": none) */
    const char *si;     /* in the SI block (NULL: the row's SI unit) */
    const char *fmt;    /* the value's format (NULL: "% .10e") */
    const char *remark; /* the note in the program's units, "(...)", or NULL */
    /* the note written to buf when it depends on the period (si: NULL in
     * the program's units, else the SI factors); NULL: remark alone */
    void (*note)(const bac_period *p, const bac_si_scale *si, char *buf, size_t cap);
    const char *(*zero_by)(const bac_period *p); /* NULL: the row's */
    unsigned flags;                               /* BAC_TEXT_* */
} bac_quantity_text;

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
    bac_quantity_text text; /* its line in the text summary (line 0: none) */
} bac_quantity;

/* The rows, in no particular order; n set to their number. */
const bac_quantity *bac_quantities(int *n);

/* Row i (0 <= i < bac_quantities' n), else NULL: for a caller that cannot
 * index the array (the Python module's tests, through ctypes). */
const bac_quantity *bac_quantity_at(int i);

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

/* How the text summary names q and its unit: its line's label (else the
 * key), and its printed unit (else the row's unit), the SI ones when si. */
const char *bac_quantity_label(const bac_quantity *q);
const char *bac_quantity_printed_unit(const bac_quantity *q, int si);

#endif
