"""``scrl unit-types`` (starcraft_rl/sweep/unit_types.py, report/unit_types.py): the calibration's rule,
the plan's commands, where things go, bad input, and the whole study on a tiny budget with real games."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from starcraft_rl import cli
from starcraft_rl.config import DuelConfig, EvaluateConfig, UnitTypesConfig
from starcraft_rl.report import unit_types as report
from starcraft_rl.run import layout
from starcraft_rl.sim.settings import parse_armies
from starcraft_rl.sweep import unit_types as ut

Army = report.Army


def cell(m: int, n: int, wins: int, games: int = 100, enemy: str = "zergling") -> report.CalibrationCell:
    return report.CalibrationCell(enemy, m, n, games, wins, 0, games - wins)


def rows_of(path: Path) -> list[dict]:
    with open(path) as f:
        return list(csv.DictReader(f))


def test_the_army_is_the_cell_nearest_even():
    assert ut.choose([cell(3, 4, 54), cell(4, 5, 40), cell(2, 2, 89)]) == Army("zergling", 3, 4)
    # 0.54 and 0.46 are both 0.04 from even: the larger fight (4 + 5 units)
    assert ut.choose([cell(3, 4, 54), cell(4, 5, 46), cell(2, 2, 89)]) == Army("zergling", 4, 5)
    # as far from even and as many units: the more marines
    assert ut.choose([cell(3, 3, 60), cell(4, 2, 40)]) == Army("zergling", 4, 2)


def test_the_calibration_raises_the_enemies_until_the_marines_win_nothing():
    played: list[DuelConfig] = []

    def play(cfg: DuelConfig) -> dict:  # the marines win while they outnumber the enemies
        played.append(cfg)
        m, n = (len(side) for side in parse_armies(cfg.scenario))
        wins = cfg.games if m > n else 0
        return {"games": cfg.games, "wins": wins, "draws": 0, "losses": cfg.games - wins}

    cells = ut.calibrate("zealot", 10, 1, play, most=3)
    assert [(c.marines, c.enemies, c.wins) for c in cells] == [
        (1, 1, 0), (2, 1, 10), (2, 2, 0), (3, 1, 10), (3, 2, 10), (3, 3, 0)]
    assert [c.scenario for c in played] == ["1marine_vs_1zealot", "2marine_vs_1zealot", "2marine_vs_2zealot",
                                            "3marine_vs_1zealot", "3marine_vs_2zealot", "3marine_vs_3zealot"]
    assert {(c.blue, c.red, c.seed, c.games) for c in played} == {("builtin", "builtin", 0, 10)}


def test_an_army_is_named_by_its_scenarios_one_spelling():
    assert ut.MARINE_ARMY.scenario == "6v6" and ut.MARINE_ARMY.units == 12
    assert Army("hydralisk", 3, 2).scenario == "3marine_vs_2hydralisk"
    assert parse_armies("3marine_vs_2hydralisk") == (("marine",) * 3, ("hydralisk",) * 2)


def test_the_plan_trains_each_army_from_scratch_and_from_the_published_6v6_networks(tmp_path):
    start = Path("results/builtin/runs")
    runs = ut.plan([Army("zealot", 6, 2), ut.MARINE_ARMY], 2, 100, tmp_path / "runs", start)
    assert len(runs) == 2 * 2 * 2 * 2  # armies x starts x learners x seeds
    assert [r.seed for r in runs] == [0] * 8 + [1] * 8
    # in a seed: the larger army first, NFS (slower) before Sarsa
    assert [r.name for r in runs[:4]] == ["fresh/6v6_nfs/seed0", "carried/6v6_incremental_nfs/seed0",
                                          "fresh/6v6_sarsa/seed0", "carried/6v6_incremental_sarsa/seed0"]
    carried = next(r for r in runs if r.name == "carried/6marine_vs_2zealot_incremental_nfs/seed1")
    assert carried.folder == tmp_path / "runs" / "carried" / "6marine_vs_2zealot_incremental_nfs" / "seed1"
    assert carried.command[1:] == (
        "train", "algo=nfs", "algo.precision=float64", "scenario=6marine_vs_2zealot", "opponent=builtin",
        "games=100", "seed=1", "init=results/builtin/runs/6v6_nfs/seed0", f"runs={tmp_path / 'runs' / 'carried'}")
    fresh = next(r for r in runs if r.name == "fresh/6marine_vs_2zealot_sarsa/seed0")
    assert not any(a.startswith("init=") for a in fresh.command) and fresh.command[-1] == f"runs={tmp_path / 'runs' / 'fresh'}"
    assert {(r.opponent, r.games) for r in runs} == {("builtin", 100)}
    assert {r.config.algo.precision for r in runs} == {"float64"}


def test_the_published_settings_go_to_results_and_any_others_to_outputs():
    published = ut.prepare(UnitTypesConfig())
    assert published.out == Path("results/unit-types") and published.runs_root == Path("outputs/unit-types/runs")
    assert published.enemies == ("firebat", "vulture", "zergling", "hydralisk", "zealot", "dragoon")
    quick = ut.prepare(UnitTypesConfig(games=30, seeds=1))
    assert quick.out == Path("outputs/unit-types_30games_1seeds") and quick.runs_root == quick.out / "runs"
    part = ut.prepare(UnitTypesConfig(enemies=["zealot"]))
    assert part.out == Path("outputs/unit-types_20000games_3seeds")  # a partial table never replaces the full one
    assert part.runs_root == Path("outputs/unit-types/runs")  # the same runs as the full study's


@pytest.mark.parametrize(("argv", "says"), [
    (["enemies=[scv]"], "enemies='scv' is not one of firebat, vulture, zergling, hydralisk, zealot, dragoon"),
    (["enemies=[marine]"], "enemies='marine' is not one of firebat, vulture, zergling, hydralisk, zealot, dragoon"),
    (["enemies=[]"], "enemies=[]: name at least one of firebat, vulture, zergling, hydralisk, zealot, dragoon"),
    (["games=0"], "games=0"),
    (["start=/nonexistent/runs"], "start=/nonexistent/runs: /nonexistent/runs/6v6_sarsa/seed0 is not a finished run"),
    (["runs=results/unit-types/runs"], "runs=results/unit-types/runs: the run folders do not go inside results/"),
])
def test_bad_input_is_one_line_and_writes_nothing(tmp_path, capsys, argv, says):
    out = tmp_path / "out"
    assert cli.main(["unit-types", *argv, f"out={out}"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and says in err and len(err.splitlines()) == 1, err
    assert not out.exists()


def test_a_tiny_real_study_writes_its_tables_and_figure(tmp_path, capsys):
    """Real duels and scrl train runs: 20 games a run, 4 a duel, one enemy type, one seed."""
    out = tmp_path / "out"
    argv = ["unit-types", "games=20", "seeds=1", "duel_games=4", "eval_games=4", "enemies=[zealot]", "workers=2",
            f"out={out}"]
    assert cli.main(argv) == 0
    said = capsys.readouterr().out
    assert "8 runs (2 armies x 2 starts x 2 learners x 1 seeds, 20 games each against builtin)" in said

    # the calibration: what calibrate plays and chooses, cell for cell
    cells = ut.calibrate("zealot", 4, 1)
    army = ut.choose(cells)
    assert [(int(r["marines"]), int(r["enemies"]), int(r["wins"])) for r in rows_of(out / "calibration.csv")] == [
        (c.marines, c.enemies, c.wins) for c in cells]
    table = rows_of(out / "table.csv")
    assert [r["scenario"] for r in table] == ["6v6", army.scenario]
    chosen = next(c for c in cells if (c.marines, c.enemies) == (army.marines, army.enemies))
    assert float(table[1]["builtin"]) == pytest.approx(chosen.wins / chosen.games, abs=1e-4)
    # a script's column is its duel against builtin
    kiter = ut._duel(DuelConfig(scenario=army.scenario, blue="kiter", red="builtin", games=4, seed=0, progress=False))
    assert float(table[1]["kiter"]) == pytest.approx(kiter["wins"] / 4, abs=1e-4)
    # the greedy columns are scrl evaluate of the published 6v6 networks on the army
    from starcraft_rl.run.evaluate import evaluate

    greedy = evaluate(EvaluateConfig(run="results/builtin/runs/6v6_nfs/seed0", games=4, opponent="builtin",
                                     scenario=army.scenario, progress=False), log=lambda line: None)
    assert float(table[1]["greedy_nfs"]) == pytest.approx(greedy["win_rate"], abs=1e-4)
    # each learner's column is its runs' own last-1000 ratio, as each summary.json has it
    for start, name in (("fresh", f"{army.scenario}_sarsa"), ("carried", f"{army.scenario}_incremental_sarsa")):
        summary = layout.read_summary(out / "runs" / start / name / "seed0")
        assert summary["complete"] and summary["scenario"] == army.scenario
        assert float(table[1][f"{start}_sarsa"]) == pytest.approx(summary["win_ratio_last_1000"], abs=1e-4)
    assert "init=results/builtin/runs/6v6_sarsa/seed0" in (
        out / "runs" / "carried" / f"{army.scenario}_incremental_sarsa" / "seed0" / "train.log").read_text()
    assert len(rows_of(out / "runs.csv")) == 8
    md = (out / "table.md").read_text()
    assert f"zealot (chosen: **{army.scenario}**)" in md and f"| {army.scenario} |" in md
    assert (out / report.FIGURE).stat().st_size > 10_000
    before = (out / "table.csv").read_bytes()

    # a rerun trains nothing and writes the same table
    assert cli.main(argv) == 0
    assert "all 8 runs have finished" in capsys.readouterr().out
    assert (out / "table.csv").read_bytes() == before
