/* Linear wavemaker theory (paper Eq. 20-26): dispersion roots by GSL's
 * Brent solver, transfer functions in forms that stay finite for large kh. */
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_zeta.h>

#include "internal.h"

#define ROOT_EPSREL 1e-15
#define ROOT_MAXITER 200
#define SUM_MODES 2000

static int valid(double v) { return isfinite(v) && v > 0.0; }

static sph_status check_args(double omega, double depth, double g)
{
    if (!valid(omega))
        return sph_fail(NULL, SPH_EINVAL, "omega %g must be a finite value > 0 rad/s", omega);
    if (!valid(depth))
        return sph_fail(NULL, SPH_EINVAL, "depth %g must be a finite value > 0 m", depth);
    if (!valid(g))
        return sph_fail(NULL, SPH_EINVAL, "g %g must be a finite value > 0 m/s^2", g);
    return SPH_OK;
}

/* Brent's method on [lo, hi]; f(lo) and f(hi) must differ in sign. GSL's
 * abort-on-error handler is switched off for the call. */
static sph_status brent(double (*fn)(double, void *), void *par, double lo, double hi,
                        double *root, const char *what)
{
    gsl_function f;
    gsl_root_fsolver *solver;
    gsl_error_handler_t *old;
    int status = GSL_CONTINUE, iter = 0;
    f.function = fn;
    f.params = par;
    old = gsl_set_error_handler_off();
    solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!solver) {
        gsl_set_error_handler(old);
        return sph_fail(NULL, SPH_ENOMEM, "%s: out of memory for the root solver", what);
    }
    if (gsl_root_fsolver_set(solver, &f, lo, hi) != GSL_SUCCESS) {
        gsl_root_fsolver_free(solver);
        gsl_set_error_handler(old);
        return sph_fail(NULL, SPH_ENOCONV, "%s: no root bracketed in [%g, %g]", what, lo, hi);
    }
    while (status == GSL_CONTINUE && iter++ < ROOT_MAXITER) {
        if (gsl_root_fsolver_iterate(solver) != GSL_SUCCESS)
            break;
        status = gsl_root_test_interval(gsl_root_fsolver_x_lower(solver),
                                        gsl_root_fsolver_x_upper(solver), 0.0, ROOT_EPSREL);
    }
    *root = gsl_root_fsolver_root(solver);
    gsl_root_fsolver_free(solver);
    gsl_set_error_handler(old);
    if (status != GSL_SUCCESS)
        return sph_fail(NULL, SPH_ENOCONV, "%s: Brent solver did not converge in %d iterations",
                        what, ROOT_MAXITER);
    return SPH_OK;
}

/* x tanh x = nu, x = kh, nu = omega^2 h / g */
static double dispersion(double x, void *p) { return x * tanh(x) - *(double *)p; }

sph_status sph_wave_number(double omega, double depth, double g, double *k)
{
    if (!k)
        return sph_fail(NULL, SPH_EINVAL, "sph_wave_number: k must not be NULL");
    double nu, lo, hi, x;
    sph_status st = check_args(omega, depth, g);
    if (st)
        return st;
    nu = omega * omega * depth / g;
    /* x^2 / (1 + x) <= x tanh x <= min(x, x^2) brackets the root */
    lo = nu > 1.0 ? nu : sqrt(nu);
    hi = 0.5 * (nu + sqrt(nu * nu + 4.0 * nu));
    st = brent(dispersion, &nu, lo, hi, &x, "wave number");
    if (st)
        return st;
    *k = x / depth;
    return SPH_OK;
}

/* Mode n: k_n h = n pi - e with (n pi - e) tan e = nu, e in (0, pi/2).
 * Solving for e keeps full relative accuracy of the small e of high modes. */
typedef struct mode_par {
    double npi, nu;
} mode_par;

static double mode_eq(double e, void *p)
{
    const mode_par *m = p;
    return (m->npi - e) * sin(e) - m->nu * cos(e);
}

static sph_status mode_offset(double omega, double depth, double g, int n, double *e)
{
    mode_par m;
    sph_status st = check_args(omega, depth, g);
    if (st)
        return st;
    if (n < 1)
        return sph_fail(NULL, SPH_EINVAL, "evanescent mode %d must be >= 1", n);
    m.npi = n * SPH_PI;
    m.nu = omega * omega * depth / g;
    return brent(mode_eq, &m, 0.0, 0.5 * SPH_PI, e, "evanescent wave number");
}

sph_status sph_wave_evanescent_number(double omega, double depth, double g, int n,
                                      double *kn)
{
    if (!kn)
        return sph_fail(NULL, SPH_EINVAL, "sph_wave_evanescent_number: kn must not be NULL");
    double e;
    sph_status st = mode_offset(omega, depth, g, n, &e);
    if (st)
        return st;
    *kn = (n * SPH_PI - e) / depth;
    return SPH_OK;
}

sph_status sph_wave_piston_transfer(double kh, double *c0)
{
    if (!c0)
        return sph_fail(NULL, SPH_EINVAL, "sph_wave_piston_transfer: c0 must not be NULL");
    if (!valid(kh))
        return sph_fail(NULL, SPH_EINVAL, "kh %g must be a finite value > 0", kh);
    /* 2 (cosh 2x - 1) / (sinh 2x + 2x) = 2 tanh x / (1 + x / (sinh x cosh x)) */
    *c0 = 2.0 * tanh(kh) / (1.0 + kh / (sinh(kh) * cosh(kh)));
    return SPH_OK;
}

sph_status sph_wave_flap_transfer(double kh, double *c)
{
    if (!c)
        return sph_fail(NULL, SPH_EINVAL, "sph_wave_flap_transfer: c must not be NULL");
    double one_minus_sech;
    if (!valid(kh))
        return sph_fail(NULL, SPH_EINVAL, "kh %g must be a finite value > 0", kh);
    /* C = 2 (tanh x - (1 - 1/cosh x) / x) / (1 + x / (sinh x cosh x)) */
    if (kh < 1.0) {
        const double s = sinh(0.5 * kh);
        one_minus_sech = 2.0 * s * s / cosh(kh);
    } else {
        one_minus_sech = 1.0 - 1.0 / cosh(kh);
    }
    *c = 2.0 * (tanh(kh) - one_minus_sech / kh) / (1.0 + kh / (sinh(kh) * cosh(kh)));
    return SPH_OK;
}

sph_status sph_wave_evanescent_coefficient(double knh, double *cn)
{
    if (!cn)
        return sph_fail(NULL, SPH_EINVAL, "sph_wave_evanescent_coefficient: cn must not be NULL");
    if (!valid(knh))
        return sph_fail(NULL, SPH_EINVAL, "k_n h %g must be a finite value > 0", knh);
    *cn = 2.0 * (cos(2.0 * knh) - 1.0) / (sin(2.0 * knh) + 2.0 * knh);
    return SPH_OK;
}

/* C_n = -4 sin^2 e / (2 k_n h - sin 2e) with k_n h = n pi - e */
static double mode_coefficient(int n, double e)
{
    const double s = sin(e);
    return -4.0 * s * s / (2.0 * (n * SPH_PI - e) - sin(2.0 * e));
}

sph_status sph_wave_evanescent_mode(double omega, double depth, double g, int n,
                                    double *cn)
{
    if (!cn)
        return sph_fail(NULL, SPH_EINVAL, "sph_wave_evanescent_mode: cn must not be NULL");
    double e;
    sph_status st = mode_offset(omega, depth, g, n, &e);
    if (st)
        return st;
    *cn = mode_coefficient(n, e);
    return SPH_OK;
}

sph_status sph_wave_evanescent_sum(double omega, double depth, double g, double *d)
{
    if (!d)
        return sph_fail(NULL, SPH_EINVAL, "sph_wave_evanescent_sum: d must not be NULL");
    const double nu = omega * omega * depth / g;
    double sum = 0.0, e;
    int n;
    sph_status st = check_args(omega, depth, g);
    if (st)
        return st;
    /* add from the smallest terms up for accuracy */
    for (n = SUM_MODES; n >= 1; --n) {
        st = mode_offset(omega, depth, g, n, &e);
        if (st)
            return st;
        sum += mode_coefficient(n, e);
    }
    /* tail from k_n h = n pi - e, e = nu/(n pi) + (nu^2 - nu^3/3)/(n pi)^3:
     * C_n = -2 nu^2 / (n pi)^3 [1 + (4 nu - nu^2) / (n pi)^2 + O(n^-4)] */
    *d = sum - 2.0 * nu * nu / (SPH_PI * SPH_PI * SPH_PI) *
                   (gsl_sf_hzeta(3.0, SUM_MODES + 1.0) +
                    (4.0 * nu - nu * nu) / (SPH_PI * SPH_PI) * gsl_sf_hzeta(5.0, SUM_MODES + 1.0));
    return SPH_OK;
}
