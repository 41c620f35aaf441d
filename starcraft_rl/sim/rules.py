"""One frame of Brood War marine combat, as a fixed sequence of small named rules.

    tick = [new_orders -> restagger] -> cool_down -> [ready_orders] -> [regenerate] -> land_bullets
           -> fire_weapons | engine_orders -> move_units -> refresh the geometry cache

(``regenerate`` only where a unit type of the game has shields or regains hit points, and
``ready_orders`` only with ``timing=engine`` where a type has the zergling's rule: not marines.)

Two timings, a game setting (sim/settings.py ``TIMING``, run identity format 3):

- ``timing=engine`` (the default): every unit, whoever commands it, runs its attack order on the
  engine's order timer (``engine_orders``: a 9-frame cycle, clamped to fire the frame the weapon is
  ready), a started attack is fired whatever the target does meanwhile (only the attacker's new
  order, its death or the target's death stops it) with its cooldown drawn when it starts, and a
  chase walks to a remembered point refreshed every 15 frames or more. OpenBW ``bwgame.h`` at commit
  8265ec4; the function of each rule is named in its docstring, and docs/engine-timing.md is the
  reading they come from.
- ``timing=frame``: the rules of run identity formats 1 and 2, kept unchanged so that those runs
  reproduce: an attack starts on any frame the weapon is ready (``fire_weapons``), a target leaving
  range cancels the attack under way, the cooldown is drawn at the shot, and a chase walks to the
  target's position of this frame.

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
    BULLET_SPEED,
    BULLET_TARGET,
    BULLET_TIMER,
    BULLET_X,
    BULLET_Y,
    COOLDOWN,
    DEALT,
    DEST_X,
    DEST_Y,
    DIED,
    FLINGY_SPEED,
    HIT_BY,
    HIT_NEXT,
    HIT_ON,
    HITS_LEFT,
    HP,
    HX,
    HY,
    IN_RANGE,
    KILLS,
    LIST_RANK,
    LOCK,
    MOVE_TIMER,
    ORDER,
    ORDER_ATTACK,
    ORDER_MOVE,
    ORDER_STOP,
    ORDER_TARGET,
    ORDER_TIMER,
    ORDER_X,
    ORDER_Y,
    RECEIVED,
    SEEN_ORDER,
    SEEN_TARGET,
    SEEN_X,
    SEEN_Y,
    SHIELDS,
    SHOT_TARGET,
    SHOTS,
    TEAM,
    TYPE,
    VEL_X,
    VEL_Y,
    WALK_PHASE,
    WINDUP,
    X,
    Y,
)
from starcraft_rl.sim.damage import FP, deal_damage
from starcraft_rl.sim.geometry import (
    MASK_ROWS,
    boxes_overlap_at,
    drop_dead_from_geometry,
    pair_of,
    refresh_pairs,
    turn_toward,
    type_constants,
    xy_length,
)
from starcraft_rl.sim.jit import inline_kernel, kernel
from starcraft_rl.sim.rng import next_u64
from starcraft_rl.sim.settings import TIMINGS
from starcraft_rl.sim.units import (
    ACCEL,
    ARMOR,
    BOX_DOWN,
    BOX_LEFT,
    BOX_RIGHT,
    BOX_UP,
    BULLET_DELAY,
    COS_ATTACK_ANGLE,
    COS_MOVE_ANGLE,
    COS_TURN,
    COS_VELOCITY_TURN,
    DAMAGE,
    DAMAGE_TYPE,
    ENGINE_FIRST_SHOT,
    ENGINE_REPEAT_SHOT,
    FIRST_ATTACK_DELAY,
    FLIGHT_ACCEL,
    FLIGHT_FOLLOWS,
    FLIGHT_FORWARD,
    FLIGHT_TOP,
    FULL_TURN,
    HIT_GAP,
    HITS,
    HP_MAX,
    HP_REGEN,
    MOVE_LOCK,
    ORDER_ON_READY,
    REPEAT_ATTACK_DELAY,
    SHIELDS_MAX,
    SHIFT_0,
    SIN_TURN,
    SIN_VELOCITY_TURN,
    SIZE,
    SPLASH_INNER,
    SPLASH_MEDIUM,
    SPLASH_OUTER,
    TOP_SPEED,
    TURN_RATE,
    WALK_0,
    WALK_LEN,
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

TIMING_FRAME = TIMINGS.index("frame")  # the compiled code's index of each of sim/settings.py TIMINGS
TIMING_ENGINE = TIMINGS.index("engine")

# the engine's order timers (OpenBW bwgame.h, commit 8265ec4); scripts.builtin reads them too
ORDER_PROCESS_CYCLE = 8  # execute_main_order (l. 7758-7762): an order runs when its timer is 0, which
#                          then restarts at 8: every 9th frame
MOVE_TARGET_TIMER = 15  # set_unit_move_target (l. 8594-8606) and stop_unit (l. 1951-1960)
RESTAGGER_FIRST = 9  # update_units (l. 12879-12888): order_timer_counter starts at 10 (l. 19945) and
#                      is decremented at the start of each frame's update; our frame 0 is its first
RESTAGGER_PERIOD = 150  # ... and restarts at 150; each time, units get order_process_timer 0, 1, .., 7, 0, ..
RESTAGGER_SPREAD = 8


@inline_kernel
def clear_events(ev) -> None:
    for i in range(ev.shape[0]):
        for k in range(ev.shape[1]):
            ev[i, k] = 0.0
        ev[i, HIT_BY] = -1.0
        ev[i, HIT_ON] = -1.0


@inline_kernel
def cool_down(u) -> None:
    """Weapon cooldown, the movement lock after a shot and the chase timer count down one frame
    (``update_unit_values``, l. 1209-1252: ``move_target_timer`` counts down before the order runs;
    only ``timing=engine`` ever sets it, so under ``timing=frame`` it stays 0)."""
    for i in range(u.shape[0]):  # written as selects, which compile without a branch to mispredict
        c = u[i, COOLDOWN]
        u[i, COOLDOWN] = c - 1.0 if c > 0.0 else c
        lock = u[i, LOCK]
        u[i, LOCK] = lock - 1.0 if lock > 0.0 else lock
        m = u[i, MOVE_TIMER]
        u[i, MOVE_TIMER] = m - 1.0 if m > 0.0 else m


SHIELD_REGEN = 7
"""1/256 shield points a frame that every unit with shields regains (``update_unit_values``, l. 1214-1220)"""


@inline_kernel
def any_type_has(table, column: int) -> bool:
    """Whether a unit type of ``table`` has a positive ``column``: the rules a game's types need at all
    (a marine battle skips the others)."""
    for t in range(table.shape[0]):
        if table[t, column] > 0.0:
            return True
    return False


@inline_kernel
def regenerates(table) -> bool:
    """Whether any unit type of ``table`` regenerates (shields, or zerg hit points); marines do not,
    so a marine battle skips ``regenerate``."""
    return any_type_has(table, SHIELDS_MAX) or any_type_has(table, HP_REGEN)


@inline_kernel
def _regains(u, table, i: int, t: int):
    """(shields, hit points): whether living unit i, of type t, regains each in the next tick
    (``regenerate``'s two conditions)."""
    return (u[i, SHIELDS] < table[t, SHIELDS_MAX],
            table[t, HP_REGEN] > 0.0 and u[i, HP] < table[t, HP_MAX])


@inline_kernel
def regenerate(u, table) -> int:
    """Shields and zerg hit points grow back, one frame's worth (``update_unit_values``, l. 1214-1220
    and 1233-1235, the same frame step as ``cool_down``): a living unit below its shield maximum
    regains SHIELD_REGEN / 256, a hurt living unit of a type with HP_REGEN that many 256ths of a
    point, each capped at its maximum, with no delay after damage. Returns CH_HP_* of the teams that
    regained any (what a script reading hit points must see)."""
    changed = 0
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 0.0:
            continue
        t = int(u[i, TYPE])
        shields, hp = _regains(u, table, i, t)
        if shields:
            u[i, SHIELDS] = min(table[t, SHIELDS_MAX], u[i, SHIELDS] + SHIELD_REGEN / FP)
        if hp:
            u[i, HP] = min(table[t, HP_MAX], u[i, HP] + table[t, HP_REGEN] / FP)
        if shields or hp:
            changed |= CH_HP_BLUE if u[i, TEAM] == BLUE else CH_HP_RED
    return changed


@inline_kernel
def orders_on_ready(table) -> bool:
    """Whether a unit type of ``table`` has the zergling's rule (ORDER_ON_READY); marines do not."""
    return any_type_has(table, ORDER_ON_READY)


@inline_kernel
def readies_order(u, table, i: int, cooldown: float) -> bool:
    """Whether living unit i, its weapon's cooldown at ``cooldown`` once this tick counted it down,
    runs its order in this tick by its type's ORDER_ON_READY rule (the zergling's): ``ready_orders``
    applies it, scripts.builtin foresees it."""
    return cooldown == 0.0 and table[int(u[i, TYPE]), ORDER_ON_READY] > 0.0


@inline_kernel
def ready_orders(u, table) -> None:
    """``timing=engine``: a living unit of a type with ORDER_ON_READY (the zergling) whose weapon is
    ready runs its order in this tick: its order timer is 0 (``update_unit_values``, l. 1221-1222,
    right after the cooldown counts down, before the order runs). So a zergling attacks in the very
    frame its weapon is ready, where the order timer would make another unit wait up to 8 frames."""
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 1.0 and readies_order(u, table, i, u[i, COOLDOWN]):
            u[i, ORDER_TIMER] = 0.0


@inline_kernel
def _regenerating(u, table) -> bool:
    """Some living unit will regain shields or hit points in the next tick (``regenerate``): no tick
    is quiet then."""
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 1.0:
            shields, hp = _regains(u, table, i, int(u[i, TYPE]))
            if shields or hp:
                return True
    return False


@inline_kernel
def _pending_order(u, i: int) -> bool:
    """Unit i's order differs from the one the last tick saw (``new_orders`` will act on it)."""
    return (u[i, ORDER] != u[i, SEEN_ORDER] or u[i, ORDER_TARGET] != u[i, SEEN_TARGET]
            or u[i, ORDER_X] != u[i, SEEN_X] or u[i, ORDER_Y] != u[i, SEEN_Y])


@inline_kernel
def new_orders(u, table) -> None:
    """``timing=engine``: a unit whose order differs from the one the last tick saw has a new order
    (``activate_next_order``, l. 16893-16933): its order runs in this tick (order timer 0, l. 16904),
    its chase destination is refreshed at once (``move_target_timer`` 0, l. 16905), an attack under
    way is cancelled and its next attack starts from rest (``iscript_run_to_idle``, l. 16921; the
    cooldown already drawn stays). A command equal to the unit's order changes nothing, so it is no
    new order. Every controller's orders reach the tick through the order fields (a script writing
    them, sim/latency.py delivering them, the agent), so the rule holds for all of them alike.

    Ours: the engine's ``attack_unit_reacquire_target`` switches an attack's target without a new
    order (``builtin`` does that at its order frames); here any change of target is a new order, so
    such a switch starts the next attack from rest (two frames to the shot, not zero).

    A flingy mover (the vulture) told to stop brakes and slides to its halt point (``stop_unit``)."""
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 0.0:
            continue
        if _pending_order(u, i):
            u[i, SEEN_ORDER] = u[i, ORDER]
            u[i, SEEN_TARGET] = u[i, ORDER_TARGET]
            u[i, SEEN_X] = u[i, ORDER_X]
            u[i, SEEN_Y] = u[i, ORDER_Y]
            u[i, ORDER_TIMER] = 0.0
            u[i, MOVE_TIMER] = 0.0
            u[i, WINDUP] = 0.0
            u[i, IN_RANGE] = 0.0
            u[i, SHOT_TARGET] = -1.0
            if u[i, ORDER] == ORDER_STOP and table[int(u[i, TYPE]), ACCEL] > 0.0:
                stop_unit(u, i, table)  # a vulture told to stop slides to a halt


@inline_kernel
def restaggered_timer(u, i: int) -> float:
    """The order timer ``restagger`` gives living unit i: its place among the living units in the
    unit list (``LIST_RANK``), modulo ``RESTAGGER_SPREAD``."""
    place = 0
    for k in range(u.shape[0]):
        if u[k, ALIVE] == 1.0 and u[k, LIST_RANK] < u[i, LIST_RANK]:
            place += 1
    return float(place % RESTAGGER_SPREAD)


@inline_kernel
def restagger(u, frame: int) -> None:
    """``timing=engine``: at frame ``RESTAGGER_FIRST`` and every ``RESTAGGER_PERIOD`` frames after,
    the living units' order timers are set to 0, 1, ..., 7, 0, ... in the order of the unit list
    (``update_units``, l. 12880-12889: the engine's one list of both players' units).

    The list's order is the order in which the map created the units, which the paper does not
    give. Any fixed order favours one side: in mirrored 3v3 starts with blue's rows first, blue's
    units got order frames 0-2 and red's 3-5 after each re-stagger, and blue won 0.77 of 1000
    attack_closest mirrors (red 0.22). So the list order is a seeded shuffle of the units, drawn
    when the game starts (scenarios.reset_battle, ``LIST_RANK``): even in expectation, and one
    that a map could have made."""
    if frame % RESTAGGER_PERIOD != RESTAGGER_FIRST:
        return
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 1.0:
            u[i, ORDER_TIMER] = restaggered_timer(u, i)


@inline_kernel
def _hit(table, t: int, s: int, shields: int):
    """One hit of type t's weapon on a unit of type s with ``shields`` (1/256 points): what its shields
    and its hit points lose, in 1/256 points (sim/damage.py, OpenBW weapon_deal_damage; no upgrades)."""
    return deal_damage(int(table[t, DAMAGE]) * FP, 1, shields, int(table[s, ARMOR]) * FP, 0, int(table[s, SIZE]),
                       int(table[t, DAMAGE_TYPE]))


@inline_kernel
def life(u, j: int) -> float:
    """What is left to take off unit j before it dies: hit points and shields (shields go first,
    sim/damage.py). The scripts that pick the weakest enemy count this, and the agent's hit-point
    inputs are it over its maximum; for units without shields (the marine, the zerg) it is their hit
    points."""
    return u[j, HP] + u[j, SHIELDS]


@inline_kernel
def hit_damage(table, attacker: int, defender: int) -> float:
    """The hit points an attack of type ``attacker`` takes from a unit of type ``defender`` that has no
    shields: its hits through the engine's damage rule (``_hit``), in points (6 for a marine's on a
    marine; what the scripts and replays count an attack as). A firebat's three flames count whole:
    the most its attack can take from one unit (where the flames land decides, ``_land_flame``)."""
    return table[attacker, HITS] * _hit(table, attacker, defender, 0)[1] / FP


@inline_kernel
def land_bullets(u, ev, table) -> int:
    """Bullets whose flight time is over hit their target, all in the same instant.

    A bullet lands even if its shooter died after firing (bullets are independent in the engine).
    Damage from every bullet of the frame is applied before anyone is removed, so the last two
    marines can kill each other: that game is a draw. The engine orders these events; we do not.
    A bullet at a target that died earlier is wasted. Hit points never fall below zero. An attack's
    hits (``HITS``) go through the engine's damage rule one by one (sim/damage.py: shields first,
    then armor and the damage type against the size); the events count hit points and shields lost.

    A type with ``HIT_GAP`` (the zealot) deals its hits ``HIT_GAP`` frames apart, one a landing: its
    iscript has an ``attackmelee`` opcode for each blade (frames 3 and 5 of a first attack), and
    each deals its damage then (``melee_deal_damage``, OpenBW l. 13746). A later hit needs its
    attacker alive when it is due (the dead run no script), and is lost with its target.

    A type with splash (the firebat, ``SPLASH_OUTER``) lands each of its hits as a flame at a point
    ahead of it (``_land_flame``), whether its target lives or not; the flames not yet made when the
    firebat or its target dies are dropped (``_drop_unmade_flames``).

    A flying shot that follows its target (the dragoon's, ``FLIGHT_FOLLOWS``) lands when it reaches
    it (``_fly``); one that flies to a point (the vulture's grenade) lands when the flight counted
    at the shot ends (``_flight_frames``).
    """
    n = u.shape[0]
    changed = 0
    for i in range(n):
        if u[i, BULLET_TARGET] < 0.0:
            continue
        if table[int(u[i, TYPE]), FLIGHT_FOLLOWS] > 0.0:
            if not _fly(u, table, i, int(u[i, TYPE])):
                continue
        else:
            u[i, BULLET_TIMER] -= 1.0
            if u[i, BULLET_TIMER] > 0.0:
                continue
        j = int(u[i, BULLET_TARGET])
        u[i, BULLET_TARGET] = -1.0
        t, s = int(u[i, TYPE]), int(u[j, TYPE])
        if table[t, SPLASH_OUTER] > 0.0:
            changed |= _land_flame(u, ev, table, i, j, t)
            continue
        hits = int(table[t, HITS])
        gap = table[t, HIT_GAP]
        if gap > 0.0:  # one hit now, the next one gap frames on
            later = u[i, HITS_LEFT] < table[t, HITS]
            u[i, HITS_LEFT] -= 1.0
            if later and u[i, ALIVE] == 0.0:
                u[i, HITS_LEFT] = 0.0
                continue
            if u[i, HITS_LEFT] > 0.0:
                u[i, BULLET_TARGET] = j
                u[i, BULLET_TIMER] = gap
            hits = 1
        if u[j, ALIVE] == 0.0 or u[j, HP] <= 0.0:
            u[i, HITS_LEFT] = 0.0
            u[i, BULLET_TARGET] = -1.0
            continue
        # the attack's hits one after another, each through the engine's damage rule, in its fixed
        # point (hit points and shields are whole multiples of 1/256, so these are exact)
        hp, shields = int(u[j, HP] * FP), int(u[j, SHIELDS] * FP)
        for _ in range(hits):
            lost_shields, lost_hp = _hit(table, t, s, shields)
            shields -= lost_shields
            hp -= min(lost_hp, hp)
            if hp == 0:
                break
        dmg = u[j, HP] - hp / FP + (u[j, SHIELDS] - shields / FP)
        u[j, HP] = hp / FP
        u[j, SHIELDS] = shields / FP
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
            u[j, SEEN_ORDER] = ORDER_STOP
            changed |= CH_ALIVE | CH_ORDER
            if splashes(table):
                _drop_unmade_flames(u, table, j)
    return changed


@inline_kernel
def _fly(u, table, i: int, t: int) -> bool:
    """One frame of unit i's (type t) flying shot; True if it reaches its target now. The bullet follows
    its target (weapons.dat's "follow target": each frame it heads for the target's centre, OpenBW
    ``bullet_state_follow``, l. 14274-14281): its speed grows by ``FLIGHT_ACCEL`` up to ``FLIGHT_TOP``
    (1/256 px a frame, the bullet's flingy.dat; ``update_current_speed``, l. 8741-8745), and it arrives in
    the frame its speed reaches the distance left (l. 8783-8786). It moves first in the frame it is made
    (this tick's first call stands for the shot's frame, as a marine's hit made in its shot's frame
    lands at the next tick's start). A target that died meanwhile is still flown to: the hit is then
    wasted (``land_bullets``)."""
    j = int(u[i, BULLET_TARGET])
    speed = min(u[i, BULLET_SPEED] + table[t, FLIGHT_ACCEL], table[t, FLIGHT_TOP])
    u[i, BULLET_SPEED] = speed
    dx, dy = u[j, X] - u[i, BULLET_X], u[j, Y] - u[i, BULLET_Y]
    d = math.sqrt(dx * dx + dy * dy)
    step = speed / FP
    if step >= d:
        u[i, BULLET_X], u[i, BULLET_Y] = u[j, X], u[j, Y]
        return True
    u[i, BULLET_X] += dx / d * step
    u[i, BULLET_Y] += dy / d * step
    u[i, BULLET_TIMER] = table[t, BULLET_DELAY] + 1.0  # in flight (battle.BULLET_TIMER)
    return False


@inline_kernel
def _flight_frames(d: float, accel: float, top: float) -> float:
    """Frames a bullet flies to a point ``d`` px away, counting the frame it is made (it moves in that
    frame, as ``_fly``'s): its speed grows by ``accel`` up to ``top`` (1/256 px a frame) and it arrives
    in the frame its speed reaches the distance left (OpenBW ``bullet_state_move``, l. 14262-14270,
    and the flingy movement of l. 8741-8786). Ours: a straight flight (the bullet made facing its point;
    the engine's may turn at its flingy turn rate on the way). A shot made in tick T then lands in tick
    T + frames, as a marine's (``BULLET_DELAY`` 1) lands in T + 1."""
    left = d * FP
    speed = 0.0
    frames = 0.0
    while True:
        frames += 1.0
        speed = min(speed + accel, top)
        if speed >= left:
            return frames
        left -= speed


@inline_kernel
def splashes(table) -> bool:
    """Whether a unit type of ``table`` has splash hits (the firebat's flames); marines do not."""
    return any_type_has(table, SPLASH_OUTER)


@inline_kernel
def _land_flame(u, ev, table, i: int, j: int, t: int) -> int:
    """One of unit i's (type t) flames lands (``bullet_deal_splash_damage``, OpenBW l. 13775-13822, for
    the enemy splash of the firebat's Flame Thrower): its point is ``SHIFT_k`` px ahead of the firebat
    along its heading (``fire_weapon``, l. 14528: the firebat's position plus ``direction_xy(heading,
    offset)``, in whole pixels; it has neither moved nor turned since the attack started: the movement
    lock outlasts its flames). Every living unit but the firebat and its own side's others (enemy
    splash spares them, l. 13799; its target j is an enemy) whose box lies within ``SPLASH_OUTER`` px
    of the point (``unit_distance_to``: the engine's ``xy_length`` from the point to the nearest point
    of the box) takes one hit through the damage rule, its damage divided by 1 within ``SPLASH_INNER``,
    2 within ``SPLASH_MEDIUM``, else 4 (``weapon_deal_damage``'s divisor, before the half-point floor).
    ``HIT_ON`` is j only if the flame reached j. Returns what changed."""
    k = int(u[i, HIT_NEXT])
    u[i, HIT_NEXT] += 1.0
    u[i, HITS_LEFT] -= 1.0
    if u[i, HITS_LEFT] > 0.0:
        u[i, BULLET_TARGET] = j
        u[i, BULLET_TIMER] = table[t, HIT_GAP]
    shift = table[t, SHIFT_0 + k]
    # the engine's direction_xy rounds down; 1e-9 px keeps a float heading's noise (east as (1, -1e-17))
    # from moving the point a whole pixel
    px = int(u[i, X]) + math.floor(u[i, HX] * shift + 1e-9)
    py = int(u[i, Y]) + math.floor(u[i, HY] * shift + 1e-9)
    changed = 0
    for v in range(u.shape[0]):
        if v == i or u[v, ALIVE] == 0.0 or u[v, HP] <= 0.0 or u[v, TEAM] == u[i, TEAM]:
            continue
        s = int(u[v, TYPE])
        vx, vy = int(u[v, X]), int(u[v, Y])
        # the box's nearest point: the engine's bounding box spans position - from .. position + to + 1
        nx = min(max(px, vx - int(table[s, BOX_LEFT])), vx + int(table[s, BOX_RIGHT]) + 1)
        ny = min(max(py, vy - int(table[s, BOX_UP])), vy + int(table[s, BOX_DOWN]) + 1)
        d = xy_length(px - nx, py - ny)
        if d > table[t, SPLASH_OUTER]:
            continue
        divisor = 1 if d <= table[t, SPLASH_INNER] else (2 if d <= table[t, SPLASH_MEDIUM] else 4)
        hp, shields = int(u[v, HP] * FP), int(u[v, SHIELDS] * FP)
        lost_shields, lost_hp = deal_damage(int(table[t, DAMAGE]) * FP, divisor, shields, int(table[s, ARMOR]) * FP,
                                            0, int(table[s, SIZE]), int(table[t, DAMAGE_TYPE]))
        shields -= lost_shields
        hp -= min(lost_hp, hp)
        dmg = u[v, HP] - hp / FP + (u[v, SHIELDS] - shields / FP)
        u[v, HP] = hp / FP
        u[v, SHIELDS] = shields / FP
        ev[i, DEALT] += dmg
        ev[v, RECEIVED] += dmg
        ev[v, HIT_BY] = i
        if v == j:
            ev[i, HIT_ON] = j
        changed |= (CH_HP_BLUE if u[v, TEAM] == BLUE else CH_HP_RED) | CH_EVENTS
        if u[v, HP] <= 0.0:
            u[v, HP] = 0.0
            ev[i, KILLS] += 1.0
    return changed


@inline_kernel
def _drop_unmade_flames(u, table, dead: int) -> None:
    """Unit ``dead`` has died in this tick: a firebat that is it, or whose target it is, makes no more
    flames (``attack_with_forward_offset`` makes one only while the firebat has its target, l. 14696;
    the dead run no script). A flame still to come in ``BULLET_TIMER`` + m ``HIT_GAP`` ticks was made
    ``BULLET_DELAY`` ticks before it lands; it was made already (and lands) if that is this tick's
    frame or earlier, i.e. if ``BULLET_TIMER`` + m ``HIT_GAP`` <= ``BULLET_DELAY`` - 1 (a flame made in
    the frame of the death counts as made: the units' scripts run before the bullets' damage)."""
    for i in range(u.shape[0]):
        if u[i, BULLET_TARGET] < 0.0 or u[i, HITS_LEFT] <= 0.0:
            continue
        t = int(u[i, TYPE])
        if table[t, SPLASH_OUTER] <= 0.0 or (i != dead and int(u[i, BULLET_TARGET]) != dead):
            continue
        made = 0
        for m in range(int(u[i, HITS_LEFT])):
            if u[i, BULLET_TIMER] + m * table[t, HIT_GAP] <= table[t, BULLET_DELAY] - 1.0:
                made += 1
        u[i, HITS_LEFT] = float(made)
        if made == 0:
            u[i, BULLET_TARGET] = -1.0


@inline_kernel
def _facing(u, i: int, j: int) -> float:
    """The cosine between unit i's heading and the direction to unit j, without turning."""
    dx, dy = u[j, X] - u[i, X], u[j, Y] - u[i, Y]
    return (u[i, HX] * dx + u[i, HY] * dy) / (math.sqrt(dx * dx + dy * dy) + 1e-12)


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
def _draw_cooldown(u, table, i: int, t: int, rng) -> None:
    """Unit i's (type t) cooldown: nominal + uniform{-1, 0, +1, +2} (OpenBW ``(lcg_rand(12) & 3) - 1``)."""
    jitter = float(next_u64(rng) & np.uint64(3)) - 1.0
    u[i, COOLDOWN] = table[t, NOMINAL_COOLDOWN] + jitter


@inline_kernel
def _launch(u, ev, table, i: int, j: int, t: int) -> None:
    """Unit i's (type t) shot at j leaves: the movement lock, a bullet in flight, the SHOTS event."""
    u[i, LOCK] = table[t, MOVE_LOCK]
    u[i, BULLET_TARGET] = j
    u[i, BULLET_TIMER] = table[t, BULLET_DELAY]
    if table[t, FLIGHT_FOLLOWS] > 0.0:  # a shot that follows its target starts at the shooter's centre, at rest (_fly)
        u[i, BULLET_X], u[i, BULLET_Y], u[i, BULLET_SPEED] = u[i, X], u[i, Y], 0.0
    elif table[t, FLIGHT_TOP] > 0.0:  # one that flies to where its target is now: its flight is known now
        sx = u[i, X] + table[t, FLIGHT_FORWARD] * u[i, HX]
        sy = u[i, Y] + table[t, FLIGHT_FORWARD] * u[i, HY]
        u[i, BULLET_X], u[i, BULLET_Y], u[i, BULLET_SPEED] = sx, sy, 0.0
        d = math.sqrt((u[j, X] - sx) ** 2 + (u[j, Y] - sy) ** 2)
        u[i, BULLET_TIMER] = _flight_frames(d, table[t, FLIGHT_ACCEL], table[t, FLIGHT_TOP])
    if table[t, HIT_GAP] > 0.0:
        u[i, HITS_LEFT] = table[t, HITS]  # land_bullets deals them one by one
        u[i, HIT_NEXT] = 0.0
    u[i, SHOT_TARGET] = j
    ev[i, SHOTS] += 1.0


@inline_kernel
def _fire(u, ev, table, i: int, j: int, t: int, rng) -> None:
    """``timing=frame``: unit i (type t) shoots at j, the cooldown drawn at the shot."""
    _draw_cooldown(u, table, i, t, rng)
    _launch(u, ev, table, i, j, t)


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
                facing = _facing(u, i, j)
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
def _start_attack(u, ev, table, i: int, j: int, t: int, rng) -> int:
    """``timing=engine``: unit i (type t) starts an attack on j (``attack_unit_fire_weapon``,
    l. 2853-2880): its cooldown is drawn now, nominal + uniform{-1, 0, +1, +2} (``(lcg_rand(12) & 3) -
    1``), and the shot comes ``engine_first_shot`` frames later, or in this frame for a repeated
    attack (``engine_repeat_shot``: it fired before and has neither moved nor had a new order since,
    at any target: the animation is still in its repeat loop). Returns CH_EVENTS if it fired now."""
    _draw_cooldown(u, table, i, t, rng)
    delay = table[t, ENGINE_REPEAT_SHOT] if u[i, SHOT_TARGET] >= 0.0 else table[t, ENGINE_FIRST_SHOT]
    if delay > 0.0:
        u[i, WINDUP] = delay
        return 0
    _shoot(u, ev, table, i, j, t)
    return CH_EVENTS


@inline_kernel
def _shoot(u, ev, table, i: int, j: int, t: int) -> None:
    """``timing=engine``: unit i's attack fires at j (the iscript's ``attackwith``, l. 14688-14693,
    ``fire_weapon``, l. 14519-14534: at the order target, with no range, angle or sight check):
    the movement lock, a bullet in flight, the SHOTS event (the cooldown was drawn at the start)."""
    u[i, WINDUP] = 0.0
    _launch(u, ev, table, i, j, t)


@inline_kernel
def engine_orders(u, ev, table, reach, rng) -> int:
    """``timing=engine``: every unit's order on the engine's order timer, and its attack.

    - The order timer (``execute_main_order``, l. 7623-8151, at l. 7758-7762): in a frame in which
      a unit's ``ORDER_TIMER`` is not 0 it counts down and the order does nothing new; at 0 the
      order runs and the timer restarts at ``ORDER_PROCESS_CYCLE`` (8): every 9th frame. A new
      order runs at once (``new_orders``).
    - An attack order that runs (``order_AttackUnit``, l. 4820-4825; ``attack_unit_move_in_range``,
      l. 2785-2828): with its target out of weapon range it follows it (``try_follow_unit``,
      l. 2666-2679): only when ``MOVE_TIMER`` is 0 is the destination (``DEST_X``, ``DEST_Y``) set to
      where the target is now and the timer to ``MOVE_TARGET_TIMER`` (15); between refreshes the
      unit walks to the remembered point. In range it stands (``stop_unit``, l. 1951-1960, when it
      was walking: destination its own position, chase timer 15), turns to face the target, and
      (``attack_unit_fire_weapon``, l. 2853-2880; ``unit_can_fire_weapon``, l. 2830-2851): while the
      weapon cools down the timer is lowered to cooldown - 1, so a unit that is fighting attacks the
      frame its weapon is ready; while it does not face the target within the attack angle the
      timer is 0, so the order runs every frame until it does; ready and facing, the attack starts
      (``_start_attack``). Between order frames a standing unit keeps turning toward its target
      and a walking one keeps walking: a unit walking into range walks on and attacks 0-8 frames
      later.
    - A started attack is fired (``_shoot``), ``engine_first_shot`` frames after its start, whether
      or not the target is still in range or in sight; only the attacker's new order
      (``new_orders``), its death or its target's death stops it (``destroy_unit_impl``,
      l. 16119-16128, clears references to a dead unit). While an attack is under way the unit
      stands (movement flag 8).
    - A dead target: the order stops (CH_ORDER), as under ``timing=frame``.

    Ours: orders see the positions at the start of the tick (the engine moves every unit first,
    then runs the orders), and the engine's no-break window (a new order after the shot waits for
    the animation's end) is the movement lock after the shot (6 frames, the same end).
    """
    changed = 0
    flingy = any_type_has(table, ACCEL)  # (once: a marine-only game reads no unit's ACCEL below)
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 0.0:
            continue
        timer = u[i, ORDER_TIMER]
        order_frame = timer == 0.0
        u[i, ORDER_TIMER] = ORDER_PROCESS_CYCLE if order_frame else timer - 1.0
        if u[i, ORDER] != ORDER_ATTACK:
            u[i, WINDUP] = 0.0
            u[i, IN_RANGE] = 0.0
            continue
        j = int(u[i, ORDER_TARGET])
        if j < 0 or u[j, ALIVE] == 0.0:
            u[i, WINDUP] = 0.0
            u[i, IN_RANGE] = 0.0
            u[i, ORDER] = ORDER_STOP
            u[i, SEEN_ORDER] = ORDER_STOP
            if flingy and table[int(u[i, TYPE]), ACCEL] > 0.0:
                stop_unit(u, i, table)
            changed |= CH_ORDER
            continue
        t = int(u[i, TYPE])
        if u[i, WINDUP] > 0.0:  # an attack under way fires, whatever the target does
            u[i, WINDUP] -= 1.0
            if u[i, WINDUP] <= 0.0:
                _shoot(u, ev, table, i, j, t)
                changed |= CH_EVENTS
        committed = u[i, WINDUP] > 0.0
        # a flingy mover sliding to a halt turns with its movement (_move_flingy), not toward its target
        locked = u[i, LOCK] != 0.0 or (flingy and sliding(u, i, table))
        if not order_frame:
            if u[i, IN_RANGE] == 1.0 and not locked and not committed:
                _turn_unit(u, i, u[j, X], u[j, Y], table, t)
            continue
        if reach[i, j] == 0.0:  # out of range: follow
            u[i, IN_RANGE] = 1.0 if committed else 0.0
            if u[i, MOVE_TIMER] == 0.0:
                u[i, DEST_X] = u[j, X]
                u[i, DEST_Y] = u[j, Y]
                u[i, MOVE_TIMER] = MOVE_TARGET_TIMER
            continue
        if u[i, IN_RANGE] == 0.0:
            stop_unit(u, i, table)
            locked = locked or (flingy and sliding(u, i, table))  # a sliding vulture turns with its movement
            u[i, MOVE_TIMER] = MOVE_TARGET_TIMER
        u[i, IN_RANGE] = 1.0
        facing = 1.0
        if not locked and not committed:
            facing = _turn_unit(u, i, u[j, X], u[j, Y], table, t)
        if committed:
            continue
        c = u[i, COOLDOWN]
        if c != 0.0:
            if u[i, ORDER_TIMER] > c - 1.0:
                u[i, ORDER_TIMER] = max(c - 1.0, 0.0)
            continue
        if locked:  # facing without turning
            facing = _facing(u, i, j)
        if not facing >= table[t, COS_ATTACK_ANGLE]:
            u[i, ORDER_TIMER] = 0.0
            continue
        changed |= _start_attack(u, ev, table, i, j, t, rng)
    return changed


@inline_kernel
def _free_at(u, i: int, x: float, y: float, table, one: int, c) -> bool:
    """No other living unit's box overlaps unit i's at (x, y); (one, c): ``type_constants``."""
    for k in range(u.shape[0]):
        if k != i and u[k, ALIVE] == 1.0 and boxes_overlap_at(x, y, u[k, X], u[k, Y], pair_of(u, table, i, k, one, c)):
            return False
    return True


@inline_kernel
def _goal(u, i: int, timing: int):
    """Where unit i, moving, goes: a move order's point; an attack order's target where it is now
    (``timing=frame``), or the destination its last order frame set (``timing=engine``)."""
    if u[i, ORDER] == ORDER_ATTACK:
        if timing == TIMING_ENGINE:
            return u[i, DEST_X], u[i, DEST_Y]
        j = int(u[i, ORDER_TARGET])
        return u[j, X], u[j, Y]
    return u[i, ORDER_X], u[i, ORDER_Y]


@inline_kernel
def _allowed_step(u, i: int, nx: float, ny: float, table, t: int, width: float, height: float, one: int, c):
    """Where unit i (type t) may step toward (nx, ny): inside the arena (its whole box), and by the
    collision rule (``move_units``): the step whole, or along x alone, or along y alone. Returns (x, y,
    whether any of them is free)."""
    nx = min(max(nx, table[t, BOX_LEFT]), width - 1.0 - table[t, BOX_RIGHT])
    ny = min(max(ny, table[t, BOX_UP]), height - 1.0 - table[t, BOX_DOWN])
    if _free_at(u, i, nx, ny, table, one, c):
        return nx, ny, True
    if _free_at(u, i, nx, u[i, Y], table, one, c):
        return nx, u[i, Y], True
    if _free_at(u, i, u[i, X], ny, table, one, c):
        return u[i, X], ny, True
    return nx, ny, False


@inline_kernel
def move_units(u, table, width: float, height: float, one: int, c, timing: int):
    """Units that are not standing to shoot turn toward their goal and walk.

    The goal: a move order's point; an attack order's target where it is now (``timing=frame``),
    or the destination its last order frame set (``timing=engine``, ``engine_orders``). A unit with
    an attack under way stands.

    A unit turns at most ``turn_rate`` a frame and stands while its heading is ``move_angle`` or more
    off its path (OpenBW); otherwise it moves along its heading (no acceleration), or exactly onto a
    move point within reach. Its step is the walk cycle's (units.WALK_*: the ``move`` of its Walking
    script a frame, 4 px in every frame for a marine): the cycle runs on in every frame the unit
    walks, turning in place included (OpenBW keeps the Walking animation, l. 15141), and starts again
    after it stood (an attack, a stop, a target in range). Ours: the engine's first frame of a walk
    moves nothing (its script's first step comes after that frame's movement); ours takes the
    cycle's first step in it, as our marines always have. Units stay inside the arena (their whole box).

    A unit the engine moves by its flingy.dat physics (the vulture, ``ACCEL`` > 0) moves by
    ``_move_flingy`` instead, with the same goals, bounds and collision rule.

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
    flingy = any_type_has(table, ACCEL)
    for i in range(u.shape[0]):
        if flingy and u[i, ALIVE] == 1.0 and table[int(u[i, TYPE]), ACCEL] > 0.0:
            ch, moved = _move_flingy(u, i, table, int(u[i, TYPE]), width, height, one, c, timing)
            changed |= ch
            if moved:
                movers = movers | (1 << i) if i < MASK_ROWS and movers >= 0 else -1
                n_moved += 1
            continue
        if u[i, ALIVE] == 0.0 or u[i, LOCK] > 0.0 or u[i, WINDUP] > 0.0:
            u[i, WALK_PHASE] = 0.0
            continue
        order = u[i, ORDER]
        if order == ORDER_STOP or (order == ORDER_ATTACK and u[i, IN_RANGE] == 1.0):
            u[i, WALK_PHASE] = 0.0
            continue
        gx, gy = _goal(u, i, timing)
        dx, dy = gx - u[i, X], gy - u[i, Y]
        dist = math.sqrt(dx * dx + dy * dy)
        if dist < 1e-9:
            u[i, WALK_PHASE] = 0.0
            if order == ORDER_MOVE:
                u[i, ORDER] = ORDER_STOP
                changed |= CH_ORDER
            continue
        t = int(u[i, TYPE])
        phase = int(u[i, WALK_PHASE])
        speed = table[t, WALK_0 + phase]
        u[i, WALK_PHASE] = phase + 1.0 if phase + 1.0 < table[t, WALK_LEN] else 0.0  # (no integer modulo)
        hx, hy, facing = turn_toward(u[i, HX], u[i, HY], dx / dist, dy / dist, table[t, COS_TURN], table[t, SIN_TURN])
        u[i, HX] = hx
        u[i, HY] = hy
        if facing <= table[t, COS_MOVE_ANGLE]:
            continue
        if order == ORDER_MOVE and dist <= speed:
            nx, ny = gx, gy
        else:
            nx = u[i, X] + speed * hx
            ny = u[i, Y] + speed * hy
        nx, ny, free = _allowed_step(u, i, nx, ny, table, t, width, height, one, c)
        if not free:
            continue
        if nx != u[i, X] or ny != u[i, Y]:
            u[i, X] = nx
            u[i, Y] = ny
            u[i, SHOT_TARGET] = -1.0  # a unit that moved starts its next attack afresh
            changed |= CH_POS
            movers = movers | (1 << i) if i < MASK_ROWS and movers >= 0 else -1
            n_moved += 1
    return changed, movers, n_moved


@inline_kernel
def halt_distance(speed: float, accel: float) -> float:
    """How far a flingy mover at ``speed`` (1/256 px a frame) runs on while it brakes at ``accel``, in
    1/256 px (OpenBW ``unit_halt_distance``, l. 13416-13425: speed^2 / accel / 2 in whole 1/256ths;
    at the vulture's top speed 1707 and acceleration 100, 14569, flingy.dat's own halt distance)."""
    if speed <= 0.0:
        return 0.0
    return math.floor(math.floor(speed * speed / accel) / 2.0)


@inline_kernel
def sliding(u, i: int, table) -> bool:
    """Unit i is a flingy mover still running toward its destination (the engine's movement flag 2:
    it is not at its move target and has speed)."""
    return (table[int(u[i, TYPE]), ACCEL] > 0.0 and u[i, FLINGY_SPEED] > 0.0
            and (u[i, X] != u[i, DEST_X] or u[i, Y] != u[i, DEST_Y]))


@inline_kernel
def stop_unit(u, i: int, table) -> None:
    """Unit i told to stand (``stop_unit``, l. 1951-1960, and its ``stop_flingy``, l. 1935-1949): its
    destination is where it stands; a flingy mover still moving (``sliding``) gets the point its halt
    distance ahead along its velocity instead, so it brakes and slides there.

    ``engine_orders`` calls it for every unit that comes into range (a walker's destination is then
    its own position, as before the vulture), ``new_orders`` and a dead target's stop only for flingy
    movers: a walker never reads the destination an order to stop would set."""
    if sliding(u, i, table):
        t = int(u[i, TYPE])
        d = halt_distance(u[i, FLINGY_SPEED], table[t, ACCEL]) / FP
        u[i, DEST_X] = u[i, X] + d * u[i, VEL_X]
        u[i, DEST_Y] = u[i, Y] + d * u[i, VEL_Y]
    else:
        u[i, DEST_X] = u[i, X]
        u[i, DEST_Y] = u[i, Y]


@inline_kernel
def _move_flingy(u, i: int, table, t: int, width: float, height: float, one: int, c, timing: int):
    """One frame of living unit i (type t), moved by its flingy.dat physics (movement type 0: the
    vulture), as OpenBW's ``update_unit_movement_values`` (l. 8795-8803) does it:

    - The goal: a move order's point; an attack order's destination out of range (the chase's
      remembered point, ``engine_orders``); standing (stopped, in range for its attack, or in an
      attack's lock) the point ``stop_unit`` set, where it slides to a stop. At rest and standing
      it does nothing here (``engine_orders`` turns it toward its target).
    - Its velocity turns toward the goal at half its turn rate (``unit_turn_rate``, l. 8624-8632), its
      heading at the full rate (``update_unit_heading``, l. 8654-8679); unlike a walker it never
      stands to turn: it runs on along its velocity.
    - Its speed (``update_current_speed_towards_waypoint``, l. 8680-8746) grows by ``ACCEL`` a frame
      up to ``TOP_SPEED`` while the velocity points at the goal or the goal is 32 px or more away (or
      far enough for the turn still to come), and shrinks by ``ACCEL`` once its halt distance reaches
      the distance left. At the goal it stops if its speed is under 192 (0.75 px a frame), and
      otherwise brakes in place.
    - It moves its speed along its velocity, or onto the goal when that is within this step
      (``set_movement_values``, l. 8775-8793).

    Ours: directions are exact (the engine's are 256ths of a turn); a unit starting from rest starts
    with its velocity along its heading (the engine's velocity kept turning while it stood); a step
    the collision rule refuses whole stops the unit (speed 0). Returns (what changed, whether it moved).
    """
    order = u[i, ORDER]
    speed = u[i, FLINGY_SPEED]
    stand = (u[i, LOCK] > 0.0 or u[i, WINDUP] > 0.0 or order == ORDER_STOP
             or (order == ORDER_ATTACK and u[i, IN_RANGE] == 1.0))
    if stand:
        if speed == 0.0:
            return 0, False
        gx, gy = u[i, DEST_X], u[i, DEST_Y]
    else:
        gx, gy = _goal(u, i, timing)
    accel = table[t, ACCEL]
    dx, dy = gx - u[i, X], gy - u[i, Y]
    dist = math.sqrt(dx * dx + dy * dy)
    if dist < 1e-9:  # at its move target
        u[i, FLINGY_SPEED] = 0.0 if speed < 192.0 else max(speed - accel, 0.0)
        if order == ORDER_MOVE and not stand:
            u[i, ORDER] = ORDER_STOP
            u[i, DEST_X], u[i, DEST_Y] = u[i, X], u[i, Y]  # arrived: a stop here slides nowhere
            return CH_ORDER, False
        return 0, False
    if speed == 0.0:
        u[i, VEL_X], u[i, VEL_Y] = u[i, HX], u[i, HY]
    ux, uy = dx / dist, dy / dist
    vx, vy, vfacing = turn_toward(u[i, VEL_X], u[i, VEL_Y], ux, uy, table[t, COS_VELOCITY_TURN],
                                  table[t, SIN_VELOCITY_TURN])
    u[i, VEL_X], u[i, VEL_Y] = vx, vy
    hx, hy, _ = turn_toward(u[i, HX], u[i, HY], ux, uy, table[t, COS_TURN], table[t, SIN_TURN])
    u[i, HX], u[i, HY] = hx, hy
    accelerate = vfacing == 1.0 or dist >= 32.0
    if not accelerate:
        # the frames the velocity still needs to turn (it turns half the turn rate a frame) times the
        # speed: accelerate if the goal is half as far again as that (l. 8721-8727)
        diff = math.acos(min(1.0, max(-1.0, vfacing))) / FULL_TURN * 256.0
        rate = table[t, TURN_RATE] / FULL_TURN * 256.0
        run = math.floor((2.0 * diff + rate - 1.0) / rate * speed / FP)
        accelerate = run * 3 // 2 <= dist
    if accelerate and halt_distance(speed, accel) >= dist * FP:
        accelerate = False
    speed = speed + accel if accelerate else speed - accel
    speed = min(max(speed, 0.0), table[t, TOP_SPEED])
    u[i, FLINGY_SPEED] = speed
    step = speed / FP
    if step >= dist:
        nx, ny = gx, gy
    else:
        nx = u[i, X] + step * vx
        ny = u[i, Y] + step * vy
    nx, ny, free = _allowed_step(u, i, nx, ny, table, t, width, height, one, c)
    if not free:
        u[i, FLINGY_SPEED] = 0.0
        return 0, False
    if nx == u[i, X] and ny == u[i, Y]:
        return 0, False
    u[i, X] = nx
    u[i, Y] = ny
    u[i, SHOT_TARGET] = -1.0  # a unit that moved starts its next attack afresh
    return CH_POS, True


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
        facing = _facing(u, i, j)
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
    Positions do not change in these ticks, so neither do ``reach`` and ``dist``; no unit regenerates.
    """
    if regenerates(table) and _regenerating(u, table):
        return 0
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


@inline_kernel
def _timer_after(timer: float, k: int) -> float:
    """An order timer after k ticks of engine_orders' ``0 -> ORDER_PROCESS_CYCLE, else - 1`` alone."""
    if k <= timer:
        return timer - k
    return float(ORDER_PROCESS_CYCLE - (k - timer - 1) % (ORDER_PROCESS_CYCLE + 1))


@inline_kernel
def _standing_plan(u, i: int, j: int, table, in_reach: bool, facing_free: float, limit: int):
    """``timing=engine``: unit i, standing for its attack on j (IN_RANGE, no attack under way), its
    heading settled, over the next ticks while nothing moves: (k, start, cooldown, timer). It follows
    engine_orders (after cool_down) tick by tick for at most ``limit`` ticks: ``start`` is whether
    its attack starts in tick k (then the window must end there), else k is the last tick before
    one it cannot foresee (an order frame finding the target out of reach: it walks in that tick),
    or ``limit``; ``cooldown`` and ``timer`` are its COOLDOWN and ORDER_TIMER after tick k's order
    (before an attack's start draws the cooldown)."""
    t = int(u[i, TYPE])
    c, timer, lock = u[i, COOLDOWN], u[i, ORDER_TIMER], u[i, LOCK]
    for step in range(1, limit + 1):
        c = c - 1.0 if c > 0.0 else c
        lock = lock - 1.0 if lock > 0.0 else lock
        if timer != 0.0:
            timer -= 1.0
            continue
        if not in_reach:
            return step - 1, False, c, timer
        timer = float(ORDER_PROCESS_CYCLE)
        if c != 0.0:
            if timer > c - 1.0:
                timer = max(c - 1.0, 0.0)
            continue
        facing = facing_free
        if lock != 0.0:
            facing = _facing(u, i, j)
        if not facing >= table[t, COS_ATTACK_ANGLE]:
            timer = 0.0
            continue
        return step, True, c, timer
    return limit, False, c, timer


@kernel
def engine_quiet_ticks(u, table, reach, limit: int, frame: int) -> int:
    """``timing=engine``'s ``quiet_ticks``: how many of the next ticks (at most ``limit``, from frame
    ``frame``) ``engine_skip_quiet_ticks`` can play at once: ticks in which timers count down and
    standing units' attacks start (in the last of them only), but no bullet lands, nobody moves or
    turns, no order changes, no attack is under way and no re-stagger comes. 0 if the next tick does
    more. Per unit: no new order pending; no flingy mover has speed; a bullet in flight stays in flight; stopped or dead: no
    attack under way; moving: locked after a shot throughout; attacking: standing for its attack
    (IN_RANGE), none under way, its heading settled, and ``_standing_plan`` foresees it; no unit
    regenerates, and no type has the zergling's order rule (``ready_orders``, which this does not foresee)."""
    if orders_on_ready(table) or (regenerates(table) and _regenerating(u, table)):
        return 0
    k = limit
    to_restagger = (RESTAGGER_FIRST - frame) % RESTAGGER_PERIOD  # ticks before the re-stagger frame's
    k = min(k, to_restagger)
    if k <= 0:
        return 0
    flingy = any_type_has(table, ACCEL)
    for i in range(u.shape[0]):
        if u[i, BULLET_TARGET] >= 0.0:
            if table[int(u[i, TYPE]), FLIGHT_FOLLOWS] > 0.0:  # a shot following its target: its landing is not foreseen
                return 0
            k = min(k, _steps_while_positive(u[i, BULLET_TIMER]) - 1)
            if k <= 0:
                return 0
        if u[i, WINDUP] != 0.0:
            return 0
        if u[i, ALIVE] == 0.0:
            continue
        if _pending_order(u, i) or (flingy and u[i, FLINGY_SPEED] != 0.0):  # (a vulture with speed runs or brakes)
            return 0
        order = u[i, ORDER]
        if order == ORDER_STOP:
            continue
        if order == ORDER_MOVE:
            k = min(k, _steps_while_positive(u[i, LOCK]) - 1)
            if k <= 0:
                return 0
            continue
        j = int(u[i, ORDER_TARGET])
        if j < 0 or u[j, ALIVE] == 0.0 or u[i, IN_RANGE] != 1.0:
            return 0
        facing = _facing_if_settled(u, i, j, table)
        if facing == -2.0:
            return 0
        steps, _, _, _ = _standing_plan(u, i, j, table, reach[i, j] == 1.0, facing, k)
        k = min(k, steps)
        if k <= 0:
            return 0
    return max(k, 0)


@kernel
def engine_skip_quiet_ticks(u, ev, table, reach, k: int, rng) -> int:
    """Play the ``k`` ticks that ``engine_quiet_ticks`` allowed: exactly what k calls of ``tick``
    with ``timing=engine`` would do (timers count down, the attacks that start in the last tick start
    in row order and draw their cooldowns, a repeated attack fires at once, the events are those of
    the last tick). Returns what changed (CH_EVENTS if a shot fired)."""
    clear_events(ev)
    changed = 0
    for i in range(u.shape[0]):
        if u[i, BULLET_TARGET] >= 0.0:
            u[i, BULLET_TIMER] -= k
        u[i, MOVE_TIMER] = _after(u[i, MOVE_TIMER], k)  # read by nothing below
        alive = u[i, ALIVE] == 1.0
        if alive and u[i, ORDER] == ORDER_ATTACK:
            j = int(u[i, ORDER_TARGET])
            facing = _facing_if_settled(u, i, j, table)
            _, start, c, timer = _standing_plan(u, i, j, table, reach[i, j] == 1.0, facing, k)  # the LOCK before
            u[i, COOLDOWN] = c
            u[i, ORDER_TIMER] = timer
            u[i, LOCK] = _after(u[i, LOCK], k)
            if start:
                changed |= _start_attack(u, ev, table, i, j, int(u[i, TYPE]), rng)
            continue
        u[i, COOLDOWN] = _after(u[i, COOLDOWN], k)
        u[i, LOCK] = _after(u[i, LOCK], k)
        if alive:
            u[i, ORDER_TIMER] = _timer_after(u[i, ORDER_TIMER], k)
    return changed


@kernel
def tick(u, ev, table, reach, dist, width: float, height: float, rng, timing: int = TIMING_FRAME,
         frame: int = 0) -> int:
    """Advance the battle one frame (1/23.81 s at Fastest), frame ``frame`` -> ``frame + 1``, with
    ``timing`` (TIMING_FRAME or TIMING_ENGINE, module docstring). Orders must be set before; the
    geometry cache must hold the current positions (``update_geometry`` after a reset or after
    placing units by hand). Returns what changed (CH_* bits); the geometry is refreshed only for
    the units that moved or died, since nothing else changes it."""
    clear_events(ev)
    if timing == TIMING_ENGINE:
        new_orders(u, table)
        restagger(u, frame)
    cool_down(u)
    if timing == TIMING_ENGINE and orders_on_ready(table):
        ready_orders(u, table)
    changed = regenerate(u, table) if regenerates(table) else 0
    changed |= land_bullets(u, ev, table)
    if timing == TIMING_ENGINE:
        changed |= engine_orders(u, ev, table, reach, rng)
    else:
        changed |= fire_weapons(u, ev, table, reach, rng)
    one, c = type_constants(u, table)  # once for the movement and the refresh
    moved, movers, n_moved = move_units(u, table, width, height, one, c, timing)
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
