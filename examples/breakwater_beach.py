"""Your own flume: regular waves over a submerged breakwater onto a beach.

A 9 m flume, 0.35 m deep, with an absorbing piston at x = 0, a trapezoidal
submerged breakwater at x = 3 m (crest 0.1 m below the still-water level)
and a 1:8 beach from x = 6 m on. Gauges in front of and behind the
breakwater and at the toe of the beach. This is the script the user guide
(docs/guide.md) walks through.

    .venv/bin/python examples/breakwater_beach.py              # dx 0.02 m, 12 s
    .venv/bin/python examples/breakwater_beach.py --dx 0.01 --t-end 20
"""
import argparse

import sphtank as st

DEPTH = 0.35
WAVE = st.RegularWave(height=0.05, period=1.4)
BREAKWATER = [(2.6, 0.0), (2.9, 0.25), (3.3, 0.25), (3.6, 0.0)]  # crest 0.10 m submerged
BEACH = [(6.0, 0.0), (9.0, 0.375), (9.0, 0.0)]                   # slope 1:8
GAUGES = (1.5, 4.5, 5.8)


def scene(dx):
    s = st.Scene(dx=dx, depth=DEPTH, name="breakwater_beach")
    s.tank(length=9.0, height=0.6)
    s.piston(wave=WAVE, absorbing=True)      # absorbs what the structures reflect
    s.solid(BREAKWATER, name="breakwater")
    s.solid(BEACH, name="beach")
    s.fill()                                  # water up to the still-water level
    for x in GAUGES:
        s.gauge(x)
    return s


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dx", type=float, default=0.02)
    ap.add_argument("--t-end", type=float, default=12.0)
    ap.add_argument("--out", default="out/breakwater_beach")
    args = ap.parse_args(argv)
    result = st.run(scene(args.dx), args.out, t_end=args.t_end, output_every=0.1)
    t0 = 0.5 * args.t_end
    for x in GAUGES:
        zc = st.analysis.zero_crossing(result.t, result.column(f"eta_x{x:.2f}"), t0=t0)
        print(f"gauge x = {x:.2f} m: H = {zc['height']:.4f} m over {zc['n_waves']} waves")
    print(f"ParaView: {args.out}/{result.info['files']['pvd']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
