/* Density filters: MLS reproduces linear fields, Shepard constants,
 * near-singular MLS falls back to Shepard, and particles with a part-empty
 * kernel support (free surface, isolated) keep their density. */
#include <criterion/criterion.h>
#include <math.h>

#include "helpers.h"

static double linear_rho(double x, double z) { return 1003.7 + 41.3 * x - 27.9 * z; }

/* A patch of jittered fluid particles with density linear in x and z. */
static sph_sim *make_patch(double dx, double jitter, int kernel)
{
    sph_config cfg = sph_config_default();
    test_buf b = {0};
    sph_sim *sim;
    double *rho, *mass;
    unsigned long long st = 2024;
    size_t i;
    cfg.dx = dx;
    cfg.kernel = kernel;
    cfg.xmin = -0.1;
    cfg.xmax = 0.7;
    cfg.zmin = -0.1;
    cfg.zmax = 0.5;
    buf_fluid(&b, 0.0, 0.0, 0.6, 0.4, dx);
    for (i = 0; i < b.n; ++i) {
        b.x[i] += jitter * dx * (test_rand(&st) - 0.5);
        b.z[i] += jitter * dx * (test_rand(&st) - 0.5);
    }
    rho = malloc(b.n * sizeof *rho);
    mass = malloc(b.n * sizeof *mass);
    for (i = 0; i < b.n; ++i) {
        rho[i] = linear_rho(b.x[i], b.z[i]);
        mass[i] = rho[i] * dx * dx * (0.9 + 0.2 * test_rand(&st));
    }
    cr_assert(sph_sim_create(&sim, &cfg) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_add_particles(sim, b.n, b.x, b.z, NULL, NULL, rho, mass, b.kind,
                                    NULL) == SPH_OK, "%s", sph_last_error());
    free(rho);
    free(mass);
    buf_free(&b);
    return sim;
}

Test(filter, mls_reproduces_linear_density)
{
    int kernels[2] = {SPH_KERNEL_WENDLAND, SPH_KERNEL_CUBIC}, k;
    for (k = 0; k < 2; ++k) {
        sph_sim *sim = make_patch(0.02, 0.4, kernels[k]);
        sph_particles v;
        size_t i, fallback = 99, interior = 0;
        double worst = 0.0, worst_edge = 0.0;
        const double reach = 2.0 * 0.92 * sqrt(2.0) * 0.02;
        cr_assert(sph_filter_apply(sim, SPH_FILTER_MLS, &fallback) == SPH_OK, "%s",
                  sph_last_error());
        sph_sim_particles(sim, &v);
        for (i = 0; i < v.n; ++i) {
            const double e = fabs(v.rho[i] - linear_rho(v.x[i], v.z[i])) /
                             linear_rho(v.x[i], v.z[i]);
            const int in = v.x[i] > reach && v.x[i] < 0.6 - reach && v.z[i] > reach &&
                           v.z[i] < 0.4 - reach;
            cr_assert(isfinite(v.rho[i]), "finite density");
            if (in) {
                worst = e > worst ? e : worst;
                ++interior;
            } else if (e > worst_edge) {
                worst_edge = e;
            }
        }
        /* exact up to rounding (~1e-13): the correction makes the moments of a
         * linear function vanish whatever the particle arrangement */
        cr_assert(worst < 1e-10, "kernel %d: interior error %.3g", kernels[k], worst);
        cr_assert(interior > 200, "interior particles %zu", interior);
        /* the edges keep their density (here the linear one) or, where the
         * support is nearly full, are filtered exactly */
        cr_assert(fallback == 0, "no fallback in a full patch (%zu)", fallback);
        cr_assert(worst_edge < 1e-10, "kernel %d: edge error %.3g", kernels[k], worst_edge);
        sph_sim_free(sim);
    }
}

Test(filter, surface_rows_keep_their_density)
{
    /* an unjittered patch: its top two rows and outer two columns have the
     * support sums 0.69 and 0.93 of a flat free surface, the rest ~1.0 */
    sph_sim *sim = make_patch(0.02, 0.0, SPH_KERNEL_WENDLAND);
    sph_particles v;
    double *before;
    unsigned long long st = 7;
    size_t i, edge = 0, inner = 0, changed_inner = 0;
    const double dx = 0.02;
    sph_sim_particles(sim, &v);
    before = malloc(v.n * sizeof *before);
    for (i = 0; i < v.n; ++i) { /* noise for the filter to remove; volumes dx^2 */
        before[v.id[i]] = v.rho[i] += 2.0 * (test_rand(&st) - 0.5);
        v.mass[i] = v.rho[i] * dx * dx;
    }
    cr_assert(sph_filter_apply(sim, SPH_FILTER_MLS, NULL) == SPH_OK, "%s", sph_last_error());
    sph_sim_particles(sim, &v); /* re-sorted by cell: compare by id */
    for (i = 0; i < v.n; ++i) {
        const double old = before[v.id[i]];
        /* 0 in the outer row or column, dx in the next, ... */
        const double from_edge = fmin(fmin(v.x[i] - 0.5 * dx, 0.6 - 0.5 * dx - v.x[i]),
                                      fmin(v.z[i] - 0.5 * dx, 0.4 - 0.5 * dx - v.z[i]));
        if (from_edge < 1.5 * dx) {
            ++edge;
            cr_assert(v.rho[i] == old, "edge particle at (%g, %g) filtered: %.9g -> %.9g",
                      v.x[i], v.z[i], old, v.rho[i]);
        } else if (from_edge > 2.5 * dx) {
            ++inner;
            changed_inner += fabs(v.rho[i] - old) > 1e-6;
        }
    }
    cr_assert(edge > 150 && inner > 200, "edge %zu, inner %zu", edge, inner);
    cr_assert(changed_inner == inner, "%zu of %zu inner particles filtered", changed_inner,
              inner);
    free(before);
    sph_sim_free(sim);
}

Test(filter, shepard_keeps_constant_density)
{
    sph_sim *sim = make_patch(0.02, 0.3, SPH_KERNEL_WENDLAND);
    sph_particles v;
    size_t i;
    sph_sim_particles(sim, &v);
    for (i = 0; i < v.n; ++i)
        v.rho[i] = 1012.5;
    cr_assert(sph_filter_apply(sim, SPH_FILTER_SHEPARD, NULL) == SPH_OK, "%s",
              sph_last_error());
    sph_sim_particles(sim, &v);
    for (i = 0; i < v.n; ++i)
        cr_assert(fabs(v.rho[i] - 1012.5) < 1e-9, "Shepard of a constant: %.12g", v.rho[i]);
    sph_sim_free(sim);
}

Test(filter, mls_falls_back_where_singular)
{
    enum { LINE = 21 };
    sph_config cfg = sph_config_default();
    sph_sim *sim;
    sph_particles v;
    /* a tight collinear line (support sums 1.0-1.8, so it is filtered, but
     * its moment matrix is singular) and an isolated particle (kept) */
    double x[LINE + 1], z[LINE + 1], rho[LINE + 1];
    int32_t kind[LINE + 1];
    size_t fallback = 0, i;
    for (i = 0; i <= LINE; ++i) {
        x[i] = i < LINE ? 0.1 + 0.004 * (double)i : 0.4;
        z[i] = i < LINE ? 0.2 : 0.3;
        rho[i] = i < LINE ? 1001.0 + 0.2 * (double)i : 998.0;
        kind[i] = SPH_FLUID;
    }
    cfg.xmin = 0.0;
    cfg.xmax = 0.5;
    cfg.zmin = 0.0;
    cfg.zmax = 0.5;
    cr_assert(sph_sim_create(&sim, &cfg) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_add_particles(sim, LINE + 1, x, z, NULL, NULL, rho, NULL, kind, NULL) ==
              SPH_OK, "%s", sph_last_error());
    cr_assert(sph_filter_apply(sim, SPH_FILTER_MLS, &fallback) == SPH_OK, "%s",
              sph_last_error());
    cr_assert(fallback == LINE, "the line falls back (%zu of %d)", fallback, (int)LINE);
    sph_sim_particles(sim, &v);
    for (i = 0; i < v.n; ++i) {
        cr_assert(isfinite(v.rho[i]), "finite after fallback");
        if (v.x[i] > 0.3) {
            cr_assert(v.rho[i] == 998.0, "isolated particle kept: %g", v.rho[i]);
        } else {
            /* Shepard averages the neighbours: stays within their range */
            cr_assert(v.rho[i] >= 1001.0 && v.rho[i] <= 1005.0, "density %g in range",
                      v.rho[i]);
        }
    }
    cr_assert(sph_filter_apply(sim, 7, NULL) == SPH_EINVAL, "bad filter type");
    cr_assert(strstr(sph_last_error(), "7") != NULL, "message names it: %s",
              sph_last_error());
    sph_sim_free(sim);
}
