"""No lost work: a run stopped by the wall-time limit or by SIGINT writes a
checkpoint, and resuming from it gives the uninterrupted run bit for bit."""
import os
import re
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import sphtank as st
from sphtank.runner import Runner
from test_restart import by_id, paddle_scene

T_END = 0.3


SCENES = {"regular, exact gain": lambda: paddle_scene(),
          # the broadband absorber's filter state travels in the checkpoint too
          "irregular, broadband": lambda: paddle_scene(st.IrregularWave(0.03, 1.0, n=50),
                                                       "broadband")}


@pytest.mark.parametrize("scene", SCENES)
def test_wall_limit_stops_anywhere_and_resumes_exactly(tmp_path, scene):
    paddle_scene = SCENES[scene]
    full = Runner(paddle_scene().build(), str(tmp_path / "full"), T_END, progress=False).run()
    # a fifth of the full run's stepping time, so that it stops several times
    # however fast the machine is
    limit = full.info["wall_s"] / 5
    d = str(tmp_path / "cut")
    with pytest.raises(st.RunInterrupted) as e:
        Runner(paddle_scene().build(), d, T_END, progress=False, max_wall=limit).run()
    assert "wall-time limit" in str(e.value) and 0.0 < e.value.time < T_END
    # stop again and again at wall-clock (so arbitrary) points, then finish
    times = [e.value.time]
    while True:
        sim, meta = Runner.read_meta(d)
        try:
            result = Runner(paddle_scene().build(), d, T_END, progress=False,
                            max_wall=limit).run(resume=(sim, meta))
            break
        except st.RunInterrupted as again:
            assert again.time >= times[-1]
            times.append(again.time)
    assert len(times) >= 2
    a, b = by_id(full.sim), by_id(result.sim)
    for k in a:
        assert np.array_equal(a[k], b[k]), k
    assert full.sim.steps == result.sim.steps
    with open(tmp_path / "full" / "gauges.csv") as f1, open(os.path.join(d, "gauges.csv")) as f2:
        assert f1.read() == f2.read()


def cli(*args, **kw):
    return subprocess.Popen([sys.executable, "-m", "sphtank.cli", *args], text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, **kw)


def full_still_water(tmp_path):
    """Runs the reference into tmp_path/full; returns the CLI arguments."""
    args = ["run", "still_water", "--t-end", "0.6", "--dx", "0.04", "--threads", "1"]
    full = cli(*args, "--out", str(tmp_path / "full"), "--quiet")
    assert full.wait(timeout=300) == 0, full.stderr.read()
    return args


def resume_matches(full, d):
    """Resumes d by the CLI and checks it ends as the run in full, bit for bit."""
    r = cli("run", "--resume", d, "--threads", "1", "--quiet")
    assert r.wait(timeout=300) == 0, r.stderr.read()
    a = by_id(st.Simulation.from_checkpoint(os.path.join(full, "checkpoint.h5"))[0])
    b = by_id(st.Simulation.from_checkpoint(os.path.join(d, "checkpoint.h5"))[0])
    for k in a:
        assert np.array_equal(a[k], b[k]), k
    with open(os.path.join(full, "gauges.csv")) as f1, open(os.path.join(d, "gauges.csv")) as f2:
        assert f1.read() == f2.read()
    # the resumed run finishes the case as the uninterrupted one did
    for name in ("run.json", "plot.png"):
        assert os.path.exists(os.path.join(d, name)), name


def test_sigint_checkpoints_and_resume_matches(tmp_path):
    args = full_still_water(tmp_path)
    d = str(tmp_path / "cut")
    p = cli(*args, "--out", d)
    # the progress lines go to stderr; interrupt after the first one
    first = p.stderr.readline()
    assert "t =" in first, first
    p.send_signal(signal.SIGINT)
    rest = p.stderr.read()
    assert p.wait(timeout=300) == 130, rest
    assert "interrupted by SIGINT" in rest and "--resume" in rest
    resume_matches(str(tmp_path / "full"), d)


def test_a_killed_run_resumes_from_its_periodic_checkpoint(tmp_path):
    args = full_still_water(tmp_path)
    d = str(tmp_path / "cut")
    p = cli(*args, "--out", d, "--checkpoint-every", "0.1")
    # progress lines come every 0.06 s of simulated time; SIGKILL (no chance
    # to write anything) once the run is past the second checkpoint
    while True:
        line = p.stderr.readline()
        assert line, p.wait()
        if "t =" in line and float(line.split("t = ")[1].split(" ")[0]) > 0.2:
            assert re.search(r" so far, about \d+ s to go$", line), line
            break
    p.kill()
    p.wait(timeout=60)
    sim, _ = Runner.read_meta(d)
    assert 0.1 <= sim.time < 0.6
    resume_matches(str(tmp_path / "full"), d)


def test_a_failing_run_keeps_its_gauge_records(tmp_path):
    def shake(sim):
        """From t = 0.05 s on, the fluid is set moving at +-1000 m/s, which puts
        the fixed dt far above the stability limit at the next step."""
        if sim.time > 0.05:
            p = sim.particles
            fluid = p.kind == st.sim.FLUID
            p.u[fluid] = np.where(np.arange(fluid.sum()) % 2, 1e3, -1e3)
        return 0.0

    s = paddle_scene()
    s.physics(dt=5e-5)
    s.sampler("shake [-]", shake)
    with pytest.raises(st.SphTimeStepError, match="stability limit"):
        Runner(s.build(), str(tmp_path), T_END, progress=False, checkpoint_every=0.02).run()
    with open(tmp_path / "gauges.csv") as fh:
        lines = fh.read().splitlines()
    t = [float(line.split(",")[0]) for line in lines[1:]]
    # the header and every sample up to the failure, just after t = 0.05 s
    assert lines[0].startswith("t [s]") and t[0] == 0.0 and 0.05 < t[-1] < 0.1, t
    # the last periodic checkpoint, at most one interval before the last
    # record, is the state to restart from
    sim, _ = Runner.read_meta(str(tmp_path))
    assert t[-1] - 0.02 < sim.time <= t[-1] + 1e-9, (sim.time, t[-1])


def test_a_bad_dt_fails_before_any_file(tmp_path):
    s = paddle_scene()
    s.physics(dt=0.01)  # far above the stability limit from the start
    with pytest.raises(st.SphTimeStepError, match="stability limit"):
        Runner(s.build(), str(tmp_path / "run"), T_END, progress=False).run()
    assert not os.path.exists(tmp_path / "run") or os.listdir(tmp_path / "run") == []


def test_a_second_run_into_a_busy_folder_is_refused_and_a_stale_lock_taken(tmp_path):
    d = str(tmp_path / "busy")
    args = ["run", "still_water", "--t-end", "5", "--dx", "0.04", "--threads", "1", "--out", d]
    first = cli(*args)
    assert "t =" in first.stderr.readline()  # running, so holding the lock
    second = cli(*args, "--quiet")
    err = second.stderr.read()
    assert second.wait(timeout=120) == 2, err
    assert f"is in use by the run of process {first.pid}" in err
    first.kill()  # SIGKILL: the lock stays behind, naming a dead process
    first.wait(timeout=60)
    assert os.path.exists(os.path.join(d, ".sphtank.lock"))
    third = cli("run", "still_water", "--t-end", "0.05", "--dx", "0.04", "--threads", "1",
                "--out", d, "--quiet")
    assert third.wait(timeout=300) == 0, third.stderr.read()
    assert not os.path.exists(os.path.join(d, ".sphtank.lock"))


def test_sigterm_acts_within_seconds_at_a_tiny_dt(tmp_path):
    # 6e5 steps to the end: libsph is called in slices of about a second, so
    # the signal is handled long before the next gauge time
    d = str(tmp_path / "tiny")
    p = cli("run", "still_water", "--dx", "0.04", "--threads", "1", "--dt", "1e-6",
            "--t-end", "0.6", "--out", d)
    assert "t =" in p.stderr.readline()
    t0 = time.monotonic()
    p.send_signal(signal.SIGTERM)
    assert p.wait(timeout=60) == 143
    assert time.monotonic() - t0 < 10.0
    assert os.path.exists(os.path.join(d, "checkpoint.h5"))


def _stopped_run(tmp_path, script):
    d = str(tmp_path / "cut")
    p = cli("run", script, "--t-end", "5", "--dx", "0.04", "--threads", "1", "--out", d,
            "--quiet", "--max-wall", "0.5")
    assert p.wait(timeout=300) == 3, p.stderr.read()
    return d


def test_resume_refuses_an_edited_case(tmp_path):
    src = os.path.join(os.path.dirname(st.__file__), "cases", "still_water.py")
    script = tmp_path / "my_case.py"
    with open(src) as fh:
        text = fh.read()
    script.write_text(text)
    d = _stopped_run(tmp_path, str(script))
    # one gauge more after the run: its checkpoint no longer fits the scene
    assert "        s.fill()\n" in text
    script.write_text(text.replace("        s.fill()\n", "        s.fill()\n        s.gauge(0.05)\n", 1))
    with open(os.path.join(d, "gauges.csv")) as fh:
        before = fh.read()
    r = cli("run", "--resume", d, "--quiet")
    err = r.stderr.read()
    assert r.wait(timeout=300) == 2, err
    assert "differs from the checkpoint's in gauges" in err and "Traceback" not in err
    with open(os.path.join(d, "gauges.csv")) as fh:
        assert fh.read() == before  # nothing rewritten


def test_resume_refuses_a_damaged_checkpoint(tmp_path):
    from sphtank.sim import Simulation
    d = _stopped_run(tmp_path, "still_water")
    path = os.path.join(d, "checkpoint.h5")
    # bytes inside the particle positions: the file's middle, damaged before,
    # fell where the run's wall-time limit had put it, at times in free space
    p = Simulation.from_checkpoint(path)[0].particles
    x = np.ascontiguousarray(p.x[:p.n_active], dtype=np.float64).tobytes()
    with open(path, "rb") as fh:
        at = fh.read().find(x)
    assert at > 0
    with open(path, "r+b") as fh:
        fh.seek(at + len(x) // 2)
        fh.write(bytes(64))
    r = cli("run", "--resume", d, "--quiet")
    err = r.stderr.read()
    assert r.wait(timeout=300) == 2, err
    assert "Traceback" not in err and "--resume" in err


def test_a_checkpoint_copied_into_another_runs_folder_is_refused(tmp_path):
    import shutil
    mine = _stopped_run(tmp_path, "still_water")
    other = str(tmp_path / "other")
    p = cli("run", "dam_break", "--out", other, "--quiet", "--threads", "1")
    assert p.wait(timeout=300) == 0, p.stderr.read()
    with open(os.path.join(other, "gauges.csv")) as fh:
        before = fh.read()
    shutil.copy(os.path.join(mine, "checkpoint.h5"), os.path.join(other, "checkpoint.h5"))
    os.remove(os.path.join(other, "run.json"))  # as if the dam break had stopped
    r = cli("run", "--resume", other, "--quiet")
    err = r.stderr.read()
    assert r.wait(timeout=300) == 2, err
    assert "columns of another run" in err
    with open(os.path.join(other, "gauges.csv")) as fh:
        assert fh.read() == before


def test_progress_lines_come_at_least_every_few_minutes(monkeypatch, capsys):
    # a long run logged to a file prints every 10% of its simulated time;
    # at 390 s on a slow spacing that is 15 minutes apart, so a line also
    # comes once every_wall seconds have passed since the last one
    from sphtank.runner import _Progress
    p = _Progress(0.0, 100.0, "run", True)
    p.update(0.01, 1)  # the first line
    p.update(0.02, 2)  # neither 10% nor 300 s later
    assert len(capsys.readouterr().err.splitlines()) == 1
    monkeypatch.setattr(_Progress, "every_wall", 0.0)
    p = _Progress(0.0, 100.0, "run", True)
    p.update(0.01, 1)
    p.update(0.02, 2)
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) == 2 and lines[1].startswith("run: t = 0.020 / 100 s"), lines
