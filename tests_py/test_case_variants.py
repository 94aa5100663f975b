"""A case with variants compares, at its top level, every variant finished in
its folder with the same dx, duration and step, however they were run: all
at once, one at a time (--variant), or stopped and resumed."""
import json
import os

import pytest

import sphtank as st
from sphtank.case import Case

T_END = 0.04


class TwoDepths(Case):
    """Two still tanks; a variant's metric is its depth, read back from the
    scene, so the comparison shows which runs it was built from."""
    name = "two_depths"
    coarse_dx = 0.05
    variants = ("shallow", "deep")
    t_end = T_END
    output_every = None

    def scene(self, dx, variant, paper):
        depth = 0.2 if variant == "shallow" else 0.3
        s = st.Scene(dx=dx, depth=depth, name=f"{self.name}/{variant}")
        s.tank(length=0.5, height=0.5)
        s.fill()
        s.gauge(0.25)
        return s

    def metrics(self, result, variant):
        return {"depth": result.info["scene"]["depth_m"], "rows": len(result.t)}

    def compare(self, results):
        return {f"depth_{v}": r.metrics["depth"] for v, r in results.items()}

    def plot(self, results, path):
        # what a plot reads: each variant's gauge record, from disk or not
        self.plotted = {v: r.column("eta_x0.25").size for v, r in results.items()}


def top(out):
    with open(os.path.join(out, "run.json")) as fh:
        return json.load(fh)


def test_variants_run_one_at_a_time_are_compared(tmp_path):
    out = str(tmp_path)
    case = TwoDepths()
    case.run(out, variants=["deep"], progress=False)
    assert set(top(out)["variants"]) == {"deep"}
    case.run(out, variants=["shallow"], progress=False)
    t = top(out)
    assert list(t["variants"]) == ["shallow", "deep"]  # in the case's order
    assert t["metrics"] == {"depth_shallow": 0.2, "depth_deep": 0.3}
    rows = T_END / case.gauge_every + 1
    assert case.plotted == {"shallow": rows, "deep": rows}


def test_a_variant_at_another_resolution_is_not_compared(tmp_path):
    out = str(tmp_path)
    case = TwoDepths()
    case.run(out, variants=["deep"], dx=0.05, progress=False)
    case.run(out, variants=["shallow"], dx=0.04, progress=False)
    assert set(top(out)["variants"]) == {"shallow"}
    case.run(out, variants=["deep"], dx=0.04, t_end=2 * T_END, progress=False)
    assert set(top(out)["variants"]) == {"deep"}  # another duration


def test_an_unfinished_variant_waits_for_its_resume(tmp_path):
    out = str(tmp_path)
    case = TwoDepths()
    case.run(out, variants=["deep"], progress=False)
    # a new run of the same variant replaces the old one's summary at once
    with pytest.raises(st.RunInterrupted):
        case.run(out, variants=["deep"], max_wall=1e-3, progress=False)
    assert not os.path.exists(os.path.join(out, "deep", "run.json"))
    case.run(out, variants=["shallow"], progress=False)
    assert set(top(out)["variants"]) == {"shallow"}
    case.resume(os.path.join(out, "deep"), progress=False)
    t = top(out)
    assert t["metrics"] == {"depth_shallow": 0.2, "depth_deep": 0.3}
    deep = t["variants"]["deep"]["metrics"]
    assert deep == {"depth": 0.3, "rows": t["variants"]["shallow"]["metrics"]["rows"]}


def test_a_variant_run_again_leaves_the_comparison_at_once(tmp_path):
    out = str(tmp_path)
    case = TwoDepths()
    case.run(out, progress=False)
    with pytest.raises(st.RunInterrupted):
        case.run(out, variants=["shallow"], max_wall=1e-3, progress=False)
    # while shallow runs again, the top level shows only what is finished
    t = top(out)
    assert list(t["variants"]) == ["deep"]
    assert t["metrics"] == {"depth_deep": 0.3}
    with pytest.raises(st.RunInterrupted):
        case.run(out, variants=["deep"], max_wall=1e-3, progress=False)
    assert not os.path.exists(os.path.join(out, "run.json"))
    assert not os.path.exists(os.path.join(out, "plot.png"))
    case.resume(os.path.join(out, "shallow"), progress=False)
    assert list(top(out)["variants"]) == ["shallow"]


def test_a_bad_step_leaves_the_comparison_as_it_was(tmp_path):
    out = str(tmp_path)
    case = TwoDepths()
    case.run(out, progress=False)
    before = top(out)
    with pytest.raises(st.SphTimeStepError, match="stability limit"):
        case.run(out, variants=["deep"], dt=1.0, progress=False)
    assert top(out) == before
