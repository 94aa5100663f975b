"""Active absorption of an irregular sea: a JONSWAP sea (Hs 0.06 m, Tp 1.4 s)
in a 6 m flume closed by a wall, which sends it all back to the paddle. The
paddle absorbs it with the broadband absorber (the exact gain followed over
the band by a fitted filter), with the long-wave gain sqrt(g/h), or not at
all (a general paddle, which re-reflects it); a fourth run replaces the wall
by a damping zone, so that its incident sea is what the paddle makes when
nothing comes back. At a three-gauge array 2 m from the wall the incident
and reflected seas are separated in frequency, from when the wall's
reflection has come back to the paddle twice."""
import math

import numpy as np

from sphtank import analysis, waves
from sphtank.case import Case, main
from sphtank.plots import figure, save
from sphtank.scene import Scene
from sphtank.signals import IrregularWave

DEPTH = 0.45
HS, TP, GAMMA = 0.06, 1.4, 3.3
LENGTH = 6.0      # paddle to wall [m]
ZONE = 3.0        # the zone variant's damping zone, beyond the wall's place
BAND = (0.5 / TP, 3.0 / TP)
KR_BAND = (0.7 / TP, 1.5 / TP)  # where the paddle's re-reflection is reported
# Mansard & Funke's spacing (Lp/10, Lp/4; Lp = 2.6 m), its centre 2 m from the wall
ARRAY = (3.8, 4.06, 4.46)
RAMP = 2.0 * TP
# the wall's reflection back at the paddle twice: two round trips at the
# peak's group velocity
WINDOW_START = RAMP + 4.0 * LENGTH / waves.group_velocity(TP, DEPTH)
PEAK_PERIODS = 70  # recorded
# one repeat period of the signal covers the whole run
N_COMPONENTS = int(math.ceil((BAND[1] - BAND[0]) * (WINDOW_START + PEAK_PERIODS * TP + 5.0)))


def sea():
    return IrregularWave(HS, TP, spectrum="jonswap", gamma=GAMMA, seed=0, n=N_COMPONENTS,
                         f_min=BAND[0], f_max=BAND[1])


class AbsorbingIrregular(Case):
    name = "absorbing_irregular"
    description = "irregular sea against a wall: broadband vs long-wave gain vs general paddle"
    coarse_dx = 0.04
    output_every = 5.0
    gauge_every = 0.05
    variants = ("broadband", "long_wave", "general", "zone")
    t_end = WINDOW_START + PEAK_PERIODS * TP
    assumptions = {"depth_m": DEPTH, "flume_length_m": LENGTH, "spectrum": "JONSWAP",
                   "hs_m": HS, "tp_s": TP, "gamma": GAMMA, "components": N_COMPONENTS,
                   "band_hz": BAND, "gauge_array_m": ARRAY,
                   "window_s": [WINDOW_START, WINDOW_START + PEAK_PERIODS * TP],
                   "zone_variant": f"broadband absorber, {ZONE} m damping zone in place of "
                                   "the wall",
                   "paddle_kr": "sqrt((m0 incident - m0 incident of the zone run) / m0 "
                                "reflected) over 0.7-1.5 fp: the energy the paddle sends "
                                "back, estimated"}

    def scene(self, dx, variant, paper):
        s = Scene(dx=dx, depth=DEPTH, name=f"{self.name}/{variant}")
        zone = variant == "zone"
        s.tank(length=LENGTH + (ZONE if zone else 0.0), height=DEPTH + 0.35)
        s.piston(wave=sea(), absorbing=variant != "general",
                 gain="long_wave" if variant == "long_wave" else "broadband")
        s.fill()
        if zone:
            s.damping_zone(LENGTH, LENGTH + ZONE)
        for x in ARRAY:
            s.gauge(x)
        return s

    def metrics(self, result, variant):
        recs = [result.column(f"eta_x{x:.2f}") for x in ARRAY]
        sep = analysis.incident_reflected(result.t, recs, ARRAY, DEPTH, t0=WINDOW_START,
                                          f_band=BAND)
        f = sep["f"]
        df = f[1] - f[0]
        band = (f >= KR_BAND[0]) & (f <= KR_BAND[1]) & np.isfinite(sep["S_incident"])
        pad = result.column("paddle_x")
        keep = result.t >= WINDOW_START
        stroke = result.info["scene"]["paddles"][0]["stroke_amplitude_m"]
        return {"hm0_incident_m": sep["hm0_incident"],
                "hm0_incident_error": sep["hm0_incident"] / HS - 1.0,
                "hm0_reflected_m": sep["hm0_reflected"], "kr": sep["kr"],
                "m0_incident_kr_band": float(np.sum(sep["S_incident"][band]) * df),
                "m0_reflected_kr_band": float(np.sum(sep["S_reflected"][band]) * df),
                "paddle_mean_m": float(np.nanmean(pad[keep])),
                "paddle_mean_over_stroke": float(np.nanmean(pad[keep])) / stroke,
                "paddle_max_excursion_m": float(np.nanmax(np.abs(pad))),
                "peak_periods_recorded": float((result.t[-1] - WINDOW_START) / TP)}

    def compare(self, results):
        out = {f"{v}_hm0_incident_error": r.metrics["hm0_incident_error"]
               for v, r in results.items()}
        if "zone" not in results:
            return out
        z = results["zone"].metrics
        for v, r in results.items():
            if v == "zone":
                continue
            m = r.metrics
            out[f"{v}_hm0_vs_zone"] = m["hm0_incident_m"] / z["hm0_incident_m"] - 1.0
            extra = max(m["m0_incident_kr_band"] - z["m0_incident_kr_band"], 0.0)
            out[f"{v}_paddle_kr"] = math.sqrt(extra / m["m0_reflected_kr_band"])
        return out

    def plot(self, results, path):
        fig, ax = figure(1, 2, height=3.2, width=11.0)
        for v, r in results.items():
            recs = [r.column(f"eta_x{x:.2f}") for x in ARRAY]
            sep = analysis.incident_reflected(r.t, recs, ARRAY, DEPTH, t0=WINDOW_START,
                                              f_band=BAND)
            f, s = sep["f"], sep["S_incident"]
            # a running mean over 0.05 Hz for a readable curve
            k = max(1, int(round(0.05 / (f[1] - f[0]))))
            ax[0][0].plot(f, np.convolve(np.nan_to_num(s), np.ones(k) / k, "same"), lw=0.9,
                          label=f"{v} (Hm0 {sep['hm0_incident']:.4f} m)")
            ax[0][1].plot(r.t, r.column("paddle_x"), lw=0.6, label=v)
        target = sea().setup(DEPTH, waves.G)
        f = np.linspace(BAND[0], BAND[1], 300)
        ax[0][0].plot(f, target.density(f), "k--", lw=0.8, label=f"target (Hs {HS} m)")
        ax[0][0].set_xlim(0, 2.5)
        ax[0][0].set_xlabel("f [Hz]")
        ax[0][0].set_ylabel("incident S [m²/Hz]")
        ax[0][0].legend(fontsize=7)
        ax[0][1].set_xlabel("t [s]")
        ax[0][1].set_ylabel("paddle displacement [m]")
        ax[0][1].legend(fontsize=7)
        save(fig, path)


CASE = AbsorbingIrregular()

if __name__ == "__main__":
    raise SystemExit(main(CASE))
