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


def decision_cost(scenario: str, repeats: int = 20000) -> dict:
    """Microseconds to score every candidate of one decision (sensing + both networks), timed on
    mid-battle positions of scripted games (frames 30..90 of game 0), random networks."""
    from numba import njit

    from starcraft_rl.agent.controller import new_scratch, score_candidates
    from starcraft_rl.agent.params import agent_params
    from starcraft_rl.config import AgentConfig
    from starcraft_rl.learn.qnet import Weights, init_weights
    from starcraft_rl.viz.inspect import battle_at

    @njit(cache=False)
    def loop(u, table, ap, n_b, diag, w, repeats):
        s = new_scratch(w.w1.shape[1], w.w1.shape[2], u.shape[0])
        total = 0.0
        for r in range(repeats):
            _, nnz = score_candidates(u, r % n_b, table, ap, n_b, diag, -1, w, s)
            total += s.q[0] + nnz
        return total

    ap = agent_params(AgentConfig())
    w = Weights(*(np.ascontiguousarray(a) for a in init_weights(ap.input_size, 50, 0, 1.0, 1.0)))
    times = []
    for frame in (30, 60, 90):
        u, scn, table, _ = battle_at(scenario, 0, 0, frame, "focus_fire", "focus_fire")
        diag = float(np.hypot(scn.width, scn.height))
        loop(u, table, ap, scn.n_blue, diag, w, 10)
        t0 = time.perf_counter()
        loop(u, table, ap, scn.n_blue, diag, w, repeats)
        times.append((time.perf_counter() - t0) / repeats)
    return {"us/decision": 1e6 * float(np.mean(times))}


def training_rate(scenario: str, algo: str, games: int) -> float:
    from starcraft_rl.config import LearnerConfig, TrainConfig
    from starcraft_rl.run.train import train

    with tempfile.TemporaryDirectory() as d:
        cfg = TrainConfig(scenario=scenario, algo=LearnerConfig(name=algo), games=50, progress=False, checkpoint_every=50)
        train(cfg, Path(d) / "warm")  # compile
        cfg = TrainConfig(scenario=scenario, algo=LearnerConfig(name=algo), games=games, progress=False, checkpoint_every=1000)
        t0 = time.perf_counter()
        train(cfg, Path(d) / "run")
        return games / (time.perf_counter() - t0)


def main(argv: list[str] | None = None) -> None:
    """``argv``: [GAMES] from the command line (``python -m benchmarks.learn 500``); none under benchmarks.run."""
    games = int(argv[0]) if argv else GAMES
    print("decision cost (sensing + both networks for evade and every enemy, mid-battle positions)")
    for scen in ("3v3", "6v6"):
        c = decision_cost(scen)
        print(f"  {scen}: {c['us/decision']:6.1f} us per decision, all candidates scored")
    print(f"training games per second (first {games} games of a run vs focus_fire; a run's speed changes as it learns)")
    print(f"  {'scenario':8s} {'algo':6s} {'games/s':>9s} {'50k-game run':>13s}")
    for scen in ("3v3", "6v6"):
        for algo in ("sarsa", "nfs"):
            rate = training_rate(scen, algo, games)
            print(f"  {scen:8s} {algo:6s} {rate:9.0f} {50000 / rate / 60:10.1f} min")


if __name__ == "__main__":
    main(sys.argv[1:])
