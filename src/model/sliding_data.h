/*
 * sliding_data.h: sliding data, the L_n(t) of the law "table" given as one
 * period of rows (docs/model.md section 9; src/kinds/sliding_table.h says
 * what the numbers mean), as a value scenes share, and who frees it
 * (docs/library.md, "Sliding laws": who frees sliding data).
 *
 * A table is made once, by bac_sliding_data_new (one block: the
 * count, the struct, its t and L), filled by its maker (src/io/
 * sliding_file.c, a file's or an array's rows) and never written again: it
 * is handed out as const. It carries a reference count, atomic because
 * scenes are copied into the explorer's worker thread and into OpenMP's.
 * The maker holds the first reference; it passes it on to a scene with
 * bac_scene_take_sliding (model/scene.h), or drops it with
 * bac_sliding_data_release, which frees the table with its last reference.
 * Every holder of a reference is written in scene.h's ownership rule.
 *
 * A table in its caller's own storage (block NULL: src/study/gait.c's table
 * of one gait member, on the stack) is not counted: scenes may only borrow
 * it (a copy by value, while the caller keeps it), and retaining one is a
 * programmer error (an assertion).
 */
#ifndef BAC_SLIDING_DATA_H
#define BAC_SLIDING_DATA_H

#include <limits.h>

typedef struct bac_sliding_data {
    int rows, interfaces;
    double *t; /* rows, in T */
    double *L; /* rows x interfaces, in h */
    char source[PATH_MAX]; /* where it came from (the file's name: the record names it) */
    /* How a file's data were read (src/io/sliding_file.c; path "" for an
     * array or a gait's table): the scene-file reader reads them again for
     * a scene's final aspect (src/io/scene_file.h). */
    struct {
        char path[PATH_MAX];
        double period_s, aspect; /* t in seconds over period_s (0: in T); L_r / h used */
        int units_h;             /* L was in h (else in L_r) */
    } from;
    struct bac_sliding_block *block; /* the count (sliding_data.c); NULL: the caller's storage */
} bac_sliding_data;

/* A counted table of rows x interfaces values (t and L allocated, zero),
 * one reference held by the caller; NULL when out of memory. */
bac_sliding_data *bac_sliding_data_new(int rows, int interfaces);
/* Take one more reference to tab (NULL: a no-op); returns tab. */
const bac_sliding_data *bac_sliding_data_retain(const bac_sliding_data *tab);
/* Drop one reference; the last frees the table (NULL: a no-op). */
void bac_sliding_data_release(const bac_sliding_data *tab);
/* The references held now (0 for NULL or a table in its caller's storage):
 * for tests and assertions, never for deciding who frees. */
int bac_sliding_data_refs(const bac_sliding_data *tab);

#endif
