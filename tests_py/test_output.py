"""Run outputs: ParaView files read back with vtk, CSV headers, run.json."""
import json
import subprocess
import os
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import sphtank as st
from conftest import small_tank


@pytest.fixture(scope="module")
def short_run(tmp_path_factory):
    out = str(tmp_path_factory.mktemp("run"))
    scene = small_tank()
    scene.gauge(0.3)
    scene.probe(0.3, 0.1)
    result = st.run(scene, out, t_end=0.05, output_every=0.02, gauge_every=0.01,
                    progress=False)
    return out, result


def test_paraview_files_read_back(short_run):
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    out, result = short_run
    root = ET.parse(os.path.join(out, "particles.pvd")).getroot()
    sets = root.find("Collection").findall("DataSet")
    times = [float(d.get("timestep")) for d in sets]
    assert times[0] == 0.0 and times == sorted(times) and len(times) == 4
    assert times[-1] == pytest.approx(result.sim.time)
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(out, sets[-1].get("file")))
    reader.Update()
    poly = reader.GetOutput()
    n = result.sim.particles.n_active
    assert poly.GetNumberOfPoints() == n and poly.GetNumberOfVerts() == n
    pd = poly.GetPointData()
    names = {pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())}
    assert names == {"velocity", "density", "pressure", "kind", "id"}
    assert pd.GetArray("velocity").GetNumberOfComponents() == 3
    z = np.array([poly.GetPoint(i)[2] for i in range(0, n, 37)])
    assert np.all(z == 0.0)  # the flume lies in ParaView's x-y plane
    rho = np.array([pd.GetArray("density").GetValue(i) for i in range(n)])
    # hydrostatic with c0 = 10 sqrt(g h): at most 1% above rho0 at the bed, the
    # boundary layers below it a little more
    assert 999.0 < rho.min() and rho.max() < 1015.0


def test_gauge_csv_has_units(short_run):
    out, result = short_run
    header, data = st.output.read_csv(os.path.join(out, "gauges.csv"))
    assert header == ["t [s]", "eta_x0.30 [m]", "p_x0.30_z0.10 [Pa]", "u_x0.30_z0.10 [m/s]",
                      "w_x0.30_z0.10 [m/s]"]
    assert data.shape[0] == 6 and data[0, 0] == 0.0
    assert np.all(np.abs(data[:, 1]) < 0.005)  # still water
    assert np.all(np.abs(data[:, 2] / (1000 * 9.81 * 0.1) - 1) < 0.1)


def test_run_info(short_run):
    out, result = short_run
    info = result.info
    assert info["particles"]["fluid"] == 300
    assert info["steps"] > 0 and info["ns_per_particle_step"] > 0
    assert info["excluded"] == 0 and 0 <= info["max_mach"] < 0.1
    assert info["mass_kg_per_m"]["initial"] == info["mass_kg_per_m"]["final"]
    assert info["config"]["kernel"] == "wendland"
    assert os.path.exists(os.path.join(out, "checkpoint.h5"))
    json.dumps(st.output._clean(info))  # serialisable
    # a run from the API writes run.json too, with where it came from
    with open(os.path.join(out, "run.json")) as fh:
        written = json.load(fh)
    prov = written["provenance"]
    assert prov["sphtank_version"] == st.__version__
    assert prov["threads"] >= 1 and prov["cpu"] and prov["date"].startswith("20")
    assert isinstance(prov["command"], list)
    # the configuration holds only the values in force: CFL mode uses no dt
    assert written["config"]["dt_mode"] == "cfl" and "dt" not in written["config"]


def test_bytes_per_particle_estimates_cover_the_files(short_run):
    # the free-space check before a run must not underestimate what it writes
    from sphtank.runner import CHECKPOINT_BYTES, VTP_BYTES
    out, result = short_run
    n = result.info["particles"]["total"]
    assert os.path.getsize(os.path.join(out, "checkpoint.h5")) < CHECKPOINT_BYTES * n
    vtp = [f for f in os.listdir(out) if f.endswith(".vtp")]
    assert max(os.path.getsize(os.path.join(out, f)) for f in vtp) < VTP_BYTES * n


def test_unwritable_output_folder_is_refused_before_the_run(tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    with pytest.raises(OSError, match="not writable"):
        st.run(small_tank(), str(blocker / "out"), t_end=0.01, progress=False)
    assert blocker.read_text() == "not a folder"


def test_full_disk_is_refused_before_the_run(tmp_path, monkeypatch):
    from sphtank import runner
    monkeypatch.setattr(runner.shutil, "disk_usage", lambda p: type("U", (), {"free": 1000}))
    out = tmp_path / "out"
    with pytest.raises(OSError, match="MB free"):
        st.run(small_tank(), str(out), t_end=0.01, progress=False)
    assert os.listdir(out) == []  # nothing half-written


def test_a_failed_write_keeps_the_previous_file(tmp_path):
    from sphtank import output
    path = str(tmp_path / "gauges.csv")
    output.write_csv(path, ["t [s]"], [[0.0]])
    before = open(path).read()

    class Exploding(float):
        def __format__(self, spec):
            raise OSError(28, "No space left on device")
    with pytest.raises(OSError):
        output.write_csv(path, ["t [s]"], [[1.0]] * 1000 + [[Exploding(2.0)]])
    assert open(path).read() == before
    assert os.listdir(tmp_path) == ["gauges.csv"]


@pytest.fixture
def tiny_disk(tmp_path):
    """A 512 kB tmpfs (needs root and mount rights; skipped elsewhere)."""
    d = tmp_path / "tiny"
    d.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=512k", "tmpfs", str(d)],
                      capture_output=True).returncode != 0:
        pytest.skip("cannot mount a tmpfs here")
    yield d
    subprocess.run(["umount", str(d)], check=True)


def test_a_disk_that_fills_during_the_run_leaves_no_truncated_file(tiny_disk, monkeypatch):
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from sphtank import runner
    # defeat the check before the run so that the disk really fills up
    monkeypatch.setattr(runner, "_check_output_folder", lambda *a: None)
    scene = small_tank(dx=0.01, length=1.0)
    with pytest.raises(OSError):
        st.run(scene, str(tiny_disk), t_end=1.0, output_every=0.002, progress=False)
    names = os.listdir(tiny_disk)
    assert names and not [f for f in names if f.endswith(".tmp")]
    root = ET.parse(os.path.join(tiny_disk, "particles.pvd")).getroot()
    for ds in root.find("Collection").findall("DataSet"):
        r = vtkXMLPolyDataReader()
        r.SetFileName(os.path.join(tiny_disk, ds.get("file")))
        r.Update()
        assert r.GetOutput().GetNumberOfPoints() > 0


def test_a_full_disk_fails_cleanly_and_keeps_the_last_checkpoint(tmp_path):
    # writes that meet ENOSPC: the temporary file is a link to /dev/full
    if not os.path.exists("/dev/full"):
        pytest.skip("no /dev/full")
    code = f"""
import os, numpy as np, sphtank as st
sim = st.Simulation({{"xmin": -1, "xmax": 2, "zmin": -1, "zmax": 2}})
sim.add_particles(np.linspace(0, 1, 2000), np.full(2000, 0.5), np.zeros(2000, dtype=np.int32))
path = os.path.join({str(tmp_path)!r}, "c.h5")
sim.write_checkpoint(path, "first")
os.symlink("/dev/full", path + ".tmp")
try:
    sim.write_checkpoint(path, "second")
except st.SphIOError as e:
    print("refused:", e)
print(st.Simulation.from_checkpoint(path)[1])
"""
    import subprocess
    import sys
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       timeout=120)
    # no crash at exit (HDF5 used to be left holding the unclosable file)
    assert r.returncode == 0, r.stderr
    assert "refused:" in r.stdout and "disk full" in r.stdout
    assert r.stdout.strip().endswith("first")  # the last good checkpoint is intact
    assert not os.path.lexists(os.path.join(tmp_path, "c.h5.tmp"))


@pytest.mark.parametrize("name", ["gauges.csv", "run.json", "particles.pvd"])
def test_a_full_disk_under_any_output_file_is_one_line(tmp_path, name):
    import subprocess
    import sys
    if not os.path.exists("/dev/full"):
        pytest.skip("no /dev/full")
    d = tmp_path / "run"
    d.mkdir()
    os.symlink("/dev/full", d / f"{name}.tmp")  # its write meets ENOSPC
    r = subprocess.run([sys.executable, "-m", "sphtank", "run", "still_water", "--t-end",
                        "0.3", "--dx", "0.04", "--threads", "1", "--quiet", "--out", str(d)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 2, r.stderr
    assert f"writing {d / name} failed" in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    assert not os.path.lexists(d / f"{name}.tmp")
    # what was written completely stays whole: the checkpoint loads
    if (d / "checkpoint.h5").exists():
        st.Simulation.from_checkpoint(str(d / "checkpoint.h5"))
