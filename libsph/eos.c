/* Tait equation of state, gamma = 7 (paper Eq. 7, 19). */
#include <math.h>

#include "internal.h"

double sph_eos_pressure(double rho, double rho0, double b)
{
    return sph_tait_pressure(rho, rho0, b);
}

double sph_eos_density(double p, double rho0, double b)
{
    const double s = 1.0 + p / b;
    if (!(s > 0.0))
        return NAN;
    return rho0 * pow(s, 1.0 / 7.0);
}

double sph_eos_hydrostatic_density(double z, double z_surface, double rho0,
                                   double g, double b)
{
    if (!(z < z_surface))
        return rho0;
    return sph_eos_density(rho0 * g * (z_surface - z), rho0, b);
}
