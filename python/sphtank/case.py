"""Cases: a scene, how long to run it, and what to measure. A case with
variants runs each into DIR/<variant>/ and compares them at the top level."""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
import warnings
from functools import partial
from typing import TYPE_CHECKING

from . import output
from .runner import SUMMARY, Runner, RunResult

if TYPE_CHECKING:
    from .scene import Built, Scene


class MetricsWarning(UserWarning):
    """A case's metrics or plot could not be made from its run (too short a
    run, say); the run's files are written all the same."""


class Case:
    """A case: a scene, how long to run it, and what to measure.

    Subclass it, set the class attributes (name, description, coarse_dx,
    t_end, variants, parameters, ...) and implement :meth:`scene` and
    :meth:`metrics`, optionally :meth:`compare` and :meth:`plot`;
    ``sphtank run path/to/case.py`` then runs it like a shipped case.
    """

    name = "case"
    description = ""
    coarse_dx = 0.02
    paper_dx = 0.008
    t_end = 1.0
    paper_t_end = None
    variants = (None,)
    output_every = 0.5
    gauge_every = 0.02
    assumptions = {}
    source = None  # the script's path, for a case not in cases/
    #: Parameters a run or a sweep may set (name: default), read by scene()
    #: through self.param(name); physics options (Scene.physics) can be set too.
    parameters = {}

    def param(self, name: str) -> object:
        """A parameter's value on this copy.

        Parameters
        ----------
        name : str
            One of the class's ``parameters``.

        Returns
        -------
        object
            The value set by :meth:`configure`, else the default.
        """
        return getattr(self, "_params", {}).get(name, self.parameters[name])

    def configure(self, **values) -> Case:
        """A copy of the case with parameters or physics options set.

        Parameters
        ----------
        **values
            Parameters (the class's ``parameters``) or physics options
            (:meth:`Scene.physics`); a name that is neither is refused, naming
            the ones there are.

        Returns
        -------
        Case
            The copy.
        """
        import copy
        from .scene import DEFAULT_PHYSICS
        unknown = [k for k in values if k not in self.parameters and k not in DEFAULT_PHYSICS]
        if unknown:
            raise ValueError(f"{self.name} has no parameter {unknown[0]!r}; parameters: "
                             f"{', '.join(self.parameters) or 'none'}; physics options: "
                             f"{', '.join(DEFAULT_PHYSICS)}")
        out = copy.copy(self)
        out._params = dict(getattr(self, "_params", {}))
        out._physics = dict(getattr(self, "_physics", {}))
        for k, v in values.items():
            (out._params if k in self.parameters else out._physics)[k] = v
        return out

    def settings(self) -> dict:
        """The parameters and physics options set on this copy."""
        return dict(getattr(self, "_params", {}), **getattr(self, "_physics", {}))

    def scene(self, dx: float, variant: str | None, paper: bool) -> Scene:
        """The case's scene; every case implements it.

        Parameters
        ----------
        dx : float
            Particle spacing [m].
        variant : str or None
            One of the class's ``variants``.
        paper : bool
            Whether the run is at the paper's resolution.

        Returns
        -------
        Scene
            The scene, not yet built.
        """
        raise TypeError(f"case {self.name} must define scene()")

    def metrics(self, result: RunResult, variant: str | None) -> dict:
        """The metrics of one finished run, for run.json.

        Parameters
        ----------
        result : RunResult
            The run.
        variant : str or None
            Its variant.

        Returns
        -------
        dict
            Metric name to number.
        """
        return {}

    def compare(self, results: dict) -> dict:
        """Top-level metrics of a multi-variant case.

        Parameters
        ----------
        results : dict
            {variant: RunResult} of the finished variants.

        Returns
        -------
        dict
            Metric name to number.
        """
        return {}

    def plot(self, results: dict, path: str) -> None:
        """Draws the case's figure.

        Parameters
        ----------
        results : dict
            {variant: RunResult} of the finished variants.
        path : str
            The PNG to write.
        """

    # --- running --------------------------------------------------------------
    def build(self, dx: float, variant: str | None, paper: bool,
              dt: float | None = None) -> Built:
        """The scene with this copy's physics options, built.

        Parameters
        ----------
        dx : float
            Particle spacing [m].
        variant : str or None
            One of the class's ``variants``.
        paper : bool
            Whether the run is at the paper's resolution.
        dt : float, optional
            A fixed step [s] instead of the CFL step (the paper's is 5e-5).

        Returns
        -------
        Built
            What :class:`Runner` runs.
        """
        scene = self.scene(dx, variant, paper)
        if getattr(self, "_physics", None):
            scene.physics(**self._physics)
        if dt is not None:
            scene.physics(dt=dt)
        return scene.build()

    def run(self, out: str, dx: float | None = None, t_end: float | None = None,
            threads: int | None = None, paper: bool = False, progress: bool = True,
            variants: list[str] | None = None, output_every: float | None = None,
            max_wall: float | None = None, dt: float | None = None,
            checkpoint_every: float | None = None) -> dict:
        """Runs the case and writes run.json and plot.png.

        The top level also compares the variants finished earlier in out with
        the same dx, duration and step, so variants can run one at a time.

        Parameters
        ----------
        out : str
            The output folder; each variant runs into out/<variant>/.
        dx : float, optional
            Particle spacing [m]; coarse_dx (paper_dx with paper) by default.
        t_end : float, optional
            Simulated time [s]; the case's by default.
        threads : int, optional
            OpenMP threads; all cores by default.
        paper : bool
            The paper's resolution and duration.
        progress : bool
            Print progress.
        variants : list of str, optional
            The variants to run; all by default.
        output_every : float, optional
            ParaView output interval [s]; the case's by default.
        max_wall : float, optional
            Wall-time limit [s] of all variants together
            (:class:`RunInterrupted` past it).
        dt : float, optional
            A fixed time step [s] instead of the CFL step.
        checkpoint_every : float, optional
            Checkpoint interval in simulated time [s].

        Returns
        -------
        dict
            {variant: RunResult}.
        """
        dx = dx or (self.paper_dx if paper else self.coarse_dx)
        t_end = t_end or ((self.paper_t_end or self.t_end) if paper else self.t_end)
        names = variants or self.variants
        unknown = [v for v in names if v not in self.variants]
        if unknown:
            raise ValueError(f"unknown variant {unknown[0]!r} of {self.name}; variants are "
                             f"{', '.join(str(v) for v in self.variants)}")
        builds = {v: self.build(dx, v, paper, dt) for v in names}  # all checked before running
        results = {}
        start = time.perf_counter()
        for v, built in builds.items():
            vdir = out if v is None else os.path.join(out, v)
            runner = Runner(built, vdir, t_end, output_every=output_every or self.output_every,
                            gauge_every=self.gauge_every, progress=progress,
                            label=f"{self.name}{'/' + v if v else ''}",
                            meta=self._meta(v, dx, paper, dt),
                            threads=threads, max_wall=_remaining(max_wall, start),
                            checkpoint_every=checkpoint_every,
                            on_start=None if v is None else partial(self._drop, out, v))
            results[v] = runner.run()
            self._finish_variant(results[v], v, dx, t_end, paper)
        self._finish(out, self._with_finished(out, results), dx, t_end, paper)
        return results

    def resume(self, run_dir: str, t_end: float | None = None, threads: int | None = None,
               progress: bool = True, max_wall: float | None = None,
               checkpoint_every: float | None = None) -> RunResult:
        """Continues a checkpointed run of this case.

        Parameters
        ----------
        run_dir : str
            The run's folder (a variant's folder also updates the comparison
            one level up).
        t_end : float, optional
            A new end [s]; the run's own by default.
        threads : int, optional
            OpenMP threads.
        progress : bool
            Print progress.
        max_wall : float, optional
            Wall-time limit [s].
        checkpoint_every : float, optional
            A new checkpoint interval [s]; the run's own by default.

        Returns
        -------
        RunResult
            The finished run.
        """
        sim, meta = Runner.read_meta(run_dir)
        v, dx, paper, dt = meta["variant"], meta["dx"], meta["paper"], meta.get("dt")
        t_end = t_end or meta["t_end"]
        built = self.build(dx, v, paper, dt)
        runner = Runner(built, run_dir, t_end, output_every=self.output_every,
                        gauge_every=self.gauge_every, progress=progress,
                        label=f"{self.name}{'/' + v if v else ''}",
                        meta=self._meta(v, dx, paper, dt),
                        threads=threads, max_wall=max_wall, checkpoint_every=checkpoint_every)
        result = runner.run(resume=(sim, meta))
        self._finish_variant(result, v, dx, t_end, paper)
        if v is None:
            self._finish(run_dir, {None: result}, dx, t_end, paper)  # the plot
        else:
            top = os.path.dirname(os.path.abspath(run_dir))
            self._finish(top, self._with_finished(top, {v: result}), dx, t_end, paper)
        return result

    def reanalyse(self, out: str) -> dict:
        """Recomputes the metrics and plots of finished runs from their gauges.csv.

        For an analysis that changed after the runs were made; run.json is
        rewritten.

        Parameters
        ----------
        out : str
            A run's folder, or a case folder with variant folders.

        Returns
        -------
        dict
            {variant: metrics}.
        """
        single = _load_finished(out)
        found = {None: single} if single is not None and single.summary.get("variant") is None \
            else {v: r for v in self.variants if v is not None
                  for r in [_load_finished(os.path.join(out, v))] if r is not None}
        if not found:
            raise ValueError(f"{out} holds no finished run of {self.name} (no run.json "
                             "with gauges.csv)")
        for v, r in found.items():
            s = r.summary
            own = set(self._info(s["dx_m"], s["t_end_s"], s["paper_resolution"]))
            r.info = {k: x for k, x in s.items()
                      if k not in own | {"variant", "metrics", "metrics_error"}}
            self._finish_variant(r, v, s["dx_m"], s["t_end_s"], s["paper_resolution"])
        first = next(iter(found.values())).summary
        self._finish(out, found, first["dx_m"], first["t_end_s"], first["paper_resolution"])
        return {v: r.metrics for v, r in found.items()}

    def _meta(self, v, dx, paper, dt):
        """What a checkpoint must hold to rebuild the case's scene on resume."""
        return {"case": self.name, "source": self.source, "variant": v, "dx": dx,
                "paper": paper, "dt": dt, "settings": self.settings()}

    def _info(self, dx, t_end, paper):
        return {"case": self.name, "description": self.description, "dx_m": dx,
                "t_end_s": t_end, "paper_resolution": paper, "assumptions": self.assumptions,
                "settings": self.settings()}

    def _finish_variant(self, result, v, dx, t_end, paper):
        label = f"{self.name}{'/' + v if v else ''}"
        reason = None
        try:
            result.metrics = self.metrics(result, v)
        except (ValueError, IndexError, KeyError, ZeroDivisionError) as e:
            # a run too short for its analysis window keeps its files
            reason = str(e)
            result.metrics = None
            warnings.warn(f"{label}: metrics not computed ({reason}); run.json and "
                          f"gauges.csv are written", MetricsWarning, stacklevel=2)
        result.summary = dict(self._info(dx, t_end, paper), variant=v, **result.info,
                              metrics=result.metrics)
        if reason is not None:
            result.summary["metrics_error"] = reason
        output.write_json(os.path.join(result.out_dir, SUMMARY), result.summary)

    def _with_finished(self, out, results):
        """results plus the other variants finished in out/<variant>/ whose
        run.json has the same dx, duration and time step, in variant order."""
        ref = _signature(next(iter(results.values())).summary)
        merged = {}
        for v in self.variants:
            if v in results:
                merged[v] = results[v]
            elif v is not None:
                r = _load_finished(os.path.join(out, v))
                if r is not None and _signature(r.summary) == ref:
                    merged[v] = r
        return merged

    def _drop(self, out, v):
        """Takes variant v, whose run has just started again, out of the
        comparison in out (removed if no other variant is left in it)."""
        try:
            with open(os.path.join(out, SUMMARY)) as fh:
                top = json.load(fh)
            listed = top["variants"]
        except (OSError, ValueError, KeyError):
            return
        if v not in listed:
            return
        rest = {u: _load_finished(os.path.join(out, u)) for u in self.variants
                if u in listed and u != v}
        rest = {u: r for u, r in rest.items() if r is not None}
        if rest:
            self._finish(out, rest, top["dx_m"], top["t_end_s"], top["paper_resolution"])
        else:
            for name in (SUMMARY, "plot.png"):
                output.remove_file(os.path.join(out, name))

    def _finish(self, out, results, dx, t_end, paper):
        os.makedirs(out, exist_ok=True)
        if list(results) != [None]:
            data = dict(self._info(dx, t_end, paper),
                        variants={v: {"dir": v, "metrics": r.metrics,
                                      "wall_s": r.info["wall_s"], "steps": r.info["steps"],
                                      "particles": r.info["particles"]}
                                  for v, r in results.items()},
                        metrics=None)
            if all(r.metrics is not None for r in results.values()):
                try:
                    data["metrics"] = self.compare(results)
                except (ValueError, IndexError, KeyError, ZeroDivisionError) as e:
                    data["metrics_error"] = str(e)
            else:
                data["metrics_error"] = "a variant's metrics could not be computed"
            output.write_json(os.path.join(out, SUMMARY), data)
        try:
            self.plot(results, os.path.join(out, "plot.png"))
        except (ValueError, IndexError, KeyError, TypeError, ZeroDivisionError) as e:
            warnings.warn(f"{self.name}: plot.png not drawn ({e})", MetricsWarning,
                          stacklevel=2)


def _signature(summary):
    """What two variant runs must share to be compared."""
    c = summary["config"]
    return (summary["dx_m"], summary["t_end_s"], summary["paper_resolution"], c["dt_mode"],
            c["dt"] if c["dt_mode"] == "fixed" else None)


def _load_finished(vdir):
    """The RunResult (without a simulation) of the finished run in vdir, or
    None. A run that has not finished has no run.json: the runner removes
    the previous one when it starts."""
    try:
        with open(os.path.join(vdir, SUMMARY)) as fh:
            summary = json.load(fh)
        header, table = output.read_csv(os.path.join(vdir, summary["files"]["gauges"]))
    except (OSError, ValueError, KeyError):
        return None
    r = RunResult(vdir, header, table, summary, None)
    r.metrics, r.summary = summary["metrics"], summary
    return r


def _remaining(max_wall, start):
    if max_wall is None:
        return None
    return max(max_wall - (time.perf_counter() - start), 1e-3)


def case_arguments(parser):
    parser.add_argument("--out", help="output folder (default out/CASE)")
    parser.add_argument("--dx", type=_positive_float("--dx"), help="particle spacing [m]")
    parser.add_argument("--t-end", type=_positive_float("--t-end"), help="simulated time [s]")
    parser.add_argument("--threads", type=_threads, help="OpenMP threads (default: all cores)")
    parser.add_argument("--paper", action="store_true",
                        help="the paper's resolution dx = 0.008 m")
    parser.add_argument("--dt", type=_positive_float("--dt"), metavar="SECONDS",
                        help="fixed time step instead of the CFL step (the paper's: 5e-5)")
    parser.add_argument("--variant", action="append", help="run only this variant (repeatable)")
    parser.add_argument("--output-every", type=_positive_float("--output-every"),
                        help="ParaView output interval [s]")
    parser.add_argument("--quiet", action="store_true", help="no progress output")
    parser.add_argument("--max-wall", type=_positive_float("--max-wall"), metavar="SECONDS",
                        help="stop after this wall time with a checkpoint to resume from")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                        help="a case parameter or physics option (repeatable)")
    parser.add_argument("--checkpoint-every", type=_positive_float("--checkpoint-every"),
                        metavar="SECONDS", help="also write the checkpoint every SECONDS of "
                        "simulated time, so that a killed run loses at most that much")


def parse_settings(items):
    """NAME=VALUE strings as a dict, numbers where they parse as numbers
    (true/false as booleans)."""
    out = {}
    for item in items:
        name, sep, text = item.partition("=")
        if not sep or not name:
            raise ValueError(f"--set {item!r} must be NAME=VALUE")
        low = text.strip().lower()
        if low in ("true", "false"):
            out[name] = low == "true"
            continue
        try:
            out[name] = float(text)
        except ValueError:
            out[name] = text
    return out


def _positive_float(option):
    def parse(text):
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{option} {text!r} must be a number > 0")
        if not (v > 0 and v < float("inf")):
            raise argparse.ArgumentTypeError(f"{option} {text} must be a finite number > 0")
        return v
    return parse


def _threads(text):
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--threads {text!r} must be an integer from 1 to 256")
    if not 1 <= n <= 256:
        raise argparse.ArgumentTypeError(f"--threads {n} must be from 1 to 256")
    return n


def main(case, argv=None):
    """Entry point of `python3 cases/NAME.py [options]`."""
    from .cli import run_case_command
    parser = argparse.ArgumentParser(prog=f"{case.name}.py", description=case.description)
    case_arguments(parser)
    args = parser.parse_args(argv)
    return run_case_command(case, args)


if __name__ == "__main__":  # pragma: no cover
    sys.exit("run a case with `sphtank run NAME` or `python3 cases/NAME.py`")
