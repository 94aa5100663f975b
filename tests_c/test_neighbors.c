/* Neighbour search against an O(N^2) brute force. */
#include <criterion/criterion.h>
#include <stdlib.h>

#include "helpers.h"

#define NPTS 3000

static void check_against_brute_force(size_t n, double *x, double *z, int32_t *kind,
                                      double xmin, double zmin, double xmax, double zmax,
                                      double radius, double list_radius, int mode)
{
    sph_neighbors *nb;
    int32_t *perm = malloc(n * sizeof *perm);
    double *sx = malloc(n * sizeof *sx), *sz = malloc(n * sizeof *sz);
    int32_t *sk = malloc(n * sizeof *sk);
    char *hit = calloc(n, 1);
    int32_t *list;
    size_t i, j, n_inside, total = 0, expected_inside = 0, longest = 0;
    cr_assert(sph_neighbors_create(&nb, xmin, zmin, xmax, zmax, radius) == SPH_OK, "%s",
              sph_last_error());
    sph_neighbors_set_radius(nb, list_radius);
    cr_assert(sph_neighbors_radius(nb) == (list_radius < radius ? list_radius : radius),
              "list radius %g for %g requested, cells %g", sph_neighbors_radius(nb),
              list_radius, radius);
    radius = sph_neighbors_radius(nb);
    cr_assert(sph_neighbors_sort(nb, n, x, z, kind, perm, &n_inside) == SPH_OK, "%s",
              sph_last_error());
    for (i = 0; i < n; ++i) {
        sx[i] = x[perm[i]];
        sz[i] = z[perm[i]];
        sk[i] = kind[perm[i]];
        expected_inside += x[i] >= xmin && x[i] <= xmax && z[i] >= zmin && z[i] <= zmax;
    }
    cr_assert(n_inside == expected_inside, "inside %zu vs %zu", n_inside, expected_inside);
    for (i = 1; i < n; ++i)
        if (i >= n_inside)
            cr_assert(!(sx[i] >= xmin && sx[i] <= xmax && sz[i] >= zmin && sz[i] <= zmax),
                      "outside points sort last");
    cr_assert(sph_neighbors_build(nb, n_inside, sx, sz, sk, mode) == SPH_OK, "%s",
              sph_last_error());
    list = malloc((sph_neighbors_max_count(nb) + SPH_LIST_SPARE) * sizeof *list);
    for (i = 0; i < n_inside; ++i) {
        size_t k, brute = 0;
        const size_t cnt = sph_neighbors_get(nb, i, list);
        cr_assert(cnt <= sph_neighbors_max_count(nb), "list of %zu: %zu entries, longest %zu",
                  i, cnt, sph_neighbors_max_count(nb));
        longest = cnt > longest ? cnt : longest;
        for (k = 0; k < cnt; ++k) {
            cr_assert(k == 0 || list[k] > list[k - 1], "list of %zu ascending", i);
            hit[list[k]] = 1;
        }
        for (j = 0; j < n_inside; ++j) {
            const double dx = sx[i] - sx[j], dz = sz[i] - sz[j];
            const int want = j != i && dx * dx + dz * dz < radius * radius &&
                             (mode == SPH_NEIGHBORS_ALL || sk[i] == SPH_FLUID ||
                              sk[j] == SPH_FLUID);
            cr_assert(hit[j] == want, "point %zu (%g, %g) and %zu (%g, %g): listed %d, "
                      "brute force %d", i, sx[i], sz[i], j, sx[j], sz[j], hit[j], want);
            brute += want;
            hit[j] = 0;
        }
        cr_assert(brute == cnt, "count %zu vs %zu", cnt, brute);
        total += cnt;
    }
    cr_assert(total == sph_neighbors_total(nb), "total entries");
    cr_assert(longest == sph_neighbors_max_count(nb), "longest list %zu, reported %zu",
              longest, sph_neighbors_max_count(nb));
    sph_neighbors_free(nb);
    free(list);
    free(perm);
    free(sx);
    free(sz);
    free(sk);
    free(hit);
}

/* Random points, points exactly on cell edges and corners, domain corners
 * and a few outside the grid. */
static size_t make_points(double *x, double *z, int32_t *kind, double xmin, double zmin,
                          double xmax, double zmax, double radius, unsigned long long seed)
{
    size_t n = 0, k;
    unsigned long long st = seed;
    const double corners[4][2] = {{xmin, zmin}, {xmax, zmin}, {xmin, zmax}, {xmax, zmax}};
    for (k = 0; k < 4; ++k) {
        x[n] = corners[k][0];
        z[n] = corners[k][1];
        ++n;
    }
    for (k = 0; k < 300; ++k) {
        /* on cell edges: multiples of the cell side from the origin */
        x[n] = xmin + radius * (double)(k % 9);
        z[n] = zmin + radius * (double)((k / 9) % 6);
        if (x[n] <= xmax && z[n] <= zmax)
            ++n;
    }
    for (k = 0; k < 10; ++k) {
        x[n] = xmax + 0.1 + test_rand(&st);
        z[n] = zmin - 0.5 * test_rand(&st);
        ++n;
    }
    while (n < NPTS) {
        x[n] = xmin + (xmax - xmin) * test_rand(&st);
        z[n] = zmin + (zmax - zmin) * test_rand(&st);
        ++n;
    }
    st = seed ^ 0x9e3779b97f4a7c15ULL;
    for (k = 0; k < n; ++k)
        kind[k] = test_rand(&st) < 0.3 ? SPH_BOUNDARY : SPH_FLUID;
    return n;
}

Test(neighbors, equals_brute_force_all)
{
    static double x[NPTS], z[NPTS];
    static int32_t kind[NPTS];
    const double r = 0.0613;
    size_t n = make_points(x, z, kind, -0.137, 0.02, 0.611, 0.4931, r, 12345);
    check_against_brute_force(n, x, z, kind, -0.137, 0.02, 0.611, 0.4931, r, r,
                              SPH_NEIGHBORS_ALL);
}

Test(neighbors, equals_brute_force_solid_fluid)
{
    static double x[NPTS], z[NPTS];
    static int32_t kind[NPTS];
    const double r = 0.0407;
    size_t n = make_points(x, z, kind, 0.0, 0.0, 0.53, 0.29, r, 987654321);
    check_against_brute_force(n, x, z, kind, 0.0, 0.0, 0.53, 0.29, r, r,
                              SPH_NEIGHBORS_SOLID_FLUID);
}

/* Lists shorter than the cell side (the adaptive skin) and a request larger
 * than the cells, which the cells cannot serve and which is clamped. */
Test(neighbors, list_radius_below_the_cell_side)
{
    static double x[NPTS], z[NPTS];
    static int32_t kind[NPTS];
    const double r = 0.0613;
    size_t n = make_points(x, z, kind, -0.137, 0.02, 0.611, 0.4931, r, 777);
    check_against_brute_force(n, x, z, kind, -0.137, 0.02, 0.611, 0.4931, r, 0.6 * r,
                              SPH_NEIGHBORS_SOLID_FLUID);
    check_against_brute_force(n, x, z, kind, -0.137, 0.02, 0.611, 0.4931, r, 2.0 * r,
                              SPH_NEIGHBORS_ALL);
}

/* One cell holding all 3000 points: offsets within a row of cells no
 * longer fit one byte, and the lists are stored two bytes per entry. */
Test(neighbors, single_cell_grid_and_bad_arguments)
{
    static double x[NPTS], z[NPTS];
    static int32_t kind[NPTS];
    sph_neighbors *nb;
    /* radius larger than the domain: one cell */
    size_t n = make_points(x, z, kind, 0.0, 0.0, 0.05, 0.05, 0.2, 42);
    check_against_brute_force(n, x, z, kind, 0.0, 0.0, 0.05, 0.05, 0.2, 0.2,
                              SPH_NEIGHBORS_ALL);
    cr_assert(sph_neighbors_create(&nb, 0, 0, 1, 1, 0.0) == SPH_EINVAL, "radius 0");
    cr_assert(strstr(sph_last_error(), "radius 0") != NULL, "message: %s", sph_last_error());
    cr_assert(sph_neighbors_create(&nb, 0, 0, -1, 1, 0.1) == SPH_EINVAL, "empty domain");
    cr_assert(sph_neighbors_create(&nb, 0, 0, 1e6, 1e6, 1e-3) == SPH_ENOMEM, "absurd grid");
    cr_assert(strstr(sph_last_error(), "cells") != NULL, "message: %s", sph_last_error());
}
