"""PPO's speed on one core (algo=ppo, issue 27): games a second of a 3v3 (or another) run against builtin with
conf/algo/ppo.yaml's settings, and where its time goes.

Over a run's first GAMES games (default 320, ten updates of 32 games), in a scratch folder, by the
clock (CPU time beside it), the time split into:

- our environment's steps (envs/parallel.py step_arrays: the frames played and the observations
  written, compiled), every game's;
- the rest of the batched environment's step (envs/batched.py: the games' arrays into one tensordict);
- the actor's forward pass and the sampling (learn/ppo.py GameSampler);
- the PPO updates (GAE, the epochs' passes);
- the rest (TorchRL's rollout loop, resets, games.csv, checkpoints).

``python -m benchmarks.ppo [GAMES] [SCENARIO]`` (``python -m benchmarks.run ppo``: 320 games, 3v3).
"""

from __future__ import annotations

import json
import sys
import tempfile
import time
from pathlib import Path


def _timed(fn, bucket: dict, key: str):
    def wrapper(*args, **kwargs):
        t = time.perf_counter()
        try:
            return fn(*args, **kwargs)
        finally:
            bucket[key] += time.perf_counter() - t
    return wrapper


class _TimedSampler:
    def __init__(self, inner, bucket: dict):
        self.inner, self.bucket = inner, bucket

    def reset(self, seeds):
        self.inner.reset(seeds)

    def __call__(self, td):
        return _timed(self.inner, self.bucket, "actor")(td)


def main(games: int = 320, scenario: str = "3v3") -> None:
    import yaml

    from starcraft_rl.conf import conf_dir
    from starcraft_rl.config import AgentConfig, LearnerConfig, TrainConfig
    from starcraft_rl.learn import ppo
    from starcraft_rl.run import train as train_mod
    from starcraft_rl.run.ppo import PPOTrainer

    settings = yaml.safe_load((conf_dir() / "algo" / "ppo.yaml").read_text())  # scrl train algo=ppo's
    algo, agent = LearnerConfig(**settings["algo"]), AgentConfig(**settings["agent"])
    with tempfile.TemporaryDirectory() as tmp:
        cfg = TrainConfig(scenario=scenario, algo=algo, agent=agent, opponent="builtin", games=games, progress=False,
                          checkpoint_every=1000, runs=tmp)
        run = Path(tmp) / "run"
        t = {"env": 0.0, "wrapper": 0.0, "actor": 0.0, "update": 0.0}

        def make(cfg, run_dir):
            trainer = PPOTrainer(cfg, run_dir)
            for game in trainer.env.games:
                game.step_arrays = _timed(game.step_arrays, t, "env")
            trainer.env._step = _timed(trainer.env._step, t, "wrapper")
            trainer.sampler = _TimedSampler(trainer.sampler, t)
            return trainer

        update = ppo.update
        ppo.update = _timed(update, t, "update")
        make_trainer = train_mod.make_trainer
        train_mod.make_trainer = make
        try:
            wall, cpu = time.perf_counter(), time.process_time()
            train_mod.train(cfg, run)  # the environment compiles in make (cached after the first time)
            wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
        finally:
            ppo.update = update
            train_mod.make_trainer = make_trainer
        summary = json.loads((run / "summary.json").read_text())
        assert len((run / "games.csv").read_text().splitlines()) - 1 == games
    played = summary["wall_time_s"]
    t["wrapper"] -= t["env"]
    rest = played - sum(t.values())
    print(f"{scenario} PPO against builtin, {games} games, {games // algo.ppo_games_per_batch} updates, one thread")
    print(f"  games a second: {games / played:.1f} (the run's own clock, compiling left out; "
          f"{wall:.1f} s wall and {cpu:.1f} s CPU for the whole call)")
    print(f"  a 50,000-game run at this rate: {50000 / (games / played) / 60:.0f} min")
    for key, what in (("env", "our environment's steps"), ("wrapper", "the batched env around them"),
                      ("actor", "the actor (scores, sampling)"), ("update", "the PPO updates")):
        print(f"  {what:32s} {1000 * t[key] / games:7.1f} ms a game  {100 * t[key] / played:5.1f} %")
    print(f"  {'the rest (rollout loop, resets, log)':32s} {1000 * rest / games:7.1f} ms a game  {100 * rest / played:5.1f} %")


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:2]), *sys.argv[2:3])
