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
 * Each particle gathers over its own list in list order, so the sums do not
 * depend on the thread count. Entries beyond 2h (the list skin) contribute
 * exactly zero through the clamped kernel factor instead of a branch. */

#if PASS_SPS
#define PASS_SIMD_SPS , gxx, gxz, gzx, gzz
#else
#define PASS_SIMD_SPS
#endif
#if PASS_XSPH
#define PASS_SIMD_XSPH , cx, cz
#else
#define PASS_SIMD_XSPH
#endif
#if PASS_DDT
#define PASS_SIMD_DDT , diff
#else
#define PASS_SIMD_DDT
#endif

static void PASS_NAME(sph_sim *s, double *pairs_out, double *true_out)
{
    const long n = (long)s->n_active;
    const double h = s->h, inv_h = 1.0 / s->h;
    const double eta2 = 0.01 * h * h;
    const double g = s->cfg.g;
    const double *restrict x = s->x, *restrict z = s->z;
    const double *restrict u = s->u, *restrict w = s->w;
    const double *restrict rho = s->rho, *restrict mass = s->mass;
    const double *restrict pr2 = s->pr2;
    const int32_t *restrict kind = s->kind;
    double *restrict dudt = s->dudt, *restrict dwdt = s->dwdt;
    double *restrict drhodt = s->drhodt, *restrict vsig = s->vsig;
#if PASS_CUBIC
    const double fk = 10.0 / (7.0 * SPH_PI * h * h * h * h); /* F prefactor */
    const double wk = 10.0 / (7.0 * SPH_PI * h * h);         /* W prefactor */
#else
    const double fk = -35.0 / (4.0 * SPH_PI * h * h * h * h);
    const double wk = 7.0 / (4.0 * SPH_PI * h * h);
#endif
#if PASS_LAMINAR
    const double visc = 4.0 * s->cfg.nu;
#else
    const double visc = 2.0 * s->cfg.alpha * s->c0 * h; /* alpha c0 mu / rho_ab */
#endif
#if PASS_SPS
    const double *restrict vol = s->vol;
    const double *restrict txx = s->txx, *restrict txz = s->txz, *restrict tzz = s->tzz;
    double *restrict ntxx = s->ntxx, *restrict ntxz = s->ntxz, *restrict ntzz = s->ntzz;
    const double smag = (s->cfg.cs * s->cfg.dx) * (s->cfg.cs * s->cfg.dx);
    const double blin = s->cfg.ci * s->cfg.dx * s->cfg.dx;
#endif
#if PASS_XSPH
    double *restrict ux = s->ux, *restrict wx = s->wx;
    const double eps = s->cfg.xsph_eps;
#endif
#if PASS_DDT
    const double *restrict dvol = s->vol;
    const double *restrict isfluid = s->isfluid;
    const double ddt = 2.0 * s->cfg.delta * h * s->c0;
    /* hydrostatic density gradient rho0 g / c0^2, removed from the diffusion */
    const double ddt_hyd = s->cfg.rho0 * g / (s->c0 * s->c0);
#endif
    const int dynamic = s->cfg.boundary == SPH_BOUNDARY_DYNAMIC;
    double pairs = 0.0, ntrue = 0.0;
    long a;
    (void)wk;

#ifdef _OPENMP
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : pairs, ntrue)
#endif
    for (a = 0; a < n; ++a) {
        size_t cnt, k;
        const int32_t *restrict nbr = sph_neighbors_list(s->nb, (size_t)a, &cnt);
        const double xa = x[a], za = z[a], ua = u[a], wa = w[a], ra = rho[a];
        double drho = 0.0;
        pairs += (double)cnt;
        if (kind[a] != SPH_FLUID) {
            /* dynamic boundary particle: continuity only; its list holds
             * fluid particles only (extrapolated walls have their density
             * already) */
            for (k = 0; k < (dynamic ? cnt : 0); ++k) {
                const int32_t b = nbr[k];
                const double dx = xa - x[b], dz = za - z[b];
                const double q = sqrt(dx * dx + dz * dz) * inv_h;
#if PASS_CUBIC
                const double t2 = 2.0 - q > 0.0 ? 2.0 - q : 0.0;
                const double f = q < 1.0 ? fk * (-3.0 + 2.25 * q) : -0.75 * fk * t2 * t2 / q;
#else
                const double t0 = 1.0 - 0.5 * q;
                const double t = t0 > 0.0 ? t0 : 0.0;
                const double f = fk * t * t * t;
#endif
                drho += mass[b] * f * ((ua - u[b]) * dx + (wa - w[b]) * dz);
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
            const double pa = pr2[a];
            double ax = 0.0, az = 0.0, vs = 0.0, nt = 0.0;
#if PASS_SPS
            const double sxa = txx[a], sxza = txz[a], sza = tzz[a];
            double gxx = 0.0, gxz = 0.0, gzx = 0.0, gzz = 0.0;
#endif
#if PASS_XSPH
            double cx = 0.0, cz = 0.0;
#endif
#if PASS_DDT
            double diff = 0.0;
#endif
#if defined(_OPENMP) && defined(__AVX2__)
/* vectorised 4 wide from AVX2 on (GCC emulates the gathers on AMD Zen:
 * 1.8x faster than scalar there); on plain SSE2 the 2-wide loop with
 * emulated gathers is slower than the scalar one. Needs -fno-trapping-math
 * (Makefile) to if-convert the kernel's branches. */
#pragma omp simd reduction(+ : ax, az, drho, nt PASS_SIMD_SPS PASS_SIMD_XSPH PASS_SIMD_DDT) reduction(max : vs)
#endif
            for (k = 0; k < cnt; ++k) {
                const int32_t b = nbr[k];
                const double dx = xa - x[b], dz = za - z[b];
                const double r2 = dx * dx + dz * dz;
                const double q = sqrt(r2) * inv_h;
#if PASS_CUBIC
                const double t2 = 2.0 - q > 0.0 ? 2.0 - q : 0.0;
                const double f = q < 1.0 ? fk * (-3.0 + 2.25 * q)
                                         : (q < 2.0 ? -0.75 * fk * t2 * t2 / q : 0.0);
                const double on = q < 2.0 ? 1.0 : 0.0;
#else
                const double t0 = 1.0 - 0.5 * q;
                const double t = t0 > 0.0 ? t0 : 0.0;
                const double f = fk * t * t * t;
                const double on = t0 > 0.0 ? 1.0 : 0.0;
#endif
                const double fx = f * dx, fz = f * dz;
                const double mb = mass[b], rb = rho[b];
                const double dux = ua - u[b], duz = wa - w[b];
                const double udr = dux * dx + duz * dz;
                const double rs = ra + rb;
                const double inv = 1.0 / (rs * (r2 + eta2));
                const double pt = mb * (pa + pr2[b]);
                /* |h u.r / (r^2 + eta^2)| for the time-step limit */
                const double mu = h * udr * rs * inv;
                const double amu = (mu < 0.0 ? -mu : mu) * on;
                ax -= pt * fx;
                az -= pt * fz;
                drho += mb * (dux * fx + duz * fz);
#if PASS_LAMINAR
                {
                    /* Eq. 9: m_b 4 nu (r . grad W) / ((rho_a + rho_b) r^2) u_ab */
                    const double lam = visc * mb * f * r2 * inv;
                    ax += lam * dux;
                    az += lam * duz;
                }
#else
                {
                    /* Pi_ab = -alpha c0 mu_ab / rho_ab for approaching pairs */
                    const double pi = udr < 0.0 ? -visc * udr * inv : 0.0;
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
                    const double psi = (ra - rb) + ddt_hyd * dz;
                    diff += isfluid[b] * dvol[b] * psi * f * r2 * rs * inv;
                }
#endif
#if PASS_SPS
                {
                    const double vb = vol[b];
                    ax += mb * ((sxa + txx[b]) * fx + (sxza + txz[b]) * fz);
                    az += mb * ((sxza + txz[b]) * fx + (sza + tzz[b]) * fz);
                    gxx -= vb * dux * fx;
                    gxz -= vb * dux * fz;
                    gzx -= vb * duz * fx;
                    gzz -= vb * duz * fz;
                }
#endif
#if PASS_XSPH
                {
#if PASS_CUBIC
                    const double wab = q < 1.0 ? wk * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
                                               : 0.25 * wk * t2 * t2 * t2;
#else
                    const double wab = wk * t * t * t * t * (2.0 * q + 1.0);
#endif
                    /* eps sum_b m_b / rho_ab (u_b - u_a) W_ab, rho_ab = rs / 2 */
                    const double c = 2.0 * mb * wab * (r2 + eta2) * inv;
                    cx -= c * dux;
                    cz -= c * duz;
                }
#endif
            }
            dudt[a] = ax;
            dwdt[a] = az - g;
#if PASS_DDT
            drho += ddt * diff;
#endif
            drhodt[a] = drho;
            vsig[a] = vs;
            ntrue += nt;
#if PASS_SPS
            {
                /* Eq. 10 with S from the SPH velocity gradient; stored as
                 * tau / rho^2 for the next pass */
                const double sxx = gxx, szz = gzz, sxz = 0.5 * (gxz + gzx);
                const double s2 = 2.0 * (sxx * sxx + szz * szz + 2.0 * sxz * sxz);
                const double nut = smag * sqrt(s2);
                const double iso = (2.0 / 3.0) * (nut * (sxx + szz) + blin * s2);
                const double ir = 1.0 / ra;
                ntxx[a] = (2.0 * nut * sxx - iso) * ir;
                ntxz[a] = (2.0 * nut * sxz) * ir;
                ntzz[a] = (2.0 * nut * szz - iso) * ir;
            }
#endif
#if PASS_XSPH
            ux[a] = eps * cx;
            wx[a] = eps * cz;
#endif
        }
    }
    *pairs_out = pairs;
    *true_out = ntrue;
}
#undef PASS_SIMD_SPS
#undef PASS_SIMD_XSPH
#undef PASS_SIMD_DDT
