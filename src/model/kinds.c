/*
 * kinds.c: the registries of body kinds and sliding-law kinds, see
 * kinds.h. Adding a kind is one line in one of the two lists.
 *
 * The words ("colony|flagellum") are joined once, on first use, behind
 * pthread_once (the parameter table is read from OpenMP threads and the
 * explorer's worker), into static storage never freed.
 */
#include "model/kinds.h"

#include <pthread.h>
#include <string.h>

static const bac_body_kind *const bodies[] = {
    &bac_body_colony,
    &bac_body_flagellum,
};

static const bac_sliding_kind *const laws[] = {
    &bac_sliding_sine,
    &bac_sliding_tapered,
};

#define COUNT(a) ((int)(sizeof a / sizeof a[0]))
#define WORDS_CAP 512

static char body_words[WORDS_CAP], law_words[WORDS_CAP];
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
}

const bac_body_kind *bac_body_kind_at(int index)
{
    return index >= 0 && index < COUNT(bodies) ? bodies[index] : NULL;
}

const bac_sliding_kind *bac_sliding_kind_at(int index)
{
    return index >= 0 && index < COUNT(laws) ? laws[index] : NULL;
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
