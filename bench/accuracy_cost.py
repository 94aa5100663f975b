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
steps), so H/dx 5 to 15 (the third command) takes about nine
hours: H/dx 5 took 580 s, H/dx 15 alone would take 27 times that.

Every run is a point of a sweep (sphtank.sweep) of the case in
bench/study_case.py, one worker at a time so that the wall times are clean;
--runs DIR keeps the runs' folders (a study started again in the same DIR
skips the points it finished), --workers N spreads them (wall times then
include the sharing). Writes bench/results/accuracy_cost.json,
accuracy_cost.md and accuracy_cost.png (error against wall time)."""
import argparse
import json
import math
import os
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")

sys.path.insert(0, HERE)
# the study's flume, also used by flume_decay.py
from study_case import BASELINE, DEPTH, HEIGHT, PERIOD, flume  # noqa: E402,F401

STUDY_CASE = os.path.join(HERE, "study_case.py")
OPTIONS = [  # one change at a time around the baseline
    ("h = 1.41 dx (coefh 1.0)", {"coefh": 1.0}),
    ("h = 2.12 dx (coefh 1.5)", {"coefh": 1.5}),
    ("h = 2.26 dx (coefh 1.6)", {"coefh": 1.6}),
    ("CFL 0.2", {"cfl": 0.2}),
    ("Verlet", {"integrator": "verlet"}),
    ("Verlet, CFL 0.175", {"integrator": "verlet", "cfl": 0.175}),
    ("Verlet, CFL 0.2", {"integrator": "verlet", "cfl": 0.2}),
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
    (numbers where they parse as numbers, true and false as booleans)."""
    out = {}
    for item in items:
        key, _, value = item.partition("=")
        if value in ("true", "false"):
            out[key] = value == "true"
            continue
        try:
            out[key] = float(value)
        except ValueError:
            out[key] = value
    return out


def measure(runs, out, threads, workers):
    """Runs the study's points ((label, group, H/dx, options) tuples) as a
    sweep into out; returns one row per run (status "failed ..." for a run
    that stopped, e.g. every particle lost)."""
    from sphtank.sweep import sweep
    pts = [dict({"hdx": hdx}, **opts) for _, _, hdx, opts in runs]
    rows = sweep(STUDY_CASE, pts, out, workers=workers, threads=threads, progress=False)
    out_rows = []
    for (label, group, hdx, opts), r in zip(runs, rows):
        row = {k: r.get(k) for k in ("dx_m", "H_over_dx", "particles", "steps", "wall_s")}
        # run.json holds a metric that could not be computed as null
        for k in ("height_error_1L", "height_error_3L", "period_error_1L", "period_error_3L",
                  "kr"):
            row[k] = float("nan") if r.get(k) is None else r[k]
        row["ns_per_particle_step"] = r.get("ns_per_particle_step_wall")
        if not r["status"].startswith("done"):
            row.update(H_over_dx=hdx, particles=0, steps=0, status=r["status"],
                       **{k: float("nan") for k in ("height_error_1L", "height_error_3L",
                                                    "period_error_3L", "kr")})
        row.update(label=label, group=group, options=opts)
        out_rows.append(row)
    return out_rows


def blew_up(r):
    """A run whose gauges went NaN: kept in the table, left out of the plot."""
    errs = (r["height_error_1L"], r["height_error_3L"], r["period_error_3L"])
    return not all(e is not None and math.isfinite(e) for e in errs)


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
        ns = r["ns_per_particle_step"]
        lines.append(f"| {r['label']} | {r['H_over_dx']:.1f} | {r['particles']} | {r['steps']} "
                     f"| {r['wall_s']:.0f} | {'' if ns is None else f'{ns:.0f}'} | {cells} |")
    for tol in (0.05, 0.02):
        ok = [r for r in rows if not blew_up(r) and abs(r["height_error_3L"]) < tol and
              abs(r["height_error_1L"]) < tol]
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
                    help="run only the --resolutions given (and the --options rows) and "
                         "merge them into accuracy_cost.json (replacing rows of the same "
                         "label)")
    ap.add_argument("--options", nargs="*", metavar="LABEL",
                    help="run only these option rows (labels as in OPTIONS) and merge "
                         "them into accuracy_cost.json")
    ap.add_argument("--replot", action="store_true",
                    help="only redraw the table and plot from accuracy_cost.json")
    ap.add_argument("--runs", metavar="DIR",
                    help="keep the runs' folders here (default: a temporary folder)")
    ap.add_argument("--workers", type=int, default=1,
                    help="runs at a time (default 1: clean wall times)")
    args = ap.parse_args(argv)
    if args.replot:
        with open(os.path.join(RESULTS, "accuracy_cost.json")) as fh:
            saved = json.load(fh)
        write(saved["rows"], saved.get("machine"))
        return 0
    from bench import machine
    threads = 1 if args.quick else args.threads  # quick: a smoke test beside other tests
    here = dict(machine(), threads=threads)
    rows = []
    res = [(f"H/dx {r:g}", "resolution", r, {}) for r in sorted(args.resolutions)]
    if args.quick:
        runs = [("quick", "resolution", HEIGHT / 0.05, {"quick": 1})]
    elif args.add or args.options is not None:
        with open(os.path.join(RESULTS, "accuracy_cost.json")) as fh:
            saved = json.load(fh)
        if saved.get("machine") != here:
            print(f"note: adding runs from {here['cpu']} to a study from "
                  f"{(saved.get('machine') or {}).get('cpu', 'an unrecorded machine')}",
                  file=sys.stderr)
        runs = res if args.add else []
        if args.options is not None:
            known = dict(OPTIONS)
            bad = [o for o in args.options if o not in known]
            if bad:
                ap.error(f"unknown option rows {bad}; rows are {', '.join(known)}")
            runs += [(o, "option", args.baseline, known[o]) for o in args.options]
        labels = {r[0] for r in runs}
        rows = [r for r in saved["rows"] if r["label"] not in labels]
    else:
        # cheapest first, so that a study cut short still holds every option
        runs = [r for r in res if r[2] <= args.baseline]
        runs += [(name, "option", args.baseline, opts) for name, opts in OPTIONS]
        runs += [r for r in res if r[2] > args.baseline]
    with tempfile.TemporaryDirectory() as tmp:
        out = args.runs or tmp
        # one worker: a sweep per run, so that an interrupted study keeps what
        # it measured; more: one sweep over them all
        batches = [[run] for run in runs] if args.workers == 1 else [runs]
        for batch in batches:
            found = measure(batch, os.path.join(out, _slug(batch[0][0]) if len(batch) == 1
                                                else "all"), threads, args.workers)
            rows.extend(found)
            for r in found:
                print(f"{r['label']:28s} H/dx {r['H_over_dx']:5.1f} {r['particles']:7d} "
                      f"particles {r['wall_s']:7.0f} s  height {r['height_error_1L']:+.3f} / "
                      f"{r['height_error_3L']:+.3f} Kr {r['kr']:.3f} {r.get('status', '')}",
                      flush=True)
            if not args.quick:
                write(rows, here)
    if args.quick:
        print(table(rows, here))
    return 0


def _slug(label):
    return "".join(c if c.isalnum() or c in ".-" else "_" for c in label)


def ordered(rows):
    """The study's own order (main's): resolutions up to the baseline, the
    options as OPTIONS lists them, then the finer resolutions; so that rows
    merged in later sit where a whole study would put them."""
    names = [name for name, _ in OPTIONS]
    base = next((r["H_over_dx"] for r in rows if r["group"] == "option"), 2.5)

    def key(r):
        if r["group"] == "resolution":
            return (0 if r["H_over_dx"] <= base else 2, r["H_over_dx"])
        return (1, names.index(r["label"]) if r["label"] in names else len(names))
    return sorted(rows, key=key)


def write(rows, machine):
    rows = ordered(rows)
    os.makedirs(RESULTS, exist_ok=True)
    with open(os.path.join(RESULTS, "accuracy_cost.json"), "w") as fh:
        json.dump({"machine": machine, "baseline": BASELINE, "rows": rows}, fh, indent=2,
                  default=str)
    with open(os.path.join(RESULTS, "accuracy_cost.md"), "w") as fh:
        fh.write(table(rows, machine))
    plot(rows, os.path.join(RESULTS, "accuracy_cost.png"))


if __name__ == "__main__":
    sys.exit(main())
