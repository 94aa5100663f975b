/* Force evaluation: instantiates the pair loop of forces_pass.inc for each
 * feature combination (forces_instances.inc) and picks one per pass;
 * equation of state, extrapolated walls and the time-step limit. */
#include <math.h>
#include <stdlib.h>

#include "internal.h"
#include "neighbors_lists.h"

typedef void (*pass_fn)(sph_sim *, double *, double *, double *);

/* pass_CLSXD: cubic, laminar, SPS, XSPH, density diffusion (0 or 1 each) */
#define PASS_FN_(v, c, l, s, x, d) pass##v##_##c##l##s##x##d
#define PASS_FN(v, c, l, s, x, d) PASS_FN_(v, c, l, s, x, d)
#define PASS_NAME PASS_FN(PASS_AVX2, PASS_CUBIC, PASS_LAMINAR, PASS_SPS, PASS_XSPH, PASS_DDT)
/* Indexed by 16 cubic + 8 laminar + 4 sps + 2 xsph + ddt. */
#define PASS_ROW(v, c, l, s)                                                             \
    PASS_FN(v, c, l, s, 0, 0), PASS_FN(v, c, l, s, 0, 1), PASS_FN(v, c, l, s, 1, 0),     \
        PASS_FN(v, c, l, s, 1, 1)
#define PASS_TABLE(v)                                                                    \
    {PASS_ROW(v, 0, 0, 0), PASS_ROW(v, 0, 0, 1), PASS_ROW(v, 0, 1, 0), PASS_ROW(v, 0, 1, 1), \
     PASS_ROW(v, 1, 0, 0), PASS_ROW(v, 1, 0, 1), PASS_ROW(v, 1, 1, 0), PASS_ROW(v, 1, 1, 1)}

#define PASS_AVX2 0
#include "forces_instances.inc"
#undef PASS_AVX2
static const pass_fn passes[32] = PASS_TABLE(0);

/* The AVX2 loop is compiled for AVX2 and FMA whatever the target of the
 * build, and chosen at run time when the CPU has them, so that a portable
 * build is as fast as a native one. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SPH_HAVE_AVX2 1
#pragma GCC push_options
#pragma GCC target("avx2,fma")
#include <immintrin.h>

/* Sum and maximum of the eight lanes, always in the same order. */
static inline float sph_hsum8(__m256 v)
{
    __m128 s = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
    s = _mm_add_ps(s, _mm_movehl_ps(s, s));
    s = _mm_add_ss(s, _mm_shuffle_ps(s, s, 1));
    return _mm_cvtss_f32(s);
}

static inline float sph_hmax8(__m256 v)
{
    __m128 s = _mm_max_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
    s = _mm_max_ps(s, _mm_movehl_ps(s, s));
    s = _mm_max_ss(s, _mm_shuffle_ps(s, s, 1));
    return _mm_cvtss_f32(s);
}

/* sph_neighbors_get for the AVX2 pass, which takes each neighbour j as its
 * row offset SPH_PK j (a float index into pk; twice it is the byte offset
 * of its row in pq), so that one zero-extending load of the entry addresses
 * both rows without index arithmetic. One-byte lists are decoded eight
 * entries per instruction group and inlined into the pass (the call and its
 * set-up cost as much as the decoding). The reads past a row's end stay
 * inside the list array's spare bytes, the writes inside the buffer's spare
 * entries. */
#if SPH_PK != 8 || SPH_PQ != 4
#error "the AVX2 pass addresses SPH_PK = 8 and SPH_PQ = 4 float rows"
#endif
static inline size_t sph_lists_get_avx2(const sph_neighbors *nb, size_t i,
                                        int32_t *restrict out)
{
    const uint8_t *c, *e;
    size_t cnt = 0;
    int r;
    if (nb->width != 1) {
        size_t k;
        cnt = sph_neighbors_get(nb, i, out);
        for (k = 0; k < cnt; ++k)
            out[k] = (int32_t)((uint32_t)out[k] * SPH_PK);
        return cnt;
    }
    c = nb->code + nb->offsets[i];
    e = c + 3;
    for (r = 0; r < 3; ++r) {
        const size_t first = nb->cell_start[sph_lists_row_cell(nb, i, r)];
        const __m256i b = _mm256_set1_epi32((int32_t)first);
        const size_t m = c[r];
        size_t k;
        for (k = 0; k < m; k += 8) {
            const __m128i e8 = _mm_loadl_epi64((const __m128i *)(const void *)(e + k));
            const __m256i v = _mm256_add_epi32(_mm256_cvtepu8_epi32(e8), b);
            _mm256_storeu_si256((__m256i *)(void *)(out + cnt + k), _mm256_slli_epi32(v, 3));
        }
        e += m;
        cnt += m;
    }
    return cnt;
}

#define PASS_AVX2 1
#include "forces_instances.inc"
#undef PASS_AVX2
static const pass_fn passes_avx2[32] = PASS_TABLE(1);
#pragma GCC pop_options
#else
#define SPH_HAVE_AVX2 0
#endif

/* SPH_SCALAR=1 in the environment forces the portable loop (the tests
 * compare the two), and so do more particles than the AVX2 loop's 32-bit
 * row offsets address. */
static const pass_fn *pass_table(const sph_sim *s)
{
#if SPH_HAVE_AVX2
    const char *scalar = getenv("SPH_SCALAR");
    if (!(scalar && *scalar == '1') && s->n_active <= UINT32_MAX / SPH_PK &&
        __builtin_cpu_supports("avx2") &&
        __builtin_cpu_supports("fma"))
        return passes_avx2;
#endif
    return passes;
}

void sph_sim_update_pressure(sph_sim *s)
{
    const double rho0 = s->cfg.rho0, b = s->b;
    long i;
#ifdef _OPENMP
#pragma omp parallel for schedule(static)
#endif
    for (i = 0; i < (long)s->n_active; ++i) {
        const double r = s->rho[i];
        const double p = sph_tait_pressure(r, rho0, b);
        s->p[i] = p;
    }
}

/* The density of the equation of state at pressure p by Newton's method on
 * y^7 = 1 + p / B from a nearby density (a wall particle's last one): two or
 * three steps where pow cost a tenth of the walls' time. */
static double density_near(double p, double guess, double rho0, double b)
{
    const double s = 1.0 + p / b;
    double y = guess / rho0;
    int it;
    if (s > 0.0 && y > 0.5 && y < 2.0)
        for (it = 0; it < 8; ++it) {
            const double y3 = y * y * y, y6 = y3 * y3;
            const double dy = (y6 * y - s) / (7.0 * y6);
            y -= dy;
            if (fabs(dy) < 1e-14 * y)
                return rho0 * y;
        }
    return sph_eos_density(p, rho0, b);
}

/* Extrapolated walls (Adami et al. 2012): each boundary particle takes the
 * kernel average of the fluid pressure around it plus the hydrostatic and
 * wall-acceleration term, p_w = [sum p_f W + (g - a_w) . sum rho_f r_wf W] /
 * sum W, and the density that the equation of state gives for it. */
static void extrapolate_walls(sph_sim *s)
{
    const long n = (long)s->n_active;
    const double inv_h = 1.0 / s->h, g = s->cfg.g, rho0 = s->cfg.rho0, b_eos = s->b;
    const int kernel = s->cfg.kernel, floor_p = s->cfg.boundary_rho_floor;
    long a;
#ifdef _OPENMP
#pragma omp parallel num_threads(sph_list_team(s))
#endif
    {
    int32_t *nbr = sph_list_buffer(s);
#ifdef _OPENMP
#pragma omp for schedule(dynamic, 256)
#endif
    for (a = 0; a < n; ++a) {
        size_t cnt, k;
        double sw = 0.0, spw = 0.0, srx = 0.0, srz = 0.0, gx = 0.0, gz = -g, p, r;
        float *pk = s->pk + SPH_PK * a;
        if (s->kind[a] == SPH_FLUID)
            continue;
        cnt = sph_neighbors_get(s->nb, (size_t)a, nbr); /* fluid only */
        for (k = 0; k < cnt; ++k) {
            const int32_t f = nbr[k];
            const double dx = s->x[a] - s->x[f], dz = s->z[a] - s->z[f];
            /* the normalisation cancels in the ratio below */
            const double w = sph_kernel_shape(kernel, sqrt(dx * dx + dz * dz) * inv_h);
            sw += w;
            spw += s->p[f] * w;
            srx += s->rho[f] * dx * w;
            srz += s->rho[f] * dz * w;
        }
        if (s->kind[a] == SPH_MOVING) {
            const sph_body *bd = &s->bodies[s->body[a]];
            const double rx = s->x[a] - (bd->xc0 + bd->dx), rz = s->z[a] - (bd->zc0 + bd->dz);
            gx -= bd->ax - bd->alpha * rz - bd->omega * bd->omega * rx;
            gz -= bd->az + bd->alpha * rx - bd->omega * bd->omega * rz;
        }
        p = sw > 0.0 ? (spw + gx * srx + gz * srz) / sw : 0.0;
        if (floor_p && p < 0.0)
            p = 0.0;
        if (p < -0.9 * b_eos)
            p = -0.9 * b_eos; /* the equation of state has no density below -B */
        r = density_near(p, s->rho[a], rho0, b_eos);
        s->rho[a] = r;
        s->p[a] = p;
        pk[4] = (float)r;
        pk[6] = (float)(p / (r * r));
        pk[7] = (float)(s->mass[a] / r);
    }
    }
}

/* The pressures of the equation of state and, in the same sweep, the
 * single-precision neighbour data of the pair loop (extrapolated walls
 * overwrite their particles' pressure and density afterwards). Positions are
 * taken relative to the domain centre, which halves their largest magnitude
 * and so their rounding. */
static void pressure_and_pack(sph_sim *s)
{
    const double xc = 0.5 * (s->cfg.xmin + s->cfg.xmax), zc = 0.5 * (s->cfg.zmin + s->cfg.zmax);
    const double rho0 = s->cfg.rho0, b = s->b;
    const int sps = s->cfg.sps, ddt = s->cfg.delta > 0.0;
    float *restrict pk = s->pk, *restrict pq = s->pq;
    long i;
#ifdef _OPENMP
#pragma omp parallel for schedule(static)
#endif
    for (i = 0; i < (long)s->n_active; ++i) {
        float *p = pk + SPH_PK * i;
        const double r = s->rho[i], pr = sph_tait_pressure(r, rho0, b);
        s->p[i] = pr;
        p[0] = (float)(s->x[i] - xc);
        p[1] = (float)(s->z[i] - zc);
        p[2] = (float)s->u[i];
        p[3] = (float)s->w[i];
        p[4] = (float)r;
        p[5] = (float)s->mass[i];
        p[6] = (float)(pr / (r * r));
        p[7] = (float)(s->mass[i] / r);
        if (sps || ddt) {
            float *q = pq + SPH_PQ * i;
            q[0] = sps ? (float)s->txx[i] : 0.0f;
            q[1] = sps ? (float)s->txz[i] : 0.0f;
            q[2] = sps ? (float)s->tzz[i] : 0.0f;
            q[3] = s->kind[i] == SPH_FLUID ? 1.0f : 0.0f;
        }
    }
}

size_t sph_forces_pass(sph_sim *s)
{
    const sph_config *c = &s->cfg;
    const int idx = 16 * (c->kernel == SPH_KERNEL_CUBIC) +
                    8 * (c->viscosity == SPH_VISC_LAMINAR) + 4 * (c->sps != 0) +
                    2 * (c->xsph != 0) + (c->delta > 0.0);
    double pairs = 0.0, ntrue = 0.0, nf = 0.0;
    pressure_and_pack(s);
    if (c->boundary == SPH_BOUNDARY_EXTRAPOLATED)
        extrapolate_walls(s);
    pass_table(s)[idx](s, &pairs, &ntrue, &nf);
    s->pairs_per_step = pairs;
    s->mean_neighbors = nf > 0.0 ? ntrue / nf : 0.0;
    return (size_t)nf;
}

double sph_forces_dt_limit(const sph_sim *s)
{
    /* min over particles of h / (c0 + vsig) and (h^2 / |F|^2)^(1/4) is each
     * term at the largest vsig and |F|^2 (both decrease with them, and so
     * do their rounded values): two max reductions, no roots per particle */
    const double h = s->h, c0 = s->c0;
    double vmax = 0.0, f2max = 0.0, lim;
    long i;
#ifdef _OPENMP
#pragma omp parallel for schedule(static) reduction(max : vmax, f2max)
#endif
    for (i = 0; i < (long)s->n_active; ++i) {
        const double f2 = s->dudt[i] * s->dudt[i] + s->dwdt[i] * s->dwdt[i];
        const int fluid = s->kind[i] == SPH_FLUID;
        vmax = fluid && s->vsig[i] > vmax ? s->vsig[i] : vmax;
        f2max = fluid && f2 > f2max ? f2 : f2max;
    }
    lim = h / (c0 + vmax);
    if (f2max > 0.0 && sqrt(sqrt(h * h / f2max)) < lim)
        lim = sqrt(sqrt(h * h / f2max));
    return lim;
}

sph_status sph_forces_compute(sph_sim *s)
{
    if (!s)
        return sph_fail(NULL, SPH_EINVAL, "sph_forces_compute: sim must not be NULL");
    sph_status st;
    sph_clear_error(s);
    if (s->n == 0)
        return sph_fail(s, SPH_ESTATE, "the simulation has no particles");
    st = sph_sim_refresh(s);
    if (st)
        return st;
    sph_forces_pass(s);
    return SPH_OK;
}

void sph_forces_rates(const sph_sim *s, sph_rates *out)
{
    if (!s || !out)
        return;
    out->n = s->n_active;
    out->dudt = s->dudt;
    out->dwdt = s->dwdt;
    out->drhodt = s->drhodt;
}
