"""Files a run writes: ParaView (.vtp per output time tied by a .pvd), gauge
CSV, run.json. Every file is written under a temporary name and renamed, so
an interrupted run never leaves a half-written file."""
import json
import math
import os

import numpy as np


def _replace(path, write):
    """write(tmp) then rename over path; a failed write (disk full, error
    mid-file) removes its partial tmp and leaves path as it was."""
    tmp = f"{path}.tmp"
    try:
        write(tmp)
        os.replace(tmp, path)
    except BaseException as e:
        if os.path.lexists(tmp):
            os.remove(tmp)
        if isinstance(e, OSError) and not isinstance(e, FileNotFoundError):
            raise OSError(e.errno, f"writing {path} failed: {e.strerror or e} (the file "
                                   "there before, if any, is kept)") from None
        raise


class ParaViewWriter:
    """particles_NNNN.vtp (points in ParaView's x-y plane: (x, z, 0); point data
    velocity, density, pressure, kind, id) and particles.pvd with the times."""

    def __init__(self, out_dir, entries=None):
        self.out_dir = out_dir
        self.entries = list(entries or [])  # (time, file name)

    def write(self, particles, time):
        from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
        from vtkmodules.vtkCommonCore import vtkPoints
        from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
        from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

        n = particles.n_active
        pts = np.zeros((n, 3))
        pts[:, 0] = particles.x[:n]
        pts[:, 1] = particles.z[:n]
        vel = np.zeros((n, 3))
        vel[:, 0] = particles.u[:n]
        vel[:, 1] = particles.w[:n]
        poly = vtkPolyData()
        vp = vtkPoints()
        vp.SetData(numpy_to_vtk(pts, deep=True))
        poly.SetPoints(vp)
        cells = vtkCellArray()
        cells.SetData(numpy_to_vtkIdTypeArray(np.arange(n + 1, dtype=np.int64), deep=True),
                      numpy_to_vtkIdTypeArray(np.arange(n, dtype=np.int64), deep=True))
        poly.SetVerts(cells)
        for name, values in (("velocity", vel), ("density", particles.rho[:n]),
                             ("pressure", particles.p[:n]), ("kind", particles.kind[:n]),
                             ("id", particles.id[:n])):
            arr = numpy_to_vtk(np.ascontiguousarray(values), deep=True)
            arr.SetName(name)
            poly.GetPointData().AddArray(arr)
        poly.GetPointData().SetActiveVectors("velocity")
        name = f"particles_{len(self.entries):04d}.vtp"
        path = os.path.join(self.out_dir, name)

        def write(tmp):
            w = vtkXMLPolyDataWriter()
            w.SetFileName(tmp)
            w.SetInputData(poly)
            w.SetDataModeToAppended()
            w.SetCompressorTypeToZLib()
            if not w.Write():
                raise OSError(f"vtk could not write {tmp}")

        _replace(path, write)
        self.entries.append((float(time), name))
        self._write_pvd()
        return path

    @property
    def pvd_path(self):
        return os.path.join(self.out_dir, "particles.pvd")

    def _write_pvd(self):
        lines = ['<?xml version="1.0"?>',
                 '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">',
                 "  <Collection>"]
        lines += [f'    <DataSet timestep="{t!r}" group="" part="0" file="{f}"/>'
                  for t, f in self.entries]
        lines += ["  </Collection>", "</VTKFile>", ""]

        def write(tmp):
            with open(tmp, "w") as fh:
                fh.write("\n".join(lines))

        _replace(self.pvd_path, write)


def write_csv(path, header, rows):
    """CSV with the units in the header; values with 10 significant digits."""
    def write(tmp):
        with open(tmp, "w") as fh:
            fh.write(",".join(header) + "\n")
            for row in rows:
                fh.write(",".join("nan" if not math.isfinite(v) else f"{v:.10g}"
                                  for v in row) + "\n")
    _replace(path, write)


def read_csv(path):
    """(header, array) of a CSV written by write_csv."""
    with open(path) as fh:
        header = fh.readline().rstrip("\n").split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return header, data


def _clean(obj):
    """JSON-safe copy: numpy scalars to Python, non-finite floats to None."""
    if isinstance(obj, dict):
        return {str(k): _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _clean(obj.tolist())
    if isinstance(obj, np.generic):
        return _clean(obj.item())
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def remove_file(path):
    """Removes path if it exists."""
    try:
        os.remove(path)
    except FileNotFoundError:
        pass


def write_json(path, data):
    def write(tmp):
        with open(tmp, "w") as fh:
            json.dump(_clean(data), fh, indent=2, sort_keys=False)
            fh.write("\n")
    _replace(path, write)


class FolderLock:
    """An output folder's lock: the file .sphtank.lock names the process that
    holds it (host, pid, start). A second run into the folder is refused with
    that name; a lock left by a process that no longer exists on this host
    (a killed run) is taken over."""

    NAME = ".sphtank.lock"

    def __init__(self, folder):
        self.path = os.path.join(folder, self.NAME)
        self.held = False

    def _holder(self):
        try:
            with open(self.path) as fh:
                host, pid, since = fh.read().split("\t", 2)
            return host, int(pid), since.strip()
        except (OSError, ValueError):
            return None

    def __enter__(self):
        import socket
        import time
        me = f"{socket.gethostname()}\t{os.getpid()}\t{time.strftime('%Y-%m-%d %H:%M:%S')}\n"
        for _ in range(2):
            try:
                fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
            except FileExistsError:
                holder = self._holder()
                if holder and holder[1] != os.getpid() and not self._stale(holder):
                    raise OSError(16, f"output folder {os.path.dirname(self.path)} is in use "
                                      f"by the run of process {holder[1]} on {holder[0]} "
                                      f"(since {holder[2]}); use another --out") from None
                remove_file(self.path)  # stale: its process is gone
                continue
            with os.fdopen(fd, "w") as fh:
                fh.write(me)
            self.held = True
            return self
        raise OSError(16, f"could not lock {os.path.dirname(self.path)}")

    @staticmethod
    def _stale(holder):
        import socket
        host, pid, _ = holder
        if host != socket.gethostname():
            return False  # another machine's: cannot tell, so respect it
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return True
        except PermissionError:
            return False
        return False

    def __exit__(self, *exc):
        if self.held:
            remove_file(self.path)
            self.held = False
        return False
