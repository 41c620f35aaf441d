"""One PPO run's games (``algo=ppo``), played so that a PPO run has a Sarsa run's folder and
guarantees (run/train.py drives both).

Game k is the environment's episode k (envs/parallel.py: the random streams of (seed, k), so its
start, engine dice and opponent dice are game k of any other learner's run). Every
``ppo_games_per_batch`` games are one PPO batch (learn/ppo.py ``update``), played with the same
networks, GAMES_AT_ONCE at a time in one TorchRL environment (envs/batched.py; rolled out to the
last game's end by TorchRL's ``EnvBase.rollout``), each game's actions drawn from its own generator
of (seed, game, PPO_STREAM) (learn/ppo.py GameSampler). So game k is the same whichever games share
its steps: TorchRL's PettingZooWrapper around our PettingZoo environment, one game at a time, plays
the same episodes (tests/test_ppo.py), at a quarter of the speed (benchmarks/ppo.py). TorchRL's
collectors count frames, not games, and run episodes across their batches; a run here counts games,
saves checkpoints between them and must play game k from game k's streams after a resume, so the
rollouts are per batch of games.

Other randomness: the networks' initialisation from (seed, 0, INIT_STREAM), each update's minibatch
order from (seed, update, UPDATE_STREAM); torch on one thread (a multi-threaded sum may add in
another order). So a run's games follow from its seed alone.

Checkpoints hold the networks and the optimizer, taken between games; the games of a batch not yet
learned from are played again at a resume (same networks, same seeds: the same episodes) instead
of being stored, so a resumed run learns from exactly the batches of an uninterrupted one.
"""

from __future__ import annotations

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


GAMES_AT_ONCE = 32
"""games played side by side in one environment step (envs/batched.py); the games do not depend on it
(learn/ppo.py GameSampler), but for the last bits of the scores (so it is fixed), and it sets the
memory: a 6v6 step of 32 games holds 1 MB of (compact) observations, and a rollout keeps each step's
twice, so one game that runs to the time limit (2,400 frames, 300 steps of 8) holds the chunk's at
0.6 GB; with ``ppo_decision_interval=0`` (a step a decision) the steps are more and so is the memory"""


class PPOTrainer:
    """The state of one PPO run between games (run/train.py's loop calls play_one, save and finish,
    as it does the Sarsa and NFS Trainer's)."""

    def __init__(self, cfg: TrainConfig, run_dir: Path):
        from starcraft_rl.envs.batched import MarineBatchEnv
        from starcraft_rl.envs.parallel import MarineParallelEnv

        cfg.check()
        torch.set_num_threads(1)
        self.cfg = cfg
        self.run_dir = Path(run_dir)
        a = cfg.algo

        def one_game() -> MarineParallelEnv:
            return MarineParallelEnv(cfg.scenario, cfg.opponent, cfg.seed, a.ppo_decision_interval or None, cfg.agent,
                                     cfg.time_limit, None, "rule", cfg.latency, cfg.timing, cfg.formation)

        self.at_once = min(GAMES_AT_ONCE, a.ppo_games_per_batch)
        self.env = MarineBatchEnv(one_game, self.at_once)
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(torch_seed(cfg.seed, 0, INIT_STREAM))
            self.modules = ppo.make_modules(self.env.n_agents, self.env.n_actions, self.env.d, a,
                                            self.env.games[0].scenario.n_red)
        self.sampler = ppo.GameSampler(self.modules.actor)
        self.optimizer = torch.optim.Adam(self.modules.loss.parameters(), lr=a.learning_rate, eps=ADAM_EPS)
        self.next_game = 0
        self.wall_before = 0.0
        self.batch: list = []
        """this batch's rollouts so far (TensorDicts of TorchRL's rollouts, GAMES_AT_ONCE games each)"""
        self.rows: dict[int, GameRow] = {}
        """the rows of the games played and not yet handed out"""
        ckpt = checkpoint.latest(self.run_dir)
        if ckpt is not None:
            blob = checkpoint.load_ppo(ckpt)
            self._load(blob, ckpt, optimizer=True)
            self.next_game = int(blob["next_game"])
            self.wall_before = float(blob.get("wall_time_s", 0.0))
            # the games of the unfinished batch, played again for their episodes (their rows are written)
            first = self.next_game - self.next_game % a.ppo_games_per_batch
            for start in range(first, self.next_game, self.at_once):
                self._play(start)
            self.rows = {g: r for g, r in self.rows.items() if g >= self.next_game}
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
                f"agent.max_units and agent.grid_cells must match; a central critic fits one scenario; networks saved "
                f"before the attack network's first layer was split out, commit 3304605, do not fit either): {first}"
            ) from None

    def _play(self, start: int) -> None:
        """Play the games from ``start`` to the end of its chunk of GAMES_AT_ONCE within its batch in one
        rollout; keep the rollout for the update and each game's row. The chunks do not depend on the
        run's target (games past it are played and not kept): the same games share the same steps
        whatever ``games=`` says, so a run extended later, or resumed, computes exactly what one long
        run does (a float32 product of another shape could round otherwise in its last bits)."""
        from torchrl.envs.utils import ExplorationType, set_exploration_type

        a = self.cfg.algo
        end = min(start + self.at_once, start - start % a.ppo_games_per_batch + a.ppo_games_per_batch)
        games = list(range(start, end))
        self.env.next_games = games
        # each game slot's own draws; a slot without a game draws from a stream no game uses
        self.sampler.reset([torch_seed(self.cfg.seed, g, PPO_STREAM) for g in games]
                           + [0] * (self.at_once - len(games)))
        with torch.no_grad(), set_exploration_type(ExplorationType.RANDOM):
            # at most time_limit steps: each plays at least one frame
            data = self.env.rollout(self.cfg.time_limit + 1, self.sampler, auto_reset=False,
                                    tensordict=self.env.reset(), break_when_any_done=True)
        self.batch.append(data)
        deciding = ppo.decisions(data).sum((0, 2))  # a game slot's decisions
        rewards = data.get(("next", *ppo.REWARD)).sum((0, 2, 3))
        for b, game in enumerate(games):
            res = self.env.games[b].result
            # temperature: PPO samples from the softmax of its scores, a Boltzmann policy at temperature 1
            self.rows[game] = GameRow(game, int(res[R_OUTCOME] > 0.5), int(res[R_OUTCOME] == 0.0), int(res[R_FRAMES]),
                                      int(res[R_BLUE_ALIVE]), int(res[R_RED_ALIVE]), float(rewards[b]), 1.0,
                                      int(deciding[b]))

    def play_one(self, game: int) -> GameRow:
        """Game ``game``'s row (its chunk of games played first if it has not been); at the end of a
        batch, PPO on the batch."""
        if game not in self.rows:
            self._play(game)
        row = self.rows.pop(game)
        a = self.cfg.algo
        if (game + 1) % a.ppo_games_per_batch == 0:
            # (a batch of one chunk, the default, is not copied)
            data = self.batch[0] if len(self.batch) == 1 else torch.cat(self.batch, 0)
            gen = torch.Generator().manual_seed(torch_seed(self.cfg.seed, game // a.ppo_games_per_batch, UPDATE_STREAM))
            ppo.update(self.modules, self.optimizer, data, a, gen)
            self.batch = []
        return row

    def _state(self) -> dict:
        return {"actor": self.modules.actor.state_dict(), "critic": self.modules.critic.state_dict()}

    def save(self, wall_time_s: float | None = None) -> None:
        """A checkpoint at ``next_game`` (networks and optimizer; the batch's games are played again)."""
        checkpoint.save_ppo(self.run_dir / checkpoint.CHECKPOINT, self.next_game,
                            runlog.recorded_config(self.cfg, self.run_dir), self._state(),
                            self.optimizer.state_dict(), self.wall_before if wall_time_s is None else wall_time_s)

    def finish(self, games: int) -> None:
        """The final networks (checkpoint.POLICY_FILE) at the run's target."""
        checkpoint.save_ppo(self.run_dir / checkpoint.POLICY_FILE, games, runlog.recorded_config(self.cfg, self.run_dir),
                            self._state())

