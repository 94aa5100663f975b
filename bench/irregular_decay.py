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

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "cases"))
import irregular_flume as case  # noqa: E402  (the case's sea, flume and bands)

GAUGES = (1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0)


def option(text):
    """NAME=VALUE with VALUE a number, true/false or a word."""
    key, _, value = text.partition("=")
    if value in ("true", "false"):
        return key, value == "true"
    try:
        return key, float(value)
    except ValueError:
        return key, value


def band_ratios(t, eta, x):
    """Measured over linear energy in each of the case's ENERGY_BANDS, over
    the samples t (uniform) of one gauge at x."""
    from sphtank import waves
    sea = case.sea().setup(case.DEPTH, waves.G)
    k = np.array([waves.wave_number(om, case.DEPTH) for om in sea.omega])
    linear = np.cos(np.outer(t, sea.omega) - k * x + sea.phase) @ sea.amp
    f = fft.rfftfreq(len(t), t[1] - t[0])
    measured = np.abs(fft.rfft(eta - np.mean(eta))) ** 2
    target = np.abs(fft.rfft(linear)) ** 2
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
    import sphtank as st
    scene = case.CASE.scene(a.dx, None, False)
    for x in GAUGES:
        if x not in case.ARRAY:
            scene.gauge(x)
    options = dict(option(s) for s in a.set)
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
