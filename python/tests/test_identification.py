"""gsp.excite and gsp.identify (docs/model.md section 13): an excitation
inside the limits with a lower condition, a record of a heavier plate
identified within its deviations, and the refusals."""
import numpy as np
import pytest

import gsp


def record(robot, excitation, force_noise=0.0, seed=0):
    """What a rig following the excitation exactly records: the legs by
    inverse kinematics, the drives' forces from the robot's own model."""
    t, p, pd, pdd = excitation["t"], excitation["p"], excitation["pd"], excitation["pdd"]
    lengths = gsp.inverse_kinematics(robot, p)["lengths"]
    U = gsp.inverse_dynamics(robot, p, pd, pdd)
    rng = np.random.default_rng(seed)
    return t, lengths, U + force_noise * rng.standard_normal(U.shape)


def test_excite_lowers_the_condition_inside_the_limits():
    x = gsp.excite("M600", evaluations=300, periods=1, rate=200)
    assert x["within_limits"]
    assert x["condition"] < x["start_condition"] / 10
    assert x["p"].shape == (2001, 6) and x["t"][-1] == pytest.approx(10.0)
    # At rest at the home at the period's start and end.
    assert np.allclose(x["p"][0], x["p"][-1]) and np.allclose(x["pd"][0], 0, atol=1e-12)
    with pytest.raises(ValueError, match="harmonics"):
        gsp.excite("M600", harmonics=1)


def test_identify_finds_a_heavier_plate_and_writes_a_physical_robot():
    nominal = gsp.Robot("M600")
    # The plant: ideal legs (gsp.inverse_dynamics has no drives) and a 40 kg payload.
    plant = nominal.replace(payload={"mass": 40.0, "com": [0.02, 0.0, 0.2], "inertia": np.diag([2.0, 2.0, 1.5])})
    x = gsp.excite(nominal, evaluations=300, periods=4, rate=250)
    t, lengths, forces = record(plant, x, force_noise=5.0, seed=3)
    r = gsp.identify(nominal, t, lengths, forces, coulomb=False)
    k = r["names"].index(next(n for n in r["names"] if n.startswith("plate m (kg)")))
    truth = r["nominal"][k] + 40.0
    assert abs(r["estimate"][k] - truth) < 4 * r["sigma"][k]
    assert r["sigma"][k] < 1.0
    assert r["validation_rms_identified"].max() < 0.2 * r["validation_rms_nominal"].max()
    assert "identified" in r["robot_file_text"]
    assert isinstance(r["robot"], gsp.Robot)


def test_identify_refuses_a_still_record_and_bad_arrays():
    stage = gsp.Stage("M600")
    t = np.arange(2000) / 200.0
    lengths = np.tile(gsp.inverse_kinematics("M600", stage.home)["lengths"], (2000, 1))
    forces = np.tile(gsp.inverse_dynamics("M600", stage.home, np.zeros(6), np.zeros(6)), (2000, 1))
    with pytest.raises(ValueError, match="condition number"):
        gsp.identify("M600", t, lengths, forces)
    with pytest.raises(ValueError, match="does not increase"):
        gsp.identify("M600", t[::-1].copy(), lengths, forces)
    bad = lengths.copy()
    bad[5, 2] = 9.0
    with pytest.raises(ValueError, match="row 5"):
        gsp.identify("M600", t, bad, forces)
