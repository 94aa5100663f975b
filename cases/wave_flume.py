"""The numerical wave flume (paper Fig. 5 set-up, the default of make demo):
regular waves H = 0.067 m, T = 1.2 s from an absorbing piston, a 3 m damping
zone at the far end, gauges at x = 1.3 m and 6.4 m compared with the target
wave and linear theory (height, period, Ar, Pd, RMSE)."""
from sphtank.case import Case, main
from sphtank.flume import arrival, flume, gauge_stats, plot_gauges, regular, wavelength

DEPTH = 0.45
WAVE = regular(0.067, 1.2)
GAUGES = (1.3, 6.4)
ZONE = 3.0
LENGTH = 10.0
PERIODS = 4  # analysed at the far gauge


class WaveFlume(Case):
    name = "wave_flume"
    description = "absorbing piston + damping zone, gauges at 1.3 and 6.4 m (paper Fig. 5)"
    # H/dx 1.7: the same metrics as dx = 0.025 m (README) at a third of the cost
    coarse_dx = 0.04
    output_every = 0.5
    parameters = {"H": WAVE.height, "T": WAVE.period}  # the target wave [m], [s]

    def wave(self):
        return regular(self.param("H"), self.param("T"))

    @property
    def t_end(self):
        w = self.wave()
        return arrival(GAUGES[-1], w, DEPTH) + (PERIODS + 0.5) * w.period

    @property
    def paper_t_end(self):
        w = self.wave()
        return arrival(GAUGES[-1], w, DEPTH) + 10 * w.period

    assumptions = {"depth_m": DEPTH, "flume_length_m": LENGTH, "zone_m": ZONE,
                   "wavelength_m": wavelength(WAVE, DEPTH),
                   "reference": "linear theory (the experiment of Mahmoudi 2014 is not public)",
                   "window": "from the arrival of the built-up wave train to the end"}

    def scene(self, dx, variant, paper):
        s = flume(dx, DEPTH, LENGTH, self.wave(), self.name, absorbing=True, zone=ZONE)
        for x in GAUGES:
            s.gauge(x)
        return s

    def metrics(self, result, variant):
        out = {}
        for i, x in enumerate(GAUGES, 1):
            w = self.wave()
            st = gauge_stats(result, x, w, DEPTH, t0=arrival(x, w, DEPTH))
            out.update({f"gauge{i}_{k}": v for k, v in st.items()})
        return out

    def plot(self, results, path):
        w = self.wave()
        plot_gauges(results, GAUGES, w, DEPTH, path,
                    f"wave flume: H = {w.height:g} m, T = {w.period:g} s")


CASE = WaveFlume()

if __name__ == "__main__":
    raise SystemExit(main(CASE))
