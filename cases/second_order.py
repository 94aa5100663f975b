"""Second-order generation: a regular wave near Ursell number 20 (H = 0.05 m,
T = 2 s in 0.3 m of water) made by a piston moving sinusoidally (order 1) and
with Madsen's (1971) second-harmonic motion (order 2). A sinusoidal piston
makes, besides the Stokes wave's bound second harmonic, a free one that
travels slower, so that the second harmonic beats along the flume; the
correction suppresses it. Along a gauge array spanning half the beat length,
the second-harmonic amplitude is compared with Stokes theory and its spread
along the array between the two generations."""
import math

import numpy as np

from sphtank import analysis, waves
from sphtank.case import Case, main
from sphtank.flume import flume
from sphtank.plots import figure, save
from sphtank.wavemaker import RegularWave

DEPTH = 0.30
HEIGHT, PERIOD = 0.05, 2.0
K = waves.wave_number(2 * math.pi / PERIOD, DEPTH)
K2 = waves.wave_number(4 * math.pi / PERIOD, DEPTH)  # the free second harmonic
BEAT = 2 * math.pi / (K2 - 2 * K)  # the free and bound harmonics' beat length [m]
GAUGES = tuple(round(1.0 + 0.5 * i, 2) for i in range(10))  # 1.0-5.5 m: half a beat
ZONE = 5.0  # 1.5 wavelengths of damping zone in front of the end wall
LENGTH = GAUGES[-1] + 1.0 + ZONE
RAMP = 2.0 * PERIOD
PERIODS = 6  # analysed at each gauge once the slower free harmonic is there


def settled(x):
    """When the free second harmonic (slower than the wave) has built up at x."""
    return x / waves.group_velocity(PERIOD / 2, DEPTH) + RAMP + PERIOD


class SecondOrder(Case):
    name = "second_order"
    description = "first- vs second-order (Madsen) generation of a Stokes wave at Ursell 20"
    # H/dx 2, 12 particles in the depth: dx 0.02 m (H/dx 2.5) measured the
    # same (second harmonic -0.02% / +40%, beat 6.3x smaller) at twice the cost
    coarse_dx = 0.025
    variants = ("order1", "order2")
    output_every = 1.0
    t_end = settled(GAUGES[-1]) + PERIODS * PERIOD

    @property
    def assumptions(self):
        return {"depth_m": DEPTH, "height_m": HEIGHT, "period_s": PERIOD,
                "ursell_number": HEIGHT * (2 * math.pi / K) ** 2 / DEPTH ** 3,
                "stokes_second_harmonic_m": waves.stokes_second_harmonic(HEIGHT, PERIOD, DEPTH),
                "madsen_second_harmonic_stroke_m":
                    waves.madsen_second_harmonic_stroke(HEIGHT, PERIOD, DEPTH),
                "beat_length_m": BEAT, "gauges_m": GAUGES, "zone_m": ZONE,
                "window": f"from the free harmonic's arrival at each gauge, {PERIODS} periods",
                "reference": "Stokes second-order theory for the measured first harmonic"}

    def scene(self, dx, variant, paper):
        wave = RegularWave(HEIGHT, PERIOD, order=2 if variant == "order2" else 1)
        s = flume(dx, DEPTH, LENGTH, wave, f"{self.name}/{variant}", zone=ZONE)
        for x in GAUGES:
            s.gauge(x)
        return s

    def metrics(self, result, variant):
        a1, a2 = [], []
        for x in GAUGES:
            t0 = settled(x)
            z = analysis.harmonics(result.t, result.column(f"eta_x{x:.2f}"), PERIOD, 3,
                                   t0=t0, t1=t0 + PERIODS * PERIOD)
            a1.append(abs(z[0]))
            a2.append(abs(z[1]))
        a1, a2 = np.array(a1), np.array(a2)
        # the bound harmonic of the wave the array measures (a2 goes with the
        # square of the first harmonic, which the flume makes 2-3% low); the
        # array's mean, as the first harmonic varies by +-10% from gauge to
        # gauge with the damping zone's few percent of reflection
        theory = waves.stokes_second_harmonic(2 * a1.mean(), PERIOD, DEPTH)
        return {"first_harmonic_m": a1.tolist(), "second_harmonic_m": a2.tolist(),
                "stokes_second_harmonic_m": theory,
                "second_harmonic_error": float(a2.mean() / theory - 1.0),
                "second_harmonic_spread": float((a2.max() - a2.min()) / theory),
                "first_harmonic_error": float(2 * a1.mean() / HEIGHT - 1.0)}

    def compare(self, results):
        out = {f"{v}_{k}": r.metrics[k] for v, r in results.items()
               for k in ("second_harmonic_error", "second_harmonic_spread")}
        if {"order1", "order2"} <= set(results):
            out["spread_ratio_order1_over_order2"] = \
                out["order1_second_harmonic_spread"] / out["order2_second_harmonic_spread"]
        return out

    def plot(self, results, path):
        fig, ax = figure(2, 1, height=3.0)
        for v, r in results.items():
            m = r.metrics
            ax[0, 0].plot(GAUGES, 1000 * np.array(m["second_harmonic_m"]), "o-", label=v)
            ax[1, 0].plot(r.t, 1000 * r.column(f"eta_x{GAUGES[-1]:.2f}"), lw=0.8, label=v)
        m = next(iter(results.values())).metrics
        ax[0, 0].axhline(1000 * m["stokes_second_harmonic_m"], color="k", ls=":",
                         label="Stokes, for the measured first harmonic")
        ax[0, 0].set_xlabel("x [m]")
        ax[0, 0].set_ylabel("second harmonic [mm]")
        ax[0, 0].set_title(f"second-order generation, H = {HEIGHT} m, T = {PERIOD} s, "
                           f"d = {DEPTH} m (beat length {BEAT:.1f} m)")
        ax[0, 0].legend(fontsize=7)
        ax[1, 0].set_xlabel("t [s]")
        ax[1, 0].set_ylabel(f"eta [mm], x = {GAUGES[-1]} m")
        ax[1, 0].legend(fontsize=7)
        save(fig, path)


CASE = SecondOrder()

if __name__ == "__main__":
    raise SystemExit(main(CASE))
