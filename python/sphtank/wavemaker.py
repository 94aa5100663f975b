"""Wavemakers: regular-wave piston and flap paddles, and the absorbing piston
of paper Eq. 25-26 driven by a gauge at its face."""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from . import signals, waves
from .signals import SteepWaveWarning  # noqa: F401  (re-exported)
from .validate import integer, number, positive

#: Waves a paddle makes other than RegularWave (signals.py).
SIGNALS = (signals.IrregularWave, signals.FocusedWave, signals.SolitaryWave,
           signals.PaddleSeries, signals.SurfaceSeries, signals.StokesSecond)


@dataclass(frozen=True)
class RegularWave:
    """A regular wave, the target of a paddle.

    Parameters
    ----------
    height : float
        Wave height H [m].
    period : float
        Wave period T [s].
    order : {1, 2}
        1: linear (Eq. 20-21); 2: Stokes second order, made by a piston with
        Madsen's (1971) second-harmonic motion, which suppresses the spurious
        free second harmonic a sinusoidal paddle makes.
    """

    height: float
    period: float
    order: int = 1

    def __post_init__(self):
        positive("wave height", self.height, hi=100.0)
        positive("wave period", self.period, hi=1e4)
        if self.order not in (1, 2):
            raise ValueError(f"wave order {self.order!r} must be 1 or 2")

    @property
    def omega(self) -> float:
        """Angular frequency 2 pi / T [rad/s]."""
        return 2.0 * math.pi / self.period


GAINS = ("exact", "long_wave", "broadband")


def ramp(t, duration):
    """(r, dr/dt) of the start-up ramp r = (1 - cos(pi t / T)) / 2, as in libsph."""
    if duration <= 0.0 or t >= duration:
        return 1.0, 0.0
    if t <= 0.0:
        return 0.0, 0.0
    a = math.pi * t / duration
    return 0.5 * (1.0 - math.cos(a)), 0.5 * math.pi / duration * math.sin(a)


class Paddle:
    """A piston (translating) or flap (hinged at hinge_z) wave paddle whose
    face is at x, spanning from the bed to top.

    With absorbing=True (pistons only) the velocity follows Eq. 26 every
    feedback_every steps; gain "exact" is the linear omega / C0 of Eq. 26 at
    the wave's (peak) frequency, "long_wave" the sqrt(g/h) of DualSPHysics
    and REEF3D, "broadband" a filter that follows omega / C0 over the band. drift_time [s] sets
    the slow correction that keeps the mean position near zero (None: 3
    periods; 0: off). pump_back names an overtopping section: the mean
    position then follows the volume that has crossed it divided by the
    depth, so that the still level holds as a laboratory's return pump keeps
    it."""

    def __init__(self, kind, x, bed, top, depth, wave=None, g=waves.G, absorbing=False,
                 gain="exact", feedback_every=1, drift_time=None, ramp_periods=2.0,
                 hinge_z=None, pump_back=None):
        if kind not in ("piston", "flap"):
            raise ValueError(f"paddle kind {kind!r} must be 'piston' or 'flap'")
        if absorbing and kind != "piston":
            raise ValueError("only pistons can absorb (Eq. 26 is a piston's transfer function)")
        if gain not in GAINS:
            raise ValueError(f"gain {gain!r} must be one of {', '.join(GAINS)}")
        if wave is not None and not isinstance(wave, (RegularWave,) + SIGNALS):
            raise ValueError(f"wave {wave!r} must be a RegularWave, IrregularWave, "
                             "FocusedWave, SolitaryWave, PaddleSeries, SurfaceSeries or None")
        if isinstance(wave, RegularWave) and wave.order == 2:
            if kind != "piston":
                # Schaffer (1996) gives the flap's second-order motion too, with
                # terms from the evanescent modes; not implemented
                raise ValueError("order=2 waves are made by a piston (Madsen 1971); a flap's "
                                 "second-order motion is not implemented: use scene.piston")
            wave = signals.StokesSecond(wave.height, wave.period)
        if isinstance(wave, SIGNALS) and kind != "piston":
            raise ValueError(f"a {type(wave).__name__} is made by a piston (its transfer "
                             "function is the piston's); use scene.piston")
        if absorbing and isinstance(wave, (signals.SolitaryWave, signals.PaddleSeries)):
            raise ValueError(f"an absorbing paddle needs a target elevation: a "
                             f"{type(wave).__name__} has none here (use absorbing=False)")
        feedback_every = integer("feedback_every", feedback_every, 1, 10**6)
        ramp_periods = number("ramp_periods", ramp_periods, 0.0, 1e4)
        if drift_time is not None:
            drift_time = number("drift_time", drift_time, 0.0, 1e6)
        if hinge_z is not None:
            hinge_z = number("hinge_z", hinge_z)
        if pump_back is not None and not (absorbing and isinstance(pump_back, str) and pump_back):
            raise ValueError(f"pump_back {pump_back!r} must name an overtopping section, and "
                             "only an absorbing piston pumps back (its drift term moves it)")
        if pump_back is not None and drift_time == 0.0:
            raise ValueError("pump_back needs the drift correction: drift_time must not be 0")
        if absorbing and wave is None:
            raise ValueError("an absorbing paddle needs its target wave: the gain and D "
                             "depend on the wave frequency (use a small height to mostly absorb)")
        self.kind, self.x, self.bed, self.top = kind, float(x), float(bed), float(top)
        self.depth, self.g, self.wave = float(depth), float(g), wave
        self.absorbing, self.gain, self.every = bool(absorbing), gain, int(feedback_every)
        self.pump_back = pump_back
        self.hinge_z = self.bed if hinge_z is None else float(hinge_z)
        period = wave.period if isinstance(wave, RegularWave) else None
        self.drift_time = (3.0 * period if period else 5.0) if drift_time is None else drift_time
        self.ramp = ramp_periods * period if period else 0.0
        self.body = None
        self.stroke = 0.0    # displacement amplitude at the still-water level [m]
        self.c0 = self.d = self.k = None
        self.signal = None   # a SIGNALS wave, set up for this depth
        self._broadband = None  # the broadband gain's filter, fitted on first use
        if isinstance(wave, SIGNALS):
            self.signal = wave.setup(self.depth, g)
            period = wave.peak_period()
            if drift_time is None:
                self.drift_time = 3.0 * period
            # a solitary wave starts from rest by construction
            self.ramp = 0.0 if isinstance(wave, signals.SolitaryWave) else ramp_periods * period
            self.stroke = self.signal.max_stroke()
            wave.check_breaking(self.depth, g)
            omega_p = 2.0 * math.pi / wave.peak_period()
            self.k = waves.wave_number(omega_p, self.depth, g)
            self.c0 = waves.piston_transfer(self.k * self.depth)
            if self.absorbing:
                self.d = waves.evanescent_sum(omega_p, self.depth, g)
            return
        if wave is not None:
            self.k = waves.wave_number(wave.omega, self.depth, g)
            kh = self.k * self.depth
            if kind == "piston":
                self.c0 = waves.piston_transfer(kh)
            else:
                self.c0 = waves.flap_transfer(kh)
            self.stroke = 0.5 * wave.height / self.c0
            limit = 0.142 * math.tanh(kh)
            steepness = wave.height * self.k / (2.0 * math.pi)
            if steepness > limit:
                warnings.warn(f"wave H = {wave.height:g} m, T = {wave.period:g} s has steepness "
                              f"H/L = {steepness:.3f}, above the Miche breaking limit "
                              f"0.142 tanh(kh) = {limit:.3f} at depth {self.depth:g} m: "
                              "it will break at the paddle", SteepWaveWarning, stacklevel=4)
        if self.absorbing:
            self.d = waves.evanescent_sum(wave.omega, self.depth, g)

    def band(self):
        """The frequencies [Hz] the paddle makes: its signal's band, or 0.5 to
        3 times a regular wave's frequency."""
        sig = self.signal
        if sig is not None and getattr(sig, "f_min", None):
            return sig.f_min, sig.f_max
        f = 1.0 / (sig.peak_period() if sig is not None else self.wave.period)
        return 0.5 * f, 3.0 * f

    def broadband(self):
        """The broadband absorber's filter, fitted once per paddle."""
        if self._broadband is None:
            lo, hi = self.band()
            f_peak = 1.0 / (self.signal.peak_period() if self.signal is not None
                            else self.wave.period)
            self._broadband = BroadbandGain(self.depth, self.g, lo, hi, f_peak)
        return self._broadband

    def describe(self):
        out = {"kind": self.kind, "x": self.x, "absorbing": self.absorbing,
               "stroke_amplitude_m": self.stroke, "ramp_s": self.ramp}
        if self.pump_back:
            out["pump_back"] = self.pump_back
        if self.signal is not None:
            out.update(wave=self.signal.describe(), transfer_function_at_peak=self.c0,
                       kh_peak=self.k * self.depth)
            if self.absorbing:
                out.update(gain=self.gain, feedback_every_steps=self.every,
                           drift_time_s=self.drift_time, evanescent_sum_D_at_peak=self.d)
                out.update(self._describe_broadband())
            return out
        if self.wave:
            out.update(height_m=self.wave.height, period_s=self.wave.period,
                       transfer_function=self.c0, kh=self.k * self.depth)
        if self.absorbing:
            out.update(gain=self.gain, feedback_every_steps=self.every,
                       drift_time_s=self.drift_time, evanescent_sum_D=self.d)
            out.update(self._describe_broadband())
        return out

    def _describe_broadband(self):
        if self.gain != "broadband":
            return {}
        f = self.broadband()
        kr = f.reflection(np.geomspace(f.f_lo, f.f_hi, 40))
        return {"broadband_band_hz": [f.f_lo, f.f_hi],
                "broadband_predicted_kr": {"max": float(kr.max()), "mean": float(kr.mean())}}

    def motion(self):
        """(type, amplitude, omega) of the prescribed law for libsph, or None."""
        if self.absorbing or self.wave is None or self.signal is not None:
            return None
        if self.kind == "piston":
            return "piston", self.stroke, self.wave.omega
        # clockwise rotation moves the top towards +x
        arm = self.depth - (self.hinge_z - self.bed)
        return "flap", -math.atan(self.stroke / arm), self.wave.omega


class BroadbandGain:
    """A causal filter whose response follows Eq. 26's exact gain over a band.

    The exact gain G = omega / C0(kh) of Eq. 26 belongs to one frequency; an
    irregular sea needs it at each. This is the filter
    F(s) = sqrt(g / h) Z1(s) Z2(s) / (P1(s) P2(s)), each factor a damped
    second-order section 1 + 2 zeta s / w + (s / w)^2 (zeros zeta >= 0.05,
    poles zeta >= 0.3: stable, no ringing), so that long waves get the
    long-wave gain and the gain stays bounded above the band (at most 1.5
    times G at its top: the face gauge's noise is not amplified). Its
    sections are fitted by least squares (scipy) to the complex G over
    [f_lo, f_hi], and to G with a tenth of the weight below the band; in time
    it is integrated by the trapezoidal rule over whatever steps the run
    takes. A causal filter cannot match a real target at every frequency;
    ``reflection(f)`` is the re-reflection ``|1 - r| / |1 + r|`` (r = F / G) that
    its error leaves in linear theory.

    Parameters
    ----------
    depth, g : float
        Water depth [m] and gravity [m/s2].
    f_lo, f_hi : float
        The band fitted [Hz].
    f_peak : float
        The frequency the starting guesses are scaled by [Hz].
    """

    def __init__(self, depth: float, g: float, f_lo: float, f_hi: float, f_peak: float):
        from scipy import optimize, signal
        self.depth, self.g, self.f_lo, self.f_hi = float(depth), float(g), f_lo, f_hi
        self.b0 = math.sqrt(g / depth)
        om = 2.0 * math.pi * np.geomspace(f_lo, f_hi, 80)
        target = self.exact(om)
        om_above = 2.0 * math.pi * np.geomspace(f_hi, 20.0 * f_hi, 40)
        cap = 1.5 * target[-1]
        om_below = 2.0 * math.pi * np.geomspace(0.04 * f_lo, f_lo, 20)
        below = self.exact(om_below)

        def residual(p):
            r = self._response(p, 1j * om) / target - 1.0
            over = 3.0 * np.maximum(np.abs(self._response(p, 1j * om_above)) / cap - 1.0, 0.0)
            rb = 0.3 * (self._response(p, 1j * om_below) / below - 1.0)
            return np.concatenate([r.real, r.imag, over, rb.real, rb.imag])

        lw = math.log(2.0 * math.pi * f_peak)
        lo = [lw + math.log(0.1), -6.0] * 4
        hi = [lw + math.log(20.0), 3.0] * 4
        best = None
        # fixed starts (section frequencies in peak frequencies): the same fit
        # every time; they all end at the same optimum for the flumes tried
        for a, b, c in ((1.0, 1.0, 1.0), (1.0, 2.0, 3.0), (2.0, 4.0, 1.0)):
            p0 = [lw + math.log(a), -1.0, lw + math.log(2.0 * a), -1.0,
                  lw + math.log(b), -1.0, lw + math.log(c), -1.0]
            sol = optimize.least_squares(residual, p0, bounds=(lo, hi), max_nfev=3000)
            if best is None or sol.cost < best.cost:
                best = sol
        self.params = best.x
        num, den = self._polynomials(self.params)
        self.A, self.B, self.C, self.D = signal.tf2ss(num, den)
        self.n = self.A.shape[0]
        self.x = np.zeros(self.n)
        self.e_prev = 0.0
        self.t_prev = None

    def exact(self, omega: ArrayLike) -> np.ndarray:
        """Eq. 26's gain omega / C0(kh).

        Parameters
        ----------
        omega : array_like
            Angular frequencies [rad/s].

        Returns
        -------
        numpy.ndarray
            G [1/s].
        """
        return np.array([w / waves.piston_transfer(waves.wave_number(w, self.depth, self.g)
                                                     * self.depth)
                         for w in np.atleast_1d(omega)])

    @staticmethod
    def _sections(p):
        """(w, zeta) of the two zero sections, then the two pole sections."""
        floors = (0.05, 0.05, 0.3, 0.3)
        return [(math.exp(p[2 * k]), floors[k] + math.exp(p[2 * k + 1])) for k in range(4)]

    def _response(self, p, s):
        out = self.b0
        for k, (w, z) in enumerate(self._sections(p)):
            sec = 1.0 + 2.0 * z * s / w + (s / w) ** 2
            out = out * sec if k < 2 else out / sec
        return out

    def _polynomials(self, p):
        """Numerator and denominator in powers of s, highest first."""
        num, den = np.array([self.b0]), np.array([1.0])
        for k, (w, z) in enumerate(self._sections(p)):
            sec = [1.0 / w ** 2, 2.0 * z / w, 1.0]
            if k < 2:
                num = np.convolve(num, sec)
            else:
                den = np.convolve(den, sec)
        return num, den

    def response(self, omega: ArrayLike) -> np.ndarray:
        """The filter's complex response F(i omega).

        Parameters
        ----------
        omega : array_like
            Angular frequencies [rad/s].

        Returns
        -------
        numpy.ndarray
            F [1/s], complex.
        """
        return self._response(self.params, 1j * np.atleast_1d(np.asarray(omega, dtype=float)))

    def reflection(self, f: ArrayLike) -> np.ndarray:
        """The re-reflection the filter's error leaves, in linear theory.

        Parameters
        ----------
        f : array_like
            Frequencies [Hz].

        Returns
        -------
        numpy.ndarray
            ``|1 - r| / |1 + r|`` with r = F / G.
        """
        om = 2.0 * math.pi * np.atleast_1d(np.asarray(f, dtype=float))
        r = self.response(om) / self.exact(om)
        return np.abs(1.0 - r) / np.abs(1.0 + r)

    def output(self, e: float, t: float) -> float:
        """The filtered velocity, the state advanced from the previous call.

        Parameters
        ----------
        e : float
            The input at time t: Eq. 26's elevation error [m].
        t : float
            Time [s]; the trapezoidal rule spans the time since the last call.

        Returns
        -------
        float
            The correction velocity [m/s].
        """
        if self.t_prev is not None and t > self.t_prev:
            h = 0.5 * (t - self.t_prev)
            lhs = np.eye(self.n) - h * self.A
            rhs = self.x + h * (self.A @ self.x) + h * self.B[:, 0] * (self.e_prev + e)
            self.x = np.linalg.solve(lhs, rhs)
        self.e_prev, self.t_prev = float(e), float(t)
        return float(self.C[0] @ self.x + self.D[0, 0] * e)

    def state(self) -> dict:
        """The filter's memory, for the checkpoint."""
        return {"x": self.x.tolist(), "e_prev": self.e_prev, "t_prev": self.t_prev}

    def restore(self, st: dict) -> None:
        """Takes back the memory :meth:`state` gave.

        Parameters
        ----------
        st : dict
            What :meth:`state` returned.
        """
        self.x = np.array(st["x"], dtype=float)
        self.e_prev, self.t_prev = st["e_prev"], st["t_prev"]


class AbsorbingController:
    """Eq. 26 in the form u = u_target + G (eta_target + D X - eta_measured):
    with G = omega / C0 and no reflection this is exactly the plain piston
    velocity; with G = sqrt(g/h) it is the long-wave active absorption of
    DualSPHysics. With drift_time > 0, the mean level is taken out of the
    measured elevation and a slow term -X_mean / drift_time (X_mean the
    displacement from the neutral position, low-passed over two periods)
    keeps the paddle near its neutral position: zero, or, for a paddle that
    pumps back, the overtopped volume over the depth."""

    def __init__(self, paddle, state=None):
        self.p = paddle
        self.amp = paddle.stroke
        self.omega = 2.0 * math.pi / paddle.wave.period if paddle.signal is None else \
            2.0 * math.pi / paddle.signal.peak_period()
        self.filter = None
        if paddle.gain == "exact":
            self.gain = self.omega / paddle.c0
        else:
            self.gain = math.sqrt(paddle.g / paddle.depth)
        if paddle.gain == "broadband":
            self.filter = paddle.broadband()
        self.filter_time = 2.0 * (2.0 * math.pi / self.omega)
        self.x_mean = 0.0
        self.eta_mean = 0.0
        self.steps = 0
        self.velocity = 0.0
        if state:
            self.x_mean, self.eta_mean = state["x_mean"], state["eta_mean"]
            self.steps, self.velocity = state["steps"], state["velocity"]
            if self.filter is not None:
                self.filter.restore(state["filter"])

    def state(self):
        out = {"x_mean": self.x_mean, "eta_mean": self.eta_mean, "steps": self.steps,
               "velocity": self.velocity}
        if self.filter is not None:
            out["filter"] = self.filter.state()
        return out

    def target(self, t, x_disp):
        """(the elevation the face should see, u_target) of the generated wave
        at time t with the paddle at x_disp: the progressive elevation plus
        the evanescent one, D X (Eq. 26). A signal's own motion X_t gets each
        component's D; only the absorbing part of the motion, x_disp - X_t,
        takes D at the peak frequency."""
        if self.p.signal is not None:
            eta, u, x_t, evan = self.p.signal.face(t, self.p.ramp)
            return eta + evan + self.p.d * (x_disp - x_t), u
        r, dr = ramp(t, self.p.ramp)
        s, c = math.sin(self.omega * t), math.cos(self.omega * t)
        return (r * self.amp * self.p.c0 * c + self.p.d * x_disp,
                dr * self.amp * s + r * self.amp * self.omega * c)

    def command(self, t, x_disp, eta_measured, dt, neutral=0.0):
        """Paddle velocity for the coming step from the paddle displacement
        and the elevation measured at its face. The feedback acts on the
        waves, not on the mean level: a set-up of a millimetre would otherwise
        walk the paddle away by centimetres (gain times drift time). neutral
        [m] is the position the drift term steers the mean to; the waves are
        made and absorbed about it."""
        eta_t, u_t = self.target(t, x_disp - neutral)
        a = min(1.0, dt / self.filter_time)
        if self.p.drift_time > 0.0:
            self.eta_mean += a * (eta_measured - self.eta_mean)
            self.x_mean += a * (x_disp - neutral - self.x_mean)
        error = eta_t - (eta_measured - self.eta_mean)  # Eq. 26
        u = u_t + (self.gain * error if self.filter is None else self.filter.output(error, t))
        if self.p.drift_time > 0.0:
            u -= self.x_mean / self.p.drift_time
        self.velocity = u
        return u


class DrivenController:
    """A piston that follows a signal's displacement X(t) without feedback:
    the velocity over the coming step of length dt (the last one's) takes the
    paddle from where it is to X(t + dt), so that it never drifts from the
    target. It has no state of its own (nothing to checkpoint)."""

    def __init__(self, paddle, state=None):
        self.p = paddle

    def state(self):
        return {}

    def command(self, t, x_disp, eta_measured, dt, neutral=0.0):
        sig = self.p.signal
        if dt <= 0.0:
            return float(sig.velocity(t, self.p.ramp)[0])
        return (float(sig.displacement(t + dt, self.p.ramp)[0]) - x_disp) / dt
