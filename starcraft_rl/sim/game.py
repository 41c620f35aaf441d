"""A game's start, its frame and its end, and the compiled loop that plays scripted games: a batch of
whole games, one after the other.

Every game of every caller starts with ``start_game`` (its three random streams, derived from (run
seed, game index), so its result does not depend on which batch or process plays it; the start
formation; with ``timing=engine`` the unit list's order; the geometry cache; the events; the scripts' memory) and ends with ``game_over`` (which
writes its result row, ``battle.R_*``). A game's settings are one bundle, ``Game``
(sim/settings.py: scenario array, unit table, time limit, latency); what one game's simulator holds
travels as another, ``Battle``; a ``Record`` receives the battle and event matrices of every frame
(replays, ``inspect``).

One frame, written once here and played by every loop (the scripted loop below, the agent's
controller in agent/controller.py, benchmarks/tick.py):

    (1) blue's controller takes its turn  ``script_turn`` (a script), or the agent's decisions
    (2) red's controller takes its turn   ``script_turn``
    (3) the commands due take effect      ``deliver``   (sim/latency.py; none without latency)
    (4) the simulator ticks               ``play_tick`` (sim/rules.py)
    (5) the game may be over              ``game_over``

A controller's orders become commands in flight through ``script_turn`` (or, for the agent,
``commit_commands`` after its decisions), except for the engine's own unit AI (scripts.is_engine),
which gives no commands: the rule is in ``script_turn`` alone.

Exact shortcuts make the scripted loop fast without changing any result (tests play every pair of
scripts with and without them): a pure script (scripts.PURE_SCRIPTS) is not called again while
nothing it reads has changed, nor when it is known to repeat the orders its units show
(scripts.repeats_orders: attack_closest), nor is ``random`` between its decision frames while
none of its units loses its order; and when both sides are pure or random, the frames in which
only timers count down are played in one step (rules.quiet_ticks; with ``timing=engine``
rules.engine_quiet_ticks) in place of (4), stopping at
random's next decision frame and at the next delivery of a command. ``shortcuts=False`` plays
every frame in full; a recording turns the quiet frames' shortcut off, since it wants every frame.
"""

from __future__ import annotations

from typing import NamedTuple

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
from starcraft_rl.sim.jit import inline_kernel, kernel
from starcraft_rl.sim.latency import (
    Commands,
    commit_commands,
    deliver_commands,
    new_commands,
    next_delivery,
    reset_commands,
    view_commands,
)
from starcraft_rl.sim.rng import BLUE_STREAM, RED_STREAM, SIM_STREAM, seed_stream
from starcraft_rl.sim.rules import (
    CH_ALIVE,
    CH_ALL,
    CH_HP_BLUE,
    CH_HP_RED,
    CH_ORDER,
    CH_POS,
    TIMING_ENGINE,
    clear_events,
    count_alive,
    engine_quiet_ticks,
    engine_skip_quiet_ticks,
    quiet_ticks,
    skip_quiet_ticks,
    tick,
)
from starcraft_rl.sim.scenarios import (
    SC_HEIGHT,
    SC_N_BLUE,
    SC_N_RED,
    SC_WIDTH,
    reset_battle,
    shuffle_unit_list,
)
from starcraft_rl.sim.scripts import (
    MEM_FIELDS,
    MEM_TARGET,
    RANDOM,
    is_engine,
    is_pure,
    random_next_decision,
    repeats_orders,
    run_script,
)

# what a pure script of each side reads (positions, who lives, orders, the enemy's hit points):
# it must run again after a tick that changed one of these
BLUE_INPUTS = CH_POS | CH_ALIVE | CH_ORDER | CH_HP_RED
RED_INPUTS = CH_POS | CH_ALIVE | CH_ORDER | CH_HP_BLUE
# random acts only at its decision frames (scripts.random_next_decision) and when one of its units
# lost its order (stopped: an order changed; its target died), and draws dice only then: between
# these a call does nothing, so it is skipped too. (A death also sets CH_ORDER: the dead unit stops.)
RANDOM_INPUTS = CH_ORDER | CH_ALIVE
# A delivered command (sim/latency.py) wakes no script. A controller sees each of its units' last
# command in flight (view_commands), or its effective order if none is in flight; a delivery
# leaves that last command shown, still in flight or now the effective order, so no unit shows its
# controller anything new. The enemy's effective orders do change, but no skipped script reads
# them (scripts.PURE_SCRIPTS read no orders, random only its own units'). What the tick then
# changes is reported by the tick (its return value).
NEVER = 1 << 40


class Battle(NamedTuple):
    """One game's simulator state, as the compiled loops pass it (``new_battle`` allocates it)."""

    u: np.ndarray  # (n_units, N_FIELDS) the battle matrix (battle.py)
    ev: np.ndarray  # (n_units, N_EVENTS) the events of the frame just played
    reach: np.ndarray  # (n_units, n_units) geometry cache: i can shoot j now
    dist: np.ndarray  # (n_units, n_units) geometry cache: centre distance
    mem_b: np.ndarray  # (n_units, MEM_FIELDS) blue script's memory
    mem_r: np.ndarray  # (n_units, MEM_FIELDS) red script's memory
    rng: np.ndarray  # uint64[1] the engine's dice (SIM_STREAM)
    rng_b: np.ndarray  # uint64[1] blue's controller (a script's dice, the learner's exploration)
    rng_r: np.ndarray  # uint64[1] red's controller
    cmd: Commands  # commands in flight (sim/latency.py); latency 0: unused


class Record(NamedTuple):
    """Every frame of a game: row f is the state after f ticks (row 0 the start, before anyone
    acts); frames past the buffer's length are not kept. The loops take ``None`` for no record (a
    version of them compiled without the recording)."""

    battle: np.ndarray  # (frames, n_units, N_FIELDS)
    events: np.ndarray  # (frames, n_units, N_EVENTS)


@njit(cache=True)
def new_battle(game) -> Battle:
    """Buffers for one game of Game ``game``'s units, whose commanded orders take effect
    ``game.latency`` frames after they are given (sim/latency.py); ``start_game`` fills them."""
    n_units = int(game.sc[SC_N_BLUE]) + int(game.sc[SC_N_RED])
    latency = game.latency
    return Battle(np.zeros((n_units, N_FIELDS)), np.zeros((n_units, N_EVENTS)), np.zeros((n_units, n_units)),
                  np.zeros((n_units, n_units)), np.zeros((n_units, MEM_FIELDS)), np.zeros((n_units, MEM_FIELDS)),
                  np.zeros(1, dtype=np.uint64), np.zeros(1, dtype=np.uint64), np.zeros(1, dtype=np.uint64),
                  new_commands(n_units, latency))


@njit(cache=True)
def new_record(frames: int, n_units: int) -> Record:
    """A record of the first ``frames`` frames (the start included)."""
    return Record(np.zeros((frames, n_units, N_FIELDS)), np.zeros((frames, n_units, N_EVENTS)))


@kernel
def start_game(seed: int, index: int, game, b) -> None:
    """Start game ``index`` of run ``seed`` in Battle ``b``: its three random streams, the start
    formation of Game ``game``'s scenario, the geometry cache, cleared events, empty script
    memories, no command in flight."""
    seed_stream(b.rng, seed, index, SIM_STREAM)
    seed_stream(b.rng_b, seed, index, BLUE_STREAM)
    seed_stream(b.rng_r, seed, index, RED_STREAM)
    reset_battle(b.u, game.sc, game.table, b.rng)
    if game.timing == TIMING_ENGINE:
        shuffle_unit_list(b.u, b.rng)
    update_geometry(b.u, game.table, b.reach, b.dist)
    clear_events(b.ev)
    for i in range(b.u.shape[0]):
        for k in range(MEM_FIELDS):
            b.mem_b[i, k] = 0.0
            b.mem_r[i, k] = 0.0
        b.mem_b[i, MEM_TARGET] = -1.0
        b.mem_r[i, MEM_TARGET] = -1.0
    reset_commands(b.cmd)


@inline_kernel
def commands(game, script: int) -> bool:
    """Whether a controller's orders are commands in flight: with command latency, for every
    controller but the engine's own unit AI, which gives no commands (sim/latency.py)."""
    return game.latency > 0 and not is_engine(script)


@inline_kernel
def script_turn(game, b, script: int, team: int, mem, rng, frame: int) -> None:
    """Steps (1)/(2): side ``team``'s scripted player takes its turn at ``frame`` in Battle ``b``: it
    writes its orders, which become commands in flight where ``commands`` says so."""
    lat = commands(game, script)
    if lat:
        view_commands(b.u, b.cmd, team)
    run_script(script, b.u, b.ev, team, game.table, b.reach, b.dist, mem, rng, frame, game.timing)
    if lat:
        commit_commands(b.u, b.cmd, team, frame)


@inline_kernel
def deliver(game, b, frame: int) -> int:
    """Step (3): the commands due at ``frame`` take effect in this frame's tick; returns CH_ORDER if
    an order changed (sim/latency.py)."""
    if game.latency > 0:
        return deliver_commands(b.u, b.cmd, frame)
    return 0


@inline_kernel
def play_tick(game, b, frame: int) -> int:
    """Step (4): one tick of the simulator (rules.tick), frame ``frame`` -> ``frame + 1``, with the
    game's timing; returns what it changed (CH_*)."""
    return tick(b.u, b.ev, game.table, b.reach, b.dist, game.sc[SC_WIDTH], game.sc[SC_HEIGHT], b.rng,
                game.timing, frame)


@inline_kernel
def record_frame(rec, frame: int, b) -> None:
    """Keep frame ``frame`` of Battle ``b`` in Record ``rec`` if it has room."""
    if frame < rec.battle.shape[0]:
        for i in range(b.u.shape[0]):
            for k in range(b.u.shape[1]):
                rec.battle[frame, i, k] = b.u[i, k]
            for k in range(b.ev.shape[1]):
                rec.events[frame, i, k] = b.ev[i, k]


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


@inline_kernel
def game_over(u, frame: int, time_limit: int, out) -> bool:
    """Whether the game ends after ``frame`` frames: a side has no units (both: a draw), or the time
    limit (a draw); if so, its result row goes to ``out``."""
    if count_alive(u, BLUE) == 0 or count_alive(u, RED) == 0:
        game_result(u, frame, False, out)
        return True
    if frame >= time_limit:
        game_result(u, frame, True, out)
        return True
    return False


@njit(cache=True)
def play_scripted_games(seed: int, games, game, blue_script: int, red_script: int, shortcuts: bool = True):
    """Play game indices ``games`` (int64[n]) of Game ``game`` between two scripts (SCRIPTS indices);
    returns results (n, N_RESULTS).

    ``shortcuts`` (default) uses the exact shortcuts of the module docstring; False plays every
    frame in full, for tests and for measuring what they save."""
    out = np.zeros((games.shape[0], N_RESULTS))
    _play_games(seed, games, game, blue_script, red_script, shortcuts, new_battle(game), None, out)
    return out


@njit(cache=True)
def record_scripted_game(seed: int, index: int, game, blue_script: int, red_script: int, rec):
    """Play game ``index`` as play_scripted_games does, keeping its frames in Record ``rec``
    (``time_limit + 1`` frames hold every game); returns its result row."""
    out = np.zeros((1, N_RESULTS))
    games = np.full(1, index, dtype=np.int64)
    _play_games(seed, games, game, blue_script, red_script, True, new_battle(game), rec, out)
    return out[0]


@kernel
def _play_games(seed, games, game, blue_script, red_script, shortcuts, b, rec, out) -> None:
    """The loop of play_scripted_games over Battle ``b`` (a kernel cannot allocate), recording into
    ``rec`` (or None): the frame of the module docstring, with its shortcuts."""
    u, ev, reach, dist, mem_b, mem_r, rng, rng_b, rng_r, cmd = b
    table, time_limit = game.table, game.time_limit
    lat = game.latency > 0
    skip_b = shortcuts and (is_pure(blue_script) or blue_script == RANDOM)
    skip_r = shortcuts and (is_pure(red_script) or red_script == RANDOM)
    jump = skip_b and skip_r and rec is None
    engine = game.timing == TIMING_ENGINE
    inputs_b = RANDOM_INPUTS if blue_script == RANDOM else BLUE_INPUTS
    inputs_r = RANDOM_INPUTS if red_script == RANDOM else RED_INPUTS
    due_b = due_r = NEVER  # the frame by which a random side must be called again (pure: never)
    # the teams and the first frame as int64 variables, not literals: numba compiles a callee once
    # for each literal value an argument takes (and, while inferring the loop's types, once for the
    # literal 0 a counter starts at), so the scripts would be compiled four times over
    blue, red = np.int64(BLUE), np.int64(RED)
    for g in range(games.shape[0]):
        start_game(seed, games[g], game, b)
        if rec is not None:
            record_frame(rec, 0, b)
        frame = np.int64(0)
        changed = CH_ALL
        jumped = False
        while True:
            # (1), (2): a side's turn, unless nothing it reads changed, or it would give every unit
            # the order the unit already shows
            if not (skip_b and (changed & inputs_b == 0 and frame < due_b
                                or repeats_orders(blue_script, u, blue, reach, dist, cmd))):
                script_turn(game, b, blue_script, blue, mem_b, rng_b, frame)
                if blue_script == RANDOM:
                    due_b = random_next_decision(u, blue, mem_b)
            if not (skip_r and (changed & inputs_r == 0 and frame < due_r
                                or repeats_orders(red_script, u, red, reach, dist, cmd))):
                script_turn(game, b, red_script, red, mem_r, rng_r, frame)
                if red_script == RANDOM:
                    due_r = random_next_decision(u, red, mem_r)
            delivered = deliver(game, b, frame)  # (3)
            # quiet ticks, if the last tick did not move anyone (after a move, the next tick
            # nearly always moves or turns someone, so the check would be wasted; skipping it
            # changes nothing but speed)
            # (nor in a frame that delivered a command: a new order usually sets someone turning
            # or walking; this too changes nothing but speed)
            if jump and not jumped and changed & CH_POS == 0 and delivered == 0:
                # (not past a random side's next decision: the scripts are called again there,
                # nor past the next command's delivery)
                until = min(time_limit, due_b, due_r)
                if lat:
                    until = min(until, next_delivery(cmd))
                if engine:
                    k = engine_quiet_ticks(u, table, reach, until - frame, frame)
                else:
                    k = quiet_ticks(u, table, reach, until - frame)
                if k > 0:
                    if engine:
                        changed = engine_skip_quiet_ticks(u, ev, table, reach, k, rng)
                    else:
                        changed = skip_quiet_ticks(u, ev, table, reach, k, rng)
                    frame += k
                    jumped = True
                    if frame >= time_limit and game_over(u, frame, time_limit, out[g]):
                        break
                    continue
            jumped = False
            changed = play_tick(game, b, frame)  # (4)
            frame += 1
            if rec is not None:
                record_frame(rec, frame, b)
            # (5)
            if (changed & CH_ALIVE or frame >= time_limit) and game_over(u, frame, time_limit, out[g]):
                break
