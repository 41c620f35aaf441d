"""Each scripted player does what its docstring says, on hand-built positions; and a script
against itself, from mirrored starts, wins as often as it loses."""

from __future__ import annotations

from statistics import NormalDist

import numpy as np
import pytest

from starcraft_rl.sim.battle import (
    ALIVE,
    BLUE,
    BULLET_TARGET,
    COOLDOWN,
    HIT_BY,
    HP,
    LOCK,
    ORDER,
    ORDER_ATTACK,
    ORDER_MOVE,
    ORDER_STOP,
    ORDER_TARGET,
    ORDER_X,
    ORDER_Y,
    R_OUTCOME,
    RECEIVED,
    RED,
    X,
    Y,
    empty_events,
    place_units,
)
from starcraft_rl.sim.game import play_scripted_games
from starcraft_rl.sim.geometry import update_geometry
from starcraft_rl.sim.rng import BLUE_STREAM, new_state
from starcraft_rl.sim.scenarios import make_scenario, scenario_array
from starcraft_rl.sim.scripts import (
    KITE_STEP,
    MEM_FIELDS,
    MEM_TARGET,
    RANDOM_INTERVAL,
    RANDOM_MOVE,
    SCRIPTS,
    attack_closest,
    attack_weakest,
    focus_fire,
    kiter,
    legacy_builtin,
    living_centroid,
    no_overkill,
    random_player,
    script_index,
    weakest_closest,
)
from starcraft_rl.sim.settings import Game
from starcraft_rl.sim.units import unit_table

TABLE = unit_table()


class Position:
    """A hand-built battle with its geometry cache, events and script memory, ready for a script."""

    def __init__(self, blue, red, hp=None):
        self.u = place_units(blue, red, TABLE)
        for row, value in (hp or {}).items():
            self.u[row, HP] = value
        n = len(self.u)
        self.ev = empty_events(n)
        self.reach, self.dist = np.zeros((n, n)), np.zeros((n, n))
        self.mem = np.zeros((n, MEM_FIELDS))
        self.mem[:, MEM_TARGET] = -1.0
        self.rng = new_state(0, 0, BLUE_STREAM)
        self.n_blue = len(blue)
        self.refresh()

    def refresh(self):
        update_geometry(self.u, TABLE, self.reach, self.dist)

    def play(self, script, team=BLUE, frame=0):
        script(self.u, self.ev, team, TABLE, self.reach, self.dist, self.mem, self.rng, frame)
        return self

    def targets(self, rows):
        """The attack target of each row (ORDER must be ORDER_ATTACK)."""
        assert all(self.u[i, ORDER] == ORDER_ATTACK for i in rows), self.u[rows, ORDER]
        return [int(self.u[i, ORDER_TARGET]) for i in rows]


BLUE3 = [(100.0, 200.0), (100.0, 232.0), (100.0, 264.0)]


# --- focus_fire -----------------------------------------------------------------------------------
def test_focus_fire_all_shoot_the_weakest_enemy_that_any_of_them_can_reach():
    # red 3 can be reached by blue 0 only, red 4 by blue 2 only; red 5 (weakest of all) by nobody
    p = Position(BLUE3, [(240.0, 200.0), (240.0, 270.0), (500.0, 232.0)], hp={4: 10.0, 5: 1.0})
    assert p.reach[0, 3] and not p.reach[0, 4] and p.reach[2, 4] and not p.reach[:3, 5].any()
    assert p.play(focus_fire).targets([0, 1, 2]) == [4, 4, 4]


def test_focus_fire_breaks_hit_point_ties_by_distance_to_our_centre():
    p = Position(BLUE3, [(240.0, 200.0), (240.0, 270.0), (500.0, 232.0)])  # red 3 is nearer (100, 232)
    assert p.play(focus_fire).targets([0, 1, 2]) == [3, 3, 3]


def test_focus_fire_with_nobody_in_reach_each_walks_toward_its_closest_enemy():
    p = Position(
        [(100.0, 100.0), (100.0, 400.0), (100.0, 700.0)], [(600.0, 400.0), (600.0, 700.0), (600.0, 100.0)]
    )
    assert not p.reach.any()
    assert p.play(focus_fire).targets([0, 1, 2]) == [5, 3, 4]


# --- attack_closest and attack_weakest ----------------------------------------------------------------
# red 1 is the closest in range; red 2 is in range too, farther, weaker
CLOSE_WEAK = {"blue": [(100.0, 300.0)], "red": [(230.0, 300.0), (200.0, 420.0)], "hp": {2: 5.0}}


def test_attack_closest_shoots_the_closest_enemy_in_range():
    p = Position(**CLOSE_WEAK)
    assert p.reach[0, 1] and p.reach[0, 2] and p.dist[0, 1] < p.dist[0, 2]
    assert p.play(attack_closest).targets([0]) == [1]


def test_attack_weakest_shoots_the_weakest_enemy_in_range():
    assert Position(**CLOSE_WEAK).play(attack_weakest).targets([0]) == [2]


def test_attack_weakest_does_not_coordinate_focus_fire_does():
    blue, red, hp = [(100.0, 100.0), (100.0, 600.0)], [(200.0, 100.0), (200.0, 600.0)], {2: 20.0, 3: 30.0}
    assert Position(blue, red, hp).play(attack_weakest).targets([0, 1]) == [2, 3]
    assert Position(blue, red, hp).play(focus_fire).targets([0, 1]) == [2, 2]


@pytest.mark.parametrize("script", [attack_closest, attack_weakest])
def test_with_nobody_in_range_attack_closest_and_weakest_walk_toward_the_closest(script):
    p = Position([(100.0, 300.0)], [(700.0, 300.0), (500.0, 500.0)], hp={1: 1.0})
    assert not p.reach.any() and p.dist[0, 2] < p.dist[0, 1]
    assert p.play(script).targets([0]) == [2]


# --- kiter ------------------------------------------------------------------------------------------
def test_kiter_shoots_when_its_weapon_is_ready():
    assert Position([(100.0, 300.0)], [(200.0, 300.0)]).play(kiter).targets([0]) == [1]


def test_kiter_backs_away_from_the_closest_enemy_during_its_cooldown():
    p = Position([(300.0, 300.0)], [(400.0, 300.0), (300.0, 500.0)])
    p.u[0, COOLDOWN] = 10.0
    p.play(kiter)
    assert p.u[0, ORDER] == ORDER_MOVE
    assert (p.u[0, ORDER_X], p.u[0, ORDER_Y]) == pytest.approx((300.0 - KITE_STEP, 300.0))


def test_kiter_keeps_attacking_while_locked_after_a_shot():
    p = Position([(300.0, 300.0)], [(400.0, 300.0)])
    p.u[0, COOLDOWN], p.u[0, LOCK] = 12.0, 4.0
    assert p.play(kiter).targets([0]) == [1]


def test_kiter_with_nobody_in_range_walks_toward_the_closest():
    p = Position([(100.0, 300.0)], [(700.0, 300.0), (500.0, 300.0)])
    p.u[0, COOLDOWN] = 10.0
    assert p.play(kiter).targets([0]) == [2]


# --- random -----------------------------------------------------------------------------------------
def test_random_picks_each_enemy_or_a_nearby_move_point_uniformly():
    counts = np.zeros(4)
    for seed in range(4000):
        p = Position([(300.0, 300.0)], [(600.0, 200.0), (600.0, 300.0), (600.0, 400.0)])
        p.rng = new_state(seed, 0, BLUE_STREAM)
        p.play(random_player)
        if p.u[0, ORDER] == ORDER_MOVE:
            counts[3] += 1
            assert np.hypot(p.u[0, ORDER_X] - 300.0, p.u[0, ORDER_Y] - 300.0) <= RANDOM_MOVE
        else:
            counts[p.targets([0])[0] - 1] += 1
    assert np.allclose(counts / counts.sum(), 0.25, atol=0.03), counts


def test_random_decides_every_interval_or_at_once_when_its_target_dies():
    p = Position([(300.0, 300.0)], [(600.0, 200.0), (600.0, 400.0)])
    p.play(random_player, frame=0)
    first = p.u[0, [ORDER, ORDER_TARGET, ORDER_X, ORDER_Y]].copy()
    for frame in range(1, RANDOM_INTERVAL):
        p.play(random_player, frame=frame)
        assert (p.u[0, [ORDER, ORDER_TARGET, ORDER_X, ORDER_Y]] == first).all()
    # its target dies mid-interval: it picks again at once, among the living
    p.u[0, ORDER], p.u[0, ORDER_TARGET] = ORDER_ATTACK, 1
    p.u[1, ALIVE], p.u[1, HP] = 0.0, 0.0
    p.refresh()
    p.play(random_player, frame=RANDOM_INTERVAL + 3)
    assert p.u[0, ORDER] == ORDER_MOVE or p.targets([0]) == [2]


# --- legacy_builtin (the first version's builtin; builtin itself: tests/test_builtin.py) -------------
def test_legacy_builtin_with_no_enemy_within_acquisition_range_attack_moves_to_the_enemy_centroid():
    p = Position([(100.0, 300.0)], [(700.0, 200.0), (800.0, 500.0)])
    p.play(legacy_builtin, frame=0)
    assert p.u[0, ORDER] == ORDER_MOVE
    assert (p.u[0, ORDER_X], p.u[0, ORDER_Y]) == pytest.approx((750.0, 350.0))


def test_legacy_builtin_takes_the_closest_enemy_within_acquisition_range_and_keeps_it():
    p = Position([(100.0, 300.0)], [(230.0, 300.0), (200.0, 420.0)], hp={1: 40.0, 2: 5.0})
    assert p.play(legacy_builtin, frame=0).targets([0]) == [1]  # the closest, not the weakest
    # an enemy now comes closer than the target, which stays in range: the unit sticks to its target
    p.u[2, X], p.u[2, Y] = 200.0, 300.0
    p.refresh()
    assert p.dist[0, 2] < p.dist[0, 1] and p.reach[0, 1]
    assert p.play(legacy_builtin, frame=15).targets([0]) == [1]
    # the target dies: it switches at once to the closest within acquisition range
    p.u[1, ALIVE], p.u[1, HP] = 0.0, 0.0
    p.refresh()
    assert p.play(legacy_builtin, frame=16).targets([0]) == [2]


def test_legacy_builtin_retaliates_and_friends_within_96_px_join_but_not_farther_ones():
    # blue 0 is hit by red 5; blue 1 is 50 px from it, blue 2 is 300 px away; reds 3, 4 are far
    blue = [(300.0, 300.0), (300.0, 350.0), (300.0, 600.0)]
    red = [(900.0, 100.0), (900.0, 700.0), (420.0, 300.0)]
    # frame 1 is not a rescan frame for any of them (rescans every 15 frames, staggered by row),
    # so without the hit none would pick red 5 although it is within acquisition range
    quiet = Position(blue, red).play(legacy_builtin, frame=1)
    assert [quiet.u[i, ORDER] for i in range(3)] == [ORDER_MOVE] * 3
    p = Position(blue, red)
    p.ev[0, RECEIVED], p.ev[0, HIT_BY] = 6.0, 5
    p.play(legacy_builtin, frame=1)
    assert p.targets([0, 1]) == [5, 5]
    assert p.u[2, ORDER] == ORDER_MOVE


def test_every_script_gives_orders_only_to_its_own_living_units():
    for name in SCRIPTS:
        p = Position(BLUE3, [(240.0, 200.0), (240.0, 270.0), (500.0, 232.0)])
        p.u[1, ALIVE], p.u[1, HP] = 0.0, 0.0
        p.refresh()
        from starcraft_rl.sim.scripts import run_script

        run_script(script_index(name), p.u, p.ev, RED, TABLE, p.reach, p.dist, p.mem, p.rng, 0)
        assert (p.u[:3, ORDER] == ORDER_STOP).all(), name  # blue untouched
        for i in range(3, 6):
            if p.u[i, ORDER] == ORDER_ATTACK:
                target = int(p.u[i, ORDER_TARGET])
                assert p.u[target, ALIVE] == 1.0 and target < 3, name


# --- no_overkill -------------------------------------------------------------------------------------
# three blue marines in a column, three red ones facing them 140 px away: each blue reaches the red
# one level with it and its neighbour, not the far one (checked in each test)
RED3 = [(240.0, 200.0), (240.0, 232.0), (240.0, 264.0)]


def test_no_overkill_assigns_one_shot_each_and_leaves_a_covered_enemy():
    # red 4 has 12 hit points, two shots of 6: blue 0 and 1 take it, blue 2 takes its closest
    # uncovered one in reach (red 5); attack_weakest sends all three at red 4
    p = Position(BLUE3, RED3, hp={4: 12.0})
    assert p.reach[:3, 4].all() and p.reach[2, 5] and not p.reach[2, 3]
    assert p.play(no_overkill).targets([0, 1, 2]) == [4, 4, 5]
    assert p.mem[:3, MEM_TARGET].tolist() == [4.0, 4.0, 5.0]  # kept from now on
    assert Position(BLUE3, RED3, hp={4: 12.0}).play(attack_weakest).targets([0, 1, 2]) == [4, 4, 4]


def test_no_overkill_ranks_by_hit_points_left_after_the_assigned_damage():
    # red 3 (18 hp) has a bullet of blue 2 in flight: 12 left, fewer than red 4's 16
    p = Position(BLUE3, RED3, hp={3: 18.0, 4: 16.0})
    p.u[2, BULLET_TARGET] = 3.0
    assert p.reach[0, 3] and p.reach[0, 4]
    assert p.play(no_overkill).targets([0]) == [3]


def test_no_overkill_counts_bullets_in_flight_even_of_the_dead():
    # red 4 (6 hp) will die of blue 2's bullet, though blue 2 has just died: nobody else shoots it
    p = Position(BLUE3, RED3, hp={4: 6.0, 3: 40.0})
    p.u[2, BULLET_TARGET] = 4.0
    p.u[2, ALIVE], p.u[2, HP] = 0.0, 0.0
    p.refresh()
    assert p.play(no_overkill).targets([0, 1]) == [3, 3]
    assert p.u[2, ORDER] == ORDER_STOP  # the dead get no order


def test_no_overkill_keeps_its_target_while_it_lives_and_counts_the_keepers_first():
    # blue 2 keeps red 3 (6 hp; out of its reach: it chases), so blue 0, choosing first in row order,
    # leaves red 3 to it; blue 1 keeps red 5 although red 3 and red 4 are weaker
    p = Position(BLUE3, RED3, hp={3: 6.0, 4: 20.0})
    assert not p.reach[2, 3]
    p.mem[2, MEM_TARGET], p.mem[1, MEM_TARGET] = 3.0, 5.0
    assert p.play(no_overkill).targets([0, 1, 2]) == [4, 5, 3]
    p.u[5, ALIVE], p.u[5, HP] = 0.0, 0.0  # blue 1's target dies: it chooses again
    p.refresh()
    assert p.play(no_overkill).targets([0, 1, 2]) == [4, 4, 3]
    assert p.mem[1, MEM_TARGET] == 4.0


def test_no_overkill_stands_when_every_enemy_in_reach_is_covered():
    # blue 0 reaches red 3 and red 4 only; both are covered by bullets in flight
    p = Position(BLUE3, RED3, hp={3: 6.0, 4: 6.0})
    assert p.reach[0, 3] and p.reach[0, 4] and not p.reach[0, 5]
    p.u[1, BULLET_TARGET], p.u[2, BULLET_TARGET] = 3.0, 4.0
    p.play(no_overkill)
    assert p.u[0, ORDER] == ORDER_STOP and p.mem[0, MEM_TARGET] == -1.0


def test_no_overkill_with_nobody_in_reach_walks_toward_the_closest_without_keeping_it():
    p = Position([(100.0, 300.0)], [(700.0, 300.0), (500.0, 500.0)], hp={1: 1.0})
    assert not p.reach.any() and p.dist[0, 2] < p.dist[0, 1]
    assert p.play(no_overkill).targets([0]) == [2]
    assert p.mem[0, MEM_TARGET] == -1.0


# --- weakest_closest ----------------------------------------------------------------------------------
def test_weakest_closest_all_attack_the_weakest_enemy_even_out_of_reach():
    p = Position(BLUE3, [(240.0, 200.0), (240.0, 270.0), (700.0, 232.0)], hp={4: 10.0, 5: 6.0})
    assert not p.reach[:3, 5].any()
    assert p.play(weakest_closest).targets([0, 1, 2]) == [5, 5, 5]
    assert Position(BLUE3, [(240.0, 200.0), (240.0, 270.0), (700.0, 232.0)],
                    hp={4: 10.0, 5: 6.0}).play(focus_fire).targets([0, 1, 2]) == [4, 4, 4]  # reach only


def test_weakest_closest_breaks_ties_by_distance_to_our_centroid_then_row():
    # red 4 is closest to the centroid (100, 232): 105 px against red 3's 108; red 3 is closer to blue 0
    p = Position(BLUE3, [(200.0, 190.0), (205.0, 232.0), (240.0, 264.0)])
    assert p.dist[0, 3] < p.dist[0, 4]
    assert p.play(weakest_closest).targets([0, 1, 2]) == [4, 4, 4]
    q = Position(BLUE3, [(200.0, 200.0), (200.0, 264.0), (600.0, 232.0)])  # 3 and 4 equally far
    assert q.play(weakest_closest).targets([0, 1, 2]) == [3, 3, 3]


def test_weakest_closest_reads_no_memory_and_no_hit_points_of_its_own():
    p = Position(BLUE3, RED3, hp={4: 30.0})
    before = p.mem.copy()
    p.play(weakest_closest)
    q = Position(BLUE3, RED3, hp={4: 30.0, 0: 5.0, 1: 7.0})
    q.u[0, BULLET_TARGET] = 3.0
    q.play(weakest_closest)
    assert p.targets([0, 1, 2]) == q.targets([0, 1, 2]) == [4, 4, 4]
    np.testing.assert_array_equal(p.mem, before)


# --- mirror matches -----------------------------------------------------------------------------------
@pytest.mark.parametrize("script", SCRIPTS)
def test_a_script_against_itself_from_mirrored_starts_is_even(script):
    games = 3000
    sc = scenario_array(make_scenario("3v3", mirror=True))
    k = script_index(script)
    outcome = play_scripted_games(5, np.arange(games, dtype=np.int64), Game(sc, TABLE, 2400, 0), k, k)[:, R_OUTCOME]
    wins, losses = int((outcome == 1).sum()), int((outcome == -1).sum())
    decided = wins + losses
    z = NormalDist().inv_cdf(0.995)  # a 99% band around 0.5 (normal approximation of the binomial)
    half = z * 0.5 / np.sqrt(decided)
    # enough decided games for the band to mean something (kiters mirrored, each backing off while
    # it cools down, draw about 70 % of these games by the time limit with timing=engine)
    assert decided >= 500, f"{script}: {games - decided} draws of {games}"
    assert abs(wins / decided - 0.5) <= half, f"{script}: blue won {wins} of {decided} decided games"


def test_living_centroid_is_the_mean_of_the_living_in_row_order():
    u = place_units([(10.0, 20.0), (40.5, 60.0), (100.0, 7.0)], [(300.0, 200.0), (330.0, 260.0)], TABLE)
    u[1, ALIVE] = 0.0
    # summed in row order, then divided: the scripts' own arithmetic
    assert living_centroid(u, BLUE) == ((10.0 + 100.0) / 2, (20.0 + 7.0) / 2, 2)
    assert living_centroid(u, RED) == ((300.0 + 330.0) / 2, (200.0 + 260.0) / 2, 2)
    u[3:, ALIVE] = 0.0
    assert living_centroid(u, RED) == (0.0, 0.0, 0)
