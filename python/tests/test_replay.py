"""gsp.replay against the CLI: the page gsp simulate writes into a run folder,
byte for byte, from gsp.simulate's result for the same options (the same
samples kept, rounded as the CSV writes them); a file it did not write is
never replaced."""
import pytest

import gsp
from conftest import run_cli

DURATION = 2  # s


@pytest.mark.parametrize("flags, keywords", [
    ([], {}),
    (["--mounting", "deck", "--lever-arm", "0,0,10.5", "--sea-state", "3"],
     {"mounting": "deck", "lever_arm": (0, 0, 10.5), "sea_state": 3}),
])
def test_replay_is_the_pages_of_the_cli(tmp_path, flags, keywords):
    run_cli("simulate", "--duration", str(DURATION), "--runs", "computed-torque", "--no-plots", "--out",
            str(tmp_path / "cli"), *flags)
    r = gsp.simulate(duration=DURATION, runs=["computed-torque"], **keywords)
    path = tmp_path / "page.html"
    assert gsp.replay(r, str(path)) == str(path)
    assert path.read_bytes() == (tmp_path / "cli" / "computed-torque" / "replay.html").read_bytes()
    gsp.replay(r, str(path), run="computed-torque")  # its own page is replaced


def test_replay_refuses_what_it_did_not_write_and_runs_it_does_not_have(tmp_path):
    r = gsp.simulate(duration=1, runs=["computed-torque"])
    mine = tmp_path / "notes.html"
    mine.write_text("mine\n")
    with pytest.raises(ValueError, match="exists and is not a replay page gsp wrote: not replaced"):
        gsp.replay(r, str(mine))
    assert mine.read_text() == "mine\n"
    with pytest.raises(ValueError, match='the result has no run "paper" \\(it has computed-torque\\)'):
        gsp.replay(r, str(tmp_path / "page.html"), run="paper")
    with pytest.raises(ValueError, match="not a result of gsp.simulate"):
        gsp.replay({}, str(tmp_path / "page.html"))
