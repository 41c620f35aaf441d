"""Counter-based random streams: every draw in a game comes from a stream derived from
(run seed, game index, stream id), never from global state, so a game's outcome is the same
whether it is played alone or among a thousand, in one process or in several.

The generator is splitmix64 (Steele, Lea, Flood 2014): a 64-bit state advanced by a constant and
mixed; small, fast in numba, and good enough for game dice.
"""

from __future__ import annotations

import numpy as np

from starcraft_rl.sim.jit import inline_kernel, kernel

GOLDEN = np.uint64(0x9E3779B97F4A7C15)
MIX1 = np.uint64(0xBF58476D1CE4E5B9)
MIX2 = np.uint64(0x94D049BB133111EB)

# Stream ids: one independent stream per purpose within a game.
SIM_STREAM = 0  # the engine's dice (cooldown jitter, start jitter)
BLUE_STREAM = 1  # blue's controller (a script's dice, or the learner's exploration)
RED_STREAM = 2  # red's controller


@inline_kernel
def _mix(z):
    z = (z ^ (z >> np.uint64(30))) * MIX1
    z = (z ^ (z >> np.uint64(27))) * MIX2
    return z ^ (z >> np.uint64(31))


@kernel
def seed_stream(state, seed: int, game: int, stream: int) -> None:
    """Set ``state`` (uint64[1]) to the start of stream ``stream`` of game ``game`` of run ``seed``."""
    z = _mix(np.uint64(seed) + GOLDEN)
    z = _mix(z ^ (np.uint64(game) * GOLDEN + np.uint64(1)))
    z = _mix(z ^ (np.uint64(stream) * MIX1 + np.uint64(7)))
    state[0] = z


@inline_kernel
def next_u64(state):
    z = state[0] + GOLDEN
    state[0] = z
    return _mix(z)


@inline_kernel
def uniform(state) -> float:
    """A float in [0, 1)."""
    return float(next_u64(state) >> np.uint64(11)) * (1.0 / 9007199254740992.0)


@inline_kernel
def randint(state, n: int) -> int:
    """An int in [0, n)."""
    return int(next_u64(state) % np.uint64(n))


def new_state(seed: int, game: int, stream: int) -> np.ndarray:
    """A fresh stream state from Python."""
    s = np.zeros(1, dtype=np.uint64)
    seed_stream(s, seed, game, stream)
    return s
