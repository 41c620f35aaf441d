"""Command latency (sim/latency.py): an order takes effect exactly ``latency`` frames after it is
given; the controller sees its commands in flight; repeated orders are no commands; the exact
shortcuts stay exact with latency; the engine's own AI has none."""

from __future__ import annotations

import numpy as np
import pytest

from starcraft_rl.agent.controller import make_setup, play_agent_game
from starcraft_rl.agent.params import agent_params
from starcraft_rl.config import AgentConfig, TrainConfig, UsageError
from starcraft_rl.learn.exploration import POLICY_BOLTZMANN
from starcraft_rl.learn.qnet import Weights, init_weights
from starcraft_rl.learn.transitions import new_store
from starcraft_rl.sim.battle import (
    ALIVE,
    BLUE,
    N_RESULTS,
    ORDER,
    ORDER_MOVE,
    ORDER_STOP,
    ORDER_X,
    RED,
    X,
    empty_events,
    place_units,
)
from starcraft_rl.sim.game import new_battle, play_scripted_games, script_turn, start_game
from starcraft_rl.sim.geometry import update_geometry
from starcraft_rl.sim.latency import (
    CMD_DUE,
    MAX_LATENCY,
    NEVER,
    _deliver,
    commit_commands,
    deliver_commands,
    new_commands,
    next_delivery,
    view_commands,
)
from starcraft_rl.sim.rng import SIM_STREAM, new_state
from starcraft_rl.sim.rules import CH_ALIVE, CH_ORDER, count_alive, tick
from starcraft_rl.sim.scenarios import SC_HEIGHT, SC_WIDTH, make_scenario, scenario_array
from starcraft_rl.sim.scripts import move, repeats_orders, run_script, script_index
from starcraft_rl.sim.settings import Game
from starcraft_rl.sim.units import unit_table

TABLE = unit_table()


def _far_apart():
    """One blue marine at (100, 100) facing east, one red far away: nothing but the order acts."""
    u = place_units([(100.0, 100.0)], [(900.0, 700.0)], TABLE)
    n = u.shape[0]
    reach, dist = np.zeros((n, n)), np.zeros((n, n))
    update_geometry(u, TABLE, reach, dist)
    return u, empty_events(n), reach, dist, new_state(0, 0, SIM_STREAM)


@pytest.mark.parametrize("latency", [0, 1, 2, 5])
def test_an_order_takes_effect_exactly_latency_frames_after_it_is_given(latency):
    """A move east given at frame 0: with latency L the marine stands through the ticks of frames
    0..L-1 and takes its first 4 px step in the tick of frame L (with L = 0: at once)."""
    u, ev, reach, dist, rng = _far_apart()
    c = new_commands(u.shape[0], latency)
    xs = []
    for frame in range(latency + 3):
        if latency > 0:
            view_commands(u, c, BLUE)
        if frame == 0:
            move(u, 0, 400.0, 100.0)
        if latency > 0:
            commit_commands(u, c, BLUE, frame)
            deliver_commands(u, c, frame)
        tick(u, ev, TABLE, reach, dist, 1000.0, 1000.0, rng)
        xs.append(u[0, X])
    assert xs[:latency] == [100.0] * latency
    assert xs[latency:] == [104.0, 108.0, 112.0]


def test_the_controller_sees_its_command_in_flight_and_a_repeat_is_no_command():
    u, _ev, _reach, _dist, _rng = _far_apart()
    c = new_commands(u.shape[0], 2)
    view_commands(u, c, BLUE)
    move(u, 0, 400.0, 100.0)
    commit_commands(u, c, BLUE, 0)
    assert u[0, ORDER] == ORDER_STOP  # the effective order, until frame 2
    assert c.count[0] == 1 and next_delivery(c) == 2
    view_commands(u, c, BLUE)
    assert u[0, ORDER] == ORDER_MOVE and u[0, ORDER_X] == 400.0  # latency compensation
    move(u, 0, 400.0, 100.0)  # the same order again: no new command
    commit_commands(u, c, BLUE, 1)
    assert c.count[0] == 1 and u[0, ORDER] == ORDER_STOP
    assert deliver_commands(u, c, 1) == 0 and u[0, ORDER] == ORDER_STOP
    assert deliver_commands(u, c, 2) == CH_ORDER and u[0, ORDER] == ORDER_MOVE and c.count[0] == 0


def test_commands_queue_one_a_frame_and_a_dead_units_are_dropped():
    u, _ev, _reach, _dist, _rng = _far_apart()
    c = new_commands(u.shape[0], 3)
    for frame, x in enumerate((300.0, 310.0, 320.0)):
        view_commands(u, c, BLUE)
        move(u, 0, x, 100.0)
        commit_commands(u, c, BLUE, frame)
    assert c.count[0] == 3 and [c.queue[0, k, 0] for k in range(3)] == [3.0, 4.0, 5.0]
    deliver_commands(u, c, 3)
    assert u[0, ORDER_X] == 300.0 and c.count[0] == 2
    u[0, 5] = 0.0  # ALIVE: the unit died
    deliver_commands(u, c, 4)
    assert c.count[0] == 0 and u[0, ORDER_X] == 300.0


def _first_due(c):
    """next_delivery by its definition: the earliest head of any unit's queue (NEVER if none)."""
    heads = [int(c.queue[i, 0, CMD_DUE]) for i in range(c.count.shape[0]) if c.count[i] > 0]
    return min(heads) if heads else NEVER


def test_the_kept_first_due_frame_is_the_earliest_command_in_flight():
    """commit_commands and deliver_commands keep the frame of the first command due (the loops
    skip delivering before it and jump quiet frames up to it): after every step of random games
    with latency 3, it is the earliest head of the queues, dead units' included; and the full
    delivery, run before that frame, changes no order and only drops dead units' queues."""
    sc = scenario_array(make_scenario("3v3"))
    scripts = (script_index("random"), script_index("kiter"))
    checked = early = 0
    for game in range(3):
        b = new_battle(Game(sc, TABLE, 2400, 3))
        start_game(7, game, Game(sc, TABLE, 2400, 3), b)
        for frame in range(400):
            for team, mem, rng in ((BLUE, b.mem_b, b.rng_b), (RED, b.mem_r, b.rng_r)):
                view_commands(b.u, b.cmd, team)
                run_script(scripts[team], b.u, b.ev, team, TABLE, b.reach, b.dist, mem, rng, frame)
                commit_commands(b.u, b.cmd, team, frame)
                assert next_delivery(b.cmd) == _first_due(b.cmd)
            if frame < next_delivery(b.cmd):
                u0, count0 = b.u.copy(), b.cmd.count.copy()
                assert _deliver(b.u, b.cmd, frame) == 0  # what deliver_commands skips
                np.testing.assert_array_equal(b.u, u0)
                np.testing.assert_array_equal(b.cmd.count, np.where(b.u[:, ALIVE] == 1.0, count0, 0))
                early += 1
            else:
                deliver_commands(b.u, b.cmd, frame)
                checked += 1
            assert next_delivery(b.cmd) == _first_due(b.cmd)
            changed = tick(b.u, b.ev, TABLE, b.reach, b.dist, sc[SC_WIDTH], sc[SC_HEIGHT], b.rng)
            if changed & CH_ALIVE and (count_alive(b.u, BLUE) == 0 or count_alive(b.u, RED) == 0):
                break
    assert checked > 20 and early > 20


@pytest.mark.parametrize("latency", [0, 2])
def test_a_script_known_to_repeat_its_orders_would_change_nothing(latency):
    """scripts.repeats_orders (the loop then skips the turn): before every turn of attack_closest
    in games against random, whenever it says yes, the turn (view, script, commit) leaves the
    battle and the commands as they were; whenever it says no, the turn gives a new order."""
    sc = scenario_array(make_scenario("3v3"))
    blue, red = script_index("random"), script_index("attack_closest")
    said = {True: 0, False: 0}
    for game in range(4):
        g = Game(sc, TABLE, 2400, latency)
        b = new_battle(g)
        start_game(11, game, g, b)
        for frame in range(400):
            script_turn(g, b, blue, BLUE, b.mem_b, b.rng_b, frame)
            repeats = repeats_orders(red, b.u, RED, b.reach, b.dist, b.cmd)
            before = (b.u.copy(), b.cmd.queue.copy(), b.cmd.count.copy())
            script_turn(g, b, red, RED, b.mem_r, b.rng_r, frame)
            unchanged = all(np.array_equal(x, y) for x, y in zip(before, (b.u, b.cmd.queue, b.cmd.count), strict=True))
            assert unchanged == repeats, (game, frame)
            said[repeats] += 1
            if latency:
                deliver_commands(b.u, b.cmd, frame)
            changed = tick(b.u, b.ev, TABLE, b.reach, b.dist, sc[SC_WIDTH], sc[SC_HEIGHT], b.rng)
            if changed & CH_ALIVE and (count_alive(b.u, BLUE) == 0 or count_alive(b.u, RED) == 0):
                break
    assert said[True] > 100 and said[False] > 10
    # scripts without such a check are always called
    assert not repeats_orders(script_index("focus_fire"), b.u, RED, b.reach, b.dist, b.cmd)


PAIRS = [("focus_fire", "focus_fire"), ("attack_closest", "random"), ("random", "attack_weakest"),
         ("kiter", "focus_fire"), ("builtin", "attack_closest"), ("random", "random"),
         ("weakest_closest", "no_overkill"), ("no_overkill", "builtin")]


@pytest.mark.parametrize(("blue", "red"), PAIRS)
@pytest.mark.parametrize("scenario", ["3v3", "6v6"])
def test_the_shortcuts_stay_exact_with_latency(blue, red, scenario):
    sc = scenario_array(make_scenario(scenario))
    games = np.arange(60, dtype=np.int64)
    b, r = script_index(blue), script_index(red)
    fast = play_scripted_games(4, games, Game(sc, TABLE, 2400, 2), b, r, True)
    full = play_scripted_games(4, games, Game(sc, TABLE, 2400, 2), b, r, False)
    np.testing.assert_array_equal(fast, full)


def test_latency_changes_scripted_games_but_not_the_engines_own_ai():
    """builtin against builtin plays the same games at any latency (it gives no commands);
    focus_fire's games change."""
    sc = scenario_array(make_scenario("3v3"))
    games = np.arange(100, dtype=np.int64)
    bi, ff = script_index("builtin"), script_index("focus_fire")
    np.testing.assert_array_equal(play_scripted_games(1, games, Game(sc, TABLE, 2400, 0), bi, bi, True),
                                  play_scripted_games(1, games, Game(sc, TABLE, 2400, 5), bi, bi, True))
    assert not np.array_equal(play_scripted_games(1, games, Game(sc, TABLE, 2400, 0), ff, bi, True),
                              play_scripted_games(1, games, Game(sc, TABLE, 2400, 2), ff, bi, True))


def test_the_agents_games_change_with_latency_and_are_deterministic():
    scn = make_scenario("3v3")
    ap = agent_params(AgentConfig())
    w = Weights(*init_weights(ap.input_size, 50, seed=4, output_scale=1.0))
    out = {}
    for latency in (0, 2, 2):
        setup = make_setup(Game(scenario_array(scn), TABLE, 2400, latency), ap, script_index("focus_fire"))
        rows = []
        for game in range(20):
            result = np.zeros(N_RESULTS)
            _, decisions, paid = play_agent_game(5, game, setup, w, new_store(64, 4096), POLICY_BOLTZMANN, 0.5,
                                                 True, result, None)
            rows.append((*result, decisions, paid))
        out.setdefault(latency, []).append(np.array(rows))
    np.testing.assert_array_equal(out[2][0], out[2][1])
    assert not np.array_equal(out[0][0], out[2][0])


@pytest.mark.parametrize("value", [-1, MAX_LATENCY + 1, 1.5, "2"])
def test_a_bad_latency_is_one_line(value):
    with pytest.raises(UsageError, match=r"^latency="):
        TrainConfig(latency=value).check()

