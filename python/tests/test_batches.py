"""A batch is the same as its rows one by one (bit for bit: the same C++
calls), single states broadcast over a batch, an empty batch is empty, and
a batch is computed without the GIL."""
import threading
import time

import numpy as np
import pytest

import gsp
from conftest import random_dual_states, random_stage_states

N = 8


def one_by_one(function, *batches, **kw):
    rows = [function(*(b[k] for b in batches), **kw) for k in range(len(batches[0]))]
    if isinstance(rows[0], dict):
        return {key: np.stack([r[key] for r in rows]) for key in rows[0]}
    return np.stack(rows)


def assert_same(batch, rows):
    if isinstance(batch, dict):
        assert batch.keys() == rows.keys()
        for key in batch:
            np.testing.assert_array_equal(batch[key], rows[key], err_msg=key)
    else:
        np.testing.assert_array_equal(batch, rows)


@pytest.mark.parametrize("model", ["coupled", "decoupled"])
def test_dual_stage_batches_are_their_rows(dual, model):
    p, pd, U, pdd = random_dual_states(dual, N, np.random.default_rng(3))
    for function, given in [(gsp.forward_dynamics, U), (gsp.inverse_dynamics, pdd)]:
        batch = function(dual, p, pd, given, model=model)
        assert batch.shape == (N, 12)
        assert_same(batch, one_by_one(lambda a, b, c: function(dual, a, b, c, model=model), p, pd, given))
    t = gsp.task_space_model(dual, p, pd, model=model)
    assert t["Jd"].shape == (N, 12, 12) and t["Pbar"].shape == (N, 12)
    assert_same(t, one_by_one(lambda a, b: gsp.task_space_model(dual, a, b, model=model), p, pd))


@pytest.mark.parametrize("name", ["E1500", "M600"])
def test_one_stage_batches_are_their_rows(name):
    stage = gsp.Stage(name)
    rng = np.random.default_rng(4)
    p, pd, U, pdd = random_stage_states(stage, N, rng)
    Q = rng.uniform(-50, 50, (N, 6))
    for function, given in [(gsp.forward_dynamics, U), (gsp.inverse_dynamics, pdd)]:
        batch = function(stage, p, pd, given, Q_plate=Q)
        assert_same(batch, one_by_one(lambda a, b, c, q: function(stage, a, b, c, Q_plate=q), p, pd, given, Q))
    assert_same(gsp.task_space_model(stage, p, pd, Q_plate=Q),
                one_by_one(lambda a, b, q: gsp.task_space_model(stage, a, b, Q_plate=q), p, pd, Q))
    ik = gsp.inverse_kinematics(stage, p, pd)
    assert ik["H"].shape == (N, 18, 6) and ik["Jd"].shape == (N, 6, 6)
    assert_same(ik, one_by_one(lambda a, b: gsp.inverse_kinematics(stage, a, b), p, pd))
    lengths = ik["lengths"]
    assert_same(gsp.forward_kinematics(stage, lengths), one_by_one(lambda d: gsp.forward_kinematics(stage, d), lengths))


def test_a_single_state_serves_every_row(dual):
    p, pd, U, _ = random_dual_states(dual, N, np.random.default_rng(5))
    batch = gsp.forward_dynamics(dual, p, pd[0], U[0])
    assert_same(batch, np.stack([gsp.forward_dynamics(dual, p[k], pd[0], U[0]) for k in range(N)]))


def test_an_empty_batch_is_empty(dual, e1500):
    empty = np.zeros((0, 12))
    assert gsp.forward_dynamics(dual, empty, empty, empty).shape == (0, 12)
    assert gsp.task_space_model(e1500, np.zeros((0, 6)))["Mbar"].shape == (0, 6, 6)


def spin_until(stop):
    """Python work: how many times this loop turned until stop() held."""
    counted = 0
    while not stop():
        counted += 1
    return counted


def test_batches_run_without_the_gil(dual):
    """While a long batch runs in another thread, this one keeps running Python
    at a good share of its own pace; holding the GIL the batch would stop it
    for all but a switch interval (5 ms)."""
    p, pd, U, _ = random_dual_states(dual, 8, np.random.default_rng(6))
    P, PD, UU = (np.repeat(a, 2000, axis=0) for a in (p, pd, U))  # 16,000 states: 0.1 s or more
    t0 = time.perf_counter()
    pace = spin_until(lambda: time.perf_counter() - t0 > 0.05) / (time.perf_counter() - t0)
    done = threading.Event()
    took = []

    def batch():
        start = time.perf_counter()
        gsp.forward_dynamics(dual, P, PD, UU)
        took.append(time.perf_counter() - start)
        done.set()

    worker = threading.Thread(target=batch)
    worker.start()
    counted = spin_until(done.is_set)
    worker.join()
    assert took[0] > 0.05, took
    share = counted / (pace * took[0])
    assert share > 0.25, f"this thread ran at {share:.0%} of its pace while the batch ran"
