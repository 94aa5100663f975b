/* Scene builders and comparisons shared by the C tests. */
#ifndef SPH_TEST_HELPERS_H
#define SPH_TEST_HELPERS_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sph/sph.h"

#define PI 3.14159265358979323846

/* Whole-run tests' time limits are multiplied by this: make check-valgrind,
 * under which they run tens of times slower, builds with a larger one. */
#ifndef TEST_TIMEOUT_SCALE
#define TEST_TIMEOUT_SCALE 1
#endif

/* Deterministic pseudo-random numbers in [0, 1) (64-bit LCG). */
static inline double test_rand(unsigned long long *state)
{
    *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*state >> 11) / 9007199254740992.0;
}

typedef struct test_buf {
    size_t n, cap;
    double *x, *z;
    int32_t *kind, *body;
} test_buf;

static inline void buf_push(test_buf *b, double x, double z, int kind, int body)
{
    if (b->n == b->cap) {
        b->cap = b->cap ? 2 * b->cap : 1024;
        b->x = realloc(b->x, b->cap * sizeof *b->x);
        b->z = realloc(b->z, b->cap * sizeof *b->z);
        b->kind = realloc(b->kind, b->cap * sizeof *b->kind);
        b->body = realloc(b->body, b->cap * sizeof *b->body);
    }
    b->x[b->n] = x;
    b->z[b->n] = z;
    b->kind[b->n] = kind;
    b->body[b->n] = body;
    b->n++;
}

static inline void buf_free(test_buf *b)
{
    free(b->x);
    free(b->z);
    free(b->kind);
    free(b->body);
    memset(b, 0, sizeof *b);
}

/* `layers` layers of boundary particles behind the segment from (x0, z0)
 * to (x1, z1), on the side opposite to the unit normal (nx, nz) that points
 * into the fluid: the first dx/2 behind the surface, each next one dx
 * further and the odd ones shifted by dx/2 along it, so that an axis-aligned
 * wall continues the fluid lattice. */
static inline void buf_wall(test_buf *b, double x0, double z0, double x1, double z1,
                            double nx, double nz, double dx, int layers, int kind,
                            int body)
{
    const double len = hypot(x1 - x0, z1 - z0);
    const double tx = (x1 - x0) / len, tz = (z1 - z0) / len;
    const long m = (long)floor(len / dx + 1e-9);
    long i;
    int l;
    for (l = 0; l < layers; ++l)
        for (i = 0; i <= m; ++i) {
            const double s = (i + 0.5 * (l % 2)) * dx, d = (l + 0.5) * dx;
            buf_push(b, x0 + s * tx - d * nx, z0 + s * tz - d * nz, kind, body);
        }
}

/* Fluid lattice (i + 1/2) dx filling [x0, x1] x [z0, z1]. */
static inline void buf_fluid(test_buf *b, double x0, double z0, double x1, double z1,
                             double dx)
{
    const long nx = (long)floor((x1 - x0) / dx + 1e-9);
    const long nz = (long)floor((z1 - z0) / dx + 1e-9);
    long i, j;
    for (j = 0; j < nz; ++j)
        for (i = 0; i < nx; ++i)
            buf_push(b, x0 + (i + 0.5) * dx, z0 + (j + 0.5) * dx, SPH_FLUID, -1);
}

/* A closed tank [0, length] with walls of height wall_h, filled to depth
 * depth; cfg gets a domain around it. Returns the simulation (NULL on
 * failure) with hydrostatic density and mass. */
static inline sph_sim *make_tank(sph_config *cfg, double length, double depth,
                                 double wall_h)
{
    test_buf b = {0};
    sph_sim *sim = NULL;
    const double dx = cfg->dx;
    const int nl = sph_config_wall_layers(cfg);
    cfg->depth = depth;
    cfg->xmin = -(nl + 3.0) * dx;
    cfg->xmax = length + (nl + 3.0) * dx;
    cfg->zmin = -(nl + 3.0) * dx;
    cfg->zmax = wall_h + 0.5 * depth;
    buf_wall(&b, -(nl + 0.5) * dx, 0.0, length + (nl + 0.5) * dx, 0.0, 0.0, 1.0, dx, nl,
             SPH_BOUNDARY, -1);
    buf_wall(&b, 0.0, 0.5 * dx, 0.0, wall_h, 1.0, 0.0, dx, nl, SPH_BOUNDARY, -1);
    buf_wall(&b, length, 0.5 * dx, length, wall_h, -1.0, 0.0, dx, nl, SPH_BOUNDARY, -1);
    buf_fluid(&b, 0.0, 0.0, length, depth, dx);
    if (sph_sim_create(&sim, cfg) == SPH_OK &&
        sph_sim_add_particles(sim, b.n, b.x, b.z, NULL, NULL, NULL, NULL, b.kind, NULL) ==
            SPH_OK &&
        sph_sim_set_hydrostatic(sim, depth, 1) == SPH_OK) {
        buf_free(&b);
        return sim;
    }
    sph_sim_free(sim);
    buf_free(&b);
    return NULL;
}

/* Total mass of all particles, in id order so that it does not depend on
 * the current sort. */
static inline double total_mass(sph_sim *sim)
{
    sph_particles v;
    double *m, sum = 0.0;
    size_t i;
    sph_sim_particles(sim, &v);
    m = calloc(v.n, sizeof *m);
    for (i = 0; i < v.n; ++i)
        m[v.id[i]] = v.mass[i];
    for (i = 0; i < v.n; ++i)
        sum += m[i];
    free(m);
    return sum;
}

#endif
