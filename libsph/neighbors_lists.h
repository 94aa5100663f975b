/* The layout of the neighbour grid and its compact lists (neighbors.c),
 * private to libsph: the AVX2 pair loop decodes lists itself (forces.c). */
#ifndef SPH_NEIGHBORS_LISTS_H
#define SPH_NEIGHBORS_LISTS_H

#include <stddef.h>
#include <stdint.h>

#include "sph/neighbors.h"

struct sph_neighbors {
    double xmin, zmin, xmax, zmax;
    double radius, cs; /* list radius and cell side (cs >= radius) */
    long ncx, ncz;
    size_t ncells;
    size_t *cell_start; /* ncells + 1 entries, into the sorted order */
    size_t *counts;     /* scratch for the counting sort, ncells + 2 */
    int32_t *keys;      /* cell key of each point: of the last sort while it
                           sorts, then of each sorted point at the last build */
    size_t key_cap;
    size_t *offsets;    /* n + 1 byte offsets into code, of the last build */
    size_t off_cap;
    unsigned char *code; /* per point: three row counts, then row offsets */
    size_t code_cap;
    int width;           /* bytes per count and offset: 1, 2 or 4 */
    uint32_t *tmp;       /* a list as it is built, per thread (neighbors.c) */
    size_t tmp_cap;
    size_t total, max_count;
};

/* Index into cell_start of the first cell of row r (0, 1, 2: below, own,
 * above) of point i's candidates; a row outside the grid has no entries,
 * so any valid index will do for it. */
static inline size_t sph_lists_row_cell(const sph_neighbors *nb, size_t i, int r)
{
    const long c = (long)nb->keys[i] + (r - 1) * nb->ncx;
    return c < 0 ? 0 : c > (long)nb->ncells ? nb->ncells : (size_t)c;
}

#endif
