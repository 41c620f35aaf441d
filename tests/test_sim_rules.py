"""The simulator's rules pinned to Brood War's numbers (../shared/reference/brood-war-marine.md):
exact micro-scenarios, then invariants that must hold in every frame of many random games."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from starcraft_rl.sim.battle import (
    ALIVE,
    BLUE,
    DIED,
    HP,
    IN_RANGE,
    N_FIELDS,
    ORDER,
    ORDER_ATTACK,
    ORDER_STOP,
    ORDER_TARGET,
    R_FRAMES,
    R_OUTCOME,
    R_TIMEOUT,
    RECEIVED,
    RED,
    SHOTS,
    X,
    Y,
    empty_events,
    place_units,
)
from starcraft_rl.sim.game import play_scripted_games
from starcraft_rl.sim.geometry import in_weapon_range, update_geometry
from starcraft_rl.sim.rng import BLUE_STREAM, RED_STREAM, SIM_STREAM, new_state
from starcraft_rl.sim.rules import tick
from starcraft_rl.sim.scenarios import make_scenario, reset_battle, scenario_array
from starcraft_rl.sim.scripts import MEM_FIELDS, SCRIPTS, run_script, script_index
from starcraft_rl.sim.settings import Game
from starcraft_rl.sim.units import BOX_DOWN, BOX_LEFT, BOX_RIGHT, BOX_UP, SPEED, shots_to_kill, unit_table

TABLE = unit_table()
ARENA = 1000.0  # px, for hand-built positions: far from every edge


def geometry(u: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Events, reach and distance matrices for battle ``u``, the cache filled as after a reset."""
    n = len(u)
    reach, dist = np.zeros((n, n)), np.zeros((n, n))
    update_geometry(u, TABLE, reach, dist)
    return empty_events(n), reach, dist


# --- weapon range: box to box, measured with xy_length --------------------------------------------
def test_marines_side_by_side_are_in_range_up_to_145_px_horizontally():
    assert in_weapon_range(100.0, 100.0, 245.0, 100.0, TABLE, 0, 0)
    assert not in_weapon_range(100.0, 100.0, 246.0, 100.0, TABLE, 0, 0)
    assert in_weapon_range(245.0, 100.0, 100.0, 100.0, TABLE, 0, 0)  # and from the other side
    assert not in_weapon_range(246.0, 100.0, 100.0, 100.0, TABLE, 0, 0)


def test_marines_one_above_the_other_are_in_range_up_to_148_px_vertically():
    assert in_weapon_range(100.0, 100.0, 100.0, 248.0, TABLE, 0, 0)
    assert not in_weapon_range(100.0, 100.0, 100.0, 249.0, TABLE, 0, 0)
    assert in_weapon_range(100.0, 248.0, 100.0, 100.0, TABLE, 0, 0)
    assert not in_weapon_range(100.0, 249.0, 100.0, 100.0, TABLE, 0, 0)


@pytest.mark.parametrize(
    ("dx", "dy", "in_range"),
    [(145, 0, True), (146, 0, False), (0, 148, True), (0, 149, False)],
)
def test_a_marine_in_range_stands_and_fires_one_out_of_range_walks(dx, dy, in_range):
    heading = np.arctan2(dy, dx)  # the shooter already faces its target
    u = place_units([(300.0, 300.0)], [(300.0 + dx, 300.0 + dy)], TABLE, blue_heading=heading)
    ev, reach, dist = geometry(u)
    rng = new_state(0, 0, SIM_STREAM)
    shots = 0
    for frame in range(4):  # an attack starts, and fires first_attack_delay = 3 frames later
        u[0, ORDER], u[0, ORDER_TARGET] = ORDER_ATTACK, 1
        u[1, ORDER] = ORDER_STOP
        before = u[0, [X, Y]].copy()
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng)
        shots += ev[0, SHOTS]
        moved = float(np.hypot(*(u[0, [X, Y]] - before)))
        if in_range:
            assert u[0, IN_RANGE] == 1.0 and moved == 0.0, f"frame {frame}: should stand to shoot"
        else:
            assert u[0, IN_RANGE] == 0.0 and moved == pytest.approx(4.0), f"frame {frame}: should walk"
            break
    assert shots == (1 if in_range else 0)


# --- a kill: 7 shots, and the time the cooldowns allow ------------------------------------------
@pytest.mark.parametrize("seed", range(40))
def test_a_marine_kills_a_standing_marine_with_7_shots_within_the_cooldown_bounds(seed):
    assert shots_to_kill("marine", "marine") == 7
    u = place_units([(300.0, 300.0)], [(400.0, 300.0)], TABLE)
    ev, reach, dist = geometry(u)
    rng = new_state(seed, 0, SIM_STREAM)
    shot_frames, hits, frame = [], [], 0
    while u[1, ALIVE] == 1.0:
        frame += 1
        assert frame < 200, "the victim should be dead long before this"
        u[0, ORDER], u[0, ORDER_TARGET] = ORDER_ATTACK, 1  # the order is given before frame 1
        u[1, ORDER] = ORDER_STOP  # the victim does nothing
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng)
        if ev[0, SHOTS]:
            shot_frames.append(frame)
        if ev[1, RECEIVED]:
            hits.append(ev[1, RECEIVED])
    assert ev[1, DIED] == 1.0
    assert len(shot_frames) == 7 and hits == [6.0] * 6 + [4.0]  # 40 HP: six full hits, then the last 4
    # first shot: first_attack_delay (3) after the attack starts in frame 1; each next one a cooldown
    # of 15 + {-1, 0, +1, +2} plus the repeat delay (1) later; the bullet lands 1 frame after the shot
    assert shot_frames[0] == 1 + 3
    assert all(15 <= b - a <= 18 for a, b in itertools.pairwise(shot_frames))
    frames_from_attack_start = frame - 1
    assert 3 + 6 * (14 + 1) + 1 <= frames_from_attack_start <= 3 + 6 * (17 + 1) + 1  # [94, 112]


def test_cooldown_jitter_covers_its_four_values():
    """Over many shots every cooldown from 14 to 17 appears (15 + uniform{-1, 0, +1, +2})."""
    u = place_units([(300.0, 300.0)], [(400.0, 300.0)], TABLE)
    ev, reach, dist = geometry(u)
    rng = new_state(0, 0, SIM_STREAM)
    shot_frames = []
    for frame in range(1, 3000):
        u[1, HP] = 40.0  # an immortal target
        u[0, ORDER], u[0, ORDER_TARGET] = ORDER_ATTACK, 1
        u[1, ORDER] = ORDER_STOP
        tick(u, ev, TABLE, reach, dist, ARENA, ARENA, rng)
        if ev[0, SHOTS]:
            shot_frames.append(frame)
    intervals = np.diff(shot_frames) - 1  # minus the repeat delay
    assert set(intervals.tolist()) == {14, 15, 16, 17}
    assert intervals.mean() == pytest.approx(15.5, abs=0.15)


def test_the_time_limit_ends_a_game_as_a_draw():
    sc = scenario_array(make_scenario("3v3"))
    out = play_scripted_games(0, np.arange(3, dtype=np.int64), Game(sc, TABLE, 5, 0), 0, 0)
    assert (out[:, R_FRAMES] == 5).all() and (out[:, R_TIMEOUT] == 1).all() and (out[:, R_OUTCOME] == 0).all()


# --- invariants in every frame of many random games ---------------------------------------------
def frames_of_game(scenario: str, blue: str, red: str, seed: int, game: int, time_limit: int = 2400):
    """Yield (battle before, battle after, events) for every frame of one scripted game."""
    s = make_scenario(scenario)
    sc = scenario_array(s)
    n = s.n_units
    u = np.zeros((n, N_FIELDS))
    rng, rng_b, rng_r = (new_state(seed, game, k) for k in (SIM_STREAM, BLUE_STREAM, RED_STREAM))
    reset_battle(u, sc, TABLE, rng)
    ev, reach, dist = geometry(u)
    mem_b, mem_r = np.zeros((n, MEM_FIELDS)), np.zeros((n, MEM_FIELDS))
    mem_b[:, 0] = mem_r[:, 0] = -1.0
    yield None, u.copy(), ev.copy(), s
    for frame in range(time_limit):
        before = u.copy()
        run_script(script_index(blue), u, ev, BLUE, TABLE, reach, dist, mem_b, rng_b, frame)
        run_script(script_index(red), u, ev, RED, TABLE, reach, dist, mem_r, rng_r, frame)
        tick(u, ev, TABLE, reach, dist, s.width, s.height, rng)
        yield before, u.copy(), ev.copy(), s
        alive = u[:, ALIVE] == 1.0
        if not alive[: s.n_blue].any() or not alive[s.n_blue :].any():
            return


MATCHES = [
    ("3v3", "focus_fire", "builtin"),
    ("3v3", "kiter", "random"),
    ("6v6", "attack_closest", "attack_weakest"),
    ("6v6", "random", "random"),
    ("12v12", "builtin", "kiter"),
    ("5v6", "focus_fire", "attack_closest"),
    ("24v24", "focus_fire", "focus_fire"),
    ("6v6", "no_overkill", "weakest_closest"),
    ("6v6", "kiter", "builtin_guard"),
    ("15v16", "weakest_closest", "no_overkill"),
    ("6v6", "legacy_builtin", "builtin_nochase"),
]


@pytest.mark.parametrize(("scenario", "blue", "red"), MATCHES)
def test_every_frame_keeps_speed_boxes_arena_and_hit_points_in_bounds(scenario, blue, red):
    box = TABLE[0]
    for game in range(6):
        for before, u, ev, s in frames_of_game(scenario, blue, red, seed=11, game=game):
            alive = u[:, ALIVE] == 1.0
            x, y = u[:, X], u[:, Y]
            # nobody leaves the arena: the whole box stays inside [0, width-1] x [0, height-1]
            assert (x - box[BOX_LEFT] >= 0).all() and (x + box[BOX_RIGHT] <= s.width - 1).all()
            assert (y - box[BOX_UP] >= 0).all() and (y + box[BOX_DOWN] <= s.height - 1).all()
            # no two living units' 17 x 20 boxes share a pixel
            dx = np.abs(x[:, None] - x[None, :])
            dy = np.abs(y[:, None] - y[None, :])
            pair = alive[:, None] & alive[None, :] & ~np.eye(len(u), dtype=bool)
            overlapping = pair & (dx < 17.0) & (dy < 20.0)
            assert not overlapping.any(), (
                f"{scenario} game {game}: boxes overlap at {np.argwhere(overlapping)[0]}"
            )
            # hit points stay in [0, 40]; the dead have none
            assert (u[:, HP] >= 0).all() and (u[:, HP] <= box[0]).all()
            assert (u[~alive, HP] == 0).all()
            if before is None:
                continue
            # speed never exceeds 4 px a frame; hit points never rise; the dead stay dead
            step = np.hypot(u[:, X] - before[:, X], u[:, Y] - before[:, Y])
            assert (step <= box[SPEED] + 1e-9).all()
            assert (u[:, HP] <= before[:, HP]).all()
            assert (u[:, ALIVE] <= before[:, ALIVE]).all()
            assert ((before[:, ALIVE] - u[:, ALIVE]) == ev[:, DIED]).all()


def test_all_scripts_are_covered_by_the_invariant_games():
    assert {name for _, b, r in MATCHES for name in (b, r)} == set(SCRIPTS)
