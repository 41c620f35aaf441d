"""Simulator speed on one core: complete scripted games per second, frames per second, and the
cost of a frame per unit, for focus_fire against focus_fire from 3v3 to 48v48.

Issue 2's target on one core: 3v3 at 30,000 games per second or more, 6v6 at 10,000 or more.
The compile happens before any clock starts. ``python -m benchmarks.sim [SECONDS]``.
"""

from __future__ import annotations

import sys
import time

import numpy as np

SCENARIOS = ("3v3", "6v6", "12v12", "24v24", "48v48")
SECONDS = 3.0  # measured time per scenario


def measure(scenario: str, seconds: float = SECONDS, script: str = "focus_fire") -> dict:
    """Play batches of games (doubling) until ``seconds`` have passed; the rates."""
    from starcraft_rl.sim.battle import R_FRAMES
    from starcraft_rl.sim.play import play_scripted_games
    from starcraft_rl.sim.scenarios import make_scenario, scenario_array
    from starcraft_rl.sim.scripts import script_index
    from starcraft_rl.sim.units import unit_table

    s = make_scenario(scenario)
    sc, table, k = scenario_array(s), unit_table(), script_index(script)
    play_scripted_games(0, np.arange(1, dtype=np.int64), sc, table, k, k, 2400)  # compile / warm up
    games = frames = 0
    batch = 16
    elapsed = 0.0
    while elapsed < seconds:
        start = time.perf_counter()
        out = play_scripted_games(0, np.arange(games, games + batch, dtype=np.int64), sc, table, k, k, 2400)
        elapsed += time.perf_counter() - start
        games += batch
        frames += int(out[:, R_FRAMES].sum())
        batch *= 2
    return {
        "scenario": scenario,
        "units": s.n_units,
        "games": games,
        "seconds": elapsed,
        "games_per_second": games / elapsed,
        "frames_per_second": frames / elapsed,
        "mean_frames": frames / games,
        "us_per_frame": 1e6 * elapsed / frames,
        "ns_per_frame_per_unit": 1e9 * elapsed / (frames * s.n_units),
    }


def table(rows: list[dict]) -> str:
    head = f"{'scenario':>8} {'games/s':>10} {'frames/s':>11} {'frames/game':>11} {'us/frame':>9} {'ns/frame/unit':>13}"
    lines = [head, "-" * len(head)]
    for r in rows:
        lines.append(
            f"{r['scenario']:>8} {r['games_per_second']:>10,.0f} {r['frames_per_second']:>11,.0f} "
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
    return rows


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else None)
