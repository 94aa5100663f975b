/* Default configuration and its validation. */
#include <math.h>
#include <stddef.h>

#include "internal.h"

sph_config sph_config_default(void)
{
    sph_config c;
    c.dx = 0.02;
    c.coefh = 1.4;
    c.kernel = SPH_KERNEL_WENDLAND;
    c.rho0 = 1000.0;
    c.g = 9.81;
    c.depth = 0.45;
    c.coefsound = 10.0;
    c.viscosity = SPH_VISC_LAMINAR;
    c.alpha = 0.01;
    c.nu = 1e-6;
    c.sps = 1;
    c.cs = 0.12;
    c.ci = 0.0066;
    c.xsph = 0;
    c.xsph_eps = 0.5;
    c.delta = 0.0;
    c.filter = SPH_FILTER_MLS;
    c.filter_period = 30;
    c.integrator = SPH_INTEGRATOR_PC;
    c.dt_mode = SPH_DT_CFL;
    c.dt = 5e-5;
    c.cfl = 0.15;
    c.cfl_max = 0.4;
    c.xmin = 0.0;
    c.xmax = 1.0;
    c.zmin = 0.0;
    c.zmax = 1.0;
    c.skin = 0.1;
    c.boundary = SPH_BOUNDARY_EXTRAPOLATED;
    c.boundary_rho_floor = 1;
    return c;
}

double sph_config_h(const sph_config *cfg)
{
    if (!cfg)
        return NAN;
    return cfg->coefh * sqrt(2.0) * cfg->dx;
}

int sph_config_wall_layers(const sph_config *cfg)
{
    if (!cfg)
        return 0;
    /* layer m lies (m + 1) dx from the first fluid layer; 1e-9 keeps a layer
     * exactly at 2h (where the kernel vanishes) out */
    const int n = (int)floor(2.0 * cfg->coefh * sqrt(2.0) - 1e-9);
    return n < 2 ? 2 : n;
}

double sph_config_c0(const sph_config *cfg)
{
    if (!cfg)
        return NAN;
    return cfg->coefsound * sqrt(cfg->g * cfg->depth);
}

double sph_config_b(const sph_config *cfg)
{
    if (!cfg)
        return NAN;
    const double c0 = sph_config_c0(cfg);
    return c0 * c0 * cfg->rho0 / 7.0;
}

/* coefh below 0.5 leaves a particle with too few neighbours for the
 * kernel sums, above 3 the support grows past four wall layers' worth;
 * coefsound below 1 makes the sound slower than the long waves. */
static const sph_config_limit LIMITS[] = {
    {"dx", 0.0, INFINITY, 1, 0},       {"coefh", 0.5, 3.0, 0, 0},
    {"rho0", 0.0, INFINITY, 1, 0},     {"g", 0.0, INFINITY, 1, 0},
    {"depth", 0.0, INFINITY, 1, 0},    {"coefsound", 1.0, 1000.0, 0, 0},
    {"alpha", 0.0, 10.0, 0, 0},        {"nu", 0.0, 1.0, 0, 1},
    {"cs", 0.0, 1.0, 0, 1},            {"ci", 0.0, 1.0, 0, 1},
    {"xsph_eps", 0.0, 1.0, 0, 0},      {"delta", 0.0, 1.0, 0, 0},
    {"dt", 0.0, 1.0, 1, 0},            {"cfl", 1e-3, 1.0, 0, 0},
    {"cfl_max", 0.0, 2.0, 1, 0},       {"skin", 0.0, 1.0, 0, 0},
};
static const size_t OFFSETS[] = {
    offsetof(sph_config, dx),        offsetof(sph_config, coefh),
    offsetof(sph_config, rho0),      offsetof(sph_config, g),
    offsetof(sph_config, depth),     offsetof(sph_config, coefsound),
    offsetof(sph_config, alpha),     offsetof(sph_config, nu),
    offsetof(sph_config, cs),        offsetof(sph_config, ci),
    offsetof(sph_config, xsph_eps),  offsetof(sph_config, delta),
    offsetof(sph_config, dt),        offsetof(sph_config, cfl),
    offsetof(sph_config, cfl_max),   offsetof(sph_config, skin),
};
#define N_LIMITS ((int)(sizeof LIMITS / sizeof LIMITS[0]))
/* the two tables are kept in step: compilation fails if their lengths differ */
typedef char limits_have_offsets[sizeof OFFSETS / sizeof OFFSETS[0] == (size_t)N_LIMITS ? 1 : -1];

const sph_config_limit *sph_config_limits(int *n)
{
    if (n)
        *n = N_LIMITS;
    return LIMITS;
}

static int within(const sph_config_limit *l, double v)
{
    return isfinite(v) && (l->lo_open ? v > l->lo : v >= l->lo) &&
           (l->hi_open ? v < l->hi : v <= l->hi);
}

static sph_status check_limits(const sph_config *c)
{
    for (int i = 0; i < N_LIMITS; i++) {
        const sph_config_limit *l = &LIMITS[i];
        /* a fixed dt is only read in fixed mode */
        if (OFFSETS[i] == offsetof(sph_config, dt) && c->dt_mode != SPH_DT_FIXED)
            continue;
        const double v = *(const double *)((const char *)c + OFFSETS[i]);
        if (within(l, v))
            continue;
        if (isinf(l->hi))
            return sph_fail(NULL, SPH_EINVAL, "%s %g must be a finite value %s %g", l->name,
                            v, l->lo_open ? ">" : ">=", l->lo);
        return sph_fail(NULL, SPH_EINVAL, "%s %g must be in %c%g, %g%c", l->name, v,
                        l->lo_open ? '(' : '[', l->lo, l->hi, l->hi_open ? ')' : ']');
    }
    return SPH_OK;
}

sph_status sph_config_check(const sph_config *c)
{
    if (!c)
        return sph_fail(NULL, SPH_EINVAL, "configuration is NULL");
#define REQUIRE(cond, ...)                                   \
    do {                                                     \
        if (!(cond))                                         \
            return sph_fail(NULL, SPH_EINVAL, __VA_ARGS__);  \
    } while (0)
    REQUIRE(c->kernel == SPH_KERNEL_WENDLAND || c->kernel == SPH_KERNEL_CUBIC,
            "kernel %d is not an sph_kernel_type (0 Wendland, 1 cubic)", c->kernel);
    REQUIRE(c->viscosity == SPH_VISC_ARTIFICIAL || c->viscosity == SPH_VISC_LAMINAR,
            "viscosity %d is not an sph_viscosity_model (0 artificial, 1 laminar)",
            c->viscosity);
    REQUIRE(c->sps == 0 || c->sps == 1, "sps %d must be 0 or 1", c->sps);
    REQUIRE(c->xsph == 0 || c->xsph == 1, "xsph %d must be 0 or 1", c->xsph);
    REQUIRE(c->filter >= SPH_FILTER_NONE && c->filter <= SPH_FILTER_MLS,
            "filter %d is not an sph_filter_type (0 none, 1 Shepard, 2 MLS)", c->filter);
    REQUIRE(c->filter_period >= 1, "filter_period %d must be >= 1", c->filter_period);
    REQUIRE(c->integrator == SPH_INTEGRATOR_PC || c->integrator == SPH_INTEGRATOR_VERLET,
            "integrator %d is not an sph_integrator (0 predictor-corrector, 1 Verlet)",
            c->integrator);
    REQUIRE(c->dt_mode == SPH_DT_FIXED || c->dt_mode == SPH_DT_CFL,
            "dt_mode %d is not an sph_dt_mode (0 fixed, 1 CFL)", c->dt_mode);
    REQUIRE(isfinite(c->xmin) && isfinite(c->xmax) && c->xmax > c->xmin,
            "domain x range [%g, %g] must be finite with xmax > xmin", c->xmin, c->xmax);
    REQUIRE(isfinite(c->zmin) && isfinite(c->zmax) && c->zmax > c->zmin,
            "domain z range [%g, %g] must be finite with zmax > zmin", c->zmin, c->zmax);
    REQUIRE(c->boundary == SPH_BOUNDARY_DYNAMIC || c->boundary == SPH_BOUNDARY_EXTRAPOLATED,
            "boundary %d is not an sph_boundary_model (0 dynamic, 1 extrapolated)",
            c->boundary);
    REQUIRE(c->boundary_rho_floor == 0 || c->boundary_rho_floor == 1,
            "boundary_rho_floor %d must be 0 or 1", c->boundary_rho_floor);
#undef REQUIRE
    return check_limits(c);
}
