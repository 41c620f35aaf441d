"""Agent and learner speed on one core: the cost of one decision (sensing every candidate and
both networks' forward passes), of one Sarsa update, and training games per second for 3v3 and
6v6 with both learners (exploring, learning, logging: what ``scrl train`` does).

Issue 4's target on this machine: a 50,000-game 3v3 run in 2 minutes or less (417 games/s), a
6v6 run in 5 minutes or less (167 games/s). ``python -m benchmarks.learn [GAMES]``.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import numpy as np

GAMES = 2000


def decision_cost(scenario: str, games: int = 300) -> dict:
    """Greedy play with random networks: microseconds a decision, decisions a game."""
    from starcraft_rl.agent.params import AP_INPUT_SIZE, agent_params
    from starcraft_rl.config import AgentConfig
    from starcraft_rl.learn.exploration import POLICY_GREEDY
    from starcraft_rl.learn.qnet import init_weights
    from starcraft_rl.learn.transitions import new_store
    from starcraft_rl.play import play_agent_game
    from starcraft_rl.sim.battle import N_RESULTS
    from starcraft_rl.sim.play import play_scripted_games
    from starcraft_rl.sim.scenarios import make_scenario, scenario_array
    from starcraft_rl.sim.units import unit_table

    ap = agent_params(AgentConfig())
    sc, table = scenario_array(make_scenario(scenario)), unit_table()
    w = [np.ascontiguousarray(a) for a in init_weights(int(ap[AP_INPUT_SIZE]), 50, 0, 1.0, 1.0)]
    store = new_store()
    res, rec = np.zeros(N_RESULTS), np.zeros((0, 0, 0))
    play_agent_game(0, 0, sc, table, ap, 0, POLICY_GREEDY, 1.0, False, *w, *store, 2400, res, rec)
    t0 = time.perf_counter()
    decisions = frames = 0
    for g in range(games):
        out = play_agent_game(0, g, sc, table, ap, 0, POLICY_GREEDY, 1.0, False, *w, *store, 2400, res, rec)
        decisions += out[4]
        frames += res[1]
    total = time.perf_counter() - t0
    # the same games' frames without the agent, to subtract the simulator's share
    t1 = time.perf_counter()
    play_scripted_games(0, np.arange(games, dtype=np.int64), sc, table, 0, 0, 2400)
    sim_per_frame = (time.perf_counter() - t1) / max(1, games) / max(1.0, frames / games)
    agent_time = max(total - sim_per_frame * frames, 0.0)
    return {"decisions/game": decisions / games, "us/decision": 1e6 * agent_time / max(decisions, 1)}


def training_rate(scenario: str, algo: str, games: int) -> float:
    from starcraft_rl.config import LearnerConfig, TrainConfig
    from starcraft_rl.train import train

    with tempfile.TemporaryDirectory() as d:
        cfg = TrainConfig(scenario=scenario, algo=LearnerConfig(name=algo), games=50, progress=False, checkpoint_every=50)
        train(cfg, Path(d) / "warm")  # compile
        cfg = TrainConfig(scenario=scenario, algo=LearnerConfig(name=algo), games=games, progress=False, checkpoint_every=1000)
        t0 = time.perf_counter()
        train(cfg, Path(d) / "run")
        return games / (time.perf_counter() - t0)


def main(argv: list[str] | None = None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    games = int(argv[0]) if argv else GAMES
    print("decision cost (sensing all candidates + forward passes; simulator time subtracted)")
    for scen in ("3v3", "6v6"):
        c = decision_cost(scen)
        print(f"  {scen}: {c['us/decision']:6.1f} us/decision, {c['decisions/game']:5.1f} decisions/game")
    print(f"training games per second (first {games} games of a run vs focus_fire; a run's speed changes as it learns)")
    print(f"  {'scenario':8s} {'algo':6s} {'games/s':>9s} {'50k-game run':>13s}")
    for scen in ("3v3", "6v6"):
        for algo in ("sarsa", "nfs"):
            rate = training_rate(scen, algo, games)
            print(f"  {scen:8s} {algo:6s} {rate:9.0f} {50000 / rate / 60:10.1f} min")


if __name__ == "__main__":
    main()
