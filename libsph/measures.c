/* Overtopping sections, loads on structures and wall pressures (measures.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

sph_status sph_measure_add_section(sph_sim *s, double x, double zmin, double zmax,
                                   double volume0, int32_t *handle)
{
    sph_section *sec;
    if (!s)
        return sph_fail(NULL, SPH_EINVAL, "sph_measure_add_section: sim must not be NULL");
    sph_clear_error(s);
    if (!(isfinite(x) && x > s->cfg.xmin && x < s->cfg.xmax))
        return sph_fail(s, SPH_EINVAL, "section x = %g is outside the domain (%g, %g)", x,
                        s->cfg.xmin, s->cfg.xmax);
    if (!(isfinite(zmin) && isfinite(zmax) && zmax > zmin))
        return sph_fail(s, SPH_EINVAL, "section z range [%g, %g] must be finite with "
                        "zmax > zmin", zmin, zmax);
    if (!isfinite(volume0))
        return sph_fail(s, SPH_EINVAL, "section initial volume %g is not finite", volume0);
    if (s->nsections == SPH_MAX_SECTIONS)
        return sph_fail(s, SPH_EINVAL, "at most %d sections", SPH_MAX_SECTIONS);
    sec = &s->sections[s->nsections];
    sec->x = x;
    sec->zmin = zmin;
    sec->zmax = zmax;
    sec->volume = volume0;
    if (handle)
        *handle = (int32_t)s->nsections;
    s->nsections++;
    return SPH_OK;
}

sph_status sph_measure_section(const sph_sim *s, int32_t handle, double *volume)
{
    if (!s || !volume)
        return sph_fail(NULL, SPH_EINVAL, "sph_measure_section: sim, volume must not be NULL");
    if (handle < 0 || (size_t)handle >= s->nsections)
        return sph_fail(NULL, SPH_EINVAL, "section %d does not exist (%zu sections)",
                        (int)handle, s->nsections);
    *volume = s->sections[handle].volume;
    return SPH_OK;
}

void sph_measure_sections_step(sph_sim *s)
{
    size_t k;
    for (k = 0; k < s->nsections; ++k) {
        sph_section *sec = &s->sections[k];
        const double xs = sec->x, z0 = sec->zmin, z1 = sec->zmax;
        double dv = 0.0;
        long i;
        /* summed in particle order by one thread: the same at any thread count */
        for (i = 0; i < (long)s->n_active; ++i) {
            const double xa = s->x0[i], xb = s->x[i];
            double sign;
            if (s->kind[i] != SPH_FLUID)
                continue;
            if (xa < xs && xb >= xs)
                sign = 1.0;
            else if (xa >= xs && xb < xs)
                sign = -1.0;
            else
                continue;
            {
                /* the height where the particle crossed */
                const double f = (xs - xa) / (xb - xa);
                const double zc = s->z0[i] + f * (s->z[i] - s->z0[i]);
                if (zc >= z0 && zc <= z1)
                    dv += sign * s->mass[i] / s->rho[i];
            }
        }
        sec->volume += dv;
    }
}

sph_status sph_measure_add_group(sph_sim *s, size_t n, const int32_t *ids, int32_t *handle)
{
    sph_group *g;
    uint8_t *member;
    size_t k, i;
    if (!s || (n && !ids))
        return sph_fail(NULL, SPH_EINVAL, "sph_measure_add_group: sim, ids must not be NULL");
    sph_clear_error(s);
    if (n == 0)
        return sph_fail(s, SPH_EINVAL, "a group needs at least one particle");
    member = calloc(s->n ? s->n : 1, 1);
    if (!member)
        return sph_fail(s, SPH_ENOMEM, "out of memory for a group of %zu particles", n);
    for (k = 0; k < n; ++k) {
        if (ids[k] < 0 || (size_t)ids[k] >= s->n) {
            free(member);
            return sph_fail(s, SPH_EINVAL, "group particle id %d does not exist (%zu "
                            "particles)", (int)ids[k], s->n);
        }
        member[ids[k]] = 1;
    }
    for (i = 0; i < s->n; ++i)
        if (member[s->id[i]] && (s->kind[i] == SPH_FLUID || s->kind[i] == SPH_EXCLUDED)) {
            const int id = (int)s->id[i];
            free(member);
            return sph_fail(s, SPH_EINVAL, "group particle id %d is not a wall particle", id);
        }
    g = realloc(s->groups, (s->ngroups + 1) * sizeof *g);
    if (!g) {
        free(member);
        return sph_fail(s, SPH_ENOMEM, "out of memory for %zu groups", s->ngroups + 1);
    }
    s->groups = g;
    s->groups[s->ngroups].member = member;
    s->groups[s->ngroups].n_ids = s->n;
    if (handle)
        *handle = (int32_t)s->ngroups;
    s->ngroups++;
    return SPH_OK;
}

sph_status sph_measure_force(sph_sim *s, int32_t handle, double xm, double zm, double *fx,
                             double *fz, double *moment)
{
    const uint8_t *member;
    double sx = 0.0, sz = 0.0, sm = 0.0;
    int32_t *nbr;
    long b;
    if (!s || !fx || !fz || !moment)
        return sph_fail(NULL, SPH_EINVAL,
                        "sph_measure_force: sim, fx, fz, moment must not be NULL");
    if (handle < 0 || (size_t)handle >= s->ngroups)
        return sph_fail(NULL, SPH_EINVAL, "group %d does not exist (%zu groups)",
                        (int)handle, s->ngroups);
    if (!(isfinite(xm) && isfinite(zm)))
        return sph_fail(NULL, SPH_EINVAL, "moment point (%g, %g) is not finite", xm, zm);
    if (s->need_rebuild && s->n && sph_sim_rebuild(s))
        return sph_fail(NULL, SPH_ESTATE, "%s", sph_last_error());
    member = s->groups[handle].member;
    nbr = sph_list_buffer(s); /* serial: the first thread's */
    for (b = 0; b < (long)s->n_active; ++b) {
        size_t cnt, k;
        double bx = 0.0, bz = 0.0;
        if (s->kind[b] == SPH_FLUID || (size_t)s->id[b] >= s->groups[handle].n_ids ||
            !member[s->id[b]])
            continue;
        cnt = sph_neighbors_get(s->nb, (size_t)b, nbr); /* fluid only */
        for (k = 0; k < cnt; ++k) {
            const int32_t a = nbr[k];
            const double dx = s->x[a] - s->x[b], dz = s->z[a] - s->z[b];
            const double f = sph_kernel_f(s->cfg.kernel, sqrt(dx * dx + dz * dz), s->h);
            /* Eq. 8's pair term, with the sign of its reaction on b */
            const double pa = s->p[a] / (s->rho[a] * s->rho[a]);
            const double pb = s->p[b] / (s->rho[b] * s->rho[b]);
            const double c = s->mass[a] * s->mass[b] * (pa + pb) * f;
            bx += c * dx;
            bz += c * dz;
        }
        sx += bx;
        sz += bz;
        sm += (s->x[b] - xm) * bz - (s->z[b] - zm) * bx;
    }
    *fx = sx;
    *fz = sz;
    *moment = sm;
    return SPH_OK;
}

sph_status sph_measure_wall_pressure(sph_sim *s, double x, double z, double *p)
{
    sph_moments m;
    if (!s || !p)
        return sph_fail(NULL, SPH_EINVAL, "sph_measure_wall_pressure: sim, p must not be NULL");
    if (!(isfinite(x) && isfinite(z)))
        return sph_fail(NULL, SPH_EINVAL, "pressure sensor (%g, %g) is not finite", x, z);
    if (s->need_rebuild && s->n && sph_sim_rebuild(s))
        return sph_fail(NULL, SPH_ESTATE, "%s", sph_last_error());
    m = sph_gauge_gather(s, x, z, 1);
    if (m.vw < 0.05)
        return sph_fail(NULL, SPH_ENOFLUID,
                        "pressure sensor at (%g, %g): fluid fraction %.3g (dry)", x, z, m.vw);
    *p = m.p / m.vw + s->cfg.rho0 * s->cfg.g * (m.z / m.vw - z);
    return SPH_OK;
}
