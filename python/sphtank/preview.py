"""A scene's layout before it runs: the initial particles as ParaView
output (preview.pvd with one .vtp) and preview.png with the gauges, probes,
damping zones, solids and each paddle's stroke marked."""
import os
from types import SimpleNamespace

import numpy as np

from . import output, plots
from .sim import BOUNDARY, FLUID, MOVING


def _particles(built):
    n = len(built.x)
    return SimpleNamespace(n_active=n, x=built.x, z=built.z, u=built.u, w=built.w,
                           rho=np.full(n, 1000.0), p=np.zeros(n), kind=built.kind,
                           id=np.arange(n, dtype=np.int32))


def write(built, out_dir):
    """Writes preview.pvd, its .vtp and preview.png into out_dir; returns the
    PNG's path. Nothing runs."""
    os.makedirs(out_dir, exist_ok=True)
    pv = output.ParaViewWriter(out_dir)
    pv.write(_particles(built), 0.0)
    os.replace(pv.pvd_path, os.path.join(out_dir, "preview.pvd"))
    png = os.path.join(out_dir, "preview.png")
    _plot(built, png)
    return png


def _plot(built, path):
    desc = built.scene
    fig, ax = plots.figure(height=3.6, width=11.0)
    ax = ax if not isinstance(ax, np.ndarray) else ax.flat[0]
    size = max(0.5, 2.0e4 / max(len(built.x), 1))
    for kind, colour, label in ((FLUID, "tab:blue", "water"), (BOUNDARY, "0.35", "walls"),
                                (MOVING, "tab:red", "paddle")):
        m = built.kind == kind
        if np.any(m):
            ax.scatter(built.x[m], built.z[m], s=size, c=colour, lw=0, label=label)
    for s in desc["solids"]:
        v = np.asarray(s["vertices"])
        ax.fill(v[:, 0], v[:, 1], fc="none", ec="k", lw=0.8)
        ax.annotate(s["name"], v.mean(axis=0), ha="center", fontsize=8)
    for z in desc["damping_zones"]:
        ax.axvspan(min(z["x_start"], z["x_end"]), max(z["x_start"], z["x_end"]),
                   color="tab:green", alpha=0.15, lw=0)
    top = desc["bed_m"] + desc["tank"]["height"]
    for g in desc["gauges"]:
        ax.axvline(g["x"], color="tab:orange", lw=0.8)
        ax.annotate(g["name"], (g["x"], top), rotation=90, va="top", fontsize=7)
    for p in desc["probes"]:
        ax.plot(p["x"], p["z"], "k^", ms=5)
    for p in desc["paddles"]:
        a = p["stroke_amplitude_m"]
        ax.annotate("", xy=(p["x"] + a, built.level), xytext=(p["x"] - a, built.level),
                    arrowprops={"arrowstyle": "<->", "color": "tab:red"})
    ax.axhline(built.level, color="tab:blue", lw=0.5, ls="--")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.set_title(f"{desc['name']}: {len(built.x)} particles at dx = {desc['dx_m']:.4g} m "
                 "(gauges orange, damping zones green, paddle stroke red)", fontsize=9)
    ax.legend(loc="lower left", fontsize=7, markerscale=4)
    plots.save(fig, path)
