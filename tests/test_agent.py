"""The paper's agent (issue 3): vision grids, padding, reward rules, action completion."""

from __future__ import annotations

import math

import numpy as np
import pytest

from starcraft_rl.agent.actions import ACT_ATTACK, ACT_EVADE, action_finished, evade_point
from starcraft_rl.agent.layout import G_DANGER, G_SUPPORT, N_GRIDS, N_SCALARS, input_size
from starcraft_rl.agent.params import agent_params
from starcraft_rl.agent.reward import dead_unit_reward, frame_reward, stmr, stmr_step
from starcraft_rl.agent.sensing import sense_dense
from starcraft_rl.config import AgentConfig
from starcraft_rl.sim.battle import (
    DEALT,
    HIT_ON,
    HP,
    HX,
    HY,
    KILLS,
    ORDER,
    ORDER_ATTACK,
    ORDER_MOVE,
    ORDER_STOP,
    ORDER_TARGET,
    ORDER_X,
    ORDER_Y,
    RECEIVED,
    X,
    Y,
    empty_events,
    place_units,
)
from starcraft_rl.sim.geometry import update_geometry
from starcraft_rl.sim.rng import new_state
from starcraft_rl.sim.rules import tick
from starcraft_rl.sim.units import unit_table

TABLE = unit_table()
AP = agent_params(AgentConfig())
G = 9


def grids(x):
    return x[: N_GRIDS * G * G].reshape(N_GRIDS, G, G)


def test_input_size_is_documented():
    assert input_size(9, 6) == 747 == int(AP[14])
    assert input_size(9, 3) == 9 * 81 + N_SCALARS + 2 + 3


def _battle(rng):
    blue = [(400.0, 300.0), (360.0 + rng.uniform(-20, 20), 340.0), (380.0, 250.0 + rng.uniform(-10, 10))]
    red = [(520.0 + rng.uniform(-30, 30), 310.0 + rng.uniform(-30, 30)) for _ in range(3)]
    u = place_units(blue, red, TABLE)
    u[:, HP] = [40, 22, 34, 40, 10, 28]
    u[0, HX], u[0, HY] = math.cos(0.3), math.sin(0.3)
    u[3, ORDER], u[3, ORDER_TARGET] = ORDER_ATTACK, 0
    u[4, ORDER], u[4, ORDER_TARGET] = ORDER_ATTACK, 1
    u[1, ORDER], u[1, ORDER_TARGET] = ORDER_ATTACK, 3
    return u


def _rotate(u, centre, angle, shift):
    v = u.copy()
    c, s = math.cos(angle), math.sin(angle)
    dx, dy = u[:, X] - centre[0], u[:, Y] - centre[1]
    v[:, X] = centre[0] + c * dx - s * dy + shift[0]
    v[:, Y] = centre[1] + s * dx + c * dy + shift[1]
    v[:, HX] = c * u[:, HX] - s * u[:, HY]
    v[:, HY] = s * u[:, HX] + c * u[:, HY]
    return v


@pytest.mark.parametrize("angle", [0.7, 2.0, -2.6])
def test_grids_are_direction_invariant(angle):
    rng = np.random.default_rng(1)
    u = _battle(rng)
    v = _rotate(u, (u[0, X], u[0, Y]), angle, (37.25, -21.5))
    a = sense_dense(u, 0, 3, -1, TABLE, AP, 3, 3, 800.0)
    b = sense_dense(v, 0, 3, -1, TABLE, AP, 3, 3, 800.0)
    np.testing.assert_allclose(a, b, atol=1e-9)
    assert grids(a)[0].sum() > 0 and grids(a)[G_DANGER].sum() > 0  # the grids do see the battle


def test_dangerousness_matches_a_hand_computation():
    # unit 0 at (300, 300) facing east with 30 hp; enemies 100 px ahead and 100 px ahead-right (south-east)
    u = place_units([(300.0, 300.0)], [(400.0, 300.0), (400.0, 400.0)], TABLE)
    u[0, HP] = 30.0
    x = sense_dense(u, 0, -1, -1, TABLE, AP, 1, 2, 800.0)
    danger = grids(x)[G_DANGER]
    reach = 128.0 + 17.0
    expected = np.zeros((G, G))
    for row in range(G):
        for col in range(G):
            cx = 300.0 + (col - 4) * 32.0  # forward = east: column offset
            cy = 300.0 + (row - 4) * 32.0  # right of an east-facing unit = south: row offset
            hits = sum(1 for ex, ey in [(400.0, 300.0), (400.0, 400.0)] if (cx - ex) ** 2 + (cy - ey) ** 2 <= reach**2)
            expected[row, col] = min(1.0, 6.0 * hits / 30.0)
    np.testing.assert_allclose(danger, expected)
    assert danger[4, 4] == pytest.approx(12.0 / 30.0)  # both enemies reach the unit's own cell
    assert danger[4, 0] == 0.0  # four cells behind: out of both reaches
    assert danger[0, 7] == pytest.approx(6.0 / 30.0)  # ahead-left: only the first enemy


def test_support_grid_counts_allies_covering_a_cell():
    u = place_units([(300.0, 300.0), (300.0, 500.0)], [(700.0, 300.0)], TABLE)
    x = sense_dense(u, 0, -1, -1, TABLE, AP, 2, 1, 800.0)
    sup = grids(x)[G_SUPPORT]
    assert sup[8, 4] == pytest.approx(0.5)  # 128 px to the right (south) is 72 px from the ally
    assert sup[0, 4] == 0.0  # 128 px to the left is 328 px from it


def test_3v3_input_padded_to_6v6_layout():
    rng = np.random.default_rng(2)
    u = _battle(rng)
    ap3 = agent_params(AgentConfig(max_units=3))
    x3 = sense_dense(u, 0, 4, 3, TABLE, ap3, 3, 3, 800.0)
    x6 = sense_dense(u, 0, 4, 3, TABLE, AP, 3, 3, 800.0)
    base = N_GRIDS * G * G + N_SCALARS
    np.testing.assert_array_equal(x6[:base], x3[:base])
    np.testing.assert_array_equal(x6[base:base + 2], x3[base:base + 2])  # the two other allies
    np.testing.assert_array_equal(x6[base + 2:base + 5], 0.0)  # unused ally slots
    np.testing.assert_array_equal(x6[base + 5:base + 8], x3[base + 2:base + 5])  # the three enemies
    np.testing.assert_array_equal(x6[base + 8:], 0.0)  # unused enemy slots
    assert (x3[base + 2:] > 0).all()


def test_stmr_recursion_equals_the_paper_sum():
    rewards = [6.0, 0.0, -6.0, 0.0, 66.0, -12.0]
    m = 0.0
    for r in rewards:
        m = stmr_step(m, r, AP)
    by_hand = 6 * 0.8**5 - 6 * 0.8**3 + 66 * 0.8 - 12
    assert m == pytest.approx(by_hand) == pytest.approx(stmr(rewards, 0.8))


def test_frame_reward_credits_the_killer():
    ev = empty_events(3)
    ev[0, DEALT], ev[0, KILLS] = 6.0, 1.0  # unit 0 fired the killing shot
    ev[1, DEALT], ev[1, RECEIVED] = 6.0, 12.0
    assert frame_reward(ev, 0, AP) == 6.0 + 60.0
    assert frame_reward(ev, 1, AP) == 6.0 - 12.0
    assert frame_reward(ev, 2, AP) == 0.0


def test_dead_unit_gets_the_mean_of_living_allies():
    memory = np.array([-18.0, 10.0, 4.0, 100.0])
    open_mask = np.array([True, True, True, False])
    alive = np.array([False, True, True, True])
    assert dead_unit_reward(memory, open_mask, alive, 0, True) == pytest.approx(7.0)  # (10 + 4) / 2
    assert dead_unit_reward(memory, open_mask, alive, 0, False) == -18.0
    assert dead_unit_reward(memory, open_mask, np.array([False, False, False, False]), 0, True) == -18.0


def test_attack_finishes_right_after_its_shot_lands():
    u = place_units([(300.0, 300.0)], [(420.0, 300.0)], TABLE)
    reach, dist = np.zeros((2, 2)), np.zeros((2, 2))
    update_geometry(u, TABLE, reach, dist)
    ev = empty_events(2)
    rng = new_state(0, 0, 0)
    u[0, ORDER], u[0, ORDER_TARGET] = ORDER_ATTACK, 1
    finished_at, landed_at = None, None
    for frame in range(1, 40):
        u[1, ORDER] = ORDER_STOP
        tick(u, ev, TABLE, reach, dist, 800.0, 600.0, rng)
        if ev[0, HIT_ON] == 1 and landed_at is None:
            landed_at = frame
        if action_finished(u, ev, 0, ACT_ATTACK, 1, 0, frame, AP):
            finished_at = frame
            break
    assert landed_at == 5  # tick 1 starts the attack, the shot fires 3 frames later, lands 1 after
    assert finished_at == landed_at  # decided again in the frame after the hit, not later


def test_evade_that_cannot_finish_is_cancelled_at_the_time_limit():
    u = place_units([(9.0, 300.0)], [(200.0, 300.0)], TABLE)
    u[0, ORDER], u[0, ORDER_X], u[0, ORDER_Y] = ORDER_MOVE, -50.0, 300.0  # beyond the arena's edge
    reach, dist = np.zeros((2, 2)), np.zeros((2, 2))
    update_geometry(u, TABLE, reach, dist)
    ev = empty_events(2)
    rng = new_state(0, 0, 0)
    limit = int(AP[4])
    for frame in range(1, limit + 5):
        u[1, ORDER] = ORDER_STOP
        tick(u, ev, TABLE, reach, dist, 800.0, 600.0, rng)
        done = action_finished(u, ev, 0, ACT_EVADE, -1, 0, frame, AP)
        assert done == (frame >= limit), frame


def test_evade_point_is_opposite_the_enemies_and_surrounded_units_stay():
    u = place_units([(300.0, 300.0)], [(400.0, 300.0), (400.0, 330.0)], TABLE)
    x, y, surrounded = evade_point(u, 0, TABLE, AP, 800.0, 600.0)
    assert not surrounded and x < 300.0 - 100 and abs(y - 300.0) < 40
    assert math.hypot(x - 300, y - 300) == pytest.approx(128.0, rel=0.02)  # mean of two range vectors
    u = place_units([(300.0, 300.0)], [(400.0, 300.0), (200.0, 300.0), (300.0, 400.0), (300.0, 200.0)], TABLE)
    assert evade_point(u, 0, TABLE, AP, 800.0, 600.0)[2]


def _sense_reference(u, i, table, ap, n_ally0, n_enemy0):
    """sense_shared as first written (cell by cell, each cell summing its units in row order), in
    plain Python: the compiled version, which loops unit by unit, must give the same bits."""
    from starcraft_rl.agent.layout import (
        G_ALLY_HP,
        G_ALLY_POS,
        G_ALLY_TARGETS,
        G_ENEMY_HP,
        G_ENEMY_POS,
        G_ENEMY_TARGETS,
        S_ENEMIES_ON_ME,
        S_HP,
        S_WEAPON,
    )
    from starcraft_rl.sim.battle import ALIVE, COOLDOWN, TEAM, TYPE
    from starcraft_rl.sim.units import COOLDOWN as NOMINAL_COOLDOWN
    from starcraft_rl.sim.units import DAMAGE, HP_MAX, WEAPON_RANGE

    g, m, cs, margin = int(ap[1]), int(ap[0]), ap[2], ap[5]
    g2 = g * g
    x = np.zeros(int(ap[14]))
    n = u.shape[0]
    team = u[i, TEAM]

    def cell(px, py):
        dx, dy = px - u[i, X], py - u[i, Y]
        col = math.floor((dx * u[i, HX] + dy * u[i, HY]) / cs + g / 2.0)
        row = math.floor((-dx * u[i, HY] + dy * u[i, HX]) / cs + g / 2.0)
        return -1 if col < 0 or col >= g or row < 0 or row >= g else row * g + col

    def attackers(j):
        return sum(1 for k in range(n) if u[k, ALIVE] == 1.0 and u[k, ORDER] == ORDER_ATTACK and int(u[k, ORDER_TARGET]) == j)

    for k in range(n):
        if u[k, ALIVE] == 0.0:
            continue
        c = cell(u[k, X], u[k, Y])
        if c < 0:
            continue
        hpf = u[k, HP] / table[int(u[k, TYPE]), HP_MAX]
        if u[k, TEAM] != team:
            x[G_ENEMY_POS * g2 + c] += 1.0 / n_enemy0
            x[G_ENEMY_HP * g2 + c] += hpf
            x[G_ALLY_TARGETS * g2 + c] += attackers(k) / n_ally0
        else:
            if k != i:
                x[G_ALLY_POS * g2 + c] += 1.0 / n_ally0
                x[G_ALLY_HP * g2 + c] += hpf
            x[G_ENEMY_TARGETS * g2 + c] += attackers(k) / n_enemy0
    hp_i = max(u[i, HP], 1e-9)
    for row in range(g):
        for col in range(g):
            fwd, right = (col - g / 2.0 + 0.5) * cs, (row - g / 2.0 + 0.5) * cs
            cx = u[i, X] + fwd * u[i, HX] - right * u[i, HY]
            cy = u[i, Y] + fwd * u[i, HY] + right * u[i, HX]
            danger = support = 0.0
            for k in range(n):
                if u[k, ALIVE] == 0.0 or k == i:
                    continue
                r = table[int(u[k, TYPE]), WEAPON_RANGE] + margin
                dx, dy = cx - u[k, X], cy - u[k, Y]
                if dx * dx + dy * dy > r * r:
                    continue
                if u[k, TEAM] != team:
                    danger += table[int(u[k, TYPE]), DAMAGE]
                else:
                    support += 1.0
            if danger > 0.0:
                x[G_DANGER * g2 + row * g + col] = min(1.0, danger / hp_i)
            if support > 0.0:
                x[G_SUPPORT * g2 + row * g + col] = support / n_ally0
    base = N_GRIDS * g2
    ti = int(u[i, TYPE])
    x[base + S_HP] = u[i, HP] / table[ti, HP_MAX]
    x[base + S_WEAPON] = u[i, COOLDOWN] / (table[ti, NOMINAL_COOLDOWN] + 2.0)
    x[base + S_ENEMIES_ON_ME] = attackers(i) / n_enemy0
    for side, slots, off in ((0, m - 1, base + N_SCALARS), (1, m, base + N_SCALARS + m - 1)):
        ks = [k for k in range(n) if u[k, ALIVE] == 1.0 and k != i and (u[k, TEAM] == team) == (side == 0)]
        ks.sort(key=lambda k: (u[k, X] - u[i, X]) ** 2 + (u[k, Y] - u[i, Y]) ** 2)  # stable, as the insertion sort
        for s, k in enumerate(ks[:slots]):
            x[off + s] = u[k, HP] / table[int(u[k, TYPE]), HP_MAX]
    return x


@pytest.mark.parametrize("scenario,blue", [("3v3", "focus_fire"), ("6v6", "kiter"), ("5v6", "random")])
def test_compiled_sensing_gives_the_bits_of_the_cell_by_cell_reference(scenario, blue):
    from starcraft_rl.sim.battle import ALIVE
    from starcraft_rl.sim.scenarios import make_scenario
    from starcraft_rl.sim.settings import GameSettings
    from starcraft_rl.viz.inspect import battle_at

    scn = make_scenario(scenario)
    checked = 0
    for game, frame in ((0, 40), (1, 90), (2, 150), (3, 230)):
        u, _, table, _ = battle_at(GameSettings(scenario, latency=0), 0, game, frame, blue, "focus_fire")
        for i in range(u.shape[0]):
            n_ally0, n_enemy0 = (scn.n_blue, scn.n_red) if i < scn.n_blue else (scn.n_red, scn.n_blue)
            if u[i, ALIVE] == 0.0 or max(n_ally0, n_enemy0) > int(AP[0]):
                continue
            got = sense_dense(u, i, -1, -1, table, AP, n_ally0, n_enemy0, 800.0)
            want = _sense_reference(u, i, table, AP, n_ally0, n_enemy0)
            assert got.tobytes() == want.tobytes(), (scenario, game, frame, i, np.flatnonzero(got != want))
            checked += 1
    assert checked >= 12
