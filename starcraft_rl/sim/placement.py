"""Where the engine puts units that a map trigger creates: around a point, one after another.

OpenBW ``bwgame.h`` at commit 8265ec449b903e0752060a00ed5f930a3656bf00 (line numbers of that
file). Trigger action "Create Unit" calls ``trigger_create_unit`` (l. 18905-18948) once per unit, in
order. That moves the point so that the unit's box lies in the map (``restrict_unit_pos_to_bounds``,
l. 18907 and l. 742-749), creates the unit hidden and outside the unit finder (``initialize_unit``,
l. 16286-16298), and ``place_completed_unit`` (l. 16711-16729) asks ``find_unit_placement`` (the
short form, l. 16692-16694: search bounds from the point - (128, 128) to the point + (127, 127);
the full one, l. 16501-16690) where it goes. Only then is the unit shown and put in the unit finder
(``complete_unit`` -> ``show_unit``, l. 17028-17035), so each unit sees the units placed before it
and not itself. No random number is drawn in the placement.

The rule, for a ground unit on open walkable ground (every point walkable and reachable, so
``unit_type_can_fit_at`` and ``is_reachable`` always hold; only units block):

1. The search bounds are clipped to the map (l. 16502-16505). If the unit's box at the point meets
   no unit and lies in the map, the unit goes exactly there (l. 16531-16533).
2. Otherwise rings of growing size are walked. The half sizes (w, h) start at (8, 8), or, if a
   unit blocked the point, at least at (own left + blocker's right + 2, own up + blocker's down +
   2) (l. 16673-16680): (18, 21) for a marine on a marine. Before each ring (l. 16681-16687): if
   the point - (w, h) is outside the bounds on the left and the top, and the point + (w, h) on the
   right and the bottom, the placement fails (so the ring that would cover the bounds is never
   walked); else the ring is walked, and if it finds no place, w and h grow by 16.
3. A ring (the ``find`` lambda, l. 16542-16670): its box runs from the point - (w, h) rounded down
   to a multiple of 8 to the point + (w, h) rounded up to one, clipped to the search bounds. If
   the ring is more than twice the unit's width wide (w > unit width), its left side is moved
   right by the unit's width rounded up to 8 while the bottom edge is walked. The edges are walked in this
   order, 8 px a step, and the first candidate whose box lies in the map and meets no unit wins:
   bottom edge left to right, right edge bottom to top, top edge right to left (from the unmoved
   left side), left edge top to bottom. A candidate whose box meets a unit jumps past that unit's
   box (one pixel beyond its far edge), then by as much again as puts the increasing edges back on
   the 8-px grid; on the decreasing edges the engine's rounding term is the same expression, and
   there it does not always land on the grid (that is how the sixth marine below lands at +6).
4. Which unit a candidate "meets" is the engine's unit finder (``find_unit`` l. 15690-15696 over
   ``unit_finder_search``, l. 15580-15684). For a search box narrower and lower than the widest
   and tallest unit type of the game, the finder widens its box by one pixel to the right and
   down and its x window to the widest unit, which makes its test exactly "the two inclusive
   boxes share a pixel": boxes that only touch (adjacent, no pixel in common) do not block. When
   several units meet the box, the finder returns the one whose first entry in its x-sorted list
   (left edge, or the right edge for a unit that starts left of the box) is smallest; among equal
   entries the unit inserted last comes first (``unit_finder_insert`` inserts at the lower bound,
   l. 15517-15531). The jump depends on which unit that is, so this order is kept here.

Marines created one after another at (1000, 1000) land at offsets (0, 0), (0, 24), (24, 24),
(24, 0), (24, -24), (6, -24), (-14, -24), (-24, 0), (-24, 24), then on the next ring (-38, -40),
(-32, 56), (-8, 56), ...: a clump, skewed to +x, not mirror symmetric (tests/test_placement.py).
The rings are rounded to the absolute 8-px grid, so the pattern depends on where the point lies on
that grid: from (1003, 997) the offsets are (0, 0), (5, 27), (21, 3), (21, -21), ..., not the ones
above moved by (3, -3).

Differences from the engine, all of them for our arena (an open rectangle with no HUD strip):
the engine keeps boxes 32 px above the map's bottom (``map_height - 32``, l. 16505, 16532, 759-761);
here a box must lie in [0, width - 1] x [0, height - 1]. Terrain, creep, flying units, buildings
and the special cases of the blocking predicate (powerups, units launched from their factory,
l. 16506-16529) are left out: every unit placed blocks every other. Search boxes are assumed
narrower and lower than the widest and tallest unit type of the game (true of every unit but the
widest itself; for a box as wide as that the engine's finder test is half open).
"""

from __future__ import annotations

import math

from starcraft_rl.sim.battle import TYPE, X, Y
from starcraft_rl.sim.jit import inline_kernel, kernel
from starcraft_rl.sim.units import BOX_DOWN, BOX_LEFT, BOX_RIGHT, BOX_UP

SEARCH_BEFORE = 128  # search bounds: the point - 128 ... (find_unit_placement, l. 16692-16694)
SEARCH_AFTER = 127  # ... to the point + 127
RING_GROWTH = 16  # w and h grow by this much a ring (l. 16685-16686)
STEP = 8  # candidate step and grid (l. 16544-16547, 16579-16581)


@inline_kernel
def _round_down8(v: int) -> int:
    """``v / 8u * 8u`` of the engine: v rounded down to a multiple of 8, for negative v too."""
    return v - (v & 7)


@inline_kernel
def _blocker(u, first: int, k: int, table, left: int, up: int, right: int, down: int) -> int:
    """Index k' < k (row ``first + k'``, one of those placed) of the unit that the engine's unit
    finder returns for the inclusive box [left, right] x [up, down], or -1 if no unit meets it.

    A unit meets the box if their inclusive boxes share a pixel (``unit_finder_search`` with its
    expansion, l. 15646-15658, and ``in_bounds``, l. 15591-15597). Of those, the finder returns the
    first in its x-sorted entry list from the box's left edge on: the smallest of the unit's left
    edge, or its right edge if its left edge is left of the box; ties go to the unit placed last
    (inserted at the lower bound, l. 15517-15531, and no unit moves in between)."""
    best = -1
    best_key = 0
    for j in range(k):
        r = first + j
        t = int(u[r, TYPE])
        x = int(u[r, X])
        y = int(u[r, Y])
        jl = x - int(table[t, BOX_LEFT])
        jr = x + int(table[t, BOX_RIGHT])
        ju = y - int(table[t, BOX_UP])
        jd = y + int(table[t, BOX_DOWN])
        if jl <= right and jr >= left and ju <= down and jd >= up:
            key = jl if jl >= left else jr
            if best < 0 or key <= best_key:  # <=: a later unit wins a tie
                best = j
                best_key = key
    return best


@inline_kernel
def _in_arena(left: int, up: int, right: int, down: int, width: int, height: int) -> bool:
    """The box lies in the arena (the engine: ``is_inner_bb_move_target_in_valid_bounds``, l. 759)."""
    return left >= 0 and up >= 0 and right < width and down < height


@kernel
def _walk_ring(u, first, k, table, t, px, py, w, h, bfx, bfy, btx, bty, width, height):
    """One ring of ``find_unit_placement`` (its ``find`` lambda, l. 16542-16670) for a unit of type
    ``t`` around the point (px, py) with half sizes (w, h), inside the search bounds (bfx, bfy) -
    (btx, bty). Returns (found, x, y)."""
    ul = int(table[t, BOX_LEFT])
    uu = int(table[t, BOX_UP])
    ur = int(table[t, BOX_RIGHT])
    ud = int(table[t, BOX_DOWN])
    # the ring's box (l. 16544-16551)
    fx = max(_round_down8(px - w), bfx)
    fy = max(_round_down8(py - h), bfy)
    tx = min(_round_down8(px - w + 2 * w + 7), btx)
    ty = min(_round_down8(py - h + 2 * h + 7), bty)
    unit_width = ul + ur + 1
    shift = 0
    if 2 * w > 2 * unit_width:  # l. 16553-16555
        shift = _round_down8(unit_width + 7)

    # bottom edge, left to right, from the moved left side (l. 16557-16582)
    x = fx + shift
    while x <= tx:
        if _in_arena(x - ul, ty - uu, x + ur, ty + ud, width, height):
            j = _blocker(u, first, k, table, x - ul, ty - uu, x + ur, ty + ud)
            if j < 0:
                return True, x, ty
            n = (first + j)
            nt = int(u[n, TYPE])
            inc = int(u[n, X]) + int(table[nt, BOX_RIGHT]) + 1 - (x - ul)
            inc += (8 - ((x + inc) & 7)) & 7
            x += inc
            continue
        x += STEP

    # right edge, bottom to top (l. 16584-16609)
    y = ty
    while y >= fy:
        if _in_arena(tx - ul, y - uu, tx + ur, y + ud, width, height):
            j = _blocker(u, first, k, table, tx - ul, y - uu, tx + ur, y + ud)
            if j < 0:
                return True, tx, y
            n = (first + j)
            nt = int(u[n, TYPE])
            dec = (y + ud) - (int(u[n, Y]) - int(table[nt, BOX_UP]) - 1)
            dec += (8 - ((y - dec) & 7)) & 7
            y -= dec
            continue
        y -= STEP

    # top edge, right to left, to the unmoved left side (l. 16611-16640)
    x = tx
    while x >= fx:
        if _in_arena(x - ul, fy - uu, x + ur, fy + ud, width, height):
            j = _blocker(u, first, k, table, x - ul, fy - uu, x + ur, fy + ud)
            if j < 0:
                return True, x, fy
            n = (first + j)
            nt = int(u[n, TYPE])
            dec = (x + ur) - (int(u[n, X]) - int(table[nt, BOX_LEFT]) - 1)
            dec += (8 - ((x - dec) & 7)) & 7
            x -= dec
            continue
        x -= STEP

    # left edge, top to bottom (l. 16642-16667)
    y = fy
    while y <= ty:
        if _in_arena(fx - ul, y - uu, fx + ur, y + ud, width, height):
            j = _blocker(u, first, k, table, fx - ul, y - uu, fx + ur, y + ud)
            if j < 0:
                return True, fx, y
            n = (first + j)
            nt = int(u[n, TYPE])
            inc = int(u[n, Y]) + int(table[nt, BOX_DOWN]) + 1 - (y - uu)
            inc += (8 - ((y + inc) & 7)) & 7
            y += inc
            continue
        y += STEP
    return False, 0, 0


@kernel
def place_one(u, first, k, px, py, table, width, height):
    """Where the engine puts unit ``(first + k)``, created at the whole-pixel point (px, py) of an arena
    ``width`` x ``height`` px, given the units of rows ``first`` to ``first + k - 1`` (already placed). Returns (found, x, y).

    ``trigger_create_unit`` (l. 18905-18948): ``restrict_unit_pos_to_bounds`` (l. 18907), then
    ``find_unit_placement`` (l. 16501-16694)."""
    t = int(u[(first + k), TYPE])
    ul = int(table[t, BOX_LEFT])
    uu = int(table[t, BOX_UP])
    ur = int(table[t, BOX_RIGHT])
    ud = int(table[t, BOX_DOWN])
    # restrict_unit_pos_to_bounds (l. 742-749): the box, right/bottom exclusive, moved into the map
    if px - ul < 0:
        px = ul
    elif px + ur + 1 >= width:
        px -= px + ur + 1 - width
    if py - uu < 0:
        py = uu
    elif py + ud + 1 >= height:
        py -= py + ud + 1 - height
    # search bounds clipped to the map (l. 16502-16505, 16692-16694)
    bfx = max(px - SEARCH_BEFORE, 0)
    bfy = max(py - SEARCH_BEFORE, 0)
    btx = min(px + SEARCH_AFTER, width - 1)
    bty = min(py + SEARCH_AFTER, height - 1)

    j = _blocker(u, first, k, table, px - ul, py - uu, px + ur, py + ud)
    if j < 0 and _in_arena(px - ul, py - uu, px + ur, py + ud, width, height):
        return True, px, py  # l. 16531-16533
    w = 8
    h = 8
    if j >= 0:  # l. 16673-16680
        bt = int(u[(first + j), TYPE])
        w = max(w, ul + int(table[bt, BOX_RIGHT]) + 2)
        h = max(h, uu + int(table[bt, BOX_DOWN]) + 2)
    while True:  # l. 16681-16687
        if px - w < bfx and py - h < bfy and px + w > btx and py + h > bty:
            return False, 0, 0
        found, x, y = _walk_ring(u, first, k, table, t, px, py, w, h, bfx, bfy, btx, bty, width, height)
        if found:
            return True, x, y
        w += RING_GROWTH
        h += RING_GROWTH


@kernel
def place_around(u, first, count, px, py, table, width, height) -> bool:
    """Place the ``count`` units of rows ``first``, ``first + 1``, ... of the battle matrix ``u``, one
    after another (a side's rows: battle.py keeps a team's rows together), around the point (px, py) as the engine places the units a map trigger creates
    (``trigger_create_unit``, bwgame.h l. 18905-18948, calling ``find_unit_placement``, l.
    16501-16694; the rule is in this module's docstring).

    Each unit sees the units of these rows placed before it (only those; other rows of ``u`` are
    ignored: the two sides start far apart). Positions are whole pixels: the point is taken as (floor(px), floor(py)), and every
    unit lands on whole-pixel coordinates. Each unit's box (``table[type, BOX_*]``, inclusive
    pixels) lies in [0, width - 1] x [0, height - 1] and shares no pixel with the box of any unit
    placed before it. Writes u[r, X], u[r, Y] only. Deterministic: no random number is drawn.

    Returns False if some unit found no place within the engine's search bounds (the point
    -128 ... +127 px, clipped to the arena); that unit and those after it keep their old X, Y."""
    x0 = math.floor(px)
    y0 = math.floor(py)
    w = int(width)
    h = int(height)
    for k in range(count):
        found, x, y = place_one(u, first, k, x0, y0, table, w, h)
        if not found:
            return False
        u[first + k, X] = float(x)
        u[first + k, Y] = float(y)
    return True
