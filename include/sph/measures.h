/* Measurements on structures: the volume of water that crosses a vertical
 * section (overtopping), the force and moment the water exerts on a group of
 * wall particles (a structure), and the pressure on a wall face as a
 * transducer reads it. Sections are updated every step; forces and wall
 * pressures are evaluated when asked, from the state after the last step. */
#ifndef SPH_MEASURES_H
#define SPH_MEASURES_H

#ifndef SPH_CDEF
#include <stddef.h>
#include <stdint.h>
#endif
#include "sph/sim.h"

/* A vertical section at x between zmin and zmax (zmin < zmax): every step
 * adds the volume m / rho of each fluid particle that crossed it in +x and
 * subtracts it for each that crossed in -x, starting from volume0 [m^3/m]
 * (the value of a resumed run). *handle (may be NULL) numbers it from 0. */
sph_status sph_measure_add_section(sph_sim *sim, double x, double zmin, double zmax,
                                   double volume0, int32_t *handle);

/* The volume that has crossed section handle so far [m^3 per metre of
 * flume width]; its change over an interval divided by the interval is the
 * mean discharge q [m^3/s/m]. */
sph_status sph_measure_section(const sph_sim *sim, int32_t handle, double *volume);

/* A group of wall particles, given by their ids (sph_particles.id), whose
 * load sph_measure_force sums. Ids that are not wall particles are refused. */
sph_status sph_measure_add_group(sph_sim *sim, size_t n, const int32_t *ids,
                                 int32_t *handle);

/* Force per metre [N/m] the water's pressure exerts on group handle, and its
 * moment [N m/m] about (xm, zm), positive counter-clockwise in the x-z plane
 * (x along the flume, z up). It is the reaction of the pressure term of the
 * momentum equation (paper Eq. 8) between each wall particle b and its fluid
 * neighbours a: F = sum_b sum_a m_a m_b (P_a/rho_a^2 + P_b/rho_b^2) grad_a W_ab,
 * so that the water's weight rests exactly on the walls of a tank at rest.
 * Viscous and SPS stresses are left out (small on structures). */
sph_status sph_measure_force(sph_sim *sim, int32_t handle, double xm, double zm,
                             double *fx, double *fz, double *moment);

/* Pressure [Pa] on a wall face at (x, z), as a flush-mounted transducer reads
 * it: the kernel-weighted mean of the fluid pressure within 2h (the wall side
 * of the kernel holds no fluid) moved back from its weighted mean height to z
 * by the hydrostatic gradient rho0 g. SPH_ENOFLUID where the fluid fraction
 * there is below 0.05 (a dry transducer). */
sph_status sph_measure_wall_pressure(sph_sim *sim, double x, double z, double *p);

#endif
