/*
 * param.h: one row type for every setting a person gives by name, and the
 * one function that stores a text into a row's field (docs/hacking.md "one
 * table per command", after redis config.c).
 *
 * A scene parameter (src/model/scene.c's table, a kind's own rows), a
 * command's flag (the tables of src/cmd/cmd_*.c), the sliding data's flags
 * (src/io/sliding_file.h) and the keys of the library's API (src/api/api.c)
 * are all bac_param rows: a name, a type, an offset into some struct (the
 * scene, a command's settings, the sliding data's options), the range or
 * the words, the default and the help. bac_param_set parses a text into a
 * row's field at any base pointer and checks it with bac_param_check, so a
 * value out of range is said the same way wherever it was given:
 *   "nrods must be >= 2, got 1", "threads must be <= 1024, got 2000",
 *   "amplitude must be < 1 (neighbours would no longer overlap), got 1",
 *   "rod-model must be one of line|rings, got 'x'",
 *   "aspect: not a number: 'abc'".
 * The command line says it after the flag: "--nrods: nrods must be >= 2,
 * got 1" (src/cli/cli_opts.c). A CUSTOM row's parser (a syntax of its own:
 * --size WxH, --units, --scene FILE) writes the whole line itself.
 *
 * Also here, the value grammars every row shares: the strict number
 * parsers (one decimal grammar, the C locale), the shortest round-trip
 * form of a number, the word lists "a|b|c", and the waveform "k:c:p,...".
 *
 * Nothing here prints; errors come back in bac_err.
 */
#ifndef BAC_PARAM_H
#define BAC_PARAM_H

#include <stddef.h>

#include "core/bac_err.h"

/* A periodic waveform g(s) = sum_j c_j sin(2 pi k_j s + p_j) of at most
 * BAC_WAVEFORM_MAX harmonics (docs/model.md section 9); phases p_j in degrees.
 * The scene's text "k:c:p,..." (bac_waveform_parse); the default, the pure
 * sine, is "1:1:0". */
#define BAC_WAVEFORM_MAX 8

typedef struct {
    int n;
    int k[BAC_WAVEFORM_MAX];
    double c[BAC_WAVEFORM_MAX], p[BAC_WAVEFORM_MAX];
} bac_waveform;

/* Parse "k:c:p,..." (harmonic k an integer in 1..64, relative amplitude c
 * and phase p in degrees finite numbers; at most BAC_WAVEFORM_MAX terms, no
 * harmonic twice, not every c zero) into *w. BAC_EINPUT naming the term. */
bac_status bac_waveform_parse(const char *text, bac_waveform *w, bac_err *err);
/* The rules of bac_waveform_parse for a waveform filled by hand. */
bac_status bac_waveform_check(const bac_waveform *w, bac_err *err);
/* The text of w ("1:1:0,2:0.3:45"), shortest round-tripping numbers. */
void bac_waveform_format(const bac_waveform *w, char *buf, size_t cap);
/* Whether w is the pure sine "1:1:0". */
int bac_waveform_is_sine(const bac_waveform *w);

typedef enum {
    BAC_PARAM_INT,      /* int within [min, max]; with choices: the index of a word */
    BAC_PARAM_DOUBLE,   /* double within min..max (min_open, max_open exclude an end) */
    BAC_PARAM_WAVEFORM, /* bac_waveform, its text "k:c:p,..." */
    BAC_PARAM_FLAG,     /* no value: the int field becomes 1 */
    BAC_PARAM_STR,      /* const char *: the text as given (the caller's storage) */
    BAC_PARAM_CUSTOM,   /* parse(): a syntax of the row's own (--size WxH, --shard K/M) */
    BAC_PARAM_HELP,     /* the command line's --help: the command prints it, exits 0 */
    BAC_PARAM_VERSION   /* --version: "bacillaria VERSION", exit 0 */
} bac_param_type;

/* A row that chooses a kind (body, sliding-law, wall): the own rows of the
 * kinds it chooses among follow it in the table (bac_params). */
typedef enum {
    BAC_PARAM_SELECTS_NONE = 0,
    BAC_PARAM_SELECTS_BODY,     /* the registry's body kinds */
    BAC_PARAM_SELECTS_LAW,      /* the registry's sliding laws */
    BAC_PARAM_SELECTS_WALL_FORM /* the body kinds' above_wall forms */
} bac_param_selects;

/* A CUSTOM row's parser: store text's value in *field, or return
 * BAC_EINPUT with the whole one-line message in err. */
typedef bac_status (*bac_param_parse_fn)(const char *text, void *field, bac_err *err);

/* One row. A table of them ends with a row whose name is NULL (a command's
 * flags, the sliding data's) or has a count (bac_params). The scene's
 * common rows are scene.c's, with offsets into bac_scene; a kind's own
 * rows (kinds.h: own) are written with offsets into its own struct of
 * parameters, and the table built from them carries offsets into the
 * scene (into bac_scene.kinds), so every reader of the table (flags, scene
 * files, Python, the explorer) treats both alike. */
typedef struct bac_param {
    const char *name;     /* long flag and scene-file key, e.g. "blobs-per-rod" */
    const char *metavar;  /* the value in --help ("N", "DIR"); NULL: none, or the words */
    const char *unit;     /* e.g. "h", "1", "L_r" (scene rows) */
    bac_param_type type;
    double min, max;      /* allowed closed range [min, max] ... */
    int min_open;         /* ... except min excluded when set (e.g. aspect > 0) */
    int max_open;         /* ... max excluded when set (e.g. amplitude < 1) */
    double def;           /* scene rows: the default; for layout params 0 means "auto" */
    int auto_allowed;     /* default is "auto" (layout parameters) */
    const char *help;     /* scene rows one line; command rows lines separated by '\n',
                             NULL: not listed */
    const char *why_range;/* said at an excluded end the value passes, may be NULL */
    size_t offset;        /* offsetof(the base struct, field) */
    const char *choices;  /* int rows named by words, "line|rings"; else NULL */
    const char *def_text; /* the default as text: a waveform's ("1:1:0"); a command's
                             row's, parsed into the field before argv is read and shown
                             in --help (NULL: the field's initial value) */
    const char *bare;     /* the value of the flag given alone (--wall: "on"), or NULL:
                             a value is required */
    int quiet;            /* left out of records (summary.json's scene, sweep.json)
                             while at its default: parameters added later, so that
                             the records of scenes without them stay as they were */
    bac_param_selects selects; /* a row that chooses a kind, else 0 */
    bac_param_parse_fn parse;  /* CUSTOM */
    int optional;         /* with bare: the value may also be the next word
                             (--table FILE as well as --table=FILE) */
    const char *group;    /* a heading in --help before this row, e.g. "solver" */
    const char *why;      /* said after the bound at either end, e.g. "(in T)" */
    const struct bac_row_set *set; /* the scene's common table only: this place
                             shows the row of that name of a shared set (below) */
} bac_param;

/* A set of scene rows that several kinds read (the rods' aspect and model,
 * src/model/rod.c; the sliding amplitude and law, src/model/sliding.c):
 * its rows' offsets are into a struct of size bytes of its own, which every
 * scene holds as one block of bac_scene.kinds, as it holds a kind's own
 * rows. The common table (src/model/scene.c) says where each of its rows
 * appears, so the table's order is the common table's. */
typedef struct bac_row_set {
    const bac_param *rows; /* ended by a row whose name is NULL */
    size_t size;
} bac_row_set;

/* Parse text as the value of row p and store it at base + p->offset (text
 * NULL: the row's bare value, for a flag given alone). INT and DOUBLE rows
 * take one number (strictly, bac_parse_int / bac_parse_double) checked by
 * bac_param_check, or the word "auto" where auto_allowed (stored as 0);
 * rows with choices one of their words (blanks around it allowed); FLAG
 * sets 1; STR keeps the text pointer; CUSTOM calls parse; HELP and
 * VERSION store nothing. BAC_EINPUT names the row: "nrods must be >= 2,
 * got 1", "rod-model must be one of line|rings, got 'x'". */
bac_status bac_param_set(const bac_param *p, void *base, const char *text, bac_err *err);

/* The one range check of a number row: BAC_OK when v lies in p's range,
 * else "NAME must be OP BOUND[ WHY][ (WHY_RANGE)], got V" (an int's V as
 * an int). */
bac_status bac_param_check(const bac_param *p, double v, bac_err *err);

/* The row called name in rows (ended by a NULL name), '_' in name
 * standing for '-'; NULL if none. */
const bac_param *bac_param_in(const bac_param *rows, const char *name);
/* name == want, where '_' in name stands for '-'. */
int bac_param_name_is(const char *name, const char *want);

/* Word n (from 0) of a choice list "a|b|c" into buf (the last word for an
 * n past the end): what an int parameter with choices, or any option of
 * words, stores as n. Returns buf. */
const char *bac_choice_word(const char *choices, int n, char *buf, size_t cap);

/* Shortest "%.*g" of v that reads back as v (15 digits usually do), in
 * the C locale. The one form of every number a person sets (a flag, a
 * scene file's key, an explorer slider) wherever it is printed: frame
 * captions, summary.json's scene record, the explorer's text, the
 * reproducing command (bac_scene_flags). Returns buf. */
const char *bac_format_double(char buf[32], double v);

/* Strict number parsers: the whole text must be one finite number
 * (leading/trailing blanks allowed). what names the value in the message. */
bac_status bac_parse_double(const char *text, const char *what, double *out,
                            bac_err *err);
bac_status bac_parse_int(const char *text, const char *what, int *out,
                         bac_err *err);

#endif
