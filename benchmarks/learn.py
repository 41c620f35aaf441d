"""Agent and learner speed on one core, for 3v3 and 6v6, both learners and both precisions.

For each learner, scenario and ``algo.precision``, over a run's first 2,000 games against
focus_fire (``scrl train``'s defaults; the run's speed changes as it learns):

- games per second of ``train`` (exploring, learning, writing games.csv and checkpoints), by the
  clock and by this process's CPU time (the same on an idle machine; CPU time is the steadier one
  on a shared machine), the best of two runs;
- the cost of one decision: sensing and both networks for evade and every enemy, on mid-battle
  positions of scripted games (frames 30, 60, 90 of game 0);
- the cost of one update: one Sarsa step per transition (its target's forward pass, then the
  step's forward and backward pass), or one NFS pass per transition (Algorithm 1: the target, then
  one SGD step), both on the run's own transitions;
- the arithmetic floor and the fraction of it reached. The floor counts the multiply-adds of the
  hidden layers, the only work that grows with the inputs: a decision's two hidden layers over the
  sparse input (2 nnz H), a Sarsa update's three passes (3 nnz H: target, forward, backward), an NFS
  fit's 3 nnz H per transition and pass, with nnz each transition's own count of non-zero inputs
  (H = 50). It is priced at the best rate this core reaches on exactly that operation (the row
  kernel on 64 rows already in the L1 cache, measured here): float64 8 lanes, a multiply then an add
  (exact), float32 16 lanes, fused. The floor leaves out the simulator, sensing and tanh.

``python -m benchmarks.learn [GAMES]``.

Where a game's time goes
------------------------
Measured on the 2-core development machine while four other jobs ran, in CPU time (preemption does
not count), the code before and after issue 12 in one process, alternating chunks of 100 games of
the same 2,000 (whose games.csv rows come out identical):

=========================  =========  =========  =========  =========
us per game, first 2,000   3v3 Sarsa  3v3 NFS    6v6 Sarsa  6v6 NFS
=========================  =========  =========  =========  =========
before issue 12            662        1202       1921       3334
float64 (exact)            381        670        1088       1904
  speed-up                 1.74x      1.80x      1.77x      1.75x
float32                    295        475        890        1302
  speed-up                 2.23x      2.70x      2.14x      2.65x
=========================  =========  =========  =========  =========

Before, a 3v3 Sarsa game (45 decisions, 300 frames) went about 45 % to its decisions (6 us each:
sensing 1.0, finding the input's 747 entries' non-zeros 0.9, the two hidden layers 2.4, four
outputs' 200 tanh 2.0), over 20 % to the Sarsa update (4.4 us a transition: a target's forward
pass, then the step's forward and backward pass) and the rest, about 30 %, to the loop and the
simulator; a 3v3 NFS game spent 60 % in its fits (5 passes over the 2,200 transitions of 50 games).
What changed, all exact (the same IEEE operations in the same order, so the same bits):

- the hidden layer ``b + sum_k w[idx_k] x_k`` kept its 50 sums in memory and reloaded them for
  every input row; learn/vector.py keeps them in vector registers (2x on the layer, about this
  core's rate of one 8-lane multiply and one add a cycle), and steps the SGD update the same way;
- ``tanh`` was 50 calls into the C library per output (10 ns each); learn/tanh.py computes 8 at a
  time with glibc's own operations (2.6x, the same bits);
- the danger and support grids tested every cell against every unit with branches; unit by unit
  over precomputed cell centres the test vectorises (sensing 2.1x at 3v3, 2.8x at 6v6);
- the input's non-zeros were found by testing all 747 entries; one compare per 8 (2.3x);
- the agent's compiled functions no longer count references (sim/jit.py's ``kernel``).

A decision now costs 2.9 us (3v3) / 4.7 us (6v6) on the benchmark's positions, 3.2 to 3.7 / 5.5
to 8.5 us on positions from runs (all six enemies alive, seven candidates) with its rows partly out
of the core's caches. Now, 3v3 Sarsa (about 380 us a game): the loop and the simulator without the
decisions about 115 us (0.38 us a frame; a scripted 3v3 game with moving units, kiter against
focus_fire, costs 0.36 us a frame: what is left is the simulator's movement, not the loop),
decisions about 175, the update 75, games.csv and a checkpoint every 1,000 games about 15 (a
checkpoint takes 12 ms, 27 ms with a 6v6 NFS store); 6v6 Sarsa: loop and simulator 405,
decisions 470, update 190. In float64 the hidden layers run at the rate of this core without
fused multiply-adds and, in a run, of its L2 cache (a 6v6 decision reads 90 KB of weights);
``algo.precision=float32`` halves the bytes, fuses the multiply-adds and takes a rational tanh
(other numbers, though the first 2,000 games of every run above came out the same).

Measured on 2026-12-18 (the machine then an AMD EPYC at 2.0 GHz), for whoever looks for the next
exact gain; each with its command or the code it would change, same sitting, interleaved:

- the row kernel runs at 4.0 G multiply-adds a second on rows in L1 (``peak_mac_rate``), about two
  multiply-adds a cycle, and at 3.1-3.2 on rows drawn at random from
  the two 671 x 50 hidden layers (537 KB, beyond this core's 512 KB L2). Padding rows to 56
  columns does not raise the useful rate (``peak_mac_rate(hidden=56)``: 4.4-4.5 counting 56, so
  4.0 counting the 50 that matter);
- prefetching the row four inputs ahead (``llvm.prefetch``) raised the random-row rate to 3.7 but
  made no difference to training (``make bench-ab`` style, HEAD against the prefetching kernels,
  best of 3: 0.97x, 0.98x, 1.06x, 0.93x for 3v3 Sarsa, 3v3 NFS, 6v6 Sarsa, 6v6 NFS, within the
  noise): the rows a run
  reads are mostly in cache;
- computing every attacker's turn first, then the branchy rest of ``fire_weapons`` (to overlap
  the square roots and divisions), played the same frames and was slower (620-631 vs 576-583 ns a
  frame, a harness's copy of the state and full cache refresh included, on the positions of
  random against attack_closest);
- a 3v3 Sarsa game spends about 19 us a game outside the compiled calls (the Python of
  ``Trainer.play_one``), about 12 us dispatching ``play_agent_game`` (numba types its three
  named tuples in Python), and a checkpoint costs 8-11 ms (two per 2,000 games): together about
  40 us, 8 % of a game at 2,000 games a second;
- compiling the kernels with numba's ``error_model="numpy"`` (no zero test before each division;
  the same results wherever nothing divides by zero): 1.03x on the random duel and on 3v3 Sarsa,
  within the noise;
- each extra call of the opponent's script a frame cost about 17 us a game, 3 % of a 3v3 Sarsa game (two
  runs each, noisy), so skipping it in frames where nothing it reads changed (as the scripted loop
  does) would save less than that.

Measured on 2026-12-20 with cycle counters (``llvm.readcyclecounter`` around the steps of
``play_frame``, ``advance``, ``tick`` and ``score_candidates``, in a scratch copy of the code), a 3v3
online Sarsa run in float32, its first 2,000 games at latency 0 (303 frames, 45 decisions a game):

- per frame: the tick about 670 cycles (movement 250 for 3.3 movers, the geometry refresh 220,
  weapons 58, bullets 36, timers and events 48), the opponent's script (focus_fire) 195, the
  agent's per-frame steps (actions finished, the short-term memory reward, dead units) about 85;
- per decision about 5,300 cycles: sensing 1,700-1,800 (its reach grids 660, their normalisation
  360 before it was vectorised, the rest the unit grids, cell centres and clearing), finding the
  non-zeros 540, the two hidden layers 920-960, the evade network's output 240-265, the three
  attack candidates 720-760, and choosing, storing and starting the action the rest;
- of the game: the tick 36 %, the decisions 41-42 %, the opponent's script 11 %, the Sarsa update
  about 10 %; what ``play_one`` does in Python around the compiled calls is 1 % (a loop of whole
  games in one compiled call was as fast, within the noise).

Each output's sum (b2 + w2 . tanh, 50 additions in a fixed order) waited on its own additions,
output after output; ``qnet.outputs_together`` now advances four of them at once (the same sums).
After it, the same day and run: a decision about 4,300 cycles (from 5,300), the tick about 640
cycles a frame (movement 235, geometry 200), so the tick and the decisions are 38 % of the game
each and the script 11 %. Skipping the opponent's pure script in frames where nothing it reads
changed (as the scripted loop does) would apply to 5 % of a 3v3 agent game's frames and 1 % of a
6v6 one's (counted the same way): not worth its code.

So in float64 the learners' three passes over the sparse rows (3 nnz H a transition, 2 nnz H a
decision) run near this core's rate for separate multiplies and adds; the remaining exact gains
are a few percent each, and a factor of two needs the fused single-precision arithmetic of
``algo.precision=float32``.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import numpy as np

GAMES = 2000
PRECISIONS = ("float64", "float32")


def decision_cost(scenario: str, precision: str = "float64", repeats: int = 20000) -> float:
    """Microseconds to score every candidate of one decision (sensing + both networks), timed on
    mid-battle positions of scripted games (frames 30, 60, 90 of game 0), random networks."""
    from numba import njit

    from starcraft_rl.agent.controller import new_scratch, score_candidates
    from starcraft_rl.agent.params import agent_params
    from starcraft_rl.config import AgentConfig
    from starcraft_rl.learn.qnet import Weights, init_weights
    from starcraft_rl.sim.settings import GameSettings
    from starcraft_rl.viz.inspect import battle_at

    @njit(cache=False)
    def loop(u, table, ap, n_b, diag, w, repeats):
        s = new_scratch(w.w1.shape[1], w.w1.shape[2], u.shape[0], w.w1)
        total = 0.0
        for r in range(repeats):
            nc, nnz = score_candidates(u, r % n_b, table, ap, n_b, diag, -1, w, s)
            total += s.q[0] + nnz + nc
        return total

    ap = agent_params(AgentConfig())
    dtype = np.float32 if precision == "float32" else np.float64
    w = Weights(*(np.ascontiguousarray(a, dtype=dtype) for a in init_weights(ap.input_size, 50, 0, 1.0, 1.0)))
    times = []
    for frame in (30, 60, 90):
        u, scn, table, _ = battle_at(GameSettings(scenario, latency=0), 0, 0, frame, "focus_fire", "focus_fire")
        diag = float(np.hypot(scn.width, scn.height))
        loop(u, table, ap, scn.n_blue, diag, w, 10)
        t0 = time.thread_time()
        loop(u, table, ap, scn.n_blue, diag, w, repeats)
        times.append((time.thread_time() - t0) / repeats)
    return 1e6 * float(np.mean(times))


def peak_mac_rate(precision: str, hidden: int = 50, rows: int = 64) -> float:
    """Multiply-adds a second of the hidden-layer kernel (learn/vector.accumulate_rows) over 64
    rows that stay in the L1 cache: the best this core does on the operation the floor counts."""
    from numba import njit

    from starcraft_rl.learn.vector import accumulate_rows

    @njit(cache=False)
    def loop(w, idx, val, out, repeats):
        s = 0.0
        for r in range(repeats):
            accumulate_rows(out, out, w, 0, idx, val, 0, idx.shape[0])
            s += out[r % out.shape[0]]
        return s

    dtype = np.float32 if precision == "float32" else np.float64
    w = np.random.default_rng(0).normal(size=(1, rows, hidden)).astype(dtype) * 1e-3
    idx, val, out = np.arange(rows, dtype=np.int64), np.full(rows, 1e-3), np.zeros(hidden, dtype)
    loop(w, idx, val, out, 10)
    best = np.inf
    for _ in range(7):
        t0 = time.thread_time()
        loop(w, idx, val, out, 20000)
        best = min(best, time.thread_time() - t0)
    return 20000 * rows * hidden / best


def run_profile(scenario: str, algo: str, games: int, precision: str = "float64") -> dict:
    """Replays the run's first ``games`` games (deterministic: the same games ``train`` plays) with
    a Trainer, counting each game's transitions and their non-zero inputs and timing the updates
    (CPU time): decisions and non-zeros a game, multiply-adds a game, update cost."""
    from starcraft_rl.config import LearnerConfig, TrainConfig
    from starcraft_rl.learn.transitions import T_NNZ
    from starcraft_rl.run import train as train_module

    cfg = TrainConfig(scenario=scenario, algo=LearnerConfig(name=algo, precision=precision), games=games,
                      progress=False, checkpoint_every=games)
    hidden, passes = cfg.algo.hidden, cfg.algo.nfs_passes
    acc = {"decisions": 0, "nnz": 0, "update_s": 0.0, "update_items": 0}
    play, update = train_module.play_agent_game, (train_module.sarsa_update if algo == "sarsa" else train_module.nfs_fit)

    def counted_play(*args):
        out = play(*args)
        # play_agent_game(seed, game, setup, weights, store, ...) -> (store, decisions, reward)
        T, cnt, first = out[0].T, out[0].cnt, counted_play.first
        acc["nnz"] += int(T[first : cnt[0], T_NNZ].sum())
        acc["decisions"] += int(out[1])
        return out

    def timed_update(*args):
        n = (args[9] - args[8]) if algo == "sarsa" else args[8] * passes
        t0 = time.thread_time()
        out = update(*args)
        acc["update_s"] += time.thread_time() - t0
        acc["update_items"] += n
        return out

    with tempfile.TemporaryDirectory() as d:
        trainer = train_module.Trainer(cfg, Path(d))
        train_module.play_agent_game = counted_play
        setattr(train_module, "sarsa_update" if algo == "sarsa" else "nfs_fit", timed_update)
        try:
            for game in range(games):
                counted_play.first = int(trainer.store.cnt[0])
                trainer.play_one(game)
        finally:
            train_module.play_agent_game = play
            setattr(train_module, "sarsa_update" if algo == "sarsa" else "nfs_fit", update)
    nnz = acc["nnz"] / max(acc["decisions"], 1)
    update_macs = 3 * nnz * hidden * (1 if algo == "sarsa" else passes)  # per transition
    return {
        "decisions": acc["decisions"] / games,
        "nnz": nnz,
        "macs": acc["decisions"] / games * (2 * nnz * hidden + update_macs),
        "us_per_update": 1e6 * acc["update_s"] / max(acc["update_items"], 1),
    }


def training_rate(scenario: str, algo: str, games: int, precision: str = "float64", repeats: int = 2) -> tuple[float, float]:
    """Games per second of ``train`` over a run's first ``games`` games, the best of ``repeats``
    runs: (by the clock, by CPU time)."""
    from starcraft_rl.config import LearnerConfig, TrainConfig
    from starcraft_rl.run.train import train

    algo_cfg = LearnerConfig(name=algo, precision=precision)
    wall = cpu = 0.0
    with tempfile.TemporaryDirectory() as d:
        train(TrainConfig(scenario=scenario, algo=algo_cfg, games=50, progress=False, checkpoint_every=50), Path(d) / "warm")
        cfg = TrainConfig(scenario=scenario, algo=algo_cfg, games=games, progress=False, checkpoint_every=1000)
        for r in range(repeats):
            t0, c0 = time.perf_counter(), time.process_time()
            train(cfg, Path(d) / f"run{r}")
            wall = max(wall, games / (time.perf_counter() - t0))
            cpu = max(cpu, games / (time.process_time() - c0))
    return wall, cpu


def main(argv: list[str] | None = None) -> list[dict]:
    """``argv``: [GAMES] from the command line (``python -m benchmarks.learn 500``); none under benchmarks.run."""
    games = int(argv[0]) if argv else GAMES
    print("decision cost: sensing + both networks for evade and every enemy (mid-battle positions), CPU time")
    for scenario in ("3v3", "6v6"):
        costs = ", ".join(f"{p} {decision_cost(scenario, p):5.2f} us" for p in PRECISIONS)
        print(f"  {scenario}: {costs}")
    peaks = {p: peak_mac_rate(p) for p in PRECISIONS}
    print("floor rate (hidden-layer kernel on rows in L1): "
          + ", ".join(f"{p} {r / 1e9:.1f} G multiply-adds/s" for p, r in peaks.items()))
    print(f"\ntraining, first {games} games of a run vs focus_fire (a run's speed changes as it learns)")
    head = (f"  {'scenario':8s} {'algo':5s} {'precision':9s} {'games/s':>8s} {'(cpu)':>7s} {'50k run':>8s} "
            f"{'decisions':>9s} {'nnz':>5s} {'us/update':>10s} {'floor us/game':>13s} {'of floor':>8s}")
    print(head)
    rows = []
    for scenario in ("3v3", "6v6"):
        for algo in ("sarsa", "nfs"):
            for precision in PRECISIONS:
                wall, cpu = training_rate(scenario, algo, games, precision)
                prof = run_profile(scenario, algo, games, precision)
                floor_us = 1e6 * prof["macs"] / peaks[precision]
                row = {"scenario": scenario, "algo": algo, "precision": precision, "games_per_second": wall,
                       "cpu_games_per_second": cpu, "floor_us_per_game": floor_us,
                       "fraction_of_floor": floor_us * cpu / 1e6, **prof}
                rows.append(row)
                what = "transition" if algo == "sarsa" else "transition-pass"
                print(f"  {scenario:8s} {algo:5s} {precision:9s} {wall:8.0f} {cpu:7.0f} {50000 / wall / 60:6.1f} min "
                      f"{prof['decisions']:9.1f} {prof['nnz']:5.0f} {prof['us_per_update']:6.2f} us/{what[:5]} "
                      f"{floor_us:9.1f} {100 * row['fraction_of_floor']:7.1f} %", flush=True)
    print("  us/update: one Sarsa step per transition (sarsa) or one NFS pass per transition (nfs), CPU time;\n"
          "  floor: the game's hidden-layer multiply-adds at the floor rate; 'of floor': floor / CPU time a game")
    return rows


if __name__ == "__main__":
    main(sys.argv[1:])
