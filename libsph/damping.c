/* Damping zones (paper Eq. 27), applied as a rate so that the absorption
 * does not depend on the time step (see damping.h). */
#include <math.h>

#include "internal.h"

double sph_damping_factor(const sph_damping_zone *zn, double x, double dt)
{
    if (!zn)
        return NAN;
    const double len = fabs(zn->x_end - zn->x_start);
    const double s = zn->x_end >= zn->x_start ? x - zn->x_start : zn->x_start - x;
    double f;
    if (s < 0.0)
        return 1.0;
    if (s >= len)
        return 0.0;
    f = exp(-zn->alpha * (len - s));          /* paper Eq. 27 */
    return zn->tau > 0.0 ? pow(1.0 - f, dt / zn->tau) : 1.0 - f;
}

sph_status sph_damping_add(sph_sim *s, const sph_damping_zone *zn)
{
    if (!s || !zn)
        return sph_fail(NULL, SPH_EINVAL, "sph_damping_add: sim, zone must not be NULL");
    sph_clear_error(s);
    if (!zn)
        return sph_fail(s, SPH_EINVAL, "damping zone is NULL");
    if (s->nzones >= SPH_MAX_ZONES)
        return sph_fail(s, SPH_EINVAL, "at most %d damping zones", SPH_MAX_ZONES);
    if (!(isfinite(zn->x_start) && isfinite(zn->x_end) && zn->x_end != zn->x_start))
        return sph_fail(s, SPH_EINVAL,
                        "damping zone from x = %g to %g must be finite with non-zero length",
                        zn->x_start, zn->x_end);
    if (!(isfinite(zn->alpha) && zn->alpha >= 0.0))
        return sph_fail(s, SPH_EINVAL, "damping zone alpha %g must be >= 0", zn->alpha);
    if (!(isfinite(zn->tau) && zn->tau >= 0.0))
        return sph_fail(s, SPH_EINVAL,
                        "damping zone tau %g must be >= 0 s (0: once per step)", zn->tau);
    s->zones[s->nzones++] = *zn;
    return SPH_OK;
}

size_t sph_damping_count(const sph_sim *s)
{
    if (!s)
        return 0;
    return s->nzones;
}

sph_status sph_damping_get(const sph_sim *s, size_t i, sph_damping_zone *out)
{
    if (!s || !out)
        return sph_fail(NULL, SPH_EINVAL, "sph_damping_get: sim, out must not be NULL");
    if (i >= s->nzones)
        return sph_fail(NULL, SPH_EINVAL, "damping zone %zu does not exist (%zu zones)", i,
                        s->nzones);
    *out = s->zones[i];
    return SPH_OK;
}

void sph_damping_run(sph_sim *s, double dt)
{
    /* Verlet's last change of u, w is damped too: the step after next
     * starts from u - (that change), which must be damped like u */
    const int verlet = s->cfg.integrator == SPH_INTEGRATOR_VERLET;
    size_t k;
    for (k = 0; k < s->nzones; ++k) {
        const sph_damping_zone *zn = &s->zones[k];
        /* the zone acts from x_start onwards, fully beyond x_end */
        const double dir = zn->x_end > zn->x_start ? 1.0 : -1.0;
        long i;
        /* the particles are sorted by cell, so those in the zone are
         * together: small chunks dealt in turn share them among threads */
#ifdef _OPENMP
#pragma omp parallel for schedule(static, 128)
#endif
        for (i = 0; i < (long)s->n_active; ++i) {
            double f;
            if (s->kind[i] != SPH_FLUID || dir * (s->x[i] - zn->x_start) < 0.0)
                continue;
            f = sph_damping_factor(zn, s->x[i], dt);
            s->u[i] *= f;
            s->w[i] *= f;
            if (verlet) {
                s->u0[i] *= f;
                s->w0[i] *= f;
            }
        }
    }
}
