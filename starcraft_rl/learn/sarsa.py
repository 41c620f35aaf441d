"""Online Sarsa (Sec. III-A, eq. 3) with the two shared networks.

    Q(s_t, a_t) <- Q(s_t, a_t) + alpha [r_t + gamma Q(s_{t+1}, a_{t+1}) - Q(s_t, a_t)]

With a network, the bracket scales one gradient step of rate alpha. The networks are updated
after each game round from that game's transitions, in the order the decisions were taken
(Sec. III: "after the final state of the game is reached ... the Q-functions are updated").
Q(s_{t+1}, a_{t+1}) is evaluated with the current weights at update time; a terminal
transition's target is its reward alone.
"""

from __future__ import annotations

from starcraft_rl.learn.qnet import q_value, sgd_step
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


@kernel
def sarsa_update(w1, b1, w2, b2, T, R, P_idx, P_val, first: int, last: int, gamma: float, lr: float, pre, h) -> float:
    """Apply eq. 3 to transitions first..last-1 in order; returns the mean squared TD error."""
    se = 0.0
    for k in range(first, last):
        target = sarsa_target(w1, b1, w2, b2, T, R, P_idx, P_val, k, gamma, pre, h)
        q = sgd_step(w1, b1, w2, b2, T[k, T_NET], P_idx, P_val, T[k, T_START], T[k, T_NNZ], target, lr, pre, h)
        se += (q - target) ** 2
    return se / max(last - first, 1)
