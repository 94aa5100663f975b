/* Linear wave theory against reference values computed independently with
 * mpmath at 40 significant digits (findroot on the same equations, nsum for
 * D), and against the closed-form limits. */
#include <criterion/criterion.h>
#include <math.h>

#include "sph/sph.h"

#define G 9.81
#define PI 3.14159265358979323846

typedef struct ref {
    double omega, depth, kh, kn1, kn2, kn7, kn200, c0, d;
} ref;

static const ref refs[] = {
    /* T = 1.2 s, h = 0.45 m (wave_flume) */
    {5.2359877559829887, 0.45, 1.4152485736910303071, 6.01474675119336418,
     13.509320122048592473, 48.741945657338255944, 1396.2589537552976544,
     1.3311703021998019415, -0.17479314435115278007},
    /* T = 1.5 s, h = 0.45 m (absorbing_wavemaker) */
    {4.18879020478639, 0.45, 1.0365136294440005691, 6.3733220075583286552,
     13.673596524091018345, 48.787787989648883377, 1396.2605549787776163,
     1.0150561467316693578, -0.064857474338101243468},
    /* very long wave, kh ~ 3e-3 */
    {0.0314, 0.1, 0.0031702672322285758348, 31.415894543937180464,
     62.831837075827705733, 219.91148118100997836, 6283.1853070196268361,
     0.003170267232221459342, -7.8322674318299677896e-12},
    /* deep water, kh ~ 50 */
    {31.3, 0.5, 49.933231396534148828, 3.2057717833498651943, 9.6167787044827080647,
     41.630621084560722954, 1256.4784324306743359, 2.0, -2.9978824059152527238},
};

#define REL(a, b) (fabs((a) - (b)) / fabs(b))

Test(waves, dispersion_against_reference)
{
    size_t i;
    for (i = 0; i < sizeof refs / sizeof refs[0]; ++i) {
        const ref *r = &refs[i];
        double k, kn, c0, d;
        cr_assert(sph_wave_number(r->omega, r->depth, G, &k) == SPH_OK, "%s",
                  sph_last_error());
        /* the references are tabulated to 1e-10; the root itself must hold to 1e-12 */
        cr_assert(REL(k * r->depth, r->kh) < 1e-12, "case %zu: kh %.17g vs %.17g", i,
                  k * r->depth, r->kh);
        cr_assert(sph_wave_evanescent_number(r->omega, r->depth, G, 1, &kn) == SPH_OK, "n1");
        cr_assert(REL(kn, r->kn1) < 1e-12, "case %zu: k1 %.17g vs %.17g", i, kn, r->kn1);
        cr_assert(sph_wave_evanescent_number(r->omega, r->depth, G, 2, &kn) == SPH_OK, "n2");
        cr_assert(REL(kn, r->kn2) < 1e-12, "case %zu: k2", i);
        cr_assert(sph_wave_evanescent_number(r->omega, r->depth, G, 7, &kn) == SPH_OK, "n7");
        cr_assert(REL(kn, r->kn7) < 1e-12, "case %zu: k7", i);
        cr_assert(sph_wave_evanescent_number(r->omega, r->depth, G, 200, &kn) == SPH_OK,
                  "n200");
        cr_assert(REL(kn, r->kn200) < 1e-12, "case %zu: k200 %.17g vs %.17g", i, kn,
                  r->kn200);
        cr_assert(sph_wave_piston_transfer(r->kh, &c0) == SPH_OK, "C0");
        cr_assert(REL(c0, r->c0) < 1e-12, "case %zu: C0 %.17g vs %.17g", i, c0, r->c0);
        cr_assert(sph_wave_evanescent_sum(r->omega, r->depth, G, &d) == SPH_OK, "D");
        /* 2000 exact modes plus the two-term asymptotic tail */
        cr_assert(REL(d, r->d) < 1e-12, "case %zu: D %.17g vs %.17g", i, d, r->d);
    }
}

Test(waves, roots_satisfy_their_equations_over_range)
{
    double kh;
    for (kh = 1e-3; kh <= 50.0; kh *= 1.37) {
        const double h = 0.731, k = kh / h, omega = sqrt(G * k * tanh(kh));
        double k2, kn;
        int n;
        cr_assert(sph_wave_number(omega, h, G, &k2) == SPH_OK, "%s", sph_last_error());
        cr_assert(REL(k2, k) < 1e-12, "kh %g: %.17g vs %.17g", kh, k2, k);
        for (n = 1; n <= 200; n += 13) {
            double res;
            cr_assert(sph_wave_evanescent_number(omega, h, G, n, &kn) == SPH_OK, "mode %d", n);
            cr_assert(kn * h > (n - 0.5) * PI && kn * h < n * PI, "mode %d in its interval",
                      n);
            /* omega^2 + g k tan(k h) = 0; evaluating tan at a double k h
             * carries an error of g k (1 + tan^2) |k h| eps */
            res = omega * omega + G * kn * tan(kn * h);
            {
                const double t = tan(kn * h);
                const double bound = 1e-12 * omega * omega +
                                     4.0 * G * kn * (1.0 + t * t) * kn * h * 2.2e-16;
                cr_assert(fabs(res) < bound, "kh %g mode %d residual %g > %g", kh, n, res,
                          bound);
            }
        }
    }
}

Test(waves, transfer_function_limits)
{
    double c, cf, cn, cm;
    cr_assert(sph_wave_piston_transfer(1e-4, &c) == SPH_OK, "shallow");
    cr_assert(REL(c, 1e-4) < 1e-7, "shallow piston C0 -> kh: %.12g", c);
    cr_assert(sph_wave_piston_transfer(50.0, &c) == SPH_OK && REL(c, 2.0) < 1e-14,
              "deep piston C0 -> 2: %.17g", c);
    cr_assert(sph_wave_piston_transfer(700.0, &c) == SPH_OK && c == 2.0, "no overflow");
    cr_assert(sph_wave_flap_transfer(1e-4, &cf) == SPH_OK && REL(cf, 0.5e-4) < 1e-6,
              "shallow flap -> kh/2: %.12g", cf);
    cr_assert(sph_wave_flap_transfer(50.0, &cf) == SPH_OK && REL(cf, 2.0 - 2.0 / 50.0) < 1e-12,
              "deep flap -> 2 - 2/kh: %.17g", cf);
    cr_assert(sph_wave_flap_transfer(1.3, &cf) == SPH_OK, "mid flap");
    {
        /* direct form of the flap function at a mid value */
        const double x = 1.3, direct = 4.0 * (sinh(x) / x) * (x * sinh(x) - cosh(x) + 1.0) /
                                       (sinh(2 * x) + 2 * x);
        cr_assert(REL(cf, direct) < 1e-13, "flap %.17g vs %.17g", cf, direct);
    }
    /* evanescent coefficients: negative, ~ n^-3, direct and stable forms agree */
    cr_assert(sph_wave_evanescent_coefficient(6.01474675119336418 * 0.45, &cn) == SPH_OK, "Cn");
    cr_assert(sph_wave_evanescent_mode(5.2359877559829887, 0.45, G, 1, &cm) == SPH_OK, "mode");
    cr_assert(cn < 0.0 && REL(cn, cm) < 1e-12, "C1 %.17g vs %.17g", cn, cm);
    cr_assert(sph_wave_evanescent_mode(5.2359877559829887, 0.45, G, 400, &cm) == SPH_OK, "400");
    {
        const double nu = 5.2359877559829887 * 5.2359877559829887 * 0.45 / G;
        const double asym = -2.0 * nu * nu / (PI * PI * PI * 400.0 * 400.0 * 400.0);
        cr_assert(REL(cm, asym) < 1e-4, "C400 %.6g vs asymptote %.6g", cm, asym);
    }
}

Test(waves, bad_arguments)
{
    double v;
    cr_assert(sph_wave_number(0.0, 0.45, G, &v) == SPH_EINVAL, "omega 0");
    cr_assert(strstr(sph_last_error(), "omega 0") != NULL, "%s", sph_last_error());
    cr_assert(sph_wave_number(-1.0, 0.45, G, &v) == SPH_EINVAL, "omega < 0");
    cr_assert(sph_wave_number(5.0, 0.0, G, &v) == SPH_EINVAL, "depth 0");
    cr_assert(strstr(sph_last_error(), "depth 0") != NULL, "%s", sph_last_error());
    cr_assert(sph_wave_number(NAN, 0.45, G, &v) == SPH_EINVAL, "NaN");
    cr_assert(sph_wave_number(5.0, 0.45, -G, &v) == SPH_EINVAL, "g < 0");
    cr_assert(sph_wave_evanescent_number(5.0, 0.45, G, 0, &v) == SPH_EINVAL, "mode 0");
    cr_assert(sph_wave_evanescent_sum(5.0, NAN, G, &v) == SPH_EINVAL, "NaN depth");
    cr_assert(sph_wave_piston_transfer(0.0, &v) == SPH_EINVAL, "kh 0");
    cr_assert(sph_wave_flap_transfer(NAN, &v) == SPH_EINVAL, "kh NaN");
    cr_assert(sph_wave_evanescent_coefficient(-1.0, &v) == SPH_EINVAL, "knh < 0");
}
