"""The compiled loop that plays scripted games: a batch of whole games, one after the other.

Each game draws from its own streams, derived from (run seed, game index), so its result does not
depend on which batch or process plays it.

Two exact shortcuts make the loop fast without changing any result (tests play every pair of
scripts with and without them): a pure script (scripts.PURE_SCRIPTS) is not called again while
nothing it reads has changed, nor is ``random`` between its decision frames while none of its units
loses its order; and when both sides are pure or random, the frames in which only timers count
down are played in one step (rules.quiet_ticks), stopping at random's next decision frame.
``shortcuts=False`` plays every frame in full.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from starcraft_rl.sim.battle import (
    ALIVE,
    BLUE,
    HP,
    N_EVENTS,
    N_FIELDS,
    N_RESULTS,
    R_BLUE_ALIVE,
    R_BLUE_HP,
    R_FRAMES,
    R_OUTCOME,
    R_RED_ALIVE,
    R_RED_HP,
    R_TIMEOUT,
    RED,
    TEAM,
)
from starcraft_rl.sim.geometry import update_geometry
from starcraft_rl.sim.jit import kernel
from starcraft_rl.sim.rng import BLUE_STREAM, RED_STREAM, SIM_STREAM, seed_stream
from starcraft_rl.sim.rules import (
    CH_ALIVE,
    CH_ALL,
    CH_HP_BLUE,
    CH_HP_RED,
    CH_ORDER,
    CH_POS,
    clear_events,
    count_alive,
    quiet_ticks,
    skip_quiet_ticks,
    tick,
)
from starcraft_rl.sim.scenarios import reset_battle
from starcraft_rl.sim.scripts import MEM_FIELDS, RANDOM, is_pure, random_next_decision, run_script

# what a pure script of each side reads (positions, who lives, orders, the enemy's hit points):
# it must run again after a tick that changed one of these
BLUE_INPUTS = CH_POS | CH_ALIVE | CH_ORDER | CH_HP_RED
RED_INPUTS = CH_POS | CH_ALIVE | CH_ORDER | CH_HP_BLUE
# random acts only at its decision frames (scripts.random_next_decision) and when one of its units
# lost its order (stopped: an order changed; its target died), and draws dice only then: between
# these a call does nothing, so it is skipped too. (A death also sets CH_ORDER: the dead unit stops.)
RANDOM_INPUTS = CH_ORDER | CH_ALIVE
NEVER = 1 << 40


@kernel
def game_result(u, frame: int, timeout: bool, out) -> None:
    """Write one game's result row (see battle.R_*)."""
    nb = count_alive(u, BLUE)
    nr = count_alive(u, RED)
    hb, hr = 0.0, 0.0
    for i in range(u.shape[0]):
        if u[i, ALIVE] == 1.0:
            if u[i, TEAM] == BLUE:
                hb += u[i, HP]
            else:
                hr += u[i, HP]
    out[R_OUTCOME] = 0.0 if timeout else (1.0 if nr == 0 and nb > 0 else (-1.0 if nb == 0 and nr > 0 else 0.0))
    out[R_FRAMES] = frame
    out[R_BLUE_ALIVE] = nb
    out[R_RED_ALIVE] = nr
    out[R_BLUE_HP] = hb
    out[R_RED_HP] = hr
    out[R_TIMEOUT] = 1.0 if timeout else 0.0


@njit(cache=True)
def play_scripted_games(seed: int, games, sc, table, blue_script: int, red_script: int, time_limit: int,
                        shortcuts: bool = True):
    """Play game indices ``games`` (int64[n]) of scenario array ``sc``; returns results (n, N_RESULTS).

    ``shortcuts`` (default) uses the exact shortcuts of the module docstring; False plays every
    frame in full, for tests and for measuring what they save."""
    n_units = int(sc[0]) + int(sc[1])
    out = np.zeros((games.shape[0], N_RESULTS))
    _play_games(seed, games, sc, table, blue_script, red_script, time_limit, shortcuts,
                np.zeros((n_units, N_FIELDS)), np.zeros((n_units, N_EVENTS)),
                np.zeros((n_units, MEM_FIELDS)), np.zeros((n_units, MEM_FIELDS)),
                np.zeros((n_units, n_units)), np.zeros((n_units, n_units)),
                np.zeros(1, dtype=np.uint64), np.zeros(1, dtype=np.uint64), np.zeros(1, dtype=np.uint64), out)
    return out


@kernel
def _play_games(seed, games, sc, table, blue_script, red_script, time_limit, shortcuts,
                u, ev, mem_b, mem_r, reach, dist, rng, rng_b, rng_r, out) -> None:
    """The loop of play_scripted_games, over buffers it allocated (a kernel cannot allocate)."""
    skip_b = shortcuts and (is_pure(blue_script) or blue_script == RANDOM)
    skip_r = shortcuts and (is_pure(red_script) or red_script == RANDOM)
    jump = skip_b and skip_r
    inputs_b = RANDOM_INPUTS if blue_script == RANDOM else BLUE_INPUTS
    inputs_r = RANDOM_INPUTS if red_script == RANDOM else RED_INPUTS
    due_b = due_r = NEVER  # the frame by which a random side must be called again (pure: never)
    for g in range(games.shape[0]):
        seed_stream(rng, seed, games[g], SIM_STREAM)
        seed_stream(rng_b, seed, games[g], BLUE_STREAM)
        seed_stream(rng_r, seed, games[g], RED_STREAM)
        reset_battle(u, sc, table, rng)
        update_geometry(u, table, reach, dist)
        clear_events(ev)
        for i in range(u.shape[0]):
            for k in range(MEM_FIELDS):
                mem_b[i, k] = 0.0
                mem_r[i, k] = 0.0
            mem_b[i, 0] = -1.0
            mem_r[i, 0] = -1.0
        frame = 0
        changed = CH_ALL
        jumped = False
        while True:
            if not (skip_b and changed & inputs_b == 0 and frame < due_b):
                run_script(blue_script, u, ev, BLUE, table, reach, dist, mem_b, rng_b, frame)
                if blue_script == RANDOM:
                    due_b = random_next_decision(u, BLUE, mem_b)
            if not (skip_r and changed & inputs_r == 0 and frame < due_r):
                run_script(red_script, u, ev, RED, table, reach, dist, mem_r, rng_r, frame)
                if red_script == RANDOM:
                    due_r = random_next_decision(u, RED, mem_r)
            # quiet ticks, if the last tick did not move anyone (after a move, the next tick
            # nearly always moves or turns someone, so the check would be wasted; skipping it
            # changes nothing but speed)
            if jump and not jumped and changed & CH_POS == 0:
                # (not past a random side's next decision: the scripts are called again there)
                k = quiet_ticks(u, table, reach, min(time_limit, due_b, due_r) - frame)
                if k > 0:
                    changed = skip_quiet_ticks(u, ev, table, reach, k, rng)
                    frame += k
                    jumped = True
                    if frame >= time_limit:
                        game_result(u, frame, True, out[g])
                        break
                    continue
            jumped = False
            changed = tick(u, ev, table, reach, dist, sc[2], sc[3], rng)
            frame += 1
            if changed & CH_ALIVE and (count_alive(u, BLUE) == 0 or count_alive(u, RED) == 0):
                game_result(u, frame, False, out[g])
                break
            if frame >= time_limit:
                game_result(u, frame, True, out[g])
                break
