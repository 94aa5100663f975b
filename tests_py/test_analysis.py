"""Analysis functions on synthetic signals with known answers."""
import math

import numpy as np
import pytest

from sphtank import analysis, waves


def test_zero_crossing_recovers_height_and_period():
    t = np.arange(0.0, 30.0, 0.001)
    eta = 0.0371 * np.sin(2 * math.pi * t / 1.37 + 0.3) + 0.002
    zc = analysis.zero_crossing(t, eta, t0=2.0, t1=2.0 + 20 * 1.37)  # whole periods
    assert zc["period"] == pytest.approx(1.37, rel=1e-6)
    # sampled at 1 ms the crest is missed by at most (w dt)^2 / 8 relative
    assert zc["height"] == pytest.approx(2 * 0.0371, rel=1e-5)
    assert zc["mean_level"] == pytest.approx(0.002, abs=1e-4)
    with pytest.raises(ValueError, match="at least 3 samples"):
        analysis.zero_crossing(t, eta, t0=100.0)


def test_period_heights_follow_a_growing_wave_and_mark_gaps():
    period, dt = 1.5, 0.001
    t = np.arange(0.0, 10.0 + dt / 2, dt)
    amp = 0.01 * (1.0 + 0.1 * np.floor(t / period))  # steps up each period
    eta = amp * np.sin(2 * math.pi * t / period) - 0.3  # an offset must not matter
    eta[(t >= 4.4) & (t < 6.05)] = np.nan  # all of the fourth period, [4.5, 6), lost
    h = analysis.period_heights(t, eta, 0.0, period)
    # 10 s holds six whole periods (9 s); the seventh is cut by the record's end
    assert h.size == 6
    assert math.isnan(h[3]) and np.isfinite(np.delete(h, 3)).all()
    # sampled at 1 ms the crest is missed by at most (w dt)^2 / 8 relative
    want = 2 * 0.01 * (1.0 + 0.1 * np.arange(6))
    np.testing.assert_allclose(np.delete(h, 3), np.delete(want, 3), rtol=1e-5)
    # a record that ends exactly on a period boundary keeps its last period
    end = t <= 9.0 + dt / 2
    assert analysis.period_heights(t[end], eta[end], 0.0, period).size == 6
    assert analysis.period_heights(t, eta, 20.0, period).size == 0
    with pytest.raises(ValueError, match="period > 0, got 0"):
        analysis.period_heights(t, eta, 0.0, 0.0)


def test_fitted_period_ignores_spikes_and_decay():
    t = np.arange(0.0, 7.0, 0.012)
    eta = 0.02 * np.exp(-0.08 * t) * np.sin(2 * math.pi * t / 1.1818)
    eta[100] += 0.05  # a spike that would add a false zero crossing pair
    assert analysis.fitted_period(t, eta, 1.1) == pytest.approx(1.1818, rel=2e-3)


def _records(xs, ai, ar, period, depth, phase_r=0.7):
    k = waves.wave_number(2 * math.pi / period, depth)
    w = 2 * math.pi / period
    t = np.arange(0.0, 20 * period, period / 97)
    recs = [ai * np.cos(k * x - w * t) + ar * np.cos(k * x + w * t + phase_r) for x in xs]
    return t, recs


def test_goda_suzuki_recovers_amplitudes():
    t, (e1, e2) = _records([3.0, 3.37], 0.045, 0.0123, 1.2, 0.45)
    r = analysis.reflection_goda(t, e1, e2, 3.0, 3.37, 0.45, 1.2)
    assert r["incident_amplitude"] == pytest.approx(0.045, abs=1e-6)
    assert r["reflected_amplitude"] == pytest.approx(0.0123, abs=1e-6)
    assert r["kr"] == pytest.approx(0.0123 / 0.045, abs=1e-6)


def test_mansard_funke_recovers_amplitudes_and_rejects_bad_spacing():
    xs = [3.0, 3.2, 3.5]
    t, recs = _records(xs, 0.04, 0.031, 1.5, 0.45, phase_r=-1.9)
    r = analysis.reflection_mansard_funke(t, recs, xs, 0.45, 1.5)
    assert r["incident_amplitude"] == pytest.approx(0.04, abs=1e-6)
    assert r["reflected_amplitude"] == pytest.approx(0.031, abs=1e-6)
    half = math.pi / waves.wave_number(2 * math.pi / 1.5, 0.45)
    with pytest.raises(ValueError, match="half a wavelength"):
        analysis.reflection_goda(t, recs[0], recs[1], 3.0, 3.0 + half, 0.45, 1.5)
    with pytest.raises(ValueError, match="three or more gauges"):
        analysis.reflection_mansard_funke(t, recs[:2], xs[:2], 0.45, 1.5)


def test_agreement_statistics():
    exp = np.sin(np.linspace(0, 20, 1001))
    same = analysis.agreement(exp, exp)
    assert same == {"Ar": 1.0, "Pd": 0.0, "RMSE": 0.0}
    half = analysis.agreement(0.5 * exp, exp)
    assert half["Ar"] == pytest.approx(0.5) and half["Pd"] == pytest.approx(0.5)
    # a quarter-period shift of a sine: Pd = sqrt(2), Ar = 1
    shifted = analysis.agreement(np.cos(np.linspace(0, 20 * math.pi, 10001)),
                                 np.sin(np.linspace(0, 20 * math.pi, 10001)))
    assert shifted["Pd"] == pytest.approx(math.sqrt(2), rel=1e-3)
    with pytest.raises(ValueError, match="must match"):
        analysis.agreement([1.0, 2.0], [1.0])


def test_linear_elevation_is_the_progressive_wave():
    t = np.array([0.0, 0.3])
    eta = analysis.linear_elevation(t, 0.0, 0.1, 1.2, 0.45)
    assert eta[0] == pytest.approx(0.05)
    assert eta[1] == pytest.approx(0.05 * math.cos(2 * math.pi * 0.3 / 1.2))
