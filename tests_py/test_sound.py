"""coefsound="auto": the speed of sound follows from the fastest flow the
scene is expected to make, so that it runs below Mach 0.1; the expected
speeds are the formulas of sphtank.sound, checked here against them."""
import json
import math

import pytest

import sphtank as st

G = 9.81


def flume(absorbing=True, **physics):
    s = st.Scene(dx=0.05, depth=0.4)
    s.tank(length=4.0, height=0.8)
    s.piston(wave=st.RegularWave(0.05, 1.5), absorbing=absorbing)
    s.fill()
    return s.physics(**physics)


def celerity():
    return (2 * math.pi / 1.5) / st.waves.wave_number(2 * math.pi / 1.5, 0.4)


def at_mach_0_1(speed):
    return math.ceil(2 * speed / (0.1 * math.sqrt(G * 0.4))) / 2


def test_calm_waves_keep_the_floor_of_ten():
    # orbital speed ~0.3 m/s is far below 0.1 sqrt(g d) x 10 = 2 m/s
    b = flume().build()
    assert b.config["coefsound"] == 10.0
    assert "least" in b.sound["reason"] and "orbital" in b.sound["reason"]


def test_a_dam_break_gets_its_front_speed_at_mach_0_1():
    # a column a on a dry bed: front 2 sqrt(g a) = Mach 0.1 of c0 = coefsound
    # sqrt(g a) with the scene's depth a: coefsound 20
    s = st.Scene(dx=0.02, depth=0.3)
    s.tank(length=1.2, height=0.6)
    s.fluid_box(0.0, 0.0, 0.3, 0.3)
    b = s.build()
    assert b.config["coefsound"] == 20.0
    assert "falls 0.3 m" in b.sound["reason"]


def test_a_wave_on_a_beach_gets_what_its_jet_throws_off_the_slope():
    # the jet lands on the face: 3.6 celerities (3.3 measured at dx 0.008 m
    # in the seawall), above the breaking crest's 1.8
    s = flume()
    s.solid([(2.0, 0.0), (4.0, 0.6), (4.0, 0.0)], name="beach")
    b = s.build()
    assert "sloping face of solid 'beach'" in b.sound["reason"]
    assert "throws particles off" in b.sound["reason"]
    assert b.config["coefsound"] == pytest.approx(at_mach_0_1(3.6 * celerity()))


def test_a_wave_over_a_submerged_crest_gets_its_breaking_crest_only():
    # it breaks over the crest and lands on water, not on a face
    s = flume()
    s.solid([(2.0, 0.0), (2.2, 0.37), (2.6, 0.37), (2.8, 0.0)], name="reef")
    b = s.build()
    assert "submerged crest of solid 'reef'" in b.sound["reason"]
    assert b.config["coefsound"] == pytest.approx(at_mach_0_1(1.8 * celerity()))
    assert b.config["coefsound"] > 10.0
    # a breaking wave is counted by its jet alone, not also as a wave at a wall
    assert not any("orbital" in f["flow"] for f in b.sound["expected_flows"])


def test_a_paddle_that_does_not_absorb_in_a_closed_tank_gets_the_collapse():
    # nothing takes the energy out: the standing wave grows until it
    # collapses, with splashes at 3 celerities (measured up to 2.9)
    b = flume(absorbing=False).build()
    assert "grows until it collapses" in b.sound["reason"]
    assert b.config["coefsound"] == pytest.approx(at_mach_0_1(3.0 * celerity()))
    # a damping zone takes it out again
    s = flume(absorbing=False)
    s.damping_zone(3.0, 4.0)
    assert s.build().config["coefsound"] == 10.0


def test_a_vertical_wall_is_not_a_beach():
    s = flume()
    s.solid([(3.5, 0.0), (3.5, 0.8), (4.0, 0.8), (4.0, 0.0)], name="wall")
    assert flume().build().config["coefsound"] == s.build().config["coefsound"] == 10.0


def test_a_dry_lee_below_the_crest_counts_the_fall_with_the_jet():
    # dike crest 0.1 m above the level, the lee falls to the bed: the water
    # that overtops can drop from the wave's crest to the bed behind, and it
    # arrives as the jet of a wave breaking on the dike's face, so the jet's
    # speed and the dam-break front of the drop add in energy
    s = st.Scene(dx=0.02, depth=0.3)
    s.tank(length=3.0, height=0.7)
    s.piston(wave=st.RegularWave(0.1, 1.5))
    s.solid([(1.8, 0.0), (2.4, 0.4), (2.6, 0.4), (2.8, 0.0)], name="dike")
    s.fill(x1=2.4)
    b = s.build()
    # the jet's landing on the dike's face is faster still; the fall is the next
    flows = b.sound["expected_flows"]
    assert "throws particles off" in flows[0]["flow"]
    assert b.config["coefsound"] == at_mach_0_1(flows[0]["m_per_s"] * math.sqrt(0.4 / 0.3))
    lee = flows[1]
    assert "onto dry ground" in lee["flow"]
    drop = float(lee["flow"].split("falls ")[1].split(" m")[0])
    assert drop == pytest.approx(0.3 + 0.1, abs=0.03)  # level + H - bed (ground near x1)
    omega = 2 * math.pi / 1.5
    jet = 1.8 * omega / st.waves.wave_number(omega, 0.3)
    assert "breaking jet" in lee["flow"]
    assert lee["m_per_s"] == pytest.approx(math.hypot(jet, 2 * math.sqrt(G * drop)),
                                           rel=2e-3)  # the drop is read back to 3 digits


def test_an_initial_velocity_counts_twice_and_still_water_lists_no_other_flow():
    s = st.Scene(dx=0.05, depth=0.4)
    s.tank(length=2.0, height=0.8)
    s.fill()
    flows = s.build().sound["expected_flows"]
    assert [f["flow"] for f in flows] == ["still water"]
    s.initial_velocity(lambda x, z: (0.0 * x + 1.5, 0.0 * z))
    b = s.build()
    assert "twice the largest initial velocity, 3 m/s" in b.sound["reason"]
    assert b.config["coefsound"] == at_mach_0_1(3.0)


def test_a_number_is_kept_and_a_bad_value_refused():
    b = flume(coefsound=12.5).build()
    assert b.config["coefsound"] == 12.5 and b.sound["reason"] == "set by the scene"
    # the flows the rule would have weighed are still reported, for comparison
    assert "orbital speed" in b.sound["expected_flows"][0]["flow"]
    with pytest.raises(ValueError, match="coefsound 'fast' must be a number"):
        flume(coefsound="fast")


def test_run_json_reports_the_choice(tmp_path):
    s = st.Scene(dx=0.05, depth=0.2)
    s.tank(length=0.6, height=0.4)
    s.fill()
    st.run(s, str(tmp_path), 0.01, progress=False)
    with open(tmp_path / "run.json") as fh:
        info = json.load(fh)
    sos = info["speed_of_sound"]
    assert sos["coefsound"] == 10.0 == info["config"]["coefsound"]
    assert sos["c0_m_per_s"] == pytest.approx(10.0 * math.sqrt(G * 0.2))
    assert "still water" in sos["reason"]
