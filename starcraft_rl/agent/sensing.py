"""Sensing (Sec. II-B1..3): the input vector of a unit for each candidate action.

The vector's layout is documented in layout.py. The part shared by all candidates is built once
per decision (``sense_shared``); each attack candidate adds at most four entries
(``candidate_features``), so a decision over k candidates costs one sensing pass, not k.
Grids are rotation invariant: every distance is Euclidean and every position is taken relative
to the unit and its facing.
"""

from __future__ import annotations

import math

import numpy as np

from starcraft_rl.agent.layout import (
    G_ALLY_HP,
    G_ALLY_POS,
    G_ALLY_TARGETS,
    G_CANDIDATE,
    G_DANGER,
    G_ENEMY_HP,
    G_ENEMY_POS,
    G_ENEMY_TARGETS,
    G_SUPPORT,
    N_GRIDS,
    N_OWN_TYPE,
    N_SCALARS,
    OWN_ARMOR,
    OWN_COOLDOWN,
    OWN_DAMAGE,
    OWN_DAMAGE_TYPE,
    OWN_LIFE,
    OWN_RANGE,
    OWN_SHIELD_SHARE,
    OWN_SIZE,
    OWN_SPEED,
    OWN_TYPE_SCALES,
    S_ALLIES_ON_TARGET,
    S_DIST,
    S_ENEMIES_ON_ME,
    S_HP,
    S_SAME,
    S_TARGET_HP,
    S_WEAPON,
)
from starcraft_rl.agent.params import AP_CELL, AP_GRID, AP_MAX_UNITS, AP_OWN_TYPE, AP_REACH_MARGIN
from starcraft_rl.sim.battle import (
    ALIVE,
    COOLDOWN,
    HP,
    HX,
    HY,
    ORDER,
    ORDER_ATTACK,
    ORDER_TARGET,
    TEAM,
    TYPE,
    X,
    Y,
)
from starcraft_rl.sim.damage import DAMAGE_NORMAL, SIZE_SMALL
from starcraft_rl.sim.jit import inline_kernel, kernel
from starcraft_rl.sim.rules import hit_damage, life
from starcraft_rl.sim.units import (
    ARMOR,
    DAMAGE,
    DAMAGE_TYPE,
    HITS,
    HP_MAX,
    SHIELDS_MAX,
    SIZE,
    SPEED,
    WEAPON_RANGE,
)
from starcraft_rl.sim.units import COOLDOWN as NOMINAL_COOLDOWN


@inline_kernel
def life_fraction(u, k: int, table) -> float:
    """Unit k's hit points and shields as a fraction of its maxima: what every hit-point input of
    the agent reads (its own, its allies', its enemies', a candidate's), one size for every army.
    For a unit without shields (a marine) it is the paper's hit-point fraction, bit for bit."""
    t = int(u[k, TYPE])
    return life(u, k) / (table[t, HP_MAX] + table[t, SHIELDS_MAX])


@inline_kernel
def grid_cell(u, i: int, px: float, py: float, ap) -> int:
    """Index (row * G + col) of the cell of unit i's grid that holds point (px, py); -1 if outside.
    Column counts forward along the unit's facing, row to its right."""
    g = int(ap[AP_GRID])
    cs = ap[AP_CELL]
    dx, dy = px - u[i, X], py - u[i, Y]
    fwd = dx * u[i, HX] + dy * u[i, HY]
    right = -dx * u[i, HY] + dy * u[i, HX]
    col = int(math.floor(fwd / cs + g / 2.0))  # noqa: RUF046 -- explicit: a grid index
    row = int(math.floor(right / cs + g / 2.0))  # noqa: RUF046 -- explicit: a grid index
    if col < 0 or col >= g or row < 0 or row >= g:
        return -1
    return row * g + col


@inline_kernel
def attackers_of(u, j: int) -> int:
    """Living units whose order is to attack unit j."""
    n = 0
    for k in range(u.shape[0]):
        if u[k, ALIVE] == 1.0 and u[k, ORDER] == ORDER_ATTACK and int(u[k, ORDER_TARGET]) == j:
            n += 1
    return n


@kernel
def sense_shared(u, i: int, table, ap, n_ally0: int, n_enemy0: int, x, order_buf, dist_buf) -> None:
    """Write into ``x`` (length input_size, overwritten) every entry that does not depend on the
    candidate. ``order_buf``/``dist_buf`` are scratch arrays of length n_units."""
    g = int(ap[AP_GRID])
    g2 = g * g
    m = int(ap[AP_MAX_UNITS])
    cs = ap[AP_CELL]
    margin = ap[AP_REACH_MARGIN]
    for k in range(x.shape[0]):
        x[k] = 0.0
    team = u[i, TEAM]
    ti = int(u[i, TYPE])
    hp_i = max(life(u, i), 1e-9)  # what unit i has left to lose (shields first)
    n = u.shape[0]
    # reach grids: dangerousness (Fig. 2) and support, at each cell centre. The centres first, then
    # unit by unit over all cells, a loop without branches that vectorises; each cell still sums
    # its units in row order, as a loop over cells would (so the same bits). The centres are kept
    # in the two position grids, still zero at this point, and cleared after.
    cx = x[G_ENEMY_POS * g2 : G_ENEMY_POS * g2 + g2]
    cy = x[G_ALLY_POS * g2 : G_ALLY_POS * g2 + g2]
    for row in range(g):
        right = (row - g / 2.0 + 0.5) * cs
        cxr, cyr = cx[row * g : row * g + g], cy[row * g : row * g + g]  # (views: see below)
        for col in range(g):
            fwd = (col - g / 2.0 + 0.5) * cs
            cxr[col] = u[i, X] + fwd * u[i, HX] - right * u[i, HY]
            cyr[col] = u[i, Y] + fwd * u[i, HY] + right * u[i, HX]
    # the two reach grids as views of x, indexed by the loop's own counter: an index such as
    # x[off + c] makes numba add a negative-index test to every access, and the loop no longer
    # vectorises (4x slower, measured)
    danger = x[G_DANGER * g2 : G_DANGER * g2 + g2]
    support = x[G_SUPPORT * g2 : G_SUPPORT * g2 + g2]
    for k in range(n):
        if u[k, ALIVE] == 0.0 or k == i:
            continue
        tk = int(u[k, TYPE])
        r = table[tk, WEAPON_RANGE] + margin
        rr = r * r
        xk, yk = u[k, X], u[k, Y]
        if u[k, TEAM] != team:
            # an attack of k's type on unit i's: its hits through the damage rule (armor, size; 6
            # for a marine's on a marine, the paper's damage)
            grid, add = danger, hit_damage(table, tk, ti)
        else:
            grid, add = support, 1.0
        for c in range(g2):
            dx = cx[c] - xk
            dy = cy[c] - yk
            # x + 0.0 == x (x >= 0): a cell out of reach is left as it was
            grid[c] += 0.0 if dx * dx + dy * dy > rr else add
    # danger in hit points of unit i (at most 1), support per ally at the start. Written without the
    # test for cells out of reach: those hold +0.0, and +0.0 / a positive number is +0.0, the value
    # the test kept, so the loop vectorises (its divisions eight at a time) with the same bits
    for c in range(g2):
        danger[c] = min(1.0, danger[c] / hp_i)
        support[c] = support[c] / n_ally0
    for c in range(g2):
        cx[c] = 0.0
        cy[c] = 0.0
    # unit grids
    for k in range(n):
        if u[k, ALIVE] == 0.0:
            continue
        c = grid_cell(u, i, u[k, X], u[k, Y], ap)
        hpf = life_fraction(u, k, table)
        if u[k, TEAM] != team:
            if c >= 0:
                x[G_ENEMY_POS * g2 + c] += 1.0 / n_enemy0
                x[G_ENEMY_HP * g2 + c] += hpf
                x[G_ALLY_TARGETS * g2 + c] += attackers_of(u, k) / n_ally0
        else:
            if c >= 0:
                if k != i:
                    x[G_ALLY_POS * g2 + c] += 1.0 / n_ally0
                    x[G_ALLY_HP * g2 + c] += hpf
                x[G_ENEMY_TARGETS * g2 + c] += attackers_of(u, k) / n_enemy0
    base = N_GRIDS * g2
    x[base + S_HP] = life_fraction(u, i, table)
    x[base + S_WEAPON] = u[i, COOLDOWN] / (table[ti, NOMINAL_COOLDOWN] + 2.0)
    x[base + S_ENEMIES_ON_ME] = attackers_of(u, i) / n_enemy0
    # hit-point slots, nearest first (insertion sort by Euclidean distance)
    for side in range(2):
        cnt = 0
        for k in range(n):
            if u[k, ALIVE] == 0.0 or k == i:
                continue
            if (u[k, TEAM] == team) != (side == 0):
                continue
            dx, dy = u[k, X] - u[i, X], u[k, Y] - u[i, Y]
            d = dx * dx + dy * dy
            p = cnt
            while p > 0 and dist_buf[p - 1] > d:
                dist_buf[p] = dist_buf[p - 1]
                order_buf[p] = order_buf[p - 1]
                p -= 1
            dist_buf[p] = d
            order_buf[p] = k
            cnt += 1
        slots = m - 1 if side == 0 else m
        off = base + N_SCALARS + (0 if side == 0 else m - 1)
        for s in range(min(cnt, slots)):
            k = order_buf[s]
            x[off + s] = life_fraction(u, k, table)
    if ap[AP_OWN_TYPE]:
        own_type_inputs(table, ti, x[x.shape[0] - N_OWN_TYPE :])  # the vector's last entries (layout.py)


@inline_kernel
def own_type_inputs(table, t: int, out) -> None:
    """The nine own-type entries of a unit of type t (agent.own_type=true; layout.py): what the type
    is and does, each over its fixed scale. Size and damage type (the engine's numbers, sim/damage.py)
    become 0, 0.5 and 1: small / medium / large, normal / concussive / explosive."""
    life = table[t, HP_MAX] + table[t, SHIELDS_MAX]
    out[OWN_LIFE] = life / OWN_TYPE_SCALES[OWN_LIFE]
    out[OWN_SHIELD_SHARE] = table[t, SHIELDS_MAX] / life / OWN_TYPE_SCALES[OWN_SHIELD_SHARE]
    out[OWN_ARMOR] = table[t, ARMOR] / OWN_TYPE_SCALES[OWN_ARMOR]
    out[OWN_SIZE] = (table[t, SIZE] - SIZE_SMALL) / 2.0 / OWN_TYPE_SCALES[OWN_SIZE]
    out[OWN_RANGE] = table[t, WEAPON_RANGE] / OWN_TYPE_SCALES[OWN_RANGE]
    out[OWN_DAMAGE] = table[t, DAMAGE] * table[t, HITS] / OWN_TYPE_SCALES[OWN_DAMAGE]
    out[OWN_COOLDOWN] = table[t, NOMINAL_COOLDOWN] / OWN_TYPE_SCALES[OWN_COOLDOWN]
    out[OWN_SPEED] = table[t, SPEED] / OWN_TYPE_SCALES[OWN_SPEED]
    out[OWN_DAMAGE_TYPE] = (DAMAGE_NORMAL - table[t, DAMAGE_TYPE]) / 2.0 / OWN_TYPE_SCALES[OWN_DAMAGE_TYPE]


@kernel
def candidate_features(u, i: int, j: int, prev_target: int, table, ap, n_ally0: int, diag: float, cidx, cval) -> int:
    """The attack-only entries for candidate enemy j, as (index, value) pairs in cidx/cval; returns
    how many (at most 5). They are zero in the shared part, so adding them completes the vector."""
    g = int(ap[AP_GRID])
    g2 = g * g
    base = N_GRIDS * g2
    n = 0
    c = grid_cell(u, i, u[j, X], u[j, Y], ap)
    if c >= 0:
        cidx[n] = G_CANDIDATE * g2 + c
        cval[n] = 1.0
        n += 1
    dx, dy = u[j, X] - u[i, X], u[j, Y] - u[i, Y]
    cidx[n] = base + S_DIST
    cval[n] = math.sqrt(dx * dx + dy * dy) / diag
    n += 1
    if u[j, HP] > 0.0:
        cidx[n] = base + S_TARGET_HP
        cval[n] = life_fraction(u, j, table)
        n += 1
    if j == prev_target:
        cidx[n] = base + S_SAME
        cval[n] = 1.0
        n += 1
    a = 0
    for k in range(u.shape[0]):
        if k != i and u[k, ALIVE] == 1.0 and u[k, TEAM] == u[i, TEAM] and u[k, ORDER] == ORDER_ATTACK and int(u[k, ORDER_TARGET]) == j:
            a += 1
    if a > 0:
        cidx[n] = base + S_ALLIES_ON_TARGET
        cval[n] = a / n_ally0
        n += 1
    return n


def sense_dense(u, i: int, j: int, prev_target: int, table, ap, n_ally0: int, n_enemy0: int, diag: float):
    """The whole input vector of unit i for candidate j (-1: evade), from Python (tests, tools)."""
    x = np.zeros(int(ap.input_size))
    n = u.shape[0]
    sense_shared(u, i, table, ap, n_ally0, n_enemy0, x, np.zeros(n, dtype=np.int64), np.zeros(n))
    if j >= 0:
        cidx = np.zeros(8, dtype=np.int64)
        cval = np.zeros(8)
        k = candidate_features(u, i, j, prev_target, table, ap, n_ally0, diag, cidx, cval)
        x[cidx[:k]] += cval[:k]
    return x
