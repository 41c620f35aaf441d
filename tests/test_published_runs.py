"""The published runs are reproducible: every non-incremental experiment's seed 0, against both
opponents, retrained from its recorded overrides (and, for a run made before today's identity
format, the rules it was made under: run.folder.own_rules) for its first 1000 games, writes the first 1000
rows of the published games.csv (games.csv.gz once published, run/publish.py) byte for byte. A refactor of the game loop, the agent or the
learners that changes any number fails here."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from starcraft_rl import conf
from starcraft_rl.run.folder import FORMAT_1_OPPONENTS, own_rules
from starcraft_rl.run.games import games_file, open_games
from starcraft_rl.run.train import train

ROOT = Path(__file__).resolve().parents[1]
GAMES = 1000
EXPERIMENTS = ("3v3_sarsa", "3v3_nfs", "6v6_sarsa", "6v6_nfs")
OPPONENTS = {"focus_fire": ROOT / "results" / "runs", "builtin": ROOT / "results" / "builtin" / "runs"}
# two cases in the default run (one learner, one scenario each); the rest with the slow tests
FAST = {("3v3_sarsa", "builtin"), ("6v6_nfs", "focus_fire")}
CASES = [pytest.param(e, o, id=f"{e}-{o}", marks=() if (e, o) in FAST else pytest.mark.slow)
         for e in EXPERIMENTS for o in OPPONENTS]


def compose_train(overrides: list[str]):
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra
    from omegaconf import OmegaConf

    conf.register_configs()
    GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=str(conf.conf_dir()), version_base="1.3"):
        return OmegaConf.to_object(compose(config_name="train", overrides=overrides))


def first_lines(path: Path, n: int) -> bytes:
    """The first ``n`` lines of games.csv or, decompressed, games.csv.gz."""
    with open_games(path) as f:
        return b"".join(f.readline() for _ in range(n))


@pytest.mark.parametrize(("experiment", "opponent"), CASES)
def test_published_run_reproduces_byte_for_byte(experiment, opponent, tmp_path):
    run = OPPONENTS[opponent] / experiment / "seed0"
    overrides = yaml.safe_load((run / ".hydra" / "overrides.yaml").read_text())
    assert not any(o.startswith("init=") for o in overrides)
    rules = own_rules(run)
    cfg = compose_train([o for o in overrides if not o.startswith(("games=", "runs="))] + rules
                        + [f"games={GAMES}", "progress=false"])
    legacy = f"opponent={FORMAT_1_OPPONENTS.get(opponent)}" in rules  # a format 1 run played legacy_builtin
    assert cfg.opponent == (FORMAT_1_OPPONENTS[opponent] if legacy else opponent)
    train(cfg, tmp_path)
    got = (tmp_path / "games.csv").read_bytes()
    assert got.count(b"\n") == GAMES + 1
    assert got == first_lines(games_file(run), GAMES + 1)


# PPO's published runs (results/baselines): retrained from their recorded overrides in the same way
BASELINES = ROOT / "results" / "baselines"
PPO_RUNS = ["builtin/runs/3v3_ppo/seed0", "builtin/runs/6v6_ppo/seed0", "end_reward/all/6v6_ppo/seed11",
            "end_reward/living/6v6_ppo/seed12"]
# one case in the default run (the reported 3v3 PPO seed); the rest with the slow tests
PPO_CASES = [pytest.param(r, id=r, marks=() if i == 0 else pytest.mark.slow) for i, r in enumerate(PPO_RUNS)]


@pytest.mark.parametrize("folder", PPO_CASES)
def test_published_ppo_run_reproduces_byte_for_byte(folder, tmp_path):
    run = BASELINES / folder
    overrides = yaml.safe_load((run / ".hydra" / "overrides.yaml").read_text())
    cfg = compose_train([o for o in overrides if not o.startswith(("games=", "runs="))] + own_rules(run)
                        + [f"games={GAMES}", "progress=false"])
    assert cfg.algo.name == "ppo"
    train(cfg, tmp_path)
    got = (tmp_path / "games.csv").read_bytes()
    assert got.count(b"\n") == GAMES + 1
    assert got == first_lines(games_file(run), GAMES + 1)


def test_published_incremental_ppo_run_reproduces_byte_for_byte(tmp_path):
    # its start, the same seed's published 3v3 run (whose final networks are kept), copied under a
    # runs root of the test's own: experiments/6v6_incremental_ppo.yaml's init is ${runs}/3v3_ppo/seed0
    import shutil

    run = BASELINES / "builtin" / "runs" / "6v6_incremental_ppo" / "seed0"
    shutil.copytree(BASELINES / "builtin" / "runs" / "3v3_ppo" / "seed0", tmp_path / "runs" / "3v3_ppo" / "seed0")
    overrides = yaml.safe_load((run / ".hydra" / "overrides.yaml").read_text())
    cfg = compose_train([o for o in overrides if not o.startswith(("games=", "runs="))] + own_rules(run)
                        + [f"runs={tmp_path / 'runs'}", f"games={GAMES}", "progress=false"])
    assert cfg.algo.name == "ppo" and cfg.init == str(tmp_path / "runs" / "3v3_ppo" / "seed0")
    train(cfg, tmp_path / "out")
    assert (tmp_path / "out" / "games.csv").read_bytes() == first_lines(games_file(run), GAMES + 1)
