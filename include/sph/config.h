/* Run-time configuration of a simulation: every physics switch and numerical
 * parameter is a field here. Always start from sph_config_default() so that
 * fields added later get sensible values. Units are SI. */
#ifndef SPH_CONFIG_H
#define SPH_CONFIG_H

#include "sph/status.h"

typedef enum sph_kernel_type {
    SPH_KERNEL_WENDLAND = 0, /* Wendland quintic, paper Eq. 12 */
    SPH_KERNEL_CUBIC = 1     /* cubic B-spline (Monaghan & Lattanzio 1985) */
} sph_kernel_type;

typedef enum sph_viscosity_model {
    SPH_VISC_ARTIFICIAL = 0, /* Monaghan (1992) artificial viscosity, coefficient alpha */
    SPH_VISC_LAMINAR = 1     /* laminar viscosity of Lo & Shao (2002), paper Eq. 9 */
} sph_viscosity_model;

typedef enum sph_filter_type {
    SPH_FILTER_NONE = 0,
    SPH_FILTER_SHEPARD = 1, /* zeroth-order density re-initialisation */
    SPH_FILTER_MLS = 2      /* moving least squares, paper Eq. 13-18 */
} sph_filter_type;

typedef enum sph_boundary_model {
    /* dynamic boundary particles (Crespo et al. 2007, the paper's): density
     * from continuity with the fluid neighbours */
    SPH_BOUNDARY_DYNAMIC = 0,
    /* pressure extrapolated from the fluid neighbours with the hydrostatic
     * and wall-acceleration term (Adami, Hu & Adams 2012); density from the
     * equation of state */
    SPH_BOUNDARY_EXTRAPOLATED = 1
} sph_boundary_model;

typedef enum sph_dt_mode {
    SPH_DT_FIXED = 0, /* dt as given; a step above the stability limit fails with SPH_EDT */
    SPH_DT_CFL = 1    /* dt = cfl * stability limit, recomputed every step */
} sph_dt_mode;

typedef enum sph_integrator {
    /* Monaghan's (1989) predictor-corrector, the paper's: two force passes
     * per step */
    SPH_INTEGRATOR_PC = 0,
    /* Verlet: one force pass per step, u^(n+1) = u^(n-1) + 2 dt F^n and
     * x^(n+1) = x^n + dt u^n + dt^2/2 F^n (Verlet 1967, as DualSPHysics
     * offers it), with a Robert-Asselin filter in place of DualSPHysics'
     * periodic Euler steps (libsph/step.c says why). It holds the last
     * step's change of u, w and rho, so writes to those through the views
     * between steps take effect as they do with the predictor-corrector. */
    SPH_INTEGRATOR_VERLET = 1
} sph_integrator;

typedef struct sph_config {
    /* Resolution and kernel */
    double dx;     /* initial particle spacing dx = dz [m] */
    double coefh;  /* h = coefh * sqrt(dx^2 + dz^2); 1.4 gives h = 1.98 dx (see
                    * sph_config_default for why not SPHysics' 0.92) */
    int kernel;    /* sph_kernel_type */

    /* Fluid and equation of state (Tait, gamma = 7, paper Eq. 7) */
    double rho0;      /* reference density [kg/m^3] */
    double g;         /* gravity magnitude [m/s^2], acting along -z */
    double depth;     /* reference water depth H [m]: sets c0 */
    double coefsound; /* c0 = coefsound * sqrt(g * depth) */

    /* Viscosity and turbulence */
    int viscosity;   /* sph_viscosity_model */
    double alpha;    /* artificial viscosity coefficient */
    double nu;       /* laminar kinematic viscosity [m^2/s] */
    int sps;         /* 1: add the SPS/LES stress of paper Eq. 10 */
    double cs;       /* Smagorinsky constant */
    double ci;       /* isotropic SPS constant C_I */
    int xsph;        /* 1: move particles with the XSPH-smoothed velocity */
    double xsph_eps; /* XSPH coefficient epsilon */

    /* Density diffusion (delta-SPH) coefficient between fluid particles, with
     * the hydrostatic correction of Fourtakas et al. (2019); 0 switches it
     * off (the reference paper has none, nor has the default). 0.1 damps the
     * acoustic noise that the predictor-corrector amplifies at CFL 0.2, but
     * lets breaking waves push particles through extrapolated walls. */
    double delta;

    /* Density filter */
    int filter;        /* sph_filter_type */
    int filter_period; /* apply the filter every this many steps */

    /* Time stepping */
    int integrator; /* sph_integrator */
    int dt_mode;    /* sph_dt_mode */
    double dt;      /* fixed time step [s] (SPH_DT_FIXED) */
    double cfl;     /* Courant coefficient of the variable step (SPH_DT_CFL) */
    double cfl_max; /* a fixed dt above 1.05 cfl_max * limit is refused */

    /* Domain: particles that leave it are excluded from the run */
    double xmin, xmax, zmin, zmax;

    /* Largest neighbour-list skin, as a fraction of the support 2h (the cell
     * side is 2h (1 + skin)). At each rebuild the lists take the skin that
     * balances list length against rebuild frequency for the current
     * particle speeds, at most this; they are rebuilt when a particle has
     * moved more than half of it. */
    double skin;

    /* Wall model (sph_boundary_model). */
    int boundary;

    /* 1: boundary particle density never drops below rho0 (prevents walls
     * from attracting fluid, as in DualSPHysics' dynamic boundaries). */
    int boundary_rho_floor;
} sph_config;

/* Defaults: the reference paper's model (Wendland, laminar + SPS, MLS every
 * 30 steps, coefsound 10) at a coarse 0.02 m spacing in a 0.45 m deep flume,
 * with the time step of CFL 0.15 (dt_mode SPH_DT_FIXED with dt 5e-5 s is the
 * paper's); the domain still has to be set by the caller. These are also the
 * Python scenes' defaults.
 *
 * Walls are extrapolated by default: dynamic boundary particles take up the
 * tangential divergence of the flow along a wall as spurious compression,
 * which stiffens standing waves (sloshing period 6.4% short at 25 particles
 * per depth, 3.7% with extrapolated walls; docs/numerics.md).
 *
 * The paper does not give h. A Cartesian lattice under pressure is a
 * linearly unstable equilibrium of the SPH pressure force for most h/dx; for
 * the Wendland kernel the growth rate at h = 1.3 dx (SPHysics' coefh 0.92)
 * relaxes still water into 5% of sqrt(g H) of spurious velocity within 0.5 s;
 * h/dx = 1.98-2.01 (and 1.375-1.395) is a stable window. Waves need the
 * wider kernel: at h = 1.41 dx a sloshing mode loses 7.5% of its height per
 * period whatever dx, at h = 1.98 dx (coefh 1.4) 0.7% (docs/numerics.md). */
sph_config sph_config_default(void);

/* Checks every field; on failure the message names the field and its value. */
sph_status sph_config_check(const sph_config *cfg);

/* The range a real-valued field accepts: lo <= v <= hi, or lo < v where
 * lo_open (v < hi where hi_open); hi is INFINITY for no upper bound. */
typedef struct sph_config_limit {
    const char *name; /* the sph_config field */
    double lo, hi;
    int lo_open, hi_open;
} sph_config_limit;

/* The limits that sph_config_check applies to the real-valued fields (dx,
 * coefh, coefsound, cfl, ...), as a static table of *n entries: the one
 * source of these ranges, which the Python package reads too. */
const sph_config_limit *sph_config_limits(int *n);

/* Derived quantities of a configuration. */
double sph_config_h(const sph_config *cfg);  /* smoothing length h [m] */
double sph_config_c0(const sph_config *cfg); /* speed of sound c0 [m/s] */
double sph_config_b(const sph_config *cfg);  /* Tait constant B = c0^2 rho0 / 7 [Pa] */
/* Boundary layers (dx apart, the first dx/2 behind the surface) that a wall
 * needs so that the kernel of the first fluid layer is not cut off:
 * floor(2h/dx), at least 2. Fewer leave a wall that pushes the fluid. */
int sph_config_wall_layers(const sph_config *cfg);

#endif
