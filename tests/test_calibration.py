"""The calibration table (``scrl calibration``, run/calibration.py, ``make calibration``), end to end on a tiny
budget."""

from __future__ import annotations

import pytest

from starcraft_rl import cli
from starcraft_rl.config import DuelConfig
from starcraft_rl.run.calibration import SCENARIOS, blue_players
from starcraft_rl.run.duel import run_duel


def calibration(*overrides: str) -> int:
    return cli.main(["calibration", *overrides])


def _rows(text: str) -> list[list[str]]:
    return [[c.strip() for c in line.strip("|").split("|")] for line in text.splitlines() if line.startswith("| `")]


def test_the_calibration_writes_one_row_per_player_and_scenario_with_the_duels_numbers(tmp_path):
    out = tmp_path / "sub" / "calibration.md"
    assert calibration("games=5", "workers=1", f"out={out}") == 0
    rows = _rows(out.read_text())
    players = ("focus_fire", "builtin", "attack_closest", "attack_weakest", "kiter", "random", "no_overkill",
               "weakest_closest", "evader")
    assert blue_players() == players
    assert [(r[0], r[1]) for r in rows] == [(f"`{p}`", s) for p in players for s in SCENARIOS]
    real = {(r[0].strip("`"), r[1]): r[6] for r in rows if r[6]}
    assert real == {("attack_closest", "15v16"): "0.81", ("weakest_closest", "15v16"): "0.10",
                    ("no_overkill", "15v16"): "0.68"}
    for blue, scenario in (("weakest_closest", "3v3"), ("no_overkill", "15v16")):
        s = run_duel(DuelConfig(scenario=scenario, blue=blue, red="builtin", games=5, seed=0, progress=False))
        row = next(r for r in rows if r[0] == f"`{blue}`" and r[1] == scenario)
        assert row[2:6] == [f"{s['wins'] / 5:.3f}", f"{s['draws'] / 5:.3f}", f"{s['losses'] / 5:.3f}",
                            f"{s['win_rate_low']:.3f} to {s['win_rate_high']:.3f}"]
    again = tmp_path / "again.md"
    assert calibration("games=5", "workers=2", f"out={again}") == 0
    assert again.read_bytes() == out.read_bytes()  # the same file on any number of workers
    assert sorted(p.name for p in out.parent.iterdir()) == ["calibration.md"]  # no temporary left


@pytest.mark.parametrize(("args", "named"), [(["games=0"], "games=0"), (["games=x"], "'x'"),
                                             (["workers=0"], "workers=0"), (["seed=-1"], "seed=-1"),
                                             (["--games", "5"], "--games"), (["out=table.txt"], "ending in .md")])
def test_bad_input_is_one_line_exit_2_and_no_file(tmp_path, capsys, args, named):
    out = [f"out={tmp_path / 'c.md'}"] if not args[0].startswith("out=") else [f"out={tmp_path / args[0][4:]}"]
    argv = [a for a in args if not a.startswith("out=")] + out
    assert calibration(*argv) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and named in err, err
    assert list(tmp_path.iterdir()) == []
