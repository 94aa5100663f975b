"""cffi build script (API mode) for the sphtank extension module.

The declarations given to cffi are the public headers themselves, run
through the C preprocessor with SPH_CDEF defined (which leaves out the system
includes), so the binding cannot drift from the library. The extension is
compiled against include/sph/ and links the static libsph, built here with
make: portable (NATIVE=0, into build/portable) unless SPHTANK_NATIVE=1, which
uses the Makefile's own native build in build/ (what `make venv` does). The
pair loop chooses its AVX2 form at run time either way.
"""
import os
import shlex
import subprocess

from cffi import FFI

import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
INCLUDE = os.path.join(ROOT, "include")
NATIVE = os.environ.get("SPHTANK_NATIVE", "0") == "1"
BUILD = os.path.join(ROOT, "build") if NATIVE else os.path.join(ROOT, "build", "portable")
LIBSPH = os.path.join(BUILD, "libsph.a")
DEBIAN = "build-essential pkg-config libgsl-dev libhdf5-dev"


def _run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def _cdef():
    cc = os.environ.get("CC", "cc")
    try:
        text = _run([cc, "-E", "-P", "-DSPH_CDEF", "-I" + INCLUDE,
                     os.path.join(INCLUDE, "sph", "sph.h")])
    except FileNotFoundError:
        _missing(f"no C compiler ({cc})")
    return "\n".join(line for line in text.splitlines() if not line.startswith("#"))


def _missing(what):
    sys.exit(f"sphtank: cannot build: {what}; on Debian or Ubuntu: "
             f"sudo apt-get install {DEBIAN}")


def _pkg(flag):
    try:
        return shlex.split(_run(["pkg-config", flag, "gsl", "hdf5"]))
    except FileNotFoundError:
        _missing("pkg-config is not installed")
    except subprocess.CalledProcessError:
        _missing("pkg-config finds no GSL or HDF5 development files (gsl.pc, hdf5.pc)")


_pkg("--cflags")  # before make, whose first error would be a missing gsl/hdf5 header
try:
    subprocess.run(["make", "-C", ROOT, "--no-print-directory", f"BUILD={BUILD}",
                    f"NATIVE={int(NATIVE)}", "lib"], check=True, stdout=subprocess.DEVNULL)
except FileNotFoundError:
    _missing("make is not installed")
except subprocess.CalledProcessError:
    _missing("compiling libsph failed (the compiler's message is above)")

HEADERS = [os.path.join(INCLUDE, "sph", f) for f in os.listdir(os.path.join(INCLUDE, "sph"))]

ffibuilder = FFI()
ffibuilder.cdef(_cdef())
ffibuilder.set_source(
    "sphtank._sphlib",
    '#include "sph/sph.h"\n',
    include_dirs=[INCLUDE],
    # relink when the library or its headers change (extra_objects alone
    # are not tracked by setuptools)
    depends=[LIBSPH] + HEADERS,
    extra_compile_args=["-fopenmp"] + _pkg("--cflags"),
    extra_objects=[LIBSPH],
    extra_link_args=["-fopenmp"] + _pkg("--libs") + ["-lm"],
)

if __name__ == "__main__":
    ffibuilder.compile(tmpdir=os.path.join(ROOT, "build", "cffi"), verbose=True)
