"""Every case at its coarse default resolution, with the physics it must
show. Each case runs once (module fixtures)."""
import json
import math
import os

import numpy as np
import pytest

from sphtank.cli import load_case


def run_case(name, tmp_path_factory, **kw):
    """Runs on the OpenMP threads of the environment: `make test` gives each
    pytest worker one, and each variant of a case is its own test, so that
    the workers share the long runs."""
    out = str(tmp_path_factory.mktemp(name))
    results = load_case(name).run(out, progress=False, **kw)
    return out, results


def variant_metrics(out, variant):
    with open(os.path.join(out, variant, "run.json")) as fh:
        return json.load(fh)["metrics"]


def variant_summary(out, variants):
    """The top-level run.json of a case with variants, after checking that
    it lists exactly these."""
    with open(os.path.join(out, "run.json")) as fh:
        top = json.load(fh)
    assert set(top["variants"]) == set(variants)
    return top


def common_files(folder, max_excluded=0, max_mach=0.1):
    for f in ("run.json", "gauges.csv", "particles.pvd", "checkpoint.h5"):
        assert os.path.exists(os.path.join(folder, f)), f
    with open(os.path.join(folder, "run.json")) as fh:
        info = json.load(fh)
    for key in ("config", "particles", "steps", "wall_s", "ns_per_particle_step",
                "max_mach", "excluded", "metrics"):
        assert key in info, key
    assert info["excluded"] <= max_excluded * info["particles"]["fluid"]
    assert info["max_mach"] < max_mach  # weakly compressible regime
    # the peak is placed inside the run: in time and in the domain
    at, cfg = info["max_mach_at"], info["config"]
    assert 0.0 < at["t_s"] <= info["time_s"]
    assert cfg["xmin"] <= at["x_m"] <= cfg["xmax"] and cfg["zmin"] <= at["z_m"] <= cfg["zmax"]
    return info


@pytest.fixture(scope="module")
def still(tmp_path_factory):
    return run_case("still_water", tmp_path_factory)


def test_still_water_stays_still(still):
    out, res = still
    info = common_files(out)
    m = info["metrics"]
    assert os.path.exists(os.path.join(out, "plot.png"))
    # 2% of sqrt(gH), where spurious currents start to carry particles off
    # the lattice; a settled lattice gives ~0.4%
    assert m["max_speed_over_sqrt_gh"] < 0.02
    # measured +0.4% at mid-depth (h = 1.98 dx); the bound is the size of the
    # free-surface offset rho g dx/2 (4.4% here) that a pressure bug would add
    assert abs(m["hydrostatic_error_z0.23"]) < 0.05
    assert abs(m["mean_level_drift_m"]) < 0.1 * 0.02  # a tenth of a spacing
    assert m["mass_change_relative"] == 0.0


@pytest.fixture(scope="module")
def dam(tmp_path_factory):
    return run_case("dam_break", tmp_path_factory)


def test_dam_break_front_follows_martin_moyce(dam):
    out, res = dam
    m = common_files(out)["metrics"]
    header = open(os.path.join(out, "front.csv")).readline().strip()
    assert header == "t [s],x_front [m]"
    front = np.loadtxt(os.path.join(out, "front.csv"), delimiter=",", skiprows=1)
    assert front[0, 1] == pytest.approx(0.25 - 0.005, abs=1e-9)  # x_front = a at t = 0
    assert_front_follows_martin_moyce(m)


def assert_front_follows_martin_moyce(m):
    # within 10% of the experiment for T <= 3, its own scatter (measured
    # max 5.3%, mean 2.2%)
    assert m["front_error_max_T_le_3"] < 0.10


@pytest.fixture(scope="module")
def standing(tmp_path_factory):
    return run_case("standing_wave", tmp_path_factory)


def test_standing_wave_period(standing):
    out, res = standing
    m = common_files(out)["metrics"]
    assert m["n_periods"] >= 4
    assert_standing_wave_period_and_decay(m)


def assert_standing_wave_period_and_decay(m):
    # 3%, the README's target; measured -0.65% at dx = 0.02 m with h = 1.98 dx
    # (-3.5% at h = 1.41 dx, docs/numerics.md section 7)
    assert abs(m["period_error"]) < 0.03
    assert m["first_crest_m"] == pytest.approx(m["theory_crest_m"], rel=0.1)
    # measured 0.07% per period (6.6% at h = 1.41 dx)
    assert -0.01 <= m["amplitude_decay_per_period"] < 0.02


def test_verlet_keeps_the_standing_wave_and_the_dam_break(tmp_path_factory):
    """Verlet's one force pass per step against the same references and
    tolerances as the predictor-corrector's runs above."""
    for name in ("standing_wave", "dam_break"):
        out = str(tmp_path_factory.mktemp(f"{name}_verlet"))
        load_case(name).configure(integrator="verlet").run(out, progress=False)
        info = common_files(out)
        assert info["config"]["integrator"] == "verlet"
        m = info["metrics"]
        if name == "standing_wave":
            # measured -0.62% with either integrator
            assert_standing_wave_period_and_decay(m)
        else:
            assert_front_follows_martin_moyce(m)


@pytest.fixture(scope="module")
def flume(tmp_path_factory):
    return run_case("wave_flume", tmp_path_factory)


def test_wave_flume_makes_the_target_wave(flume):
    out, res = flume
    m = common_files(out)["metrics"]
    assert os.path.exists(os.path.join(out, "plot.png"))
    # 10% at the first gauge, the README's target (measured -1.1% at dx 0.04 m);
    # at 6.4 m, five wavelengths on, measured -2.4%: 15% flags a return of
    # the kernel-width decay (-36% at h = 1.41 dx)
    assert abs(m["gauge1_height_error"]) < 0.10
    assert abs(m["gauge2_height_error"]) < 0.15
    assert abs(m["gauge1_period_error"]) < 0.02  # the paddle imposes the period
    assert 0.8 < m["gauge1_Ar"] < 1.2
    for k in ("gauge2_height_m", "gauge2_Pd", "gauge1_RMSE_m"):
        assert math.isfinite(m[k])


def sponge_variant(v, tmp_path_factory):
    out, _ = run_case("sponge_layer", tmp_path_factory, variants=[v])
    top = variant_summary(out, {v})
    assert os.path.exists(os.path.join(out, "plot.png"))
    m = common_files(os.path.join(out, v))["metrics"]
    assert top["metrics"] == {f"kr_{v}": m["reflection_coefficient"]}
    return m


def test_sponge_layer_absorbs(tmp_path_factory):
    # twice the paper's 0.05 at this coarse dx (measured 0.051)
    assert sponge_variant("with_zone", tmp_path_factory)["reflection_coefficient"] < 0.1


@pytest.mark.slow  # 5 minutes on a slow machine, for the comparison in README's table
def test_a_bare_wall_reflects_everything(tmp_path_factory):
    # measured 0.94: the wave loses a few per cent of its height over the
    # 7.5 m back to the gauges
    assert sponge_variant("without_zone", tmp_path_factory)["reflection_coefficient"] > 0.7


def absorbing_variant(v, tmp_path_factory, **limits):
    out, _ = run_case("absorbing_wavemaker", tmp_path_factory, variants=[v])
    variant_summary(out, {v})
    return common_files(os.path.join(out, v), **limits)["metrics"]


def test_absorbing_paddle_keeps_antinodes_steady(tmp_path_factory):
    a = absorbing_variant("absorbing", tmp_path_factory)  # Mach 0.026
    assert a["antinode1_periods"] >= 15
    # steady within 10% over the recorded periods (measured growth -4.4%,
    # largest deviation 7.1% at dx 0.04 m; -2.5% and 3.7% at dx 0.025 m)
    assert abs(a["antinode1_growth"]) < 0.10
    assert a["antinode1_max_deviation"] < 0.10
    # the absorbing paddle stays near its neutral position
    assert abs(a["paddle_mean_m"]) < 0.01


def test_general_paddle_lets_the_standing_wave_grow(tmp_path_factory):
    # the general paddle's resonant standing wave grows to 2.6 times 2H: its
    # troughs nearly bare the bed at the antinodes and the collapsing crests
    # throw particles at the bed. Without the solids' outlines 80 of 1100
    # went through it by the end (docs/numerics.md section 13); with them
    # none does, and with the end wall raised none splashes over its top
    # either: nothing lost, Mach under 0.1 (measured 0.058)
    g = absorbing_variant("general", tmp_path_factory)
    # measured +75% from the first to the last three periods; the absorbing
    # paddle's test bounds its own growth by 10%
    assert g["antinode1_growth"] > 0.3


@pytest.mark.slow  # 6 minutes on a slow machine; README reports the gain's effect
def test_long_wave_gain_also_keeps_antinodes_steady(tmp_path_factory):
    # measured largest deviation 7.8% at dx 0.04 m (5% at 0.025 m), the
    # antinodes 5.3% lower than with the exact gain
    assert absorbing_variant("long_wave_gain", tmp_path_factory)["antinode1_max_deviation"] < 0.15


def test_absorbing_case_reports_the_long_wave_gain_difference():
    from types import SimpleNamespace as NS
    case = load_case("absorbing_wavemaker")
    results = {v: NS(metrics={"antinode1_growth": 0.0, "antinode1_height_over_2H": h,
                              "antinode1_max_deviation": 0.05})
               for v, h in (("absorbing", 1.02), ("general", 2.7), ("long_wave_gain", 0.96))}
    m = case.compare(results)
    assert m["long_wave_minus_exact_height_over_2H"] == pytest.approx(0.96 - 1.02)
    assert m["general_antinode1_height_over_2H"] == 2.7
    assert "long_wave_minus_exact_height_over_2H" not in case.compare(
        {"absorbing": results["absorbing"]})


@pytest.fixture(scope="module")
def seawall(tmp_path_factory):
    return run_case("seawall", tmp_path_factory)


def test_seawall_runs_with_sps(seawall):
    out, res = seawall
    # the breakers' jets land on the dike's face and throw particles off it
    # (6.73 m/s at dx 0.008 m); the default coefsound covers 3.6 celerities
    # (7.3 m/s: 33), which keeps the run under the weakly compressible bound
    # that common_files asserts (Mach 0.065 measured)
    info = common_files(out)
    assert info["speed_of_sound"]["coefsound"] == 33.0
    assert info["config"]["sps"] == 1
    assert info["config"]["delta"] == 0.1
    m = info["metrics"]
    assert 0.5 * 0.16 < m["WG2_height_m"] < 2.0 * 0.16
    assert abs(m["WG2_period_s"] / 2.0 - 1) < 0.05
    assert m["overtopping_volume_m3_per_m"] >= 0.0


def test_wall_force_follows_linear_standing_wave_theory(tmp_path_factory):
    out, _ = run_case("wall_force", tmp_path_factory)
    m = common_files(out)["metrics"]
    assert m["force_periods"] >= 6
    # the target: the load's amplitude within 10% of rho g H tanh(kd)/k at
    # the default resolution (measured +8.6% at H/dx 2.5)
    assert abs(m["force_amplitude_error"]) < 0.10
    # Sainflou's crest force: measured -6.7%; 15% for a formula that is
    # itself an approximation (second order in H/L)
    assert abs(m["crest_force_error_vs_sainflou"]) < 0.15
    # the transducers on the face: +11%, +8.6%, +4.2% from the bed up; 15%
    for z in ("0.05", "0.15", "0.25"):
        assert abs(m[f"pressure_z{z}_amplitude_error"]) < 0.15, z


def test_second_order_generation_matches_stokes_without_a_free_harmonic(tmp_path_factory):
    # the corrected paddle alone (about 5 minutes on one thread); the
    # comparison with the sinusoidal paddle is the slow test below
    out, _ = run_case("second_order", tmp_path_factory, variants=["order2"])
    m = common_files(os.path.join(out, "order2"))["metrics"]
    # Stokes' bound harmonic within 10% (measured +0.37% at H/dx 2)
    assert abs(m["second_harmonic_error"]) < 0.10
    # a free harmonic beating with the bound one spreads a2 along the array:
    # measured 0.16 of Stokes' a2 with the correction, 1.00 without it; 0.5
    # lies a factor 2 or more from both
    assert m["second_harmonic_spread"] < 0.5


@pytest.mark.slow
def test_second_order_generation_suppresses_the_free_harmonic(tmp_path_factory):
    # both variants in one test (about 10 minutes on one thread): the
    # comparison needs both, and pytest's workers do not share folders
    out, _ = run_case("second_order", tmp_path_factory)
    for v in ("order1", "order2"):
        common_files(os.path.join(out, v))
    top = variant_summary(out, ["order1", "order2"])["metrics"]
    # a sinusoidal paddle's bound harmonic is 40% off on average
    assert abs(top["order2_second_harmonic_error"]) < 0.10
    assert abs(top["order1_second_harmonic_error"]) > 0.2
    # the free harmonic's beat along half its length: at least 3x smaller
    # with the correction (measured 6.1x: 1.00 against 0.16 of a2)
    assert top["spread_ratio_order1_over_order2"] >= 3.0


def test_solitary_wave_runs_up_as_synolakis_law(tmp_path_factory):
    out, _ = run_case("solitary_runup", tmp_path_factory)
    m = common_files(out)["metrics"]
    assert m["non_breaking"]
    # Goring's paddle makes the target height (measured +0.8% at H/dx 3)
    assert abs(m["incident_height_error"]) < 0.05
    # run-up measured -11.8% at H/dx 3 and -7.5% at H/dx 4.5: the thin tongue
    # on the slope is two or three particles deep, and the error shrinks with
    # dx; 20% catches a tongue lost or a wave broken on the way
    assert abs(m["runup_error"]) < 0.20


@pytest.mark.parametrize("paper", [False, True])
def test_absorbing_wavemaker_windows_its_records_on_the_built_flume(paper):
    """The analysis window starts when the wall's reflection is back at the
    paddle in the flume as built (its length rounded to the lattice): the
    --paper flume was once analysed over the coarse one's window."""
    from sphtank.flume import arrival
    from sphtank.runner import RunResult
    case = load_case("absorbing_wavemaker")
    mod = __import__(type(case).__module__, fromlist=["WAVE"])
    dx = case.paper_dx if paper else case.coarse_dx
    scene = case.scene(dx, "absorbing", paper).describe()
    length = scene["tank"]["x1"] - scene["tank"]["x0"]
    t_end = case.paper_t_end if paper else case.t_end
    t = np.arange(0.0, t_end, 0.01)
    cols = [np.cos(2 * math.pi * t / mod.WAVE.period) * mod.WAVE.height]
    xs = mod.layout(length).values()
    header = ["t [s]"] + [f"eta_x{x:.2f} [m]" for x in xs] + ["paddle_x [m]"]
    table = np.column_stack([t] + cols * len(xs) + [np.zeros_like(t)])
    r = RunResult("unused", header, table, {"scene": scene}, None)
    m = case.metrics(r, "absorbing")
    t_ret = arrival(2 * length, mod.WAVE, mod.DEPTH)
    # whole periods between the return and the end: 16 (or 15 where the last
    # one ends a hair past the record)
    assert m["antinode1_periods"] == int((t[-1] - t_ret) / mod.WAVE.period + 1e-9)
    assert m["antinode1_periods"] in (15, 16)


@pytest.mark.slow  # about 13 minutes on one thread: 150 peak periods at dx 0.04 m
def test_irregular_flume_makes_the_target_sea(tmp_path_factory):
    out, results = run_case("irregular_flume", tmp_path_factory)
    common_files(out)
    m = results[None].metrics
    # the record is one repeat period of the signal, so the target's variance
    # is exact over it; what is left is the flume (the same 1-3% height loss
    # as the regular waves over 2 m) and the spectral estimate: 5%
    assert abs(m["hm0_incident_error"]) < 0.05
    # Tp from the S^4-weighted peak of 30 s Welch segments (bins of 0.033 Hz,
    # 4.7% of fp): 5%
    assert abs(m["tp_error"]) < 0.05
    assert m["peak_periods_recorded"] >= 150
    assert abs(m["paddle_mean_over_stroke"]) < 0.05


@pytest.mark.slow  # four variants of about 7 minutes each on one thread
def test_broadband_absorber_absorbs_an_irregular_sea(tmp_path_factory):
    out, _ = run_case("absorbing_irregular", tmp_path_factory)
    for v in ("broadband", "long_wave", "general", "zone"):
        common_files(os.path.join(out, v))
    top = variant_summary(out, ["broadband", "long_wave", "general", "zone"])["metrics"]
    # in front of the wall, after its reflection has come back twice, the
    # incident sea is within 5% of the one the same paddle makes when nothing
    # comes back (the zone run); measured +2.2% (long-wave gain +2.8%)
    assert abs(top["broadband_hm0_vs_zone"]) < 0.05
    # a paddle that does not absorb sends it all back: the sea grows (+76%)
    assert top["general_hm0_vs_zone"] > 0.2
    # the absorbing paddle stays put: within 5% of its stroke (measured 0.4%
    # over these 70 periods, 0.05% over 500 in results/absorbing_irregular_500tp)
    assert abs(variant_metrics(out, "broadband")["paddle_mean_over_stroke"]) < 0.05


def test_absorbing_irregular_short_run(tmp_path_factory):
    """The broadband absorber runs, checkpoints its filter and stays put."""
    out, results = run_case("absorbing_irregular", tmp_path_factory, t_end=30.0,
                            variants=["broadband"])
    info = common_files(os.path.join(out, "broadband"))
    m = results["broadband"].metrics
    # 9 s of record: enough to check that the sea is there and measured
    assert 0.5 * 0.06 < m["hm0_incident_m"] < 1.5 * 0.06
    assert abs(m["paddle_mean_over_stroke"]) < 0.05
    pad = info["scene"]["paddles"][0]
    assert pad["gain"] == "broadband" and pad["broadband_predicted_kr"]["mean"] < 0.05


def test_irregular_flume_short_run(tmp_path_factory):
    """20 peak periods: the sea is made and measured, the paddle stays put."""
    out, results = run_case("irregular_flume", tmp_path_factory, t_end=45.0)
    common_files(out)
    m = results[None].metrics
    # 30 s of record, a seventh of the repeat period: linear theory gives
    # Hm0 = 0.048 m over this window (not Hs); the flume must make that within
    # 10% (the regular waves lose 1-3% at this dx; measured -5.6%)
    assert abs(m["hm0_incident_vs_linear_window"]) < 0.10
    assert abs(m["paddle_mean_over_stroke"]) < 0.1


def test_irregular_flume_calibrates_from_a_finished_run():
    # the committed default-resolution run made 25% of the energy above 2 fp
    # and nearly all of it at the peak: the calibrated sea asks for the
    # short components at up to the gain limit 2 and leaves the peak within 5%
    case = load_case("irregular_flume")
    run = os.path.join(os.path.dirname(__file__), "..", "results", "irregular_flume")
    w = type(case)(calibrate_from=run).wave()
    fp = 1.0 / w.tp
    g = w.calibration_gain
    assert np.all(g[w.f > 2.2 * fp] > 1.5) and np.all(g[w.f > 2.6 * fp] == 2.0)
    assert abs(np.median(g[abs(w.f - fp) < 0.05 * fp]) - 1.0) < 0.05
    assert np.array_equal(w.phase, case.wave().phase)


def test_eurotop_discharge_follows_its_formula():
    import importlib.util
    spec = importlib.util.spec_from_file_location(
        "overtopping_irregular", os.path.join(os.path.dirname(__file__), "..", "cases",
                                              "overtopping_irregular.py"))
    oi = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(oi)
    hm0, tm10, rc = 0.08, 1.3, 0.1
    q, xi = oi.eurotop_discharge(hm0, tm10, 3.0, rc)
    # by hand: xi = (1/3) / sqrt(2 pi Hm0 / (g Tm-1,0^2)) = 1.914; Eq. 5.10
    # gives 0.023 / sqrt(1/3) xi exp(-(2.7 Rc / (xi Hm0))^1.3) = 0.00943,
    # just above its maximum 0.09 exp(-(1.5 Rc / Hm0)^1.3) = 0.00935 (Eq.
    # 5.11), which therefore governs
    assert xi == pytest.approx((1 / 3) / math.sqrt(2 * math.pi * hm0 / (9.81 * tm10 ** 2)))
    brk = 0.023 / math.sqrt(1 / 3) * xi * math.exp(-(2.7 * rc / (xi * hm0)) ** 1.3)
    cap = 0.09 * math.exp(-(1.5 * rc / hm0) ** 1.3)
    assert q == pytest.approx(math.sqrt(9.81 * hm0 ** 3) * min(brk, cap), rel=1e-12)
    lo, _ = oi.eurotop_discharge(hm0, tm10, 3.0, rc, z=-1.645)
    hi, _ = oi.eurotop_discharge(hm0, tm10, 3.0, rc, z=1.645)
    assert lo < q < hi and hi / lo > 2.0  # the band spans a factor of several
    # more freeboard, less water
    assert oi.eurotop_discharge(hm0, tm10, 3.0, 2 * rc)[0] < 0.2 * q


def test_overtopping_irregular_short_run_keeps_its_records(tmp_path_factory):
    """10 s, shorter than the warm-up: the records are written and the
    metrics that need the window are null, not an error (the case's 390 s
    run is in results/overtopping_irregular)."""
    out, results = run_case("overtopping_irregular", tmp_path_factory, t_end=10.0)
    info = common_files(out)
    assert info["metrics"] is None and info["metrics_error"]
    assert info["excluded"] == 0
    # the highest wave's jet lands on the dike's slope: 3.6 celerities of
    # 1.74 m/s, faster than its overtopping and 0.45 m fall into the basin
    # together (5.24 m/s)
    sos = info["speed_of_sound"]
    assert sos["coefsound"] == 32.0
    assert "throws particles off" in sos["reason"]
    assert "overtops" in sos["expected_flows"][1]["flow"]
