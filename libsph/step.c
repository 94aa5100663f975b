/* Time stepping (the predictor-corrector of Monaghan 1989, or Verlet), body
 * kinematics and the exclusion of particles that leave the domain or stop
 * being finite. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"


#define DT_TOLERANCE 1.05 /* see the fixed-dt check in begin_step */
/* Robert-Asselin coefficient of the Verlet step (see verlet_fluid) */
#define VERLET_ASSELIN 0.05

/* How a stage sets the densities: phi0 + dt F (predictor-corrector), or
 * phi - (last change) + span F (Verlet) or phi + dt F (Verlet's first
 * step), the change kept in the *0 arrays. */
enum stage_kind { STAGE_PC, STAGE_VERLET, STAGE_EULER };

/* The change a Verlet step keeps: this step's, less ra times its difference
 * from the last one kept (the Robert-Asselin filter, see verlet_fluid). */
static inline double kept_change(double change, double last, double ra)
{
    return change - ra * (change - last);
}

/* Ramp r(t) = (1 - cos(pi t / T)) / 2 on [0, T] and its derivative. */
static void ramp(double t, double duration, double *r, double *dr)
{
    if (duration <= 0.0 || t >= duration) {
        *r = 1.0;
        *dr = 0.0;
    } else if (t <= 0.0) {
        *r = 0.0;
        *dr = 0.0;
    } else {
        *r = 0.5 * (1.0 - cos(SPH_PI * t / duration));
        *dr = 0.5 * SPH_PI / duration * sin(SPH_PI * t / duration);
    }
}

void sph_body_at(const sph_body *b, double t_now, double t, double *dx, double *dz,
                 double *angle, double *vx, double *vz, double *omega)
{
    const sph_motion *m = &b->motion;
    double r, dr, s, c, val, rate;
    if (m->type == SPH_MOTION_VELOCITY) {
        const double tau = t - t_now;
        *dx = b->dx + b->vx * tau;
        *dz = b->dz + b->vz * tau;
        *angle = b->angle + b->omega * tau;
        *vx = b->vx;
        *vz = b->vz;
        *omega = b->omega;
        return;
    }
    ramp(t, m->ramp, &r, &dr);
    s = sin(m->omega * t + m->phase);
    c = cos(m->omega * t + m->phase);
    val = r * m->amplitude * s;
    rate = dr * m->amplitude * s + r * m->amplitude * m->omega * c;
    *dz = b->dz;
    *vz = 0.0;
    if (m->type == SPH_MOTION_PISTON) {
        *dx = val;
        *vx = rate;
        *angle = b->angle;
        *omega = 0.0;
    } else {
        *dx = b->dx;
        *vx = 0.0;
        *angle = val;
        *omega = rate;
    }
}

void sph_body_acceleration(const sph_body *b, double t, double *ax, double *az,
                           double *alpha)
{
    const sph_motion *m = &b->motion;
    double r, dr, ddr = 0.0, s, c, acc;
    *ax = *az = *alpha = 0.0;
    if (m->type == SPH_MOTION_VELOCITY)
        return;
    ramp(t, m->ramp, &r, &dr);
    if (m->ramp > 0.0 && t > 0.0 && t < m->ramp)
        ddr = 0.5 * SPH_PI * SPH_PI / (m->ramp * m->ramp) * cos(SPH_PI * t / m->ramp);
    s = sin(m->omega * t + m->phase);
    c = cos(m->omega * t + m->phase);
    acc = m->amplitude * (ddr * s + 2.0 * dr * m->omega * c - r * m->omega * m->omega * s);
    if (m->type == SPH_MOTION_PISTON)
        *ax = acc;
    else
        *alpha = acc;
}

/* Kinematics of every body at time t, relative to its state at s->t. */
static void bodies_at(const sph_sim *s, double t, sph_stage_body *sb)
{
    size_t k;
    for (k = 0; k < s->nbodies; ++k) {
        const sph_body *b = &s->bodies[k];
        sph_body_at(b, s->t, t, &sb[k].dx, &sb[k].dz, &sb[k].angle, &sb[k].vx, &sb[k].vz,
                    &sb[k].omega);
        sb[k].tx = sb[k].dx - b->dx;
        sb[k].tz = sb[k].dz - b->dz;
        sb[k].cs = cos(sb[k].angle - b->angle);
        sb[k].sn = sin(sb[k].angle - b->angle);
        sb[k].xc = b->xc0 + b->dx;
        sb[k].zc = b->zc0 + b->dz;
    }
}

/* Moves a body particle from its position at s->t (x0, z0) to time t. */
static void move_body_particle(const sph_stage_body *b, double x0, double z0, double *x,
                               double *z, double *u, double *w)
{
    const double rx = x0 - b->xc, rz = z0 - b->zc;
    const double nx = b->cs * rx - b->sn * rz, nz = b->sn * rx + b->cs * rz;
    *x = b->xc + b->tx + nx;
    *z = b->zc + b->tz + nz;
    *u = b->vx - b->omega * nz;
    *w = b->vz + b->omega * nx;
}

static int particle_bad(const sph_sim *s, size_t i)
{
    const sph_config *c = &s->cfg;
    const double x = s->x[i], z = s->z[i];
    if (s->kind[i] == SPH_EXCLUDED)
        return 0;
    if (!(isfinite(x) && isfinite(z) && isfinite(s->u[i]) && isfinite(s->w[i]) &&
          isfinite(s->rho[i]) && s->rho[i] > 0.0))
        return 2;
    if (!(x >= c->xmin && x <= c->xmax && z >= c->zmin && z <= c->zmax))
        return 1;
    return 0;
}

/* particle_bad's test without branches, so that the sweeps over every
 * particle vectorise: a comparison with NaN is false (the domain bounds
 * catch a non-finite position), and v - v is NaN for an infinite v. The
 * bounds are a local copy: through s, a store in the sweep could alias
 * them. */
typedef struct suspect_test {
    double xmin, xmax, zmin, zmax;
} suspect_test;

static inline int suspect(const suspect_test *b, double x, double z, double u, double w,
                          double r, int32_t kind)
{
    const int ok = (x >= b->xmin) & (x <= b->xmax) & (z >= b->zmin) & (z <= b->zmax) &
                   (u - u == 0.0) & (w - w == 0.0) & (r > 0.0) & (r - r == 0.0);
    return !ok & (kind != SPH_EXCLUDED);
}

static suspect_test suspect_bounds(const sph_sim *s)
{
    const suspect_test b = {s->cfg.xmin, s->cfg.xmax, s->cfg.zmin, s->cfg.zmax};
    return b;
}

static int particle_suspect(const sph_sim *s, size_t i)
{
    const suspect_test b = suspect_bounds(s);
    return suspect(&b, s->x[i], s->z[i], s->u[i], s->w[i], s->rho[i], s->kind[i]);
}

/* The count of particles from .. to-1 that left the domain or are not
 * finite (the sweeps check all n: new ones are not sorted into the active
 * range yet). */
static long count_suspects(const sph_sim *s, size_t from, size_t to)
{
    long nbad = 0;
    size_t i;
    for (i = from; i < to; ++i)
        nbad += particle_suspect(s, i);
    return nbad;
}

/* Marks the particles that left the domain or are not finite as excluded
 * and re-sorts; called when a sweep counted some. when names the point of
 * the step. */
static sph_status exclude_found(sph_sim *s, const char *when)
{
    size_t i;
    for (i = 0; i < s->n; ++i) {
        const int why = particle_bad(s, i);
        if (!why)
            continue;
        if (why == 1) {
            s->excluded_domain++;
            snprintf(s->excl, sizeof s->excl,
                     "particle id %d at step %ld (%s) left the domain at x = %g, z = %g",
                     (int)s->id[i], s->step, when, s->x[i], s->z[i]);
        } else {
            s->excluded_nonfinite++;
            snprintf(s->excl, sizeof s->excl,
                     "particle id %d at step %ld (%s) is not finite: x = %g, z = %g, u = "
                     "%g, w = %g, density %g",
                     (int)s->id[i], s->step, when, s->x[i], s->z[i], s->u[i], s->w[i],
                     s->rho[i]);
        }
        s->kind[i] = SPH_EXCLUDED;
        s->u[i] = s->w[i] = 0.0;
    }
    s->need_rebuild = 1;
    return sph_sim_rebuild(s);
}

/* Advances one boundary particle's density and a body particle to the
 * stage that sb holds (bodies_at). */
static inline void stage_solid(sph_sim *s, long i, const sph_stage_body *sb, double dt_rho,
                               enum stage_kind how)
{
    /* extrapolated walls get their density from the fluid in each force pass */
    if (s->cfg.boundary == SPH_BOUNDARY_DYNAMIC) {
        const double rho0 = s->cfg.rho0;
        const double keep = how == STAGE_VERLET ? 1.0 : 0.0;
        const double ra = how == STAGE_VERLET ? VERLET_ASSELIN : 0.0;
        double r = how == STAGE_PC ? s->rho0[i] + dt_rho * s->drhodt[i]
                                   : s->rho[i] - keep * s->rho0[i] + dt_rho * s->drhodt[i];
        r = s->cfg.boundary_rho_floor && r < rho0 ? rho0 : r;
        if (how != STAGE_PC) /* the change kept, as in verlet_fluid */
            s->rho0[i] = kept_change(r - s->rho[i], s->rho0[i], ra);
        s->rho[i] = r;
    }
    if (s->kind[i] == SPH_MOVING)
        move_body_particle(&sb[s->body[i]], s->x0[i], s->z0[i], &s->x[i], &s->z[i], &s->u[i],
                           &s->w[i]);
}

/* A predictor-corrector stage at time t: fluid phi = phi0 + dt F, positions
 * with velocity u0 + dtu F_u (plus the XSPH correction), and the solids'
 * particles (stage_solid). The predictor first saves phi^n into the *0
 * arrays, particle by particle in the same sweep. A fluid particle that
 * this moves into a solid (a body's where it is at t) is put back
 * (solids.h); in the corrector it is added to wall_returns. Returns the
 * count of suspect particles after the stage (the corrector's is end_sweep's
 * to count). */
static long stage_pc(sph_sim *s, double dt, double dtu, double t, int predictor)
{
    /* local restrict pointers: through s, every store could alias the
     * handle, and the loop would reload each array pointer per particle */
    const int xsph = s->cfg.xsph;
    const int32_t *restrict kind = s->kind;
    double *restrict x0 = s->x0, *restrict z0 = s->z0, *restrict u0 = s->u0;
    double *restrict w0 = s->w0, *restrict rho0 = s->rho0;
    const double *restrict dudt = s->dudt, *restrict dwdt = s->dwdt;
    const double *restrict drhodt = s->drhodt, *restrict ux = s->ux, *restrict wx = s->wx;
    double *restrict x = s->x, *restrict z = s->z, *restrict u = s->u, *restrict w = s->w;
    double *restrict rho = s->rho;
    const sph_solid *sol = s->solids;
    const sph_stage_body *sb = s->stage;
    const size_t nsol = s->nsolids;
    const suspect_test bt = suspect_bounds(s);
    long i, returns = 0, nbad = 0;
    sph_solids_follow(s, t);
    bodies_at(s, t, s->stage);
#ifdef _OPENMP
#pragma omp parallel for schedule(static) reduction(+ : returns, nbad)
#endif
    for (i = 0; i < (long)s->n_active; ++i) {
        double vx, vz;
        if (predictor) {
            x0[i] = x[i];
            z0[i] = z[i];
            u0[i] = u[i];
            w0[i] = w[i];
            rho0[i] = rho[i];
        }
        if (kind[i] != SPH_FLUID) {
            stage_solid(s, i, sb, dt, STAGE_PC);
        } else {
            vx = u0[i] + dtu * dudt[i];
            vz = w0[i] + dtu * dwdt[i];
            if (xsph) {
                vx += ux[i];
                vz += wx[i];
            }
            x[i] = x0[i] + dt * vx;
            z[i] = z0[i] + dt * vz;
            u[i] = u0[i] + dt * dudt[i];
            w[i] = w0[i] + dt * dwdt[i];
            rho[i] = rho0[i] + dt * drhodt[i];
            if (nsol && sph_solids_near(sol, nsol, x[i], z[i]))
                returns += sph_solids_put_back(s, x0[i], z0[i], &x[i], &z[i], &u[i], &w[i]);
        }
        nbad += predictor && suspect(&bt, x[i], z[i], u[i], w[i], rho[i], kind[i]);
    }
    if (!predictor)
        s->wall_returns += returns;
    return predictor ? nbad + count_suspects(s, s->n_active, s->n) : 0;
}

/* Verlet's fluid update, in place of the paper's predictor-corrector:
 * u^(n+1) = u^(n-1) + span F^n with span = dt^(n-1) + dt^n (the leapfrog),
 * written as u^n - (last change) + span F^n so that what is done to u^n
 * between steps (damping, put-backs, writes) is kept; the first step is
 * forward Euler (span = dt). Positions x^(n+1) = x^n + dt u^n + dt^2/2 F^n
 * (plus XSPH). The leapfrog's second solution, which flips sign every step,
 * grows from the viscous terms and blew still water up; the Robert-Asselin
 * filter (Asselin 1972) damps it: u^n becomes u^n + nu (u^(n+1) - 2 u^n +
 * u^(n-1)), so the change kept is the new one less nu times its difference
 * from the last. A wave of frequency omega loses about nu (omega dt)^2 / 2
 * of its amplitude per step to it, 0.03% per period for 1.2 s waves at
 * a CFL step of 3.8e-4 s (docs/numerics.md section 18). Periodic Euler
 * steps, the other cure, let still water's kinetic energy grow 50-fold in
 * 60 s. The same sweep advances the solids' particles (stage_solid). */
static void verlet_fluid(sph_sim *s, double dt, double span, enum stage_kind how)
{
    const int xsph = s->cfg.xsph;
    const double keep = how == STAGE_VERLET ? 1.0 : 0.0;
    const double ra = how == STAGE_VERLET ? VERLET_ASSELIN : 0.0;
    const int32_t *restrict kind = s->kind;
    double *restrict x0 = s->x0, *restrict z0 = s->z0;
    const double *restrict dudt = s->dudt, *restrict dwdt = s->dwdt;
    const double *restrict drhodt = s->drhodt, *restrict ux = s->ux, *restrict wx = s->wx;
    double *restrict du = s->u0, *restrict dw = s->w0, *restrict drho = s->rho0;
    double *restrict x = s->x, *restrict z = s->z, *restrict u = s->u, *restrict w = s->w;
    double *restrict rho = s->rho;
    const sph_solid *sol = s->solids;
    const size_t nsol = s->nsolids;
    const sph_stage_body *sb = s->stage;
    long i, returns = 0;
    sph_solids_follow(s, s->t + dt);
    bodies_at(s, s->t + dt, s->stage);
#ifdef _OPENMP
#pragma omp parallel for schedule(static) reduction(+ : returns)
#endif
    for (i = 0; i < (long)s->n_active; ++i) {
        double vx, vz, un, wn, rn;
        /* the start of the step, for put-backs and the bodies' particles */
        x0[i] = x[i];
        z0[i] = z[i];
        if (kind[i] != SPH_FLUID) {
            stage_solid(s, i, sb, span, how);
            continue;
        }
        vx = u[i] + 0.5 * dt * dudt[i];
        vz = w[i] + 0.5 * dt * dwdt[i];
        if (xsph) {
            vx += ux[i];
            vz += wx[i];
        }
        un = u[i] - keep * du[i] + span * dudt[i];
        wn = w[i] - keep * dw[i] + span * dwdt[i];
        rn = rho[i] - keep * drho[i] + span * drhodt[i];
        du[i] = kept_change(un - u[i], du[i], ra);
        dw[i] = kept_change(wn - w[i], dw[i], ra);
        drho[i] = kept_change(rn - rho[i], drho[i], ra);
        x[i] = x0[i] + dt * vx;
        z[i] = z0[i] + dt * vz;
        u[i] = un;
        w[i] = wn;
        rho[i] = rn;
        /* a particle put back restarts its chain from its new velocity */
        if (nsol && sph_solids_near(sol, nsol, x[i], z[i]) &&
            sph_solids_put_back(s, x0[i], z0[i], &x[i], &z[i], &u[i], &w[i])) {
            du[i] = dw[i] = 0.0;
            ++returns;
        }
    }
    s->wall_returns += returns;
}

static void finish_bodies(sph_sim *s, double t)
{
    size_t k;
    for (k = 0; k < s->nbodies; ++k) {
        sph_body *b = &s->bodies[k];
        double dx, dz, ang, vx, vz, om;
        sph_body_at(b, s->t, t, &dx, &dz, &ang, &vx, &vz, &om);
        b->dx = dx;
        b->dz = dz;
        b->angle = ang;
        b->vx = vx;
        b->vz = vz;
        b->omega = om;
        if (b->motion.type != SPH_MOTION_VELOCITY)
            sph_body_acceleration(b, t, &b->ax, &b->az, &b->alpha);
    }
}

/* When and where a new largest speed squared (what 0) or density error
 * (what 1) was reached: the first fluid particle that has it, so that a
 * transient peak can be found afterwards. A serial sweep, only on a new
 * peak. */
static void record_peak(sph_sim *s, double peak, int what, double at[3])
{
    const double rho0 = s->cfg.rho0;
    size_t i;
    for (i = 0; i < s->n_active; ++i) {
        const double v = what ? fabs(s->rho[i] / rho0 - 1.0)
                              : s->u[i] * s->u[i] + s->w[i] * s->w[i];
        if (s->kind[i] == SPH_FLUID && v == peak) {
            at[0] = s->t;
            at[1] = s->x[i];
            at[2] = s->z[i];
            return;
        }
    }
}

/* The end of a step in one sweep, where there were three (and as many
 * wake-ups of the threads): the run's speed statistics, the pressures of
 * the equation of state (a suspect particle keeps its last one) and the
 * count of suspect particles, which it returns. */
static long end_sweep(sph_sim *s, double dt)
{
    const double rho0 = s->cfg.rho0, b = s->b;
    const suspect_test bt = suspect_bounds(s);
    const double *restrict x = s->x, *restrict z = s->z, *restrict u = s->u;
    const double *restrict w = s->w, *restrict rho = s->rho;
    const int32_t *restrict kind = s->kind;
    double *restrict p = s->p;
    const long na = (long)s->n_active;
    double vmax2 = 0.0, fmax2 = 0.0, drho = 0.0;
    long i, nbad;
    int nb = 0; /* as in start_sweep */
#ifdef _OPENMP
#pragma omp parallel for simd schedule(static) reduction(max : vmax2, fmax2, drho) \
    reduction(+ : nb)
#endif
    for (i = 0; i < na; ++i) {
        const double v2 = u[i] * u[i] + w[i] * w[i], r = rho[i];
        const int fluid = kind[i] == SPH_FLUID;
        const int bad = suspect(&bt, x[i], z[i], u[i], w[i], r, kind[i]);
        const double vf = fluid ? v2 : 0.0, d = fluid ? fabs(r / rho0 - 1.0) : 0.0;
        vmax2 = v2 > vmax2 ? v2 : vmax2;
        fmax2 = vf > fmax2 ? vf : fmax2;
        drho = d > drho ? d : drho;
        p[i] = bad ? p[i] : sph_tait_pressure(r, rho0, b);
        nb += bad;
    }
    nbad = nb + count_suspects(s, s->n_active, s->n);
    if (sqrt(fmax2) / s->c0 > s->max_mach) {
        s->max_mach = sqrt(fmax2) / s->c0;
        record_peak(s, fmax2, 0, s->mach_at);
    }
    if (drho > s->max_drho) {
        s->max_drho = drho;
        record_peak(s, drho, 1, s->drho_at);
    }
    s->disp_step = sqrt(vmax2) * dt;
    return nbad;
}

/* The start of a step in one sweep: the count of suspect particles (values
 * written through the views since the last step) and, unless the lists are
 * to be rebuilt anyway, the largest displacement squared since they were
 * built (*moved2). */
static long start_sweep(const sph_sim *s, double *moved2)
{
    const double track = s->need_rebuild ? 0.0 : 1.0;
    const suspect_test bt = suspect_bounds(s);
    const double *restrict x = s->x, *restrict z = s->z, *restrict u = s->u;
    const double *restrict w = s->w, *restrict rho = s->rho;
    const double *restrict xr = s->xref, *restrict zr = s->zref;
    const int32_t *restrict kind = s->kind;
    const long na = (long)s->n_active;
    double dmax = 0.0;
    long i;
    int nbad = 0; /* an int count and simd: the loop vectorises (all exact) */
#ifdef _OPENMP
#pragma omp parallel for simd schedule(static) reduction(max : dmax) reduction(+ : nbad)
#endif
    for (i = 0; i < na; ++i) {
        const double ddx = x[i] - xr[i], ddz = z[i] - zr[i];
        const double d2 = track * (ddx * ddx + ddz * ddz);
        dmax = d2 > dmax ? d2 : dmax;
        nbad += suspect(&bt, x[i], z[i], u[i], w[i], rho[i], kind[i]);
    }
    *moved2 = dmax;
    return nbad + count_suspects(s, s->n_active, s->n);
}

/* Body particles take the velocity their body has now (it may have been
 * set since the last step). */
static void sync_body_velocities(sph_sim *s)
{
    sph_stage_body *sb = s->stage;
    long i;
    if (s->nbodies == 0)
        return;
    bodies_at(s, s->t, sb);
#ifdef _OPENMP
#pragma omp parallel for schedule(static)
#endif
    for (i = 0; i < (long)s->n_active; ++i)
        if (s->kind[i] == SPH_MOVING)
            move_body_particle(&sb[s->body[i]], s->x[i], s->z[i], &s->x[i], &s->z[i],
                               &s->u[i], &s->w[i]);
}

/* The start of a step: the state checked and refreshed, the forces of
 * phi^n computed and the step size chosen (*dt); fails with SPH_EDT when a
 * fixed dt exceeds the stability limit, leaving the state as it was. */
static sph_status begin_step(sph_sim *s, double *dt)
{
    sph_status st;
    double limit, t0, moved2;
    size_t nfluid;
    sph_clear_error(s);
    if (s->n == 0)
        return sph_fail(s, SPH_ESTATE, "the simulation has no particles");
    if (start_sweep(s, &moved2)) {
        st = exclude_found(s, "at its start");
        if (!st)
            st = sph_sim_refresh(s);
    } else {
        st = sph_sim_refresh_moved(s, moved2);
    }
    if (st)
        return st;

    t0 = sph_wtime();
    sync_body_velocities(s);
    nfluid = sph_forces_pass(s);
    s->t_forces += sph_wtime() - t0;
    if (s->n_fluid0 > 0 && nfluid == 0)
        return sph_fail(s, SPH_EUNSTABLE,
                        "all %zu fluid particles have been excluded by step %ld (last: %s)",
                        s->n_fluid0, s->step, s->excl);
    limit = sph_forces_dt_limit(s);
    s->dt_limit = s->cfg.cfl_max * limit;
    if (s->cfg.dt_mode != SPH_DT_FIXED) {
        *dt = s->cfg.cfl * limit;
        return SPH_OK;
    }
    *dt = s->cfg.dt;
    /* the limit moves by a fraction of a percent from step to step with the
     * signal velocity: a dt chosen at the limit must not be refused for
     * that, a dt clearly above it must */
    if (*dt > DT_TOLERANCE * s->cfg.cfl_max * limit)
        return sph_fail(s, SPH_EDT,
                        "dt %g exceeds the stability limit %.3g at step %ld (cfl_max "
                        "%g times min(sqrt(h/|a|), h/(c0 + max mu)) = %.3g)",
                        *dt, s->cfg.cfl_max * limit, s->step, s->cfg.cfl_max, limit);
    return SPH_OK;
}

sph_status sph_sim_check_dt(sph_sim *s)
{
    if (!s)
        return sph_fail(NULL, SPH_EINVAL, "sph_sim_check_dt: sim must not be NULL");
    double dt = 0.0;
    return begin_step(s, &dt);
}

/* What follows the fluid update in either scheme: damping, sections, the
 * clock, statistics, exclusions and the density filter. */
static sph_status end_step(sph_sim *s, double dt)
{
    sph_status st;
    double t0;
    if (s->nzones) {
        t0 = sph_wtime();
        sph_damping_run(s, dt);
        s->t_damping += sph_wtime() - t0;
    }
    if (s->nsections)
        sph_measure_sections_step(s);
    s->t += dt;
    s->step++;
    s->dt_last = dt;
    if (end_sweep(s, dt)) {
        st = exclude_found(s, "at its end");
        if (st)
            return st;
        sph_sim_update_pressure(s);
    }
    if (s->cfg.filter != SPH_FILTER_NONE && s->step % s->cfg.filter_period == 0) {
        t0 = sph_wtime();
        sph_filter_run(s, s->cfg.filter, NULL);
        sph_sim_update_pressure(s);
        s->t_filter += sph_wtime() - t0;
    }
    return SPH_OK;
}

/* One force pass, at phi^n (begin_step's). */
static sph_status verlet_step(sph_sim *s, double dt)
{
    const int euler = !s->verlet_ready;
    const enum stage_kind how = euler ? STAGE_EULER : STAGE_VERLET;
    const double span = euler ? dt : s->dt_last + dt;
    double t0 = sph_wtime();
    if (euler) { /* no last change yet; the arrays may hold anything, NaN too */
        const size_t n = s->n_active;
        memset(s->u0, 0, n * sizeof *s->u0);
        memset(s->w0, 0, n * sizeof *s->w0);
        memset(s->rho0, 0, n * sizeof *s->rho0);
    }
    verlet_fluid(s, dt, span, how);
    finish_bodies(s, s->t + dt);
    s->verlet_ready = 1;
    s->t_integrate += sph_wtime() - t0;
    return end_step(s, dt);
}

sph_status sph_sim_step(sph_sim *s)
{
    if (!s)
        return sph_fail(NULL, SPH_EINVAL, "sph_sim_step: sim must not be NULL");
    sph_status st;
    double dt = 0.0, t0, pairs;
    long nbad;
    st = begin_step(s, &dt);
    if (st)
        return st;
    s->started = 1;
    if (s->cfg.integrator == SPH_INTEGRATOR_VERLET)
        return verlet_step(s, dt);
    pairs = s->pairs_per_step;

    /* predictor: phi^(n+1/2) = phi^n + dt/2 F(phi^n) */
    t0 = sph_wtime();
    nbad = stage_pc(s, 0.5 * dt, 0.0, s->t + 0.5 * dt, 1);
    s->t_integrate += sph_wtime() - t0;
    if (nbad) {
        st = exclude_found(s, "after the predictor");
        if (st)
            return st;
    }

    /* corrector: phi^(n+1) = 2 phi^(n+1/2) - phi^n = phi^n + dt F(phi^(n+1/2)) */
    t0 = sph_wtime();
    sph_forces_pass(s);
    s->pairs_per_step += pairs;
    s->t_forces += sph_wtime() - t0;
    t0 = sph_wtime();
    stage_pc(s, dt, 0.5 * dt, s->t + dt, 0);
    finish_bodies(s, s->t + dt);
    s->t_integrate += sph_wtime() - t0;
    return end_step(s, dt);
}

sph_status sph_sim_step_paddles(sph_sim *s, size_t n, const int32_t *bodies,
                                const double *vx, const double *x_probe, double threshold,
                                double *dx_out, double *z_out, double *dt_out)
{
    sph_status st;
    size_t k;
    if (!s)
        return sph_fail(NULL, SPH_EINVAL, "sph_sim_step_paddles: sim is NULL");
    sph_clear_error(s);
    if (n > 0 && (!bodies || !x_probe || !dx_out || !z_out))
        return sph_fail(s, SPH_EINVAL,
                        "sph_sim_step_paddles: bodies, x_probe, dx_out and z_out are "
                        "required for %zu paddles", n);
    if (!(threshold > 0.0 && threshold < 1.0))
        return sph_fail(s, SPH_EINVAL, "gauge threshold %g must be in (0, 1)", threshold);
    for (k = 0; k < n; ++k) {
        if (bodies[k] < 0 || (size_t)bodies[k] >= s->nbodies)
            return sph_fail(s, SPH_EINVAL, "body %d does not exist (%zu bodies)",
                            (int)bodies[k], s->nbodies);
        if (!isfinite(x_probe[k]))
            return sph_fail(s, SPH_EINVAL, "paddle %zu probe x %g is not finite", k,
                            x_probe[k]);
    }
    for (k = 0; vx && k < n; ++k)
        if (!isnan(vx[k])) {
            st = sph_sim_set_body_velocity(s, bodies[k], vx[k], 0.0, 0.0);
            if (st)
                return st;
        }
    st = sph_sim_step(s);
    if (st)
        return st;
    for (k = 0; k < n; ++k) {
        const sph_body *b = &s->bodies[bodies[k]];
        double z;
        dx_out[k] = b->dx;
        z_out[k] = sph_gauge_eta(s, x_probe[k] + b->dx, threshold, &z) == SPH_OK ? z : NAN;
    }
    if (dt_out)
        *dt_out = s->dt_last;
    return SPH_OK;
}

sph_status sph_sim_run(sph_sim *s, double t_end, long max_steps, long *steps_done)
{
    if (!s)
        return sph_fail(NULL, SPH_EINVAL, "sph_sim_run: sim must not be NULL");
    long k = 0;
    sph_status st = SPH_OK;
    sph_clear_error(s);
    if (!isfinite(t_end))
        return sph_fail(s, SPH_EINVAL, "run end time %g is not finite", t_end);
    while (max_steps <= 0 || k < max_steps) {
        /* stop within a millionth of a step of t_end, not one step past it */
        const double slack = 1e-6 * (s->dt_last > 0.0 ? s->dt_last : s->cfg.dt);
        if (s->t >= t_end - slack)
            break;
        st = sph_sim_step(s);
        if (st)
            break;
        ++k;
    }
    if (steps_done)
        *steps_done = k;
    return st;
}
