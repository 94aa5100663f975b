/* Equation of state, its inverse and the hydrostatic initial state. */
#include <criterion/criterion.h>
#include <math.h>

#include "helpers.h"

Test(eos, pressure_and_inverse)
{
    const double rho0 = 1000.0, b = 21.0 * 21.0 * 1000.0 / 7.0;
    const double rhos[5] = {953.17, 999.99, 1000.0, 1003.8, 1071.3};
    int k;
    cr_assert(sph_eos_pressure(rho0, rho0, b) == 0.0, "P(rho0) = 0");
    for (k = 0; k < 5; ++k) {
        const double p = sph_eos_pressure(rhos[k], rho0, b);
        const double expect = b * (pow(rhos[k] / rho0, 7.0) - 1.0);
        const double back = sph_eos_density(p, rho0, b);
        cr_assert(fabs(p - expect) <= 1e-12 * b, "P(%g) = %.12g vs pow %.12g", rhos[k], p,
                  expect);
        cr_assert(fabs(back - rhos[k]) <= 1e-12 * rhos[k], "inverse of P(%g) = %.15g",
                  rhos[k], back);
    }
    cr_assert(isnan(sph_eos_density(-2.0 * b, rho0, b)), "no density for P < -B");
}

Test(eos, hydrostatic_initialisation)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim;
    sph_particles v;
    size_t i, checked = 0;
    const double depth = 0.4137;
    cfg.dx = 0.02;
    sim = make_tank(&cfg, 0.6, depth, 0.6);
    cr_assert_not_null(sim, "tank: %s", sph_last_error());
    sph_sim_particles(sim, &v);
    for (i = 0; i < v.n; ++i) {
        const double expect = cfg.rho0 * cfg.g * (depth - v.z[i]);
        if (v.z[i] >= depth) {
            cr_assert(v.rho[i] == cfg.rho0, "rho0 above the surface");
            continue;
        }
        /* Eq. 19 inverts the EOS exactly: rounding gives ~1e-12; 1e-6 relative
         * allows for the powers of a density near rho0 */
        cr_assert(fabs(v.p[i] - expect) <= 1e-6 * expect, "P at z = %g: %.9g vs %.9g",
                  v.z[i], v.p[i], expect);
        cr_assert(fabs(v.mass[i] - v.rho[i] * cfg.dx * cfg.dx) <= 1e-12 * v.mass[i],
                  "mass = rho dx^2");
        ++checked;
    }
    cr_assert(checked > 500, "checked %zu particles", checked);
    sph_sim_free(sim);
}
