"""Packaging: one version everywhere; the sdist carries the C library and
installs alone in a fresh virtual environment, portable by default; a
missing system library is reported in one line that names the packages."""
import glob
import os
import re
import subprocess
import sys
import venv

import pytest

import sphtank

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def read(path):
    with open(os.path.join(ROOT, path)) as fh:
        return fh.read()


def test_one_version_source():
    v = read("VERSION").strip()
    assert re.fullmatch(r"\d+\.\d+\.\d+", v)
    assert sphtank.__version__ == v
    cff = re.search(r'^version: "([^"]+)"', read("CITATION.cff"), re.M)
    assert cff and cff.group(1) == v, "CITATION.cff names the version of the file VERSION"
    r = subprocess.run([sys.executable, "-m", "sphtank", "--version"], capture_output=True,
                       text=True)
    assert r.returncode == 0 and r.stdout.strip() == f"sphtank {v}"


def test_license_is_gpl_compatible_and_named():
    assert "GNU GENERAL PUBLIC LICENSE" in read("LICENSE")
    assert "GPL-3.0-or-later" in read("pyproject.toml")


@pytest.fixture(scope="module")
def sdist(tmp_path_factory):
    out = tmp_path_factory.mktemp("dist")
    subprocess.run([sys.executable, "-m", "build", "--sdist", "--no-isolation", "--outdir",
                    str(out), ROOT], check=True, capture_output=True, text=True)
    (path,) = glob.glob(str(out / "sphtank-*.tar.gz"))
    return path


def test_sdist_holds_the_c_sources(sdist):
    import tarfile
    with tarfile.open(sdist) as tf:
        names = {n.split("/", 1)[1] for n in tf.getnames() if "/" in n}
    for needed in ("Makefile", "VERSION", "LICENSE", "include/sph/sph.h", "libsph/forces.c",
                   "libsph/forces_avx2.inc", "python/sphtank/_build.py"):
        assert needed in names, f"{needed} missing from the sdist"


def _fresh_venv(path):
    venv.EnvBuilder(with_pip=True).create(path)
    py = os.path.join(path, "bin", "python")
    # the build needs only these; the runtime dependencies are not what is tested
    subprocess.run([py, "-m", "pip", "install", "-q", "cffi", "setuptools", "wheel"],
                   check=True, capture_output=True)
    return py


def test_sdist_installs_in_a_fresh_venv_portable(sdist, tmp_path):
    py = _fresh_venv(str(tmp_path / "env"))
    env = {k: v for k, v in os.environ.items() if k != "SPHTANK_NATIVE"}
    r = subprocess.run([py, "-m", "pip", "install", "-q", "--no-deps", "--no-build-isolation",
                        sdist], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr[-2000:]
    # the binding loads and runs libsph (loaded alone: the package itself
    # needs numpy and the rest, which this venv leaves out)
    code = ("import glob, importlib.machinery as m, importlib.util as u, sysconfig; "
            "p = glob.glob(sysconfig.get_paths()['purelib'] + '/sphtank/_sphlib*.so')[0]; "
            "spec = u.spec_from_file_location('sphtank._sphlib', p); "
            "mod = u.module_from_spec(spec); spec.loader.exec_module(mod); "
            "print(mod.ffi.string(mod.lib.sph_version()).decode())")
    r = subprocess.run([py, "-c", code], capture_output=True, text=True, cwd=str(tmp_path))
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == read("VERSION").strip()


def test_missing_libraries_reported_in_one_line(tmp_path):
    # pkg-config that finds nothing stands in for a machine without GSL/HDF5
    fake = tmp_path / "bin"
    fake.mkdir()
    (fake / "pkg-config").write_text("#!/bin/sh\nexit 1\n")
    (fake / "pkg-config").chmod(0o755)
    env = dict(os.environ, PATH=f"{fake}:{os.environ['PATH']}")
    r = subprocess.run([sys.executable, os.path.join(ROOT, "python", "sphtank", "_build.py")],
                       capture_output=True, text=True, env=env)
    assert r.returncode != 0
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert "libgsl-dev libhdf5-dev" in lines[0] and "Traceback" not in r.stderr
