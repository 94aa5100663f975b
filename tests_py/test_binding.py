"""The cffi binding: configuration round trips, exceptions carrying the C
message, zero-copy views."""
import math

import numpy as np
import pytest

import sphtank as st
from sphtank._lib import ffi, lib
from sphtank.sim import CONFIG_FIELDS, default_config, make_config


def test_default_config_round_trip():
    cfg = default_config()
    assert set(cfg) == set(CONFIG_FIELDS)
    assert cfg["kernel"] == "wendland" and cfg["viscosity"] == "laminar"
    assert cfg["filter"] == "mls" and cfg["filter_period"] == 30
    # the CFL step by default; the fixed step kept for dt_mode "fixed" is the paper's
    assert cfg["dt_mode"] == "cfl" and cfg["cfl"] == 0.15 and cfg["dt"] == 5e-5
    c = make_config({"kernel": "cubic", "dx": 0.0137, "sps": False})
    assert c.kernel == lib.SPH_KERNEL_CUBIC and c.dx == 0.0137 and c.sps == 0


def test_bad_config_raises_with_c_message():
    with pytest.raises(st.SphInvalidError, match="dx -0.5 must be"):
        make_config({"dx": -0.5})
    with pytest.raises(ValueError, match="unknown configuration field 'dxx'"):
        make_config({"dxx": 1.0})
    with pytest.raises(ValueError, match="kernel 'quartic' must be one of"):
        make_config({"kernel": "quartic"})
    try:
        make_config({"cfl": 3.0})
    except st.SphError as e:
        assert e.status == "SPH_EINVAL"
        assert "cfl 3 must be in [0.001, 1]" in str(e)


def test_scene_options_take_libsphs_defaults_and_ranges():
    from sphtank.scene import DEFAULT_PHYSICS
    from sphtank.sim import config_limits, default_config
    c = default_config()
    for k in ("kernel", "coefh", "viscosity", "alpha", "nu", "delta", "filter",
              "filter_period", "cfl", "boundary"):
        assert DEFAULT_PHYSICS[k] == c[k], k
    lo, hi, lo_open, hi_open = config_limits()["coefh"]
    # a scene refuses what libsph would, with the same range in its message
    scene = st.Scene(dx=0.05, depth=0.3)
    with pytest.raises(ValueError, match=r"coefh 3.5 must be a finite number in \[0.5, 3\]"):
        scene.physics(coefh=3.5)
    assert (lo, hi, lo_open, hi_open) == (0.5, 3.0, False, False)
    scene.physics(coefh=hi)  # the bound itself is accepted


def test_views_share_memory(tank_sim):
    p = tank_sim.particles
    assert p.x.base is not None and not p.x.flags.owndata  # a view, not a copy
    fluid = np.nonzero(p.kind == st.sim.FLUID)[0]
    i = fluid[len(fluid) // 2]
    p.u[i] = 0.0123  # written through numpy ...
    view = ffi.new("sph_particles *")
    lib.sph_sim_particles(tank_sim._h, view)
    assert view.u[i] == 0.0123  # ... seen by C
    ptr = int(ffi.cast("uintptr_t", view.rho))
    assert ptr == p.rho.__array_interface__["data"][0]
    tank_sim.run(1e9, max_steps=3)
    p2 = tank_sim.particles
    assert p2.rho.__array_interface__["data"][0] == ptr  # steps keep the pointers


def test_step_errors_carry_messages(tank_sim):
    p = tank_sim.particles
    p.u[np.nonzero(p.kind == st.sim.FLUID)[0][0]] = math.nan
    tank_sim.run(1e9, max_steps=2)
    assert tank_sim.stats()["excluded_nonfinite"] == 1
    assert "not finite" in tank_sim.exclusion_report()
    with pytest.raises(st.SphInvalidError, match="body 3 does not exist"):
        tank_sim.set_body_velocity(3, 0.1)
    with pytest.raises(st.SphNoFluidError, match="dry"):
        tank_sim.probe(0.3, 0.39)


def test_fixed_dt_above_limit_is_reported():
    built = __import__("conftest").small_tank(dt=0.01).build()
    sim = st.Simulation(built.config)
    sim.add_particles(built.x, built.z, built.kind)
    sim.set_hydrostatic(built.level)
    with pytest.raises(st.SphTimeStepError, match="dt 0.01 exceeds the stability limit"):
        sim.step()
    assert sim.steps == 0


def test_version_and_threads():
    assert st.version() == st.__version__
    assert st.set_threads(None) >= 1
    with pytest.raises(ValueError, match="threads 0"):
        st.set_threads(0)


def test_particle_views_outlive_their_simulation_safely():
    import gc
    from sphtank.sim import BOUNDARY, FLUID
    sim = st.Simulation({"xmin": -1, "xmax": 2, "zmin": -1, "zmax": 2})
    sim.add_particles(np.linspace(0.1, 0.9, 50), np.full(50, 0.5), np.full(50, FLUID))
    x = sim.particles.x
    expect = x.copy()
    del sim
    gc.collect()
    # the view holds the simulation: its memory is still there
    assert np.array_equal(x, expect)
    sim = x._owner
    old = sim.particles.x
    sim.add_particles(np.linspace(0.1, 0.9, 5000), np.full(5000, 0.6),
                      np.full(5000, BOUNDARY))  # grows the store
    # the old view still reads the values it had, and refuses writes
    assert np.array_equal(old, expect)
    with pytest.raises(ValueError, match="read-only"):
        old[0] = 1.0
    assert sim.particles.n == 5050
