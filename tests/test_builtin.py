"""``builtin`` (the engine's unit AI, from OpenBW) rule by rule, on hand-built positions, to the
frame; ``builtin_nochase`` where it differs; ``legacy_builtin`` unchanged."""

from __future__ import annotations

import hashlib

import numpy as np
import pytest

from starcraft_rl.sim.battle import (
    ALIVE,
    BLUE,
    HIT_BY,
    ORDER,
    ORDER_ATTACK,
    ORDER_MOVE,
    ORDER_TARGET,
    ORDER_X,
    ORDER_Y,
    RECEIVED,
    RED,
    X,
    Y,
    empty_events,
    place_units,
)
from starcraft_rl.sim.game import play_scripted_games
from starcraft_rl.sim.geometry import update_geometry
from starcraft_rl.sim.rng import BLUE_STREAM, SIM_STREAM, new_state
from starcraft_rl.sim.rules import TIMING_FRAME, tick
from starcraft_rl.sim.scenarios import make_scenario, scenario_array
from starcraft_rl.sim.scripts import (
    MEM_AUTO,
    MEM_FIELDS,
    MEM_FOLLOW_X,
    MEM_FOLLOW_Y,
    MEM_MAIN,
    MEM_OPT,
    MEM_TARGET,
    PURE_SCRIPTS,
    SCRIPTS,
    builtin,
    builtin_nochase,
    legacy_builtin,
    run_script,
    script_index,
)
from starcraft_rl.sim.settings import Game as GameSettingsTuple
from starcraft_rl.sim.units import unit_table

TABLE = unit_table()
WIDTH, HEIGHT = 1400.0, 800.0


class Game:
    """A hand-built battle, its caches and one script memory per team; ``step`` calls the scripts of
    frame ``frame`` (blue's ``script``, red's ``red`` or nothing) and, if asked, plays the tick."""

    def __init__(self, blue, red):
        self.u = place_units(blue, red, TABLE)
        n = len(self.u)
        self.ev = empty_events(n)
        self.reach, self.dist = np.zeros((n, n)), np.zeros((n, n))
        self.mem = {team: np.zeros((n, MEM_FIELDS)) for team in (BLUE, RED)}
        for m in self.mem.values():
            m[:, MEM_TARGET] = -1.0
        self.rng = new_state(0, 0, BLUE_STREAM)
        self.sim = new_state(0, 0, SIM_STREAM)
        self.frame = 0
        self.refresh()

    def refresh(self):
        update_geometry(self.u, TABLE, self.reach, self.dist)

    def step(self, script=builtin, red=None, play=False):
        script(self.u, self.ev, BLUE, TABLE, self.reach, self.dist, self.mem[BLUE], self.rng, self.frame)
        if red is not None:
            red(self.u, self.ev, RED, TABLE, self.reach, self.dist, self.mem[RED], self.rng, self.frame)
        if play:
            tick(self.u, self.ev, TABLE, self.reach, self.dist, WIDTH, HEIGHT, self.sim)
        else:
            self.ev[:] = empty_events(len(self.u))
        self.frame += 1

    def put(self, row, x, y):
        self.u[row, X], self.u[row, Y] = x, y
        self.refresh()

    def target(self, row):
        return int(self.u[row, ORDER_TARGET]) if self.u[row, ORDER] == ORDER_ATTACK else None


FAR_RED = [(1000.0, 300.0), (1000.0, 400.0), (1000.0, 500.0)]
BLUE3 = [(100.0, 300.0), (100.0, 400.0), (100.0, 500.0)]


# --- timers -----------------------------------------------------------------------------------------
def test_orders_run_every_9th_frame_restaggered_at_frame_9_and_every_150_frames():
    g = Game(BLUE3, FAR_RED)  # nobody within acquisition range: nothing but the timers happens
    ran = {i: [] for i in range(3)}
    scans = {i: [] for i in range(3)}
    for _ in range(175):
        f = g.frame
        g.step()
        for i in range(3):
            if g.mem[BLUE][i, MEM_OPT] == 8:
                ran[i].append(f)
            if g.mem[BLUE][i, MEM_MAIN] == 15:
                scans[i].append(f)
    # frame 0: all run (timers start at 0); frame 9: the team's rows 0, 1, 2 get 0, 1, 2
    assert ran[0] == [0, *range(9, 154, 9), 159, 168]  # 153 + 9 = 162 > 159: restaggered to 0
    assert ran[1] == [0, *range(10, 155, 9), 160, 169]
    assert ran[2] == [0, *range(11, 156, 9), 161, 170]
    # attack-move scans: main_order_timer 15, looked at only on order frames: every 18th frame
    assert scans[0] == [0, *range(18, 154, 18), 159]  # 144 + 18 = 162: the restagger moves it to 159
    assert scans[2][:5] == [0, 20, 38, 56, 74]


def test_an_attack_moving_unit_takes_an_enemy_entering_acquisition_range_at_its_next_scan():
    g = Game([(100.0, 300.0)], [(1000.0, 300.0)])
    for _ in range(5):
        g.step()
    g.put(1, 240.0, 300.0)  # box distance 123: within acquisition (and weapon) range
    while g.frame < 18:
        g.step()
        assert g.u[0, ORDER] == ORDER_MOVE, g.frame  # scans at frames 0 and 18 only
    g.step()  # frame 18
    assert g.target(0) == 1 and g.mem[BLUE][0, MEM_OPT] == 0  # the new order runs at frame 19


def test_the_attack_move_point_is_the_enemy_start_centre_fixed_for_the_game():
    g = Game([(100.0, 300.0)], [(700.0, 200.0), (800.0, 500.0)])
    g.step()
    assert g.u[0, ORDER] == ORDER_MOVE and (g.u[0, ORDER_X], g.u[0, ORDER_Y]) == (750.0, 350.0)
    g.put(1, 1100.0, 700.0)  # the enemy moves: the point stays
    g.step()
    assert (g.u[0, ORDER_X], g.u[0, ORDER_Y]) == (750.0, 350.0)


def test_arrived_with_nothing_to_fight_it_attack_moves_on_to_the_nearest_enemy():
    g = Game([(100.0, 300.0)], [(500.0, 100.0), (1000.0, 600.0)])
    g.step()  # frame 0: the point (750, 350)
    g.put(0, 760.0, 360.0)  # within a tile of it; both enemies beyond acquisition range
    while g.frame < 18:
        g.step()
        assert (g.u[0, ORDER_X], g.u[0, ORDER_Y]) == (750.0, 350.0)
    g.step()  # frame 18: its scan finds it arrived
    assert g.u[0, ORDER] == ORDER_MOVE and (g.u[0, ORDER_X], g.u[0, ORDER_Y]) == (1000.0, 600.0)


# --- keeping and following a target ----------------------------------------------------------------
@pytest.mark.parametrize("script", [builtin, builtin_nochase])
def test_a_target_that_walks_out_of_range_is_kept_and_followed(script):
    # blue 0 takes red 1 (box distance 123) at frame 0; red turns round (56 degrees a frame) and
    # walks east, out of range from frame 5 on; builtin follows it, builtin_nochase drops it at its
    # next order frame (9: the restagger gives row 0 timer 0)
    g = Game([(100.0, 300.0)], [(240.0, 300.0)])
    g.step(script, play=True)
    assert g.target(0) == 1
    g.u[1, ORDER], g.u[1, ORDER_X], g.u[1, ORDER_Y] = ORDER_MOVE, 1300.0, 300.0
    left, dropped = None, None
    for _ in range(60):
        f = g.frame
        if left is None and not g.reach[0, 1]:
            left = f
        g.step(script, play=True)
        if dropped is None and g.target(0) is None:
            dropped = f
    assert left == 5
    if script is builtin:
        assert dropped is None and g.mem[BLUE][0, MEM_TARGET] == 1
        assert g.u[0, X] > 300.0  # it walked after it
        assert (g.mem[BLUE][0, MEM_FOLLOW_X], g.mem[BLUE][0, MEM_FOLLOW_Y]) != (0.0, 0.0)
    else:
        assert dropped == 9


@pytest.mark.parametrize(("script", "kept"), [(builtin, True), (builtin_nochase, False)])
def test_out_of_range_at_an_order_frame_builtin_keeps_nochase_drops(script, kept):
    g = Game([(100.0, 300.0)], [(240.0, 300.0)])
    g.step(script)  # frame 0: takes red 1
    g.step(script)  # frame 1: its attack runs (activate_next_order), target in range
    assert g.target(0) == 1
    g.put(1, 330.0, 300.0)  # out of weapon and acquisition range, in sight (230 - 17 = 213 px)
    while g.frame < 9:  # frame 1 ran its order; the restagger at frame 9 gives row 0 timer 0
        g.step(script)
        assert g.target(0) == 1, g.frame  # the order stands between order frames
    g.step(script)  # frame 9
    if kept:
        assert g.target(0) == 1
    else:
        assert g.target(0) is None and g.u[0, ORDER] == ORDER_MOVE and g.mem[BLUE][0, MEM_OPT] == 0


def test_legacy_builtin_drops_it_at_once():
    g = Game([(100.0, 300.0)], [(240.0, 300.0)])
    g.step(legacy_builtin)
    assert g.target(0) == 1
    g.put(1, 330.0, 300.0)
    g.step(legacy_builtin)
    assert g.u[0, ORDER] == ORDER_MOVE


def test_an_out_of_range_target_gives_way_to_an_enemy_within_acquisition_range():
    g = Game([(100.0, 300.0)], [(240.0, 300.0), (1000.0, 700.0)])
    g.step()
    g.step()
    g.put(1, 330.0, 300.0)  # the target leaves range, red 2 comes within it
    g.put(2, 100.0, 400.0)
    while g.frame < 9:
        g.step()
        assert g.target(0) == 1
    g.step()  # frame 9
    assert g.target(0) == 2


def test_an_invisible_target_far_away_is_walked_after_to_its_last_point_then_dropped():
    g = Game([(100.0, 300.0)], [(700.0, 300.0)])  # 600 px: out of sight (224) and of 14 tiles (448)
    g.step()  # frame 0: the point is the enemy's start, nothing acquired
    m = g.mem[BLUE]
    m[0, MEM_TARGET] = 1.0
    m[0, MEM_FOLLOW_X], m[0, MEM_FOLLOW_Y] = 200.0, 300.0  # where it last followed it
    m[0, MEM_OPT] = 0.0
    g.step()  # frame 1, an order frame: it walks on to its last follow point
    assert g.u[0, ORDER] == ORDER_MOVE and (g.u[0, ORDER_X], g.u[0, ORDER_Y]) == (200.0, 300.0)
    assert m[0, MEM_TARGET] == 1
    g.put(0, 200.0, 300.0)
    m[0, MEM_OPT] = 0.0
    g.step()  # there: it drops the target and attack-moves again
    assert m[0, MEM_TARGET] == -1 and (g.u[0, ORDER_X], g.u[0, ORDER_Y]) == (700.0, 300.0)
    # within sight of a friend it would have been followed
    g = Game([(100.0, 300.0), (520.0, 300.0)], [(700.0, 300.0)])
    g.step()
    g.mem[BLUE][0, MEM_TARGET], g.mem[BLUE][0, MEM_OPT] = 2.0, 0.0
    g.step()
    assert g.target(0) == 2


# --- retaliation ------------------------------------------------------------------------------------
def test_a_hit_unit_and_friends_within_the_96_px_box_retaliate_at_their_next_order_frame():
    # blue 0 is hit by red 5 (out of their acquisition range); blue 1 is 100 px below (its box
    # meets the 96 px box), blue 2 is 300 px away; reds 3, 4 are far
    blue = [(300.0, 300.0), (300.0, 400.0), (300.0, 600.0)]
    red = [(1000.0, 100.0), (1000.0, 700.0), (480.0, 300.0)]
    g = Game(blue, red)
    g.step()  # frame 0: everyone's order ran
    g.ev[0, RECEIVED], g.ev[0, HIT_BY] = 6.0, 5
    g.step()  # frame 1: the hit sets the auto targets; no order frame until 9 (rows 0, 1) and 11
    assert list(g.mem[BLUE][:3, MEM_AUTO]) == [6.0, 6.0, 0.0]
    assert [g.u[i, ORDER] for i in range(3)] == [ORDER_MOVE] * 3
    while g.frame < 9:
        g.step()
    g.step()  # frame 9: row 0's order frame
    assert g.target(0) == 5 and g.u[1, ORDER] == ORDER_MOVE
    g.step()  # frame 10: row 1's
    assert g.target(1) == 5 and g.u[2, ORDER] == ORDER_MOVE
    while g.frame < 40:
        g.step()
    assert g.u[2, ORDER] == ORDER_MOVE


def test_an_attacker_in_range_replaces_an_out_of_range_target_but_not_one_in_range():
    for in_range, expect in ((False, 2), (True, 1)):
        g = Game([(100.0, 300.0)], [(240.0, 300.0), (1000.0, 600.0), (1000.0, 700.0)])
        g.step()
        g.step()
        assert g.target(0) == 1
        if not in_range:
            g.put(1, 330.0, 300.0)
        g.put(2, 100.0, 420.0)  # the attacker: box distance 100
        g.put(3, 100.0, 370.0)  # closer (50), but not the attacker
        g.ev[0, RECEIVED], g.ev[0, HIT_BY] = 6.0, 2
        while g.frame < 9:
            g.step()
        assert g.target(0) == 1
        g.step()  # frame 9
        assert g.target(0) == expect, in_range


# --- the registry and the old rule ------------------------------------------------------------------
def test_the_new_scripts_are_appended_and_impure():
    assert SCRIPTS[6:8] == ("legacy_builtin", "builtin_nochase") and SCRIPTS[10] == "builtin_guard"
    assert not {script_index("builtin"), 6, 7, 10} & set(PURE_SCRIPTS)
    g = Game([(100.0, 300.0)], [(240.0, 300.0)])
    run_script(7, g.u, g.ev, BLUE, TABLE, g.reach, g.dist, g.mem[BLUE], g.rng, 0)
    assert g.target(0) == 1


# results of the first version's builtin (commit 5f2773f), seed 0, time limit 2400
LEGACY = [("3v3", "focus_fire", "legacy_builtin", 300, "1d9cadce688a353a"),
          ("6v6", "legacy_builtin", "kiter", 100, "209213c9ca667ce9"),
          ("6v6", "legacy_builtin", "legacy_builtin", 100, "ceb3f09d9fbac0d5")]


@pytest.mark.parametrize(("scenario", "blue", "red", "games", "digest"), LEGACY)
def test_legacy_builtin_plays_the_first_versions_games_bit_for_bit(scenario, blue, red, games, digest):
    # under the rules of run format 1 (sim/settings.py: the line start, timing=frame, no latency)
    sc = scenario_array(make_scenario(scenario, formation="line"))
    out = play_scripted_games(0, np.arange(games, dtype=np.int64), GameSettingsTuple(sc, TABLE, 2400, 0, TIMING_FRAME),
                              script_index(blue), script_index(red))
    assert hashlib.sha256(out.tobytes()).hexdigest()[:16] == digest


# --- the case ---------------------------------------------------------------------------------
@pytest.mark.parametrize(("script", "kills"), [(builtin, 2), (legacy_builtin, 0)])
def test_against_a_team_split_into_two_corners_builtin_hunts_both_down(script, kills):
    # two red marines that never move nor shoot, in opposite corners: the start centre lies between
    # them, out of everyone's range; builtin arrives there, goes on to the nearest, then the other
    g = Game([(700.0, 150.0), (700.0, 650.0)], [(60.0, 60.0), (1340.0, 740.0)])
    for _ in range(1500):
        g.step(script, play=True)
    assert int((g.u[2:, ALIVE] == 0.0).sum()) == kills
