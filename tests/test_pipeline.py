"""End to end on a tiny budget: the real sweep (six experiments, one seed, 60 games each), then the report."""

from __future__ import annotations

import csv
import importlib.util
import json

import pytest

from starcraft_rl.sweep import main as sweep

TRAINER = importlib.util.find_spec("starcraft_rl.run.train") is not None and importlib.util.find_spec(
    "starcraft_rl.cli"
)

pytestmark = pytest.mark.skipif(
    not TRAINER, reason="starcraft_rl.run.train / starcraft_rl.cli (scrl train) not there yet"
)

GAMES = 60


def test_the_whole_pipeline_on_a_tiny_budget(tmp_path, capsys):
    code = sweep.main(["--games", str(GAMES), "--seeds", "1", "--workers", "2", "--out", str(tmp_path)])
    out = capsys.readouterr().out
    assert code == 0, out
    runs = tmp_path / "runs"
    for name in (
        "3v3_sarsa",
        "3v3_nfs",
        "6v6_sarsa",
        "6v6_nfs",
        "6v6_incremental_sarsa",
        "6v6_incremental_nfs",
    ):
        folder = runs / name / "seed0"
        summary = json.loads((folder / "summary.json").read_text())
        assert summary["complete"] and summary["games"] == summary["games_target"] == GAMES, name
        assert (summary["scenario"], summary["algo"]) == (name[:3], name.rsplit("_", 1)[1])
        assert (summary["init"] is not None) == ("incremental" in name)
        rows = list(csv.DictReader((folder / "games.csv").read_text().splitlines()))
        assert len(rows) == GAMES and [int(r["game"]) for r in rows] == list(range(GAMES))
        assert (folder / "train.log").exists() and (folder / ".hydra" / "config.yaml").exists()
    for name in ("fig3.png", "fig4.png", "fig5.png", "table2.csv", "table2.md"):
        assert (tmp_path / name).stat().st_size > 0
    table = list(csv.DictReader((tmp_path / "table2.csv").read_text().splitlines()))
    assert all(r["seeds"] == "1" and r["games_min"] == str(GAMES) for r in table)
    record = json.loads((tmp_path / "sweep.json").read_text())
    assert record["sittings"][0]["runs_trained"] == 6 and record["wall_time_s"] > 0

    # a rerun finds everything finished and trains nothing
    assert sweep.main(["--games", str(GAMES), "--seeds", "1", "--out", str(tmp_path), "--no-report"]) == 0
    assert "0 trained, 6 finished before, 0 failed" in capsys.readouterr().out
