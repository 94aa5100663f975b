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
import math

import numpy as np

from . import geometry, sound
from .validate import integer, number, positive
from .sim import BOUNDARY, FLUID, MOVING, make_config, wall_layers as layers_needed
from .wavemaker import Paddle

#: Physics options of a scene and their defaults: the reference paper's model
#: (Wendland, laminar + SPS, MLS every 30 steps), with h = 1.98 dx (coefh 1.4;
#: narrower kernels damp waves, docs/numerics.md section 7), a CFL 0.15 time
#: step (fixed dt 5e-5 s is the paper's; pass dt=5e-5) and extrapolated walls
#: (boundary="dynamic" is the paper's dynamic boundary particles). With
#: no_penetration the tank and the solids are also given to libsph as
#: outlines, and a particle pushed into one is put back (solids.h).
#: coefsound "auto" follows from the fastest flow the scene is expected to
#: make (sound.py); a number fixes it.
DEFAULT_PHYSICS = {
    "kernel": "wendland", "coefh": 1.4, "viscosity": "laminar", "alpha": 0.01,
    "nu": 1e-6, "sps": True, "xsph": False, "delta": 0.0, "filter": "mls",
    "filter_period": 30, "dt": "cfl", "cfl": 0.15, "coefsound": "auto",
    "boundary": "extrapolated", "no_penetration": True,
}
_CHOICES = {"kernel": ("wendland", "cubic"), "viscosity": ("laminar", "artificial"),
            "filter": ("mls", "shepard", "none"), "boundary": ("dynamic", "extrapolated")}
MIN_PARTICLES_DEPTH = 4
#: Larger scenes are refused before any memory is taken (~340 B per particle).
MAX_PARTICLES = 20_000_000
_NUMERIC = {"coefh": (0.5, 3.0), "alpha": (0.0, 10.0), "nu": (0.0, 1.0), "delta": (0.0, 1.0),
            "cfl": (1e-3, 1.0), "coefsound": (1.0, 1000.0)}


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
    def __init__(self, dx, depth, g=9.81, bed=0.0, name="scene", wall_layers=None):
        """dx is rounded to the nearest spacing that fits the depth a whole
        number of times, so that the lattice fills the water exactly (e.g.
        0.008 m in 0.45 m becomes 0.45 / 56 = 0.0080357 m). Walls get as many
        boundary layers as the kernel reaches into (`wall_layers`, by default
        from coefh: 2 at coefh 1, 4 at coefh 1.5); fewer are refused."""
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
    def wall_layers(self):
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
    def tank(self, length, height, x0=0.0, left_wall=True, right_wall=True):
        """Bed from x0 to x0 + length with vertical walls of the given height
        (a paddle at x0 replaces the left wall). The length is rounded to a
        whole number of spacings."""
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
    def length(self):
        """Length of the tank after rounding to whole spacings [m]."""
        if self._tank is None:
            raise ValueError("the scene has no tank yet")
        return self._tank["x1"] - self._tank["x0"]

    def solid(self, vertices, name=None):
        """A solid structure (slope, dike, breakwater) given by its outline;
        edges on the bed are not exposed to the fluid."""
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

    def fill(self, level=None, x0=None, x1=None):
        """Fluid everywhere in the tank below level (default: still-water
        level), around any solids."""
        level = self.level if level is None else number("fill level", level)
        if level <= self.bed:
            raise ValueError(f"fill level {level:g} m must be above the bed z = {self.bed:g} m")
        x0 = None if x0 is None else number("fill x0", x0)
        x1 = None if x1 is None else number("fill x1", x1)
        self._fluids.append({"type": "fill", "level": level, "x0": x0, "x1": x1})
        return self

    def fluid_box(self, x0, z0, x1, z1):
        x0, z0 = number("fluid box x0", x0), number("fluid box z0", z0)
        x1, z1 = number("fluid box x1", x1), number("fluid box z1", z1)
        if not (x1 > x0 and z1 > z0):
            raise ValueError(f"fluid box [{x0}, {x1}] x [{z0}, {z1}] must have positive size")
        self._fluids.append({"type": "box", "box": (float(x0), float(z0), float(x1), float(z1))})
        return self

    def fluid_polygon(self, vertices):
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

    def piston(self, wave=None, x=None, top=None, **kw):
        """A piston paddle at x (default: the tank's left end). Keywords:
        absorbing, gain, feedback_every, drift_time, ramp_periods."""
        return self._add_paddle("piston", wave, x, top, **kw)

    def flap(self, wave=None, x=None, top=None, hinge_z=None, **kw):
        """A flap paddle hinged at (x, hinge_z) (default: on the bed)."""
        return self._add_paddle("flap", wave, x, top, hinge_z=hinge_z, **kw)

    def damping_zone(self, x_start, x_end, alpha=2.0, tau=0.2):
        """Eq. 27 zone from x_start (no damping) to x_end (velocity zero);
        tau is the relaxation time of the rate form (see libsph damping.h);
        tau=0 applies the paper's factor literally, once per step."""
        x_start = number("damping zone x_start", x_start)
        x_end = number("damping zone x_end", x_end)
        if x_start == x_end:
            raise ValueError(f"damping zone [{x_start}, {x_end}] must have non-zero length")
        tau = number("damping tau", tau, 0.0, 1e3)
        alpha = number("damping alpha", alpha, 0.0, 1e3)
        self.zones.append({"x_start": float(x_start), "x_end": float(x_end),
                           "alpha": float(alpha), "tau": float(tau)})
        return self

    def gauge(self, x, name=None):
        """Free-surface elevation gauge at x (column eta_x{x:.2f} [m])."""
        x = number("gauge x", x)
        name = str(name) if name else f"eta_x{x:.2f}"
        _column_name("gauge", name)
        self.gauges.append({"x": x, "name": name})
        return self

    def probe(self, x, z):
        """Pressure and velocity probe at (x, z)."""
        x, z = number("probe x", x), number("probe z", z)
        self.probes.append({"x": x, "z": z, "tag": f"x{x:.2f}_z{z:.2f}"})
        return self

    def overtopping(self, x, z_min=None, z_max=None, name=None):
        """Volume of water that crosses the vertical section at x between
        z_min and z_max (default: the whole height) per metre of width:
        columns `{name}_volume [m3/m]` (cumulative) and `{name}_q [m3/s/m]`
        (mean discharge since the previous sample)."""
        from .structures import Overtopping
        self.measures.append(Overtopping(x, z_min, z_max, name))
        return self

    def force(self, solid, about=None, name=None):
        """Horizontal and vertical force per metre [N/m] of the water's
        pressure on the solid of that name, and its moment about the point
        `about` (default the solid's lowest seaward vertex) [N m/m],
        counter-clockwise positive: columns `force_{name}_x`, `_z`,
        `moment_{name}`."""
        from .structures import Force
        self.measures.append(Force(solid, about, name))
        return self

    def pressure_sensor(self, x, z, name=None):
        """Pressure on a wall face at (x, z) as a flush transducer reads it
        [Pa]: column `pressure_{name}`."""
        from .structures import PressureSensor
        self.measures.append(PressureSensor(x, z, name))
        return self

    def runup(self, solid, layer=None, name=None):
        """Run-up on a solid's face: the highest point where the water lies
        within `layer` of the face (default 2 dx, like a run-up wire 2 dx
        above a slope), above the still-water level [m]: column
        `runup_{name}`."""
        from .structures import Runup
        self.measures.append(Runup(solid, layer, name))
        return self

    def initial_velocity(self, fn):
        """fn(x, z) -> (u, w) arrays: the fluid's velocity at t = 0."""
        if not callable(fn):
            raise ValueError(f"initial_velocity {fn!r} must be a function of (x, z)")
        self._velocity = fn
        return self

    def sampler(self, column, fn):
        """Records fn(sim) into the gauge table under column (with its unit,
        e.g. "x_front [m]") at every gauge sample."""
        self.samplers.append((column, fn))
        return self

    def physics(self, **options):
        """Physics options (see DEFAULT_PHYSICS); dt is "cfl" or a fixed step."""
        for key, value in options.items():
            if key not in DEFAULT_PHYSICS:
                raise ValueError(f"unknown physics option {key!r}; options are "
                                 f"{', '.join(DEFAULT_PHYSICS)}")
            if key in _CHOICES and value not in _CHOICES[key]:
                raise ValueError(f"{key} {value!r} must be one of {', '.join(_CHOICES[key])}")
            if key == "dt" and value != "cfl":
                positive("dt", value, hi=1.0)
            if key in _NUMERIC and not (key == "coefsound" and value == "auto"):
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
            for (a, b), n in zip(zip(poly, np.roll(poly, -1, axis=0)),
                                 geometry.outward_normals(poly)):
                if max(a[1], b[1]) <= self.bed + 1e-9:
                    continue  # lies on the bed
                pts.append(geometry.layers(a, b, n, dx, nl))
                labels.append(np.full(len(pts[-1]), si))
        kept, index = geometry.dedup(np.vstack(pts), 0.5 * dx, return_index=True)
        return kept, np.concatenate(labels)[index]

    def build(self):
        """Checks the scene and places its particles; raises ValueError with a
        message naming the bad input."""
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
        if self.options["coefsound"] == "auto":
            coefsound, why = sound.choose(self, tank, fluid, u[:len(fluid)], w[:len(fluid)])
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
        names = [g["name"] for g in self.gauges] + [c for c, _ in self.samplers] + \
            [c.split(" [")[0] for m in self.measures for c in m.columns]
        dup = sorted({c for c in names if names.count(c) > 1})
        if dup:
            raise ValueError(f"two gauges or measures share the column name "
                             f"{dup[0]!r}: give one a name=")
        outlines = self._outlines(tank) if self.options["no_penetration"] else []
        return Built(x=xs, z=zs, u=u, w=w, kind=kind, body=body, bodies=bodies,
                     measures=self.measures, solid_ids=ids, outlines=outlines,
                     sound={"coefsound": coefsound, "reason": why},
                     paddles=self.paddles, samplers=self.samplers,
                     zones=self.zones, gauges=self.gauges, probes=self.probes, config=config,
                     level=self.level, scene=self.describe())

    def _outlines(self, tank):
        """The solids the fluid may not enter: the bed, the tank's walls (as
        thick as their layers; behind a paddle at the tank's start, a wall at
        the end of the bed behind it) and every solid()."""
        dx, nl = self.dx, self.wall_layers
        x0, x1, top = tank["x0"], tank["x1"], self.bed + tank["height"]
        behind = max([dx] + [4.0 * p.stroke + 0.1 * self.depth for p in self.paddles])
        lo, thick = self.bed - (nl + 1) * dx, (nl + 1) * dx
        left, right = x0 - behind - thick, x1 + thick

        def box(xa, za, xb, zb):
            return np.array([(xa, za), (xb, za), (xb, zb), (xa, zb)])
        out = [box(left, lo, right, self.bed)]
        if any(abs(p.x - x0) < 1e-9 for p in self.paddles):
            # water that splashes over the paddle stays behind it, on the bed
            out.append(box(left - thick, lo, left, top))
        elif tank["left_wall"]:
            out.append(box(x0 - thick, lo, x0, top))
        if tank["right_wall"]:
            out.append(box(x1, lo, x1 + thick, top))
        return out + [s["poly"] for s in self._solids]

    def _config(self, xmin, xmax, zmin, zmax):
        o = self.options
        cfg = {"dx": self.dx, "coefh": o["coefh"], "kernel": o["kernel"], "g": self.g,
               "depth": self.depth, "coefsound": o["coefsound"], "viscosity": o["viscosity"],
               "alpha": o["alpha"], "nu": o["nu"], "sps": bool(o["sps"]),
               "xsph": bool(o["xsph"]), "delta": o["delta"], "filter": o["filter"],
               "filter_period": int(o["filter_period"]), "cfl": o["cfl"],
               "boundary": o["boundary"],
               "xmin": xmin, "xmax": xmax, "zmin": zmin, "zmax": zmax}
        if o["dt"] == "cfl":
            cfg["dt_mode"] = "cfl"
        else:
            cfg["dt_mode"] = "fixed"
            cfg["dt"] = float(o["dt"])
        return cfg

    def preview(self, out_dir):
        """Writes the initial particles (preview.pvd) and a picture of the
        layout (preview.png: gauges, probes, damping zones, solids, the
        paddles' stroke) into out_dir without running; returns the PNG's
        path."""
        from . import preview
        return preview.write(self.build(), out_dir)

    def describe(self):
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
