/* Density filters: MLS (paper Eq. 13-18) with Shepard fallback, and
 * Shepard. New densities go to a scratch array first so that every particle
 * filters the same old field. Particles near the free surface keep theirs
 * (FILTER_SUPPORT_MIN). */
#include <math.h>
#include <string.h>

#include "internal.h"

/* An MLS moment matrix whose determinant, in coordinates scaled by h and
 * relative to its zeroth moment cubed, is below this is treated as singular.
 * A full interior support gives about 0.03, particles on a line 0 (free
 * surface particles, about 0.01, no longer get here: FILTER_SUPPORT_MIN). */
#define MLS_DET_MIN 1e-4

/* A particle whose kernel support is less full than this (the Shepard sum
 * sum_b V_b W_ab: 1 inside the fluid, 0.69 and 0.93 in the top two rows of a
 * flat surface at h = 1.98 dx) keeps its density, unless a wall particle is
 * in its support. Filtering the surface rows back to the hydrostatic value
 * re-pressurises them, and the truncated kernel turns that pressure into a
 * lift: still water crept up 2.3 mm in 20 s (dx 0.02 m) with MLS on every
 * row and 11.5 mm with Shepard. Only lowering them (to keep an impact's
 * spikes filtered) biases the surface density low under waves: the level
 * fell 8.7 mm in 50 periods. Against a wall the spikes must go: unfiltered,
 * the seawall's overtopping jet drove 164 of 3580 particles through the
 * walls (docs/numerics.md section 9). */
#define FILTER_SUPPORT_MIN 0.95

void sph_filter_run(sph_sim *s, int type, size_t *n_fallback)
{
    const long n = (long)s->n_active;
    const double h = s->h, inv_h = 1.0 / h, inv_h2 = inv_h * inv_h;
    const int kernel = s->cfg.kernel;
    const double w0 = sph_kernel_w(kernel, 0.0, h);
    double *out = s->vsig; /* recomputed by the next force pass */
    long a, fallback = 0;

#ifdef _OPENMP
#pragma omp parallel num_threads(sph_list_team(s)) reduction(+ : fallback)
#endif
    {
    int32_t *nbr = sph_list_buffer(s);
#ifdef _OPENMP
#pragma omp for schedule(dynamic, 256)
#endif
    for (a = 0; a < n; ++a) {
        size_t cnt, k;
        /* moments, in coordinates scaled by 1/h */
        double a00, a01, a02, a11, a12, a22, m0, m1, m2;
        int wall = 0;
        if (s->kind[a] != SPH_FLUID)
            continue;
        cnt = sph_neighbors_get(s->nb, (size_t)a, nbr);
        a00 = s->mass[a] / s->rho[a] * w0;
        m0 = s->mass[a] * w0;
        a01 = a02 = a11 = a12 = a22 = m1 = m2 = 0.0;
        for (k = 0; k < cnt; ++k) {
            const int32_t b = nbr[k];
            const double dx = (s->x[a] - s->x[b]) * inv_h, dz = (s->z[a] - s->z[b]) * inv_h;
            const double wab = sph_kernel_shape(kernel, sqrt(dx * dx + dz * dz)) * inv_h2;
            const double vw = s->mass[b] / s->rho[b] * wab, mw = s->mass[b] * wab;
            a00 += vw;
            a01 += vw * dx;
            a02 += vw * dz;
            a11 += vw * dx * dx;
            a12 += vw * dx * dz;
            a22 += vw * dz * dz;
            m0 += mw;
            m1 += mw * dx;
            m2 += mw * dz;
            wall |= s->kind[b] != SPH_FLUID && wab > 0.0;
        }
        if (a00 < FILTER_SUPPORT_MIN && !wall) {
            out[a] = s->rho[a];
            continue;
        }
        if (type == SPH_FILTER_MLS) {
            /* beta = A^-1 (1, 0, 0): the cofactors of A's first row / det */
            const double c0 = a11 * a22 - a12 * a12;
            const double c1 = -(a01 * a22 - a02 * a12);
            const double c2 = a01 * a12 - a02 * a11;
            const double det = a00 * c0 + a01 * c1 + a02 * c2;
            if (det > MLS_DET_MIN * a00 * a00 * a00) {
                out[a] = (c0 * m0 + c1 * m1 + c2 * m2) / det;
                continue;
            }
            ++fallback;
        }
        out[a] = m0 / a00;
    }
    }
    for (a = 0; a < n; ++a)
        if (s->kind[a] == SPH_FLUID)
            s->rho[a] = out[a];
    if (n_fallback)
        *n_fallback = (size_t)fallback;
}

sph_status sph_filter_apply(sph_sim *s, int type, size_t *n_fallback)
{
    if (!s)
        return sph_fail(NULL, SPH_EINVAL, "sph_filter_apply: sim must not be NULL");
    sph_status st;
    sph_clear_error(s);
    if (type != SPH_FILTER_NONE && type != SPH_FILTER_SHEPARD && type != SPH_FILTER_MLS)
        return sph_fail(s, SPH_EINVAL,
                        "filter type %d is not an sph_filter_type (0 none, 1 Shepard, 2 MLS)",
                        type);
    if (n_fallback)
        *n_fallback = 0;
    if (type == SPH_FILTER_NONE || s->n == 0)
        return SPH_OK;
    st = sph_sim_refresh(s);
    if (st)
        return st;
    sph_sim_update_pressure(s);
    sph_filter_run(s, type, n_fallback);
    sph_sim_update_pressure(s);
    return SPH_OK;
}
