/* Status names, the last-error buffers and small shared helpers. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "internal.h"

/* from the file VERSION, through the build (Makefile, python/sphtank/_build.py) */
#ifndef SPH_VERSION_STRING
#error "SPH_VERSION_STRING must be defined by the build (the file VERSION)"
#endif

/* One message buffer per thread, so free functions (waves, ...) can be
 * called from several threads; OpenMP's threadprivate keeps this C99. */
static char last_error[SPH_MSG_LEN];
#ifdef _OPENMP
#pragma omp threadprivate(last_error)
#endif

const char *sph_status_name(sph_status status)
{
    switch (status) {
    case SPH_OK: return "SPH_OK";
    case SPH_EINVAL: return "SPH_EINVAL";
    case SPH_ENOMEM: return "SPH_ENOMEM";
    case SPH_EDT: return "SPH_EDT";
    case SPH_EUNSTABLE: return "SPH_EUNSTABLE";
    case SPH_EIO: return "SPH_EIO";
    case SPH_ENOCONV: return "SPH_ENOCONV";
    case SPH_ENOFLUID: return "SPH_ENOFLUID";
    case SPH_ESTATE: return "SPH_ESTATE";
    }
    return "SPH_UNKNOWN";
}

const char *sph_last_error(void) { return last_error; }

const char *sph_version(void) { return SPH_VERSION_STRING; }

#ifndef SPH_GIT_COMMIT
#define SPH_GIT_COMMIT ""
#endif
const char *sph_build_commit(void) { return SPH_GIT_COMMIT; }

sph_status sph_fail(sph_sim *sim, sph_status status, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(last_error, sizeof last_error, fmt, ap);
    va_end(ap);
    if (sim)
        memcpy(sim->err, last_error, sizeof sim->err);
    return status;
}

void sph_clear_error(sph_sim *sim)
{
    if (sim)
        sim->err[0] = '\0';
}

double sph_wtime(void)
{
#ifdef _OPENMP
    return omp_get_wtime();
#else
    return (double)clock() / CLOCKS_PER_SEC;
#endif
}

void *sph_alloc(size_t n, size_t size)
{
    if (size != 0 && n > ((size_t)-1) / 2 / size)
        return NULL;
    return malloc(n * size > 0 ? n * size : 1);
}
