"""The agent's actions (Sec. III-B, III-C): attack an enemy, or evade; when they finish.

A unit decides when its previous action has finished, not on a clock (Sec. III-C):
- attack j: approach j and fire; finished once a shot of this unit has landed on j, or j is dead;
- evade: walk to the evade point; finished on arrival;
- a surrounded unit (or one cornered against the arena's edge) holds still for
  ``evade_hold_frames`` and then decides again;
- every action is cancelled after ``action_time_limit`` frames (Sec. III-B).
While no enemy is within ``near_distance`` the simple rule decides (Sec. II-B3): attack the enemy
that dies soonest, i.e. with the fewest hit points, ties by distance.
"""

from __future__ import annotations

import math

from starcraft_rl.sim.battle import ALIVE, HIT_ON, HP, ORDER, ORDER_STOP, ORDER_X, ORDER_Y, TEAM, TYPE, X, Y
from starcraft_rl.sim.jit import kernel
from starcraft_rl.sim.scripts import attack, move
from starcraft_rl.sim.units import BOX_DOWN, BOX_LEFT, BOX_RIGHT, BOX_UP, SIGHT_RANGE, WEAPON_RANGE

ACT_NONE = -1
ACT_ATTACK = 0
ACT_EVADE = 1
ACT_HOLD = 2  # evade while surrounded: stay
ACT_RULE = 3  # phase one: the simple rule decides, frame by frame, nothing is learned


@kernel
def enemy_near(u, i: int, dist, ap) -> bool:
    """Phase two begins once a living enemy's centre is within near_distance (centre xy_length)."""
    for j in range(u.shape[0]):
        if u[j, ALIVE] == 1.0 and u[j, TEAM] != u[i, TEAM] and dist[i, j] <= ap.near_distance:
            return True
    return False


@kernel
def rule_target(u, i: int, dist) -> int:
    """Phase one (Sec. II-B3): the enemy with the fewest hit points, ties by distance, then row."""
    best, best_hp, best_d = -1, 1e18, 1e18
    for j in range(u.shape[0]):
        if u[j, ALIVE] == 0.0 or u[j, TEAM] == u[i, TEAM]:
            continue
        if u[j, HP] < best_hp or (u[j, HP] == best_hp and dist[i, j] < best_d):
            best, best_hp, best_d = j, u[j, HP], dist[i, j]
    return best


@kernel
def evade_point(u, i: int, table, ap, width: float, height: float):
    """Sec. III-B: the vectors from the enemies to the unit, each scaled to weapon range, averaged;
    the unit moves that far along the average, away from the enemies. Enemies within sight range
    count (all living enemies if none is). Returns (x, y, surrounded): a unit whose average is
    shorter than ``surrounded_threshold`` x range (enemies on all sides), or whose point lies
    within 8 px after clamping to the arena (cornered), is surrounded and stays."""
    ti = int(u[i, TYPE])
    rng_px = table[ti, WEAPON_RANGE]
    sight = table[ti, SIGHT_RANGE]
    for attempt in range(2):
        vx, vy, n = 0.0, 0.0, 0
        for j in range(u.shape[0]):
            if u[j, ALIVE] == 0.0 or u[j, TEAM] == u[i, TEAM]:
                continue
            dx, dy = u[i, X] - u[j, X], u[i, Y] - u[j, Y]
            d = math.sqrt(dx * dx + dy * dy)
            if attempt == 0 and d > sight:
                continue
            if d < 1e-9:
                continue
            vx += dx / d * rng_px
            vy += dy / d * rng_px
            n += 1
        if n > 0:
            break
    if n == 0:
        return u[i, X], u[i, Y], True
    vx /= n
    vy /= n
    if math.sqrt(vx * vx + vy * vy) < ap.surrounded_threshold * rng_px:
        return u[i, X], u[i, Y], True
    px = min(max(u[i, X] + vx, table[ti, BOX_LEFT]), width - 1.0 - table[ti, BOX_RIGHT])
    py = min(max(u[i, Y] + vy, table[ti, BOX_UP]), height - 1.0 - table[ti, BOX_DOWN])
    if (px - u[i, X]) ** 2 + (py - u[i, Y]) ** 2 < 64.0:
        return u[i, X], u[i, Y], True
    return px, py, False


@kernel
def action_finished(u, ev, i: int, act: int, target: int, start: int, frame: int, ap) -> bool:
    """Whether unit i's current action is over at ``frame`` (events ``ev`` of the frame just played)."""
    if act == ACT_NONE or act == ACT_RULE:
        return True
    elapsed = frame - start
    if elapsed >= ap.action_time_limit:
        return True
    if act == ACT_ATTACK:
        return u[target, ALIVE] == 0.0 or int(ev[i, HIT_ON]) == target
    if act == ACT_EVADE:
        if u[i, ORDER] == ORDER_STOP:
            return True
        dx, dy = u[i, ORDER_X] - u[i, X], u[i, ORDER_Y] - u[i, Y]
        return dx * dx + dy * dy < 1.0
    return elapsed >= ap.evade_hold_frames  # ACT_HOLD


@kernel
def start_action(u, i: int, j: int, table, ap, width: float, height: float) -> int:
    """Give unit i the order of its chosen action (j >= 0: attack enemy row j; j < 0: evade) and
    return the action's ACT_* code: an evading unit that is surrounded or cornered holds still."""
    if j >= 0:
        attack(u, i, j)
        return ACT_ATTACK
    px, py, surrounded = evade_point(u, i, table, ap, width, height)
    if surrounded:
        u[i, ORDER] = ORDER_STOP
        return ACT_HOLD
    move(u, i, px, py)
    return ACT_EVADE
