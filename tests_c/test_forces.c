/* Pair forces: momentum conservation and the direction of the pressure
 * force. */
#include <criterion/criterion.h>
#include <math.h>

#include "helpers.h"
#include "../libsph/internal.h"        /* the lists' width is internal */
#include "../libsph/neighbors_lists.h"

/* XSPH and density diffusion for the patches that follow (0: off), and
 * their lattice spacing in units of dx. */
static int patch_xsph, patch_ddt;
static double patch_spacing = 1.0;

/* Fluid-only patch with random velocities and densities. */
static sph_sim *random_patch(int kernel, int visc, int sps)
{
    sph_config cfg = sph_config_default();
    test_buf b = {0};
    sph_sim *sim;
    double *u, *w, *rho;
    unsigned long long st = 777;
    size_t i;
    cfg.dx = 0.01;
    cfg.kernel = kernel;
    cfg.viscosity = visc;
    cfg.alpha = 0.3;
    cfg.nu = 1e-3;
    cfg.sps = sps;
    cfg.xsph = patch_xsph;
    cfg.delta = patch_ddt ? 0.1 : 0.0;
    cfg.xmin = -0.1;
    cfg.xmax = 0.4;
    cfg.zmin = -0.1;
    cfg.zmax = 0.4;
    buf_fluid(&b, 0.0, 0.0, 0.3, 0.25, patch_spacing * cfg.dx);
    u = malloc(b.n * sizeof *u);
    w = malloc(b.n * sizeof *w);
    rho = malloc(b.n * sizeof *rho);
    for (i = 0; i < b.n; ++i) {
        b.x[i] += 0.3 * cfg.dx * (test_rand(&st) - 0.5);
        b.z[i] += 0.3 * cfg.dx * (test_rand(&st) - 0.5);
        u[i] = 0.4 * (test_rand(&st) - 0.5);
        w[i] = 0.4 * (test_rand(&st) - 0.5);
        rho[i] = 1000.0 + 8.0 * (test_rand(&st) - 0.3);
    }
    cr_assert(sph_sim_create(&sim, &cfg) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_add_particles(sim, b.n, b.x, b.z, u, w, rho, NULL, b.kind, NULL) ==
              SPH_OK, "%s", sph_last_error());
    free(u);
    free(w);
    free(rho);
    buf_free(&b);
    return sim;
}

Test(forces, momentum_conserved_in_fluid_patch)
{
    int kernel, visc, sps;
    for (kernel = 0; kernel < 2; ++kernel)
        for (visc = 0; visc < 2; ++visc)
            for (sps = 0; sps < 2; ++sps) {
                sph_sim *sim = random_patch(kernel, visc, sps);
                sph_rates r;
                sph_particles v;
                sph_config cfg;
                double px = 0.0, pz = 0.0, scale = 0.0;
                size_t i;
                sph_sim_config(sim, &cfg);
                cr_assert(sph_forces_compute(sim) == SPH_OK, "%s", sph_last_error());
                /* SPS stresses lag one evaluation: the second one uses them */
                cr_assert(sph_forces_compute(sim) == SPH_OK, "%s", sph_last_error());
                sph_forces_rates(sim, &r);
                sph_sim_particles(sim, &v);
                for (i = 0; i < r.n; ++i) {
                    px += v.mass[i] * r.dudt[i];
                    pz += v.mass[i] * (r.dwdt[i] + cfg.g);
                    scale += v.mass[i] * (fabs(r.dudt[i]) + fabs(r.dwdt[i] + cfg.g));
                }
                /* every pair term is antisymmetric up to the single-precision
                 * rounding of its factors (relative 6e-8, random in sign);
                 * over ~1e5 terms they leave under 1e-7 of the total magnitude
                 * (measured: 2e-9) */
                cr_assert(fabs(px) < 1e-7 * scale && fabs(pz) < 1e-7 * scale,
                          "kernel %d visc %d sps %d: sum m a = (%g, %g), scale %g", kernel,
                          visc, sps, px, pz, scale);
                cr_assert(scale > 0.0, "forces are not all zero");
                sph_sim_free(sim);
            }
}

Test(forces, pressure_pushes_pair_apart_and_gravity_acts)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim;
    sph_rates r;
    sph_particles v;
    double x[2] = {0.2, 0.215}, z[2] = {0.2, 0.2}, rho[2] = {1010.0, 1010.0};
    int32_t kind[2] = {SPH_FLUID, SPH_FLUID};
    size_t ia;
    cfg.xmin = cfg.zmin = 0.0;
    cfg.xmax = cfg.zmax = 0.5;
    cfg.sps = 0;
    cr_assert(sph_sim_create(&sim, &cfg) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_add_particles(sim, 2, x, z, NULL, NULL, rho, NULL, kind, NULL) ==
              SPH_OK, "%s", sph_last_error());
    cr_assert(sph_forces_compute(sim) == SPH_OK, "%s", sph_last_error());
    sph_forces_rates(sim, &r);
    sph_sim_particles(sim, &v);
    ia = v.x[0] < v.x[1] ? 0 : 1;
    cr_assert(r.dudt[ia] < 0.0 && r.dudt[1 - ia] > 0.0, "compressed pair repels: %g %g",
              r.dudt[ia], r.dudt[1 - ia]);
    cr_assert(fabs(r.dwdt[0] + cfg.g) < 1e-12, "only gravity vertically: %g", r.dwdt[0]);
    cr_assert(r.drhodt[0] == 0.0, "no relative velocity, no density change");
    sph_sim_free(sim);
}

/* The SPS stress (Eq. 10-11) must act as an eddy viscosity: on a shear flow
 * u = U sin(k z) its divergence is d/dz[(Cs dx)^2 |u'| u'] = 2 (Cs dx)^2
 * |u'| u'', which opposes u where u' and u'' are both non-zero (at
 * kz = pi/4 it is negative, at kz = 5 pi/4 positive). The difference of the
 * rates with and without SPS isolates it: both see the same pressures. */
static double sps_effect(int sps, double zq, double *u_at)
{
    const double dx = 0.01, U = 0.5, k = 2.0 * PI / 0.2;
    sph_config cfg = sph_config_default();
    test_buf b = {0};
    sph_sim *sim;
    sph_rates r;
    sph_particles v;
    double *u, sum = 0.0;
    size_t i, n = 0;
    cfg.dx = dx;
    cfg.sps = sps;
    cfg.nu = 0.0;
    cfg.xmin = cfg.zmin = -0.1;
    cfg.xmax = 0.5;
    cfg.zmax = 0.5;
    buf_fluid(&b, 0.0, 0.0, 0.4, 0.4, dx);
    u = malloc(b.n * sizeof *u);
    for (i = 0; i < b.n; ++i)
        u[i] = U * sin(k * b.z[i]);
    cr_assert(sph_sim_create(&sim, &cfg) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_add_particles(sim, b.n, b.x, b.z, u, NULL, NULL, NULL, b.kind, NULL) ==
              SPH_OK);
    free(u);
    buf_free(&b);
    /* SPS stresses lag one evaluation: the second uses the first's */
    cr_assert(sph_forces_compute(sim) == SPH_OK && sph_forces_compute(sim) == SPH_OK);
    sph_forces_rates(sim, &r);
    sph_sim_particles(sim, &v);
    for (i = 0; i < r.n; ++i)  /* the interior, a band at height zq */
        if (fabs(v.z[i] - zq) < 0.6 * dx && v.x[i] > 0.1 && v.x[i] < 0.3) {
            sum += r.dudt[i];
            *u_at = v.u[i];
            ++n;
        }
    sph_sim_free(sim);
    cr_assert(n > 0);
    return sum / (double)n;
}

Test(forces, sps_stress_dissipates_a_shear_flow)
{
    /* kz = pi/4 and 5 pi/4 on the lattice: z = 0.025 + 0.2 m and 0.125 + 0.2 m */
    const double zs[2] = {0.225, 0.325};
    int k;
    for (k = 0; k < 2; ++k) {
        double u_at = 0.0;
        const double with = sps_effect(1, zs[k], &u_at), without = sps_effect(0, zs[k], &u_at);
        const double d = with - without;
        cr_assert(d * u_at < 0.0, "z %g: SPS adds %g to du/dt where u = %g (must oppose it)",
                  zs[k], d, u_at);
        /* and its size: 2 (Cs dx)^2 |u'| u'' = 0.0112 m/s^2 at these heights;
         * the kernel (radius a fifth of the wavelength) smooths each of the
         * two derivatives of the sine by about 15%: between 0.5 and 1.05 of
         * it (measured 0.72) */
        cr_assert(fabs(d) / 0.0112 > 0.5 && fabs(d) / 0.0112 < 1.05,
                  "z %g: |SPS term| %g vs 0.0112", zs[k], fabs(d));
    }
}

/* The AVX2 loop and the portable one (SPH_SCALAR=1) compute the same rates,
 * up to single-precision rounding of differently ordered sums. */
static void loops_agree(int width)
{
    int kernel, visc, sps, extra;
    for (extra = 0; extra < 4; ++extra)  /* XSPH and density diffusion on and off */
    for (kernel = 0; kernel < 2; ++kernel)
        for (visc = 0; visc < 2; ++visc)
            for (sps = 0; sps < 2; ++sps) {
                sph_sim *a, *b;
                patch_xsph = extra & 1;
                patch_ddt = extra >> 1;
                a = random_patch(kernel, visc, sps);
                b = random_patch(kernel, visc, sps);
                sph_rates ra, rb;
                double scale = 0.0, diff = 0.0, dscale = 0.0, ddiff = 0.0;
                size_t i;
                cr_assert(sph_forces_compute(a) == SPH_OK && sph_forces_compute(a) == SPH_OK);
                cr_assert(a->nb->width == width, "lists of %d bytes, %d expected",
                          a->nb->width, width);
                setenv("SPH_SCALAR", "1", 1);
                cr_assert(sph_forces_compute(b) == SPH_OK && sph_forces_compute(b) == SPH_OK);
                unsetenv("SPH_SCALAR");
                sph_forces_rates(a, &ra);
                sph_forces_rates(b, &rb);
                for (i = 0; i < ra.n; ++i) {
                    scale = fmax(scale, fabs(ra.dudt[i]) + fabs(ra.dwdt[i]));
                    diff = fmax(diff, fabs(ra.dudt[i] - rb.dudt[i]) + fabs(ra.dwdt[i] - rb.dwdt[i]));
                    dscale = fmax(dscale, fabs(ra.drhodt[i]));
                    ddiff = fmax(ddiff, fabs(ra.drhodt[i] - rb.drhodt[i]));
                }
                /* sums of ~50 float terms of mixed sign, cancelling to a few
                 * per cent of their size: 1e-4 of the largest rate */
                cr_assert(diff < 1e-4 * scale && ddiff < 1e-4 * dscale,
                          "kernel %d visc %d sps %d xsph %d ddt %d: accelerations differ "
                          "by %g (of %g), density rates by %g (of %g)", kernel, visc, sps,
                          patch_xsph, patch_ddt, diff, scale, ddiff, dscale);
                sph_sim_free(a);
                sph_sim_free(b);
            }
    patch_xsph = patch_ddt = 0;
}

Test(forces, avx2_and_portable_loops_agree)
{
    loops_agree(1);
}

/* A lattice 0.4 dx apart puts about 350 points in a row's three cells, so
 * the lists take two bytes an entry, which the AVX2 loop decodes through
 * sph_neighbors_get; the sums are then over about 300 neighbours. */
Test(forces, avx2_and_portable_loops_agree_on_two_byte_lists)
{
    patch_spacing = 0.4;
    loops_agree(2);
    patch_spacing = 1.0;
}
