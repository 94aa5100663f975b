/* The pair loop, written once and instantiated by forces.c for every
 * combination of enabled features, so that a disabled feature costs nothing
 * inside the loop. Parameters (0/1 unless stated):
 *   PASS_NAME     name of the generated function
 *   PASS_CUBIC    cubic spline instead of Wendland quintic
 *   PASS_LAMINAR  laminar viscosity (Eq. 9) instead of artificial viscosity
 *   PASS_SPS      SPS stresses (Eq. 10-11), lagged by one force evaluation
 *   PASS_XSPH     XSPH velocity correction
 *   PASS_DDT      density diffusion between fluid particles (delta-SPH of
 *                 Molteni & Colagrossi 2009 with the hydrostatic correction
 *                 of Fourtakas et al. 2019)
 *   PASS_AVX2     the fluid neighbour loop in AVX2 (forces_avx2.inc)
 * The pair terms are in single precision from the packed copies s->pk and
 * s->pq (forces.c), the results stored in double. Each particle gathers over
 * its own list in list order, so the sums do not depend on the thread count.
 * Entries beyond 2h (the list skin) contribute exactly zero through the
 * clamped kernel factor instead of a branch. */

static void PASS_NAME(sph_sim *s, double *pairs_out, double *true_out, double *fluid_out)
{
    const long n = (long)s->n_active;
    const float h = (float)s->h, inv_h = (float)(1.0 / s->h);
    const float eta2 = 0.01f * h * h;
    const double g = s->cfg.g;
    const float *restrict pk = s->pk;
    const int32_t *restrict kind = s->kind;
    double *restrict dudt = s->dudt, *restrict dwdt = s->dwdt;
    double *restrict drhodt = s->drhodt, *restrict vsig = s->vsig;
#if PASS_CUBIC
    const float fk = (float)(10.0 / (7.0 * SPH_PI * s->h * s->h * s->h * s->h)); /* F prefactor */
    const float wk = (float)(10.0 / (7.0 * SPH_PI * s->h * s->h));               /* W prefactor */
#else
    const float fk = (float)(-35.0 / (4.0 * SPH_PI * s->h * s->h * s->h * s->h));
    const float wk = (float)(7.0 / (4.0 * SPH_PI * s->h * s->h));
#endif
#if PASS_LAMINAR
    const float visc = (float)(4.0 * s->cfg.nu);
#else
    const float visc = (float)(2.0 * s->cfg.alpha * s->c0 * s->h); /* alpha c0 mu / rho_ab */
#endif
#if PASS_SPS || PASS_DDT
    const float *restrict pq = s->pq;
#endif
#if PASS_SPS
    /* the pair loop reads the stresses from pq, so the new ones (for the
     * next pass) overwrite the old in place */
    double *restrict ntxx = s->txx, *restrict ntxz = s->txz, *restrict ntzz = s->tzz;
    const double smag = (s->cfg.cs * s->cfg.dx) * (s->cfg.cs * s->cfg.dx);
    const double blin = s->cfg.ci * s->cfg.dx * s->cfg.dx;
    const double *restrict rho = s->rho;
#endif
#if PASS_XSPH
    double *restrict ux = s->ux, *restrict wx = s->wx;
    const double eps = s->cfg.xsph_eps;
#endif
#if PASS_DDT
    const float ddt = (float)(2.0 * s->cfg.delta * s->h * s->c0);
    /* hydrostatic density gradient rho0 g / c0^2, removed from the diffusion */
    const float ddt_hyd = (float)(s->cfg.rho0 * g / (s->c0 * s->c0));
#endif
    const int dynamic = s->cfg.boundary == SPH_BOUNDARY_DYNAMIC;
    double pairs = 0.0, ntrue = 0.0, nfluid = 0.0;
    long a;
    (void)wk;
#if PASS_AVX2
#define PASS_PKROW(k) (pk + (uint32_t)nbr[k]) /* the AVX2 lists hold row offsets */
#else
#define PASS_PKROW(k) (pk + SPH_PK * nbr[k])
#endif

#ifdef _OPENMP
#pragma omp parallel num_threads(sph_list_team(s)) reduction(+ : pairs, ntrue, nfluid)
#endif
    {
    int32_t *restrict nbr = sph_list_buffer(s);
#ifdef _OPENMP
#pragma omp for schedule(dynamic, 256)
#endif
    for (a = 0; a < n; ++a) {
        size_t k;
#if PASS_AVX2
        const size_t cnt = sph_lists_get_avx2(s->nb, (size_t)a, nbr);
#else
        const size_t cnt = sph_neighbors_get(s->nb, (size_t)a, nbr);
#endif
        const float *pa_ = pk + SPH_PK * a;
        const float xa = pa_[0], za = pa_[1], ua = pa_[2], wa = pa_[3], ra = pa_[4];
        float drho = 0.0f;
        pairs += (double)cnt;
        if (kind[a] != SPH_FLUID) {
            /* dynamic boundary particle: continuity only; its list holds
             * fluid particles only (extrapolated walls have their density
             * already) */
            for (k = 0; k < (dynamic ? cnt : 0); ++k) {
                const float *pb = PASS_PKROW(k);
                const float dx = xa - pb[0], dz = za - pb[1];
                const float q = sqrtf(dx * dx + dz * dz) * inv_h;
#if PASS_CUBIC
                const float t2 = 2.0f - q > 0.0f ? 2.0f - q : 0.0f;
                const float f = q < 1.0f ? fk * (-3.0f + 2.25f * q) : -0.75f * fk * t2 * t2 / q;
#else
                const float t0 = 1.0f - 0.5f * q;
                const float t = t0 > 0.0f ? t0 : 0.0f;
                const float f = fk * t * t * t;
#endif
                drho += pb[5] * f * ((ua - pb[2]) * dx + (wa - pb[3]) * dz); /* Eq. 6 */
            }
            drhodt[a] = drho;
            dudt[a] = 0.0;
            dwdt[a] = 0.0;
            vsig[a] = 0.0;
#if PASS_SPS
            ntxx[a] = ntxz[a] = ntzz[a] = 0.0;
#endif
#if PASS_XSPH
            ux[a] = wx[a] = 0.0;
#endif
            continue;
        }
        {
            const float pa = pa_[6];
            float ax = 0.0f, az = 0.0f, vs = 0.0f, nt = 0.0f;
#if PASS_SPS
            const float sxa = pq[SPH_PQ * a], sxza = pq[SPH_PQ * a + 1], sza = pq[SPH_PQ * a + 2];
            float gxx = 0.0f, gxz = 0.0f, gzx = 0.0f, gzz = 0.0f;
#endif
#if PASS_XSPH
            float cx = 0.0f, cz = 0.0f;
#endif
#if PASS_DDT
            float diff = 0.0f;
#endif
#if PASS_AVX2
#include "forces_avx2.inc"
#else
            for (k = 0; k < cnt; ++k) {
                const float *pb = PASS_PKROW(k);
                const float dx = xa - pb[0], dz = za - pb[1];
                const float r2 = dx * dx + dz * dz;
                const float q = sqrtf(r2) * inv_h;
#if PASS_CUBIC
                const float t2 = 2.0f - q > 0.0f ? 2.0f - q : 0.0f;
                const float f = q < 1.0f ? fk * (-3.0f + 2.25f * q)
                                         : (q < 2.0f ? -0.75f * fk * t2 * t2 / q : 0.0f);
                const float on = q < 2.0f ? 1.0f : 0.0f;
#else
                const float t0 = 1.0f - 0.5f * q;
                const float t = t0 > 0.0f ? t0 : 0.0f;
                const float f = fk * t * t * t;
                const float on = t0 > 0.0f ? 1.0f : 0.0f;
#endif
                const float fx = f * dx, fz = f * dz;
                const float mb = pb[5], rb = pb[4];
                const float dux = ua - pb[2], duz = wa - pb[3];
                const float udr = dux * dx + duz * dz;
                const float rs = ra + rb;
                const float inv = 1.0f / (rs * (r2 + eta2));
                const float pt = mb * (pa + pb[6]);
                /* |h u.r / (r^2 + eta^2)| for the time-step limit */
                const float mu = h * udr * rs * inv;
                const float amu = (mu < 0.0f ? -mu : mu) * on;
                ax -= pt * fx; /* Eq. 8 */
                az -= pt * fz;
                drho += mb * (dux * fx + duz * fz); /* Eq. 6 */
#if PASS_LAMINAR
                {
                    /* Eq. 9: m_b 4 nu (r . grad W) / ((rho_a + rho_b) r^2) u_ab */
                    const float lam = visc * mb * f * r2 * inv;
                    ax += lam * dux;
                    az += lam * duz;
                }
#else
                {
                    /* Pi_ab = -alpha c0 mu_ab / rho_ab for approaching pairs */
                    const float pi = udr < 0.0f ? -visc * udr * inv : 0.0f;
                    ax -= mb * pi * fx;
                    az -= mb * pi * fz;
                }
#endif
                vs = amu > vs ? amu : vs;
                nt += on;
#if PASS_DDT
                {
                    /* 2 V_b psi_ab r.gradW / (r^2 + eta^2), psi without the
                     * hydrostatic part, fluid-fluid pairs only */
                    const float *qb = pq + SPH_PQ * nbr[k];
                    const float psi = (ra - rb) + ddt_hyd * dz;
                    diff += qb[3] * pb[7] * psi * f * r2 * rs * inv;
                }
#endif
#if PASS_SPS
                {
                    /* Eq. 11: (tau_a / rho_a^2 + tau_b / rho_b^2) . grad W */
                    const float *qb = pq + SPH_PQ * nbr[k];
                    const float vb = pb[7];
                    ax += mb * ((sxa + qb[0]) * fx + (sxza + qb[1]) * fz);
                    az += mb * ((sxza + qb[1]) * fx + (sza + qb[2]) * fz);
                    gxx -= vb * dux * fx;
                    gxz -= vb * dux * fz;
                    gzx -= vb * duz * fx;
                    gzz -= vb * duz * fz;
                }
#endif
#if PASS_XSPH
                {
#if PASS_CUBIC
                    const float wab = q < 1.0f ? wk * (1.0f - 1.5f * q * q + 0.75f * q * q * q)
                                               : 0.25f * wk * t2 * t2 * t2;
#else
                    const float wab = wk * t * t * t * t * (2.0f * q + 1.0f);
#endif
                    /* eps sum_b m_b / rho_ab (u_b - u_a) W_ab, rho_ab = rs / 2 */
                    const float c = 2.0f * mb * wab * (r2 + eta2) * inv;
                    cx -= c * dux;
                    cz -= c * duz;
                }
#endif
            }
#endif
            dudt[a] = ax;
            dwdt[a] = az - g;
#if PASS_DDT
            drho += ddt * diff;
#endif
            drhodt[a] = drho;
            vsig[a] = vs;
            ntrue += nt;
            nfluid += 1.0;
#if PASS_SPS
            /* the strain rate, turned into the stress after the loop */
            ntxx[a] = gxx;
            ntxz[a] = 0.5 * ((double)gxz + gzx);
            ntzz[a] = gzz;
#endif
#if PASS_XSPH
            ux[a] = eps * cx;
            wx[a] = eps * cz;
#endif
        }
    }
#if PASS_SPS
    /* Eq. 10 with S from the SPH velocity gradient, stored as tau / rho^2
     * for the next pass; a loop of its own (in the same team, after the
     * pair loop's barrier), which vectorises the square roots and divisions
     * that stalled the pair loop */
#ifdef _OPENMP
#pragma omp for schedule(static)
#endif
    for (a = 0; a < n; ++a) {
        const double sxx = ntxx[a], sxz = ntxz[a], szz = ntzz[a];
        const double s2 = 2.0 * (sxx * sxx + szz * szz + 2.0 * sxz * sxz);
        const double nut = smag * sqrt(s2);
        const double iso = (2.0 / 3.0) * (nut * (sxx + szz) + blin * s2);
        const double ir = 1.0 / rho[a];
        ntxx[a] = (2.0 * nut * sxx - iso) * ir;
        ntxz[a] = (2.0 * nut * sxz) * ir;
        ntzz[a] = (2.0 * nut * szz - iso) * ir;
    }
#endif
    }
    *pairs_out = pairs;
    *true_out = ntrue;
    *fluid_out = nfluid;
}
#undef PASS_PKROW
