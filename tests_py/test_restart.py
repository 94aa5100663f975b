"""A run resumed from its HDF5 checkpoint reproduces the uninterrupted run
bit for bit, including the absorbing paddle's feedback state."""
import os

import numpy as np

import sphtank as st
from sphtank.runner import Runner


def paddle_scene(wave=None, gain="exact"):
    s = st.Scene(dx=0.025, depth=0.3, name="restart")
    s.tank(length=1.5, height=0.5)
    s.piston(wave=wave or st.RegularWave(0.03, 1.0), absorbing=True, gain=gain)
    s.fill()
    s.damping_zone(1.0, 1.5, tau=0.1)
    s.gauge(0.7)
    return s


def by_id(sim):
    p = sim.particles
    order = np.argsort(p.id)
    return {k: getattr(p, k)[order].copy() for k in ("x", "z", "u", "w", "rho")}


def test_resume_equals_continuous_run(tmp_path):
    full = Runner(paddle_scene().build(), str(tmp_path / "full"), 0.3, gauge_every=0.02,
                  progress=False).run()
    half_dir = str(tmp_path / "half")
    Runner(paddle_scene().build(), half_dir, 0.15, gauge_every=0.02, progress=False).run()
    sim, meta = Runner.read_meta(half_dir)
    assert meta["runner"]["controllers"][0]["steps"] == 0  # state travels in the file
    resumed = Runner(paddle_scene().build(), half_dir, 0.3, gauge_every=0.02,
                     progress=False).run(resume=(sim, meta))
    a, b = by_id(full.sim), by_id(resumed.sim)
    for k in a:
        assert np.array_equal(a[k], b[k]), k
    assert full.sim.time == resumed.sim.time and full.sim.steps == resumed.sim.steps
    with open(os.path.join(tmp_path, "full", "gauges.csv")) as f1, \
            open(os.path.join(half_dir, "gauges.csv")) as f2:
        assert f1.read() == f2.read()


def test_a_resumed_run_records_where_each_part_ran(tmp_path):
    """A long run may be continued on another machine: run.json must say which
    part ran where, and the parts must add up to the whole run."""
    d = str(tmp_path / "r")
    first = Runner(paddle_scene().build(), d, 0.1, progress=False).run()
    assert [s["t_to_s"] for s in first.info["segments"]] == [first.sim.time]
    sim, meta = Runner.read_meta(d)
    done = Runner(paddle_scene().build(), d, 0.2, progress=False).run(resume=(sim, meta))
    seg = done.info["segments"]
    assert len(seg) == 2 and seg[1]["t_from_s"] == seg[0]["t_to_s"] == first.sim.time
    assert seg[0]["steps"] + seg[1]["steps"] == done.sim.steps
    assert all(s["cpu"] and s["wall_s"] > 0 and s["threads"] >= 1 for s in seg)


def test_a_checkpoint_older_than_segments_counts_as_one_unknown_part(tmp_path):
    d = str(tmp_path / "r")
    Runner(paddle_scene().build(), d, 0.1, progress=False).run()
    sim, meta = Runner.read_meta(d)
    del meta["runner"]["segments"]
    done = Runner(paddle_scene().build(), d, 0.2, progress=False).run(resume=(sim, meta))
    old, new = done.info["segments"]
    assert old["cpu"] is None and old["steps"] + new["steps"] == done.sim.steps
