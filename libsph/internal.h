/* Definitions shared by the libsph sources; not installed. */
#ifndef SPH_INTERNAL_H
#define SPH_INTERNAL_H

#include <stddef.h>
#include <stdint.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "sph/sph.h"

#define SPH_MSG_LEN 512
#define SPH_MAX_ZONES 8
#define SPH_MAX_SECTIONS 16

/* An overtopping section (measures.c). */
typedef struct sph_section {
    double x, zmin, zmax, volume;
} sph_section;

/* A group of wall particles whose load is measured: member[id] != 0. */
typedef struct sph_group {
    uint8_t *member;
    size_t n_ids;
} sph_group;

/* A solid outline that the fluid may not enter (solids.c). */
typedef struct sph_solid {
    size_t n;
    double *x, *z;                /* vertices; z points into the same allocation */
    double xlo, xhi, zlo, zhi;    /* bounding box */
    double orient;                /* +1 counter-clockwise, -1 clockwise */
    int32_t body;                 /* the body it moves with, or -1 */
    double *xr, *zr;              /* a body's outline at zero displacement */
    double cx, cz, vx, vz, omega; /* the body's centre and velocity at the stage */
    /* per edge, nonzero where the edge lies inside another solid (a paddle's
     * lower edge on the bed): no face the water touches (solids.c) */
    unsigned char *buried;
    /* a fixed solid's cells of side cell over its bounding box, nonzero where
     * a point may be inside (solids.c); NULL for a body's solid */
    unsigned char *mask;
    long mnx, mnz;
    double inv_cell;
} sph_solid;

/* Every failure goes through here (one breakpoint catches them all): formats
 * the message into the thread's last-error buffer and, if sim is not NULL,
 * into the handle's. Returns status. */
sph_status sph_fail(sph_sim *sim, sph_status status, const char *fmt, ...);

/* Clears the handle's last error at the start of a public call. */
void sph_clear_error(sph_sim *sim);

/* Wall-clock seconds (OpenMP timer where available). */
double sph_wtime(void);

/* Overflow-checked allocation of n elements of size bytes; NULL on failure
 * or if n * size does not fit. */
void *sph_alloc(size_t n, size_t size);

typedef struct sph_body {
    double xc0, zc0;         /* initial centre */
    double dx, dz, angle;    /* displacement at the current time */
    double vx, vz, omega;    /* velocity at the current time */
    double ax, az, alpha;    /* acceleration at the current time (walls' pressure) */
    sph_motion motion;
} sph_body;

/* Acceleration of a body's centre and its angular acceleration at time t
 * (prescribed motions; zero for SPH_MOTION_VELOCITY). */
void sph_body_acceleration(const sph_body *b, double t, double *ax, double *az,
                           double *alpha);

/* Kinematics of a body at a stage time t, relative to its state at the
 * current time of the run. */
typedef struct sph_stage_body {
    double tx, tz;        /* translation of the centre since the current time */
    double cs, sn;        /* cos and sin of the rotation since then */
    double xc, zc;        /* centre at the current time */
    double vx, vz, omega; /* velocity at t */
    double dx, dz, angle; /* displacement at t */
} sph_stage_body;

/* Position and velocity of a body at time t (exact for prescribed motions;
 * for SPH_MOTION_VELOCITY, extrapolated from the state at time t_now). */
void sph_body_at(const sph_body *b, double t_now, double t, double *dx,
                 double *dz, double *angle, double *vx, double *vz,
                 double *omega);

#define SPH_PI 3.14159265358979323846
#define SPH_PK 8
#define SPH_PQ 4

/* Shape of the kernel, W h^2 (0 for q >= 2), inline for the loops over
 * pairs; sph_kernel_w is the public form. */
static inline double sph_kernel_shape(int kernel, double q)
{
    if (!(q < 2.0) || q < 0.0)
        return 0.0;
    if (kernel == SPH_KERNEL_WENDLAND) {
        const double t = 1.0 - 0.5 * q;
        const double t2 = t * t;
        return 7.0 / (4.0 * SPH_PI) * t2 * t2 * (2.0 * q + 1.0);
    }
    if (kernel == SPH_KERNEL_CUBIC) {
        const double a = 10.0 / (7.0 * SPH_PI);
        if (q < 1.0)
            return a * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
        return a * 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
    }
    return 0.0;
}

/* The Tait pressure (paper Eq. 7, gamma = 7), inline for the sweeps over
 * every particle; sph_eos_pressure is the public form. */
static inline double sph_tait_pressure(double rho, double rho0, double b)
{
    const double r = rho / rho0;
    const double r2 = r * r;
    const double r4 = r2 * r2;
    return b * (r4 * r2 * r - 1.0); /* Eq. 7 */
}

struct sph_sim {
    sph_config cfg;
    double h;        /* smoothing length */
    double c0;       /* speed of sound */
    double b;        /* Tait constant */
    double radius;   /* cell side 2h (1 + skin) */
    double list_skin; /* skin of the current lists, <= cfg.skin (sim.c) */

    /* Particle store, structure of arrays; capacity cap. */
    size_t n, cap, n_active;
    double *x, *z, *u, *w, *rho, *p, *mass;
    int32_t *kind, *body, *id;

    /* Positions at the start of the step; with the predictor-corrector
     * also u, w, rho there; with Verlet, u0, w0, rho0 hold the last step's
     * change of u, w, rho (valid when verlet_ready). */
    double *x0, *z0, *u0, *w0, *rho0;
    int verlet_ready;
    /* Rates of the last force evaluation. */
    double *dudt, *dwdt, *drhodt;
    /* Per-particle term of a force pass (the filter's scratch between). */
    double *vsig; /* max_b |h u_ab . r_ab / (r_ab^2 + 0.01 h^2)| (time step) */
    /* SPS stress tau / rho^2 (xx, xz, zz) for the next force pass, which
     * overwrites it in place (it reads the copy in pq). Only allocated with
     * cfg.sps. */
    double *txx, *txz, *tzz;
    /* Single-precision copies of what the pair loop reads of a neighbour,
     * packed per particle so that one neighbour is one or two cache-line
     * reads: pk = x, z (relative to the domain centre), u, w, rho, m, P/rho^2,
     * m/rho; pq (SPS or density diffusion) = tau/rho^2 xx, xz, zz, fluid. */
    float *pk, *pq;
    /* XSPH-corrected velocity, only allocated with cfg.xsph. */
    double *ux, *wx;
    /* Positions at the last neighbour-list build. */
    double *xref, *zref;
    int32_t *perm;
    void *block; /* the one allocation holding all the arrays above (sim.c) */
    void **retired; /* earlier blocks, kept for the views into them */
    size_t nretired;

    sph_neighbors *nb;
    /* Per-thread buffers for decoded lists, nbuf_threads of nbuf_stride
     * entries (the longest list and SPH_LIST_SPARE, which the AVX2 loop
     * pads with), sized at each build. */
    int32_t *nbuf;
    size_t nbuf_stride, nbuf_cap;
    int nbuf_threads;
    int need_rebuild;
    double disp_step; /* largest |u| dt of the last step, for the rebuild test */

    sph_body *bodies;
    sph_stage_body *stage; /* scratch of body_cap entries for the step */
    size_t nbodies, body_cap;

    sph_damping_zone zones[SPH_MAX_ZONES];
    size_t nzones;
    sph_section sections[SPH_MAX_SECTIONS];
    size_t nsections;
    sph_group *groups;
    size_t ngroups;
    sph_solid *solids;
    size_t nsolids;

    double t;
    long step;
    double dt_last;
    int started;

    /* Statistics. */
    size_t excluded_domain, excluded_nonfinite;
    long wall_returns; /* fluid particles put back out of a solid */
    size_t n_fluid0; /* fluid particles ever added */
    double max_mach;
    double max_drho;       /* largest |rho / rho0 - 1| of a fluid particle seen so far */
    double mach_at[3], drho_at[3]; /* t, x, z where each was reached */
    double dt_limit;       /* cfl_max times the stability limit of the last step */
    long rebuilds;
    double mean_neighbors, pairs_per_step;
    double t_neighbors, t_forces, t_integrate, t_filter, t_damping;

    char err[SPH_MSG_LEN];
    char excl[SPH_MSG_LEN];
};

/* The team of a parallel loop over the lists: no more threads than list
 * buffers (the count of threads may have grown since the last build). */
static inline int sph_list_team(const sph_sim *s)
{
#ifdef _OPENMP
    const int t = omp_get_max_threads();
    return t < s->nbuf_threads ? t : s->nbuf_threads;
#else
    (void)s;
    return 1;
#endif
}

/* The calling thread's list buffer. */
static inline int32_t *sph_list_buffer(const sph_sim *s)
{
#ifdef _OPENMP
    return s->nbuf + (size_t)omp_get_thread_num() * s->nbuf_stride;
#else
    return s->nbuf;
#endif
}

/* Re-sorts the particles by cell, drops excluded ones to the end and
 * rebuilds the neighbour lists from the current positions. */
sph_status sph_sim_rebuild(sph_sim *sim);

/* Lists of the first n_active particles at positions x, z (which must be
 * sorted as the last sort left them) and their decoding buffers. */
sph_status sph_sim_build_lists(sph_sim *s, const double *x, const double *z);

/* Sets the skin of the lists built from now on (0 <= skin <= cfg.skin). */
void sph_sim_set_list_skin(sph_sim *sim, double skin);

/* Pressure from rho (the equation of state). */
void sph_sim_update_pressure(sph_sim *sim);

/* One evaluation of the rates at the current state, the pressures of the
 * equation of state included (forces.c); returns the number of active fluid
 * particles. */
size_t sph_forces_pass(sph_sim *sim);

/* Stability limit of the time step from the last force pass (forces.c). */
double sph_forces_dt_limit(const sph_sim *sim);

/* Configured filter, run from the step (filter.c). */
void sph_filter_run(sph_sim *sim, int type, size_t *n_fallback);

/* Applies all damping zones after a step of length dt (damping.c). */
void sph_damping_run(sph_sim *sim, double dt);

/* Adds the volume that crossed each section during the step just taken
 * (measures.c); needs the positions at the step's start (x0, z0). */
void sph_measure_sections_step(sph_sim *sim);

/* Puts a fluid particle that ended a stage at (*x, *z) inside a solid back
 * in front of the surface its path from (x0, z0) crossed, without its
 * velocity into it (solids.c); returns 1 if it was inside. */
int sph_solids_put_back(const sph_sim *sim, double x0, double z0, double *x, double *z,
                        double *u, double *w);

/* Whether (x, z) may be inside a solid: in its bounding box and, for a fixed
 * solid, in a cell of its mask; the cheap test that spares almost every
 * particle the call above. */
static inline int sph_solids_near(const sph_solid *sol, size_t n, double x, double z)
{
    size_t k;
    for (k = 0; k < n; ++k) {
        long ix, iz;
        if (!(x >= sol[k].xlo && x <= sol[k].xhi && z >= sol[k].zlo && z <= sol[k].zhi))
            continue;
        if (!sol[k].mask)
            return 1;
        /* a tank's outline boxes the whole fluid: its cells clear most of it */
        ix = (long)((x - sol[k].xlo) * sol[k].inv_cell);
        iz = (long)((z - sol[k].zlo) * sol[k].inv_cell);
        ix = ix < sol[k].mnx ? ix : sol[k].mnx - 1;
        iz = iz < sol[k].mnz ? iz : sol[k].mnz - 1;
        if (sol[k].mask[iz * sol[k].mnx + ix])
            return 1;
    }
    return 0;
}
void sph_solids_free(sph_sim *sim);

/* Moves the outlines of body solids to the bodies' positions at time t
 * (before a stage's fluid update tests particles against them). */
void sph_solids_follow(sph_sim *sim, double t);

/* Sums of V_b W and of V_b W times p, u, w, z over the fluid within 2h of
 * (x, z) (the last five only with want_fields), from the cell list of the
 * last step (gauges.c). */
typedef struct sph_moments {
    double vw, p, u, w, z;
} sph_moments;
sph_moments sph_gauge_gather(const sph_sim *sim, double x, double z, int want_fields);

/* Ensures the neighbour lists are valid for the current positions;
 * _moved with the largest displacement squared since the lists were built
 * already measured (by a sweep that had other work to do). */
sph_status sph_sim_refresh(sph_sim *sim);
sph_status sph_sim_refresh_moved(sph_sim *sim, double moved2);

#endif
