/* Every error path: bad configuration, bad input, NaN injection, a time step
 * above the limit, particles escaping, absurd sizes. */
#include <criterion/criterion.h>
#include <math.h>
#include <stdio.h>

#include "helpers.h"

#define EXPECT_MSG(text)                                                              \
    cr_assert(strstr(sph_last_error(), text) != NULL, "message '%s' lacks '%s'",      \
              sph_last_error(), text)

Test(errors, bad_configuration_values)
{
    sph_config c;
    sph_sim *sim = NULL;
#define BAD(stmt, msg)                                                                \
    do {                                                                              \
        c = sph_config_default();                                                     \
        stmt;                                                                         \
        cr_assert(sph_config_check(&c) == SPH_EINVAL, "%s accepted", #stmt);          \
        EXPECT_MSG(msg);                                                              \
        cr_assert(sph_sim_create(&sim, &c) == SPH_EINVAL && sim == NULL, "create");   \
    } while (0)
    BAD(c.dx = -0.01, "dx -0.01");
    BAD(c.dx = NAN, "dx nan");
    BAD(c.coefh = 0.0, "coefh 0");
    BAD(c.kernel = 5, "kernel 5");
    BAD(c.rho0 = 0.0, "rho0 0");
    BAD(c.g = -9.81, "g -9.81");
    BAD(c.depth = 0.0, "depth 0");
    BAD(c.coefsound = -1.0, "coefsound -1");
    BAD(c.viscosity = 3, "viscosity 3");
    BAD(c.alpha = -0.1, "alpha -0.1");
    BAD(c.nu = INFINITY, "nu inf");
    BAD(c.sps = 2, "sps 2");
    BAD(c.xsph = -1, "xsph -1");
    BAD(c.filter = 9, "filter 9");
    BAD(c.filter_period = 0, "filter_period 0");
    BAD(c.dt_mode = 4, "dt_mode 4");
    BAD((c.dt_mode = SPH_DT_FIXED, c.dt = 0.0), "dt 0");
    BAD(c.coefh = 3.5, "coefh 3.5 must be in [0.5, 3]");
    BAD(c.cfl = 1.5, "cfl 1.5");
    BAD(c.cfl_max = 0.0, "cfl_max 0");
    BAD(c.xmax = c.xmin, "domain x range");
    BAD(c.zmin = NAN, "domain z range");
    BAD(c.skin = -0.2, "skin -0.2");
    BAD(c.boundary = 2, "boundary 2");
    BAD(c.boundary_rho_floor = 3, "boundary_rho_floor 3");
#undef BAD
    cr_assert(sph_config_check(NULL) == SPH_EINVAL, "NULL config");
    c = sph_config_default();
    cr_assert(sph_config_check(&c) == SPH_OK, "defaults are valid");
}

Test(errors, every_limit_in_the_table_is_enforced)
{
    int n = 0;
    const sph_config_limit *lim = sph_config_limits(&n);
    cr_assert(n >= 16 && lim != NULL, "%d limits", n);
    for (int i = 0; i < n; i++) {
        sph_config c = sph_config_default();
        c.dt_mode = SPH_DT_FIXED; /* so that dt is checked too */
        /* find the field by trying the bound: a value just below lo (or at an
         * open lo) must be refused with a message that names the field */
        double *field = NULL;
        if (!strcmp(lim[i].name, "dx")) field = &c.dx;
        else if (!strcmp(lim[i].name, "coefh")) field = &c.coefh;
        else if (!strcmp(lim[i].name, "rho0")) field = &c.rho0;
        else if (!strcmp(lim[i].name, "g")) field = &c.g;
        else if (!strcmp(lim[i].name, "depth")) field = &c.depth;
        else if (!strcmp(lim[i].name, "coefsound")) field = &c.coefsound;
        else if (!strcmp(lim[i].name, "alpha")) field = &c.alpha;
        else if (!strcmp(lim[i].name, "nu")) field = &c.nu;
        else if (!strcmp(lim[i].name, "cs")) field = &c.cs;
        else if (!strcmp(lim[i].name, "ci")) field = &c.ci;
        else if (!strcmp(lim[i].name, "xsph_eps")) field = &c.xsph_eps;
        else if (!strcmp(lim[i].name, "delta")) field = &c.delta;
        else if (!strcmp(lim[i].name, "dt")) field = &c.dt;
        else if (!strcmp(lim[i].name, "cfl")) field = &c.cfl;
        else if (!strcmp(lim[i].name, "cfl_max")) field = &c.cfl_max;
        else if (!strcmp(lim[i].name, "skin")) field = &c.skin;
        cr_assert_not_null(field, "limit %s is not a known field", lim[i].name);
        cr_assert(sph_config_check(&c) == SPH_OK, "default %s passes", lim[i].name);
        *field = lim[i].lo_open ? lim[i].lo : lim[i].lo - 1e-3 * (1.0 + fabs(lim[i].lo));
        cr_assert(sph_config_check(&c) == SPH_EINVAL, "%s below its range accepted",
                  lim[i].name);
        cr_assert(strncmp(sph_last_error(), lim[i].name, strlen(lim[i].name)) == 0,
                  "message '%s' names %s", sph_last_error(), lim[i].name);
        if (isfinite(lim[i].hi)) {
            *field = lim[i].hi_open ? lim[i].hi : lim[i].hi * 1.001 + 1e-9;
            cr_assert(sph_config_check(&c) == SPH_EINVAL, "%s above its range accepted",
                      lim[i].name);
        }
    }
}

Test(errors, bad_particles_add_nothing)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim;
    double x[2] = {0.5, 0.6}, z[2] = {0.5, 0.5}, rho[2] = {1000.0, -3.0};
    int32_t kind[2] = {SPH_FLUID, SPH_FLUID}, body[2] = {-1, 4};
    cr_assert(sph_sim_create(&sim, &cfg) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_add_particles(sim, 2, x, z, NULL, NULL, rho, NULL, kind, NULL) ==
              SPH_EINVAL, "negative density");
    EXPECT_MSG("particle 1 density -3");
    cr_assert(strstr(sph_sim_last_error(sim), "density -3"), "handle keeps the message");
    x[1] = 7.0;
    rho[1] = 1000.0;
    cr_assert(sph_sim_add_particles(sim, 2, x, z, NULL, NULL, rho, NULL, kind, NULL) ==
              SPH_EINVAL, "outside");
    EXPECT_MSG("particle 1 at (7, 0.5) is outside the domain");
    x[1] = 0.6;
    kind[1] = SPH_MOVING;
    cr_assert(sph_sim_add_particles(sim, 2, x, z, NULL, NULL, rho, NULL, kind, body) ==
              SPH_EINVAL, "unknown body");
    EXPECT_MSG("body 4");
    kind[1] = 17;
    cr_assert(sph_sim_add_particles(sim, 2, x, z, NULL, NULL, rho, NULL, kind, NULL) ==
              SPH_EINVAL, "bad kind");
    EXPECT_MSG("kind 17");
    cr_assert(sph_sim_step(sim) == SPH_ESTATE, "nothing was added, nothing to step");
    EXPECT_MSG("no particles");
    cr_assert(sph_sim_set_body_velocity(sim, 0, 1, 0, 0) == SPH_EINVAL, "no body 0");
    cr_assert(sph_sim_add_body(sim, NAN, 0.0, NULL) == SPH_EINVAL, "NaN centre");
    cr_assert(sph_sim_run(sim, NAN, 1, NULL) == SPH_EINVAL, "NaN end time");
    sph_sim_free(sim);
}

Test(errors, absurd_sizes)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim;
    cfg.xmax = 1e6;
    cfg.zmax = 1e6;
    cfg.dx = 1e-4;
    cr_assert(sph_sim_create(&sim, &cfg) == SPH_ENOMEM && sim == NULL, "absurd grid");
    EXPECT_MSG("cells");
    cfg = sph_config_default();
    cr_assert(sph_sim_create(&sim, &cfg) == SPH_OK, "%s", sph_last_error());
    cr_assert(sph_sim_reserve(sim, ((size_t)-1) / 8) == SPH_ENOMEM, "absurd reserve");
    EXPECT_MSG("particles exceed");
    cr_assert(sph_sim_reserve(sim, 10000) == SPH_OK, "sensible reserve");
    sph_sim_free(sim);
}

Test(errors, nan_injection_is_excluded_not_spread, .timeout = 60 * TEST_TIMEOUT_SCALE)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim;
    sph_particles v;
    sph_stats s;
    size_t i, victim = 0;
    int32_t victim_id;
    cfg.dx = 0.02;
    cfg.dt_mode = SPH_DT_CFL;
    sim = make_tank(&cfg, 0.6, 0.3, 0.5);
    cr_assert_not_null(sim, "%s", sph_last_error());
    cr_assert(sph_sim_run(sim, 1e9, 5, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    sph_sim_particles(sim, &v);
    for (i = 0; i < v.n; ++i)
        if (v.kind[i] == SPH_FLUID && v.x[i] > 0.3 && v.z[i] > 0.1) {
            victim = i;
            break;
        }
    victim_id = v.id[victim];
    v.u[victim] = NAN;
    cr_assert(sph_sim_run(sim, 1e9, 20, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    sph_sim_stats(sim, &s);
    cr_assert(s.n_excluded == 1 && s.excluded_nonfinite == 1, "one excluded (%zu)",
              s.n_excluded);
    cr_assert(strstr(sph_sim_exclusion_report(sim), "not finite") != NULL, "report: %s",
              sph_sim_exclusion_report(sim));
    {
        char idtext[32];
        sprintf(idtext, "id %d", (int)victim_id);
        cr_assert(strstr(sph_sim_exclusion_report(sim), idtext) != NULL, "names %s: %s",
                  idtext, sph_sim_exclusion_report(sim));
    }
    sph_sim_particles(sim, &v);
    for (i = 0; i < v.n; ++i) {
        if (v.kind[i] == SPH_EXCLUDED) {
            cr_assert(v.id[i] == victim_id, "the victim is the excluded one");
            cr_assert(i >= v.n_active, "excluded particles sort last");
            continue;
        }
        cr_assert(isfinite(v.u[i]) && isfinite(v.w[i]) && isfinite(v.rho[i]) &&
                  isfinite(v.x[i]), "neighbour %zu stays finite", i);
    }
    sph_sim_free(sim);
}

/* A 0.6 m x 0.3 m tank at dx 0.02 m and one fluid particle of its surface
 * (*i in *v), for the tests that throw it out. */
static sph_sim *tank_and_surface_particle(sph_config *cfg, sph_particles *v, size_t *i)
{
    sph_sim *sim;
    cfg->dx = 0.02;
    sim = make_tank(cfg, 0.6, 0.3, 0.5);
    cr_assert_not_null(sim, "%s", sph_last_error());
    sph_sim_particles(sim, v);
    for (*i = 0; *i < v->n; ++*i)
        if (v->kind[*i] == SPH_FLUID && v->z[*i] > 0.28 && v->x[*i] > 0.3)
            return sim;
    cr_assert_fail("no surface particle");
    return NULL;
}

/* One particle left the domain, and the report says so with phrase. */
static void assert_one_left(sph_sim *sim, const char *phrase)
{
    sph_stats s;
    sph_sim_stats(sim, &s);
    cr_assert(s.excluded_domain == 1, "one left the domain (%zu)", s.excluded_domain);
    cr_assert(strstr(sph_sim_exclusion_report(sim), phrase) != NULL, "%s",
              sph_sim_exclusion_report(sim));
}

Test(errors, escaping_particle_is_excluded)
{
    sph_config cfg = sph_config_default();
    sph_particles v;
    size_t i;
    sph_sim *sim;
    cfg.dt_mode = SPH_DT_CFL;
    sim = tank_and_surface_particle(&cfg, &v, &i);
    v.w[i] = 40.0; /* thrown upwards out of the domain */
    cr_assert(sph_sim_run(sim, 1e9, 60, NULL) == SPH_OK, "%s", sph_sim_last_error(sim));
    assert_one_left(sim, "left the domain");
    sph_sim_free(sim);
}

/* The predictor's half step can carry a particle out: its sweep must catch
 * it before the corrector's forces read it. */
Test(errors, particle_leaving_in_the_predictor_is_excluded_there)
{
    sph_config cfg = sph_config_default();
    sph_particles v;
    size_t i;
    sph_sim *sim;
    cfg.dt_mode = SPH_DT_FIXED;
    cfg.dt = 1e-4; /* a tenth of the limit: the step is accepted */
    sim = tank_and_surface_particle(&cfg, &v, &i);
    /* 2 mm under the domain's top; half a step at 100 m/s is 5 mm */
    v.z[i] = cfg.zmax - 0.002;
    v.w[i] = 100.0;
    cr_assert(sph_sim_step(sim) == SPH_OK, "%s", sph_sim_last_error(sim));
    assert_one_left(sim, "after the predictor");
    sph_sim_free(sim);
}

Test(errors, fixed_dt_above_limit_is_refused_and_state_kept)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim;
    sph_particles v;
    double *rho_before, *x_before;
    size_t i;
    int32_t *id_before;
    cfg.dx = 0.02;
    cfg.dt_mode = SPH_DT_FIXED;
    cfg.dt = 2e-3;
    sim = make_tank(&cfg, 0.6, 0.3, 0.5);
    cr_assert_not_null(sim, "%s", sph_last_error());
    sph_sim_particles(sim, &v);
    /* the refused step sorts first; compare particles by id */
    rho_before = malloc(v.n * sizeof *rho_before);
    x_before = malloc(v.n * sizeof *x_before);
    id_before = malloc(v.n * sizeof *id_before);
    for (i = 0; i < v.n; ++i) {
        rho_before[v.id[i]] = v.rho[i];
        x_before[v.id[i]] = v.x[i];
    }
    cr_assert(sph_sim_check_dt(sim) == SPH_EDT, "dt 2e-3 refused by the check");
    EXPECT_MSG("dt 0.002 exceeds the stability limit");
    cr_assert(sph_sim_step(sim) == SPH_EDT, "dt 2e-3 refused");
    EXPECT_MSG("dt 0.002 exceeds the stability limit");
    cr_assert(sph_sim_step_count(sim) == 0 && sph_sim_time(sim) == 0.0, "no step taken");
    sph_sim_particles(sim, &v);
    for (i = 0; i < v.n; ++i) {
        cr_assert(v.x[i] == x_before[v.id[i]], "positions intact");
        /* extrapolated walls recompute their density in every force pass */
        if (v.kind[i] == SPH_FLUID)
            cr_assert(v.rho[i] == rho_before[v.id[i]], "fluid density intact");
    }
    free(rho_before);
    free(x_before);
    free(id_before);
    sph_sim_free(sim);

    cfg.dt = 1e-4; /* below the limit of about 6e-4 at this dx */
    sim = make_tank(&cfg, 0.6, 0.3, 0.5);
    cr_assert_not_null(sim, "%s", sph_last_error());
    cr_assert(sph_sim_check_dt(sim) == SPH_OK, "dt 1e-4 passes: %s", sph_sim_last_error(sim));
    cr_assert(sph_sim_step_count(sim) == 0 && sph_sim_time(sim) == 0.0, "the check takes no step");
    sph_sim_free(sim);
}

Test(errors, all_fluid_lost_is_reported)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim;
    sph_particles v;
    size_t i;
    cfg.dx = 0.02;
    cfg.dt_mode = SPH_DT_CFL;
    sim = make_tank(&cfg, 0.3, 0.1, 0.3);
    cr_assert_not_null(sim, "%s", sph_last_error());
    sph_sim_particles(sim, &v);
    for (i = 0; i < v.n; ++i)
        if (v.kind[i] == SPH_FLUID)
            v.rho[i] = NAN;
    cr_assert(sph_sim_step(sim) == SPH_EUNSTABLE, "no fluid left");
    EXPECT_MSG("fluid particles have been excluded");
    cr_assert(sph_sim_set_hydrostatic(sim, 0.1, 1) == SPH_OK, "never started");
    sph_sim_free(sim);
}

Test(errors, hydrostatic_only_before_first_step)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim;
    cfg.dx = 0.02;
    cfg.dt_mode = SPH_DT_CFL;
    sim = make_tank(&cfg, 0.3, 0.1, 0.3);
    cr_assert_not_null(sim, "%s", sph_last_error());
    cr_assert(sph_sim_step(sim) == SPH_OK, "%s", sph_sim_last_error(sim));
    cr_assert(sph_sim_set_hydrostatic(sim, 0.1, 1) == SPH_ESTATE, "after a step");
    EXPECT_MSG("only before the first step");
    cr_assert(strcmp(sph_status_name(SPH_EDT), "SPH_EDT") == 0, "status names");
    cr_assert(strcmp(sph_status_name((sph_status)99), "SPH_UNKNOWN") == 0, "unknown");
    sph_sim_free(sim);
}

/* Every public function given NULL where it needs a pointer: an SPH_EINVAL
 * naming the function (or, where nothing can be returned, a neutral value),
 * never a crash. */
Test(errors, null_arguments_are_refused)
{
    sph_config cfg = sph_config_default();
    sph_sim *sim = NULL;
    sph_damping_zone zone = {0.5, 0.9, 2.0, 0.1};
    sph_neighbors *nb = NULL;
    double v = 0.0, x = 0.1, z = 0.1;
    int32_t perm[1], body = 0, entry = 0;
    size_t n_in = 0;
    long step = 0;
    cr_assert_eq(sph_sim_step(NULL), SPH_EINVAL);
    cr_assert(strstr(sph_last_error(), "sph_sim_step") != NULL, "%s", sph_last_error());
    cr_assert_eq(sph_sim_run(NULL, 1.0, 1, &step), SPH_EINVAL);
    cr_assert_eq(sph_sim_check_dt(NULL), SPH_EINVAL);
    cr_assert_eq(sph_sim_step_paddles(NULL, 0, NULL, NULL, NULL, 0.5, NULL, NULL, NULL),
                 SPH_EINVAL);
    cr_assert_eq(sph_sim_add_particles(NULL, 1, &x, &z, NULL, NULL, NULL, NULL, &body, NULL),
                 SPH_EINVAL);
    cr_assert_eq(sph_sim_add_body(NULL, 0.0, 0.0, &body), SPH_EINVAL);
    cr_assert_eq(sph_sim_set_body_velocity(NULL, 0, 0.0, 0.0, 0.0), SPH_EINVAL);
    cr_assert_eq(sph_sim_set_body_motion(NULL, 0, NULL), SPH_EINVAL);
    cr_assert_eq(sph_sim_body_state(NULL, 0, NULL), SPH_EINVAL);
    cr_assert_eq(sph_sim_reserve(NULL, 10), SPH_EINVAL);
    cr_assert_eq(sph_sim_set_hydrostatic(NULL, 0.4, 1), SPH_EINVAL);
    cr_assert_eq(sph_sim_sort(NULL), SPH_EINVAL);
    cr_assert(isnan(sph_sim_time(NULL)));
    cr_assert_eq(sph_sim_step_count(NULL), -1);
    cr_assert_eq(sph_sim_body_count(NULL), 0);
    cr_assert_str_eq(sph_sim_exclusion_report(NULL), "");
    cr_assert_str_eq(sph_sim_last_error(NULL), "");
    sph_sim_stats(NULL, NULL);
    sph_sim_particles(NULL, NULL);
    sph_sim_config(NULL, &cfg);
    sph_forces_rates(NULL, NULL);
    cr_assert_eq(sph_forces_compute(NULL), SPH_EINVAL);
    cr_assert_eq(sph_filter_apply(NULL, SPH_FILTER_MLS, NULL), SPH_EINVAL);
    cr_assert_eq(sph_damping_add(NULL, &zone), SPH_EINVAL);
    cr_assert_eq(sph_damping_get(NULL, 0, &zone), SPH_EINVAL);
    cr_assert_eq(sph_damping_count(NULL), 0);
    cr_assert(isnan(sph_damping_factor(NULL, 0.5, 1e-3)));
    cr_assert_eq(sph_gauge_eta(NULL, 0.1, 0.5, &v), SPH_EINVAL);
    cr_assert_eq(sph_gauge_probe(NULL, 0.1, 0.1, &v, &v, &v), SPH_EINVAL);
    cr_assert(isnan(sph_gauge_fluid_fraction(NULL, 0.1, 0.1)));
    cr_assert_eq(sph_io_write_checkpoint(NULL, "x.h5", NULL), SPH_EINVAL);
    cr_assert_eq(sph_io_write_snapshot(NULL, "x.h5", NULL), SPH_EINVAL);
    cr_assert_eq(sph_io_read_checkpoint(NULL, "x.h5", NULL), SPH_EINVAL);
    cr_assert_eq(sph_wave_number(1.0, 0.5, 9.81, NULL), SPH_EINVAL);
    cr_assert_eq(sph_wave_evanescent_number(1.0, 0.5, 9.81, 1, NULL), SPH_EINVAL);
    cr_assert_eq(sph_wave_piston_transfer(1.0, NULL), SPH_EINVAL);
    cr_assert_eq(sph_wave_flap_transfer(1.0, NULL), SPH_EINVAL);
    cr_assert_eq(sph_wave_evanescent_coefficient(4.0, NULL), SPH_EINVAL);
    cr_assert_eq(sph_wave_evanescent_mode(1.0, 0.5, 9.81, 1, NULL), SPH_EINVAL);
    cr_assert_eq(sph_wave_evanescent_sum(1.0, 0.5, 9.81, NULL), SPH_EINVAL);
    cr_assert(isnan(sph_config_h(NULL)) && isnan(sph_config_c0(NULL)) &&
              isnan(sph_config_b(NULL)));
    cr_assert_eq(sph_config_wall_layers(NULL), 0);
    cr_assert_eq(sph_config_check(NULL), SPH_EINVAL);
    cr_assert_eq(sph_neighbors_create(NULL, 0, 0, 1, 1, 0.1), SPH_EINVAL);
    cr_assert_eq(sph_neighbors_sort(NULL, 1, &x, &z, NULL, perm, &n_in), SPH_EINVAL);
    cr_assert_eq(sph_neighbors_build(NULL, 1, &x, &z, NULL, SPH_NEIGHBORS_ALL), SPH_EINVAL);
    cr_assert(sph_neighbors_get(NULL, 0, &entry) == 0);
    cr_assert(sph_neighbors_max_count(NULL) == 0);
    cr_assert_eq(sph_neighbors_total(NULL), 0);
    cr_assert(isnan(sph_neighbors_radius(NULL)) && isnan(sph_neighbors_cell_size(NULL)));
    sph_neighbors_free(NULL);
    sph_neighbors_set_radius(NULL, 0.1);
    sph_neighbors_grid_size(NULL, NULL, NULL);
    sph_neighbors_cell_of(NULL, 0.0, 0.0, NULL, NULL);
    sph_neighbors_row_range(NULL, 0, 0, 0, NULL, NULL);
    cr_assert_eq(sph_measure_add_section(NULL, 0.5, 0.0, 1.0, 0.0, NULL), SPH_EINVAL);
    cr_assert_eq(sph_measure_section(NULL, 0, &v), SPH_EINVAL);
    cr_assert_eq(sph_measure_add_group(NULL, 1, &body, NULL), SPH_EINVAL);
    cr_assert_eq(sph_measure_force(NULL, 0, 0.0, 0.0, &v, &v, &v), SPH_EINVAL);
    cr_assert_eq(sph_measure_wall_pressure(NULL, 0.0, 0.0, &v), SPH_EINVAL);
    cr_assert_eq(sph_sim_add_solid(NULL, 1, &x, &z, NULL), SPH_EINVAL);
    cr_assert_eq(sph_sim_add_body_solid(NULL, 0, 1, &x, &z, NULL), SPH_EINVAL);
    cr_assert_eq(sph_sim_solid_count(NULL), 0);
    sph_io_free(NULL);
    sph_sim_free(NULL);
    /* and a real handle with NULL outputs */
    cr_assert(sph_sim_create(&sim, &cfg) == SPH_OK, "%s", sph_last_error());
    cr_assert_eq(sph_sim_body_state(sim, 0, NULL), SPH_EINVAL);
    cr_assert_eq(sph_gauge_eta(sim, 0.1, 0.5, NULL), SPH_EINVAL);
    cr_assert_eq(sph_damping_add(sim, NULL), SPH_EINVAL);
    cr_assert_eq(sph_io_write_checkpoint(sim, NULL, NULL), SPH_EINVAL);
    cr_assert_eq(sph_measure_section(sim, 0, NULL), SPH_EINVAL);
    cr_assert_eq(sph_measure_add_group(sim, 1, NULL, NULL), SPH_EINVAL);
    cr_assert_eq(sph_measure_force(sim, 0, 0.0, 0.0, NULL, NULL, NULL), SPH_EINVAL);
    cr_assert_eq(sph_measure_wall_pressure(sim, 0.0, 0.0, NULL), SPH_EINVAL);
    cr_assert_eq(sph_sim_add_solid(sim, 3, NULL, NULL, NULL), SPH_EINVAL);
    cr_assert_eq(sph_sim_step_paddles(sim, 1, NULL, NULL, NULL, 0.5, NULL, NULL, NULL),
                 SPH_EINVAL);
    sph_sim_free(sim);
    cr_assert(sph_neighbors_create(&nb, 0, 0, 1, 1, 0.1) == SPH_OK);
    cr_assert_eq(sph_neighbors_sort(nb, 1, NULL, &z, NULL, perm, &n_in), SPH_EINVAL);
    cr_assert(sph_neighbors_get(nb, 0, NULL) == 0);
    sph_neighbors_free(nb);
}
