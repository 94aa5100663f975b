"""Mean water level of still water over a long run (docs/numerics.md section
9): the extremes suite's 0.6 m x 0.2 m tank, three gauges, the level
relative to the initial surface averaged over the second before each time.

    .venv/bin/python bench/surface_creep.py                          # dx 0.02 m, 20 s
    .venv/bin/python bench/surface_creep.py --dx 0.01 --times 1 5 20 60
    .venv/bin/python bench/surface_creep.py --set filter=shepard --set filter=none
"""
import argparse
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from accuracy_cost import parse_options  # noqa: E402

LENGTH, DEPTH, GAUGES = 0.6, 0.2, (0.15, 0.3, 0.45)


def levels(dx, times, **physics):
    """Mean level [m] at the gauges over (t - 1 s, t] for each t in times."""
    import sphtank as st
    s = st.Scene(dx=dx, depth=DEPTH, name="still")
    s.tank(length=LENGTH, height=2 * DEPTH)
    s.fill()
    s.physics(**physics)
    for x in GAUGES:
        s.gauge(x)
    with tempfile.TemporaryDirectory() as d:
        r = st.run(s, d, max(times), gauge_every=0.1, progress=False)
    eta = np.mean([r.column(f"eta_x{x:.2f}") for x in GAUGES], axis=0)
    out = []
    for t in times:  # nan where the run has no surface left (a blow-up)
        w = eta[(r.t > t - 1.0) & (r.t <= t)]
        out.append(float(np.mean(w)) if w.size and np.all(np.isfinite(w)) else float("nan"))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dx", type=float, default=0.02)
    ap.add_argument("--times", type=float, nargs="+", default=[1, 5, 10, 20],
                    help="times [s] at which the level is reported")
    ap.add_argument("--set", nargs="*", action="append", default=[], metavar="OPTION=VALUE",
                    help="physics options of one run (repeat --set for more runs)")
    a = ap.parse_args()
    runs = a.set or [[]]
    print("| physics | " + " | ".join(f"{t:g} s" for t in a.times) + " |")
    print("|---|" + "---|" * len(a.times))
    for items in runs:
        lv = levels(a.dx, a.times, **parse_options(items))
        print(f"| {' '.join(items) or 'defaults'} | "
              + " | ".join("lost" if np.isnan(v) else f"{1000 * v:+.2f} mm" for v in lv)
              + " |", flush=True)


if __name__ == "__main__":
    main()
