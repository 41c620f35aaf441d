"""sim/placement.py against OpenBW's find_unit_placement (bwgame.h at 8265ec4, l. 16501-16694): units
created one after another around a point, as a map trigger creates them."""

from __future__ import annotations

import numpy as np
import pytest

from starcraft_rl.sim.battle import X, Y, empty_battle
from starcraft_rl.sim.placement import place_around, place_one
from starcraft_rl.sim.units import BOX_DOWN, BOX_LEFT, BOX_RIGHT, BOX_UP, unit_table

TABLE = unit_table()
BIG = 4000.0  # px: an arena whose edges are far from every point used with it

# Marines created one after another at (1000, 1000), offsets from the point, read from the source
# (find_unit_placement's rings and jumps, the unit finder's box test) and run through a literal
# scratch model of both: the hand transcription in docs/engine-timing.md section 4, confirmed.
# The first ring (half sizes 18 x 21) holds 9; the tenth opens the next ring (34 x 37). (6, -24) and
# (-14, -24) are off the 8-px grid: the jump on a decreasing edge rounds as the engine writes it.
ENGINE_OFFSETS_AT_1000 = [
    (0, 0), (0, 24), (24, 24), (24, 0), (24, -24), (6, -24), (-14, -24), (-24, 0), (-24, 24),
    (-38, -40), (-32, 56), (-8, 56),
]
# The same from (1003, 997), on another phase of the 8-px grid: the ring boxes are rounded to the
# absolute grid, so the pattern is not the one above moved by (3, -3); it changes.
ENGINE_OFFSETS_AT_1003_997 = [
    (0, 0), (5, 27), (21, 3), (21, -21), (3, -21), (-17, -21), (-19, 3), (-19, 27), (29, 43),
    (-35, -37), (-27, 59), (-3, 59),
]


def place(n: int, px: float, py: float, width: float = BIG, height: float = BIG):
    """Positions (int x, int y) of n marines placed around (px, py), and place_around's result."""
    u = empty_battle(n)
    ok = place_around(u, 0, n, px, py, TABLE, width, height)
    return ok, [(int(u[i, X]), int(u[i, Y])) for i in range(n)], u


def boxes(positions) -> np.ndarray:
    """Inclusive pixel boxes (left, up, right, down) of marines at these positions."""
    p = np.array(positions, dtype=np.int64).reshape(-1, 2)
    t = TABLE[0]
    return np.stack([p[:, 0] - int(t[BOX_LEFT]), p[:, 1] - int(t[BOX_UP]),
                     p[:, 0] + int(t[BOX_RIGHT]), p[:, 1] + int(t[BOX_DOWN])], axis=1)


def overlapping_pairs(positions) -> list[tuple[int, int]]:
    """Pairs of units whose inclusive boxes share a pixel."""
    b = boxes(positions)
    share = ((b[:, None, 0] <= b[None, :, 2]) & (b[None, :, 0] <= b[:, None, 2])
             & (b[:, None, 1] <= b[None, :, 3]) & (b[None, :, 1] <= b[:, None, 3]))
    return [(i, j) for i, j in zip(*np.nonzero(np.triu(share, 1)), strict=True)]


def test_the_marine_box_is_17_by_20():  # what the numbers below assume
    assert [TABLE[0, k] for k in (BOX_LEFT, BOX_UP, BOX_RIGHT, BOX_DOWN)] == [8, 9, 8, 10]


@pytest.mark.parametrize(("px", "py", "where"), [
    (1000.0, 1000.0, (1000, 1000)),
    (1003.0, 997.0, (1003, 997)),
    (500.7, 300.2, (500, 300)),  # floor of a non-integer point
])
def test_the_first_unit_goes_exactly_at_the_point(px, py, where):
    ok, pos, _ = place(1, px, py)
    assert ok
    assert pos == [where]


def test_marines_created_at_1000_1000_land_at_the_engines_offsets():
    n = len(ENGINE_OFFSETS_AT_1000)
    ok, pos, _ = place(n, 1000.0, 1000.0)
    assert ok
    assert [(x - 1000, y - 1000) for x, y in pos] == ENGINE_OFFSETS_AT_1000


def test_on_another_grid_phase_the_pattern_changes_and_boxes_still_do_not_overlap():
    n = len(ENGINE_OFFSETS_AT_1003_997)
    ok, pos, _ = place(n, 1003.0, 997.0)
    assert ok
    assert [(x - 1003, y - 997) for x, y in pos] == ENGINE_OFFSETS_AT_1003_997
    assert ENGINE_OFFSETS_AT_1003_997 != ENGINE_OFFSETS_AT_1000  # not a translation of the pattern
    ok, pos, _ = place(64, 1003.0, 997.0)
    assert ok
    assert overlapping_pairs(pos) == []


def test_no_two_boxes_overlap_and_each_unit_sees_only_those_before_it():
    previous: list[tuple[int, int]] = []
    for n in range(1, 65):
        ok, pos, _ = place(n, 1000.0, 1000.0)
        assert ok, n
        assert overlapping_pairs(pos) == [], n
        assert pos[:-1] == previous, n  # the n-th unit never moves those placed before it
        assert all(x == int(x) and y == int(y) for x, y in pos)
        previous = pos


def test_boxes_that_only_touch_do_not_block_one_shared_pixel_does():
    # find_unit's search (unit_finder_search with its expansion, l. 15646-15658) tests whether the
    # inclusive boxes share a pixel. A marine at (1000, 1000) spans x 992..1008, y 991..1010.
    for qx, qy, free in [(1017, 1000, True), (1016, 1000, False),  # right neighbour: 1009.. vs 1008
                         (983, 1000, True), (984, 1000, False),  # left: ..991 vs 992
                         (1000, 1020, True), (1000, 1019, False),  # below: y 1011.. vs 1010
                         (1000, 980, True), (1000, 981, False)]:  # above: ..990 vs 991
        u = empty_battle(2)
        u[0, X], u[0, Y] = 1000.0, 1000.0
        found, x, y = place_one(u, 0, 1, qx, qy, TABLE, 4000, 4000)
        assert found
        assert ((x, y) == (qx, qy)) == free, (qx, qy, x, y)


def test_same_input_gives_the_same_output_and_other_rows_are_neither_seen_nor_written():
    ok1, pos1, _ = place(40, 1000.0, 1000.0)
    ok2, pos2, _ = place(40, 1000.0, 1000.0)
    assert ok1 and ok2
    assert pos1 == pos2
    # rows 2, 3, 4 of a battle whose other rows stand right on the point, with other fields set
    u = empty_battle(8)
    u[:, X], u[:, Y] = 1000.0, 1000.0
    u[:, 4] = 33.0
    before = u.copy()
    rows = np.array([2, 3, 4], dtype=np.int64)
    assert place_around(u, 2, 3, 1000.0, 1000.0, TABLE, BIG, BIG)
    assert [(int(u[r, X]), int(u[r, Y])) for r in rows] == pos1[:3]
    untouched = np.ones_like(u, dtype=bool)
    untouched[rows, X] = untouched[rows, Y] = False
    assert np.array_equal(u[untouched], before[untouched])


@pytest.mark.parametrize(("px", "py"), [
    (0.0, 0.0), (639.0, 479.0), (0.0, 479.0), (639.0, 0.0),  # corners
    (3.0, 240.0), (636.0, 240.0), (320.0, 2.0), (320.0, 477.0),  # edges
])
def test_near_an_arena_edge_every_box_stays_inside(px, py):
    width, height = 640.0, 480.0
    ok, pos, _ = place(16, px, py, width, height)
    assert ok
    b = boxes(pos)
    assert b[:, 0].min() >= 0 and b[:, 1].min() >= 0
    assert b[:, 2].max() <= width - 1 and b[:, 3].max() <= height - 1
    assert overlapping_pairs(pos) == []


def test_near_the_bottom_edge_the_right_edge_walk_rounds_off_the_grid_as_the_engine_does():
    # (16, 176) in a 200 x 200 arena: the ring's bottom (y 199, clipped) has no room, the right edge
    # (x 40) walks up from y 183, and the jump over the second marine (y 174..193) is 20 px plus
    # (8 - (163 & 7)) & 7 = 5 (l. 16590-16591): y 158, not the grid's 160. Then the top edge (y 152)
    # jumps left over the third marine by 17 + 1: x 22.
    ok, pos, _ = place(4, 16.0, 176.0, 200.0, 200.0)
    assert ok
    assert pos == [(16, 176), (40, 183), (40, 158), (22, 152)]


def test_a_point_off_the_arena_is_moved_in_before_the_search():
    # trigger_create_unit's restrict_unit_pos_to_bounds (l. 18907): the first box touches the edge
    ok, pos, _ = place(1, 0.0, 0.0, 640.0, 480.0)
    assert ok and pos == [(8, 9)]
    ok, pos, _ = place(1, 639.0, 479.0, 640.0, 480.0)
    assert ok and pos == [(631, 469)]


def test_the_search_ends_at_its_bounds_and_then_reports_failure():
    # points within -128..+127 of (1000, 1000), and the ring that would reach past them on every
    # side never walked (l. 16683): 91 marines fit, the 92nd does not
    ok, pos, _ = place(91, 1000.0, 1000.0)
    assert ok
    assert max(max(abs(x - 1000), abs(y - 1000)) for x, y in pos) <= 128
    ok, pos, u = place(92, 1000.0, 1000.0)
    assert not ok
    assert u[91, X] == 0.0 and u[91, Y] == 0.0  # the unit that found no place keeps its old position
    ok, _, _ = place(3, 20.0, 20.0, 40.0, 40.0)  # an arena too small for three
    assert not ok
