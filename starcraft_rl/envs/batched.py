"""Several games in one TorchRL environment step: ``MarineBatchEnv``, for PPO's rollouts (run/ppo.py).

TorchRL's ``PettingZooWrapper`` turns our environment's per-agent dicts into tensordicts at every
step; on one core that took ten times as long as the step itself (benchmarks/ppo.py), and the actor's
forward pass on one game's three units cost as much again. This environment plays ``n_games`` games
(MarineParallelEnv's, each with its own episode index) side by side and writes their arrays straight
into one tensordict, so both costs are paid once for all of them. Its layout is the wrapper's with a
games dimension before the agents': the group ``marine`` has batch [n_games, n_blue] and the keys
the wrapper writes with ``use_mask=True, done_on_any=False`` (``observation/observation``,
``action_mask``, ``mask``, ``info/busy``, ``reward``, ``done``, ``terminated``, ``truncated``), with
the same values (tests/test_ppo.py plays a game both ways), but for the observation, which is compact
(``compact``): a unit's evade row, then for each of the scenario's enemies only what its candidate's
row adds to the evade row, in the entries where they may differ. Every other entry of a candidate's row is the evade
row's (sensing.candidate_features), and the rows past the scenario's enemies are zero and masked in
every step, so the actor (learn/ppo.py) computes the same scores from either; the rollouts' largest
tensor is a quarter of the rows' at 6v6 (1,263 entries a unit against 5,229) and a fifth at 3v3. The
environment itself is unbatched: its
``done`` is "every game's units have left it"; a game that is over stays so, its units masked, until the next
``reset``. A reset starts the episodes ``next_games`` names, one a slot (slots beyond them stay over
and masked).
"""

from __future__ import annotations

import numpy as np
import torch
from tensordict import TensorDict
from torchrl.data import Categorical, Composite, Unbounded
from torchrl.envs import EnvBase

from starcraft_rl.agent.layout import candidate_blocks, grid_cells_of

GROUP = "marine"


def compact(rows: torch.Tensor, n_enemies: int, blocks: tuple[slice, ...]) -> torch.Tensor:
    """The compact observation of units' rows (envs/parallel.py: [..., 1 + M, d], or at least
    1 + ``n_enemies`` rows): [..., d + n_enemies * C], the evade row (row 0), then for each enemy k what
    row 1 + k adds to it in ``blocks`` (agent/layout.py candidate_blocks; C entries in all): the
    entries there less the evade row's. Row 1 + k is the evade row plus these, where it is allowed."""
    cand = torch.cat([rows[..., 1 : 1 + n_enemies, b] - rows[..., :1, b] for b in blocks], -1)  # [..., n_enemies, C]
    return torch.cat([rows[..., 0, :], cand.flatten(-2)], -1)


class MarineBatchEnv(EnvBase):
    """``n_games`` MarineParallelEnv games (built by ``make()``) in one step; see the module docstring."""

    def __init__(self, make, n_games: int):
        super().__init__(batch_size=torch.Size([]), allow_done_after_reset=True)
        self.games = [make() for _ in range(n_games)]
        g = self.games[0]
        self.n_games, self.n_agents = n_games, g.scenario.n_blue
        space = g.observation_space(g.possible_agents[0])["observation"]
        self.n_actions, self.d = space.shape
        self.n_enemies = g.scenario.n_red
        self.blocks = candidate_blocks(grid_cells_of(self.d, self.n_actions - 1))
        shape = (n_games, self.n_agents)
        size = self.d + self.n_enemies * sum(b.stop - b.start for b in self.blocks)
        obs = Composite(observation=Unbounded((*shape, size), dtype=torch.float32), shape=shape)
        info = Composite(busy=Unbounded(shape, dtype=torch.float32), shape=shape)
        self.full_observation_spec = Composite({GROUP: Composite(
            observation=obs, action_mask=Categorical(2, (*shape, self.n_actions), dtype=torch.bool),
            mask=Categorical(2, shape, dtype=torch.bool), info=info, shape=shape)})
        self.full_action_spec = Composite({GROUP: Composite(action=Categorical(self.n_actions, shape), shape=shape)})
        self.full_reward_spec = Composite({GROUP: Composite(reward=Unbounded((*shape, 1)), shape=shape)})
        flag = Categorical(2, (*shape, 1), dtype=torch.bool)
        root = Categorical(2, (1,), dtype=torch.bool)
        self.full_done_spec = Composite(done=root, terminated=root.clone(), truncated=root.clone(),
                                        **{GROUP: Composite(done=flag, terminated=flag.clone(), truncated=flag.clone(),
                                                            shape=shape)})
        self._term = np.zeros(shape, dtype=bool)
        self._trunc = np.zeros(shape, dtype=bool)
        self._present = np.zeros(shape, dtype=bool)
        self.next_games: list[int] = []
        """the episodes the next reset starts, slot by slot (at most n_games)"""

    def _blank(self):
        shape = (self.n_games, self.n_agents)
        # the rows the games write (the evade row and the scenario's enemies', envs/observe.py), compacted in _out
        return (np.zeros((*shape, 1 + self.n_enemies, self.d), np.float32), np.zeros((*shape, self.n_actions), np.int8),
                np.zeros(shape, bool), np.zeros(shape, np.float32))

    def _out(self, obs, mask, written, present, busy, reward=None):
        over = not present.any()  # every game's units have left it (a game over at its reset: after a step)
        # as the wrapper's: the action mask of a unit out of the game allows every action (its sample is
        # masked), and a unit not in the step is terminated and truncated
        allowed = mask.astype(bool) | ~present[..., None]
        self._term |= ~written
        self._trunc |= ~written
        self._present = present
        g = {"observation": {"observation": compact(torch.from_numpy(obs), self.n_enemies, self.blocks)}, "action_mask": torch.from_numpy(allowed),
             "mask": torch.from_numpy(present), "info": {"busy": torch.from_numpy(busy)},
             "done": torch.from_numpy((self._term | self._trunc)[..., None]),
             "terminated": torch.from_numpy(self._term[..., None].copy()),
             "truncated": torch.from_numpy(self._trunc[..., None].copy())}
        if reward is not None:
            g["reward"] = torch.from_numpy(reward[..., None])
        shape = (self.n_games, self.n_agents)
        flag = torch.tensor([over])
        return TensorDict({GROUP: TensorDict(g, batch_size=shape), "done": flag, "terminated": flag.clone(),
                           "truncated": torch.zeros(1, dtype=torch.bool)}, batch_size=[])

    def _reset(self, tensordict=None, **kwargs):
        games = list(self.next_games)
        if len(games) > self.n_games:
            raise ValueError(f"next_games names {len(games)} episodes; this environment has {self.n_games} slots")
        obs, mask, present, busy = self._blank()
        for b, game in enumerate(games):
            present[b], busy[b] = self.games[b].reset_arrays(game, obs[b], mask[b])
        self._term[:] = False
        self._trunc[:] = False
        return self._out(obs, mask, present, present, busy)

    def _step(self, tensordict):
        actions = tensordict.get((GROUP, "action")).numpy()
        obs, mask, present, busy = self._blank()
        reward = np.zeros(present.shape, np.float32)
        written = self._present.copy()  # the units going into the step: their observations are written
        for b in range(self.n_games):
            if not written[b].any():  # no game, or its end already stepped (a game over at its reset is not)
                continue
            s = self.games[b].step_arrays(actions[b], obs[b], mask[b])
            reward[b] = s.rewards
            self._term[b] = s.terminated
            self._trunc[b] = s.truncated
            present[b] = s.present
            busy[b] = s.busy
        return self._out(obs, mask, written, present, busy, reward)

    def _set_seed(self, seed):
        return seed
