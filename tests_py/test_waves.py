"""Wave theory wrappers, the absorbing paddle of Eq. 26 (without reflection it is the plain piston) and the broadband absorber."""
import math

import numpy as np
import pytest

import sphtank as st
from sphtank import waves
from sphtank.wavemaker import AbsorbingController, Paddle, RegularWave


def test_wrappers_match_their_equations():
    omega, h = 2 * math.pi / 1.2, 0.45
    k = waves.wave_number(omega, h)
    assert omega ** 2 == pytest.approx(9.81 * k * math.tanh(k * h), rel=1e-13)
    kn = waves.evanescent_wave_numbers(omega, h, 5)
    assert np.all(np.isclose(omega ** 2, -9.81 * kn * np.tan(kn * h), rtol=1e-8))
    cn = waves.evanescent_coefficients(omega, h, 3)
    assert np.all(cn < 0)
    assert waves.evanescent_sum(omega, h) == pytest.approx(-0.17479314435115278, rel=1e-12)
    assert waves.piston_transfer(1e-4) == pytest.approx(1e-4, rel=1e-6)  # shallow: kh
    assert waves.piston_transfer(30.0) == pytest.approx(2.0, rel=1e-12)  # deep: 2
    assert waves.flap_transfer(1e-4) == pytest.approx(0.5e-4, rel=1e-6)


def test_bad_wave_arguments_raise():
    with pytest.raises(st.SphInvalidError, match="omega 0 must be"):
        waves.wave_number(0.0, 0.45)
    with pytest.raises(st.SphInvalidError, match="depth -1"):
        waves.evanescent_sum(5.0, -1.0)
    with pytest.raises(ValueError, match="wave height -0.1"):
        RegularWave(-0.1, 1.0)


def test_absorbing_formula_without_reflection_is_the_plain_piston():
    """With eta_m = A C0 cos(wt) + D A sin(wt) (no reflection), Eq. 26 gives
    the plain piston velocity A w cos(wt)."""
    wave = RegularWave(0.08, 1.5)
    p = Paddle("piston", 0.0, 0.0, 0.8, 0.45, wave, absorbing=True, drift_time=0.0,
               ramp_periods=0.0)
    c = AbsorbingController(p)
    A, w, C0, D = p.stroke, wave.omega, p.c0, p.d
    assert A == pytest.approx(0.04 / C0)
    for t in np.linspace(0.137, 7.3, 23):
        X = A * math.sin(w * t)
        eta_m = A * C0 * math.cos(w * t) + D * A * math.sin(w * t)
        u = c.command(t, X, eta_m, 1e-4)
        assert u == pytest.approx(A * w * math.cos(w * t), abs=1e-14)


def test_pump_back_moves_the_neutral_position_and_makes_the_same_waves_about_it():
    """With pump_back the drift term steers the paddle's mean to the
    neutral position it is given, and about that position Eq. 26 commands
    exactly what it commands about zero (the waves do not see the shift)."""
    wave = RegularWave(0.08, 1.5)
    p = Paddle("piston", 0.0, 0.0, 0.8, 0.45, wave, absorbing=True, pump_back="crest")
    c, ref = AbsorbingController(p), AbsorbingController(p)
    for t in np.linspace(0.137, 7.3, 23):
        u0 = ref.command(t, 0.01, 0.003, 1e-4)
        assert c.command(t, 0.01 + 0.25, 0.003, 1e-4, neutral=0.25) == pytest.approx(u0, abs=1e-12)
    # no waves measured: the mean walks to the neutral position and stays
    # (the drift time is 4.5 s; 60 s are 13 of them, so e^-13 of the start is left)
    c = AbsorbingController(Paddle("piston", 0.0, 0.0, 0.8, 0.45, RegularWave(1e-9, 1.5),
                                   absorbing=True, pump_back="crest"))
    x, dt = 0.0, 1e-3
    for n in range(60000):
        x += dt * c.command(n * dt, x, 0.0, dt, neutral=0.05)
    assert x == pytest.approx(0.05, abs=1e-4)
    with pytest.raises(ValueError, match="only an absorbing piston pumps back"):
        Paddle("piston", 0.0, 0.0, 0.8, 0.45, wave, pump_back="crest")
    with pytest.raises(ValueError, match="drift_time must not be 0"):
        Paddle("piston", 0.0, 0.0, 0.8, 0.45, wave, absorbing=True, pump_back="crest",
               drift_time=0.0)


def test_absorbing_gain_choices():
    wave = RegularWave(0.08, 1.5)
    exact = AbsorbingController(Paddle("piston", 0, 0, 0.8, 0.45, wave, absorbing=True))
    long_ = AbsorbingController(Paddle("piston", 0, 0, 0.8, 0.45, wave, absorbing=True,
                                       gain="long_wave"))
    assert exact.gain == pytest.approx(wave.omega / exact.p.c0)
    assert long_.gain == pytest.approx(math.sqrt(9.81 / 0.45))
    with pytest.raises(ValueError, match="gain 'fast'"):
        Paddle("piston", 0, 0, 0.8, 0.45, wave, absorbing=True, gain="fast")
    with pytest.raises(ValueError, match="only pistons can absorb"):
        Paddle("flap", 0, 0, 0.8, 0.45, wave, absorbing=True)


def test_broadband_gain_follows_the_exact_gain_over_the_band():
    from sphtank.wavemaker import BroadbandGain
    fp = 1 / 1.4
    bb = BroadbandGain(0.45, 9.81, 0.5 * fp, 3 * fp, fp)
    f = np.geomspace(0.5 * fp, 3 * fp, 50)
    kr = bb.reflection(f)
    om = 2 * math.pi * f
    exact = bb.exact(om)
    # what a constant gain leaves: |1 - r| / |1 + r| with r = gain / exact
    long_wave = np.abs(1 - math.sqrt(9.81 / 0.45) / exact) / (1 + math.sqrt(9.81 / 0.45) / exact)
    at_fp = np.abs(1 - bb.exact(2 * math.pi * fp)[0] / exact) / (1 + bb.exact(2 * math.pi * fp)[0] / exact)
    # on this log-spaced grid: mean 0.029 against 0.065 (long-wave) and 0.055
    # (exact at fp); largest 0.050 (at 3 fp) against 0.18 and 0.25
    assert kr.mean() < 0.6 * min(long_wave.mean(), at_fp.mean())
    assert kr.max() < 0.5 * min(long_wave.max(), at_fp.max())
    # bounded above the band, so that the face gauge's noise is not amplified
    high = 2 * math.pi * np.geomspace(3 * fp, 100 * fp, 30)
    assert np.abs(bb.response(high)).max() < 1.6 * bb.exact(2 * math.pi * 3 * fp)[0]
    # long waves (set-down, drift) get the long-wave gain exactly
    assert abs(bb.response(0.0)[0] - math.sqrt(9.81 / 0.45)) < 1e-12
    # the fit is the same every time (fixed starts)
    again = BroadbandGain(0.45, 9.81, 0.5 * fp, 3 * fp, fp)
    assert np.array_equal(again.params, bb.params)


def test_broadband_gain_in_time_has_its_frequency_response():
    from sphtank import analysis
    from sphtank.wavemaker import BroadbandGain
    fp = 1 / 1.4
    bb = BroadbandGain(0.45, 9.81, 0.5 * fp, 3 * fp, fp)
    om = 2 * math.pi * fp * 1.3
    # uneven steps, as a CFL run takes them
    dt = 1e-3 * (1 + 0.3 * np.sin(np.arange(60000) * 0.37))
    t = np.concatenate([[0.0], np.cumsum(dt)])
    y = np.array([bb.output(math.cos(om * ti), ti) for ti in t])
    z = analysis.harmonic_fit(t, y, 2 * math.pi / om, t0=30.0)[0]
    want = bb.response(om)[0]
    # the trapezoidal rule's error is of order (w dt)^2 / 12 for the fastest of
    # the filter's poles w (up to 50 fp): 5e-4 at these steps (measured 1.3e-4)
    assert abs(z / want - 1) < 5e-4
