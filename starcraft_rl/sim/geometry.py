"""Distances exactly as the Brood War engine computes them (OpenBW rect_difference, xy_length),
and the per-frame geometry cache that the rules and scripts read.

Positions are floats (sub-pixel movement); the engine's integer geometry works on whole pixels, so
every distance here first truncates the centre difference to whole pixels. Unit types are rows of
the unit table (see units.py), passed as ``table`` plus a row index.
"""

from __future__ import annotations

import math

from starcraft_rl.sim.battle import ALIVE, DIED, TEAM, TYPE, X, Y
from starcraft_rl.sim.jit import inline_kernel
from starcraft_rl.sim.units import BOX_DOWN, BOX_LEFT, BOX_RIGHT, BOX_UP, WEAPON_RANGE


@inline_kernel
def xy_length(x: int, y: int) -> int:
    """The engine's integer approximation of sqrt(x^2 + y^2) (OpenBW ``xy_length``)."""
    a = abs(x)
    b = abs(y)
    x = max(a, b)
    y = min(a, b)
    # x, y >= 0 here, so the engine's divisions by powers of two are shifts (numba's // on a
    # signed int would add the floor correction for negatives); written without branches
    v = x - (x >> 4) + ((3 * y) >> 3) - (x >> 6) + ((3 * y) >> 8)
    return v if (x >> 2) < y else x


@inline_kernel
def box_gap(ax: float, ay: float, bx: float, by: float, table, ta: int, tb: int):
    """Gap in whole pixels between the bounding boxes of two units (0 where they touch or overlap).

    For two marines this is ``(max(0, |dx| - 17), max(0, |dy| - 20))`` as in the reference
    (y grows downwards; a box spans 8 left, 9 up, 8 right, 10 down of its centre).
    """
    dx = int(bx - ax)  # truncation toward zero: whole pixels of difference
    dy = int(by - ay)
    # b right of a: dx - (a's right + b's left + 1); b left of a: -dx - (a's left + b's right + 1).
    # The term for the other side is negative, so the max of both and 0 needs no branch.
    gx = max(dx - int(table[ta, BOX_RIGHT] + table[tb, BOX_LEFT] + 1.0),
             -dx - int(table[ta, BOX_LEFT] + table[tb, BOX_RIGHT] + 1.0), 0)
    gy = max(dy - int(table[ta, BOX_DOWN] + table[tb, BOX_UP] + 1.0),
             -dy - int(table[ta, BOX_UP] + table[tb, BOX_DOWN] + 1.0), 0)
    return gx, gy


@inline_kernel
def box_distance(ax: float, ay: float, bx: float, by: float, table, ta: int, tb: int) -> int:
    """Edge-to-edge distance the engine uses for weapon and acquisition ranges (``units_distance``)."""
    gx, gy = box_gap(ax, ay, bx, by, table, ta, tb)
    return xy_length(gx, gy)


@inline_kernel
def in_weapon_range(ax: float, ay: float, bx: float, by: float, table, ta: int, tb: int) -> bool:
    """Whether a unit of type ``ta`` at (ax, ay) can shoot one of type ``tb`` at (bx, by)."""
    return box_distance(ax, ay, bx, by, table, ta, tb) <= int(table[ta, WEAPON_RANGE])


@inline_kernel
def centre_distance(ax: float, ay: float, bx: float, by: float) -> int:
    """Centre-to-centre ``xy_length``: what the engine's "closest target" compares."""
    return xy_length(int(bx - ax), int(by - ay))


@inline_kernel
def boxes_overlap_at(ax: float, ay: float, bx: float, by: float, c) -> bool:
    """``boxes_overlap`` with its limits taken from ``c``, the two types' ``pair_constants``."""
    dx = bx - ax
    dy = by - ay
    # b right of a overlaps if dx < a's right + b's left + 1, b left of a if -dx < a's left +
    # b's right + 1; the test for the other side always holds (box extents are >= 0), so both
    # sides are tested at once: one well-predicted branch (most units are far apart) per axis.
    # (The limits are whole numbers, so comparing with them is comparing with the table's sums.)
    if (dx >= c[0]) | (-dx >= c[1]):
        return False
    return (dy < c[2]) & (-dy < c[3])


@inline_kernel
def boxes_overlap(ax: float, ay: float, bx: float, by: float, table, ta: int, tb: int) -> bool:
    """Whether two bounding boxes share a pixel (the collision test of the movement rule)."""
    return boxes_overlap_at(ax, ay, bx, by, pair_constants(table, ta, tb))


MASK_ROWS = 63  # rows that fit in the int64 bit mask of movers (refresh_geometry)


@inline_kernel
def pair_constants(table, ti: int, tj: int):
    """The whole-pixel numbers that the geometry (``_measure_pair``) and the collision test
    (``boxes_overlap_at``) need for a unit of type ti and one of type tj: the four sums of their
    box extents (a's right + b's left + 1, a's left + b's right + 1, a's down + b's up + 1, a's up +
    b's down + 1) and both weapon ranges. Box extents are whole pixels (units.unit_table checks),
    so these sums of integers are what box_gap computes."""
    return (int(table[ti, BOX_RIGHT]) + int(table[tj, BOX_LEFT]) + 1,
            int(table[ti, BOX_LEFT]) + int(table[tj, BOX_RIGHT]) + 1,
            int(table[ti, BOX_DOWN]) + int(table[tj, BOX_UP]) + 1,
            int(table[ti, BOX_UP]) + int(table[tj, BOX_DOWN]) + 1,
            int(table[ti, WEAPON_RANGE]), int(table[tj, WEAPON_RANGE]))


@inline_kernel
def one_type(u) -> int:
    """The unit type of every row if they are all of one type (the usual all-marine battle), else
    -1: the loops below then take ``pair_constants`` once instead of for every pair."""
    t = u[0, TYPE]
    for k in range(1, u.shape[0]):
        if u[k, TYPE] != t:
            return -1
    return int(t)


@inline_kernel
def type_constants(u, table):
    """(``one_type(u)``, the ``pair_constants`` of two units of that type): what ``pair_of``
    takes, found once for a whole loop over pairs (with mixed types, the constants of type 0,
    unused)."""
    t = one_type(u)
    return t, pair_constants(table, max(t, 0), max(t, 0))


@inline_kernel
def _measure_pair(u, reach, dist, i: int, j: int, c) -> None:
    """``dist`` and ``reach`` both ways for units i and j of opposing teams (see update_geometry),
    with ``c`` their ``pair_constants``."""
    dx = int(u[j, X] - u[i, X])  # truncation toward zero: whole pixels of difference
    dy = int(u[j, Y] - u[i, Y])
    d = float(xy_length(dx, dy))
    dist[i, j] = d
    dist[j, i] = d
    if not (u[i, ALIVE] == 1.0 and u[j, ALIVE] == 1.0):
        reach[i, j] = 0.0
        reach[j, i] = 0.0
        return
    # box_gap both ways round
    gx = max(dx - c[0], -dx - c[1], 0)
    gy = max(dy - c[2], -dy - c[3], 0)
    gap = xy_length(gx, gy)
    reach[i, j] = 1.0 if gap <= c[4] else 0.0
    reach[j, i] = 1.0 if gap <= c[5] else 0.0


@inline_kernel
def pair_of(u, table, i: int, j: int, t: int, c):
    """``pair_constants`` of rows i and j, given ``type_constants(u, table)`` as (t, c): ``c`` when
    every row is of type ``t`` (t >= 0)."""
    if t >= 0:
        return c
    return pair_constants(table, int(u[i, TYPE]), int(u[j, TYPE]))


@inline_kernel
def update_geometry(u, table, reach, dist) -> None:
    """Refresh the per-frame cache for every pair of opposing units: ``reach[i, j]`` is 1.0 if
    unit i (alive) can shoot unit j (alive) now, ``dist[i, j]`` the centre ``xy_length`` between
    them. Shapes (n_units, n_units). Entries for two units of one team are 0: no rule or script
    reads them (units shoot enemies), and leaving them out halves the work.

    Computed once a frame after movement, so that scripts, weapons and sensing agree and no pair
    is measured twice.
    """
    n = u.shape[0]
    t, c = type_constants(u, table)
    for i in range(n):
        reach[i, i] = 0.0
        dist[i, i] = 0.0
        for j in range(i + 1, n):
            if u[j, TEAM] == u[i, TEAM]:
                reach[i, j] = 0.0
                reach[j, i] = 0.0
                dist[i, j] = 0.0
                dist[j, i] = 0.0
            else:
                _measure_pair(u, reach, dist, i, j, pair_of(u, table, i, j, t, c))


@inline_kernel
def refresh_geometry(u, table, reach, dist, movers: int) -> None:
    """The cache after the units in bit mask ``movers`` moved (-1: any may have, or so many that
    measuring every pair is cheaper): only their pairs change. Pairs of two movers are measured
    once. The same numbers as update_geometry."""
    t, c = type_constants(u, table)
    refresh_pairs(u, table, reach, dist, movers, t, c)


@inline_kernel
def refresh_pairs(u, table, reach, dist, movers: int, t: int, c) -> None:
    """``refresh_geometry`` given ``type_constants(u, table)`` as (t, c) (a tick finds them once
    for its movement and its refresh)."""
    n = u.shape[0]
    if movers < 0:  # every opposing pair (entries of allies stay 0, as update_geometry left them)
        for i in range(n):
            for j in range(i + 1, n):
                if u[j, TEAM] != u[i, TEAM]:
                    _measure_pair(u, reach, dist, i, j, pair_of(u, table, i, j, t, c))
        return
    for i in range(min(n, MASK_ROWS)):
        if (movers >> i) & 1 == 0:
            continue
        for j in range(n):
            if j == i or u[j, TEAM] == u[i, TEAM] or (j < i and (movers >> j) & 1 == 1):
                continue
            _measure_pair(u, reach, dist, i, j, pair_of(u, table, i, j, t, c))


@inline_kernel
def drop_dead_from_geometry(u, ev, reach) -> None:
    """The cache after deaths alone (nobody moved): units that died this frame reach nobody and
    are reached by nobody; distances do not change."""
    n = u.shape[0]
    for d in range(n):
        if ev[d, DIED] == 0.0:
            continue
        for k in range(n):
            reach[d, k] = 0.0
            reach[k, d] = 0.0


@inline_kernel
def turn_toward(hx: float, hy: float, ux: float, uy: float, cos_rate: float, sin_rate: float):
    """Turn unit heading (hx, hy) at most the turn rate toward unit direction (ux, uy).

    Headings are unit vectors so the rules need no trigonometry. Returns the new heading and the
    cosine of the angle left between it and the direction.
    """
    c = hx * ux + hy * uy
    if c >= cos_rate:
        return ux, uy, 1.0
    s = hx * uy - hy * ux
    sgn = 1.0 if s >= 0.0 else -1.0
    nx = hx * cos_rate - sgn * hy * sin_rate
    ny = sgn * hx * sin_rate + hy * cos_rate
    norm = math.sqrt(nx * nx + ny * ny)
    nx /= norm
    ny /= norm
    return nx, ny, nx * ux + ny * uy
