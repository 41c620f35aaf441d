"""One frame of Brood War marine combat, as a fixed sequence of small named rules.

    tick = cool_down -> land_bullets -> fire_weapons -> move_units -> refresh the geometry cache

Each rule works on the battle matrix (see battle.py) in place and is compiled with numba (see
jit.py); the rules are inlined into the tick (numba IR inlining: same arithmetic, no call). The
geometry cache (``reach``, ``dist``; see geometry.update_geometry) is valid for the positions at the
start of the tick, i.e. what the units see when they act. Where the simulator departs from the
game, the rule's docstring says so.

Each rule returns what it changed (the CH_* bits below); ``tick`` returns their union and
refreshes the geometry only for the units that moved or died, so a caller can skip work that
depends only on what did not change (see scripts.PURE_SCRIPTS). ``quiet_ticks`` and
``skip_quiet_ticks`` are the exact shortcut over frames in which only timers count down and
attacks start and fire: they follow the rules below tick for tick, and tests hold them to it.
"""

from __future__ import annotations

import math

import numpy as np

from starcraft_rl.sim.battle import (
    ALIVE,
    BLUE,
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
from starcraft_rl.sim.geometry import (
    MASK_ROWS,
    boxes_overlap_at,
    drop_dead_from_geometry,
    pair_of,
    refresh_pairs,
    turn_toward,
    type_constants,
)
from starcraft_rl.sim.jit import inline_kernel, kernel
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

# what a tick changed (bits of tick's return value)
CH_POS = 1  # a unit moved
CH_HP_BLUE = 2  # a blue unit lost hit points
CH_HP_RED = 4  # a red unit lost hit points
CH_ALIVE = 8  # a unit died
CH_ORDER = 16  # a rule changed an order (ORDER_STOP on arrival or on a dead target)
CH_EVENTS = 32  # an event was written (shot, hit)
CH_ALL = 63


@inline_kernel
def clear_events(ev) -> None:
    for i in range(ev.shape[0]):
        for k in range(ev.shape[1]):
            ev[i, k] = 0.0
        ev[i, HIT_BY] = -1.0
        ev[i, HIT_ON] = -1.0


@inline_kernel
def cool_down(u) -> None:
    """Weapon cooldown and the movement lock after a shot count down one frame."""
    for i in range(u.shape[0]):  # written as selects, which compile without a branch to mispredict
        c = u[i, COOLDOWN]
        u[i, COOLDOWN] = c - 1.0 if c > 0.0 else c
        lock = u[i, LOCK]
        u[i, LOCK] = lock - 1.0 if lock > 0.0 else lock


@inline_kernel
def hit_damage(table, attacker: int, defender: int) -> float:
    """max(damage - armor, 0) x size factor (1: normal damage), at least 0.5 (OpenBW weapon_deal_damage)."""
    return max(table[attacker, DAMAGE] - table[defender, ARMOR], 0.5)


@inline_kernel
def land_bullets(u, ev, table) -> int:
    """Bullets whose flight time is over hit their target, all in the same instant.

    A bullet lands even if its shooter died after firing (bullets are independent in the engine).
    Damage from every bullet of the frame is applied before anyone is removed, so the last two
    marines can kill each other: that game is a draw. The engine orders these events; we do not.
    A bullet at a target that died earlier is wasted. Hit points never fall below zero.
    """
    n = u.shape[0]
    changed = 0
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
        changed |= (CH_HP_BLUE if u[j, TEAM] == BLUE else CH_HP_RED) | CH_EVENTS
        if u[j, HP] <= 0.0:
            u[j, HP] = 0.0
            ev[i, KILLS] += 1.0
    for j in range(n):
        if u[j, ALIVE] == 1.0 and u[j, HP] <= 0.0:
            u[j, ALIVE] = 0.0
            ev[j, DIED] = 1.0
            u[j, WINDUP] = 0.0
            u[j, ORDER] = ORDER_STOP
            changed |= CH_ALIVE | CH_ORDER
    return changed


@inline_kernel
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


@inline_kernel
def _attack_delay(u, i: int, j: int, table, t: int) -> float:
    """Frames from the start of unit i's attack on j to the shot: shorter when its last shot, fired
    without moving since, was at j (a repeated attack)."""
    return table[t, REPEAT_ATTACK_DELAY] if u[i, SHOT_TARGET] == j else table[t, FIRST_ATTACK_DELAY]


@inline_kernel
def _fire(u, ev, table, i: int, j: int, t: int, rng) -> None:
    """Unit i (type t) shoots at j: cooldown nominal + uniform{-1, 0, +1, +2}, the movement lock,
    a bullet in flight, and the SHOTS event."""
    jitter = float(next_u64(rng) & np.uint64(3)) - 1.0
    u[i, COOLDOWN] = table[t, NOMINAL_COOLDOWN] + jitter
    u[i, LOCK] = table[t, MOVE_LOCK]
    u[i, BULLET_TARGET] = j
    u[i, BULLET_TIMER] = table[t, BULLET_DELAY]
    u[i, SHOT_TARGET] = j
    ev[i, SHOTS] += 1.0


@inline_kernel
def fire_weapons(u, ev, table, reach, rng) -> int:
    """Attacking units in weapon range stand, turn to face their target and shoot.

    An attack starts when the weapon is ready and the unit faces its target within the weapon's
    attack angle; the shot fires ``first_attack_delay`` frames later (``repeat_attack_delay`` if the
    last shot, fired without moving since, was at the same target). Firing sets the cooldown to
    nominal + uniform{-1, 0, +1, +2} (OpenBW ``(lcg_rand(12) & 3) - 1``), starts the movement lock
    (no moving or turning), and launches a bullet that lands ``bullet_delay`` frames later. A target
    that leaves range or dies cancels the attack under way.
    """
    changed = 0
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
            changed |= CH_ORDER
            continue
        if reach[i, j] == 0.0:
            u[i, WINDUP] = 0.0
            continue
        u[i, IN_RANGE] = 1.0
        t = int(u[i, TYPE])
        locked = u[i, LOCK] != 0.0
        facing = 1.0
        if not locked:
            facing = _turn_unit(u, i, u[j, X], u[j, Y], table, t)
        if u[i, WINDUP] > 0.0:
            u[i, WINDUP] -= 1.0
            if u[i, WINDUP] > 0.0:
                continue
        elif u[i, COOLDOWN] == 0.0:
            if locked:  # facing without turning (only needed here, so computed only here)
                dx, dy = u[j, X] - u[i, X], u[j, Y] - u[i, Y]
                facing = (u[i, HX] * dx + u[i, HY] * dy) / (math.sqrt(dx * dx + dy * dy) + 1e-12)
            if not facing >= table[t, COS_ATTACK_ANGLE]:
                continue
            u[i, WINDUP] = _attack_delay(u, i, j, table, t)
            continue
        else:
            continue
        # the shot fires now
        _fire(u, ev, table, i, j, t, rng)
        changed |= CH_EVENTS
    return changed


@inline_kernel
def _free_at(u, i: int, x: float, y: float, table, one: int, c) -> bool:
    """No other living unit's box overlaps unit i's at (x, y); (one, c): ``type_constants``."""
    for k in range(u.shape[0]):
        if k != i and u[k, ALIVE] == 1.0 and boxes_overlap_at(x, y, u[k, X], u[k, Y], pair_of(u, table, i, k, one, c)):
            return False
    return True


@inline_kernel
def move_units(u, table, width: float, height: float, one: int, c):
    """Units that are not standing to shoot turn toward their goal and walk.

    A unit turns at most ``turn_rate`` a frame and stands while its heading is ``move_angle`` or more
    off its path (OpenBW); otherwise it moves ``speed`` px along its heading (no acceleration), or
    exactly onto a move point within reach. Units stay inside the arena (their whole box).

    Collision rule (ours; the engine's pathing and unit pushing are far more elaborate): units move
    one at a time in row order; a step that would make two boxes overlap is tried along x alone,
    then along y alone, and otherwise not taken. So units never overlap, but a crowd can jam where
    the engine would have pushed units aside.

    (one, c): ``type_constants(u, table)``. Returns (what changed, the rows that moved as a bit mask
    (-1 if a row >= MASK_ROWS moved), how many moved).
    """
    changed = 0
    movers = 0
    n_moved = 0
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
                changed |= CH_ORDER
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
        if not _free_at(u, i, nx, ny, table, one, c):
            if _free_at(u, i, nx, u[i, Y], table, one, c):
                ny = u[i, Y]
            elif _free_at(u, i, u[i, X], ny, table, one, c):
                nx = u[i, X]
            else:
                continue
        if nx != u[i, X] or ny != u[i, Y]:
            u[i, X] = nx
            u[i, Y] = ny
            u[i, SHOT_TARGET] = -1.0  # a unit that moved starts its next attack afresh
            changed |= CH_POS
            movers = movers | (1 << i) if i < MASK_ROWS and movers >= 0 else -1
            n_moved += 1
    return changed, movers, n_moved


NEVER = 1 << 40  # a tick number beyond any game


@inline_kernel
def _steps_while_positive(v: float) -> int:
    """How many times ``v -= 1`` runs before ``v > 0`` fails: ceil(v), or 0."""
    return math.ceil(v) if v > 0.0 else 0


@inline_kernel
def _after(v: float, k: int) -> float:
    """A timer after k ticks of ``if v > 0: v -= 1`` (cool_down)."""
    return v - min(k, _steps_while_positive(v))


@inline_kernel
def _attack_plan(u, i: int, j: int, table, facing_free: float):
    """For unit i attacking j, in reach, while nothing moves: (t0, ts, last). t0 is the tick in
    which its next attack starts (0: one is under way; NEVER: none will), ts the tick in which it
    fires (NEVER: not foreseen), last the last tick this plan is sure of. ``facing_free`` is the
    facing that turning reports (the heading no longer changes). Follows fire_weapons exactly."""
    t = int(u[i, TYPE])
    w = u[i, WINDUP]
    if w > 0.0:
        ts = _steps_while_positive(w)  # WINDUP -= 1 a tick, fires when it reaches <= 0
        return 0, ts, ts
    c = u[i, COOLDOWN]
    if c == 0.0:
        t0 = 1
    elif c > 0.0 and c == math.floor(c):
        t0 = int(c)  # COOLDOWN (counted down first in each tick) reaches exactly 0 in tick c
    else:
        return NEVER, NEVER, NEVER  # COOLDOWN never equals 0: no attack starts
    if _after(u[i, LOCK], t0) != 0.0:  # locked in tick t0: facing without turning
        dx, dy = u[j, X] - u[i, X], u[j, Y] - u[i, Y]
        facing = (u[i, HX] * dx + u[i, HY] * dy) / (math.sqrt(dx * dx + dy * dy) + 1e-12)
    else:
        facing = facing_free
    if not facing >= table[t, COS_ATTACK_ANGLE]:
        return NEVER, NEVER, t0 - 1  # not foreseen: stop before tick t0
    delay = _attack_delay(u, i, j, table, t)
    if not delay > 0.0:
        return NEVER, NEVER, t0 - 1
    ts = t0 + _steps_while_positive(delay)
    return t0, ts, ts


@inline_kernel
def _facing_if_settled(u, i: int, j: int, table) -> float:
    """If turning unit i toward j leaves its heading as it is, the facing turning reports; else -2."""
    dx, dy = u[j, X] - u[i, X], u[j, Y] - u[i, Y]
    d = math.sqrt(dx * dx + dy * dy)
    if d < 1e-9:
        return 1.0  # _turn_unit neither turns nor measures
    t = int(u[i, TYPE])
    hx, hy, c = turn_toward(u[i, HX], u[i, HY], dx / d, dy / d, table[t, COS_TURN], table[t, SIN_TURN])
    if hx != u[i, HX] or hy != u[i, HY]:
        return -2.0
    return c


@kernel
def quiet_ticks(u, table, reach, limit: int) -> int:
    """How many of the next ticks (at most ``limit``) ``skip_quiet_ticks`` can play at once, with
    the orders as they stand: ticks in which timers count down and attacks start and fire, but no
    bullet lands, nobody moves or turns and no order changes. The last of them may hold shots (the
    next tick then lands them). 0 if the next tick does more.

    Per unit, for every tick t <= k:
    - a bullet in flight is still in flight (``BULLET_TIMER - t > 0``);
    - attacking a living target in reach: it already faces the target exactly (turning changes
      nothing); when its attack starts and fires follows from WINDUP, COOLDOWN and LOCK
      (``_attack_plan``), and the window ends at its shot at the latest;
    - ordered to move, or attacking a target out of reach: it is locked after a shot
      (``LOCK - t > 0``) and has no attack under way;
    - stopped, or dead: no attack under way.
    Positions do not change in these ticks, so neither do ``reach`` and ``dist``.
    """
    k = limit
    for i in range(u.shape[0]):
        if u[i, BULLET_TARGET] >= 0.0:
            k = min(k, _steps_while_positive(u[i, BULLET_TIMER]) - 1)
            if k <= 0:
                return 0
        if u[i, ALIVE] == 0.0:
            if u[i, WINDUP] != 0.0:
                return 0
            continue
        order = u[i, ORDER]
        if order == ORDER_ATTACK:
            j = int(u[i, ORDER_TARGET])
            if j < 0 or u[j, ALIVE] == 0.0:
                return 0
            if reach[i, j] == 1.0:
                facing = _facing_if_settled(u, i, j, table)
                if facing == -2.0:
                    return 0
                _, _, last = _attack_plan(u, i, j, table, facing)
                k = min(k, last)
                if k <= 0:
                    return 0
                continue
        elif order == ORDER_STOP:
            if u[i, WINDUP] != 0.0:
                return 0
            continue
        # moving, or attacking out of reach
        if u[i, WINDUP] != 0.0:
            return 0
        k = min(k, _steps_while_positive(u[i, LOCK]) - 1)
        if k <= 0:
            return 0
    return max(k, 0)


@kernel
def skip_quiet_ticks(u, ev, table, reach, k: int, rng) -> int:
    """Play the ``k`` ticks that ``quiet_ticks`` allowed: exactly what k calls of ``tick`` would do
    (timers count down, attacks start, shots in the last tick fire in row order and draw their
    cooldown jitter, the events are those of the last tick, IN_RANGE as fire_weapons sets it), at
    the cost of about one. Returns what changed (CH_EVENTS if a shot fired)."""
    clear_events(ev)
    changed = 0
    for i in range(u.shape[0]):
        t0, ts = NEVER, NEVER
        u[i, IN_RANGE] = 0.0
        if u[i, ALIVE] == 1.0 and u[i, ORDER] == ORDER_ATTACK:
            j = int(u[i, ORDER_TARGET])
            if reach[i, j] == 1.0:
                u[i, IN_RANGE] = 1.0
                # from the state before these ticks; quiet_ticks found the heading settled and
                # the facing sufficient for any attack that starts within them
                t0, ts, _ = _attack_plan(u, i, j, table, 1.0)
        u[i, COOLDOWN] = _after(u[i, COOLDOWN], k)
        u[i, LOCK] = _after(u[i, LOCK], k)
        if u[i, BULLET_TARGET] >= 0.0:
            u[i, BULLET_TIMER] -= k
        if t0 > k:
            continue  # no attack starts or winds down within these ticks
        j = int(u[i, ORDER_TARGET])
        t = int(u[i, TYPE])
        if t0 > 0:  # the attack starts in tick t0 and winds down in each tick after it
            delay = _attack_delay(u, i, j, table, t)
            u[i, WINDUP] = delay - (k - t0)
        else:
            u[i, WINDUP] -= k
        if ts != k:
            continue
        # the shot fires in the last tick (as in fire_weapons)
        _fire(u, ev, table, i, j, t, rng)
        changed |= CH_EVENTS
    return changed


@kernel
def tick(u, ev, table, reach, dist, width: float, height: float, rng) -> int:
    """Advance the battle one frame (1/23.81 s at Fastest). Orders must be set before; the
    geometry cache must hold the current positions (``update_geometry`` after a reset or after
    placing units by hand). Returns what changed (CH_* bits); the geometry is refreshed only for
    the units that moved or died, since nothing else changes it."""
    clear_events(ev)
    cool_down(u)
    changed = land_bullets(u, ev, table)
    changed |= fire_weapons(u, ev, table, reach, rng)
    one, c = type_constants(u, table)  # once for the movement and the refresh
    moved, movers, n_moved = move_units(u, table, width, height, one, c)
    changed |= moved
    if changed & CH_POS:
        refresh_pairs(u, table, reach, dist, movers if 2 * n_moved < u.shape[0] else -1, one, c)
    if changed & CH_ALIVE:
        drop_dead_from_geometry(u, ev, reach)
    return changed


@inline_kernel
def count_alive(u, team: int) -> int:
    n = 0
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 1.0 and u[i, TEAM] == team:
            n += 1
    return n
