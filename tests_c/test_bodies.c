/* Moving bodies: prescribed piston and flap motions, set velocities. */
#include <criterion/criterion.h>
#include <math.h>

#include "helpers.h"


static sph_sim *paddle(int flap, sph_motion *m)
{
    sph_config cfg = sph_config_default();
    test_buf b = {0};
    sph_sim *sim;
    cfg.dx = 0.02;
    cfg.depth = 0.2;
    cfg.dt_mode = SPH_DT_CFL;
    cfg.xmin = -0.5;
    cfg.xmax = 1.0;
    cfg.zmin = -0.2;
    cfg.zmax = 0.6;
    const int nl = sph_config_wall_layers(&cfg);
    buf_wall(&b, -0.3, 0.0, 0.9, 0.0, 0.0, 1.0, cfg.dx, nl, SPH_BOUNDARY, -1);
    buf_wall(&b, 0.0, cfg.dx, 0.0, 0.35, 1.0, 0.0, cfg.dx, nl, SPH_MOVING, 0);
    buf_fluid(&b, 0.0, 0.0, 0.9, 0.2, cfg.dx);
    cr_assert(sph_sim_create(&sim, &cfg) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_add_body(sim, 0.0, flap ? 0.0 : 0.2, NULL) == SPH_OK, "body");
    cr_assert(sph_sim_add_particles(sim, b.n, b.x, b.z, NULL, NULL, NULL, NULL, b.kind,
                                    b.body) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_set_hydrostatic(sim, 0.2, 1) == SPH_OK, "hydrostatic");
    if (m)
        cr_assert(sph_sim_set_body_motion(sim, 0, m) == SPH_OK, "%s", sph_last_error());
    buf_free(&b);
    return sim;
}

Test(bodies, piston_follows_its_law)
{
    sph_motion m = {SPH_MOTION_PISTON, 0.015, 2.0 * PI / 0.8, 0.0, 0.5};
    sph_sim *sim = paddle(0, &m);
    const sph_config cfg = sph_config_default();
    const int layers = sph_config_wall_layers(&cfg);
    sph_body_state st;
    sph_particles v;
    double t, expect, xmin = 1e9;
    size_t i;
    cr_assert(sph_sim_run(sim, 0.7, 0, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    t = sph_sim_time(sim);
    expect = 0.015 * sin(2.0 * PI / 0.8 * t); /* ramp over after 0.5 s */
    cr_assert(sph_sim_body_state(sim, 0, &st) == SPH_OK, "state");
    cr_assert(fabs(st.dx - expect) < 1e-12, "X(%g) = %.15g vs %.15g", t, st.dx, expect);
    cr_assert(fabs(st.vx - 0.015 * 2.0 * PI / 0.8 * cos(2.0 * PI / 0.8 * t)) < 1e-12, "V");
    sph_sim_particles(sim, &v);
    for (i = 0; i < v.n; ++i)
        if (v.kind[i] == SPH_MOVING && v.x[i] < xmin)
            xmin = v.x[i];
    /* the last layer started at x = -(layers - 1/2) dx; it moved by exactly X */
    cr_assert(fabs(xmin - (-(layers - 0.5) * 0.02 + expect)) < 1e-12,
              "paddle particles at %.15g", xmin);
    sph_sim_free(sim);
}

Test(bodies, flap_rotates_rigidly_about_hinge)
{
    sph_motion m = {SPH_MOTION_FLAP, -0.05, 2.0 * PI / 0.8, 0.0, 0.2};
    sph_sim *sim = paddle(1, &m);
    sph_particles v;
    sph_body_state st;
    double *r0;
    size_t i;
    sph_sim_particles(sim, &v);
    r0 = malloc(v.n * sizeof *r0);
    for (i = 0; i < v.n; ++i)
        r0[v.id[i]] = hypot(v.x[i], v.z[i]);
    cr_assert(sph_sim_run(sim, 0.3, 0, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    sph_sim_particles(sim, &v);
    cr_assert(sph_sim_body_state(sim, 0, &st) == SPH_OK && st.angle != 0.0, "rotated");
    for (i = 0; i < v.n; ++i)
        if (v.kind[i] == SPH_MOVING)
            cr_assert(fabs(hypot(v.x[i], v.z[i]) - r0[v.id[i]]) < 1e-12,
                      "distance to the hinge kept");
    free(r0);
    sph_sim_free(sim);
}

Test(bodies, set_velocity_moves_body)
{
    sph_sim *sim = paddle(0, NULL);
    sph_body_state st;
    long k;
    cr_assert(sph_sim_set_body_velocity(sim, 0, 0.05, 0.0, 0.0) == SPH_OK, "set");
    for (k = 0; k < 20; ++k)
        cr_assert(sph_sim_step(sim) == SPH_OK, "%s", sph_sim_last_error(sim));
    cr_assert(sph_sim_body_state(sim, 0, &st) == SPH_OK, "state");
    cr_assert(fabs(st.dx - 0.05 * sph_sim_time(sim)) < 1e-12, "X = v t: %g", st.dx);
    cr_assert(sph_sim_set_body_velocity(sim, 0, NAN, 0.0, 0.0) == SPH_EINVAL, "NaN");
    {
        sph_motion m = {SPH_MOTION_PISTON, 0.01, 3.0, 0.0, 0.0};
        cr_assert(sph_sim_set_body_motion(sim, 0, &m) == SPH_EINVAL, "law disagrees");
        cr_assert(strstr(sph_last_error(), "starts at displacement") != NULL, "%s",
                  sph_last_error());
        m.type = 9;
        cr_assert(sph_sim_set_body_motion(sim, 0, &m) == SPH_EINVAL, "bad type");
    }
    sph_sim_free(sim);
}
