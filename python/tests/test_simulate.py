"""simulate, ship_motion and operability against the CLI's own files for the
same options: the same runs, bit for bit (metrics.json, cases.csv print every
double to round-trip precision; the time series CSV to its printed digits)."""
import csv
import json

import numpy as np
import pytest

import gsp
from conftest import SOURCE_DIR, run_cli

DURATION = 2  # s: enough for every law to move, short for CI

POSE = ["x_m", "y_m", "z_m", "alpha_rad", "beta_rad", "gamma_rad"]


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(row for row in f if not row.startswith("#")))
    return {key: np.array([float(r[key]) for r in rows]) for key in rows[0]}


def compare_time_series(series, path):
    """Each column to the digits the CSV prints (run_files.cpp)."""
    cli = read_csv(path)
    np.testing.assert_allclose(series["t"], cli["t_s"], rtol=0, atol=5e-7)
    for name in ("p1", "p1_ref", "p2_world"):
        ours = np.column_stack([cli[f"{name}_{axis}"] for axis in POSE])
        np.testing.assert_allclose(series[name], ours, rtol=1e-9, atol=1e-15, err_msg=name)
    for name in ("error1_position_m", "error1_angle_rad", "error2_position_m", "error2_angle_rad"):
        np.testing.assert_allclose(series[name.rsplit("_", 1)[0]], cli[name], rtol=1e-5, atol=0, err_msg=name)
    for ours, column, unit in (("legs", "leg_length", "m"), ("leg_rates", "leg_rate", "m_s"),
                               ("leg_accelerations", "leg_accel", "m_s2"), ("U", "leg_force", "N")):
        theirs = np.column_stack([cli[f"{column}_{s}_{i}_{unit}"] for s in (1, 2) for i in range(1, 7)])
        np.testing.assert_allclose(series[ours], theirs, rtol=1e-8, atol=1e-12, err_msg=ours)


@pytest.mark.parametrize("flags, keywords", [
    ([], {}),  # the main job's three runs
    (["--mounting", "deck", "--lever-arm", "0,0,10.5", "--sea-state", "3"],
     {"mounting": "deck", "lever_arm": (0, 0, 10.5), "sea_state": 3}),
    (["--state", "exact", "--scale", "0.05,auto", "--runs", "paper", "computed-torque"],
     {"state": "exact", "scale": (0.05, "auto"), "runs": ["paper", "computed-torque"]}),
])
def test_simulate_makes_the_clis_runs(tmp_path, flags, keywords):
    run_cli("simulate", "--duration", str(DURATION), "--no-plots", "--out", str(tmp_path), *flags)
    result = gsp.simulate(duration=DURATION, **keywords)
    runs = [d.name for d in tmp_path.iterdir() if d.is_dir()]
    assert sorted(result["runs"]) == sorted(runs) and runs
    for key, run in result["runs"].items():
        with open(tmp_path / key / "metrics.json") as f:
            assert run["metrics"] == json.load(f), key
        compare_time_series(run["series"], tmp_path / key / "time_series.csv")
        if run["metrics"]["status"] == "workable":
            assert run["series"]["t"].shape == (DURATION * 100 + 1,)  # a row per output period
        assert run["outcome"].startswith(run["metrics"]["status"])


def test_a_scenario_file_and_keywords_merge_as_on_the_command_line(tmp_path):
    scenario = SOURCE_DIR / "scenarios" / "paper.toml"
    run_cli("simulate", "--scenario", str(scenario), "--duration", "1", "--runs", "computed-torque", "--no-plots",
            "--out", str(tmp_path))
    result = gsp.simulate(scenario=str(scenario), duration=1, runs=["computed-torque"])
    with open(tmp_path / "computed-torque" / "metrics.json") as f:
        assert result["runs"]["computed-torque"]["metrics"] == json.load(f)


def test_a_run_that_reaches_a_limit_is_a_result():
    # Scaled to this run's own motion (no sea-state reference), the paper's
    # law lets the E1500 sag into a stroke (README).
    result = gsp.simulate(duration=2, runs=["paper"], sea_duration=0)
    run = result["runs"]["paper"]
    assert run["metrics"]["status"] == "not workable"
    assert run["metrics"]["limit"]["code"] in ("leg_too_long", "leg_too_short")
    assert run["outcome"].startswith("not workable: stage 2 leg")
    assert len(run["series"]["t"]) < 201  # it ended there


def test_ship_motion_is_the_clis():
    r = run_cli("ship-motion", "--duration", "3", "--step", "0.05", "--sea-state", "5", "--heading", "150")
    cli = read_csv_text(r.stdout)
    ours = gsp.ship_motion(duration=3, step=0.05, sea_state=5, heading=150)
    np.testing.assert_array_equal(ours["t"], cli["time_s"])
    names = ["x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"]
    np.testing.assert_array_equal(ours["pose"], np.column_stack([cli[n] for n in names]))  # printed exactly
    # At given times the motion is sampled exactly; its rates are its derivatives.
    t = np.linspace(0, 3, 301)
    exact = gsp.ship_motion(t, sea_state=5, heading=150)
    np.testing.assert_allclose(exact["pose"][::5], ours["pose"], rtol=0, atol=1e-12)
    central = (exact["pose"][2:] - exact["pose"][:-2]) / (2 * 0.01)
    np.testing.assert_allclose(exact["rate"][1:-1], central, rtol=0, atol=2e-4 * np.max(np.abs(exact["rate"])))


def read_csv_text(text):
    rows = list(csv.DictReader(line for line in text.splitlines() if not line.startswith("#")))
    return {key: np.array([float(r[key]) for r in rows]) for key in rows[0]}


def test_operability_is_the_clis(tmp_path):
    scatter = SOURCE_DIR / "scatter" / "north_atlantic_iacs34.csv"
    run_cli("operability", "--hs", "0.5,3", "--tp", "6,10", "--headings", "180,120", "--duration", "2", "--jobs",
            "1", "--no-plots", "--scatter", str(scatter), "--out", str(tmp_path))
    ours = gsp.operability(hs=[0.5, 3], tp=[6, 10], headings=[180, 120], duration=2, jobs=2, scatter=str(scatter))
    with open(tmp_path / "cases.csv") as f:
        cli = list(csv.DictReader(f))
    assert len(cli) == len(ours["hs_m"]) == 8
    assert list(cli[0]) == [name for name in ours if name not in ("workable", "workability")]
    for k, row in enumerate(cli):
        for name, value in row.items():
            if name in ("outcome", "limit", "cause", "method"):
                assert value == ours[name][k], (k, name)
            else:
                assert float(value) == ours[name][k], (k, name)
        assert (row["outcome"] == "workable") == ours["workable"][k]
    with open(tmp_path / "cases.json") as f:
        workability = json.load(f)["workability"]
    assert [w["heading_deg"] for w in ours["workability"]] == [180, 120]
    for w, theirs in zip(ours["workability"], workability["per_heading"]):
        assert w == theirs


@pytest.mark.parametrize("duration, after", [(3600, 0.5), (240, 2.0)], ids=["planning", "simulating"])
def test_ctrl_c_stops_a_long_simulation(duration, after):
    """The run polls for signals while it computes without the GIL: while it
    plans an hour's reference (15 s of CPU uninterrupted) and while it
    simulates (240 s: about 1 s of planning, then 4 s of simulation)."""
    import os
    import signal
    import threading
    import time

    timer = threading.Timer(after, lambda: os.kill(os.getpid(), signal.SIGINT))
    # The process's CPU time, not the wall clock: a loaded machine stretches
    # the wall time of a step but not its CPU time.
    start = time.process_time()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        gsp.simulate(duration=duration, runs=["computed-torque"], state="exact", components=20, output_period=1)
    # Python would raise it anyway once the call returned: it must return early.
    assert time.process_time() - start < after + 1.5


def test_the_legs_drives_are_in_the_series():
    """Ideal legs give the command as it is; the robots' drives a force
    loop's lag, and friction that takes some of it."""
    ideal = gsp.simulate(duration=1, runs=["computed-torque"])["runs"]["computed-torque"]["series"]
    assert np.array_equal(ideal["drive_force"], ideal["U"])
    assert not ideal["friction"].any()
    driven = gsp.simulate(duration=1, runs=["computed-torque"], actuators="robot", friction_compensation="desired")
    run = driven["runs"]["computed-torque"]
    assert np.abs(run["series"]["friction"]).max() > 50  # N: the legs slide against their drives' friction
    assert not np.array_equal(run["series"]["drive_force"], run["series"]["U"])
    assert 0 < run["metrics"]["stage2"]["rated_force_use"] < 1
    with pytest.raises(ValueError, match="friction_compensation.*ideal"):
        gsp.simulate(duration=1, runs=["computed-torque"], friction_compensation="desired")


def test_integral_action_keeps_the_papers_law_on_the_coupled_plant():
    """Without integral action plate 1 sags below its reference and stage 2's
    legs run past their strokes within the first seconds; with it the law
    holds. Computed torque's K_I at or above K_P K_D is refused."""
    plain = gsp.simulate(duration=3, runs=["paper"])["runs"]["paper"]
    assert plain["outcome"].startswith("not workable")
    held = gsp.simulate(duration=3, runs=["paper"], ki=1000, ki2=1000)["runs"]["paper"]
    assert held["outcome"] == "workable"
    assert held["metrics"]["stage2"]["max_position_error_m"] < 1e-3
    with pytest.raises(ValueError, match="ct_ki.*unstable"):
        gsp.simulate(duration=1, runs=["computed-torque"], ct_ki=250000)
