"""Unit types beyond the marine (issue 26): their rows of the unit table, their walk cycles and attack
frames in the tick, frame by frame, and scenarios of mixed armies.

Expected numbers are written by hand from the sources in docs/unit-types.md (BWAPI's tables, the
game's iscript counted with OpenBW's interpreter), not computed by the code under test."""

from __future__ import annotations

import numpy as np
import pytest

from starcraft_rl.sim import battle as B
from starcraft_rl.sim.damage import DAMAGE_TYPES, SIZES
from starcraft_rl.sim.geometry import update_geometry
from starcraft_rl.sim.rng import SIM_STREAM, new_state
from starcraft_rl.sim.rules import TIMING_ENGINE, tick
from starcraft_rl.sim.scenarios import make_scenario, reset_battle, scenario_array
from starcraft_rl.sim.settings import GameSettings, ScenarioError, parse_armies, scenario_name
from starcraft_rl.sim.units import COMBAT, UNIT_TYPES, unit_table

PLAYING = ("marine", "firebat", "vulture", "zergling", "hydralisk", "zealot", "dragoon")
TABLE = unit_table(PLAYING)
ID = {name: k for k, name in enumerate(PLAYING)}
ARENA = 3000.0
START = 20  # a frame far from the re-stagger frames (9, 159, ...)


def test_the_rows_carry_the_combat_numbers():
    from starcraft_rl.sim import units as U

    assert tuple(UNIT_TYPES) == PLAYING
    for name in PLAYING:
        c, r = COMBAT[name], TABLE[ID[name]]
        assert (r[U.HP_MAX], r[U.SHIELDS_MAX], r[U.ARMOR], r[U.DAMAGE], r[U.COOLDOWN], r[U.WEAPON_RANGE],
                r[U.HITS]) == (c["hp"], c["shields"], c["armor"], c["damage"], c["cooldown"], c["range"], c["hits"])
        assert (r[U.SIZE], r[U.DAMAGE_TYPE]) == (SIZES[c["size"]], DAMAGE_TYPES[c["damage_type"]])
    # BWAPI UnitType.cpp unitDimensions (left, up, right, down) and the attack timing of the iscript
    boxes = {"marine": (8, 9, 8, 10), "firebat": (11, 7, 11, 14), "vulture": (16, 16, 15, 15), "zergling": (8, 4, 7, 11),
             "hydralisk": (10, 10, 10, 12), "zealot": (11, 5, 11, 13), "dragoon": (15, 15, 16, 16)}
    shot = {"marine": (2, 0, 6), "firebat": (0, 0, 9), "vulture": (0, 0, 0), "zergling": (1, 1, 3), "hydralisk": (4, 0, 2),
            "zealot": (3, 2, 4), "dragoon": (7, 1, 1)}
    for name in PLAYING:
        r = TABLE[ID[name]]
        assert tuple(r[[U.BOX_LEFT, U.BOX_UP, U.BOX_RIGHT, U.BOX_DOWN]]) == boxes[name]
        assert tuple(r[[U.ENGINE_FIRST_SHOT, U.ENGINE_REPEAT_SHOT, U.MOVE_LOCK]]) == shot[name]
    assert TABLE[ID["zealot"], U.HIT_GAP] == 2 and TABLE[ID["zergling"], U.ORDER_ON_READY] == 1
    assert TABLE[ID["zergling"], U.HP_REGEN] == TABLE[ID["hydralisk"], U.HP_REGEN] == 4
    # flingy.dat 88 and 145, weapons.dat: only the vulture moves by acceleration; its grenade flies to a point
    v = TABLE[ID["vulture"]]
    assert (v[U.ACCEL], v[U.TOP_SPEED], v[U.FLIGHT_ACCEL], v[U.FLIGHT_TOP], v[U.FLIGHT_FOLLOWS], v[U.FLIGHT_FORWARD]) == (
        100, 1707, 667, 8533, 0, 20)
    assert [n for n in PLAYING if TABLE[ID[n], U.ACCEL] > 0] == ["vulture"]
    assert TABLE[ID["dragoon"], U.FLIGHT_FOLLOWS] == 1


# --- walking ---------------------------------------------------------------------------------------
CYCLES = {  # px a frame from the first frame of a walk (docs/unit-types.md section 4)
    "marine": [4],
    "firebat": [4],
    "zergling": [8, 9, 5, 6, 7, 2, 2],
    "hydralisk": [2, 2, 6, 6, 6, 2, 2],
    "zealot": [4],
    "dragoon": [6, 8, 8, 2, 2, 6, 6, 4],
}


class Field:
    """One unit of ``name`` (row 0, blue) and a far-away red marine, ticked with timing=engine."""

    def __init__(self, name: str, heading: float = 0.0):
        self.u = B.place_units([(500.0, 1500.0)], [(2900.0, 100.0)], TABLE, blue_heading=heading,
                               types=[ID[name], ID["marine"]])
        self.ev = B.empty_events(2)
        self.reach, self.dist = np.zeros((2, 2)), np.zeros((2, 2))
        update_geometry(self.u, TABLE, self.reach, self.dist)
        self.rng = new_state(0, 0, SIM_STREAM)
        self.frame = START

    def order(self, kind: float, x: float = 0.0, y: float = 0.0) -> None:
        self.u[0, B.ORDER], self.u[0, B.ORDER_X], self.u[0, B.ORDER_Y] = kind, x, y

    def steps(self, n: int) -> list[float]:
        out = []
        for _ in range(n):
            x, y = self.u[0, B.X], self.u[0, B.Y]
            tick(self.u, self.ev, TABLE, self.reach, self.dist, ARENA, ARENA, self.rng, TIMING_ENGINE, self.frame)
            self.frame += 1
            out.append(round(float(np.hypot(self.u[0, B.X] - x, self.u[0, B.Y] - y)), 9))  # px walked
        return out


@pytest.mark.parametrize("name", list(CYCLES))
def test_a_walk_steps_through_the_iscript_cycle_and_starts_it_again_after_standing(name):
    cycle = CYCLES[name]
    f = Field(name)
    f.order(B.ORDER_MOVE, 2500.0, 1500.0)
    assert f.steps(3 * len(cycle)) == cycle * 3
    f.steps(2)  # two frames into a cycle, then a stop
    f.order(B.ORDER_STOP)
    assert f.steps(2) == [0.0, 0.0]
    f.order(B.ORDER_MOVE, 2500.0, 1500.0)
    assert f.steps(len(cycle)) == cycle  # from its first frame again


@pytest.mark.parametrize("name", ["zergling", "hydralisk"])
def test_the_cycle_runs_on_while_the_unit_turns_in_place(name):
    cycle = CYCLES[name]
    f = Field(name, heading=np.pi)  # facing west, sent east: it turns in place, 27/256 of a turn a frame
    f.order(B.ORDER_MOVE, 2500.0, 1500.0)
    got = f.steps(12)
    still = next(k for k, s in enumerate(got) if s != 0.0)
    # a turn of 128/256 until within 32/256 (45 degrees): 96/27 -> the 4th frame steps
    assert still == 3
    assert got[still:] == [cycle[(still + k) % len(cycle)] for k in range(12 - still)]


# --- attacks ---------------------------------------------------------------------------------------
def duel(attacker: str, target: str, extra: list[tuple[str, tuple[float, float]]] = ()):
    """``attacker`` (row 0) facing ``target`` (row 1, standing, no order) in melee reach, both at rest;
    optional further red units. Returns (u, ev, reach, dist, rng)."""
    from starcraft_rl.sim.units import BOX_LEFT, BOX_RIGHT

    gap = 5.0  # px between the boxes: within the 15 px of a melee weapon
    reds = [(500.0 + TABLE[ID[attacker], BOX_RIGHT] + 1.0 + gap + TABLE[ID[target], BOX_LEFT], 500.0)]
    reds += [p for _, p in extra]
    u = B.place_units([(500.0, 500.0)], reds, TABLE, blue_heading=0.0, red_heading=np.pi,
                      types=[ID[attacker], ID[target]] + [ID[n] for n, _ in extra])
    n = len(u)
    reach, dist = np.zeros((n, n)), np.zeros((n, n))
    update_geometry(u, TABLE, reach, dist)
    assert reach[0, 1] == 1.0
    u[0, B.ORDER], u[0, B.ORDER_TARGET] = B.ORDER_ATTACK, 1
    return u, B.empty_events(n), reach, dist, new_state(0, 0, SIM_STREAM)


def play(name: str, target: str, frames: int):
    """Frame by frame: (ticks in which row 0 fired, row 1's (hp, shields) after each tick, the ticks in
    which its attacks started: the cooldown drawn)."""
    u, ev, reach, dist, rng = duel(name, target)
    shots, left, starts = [], [], []
    for k in range(frames):
        cd = u[0, B.COOLDOWN]
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START + k)
        if u[0, B.COOLDOWN] > cd:
            starts.append(k)
        if ev[0, B.SHOTS] > 0:
            shots.append(k)
        left.append((u[1, B.HP], u[1, B.SHIELDS]))
    return shots, left, starts


@pytest.mark.parametrize("name, first", [("zergling", 1), ("hydralisk", 4), ("zealot", 3), ("marine", 2)])
def test_the_first_attack_fires_at_its_iscript_frame_and_lands_the_next_tick(name, first):
    shots, left, starts = play(name, "marine", 6)
    assert starts[0] == 0  # a new order runs at once
    assert shots[0] == first
    damage = {"zergling": 5, "hydralisk": 5, "zealot": 8, "marine": 6}[name]  # explosive: half on small
    assert left[first][0] == 40.0 and left[first + 1][0] == 40.0 - damage


def test_the_zealots_blades_land_two_frames_apart_each_through_the_damage_rule():
    # a first attack: attackmelee at frames 3 and 5 (landing in ticks 4 and 6); on a zealot each blade
    # takes 8 off the shields (no armor on shields), on a marine 8 off the hit points
    _, left, _ = play("zealot", "zealot", 8)
    assert [s for _, s in left[3:8]] == pytest.approx([60.0, 52.0, 52.0, 44.0, 44.0], abs=0.2)  # + regen
    _, left, _ = play("zealot", "marine", 8)
    assert [h for h, _ in left[3:8]] == [40.0, 32.0, 32.0, 24.0, 24.0]
    # the repeated attack (cooldown 22 + jitter later): blades at frames 2 and 4 of it
    _, left, starts = play("zealot", "marine", 60)
    hp = [h for h, _ in left]
    s = starts[1]
    assert hp[s + 2] == 24.0 and hp[s + 3] == 16.0 and hp[s + 4] == 16.0 and hp[s + 5] == 8.0


def test_a_zealot_that_dies_between_its_blades_lands_only_the_first():
    u, ev, reach, dist, rng = duel("zealot", "marine", extra=[("marine", (900.0, 900.0))])
    hp = []
    for k in range(10):
        if k == 5:  # after the first blade landed (tick 4): a red shot lands on the zealot in tick 5
            u[2, B.BULLET_TARGET], u[2, B.BULLET_TIMER] = 0.0, 1.0
            u[0, B.HP], u[0, B.SHIELDS] = 1.0, 0.0
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START + k)
        hp.append(u[1, B.HP])
    assert u[0, B.ALIVE] == 0.0
    assert hp[4] == 32.0 and hp[9] == 32.0  # the second blade (due in tick 6) never came


# --- the firebat's flames -------------------------------------------------------------------------
def flames_field():
    """A blue firebat (row 0) at (500, 500) facing east, ordered to attack a red zergling (row 2) at
    (550, 500); a blue marine (row 1) at (552, 530) and a red marine (row 3) at (590, 500) stand by."""
    u = B.place_units([(500.0, 500.0), (552.0, 530.0)], [(550.0, 500.0), (590.0, 500.0)], TABLE,
                      blue_heading=0.0, red_heading=np.pi,
                      types=[ID["firebat"], ID["marine"], ID["zergling"], ID["marine"]])
    assert list(u[:, B.TYPE]) == [ID["firebat"], ID["marine"], ID["zergling"], ID["marine"]]
    n = len(u)
    reach, dist = np.zeros((n, n)), np.zeros((n, n))
    update_geometry(u, TABLE, reach, dist)
    u[0, B.ORDER], u[0, B.ORDER_TARGET] = B.ORDER_ATTACK, 2
    return u, B.empty_events(n), reach, dist, new_state(0, 0, SIM_STREAM)


def test_the_firebats_flames_splash_ahead_of_it_ring_by_ring():
    """By hand: the flames land at x = 524, 552 and 580 (500 + 24, 52, 80; y 500), 5 frames after each
    is made at frames 0, 1 and 2 (ticks 6, 7, 8). The zergling's box spans x 542..558, y 496..512:
    the first flame is 18 px from it (the medium ring: 8 / 2 = 4), the second inside it (8), the
    third 22 px (the outer ring: 8 / 4 = 2): 35 - 14 = 21. The red marine's box (x 582..599) is 2 px
    from the third flame (8, no armor) and 30 px from the second (none). The blue marine's box (y
    521..541) lies 21 px below the second flame, but an enemy splash spares the firebat's side."""
    u, ev, reach, dist, rng = flames_field()
    trace = []
    for k in range(10):
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START + k)
        trace.append((u[2, B.HP], u[3, B.HP], u[1, B.HP]))
        if k == 0:
            assert ev[0, B.SHOTS] == 1 and u[0, B.LOCK] == 9
    assert trace[:6] == [(35.0, 40.0, 40.0)] * 6
    r = 4.0 / 256.0  # a hurt zergling regains 4/256 of a point a tick, before the tick's hits
    assert trace[6:10] == [(31.0, 40.0, 40.0), (31.0 + r - 8.0, 40.0, 40.0), (23.0 + 2 * r - 2.0, 32.0, 40.0),
                           (21.0 + 3 * r, 32.0, 40.0)]


def test_the_flames_not_yet_made_when_the_target_dies_never_come():
    u, ev, reach, dist, rng = flames_field()
    for k in range(10):
        if k == 1:  # the red marine's shot kills the zergling in tick 1 (engine frame 0: flame 0 made)
            u[3, B.BULLET_TARGET], u[3, B.BULLET_TIMER], u[2, B.HP] = 2.0, 1.0, 1.0
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START + k)
    assert u[2, B.ALIVE] == 0.0
    assert u[3, B.HP] == 40.0  # the third flame was never made
    assert u[0, B.BULLET_TARGET] == -1.0 and u[0, B.HITS_LEFT] == 0.0


def test_flames_made_before_the_firebat_dies_still_land():
    u, ev, reach, dist, rng = flames_field()
    for k in range(10):
        if k == 3:  # the red marine's shot kills the firebat in tick 3: its three flames are made
            u[3, B.BULLET_TARGET], u[3, B.BULLET_TIMER], u[0, B.HP] = 0.0, 1.0, 1.0
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START + k)
    assert u[0, B.ALIVE] == 0.0
    assert (u[2, B.HP], u[3, B.HP]) == (21.0 + 3 * 4.0 / 256.0, 32.0)


# --- the dragoon's flying shot ----------------------------------------------------------------------
def shot_field(distance: float):
    """A blue dragoon (row 0) at (500, 500) facing east, ordered to attack a red marine (row 1) standing
    ``distance`` px east of it, centre to centre."""
    u = B.place_units([(500.0, 500.0)], [(500.0 + distance, 500.0)], TABLE, blue_heading=0.0, red_heading=np.pi,
                      types=[ID["dragoon"], ID["marine"]])
    reach, dist = np.zeros((2, 2)), np.zeros((2, 2))
    update_geometry(u, TABLE, reach, dist)
    assert reach[0, 1] == 1.0
    u[0, B.ORDER], u[0, B.ORDER_TARGET] = B.ORDER_ATTACK, 1
    return u, B.empty_events(2), reach, dist, new_state(0, 0, SIM_STREAM)


@pytest.mark.parametrize("distance, flight", [(150.0, 10), (60.0, 6)])
def test_the_dragoons_shot_flies_to_its_target(distance, flight):
    """By hand: the shot leaves at frame 7 of a first attack; the bullet's speed is 850 k / 256 px in
    its k-th frame (top 17067 / 256, not reached here), and it arrives in the frame its speed reaches
    the distance left: after n frames with 850 n (n + 1) / 2 / 256 >= the distance (150 px: n = 10,
    since 45 x 850 / 256 = 149.4; 60 px: n = 6). It moves first in the shot's frame, so the hit lands
    at the start of tick 7 + n: 20 explosive on a small marine, 10."""
    u, ev, reach, dist, rng = shot_field(distance)
    shots, hp = [], []
    for k in range(7 + flight + 2):
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START + k)
        if ev[0, B.SHOTS] > 0:
            shots.append(k)
        hp.append(u[1, B.HP])
    assert shots == [7]
    assert hp[7 + flight - 1] == 40.0 and hp[7 + flight] == 30.0


def test_an_order_before_the_dragoons_shot_cancels_it():
    u, ev, reach, dist, rng = shot_field(150.0)
    for k in range(30):
        if k == 6:  # one frame before attackwith: the dragoon's script has no nobrk
            u[0, B.ORDER] = B.ORDER_STOP
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START + k)
        assert ev[0, B.SHOTS] == 0
    assert u[1, B.HP] == 40.0 and u[0, B.BULLET_TARGET] == -1.0


def test_a_dragoons_shot_lands_after_the_dragoon_dies_and_follows_a_walking_target():
    u, ev, reach, dist, rng = shot_field(150.0)
    for k in range(8):  # the shot leaves in tick 7
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START + k)
    u[0, B.HP], u[0, B.SHIELDS], u[0, B.ALIVE] = 0.0, 0.0, 0.0  # the dragoon is gone; its bullet flies on
    u[1, B.ORDER], u[1, B.ORDER_X], u[1, B.ORDER_Y] = B.ORDER_MOVE, 2000.0, 500.0  # the marine walks away
    landed = None
    for k in range(8, 30):
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START + k)
        if landed is None and u[1, B.HP] < 40.0:
            landed = k
    # the bullet follows: it lands on the marine, who has walked away from the point it was fired at;
    # its 10th step (10 x 850 / 256 = 33.2 px) covers the 0.6 px left and the marine's few steps since
    assert u[1, B.HP] == 30.0 and landed == 7 + 10 and u[1, B.X] > 650.0 + 8.0


# --- the vulture: flingy movement and a grenade that flies to a point --------------------------------
def vulture_field(goal_x: float):
    """A blue vulture (row 0) at rest at (500, 500) facing east, ordered to move to (goal_x, 500); a red
    marine (row 1) far away, stopped."""
    u = B.place_units([(500.0, 500.0)], [(2500.0, 2500.0)], TABLE, blue_heading=0.0, red_heading=np.pi,
                      types=[ID["vulture"], ID["marine"]])
    u[0, B.ORDER], u[0, B.ORDER_X], u[0, B.ORDER_Y] = B.ORDER_MOVE, goal_x, 500.0
    reach, dist = np.zeros((2, 2)), np.zeros((2, 2))
    update_geometry(u, TABLE, reach, dist)
    return u, B.empty_events(2), reach, dist, new_state(0, 0, SIM_STREAM)


def _straight_run(start: float, goal: float, speed: int = 0):
    """By hand, the engine's rule on a straight line (flingy.dat 88: acceleration 100, top 1707, in
    1/256 px a frame): each frame the speed grows by 100 up to 1707, unless the halt distance
    speed^2 / 100 / 2 (in whole 1/256ths) already reaches what is left, then it shrinks by 100; the
    unit moves its speed, or onto the goal once its speed reaches it; at the goal a speed under 192
    becomes 0. Returns each frame's (x, speed)."""
    x, out = start, []
    while True:
        left = goal - x
        if left == 0.0:
            speed = 0 if speed < 192 else speed - 100
            out.append((x, speed))
            if speed == 0:
                return out
            continue
        halt = (speed * speed // 100) // 2 if speed else 0
        speed = max(0, speed - 100) if halt >= left * 256 else min(1707, speed + 100)
        x = goal if speed / 256 >= left else x + speed / 256
        out.append((x, speed))


def test_a_vulture_accelerates_to_its_top_speed_and_brakes_onto_its_point():
    u, ev, reach, dist, rng = vulture_field(900.0)
    expected = _straight_run(500.0, 900.0)
    assert expected[16][1] == 1700 and expected[17][1] == 1707  # top speed in its 18th frame
    assert round(expected[16][0] - 500.0, 6) == round(sum(range(100, 1701, 100)) / 256, 6)  # 53.1 px
    for k, (x, speed) in enumerate(expected):
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START + k)
        assert (u[0, B.X], u[0, B.FLINGY_SPEED]) == pytest.approx((x, speed), abs=1e-9), k
        assert u[0, B.Y] == 500.0
    assert u[0, B.X] == 900.0 and u[0, B.FLINGY_SPEED] == 0.0 and u[0, B.ORDER] == B.ORDER_STOP
    braking = [k for k in range(1, len(expected)) if expected[k][1] < expected[k - 1][1]]
    assert expected[braking[0]][0] < 900.0 - 14569 / 256 / 2  # it brakes well before the point


def test_a_moving_vulture_told_to_stop_slides_its_halt_distance():
    u, ev, reach, dist, rng = vulture_field(2000.0)
    for k in range(30):  # at top speed by frame 17
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START + k)
    assert u[0, B.FLINGY_SPEED] == 1707.0
    x0 = u[0, B.X]
    u[0, B.ORDER] = B.ORDER_STOP
    expected = _straight_run(x0, x0 + 14569 / 256, speed=1707)  # stop_flingy: its halt distance ahead
    for k, (x, speed) in enumerate(expected):
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START + 30 + k)
        assert (u[0, B.X], u[0, B.FLINGY_SPEED]) == pytest.approx((x, speed), abs=1e-9), k
    assert u[0, B.X] == pytest.approx(x0 + 56.91015625) and u[0, B.FLINGY_SPEED] == 0.0
    # it brakes only while its halt distance reaches what is left: 1607^2 / 200 = 12912 < 14569 - 1607,
    # so it speeds up again once, as the engine's rule does
    assert [s for _, s in expected[:4]] == [1607, 1707, 1607, 1507]


def test_a_vultures_velocity_turns_at_half_its_turn_rate_and_it_never_stands_to_turn():
    u, ev, reach, dist, rng = vulture_field(2000.0)
    for k in range(20):
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START + k)
    u[0, B.ORDER_X], u[0, B.ORDER_Y] = 500.0, 500.0  # turn back west
    x0 = u[0, B.X]
    tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START + 20)
    turned = np.degrees(np.arctan2(u[0, B.VEL_Y], u[0, B.VEL_X]))
    heading = np.degrees(np.arctan2(u[0, B.HY], u[0, B.HX]))
    assert abs(turned) == pytest.approx(20 / 256 * 360) and abs(heading) == pytest.approx(40 / 256 * 360)
    assert u[0, B.X] > x0  # it runs on east, away from its goal, while it turns


@pytest.mark.parametrize("distance, flight", [(150.0, 10), (100.0, 8)])
def test_the_vultures_grenade_flies_to_where_its_target_stood(distance, flight):
    """By hand: the vulture fires in the first frame of its attack (``wait 1, attackwith 1``), the
    grenade is made 20 px ahead of it and its speed is 667 k / 256 px in its k-th frame (top 8533 / 256
    not reached): it arrives after n frames with 667 n (n + 1) / 2 / 256 >= the distance - 20 (130 px:
    n = 10, as 667 x 55 / 256 = 143.3 and 667 x 45 / 256 = 117.2; 80 px: n = 8, 667 x 36 / 256 = 93.8,
    667 x 28 / 256 = 73.0), and lands at the start of tick n, wherever its target went: 20 concussive
    on a small marine, all 20."""
    u = B.place_units([(500.0, 500.0)], [(500.0 + distance, 500.0)], TABLE, blue_heading=0.0, red_heading=0.0,
                      types=[ID["vulture"], ID["marine"]])
    reach, dist = np.zeros((2, 2)), np.zeros((2, 2))
    update_geometry(u, TABLE, reach, dist)
    ev, rng = B.empty_events(2), new_state(0, 0, SIM_STREAM)
    u[0, B.ORDER], u[0, B.ORDER_TARGET] = B.ORDER_ATTACK, 1
    u[1, B.ORDER], u[1, B.ORDER_X], u[1, B.ORDER_Y] = B.ORDER_MOVE, 2000.0, 500.0  # the marine walks away
    shots, hp = [], []
    for k in range(flight + 2):
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START + k)
        if ev[0, B.SHOTS] > 0:
            shots.append(k)
        hp.append(u[1, B.HP])
    assert shots == [0]
    assert hp[flight - 1] == 40.0 and hp[flight] == 20.0


@pytest.mark.parametrize("script", ["builtin", "focus_fire", "kiter"])
def test_vultures_play_whole_games_with_and_without_the_shortcuts(script):
    from starcraft_rl.sim.game import play_scripted_games
    from starcraft_rl.sim.scenarios import game_of
    from starcraft_rl.sim.scripts import script_index

    game = game_of(GameSettings("3marine_vs_2vulture"))
    games = np.arange(20, dtype=np.int64)
    res = play_scripted_games(3, games, game, script_index("builtin"), script_index(script))
    np.testing.assert_array_equal(res, play_scripted_games(3, games, game, script_index("builtin"),
                                                           script_index(script), shortcuts=False))
    assert (res[:, B.R_FRAMES] > 0).all() and (res[:, B.R_TIMEOUT] == 0).all()


# --- scenarios of mixed armies ---------------------------------------------------------------------
@pytest.mark.parametrize("name, blue, red", [
    ("3v3", ("marine",) * 3, ("marine",) * 3),
    ("3marine_vs_4zergling", ("marine",) * 3, ("zergling",) * 4),
    ("2marine+1zealot_vs_1zergling+2hydralisk", ("marine", "marine", "zealot"),
     ("zergling", "hydralisk", "hydralisk")),
])
def test_a_scenario_name_spells_each_army(name, blue, red):
    assert parse_armies(name) == (blue, red)
    assert scenario_name(blue, red) == name


@pytest.mark.parametrize("name, message", [
    ("3marine_vs_3marine", "write it 3v3"),
    ("1zealot+3marine_vs_1zergling", "in the order marine, firebat, vulture, zergling, hydralisk, zealot, dragoon"),
    ("1marine+2marine_vs_1zergling", "list each unit once"),
    ("3marines_vs_1zealot", "unknown unit 'marines'"),
    ("0marine_vs_1zealot", "a count of 1 or more"),
    ("65zergling_vs_1marine", "1 to 64 units"),
    ("3marine-vs-1zealot", "unknown scenario"),
])
def test_a_bad_army_is_refused_by_name(name, message):
    with pytest.raises(ScenarioError, match=message):
        parse_armies(name)


def test_other_types_play_under_todays_rules_only():
    with pytest.raises(ScenarioError, match="needs timing=engine"):
        GameSettings("3marine_vs_4zergling", timing="frame")
    with pytest.raises(ScenarioError, match="needs formation=placed"):
        GameSettings("3marine_vs_4zergling", formation="line")
    GameSettings("3v3", timing="frame", formation="line")  # marines keep the earlier formats' rules


def test_a_mixed_start_gives_each_row_its_type_and_a_marine_is_type_0():
    scn = make_scenario("2marine+1zealot_vs_2zergling")
    assert scn.table_types == ("marine", "zergling", "zealot")
    assert make_scenario("3v3").table_types == ("marine",) and make_scenario("3v3").types == ()
    table = unit_table(scn.table_types)
    u = np.zeros((scn.n_units, B.N_FIELDS))
    reset_battle(u, scenario_array(scn), table, new_state(3, 0, SIM_STREAM))
    assert u[:, B.TYPE].tolist() == [0, 0, 2, 1, 1]
    assert u[:, B.HP].tolist() == [40, 40, 100, 35, 35] and u[:, B.SHIELDS].tolist() == [0, 0, 60, 0, 0]
    # placed without overlapping, each with its own box
    from starcraft_rl.sim.units import BOX_DOWN, BOX_LEFT, BOX_RIGHT, BOX_UP

    t = u[:, B.TYPE].astype(int)
    for i in range(5):
        for j in range(i + 1, 5):
            apart_x = (u[i, B.X] + table[t[i], BOX_RIGHT] < u[j, B.X] - table[t[j], BOX_LEFT]
                       or u[j, B.X] + table[t[j], BOX_RIGHT] < u[i, B.X] - table[t[i], BOX_LEFT])
            apart_y = (u[i, B.Y] + table[t[i], BOX_DOWN] < u[j, B.Y] - table[t[j], BOX_UP]
                       or u[j, B.Y] + table[t[j], BOX_DOWN] < u[i, B.Y] - table[t[i], BOX_UP])
            assert apart_x or apart_y


# --- the scripts count shields ----------------------------------------------------------------------
@pytest.mark.parametrize("script", ["focus_fire", "attack_weakest", "weakest_closest", "no_overkill"])
def test_the_scripts_that_pick_the_weakest_count_shields_as_hit_points(script):
    from starcraft_rl.sim.scripts import MEM_FIELDS, MEM_TARGET, run_script, script_index

    # a zealot down to 30 hit points but with all 60 shields (90 to take) and a full marine (40)
    u = B.place_units([(500.0, 500.0)], [(600.0, 480.0), (600.0, 520.0)], TABLE,
                      types=[ID["marine"], ID["zealot"], ID["marine"]])
    u[1, B.HP] = 30.0
    reach, dist = np.zeros((3, 3)), np.zeros((3, 3))
    update_geometry(u, TABLE, reach, dist)
    assert reach[0, 1] == reach[0, 2] == 1.0
    mem = np.zeros((3, MEM_FIELDS))
    mem[:, MEM_TARGET] = -1.0
    run_script(script_index(script), u, B.empty_events(3), B.BLUE, TABLE, reach, dist, mem,
               new_state(0, 0, SIM_STREAM), START, TIMING_ENGINE)
    assert (u[0, B.ORDER], u[0, B.ORDER_TARGET]) == (B.ORDER_ATTACK, 2)


# --- the agent's inputs for any army -----------------------------------------------------------------
def test_the_agents_inputs_count_shields_and_each_enemys_real_damage():
    from starcraft_rl.agent.layout import G_DANGER, N_GRIDS, S_HP, S_TARGET_HP
    from starcraft_rl.agent.params import agent_params
    from starcraft_rl.agent.sensing import sense_dense
    from starcraft_rl.config import AgentConfig

    ap = agent_params(AgentConfig())
    g2 = AgentConfig().grid_cells ** 2
    base = N_GRIDS * g2
    # a marine (row 0) with a zealot, a zergling and a hydralisk each on top of it in turn
    for enemy, damage in (("zealot", 16.0), ("zergling", 5.0), ("hydralisk", 5.0), ("marine", 6.0)):
        u = B.place_units([(500.0, 500.0)], [(525.0, 500.0)], TABLE, types=[ID["marine"], ID[enemy]])
        x = sense_dense(u, 0, 1, -1, TABLE, ap, 1, 1, 1000.0)
        # the cell the marine stands in is within every enemy's reach (weapon range + 17 px) here: 2 blades of 8, a claw of 5,
        # an explosive 10 on a small unit (half), a marine's 6; over the marine's 40 hit points
        assert x[G_DANGER * g2 + (g2 // 2)] == damage / 40.0, enemy
    u = B.place_units([(500.0, 500.0)], [(525.0, 500.0)], TABLE, types=[ID["zealot"], ID["zealot"]])
    u[0, B.HP], u[1, B.SHIELDS] = 50.0, 20.0
    x = sense_dense(u, 0, 1, -1, TABLE, ap, 1, 1, 1000.0)
    assert x[base + S_HP] == (50.0 + 60.0) / 160.0 and x[base + S_TARGET_HP] == (100.0 + 20.0) / 160.0
    # two blades of 8 less the zealot's armor 1 (rules.hit_damage: the hit-point damage), over its
    # hit points and shields
    assert x[G_DANGER * g2 + (g2 // 2)] == 14.0 / 110.0


# the own-type entries of each type, written by hand from COMBAT and the walk cycles (layout.py's
# scales): life / 200, shield share, armor / 4, size, range / 256, damage an attack / 40,
# cooldown / 32, speed / 8, damage type
OWN_TYPE = {
    "marine": (40 / 200, 0.0, 0.0, 0.0, 128 / 256, 6 / 40, 15 / 32, 4 / 8, 0.0),
    "firebat": (50 / 200, 0.0, 1 / 4, 0.0, 32 / 256, 24 / 40, 22 / 32, 4 / 8, 0.5),
    "zergling": (35 / 200, 0.0, 0.0, 0.0, 15 / 256, 5 / 40, 8 / 32, (39 / 7) / 8, 0.0),
    "hydralisk": (80 / 200, 0.0, 0.0, 0.5, 128 / 256, 10 / 40, 15 / 32, (26 / 7) / 8, 1.0),
    "zealot": (160 / 200, 60 / 160, 1 / 4, 0.0, 15 / 256, 16 / 40, 22 / 32, 4 / 8, 0.0),
    "dragoon": (180 / 200, 80 / 180, 1 / 4, 1.0, 128 / 256, 20 / 40, 30 / 32, (42 / 8) / 8, 1.0),
}


@pytest.mark.parametrize("name", sorted(OWN_TYPE))
def test_agent_own_type_adds_the_units_type_and_weapon_as_nine_inputs(name):
    from starcraft_rl.agent.layout import input_size, layout_of
    from starcraft_rl.agent.params import agent_params
    from starcraft_rl.agent.sensing import sense_dense
    from starcraft_rl.config import AgentConfig

    plain, own = agent_params(AgentConfig()), agent_params(AgentConfig(own_type=True))
    assert (plain.input_size, own.input_size) == (747, 756) == (input_size(9, 6), input_size(9, 6, True))
    assert layout_of(747, 6) == (9, False) and layout_of(756, 6) == (9, True)
    u = B.place_units([(500.0, 500.0), (470.0, 520.0)], [(600.0, 500.0)], TABLE,
                      types=[ID[name], ID["zealot"], ID["marine"]])
    for j in (-1, 2):  # the evade row and an attack candidate's
        x, y = sense_dense(u, 0, j, -1, TABLE, own, 2, 1, 1000.0), sense_dense(u, 0, j, -1, TABLE, plain, 2, 1, 1000.0)
        np.testing.assert_array_equal(x[:747], y)  # the other entries are today's, bit for bit
        np.testing.assert_allclose(x[747:], OWN_TYPE[name], rtol=1e-15, atol=0)
