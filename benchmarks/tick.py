"""What one tick (``rules.tick``) costs, step by step, on the states of real duel games.

``python -m benchmarks.run tick`` (opt-in: it prints cycle counts, not a speed target; GAMES games).

The tick is about two thirds of a game of issue 12's duel (3v3, ``random`` against
``attack_closest``, ``latency=2``; docs/speed.md). This module plays GAMES of
those games, every frame in full (the loop's shortcuts change no result; so about 154 ticks a
game, where the loop plays about 117 one by one and the rest in quiet jumps), and keeps the state
each tick starts from: the battle and event matrices, the geometry cache and the engine's dice. It
then plays the tick again on copies of those states, reading the processor's cycle counter
(``llvm.readcyclecounter``: on x86 the time-stamp counter, which counts at a constant rate, not the
core's clock; the benchmark runs on x86-64 only, since on other processors the counter may be a
privileged register) around it and around each of its steps:

- timers: clearing the events and counting the timers down (``clear_events``, ``cool_down``);
- bullets: ``land_bullets``;
- weapons: ``fire_weapons``;
- movement: ``type_constants`` and ``move_units``;
- geometry: ``refresh_pairs`` and ``drop_dead_from_geometry``.

It does so in two orders:

- as played: the states one after the other, in game order, as the loop meets them;
- repeated: each state REPEATS times in a row, counting all but the first, so the processor has
  learnt its branches. The difference between the two is what mispredicted branches cost.

Both orders, with and without the step counters, are played PASSES times, interleaved, and each
figure is the least of its passes: this machine's speed changes by tens of percent from one
second to the next, and the least disturbed pass is the closest to the code's own cost.

The step-by-step version is rules.tick's sequence with counters between the steps; every state's
result (battle, events, geometry, dice, what changed) is checked against rules.tick's, so the two
cannot drift apart silently. The counters add a few tens of cycles to each step, so the steps
add up to more than the whole tick.
"""

from __future__ import annotations

import platform

import numpy as np
from numba import njit, types
from numba.extending import intrinsic

from starcraft_rl.sim.battle import BLUE, N_EVENTS, N_FIELDS, N_RESULTS, RED
from starcraft_rl.sim.game import deliver, game_over, new_battle, play_tick, script_turn, start_game
from starcraft_rl.sim.geometry import drop_dead_from_geometry, refresh_pairs, type_constants
from starcraft_rl.sim.rules import (
    CH_ALIVE,
    CH_POS,
    TIMING_FRAME,
    clear_events,
    cool_down,
    fire_weapons,
    land_bullets,
    move_units,
    tick,
)
from starcraft_rl.sim.scenarios import SC_HEIGHT, SC_N_BLUE, SC_N_RED, SC_WIDTH, game_of
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.settings import LATENCY, GameSettings

GAMES = 200
MAX_STATES = 40000  # states kept (about 150 a game)
PASSES = 5  # interleaved passes over the states in each order and timing; the least disturbed counts
REPEATS = 20  # times each state is played in a row in the "repeated" order
STEPS = ("timers", "bullets", "weapons", "movement", "geometry")
X86_64 = platform.machine().lower() in ("x86_64", "amd64")
"""whether the cycle counter is the time-stamp counter, readable by any program"""


@intrinsic
def _cycles(typingctx):
    """The processor's cycle counter (llvm.readcyclecounter)."""

    def codegen(context, builder, signature, args):
        from llvmlite import ir

        fn = builder.module.declare_intrinsic("llvm.readcyclecounter", fnty=ir.FunctionType(ir.IntType(64), []))
        return builder.call(fn, [])

    return types.uint64(), codegen


def tick_states(n_states: int, n_units: int):
    """Room for ``n_states`` ticks of ``n_units`` units: (u, ev, reach, dist, rng, changed), the
    state a tick starts from and what it changed (its return value), as ``capture`` fills them
    (and _time's results: the state a tick leaves)."""
    return (np.zeros((n_states, n_units, N_FIELDS)), np.zeros((n_states, n_units, N_EVENTS)),
            np.zeros((n_states, n_units, n_units)), np.zeros((n_states, n_units, n_units)),
            np.zeros(n_states, dtype=np.uint64), np.zeros(n_states, dtype=np.int64))


@njit(cache=True)
def capture(seed: int, first: int, games: int, game, blue: int, red: int, states):
    """Play games ``first``, ``first + 1``, ... (at most ``games``) of run ``seed`` in Game ``game``
    (sim/settings.py) every frame in full, by sim/game.py's frame (the scripts' turns, the
    deliveries, the tick, the end), keeping each tick in ``states`` (``tick_states``), whole games
    only: returns (ticks kept, games played), stopping before a game that would not fit. (A buffer
    of time_limit + 1 ticks holds any game.)"""
    su, sev, sreach, sdist, srng, schanged = states
    b = new_battle(game)
    result = np.zeros(N_RESULTS)
    team_b, team_r = np.int64(BLUE), np.int64(RED)  # not literals: see game._play_games
    m = 0
    for g in range(games):
        start_game(seed, first + g, game, b)
        kept = m  # the ticks of the games before this one
        frame = np.int64(0)
        while True:
            if m == su.shape[0]:
                return kept, g
            script_turn(game, b, blue, team_b, b.mem_b, b.rng_b, frame)
            script_turn(game, b, red, team_r, b.mem_r, b.rng_r, frame)
            deliver(game, b, frame)
            su[m], sev[m], sreach[m], sdist[m], srng[m] = b.u, b.ev, b.reach, b.dist, b.rng[0]
            schanged[m] = play_tick(game, b, frame)
            m += 1
            frame += 1
            if game_over(b.u, frame, game.time_limit, result):
                break
    return m, games


@njit(cache=True, _nrt=False)
def _tick_in_steps(u, ev, table, reach, dist, width, height, rng, cyc) -> int:
    """rules.tick, adding each step's cycles to ``cyc`` (STEPS order)."""
    t0 = _cycles()
    clear_events(ev)
    cool_down(u)
    t1 = _cycles()
    changed = land_bullets(u, ev, table)
    t2 = _cycles()
    changed |= fire_weapons(u, ev, table, reach, rng)
    t3 = _cycles()
    one, c = type_constants(u, table)
    moved, movers, n_moved = move_units(u, table, width, height, one, c, TIMING_FRAME)
    changed |= moved
    t4 = _cycles()
    if changed & CH_POS:
        refresh_pairs(u, table, reach, dist, movers if 2 * n_moved < u.shape[0] else -1, one, c)
    if changed & CH_ALIVE:
        drop_dead_from_geometry(u, ev, reach)
    t5 = _cycles()
    cyc[0] += t1 - t0
    cyc[1] += t2 - t1
    cyc[2] += t3 - t2
    cyc[3] += t4 - t3
    cyc[4] += t5 - t4
    return changed


@njit(cache=True)
def _time(states, m: int, table, width, height, repeats: int, stepwise: bool, cyc, walk_cyc, out) -> None:
    """Play the first ``m`` ticks of ``states`` on copies (each ``repeats`` times in a row, the
    first not counted if repeats > 1), adding cycles to ``cyc`` (steps, then the whole tick), the
    whole tick's by whether someone walked in it (1) or not (0) to ``walk_cyc``; the results of
    the last play go to ``out`` (``tick_states``)."""
    su, sev, sreach, sdist, srng, schanged = states
    ou, oev, oreach, odist, orng, ochanged = out
    u, ev, reach, dist = np.empty_like(su[0]), np.empty_like(sev[0]), np.empty_like(sreach[0]), np.empty_like(sdist[0])
    rng = np.empty(1, dtype=np.uint64)
    steps = np.zeros(5, dtype=np.uint64)  # one play's steps
    for k in range(m):
        for r in range(repeats):
            u[:], ev[:], reach[:], dist[:], rng[0] = su[k], sev[k], sreach[k], sdist[k], srng[k]
            steps[:] = 0
            t0 = _cycles()
            if stepwise:
                changed = _tick_in_steps(u, ev, table, reach, dist, width, height, rng, steps)
            else:
                changed = tick(u, ev, table, reach, dist, width, height, rng)
            t = _cycles() - t0
            if repeats > 1 and r == 0:
                continue  # the first play of a repeated state is not counted
            cyc[:5] += steps
            cyc[5] += t
            walk_cyc[int(schanged[k] & CH_POS != 0)] += t
        ou[k], oev[k], oreach[k], odist[k], orng[k], ochanged[k] = u, ev, reach, dist, rng[0], changed


def measure(games: int = GAMES, latency: int = LATENCY, passes: int = PASSES) -> dict:
    """Cycles per tick of ``games`` duel games (as many as MAX_STATES ticks hold): for each order ("as
    played", "repeated") and timing ("whole": rules.tick; "in steps"), the tick's, the walking
    and still ticks' apart, and (in steps) each step's: the least of ``passes`` passes, figure by
    figure. Raises if a play differs from rules.tick."""
    # the tick of timing=frame (run formats 1 and 2; timing=engine plays engine_orders in place of
    # fire_weapons, and the duel's figures in docs/speed.md were measured before it)
    game = game_of(GameSettings("3v3", latency=latency, timing="frame", formation="line"))
    sc, table = game.sc, game.table
    n_units = int(sc[SC_N_BLUE]) + int(sc[SC_N_RED])
    n_states = min(MAX_STATES, games * (game.time_limit + 1))
    states = tick_states(n_states, n_units)
    m, games = capture(0, 0, games, game, script_index("random"), script_index("attack_closest"), states)
    walked = states[5][:m] & CH_POS != 0
    configs = [(order, repeats, stepwise) for order, repeats in (("as played", 1), ("repeated", REPEATS))
               for stepwise in (False, True)]
    runs = {c: [] for c in configs}
    reference, out = None, tick_states(n_states, n_units)
    for _ in range(passes):  # the four interleaved, so that a slow spell of the machine hits them alike
        for order, repeats, stepwise in configs:
            cyc, walk_cyc = np.zeros(6, np.uint64), np.zeros(2, np.uint64)
            _time(states, m, table, sc[SC_WIDTH], sc[SC_HEIGHT], repeats, stepwise, cyc, walk_cyc, out)
            if reference is None:  # the first play: rules.tick, each state once
                reference, out = out, tick_states(n_states, n_units)
            elif not all(np.array_equal(a[:m], b[:m]) for a, b in zip(reference, out)):
                raise AssertionError("the step-by-step tick's results differ from rules.tick's")
            counted = max(repeats - 1, 1)  # plays of each state that count
            runs[order, repeats, stepwise].append(
                {"tick": cyc[5] / (counted * m), "walking": walk_cyc[1] / (counted * walked.sum()),
                 "still": walk_cyc[0] / (counted * (~walked).sum()),
                 **{s: cyc[i] / (counted * m) for i, s in enumerate(STEPS)}})
    rows = {}
    for (order, _, stepwise), rs in runs.items():  # the least disturbed pass, figure by figure
        rows[order, "in steps" if stepwise else "whole"] = {k: float(min(r[k] for r in rs)) for k in rs[0]}
    return {"states": m, "walking": int(walked.sum()), "games": games, "latency": latency, "rows": rows}


def main(games: int = GAMES) -> None:
    if not X86_64:
        print(f"benchmarks.tick reads the x86-64 time-stamp counter; this is {platform.machine()}: skipped")
        return
    r = measure(games)
    print(f"3v3 random (blue) vs attack_closest (red), latency {r['latency']}, seed 0, {r['games']} games: "
          f"{r['states']} ticks, {r['walking']} with someone walking")
    print("cycle-counter ticks per tick (x86: the time-stamp counter, a constant rate)")
    print(f"  {'order':10s} {'timing':9s} {'tick':>7s} {'walking':>8s} {'still':>7s}"
          + "".join(f" {s:>9s}" for s in STEPS))
    for (order, timing), v in r["rows"].items():
        steps = "".join(f" {v[s]:9.0f}" for s in STEPS) if timing == "in steps" else ""
        print(f"  {order:10s} {timing:9s} {v['tick']:7.0f} {v['walking']:8.0f} {v['still']:7.0f}{steps}")


if __name__ == "__main__":
    main()
