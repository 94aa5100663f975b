"""Solitary-wave run-up: a solitary wave H/d = 0.15 made by a piston after
Goring (1978) in 0.3 m of water runs up a plane 1:3 slope; its largest run-up
is compared with Synolakis's (1987) law for non-breaking solitary waves on a
plane beach, R/d = 2.831 sqrt(cot beta) (H/d)^(5/4), valid while
H/d < 0.818 (cot beta)^(-10/9) (0.24 here)."""
import math

import numpy as np

from sphtank.case import Case, main
from sphtank.plots import figure, save
from sphtank.scene import Scene
from sphtank.signals import SolitaryWave

DEPTH = 0.30
H_OVER_D = 0.15
COT = 3.0          # the slope 1:3
TOE = 5.0          # [m] from the paddle: the wave has formed by then
TOP = 0.35         # [m] above the still-water level: above any run-up
LENGTH = TOE + COT * (DEPTH + TOP) + 0.5
GAUGE = 2.5        # the incident wave's height, before the slope
SLOPE = [(TOE, 0.0), (TOE + COT * (DEPTH + TOP), DEPTH + TOP), (LENGTH, DEPTH + TOP),
         (LENGTH, 0.0)]


def synolakis(h_over_d, cot=COT):
    """Synolakis (1987), the run-up law: maximum run-up over depth."""
    return 2.831 * math.sqrt(cot) * h_over_d ** 1.25


def breaking_limit(cot=COT):
    """Synolakis (1987): the largest H/d that does not break on run-up."""
    return 0.818 * cot ** (-10.0 / 9.0)


class SolitaryRunup(Case):
    name = "solitary_runup"
    description = "solitary wave H/d = 0.15 on a 1:3 slope: run-up vs Synolakis (1987)"
    # H/dx 3, 20 particles in the depth
    coarse_dx = 0.015
    output_every = 0.5
    parameters = {"H_over_d": H_OVER_D}

    def wave(self):
        return SolitaryWave(self.param("H_over_d") * DEPTH)

    @property
    def t_end(self):
        w = self.wave().setup(DEPTH, 9.81)
        # the crest passes the paddle at t0, reaches the toe at the
        # celerity, then runs up and falls back within about 2 s
        return w.t0 + TOE / w.c + 2.5

    @property
    def assumptions(self):
        h = self.param("H_over_d")
        return {"depth_m": DEPTH, "H_over_d": h, "slope": f"1:{COT:g}", "toe_m": TOE,
                "reference": "Synolakis (1987), J. Fluid Mech. 185, the run-up law",
                "synolakis_runup_m": synolakis(h) * DEPTH,
                "non_breaking_limit_H_over_d": breaking_limit(),
                "runup_measure": "highest fluid particle within 2 dx of the slope, above "
                                 "the still-water level"}

    def scene(self, dx, variant, paper):
        s = Scene(dx=dx, depth=DEPTH, name=self.name)
        s.tank(length=LENGTH, height=DEPTH + TOP + 0.1)
        s.piston(wave=self.wave())
        s.solid(SLOPE, name="slope")
        s.fill()
        s.gauge(GAUGE)
        s.runup("slope")
        return s

    def metrics(self, result, variant):
        h = self.param("H_over_d")
        runup = result.column("runup_slope")
        eta = result.column(f"eta_x{GAUGE:.2f}")
        r = float(np.nanmax(runup))
        theory = synolakis(h) * DEPTH
        return {"runup_max_m": r, "synolakis_runup_m": theory,
                "runup_error": r / theory - 1.0,
                "incident_height_m": float(np.nanmax(eta)),
                "incident_height_error": float(np.nanmax(eta)) / (h * DEPTH) - 1.0,
                "non_breaking": bool(h < breaking_limit())}

    def plot(self, results, path):
        r = next(iter(results.values()))
        m = r.metrics
        fig, ax = figure(2, 1, height=2.6)
        ax[0, 0].plot(r.t, 1000 * r.column(f"eta_x{GAUGE:.2f}"), lw=1.0, label="sphtank")
        ax[0, 0].axhline(1000 * self.param("H_over_d") * DEPTH, color="k", ls=":",
                         label="target H")
        ax[0, 0].set_ylabel(f"eta [mm], x = {GAUGE} m")
        ax[0, 0].legend(fontsize=7)
        ax[1, 0].plot(r.t, 1000 * r.column("runup_slope"), lw=1.0, label="sphtank")
        ax[1, 0].axhline(1000 * m["synolakis_runup_m"], color="k", ls=":",
                         label="Synolakis (1987)")
        ax[1, 0].set_ylabel("run-up [mm]")
        ax[1, 0].set_xlabel("t [s]")
        ax[1, 0].legend(fontsize=7)
        ax[0, 0].set_title(f"solitary wave run-up, H/d = {self.param('H_over_d'):g}, "
                           f"slope 1:{COT:g}")
        save(fig, path)


CASE = SolitaryRunup()

if __name__ == "__main__":
    raise SystemExit(main(CASE))
