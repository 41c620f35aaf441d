"""Greedy play of a trained run against any scripted opponent: ``evaluate(cfg)``.

The run's final networks (its weights.npz, or its last checkpoint if that is further on) play blue with the greedy policy (no exploration, no learning) over games
0..games-1 of the evaluation seed (distinct from training seeds), split across workers.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from starcraft_rl.agent.controller import make_setup, play_agent_game
from starcraft_rl.agent.params import agent_params
from starcraft_rl.config import AgentConfig, EvaluateConfig, UsageError
from starcraft_rl.learn.exploration import POLICY_GREEDY, POLICY_UNIFORM
from starcraft_rl.learn.qnet import Weights
from starcraft_rl.learn.transitions import new_store
from starcraft_rl.run import checkpoint
from starcraft_rl.run.workers import map_ordered
from starcraft_rl.sim.battle import N_RESULTS
from starcraft_rl.sim.scenarios import make_scenario, scenario_array
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.units import unit_table

POLICIES = {"greedy": POLICY_GREEDY, "uniform": POLICY_UNIFORM}


def _play_chunk(task) -> np.ndarray:
    seed, games, setup, policy, weights = task
    out = np.zeros((len(games), N_RESULTS))
    store = new_store(16, 16)  # nothing is stored: no learning
    for k, g in enumerate(games):
        play_agent_game(seed, int(g), setup, weights, store, policy, 1.0, False, out[k], None)
    return out


def play_policy(weights, agent: AgentConfig, scenario: str, opponent: str, games: int, seed: int,
                policy: str = "greedy", workers: int = 1, time_limit: int = 2400, latency: int = 0) -> np.ndarray:
    """Results (games, N_RESULTS) of the networks ``weights`` playing blue with ``policy``."""
    setup = make_setup(scenario_array(make_scenario(scenario)), unit_table(), agent_params(agent),
                       script_index(opponent), time_limit, latency=latency)
    n_chunks = max(1, min(games, 8 * workers))
    chunks = np.array_split(np.arange(games), n_chunks)
    tasks = [(seed, c, setup, POLICIES[policy], Weights(*weights)) for c in chunks if len(c)]
    return np.concatenate(map_ordered(_play_chunk, tasks, workers))


def evaluate(cfg: EvaluateConfig) -> dict:
    """Win rate (95% Wilson interval) of a run's greedy policy; fields as ``duel.summarize``."""
    from starcraft_rl.run.duel import summarize

    cfg.check()
    run = Path(cfg.run)
    nets = checkpoint.final_networks(run)
    agent = AgentConfig(**nets.config["agent"])
    scenario = cfg.scenario or nets.config["scenario"]
    n_blue, n_red = make_scenario(scenario).n_blue, make_scenario(scenario).n_red
    if max(n_blue, n_red) > agent.max_units:
        raise UsageError(f"scenario '{scenario}' needs more unit slots than the run's networks have ({agent.max_units} a side)")
    if agent_params(agent).input_size != nets.weights[0].shape[1]:
        raise checkpoint.CheckpointError(f"networks in '{run}' do not fit the run's own agent settings")
    weights = nets.weights
    play_policy(weights, agent, scenario, cfg.opponent, 1, cfg.seed, "greedy", 1, cfg.time_limit, cfg.latency)  # compile
    t0 = time.perf_counter()
    results = play_policy(weights, agent, scenario, cfg.opponent, cfg.games, cfg.seed, "greedy", cfg.workers,
                          cfg.time_limit, cfg.latency)
    summary = summarize(results, time.perf_counter() - t0)
    summary.update({"run": str(run), "scenario": scenario, "opponent": cfg.opponent, "policy": "greedy"})
    return summary
