"""The sweep: the plan and its order, what run folders hold, skipping finished runs, failures reported
while the rest go on, bad input refused up front, the published folder left alone, Ctrl-C and kill -9.

Runs are stand-ins: in-process fake children, or tests/fake_trainer.py in place of ``scrl train``.
"""

from __future__ import annotations

import hashlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from fakeruns import bernoulli_games, write_fake_run, write_fake_sweep

from starcraft_rl import cli, sweep
from starcraft_rl.config import BASELINE_EXPERIMENTS, PAPER_EXPERIMENTS
from starcraft_rl.run import layout
from starcraft_rl.sweep.display import LineDisplay, Tracker
from starcraft_rl.sweep.plan import FolderLock
from starcraft_rl.sweep.pool import SINGLE_THREAD_ENV

TESTS = Path(__file__).parent
FAKE_TRAINER = (sys.executable, str(TESTS / "fake_trainer.py"))
FROM_SCRATCH = ["3v3_nfs", "3v3_sarsa", "6v6_nfs", "6v6_sarsa"]
REPO = TESTS.parent


def scrl_sweep(argv: list[str], **hooks) -> int:
    """``scrl sweep argv`` in this process; ``hooks`` (a stand-in trainer, ...) go to run_sweep."""
    return cli.main(["sweep", *argv], **hooks)


@pytest.fixture(scope="module")
def experiments():
    """The paper's six, as the sweep runs them by default (PAPER_EXPERIMENTS)."""
    return sweep.select(sweep.load_experiments(), PAPER_EXPERIMENTS)


def quick(experiments, games: int):
    """The experiments with their games set, as load_experiments(overrides=["games=..."]) gives them."""
    import dataclasses

    return {k: dataclasses.replace(v, games=games) for k, v in experiments.items()}


class FakeChild:
    """A run that writes its fake folder when it starts (or fails with exit 3)."""

    def __init__(self, run: sweep.Run, fail: bool = False):
        run.folder.mkdir(parents=True, exist_ok=True)
        if fail:
            (run.folder / "train.log").write_text("starting\nValueError: fake failure\n\n")
            self.code = 3
        else:
            write_fake_run(run.folder, [1, 0] * (run.games // 2), run.scenario, run.algo, run.seed)
            self.code = 0

    def poll(self):
        return self.code

    def interrupt(self):
        pass

    terminate = kill = interrupt


def fake_start(fail=frozenset(), calls=None):
    def start(run):
        if calls is not None:
            calls.append(run.name)
        return FakeChild(run, run.name in fail)

    return start


def snapshot(folder: Path) -> dict[str, str]:
    """Every file under ``folder`` with its sha256: equal snapshots mean nothing was lost or changed."""
    return {
        str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(Path(folder).rglob("*"))
        if p.is_file()
    }


# ---------------------------------------------------------------- the plan


def test_the_plan_is_six_experiments_times_five_seeds_incremental_last(experiments, tmp_path):
    runs = sweep.plan(experiments, seeds=5, out=tmp_path, trainer=("scrl",))
    assert len(runs) == 30
    assert [r.experiment for r in runs[:20]] == [e for e in FROM_SCRATCH for _ in range(5)]
    assert {r.experiment for r in runs[20:]} == {"6v6_incremental_nfs", "6v6_incremental_sarsa"}
    assert [r.seed for r in runs[:5]] == [0, 1, 2, 3, 4]
    names = [r.name for r in runs]
    for r in runs:
        assert r.folder == tmp_path / "runs" / r.experiment / f"seed{r.seed}"
        # exactly the experiment file's by-hand command, with the runs root of the sweep
        assert r.command == (
            "scrl",
            "train",
            f"experiment={r.experiment}",
            f"seed={r.seed}",
            f"runs={tmp_path / 'runs'}",
        )
        assert (r.games, r.opponent) == (50000, "focus_fire")
        if r.after:  # an incremental run comes after the 3v3 run of its learner and seed
            algo = r.experiment.rsplit("_", 1)[1]
            assert r.after == f"3v3_{algo}/seed{r.seed}" and names.index(r.after) < names.index(r.name)
            assert (r.scenario, r.algo) == ("6v6", algo)


def test_the_knobs_of_a_quick_sweep_go_into_every_command(tmp_path):
    experiments = sweep.select(sweep.load_experiments(overrides=["games=3000", "opponent=kiter"]), PAPER_EXPERIMENTS)
    runs = sweep.plan(experiments, seeds=2, out=tmp_path, games=3000, opponent="kiter")
    assert len(runs) == 12
    assert all("games=3000" in r.command and "opponent=kiter" in r.command for r in runs)
    assert all((r.games, r.opponent) == (3000, "kiter") for r in runs)


def test_selecting_an_incremental_experiment_brings_its_3v3_runs(experiments):
    chosen = sweep.select(experiments, ["6v6_incremental_sarsa"])
    assert list(chosen) == ["3v3_sarsa", "6v6_incremental_sarsa"]
    with pytest.raises(ValueError, match="unknown experiments 7v7_sarsa"):
        sweep.select(experiments, ["7v7_sarsa"])


def test_the_default_out_is_the_published_folder_only_for_the_published_settings(experiments):
    assert sweep.default_out(experiments, 5, None, None) == Path("results")
    assert sweep.default_out(experiments, 5, 50000, "focus_fire") == Path("results")
    builtin = sweep.select(sweep.load_experiments(overrides=["opponent=builtin"]), PAPER_EXPERIMENTS)
    assert sweep.default_out(builtin, 5, None, "builtin") == Path("results/builtin")
    # the baselines (make baselines) have folders of their own; a mix of both goes under outputs/
    every = sweep.load_experiments(overrides=["opponent=builtin"])
    ppo = sweep.select(every, list(BASELINE_EXPERIMENTS))
    assert set(ppo) == set(BASELINE_EXPERIMENTS)
    assert sweep.default_out(ppo, 5, None, "builtin") == Path("results/baselines/builtin")
    assert sweep.default_out(quick(ppo, 1000), 1, 1000, "builtin") == Path("outputs/baselines_1000games_1seeds_builtin")
    assert sweep.default_out(every, 5, None, "builtin") == Path("outputs/sweep_50000games_5seeds_builtin")
    # the Makefile's quick version, GAMES=1000 SEEDS=1: never results/
    assert sweep.default_out(quick(experiments, 1000), 1, 1000, None) == Path(
        "outputs/sweep_1000games_1seeds"
    )
    assert sweep.default_out(experiments, 2, None, None) == Path("outputs/sweep_50000games_2seeds")
    assert sweep.default_out(builtin, 3, None, "builtin") == Path("outputs/sweep_50000games_3seeds_builtin")


def test_what_a_run_folder_holds(experiments, tmp_path):
    (run,) = sweep.plan(sweep.select(quick(experiments, 100), ["3v3_sarsa"]), seeds=1, out=tmp_path)
    assert sweep.folder_state(run).kind == "new"
    write_fake_run(run.folder, [1] * 100, "3v3", "sarsa")
    assert sweep.folder_state(run).kind == "finished"
    write_fake_run(run.folder, [1] * 40, "3v3", "sarsa", complete=False)  # stopped part-way
    (run.folder / "summary.json").unlink()
    assert sweep.folder_state(run) == sweep.FolderState("partial", 40)
    write_fake_run(run.folder, [1] * 200, "3v3", "sarsa")  # a finished run of another games count
    state = sweep.folder_state(run)
    assert state.kind == "other" and "200 games against focus_fire" in state.holds
    write_fake_run(run.folder, [1] * 100, "3v3", "sarsa", opponent="builtin")  # another opponent
    assert sweep.folder_state(run).kind == "other"
    (run.folder / "summary.json").unlink()  # unfinished, more games than planned: another run too
    write_fake_run(run.folder, [1] * 150, "3v3", "sarsa", complete=False)
    assert sweep.folder_state(run).kind == "other"


def test_a_finished_run_is_complete_at_exactly_its_target(tmp_path):
    assert not layout.is_finished(tmp_path, 100)  # nothing there
    write_fake_run(tmp_path, [1] * 100, games_target=100)
    assert layout.is_finished(tmp_path, 100)
    assert not layout.is_finished(tmp_path, 200)  # a run of another budget in the same folder
    (tmp_path / "summary.json").write_text(json.dumps({"games": 50, "games_target": 100, "complete": False}))
    assert not layout.is_finished(tmp_path, 100)
    (tmp_path / "summary.json").write_text("{not json")
    assert not layout.is_finished(tmp_path, 100)


# ---------------------------------------------------------------- executing, in-process


def test_everything_runs_and_dependencies_wait(experiments, tmp_path):
    runs = sweep.plan(quick(experiments, 10), seeds=2, out=tmp_path)
    calls: list[str] = []
    result = sweep.execute(runs, workers=3, start=fake_start(calls=calls), poll_s=0)
    assert [o.status for o in result.outcomes] == ["done"] * 12 and result.signum is None
    assert sorted(calls) == sorted(r.name for r in runs)
    for r in runs:
        if r.after:
            assert calls.index(r.after) < calls.index(r.name)
    assert all(o.win_ratio == 0.5 for o in result.outcomes)


def test_rerunning_skips_finished_runs(experiments, tmp_path):
    runs = sweep.plan(quick(experiments, 10), seeds=2, out=tmp_path)
    sweep.execute(runs[:5], workers=2, start=fake_start(), poll_s=0)
    calls: list[str] = []
    outcomes = sweep.execute(runs, workers=2, start=fake_start(calls=calls), poll_s=0).outcomes
    assert [o.status for o in outcomes[:5]] == ["finished"] * 5
    assert sorted(calls) == sorted(r.name for r in runs[5:])


def test_a_failed_run_is_reported_and_the_others_go_on(experiments, tmp_path):
    runs = sweep.plan(quick(experiments, 10), seeds=2, out=tmp_path)
    result = sweep.execute(runs, workers=2, start=fake_start(fail={"3v3_sarsa/seed1"}), poll_s=0)
    outcomes = {o.run.name: o for o in result.outcomes}
    bad = outcomes["3v3_sarsa/seed1"]
    assert (bad.status, bad.returncode, bad.last_line) == ("failed", 3, "ValueError: fake failure")
    blocked = outcomes["6v6_incremental_sarsa/seed1"]
    assert blocked.status == "blocked" and "3v3_sarsa/seed1" in blocked.last_line
    assert outcomes["6v6_incremental_sarsa/seed0"].status == "done"
    assert sum(o.status == "done" for o in outcomes.values()) == 10


def test_a_run_that_cannot_start_is_a_failed_run_not_a_lost_one(experiments, tmp_path):
    def broken(run):
        raise OSError("no such trainer")

    runs = sweep.plan(sweep.select(quick(experiments, 10), ["3v3_sarsa"]), seeds=1, out=tmp_path)
    (outcome,) = sweep.execute(runs, workers=1, start=broken, poll_s=0).outcomes
    assert outcome.status == "failed" and "no such trainer" in outcome.last_line


def test_exit_zero_without_a_summary_is_a_failure(experiments, tmp_path):
    class Silent(FakeChild):
        def __init__(self, run):
            self.code = 0

    runs = sweep.plan(sweep.select(quick(experiments, 10), ["3v3_nfs"]), seeds=1, out=tmp_path)
    (outcome,) = sweep.execute(runs, workers=1, start=Silent, poll_s=0).outcomes
    assert outcome.status == "failed" and "no complete summary.json" in outcome.last_line


def test_a_signal_stops_the_children_once_and_records_what_finished(experiments, tmp_path):
    """Two runs at a time; the first ends and the third starts, then Ctrl-C: the two running are
    interrupted (once each), the fourth never starts."""
    interrupts = []

    class Slow:
        def __init__(self, run):
            self.run, self.polls, self.code = run, 0, None
            if run.seed == 0:  # finishes at once
                write_fake_run(run.folder, [1] * run.games, run.scenario, run.algo, run.seed)
                self.code = 0
            run.folder.mkdir(parents=True, exist_ok=True)

        def poll(self):
            self.polls += 1
            if self.run.seed == 1 and self.polls == 3:
                os.kill(os.getpid(), signal.SIGINT)  # the user's Ctrl-C, while this run is going
            return self.code

        def interrupt(self):
            interrupts.append(self.run.name)
            self.code = 130  # it saves a checkpoint and stops, as scrl train does

        def terminate(self):
            raise AssertionError("a child that stops when asked is never terminated")

        kill = terminate

    runs = sweep.plan(sweep.select(quick(experiments, 10), ["3v3_sarsa"]), seeds=4, out=tmp_path)
    handler = signal.getsignal(signal.SIGINT)
    result = sweep.execute(runs, workers=2, start=Slow, poll_s=0.01)
    assert result.signum == signal.SIGINT
    assert [o.status for o in result.outcomes] == ["done", "interrupted", "interrupted", "not started"]
    assert interrupts == ["3v3_sarsa/seed1", "3v3_sarsa/seed2"]
    assert signal.getsignal(signal.SIGINT) is handler  # the handler is put back


def test_a_child_that_does_not_stop_is_terminated_after_the_grace_time(experiments, tmp_path):
    sent = []

    class Stubborn:
        def __init__(self, run):
            self.code = None
            os.kill(os.getpid(), signal.SIGTERM)

        def poll(self):
            return self.code

        def interrupt(self):
            sent.append("int")

        def terminate(self):
            sent.append("term")
            self.code = -15

        kill = terminate

    runs = sweep.plan(sweep.select(quick(experiments, 10), ["3v3_sarsa"]), seeds=1, out=tmp_path)
    result = sweep.execute(runs, workers=1, start=Stubborn, poll_s=0.01, grace_s=0.2)
    assert result.signum == signal.SIGTERM and sent == ["int", "term"]
    assert result.outcomes[0].status == "interrupted"


# ---------------------------------------------------------------- progress


def test_the_eta_spreads_each_runs_games_over_its_experiments_speed(experiments, tmp_path):
    runs = sweep.plan(sweep.select(quick(experiments, 1000), ["3v3_nfs", "3v3_sarsa"]), seeds=2, out=tmp_path)
    tracker = Tracker(runs, workers=2)
    assert tracker.eta(0.0) is None  # nothing measured yet
    tracker.started(runs[0], 0, now=0.0)  # 3v3_nfs/seed0
    tracker.started(runs[2], 200, now=0.0)  # 3v3_sarsa/seed0, resumed at 200 games
    tracker.update(runs[0], 100)  # 10 games/s
    tracker.update(runs[2], 600)  # 40 games/s
    # left: nfs 900 + 1000 at 10/s = 190 s; sarsa 400 + 1000 at 40/s = 35 s; 225 s over 2 workers
    assert tracker.eta(10.0) == pytest.approx(112.5)
    assert tracker.games_done == 700 and tracker.games_total == 4000
    tracker.ended(runs[2], 1000, now=20.0)
    # sarsa/seed0 done: nfs 190 s + sarsa/seed1 1000 at (800 games in 20 s = 40/s) 25 s
    assert tracker.eta(10.0) == pytest.approx(max(215 / 2, 100.0))


def test_status_lines_come_at_least_every_so_often_and_show_each_runs_games(experiments, tmp_path):
    from rich.console import Console

    runs = sweep.plan(sweep.select(quick(experiments, 1000), ["3v3_nfs"]), seeds=1, out=tmp_path)
    now = [0.0]
    console = Console(file=open(tmp_path / "log", "w"), width=200)  # noqa: SIM115
    tracker = Tracker(runs, workers=1)
    display = LineDisplay(console, tracker, every_s=60.0, clock=lambda: now[0])
    tracker.started(runs[0], 0, 0.0)
    for t, games in ((0, 0), (30, 100), (61, 200), (100, 300), (125, 400)):
        now[0] = float(t)
        write_fake_run(runs[0].folder, [1] * games, complete=False)
        tracker.update(runs[0], layout.games_written(runs[0].folder))  # games.csv grows every 100 games
        display.tick(runs)
    console.file.close()
    lines = (tmp_path / "log").read_text().splitlines()
    assert [ln.split("]")[0] for ln in lines] == ["[0m00s", "[1m01s", "[2m05s"]
    assert "3v3_nfs/seed0 200/1000" in lines[1] and "ETA" in lines[1]
    assert "3v3_nfs/seed0 400/1000" in lines[2]


def test_the_children_run_with_one_thread_and_a_wide_log():
    assert SINGLE_THREAD_ENV["OMP_NUM_THREADS"] == SINGLE_THREAD_ENV["NUMBA_NUM_THREADS"] == "1"
    assert int(SINGLE_THREAD_ENV["COLUMNS"]) >= 160  # train.log's last progress line is not cut at 80


# ---------------------------------------------------------------- the command line


def test_sweep_main_runs_the_subprocesses_logs_and_records_sittings(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("FAKE_TRAINER_FAIL", "3v3_sarsa/seed0")
    argv = ["experiments=[6v6_incremental_sarsa]", "games=40", "seeds=2", "workers=2", f"out={tmp_path}"]
    assert scrl_sweep(argv, trainer=FAKE_TRAINER) == 1
    out = capsys.readouterr().out
    assert out.index("Plan") < out.index("1. ") < out.index("done ")
    assert "FAILED 3v3_sarsa/seed0 (failed exit 3): RuntimeError: the fake trainer was told to fail" in out
    assert "blocked 6v6_incremental_sarsa/seed0" in out
    log = (tmp_path / "runs" / "3v3_sarsa" / "seed1" / "train.log").read_text()
    assert "OMP_NUM_THREADS=1 NUMBA_NUM_THREADS=1 COLUMNS=200" in log  # one thread a run
    assert "win ratio (last 1000) 0.5" in out or "win ratio (last 1000) 0.4" in out
    assert (tmp_path / "table2.md").exists() and (tmp_path / "fig3.png").exists()

    # second sitting: the failure is gone, finished runs are skipped, sweep.json keeps both sittings
    monkeypatch.delenv("FAKE_TRAINER_FAIL")
    assert scrl_sweep([*argv, "report=false"], trainer=FAKE_TRAINER) == 0
    out = capsys.readouterr().out
    assert "2 trained, 2 finished before, 0 failed" in out
    record = json.loads((tmp_path / "sweep.json").read_text())
    assert [s["runs_trained"] for s in record["sittings"]] == [2, 2]
    assert record["sittings"][0]["runs_failed"] == ["3v3_sarsa/seed0", "6v6_incremental_sarsa/seed0"]
    assert record["wall_time_s"] == pytest.approx(sum(s["wall_time_s"] for s in record["sittings"]), abs=0.11)
    assert record["machine"]["cores"] >= 1 and record["machine"]["python"] and "numpy" in record["machine"]
    assert not record["sittings"][1]["interrupted"]

    # third: nothing to train, so nothing is written
    before = snapshot(tmp_path)
    assert scrl_sweep(argv, trainer=FAKE_TRAINER) == 0
    assert "nothing to train" in capsys.readouterr().out and snapshot(tmp_path) == before


def test_dry_run_prints_the_plan_and_runs_nothing(tmp_path, capsys):
    argv = ["dry_run=true", "seeds=1", "games=100", f"out={tmp_path / 'o'}"]
    assert scrl_sweep(argv, trainer=("scrl",)) == 0
    out = capsys.readouterr().out
    assert "6 runs" in out
    assert f"scrl train experiment=6v6_incremental_sarsa seed=0 games=100 runs={tmp_path}/o/runs" in out
    assert "(after 3v3_sarsa/seed0)" in out
    assert not (tmp_path / "o").exists()


def bad_out(tmp_path: Path, kind: str) -> str:
    (tmp_path / "a_file").write_text("x")
    return {
        "empty": "",
        "a file": str(tmp_path / "a_file"),
        "through a file": str(tmp_path / "a_file" / "o"),
    }[kind]


@pytest.mark.parametrize(
    ("argv", "named"),
    [
        (["games=0"], "games=0"),
        (["games=many"], "'many'"),
        (["seeds=-1"], "seeds=-1"),
        (["workers=0"], "workers=0"),
        (["workers=two"], "'two'"),
        (["opponent=nobody"], "'nobody'"),
        (["experiments=[7v7_sarsa]"], "7v7_sarsa"),
        (["experiments=6v6_nfs"], "experiments"),
        (["launcher=nowhere"], "'nowhere'"),
        (["frobnicate=1"], "frobnicate"),
        (["--frobnicate"], "--frobnicate"),
        (["-m", "seeds=1,2"], "--multirun"),
        (["out", "empty"], "out=''"),
        (["out", "a file"], "is a file"),
        (["out", "through a file"], "is a file"),
    ],
)
def test_bad_input_is_one_line_exit_2_and_nothing_written(argv, named, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    if argv[0] == "out":
        argv = [f"out='{bad_out(tmp_path, argv[1])}'", "games=10"]
    before = snapshot(tmp_path)
    assert scrl_sweep(argv, trainer=FAKE_TRAINER) == 2
    out, err = capsys.readouterr()
    assert out == "" and len(err.splitlines()) == 1 and err.startswith("error: ") and named in err, err
    assert snapshot(tmp_path) == before and not any(p.is_dir() for p in tmp_path.iterdir())


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_a_read_only_out_is_refused(tmp_path, capsys):
    (tmp_path / "ro").mkdir()
    (tmp_path / "ro").chmod(0o555)
    assert scrl_sweep([f"out={tmp_path / 'ro' / 'o'}", "games=10"], trainer=FAKE_TRAINER) == 2
    assert "cannot be written" in capsys.readouterr().err


def fake_published(folder: Path, games: int = 50) -> dict[str, str]:
    """A stand-in for results/: finished runs of ``games`` games, the report and sweep.json; its snapshot."""
    write_fake_sweep(folder / "runs", games=games, seeds=2)
    (folder / "sweep.json").write_text(json.dumps({"sittings": [], "wall_time_s": 0.0, "machine": {}}))
    (folder / "table2.md").write_text("# the published table\n")
    return snapshot(folder)


def test_a_quick_sweep_pointed_at_published_results_changes_nothing(tmp_path, capsys):
    published = tmp_path / "results"
    before = fake_published(published)
    argv = ["games=20", "seeds=1", f"out={published}"]
    assert scrl_sweep(argv, trainer=FAKE_TRAINER) == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and "holds a 3v3 nfs run of 50 games" in err and "replace=true" in err
    assert snapshot(published) == before


def test_the_quick_version_of_the_makefile_goes_elsewhere_by_default(tmp_path, monkeypatch, capsys):
    """make reproduce-table2 GAMES=20 SEEDS=1 (no OUT=) beside a published results/: results/ stays as it was."""
    monkeypatch.chdir(tmp_path)
    before = fake_published(tmp_path / "results")
    argv = ["games=20", "seeds=1", "experiments=[3v3_sarsa]", "report=false"]
    assert scrl_sweep(argv, trainer=FAKE_TRAINER) == 0
    assert "into outputs/sweep_20games_1seeds" in capsys.readouterr().out
    assert layout.is_finished(tmp_path / "outputs/sweep_20games_1seeds/runs/3v3_sarsa/seed0", 20)
    assert snapshot(tmp_path / "results") == before


def test_replace_starts_runs_of_another_games_count_over_never_cutting_them(tmp_path, capsys):
    out = tmp_path / "o"
    write_fake_run(out / "runs/3v3_sarsa/seed0", bernoulli_games(50, 0.5, 9), "3v3", "sarsa")
    argv = ["games=20", "seeds=1", "experiments=[3v3_sarsa]", f"out={out}", "report=false"]
    assert scrl_sweep([*argv, "replace=true"], trainer=FAKE_TRAINER) == 0
    assert "deleted and trained again" in capsys.readouterr().out
    folder = out / "runs/3v3_sarsa/seed0"
    assert layout.games_written(folder) == 20 and layout.is_finished(folder, 20)
    reference = write_fake_run(
        tmp_path / "ref", bernoulli_games(20, 0.5, 0), "3v3", "sarsa", 0, opponent="focus_fire"
    )
    assert (folder / "games.csv").read_bytes() == (reference / "games.csv").read_bytes()


def test_a_second_sweep_into_the_same_folder_is_refused(tmp_path, capsys):
    out = tmp_path / "o"
    lock = FolderLock(out)
    try:
        argv = ["games=20", "seeds=1", "experiments=[3v3_sarsa]", f"out={out}"]
        assert scrl_sweep(argv, trainer=FAKE_TRAINER) == 2
        assert "another sweep is running" in capsys.readouterr().err
        assert not (out / "runs").exists()
    finally:
        lock.release()


# ---------------------------------------------------------------- Ctrl-C and kill -9 of the real process


def start_sweep(out: Path, argv: list[str], env: dict) -> subprocess.Popen:
    code = (
        "import sys; from starcraft_rl.cli import main; "
        f"sys.exit(main({['sweep', f'out={out}', *argv]!r}, trainer={FAKE_TRAINER!r}, status_every_s=0.5))"
    )
    return subprocess.Popen(
        [sys.executable, "-c", code],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env={**os.environ, "PYTHONPATH": str(REPO), **env},
    )


def wait_for(condition, timeout: float = 120.0) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline:
            raise AssertionError("timed out")
        time.sleep(0.1)


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[0]
    except OSError:
        return False
    return state not in ("Z", "X")


ARGV = ["experiments=[3v3_nfs]", "games=600", "seeds=3", "workers=2", "report=false"]


def test_ctrl_c_stops_the_runs_records_the_sitting_and_a_rerun_resumes(tmp_path):
    out = tmp_path / "o"
    runs = out / "runs" / "3v3_nfs"
    proc = start_sweep(out, ARGV, {"FAKE_TRAINER_BLOCK_S": "0.1,0.1,1.0"})  # seed 2: 6 s
    try:
        # seeds 0 and 1 finish; seed 2 is under way
        wait_for(lambda: all(layout.is_finished(runs / f"seed{k}", 600) for k in (0, 1)))
        wait_for(lambda: layout.games_written(runs / "seed2") >= 100)
        finished = snapshot(runs / "seed0") | {f"1/{k}": v for k, v in snapshot(runs / "seed1").items()}
        proc.send_signal(signal.SIGINT)
        stdout, stderr = proc.communicate(timeout=120)
    finally:
        proc.kill()
    assert proc.returncode == 130, stderr
    assert "Traceback" not in stdout + stderr
    assert "interrupted 3v3_nfs/seed2 exit 130" in stdout and "Stopped; rerun the same command" in stdout
    assert "runs ended;" in stdout and "ETA" in stdout  # status lines when the output is not a terminal
    sitting = json.loads((out / "sweep.json").read_text())["sittings"][-1]
    assert sitting["interrupted"] and sitting["runs_trained"] == 2
    assert sitting["runs_interrupted"] == ["3v3_nfs/seed2"] and sitting["runs_failed"] == []
    assert not alive(int((runs / "seed2" / "fake.pid").read_text()))
    saved = json.loads((runs / "seed2" / "fake_checkpoint.json").read_text())["next_game"]
    assert 0 < saved < 600 and layout.games_written(runs / "seed2") == saved  # nothing half-written
    assert snapshot(runs / "seed0") | {f"1/{k}": v for k, v in snapshot(runs / "seed1").items()} == finished

    rerun = start_sweep(out, ARGV, {"FAKE_TRAINER_BLOCK_S": "0.01"})
    stdout, stderr = rerun.communicate(timeout=300)
    assert rerun.returncode == 0, stdout + stderr
    assert "1 trained, 2 finished before, 0 failed" in stdout
    assert f"fake training from game {saved}" in (runs / "seed2" / "train.log").read_text()
    reference = write_fake_run(tmp_path / "ref", bernoulli_games(600, 0.5, 2), "3v3", "nfs", 2)
    assert (runs / "seed2" / "games.csv").read_bytes() == (reference / "games.csv").read_bytes()


def test_kill_9_of_the_sweep_ends_its_runs_too(tmp_path):
    out = tmp_path / "o"
    runs = out / "runs" / "3v3_nfs"
    proc = start_sweep(out, ARGV, {"FAKE_TRAINER_BLOCK_S": "2.0"})  # each run would take 12 s
    try:
        wait_for(lambda: all((runs / f"seed{k}" / "fake.pid").exists() for k in (0, 1)))
        pids = [int((runs / f"seed{k}" / "fake.pid").read_text()) for k in (0, 1)]
        assert all(alive(pid) for pid in pids)
        proc.send_signal(signal.SIGKILL)
        proc.communicate(timeout=30)
        wait_for(lambda: not any(alive(pid) for pid in pids), timeout=5)
    finally:
        proc.kill()
    sitting = json.loads((out / "sweep.json").read_text())["sittings"][-1]
    assert sitting["interrupted"]  # written as the sitting started, so a kill -9 leaves it true


def test_a_run_made_under_other_rules_is_never_taken_for_a_finished_one(experiments, tmp_path):
    """A folder whose identity says other rules (a format-1 folder: end_reward=all, no latency) is
    'other', naming the settings; the same folder under today's identity is finished."""
    import dataclasses

    from starcraft_rl.run import folder as run_folder

    (run,) = sweep.plan(sweep.select(quick(experiments, 100), ["3v3_sarsa"]), seeds=1, out=tmp_path)
    write_fake_run(run.folder, [1] * 100, "3v3", "sarsa")
    cfg = dataclasses.replace(run.config, seed=0, init=None, games=100)
    ident = run_folder.identity(cfg, run.folder)
    (run.folder / "identity.json").write_text(json.dumps(ident))
    assert sweep.folder_state(run).kind == "finished"
    old = {**ident, "format": 1}
    old.pop("latency")
    old["agent"] = {k: v for k, v in ident["agent"].items() if k not in ("end_reward", "timeout_reward")}
    (run.folder / "identity.json").write_text(json.dumps(old))
    state = sweep.folder_state(run)
    assert state.kind == "other"
    assert "agent.end_reward='living' (the folder's: 'all')" in state.holds and "latency=2" in state.holds
    assert run_folder.own_rules(run.folder) == ["agent.end_reward=all", "agent.timeout_reward=-60.0", "latency=0",
                                              "timing=frame", "formation=line"]


def test_a_format_1_builtin_run_is_a_legacy_builtin_run(tmp_path):
    from starcraft_rl.run import folder as run_folder

    write_fake_run(tmp_path, [1] * 10, opponent="builtin")
    recorded, source = run_folder.recorded_identity(tmp_path)
    assert source == "summary.json" and recorded["opponent"] == "legacy_builtin"


def test_a_replace_of_every_run_moves_the_earlier_sittings_out_of_the_wall_time(tmp_path):
    from starcraft_rl.sweep.sittings import Sitting, SittingLog

    def sitting():
        return Sitting(started="t", games=10, seeds=1, workers=1, opponent=None, launcher="local", runs_planned=1)

    log = SittingLog(tmp_path, sitting())
    log.update(wall_time_s=0.0)
    log.record["sittings"][-1]["wall_time_s"] = 50.0
    log.write()
    kept = SittingLog(tmp_path, sitting())
    assert len(kept.record["sittings"]) == 2 and kept.record["wall_time_s"] >= 50.0
    fresh = SittingLog(tmp_path, sitting(), fresh=True)
    record = json.loads((tmp_path / "sweep.json").read_text())
    assert len(record["replaced_sittings"]) == 2 and len(record["sittings"]) == 1
    assert record["wall_time_s"] < 50.0 and fresh.record is not None


def test_stop_signals_nested_put_the_first_handlers_back():
    """The sweep holds StopSignals and hands it to execute(), which enters it again: leaving both
    blocks restores the handlers from before the first (it used to leave its own installed)."""
    import signal

    from starcraft_rl.sweep.pool import StopSignals

    before = {s: signal.getsignal(s) for s in StopSignals.SIGNALS}
    with StopSignals() as outer:
        with outer:
            pass
        assert signal.getsignal(signal.SIGINT) == outer._handle
    assert {s: signal.getsignal(s) for s in StopSignals.SIGNALS} == before
