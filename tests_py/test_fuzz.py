"""Adversarial input: every argument of the Scene API and of sphtank.waves
is replaced, one (or two) at a time, by hostile values. Only ValueError
(which SphInvalidError is) or another SphError may come out, with a message
that names the parameter; nothing may crash, hang or allocate without bound."""
import math
import random
import warnings

import numpy as np
import pytest

import sphtank as st
from sphtank import waves

HOSTILE = [math.nan, math.inf, -math.inf, -1.0, 0.0, -0.0, 1e-300, 1e300, -1e300, 2 ** 70,
           "abc", "1.0", None, [1.0, 2.0], True, object(), np.float32(np.nan), complex(1, 1)]
DOCUMENTED = (ValueError, st.SphError)

# A small valid scene as (method, positional args, keyword args); the first
# entry is the constructor.
RECIPE = [
    ("Scene", [0.05, 0.3], {}),
    ("tank", [1.5, 0.5], {"x0": 0.0}),
    ("piston", [], {"wave": ("RegularWave", [0.03, 1.0]), "absorbing": True,
                    "feedback_every": 1, "ramp_periods": 1.0, "drift_time": 3.0}),
    ("fill", [], {"level": 0.3, "x0": 0.0, "x1": 1.5}),
    ("fluid_box", [0.2, 0.3, 0.4, 0.4], {}),
    ("solid", [[(1.0, 0.0), (1.4, 0.2), (1.4, 0.0)]], {}),
    ("damping_zone", [1.0, 1.5], {"alpha": 2.0, "tau": 0.2}),
    ("gauge", [0.7], {}),
    ("probe", [0.7, 0.1], {}),
    ("physics", [], {"coefh": 1.0, "alpha": 0.01, "nu": 1e-6, "cfl": 0.2, "coefsound": 10.0,
                     "filter_period": 30, "dt": 5e-5, "sps": True, "kernel": "cubic"}),
]


def slots():
    """(step, position or keyword) of every argument in RECIPE."""
    out = []
    for i, (_, args, kw) in enumerate(RECIPE):
        out += [(i, j) for j in range(len(args))] + [(i, k) for k in kw]
        if "wave" in kw:
            out += [(i, ("wave", 0)), (i, ("wave", 1))]
    return out


def replay(replace):
    """Runs RECIPE with replace[(step, slot)] substituted, then builds."""
    scene = None
    for i, (name, args, kw) in enumerate(RECIPE):
        args = [replace.get((i, j), a) for j, a in enumerate(args)]
        kw = dict(kw)
        for k in kw:
            kw[k] = replace.get((i, k), kw[k])
        if isinstance(kw.get("wave"), tuple):
            wargs = [replace.get((i, ("wave", j)), a) for j, a in enumerate(kw["wave"][1])]
            kw["wave"] = st.RegularWave(*wargs)
        if name == "Scene":
            scene = st.Scene(*args, **kw)
        else:
            getattr(scene, name)(*args, **kw)
    return scene.build()


def expect_documented(fn):
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", st.SteepWaveWarning)
            fn()
    except DOCUMENTED as e:
        assert str(e), "an error must say what is wrong"
        return e
    return None


def test_the_recipe_itself_is_valid():
    built = replay({})
    assert built.counts["fluid"] > 0


@pytest.mark.parametrize("slot", slots(), ids=lambda s: f"{RECIPE[s[0]][0]}-{s[1]}")
def test_each_argument_against_hostile_values(slot):
    for bad in HOSTILE:
        expect_documented(lambda: replay({slot: bad}))


def test_random_pairs_of_hostile_values():
    rng = random.Random(20261214)
    all_slots = slots()
    for _ in range(300):
        a, b = rng.sample(all_slots, 2)
        expect_documented(lambda: replay({a: rng.choice(HOSTILE), b: rng.choice(HOSTILE)}))


def test_messages_name_the_parameter():
    assert "tank length" in str(expect_documented(lambda: replay({(1, 0): -1.0})))
    assert "dx" in str(expect_documented(lambda: replay({(0, 0): math.nan})))
    assert "coefsound" in str(expect_documented(lambda: replay({(9, "coefsound"): "fast"})))
    assert "wave period" in str(expect_documented(lambda: replay({(2, ("wave", 1)): math.inf})))
    # a tank far too large is refused before any memory is taken
    assert "particles" in str(expect_documented(lambda: replay({(1, 0): 1e7})))


WAVE_CALLS = [
    (waves.wave_number, [2.0, 0.5, 9.81]),
    (waves.evanescent_wave_numbers, [2.0, 0.5, 3, 9.81]),
    (waves.evanescent_coefficients, [2.0, 0.5, 3, 9.81]),
    (waves.evanescent_sum, [2.0, 0.5, 9.81]),
    (waves.piston_transfer, [1.0]),
    (waves.flap_transfer, [1.0]),
    (waves.wavelength, [1.2, 0.45]),
    (waves.group_velocity, [1.2, 0.45]),
]


@pytest.mark.parametrize("fn,args", WAVE_CALLS, ids=[f.__name__ for f, _ in WAVE_CALLS])
def test_wave_theory_against_hostile_values(fn, args):
    assert np.all(np.isfinite(fn(*args)))
    for j in range(len(args)):
        for bad in HOSTILE:
            bad_args = list(args)
            bad_args[j] = bad
            result = []
            err = expect_documented(lambda: result.append(fn(*bad_args)))
            if err is None:  # accepted: then the answer must be a number
                assert np.all(np.isfinite(result[0])), (fn.__name__, j, bad)


# --- property-based fuzzing (Hypothesis) --------------------------------------
# `make test` runs a brief profile; `make test-all` sets HYPOTHESIS_PROFILE=long.
hyp = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as hs  # noqa: E402

settings.register_profile("brief", max_examples=60, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("long", max_examples=2000, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(__import__("os").environ.get("HYPOTHESIS_PROFILE", "brief"))

ANY_NUMBER = hs.one_of(hs.floats(allow_nan=True, allow_infinity=True),
                       hs.integers(min_value=-2 ** 70, max_value=2 ** 70),
                       hs.sampled_from(["abc", "", None, True, [1.0]]))
SLOTS = slots()


@given(hs.dictionaries(hs.sampled_from(SLOTS), ANY_NUMBER, min_size=1, max_size=4))
def test_any_scene_gives_a_documented_error_or_a_build(replace):
    expect_documented(lambda: replay(replace))


@given(hs.lists(hs.sampled_from(["--dx", "--t-end", "--threads", "--dt", "--output-every",
                                 "--max-wall", "--checkpoint-every", "--set", "--variant"]),
                min_size=1, max_size=3, unique=True),
       hs.lists(hs.one_of(hs.floats(allow_nan=True, allow_infinity=True).map(repr),
                          hs.text(max_size=8),
                          hs.integers(min_value=-2 ** 40, max_value=2 ** 40).map(str)),
                min_size=3, max_size=3))
def test_any_command_line_exits_with_a_status(tmp_path_factory, flags, values):
    import io
    import contextlib
    from sphtank import cli
    out = str(tmp_path_factory.mktemp("cli"))
    argv = ["run", "still_water", "--out", out, "--quiet"]
    for f, v in zip(flags, values):
        argv += [f, v]
    # every value above is checked as it is parsed; these come last so that a
    # valid draw such as --t-end 1e9 cannot make the run itself endless
    argv += ["--t-end", "0.002", "--max-wall", "30"]
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        try:
            code = cli.main(argv)
        except SystemExit as e:  # argparse's own exits
            code = e.code
    # a status and at most a warning line or two: never a traceback
    assert code in (0, 1, 2, 3), (argv, code, err.getvalue())
    assert "Traceback" not in err.getvalue(), (argv, err.getvalue())
