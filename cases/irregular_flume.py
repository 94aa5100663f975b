"""An irregular sea in the paper's flume: JONSWAP Hs = 0.06 m, Tp = 1.4 s,
gamma = 3.3 from an absorbing piston, depth 0.45 m, a 3 m damping zone at the
far end, and a three-gauge array 2 m from the paddle. The incident spectrum
is separated from the reflected one at the array (least squares in
frequency) and its Hm0 and Tp compared with the target; the record covers
one repeat period of the signal, 150 peak periods.

The paddle absorbs with the exact gain of Eq. 26 at the peak frequency
(right at fp only) and each component's own evanescent term; run.json
gives the incident energy band by band against the target's (see
docs/validation.md)."""
import os

import numpy as np

from sphtank import analysis, output, waves
from sphtank.case import Case, main
from sphtank.plots import figure, save
from sphtank.runner import RunResult
from sphtank.scene import Scene
from sphtank.signals import IrregularWave

DEPTH = 0.45
HS, TP, GAMMA = 0.06, 1.4, 3.3
LENGTH, ZONE = 12.0, 3.0
PEAK_PERIODS = 150  # the record: one repeat period of the signal
BAND = (0.5 / TP, 3.0 / TP)
# gauge spacing about Lp/10 and Lp/4 (Mansard & Funke's advice), Lp = 2.6 m
ARRAY = (2.0, 2.26, 2.66)
# components: 150 Tp repeat period means df = 1 / (150 Tp) over 2.5 fp
N_COMPONENTS = int(round((BAND[1] - BAND[0]) * PEAK_PERIODS * TP))
WARM_UP = 15.0  # [s]: the slowest component in the band reaches the array, the ramp is done
# where the incident energy goes missing: the peak's propagation loss and the
# short components the particle spacing cannot carry (in peak frequencies)
ENERGY_BANDS = ((0.5, 0.8), (0.8, 1.2), (1.2, 2.0), (2.0, 3.0))


def sea(seed=0):
    return IrregularWave(HS, TP, spectrum="jonswap", gamma=GAMMA, seed=seed, n=N_COMPONENTS,
                         f_min=BAND[0], f_max=BAND[1])


def incident(result):
    """The incident/reflected separation at the array over the record."""
    recs = [result.column(f"eta_x{x:.2f}") for x in ARRAY]
    return analysis.incident_reflected(result.t, recs, ARRAY, DEPTH, t0=WARM_UP, f_band=BAND)


def energy_by_band(sep):
    """Incident energy over the target's in each of ENERGY_BANDS."""
    f, s = sep["f"], sep["S_incident"]
    target = sea()
    fp = 1.0 / TP
    out = {}
    for lo, hi in ENERGY_BANDS:
        k = (f >= lo * fp) & (f < hi * fp) & np.isfinite(s)
        out[f"{lo:g}-{hi:g} fp"] = float(np.sum(s[k]) / np.sum(target.density(f[k])))
    return out


def target_elevation(x, t):
    """The target sea propagated to x by linear theory, at the times t."""
    w = sea().setup(DEPTH, waves.G)
    k = np.array([waves.wave_number(om, DEPTH) for om in w.omega])
    return np.cos(np.outer(t, w.omega) - k * x + w.phase) @ w.amp


def linear_hm0(x, t0, t1, dt=0.05):
    """4 sigma of the target sea at x over [t0, t1]: Hs itself over a whole
    repeat period, less or more over a part of it (the components' beats)."""
    return float(4.0 * np.std(target_elevation(x, np.arange(t0, t1, dt))))


class IrregularFlume(Case):
    """calibrate_from: the folder of a finished run of this case; the sea is
    then corrected component by component for the incident spectrum that
    run measured at the array (IrregularWave.calibrated), as a laboratory
    calibrates its paddle signal."""
    name = "irregular_flume"
    description = "JONSWAP sea (Hs 0.06 m, Tp 1.4 s) in the paper's flume: incident Hm0, Tp"
    coarse_dx = 0.04
    output_every = 2.0
    gauge_every = 0.05
    t_end = WARM_UP + PEAK_PERIODS * TP
    base_assumptions = {"depth_m": DEPTH, "flume_length_m": LENGTH, "zone_m": ZONE,
                        "spectrum": "JONSWAP", "hs_m": HS, "tp_s": TP, "gamma": GAMMA,
                        "components": N_COMPONENTS, "band_hz": BAND, "gauge_array_m": ARRAY,
                        "window": f"{WARM_UP} s to the end (one repeat period of the signal)",
                        "absorption": "Eq. 26, exact gain at the peak frequency"}

    def __init__(self, calibrate_from=None):
        self.calibrate_from = calibrate_from

    @property
    def assumptions(self):
        if self.calibrate_from is None:
            return self.base_assumptions
        return dict(self.base_assumptions, calibrated_from=os.path.abspath(self.calibrate_from))

    def wave(self):
        if self.calibrate_from is None:
            return sea()
        header, table = output.read_csv(os.path.join(self.calibrate_from, "gauges.csv"))
        sep = incident(RunResult(self.calibrate_from, header, table, {}, None))
        return sea().calibrated(sep["f"], sep["S_incident"])

    def scene(self, dx, variant, paper):
        s = Scene(dx=dx, depth=DEPTH, name=self.name)
        s.tank(length=LENGTH, height=DEPTH + 0.35)
        s.piston(wave=self.wave(), absorbing=True)
        s.fill()
        s.damping_zone(LENGTH - ZONE, LENGTH)
        for x in ARRAY:
            s.gauge(x)
        return s

    def metrics(self, result, variant):
        t0 = WARM_UP
        t1 = float(result.t[-1])
        recs = [result.column(f"eta_x{x:.2f}") for x in ARRAY]
        sep = incident(result)
        sp = analysis.spectrum(result.t, recs[0], t0=t0, segment=30.0)
        ws = analysis.wave_statistics(result.t, recs[0], t0=t0)
        pad = result.column("paddle_x")
        stroke = result.info["scene"]["paddles"][0]["stroke_amplitude_m"]
        linear = linear_hm0(ARRAY[0], t0, t1)
        return {"hm0_incident_m": sep["hm0_incident"],
                "hm0_incident_error": sep["hm0_incident"] / HS - 1.0,
                "hm0_linear_window_m": linear,
                "hm0_incident_vs_linear_window": sep["hm0_incident"] / linear - 1.0,
                "tp_s": sp["tp"], "tp_error": sp["tp"] / TP - 1.0,
                "hm0_gauge1_m": sp["hm0"], "tm_10_s": sp["tm_10"], "tm02_s": sp["tm02"],
                "incident_energy_over_target": energy_by_band(sep),
                "kr": sep["kr"], "h_third_gauge1_m": ws["h_third"],
                "h_max_gauge1_m": ws["h_max"], "n_waves_gauge1": ws["n_waves"],
                "paddle_mean_m": float(np.nanmean(pad[result.t >= t0])),
                "paddle_mean_over_stroke": float(np.nanmean(pad[result.t >= t0])) / stroke,
                "peak_periods_recorded": (result.t[-1] - t0) / TP}

    def plot(self, results, path):
        r = next(iter(results.values()))
        fig, ax = figure(1, 2, height=3.2, width=11.0)
        recs = [r.column(f"eta_x{x:.2f}") for x in ARRAY]
        sp = analysis.spectrum(r.t, recs[0], t0=WARM_UP, segment=30.0)
        target = sea().setup(DEPTH, waves.G)
        f = np.linspace(BAND[0], BAND[1], 400)
        a = ax[0][0]
        a.plot(sp["f"], sp["S"], label=f"gauge x = {ARRAY[0]} m (Hm0 {sp['hm0']:.4f} m)")
        a.plot(f, target.density(f), "k--", label=f"target JONSWAP (Hs {HS} m)")
        a.set_xlim(0, 2.5)
        a.set_xlabel("f [Hz]")
        a.set_ylabel("S [m²/Hz]")
        a.legend(fontsize=7)
        b = ax[0][1]
        m = r.t <= WARM_UP + 20 * TP
        b.plot(r.t[m], recs[0][m], lw=0.7)
        b.set_xlabel("t [s]")
        b.set_ylabel(f"eta at x = {ARRAY[0]} m [m]")
        save(fig, path)


CASE = IrregularFlume()

if __name__ == "__main__":
    raise SystemExit(main(CASE))
