"""The whole blue side as one Gymnasium agent: the parallel env's agents stacked along a first axis.

Observation ``{"observation": float32 (n_blue, 1 + M, D), "action_mask": int8 (n_blue, 1 + M)}``:
row i is marine_i's observation (parallel.py); the rows of a marine dead before this step are zero
and its mask allows evade only. Action ``MultiDiscrete([1 + M] * n_blue)``: entry i is marine_i's action; entries of
busy or dead marines are ignored. Reward: the sum of the marines' rewards. ``info["busy"]`` and
``info["alive"]`` are bool arrays (n_blue,), ``info["rewards"]`` the per-marine rewards. Timing,
rewards and seeding are the parallel env's.
"""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium
import numpy as np

from starcraft_rl.envs.parallel import MarineParallelEnv
from starcraft_rl.sim.settings import TIME_LIMIT


class MarineCentralEnv(gymnasium.Env):
    metadata: ClassVar[dict] = {"render_modes": ["ansi"]}

    def __init__(self, **kwargs: Any):
        self.par = MarineParallelEnv(**kwargs)
        self.render_mode = self.par.render_mode
        first = self.par.possible_agents[0]
        n_b, n_a = len(self.par.possible_agents), self.par.action_space(first).n
        inner = self.par.observation_space(first)
        box = inner["observation"]
        self.observation_space = gymnasium.spaces.Dict({
            "observation": gymnasium.spaces.Box(0.0, float(box.high.max()), (n_b,) + box.shape, np.float32),
            "action_mask": gymnasium.spaces.Box(0, 1, (n_b, n_a), np.int8),
        })
        self.action_space = gymnasium.spaces.MultiDiscrete([n_a] * n_b)
        self._obs = self._empty()

    def _empty(self) -> dict[str, np.ndarray]:
        space = self.observation_space
        obs = {"observation": np.zeros(space["observation"].shape, np.float32),
               "action_mask": np.zeros(space["action_mask"].shape, np.int8)}
        obs["action_mask"][:, 0] = 1
        return obs

    def _pack(self, per_agent: dict, infos: dict) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        obs = self._empty()
        n_b = len(self.par.possible_agents)
        busy = np.zeros(n_b, dtype=bool)
        alive = np.zeros(n_b, dtype=bool)
        for i, a in enumerate(self.par.possible_agents):
            if a in per_agent:  # the agents of this step, including those that just died
                obs["observation"][i] = per_agent[a]["observation"]
                obs["action_mask"][i] = per_agent[a]["action_mask"]
                busy[i] = infos[a]["busy"]
            alive[i] = a in self.par.agents
        return obs, {"busy": busy, "alive": alive, "frame": self.par.frame}

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        obs, infos = self.par.reset(seed=seed, options=options)
        return self._pack(obs, infos)

    def step(self, action):
        action = np.asarray(action)
        live = list(self.par.agents)
        acts = {a: int(action[self.par.possible_agents.index(a)]) for a in live}
        obs, rewards, _, truncs, infos = self.par.step(acts)
        packed, info = self._pack(obs, infos)
        info["rewards"] = np.array([rewards.get(a, 0.0) for a in self.par.possible_agents])
        over = not self.par.agents
        truncated = over and any(truncs.values())
        if over:
            info["outcome"] = next(iter(infos.values()))["outcome"]
        return packed, float(sum(rewards.values())), over and not truncated, truncated, info

    def render(self) -> str | None:
        return self.par.render()


def gym_env(scenario: str = "3v3", opponent: str = "focus_fire", seed: int = 0, decision_interval: int | None = None,
            agent_config=None, time_limit: int = TIME_LIMIT, render_mode: str | None = None,
            phase_one: str = "rule") -> MarineCentralEnv:
    """The blue side as one Gymnasium env with a MultiDiscrete action (see this module's docstring)."""
    return MarineCentralEnv(scenario=scenario, opponent=opponent, seed=seed, decision_interval=decision_interval,
                            agent_config=agent_config, time_limit=time_limit, render_mode=render_mode,
                            phase_one=phase_one)
