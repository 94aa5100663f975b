"""The benchmark and the accuracy study run end to end at tiny sizes, so
that their code cannot rot (timings are never asserted)."""
import os
import re
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def test_bench_quick():
    r = subprocess.run([sys.executable, "bench/bench.py", "--quick", "--sizes", "1500",
                        "--threads", "1"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "| dam_break | " in r.stdout and "| flume | " in r.stdout
    assert "| flume_verlet | " in r.stdout
    # the feedback loop's Python share is measured, and small beside a step
    share = re.search(r"particles / 1 thr: ([0-9.]+)%", r.stdout)
    assert share and 0.0 < float(share.group(1)) < 50.0, r.stdout


def test_accuracy_study_quick():
    r = subprocess.run([sys.executable, "bench/accuracy_cost.py", "--quick"], cwd=ROOT,
                       capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
    assert r.returncode == 0, r.stderr
    # its one run went through the sweep and was measured
    assert "Cheapest setting" in r.stdout and "| quick |" in r.stdout
    assert "blew up" not in r.stdout


@pytest.mark.parametrize("args, expected", [
    (["slosh_decay.py", "--hdx", "1.5", "--coefh", "1.4"], ["| 1.98 (1.4) | "]),
    (["flume_decay.py", "--hdx", "1.2", "--periods", "1"], ["3.0 L (x = 5.99 m): "]),
    (["surface_creep.py", "--dx", "0.05", "--times", "0.5", "1", "--set", "filter=none",
      "--set"], ["| filter=none | ", "| defaults | "]),
    (["late_waves.py", "--dx", "0.05", "--length", "6", "--t-end", "8", "--late", "6"],
     ["| 1.50 | ", "| 3.00 | "]),
    (["gauge_response.py", "--dx", "0.02", "--lengths", "40"], ["| 40 | "]),
    (["irregular_decay.py", "--dx", "0.08", "--t-end", "25"], ["  x =  8.0 m: "]),
    (["crest_sections.py", "--dx", "0.06", "--t-end", "14", "--pump"],
     ["basin, pump-back", "l/m per wave: middle "]),
    (["weir_corner.py", "--dx", "0.05", "--t-end", "0.3"], [" put back, 0 lost, Max Mach "]),
])
def test_numerics_scripts_run(args, expected):
    # the commands behind docs/numerics.md's tables
    r = subprocess.run([sys.executable, os.path.join("bench", args[0]), *args[1:]], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert all(e in r.stdout for e in expected) and "nan" not in r.stdout, r.stdout


def test_accuracy_table_picks_the_cheapest_and_flags_blow_ups():
    sys.path.insert(0, os.path.join(ROOT, "bench"))
    import accuracy_cost

    def row(label, wall, e1, e3):
        return dict(label=label, H_over_dx=2.5, particles=100, steps=10, wall_s=wall,
                    ns_per_particle_step=300.0, height_error_1L=e1, height_error_3L=e3,
                    period_error_3L=0.0, kr=0.01)
    nan = float("nan")
    t = accuracy_cost.table([row("slow", 10.0, -0.01, 0.03), row("coarse", 5.0, -0.01, 0.06),
                             row("broken", 1.0, nan, nan), row("best", 20.0, 0.001, -0.015)])
    lines = t.splitlines()
    assert any(l.startswith("| broken |") and "blew up" in l for l in lines)
    # "coarse" misses 5% at 3 L and "broken" has no error, so neither is picked
    assert "below 5% at one and at three wavelengths: **slow** (10 s)" in t
    assert "below 2% at one and at three wavelengths: **best** (20 s)" in t


def test_size_spread_divides_out_the_machines_spells():
    sys.path.insert(0, os.path.join(ROOT, "bench"))
    import bench

    def run(ns, n):
        return {"ns_per_particle_step": ns, "particles": n}
    # round 2 is a slow spell for the whole machine and round 3 has one noisy
    # run; size 7 costs 10% more than size 5 in the other rounds
    ns = {5: [100.0, 300.0, 100.0], 7: [110.0, 330.0, 200.0]}
    runs = {(s, n, 1): [run(v, n) for v in ns[n]] for s in bench.SCENES for n in ns}
    sp = bench.size_spreads(runs, (5, 7), (1,))
    assert [r["scene"] for r in sp] == list(bench.SCENES)
    assert sp[0]["slowest"] == 7 and sp[0]["fastest"] == 5
    assert sp[0]["spread"] == pytest.approx(0.1)
    assert sp[0]["ns_by_round"][7] == [110.0, 330.0, 200.0]
