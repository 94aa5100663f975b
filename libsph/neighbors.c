/* Cell-linked-list neighbour search: counting sort by cell, then per-point
 * lists built from three contiguous index ranges, one per row of cells.
 *
 * A list is stored compactly: a neighbour is its offset within its row's
 * range, in the narrowest unsigned width that holds every range (one byte
 * at the usual 40-60 candidates of three cells), after a header of three
 * counts of the same width. sph_neighbors_get turns it back into indices.
 * Four-byte indices cost more memory than all the particle's state (a
 * list holds about 43 entries); one-byte offsets cost about a quarter. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "neighbors_lists.h"

#define SPH_MAX_CELLS 100000000L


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
    free(nb->code);
    free(nb->tmp);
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

/* Whether candidate j is a neighbour of point i (within the radius, not i,
 * and for a solid point in SOLID_FLUID mode a fluid one), without a branch. */
static inline int keeps(double xi, double zi, size_t i, size_t j, const double *x,
                        const double *z, double r2max, int solid, const int32_t *kind)
{
    const double ddx = xi - x[j], ddz = zi - z[j];
    /* solid is the same for every candidate: its branch predicts */
    return (j != i) & (ddx * ddx + ddz * ddz < r2max) & (!solid || kind[j] == SPH_FLUID);
}

/* Point i's cell (clamped into the grid). */
static void point_cell(const sph_neighbors *nb, double xi, double zi, long *cx, long *cz)
{
    sph_neighbors_cell_of(nb, xi, zi, cx, cz);
    if (*cx >= nb->ncx)
        *cx = nb->ncx - 1;
    if (*cz >= nb->ncz)
        *cz = nb->ncz - 1;
}

/* How many of point i's candidates pass keeps(). */
static size_t count_point(const sph_neighbors *nb, size_t i, const double *x,
                          const double *z, const int32_t *kind, int mode)
{
    const double r2max = nb->radius * nb->radius, xi = x[i], zi = z[i];
    const int solid = mode == SPH_NEIGHBORS_SOLID_FLUID && kind[i] != SPH_FLUID;
    size_t cnt = 0;
    long cx, cz, dz;
    point_cell(nb, xi, zi, &cx, &cz);
    for (dz = -1; dz <= 1; ++dz) {
        size_t j, b, e;
        sph_neighbors_row_range(nb, cz + dz, cx - 1, cx + 1, &b, &e);
        for (j = b; j < e; ++j)
            cnt += (size_t)keeps(xi, zi, i, j, x, z, r2max, solid, kind);
    }
    return cnt;
}

/* Encodes point i's list at code (and records the point's cell): the three
 * rows' counts, then each kept candidate's offset in its row's range. The
 * offsets are gathered in tmp first, every candidate written and the count
 * moved on past the kept ones only, so that the test's outcome, about one
 * in three, is not a branch to mispredict; tmp holds every candidate and
 * one more. */
static void list_point(sph_neighbors *nb, size_t i, const double *x, const double *z,
                       const int32_t *kind, int mode, uint32_t *restrict tmp,
                       unsigned char *code)
{
    const double r2max = nb->radius * nb->radius, xi = x[i], zi = z[i];
    const int solid = mode == SPH_NEIGHBORS_SOLID_FLUID && kind[i] != SPH_FLUID;
    size_t cnt = 0, k;
    long cx, cz, dz;
    point_cell(nb, xi, zi, &cx, &cz);
    nb->keys[i] = (int32_t)(cz * nb->ncx + (cx > 0 ? cx - 1 : 0));
    for (dz = -1; dz <= 1; ++dz) {
        size_t j, b, e, row = 0;
        uint32_t *restrict o = tmp + 3 + cnt;
        sph_neighbors_row_range(nb, cz + dz, cx - 1, cx + 1, &b, &e);
        for (j = b; j < e; ++j) {
            o[row] = (uint32_t)(j - b);
            row += (size_t)keeps(xi, zi, i, j, x, z, r2max, solid, kind);
        }
        tmp[dz + 1] = (uint32_t)row;
        cnt += row;
    }
    if (nb->width == 1)
        for (k = 0; k < 3 + cnt; ++k)
            code[k] = (uint8_t)tmp[k];
    else if (nb->width == 2)
        for (k = 0; k < 3 + cnt; ++k)
            ((uint16_t *)(void *)code)[k] = (uint16_t)tmp[k];
    else
        memcpy(code, tmp, (3 + cnt) * sizeof *tmp);
}

/* The most candidates a row range of three cells holds. */
static size_t longest_range(const sph_neighbors *nb)
{
    size_t longest = 0;
    long cz, cx;
    for (cz = 0; cz < nb->ncz; ++cz)
        for (cx = 0; cx < nb->ncx; ++cx) {
            size_t b, e;
            sph_neighbors_row_range(nb, cz, cx - 1, cx + 1, &b, &e);
            if (e - b > longest)
                longest = e - b;
        }
    return longest;
}

sph_status sph_neighbors_build(sph_neighbors *nb, size_t n, const double *x,
                               const double *z, const int32_t *kind, int mode)
{
    if (!nb || !x || !z)
        return sph_fail(NULL, SPH_EINVAL, "sph_neighbors_build: nb, x, z must not be NULL");
    long i;
    size_t k, most = 0, longest, stride;
    if (mode != SPH_NEIGHBORS_ALL && mode != SPH_NEIGHBORS_SOLID_FLUID)
        return sph_fail(NULL, SPH_EINVAL, "neighbour mode %d is not an sph_neighbors_mode",
                        mode);
    if (mode == SPH_NEIGHBORS_SOLID_FLUID && !kind)
        return sph_fail(NULL, SPH_EINVAL, "neighbour mode SOLID_FLUID needs the kinds");
    if (n > nb->cell_start[nb->ncells])
        return sph_fail(NULL, SPH_ESTATE,
                        "%zu points to list but only %zu were sorted inside the grid", n,
                        (size_t)nb->cell_start[nb->ncells]);
    longest = longest_range(nb);
    /* tmp per thread: three counts, every candidate of three rows, one more */
    stride = 3 + 3 * longest + 1;
    if (!reserve((void **)&nb->offsets, &nb->off_cap, n + 1, sizeof *nb->offsets) ||
        !reserve((void **)&nb->keys, &nb->key_cap, n, sizeof *nb->keys) ||
        !reserve((void **)&nb->tmp, &nb->tmp_cap, stride * (size_t)sph_get_max_threads(),
                 sizeof *nb->tmp))
        return sph_fail(NULL, SPH_ENOMEM, "out of memory for the lists of %zu points", n);
    nb->width = longest <= UINT8_MAX ? 1 : longest <= UINT16_MAX ? 2 : 4;
#ifdef _OPENMP
#pragma omp parallel for schedule(static)
#endif
    for (i = 0; i < (long)n; ++i)
        nb->offsets[i + 1] = count_point(nb, (size_t)i, x, z, kind, mode);
    nb->offsets[0] = 0;
    nb->total = 0;
    for (k = 0; k < n; ++k) {
        const size_t c = nb->offsets[k + 1];
        most = c > most ? c : most;
        nb->total += c;
        nb->offsets[k + 1] = nb->offsets[k] + (3 + c) * (size_t)nb->width;
    }
    nb->max_count = most;
    if (!reserve((void **)&nb->code, &nb->code_cap, nb->offsets[n] + SPH_LIST_SPARE * 4, 1))
        return sph_fail(NULL, SPH_ENOMEM, "out of memory for %zu neighbour entries",
                        nb->total);
    memset(nb->code + nb->offsets[n], 0, SPH_LIST_SPARE * 4);
#ifdef _OPENMP
#pragma omp parallel
#endif
    {
#ifdef _OPENMP
        uint32_t *tmp = nb->tmp + stride * (size_t)omp_get_thread_num();
#pragma omp for schedule(static)
#else
        uint32_t *tmp = nb->tmp;
#endif
        for (i = 0; i < (long)n; ++i)
            list_point(nb, (size_t)i, x, z, kind, mode, tmp, nb->code + nb->offsets[i]);
    }
    return SPH_OK;
}

/* The three row ranges' counts are followed by the offsets, row by row.
 * Eight at a time, which vectorises: the writes past a row's end are
 * overwritten by the next row or land in the buffer's spare entries, and
 * the reads past the last list land in the code array's spare bytes. */
#if defined(__GNUC__) && !defined(__clang__)
/* each block of eight in one go (the straight-line code below), rather
 * than GCC's loop vectorisation over blocks, whose set-up costs more than
 * the two blocks of a row */
#define SPH_DECODER_ATTR __attribute__((optimize("no-tree-loop-vectorize")))
#else
#define SPH_DECODER_ATTR
#endif
#define SPH_DECODER(NAME, T)                                                      \
    SPH_DECODER_ATTR static size_t NAME(const T *restrict c, const size_t *base,     \
                                        int32_t *restrict out)                    \
    {                                                                             \
        const T *restrict e = c + 3;                                              \
        size_t cnt = 0, k;                                                        \
        int r;                                                                    \
        for (r = 0; r < 3; ++r) {                                                 \
            const int32_t b = (int32_t)base[r];                                   \
            const size_t m = c[r];                                                \
            for (k = 0; k < m; k += 8) {                                          \
                int32_t *restrict o = out + cnt + k;                              \
                const T *restrict q = e + k;                                      \
                o[0] = b + (int32_t)q[0];                                         \
                o[1] = b + (int32_t)q[1];                                         \
                o[2] = b + (int32_t)q[2];                                         \
                o[3] = b + (int32_t)q[3];                                         \
                o[4] = b + (int32_t)q[4];                                         \
                o[5] = b + (int32_t)q[5];                                         \
                o[6] = b + (int32_t)q[6];                                         \
                o[7] = b + (int32_t)q[7];                                         \
            }                                                                     \
            e += m;                                                               \
            cnt += m;                                                             \
        }                                                                         \
        return cnt;                                                               \
    }
SPH_DECODER(decode1, uint8_t)
SPH_DECODER(decode2, uint16_t)
SPH_DECODER(decode4, uint32_t)

size_t sph_neighbors_get(const sph_neighbors *nb, size_t i, int32_t *out)
{
    if (!nb || !out)
        return 0;
    const unsigned char *p = nb->code + nb->offsets[i];
    size_t base[3];
    int r;
    for (r = 0; r < 3; ++r)
        base[r] = nb->cell_start[sph_lists_row_cell(nb, i, r)];
    if (nb->width == 1)
        return decode1(p, base, out);
    if (nb->width == 2)
        return decode2((const uint16_t *)(const void *)p, base, out);
    return decode4((const uint32_t *)(const void *)p, base, out);
}

size_t sph_neighbors_max_count(const sph_neighbors *nb)
{
    if (!nb)
        return 0;
    return nb->max_count;
}

size_t sph_neighbors_total(const sph_neighbors *nb)
{
    if (!nb)
        return 0;
    return nb->total;
}
