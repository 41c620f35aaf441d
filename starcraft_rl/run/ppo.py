"""One PPO run's games (``algo=ppo``): TorchRL's PettingZoo wrapper around our environment, played one
game at a time so that a PPO run has a Sarsa run's folder and guarantees (run/train.py drives both).

Game k is the environment's episode k (envs/parallel.py: the random streams of (seed, k), so its
start, engine dice and opponent dice are game k of any other learner's run), rolled out to its end by
TorchRL's ``EnvBase.rollout`` with the actor sampling. Every ``ppo_games_per_batch`` games the
episodes so far are one PPO batch (learn/ppo.py ``update``). TorchRL's collectors count frames, not
games, and run episodes across their batches; a run here counts games, saves checkpoints between
them and must play game k from game k's streams after a resume, so the rollout is per game.

Randomness: TorchRL's sampling draws from torch's global generator, so each game is played with it
seeded from (run seed, game, PPO_STREAM) and restored afterwards (torch.random.fork_rng); the
networks' initialisation from (seed, 0, INIT_STREAM), each update's minibatches from a generator of
(seed, update, UPDATE_STREAM). Torch runs on one thread here (the same numbers every time: a
multi-threaded sum may add in another order). So a run's games follow from its seed alone.

Checkpoints hold the networks and the optimizer, taken between games; games of a batch not yet
learned from are played again at a resume (same networks, same seeds: the same episodes) instead
of being stored, so a resumed run learns from exactly the batches of an uninterrupted one.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import torch

from starcraft_rl.config import TrainConfig
from starcraft_rl.learn import ppo
from starcraft_rl.run import checkpoint
from starcraft_rl.run import folder as runlog
from starcraft_rl.run.folder import GameRow
from starcraft_rl.sim.battle import R_BLUE_ALIVE, R_FRAMES, R_OUTCOME, R_RED_ALIVE
from starcraft_rl.sim.rng import new_state

PPO_STREAM = 4
"""random stream of a game's action sampling: (seed, game, PPO_STREAM)"""
INIT_STREAM = 5
"""the networks' initialisation: (seed, 0, INIT_STREAM)"""
UPDATE_STREAM = 6
"""an update's minibatch order: (seed, update index, UPDATE_STREAM)"""
ADAM_EPS = 1e-5
"""MAPPO's Adam epsilon (Yu et al. 2022, Appendix)"""


def torch_seed(seed: int, index: int, stream: int) -> int:
    """A torch seed (63 bits) drawn from the counter-based stream (seed, index, stream) (sim/rng.py)."""
    return int(new_state(seed, index, stream)[0]) & (2**63 - 1)


class PPOTrainer:
    """The state of one PPO run between games (run/train.py's loop calls play_one, save and finish,
    as it does the Sarsa and NFS Trainer's)."""

    def __init__(self, cfg: TrainConfig, run_dir: Path):
        from torchrl.envs.libs.pettingzoo import PettingZooWrapper

        from starcraft_rl.envs.parallel import MarineParallelEnv

        cfg.check()
        ppo.quiet_torchrl()
        torch.set_num_threads(1)
        self.cfg = cfg
        self.run_dir = Path(run_dir)
        a = cfg.algo
        self.base = MarineParallelEnv(cfg.scenario, cfg.opponent, cfg.seed, a.ppo_decision_interval or None,
                                      cfg.agent, cfg.time_limit, None, "rule", cfg.latency, cfg.timing, cfg.formation)
        # use_mask: a dead unit stays in the group, masked; done_on_any=False: the episode is the game
        self.env = PettingZooWrapper(self.base, use_mask=True, done_on_any=False, categorical_actions=True)
        n_agents = self.base.scenario.n_blue
        n_actions = self.base.action_space(self.base.possible_agents[0]).n
        d = self.base.observation_space(self.base.possible_agents[0])["observation"].shape[1]
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(torch_seed(cfg.seed, 0, INIT_STREAM))
            self.modules = ppo.make_modules(n_agents, n_actions, d, a)
        self.optimizer = torch.optim.Adam(self.modules.loss.parameters(), lr=a.learning_rate, eps=ADAM_EPS)
        self.next_game = 0
        self.wall_before = 0.0
        self.temperature_offset = 0  # no temperature schedule: the run/train.py interface
        self.batch: list = []
        """this batch's episodes so far (TensorDicts of TorchRL's rollouts)"""
        self.last_stats: dict[str, float] = {}
        ckpt = checkpoint.latest(self.run_dir)
        if ckpt is not None:
            blob = checkpoint.load_ppo(ckpt)
            self._load(blob, ckpt, optimizer=True)
            self.next_game = int(blob["next_game"])
            self.wall_before = float(blob.get("wall_time_s", 0.0))
            # the games of the unfinished batch, played again for their episodes (not for their rows)
            for game in range(self.next_game - self.next_game % a.ppo_games_per_batch, self.next_game):
                self.batch.append(self._rollout(game))
        elif cfg.init:
            # Sec. III-F's "reuse the trained neural networks", as for the paper's learners: both
            # networks carried, a fresh optimizer
            self._load(checkpoint.final_ppo(Path(cfg.init)), Path(cfg.init), optimizer=False)

    def _load(self, blob: dict, where: Path, optimizer: bool) -> None:
        try:
            self.modules.actor.load_state_dict(blob["actor"])
            self.modules.critic.load_state_dict(blob["critic"])
            if optimizer:
                self.optimizer.load_state_dict(blob["optimizer"])
        except (RuntimeError, KeyError, ValueError) as e:
            first = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
            raise checkpoint.CheckpointError(
                f"networks in '{where}' do not fit this run's (algo.hidden, algo.ppo_depth, algo.ppo_critic, "
                f"agent.max_units and agent.grid_cells must match; a central critic fits one scenario): {first}"
            ) from None

    def _rollout(self, game: int):
        from torchrl.envs.utils import ExplorationType, set_exploration_type

        with torch.random.fork_rng(devices=[]), torch.no_grad(), set_exploration_type(ExplorationType.RANDOM):
            torch.manual_seed(torch_seed(self.cfg.seed, game, PPO_STREAM))
            start = self.env.reset(options={"game": game})
            # at most time_limit steps: each plays at least one frame
            return self.env.rollout(self.cfg.time_limit + 1, self.modules.actor, auto_reset=False, tensordict=start,
                                    break_when_any_done=True)

    def play_one(self, game: int) -> GameRow:
        """Play game ``game`` and, at the end of a batch, learn from the batch; its games.csv row."""
        episode = self._rollout(game)
        res = self.base.result
        deciding = episode.get(ppo.PRESENT) & (episode.get(ppo.BUSY) < 0.5)
        reward = float(episode.get(("next", *ppo.REWARD)).sum())
        self.batch.append(episode)
        a = self.cfg.algo
        if (game + 1) % a.ppo_games_per_batch == 0:
            data = torch.cat(self.batch, 0)
            gen = torch.Generator().manual_seed(torch_seed(self.cfg.seed, game // a.ppo_games_per_batch, UPDATE_STREAM))
            self.last_stats = ppo.update(self.modules, self.optimizer, data, a, gen)
            self.batch = []
        # temperature: PPO samples from the softmax of its scores, a Boltzmann policy at temperature 1
        return GameRow(game, int(res[R_OUTCOME] > 0.5), int(res[R_OUTCOME] == 0.0), int(res[R_FRAMES]),
                       int(res[R_BLUE_ALIVE]), int(res[R_RED_ALIVE]), reward, 1.0, int(deciding.sum()))

    def _state(self) -> dict:
        return {"actor": self.modules.actor.state_dict(), "critic": self.modules.critic.state_dict()}

    def _config(self) -> dict:
        config = dataclasses.asdict(self.cfg)
        config["init"] = runlog.recorded_init(self.cfg.init, self.run_dir)
        return config

    def save(self, wall_time_s: float | None = None) -> None:
        """A checkpoint at ``next_game`` (networks and optimizer; the batch's games are played again)."""
        checkpoint.save_ppo(self.run_dir / checkpoint.CHECKPOINT, self.next_game, self._config(), self._state(),
                            self.optimizer.state_dict(), self.wall_before if wall_time_s is None else wall_time_s)

    def finish(self, games: int) -> None:
        """The final networks (checkpoint.POLICY_FILE) at the run's target."""
        checkpoint.save_ppo(self.run_dir / checkpoint.POLICY_FILE, games, self._config(), self._state())

