"""The module against the C++ runtime through the CLI (`gsp dynamics --json`,
which prints every double to round-trip precision) on random states: forward
and inverse dynamics, J_d, Mbar, the leg lengths and the static forces of one
stage and of the coupled and the decoupled dual stage, to 1e-12."""
import numpy as np
import pytest

import gsp
from conftest import assert_agrees, cli_dynamics, random_dual_states, random_stage_states

STATES = 5  # per system: one CLI process each way (about 20 ms)


@pytest.mark.parametrize("name", ["E1500", "M600"])
def test_one_stage_agrees_with_the_cli(name):
    stage = gsp.Stage(name)
    p, pd, U, pdd = random_stage_states(stage, STATES, np.random.default_rng(16))
    # The whole batch at once: each row must be the CLI's answer for that state.
    ours_pdd = gsp.forward_dynamics(stage, p, pd, U)
    ours_U = gsp.inverse_dynamics(stage, p, pd, pdd)
    model = gsp.task_space_model(stage, p, pd)
    legs = gsp.inverse_kinematics(stage, p)["lengths"]
    still = gsp.inverse_dynamics(stage, p, None, np.zeros(6))
    for k in range(STATES):
        base = {"system": name, "p": p[k].tolist(), "pd": pd[k].tolist()}
        fwd, code = cli_dynamics({**base, "mode": "forward", "U": U[k].tolist()})
        assert code == 0, fwd
        inv, code = cli_dynamics({**base, "mode": "inverse", "pdd": pdd[k].tolist()})
        assert code == 0, inv
        assert_agrees(f"{name} forward dynamics p''", ours_pdd[k], fwd["pdd"])
        assert_agrees(f"{name} inverse dynamics U", ours_U[k], inv["U"])
        assert_agrees(f"{name} J_d", model["Jd"][k], fwd["Jd"])
        assert_agrees(f"{name} Mbar", model["Mbar"][k], fwd["Mbar"])
        assert_agrees(f"{name} leg lengths", legs[k], fwd["legs"])
        assert_agrees(f"{name} static forces", still[k], fwd["gravity_U"])


@pytest.mark.parametrize("model", ["coupled", "decoupled"])
def test_dual_stage_agrees_with_the_cli(dual, model):
    p, pd, U, pdd = random_dual_states(dual, STATES, np.random.default_rng(1600))
    ours_pdd = gsp.forward_dynamics(dual, p, pd, U, model=model)
    ours_U = gsp.inverse_dynamics(dual, p, pd, pdd, model=model)
    task = gsp.task_space_model(dual, p, pd, model=model)
    still = gsp.inverse_dynamics(dual, p, None, np.zeros(12), model=model)
    legs = np.hstack([gsp.inverse_kinematics(dual.lower, p[:, :6])["lengths"],
                      gsp.inverse_kinematics(dual.upper, p[:, 6:])["lengths"]])
    for k in range(STATES):
        base = {"system": "dual", "model": model, "p": p[k].tolist(), "pd": pd[k].tolist()}
        fwd, code = cli_dynamics({**base, "mode": "forward", "U": U[k].tolist()})
        assert code == 0, fwd
        inv, code = cli_dynamics({**base, "mode": "inverse", "pdd": pdd[k].tolist()})
        assert code == 0, inv
        assert_agrees(f"dual {model} forward dynamics p''", ours_pdd[k], fwd["pdd"])
        assert_agrees(f"dual {model} inverse dynamics U", ours_U[k], inv["U"])
        assert_agrees(f"dual {model} J_d", task["Jd"][k], fwd["Jd"])
        assert_agrees(f"dual {model} Mbar", task["Mbar"][k], fwd["Mbar"])
        assert_agrees(f"dual {model} static forces", still[k], fwd["gravity_U"])
        assert_agrees("dual leg lengths", legs[k], fwd["legs"])


def test_task_space_terms_give_the_clis_forces(dual):
    """Cbar p' and Pbar, which the CLI does not print, through the forces it does:
    U = J_d^-T (Mbar p'' + Cbar p' + Pbar - Qbar)."""
    p, pd, _, pdd = random_dual_states(dual, 2, np.random.default_rng(7))
    t = gsp.task_space_model(dual, p, pd)
    for k in range(2):
        inv, code = cli_dynamics({"system": "dual", "mode": "inverse", "p": p[k].tolist(), "pd": pd[k].tolist(),
                                  "pdd": pdd[k].tolist()})
        assert code == 0, inv
        rhs = t["Mbar"][k] @ pdd[k] + t["Cbar_pd"][k] + t["Pbar"][k] - t["Qbar"][k]
        # One 12 x 12 solve of our own (cond(J_d) ~ 10): 1e-11 relative.
        assert_agrees("dual Cbar p' and Pbar through U", np.linalg.solve(t["Jd"][k].T, rhs), inv["U"], 1e-11)
