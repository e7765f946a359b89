"""Robots (shipped names and robot files) with their parameters readable,
the stage and dual-stage models, the version, and the documentation."""
import math
import warnings

import numpy as np
import pytest

import gsp
from conftest import SOURCE_DIR


def test_version_is_the_projects():
    cmake = (SOURCE_DIR / "CMakeLists.txt").read_text()
    assert f"VERSION {gsp.__version__}" in cmake
    assert gsp.version_text.startswith(f"gsp {gsp.__version__}\nkernels: fnv1a64:")


def test_shipped_robots_read_as_their_files():
    assert gsp.robot_names() == ["E1500", "M600"]
    m600 = gsp.Robot("M600")
    assert (m600.name, m600.leg_min, m600.leg_max, m600.leg_damping) == ("M600", 0.4636, 0.8136, 0.0)
    assert m600.plate.mass == 36.5
    np.testing.assert_array_equal(m600.plate.com, [0, 0, 0.12])
    np.testing.assert_array_equal(np.diag(m600.plate.inertia), [1.305, 1.305, 2.566])
    assert m600.legs[0]["cylinder"].mass == 9.65 and set(m600.legs[5]) == {"base_cross", "cylinder", "piston",
                                                                          "top_cross"}
    np.testing.assert_array_equal(m600.gravity, [0, 0, -9.81])
    # The paper's geometry: base joints on a 0.354 m circle, plate joints on a 0.320 m one.
    np.testing.assert_allclose(np.linalg.norm(m600.base_joints[:, :2], axis=1), 0.354, rtol=0, atol=1e-15)
    np.testing.assert_allclose(np.linalg.norm(m600.plate_joints[:, :2], axis=1), 0.320, rtol=0, atol=1e-15)
    assert m600.base_joints.shape == (6, 3) and m600.joint_frame_angle.shape == (6,)
    assert math.isinf(m600.force_limit) or m600.force_limit > 0
    assert m600.text_sha256.startswith("sha256:") and len(m600.text_sha256) == 71 and "built in" in m600.source
    assert any("triangle inequality" in w for w in m600.warnings)


def test_a_robot_file_is_a_robot(tmp_path):
    text = (SOURCE_DIR / "robots" / "M600.toml").read_text().replace('name = "M600"', 'name = "M600 copy"')
    path = tmp_path / "copy.toml"
    path.write_text(text)
    copy = gsp.Robot(str(path))
    assert copy.name == "M600 copy" and copy.source == str(path)
    np.testing.assert_array_equal(gsp.Stage(copy).param, gsp.Stage("M600").param)
    np.testing.assert_array_equal(gsp.Stage(str(path)).param, gsp.Stage("M600").param)
    assert gsp.Robot.from_text(text, "text").name == "M600 copy"
    with pytest.raises(ValueError, match="triangle inequality"):
        gsp.Robot(str(path), strict_inertia=True)


def test_robot_warnings_are_warnings_once(tmp_path):
    path = tmp_path / "warned.toml"
    path.write_text((SOURCE_DIR / "robots" / "M600.toml").read_text().replace("M600", "warned"))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        gsp.Robot(str(path))
        gsp.Robot(str(path))
    robot = [w for w in caught if issubclass(w.category, gsp.RobotWarning)]
    assert len(robot) == 2 and issubclass(gsp.RobotWarning, UserWarning)  # the two tensors, once each


def test_stage_model_parameters(e1500, m600):
    assert e1500.param.shape == (256,) and e1500.name == "E1500"
    assert (e1500.leg_min, e1500.leg_max) == (gsp.Robot("E1500").leg_min, gsp.Robot("E1500").leg_max)
    assert e1500.max_condition == 1000
    # Home: level at mid-stroke.
    legs = gsp.inverse_kinematics(m600, m600.home)["lengths"]
    np.testing.assert_allclose(legs, (m600.leg_min + m600.leg_max) / 2, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(m600.home[[0, 1, 3, 4, 5]], 0)


def test_dual_stage_home_holds_plate_2_at_the_goal(dual):
    home = dual.home()
    # docs/model.md section 8: plate 1 at 1.780634 m, the M600 at mid-stroke 0.622366 m above it.
    np.testing.assert_allclose(home[[2, 8]], [1.780634, 0.622366], rtol=0, atol=5e-7)
    np.testing.assert_array_equal(home[8], dual.upper.home[2])
    raised = dual.home([0, 0, 2.5, 0, 0, 0])
    assert abs(raised[2] + raised[8] - 2.5) < 1e-12
    assert dual.mounting == "lab" and dual.lower.name == "E1500" and dual.upper.name == "M600"
    np.testing.assert_array_equal(dual.mount, np.zeros(6))


def test_a_mount_moves_stage_2s_base(dual):
    mounted = gsp.DualStage(mount=[0.05, 0, 0, 0, 0, 0])
    p = dual.home()
    U0 = gsp.inverse_dynamics(dual, p, None, np.zeros(12))
    U1 = gsp.inverse_dynamics(mounted, p, None, np.zeros(12))
    # The M600's weight 5 cm forward: the E1500's front legs carry more.
    assert np.max(np.abs(U1[:6] - U0[:6])) > 1 and np.allclose(U1[6:], U0[6:], rtol=1e-12)
    np.testing.assert_array_equal(mounted.mount, [0.05, 0, 0, 0, 0, 0])
    np.testing.assert_allclose(mounted.home()[0] + 0.05 + mounted.home()[6], 0, rtol=0, atol=1e-12)


def test_deck_model(m600):
    deck = gsp.DualStage.on_deck("M600", lever_arm=[0, 0, 10.5])
    assert deck.mounting == "deck"
    np.testing.assert_allclose(deck.deck_goal()[2], 10.5 + m600.home[2], rtol=0, atol=1e-12)
    with pytest.raises(ValueError, match="lab's dual stage"):
        gsp.forward_dynamics(deck, np.zeros(12), None, np.zeros(12))


def test_help_is_enough_to_call_them():
    for function, words in [(gsp.forward_dynamics, ["(N, 12)", "m/s^2", "rad", "world", "N, + extends"]),
                            (gsp.inverse_dynamics, ["U (N", "(N, 6)"]),
                            (gsp.task_space_model, ["Mbar", "Cbar_pd", "Pbar", "kg m^2"]),
                            (gsp.inverse_kinematics, ["(18, 6)", "base frame"]),
                            (gsp.simulate, ["control_rate", "p2_world", "(N, 12)", "metrics.json"]),
                            (gsp.ship_motion, ["heave", "sea_state", "port"]),
                            (gsp.operability, ["max_leg_speed: largest |leg rate|", "(0, 1000] m/s", "workability", "max_angle_error_deg"])]:
        doc = function.__doc__
        for word in words:
            assert word in doc, (function.__name__, word)
    assert "leg" in gsp.WorkspaceError.__doc__ and "Units are SI" in gsp.__doc__


def test_the_shipped_robots_findings_are_stated_not_warned():
    """The published data's inertia findings are in Robot.warnings (and `gsp
    robot check`), not a warning at every load or run; strict_inertia makes
    them errors wherever a robot is loaded."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        robot = gsp.Robot("M600")
        gsp.simulate(duration=0.1, runs=["computed-torque"])
    assert not [w for w in caught if issubclass(w.category, gsp.RobotWarning)]
    assert len(robot.warnings) == 2 and all("triangle inequality" in w for w in robot.warnings)
    with pytest.raises(ValueError, match="triangle inequality"):
        gsp.simulate(duration=0.1, strict_inertia=True)
    with pytest.raises(ValueError, match="triangle inequality"):
        gsp.operability(hs=[1], tp=[8], headings=[180], duration=0.1, strict_inertia=True)


def test_a_robot_object_is_taken_wherever_a_robot_is(tmp_path):
    """A gsp.Robot, and a changed copy of one, stand where a robot's name
    does: the same runs as its file, and its change has its effect."""
    m600 = gsp.Robot("M600")
    by_object = gsp.simulate(duration=0.2, runs=["computed-torque"], upper=m600)
    by_name = gsp.simulate(duration=0.2, runs=["computed-torque"], upper="M600")
    np.testing.assert_array_equal(by_object["runs"]["computed-torque"]["series"]["U"],
                                  by_name["runs"]["computed-torque"]["series"]["U"])
    heavy = m600.replace(payload={"mass": 20.0, "com": [0, 0, 0.05], "inertia": np.diag([0.2, 0.2, 0.3])})
    assert heavy.payload.mass == 20.0 and "payload=" in heavy.source and heavy.text_sha256 != m600.text_sha256
    assert m600.payload.mass == 0  # the original is unchanged
    # Plate 1 still (scale 0): the M600's legs carry the payload as the static model says.
    still = [gsp.simulate(duration=0.5, runs=["computed-torque"], scale=0, upper=robot)
             ["runs"]["computed-torque"]["series"]["U"][-1, 6:] for robot in (heavy, m600)]
    static = [gsp.inverse_dynamics(d, d.home(), None, np.zeros(12))[6:]
              for d in (gsp.DualStage(upper=heavy), gsp.DualStage())]
    assert np.sum(still[0] - still[1]) == pytest.approx(np.sum(static[0] - static[1]), rel=1e-3)
    np.testing.assert_array_equal(gsp.Stage(heavy).param, gsp.Stage(heavy).param)
    cases = gsp.operability(hs=[0.5], tp=[8], headings=[180], duration=0.2, upper=heavy)
    assert cases["workable"].shape == (1,)
    with pytest.raises(ValueError, match="length_min .* must be less than length_max"):
        m600.replace(leg_max=0.1)
    with pytest.raises(TypeError, match="leg_mx"):
        m600.replace(leg_mx=1.0)
    with pytest.raises(ValueError, match="on the deck there is no lower stage"):
        gsp.simulate(duration=0.2, mounting="deck", lower=gsp.Robot("E1500"))


def test_a_plant_that_is_not_the_controllers_model():
    """plant_upper= (a name, a file or a gsp.Robot) is what is simulated; the
    controllers keep upper's parameters: an unknown payload is a steady error."""
    nominal = gsp.simulate(duration=1, runs=["computed-torque"])
    same = gsp.simulate(duration=1, runs=["computed-torque"], plant_upper="M600")
    np.testing.assert_array_equal(nominal["runs"]["computed-torque"]["series"]["U"],
                                  same["runs"]["computed-torque"]["series"]["U"])
    heavy = gsp.Robot("M600").replace(payload={"mass": 10.0, "com": [0, 0, 0.05], "inertia": np.diag([0.1, 0.1, 0.15])})
    loaded = gsp.simulate(duration=1, runs=["computed-torque"], plant_upper=heavy)
    error = loaded["runs"]["computed-torque"]["metrics"]["stage2"]["mean_position_error_m"]
    assert error > 100 * nominal["runs"]["computed-torque"]["metrics"]["stage2"]["mean_position_error_m"]
