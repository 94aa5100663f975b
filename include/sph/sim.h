/* The simulation handle: particles, moving bodies and time stepping.
 *
 * Typical use:
 *   sph_config cfg = sph_config_default();      set the domain, dx, ...
 *   sph_sim *sim;  sph_sim_create(&sim, &cfg);
 *   sph_sim_add_body(...); sph_sim_add_particles(...);
 *   sph_sim_set_hydrostatic(sim, z_surface, 1);
 *   while (...) { set body velocities; sph_sim_step(sim); read gauges; }
 *   sph_sim_free(sim);
 *
 * The step is exposed as initialise / iterate (GSL style): the caller decides
 * what happens between steps. */
#ifndef SPH_SIM_H
#define SPH_SIM_H

#ifndef SPH_CDEF
#include <stddef.h>
#include <stdint.h>
#endif
#include "sph/config.h"
#include "sph/particles.h"
#include "sph/status.h"

typedef struct sph_sim sph_sim;

/* How a body moves during the next steps. */
typedef enum sph_motion_type {
    SPH_MOTION_VELOCITY = 0, /* constant velocity set by sph_sim_set_body_velocity */
    SPH_MOTION_PISTON = 1,   /* x(t) = r(t) A sin(omega t + phase) */
    SPH_MOTION_FLAP = 2      /* angle(t) = r(t) A sin(omega t + phase), about the centre */
} sph_motion_type;

/* A prescribed regular motion. The ramp r(t) = (1 - cos(pi t / ramp)) / 2
 * for t < ramp, 1 afterwards, starts the paddle without a jerk. */
typedef struct sph_motion {
    int type;         /* sph_motion_type */
    double amplitude; /* [m] (piston) or [rad, counter-clockwise] (flap) */
    double omega;     /* angular frequency [rad/s] */
    double phase;     /* [rad] */
    double ramp;      /* ramp duration [s]; 0 for none */
} sph_motion;

/* Where a body is and how it moves now. */
typedef struct sph_body_state {
    double dx, dz;   /* displacement of the centre from its initial position [m] */
    double angle;    /* rotation about the centre [rad], counter-clockwise */
    double vx, vz;   /* velocity of the centre [m/s] */
    double omega;    /* angular velocity [rad/s] */
    double xc, zc;   /* current position of the centre [m] */
} sph_body_state;

/* Counters and timings of a run. */
typedef struct sph_stats {
    long steps;             /* steps taken */
    double time;            /* simulated time [s] */
    double last_dt;         /* time step of the last step [s] */
    size_t n;               /* particles, excluded ones included */
    size_t n_fluid, n_boundary, n_moving, n_excluded;
    size_t excluded_domain;    /* excluded because they left the domain */
    size_t excluded_nonfinite; /* excluded because a field became non-finite or rho <= 0 */
    long wall_returns;      /* fluid particles put back out of a solid (solids.h) */
    double max_mach;        /* largest |u| / c0 of a fluid particle seen so far */
    double max_density_error; /* largest |rho / rho0 - 1| of a fluid particle seen so far */
    /* when [s] and where [m] the two were reached (the first such fluid
     * particle in the store's order, at the end of its step); NaN before */
    double max_mach_t, max_mach_x, max_mach_z;
    double max_density_error_t, max_density_error_x, max_density_error_z;
    double dt_limit;        /* largest fixed dt the last step would have accepted [s] */
    long rebuilds;          /* neighbour-list builds */
    double mean_neighbors;  /* mean true neighbours (r < 2h) of a fluid particle, last force pass */
    double list_entries;    /* mean neighbour-list length of a particle, last build */
    double list_skin;       /* skin of the current lists, 0 <= list_skin <= cfg.skin */
    double pairs_per_step;  /* pair interactions computed per step, last step */
    double t_neighbors, t_forces, t_integrate, t_filter, t_damping; /* wall seconds */
} sph_stats;

/* Creates an empty simulation. The configuration is checked and copied. */
sph_status sph_sim_create(sph_sim **out, const sph_config *cfg);
void sph_sim_free(sph_sim *sim);

/* Message of the last failure of a call on this handle ("" if none). */
const char *sph_sim_last_error(const sph_sim *sim);

/* A copy of the configuration the simulation runs with. */
void sph_sim_config(const sph_sim *sim, sph_config *out);

/* Registers a rigid body whose centre (rotation axis of a flap) is (xc, zc);
 * *id receives its index (0, 1, ...). Bodies start at rest. */
sph_status sph_sim_add_body(sph_sim *sim, double xc, double zc, int32_t *id);
size_t sph_sim_body_count(const sph_sim *sim);

/* Velocity of a body's centre and angular velocity, held constant until the
 * next call; switches the body to SPH_MOTION_VELOCITY. */
sph_status sph_sim_set_body_velocity(sph_sim *sim, int32_t body, double vx,
                                     double vz, double omega);

/* Prescribed motion, evaluated exactly at every stage of every step. */
sph_status sph_sim_set_body_motion(sph_sim *sim, int32_t body,
                                   const sph_motion *motion);

sph_status sph_sim_body_state(const sph_sim *sim, int32_t body,
                              sph_body_state *out);

/* Reserves room for n particles in total, so that later additions do not
 * reallocate. Fails with SPH_ENOMEM, changing nothing, for sizes that
 * cannot be allocated. */
sph_status sph_sim_reserve(sph_sim *sim, size_t n);

/* Appends n particles. u, w may be NULL (at rest); rho NULL means rho0;
 * mass NULL means rho * dx^2; body NULL means -1 (then no particle may be
 * SPH_MOVING). kind is required. All arrays are copied. Fails, adding
 * nothing, if any value is invalid. Invalidates earlier sph_particles
 * pointers. */
sph_status sph_sim_add_particles(sph_sim *sim, size_t n, const double *x,
                                 const double *z, const double *u,
                                 const double *w, const double *rho,
                                 const double *mass, const int32_t *kind,
                                 const int32_t *body);

/* Hydrostatic density (paper Eq. 19) for every particle below z_surface
 * (rho0 above); with set_mass also mass = rho dx^2. Only before the first
 * step. */
sph_status sph_sim_set_hydrostatic(sph_sim *sim, double z_surface, int set_mass);

/* Fills view with pointers to the particle arrays. The pointers stay valid
 * until the next sph_sim_add_particles or sph_sim_reserve that grows the
 * store; after it they still point to readable memory (the values at that
 * moment) until sph_sim_free, but no longer to the particles. Steps re-sort
 * the contents in place (use id to follow a particle). Writing through them
 * is allowed between steps. */
void sph_sim_particles(sph_sim *sim, sph_particles *view);

/* Sorts the particles by cell and builds the neighbour lists now (steps do
 * it when needed); afterwards the view's n_active counts the active ones. */
sph_status sph_sim_sort(sph_sim *sim);

/* One predictor-corrector step. On SPH_EDT (fixed dt above the limit) the
 * state (positions, velocities, fluid densities) is left as it was. */
sph_status sph_sim_step(sph_sim *sim);

/* One step of a flume whose paddles are driven by feedback, in one call:
 * sets the velocity of body bodies[k] to (vx[k], 0, 0) (a NaN keeps its
 * velocity), takes one step, then writes each body's displacement to
 * dx_out[k] and the free-surface height (sph_gauge_eta with threshold) on
 * the line x = x_probe[k] + dx_out[k] to z_out[k] (NaN where no fluid is
 * found there), and the step's length to *dt_out. On a failure of the step
 * nothing is written. */
sph_status sph_sim_step_paddles(sph_sim *sim, size_t n, const int32_t *bodies,
                                const double *vx, const double *x_probe,
                                double threshold, double *dx_out, double *z_out,
                                double *dt_out);

/* Fails as sph_sim_step would (SPH_EDT: a fixed dt above the stability limit
 * of the present state) without advancing: a driver calls it before writing
 * any output, so that a bad dt leaves no files behind. */
sph_status sph_sim_check_dt(sph_sim *sim);

/* Steps until the time reaches t_end or max_steps steps were taken
 * (max_steps <= 0: no limit). *steps_done (may be NULL) counts them. */
sph_status sph_sim_run(sph_sim *sim, double t_end, long max_steps,
                       long *steps_done);

double sph_sim_time(const sph_sim *sim);
long sph_sim_step_count(const sph_sim *sim);
void sph_sim_stats(const sph_sim *sim, sph_stats *out);

/* Description of the most recent particle exclusion ("" if none), e.g.
 * "particle id 1834 at step 12000 left the domain at x = 4.1, z = 2.3". */
const char *sph_sim_exclusion_report(const sph_sim *sim);

/* Number of OpenMP threads used by libsph (1 without OpenMP). */
void sph_set_num_threads(int n);
int sph_get_max_threads(void);

#endif
