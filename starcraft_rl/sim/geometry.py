"""Distances exactly as the Brood War engine computes them (OpenBW rect_difference, xy_length),
and the per-frame geometry cache that the rules and scripts read.

Positions are floats (sub-pixel movement); the engine's integer geometry works on whole pixels, so
every distance here first truncates the centre difference to whole pixels. Unit types are rows of
the unit table (see units.py), passed as ``table`` plus a row index.
"""

from __future__ import annotations

import math

from numba import njit

from starcraft_rl.sim.battle import ALIVE, TYPE, X, Y
from starcraft_rl.sim.units import BOX_DOWN, BOX_LEFT, BOX_RIGHT, BOX_UP, WEAPON_RANGE


@njit(cache=True, inline="always")
def xy_length(x: int, y: int) -> int:
    """The engine's integer approximation of sqrt(x^2 + y^2) (OpenBW ``xy_length``)."""
    x = abs(x)
    y = abs(y)
    if x < y:
        x, y = y, x
    if x // 4 < y:
        x = x - x // 16 + 3 * y // 8 - x // 64 + 3 * y // 256
    return x


@njit(cache=True, inline="always")
def box_gap(ax: float, ay: float, bx: float, by: float, table, ta: int, tb: int):
    """Gap in whole pixels between the bounding boxes of two units (0 where they touch or overlap).

    For two marines this is ``(max(0, |dx| - 17), max(0, |dy| - 20))`` as in the reference
    (y grows downwards; a box spans 8 left, 9 up, 8 right, 10 down of its centre).
    """
    dx = int(bx - ax)  # truncation toward zero: whole pixels of difference
    dy = int(by - ay)
    if dx >= 0:
        gx = dx - int(table[ta, BOX_RIGHT] + table[tb, BOX_LEFT] + 1.0)
    else:
        gx = -dx - int(table[ta, BOX_LEFT] + table[tb, BOX_RIGHT] + 1.0)
    if dy >= 0:
        gy = dy - int(table[ta, BOX_DOWN] + table[tb, BOX_UP] + 1.0)
    else:
        gy = -dy - int(table[ta, BOX_UP] + table[tb, BOX_DOWN] + 1.0)
    return max(gx, 0), max(gy, 0)


@njit(cache=True, inline="always")
def box_distance(ax: float, ay: float, bx: float, by: float, table, ta: int, tb: int) -> int:
    """Edge-to-edge distance the engine uses for weapon and acquisition ranges (``units_distance``)."""
    gx, gy = box_gap(ax, ay, bx, by, table, ta, tb)
    return xy_length(gx, gy)


@njit(cache=True, inline="always")
def in_weapon_range(ax: float, ay: float, bx: float, by: float, table, ta: int, tb: int) -> bool:
    """Whether a unit of type ``ta`` at (ax, ay) can shoot one of type ``tb`` at (bx, by)."""
    return box_distance(ax, ay, bx, by, table, ta, tb) <= int(table[ta, WEAPON_RANGE])


@njit(cache=True, inline="always")
def centre_distance(ax: float, ay: float, bx: float, by: float) -> int:
    """Centre-to-centre ``xy_length``: what the engine's "closest target" compares."""
    return xy_length(int(bx - ax), int(by - ay))


@njit(cache=True, inline="always")
def boxes_overlap(ax: float, ay: float, bx: float, by: float, table, ta: int, tb: int) -> bool:
    """Whether two bounding boxes share a pixel (the collision test of the movement rule)."""
    dx = bx - ax
    dy = by - ay
    if dx >= 0.0:
        if dx >= table[ta, BOX_RIGHT] + table[tb, BOX_LEFT] + 1.0:
            return False
    elif -dx >= table[ta, BOX_LEFT] + table[tb, BOX_RIGHT] + 1.0:
        return False
    if dy >= 0.0:
        return dy < table[ta, BOX_DOWN] + table[tb, BOX_UP] + 1.0
    return -dy < table[ta, BOX_UP] + table[tb, BOX_DOWN] + 1.0


@njit(cache=True, inline="always")
def update_geometry(u, table, reach, dist) -> None:
    """Refresh the per-frame cache: ``reach[i, j]`` is 1.0 if unit i (alive) can shoot unit j (alive)
    now, ``dist[i, j]`` the centre ``xy_length`` between them. Shapes (n_units, n_units).

    Computed once a frame after movement, so that scripts, weapons and sensing agree and no pair
    is measured twice.
    """
    n = u.shape[0]
    for i in range(n):
        reach[i, i] = 0.0
        dist[i, i] = 0.0
        ai = u[i, ALIVE] == 1.0
        ti = int(u[i, TYPE])
        for j in range(i + 1, n):
            d = float(centre_distance(u[i, X], u[i, Y], u[j, X], u[j, Y]))
            dist[i, j] = d
            dist[j, i] = d
            if not (ai and u[j, ALIVE] == 1.0):
                reach[i, j] = 0.0
                reach[j, i] = 0.0
                continue
            tj = int(u[j, TYPE])
            gx, gy = box_gap(u[i, X], u[i, Y], u[j, X], u[j, Y], table, ti, tj)
            gap = xy_length(gx, gy)
            reach[i, j] = 1.0 if gap <= int(table[ti, WEAPON_RANGE]) else 0.0
            reach[j, i] = 1.0 if gap <= int(table[tj, WEAPON_RANGE]) else 0.0


@njit(cache=True, inline="always")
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
