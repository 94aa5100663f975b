"""The `sphtank` command line:

    sphtank run CASE [--out DIR] [--dx DX] [--t-end T] [--threads N] [--paper]
                     [--dt SECONDS] [--variant V] [--max-wall SECONDS]
                     [--checkpoint-every SECONDS]
    sphtank run --resume DIR [--t-end T] [--threads N] [--max-wall SECONDS]
                             [--checkpoint-every SECONDS]
    sphtank cases
    sphtank sweep CASE --set NAME=VALUES [--set ...] [--out DIR] [--workers N]
                  [--scheduler ADDRESS | --slurm [K=V,...] | --pbs [K=V,...]]
                  [--threads N] [--dx DX] [--t-end T]
    sphtank analyse DIR
    sphtank preview CASE [--out DIR] [--dx DX] [--paper] [--variant V]
    sphtank --version

CASE is a case name (see `sphtank cases`) or the path of a case script. A bad
value exits with status 2 and one line naming it. A run stopped by SIGINT
(Ctrl-C), SIGTERM or --max-wall writes its checkpoint first and exits with
status 130, 143 or 3; `sphtank run --resume DIR` continues it and gives the
same results, bit for bit, as the uninterrupted run. --checkpoint-every also
covers a run that is killed outright. Variants run one at a time (--variant)
or resumed into the same folder are compared at its top level once finished."""
import argparse
import importlib
import importlib.util
import os
import pkgutil
import sys
import warnings

from ._lib import SphError, version
from .case import _positive_float, case_arguments, parse_settings
from .runner import RunInterrupted

EXIT_CODES = {"SIGINT": 130, "SIGTERM": 143}
_positive_dx = _positive_float("--dx")


def load_case(name):
    """The CASE object of a case module given by name or script path."""
    if name.endswith(".py") or os.path.sep in name:
        if not os.path.exists(name):
            raise ValueError(f"case script {name} does not exist")
        if not os.path.isfile(name):
            raise ValueError(f"case script {name} is not a file")
        spec = importlib.util.spec_from_file_location(
            os.path.splitext(os.path.basename(name))[0], name)
        module = importlib.util.module_from_spec(spec)
        try:
            spec.loader.exec_module(module)
        except Exception as e:  # a user's script: report its error in one line
            raise ValueError(f"case script {name} failed to load: "
                             f"{type(e).__name__}: {e}") from None
        if hasattr(module, "CASE"):
            module.CASE.source = os.path.abspath(name)  # for --resume
    else:
        names = case_names()
        if name not in names:
            raise ValueError(f"unknown case {name!r}; cases are {', '.join(names)}")
        module = importlib.import_module(f"sphtank.cases.{name}")
    if not hasattr(module, "CASE"):
        raise ValueError(f"{name} defines no CASE object")
    return module.CASE


def case_names():
    from . import cases
    return sorted(m.name for m in pkgutil.iter_modules(cases.__path__)
                  if not m.name.startswith("_"))


def _summary(case, out, results):
    lines = []
    for v, r in results.items():
        where = r.out_dir
        lines.append(f"{case.name}{'/' + v if v else ''}: {r.info['steps']} steps, "
                     f"{r.info['particles']['total']} particles, {r.info['wall_s']:.1f} s wall, "
                     f"{r.info['ns_per_particle_step']:.0f} ns per particle-step")
        lines.append(f"  ParaView: {os.path.join(where, r.info['files']['pvd'])}")
        for k, val in (r.metrics or {}).items():
            if isinstance(val, (int, float)):
                lines.append(f"  {k} = {val:.4g}")
    lines.append(f"  plot: {os.path.join(out, 'plot.png')}")
    lines.append(f"  summary: {os.path.join(out, 'run.json')}")
    return "\n".join(lines)


def run_case_command(case, args):
    if args.out is not None and not args.out.strip():
        print("sphtank: error: --out '' names no folder", file=sys.stderr)
        return 2
    out = args.out or os.path.join("out", case.name)
    try:
        case = case.configure(**parse_settings(args.set))
        results = case.run(out, dx=args.dx, t_end=args.t_end, threads=args.threads,
                           paper=args.paper, progress=not args.quiet,
                           variants=args.variant, output_every=args.output_every,
                           max_wall=args.max_wall, dt=args.dt,
                           checkpoint_every=args.checkpoint_every)
    except RunInterrupted as e:
        return _interrupted(e)
    except (ValueError, SphError, OSError) as e:
        print(f"sphtank: error: {e}", file=sys.stderr)
        return 2
    print(_summary(case, out, results))
    return 0


# flags that describe the run itself: a resume continues the run as it was
_FIXED_ON_RESUME = (("dx", "--dx"), ("paper", "--paper"), ("dt", "--dt"), ("out", "--out"),
                    ("variant", "--variant"), ("output_every", "--output-every"),
                    ("set", "--set"))


def _resume(args):
    from .runner import Runner
    if args.case:
        print(f"sphtank: error: --resume {args.resume} takes no CASE (got {args.case}): "
              "the checkpoint names it", file=sys.stderr)
        return 2
    for attr, flag in _FIXED_ON_RESUME:
        if getattr(args, attr):
            print(f"sphtank: error: {flag} cannot be changed on --resume: the run "
                  f"continues as it was started (start a new run to change it)",
                  file=sys.stderr)
            return 2
    try:
        _, meta = Runner.read_meta(args.resume)
        case = load_case(meta.get("source") or meta["case"]).configure(
            **meta.get("settings", {}))
        result = case.resume(args.resume, t_end=args.t_end, threads=args.threads,
                             progress=not args.quiet, max_wall=args.max_wall,
                             checkpoint_every=args.checkpoint_every)
    except RunInterrupted as e:
        return _interrupted(e)
    except (ValueError, SphError, OSError, KeyError) as e:
        print(f"sphtank: error: --resume {args.resume}: {e}", file=sys.stderr)
        return 2
    print(f"{case.name}: resumed to t = {result.sim.time:.4f} s in {args.resume}")
    return 0


def _sweep(args):
    from .sweep import parse_values, sweep
    try:
        grid = {}
        for item in args.set:
            name, sep, values = item.partition("=")
            if not sep or not name:
                raise ValueError(f"--set {item!r} must be NAME=VALUES")
            grid[name] = parse_values(values)
        if not grid:
            raise ValueError("a sweep needs at least one --set NAME=VALUES")
        if args.threads < 1 or (args.workers is not None and args.workers < 1):
            raise ValueError("--threads and --workers must be >= 1")
        options = {"--dx": args.dx, "--t-end": args.t_end,
                   "--checkpoint-every": args.checkpoint_every}
        options = {k: v for k, v in options.items() if v is not None}
        if args.paper:
            options["--paper"] = True
        client = cluster = None
        batch = [k for k in ("slurm", "pbs") if getattr(args, k) is not None]
        if len(batch) + bool(args.scheduler) > 1:
            raise ValueError("give one of --scheduler, --slurm, --pbs")
        if args.scheduler:
            from distributed import Client
            client = Client(args.scheduler, timeout=30)
        elif batch:
            from distributed import Client
            from .sweep import jobqueue_cluster, points
            cluster = jobqueue_cluster(batch[0], getattr(args, batch[0]), args.threads)
            cluster.scale(jobs=args.workers or len(points(grid)))
            client = Client(cluster)
        name = os.path.splitext(os.path.basename(args.case))[0]
        out = args.out or os.path.join("out", f"sweep_{name}")
        try:
            rows = sweep(args.case, grid, out, client=client, workers=args.workers,
                         threads=args.threads, options=options)
        finally:
            if cluster is not None:
                client.close()
                cluster.close()
    except (ValueError, OSError, SphError, ImportError) as e:
        print(f"sphtank: error: {e}", file=sys.stderr)
        return 2
    failed = [r for r in rows if r["status"].startswith("failed")]
    print(f"{args.case}: {len(rows)} points, {len(failed)} failed: "
          f"{os.path.join(out, 'sweep.csv')}")
    return 1 if failed else 0


def _analyse(args):
    import json
    try:
        path = os.path.join(args.dir, "run.json")
        with open(path) as fh:
            name = json.load(fh)["case"]
        case = load_case(name)
        metrics = case.reanalyse(args.dir)
    except (ValueError, ImportError, OSError, KeyError, SphError) as e:
        print(f"sphtank: error: analyse {args.dir}: {e}", file=sys.stderr)
        return 2
    for v, m in metrics.items():
        print(f"{case.name}{'/' + v if v else ''}: " +
              ", ".join(f"{k} = {x:.4g}" for k, x in (m or {}).items()
                        if isinstance(x, (int, float))))
    return 0


def _preview(args):
    try:
        case = load_case(args.case)
        variant = args.variant if args.variant is not None else case.variants[0]
        if variant not in case.variants:
            raise ValueError(f"unknown variant {variant!r} of {case.name}; variants are "
                             f"{', '.join(str(v) for v in case.variants)}")
        dx = args.dx or (case.paper_dx if args.paper else case.coarse_dx)
        out = args.out or os.path.join("out", case.name, "preview")
        png = case.scene(dx, variant, args.paper).preview(out)
    except (ValueError, ImportError, OSError, SphError) as e:
        print(f"sphtank: error: {e}", file=sys.stderr)
        return 2
    print(f"{case.name}: layout {png}, particles {os.path.join(out, 'preview.pvd')}")
    return 0


def _interrupted(e):
    print(f"sphtank: {e}", file=sys.stderr)
    return EXIT_CODES.get(e.reason, 3)


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        print(f"sphtank: error: {message}", file=sys.stderr)
        sys.exit(2)


def _one_line_warning(message, category, filename, lineno, line=None):
    return f"sphtank: warning: {message}\n"


def main(argv=None):
    try:
        return _main(argv)
    except KeyboardInterrupt:  # before a run's own handler is in place
        print("sphtank: interrupted", file=sys.stderr)
        return EXIT_CODES["SIGINT"]


def _main(argv=None):
    warnings.formatwarning = _one_line_warning
    parser = _Parser(prog="sphtank", description="SPH numerical wave flume")
    parser.add_argument("--version", action="version", version=f"sphtank {version()}")
    sub = parser.add_subparsers(dest="command", parser_class=_Parser)
    run = sub.add_parser("run", help="run a case")
    run.add_argument("case", nargs="?", help="case name or script path")
    run.add_argument("--resume", metavar="DIR", help="continue the run checkpointed in DIR")
    case_arguments(run)
    sub.add_parser("cases", help="list the cases")
    sw = sub.add_parser("sweep", help="run a case over a grid of parameters on dask workers")
    sw.add_argument("case", help="case name or script path")
    sw.add_argument("--set", action="append", default=[], metavar="NAME=VALUES",
                    help="a parameter and its values: a,b,c or start:stop:count (repeatable)")
    sw.add_argument("--out", help="output folder (default out/sweep_CASE)")
    sw.add_argument("--workers", type=int, help="local dask workers (default: cores / threads)")
    sw.add_argument("--scheduler", metavar="ADDRESS", help="an existing dask scheduler")
    sw.add_argument("--slurm", nargs="?", const="", metavar="KEY=VALUE,...",
                    help="batch jobs on Slurm (dask-jobqueue), one worker each, --workers "
                         "of them (default one per point): queue=, account=, walltime=, "
                         "memory=, ...")
    sw.add_argument("--pbs", nargs="?", const="", metavar="KEY=VALUE,...",
                    help="the same on PBS")
    sw.add_argument("--threads", type=int, default=1, help="OpenMP threads per point")
    sw.add_argument("--dx", type=_positive_dx, help="particle spacing [m] of every point")
    sw.add_argument("--t-end", type=_positive_float("--t-end"), help="simulated time [s]")
    sw.add_argument("--paper", action="store_true", help="the paper's resolution")
    sw.add_argument("--checkpoint-every", type=_positive_float("--checkpoint-every"),
                    metavar="SECONDS", help="checkpoint interval of every point")
    ana = sub.add_parser("analyse", help="recompute a finished run's metrics and plot "
                         "from its gauges.csv")
    ana.add_argument("dir", help="a run's folder, or a case folder with variant folders")
    pre = sub.add_parser("preview", help="draw a case's layout and write its initial "
                         "particles, without running")
    pre.add_argument("case", help="case name or script path")
    pre.add_argument("--out", help="output folder (default out/CASE/preview)")
    pre.add_argument("--dx", type=_positive_dx, help="particle spacing [m]")
    pre.add_argument("--paper", action="store_true", help="the paper's resolution")
    pre.add_argument("--variant", help="which variant (default: the first)")
    args = parser.parse_args(argv)
    if args.command == "cases":
        for name in case_names():
            try:
                print(f"{name:22s} {load_case(name).description}")
            except Exception as e:  # a broken case must not hide the others
                print(f"{name:22s} (cannot load: {e})")
        return 0
    if args.command == "preview":
        return _preview(args)
    if args.command == "analyse":
        return _analyse(args)
    if args.command == "sweep":
        return _sweep(args)
    if args.command == "run":
        if args.resume:
            return _resume(args)
        if not args.case:
            parser.error("run needs a CASE or --resume DIR")
        try:
            case = load_case(args.case)
        except (ValueError, ImportError) as e:
            print(f"sphtank: error: {e}", file=sys.stderr)
            return 2
        return run_case_command(case, args)
    parser.print_help()
    return 2


if __name__ == "__main__":
    sys.exit(main())
