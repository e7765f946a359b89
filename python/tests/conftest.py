"""What the module's tests share: the CLI as the independent reference
(GSP_EXE, set by CTest; otherwise the build tree's gsp beside the module),
random states inside the workspace, and the shipped robots' known warnings
silenced (gsp.RobotWarning: three of the paper's inertia tensors)."""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import gsp


def pytest_configure(config):
    config.addinivalue_line("filterwarnings", "ignore::gsp.RobotWarning")


def gsp_exe():
    exe = os.environ.get("GSP_EXE")
    if exe:
        return exe
    # python/gsp*.so in the build tree; the command is the build's root.
    return str(pathlib.Path(gsp.__file__).resolve().parent.parent / "gsp")


SOURCE_DIR = pathlib.Path(os.environ.get("GSP_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


def run_cli(*args, stdin=None, check=True):
    """Runs the gsp command; returns the completed process (text)."""
    r = subprocess.run([gsp_exe(), *args], input=stdin, capture_output=True, text=True, timeout=120)
    if check and r.returncode != 0:
        raise AssertionError(f"gsp {' '.join(args)} exited {r.returncode}: {r.stderr}")
    return r


def cli_dynamics(request):
    """`gsp dynamics --json` on one request: the parsed answer and the exit code."""
    r = run_cli("dynamics", "--json", stdin=json.dumps(request), check=False)
    return json.loads(r.stdout), r.returncode


@pytest.fixture(scope="session")
def dual():
    return gsp.DualStage()


@pytest.fixture(scope="session")
def e1500():
    return gsp.Stage("E1500")


@pytest.fixture(scope="session")
def m600():
    return gsp.Stage("M600")


def random_poses(stage, n, rng, spread=1.0):
    """n random poses about the stage's home: +-4 cm and +-3 deg times spread."""
    return stage.home + spread * rng.uniform(-1, 1, (n, 6)) * [0.04, 0.04, 0.04, 0.05, 0.05, 0.05]


def random_stage_states(stage, n, rng):
    """n random (p, pd, U, pdd) well inside the stage's workspace: poses about its home,
    rates to 0.3 m/s and 0.3 rad/s, forces about the static ones, accelerations to 2."""
    p = random_poses(stage, n, rng)
    pd = rng.uniform(-0.3, 0.3, (n, 6))
    still = gsp.inverse_dynamics(stage, p, None, np.zeros(6))
    U = still + rng.uniform(-0.2, 0.2, (n, 6)) * np.abs(still)
    pdd = rng.uniform(-2, 2, (n, 6))
    return p, pd, U, pdd


def random_dual_states(dual, n, rng):
    """The same for the dual stage in its 12 plate coordinates."""
    home = dual.home()
    delta = rng.uniform(-1, 1, (n, 12)) * np.tile([0.03, 0.03, 0.03, 0.04, 0.04, 0.04], 2)
    p = home + delta
    pd = rng.uniform(-0.3, 0.3, (n, 12))
    still = gsp.inverse_dynamics(dual, p, None, np.zeros(12))
    U = still + rng.uniform(-0.2, 0.2, (n, 12)) * np.abs(still)
    pdd = rng.uniform(-2, 2, (n, 12))
    return p, pd, U, pdd


# The largest relative difference of each comparison with the CLI, printed
# after the run (the figure the README quotes).
DIFFERENCES = {}


def assert_agrees(name, ours, reference, tolerance=1e-12):
    """|ours - reference| <= tolerance * max(1, |reference|) entry by entry scale
    (the largest entry of the reference sets the scale of a vector or matrix)."""
    ours, reference = np.asarray(ours, float), np.asarray(reference, float)
    assert ours.shape == reference.shape, (name, ours.shape, reference.shape)
    scale = max(1.0, float(np.max(np.abs(reference))))
    difference = float(np.max(np.abs(ours - reference))) / scale
    DIFFERENCES[name] = max(DIFFERENCES.get(name, 0.0), difference)
    assert difference <= tolerance, f"{name}: relative difference {difference:.3g} > {tolerance:g}"


def pytest_terminal_summary(terminalreporter):
    if DIFFERENCES:
        terminalreporter.write_line("largest relative difference from the C++ runtime (the gsp command):")
        for name, d in sorted(DIFFERENCES.items()):
            terminalreporter.write_line(f"  {name:<40} {d:.3g}")
