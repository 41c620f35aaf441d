"""Could a shortcut over walking frames speed up the random duel? How many ticks it could jump.

``python -m benchmarks.run walking`` (opt-in: it measures a bound, not a speed; GAMES games).

The loop's exact shortcuts (sim/game.py) skip frames in which nobody moves. In issue 12's duel
(3v3, ``random`` against ``attack_closest``, ``latency=2``) someone moves in most ticks. A
shortcut over walking frames would play k ticks at once. It could do that only while it can
prove that nothing a tick decides changes within those k ticks. This module plays the duel's
games every frame in full (benchmarks/tick.py's ``capture``, the package's own functions). Before
each tick in which someone walks, it estimates
the k that the simplest such proofs allow. Each constraint gives its own k, and the window is the
smallest of them. A marine moves at most ``speed`` = 4 px a tick on each axis, so a pair closes in
by at most 4 px a tick per walker in it.

- Collision: for every pair with a walker, the gap between their boxes (max(|dx| - 17,
  |dy| - 20) px for two marines, ``geometry.pair_constants``) must stay above 0. So
  k <= (gap - 1) // (4 x walkers in the pair).
- Weapon range: for every opposing pair with a walker, the box distance must not cross the 128 px
  range. The distance is taken as Euclidean with 10 % slack for the engine's ``xy_length``, and
  3 px for the truncation to whole pixels. So k <= (|gap - 128| * 0.9 - 3) // (4 x walkers).
- attack_closest's choice: for each red unit, the gap between its closest and second-closest
  enemy (``dist``) must stay above 0. Each distance can change by up to 8 px a tick. So
  k <= ((d2 - d1) * 0.9 - 6) // 16.

This is an estimate, not a bound either way. It is generous where it counts as walkers only the
units walking now: a unit whose lock ends, or whose target leaves range, would walk too. It also
ignores bullets, cooldowns, deliveries and random's decisions, where a shortcut would stop as
well. It is strict where it ignores headings: two friends walking side by side count as closing
in. It prints, per game, how many walking ticks get 0, 1, 2, 3 and 4 or more ticks, for each
constraint and for all three together.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from benchmarks.tick import MAX_STATES, capture, tick_states
from starcraft_rl.sim.battle import (
    ALIVE,
    IN_RANGE,
    LOCK,
    ORDER,
    ORDER_ATTACK,
    ORDER_MOVE,
    RED,
    TEAM,
    TYPE,
    X,
    Y,
)
from starcraft_rl.sim.geometry import box_gap, pair_constants
from starcraft_rl.sim.rules import CH_POS
from starcraft_rl.sim.scenarios import SC_N_BLUE, SC_N_RED, game_of
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.settings import GameSettings
from starcraft_rl.sim.units import SPEED

GAMES = 5000
BUCKETS = 5  # bounds 0, 1, 2, 3 and 4 or more
CONSTRAINTS = ("all three", "collision", "weapon range", "attack_closest's choice")


@njit(cache=True)
def _bounds(u, dist, table):
    """(all, collision, weapon range, choice): the ticks a walking shortcut could prove free of
    each change (the module docstring)."""
    n = u.shape[0]
    walker = np.zeros(n, dtype=np.bool_)
    for i in range(n):
        order = u[i, ORDER]
        walker[i] = (
            u[i, ALIVE] == 1.0
            and u[i, LOCK] == 0.0
            and (order == ORDER_MOVE or (order == ORDER_ATTACK and u[i, IN_RANGE] == 0.0))
        )
    kc = kr = ka = 1 << 30
    fastest = 0.0
    for i in range(n):
        fastest = max(fastest, table[int(u[i, TYPE]), SPEED])
        if u[i, ALIVE] == 0.0:
            continue
        ti = int(u[i, TYPE])
        for j in range(i + 1, n):
            if u[j, ALIVE] == 0.0 or not (walker[i] or walker[j]):
                continue
            tj = int(u[j, TYPE])
            # how fast the pair can close in, per axis
            step = table[ti, SPEED] * int(walker[i]) + table[tj, SPEED] * int(walker[j])
            c = pair_constants(table, ti, tj)
            dx, dy = u[j, X] - u[i, X], u[j, Y] - u[i, Y]
            gap = max(dx - c[0], -dx - c[1], dy - c[2], -dy - c[3])  # boxes_overlap_at's margins
            kc = min(kc, int((gap - 1.0) // step))
            if u[i, TEAM] != u[j, TEAM]:
                gx, gy = box_gap(u[i, X], u[i, Y], u[j, X], u[j, Y], table, ti, tj)
                g = np.sqrt(gx * gx + gy * gy)
                for weapon_range in (c[4], c[5]):  # i's at j, j's at i
                    kr = min(kr, int((abs(g - weapon_range) * 0.9 - 3.0) // step))
    for i in range(n):
        if u[i, ALIVE] == 0.0 or u[i, TEAM] != RED:
            continue
        d1 = d2 = 1e18
        for j in range(n):
            if u[j, ALIVE] == 0.0 or u[j, TEAM] == RED:
                continue
            if dist[i, j] < d1:
                d1, d2 = dist[i, j], d1
            elif dist[i, j] < d2:
                d2 = dist[i, j]
        if d2 < 1e18:  # each distance changes by up to 2 x fastest a tick
            ka = min(ka, int(((d2 - d1) * 0.9 - 6.0) // (4.0 * fastest)))
    kc, kr, ka = max(kc, 0), max(kr, 0), max(ka, 0)
    return min(kc, kr, ka), kc, kr, ka


@njit(cache=True)
def _add_bounds(states, m: int, table, hist) -> None:
    """Add the bounds of each of the first ``m`` ticks of ``states`` (benchmarks/tick.py's
    ``tick_states``) in which someone walked, from the state it starts from, to ``hist``
    (BUCKETS, 4)."""
    su, _, _, sdist, _, schanged = states
    for k in range(m):
        if schanged[k] & CH_POS:
            ks = _bounds(su[k], sdist[k], table)
            for c in range(4):
                hist[min(ks[c], BUCKETS - 1), c] += 1


def main(games: int = GAMES) -> None:
    game = game_of(GameSettings("3v3", latency=2))
    sc, table = game.sc, game.table
    hist = np.zeros((BUCKETS, 4), dtype=np.int64)
    states = tick_states(MAX_STATES, int(sc[SC_N_BLUE]) + int(sc[SC_N_RED]))
    played = 0
    while played < games:  # every frame in full (the shortcuts change no result), a buffer at a time
        m, g = capture(0, played, games - played, game, script_index("random"), script_index("attack_closest"), states)
        _add_bounds(states, m, table, hist)
        played += g
    walking = hist[:, 0].sum() / games
    print(f"3v3 random (blue) vs attack_closest (red), latency 2, seed 0, {games} games: "
          f"{walking:.1f} walking ticks a game")
    print("walking ticks a game whose estimated window is 0, 1, 2, 3, >= 4 ticks:")
    for c, name in enumerate(CONSTRAINTS):
        print(f"  {name:24s}" + "".join(f"{hist[k, c] / games:8.2f}" for k in range(BUCKETS)))


if __name__ == "__main__":
    main()
