/*
 * sliding_data.c: the count of shared sliding data (sliding_data.h). One
 * block a table: the count, the struct, then its values, so that the last
 * release frees it with one free.
 */
#include "model/sliding_data.h"

#include <assert.h>
#include <stdatomic.h>
#include <stdlib.h>

/* The block of a counted table: its count, then the table, then its
 * values (t, then L). */
struct bac_sliding_block {
    atomic_int refs;
    bac_sliding_data data;
    double values[];
};

bac_sliding_data *bac_sliding_data_new(int rows, int interfaces)
{
    if (rows < 0 || interfaces < 1)
        return NULL;
    size_t n = (size_t)(rows ? rows : 1) * (1 + (size_t)interfaces);
    struct bac_sliding_block *b = calloc(1, sizeof *b + n * sizeof(double));
    if (!b)
        return NULL;
    atomic_init(&b->refs, 1);
    b->data.rows = rows;
    b->data.interfaces = interfaces;
    b->data.t = b->values;
    b->data.L = b->values + rows;
    b->data.block = b;
    return &b->data;
}

const bac_sliding_data *bac_sliding_data_retain(const bac_sliding_data *tab)
{
    if (!tab)
        return NULL;
    assert(tab->block && "sliding data in its caller's storage are borrowed, not retained");
    int was = atomic_fetch_add_explicit(&tab->block->refs, 1, memory_order_relaxed);
    assert(was > 0 && "sliding data retained after their last release");
    (void)was;
    return tab;
}

void bac_sliding_data_release(const bac_sliding_data *tab)
{
    if (!tab)
        return;
    assert(tab->block && "sliding data in its caller's storage are freed by that caller");
    struct bac_sliding_block *b = tab->block;
    /* acq_rel: every holder's reads happen before the free */
    int was = atomic_fetch_sub_explicit(&b->refs, 1, memory_order_acq_rel);
    assert(was > 0 && "sliding data released more often than retained");
    if (was == 1)
        free(b);
}

int bac_sliding_data_refs(const bac_sliding_data *tab)
{
    return tab && tab->block ? atomic_load(&tab->block->refs) : 0;
}
