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


def test_variants_and_a_list_of_points_run_through_the_sweep(tmp_path):
    import sphtank as st
    out = str(tmp_path / "sw")
    # a case's variants are a sweep over the name `variant`; a family that is
    # not a product is a list of points (the accuracy-cost study is one)
    rows = st.sweep("sponge_layer", [{"variant": "with_zone"}, {"variant": "without_zone"},
                                     {"variant": "with_zone", "cfl": 0.1}], out, workers=2,
                    options={"--dx": "0.08", "--t-end": "1.0"}, progress=False)
    assert [r["status"] for r in rows] == ["done"] * 3
    assert [r["variant"] for r in rows] == ["with_zone", "without_zone", "with_zone"]
    for r, d in zip(rows, sorted(x for x in os.listdir(out) if x.startswith("point_"))):
        with open(os.path.join(out, d, r["variant"], "run.json")) as fh:
            info = json.load(fh)
        assert info["variant"] == r["variant"]
    assert info["config"]["cfl"] == 0.1
    assert [x["status"] for x in table(out)] == ["done"] * 3
    # run again: all three are kept
    again = st.sweep("sponge_layer", [{"variant": "with_zone"}, {"variant": "without_zone"},
                                      {"variant": "with_zone", "cfl": 0.1}], out, workers=1,
                     options={"--dx": "0.08", "--t-end": "1.0"}, progress=False)
    assert [r["status"] for r in again] == ["done (kept)"] * 3
    with pytest.raises(ValueError, match="no variant 'wavy'"):
        st.sweep("sponge_layer", [{"variant": "wavy"}], out)


@pytest.mark.parametrize("kind, directive", [("slurm", "#SBATCH -p debug"),
                                             ("pbs", "#PBS -q debug")])
def test_batch_clusters_book_the_points_threads(kind, directive):
    pytest.importorskip("dask_jobqueue")
    from sphtank.sweep import jobqueue_cluster
    cluster = jobqueue_cluster(kind, "queue=debug,walltime=01:00:00,memory=2GB", threads=3)
    try:
        script = cluster.job_script()
    finally:
        cluster.close()
    assert directive in script
    # one point at a time per job, with its threads' cores booked
    assert "--nthreads 1" in script
    assert ("--cpus-per-task=3" in script) if kind == "slurm" else ("ncpus=3" in script)
    with pytest.raises(ValueError, match="'walltime' must be key=value"):
        jobqueue_cluster(kind, "walltime", threads=1)
    with pytest.raises(ValueError, match="--pbs 'colour=red'"):
        jobqueue_cluster("pbs", "colour=red")


def test_only_one_cluster_is_given(tmp_path):
    r = sweep("--set", "H=0.05", "--slurm", "queue=x", "--pbs", "--out", str(tmp_path / "sw"))
    assert r.returncode == 2 and "one of --scheduler, --slurm, --pbs" in r.stderr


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
