/* Damping zones (paper Eq. 27) absorb waves by slowing fluid particles.
 *
 * The paper multiplies the velocity after every step by
 *   1 - exp(-alpha (L - s)),  s = distance into the zone, L its length,
 * a per-step factor whose strength depends on dt. libsph applies the same
 * profile as a rate: after a step of length dt the factor is
 *   [1 - exp(-alpha (L - s))]^(dt / tau),
 * which equals the paper's formula when tau = dt and makes the absorption
 * independent of the time step otherwise. tau = 0 applies the paper's
 * factor literally, once per step whatever its length. */
#ifndef SPH_DAMPING_H
#define SPH_DAMPING_H

#ifndef SPH_CDEF
#include <stddef.h>
#endif
#include "sph/sim.h"

typedef struct sph_damping_zone {
    double x_start; /* where damping starts [m] */
    double x_end;   /* where the velocity is brought to zero [m]; may be < x_start */
    double alpha;   /* profile coefficient [1/m] (paper: 2.0) */
    double tau;     /* relaxation time [s]; 0 for the paper's per-step form */
} sph_damping_zone;

/* Adds a zone (at most 8). */
sph_status sph_damping_add(sph_sim *sim, const sph_damping_zone *zone);
size_t sph_damping_count(const sph_sim *sim);
sph_status sph_damping_get(const sph_sim *sim, size_t i, sph_damping_zone *out);

/* The factor applied to a velocity at x after a step of length dt: 1 before
 * x_start, 0 beyond x_end. */
double sph_damping_factor(const sph_damping_zone *zone, double x, double dt);

#endif
