"""The environments' observations: every candidate's input vector and the action mask, compiled.
(The frames between observations are played by agent/controller.py.)"""

from __future__ import annotations

from numba import njit

from starcraft_rl.agent.sensing import candidate_features, sense_shared
from starcraft_rl.sim.battle import ALIVE
from starcraft_rl.sim.scenarios import SC_N_BLUE, SC_N_RED


@njit(cache=True)
def observe(u, table, ap, sc, diag: float, prev_target, which, obs, mask, s) -> None:
    """Write the observation and action mask of every blue unit i with which[i].

    obs (n_blue, 1 + max_units, input_size) float32 (or 1 + n_red rows: no row past them is written)
    and mask (n_blue, 1 + max_units) int8 must be zero on entry. Row 0 is the evade input (sense_shared: the attack-only entries zero); row 1 + k
    is the input for attacking enemy k (row n_blue + k): the shared part plus candidate_features
    (``prev_target``: each unit's last attack target). Rows of dead or absent enemies stay zero and
    masked. A dead unit's last observation has its evade row only, and a mask that allows evade
    only. ``s`` is the controller's Scratch.
    """
    n_b, n_r = int(sc[SC_N_BLUE]), int(sc[SC_N_RED])
    x = s.x
    d = x.shape[0]
    for i in range(n_b):
        if not which[i]:
            continue
        sense_shared(u, i, table, ap, n_b, n_r, x, s.order_buf, s.dist_buf)
        for e in range(d):
            obs[i, 0, e] = x[e]
        mask[i, 0] = 1
        if u[i, ALIVE] == 0.0:
            continue
        for k in range(n_r):
            j = n_b + k
            if u[j, ALIVE] == 0.0:
                continue
            for e in range(d):
                obs[i, 1 + k, e] = x[e]
            m = candidate_features(u, i, j, prev_target[i], table, ap, n_b, diag, s.cidx, s.cval)
            for e in range(m):
                obs[i, 1 + k, s.cidx[e]] += s.cval[e]
            mask[i, 1 + k] = 1
