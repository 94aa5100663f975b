/* Default configuration and its validation. */
#include <math.h>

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
    c.dt_mode = SPH_DT_FIXED;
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

static int positive(double v) { return isfinite(v) && v > 0.0; }

sph_status sph_config_check(const sph_config *c)
{
    if (!c)
        return sph_fail(NULL, SPH_EINVAL, "configuration is NULL");
#define REQUIRE(cond, ...)                                   \
    do {                                                     \
        if (!(cond))                                         \
            return sph_fail(NULL, SPH_EINVAL, __VA_ARGS__);  \
    } while (0)
    REQUIRE(positive(c->dx), "dx %g must be a finite value > 0", c->dx);
    REQUIRE(positive(c->coefh) && c->coefh <= 4.0,
            "coefh %g must be in (0, 4]", c->coefh);
    REQUIRE(c->kernel == SPH_KERNEL_WENDLAND || c->kernel == SPH_KERNEL_CUBIC,
            "kernel %d is not an sph_kernel_type (0 Wendland, 1 cubic)", c->kernel);
    REQUIRE(positive(c->rho0), "rho0 %g must be > 0", c->rho0);
    REQUIRE(positive(c->g), "g %g must be > 0: it sets c0 = coefsound sqrt(g depth)", c->g);
    REQUIRE(positive(c->depth), "depth %g must be > 0", c->depth);
    REQUIRE(positive(c->coefsound), "coefsound %g must be > 0", c->coefsound);
    REQUIRE(c->viscosity == SPH_VISC_ARTIFICIAL || c->viscosity == SPH_VISC_LAMINAR,
            "viscosity %d is not an sph_viscosity_model (0 artificial, 1 laminar)",
            c->viscosity);
    REQUIRE(isfinite(c->alpha) && c->alpha >= 0.0 && c->alpha <= 10.0,
            "alpha %g must be in [0, 10]", c->alpha);
    REQUIRE(isfinite(c->nu) && c->nu >= 0.0 && c->nu < 1.0,
            "nu %g must be in [0, 1) m^2/s", c->nu);
    REQUIRE(c->sps == 0 || c->sps == 1, "sps %d must be 0 or 1", c->sps);
    REQUIRE(isfinite(c->cs) && c->cs >= 0.0 && c->cs < 1.0, "cs %g must be in [0, 1)", c->cs);
    REQUIRE(isfinite(c->ci) && c->ci >= 0.0 && c->ci < 1.0, "ci %g must be in [0, 1)", c->ci);
    REQUIRE(c->xsph == 0 || c->xsph == 1, "xsph %d must be 0 or 1", c->xsph);
    REQUIRE(isfinite(c->xsph_eps) && c->xsph_eps >= 0.0 && c->xsph_eps <= 1.0,
            "xsph_eps %g must be in [0, 1]", c->xsph_eps);
    REQUIRE(isfinite(c->delta) && c->delta >= 0.0 && c->delta <= 1.0,
            "delta %g must be in [0, 1]", c->delta);
    REQUIRE(c->filter >= SPH_FILTER_NONE && c->filter <= SPH_FILTER_MLS,
            "filter %d is not an sph_filter_type (0 none, 1 Shepard, 2 MLS)", c->filter);
    REQUIRE(c->filter_period >= 1, "filter_period %d must be >= 1", c->filter_period);
    REQUIRE(c->dt_mode == SPH_DT_FIXED || c->dt_mode == SPH_DT_CFL,
            "dt_mode %d is not an sph_dt_mode (0 fixed, 1 CFL)", c->dt_mode);
    REQUIRE(c->dt_mode != SPH_DT_FIXED || positive(c->dt), "dt %g must be > 0", c->dt);
    REQUIRE(positive(c->cfl) && c->cfl <= 1.0, "cfl %g must be in (0, 1]", c->cfl);
    REQUIRE(positive(c->cfl_max) && c->cfl_max <= 2.0, "cfl_max %g must be in (0, 2]",
            c->cfl_max);
    REQUIRE(isfinite(c->xmin) && isfinite(c->xmax) && c->xmax > c->xmin,
            "domain x range [%g, %g] must be finite with xmax > xmin", c->xmin, c->xmax);
    REQUIRE(isfinite(c->zmin) && isfinite(c->zmax) && c->zmax > c->zmin,
            "domain z range [%g, %g] must be finite with zmax > zmin", c->zmin, c->zmax);
    REQUIRE(isfinite(c->skin) && c->skin >= 0.0 && c->skin <= 1.0,
            "skin %g must be in [0, 1]", c->skin);
    REQUIRE(c->boundary == SPH_BOUNDARY_DYNAMIC || c->boundary == SPH_BOUNDARY_EXTRAPOLATED,
            "boundary %d is not an sph_boundary_model (0 dynamic, 1 extrapolated)",
            c->boundary);
    REQUIRE(c->boundary_rho_floor == 0 || c->boundary_rho_floor == 1,
            "boundary_rho_floor %d must be 0 or 1", c->boundary_rho_floor);
#undef REQUIRE
    return SPH_OK;
}
