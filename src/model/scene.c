/*
 * scene.c: the scene parameter table and the
 * provisional blob layout rule (docs/model.md sections 1 and 2).
 *
 * What it does
 *   - bac_params(): the one table of scene parameters (name = long CLI flag =
 *     scene-file key, metavar, unit, range, default, help). The CLI, the
 *     scene-file reader and the TUI all read it; nothing else hard-codes a
 *     range. It is built once from the common rows below and the kinds'
 *     own rows (kinds.h: own), each kind's after the row that chooses it,
 *     then the kernels' and the constraints' own rows (core/mobility.h,
 *     core/constraint.h), their offsets moved into the kind's block of
 *     bac_scene.kinds. Building it fixes every one of those registries.
 *   - bac_scene_set(): parse one value (strictly: the whole text must be one
 *     finite number, an int for int parameters), check its range, store it
 *     through the table's offset.
 *   - bac_scene_layout(): re-check every parameter (a library user may fill
 *     a bac_scene by hand), then resolve the blob layout.
 *
 * What it does not do: no printing, no files (src/io/scene_file.c reads scene
 * files), no geometry (the colony positions live in the gait/solver code).
 *
 * Units: aspect = L_r / h; the blob layout (radius a, spacing s) is in units
 * of the rod diameter h; amplitude = A / L_r; nlambda is dimensionless.
 *
 * "auto" layout parameters. blobs-per-rod, blob-radius and blob-spacing
 * default to 0 in the struct, meaning "auto". bac_scene_set() accepts the
 * text "auto" for them (so "--blob-radius auto" undoes an earlier setting)
 * but rejects the value 0 like any other value out of range;
 * any other value must lie in the table's range.
 *
 * Blob layout: bac_scene_layout checks every range and then asks the body
 * kind (kinds.h) for its layout; the rules the colony and the flagellum
 * share are in layout.c, with their measurements.
 *
 * Automatic samples per period (bac_scene_samples), measured, not guessed:
 * the time series are smooth and periodic, so the trapezoidal rule converges
 * exponentially (then like K^-3: RPY is C^1, not C^2, at r = 2a), and each
 * rod end passes over the blobs of its neighbours about 4 alpha n times a
 * period (n stations along a rod), which sets how many samples resolve the
 * stroke. The presets (bac_quality_preset) pair a spacing target with
 * K = 8 ceil((k0 + k1 alpha n) / 8), chosen from `bacillaria bench
 * --pareto` as the cheapest pairs whose total U_swim error (resolution and
 * samples, against n_b = 6 L_r/h and K = 192) is within the preset's target:
 *   preview  s = 1.1 h,  k0 = 16, k1 = 1.5   (default scene: n_b 8,  K 32)
 *   standard s = 0.55 h, k0 = 16, k1 = 2.0   (n_b 16, K 48)
 *   fine     s = 0.27 h, k0 = 32, k1 = 2.5   (n_b 33, K 104)
 * For the default scene the sampling part of the standard error is 8e-5
 * (K = 48 against K = 512 at the same layout).
 *
 * The flagellum (body flagellum, flagellum.h): no blob passes another, so
 * its series converge faster; K = 8 ceil((kf0 + kf1 |N_lambda|) / 8) with
 * kf0 = the preset's k0 and kf1 = 1, 2, 4 (preview, standard, fine), i.e.
 * K = 24 at standard for 0 < N_lambda <= 4. Measured (L = 50 h, standard
 * layout, U_swim and eta against K = 256, relative):
 *   wave-angle 45   N_lambda 0.5: K 8 3.2e-5 / 2.1e-5, K 16 1.3e-10, K 24 3e-15
 *                   N_lambda 1:   K 8 9.5e-6 / 1.8e-5, K 16 1.2e-12, K 24 4e-16
 *                   N_lambda 2:   K 8 2.5e-6 / 4.4e-6, K 16 3.1e-13, K 24 1e-15
 *   wave-angle 89   N_lambda 0.5: K 16 1.2e-5 / 2.1e-5, K 24 2.4e-8 / 4.3e-8
 *   wave-angle 80   N_lambda 10 (wavelength 5 h, neighbours' blobs cross
 *                   r = 2a, RPY's kink): K 16 9.6e-6, K 24 1.6e-7, K 40 ~1e-7
 * so the sampling error is far below every preset's target. The layout's
 * own error is larger: U_swim at N_lambda 1 is 0.0929 (standard), 0.0937
 * (fine) against 0.0945 at s = 0.13 h, about 1.5% and 0.6%.
 *
 * Parsing a value into a row, the range check and the number grammar are
 * param.c's (param.h), the same for every row of every table.
 *
 * Memory: the table is static storage, never freed.
 */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif

#include <assert.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/scene.h"

#include <pthread.h>

#include "core/constraint.h"
#include "core/mobility.h"
#include "model/kinds.h"
#include "model/sliding_data.h"

/* The table. The words of body and sliding-law (and so their maxima) come
 * from the registries (kinds.h), filled in once on first use
 * (ensure_table), so that a new kind is one line in its registry. */
static const bac_param common[] = {
    {.name = "nrods", .metavar = "N", .unit = "1", .type = BAC_PARAM_INT,
     .min = 2, .max = 1000, .def = 16,
     .help = "number of rods in the colony",
     .offset = offsetof(bac_scene, nrods)},
    {.name = "aspect", .set = &bac_rod_set},
    {.name = "nlambda", .metavar = "X", .unit = "1", .type = BAC_PARAM_DOUBLE,
     .min = -100, .max = 100, .def = 0.2,
     .help = "number of wavelengths along the colony",
     .offset = offsetof(bac_scene, nlambda)},
    {.name = "amplitude", .set = &bac_sliding_set},
    {.name = "samples", .metavar = "K", .unit = "1", .type = BAC_PARAM_INT,
     .min = 2, .max = 20000, .def = 0, .auto_allowed = 1,
     .help = "time samples per period (auto: the quality preset's rule, 48 for the default scene)",
     .offset = offsetof(bac_scene, samples)},
    {.name = "blobs-per-rod", .metavar = "n", .unit = "1", .type = BAC_PARAM_INT,
     .min = 1, .max = 10000, .def = 0, .auto_allowed = 1,
     .help = "line model: blobs per rod (auto: ceil(L_r / s*), s* the preset's spacing target, 0.55 h at standard)",
     .offset = offsetof(bac_scene, blobs_per_rod)},
    {.name = "blob-radius", .metavar = "a", .unit = "h", .type = BAC_PARAM_DOUBLE,
     .min = 0, .max = 100, .min_open = 1, .def = 0, .auto_allowed = 1,
     .help = "line model: blob radius (auto: fitted to the cylinder frictions)",
     .offset = offsetof(bac_scene, blob_radius)},
    {.name = "blob-spacing", .metavar = "s", .unit = "h", .type = BAC_PARAM_DOUBLE,
     .min = 0, .max = 100, .min_open = 1, .def = 0, .auto_allowed = 1,
     .help = "line model: blob spacing along the axis (auto: fitted to the cylinder frictions)",
     .offset = offsetof(bac_scene, blob_spacing)},
    {.name = "rod-model", .set = &bac_rod_set},
    {.name = "ring-blobs", .set = &bac_rod_set},
    {.name = "quality", .metavar = "preview|standard|fine", .unit = "1", .type = BAC_PARAM_INT,
     .min = 0, .max = 2, .def = 1,
     .help = "automatic resolution and samples; measured U_swim error (L_r/h 8.7, N 16 / 50, "
             "against the converged line model): preview 7e-3 / 5e-3, standard 1.0e-3 / 5.5e-4, "
             "fine 2.4e-4 / 1.4e-4",
     .offset = offsetof(bac_scene, quality), .choices = "preview|standard|fine"},
    {.name = "body", .metavar = "colony|flagellum", .unit = "1", .type = BAC_PARAM_INT,
     .min = 0, .max = 0, .def = 0,
     .help = "the swimmer: the sliding colony, or a flagellum of length nrods h and diameter h "
             "carrying a sine-generated travelling wave of nlambda wavelengths (aspect and "
             "amplitude unused), or one rigid rod of the aspect or a sphere of blobs, passive "
             "(for evolve)",
     .offset = offsetof(bac_scene, body), .selects = BAC_PARAM_SELECTS_BODY},
    {.name = "sliding-law", .set = &bac_sliding_set},
    {.name = "wall", .metavar = "off|on", .unit = "1", .type = BAC_PARAM_INT,
     .min = 0, .max = 1, .def = 0,
     .help = "the colony anchored by rod 1 above a no-slip wall, the rods parallel to it and "
             "stacked along its normal (docs/model.md section 10); --wall alone is on",
     .offset = offsetof(bac_scene, wall), .choices = "off|on", .bare = "on", .quiet = 1,
     .selects = BAC_PARAM_SELECTS_WALL_FORM},
};

#define NCOMMON (sizeof common / sizeof common[0])

/* The table: the common rows, each row that chooses a kind followed by the
 * own rows of the kinds it chooses among (registry order), built once
 * (ensure_table). owner[i] is the kind whose own row params[i] is (NULL:
 * common); blocks[] where each kind's block starts in bac_scene.kinds. */
static bac_param params[BAC_SCENE_PARAMS_MAX];
static const void *owner[BAC_SCENE_PARAMS_MAX];
static size_t nparams;
static struct {
    const void *kind;
    const bac_param *own;
    size_t base;
} blocks[BAC_SCENE_PARAMS_MAX];
static size_t nblocks, kinds_used;

/* Parameter i was given (bac_scene.given). */
static int is_given(const bac_scene *scene, size_t i)
{
    return i < nparams && (scene->given[i / 64] >> (i % 64) & 1);
}

static pthread_once_t table_once = PTHREAD_ONCE_INIT;

static void add_row(const bac_param *row, const void *kind)
{
    /* BAC_SCENE_PARAMS_MAX: bac_scene.given's bits (scene.h) */
    assert(nparams < BAC_SCENE_PARAMS_MAX && "more parameters than bac_scene.given holds");
    owner[nparams] = kind;
    params[nparams++] = *row;
}

/* The block of the rows own (a kind's own, or a shared set's: who is the
 * kind or the set), laid out after the last one on first use; kinds that
 * name the same rows share one block (the travelling-wave laws' waveform),
 * the first one's. Its base in bac_scene.kinds; *fresh when just laid out. */
static size_t block_of(const void *who, const bac_param *own, size_t size, int *fresh)
{
    *fresh = 0;
    for (size_t i = 0; i < nblocks; i++) {
        if (blocks[i].own != own)
            continue;
        for (size_t j = i; j < nblocks; j++)
            if (blocks[j].kind == who)
                return blocks[i].base;
        assert(nblocks < BAC_SCENE_PARAMS_MAX);
        blocks[nblocks].kind = who;
        blocks[nblocks].own = own;
        blocks[nblocks++].base = blocks[i].base;
        return blocks[i].base;
    }
    size_t align = sizeof(double) > sizeof(void *) ? sizeof(double) : sizeof(void *);
    size_t base = (kinds_used + align - 1) / align * align;
    assert(base + size <= BAC_SCENE_KINDS_BYTES && "the kinds' parameters pass bac_scene.kinds");
    assert(nblocks < BAC_SCENE_PARAMS_MAX);
    blocks[nblocks].kind = who;
    blocks[nblocks].own = own;
    blocks[nblocks++].base = base;
    kinds_used = base + size;
    *fresh = 1;
    return base;
}

/* A row of a block into the table, its offset moved into the block. */
static void add_block_row(const bac_param *r, const void *kind, size_t base)
{
    add_row(r, kind);
    params[nparams - 1].offset = offsetof(bac_scene, kinds) + base + r->offset;
}

/* kind's own rows into the table, its block after the last one. */
static void add_own(const void *kind, const bac_param *own, size_t size)
{
    if (own == NULL || own[0].name == NULL)
        return;
    int fresh;
    size_t base = block_of(kind, own, size, &fresh);
    for (const bac_param *r = own; fresh && r->name != NULL; r++)
        add_block_row(r, kind, base);
}

static void add_chosen(bac_param_selects selects);

/* The row named by a place of the common table in its shared set (a
 * common row: no kind's own), then the own rows of the kinds it chooses. */
static void add_set_row(const bac_param *place)
{
    const bac_row_set *set = place->set;
    const bac_param *r = set->rows;
    while (r->name != NULL && strcmp(r->name, place->name) != 0)
        r++;
    assert(r->name != NULL && "a place of the common table names no row of its set");
    int fresh;
    size_t base = block_of(set, set->rows, set->size, &fresh);
    add_block_row(r, NULL, base);
    if (r->selects)
        add_chosen(r->selects);
}

/* The own rows of the kinds a row chooses among. */
static void add_chosen(bac_param_selects selects)
{
    for (int k = 0; selects == BAC_PARAM_SELECTS_LAW && bac_sliding_kind_at(k); k++)
        add_own(bac_sliding_kind_at(k), bac_sliding_kind_at(k)->own,
                bac_sliding_kind_at(k)->own_size);
    for (int k = 0; selects != BAC_PARAM_SELECTS_LAW && bac_body_kind_at(k); k++) {
        const bac_body_kind *b = bac_body_kind_at(k);
        if (selects == BAC_PARAM_SELECTS_WALL_FORM)
            b = b->above_wall;
        if (b != NULL)
            add_own(b, b->own, b->own_size);
    }
}

/* Words from a registry into a row: its choices, metavar and maximum. */
static void fill_words(const char *name, const char *words)
{
    for (size_t i = 0; i < nparams; i++) {
        if (strcmp(params[i].name, name) != 0)
            continue;
        int n = 1;
        for (const char *c = words; *c; c++)
            n += *c == '|';
        params[i].choices = params[i].metavar = words;
        params[i].max = n - 1;
    }
}

static char law_help[2048];

/* After every common row (and the kinds' rows they place): each kernel's
 * own rows, then each constraint's, in registry order (mobility.h,
 * constraint.h), owned by the kernel's or constraint's table. */
static void add_core_kinds(void)
{
    for (size_t k = 0; k < bac_mobility_count(); k++)
        add_own(bac_mobility_at(k), bac_mobility_at(k)->own, bac_mobility_at(k)->own_size);
    for (size_t k = 0; k < bac_constraint_count(); k++)
        add_own(bac_constraint_at(k), bac_constraint_at(k)->own,
                bac_constraint_at(k)->own_size);
}

static void fill_table(void)
{
    bac_kinds_freeze();
    bac_mobility_freeze();
    bac_constraint_freeze();
    for (size_t i = 0; i < NCOMMON; i++) {
        if (common[i].set != NULL) {
            add_set_row(&common[i]);
            continue;
        }
        add_row(&common[i], NULL);
        if (common[i].selects)
            add_chosen(common[i].selects);
    }
    add_core_kinds();
    fill_words("body", bac_body_words());
    fill_words("sliding-law", bac_sliding_words());
    snprintf(law_help, sizeof law_help, "colony only: the sliding law; %s",
             bac_sliding_helps());
    for (size_t i = 0; i < nparams; i++)
        if (strcmp(params[i].name, "sliding-law") == 0)
            params[i].help = law_help;
}

static void ensure_table(void) { pthread_once(&table_once, fill_table); }

const void *bac_param_owner(const bac_param *p)
{
    ensure_table();
    size_t i = (size_t)(p - params);
    return p >= params && i < nparams ? owner[i] : NULL;
}

const void *bac_scene_block(const bac_scene *scene, const void *kind)
{
    ensure_table();
    for (size_t i = 0; i < nblocks; i++)
        if (blocks[i].kind == kind)
            return scene->kinds.bytes + blocks[i].base;
    return NULL;
}

void *bac_scene_block_mut(bac_scene *scene, const void *kind)
{
    return (void *)(uintptr_t)bac_scene_block(scene, kind);
}

const void *bac_scene_set_block(const bac_scene *scene, const bac_row_set *set)
{
    return bac_scene_block(scene, set);
}

void *bac_scene_set_block_mut(bac_scene *scene, const bac_row_set *set)
{
    return (void *)(uintptr_t)bac_scene_block(scene, set);
}

const bac_param *bac_params(size_t *count)
{
    ensure_table();
    if (count != NULL)
        *count = nparams;
    return params;
}

const bac_param *bac_param_find(const char *name)
{
    ensure_table();
    if (name == NULL)
        return NULL;
    for (size_t i = 0; i < nparams; i++)
        if (bac_param_name_is(name, params[i].name))
            return &params[i];
    return NULL;
}

static int *int_field(bac_scene *scene, const bac_param *p)
{
    return (int *)(void *)((char *)scene + p->offset);
}

static bac_waveform *waveform_field(bac_scene *scene, const bac_param *p)
{
    return (bac_waveform *)(void *)((char *)scene + p->offset);
}

static double *double_field(bac_scene *scene, const bac_param *p)
{
    return (double *)(void *)((char *)scene + p->offset);
}

/* The value of p in scene, ints converted (exactly) to double. */
static double field_value(const bac_scene *scene, const bac_param *p)
{
    const char *base = (const char *)scene + p->offset;
    if (p->type == BAC_PARAM_INT)
        return (double)*(const int *)(const void *)base;
    return *(const double *)(const void *)base;
}

double bac_scene_value(const bac_scene *scene, const bac_param *p)
{
    return p->type == BAC_PARAM_WAVEFORM ? 0.0 : field_value(scene, p);
}

bac_waveform *bac_scene_waveform(const bac_scene *scene)
{
    const bac_param *row = bac_param_find("waveform");
    assert(row && row->type == BAC_PARAM_WAVEFORM);
    return (bac_waveform *)(uintptr_t)((const char *)scene + row->offset);
}

double bac_scene_get(const bac_scene *scene, const char *name)
{
    const bac_param *p = bac_param_find(name);
    return p && p->type != BAC_PARAM_WAVEFORM ? bac_scene_value(scene, p) : NAN;
}

int bac_scene_put(bac_scene *scene, const char *name, double v)
{
    const bac_param *p = bac_param_find(name);
    if (!p || p->type == BAC_PARAM_WAVEFORM)
        return -1;
    if (p->type == BAC_PARAM_INT)
        *int_field(scene, p) = (int)v;
    else
        *double_field(scene, p) = v;
    return 0;
}

void bac_scene_copy(bac_scene *dst, const bac_scene *src)
{
    *dst = *src;
    bac_sliding_data_retain(bac_sliding_of(src)->sliding_table);
}

void bac_scene_clear(bac_scene *scene)
{
    bac_sliding_params *sl = bac_sliding_of(scene);
    bac_sliding_data_release(sl->sliding_table);
    sl->sliding_table = NULL;
}

void bac_scene_take_sliding(bac_scene *scene, const bac_sliding_data *tab)
{
    bac_sliding_params *sl = bac_sliding_of(scene);
    bac_sliding_data_release(sl->sliding_table);
    sl->sliding_table = tab;
    if (tab)
        sl->sliding_law = bac_sliding_kind_for_data(sl->sliding_law);
}

void bac_scene_defaults(bac_scene *scene)
{
    ensure_table();
    assert(scene != NULL);
    memset(scene, 0, sizeof *scene);
    for (size_t i = 0; i < nparams; i++) {
        if (params[i].type == BAC_PARAM_WAVEFORM) {
            bac_status st = bac_waveform_parse(params[i].def_text, waveform_field(scene, &params[i]), NULL);
            assert(st == BAC_OK);
            (void)st;
        } else if (params[i].type == BAC_PARAM_INT) {
            *int_field(scene, &params[i]) = (int)params[i].def;
        } else {
            *double_field(scene, &params[i]) = params[i].def;
        }
    }
}


bac_status bac_scene_set(bac_scene *scene, const bac_param *p, const char *text,
                         bac_err *err)
{
    bac_status st = bac_param_set(p, scene, text, err);
    size_t i = (size_t)(p - params);
    if (!st && i < nparams)
        scene->given[i / 64] |= 1ull << (i % 64);
    return st;
}

int bac_scene_given(const bac_scene *scene, const char *name)
{
    const bac_param *p = bac_param_find(name);
    return p && is_given(scene, (size_t)(p - params));
}

/* Whether kind reads parameter i (its params list, or its own row). */
static int bac_kind_reads(const bac_body_kind *kind, size_t i)
{
    return bac_body_kind_uses(kind, params[i].name);
}

bac_status bac_scene_kind_defaults(bac_scene *scene, bac_err *err)
{
    const bac_body_kind *kind = bac_body_kind_at(scene->body);
    for (const char *const *d = kind ? kind->defaults : NULL; d && *d; d++) {
        char name[64];
        const char *eq = strchr(*d, '=');
        snprintf(name, sizeof name, "%.*s", eq ? (int)(eq - *d) : 0, *d);
        const bac_param *p = bac_param_find(name);
        size_t i = p ? (size_t)(p - params) : nparams;
        if (!p || !eq)
            continue;
        if (is_given(scene, i))
            continue;
        bac_status st = bac_param_set(p, scene, eq + 1, err);
        if (st)
            return st;
    }
    return BAC_OK;
}

void bac_scene_unused(const bac_scene *scene, char *buf, size_t cap)
{
    ensure_table();
    const bac_body_kind *kind = bac_scene_kind(scene);
    size_t n = 0;
    buf[0] = '\0';
    for (size_t i = 0; i < nparams && kind; i++) {
        if (!is_given(scene, i) || bac_kind_reads(kind, i))
            continue;
        int other = 0; /* a parameter some kind reads: a kind's own */
        for (int k = 0; bac_body_kind_at(k); k++)
            other |= bac_kind_reads(bac_body_kind_at(k), i);
        if (!other)
            continue;
        int w = snprintf(buf + n, cap - n, "%s--%s", n ? ", " : "", params[i].name);
        if (w < 0 || (size_t)w >= cap - n)
            break;
        n += (size_t)w;
    }
}

/* Parameter p's value in scene as its flag's text: "0.15", "rings",
 * "auto", "1:1:0,2:0.3:45". */
static void value_text(const bac_scene *scene, const bac_param *p, char *buf, size_t cap)
{
    const char *base = (const char *)scene + p->offset;
    double v = p->type == BAC_PARAM_WAVEFORM ? 0.0 : field_value(scene, p);
    char num[32];
    if (p->type == BAC_PARAM_WAVEFORM)
        bac_waveform_format((const bac_waveform *)(const void *)base, buf, cap);
    else if (p->choices)
        bac_choice_word(p->choices, (int)v, buf, cap);
    else if (p->auto_allowed && v == 0.0)
        snprintf(buf, cap, "auto");
    else
        snprintf(buf, cap, "%s", bac_format_double(num, v));
}

int bac_scene_flags(const bac_scene *scene, char *buf, size_t cap)
{
    ensure_table();
    /* the defaults of this scene's body kind: what run starts from */
    bac_scene ref;
    bac_scene_defaults(&ref);
    ref.body = scene->body;
    bac_scene_kind_defaults(&ref, NULL);
    size_t n = 0;
    if (cap)
        buf[0] = '\0';
    for (size_t i = 0; i < nparams; i++) {
        const bac_param *p = &params[i];
        if (bac_sliding_of(scene)->sliding_table && strcmp(p->name, "sliding-law") == 0)
            continue;
        char have[512], want[512];
        value_text(scene, p, have, sizeof have);
        value_text(&ref, p, want, sizeof want);
        int same = p->type == BAC_PARAM_WAVEFORM
                       ? strcmp(have, want) == 0
                       : field_value(scene, p) == field_value(&ref, p);
        if (same)
            continue;
        int w;
        if (p->bare && strcmp(have, p->bare) == 0)
            w = snprintf(buf + (n < cap ? n : cap), n < cap ? cap - n : 0, " --%s", p->name);
        else
            w = snprintf(buf + (n < cap ? n : cap), n < cap ? cap - n : 0, " --%s%s%s",
                         p->name, p->bare ? "=" : " ", have);
        n += w > 0 ? (size_t)w : 0;
    }
    return (int)n;
}


bac_status bac_scene_layout(const bac_scene *scene, bac_layout *layout,
                            bac_err *err)
{
    ensure_table();
    assert(scene != NULL);
    bac_status st;

    for (size_t i = 0; i < nparams; i++) {
        if (params[i].type == BAC_PARAM_WAVEFORM) {
            if ((st = bac_waveform_check((const bac_waveform *)(const void *)((const char *)scene +
                                                                             params[i].offset),
                                         err)))
                return st;
            continue;
        }
        double v = field_value(scene, &params[i]);
        if (params[i].auto_allowed && v == 0) /* a layout field's 0 is "auto" */
            continue;
        if ((st = bac_param_check(&params[i], v, err)) != BAC_OK)
            return st;
    }

    double gap = bac_scene_get(scene, "wall-gap");
    if (!scene->wall && gap != 0.0 && !isnan(gap))
        return bac_fail(err, BAC_EINPUT, "wall-gap %g: only with the wall (--wall)", gap);
    const bac_body_kind *kind = bac_scene_kind(scene);
    if (!kind)
        return bac_fail(err, BAC_EINPUT,
                        "wall: body %s cannot be anchored above a wall (only the colony)",
                        bac_body_kind_at(scene->body)->name);
    return kind->layout(scene, layout, err);
}

const bac_body_kind *bac_scene_kind(const bac_scene *scene)
{
    const bac_body_kind *kind = bac_body_kind_at(scene->body);
    if (kind && scene->wall)
        return kind->above_wall;
    return kind;
}

bac_preset bac_quality_preset(int quality)
{
    static const bac_preset presets[3] = {
        {1.1, 16.0, 1.5, 16.0, 1.0},  /* preview: U_swim to about 7e-3 */
        {0.55, 16.0, 2.0, 16.0, 2.0}, /* standard: 1e-3 */
        {0.27, 32.0, 2.5, 32.0, 4.0}, /* fine: 1e-4 */
    };
    return presets[quality >= 0 && quality <= 2 ? quality : 1];
}

int bac_scene_samples(const bac_scene *scene, const bac_layout *layout)
{
    if (scene->samples > 0)
        return scene->samples;
    return bac_scene_kind(scene)->samples(scene, layout);
}
