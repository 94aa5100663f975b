"""Wave signals a piston makes other than a regular wave: irregular seas
(JONSWAP, Pierson-Moskowitz), a focused wave group, a solitary wave, a
laboratory paddle file and a target elevation at the paddle.

Each signal gives, at times t (numpy arrays), the target elevation at the
paddle face eta(t) and the piston's displacement X(t) and velocity U(t).
Components are linear waves, each turned into paddle motion by the piston's
Biesel transfer function C0(kh) of its own frequency (the paper's Eq. 21).
The paddle follows X(t) by its velocity, one step at a time (runner.py)."""
from __future__ import annotations

import copy
import math
import os
import warnings

import numpy as np
from numpy.typing import ArrayLike

from . import waves
from .validate import integer, number, positive

#: Spectra of IrregularWave.
SPECTRA = ("jonswap", "pm")


class SteepWaveWarning(UserWarning):
    """The target wave is steeper than its breaking limit."""


def _ramp(t, duration):
    """r(t) = (1 - cos(pi t / T)) / 2 on [0, T], 1 after; and dr/dt."""
    t = np.asarray(t, dtype=float)
    if duration <= 0.0:
        return np.ones_like(t), np.zeros_like(t)
    a = np.clip(t / duration, 0.0, 1.0)
    r = 0.5 * (1.0 - np.cos(math.pi * a))
    dr = np.where((t > 0.0) & (t < duration),
                  0.5 * math.pi / duration * np.sin(math.pi * a), 0.0)
    return r, dr


def _steepness(height, tp, depth, g):
    """(H / Lp, the Miche limit 0.142 tanh(kp d)) of a wave of height H at
    the peak period tp."""
    kp = waves.wave_number(2 * math.pi / tp, depth, g)
    return height * kp / (2 * math.pi), 0.142 * math.tanh(kp * depth)


def _spectrum_shape(f, tp, spectrum, gamma):
    """Unnormalised Pierson-Moskowitz (spectrum "pm") or JONSWAP shape at f."""
    fp = 1.0 / tp
    base = f ** -5.0 * np.exp(-1.25 * (fp / f) ** 4)
    if spectrum == "pm":
        return base
    sigma = np.where(f <= fp, 0.07, 0.09)
    return base * gamma ** np.exp(-((f - fp) ** 2) / (2.0 * sigma ** 2 * fp ** 2))


class _Components:
    """A sum of linear components a_i cos(w_i t + phi_i) at the paddle face,
    at frequencies spaced df apart, peak period tp."""

    def _band(self, tp, spectrum, gamma, n, f_min, f_max, n_min=1):
        """Checks and sets the spectrum and the band; returns the n component
        frequencies, whole multiples of df so that the signal repeats after
        1 / df."""
        self.tp = positive("tp", tp, hi=1e4)
        if spectrum not in SPECTRA:
            raise ValueError(f"spectrum {spectrum!r} must be one of {', '.join(SPECTRA)}")
        self.spectrum = spectrum
        self.gamma = number("gamma", gamma, 1.0, 20.0)
        self.n = integer("n components", n, n_min, 100000)
        fp = 1.0 / self.tp
        self.f_min = 0.5 * fp if f_min is None else positive("f_min", f_min)
        self.f_max = 3.0 * fp if f_max is None else positive("f_max", f_max)
        if not self.f_max > self.f_min:
            raise ValueError(f"f_max {self.f_max:g} Hz must be above f_min {self.f_min:g} Hz")
        self.df = (self.f_max - self.f_min) / self.n
        self._i0 = int(round(self.f_min / self.df))
        return (self._i0 + 1 + np.arange(self.n)) * self.df

    @property
    def period(self):
        return self.tp

    def peak_period(self):
        return self.tp

    def repeat_period(self):
        return 1.0 / self.df

    def setup(self, depth, g):
        self.depth, self.g = float(depth), float(g)
        k = np.array([waves.wave_number(w, depth, g) for w in self.omega])
        self.kh = k * depth
        self.c0 = np.array([waves.piston_transfer(x) for x in self.kh])
        self.stroke_amp = self.amp / self.c0  # displacement amplitude per component
        self._set_face()
        return self

    def _set_face(self):
        """The coefficients of face(): each component's D (Eq. 26) at its own
        frequency, since D grows tenfold from fp to 2 fp."""
        d = np.array([waves.evanescent_sum(w, self.depth, self.g) for w in self.omega])
        self._face_cos = np.stack([self.amp, self.stroke_amp * self.omega])
        self._face_sin = np.stack([self.stroke_amp, self.stroke_amp * d])

    def _sum(self, t, coef):
        t = np.atleast_1d(np.asarray(t, dtype=float))
        ph = np.outer(t, self.omega) + self.phase
        return np.cos(ph) @ coef, np.sin(ph) @ coef

    def elevation(self, t, ramp=0.0):
        c, _ = self._sum(t, self.amp)
        return _ramp(t, ramp)[0] * c

    def displacement(self, t, ramp=0.0):
        # X = sum (a/C0) sin(w t + phi): velocity in phase with the elevation
        _, s = self._sum(t, self.stroke_amp)
        return _ramp(t, ramp)[0] * s

    def velocity(self, t, ramp=0.0):
        c, _ = self._sum(t, self.stroke_amp * self.omega)
        _, s = self._sum(t, self.stroke_amp)
        r, dr = _ramp(t, ramp)
        return r * c + dr * s

    def face(self, t, ramp=0.0):
        """What an absorbing paddle needs at time t, from one evaluation of
        the phases: the progressive elevation at the face, the velocity, the
        displacement X and the evanescent elevation sum_i D_i X_i the motion
        makes at the face (Eq. 26's D X, component by component)."""
        ph = self.omega * t + self.phase
        (eta, u_c), (x, evan) = self._face_cos @ np.cos(ph), self._face_sin @ np.sin(ph)
        r, dr = _ramp(t, ramp)
        r, dr = float(r), float(dr)
        return r * eta, r * u_c + dr * x, r * x, r * evan

    def max_stroke(self):
        """Largest |X| over one repeat period of the signal (a bound for the
        bed behind the paddle)."""
        span = self.repeat_period()
        t = np.linspace(0.0, span, int(min(2e5, 50 * span / self.peak_period())) + 2)
        return float(np.max(np.abs(self.displacement(t))))


class IrregularWave(_Components):
    """An irregular sea from a JONSWAP or Pierson-Moskowitz spectrum.

    n components at equally spaced frequencies, at whole multiples of their
    spacing df; each has the amplitude sqrt(2 S(f) df) and a phase drawn
    uniformly from [0, 2 pi) by numpy's default generator seeded with seed
    (the "random phase" method: the signal is deterministic for a seed and
    repeats after 1/df). Second-order bound long waves are not included.

    Parameters
    ----------
    hs : float
        Significant height 4 sqrt(m0) over the band [m].
    tp : float
        Peak period [s].
    spectrum : {"jonswap", "pm"}
        JONSWAP (peak enhancement gamma, sigma 0.07 / 0.09 either side of the
        peak) or Pierson-Moskowitz.
    gamma : float
        JONSWAP's peak enhancement.
    seed : int
        Seed of the phases.
    n : int
        Number of components.
    f_min, f_max : float, optional
        The band [Hz]; 0.5 fp to 3 fp by default.
    """

    def __init__(self, hs: float, tp: float, spectrum: str = "jonswap", gamma: float = 3.3,
                 seed: int = 0, n: int = 200, f_min: float | None = None,
                 f_max: float | None = None):
        self.hs = positive("hs", hs, hi=100.0)
        self.seed = integer("seed", seed, 0, 2**63 - 1)
        f = self._band(tp, spectrum, gamma, n, f_min, f_max)
        s = self.density(f)
        self.f = f
        self.amp = np.sqrt(2.0 * s * self.df)
        self.omega = 2.0 * math.pi * f
        self.phase = np.random.default_rng(self.seed).uniform(0.0, 2.0 * math.pi, self.n)
        self.calibration_gain = None  # per component, set by calibrated()

    def _shape(self, f):
        return _spectrum_shape(f, self.tp, self.spectrum, self.gamma)

    def density(self, f: ArrayLike) -> np.ndarray:
        """The target spectral density, normalised over the band.

        Parameters
        ----------
        f : array_like
            Frequencies [Hz].

        Returns
        -------
        numpy.ndarray
            S(f) [m2/Hz].
        """
        fb = (self._i0 + 1 + np.arange(self.n)) * self.df
        m0 = float(np.sum(self._shape(fb)) * self.df)
        return (self.hs / 4.0) ** 2 / m0 * self._shape(np.asarray(f, dtype=float))

    def calibrated(self, f: ArrayLike, s_incident: ArrayLike, smooth: float = 0.1,
                   limits: tuple[float, float] = (0.5, 2.0)) -> IrregularWave:
        """The same sea with each component's amplitude corrected for what a
        flume made of it: one pass of a laboratory's iterative calibration.

        The gain at each component is sqrt(S_target / S_incident), both
        spectra averaged over a running band of smooth times fp (single
        Fourier bins of a separated spectrum are noisy), clipped to limits
        and interpolated; the phases, the target spectrum (density) and the
        band stay. Calibrating a calibrated wave multiplies the gains.

        Parameters
        ----------
        f : array_like
            Frequencies [Hz] of the measured incident spectrum.
        s_incident : array_like
            The incident spectrum the flume made from this wave [m2/Hz]
            (``S_incident`` of :func:`sphtank.analysis.incident_reflected`);
            NaN where it was not resolved.
        smooth : float
            Width of the running band, in peak frequencies.
        limits : (float, float)
            The smallest and largest amplitude gain.

        Returns
        -------
        IrregularWave
            The corrected wave, with ``calibration_gain`` per component.
        """
        from scipy.ndimage import uniform_filter1d
        f = np.asarray(f, dtype=float)
        s_inc = np.asarray(s_incident, dtype=float)
        if f.ndim != 1 or f.shape != s_inc.shape or f.size < 8:
            raise ValueError("calibration f and s_incident must be 1-D of the same length >= 8")
        smooth = positive("calibration smooth", smooth, hi=10.0)
        lo, hi = (positive("calibration limit", v) for v in limits)
        if not lo < 1.0 < hi:
            raise ValueError(f"calibration limits {limits} must bracket 1")
        keep = (f >= self.f_min) & (f <= self.f_max) & np.isfinite(s_inc)
        if keep.sum() < 8:
            raise ValueError("the measured spectrum has fewer than 8 frequencies in the band "
                             f"{self.f_min:g}-{self.f_max:g} Hz")
        fk = f[keep]
        width = max(1, int(round(smooth / self.tp / np.median(np.diff(fk)))))
        target = uniform_filter1d(self.density(fk), width, mode="nearest")
        made = uniform_filter1d(s_inc[keep], width, mode="nearest")
        gain = np.clip(np.sqrt(target / np.maximum(made, 1e-30 * target.max())), lo, hi)
        out = copy.copy(self)
        g = np.interp(self.f, fk, gain)
        out.amp = self.amp * g
        out.calibration_gain = g if self.calibration_gain is None else self.calibration_gain * g
        if hasattr(self, "depth"):  # set up already: the paddle motion follows the amplitudes
            out.setup(self.depth, self.g)
        return out

    def describe(self):
        out = {"type": "irregular", "hs_m": self.hs, "tp_s": self.tp,
               "spectrum": self.spectrum, "gamma": self.gamma if self.spectrum == "jonswap"
               else None, "seed": self.seed, "components": self.n,
               "band_hz": [self.f_min, self.f_max], "repeat_period_s": self.repeat_period(),
               "phases": "uniform random, numpy default_rng(seed)"}
        gain = self.calibration_gain
        if gain is not None:
            out["calibration_gain"] = {"min": float(gain.min()), "max": float(gain.max())}
        return out

    def check_breaking(self, depth, g=waves.G):
        steep, limit = _steepness(self.hs, self.tp, depth, g)
        if steep > limit:
            warnings.warn(f"irregular sea Hs = {self.hs:g} m, Tp = {self.tp:g} s has peak "
                          f"steepness Hs/Lp = {steep:.3f}, above the Miche limit "
                          f"{limit:.3f}: its highest waves will break", SteepWaveWarning,
                          stacklevel=4)


class FocusedWave(_Components):
    """A focused wave group of the NewWave type.

    The components' amplitudes follow the spectrum's shape,
    a_i = a S(f_i) / sum S(f_j), so that they add up to a, and their phases
    phi_i = k_i x_focus - omega_i t_focus put every crest at the focus
    together. The signal repeats after 1 / df, which must exceed twice
    t_focus; the group is quiet at the start if t_focus is a few
    group-travel times past the paddle.

    Parameters
    ----------
    amplitude : float
        Crest amplitude a at the focus, in linear theory [m].
    tp : float
        Peak period of the spectrum's shape [s].
    x_focus : float
        Distance of the focus from the paddle [m].
    t_focus : float
        Time of the focus [s].
    spectrum : {"jonswap", "pm"}
        The shape of the amplitudes.
    gamma : float
        JONSWAP's peak enhancement.
    n : int
        Number of components, at whole multiples of df.
    f_min, f_max : float, optional
        The band [Hz]; 0.5 fp to 3 fp by default.
    """

    def __init__(self, amplitude: float, tp: float, x_focus: float, t_focus: float,
                 spectrum: str = "jonswap", gamma: float = 3.3, n: int = 100,
                 f_min: float | None = None, f_max: float | None = None):
        self.a = positive("focused wave amplitude", amplitude, hi=100.0)
        self.x_focus = positive("x_focus", x_focus, hi=1e6)
        self.t_focus = positive("t_focus", t_focus, hi=1e6)
        self.f = self._band(tp, spectrum, gamma, n, f_min, f_max, n_min=2)
        if 1.0 / self.df < 2.0 * self.t_focus:
            raise ValueError(f"t_focus {self.t_focus:g} s is more than half the signal's "
                             f"repeat period {1.0 / self.df:.3g} s: raise n")
        shape = _spectrum_shape(self.f, self.tp, self.spectrum, self.gamma)
        self.amp = self.a * shape / shape.sum()
        self.omega = 2.0 * math.pi * self.f
        self.phase = np.zeros(self.n)  # set by setup(), which knows the depth

    def setup(self, depth, g):
        super().setup(depth, g)
        k = self.kh / self.depth
        self.phase = k * self.x_focus - self.omega * self.t_focus
        return self

    def describe(self):
        return {"type": "focused", "amplitude_m": self.a, "tp_s": self.tp,
                "x_focus_m": self.x_focus, "t_focus_s": self.t_focus,
                "spectrum": self.spectrum, "gamma": self.gamma if self.spectrum == "jonswap"
                else None, "components": self.n, "band_hz": [self.f_min, self.f_max],
                "repeat_period_s": self.repeat_period()}

    def check_breaking(self, depth, g=waves.G):
        steep, limit = _steepness(2.0 * self.a, self.tp, depth, g)
        if steep > limit:
            warnings.warn(f"focused wave 2a = {2 * self.a:g} m, Tp = {self.tp:g} s has "
                          f"steepness 2a/Lp = {steep:.3f}, above the Miche limit "
                          f"{limit:.3f}: it will break before its focus", SteepWaveWarning,
                          stacklevel=4)


class SolitaryWave:
    """A solitary wave made by a piston after Goring (1978).

    The paddle moves with the water's depth-mean velocity under the wave,
    dX/dt = c eta / (d + eta), eta = H sech^2(k (c t - X - x0)), with
    k = sqrt(3 H / (4 d^3)) and c = sqrt(g (d + H)).

    Parameters
    ----------
    height : float
        Wave height H [m].
    t_crest : float, optional
        When the crest passes the paddle's neutral position [s]; by default
        when eta at the paddle has grown from 2e-4 H.
    """

    def __init__(self, height: float, t_crest: float | None = None):
        self.height = positive("solitary wave height", height, hi=100.0)
        self.t_crest = t_crest

    def setup(self, depth, g):
        d, H = float(depth), self.height
        self.depth, self.g = d, float(g)
        self.k = math.sqrt(3.0 * H / (4.0 * d ** 3))
        self.c = math.sqrt(g * (d + H))
        self.stroke_total = 2.0 * H / (self.k * d)  # Goring's stroke 2 sqrt(16 H d / 3)
        # the crest reaches the neutral paddle at x = 0 at t_crest; start where
        # the paddle has moved 1% of its stroke
        self.x0 = 0.0
        lead = math.atanh(0.9999) / (self.k * self.c)  # eta starts at 2e-4 H
        self.t0 = self.t_crest if self.t_crest is not None else lead
        n = 20001
        self._t = np.linspace(0.0, 2.0 * self.t0 + 4.0 * lead, n)
        X = np.zeros(n)
        dt = self._t[1] - self._t[0]
        for i in range(1, n):  # Heun on dX/dt = c eta / (d + eta)
            f0 = self._rate(self._t[i - 1], X[i - 1])
            f1 = self._rate(self._t[i], X[i - 1] + dt * f0)
            X[i] = X[i - 1] + 0.5 * dt * (f0 + f1)
        self._X = X - X[0]
        return self

    def _eta(self, t, X):
        return self.height / np.cosh(self.k * (self.c * (t - self.t0) - X)) ** 2

    def _rate(self, t, X):
        e = self._eta(t, X)
        return self.c * e / (self.depth + e)

    @property
    def period(self):
        return 2.0 * math.atanh(0.9999) / (self.k * self.c)

    def peak_period(self):
        return self.period

    def displacement(self, t, ramp=0.0):
        return np.interp(np.atleast_1d(np.asarray(t, dtype=float)), self._t, self._X)

    def velocity(self, t, ramp=0.0):
        t = np.atleast_1d(np.asarray(t, dtype=float))
        X = self.displacement(t)
        return np.where(t <= self._t[-1], self._rate(t, X), 0.0)

    def elevation(self, t, ramp=0.0):
        t = np.atleast_1d(np.asarray(t, dtype=float))
        return self._eta(t, self.displacement(t))

    def max_stroke(self):
        return float(self._X[-1])

    def describe(self):
        return {"type": "solitary", "height_m": self.height, "crest_time_s": self.t0,
                "stroke_m": float(self._X[-1]), "celerity_m_s": self.c,
                "method": "Goring (1978)"}

    def check_breaking(self, depth, g=waves.G):
        if self.height / depth > 0.78:
            warnings.warn(f"solitary wave H/d = {self.height / depth:.2f} is above the "
                          "breaking limit 0.78", SteepWaveWarning, stacklevel=4)


class StokesSecond(_Components):
    """A regular Stokes second-order wave made by a piston after Madsen (1971).

    What ``RegularWave(height, period, order=2)`` becomes at a piston: the
    elevation (H/2) cos(wt) + a2 cos(2wt) at the paddle, and the motion
    X(t) = (S/2) sin(wt) + X2 sin(2wt) whose second term makes the bound
    second harmonic without the spurious free one
    (:func:`sphtank.waves.madsen_second_harmonic_stroke`).

    Parameters
    ----------
    height : float
        Wave height H [m].
    period : float
        Wave period T [s].
    """

    def __init__(self, height: float, period: float):
        self.height = positive("wave height", height, hi=100.0)
        self.tp = positive("wave period", period, hi=1e4)
        self.f = np.array([1.0, 2.0]) / self.tp
        self.omega = 2.0 * math.pi * self.f
        self.phase = np.zeros(2)
        self.df = 1.0 / self.tp

    def setup(self, depth, g):
        self.depth, self.g = float(depth), float(g)
        k = waves.wave_number(self.omega[0], depth, g)
        self.kh = np.array([k * depth, waves.wave_number(self.omega[1], depth, g) * depth])
        self.c0 = waves.piston_transfer(k * depth)
        self.a2 = waves.stokes_second_harmonic(self.height, self.tp, depth, g)
        self.x2 = waves.madsen_second_harmonic_stroke(self.height, self.tp, depth, g)
        self.amp = np.array([0.5 * self.height, self.a2])
        self.stroke_amp = np.array([0.5 * self.height / self.c0, self.x2])
        self._set_face()
        self.ursell = self.height * (2.0 * math.pi / k) ** 2 / depth ** 3
        return self

    def describe(self):
        return {"type": "regular", "order": 2, "height_m": self.height, "period_s": self.tp,
                "second_harmonic_amplitude_m": self.a2, "second_harmonic_stroke_m": self.x2,
                "ursell_number": self.ursell, "method": "Stokes second order, Madsen (1971)"}

    def check_breaking(self, depth, g=waves.G):
        steep, limit = _steepness(self.height, self.tp, depth, g)
        if steep > limit:
            warnings.warn(f"wave H = {self.height:g} m, T = {self.tp:g} s has steepness "
                          f"H/L = {steep:.3f}, above the Miche limit {limit:.3f}: it will "
                          "break at the paddle", SteepWaveWarning, stacklevel=4)
        if self.a2 > 0.25 * self.amp[0]:
            warnings.warn(f"Stokes second order at Ursell number {self.ursell:.0f}: the bound "
                          f"harmonic a2 = {self.a2:.3g} m is above a quarter of H/2, where "
                          "the profile gets a second crest in its trough; the wave is "
                          "outside Stokes theory (cnoidal)", SteepWaveWarning, stacklevel=4)


class PaddleSeries:
    """A piston displacement time series, as a laboratory paddle file gives it.

    Linearly interpolated, held at its last value after its end.

    Parameters
    ----------
    t : array_like
        Increasing times [s].
    x : array_like
        Displacements [m]; taken relative to the first.
    """

    def __init__(self, t: ArrayLike, x: ArrayLike):
        t = np.asarray(t, dtype=float)
        x = np.asarray(x, dtype=float)
        if t.ndim != 1 or t.shape != x.shape or t.size < 2:
            raise ValueError(f"paddle series t and x must be 1-D of the same length >= 2, "
                             f"got {t.shape} and {x.shape}")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x))):
            raise ValueError("paddle series has non-finite values")
        if not np.all(np.diff(t) > 0.0):
            raise ValueError("paddle series times must increase")
        self.t, self.x = t, x - x[0]

    @classmethod
    def from_csv(cls, path: str | os.PathLike, t_column: int = 0,
                 x_column: int = 1) -> "PaddleSeries":
        """A paddle file of comma-separated columns; a header line is skipped.

        Parameters
        ----------
        path : str or path-like
            The file.
        t_column, x_column : int
            The columns of the time [s] and of the displacement [m].

        Returns
        -------
        PaddleSeries
            The series.
        """
        try:
            data = np.genfromtxt(path, delimiter=",", skip_header=0, invalid_raise=True)
        except (OSError, ValueError) as e:
            raise ValueError(f"paddle file {path}: {e}") from None
        if data.ndim == 2 and not np.all(np.isfinite(data[0])):
            data = data[1:]
        if data.ndim != 2 or data.shape[1] <= max(t_column, x_column):
            raise ValueError(f"paddle file {path} needs columns {t_column} and {x_column}")
        return cls(data[:, t_column], data[:, x_column])

    def setup(self, depth, g):
        self.depth, self.g = float(depth), float(g)
        return self

    @property
    def period(self):
        return float(self.t[-1] - self.t[0]) / 10.0

    def peak_period(self):
        return self.period

    def displacement(self, t, ramp=0.0):
        return np.interp(np.atleast_1d(np.asarray(t, dtype=float)), self.t, self.x)

    def velocity(self, t, ramp=0.0):
        slope = np.diff(self.x) / np.diff(self.t)
        i = np.clip(np.searchsorted(self.t, t, side="right") - 1, 0, slope.size - 1)
        t = np.atleast_1d(np.asarray(t, dtype=float))
        return np.where((t >= self.t[0]) & (t < self.t[-1]), slope[i], 0.0)

    def elevation(self, t, ramp=0.0):
        # not known from a displacement file: zero (no absorption target)
        return np.zeros_like(np.atleast_1d(np.asarray(t, dtype=float)))

    def max_stroke(self):
        return float(np.max(np.abs(self.x)))

    def describe(self):
        return {"type": "paddle_series", "samples": int(self.t.size),
                "duration_s": float(self.t[-1] - self.t[0]), "max_stroke_m": self.max_stroke()}

    def check_breaking(self, depth, g=waves.G):
        pass


class SurfaceSeries(_Components):
    """A target elevation at the paddle, turned into paddle motion.

    The linear transfer function is applied component by component (the
    series' FFT, by scipy, over the band). The series repeats after its
    duration.

    Parameters
    ----------
    t : array_like
        Times [s], at a constant interval.
    eta : array_like
        Target elevation [m].
    f_min, f_max : float
        The band kept [Hz].
    """

    def __init__(self, t: ArrayLike, eta: ArrayLike, f_min: float = 0.1, f_max: float = 3.0):
        from scipy import fft
        t = np.asarray(t, dtype=float)
        eta = np.asarray(eta, dtype=float)
        if t.ndim != 1 or t.shape != eta.shape or t.size < 8:
            raise ValueError("surface series t and eta must be 1-D of the same length >= 8")
        dt = np.diff(t)
        if not (np.all(dt > 0) and np.allclose(dt, dt[0], rtol=1e-6)):
            raise ValueError("surface series must be sampled at a constant interval")
        n = t.size
        spec = fft.rfft(eta - eta.mean())
        f = fft.rfftfreq(n, dt[0])
        keep = (f >= f_min) & (f <= f_max) & (np.abs(spec) > 0)
        if not np.any(keep):
            raise ValueError(f"surface series has no content between {f_min} and {f_max} Hz")
        self.f = f[keep]
        self.amp = 2.0 * np.abs(spec[keep]) / n
        self.phase = np.angle(spec[keep]) - 2.0 * math.pi * self.f * t[0]
        self.omega = 2.0 * math.pi * self.f
        self.df = 1.0 / (n * dt[0])
        self.tp = 1.0 / self.f[np.argmax(self.amp)]

    def describe(self):
        return {"type": "surface_series", "components": int(self.f.size),
                "peak_period_s": self.tp, "repeat_period_s": self.repeat_period()}

    def check_breaking(self, depth, g=waves.G):
        pass
