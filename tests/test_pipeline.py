"""End to end on a tiny budget with the real `scrl train`: the sweep (six experiments, one seed, 60 games
each) then its report; and one `scrl train` followed by `scrl report` of its runs folder."""

from __future__ import annotations

import csv
import json
import os
import subprocess
import sys
from pathlib import Path

from starcraft_rl import cli

GAMES = 60
REPO = Path(__file__).parent.parent


def test_the_whole_pipeline_on_a_tiny_budget(tmp_path, capsys):
    code = cli.main(["sweep", f"games={GAMES}", "seeds=1", "workers=2", f"out={tmp_path}"])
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
        if "incremental" in name:  # from the same seed's 3v3 run of the same sweep, recorded relative
            assert summary["init"] == f"runs/3v3_{name.rsplit('_', 1)[1]}/seed0"
        else:
            assert summary["init"] is None
        rows = list(csv.DictReader((folder / "games.csv").read_text().splitlines()))
        assert len(rows) == GAMES and [int(r["game"]) for r in rows] == list(range(GAMES))
        assert (folder / ".hydra" / "config.yaml").exists()
        # train.log ends with the whole progress line, not one cut to 80 columns
        bar = [ln for ln in (folder / "train.log").read_text().splitlines() if f"{GAMES}/{GAMES}" in ln][-1]
        assert "games/s" in bar and "\u2026" not in bar and "\u2501" * 40 in bar
    for name in ("fig3.png", "fig4.png", "fig5.png", "table2.csv", "table2.md"):
        assert (tmp_path / name).stat().st_size > 0
    table = list(csv.DictReader((tmp_path / "table2.csv").read_text().splitlines()))
    assert all(r["seeds"] == "1" and r["games_min"] == str(GAMES) for r in table)
    record = json.loads((tmp_path / "sweep.json").read_text())
    assert record["sittings"][0]["runs_trained"] == 6 and record["wall_time_s"] > 0

    # a rerun finds everything finished and trains nothing
    assert cli.main(["sweep", f"games={GAMES}", "seeds=1", f"out={tmp_path}", "report=false"]) == 0
    assert "nothing to train, all 6 runs have finished" in capsys.readouterr().out


def test_scrl_train_then_scrl_report_of_its_runs_folder_reports_the_run(tmp_path):
    """Issue 11's done-when: `scrl train scenario=3v3 algo=nfs games=200`, then `scrl report runs=runs`."""
    env = {**os.environ, "PYTHONPATH": str(REPO)}

    def scrl(*args):
        return subprocess.run(
            [sys.executable, "-m", "starcraft_rl.cli", *args],
            cwd=tmp_path,
            capture_output=True,
            text=True,
            check=False,
            env=env,
        )

    trained = scrl("train", "scenario=3v3", "algo=nfs", "games=200", "progress=false")
    assert trained.returncode == 0, trained.stderr
    assert (tmp_path / "runs" / "3v3_nfs" / "seed0" / "summary.json").is_file()
    reported = scrl("report", "runs=runs")
    assert reported.returncode == 0, reported.stderr
    rows = {r["experiment"]: r for r in csv.DictReader((tmp_path / "runs" / "table2.csv").open())}
    assert (rows["3v3_nfs"]["seeds"], rows["3v3_nfs"]["games_min"]) == ("1", "200")
    assert rows["3v3_sarsa"]["seeds"] == "0"
    assert "3v3 NFS" in reported.stdout and "wrote fig3.png" in reported.stdout


def test_make_baselines_on_a_tiny_budget_reports_ppo_beside_the_papers_learners(tmp_path, capsys):
    # the Makefile's command for one opponent, with a tiny budget and a folder of fake paper runs beside
    import fakeruns

    paper = tmp_path / "paper" / "runs"
    fakeruns.write_fake_sweep(paper, games=1000, seeds=2)
    argv = ["sweep", "experiments=[3v3_ppo,6v6_incremental_ppo]", "opponent=builtin", "games=8", "seeds=2",
            "workers=2", f"out={tmp_path / 'b'}", f"beside={paper}"]
    assert cli.main(argv) == 0, capsys.readouterr().out
    runs = tmp_path / "b" / "runs"
    assert sorted(p.name for p in runs.iterdir()) == ["3v3_ppo", "6v6_incremental_ppo"]  # beside: read only
    summary = json.loads((runs / "6v6_incremental_ppo" / "seed1" / "summary.json").read_text())
    assert (summary["algo"], summary["opponent"], summary["init"]) == ("ppo", "builtin", "runs/3v3_ppo/seed1")
    table = {r["experiment"]: r for r in csv.DictReader((tmp_path / "b" / "table2.csv").read_text().splitlines())}
    assert table["3v3_ppo"]["seeds"] == "2" and table["3v3_sarsa"]["seeds"] == "2"  # the latter from beside
    md = (tmp_path / "b" / "table2.md").read_text()
    assert "PPO vs online Sarsa, 3v3" in md and "PPO vs NFS, 6v6 incremental" in md and "3v3 PPO" in md
    assert f"are those in `{paper}`" in md
    assert (tmp_path / "b" / "fig3.png").stat().st_size > 0


def test_every_command_plays_a_mixed_army(tmp_path):
    """Issue 26's done-when, on a tiny budget: duel, train, evaluate, replay, inspect and report on a
    scenario of other types than the marine."""
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    scenario = "2marine+1zealot_vs_3zergling"

    def scrl(*args):
        done = subprocess.run([sys.executable, "-m", "starcraft_rl.cli", *args], cwd=tmp_path,
                              capture_output=True, text=True, check=False, env=env)
        assert done.returncode == 0, (args, done.stderr[-2000:])
        return done

    assert f"{scenario}: focus_fire (blue) vs builtin (red)" in scrl(
        "duel", f"scenario={scenario}", "blue=focus_fire", "red=builtin", "games=20").stdout
    scrl("train", f"scenario={scenario}", "algo=sarsa", "games=30", "opponent=builtin", "progress=false")
    run = tmp_path / "runs" / f"{scenario}_sarsa" / "seed0"
    assert (run / "summary.json").is_file()
    scrl("evaluate", f"run={run}", "games=10", "progress=false")
    scrl("replay", f"run={run}", "out=game.gif")
    scrl("replay", f"scenario={scenario}", "blue=focus_fire", "red=builtin", "out=game.html")
    assert '"labels":["0m","1m","2zt","3zl","4zl","5zl"]' in (tmp_path / "game.html").read_text()
    scrl("inspect", f"scenario={scenario}", "unit=2", "out=grids.png")
    scrl("report", "runs=runs")
    assert f"| {scenario}_sarsa | 1 | 30 |" in (tmp_path / "runs" / "table2.md").read_text()
    assert (tmp_path / "game.gif").stat().st_size > 0 and (tmp_path / "grids.png").stat().st_size > 0
