"""How often our collision rule blocks a step (issue 25): ``python -m benchmarks.run collisions``
(opt-in: a measurement of the simulator's departure, not a speed).

Our rule (sim/rules.py ``move_units``): a step that would make two boxes overlap is tried along x
alone, then y alone, and otherwise not taken; the engine's movement instead retries shorter steps,
slides and repaths over several frames (docs/engine-timing.md section 6). This counts, in recorded
games (every frame, sim.game.record_scripted_game), the steps our rule changed: a unit that walked
in a tick (alive, not locked after a shot, no attack under way, ordered to move or attacking out of
range, facing its goal within its move angle, the goal farther than one step) and that did not
move at all (blocked) or moved less than a full step (slid along one axis). Printed per game and
per unit, for the default settings (``formation=placed``, ``timing=engine``) and for the line.
"""

from __future__ import annotations

import numpy as np

from starcraft_rl.sim import battle as B
from starcraft_rl.sim.game import new_record, record_scripted_game
from starcraft_rl.sim.scenarios import game_of
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.settings import GameSettings
from starcraft_rl.sim.units import COS_MOVE_ANGLE, SPEED

GAMES = 200
PAIRS = (("focus_fire", "builtin"), ("kiter", "builtin"), ("attack_closest", "attack_closest"))


def blocked_steps(battle: np.ndarray, table: np.ndarray) -> tuple[int, int, int]:
    """(steps walked, steps blocked, steps shortened) in one recording's battle rows."""
    before, after = battle[:-1], battle[1:]
    speed = table[0, SPEED]
    move = after[..., B.ORDER] == B.ORDER_MOVE
    chase = (after[..., B.ORDER] == B.ORDER_ATTACK) & (after[..., B.IN_RANGE] == 0.0)
    gx = np.where(move, after[..., B.ORDER_X], after[..., B.DEST_X])
    gy = np.where(move, after[..., B.ORDER_Y], after[..., B.DEST_Y])
    dx, dy = gx - before[..., B.X], gy - before[..., B.Y]
    dist = np.hypot(dx, dy)
    facing = (after[..., B.HX] * dx + after[..., B.HY] * dy) / np.maximum(dist, 1e-12)
    walking = ((move | chase) & (after[..., B.ALIVE] == 1.0) & (after[..., B.LOCK] == 0.0)
               & (after[..., B.WINDUP] == 0.0) & (dist > speed) & (facing > table[0, COS_MOVE_ANGLE]))
    step = np.hypot(after[..., B.X] - before[..., B.X], after[..., B.Y] - before[..., B.Y])
    blocked = walking & (step == 0.0)
    short = walking & (step > 0.0) & (step < speed - 1e-9)
    return int(walking.sum()), int(blocked.sum()), int(short.sum())


def measure(scenario: str = "6v6", formation: str = "placed", games: int = GAMES, pairs=PAIRS) -> list[dict]:
    rows = []
    game = game_of(GameSettings(scenario, formation=formation))
    n = int(game.sc[0] + game.sc[1])
    for blue, red in pairs:
        walked = blocked = short = frames = 0
        for index in range(games):
            rec = new_record(game.time_limit + 1, n)
            result = record_scripted_game(0, index, game, script_index(blue), script_index(red), rec)
            f = int(result[B.R_FRAMES])
            w, b, s = blocked_steps(rec.battle[: f + 1], game.table)
            walked, blocked, short, frames = walked + w, blocked + b, short + s, frames + f
        rows.append({"scenario": scenario, "formation": formation, "blue": blue, "red": red, "games": games,
                     "frames_per_game": frames / games, "walked_per_game": walked / games,
                     "blocked_per_game": blocked / games, "short_per_game": short / games,
                     "blocked_per_unit": blocked / games / n, "short_per_unit": short / games / n,
                     "blocked_share": blocked / max(walked, 1), "short_share": short / max(walked, 1)})
    return rows


def main() -> None:
    print(f"steps our collision rule changed, {GAMES} games a row (seed 0), timing=engine, latency 2")
    print(f"{'scenario':8} {'start':7} {'blue':15} {'red':15} {'frames':>7} {'walked':>7} {'blocked':>8} "
          f"{'/unit':>6} {'short':>6} {'/unit':>6} {'blocked %':>9} {'short %':>8}")
    for formation in ("placed", "line"):
        for r in measure("6v6", formation):
            print(f"{r['scenario']:8} {r['formation']:7} {r['blue']:15} {r['red']:15} {r['frames_per_game']:7.0f} "
                  f"{r['walked_per_game']:7.0f} {r['blocked_per_game']:8.1f} {r['blocked_per_unit']:6.2f} "
                  f"{r['short_per_game']:6.1f} {r['short_per_unit']:6.2f} {100 * r['blocked_share']:9.2f} "
                  f"{100 * r['short_share']:8.2f}")


if __name__ == "__main__":
    main()
