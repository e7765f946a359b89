"""Round trips: forward kinematics inverts inverse kinematics, forward
dynamics inverts inverse dynamics, and the task-space model's terms give
the forward dynamics; the quick workspace check decides as the exact one."""
import numpy as np
import pytest

import gsp
from conftest import random_dual_states, random_poses, random_stage_states


@pytest.mark.parametrize("name", ["E1500", "M600"])
def test_forward_kinematics_inverts_inverse_kinematics(name):
    stage = gsp.Stage(name)
    p = random_poses(stage, 200, np.random.default_rng(8), spread=3)
    lengths = gsp.inverse_kinematics(stage, p, check_workspace=False)["lengths"]
    inside = np.all((lengths >= stage.leg_min) & (lengths <= stage.leg_max), axis=1)
    assert inside.sum() > 100  # most of them: the round trip needs the strokes
    back, iterations, residual = gsp.forward_kinematics(stage, lengths[inside], full_output=True)
    assert np.max(np.abs(back - p[inside])) < 1e-12  # m, rad
    assert np.all(residual <= 1e-13) and np.all(iterations >= 1)


@pytest.mark.parametrize("model", ["coupled", "decoupled"])
def test_forward_dynamics_inverts_inverse_dynamics(dual, model):
    p, pd, _, pdd = random_dual_states(dual, 50, np.random.default_rng(9))
    U = gsp.inverse_dynamics(dual, p, pd, pdd, model=model)
    back = gsp.forward_dynamics(dual, p, pd, U, model=model)
    # Two 12 x 12 solves (cond(Mbar) ~ 1e3): 1e-9 of the accelerations' 2 m/s^2.
    assert np.max(np.abs(back - pdd)) < 2e-9


def test_task_space_model_gives_forward_dynamics(e1500):
    rng = np.random.default_rng(10)
    p, pd, U, _ = random_stage_states(e1500, 20, rng)
    Q = rng.uniform(-30, 30, (20, 6))
    t = gsp.task_space_model(e1500, p, pd, Q_plate=Q)
    pdd = gsp.forward_dynamics(e1500, p, pd, U, Q_plate=Q)
    for k in range(20):
        rhs = t["Jd"][k].T @ U[k] + t["Qbar"][k] - t["Cbar_pd"][k] - t["Pbar"][k]
        np.testing.assert_allclose(t["Mbar"][k] @ pdd[k], rhs, rtol=0, atol=1e-9 * np.max(np.abs(rhs)))
    np.testing.assert_allclose(t["Mbar"], np.transpose(t["Mbar"], (0, 2, 1)), rtol=0, atol=1e-12)


def test_workspace_check_decides_as_the_exact_condition_number():
    """The module's check skips the SVD where a bound decides: its decisions
    must be the exact 2-norm condition number's (NumPy's SVD) and the strokes'."""
    probe = gsp.Stage("E1500")
    p = random_poses(probe, 400, np.random.default_rng(11), spread=6)
    ik = gsp.inverse_kinematics(probe, p, check_workspace=False)
    condition = np.linalg.cond(ik["Jd"], 2)
    within = np.all((ik["lengths"] >= probe.leg_min) & (ik["lengths"] <= probe.leg_max), axis=1)
    limit = float(np.median(condition[within]))  # half the stroke-feasible poses cross it
    stage = gsp.Stage("E1500", max_condition=limit)
    codes = []
    for k in range(len(p)):
        if abs(condition[k] / limit - 1) < 1e-9:
            continue  # rounding decides
        expected = within[k] and condition[k] <= limit
        try:
            gsp.check_workspace(stage, p[k])
            refused = None
        except gsp.WorkspaceError as e:
            refused = e
        assert (refused is None) == expected, (k, condition[k], limit, refused)
        codes.append("ok" if refused is None else refused.code)
        if refused is not None and within[k]:
            assert refused.code == "near_singularity" and abs(refused.value / condition[k] - 1) < 1e-9
    # Each way of deciding was met: passed, refused by a stroke, refused by the condition.
    assert {"ok", "near_singularity"} <= set(codes) and {"leg_too_short", "leg_too_long"} & set(codes), set(codes)
