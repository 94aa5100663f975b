/* Free-surface gauges and point probes computed from the fluid particles
 * through the cell list of the last step. */
#include <math.h>

#include "internal.h"

sph_moments sph_gauge_gather(const sph_sim *s, double x, double z, int want_fields)
{
    const double h = s->h, r2max = 4.0 * h * h;
    const int kernel = s->cfg.kernel;
    sph_moments m = {0.0, 0.0, 0.0, 0.0, 0.0};
    long cx, cz, dz;
    sph_neighbors_cell_of(s->nb, x, z, &cx, &cz);
    for (dz = -1; dz <= 1; ++dz) {
        size_t j, b, e;
        sph_neighbors_row_range(s->nb, cz + dz, cx - 1, cx + 1, &b, &e);
        for (j = b; j < e && j < s->n_active; ++j) {
            const double ddx = x - s->x[j], ddz = z - s->z[j];
            const double r2 = ddx * ddx + ddz * ddz;
            double vw;
            if (s->kind[j] != SPH_FLUID || r2 >= r2max)
                continue;
            vw = s->mass[j] / s->rho[j] * sph_kernel_w(kernel, sqrt(r2), h);
            m.vw += vw;
            if (want_fields) {
                m.p += vw * s->p[j];
                m.u += vw * s->u[j];
                m.w += vw * s->w[j];
                m.z += vw * s->z[j];
            }
        }
    }
    return m;
}

/* Builds the cell list if particles were added since the last one. */
static sph_status ready(sph_sim *s)
{
    return s->need_rebuild && s->n ? sph_sim_rebuild(s) : SPH_OK;
}

double sph_gauge_fluid_fraction(sph_sim *s, double x, double z)
{
    if (!s)
        return NAN;
    if (ready(s))
        return NAN;
    return sph_gauge_gather(s, x, z, 0).vw;
}

/* Highest fluid particle within 2h of the vertical line at x. */
static int column_top(const sph_sim *s, double x, double *ztop)
{
    const double h2 = 2.0 * s->h;
    long cx, cz, ncx, ncz, row;
    int found = 0;
    sph_neighbors_cell_of(s->nb, x, s->cfg.zmin, &cx, &cz);
    sph_neighbors_grid_size(s->nb, &ncx, &ncz);
    for (row = ncz - 1; row >= 0 && !found; --row) {
        size_t j, b, e;
        sph_neighbors_row_range(s->nb, row, cx - 1, cx + 1, &b, &e);
        for (j = b; j < e && j < s->n_active; ++j) {
            if (s->kind[j] != SPH_FLUID || fabs(s->x[j] - x) >= h2)
                continue;
            if (!found || s->z[j] > *ztop)
                *ztop = s->z[j];
            found = 1;
        }
        /* particles drift up to a skin from their cell: look one row lower
         * before concluding */
        if (found && row > 0) {
            sph_neighbors_row_range(s->nb, row - 1, cx - 1, cx + 1, &b, &e);
            for (j = b; j < e && j < s->n_active; ++j)
                if (s->kind[j] == SPH_FLUID && fabs(s->x[j] - x) < h2 && s->z[j] > *ztop)
                    *ztop = s->z[j];
        }
    }
    return found;
}

sph_status sph_gauge_eta(sph_sim *s, double x, double threshold, double *z_surface)
{
    if (!s || !z_surface)
        return sph_fail(NULL, SPH_EINVAL, "sph_gauge_eta: sim, z_surface must not be NULL");
    const double h = s->h, step = 0.25 * h;
    double ztop = 0.0, zhi, zlo, flo;
    int k;
    if (!(isfinite(x) && x >= s->cfg.xmin && x <= s->cfg.xmax))
        return sph_fail(NULL, SPH_EINVAL, "gauge x = %g is outside the domain [%g, %g]", x,
                        s->cfg.xmin, s->cfg.xmax);
    if (!(threshold > 0.0 && threshold < 1.0))
        return sph_fail(NULL, SPH_EINVAL, "gauge threshold %g must be in (0, 1)", threshold);
    if (ready(s))
        return sph_fail(NULL, SPH_ESTATE, "%s", sph_last_error());
    if (!column_top(s, x, &ztop))
        return sph_fail(NULL, SPH_ENOFLUID, "gauge at x = %g: no fluid within 2h = %g m", x,
                        2.0 * h);
    /* march down from above the highest particle until the fraction
     * reaches the threshold, then bisect the last interval */
    zhi = ztop + 2.0 * h;
    zlo = zhi;
    flo = 0.0;
    while (zlo > s->cfg.zmin) {
        zlo = zhi - step;
        flo = sph_gauge_gather(s, x, zlo, 0).vw;
        if (flo >= threshold)
            break;
        zhi = zlo;
    }
    if (flo < threshold)
        return sph_fail(NULL, SPH_ENOFLUID,
                        "gauge at x = %g: the fluid fraction never reaches %g (thin film)",
                        x, threshold);
    for (k = 0; k < 40 && zhi - zlo > 1e-6 * h; ++k) {
        const double zm = 0.5 * (zlo + zhi);
        if (sph_gauge_gather(s, x, zm, 0).vw >= threshold)
            zlo = zm;
        else
            zhi = zm;
    }
    *z_surface = 0.5 * (zlo + zhi);
    return SPH_OK;
}

sph_status sph_gauge_probe(sph_sim *s, double x, double z, double *p, double *u,
                           double *w)
{
    if (!s)
        return sph_fail(NULL, SPH_EINVAL, "sph_gauge_probe: sim must not be NULL");
    sph_moments m;
    if (!(isfinite(x) && isfinite(z)))
        return sph_fail(NULL, SPH_EINVAL, "probe position (%g, %g) is not finite", x, z);
    if (ready(s))
        return sph_fail(NULL, SPH_ESTATE, "%s", sph_last_error());
    m = sph_gauge_gather(s, x, z, 1);
    if (m.vw < 0.1)
        return sph_fail(NULL, SPH_ENOFLUID,
                        "probe at (%g, %g): fluid fraction %.3g is below 0.1 (dry point)", x,
                        z, m.vw);
    if (p)
        *p = m.p / m.vw;
    if (u)
        *u = m.u / m.vw;
    if (w)
        *w = m.w / m.vw;
    return SPH_OK;
}
