"""The documentation stays true to the code: every file:line it cites exists
and says what it is cited for, every command-line flag and public function is
in the user guide, README stays short, and nothing cites a file outside the
repository."""
import argparse
import glob
import inspect
import os
import re

import pytest

import sphtank as st
from sphtank import analysis, waves
from sphtank.case import case_arguments

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOCS = sorted(glob.glob(os.path.join(ROOT, "docs", "*.md"))) + [os.path.join(ROOT, "README.md")]


def text(path):
    with open(path) as fh:
        return fh.read()


def test_readme_is_short():
    assert len(text(os.path.join(ROOT, "README.md")).splitlines()) <= 200


@pytest.mark.parametrize("path", DOCS, ids=os.path.basename)
def test_cited_lines_exist(path):
    for ref, line in re.findall(r"`?((?:libsph|python|include|tests_c|cases|bench)/[\w/.]+):(\d+)",
                                text(path)):
        lines = text(os.path.join(ROOT, ref)).splitlines()
        assert 1 <= int(line) <= len(lines) and lines[int(line) - 1].strip(), f"{ref}:{line}"


def test_model_equation_lines_cite_their_equation():
    # a line cited for "Eq. N" in a row whose code comments cite equations
    # must carry that citation, so that a moved line is caught
    for row in text(os.path.join(ROOT, "docs", "model.md")).splitlines():
        m = re.match(r"\| Eq\. (\d+) \|", row)
        if not m:
            continue
        for ref, line in re.findall(r"`(libsph/forces_pass\.inc|libsph/eos\.c):(\d+)`", row):
            src = text(os.path.join(ROOT, ref)).splitlines()[int(line) - 1]
            assert f"Eq. {m.group(1)}" in src, f"{ref}:{line} does not cite Eq. {m.group(1)}"


def test_model_function_lines_name_their_function():
    # a line cited with its function, `file:N` (`name`) or `:N` (`name`)
    # after a file, must lie in that function: the nearest definition at or
    # above it (a line starting in column 0 with a call-like name) is name's
    for row in text(os.path.join(ROOT, "docs", "model.md")).splitlines():
        ref = None
        for m in re.finditer(r"`(libsph/[\w.]+)?:(\d+)` \(`(\w+)`\)", row):
            ref = m.group(1) or ref
            lines = text(os.path.join(ROOT, ref)).splitlines()[:int(m.group(2))]
            opening = next(ln for ln in reversed(lines) if re.match(r"[a-z].*\b\w+\(", ln))
            assert re.search(rf"\b{m.group(3)}\(", opening), \
                f"{ref}:{m.group(2)} is not in {m.group(3)} ({opening!r})"


SOURCES = sorted(glob.glob(os.path.join(ROOT, "python", "sphtank", "*.py")) +
                 glob.glob(os.path.join(ROOT, "libsph", "*.[ch]")) +
                 glob.glob(os.path.join(ROOT, "include", "sph", "*.h")) +
                 glob.glob(os.path.join(ROOT, "cases", "*.py")) +
                 glob.glob(os.path.join(ROOT, "bench", "*.py")) +
                 glob.glob(os.path.join(ROOT, "tests_c", "*.[ch]")) +
                 [p for p in glob.glob(os.path.join(ROOT, "tests_py", "*.py"))
                  if not p.endswith("test_docs.py")])


@pytest.mark.parametrize("path", DOCS + SOURCES, ids=lambda p: os.path.relpath(p, ROOT))
def test_nothing_cites_outside_the_repository(path):
    t = text(path)
    assert "../shared" not in t and "DESIGN" not in t
    assert not re.search(r"\bissue ?#?\d+|the issue'?s?\b", t, re.I), "cites an issue"


def test_every_flag_is_in_the_guide():
    guide = text(os.path.join(ROOT, "docs", "guide.md"))
    p = argparse.ArgumentParser()
    case_arguments(p)
    flags = [s for a in p._actions for s in a.option_strings
             if s.startswith("--") and s != "--help"]
    flags += ["--resume", "--version"]
    missing = [f for f in flags if f"`{f}" not in guide]
    assert not missing, missing


def test_every_public_function_is_in_the_guide():
    guide = text(os.path.join(ROOT, "docs", "guide.md"))
    names = []
    for mod in (analysis, waves):
        names += [n for n, f in inspect.getmembers(mod, inspect.isfunction)
                  if not n.startswith("_") and f.__module__ == mod.__name__]
    names += [n for n, f in inspect.getmembers(st.Scene, inspect.isfunction)
              if not n.startswith("_")]
    missing = [n for n in names if f"{n}(" not in guide and f"`{n}`" not in guide]
    assert not missing, missing


def _public_api():
    """(name, function) of everything the API reference (docs/api) shows: the
    package's functions, the public methods and properties of its classes, and
    the analysis and wave-theory functions."""
    from sphtank.case import Case
    out = []
    classes = [Case] + [o for n, o in vars(st).items()
                        if inspect.isclass(o) and not n.startswith("_")
                        and not issubclass(o, (Exception, Warning))]
    for cls in classes:
        for n, v in vars(cls).items():
            if n.startswith("_") and n != "__init__":
                continue
            f = v.fget if isinstance(v, property) else getattr(v, "__func__", v)
            if inspect.isfunction(f) and f.__doc__ is not None or n == "__init__":
                out.append((f"{cls.__name__}.{n}", f))
    out += [(f"sphtank.{n}", getattr(st, n)) for n in ("run", "set_threads", "sweep", "version")]
    for mod, homes in ((analysis, ("sphtank.analysis", "sphtank.spectral")),
                       (waves, ("sphtank.waves",))):
        out += [(f"{mod.__name__}.{n}", f) for n, f in inspect.getmembers(mod, inspect.isfunction)
                if not n.startswith("_") and f.__module__ in homes]
    return out


def test_public_api_has_type_hints():
    missing = []
    for name, f in _public_api():
        sig = inspect.signature(f)
        for p in sig.parameters.values():
            if p.name in ("self", "cls") or p.name.startswith("_") or \
                    p.kind in (p.VAR_KEYWORD, p.VAR_POSITIONAL):
                continue
            if p.annotation is p.empty:
                missing.append(f"{name}({p.name})")
        if not name.endswith("__init__") and sig.return_annotation is sig.empty:
            missing.append(f"{name} -> ?")
    assert len(_public_api()) > 100  # the reference covers the whole API
    assert not missing, missing
