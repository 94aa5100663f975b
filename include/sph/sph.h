/* libsph: a 2-D weakly-compressible SPH solver for numerical wave flumes.
 * Include this header for the whole public API. */
#ifndef SPH_SPH_H
#define SPH_SPH_H

#include "sph/status.h"
#include "sph/config.h"
#include "sph/kernel.h"
#include "sph/eos.h"
#include "sph/particles.h"
#include "sph/neighbors.h"
#include "sph/sim.h"
#include "sph/forces.h"
#include "sph/filter.h"
#include "sph/damping.h"
#include "sph/gauges.h"
#include "sph/measures.h"
#include "sph/solids.h"
#include "sph/waves.h"
#include "sph/io.h"

#endif
