"""Building blocks of the paper's wave-flume cases: a flume scene with a
paddle, gauge statistics against the target wave, and the gauge plot."""
import math

import numpy as np

from . import analysis, waves
from .plots import figure, save
from .scene import Scene
from .wavemaker import RegularWave


def flume(dx, depth, length, wave, name, absorbing=False, gain="exact", height=None,
          zone=None, tau=None):
    """Scene of a flume with a piston at x = 0 and a wall at x = length.
    zone: damping-zone length [m] in front of the wall (None for none)."""
    s = Scene(dx=dx, depth=depth, name=name)
    s.tank(length=length, height=height or depth + 0.35)
    s.piston(wave=wave, absorbing=absorbing, gain=gain)
    s.fill()
    if zone:
        s.damping_zone(length - zone, length, **({} if tau is None else {"tau": tau}))
    return s


def arrival(x, wave, depth, ramp_periods=2.0):
    """Time when the wave train has built up at x: group travel plus the
    paddle ramp."""
    return x / waves.group_velocity(wave.period, depth) + ramp_periods * wave.period


def gauge_stats(result, x, wave, depth, t0, t1=None, name=None):
    """Zero-crossing height and period at the gauge at x over [t0, t1], their
    errors against the target, and Ar, Pd, RMSE against linear theory with
    the crest phase of a piston at x = 0."""
    t = result.t
    eta = result.column(name or f"eta_x{x:.2f}")
    zc = analysis.zero_crossing(t, eta, t0, t1)
    w = (t >= t0) & (t <= (t1 if t1 is not None else t[-1])) & np.isfinite(eta)
    theory = analysis.linear_elevation(t[w], x, wave.height, wave.period, depth)
    agree = analysis.agreement(eta[w], theory)
    return {"height_m": zc["height"], "height_error": zc["height"] / wave.height - 1.0,
            "period_s": zc["period"], "period_error": zc["period"] / wave.period - 1.0,
            "n_waves": zc["n_waves"], "Ar": agree["Ar"], "Pd": agree["Pd"],
            "RMSE_m": agree["RMSE"], "window_s": [t0, float(t[w][-1]) if np.any(w) else t0]}


def plot_gauges(results, gauges, wave, depth, path, title, theory=True):
    """One panel per gauge; every result (variant) on each panel."""
    fig, ax = figure(len(gauges), 1, height=2.4)
    for i, x in enumerate(gauges):
        a = ax[i, 0]
        for label, r in results.items():
            a.plot(r.t, 1000 * r.column(f"eta_x{x:.2f}"), lw=1.0, label=label or "sphtank")
        if theory:
            t = next(iter(results.values())).t
            a.plot(t, 1000 * analysis.linear_elevation(t, x, wave.height, wave.period, depth),
                   "k:", lw=0.8, label="linear theory")
        a.set_ylabel(f"eta [mm], x = {x:.2f} m", fontsize=8)
        a.legend(fontsize=7, loc="upper left", ncol=4)
    ax[-1, 0].set_xlabel("t [s]")
    ax[0, 0].set_title(title)
    save(fig, path)


def regular(height, period):
    return RegularWave(height=height, period=period)


def wavelength(wave, depth):
    return 2.0 * math.pi / waves.wave_number(wave.omega, depth)
