"""The ``evader``: the agent's own controller (agent/controller.py) with every phase-two decision
"evade" (learn/exploration.py ``POLICY_EVADE``), a calibration player.

Phase one is the agent's: while no enemy is within ``near_distance`` the simple rule drives the
unit (actions.rule_target, Sec. II-B3); from then on each unit, whenever its action finishes
(actions.action_finished), evades (actions.evade_point; a surrounded or cornered unit holds).
It never attacks by decision, so it shows what running away alone gets against a script.

The controller drives blue units, so the evader plays blue only (``scrl duel blue=evader``).
It needs no trained networks: its networks are zeros of hidden size 1, scored but never used to
choose (POLICY_EVADE always takes candidate 0, evade), and it draws no dice. The agent settings are
config.AgentConfig's defaults (Table I), with ``max_units`` raised to the larger side so that any
scenario fits its inputs.
"""

from __future__ import annotations

import numpy as np

from starcraft_rl.agent.controller import Setup, make_setup, play_agent_game
from starcraft_rl.agent.params import agent_params
from starcraft_rl.config import AgentConfig
from starcraft_rl.learn.exploration import POLICY_EVADE
from starcraft_rl.learn.qnet import Weights
from starcraft_rl.learn.transitions import new_store
from starcraft_rl.sim.battle import N_RESULTS
from starcraft_rl.sim.scenarios import SC_N_BLUE, SC_N_RED
from starcraft_rl.sim.settings import Game


def evader_setup(game: Game, opponent: int) -> Setup:
    """The controller's Setup for the evader against script ``opponent`` (a SCRIPTS index) in Game
    ``game`` (sim/settings.py), its orders as late as the learning agent's (sim/latency.py)."""
    agent = AgentConfig(max_units=max(int(game.sc[SC_N_BLUE]), int(game.sc[SC_N_RED]), AgentConfig.max_units))
    return make_setup(game, agent_params(agent), opponent)


def zero_weights(input_size: int) -> Weights:
    """Networks the evader carries but never follows (see the module docstring)."""
    return Weights(np.zeros((2, input_size, 1)), np.zeros((2, 1)), np.zeros((2, 1)), np.zeros(2))


def play_evader_games(seed: int, games: np.ndarray, setup: Setup) -> np.ndarray:
    """Results (len(games), N_RESULTS) of the evader (blue) playing game indices ``games`` of run
    ``seed``: the same game for the same (seed, index), however the games are split."""
    out = np.zeros((len(games), N_RESULTS))
    weights = zero_weights(setup.ap.input_size)
    store = new_store(16, 16)  # nothing is stored: no learning
    for k, g in enumerate(games):
        play_agent_game(seed, int(g), setup, weights, store, POLICY_EVADE, 1.0, False, out[k], None)
    return out
