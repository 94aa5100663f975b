"""The accuracy-cost study's flume as a case, so that `make study` runs its
points through the sweep (sphtank.sweep): the reference flume (H = 0.067 m,
T = 1.2 s, depth 0.45 m, absorbing piston, a damping zone one wavelength
long) with gauges at one and three wavelengths from the paddle and a
Mansard & Funke array in front of the zone. Parameters: hdx (H/dx) and quick
(1: a half-length flume for smoke tests); physics options are set per point
around the study's baseline."""
import math

from sphtank import analysis, waves
from sphtank.case import Case, main
from sphtank.flume import arrival
from sphtank.scene import Scene
from sphtank.wavemaker import RegularWave

DEPTH, HEIGHT, PERIOD = 0.45, 0.067, 1.2
WAVE = RegularWave(HEIGHT, PERIOD)
BASELINE = {"kernel": "wendland", "coefh": 1.4, "viscosity": "laminar", "sps": True,
            "delta": 0.0, "filter": "mls", "dt": "cfl", "cfl": 0.15, "coefsound": 10.0}
LAMBDA = 2 * math.pi / waves.wave_number(2 * math.pi / PERIOD, DEPTH)


def layout(quick):
    """(x at one wavelength, at three, Mansard & Funke gauges, length, zone)."""
    if quick:
        x = 0.5 * LAMBDA
        return x, x, (0.3 * LAMBDA, 0.4 * LAMBDA, 0.55 * LAMBDA), 1.5 * LAMBDA, 0.5 * LAMBDA
    x3 = 3 * LAMBDA
    # x12 ~ L/10, x13 ~ L/4
    return LAMBDA, x3, (x3 - 1.0, x3 - 0.8, x3 - 0.5), x3 + 0.5 + LAMBDA, LAMBDA


def flume(dx, options, length, zone):
    """The study's flume scene with the baseline physics changed by options."""
    s = Scene(dx=dx, depth=DEPTH, name="study")
    s.tank(length=length, height=0.8)
    s.piston(wave=WAVE, absorbing=True)
    s.fill()
    s.damping_zone(length - zone, length)
    s.physics(**dict(BASELINE, **options))
    return s


class Study(Case):
    name = "study"
    description = "accuracy-cost study flume: height and period errors, Kr"
    parameters = {"hdx": 2.5, "quick": 0}
    output_every = 1e3  # no snapshots but the first and last: the study times the run
    gauge_every = PERIOD / 40

    @property
    def coarse_dx(self):
        return HEIGHT / self.param("hdx")

    @property
    def t_end(self):
        quick = bool(self.param("quick"))
        return arrival(layout(quick)[1], WAVE, DEPTH) + (2.5 if quick else 3.2) * PERIOD

    def scene(self, dx, variant, paper):
        x1, x3, mf, length, zone = layout(bool(self.param("quick")))
        s = flume(dx, {}, length, zone)
        for x in sorted({x1, x3, *mf}):
            s.gauge(x)
        return s

    def metrics(self, result, variant):
        x1, x3, mf, _, _ = layout(bool(self.param("quick")))
        info = result.info
        out = {"dx_m": info["scene"]["dx_m"], "H_over_dx": HEIGHT / info["scene"]["dx_m"],
               "particles": info["particles"]["total"], "steps": info["steps"],
               "ns_per_particle_step_wall": info["ns_per_particle_step_wall"]}
        for label, x in (("1L", x1), ("3L", x3)):
            zc = analysis.zero_crossing(result.t, result.column(f"eta_x{x:.2f}"),
                                        t0=arrival(x, WAVE, DEPTH))
            out[f"height_error_{label}"] = zc["height"] / HEIGHT - 1.0
            out[f"period_error_{label}"] = zc["period"] / PERIOD - 1.0
        try:
            recs = [result.column(f"eta_x{x:.2f}") for x in mf]
            out["kr"] = analysis.reflection_mansard_funke(
                result.t, recs, mf, DEPTH, PERIOD, t0=arrival(x3, WAVE, DEPTH))["kr"]
        except ValueError:
            out["kr"] = float("nan")
        return out


CASE = Study()

if __name__ == "__main__":
    raise SystemExit(main(CASE))
