"""Speed benchmark: ns per particle-step, interactions per second, where the
time goes and resident memory per particle, for the 2-D dam break and the
reference flume at about 5k, 20k, 80k and 320k particles, 1 and 2 threads.

    .venv/bin/python bench/bench.py            # full run (make bench)
    .venv/bin/python bench/bench.py --quick    # tiny sizes (a smoke test)

Each measurement runs in its own process so that peak memory is its own.
Results: bench/results/bench.json and bench/results/bench.md."""
import argparse
import json
import math
import os
import platform
import resource
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")
SIZES = (5_000, 20_000, 80_000, 320_000)


def machine():
    model = "unknown"
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return {"cpu": model, "cores": os.cpu_count(), "python": platform.python_version(),
            "machine": platform.machine()}


def dam_break_scene(n):
    """Column 1 m wide and 2 m high in a 4 m tank, artificial viscosity."""
    import sphtank as st
    dx = (2.0 / n) ** 0.5
    s = st.Scene(dx=dx, depth=2.0, name="bench_dam_break")
    s.tank(length=4.0, height=3.0)
    s.fluid_box(0.0, 0.0, 1.0, 2.0)
    s.physics(viscosity="artificial", alpha=0.1, sps=False, filter="none", coefsound=20.0)
    return s


def flume_scene(n):
    """The paper's flume physics: laminar + SPS, MLS every 30 steps, absorbing
    piston updated every step, damping zone, two gauges."""
    import sphtank as st
    depth, length = 0.45, 10.0
    dx = (depth * length / n) ** 0.5
    s = st.Scene(dx=dx, depth=depth, name="bench_flume")
    s.tank(length=length, height=0.8)
    s.piston(wave=st.RegularWave(0.067, 1.2), absorbing=True)
    s.fill()
    s.damping_zone(7.0, 10.0)
    s.gauge(1.3)
    s.gauge(6.4)
    return s


def flume_verlet_scene(n):
    """The flume with Verlet's one force pass per step instead of the
    predictor-corrector's two."""
    return flume_scene(n).physics(integrator="verlet")


SCENES = {"dam_break": dam_break_scene, "flume": flume_scene, "flume_verlet": flume_verlet_scene}


class _CallTimer:
    """Stands in for the package's libsph handle and times one of its
    functions, so that the share of a step spent in Python (the feedback
    loop, the binding's argument conversion) is what remains of the wall
    time."""

    def __init__(self, module, name):
        self.module, self.name, self.seconds = module, name, 0.0

    def __getattr__(self, attr):
        f = getattr(self.lib, attr)
        if attr != self.name:
            return f

        def timed(*args):
            t = time.perf_counter()
            try:
                return f(*args)
            finally:
                self.seconds += time.perf_counter() - t
        return timed

    def __enter__(self):
        self.lib, self.module.lib = self.module.lib, self
        return self

    def __exit__(self, *exc):
        self.module.lib = self.lib


def measure(scene_name, n, threads, steps):
    """One measurement (run in a child process); returns a dict."""
    import sphtank as st
    import sphtank.sim as simmod
    from sphtank.runner import Runner
    import tempfile
    base_rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    built = SCENES[scene_name](n).build()
    with tempfile.TemporaryDirectory() as tmp:
        runner = Runner(built, tmp, t_end=1e9, output_every=None, gauge_every=None,
                        progress=False, threads=threads)
        runner.prepare()
        sim = runner.sim
        nparticles = len(built.x)
        for _ in range(5):  # warm-up: first sort and list build
            sim.step()
        feedback = bool(runner.ctl)
        in_c = _CallTimer(simmod, "sph_sim_step_paddles")
        s0, t0 = sim.stats(), time.perf_counter()
        if feedback:
            with in_c:
                for _ in range(steps):  # the absorbing paddle's Python loop
                    runner.feedback_step()
        else:
            sim.run(1e9, max_steps=steps)
        wall = time.perf_counter() - t0
        s1 = sim.stats()
        # gauges, timed separately
        t2 = time.perf_counter()
        for g in built.gauges:
            for _ in range(20):
                sim.surface(g["x"])
        gauge_call = (time.perf_counter() - t2) / max(20 * len(built.gauges), 1)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    c_keys = ("t_neighbors", "t_forces", "t_integrate", "t_filter", "t_damping")
    shares = {k[2:]: (s1[k] - s0[k]) / wall for k in c_keys}
    shares["gauges_and_python_loop"] = max(0.0, 1.0 - sum(shares.values()))
    ps = steps * nparticles
    return {
        "scene": scene_name, "particles": nparticles, "threads": threads, "steps": steps,
        "ns_per_particle_step": 1e9 * wall / ps,
        "python_share": 1.0 - in_c.seconds / wall if feedback else 0.0,
        "interactions_per_s": (s1["pairs_per_step"] * steps) / wall,
        "mean_neighbors": s1["mean_neighbors"],
        "list_entries_per_particle": s1["list_entries"],
        "time_share": shares,
        "gauge_call_us": 1e6 * gauge_call,
        "peak_rss_bytes_per_particle": (peak - base_rss) * 1024.0 / nparticles,
    }


def steps_for(n, quick):
    """About 4e6 particle-steps, in whole filter periods and at least two, so
    that every size pays its share of the filter (20 steps at 320k had none)."""
    from sphtank.scene import DEFAULT_PHYSICS
    if quick:
        return 10
    period = DEFAULT_PHYSICS["filter_period"]
    return max(2, min(400, int(4e6 / n)) // period) * period


def size_spreads(runs, sizes, threads):
    """The cost's spread over sizes: each run divided by the geometric mean
    of its round's sizes (the sizes of one round run a minute or so apart, so
    the machine's slower spells divide out), the median of those ratios per
    size over the rounds, then slowest / fastest - 1. The max / min of one
    round's noisy values would overstate it."""
    out = []
    for scene in SCENES:
        for t in threads:
            # by the particle count each size actually built
            ns = {runs[scene, n, t][0]["particles"]:
                  [r["ns_per_particle_step"] for r in runs[scene, n, t]] for n in sizes}
            ratios = {p: [] for p in ns}
            for k in range(len(runs[scene, sizes[0], t])):
                mean = math.exp(sum(math.log(v[k]) for v in ns.values()) / len(ns))
                for p in ns:
                    ratios[p].append(ns[p][k] / mean)
            med = {p: statistics.median(r) for p, r in ratios.items()}
            slow, fast = max(med, key=med.get), min(med, key=med.get)
            out.append({"scene": scene, "threads": t, "relative": med,
                        "spread": med[slow] / med[fast] - 1.0, "slowest": slow,
                        "fastest": fast, "ns_by_round": ns})
    return out


def markdown(results, info, spreads):
    lines = [f"Machine: {info['cpu']}, {info['cores']} cores. Output off. "
             "ns per particle-step is wall time; the flume includes the absorbing paddle's "
             f"Python feedback every step. Each row is the median of {info['repeat']} runs "
             "(by ns/particle-step), one per round over all rows. \"other\" is the C work outside the timed phases "
             "(pressure update, exclusion checks, speed statistics), gauges and Python.", "",
             "| scene | particles | threads | ns/particle-step | interactions/s | neighbours "
             "| forces | neighbour search | integration | filter | damping | other "
             "| memory B/particle |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        sh = r["time_share"]
        lines.append(
            f"| {r['scene']} | {r['particles']} | {r['threads']} | {r['ns_per_particle_step']:.0f} "
            f"| {r['interactions_per_s']:.3g} | {r['mean_neighbors']:.1f} | {sh['forces']:.0%} "
            f"| {sh['neighbors']:.0%} | {sh['integrate']:.0%} | {sh['filter']:.0%} "
            f"| {sh['damping']:.0%} | {sh['gauges_and_python_loop']:.0%} "
            f"| {r['peak_rss_bytes_per_particle']:.0f} |")
    flume = [r for r in results if r["scene"].startswith("flume")]
    if flume:
        lines += ["", "Share of the flume's wall time spent in Python (the feedback loop and "
                  "the binding, outside its one libsph call per step): " +
                  ", ".join(f"{r['scene']} {r['particles']} particles / {r['threads']} thr: "
                            f"{r['python_share']:.1%}" for r in flume)]
    lines += ["", "Cost of each size relative to its round's geometric mean over sizes, "
              "median over rounds, and the spread (slowest / fastest - 1):", "",
              "| scene | threads | relative cost by size | spread |", "|---|---|---|---|"]
    for sp in spreads:
        rel = ", ".join(f"{n}: {v:.2f}" for n, v in sp["relative"].items())
        lines.append(f"| {sp['scene']} | {sp['threads']} | {rel} | {sp['spread']:.0%} "
                     f"({sp['slowest']} slowest) |")
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="tiny sizes, no files written")
    ap.add_argument("--sizes", type=int, nargs="*", help="particle counts")
    ap.add_argument("--threads", type=int, nargs="*", default=[1, 2])
    ap.add_argument("--repeat", type=int, default=3, help="runs per row; the median is kept")
    ap.add_argument("--child", nargs=4, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        scene, n, threads, steps = args.child
        print(json.dumps(measure(scene, int(n), int(threads), int(steps))))
        return 0
    sizes = args.sizes or ((1500, 3000) if args.quick else SIZES)
    info = dict(machine(), repeat=1 if args.quick else args.repeat)
    rows = [(scene, n, threads) for scene in SCENES for n in sizes for threads in args.threads]
    runs = {row: [] for row in rows}
    # Rounds over all rows rather than repeats of one row: other work on the
    # machine comes in spells of minutes, which a row's median then outvotes.
    for k in range(info["repeat"]):
        for scene, n, threads in rows:
            cmd = [sys.executable, os.path.abspath(__file__), "--child", scene, str(n),
                   str(threads), str(steps_for(n, args.quick))]
            out = subprocess.run(cmd, check=True, capture_output=True, text=True)
            runs[scene, n, threads].append(json.loads(out.stdout.strip().splitlines()[-1]))
        print(f"round {k + 1} of {info['repeat']} done", flush=True)
    spreads = size_spreads(runs, sizes, args.threads)
    results = []
    for row in rows:
        r = sorted(runs[row], key=lambda r: r["ns_per_particle_step"])[len(runs[row]) // 2]
        results.append(r)
        print(f"{row[0]:10s} {r['particles']:7d} particles {row[2]} thr: "
              f"{r['ns_per_particle_step']:7.0f} ns/particle-step, "
              f"{r['peak_rss_bytes_per_particle']:5.0f} B/particle", flush=True)
    if not args.quick:
        os.makedirs(RESULTS, exist_ok=True)
        with open(os.path.join(RESULTS, "bench.json"), "w") as fh:
            json.dump({"machine": info, "results": results, "spreads": spreads}, fh, indent=2)
        with open(os.path.join(RESULTS, "bench.md"), "w") as fh:
            fh.write(markdown(results, info, spreads))
    else:
        print(markdown(results, info, spreads))
    return 0


if __name__ == "__main__":
    sys.exit(main())
