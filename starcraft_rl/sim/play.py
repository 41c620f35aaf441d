"""The compiled loop that plays scripted games: a batch of whole games, one after the other.

Each game draws from its own streams, derived from (run seed, game index), so its result does not
depend on which batch or process plays it.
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
from starcraft_rl.sim.rng import BLUE_STREAM, RED_STREAM, SIM_STREAM, seed_stream
from starcraft_rl.sim.rules import clear_events, count_alive, tick
from starcraft_rl.sim.scenarios import reset_battle
from starcraft_rl.sim.scripts import MEM_FIELDS, run_script


@njit(cache=True)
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
def play_scripted_games(seed: int, games, sc, table, blue_script: int, red_script: int, time_limit: int):
    """Play game indices ``games`` (int64[n]) of scenario array ``sc``; returns results (n, N_RESULTS)."""
    n_units = int(sc[0]) + int(sc[1])
    u = np.zeros((n_units, N_FIELDS))
    ev = np.zeros((n_units, N_EVENTS))
    mem_b = np.zeros((n_units, MEM_FIELDS))
    mem_r = np.zeros((n_units, MEM_FIELDS))
    reach = np.zeros((n_units, n_units))
    dist = np.zeros((n_units, n_units))
    rng = np.zeros(1, dtype=np.uint64)
    rng_b = np.zeros(1, dtype=np.uint64)
    rng_r = np.zeros(1, dtype=np.uint64)
    out = np.zeros((games.shape[0], N_RESULTS))
    for g in range(games.shape[0]):
        seed_stream(rng, seed, games[g], SIM_STREAM)
        seed_stream(rng_b, seed, games[g], BLUE_STREAM)
        seed_stream(rng_r, seed, games[g], RED_STREAM)
        reset_battle(u, sc, table, rng)
        update_geometry(u, table, reach, dist)
        clear_events(ev)
        mem_b[:, :] = 0.0
        mem_r[:, :] = 0.0
        mem_b[:, 0] = -1.0
        mem_r[:, 0] = -1.0
        frame = 0
        while True:
            run_script(blue_script, u, ev, BLUE, table, reach, dist, mem_b, rng_b, frame)
            run_script(red_script, u, ev, RED, table, reach, dist, mem_r, rng_r, frame)
            tick(u, ev, table, reach, dist, sc[2], sc[3], rng)
            frame += 1
            if count_alive(u, BLUE) == 0 or count_alive(u, RED) == 0:
                game_result(u, frame, False, out[g])
                break
            if frame >= time_limit:
                game_result(u, frame, True, out[g])
                break
    return out
