"""Measurements on structures from the Scene API: at rest they must read
hydrostatics, where the answer is exact; overtopping must count what
crossed; a bad name or position is refused before anything runs."""
import json
import os

import numpy as np
import pytest

import sphtank as st

RHO, G = 1000.0, 9.81
DEPTH = 0.3
BLOCK = [(0.6, 0.0), (0.6, 0.15), (1.8, 0.15), (1.8, 0.0)]  # a caisson on the bed
SLOPE = [(2.0, 0.0), (2.6, 0.4), (2.6, 0.0)]


def tank():
    s = st.Scene(dx=0.02, depth=DEPTH, name="structures")
    s.tank(length=2.6, height=0.5)
    s.solid(BLOCK, name="caisson")
    s.solid(SLOPE, name="slope")
    s.fill()
    s.force("caisson", about=(0.6, 0.0))
    s.pressure_sensor(0.6, 0.05, name="front")
    s.runup("slope")
    s.overtopping(1.2, name="lee")
    return s


@pytest.fixture(scope="module")
def at_rest(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("rest"))
    return out, st.run(tank(), out, t_end=0.1, gauge_every=0.01, progress=False)


def test_loads_at_rest_are_hydrostatic(at_rest):
    out, r = at_rest
    settled = r.t >= 0.04  # the start's acoustic wave swings the load +-15% at first
    fx = r.column("force_caisson_x")[settled].mean()
    fz = r.column("force_caisson_z")[settled].mean()
    m = r.column("moment_caisson")[settled].mean()
    # the water presses on the caisson's top (1.2 m wide, 0.15 m below the
    # level) and on both sides equally: Fz = -rho g (d - h) w, Fx = 0. At
    # dx 0.02 m the mean comes within 4% (1.5% at dx 0.01 m): 10%
    top = -RHO * G * (DEPTH - 0.15) * 1.2
    assert fz == pytest.approx(top, rel=0.10)
    assert abs(fx) < 0.01 * abs(top)
    # the top's load acts at its middle, 0.6 m from the moment point
    assert m == pytest.approx(0.6 * fz, rel=0.01)
    # the transducer 0.05 m above the bed on the caisson's face: within 3%
    # (the level's dx/2 offset and the kernel's truncation at the face)
    p = r.column("pressure_front")[settled].mean()
    assert p == pytest.approx(RHO * G * (DEPTH - 0.05), rel=0.03)
    # still water stands at the level on the slope: run-up within a spacing
    assert abs(r.column("runup_slope")[-1]) <= 0.02 + 1e-9
    # nothing flows over a caisson at rest (a particle may jitter across)
    assert abs(r.column("lee_volume")[-1]) < 1e-3


def test_columns_have_units_and_the_scene_lists_the_measures(at_rest):
    out, r = at_rest
    for col in ("force_caisson_x [N/m]", "moment_caisson [N m/m]", "pressure_front [Pa]",
                "runup_slope [m]", "lee_volume [m3/m]", "lee_q [m3/s/m]"):
        assert col in r.header, col
    with open(os.path.join(out, "run.json")) as fh:
        kinds = [m["type"] for m in json.load(fh)["scene"]["measures"]]
    assert kinds == ["force", "pressure_sensor", "runup", "overtopping"]


def test_overtopping_counts_a_released_column(tmp_path):
    s = st.Scene(dx=0.02, depth=0.3, name="release")
    s.tank(length=1.2, height=0.5)
    s.fluid_box(0.0, 0.0, 0.3, 0.3)
    s.overtopping(0.5, name="sec")
    # the front runs at 2 sqrt(g a) = 3.4 m/s and climbs the end wall faster
    # (Mach 0.102 at the rule's 20): 25 keeps the run below Mach 0.1
    s.physics(coefsound=25.0)
    r = st.run(s, str(tmp_path), t_end=0.5, gauge_every=0.02, progress=False)
    vol = r.column("sec_volume")
    q = r.column("sec_q")
    # what crossed is the water now beyond the section, up to the water's
    # compression (~1%)
    p = r.sim.particles
    n = p.n_active
    beyond = np.sum((p.mass[:n] / p.rho[:n])[(p.kind[:n] == 0) & (p.x[:n] > 0.5)])
    assert beyond > 0.005 and vol[-1] == pytest.approx(beyond, rel=0.02)
    # the discharge integrates to the volume
    assert np.sum(q[1:] * np.diff(r.t)) == pytest.approx(vol[-1], rel=1e-9)


def _weir(pump):
    """Water 7 cm above a weir's crest pours over it into a dry basin (at 4 cm
    of head, two spacings, the corner in front of the weir leaks: numerics.md
    section 13)."""
    s = st.Scene(dx=0.02, depth=0.2, name="weir")
    s.tank(length=2.0, height=0.4)
    s.piston(wave=st.RegularWave(0.002, 1.0), absorbing=True, drift_time=0.5,
             pump_back="weir" if pump else None)
    s.solid([(1.2, 0.0), (1.2, 0.13), (1.4, 0.13), (1.4, 0.0)], name="weir")
    s.fill(x1=1.2)
    s.overtopping(1.4, z_min=0.0, name="weir")
    return s


def test_pump_back_moves_the_paddle_on_by_the_overtopped_volume_over_the_depth(tmp_path):
    runs = [st.run(_weir(pump), str(tmp_path / str(pump)), t_end=3.5, gauge_every=0.05,
                   progress=False) for pump in (False, True)]
    plain, pumped = (r.column("paddle_x")[-1] for r in runs)
    volume = runs[1].column("weir_volume")[-1]
    # 62 l/m pour over by 3.5 s (measured), still pouring, since the pump
    # keeps the level. The pumping paddle has gone 0.21 m further than the
    # plain one, two thirds of volume / depth = 0.31 m: the drift loop (0.5 s)
    # and its two-period filter (2 s) follow a rising volume with a lag. Not
    # pumping gives no difference, the wrong sign or scale (the volume not
    # divided by the depth: 5x) falls outside, and the paddle may not overshoot
    assert volume > 0.04
    assert 0.5 * volume / 0.2 < pumped - plain < 1.05 * volume / 0.2
    bad = _weir(True)
    bad.paddles[0].pump_back = "crest"
    with pytest.raises(ValueError, match="pump_back 'crest' names no overtopping section"):
        bad.build()


@pytest.mark.parametrize("call, message", [
    (lambda s: s.force("nothing"), "no solid named 'nothing'"),
    (lambda s: s.runup("nothing"), "no solid named 'nothing'"),
    (lambda s: s.overtopping(9.0), "outside the tank"),
    (lambda s: s.pressure_sensor(9.0, 0.1), "outside the tank"),
])
def test_bad_structure_measures_are_refused(call, message):
    s = tank()
    call(s)
    with pytest.raises(ValueError, match=message):
        s.build()


def test_a_resumed_run_carries_its_measures_on_exactly(tmp_path):
    from sphtank.runner import Runner

    def scene():
        s = st.Scene(dx=0.02, depth=0.3, name="release")
        s.tank(length=1.2, height=0.5)
        s.fluid_box(0.0, 0.0, 0.3, 0.3)
        s.overtopping(0.5, name="sec")
        s.physics(coefsound=20.0)
        return s

    full = st.run(scene(), str(tmp_path / "full"), t_end=0.4, gauge_every=0.02,
                  progress=False)
    class StopHalfway(Runner):
        # a simulated-time stop, not the wall limit: the full run can finish
        # inside any wall limit on a fast machine
        def _should_stop(self):
            if self.sim.time >= 0.2 - 1e-9:
                self._stop = "halfway"
            return super()._should_stop()

    cut = str(tmp_path / "cut")
    with pytest.raises(st.RunInterrupted):
        StopHalfway(scene().build(), cut, 0.4, gauge_every=0.02, progress=False).run()
    sim, meta = Runner.read_meta(cut)
    assert 0.0 < sim.time < 0.4
    r = Runner(scene().build(), cut, 0.4, gauge_every=0.02, progress=False).run(
        resume=(sim, meta))
    # the section's volume lives in libsph and is put back from the checkpoint
    assert np.array_equal(r.column("sec_volume"), full.column("sec_volume"))
    assert np.array_equal(r.column("sec_q"), full.column("sec_q"))
