"""Sponge layer (paper Fig. 3-4): regular waves H = 0.09 m, T = 1.2 s run
into a 3 m damping zone in front of the end wall; the reflection coefficient
(Mansard & Funke, three gauges) with and without the zone."""
from sphtank import analysis
from sphtank.case import Case, main
from sphtank.flume import arrival, flume, plot_gauges, regular, wavelength

DEPTH = 0.45
WAVE = regular(0.09, 1.2)
ZONE = 3.0
LENGTH = 7.0
# Mansard & Funke spacing: x12 ~ L/10, L/6 < x13 < L/3 (L = 2.0 m here)
GAUGES = (3.0, 3.2, 3.5)


class SpongeLayer(Case):
    name = "sponge_layer"
    description = "3 m damping zone vs none: reflection coefficient (Mansard & Funke)"
    # H/dx 2.25: the same Kr as dx = 0.025 m (README) at a third of the cost
    coarse_dx = 0.04
    # literal_zone: the paper's Eq. 27 factor once per step instead of as a
    # rate (docs/numerics.md section 4)
    variants = ("with_zone", "without_zone", "literal_zone")
    # the reflected wave is back at the last gauge when the wave has gone
    # to the wall and back; analyse four periods after that
    window_start = arrival(2 * LENGTH - GAUGES[-1], WAVE, DEPTH)
    t_end = window_start + 4 * WAVE.period
    output_every = 1.0
    assumptions = {"depth_m": DEPTH, "flume_length_m": LENGTH, "zone_m": ZONE,
                   "paddle": "absorbing piston, so that only the far end reflects",
                   "gauges_m": GAUGES, "wavelength_m": wavelength(WAVE, DEPTH),
                   "analysis_window_s": [window_start, t_end]}

    def scene(self, dx, variant, paper):
        s = flume(dx, DEPTH, LENGTH, WAVE, f"{self.name}/{variant}", absorbing=True,
                  zone=None if variant == "without_zone" else ZONE,
                  tau=0.0 if variant == "literal_zone" else None)
        for x in GAUGES:
            s.gauge(x)
        return s

    def metrics(self, result, variant):
        records = [result.column(f"eta_x{x:.2f}") for x in GAUGES]
        mf = analysis.reflection_mansard_funke(result.t, records, GAUGES, DEPTH, WAVE.period,
                                               t0=self.window_start)
        return {"reflection_coefficient": mf["kr"],
                "incident_height_m": 2 * mf["incident_amplitude"],
                "reflected_height_m": 2 * mf["reflected_amplitude"]}

    def compare(self, results):
        return {f"kr_{v}": r.metrics["reflection_coefficient"] for v, r in results.items()}

    def plot(self, results, path):
        plot_gauges(results, GAUGES[:1] + GAUGES[-1:], WAVE, DEPTH, path,
                    "sponge layer: gauges with and without the 3 m zone", theory=False)


CASE = SpongeLayer()

if __name__ == "__main__":
    raise SystemExit(main(CASE))
