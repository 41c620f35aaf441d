"""The state of one battle: a float64 matrix, one row per unit, one column per field.

Blue units come first, red after, so a team is a slice (as in SMAX). Integer fields (team, type,
order, target rows, timers) are stored as exact floats. The per-frame event matrix has the same
rows, and each script keeps its memory in a float matrix of the same rows (``scripts.MEM_*``).

Why a matrix, and not SMAX's named per-unit arrays of their own types (issue 29). Measured on
2026-12-22 on the 2-core AMD EPYC development machine: ``rules.move_units``, the costliest step of
the tick, written a second time on named arrays and run on the states of 200 duel games (random
against attack_closest, latency 2; the same results as the matrix's, state by state), with the
cycle counter around the rule, the layouts alternating, least of 7 passes, two runs::

    layout                          3v3            6v6
    matrix (this module)            222, 220       606, 606   counter ticks a call
    named arrays, all float64       0.97x, 0.99x   0.89x, 0.84x
    named arrays, int64 and bool    0.81x, 0.82x   0.75x, 0.76x

Rerun: ``git checkout a84968d && python -m benchmarks.run layout_ab`` (about 20 s after the
compile). So the layout is not free: on this rule typed named arrays (int64 type, order, target
and timers, bool alive and in range) take about a fifth fewer cycles at 3v3 and a quarter at 6v6,
mostly from the types rather than from splitting the matrix. Movement is about a third of a tick
and the tick about 60 % of a duel game (docs/speed.md), so this rule alone would make the duel
about 4 % faster; the other rules were not measured.

It stays a matrix for now; the change is a follow-up of its own, because:

- it is not local: ``u[i, FIELD]`` is indexed on more than 300 lines in 14 modules (the rules,
  the geometry, the scripts and their memory, the command latency, the scenarios, the agent's
  sensing and actions, the environments, ``inspect`` and the replay renderer);
- the compiled loops pass one array for the state (``game.Battle``), and each array a numba
  function takes travels as seven to nine machine words, so thirteen or more field arrays would
  make every call that is not inlined (``run_script`` and the scripts, the sensing) dearer unless
  the fields travel together; the measurement timed the rule inlined, as the tick has it;
- recordings store the matrix (``viz/replay/record.py``: ``battle``, float64 (frames + 1, units,
  N_FIELDS), read back by ``scrl replay file=``), so they would need a conversion or a new format;
- every published run must stay bit for bit the same (tests/test_published_runs.py): the
  measurement shows one rule moved with its arithmetic unchanged; each rule has to be shown so.

What it would take: typed named arrays in ``game.Battle``, the rules, scripts, latency and agent
moved over one module at a time with tests/test_sim_rules.py, tests/test_sim_shortcuts.py and the
published runs checked after each, the recording written as today's matrix at record time, and
``make bench-ab`` against the commit before, every item within the noise or faster.
"""

from __future__ import annotations

import numpy as np

from starcraft_rl.sim.units import ACCEL, HP_MAX, SHIELDS_MAX

# --- unit state columns -------------------------------------------------------------------------
X = 0
Y = 1  # y grows downwards, as on screen and in the engine
HX = 2  # heading as a unit vector: (1, 0) faces east, (0, 1) faces south
HY = 3
HP = 4
ALIVE = 5  # 1.0 or 0.0
TEAM = 6  # BLUE or RED
TYPE = 7  # row of the unit table
COOLDOWN = 8  # frames until the weapon is ready
WINDUP = 9  # frames until the shot of an attack under way fires (0: none under way)
LOCK = 10  # frames until the unit may move or turn again after a shot
ORDER = 11  # ORDER_STOP, ORDER_ATTACK or ORDER_MOVE
ORDER_TARGET = 12  # unit row, for ORDER_ATTACK
ORDER_X = 13  # point, for ORDER_MOVE
ORDER_Y = 14
SHOT_TARGET = 15  # target of the last shot, fired without moving since (a repeat is faster); -1 none
BULLET_TARGET = 16  # target of the bullet in flight; -1 none
BULLET_TIMER = 17  # frames until it lands; a shot following its target (units.FLIGHT_FOLLOWS): BULLET_DELAY at the shot, then
# BULLET_DELAY + 1 while it flies (it lands when it reaches its target: rules._fly, BULLET_X/Y below); one
# flying to a point (the vulture's grenade): its whole flight, counted at the shot (rules._flight_frames)
IN_RANGE = 18  # 1.0 if the unit stands for its attack: its target was in weapon range this frame
# (timing=engine: at its last order frame, or an attack is under way)
# timing=engine only (rules.py; all 0 under timing=frame, the rules of run identity formats 1 and 2)
ORDER_TIMER = 19  # the engine's order_process_timer: the order runs in a frame in which it is 0
MOVE_TIMER = 20  # the engine's move_target_timer: a chase refreshes its destination only at 0
DEST_X = 21  # where an attack order out of range walks to (the engine's move target)
DEST_Y = 22
SEEN_ORDER = 23  # the order fields as the last tick saw them: a difference is a new order
SEEN_TARGET = 24
SEEN_X = 25
SEEN_Y = 26
LIST_RANK = 27  # the unit's place in the engine's unit list, which the order timers are re-staggered by
SHIELDS = 28  # shield points (protoss; 0 for every other unit), whole or in 1/256 as the engine keeps them
WALK_PHASE = 29  # the frame of the walk cycle the unit's next step takes (units.WALK_*); 0 when it stood
HITS_LEFT = 30  # hits of the attack under way still to come, HIT_GAP apart (the zealot's second blade)
HIT_NEXT = 31  # the attack's next hit, from 0: the firebat's flame k lands units.SHIFT_0 + k px ahead of it
BULLET_X = 32  # a flying shot's position (the dragoon's: units.FLIGHT_TOP), and its speed in 1/256 px a frame
BULLET_Y = 33
BULLET_SPEED = 34
# a unit moved by its flingy.dat physics (the vulture: units.ACCEL > 0, rules._move_flingy); 0 for every other
FLINGY_SPEED = 35  # its speed, 1/256 px a frame (the engine's current_speed)
VEL_X = 36  # the direction it moves in, a unit vector (current_velocity_direction); its heading turns apart
VEL_Y = 37
N_FIELDS = 38

BLUE = 0
RED = 1

ORDER_STOP = 0
ORDER_ATTACK = 1
ORDER_MOVE = 2

# --- per-frame events, one row per unit ---------------------------------------------------------
DEALT = 0  # damage this unit's bullets did this frame
RECEIVED = 1  # damage this unit took this frame
KILLS = 2  # units this unit's bullets killed this frame
SHOTS = 3  # shots this unit fired this frame
DIED = 4  # 1.0 in the frame the unit died
HIT_BY = 5  # row of the last unit whose bullet hit this unit this frame; -1 none
HIT_ON = 6  # row of the unit this unit's bullet hit this frame; -1 none
N_EVENTS = 7

# --- game results -------------------------------------------------------------------------------
R_OUTCOME = 0  # +1 blue won, -1 red won, 0 draw (both sides emptied in one frame, or time limit)
R_FRAMES = 1
R_BLUE_ALIVE = 2
R_RED_ALIVE = 3
R_BLUE_HP = 4
R_RED_HP = 5
R_TIMEOUT = 6  # 1.0 if the time limit ended the game
N_RESULTS = 7


def empty_battle(n_units: int) -> np.ndarray:
    u = np.zeros((n_units, N_FIELDS))
    u[:, SHOT_TARGET] = -1.0
    u[:, BULLET_TARGET] = -1.0
    u[:, ORDER_TARGET] = -1.0
    u[:, SEEN_TARGET] = -1.0
    return u


def empty_events(n_units: int) -> np.ndarray:
    ev = np.zeros((n_units, N_EVENTS))
    ev[:, HIT_BY] = -1.0
    ev[:, HIT_ON] = -1.0
    return ev


def place_units(
    blue: list[tuple[float, float]],
    red: list[tuple[float, float]],
    table: np.ndarray,
    blue_heading: float = 0.0,
    red_heading: float = np.pi,  # radians, 0 = east
    unit_type: int = 0,
    types: list[int] | None = None,
) -> np.ndarray:
    """A battle with units at exact positions, full health, weapons ready: for tests and tools.
    Every unit is of type ``unit_type``, or ``types[i]`` row by row (blue's then red's)."""
    n = len(blue) + len(red)
    u = empty_battle(n)
    for i, (x, y) in enumerate(list(blue) + list(red)):
        t = unit_type if types is None else int(types[i])
        u[i, X], u[i, Y] = x, y
        u[i, TEAM] = BLUE if i < len(blue) else RED
        h = blue_heading if i < len(blue) else red_heading
        u[i, HX], u[i, HY] = np.cos(h), np.sin(h)
        u[i, TYPE] = t
        u[i, HP] = table[t, HP_MAX]
        u[i, SHIELDS] = table[t, SHIELDS_MAX]
        u[i, ALIVE] = 1.0
        if table[t, ACCEL] > 0.0:  # a flingy mover's velocity starts along its heading
            u[i, VEL_X], u[i, VEL_Y] = u[i, HX], u[i, HY]
    return u
