"""Wave height period by period at 0.5, 1, 2 and 3 wavelengths along the
accuracy study's flume (docs/numerics.md section 7): shows whether the wave
decays along the flume and whether a gauge's window is still in the front.

    .venv/bin/python bench/flume_decay.py                       # defaults, H/dx 3.6
    .venv/bin/python bench/flume_decay.py --hdx 3.6 --set coefh=1.0 cfl=0.2
"""
import argparse
import math
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import accuracy_cost as study  # noqa: E402  (the study's flume and wave)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hdx", type=float, default=3.6, help="wave height / dx")
    ap.add_argument("--periods", type=float, default=4.0,
                    help="periods recorded after the wave has built up at 3 wavelengths")
    ap.add_argument("--set", nargs="*", default=[], metavar="OPTION=VALUE",
                    help="physics options, e.g. coefh=1.0 delta=0.1")
    a = ap.parse_args()
    import sphtank as st
    from sphtank import waves
    from sphtank.flume import arrival
    options = study.parse_options(a.set)
    wave = st.RegularWave(study.HEIGHT, study.PERIOD)
    lam = 2.0 * math.pi / waves.wave_number(2.0 * math.pi / study.PERIOD, study.DEPTH)
    xs = [0.5 * lam, lam, 2.0 * lam, 3.0 * lam]
    scene = study.flume(study.HEIGHT / a.hdx, options, 4.0 * lam + 0.5, lam)
    for x in xs:
        scene.gauge(x)
    t_end = arrival(xs[-1], wave, study.DEPTH) + a.periods * study.PERIOD
    with tempfile.TemporaryDirectory() as d:
        r = st.run(scene, d, t_end, gauge_every=study.PERIOD / 40, progress=False)
    print(f"H/dx {a.hdx:g}, {options or 'defaults'}: {r.info['steps']} steps, "
          f"{r.info['wall_s']:.0f} s wall; height error of each period after arrival")
    for x in xs:
        eta = r.column(f"eta_x{x:.2f}")
        t0, T = arrival(x, wave, study.DEPTH), study.PERIOD
        # the last sample falls up to one gauge interval (T/40) before t_end
        errors = [(np.nanmax(eta[w]) - np.nanmin(eta[w])) / study.HEIGHT - 1.0
                  for w in ((r.t >= t0 + k * T) & (r.t < t0 + (k + 1) * T)
                            for k in range(int((r.t[-1] - t0) / T + 0.05)))]
        print(f"  {x / lam:.1f} L (x = {x:.2f} m): " + " ".join(f"{e:+.3f}" for e in errors))


if __name__ == "__main__":
    main()
