"""The run loop: libsph takes many steps per call and hands control back only
where something must happen (gauge samples, outputs, checkpoints, or every
step for an absorbing paddle's feedback)."""
from __future__ import annotations

import json
import math
import os
import shutil
import signal
import sys
import threading
import time as wallclock
import warnings
from typing import TYPE_CHECKING, Callable

import numpy as np
from numpy.typing import ArrayLike

from . import output
from ._lib import SphError, SphNoFluidError
from .sim import Simulation, set_threads
from .validate import positive
from .wavemaker import AbsorbingController, DrivenController
from .structures import Overtopping

if TYPE_CHECKING:
    from .scene import Built

CHECKPOINT = "checkpoint.h5"
#: The run's summary, written by the case once the run has finished.
SUMMARY = "run.json"
#: Above this Mach number the density errors of the weakly compressible model
#: (~Ma^2) exceed 1%.
MACH_LIMIT = 0.1


class MachWarning(UserWarning):
    """The flow reached a Mach number where compressibility matters."""


class RunInterrupted(Exception):
    """The run stopped early (SIGINT, SIGTERM or the wall-time limit) after
    writing its checkpoint; continue it with `sphtank run --resume out_dir`.

    Parameters
    ----------
    out_dir : str
        The run's folder, which holds the checkpoint.
    time : float
        The simulated time reached [s].
    reason : str
        What stopped it.
    """

    def __init__(self, out_dir: str, time: float, reason: str):
        self.out_dir, self.time, self.reason = out_dir, time, reason
        super().__init__(f"interrupted by {reason} at t = {time:.4f} s; checkpoint written "
                         f"to {os.path.join(out_dir, CHECKPOINT)}; continue with "
                         f"`sphtank run --resume {out_dir}`")


class RunResult:
    """What a finished run gives: its gauge table and its summary.

    Parameters
    ----------
    out_dir : str
        The run's folder.
    header : list of str
        gauges.csv's column names, with units.
    table : array_like
        The gauge samples, one row per sample time.
    info : dict
        The run's summary (what run.json holds).
    sim : Simulation
        The simulation at the end of the run.
    """

    def __init__(self, out_dir: str, header: list, table: ArrayLike, info: dict,
                 sim: "Simulation"):
        self.out_dir = out_dir
        self.header = header
        self.table = np.asarray(table, dtype=float).reshape(-1, len(header))
        self.info = info
        self.sim = sim

    def column(self, name: str) -> np.ndarray:
        """One gauge column.

        Parameters
        ----------
        name : str
            The column's header, with or without its unit (``"eta_x2.00"``).

        Returns
        -------
        numpy.ndarray
            The samples.

        Raises
        ------
        KeyError
            If there is no such column; the message lists the columns.
        """
        for i, h in enumerate(self.header):
            if h == name or h.split(" [")[0] == name:
                return self.table[:, i]
        raise KeyError(f"no column {name!r}; columns are {', '.join(self.header)}")

    @property
    def t(self) -> np.ndarray:
        """The sample times [s]."""
        return self.table[:, 0]


class _Progress:
    """tqdm on a terminal; otherwise a line every 10% of simulated time, and
    at least every `every_wall` seconds, so that a long run's log shows it alive."""

    every_wall = 300.0

    def __init__(self, t0, t_end, label, enabled):
        self.t_end, self.label, self.enabled = t_end, label, enabled
        self.bar = None
        self.t0 = t0
        self.next_line = t0
        self.start = wallclock.perf_counter()
        self.next_wall = self.every_wall
        if enabled and sys.stderr.isatty():
            from tqdm import tqdm
            self.bar = tqdm(total=round(t_end, 6), initial=round(t0, 6), unit="s",
                            desc=label, leave=False, dynamic_ncols=True,
                            bar_format="{desc}: {percentage:3.0f}%|{bar}| t={n:.2f}/"
                                       "{total:.2f} s [{elapsed}<{remaining}{postfix}]")

    def update(self, t, steps):
        if not self.enabled:
            return
        wall = wallclock.perf_counter() - self.start
        rate = steps / max(wall, 1e-9)
        if self.bar is not None:
            self.bar.n = round(min(t, self.t_end), 6)
            self.bar.set_postfix_str(f"{rate:.0f} steps/s", refresh=True)
        elif t >= self.next_line or wall >= self.next_wall:
            left = wall * (self.t_end - t) / (t - self.t0) if t > self.t0 else math.nan
            print(f"{self.label}: t = {t:.3f} / {self.t_end:g} s, {rate:.0f} steps/s, "
                  f"{_duration(wall)} so far, about {_duration(left)} to go",
                  file=sys.stderr, flush=True)
            if t >= self.next_line:
                self.next_line += 0.1 * self.t_end
            self.next_wall = wall + self.every_wall

    def close(self):
        if self.bar is not None:
            self.bar.close()


def _cpu_name():
    """The processor's name, so that a run resumed on another machine says
    where each of its parts ran."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    import platform
    return platform.processor() or platform.machine() or "unknown"


def _git_commit():
    """The commit of the sphtank sources: the library's, recorded when it was
    built from a git checkout, else the checkout the package runs from."""
    from ._lib import ffi, lib
    commit = ffi.string(lib.sph_build_commit()).decode()
    if commit:
        return commit
    import subprocess
    try:
        r = subprocess.run(["git", "-C", os.path.dirname(os.path.abspath(__file__)),
                            "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5)
    except (OSError, subprocess.SubprocessError):
        return None
    return r.stdout.strip() if r.returncode == 0 else None


def provenance(threads):
    """What made a run: sphtank's version and commit, the date, the command
    line, the processor and the thread count."""
    import datetime
    from ._lib import version
    return {"sphtank_version": version(), "git_commit": _git_commit(),
            "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
            "command": [os.path.basename(sys.argv[0])] + sys.argv[1:] if sys.argv else [],
            "cpu": _cpu_name(), "threads": threads}


def _in_force(config):
    """The configuration without the values its modes do not use."""
    c = dict(config)
    unused = []
    if c.get("dt_mode") == "cfl":
        unused.append("dt")
    else:
        unused.append("cfl")
    if c.get("viscosity") == "laminar":
        unused.append("alpha")
    if not c.get("sps"):
        unused += ["cs", "ci"]
    if not c.get("xsph"):
        unused.append("xsph_eps")
    if c.get("boundary") != "dynamic":
        unused.append("boundary_rho_floor")
    for k in unused:
        c.pop(k, None)
    return c


def _duration(seconds):
    if not math.isfinite(seconds):
        return "?"
    seconds = max(seconds, 0.0)
    if seconds < 120:
        return f"{seconds:.0f} s"
    return f"{seconds / 60:.0f} min" if seconds < 7200 else f"{seconds / 3600:.1f} h"


class Runner:
    """Runs a built scene into a folder.

    Parameters
    ----------
    built : Built
        What :meth:`Scene.build` returns.
    out_dir : str
        The output folder (gauges.csv, run.json, ParaView files, checkpoint).
    t_end : float
        Simulated time to reach [s].
    output_every : float, optional
        ParaView output interval [s]; start and end only by default.
    gauge_every : float
        Gauge sampling interval [s].
    checkpoint_every : float, optional
        Checkpoint interval in simulated time [s]; a checkpoint is always
        written at the end.
    progress : bool
        Print progress (a bar on a terminal; otherwise a line every 10% of
        the run and at least every 5 minutes).
    label : str
        The progress line's name.
    meta : dict, optional
        Kept in the checkpoint and in run.json.
    threads : int, optional
        OpenMP threads; all cores by default.
    max_wall : float, optional
        Wall-clock limit [s] after which the run checkpoints and raises
        :class:`RunInterrupted`, as it does on SIGINT and SIGTERM.
    on_start : callable, optional
        Called once a new run has removed the summary of the run it replaces,
        so that files describing that run can follow.
    """

    def __init__(self, built: "Built", out_dir: str, t_end: float,
                 output_every: float | None = None, gauge_every: float = 0.02,
                 checkpoint_every: float | None = None, progress: bool = True,
                 label: str = "run", meta: dict | None = None, threads: int | None = None,
                 max_wall: float | None = None, on_start: Callable[[], None] | None = None):
        t_end = positive("t_end", t_end)
        for name, v in (("output_every", output_every), ("gauge_every", gauge_every),
                        ("checkpoint_every", checkpoint_every), ("max_wall", max_wall)):
            if v is not None:
                positive(name, v)
        self.max_wall = max_wall
        _check_counts(built, float(t_end), output_every, gauge_every, checkpoint_every)
        self.built, self.out_dir, self.t_end = built, out_dir, float(t_end)
        self.output_every, self.gauge_every = output_every, gauge_every
        self.checkpoint_every = checkpoint_every
        self.progress, self.label, self.meta = progress, label, meta or {}
        self.threads = set_threads(threads)
        _check_output_folder(out_dir, len(built.x), t_end, output_every)
        self.on_start = on_start
        self.sim = None
        self._stop = None

    # --- setting up -----------------------------------------------------------
    def _create(self):
        b = self.built
        sim = Simulation(b.config)
        sim.reserve(len(b.x))
        for xc, zc in b.bodies:
            sim.add_body(xc, zc)
        sim.add_particles(b.x, b.z, b.kind, body=b.body, u=b.u, w=b.w)
        sim.set_hydrostatic(b.level, set_mass=True)
        for p in b.paddles:
            law = p.motion()
            if law:
                sim.set_body_motion(p.body, law[0], law[1], law[2], 0.0, p.ramp)
        for zn in b.zones:
            sim.add_damping_zone(zn["x_start"], zn["x_end"], zn["alpha"], zn["tau"])
        _add_solids(sim, b)
        sim.sort()  # so that samplers see the active particles at t = 0
        for m in b.measures:
            m.attach(sim, b, None)
        return sim

    def _check_folder_is_the_runs(self):
        """A checkpoint copied into another run's folder would overwrite that
        run's records: the folder's gauges.csv must have this run's columns."""
        path = os.path.join(self.out_dir, "gauges.csv")
        try:
            with open(path) as fh:
                header = fh.readline().rstrip("\n").split(",")
        except OSError:
            return
        if header != self._header():
            raise ValueError(f"{path} has the columns of another run "
                             f"({', '.join(header[:4])}, ...): the checkpoint is not this "
                             "folder's; resume it in its own folder")

    def _header(self):
        b = self.built
        h = ["t [s]"] + [f"{g['name']} [m]" for g in b.gauges]
        for pr in b.probes:
            h += [f"p_{pr['tag']} [Pa]", f"u_{pr['tag']} [m/s]", f"w_{pr['tag']} [m/s]"]
        for p in b.paddles:
            name = "paddle" if len(b.paddles) == 1 else f"paddle{p.body}"
            h.append(f"{name}_x [m]")
        h += [column for column, _ in b.samplers]
        h += [column for m in b.measures for column in m.columns]
        return h

    def _paddle_displacement(self, p):
        st = self.sim.body_state(p.body)
        if p.kind == "piston":
            return st["dx"]
        return -math.tan(st["angle"]) * (p.depth - (p.hinge_z - p.bed))

    def _sample(self):
        sim, b = self.sim, self.built
        row = [sim.time]
        for g in b.gauges:
            try:
                row.append(sim.surface(g["x"]) - b.level)
            except SphNoFluidError:
                row.append(float("nan"))
        for pr in b.probes:
            try:
                row.extend(sim.probe(pr["x"], pr["z"]))
            except SphNoFluidError:
                row.extend([float("nan")] * 3)
        row += [self._paddle_displacement(p) for p in b.paddles]
        row += [float(fn(sim)) for _, fn in b.samplers]
        for m in b.measures:
            row += m.sample(sim)
        self.rows.append(row)

    # --- checkpoints ------------------------------------------------------------
    def _state(self):
        return {"next_gauge": self.next_gauge, "next_output": self.next_output,
                "next_checkpoint": self.next_checkpoint, "rows": self.rows,
                "pvd": self.pv.entries, "controllers": [c.state() for c in self.ctl],
                "checkpoint_every": self.checkpoint_every,
                "since_feedback": self.since_feedback, "wall_s": self.wall_before,
                "output_s": self.output_s, "mass0": self.mass0,
                "measures": [m.state(self.sim) for m in self.built.measures],
                "segments": self._segments()}

    def _segments(self):
        """The earlier parts of the run and this one up to now: where each ran,
        how far and how fast."""
        sim, seg = self.sim, self._segment
        steps = sim.steps - seg["steps0"]
        wall = wallclock.perf_counter() - seg["start"]
        return self._segments_before + [{
            "cpu": seg["cpu"], "threads": self.threads, "t_from_s": seg["t0"],
            "t_to_s": sim.time, "steps": steps, "wall_s": wall,
            "ns_per_particle_step_wall": 1e9 * wall / max(steps * sim.stats()["n"], 1)}]

    def checkpoint(self) -> None:
        """Writes the checkpoint now (libsph's state and the runner's)."""
        meta = dict(self.meta, runner=self._state(), t_end=self.t_end,
                    scene=_fingerprint(self.built))
        self.sim.write_checkpoint(os.path.join(self.out_dir, CHECKPOINT), json.dumps(meta))

    @staticmethod
    def read_meta(out_dir: str) -> tuple["Simulation", dict]:
        """Reads a run's checkpoint.

        Parameters
        ----------
        out_dir : str
            The run's folder.

        Returns
        -------
        sim : Simulation
            The simulation as checkpointed.
        meta : dict
            The runner's saved state, for :meth:`run`'s resume.
        """
        sim, meta = Simulation.from_checkpoint(os.path.join(out_dir, CHECKPOINT))
        return sim, json.loads(meta)

    # --- the loop -----------------------------------------------------------------
    def prepare(self, resume: tuple["Simulation", dict] | None = None) -> dict | None:
        """Creates (or adopts the resumed) simulation and the paddle controllers.

        Parameters
        ----------
        resume : (Simulation, dict), optional
            What :meth:`read_meta` returns; a new run by default.

        Returns
        -------
        dict or None
            The saved runner state; None for a new run.
        """
        b = self.built
        if resume is None:
            self.sim = self._create()
            st = None
            self.mass0 = math.fsum(self.sim.particles.mass)
        else:
            self.sim, meta = resume
            _check_same_scene(meta, self.built, self.sim)
            self._check_folder_is_the_runs()
            _add_solids(self.sim, b)  # a checkpoint holds particles, not geometry
            st = meta["runner"]
            for m, ms in zip(b.measures, st.get("measures", [])):
                m.attach(self.sim, b, ms)
            self.mass0 = st["mass0"]
        # paddles moved step by step from here: absorbing ones (Eq. 26) and
        # those following a signal (irregular, solitary, a paddle file)
        driven = [p for p in b.paddles if p.absorbing or p.signal is not None]
        self.ctl = [(AbsorbingController if p.absorbing else DrivenController)(
            p, st["controllers"][i] if st else None) for i, p in enumerate(driven)]
        self.since_feedback = st["since_feedback"] if st else 0
        self._fb = None  # (dt, displacements, face heights) for the next feedback step
        self._slice = max(1, int(SLICE_PARTICLE_STEPS / max(len(b.x), 1)))
        self._fb_bodies = [c.p.body for c in self.ctl]
        # the section whose volume each paddle pumps back, and the depth it
        # spreads that volume over
        by_name = {m.name: m for m in b.measures if isinstance(m, Overtopping)}
        self._fb_pump = [(by_name[c.p.pump_back], c.p.depth) if c.p.pump_back else None
                         for c in self.ctl]
        self._fb_probes = [c.p.x + 2.0 * _smoothing(b) for c in self.ctl]
        return st

    def run(self, resume: tuple["Simulation", dict] | None = None) -> RunResult:
        """Runs, or continues, to t_end.

        The output folder is locked meanwhile: a second run into it is refused.

        Parameters
        ----------
        resume : (Simulation, dict), optional
            What :meth:`read_meta` returns, to continue a checkpointed run.

        Returns
        -------
        RunResult
            The gauges and summary.
        """
        with output.FolderLock(self.out_dir):
            return self._run(resume)

    def _run(self, resume):
        st = self.prepare(resume)
        if resume is None:
            self.sim.check_dt()  # a bad dt must fail before any file is written
            # an earlier run's summary would describe the files replaced now
            output.remove_file(os.path.join(self.out_dir, SUMMARY))
            if self.on_start:
                self.on_start()
        self.pv = output.ParaViewWriter(self.out_dir, st["pvd"] if st else None)
        self.rows = st["rows"] if st else []
        self.next_gauge = st["next_gauge"] if st else 0.0
        self.next_output = st["next_output"] if st else 0.0
        self._checkpoint_schedule(st)
        self.wall_before = st["wall_s"] if st else 0.0
        self.output_s = st["output_s"] if st else 0.0
        sim = self.sim
        steps0 = sim.steps
        stats0 = sim.stats()
        start = wallclock.perf_counter()
        self._segments_before = _earlier_segments(st, sim)
        self._segment = {"cpu": _cpu_name(), "t0": sim.time, "steps0": steps0, "start": start}
        bar = _Progress(sim.time, self.t_end, self.label, self.progress)
        gauge_dt = self.gauge_every or math.inf
        out_dt = self.output_every or math.inf
        try:
            with _StopOnSignal(self):
                while True:
                    self._events(gauge_dt, out_dt)
                    if sim.time >= self.t_end - 1e-9 or self._should_stop():
                        break
                    t_next = min(self.next_gauge, self.next_output, self.next_checkpoint,
                                 self.t_end)
                    if self.ctl:
                        self._feedback_until(t_next)
                    else:
                        # in bounded slices (about a second each), so that a
                        # signal or the wall limit acts soon at any dt
                        sim.run(t_next, max_steps=self._slice)
                    bar.update(sim.time, sim.steps - steps0)
        except SphError:
            # the gauge records up to the failure are kept; the last periodic
            # checkpoint (if any) stays the state to restart from
            self._write_gauges()
            raise
        finally:
            bar.close()
        if self._stop:
            # no extra ParaView output: the resumed run must write what the
            # uninterrupted one would have
            self.wall_before += wallclock.perf_counter() - start
            self.checkpoint()
            self._write_gauges()
            raise RunInterrupted(self.out_dir, sim.time, self._stop)
        if self.output_every is None or self.pv.entries[-1][0] < sim.time:
            self._output()
        self.wall_before += wallclock.perf_counter() - start
        self.checkpoint()
        return self._finish(stats0, steps0, start)

    def _checkpoint_schedule(self, st):
        """A resumed run keeps its checkpoint interval unless given a new one."""
        saved = st.get("checkpoint_every") if st else None
        if self.checkpoint_every is None:
            self.checkpoint_every = saved
        if st and self.checkpoint_every == saved:
            self.next_checkpoint = st["next_checkpoint"]
        else:
            self.next_checkpoint = self.sim.time + (self.checkpoint_every or math.inf)

    def _should_stop(self):
        if self._stop is None and self.max_wall is not None and \
                wallclock.perf_counter() - self._segment["start"] > self.max_wall:
            self._stop = f"the wall-time limit of {self.max_wall:.1f} s"
        return self._stop is not None

    def _events(self, gauge_dt, out_dt):
        sim, eps = self.sim, 1e-9
        if sim.time >= self.next_gauge - eps:
            self._sample()
            self.next_gauge = _next_after(self.next_gauge, gauge_dt, sim.time)
        if sim.time >= self.next_output - eps:
            self._output()
            self.next_output = _next_after(self.next_output, out_dt, sim.time)
        if sim.time >= self.next_checkpoint - eps:
            self.checkpoint()
            self.next_checkpoint = _next_after(self.next_checkpoint, self.checkpoint_every,
                                               sim.time)

    def _write_gauges(self):
        output.write_csv(os.path.join(self.out_dir, "gauges.csv"), self._header(), self.rows)

    def _output(self):
        t0 = wallclock.perf_counter()
        self.pv.write(self.sim.particles, self.sim.time)
        self.output_s += wallclock.perf_counter() - t0

    def _feedback_until(self, t_next):
        while self.sim.time < t_next - 1e-9 and not self._should_stop():
            self.feedback_step()

    def feedback_step(self) -> None:
        """One step with the absorbing paddles' velocities from Eq. 26: one call
        into libsph sets them, steps and reads the face elevations that the
        next step's command needs."""
        sim, b = self.sim, self.built
        if self._fb is None:  # a new or resumed run: read the state once
            dt = sim.stats()["last_dt"] or b.config.get("dt", 0.0)
            dxs, etas = [], []
            for c in self.ctl:
                st = sim.body_state(c.p.body)
                try:
                    z = sim.surface(c.p.x + st["dx"] + 2.0 * _smoothing(b))
                except SphNoFluidError:
                    z = math.nan
                dxs.append(st["dx"])
                etas.append(z)
            self._fb = (dt, dxs, etas)
        dt, dxs, zs = self._fb
        vx = []
        for c, dx, z, pump in zip(self.ctl, dxs, zs, self._fb_pump):
            if self.since_feedback % c.p.every == 0:
                eta = 0.0 if math.isnan(z) else z - b.level
                neutral = sim.section_volume(pump[0].handle) / pump[1] if pump else 0.0
                vx.append(c.command(sim.time, dx, eta, dt * c.p.every, neutral))
            else:
                vx.append(math.nan)
        self._fb = sim.step_paddles(self._fb_bodies, vx, self._fb_probes)
        self.since_feedback += 1

    def _finish(self, stats0, steps0, start):
        sim, b = self.sim, self.built
        s = sim.stats()
        header = self._header()
        self._write_gauges()
        wall = self.wall_before
        steps = s["steps"]
        c_time = sum(s[k] for k in ("t_neighbors", "t_forces", "t_integrate", "t_filter",
                                    "t_damping"))
        loop_wall = wallclock.perf_counter() - start
        segments = self._segments()
        c_loop = c_time - sum(stats0[k] for k in ("t_neighbors", "t_forces", "t_integrate",
                                                  "t_filter", "t_damping"))
        if s["max_mach"] > MACH_LIMIT:
            warnings.warn(f"{self.label}: the flow reached Mach {s['max_mach']:.3f} (limit "
                          f"{MACH_LIMIT}) at t = {s['max_mach_t']:.3f} s, x = "
                          f"{s['max_mach_x']:.3f} m, z = {s['max_mach_z']:.3f} m: density "
                          "errors ~Ma^2 exceed 1%; raise coefsound", MachWarning, stacklevel=3)
        info = {
            "provenance": provenance(self.threads),
            "config": _in_force(sim.config), "scene": b.scene,
            "particles": dict(b.counts, total=int(s["n"])),
            "steps": steps, "time_s": sim.time, "wall_s": wall, "threads": self.threads,
            "ns_per_particle_step": 1e9 * c_loop / max((steps - steps0) * s["n"], 1),
            "ns_per_particle_step_wall": segments[-1]["ns_per_particle_step_wall"],
            "max_mach": s["max_mach"], "max_density_error": s["max_density_error"],
            "max_mach_at": _peak_place(s, "max_mach"),
            "max_density_error_at": _peak_place(s, "max_density_error"),
            "speed_of_sound": dict(b.sound, c0_m_per_s=b.sound["coefsound"] * math.sqrt(
                b.config["g"] * b.config["depth"])),
            "excluded": int(s["n_excluded"]),
            "mass_kg_per_m": {"initial": self.mass0, "final": math.fsum(sim.particles.mass)},
            "excluded_domain": int(s["excluded_domain"]),
            "excluded_nonfinite": int(s["excluded_nonfinite"]),
            "wall_returns": int(s["wall_returns"]),
            "exclusion_report": sim.exclusion_report(),
            "mean_neighbors": s["mean_neighbors"],
            "time_share": {k[2:]: s[k] / max(wall, 1e-12) for k in
                           ("t_neighbors", "t_forces", "t_integrate", "t_filter", "t_damping")},
            "segments": segments,
            "output_s": self.output_s,
            "python_s": max(loop_wall - c_loop - self.output_s, 0.0),
            "files": {"pvd": os.path.basename(self.pv.pvd_path), "gauges": "gauges.csv",
                      "checkpoint": CHECKPOINT},
        }
        # a case adds its metrics to it; a run from the API has it as well
        output.write_json(os.path.join(self.out_dir, SUMMARY), info)
        return RunResult(self.out_dir, header, self.rows, info, sim)


def _peak_place(stats, name):
    """When and where a run's peak was reached, None before the first step
    (JSON has no NaN)."""
    t, x, z = (stats[f"{name}_{k}"] for k in "txz")
    return None if math.isnan(t) else {"t_s": t, "x_m": x, "z_m": z}


def _add_solids(sim, built):
    """The outlines the fluid may not enter: the fixed ones, then the paddles'."""
    for poly in built.outlines:
        sim.add_solid(poly)
    for body, poly in built.body_outlines:
        sim.add_solid(poly, body=body)


def _earlier_segments(st, sim):
    """Segments saved in the checkpoint; a checkpoint written before they were
    recorded stands for one segment whose machine is not known."""
    if st is None:
        return []
    if "segments" in st:
        return st["segments"]
    return [{"cpu": None, "threads": None, "t_from_s": 0.0, "t_to_s": sim.time,
             "steps": sim.steps, "wall_s": st["wall_s"], "ns_per_particle_step_wall": None}]


class _StopOnSignal:
    """SIGINT and SIGTERM ask the run loop to stop at the next safe point
    (between library calls) instead of killing it mid-step."""

    SIGNALS = (signal.SIGINT, signal.SIGTERM)

    def __init__(self, runner):
        self.runner, self.saved = runner, {}

    def _handler(self, signum, frame):
        self.runner._stop = signal.Signals(signum).name

    def __enter__(self):
        if threading.current_thread() is threading.main_thread():
            self.saved = {s: signal.signal(s, self._handler) for s in self.SIGNALS}
        return self

    def __exit__(self, *exc):
        for s, h in self.saved.items():
            signal.signal(s, h)
        return False


#: Particle-steps per call into libsph between checks for a stop: about a
#: second at 500 ns per particle-step.
SLICE_PARTICLE_STEPS = 2_000_000

#: Most steps and most gauge samples, ParaView files or checkpoints a run may
#: ask for: 1e8 steps of 20k particles take about a week on two cores.
MAX_STEPS = 1e8
MAX_EVENTS = 1e6


def _fingerprint(built):
    """What a checkpoint records of its scene, so that a resume can tell that
    the scene rebuilt from the case is the one that was run."""
    return {"description": output._clean(built.scene), "config": output._clean(built.config),
            "particles": len(built.x)}


def _check_same_scene(meta, built, sim):
    """Refuses to resume a checkpoint into a scene other than its own (an
    edited case script, a checkpoint copied from another run), naming what
    differs."""
    saved = meta.get("scene")
    now = _fingerprint(built)
    if sim.stats()["n"] != now["particles"]:
        raise ValueError(f"the checkpoint holds {sim.stats()['n']} particles but the scene "
                         f"rebuilt from its case has {now['particles']}: it belongs to "
                         "another run or the case changed since")
    if saved is None:
        return  # written before checkpoints recorded their scene
    differ = sorted(k for k in set(saved["description"]) | set(now["description"])
                    if saved["description"].get(k) != now["description"].get(k))
    differ += sorted(f"physics {k}" for k in set(saved["config"]) | set(now["config"])
                     if saved["config"].get(k) != now["config"].get(k))
    if differ:
        raise ValueError(f"the scene rebuilt from the case differs from the checkpoint's in "
                         f"{', '.join(differ)}: the case changed since the run (or the "
                         "checkpoint is another run's); start a new run")


def _check_counts(built, t_end, output_every, gauge_every, checkpoint_every):
    """Refuses a fixed dt or an interval so small that the run cannot finish,
    with the estimate, before anything is written."""
    dt = built.config.get("dt") if built.config.get("dt_mode") == "fixed" else None
    if dt and t_end / dt > MAX_STEPS:
        raise ValueError(f"dt {dt:g} s needs {t_end / dt:.3g} steps to reach t = {t_end:g} s "
                         f"(at most {MAX_STEPS:.0e}): raise dt or shorten the run")
    for name, every in (("output_every", output_every), ("gauge_every", gauge_every),
                        ("checkpoint_every", checkpoint_every)):
        if every and t_end / every > MAX_EVENTS:
            raise ValueError(f"{name} {every:g} s asks for {t_end / every:.3g} records before "
                             f"t = {t_end:g} s (at most {MAX_EVENTS:.0e})")


def _next_after(t_next, every, now, eps=1e-9):
    """The first time t_next + k every (k >= 1) past now; never stuck, even where
    every is below the resolution of now."""
    if t_next > now + eps:
        return t_next
    k = math.floor((now + eps - t_next) / every) + 1
    out = t_next + k * every
    return out if out > now + eps else now + every + eps


def _check_output_folder(out_dir, n, t_end, output_every):
    """Fails before the run when out_dir cannot be written or its disk cannot
    hold the checkpoint and ParaView files (estimated per particle)."""
    try:
        os.makedirs(out_dir, exist_ok=True)
        probe = os.path.join(out_dir, ".sphtank-write-test")
        with open(probe, "wb") as fh:
            fh.write(b"0" * 4096)
        os.remove(probe)
    except OSError as e:
        raise OSError(e.errno, f"output folder {out_dir} is not writable: "
                               f"{e.strerror or e}") from None
    snapshots = 2 + (t_end / output_every if output_every else 0)
    need = n * (CHECKPOINT_BYTES + VTP_BYTES * snapshots)
    free = shutil.disk_usage(out_dir).free
    if free < need:
        raise OSError(28, f"output folder {out_dir} has {free / 1e6:.1f} MB free; the run "
                          f"needs about {need / 1e6:.1f} MB ({snapshots:.0f} ParaView files "
                          "and a checkpoint)")


#: Bytes per particle of a checkpoint (double fields, SPS stresses, ids) and
#: of one .vtp file (measured on the wave flume case, with some margin).
CHECKPOINT_BYTES = 200
VTP_BYTES = 120


def _smoothing(built):
    c = built.config
    return c["coefh"] * math.sqrt(2.0) * c["dx"]
