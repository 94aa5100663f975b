"""Wave overtopping of a smooth 1:3 dike in an irregular sea, against the
EurOtop (2018) mean-value formula for smooth slopes.

A JONSWAP sea (Hs 0.08 m, Tp 1.5 s, gamma 3.3) from an absorbing piston in
0.4 m of water meets a smooth 1:3 dike whose crest is Rc = 0.1 m above the
still level; the water that overtops the crest falls into a basin behind
it, and the paddle pumps it back (its mean position follows the overtopped
volume, Scene.piston's pump_back), so the still level holds. The incident
Hm0 and Tm-1,0 are separated from the dike's reflection at a three-gauge
array (sphtank.analysis.incident_reflected), and the mean discharge over
the record (more than 300 waves) is compared with EurOtop's Eqs. 5.10-5.11
for those waves, inside the band that the standard deviations of their
coefficients give at 90%."""
import math

import numpy as np

from sphtank import analysis
from sphtank.case import Case, main
from sphtank.plots import figure, save
from sphtank.scene import Scene
from sphtank.signals import IrregularWave

G = 9.81
DEPTH = 0.4
HS, TP, GAMMA = 0.08, 1.5, 3.3
RC = 0.1                 # crest freeboard [m]
COT = 3.0                # the dike's seaward slope 1:3
X_TOE = 3.2
X_CREST = X_TOE + COT * (DEPTH + RC)
X_LEE = X_CREST + 0.1    # the crest is 0.1 m wide; the section is at its landward edge
# The overtopped water falls into a basin as deep as the water (a laboratory's
# collection tank) and holds a whole EurOtop record's volume with room to
# spare: from a plateau just behind the crest it washed back over it
# (docs/numerics.md).
BASIN_Z = 0.1
LENGTH = X_LEE + 1.0
# the basin's end wall is the tank's: at 0.85 m a splash in the basin went over its top
HEIGHT = 1.0
DIKE = [(X_TOE, 0.0), (X_CREST, DEPTH + RC), (X_LEE, DEPTH + RC), (X_LEE, BASIN_Z),
        (LENGTH, BASIN_Z), (LENGTH, 0.0)]
# gauge spacing about Lp/10 and Lp/4 (Mansard & Funke's advice), Lp = 2.7 m
ARRAY = (1.6, 1.87, 2.27)
BAND = (0.5 / TP, 3.0 / TP)
WARM_UP = 15.0           # [s]: the slowest component in the band reaches the dike
RECORD = 400.0           # [s]: 312 waves of Tm 1.28 s (measured); one repeat period of the signal
N_COMPONENTS = int(round((BAND[1] - BAND[0]) * RECORD))

# EurOtop (2018) Eq. 5.10 (breaking waves) and 5.11 (its maximum, non-breaking),
# mean-value coefficients and their standard deviations
A_BREAK, B_BREAK, SD_A_BREAK, SD_B_BREAK = 0.023, 2.7, 0.003, 0.20
A_MAX, B_MAX, SD_A_MAX, SD_B_MAX = 0.09, 1.5, 0.0135, 0.15
Z90 = 1.645              # the two-sided 90% band of a normal distribution


def sea(seed=0):
    return IrregularWave(HS, TP, spectrum="jonswap", gamma=GAMMA, seed=seed, n=N_COMPONENTS,
                         f_min=BAND[0], f_max=BAND[1])


def eurotop_discharge(hm0, tm10, cot_alpha, rc, z=0.0):
    """Mean overtopping discharge [m^3/s/m] of a smooth slope, EurOtop (2018)
    Eqs. 5.10-5.11 (no berm, normal incidence, smooth: every gamma 1), with
    each coefficient moved by z of its standard deviations in the direction
    that raises q (z = 0: the mean value; z = +-1.645: the 90% band)."""
    tan_a = 1.0 / cot_alpha
    xi = tan_a / math.sqrt(2.0 * math.pi * hm0 / (G * tm10 ** 2))  # Iribarren, Lm-1,0
    scale = math.sqrt(G * hm0 ** 3)
    breaking = (A_BREAK + z * SD_A_BREAK) / math.sqrt(tan_a) * xi * \
        math.exp(-((B_BREAK - z * SD_B_BREAK) * rc / (xi * hm0)) ** 1.3)
    maximum = (A_MAX + z * SD_A_MAX) * math.exp(-((B_MAX - z * SD_B_MAX) * rc / hm0) ** 1.3)
    return scale * min(breaking, maximum), xi


def _tm10(sep, band):
    f, s = sep["f"], sep["S_incident"]
    keep = (f >= band[0]) & (f <= band[1]) & np.isfinite(s) & (f > 0)
    m0 = np.sum(s[keep])
    return float(np.sum(s[keep] / f[keep]) / m0)


class OvertoppingIrregular(Case):
    name = "overtopping_irregular"
    description = "irregular sea on a smooth 1:3 dike: mean overtopping vs EurOtop (2018)"
    # Hs/dx 2.7: 300 waves in about 50 minutes on one thread
    coarse_dx = 0.03
    output_every = 25.0
    gauge_every = 0.05
    t_end = WARM_UP + RECORD
    assumptions = {"depth_m": DEPTH, "freeboard_m": RC, "slope": f"1:{COT:g}, smooth",
                   "dike_vertices_m": DIKE, "spectrum": "JONSWAP", "hs_m": HS, "tp_s": TP,
                   "gamma": GAMMA, "components": N_COMPONENTS, "band_hz": BAND,
                   "gauge_array_m": ARRAY, "window": f"{WARM_UP} s to the end",
                   "reference": "EurOtop (2018) Eqs. 5.10-5.11, mean value, gammas 1",
                   "absorption": "Eq. 26, exact gain at the peak frequency"}

    def scene(self, dx, variant, paper):
        s = Scene(dx=dx, depth=DEPTH, name=self.name)
        s.tank(length=LENGTH, height=HEIGHT)
        # the paddle's mean position follows the overtopped volume: the return pump
        s.piston(wave=sea(), absorbing=True, pump_back="crest")
        s.solid(DIKE, name="dike")
        s.fill(x1=X_CREST)
        for x in ARRAY:
            s.gauge(x)
        # from the basin's floor: water that clings to the crest's landward
        # face on its way down has overtopped too
        s.overtopping(X_LEE, z_min=BASIN_Z, name="crest")
        return s

    def metrics(self, result, variant):
        t, t0 = result.t, WARM_UP
        recs = [result.column(f"eta_x{x:.2f}") for x in ARRAY]
        sep = analysis.incident_reflected(t, recs, ARRAY, DEPTH, t0=t0, f_band=BAND)
        hm0, tm10 = sep["hm0_incident"], _tm10(sep, BAND)
        waves_at_array = analysis.zero_crossing(t, recs[0], t0)["n_waves"]
        vol = result.column("crest_volume")
        w = t >= t0
        q = float((vol[w][-1] - vol[w][0]) / (t[w][-1] - t[w][0]))
        # the pump-back keeps the level to within the paddle's lag; a level
        # that fell would raise the freeboard, so EurOtop at the measured
        # level is reported beside
        late = t >= t[-1] - 50.0
        level = float(np.mean(recs[0][late]))
        mean, xi = eurotop_discharge(hm0, tm10, COT, RC)
        lo, _ = eurotop_discharge(hm0, tm10, COT, RC, z=-Z90)
        hi, _ = eurotop_discharge(hm0, tm10, COT, RC, z=Z90)
        return {"hm0_incident_m": hm0, "tm10_incident_s": tm10, "kr": sep["kr"],
                "iribarren": xi, "rc_over_hm0": RC / hm0, "waves": int(waves_at_array),
                "q_m3_per_s_per_m": q, "q_eurotop_m3_per_s_per_m": mean,
                "q_eurotop_90_low": lo, "q_eurotop_90_high": hi,
                "q_over_eurotop": q / mean if mean > 0 else None,
                "level_last_50s_m": level,
                "q_eurotop_at_that_level": eurotop_discharge(hm0, tm10, COT, RC - level)[0],
                "inside_eurotop_90": bool(lo <= q <= hi),
                "overtopped_volume_m3_per_m": float(vol[-1])}

    def plot(self, results, path):
        r = next(iter(results.values()))
        fig, ax = figure(2, 1, height=2.6)
        ax[0, 0].plot(r.t, 1000 * r.column(f"eta_x{ARRAY[0]:.2f}"), lw=0.5)
        ax[0, 0].set_ylabel(f"eta [mm], x = {ARRAY[0]:.2f} m", fontsize=8)
        ax[0, 0].set_title("irregular sea on a smooth 1:3 dike: overtopped volume")
        ax[1, 0].plot(r.t, 1000 * r.column("crest_volume"), lw=1.0, label="sphtank")
        m = getattr(r, "metrics", None) or {}
        if m.get("q_eurotop_m3_per_s_per_m"):
            tt = np.array([WARM_UP, r.t[-1]])
            v0 = float(np.interp(WARM_UP, r.t, r.column("crest_volume")))
            for key, style, label in (("q_eurotop_m3_per_s_per_m", "k-", "EurOtop mean"),
                                      ("q_eurotop_90_low", "k:", "90% band"),
                                      ("q_eurotop_90_high", "k:", None)):
                ax[1, 0].plot(tt, 1000 * (v0 + m[key] * (tt - WARM_UP)), style, lw=0.8,
                              label=label)
        ax[1, 0].set_ylabel("volume over the crest [l/m]", fontsize=8)
        ax[1, 0].set_xlabel("t [s]")
        ax[1, 0].legend(fontsize=7, loc="upper left")
        save(fig, path)


CASE = OvertoppingIrregular()

if __name__ == "__main__":
    raise SystemExit(main(CASE))
