"""Simulator speed on one core: complete scripted games per second, frames per second, and the
cost of a frame per unit.

``python -m benchmarks.run sim`` (part of ``make bench``), or ``python -m benchmarks.sim [SECONDS]``
(SECONDS of measured time a row, default 3).

- The main table: focus_fire against focus_fire at 3v3, 6v6, 12v12, 24v24 and 48v48, with the
  loop's exact shortcuts (sim/game.py: pure scripts are not rerun while nothing they read changed,
  quiet frames are played at once).
- The second table, for 3v3 and 6v6: focus_fire with every frame played in full, ``builtin`` on
  both sides (a script the shortcuts do not apply to), and ``random`` against ``attack_closest``
  (issue 12's duel) with and without the shortcuts, so the shortcuts' share is plain.
- The third, issue 26's: the mixed 6v6s ``MIXED_6V6`` and ``FLINGY_6V6`` beside marines' 6v6, builtin
  against builtin and focus_fire against builtin.

Every row plays ``play_scripted_games`` at its defaults (seed 0, time limit 2400 frames, no command
latency; ``scrl duel`` plays ``latency=2``) in batches of about 0.1 s of new game indices until
SECONDS have passed, and reports the rates of the median batch (the machine's speed varies from
second to second). The compile happens before any clock starts.

Targets on one core: issue 2's, 3v3 at 30,000 games a second or more and 6v6 at 10,000 or more;
issue 12's, the duel at 35,000. Where the duel's time goes, and what was tried for it, is in
docs/speed.md.
"""
from __future__ import annotations

import sys
import time

import numpy as np

SCENARIOS = ("3v3", "6v6", "12v12", "24v24", "48v48")
SECONDS = 3.0  # measured time per scenario
MIXED_6V6 = "4marine+2zealot_vs_3zergling+3hydralisk"
"""a mixed 6v6 (issue 26): the README's games a second of mixed armies"""
FLINGY_6V6 = "3marine+1firebat+2vulture_vs_2zergling+2hydralisk+2dragoon"
"""a mixed 6v6 with vultures (flingy movement) and dragoons (flying shots): every rule of issue 26"""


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
    print("\nmixed armies (issue 26), 6 a side, beside marines: builtin on both sides, and focus_fire"
          " against builtin (regeneration and the zergling's order rule leave no quiet frames to skip):")
    mixed = []
    for scenario in ("6v6", MIXED_6V6, FLINGY_6V6):
        mixed.append(measure(scenario, seconds, "builtin"))
        mixed.append(measure(scenario, seconds, "focus_fire", red="builtin"))
    head = f"{'scenario':>58} {'blue vs red':>24} {'games/s':>10} {'frames/s':>11} {'frames/game':>11}"
    print(head + "\n" + "-" * len(head))
    for r in mixed:
        print(f"{r['scenario']:>58} {r['script'] + ' vs ' + r['red']:>24} {r['games_per_second']:>10,.0f} "
              f"{r['frames_per_second']:>11,.0f} {r['mean_frames']:>11.1f}")
    return rows + extra + mixed


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else None)
