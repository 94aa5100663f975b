"""Thin object wrapper of an ``sph_sim`` handle with zero-copy numpy views of
the particle arrays that libsph owns."""
import weakref

import numpy as np

from ._lib import check, ffi, lib

FLUID, BOUNDARY, MOVING, EXCLUDED = (lib.SPH_FLUID, lib.SPH_BOUNDARY, lib.SPH_MOVING,
                                     lib.SPH_EXCLUDED)
CONFIG_FIELDS = tuple(name for name, _ in ffi.typeof("sph_config").fields)

_ENUMS = {
    "kernel": {"wendland": lib.SPH_KERNEL_WENDLAND, "cubic": lib.SPH_KERNEL_CUBIC},
    "viscosity": {"artificial": lib.SPH_VISC_ARTIFICIAL, "laminar": lib.SPH_VISC_LAMINAR},
    "filter": {"none": lib.SPH_FILTER_NONE, "shepard": lib.SPH_FILTER_SHEPARD,
               "mls": lib.SPH_FILTER_MLS},
    "dt_mode": {"fixed": lib.SPH_DT_FIXED, "cfl": lib.SPH_DT_CFL},
    "boundary": {"dynamic": lib.SPH_BOUNDARY_DYNAMIC,
                 "extrapolated": lib.SPH_BOUNDARY_EXTRAPOLATED},
}
_MOTIONS = {"velocity": lib.SPH_MOTION_VELOCITY, "piston": lib.SPH_MOTION_PISTON,
            "flap": lib.SPH_MOTION_FLAP}


def default_config():
    """The library defaults as a dict keyed by sph_config field."""
    return config_to_dict(lib.sph_config_default())


def config_to_dict(cfg):
    out = {}
    for name in CONFIG_FIELDS:
        value = getattr(cfg, name)
        names = _ENUMS.get(name)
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
        names = _ENUMS.get(name)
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
    """An ``sph_sim``. ``config`` is a dict of sph_config fields (see
    :func:`make_config`) or an ``sph_config`` cdata."""

    def __init__(self, config=None, _handle=None):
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
    def config(self):
        cfg = ffi.new("sph_config *")
        lib.sph_sim_config(self._h, cfg)
        return config_to_dict(cfg[0])

    def reserve(self, n):
        self._retire_views()
        self._check(lib.sph_sim_reserve(self._h, int(n)))

    def add_body(self, xc, zc):
        out = ffi.new("int32_t *")
        self._check(lib.sph_sim_add_body(self._h, float(xc), float(zc), out))
        return out[0]

    def add_particles(self, x, z, kind, body=None, u=None, w=None, rho=None, mass=None):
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

    def set_hydrostatic(self, z_surface, set_mass=True):
        self._check(lib.sph_sim_set_hydrostatic(self._h, float(z_surface), int(set_mass)))

    @property
    def particles(self):
        view = ffi.new("sph_particles *")
        lib.sph_sim_particles(self._h, view)
        return Particles(view, owner=self)

    # --- bodies and damping -------------------------------------------------
    def set_body_velocity(self, body, vx, vz=0.0, omega=0.0):
        self._check(lib.sph_sim_set_body_velocity(self._h, body, float(vx), float(vz),
                                                  float(omega)))

    def set_body_motion(self, body, kind, amplitude, omega, phase=0.0, ramp=0.0):
        if kind not in _MOTIONS:
            raise ValueError(f"motion {kind!r} must be one of {', '.join(_MOTIONS)}")
        m = ffi.new("sph_motion *", {"type": _MOTIONS[kind], "amplitude": amplitude,
                                     "omega": omega, "phase": phase, "ramp": ramp})
        self._check(lib.sph_sim_set_body_motion(self._h, body, m))

    def body_state(self, body):
        out = ffi.new("sph_body_state *")
        self._check(lib.sph_sim_body_state(self._h, body, out))
        return {k: getattr(out, k) for k in ("dx", "dz", "angle", "vx", "vz", "omega",
                                              "xc", "zc")}

    def add_damping_zone(self, x_start, x_end, alpha=2.0, tau=0.1):
        z = ffi.new("sph_damping_zone *", {"x_start": x_start, "x_end": x_end,
                                           "alpha": alpha, "tau": tau})
        self._check(lib.sph_damping_add(self._h, z))

    # --- time stepping ------------------------------------------------------
    def sort(self):
        """Sorts by cell and builds the neighbour lists now."""
        self._check(lib.sph_sim_sort(self._h))

    def step(self):
        self._check(lib.sph_sim_step(self._h))

    def step_paddles(self, bodies, vx, x_probe, threshold=0.5):
        """One step with feedback-driven paddles in one call into libsph: sets
        each body's velocity vx[k] (NaN: keeps it), steps, and returns (dt,
        displacements, surface heights at x_probe[k] + displacement, NaN where
        there is no fluid), the last two as lists."""
        n = len(bodies)
        b = ffi.new("int32_t[]", [int(k) for k in bodies])
        v = ffi.new("double[]", [float(u) for u in vx])
        xp = ffi.new("double[]", [float(x) for x in x_probe])
        dx, z, dt = ffi.new("double[]", n), ffi.new("double[]", n), ffi.new("double *")
        self._check(lib.sph_sim_step_paddles(self._h, n, b, v, xp, float(threshold), dx, z,
                                             dt))
        return dt[0], list(dx), list(z)

    # --- structures (measures.h) ----------------------------------------------
    def add_section(self, x, zmin, zmax, volume0=0.0):
        """An overtopping section; returns its handle."""
        h = ffi.new("int32_t *")
        self._check(lib.sph_measure_add_section(self._h, float(x), float(zmin), float(zmax),
                                                float(volume0), h))
        return h[0]

    def add_solid(self, vertices):
        """A fixed solid outline that fluid particles may not enter (solids.h);
        returns its handle."""
        v = np.ascontiguousarray(vertices, dtype=float)
        if v.ndim != 2 or v.shape[1] != 2:
            raise ValueError(f"solid vertices must be (x, z) pairs, got shape {v.shape}")
        x, z = np.ascontiguousarray(v[:, 0]), np.ascontiguousarray(v[:, 1])
        h = ffi.new("int32_t *")
        self._check(lib.sph_sim_add_solid(self._h, len(v), ffi.cast("double *", x.ctypes.data),
                                          ffi.cast("double *", z.ctypes.data), h))
        return h[0]

    def section_volume(self, handle):
        out = ffi.new("double *")
        self._check(lib.sph_measure_section(self._h, int(handle), out))
        return out[0]

    def add_group(self, ids):
        """A group of wall particles by id; returns its handle."""
        ids = np.ascontiguousarray(ids, dtype=np.int32)
        h = ffi.new("int32_t *")
        self._check(lib.sph_measure_add_group(self._h, ids.size,
                                              ffi.cast("int32_t *", ids.ctypes.data), h))
        return h[0]

    def force(self, group, xm=0.0, zm=0.0):
        """(Fx, Fz, moment about (xm, zm)) of the water on a group [N/m, N m/m]."""
        fx, fz, m = ffi.new("double *"), ffi.new("double *"), ffi.new("double *")
        self._check(lib.sph_measure_force(self._h, int(group), float(xm), float(zm), fx, fz,
                                          m))
        return fx[0], fz[0], m[0]

    def wall_pressure(self, x, z):
        """Pressure on a wall face at (x, z) [Pa]."""
        out = ffi.new("double *")
        self._check(lib.sph_measure_wall_pressure(self._h, float(x), float(z), out))
        return out[0]

    def check_dt(self):
        """Raises SphTimeStepError, as step() would, if a fixed dt is above the
        stability limit of the present state; takes no step."""
        self._check(lib.sph_sim_check_dt(self._h))

    def run(self, t_end, max_steps=0):
        """Steps until time t_end (or max_steps steps); returns the steps taken."""
        done = ffi.new("long *")
        status = lib.sph_sim_run(self._h, float(t_end), int(max_steps), done)
        self._check(status)
        return done[0]

    @property
    def time(self):
        return lib.sph_sim_time(self._h)

    @property
    def steps(self):
        return lib.sph_sim_step_count(self._h)

    def stats(self):
        s = ffi.new("sph_stats *")
        lib.sph_sim_stats(self._h, s)
        return {name: getattr(s, name) for name, _ in ffi.typeof("sph_stats").fields}

    def exclusion_report(self):
        return ffi.string(lib.sph_sim_exclusion_report(self._h)).decode()

    # --- measurements -------------------------------------------------------
    def surface(self, x, threshold=0.5):
        """Height z of the free surface on the vertical line at x."""
        out = ffi.new("double *")
        self._check(lib.sph_gauge_eta(self._h, float(x), float(threshold), out))
        return out[0]

    def probe(self, x, z):
        """(p, u, w) interpolated at (x, z)."""
        p, u, w = ffi.new("double *"), ffi.new("double *"), ffi.new("double *")
        self._check(lib.sph_gauge_probe(self._h, float(x), float(z), p, u, w))
        return p[0], u[0], w[0]

    def compute_forces(self):
        self._check(lib.sph_forces_compute(self._h))
        r = ffi.new("sph_rates *")
        lib.sph_forces_rates(self._h, r)
        n = r.n
        return {k: np.frombuffer(ffi.buffer(getattr(r, k), 8 * n), dtype=np.float64).copy()
                for k in ("dudt", "dwdt", "drhodt")}

    def apply_filter(self, kind="mls"):
        names = _ENUMS["filter"]
        if kind not in names:
            raise ValueError(f"filter {kind!r} must be one of {', '.join(names)}")
        out = ffi.new("size_t *")
        self._check(lib.sph_filter_apply(self._h, names[kind], out))
        return out[0]

    # --- files --------------------------------------------------------------
    def write_snapshot(self, path, meta=""):
        check(lib.sph_io_write_snapshot(self._h, str(path).encode(), meta.encode()))

    def write_checkpoint(self, path, meta=""):
        check(lib.sph_io_write_checkpoint(self._h, str(path).encode(), meta.encode()))

    @classmethod
    def from_checkpoint(cls, path):
        """(Simulation, meta text) restored from a checkpoint file."""
        out = ffi.new("sph_sim **")
        meta = ffi.new("char **")
        check(lib.sph_io_read_checkpoint(out, str(path).encode(), meta))
        text = ffi.string(meta[0]).decode()
        lib.sph_io_free(meta[0])
        return cls(_handle=out[0]), text


def set_threads(n):
    """Number of OpenMP threads libsph uses (process-wide)."""
    if n is not None:
        if int(n) < 1:
            raise ValueError(f"threads {n} must be >= 1")
        lib.sph_set_num_threads(int(n))
    return lib.sph_get_max_threads()
