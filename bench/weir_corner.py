"""Water pouring over a broad-crested weir into a dry basin: the particles
put back out of the solids and the peak Mach number, which show the inside
corner in front of the weir leaking at two spacings of head
(docs/numerics.md section 13).

    .venv/bin/python bench/weir_corner.py              # dx 0.02 m: 4 cm of head, two spacings
    .venv/bin/python bench/weir_corner.py --dx 0.01    # four spacings
"""
import argparse
import tempfile


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dx", type=float, default=0.02, help="particle spacing [m]")
    ap.add_argument("--crest", type=float, default=0.16, help="the weir's height [m] in 0.2 m of water")
    ap.add_argument("--t-end", type=float, default=2.2, help="simulated time [s]")
    a = ap.parse_args(argv)
    if not 0.0 < a.crest < 0.2:
        ap.error(f"--crest {a.crest:g} m must lie between the bed and the water's level, 0.2 m")
    import sphtank as st
    s = st.Scene(dx=a.dx, depth=0.2, name="weir_corner")
    s.tank(length=2.0, height=0.4)
    s.solid([(1.2, 0.0), (1.2, a.crest), (1.4, a.crest), (1.4, 0.0)], name="weir")
    s.fill(x1=1.2)
    with tempfile.TemporaryDirectory() as d:
        info = st.run(s, d, a.t_end, gauge_every=0.05, progress=False).info
    at = info["max_mach_at"]
    print(f"dx {a.dx:g} m, head {0.2 - a.crest:.3g} m, {a.t_end:g} s: {info['wall_returns']} "
          f"put back, {info['excluded']} lost, Max Mach {info['max_mach']:.3f} at t = "
          f"{at['t_s']:.2f} s, x = {at['x_m']:.2f} m, z = {at['z_m']:.3f} m")


if __name__ == "__main__":
    main()
