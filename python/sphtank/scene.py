"""Scenes: a 2-D flume described in a few lines, checked, and turned into
particles for libsph.

    scene = Scene(dx=0.02, depth=0.45)
    scene.tank(length=10.0, height=0.8)
    scene.piston(wave=RegularWave(0.067, 1.2), absorbing=True)
    scene.fill()
    scene.damping_zone(7.0, 10.0)
    scene.gauge(1.3)

Coordinates: x along the flume, z up, the bed at z = bed. The fluid sits on
the lattice ((i + 1/2) dx, (j + 1/2) dx) from (x0, bed); walls are layers of
boundary particles behind each surface, as many as the kernel reaches
(Scene.wall_layers, geometry.layers)."""
from __future__ import annotations

import math
from typing import Callable

import numpy as np
from numpy.typing import ArrayLike

from . import geometry, sound
from .validate import integer, number, positive
from .sim import (BOUNDARY, ENUMS, FLUID, MOVING, config_limits, default_config,
                  make_config, wall_layers as layers_needed)
from .signals import FocusedWave, IrregularWave, PaddleSeries, SolitaryWave, SurfaceSeries
from .wavemaker import Paddle, RegularWave

_C = default_config()  # libsph's defaults, the one source of them
#: Physics options of a scene and their defaults: libsph's (config.h), which
#: are the reference paper's model (Wendland, laminar + SPS, MLS every 30
#: steps) with h = 1.98 dx (coefh 1.4; narrower kernels damp waves,
#: docs/numerics.md section 7), a CFL 0.15 time step (pass dt=5e-5 for the
#: paper's fixed step) and extrapolated walls (boundary="dynamic" is the
#: paper's dynamic boundary particles). Two are the scene's own: with
#: no_penetration the tank, the solids and the paddles are also given to libsph as
#: outlines, and a particle pushed into one is put back (solids.h); coefsound
#: "auto" follows from the fastest flow the scene is expected to make
#: (sound.py), a number fixes it.
DEFAULT_PHYSICS = {
    "kernel": _C["kernel"], "coefh": _C["coefh"], "viscosity": _C["viscosity"],
    "alpha": _C["alpha"], "nu": _C["nu"], "sps": bool(_C["sps"]), "xsph": bool(_C["xsph"]),
    "delta": _C["delta"], "filter": _C["filter"], "filter_period": _C["filter_period"],
    "dt": "cfl" if _C["dt_mode"] == "cfl" else _C["dt"], "cfl": _C["cfl"],
    "coefsound": "auto", "boundary": _C["boundary"], "integrator": _C["integrator"],
    "no_penetration": True,
}
_CHOICES = {k: tuple(ENUMS[k]) for k in ("kernel", "viscosity", "filter", "boundary",
                                          "integrator")}
MIN_PARTICLES_DEPTH = 4
#: Larger scenes are refused before any memory is taken (~340 B per particle).
MAX_PARTICLES = 20_000_000
#: The ranges of the real-valued options: libsph's own (sph_config_limits).
_NUMERIC = {k: v for k, v in config_limits().items()
            if k in ("coefh", "alpha", "nu", "delta", "cfl", "coefsound", "dt")}


def _vertices(vertices, what):
    try:
        return np.asarray(vertices, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{what} vertices {vertices!r} must be a list of (x, z) pairs") from None


def _column_name(what, name):
    """A name that becomes a gauges.csv column must keep the CSV readable."""
    bad = [c for c in ',"\n\r[]' if c in name]
    if not name.strip() or bad:
        raise ValueError(f"{what} name {name!r} must be non-empty without commas, quotes, "
                         "brackets or line breaks (it heads a gauges.csv column)")


class Built:
    """A scene turned into particles: what Runner needs."""

    def __init__(self, **kw):
        self.__dict__.update(kw)

    @property
    def counts(self):
        return {"fluid": int(np.sum(self.kind == FLUID)),
                "boundary": int(np.sum(self.kind == BOUNDARY)),
                "moving": int(np.sum(self.kind == MOVING))}


class Scene:
    """A 2-D flume: tank, solids, water, paddles, damping zones and measurements.

    Every method that adds something returns the scene, so calls chain; each
    checks its arguments and raises ValueError naming a bad one.

    Parameters
    ----------
    dx : float
        Particle spacing [m]; rounded to the nearest spacing that fits the
        depth a whole number of times, so that the lattice fills the water
        exactly (0.008 m in 0.45 m becomes 0.45 / 56 = 0.0080357 m).
    depth : float
        Still-water depth [m].
    g : float
        Gravity [m/s2].
    bed : float
        Height of the bed [m].
    name : str
        The scene's name (in run.json).
    wall_layers : int, optional
        Boundary layers behind each wall; by default as many as the kernel
        reaches into (2 at coefh 1, 4 at coefh 1.5); fewer are refused.
    """

    def __init__(self, dx: float, depth: float, g: float = 9.81, bed: float = 0.0,
                 name: str = "scene", wall_layers: int | None = None):
        self.dx_requested = positive("dx", dx)
        self.depth = positive("depth", depth)
        if self.depth / self.dx_requested > MAX_PARTICLES:
            raise ValueError(f"dx {dx!r} m is too fine for the depth {depth!r} m "
                             f"(more than {MAX_PARTICLES} spacings)")
        self.dx = self.depth / max(1, int(self.depth / self.dx_requested + 0.5))
        self.g = positive("g", g, hi=1e3)
        self.bed = number("bed", bed)
        self.name = str(name)
        self.level = self.bed + self.depth
        self._wall_layers = None if wall_layers is None else \
            integer("wall_layers", wall_layers, 2, 12)
        self._tank = None
        self._solids = []
        self._fluids = []
        self.paddles = []
        self.zones = []
        self.gauges = []
        self.probes = []
        self.options = dict(DEFAULT_PHYSICS)
        self.domain_top = None
        self._velocity = None
        self.samplers = []
        self.measures = []  # structures.py: overtopping, forces, pressures, run-up

    @property
    def wall_layers(self) -> int:
        """Boundary layers behind each wall: all that lie within the kernel
        support 2h of the first fluid layer (libsph's sph_config_wall_layers);
        a shallower wall cuts the kernel off and pushes the fluid."""
        need = layers_needed(self.options["coefh"])
        if self._wall_layers is None:
            return need
        if self._wall_layers < need:
            raise ValueError(f"wall_layers {self._wall_layers} is too few for coefh "
                             f"{self.options['coefh']:g}: the kernel reaches {need} layers "
                             f"into the walls")
        return self._wall_layers

    # --- geometry -----------------------------------------------------------
    def tank(self, length: float, height: float, x0: float = 0.0, left_wall: bool = True,
             right_wall: bool = True) -> Scene:
        """The tank: a bed with vertical walls.

        Parameters
        ----------
        length : float
            Bed length [m], rounded to a whole number of spacings.
        height : float
            Wall height above the bed [m], at least the depth.
        x0 : float
            Left end of the bed [m].
        left_wall, right_wall : bool
            Whether each end has a wall (a paddle at x0 replaces the left one).

        Returns
        -------
        Scene
            This scene.
        """
        length = positive("tank length", length)
        height = positive("tank height", height)
        x0 = number("tank x0", x0)
        if height < self.depth:
            raise ValueError(f"tank height {height} m is below the water depth {self.depth} m")
        n = (length / self.dx + 4 * self.wall_layers) * (height / self.dx + self.wall_layers)
        if n > MAX_PARTICLES:
            raise ValueError(f"tank {length:g} m x {height:g} m at dx {self.dx:g} m needs about "
                             f"{n:.3g} particles; the limit is {MAX_PARTICLES} (raise dx)")
        # a whole number of spacings, so that the water reaches the far wall
        length = self.dx * max(1, int(length / self.dx + 0.5))
        self._tank = {"x0": float(x0), "x1": float(x0) + length, "height": height,
                      "left_wall": left_wall, "right_wall": right_wall}
        return self

    @property
    def length(self) -> float:
        """Length of the tank after rounding to whole spacings [m]."""
        if self._tank is None:
            raise ValueError("the scene has no tank yet")
        return self._tank["x1"] - self._tank["x0"]

    def solid(self, vertices: ArrayLike, name: str | None = None) -> Scene:
        """A solid structure (slope, dike, breakwater) given by its outline.

        Parameters
        ----------
        vertices : array_like
            The outline's (x, z) vertices [m], at least 3; edges on the bed are
            not exposed to the fluid.
        name : str, optional
            The name :meth:`force` and :meth:`runup` refer to; solidN by default.

        Returns
        -------
        Scene
            This scene.
        """
        what = f"solid {name}" if name else "solid"
        poly = _vertices(vertices, what)
        if poly.ndim != 2 or poly.shape[1] != 2 or len(poly) < 3:
            raise ValueError(f"{what} needs at least 3 (x, z) vertices")
        if not np.all(np.isfinite(poly)):
            raise ValueError(f"{what} has non-finite vertices")
        if abs(geometry.signed_area(poly)) < 1e-12:
            raise ValueError(f"{what} has zero area")
        self._solids.append({"poly": poly, "name": name or f"solid{len(self._solids)}"})
        return self

    def fill(self, level: float | None = None, x0: float | None = None,
             x1: float | None = None) -> Scene:
        """Fluid everywhere in the tank below a level, around any solids.

        Parameters
        ----------
        level : float, optional
            The water's surface [m]; the still-water level by default.
        x0, x1 : float, optional
            Fill only between these x [m]; the whole tank by default.

        Returns
        -------
        Scene
            This scene.
        """
        level = self.level if level is None else number("fill level", level)
        if level <= self.bed:
            raise ValueError(f"fill level {level:g} m must be above the bed z = {self.bed:g} m")
        x0 = None if x0 is None else number("fill x0", x0)
        x1 = None if x1 is None else number("fill x1", x1)
        self._fluids.append({"type": "fill", "level": level, "x0": x0, "x1": x1})
        return self

    def fluid_box(self, x0: float, z0: float, x1: float, z1: float) -> Scene:
        """A rectangle of fluid (a dam-break column, a pool).

        Parameters
        ----------
        x0, z0, x1, z1 : float
            Lower-left and upper-right corners [m].

        Returns
        -------
        Scene
            This scene.
        """
        x0, z0 = number("fluid box x0", x0), number("fluid box z0", z0)
        x1, z1 = number("fluid box x1", x1), number("fluid box z1", z1)
        if not (x1 > x0 and z1 > z0):
            raise ValueError(f"fluid box [{x0}, {x1}] x [{z0}, {z1}] must have positive size")
        self._fluids.append({"type": "box", "box": (float(x0), float(z0), float(x1), float(z1))})
        return self

    def fluid_polygon(self, vertices: ArrayLike) -> Scene:
        """A polygon of fluid.

        Parameters
        ----------
        vertices : array_like
            Its (x, z) vertices [m], at least 3.

        Returns
        -------
        Scene
            This scene.
        """
        poly = _vertices(vertices, "fluid polygon")
        if poly.ndim != 2 or poly.shape[1] != 2 or len(poly) < 3:
            raise ValueError("fluid polygon needs at least 3 (x, z) vertices")
        if not np.all(np.isfinite(poly)):
            raise ValueError("fluid polygon has non-finite vertices")
        self._fluids.append({"type": "polygon", "poly": poly})
        return self

    def _add_paddle(self, kind, wave, x, top, **kw):
        if self._tank is None:
            raise ValueError("define the tank before its paddle")
        x = self._tank["x0"] if x is None else number("paddle x", x)
        top = self._tank["height"] if top is None else positive("paddle height", top)
        p = Paddle(kind, x, self.bed, self.bed + top, self.depth, wave, g=self.g, **kw)
        self.paddles.append(p)
        return p

    def piston(self, wave: RegularWave | IrregularWave | FocusedWave | SolitaryWave | PaddleSeries | SurfaceSeries | None = None,
               x: float | None = None, top: float | None = None, absorbing: bool = False,
               gain: str = "exact", feedback_every: int = 1, drift_time: float | None = None,
               ramp_periods: float = 2.0, pump_back: str | None = None) -> Paddle:
        """A piston paddle.

        Parameters
        ----------
        wave : RegularWave, IrregularWave, FocusedWave, SolitaryWave, PaddleSeries or SurfaceSeries, optional
            What it makes; a paddle at rest by default.
        x : float, optional
            Its face [m]; the tank's left end by default.
        top : float, optional
            Its height above the bed [m]; the tank's by default.
        absorbing : bool
            Absorb the waves coming back (Eq. 26, from the elevation at its
            face).
        gain : {"exact", "long_wave", "broadband"}
            The absorption gain: Eq. 26's omega / C0 at the wave's (peak)
            frequency, sqrt(g / h), or a filter that follows omega / C0 over
            the signal's band (:class:`sphtank.wavemaker.BroadbandGain`).
        feedback_every : int
            Steps between feedback updates.
        drift_time : float, optional
            Time scale [s] of the correction that keeps the mean position near
            zero; 3 periods by default, 0 turns it off.
        ramp_periods : float
            The start-up ramp, in wave periods.
        pump_back : str, optional
            The name of an :meth:`overtopping` section: an absorbing piston
            then keeps the still level as a return pump would, its mean
            position following the volume that has crossed the section
            divided by the depth (the flume gets back at the paddle what it
            lost over the structure).

        Returns
        -------
        Paddle
            The paddle.
        """
        return self._add_paddle("piston", wave, x, top, absorbing=absorbing, gain=gain,
                                feedback_every=feedback_every, drift_time=drift_time,
                                ramp_periods=ramp_periods, pump_back=pump_back)

    def flap(self, wave: RegularWave | None = None, x: float | None = None,
             top: float | None = None, hinge_z: float | None = None,
             ramp_periods: float = 2.0) -> Paddle:
        """A flap paddle hinged at (x, hinge_z).

        Parameters
        ----------
        wave : RegularWave, optional
            What it makes; a paddle at rest by default.
        x : float, optional
            Its face at rest [m]; the tank's left end by default.
        top : float, optional
            Its height above the bed [m]; the tank's by default.
        hinge_z : float, optional
            Height of the hinge [m]; the bed by default.
        ramp_periods : float
            The start-up ramp, in wave periods.

        Returns
        -------
        Paddle
            The paddle.
        """
        return self._add_paddle("flap", wave, x, top, hinge_z=hinge_z,
                                ramp_periods=ramp_periods)

    def damping_zone(self, x_start: float, x_end: float, alpha: float = 2.0,
                     tau: float = 0.2) -> Scene:
        """A damping zone (Eq. 27) that takes the waves' energy out.

        Parameters
        ----------
        x_start : float
            Where damping starts [m].
        x_end : float
            Where the velocity is brought to zero [m] (on either side of
            x_start).
        alpha : float
            Eq. 27's strength.
        tau : float
            Relaxation time [s] of the rate form; 0 applies the paper's factor
            literally, once per step.

        Returns
        -------
        Scene
            This scene.
        """
        x_start = number("damping zone x_start", x_start)
        x_end = number("damping zone x_end", x_end)
        if x_start == x_end:
            raise ValueError(f"damping zone [{x_start}, {x_end}] must have non-zero length")
        tau = number("damping tau", tau, 0.0, 1e3)
        alpha = number("damping alpha", alpha, 0.0, 1e3)
        self.zones.append({"x_start": float(x_start), "x_end": float(x_end),
                           "alpha": float(alpha), "tau": float(tau)})
        return self

    def gauge(self, x: float, name: str | None = None) -> Scene:
        """A free-surface elevation gauge.

        Parameters
        ----------
        x : float
            Its position [m].
        name : str, optional
            Its gauges.csv column [m]; ``eta_x{x:.2f}`` by default.

        Returns
        -------
        Scene
            This scene.
        """
        x = number("gauge x", x)
        name = str(name) if name else f"eta_x{x:.2f}"
        _column_name("gauge", name)
        self.gauges.append({"x": x, "name": name})
        return self

    def probe(self, x: float, z: float) -> Scene:
        """A pressure and velocity probe in the water.

        Parameters
        ----------
        x, z : float
            Its position [m]; columns ``p_x{x:.2f}_z{z:.2f}`` [Pa], ``u_...``
            and ``w_...`` [m/s].

        Returns
        -------
        Scene
            This scene.
        """
        x, z = number("probe x", x), number("probe z", z)
        self.probes.append({"x": x, "z": z, "tag": f"x{x:.2f}_z{z:.2f}"})
        return self

    def overtopping(self, x: float, z_min: float | None = None, z_max: float | None = None,
                    name: str | None = None) -> Scene:
        """The water that crosses a vertical section, per metre of width.

        Parameters
        ----------
        x : float
            The section [m].
        z_min, z_max : float, optional
            Its extent [m]; the whole height by default.
        name : str, optional
            Columns ``{name}_volume`` [m3/m] (cumulative) and ``{name}_q``
            [m3/s/m] (mean discharge since the previous sample).

        Returns
        -------
        Scene
            This scene.
        """
        from .structures import Overtopping
        self.measures.append(Overtopping(x, z_min, z_max, name))
        return self

    def force(self, solid: str, about: tuple[float, float] | None = None,
              name: str | None = None) -> Scene:
        """The water's force and moment on a solid, per metre of width.

        Parameters
        ----------
        solid : str
            The solid's name (:meth:`solid`).
        about : (float, float), optional
            The moment's point [m]; the solid's lowest seaward vertex by default.
        name : str, optional
            Columns ``force_{name}_x``, ``force_{name}_z`` [N/m] and
            ``moment_{name}`` [N m/m], counter-clockwise positive.

        Returns
        -------
        Scene
            This scene.
        """
        from .structures import Force
        self.measures.append(Force(solid, about, name))
        return self

    def pressure_sensor(self, x: float, z: float, name: str | None = None) -> Scene:
        """The pressure on a wall face as a flush transducer reads it.

        Parameters
        ----------
        x, z : float
            A point on the face [m].
        name : str, optional
            Column ``pressure_{name}`` [Pa].

        Returns
        -------
        Scene
            This scene.
        """
        from .structures import PressureSensor
        self.measures.append(PressureSensor(x, z, name))
        return self

    def runup(self, solid: str, layer: float | None = None, name: str | None = None) -> Scene:
        """Run-up on a solid's face: the highest wet point above still water.

        Parameters
        ----------
        solid : str
            The solid's name (:meth:`solid`).
        layer : float, optional
            The face counts as wet where water lies within this distance of it
            [m] (a run-up wire above the slope); 2 dx by default.
        name : str, optional
            Column ``runup_{name}`` [m].

        Returns
        -------
        Scene
            This scene.
        """
        from .structures import Runup
        self.measures.append(Runup(solid, layer, name))
        return self

    def initial_velocity(self, fn: Callable) -> Scene:
        """The fluid's velocity at t = 0.

        Parameters
        ----------
        fn : callable
            fn(x, z) -> (u, w), on arrays [m] -> [m/s].

        Returns
        -------
        Scene
            This scene.
        """
        if not callable(fn):
            raise ValueError(f"initial_velocity {fn!r} must be a function of (x, z)")
        self._velocity = fn
        return self

    def sampler(self, column: str, fn: Callable) -> Scene:
        """A quantity of your own, recorded at every gauge sample.

        Parameters
        ----------
        column : str
            Its gauges.csv column, with its unit (``"x_front [m]"``).
        fn : callable
            fn(sim) -> float, given the :class:`Simulation`.

        Returns
        -------
        Scene
            This scene.
        """
        self.samplers.append((column, fn))
        return self

    def physics(self, **options) -> Scene:
        """Sets physics options; docs/guide.md lists them with their accuracy and cost.

        Parameters
        ----------
        **options
            kernel ("wendland", "cubic"), coefh, viscosity ("laminar",
            "artificial"), alpha, nu, sps, xsph, delta, filter ("mls",
            "shepard", "none"), filter_period, dt ("cfl" or a fixed step [s]),
            cfl, coefsound ("auto" or a number), boundary ("extrapolated",
            "dynamic"), integrator ("predictor_corrector", "verlet": one
            force pass per step instead of two), no_penetration;
            DEFAULT_PHYSICS holds the defaults.

        Returns
        -------
        Scene
            This scene.
        """
        for key, value in options.items():
            if key not in DEFAULT_PHYSICS:
                raise ValueError(f"unknown physics option {key!r}; options are "
                                 f"{', '.join(DEFAULT_PHYSICS)}")
            if key in _CHOICES and value not in _CHOICES[key]:
                raise ValueError(f"{key} {value!r} must be one of {', '.join(_CHOICES[key])}")
            if key in _NUMERIC and not (key == "coefsound" and value == "auto") and \
                    not (key == "dt" and value == "cfl"):
                value = number(key, value, *_NUMERIC[key])
            if key == "filter_period":
                value = integer("filter_period", value, 1, 10**6)
            if key in ("sps", "xsph", "no_penetration") and not isinstance(value, bool):
                raise ValueError(f"{key} {value!r} must be True or False")
            self.options[key] = value
        return self

    # --- building -----------------------------------------------------------
    def _fluid_points(self, tank, solids):
        dx, origin = self.dx, (tank["x0"], self.bed)
        pts = []
        for f in self._fluids:
            if f["type"] == "fill":
                x0 = tank["x0"] if f["x0"] is None else max(f["x0"], tank["x0"])
                x1 = tank["x1"] if f["x1"] is None else min(f["x1"], tank["x1"])
                if f["level"] > self.bed + tank["height"]:
                    raise ValueError(f"fill level {f['level']:g} m is above the tank top "
                                     f"{self.bed + tank['height']:g} m")
                p = geometry.lattice(x0, self.bed, x1, f["level"], dx, origin)
                for s in solids:
                    keep = ~geometry.inside_polygon(p, s["poly"]) & \
                        (geometry.distance_to_polygon(p, s["poly"]) >= 0.45 * dx)
                    p = p[keep]
            else:
                if f["type"] == "box":
                    x0, z0, x1, z1 = f["box"]
                    what = f"fluid box [{x0:g}, {x1:g}] x [{z0:g}, {z1:g}]"
                else:
                    poly = f["poly"]
                    x0, z0 = poly.min(axis=0)
                    x1, z1 = poly.max(axis=0)
                    what = "fluid polygon"
                # checked on the bounds, before a lattice of that size is made
                top = self.bed + tank["height"]
                if x0 < tank["x0"] - 0.5 * dx or x1 > tank["x1"] + 0.5 * dx or \
                        z0 < self.bed - 0.5 * dx or z1 > top + 0.5 * dx:
                    raise ValueError(f"{what} reaches outside the tank [{tank['x0']:g}, "
                                     f"{tank['x1']:g}] x [{self.bed:g}, {top:g}]")
                p = geometry.lattice(x0, z0, x1, z1, dx, origin)
                if f["type"] == "polygon":
                    p = p[geometry.inside_polygon(p, poly)]
                for s in solids:
                    bad = geometry.inside_polygon(p, s["poly"]) | \
                        (geometry.distance_to_polygon(p, s["poly"]) < 0.45 * dx)
                    if np.any(bad):
                        raise ValueError(f"{what} overlaps solid '{s['name']}' at "
                                         f"{int(bad.sum())} lattice points")
            pts.append(p)
        pts = np.vstack(pts) if pts else np.zeros((0, 2))
        return geometry.dedup(pts, 0.5 * dx)

    def _boundary_points(self, tank):
        dx = self.dx
        x0, x1, top = tank["x0"], tank["x1"], self.bed + tank["height"]
        behind = max([dx] + [4.0 * p.stroke + 0.1 * self.depth for p in self.paddles
                             if abs(p.x - x0) < 1e-9])
        # the bed behind a piston grows with its stroke: checked before it is made
        n_bed = (x1 - x0 + behind) / dx * self.wall_layers
        if n_bed > MAX_PARTICLES:
            raise ValueError(f"the paddle's stroke ({behind / 4:.3g} m) needs a bed of "
                             f"{n_bed:.3g} particles behind the paddle at dx {dx:g} m; the "
                             f"limit is {MAX_PARTICLES} (is the wave right?)")
        # bed ends on lattice lines so that its first layer continues the lattice
        left = x0 - dx * math.ceil((behind + self.wall_layers * dx) / dx)
        right = x1 + 2.0 * dx
        nl = self.wall_layers
        pts = [geometry.layers((left, self.bed), (right, self.bed), (0.0, 1.0), dx, nl)]
        labels = [np.full(len(pts[0]), -1)]  # the solid each point belongs to
        paddle_at_left = any(abs(p.x - x0) < 1e-9 for p in self.paddles)
        if tank["left_wall"] and not paddle_at_left:
            pts.append(geometry.layers((x0, self.bed), (x0, top), (1.0, 0.0), dx, nl))
            labels.append(np.full(len(pts[-1]), -1))
        if tank["right_wall"]:
            pts.append(geometry.layers((x1, self.bed), (x1, top), (-1.0, 0.0), dx, nl))
            labels.append(np.full(len(pts[-1]), -1))
        for si, s in enumerate(self._solids):
            poly = s["poly"]
            edges = list(zip(poly, np.roll(poly, -1, axis=0)))
            normals = geometry.outward_normals(poly)
            on_bed = [max(a[1], b[1]) <= self.bed + 1e-9 for a, b in edges]
            faces = [geometry.layers(a, b, n, dx, nl)
                     for (a, b), n, bed in zip(edges, normals, on_bed) if not bed]
            if not faces:
                continue  # wholly on or under the bed
            faces.append(self._corner_layers(poly, normals, on_bed, np.vstack(faces)))
            pts += faces
            labels += [np.full(len(f), si) for f in faces]
        kept, index = geometry.dedup(np.vstack(pts), 0.5 * dx, return_index=True)
        return kept, np.concatenate(labels)[index]

    def _corner_layers(self, poly, normals, on_bed, faces):
        """Wall particles behind the inside corners of a solid's faces (a
        crest's drop onto a plateau). Each face's layers stop at its ends, so
        the corner's diagonal had none, and water was pushed in there. One
        face's layers carry on past the corner, a wall thickness into the
        solid, on the face's own lattice; where that meets the other face's
        staggered layers, a point nearer than 0.7 dx to one of them is left
        out (the lattices' own neighbours are dx apart)."""
        dx, nl = self.dx, self.wall_layers
        n_v = len(poly)
        out = [np.zeros((0, 2))]
        for i in geometry.reflex_vertices(poly):
            # the face leaving the corner, or the one arriving if that is the bed
            k = i if not on_bed[i] else (i - 1) % n_v
            if on_bed[k]:
                continue
            a, b, v = poly[k], poly[(k + 1) % n_v], poly[i]
            step = nl * dx * (b - a) / float(np.hypot(*(b - a)))
            ends = (v - step, v) if k == i else (v, v + step)
            ext = geometry.layers(*ends, normals[k], dx, nl)
            gap = np.hypot(*(ext[:, None, :] - faces[None, :, :]).transpose(2, 0, 1))
            keep = geometry.inside_polygon(ext, poly) & \
                (geometry.distance_to_polygon(ext, poly) > 0.45 * dx) & \
                (gap.min(axis=1) > 0.7 * dx)
            out.append(ext[keep])
        return np.vstack(out)

    def build(self) -> Built:
        """Checks the scene and places its particles.

        Returns
        -------
        Built
            The particles and everything :class:`Runner` needs.

        Raises
        ------
        ValueError
            Naming the bad input.
        """
        dx = self.dx
        if self._tank is None:
            raise ValueError("the scene has no tank: call scene.tank(length, height)")
        if self.depth / self.dx_requested < MIN_PARTICLES_DEPTH - 0.5:
            raise ValueError(
                f"dx {self.dx_requested:g} m puts {self.depth / self.dx_requested:.1f} "
                f"particles across the depth {self.depth:g} m; at least "
                f"{MIN_PARTICLES_DEPTH} are needed (dx <= "
                f"{self.depth / MIN_PARTICLES_DEPTH:.4g} m)")
        if not self._fluids:
            raise ValueError("the scene has no fluid: call scene.fill() or scene.fluid_box()")
        tank = self._tank
        fluid = self._fluid_points(tank, self._solids)
        if len(fluid) == 0:
            raise ValueError("the fluid regions contain no lattice point at this dx")
        bound, solid_of = self._boundary_points(tank)
        # moving bodies
        bodies, moving, body_of = [], [], []
        for i, p in enumerate(self.paddles):
            if not (tank["x0"] - 1e-9 <= p.x < tank["x1"]):
                raise ValueError(f"paddle at x = {p.x:g} is outside the tank "
                                 f"[{tank['x0']:g}, {tank['x1']:g}]")
            pts = geometry.layers((p.x, self.bed), (p.x, p.top), (1.0, 0.0), dx,
                                  self.wall_layers)
            p.body = i
            bodies.append((p.x, p.hinge_z if p.kind == "flap" else self.bed))
            moving.append(pts)
            body_of.append(np.full(len(pts), i, dtype=np.int32))
            fluid = fluid[fluid[:, 0] > p.x]  # no water behind a paddle
        moving = np.vstack(moving) if moving else np.zeros((0, 2))
        u = np.zeros(len(fluid) + len(bound) + len(moving))
        w = np.zeros_like(u)
        if self._velocity is not None:
            fu, fw = self._velocity(fluid[:, 0], fluid[:, 1])
            u[:len(fluid)] = fu
            w[:len(fluid)] = fw
        xs = np.concatenate([fluid[:, 0], bound[:, 0], moving[:, 0]])
        zs = np.concatenate([fluid[:, 1], bound[:, 1], moving[:, 1]])
        kind = np.concatenate([np.full(len(fluid), FLUID), np.full(len(bound), BOUNDARY),
                               np.full(len(moving), MOVING)]).astype(np.int32)
        body = np.concatenate([np.full(len(fluid) + len(bound), -1, dtype=np.int32)] +
                              body_of).astype(np.int32)
        for gauge in self.gauges:
            if not (tank["x0"] < gauge["x"] < tank["x1"]):
                raise ValueError(f"gauge at x = {gauge['x']:g} is outside the tank "
                                 f"({tank['x0']:g}, {tank['x1']:g})")
        for pr in self.probes:
            if not (tank["x0"] < pr["x"] < tank["x1"] and self.bed < pr["z"] <
                    self.bed + tank["height"]):
                raise ValueError(f"probe at ({pr['x']:g}, {pr['z']:g}) is outside the tank")
            for sol in self._solids:
                if geometry.inside_polygon(np.array([[pr["x"], pr["z"]]]), sol["poly"])[0]:
                    raise ValueError(f"probe at ({pr['x']:g}, {pr['z']:g}) is inside solid "
                                     f"'{sol['name']}': it would record nothing")
        for zn in self.zones:
            lo, hi = sorted((zn["x_start"], zn["x_end"]))
            if hi <= tank["x0"] or lo >= tank["x1"]:
                raise ValueError(f"damping zone [{zn['x_start']:g}, {zn['x_end']:g}] lies "
                                 f"outside the tank [{tank['x0']:g}, {tank['x1']:g}]")
        flows = sound.expected_flows(self, tank, fluid, u[:len(fluid)], w[:len(fluid)])
        if self.options["coefsound"] == "auto":
            coefsound, why = sound.choose(self, flows)
        else:
            coefsound, why = float(self.options["coefsound"]), "set by the scene"
        top = self.bed + tank["height"]
        zmax = self.domain_top if self.domain_top is not None else top + 0.5 * tank["height"]
        margin = 4.0 * dx
        config = self._config(xs.min() - margin - 4.0 * max([0.0] + [p.stroke for p in self.paddles]),
                              xs.max() + margin, zs.min() - margin, max(zmax, zs.max() + margin))
        config["coefsound"] = coefsound
        make_config(config)  # the library's own range checks, before anything runs
        # particle ids are the order of adding: fluid, then walls, then paddles
        ids = {s["name"]: (len(fluid) + np.nonzero(solid_of == i)[0]).astype(np.int32)
               for i, s in enumerate(self._solids)}
        for m in self.measures:
            m.check(self, ids)
        from .structures import Overtopping
        sections = [m.name for m in self.measures if isinstance(m, Overtopping)]
        for p in self.paddles:
            if p.pump_back is not None and p.pump_back not in sections:
                raise ValueError(f"pump_back {p.pump_back!r} names no overtopping section; "
                                 f"sections: {', '.join(sections) or 'none'}")
        names = [g["name"] for g in self.gauges] + [c for c, _ in self.samplers] + \
            [c.split(" [")[0] for m in self.measures for c in m.columns]
        dup = sorted({c for c in names if names.count(c) > 1})
        if dup:
            raise ValueError(f"two gauges or measures share the column name "
                             f"{dup[0]!r}: give one a name=")
        guard = self.options["no_penetration"]
        outlines = self._outlines(tank) if guard else []
        # each paddle's outline covers its particle layers and moves with it
        body_outlines = [(p.body, np.array([(p.x - self.wall_layers * dx, self.bed),
                                            (p.x, self.bed), (p.x, p.top),
                                            (p.x - self.wall_layers * dx, p.top)]))
                         for p in self.paddles] if guard else []
        return Built(x=xs, z=zs, u=u, w=w, kind=kind, body=body, bodies=bodies,
                     measures=self.measures, solid_ids=ids, outlines=outlines,
                     body_outlines=body_outlines,
                     sound={"coefsound": coefsound, "reason": why,
                            "expected_flows": [{"m_per_s": v, "flow": f} for v, f in flows]},
                     paddles=self.paddles, samplers=self.samplers,
                     zones=self.zones, gauges=self.gauges, probes=self.probes, config=config,
                     level=self.level, scene=self.describe())

    def _outlines(self, tank):
        """The solids the fluid may not enter: the tank (bed and walls; behind
        a paddle at the tank's start, a wall at the end of the bed behind it)
        as one outline, and every solid(). The tank's outline reaches far
        behind its inner faces: a particle found deep in it is put back
        through the nearest edge, which must then be a face the water
        touches. Outlines as thin as the wall layers had outer and inner
        edges close together at the corners, and particles were put back
        out through the far side of a wall or the bed."""
        dx, nl = self.dx, self.wall_layers
        x0, x1, top = tank["x0"], tank["x1"], self.bed + tank["height"]
        behind = max([dx] + [4.0 * p.stroke + 0.1 * self.depth for p in self.paddles])
        thick = (nl + 1) * dx
        deep = 10.0 * thick
        lo = self.bed - deep
        if any(abs(p.x - x0) < 1e-9 for p in self.paddles):
            # water that splashes over the paddle stays behind it, on the bed
            left = x0 - behind - thick
            pts = [(left - deep, top), (left, top), (left, self.bed)]
        elif tank["left_wall"]:
            pts = [(x0 - deep, top), (x0, top), (x0, self.bed)]
        else:
            pts = [(x0 - behind - thick, self.bed)]
        if tank["right_wall"]:
            pts += [(x1, self.bed), (x1, top), (x1 + deep, top)]
        else:
            pts += [(x1 + thick, self.bed)]
        pts += [(pts[-1][0], lo), (pts[0][0], lo)]
        return [np.array(pts)] + [s["poly"] for s in self._solids]

    def _config(self, xmin, xmax, zmin, zmax):
        o = self.options
        cfg = {"dx": self.dx, "coefh": o["coefh"], "kernel": o["kernel"], "g": self.g,
               "depth": self.depth, "coefsound": o["coefsound"], "viscosity": o["viscosity"],
               "alpha": o["alpha"], "nu": o["nu"], "sps": bool(o["sps"]),
               "xsph": bool(o["xsph"]), "delta": o["delta"], "filter": o["filter"],
               "filter_period": int(o["filter_period"]), "cfl": o["cfl"],
               "boundary": o["boundary"], "integrator": o["integrator"],
               "xmin": xmin, "xmax": xmax, "zmin": zmin, "zmax": zmax}
        if o["dt"] == "cfl":
            cfg["dt_mode"] = "cfl"
        else:
            cfg["dt_mode"] = "fixed"
            cfg["dt"] = float(o["dt"])
        return cfg

    def preview(self, out_dir: str) -> str:
        """Writes the initial particles and a picture of the layout, without running.

        Parameters
        ----------
        out_dir : str
            Gets preview.pvd and preview.png (gauges, probes, damping zones,
            solids and the paddles' stroke marked).

        Returns
        -------
        str
            The PNG's path.
        """
        from . import preview
        return preview.write(self.build(), out_dir)

    def describe(self) -> dict:
        """The scene as run.json records it."""
        return {
            "name": self.name, "dx_m": self.dx, "dx_requested_m": self.dx_requested,
            "depth_m": self.depth, "bed_m": self.bed,
            "g": self.g, "tank": self._tank,
            "solids": [{"name": s["name"], "vertices": s["poly"].tolist()} for s in self._solids],
            "fluids": [{k: (v.tolist() if hasattr(v, "tolist") else v) for k, v in f.items()}
                       for f in self._fluids],
            "paddles": [p.describe() for p in self.paddles], "damping_zones": self.zones,
            "gauges": self.gauges, "probes": self.probes, "physics": self.options,
            "measures": [m.describe() for m in self.measures],
        }
