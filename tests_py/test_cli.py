"""The command line: listing, bad values, running a case as a script."""
import json
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SPHTANK = os.path.join(os.path.dirname(sys.executable), "sphtank")


def run(*args, **kw):
    return subprocess.run(list(args), capture_output=True, text=True, cwd=kw.get("cwd", ROOT),
                          env=dict(os.environ, OMP_NUM_THREADS="1"))


def test_cases_lists_every_case():
    r = run(SPHTANK, "cases")
    assert r.returncode == 0
    for name in ("still_water", "dam_break", "standing_wave", "absorbing_wavemaker",
                 "sponge_layer", "wave_flume", "seawall"):
        assert name in r.stdout


@pytest.mark.parametrize("args, message", [
    (["run", "dam_break", "--dx", "-1"], "--dx -1 must be a finite number > 0"),
    (["run", "dam_break", "--dx", "abc"], "--dx 'abc' must be a number > 0"),
    (["run", "dam_break", "--threads", "0"], "--threads 0 must be from 1 to 256"),
    (["run", "dam_break", "--t-end", "nan"], "--t-end nan must be a finite number > 0"),
    (["run", "dam_break", "--dt", "0"], "--dt 0 must be a finite number > 0"),
    (["run", "no_such_case"], "unknown case 'no_such_case'"),
    (["run", "still_water", "--dx", "0.2"], "puts 2.2 particles across the depth"),
    (["run", "absorbing_wavemaker", "--variant", "best"], "unknown variant 'best'"),
    (["run", "--resume", "/nonexistent"], "--resume /nonexistent"),
    (["run"], "run needs a CASE or --resume DIR"),
    (["run", "--resume", "/tmp", "--dx", "0.01"], "--dx cannot be changed on --resume"),
    (["run", "--resume", "/tmp", "--paper"], "--paper cannot be changed on --resume"),
    (["run", "--resume", "/tmp", "--out", "x"], "--out cannot be changed on --resume"),
    (["run", "dam_break", "--resume", "/tmp"], "takes no CASE"),
    (["run", "dam_break", "--dt", "1e-9"], "steps to reach"),
    (["run", "dam_break", "--out", ""], "--out '' names no folder"),
    (["run", "dam_break", "--checkpoint-every", "1e-20"], "checkpoint_every 1e-20 s asks for"),
])
def test_bad_values_exit_2_with_one_line(args, message):
    r = run(SPHTANK, *args)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("sphtank: error:"), r.stderr
    assert message in lines[0]
    assert "Traceback" not in r.stderr


def test_case_script_and_cli_agree(tmp_path):
    """The same case through `python3 cases/NAME.py` and `sphtank run NAME`."""
    a = run(sys.executable, "cases/dam_break.py", "--t-end", "0.02", "--out",
            str(tmp_path / "a"), "--quiet")
    b = run(SPHTANK, "run", "dam_break", "--t-end", "0.02", "--out", str(tmp_path / "b"),
            "--quiet")
    assert a.returncode == 0 and b.returncode == 0, a.stderr + b.stderr
    assert "ParaView: " in b.stdout and "plot: " in b.stdout
    for d in ("a", "b"):
        for f in ("run.json", "gauges.csv", "front.csv", "plot.png", "particles.pvd",
                  "checkpoint.h5"):
            assert os.path.exists(tmp_path / d / f), (d, f)
    with open(tmp_path / "a" / "gauges.csv") as fa, open(tmp_path / "b" / "gauges.csv") as fb:
        assert fa.read() == fb.read()  # same input, same output
    r = run(SPHTANK, "run", "--resume", str(tmp_path / "b"), "--t-end", "0.03", "--quiet")
    assert r.returncode == 0, r.stderr
    assert "resumed to t = 0.03" in r.stdout
    # a fixed dt above the stability limit is refused before the earlier run's files
    # are touched
    before = {f: (tmp_path / "b" / f).read_bytes() for f in os.listdir(tmp_path / "b")}
    r = run(SPHTANK, "run", "dam_break", "--dt", "0.01", "--out", str(tmp_path / "b"))
    assert r.returncode == 2 and "dt 0.01 exceeds the stability limit" in r.stderr, r.stderr
    assert len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert {f: (tmp_path / "b" / f).read_bytes() for f in os.listdir(tmp_path / "b")} == before


def test_a_case_script_outside_cases_resumes(tmp_path):
    script = tmp_path / "my_break.py"
    script.write_text("from sphtank.cases.dam_break import DamBreak\n\n\n"
                      "class MyBreak(DamBreak):\n    name = 'my_break'\n\n\n"
                      "CASE = MyBreak()\n")
    out = str(tmp_path / "out")
    r = run(SPHTANK, "run", str(script), "--t-end", "0.02", "--out", out, "--quiet")
    assert r.returncode == 0, r.stderr
    r = run(SPHTANK, "run", "--resume", out, "--t-end", "0.03", "--quiet")
    assert r.returncode == 0 and "my_break: resumed to t = 0.03" in r.stdout, r.stderr
    script.unlink()
    r = run(SPHTANK, "run", "--resume", out, "--t-end", "0.04", "--quiet")
    assert r.returncode == 2 and f"case script {script} does not exist" in r.stderr, r.stderr


def test_a_run_shorter_than_its_analysis_window_keeps_its_files(tmp_path):
    out = tmp_path / "short"
    r = run(SPHTANK, "run", "wave_flume", "--t-end", "0.3", "--dx", "0.05", "--quiet",
            "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "metrics not computed" in r.stderr and "Traceback" not in r.stderr
    with open(out / "run.json") as fh:
        summary = json.load(fh)
    assert summary["metrics"] is None and summary["metrics_error"]
    assert (out / "gauges.csv").stat().st_size > 0


def test_preview_draws_the_layout_without_running(tmp_path):
    out = tmp_path / "prev"
    r = run(SPHTANK, "preview", "seawall", "--out", str(out))
    assert r.returncode == 0, r.stderr
    for name in ("preview.png", "preview.pvd", "particles_0000.vtp"):
        assert (out / name).stat().st_size > 0, name
    assert not (out / "gauges.csv").exists() and not (out / "checkpoint.h5").exists()
    r = run(SPHTANK, "preview", "absorbing_wavemaker", "--variant", "best")
    assert r.returncode == 2 and "unknown variant 'best'" in r.stderr


def test_version_flag():
    r = run(SPHTANK, "--version")
    assert r.returncode == 0 and r.stdout.startswith("sphtank ")


def test_a_broken_case_script_or_a_folder_is_one_line(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("raise RuntimeError('oops')\n")
    for arg, message in ((str(bad), "failed to load: RuntimeError: oops"),
                         (str(tmp_path) + os.sep, "is not a file")):
        r = run(SPHTANK, "run", arg)
        assert r.returncode == 2 and message in r.stderr, r.stderr
        assert "Traceback" not in r.stderr
