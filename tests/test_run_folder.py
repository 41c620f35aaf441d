"""A run folder knows what it is and has one writer (issue 14): a second writer, another run's
settings, fewer games than were played, a damaged games.csv, Ctrl-C. Every refusal is one line
and leaves every file of the folder as it was (each file hashed before and after)."""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from starcraft_rl import cli
from starcraft_rl.config import AgentConfig, LearnerConfig, TrainConfig, UsageError
from starcraft_rl.run import checkpoint, folder
from starcraft_rl.run.folder import RunFolderError
from starcraft_rl.run.train import Trainer, TrainingInterrupted, train

REPO = Path(__file__).resolve().parent.parent


def cfg(**change) -> TrainConfig:
    base = TrainConfig(scenario="3v3", algo=LearnerConfig(name="nfs", nfs_every=10, nfs_window=20), games=40,
                       seed=5, checkpoint_every=20, progress=False)
    return dataclasses.replace(base, **change)


def snapshot(path: Path) -> dict[str, str]:
    """Every file under ``path`` (hidden ones too) and the hash of its bytes."""
    return {
        str(p.relative_to(path)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(path.rglob("*"))
        if p.is_file()
    }


@pytest.fixture(scope="module")
def finished(tmp_path_factory) -> Path:
    """A run complete at 40 games (checkpoints at 0, 20, 40)."""
    run = tmp_path_factory.mktemp("finished") / "run"
    train(cfg(), run)
    return run


@pytest.fixture(scope="module")
def unfinished(tmp_path_factory) -> Path:
    """A run stopped after 20 of 40 games, as a kill after the checkpoint at 20 leaves it."""
    run = tmp_path_factory.mktemp("unfinished") / "run"
    train(cfg(games=20), run)
    (run / "summary.json").unlink()
    (run / "weights.npz").unlink()
    return run


def copy(run: Path, tmp_path: Path) -> Path:
    return Path(shutil.copytree(run, tmp_path / "run"))


def refused(run: Path, config: TrainConfig, match: str) -> None:
    """``train`` refuses with one line matching ``match`` and changes no file."""
    before = snapshot(run)
    with pytest.raises(RunFolderError, match=match) as e:
        train(config, run)
    assert "\n" not in str(e.value)
    assert snapshot(run) == before


# --- one writer -----------------------------------------------------------------------------------
def test_a_second_writer_is_refused_and_told_who_writes(unfinished, tmp_path, capsys):
    run = copy(unfinished, tmp_path)
    holder = subprocess.Popen(
        [sys.executable, "-c", ("import sys\nfrom starcraft_rl.run.folder import lock\n"
                                f"with lock({str(run)!r}):\n    print('held', flush=True)\n    sys.stdin.read()")],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env={**os.environ, "PYTHONPATH": str(REPO)},
    )
    try:
        assert holder.stdout.readline() == "held\n"
        refused(run, cfg(), f"'{run}' is being written by process {holder.pid} on ")
        before = snapshot(run)
        assert cli.main(["train", *overrides(cfg()), f"hydra.run.dir={run}"]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and f"process {holder.pid}" in err and snapshot(run) == before
    finally:
        holder.communicate("")
    # the lock goes with the process that held it
    train(cfg(), run)
    assert json.loads((run / "summary.json").read_text())["games"] == 40


def test_the_lock_is_reentrant_within_a_process_and_gone_after(tmp_path):
    with folder.lock(tmp_path / "run"), folder.lock(tmp_path / "run"):
        assert (tmp_path / "run" / ".lock").read_text().startswith(f"{os.getpid()} on ")
    assert not folder._HELD


# --- the folder knows what it is ------------------------------------------------------------------
@pytest.mark.parametrize(
    ("change", "named"),
    [
        ({"opponent": "builtin"}, "opponent='builtin' (the folder's: 'focus_fire')"),
        ({"seed": 6}, "seed=6"),
        ({"scenario": "2v2"}, "scenario='2v2'"),
        ({"algo": LearnerConfig(name="sarsa", nfs_every=10, nfs_window=20)}, "algo.name='sarsa'"),
        ({"algo": LearnerConfig(name="nfs", nfs_every=10, nfs_window=30)}, "algo.nfs_window=30"),
        ({"agent": AgentConfig(stmr_decay=0.5)}, "agent.stmr_decay=0.5"),
        ({"time_limit": 1200}, "time_limit=1200"),
        ({"algo": LearnerConfig(name="nfs", nfs_every=10, nfs_window=20, precision="float64")},
         "algo.precision='float64'"),
    ],
)
def test_resuming_with_another_identity_is_refused_naming_the_keys(unfinished, tmp_path, change, named):
    refused(copy(unfinished, tmp_path), cfg(**change), "holds another run \\(identity.json\\): .*" + named.replace("(", r"\(").replace(")", r"\)"))


def test_a_folder_that_does_not_record_its_precision_was_trained_in_float64(unfinished, tmp_path):
    # algo.precision came after the first folders, and float32 became the default after that:
    # a folder silent on it is a float64 run, resumed only as one
    run = copy(unfinished, tmp_path)
    ident = json.loads((run / "identity.json").read_text())
    assert ident["algo"].pop("precision") == "float32"
    (run / "identity.json").write_text(json.dumps(ident))
    refused(run, cfg(), r"algo.precision='float32' \(the folder's: 'float64'\)")
    assert folder.own_rules(run) == ["algo.precision=float64"]
    assert folder.own_rules(unfinished) == []  # a folder that records it needs no such override


def test_init_is_part_of_the_identity(finished, unfinished, tmp_path):
    refused(copy(unfinished, tmp_path), cfg(init=str(finished)), "init=")


def test_fewer_games_than_were_played_is_refused(finished, tmp_path):
    refused(copy(finished, tmp_path), cfg(games=30), "games=30 is fewer than the 40 games")


def test_rerunning_a_finished_run_changes_nothing(finished, tmp_path, capsys):
    run = copy(finished, tmp_path)
    before = snapshot(run)
    assert train(cfg(), run) == json.loads((run / "summary.json").read_text())
    assert cli.main(["train", *overrides(cfg()), f"hydra.run.dir={run}"]) == 0
    assert "complete at 40 games; nothing to do" in capsys.readouterr().err
    assert snapshot(run) == before  # not even .hydra/ or a lock file


def test_raising_games_extends_a_run_to_what_one_long_run_gives(finished, tmp_path):
    run = copy(finished, tmp_path)
    summary = train(cfg(games=70), run)
    train(cfg(games=70), tmp_path / "long")
    assert (run / "games.csv").read_bytes() == (tmp_path / "long" / "games.csv").read_bytes()
    for a, b in zip(checkpoint.load_weights(run / "weights.npz")[0],
                    checkpoint.load_weights(tmp_path / "long" / "weights.npz")[0]):
        assert np.array_equal(a, b)
    assert summary["games"] == summary["games_target"] == 70 and summary["complete"]
    assert json.loads((run / folder.IDENTITY_FILE).read_text())["games"] == 70


# --- games.csv and the checkpoint must agree ----------------------------------------------------------
def _lines(run: Path) -> list[bytes]:
    return (run / "games.csv").read_bytes().splitlines(keepends=True)


DAMAGE = {
    "missing": lambda run: (run / "games.csv").unlink(),
    "empty": lambda run: (run / "games.csv").write_bytes(b""),
    "header only": lambda run: (run / "games.csv").write_bytes(_lines(run)[0]),
    "shorter": lambda run: (run / "games.csv").write_bytes(b"".join(_lines(run)[:-3])),
    "torn last row": lambda run: (run / "games.csv").write_bytes(b"".join(_lines(run))[:-7]),
    "a row twice": lambda run: (run / "games.csv").write_bytes(b"".join(_lines(run)[:5] + _lines(run)[4:-1])),
    "no header": lambda run: (run / "games.csv").write_bytes(b"".join(_lines(run)[1:] + _lines(run)[-1:])),
}


@pytest.mark.parametrize("damage", sorted(DAMAGE))
@pytest.mark.parametrize("which", ["finished", "unfinished"])
def test_a_damaged_games_csv_is_refused_and_nothing_changes(request, tmp_path, damage, which):
    run = copy(request.getfixturevalue(which), tmp_path)
    DAMAGE[damage](run)
    refused(run, cfg(games=60), "is damaged, nothing was changed: games.csv")


def test_more_rows_than_a_finished_runs_summary_is_refused(finished, tmp_path):
    run = copy(finished, tmp_path)
    with open(run / "games.csv", "ab") as f:
        f.write(_lines(run)[-1])
    refused(run, cfg(games=60), "summary.json says 40 games, the checkpoint 40, games.csv 41")


def test_rows_without_their_checkpoint_are_refused(unfinished, tmp_path):
    run = copy(unfinished, tmp_path)
    shutil.rmtree(run / "checkpoints")
    refused(run, cfg(), "games.csv holds 20 games but there is no checkpoint")


def test_rows_past_the_checkpoint_are_what_a_kill_leaves_and_are_played_again(unfinished, tmp_path):
    run = copy(unfinished, tmp_path)
    with open(run / "games.csv", "ab") as f:
        f.write(b"20,1,0,300,3,0,1.0,0.5,7\n21,0,0,3")  # a block appended, the kill before its checkpoint
    train(cfg(), run)
    train(cfg(), tmp_path / "straight")
    assert (run / "games.csv").read_bytes() == (tmp_path / "straight" / "games.csv").read_bytes()


# --- Ctrl-C ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("algo", ["sarsa", "nfs"])
def test_ctrl_c_keeps_every_finished_game_and_a_rerun_ends_as_an_uninterrupted_run(tmp_path, monkeypatch, algo):
    config = cfg(algo=LearnerConfig(name=algo, nfs_every=10, nfs_window=20))
    play_one = Trainer.play_one

    def interrupted_after_game_24(self, game):
        row = play_one(self, game)
        if game == 24:  # between two checkpoints and two NFS fits
            os.kill(os.getpid(), signal.SIGINT)
        return row

    handler = signal.getsignal(signal.SIGINT)
    monkeypatch.setattr(Trainer, "play_one", interrupted_after_game_24)
    with pytest.raises(TrainingInterrupted, match="stopped after game 25 of 40"):
        train(config, tmp_path / "run")
    monkeypatch.undo()
    run = tmp_path / "run"
    blob = checkpoint.load(run / "checkpoints" / "last.pt")
    assert blob["next_game"] == 25 == len(_lines(run)) - 1
    assert not (run / "summary.json").exists()
    assert signal.getsignal(signal.SIGINT) is handler  # put back
    summary = train(config, run)
    train(config, tmp_path / "straight")
    assert (run / "games.csv").read_bytes() == (tmp_path / "straight" / "games.csv").read_bytes()
    assert summary["wall_time_s"] > blob["wall_time_s"] > 0  # the sittings add up


# --- published folders (no identity.json) and relocatable init ----------------------------------------
def published(run: Path, tmp_path: Path, config: TrainConfig | None = None) -> Path:
    """``run`` (trained with ``config``) as the published runs are: games.csv, summary.json,
    .hydra/config.yaml, no identity, no checkpoint, no weights; ``init`` as given there."""
    out = copy(run, tmp_path)
    for name in (folder.IDENTITY_FILE, "weights.npz", ".lock"):
        (out / name).unlink(missing_ok=True)
    shutil.rmtree(out / "checkpoints")
    config = config or cfg()
    (out / ".hydra").mkdir(exist_ok=True)
    (out / ".hydra" / "config.yaml").write_text(yaml.safe_dump(dataclasses.asdict(config)))
    summary = json.loads((out / "summary.json").read_text())
    (out / "summary.json").write_text(json.dumps({**summary, "init": config.init}))
    return out


def test_a_published_run_is_known_by_its_hydra_config_or_summary(finished, tmp_path):
    run = published(finished, tmp_path)
    before = snapshot(run)
    assert train(cfg(), run)["games"] == 40 and snapshot(run) == before
    refused(run, cfg(opponent="kiter"), r"another run \(.hydra/config.yaml\): opponent='kiter'")
    refused(run, cfg(games=50), "40 finished games but no checkpoint")
    (run / ".hydra" / "config.yaml").unlink()
    refused(run, cfg(seed=1), r"another run \(summary.json\): seed=1")


def test_a_published_run_with_only_games_csv_gz_is_finished_and_left_as_it_is(finished, tmp_path):
    from starcraft_rl.run import layout, publish

    run = published(finished, tmp_path)
    plain = (run / "games.csv").read_bytes()
    publish.compress(run)
    assert not (run / "games.csv").exists() and (run / "games.csv.gz").exists()
    before = snapshot(run)
    assert folder.check_run(cfg(), run) == folder.RunState("complete", 40)  # a sweep over results/ skips it
    assert train(cfg(), run)["games"] == 40 and snapshot(run) == before
    assert layout.games_written(run) == 40  # the sweep's plan and display
    refused(run, cfg(games=50), "40 finished games but no checkpoint")
    assert publish.read_games_bytes(run / "games.csv.gz") == plain


def test_extending_a_compressed_run_decompresses_it_first_exactly(finished, tmp_path):
    from starcraft_rl.run import publish

    run = copy(finished, tmp_path)
    plain = (run / "games.csv").read_bytes()
    publish.compress(run)  # a local run published with its checkpoints
    assert folder.check_run(cfg(games=60), run) == folder.RunState("resume", 40)
    train(cfg(games=60), run)
    train(cfg(games=60), tmp_path / "long")
    assert not (run / "games.csv.gz").exists()
    assert (run / "games.csv").read_bytes() == (tmp_path / "long" / "games.csv").read_bytes()
    assert (run / "games.csv").read_bytes().startswith(plain)


def test_a_damaged_games_csv_gz_is_refused_and_nothing_changes(finished, tmp_path):
    from starcraft_rl.run import publish

    run = published(finished, tmp_path)
    publish.compress(run)
    gz = run / "games.csv.gz"
    gz.write_bytes(gz.read_bytes()[:-20])  # cut short
    refused(run, cfg(), "games.csv.gz' cannot be read")


def test_init_is_recorded_relative_to_the_results_folder(finished, tmp_path, monkeypatch):
    results = tmp_path / "results"
    start = Path(shutil.copytree(finished, results / "runs" / "3v3_nfs" / "seed5"))
    run = results / "runs" / "6v6_incremental_nfs" / "seed5"
    six = cfg(scenario="6v6", games=20, init=str(start))
    summary = train(six, run)
    assert summary["init"] == "runs/3v3_nfs/seed5"
    assert json.loads((run / folder.IDENTITY_FILE).read_text())["init"] == "runs/3v3_nfs/seed5"
    assert checkpoint.load_weights(run / "weights.npz")[1]["config"]["init"] == "runs/3v3_nfs/seed5"
    assert folder.resolve_init("runs/3v3_nfs/seed5", run) == start
    # the same command from elsewhere, naming init relatively, is the same run
    monkeypatch.chdir(tmp_path)
    assert train(dataclasses.replace(six, init="results/runs/3v3_nfs/seed5"), run) == summary
    # moved elsewhere, with the init of its published form (absolute, another machine), still the same run
    moved = Path(shutil.copytree(results, tmp_path / "clone" / "results"))
    legacy = published(moved / "runs" / "6v6_incremental_nfs" / "seed5", tmp_path / "p",
                       dataclasses.replace(six, init="/work/elsewhere/results/runs/3v3_nfs/seed5"))
    legacy_in_place = moved / "runs" / "6v6_incremental_nfs" / "legacy"
    shutil.move(legacy, legacy_in_place)
    six_moved = dataclasses.replace(six, init=str(moved / "runs" / "3v3_nfs" / "seed5"))
    assert folder.check_run(six_moved, legacy_in_place).status == "complete"
    # outside a results layout: relative to the run folder
    assert folder.recorded_init(str(tmp_path / "a" / "b"), tmp_path / "a" / "c") == "../b"
    assert folder.resolve_init("../b", tmp_path / "a" / "c") == tmp_path / "a" / "b"


def test_evaluate_plays_the_same_games_from_weights_npz_alone(finished, tmp_path):
    from starcraft_rl.config import EvaluateConfig
    from starcraft_rl.run.evaluate import evaluate

    run = copy(finished, tmp_path)
    config = EvaluateConfig(run=str(run), games=30, opponent="focus_fire")
    with_checkpoint = evaluate(config)
    shutil.rmtree(run / "checkpoints")
    alone = evaluate(config)
    with_checkpoint.pop("games_per_second"), alone.pop("games_per_second")
    assert alone == with_checkpoint
    (run / "weights.npz").unlink()
    with pytest.raises(UsageError, match="holds the run's games but not its networks"):
        evaluate(config)


def overrides(config: TrainConfig) -> list[str]:
    """``config`` as ``scrl train`` overrides."""
    a = config.algo
    return [f"scenario={config.scenario}", f"algo={a.name}", f"algo.nfs_every={a.nfs_every}",
            f"algo.nfs_window={a.nfs_window}", f"games={config.games}", f"seed={config.seed}",
            f"checkpoint_every={config.checkpoint_every}", "progress=false"]


def test_scrl_train_refuses_another_run_before_hydra_writes_anything(unfinished, tmp_path, capsys):
    run = copy(unfinished, tmp_path)
    before = snapshot(run)
    assert cli.main(["train", *overrides(cfg(seed=9)), f"hydra.run.dir={run}"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "seed=9 (the folder's: 5)" in err
    assert snapshot(run) == before


# --- init= is checked like a resume (issue 28) ---------------------------------------------------------
def test_init_must_be_a_finished_run(unfinished, tmp_path):
    start = Path(shutil.copytree(unfinished, tmp_path / "runs" / "3v3_nfs" / "seed5"))
    six = tmp_path / "runs" / "6v6_incremental_nfs" / "seed5"
    with pytest.raises(RunFolderError, match=r"init=.* is not a finished run \(20 of its 20 games played"):
        train(cfg(scenario="6v6", init=str(start)), six)
    assert not six.exists()


@pytest.mark.parametrize(
    ("change", "named"),
    [
        ({"algo": LearnerConfig(name="sarsa")}, "algo.name='nfs' (this run: 'sarsa')"),
        ({"algo": LearnerConfig(name="nfs", nfs_every=10, nfs_window=20, precision="float64")},
         "algo.precision='float32' (this run: 'float64')"),
        ({"opponent": "builtin"}, "opponent='focus_fire' (this run: 'builtin')"),
        ({"latency": 0}, "latency=2 (this run: 0)"),
        ({"agent": AgentConfig(end_reward="all")}, "agent.end_reward='living' (this run: 'all')"),
        ({"timing": "frame"}, "timing='engine' (this run: 'frame')"),
        ({"formation": "line"}, "formation='placed' (this run: 'line')"),
    ],
)
def test_init_must_be_the_run_this_one_starts_from(finished, tmp_path, change, named):
    start = Path(shutil.copytree(finished, tmp_path / "runs" / "3v3_nfs" / "seed5"))
    six = tmp_path / "runs" / "6v6_incremental_nfs" / "seed5"
    with pytest.raises(RunFolderError, match="is another run than this one starts from") as e:
        train(cfg(scenario="6v6", init=str(start), **change), six)
    assert named in str(e.value) and "\n" not in str(e.value)
    assert not six.exists()


def test_init_named_for_an_experiment_must_hold_its_scenario(finished, tmp_path):
    start = Path(shutil.copytree(finished, tmp_path / "runs" / "6v6_nfs" / "seed5"))  # a 3v3 run
    with pytest.raises(RunFolderError, match=r"scenario='3v3' \(this run: '6v6'\)"):
        folder.check_paths(cfg(scenario="12v12", agent=AgentConfig(max_units=12), init=str(start)),
                           tmp_path / "other")
    # a folder not named for an experiment: any scenario whose networks fit
    elsewhere = Path(shutil.copytree(finished, tmp_path / "mine" / "seed5"))
    folder.check_paths(cfg(scenario="6v6", init=str(elsewhere)), tmp_path / "other")


def test_an_experiments_init_from_another_precision_is_refused_before_anything_runs(finished, tmp_path, capsys):
    """The experiment files are float64; a float32 3v3 run is not the run they start from."""
    runs = tmp_path / "runs"
    shutil.copytree(finished, runs / "3v3_nfs" / "seed5")
    assert cli.main(["train", "experiment=6v6_incremental_nfs", "seed=5", f"runs={runs}"]) == 2
    err = capsys.readouterr().err
    assert "algo.precision='float32' (this run: 'float64')" in err and err.count("\n") == 1, err
    assert not (runs / "6v6_incremental_nfs").exists()


# --- what an incremental run carries over (Sec. III-F; init_output and init_exploration, issue 25) ----
def _cooling(**change) -> TrainConfig:
    """cfg() with a temperature that changes every 10 games, so that 40 games move it."""
    return cfg(algo=LearnerConfig(name="nfs", nfs_every=10, nfs_window=20, temperature_every=10), **change)


@pytest.fixture(scope="module")
def cooled(tmp_path_factory) -> Path:
    run = tmp_path_factory.mktemp("cooled") / "runs" / "3v3_nfs" / "seed5"
    train(_cooling(), run)
    return run


def _temperatures(run: Path) -> list[float]:
    lines = (run / "games.csv").read_text().splitlines()
    col = lines[0].split(",").index("temperature")
    return [float(line.split(",")[col]) for line in lines[1:]]


def test_an_incremental_run_carries_every_weight_or_zeroes_the_output_layer(cooled, tmp_path):
    carried = checkpoint.final_networks(cooled).weights
    keep = Trainer(_cooling(scenario="6v6", init=str(cooled)), tmp_path / "keep").weights
    zero = Trainer(_cooling(scenario="6v6", init=str(cooled), init_output="zero"), tmp_path / "zero").weights
    for a, b, c in zip(carried, keep, zero[:2]):
        assert np.array_equal(np.asarray(b, np.float64), a)
        assert np.array_equal(np.asarray(c, np.float64), a)
    assert np.abs(carried[2]).sum() > 0 and not np.any(zero[2]) and not np.any(zero[3])


def test_init_exploration_continue_starts_where_the_init_run_ended_and_a_resume_keeps_it(cooled, tmp_path):
    a = _cooling()
    restart = tmp_path / "restart"
    train(_cooling(scenario="6v6", init=str(cooled), games=20), restart)
    assert _temperatures(restart)[0] == pytest.approx(a.algo.temperature_start)
    straight, resumed = tmp_path / "straight", tmp_path / "resumed"
    train(_cooling(scenario="6v6", init=str(cooled), init_exploration="continue", games=20), straight)
    # 40 games of the init run, then the run's own: tau(40 + g)
    expect = [a.algo.temperature_start * a.algo.temperature_decay ** ((40 + g) // 10) for g in range(20)]
    assert _temperatures(straight) == pytest.approx(expect, rel=1e-6)
    assert _temperatures(straight) != _temperatures(restart)
    train(_cooling(scenario="6v6", init=str(cooled), init_exploration="continue", games=10), resumed)
    train(_cooling(scenario="6v6", init=str(cooled), init_exploration="continue", games=20), resumed)
    assert (resumed / "games.csv").read_bytes() == (straight / "games.csv").read_bytes()
    # another start is another run
    refused(resumed, _cooling(scenario="6v6", init=str(cooled), games=20), "init_exploration='restart'")
    # a run that continues a run that continued: where that one's schedule really ended, 40 + 20 games
    further = tmp_path / "further"
    train(_cooling(scenario="6v6", init=str(straight), init_exploration="continue", games=10), further)
    assert _temperatures(further) == pytest.approx(
        [a.algo.temperature_start * a.algo.temperature_decay ** ((60 + g) // 10) for g in range(10)], rel=1e-6)


@pytest.mark.parametrize(("key", "value"), [("init_output", "zero"), ("init_exploration", "continue")])
def test_how_a_start_begins_needs_a_start(key, value):
    with pytest.raises(UsageError, match=rf"{key}='{value}' needs init=") as e:
        cfg(**{key: value}).check()
    assert "\n" not in str(e.value)
