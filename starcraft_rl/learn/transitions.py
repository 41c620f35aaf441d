"""The transition store shared by both learners: (s, a, r, s', a') with sparse inputs.

A transition k is row k of ``T`` (int64, columns below) and ``R[k]`` (its reward); its input is
``P_idx/P_val[T[k, T_START] : T[k, T_START] + T[k, T_NNZ]]`` (sparse: the vision grids are mostly
zero). Its successor (the same unit's next decision, whose input and network give Q(s', a')) is
``k + T[k, T_NEXT]``; ``T_NEXT == 0`` marks a terminal transition, which bootstraps nothing.
Successors are stored relative, so dropping whole old games keeps every link valid.
``cnt = [transitions, pool entries]`` holds the fill levels. Arrays grow by doubling (``reserve``),
so the compiled code that appends returns the store, perhaps with new arrays.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from starcraft_rl.sim.jit import kernel

T_NET = 0  # 0 attack network, 1 evade network
T_START = 1
T_NNZ = 2
T_NEXT = 3
T_GAME = 4
T_FIELDS = 5


class Store(NamedTuple):
    """The transition store as one bundle (columns and meaning above)."""

    T: np.ndarray  # int64 (capacity, T_FIELDS)
    R: np.ndarray  # float64 (capacity,) rewards
    P_idx: np.ndarray  # int64 (pool,) input indices
    P_val: np.ndarray  # float64 (pool,) input values
    cnt: np.ndarray  # int64 [transitions, pool entries]


def new_store(capacity: int = 4096, pool: int = 4096 * 256) -> Store:
    T = np.zeros((capacity, T_FIELDS), dtype=np.int64)
    R = np.zeros(capacity)
    P_idx = np.zeros(pool, dtype=np.int64)
    P_val = np.zeros(pool)
    cnt = np.zeros(2, dtype=np.int64)
    return Store(T, R, P_idx, P_val, cnt)


@njit(cache=True)
def reserve(T, R, P_idx, P_val, cnt, more_t: int, more_p: int):
    """Arrays with room for more_t more transitions and more_p more pool entries (maybe new)."""
    need_t = cnt[0] + more_t
    if need_t > T.shape[0]:
        cap = max(need_t, 2 * T.shape[0])
        T2 = np.zeros((cap, T.shape[1]), dtype=np.int64)
        T2[: cnt[0]] = T[: cnt[0]]
        R2 = np.zeros(cap)
        R2[: cnt[0]] = R[: cnt[0]]
        T, R = T2, R2
    need_p = cnt[1] + more_p
    if need_p > P_idx.shape[0]:
        cap = max(need_p, 2 * P_idx.shape[0])
        I2 = np.zeros(cap, dtype=np.int64)
        I2[: cnt[1]] = P_idx[: cnt[1]]
        V2 = np.zeros(cap)
        V2[: cnt[1]] = P_val[: cnt[1]]
        P_idx, P_val = I2, V2
    return T, R, P_idx, P_val


@kernel
def drop_games_before(T, R, P_idx, P_val, cnt, first_game: int) -> None:
    """Forget every transition of games < first_game (they come first: games are stored in order)."""
    k0 = 0
    while k0 < cnt[0] and T[k0, T_GAME] < first_game:
        k0 += 1
    if k0 == 0:
        return
    p0 = T[k0, T_START] if k0 < cnt[0] else cnt[1]
    nt = cnt[0] - k0
    npool = cnt[1] - p0
    for k in range(nt):
        for f in range(T.shape[1]):
            T[k, f] = T[k0 + k, f]
        T[k, T_START] -= p0
        R[k] = R[k0 + k]
    for p in range(npool):
        P_idx[p] = P_idx[p0 + p]
        P_val[p] = P_val[p0 + p]
    cnt[0] = nt
    cnt[1] = npool
