/* Wendland quintic (paper Eq. 12) and cubic B-spline kernels in 2-D. */
#include <math.h>

#include "internal.h"

double sph_kernel_support(int kernel)
{
    (void)kernel;
    return 2.0;
}

double sph_kernel_w(int kernel, double r, double h)
{
    return sph_kernel_shape(kernel, r / h) / (h * h);
}

double sph_kernel_f(int kernel, double r, double h)
{
    const double q = r / h;
    if (!(q < 2.0) || q < 0.0)
        return 0.0;
    if (kernel == SPH_KERNEL_WENDLAND) {
        /* dW/dq = -5 alpha q (1 - q/2)^3 and dW/dr / r = (dW/dq) / (q h^2) */
        const double t = 1.0 - 0.5 * q;
        return -5.0 * 7.0 / (4.0 * SPH_PI * h * h * h * h) * t * t * t;
    }
    if (kernel == SPH_KERNEL_CUBIC) {
        const double a = 10.0 / (7.0 * SPH_PI * h * h * h * h);
        if (q < 1.0)
            return a * (-3.0 + 2.25 * q);
        return -0.75 * a * (2.0 - q) * (2.0 - q) / q;
    }
    return 0.0;
}
