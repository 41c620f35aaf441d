"""``scrl ablations`` (starcraft_rl/sweep/ablations.py, report/ablations.py): its variant files, its plan,
its table's numbers, its outputs.

Every variant file is loaded and composed over every experiment it applies to; the table's arithmetic is
checked on fake runs with hand-computed Welch intervals.
"""

from __future__ import annotations

import csv
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from fakeruns import write_fake_run

from starcraft_rl import cli, conf
from starcraft_rl.config import UsageError
from starcraft_rl.sweep import ablations as ab

TESTS = Path(__file__).parent
FAKE_TRAINER = (sys.executable, str(TESTS / "fake_trainer.py"))
TODAY = ("default", "end_reward_all", "reward_scale_1", "temperature_scaled", "nfs_window_200",
         "action_time_limit_24", "output_init_random")
"""the variants the counts below are worked out for"""


def rows_of(path: Path) -> list[dict]:
    with open(path) as f:
        return list(csv.DictReader(f))


def study() -> list[str]:
    """conf/ablations.yaml's variants: the published table's rows, in order."""
    conf.register_configs()
    (job,) = cli.preflight("ablations", [])
    return job.config.variants


def today() -> list[ab.Variant]:
    known = ab.load_variants()
    return [known[n] for n in TODAY]


def variant(name: str) -> ab.Variant:
    return ab.load_variants()[name]


def ablations(*overrides: str, **hooks) -> int:
    """``scrl ablations overrides...`` in this process; ``hooks`` go to run_ablations (stand-ins)."""
    return cli.main(["ablations", *overrides], **hooks)


def prepare(*overrides: str, variants) -> ab.Setup:
    conf.register_configs()
    (job,) = cli.preflight("ablations", list(overrides))
    return ab.prepare(job.config, trainer=FAKE_TRAINER, known=variants)


# ---------------------------------------------------------------- the variants as data


def test_the_variant_files_cover_the_issues_choices_once_each():
    names = study()
    assert sorted(names) == sorted(ab.load_variants())  # every file is in the study, and only files
    known = ab.load_variants()
    assert names[0] == "default" and variant("default").overrides == ()
    assert len(names) == len(set(names)) == 16
    keys = {o.split("=")[0] for v in known.values() for o in v.overrides}
    assert keys == {"agent.end_reward", "agent.reward_scale", "agent.temperature_units", "algo.nfs_window",
                    "agent.action_time_limit", "agent.timeout_reward", "latency", "opponent",
                    "algo.output_init_scale", "timing", "formation", "init_output", "init_exploration"}
    assert variant("incremental_output_zero").overrides == ("init_output=zero",)
    assert variant("incremental_exploration_continued").overrides == ("init_exploration=continue",)
    assert variant("builtin_nochase").overrides == ("opponent=builtin_nochase",)
    assert variant("latency_0").overrides == ("latency=0",)
    assert variant("builtin_guard").overrides == ("opponent=builtin_guard",)
    assert variant("formation_line").overrides == ("formation=line",)
    assert variant("end_reward_all").overrides == ("agent.end_reward=all",)
    assert variant("nfs_window_200").learners == ("nfs",)
    assert ab.Variant("all", "", ("algo.nfs_window={games}",)).overrides_for(20000) == ("algo.nfs_window=20000",)
    # 4 base experiments: 13 variants (default included) for Sarsa, 14 for NFS -> 54 cells; the 2
    # incremental ones: the default and the 2 variants of the carrying-over -> 6 more; 180 runs at 3 seeds
    cells = sum(exp.split("_")[-1] in v.learners and exp in v.experiments
                for exp in ab.ALL_EXPERIMENTS for v in known.values())
    assert cells == 60
    incremental = {n for n, v in known.items() if set(v.experiments) & {"6v6_incremental_sarsa"}}
    assert incremental == {"default", "incremental_output_zero", "incremental_exploration_continued"}


def test_every_variant_file_composes_and_its_first_line_is_its_command(tmp_path, monkeypatch):
    """No variant file rots: each loads, its first comment runs it, and its overrides compose over every
    experiment it applies to as ``scrl train`` composes and checks them."""
    monkeypatch.chdir(tmp_path)
    known = ab.load_variants()
    for name in known:
        first = (ab.variant_dir() / f"{name}.yaml").read_text().splitlines()[0]
        assert first == f"# scrl ablations variants=[{name}]"
        cells = prepare(*first[2:].split()[2:], variants=None).plan.cells
        assert cells[0].variant.name == "default" and {c.variant.name for c in cells} == {"default", name}
    p = ab.plan(list(known.values()), ab.ALL_EXPERIMENTS, 1, 100, tmp_path)
    assert len(p.cells) == 60


def test_a_bad_variant_file_is_one_line_naming_it(tmp_path):
    (tmp_path / "typo.yaml").write_text("changes: x\noverride: [latency=0]\n")
    with pytest.raises(UsageError, match="typo.yaml") as e:
        ab.load_variants(tmp_path)
    assert "\n" not in str(e.value) and "override" in str(e.value)
    (tmp_path / "typo.yaml").write_text("changes: x\nlearners: [q]\n")
    with pytest.raises(UsageError, match="learners='q' is not one of"):
        ab.load_variants(tmp_path)


def test_a_variants_overrides_replace_the_base_ones_of_the_same_key():
    assert ab.merged(["games=5", "opponent=builtin"], ["opponent=focus_fire", "latency=0"]) == [
        "games=5", "opponent=focus_fire", "latency=0"]


# ---------------------------------------------------------------- the plan


def test_the_plan_is_every_variant_on_every_learner_it_applies_to_seed_by_seed(tmp_path):
    p = ab.plan(today(), ab.BASE_EXPERIMENTS, 3, 20000, tmp_path / "runs")
    assert len(p.cells) == 6 * 4 + 2  # six variants on all four experiments, the NFS window on two
    assert len(p.runs) == 3 * 26
    assert [r.seed for r in p.runs] == [0] * 26 + [1] * 26 + [2] * 26
    assert [r.scenario for r in p.runs[:26]] == ["6v6"] * 13 + ["3v3"] * 13  # the slow runs first
    assert len({r.name for r in p.runs}) == len(p.runs)
    run = next(r for r in p.runs if r.name == "nfs_window_200/6v6_nfs/seed2")
    assert run.command == ("scrl", "train", "experiment=6v6_nfs", "seed=2", "games=20000", "opponent=builtin",
                           "algo.nfs_window=200", f"runs={tmp_path / 'runs' / 'nfs_window_200'}")
    assert run.folder == tmp_path / "runs" / "nfs_window_200" / "6v6_nfs" / "seed2"
    assert (run.games, run.opponent, run.algo) == (20000, "builtin", "nfs")
    assert not any(r.experiment.startswith("nfs_window_200/") and r.algo == "sarsa" for r in p.runs)
    default = next(r for r in p.runs if r.name == "default/3v3_sarsa/seed0")
    assert default.command[2:] == ("experiment=3v3_sarsa", "seed=0", "games=20000", "opponent=builtin",
                                   f"runs={tmp_path / 'runs' / 'default'}")


def test_incremental_runs_start_from_the_defaults_3v3_run_of_their_seed_which_comes_first(tmp_path):
    known = ab.load_variants()
    chosen = [known["default"], known["incremental_output_zero"], known["reward_scale_1"]]
    p = ab.plan(chosen, ["6v6_incremental_sarsa", "6v6_sarsa"], 2, 20000, tmp_path / "runs")
    # reward_scale_1 does not apply to the incremental experiments; the default's 3v3 runs come along
    assert sorted(f"{c.variant.name}/{c.experiment.name}" for c in p.cells) == [
        "default/3v3_sarsa", "default/6v6_incremental_sarsa", "default/6v6_sarsa",
        "incremental_output_zero/6v6_incremental_sarsa", "reward_scale_1/6v6_sarsa"]
    names = [r.name for r in p.runs]
    assert names[:5] == ["default/6v6_sarsa/seed0", "reward_scale_1/6v6_sarsa/seed0", "default/3v3_sarsa/seed0",
                         "default/6v6_incremental_sarsa/seed0", "incremental_output_zero/6v6_incremental_sarsa/seed0"]
    run = next(r for r in p.runs if r.name == "incremental_output_zero/6v6_incremental_sarsa/seed1")
    start = tmp_path / "runs" / "default" / "3v3_sarsa" / "seed1"
    assert run.after == "default/3v3_sarsa/seed1" and f"init={start}" in run.command
    assert "init_output=zero" in run.command and run.command[-1] == f"runs={tmp_path / 'runs' / 'incremental_output_zero'}"
    own = next(r for r in p.runs if r.name == "default/6v6_incremental_sarsa/seed1")
    assert own.after == "default/3v3_sarsa/seed1" and f"init={start}" in own.command
    with pytest.raises(ValueError, match="must include 'default'"):
        ab.plan(chosen[1:], ["6v6_incremental_sarsa"], 1, 100, tmp_path / "runs")
    # a variant of the incremental start that changes what the start must share is refused up front
    other = ab.Variant("incremental_latency_0", "x", ("latency=0",), experiments=("6v6_incremental_sarsa",))
    with pytest.raises(ValueError, match=r"variant incremental_latency_0: .*latency=2 \(this run: 0\)"):
        ab.plan([known["default"], other], ["6v6_incremental_sarsa"], 1, 100, tmp_path / "runs")


def test_a_variant_may_change_the_opponent_and_the_plan_knows_it(tmp_path):
    other = ab.Variant("focus", "against focus_fire", ("opponent=focus_fire",))
    p = ab.plan([variant("default"), other], ["3v3_sarsa"], 1, 100, tmp_path)
    assert [r.opponent for r in p.runs] == ["builtin", "focus_fire"]
    assert p.runs[1].command.count("opponent=focus_fire") == 1 and "opponent=builtin" not in p.runs[1].command


def test_a_key_this_checkout_lacks_fails_before_any_work_in_one_line(tmp_path, capsys):
    bogus = ab.Variant("bogus", "no such key", ("agent.no_such_key=1",))
    argv = ["games=30", "seeds=2", f"out={tmp_path / 'out'}", "experiments=[3v3_sarsa]"]
    assert ablations(*argv, "variants=[bogus]", trainer=FAKE_TRAINER, variants=[variant("default"), bogus]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("error: variant bogus (agent.no_such_key=1): ")
    assert "no_such_key" in err
    bad_value = ab.Variant("bad", "a value out of range", ("agent.reward_scale=-1",))
    assert ablations(*argv, "variants=[bad]", trainer=FAKE_TRAINER, variants=[variant("default"), bad_value]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "agent.reward_scale=-1" in err and "variant bad" in err
    assert not (tmp_path / "out").exists()


def test_where_things_go(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    two = [variant("default"), variant("reward_scale_1")]  # the whole table, as far as prepare knows
    every = "variants=[default,reward_scale_1]"
    published = prepare("dry_run=true", every, variants=two)
    assert published.out == Path("results/ablations") and published.plan.runs_root == Path("outputs/ablations/runs")
    quick = prepare("games=30", "seeds=2", every, variants=two)
    assert quick.out == Path("outputs/ablations_30games_2seeds")
    assert quick.plan.runs_root == Path("outputs/ablations_30games_2seeds/runs")
    part = prepare("experiments=[3v3_sarsa]", every, variants=two)
    assert part.out == Path("outputs/ablations_20000games_3seeds")  # a partial table never replaces the full one
    assert part.plan.runs_root == Path("outputs/ablations/runs")  # the same runs as the full plan's
    assert {c.experiment.name for c in part.plan.cells} == {"3v3_sarsa"}
    with pytest.raises(UsageError, match="inside results"):
        prepare("runs=results/ablations/runs", every, variants=two)
    with pytest.raises(UsageError, match=r"variants=\[nope\]: not one of default"):
        prepare("variants=[nope]", variants=two)
    with pytest.raises(UsageError, match="experiments='6v6_incremental' is not one of"):
        prepare("experiments=[6v6_incremental]", variants=two)
    assert not Path("results").exists() and not Path("outputs").exists()


# ---------------------------------------------------------------- the numbers


def fake_run(folder: Path, wins: float, draws: float, games: int = 1200, opponent: str = "builtin") -> None:
    """A finished run whose last 1000 games have these win and draw ratios (its first games all lost)."""
    last = 1000
    won = np.zeros(games, dtype=int)
    draw = np.zeros(games, dtype=int)
    won[games - last: games - last + round(wins * last)] = 1
    draw[games - round(draws * last):] = 1
    write_fake_run(folder, won, "3v3", "sarsa", int(folder.name[4:]), opponent=opponent)
    rows = pd.read_csv(folder / "games.csv")
    rows["draw"] = draw
    rows.to_csv(folder / "games.csv", index=False)


def test_the_table_is_each_variants_difference_from_the_default_with_a_welch_interval(tmp_path):
    p = ab.plan([variant("default"), variant("reward_scale_1")], ["3v3_sarsa"], 3, 1200, tmp_path / "runs")
    numbers = {"default": ([0.5, 0.7, 0.6], [0.1, 0.1, 0.1]), "reward_scale_1": ([0.2, 0.4, 0.3], [0.0, 0.2, 0.1])}
    for run in p.runs:
        v = run.experiment.split("/")[0]
        fake_run(run.folder, numbers[v][0][run.seed], numbers[v][1][run.seed])
    rows, missing = ab.write_outputs(p, tmp_path / "out")
    assert missing == []
    default, var = rows
    assert (default.variant, default.seeds, default.win_diff) == ("default", 3, None)
    assert default.win_ratio == pytest.approx(0.6) and default.draw_ratio == pytest.approx(0.1)
    assert var.win_ratio == pytest.approx(0.3) and var.draw_ratio == pytest.approx(0.1)
    # wins: both sides have sample variance 0.01 over 3 seeds: se = sqrt(2 * 0.01/3), df = 4, t = 2.776445
    half = 2.7764451 * math.sqrt(2 * 0.01 / 3)
    assert var.win_diff.diff == pytest.approx(-0.3)
    assert (var.win_diff.low, var.win_diff.high) == pytest.approx((-0.3 - half, -0.3 + half), abs=1e-6)
    assert var.win_diff.df == pytest.approx(4.0) and var.win_diff.excludes_zero
    # draws: no spread in the default's, 0.01 in the variant's: df = 2, t = 4.302653
    half = 4.3026527 * math.sqrt(0.01 / 3)
    assert var.draw_diff.diff == pytest.approx(0.0, abs=1e-12)
    assert (var.draw_diff.low, var.draw_diff.high) == pytest.approx((-half, half), abs=1e-6)
    assert not var.draw_diff.excludes_zero

    out = tmp_path / "out"
    table = rows_of(out / "table.csv")
    assert [(r["variant"], r["seeds"]) for r in table] == [("default", "3"), ("reward_scale_1", "3")]
    assert float(table[1]["win_low"]) == pytest.approx(-0.3 - 2.7764451 * math.sqrt(2 * 0.01 / 3), abs=1e-5)
    assert table[0]["win_diff"] == ""
    md = (out / "table.md").read_text()
    assert "| 3v3_sarsa | reward_scale_1 | 3 | 0.300 | -0.300 [-0.527, -0.073] * | 0.100 | +0.000 [-0.248, +0.248] |" in md
    runs = rows_of(out / "runs.csv")
    assert len(runs) == 6 and {r["games"] for r in runs} == {"1200"}
    assert [float(r["win_ratio_last_1000"]) for r in runs if r["variant"] == "default"] == [0.5, 0.7, 0.6]
    assert (out / "ablations.png").stat().st_size > 10_000


def test_an_unfinished_run_is_left_out_and_named(tmp_path):
    p = ab.plan([variant("default"), variant("reward_scale_1")], ["3v3_sarsa"], 2, 1200, tmp_path / "runs")
    for run in p.runs:
        if run.name != "reward_scale_1/3v3_sarsa/seed1":
            fake_run(run.folder, 0.5, 0.0)
    rows, missing = ab.write_outputs(p, tmp_path / "out")
    assert missing == ["reward_scale_1/3v3_sarsa/seed1"]
    assert rows[1].seeds == 1 and math.isnan(rows[1].win_diff.low) and rows[1].win_diff.diff == pytest.approx(0.0)
    assert "Not finished, left out (1): reward_scale_1/3v3_sarsa/seed1." in (tmp_path / "out" / "table.md").read_text()


# ---------------------------------------------------------------- end to end


def test_the_machinery_runs_skips_finished_runs_and_refuses_another_games_count(tmp_path, capsys):
    argv = ["games=40", "seeds=2", "workers=2", f"out={tmp_path / 'out'}",
            "experiments=[3v3_sarsa,6v6_nfs]", "variants=[nfs_window_200]"]
    assert ablations(*argv, trainer=FAKE_TRAINER, variants=today()) == 0
    out = capsys.readouterr().out
    assert "6 runs (3 variant x experiment cells" in out
    runs = tmp_path / "out" / "runs"
    assert sorted(str(p.parent.relative_to(runs)) for p in runs.rglob("summary.json")) == [
        "default/3v3_sarsa/seed0", "default/3v3_sarsa/seed1", "default/6v6_nfs/seed0", "default/6v6_nfs/seed1",
        "nfs_window_200/6v6_nfs/seed0", "nfs_window_200/6v6_nfs/seed1"]
    assert "algo.nfs_window=200" in (runs / "nfs_window_200" / "6v6_nfs" / "seed1" / "train.log").read_text()
    md = (tmp_path / "out" / "table.md").read_text()
    assert "| 6v6_nfs | nfs_window_200 | 2 |" in md and "| 3v3_sarsa | default | 2 |" in md
    assert (tmp_path / "out" / "ablations.png").exists()
    # the sittings log beside the table, a copy of the runs root's
    assert (tmp_path / "out" / "sweep.json").read_bytes() == (runs / "sweep.json").read_bytes()
    assert ablations(*argv, trainer=FAKE_TRAINER, variants=today()) == 0
    assert "all 6 runs have finished" in capsys.readouterr().out
    assert ablations("games=50", *argv[1:], trainer=FAKE_TRAINER, variants=today()) == 2
    err = capsys.readouterr().err
    assert "holds a 6v6 nfs run of 40 games against builtin (and 5 more run folders)" in err


def test_a_tiny_real_ablation_writes_its_table_and_figure(tmp_path, capsys):
    """scrl train for real: 2 variants x 1 experiment x 2 seeds x 30 games."""
    argv = ["games=30", "seeds=2", "workers=2", f"out={tmp_path}", "experiments=[3v3_sarsa]",
            "variants=[reward_scale_1]"]
    assert ablations(*argv) == 0
    assert "wrote table.md" in capsys.readouterr().out
    runs = rows_of(tmp_path / "runs.csv")
    assert [(r["variant"], r["seed"], r["games"]) for r in runs] == [
        ("default", "0", "30"), ("reward_scale_1", "0", "30"), ("default", "1", "30"), ("reward_scale_1", "1", "30")]
    for r in runs:  # the ratio of each run's own games.csv, as its summary has it
        summary = ab.layout.read_summary(tmp_path / "runs" / r["variant"] / "3v3_sarsa" / f"seed{r['seed']}")
        assert float(r["win_ratio_last_1000"]) == pytest.approx(summary["win_ratio_last_1000"], abs=1e-6)
    md = (tmp_path / "table.md").read_text()
    assert md.count("| 3v3_sarsa |") == 2 and "30 games against `builtin`" in md
    assert (tmp_path / "ablations.png").stat().st_size > 10_000
