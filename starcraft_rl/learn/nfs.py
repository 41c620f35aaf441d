"""Neural-fitted Sarsa (Sec. III-E, Algorithm 1).

    for k in 0..N-1:
        P = {(s_l, a_l) -> r_l + gamma Q_k(s_{l+1}, a_{l+1}) : l in D}
        Q_{k+1} = MLP-training(P)

D is the transition set of the last ``nfs_window`` games (by default the ``nfs_every`` = 50 games
since the last fit, Sec. IV-A). The paper does not say how MLP-training is done; ours: every pass
first builds all targets with the network as it is (Q_k fixed for the pass), then runs
``nfs_epochs`` epochs of per-sample SGD at the learning rate of Table I over D in a shuffled
order (a random stream derived from the run seed and the fit's index). The networks are not
re-initialised between fits (as in NFQ, Riedmiller 2005).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from starcraft_rl.learn.qnet import outputs_together, sgd_step
from starcraft_rl.learn.sarsa import next_state_pre, target_of
from starcraft_rl.learn.transitions import T_NET, T_NNZ, T_START
from starcraft_rl.sim.rng import randint


@njit(cache=True)
def nfs_fit(w1, b1, w2, b2, T, R, P_idx, P_val, n: int, gamma: float, lr: float, passes: int, epochs: int, rng, pre, h) -> float:
    """Algorithm 1 over transitions 0..n-1; returns the mean squared error of the last epoch."""
    targets = np.zeros(n)
    order = np.arange(n)
    hdim = pre.shape[0]
    pre4 = np.zeros((4, hdim), pre.dtype)
    h4 = np.zeros((4, hdim), h.dtype)
    nets = np.zeros(4, dtype=np.int64)
    rows = np.zeros(4, dtype=np.int64)
    q4 = np.zeros(4)
    mse = 0.0
    for _ in range(passes):
        # the targets, four next states' Q side by side (qnet.outputs_together: the same sums as
        # sarsa_target's, one by one)
        k = 0
        while k < n:
            c = 0
            while k < n and c < 4:
                net = next_state_pre(w1, b1, T, P_idx, P_val, k, pre4[c])
                if net < 0:
                    targets[k] = target_of(R, k, gamma, net, 0.0)  # terminal: r_k
                else:
                    rows[c] = k
                    nets[c] = net
                    c += 1
                k += 1
            outputs_together(w2, b2, nets, pre4, h4, c, q4)
            for r in range(c):
                targets[rows[r]] = target_of(R, rows[r], gamma, nets[r], q4[r])
        for _ in range(epochs):
            for k in range(n - 1, 0, -1):  # Fisher-Yates shuffle
                s = randint(rng, k + 1)
                order[k], order[s] = order[s], order[k]
            se = 0.0
            for o in range(n):
                k = order[o]
                q = sgd_step(w1, b1, w2, b2, T[k, T_NET], P_idx, P_val, T[k, T_START], T[k, T_NNZ], targets[k], lr, pre, h)
                se += (q - targets[k]) ** 2
            mse = se / max(n, 1)
    return mse
