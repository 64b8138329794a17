/*
 * kinds.c: the registries of body kinds and sliding-law kinds, see
 * kinds.h. Adding a kind is one word in one of the two lists below; the
 * first law is the default (bac_sliding_kind_default).
 *
 * The words ("colony|flagellum") are joined once, on first use, behind
 * pthread_once (the parameter table is read from OpenMP threads and the
 * explorer's worker), into static storage never freed.
 */
#include "model/kinds.h"

#include <pthread.h>
#include <stdio.h>
#include <string.h>

/* The registries, one line each: X(name) stands for the table bac_body_name
 * (bac_sliding_name) that src/model/name.c (sliding_name.c) defines. */
#define BODY_KINDS(X) X(colony) X(flagellum)
#define SLIDING_KINDS(X) X(wave) X(tapered) X(table)

#define DECLARE_BODY(name) extern const bac_body_kind bac_body_##name;
#define DECLARE_SLIDING(name) extern const bac_sliding_kind bac_sliding_##name;
#define ENTRY_BODY(name) &bac_body_##name,
#define ENTRY_SLIDING(name) &bac_sliding_##name,
BODY_KINDS(DECLARE_BODY)
SLIDING_KINDS(DECLARE_SLIDING)

static const bac_body_kind *const bodies[] = {BODY_KINDS(ENTRY_BODY)};
static const bac_sliding_kind *const laws[] = {SLIDING_KINDS(ENTRY_SLIDING)};

#define COUNT(a) ((int)(sizeof a / sizeof a[0]))
#define WORDS_CAP 512

static char body_words[WORDS_CAP], law_words[WORDS_CAP], law_help[4 * WORDS_CAP];
static pthread_once_t words_once = PTHREAD_ONCE_INIT;

static void join(char *out, const char *name, int first)
{
    if (!first)
        strncat(out, "|", WORDS_CAP - strlen(out) - 1);
    strncat(out, name, WORDS_CAP - strlen(out) - 1);
}

static void make_words(void)
{
    for (int i = 0; i < COUNT(bodies); i++)
        join(body_words, bodies[i]->name, i == 0);
    for (int i = 0; i < COUNT(laws); i++)
        join(law_words, laws[i]->name, i == 0);
    size_t n = 0;
    for (int i = 0; i < COUNT(laws) && n < sizeof law_help; i++) {
        int w = snprintf(law_help + n, sizeof law_help - n, "%s%s: %s", i ? "; " : "",
                         laws[i]->name, laws[i]->help);
        n += w > 0 ? (size_t)w : 0;
    }
}

const bac_body_kind *bac_body_kind_at(int index)
{
    return index >= 0 && index < COUNT(bodies) ? bodies[index] : NULL;
}

const bac_sliding_kind *bac_sliding_kind_at(int index)
{
    return index >= 0 && index < COUNT(laws) ? laws[index] : NULL;
}

int bac_sliding_kind_find(const char *name)
{
    for (int i = 0; i < COUNT(laws); i++)
        if (strcmp(laws[i]->name, name) == 0)
            return i;
    return -1;
}

int bac_sliding_kind_default(void) { return 0; }

int bac_sliding_kind_for_data(int chosen)
{
    if (bac_sliding_kind_has(chosen, BAC_SLIDING_DATA))
        return chosen;
    for (int i = 0; i < COUNT(laws); i++)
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
    for (int i = 0; form && i < COUNT(bodies); i++)
        if (bodies[i]->above_wall == form)
            return bodies[i];
    return NULL;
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
