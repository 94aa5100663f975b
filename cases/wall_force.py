"""Regular non-breaking waves against a vertical wall: the standing wave's
load on the wall and the pressure on its face against linear standing-wave
theory, and the crest force against Sainflou's formula.

An absorbing piston sends H = 0.05 m, T = 1.4 s waves (kd = 0.875, H/L =
0.023) over 0.3 m of water to a wall 3 m away; the paddle absorbs what the
wall sends back, so the wall sees a steady standing wave of height 2H.
Linear theory gives the wall's dynamic pressure amplitude
rho g H cosh(k z) / cosh(k d) at height z above the bed and, integrated up
to the still-water level, the force amplitude rho g H tanh(k d) / k."""
import math

import numpy as np

from sphtank import waves
from sphtank.case import Case, main
from sphtank.flume import arrival, flume, regular, wavelength
from sphtank.plots import figure, save

RHO, G = 1000.0, 9.81
DEPTH = 0.3
WAVE = regular(0.05, 1.4)
WALL_X = 3.0             # the wall's face
LENGTH = WALL_X + 0.2    # the wall is a 0.2 m thick solid in front of the tank's end
SENSORS = (0.05, 0.15, 0.25)  # transducer heights above the bed [m]
GAUGE = WALL_X - 0.06    # elevation just in front of the wall
PERIODS = 8


def linear_force_amplitude(height, period, depth):
    """rho g H tanh(k d) / k: the standing wave's load per metre [N/m]."""
    k = waves.wave_number(2.0 * math.pi / period, depth)
    return RHO * G * height * math.tanh(k * depth) / k


def linear_pressure_amplitude(height, period, depth, z):
    """rho g H cosh(k z) / cosh(k d) at z above the bed [Pa]."""
    k = waves.wave_number(2.0 * math.pi / period, depth)
    return RHO * G * height * math.cosh(k * z) / math.cosh(k * depth)


def sainflou_crest_force(height, period, depth):
    """Sainflou (1928): under the crest the pressure rises linearly from
    zero at H + h0 above the still level to rho g d + p1 at the bed, with
    the orbit's centre raised by h0 = pi H^2 / L coth(kd) and p1 = rho g H /
    cosh(kd); returns that force minus the still water's rho g d^2 / 2."""
    k = waves.wave_number(2.0 * math.pi / period, depth)
    h0 = k * height ** 2 / 2.0 / math.tanh(k * depth)  # pi H^2 / L coth(kd)
    p1 = RHO * G * height / math.cosh(k * depth)
    return 0.5 * (depth + height + h0) * (RHO * G * depth + p1) - 0.5 * RHO * G * depth ** 2


def amplitudes(t, y, period, t0, t1):
    """Half the crest-to-trough range of y in each whole period of [t0, t1]."""
    out = []
    start = t0
    while start + period <= t1 + 1e-9:
        w = (t >= start) & (t < start + period) & np.isfinite(y)
        if np.count_nonzero(w) > 10:
            out.append(0.5 * (y[w].max() - y[w].min()))
        start += period
    return np.array(out)


class WallForce(Case):
    name = "wall_force"
    description = "standing wave on a vertical wall: force and pressures vs linear theory"
    # H/dx 2.5 (the wave flume's coarse 1.7): a run of about a minute
    coarse_dx = 0.02
    output_every = 1.0
    # the wave train has built up at the wall; the wall's reflection is at
    # the paddle (and absorbed) two crossings later
    window_start = arrival(WALL_X, WAVE, DEPTH) + WAVE.period
    t_end = window_start + PERIODS * WAVE.period
    assumptions = {"depth_m": DEPTH, "wall_x_m": WALL_X, "sensors_z_m": SENSORS,
                   "wavelength_m": wavelength(WAVE, DEPTH),
                   "paddle": "absorbing piston: the wall's reflection is absorbed",
                   "reference": "linear standing-wave theory; Sainflou (1928) at the crest"}

    def scene(self, dx, variant, paper):
        s = flume(dx, DEPTH, LENGTH, WAVE, self.name, absorbing=True)
        s.solid([(WALL_X, 0.0), (WALL_X, DEPTH + 0.35), (LENGTH, DEPTH + 0.35),
                 (LENGTH, 0.0)], name="wall")
        s.force("wall", about=(WALL_X, 0.0))
        for z in SENSORS:
            s.pressure_sensor(WALL_X, z, name=f"z{z:.2f}")
        s.gauge(GAUGE)
        return s

    def metrics(self, result, variant):
        t, T, t0 = result.t, WAVE.period, self.window_start
        fx = result.column("force_wall_x")
        amp = amplitudes(t, fx, T, t0, t[-1])
        theory = linear_force_amplitude(WAVE.height, T, DEPTH)
        out = {"force_amplitude_N_per_m": float(amp.mean()) if amp.size else None,
               "force_amplitude_theory_N_per_m": theory,
               "force_amplitude_error": float(amp.mean() / theory - 1.0) if amp.size else None,
               "force_periods": int(amp.size)}
        w = (t >= t0) & np.isfinite(fx)
        crest = float(fx[w].max() - 0.5 * RHO * G * DEPTH ** 2) if np.any(w) else None
        sf = sainflou_crest_force(WAVE.height, T, DEPTH)
        out.update({"crest_force_N_per_m": crest, "crest_force_sainflou_N_per_m": sf,
                    "crest_force_error_vs_sainflou": crest / sf - 1.0 if crest else None})
        for z in SENSORS:
            a = amplitudes(t, result.column(f"pressure_z{z:.2f}"), T, t0, t[-1])
            th = linear_pressure_amplitude(WAVE.height, T, DEPTH, z)
            out[f"pressure_z{z:.2f}_amplitude_error"] = \
                float(a.mean() / th - 1.0) if a.size else None
        eta = amplitudes(t, result.column(f"eta_x{GAUGE:.2f}"), T, t0, t[-1])
        # the standing wave's height at the wall is 2H (linear, full reflection)
        k = waves.wave_number(WAVE.omega, DEPTH)
        at_gauge = WAVE.height * abs(math.cos(k * (WALL_X - GAUGE)))
        out["wall_wave_height_error"] = float(eta.mean() / at_gauge - 1.0) if eta.size else None
        return out

    def plot(self, results, path):
        r = next(iter(results.values()))
        fig, ax = figure(2, 1, height=2.6)
        f0 = 0.5 * RHO * G * DEPTH ** 2
        amp = linear_force_amplitude(WAVE.height, WAVE.period, DEPTH)
        ax[0, 0].plot(r.t, r.column("force_wall_x") - f0, lw=1.0, label="sphtank")
        for s in (1, -1):
            ax[0, 0].axhline(s * amp, color="k", ls=":", lw=0.8,
                             label="linear theory" if s == 1 else None)
        ax[0, 0].axvline(self.window_start, color="0.6", lw=0.8)
        ax[0, 0].set_ylabel("Fx - rho g d^2/2 [N/m]", fontsize=8)
        ax[0, 0].legend(fontsize=7, loc="upper left")
        for z in SENSORS:
            ax[1, 0].plot(r.t, r.column(f"pressure_z{z:.2f}") - RHO * G * (DEPTH - z), lw=0.8,
                          label=f"z = {z:.2f} m")
        ax[1, 0].set_ylabel("p - hydrostatic [Pa]", fontsize=8)
        ax[1, 0].set_xlabel("t [s]")
        ax[1, 0].legend(fontsize=7, loc="upper left", ncol=3)
        ax[0, 0].set_title("wall force: standing wave on a vertical wall")
        save(fig, path)


CASE = WallForce()

if __name__ == "__main__":
    raise SystemExit(main(CASE))
