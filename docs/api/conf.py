"""Sphinx configuration of sphtank's API reference (`make docs`).

The reference is built from the docstrings of the installed package (autodoc
imports sphtank, so libsph must be built); numpydoc's validation turns a
public function without a docstring, or with a parameter left undocumented
or documented under a wrong name, into a warning, and `make docs` builds with
-W, so that such a function fails the build."""
from pathlib import Path

project = "sphtank"
author = "the sphtank developers"
release = version = (Path(__file__).resolve().parents[2] / "VERSION").read_text().strip()

extensions = ["sphinx.ext.autodoc", "numpydoc"]
autodoc_default_options = {"members": True, "member-order": "bysource"}
autodoc_typehints = "signature"
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
# GL08: no docstring; PR01: a parameter not documented; PR02: a documented
# parameter that does not exist; PR10: a missing space before the colon
numpydoc_validation_checks = {"GL08", "PR01", "PR02", "PR10"}
# the exceptions and warnings only carry their name and one line
# the error subclasses take SphError's parameters; autodoc also hands numpydoc
# the helpers a module imports (sphtank.waves.check, .number), which are not
# shown and not public
numpydoc_validation_exclude = {r"\.Sph\w+Error$", r"\.(check|number|integer|positive)$"}

html_theme = "alabaster"
html_static_path = []
exclude_patterns = ["_build"]
