"""The battle as a PettingZoo ``ParallelEnv``: one agent per blue marine, a scripted red side.

Agents: ``marine_0`` ... ``marine_{n_blue-1}`` (blue unit rows 0..n_blue-1; in an army of other
types each is named by its unit's type and row, ``zealot_2``, so TorchRL's wrapper groups them by
type). An agent leaves ``env.agents`` in the step in which its unit dies (terminated) or the game ends.

Observation of an agent: ``{"observation": float32 (1 + M, D), "action_mask": int8 (1 + M,)}``
with M = ``agent_config.max_units`` and D = ``layout.input_size(grid_cells, M)`` (747 by default):

    row 0       the paper's input for "evade" (Sec. II-B; the attack-only entries are zero)
    row 1 + k   the input for "attack enemy k" (red unit k, row n_blue + k of the battle):
                the same vector plus the candidate's entries (layout.py documents every column)
    rows of dead enemies, and of enemy slots beyond the scenario's n_red, are zero and masked

The paper evaluates one network per candidate action on exactly these vectors, so a learner that
scores each row (one Q value per row) is the paper's agent. The mask is part of the observation,
as in PettingZoo's classic environments; evade is always allowed. A dead agent's last observation
has its evade row only.

Actions: ``Discrete(1 + M)``: 0 evade (Sec. III-B: walk away from the enemies, or hold still when
surrounded), 1 + k attack enemy k. A masked action is replaced by evade (``info["invalid_action"]``).

Decision timing. ``decision_interval=None`` (default) keeps the paper's action-completion steps
(Sec. III-C): an env step plays frames until at least one living agent's action has finished
(attack: a shot of its own has landed on the target, or the target died; evade: arrived; hold:
``evade_hold_frames``; any action: ``action_time_limit`` frames) or the game ends. Every agent is
in each step's dicts, but only the agents whose action finished must decide: ``info["busy"]`` is
False for them. A busy agent's unit carries on with its action and its entry in ``actions`` is
ignored (it may be omitted); a non-busy agent must have one. So each agent sees exactly the
paper's decision points, and a learner that skips its busy steps sees the paper's transitions.
The frames are played by the training loop's own function (agent/controller.py ``advance``), so
the frame order, the decision points and every reward are training's. Agents that must decide in the
same frame decide simultaneously, on that frame's observations (training decides them one after
another, each seeing the orders its allies have just given); with one learning unit the env plays
training's games exactly (tests/test_envs.py).
``decision_interval=N`` instead makes every step N frames: every living agent decides at every step
(the last order stands between steps: an attack goes on attacking, an evade point once reached is
kept; action completion and ``action_time_limit`` play no part).

Phase one (Sec. II-B3): with ``phase_one="rule"`` (default) an agent with no enemy within
``near_distance`` is driven by the paper's simple rule inside the env (attack the enemy with the
fewest hit points) and is busy; it decides from the first frame an enemy is near, as in training.
``reset`` plays the opening walk until the first agent must decide. ``phase_one="agent"``: the
agents decide from the first frame.

Rewards (Sec. III-D, training's rules, paid by the same code, times ``agent_config.reward_scale``): per frame
R = damage dealt - damage received + kill_reward x kills (eq. 5; a kill is credited to the unit
whose bullet killed), summed over the agent's action with the short-term memory decay kappa
(m <- kappa m + R each frame) and paid in the step in which the action finishes (decision_interval:
at the end of each step); a step in which no action of an agent ends pays it 0. A unit that dies is paid, in that step, the mean running
reward of its living allies' actions under way (``dead_reward="own"``: its own). At the game's end,
in the last step, win_reward if blue won, loss_reward otherwise (loss, draw, timeout) goes to the
agents that ``agent_config.end_reward`` names, as in training: ``"living"`` (AgentConfig's default,
the paper's rule and the published Sarsa and NFS runs') those that have decided in the game and are
alive at its end, ``"all"`` (algo=ppo's, conf/algo/ppo.yaml) every agent that has decided. An agent
that never decided (phase one all game) gets none. Under ``"all"`` an agent that died before the
last step is owed it too, on its last transition, which training pays but a PettingZoo env cannot
(the agent has left): here it reaches the agents in the last step; with ``"living"`` every reward
training pays is paid here as well. Frames in phase one pay nothing.

Infos: every agent's info has the same keys at reset and in every step (so that wrappers that stack
them, TorchRL's ``PettingZooWrapper`` among them, can): ``busy`` (above), ``invalid_action`` (a masked
action replaced by evade), ``frame`` (the game's frame), ``over`` (the game has ended) and ``outcome``
(once over: 1 blue won, -1 blue lost, 0 a draw or a timeout; 0 before).

Episode end: ``terminated`` when a side has no units left (and for each agent whose unit dies);
``truncated`` for the living agents when ``time_limit`` frames have been played with both sides alive.
``latency`` (default sim/settings.py LATENCY, 2, as ``scrl train``): frames before an agent's or the
opponent script's order takes effect (sim/latency.py); ``time_limit`` defaults to sim/settings.py
TIME_LIMIT; ``timing`` and ``formation`` (defaults ``engine`` and ``placed``, as ``scrl train``) as
sim/settings.py TIMINGS and FORMATIONS say.

Seeding: ``seed`` is the run seed; episode k of a run uses the random streams of (seed, k), as game
k of ``scrl train``/``duel`` does, so its start positions, engine dice and opponent dice are those
games'. ``reset(seed=s)`` starts run s at episode 0, ``reset()`` goes on to the next episode, and
``reset(options={"game": k})`` plays episode k. The env draws nothing else: exploration is yours.

``state()`` is the whole battle matrix, shape (n_blue + n_red, battle.N_FIELDS) float32, columns as
in sim/battle.py, for centralised critics.
"""

from __future__ import annotations

from typing import Any, ClassVar, NamedTuple

import gymnasium
import numba
import numpy as np
from pettingzoo import ParallelEnv

from starcraft_rl import interrupt
from starcraft_rl.agent.controller import (
    GAME_OVER,
    Decider,
    advance,
    issue_actions,
    make_setup,
    new_agents,
    new_scratch,
    start_agents,
)
from starcraft_rl.agent.params import agent_params
from starcraft_rl.compile_cache import compiling
from starcraft_rl.config import AgentConfig, count, game_limits, one_of, scenario_sides, script
from starcraft_rl.config import seed as check_seed
from starcraft_rl.envs.observe import observe
from starcraft_rl.learn.exploration import POLICY_GREEDY
from starcraft_rl.learn.qnet import Weights
from starcraft_rl.learn.transitions import new_store
from starcraft_rl.sim.battle import ALIVE, HP, N_FIELDS, N_RESULTS, R_OUTCOME, R_TIMEOUT, X, Y
from starcraft_rl.sim.game import new_battle, start_game
from starcraft_rl.sim.scenarios import Scenario, make_scenario, scenario_array
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.settings import (
    FORMATION,
    LATENCY,
    MAX_TIME_LIMIT,
    TIME_LIMIT,
    TIMING,
    TIMINGS,
    Game,
)
from starcraft_rl.sim.units import unit_table

PHASE_ONE = ("rule", "agent")


def _bound(dispatcher, *args):
    """The compiled version of ``dispatcher`` for the types of ``args``, as a plain callable that
    skips numba's type dispatch (which, for named tuples, costs tens of microseconds a call); the
    dispatcher itself if numba's compile results are not where this expects them."""
    sig = tuple(numba.typeof(a) for a in args)
    dispatcher.compile(sig)
    try:
        return dispatcher.overloads[sig].entry_point
    except (AttributeError, KeyError):  # pragma: no cover - another numba version
        return dispatcher


class StepArrays(NamedTuple):
    """One step of MarineParallelEnv.step_arrays, unit by unit (n_blue,); a unit not in the step
    (dead before it) has 0 and False everywhere."""

    rewards: np.ndarray  # float64: paid in this step
    terminated: np.ndarray  # bool
    truncated: np.ndarray  # bool
    present: np.ndarray  # bool: still in the game after the step (env.agents)
    busy: np.ndarray  # float32: info["busy"]
    invalid: np.ndarray  # bool: info["invalid_action"]


class MarineParallelEnv(ParallelEnv):
    """N marines against a scripted side; see the module docstring for the whole contract."""

    metadata: ClassVar[dict] = {"name": "starcraft_marines_v0", "render_modes": ["ansi"], "is_parallelizable": True}

    def __init__(self, scenario: str | Scenario = "3v3", opponent: str = "focus_fire", seed: int = 0,
                 decision_interval: int | None = None, agent_config: AgentConfig | None = None,
                 time_limit: int = TIME_LIMIT, render_mode: str | None = None, phase_one: str = "rule",
                 latency: int = LATENCY, timing: str = TIMING, formation: str = FORMATION):
        # the checks of config.py (UsageError, a ValueError, with one line)
        own = isinstance(scenario, Scenario)  # a Scenario of one's own: its name and formation
        if not own:
            scenario_sides("scenario", scenario)
        game_limits(time_limit, latency, timing, scenario.formation if own else formation,
                    scenario.name if own else scenario)  # with the armies' rules (settings.check_rules)
        self.scenario = scenario if own else make_scenario(scenario, formation=formation)
        n_b, n_r = self.scenario.n_blue, self.scenario.n_red
        script("opponent", opponent)
        if decision_interval is not None:
            count("decision_interval", decision_interval, 1, MAX_TIME_LIMIT, "frames, or None")
        check_seed("seed", seed)
        if render_mode is not None:
            one_of("render_mode", render_mode, self.metadata["render_modes"])
        one_of("phase_one", phase_one, PHASE_ONE)
        # max_units fixes the input layout; by default 6 (the paper's networks) or the larger side
        self.agent_config = agent_config or AgentConfig(max_units=max(6, n_b, n_r))
        self.agent_config.check("agent_config.")
        m = self.agent_config.max_units
        if n_r > m:
            raise ValueError(f"scenario '{self.scenario.name}' has {n_r} enemies but agent_config.max_units={m}: "
                             "the action space has one attack action per enemy slot; raise max_units")
        self.opponent = opponent
        self.decision_interval = None if decision_interval is None else int(decision_interval)
        self.time_limit = int(time_limit)
        self.latency = int(latency)
        self.timing = timing
        self.render_mode = render_mode
        self.phase_one = phase_one

        self._ap = agent_params(self.agent_config)
        # the game's settings (sim/settings.py); a Scenario of one's own (another arena) is taken as it is
        game = Game(scenario_array(self.scenario), unit_table(self.scenario.table_types), self.time_limit,
                    self.latency, TIMINGS.index(timing))
        self._setup = make_setup(game, self._ap, script_index(opponent), rule=phase_one == "rule")
        self._n_b, self._n_r = n_b, n_r
        self._n_actions = 1 + m
        self._d = self._ap.input_size
        n = n_b + n_r
        # the controller's bundles: the battle, the agents' state, and a Decider that leaves the
        # decisions to the caller (its networks are never used; no transition is ever stored)
        self._b = new_battle(game)
        self._ag = new_agents(n_b)
        d = self._d
        self._decider = Decider(False, POLICY_GREEDY, 1.0, False, 0,
                                Weights(np.zeros((2, d, 1)), np.zeros((2, 1)), np.zeros((2, 1)), np.zeros(2)),
                                new_scratch(d, 1, n, np.zeros((2, d, 1))))
        self._store = new_store(1, 1)
        self._result = np.zeros(N_RESULTS)
        self._actions = np.full(n_b, -1, dtype=np.int64)
        # the compiled steps, bound to this env's argument types once: numba's per-call dispatch on
        # the bundles (named tuples) would cost more than the frames of a step
        with compiling("the environment's steps"):
            self._start_game = _bound(start_game, 0, 0, game, self._b)
            self._start_agents = _bound(start_agents, self._ag)
            self._issue = _bound(issue_actions, self._setup, self._b, self._ag, self._actions, 0)
            self._advance_bound = _bound(advance, self._setup, self._b, self._ag, self._store, self._decider, None, 0, 0,
                                         self._result)
            self._observe_bound = _bound(observe, self._b.u, game.table, self._ap, game.sc,
                                         self._setup.diag, self._ag.prev_target, np.zeros(n_b, dtype=np.bool_),
                                         np.zeros((n_b, self._n_actions, self._d), dtype=np.float32),
                                         np.zeros((n_b, self._n_actions), dtype=np.int8), self._decider.scratch)

        self.possible_agents = [f"{t}_{i}" for i, t in enumerate(self.scenario.type_names[:n_b])]
        self.agents: list[str] = []
        self._index = {a: i for i, a in enumerate(self.possible_agents)}
        # every entry is a sum of fractions of at most one side's units (layout.py)
        high = float(max(1, n_b, n_r))
        self._obs_space = gymnasium.spaces.Dict({
            "observation": gymnasium.spaces.Box(0.0, high, (self._n_actions, self._d), np.float32),
            "action_mask": gymnasium.spaces.Box(0, 1, (self._n_actions,), np.int8),
        })
        self.observation_spaces = {a: self._obs_space for a in self.possible_agents}
        self.action_spaces = {a: gymnasium.spaces.Discrete(self._n_actions) for a in self.possible_agents}
        self.state_space = gymnasium.spaces.Box(-np.inf, np.inf, (n, N_FIELDS), np.float32)
        self._seed = int(seed)
        self._game = -1
        self._frame = 0
        self._over = False
        self._mask = np.zeros((n_b, self._n_actions), dtype=np.int8)
        self._present = np.zeros(n_b, dtype=np.bool_)

    # --- spaces --------------------------------------------------------------------------------
    def observation_space(self, agent: str) -> gymnasium.spaces.Space:
        return self.observation_spaces[agent]

    def action_space(self, agent: str) -> gymnasium.spaces.Space:
        return self.action_spaces[agent]

    # --- the episode ---------------------------------------------------------------------------
    @property
    def game(self) -> int:
        """Index k of the current episode: its random streams are those of (seed, k)."""
        return self._game

    @property
    def frame(self) -> int:
        return self._frame

    @property
    def result(self) -> np.ndarray:
        """The game's result numbers so far (sim/battle.py R_*: outcome, frames, units alive), a copy."""
        return self._result.copy()

    def reset(self, seed: int | None = None, options: dict[str, Any] | None = None):
        if seed is not None:
            check_seed("seed", seed)
            self._seed = int(seed)
            self._game = -1
        options = options or {}
        game = int(options["game"]) if "game" in options else self._game + 1
        obs, mask = self._fresh()
        present, _ = self.reset_arrays(game, obs, mask)
        self.agents = [a for a in self.possible_agents if present[self._index[a]]]
        return self._dicts(self.agents, obs, mask), {a: self._info(a, False) for a in self.agents}

    def step(self, actions: dict[str, Any]):
        if not self.agents:
            return {}, {}, {}, {}, {}
        present = list(self.agents)
        chosen = np.full(self._n_b, -1, dtype=np.int64)
        for a in present:
            i = self._index[a]
            if not self._ag.ready[i]:
                continue
            if a not in actions:
                raise ValueError(f"{a} must act in this step (info['busy'] is False) but has no action")
            chosen[i] = int(actions[a])
        obs, mask = self._fresh()
        s = self.step_arrays(chosen, obs, mask)
        rewards, terminations, truncations, infos = {}, {}, {}, {}
        for a in present:
            i = self._index[a]
            rewards[a] = float(s.rewards[i])
            terminations[a] = bool(s.terminated[i])
            truncations[a] = bool(s.truncated[i])
            infos[a] = self._info(a, bool(s.invalid[i]))
        self.agents = [a for a in present if s.present[self._index[a]]]
        return self._dicts(present, obs, mask), rewards, terminations, truncations, infos

    # --- the same as arrays (envs/batched.py plays several games so) ---------------------------------
    def reset_arrays(self, game: int, obs: np.ndarray, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Start episode ``game`` of this env's seed; write every living unit's observation and action
        mask into ``obs`` (n_blue, 1 + M, D; or 1 + n_red rows, envs/batched.py) and ``mask``
        (n_blue, 1 + M), zero on entry; returns (present, busy): bool (n_blue,), the units in the game, and each one's ``info["busy"]``."""
        self._game = int(game)
        self._start_game(self._seed, self._game, self._setup.game, self._b)
        self._frame = 0
        self._over = False
        self._start_agents(self._ag)
        # frame 0's decisions; if no agent must decide, the opening walk (the rule moves everyone)
        # until the first must
        self._frame, why = self._advance(interval=0)
        self._over = why == GAME_OVER  # only with a time limit shorter than the walk
        self._present = self._b.u[: self._n_b, ALIVE] == 1.0
        self._observe_into(self._present, obs, mask)
        return self._present.copy(), self._busy(self._present)

    def step_arrays(self, actions: np.ndarray, obs: np.ndarray, mask: np.ndarray) -> StepArrays:
        """``step`` with ``actions`` int (n_blue,), unit i's action (ignored for a unit that is busy or
        out of the game; one that is masked is evade), and the observations of the units in the step
        (those present going into it) written into ``obs`` and ``mask`` as by reset_arrays."""
        present = self._present.copy()
        self._actions[:] = -1
        invalid = np.zeros(self._n_b, dtype=np.bool_)
        for i in np.flatnonzero(present & self._ag.ready[: self._n_b]):
            k = int(actions[i])
            if not (0 <= k < self._n_actions and self._mask[i, k]):
                k = 0  # masked: evade, which is always allowed
                invalid[i] = True
            self._actions[i] = k
        if self._over:
            why = GAME_OVER
        else:
            self._issue(self._setup, self._b, self._ag, self._actions, self._frame)
            self._frame, why = self._advance(interval=self.decision_interval or 0)
        over = why == GAME_OVER
        timeout = over and self._result[R_TIMEOUT] > 0.5
        self._over = self._over or over
        self._observe_into(present, obs, mask)
        alive = self._b.u[: self._n_b, ALIVE] == 1.0
        reward = self._ag.reward
        rewards = np.where(present, reward[: self._n_b], 0.0)
        terminated = present & (~alive | (over and not timeout))
        truncated = present & alive & timeout
        busy = self._busy(present)
        self._present = present & ~(terminated | truncated)
        reward[:] = 0.0  # paid
        return StepArrays(rewards, terminated, truncated, self._present.copy(), busy, invalid)

    @property
    def over(self) -> bool:
        """The game has ended."""
        return self._over

    def _advance(self, interval: int):
        # Ctrl-C in a step: a KeyboardInterrupt once the compiled frames return (starcraft_rl/interrupt.py)
        with interrupt.deferred():
            frame, why = self._advance_bound(self._setup, self._b, self._ag, self._store, self._decider, None,
                                             self._frame, interval, self._result)
        return int(frame), int(why)

    def _fresh(self) -> tuple[np.ndarray, np.ndarray]:
        # fresh arrays every step: the dicts handed out are never overwritten later
        return (np.zeros((self._n_b, self._n_actions, self._d), dtype=np.float32),
                np.zeros((self._n_b, self._n_actions), dtype=np.int8))

    def _observe_into(self, which: np.ndarray, obs: np.ndarray, mask: np.ndarray) -> None:
        setup = self._setup
        with interrupt.deferred():
            self._observe_bound(self._b.u, setup.game.table, setup.ap, setup.game.sc, setup.diag, self._ag.prev_target,
                                np.ascontiguousarray(which, dtype=np.bool_), obs, mask, self._decider.scratch)
        self._mask = mask

    def _dicts(self, agents: list[str], obs: np.ndarray, mask: np.ndarray) -> dict[str, dict[str, np.ndarray]]:
        return {a: {"observation": obs[self._index[a]], "action_mask": mask[self._index[a]]} for a in agents}

    def _busy(self, which: np.ndarray) -> np.ndarray:
        """info["busy"] of the units ``which``: alive, in the game, and their action still under way."""
        alive = self._b.u[: self._n_b, ALIVE] == 1.0
        return (which & alive & ~self._ag.ready[: self._n_b] & (not self._over)).astype(np.float32)

    def _info(self, agent: str, invalid: bool) -> dict[str, Any]:
        i = self._index[agent]
        busy = not (self._ag.ready[i] or self._over)
        # the same keys in every step and at reset: wrappers that stack the infos into arrays
        # (TorchRL's PettingZooWrapper) take their layout from the first one; busy is _busy's rule
        return {"busy": bool(busy and self._b.u[i, ALIVE] == 1.0), "invalid_action": invalid, "frame": self._frame,
                "over": self._over, "outcome": int(self._result[R_OUTCOME]) if self._over else 0}

    # --- views -----------------------------------------------------------------------------------
    def state(self) -> np.ndarray:
        return self._b.u.astype(np.float32)

    def render(self) -> str | None:
        if self.render_mode is None:
            return None
        lines = [f"frame {self._frame}  game {self._game}"]
        for i in range(self._n_b + self._n_r):
            side = "blue" if i < self._n_b else "red "
            name = self.possible_agents[i] if i < self._n_b else f"enemy_{i - self._n_b}"
            u = self._b.u[i]
            lines.append(f"{side} {name:>10}  hp {u[HP]:4.0f}  at ({u[X]:6.1f}, {u[Y]:6.1f})"
                         + ("" if u[ALIVE] == 1.0 else "  dead"))
        return "\n".join(lines)

    def close(self) -> None:
        pass


def parallel_env(scenario: str | Scenario = "3v3", opponent: str = "focus_fire", seed: int = 0,
                 decision_interval: int | None = None, agent_config: AgentConfig | None = None,
                 time_limit: int = TIME_LIMIT, render_mode: str | None = None, phase_one: str = "rule",
                 latency: int = LATENCY) -> MarineParallelEnv:
    """The battle as a PettingZoo ParallelEnv (see this module's docstring)."""
    return MarineParallelEnv(scenario, opponent, seed, decision_interval, agent_config, time_limit, render_mode,
                             phase_one, latency)
