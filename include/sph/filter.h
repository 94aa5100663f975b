/* Density filters. A run applies its configured filter every filter_period
 * steps; sph_filter_apply runs one now.
 *
 * MLS (paper Eq. 13-18) reproduces a linear density field exactly; where its
 * 3x3 moment matrix is near singular (few or collinear neighbours) the
 * particle falls back to the Shepard filter
 *   rho_a = sum_b m_b W_ab / sum_b (m_b / rho_b) W_ab.
 * A particle whose kernel support is less than 95% full, sum_b V_b W_ab <
 * 0.95 (the top two rows at a free surface, splashes, isolated particles),
 * keeps its density under either filter: filtering it makes the surface
 * creep up (filter.c). */
#ifndef SPH_FILTER_H
#define SPH_FILTER_H

#include "sph/sim.h"

/* type is an sph_filter_type; fluid particles are filtered, their sums run
 * over all neighbours. *n_fallback (may be NULL) counts MLS particles with a
 * full support whose moment matrix was singular (a tight line of particles)
 * and that fell back to Shepard. */
sph_status sph_filter_apply(sph_sim *sim, int type, size_t *n_fallback);

#endif
