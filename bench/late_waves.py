"""Wave height along the wave_flume case, early and late in the run: the
first two waves of the train at each gauge against the waves after --late
seconds, gauges every 0.25 m from 1 m to the damping zone
(docs/numerics.md section 10).

    .venv/bin/python bench/late_waves.py                  # coarse, 10 m flume
    .venv/bin/python bench/late_waves.py --length 14      # zone moved to 11-14 m
    .venv/bin/python bench/late_waves.py --absorbing --gauges 1.3 6.4   # the case's gauges
    .venv/bin/python bench/late_waves.py --from out/paper/wave_flume   # a finished run
"""
import argparse
import os
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "cases"))
import wave_flume as case  # noqa: E402  (the case's wave, depth and zone)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dx", type=float, default=case.CASE.coarse_dx, help="particle spacing [m]")
    ap.add_argument("--length", type=float, default=case.LENGTH, help="flume length [m]")
    ap.add_argument("--t-end", type=float, default=case.CASE.paper_t_end,
                    help="simulated time [s] (default: the case's --paper duration)")
    ap.add_argument("--late", type=float, default=12.0,
                    help="waves starting after this time [s] are 'late'")
    ap.add_argument("--absorbing", action="store_true",
                    help="the case's absorbing piston (default: a plain piston)")
    ap.add_argument("--gauges", type=float, nargs="*",
                    help="gauge positions [m] (default: every 0.25 m from 1 m to the zone)")
    ap.add_argument("--from", dest="run_dir", metavar="DIR",
                    help="analyse the gauges.csv of a finished wave_flume run instead")
    ap.add_argument("--threads", type=int, default=None)
    a = ap.parse_args(argv)
    from sphtank import analysis, output
    from sphtank.flume import arrival
    wave, depth = case.WAVE, case.DEPTH
    if a.run_dir:
        header, table = output.read_csv(os.path.join(a.run_dir, "gauges.csv"))
        print(f"{a.run_dir}/gauges.csv")
    else:
        header, table = simulate(a)
    t = table[:, 0]
    print("| x [m] | first 2 waves | waves after t = %g s | n late |" % a.late)
    print("|---|---|---|---|")
    for i, name in enumerate(header):
        if not name.startswith("eta_x"):
            continue
        x = float(name[len("eta_x"):].split(" ")[0])
        t0 = arrival(x, wave, depth)
        h = analysis.period_heights(t, table[:, i], t0, wave.period) / wave.height - 1.0
        late = h[t0 + np.arange(h.size) * wave.period >= a.late]
        early = f"{100 * np.mean(h[:2]):+.1f}%" if h.size >= 2 else "-"
        print(f"| {x:.2f} | {early} | "
              f"{f'{100 * np.mean(late):+.1f}%' if late.size else '-'} | {late.size} |")


def simulate(a):
    """(header, table) of the gauges of the case's flume run as asked."""
    import sphtank as st
    from sphtank.flume import flume
    scene = flume(a.dx, case.DEPTH, a.length, case.WAVE, "late_waves", absorbing=a.absorbing,
                  zone=case.ZONE)
    xs = a.gauges or [round(x, 2) for x in np.arange(1.0, a.length - case.ZONE + 1e-6, 0.25)]
    for x in xs:
        scene.gauge(x)
    with tempfile.TemporaryDirectory() as d:
        r = st.Runner(scene.build(), d, a.t_end, output_every=None, progress=False,
                      threads=a.threads).run()
    print(f"dx {a.dx} m, {a.length:g} m flume, zone from {a.length - case.ZONE:g} m, "
          f"{'absorbing' if a.absorbing else 'plain'} piston, t_end {a.t_end:.2f} s")
    return r.header, r.table


if __name__ == "__main__":
    main()
