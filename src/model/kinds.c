/*
 * kinds.c: the registries of body kinds and sliding-law kinds, see
 * kinds.h. Adding a kind is one word in one of the two lists below (or,
 * for a kind defined outside src/kinds, a library's or a test's, one call
 * of bac_body_kind_register before the first scene); the first law is the
 * default (bac_sliding_kind_default).
 *
 * The words ("colony|flagellum") are joined once, on first use, behind
 * pthread_once (the parameter table is read from OpenMP threads and the
 * explorer's worker), into static storage never freed.
 */
#include "model/kinds.h"

#include "core/param.h"

#include <pthread.h>
#include <stdio.h>
#include <string.h>

/* The registries, one line each: X(name) stands for the table bac_body_name
 * (bac_sliding_name) that src/kinds/name.c (sliding_name.c) defines. */
#define BODY_KINDS(X) X(colony) X(flagellum) X(rod) X(sphere)
#define SLIDING_KINDS(X) X(wave) X(tapered) X(table)

#define DECLARE_BODY(name) extern const bac_body_kind bac_body_##name;
#define DECLARE_SLIDING(name) extern const bac_sliding_kind bac_sliding_##name;
#define ENTRY_BODY(name) &bac_body_##name,
#define ENTRY_SLIDING(name) &bac_sliding_##name,
BODY_KINDS(DECLARE_BODY)
SLIDING_KINDS(DECLARE_SLIDING)

/* Room for kinds registered at run time (bac_body_kind_register). */
#define KINDS_MAX 32

static const bac_body_kind *bodies[KINDS_MAX] = {BODY_KINDS(ENTRY_BODY)};
static const bac_sliding_kind *laws[KINDS_MAX] = {SLIDING_KINDS(ENTRY_SLIDING)};

#define ONE(name) +1
static int nbodies = 0 BODY_KINDS(ONE), nlaws = 0 SLIDING_KINDS(ONE);
#define WORDS_CAP 512

static char body_words[WORDS_CAP], law_words[WORDS_CAP], law_help[4 * WORDS_CAP];
static pthread_once_t words_once = PTHREAD_ONCE_INIT;
static pthread_mutex_t registry_lock = PTHREAD_MUTEX_INITIALIZER;
static int frozen;

static void join(char *out, const char *name, int first)
{
    if (!first)
        strncat(out, "|", WORDS_CAP - strlen(out) - 1);
    strncat(out, name, WORDS_CAP - strlen(out) - 1);
}

static void make_words(void)
{
    pthread_mutex_lock(&registry_lock);
    frozen = 1;
    pthread_mutex_unlock(&registry_lock);
    for (int i = 0; i < nbodies; i++)
        join(body_words, bodies[i]->name, i == 0);
    for (int i = 0; i < nlaws; i++)
        join(law_words, laws[i]->name, i == 0);
    size_t n = 0;
    for (int i = 0; i < nlaws && n < sizeof law_help; i++) {
        int w = snprintf(law_help + n, sizeof law_help - n, "%s%s: %s", i ? "; " : "",
                         laws[i]->name, laws[i]->help);
        n += w > 0 ? (size_t)w : 0;
    }
}

void bac_kinds_freeze(void) { pthread_once(&words_once, make_words); }

/* Whether a kind called name may join a registry of n kinds, taken(name)
 * saying whether the name is in it; under registry_lock. */
static bac_status may_add(int n, const char *name, int (*taken)(const char *),
                          const char *what, bac_err *err)
{
    if (frozen)
        return bac_fail(err, BAC_EINPUT, "%s %s: registered after the first scene was made",
                        what, name);
    if (taken(name))
        return bac_fail(err, BAC_EINPUT, "%s %s: the name is taken", what, name);
    if (n == KINDS_MAX)
        return bac_fail(err, BAC_EINPUT, "%s %s: the registry holds %d kinds already", what,
                        name, KINDS_MAX);
    return BAC_OK;
}

static int body_taken(const char *name)
{
    for (int i = 0; i < nbodies; i++)
        if (strcmp(bodies[i]->name, name) == 0)
            return 1;
    return 0;
}

static int law_taken(const char *name) { return bac_sliding_kind_find(name) >= 0; }

bac_status bac_body_kind_register(const bac_body_kind *kind, bac_err *err)
{
    pthread_mutex_lock(&registry_lock);
    bac_status st = may_add(nbodies, kind->name, body_taken, "body kind", err);
    if (!st)
        bodies[nbodies++] = kind;
    pthread_mutex_unlock(&registry_lock);
    return st;
}

bac_status bac_sliding_kind_register(const bac_sliding_kind *kind, bac_err *err)
{
    pthread_mutex_lock(&registry_lock);
    bac_status st = may_add(nlaws, kind->name, law_taken, "sliding law", err);
    if (!st)
        laws[nlaws++] = kind;
    pthread_mutex_unlock(&registry_lock);
    return st;
}

const bac_body_kind *bac_body_kind_at(int index)
{
    return index >= 0 && index < nbodies ? bodies[index] : NULL;
}

const bac_sliding_kind *bac_sliding_kind_at(int index)
{
    return index >= 0 && index < nlaws ? laws[index] : NULL;
}

int bac_sliding_kind_find(const char *name)
{
    for (int i = 0; i < nlaws; i++)
        if (strcmp(laws[i]->name, name) == 0)
            return i;
    return -1;
}

int bac_sliding_kind_default(void) { return 0; }

int bac_sliding_kind_for_data(int chosen)
{
    if (bac_sliding_kind_has(chosen, BAC_SLIDING_DATA))
        return chosen;
    for (int i = 0; i < nlaws; i++)
        if (laws[i]->flags & BAC_SLIDING_DATA)
            return i;
    return -1;
}

int bac_sliding_kind_has(int index, unsigned flags)
{
    const bac_sliding_kind *k = bac_sliding_kind_at(index);
    return k && (k->flags & flags) == flags;
}

const bac_body_kind *bac_body_kind_free_form(const bac_body_kind *form)
{
    for (int i = 0; form && i < nbodies; i++)
        if (bodies[i]->above_wall == form)
            return bodies[i];
    return NULL;
}

int bac_body_kind_uses(const bac_body_kind *kind, const char *name)
{
    for (const char *const *p = kind->params; p && *p; p++)
        if (strcmp(*p, name) == 0)
            return 1;
    for (const bac_param *r = kind->own; r && r->name; r++)
        if (strcmp(r->name, name) == 0)
            return 1;
    return 0;
}

const char *bac_body_words(void)
{
    pthread_once(&words_once, make_words);
    return body_words;
}

const char *bac_sliding_words(void)
{
    pthread_once(&words_once, make_words);
    return law_words;
}

const char *bac_sliding_helps(void)
{
    pthread_once(&words_once, make_words);
    return law_help;
}
