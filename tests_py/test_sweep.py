"""Sweeps on dask: four tiny points on a local cluster, kept when run again,
a failing point recorded while the others finish, and a real scheduler with
two workers, one of them killed in the middle of a point."""
import csv
import json
import os
import signal
import subprocess
import sys
import time

import pytest

pytest.importorskip("distributed")

SPHTANK = os.path.join(os.path.dirname(sys.executable), "sphtank")
TINY = ["--dx", "0.08", "--t-end", "1.5"]


def sweep(*args, **kw):
    return subprocess.run([SPHTANK, "sweep", "wave_flume", *args, *TINY], capture_output=True,
                          text=True, timeout=600, **kw)


def table(out):
    with open(os.path.join(out, "sweep.csv")) as fh:
        return list(csv.DictReader(fh))


def test_four_points_on_two_local_workers_then_kept(tmp_path):
    out = str(tmp_path / "sw")
    r = sweep("--set", "H=0.04,0.06", "--set", "T=1.0:1.2:2", "--workers", "2", "--out", out)
    assert r.returncode == 0, r.stderr
    rows = table(out)
    assert [(float(x["H"]), float(x["T"])) for x in rows] == \
        [(0.04, 1.0), (0.04, 1.2), (0.06, 1.0), (0.06, 1.2)]
    assert all(x["status"] == "done" for x in rows)
    for d in sorted(os.listdir(out)):
        if d.startswith("point_"):
            with open(os.path.join(out, d, "run.json")) as fh:
                s = json.load(fh)
            # each point ran the case with its own wave
            assert s["settings"]["H"] in (0.04, 0.06) and s["settings"]["T"] in (1.0, 1.2)
    with open(os.path.join(out, "sweep.json")) as fh:
        meta = json.load(fh)
    assert meta["grid"] == {"H": [0.04, 0.06], "T": [1.0, 1.2]} and meta["versions"]
    assert "4/4 points finished" in r.stderr
    again = sweep("--set", "H=0.04,0.06", "--set", "T=1.0:1.2:2", "--workers", "2",
                  "--out", out)
    assert again.returncode == 0
    assert all(x["status"] == "done (kept)" for x in table(out))


def test_a_failing_point_is_recorded_and_the_others_finish(tmp_path):
    out = str(tmp_path / "sw")
    r = sweep("--set", "H=0.05,-1", "--workers", "2", "--out", out)
    assert r.returncode == 1
    rows = {x["H"]: x for x in table(out)}
    assert rows["0.05"]["status"] == "done"
    assert rows["-1.0"]["status"].startswith("failed") and "height" in rows["-1.0"]["status"]


def test_a_bad_name_is_refused_before_anything_runs(tmp_path):
    r = sweep("--set", "Q=1,2", "--out", str(tmp_path / "sw"))
    assert r.returncode == 2 and "has no parameter 'Q'" in r.stderr
    assert not os.path.exists(tmp_path / "sw" / "sweep.csv")


def test_a_killed_worker_loses_no_point(tmp_path):
    sched = str(tmp_path / "scheduler.json")
    bindir = os.path.dirname(sys.executable)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    s = subprocess.Popen([os.path.join(bindir, "dask"), "scheduler", "--scheduler-file", sched,
                          "--port", "0", "--dashboard-address", ":0"],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    workers = []
    try:
        for _ in range(200):
            if os.path.exists(sched):
                break
            time.sleep(0.1)
        with open(sched) as fh:
            address = json.load(fh)["address"]
        for _ in range(2):
            workers.append(subprocess.Popen(
                [os.path.join(bindir, "dask"), "worker", address, "--nworkers", "1",
                 "--nthreads", "1", "--no-dashboard"], stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL, env=env))
        out = str(tmp_path / "sw")
        p = subprocess.Popen([SPHTANK, "sweep", "wave_flume", "--set", "H=0.04,0.05,0.06",
                              "--dx", "0.06", "--t-end", "3", "--scheduler", address,
                              "--out", out, "--checkpoint-every", "0.5"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        # kill one worker once a point is under way
        for _ in range(600):
            if any(os.path.exists(os.path.join(out, d, "checkpoint.h5"))
                   for d in (os.listdir(out) if os.path.isdir(out) else [])
                   if d.startswith("point_")):
                break
            time.sleep(0.1)
        workers[0].send_signal(signal.SIGKILL)
        err = p.communicate(timeout=600)[1]
        assert p.returncode == 0, err
        rows = table(out)
        assert len(rows) == 3 and all(x["status"] == "done" for x in rows), rows
    finally:
        for w in workers:
            w.kill()
        s.kill()
