"""Calibrate the irregular flume's paddle signal, as a laboratory does.

A flume makes less of the short components than the target asks for (they
are damped on the way to the array; docs/validation.md). This script takes
a finished run of the irregular_flume case, corrects each component of the
sea by sqrt(S_target / S_incident) measured at its array
(IrregularWave.calibrated) and runs the case again with the corrected sea;
run.json compares the new incident sea with the same target.

    python examples/calibrated_sea.py out/irregular_flume out/irregular_flume_calibrated

takes the first run's dx unless --dx is given."""
import argparse
import json
import os

from sphtank.cases.irregular_flume import IrregularFlume


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", help="a finished irregular_flume run (its folder)")
    ap.add_argument("out", help="the calibrated run's folder")
    ap.add_argument("--dx", type=float, help="particle spacing [m] (default: the run's)")
    ap.add_argument("--threads", type=int, help="OpenMP threads")
    ap.add_argument("--checkpoint-every", type=float, help="checkpoint interval [s]")
    a = ap.parse_args()
    with open(os.path.join(a.run, "run.json")) as fh:
        dx = a.dx or json.load(fh)["dx_m"]
    case = IrregularFlume(calibrate_from=a.run)
    m = case.run(a.out, dx=dx, threads=a.threads, checkpoint_every=a.checkpoint_every)[None].metrics
    if m is None:
        raise SystemExit("the calibrated run's metrics could not be computed (see the warnings)")
    print(f"calibrated: incident Hm0 {m['hm0_incident_error']:+.1%} of Hs, "
          f"Tp {m['tp_error']:+.1%}; energy over the target's by band: "
          + ", ".join(f"{k} {v:.2f}" for k, v in m["incident_energy_over_target"].items()))


if __name__ == "__main__":
    main()
