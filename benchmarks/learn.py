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

    from starcraft_rl.viz.inspect import battle_at
    from starcraft_rl.agent.params import AP_INPUT_SIZE, agent_params
    from starcraft_rl.config import AgentConfig
    from starcraft_rl.learn.qnet import init_weights
    from starcraft_rl.play import score_candidates

    @njit(cache=False)
    def loop(u, table, ap, n_b, diag, w1, b1, w2, b2, repeats):
        n = u.shape[0]
        d, h = w1.shape[1], w1.shape[2]
        x, nz_idx, nz_val = np.zeros(d), np.zeros(d, dtype=np.int64), np.zeros(d)
        q, cand = np.zeros(n + 1), np.zeros(n + 1, dtype=np.int64)
        h0, pre, hb = np.zeros(h), np.zeros(h), np.zeros(h)
        cidx, cval = np.zeros(8, dtype=np.int64), np.zeros(8)
        ob, db = np.zeros(n, dtype=np.int64), np.zeros(n)
        s = 0.0
        for r in range(repeats):
            nc, nnz = score_candidates(u, r % n_b, table, ap, n_b, diag, -1, w1, b1, w2, b2,
                                       x, nz_idx, nz_val, q, cand, h0, pre, hb, cidx, cval, ob, db)
            s += q[0] + nnz
        return s

    ap = agent_params(AgentConfig())
    w = [np.ascontiguousarray(a) for a in init_weights(int(ap[AP_INPUT_SIZE]), 50, 0, 1.0, 1.0)]
    times = []
    for frame in (30, 60, 90):
        u, scn, table, _ = battle_at(scenario, 0, 0, frame, "focus_fire", "focus_fire")
        diag = float(np.hypot(scn.width, scn.height))
        loop(u, table, ap, scn.n_blue, diag, *w, 10)
        t0 = time.perf_counter()
        loop(u, table, ap, scn.n_blue, diag, *w, repeats)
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
