"""The sweep: the plan and its order, skipping finished runs, and failures reported while the rest go on.

The command runner is injected (or the trainer replaced by tests/fake_trainer.py), so no training runs.
"""

from __future__ import annotations

import json
import sys
import threading
from pathlib import Path

import pytest
from fakeruns import write_fake_run

from starcraft_rl.sweep import main as sweep

FAKE_TRAINER = (sys.executable, str(Path(__file__).parent / "fake_trainer.py"))
NON_INCREMENTAL = ["3v3_nfs", "3v3_sarsa", "6v6_nfs", "6v6_sarsa"]


@pytest.fixture(scope="module")
def experiments():
    return sweep.load_experiments()


def fake_runner(fail: set[str] = frozenset(), calls: list | None = None):
    """A Runner that writes a finished fake run, or returns exit 3 with a log line for runs in ``fail``."""
    lock = threading.Lock()

    def run(r: sweep.Run) -> int:
        with lock:
            if calls is not None:
                calls.append(r.name)
        r.folder.mkdir(parents=True, exist_ok=True)
        if r.name in fail:
            (r.folder / "train.log").write_text("starting\nValueError: fake failure\n\n")
            return 3
        write_fake_run(
            r.folder, [1, 0] * (r.games // 2), r.experiment[:3], r.experiment.rsplit("_", 1)[1], r.seed
        )
        return 0

    return run


# ---------------------------------------------------------------- the plan


def test_the_plan_is_six_experiments_times_five_seeds_incremental_last(experiments, tmp_path):
    runs = sweep.plan(experiments, seeds=5, out=tmp_path, trainer=("scrl",))
    assert len(runs) == 30
    assert [r.experiment for r in runs[:20]] == [e for e in NON_INCREMENTAL for _ in range(5)]
    assert {r.experiment for r in runs[20:]} == {"6v6_incremental_nfs", "6v6_incremental_sarsa"}
    assert [r.seed for r in runs[:5]] == [0, 1, 2, 3, 4]
    names = [r.name for r in runs]
    for r in runs:
        assert r.folder == tmp_path / "runs" / r.experiment / f"seed{r.seed}"
        assert r.command[:2] == ("scrl", "train") and r.command[-1] == f"hydra.run.dir={r.folder}"
        assert (
            "games=50000" in r.command
            and "opponent=focus_fire" in r.command
            and f"seed={r.seed}" in r.command
        )
        if r.after:  # an incremental run comes after the 3v3 run of its learner and seed
            algo = r.experiment.rsplit("_", 1)[1]
            assert r.after == f"3v3_{algo}/seed{r.seed}" and names.index(r.after) < names.index(r.name)
            assert f"init={tmp_path / 'runs' / f'3v3_{algo}' / f'seed{r.seed}'}" in r.command
            assert "scenario=6v6" in r.command and f"algo={algo}" in r.command
        else:
            assert not any(a.startswith("init=") for a in r.command)


def test_smaller_knobs_give_a_quick_plan(experiments, tmp_path):
    runs = sweep.plan(experiments, seeds=2, out=tmp_path, games=3000, opponent="kiter")
    assert len(runs) == 12
    assert all("games=3000" in r.command and "opponent=kiter" in r.command and r.games == 3000 for r in runs)


def test_selecting_an_incremental_experiment_brings_its_3v3_runs(experiments):
    chosen = sweep.select(experiments, ["6v6_incremental_sarsa"])
    assert list(chosen) == ["3v3_sarsa", "6v6_incremental_sarsa"]
    with pytest.raises(ValueError, match="unknown experiments"):
        sweep.select(experiments, ["7v7_sarsa"])


def test_a_finished_run_is_complete_at_exactly_its_target(tmp_path):
    assert not sweep.is_finished(tmp_path, 100)  # nothing there
    write_fake_run(tmp_path, [1] * 100, games_target=100)
    assert sweep.is_finished(tmp_path, 100)
    assert not sweep.is_finished(tmp_path, 200)  # a run of another budget in the same folder
    write_fake_run(tmp_path, [1] * 50, complete=False)  # games.csv rewritten, old summary left
    (tmp_path / "summary.json").write_text(json.dumps({"games": 50, "games_target": 100, "complete": False}))
    assert not sweep.is_finished(tmp_path, 100)
    (tmp_path / "summary.json").write_text("{not json")
    assert not sweep.is_finished(tmp_path, 100)


# ---------------------------------------------------------------- executing


def test_everything_runs_and_dependencies_wait(experiments, tmp_path):
    runs = sweep.plan(experiments, seeds=2, out=tmp_path, games=10)
    calls: list[str] = []
    outcomes = sweep.execute(runs, workers=3, runner=fake_runner(calls=calls))
    assert [o.status for o in outcomes] == ["done"] * 12
    assert sorted(calls) == sorted(r.name for r in runs)
    for r in runs:
        if r.after:
            assert calls.index(r.after) < calls.index(r.name)
    assert all(o.win_ratio == 0.5 for o in outcomes)


def test_rerunning_skips_finished_runs(experiments, tmp_path):
    runs = sweep.plan(experiments, seeds=2, out=tmp_path, games=10)
    sweep.execute(runs[:5], workers=2, runner=fake_runner())
    calls: list[str] = []
    outcomes = sweep.execute(runs, workers=2, runner=fake_runner(calls=calls))
    assert [o.status for o in outcomes[:5]] == ["finished"] * 5
    assert sorted(calls) == sorted(r.name for r in runs[5:])


def test_a_failed_run_is_reported_and_the_others_go_on(experiments, tmp_path):
    runs = sweep.plan(experiments, seeds=2, out=tmp_path, games=10)
    outcomes = {
        o.run.name: o for o in sweep.execute(runs, workers=2, runner=fake_runner(fail={"3v3_sarsa/seed1"}))
    }
    bad = outcomes["3v3_sarsa/seed1"]
    assert (bad.status, bad.returncode, bad.last_line) == ("failed", 3, "ValueError: fake failure")
    blocked = outcomes["6v6_incremental_sarsa/seed1"]
    assert blocked.status == "blocked" and "3v3_sarsa/seed1" in blocked.last_line
    assert outcomes["6v6_incremental_sarsa/seed0"].status == "done"
    assert sum(o.status == "done" for o in outcomes.values()) == 10


def test_a_crashing_runner_is_a_failed_run_not_a_lost_one(experiments, tmp_path):
    def broken(run):
        raise OSError("no such trainer")

    runs = sweep.plan(sweep.select(experiments, ["3v3_sarsa"]), seeds=1, out=tmp_path, games=10)
    (outcome,) = sweep.execute(runs, workers=1, runner=broken)
    assert outcome.status == "failed" and "no such trainer" in outcome.last_line


def test_exit_zero_without_a_summary_is_a_failure(experiments, tmp_path):
    runs = sweep.plan(sweep.select(experiments, ["3v3_nfs"]), seeds=1, out=tmp_path, games=10)
    (outcome,) = sweep.execute(runs, workers=1, runner=lambda run: 0)
    assert outcome.status == "failed" and "no complete summary.json" in outcome.last_line


# ---------------------------------------------------------------- the command line, with a fake trainer


def test_sweep_main_runs_the_subprocesses_logs_and_records_sittings(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("FAKE_TRAINER_FAIL", "3v3_nfs/seed0")
    argv = ["--games", "40", "--seeds", "2", "--workers", "2", "--out", str(tmp_path)]
    assert sweep.main(argv, trainer=FAKE_TRAINER) == 1
    out = capsys.readouterr().out
    assert out.index("Plan") < out.index("1. ") < out.index("done ")
    assert "FAILED 3v3_nfs/seed0 (failed exit 3): RuntimeError: the fake trainer was told to fail" in out
    assert "blocked 6v6_incremental_nfs/seed0" in out
    log = (tmp_path / "runs" / "3v3_sarsa" / "seed1" / "train.log").read_text()
    assert "OMP_NUM_THREADS=1 NUMBA_NUM_THREADS=1" in log  # one thread a run
    assert "win ratio (last 1000) 0.5" in out or "win ratio (last 1000) 0.4" in out
    assert (tmp_path / "table2.md").exists() and (tmp_path / "fig3.png").exists()

    # second sitting: the failure is gone, finished runs are skipped, sweep.json keeps both sittings
    monkeypatch.delenv("FAKE_TRAINER_FAIL")
    assert sweep.main([*argv, "--no-report"], trainer=FAKE_TRAINER) == 0
    out = capsys.readouterr().out
    assert "2 trained, 10 finished before, 0 failed" in out
    record = json.loads((tmp_path / "sweep.json").read_text())
    assert [s["runs_trained"] for s in record["sittings"]] == [10, 2]
    assert record["sittings"][0]["runs_failed"] == ["3v3_nfs/seed0", "6v6_incremental_nfs/seed0"]
    assert record["wall_time_s"] == pytest.approx(sum(s["wall_time_s"] for s in record["sittings"]), abs=0.11)
    assert record["machine"]["cores"] >= 1 and record["machine"]["python"] and "numpy" in record["machine"]
    assert not record["sittings"][1]["interrupted"]


def test_dry_run_prints_the_plan_and_runs_nothing(tmp_path, capsys):
    assert (
        sweep.main(["--dry-run", "--seeds", "1", "--games", "100", "--out", str(tmp_path)], trainer=("scrl",))
        == 0
    )
    out = capsys.readouterr().out
    assert "6 runs" in out
    assert (
        f"scrl train scenario=6v6 algo=sarsa seed=0 games=100 opponent=focus_fire init={tmp_path}/runs/3v3_sarsa/seed0"
        in out
    )
    assert not (tmp_path / "runs").exists() and not (tmp_path / "sweep.json").exists()


def test_multirun_commands_for_a_hydra_launcher(experiments, tmp_path):
    runs = sweep.plan(sweep.select(experiments, ["6v6_incremental_nfs"]), seeds=3, out=tmp_path, games=20)
    first, incremental = sweep.multirun_commands(
        runs, experiments, tmp_path, "submitit_local", launcher_overrides=["hydra.launcher.timeout_min=5"]
    )
    assert first == (
        "scrl",
        "train",
        "-m",
        "scenario=3v3",
        "algo=nfs",
        "seed=0,1,2",
        "games=20",
        "opponent=focus_fire",
        "hydra/launcher=submitit_local",
        "hydra.launcher.timeout_min=5",
        f"hydra.sweep.dir={tmp_path}/runs/3v3_nfs",
        "hydra.sweep.subdir=seed${seed}",
    )
    assert f"init={tmp_path}/runs/3v3_nfs/seed${{seed}}" in incremental
    assert f"hydra.sweep.dir={tmp_path}/runs/6v6_incremental_nfs" in incremental


def test_only_unfinished_seeds_go_to_the_launcher(experiments, tmp_path):
    runs = sweep.plan(sweep.select(experiments, ["3v3_sarsa"]), seeds=3, out=tmp_path, games=20)
    write_fake_run(runs[1].folder, [1] * 20)
    todo = [r for r in runs if not sweep.is_finished(r.folder, r.games)]
    (cmd,) = sweep.multirun_commands(todo, experiments, tmp_path, "submitit_slurm")
    assert "seed=0,2" in cmd
