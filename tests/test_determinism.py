"""Same seed, same games: a game's result depends only on (seed, game index), not on the batch,
the chunking or the number of worker processes that played it."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from starcraft_rl.config import DuelConfig
from starcraft_rl.run.duel import duel_results, run_duel
from starcraft_rl.sim.game import play_scripted_games
from starcraft_rl.sim.scenarios import make_scenario, scenario_array
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.settings import Game
from starcraft_rl.sim.units import unit_table

TABLE = unit_table()
PAIRS = [("focus_fire", "focus_fire"), ("builtin", "random"), ("kiter", "attack_weakest")]


def play(seed: int, games, scenario: str = "3v3", blue: str = "focus_fire", red: str = "focus_fire",
         latency: int = 0):
    sc = scenario_array(make_scenario(scenario))
    games = np.asarray(games, dtype=np.int64)
    return play_scripted_games(seed, games, Game(sc, TABLE, 2400, latency), script_index(blue), script_index(red), True)


@pytest.mark.parametrize(("blue", "red"), PAIRS)
def test_the_same_seed_gives_the_same_results(blue, red):
    first = play(3, range(500), "6v6", blue, red)
    assert np.array_equal(first, play(3, range(500), "6v6", blue, red))
    assert not np.array_equal(first, play(4, range(500), "6v6", blue, red))


@pytest.mark.parametrize(("blue", "red"), PAIRS)
def test_a_game_is_the_same_alone_or_in_a_batch_of_1000(blue, red):
    batch = play(0, range(1000), "3v3", blue, red)
    for k in (0, 1, 137, 999):
        assert np.array_equal(play(0, [k], "3v3", blue, red)[0], batch[k])
    # in any order, and beside other games
    shuffled = np.random.default_rng(0).permutation(1000)
    assert np.array_equal(play(0, shuffled, "3v3", blue, red), batch[shuffled])


def test_two_workers_give_the_same_results_as_one():
    cfg = DuelConfig(scenario="3v3", blue="builtin", red="random", games=3000, seed=9, progress=False)
    one, _ = duel_results(cfg)
    two, _ = duel_results(dataclasses.replace(cfg, workers=2))
    assert np.array_equal(one, two)
    assert np.array_equal(one, play(9, range(3000), "3v3", "builtin", "random", cfg.latency))


def test_the_duel_summary_does_not_depend_on_the_workers():
    cfg = DuelConfig(scenario="5v6", blue="kiter", red="focus_fire", games=1200, seed=2, progress=False)
    one = run_duel(cfg)
    two = run_duel(dataclasses.replace(cfg, workers=2))
    one.pop("games_per_second"), two.pop("games_per_second")
    assert one == two


# --- a run interrupted by Ctrl-C, then killed, ends as an uninterrupted run -----------------------
def _rows(csv) -> int:
    try:
        return csv.read_bytes().count(b"\n") - 1
    except FileNotFoundError:
        return -1


def _start_train(run, overrides):
    import os
    import subprocess
    import sys
    from pathlib import Path

    env = {**os.environ, "PYTHONPATH": str(Path(__file__).resolve().parent.parent)}
    return subprocess.Popen(
        [sys.executable, "-m", "starcraft_rl.cli", "train", *overrides, f"hydra.run.dir={run}"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
    )


def _wait_for_rows(proc, csv, rows: int) -> None:
    import time

    deadline = time.monotonic() + 240
    while _rows(csv) < rows:
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "the run did not start"
        time.sleep(0.01)


def test_ctrl_c_then_kill_9_then_a_rerun_give_the_uninterrupted_run(tmp_path):
    """``scrl train`` stopped by Ctrl-C (one line, exit 130, the checkpoint at the last finished
    game), resumed and killed with SIGKILL mid-block, then resumed to the end: games.csv and the
    networks are those of a run never interrupted."""
    import signal

    from starcraft_rl.config import LearnerConfig, TrainConfig
    from starcraft_rl.run import checkpoint
    from starcraft_rl.run.train import train

    games, every = 600, 50
    cfg = TrainConfig(scenario="3v3", algo=LearnerConfig(name="nfs", nfs_every=20, nfs_window=40), games=games,
                      seed=3, checkpoint_every=every, progress=True)
    overrides = ["scenario=3v3", "algo=nfs", "algo.nfs_every=20", "algo.nfs_window=40", f"games={games}",
                 "seed=3", f"checkpoint_every={every}"]
    run, csv = tmp_path / "run", tmp_path / "run" / "games.csv"

    proc = _start_train(run, overrides)
    _wait_for_rows(proc, csv, every)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=120)
    stopped = checkpoint.load(run / "checkpoints" / "last.pt")["next_game"]
    assert proc.returncode == 130 and out == ""
    # besides the compile's notices (compile_cache.compiling, when a first NFS fit compiles), one line
    said = "".join(line for line in err.splitlines(keepends=True) if not line.startswith(("compiling ", "compiled ")))
    assert said == f"interrupted: stopped after game {stopped} of {games}; run folder '{run.resolve()}' saved there, " \
                   "and the same command resumes it\n"
    assert every <= stopped < games and _rows(csv) == stopped

    proc = _start_train(run, overrides)
    _wait_for_rows(proc, csv, stopped + 1)  # a block past the Ctrl-C is on disk
    proc.kill()
    proc.communicate()
    assert not (run / "summary.json").exists()

    summary = train(dataclasses.replace(cfg, progress=False), run)
    train(dataclasses.replace(cfg, progress=False), tmp_path / "straight")
    assert csv.read_bytes() == (tmp_path / "straight" / "games.csv").read_bytes()
    assert summary["games"] == games and summary["complete"]
    for a, b in zip(checkpoint.load_weights(run / "weights.npz")[0],
                    checkpoint.load_weights(tmp_path / "straight" / "weights.npz")[0]):
        assert np.array_equal(a, b)
