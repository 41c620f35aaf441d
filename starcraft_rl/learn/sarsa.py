"""Online Sarsa (Sec. III-A, eq. 3) with the two shared networks.

    Q(s_t, a_t) <- Q(s_t, a_t) + alpha [r_t + gamma Q(s_{t+1}, a_{t+1}) - Q(s_t, a_t)]

With a network, the bracket scales one gradient step of rate alpha. The networks are updated
after each game round from that game's transitions, in the order the decisions were taken
(Sec. III: "after the final state of the game is reached ... the Q-functions are updated").
Q(s_{t+1}, a_{t+1}) is evaluated with the current weights at update time; a terminal
transition's target is its reward alone.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from starcraft_rl.learn.qnet import hidden_pre, output_from_pre, outputs_together, step_after_forward
from starcraft_rl.learn.transitions import T_NET, T_NEXT, T_NNZ, T_START
from starcraft_rl.sim.jit import inline_kernel, kernel


@inline_kernel
def next_state_pre(w1, b1, T, P_idx, P_val, k: int, pre) -> int:
    """The network of transition k's next decision (s_{t+1}, a_{t+1}), its hidden pre-activation
    written to ``pre``; -1, and nothing written, if k is terminal."""
    nxt = T[k, T_NEXT]
    if nxt == 0:
        return -1
    m = k + nxt
    hidden_pre(w1, b1, T[m, T_NET], P_idx, P_val, T[m, T_START], T[m, T_NNZ], pre)
    return T[m, T_NET]


@inline_kernel
def target_of(R, k: int, gamma: float, next_net: int, next_q: float) -> float:
    """Eq. 3's target of transition k: r_k + gamma Q(s_{t+1}, a_{t+1}), or r_k alone if it is
    terminal (``next_net`` -1, as next_state_pre returns)."""
    return R[k] if next_net < 0 else R[k] + gamma * next_q


@kernel
def sarsa_target(w1, b1, w2, b2, T, R, P_idx, P_val, k: int, gamma: float, pre, h) -> float:
    """r_k + gamma Q(s', a') for transition k (r_k alone if terminal), one forward pass: the
    definition the learners' side-by-side passes are held to (tests/test_learn.py)."""
    net = next_state_pre(w1, b1, T, P_idx, P_val, k, pre)
    q = output_from_pre(w2, b2, net, pre, h) if net >= 0 else 0.0
    return target_of(R, k, gamma, net, q)


@njit(cache=True)
def sarsa_update(w1, b1, w2, b2, T, R, P_idx, P_val, first: int, last: int, gamma: float, lr: float, pre, h) -> float:
    """Apply eq. 3 to transitions first..last-1 in order; returns the mean squared TD error.

    Per transition, as sarsa_target then sgd_step: the target's Q and the step's forward pass use
    the same weights, so their two forward passes run side by side (qnet.outputs_together), each
    the same sums as alone; then the step. ``pre``/``h`` give the networks' precision."""
    hdim = pre.shape[0]
    pre2 = np.zeros((2, hdim), pre.dtype)
    h2 = np.zeros((2, hdim), h.dtype)
    nets = np.zeros(2, dtype=np.int64)
    qs = np.zeros(2)
    se = 0.0
    for k in range(first, last):
        nets[0] = T[k, T_NET]
        hidden_pre(w1, b1, nets[0], P_idx, P_val, T[k, T_START], T[k, T_NNZ], pre2[0])
        nxt = next_state_pre(w1, b1, T, P_idx, P_val, k, pre2[1])
        nets[1] = max(nxt, 0)  # (not read when k is terminal: one output then)
        outputs_together(w2, b2, nets, pre2, h2, 2 if nxt >= 0 else 1, qs)
        target = target_of(R, k, gamma, nxt, qs[1])
        q = qs[0]
        step_after_forward(w1, b1, w2, b2, nets[0], P_idx, P_val, T[k, T_START], T[k, T_NNZ], target, lr, q,
                           pre2[0], h2[0])
        se += (q - target) ** 2
    return se / max(last - first, 1)
