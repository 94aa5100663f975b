"""Accuracy versus cost: the reference flume (H = 0.067 m, T = 1.2 s, depth
0.45 m, absorbing piston, damping zone) at several resolutions and, around a
baseline, one option changed at a time. For each run: wave-height error at
one and at three wavelengths from the paddle, period error, reflection
coefficient (Mansard & Funke), wall time and ns per particle-step.

    .venv/bin/python bench/accuracy_cost.py          # make study, 35 min
    .venv/bin/python bench/accuracy_cost.py --quick  # smoke test, nothing written
    .venv/bin/python bench/accuracy_cost.py --resolutions 5 7 10 15 --baseline 5

The default keeps `make study` under an hour on 2 cores: resolutions H/dx
2.5, 3.6 and 5, options at H/dx 2.5. Cost grows as (H/dx)^3 (particles times
steps), so the issue's H/dx 5 to 15 (the third command) takes about nine
hours: H/dx 5 took 580 s, H/dx 15 alone would take 27 times that.

Writes bench/results/accuracy_cost.json, accuracy_cost.md and
accuracy_cost.png (error against wall time)."""
import argparse
import json
import math
import os
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")

DEPTH, HEIGHT, PERIOD = 0.45, 0.067, 1.2
BASELINE = {"kernel": "wendland", "coefh": 1.4, "viscosity": "laminar", "sps": True,
            "delta": 0.0, "filter": "mls", "dt": "cfl", "cfl": 0.15, "coefsound": 10.0}
OPTIONS = [  # one change at a time around the baseline
    ("h = 1.41 dx (coefh 1.0)", {"coefh": 1.0}),
    ("CFL 0.2", {"cfl": 0.2}),
    ("δ-SPH 0.1", {"delta": 0.1}),
    ("cubic spline", {"kernel": "cubic"}),
    ("artificial viscosity 0.01", {"viscosity": "artificial", "alpha": 0.01, "sps": False}),
    ("laminar, no SPS", {"sps": False}),
    ("no density filter", {"filter": "none"}),
    ("Shepard filter", {"filter": "shepard"}),
    ("dynamic walls (paper)", {"boundary": "dynamic"}),
    ("coefsound 20", {"coefsound": 20.0}),
    ("fixed dt 5e-5 s", {"dt": 5e-5}),  # last: five times the steps
]


def parse_options(items):
    """OPTION=VALUE strings from the command line as physics options
    (numbers where they parse as numbers)."""
    out = {}
    for item in items:
        key, _, value = item.partition("=")
        try:
            out[key] = float(value)
        except ValueError:
            out[key] = value
    return out


def flume(dx, options, length, zone):
    import sphtank as st
    s = st.Scene(dx=dx, depth=DEPTH, name="study")
    s.tank(length=length, height=0.8)
    s.piston(wave=st.RegularWave(HEIGHT, PERIOD), absorbing=True)
    s.fill()
    s.damping_zone(length - zone, length)
    s.physics(**dict(BASELINE, **options))
    return s


def measure(dx, options, quick=False):
    import sphtank as st
    from sphtank import analysis, waves
    from sphtank.flume import arrival
    lam = 2 * math.pi / waves.wave_number(2 * math.pi / PERIOD, DEPTH)
    x1, x3 = lam, 3 * lam
    mf = (x3 - 1.0, x3 - 0.8, x3 - 0.5)  # x12 ~ L/10, x13 ~ L/4
    length, zone = (x3 + 0.5 + lam, lam) if not quick else (1.5 * lam, 0.5 * lam)
    if quick:
        x1 = x3 = 0.5 * lam
        mf = (0.3 * lam, 0.4 * lam, 0.55 * lam)
    scene = flume(dx, options, length, zone)
    for x in sorted({x1, x3, *mf}):
        scene.gauge(x)
    t_end = arrival(x3, st.RegularWave(HEIGHT, PERIOD), DEPTH) + (3.2 if not quick else 1.0) * PERIOD
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        r = st.run(scene, tmp, t_end, gauge_every=PERIOD / 40, progress=False)
        wall = time.perf_counter() - t0
    wave = st.RegularWave(HEIGHT, PERIOD)
    out = {"dx_m": scene.dx, "H_over_dx": HEIGHT / scene.dx, "particles": r.info["particles"]["total"],
           "wall_s": wall, "ns_per_particle_step": r.info["ns_per_particle_step_wall"],
           "steps": r.info["steps"]}
    for label, x in (("1L", x1), ("3L", x3)):
        zc = analysis.zero_crossing(r.t, r.column(f"eta_x{x:.2f}"), t0=arrival(x, wave, DEPTH))
        out[f"height_error_{label}"] = zc["height"] / HEIGHT - 1.0
        out[f"period_error_{label}"] = zc["period"] / PERIOD - 1.0
    try:
        recs = [r.column(f"eta_x{x:.2f}") for x in mf]
        out["kr"] = analysis.reflection_mansard_funke(r.t, recs, mf, DEPTH, PERIOD,
                                                      t0=arrival(x3, wave, DEPTH))["kr"]
    except ValueError:
        out["kr"] = float("nan")
    return out


def blew_up(r):
    """A run whose gauges went NaN: kept in the table, left out of the plot."""
    errs = (r["height_error_1L"], r["height_error_3L"], r["period_error_3L"])
    return not all(math.isfinite(e) for e in errs)


def plot(rows, path):
    from sphtank.plots import figure, save
    fig, ax = figure(1, 1, height=4.5, width=7.5)
    a = ax[0, 0]
    for r in rows:
        if blew_up(r):
            continue
        marker = "o" if r["group"] == "resolution" else "s"
        a.plot(r["wall_s"], 100 * abs(r["height_error_3L"]), marker,
               color="C0" if marker == "o" else "C1")
        a.annotate(r["label"], (r["wall_s"], 100 * abs(r["height_error_3L"])), fontsize=6,
                   xytext=(3, 3), textcoords="offset points")
    a.set_xscale("log")
    a.set_xlabel("wall time [s]")
    a.set_ylabel("|wave height error| at 3 wavelengths [%]")
    a.axhline(5, color="k", lw=0.6, ls="--")
    a.axhline(2, color="k", lw=0.6, ls=":")
    a.set_title("accuracy versus cost: circles resolution, squares one option changed")
    save(fig, path)


def table(rows, machine=None):
    """Markdown table; machine is the one the rows were measured on."""
    where = (f"Machine: {machine['cpu']}, {machine['cores']} cores, "
             f"{machine.get('threads', 2)} thread(s). ") if machine else ""
    lines = [where + "Baseline: " + ", ".join(f"{k} {v}" for k, v in BASELINE.items()) + ".", "",
             "| run | H/dx | particles | steps | wall [s] | ns/particle-step | height err 1L | "
             "height err 3L | period err 3L | Kr |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if blew_up(r):
            cells = "blew up | | |"
        else:
            errs = (r["height_error_1L"], r["height_error_3L"], r["period_error_3L"])
            cells = " | ".join(f"{e:+.1%}" for e in errs) + f" | {r['kr']:.3f}"
        lines.append(f"| {r['label']} | {r['H_over_dx']:.1f} | {r['particles']} | {r['steps']} "
                     f"| {r['wall_s']:.0f} | {r['ns_per_particle_step']:.0f} | {cells} |")
    for tol in (0.05, 0.02):
        ok = [r for r in rows if abs(r["height_error_3L"]) < tol and abs(r["height_error_1L"]) < tol]
        best = min(ok, key=lambda r: r["wall_s"]) if ok else None
        lines.append("")
        lines.append(f"Cheapest setting with the wave-height error below {tol:.0%} at one and at "
                     f"three wavelengths: " + (f"**{best['label']}** ({best['wall_s']:.0f} s)"
                                               if best else "none of the runs"))
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--threads", type=int, default=2,
                    help="OpenMP threads (results do not depend on it; wall times do)")
    ap.add_argument("--resolutions", type=float, nargs="*", default=[2.5, 3.6, 5.0],
                    help="H/dx values")
    ap.add_argument("--baseline", type=float, default=2.5, help="H/dx of the option runs")
    ap.add_argument("--add", action="store_true",
                    help="run only the --resolutions given and merge them into "
                         "accuracy_cost.json (replacing rows of the same label)")
    ap.add_argument("--replot", action="store_true",
                    help="only redraw the table and plot from accuracy_cost.json")
    args = ap.parse_args(argv)
    if args.replot:
        with open(os.path.join(RESULTS, "accuracy_cost.json")) as fh:
            saved = json.load(fh)
        write(saved["rows"], saved.get("machine"))
        return 0
    import sphtank as st
    from bench import machine
    st.set_threads(1 if args.quick else args.threads)  # quick: a smoke test beside other tests
    here = dict(machine(), threads=1 if args.quick else args.threads)
    rows = []
    res = [(f"H/dx {r:g}", "resolution", r, {}) for r in sorted(args.resolutions)]
    if args.quick:
        runs = [("quick", "resolution", HEIGHT / 0.05, {})]
    elif args.add:
        with open(os.path.join(RESULTS, "accuracy_cost.json")) as fh:
            saved = json.load(fh)
        if saved.get("machine") != here:
            print(f"note: adding runs from {here['cpu']} to a study from "
                  f"{(saved.get('machine') or {}).get('cpu', 'an unrecorded machine')}",
                  file=sys.stderr)
        labels = {r[0] for r in res}
        rows = [r for r in saved["rows"] if r["label"] not in labels]
        runs = res
    else:
        # cheapest first, so that a study cut short still holds every option
        runs = [r for r in res if r[2] <= args.baseline]
        runs += [(name, "option", args.baseline, opts) for name, opts in OPTIONS]
        runs += [r for r in res if r[2] > args.baseline]
    for label, group, hdx, opts in runs:
        r = measure(HEIGHT / hdx, opts, quick=args.quick)
        r.update(label=label, group=group, options=opts)
        rows.append(r)
        print(f"{label:28s} H/dx {r['H_over_dx']:5.1f} {r['particles']:7d} particles "
              f"{r['wall_s']:7.0f} s  height {r['height_error_1L']:+.3f} / {r['height_error_3L']:+.3f} "
              f"Kr {r['kr']:.3f}", flush=True)
        if not args.quick:  # an interrupted study keeps what it measured
            write(rows, here)
    if args.quick:
        print(table(rows, here))
    return 0


def write(rows, machine):
    os.makedirs(RESULTS, exist_ok=True)
    with open(os.path.join(RESULTS, "accuracy_cost.json"), "w") as fh:
        json.dump({"machine": machine, "baseline": BASELINE, "rows": rows}, fh, indent=2,
                  default=str)
    with open(os.path.join(RESULTS, "accuracy_cost.md"), "w") as fh:
        fh.write(table(rows, machine))
    plot(rows, os.path.join(RESULTS, "accuracy_cost.png"))


if __name__ == "__main__":
    sys.exit(main())
