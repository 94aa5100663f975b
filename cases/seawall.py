"""Wave propagation over an impermeable trapezoidal sea dike (paper Fig. 6-8,
after Li, Troch & De Rouck 2004): regular waves H = 0.16 m, T = 2.0 s in a
6.3 m x 1.0 m domain, SPS turbulence on, gauges WG2 (x = 2.02 m) and WG3
(x = 3.81 m), the overtopping volume across the crest's landward end, the
run-up on the dike's face and the water's force on the dike.

The reference paper prints neither the dike geometry nor the water depth,
and Li et al.'s paper could not be consulted here: both are assumptions,
stated in DIKE, DEPTH and run.json."""
import numpy as np

from sphtank.case import Case, main
from sphtank.flume import arrival, gauge_stats, plot_gauges, regular, wavelength
from sphtank.scene import Scene
from sphtank.sim import FLUID

DEPTH = 0.5   # assumed
WAVE = regular(0.16, 2.0)
LENGTH = 6.3
HEIGHT = 1.3  # the overtopping jet climbs the end wall: 1.0 m let a splash over it
GAUGES = (2.02, 3.81)
# assumed dike: toe at 4.0 m, seaward slope 1:2 to a crest 0.2 m above the
# still water level, 0.3 m crest, landward slope 1:1 towards the end wall
CREST_END = 5.9
DIKE = [(4.0, 0.0), (5.4, 0.7), (CREST_END, 0.7), (6.3, 0.3), (6.3, 0.0)]
PERIODS = 5


def overtopped(sim):
    """Fluid volume per metre of width landward of the crest [m^3/m]."""
    p = sim.particles
    n = p.n_active
    m = (p.kind[:n] == FLUID) & (p.x[:n] > CREST_END)
    return float(np.sum(p.mass[:n][m] / p.rho[:n][m]))


class Seawall(Case):
    name = "seawall"
    description = "regular waves over a trapezoidal sea dike, SPS on (paper Fig. 6-8)"
    # H/dx 3.2, a sixth of the cost of dx = 0.025 m (README)
    coarse_dx = 0.05
    output_every = 0.5
    t_end = arrival(GAUGES[-1], WAVE, DEPTH) + PERIODS * WAVE.period
    assumptions = {"depth_m": DEPTH, "dike_vertices_m": DIKE,
                   "source": "assumed; Li et al. (2004) geometry not available here",
                   "paddle": "absorbing piston at x = 0",
                   "wavelength_m": wavelength(WAVE, DEPTH)}

    def scene(self, dx, variant, paper):
        s = Scene(dx=dx, depth=DEPTH, name=self.name)
        s.tank(length=LENGTH, height=HEIGHT)
        s.piston(wave=WAVE, absorbing=True)
        s.solid(DIKE, name="dike")
        s.fill(x1=CREST_END)  # the lee of the dike starts dry
        # the default coefsound takes the breaking jet and its fall down the
        # dry lee together (sound.py); at a fixed 20 the run reached Mach 0.117.
        # Density diffusion evens out the single particles that the breakers
        # squeeze: at dx 0.008 m one reached +28.5% and 16.7 m/s without it
        # (docs/numerics.md, "Breaking on the dike")
        s.physics(sps=True, delta=0.1)
        for x in GAUGES:
            s.gauge(x, name=f"eta_x{x:.2f}")
        s.overtopping(CREST_END, name="crest")  # across the landward end of the crest
        s.runup("dike")
        s.force("dike")
        s.domain_top = HEIGHT + 0.5
        return s

    def metrics(self, result, variant):
        out = {}
        for label, x in zip(("WG2", "WG3"), GAUGES):
            st = gauge_stats(result, x, WAVE, DEPTH, t0=arrival(x, WAVE, DEPTH))
            out.update({f"{label}_{k}": v for k, v in st.items()
                        if k in ("height_m", "height_error", "period_s", "Ar", "Pd")})
        vol = result.column("crest_volume")
        out["overtopping_volume_m3_per_m"] = float(vol[-1])
        out["overtopped"] = bool(vol[-1] > 0.0)
        # the water that stays in the lee (it can also flow back over the crest)
        out["lee_volume_m3_per_m"] = overtopped(result.sim) if result.sim else None
        t0 = arrival(GAUGES[-1], WAVE, DEPTH)
        keep = result.t >= t0
        out["runup_max_m"] = float(np.nanmax(result.column("runup_dike")[keep]))
        out["force_dike_x_max_N_per_m"] = float(np.nanmax(result.column("force_dike_x")[keep]))
        out["force_dike_z_min_N_per_m"] = float(np.nanmin(result.column("force_dike_z")[keep]))
        return out

    def plot(self, results, path):
        plot_gauges(results, GAUGES, WAVE, DEPTH, path,
                    "sea dike: WG2 and WG3 against the incident linear wave")


CASE = Seawall()

if __name__ == "__main__":
    raise SystemExit(main(CASE))
