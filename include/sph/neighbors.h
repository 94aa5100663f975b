/* Cell-linked-list neighbour search on a uniform grid of square cells whose
 * side is at least the search radius, so that only the 3x3 cells around a
 * point are visited. Points are sorted by cell (rows of cells contiguous in
 * memory), which makes each of the three rows of candidates one contiguous
 * index range. Cost per build is O(n). */
#ifndef SPH_NEIGHBORS_H
#define SPH_NEIGHBORS_H

#ifndef SPH_CDEF
#include <stddef.h>
#include <stdint.h>
#endif
#include "sph/status.h"

typedef struct sph_neighbors sph_neighbors;

/* How sph_neighbors_build treats boundary points. */
typedef enum sph_neighbors_mode {
    SPH_NEIGHBORS_ALL = 0,       /* every point lists every neighbour */
    SPH_NEIGHBORS_SOLID_FLUID = 1 /* non-fluid points list fluid neighbours only */
} sph_neighbors_mode;

/* A grid covering [xmin, xmax] x [zmin, zmax] with cells of side >= radius. */
sph_status sph_neighbors_create(sph_neighbors **out, double xmin, double zmin,
                                double xmax, double zmax, double radius);
void sph_neighbors_free(sph_neighbors *nb);

/* Search radius and cell side of the grid. */
double sph_neighbors_radius(const sph_neighbors *nb);
double sph_neighbors_cell_size(const sph_neighbors *nb);

/* Search radius of the builds from now on: radius if it is in (0, cell
 * side], else the cell side. Smaller lists cost less to loop over; the grid
 * stays as created. */
void sph_neighbors_set_radius(sph_neighbors *nb, double radius);

/* Stable ordering of n points by cell: perm[k] is the index of the point
 * that goes to position k. Points outside the grid, non-finite ones and,
 * if kind is not NULL, those of kind SPH_EXCLUDED go last; *n_inside counts
 * the others. Also records the cell ranges used by sph_neighbors_build. */
sph_status sph_neighbors_sort(sph_neighbors *nb, size_t n, const double *x,
                              const double *z, const int32_t *kind,
                              int32_t *perm, size_t *n_inside);

/* Builds, for the first n points (which must be in the order given by the
 * last sph_neighbors_sort, applied to the same positions), the list of
 * indices j != i with |r_i - r_j| < radius, in increasing j. kind may be
 * NULL with mode SPH_NEIGHBORS_ALL. */
sph_status sph_neighbors_build(sph_neighbors *nb, size_t n, const double *x,
                               const double *z, const int32_t *kind, int mode);

/* Entries past a list's end that sph_neighbors_get may overwrite. */
#define SPH_LIST_SPARE 8

/* Writes the list of point i (of the last build) to out, which must hold
 * sph_neighbors_max_count(nb) + SPH_LIST_SPARE entries, and returns its
 * length. Lists are stored compactly (about one byte per entry) and decoded
 * by this call. */
size_t sph_neighbors_get(const sph_neighbors *nb, size_t i, int32_t *out);

/* Length of the longest list of the last build. */
size_t sph_neighbors_max_count(const sph_neighbors *nb);

/* Total number of list entries of the last build. */
size_t sph_neighbors_total(const sph_neighbors *nb);

/* Index range [*begin, *end) of the sorted points in cells cx0..cx1 of cell
 * row cz (clamped to the grid; empty if the row is outside). */
void sph_neighbors_row_range(const sph_neighbors *nb, long cz, long cx0,
                             long cx1, size_t *begin, size_t *end);

/* Cell coordinates of a position (may be outside the grid). */
void sph_neighbors_cell_of(const sph_neighbors *nb, double x, double z,
                           long *cx, long *cz);

/* Number of cell columns and rows. */
void sph_neighbors_grid_size(const sph_neighbors *nb, long *ncx, long *ncz);

#endif
