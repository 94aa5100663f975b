"""Analysis of gauge records: zero-crossing height and period, reflection
coefficients (Goda & Suzuki 1976, Mansard & Funke 1980), the paper's
agreement statistics (Eq. 28-29) and linear theory for comparison; the
spectral analysis of irregular seas is in spectral.py and re-exported here."""
import math

import numpy as np

from . import waves
from .spectral import incident_reflected, spectrum, wave_statistics  # noqa: F401


def _window(t, eta, t0, t1):
    t = np.asarray(t, dtype=float)
    eta = np.asarray(eta, dtype=float)
    keep = np.isfinite(eta) & (t >= (-np.inf if t0 is None else t0)) & \
        (t <= (np.inf if t1 is None else t1))
    return t[keep], eta[keep]


def zero_crossing(t, eta, t0=None, t1=None):
    """Zero up-crossing analysis of eta(t) over [t0, t1] about its mean.

    Returns a dict with the mean wave height and period, the individual
    heights and periods, and the number of complete waves."""
    t, eta = _window(t, eta, t0, t1)
    if t.size < 3:
        raise ValueError(f"zero_crossing needs at least 3 samples in the window, got {t.size}")
    e = eta - eta.mean()
    up = np.nonzero((e[:-1] < 0.0) & (e[1:] >= 0.0))[0]
    # crossing times by linear interpolation
    tc = t[up] - e[up] * (t[up + 1] - t[up]) / (e[up + 1] - e[up])
    heights, periods = [], []
    for a, b, ia, ib in zip(tc[:-1], tc[1:], up[:-1], up[1:]):
        seg = e[ia + 1:ib + 1]
        heights.append(float(seg.max() - seg.min()))
        periods.append(float(b - a))
    n = len(heights)
    return {
        "height": float(np.mean(heights)) if n else float("nan"),
        "period": float(np.mean(periods)) if n else float("nan"),
        "heights": heights,
        "periods": periods,
        "n_waves": n,
        "mean_level": float(eta.mean()),
    }


def period_heights(t, eta, t0, period):
    """Crest-to-trough height of eta in each whole period [t0 + k T, t0 +
    (k + 1) T) that the record covers; NaN for a period without a finite
    sample. Unlike zero_crossing it needs no crossings, so it also measures
    a standing-wave node or a wave train still growing."""
    if not period > 0.0:
        raise ValueError(f"period_heights needs a period > 0, got {period}")
    t = np.asarray(t, dtype=float)
    eta = np.asarray(eta, dtype=float)
    out = []
    k = 0
    # the tolerance keeps a last period that ends on the last sample
    while t.size and t0 + (k + 1) * period <= t[-1] + 1e-9:
        w = (t >= t0 + k * period) & (t < t0 + (k + 1) * period) & np.isfinite(eta)
        out.append(float(eta[w].max() - eta[w].min()) if np.any(w) else math.nan)
        k += 1
    return np.array(out)


def fitted_period(t, eta, guess, t0=None, t1=None, span=0.3):
    """Period of the sinusoid c + a cos(wt) + b sin(wt) that fits eta best
    (least squares), searched within +-span of guess: robust against the
    spikes and high modes that upset zero crossings of short records."""
    tw, ew = _window(t, eta, t0, t1)
    if tw.size < 8:
        raise ValueError(f"fitted_period needs at least 8 samples, got {tw.size}")

    def misfit(period):
        w = 2.0 * math.pi / period
        a = np.column_stack([np.cos(w * tw), np.sin(w * tw), np.ones_like(tw)])
        sol, *_ = np.linalg.lstsq(a, ew, rcond=None)
        return float(np.sum((a @ sol - ew) ** 2))

    grid = np.linspace(guess * (1 - span), guess * (1 + span), 241)
    best = grid[int(np.argmin([misfit(p) for p in grid]))]
    lo, hi = best - (grid[1] - grid[0]), best + (grid[1] - grid[0])
    for _ in range(60):  # golden-section refinement
        m1, m2 = hi - 0.618 * (hi - lo), lo + 0.618 * (hi - lo)
        if misfit(m1) < misfit(m2):
            hi = m2
        else:
            lo = m1
    return 0.5 * (lo + hi)


def harmonic_fit(t, eta, period, t0=None, t1=None):
    """Least-squares fit eta = c + Re(Z exp(i omega t)); returns (Z, c)."""
    t, eta = _window(t, eta, t0, t1)
    w = 2.0 * math.pi / period
    a = np.column_stack([np.cos(w * t), -np.sin(w * t), np.ones_like(t)])
    sol, *_ = np.linalg.lstsq(a, eta, rcond=None)
    return complex(sol[0], sol[1]), float(sol[2])


def _split(zs, xs, k):
    """Least-squares incident and reflected complex amplitudes from complex
    gauge amplitudes zs at positions xs: Z_j = A_I e^{-i k x_j} + A_R e^{i k x_j}."""
    xs = np.asarray(xs, dtype=float) - xs[0]
    m = np.column_stack([np.exp(-1j * k * xs), np.exp(1j * k * xs)])
    (ai, ar), *_ = np.linalg.lstsq(m, np.asarray(zs), rcond=None)
    return ai, ar


def _reflection(t, records, xs, depth, period, t0, t1, g, min_sin):
    k = waves.wave_number(2.0 * math.pi / period, depth, g)
    xs = np.asarray(xs, dtype=float)
    for i in range(len(xs)):
        for j in range(i + 1, len(xs)):
            if abs(math.sin(k * (xs[j] - xs[i]))) < min_sin:
                raise ValueError(
                    f"gauges at x = {xs[i]:g} and {xs[j]:g} m are {xs[j] - xs[i]:g} m apart, "
                    f"close to a multiple of half a wavelength ({math.pi / k:.3f} m): "
                    "the reflection analysis is singular there")
    zs = [harmonic_fit(t, e, period, t0, t1)[0] for e in records]
    ai, ar = _split(zs, xs, k)
    return {"incident_amplitude": abs(ai), "reflected_amplitude": abs(ar),
            "kr": abs(ar) / abs(ai), "wave_number": k}


def reflection_goda(t, eta1, eta2, x1, x2, depth, period, t0=None, t1=None, g=waves.G):
    """Goda & Suzuki (1976) two-gauge separation of incident and reflected
    regular waves of the given period; the waves travel towards +x."""
    return _reflection(t, [eta1, eta2], [x1, x2], depth, period, t0, t1, g, 0.1)


def reflection_mansard_funke(t, records, xs, depth, period, t0=None, t1=None, g=waves.G):
    """Mansard & Funke (1980) least-squares separation from three (or more)
    gauges; more robust than two gauges against noise and gauge spacing."""
    if len(records) < 3 or len(records) != len(xs):
        raise ValueError(f"Mansard & Funke needs three or more gauges, got {len(records)}")
    return _reflection(t, records, xs, depth, period, t0, t1, g, 0.05)


def agreement(num, exp):
    """The paper's Ar and Pd (Eq. 28-29) and the RMSE of a numerical series
    against a reference on the same samples."""
    num = np.asarray(num, dtype=float)
    exp = np.asarray(exp, dtype=float)
    if num.shape != exp.shape or num.size == 0:
        raise ValueError(f"series of shapes {num.shape} and {exp.shape} must match and be non-empty")
    den = float(np.sum(exp ** 2))
    if den == 0.0:
        raise ValueError("the reference series is identically zero")
    return {"Ar": math.sqrt(float(np.sum(num ** 2)) / den),
            "Pd": math.sqrt(float(np.sum((num - exp) ** 2)) / den),
            "RMSE": math.sqrt(float(np.mean((num - exp) ** 2)))}


def linear_elevation(t, x, height, period, depth, x0=0.0, g=waves.G):
    """Elevation of a linear progressive wave of a piston at x0 (Eq. 20
    without the evanescent modes): (H/2) cos(k (x - x0) - omega t)."""
    w = 2.0 * math.pi / period
    k = waves.wave_number(w, depth, g)
    return 0.5 * height * np.cos(k * (x - x0) - w * np.asarray(t, dtype=float))
