/* Loads on structures and overtopping sections against conservation laws:
 * the walls of a tank at rest carry the water's weight, a vertical wall the
 * hydrostatic thrust, and a section counts the volume that crossed it. */
#include <criterion/criterion.h>
#include <math.h>

#include "helpers.h"

#define DX 0.02
#define LENGTH (40 * DX)
#define DEPTH (20 * DX)

/* Ids of the wall particles selected by side: 0 all, 1 the right wall. */
static int32_t *wall_ids(sph_sim *sim, int side, size_t *n)
{
    sph_particles v;
    int32_t *ids;
    size_t i;
    sph_sim_particles(sim, &v);
    ids = malloc(v.n * sizeof *ids);
    *n = 0;
    for (i = 0; i < v.n; ++i)
        if (v.kind[i] == SPH_BOUNDARY && (side == 0 || (v.x[i] > LENGTH && v.z[i] > 0.0)))
            ids[(*n)++] = v.id[i];
    return ids;
}

Test(measures, walls_carry_the_weight_and_the_hydrostatic_thrust)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim;
    sph_rates r;
    sph_particles v;
    int32_t *ids, all, right;
    size_t n, i;
    double fx, fz, m, weight = 0.0, sum_ma = 0.0, thrust;
    cfg.dx = DX;
    cfg.sps = 0;
    sim = make_tank(&cfg, LENGTH, DEPTH, 0.6);
    cr_assert_not_null(sim, "%s", sph_last_error());
    ids = wall_ids(sim, 0, &n);
    cr_assert(sph_measure_add_group(sim, n, ids, &all) == SPH_OK, "%s", sph_last_error());
    free(ids);
    ids = wall_ids(sim, 1, &n);
    cr_assert(n > 0);
    cr_assert(sph_measure_add_group(sim, n, ids, &right) == SPH_OK, "%s", sph_last_error());
    free(ids);
    cr_assert(sph_forces_compute(sim) == SPH_OK, "%s", sph_last_error());
    sph_forces_rates(sim, &r);
    sph_sim_particles(sim, &v);
    for (i = 0; i < r.n; ++i)
        if (v.kind[i] == SPH_FLUID) {
            weight += v.mass[i] * cfg.g;
            sum_ma += v.mass[i] * (r.dwdt[i] + cfg.g);
        }
    cr_assert(sph_measure_force(sim, all, 0.0, 0.0, &fx, &fz, &m) == SPH_OK, "%s",
              sph_last_error());
    /* the pair terms between water and walls are all that is not weight in
     * the water's vertical momentum balance (at rest: no viscous term), so
     * the walls' load is exactly -(sum m a + weight), up to the single-
     * precision pair loop (1e-6) */
    cr_assert(fabs(fz + sum_ma) < 1e-5 * weight, "fz %g vs %g", fz, -sum_ma);
    /* and, the water being at rest, the weight itself within 1% */
    cr_assert(fabs(fz / weight + 1.0) < 0.01, "fz %g, weight %g", fz, weight);
    cr_assert(fabs(fx) < 1e-3 * weight, "no net horizontal load: %g", fx);
    /* the right wall: rho g d^2 / 2 outwards (+x), applied at d/3 */
    cr_assert(sph_measure_force(sim, right, LENGTH, 0.0, &fx, &fz, &m) == SPH_OK);
    thrust = 0.5 * cfg.rho0 * cfg.g * DEPTH * DEPTH;
    /* the lattice's surface row sits dx/2 below the level and the kernel is
     * cut at the surface and the bed corner: 5% (measured below 3%) */
    cr_assert(fabs(fx / thrust - 1.0) < 0.05, "thrust %g vs %g", fx, thrust);
    cr_assert(fabs(-m / (thrust * DEPTH / 3.0) - 1.0) < 0.1, "moment %g vs %g", m,
              -thrust * DEPTH / 3.0);
    sph_sim_free(sim);
}

Test(measures, a_section_counts_the_volume_that_crossed_it, .timeout = 60 * TEST_TIMEOUT_SCALE)
{
    /* a dam break: what crossed the section is what is now beyond it, up to
     * the compression of the water (its density changes by ~1%) */
    sph_config cfg = sph_config_default();
    test_buf b = {0};
    sph_sim *sim;
    sph_particles v;
    const double xs = 0.3;
    double vol = 0.0, beyond = 0.0;
    int32_t sec;
    size_t i;
    const int nl = sph_config_wall_layers(&cfg);
    cfg.dx = DX;
    cfg.depth = 0.3;
    cfg.dt_mode = SPH_DT_CFL;
    cfg.coefsound = 20.0;
    cfg.xmin = cfg.zmin = -(nl + 3.0) * DX;
    cfg.xmax = 1.2;
    cfg.zmax = 0.8;
    buf_wall(&b, -(nl + 0.5) * DX, 0.0, 1.0, 0.0, 0.0, 1.0, DX, nl, SPH_BOUNDARY, -1);
    buf_wall(&b, 0.0, 0.5 * DX, 0.0, 0.6, 1.0, 0.0, DX, nl, SPH_BOUNDARY, -1);
    buf_fluid(&b, 0.0, 0.0, 0.2, 0.3, DX);
    cr_assert(sph_sim_create(&sim, &cfg) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_add_particles(sim, b.n, b.x, b.z, NULL, NULL, NULL, NULL, b.kind,
                                    NULL) == SPH_OK);
    buf_free(&b);
    cr_assert(sph_sim_set_hydrostatic(sim, 0.3, 1) == SPH_OK);
    cr_assert(sph_measure_add_section(sim, xs, -1.0, 1.0, 0.0, &sec) == SPH_OK);
    cr_assert_eq(sph_measure_add_section(sim, 5.0, 0.0, 1.0, 0.0, NULL), SPH_EINVAL);
    cr_assert(sph_sim_run(sim, 0.4, 0, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    cr_assert(sph_measure_section(sim, sec, &vol) == SPH_OK);
    sph_sim_particles(sim, &v);
    for (i = 0; i < v.n_active; ++i)
        if (v.kind[i] == SPH_FLUID && v.x[i] > xs)
            beyond += v.mass[i] / v.rho[i];
    cr_assert(beyond > 0.01, "the front passed the section: %g m^3/m", beyond);
    cr_assert(fabs(vol / beyond - 1.0) < 0.02, "crossed %g, beyond %g", vol, beyond);
    sph_sim_free(sim);
}

Test(measures, wall_pressure_is_hydrostatic_at_rest)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim;
    double p;
    int k;
    cfg.dx = DX;
    sim = make_tank(&cfg, LENGTH, DEPTH, 0.6);
    cr_assert(sph_forces_compute(sim) == SPH_OK, "%s", sph_last_error());
    for (k = 1; k <= 3; ++k) {
        const double z = 0.25 * k * DEPTH;
        cr_assert(sph_measure_wall_pressure(sim, LENGTH, z, &p) == SPH_OK, "%s",
                  sph_last_error());
        /* the hydrostatic correction makes the face reading exact up to the
         * lattice's dx/2 offset of the level: 3% of rho g d */
        cr_assert(fabs(p - cfg.rho0 * cfg.g * (DEPTH - z)) < 0.03 * cfg.rho0 * cfg.g * DEPTH,
                  "z %g: p %g vs %g", z, p, cfg.rho0 * cfg.g * (DEPTH - z));
    }
    cr_assert_eq(sph_measure_wall_pressure(sim, LENGTH, 0.55, &p), SPH_ENOFLUID);
    sph_sim_free(sim);
}
