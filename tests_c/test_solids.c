/* Solids the fluid may not enter: a particle thrown at one is put back in
 * front of the solid's surface, whatever the boundary model,
 * and calm water is left exactly as it was. */
#include <criterion/criterion.h>
#include <math.h>

#include "helpers.h"
#include "../libsph/internal.h" /* the cell mask is internal */

/* One fluid particle at (x, z) with velocity (u, w) above a bed (z < 0) of
 * boundary particles, in a domain deep enough that nothing leaves it. */
static sph_sim *one_particle(double x, double z, double u, double w, int boundary)
{
    sph_config cfg = sph_config_default();
    test_buf b = {0};
    sph_sim *sim = NULL;
    const double dx = 0.02;
    double uu[1], ww[1];
    size_t k;
    cfg.dx = dx;
    cfg.depth = 0.2;
    cfg.boundary = boundary;
    cfg.sps = 0;
    cfg.xmin = -0.5;
    cfg.xmax = 1.5;
    cfg.zmin = -1.0;
    cfg.zmax = 1.0;
    buf_wall(&b, -0.2, 0.0, 1.2, 0.0, 0.0, 1.0, dx, sph_config_wall_layers(&cfg),
             SPH_BOUNDARY, -1);
    cr_assert(sph_sim_create(&sim, &cfg) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_add_particles(sim, b.n, b.x, b.z, NULL, NULL, NULL, NULL, b.kind,
                                    NULL) == SPH_OK, "%s", sph_last_error());
    uu[0] = u;
    ww[0] = w;
    {
        const int32_t kind = SPH_FLUID;
        cr_assert(sph_sim_add_particles(sim, 1, &x, &z, uu, ww, NULL, NULL, &kind, NULL) ==
                  SPH_OK, "%s", sph_last_error());
    }
    for (k = 0; k < b.n; ++k)
        cr_assert(b.kind[k] == SPH_BOUNDARY);
    buf_free(&b);
    return sim;
}

static void fluid_particle(sph_sim *sim, double *x, double *z, double *u, double *w)
{
    sph_particles v;
    size_t i;
    sph_sim_particles(sim, &v);
    for (i = 0; i < v.n; ++i)
        if (v.kind[i] == SPH_FLUID) {
            *x = v.x[i]; *z = v.z[i]; *u = v.u[i]; *w = v.w[i];
            return;
        }
    cr_assert_fail("the fluid particle is gone");
}

static void thrown_at_the_bed(int boundary)
{
    /* the bed as an outline (clockwise, to check either orientation works) */
    const double bx[4] = {-0.2, -0.2, 1.2, 1.2}, bz[4] = {-0.5, 0.0, 0.0, -0.5};
    sph_sim *sim = one_particle(0.5, 0.002, 3.0, -40.0, boundary);
    sph_stats st;
    double x, z, u, w, x1, z1;
    int32_t h = -1;
    long before = 0;
    int k;
    cr_assert(sph_sim_add_solid(sim, 4, bx, bz, &h) == SPH_OK, "%s", sph_last_error());
    cr_assert(h == 0 && sph_sim_solid_count(sim) == 1);
    /* 40 m/s down from 2 mm: a step at this c0 takes it through the bed
     * unless it is put back */
    for (k = 0; k < 20; ++k) {
        cr_assert(sph_sim_step(sim) == SPH_OK, "%s", sph_sim_last_error(sim));
        fluid_particle(sim, &x, &z, &u, &w);
        /* never past the first layer's line, half a spacing into the bed */
        cr_assert(z >= -0.01, "step %d: particle at z = %g, past the first layer", k, z);
        sph_sim_stats(sim, &st);
        /* a step that put it back leaves it in front of the surface, not
         * on top of the first wall particles */
        cr_assert(st.wall_returns == before || z >= 0.0,
                  "step %d: put back to z = %g, inside the bed", k, z);
        before = st.wall_returns;
    }
    cr_assert(st.wall_returns >= 1, "returns %ld", st.wall_returns);
    cr_assert(st.n_excluded == 0, "nothing excluded (%zu)", st.n_excluded);
    /* the velocity into the bed is gone; along it the particle keeps going */
    fluid_particle(sim, &x1, &z1, &u, &w);
    cr_assert(w > -5.0, "w = %g: the 40 m/s into the bed is gone", w);
    cr_assert(u > 0.5 && x1 > 0.5, "u = %g, x = %g: it slides on along the bed", u, x1);
    sph_sim_free(sim);
}

Test(solids, a_particle_thrown_at_the_bed_stays_out_extrapolated_walls)
{
    thrown_at_the_bed(SPH_BOUNDARY_EXTRAPOLATED);
}

Test(solids, a_particle_thrown_at_the_bed_stays_out_dynamic_walls)
{
    thrown_at_the_bed(SPH_BOUNDARY_DYNAMIC);
}

Test(solids, without_an_outline_the_same_particle_goes_through)
{
    /* the counter-test: the boundary particles alone do not stop it, so the
     * test above checks the outline and not the wall's pressure */
    sph_sim *sim = one_particle(0.5, 0.002, 3.0, -40.0, SPH_BOUNDARY_EXTRAPOLATED);
    double x, z, u, w;
    int k;
    for (k = 0; k < 20; ++k)
        cr_assert(sph_sim_step(sim) == SPH_OK, "%s", sph_sim_last_error(sim));
    fluid_particle(sim, &x, &z, &u, &w);
    cr_assert(z < -0.01, "z = %g", z);
    sph_sim_free(sim);
}

/* A paddle (body 0, its face at x = 0 moving at 1 m/s into the water) and
 * one fluid particle 4 mm in front of it thrown at it at 40 m/s; with
 * outline, the paddle's outline at zero displacement. */
static sph_sim *thrown_at_the_paddle(int outline)
{
    sph_config cfg = sph_config_default();
    test_buf b = {0};
    sph_sim *sim = NULL;
    const double dx = 0.02, top = 0.4;
    const int nl = sph_config_wall_layers(&cfg);
    const double px[4] = {-nl * dx, 0.0, 0.0, -nl * dx}, pz[4] = {0.0, 0.0, top, top};
    const double x = 0.004, z = 0.2, u = -40.0, w = 0.0;
    const int32_t kind = SPH_FLUID;
    int32_t id = -1;
    cfg.dx = dx;
    cfg.depth = 0.2;
    cfg.sps = 0;
    cfg.xmin = -1.0;
    cfg.xmax = 1.5;
    cfg.zmin = -1.0;
    cfg.zmax = 1.0;
    buf_wall(&b, 0.0, 0.0, 0.0, top, 1.0, 0.0, dx, nl, SPH_MOVING, 0);
    cr_assert(sph_sim_create(&sim, &cfg) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_add_body(sim, 0.0, 0.0, &id) == SPH_OK && id == 0, "%s",
              sph_sim_last_error(sim));
    cr_assert(sph_sim_add_particles(sim, b.n, b.x, b.z, NULL, NULL, NULL, NULL, b.kind,
                                    b.body) == SPH_OK, "%s", sph_sim_last_error(sim));
    cr_assert(sph_sim_add_particles(sim, 1, &x, &z, &u, &w, NULL, NULL, &kind, NULL) ==
              SPH_OK, "%s", sph_sim_last_error(sim));
    cr_assert(sph_sim_set_body_velocity(sim, 0, 1.0, 0.0, 0.0) == SPH_OK);
    if (outline)
        cr_assert(sph_sim_add_body_solid(sim, 0, 4, px, pz, NULL) == SPH_OK, "%s",
                  sph_sim_last_error(sim));
    buf_free(&b);
    return sim;
}

Test(solids, a_particle_thrown_at_a_moving_paddle_stays_in_front_of_it)
{
    sph_sim *sim = thrown_at_the_paddle(1);
    sph_body_state bs;
    sph_stats st;
    double x, z, u, w;
    int k;
    for (k = 0; k < 20; ++k) {
        cr_assert(sph_sim_step(sim) == SPH_OK, "%s", sph_sim_last_error(sim));
        fluid_particle(sim, &x, &z, &u, &w);
        sph_sim_body_state(sim, 0, &bs);
        /* never past the paddle's first layer, wherever the paddle is now */
        cr_assert(x >= bs.dx - 0.01, "step %d: x = %g behind the face at %g", k, x, bs.dx);
    }
    sph_sim_stats(sim, &st);
    cr_assert(st.wall_returns >= 1, "returns %ld", st.wall_returns);
    /* the velocity into the paddle, relative to the paddle, is gone: the
     * particle moves off at least as fast as the face */
    cr_assert(u >= 1.0 - 1e-9, "u = %g", u);
    sph_sim_free(sim);
}

Test(solids, without_its_outline_the_paddle_lets_the_particle_through)
{
    sph_sim *sim = thrown_at_the_paddle(0);
    sph_body_state bs;
    double x, z, u, w;
    int k;
    for (k = 0; k < 20; ++k)
        cr_assert(sph_sim_step(sim) == SPH_OK, "%s", sph_sim_last_error(sim));
    fluid_particle(sim, &x, &z, &u, &w);
    sph_sim_body_state(sim, 0, &bs);
    cr_assert(x < bs.dx - 0.01, "x = %g, face at %g", x, bs.dx);
    sph_sim_free(sim);
}

Test(solids, a_particle_crossing_a_corner_ends_outside_both_solids)
{
    /* a step (a box on the bed) hit from above near its edge, moving down
     * and to the right: whichever faces it crosses, it ends outside */
    const double bx[4] = {-0.2, 1.2, 1.2, -0.2}, bz[4] = {-0.5, -0.5, 0.0, 0.0};
    const double sx[4] = {0.6, 1.0, 1.0, 0.6}, sz[4] = {0.0, 0.0, 0.2, 0.2};
    sph_sim *sim = one_particle(0.59, 0.205, 30.0, -30.0, SPH_BOUNDARY_EXTRAPOLATED);
    double x, z, u, w;
    int k;
    cr_assert(sph_sim_add_solid(sim, 4, bx, bz, NULL) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_add_solid(sim, 4, sx, sz, NULL) == SPH_OK, "%s", sph_last_error());
    for (k = 0; k < 30; ++k) {
        cr_assert(sph_sim_step(sim) == SPH_OK, "%s", sph_sim_last_error(sim));
        fluid_particle(sim, &x, &z, &u, &w);
        cr_assert(z >= -0.01 && !(x > 0.61 && x < 0.99 && z < 0.19),
                  "step %d: (%g, %g) is past a solid's first layer", k, x, z);
    }
    sph_sim_free(sim);
}

Test(solids, calm_water_is_unchanged_by_its_outlines, .timeout = 60 * TEST_TIMEOUT_SCALE)
{
    /* no particle of still water reaches a wall's surface: the run with the
     * tank's outlines must equal the run without to the last bit */
    sph_config cfg = sph_config_default();
    sph_sim *a, *b;
    sph_particles va, vb;
    sph_stats st;
    const double L = 40 * 0.02, D = 20 * 0.02, T = 4 * 0.02;
    const double bx[4] = {-T, L + T, L + T, -T}, bz[4] = {-T, -T, 0.0, 0.0};
    const double lx[4] = {-T, 0.0, 0.0, -T}, lz[4] = {-T, -T, 0.6, 0.6};
    const double rx[4] = {L, L + T, L + T, L}, rz[4] = {-T, -T, 0.6, 0.6};
    cfg.dx = 0.02;
    a = make_tank(&cfg, L, D, 0.6);
    b = make_tank(&cfg, L, D, 0.6);
    cr_assert(a && b, "%s", sph_last_error());
    cr_assert(sph_sim_add_solid(b, 4, bx, bz, NULL) == SPH_OK &&
              sph_sim_add_solid(b, 4, lx, lz, NULL) == SPH_OK &&
              sph_sim_add_solid(b, 4, rx, rz, NULL) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_run(a, 1e9, 150, NULL) == SPH_OK, "%s", sph_sim_last_error(a));
    cr_assert(sph_sim_run(b, 1e9, 150, NULL) == SPH_OK, "%s", sph_sim_last_error(b));
    sph_sim_stats(b, &st);
    cr_assert(st.wall_returns == 0, "returns %ld", st.wall_returns);
    sph_sim_particles(a, &va);
    sph_sim_particles(b, &vb);
    cr_assert(va.n == vb.n);
    cr_assert(memcmp(va.x, vb.x, va.n * sizeof(double)) == 0 &&
              memcmp(va.z, vb.z, va.n * sizeof(double)) == 0 &&
              memcmp(va.rho, vb.rho, va.n * sizeof(double)) == 0, "the runs differ");
    sph_sim_free(a);
    sph_sim_free(b);
}

Test(solids, bad_outlines_are_refused)
{
    sph_sim *sim = one_particle(0.5, 0.1, 0.0, 0.0, SPH_BOUNDARY_EXTRAPOLATED);
    const double x[3] = {0.0, 1.0, 2.0}, z[3] = {0.0, 0.0, 0.0};
    const double xn[3] = {0.0, NAN, 1.0}, zn[3] = {0.0, 1.0, 0.0};
    cr_assert(sph_sim_add_solid(sim, 2, x, z, NULL) == SPH_EINVAL);
    cr_assert(strstr(sph_sim_last_error(sim), "at least 3"), "%s", sph_sim_last_error(sim));
    cr_assert(sph_sim_add_solid(sim, 3, x, z, NULL) == SPH_EINVAL);
    cr_assert(strstr(sph_sim_last_error(sim), "zero area"), "%s", sph_sim_last_error(sim));
    cr_assert(sph_sim_add_solid(sim, 3, xn, zn, NULL) == SPH_EINVAL);
    cr_assert(strstr(sph_sim_last_error(sim), "vertex 1"), "%s", sph_sim_last_error(sim));
    cr_assert(sph_sim_add_body_solid(sim, 0, 3, x, z, NULL) == SPH_EINVAL);
    cr_assert(strstr(sph_sim_last_error(sim), "body 0 does not exist"), "%s",
              sph_sim_last_error(sim));
    cr_assert(sph_sim_solid_count(sim) == 0, "nothing was added");
    sph_sim_free(sim);
}

/* The test's own even-odd rule, and the distance to the nearest edge. */
static int in_outline(size_t n, const double *x, const double *z, double px, double pz,
                      double *dmin)
{
    size_t k, j;
    int in = 0;
    *dmin = HUGE_VAL;
    for (k = 0, j = n - 1; k < n; j = k++) {
        const double qx = x[k] - x[j], qz = z[k] - z[j];
        double f = ((px - x[j]) * qx + (pz - z[j]) * qz) / (qx * qx + qz * qz);
        f = f < 0.0 ? 0.0 : f > 1.0 ? 1.0 : f;
        *dmin = fmin(*dmin, hypot(x[j] + f * qx - px, z[j] + f * qz - pz));
        if ((z[k] > pz) != (z[j] > pz) && px < x[j] + (pz - z[j]) * qx / qz)
            in = !in;
    }
    return in;
}

/* A tank's outline boxes the whole fluid, so the bounding box alone sends
 * every particle to the exact test; the cell mask must clear most of the
 * fluid and never a point inside the outline. */
Test(solids, the_cell_mask_never_clears_a_point_inside_a_tank_outline)
{
    sph_sim *sim = one_particle(0.5, 0.1, 0.0, 0.0, SPH_BOUNDARY_EXTRAPOLATED);
    /* a U (bed and two walls, 0.2 m thick) with a 1:3 slope on the right:
     * concave, with edges along and across the cells */
    const double x[] = {-0.2, 1.4, 1.4, 1.2, 1.2, 0.6, 0.0, 0.0, -0.2};
    const double z[] = {-0.2, -0.2, 0.8, 0.8, 0.2, 0.0, 0.0, 0.8, 0.8};
    const size_t n = sizeof x / sizeof x[0];
    const sph_solid *sol;
    long k, inside = 0, cleared = 0, water = 0;
    unsigned seed = 12345u;
    cr_assert(sph_sim_add_solid(sim, n, x, z, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    sol = &sim->solids[0];
    cr_assert(sol->mask, "a fixed solid has a mask");
    for (k = 0; k < 400000; ++k) {
        double px, pz, d;
        int in;
        seed = seed * 1664525u + 1013904223u;
        px = -0.3 + 1.8 * (seed >> 8) / 16777216.0;
        seed = seed * 1664525u + 1013904223u;
        pz = -0.3 + 1.2 * (seed >> 8) / 16777216.0;
        in = in_outline(n, x, z, px, pz, &d);
        if (d < 1e-9)
            continue; /* on an edge either answer is right */
        if (in) {
            ++inside;
            cr_assert(sph_solids_near(sol, 1, px, pz), "(%.9f, %.9f) is inside but cleared",
                      px, pz);
        } else if (px > 0.1 && px < 1.1 && pz > 0.3 && pz < 0.7) {
            /* open water more than 2.5 spacings from any face */
            ++water;
            cleared += !sph_solids_near(sol, 1, px, pz);
        }
    }
    cr_assert(inside > 50000, "the sample reached the outline (%ld points)", inside);
    cr_assert(cleared == water, "open water is cleared (%ld of %ld)", cleared, water);
    sph_sim_free(sim);
}

/* A fluid particle in the bottom row (half a spacing above the bed) that a
 * paddle on the bed slowly overruns. Once it has got inside the paddle's
 * outline without crossing an edge in that step, the edge nearest to it is
 * the paddle's lower edge, which lies on the bed and is no face the water
 * touches: put back through it, the particle went into the bed and came out
 * behind the paddle. Edges buried in another solid are not faces. */
static void overrun_on_the_bed(double z)
{
    sph_sim *sim = one_particle(0.5, 0.1, 0.0, 0.0, SPH_BOUNDARY_EXTRAPOLATED);
    const double dx = sim->cfg.dx;
    const int nl = sph_config_wall_layers(&sim->cfg);
    const double bx[4] = {-1.0, -1.0, 1.5, 1.5}, bz[4] = {-0.5, 0.0, 0.0, -0.5};
    const double px[4] = {-nl * dx, 0.0, 0.0, -nl * dx}, pz[4] = {0.0, 0.0, 0.4, 0.4};
    double x = -0.3 * dx, zz = z, u = 0.0, w = 0.0;
    int32_t id = -1;
    int k, returned = 0;
    cr_assert(sph_sim_add_body(sim, 0.0, 0.0, &id) == SPH_OK && id == 0, "%s",
              sph_sim_last_error(sim));
    cr_assert(sph_sim_add_solid(sim, 4, bx, bz, NULL) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_add_body_solid(sim, 0, 4, px, pz, NULL) == SPH_OK, "%s",
              sph_sim_last_error(sim));
    /* the paddle advances a twentieth of a spacing a step relative to the
     * particle, which starts inside its first half spacing */
    for (k = 0; k < 80; ++k) {
        const double x0 = x, z0 = zz;
        x -= 0.05 * dx;
        returned += sph_solids_put_back(sim, x0, z0, &x, &zz, &u, &w);
        cr_assert(x >= -0.5 * dx - 1e-12, "step %d: (%g, %g) is past the paddle's first "
                  "layer (x = %g)", k, x, zz, -0.5 * dx);
        cr_assert(zz >= -1e-12, "step %d: put into the bed to z = %g", k, zz);
    }
    cr_assert(returned >= 1, "the paddle's face put it back (%d returns)", returned);
    sph_sim_free(sim);
}

Test(solids, a_particle_overrun_on_the_bed_stays_in_front_of_the_paddle)
{
    overrun_on_the_bed(0.5 * 0.02 + 1e-4);
}

Test(solids, a_particle_overrun_just_below_the_bottom_row_stays_in_front_too)
{
    overrun_on_the_bed(0.5 * 0.02 - 1e-4);
}

/* A particle inside a dike's crest, just behind the line of the short face
 * where the crest drops to a lower plateau, that keeps moving down. Only
 * its distance to that face's line was checked, and it is less than half a
 * spacing all the way down, so the particle was never put back and sank
 * through the dike (seen at dx 0.02 m in overtopping_irregular, 0.29 m below
 * the crest). Its distance to the outline is what says how deep it is. */
Test(solids, a_particle_sinking_behind_a_short_face_is_put_back)
{
    const double dx = 0.02, layer = 0.5 * dx;
    const double bx[4] = {-1.0, -1.0, 2.5, 2.5}, bz[4] = {-0.5, 0.0, 0.0, -0.5};
    const double dkx[6] = {0.0, 1.5, 1.6, 1.6, 2.4, 2.4};
    const double dkz[6] = {0.0, 0.5, 0.5, 0.42, 0.42, 0.0};
    sph_sim *sim = one_particle(0.5, 0.1, 0.0, 0.0, SPH_BOUNDARY_EXTRAPOLATED);
    double x = 1.6 - 0.2 * dx, z = 0.5 - 0.3 * dx, u = 0.0, w = -0.5;
    int k, returned = 0;
    cr_assert(sph_sim_add_solid(sim, 4, bx, bz, NULL) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_add_solid(sim, 6, dkx, dkz, NULL) == SPH_OK, "%s", sph_last_error());
    for (k = 0; k < 400; ++k) {
        const double x0 = x, z0 = z;
        double d;
        z -= 0.05 * dx;
        returned += sph_solids_put_back(sim, x0, z0, &x, &z, &u, &w);
        /* it walks down to 0.1 m above the base, so the base is never nearest */
        cr_assert(!in_outline(6, dkx, dkz, x, z, &d) || d <= layer * (1.0 + 1e-9),
                  "step %d: (%g, %g) is %g m inside the dike", k, x, z, d);
    }
    cr_assert(returned >= 1, "it was put back (%d returns)", returned);
    sph_sim_free(sim);
}
