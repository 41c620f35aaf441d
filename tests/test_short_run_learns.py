"""A short run learns (issue 4): after a few thousand 3v3 games the greedy policy beats the
uniform-random choice among the same actions by a clear margin (about 25 s; seeded, so not flaky)."""

from __future__ import annotations

import numpy as np
import pytest

from starcraft_rl.config import LearnerConfig, TrainConfig
from starcraft_rl.run import checkpoint
from starcraft_rl.run.evaluate import play_policy
from starcraft_rl.run.train import train
from starcraft_rl.sim.battle import R_OUTCOME, R_RED_ALIVE


@pytest.mark.parametrize("algo", ["sarsa", "nfs"])
def test_short_run_beats_random_policy(tmp_path, algo):
    cfg = TrainConfig(scenario="3v3", algo=LearnerConfig(name=algo), games=4000, seed=0, opponent="builtin",
                      checkpoint_every=1000, progress=False)
    train(cfg, tmp_path)
    blob = checkpoint.load(tmp_path / "checkpoints" / "last.pt")
    weights = tuple(np.ascontiguousarray(a) for a in blob["weights"])
    agent = cfg.agent
    greedy = play_policy(weights, agent, cfg.game_settings(), "builtin", 500, 12345, "greedy")
    uniform = play_policy(weights, agent, cfg.game_settings(), "builtin", 500, 12345, "uniform")
    win_g = (greedy[:, R_OUTCOME] > 0).mean()
    win_u = (uniform[:, R_OUTCOME] > 0).mean()
    assert win_g > win_u + 0.2, (win_g, win_u)
    # against focus_fire (a much stronger opponent) the learned policy at least kills more
    greedy_ff = play_policy(weights, agent, cfg.game_settings(), "focus_fire", 500, 12345, "greedy")
    uniform_ff = play_policy(weights, agent, cfg.game_settings(), "focus_fire", 500, 12345, "uniform")
    assert greedy_ff[:, R_RED_ALIVE].mean() < uniform_ff[:, R_RED_ALIVE].mean()
