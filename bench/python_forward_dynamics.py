#!/usr/bin/env python3
"""The dual stage's forward dynamics on a batch of 10,000 states from Python
(gsp.forward_dynamics, one call: array checks, conversion, the loop without
the GIL) against the same loop in C++ (gsp._bench.forward_dynamics_loop: a
plain loop over the runtime's calls, timed inside C++), in the same process
on the same states; the target is within 1.5x. Also shown: 10,000 calls of
one state each from a Python loop, what the batch saves.

    cmake --build build --target gsp_python_benchmark
    PYTHONPATH=build/python python3 bench/python_forward_dynamics.py [--states 10000] [--repeats 15]

Prints the medians and exits 1 when a ratio misses the target."""
import argparse
import statistics
import sys
import time
import warnings

import numpy as np

import gsp

TARGET = 1.5


def states(dual, n, rng):
    """n states about the scenario's home, inside both workspaces, with the
    forces that hold them still plus +-20 %."""
    p = dual.home() + rng.uniform(-1, 1, (n, 12)) * np.tile([0.03, 0.03, 0.03, 0.04, 0.04, 0.04], 2)
    pd = rng.uniform(-0.3, 0.3, (n, 12))
    still = gsp.inverse_dynamics(dual, p, None, np.zeros(12))
    return p, pd, still * (1 + rng.uniform(-0.2, 0.2, (n, 12)))


def median_seconds(function, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        function()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--states", type=int, default=10000)
    parser.add_argument("--repeats", type=int, default=15)
    args = parser.parse_args()
    warnings.simplefilter("ignore", gsp.RobotWarning)
    dual = gsp.DualStage()
    p, pd, U = states(dual, args.states, np.random.default_rng(2024))

    print(f"{args.states} dual-stage forward dynamics (coupled), median of {args.repeats} ({gsp.__version__})")
    print(f"{'':32} {'Python (ms)':>12} {'C++ loop (ms)':>14} {'ratio':>7} {'us/state':>9}")
    missed = False
    for check in (True, False):
        python = median_seconds(lambda: gsp.forward_dynamics(dual, p, pd, U, check_workspace=check), args.repeats)
        loop = []
        for _ in range(args.repeats):
            pdd, seconds = gsp._bench.forward_dynamics_loop(dual, p, pd, U, True, check)
            loop.append(seconds)
        cxx = statistics.median(loop)
        same = np.array_equal(pdd, gsp.forward_dynamics(dual, p, pd, U, check_workspace=check))
        ratio = python / cxx
        missed = missed or ratio > TARGET or not same
        label = "batch, workspace checked" if check else "batch, check_workspace=False"
        print(f"{label:32} {python * 1e3:12.2f} {cxx * 1e3:14.2f} {ratio:7.3f} {python / args.states * 1e6:9.2f}"
              f"{'' if same else '  (results differ!)'}")
    one_by_one = median_seconds(lambda: [gsp.forward_dynamics(dual, p[k], pd[k], U[k]) for k in range(len(p))], 3)
    print(f"{'one state a call, Python loop':32} {one_by_one * 1e3:12.2f} {'':14} {one_by_one / python:7.2f}x the "
          f"batch")
    print(f"target: the batch within {TARGET}x of the C++ loop: {'missed' if missed else 'met'}")
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
