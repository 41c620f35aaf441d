"""``timing=engine`` frame by frame (sim/rules.py engine_orders; docs/engine-timing.md): the order
timer, committed shots and remembered chases, as OpenBW's bwgame.h runs them, for any controller.

Two marines, hand placed: M (row 0) attacks T (row 1). Ranges: marines side by side are in range up
to 145 px between centres (tests/test_sim_rules.py)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from starcraft_rl.sim.battle import (
    ALIVE,
    COOLDOWN,
    DEST_X,
    DEST_Y,
    HP,
    LIST_RANK,
    ORDER,
    ORDER_ATTACK,
    ORDER_MOVE,
    ORDER_STOP,
    ORDER_TARGET,
    ORDER_TIMER,
    ORDER_X,
    ORDER_Y,
    RED,
    SHOTS,
    TEAM,
    WINDUP,
    X,
    Y,
    empty_events,
    place_units,
)
from starcraft_rl.sim.game import new_record, record_scripted_game
from starcraft_rl.sim.geometry import in_weapon_range, update_geometry
from starcraft_rl.sim.rng import SIM_STREAM, new_state
from starcraft_rl.sim.rules import (
    ORDER_PROCESS_CYCLE,
    RESTAGGER_FIRST,
    TIMING_ENGINE,
    TIMING_FRAME,
    tick,
)
from starcraft_rl.sim.scenarios import game_of
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.settings import GameSettings
from starcraft_rl.sim.units import ENGINE_FIRST_SHOT, SPEED, unit_table

TABLE = unit_table()
ARENA = 2000.0
START = 20  # the first frame played: far from the re-stagger frames (9, 159, ...)
CYCLE = ORDER_PROCESS_CYCLE + 1  # an undisturbed order runs every 9th frame


class Duel:
    """M (row 0, blue) and T (row 1, red), ticked with a timing; M's order is written before every
    tick, as a controller repeating its command does (no new order unless it changes)."""

    def __init__(self, m_x: float, t_x: float, timing: int = TIMING_ENGINE, y: float = 500.0):
        self.u = place_units([(m_x, y)], [(t_x, y)], TABLE, blue_heading=0.0, red_heading=0.0)
        n = len(self.u)
        self.ev = empty_events(n)
        self.reach, self.dist = np.zeros((n, n)), np.zeros((n, n))
        update_geometry(self.u, TABLE, self.reach, self.dist)
        self.rng = new_state(0, 0, SIM_STREAM)
        self.timing = timing
        self.frame = START
        self.m_order = (ORDER_ATTACK, 1)

    def step(self) -> None:
        """One tick; the start of tick ``self.frame`` (its reach) is what its orders see."""
        kind, arg = self.m_order
        self.u[0, ORDER] = kind
        if kind == ORDER_ATTACK:
            self.u[0, ORDER_TARGET] = arg
        tick(self.u, self.ev, TABLE, self.reach, self.dist, ARENA, ARENA, self.rng, self.timing, self.frame)
        self.frame += 1

    def moved(self) -> None:
        update_geometry(self.u, TABLE, self.reach, self.dist)


def attack_starts(cooldowns: list[float]) -> list[int]:
    """Ticks (indices) in which an attack started: the cooldown drawn, from 0 or 1 to 14 or more."""
    return [k for k in range(1, len(cooldowns)) if cooldowns[k] >= 14 and cooldowns[k - 1] <= 1]


# --- 1. the order timer -----------------------------------------------------------------------------
def test_a_unit_walking_into_range_attacks_at_its_next_order_frame_at_every_phase_of_the_timer():
    delays = set()
    for offset in range(CYCLE):
        # M's new order runs in tick 0, so its order frames are ticks 0, 9, 18, ...
        d = Duel(500.0, 500.0 + 145.0 + 4.0 * (8 + offset) + 1.0)
        first_reach, start, xs = None, None, []
        for k in range(60):
            if first_reach is None and d.reach[0, 1] == 1.0:
                first_reach = k
            xs.append(d.u[0, X])
            before = d.u[0, COOLDOWN]
            d.step()
            if start is None and d.u[0, COOLDOWN] >= 14 and before == 0.0:
                start = k
        assert first_reach is not None and start is not None
        expected = -(-first_reach // CYCLE) * CYCLE  # the first order frame at or after it
        assert start == expected, (offset, first_reach, start)
        # it walked on at full speed until that order frame, then stood
        assert xs[start] - xs[first_reach] == pytest.approx(TABLE[0, SPEED] * (start - first_reach))
        delays.add(start - first_reach)
    assert delays == set(range(CYCLE))  # 0 to 8 frames late, every phase met once


def test_timing_frame_attacks_the_frame_the_target_is_in_range():
    d = Duel(500.0, 500.0 + 145.0 + 4.0 * 10 + 1.0, timing=TIMING_FRAME)
    for k in range(40):
        if d.reach[0, 1] == 1.0:
            break
        d.step()
    d.step()
    assert d.u[0, WINDUP] > 0  # the frame rules start at once


def test_a_fighting_unit_attacks_the_frame_its_cooldown_ends():
    d = Duel(500.0, 600.0)
    cooldowns, shots = [], []
    for _ in range(200):
        d.step()
        cooldowns.append(d.u[0, COOLDOWN])
        shots.append(d.ev[0, SHOTS])
        d.u[1, HP] = 40.0  # T never dies
    starts = attack_starts(cooldowns)
    assert len(starts) >= 10
    for a, b in itertools.pairwise(starts):
        assert b - a == cooldowns[a]  # the next attack starts exactly when the cooldown drawn reaches 0
    fired = [k for k, s in enumerate(shots) if s > 0]
    first = next(k for k in range(len(cooldowns)) if cooldowns[k] >= 14)
    assert fired[0] == first + TABLE[0, ENGINE_FIRST_SHOT]  # a first attack fires 2 frames after its start
    assert fired[1:] == starts[: len(fired) - 1]  # a repeated attack fires in its start frame


def test_a_command_equal_to_the_order_is_no_new_order():
    d = Duel(500.0, 1500.0)  # far out of range: a chase
    timers = []
    for _ in range(30):
        d.step()  # the same attack order written before every tick
        timers.append(d.u[0, ORDER_TIMER])
    assert timers[:CYCLE + 1] == [8, 7, 6, 5, 4, 3, 2, 1, 0, 8]


def test_the_order_timers_are_restaggered_by_the_unit_list():
    u = place_units([(300.0, 300.0 + 30 * k) for k in range(6)], [(1500.0, 300.0 + 30 * k) for k in range(6)], TABLE)
    u[:, LIST_RANK] = [5, 3, 11, 0, 7, 1, 2, 10, 4, 9, 6, 8]
    u[4, ALIVE] = 0.0  # a dead unit has no place in the list of living units
    ev, reach, dist = empty_events(12), np.zeros((12, 12)), np.zeros((12, 12))
    update_geometry(u, TABLE, reach, dist)
    tick(u, ev, TABLE, reach, dist, ARENA, ARENA, new_state(0, 0, SIM_STREAM), TIMING_ENGINE, RESTAGGER_FIRST)
    living = [i for i in range(12) if i != 4]
    by_rank = sorted(living, key=lambda i: u[i, LIST_RANK])
    # set to 0, 1, ..., 7, 0, ... in list order, then the order ran (0 -> 8) or counted down
    for place, i in enumerate(by_rank):
        v = place % 8
        assert u[i, ORDER_TIMER] == (ORDER_PROCESS_CYCLE if v == 0 else v - 1), (i, place)


# --- 2. a started attack is fired ------------------------------------------------------------------
def _start_first_attack(timing: int) -> Duel:
    d = Duel(500.0, 645.0, timing=timing)  # in range by 0 px
    while d.u[0, WINDUP] == 0.0:
        d.step()
    return d


@pytest.mark.parametrize(("timing", "fired"), [(TIMING_ENGINE, True), (TIMING_FRAME, False)])
def test_a_target_stepping_out_of_range_during_the_wind_up_is_still_hit(timing, fired):
    d = _start_first_attack(timing)
    d.u[1, X] += 8.0  # T steps out of range
    d.moved()
    assert d.reach[0, 1] == 0.0
    shots = 0
    hp = d.u[1, HP]
    for _ in range(4):
        d.step()
        shots += d.ev[0, SHOTS]
    assert (shots == 1) == fired
    assert (d.u[1, HP] < hp) == fired


def test_a_target_that_dies_before_the_shot_is_not_shot_and_the_cooldown_stays():
    d = _start_first_attack(TIMING_ENGINE)
    c = d.u[0, COOLDOWN]
    d.u[1, HP] = 0.0
    d.u[1, ALIVE] = 0.0  # killed by someone else
    d.step()
    assert d.ev[0, SHOTS] == 0 and d.u[0, WINDUP] == 0.0 and d.u[0, ORDER] == ORDER_STOP
    assert d.u[0, COOLDOWN] == c - 1


def test_a_new_order_before_the_shot_cancels_it_and_the_cooldown_stays():
    d = _start_first_attack(TIMING_ENGINE)
    c = d.u[0, COOLDOWN]
    d.m_order = (ORDER_MOVE, 0)
    d.u[0, ORDER_X], d.u[0, ORDER_Y] = 100.0, 500.0
    shots = 0
    for _ in range(4):
        d.step()
        shots += d.ev[0, SHOTS]
    assert shots == 0
    assert d.u[0, COOLDOWN] == c - 4


# --- 3. a chase follows a remembered point ------------------------------------------------------------
def test_a_chaser_walks_to_a_point_refreshed_every_18_frames():
    d = Duel(500.0, 900.0)
    d.u[1, ORDER], d.u[1, ORDER_X], d.u[1, ORDER_Y] = ORDER_MOVE, 1900.0, 500.0  # T walks away
    refreshes, dest = [], None
    for k in range(80):
        t_at_start = (d.u[1, X], d.u[1, Y])
        d.step()
        here = (d.u[0, DEST_X], d.u[0, DEST_Y])
        if here != dest:
            refreshes.append(k)
            assert here == t_at_start  # where the target was at that order frame
            dest = here
    assert refreshes == [0, 18, 36, 54, 72]  # move_target_timer 15, seen on the 9-frame cycle


def test_a_stopped_unit_waits_for_its_chase_timer():
    d = Duel(500.0, 1000.0)  # out of range: M chases
    while d.reach[0, 1] == 0.0 or d.u[0, COOLDOWN] == 0.0:
        d.step()
        d.u[1, HP] = 40.0
    # M has just stood (stop_unit: chase timer 15) and attacked; T steps out at once
    stop_frame = d.frame - 1
    d.u[1, X] += 40.0
    d.moved()
    first_move = None
    for _ in range(40):
        was = d.u[0, X]
        d.step()
        if first_move is None and d.u[0, X] != was:
            first_move = d.frame - 1
    # the order frames after the stop are stop + 9 (chase timer 6: no refresh; M walks to its own
    # position, i.e. stands) and stop + 18 (timer 0: the destination is refreshed and M walks)
    assert first_move == stop_frame + 2 * CYCLE


# --- the recordings: kiter against attack_closest ---------------------------------------------------
@pytest.mark.parametrize("scenario", ["3v3", "6v6"])
def test_recorded_games_leave_no_started_attack_unfired_and_spread_first_contact(scenario):
    game = game_of(GameSettings(scenario))
    n = sum(game.sc[:2].astype(int))
    unfired, starts, delays = 0, 0, []
    for index in range(4):
        rec = new_record(game.time_limit + 1, n)
        result = record_scripted_game(0, index, game, script_index("kiter"), script_index("attack_closest"), rec)
        frames = int(result[1])
        b, e = rec.battle[: frames + 1], rec.events[: frames + 1]
        for i in range(n):
            first_in_range = None
            for f in range(1, frames + 1):
                if b[f, i, WINDUP] > 0 and b[f - 1, i, WINDUP] == 0:  # a first attack started in tick f-1
                    starts += 1
                    j = int(b[f, i, ORDER_TARGET])
                    shot_at = f + int(TABLE[0, ENGINE_FIRST_SHOT])  # the row its shot event is in
                    if shot_at > frames:
                        continue
                    same = all(b[g, i, ORDER] == ORDER_ATTACK and b[g, i, ORDER_TARGET] == j
                               and b[g, i, ALIVE] == 1 and b[g, j, ALIVE] == 1 for g in range(f, shot_at + 1))
                    if same and e[shot_at, i, SHOTS] == 0:
                        unfired += 1
                # first contact of an attack_closest unit (red): its target in range at the start of tick
                # f - 1, its weapon ready; the delay to its attack's start, the target unchanged
                if first_in_range is None and b[f - 1, i, TEAM] == RED and b[f - 1, i, ORDER] == ORDER_ATTACK:
                    j = int(b[f - 1, i, ORDER_TARGET])
                    if in_weapon_range(b[f - 1, i, X], b[f - 1, i, Y], b[f - 1, j, X], b[f - 1, j, Y], TABLE, 0, 0):
                        first_in_range = f - 1
                        start = next((g for g in range(f, frames + 1) if b[g, i, COOLDOWN] > b[g - 1, i, COOLDOWN]
                                      or b[g, i, ORDER_TARGET] != j), None)
                        if start is not None and b[start, i, ORDER_TARGET] == j and b[f - 1, i, COOLDOWN] == 0:
                            delays.append(start - 1 - first_in_range)
    assert starts > 0 and unfired == 0
    assert len(delays) >= 8 and max(delays) <= 8  # 0-8 frames: the next order frame
    assert len(set(delays)) >= 4  # first contacts fall at several phases of the order timer


def test_the_zerglings_order_runs_in_every_frame_its_weapon_is_ready():
    # update_unit_values (l. 1221-1222): a zergling whose weapon is ready has order timer 0, so its order
    # runs in that frame; a marine's timer counts down. (A second row with the marine's numbers and the
    # zergling's rule, so that the rule alone differs; tests/test_unit_types.py plays the zergling's row.)
    from starcraft_rl.sim.battle import SEEN_ORDER, SEEN_TARGET, TYPE
    from starcraft_rl.sim.rules import engine_quiet_ticks
    from starcraft_rl.sim.units import ORDER_ON_READY

    table = np.vstack([TABLE, TABLE])
    table[1, ORDER_ON_READY] = 1.0
    u = place_units([(100.0, 500.0), (100.0, 560.0)], [(900.0, 500.0)], table)
    u[1, TYPE] = 1.0
    # everyone stopped: quiet ticks, but not with the rule, which the shortcut does not foresee
    still = np.zeros((3, 3))
    assert engine_quiet_ticks(u, np.vstack([TABLE, TABLE]), still, 10, START) == 10
    assert engine_quiet_ticks(u, table, still, 10, START) == 0
    for i in (0, 1):  # chasing red, the order already seen (no new order), its timer at 5
        u[i, ORDER], u[i, ORDER_TARGET], u[i, SEEN_ORDER], u[i, SEEN_TARGET] = ORDER_ATTACK, 2, ORDER_ATTACK, 2
        u[i, ORDER_TIMER] = 5.0
    ev, reach, dist = empty_events(3), np.zeros((3, 3)), np.zeros((3, 3))
    update_geometry(u, table, reach, dist)
    rng = new_state(0, 0, SIM_STREAM)
    tick(u, ev, table, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START)
    assert (u[0, ORDER_TIMER], u[1, ORDER_TIMER]) == (4.0, ORDER_PROCESS_CYCLE)  # the zergling's order ran
    # cooling down, the rule does nothing: both timers count down
    u[1, COOLDOWN], u[1, ORDER_TIMER] = 3.0, 5.0
    tick(u, ev, table, reach, dist, ARENA, ARENA, rng, TIMING_ENGINE, START + 1)
    assert (u[0, ORDER_TIMER], u[1, ORDER_TIMER], u[1, COOLDOWN]) == (3.0, 4.0, 2.0)
    # timing=frame has no order timer: the rule is engine timing's only
    u[1, COOLDOWN], u[1, ORDER_TIMER] = 0.0, 5.0
    tick(u, ev, table, reach, dist, ARENA, ARENA, rng, TIMING_FRAME, START + 2)
    assert u[1, ORDER_TIMER] == 5.0
