"""gsp.regressor and gsp.base_parameters (docs/model.md section 12)."""
import numpy as np
import pytest

import gsp


def test_the_regressor_times_the_standard_parameters_is_the_inverse_dynamics():
    """J_d^T U from gsp.inverse_dynamics equals Y @ theta on a batch of states."""
    stage = gsp.Stage("E1500")
    rng = np.random.default_rng(27)
    p = stage.home + rng.uniform(-0.03, 0.03, (8, 6))
    pd = rng.uniform(-0.2, 0.2, (8, 6))
    pdd = rng.uniform(-2, 2, (8, 6))
    Y = gsp.regressor(stage, p, pd, pdd)
    assert Y.shape == (8, 6, 202)
    theta = gsp.base_parameters(stage)["theta"].copy()
    for leg in range(6):  # gsp.inverse_dynamics has ideal legs: no reflected mass, no viscous friction
        theta[32 * leg + 30 : 32 * leg + 32] = 0
    U = gsp.inverse_dynamics(stage, p, pd, pdd)
    Jd = gsp.task_space_model(stage, p, pd)["Jd"]
    task = np.einsum("nji,nj->ni", Jd, U)
    assert np.allclose(Y @ theta, task, rtol=0, atol=1e-9 * np.abs(task).max())


def test_the_base_parameters_predict_the_same_forces():
    b = gsp.base_parameters("M600")
    assert len(b["base"]) == 100 and len(b["names"]) == 202
    assert "plate m (kg)" in b["names"]
    Y = gsp.regressor("M600", gsp.Stage("M600").home, np.full(6, 0.1), np.full(6, 1.0))
    assert np.allclose(Y[:, b["base"]] @ b["beta"], Y @ b["theta"], rtol=1e-9)
    with pytest.raises(ValueError, match="samples"):
        gsp.base_parameters("M600", samples=3)
    with pytest.raises(ValueError, match="no robot named"):
        gsp.regressor("dual", np.zeros(12))
