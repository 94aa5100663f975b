"""The absorbers' gains against Eq. 26's exact gain omega / C0, frequency by
frequency, for a flume (default: the irregular flume's, 0.45 m deep, Tp 1.4 s,
band 0.5-3 fp): the re-reflection |1 - r| / |1 + r|, r = gain / exact, that
each leaves in linear theory. `python bench/absorber_gain.py [depth tp]`."""
import math
import sys

import numpy as np

from sphtank.wavemaker import BroadbandGain


def table(depth=0.45, tp=1.4, g=9.81):
    fp = 1.0 / tp
    bb = BroadbandGain(depth, g, 0.5 * fp, 3.0 * fp, fp)
    rows = []
    for x in (0.5, 0.6, 0.7, 0.85, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0):
        om = 2.0 * math.pi * fp * x
        exact = bb.exact(om)[0]
        gains = {"broadband": bb.response(om)[0], "long_wave": math.sqrt(g / depth),
                 "exact_at_fp": bb.exact(2.0 * math.pi * fp)[0]}
        kr = {k: abs(1 - v / exact) / abs(1 + v / exact) for k, v in gains.items()}
        rows.append((x, exact, abs(gains["broadband"]) / exact,
                     math.degrees(np.angle(gains["broadband"])), kr))
    return rows


def main(argv):
    depth, tp = (float(argv[0]), float(argv[1])) if len(argv) >= 2 else (0.45, 1.4)
    rows = table(depth, tp)
    print(f"depth {depth} m, Tp {tp} s: re-reflection Kr of each gain")
    print("| f / fp | exact gain [1/s] | broadband |F|/G, phase | Kr broadband | Kr long-wave "
          "| Kr exact at fp |")
    print("|---|---|---|---|---|---|")
    for x, exact, mag, ph, kr in rows:
        print(f"| {x:.2f} | {exact:.3f} | {mag:.3f}, {ph:+.1f}° | {kr['broadband']:.3f} | "
              f"{kr['long_wave']:.3f} | {kr['exact_at_fp']:.3f} |")
    for k in ("broadband", "long_wave", "exact_at_fp"):
        v = [r[4][k] for r in rows]
        print(f"{k}: mean {np.mean(v):.3f}, max {np.max(v):.3f}")


if __name__ == "__main__":
    main(sys.argv[1:])
