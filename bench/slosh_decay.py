"""Decay and period of the first sloshing mode against the kernel width
(docs/numerics.md section 7): a 0.6 m x 0.3 m tank started with the linear
mode's velocity field (a = 0.02 m), six periods, gauge 0.05 m from the wall.

    .venv/bin/python bench/slosh_decay.py                 # H/dx 5, coefh 1.0..1.5
    .venv/bin/python bench/slosh_decay.py --hdx 10 --coefh 1.4 --set delta=0
"""
import argparse
import math
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from accuracy_cost import parse_options  # noqa: E402

L, DEPTH, A, GAUGE = 0.6, 0.3, 0.02, 0.05
K = math.pi / L
OMEGA = math.sqrt(9.81 * K * math.tanh(K * DEPTH))
T = 2.0 * math.pi / OMEGA


def mode_velocity(x, z):
    c = A * OMEGA / math.sinh(K * DEPTH)
    return -c * np.cosh(K * z) * np.sin(K * x), c * np.sinh(K * z) * np.cos(K * x)


def slosh(h_over_dx, periods=6, **physics):
    """(decay of the height per period, period error) against linear theory."""
    import sphtank as st
    from sphtank import analysis
    s = st.Scene(dx=2.0 * A / h_over_dx, depth=DEPTH, name="slosh")
    s.tank(length=L, height=DEPTH + 0.2)
    s.physics(**physics)
    s.fill()
    s.initial_velocity(mode_velocity)
    s.gauge(GAUGE)
    with tempfile.TemporaryDirectory() as d:
        r = st.run(s, d, periods * T, gauge_every=T / 100, progress=False)
    eta = r.column(f"eta_x{GAUGE:.2f}")
    heights = [np.nanmax(eta[w]) - np.nanmin(eta[w])
               for w in ((r.t >= k * T) & (r.t < (k + 1) * T) for k in range(periods))]
    rate = math.exp(np.polyfit(np.arange(periods), np.log(heights), 1)[0]) - 1.0
    return rate, analysis.fitted_period(r.t, eta, T, t0=0.25 * T) / T - 1.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hdx", type=float, default=5.0, help="wave height / dx (2a/dx)")
    ap.add_argument("--coefh", type=float, nargs="+", default=[1.0, 1.2, 1.3, 1.4, 1.5])
    ap.add_argument("--set", nargs="*", default=[], metavar="OPTION=VALUE",
                    help="other physics options, e.g. delta=0 filter=none")
    a = ap.parse_args()
    extra = parse_options(a.set)
    print("| h/dx (coefh) | decay per period | period error |\n|---|---|---|")
    for c in a.coefh:
        rate, err = slosh(a.hdx, coefh=c, **extra)
        print(f"| {c * math.sqrt(2.0):.2f} ({c:g}) | {100 * rate:+.1f}% | {100 * err:+.1f}% |",
              flush=True)


if __name__ == "__main__":
    main()
