"""Command latency: an order a program gives reaches the game ``latency`` frames later.

The paper's agent commanded the game through BWAPI, whose commands take effect only after the game's
command latency: BWAPI's ``Latency::SinglePlayer`` is 2 frames (bwapi ``BWAPILIB/include/BWAPI/
Latency.h``: ``SinglePlayer = 2``; ``GameImpl::getLatencyFrames`` returns it for a single-player
game), so the project's default is ``latency=2`` (sim/settings.py ``LATENCY``). It applies alike to the learning
agent and to every scripted player, blue or red, except the engine's own unit AI (``builtin`` and
its variants, scripts.ENGINE_SCRIPTS), which gives no commands: it runs inside the engine.

How it works, for one team's controller (a script, or the agent's decisions):

    view_commands    before it runs: each unit with commands in flight shows the last one in its
                     order fields, as BWAPI's latency compensation shows a program its own orders
                     (``Unit::getOrder``/``getTarget`` of a command just given); the unit's
                     effective order is kept aside
    (the controller reads and writes orders as with no latency)
    commit_commands  after it: an order that differs from what the unit showed is a new command,
                     queued to take effect at frame + latency; the effective orders are put back
    deliver_commands before the tick of frame f: every command due at f becomes the unit's order

So an order given at frame f (before the tick f -> f+1) first acts in the tick f+latency ->
f+latency+1: exactly ``latency`` frames later than with no latency. An order equal to the one the
unit shows is no command (a script that repeats its orders every frame gives none), as BWAPI drops
a command identical to the unit's last one within its latency. A dead unit's commands are dropped.
With ``latency=0`` none of this runs (the loops test ``latency > 0``), so results are exactly those
of the simulator without it.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from starcraft_rl.sim.battle import (
    ALIVE,
    ORDER,
    ORDER_ATTACK,
    ORDER_MOVE,
    ORDER_TARGET,
    ORDER_X,
    ORDER_Y,
    TEAM,
)
from starcraft_rl.sim.jit import inline_kernel, kernel
from starcraft_rl.sim.rules import CH_ORDER
from starcraft_rl.sim.settings import MAX_LATENCY

# a queued command: when it takes effect, and the four order fields
CMD_DUE = 0
CMD_ORDER = 1
CMD_TARGET = 2
CMD_X = 3
CMD_Y = 4
N_CMD = 5
NEVER = 1 << 40
# the four order fields are consecutive columns (ORDER + k)
assert (ORDER_TARGET, ORDER_X, ORDER_Y) == (ORDER + 1, ORDER + 2, ORDER + 3)


class Commands(NamedTuple):
    """The commands in flight of one game (``new_commands``; ``reset_commands`` at a game's start)."""

    queue: np.ndarray  # (n_units, MAX_LATENCY + 1, N_CMD) each unit's commands in flight, oldest first
    count: np.ndarray  # int64 (n_units,) how many
    saved: np.ndarray  # (n_units, 4) a viewing team's effective order fields (ORDER..ORDER_Y)
    viewing: np.ndarray  # bool (2,) a team's controller is running on the view (view_commands)
    latency: np.ndarray  # int64 (1,) frames
    due: np.ndarray  # int64 (1,) the first frame at which a queued command is due (NEVER: none queued)


@njit(cache=True)
def new_commands(n_units: int, latency: int) -> Commands:
    c = Commands(np.zeros((n_units, MAX_LATENCY + 1, N_CMD)), np.zeros(n_units, dtype=np.int64),
                 np.zeros((n_units, 4)), np.zeros(2, dtype=np.bool_), np.zeros(1, dtype=np.int64),
                 np.full(1, NEVER, dtype=np.int64))
    c.latency[0] = latency
    return c


@inline_kernel
def reset_commands(c) -> None:
    """No command in flight, no team viewing (a game's start)."""
    for i in range(c.count.shape[0]):
        c.count[i] = 0
    c.viewing[0] = False
    c.viewing[1] = False
    c.due[0] = NEVER


@inline_kernel
def _same_order(u, i: int, q, k: int) -> bool:
    """Whether unit i's order fields give the order of queued command k of ``q`` (its fields that
    matter: the target of an attack, the point of a move)."""
    order = u[i, ORDER]
    if order != q[k, CMD_ORDER]:
        return False
    if order == ORDER_ATTACK:
        return u[i, ORDER_TARGET] == q[k, CMD_TARGET]
    if order == ORDER_MOVE:
        return u[i, ORDER_X] == q[k, CMD_X] and u[i, ORDER_Y] == q[k, CMD_Y]
    return True


@inline_kernel
def _differs_from_saved(u, i: int, saved) -> bool:
    """Whether unit i's order fields give another order than its effective one in ``saved``."""
    order = u[i, ORDER]
    if order != saved[i, 0]:
        return True
    if order == ORDER_ATTACK:
        return u[i, ORDER_TARGET] != saved[i, 1]
    if order == ORDER_MOVE:
        return u[i, ORDER_X] != saved[i, 2] or u[i, ORDER_Y] != saved[i, 3]
    return False


@inline_kernel
def shown_field(u, c, i: int, col: int) -> float:
    """Order field ``col`` (ORDER .. ORDER_Y) of unit i as its controller sees it: from its last
    command in flight if it has one and lives, else its own (with no latency no command is ever in
    flight)."""
    n = c.count[i]
    if n > 0 and u[i, ALIVE] == 1.0:
        return c.queue[i, n - 1, CMD_ORDER + col - ORDER]
    return u[i, col]


@kernel
def view_commands(u, c, team: int) -> None:
    """Before ``team``'s controller runs: its units show their last command in flight (their
    effective orders are kept in ``c.saved``). Does nothing if the team is already viewing."""
    if c.viewing[team]:
        return
    c.viewing[team] = True
    for i in range(u.shape[0]):
        if u[i, TEAM] != team:
            continue
        for k in range(4):
            c.saved[i, k] = u[i, ORDER + k]
        for k in range(4):
            u[i, ORDER + k] = shown_field(u, c, i, ORDER + k)


@kernel
def commit_commands(u, c, team: int, frame: int) -> None:
    """After ``team``'s controller ran at ``frame``: each living unit whose order differs from what
    it showed gets a command due at ``frame + latency``; then every unit of the team has its
    effective order back. Does nothing if the team is not viewing."""
    if not c.viewing[team]:
        return
    c.viewing[team] = False
    due = frame + c.latency[0]
    for i in range(u.shape[0]):
        if u[i, TEAM] != team:
            continue
        if u[i, ALIVE] == 1.0:
            n = c.count[i]
            new = not _same_order(u, i, c.queue[i], n - 1) if n > 0 else _differs_from_saved(u, i, c.saved)
            if new:
                if n == c.queue.shape[1]:  # cannot happen (one command a frame, latency + 1 frames)
                    n -= 1
                c.queue[i, n, CMD_DUE] = due
                for k in range(4):
                    c.queue[i, n, CMD_ORDER + k] = u[i, ORDER + k]
                c.count[i] = n + 1
                c.due[0] = min(c.due[0], due)
        for k in range(4):
            u[i, ORDER + k] = c.saved[i, k]


@inline_kernel
def shows_attack(u, c, i: int, j: int) -> bool:
    """Whether unit i shows its controller (``shown_field``) an attack on j."""
    return shown_field(u, c, i, ORDER) == ORDER_ATTACK and shown_field(u, c, i, ORDER_TARGET) == j


@inline_kernel
def deliver_commands(u, c, frame: int) -> int:
    """Before the tick of ``frame``: every command due by then becomes its unit's order (a dead
    unit's are dropped). Returns CH_ORDER if an order changed, else 0. Before the first frame at
    which a command is due (``c.due``), there is nothing to do, and it returns at once (most
    frames: the scripts repeat their orders, which are no commands)."""
    if frame < c.due[0]:
        return 0
    return _deliver(u, c, frame)


@kernel
def _deliver(u, c, frame: int) -> int:
    """deliver_commands, when a command is due: deliver, then find the next due frame."""
    changed = 0
    due = NEVER
    for i in range(u.shape[0]):
        n = c.count[i]
        if n == 0:
            continue
        if u[i, ALIVE] == 0.0:
            c.count[i] = 0
            continue
        m = 0
        while m < n and c.queue[i, m, CMD_DUE] <= frame:
            for k in range(4):
                u[i, ORDER + k] = c.queue[i, m, CMD_ORDER + k]
            m += 1
        if m > 0:
            changed = CH_ORDER
            for r in range(n - m):
                for k in range(N_CMD):
                    c.queue[i, r, k] = c.queue[i, r + m, k]
            c.count[i] = n - m
        if c.count[i] > 0:
            due = min(due, int(c.queue[i, 0, CMD_DUE]))
    c.due[0] = due
    return changed


@inline_kernel
def next_delivery(c) -> int:
    """The first frame at which a command in flight is due (NEVER if none; a dead unit's, not yet
    dropped, count too: deliver_commands drops them then)."""
    return c.due[0]
