/* Status codes and error messages shared by every libsph module.
 *
 * Every function that can fail returns an sph_status (SPH_OK = 0) and never
 * aborts, exits or prints. The message of the last failure on the calling
 * thread is returned by sph_last_error(); a simulation handle also keeps a
 * copy of its own last failure (sph_sim_last_error in sim.h). */
#ifndef SPH_STATUS_H
#define SPH_STATUS_H

typedef enum sph_status {
    SPH_OK = 0,
    SPH_EINVAL = 1,    /* an argument or configuration value is out of range */
    SPH_ENOMEM = 2,    /* allocation failed or the requested size is absurd */
    SPH_EDT = 3,       /* a fixed time step exceeds the stability limit */
    SPH_EUNSTABLE = 4, /* the run lost all its fluid or produced no finite state */
    SPH_EIO = 5,       /* a file could not be written or read */
    SPH_ENOCONV = 6,   /* an iterative solver did not converge */
    SPH_ENOFLUID = 7,  /* a gauge or probe found no fluid within its support */
    SPH_ESTATE = 8     /* the call is not valid in the object's current state */
} sph_status;

/* Short constant name of a status, e.g. "SPH_EDT". */
const char *sph_status_name(sph_status status);

/* Message of the last failure on the calling thread ("" if none). The
 * returned buffer stays valid until the next failing libsph call on the same
 * thread. */
const char *sph_last_error(void);

/* Version of the library as "MAJOR.MINOR.PATCH". */
const char *sph_version(void);

/* The git commit libsph was built from, "-dirty" if the checkout had
 * uncommitted changes ("" when not built from a checkout). */
const char *sph_build_commit(void);

#endif
