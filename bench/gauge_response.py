"""What a free-surface gauge reads of a short wave (docs/numerics.md section
17): still particles under a sine surface of wavelength L and amplitude a,
the gauge's elevation sampled along two wavelengths and its first harmonic
compared with a, against exp(-k^2 var / 2), the smoothing of the kernel's
second moment across x (var = 0.278 h^2 for the Wendland kernel). The
lattice cut puts a staircase under the sine, so amplitudes of a few dx are
needed for the kernel's share to show.

    .venv/bin/python bench/gauge_response.py                  # a = 3 dx
    .venv/bin/python bench/gauge_response.py --a 2 --lengths 40 20
"""
import argparse
import math
import tempfile

import numpy as np

DEPTH = 0.45


def response(dx, wavelength, amplitude):
    """(measured first-harmonic amplitude / a, the kernel's prediction)."""
    import sphtank as st
    from sphtank.runner import Runner, _smoothing
    k = 2.0 * math.pi / wavelength
    length = 4.0 * wavelength
    xs = np.linspace(0.0, length, int(length / (0.1 * dx)) + 1)
    surface = np.column_stack([xs, DEPTH + amplitude * np.sin(k * xs)])
    s = st.Scene(dx=dx, depth=DEPTH, name="gauge_response")
    s.tank(length=length, height=DEPTH + amplitude + 0.2)
    s.fluid_polygon(np.vstack([[[0.0, 0.0]], surface, [[length, 0.0]]]))
    built = s.build()
    with tempfile.TemporaryDirectory() as d:
        r = Runner(built, d, t_end=1.0, progress=False, threads=1)
        r.prepare()
        x = wavelength + 2.0 * wavelength * np.arange(400) / 400
        eta = np.array([r.sim.surface(v) for v in x]) - DEPTH
    a1 = 2.0 * abs(np.mean(eta * np.exp(-1j * k * x)))
    h = _smoothing(built)
    return a1 / amplitude, math.exp(-k * k * (5.0 / 18.0) * h * h / 2.0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dx", type=float, default=0.01)
    ap.add_argument("--a", type=float, default=3.0, help="amplitude in dx")
    ap.add_argument("--lengths", type=float, nargs="+", default=[200, 100, 50, 30, 20],
                    help="wavelengths in dx")
    args = ap.parse_args()
    print(f"dx {args.dx} m, a = {args.a} dx, still particles under a sine surface\n")
    print("| L / dx | measured a1 / a | kernel smoothing exp(-k^2 var / 2) |")
    print("|---|---|---|")
    for n in args.lengths:
        m, p = response(args.dx, n * args.dx, args.a * args.dx)
        print(f"| {n:g} | {m:.3f} | {p:.3f} |")


if __name__ == "__main__":
    main()
