"""Measurements on structures, recorded with the gauges: overtopping through
a section (libsph accumulates it every step), the water's force and moment
on a solid, the pressure on a wall face (both from libsph's measures.h) and
the run-up on a slope. Each is attached to the simulation when a run starts
or resumes, samples its columns into gauges.csv, and keeps in the checkpoint
what it needs to go on."""
import math

import numpy as np

from . import geometry
from .validate import number, positive


def _tag(x):
    return f"{x:.2f}"


class Overtopping:
    def __init__(self, x, z_min, z_max, name):
        self.x = number("overtopping x", x)
        self.z_min = None if z_min is None else number("overtopping z_min", z_min)
        self.z_max = None if z_max is None else number("overtopping z_max", z_max)
        if self.z_min is not None and self.z_max is not None and not self.z_max > self.z_min:
            raise ValueError(f"overtopping z range [{z_min}, {z_max}] must be increasing")
        self.name = str(name) if name else f"overtopping_x{_tag(self.x)}"
        self.columns = [f"{self.name}_volume [m3/m]", f"{self.name}_q [m3/s/m]"]

    def check(self, scene, ids):
        t = scene._tank
        if not (t["x0"] < self.x < t["x1"]):
            raise ValueError(f"overtopping section x = {self.x:g} is outside the tank "
                             f"({t['x0']:g}, {t['x1']:g})")

    def attach(self, sim, built, state):
        c = built.config
        zmin = c["zmin"] if self.z_min is None else self.z_min
        zmax = c["zmax"] if self.z_max is None else self.z_max
        v0 = state["volume"] if state else 0.0
        self.handle = sim.add_section(self.x, zmin, zmax, v0)
        self.last = state["last"] if state else (sim.time, v0)

    def sample(self, sim):
        v = sim.section_volume(self.handle)
        t0, v0 = self.last
        q = (v - v0) / (sim.time - t0) if sim.time > t0 else 0.0
        self.last = (sim.time, v)
        return [v, q]

    def state(self, sim):
        return {"volume": sim.section_volume(self.handle), "last": list(self.last)}

    def describe(self):
        return {"type": "overtopping", "x": self.x, "z_min": self.z_min, "z_max": self.z_max,
                "name": self.name}


class Force:
    def __init__(self, solid, about, name):
        self.solid = str(solid)
        self.about = None if about is None else tuple(number("moment point", v) for v in about)
        self.name = str(name) if name else self.solid
        self.columns = [f"force_{self.name}_x [N/m]", f"force_{self.name}_z [N/m]",
                        f"moment_{self.name} [N m/m]"]

    def check(self, scene, ids):
        if self.solid not in ids:
            raise ValueError(f"force: no solid named {self.solid!r}; solids are "
                             f"{', '.join(ids) or 'none'}")
        if len(ids[self.solid]) == 0:
            raise ValueError(f"force: solid {self.solid!r} has no wall particles exposed to "
                             "the water")
        if self.about is None:
            poly = next(s["poly"] for s in scene._solids if s["name"] == self.solid)
            low = poly[poly[:, 1] == poly[:, 1].min()]
            self.about = (float(low[:, 0].min()), float(low[0, 1]))

    def attach(self, sim, built, state):
        self.handle = sim.add_group(built.solid_ids[self.solid])

    def sample(self, sim):
        return list(sim.force(self.handle, *self.about))

    def state(self, sim):
        return {}

    def describe(self):
        return {"type": "force", "solid": self.solid, "moment_about": self.about,
                "name": self.name, "method": "reaction of Eq. 8's pressure pair terms"}


class PressureSensor:
    def __init__(self, x, z, name):
        self.x, self.z = number("pressure sensor x", x), number("pressure sensor z", z)
        self.name = str(name) if name else f"x{_tag(self.x)}_z{_tag(self.z)}"
        self.columns = [f"pressure_{self.name} [Pa]"]

    def check(self, scene, ids):
        t = scene._tank
        if not (t["x0"] <= self.x <= t["x1"] and scene.bed <= self.z):
            raise ValueError(f"pressure sensor at ({self.x:g}, {self.z:g}) is outside the tank")

    def attach(self, sim, built, state):
        pass

    def sample(self, sim):
        from ._lib import SphNoFluidError
        try:
            return [sim.wall_pressure(self.x, self.z)]
        except SphNoFluidError:
            return [0.0]  # a dry transducer reads the atmosphere

    def state(self, sim):
        return {}

    def describe(self):
        return {"type": "pressure_sensor", "x": self.x, "z": self.z, "name": self.name}


class Runup:
    def __init__(self, solid, layer, name):
        self.solid = str(solid)
        self.layer = None if layer is None else positive("runup layer", layer)
        self.name = str(name) if name else self.solid
        self.columns = [f"runup_{self.name} [m]"]

    def check(self, scene, ids):
        match = [s for s in scene._solids if s["name"] == self.solid]
        if not match:
            raise ValueError(f"runup: no solid named {self.solid!r}")
        self.poly = match[0]["poly"]
        self.level = scene.level
        if self.layer is None:
            self.layer = 2.0 * scene.dx

    def attach(self, sim, built, state):
        pass

    def sample(self, sim):
        p = sim.particles
        n = p.n_active
        fluid = (p.kind[:n] == 0) & (p.z[:n] > self.level - 0.5 * self.layer)
        pts = np.column_stack([p.x[:n][fluid], p.z[:n][fluid]])
        if len(pts) == 0:
            return [math.nan]
        near = geometry.distance_to_polygon(pts, self.poly) <= self.layer
        return [float(pts[near, 1].max() - self.level) if np.any(near) else 0.0]

    def state(self, sim):
        return {}

    def describe(self):
        return {"type": "runup", "solid": self.solid, "wet_layer_m": self.layer,
                "name": self.name}
