"""Greedy play of a trained run against any scripted opponent: ``evaluate(cfg)``.

The run's final networks (its weights.npz, or its last checkpoint if that is further on) play blue
with the greedy policy (no exploration, no learning) over games 0..games-1 of the evaluation seed
(distinct from training seeds), split across workers. The games are the run's own (its scenario,
time limit and command latency, as its folder records them: run/folder.py ``own_game_settings``)
unless the command changes them; ``evaluate`` says first what it plays, and which settings are the
run's.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from starcraft_rl import interrupt
from starcraft_rl.agent.controller import make_setup, play_agent_game
from starcraft_rl.agent.params import agent_params
from starcraft_rl.compile_cache import compiling
from starcraft_rl.config import AgentConfig, EvaluateConfig, UsageError
from starcraft_rl.learn.exploration import POLICY_GREEDY, POLICY_UNIFORM
from starcraft_rl.learn.qnet import Weights
from starcraft_rl.learn.transitions import new_store
from starcraft_rl.paths import existing_folder
from starcraft_rl.run import checkpoint
from starcraft_rl.run.checkpoint import networks_file
from starcraft_rl.run.duel import progress_bar, summarize
from starcraft_rl.run.folder import own_game_settings, read_summary, recorded_identity
from starcraft_rl.run.workers import map_ordered
from starcraft_rl.sim.battle import N_RESULTS
from starcraft_rl.sim.scenarios import game_of
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.settings import GameSettings

POLICIES = {"greedy": POLICY_GREEDY, "uniform": POLICY_UNIFORM}


def _play_chunk(task) -> np.ndarray:
    seed, games, setup, policy, weights = task
    out = np.zeros((len(games), N_RESULTS))
    store = new_store(16, 16)  # nothing is stored: no learning
    with interrupt.deferred():  # Ctrl-C: between two compiled games (starcraft_rl/interrupt.py)
        for k, g in enumerate(games):
            play_agent_game(seed, int(g), setup, weights, store, policy, 1.0, False, out[k], None)
            interrupt.check()
    return out


def play_policy(weights, agent: AgentConfig, settings: GameSettings, opponent: str, games: int, seed: int,
                policy: str = "greedy", workers: int = 1, on_result=None) -> np.ndarray:
    """Results (games, N_RESULTS) of the networks ``weights`` playing blue with ``policy`` in the
    games of ``settings`` against the script ``opponent``; ``on_result(chunk_results)`` after each
    chunk (progress)."""
    setup = make_setup(game_of(settings), agent_params(agent), script_index(opponent))
    n_chunks = max(1, min(games, 8 * workers))
    chunks = np.array_split(np.arange(games), n_chunks)
    tasks = [(seed, c, setup, POLICIES[policy], Weights(*weights)) for c in chunks if len(c)]
    return np.concatenate(map_ordered(_play_chunk, tasks, workers, on_result=on_result))


def check_paths(cfg: EvaluateConfig) -> None:
    """``run=`` is a run folder holding networks (before anything is played)."""
    existing_folder("run", cfg.run, "the run folder of a `scrl train`")
    networks_file(cfg.run, "run")


def what_is_evaluated(cfg: EvaluateConfig, nets: checkpoint.Networks, own: GameSettings,
                      settings: GameSettings) -> str:
    """One line: the run, how far it trained, and the games it plays (which settings are its own)."""
    summary = read_summary(Path(cfg.run))
    identity, _ = recorded_identity(Path(cfg.run))
    target = (identity or nets.config).get("games")
    if summary is not None:
        trained = f"finished at {nets.games:,} games"
    else:
        trained = f"{nets.games:,} of {target:,} games trained, still unfinished" if target else f"{nets.games:,} games"
    changed = [key for key, mine, theirs in (("scenario", settings.scenario, own.scenario),
                                             ("time_limit", settings.time_limit, own.time_limit),
                                             ("latency", settings.latency, own.latency)) if mine != theirs]
    whose = "the run's own settings" if not changed else f"the run's own settings but {', '.join(changed)}"
    return (f"evaluating {cfg.run} ({trained}, networks from {nets.path.name}): {cfg.games:,} greedy games against "
            f"{cfg.opponent}, {settings.described()} ({whose}), seed {cfg.seed}")


def evaluate(cfg: EvaluateConfig, log=None) -> dict:
    """Win rate (95% Wilson interval) of a run's greedy policy; fields as ``duel.summarize``, and
    the game settings played. ``log(line)`` receives what is evaluated before any game (default:
    stderr)."""
    cfg.check()
    check_paths(cfg)
    run = Path(cfg.run)
    nets = checkpoint.final_networks(run)
    agent = AgentConfig(**nets.config["agent"])
    own = own_game_settings(run, nets.config)
    settings = cfg.game_settings(own)
    n_blue, n_red = settings.sides
    if max(n_blue, n_red) > agent.max_units:
        raise UsageError(f"scenario '{settings.scenario}' needs more unit slots than the run's networks have "
                         f"({agent.max_units} a side)")
    if agent_params(agent).input_size != nets.weights[0].shape[1]:
        raise checkpoint.CheckpointError(f"networks in '{run}' do not fit the run's own agent settings")
    (log or (lambda line: print(line, file=sys.stderr)))(what_is_evaluated(cfg, nets, own, settings))
    weights = nets.weights
    with compiling("the agent's game"):
        play_policy(weights, agent, settings, cfg.opponent, 1, cfg.seed, "greedy", 1)
    t0 = time.perf_counter()
    with progress_bar("evaluate", cfg.progress) as bar:
        task = bar.add_task("evaluate", total=cfg.games, rate="")
        results = play_policy(weights, agent, settings, cfg.opponent, cfg.games, cfg.seed, "greedy", cfg.workers,
                              on_result=lambda chunk: bar.update(task, advance=len(chunk)))
    summary = summarize(results, time.perf_counter() - t0)
    summary.update({"run": str(run), "scenario": settings.scenario, "opponent": cfg.opponent, "policy": "greedy",
                    "time_limit": settings.time_limit, "latency": settings.latency})
    return summary
