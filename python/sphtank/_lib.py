"""The compiled binding and the one place where libsph statuses become
Python exceptions carrying the library's message."""
from ._sphlib import ffi, lib  # noqa: F401  (re-exported)


class SphError(RuntimeError):
    """A libsph call failed.

    Parameters
    ----------
    status : str
        The sph_status name (``"SPH_EINVAL"``, ...), kept as ``status``.
    message : str
        libsph's message, which names the bad value.
    """

    def __init__(self, status: str, message: str):
        super().__init__(message)
        self.status = status


class SphInvalidError(SphError, ValueError):
    """An argument or configuration value is out of range (SPH_EINVAL)."""


class SphMemoryError(SphError, MemoryError):
    """An allocation failed or the requested size is absurd (SPH_ENOMEM)."""


class SphTimeStepError(SphError):
    """A fixed time step exceeds the stability limit (SPH_EDT)."""


class SphUnstableError(SphError):
    """The run lost all its fluid (SPH_EUNSTABLE)."""


class SphIOError(SphError, OSError):
    """A file could not be written or read (SPH_EIO)."""


class SphConvergenceError(SphError):
    """A root finder did not converge (SPH_ENOCONV)."""


class SphNoFluidError(SphError):
    """A gauge or probe found no fluid (SPH_ENOFLUID)."""


class SphStateError(SphError):
    """The call is not valid now (SPH_ESTATE)."""


_BY_STATUS = {
    lib.SPH_EINVAL: SphInvalidError,
    lib.SPH_ENOMEM: SphMemoryError,
    lib.SPH_EDT: SphTimeStepError,
    lib.SPH_EUNSTABLE: SphUnstableError,
    lib.SPH_EIO: SphIOError,
    lib.SPH_ENOCONV: SphConvergenceError,
    lib.SPH_ENOFLUID: SphNoFluidError,
    lib.SPH_ESTATE: SphStateError,
}


def check(status):
    """Raise the exception of a failed libsph status (no-op for SPH_OK). The
    message is the thread's last libsph error, which every failure sets."""
    if status == lib.SPH_OK:
        return
    message = ffi.string(lib.sph_last_error()).decode()
    name = ffi.string(lib.sph_status_name(status)).decode()
    raise _BY_STATUS.get(status, SphError)(name, message or name)


def version() -> str:
    """libsph's version (the file VERSION), which is sphtank's."""
    return ffi.string(lib.sph_version()).decode()
