"""Boltzmann exploration (eq. 4) and its cooling schedule (Sec. IV-A)."""

from __future__ import annotations

import math

import numpy as np

from starcraft_rl.sim.jit import kernel
from starcraft_rl.sim.rng import uniform

POLICY_BOLTZMANN = 0
POLICY_GREEDY = 1
POLICY_UNIFORM = 2
POLICY_EVADE = 3  # always candidate 0, evade (controller.score_candidates): the calibration's ``evader`` (agent/evader.py)


def temperature(game: int, start: float, decay: float, every: int) -> float:
    """tau for game ``game`` (0-based): start * decay ** (games played // every). Derived from the
    game index, so a resumed run needs no schedule state."""
    return start * decay ** (game // every)


@kernel
def boltzmann_probabilities(q, n: int, tau: float, out) -> None:
    """P(a) = exp(Q(a)/tau) / sum_b exp(Q(b)/tau) over q[:n] (eq. 4), computed stably."""
    m = q[0]
    for k in range(1, n):
        m = max(m, q[k])
    s = 0.0
    for k in range(n):
        out[k] = math.exp((q[k] - m) / tau)
        s += out[k]
    for k in range(n):
        out[k] /= s


@kernel
def choose(q, n: int, tau: float, policy: int, rng, probs) -> int:
    """Pick one of n candidates: Boltzmann (eq. 4), greedy (first maximum), uniform, or always the
    first (POLICY_EVADE; no dice)."""
    if policy == POLICY_EVADE:
        return 0
    if policy == POLICY_GREEDY:
        best = 0
        for k in range(1, n):
            if q[k] > q[best]:
                best = k
        return best
    r = uniform(rng)
    if policy == POLICY_UNIFORM:
        return min(int(r * n), n - 1)
    boltzmann_probabilities(q, n, tau, probs)
    acc = 0.0
    for k in range(n):
        acc += probs[k]
        if r < acc:
            return k
    return n - 1


def boltzmann(q: np.ndarray, tau: float) -> np.ndarray:
    """eq. 4 from Python."""
    out = np.zeros(len(q))
    boltzmann_probabilities(np.asarray(q, dtype=np.float64), len(q), tau, out)
    return out
