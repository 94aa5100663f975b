"""Spectral and wave-by-wave analysis of irregular-wave records, on scipy:
the spectrum (Welch) with its moments (Hm0, Tp, Tm-1,0, Tm01, Tm02),
zero-crossing statistics (H1/3, Hmax, number of waves) and the separation of
incident and reflected waves in frequency from three or more gauges (the
least-squares method of Zelt & Skjelbreia 1992, which is Mansard & Funke's
applied at every frequency). Re-exported by sphtank.analysis."""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike

from . import waves


def _uniform(t, eta, t0, t1):
    """The record on [t0, t1] resampled at its median interval: gauge samples
    fall on the first step past each nominal time, a little irregularly."""
    t = np.asarray(t, dtype=float)
    eta = np.asarray(eta, dtype=float)
    keep = np.isfinite(eta) & (t >= (-np.inf if t0 is None else t0)) & \
        (t <= (np.inf if t1 is None else t1))
    t, eta = t[keep], eta[keep]
    if t.size < 16:
        raise ValueError(f"spectral analysis needs at least 16 samples in the window, "
                         f"got {t.size}")
    dt = float(np.median(np.diff(t)))
    tu = t[0] + dt * np.arange(int((t[-1] - t[0]) / dt) + 1)
    return tu, np.interp(tu, t, eta), dt


def spectrum(t: ArrayLike, eta: ArrayLike, t0: float | None = None, t1: float | None = None,
             segment: float | None = None, f_max: float | None = None) -> dict:
    """Welch spectrum of a record and its parameters.

    scipy.signal.welch with a Hann window over half-overlapping segments.

    Parameters
    ----------
    t, eta : array_like
        Sample times [s] and elevations [m]; resampled at the median interval.
    t0, t1 : float, optional
        The window analysed [s].
    segment : float, optional
        Segment length [s]; an eighth of the record by default.
    f_max : float, optional
        Moments are integrated up to it [Hz]; the Nyquist frequency by default.

    Returns
    -------
    dict
        ``f`` [Hz] and ``S`` [m2/Hz]; ``hm0`` = 4 sqrt(m0) [m]; ``tp`` the peak
        period [s] from the spectrum weighted by S^4 (Read's fp, steadier than
        the highest bin, which is ``tp_peak_bin``); ``tm_10`` = m-1 / m0,
        ``tm01`` = m0 / m1, ``tm02`` = sqrt(m0 / m2) [s]; ``m0`` [m2].
    """
    from scipy import integrate, signal
    tu, e, dt = _uniform(t, eta, t0, t1)
    n = tu.size
    nper = int(round((segment or (tu[-1] - tu[0]) / 8.0) / dt))
    nper = max(16, min(n, nper))
    f, s = signal.welch(e - e.mean(), fs=1.0 / dt, window="hann", nperseg=nper,
                        noverlap=nper // 2, detrend="constant")
    band = (f > 0.0) & (f <= (f_max or f[-1]))
    fb, sb = f[band], s[band]

    def moment(k):
        return float(integrate.trapezoid(sb * fb ** k, fb))

    m0, m1, m2, mm1 = moment(0), moment(1), moment(2), moment(-1)
    if not m0 > 0.0:
        raise ValueError("the record has no variance in the band")
    fp = float(np.sum(fb * sb ** 4) / np.sum(sb ** 4))
    return {"f": f, "S": s, "hm0": 4.0 * math.sqrt(m0), "tp": 1.0 / fp,
            "tp_peak_bin": 1.0 / float(fb[np.argmax(sb)]), "tm_10": mm1 / m0,
            "tm01": m0 / m1, "tm02": math.sqrt(m0 / m2), "m0": m0}


def wave_statistics(t: ArrayLike, eta: ArrayLike, t0: float | None = None,
                    t1: float | None = None) -> dict:
    """Zero up-crossing statistics of an irregular record.

    Parameters
    ----------
    t, eta : array_like
        Sample times [s] and elevations [m].
    t0, t1 : float, optional
        The window analysed [s].

    Returns
    -------
    dict
        ``n_waves``; heights [m]: ``h_mean``, ``h_third`` (H1/3, the mean of
        the highest third), ``h_tenth`` (H1/10), ``h_max``; periods [s]:
        ``t_mean`` and ``t_third`` (T1/3).
    """
    from .analysis import zero_crossing
    zc = zero_crossing(t, eta, t0, t1)
    h = np.asarray(zc["heights"])
    per = np.asarray(zc["periods"])
    if h.size < 3:
        raise ValueError(f"wave statistics need at least 3 waves, got {h.size}")
    order = np.argsort(h)[::-1]
    third, tenth = max(1, h.size // 3), max(1, h.size // 10)
    return {"n_waves": int(h.size), "h_mean": float(h.mean()),
            "h_third": float(h[order[:third]].mean()),
            "h_tenth": float(h[order[:tenth]].mean()), "h_max": float(h.max()),
            "t_mean": float(per.mean()), "t_third": float(per[order[:third]].mean())}


def incident_reflected(t: ArrayLike, records: Sequence[ArrayLike], xs: Sequence[float],
                       depth: float, t0: float | None = None, t1: float | None = None,
                       f_band: tuple[float, float] | None = None, g: float = waves.G) -> dict:
    """Incident and reflected waves of an irregular sea from three or more gauges.

    At every frequency of the record's Fourier transform, the least-squares
    fit of eta_j = A e^{-i k x_j} + B e^{+i k x_j} over the gauges (k from the
    dispersion relation) gives the incident and reflected amplitudes;
    frequencies where the gauge spacing is near a multiple of half a
    wavelength (the fit ill-conditioned) are left out.

    Parameters
    ----------
    t : array_like
        Sample times [s] shared by the records.
    records : sequence of array_like
        Elevations [m], one record per gauge.
    xs : sequence of float
        Gauge positions [m]; the incident waves travel towards +x.
    depth : float
        Water depth [m].
    t0, t1 : float, optional
        The window analysed [s].
    f_band : (float, float), optional
        The band [Hz] of the heights and of ``kr``; the whole record by default.
    g : float
        Gravity [m/s2].

    Returns
    -------
    dict
        ``f`` [Hz]; ``kr_f`` = |B| / |A| (NaN where left out);
        ``S_incident``, ``S_reflected`` [m2/Hz]; ``hm0_incident``,
        ``hm0_reflected`` [m] over the band and their ratio ``kr``.
    """
    from scipy import fft
    if len(records) < 3 or len(records) != len(xs):
        raise ValueError(f"incident/reflected separation needs three or more gauges with "
                         f"their positions, got {len(records)} and {len(xs)}")
    series = []
    tu = None
    for rec in records:
        tt, e, dt = _uniform(t, rec, t0, t1)
        if tu is None:
            tu = tt
        series.append(np.interp(tu, tt, e) - e.mean())
    n = tu.size
    dt = tu[1] - tu[0]
    spec = np.array([fft.rfft(s) for s in series])  # gauges x frequencies
    f = fft.rfftfreq(n, dt)
    xs = np.asarray(xs, dtype=float)
    a = np.full(f.size, np.nan, dtype=complex)
    b = np.full(f.size, np.nan, dtype=complex)
    for i in range(1, f.size):
        k = waves.wave_number(2.0 * math.pi * f[i], depth, g)
        m = np.column_stack([np.exp(-1j * k * xs), np.exp(1j * k * xs)])
        sv = np.linalg.svd(m, compute_uv=False)
        if sv[-1] < 0.2 * sv[0]:
            continue
        sol, *_ = np.linalg.lstsq(m, spec[:, i], rcond=None)
        a[i], b[i] = sol
    df = 1.0 / (n * dt)
    # one-sided density of a real series from its rfft: 2 |X|^2 dt / n
    s_inc = 2.0 * np.abs(a) ** 2 * dt / n
    s_ref = 2.0 * np.abs(b) ** 2 * dt / n
    lo, hi = f_band or (f[1], f[-1])
    band = (f >= lo) & (f <= hi) & np.isfinite(s_inc)
    m0i, m0r = float(np.sum(s_inc[band]) * df), float(np.sum(s_ref[band]) * df)
    if not m0i > 0.0:
        raise ValueError("no incident energy in the band")
    return {"f": f, "kr_f": np.abs(b) / np.abs(a), "S_incident": s_inc, "S_reflected": s_ref,
            "hm0_incident": 4.0 * math.sqrt(m0i), "hm0_reflected": 4.0 * math.sqrt(m0r),
            "kr": math.sqrt(m0r / m0i)}
