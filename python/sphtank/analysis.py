"""Analysis of gauge records: zero-crossing height and period, reflection
coefficients (Goda & Suzuki 1976, Mansard & Funke 1980), the paper's
agreement statistics (Eq. 28-29) and linear theory for comparison; the
spectral analysis of irregular seas is in spectral.py and re-exported here."""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike

from . import waves
from .spectral import incident_reflected, spectrum, wave_statistics  # noqa: F401


def _window(t, eta, t0, t1):
    t = np.asarray(t, dtype=float)
    eta = np.asarray(eta, dtype=float)
    keep = np.isfinite(eta) & (t >= (-np.inf if t0 is None else t0)) & \
        (t <= (np.inf if t1 is None else t1))
    return t[keep], eta[keep]


def zero_crossing(t: ArrayLike, eta: ArrayLike, t0: float | None = None,
                  t1: float | None = None) -> dict:
    """Zero up-crossing analysis of a record about its mean.

    Parameters
    ----------
    t, eta : array_like
        Sample times [s] and elevations [m]; non-finite elevations are skipped.
    t0, t1 : float, optional
        The window analysed [s]; the whole record by default.

    Returns
    -------
    dict
        ``height`` and ``period`` (means over the complete waves), ``heights``
        and ``periods`` (one per wave), ``n_waves`` and ``mean_level``.
    """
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


def period_heights(t: ArrayLike, eta: ArrayLike, t0: float, period: float) -> np.ndarray:
    """Crest-to-trough height in each whole period of a record.

    Unlike :func:`zero_crossing` it needs no crossings, so it also measures a
    standing-wave node or a wave train still growing.

    Parameters
    ----------
    t, eta : array_like
        Sample times [s] and elevations [m].
    t0 : float
        Start of the first period [s].
    period : float
        Length of each period [s], > 0.

    Returns
    -------
    numpy.ndarray
        The height of each period [t0 + k T, t0 + (k + 1) T) the record
        covers; NaN for a period without a finite sample.
    """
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


def fitted_period(t: ArrayLike, eta: ArrayLike, guess: float, t0: float | None = None,
                  t1: float | None = None, span: float = 0.3) -> float:
    """Period of the sinusoid c + a cos(wt) + b sin(wt) that fits a record best.

    Robust against the spikes and high modes that upset zero crossings of
    short records.

    Parameters
    ----------
    t, eta : array_like
        Sample times [s] and elevations [m].
    guess : float
        Expected period [s].
    t0, t1 : float, optional
        The window fitted [s].
    span : float
        The search covers guess (1 -+ span).

    Returns
    -------
    float
        The least-squares period [s].
    """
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


def harmonic_fit(t: ArrayLike, eta: ArrayLike, period: float, t0: float | None = None,
                 t1: float | None = None) -> tuple[complex, float]:
    """Least-squares fit eta = c + Re(Z exp(i omega t)) at a known period.

    Parameters
    ----------
    t, eta : array_like
        Sample times [s] and elevations [m].
    period : float
        The period fitted [s].
    t0, t1 : float, optional
        The window fitted [s].

    Returns
    -------
    Z : complex
        Complex amplitude [m].
    c : float
        Mean level [m].
    """
    t, eta = _window(t, eta, t0, t1)
    w = 2.0 * math.pi / period
    a = np.column_stack([np.cos(w * t), -np.sin(w * t), np.ones_like(t)])
    sol, *_ = np.linalg.lstsq(a, eta, rcond=None)
    return complex(sol[0], sol[1]), float(sol[2])


def harmonics(t: ArrayLike, eta: ArrayLike, period: float, n: int = 2,
              t0: float | None = None, t1: float | None = None) -> np.ndarray:
    """Complex amplitudes of the first n harmonics of a record, fitted together.

    Least squares of eta = c + sum_m Re(Z_m exp(i m omega t)), m = 1..n: the
    bound and free second harmonics of a Stokes wave are read this way.

    Parameters
    ----------
    t, eta : array_like
        Sample times [s] and elevations [m].
    period : float
        The fundamental period [s].
    n : int
        Number of harmonics.
    t0, t1 : float, optional
        The window fitted [s].

    Returns
    -------
    numpy.ndarray
        Z_1 .. Z_n [m] (complex); abs() is each harmonic's amplitude.
    """
    t, eta = _window(t, eta, t0, t1)
    if t.size < 2 * n + 2:
        raise ValueError(f"harmonics needs at least {2 * n + 2} samples, got {t.size}")
    w = 2.0 * math.pi / period * np.arange(1, n + 1)
    ph = np.outer(t, w)
    a = np.column_stack([np.cos(ph), -np.sin(ph), np.ones_like(t)])
    sol, *_ = np.linalg.lstsq(a, eta, rcond=None)
    return sol[:n] + 1j * sol[n:2 * n]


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


def reflection_goda(t: ArrayLike, eta1: ArrayLike, eta2: ArrayLike, x1: float, x2: float,
                    depth: float, period: float, t0: float | None = None,
                    t1: float | None = None, g: float = waves.G) -> dict:
    """Goda & Suzuki (1976) two-gauge separation of regular incident and reflected waves.

    Parameters
    ----------
    t : array_like
        Sample times [s] shared by both records.
    eta1, eta2 : array_like
        Elevations [m] at the two gauges.
    x1, x2 : float
        Gauge positions [m]; the incident waves travel towards +x.
    depth, period : float
        Water depth [m] and wave period [s].
    t0, t1 : float, optional
        The window analysed [s].
    g : float
        Gravity [m/s2].

    Returns
    -------
    dict
        ``incident_amplitude``, ``reflected_amplitude`` [m], ``kr`` and
        ``wave_number`` [1/m].

    Raises
    ------
    ValueError
        If the gauges are close to a multiple of half a wavelength apart.
    """
    return _reflection(t, [eta1, eta2], [x1, x2], depth, period, t0, t1, g, 0.1)


def reflection_mansard_funke(t: ArrayLike, records: Sequence[ArrayLike], xs: Sequence[float],
                             depth: float, period: float, t0: float | None = None,
                             t1: float | None = None, g: float = waves.G) -> dict:
    """Mansard & Funke (1980) least-squares separation from three or more gauges.

    More robust than two gauges against noise and gauge spacing.

    Parameters
    ----------
    t : array_like
        Sample times [s] shared by the records.
    records : sequence of array_like
        Elevations [m], one record per gauge.
    xs : sequence of float
        Gauge positions [m]; the incident waves travel towards +x.
    depth, period : float
        Water depth [m] and wave period [s].
    t0, t1 : float, optional
        The window analysed [s].
    g : float
        Gravity [m/s2].

    Returns
    -------
    dict
        As :func:`reflection_goda`.
    """
    if len(records) < 3 or len(records) != len(xs):
        raise ValueError(f"Mansard & Funke needs three or more gauges, got {len(records)}")
    return _reflection(t, records, xs, depth, period, t0, t1, g, 0.05)


def agreement(num: ArrayLike, exp: ArrayLike) -> dict:
    """The paper's agreement statistics of a series against a reference.

    Parameters
    ----------
    num, exp : array_like
        The numerical and the reference series, on the same samples.

    Returns
    -------
    dict
        ``Ar`` (Eq. 28, amplitude ratio), ``Pd`` (Eq. 29, phase and shape
        difference) and ``RMSE`` (in the series' unit).
    """
    num = np.asarray(num, dtype=float)
    exp = np.asarray(exp, dtype=float)
    if num.shape != exp.shape or num.size == 0:
        raise ValueError(f"series of shapes {num.shape} and {exp.shape} must match and be non-empty")
    den = float(np.sum(exp ** 2))
    if den == 0.0:
        raise ValueError("the reference series is identically zero")
    return {"Ar": math.sqrt(float(np.sum(num ** 2)) / den),  # Eq. 28
            "Pd": math.sqrt(float(np.sum((num - exp) ** 2)) / den),  # Eq. 29
            "RMSE": math.sqrt(float(np.mean((num - exp) ** 2)))}


def linear_elevation(t: ArrayLike, x: float, height: float, period: float, depth: float,
                     x0: float = 0.0, g: float = waves.G) -> np.ndarray:
    """Elevation of the linear progressive wave of a piston.

    Eq. 20 without the evanescent modes: (H/2) cos(k (x - x0) - omega t).

    Parameters
    ----------
    t : array_like
        Times [s].
    x : float
        Position [m].
    height, period, depth : float
        Wave height [m], period [s] and water depth [m].
    x0 : float
        The paddle's rest position [m].
    g : float
        Gravity [m/s2].

    Returns
    -------
    numpy.ndarray
        Elevation [m] at each time.
    """
    w = 2.0 * math.pi / period
    k = waves.wave_number(w, depth, g)
    return 0.5 * height * np.cos(k * (x - x0) - w * np.asarray(t, dtype=float))  # Eq. 20
