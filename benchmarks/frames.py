"""Where a scripted game's frames go (issue 25): ``python -m benchmarks.run frames`` (opt-in: counts,
not a speed).

A scripted game's cost is its full ticks and its players' turns; the frames in which only timers count
down are played in one step (sim/game.py, the quiet frames' shortcut), and a pure script is not
called while nothing it reads changed. So frames a second depend on the games as much as on the code:
a game whose units walk more has more full ticks and more turns a frame. This plays focus_fire mirrors
as ``sim.game._play_games`` does, step by step from Python, and counts per game: frames, full ticks,
ticks in which a unit moved, quiet stretches and the frames they covered, and script turns, for both
timings and the three formations. Each game's result is checked to be the compiled loop's, so the
counts are of the games the benchmarks time.
"""

from __future__ import annotations

import numpy as np

from starcraft_rl.sim import game as G
from starcraft_rl.sim.battle import N_RESULTS
from starcraft_rl.sim.rules import (
    CH_ALIVE,
    CH_ALL,
    CH_POS,
    TIMING_ENGINE,
    engine_quiet_ticks,
    engine_skip_quiet_ticks,
    quiet_ticks,
    skip_quiet_ticks,
)
from starcraft_rl.sim.scenarios import game_of
from starcraft_rl.sim.scripts import repeats_orders, script_index
from starcraft_rl.sim.settings import FORMATIONS, TIMINGS, GameSettings

GAMES = 200
SCRIPT = "focus_fire"
COUNTS = ("frames", "ticks", "moved", "stretches", "skipped", "turns")


def count_games(settings: GameSettings, script: str = SCRIPT, games: int = GAMES) -> dict[str, float]:
    """Per-game means of COUNTS over games 0..games-1 of ``script`` against itself (seed 0)."""
    game = game_of(settings)
    s = script_index(script)
    b = G.new_battle(game)
    u, table = b.u, game.table
    engine = game.timing == TIMING_ENGINE
    totals = dict.fromkeys(COUNTS, 0)
    out = np.zeros((games, N_RESULTS))
    sides = ((np.int64(G.BLUE), G.BLUE_INPUTS, b.mem_b, b.rng_b), (np.int64(G.RED), G.RED_INPUTS, b.mem_r, b.rng_r))
    for g in range(games):
        G.start_game(0, g, game, b)
        frame, changed, jumped = 0, CH_ALL, False
        while True:
            for team, inputs, mem, rng in sides:
                if not (changed & inputs == 0 or repeats_orders(s, u, team, b.reach, b.dist, b.cmd)):
                    G.script_turn(game, b, s, team, mem, rng, np.int64(frame))
                    totals["turns"] += 1
            delivered = G.deliver(game, b, np.int64(frame))
            if not jumped and changed & CH_POS == 0 and delivered == 0:
                until = game.time_limit
                if game.latency > 0:
                    until = min(until, G.next_delivery(b.cmd))
                if engine:
                    k = engine_quiet_ticks(u, table, b.reach, until - frame, frame)
                else:
                    k = quiet_ticks(u, table, b.reach, until - frame)
                if k > 0:
                    skip = engine_skip_quiet_ticks if engine else skip_quiet_ticks
                    changed = skip(u, b.ev, table, b.reach, k, b.rng)
                    frame += k
                    jumped = True
                    totals["stretches"] += 1
                    totals["skipped"] += k
                    if frame >= game.time_limit and G.game_over(u, frame, game.time_limit, out[g]):
                        break
                    continue
            jumped = False
            changed = G.play_tick(game, b, np.int64(frame))
            frame += 1
            totals["ticks"] += 1
            totals["moved"] += bool(changed & CH_POS)
            if (changed & CH_ALIVE or frame >= game.time_limit) and G.game_over(u, frame, game.time_limit, out[g]):
                break
        totals["frames"] += frame
    compiled = G.play_scripted_games(0, np.arange(games, dtype=np.int64), game, s, s, True)
    if not np.array_equal(out, compiled):
        raise AssertionError(f"{settings.described()}: the step-by-step loop left the compiled loop's games")
    return {k: v / games for k, v in totals.items()}


def main() -> None:
    print(f"{SCRIPT} against itself, mirrored starts, {GAMES} games each (seed 0); per game:")
    print(f"  {'scenario':8s} {'timing':6s} {'formation':9s} " + " ".join(f"{c:>9s}" for c in COUNTS)
          + "  ticks+turns a frame")
    for scenario in ("3v3", "6v6"):
        for timing in TIMINGS[::-1]:
            for formation in FORMATIONS:
                c = count_games(GameSettings(scenario, mirror=True, timing=timing, formation=formation))
                work = (c["ticks"] + c["turns"]) / c["frames"]
                print(f"  {scenario:8s} {timing:6s} {formation:9s} " + " ".join(f"{c[k]:9.1f}" for k in COUNTS)
                      + f"  {work:.2f}", flush=True)


if __name__ == "__main__":
    main()
