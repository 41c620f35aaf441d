"""Scripted players. Each is a compiled function whose docstring is its specification.

Signature of every script: ``script(u, ev, team, table, reach, dist, mem, rng, frame)``. It reads
the battle ``u``, the geometry cache (``reach[i, j]``: i can shoot j now; ``dist[i, j]``: centre
distance) and the events ``ev`` of the frame just played, and writes orders (ORDER, ORDER_TARGET,
ORDER_X, ORDER_Y) for the living units of ``team``. ``mem`` (n_units x MEM_FIELDS) is the script's
own memory, passed explicitly and reset at the start of each game; ``rng`` is the team's own random
stream. Any script can play either side.
"""

from __future__ import annotations

import math

from starcraft_rl import registry
from starcraft_rl.registry import SCRIPTS
from starcraft_rl.sim.battle import (
    ALIVE,
    BLUE,
    BULLET_TARGET,
    COOLDOWN,
    HIT_BY,
    LOCK,
    ORDER,
    ORDER_ATTACK,
    ORDER_MOVE,
    ORDER_STOP,
    ORDER_TARGET,
    ORDER_TIMER,
    ORDER_X,
    ORDER_Y,
    RECEIVED,
    RED,
    TEAM,
    TYPE,
    X,
    Y,
)
from starcraft_rl.sim.geometry import box_distance, centre_distance
from starcraft_rl.sim.jit import inline_kernel, kernel
from starcraft_rl.sim.latency import shows_attack
from starcraft_rl.sim.rng import randint, uniform
from starcraft_rl.sim.rules import (
    ORDER_PROCESS_CYCLE,
    RESTAGGER_FIRST,
    RESTAGGER_PERIOD,
    RESTAGGER_SPREAD,
    TIMING_ENGINE,
    TIMING_FRAME,
    hit_damage,
    life,
    readies_order,
    restaggered_timer,
)
from starcraft_rl.sim.units import (
    ACQUISITION_RANGE,
    BOX_DOWN,
    BOX_LEFT,
    BOX_RIGHT,
    BOX_UP,
    SIGHT_RANGE,
)

# script memory columns (start_game zeroes them all and sets MEM_TARGET to -1); each side's script has
# a memory of its own, so two scripts never share one
MEM_TARGET = 0  # builtin scripts: current target (-1 none: attack-moving); no_overkill: the target it keeps
MEM_NEXT = 1  # random: frame of the next decision
MEM_OPT = 2  # builtin: the engine's order_process_timer
MEM_MAIN = 3  # builtin: the engine's main_order_timer
MEM_AUTO = 4  # builtin: the engine's auto_target_unit, as row + 1 (0: none, which a zeroed memory means)
MEM_GOAL_X = 5  # builtin: the point of its attack-move
MEM_GOAL_Y = 6
MEM_FOLLOW_X = 7  # builtin: where it last followed its target to (try_follow_unit's move target)
MEM_FOLLOW_Y = 8
MEM_ASSIGNED = 9  # no_overkill, in an enemy's row: damage assigned to that enemy (scratch, rebuilt every call)
MEM_GUARDING = 10  # builtin_guard: 1.0 once the unit arrived at its attack-move point and guards there
MEM_FIELDS = 11

# the scripts by their position in registry.SCRIPTS (run_script dispatches on it)
(FOCUS_FIRE, BUILTIN, ATTACK_CLOSEST, ATTACK_WEAKEST, KITER, RANDOM, LEGACY_BUILTIN, BUILTIN_NOCHASE, NO_OVERKILL,
 WEAKEST_CLOSEST, BUILTIN_GUARD) = range(11)
assert SCRIPTS[RANDOM] == "random" and SCRIPTS[BUILTIN_GUARD] == "builtin_guard" and len(SCRIPTS) == 11
# Scripts whose orders depend only on positions, who lives, the enemy's hit points and the
# geometry cache (not on any unit's orders, their own side's hit points, timers, events, the frame
# number, their memory or dice). Called again on a battle in which none of these changed, they
# write the orders they wrote last time; so a loop may skip them then, and skip frames in which
# only timers count down (rules.quiet_ticks). A script added here must keep to this. (``random`` is not pure, but
# between its decisions it does nothing at all, so the loop skips it too: random_next_decision. Of
# orders, it reads only its own units'.)
PURE_SCRIPTS = (FOCUS_FIRE, ATTACK_CLOSEST, ATTACK_WEAKEST, WEAKEST_CLOSEST)
# The engine's own unit AI: it gives no commands (it runs inside the engine), so no command latency
# applies to it (sim/latency.py); every other script plays as a program commanding through BWAPI.
ENGINE_SCRIPTS = (BUILTIN, LEGACY_BUILTIN, BUILTIN_NOCHASE, BUILTIN_GUARD)
assert tuple(SCRIPTS[k] for k in ENGINE_SCRIPTS) == registry.ENGINE_SCRIPTS

# legacy_builtin (the first version's builtin): idle and attack-moving units rescan every 15 frames
BUILTIN_SCAN_FRAMES = 15
BUILTIN_HELP_BOX = 96.0  # px: friends within this box around a damaged unit retaliate too (also builtin)

# builtin: the engine's order timers (OpenBW bwgame.h, commit 8265ec4; the order timer's constants
# are the tick's, rules.py)
MAIN_ORDER_SCAN = 15  # order_AttackMove (l. 4807-4818): main_order_timer = 15 before each scan
FOLLOW_GIVE_UP = 32.0 * 14  # try_follow_unit (l. 2666): an invisible target farther than 14 tiles
# ours: an attack-move "arrives" within one tile of its point. The engine asks for the exact point
# (unit_is_at_move_target); our collision rule jams a crowd around a point the engine's pathing would
# reach or give up on, and a unit that never arrives would never move on.
BUILTIN_ARRIVE = 32
KITE_STEP = 64.0  # px: how far a kiter backs off during its cooldown
RANDOM_INTERVAL = 24  # frames between a random unit's decisions (about one game second)
RANDOM_MOVE = 128.0  # px: radius of a random unit's move points


@inline_kernel
def attack(u, i: int, j: int) -> None:
    u[i, ORDER] = ORDER_ATTACK
    u[i, ORDER_TARGET] = j


@inline_kernel
def move(u, i: int, x: float, y: float) -> None:
    u[i, ORDER] = ORDER_MOVE
    u[i, ORDER_X] = x
    u[i, ORDER_Y] = y


@kernel
def closest_enemy(u, i: int, in_range_only: bool, reach, dist) -> int:
    """Row of the living enemy of unit i closest by centre ``xy_length`` (-1 if none), ties by row."""
    best, best_d = -1, 1e18
    for j in range(u.shape[0]):
        if u[j, ALIVE] == 0.0 or u[j, TEAM] == u[i, TEAM]:
            continue
        if in_range_only and reach[i, j] == 0.0:
            continue
        if dist[i, j] < best_d:
            best, best_d = j, dist[i, j]
    return best


@inline_kernel
def closest_enemies(u, i: int, reach, dist):
    """(closest_enemy in weapon range, closest_enemy over all) of unit i, in one pass: the same rows
    as the two calls."""
    best_in, d_in, best, d_all = -1, 1e18, -1, 1e18
    for j in range(u.shape[0]):
        if u[j, ALIVE] == 0.0 or u[j, TEAM] == u[i, TEAM]:
            continue
        d = dist[i, j]
        if d < d_all:
            best, d_all = j, d
        if reach[i, j] != 0.0 and d < d_in:
            best_in, d_in = j, d
    return best_in, best


@inline_kernel
def living_centroid(u, team: int):
    """(mean x, mean y, count) of ``team``'s living units, summed in row order; (0, 0, 0) if none."""
    cx, cy, n = 0.0, 0.0, 0
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 1.0 and u[i, TEAM] == team:
            cx += u[i, X]
            cy += u[i, Y]
            n += 1
    if n == 0:
        return 0.0, 0.0, 0
    return cx / n, cy / n, n


@inline_kernel
def focus_fire(u, ev, team, table, reach, dist, mem, rng, frame) -> None:
    """Every unit shoots the same enemy: the one with the fewest hit points (and shields: ``life``)
    among those that any of our units can reach (in weapon range now), ties broken by centre
    distance to our centroid, then by row. With no enemy in reach, every unit walks toward
    (attacks) the enemy closest to itself."""
    cx, cy, n = living_centroid(u, team)
    if n == 0:
        return
    best, best_hp, best_d = -1, 1e18, 1e18
    for j in range(u.shape[0]):
        if u[j, ALIVE] == 0.0 or u[j, TEAM] == team or life(u, j) > best_hp:
            continue  # (more hit points than the best so far: never chosen, so not measured)
        reachable = False
        for i in range(u.shape[0]):
            if reach[i, j] == 1.0 and u[i, TEAM] == team:
                reachable = True
                break
        if not reachable:
            continue
        d = float(centre_distance(cx, cy, u[j, X], u[j, Y]))
        if life(u, j) < best_hp or (life(u, j) == best_hp and d < best_d):
            best, best_hp, best_d = j, life(u, j), d
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 0.0 or u[i, TEAM] != team:
            continue
        if best >= 0:
            attack(u, i, best)
        else:
            j = closest_enemy(u, i, False, reach, dist)
            if j >= 0:
                attack(u, i, j)


@inline_kernel
def closest_target(u, i: int, reach, dist) -> int:
    """attack_closest's target for unit i: the closest enemy in weapon range, else the closest
    enemy (-1: none)."""
    j, k = closest_enemies(u, i, reach, dist)
    return j if j >= 0 else k


@inline_kernel
def attack_closest(u, ev, team, table, reach, dist, mem, rng, frame) -> None:
    """Each unit attacks the closest enemy in weapon range (centre distance); with none in range,
    it walks toward (attacks) the closest enemy."""
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 0.0 or u[i, TEAM] != team:
            continue
        j = closest_target(u, i, reach, dist)
        if j >= 0:
            attack(u, i, j)


@inline_kernel
def repeats_orders(script: int, u, team: int, reach, dist, cmd) -> bool:
    """Whether a call of pure ``script`` now would give every living unit of ``team`` the order it
    already shows (latency.shows_attack), so that the call, and the view and commit of its
    commands around it, would change nothing and may be skipped. Known for attack_closest (each
    unit's choice is ``closest_target``, found without writing an order); False for the others
    (not known: call them)."""
    if script != ATTACK_CLOSEST:
        return False
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 0.0 or u[i, TEAM] != team:
            continue
        j = closest_target(u, i, reach, dist)
        if j >= 0 and not shows_attack(u, cmd, i, j):
            return False
    return True


@inline_kernel
def attack_weakest(u, ev, team, table, reach, dist, mem, rng, frame) -> None:
    """Each unit attacks the enemy in weapon range with the fewest hit points and shields (``life``;
    ties: closest, then row); with none in range, it walks toward (attacks) the closest enemy. No
    coordination."""
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 0.0 or u[i, TEAM] != team:
            continue
        best, best_hp, best_d = -1, 1e18, 1e18
        for j in range(u.shape[0]):
            if u[j, ALIVE] == 0.0 or u[j, TEAM] == team or reach[i, j] == 0.0:
                continue
            d = dist[i, j]
            if life(u, j) < best_hp or (life(u, j) == best_hp and d < best_d):
                best, best_hp, best_d = j, life(u, j), d
        if best < 0:
            best = closest_enemy(u, i, False, reach, dist)
        if best >= 0:
            attack(u, i, best)


@inline_kernel
def kiter(u, ev, team, table, reach, dist, mem, rng, frame) -> None:
    """Each unit shoots the closest enemy in range when its weapon is ready (or a shot is under way);
    during every cooldown it backs away from the closest enemy, ``KITE_STEP`` px along the line
    from that enemy to itself. With no enemy in range it walks toward the closest."""
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 0.0 or u[i, TEAM] != team:
            continue
        j, k = closest_enemies(u, i, reach, dist)
        if j < 0:
            if k >= 0:
                attack(u, i, k)
            continue
        if u[i, COOLDOWN] == 0.0 or u[i, LOCK] > 0.0:
            attack(u, i, j)  # ready, winding up, or locked after the shot
            continue
        dx, dy = u[i, X] - u[j, X], u[i, Y] - u[j, Y]
        d = math.sqrt(dx * dx + dy * dy) + 1e-9
        move(u, i, u[i, X] + KITE_STEP * dx / d, u[i, Y] + KITE_STEP * dy / d)


@inline_kernel
def random_player(u, ev, team, table, reach, dist, mem, rng, frame) -> None:
    """Every ``RANDOM_INTERVAL`` frames (offset by row), each unit picks uniformly among: attack each
    living enemy, or move to a uniform random point within ``RANDOM_MOVE`` px. A unit whose target
    died picks again at once. The baseline a learner must beat."""
    n_enemy = 0
    for j in range(u.shape[0]):
        if u[j, ALIVE] == 1.0 and u[j, TEAM] != team:
            n_enemy += 1
    if n_enemy == 0:
        return
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 0.0 or u[i, TEAM] != team:
            continue
        lost = u[i, ORDER] == ORDER_STOP or (
            u[i, ORDER] == ORDER_ATTACK and u[int(u[i, ORDER_TARGET]), ALIVE] == 0.0
        )
        if frame < mem[i, MEM_NEXT] and not lost:
            continue
        mem[i, MEM_NEXT] = frame + RANDOM_INTERVAL
        k = randint(rng, n_enemy + 1)
        if k == n_enemy:
            a = uniform(rng) * 2.0 * math.pi
            r = uniform(rng) * RANDOM_MOVE
            move(u, i, u[i, X] + r * math.cos(a), u[i, Y] + r * math.sin(a))
            continue
        for j in range(u.shape[0]):
            if u[j, ALIVE] == 1.0 and u[j, TEAM] != team:
                if k == 0:
                    attack(u, i, j)
                    break
                k -= 1


@kernel
def random_next_decision(u, team: int, mem) -> int:
    """The first frame at which ``random_player``, just called, will act again unless one of its
    units first loses its order (stopped, or its target died): the earliest decision frame of its
    living units (a large number if none lives). Until then a call does nothing (no orders, no
    draws), so a loop may skip it while no order changes and nobody dies (sim/game.py)."""
    due = 1 << 40
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 1.0 and u[i, TEAM] == team:
            due = min(due, int(mem[i, MEM_NEXT]))
    return due


@kernel
def legacy_builtin(u, ev, team, table, reach, dist, mem, rng, frame) -> None:
    """The first published version's ``builtin``, kept unchanged so that runs made against it stay
    reproducible (it does not chase: see ``builtin``). The game's own unit AI for units given an
    attack-move toward the enemy, as first read (OpenBW ``order_AttackMove``, ``find_acquire_target``,
    ``on_hit_change_target``):

    - Each unit attack-moves toward the centroid of the living enemies.
    - Target choice: every ``BUILTIN_SCAN_FRAMES`` frames (staggered by row), a unit without a target
      takes the closest enemy (centre distance) within its acquisition range (box distance).
    - Sticky: a target is kept while it lives and stays within weapon range; once lost, the unit
      switches to the closest enemy within acquisition range, or walks on.
    - Retaliation: a unit hit this frame that has no valid target in range takes its attacker, and so
      does every friend within a ``BUILTIN_HELP_BOX`` px box around it with no valid target in range.
    Departure: orders take effect at once (the engine runs orders every 9 frames) and every marine is
    one priority class, so no priority ordering is needed.
    """
    n = u.shape[0]
    # retaliation, from the hits of the frame just played
    for v in range(n):
        if u[v, TEAM] != team or ev[v, RECEIVED] <= 0.0 or ev[v, HIT_BY] < 0.0:
            continue
        a = int(ev[v, HIT_BY])
        if u[a, ALIVE] == 0.0:
            continue
        for f in range(n):
            if u[f, ALIVE] == 0.0 or u[f, TEAM] != team:
                continue
            if f != v and (abs(u[f, X] - u[v, X]) > BUILTIN_HELP_BOX or abs(u[f, Y] - u[v, Y]) > BUILTIN_HELP_BOX):
                continue
            t = int(mem[f, MEM_TARGET])
            if t >= 0 and u[t, ALIVE] == 1.0 and reach[f, t] == 1.0:
                continue
            mem[f, MEM_TARGET] = a
    cx, cy, m = living_centroid(u, RED if team == BLUE else BLUE)  # the enemies'
    if m == 0:
        return
    k = -1  # index within the team: staggers the rescans the same way for both sides
    for i in range(n):
        if u[i, TEAM] != team:
            continue
        k += 1
        if u[i, ALIVE] == 0.0:
            continue
        ti = int(u[i, TYPE])
        acq = table[ti, ACQUISITION_RANGE]
        t = int(mem[i, MEM_TARGET])
        if t >= 0:  # noqa: SIM102 -- one test per line: is there a target, is it lost
            if u[t, ALIVE] == 0.0 or (
                reach[i, t] == 0.0
                # a retaliation target out of range is chased while it is within acquisition range
                and box_distance(u[i, X], u[i, Y], u[t, X], u[t, Y], table, ti, int(u[t, TYPE])) > acq
            ):
                t = -1
        lost = t < 0 and mem[i, MEM_TARGET] >= 0
        if t < 0 and (lost or (frame + k) % BUILTIN_SCAN_FRAMES == 0):
            best, best_d = -1, 1e18
            for j in range(n):
                if u[j, ALIVE] == 0.0 or u[j, TEAM] == team:
                    continue
                if box_distance(u[i, X], u[i, Y], u[j, X], u[j, Y], table, ti, int(u[j, TYPE])) > acq:
                    continue
                if dist[i, j] < best_d:
                    best, best_d = j, dist[i, j]
            t = best
        mem[i, MEM_TARGET] = t
        if t >= 0:
            attack(u, i, t)
        else:
            move(u, i, cx, cy)


@inline_kernel
def _acquire(u, i: int, team: int, table, dist) -> int:
    """OpenBW ``find_acquire_target`` (bwgame.h l. 1893): the living enemy closest to unit i by
    centre ``xy_length`` among those within its acquisition range (box distance, ``units_distance``
    <= acquisition range, each type's own: sim/units.py; no playable type has a minimum range);
    every enemy is in the first priority class (``unit_target_attack_priority``, l. 1841: a target
    that can attack the unit is class 0, and every playable type, marine, firebat, vulture,
    zergling, hydralisk, zealot and dragoon, can attack every other on the ground). Ties by row (the engine: the unit finder's
    order). -1 if none."""
    ti = int(u[i, TYPE])
    acq = table[ti, ACQUISITION_RANGE]
    best, best_d = -1, 1e18
    for j in range(u.shape[0]):
        if u[j, ALIVE] == 0.0 or u[j, TEAM] == team:
            continue
        if box_distance(u[i, X], u[i, Y], u[j, X], u[j, Y], table, ti, int(u[j, TYPE])) > acq:
            continue
        if dist[i, j] < best_d:
            best, best_d = j, dist[i, j]
    return best


@inline_kernel
def _should_change(u, i: int, auto: int, a: int, reach) -> bool:
    """OpenBW ``on_hit_should_change_target`` (l. 13516) for unit i, whose auto target is ``auto``
    (-1 none), hit by ``a``: yes if it has none, or its auto target can no longer be attacked
    (dead), or ``a`` is within weapon range and the auto target is not."""
    if auto == a:
        return False
    if auto < 0 or u[auto, ALIVE] == 0.0:
        return True
    return reach[i, a] == 1.0 and reach[i, auto] == 0.0


@inline_kernel
def _visible(u, team: int, j: int, table, dist) -> bool:
    """Whether enemy j is visible to ``team`` (``unit_target_is_visible``, l. 1461: the player's
    vision): here, within the sight range (centre distance) of one of its living units. (The
    engine's vision is by tiles and sees over nothing here: the arena has no terrain.)"""
    for k in range(u.shape[0]):
        if u[k, ALIVE] == 1.0 and u[k, TEAM] == team and dist[k, j] <= table[int(u[k, TYPE]), SIGHT_RANGE]:
            return True
    return False


@inline_kernel
def _lost(u, i: int, t: int, team: int, table, dist) -> bool:
    """try_follow_unit's (l. 2666) test for no longer following target t: invisible to the team and
    farther than ``FOLLOW_GIVE_UP`` (``unit_target_in_range``: box distance)."""
    if _visible(u, team, t, table, dist):
        return False
    return box_distance(u[i, X], u[i, Y], u[t, X], u[t, Y], table, int(u[i, TYPE]), int(u[t, TYPE])) > FOLLOW_GIVE_UP


@inline_kernel
def _order_frame(u, i: int, frame: int, table) -> bool:
    """``timing=engine``: whether unit i's order runs in this frame's tick (rules.engine_orders):
    its order timer is 0, or this is a re-stagger frame that gives it 0 (rules.restagger), or its
    type runs its order whenever its weapon is ready and the tick's countdown leaves the weapon
    ready (the zergling: rules.ready_orders, after rules.cool_down). (A new order also runs at
    once; the callers take that into account.)"""
    c = u[i, COOLDOWN]
    if readies_order(u, table, i, c - 1.0 if c > 0.0 else c):  # after the tick's rules.cool_down
        return True
    if frame % RESTAGGER_PERIOD == RESTAGGER_FIRST:
        return restaggered_timer(u, i) == 0.0
    return u[i, ORDER_TIMER] == 0.0


@inline_kernel
def _engine_ai(u, ev, team, table, reach, dist, mem, frame, chase: bool, guard: bool, timing: int) -> None:
    """``builtin`` (``chase``), ``builtin_nochase`` and ``builtin_guard`` (``guard``): see builtin's
    docstring."""
    engine = timing == TIMING_ENGINE
    n = u.shape[0]
    if frame == 0:  # the attack-move point, given once at the start (as a map trigger would)
        cx, cy, m = living_centroid(u, RED if team == BLUE else BLUE)  # the enemies'
        for i in range(n):
            if u[i, TEAM] == team and m > 0:
                mem[i, MEM_GOAL_X] = cx
                mem[i, MEM_GOAL_Y] = cy
    # update_units: re-staggering of every unit's order_process_timer. Ours: counted over the team's
    # own living units in row order; the engine counts over its one list of both players' units, an
    # order that would give one side the later order frames (mirrored starts would not be even)
    if not engine and frame % RESTAGGER_PERIOD == RESTAGGER_FIRST:
        v = 0
        for i in range(n):
            if u[i, ALIVE] == 1.0 and u[i, TEAM] == team:
                mem[i, MEM_OPT] = v
                v = (v + 1) % RESTAGGER_SPREAD
    # on_unit_damage (l. 13601): hits of the frame just played set auto targets
    for h in range(n):
        # (a hit that kills still alerts the friends: unit_deal_damage calls on_unit_damage first)
        if u[h, TEAM] != team or ev[h, RECEIVED] <= 0.0 or ev[h, HIT_BY] < 0.0:
            continue
        a = int(ev[h, HIT_BY])
        if u[a, ALIVE] == 0.0:
            continue  # ours: a shooter that died is no target
        for f in range(n):
            if u[f, ALIVE] == 0.0 or u[f, TEAM] != team:
                continue
            if f != h:  # on_hit_aoe_change_target: friends whose box meets the 96 px box around it
                tf = int(u[f, TYPE])
                if (u[f, X] - table[tf, BOX_LEFT] >= u[h, X] + BUILTIN_HELP_BOX
                        or u[f, X] + table[tf, BOX_RIGHT] < u[h, X] - BUILTIN_HELP_BOX
                        or u[f, Y] - table[tf, BOX_UP] >= u[h, Y] + BUILTIN_HELP_BOX
                        or u[f, Y] + table[tf, BOX_DOWN] < u[h, Y] - BUILTIN_HELP_BOX):
                    continue
            if _should_change(u, f, int(mem[f, MEM_AUTO]) - 1, a, reach):
                mem[f, MEM_AUTO] = a + 1
    for i in range(n):
        if u[i, TEAM] != team or u[i, ALIVE] == 0.0:
            continue
        # update_unit_values (l. 1210): the main order timer counts down before the order runs
        if mem[i, MEM_MAIN] > 0.0:
            mem[i, MEM_MAIN] -= 1.0
        t = int(mem[i, MEM_TARGET])
        auto = int(mem[i, MEM_AUTO]) - 1
        if auto >= 0 and u[auto, ALIVE] == 0.0:
            auto = -1
            mem[i, MEM_AUTO] = 0.0
        if engine:  # the tick's order timer (rules.engine_orders) decides, and counts it down
            run = _order_frame(u, i, frame, table)
        else:  # execute_main_order, on a timer of our own (timing=frame)
            run = mem[i, MEM_OPT] == 0.0
            mem[i, MEM_OPT] = ORDER_PROCESS_CYCLE if run else mem[i, MEM_OPT] - 1.0
        if not run:  # execute_main_order: not this unit's frame
            pass
        else:
            if t < 0:  # order_AttackMove
                if auto >= 0:  # attack_move_movement: take the attacker at once
                    t = auto
                    mem[i, MEM_AUTO] = 0.0
                    mem[i, MEM_OPT] = 0.0  # activate_next_order: the attack runs next frame
                elif mem[i, MEM_MAIN] == 0.0:
                    mem[i, MEM_MAIN] = MAIN_ORDER_SCAN
                    gx, gy = mem[i, MEM_GOAL_X], mem[i, MEM_GOAL_Y]
                    arrived = mem[i, MEM_GUARDING] == 1.0 or centre_distance(u[i, X], u[i, Y], gx, gy) <= BUILTIN_ARRIVE
                    if guard and arrived:  # order_done -> guard; order_PlayerGuard's scan (l. 4236-4249)
                        mem[i, MEM_GUARDING] = 1.0
                        t = _acquire(u, i, team, table, dist)
                        if t >= 0:
                            mem[i, MEM_OPT] = 0.0
                    elif not arrived:
                        t = _acquire(u, i, team, table, dist)  # attack_move_acquire_target
                        if t >= 0:
                            mem[i, MEM_OPT] = 0.0
                    else:  # arrived with nothing to fight (ours): on toward the nearest enemy
                        k = closest_enemy(u, i, False, reach, dist)
                        if k >= 0:
                            mem[i, MEM_GOAL_X] = u[k, X]
                            mem[i, MEM_GOAL_Y] = u[k, Y]
            else:  # order_AttackUnit
                # attack_unit_reacquire_target: a target in weapon range is kept; one out of range
                # (class 1) gives way to an attacker in range or to anyone within acquisition range
                prio = 2
                if u[t, ALIVE] == 0.0 or (not chase and reach[i, t] == 0.0):
                    t = -1
                elif reach[i, t] == 1.0:
                    prio = 0
                else:
                    prio = 1
                if prio != 0:
                    if auto >= 0:
                        pa = 0 if reach[i, auto] == 1.0 else 1
                        if pa < prio:
                            t, prio = auto, pa
                    if prio != 0:
                        k = _acquire(u, i, team, table, dist)
                        if k >= 0:
                            t, prio = k, 0
                if t < 0:  # attack_unit_move_in_range: nothing to attack: order_done, attack-move again
                    mem[i, MEM_OPT] = 0.0
                elif reach[i, t] == 0.0:  # unit_target_out_of_max_range: try_follow_unit
                    if _lost(u, i, t, team, table, dist):
                        if u[i, X] == mem[i, MEM_FOLLOW_X] and u[i, Y] == mem[i, MEM_FOLLOW_Y]:
                            t = -1  # at its last follow point: order_done
                            mem[i, MEM_OPT] = 0.0
                        # else: on to the last follow point (the move target stands)
                    else:
                        mem[i, MEM_FOLLOW_X] = u[t, X]  # move_to_target
                        mem[i, MEM_FOLLOW_Y] = u[t, Y]
                else:  # in range: attack_unit_fire_weapon runs its order again when the weapon is ready
                    cd = int(u[i, COOLDOWN]) - 1  # the cooldown once this frame's tick counted it down
                    if cd > 0 and mem[i, MEM_OPT] > cd - 1:
                        mem[i, MEM_OPT] = cd - 1
        mem[i, MEM_TARGET] = t
        if t < 0 and mem[i, MEM_GUARDING] == 1.0:
            u[i, ORDER] = ORDER_STOP  # guarding where it arrived
        elif t < 0:
            move(u, i, mem[i, MEM_GOAL_X], mem[i, MEM_GOAL_Y])
        elif u[t, ALIVE] == 1.0 and reach[i, t] == 0.0 and _lost(u, i, t, team, table, dist):
            move(u, i, mem[i, MEM_FOLLOW_X], mem[i, MEM_FOLLOW_Y])  # lost from sight: to where it was
        elif engine and u[t, ALIVE] == 0.0:
            # its target died (the tick stopped it): it stands until its next order frame; an attack
            # on the dead unit written again would be a new order every frame (rules.new_orders),
            # and the order frame would never come
            u[i, ORDER] = ORDER_STOP
        else:
            attack(u, i, t)


@kernel
def builtin(u, ev, team, table, reach, dist, mem, rng, frame, timing: int = TIMING_FRAME) -> None:
    """The game's own unit AI for units given one attack-move at the start, as OpenBW plays it
    (bwgame.h at commit 8265ec4; function names and lines cited). It writes its orders directly (no
    command latency). Per unit, in each call (one engine frame), in the engine's order:

    - Attack-move point (``order_AttackMove``, l. 4807): the enemy team's start centre (the centroid
      of the enemy's positions at frame 0, as a map trigger would give it). Ours: arriving there
      (within ``BUILTIN_ARRIVE`` px) with nothing to fight, it attack-moves on to where the nearest
      enemy is then (the engine would go idle, ``order_done``).
    - Timers: ``main_order_timer`` counts down first (``update_unit_values``, l. 1210). Orders run
      only when ``order_process_timer`` is 0; it then restarts at ``ORDER_PROCESS_CYCLE`` (8), so
      every 9th frame (``execute_main_order``, l. 7758); else it counts down. All units start at 0
      (``initialize_unit``); at frame ``RESTAGGER_FIRST`` (9) and every ``RESTAGGER_PERIOD`` (150)
      frames after, the units' timers are set to 0, 1, ..., 7, 0, ... (``update_units``, l. 12879;
      ours: over the team's living units in row order, the engine's over its list of all units). A new order (target taken or dropped) runs
      on the next frame (``activate_next_order``, l. 16904: timer 0). A unit in weapon range whose
      weapon is cooling down runs its order again when the weapon is ready (``attack_unit_fire_weapon``,
      l. 2871: timer at most cooldown - 1; the cooldown as this frame's tick leaves it).
    - Attack-moving, at an order frame (``attack_move_movement``, l. 2708): an auto target (an
      attacker, below) is attacked at once. Otherwise, when ``main_order_timer`` is 0, it is set to
      ``MAIN_ORDER_SCAN`` (15) and the unit takes ``find_acquire_target`` (``_acquire``: the closest
      enemy within acquisition range), if any (``attack_move_acquire_target``, l. 2729). Scans thus
      fall every 18 frames (15 rounded up to the 9-frame cycle).
    - Attacking, at an order frame (``attack_unit_reacquire_target``, l. 2743): a target in weapon
      range is kept. A living target out of range is kept too (class 1) unless an auto target in
      range, or an enemy within acquisition range (``find_acquire_target``), is there (class 0)
      to take instead. A dead target is dropped for the auto target (in range or not), else the
      closest within acquisition range, else the unit attack-moves again. (No halt distance:
      our units do not decelerate, so ``unit_target_in_weapon_movement_range`` is weapon range.)
    - Following (``attack_unit_move_in_range``, l. 2785; ``try_follow_unit``, l. 2666): a kept
      target out of range is chased (our attack order walks toward it). Only a target invisible to
      the team (``_visible``) and more than ``FOLLOW_GIVE_UP`` (14 tiles) away is not followed: the
      unit walks to where it last followed it and, there, drops it.
    - Retaliation (``on_unit_damage``, l. 13601; ``on_hit_should_change_target``, l. 13516;
      ``on_hit_change_target``, ``on_hit_aoe_change_target``): a unit hit in the frame just played,
      and every friend whose box meets the ``BUILTIN_HELP_BOX`` (96) px box around it, takes the
      shooter as its auto target if it has none, its auto target is dead, or the shooter is in
      weapon range and the auto target is not. The auto target is used as above.

    Order frames: with ``timing=engine`` (the default) the unit's order frames are the tick's
    (rules.engine_orders: the tick's order timer, its re-stagger over all units, its clamp to the
    weapon's cooldown); the tick also decides when the attack starts and fires and where a chase
    walks. Ours: a target taken or changed is a new order that the tick runs in this very frame
    (the engine: on the next frame). With ``timing=frame`` (run formats 1 and 2) the timers above
    are the script's own (re-staggered over the team's units alone), the weapons rule fires on any
    frame, and between order frames the attack order walks toward the target's current position.
    A unit whose target died stands until its next order frame (the rules stop it).
    """
    _engine_ai(u, ev, team, table, reach, dist, mem, frame, True, False, timing)


@kernel
def builtin_nochase(u, ev, team, table, reach, dist, mem, rng, frame, timing: int = TIMING_FRAME) -> None:
    """``builtin`` except that at an order frame a target out of weapon range is dropped (as
    ``legacy_builtin`` did), not kept and followed: for the ablation of chasing."""
    _engine_ai(u, ev, team, table, reach, dist, mem, frame, False, False, timing)


@kernel
def builtin_guard(u, ev, team, table, reach, dist, mem, rng, frame, timing: int = TIMING_FRAME) -> None:
    """``builtin`` except at its attack-move point, where it does what the engine does: with nothing
    to fight the attack-move is done (``order_AttackMove``, l. 4807-4818: at its move target,
    ``order_done``, l. 1962-1967) and the unit guards (``order_PlayerGuard``, l. 4236-4249): it stands,
    scans for the closest enemy within acquisition range when ``main_order_timer`` is 0 (then 15
    again: every 18 frames), and answers an attacker (its auto target) at its next order frame;
    when what it attacked is gone it guards again where it stands. For the ablations.

    Why it is not the default: our collision rule jams a crowd short of the point where the
    engine's pathing would get through (``BUILTIN_ARRIVE``), and a side of guards that never sees
    the enemy (a learner that keeps away) would wait out the time limit: every such game a draw.
    Ours walks on to the nearest enemy instead. Ours: the first scan is not delayed by
    ``order_Guard``'s random ``lcg_rand(29, 0, 15)`` (l. 4231-4234)."""
    _engine_ai(u, ev, team, table, reach, dist, mem, frame, True, True, timing)


@kernel
def no_overkill(u, ev, team, table, reach, dist, mem, rng, frame) -> None:
    """No overkill (SparCraft ``Player_NOKDPS``, with TorchCraft's "no change" of ``defnok_nc``,
    Usunier et al. 2016's ``nok_nc``): each unit attacks the enemy in weapon range with the fewest
    hit points left once the damage already assigned to it is taken off, among those that damage
    does not kill; it keeps that target while the target lives.

    Damage assigned to an enemy j, rebuilt at every call (``mem[j, MEM_ASSIGNED]``), one shot's
    damage (rules.hit_damage) for each of:
    - a bullet of ours in flight at j (BULLET_TARGET; it lands even if its shooter has died);
    - a living unit of ours keeping j (its next shot, or the attack under way at j, WINDUP:
      a unit winds up only on the target it keeps, so the two are one shot);
    - a unit of ours that chose j earlier in this call.
    The keepers are counted first, then the units without a target choose in row order, each
    seeing what the earlier ones chose (SparCraft's ``hpRemaining``). Choice: least ``HP -
    assigned`` among enemies in reach with ``HP > assigned``, ties by centre distance, then row
    (``life``: shields counted as hit points; SparCraft ranks by ``dpf / hpRemaining``, the same
    order for one unit type; TorchCraft's
    ``defnok`` ranks by hit points before the assigned damage).
    With no such enemy: a unit with an enemy in reach (every one already covered) stands
    (ORDER_STOP: SparCraft's reload move, waiting out the shots assigned); one with no enemy in
    reach walks toward (attacks) the closest enemy, without keeping it or counting its damage.
    Not pure: it remembers its targets and reads the bullets in flight.
    """
    n = u.shape[0]
    for j in range(n):
        mem[j, MEM_ASSIGNED] = 0.0
    for k in range(n):
        if u[k, TEAM] == team and u[k, BULLET_TARGET] >= 0.0:
            j = int(u[k, BULLET_TARGET])
            mem[j, MEM_ASSIGNED] += hit_damage(table, int(u[k, TYPE]), int(u[j, TYPE]))
    for i in range(n):  # the keepers
        if u[i, ALIVE] == 0.0 or u[i, TEAM] != team:
            continue
        t = int(mem[i, MEM_TARGET])
        if t >= 0 and u[t, ALIVE] == 0.0:
            mem[i, MEM_TARGET] = -1.0
        elif t >= 0:
            mem[t, MEM_ASSIGNED] += hit_damage(table, int(u[i, TYPE]), int(u[t, TYPE]))
            attack(u, i, t)
    for i in range(n):  # the others choose, in row order
        if u[i, ALIVE] == 0.0 or u[i, TEAM] != team or mem[i, MEM_TARGET] >= 0.0:
            continue
        best, best_left, best_d = -1, 1e18, 1e18
        in_reach = False
        for j in range(n):
            if u[j, ALIVE] == 0.0 or u[j, TEAM] == team or reach[i, j] == 0.0:
                continue
            in_reach = True
            left = life(u, j) - mem[j, MEM_ASSIGNED]
            if left <= 0.0:
                continue
            if left < best_left or (left == best_left and dist[i, j] < best_d):
                best, best_left, best_d = j, left, dist[i, j]
        if best >= 0:
            mem[i, MEM_TARGET] = best
            mem[best, MEM_ASSIGNED] += hit_damage(table, int(u[i, TYPE]), int(u[best, TYPE]))
            attack(u, i, best)
        elif in_reach:
            u[i, ORDER] = ORDER_STOP
        else:
            j = closest_enemy(u, i, False, reach, dist)
            if j >= 0:
                attack(u, i, j)


@inline_kernel
def weakest_closest(u, ev, team, table, reach, dist, mem, rng, frame) -> None:
    """Weakest-closest (TorchCraft ``wc``, ``get_weakest_and_closest`` in
    examples/lua/targeting_heuristics.lua; Usunier et al. 2016): every unit attacks the same enemy,
    the one with the fewest hit points (and shields, ``life``), ties broken by centre distance to our
    centroid, then by row.
    No restriction to reach: units out of range walk toward it. (Focus fire without its reach
    condition. TorchCraft measures the tie's distance with its own ``utils.distance`` and does not
    reset it when a weaker enemy turns up, and its players give orders every 9 frames; we use the
    engine's centre ``xy_length`` and order every frame.) Pure."""
    cx, cy, n = living_centroid(u, team)
    if n == 0:
        return
    best, best_hp, best_d = -1, 1e18, 1e18
    for j in range(u.shape[0]):
        if u[j, ALIVE] == 0.0 or u[j, TEAM] == team or life(u, j) > best_hp:
            continue
        d = float(centre_distance(cx, cy, u[j, X], u[j, Y]))
        if life(u, j) < best_hp or d < best_d:
            best, best_hp, best_d = j, life(u, j), d
    if best < 0:
        return
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 1.0 and u[i, TEAM] == team:
            attack(u, i, best)


@kernel
def run_script(script: int, u, ev, team, table, reach, dist, mem, rng, frame, timing: int = TIMING_FRAME) -> None:
    """Dispatch to a script by its index in ``SCRIPTS``.

    The small scripts are inlined here (``inline_kernel``); the engine's AI and no_overkill are
    called. A call passes each of its seven arrays as seven to nine machine words, and a pure
    script's inputs change in nearly every frame in which someone moved; what inlining gained is in
    docs/speed.md (2026-12-21)."""
    if script == FOCUS_FIRE:
        focus_fire(u, ev, team, table, reach, dist, mem, rng, frame)
    elif script == BUILTIN:
        builtin(u, ev, team, table, reach, dist, mem, rng, frame, timing)
    elif script == ATTACK_CLOSEST:
        attack_closest(u, ev, team, table, reach, dist, mem, rng, frame)
    elif script == ATTACK_WEAKEST:
        attack_weakest(u, ev, team, table, reach, dist, mem, rng, frame)
    elif script == KITER:
        kiter(u, ev, team, table, reach, dist, mem, rng, frame)
    elif script == RANDOM:
        random_player(u, ev, team, table, reach, dist, mem, rng, frame)
    elif script == NO_OVERKILL:
        no_overkill(u, ev, team, table, reach, dist, mem, rng, frame)
    elif script == WEAKEST_CLOSEST:
        weakest_closest(u, ev, team, table, reach, dist, mem, rng, frame)
    elif script == LEGACY_BUILTIN:
        legacy_builtin(u, ev, team, table, reach, dist, mem, rng, frame)
    elif script == BUILTIN_NOCHASE:
        builtin_nochase(u, ev, team, table, reach, dist, mem, rng, frame, timing)
    elif script == BUILTIN_GUARD:
        builtin_guard(u, ev, team, table, reach, dist, mem, rng, frame, timing)


@inline_kernel
def is_pure(script: int) -> bool:
    """Whether ``script`` is one of PURE_SCRIPTS."""
    return script == FOCUS_FIRE or script == ATTACK_CLOSEST or script == ATTACK_WEAKEST or script == WEAKEST_CLOSEST


@inline_kernel
def is_engine(script: int) -> bool:
    """Whether ``script`` is one of ENGINE_SCRIPTS (no command latency)."""
    return script == BUILTIN or script == LEGACY_BUILTIN or script == BUILTIN_NOCHASE


def script_index(name: str) -> int:
    return SCRIPTS.index(name)
