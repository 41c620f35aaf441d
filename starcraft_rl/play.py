"""The compiled loop that plays one game with the learning agent as blue: sim + agent + networks.

Per frame: (1) every living blue unit whose action has finished decides (the rule in phase one,
the networks in phase two), (2) red's script gives orders, (3) the simulator ticks, (4) each
blue unit's short-term memory reward takes the frame's events, (5) units that died close their
transition, (6) at the game's end every unit's last transition gets the win or loss reward.
Decisions in phase two are recorded as transitions (learn/transitions.py) for the learners.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from starcraft_rl.agent.actions import (
    ACT_RULE,
    action_finished,
    enemy_near,
    rule_target,
    start_action,
)
from starcraft_rl.agent.params import AP_DEAD_MEAN, AP_INPUT_SIZE, AP_LOSS, AP_SCALE, AP_WIN
from starcraft_rl.agent.reward import dead_unit_reward, frame_reward, stmr_step
from starcraft_rl.agent.sensing import candidate_features, sense_shared
from starcraft_rl.learn.exploration import choose
from starcraft_rl.learn.qnet import ATTACK_NET, EVADE_NET, hidden_pre, output_from_pre
from starcraft_rl.learn.transitions import T_GAME, T_NET, T_NEXT, T_NNZ, T_START, reserve
from starcraft_rl.learn.vector import accumulate_rows, nonzeros
from starcraft_rl.sim.battle import (
    ALIVE,
    BLUE,
    DIED,
    N_EVENTS,
    N_FIELDS,
    R_OUTCOME,
    RED,
)
from starcraft_rl.sim.geometry import update_geometry
from starcraft_rl.sim.jit import kernel
from starcraft_rl.sim.game import game_result
from starcraft_rl.sim.rng import BLUE_STREAM, RED_STREAM, SIM_STREAM, seed_stream
from starcraft_rl.sim.rules import clear_events, count_alive, tick
from starcraft_rl.sim.scenarios import reset_battle
from starcraft_rl.sim.scripts import MEM_FIELDS, attack, run_script

# per-unit agent state columns (int64 matrix A) and float state (F)
A_ACT, A_TARGET, A_START, A_OPEN, A_PEND, A_LAST, A_PREV_TARGET = range(7)
N_A = 7
F_STMR = 0
N_F = 1


@kernel
def _close(R, k: int, reward: float, scale: float) -> None:
    R[k] = reward * scale


@kernel
def score_candidates(u, i: int, table, ap, n_b: int, diag: float, prev_target: int, w1, b1, w2, b2,
                     x, nz_idx, nz_val, q, cand, h0, pre, hb, cidx, cval, order_buf, dist_buf):
    """Q of every candidate of blue unit i: q[0] evade (cand[0] = -1), q[k] attack cand[k].

    Senses the candidate-independent input once (its non-zeros go to nz_idx/nz_val), runs the evade
    network on it, and the attack network's hidden layer once; each enemy then adds only its few
    candidate entries. Returns (number of candidates, number of shared non-zeros).
    """
    n = u.shape[0]
    sense_shared(u, i, table, ap, n_b, n - n_b, x, order_buf, dist_buf)
    nnz = nonzeros(x, nz_idx, nz_val)
    hidden_pre(w1, b1, EVADE_NET, nz_idx, nz_val, 0, nnz, pre)
    q[0] = output_from_pre(w2, b2, EVADE_NET, pre, hb)
    cand[0] = -1
    hidden_pre(w1, b1, ATTACK_NET, nz_idx, nz_val, 0, nnz, h0)
    nc = 1
    for j in range(n_b, n):
        if u[j, ALIVE] == 0.0:
            continue
        m = candidate_features(u, i, j, prev_target, table, ap, n_b, diag, cidx, cval)
        accumulate_rows(pre, h0, w1, ATTACK_NET, cidx, cval, 0, m)
        q[nc] = output_from_pre(w2, b2, ATTACK_NET, pre, hb)
        cand[nc] = j
        nc += 1
    return nc, nnz


@njit(cache=True)
def play_agent_game(seed: int, game: int, sc, table, ap, opp_script: int, policy: int, tau: float, learn: bool,
                    w1, b1, w2, b2, T, R, P_idx, P_val, cnt, time_limit: int, result, record):
    """Play game ``game`` of run ``seed``; write its result row (battle.R_*) to ``result``.

    If ``learn``, phase-two decisions are appended to the transition store (T, R, P_idx, P_val,
    cnt), which may be reallocated: the (possibly new) arrays are returned. ``record`` (frames x
    units x fields, or an empty array) receives the battle matrix of every frame for replays.
    Returns (T, R, P_idx, P_val, decisions, blue_reward).
    """
    n_b, n_r = int(sc[0]), int(sc[1])
    n = n_b + n_r
    width, height = sc[2], sc[3]
    diag = math.sqrt(width * width + height * height)
    u = np.zeros((n, N_FIELDS))
    ev = np.zeros((n, N_EVENTS))
    reach = np.zeros((n, n))
    dist = np.zeros((n, n))
    mem_r = np.zeros((n, MEM_FIELDS))
    mem_r[:, 0] = -1.0
    rng = np.zeros(1, dtype=np.uint64)
    rng_b = np.zeros(1, dtype=np.uint64)
    rng_r = np.zeros(1, dtype=np.uint64)
    seed_stream(rng, seed, game, SIM_STREAM)
    seed_stream(rng_b, seed, game, BLUE_STREAM)
    seed_stream(rng_r, seed, game, RED_STREAM)
    reset_battle(u, sc, table, rng)
    update_geometry(u, table, reach, dist)
    clear_events(ev)

    d_in = int(ap[AP_INPUT_SIZE])
    hdim = w1.shape[2]
    x = np.zeros(d_in)
    nz_idx = np.zeros(d_in, dtype=np.int64)
    nz_val = np.zeros(d_in)
    q = np.zeros(n + 1)
    probs = np.zeros(n + 1)
    cand = np.zeros(n + 1, dtype=np.int64)
    h0 = np.zeros(hdim, w1.dtype)  # the networks' precision (algo.precision)
    pre = np.zeros(hdim, w1.dtype)
    hb = np.zeros(hdim, w1.dtype)
    cidx = np.zeros(8, dtype=np.int64)
    cval = np.zeros(8)
    order_buf = np.zeros(n, dtype=np.int64)
    dist_buf = np.zeros(n)
    A = np.full((n_b, N_A), -1, dtype=np.int64)
    A[:, A_START] = 0
    F = np.zeros((n_b, N_F))
    open_mask = np.zeros(n_b, dtype=np.bool_)
    alive_mask = np.zeros(n_b, dtype=np.bool_)
    scale = ap[AP_SCALE]
    decisions = 0
    blue_reward = 0.0
    frame = 0
    while True:
        # (1) blue decisions
        for i in range(n_b):
            if u[i, ALIVE] == 0.0:
                continue
            act = A[i, A_ACT]
            if not action_finished(u, ev, i, act, A[i, A_TARGET], A[i, A_START], frame, ap):
                continue
            if A[i, A_OPEN] >= 0:  # the action just finished: its reward is complete
                _close(R, A[i, A_OPEN], F[i, F_STMR], scale)
                blue_reward += F[i, F_STMR] * scale
                A[i, A_PEND] = A[i, A_OPEN]
                A[i, A_OPEN] = -1
            if not enemy_near(u, i, dist, ap):
                j = rule_target(u, i, dist)
                if j >= 0:
                    attack(u, i, j)
                A[i, A_ACT] = ACT_RULE
                continue
            # phase two: evaluate evade and every living enemy with the networks
            nc, nnz = score_candidates(u, i, table, ap, n_b, diag, A[i, A_PREV_TARGET], w1, b1, w2, b2,
                                       x, nz_idx, nz_val, q, cand, h0, pre, hb, cidx, cval, order_buf, dist_buf)
            k = choose(q, nc, tau, policy, rng_b, probs)
            j = cand[k]
            decisions += 1
            if learn:
                m = 0
                if j >= 0:
                    m = candidate_features(u, i, j, A[i, A_PREV_TARGET], table, ap, n_b, diag, cidx, cval)
                T, R, P_idx, P_val = reserve(T, R, P_idx, P_val, cnt, 1, nnz + m)
                t = cnt[0]
                p0 = cnt[1]
                for e in range(nnz):
                    P_idx[p0 + e] = nz_idx[e]
                    P_val[p0 + e] = nz_val[e]
                for e in range(m):
                    P_idx[p0 + nnz + e] = cidx[e]
                    P_val[p0 + nnz + e] = cval[e]
                T[t, T_NET] = ATTACK_NET if j >= 0 else EVADE_NET
                T[t, T_START] = p0
                T[t, T_NNZ] = nnz + m
                T[t, T_NEXT] = 0
                T[t, T_GAME] = game
                R[t] = 0.0
                cnt[0] = t + 1
                cnt[1] = p0 + nnz + m
                if A[i, A_PEND] >= 0:
                    T[A[i, A_PEND], T_NEXT] = t - A[i, A_PEND]
                A[i, A_PEND] = -1
                A[i, A_OPEN] = t
                A[i, A_LAST] = t
            F[i, F_STMR] = 0.0
            A[i, A_START] = frame
            A[i, A_ACT] = start_action(u, i, j, table, ap, width, height)
            A[i, A_TARGET] = j
            if j >= 0:
                A[i, A_PREV_TARGET] = j
        # (2) the opponent
        run_script(opp_script, u, ev, RED, table, reach, dist, mem_r, rng_r, frame)
        # (3) the simulator
        tick(u, ev, table, reach, dist, width, height, rng)
        if record.shape[0] > frame:
            record[frame, :, :] = u
        frame += 1
        # (4) short-term memory reward of the actions under way
        for i in range(n_b):
            if A[i, A_OPEN] >= 0:
                F[i, F_STMR] = stmr_step(F[i, F_STMR], frame_reward(ev, i, ap), ap)
        # (5) units that died this frame: terminal transition, the living allies' mean reward
        for i in range(n_b):
            if ev[i, DIED] == 0.0:
                continue
            if A[i, A_OPEN] >= 0:
                for a in range(n_b):
                    open_mask[a] = A[a, A_OPEN] >= 0
                    alive_mask[a] = u[a, ALIVE] == 1.0
                r = dead_unit_reward(F[:, F_STMR], open_mask, alive_mask, i, ap[AP_DEAD_MEAN] > 0.5)
                _close(R, A[i, A_OPEN], r, scale)
                blue_reward += r * scale
                A[i, A_OPEN] = -1
            A[i, A_PEND] = -1
        # (6) the end
        nb = count_alive(u, BLUE)
        nr = count_alive(u, RED)
        timeout = frame >= time_limit
        if nb == 0 or nr == 0 or timeout:
            game_result(u, frame, timeout and nb > 0 and nr > 0, result)
            won = result[R_OUTCOME] > 0.5
            for i in range(n_b):
                if A[i, A_OPEN] >= 0:
                    _close(R, A[i, A_OPEN], F[i, F_STMR], scale)
                    blue_reward += F[i, F_STMR] * scale
                    A[i, A_OPEN] = -1
                if learn and A[i, A_LAST] >= 0:
                    bonus = (ap[AP_WIN] if won else ap[AP_LOSS]) * scale
                    R[A[i, A_LAST]] += bonus
                    blue_reward += bonus
            break
    return T, R, P_idx, P_val, decisions, blue_reward
