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

from starcraft_rl.learn.qnet import hidden_pre, outputs_together, q_value, step_after_forward
from starcraft_rl.learn.transitions import T_NET, T_NEXT, T_NNZ, T_START
from starcraft_rl.sim.jit import kernel


@kernel
def sarsa_target(w1, b1, w2, b2, T, R, P_idx, P_val, k: int, gamma: float, pre, h) -> float:
    """r_k + gamma Q(s', a') for transition k (r_k alone if terminal)."""
    nxt = T[k, T_NEXT]
    if nxt == 0:
        return R[k]
    m = k + nxt
    return R[k] + gamma * q_value(w1, b1, w2, b2, T[m, T_NET], P_idx, P_val, T[m, T_START], T[m, T_NNZ], pre, h)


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
        nxt = T[k, T_NEXT]
        n = 1
        if nxt != 0:
            m = k + nxt
            nets[1] = T[m, T_NET]
            hidden_pre(w1, b1, nets[1], P_idx, P_val, T[m, T_START], T[m, T_NNZ], pre2[1])
            n = 2
        outputs_together(w2, b2, nets, pre2, h2, n, qs)
        target = R[k] if nxt == 0 else R[k] + gamma * qs[1]
        q = qs[0]
        step_after_forward(w1, b1, w2, b2, nets[0], P_idx, P_val, T[k, T_START], T[k, T_NNZ], target, lr, q,
                           pre2[0], h2[0])
        se += (q - target) ** 2
    return se / max(last - first, 1)
