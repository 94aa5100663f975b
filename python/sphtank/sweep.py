"""Sweeps: a case run over a grid of parameters, each point a separate
`sphtank run` in its own folder and its own process, spread over the workers
of a dask.distributed cluster (a local one by default, or an existing
scheduler, which is how a workstation pool joins in, or batch jobs on Slurm
or PBS through dask-jobqueue). A point sets case parameters and physics
options (`--set NAME=VALUE` of `sphtank run`) or, with the name `variant`,
runs one of the case's variants.

A sweep is resumable: a point whose folder holds a finished run.json with the
same settings is skipped, a point with a checkpoint is resumed from it, and a
failing point is recorded with its error while the others go on. Results:
sweep.csv (one row per point), sweep.json (the command, the versions, the
grid) and sweep.png (each metric against the first swept parameter)."""
from __future__ import annotations

import itertools
import json
import math
import os
import subprocess
import sys
import time

import numpy as np

from . import output


def parse_values(text):
    """"0.04,0.06,0.08" or "start:stop:count" (count values, both ends in)."""
    if text.count(":") == 2 and "," not in text:
        a, b, n = text.split(":")
        n = int(n)
        if n < 1:
            raise ValueError(f"{text!r}: the count must be >= 1")
        return [float(v) for v in np.linspace(float(a), float(b), n)]
    out = []
    for v in text.split(","):
        try:
            out.append(float(v))
        except ValueError:
            out.append(v.strip())
    if not out or any(v == "" for v in out):
        raise ValueError(f"{text!r} must be comma-separated values or start:stop:count")
    return out


def points(grid):
    """Every combination of the grid's values, in a fixed order."""
    names = list(grid)
    return [dict(zip(names, combo)) for combo in itertools.product(*(grid[n] for n in names))]


def jobqueue_cluster(kind, spec="", threads=1):
    """A Slurm or PBS cluster (dask-jobqueue), not yet scaled: each batch job
    is one worker that runs one point at a time and books `threads` cores for
    it. spec is "key=value,..." of SLURMCluster / PBSCluster arguments (queue,
    account, walltime, memory (default 4GB), job_extra_directives, ...)."""
    try:
        import dask_jobqueue
    except ImportError:
        raise ImportError(f"--{kind} needs dask-jobqueue: pip install dask-jobqueue") from None
    kw = {}
    for item in filter(None, (spec or "").split(",")):
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise ValueError(f"--{kind} {spec!r}: {item!r} must be key=value")
        kw[key.strip()] = value.strip()
    memory = kw.pop("memory", "4GB")
    kw.setdefault("scheduler_options", {"dashboard_address": ":0"})  # any free port
    try:
        if kind == "slurm":
            return dask_jobqueue.SLURMCluster(cores=1, processes=1, memory=memory,
                                              job_cpu=threads, **kw)
        if kind == "pbs":
            kw.setdefault("resource_spec", f"select=1:ncpus={threads}:mem={memory}")
            return dask_jobqueue.PBSCluster(cores=1, processes=1, memory=memory, **kw)
    except (TypeError, ValueError) as e:
        raise ValueError(f"--{kind} {spec!r}: {str(e).splitlines()[0]}") from None
    raise ValueError(f"batch system {kind!r} must be 'slurm' or 'pbs'")


def _folder(i, point):
    tag = "_".join(f"{k}{v:g}" if isinstance(v, float) else f"{k}{v}"
                   for k, v in point.items())
    return f"point_{i:03d}_{tag}"


def _die_with_parent():
    """A point's process gets SIGTERM when its worker dies (Linux), so that it
    checkpoints and the retry on another worker resumes it, rather than
    running on unseen and holding its folder."""
    try:
        import ctypes
        import signal
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def run_point(case, out_dir, point, options, threads):
    """One point as its own `sphtank run` (or `--resume`); returns its row.
    Runs on a dask worker, or anywhere."""
    variant = point.get("variant")
    settings = {k: v for k, v in point.items() if k != "variant"}
    # a variant's own summary (its metrics) is in its folder
    summary = os.path.join(out_dir, *([str(variant)] if variant else []), "run.json")
    start = time.perf_counter()
    if os.path.exists(summary):
        try:
            with open(summary) as fh:
                done = json.load(fh)
            if done.get("settings") == settings:  # finished before: kept
                return _row(point, "done (kept)", done, 0.0)
        except (OSError, ValueError):
            pass
    cmd = [sys.executable, "-m", "sphtank", "run"]
    run_dir = os.path.dirname(summary)
    if os.path.exists(os.path.join(run_dir, "checkpoint.h5")) and not os.path.exists(summary):
        cmd += ["--resume", run_dir]  # an interrupted point goes on where it stopped
        if "--checkpoint-every" in options:
            cmd += ["--checkpoint-every", str(options["--checkpoint-every"])]
    else:
        cmd += [case, "--out", out_dir] + [f"--set={k}={v}" for k, v in point.items()
                                           if k != "variant"]
        if "variant" in point:
            cmd += ["--variant", str(point["variant"])]
        for flag, value in options.items():
            cmd += [flag] if value is True else [flag, str(value)]
    cmd += ["--threads", str(threads), "--quiet"]
    r = subprocess.run(cmd, capture_output=True, text=True, preexec_fn=_die_with_parent,
                       env=dict(os.environ, OMP_NUM_THREADS=str(threads)))
    wall = time.perf_counter() - start
    if r.returncode != 0:
        lines = (r.stderr or r.stdout).strip().splitlines()
        return _row(point, f"failed (exit {r.returncode}): {lines[-1] if lines else ''}",
                    None, wall)
    with open(summary) as fh:
        return _row(point, "done", json.load(fh), wall)


def _row(point, status, summary, wall):
    row = dict(point)
    row["status"] = status
    row["wall_s"] = summary.get("wall_s", wall) if summary else wall
    row["ns_per_particle_step"] = summary.get("ns_per_particle_step") if summary else None
    for k, v in ((summary or {}).get("metrics") or {}).items():
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            row[k] = v
    return row


def sweep(case: str, grid: dict | list, out: str, client: "Client | None" = None,
          workers: int | None = None, threads: int = 1, options: dict | None = None,
          progress: bool = True) -> list[dict]:
    """Runs a case over a grid of parameters on Dask workers.

    Each point runs into ``out/point_NNN_.../``; a point already finished there
    is kept, so a sweep stopped half-way resumes.

    Parameters
    ----------
    case : str
        A case name or script path.
    grid : dict or list of dict
        {name: [values]} for every combination, or a list of {name: value}
        points for a family that is not a product; ``variant`` names a case's
        variant.
    out : str
        The sweep's folder (sweep.csv, sweep.json, sweep.png and the points).
    client : distributed.Client, optional
        Where the points run; by default a local cluster of `workers`
        processes.
    workers : int, optional
        The local cluster's processes; the cores / threads by default.
    threads : int
        OpenMP threads per point.
    options : dict, optional
        Flags given to every `sphtank run` ({"--dx": 0.05, "--t-end": 2.0}).
    progress : bool
        Print a line per finished point.

    Returns
    -------
    list of dict
        One row per point, in order: its parameters, metrics and status.
    """
    from distributed import Client, LocalCluster, as_completed
    from .cli import load_case
    c = load_case(case)
    pts = [dict(p) for p in grid] if isinstance(grid, (list, tuple)) else points(grid)
    names = list(grid) if isinstance(grid, dict) else \
        list(dict.fromkeys(k for p in pts for k in p))
    if not pts:
        raise ValueError("the grid is empty")
    for p in pts:  # every name must be the case's: before anything runs
        if "variant" in p and str(p["variant"]) not in (c.variants or ()):
            raise ValueError(f"{c.name} has no variant {p['variant']!r}; variants: "
                             f"{', '.join(c.variants or ()) or 'none'}")
        c.configure(**{k: v for k, v in p.items() if k != "variant"})
    os.makedirs(out, exist_ok=True)
    options = dict(options or {})
    own = client is None
    if own:
        n = workers or max(1, (os.cpu_count() or 1) // threads)
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    info = {"case": case, "grid": grid if isinstance(grid, dict) else pts,
            "options": options, "threads_per_point": threads,
            "command": sys.argv, "points": len(pts)}
    from ._lib import version
    info["versions"] = {"sphtank": version(), "python": sys.version.split()[0]}
    output.write_json(os.path.join(out, "sweep.json"), info)
    rows = [None] * len(pts)
    try:
        futures = {client.submit(run_point, case, os.path.join(out, _folder(i, p)), p, options,
                                 threads, key=f"sphtank-point-{i}-{os.path.abspath(out)}",
                                 retries=1, pure=False): i
                   for i, p in enumerate(pts)}
        done = failed = 0
        for fut in as_completed(futures):
            i = futures[fut]
            try:
                rows[i] = fut.result()
            except Exception as e:  # a worker that died twice: the point fails alone
                rows[i] = _row(pts[i], f"failed: {type(e).__name__}: {e}", None, 0.0)
            done += 1
            failed += rows[i]["status"].startswith("failed")
            if progress:
                print(f"sweep {case}: {done}/{len(pts)} points finished"
                      f"{f' ({failed} failed)' if failed else ''}", file=sys.stderr,
                      flush=True)
            _write(out, rows, names)
    finally:
        if own:
            client.close()
            cluster.close()
    _plot(out, rows, names)
    return rows


def _write(out, rows, names):
    have = [r for r in rows if r is not None]
    cols = names + ["status", "wall_s", "ns_per_particle_step"]
    cols += sorted({k for r in have for k in r if k not in cols})
    lines = [",".join(cols)]
    for r in have:
        lines.append(",".join("" if r.get(k) is None else str(r.get(k)).replace(",", ";")
                              for k in cols))

    def write(tmp):
        with open(tmp, "w") as fh:
            fh.write("\n".join(lines) + "\n")

    output._replace(os.path.join(out, "sweep.csv"), write)


def _plot(out, rows, names):
    from .plots import figure, save
    ok = [r for r in rows if r and r["status"].startswith("done")]
    metrics = sorted({k for r in ok for k in r if k not in names and k != "status"
                      and isinstance(r[k], (int, float))})
    if not ok or not metrics:
        return
    x = names[0]
    fig, ax = figure(len(metrics), 1, height=2.2, width=7.0)
    groups = sorted({tuple(r.get(n) for n in names[1:]) for r in ok}, key=str)
    for a, m in zip(ax[:, 0], metrics):
        for g in groups:
            sel = sorted((r for r in ok if tuple(r.get(n) for n in names[1:]) == g),
                         key=lambda r: str(r.get(x)))
            vals = [r.get(m, math.nan) for r in sel]
            label = ", ".join(f"{n} = {v}" for n, v in zip(names[1:], g)) or None
            a.plot([str(r.get(x)) if isinstance(r.get(x), str) or r.get(x) is None
                    else r[x] for r in sel], vals, "o-", label=label)
        a.set_ylabel(m, fontsize=7)
        if len(groups) > 1:
            a.legend(fontsize=6)
    ax[-1, 0].set_xlabel(x)
    save(fig, os.path.join(out, "sweep.png"))
