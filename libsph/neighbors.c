/* Cell-linked-list neighbour search: counting sort by cell, then per-point
 * lists in compressed-row form built from three contiguous index ranges. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

#define SPH_MAX_CELLS 100000000L

struct sph_neighbors {
    double xmin, zmin, xmax, zmax;
    double radius, cs; /* list radius and cell side (cs >= radius) */
    long ncx, ncz;
    size_t ncells;
    size_t *cell_start; /* ncells + 1 entries, into the sorted order */
    size_t *counts;     /* scratch for the counting sort, ncells + 2 */
    int32_t *keys;      /* cell key of each point of the last sort */
    size_t key_cap;
    size_t *offsets;    /* n + 1 entries of the last build */
    size_t off_cap;
    int32_t *list;
    size_t list_cap, total;
};

sph_status sph_neighbors_create(sph_neighbors **out, double xmin, double zmin,
                                double xmax, double zmax, double radius)
{
    if (!out)
        return sph_fail(NULL, SPH_EINVAL, "sph_neighbors_create: out must not be NULL");
    sph_neighbors *nb;
    double ncx, ncz;
    *out = NULL;
    if (!(isfinite(radius) && radius > 0.0))
        return sph_fail(NULL, SPH_EINVAL, "neighbour radius %g must be > 0", radius);
    if (!(isfinite(xmin) && isfinite(xmax) && xmax > xmin && isfinite(zmin) &&
          isfinite(zmax) && zmax > zmin))
        return sph_fail(NULL, SPH_EINVAL,
                        "neighbour grid [%g, %g] x [%g, %g] must be finite and non-empty",
                        xmin, xmax, zmin, zmax);
    ncx = floor((xmax - xmin) / radius) + 1.0;
    ncz = floor((zmax - zmin) / radius) + 1.0;
    if (ncx * ncz > (double)SPH_MAX_CELLS)
        return sph_fail(NULL, SPH_ENOMEM,
                        "domain %g x %g m with cells of %g m needs %.3g cells (limit %ld)",
                        xmax - xmin, zmax - zmin, radius, ncx * ncz, SPH_MAX_CELLS);
    nb = calloc(1, sizeof *nb);
    if (!nb)
        return sph_fail(NULL, SPH_ENOMEM, "out of memory for the neighbour grid");
    nb->xmin = xmin;
    nb->zmin = zmin;
    nb->xmax = xmax;
    nb->zmax = zmax;
    nb->radius = radius;
    nb->cs = radius;
    nb->ncx = (long)ncx;
    nb->ncz = (long)ncz;
    nb->ncells = (size_t)(nb->ncx * nb->ncz);
    nb->cell_start = sph_alloc(nb->ncells + 1, sizeof *nb->cell_start);
    nb->counts = sph_alloc(nb->ncells + 2, sizeof *nb->counts);
    if (!nb->cell_start || !nb->counts) {
        sph_neighbors_free(nb);
        return sph_fail(NULL, SPH_ENOMEM, "out of memory for %zu cells", (size_t)(ncx * ncz));
    }
    memset(nb->cell_start, 0, (nb->ncells + 1) * sizeof *nb->cell_start);
    *out = nb;
    return SPH_OK;
}

void sph_neighbors_free(sph_neighbors *nb)
{
    if (!nb)
        return;
    free(nb->cell_start);
    free(nb->counts);
    free(nb->keys);
    free(nb->offsets);
    free(nb->list);
    free(nb);
}

double sph_neighbors_radius(const sph_neighbors *nb)
{
    if (!nb)
        return NAN;
    return nb->radius;
}

void sph_neighbors_set_radius(sph_neighbors *nb, double radius)
{
    if (!nb)
        return;
    nb->radius = radius > 0.0 && radius < nb->cs ? radius : nb->cs;
}
double sph_neighbors_cell_size(const sph_neighbors *nb)
{
    if (!nb)
        return NAN;
    return nb->cs;
}

void sph_neighbors_grid_size(const sph_neighbors *nb, long *ncx, long *ncz)
{
    if (!nb || !ncx || !ncz)
        return;
    *ncx = nb->ncx;
    *ncz = nb->ncz;
}

void sph_neighbors_cell_of(const sph_neighbors *nb, double x, double z, long *cx,
                           long *cz)
{
    if (!nb || !cx || !cz)
        return;
    *cx = (long)floor((x - nb->xmin) / nb->cs);
    *cz = (long)floor((z - nb->zmin) / nb->cs);
}

/* Grow an array to hold at least n elements. */
static int reserve(void **ptr, size_t *cap, size_t n, size_t size)
{
    void *p;
    size_t c;
    if (n <= *cap)
        return 1;
    c = n + n / 4 + 16;
    if (c > ((size_t)-1) / 2 / size)
        return 0;
    p = realloc(*ptr, c * size);
    if (!p)
        return 0;
    *ptr = p;
    *cap = c;
    return 1;
}

static size_t key_of(const sph_neighbors *nb, double x, double z)
{
    long cx, cz;
    if (!(x >= nb->xmin && x <= nb->xmax && z >= nb->zmin && z <= nb->zmax))
        return nb->ncells; /* also catches NaN */
    sph_neighbors_cell_of(nb, x, z, &cx, &cz);
    if (cx >= nb->ncx)
        cx = nb->ncx - 1;
    if (cz >= nb->ncz)
        cz = nb->ncz - 1;
    return (size_t)cz * (size_t)nb->ncx + (size_t)cx;
}

sph_status sph_neighbors_sort(sph_neighbors *nb, size_t n, const double *x,
                              const double *z, const int32_t *kind,
                              int32_t *perm, size_t *n_inside)
{
    if (!nb || !x || !z || !perm || !n_inside)
        return sph_fail(NULL, SPH_EINVAL, "sph_neighbors_sort: nb, x, z, perm, n_inside must not be NULL");
    const size_t nc = nb->ncells;
    size_t i, c, acc;
    if (n > (size_t)INT32_MAX)
        return sph_fail(NULL, SPH_ENOMEM, "%zu points exceed the 2^31 index limit", n);
    if (!reserve((void **)&nb->keys, &nb->key_cap, n, sizeof *nb->keys))
        return sph_fail(NULL, SPH_ENOMEM, "out of memory for %zu cell keys", n);
    memset(nb->counts, 0, (nc + 2) * sizeof *nb->counts);
    for (i = 0; i < n; ++i) {
        size_t k = key_of(nb, x[i], z[i]);
        if (kind && kind[i] == SPH_EXCLUDED)
            k = nc;
        nb->keys[i] = (int32_t)k;
        nb->counts[k + 1]++;
    }
    /* counts[k] becomes the first sorted position of key k */
    acc = 0;
    for (c = 0; c <= nc; ++c) {
        acc += nb->counts[c + 1];
        nb->counts[c + 1] = acc;
    }
    for (c = 0; c <= nc; ++c)
        nb->cell_start[c] = nb->counts[c];
    for (i = 0; i < n; ++i)
        perm[nb->counts[nb->keys[i]]++] = (int32_t)i;
    *n_inside = nb->cell_start[nc];
    return SPH_OK;
}

void sph_neighbors_row_range(const sph_neighbors *nb, long cz, long cx0, long cx1,
                             size_t *begin, size_t *end)
{
    if (!nb || !begin || !end)
        return;
    size_t row;
    *begin = *end = 0;
    if (cz < 0 || cz >= nb->ncz)
        return;
    if (cx0 < 0)
        cx0 = 0;
    if (cx1 >= nb->ncx)
        cx1 = nb->ncx - 1;
    if (cx1 < cx0)
        return;
    row = (size_t)cz * (size_t)nb->ncx;
    *begin = nb->cell_start[row + (size_t)cx0];
    *end = nb->cell_start[row + (size_t)cx1 + 1];
}

/* Visits the candidates of point i; stores them if out is not NULL.
 * Returns how many pass the radius (and mode) test. */
static size_t scan_point(const sph_neighbors *nb, size_t i, const double *x,
                         const double *z, const int32_t *kind, int mode,
                         int32_t *out)
{
    const double r2max = nb->radius * nb->radius;
    const double xi = x[i], zi = z[i];
    const int solid = mode == SPH_NEIGHBORS_SOLID_FLUID && kind[i] != SPH_FLUID;
    size_t cnt = 0;
    long cx, cz, dz;
    sph_neighbors_cell_of(nb, xi, zi, &cx, &cz);
    if (cx >= nb->ncx)
        cx = nb->ncx - 1;
    if (cz >= nb->ncz)
        cz = nb->ncz - 1;
    for (dz = -1; dz <= 1; ++dz) {
        size_t j, b, e;
        sph_neighbors_row_range(nb, cz + dz, cx - 1, cx + 1, &b, &e);
        for (j = b; j < e; ++j) {
            const double ddx = xi - x[j], ddz = zi - z[j];
            if (j == i || ddx * ddx + ddz * ddz >= r2max)
                continue;
            if (solid && kind[j] != SPH_FLUID)
                continue;
            if (out)
                out[cnt] = (int32_t)j;
            ++cnt;
        }
    }
    return cnt;
}

sph_status sph_neighbors_build(sph_neighbors *nb, size_t n, const double *x,
                               const double *z, const int32_t *kind, int mode)
{
    if (!nb || !x || !z)
        return sph_fail(NULL, SPH_EINVAL, "sph_neighbors_build: nb, x, z must not be NULL");
    long i;
    size_t k;
    if (mode != SPH_NEIGHBORS_ALL && mode != SPH_NEIGHBORS_SOLID_FLUID)
        return sph_fail(NULL, SPH_EINVAL, "neighbour mode %d is not an sph_neighbors_mode",
                        mode);
    if (mode == SPH_NEIGHBORS_SOLID_FLUID && !kind)
        return sph_fail(NULL, SPH_EINVAL, "neighbour mode SOLID_FLUID needs the kinds");
    if (n > nb->cell_start[nb->ncells])
        return sph_fail(NULL, SPH_ESTATE,
                        "%zu points to list but only %zu were sorted inside the grid", n,
                        (size_t)nb->cell_start[nb->ncells]);
    if (!reserve((void **)&nb->offsets, &nb->off_cap, n + 1, sizeof *nb->offsets))
        return sph_fail(NULL, SPH_ENOMEM, "out of memory for %zu list offsets", n + 1);
#ifdef _OPENMP
#pragma omp parallel for schedule(static)
#endif
    for (i = 0; i < (long)n; ++i)
        nb->offsets[i + 1] = scan_point(nb, (size_t)i, x, z, kind, mode, NULL);
    nb->offsets[0] = 0;
    for (k = 0; k < n; ++k)
        nb->offsets[k + 1] += nb->offsets[k];
    nb->total = nb->offsets[n];
    if (!reserve((void **)&nb->list, &nb->list_cap, nb->total, sizeof *nb->list))
        return sph_fail(NULL, SPH_ENOMEM, "out of memory for %zu neighbour entries",
                        nb->total);
#ifdef _OPENMP
#pragma omp parallel for schedule(static)
#endif
    for (i = 0; i < (long)n; ++i)
        scan_point(nb, (size_t)i, x, z, kind, mode, nb->list + nb->offsets[i]);
    return SPH_OK;
}

const int32_t *sph_neighbors_list(const sph_neighbors *nb, size_t i, size_t *count)
{
    if (!nb || !count)
        return NULL;
    *count = nb->offsets[i + 1] - nb->offsets[i];
    return nb->list + nb->offsets[i];
}

size_t sph_neighbors_total(const sph_neighbors *nb)
{
    if (!nb)
        return 0;
    return nb->total;
}
