"""Wave signals (irregular, solitary, paddle and surface series) and the
spectral analysis, against exact properties of the signals themselves."""
import math

import numpy as np
import pytest

import sphtank as st
from sphtank import analysis, waves
from sphtank.wavemaker import AbsorbingController, DrivenController, Paddle

DEPTH = 0.45


def sampled(w, fs=20.0, span=None):
    span = span or w.repeat_period()
    t = np.arange(0.0, span, 1.0 / fs)
    return t, w.elevation(t)


@pytest.mark.parametrize("spectrum", ["jonswap", "pm"])
def test_irregular_sea_has_its_hs_and_is_deterministic(spectrum):
    w = st.IrregularWave(0.06, 1.4, spectrum=spectrum, seed=3).setup(DEPTH, waves.G)
    t, eta = sampled(w)
    # over one repeat period every cross term integrates to zero, so the
    # variance is sum a^2 / 2 = (Hs/4)^2 up to the sampling (20 Hz, 14 per Tp)
    assert abs(4.0 * eta.std() / 0.06 - 1.0) < 2e-3
    again = st.IrregularWave(0.06, 1.4, spectrum=spectrum, seed=3).setup(DEPTH, waves.G)
    assert np.array_equal(again.elevation(t), eta)
    other = st.IrregularWave(0.06, 1.4, spectrum=spectrum, seed=4).setup(DEPTH, waves.G)
    assert not np.allclose(other.elevation(t), eta)


def test_spectrum_recovers_hm0_and_tp():
    w = st.IrregularWave(0.06, 1.4, seed=1, n=400).setup(DEPTH, waves.G)
    t, eta = sampled(w)
    sp = analysis.spectrum(t, eta, segment=40.0)
    # Hm0 integrates the same variance (Welch leakage moves it by < 2%); Tp
    # from the S^4-weighted peak, with Welch bins of 0.025 Hz (3.5% of fp)
    assert abs(sp["hm0"] / 0.06 - 1.0) < 0.02
    assert abs(sp["tp"] / 1.4 - 1.0) < 0.04
    # JONSWAP (gamma 3.3): Tm-1,0 ~ 0.9 Tp, Tm02 ~ 0.78 Tp (Goda's tables),
    # checked loosely as orderings
    assert sp["tm02"] < sp["tm01"] < sp["tm_10"] < sp["tp"]


def test_wave_statistics_of_a_jonswap_sea():
    w = st.IrregularWave(0.06, 1.4, seed=2, n=400).setup(DEPTH, waves.G)
    t, eta = sampled(w)
    ws = analysis.wave_statistics(t, eta)
    # a Rayleigh sea has H1/3 = 4.0 sqrt(m0) = Hm0; JONSWAP's breadth makes
    # it 5-10% less (Goda 2000); Hmax of ~200 waves about 1.6-1.9 H1/3
    assert 0.85 < ws["h_third"] / 0.06 < 1.02
    assert 1.3 < ws["h_max"] / ws["h_third"] < 2.2
    assert ws["n_waves"] > 150


def test_incident_and_reflected_separate():
    w = st.IrregularWave(0.05, 1.4, seed=5, n=400).setup(DEPTH, waves.G)
    t = np.arange(0.0, w.repeat_period(), 0.05)
    xs = (3.0, 3.25, 3.6)
    kr = 0.3
    k = np.array([waves.wave_number(om, DEPTH) for om in w.omega])
    recs = []
    for x in xs:  # incident towards +x and a reflection travelling back
        ph_i = np.outer(t, w.omega) - k * x + w.phase
        ph_r = np.outer(t, w.omega) + k * x + w.phase + 0.7
        recs.append(np.cos(ph_i) @ w.amp + kr * (np.cos(ph_r) @ w.amp))
    sep = analysis.incident_reflected(t, recs, xs, DEPTH, f_band=(0.5 / 1.4, 3 / 1.4))
    # exact synthetic data: what remains is the band edges and left-out bins
    assert abs(sep["kr"] - kr) < 0.01
    assert abs(sep["hm0_incident"] / 0.05 - 1.0) < 0.02


def test_solitary_wave_stroke_and_height():
    w = st.SolitaryWave(0.1).setup(DEPTH, waves.G)
    # Goring's stroke sqrt(16 H d / 3) and a crest of height H at the paddle
    assert abs(w.max_stroke() / math.sqrt(16 * 0.1 * DEPTH / 3) - 1.0) < 0.01
    t = np.linspace(0.0, 2 * w.t0, 2001)
    assert abs(w.elevation(t).max() / 0.1 - 1.0) < 1e-3
    assert np.all(w.velocity(t) >= 0.0)
    with pytest.warns(st.SteepWaveWarning):
        Paddle("piston", 0.0, 0.0, 0.8, DEPTH, wave=st.SolitaryWave(0.4))


def test_paddle_series_from_csv(tmp_path):
    path = tmp_path / "paddle.csv"
    path.write_text("t [s],x [m]\n0,0\n1,0.02\n2,0.0\n")
    p = st.PaddleSeries.from_csv(str(path))
    assert p.displacement(0.5) == pytest.approx(0.01)
    assert p.velocity(np.array([0.5, 1.5])).tolist() == pytest.approx([0.02, -0.02])
    with pytest.raises(ValueError, match="must increase"):
        st.PaddleSeries([0, 1, 1], [0, 1, 2])
    with pytest.raises(ValueError, match="non-finite"):
        st.PaddleSeries([0, 1], [0, float("nan")])


def test_surface_series_reproduces_its_target():
    w = st.IrregularWave(0.04, 1.2, seed=7, n=100).setup(DEPTH, waves.G)
    t = np.arange(0.0, w.repeat_period(), 0.05)
    target = w.elevation(t)
    ss = st.SurfaceSeries(t, target, f_min=0.2, f_max=4.0).setup(DEPTH, waves.G)
    # band-limited and periodic over the record: the FFT components rebuild it
    assert np.max(np.abs(ss.elevation(t) - target)) < 1e-3 * 0.04


@pytest.mark.parametrize("wave", [
    st.IrregularWave(0.06, 1.4, seed=1), st.SolitaryWave(0.05),
    st.PaddleSeries([0.0, 1.0, 2.0, 3.0], [0.0, 0.05, 0.02, 0.0]),
    st.RegularWave(0.05, 1.4, order=2)], ids=lambda w: type(w).__name__)
def test_driven_paddle_follows_its_displacement(wave):
    p = Paddle("piston", 0.0, 0.0, 0.8, DEPTH, wave=wave)
    c = DrivenController(p)
    x, t, dt = 0.0, 0.0, 2e-3
    for _ in range(2000):
        x += c.command(t, x, 0.0, dt) * dt
        t += dt
        # the step's velocity lands the paddle on the target exactly
        assert x == pytest.approx(float(p.signal.displacement(t, p.ramp)[0]), abs=1e-12)


@pytest.mark.parametrize("bad, message", [
    (dict(hs=-1, tp=1.4), "hs"), (dict(hs=0.05, tp=1.4, spectrum="x"), "spectrum 'x'"),
    (dict(hs=0.05, tp=1.4, f_min=2.0, f_max=1.0), "f_max"),
    (dict(hs=0.05, tp=1.4, gamma=0.5), "gamma"),
])
def test_bad_irregular_values_are_named(bad, message):
    with pytest.raises(ValueError, match=message):
        st.IrregularWave(**bad)


def test_signals_need_a_piston():
    with pytest.raises(ValueError, match="made by a piston"):
        Paddle("flap", 0.0, 0.0, 0.8, DEPTH, wave=st.IrregularWave(0.05, 1.4))
    with pytest.raises(ValueError, match="needs a target elevation"):
        Paddle("piston", 0.0, 0.0, 0.8, DEPTH, wave=st.SolitaryWave(0.05), absorbing=True)


def test_focused_wave_focuses_in_linear_theory():
    w = st.FocusedWave(0.03, 1.0, x_focus=2.0, t_focus=6.0).setup(0.3, waves.G)
    k = w.kh / w.depth

    def eta(x, t):  # every component carried from the paddle to x by its own k
        return np.cos(np.outer(t, w.omega) - k * x + w.phase) @ w.amp
    t = np.arange(0.0, 12.0, 0.005)
    at_focus = eta(2.0, t)
    assert t[np.argmax(at_focus)] == pytest.approx(6.0, abs=0.005)
    assert at_focus.max() == pytest.approx(0.03, rel=1e-9)  # the amplitudes add up to a
    # a metre earlier the group is still spread out (0.84 a there)
    assert eta(1.0, t).max() < 0.9 * 0.03
    # the paddle starts nearly at rest: the crests are far from lined up at t = 0
    assert abs(w.displacement(np.array([0.0]))[0]) < 0.1 * w.max_stroke()


def test_focused_wave_in_the_flume_crests_at_its_focus(tmp_path):
    fw = st.FocusedWave(0.03, 1.0, x_focus=2.0, t_focus=6.0)
    s = st.Scene(dx=0.025, depth=0.3, name="focus")
    s.tank(length=4.0, height=0.6)
    s.piston(wave=fw)
    s.fill()
    s.damping_zone(2.8, 4.0)
    s.gauge(2.0)
    r = st.run(s, str(tmp_path), 7.0, progress=False, gauge_every=0.01)
    eta = r.column("eta_x2.00")
    i = int(np.nanargmax(eta))
    # measured: 0.0280 m (-6.7%) at t = 6.000 s with 1.2 spacings in the
    # amplitude; 15% for the coarse crest, two samples for the time
    assert eta[i] == pytest.approx(0.03, rel=0.15)
    assert r.t[i] == pytest.approx(6.0, abs=0.02)


def test_bad_focused_values_are_named():
    with pytest.raises(ValueError, match="more than half the signal's repeat period"):
        st.FocusedWave(0.03, 1.0, x_focus=2.0, t_focus=60.0)
    with pytest.raises(ValueError, match="x_focus"):
        st.FocusedWave(0.03, 1.0, x_focus=-1.0, t_focus=5.0)
    with pytest.warns(st.SteepWaveWarning, match="break before its focus"):
        Paddle("piston", 0.0, 0.0, 0.8, DEPTH, wave=st.FocusedWave(0.3, 1.0, 2.0, 6.0))


def test_stokes_second_harmonic_and_madsen_stroke_limits():
    H, T = 0.02, 0.6  # deep: kh = 5.0 at 0.45 m
    k = waves.wave_number(2 * math.pi / T, DEPTH)
    # deep water: a2 -> k a^2 / 2 (cosh (2 + cosh 2kh) / sinh^3 -> 2, to e^-2kh)
    assert waves.stokes_second_harmonic(H, T, DEPTH) == pytest.approx(k * H ** 2 / 8, rel=1e-3)
    H, T, d = 0.01, 20.0, 0.2  # shallow: kh = 0.045
    k = waves.wave_number(2 * math.pi / T, d)
    kh = k * d
    # shallow water: a2 -> 3 H^2 / (16 k^2 h^3), to O(kh^2) = 0.2%
    assert waves.stokes_second_harmonic(H, T, d) == \
        pytest.approx(3 * H ** 2 / (16 * k ** 2 * d ** 3), rel=5e-3)
    # Madsen's stroke in shallow water, where m1 -> kh: H^2/(32 h) (3/kh^3 - 2/kh);
    # its first term alone moves the water as the bound harmonic does:
    # X2 * 2kh (the shallow piston transfer at 2k) = a2
    x2 = waves.madsen_second_harmonic_stroke(H, T, d)
    assert x2 == pytest.approx(H ** 2 / (32 * d) * (3 / kh ** 3 - 2 / kh), rel=5e-3)
    assert H ** 2 / (32 * d) * 3 / kh ** 3 * 2 * kh == \
        pytest.approx(waves.stokes_second_harmonic(H, T, d), rel=5e-3)


def test_second_order_regular_wave_moves_the_piston_with_two_harmonics():
    w = st.RegularWave(0.05, 2.0, order=2)
    p = Paddle("piston", 0.0, 0.0, 0.6, 0.3, wave=w)
    x2 = waves.madsen_second_harmonic_stroke(0.05, 2.0, 0.3)
    s = 0.025 / waves.piston_transfer(waves.wave_number(math.pi, 0.3) * 0.3)
    t = np.linspace(p.ramp, p.ramp + 4.0, 401)  # after the ramp
    omega = math.pi
    assert np.allclose(p.signal.displacement(t, p.ramp),
                       s * np.sin(omega * t) + x2 * np.sin(2 * omega * t), atol=1e-12)
    a2 = waves.stokes_second_harmonic(0.05, 2.0, 0.3)
    assert np.allclose(p.signal.elevation(t, p.ramp),
                       0.025 * np.cos(omega * t) + a2 * np.cos(2 * omega * t), atol=1e-12)
    assert p.describe()["wave"]["order"] == 2
    # order 1 stays the prescribed sinusoid libsph moves by itself
    assert Paddle("piston", 0.0, 0.0, 0.6, 0.3, wave=st.RegularWave(0.05, 2.0)).motion()[0] == \
        "piston"


def test_second_order_refusals_and_warnings():
    with pytest.raises(ValueError, match="order 3 must be 1 or 2"):
        st.RegularWave(0.05, 2.0, order=3)
    with pytest.raises(ValueError, match="flap's second-order motion is not implemented"):
        Paddle("flap", 0.0, 0.0, 0.6, 0.3, wave=st.RegularWave(0.05, 2.0, order=2))
    # at Ursell 40 the bound harmonic passes a quarter of the first: outside Stokes theory
    with pytest.warns(st.SteepWaveWarning, match="outside Stokes theory"):
        Paddle("piston", 0.0, 0.0, 0.6, 0.3, wave=st.RegularWave(0.05, 3.0, order=2))


def test_harmonics_recovers_each_amplitude():
    t = np.arange(0.0, 20.0, 0.01)
    eta = 0.02 * np.cos(math.pi * t - 0.3) + 0.004 * np.cos(2 * math.pi * t + 1.0) + 0.001
    z = analysis.harmonics(t, eta, 2.0, 3)
    # exact sinusoids over whole periods: least squares recovers them to rounding
    assert abs(z[0]) == pytest.approx(0.02, abs=1e-9)
    assert np.angle(z[0]) == pytest.approx(-0.3, abs=1e-7)
    assert abs(z[1]) == pytest.approx(0.004, abs=1e-9)
    assert abs(z[2]) < 1e-9


def test_absorbing_target_gives_each_component_its_own_evanescent_term():
    # a second-order wave has two components whose D differ; the elevation an
    # absorbing piston expects at its face is the progressive one plus
    # D(w) X1 + D(2w) X2 (Eq. 26 per component), and only the paddle's
    # departure from its own motion takes D at the peak frequency
    p = Paddle("piston", 0.0, 0.0, 0.6, 0.3, wave=st.RegularWave(0.05, 2.0, order=2),
               absorbing=True, drift_time=0.0)
    c = AbsorbingController(p)
    omega = math.pi
    d1, d2 = (waves.evanescent_sum(w, 0.3) for w in (omega, 2 * omega))
    assert abs(d2) > 2 * abs(d1)  # the distinction matters
    x1 = 0.025 / waves.piston_transfer(waves.wave_number(omega, 0.3) * 0.3)
    x2 = waves.madsen_second_harmonic_stroke(0.05, 2.0, 0.3)
    for t in np.linspace(p.ramp + 0.1, p.ramp + 3.0, 7):
        s1, s2 = x1 * math.sin(omega * t), x2 * math.sin(2 * omega * t)
        eta = float(p.signal.elevation(t, p.ramp)[0])
        expected, u_t = c.target(t, s1 + s2)
        assert expected == pytest.approx(eta + d1 * s1 + d2 * s2, abs=1e-12)
        assert c.target(t, s1 + s2 + 0.01)[0] == pytest.approx(expected + p.d * 0.01, abs=1e-12)
        # a face that reads what is expected leaves the plain velocity (no drift term)
        assert c.command(t, s1 + s2, expected, 1e-4) == pytest.approx(u_t, abs=1e-12)


def test_calibration_corrects_each_component_by_what_the_flume_made():
    w = st.IrregularWave(0.06, 1.4, n=300, seed=2)
    f = np.linspace(0.2, 5.0, 2000)
    # a flume that made the target exactly leaves the sea as it was
    same = w.calibrated(f, w.density(f))
    assert np.allclose(same.amp, w.amp, rtol=1e-12)
    # one that made 64% of the energy everywhere needs 1.25 times the amplitudes
    low = w.calibrated(f, 0.64 * w.density(f))
    assert np.allclose(low.amp / w.amp, 1.25, rtol=1e-9)
    assert np.array_equal(low.phase, w.phase) and np.array_equal(w.amp, st.IrregularWave(
        0.06, 1.4, n=300, seed=2).amp)  # the original is left as it was
    # the target stays the same sea; a second pass multiplies the gains
    assert np.allclose(low.density(f), w.density(f))
    twice = low.calibrated(f, 0.64 * w.density(f))
    assert np.allclose(twice.calibration_gain, 1.5625, rtol=1e-9)
    # gains are bounded: nearly nothing made asks for at most 2
    assert np.allclose(w.calibrated(f, 1e-6 * w.density(f)).calibration_gain, 2.0)
    # a set-up wave's paddle motion follows the new amplitudes
    ws = st.IrregularWave(0.06, 1.4, n=300, seed=2).setup(DEPTH, waves.G)
    wl = ws.calibrated(f, 0.64 * w.density(f))
    assert np.allclose(wl.stroke_amp, 1.25 * ws.stroke_amp, rtol=1e-9)
    assert wl.describe()["calibration_gain"]["max"] == pytest.approx(1.25)


def test_bad_calibration_input_is_named():
    w = st.IrregularWave(0.06, 1.4)
    f = np.linspace(0.2, 5.0, 100)
    with pytest.raises(ValueError, match="same length"):
        w.calibrated(f, f[:-1])
    with pytest.raises(ValueError, match="must bracket 1"):
        w.calibrated(f, w.density(f), limits=(1.2, 2.0))
    with pytest.raises(ValueError, match="fewer than 8 frequencies"):
        w.calibrated(np.linspace(10, 20, 100), np.ones(100))
