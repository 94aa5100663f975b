/* The simulation handle: particle store (structure of arrays), bodies,
 * views, statistics and the re-sort by cell. Time stepping is in step.c. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "internal.h"

/* Every per-particle array, with its element size (0: the feature that
 * needs it is off, and it stays NULL). The first SPH_N_STATE hold state and
 * follow a re-sort (sph_sim_rebuild); the rest are work arrays. */
#define SPH_N_STATE 15
#define SPH_N_ARRAYS 29
static int particle_arrays(sph_sim *s, void **a[SPH_N_ARRAYS], size_t size[SPH_N_ARRAYS])
{
    const size_t d = sizeof(double), sps = s->cfg.sps ? d : 0;
    const size_t i4 = sizeof(int32_t);
    void **ptr[SPH_N_ARRAYS] = {
        (void **)&s->x,    (void **)&s->z,    (void **)&s->u,    (void **)&s->w,
        (void **)&s->rho,  (void **)&s->p,    (void **)&s->mass, (void **)&s->x0,
        (void **)&s->z0,   (void **)&s->u0,   (void **)&s->w0,   (void **)&s->rho0,
        (void **)&s->txx,  (void **)&s->txz,  (void **)&s->tzz,
        (void **)&s->dudt, (void **)&s->dwdt, (void **)&s->drhodt,
        (void **)&s->vsig, (void **)&s->xref, (void **)&s->zref,
        (void **)&s->ux,   (void **)&s->wx,   (void **)&s->pk,   (void **)&s->pq,
        (void **)&s->kind, (void **)&s->body, (void **)&s->id, (void **)&s->perm};
    const size_t sz[SPH_N_ARRAYS] = {
        d, d, d, d, d, d, d, d, d, d, d, d, sps, sps, sps,
        d, d, d, d, d, d, s->cfg.xsph ? d : 0, s->cfg.xsph ? d : 0,
        SPH_PK * sizeof(float), s->cfg.sps || s->cfg.delta > 0.0 ? SPH_PQ * sizeof(float) : 0,
        i4, i4, i4, i4};
    int k;
    for (k = 0; k < SPH_N_ARRAYS; ++k) {
        a[k] = ptr[k];
        size[k] = sz[k];
    }
    return SPH_N_ARRAYS;
}

/* Grows every array to hold cap particles; on failure the capacity stays.
 * All arrays share one block, each starting 64 bytes further modulo 4 KiB
 * than the one before: arrays allocated one by one are all page aligned
 * alike, and a loop streaming a dozen of them then misses in the 8-way L1
 * sets and stalls on 4K aliasing (measured: the integration loop took 12% of
 * a flume step, 2% after). The old block is kept until sph_sim_free, so
 * that views taken before stay readable. */
static sph_status grow(sph_sim *s, size_t cap)
{
    void **arr[SPH_N_ARRAYS];
    size_t size[SPH_N_ARRAYS], off[SPH_N_ARRAYS], total = 0;
    const size_t page = 4096;
    char *block;
    int k, n;
    if (cap <= s->cap)
        return SPH_OK;
    if (cap > (size_t)INT32_MAX / 2)
        return sph_fail(s, SPH_ENOMEM, "%zu particles exceed the limit of %d", cap,
                        INT32_MAX / 2);
    n = particle_arrays(s, arr, size);
    for (k = 0; k < n; ++k) {
        off[k] = (total + page - 1) / page * page + 64 * (size_t)k;
        if (size[k] && cap > (((size_t)-1) / 2 - off[k]) / size[k])
            return sph_fail(s, SPH_ENOMEM, "%zu particles do not fit in memory", cap);
        total = off[k] + cap * size[k];
    }
    block = malloc(total);
    if (!block)
        return sph_fail(s, SPH_ENOMEM, "out of memory for %zu particles (%.3g GB)", cap,
                        1e-9 * (double)total);
    for (k = 0; k < n; ++k) {
        void *p = size[k] ? block + off[k] : NULL;
        if (p && *arr[k] && s->cap)
            memcpy(p, *arr[k], s->cap * size[k]);
        *arr[k] = p;
    }
    if (s->block) {
        /* views handed out before stay readable until sph_sim_free */
        void **r = realloc(s->retired, (s->nretired + 1) * sizeof *r);
        if (!r) {
            free(block);
            return sph_fail(s, SPH_ENOMEM, "out of memory for %zu particles", cap);
        }
        s->retired = r;
        s->retired[s->nretired++] = s->block;
    }
    s->block = block;
    s->cap = cap;
    return SPH_OK;
}

sph_status sph_sim_create(sph_sim **out, const sph_config *cfg)
{
    sph_sim *s;
    sph_status st;
    if (!out)
        return sph_fail(NULL, SPH_EINVAL, "sph_sim_create: out is NULL");
    *out = NULL;
    st = sph_config_check(cfg);
    if (st)
        return st;
    s = calloc(1, sizeof *s);
    if (!s)
        return sph_fail(NULL, SPH_ENOMEM, "out of memory for the simulation handle");
    s->cfg = *cfg;
    s->h = sph_config_h(cfg);
    s->c0 = sph_config_c0(cfg);
    s->b = sph_config_b(cfg);
    s->radius = 2.0 * s->h * (1.0 + cfg->skin);
    st = sph_neighbors_create(&s->nb, cfg->xmin, cfg->zmin, cfg->xmax, cfg->zmax,
                              s->radius);
    if (st) {
        sph_sim_free(s);
        return st;
    }
    st = grow(s, 64);
    if (st) {
        sph_sim_free(s);
        return st;
    }
    sph_sim_set_list_skin(s, cfg->skin);
    s->need_rebuild = 1;
    s->mach_at[0] = s->mach_at[1] = s->mach_at[2] = NAN;
    s->drho_at[0] = s->drho_at[1] = s->drho_at[2] = NAN;
    *out = s;
    return SPH_OK;
}

void sph_sim_free(sph_sim *s)
{
    if (!s)
        return;
    free(s->block);
    free(s->nbuf);
    while (s->nretired)
        free(s->retired[--s->nretired]);
    free(s->retired);
    while (s->ngroups)
        free(s->groups[--s->ngroups].member);
    free(s->groups);
    sph_solids_free(s);
    free(s->bodies);
    free(s->stage);
    sph_neighbors_free(s->nb);
    free(s);
}

const char *sph_sim_last_error(const sph_sim *s) { return s ? s->err : ""; }

void sph_sim_config(const sph_sim *s, sph_config *out)
{
    if (!s || !out)
        return;
    *out = s->cfg;
}

sph_status sph_sim_add_body(sph_sim *s, double xc, double zc, int32_t *id)
{
    if (!s)
        return sph_fail(NULL, SPH_EINVAL, "sph_sim_add_body: sim must not be NULL");
    sph_clear_error(s);
    if (!(isfinite(xc) && isfinite(zc)))
        return sph_fail(s, SPH_EINVAL, "body centre (%g, %g) must be finite", xc, zc);
    if (s->nbodies == s->body_cap) {
        size_t cap = s->body_cap ? 2 * s->body_cap : 4;
        sph_body *p = realloc(s->bodies, cap * sizeof *p);
        sph_stage_body *q;
        if (!p)
            return sph_fail(s, SPH_ENOMEM, "out of memory for %zu bodies", cap);
        s->bodies = p;
        q = realloc(s->stage, cap * sizeof *q);
        if (!q)
            return sph_fail(s, SPH_ENOMEM, "out of memory for %zu bodies", cap);
        s->stage = q;
        s->body_cap = cap;
    }
    memset(&s->bodies[s->nbodies], 0, sizeof s->bodies[0]);
    s->bodies[s->nbodies].xc0 = xc;
    s->bodies[s->nbodies].zc0 = zc;
    s->bodies[s->nbodies].motion.type = SPH_MOTION_VELOCITY;
    if (id)
        *id = (int32_t)s->nbodies;
    s->nbodies++;
    return SPH_OK;
}

size_t sph_sim_body_count(const sph_sim *s)
{
    if (!s)
        return 0;
    return s->nbodies;
}

static sph_status check_body(sph_sim *s, int32_t body)
{
    if (body < 0 || (size_t)body >= s->nbodies)
        return sph_fail(s, SPH_EINVAL, "body %d does not exist (%zu bodies)", (int)body,
                        s->nbodies);
    return SPH_OK;
}

sph_status sph_sim_set_body_velocity(sph_sim *s, int32_t body, double vx, double vz,
                                     double omega)
{
    if (!s)
        return sph_fail(NULL, SPH_EINVAL, "sph_sim_set_body_velocity: sim must not be NULL");
    sph_body *b;
    sph_clear_error(s);
    if (check_body(s, body))
        return SPH_EINVAL;
    if (!(isfinite(vx) && isfinite(vz) && isfinite(omega)))
        return sph_fail(s, SPH_EINVAL,
                        "body %d velocity (%g, %g, omega %g) must be finite", (int)body,
                        vx, vz, omega);
    b = &s->bodies[body];
    /* the walls' pressure needs the body acceleration: from the change of
     * velocity over the last step */
    if (b->motion.type == SPH_MOTION_VELOCITY && s->dt_last > 0.0) {
        b->ax = (vx - b->vx) / s->dt_last;
        b->az = (vz - b->vz) / s->dt_last;
        b->alpha = (omega - b->omega) / s->dt_last;
    } else {
        b->ax = b->az = b->alpha = 0.0;
    }
    b->motion.type = SPH_MOTION_VELOCITY;
    b->vx = vx;
    b->vz = vz;
    b->omega = omega;
    return SPH_OK;
}

sph_status sph_sim_set_body_motion(sph_sim *s, int32_t body, const sph_motion *m)
{
    if (!s)
        return sph_fail(NULL, SPH_EINVAL, "sph_sim_set_body_motion: sim must not be NULL");
    sph_body *b;
    double dx, dz, ang;
    sph_clear_error(s);
    if (check_body(s, body))
        return SPH_EINVAL;
    if (!m)
        return sph_fail(s, SPH_EINVAL, "body %d motion is NULL", (int)body);
    if (m->type != SPH_MOTION_PISTON && m->type != SPH_MOTION_FLAP &&
        m->type != SPH_MOTION_VELOCITY)
        return sph_fail(s, SPH_EINVAL, "body %d motion type %d is not an sph_motion_type",
                        (int)body, m->type);
    if (!(isfinite(m->amplitude) && isfinite(m->omega) && m->omega >= 0.0 &&
          isfinite(m->phase) && isfinite(m->ramp) && m->ramp >= 0.0))
        return sph_fail(s, SPH_EINVAL,
                        "body %d motion: amplitude %g, omega %g, phase %g, ramp %g must be "
                        "finite with omega >= 0 and ramp >= 0",
                        (int)body, m->amplitude, m->omega, m->phase, m->ramp);
    b = &s->bodies[body];
    b->motion = *m;
    /* the law must agree with where the body is now */
    sph_body_at(b, s->t, s->t, &dx, &dz, &ang, &b->vx, &b->vz, &b->omega);
    sph_body_acceleration(b, s->t, &b->ax, &b->az, &b->alpha);
    if (m->type != SPH_MOTION_VELOCITY &&
        (fabs(dx - b->dx) > 1e-9 * (1.0 + fabs(dx)) || fabs(ang - b->angle) > 1e-9))
        return sph_fail(s, SPH_EINVAL,
                        "body %d motion starts at displacement %g (angle %g) but the body "
                        "is at %g (angle %g)",
                        (int)body, dx, ang, b->dx, b->angle);
    return SPH_OK;
}

sph_status sph_sim_body_state(const sph_sim *s, int32_t body, sph_body_state *out)
{
    if (!s || !out)
        return sph_fail(NULL, SPH_EINVAL, "sph_sim_body_state: sim, out must not be NULL");
    const sph_body *b;
    if (body < 0 || (size_t)body >= s->nbodies)
        return sph_fail(NULL, SPH_EINVAL, "body %d does not exist (%zu bodies)", (int)body,
                        s->nbodies);
    b = &s->bodies[body];
    out->dx = b->dx;
    out->dz = b->dz;
    out->angle = b->angle;
    out->vx = b->vx;
    out->vz = b->vz;
    out->omega = b->omega;
    out->xc = b->xc0 + b->dx;
    out->zc = b->zc0 + b->dz;
    return SPH_OK;
}

static int inside(const sph_config *c, double x, double z)
{
    return x >= c->xmin && x <= c->xmax && z >= c->zmin && z <= c->zmax;
}

sph_status sph_sim_reserve(sph_sim *s, size_t n)
{
    if (!s)
        return sph_fail(NULL, SPH_EINVAL, "sph_sim_reserve: sim must not be NULL");
    sph_clear_error(s);
    return grow(s, n);
}

sph_status sph_sim_add_particles(sph_sim *s, size_t n, const double *x,
                                 const double *z, const double *u, const double *w,
                                 const double *rho, const double *mass,
                                 const int32_t *kind, const int32_t *body)
{
    if (!s)
        return sph_fail(NULL, SPH_EINVAL, "sph_sim_add_particles: sim must not be NULL");
    size_t i, base = s->n;
    const double dx2 = s->cfg.dx * s->cfg.dx;
    sph_status st;
    sph_clear_error(s);
    if (n == 0)
        return SPH_OK;
    if (!x || !z || !kind)
        return sph_fail(s, SPH_EINVAL, "add_particles: x, z and kind are required");
    for (i = 0; i < n; ++i) {
        const double r = rho ? rho[i] : s->cfg.rho0;
        const double m = mass ? mass[i] : r * dx2;
        const int32_t bid = body ? body[i] : -1;
        if (!(isfinite(x[i]) && isfinite(z[i]) && inside(&s->cfg, x[i], z[i])))
            return sph_fail(s, SPH_EINVAL,
                            "particle %zu at (%g, %g) is outside the domain [%g, %g] x "
                            "[%g, %g]",
                            i, x[i], z[i], s->cfg.xmin, s->cfg.xmax, s->cfg.zmin,
                            s->cfg.zmax);
        if ((u && !isfinite(u[i])) || (w && !isfinite(w[i])))
            return sph_fail(s, SPH_EINVAL, "particle %zu velocity (%g, %g) is not finite",
                            i, u ? u[i] : 0.0, w ? w[i] : 0.0);
        if (!(isfinite(r) && r > 0.0) || !(isfinite(m) && m > 0.0))
            return sph_fail(s, SPH_EINVAL,
                            "particle %zu density %g and mass %g must be finite and > 0", i,
                            r, m);
        if (kind[i] != SPH_FLUID && kind[i] != SPH_BOUNDARY && kind[i] != SPH_MOVING)
            return sph_fail(s, SPH_EINVAL,
                            "particle %zu kind %d must be SPH_FLUID (0), SPH_BOUNDARY (1) "
                            "or SPH_MOVING (2)",
                            i, (int)kind[i]);
        if (kind[i] == SPH_MOVING && (bid < 0 || (size_t)bid >= s->nbodies))
            return sph_fail(s, SPH_EINVAL,
                            "moving particle %zu has body %d but %zu bodies exist", i,
                            (int)bid, s->nbodies);
    }
    if (base + n > s->cap) {
        size_t cap = s->cap * 2 > base + n ? s->cap * 2 : base + n;
        st = grow(s, cap);
        if (st)
            return st;
    }
    for (i = 0; i < n; ++i) {
        const size_t k = base + i;
        s->x[k] = x[i];
        s->z[k] = z[i];
        s->u[k] = u ? u[i] : 0.0;
        s->w[k] = w ? w[i] : 0.0;
        s->rho[k] = rho ? rho[i] : s->cfg.rho0;
        s->mass[k] = mass ? mass[i] : s->rho[k] * dx2;
        s->p[k] = sph_tait_pressure(s->rho[k], s->cfg.rho0, s->b);
        s->kind[k] = kind[i];
        s->body[k] = kind[i] == SPH_MOVING ? body[i] : -1;
        s->id[k] = (int32_t)k;
        if (kind[i] == SPH_FLUID)
            s->n_fluid0++;
        if (s->cfg.sps)
            s->txx[k] = s->txz[k] = s->tzz[k] = 0.0;
    }
    s->n = base + n;
    s->need_rebuild = 1;
    s->verlet_ready = 0; /* the new particles have no last change: an Euler step next */
    return SPH_OK;
}

sph_status sph_sim_set_hydrostatic(sph_sim *s, double z_surface, int set_mass)
{
    if (!s)
        return sph_fail(NULL, SPH_EINVAL, "sph_sim_set_hydrostatic: sim must not be NULL");
    size_t i;
    const double dx2 = s->cfg.dx * s->cfg.dx;
    sph_clear_error(s);
    if (s->started)
        return sph_fail(s, SPH_ESTATE,
                        "hydrostatic initialisation after step %ld: only before the first "
                        "step",
                        s->step);
    if (!isfinite(z_surface))
        return sph_fail(s, SPH_EINVAL, "still-water level %g is not finite", z_surface);
    for (i = 0; i < s->n; ++i) {
        s->rho[i] = sph_eos_hydrostatic_density(s->z[i], z_surface, s->cfg.rho0,
                                                s->cfg.g, s->b);
        s->p[i] = sph_tait_pressure(s->rho[i], s->cfg.rho0, s->b);
        if (set_mass)
            s->mass[i] = s->rho[i] * dx2;
    }
    return SPH_OK;
}

void sph_sim_particles(sph_sim *s, sph_particles *v)
{
    if (!s || !v)
        return;
    v->n = s->n;
    v->n_active = s->n_active;
    v->x = s->x;
    v->z = s->z;
    v->u = s->u;
    v->w = s->w;
    v->rho = s->rho;
    v->p = s->p;
    v->mass = s->mass;
    v->kind = s->kind;
    v->body = s->body;
    v->id = s->id;
}

double sph_sim_time(const sph_sim *s)
{
    if (!s)
        return NAN;
    return s->t;
}
long sph_sim_step_count(const sph_sim *s)
{
    if (!s)
        return -1;
    return s->step;
}

void sph_sim_stats(const sph_sim *s, sph_stats *o)
{
    if (!s || !o)
        return;
    size_t i;
    memset(o, 0, sizeof *o);
    o->steps = s->step;
    o->time = s->t;
    o->last_dt = s->dt_last;
    o->n = s->n;
    for (i = 0; i < s->n; ++i) {
        switch (s->kind[i]) {
        case SPH_FLUID: o->n_fluid++; break;
        case SPH_BOUNDARY: o->n_boundary++; break;
        case SPH_MOVING: o->n_moving++; break;
        default: o->n_excluded++; break;
        }
    }
    o->excluded_domain = s->excluded_domain;
    o->excluded_nonfinite = s->excluded_nonfinite;
    o->wall_returns = s->wall_returns;
    o->max_mach = s->max_mach;
    o->max_density_error = s->max_drho;
    o->max_mach_t = s->mach_at[0];
    o->max_mach_x = s->mach_at[1];
    o->max_mach_z = s->mach_at[2];
    o->max_density_error_t = s->drho_at[0];
    o->max_density_error_x = s->drho_at[1];
    o->max_density_error_z = s->drho_at[2];
    o->dt_limit = s->dt_limit;
    o->rebuilds = s->rebuilds;
    o->list_skin = s->list_skin;
    o->mean_neighbors = s->mean_neighbors;
    o->list_entries = s->n_active ? (double)sph_neighbors_total(s->nb) / (double)s->n_active
                                  : 0.0;
    o->pairs_per_step = s->pairs_per_step;
    o->t_neighbors = s->t_neighbors;
    o->t_forces = s->t_forces;
    o->t_integrate = s->t_integrate;
    o->t_filter = s->t_filter;
    o->t_damping = s->t_damping;
}

const char *sph_sim_exclusion_report(const sph_sim *s)
{
    if (!s)
        return "";
    return s->excl;
}

void sph_set_num_threads(int n)
{
#ifdef _OPENMP
    if (n > 0)
        omp_set_num_threads(n);
#else
    (void)n;
#endif
}

int sph_get_max_threads(void)
{
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

/* Applies perm to one array, using scratch. */
static void permute_double(double *a, double *scratch, const int32_t *perm, size_t n)
{
    long k;
#ifdef _OPENMP
#pragma omp parallel for schedule(static)
#endif
    for (k = 0; k < (long)n; ++k)
        scratch[k] = a[perm[k]];
    memcpy(a, scratch, n * sizeof *a);
}

static void permute_int(int32_t *a, double *scratch, const int32_t *perm, size_t n)
{
    long k;
#ifdef _OPENMP
#pragma omp parallel for schedule(static)
#endif
    for (k = 0; k < (long)n; ++k)
        scratch[k] = (double)a[perm[k]];
    for (k = 0; k < (long)n; ++k)
        a[k] = (int32_t)scratch[k];
}

/* A rebuild (sort, permutation, lists) costs about REBUILD_COST steps on
 * lists with no skin: 0.7, from the 20k-particle flume, where rebuilding
 * every step took 800 ns per particle-step, against about 466 without
 * rebuilds (511 at skin 0.02, scaled by list length 39.4 / 43.2). */
#define REBUILD_COST 0.7

void sph_sim_set_list_skin(sph_sim *s, double skin)
{
    s->list_skin = skin < s->cfg.skin ? skin : s->cfg.skin;
    sph_neighbors_set_radius(s->nb, 2.0 * s->h * (1.0 + s->list_skin));
}

/* The skin that minimises the cost per step: lists of skin k hold (1 + k)^2
 * times the pairs of bare lists and, with particles moving d h per step,
 * last k / d steps, so (1 + k)^2 + REBUILD_COST d / k is least near
 * k = sqrt(REBUILD_COST d / 2). Slow flows (waves) get thin lists rebuilt
 * now and then; fast ones (a dam break) the configured skin. It depends on
 * the state only, so runs stay reproducible. */
static double best_skin(const sph_sim *s)
{
    return sqrt(0.5 * REBUILD_COST * s->disp_step / s->h);
}

/* One buffer per thread for a decoded list, its stride a whole number of
 * cache lines so that threads do not share one. */
static sph_status list_buffers(sph_sim *s)
{
    const size_t line = 64 / sizeof(int32_t);
    const size_t entries = sph_neighbors_max_count(s->nb) + SPH_LIST_SPARE;
    const size_t stride = (entries + line - 1) / line * line;
    const int threads = sph_get_max_threads();
    const size_t need = stride * (size_t)threads;
    if (need > s->nbuf_cap) {
        void *p = NULL;
        /* aligned to a line too; the contents need not survive */
        if (posix_memalign(&p, 64, need * sizeof *s->nbuf))
            return sph_fail(s, SPH_ENOMEM, "out of memory for %d list buffers of %zu entries",
                            threads, stride);
        free(s->nbuf);
        s->nbuf = p;
        s->nbuf_cap = need;
    }
    s->nbuf_stride = stride;
    s->nbuf_threads = threads;
    return SPH_OK;
}

sph_status sph_sim_build_lists(sph_sim *s, const double *x, const double *z)
{
    const sph_status st = sph_neighbors_build(s->nb, s->n_active, x, z, s->kind,
                                              SPH_NEIGHBORS_SOLID_FLUID);
    return st ? sph_fail(s, st, "%s", sph_last_error()) : list_buffers(s);
}

sph_status sph_sim_rebuild(sph_sim *s)
{
    void **arr[SPH_N_ARRAYS];
    size_t size[SPH_N_ARRAYS];
    const double t0 = sph_wtime();
    size_t i, n_inside;
    int identity = 1;
    sph_status status;
    status = sph_neighbors_sort(s->nb, s->n, s->x, s->z, s->kind, s->perm, &n_inside);
    if (status)
        return sph_fail(s, status, "%s", sph_last_error());
    for (i = 0; i < s->n && identity; ++i)
        identity = s->perm[i] == (int32_t)i;
    if (!identity) {
        /* dudt is dead until the next force pass: use it as scratch */
        int k;
        particle_arrays(s, arr, size);
        for (k = 0; k < SPH_N_STATE; ++k)
            if (*arr[k])
                permute_double(*(double **)arr[k], s->dudt, s->perm, s->n);
        permute_int(s->kind, s->dudt, s->perm, s->n);
        permute_int(s->body, s->dudt, s->perm, s->n);
        permute_int(s->id, s->dudt, s->perm, s->n);
    }
    /* anything sorted outside the grid is excluded from now on */
    for (i = n_inside; i < s->n; ++i)
        if (s->kind[i] != SPH_EXCLUDED) {
            s->kind[i] = SPH_EXCLUDED;
            s->excluded_domain++;
        }
    s->n_active = n_inside;
    sph_sim_set_list_skin(s, best_skin(s));
    status = sph_sim_build_lists(s, s->x, s->z);
    if (status)
        return status;
    memcpy(s->xref, s->x, s->n_active * sizeof *s->x);
    memcpy(s->zref, s->z, s->n_active * sizeof *s->z);
    s->need_rebuild = 0;
    s->rebuilds++;
    s->t_neighbors += sph_wtime() - t0;
    return SPH_OK;
}

sph_status sph_sim_sort(sph_sim *s)
{
    if (!s)
        return sph_fail(NULL, SPH_EINVAL, "sph_sim_sort: sim must not be NULL");
    sph_clear_error(s);
    if (s->n == 0)
        return sph_fail(s, SPH_ESTATE, "the simulation has no particles");
    return sph_sim_rebuild(s);
}

sph_status sph_sim_refresh_moved(sph_sim *s, double moved2)
{
    /* the coming step moves particles by about disp_step more; the limit
     * is half the skin 2h * skin */
    if (!s->need_rebuild && sqrt(moved2) + s->disp_step > s->h * s->list_skin)
        s->need_rebuild = 1;
    return s->need_rebuild ? sph_sim_rebuild(s) : SPH_OK;
}

sph_status sph_sim_refresh(sph_sim *s)
{
    double dmax = 0.0;
    long i;
    if (!s->need_rebuild) {
#ifdef _OPENMP
#pragma omp parallel for schedule(static) reduction(max : dmax)
#endif
        for (i = 0; i < (long)s->n_active; ++i) {
            const double ddx = s->x[i] - s->xref[i], ddz = s->z[i] - s->zref[i];
            const double d2 = ddx * ddx + ddz * ddz;
            dmax = d2 > dmax ? d2 : dmax;
        }
    }
    return sph_sim_refresh_moved(s, dmax);
}
