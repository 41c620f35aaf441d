"""The compiled pieces of the environments: start the agents' actions, play frames until a decision
is due, and write the observations. The frame order is play.py's: opponent -> tick -> short-term
memory reward -> dead units -> end of game -> which actions have finished.
"""

from __future__ import annotations

from numba import njit

from starcraft_rl.agent.actions import (
    ACT_NONE,
    ACT_RULE,
    action_finished,
    enemy_near,
    rule_target,
    start_action,
)
from starcraft_rl.agent.params import AP_DEAD_MEAN, AP_SCALE
from starcraft_rl.agent.reward import dead_unit_reward, frame_reward, stmr_step
from starcraft_rl.agent.sensing import candidate_features, sense_shared
from starcraft_rl.sim.battle import ALIVE, BLUE, DIED, RED
from starcraft_rl.sim.game import game_result
from starcraft_rl.sim.rules import count_alive, tick
from starcraft_rl.sim.scripts import attack, run_script

# per-unit agent state, int64 matrix (n_blue, N_A)
A_ACT = 0  # ACT_* of actions.py
A_TARGET = 1  # unit row of the attack target; -1 none
A_START = 2  # frame the action started
A_PREV_TARGET = 3  # the agent's last attack target (input "same target as before"); -1 none
A_OPEN = 4  # 1 while an action the agent chose is under way and its reward is still running
A_READY = 5  # 1 when the agent must choose its next action in this step
N_A = 6

# why advance() stopped
DECISION = 0  # an agent's action has finished (action-completion steps)
INTERVAL = 1  # decision_interval frames have been played
GAME_OVER = 2


@njit(cache=True)
def reset_agents(A, stmr) -> None:
    for i in range(A.shape[0]):
        A[i, A_ACT] = ACT_NONE
        A[i, A_TARGET] = -1
        A[i, A_START] = 0
        A[i, A_PREV_TARGET] = -1
        A[i, A_OPEN] = 0
        A[i, A_READY] = 0
        stmr[i] = 0.0


@njit(cache=True)
def issue_actions(u, table, ap, sc, A, stmr, actions, frame: int) -> None:
    """Start action ``actions[i]`` for every unit i with actions[i] >= 0: 0 evade, 1 + k attack enemy k
    (row n_blue + k). The caller has checked them against the mask. An evading unit that is
    surrounded or cornered holds still instead (actions.evade_point)."""
    n_b = int(sc[0])
    for i in range(n_b):
        a = actions[i]
        if a < 0:
            continue
        stmr[i] = 0.0
        A[i, A_START] = frame
        A[i, A_OPEN] = 1
        A[i, A_READY] = 0
        j = n_b + a - 1 if a > 0 else -1
        A[i, A_ACT] = start_action(u, i, j, table, ap, sc[2], sc[3])
        A[i, A_TARGET] = j
        if j >= 0:
            A[i, A_PREV_TARGET] = j


@njit(cache=True, inline="always")
def _close(A, stmr, reward, i: int, scale: float) -> None:
    """The action of unit i is over: its short-term memory reward is paid."""
    if A[i, A_OPEN] == 1:
        reward[i] += stmr[i] * scale
        A[i, A_OPEN] = 0


@njit(cache=True, inline="always")
def _phase_one(u, i: int, dist, ap, rule: bool) -> bool:
    """Unit i is in phase one (no enemy near, Sec. II-B3) and the simple rule gives its order."""
    if rule and not enemy_near(u, i, dist, ap):
        j = rule_target(u, i, dist)
        if j >= 0:
            attack(u, i, j)
        return True
    return False


@njit(cache=True, inline="always")
def _rule_or_decide(u, i: int, dist, ap, rule: bool, A) -> bool:
    """Unit i starts its next action: the rule's (phase one) or one it must decide. Returns
    whether it must decide."""
    if _phase_one(u, i, dist, ap, rule):
        A[i, A_ACT] = ACT_RULE
        return False
    A[i, A_ACT] = ACT_NONE
    A[i, A_READY] = 1
    return True


@njit(cache=True)
def settle(u, ev, dist, sc, ap, A, frame: int, rule: bool) -> bool:
    """At a game's start: the rule takes the units in phase one, the others must decide.
    Returns whether any unit must decide."""
    any_ready = False
    for i in range(int(sc[0])):
        if u[i, ALIVE] == 0.0:
            continue
        if _rule_or_decide(u, i, dist, ap, rule, A):
            any_ready = True
    return any_ready


@njit(cache=True)
def advance(u, ev, table, reach, dist, sc, ap, opp_script: int, mem_r, rng, rng_r, A, stmr, reward,
            open_mask, alive_mask, frame: int, time_limit: int, interval: int, rule: bool, result):
    """Play frames from ``frame`` until a decision is due or the game ends; returns (frame, why).

    interval 0 (action-completion steps, Sec. III-C): stop after the first frame at which a living
    unit's action has finished (or its rule phase has ended). interval > 0: stop after ``interval``
    frames; every living unit's action is then over and all but those in phase one decide.
    ``reward`` (n_blue) receives each unit's rewards as they are paid, times reward_scale: an action's
    STMR when it finishes, the dead-unit reward at death (Sec. III-D2). ``result`` receives the game's
    result row on GAME_OVER. open_mask/alive_mask are scratch (n_blue bools).
    """
    n_b = int(sc[0])
    scale = ap[AP_SCALE]
    played = 0
    while True:
        run_script(opp_script, u, ev, RED, table, reach, dist, mem_r, rng_r, frame)
        tick(u, ev, table, reach, dist, sc[2], sc[3], rng)
        frame += 1
        played += 1
        # eq. 5 per frame, summed with the short-term memory decay
        for i in range(n_b):
            if A[i, A_OPEN] == 1:
                stmr[i] = stmr_step(stmr[i], frame_reward(ev, i, ap), ap)
        # units that died this frame: the mean of the living allies' running rewards
        for i in range(n_b):
            if ev[i, DIED] == 0.0:
                continue
            if A[i, A_OPEN] == 1:
                for a in range(n_b):
                    open_mask[a] = A[a, A_OPEN] == 1
                    alive_mask[a] = u[a, ALIVE] == 1.0
                reward[i] += dead_unit_reward(stmr, open_mask, alive_mask, i, ap[AP_DEAD_MEAN] > 0.5) * scale
                A[i, A_OPEN] = 0
            A[i, A_READY] = 0
        nb = count_alive(u, BLUE)
        nr = count_alive(u, RED)
        timeout = frame >= time_limit
        if nb == 0 or nr == 0 or timeout:
            game_result(u, frame, timeout and nb > 0 and nr > 0, result)
            for i in range(n_b):
                _close(A, stmr, reward, i, scale)
                A[i, A_READY] = 0
            return frame, GAME_OVER
        if interval > 0:
            # fixed steps: units in phase one follow the rule every frame, as in play.py
            for i in range(n_b):
                if u[i, ALIVE] == 1.0 and A[i, A_ACT] == ACT_RULE:
                    _phase_one(u, i, dist, ap, rule)
            if played < interval:
                continue
            for i in range(n_b):
                if u[i, ALIVE] == 0.0:
                    continue
                _close(A, stmr, reward, i, scale)
                if _phase_one(u, i, dist, ap, rule):
                    A[i, A_ACT] = ACT_RULE
                else:
                    A[i, A_READY] = 1
            return frame, INTERVAL
        any_ready = False
        for i in range(n_b):
            if u[i, ALIVE] == 0.0:
                continue
            if not action_finished(u, ev, i, A[i, A_ACT], A[i, A_TARGET], A[i, A_START], frame, ap):
                continue
            _close(A, stmr, reward, i, scale)
            if _rule_or_decide(u, i, dist, ap, rule, A):
                any_ready = True
        if any_ready:
            return frame, DECISION


@njit(cache=True)
def observe(u, table, ap, sc, diag: float, A, which, obs, mask, x, order_buf, dist_buf, cidx, cval) -> None:
    """Write the observation and action mask of every blue unit i with which[i].

    obs (n_blue, 1 + max_units, input_size) float32 and mask (n_blue, 1 + max_units) int8 must be
    zero on entry. Row 0 is the evade input (sense_shared: the attack-only entries zero); row 1 + k
    is the input for attacking enemy k (row n_blue + k): the shared part plus candidate_features.
    Rows of dead or absent enemies stay zero and masked. A dead unit's last observation has its
    evade row only, and a mask that allows evade only.
    """
    n_b, n_r = int(sc[0]), int(sc[1])
    d = x.shape[0]
    for i in range(n_b):
        if not which[i]:
            continue
        sense_shared(u, i, table, ap, n_b, n_r, x, order_buf, dist_buf)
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
            m = candidate_features(u, i, j, A[i, A_PREV_TARGET], table, ap, n_b, diag, cidx, cval)
            for e in range(m):
                obs[i, 1 + k, cidx[e]] += cval[e]
            mask[i, 1 + k] = 1
