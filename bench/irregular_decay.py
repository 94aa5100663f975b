"""The irregular_flume case's sea, band by band, along the flume: the energy
at gauges from 1 m to 8 m over the energy the target's components carry to
the same point by linear theory in the same window (docs/numerics.md
section 19). A band that loses energy with distance decays on its way; one
short already at 1 m is generated short.

    .venv/bin/python bench/irregular_decay.py                    # dx 0.04 m, 50 s
    .venv/bin/python bench/irregular_decay.py --set coefh=1.5    # a wider kernel
    .venv/bin/python bench/irregular_decay.py --set sps=false filter=none
"""
import argparse
import os
import sys
import tempfile

import numpy as np
from scipy import fft

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "cases"))
import irregular_flume as case  # noqa: E402  (the case's sea, flume and bands)
from accuracy_cost import parse_options  # noqa: E402

GAUGES = (1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0)


def band_ratios(t, eta, x):
    """Measured over linear energy in each of the case's ENERGY_BANDS, over
    the samples t (uniform) of one gauge at x."""
    f = fft.rfftfreq(len(t), t[1] - t[0])
    measured = np.abs(fft.rfft(eta - np.mean(eta))) ** 2
    target = np.abs(fft.rfft(case.target_elevation(x, t))) ** 2
    fp = 1.0 / case.TP
    out = []
    for lo, hi in case.ENERGY_BANDS:
        b = (f >= lo * fp) & (f < hi * fp)
        out.append(float(measured[b].sum() / target[b].sum()))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dx", type=float, default=case.CASE.coarse_dx, help="particle spacing [m]")
    ap.add_argument("--t-end", type=float, default=50.0, help="simulated time [s]")
    ap.add_argument("--set", nargs="*", default=[], metavar="OPTION=VALUE",
                    help="physics options, e.g. coefh=1.5 sps=false")
    ap.add_argument("--threads", type=int, default=1)
    a = ap.parse_args(argv)
    # a shorter window leaves the lowest band without a frequency of its own
    if a.t_end < case.WARM_UP + 10.0:
        ap.error(f"--t-end {a.t_end:g} s: the record starts at {case.WARM_UP:g} s and needs "
                 f"10 s more, so at least {case.WARM_UP + 10.0:g} s")
    import sphtank as st
    scene = case.CASE.scene(a.dx, None, False)
    for x in GAUGES:
        if x not in case.ARRAY:
            scene.gauge(x)
    options = parse_options(a.set)
    if options:
        scene.physics(**options)
    with tempfile.TemporaryDirectory() as d:
        r = st.run(scene, d, a.t_end, gauge_every=case.CASE.gauge_every, progress=False,
                   threads=a.threads)
    keep = r.t >= case.WARM_UP
    bands = " ".join(f"{lo:g}-{hi:g} fp" for lo, hi in case.ENERGY_BANDS)
    print(f"dx {a.dx:g} m, {options or 'defaults'}, {case.WARM_UP:g}-{r.t[-1]:.0f} s: "
          f"energy over linear theory's in bands {bands}")
    for x in GAUGES:
        ratios = band_ratios(r.t[keep], r.column(f"eta_x{x:.2f}")[keep], x)
        print(f"  x = {x:4.1f} m: " + " ".join(f"{v:.3f}" for v in ratios))


if __name__ == "__main__":
    main()
