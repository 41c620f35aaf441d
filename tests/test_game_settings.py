"""A game's settings are one bundle (sim/settings.py): every command builds it once from its config,
and ``evaluate`` and ``replay`` of a run play the run's own games unless the command changes them."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from starcraft_rl import cli
from starcraft_rl.agent.params import agent_params
from starcraft_rl.config import (
    AgentConfig,
    DuelConfig,
    EvaluateConfig,
    InspectConfig,
    ReplayConfig,
    TrainConfig,
    UsageError,
)
from starcraft_rl.learn.qnet import init_weights
from starcraft_rl.run import checkpoint
from starcraft_rl.run.evaluate import evaluate, play_policy
from starcraft_rl.run.folder import IDENTITY_FILE, IDENTITY_FORMAT, own_game_settings
from starcraft_rl.sim.settings import LATENCY, TIME_LIMIT, GameSettings
from starcraft_rl.viz.replay import make_recording


def test_every_command_builds_the_same_bundle_from_the_same_keys():
    expected = GameSettings("6v6", False, 900, 1)
    assert TrainConfig(scenario="6v6", time_limit=900, latency=1).game_settings() == expected
    assert DuelConfig(scenario="6v6", time_limit=900, latency=1).game_settings() == expected
    assert DuelConfig(scenario="6v6", mirror=True).game_settings() == GameSettings("6v6", True, TIME_LIMIT, LATENCY)
    assert InspectConfig(scenario="6v6", latency=1).game_settings() == GameSettings("6v6", False, TIME_LIMIT, 1)
    own = GameSettings("3v3", False, 1200, 0)
    assert EvaluateConfig(run="r").game_settings(own) == own
    assert EvaluateConfig(run="r", latency=2, scenario="6v6").game_settings(own) == GameSettings("6v6", False, 1200, 2)
    assert ReplayConfig().game_settings(None) == GameSettings("3v3", False, TIME_LIMIT, LATENCY)
    assert ReplayConfig(run="r", time_limit=50).game_settings(own) == GameSettings("3v3", False, 50, 0)


def _run(tmp_path, scenario="3v3", time_limit=300, latency=0):
    """A run folder: random networks (a checkpoint) and an identity recording its game settings."""
    agent = AgentConfig()
    d = agent_params(agent).input_size
    weights = tuple(np.ascontiguousarray(a) for a in init_weights(d, 8, 5, 1.0, output_scale=1.0))
    run = tmp_path / "runs" / "x" / "seed0"
    config = dataclasses.asdict(TrainConfig(scenario=scenario, time_limit=time_limit, latency=latency))
    checkpoint.save(run / "checkpoints" / "last.pt", weights, 10, config)
    ident = {key: config[key] for key in ("scenario", "algo", "agent", "seed", "opponent", "init", "time_limit",
                                          "latency")}
    (run / IDENTITY_FILE).write_text(json.dumps({"format": IDENTITY_FORMAT, **ident, "games": 20}))
    return run, weights, agent


def test_a_run_folder_says_its_own_game_settings(tmp_path):
    run, _, _ = _run(tmp_path, "6v6", 300, 0)
    assert own_game_settings(run, {}) == GameSettings("6v6", False, 300, 0)


def test_evaluate_plays_the_runs_own_games_and_says_so(tmp_path):
    run, weights, agent = _run(tmp_path, "3v3", 300, 0)
    said = []
    summary = evaluate(EvaluateConfig(run=str(run), games=6, opponent="focus_fire", progress=False), said.append)
    assert (summary["scenario"], summary["time_limit"], summary["latency"]) == ("3v3", 300, 0)
    assert len(said) == 1 and "(the run's own settings)" in said[0] and "10 of 20 games trained" in said[0]
    own = play_policy(weights, agent, GameSettings("3v3", False, 300, 0), "focus_fire", 6, EvaluateConfig.seed)
    assert summary["wins"] == int((own[:, 0] == 1.0).sum())
    said.clear()
    changed = evaluate(EvaluateConfig(run=str(run), games=6, opponent="focus_fire", latency=2, progress=False),
                       said.append)
    assert changed["latency"] == 2 and "the run's own settings but latency" in said[0]


def test_replay_of_a_run_takes_its_scenario_and_refuses_what_it_would_ignore(tmp_path):
    run, _, _ = _run(tmp_path, "6v6", 200, 0)
    said = []
    rec = make_recording(ReplayConfig(run=str(run), out=str(tmp_path / "r.npz")), said.append)
    assert rec.scenario.name == "6v6" and rec.header["time_limit"] == 200
    assert "(the run's own)" in said[0]
    with pytest.raises(UsageError, match=r"^blue='kiter': with run= the run's agent plays blue"):
        ReplayConfig(run=str(run), blue="kiter").check()
    with pytest.raises(UsageError, match=r"^run= plays a new game; file= renders a recording"):
        ReplayConfig(run=str(run), file="x.npz").check()
    with pytest.raises(UsageError, match=r"^latency= plays a new game"):
        ReplayConfig(file="x.npz", latency=0).check()


def test_the_command_line_refuses_a_replay_setting_it_would_ignore(tmp_path, capsys):
    run, _, _ = _run(tmp_path)
    assert cli.main(["replay", f"run={run}", "blue=kiter", f"out={tmp_path / 'r.gif'}"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "blue='kiter'" in err
    assert not (tmp_path / "r.gif").exists()


def test_the_recording_size_check_counts_the_recorded_columns():
    """config.py checks a replay's memory without importing the simulator: its count of numbers a unit
    and frame is the battle matrix's and the events' columns."""
    from starcraft_rl.config import RECORDED_NUMBERS
    from starcraft_rl.sim.battle import N_EVENTS, N_FIELDS

    assert RECORDED_NUMBERS == N_FIELDS + N_EVENTS
    # 86,401 frames x 128 units x 45 numbers x 8 bytes = 3.71 GiB; 46,001 frames: 1.97 GiB
    with pytest.raises(UsageError, match=r"^time_limit=86400: a recording of 128 units that long needs 3.7 GiB"):
        ReplayConfig(scenario="64v64", time_limit=86400).check()
    ReplayConfig(scenario="64v64", time_limit=46000).check()  # allowed
