"""A vessel's RAOs and the screening from Python: gsp.ship_motion and
gsp.operability take vessel=, the screened sweep over every bin of the North
Atlantic is the CLI's, and the stroke sizing's workability at today's stroke
is the sweep's own."""
import csv

import pytest

import gsp
from conftest import SOURCE_DIR, run_cli

SEMISUB = str(SOURCE_DIR / "vessels" / "mss_semisub" / "semisub.toml")
ATLANTIC = str(SOURCE_DIR / "scatter" / "north_atlantic_iacs34.csv")


def test_ship_motion_through_the_semisubmersible():
    m = gsp.ship_motion(vessel=SEMISUB, hs=2, tp=9, heading=180, duration=20)
    assert m["pose"].shape == (2001, 6)
    assert abs(m["pose"][:, 1]).max() < 1e-6  # head seas on a symmetric hull: no sway
    with pytest.raises(ValueError, match="does not say its length scale"):
        gsp.ship_motion(vessel=str(SOURCE_DIR / "vessels" / "mss_semisub" / "semisub.4"))


def test_screened_sweep_is_the_clis_and_the_sizing_repeats_it(tmp_path):
    keywords = dict(mounting="deck", lever_arm=[0, 0, 10.5], vessel=SEMISUB, scatter=ATLANTIC, bins=True,
                    method="screen", headings=[180, 90], size=True)
    ours = gsp.operability(**keywords)
    assert set(ours["method"]) == {"screened"}
    for h in range(2):
        assert ours["stroke"]["today_percent"][h] == pytest.approx(ours["workability"][h]["workable_percent"],
                                                                    abs=1e-9)
    run_cli("operability", "--mounting", "deck", "--lever-arm", "0,0,10.5", "--vessel", SEMISUB, "--scatter", ATLANTIC,
            "--bins", "--method", "screen", "--headings", "180,90", "--no-plots", "--out", str(tmp_path))
    with open(tmp_path / "cases.csv") as f:
        cli = list(csv.DictReader(f))
    assert len(cli) == len(ours["hs_m"])
    for k, row in enumerate(cli):
        assert float(row["screened_use"]) == ours["screened_use"][k]
        assert row["limit"] == ours["limit"][k]
