"""Bad input is ValueError with the CLI's message, a state outside the
workspace gsp.WorkspaceError naming the leg; wrong shapes, dtypes, NaN and
odd layouts are refused or handled, never a crash."""
import inspect

import numpy as np
import pytest

import gsp
from conftest import cli_dynamics, random_dual_states, run_cli


def cli_error(*args, stdin=None):
    """The CLI's message for bad input: its first stderr line without the command's name."""
    r = run_cli(*args, stdin=stdin, check=False)
    assert r.returncode in (2, 3), r
    line = [l for l in r.stderr.splitlines() if not l.startswith("warning:")][0]
    for prefix in ("gsp dynamics: ", "gsp simulate: ", "gsp: "):
        line = line.removeprefix(prefix)
    return line, r.returncode


def dynamics_error(request):
    import json
    return cli_error("dynamics", stdin=json.dumps(request))


# Shapes, dtypes and values the CLI's JSON cannot express, refused with clear words.
@pytest.mark.parametrize("p, message", [
    (np.zeros(5), '"p" has 5 entries, expected 6'),
    (np.zeros((3, 5)), '"p" must be one state, shape (6,), or a batch, shape (N, 6), got shape (3, 5)'),
    (np.zeros((2, 3, 6)), 'got shape (2, 3, 6)'),
    (np.float64(1.0), 'got shape ()'),
    ([[0.0] * 6, [0.0] * 5], '"p" must be one state'),
    (np.zeros(6, complex), '"p" must hold real numbers, got dtype complex128'),
    (np.array(["0"] * 6), '"p" must hold real numbers, got dtype <U1'),
    (np.zeros(6, bool), 'got dtype bool'),
    (None, 'got dtype object'),
    (np.array([0, 0, np.nan, 0, 0, 0]), '"p"[2] is not finite'),
    (np.array([[0, 0, 1.66, 0, 0, 0], [0, 0, np.inf, 0, 0, 0]]), '"p"[1, 2] is not finite'),
])
def test_bad_arrays_are_value_errors(e1500, p, message):
    with pytest.raises(ValueError) as e:
        gsp.forward_dynamics(e1500, p, None, np.zeros(6))
    assert message in str(e.value)
    assert not isinstance(e.value, gsp.WorkspaceError)


def test_odd_layouts_and_dtypes_are_converted(dual):
    p, pd, U, _ = random_dual_states(dual, 4, np.random.default_rng(12))
    expected = gsp.forward_dynamics(dual, p, pd, U)
    wide = np.zeros((4, 24))
    wide[:, ::2] = p  # every other column: not contiguous
    np.testing.assert_array_equal(gsp.forward_dynamics(dual, wide[:, ::2], pd, U), expected)
    np.testing.assert_array_equal(gsp.forward_dynamics(dual, np.asfortranarray(p), pd, U), expected)
    np.testing.assert_array_equal(gsp.forward_dynamics(dual, p.astype(">f8"), pd, U), expected)  # big-endian
    np.testing.assert_array_equal(gsp.forward_dynamics(dual, p.tolist(), pd, U), expected)
    f32 = p.astype(np.float32)
    np.testing.assert_array_equal(gsp.forward_dynamics(dual, f32, pd, U),
                                  gsp.forward_dynamics(dual, f32.astype(float), pd, U))
    at_rest = gsp.forward_dynamics(dual, p, np.zeros(12, dtype=np.int32), U)
    np.testing.assert_array_equal(at_rest, gsp.forward_dynamics(dual, p, None, U))


def test_batches_of_different_lengths_are_refused(dual):
    p, pd, U, _ = random_dual_states(dual, 4, np.random.default_rng(13))
    with pytest.raises(ValueError, match="the batches differ in length: 4 and 3 rows"):
        gsp.forward_dynamics(dual, p, pd, U[:3])


def test_bad_values_have_the_clis_message(e1500):
    p = [0, 0, 300, 0, 0, 0]
    expected, code = dynamics_error({"system": "E1500", "mode": "forward", "p": p, "pd": [0] * 6, "U": [0] * 6})
    assert code == 2
    with pytest.raises(ValueError) as e:
        gsp.forward_dynamics(e1500, p, None, np.zeros(6))
    assert str(e.value) == expected == '"p"[2] = 300 is outside +-100 (m, rad)'
    expected, _ = dynamics_error({"system": "E1500", "mode": "forward", "p": [0] * 5, "pd": [0] * 6, "U": [0] * 6})
    with pytest.raises(ValueError, match="^" + expected.replace("(", r"\(").replace(")", r"\)") + "$"):
        gsp.forward_dynamics(e1500, [0] * 5, None, np.zeros(6))
    expected, _ = dynamics_error({"system": "dual", "model": "loose", "mode": "forward", "p": [0] * 12,
                                  "pd": [0] * 12, "U": [0] * 12})
    with pytest.raises(ValueError) as e:
        gsp.forward_dynamics("dual", np.zeros(12), None, np.zeros(12), model="loose")
    assert str(e.value) == expected
    expected, _ = dynamics_error({"system": "no-such-robot", "mode": "forward", "p": [0] * 6, "pd": [0] * 6,
                                  "U": [0] * 6})
    with pytest.raises(ValueError) as e:
        gsp.forward_dynamics("no-such-robot", np.zeros(6), None, np.zeros(6))
    assert str(e.value) == expected


def test_a_pose_outside_the_workspace_names_the_leg(e1500, dual):
    p = [0, 0, 3, 0, 0, 0]
    expected, code = dynamics_error({"system": "E1500", "mode": "forward", "p": p, "pd": [0] * 6, "U": [0] * 6})
    assert code == 3
    with pytest.raises(gsp.WorkspaceError) as e:
        gsp.forward_dynamics(e1500, p, None, np.zeros(6))
    assert str(e.value) == expected
    assert isinstance(e.value, ValueError)
    assert (e.value.code, e.value.leg, e.value.stage, e.value.row) == ("leg_too_long", 1, None, None)
    assert e.value.value > e.value.limit == e1500.leg_max

    home = dual.home()
    low = home.copy()
    low[8] -= 0.3  # plate 2 down: the M600's legs below their stroke
    request = {"system": "dual", "mode": "inverse", "p": low.tolist(), "pd": [0] * 12, "pdd": [0] * 12}
    expected, code = dynamics_error(request)
    assert code == 3
    batch = np.stack([home, home, low])
    with pytest.raises(gsp.WorkspaceError) as e:
        gsp.inverse_dynamics(dual, batch, None, np.zeros(12))
    assert str(e.value) == "row 2: " + expected
    assert (e.value.code, e.value.stage, e.value.row) == ("leg_too_short", 2, 2)
    with pytest.raises(gsp.WorkspaceError, match="p\\[6..11\\] \\(plate 2 on plate 1\\) is outside M600"):
        gsp.check_workspace(dual, low)
    assert gsp.check_workspace(dual, batch[:2]) is None


def test_kinematics_errors_have_the_clis_message(m600):
    legs = [0.9, 0.64, 0.64, 0.64, 0.64, 0.64]
    expected, code = cli_error("fk", "--robot", "M600", "--legs", *map(str, legs))
    assert code == 3
    with pytest.raises(gsp.WorkspaceError) as e:
        gsp.forward_kinematics(m600, legs)
    assert str(e.value) == expected
    with pytest.raises(ValueError, match="max_iterations must be within 1..1000"):
        gsp.forward_kinematics(m600, [0.64] * 6, max_iterations=0)


def test_wrong_systems_and_options(e1500, dual):
    with pytest.raises(TypeError, match='"system" must be a gsp.Stage'):
        gsp.forward_dynamics(42, np.zeros(6), None, np.zeros(6))
    with pytest.raises(ValueError, match='"model" is the dual stage'):
        gsp.forward_dynamics(e1500, e1500.home, None, np.zeros(6), model="decoupled")
    with pytest.raises(ValueError, match='"Q_plate" is one stage'):
        gsp.forward_dynamics(dual, dual.home(), None, np.zeros(12), Q_plate=np.zeros(6))
    with pytest.raises(TypeError, match="inverse_kinematics takes one stage"):
        gsp.inverse_kinematics(dual, dual.home())
    with pytest.raises(ValueError, match="max_condition must be within 1..1e8"):
        gsp.Stage("E1500", max_condition=0.5)
    with pytest.raises(TypeError):
        gsp.forward_dynamics(dual, dual.home(), None)  # U missing


def test_bad_robot_files_name_the_file_and_key(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("name = 'bad'\n[geometry]\nbase_radius = -1\n")
    expected, code = cli_error("ik", "--robot", str(bad))
    assert code == 2
    with pytest.raises(ValueError) as e:
        gsp.Robot(str(bad))
    assert str(bad) in str(e.value) and str(e.value) in expected  # the CLI adds "--robot: "
    with pytest.raises(ValueError, match="cannot read the robot file"):
        gsp.Stage(str(tmp_path / "missing.toml"))


@pytest.mark.parametrize("flags, keywords", [
    (["--duration", "-1"], {"duration": -1}),
    (["--runs", "fast"], {"runs": ["fast"]}),
    (["--control-rate", "nan"], {"control_rate": float("nan")}),
    (["--dt", "0.0007"], {"dt": 0.0007}),
    (["--goal", "0", "0", "9", "0", "0", "0"], {"goal": [0, 0, 9, 0, 0, 0]}),
])
def test_bad_simulate_options_have_the_clis_message(tmp_path, flags, keywords):
    expected, code = cli_error("simulate", *flags, "--out", str(tmp_path), "--no-plots")
    assert code == 2
    with pytest.raises(ValueError) as e:
        gsp.simulate(**keywords)
    # The same problem, the keyword named where the CLI names its flag.
    keyword = next(iter(keywords))
    assert str(e.value) == expected.replace(flags[0] + ": ", "simulate(): " + keyword + ": ", 1)


def test_unknown_and_mistyped_keywords_are_type_errors():
    with pytest.raises(TypeError, match="simulate\\(\\) got an unexpected keyword argument 'durations'"):
        gsp.simulate(durations=1)
    with pytest.raises(TypeError, match="unexpected keyword argument 'out'"):
        gsp.simulate(out="results")  # the CLI's files: simulate returns arrays
    with pytest.raises(TypeError, match="simulate\\(\\): force_limits must be True or False, not str"):
        gsp.simulate(force_limits="yes")
    with pytest.raises(TypeError, match="simulate\\(\\): duration must be a number, not str"):
        gsp.simulate(duration="10")
    with pytest.raises(TypeError, match="did you mean duration"):
        gsp.simulate(durration=10)


def test_simulate_has_a_real_signature_from_the_option_table():
    import inspect
    parameters = inspect.signature(gsp.simulate).parameters
    assert parameters["duration"].default == 60.0
    assert parameters["duration"].kind is inspect.Parameter.KEYWORD_ONLY
    assert parameters["mru_heave_period"].default > 0
    assert parameters["hs"].default is None  # the sea state's
    assert parameters["short_crested"].default is False
    assert "out" not in parameters and "no_plots" not in parameters
    assert "mru_heave_period:" in gsp.simulate.__doc__


def test_bad_ship_motion_options_have_the_clis_message():
    expected, code = cli_error("ship-motion", "--hs", "-1")
    assert code == 2
    with pytest.raises(ValueError) as e:
        gsp.ship_motion(hs=-1)
    assert str(e.value) == expected.replace("--hs", "ship_motion(): hs")
    # A refusal found between options names the keyword that set one of them.
    with pytest.raises(ValueError, match=r"^ship_motion\(\): draft: .*below ship.depth"):
        gsp.ship_motion(draft=20, duration=1)
    with pytest.raises(TypeError, match=r"ship_motion\(\): components must be"):
        gsp.ship_motion(components="many")
    assert list(inspect.signature(gsp.ship_motion).parameters)[:3] == ["t", "sea_state", "hs"]
    with pytest.raises(ValueError, match="not both"):
        gsp.ship_motion([0.0, 1.0], duration=2)
    with pytest.raises(ValueError, match='"t"\\[1\\] is not finite'):
        gsp.ship_motion([0.0, np.nan])


def test_bad_operability_options_name_the_keyword():
    with pytest.raises(ValueError, match=r"^operability\(\): hs: must be in \(0, 20\] m, got 25$"):
        gsp.operability(hs=[25])
    with pytest.raises(ValueError, match=r"operability\(\): scale: these cases run at a set scale"):
        gsp.operability(scale="auto")
    with pytest.raises(ValueError, match=r"operability\(\): lower: on the deck there is no lower stage"):
        gsp.operability(mounting="deck", lower="M600")
    with pytest.raises(TypeError, match=r"operability\(\): seeds must be"):
        gsp.operability(seeds=1.5)
    with pytest.raises(TypeError, match="max_leg_sped"):
        gsp.operability(max_leg_sped=1)
    # The grid is bounded by its count before a case is made.
    with pytest.raises(ValueError, match=r"1000 Hs x 1000 Tp x 4 headings x 1 seeds = 4000000 cases, more than the "
                                         r"limit of 100000"):
        gsp.operability(hs=[1] * 1000, tp=[6] * 1000)


def test_a_nul_in_a_file_name_is_shown_not_the_end_of_the_message():
    """what() of a C++ exception ends at a NUL: every message shows one as \\x00."""
    for call, where in [(lambda: gsp.Robot("/tmp/no\x00such.toml"), "robot file"),
                        (lambda: gsp.simulate(scenario="/tmp/no\x00such.toml"), "scenario file"),
                        (lambda: gsp.operability(grid="/tmp/no\x00such.toml"), "grid file")]:
        with pytest.raises(ValueError) as e:
            call()
        assert "no\\x00such.toml" in str(e.value) and where in str(e.value), str(e.value)


def test_arguments_that_match_no_binding_are_one_line():
    """Python's own style, not pybind11's list of signatures and arguments."""
    for call, expected in [(lambda: gsp.forward_dynamics("x"), "forward_dynamics(system, p, pd, U, *"),
                           (lambda: gsp.Stage("M600", max_condition="a"),
                            "Stage(robot, max_condition: float = 1000.0): the arguments do not match, got "
                            "('M600', max_condition='a')"),
                           (lambda: gsp.Robot("M600").replace(5), "Robot.replace(**kwargs): the arguments")]:
        with pytest.raises(TypeError) as e:
            call()
        assert str(e.value).startswith(expected) and "\n" not in str(e.value), str(e.value)
