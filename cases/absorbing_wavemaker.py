"""Absorbing wavemaker (paper Fig. 1-2): regular waves H = 0.08 m, T = 1.5 s
in a flume closed by a wall. A general piston re-reflects the wave coming
back from the wall, so the standing wave keeps growing; the absorbing piston
of Eq. 26 absorbs it and the antinodes stay at about twice the incident
height. Run with the exact linear gain and with the long-wave gain."""
import numpy as np

from sphtank import analysis
from sphtank.case import Case, main
from sphtank.flume import arrival, flume, plot_gauges, regular, wavelength

DEPTH = 0.45
WAVE = regular(0.08, 1.5)
LAMBDA = wavelength(WAVE, DEPTH)
PAPER_LENGTH = 7.36  # puts the paper's node at x = 6.68 m a quarter wavelength from the wall
# Same standing-wave pattern, fewer particles; but 1.5 wavelengths also makes the
# general paddle resonant (sin kL = 0), so it grows here and beats at 7.36 m (README).
COARSE_LENGTH = 1.5 * LAMBDA
PERIODS = 15  # recorded after the reflection first returns to the paddle
# The general paddle's standing wave collapses from 2.6 x 2H: at the flume
# cases' 0.35 m of freeboard its splashes went over the end wall's top
GENERAL_HEIGHT = DEPTH + 0.8


def layout(length):
    """Gauges: antinodes half and one wavelength from the wall, node a quarter."""
    return {"antinode1": length - 0.5 * LAMBDA, "antinode2": length - LAMBDA,
            "node": length - 0.25 * LAMBDA}


class AbsorbingWavemaker(Case):
    name = "absorbing_wavemaker"
    description = "general vs absorbing piston in a flume closed by a wall (paper Fig. 1-2)"
    # H/dx 2: the metrics hold at a third of the cost of dx = 0.025 m (README)
    coarse_dx = 0.04
    variants = ("absorbing", "general", "long_wave_gain")
    output_every = 1.0

    def _length(self, paper):
        return PAPER_LENGTH if paper else COARSE_LENGTH

    def _return(self, paper):
        """When the wave reflected by the wall is back at the paddle."""
        return arrival(2 * self._length(paper), WAVE, DEPTH)

    @property
    def t_end(self):
        return self._return(False) + (PERIODS + 1) * WAVE.period

    @property
    def paper_t_end(self):
        return self._return(True) + (PERIODS + 1) * WAVE.period

    @property
    def assumptions(self):
        return {"depth_m": DEPTH, "wavelength_m": LAMBDA,
                "flume_length_m": {"paper": PAPER_LENGTH, "coarse": COARSE_LENGTH},
                "gauges": "antinodes at 1/2 and 1 wavelength, node at 1/4 from the wall",
                "general_paddle": "prescribed piston stroke H / (2 C0), 2-period ramp",
                "records": f"{PERIODS} periods after the reflection returns to the paddle"}

    def scene(self, dx, variant, paper):
        length = self._length(paper)
        s = flume(dx, DEPTH, length, WAVE, f"{self.name}/{variant}",
                  absorbing=variant != "general",
                  gain="long_wave" if variant == "long_wave_gain" else "exact",
                  height=GENERAL_HEIGHT if variant == "general" else None)
        for x in layout(s.length).values():
            s.gauge(x)
        return s

    def metrics(self, result, variant):
        # the tank as built (its length rounded to the lattice) sets when the
        # reflection is back, whichever flume it is
        length = result.info["scene"]["tank"]["x1"] - result.info["scene"]["tank"]["x0"]
        t_ret = arrival(2 * length, WAVE, DEPTH)
        out = {}
        for name, x in layout(length).items():
            eta = result.column(f"eta_x{x:.2f}")
            heights = analysis.period_heights(result.t, eta, t_ret, WAVE.period)
            heights = heights[np.isfinite(heights)]
            if name.startswith("antinode") and heights.size >= 3:
                first = heights[:3].mean()
                last = heights[-3:].mean()
                out[f"{name}_height_over_2H"] = float(heights.mean() / (2 * WAVE.height))
                out[f"{name}_growth"] = float(last / first - 1.0)
                out[f"{name}_spread"] = float((heights.max() - heights.min()) / heights.mean())
                out[f"{name}_max_deviation"] = float(np.max(np.abs(heights / heights.mean() - 1)))
            elif heights.size:
                out[f"{name}_height_over_2H"] = float(heights.mean() / (2 * WAVE.height))
            out[f"{name}_periods"] = int(heights.size)
        pad = result.column("paddle_x")
        out["paddle_mean_m"] = float(np.nanmean(pad[result.t >= t_ret]))
        out["paddle_max_excursion_m"] = float(np.nanmax(np.abs(pad)))
        return out

    def compare(self, results):
        out = {}
        for v, r in results.items():
            for k in ("antinode1_growth", "antinode1_height_over_2H", "antinode1_max_deviation"):
                if k in r.metrics:
                    out[f"{v}_{k}"] = r.metrics[k]
        if "absorbing" in results and "long_wave_gain" in results:
            a = results["absorbing"].metrics.get("antinode1_height_over_2H")
            b = results["long_wave_gain"].metrics.get("antinode1_height_over_2H")
            if a and b:
                out["long_wave_minus_exact_height_over_2H"] = b - a
        return out

    def plot(self, results, path):
        length = next(iter(results.values())).info["scene"]["tank"]["x1"]
        plot_gauges(results, list(layout(length).values()), WAVE, DEPTH, path,
                    "absorbing vs general wavemaker (antinodes, node)", theory=False)


CASE = AbsorbingWavemaker()

if __name__ == "__main__":
    raise SystemExit(main(CASE))
