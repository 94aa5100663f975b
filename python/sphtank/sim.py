"""Thin object wrapper of an ``sph_sim`` handle with zero-copy numpy views of
the particle arrays that libsph owns."""
from __future__ import annotations

import weakref
from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike

from ._lib import check, ffi, lib

FLUID, BOUNDARY, MOVING, EXCLUDED = (lib.SPH_FLUID, lib.SPH_BOUNDARY, lib.SPH_MOVING,
                                     lib.SPH_EXCLUDED)
CONFIG_FIELDS = tuple(name for name, _ in ffi.typeof("sph_config").fields)

#: The names of the sph_config enums, as the Python API spells them.
ENUMS = {
    "kernel": {"wendland": lib.SPH_KERNEL_WENDLAND, "cubic": lib.SPH_KERNEL_CUBIC},
    "viscosity": {"artificial": lib.SPH_VISC_ARTIFICIAL, "laminar": lib.SPH_VISC_LAMINAR},
    "filter": {"none": lib.SPH_FILTER_NONE, "shepard": lib.SPH_FILTER_SHEPARD,
               "mls": lib.SPH_FILTER_MLS},
    "dt_mode": {"fixed": lib.SPH_DT_FIXED, "cfl": lib.SPH_DT_CFL},
    "boundary": {"dynamic": lib.SPH_BOUNDARY_DYNAMIC,
                 "extrapolated": lib.SPH_BOUNDARY_EXTRAPOLATED},
    "integrator": {"predictor_corrector": lib.SPH_INTEGRATOR_PC,
                   "verlet": lib.SPH_INTEGRATOR_VERLET},
}
_MOTIONS = {"velocity": lib.SPH_MOTION_VELOCITY, "piston": lib.SPH_MOTION_PISTON,
            "flap": lib.SPH_MOTION_FLAP}


def default_config():
    """The library defaults as a dict keyed by sph_config field."""
    return config_to_dict(lib.sph_config_default())


def config_limits():
    """The ranges libsph accepts for the real-valued sph_config fields
    (sph_config_limits): {field: (lo, hi, lo_open, hi_open)}."""
    n = ffi.new("int *")
    table = lib.sph_config_limits(n)
    return {ffi.string(table[i].name).decode():
            (table[i].lo, table[i].hi, bool(table[i].lo_open), bool(table[i].hi_open))
            for i in range(n[0])}


def config_to_dict(cfg):
    out = {}
    for name in CONFIG_FIELDS:
        value = getattr(cfg, name)
        names = ENUMS.get(name)
        if names:
            value = next((k for k, v in names.items() if v == value), value)
        out[name] = value
    return out


def make_config(values):
    """An sph_config from the defaults updated with ``values`` (field names;
    enums may be given by name, e.g. kernel="cubic")."""
    cfg = lib.sph_config_default()
    for name, value in values.items():
        if name not in CONFIG_FIELDS:
            raise ValueError(f"unknown configuration field {name!r}; "
                             f"fields are {', '.join(CONFIG_FIELDS)}")
        names = ENUMS.get(name)
        if names and isinstance(value, str):
            if value not in names:
                raise ValueError(f"{name} {value!r} must be one of {', '.join(names)}")
            value = names[value]
        if isinstance(value, bool):
            value = int(value)
        try:
            setattr(cfg, name, value)
        except (TypeError, OverflowError):
            raise ValueError(f"configuration {name} {value!r} must be a number") from None
    check(lib.sph_config_check(ffi.new("sph_config *", cfg)))
    return cfg


def wall_layers(coefh):
    """Boundary layers a wall needs at this coefh (sph_config_wall_layers)."""
    cfg = lib.sph_config_default()
    cfg.coefh = coefh
    return lib.sph_config_wall_layers(ffi.new("sph_config *", cfg))


class Particles:
    """Numpy views of the particle arrays (no copies): writes go straight to
    libsph. They keep the simulation alive; once particles are added (the
    store may move) they still read the old values but refuse writes: take
    ``sim.particles`` again. Steps re-sort the contents in place, so follow a
    particle by ``id``."""

    FIELDS = ("x", "z", "u", "w", "rho", "p", "mass")
    INT_FIELDS = ("kind", "body", "id")

    def __init__(self, view, owner=None):
        if owner is not None and len(owner._views) > 256:  # forget the views gone
            owner._views = [r for r in owner._views if r() is not None]
        n = view.n
        self.n = n
        self.n_active = view.n_active
        for name in self.FIELDS + self.INT_FIELDS:
            ptr = getattr(view, name)
            size, dtype = (8, np.float64) if name in self.FIELDS else (4, np.int32)
            arr = np.frombuffer(ffi.buffer(ptr, size * n), dtype=dtype).view(_View)
            arr._owner = owner
            if owner is not None:
                owner._views.append(weakref.ref(arr))
            setattr(self, name, arr)


class _View(np.ndarray):
    """A numpy view of libsph's memory that keeps its Simulation alive (so the
    memory cannot be freed under it); made read-only when libsph moves the
    particles to a larger store, so that a stale view cannot be written."""

    def __array_finalize__(self, obj):
        self._owner = getattr(obj, "_owner", None)


class Simulation:
    """A libsph simulation (an ``sph_sim``): particles, bodies, zones and measures.

    Parameters
    ----------
    config : dict or cdata, optional
        sph_config fields by name (see :func:`make_config`; defaults for the
        rest) or an ``sph_config`` cdata.
    _handle : cdata, optional
        An ``sph_sim *`` to adopt (internal: from_checkpoint).
    """

    def __init__(self, config: dict | None = None, _handle=None):
        if _handle is None:
            cfg = config if isinstance(config, ffi.CData) else make_config(config or {})
            out = ffi.new("sph_sim **")
            check(lib.sph_sim_create(out, ffi.new("sph_config *", cfg)))
            _handle = out[0]
        self._h = ffi.gc(_handle, lib.sph_sim_free)
        self._views = []  # weak references to the views handed out

    def _retire_views(self):
        """Before libsph may move the particles: the views taken so far keep
        reading the old values (libsph keeps that memory) but can no longer
        be written."""
        for ref in self._views:
            v = ref()
            if v is not None:
                v.flags.writeable = False
        self._views = []

    def _check(self, status):
        check(status)

    # --- configuration and particles ---------------------------------------
    @property
    def config(self) -> dict:
        """The configuration in force, as a dict of sph_config fields."""
        cfg = ffi.new("sph_config *")
        lib.sph_sim_config(self._h, cfg)
        return config_to_dict(cfg[0])

    def reserve(self, n: int) -> None:
        """Reserves room for n particles in all.

        Parameters
        ----------
        n : int
            Particles.
        """
        self._retire_views()
        self._check(lib.sph_sim_reserve(self._h, int(n)))

    def add_body(self, xc: float, zc: float) -> int:
        """A rigid body (a paddle) with its reference point.

        Parameters
        ----------
        xc, zc : float
            The reference point (a flap's hinge) [m].

        Returns
        -------
        int
            The body's handle.
        """
        out = ffi.new("int32_t *")
        self._check(lib.sph_sim_add_body(self._h, float(xc), float(zc), out))
        return out[0]

    def add_particles(self, x: ArrayLike, z: ArrayLike, kind: ArrayLike,
                      body: ArrayLike | None = None, u: ArrayLike | None = None,
                      w: ArrayLike | None = None, rho: ArrayLike | None = None,
                      mass: ArrayLike | None = None) -> None:
        """Adds particles.

        Parameters
        ----------
        x, z : array_like
            Positions [m].
        kind : array_like of int
            FLUID, BOUNDARY or MOVING for each.
        body : array_like of int, optional
            A moving particle's body handle.
        u, w : array_like, optional
            Velocities [m/s]; zero by default.
        rho : array_like, optional
            Densities [kg/m3]; the reference by default.
        mass : array_like, optional
            Masses [kg/m]; rho0 dx^2 by default.
        """
        self._retire_views()
        n = np.asarray(x).size
        keep = []

        def arr(a, dtype, ctype):
            if a is None:
                return ffi.NULL
            a = np.ascontiguousarray(a, dtype=dtype)
            if a.size != n:
                raise ValueError(f"array of {a.size} values for {n} particles")
            keep.append(a)
            return ffi.from_buffer(ctype, a)

        f = [arr(a, np.float64, "double[]") for a in (x, z, u, w, rho, mass)]
        i = [arr(a, np.int32, "int32_t[]") for a in (kind, body)]
        if i[0] == ffi.NULL:
            raise ValueError("kind is required")
        self._check(lib.sph_sim_add_particles(self._h, n, *f, *i))

    def set_hydrostatic(self, z_surface: float, set_mass: bool = True) -> None:
        """Sets the densities of still water under a surface (Eq. 6 inverted).

        Parameters
        ----------
        z_surface : float
            The surface [m].
        set_mass : bool
            Also set each mass to its density times dx^2.
        """
        self._check(lib.sph_sim_set_hydrostatic(self._h, float(z_surface), int(set_mass)))

    @property
    def particles(self) -> Particles:
        """The particles' arrays, as numpy views into libsph's memory."""
        view = ffi.new("sph_particles *")
        lib.sph_sim_particles(self._h, view)
        return Particles(view, owner=self)

    # --- bodies and damping -------------------------------------------------
    def set_body_velocity(self, body: int, vx: float, vz: float = 0.0,
                          omega: float = 0.0) -> None:
        """Sets a body's velocity for the next steps.

        Parameters
        ----------
        body : int
            The body's handle (add_body).
        vx, vz : float
            Translation [m/s].
        omega : float
            Rotation about its reference point [rad/s].
        """
        self._check(lib.sph_sim_set_body_velocity(self._h, body, float(vx), float(vz),
                                                  float(omega)))

    def set_body_motion(self, body: int, kind: str, amplitude: float, omega: float,
                        phase: float = 0.0, ramp: float = 0.0) -> None:
        """Gives a body a prescribed sinusoidal motion that libsph follows itself.

        Parameters
        ----------
        body : int
            The body's handle (add_body).
        kind : str
            "velocity", "piston" or "flap".
        amplitude : float
            Stroke [m] or angle [rad] amplitude.
        omega : float
            Angular frequency [rad/s].
        phase : float
            Phase [rad].
        ramp : float
            Start-up ramp [s].
        """
        if kind not in _MOTIONS:
            raise ValueError(f"motion {kind!r} must be one of {', '.join(_MOTIONS)}")
        m = ffi.new("sph_motion *", {"type": _MOTIONS[kind], "amplitude": amplitude,
                                     "omega": omega, "phase": phase, "ramp": ramp})
        self._check(lib.sph_sim_set_body_motion(self._h, body, m))

    def body_state(self, body: int) -> dict:
        """A body's displacement and velocity.

        Parameters
        ----------
        body : int
            The body's handle (add_body).

        Returns
        -------
        dict
            dx, dz [m], angle [rad], vx, vz [m/s], omega [rad/s], xc, zc [m].
        """
        out = ffi.new("sph_body_state *")
        self._check(lib.sph_sim_body_state(self._h, body, out))
        return {k: getattr(out, k) for k in ("dx", "dz", "angle", "vx", "vz", "omega",
                                              "xc", "zc")}

    def add_damping_zone(self, x_start: float, x_end: float, alpha: float = 2.0,
                         tau: float = 0.1) -> None:
        """A damping zone (Eq. 27); see Scene.damping_zone.

        Parameters
        ----------
        x_start, x_end : float
            From no damping to velocity zero [m].
        alpha : float
            Eq. 27's strength.
        tau : float
            Relaxation time [s]; 0: once per step.
        """
        z = ffi.new("sph_damping_zone *", {"x_start": x_start, "x_end": x_end,
                                           "alpha": alpha, "tau": tau})
        self._check(lib.sph_damping_add(self._h, z))

    # --- time stepping ------------------------------------------------------
    def sort(self) -> None:
        """Sorts by cell and builds the neighbour lists now."""
        self._check(lib.sph_sim_sort(self._h))

    def step(self) -> None:
        """One predictor-corrector step."""
        self._check(lib.sph_sim_step(self._h))

    def step_paddles(self, bodies: Sequence[int], vx: Sequence[float],
                     x_probe: Sequence[float], threshold: float = 0.5
                     ) -> tuple[float, list, list]:
        """One step with feedback-driven paddles, in one call into libsph.

        Parameters
        ----------
        bodies : sequence of int
            The paddles' body handles.
        vx : sequence of float
            Each body's velocity for the step [m/s]; NaN keeps it.
        x_probe : sequence of float
            Where to read the surface after the step, relative to each
            paddle's displacement [m].
        threshold : float
            The gauge's kernel-sum threshold (see surface).

        Returns
        -------
        dt : float
            The step taken [s].
        displacements : list of float
            Each body's displacement [m].
        heights : list of float
            The surface at each probe [m]; NaN where there is no fluid.
        """
        n = len(bodies)
        b = ffi.new("int32_t[]", [int(k) for k in bodies])
        v = ffi.new("double[]", [float(u) for u in vx])
        xp = ffi.new("double[]", [float(x) for x in x_probe])
        dx, z, dt = ffi.new("double[]", n), ffi.new("double[]", n), ffi.new("double *")
        self._check(lib.sph_sim_step_paddles(self._h, n, b, v, xp, float(threshold), dx, z,
                                             dt))
        return dt[0], list(dx), list(z)

    # --- structures (measures.h) ----------------------------------------------
    def add_section(self, x: float, zmin: float, zmax: float, volume0: float = 0.0) -> int:
        """An overtopping section, counted every step.

        Parameters
        ----------
        x : float
            The section [m].
        zmin, zmax : float
            Its extent [m].
        volume0 : float
            The volume already counted (a resumed run) [m3/m].

        Returns
        -------
        int
            Its handle.
        """
        h = ffi.new("int32_t *")
        self._check(lib.sph_measure_add_section(self._h, float(x), float(zmin), float(zmax),
                                                float(volume0), h))
        return h[0]

    def add_solid(self, vertices: ArrayLike, body: int | None = None) -> int:
        """A solid outline that fluid particles may not enter (solids.h).

        Parameters
        ----------
        vertices : array_like
            The (x, z) vertices [m]; for a body's, where they are at zero
            displacement.
        body : int, optional
            The body (add_body) it moves with; fixed by default.

        Returns
        -------
        int
            Its handle.
        """
        v = np.ascontiguousarray(vertices, dtype=float)
        if v.ndim != 2 or v.shape[1] != 2:
            raise ValueError(f"solid vertices must be (x, z) pairs, got shape {v.shape}")
        x, z = np.ascontiguousarray(v[:, 0]), np.ascontiguousarray(v[:, 1])
        h = ffi.new("int32_t *")
        xp, zp = ffi.cast("double *", x.ctypes.data), ffi.cast("double *", z.ctypes.data)
        if body is None:
            self._check(lib.sph_sim_add_solid(self._h, len(v), xp, zp, h))
        else:
            self._check(lib.sph_sim_add_body_solid(self._h, int(body), len(v), xp, zp, h))
        return h[0]

    def section_volume(self, handle: int) -> float:
        """The volume that has crossed a section.

        Parameters
        ----------
        handle : int
            The section's handle.

        Returns
        -------
        float
            Volume per metre [m3/m], positive towards +x.
        """
        out = ffi.new("double *")
        self._check(lib.sph_measure_section(self._h, int(handle), out))
        return out[0]

    def add_group(self, ids: ArrayLike) -> int:
        """A group of wall particles whose force is measured.

        Parameters
        ----------
        ids : array_like of int
            The particles' ids.

        Returns
        -------
        int
            Its handle.
        """
        ids = np.ascontiguousarray(ids, dtype=np.int32)
        h = ffi.new("int32_t *")
        self._check(lib.sph_measure_add_group(self._h, ids.size,
                                              ffi.cast("int32_t *", ids.ctypes.data), h))
        return h[0]

    def force(self, group: int, xm: float = 0.0, zm: float = 0.0
              ) -> tuple[float, float, float]:
        """The water's force on a group of wall particles.

        Parameters
        ----------
        group : int
            The group's handle.
        xm, zm : float
            The moment's point [m].

        Returns
        -------
        (float, float, float)
            Fx, Fz [N/m] and the moment [N m/m], counter-clockwise positive.
        """
        fx, fz, m = ffi.new("double *"), ffi.new("double *"), ffi.new("double *")
        self._check(lib.sph_measure_force(self._h, int(group), float(xm), float(zm), fx, fz,
                                          m))
        return fx[0], fz[0], m[0]

    def wall_pressure(self, x: float, z: float) -> float:
        """The pressure on a wall face.

        Parameters
        ----------
        x, z : float
            A point on the face [m].

        Returns
        -------
        float
            Pressure [Pa].
        """
        out = ffi.new("double *")
        self._check(lib.sph_measure_wall_pressure(self._h, float(x), float(z), out))
        return out[0]

    def check_dt(self) -> None:
        """Raises SphTimeStepError, as step() would, if a fixed dt is above the
        stability limit of the present state; takes no step."""
        self._check(lib.sph_sim_check_dt(self._h))

    def run(self, t_end: float, max_steps: int = 0) -> int:
        """Steps until a time.

        Parameters
        ----------
        t_end : float
            The time to reach [s].
        max_steps : int
            Stop after this many steps; 0: no limit.

        Returns
        -------
        int
            The steps taken.
        """
        done = ffi.new("long *")
        status = lib.sph_sim_run(self._h, float(t_end), int(max_steps), done)
        self._check(status)
        return done[0]

    @property
    def time(self) -> float:
        """Simulated time [s]."""
        return lib.sph_sim_time(self._h)

    @property
    def steps(self) -> int:
        """Steps taken."""
        return lib.sph_sim_step_count(self._h)

    def stats(self) -> dict:
        """The run's statistics (sph_stats): counts, Mach number, timings."""
        s = ffi.new("sph_stats *")
        lib.sph_sim_stats(self._h, s)
        return {name: getattr(s, name) for name, _ in ffi.typeof("sph_stats").fields}

    def exclusion_report(self) -> str:
        """Where and why particles left the run, in words."""
        return ffi.string(lib.sph_sim_exclusion_report(self._h)).decode()

    # --- measurements -------------------------------------------------------
    def surface(self, x: float, threshold: float = 0.5) -> float:
        """The free surface on a vertical line.

        Parameters
        ----------
        x : float
            The line [m].
        threshold : float
            The kernel sum below which the line is out of the water.

        Returns
        -------
        float
            Height z of the surface [m]; NaN where there is no fluid.
        """
        out = ffi.new("double *")
        self._check(lib.sph_gauge_eta(self._h, float(x), float(threshold), out))
        return out[0]

    def probe(self, x: float, z: float) -> tuple[float, float, float]:
        """Pressure and velocity interpolated at a point.

        Parameters
        ----------
        x, z : float
            The point [m].

        Returns
        -------
        (float, float, float)
            p [Pa], u, w [m/s].
        """
        p, u, w = ffi.new("double *"), ffi.new("double *"), ffi.new("double *")
        self._check(lib.sph_gauge_probe(self._h, float(x), float(z), p, u, w))
        return p[0], u[0], w[0]

    def compute_forces(self) -> dict:
        """The rates of the present state, without stepping: dudt, dwdt, drhodt arrays."""
        self._check(lib.sph_forces_compute(self._h))
        r = ffi.new("sph_rates *")
        lib.sph_forces_rates(self._h, r)
        n = r.n
        return {k: np.frombuffer(ffi.buffer(getattr(r, k), 8 * n), dtype=np.float64).copy()
                for k in ("dudt", "dwdt", "drhodt")}

    def apply_filter(self, kind: str = "mls") -> int:
        """Applies a density filter now.

        Parameters
        ----------
        kind : str
            "mls" or "shepard".

        Returns
        -------
        int
            The particles filtered.
        """
        names = ENUMS["filter"]
        if kind not in names:
            raise ValueError(f"filter {kind!r} must be one of {', '.join(names)}")
        out = ffi.new("size_t *")
        self._check(lib.sph_filter_apply(self._h, names[kind], out))
        return out[0]

    # --- files --------------------------------------------------------------
    def write_snapshot(self, path: str, meta: str = "") -> None:
        """Writes the particles to an HDF5 snapshot.

        Parameters
        ----------
        path : str
            The file.
        meta : str
            Text stored with it.
        """
        check(lib.sph_io_write_snapshot(self._h, str(path).encode(), meta.encode()))

    def write_checkpoint(self, path: str, meta: str = "") -> None:
        """Writes everything a run needs to continue bit for bit.

        Parameters
        ----------
        path : str
            The file (written to a temporary name, then renamed).
        meta : str
            Text stored with it.
        """
        check(lib.sph_io_write_checkpoint(self._h, str(path).encode(), meta.encode()))

    @classmethod
    def from_checkpoint(cls, path: str) -> tuple["Simulation", str]:
        """Restores a simulation from a checkpoint.

        Parameters
        ----------
        path : str
            The file.

        Returns
        -------
        (Simulation, str)
            The simulation and the text stored with it.
        """
        out = ffi.new("sph_sim **")
        meta = ffi.new("char **")
        check(lib.sph_io_read_checkpoint(out, str(path).encode(), meta))
        text = ffi.string(meta[0]).decode()
        lib.sph_io_free(meta[0])
        return cls(_handle=out[0]), text


def set_threads(n: int | None) -> int:
    """Sets the number of OpenMP threads libsph uses (process-wide).

    Parameters
    ----------
    n : int or None
        Threads, >= 1; None leaves the number as it is.

    Returns
    -------
    int
        The number in force.
    """
    if n is not None:
        if int(n) < 1:
            raise ValueError(f"threads {n} must be >= 1")
        lib.sph_set_num_threads(int(n))
    return lib.sph_get_max_threads()
