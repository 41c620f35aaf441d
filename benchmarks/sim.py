"""Simulator speed on one core: complete scripted games per second, frames per second, and the
cost of a frame per unit, for focus_fire against focus_fire from 3v3 to 48v48.

Issue 2's target on one core: 3v3 at 30,000 games per second or more, 6v6 at 10,000 or more.
The main table uses the loop's exact shortcuts (sim/game.py: pure scripts are not rerun while
nothing they read changed, quiet frames are played at once); a second table gives, for 3v3 and
6v6, the speed with every frame played in full, with ``builtin`` (a script the shortcuts do not
apply to) on both sides, and ``random`` against ``attack_closest`` with and without the
shortcuts, so the shortcuts' share is plain. The compile happens before any clock starts.
``python -m benchmarks.sim [SECONDS]``.

Where the duel's time goes (``scrl duel scenario=3v3 blue=random red=attack_closest``, issue 12's
target 35,000 games a second, not met): measured on 2026-12-20 with cycle counters
(``llvm.readcyclecounter``) around the steps of sim/game.py's loop and of ``rules.tick``, in a
scratch copy of the code, 20,000 games at ``latency=2`` (151 frames a game, 117 of them played by
``tick``, the others in 13 quiet jumps): the tick 64 % of a game (about 700 cycles a tick with two
units moving: movement 220, the geometry refresh 150, weapons 115, timers and clearing the events
90, bullets 55), attack_closest with its command latency 20 % (104 calls a game, every frame
someone moved), random 10 % (28 calls; 13 at ``latency=0``, as each delivered command then woke it),
the steps between (deliveries, the quiet-tick test and jumps) 6 %. No one item is near the
factor 1.75 that was missing; what is left is a tick's many small steps. Inlining ``tick``, the
latency functions and ``random_next_decision`` into the loop (numba ``inline="always"``) played
the same games 1.04x faster (median of 20 paired rounds, each between 0.87x and 1.36x), and
inlining the scripts the duel calls as well 1.13x (0.82x to 1.55x), but made the scripted loop's
first compile 20 % longer (108 -> 129 s on this machine that day), so neither was kept.

On 2026-12-21, the same counters and a scratch copy again. Timed on 4,000 states taken from real
games, one call each: a tick about 640 cycles, 500 when each state was repeated 200 times so that
its branches were learnt, so mispredicted branches cost about a fifth of it. attack_closest cost
140 cycles a call (run_script calls it, and each call passes seven arrays, each as seven to nine
machine words), a team's view and commit of its commands 70, a delivery 36 even with nothing due.
Three changes were kept. They play the same games (every scripted pair at 3v3 and 6v6, latency 0
and 2, with and without shortcuts; the games.csv and final weights of 200-game runs of both
learners, scenarios and precisions):
- ``deliver_commands`` returns at once before the first frame a command is due, which the
  commands now keep (``Commands.due``); ``next_delivery`` reads it.
- The small scripts are inlined into ``run_script``.
- ``cool_down`` is written as selects.
In paired rounds of 20,000 duel games, each change in turn played them faster (median ratio at
latency 2 / latency 0): the delivery 1.05x / 1.04x, the inlined scripts 1.05x / 1.09x, the selects
1.02x / 1.04x. The first compile of ``scrl duel`` took no longer (162 s, 172 s before, both
compiling at once). Inlining the commands' view and commit as well gave 0.98x, so it was not kept.
``make bench-ab BASE=049dc4b`` measures all three against the code before them.

Later on 2026-12-21, counters in a scratch copy of the loop again (20,000 duel games, latency 2):
blue's random was called 27.6 times a game (12.6 at latency 0), because every delivered command,
red's too, woke it, though a delivery changes nothing a controller sees; and attack_closest was
called 104 times a game, every frame someone moved, but gave a new order in only 7.8 of them.
Two exact shortcuts followed (sim/game.py): a delivery wakes no script (random: 12.8 calls), and
``scripts.repeats_orders`` finds attack_closest's targets without writing an order and skips the
turn (its view, script and commit) when every unit already shows its target. In paired rounds of
20,000 games, each against the code before it (median speed ratio at latency 2 / latency 0): the
delivery 1.06x / 1.00x, the repeat check 1.06x / 1.09x; both against 776c787, 1.10x / 1.02x (14
rounds). Inlining the tick, the script dispatch and the commands' view and commit into the loop
as well gained 1.02-1.05x more, and made the loop's first compile 19 % longer (163 -> 194 s), so
it was not kept. After them, the same counters (loop compiled without reference counting) put
the tick at 67 % of a game, the repeat check at 13 % (about 170 cycles a check; a branch-free
closest_enemies made it 250, so it was not kept), and everything else at 4 % or less each.

The remaining idea was a shortcut over walking frames: play k ticks at once while no pair can
collide, come into or leave weapon range, or change attack_closest's choice of target. It would
not help here: ``python -m benchmarks.run walking`` estimates that window before every walking
tick (its docstring says how; the README quotes its figures), and marines walk in a crowd.

Late on 2026-12-21, the loop's counters again (a scratch copy, 20,000 duel games at latency 2,
counter overhead included): the tick 61 % of a game, the repeat check 10.5 %, random's turns
6.7 %, attack_closest's 4.3 %, everything else 3 % or less each; the same shares within a point
at latency 0. ``python -m benchmarks.run tick`` (benchmarks/tick.py) then timed the tick alone,
step by step, on the states of 200 games, in game order and with each state played 20 times in a
row (least of 5 interleaved passes): the whole tick 871 and 673 counter ticks (walking ticks 1,087
and 861, still ones 570 and 410); in steps, movement 315 and 225, weapons 182 and 117, geometry
189 and 165, bullets 58 and 46, timers 83 and 82. So mispredicted branches are about a fifth of
the tick, most of them in movement and weapons, and a tick with all of them predicted would make
a game 1.15-1.2x faster. Tried on the same states in scratch copies, each playing the same ticks,
and not kept, as none moved the tick by more than the noise of a few percent: the battle and
event matrices indexed as flat arrays with constant row lengths (no strides loaded); movement's
tests for a unit that does not walk as one branch; ``clear_events`` written out column by column
(it called memset for every row); fire_weapons with selects instead of branches for the attack
under way (turning computed for a locked unit too, and discarded). attack_closest's repeat check
over the enemy rows only (blue's rows counted, the team as a slice, no team test per row) took
the check from 10.7 % to 8.3 % of a game in three alternating runs each, about 2 % of the whole,
so it was not tried in the package either.

On 2026-12-22 the other design, many games side by side in vector registers with every rule
written without branches, was measured by ``python -m benchmarks.run lanes`` (benchmarks/lanes.py,
the same games bit for bit): on this machine its tick cost more than rules.tick's per game-tick
in two runs, 1.18-1.29x with 16 to 64 games side by side and 1.74x and 1.66x with 4, so it was
not taken.
"""
from __future__ import annotations

import sys
import time

import numpy as np

SCENARIOS = ("3v3", "6v6", "12v12", "24v24", "48v48")
SECONDS = 3.0  # measured time per scenario


def measure(scenario: str, seconds: float = SECONDS, script: str = "focus_fire", shortcuts: bool = True,
            red: str | None = None) -> dict:
    """Play batches of about 0.1 s of games (new game indices each) until ``seconds`` have passed;
    the rates of the median batch (this machine's speed varies from second to second), and the
    totals. ``script`` plays blue, and red too unless ``red`` is given."""
    from starcraft_rl.sim.battle import R_FRAMES
    from starcraft_rl.sim.game import play_scripted_games
    from starcraft_rl.sim.scenarios import game_of
    from starcraft_rl.sim.scripts import script_index
    from starcraft_rl.sim.settings import GameSettings

    settings = GameSettings(scenario, latency=0)  # the figures are of games without command latency
    game = game_of(settings)
    k = script_index(script)
    r = k if red is None else script_index(red)
    play_scripted_games(0, np.arange(1, dtype=np.int64), game, k, r, shortcuts)  # compile / warm up
    games = frames = 0
    batch = 8
    elapsed = 0.0
    batches = []  # (seconds, games, frames)
    while elapsed < seconds or len(batches) < 5:
        start = time.perf_counter()
        out = play_scripted_games(0, np.arange(games, games + batch, dtype=np.int64), game, k, r, shortcuts)
        took = time.perf_counter() - start
        elapsed += took
        games += batch
        frames += int(out[:, R_FRAMES].sum())
        batches.append((took, batch, int(out[:, R_FRAMES].sum())))
        if took < 0.1:
            batch *= 2
    took, n, f = sorted(batches, key=lambda b: b[1] / b[0])[len(batches) // 2]
    return {
        "scenario": scenario,
        "script": script,
        "red": script if red is None else red,
        "shortcuts": shortcuts,
        "units": settings.n_units,
        "games": games,
        "seconds": elapsed,
        "games_per_second": n / took,
        "frames_per_second": f / took,
        "mean_frames": frames / games,
        "us_per_frame": 1e6 * took / f,
        "ns_per_frame_per_unit": 1e9 * took / (f * settings.n_units),
    }


def table(rows: list[dict], label: bool = False) -> str:
    head = f"{'scenario':>8} {'games/s':>10} {'frames/s':>11} {'frames/game':>11} {'us/frame':>9} {'ns/frame/unit':>13}"
    if label:
        head = f"{'':>30} " + head
    lines = [head, "-" * len(head)]
    for r in rows:
        name = f"{r['script']} vs {r['red']}" + ("" if r["shortcuts"] else ", every frame")
        lines.append(
            (f"{name:>30} " if label else "")
            + f"{r['scenario']:>8} {r['games_per_second']:>10,.0f} {r['frames_per_second']:>11,.0f} "
            f"{r['mean_frames']:>11.1f} {r['us_per_frame']:>9.2f} {r['ns_per_frame_per_unit']:>13.1f}"
        )
    return "\n".join(lines)


def main(seconds: float | None = None) -> list[dict]:
    seconds = SECONDS if seconds is None else seconds
    print(
        f"focus_fire vs focus_fire, one core, about {seconds:g} s a scenario (after the compile)", flush=True
    )
    rows = []
    for scenario in SCENARIOS:
        rows.append(measure(scenario, seconds))
    print(table(rows))
    first, last = rows[0], rows[-1]
    growth = last["us_per_frame"] / first["us_per_frame"]
    print(
        f"a frame costs {growth:.1f}x more with {last['units']} units than with {first['units']} "
        f"({last['units'] / first['units']:.0f}x the units): the geometry cache and the scripts compare every pair"
    )
    print("\nwhat the shortcuts buy: every frame played in full, builtin (they do not apply to it), and"
          " random (skipped between its decisions) against attack_closest:")
    extra = []
    for scenario in SCENARIOS[:2]:
        extra.append(measure(scenario, seconds, "focus_fire", shortcuts=False))
        extra.append(measure(scenario, seconds, "builtin"))
        extra.append(measure(scenario, seconds, "random", red="attack_closest"))
        extra.append(measure(scenario, seconds, "random", shortcuts=False, red="attack_closest"))
    print(table(extra, label=True))
    return rows + extra


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else None)
