/* Damping zones: profile of Eq. 27, time-step independence, effect. */
#include <criterion/criterion.h>
#include <math.h>

#include "helpers.h"

Test(damping, factor_profile_and_limits)
{
    const sph_damping_zone zn = {7.0, 10.0, 2.0, 5e-5};
    const double dt = 5e-5;
    double s;
    cr_assert(sph_damping_factor(&zn, 6.9, dt) == 1.0, "before the zone");
    cr_assert(sph_damping_factor(&zn, 10.0, dt) == 0.0, "stopped at its end");
    cr_assert(sph_damping_factor(&zn, 10.3, dt) == 0.0, "and beyond");
    for (s = 0.0; s < 3.0; s += 0.2371) {
        /* tau = dt reproduces the paper's per-step factor */
        const double paper = 1.0 - exp(-2.0 * (3.0 - s));
        const double f = sph_damping_factor(&zn, 7.0 + s, dt);
        cr_assert(fabs(f - paper) < 1e-14, "s = %g: %.17g vs %.17g", s, f, paper);
    }
}

Test(damping, tau_zero_is_the_papers_factor_once_per_step)
{
    const sph_damping_zone zn = {7.0, 10.0, 2.0, 0.0};
    double s;
    for (s = 0.0; s < 3.0; s += 0.2371) {
        const double paper = 1.0 - exp(-2.0 * (3.0 - s));
        /* whatever the step's length (7 + s - 7 rounds s: 1e-14) */
        cr_assert(fabs(sph_damping_factor(&zn, 7.0 + s, 1e-4) - paper) < 1e-14, "s = %g", s);
        cr_assert(fabs(sph_damping_factor(&zn, 7.0 + s, 1e-6) - paper) < 1e-14, "s = %g", s);
    }
}

Test(damping, independent_of_time_step_and_direction)
{
    const sph_damping_zone fwd = {2.0, 5.0, 2.0, 0.1}, back = {2.0, -1.0, 2.0, 0.1};
    double x;
    for (x = 2.0; x < 5.0; x += 0.3137) {
        /* two half steps damp exactly as much as one full step */
        const double one = sph_damping_factor(&fwd, x, 1e-3);
        const double half = sph_damping_factor(&fwd, x, 5e-4);
        cr_assert(fabs(one - half * half) < 1e-14, "x = %g: %.17g vs %.17g", x, one,
                  half * half);
        /* mirror zone */
        cr_assert(sph_damping_factor(&back, 4.0 - x, 1e-3) == one, "mirror at %g", x);
    }
}

/* Isolated fluid particles (further apart than 2h, so that only gravity and
 * the zone act on them) moving horizontally through a damping zone: each
 * velocity must be the initial one times the product of the factors. */
Test(damping, slows_fluid_in_zone_only_and_bad_zones)
{
    sph_config cfg = sph_config_default();
    sph_damping_zone zn = {0.4, 0.9, 2.0, 0.05};
    sph_sim *sim;
    sph_particles v;
    double x[10], z[10], u[10], expect[10];
    int32_t kind[10];
    size_t i;
    long k;
    cfg.dx = 0.02;
    cfg.dt_mode = SPH_DT_CFL;
    cfg.filter = SPH_FILTER_NONE;
    cfg.xmin = 0.0;
    cfg.xmax = 1.0;
    cfg.zmin = -5.0;
    cfg.zmax = 1.0;
    for (i = 0; i < 10; ++i) {
        x[i] = 0.05 + 0.1 * (double)i;
        z[i] = 0.5;
        u[i] = 1e-3;
        kind[i] = SPH_FLUID;
        expect[i] = 1e-3;
    }
    cr_assert(sph_sim_create(&sim, &cfg) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_add_particles(sim, 10, x, z, u, NULL, NULL, NULL, kind, NULL) ==
              SPH_OK, "%s", sph_last_error());
    cr_assert(sph_damping_add(sim, &zn) == SPH_OK, "%s", sph_last_error());
    for (k = 0; k < 50; ++k) {
        sph_stats st;
        cr_assert(sph_sim_step(sim) == SPH_OK, "%s", sph_sim_last_error(sim));
        sph_sim_stats(sim, &st);
        sph_sim_particles(sim, &v);
        for (i = 0; i < v.n; ++i)
            expect[v.id[i]] *= sph_damping_factor(&zn, v.x[i], st.last_dt);
    }
    sph_sim_particles(sim, &v);
    for (i = 0; i < v.n; ++i) {
        const double e = expect[v.id[i]];
        /* x moves by 1e-7 m over the run, so the factor is evaluated where the
         * step applied it to 1e-12 */
        cr_assert(fabs(v.u[i] - e) <= 1e-12 * 1e-3, "x = %g: u %.15g vs %.15g", v.x[i],
                  v.u[i], e);
        if (v.x[i] < 0.4)
            cr_assert(v.u[i] == 1e-3, "untouched before the zone");
        else
            cr_assert(v.u[i] < 1e-3, "slowed in the zone (%g)", v.u[i]);
    }
    zn.tau = -0.1;
    cr_assert(sph_damping_add(sim, &zn) == SPH_EINVAL, "tau < 0");
    cr_assert(strstr(sph_last_error(), "tau -0.1") != NULL, "%s", sph_last_error());
    zn.tau = 0.1;
    zn.x_end = zn.x_start;
    cr_assert(sph_damping_add(sim, &zn) == SPH_EINVAL, "zero length");
    cr_assert(sph_damping_count(sim) == 1, "one zone");
    sph_sim_free(sim);
}
