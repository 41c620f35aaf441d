"""The simulator's exact shortcuts change no result: skipping pure scripts, random between its
decisions, and quiet frames (sim/game.py), playing quiet ticks at once (rules.quiet_ticks / skip_quiet_ticks), refreshing the
geometry only for the units that moved or died (geometry.refresh_geometry)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from starcraft_rl.sim.battle import (
    ALIVE,
    BLUE,
    BULLET_TARGET,
    BULLET_TIMER,
    DIED,
    HP,
    N_FIELDS,
    ORDER,
    ORDER_STOP,
    RED,
    TEAM,
    TYPE,
    X,
    Y,
    empty_events,
    place_units,
)
from starcraft_rl.sim.game import play_scripted_games
from starcraft_rl.sim.geometry import (
    boxes_overlap,
    centre_distance,
    drop_dead_from_geometry,
    in_weapon_range,
    refresh_geometry,
    update_geometry,
)
from starcraft_rl.sim.rng import BLUE_STREAM, RED_STREAM, SIM_STREAM, new_state
from starcraft_rl.sim.rules import (
    CH_ALIVE,
    CH_EVENTS,
    CH_HP_BLUE,
    CH_HP_RED,
    CH_ORDER,
    CH_POS,
    TIMING_ENGINE,
    TIMING_FRAME,
    engine_quiet_ticks,
    engine_skip_quiet_ticks,
    quiet_ticks,
    skip_quiet_ticks,
    tick,
)
from starcraft_rl.sim.scenarios import make_scenario, reset_battle, scenario_array, shuffle_unit_list
from starcraft_rl.sim.scripts import (
    MEM_FIELDS,
    MEM_NEXT,
    PURE_SCRIPTS,
    RANDOM_INTERVAL,
    SCRIPTS,
    attack,
    is_pure,
    move,
    random_next_decision,
    run_script,
    script_index,
)
from starcraft_rl.sim.settings import Game
from starcraft_rl.sim.units import UNIT_TYPES, unit_table

TABLE = unit_table()
PURE = [SCRIPTS[k] for k in PURE_SCRIPTS]


@pytest.mark.parametrize(("scenario", "games"), [("3v3", 400), ("6v6", 200), ("5v6", 150), ("12v12", 40)])
@pytest.mark.parametrize(("blue", "red"), [*itertools.product(PURE, PURE), ("focus_fire", "builtin"),
                                           ("kiter", "attack_closest"), ("no_overkill", "weakest_closest"),
                                           ("weakest_closest", "builtin"), ("builtin", "no_overkill")])
def test_the_shortcuts_give_the_results_of_playing_every_frame(scenario, games, blue, red):
    sc = scenario_array(make_scenario(scenario))
    idx = np.arange(games, dtype=np.int64)
    b, r = script_index(blue), script_index(red)
    fast = play_scripted_games(3, idx, Game(sc, TABLE, 2400, 0), b, r, True)
    full = play_scripted_games(3, idx, Game(sc, TABLE, 2400, 0), b, r, False)
    np.testing.assert_array_equal(fast, full)


RANDOM_PAIRS = sorted({("random", o) for o in SCRIPTS} | {(o, "random") for o in SCRIPTS})


@pytest.mark.parametrize(("scenario", "games"), [("3v3", 400), ("6v6", 150), ("5v6", 150), ("12v12", 30)])
@pytest.mark.parametrize(("blue", "red"), RANDOM_PAIRS)
def test_random_between_its_decisions_is_skipped_exactly(scenario, games, blue, red):
    # random is called only at its decision frames or when one of its units lost its order, and
    # quiet ticks stop at its next decision: the same orders and the same dice as every frame
    sc = scenario_array(make_scenario(scenario))
    idx = np.arange(games, dtype=np.int64)
    b, r = script_index(blue), script_index(red)
    fast = play_scripted_games(7, idx, Game(sc, TABLE, 2400, 0), b, r, True)
    full = play_scripted_games(7, idx, Game(sc, TABLE, 2400, 0), b, r, False)
    np.testing.assert_array_equal(fast, full)


@pytest.mark.parametrize(("blue", "red"), [("random", "attack_closest"), ("focus_fire", "random"),
                                           ("random", "random")])
def test_random_shortcuts_hold_at_the_time_limit(blue, red):
    sc = scenario_array(make_scenario("3v3"))
    idx = np.arange(300, dtype=np.int64)
    b, r = script_index(blue), script_index(red)
    for limit in (1, 23, 24, 25, 47, 60, 100, 170):
        fast = play_scripted_games(5, idx, Game(sc, TABLE, limit, 0), b, r, True)
        full = play_scripted_games(5, idx, Game(sc, TABLE, limit, 0), b, r, False)
        np.testing.assert_array_equal(fast, full)


def test_random_does_nothing_until_its_next_decision_or_a_lost_order():
    u = place_units([(100.0, 100.0), (100.0, 140.0)], [(300.0, 100.0), (300.0, 140.0)], TABLE)
    n = u.shape[0]
    ev, reach, dist = empty_events(n), np.zeros((n, n)), np.zeros((n, n))
    update_geometry(u, TABLE, reach, dist)
    mem, rng = np.zeros((n, MEM_FIELDS)), new_state(0, 0, BLUE_STREAM)
    rnd = script_index("random")
    run_script(rnd, u, ev, BLUE, TABLE, reach, dist, mem, rng, 0)
    mem[1, MEM_NEXT] = 30.0  # the units' decisions fall due at different frames
    due = random_next_decision(u, BLUE, mem)
    assert due == RANDOM_INTERVAL
    before = [x.copy() for x in (u, mem, rng)]
    for frame in range(1, due):
        run_script(rnd, u, ev, BLUE, TABLE, reach, dist, mem, rng, frame)
        for x, y in zip(before, (u, mem, rng), strict=True):
            np.testing.assert_array_equal(x, y)
    run_script(rnd, u, ev, BLUE, TABLE, reach, dist, mem, rng, due)
    assert not np.array_equal(rng, before[2]) and mem[0, MEM_NEXT] == due + RANDOM_INTERVAL
    assert random_next_decision(u, BLUE, mem) == 30  # unit 1's turn next
    u[1, ALIVE] = 0.0
    assert random_next_decision(u, BLUE, mem) == due + RANDOM_INTERVAL  # the dead do not decide
    u[0, ORDER] = ORDER_STOP  # a lost order: it decides again at once
    state = rng.copy()
    run_script(rnd, u, ev, BLUE, TABLE, reach, dist, mem, rng, due + 1)
    assert not np.array_equal(rng, state) and mem[0, MEM_NEXT] == due + 1 + RANDOM_INTERVAL


def test_the_shortcuts_hold_at_the_time_limit():
    # a limit that cuts games short in every phase: the quiet ticks must stop at it
    sc = scenario_array(make_scenario("3v3"))
    idx = np.arange(200, dtype=np.int64)
    for limit in (1, 7, 60, 95, 140):
        fast = play_scripted_games(5, idx, Game(sc, TABLE, limit, 0), 0, 0, True)
        full = play_scripted_games(5, idx, Game(sc, TABLE, limit, 0), 0, 0, False)
        np.testing.assert_array_equal(fast, full)
        assert fast[:, 1].max() <= limit


def _battles(scenario: str, blue: str, red: str, games: int, timing: int = TIMING_FRAME, table=TABLE):
    """Every frame of real games, as (u, ev, reach, dist, rng, sc, frame) just before the tick."""
    TABLE = table
    s = make_scenario(scenario)
    sc = scenario_array(s)
    n = s.n_units
    b, r = script_index(blue), script_index(red)
    for g in range(games):
        rng = new_state(11, g, SIM_STREAM)
        rng_b, rng_r = new_state(11, g, BLUE_STREAM), new_state(11, g, RED_STREAM)
        u = np.zeros((n, N_FIELDS))
        reset_battle(u, sc, TABLE, rng)
        if timing == TIMING_ENGINE:
            shuffle_unit_list(u, rng)
        ev = empty_events(n)
        reach, dist = np.zeros((n, n)), np.zeros((n, n))
        update_geometry(u, TABLE, reach, dist)
        mem_b, mem_r = np.zeros((n, MEM_FIELDS)), np.zeros((n, MEM_FIELDS))
        mem_b[:, 0] = mem_r[:, 0] = -1.0
        for frame in range(2400):
            run_script(b, u, ev, BLUE, TABLE, reach, dist, mem_b, rng_b, frame, timing)
            run_script(r, u, ev, RED, TABLE, reach, dist, mem_r, rng_r, frame, timing)
            yield u, ev, reach, dist, rng, sc, frame
            tick(u, ev, TABLE, reach, dist, sc[2], sc[3], rng, timing, frame)
            alive = u[:, ALIVE] == 1.0
            if not (alive & (u[:, TEAM] == BLUE)).any() or not (alive & (u[:, TEAM] == RED)).any():
                break


def _quiet(timing: int):
    """(how many quiet ticks, play them at once) of ``timing``, with one signature."""
    if timing == TIMING_ENGINE:
        return engine_quiet_ticks, engine_skip_quiet_ticks
    return (lambda u, table, reach, limit, frame: quiet_ticks(u, table, reach, limit)), skip_quiet_ticks


@pytest.mark.parametrize(("scenario", "blue", "red", "timing"), [
    ("3v3", "focus_fire", "focus_fire", TIMING_FRAME), ("6v6", "attack_weakest", "attack_closest", TIMING_FRAME),
    ("3v3", "focus_fire", "focus_fire", TIMING_ENGINE), ("6v6", "attack_weakest", "attack_closest", TIMING_ENGINE),
    ("6v6", "no_overkill", "focus_fire", TIMING_ENGINE),
    ("4marine_vs_3vulture", "focus_fire", "builtin", TIMING_ENGINE)])
def test_quiet_ticks_played_at_once_equal_the_ticks_one_by_one(scenario, blue, red, timing):
    """The state after the quiet ticks played at once is the state after as many ticks, in both timings
    (and with the vulture's flingy movement and grenade)."""
    how_many, skip = _quiet(timing)
    TABLE = unit_table(make_scenario(scenario).table_types)
    checked = shots = 0
    for u, ev, reach, dist, rng, sc, frame in _battles(scenario, blue, red, games=8, timing=timing, table=TABLE):
        k = how_many(u, TABLE, reach, 2400, frame)
        if k == 0:
            continue
        a = [x.copy() for x in (u, ev, reach, dist, rng)]
        for f in range(frame, frame + k):
            tick(a[0], a[1], TABLE, a[2], a[3], sc[2], sc[3], a[4], timing, f)
        b = [x.copy() for x in (u, ev, reach, dist, rng)]
        changed = skip(b[0], b[1], TABLE, b[2], k, b[4])
        for x, y in zip(a, b, strict=True):
            np.testing.assert_array_equal(x, y)
        checked += 1
        shots += bool(changed & CH_EVENTS)
    assert checked > 20 and shots > 5, (checked, shots)  # quiet stretches seen, some ending in shots


def test_no_quiet_tick_while_a_unit_walks_or_a_bullet_flies():
    u = place_units([(100.0, 100.0)], [(600.0, 100.0)], TABLE)
    reach, dist = np.zeros((2, 2)), np.zeros((2, 2))
    update_geometry(u, TABLE, reach, dist)
    attack(u, 0, 1)
    assert quiet_ticks(u, TABLE, reach, 100) == 0  # blue walks toward red
    u = place_units([(100.0, 100.0)], [(200.0, 100.0)], TABLE)
    update_geometry(u, TABLE, reach, dist)
    assert quiet_ticks(u, TABLE, reach, 100) == 100  # both stopped: only time passes
    assert quiet_ticks(u, TABLE, reach, 7) == 7  # never past the limit
    u[0, BULLET_TARGET], u[0, BULLET_TIMER] = 1.0, 1.0  # a bullet at red, landing in the next tick
    assert quiet_ticks(u, TABLE, reach, 100) == 0


def test_tick_reports_what_changed():
    u = place_units([(100.0, 100.0)], [(200.0, 100.0)], TABLE)
    ev, reach, dist = empty_events(2), np.zeros((2, 2)), np.zeros((2, 2))
    update_geometry(u, TABLE, reach, dist)
    rng = new_state(0, 0, SIM_STREAM)
    attack(u, 0, 1)
    seen = 0
    while u[1, HP] > 0.0:
        seen |= tick(u, ev, TABLE, reach, dist, 1000.0, 1000.0, rng)
    assert seen & CH_HP_RED and seen & CH_ALIVE and seen & CH_EVENTS and seen & CH_ORDER
    assert not seen & (CH_HP_BLUE | CH_POS)  # red stood still and never fired
    move(u, 0, 300.0, 300.0)  # locked after its shot, then turning: it walks within a few ticks
    moved = [tick(u, ev, TABLE, reach, dist, 1000.0, 1000.0, rng) & CH_POS for _ in range(12)]
    assert not moved[0] and moved[-1]


def test_refreshing_the_geometry_for_the_movers_equals_measuring_every_pair():
    rng = np.random.default_rng(0)
    n = 14
    u = place_units([(0.0, 0.0)] * 6, [(0.0, 0.0)] * 8, TABLE)
    u[:, X] = rng.uniform(0, 500, n)
    u[:, Y] = rng.uniform(0, 400, n)
    reach, dist = np.zeros((n, n)), np.zeros((n, n))
    update_geometry(u, TABLE, reach, dist)
    ev = empty_events(n)
    for step in range(300):
        movers = rng.choice(n, size=rng.integers(1, n + 1), replace=False)
        u[movers, X] += rng.uniform(-40, 40, len(movers))
        u[movers, Y] += rng.uniform(-40, 40, len(movers))
        ev[:, DIED] = 0.0
        if step % 7 == 0:  # someone dies (who did not move)
            still = [i for i in range(n) if i not in movers and u[i, ALIVE] == 1.0]
            if still:
                u[still[0], ALIVE] = 0.0
                ev[still[0], DIED] = 1.0
        mask = 0
        for i in movers:
            mask |= 1 << int(i)
        refresh_geometry(u, TABLE, reach, dist, mask if step % 3 else -1)
        drop_dead_from_geometry(u, ev, reach)
        r2, d2 = np.zeros((n, n)), np.zeros((n, n))
        update_geometry(u, TABLE, r2, d2)
        np.testing.assert_array_equal(reach, r2)
        np.testing.assert_array_equal(dist, d2)
    same_team = u[:, TEAM][:, None] == u[:, TEAM][None, :]
    assert not reach[same_team].any() and not dist[same_team].any()  # allies are not measured


def test_geometry_and_collisions_of_mixed_unit_types_follow_each_pairs_own_boxes(monkeypatch):
    # the loops take the box and range numbers once when every unit is of one type (all battles
    # today are of marines); a table of two types takes the other path, held here to the
    # per-pair definitions (in_weapon_range, centre_distance, boxes_overlap)
    big = dict(UNIT_TYPES["marine"], box_left=15.0, box_up=12.0, box_right=14.0, box_down=16.0, weapon_range=160.0)
    monkeypatch.setitem(UNIT_TYPES, "big", big)
    table = unit_table(["marine", "big"])
    rng = np.random.default_rng(1)
    n = 10
    for trial in range(40):
        u = place_units([(0.0, 0.0)] * 5, [(0.0, 0.0)] * 5, table)
        # on a lattice 45 px apart (boxes at most 30 px wide), jittered, shuffled: no overlap at the start
        cells = rng.permutation(40)[:n]
        u[:, X] = 40.0 + 45.0 * (cells % 8) + rng.uniform(-5, 5, n)
        u[:, Y] = 40.0 + 45.0 * (cells // 8) + rng.uniform(-5, 5, n)
        u[:, TYPE] = rng.integers(0, 2, n) if trial % 4 else 1.0  # every fourth: all of type 1
        u[rng.integers(0, n), ALIVE] = 0.0
        reach, dist = np.zeros((n, n)), np.zeros((n, n))
        update_geometry(u, table, reach, dist)
        for i in range(n):
            for j in range(n):
                if u[i, TEAM] == u[j, TEAM]:
                    continue
                ti, tj = int(u[i, TYPE]), int(u[j, TYPE])
                assert dist[i, j] == centre_distance(u[i, X], u[i, Y], u[j, X], u[j, Y])
                alive = u[i, ALIVE] == 1.0 and u[j, ALIVE] == 1.0
                assert reach[i, j] == float(alive and in_weapon_range(u[i, X], u[i, Y], u[j, X], u[j, Y], table, ti, tj))
        # every unit walks toward the arena's centre: no two living boxes ever overlap
        for i in range(n):
            move(u, i, 250.0, 200.0)
        ev = empty_events(n)
        state = new_state(trial, 0, SIM_STREAM)
        for _ in range(60):
            tick(u, ev, table, reach, dist, 500.0, 400.0, state)
            living = [i for i in range(n) if u[i, ALIVE] == 1.0]
            for i, j in itertools.combinations(living, 2):
                assert not boxes_overlap(u[i, X], u[i, Y], u[j, X], u[j, Y], table, int(u[i, TYPE]), int(u[j, TYPE]))


def test_is_pure_names_the_pure_scripts():
    assert [k for k in range(len(SCRIPTS)) if is_pure(k)] == list(PURE_SCRIPTS)


def test_box_extents_must_be_whole_pixels(monkeypatch):
    odd = dict(UNIT_TYPES["marine"], box_left=8.5)
    monkeypatch.setitem(UNIT_TYPES, "odd", odd)
    with pytest.raises(ValueError, match="box_left=8.5"):
        unit_table(["odd"])
