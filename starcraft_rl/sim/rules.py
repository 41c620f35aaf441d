"""One frame of Brood War marine combat, as a fixed sequence of small named rules.

    tick = cool_down -> land_bullets -> fire_weapons -> move_units -> update_geometry

Each rule works on the battle matrix (see battle.py) in place and is compiled with numba; the
rules are inlined into the tick (numba IR inlining: same arithmetic, no call overhead, about
10% faster per frame). The
geometry cache (``reach``, ``dist``; see geometry.update_geometry) is valid for the positions at the
start of the tick, i.e. what the units see when they act. Where the simulator departs from the
game, the rule's docstring says so.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from starcraft_rl.sim.battle import (
    ALIVE,
    BULLET_TARGET,
    BULLET_TIMER,
    COOLDOWN,
    DEALT,
    DIED,
    HIT_BY,
    HIT_ON,
    HP,
    HX,
    HY,
    IN_RANGE,
    KILLS,
    LOCK,
    ORDER,
    ORDER_ATTACK,
    ORDER_MOVE,
    ORDER_STOP,
    ORDER_TARGET,
    ORDER_X,
    ORDER_Y,
    RECEIVED,
    SHOT_TARGET,
    SHOTS,
    TEAM,
    TYPE,
    WINDUP,
    X,
    Y,
)
from starcraft_rl.sim.geometry import boxes_overlap, turn_toward, update_geometry
from starcraft_rl.sim.rng import next_u64
from starcraft_rl.sim.units import (
    ARMOR,
    BOX_DOWN,
    BOX_LEFT,
    BOX_RIGHT,
    BOX_UP,
    BULLET_DELAY,
    COS_ATTACK_ANGLE,
    COS_MOVE_ANGLE,
    COS_TURN,
    DAMAGE,
    FIRST_ATTACK_DELAY,
    MOVE_LOCK,
    REPEAT_ATTACK_DELAY,
    SIN_TURN,
    SPEED,
)
from starcraft_rl.sim.units import COOLDOWN as NOMINAL_COOLDOWN


@njit(cache=True, inline="always")
def clear_events(ev) -> None:
    for i in range(ev.shape[0]):
        for k in range(ev.shape[1]):
            ev[i, k] = 0.0
        ev[i, HIT_BY] = -1.0
        ev[i, HIT_ON] = -1.0


@njit(cache=True, inline="always")
def cool_down(u) -> None:
    """Weapon cooldown and the movement lock after a shot count down one frame."""
    for i in range(u.shape[0]):
        if u[i, COOLDOWN] > 0.0:
            u[i, COOLDOWN] -= 1.0
        if u[i, LOCK] > 0.0:
            u[i, LOCK] -= 1.0


@njit(cache=True, inline="always")
def hit_damage(table, attacker: int, defender: int) -> float:
    """max(damage - armor, 0) x size factor (1: normal damage), at least 0.5 (OpenBW weapon_deal_damage)."""
    return max(table[attacker, DAMAGE] - table[defender, ARMOR], 0.5)


@njit(cache=True, inline="always")
def land_bullets(u, ev, table) -> None:
    """Bullets whose flight time is over hit their target, all in the same instant.

    A bullet lands even if its shooter died after firing (bullets are independent in the engine).
    Damage from every bullet of the frame is applied before anyone is removed, so the last two
    marines can kill each other: that game is a draw. The engine orders these events; we do not.
    A bullet at a target that died earlier is wasted. Hit points never fall below zero.
    """
    n = u.shape[0]
    for i in range(n):
        if u[i, BULLET_TARGET] < 0.0:
            continue
        u[i, BULLET_TIMER] -= 1.0
        if u[i, BULLET_TIMER] > 0.0:
            continue
        j = int(u[i, BULLET_TARGET])
        u[i, BULLET_TARGET] = -1.0
        if u[j, ALIVE] == 0.0 or u[j, HP] <= 0.0:
            continue
        dmg = min(hit_damage(table, int(u[i, TYPE]), int(u[j, TYPE])), u[j, HP])
        u[j, HP] -= dmg
        ev[i, DEALT] += dmg
        ev[j, RECEIVED] += dmg
        ev[j, HIT_BY] = i
        ev[i, HIT_ON] = j
        if u[j, HP] <= 0.0:
            u[j, HP] = 0.0
            ev[i, KILLS] += 1.0
    for j in range(n):
        if u[j, ALIVE] == 1.0 and u[j, HP] <= 0.0:
            u[j, ALIVE] = 0.0
            ev[j, DIED] = 1.0
            u[j, WINDUP] = 0.0
            u[j, ORDER] = ORDER_STOP


@njit(cache=True, inline="always")
def _turn_unit(u, i: int, tx: float, ty: float, table, t: int) -> float:
    """Turn unit i toward point (tx, ty); return the cosine of the angle left."""
    dx, dy = tx - u[i, X], ty - u[i, Y]
    d = math.sqrt(dx * dx + dy * dy)
    if d < 1e-9:
        return 1.0
    hx, hy, c = turn_toward(u[i, HX], u[i, HY], dx / d, dy / d, table[t, COS_TURN], table[t, SIN_TURN])
    u[i, HX] = hx
    u[i, HY] = hy
    return c


@njit(cache=True, inline="always")
def fire_weapons(u, ev, table, reach, rng) -> None:
    """Attacking units in weapon range stand, turn to face their target and shoot.

    An attack starts when the weapon is ready and the unit faces its target within the weapon's
    attack angle; the shot fires ``first_attack_delay`` frames later (``repeat_attack_delay`` if the
    last shot, fired without moving since, was at the same target). Firing sets the cooldown to
    nominal + uniform{-1, 0, +1, +2} (OpenBW ``(lcg_rand(12) & 3) - 1``), starts the movement lock
    (no moving or turning), and launches a bullet that lands ``bullet_delay`` frames later. A target
    that leaves range or dies cancels the attack under way.
    """
    for i in range(u.shape[0]):
        u[i, IN_RANGE] = 0.0
        if u[i, ALIVE] == 0.0:
            continue
        if u[i, ORDER] != ORDER_ATTACK:
            u[i, WINDUP] = 0.0
            continue
        j = int(u[i, ORDER_TARGET])
        if j < 0 or u[j, ALIVE] == 0.0:
            u[i, WINDUP] = 0.0
            u[i, ORDER] = ORDER_STOP
            continue
        if reach[i, j] == 0.0:
            u[i, WINDUP] = 0.0
            continue
        u[i, IN_RANGE] = 1.0
        t = int(u[i, TYPE])
        if u[i, LOCK] == 0.0:
            facing = _turn_unit(u, i, u[j, X], u[j, Y], table, t)
        else:
            dx, dy = u[j, X] - u[i, X], u[j, Y] - u[i, Y]
            facing = (u[i, HX] * dx + u[i, HY] * dy) / (math.sqrt(dx * dx + dy * dy) + 1e-12)
        if u[i, WINDUP] > 0.0:
            u[i, WINDUP] -= 1.0
            if u[i, WINDUP] > 0.0:
                continue
        elif u[i, COOLDOWN] == 0.0 and facing >= table[t, COS_ATTACK_ANGLE]:
            u[i, WINDUP] = table[t, REPEAT_ATTACK_DELAY] if u[i, SHOT_TARGET] == j else table[t, FIRST_ATTACK_DELAY]
            continue
        else:
            continue
        # the shot fires now
        jitter = float(next_u64(rng) & np.uint64(3)) - 1.0
        u[i, COOLDOWN] = table[t, NOMINAL_COOLDOWN] + jitter
        u[i, LOCK] = table[t, MOVE_LOCK]
        u[i, BULLET_TARGET] = j
        u[i, BULLET_TIMER] = table[t, BULLET_DELAY]
        u[i, SHOT_TARGET] = j
        ev[i, SHOTS] += 1.0


@njit(cache=True, inline="always")
def _free_at(u, i: int, x: float, y: float, table, t: int) -> bool:
    for k in range(u.shape[0]):
        if k != i and u[k, ALIVE] == 1.0 and boxes_overlap(x, y, u[k, X], u[k, Y], table, t, int(u[k, TYPE])):
            return False
    return True


@njit(cache=True, inline="always")
def move_units(u, table, width: float, height: float) -> None:
    """Units that are not standing to shoot turn toward their goal and walk.

    A unit turns at most ``turn_rate`` a frame and stands while its heading is ``move_angle`` or more
    off its path (OpenBW); otherwise it moves ``speed`` px along its heading (no acceleration), or
    exactly onto a move point within reach. Units stay inside the arena (their whole box).

    Collision rule (ours; the engine's pathing and unit pushing are far more elaborate): units move
    one at a time in row order; a step that would make two boxes overlap is tried along x alone,
    then along y alone, and otherwise not taken. So units never overlap, but a crowd can jam where
    the engine would have pushed units aside.
    """
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 0.0 or u[i, LOCK] > 0.0:
            continue
        order = u[i, ORDER]
        if order == ORDER_STOP or (order == ORDER_ATTACK and u[i, IN_RANGE] == 1.0):
            continue
        if order == ORDER_ATTACK:
            j = int(u[i, ORDER_TARGET])
            gx, gy = u[j, X], u[j, Y]
        else:
            gx, gy = u[i, ORDER_X], u[i, ORDER_Y]
        dx, dy = gx - u[i, X], gy - u[i, Y]
        dist = math.sqrt(dx * dx + dy * dy)
        if dist < 1e-9:
            if order == ORDER_MOVE:
                u[i, ORDER] = ORDER_STOP
            continue
        t = int(u[i, TYPE])
        hx, hy, facing = turn_toward(u[i, HX], u[i, HY], dx / dist, dy / dist, table[t, COS_TURN], table[t, SIN_TURN])
        u[i, HX] = hx
        u[i, HY] = hy
        if facing <= table[t, COS_MOVE_ANGLE]:
            continue
        speed = table[t, SPEED]
        if order == ORDER_MOVE and dist <= speed:
            nx, ny = gx, gy
        else:
            nx = u[i, X] + speed * hx
            ny = u[i, Y] + speed * hy
        nx = min(max(nx, table[t, BOX_LEFT]), width - 1.0 - table[t, BOX_RIGHT])
        ny = min(max(ny, table[t, BOX_UP]), height - 1.0 - table[t, BOX_DOWN])
        if not _free_at(u, i, nx, ny, table, t):
            if _free_at(u, i, nx, u[i, Y], table, t):
                ny = u[i, Y]
            elif _free_at(u, i, u[i, X], ny, table, t):
                nx = u[i, X]
            else:
                continue
        if nx != u[i, X] or ny != u[i, Y]:
            u[i, X] = nx
            u[i, Y] = ny
            u[i, SHOT_TARGET] = -1.0  # a unit that moved starts its next attack afresh


@njit(cache=True)
def tick(u, ev, table, reach, dist, width: float, height: float, rng) -> None:
    """Advance the battle one frame (1/23.81 s at Fastest). Orders must be set before; the
    geometry cache must hold the current positions (``update_geometry`` after a reset)."""
    clear_events(ev)
    cool_down(u)
    land_bullets(u, ev, table)
    fire_weapons(u, ev, table, reach, rng)
    move_units(u, table, width, height)
    update_geometry(u, table, reach, dist)


@njit(cache=True, inline="always")
def count_alive(u, team: int) -> int:
    n = 0
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 1.0 and u[i, TEAM] == team:
            n += 1
    return n
