"""Regular waves on the overtopping_irregular case's dike: the volume per
wave through sections at the crest's middle and landward edge, with the
overtopped water falling onto a plateau just below the crest (the case's
first layout) or into the case's basin, with or without the pump-back
(docs/numerics.md section 16).

    .venv/bin/python bench/crest_sections.py                      # the basin, dx 0.03 m
    .venv/bin/python bench/crest_sections.py --behind plateau --dx 0.02
    .venv/bin/python bench/crest_sections.py --pump
"""
import argparse
import math
import os
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "cases"))
import overtopping_irregular as case  # noqa: E402  (the dike, the flume, the array)

PLATEAU_Z = case.DEPTH + 0.02  # the first layout: 0.08 m below the crest, 0.8 m long
PERIOD = 1.5


def dike(behind):
    if behind == "basin":
        return case.DIKE, case.LENGTH, case.BASIN_Z
    length = case.X_LEE + 0.8
    return ([(case.X_TOE, 0.0), (case.X_CREST, case.DEPTH + case.RC),
             (case.X_LEE, case.DEPTH + case.RC), (case.X_LEE, PLATEAU_Z),
             (length, PLATEAU_Z), (length, 0.0)], length, PLATEAU_Z)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dx", type=float, default=case.CASE.coarse_dx, help="particle spacing [m]")
    ap.add_argument("--behind", choices=("basin", "plateau"), default="basin")
    ap.add_argument("--pump", action="store_true", help="the paddle pumps the water back")
    ap.add_argument("--height", type=float, default=0.08, help="wave height [m]")
    ap.add_argument("--t-end", type=float, default=30.0, help="simulated time [s]")
    ap.add_argument("--from", dest="t0", type=float, default=12.0,
                    help="start of the window [s]")
    a = ap.parse_args(argv)
    if a.pump and a.behind != "basin":
        ap.error("--pump needs the basin: from the plateau the water comes back by itself")
    if a.t_end < a.t0 + PERIOD:
        ap.error(f"--t-end {a.t_end:g} s leaves less than a period after --from {a.t0:g} s")
    import sphtank as st
    from sphtank import analysis
    outline, length, floor = dike(a.behind)
    s = st.Scene(dx=a.dx, depth=case.DEPTH, name="crest_sections")
    s.tank(length=length, height=case.DEPTH + 0.45)
    s.piston(wave=st.RegularWave(a.height, PERIOD), absorbing=True,
             pump_back="edge_floor" if a.pump else None)
    s.solid(outline, name="dike")
    s.fill(x1=case.X_CREST)
    for x in case.ARRAY:
        s.gauge(x)
    crest = case.DEPTH + case.RC
    s.overtopping(0.5 * (case.X_CREST + case.X_LEE), z_min=crest, name="middle")
    s.overtopping(case.X_LEE, z_min=crest, name="edge")
    s.overtopping(case.X_LEE, z_min=floor, name="edge_floor")
    with tempfile.TemporaryDirectory() as d:
        r = st.run(s, d, a.t_end, gauge_every=0.02, progress=False)
    t = r.t
    w = t >= a.t0
    waves = (t[w][-1] - t[w][0]) / PERIOD
    recs = [r.column(f"eta_x{x:.2f}") for x in case.ARRAY]
    sep = analysis.incident_reflected(t, recs, case.ARRAY, case.DEPTH, t0=a.t0,
                                      f_band=(0.5 / PERIOD, 1.5 / PERIOD))
    print(f"dx {a.dx:g} m, {a.behind}{', pump-back' if a.pump else ''}, H {a.height:g} m, "
          f"T {PERIOD:g} s, {a.t0:g}-{t[-1]:.0f} s: incident H {sep['hm0_incident'] / math.sqrt(2):.4f} m, "
          f"Kr {sep['kr']:.2f}; Max Mach {r.info['max_mach']:.3f}")
    print("l/m per wave: " + ", ".join(
        f"{name} {1000 * (r.column(name + '_volume')[w][-1] - r.column(name + '_volume')[w][0]) / waves:.2f}"
        for name in ("middle", "edge", "edge_floor")))


if __name__ == "__main__":
    main()
