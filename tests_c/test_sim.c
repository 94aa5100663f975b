/* Whole-run checks: still water stays still and hydrostatic, mass is
 * constant, and results do not depend on the thread count. */
#include <criterion/criterion.h>
#include <math.h>
#include <omp.h>

#include "helpers.h"
#include "../libsph/internal.h" /* the Verlet step's last-change arrays */

/* 71 x 28 = 1988 fluid particles: a 1.0 m x 0.4 m tank at dx = 0.014 m. */
static sph_sim *still_tank(sph_config *cfg)
{
    cfg->dx = 0.014;
    cfg->dt_mode = SPH_DT_CFL;
    return make_tank(cfg, 71 * 0.014, 28 * 0.014, 0.6);
}

static void still_water(int boundary, int integrator);

Test(sim, still_water_stays_still_extrapolated_walls, .timeout = 120 * TEST_TIMEOUT_SCALE)
{
    still_water(SPH_BOUNDARY_EXTRAPOLATED, SPH_INTEGRATOR_PC);
}

Test(sim, still_water_stays_still_dynamic_walls, .timeout = 120 * TEST_TIMEOUT_SCALE)
{
    still_water(SPH_BOUNDARY_DYNAMIC, SPH_INTEGRATOR_PC);
}

Test(sim, still_water_stays_still_verlet, .timeout = 120 * TEST_TIMEOUT_SCALE)
{
    still_water(SPH_BOUNDARY_EXTRAPOLATED, SPH_INTEGRATOR_VERLET);
    still_water(SPH_BOUNDARY_DYNAMIC, SPH_INTEGRATOR_VERLET);
}

static void still_water(int boundary, int integrator)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim;
    cfg.boundary = boundary;
    cfg.integrator = integrator;
    sim = still_tank(&cfg);
    sph_stats stats;
    sph_particles v;
    const double depth = 28 * 0.014, m0 = total_mass(sim);
    const double zs[3] = {0.25 * depth, 0.5 * depth, 0.75 * depth};
    double umax = 0.0, p;
    size_t i;
    int k;
    cr_assert_not_null(sim, "%s", sph_last_error());
    cr_assert(sph_sim_run(sim, 1.0, 0, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    sph_sim_stats(sim, &stats);
    cr_assert(stats.n_fluid == 1988, "fluid particles %zu", stats.n_fluid);
    cr_assert(stats.n_excluded == 0, "no exclusions (%zu)", stats.n_excluded);
    cr_assert(fabs(stats.time - 1.0) < 1e-3, "ran to 1 s (%g)", stats.time);
    sph_sim_particles(sim, &v);
    for (i = 0; i < v.n; ++i)
        if (v.kind[i] == SPH_FLUID && hypot(v.u[i], v.w[i]) > umax)
            umax = hypot(v.u[i], v.w[i]);
    /* 2% of the long-wave speed, where still water's spurious currents
     * start to carry particles off the lattice; a settled tank's are far
     * smaller */
    cr_assert(umax < 0.02 * sqrt(cfg.g * depth), "max |u| = %.4g m/s vs %.4g", umax,
              0.02 * sqrt(cfg.g * depth));
    for (k = 0; k < 3; ++k) {
        const double expect = cfg.rho0 * cfg.g * (depth - zs[k]);
        cr_assert(sph_gauge_probe(sim, 0.5, zs[k], &p, NULL, NULL) == SPH_OK, "%s",
                  sph_last_error());
        /* 5% at mid-depth, the quarter depths the same: the hydrostatic
         * profile to within what a gauge is read to. SPH's surface pressure sits at the top particle row, so the
         * profile is low by about rho g dx/2 (3.5% at mid-depth here). */
        cr_assert(fabs(p - expect) < 0.05 * expect, "P at z = %.3f: %.1f Pa vs %.1f Pa",
                  zs[k], p, expect);
    }
    /* masses are constant: the sum must match to the last bit (same order) */
    cr_assert(total_mass(sim) == m0, "total mass %.17g vs %.17g", total_mass(sim), m0);
    sph_sim_free(sim);
}

static void run_with_threads(int threads, int boundary, int integrator, sph_sim **out)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim;
    sph_particles v;
    size_t i;
    omp_set_num_threads(threads);
    cfg.boundary = boundary;
    cfg.integrator = integrator;
    sim = still_tank(&cfg);
    cr_assert_not_null(sim, "%s", sph_last_error());
    /* stir it so that every term (SPS, filter, rebuilds) is exercised */
    sph_sim_particles(sim, &v);
    for (i = 0; i < v.n; ++i)
        if (v.kind[i] == SPH_FLUID)
            v.u[i] = 0.3 * sin(9.7 * v.x[i]) * cos(6.1 * v.z[i]);
    cr_assert(sph_sim_run(sim, 1e9, 200, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    *out = sim;
}

static void compare_threads(int boundary, int integrator)
{
    sph_sim *a, *b;
    sph_particles va, vb;
    double *fa[6], *fb[6];
    int k;
    run_with_threads(1, boundary, integrator, &a);
    run_with_threads(2, boundary, integrator, &b);
    cr_assert(sph_get_max_threads() == 2, "second run used 2 threads");
    sph_sim_particles(a, &va);
    sph_sim_particles(b, &vb);
    cr_assert(va.n == vb.n, "same size");
    fa[0] = va.x; fa[1] = va.z; fa[2] = va.u; fa[3] = va.w; fa[4] = va.rho; fa[5] = va.p;
    fb[0] = vb.x; fb[1] = vb.z; fb[2] = vb.u; fb[3] = vb.w; fb[4] = vb.rho; fb[5] = vb.p;
    for (k = 0; k < 6; ++k)
        cr_assert(memcmp(fa[k], fb[k], va.n * sizeof(double)) == 0, "field %d differs", k);
    cr_assert(memcmp(va.id, vb.id, va.n * sizeof(int32_t)) == 0, "same order");
    cr_assert(sph_sim_time(a) == sph_sim_time(b), "same time");
    sph_sim_free(a);
    sph_sim_free(b);
}

Test(sim, one_and_two_threads_give_identical_bits, .timeout = 120 * TEST_TIMEOUT_SCALE)
{
    compare_threads(SPH_BOUNDARY_EXTRAPOLATED, SPH_INTEGRATOR_PC);
    compare_threads(SPH_BOUNDARY_DYNAMIC, SPH_INTEGRATOR_PC);
}

Test(sim, verlet_gives_identical_bits_on_one_and_two_threads,
     .timeout = 120 * TEST_TIMEOUT_SCALE)
{
    compare_threads(SPH_BOUNDARY_EXTRAPOLATED, SPH_INTEGRATOR_VERLET);
}

/* Verlet's first step has no last change to read: whatever its arrays held
 * before (malloc's leftovers, NaN from an earlier run) must not reach the
 * particles. Poisoning them with NaN stands in for such leftovers. */
Test(sim, verlet_first_step_ignores_what_its_arrays_held, .timeout = 60 * TEST_TIMEOUT_SCALE)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim;
    sph_stats s;
    size_t i;
    cfg.integrator = SPH_INTEGRATOR_VERLET;
    cfg.boundary = SPH_BOUNDARY_DYNAMIC; /* the walls' densities keep a last change too */
    sim = still_tank(&cfg);
    cr_assert_not_null(sim, "%s", sph_last_error());
    for (i = 0; i < sim->cap; ++i)
        sim->u0[i] = sim->w0[i] = sim->rho0[i] = NAN;
    cr_assert(sph_sim_run(sim, 1e9, 5, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    sph_sim_stats(sim, &s);
    cr_assert(s.n_excluded == 0, "%zu particles excluded", s.n_excluded);
    for (i = 0; i < sim->n; ++i)
        cr_assert(isfinite(sim->u[i]) && isfinite(sim->w[i]) && isfinite(sim->rho[i]),
                  "particle %zu not finite after the first steps", i);
    sph_sim_free(sim);
}

Test(sim, views_share_memory_and_stats_add_up)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim = still_tank(&cfg);
    sph_particles v1, v2;
    sph_stats s;
    cr_assert_not_null(sim, "%s", sph_last_error());
    sph_sim_particles(sim, &v1);
    cr_assert(sph_sim_run(sim, 1e9, 3, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    sph_sim_particles(sim, &v2);
    cr_assert(v1.x == v2.x && v1.rho == v2.rho && v1.id == v2.id, "pointers stable");
    sph_sim_stats(sim, &s);
    cr_assert(s.steps == 3 && s.n == s.n_fluid + s.n_boundary + s.n_moving + s.n_excluded,
              "counts add up");
    {
        /* pi (2h/dx)^2 lattice points lie in the support; the top rows and
         * the particles next to the walls (whose wall neighbours are not
         * counted) have fewer, hence the 25% below */
        const double q = 2.0 * sph_config_h(&cfg) / cfg.dx, full = PI * q * q;
        cr_assert(s.mean_neighbors > 0.75 * full && s.mean_neighbors < full,
                  "%.2f neighbours for %.1f in a full support", s.mean_neighbors, full);
    }
    cr_assert(s.max_mach >= 0.0 && s.max_mach < 0.1, "Mach %g", s.max_mach);
    sph_sim_free(sim);
}

/* The run's largest Mach number and density error say when and where they
 * were reached: here one fluid particle thrown at 2 m/s in still water. */
Test(sim, the_peaks_say_when_and_where)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim = still_tank(&cfg);
    sph_particles v;
    sph_stats s;
    size_t i, fast = 0;
    int32_t id;
    cr_assert_not_null(sim, "%s", sph_last_error());
    sph_sim_stats(sim, &s);
    cr_assert(isnan(s.max_mach_t) && isnan(s.max_mach_x) && isnan(s.max_density_error_z),
              "no peak before the first step");
    sph_sim_particles(sim, &v);
    for (i = 0; i < v.n; ++i)
        if (v.kind[i] == SPH_FLUID && fabs(v.x[i] - 0.3) + fabs(v.z[i] - 0.1) <
                                          fabs(v.x[fast] - 0.3) + fabs(v.z[fast] - 0.1))
            fast = i;
    v.u[fast] = 2.0;
    id = v.id[fast];
    cr_assert(sph_sim_run(sim, 1e9, 1, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    sph_sim_particles(sim, &v); /* the step may have re-sorted the store */
    for (i = 0; i < v.n && v.id[i] != id; ++i)
        ;
    sph_sim_stats(sim, &s);
    /* one step moves it 2 m/s dt, far less than the next particle's
     * distance, and its neighbours do not reach its speed in one step */
    cr_assert(s.max_mach_t == s.time, "at %g, the step ended at %g", s.max_mach_t, s.time);
    cr_assert(s.max_mach_x == v.x[i] && s.max_mach_z == v.z[i],
              "at (%g, %g), the particle is at (%g, %g)", s.max_mach_x, s.max_mach_z, v.x[i],
              v.z[i]);
    cr_assert(s.max_density_error_t == s.time && isfinite(s.max_density_error_x) &&
              isfinite(s.max_density_error_z), "density error peak at %g (%g, %g)",
              s.max_density_error_t, s.max_density_error_x, s.max_density_error_z);
    sph_sim_free(sim);
}

/* The lists' skin adapts to the flow: thin for water nearly at rest, the
 * configured largest for a fast flow (sim.c, best_skin). */
Test(sim, list_skin_follows_the_flow_speed)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim = still_tank(&cfg);
    sph_particles v;
    sph_stats slow, fast;
    size_t i;
    cr_assert_not_null(sim, "%s", sph_last_error());
    cr_assert(sph_sim_run(sim, 1e9, 20, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    sph_sim_stats(sim, &slow);
    /* settling speeds are mm/s: sqrt(0.35 d) with d ~ 1e-4 is ~0.006 */
    cr_assert(slow.list_skin >= 0.0 && slow.list_skin < 0.3 * cfg.skin,
              "skin %g at rest (largest %g)", slow.list_skin, cfg.skin);
    sph_sim_particles(sim, &v);
    for (i = 0; i < v.n; ++i)
        if (v.kind[i] == SPH_FLUID)
            v.u[i] = 10.0; /* 5 m/s gives skin 0.095 (measured), 10 m/s about 0.13 */
    cr_assert(sph_sim_run(sim, 1e9, 3, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    sph_sim_stats(sim, &fast);
    cr_assert(fast.list_skin == cfg.skin, "skin %g at 10 m/s (largest %g)", fast.list_skin,
              cfg.skin);
    cr_assert(fast.rebuilds > slow.rebuilds && fast.list_entries > slow.list_entries,
              "lists of %.1f then %.1f entries", slow.list_entries, fast.list_entries);
    sph_sim_free(sim);
}
