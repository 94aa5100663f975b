"""Stability and accuracy at the extremes: resolution, steepness, relative
depth, time step, speed of sound, long runs, violent flows, corners. Each
case is a real (small) run with an assertion that can fail. The slowest are
marked `slow`: `make test` skips them, `make test-extremes` runs them all.

The numbers quoted in the comments were measured on the CI-sized machine
(2 cores) with the default physics unless stated; README "Limits" collects
them."""
import functools
import math
import tempfile
import warnings

import numpy as np
import pytest

import sphtank as st
from sphtank import analysis, geometry, waves
from sphtank.flume import arrival
from sphtank.sim import FLUID

slow = pytest.mark.slow


# --- helpers ---------------------------------------------------------------------
def leaked(sim, scene, paddle=None):
    """Fluid particles found behind a wall, the bed or the paddle face (more
    than half a spacing past the surface, i.e. through the first layer)."""
    p = sim.particles
    fluid = p.kind == FLUID
    x, z, half = p.x[fluid], p.z[fluid], 0.5 * scene.dx
    tank = scene._tank
    top = scene.bed + tank["height"]
    face = tank["x0"] if paddle is None else paddle.x + sim.body_state(paddle.body)["dx"]
    bad = (z < scene.bed - half) | (x < face - half) | ((x > tank["x1"] + half) & (z < top))
    return int(bad.sum())


def run(scene, t_end, **kw):
    """Runs in a throw-away folder; returns the RunResult and the warnings."""
    with tempfile.TemporaryDirectory() as d, warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        r = st.run(scene, d, t_end, progress=False, **kw)
    return r, [x for x in w if issubclass(x.category, (st.MachWarning, st.SteepWaveWarning))]


def assert_healthy(r):
    """No particle lost, mass exactly kept, every gauge sample finite."""
    assert r.info["excluded"] == 0, r.info["exclusion_report"]
    m = r.info["mass_kg_per_m"]
    assert m["final"] == m["initial"], m
    bad = [h for h, col in zip(r.header, r.table.T) if not np.all(np.isfinite(col))]
    assert not bad, f"non-finite samples in {bad}"


# --- resolution: a sloshing mode resolved by H/dx = 3 .. 20 particles ---------------
SLOSH_L, SLOSH_H, SLOSH_A = 0.6, 0.3, 0.02  # kh = pi/2, a/h = 0.067
SLOSH_K = math.pi / SLOSH_L
SLOSH_OMEGA = math.sqrt(9.81 * SLOSH_K * math.tanh(SLOSH_K * SLOSH_H))
SLOSH_T = 2.0 * math.pi / SLOSH_OMEGA
SLOSH_GAUGE = 0.05


def _slosh_velocity(x, z):
    c = SLOSH_A * SLOSH_OMEGA / math.sinh(SLOSH_K * SLOSH_H)
    return (-c * np.cosh(SLOSH_K * z) * np.sin(SLOSH_K * x),
            c * np.sinh(SLOSH_K * z) * np.cos(SLOSH_K * x))


@functools.lru_cache(maxsize=None)
def slosh(h_over_dx):
    """(period error, height error) of the first mode against linear theory."""
    s = st.Scene(dx=2.0 * SLOSH_A / h_over_dx, depth=SLOSH_H, name="slosh")
    s.tank(length=SLOSH_L, height=SLOSH_H + 0.2)
    s.fill()
    s.initial_velocity(_slosh_velocity)
    s.gauge(SLOSH_GAUGE)
    r, _ = run(s, 2.25 * SLOSH_T, gauge_every=SLOSH_T / 100)
    assert_healthy(r)
    eta = r.column(f"eta_x{SLOSH_GAUGE:.2f}")
    period = analysis.fitted_period(r.t, eta, SLOSH_T, t0=0.25 * SLOSH_T)
    heights = [np.nanmax(eta[w]) - np.nanmin(eta[w])
               for w in ((r.t > k * SLOSH_T) & (r.t < (k + 1) * SLOSH_T) for k in (0, 1))]
    theory = 2.0 * SLOSH_A * math.cos(SLOSH_K * SLOSH_GAUGE)
    return period / SLOSH_T - 1.0, heights[0] / theory - 1.0, heights[1] / heights[0] - 1.0


@pytest.mark.parametrize("hdx", [3, pytest.param(5, marks=slow), pytest.param(10, marks=slow),
                                 pytest.param(20, marks=slow)])
def test_resolution_runs_and_reports_its_error(hdx):
    period_err, height_err, decay = slosh(hdx)
    print(f"H/dx {hdx}: period error {period_err:+.4f}, height error {height_err:+.4f}, "
          f"decay {decay:+.4f} per period")
    # measured -0.61%, -0.43%, -0.19%, -0.07% at H/dx 3, 5, 10, 20; 2% is a
    # few times the coarsest and well below the 2.5% of the old h = 1.41 dx
    # (docs/numerics.md section 7)
    assert abs(period_err) < 0.02
    assert abs(height_err) < 0.25  # includes the second-order crest/trough asymmetry
    # measured +0.8%, +1.5%, +1.0%, +1.1% from the first period to the
    # second; h = 1.41 dx lost 7% per period at every H/dx
    assert decay > -0.04


# make test checks H/dx 2 -> 3 (period error measured -0.73% -> -0.60%, 55 s
# on a slow machine); from 3 on (-0.61, -0.43, -0.19, -0.07%) it is slow
@pytest.mark.parametrize("coarse,fine", [(2, 3), pytest.param(3, 5, marks=slow),
                                         pytest.param(5, 10, marks=slow),
                                         pytest.param(10, 20, marks=slow)])
def test_resolution_converges(coarse, fine):
    assert abs(slosh(fine)[0]) < abs(slosh(coarse)[0])


# --- steepness and relative depth: a piston flume -----------------------------------
def piston_flume(depth, kh, height, dx, absorbing=False):
    """Piston at x = 0, gauges at half and one wavelength, a one-wavelength
    damping zone before the end wall; returns (scene, wave, wavelength)."""
    k = kh / depth
    period = 2.0 * math.pi / math.sqrt(9.81 * k * math.tanh(kh))
    lam = 2.0 * math.pi / k
    wave = st.RegularWave(height, period)
    s = st.Scene(dx=dx, depth=depth, name="flume")
    s.tank(length=2.5 * lam, height=depth + max(0.2, 2.0 * height))
    paddle = s.piston(wave=wave, absorbing=absorbing)
    s.fill()
    s.damping_zone(1.5 * lam, 2.5 * lam)
    s.gauge(0.5 * lam)
    s.gauge(lam)
    s.sampler("leaked", lambda sim: leaked(sim, s, paddle))
    return s, wave, lam


def generated_height(scene, wave, lam, periods=3.0):
    """Run until `periods` full waves have passed the one-wavelength gauge;
    returns (height errors at half and at one wavelength, RunResult, warnings)."""
    depth = scene.depth
    r, warned = run(scene, arrival(lam, wave, depth) + periods * wave.period,
                    gauge_every=wave.period / 40)
    errors = []
    for x in (0.5 * lam, lam):
        zc = analysis.zero_crossing(r.t, r.column(f"eta_x{x:.2f}"), t0=arrival(x, wave, depth))
        errors.append(zc["height"] / wave.height - 1.0)
    return errors, r, warned


def miche(kh):
    return 0.142 * math.tanh(kh)


# make test runs the steepest, the one that must warn; make test-extremes all three
@pytest.mark.parametrize("steepness", [pytest.param(0.01, marks=slow),
                                       pytest.param(0.05, marks=slow), "0.9 Miche"])
def test_steep_waves_stay_stable_and_inside(steepness):
    depth, kh = 0.2, 1.0
    lam = 2.0 * math.pi * depth / kh
    s_ = 0.9 * miche(kh) if steepness == "0.9 Miche" else steepness
    scene, wave, lam = piston_flume(depth, kh, s_ * lam, dx=0.02)
    err, r, warned = generated_height(scene, wave, lam, periods=2.0)
    print(f"H/L {s_:.3f}: height error at 0.5 and 1 wavelength {err[0]:+.3f} {err[1]:+.3f}, "
          f"Mach {r.info['max_mach']:.3f}")
    assert_healthy(r)
    assert np.all(r.column("leaked") == 0)
    # measured Mach 0.005, 0.026 and 0.110 (the steepest wave's crest at
    # coefsound 10): the run warns exactly when it passes 0.1
    assert bool(warned) == (r.info["max_mach"] > 0.1)
    assert r.info["max_mach"] < 0.2


def test_waves_above_the_breaking_limit_warn():
    depth, kh = 0.2, 1.0
    lam = 2.0 * math.pi * depth / kh
    s = st.Scene(dx=0.02, depth=depth)
    s.tank(length=3.0, height=0.5)
    k = kh / depth
    period = 2.0 * math.pi / math.sqrt(9.81 * k * math.tanh(kh))
    with pytest.warns(st.SteepWaveWarning, match="Miche"):
        s.piston(wave=st.RegularWave(1.1 * miche(kh) * lam, period))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        s.piston(wave=st.RegularWave(0.9 * miche(kh) * lam, period), x=0.5)


# kh, depth [m], H [m], dx [m]: H/dx ~ 4, depth/dx >= 20, H/L 0.01 .. 0.05
# (all slow: 17 min even for kh = 1 on a slow 2-core machine; the wave_flume
# case test checks the generated height at kh = 1.4 in make test)
DEPTHS = [pytest.param(0.3, 0.1, 0.02, 0.005, marks=slow),
          pytest.param(1.0, 0.2, 0.038, 0.01, marks=slow),
          pytest.param(3.0, 0.3, 0.0314, 0.0075, marks=slow)]


@pytest.mark.parametrize("kh,depth,height,dx", DEPTHS)
def test_generated_height_from_shallow_to_deep(kh, depth, height, dx):
    scene, wave, lam = piston_flume(depth, kh, height, dx=dx)
    err, r, _ = generated_height(scene, wave, lam)
    print(f"kh {kh}: H/dx {height / scene.dx:.1f}, height error at 0.5 and 1 wavelength "
          f"{err[0]:+.3f} {err[1]:+.3f}")
    assert_healthy(r)
    # the flume issue's tolerance at the first gauge (here half a wavelength
    # from the paddle); the decay to one wavelength is reported
    assert abs(err[0]) < 0.10


# --- time step ---------------------------------------------------------------------
def still_tank(dx=0.02, **physics):
    s = st.Scene(dx=dx, depth=0.2, name="still")
    s.tank(length=0.6, height=0.4)
    s.fill()
    s.physics(**physics)
    return s


def fresh(scene):
    b = scene.build()
    sim = st.Simulation(b.config)
    sim.add_particles(b.x, b.z, b.kind, body=b.body)
    sim.set_hydrostatic(b.level)
    return sim


@functools.lru_cache(maxsize=None)
def dt_limit():
    sim = fresh(still_tank())
    sim.step()
    return sim.stats()["dt_limit"]


@pytest.mark.parametrize("fraction", [0.5, 0.9, 1.0])
def test_fixed_dt_up_to_the_limit_runs(fraction):
    sim = fresh(still_tank(dt=fraction * dt_limit()))
    sim.run(1.0)
    s = sim.stats()
    assert s["n_excluded"] == 0 and sim.time == pytest.approx(1.0, abs=dt_limit())
    assert s["max_mach"] < 0.01  # still water stays still even at the limit


def test_fixed_dt_twice_the_limit_is_refused_naming_the_limit():
    sim = fresh(still_tank(dt=2.0 * dt_limit()))
    with pytest.raises(st.SphTimeStepError, match=f"stability limit {dt_limit():.3g}"):
        sim.step()
    assert sim.steps == 0


def test_cfl_mode_never_exceeds_the_limit():
    scene = st.Scene(dx=0.02, depth=0.3, name="dam")
    scene.tank(length=1.0, height=0.6)
    scene.fluid_box(0.0, 0.0, 0.3, 0.3)
    sim = fresh(scene)
    for _ in range(400):  # the collapse: accelerations and speeds change fast
        sim.step()
        s = sim.stats()
        assert 0.0 < s["last_dt"] <= s["dt_limit"]


# --- speed of sound -------------------------------------------------------------------
@functools.lru_cache(maxsize=None)
def dam_break(coefsound):
    s = st.Scene(dx=0.02, depth=0.4, name="dam")
    s.tank(length=1.6, height=0.8)
    s.fluid_box(0.0, 0.0, 0.4, 0.4)
    s.physics(viscosity="artificial", alpha=0.1, sps=False, coefsound=float(coefsound))
    return run(s, 1.0)


@pytest.mark.parametrize("coefsound", [5, 10, 20])
def test_speed_of_sound_reports_mach_and_density(coefsound):
    r, warned = dam_break(coefsound)
    assert_healthy(r)
    mach, drho = r.info["max_mach"], r.info["max_density_error"]
    print(f"coefsound {coefsound}: Mach {mach:.3f}, density error {drho:.4f}")
    # the front runs at ~2 sqrt(g H) = 4 m/s: Mach ~ 0.47, 0.18, 0.07
    assert bool(warned) == (mach > 0.1)
    assert 0.0 < drho < 0.5


def test_density_error_falls_with_the_speed_of_sound():
    # WCSPH's density error scales like Ma^2 ~ 1 / coefsound^2
    d = [dam_break(c)[0].info["max_density_error"] for c in (5, 10, 20)]
    assert d[0] > d[1] > d[2]
    assert d[2] < 0.25 * d[0]


# --- long runs ----------------------------------------------------------------------
def kinetic(sim):
    p = sim.particles
    fluid = p.kind == FLUID
    return 0.5 * float(np.sum(p.mass[fluid] * (p.u[fluid] ** 2 + p.w[fluid] ** 2)))


def mean_level(r, names, t0, t1):
    w = (r.t >= t0) & (r.t <= t1)
    return float(np.mean([np.nanmean(r.column(n)[w]) for n in names]))


@slow
@pytest.mark.parametrize("integrator", ["predictor_corrector", "verlet"])
def test_still_water_for_60_s(integrator):
    # 20 particles across the depth; 1 mm, a gauge's resolution. Measured
    # +0.11 mm (+1.7 mm while the filter still re-pressurised every surface
    # row, docs/numerics.md section 9); under 1 mm over 60 s at this
    # resolution only (dx = 0.02 m: +2.1 mm, from the rows the walls reach).
    # Verlet: +0.12 mm (with periodic Euler steps instead of its
    # Robert-Asselin filter the kinetic energy grew 50-fold, section 18)
    s = still_tank(dx=0.01, integrator=integrator)
    for x in (0.15, 0.3, 0.45):
        s.gauge(x)
    s.sampler("kinetic [J/m]", kinetic)
    r, _ = run(s, 60.0, gauge_every=0.1)
    assert_healthy(r)
    names = [f"eta_x{x:.2f}" for x in (0.15, 0.3, 0.45)]
    drift = mean_level(r, names, 55.0, 60.0) - mean_level(r, names, 1.0, 6.0)
    print(f"60 s still water: level drift {1000 * drift:+.2f} mm")
    assert abs(drift) < 1e-3
    ke = r.column("kinetic [J/m]")
    # no energy blow-up: the late kinetic energy stays below the start-up
    # transient's (measured: it decays; at CFL 0.2 it grew 1000-fold after 30 s)
    assert ke[r.t > 30.0].max() <= ke[r.t < 5.0].max()


@slow
def test_regular_waves_for_50_periods():
    scene, wave, lam = piston_flume(0.2, 1.0, 0.04, dx=0.02, absorbing=True)
    scene.sampler("kinetic [J/m]", kinetic)
    T = wave.period
    r, _ = run(scene, 50.0 * T, gauge_every=T / 20)
    assert_healthy(r)
    names = [f"eta_x{0.5 * lam:.2f}", f"eta_x{lam:.2f}"]
    drift = mean_level(r, names, 45 * T, 50 * T) - mean_level(r, names, 5 * T, 10 * T)
    print(f"50 periods: level drift {1000 * drift:+.2f} mm")
    assert abs(drift) < 1e-3  # measured -0.05 mm (+1.7 mm before numerics section 9)
    ke = r.column("kinetic [J/m]")
    assert ke[r.t > 40 * T].mean() < 1.5 * ke[(r.t > 5 * T) & (r.t < 15 * T)].mean()
    assert np.all(r.column("leaked") == 0)


# --- violent flow and corners -------------------------------------------------------------
def test_overtopping_particles_are_excluded_and_the_run_goes_on():
    # a 0.5 m column released towards a 0.15 m wall at the open end of the
    # flume: the surge overtops it and falls off the end, out of the domain
    # (measured: 63 of 375 fluid particles by t = 2 s)
    s = st.Scene(dx=0.02, depth=0.5, name="overtop")
    s.tank(length=1.2, height=0.6, right_wall=False)
    s.fluid_box(0.0, 0.0, 0.3, 0.5)
    s.solid([(0.9, 0.0), (0.9, 0.15), (1.0, 0.15), (1.0, 0.0)], name="wall")
    s.physics(viscosity="artificial", alpha=0.1, sps=False, coefsound=20.0)
    r, _ = run(s, 2.0)
    info = r.info
    assert info["time_s"] == pytest.approx(2.0, abs=1e-3)
    assert info["excluded_domain"] > 0 and info["excluded"] == info["excluded_domain"]
    assert info["excluded_nonfinite"] == 0
    assert "left the domain" in info["exclusion_report"]
    assert np.all(np.isfinite(r.table))


def test_fluid_in_a_corner_never_leaks():
    # collapse into the far corner with a wall tall enough to hold the run-up
    s = st.Scene(dx=0.02, depth=0.4, name="corner")
    s.tank(length=0.8, height=1.2)
    s.fluid_box(0.0, 0.0, 0.3, 0.4)
    s.physics(viscosity="artificial", alpha=0.1, sps=False, coefsound=20.0)
    s.sampler("leaked", lambda sim: leaked(sim, s))
    r, _ = run(s, 1.5, gauge_every=0.005)
    assert_healthy(r)
    assert np.all(r.column("leaked") == 0)


@pytest.mark.parametrize("boundary", ["extrapolated", "dynamic"])
def test_a_dam_break_against_a_wall_loses_no_particle(boundary):
    # a 0.3 m column at H/dx 30 hits the far wall at t ~ 0.35 s, runs up it
    # and plunges back onto the flow by 1 s: no particle may end up behind
    # the bed or a wall, whichever wall model holds them
    s = st.Scene(dx=0.01, depth=0.3, name="dam_wall")
    s.tank(length=0.9, height=0.7)
    s.fluid_box(0.0, 0.0, 0.3, 0.3)
    s.physics(viscosity="artificial", alpha=0.1, sps=False, coefsound=20.0,
              boundary=boundary)
    s.sampler("leaked", lambda sim: leaked(sim, s))
    r, _ = run(s, 1.0, gauge_every=0.01)
    assert_healthy(r)
    assert np.all(r.column("leaked") == 0)


@slow  # about 2 minutes on one thread
def test_a_wave_breaking_on_a_1_to_2_slope_loses_no_particle():
    # H/dx = 10: H = 0.08 m, T = 1 s in 0.2 m of water (H/d 0.4) runs up and
    # breaks on a 1:2 slope for four seconds; nothing may end up behind the
    # bed, the slope or the paddle
    s = st.Scene(dx=0.008, depth=0.2, name="break12")
    s.tank(length=2.4, height=0.5)
    paddle = s.piston(wave=st.RegularWave(0.08, 1.0))
    s.solid([(1.6, 0.0), (2.4, 0.4), (2.4, 0.0)], name="slope")
    s.fill()
    slope = np.array([(1.6, 0.0), (2.4, 0.4), (2.4, 0.0)])

    def behind(sim):
        p = sim.particles
        f = p.kind == FLUID
        pts = np.column_stack([p.x[f], p.z[f]])
        # more than half a spacing inside the slope (past its first layer)
        inside = geometry.inside_polygon(pts, slope) & \
            (geometry.distance_to_polygon(pts, slope) > 0.5 * s.dx)
        return leaked(sim, s, paddle) + int(inside.sum())
    s.sampler("leaked", behind)
    r, _ = run(s, 4.0, gauge_every=0.02)
    assert_healthy(r)
    assert np.all(r.column("leaked") == 0)


def test_mls_on_an_isolated_droplet_stays_finite():
    # a single particle falling through air: its MLS matrix is singular
    # every step, so the filter must fall back to Shepard without NaN
    s = still_tank(filter_period=1)
    s.fluid_box(0.30, 0.30, 0.32, 0.32)
    r, _ = run(s, 0.15)
    assert_healthy(r)
    p = r.sim.particles
    assert np.all(np.isfinite(p.rho)) and np.all(np.isfinite(p.u))
