"""Would named, typed per-unit arrays (SMAX's layout) make the movement rule faster? Measured both ways.

``python -m benchmarks.run layout_ab`` (opt-in: it measures a layout that is not the package's).

sim/battle.py keeps a battle as one float64 matrix ``u[unit, FIELD]``: integer fields (team, type,
order, target, timers) are exact floats, and every rule takes the one array. SMAX keeps named
per-unit arrays of their own types. This module writes ``rules.move_units`` (with its collision
test ``_free_at``, ``pair_of`` and ``one_type``), the costliest step of the tick
(benchmarks/tick.py), a second time on named arrays: ``Units``, float64 x, y, hx, hy, order_x,
order_y; int64 type, order, order_target, lock, shot_target; bool alive and in_range. The rule's
arithmetic and branches are the same, line for line; only the loads and stores differ.

- States: those of benchmarks/tick.py, GAMES duel games (3v3, ``random`` against ``attack_closest``,
  ``latency=2``) played every frame in full (``tick.capture``), each tick's state carried through
  the tick's steps before movement (``clear_events``, ``cool_down``, ``land_bullets``,
  ``fire_weapons``), so that each state is the one ``move_units`` meets in the game.
- Check: every state's result (the whole battle matrix, what changed, the movers' mask and count)
  is the same both ways; a difference raises.
- Timing: each version plays every state once, in game order, with the cycle counter
  (benchmarks/tick.py's ``_cycles``) around the rule alone (the copy of the state is outside),
  the two versions alternating, PASSES passes each; the least disturbed pass of each counts.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit

from benchmarks.tick import MAX_STATES, X86_64, _cycles, capture, tick_states
from starcraft_rl.sim.battle import (
    ALIVE,
    HX,
    HY,
    IN_RANGE,
    LOCK,
    ORDER,
    ORDER_ATTACK,
    ORDER_MOVE,
    ORDER_STOP,
    ORDER_TARGET,
    ORDER_X,
    ORDER_Y,
    SHOT_TARGET,
    TYPE,
    X,
    Y,
)
from starcraft_rl.sim.geometry import MASK_ROWS, boxes_overlap_at, pair_constants, turn_toward, type_constants
from starcraft_rl.sim.rules import (
    CH_ORDER,
    CH_POS,
    clear_events,
    cool_down,
    fire_weapons,
    land_bullets,
    move_units,
)
from starcraft_rl.sim.scenarios import SC_HEIGHT, SC_N_BLUE, SC_N_RED, SC_WIDTH, make_scenario, scenario_array
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.units import (
    BOX_DOWN,
    BOX_LEFT,
    BOX_RIGHT,
    BOX_UP,
    COS_MOVE_ANGLE,
    COS_TURN,
    SIN_TURN,
    SPEED,
    unit_table,
)

GAMES = 200
PASSES = 7

Units = namedtuple("Units", "x y hx hy order_x order_y type order order_target lock shot_target alive in_range")
"""the fields move_units reads or writes, one array each (SMAX's layout)"""
FLOAT_FIELDS = (("x", X), ("y", Y), ("hx", HX), ("hy", HY), ("order_x", ORDER_X), ("order_y", ORDER_Y))
INT_FIELDS = (("type", TYPE), ("order", ORDER), ("order_target", ORDER_TARGET), ("lock", LOCK),
              ("shot_target", SHOT_TARGET))
BOOL_FIELDS = (("alive", ALIVE), ("in_range", IN_RANGE))


def units_for(n_states: int, n_units: int, typed: bool = True) -> Units:
    """Room for ``n_states`` states of ``n_units`` units in the named layout (a row a state): the
    integer and boolean fields as int64 and bool, or (``typed=False``) every field float64."""
    i, b = (np.int64, np.bool_) if typed else (np.float64, np.float64)
    return Units(*[np.zeros((n_states, n_units)) for _ in FLOAT_FIELDS],
                 *[np.zeros((n_states, n_units), dtype=i) for _ in INT_FIELDS],
                 *[np.zeros((n_states, n_units), dtype=b) for _ in BOOL_FIELDS])


def to_units(su: np.ndarray, m: int, typed: bool = True) -> Units:
    """The first ``m`` battle matrices of ``su`` in the named layout (exact: the integer fields
    are whole floats)."""
    s = units_for(m, su.shape[1], typed)
    for name, col in FLOAT_FIELDS:
        getattr(s, name)[:] = su[:m, :, col]
    for name, col in INT_FIELDS + BOOL_FIELDS:
        v = su[:m, :, col]
        if name in dict(INT_FIELDS) and not np.array_equal(v, np.round(v)):
            raise AssertionError(f"{name} holds a value that is not a whole number")
        getattr(s, name)[:] = v
    return s


def into_matrix(s: Units, su: np.ndarray) -> None:
    """Write the named layout's fields back into the battle matrices ``su`` (the other columns
    are left as they are)."""
    for name, col in FLOAT_FIELDS + INT_FIELDS + BOOL_FIELDS:
        su[:, :, col] = getattr(s, name)


@njit(cache=True)
def _before_movement(states, m: int, table) -> None:
    """Carry each of the first ``m`` states of ``states`` (benchmarks/tick.py's ``tick_states``)
    through the tick's steps before movement, in place."""
    su, sev, sreach, _, srng, _ = states
    rng = np.empty(1, dtype=np.uint64)
    for k in range(m):
        rng[0] = srng[k]
        clear_events(sev[k])
        cool_down(su[k])
        land_bullets(su[k], sev[k], table)
        fire_weapons(su[k], sev[k], table, sreach[k], rng)
        srng[k] = rng[0]


# --- move_units on the named layout: rules.move_units line for line ------------------------------


@njit(cache=True, inline="always", _nrt=False)
def _one_type_n(s) -> int:
    t = s.type[0]
    for k in range(1, s.type.shape[0]):
        if s.type[k] != t:
            return -1
    return int(t)


@njit(cache=True, inline="always", _nrt=False)
def _pair_of_n(s, table, i: int, j: int, t: int, c):
    if t >= 0:
        return c
    return pair_constants(table, int(s.type[i]), int(s.type[j]))


@njit(cache=True, inline="always", _nrt=False)
def _free_at_n(s, i: int, x: float, y: float, table, one: int, c) -> bool:
    for k in range(s.x.shape[0]):
        if k != i and s.alive[k] != 0 and boxes_overlap_at(x, y, s.x[k], s.y[k], _pair_of_n(s, table, i, k, one, c)):
            return False
    return True


@njit(cache=True, inline="always", _nrt=False)
def move_units_named(s, table, width: float, height: float):
    """rules.move_units (with its ``type_constants``) on the named layout. (Written so that it
    compiles for both kinds of Units: ``int()`` and ``!= 0`` cost nothing on int64 and bool.)"""
    one = _one_type_n(s)
    c = pair_constants(table, max(one, 0), max(one, 0))
    changed = 0
    movers = 0
    n_moved = 0
    for i in range(s.x.shape[0]):
        if s.alive[i] == 0 or s.lock[i] > 0:
            continue
        order = s.order[i]
        if order == ORDER_STOP or (order == ORDER_ATTACK and s.in_range[i] != 0):
            continue
        if order == ORDER_ATTACK:
            j = int(s.order_target[i])
            gx, gy = s.x[j], s.y[j]
        else:
            gx, gy = s.order_x[i], s.order_y[i]
        dx, dy = gx - s.x[i], gy - s.y[i]
        dist = math.sqrt(dx * dx + dy * dy)
        if dist < 1e-9:
            if order == ORDER_MOVE:
                s.order[i] = ORDER_STOP
                changed |= CH_ORDER
            continue
        t = int(s.type[i])
        hx, hy, facing = turn_toward(s.hx[i], s.hy[i], dx / dist, dy / dist, table[t, COS_TURN], table[t, SIN_TURN])
        s.hx[i] = hx
        s.hy[i] = hy
        if facing <= table[t, COS_MOVE_ANGLE]:
            continue
        speed = table[t, SPEED]
        if order == ORDER_MOVE and dist <= speed:
            nx, ny = gx, gy
        else:
            nx = s.x[i] + speed * hx
            ny = s.y[i] + speed * hy
        nx = min(max(nx, table[t, BOX_LEFT]), width - 1.0 - table[t, BOX_RIGHT])
        ny = min(max(ny, table[t, BOX_UP]), height - 1.0 - table[t, BOX_DOWN])
        if not _free_at_n(s, i, nx, ny, table, one, c):
            if _free_at_n(s, i, nx, s.y[i], table, one, c):
                ny = s.y[i]
            elif _free_at_n(s, i, s.x[i], ny, table, one, c):
                nx = s.x[i]
            else:
                continue
        if nx != s.x[i] or ny != s.y[i]:
            s.x[i] = nx
            s.y[i] = ny
            s.shot_target[i] = -1
            changed |= CH_POS
            movers = movers | (1 << i) if i < MASK_ROWS and movers >= 0 else -1
            n_moved += 1
    return changed, movers, n_moved


# --- the two timings -----------------------------------------------------------------------------


@njit(cache=True, inline="always", _nrt=False)
def _copy(src, dst) -> None:
    """dst[:] = src, for 1-d and 2-d arrays, in a loop (no temporary: these functions run without
    numba's runtime, so that neither layout pays for reference counts)."""
    a, b = src.reshape(-1), dst.reshape(-1)
    for i in range(a.shape[0]):
        b[i] = a[i]


@njit(cache=True, _nrt=False)
def _time_matrix(su, m: int, table, width: float, height: float, u, out, res) -> int:
    """rules.move_units on each of the first ``m`` matrices of ``su`` (copied into ``u``), results
    into ``out`` and ``res`` (changed, movers, moved); returns the cycles of the rule alone."""
    total = 0
    for k in range(m):
        _copy(su[k], u)
        t0 = _cycles()
        one, c = type_constants(u, table)
        changed, movers, n_moved = move_units(u, table, width, height, one, c)
        total += _cycles() - t0
        _copy(u, out[k])
        res[k, 0], res[k, 1], res[k, 2] = changed, movers, n_moved
    return total


@njit(cache=True, inline="always", _nrt=False)
def _copy_units(src, dst) -> None:
    """Every field of ``src`` into ``dst`` (Units of the same shapes)."""
    _copy(src.x, dst.x)
    _copy(src.y, dst.y)
    _copy(src.hx, dst.hx)
    _copy(src.hy, dst.hy)
    _copy(src.order_x, dst.order_x)
    _copy(src.order_y, dst.order_y)
    _copy(src.type, dst.type)
    _copy(src.order, dst.order)
    _copy(src.order_target, dst.order_target)
    _copy(src.lock, dst.lock)
    _copy(src.shot_target, dst.shot_target)
    _copy(src.alive, dst.alive)
    _copy(src.in_range, dst.in_range)


@njit(cache=True, inline="always", _nrt=False)
def _row(ss, k: int):
    """State k of ``ss`` (Units of (state, unit) arrays), as Units of views."""
    return Units(ss.x[k], ss.y[k], ss.hx[k], ss.hy[k], ss.order_x[k], ss.order_y[k], ss.type[k], ss.order[k],
                 ss.order_target[k], ss.lock[k], ss.shot_target[k], ss.alive[k], ss.in_range[k])


@njit(cache=True, _nrt=False)
def _time_named(ss, m: int, table, width: float, height: float, s, out, res) -> int:
    """move_units_named on each of the first ``m`` states of ``ss`` (copied into ``s``), results
    into ``out`` and ``res``; returns the cycles of the rule alone."""
    total = 0
    for k in range(m):
        _copy_units(_row(ss, k), s)
        t0 = _cycles()
        changed, movers, n_moved = move_units_named(s, table, width, height)
        total += _cycles() - t0
        _copy_units(s, _row(out, k))
        res[k, 0], res[k, 1], res[k, 2] = changed, movers, n_moved
    return total


LAYOUTS = ("matrix", "named float64", "named typed")


def measure(scenario: str = "3v3", games: int = GAMES, passes: int = PASSES) -> dict:
    """Cycles per call of the movement rule in each layout (LAYOUTS: today's matrix, the named
    arrays all float64, the named arrays typed), the least of ``passes`` passes (the layouts in
    turn, in a rotated order each pass), on the states of ``games`` duel games; raises if a
    layout's results differ from rules.move_units's."""
    sc, table = scenario_array(make_scenario(scenario)), unit_table()
    n_units = int(sc[SC_N_BLUE]) + int(sc[SC_N_RED])
    states = tick_states(min(MAX_STATES, games * 2401), n_units)
    m, games = capture(0, 0, games, sc, table, script_index("random"), script_index("attack_closest"), 2, states)
    _before_movement(states, m, table)
    su = states[0][:m].copy()
    width, height = sc[SC_WIDTH], sc[SC_HEIGHT]
    out_m, res = np.empty_like(su), {k: np.zeros((m, 3), dtype=np.int64) for k in LAYOUTS}
    u = np.empty_like(su[0])
    named = {}
    for k, typed in (("named float64", False), ("named typed", True)):
        one = units_for(1, n_units, typed)
        named[k] = (to_units(su, m, typed), units_for(m, n_units, typed), Units(*[a[0] for a in one]))
    runs = {k: [] for k in LAYOUTS}
    for p in range(passes):
        for k in LAYOUTS[p % 3:] + LAYOUTS[:p % 3]:
            if k == "matrix":
                cyc = _time_matrix(su, m, table, width, height, u, out_m, res[k])
            else:
                ss, out, s = named[k]
                cyc = _time_named(ss, m, table, width, height, s, out, res[k])
            runs[k].append(cyc / m)
        for k in LAYOUTS[1:]:
            back = su.copy()
            into_matrix(named[k][1], back)
            if not (np.array_equal(back, out_m) and np.array_equal(res[k], res["matrix"])):
                raise AssertionError(f"move_units on the {k} layout differs from rules.move_units")
    walked = int((res["matrix"][:, 0] & CH_POS != 0).sum())
    return {"scenario": scenario, "states": m, "games": games, "walked": walked, "passes": passes,
            "best": {k: float(min(v)) for k, v in runs.items()}, "runs": runs}


def main(games: int = GAMES) -> None:
    if not X86_64:
        print("benchmarks.layout_ab reads the x86-64 time-stamp counter: skipped")
        return
    for scenario in ("3v3", "6v6"):
        r = measure(scenario, games)
        print(f"{scenario} random (blue) vs attack_closest (red), latency 2, seed 0, {r['games']} games: "
              f"{r['states']} states before movement, {r['walked']} with someone moving; the same results "
              "in every layout")
        print(f"  move_units, counter ticks a call (least of {r['passes']} passes; every pass)")
        for k in LAYOUTS:
            print(f"  {k:14s} {r['best'][k]:7.1f}  {r['best'][k] / r['best']['matrix']:5.3f}x   "
                  + " ".join(f"{x:.0f}" for x in r["runs"][k]))


if __name__ == "__main__":
    main()
