/* Solids that the fluid may not enter. Wall particles hold the fluid back by
 * pressure, and under breaking waves and impacts a few particles can be
 * pushed through the wall layers. Registered solid outlines stop that: a
 * fluid particle that ends a stage of the step more than half a spacing
 * inside a solid (past the first layer of wall particles, where the wall's
 * pressure has failed to hold it) is put back in front of the surface and
 * loses its velocity into the wall. Particles that stay in front of the
 * first layer are left to the wall's pressure, so calm runs are unchanged;
 * a run counts the particles put back (sph_stats.wall_returns). A particle
 * goes back through the edge its path crossed in the stage, or else the
 * nearest edge, never through an edge that lies inside fixed solids all
 * along its water side (a paddle's lower edge on the bed, a dike's base):
 * outlines may overlap, and the overlap is not a face. */
#ifndef SPH_SOLIDS_H
#define SPH_SOLIDS_H

#ifndef SPH_CDEF
#include <stddef.h>
#include <stdint.h>
#endif
#include "sph/sim.h"

/* A fixed solid given by the n >= 3 vertices (x[k], z[k]) of its outline, a
 * simple polygon in either orientation; the arrays are copied. *handle (may
 * be NULL) numbers it from 0, with the body solids below. */
sph_status sph_sim_add_solid(sph_sim *sim, size_t n, const double *x, const double *z,
                             int32_t *handle);

/* A solid that moves with body (a paddle), its outline given where it is at
 * zero displacement. A particle pushed into it is put back in front of the
 * body's surface at the body's position at the end of each stage, and
 * loses its velocity into the body relative to the body's own. */
sph_status sph_sim_add_body_solid(sph_sim *sim, int32_t body, size_t n, const double *x,
                                  const double *z, int32_t *handle);

size_t sph_sim_solid_count(const sph_sim *sim);

#endif
