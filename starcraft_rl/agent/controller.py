"""The learning agent's controller: one per-unit state, one frame loop, one place per reward rule.

Training, evaluation, replays (``play_agent_game``) and the environments (envs/parallel.py) all
play the agent's games through ``advance``. A game is, frame after frame:

    (1) decisions (``decide_due``): every living blue unit whose action has finished
        (actions.action_finished) closes it, which pays its short-term memory reward, and starts
        the next: the simple rule's while no enemy is near (phase one, Sec. II-B3), otherwise one
        it must decide (phase two)
    (2) the opponent's script gives red's orders
    (3) the simulator ticks
    (4) the short-term memory reward of every action under way takes the frame's reward (eq. 5)
    (5) a unit that died closes its action with the dead-unit reward (Sec. III-D2)
    (6) if the game is over (sim.game.game_over): every action still under way is closed and the
        end-of-game reward paid by ``agent.end_reward`` (reward.end_reward_due); else (1) again

The game starts with ``decide_due`` at frame 0; ``advance`` plays (2) to (6) and (1) of the next
frame until a decision is due or the game ends. Who decides is the ``Decider``'s ``inline``:

- inline (``play_agent_game``): the networks decide inside (1), unit after unit in row order, each
  seeing the orders its allies have just given; phase-two decisions are appended to the
  transition store when learning. ``advance`` runs to the game's end.
- not inline (the environments): the units that must decide are marked ``ready`` and ``advance``
  returns DECISION; the caller starts their actions (``issue_actions``) and calls it again. The
  units of one frame then decide simultaneously, on that frame's state.
  ``interval > 0`` instead stops every ``interval`` frames, with every living unit's action over.

Every reward is paid once, here, into the unit's ``reward`` (times ``reward_scale``), the game's
``paid`` total (games.csv ``reward``) and, for a stored transition, its R.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from starcraft_rl.agent.actions import (
    ACT_NONE,
    ACT_RULE,
    action_finished,
    enemy_near,
    rule_target,
    start_action,
)
from starcraft_rl.agent.params import AgentParams
from starcraft_rl.agent.reward import dead_unit_reward, end_reward_due, frame_reward, stmr_step
from starcraft_rl.agent.sensing import candidate_features, sense_shared
from starcraft_rl.learn.exploration import choose
from starcraft_rl.learn.qnet import ATTACK_NET, EVADE_NET, Weights, hidden_pre, output_from_pre
from starcraft_rl.learn.transitions import T_GAME, T_NET, T_NEXT, T_NNZ, T_START, Store, reserve
from starcraft_rl.sim.battle import ALIVE, DIED, R_OUTCOME, RED
from starcraft_rl.sim.game import game_over, new_battle, record_frame, start_game
from starcraft_rl.sim.rules import tick
from starcraft_rl.sim.scenarios import SC_HEIGHT, SC_N_BLUE, SC_N_RED, SC_WIDTH
from starcraft_rl.sim.scripts import attack, run_script

# why advance() stopped
DECISION = 0  # a unit must decide (action-completion steps)
INTERVAL = 1  # ``interval`` frames have been played
GAME_OVER = 2

CANDIDATE_ENTRIES = 8  # room for candidate_features' (index, value) pairs (it writes at most 5)


class Setup(NamedTuple):
    """What stays fixed over a run's games."""

    sc: np.ndarray  # the scenario array (scenarios.SC_*)
    table: np.ndarray  # the unit table (units.py)
    ap: AgentParams
    opponent: int  # red's script (scripts.SCRIPTS index)
    time_limit: int  # frames
    rule: bool  # phase one: the simple rule drives units with no enemy near; False: they decide from frame 0
    diag: float  # the arena's diagonal, px (the distance input's normaliser)


class AgentState(NamedTuple):
    """The blue units' agent state, one entry per blue unit (``new_agents``; ``reset_agents``)."""

    act: np.ndarray  # int64: ACT_* of the action under way (actions.py); ACT_NONE before the first
    target: np.ndarray  # int64: enemy row of an attack under way; -1
    start: np.ndarray  # int64: frame the action started
    prev_target: np.ndarray  # int64: the last attack target it chose (input "same target as before"); -1
    open: np.ndarray  # bool: an action it decided is under way and its reward is running
    stmr: np.ndarray  # float64: that action's short-term memory reward so far
    ready: np.ndarray  # bool: must decide now (not inline: the caller decides)
    decided: np.ndarray  # bool: has decided in this game (the end-of-game reward's condition)
    row: np.ndarray  # int64: store row of the open action's transition; -1 (none, or not learning)
    pending: np.ndarray  # int64: store row of its last closed transition, whose successor is its next decision; -1
    last: np.ndarray  # int64: store row of its last transition (gets the end-of-game reward); -1
    reward: np.ndarray  # float64: rewards paid to it since the caller last cleared this
    alive: np.ndarray  # bool: scratch, the living units (dead_unit_reward)
    paid: np.ndarray  # float64[1]: every reward paid in this game
    decisions: np.ndarray  # int64[1]: phase-two decisions taken inline in this game


class Scratch(NamedTuple):
    """Buffers for scoring a decision's candidates and writing observations (``new_scratch``)."""

    x: np.ndarray  # (input_size,) the shared input
    nz_idx: np.ndarray  # (input_size,) its non-zeros
    nz_val: np.ndarray
    q: np.ndarray  # (n_units + 1,) Q of each candidate
    probs: np.ndarray  # (n_units + 1,) exploration probabilities
    cand: np.ndarray  # (n_units + 1,) candidate k's target row (-1 evade)
    h0: np.ndarray  # (hidden,) the attack network's hidden pre-activation of the shared input
    pre: np.ndarray  # (hidden,)
    hb: np.ndarray  # (hidden,)
    cidx: np.ndarray  # (CANDIDATE_ENTRIES,) a candidate's own entries
    cval: np.ndarray
    order_buf: np.ndarray  # (n_units,) sensing scratch
    dist_buf: np.ndarray


class Decider(NamedTuple):
    """Who decides, and how: the networks inside the loop (``inline``), or the caller."""

    inline: bool
    policy: int  # learn/exploration.py POLICY_*
    tau: float  # Boltzmann temperature, in the units of Q
    learn: bool  # append phase-two decisions to the transition store
    game: int  # the game index stored with each transition
    weights: Weights
    scratch: Scratch


@njit(cache=True)
def new_agents(n_blue: int) -> AgentState:
    ag = AgentState(np.zeros(n_blue, dtype=np.int64), np.zeros(n_blue, dtype=np.int64),
                    np.zeros(n_blue, dtype=np.int64), np.zeros(n_blue, dtype=np.int64),
                    np.zeros(n_blue, dtype=np.bool_), np.zeros(n_blue), np.zeros(n_blue, dtype=np.bool_),
                    np.zeros(n_blue, dtype=np.bool_), np.zeros(n_blue, dtype=np.int64),
                    np.zeros(n_blue, dtype=np.int64), np.zeros(n_blue, dtype=np.int64), np.zeros(n_blue),
                    np.zeros(n_blue, dtype=np.bool_), np.zeros(1), np.zeros(1, dtype=np.int64))
    reset_agents(ag)
    return ag


@njit(cache=True)
def reset_agents(ag) -> None:
    """The state at a game's start: no action, nothing open, nothing paid."""
    for i in range(ag.act.shape[0]):
        ag.act[i] = ACT_NONE
        ag.target[i] = -1
        ag.start[i] = 0
        ag.prev_target[i] = -1
        ag.open[i] = False
        ag.stmr[i] = 0.0
        ag.ready[i] = False
        ag.decided[i] = False
        ag.row[i] = -1
        ag.pending[i] = -1
        ag.last[i] = -1
        ag.reward[i] = 0.0
    ag.paid[0] = 0.0
    ag.decisions[0] = 0


@njit(cache=True)
def new_scratch(input_size: int, hidden: int, n_units: int) -> Scratch:
    return Scratch(np.zeros(input_size), np.zeros(input_size, dtype=np.int64), np.zeros(input_size),
                   np.zeros(n_units + 1), np.zeros(n_units + 1), np.zeros(n_units + 1, dtype=np.int64),
                   np.zeros(hidden), np.zeros(hidden), np.zeros(hidden),
                   np.zeros(CANDIDATE_ENTRIES, dtype=np.int64), np.zeros(CANDIDATE_ENTRIES),
                   np.zeros(n_units, dtype=np.int64), np.zeros(n_units))


# --- scoring a decision ---------------------------------------------------------------------------
@njit(cache=True)
def score_candidates(u, i: int, table, ap, n_b: int, diag: float, prev_target: int, w, s):
    """Q of every candidate of blue unit i: s.q[0] evade (s.cand[0] = -1), s.q[k] attack s.cand[k].

    Senses the candidate-independent input once (its non-zeros go to s.nz_idx/nz_val), runs the
    evade network on it, and the attack network's hidden layer once; each enemy then adds only its
    few candidate entries. Returns (number of candidates, number of shared non-zeros).
    """
    n = u.shape[0]
    x, nz_idx, nz_val, q, cand, h0, pre, hb, cidx, cval = (s.x, s.nz_idx, s.nz_val, s.q, s.cand, s.h0, s.pre,
                                                           s.hb, s.cidx, s.cval)
    d_in = x.shape[0]
    hdim = h0.shape[0]
    sense_shared(u, i, table, ap, n_b, n - n_b, x, s.order_buf, s.dist_buf)
    nnz = 0
    for k in range(d_in):
        if x[k] != 0.0:
            nz_idx[nnz] = k
            nz_val[nnz] = x[k]
            nnz += 1
    hidden_pre(w.w1, w.b1, EVADE_NET, nz_idx, nz_val, 0, nnz, pre)
    q[0] = output_from_pre(w.w2, w.b2, EVADE_NET, pre, hb)
    cand[0] = -1
    hidden_pre(w.w1, w.b1, ATTACK_NET, nz_idx, nz_val, 0, nnz, h0)
    nc = 1
    for j in range(n_b, n):
        if u[j, ALIVE] == 0.0:
            continue
        m = candidate_features(u, i, j, prev_target, table, ap, n_b, diag, cidx, cval)
        for c in range(hdim):
            pre[c] = h0[c]
        for e in range(m):
            for c in range(hdim):
                pre[c] += w.w1[ATTACK_NET, cidx[e], c] * cval[e]
        q[nc] = output_from_pre(w.w2, w.b2, ATTACK_NET, pre, hb)
        cand[nc] = j
        nc += 1
    return nc, nnz


# --- the frame steps --------------------------------------------------------------------------------
@njit(cache=True, inline="always")
def _pay(ag, i: int, x: float) -> None:
    ag.reward[i] += x
    ag.paid[0] += x


@njit(cache=True, inline="always")
def close_action(ag, R, i: int, scale: float) -> None:
    """Unit i's action is over: its short-term memory reward is paid (Sec. III-D)."""
    if ag.open[i]:
        x = ag.stmr[i] * scale
        _pay(ag, i, x)
        if ag.row[i] >= 0:
            R[ag.row[i]] = x
        ag.pending[i] = ag.row[i]
        ag.row[i] = -1
        ag.open[i] = False


@njit(cache=True, inline="always")
def begin_action(u, ag, i: int, j: int, frame: int, table, ap, width: float, height: float) -> None:
    """Unit i starts the action it decided: attack enemy row j (j >= 0) or evade (j < 0); an evading
    unit that is surrounded or cornered holds still instead (actions.evade_point)."""
    ag.stmr[i] = 0.0
    ag.start[i] = frame
    ag.open[i] = True
    ag.ready[i] = False
    ag.decided[i] = True
    ag.act[i] = start_action(u, i, j, table, ap, width, height)
    ag.target[i] = j
    if j >= 0:
        ag.prev_target[i] = j


@njit(cache=True, inline="always")
def _phase_one(u, i: int, dist, ap, rule: bool) -> bool:
    """Unit i is in phase one (no enemy near, Sec. II-B3) and the simple rule gives its order."""
    if rule and not enemy_near(u, i, dist, ap):
        j = rule_target(u, i, dist)
        if j >= 0:
            attack(u, i, j)
        return True
    return False


@njit(cache=True)
def _store_decision(setup, b, ag, store, dec, i: int, j: int, nnz: int):
    """Append unit i's decision (its shared input in scratch, candidate j) as a transition and link
    its previous one to it. Returns the store (its arrays may be new)."""
    s = dec.scratch
    m = 0
    if j >= 0:
        m = candidate_features(b.u, i, j, ag.prev_target[i], setup.table, setup.ap, int(setup.sc[SC_N_BLUE]),
                               setup.diag, s.cidx, s.cval)
    cnt = store.cnt
    T, R, P_idx, P_val = reserve(store.T, store.R, store.P_idx, store.P_val, cnt, 1, nnz + m)
    t = cnt[0]
    p0 = cnt[1]
    for e in range(nnz):
        P_idx[p0 + e] = s.nz_idx[e]
        P_val[p0 + e] = s.nz_val[e]
    for e in range(m):
        P_idx[p0 + nnz + e] = s.cidx[e]
        P_val[p0 + nnz + e] = s.cval[e]
    T[t, T_NET] = ATTACK_NET if j >= 0 else EVADE_NET
    T[t, T_START] = p0
    T[t, T_NNZ] = nnz + m
    T[t, T_NEXT] = 0
    T[t, T_GAME] = dec.game
    R[t] = 0.0
    cnt[0] = t + 1
    cnt[1] = p0 + nnz + m
    if ag.pending[i] >= 0:
        T[ag.pending[i], T_NEXT] = t - ag.pending[i]
    ag.pending[i] = -1
    ag.row[i] = t
    ag.last[i] = t
    return Store(T, R, P_idx, P_val, cnt)


@njit(cache=True)
def _decide(setup, b, ag, store, dec, i: int, frame: int):
    """The networks decide for unit i (evade or attack a living enemy) with the Decider's policy;
    the decision is stored if learning and the action begins. Returns the store."""
    u, sc, s = b.u, setup.sc, dec.scratch
    nc, nnz = score_candidates(u, i, setup.table, setup.ap, int(sc[SC_N_BLUE]), setup.diag, ag.prev_target[i],
                               dec.weights, s)
    k = choose(s.q, nc, dec.tau, dec.policy, b.rng_b, s.probs)
    j = s.cand[k]
    ag.decisions[0] += 1
    if dec.learn:
        store = _store_decision(setup, b, ag, store, dec, i, j, nnz)
    begin_action(u, ag, i, j, frame, setup.table, setup.ap, sc[SC_WIDTH], sc[SC_HEIGHT])
    return store


@njit(cache=True, inline="always")
def decide_due(setup, b, ag, store, dec, frame: int, everyone: bool):
    """Step (1) at ``frame``: every living blue unit whose action has finished (``everyone``: every
    living unit) closes it and starts the next, the rule's or a decided one (inline) or is marked
    ready. Returns (store, whether any unit is ready)."""
    u, ap = b.u, setup.ap
    scale = ap.reward_scale
    any_ready = False
    for i in range(int(setup.sc[SC_N_BLUE])):
        if u[i, ALIVE] == 0.0:
            continue
        if not everyone and not action_finished(u, b.ev, i, ag.act[i], ag.target[i], ag.start[i], frame, ap):
            continue
        close_action(ag, store.R, i, scale)
        if _phase_one(u, i, b.dist, ap, setup.rule):
            ag.act[i] = ACT_RULE
            continue
        if dec.inline:
            store = _decide(setup, b, ag, store, dec, i, frame)
        else:
            ag.act[i] = ACT_NONE
            ag.ready[i] = True
            any_ready = True
    return store, any_ready


@njit(cache=True, inline="always")
def stmr_frame(ev, ag, ap, n_b: int) -> None:
    """Step (4): eq. 5 of the frame just played, into every running short-term memory reward."""
    for i in range(n_b):
        if ag.open[i]:
            ag.stmr[i] = stmr_step(ag.stmr[i], frame_reward(ev, i, ap), ap)


@njit(cache=True, inline="always")
def dead_units(u, ev, ag, R, ap, n_b: int) -> None:
    """Step (5): a unit that died this frame is paid the mean running reward of its living allies'
    actions under way (Sec. III-D2; ``dead_reward=own``: its own), a terminal transition."""
    for i in range(n_b):
        if ev[i, DIED] == 0.0:
            continue
        if ag.open[i]:
            for a in range(n_b):
                ag.alive[a] = u[a, ALIVE] == 1.0
            x = dead_unit_reward(ag.stmr, ag.open, ag.alive, i, ap.dead_reward_mean) * ap.reward_scale
            _pay(ag, i, x)
            if ag.row[i] >= 0:
                R[ag.row[i]] = x
            ag.row[i] = -1
            ag.open[i] = False
        ag.pending[i] = -1
        ag.ready[i] = False


@njit(cache=True, inline="always")
def end_game(u, ev, ag, R, ap, n_b: int, won: bool) -> None:
    """Step (6) at the game's end: every action under way is closed, and the units that are due it
    (reward.end_reward_due) get win_reward if blue won, loss_reward otherwise, on their last
    transition."""
    scale = ap.reward_scale
    for i in range(n_b):
        close_action(ag, R, i, scale)
        ag.ready[i] = False
        if end_reward_due(u, ev, i, ag.decided[i], ap):
            bonus = (ap.win_reward if won else ap.loss_reward) * scale
            _pay(ag, i, bonus)
            if ag.last[i] >= 0:
                R[ag.last[i]] += bonus


@njit(cache=True)
def advance(setup, b, ag, store, dec, rec, frame: int, interval: int, result):
    """Play frames from ``frame`` until a decision is due or the game ends; returns (store, frame,
    why) with why DECISION, INTERVAL or GAME_OVER (the result row is then in ``result``).

    interval 0 (action-completion steps, Sec. III-C): stop after the first frame at which a unit
    must decide (never, inline). interval > 0: stop after ``interval`` frames; every living unit's
    action is then over and all but those in phase one must decide; in between, units in phase one
    follow the rule every frame. Every frame goes to Record ``rec`` (if it has room).
    """
    u, ev = b.u, b.ev
    sc, table, ap = setup.sc, setup.table, setup.ap
    n_b = int(sc[SC_N_BLUE])
    played = 0
    while True:
        run_script(setup.opponent, u, ev, RED, table, b.reach, b.dist, b.mem_r, b.rng_r, frame)
        tick(u, ev, table, b.reach, b.dist, sc[SC_WIDTH], sc[SC_HEIGHT], b.rng)
        frame += 1
        played += 1
        record_frame(rec, frame, b)
        stmr_frame(ev, ag, ap, n_b)
        dead_units(u, ev, ag, store.R, ap, n_b)
        if game_over(u, frame, setup.time_limit, result):
            end_game(u, ev, ag, store.R, ap, n_b, result[R_OUTCOME] > 0.5)
            return store, frame, GAME_OVER
        if interval > 0:
            for i in range(n_b):
                if u[i, ALIVE] == 1.0 and ag.act[i] == ACT_RULE:
                    _phase_one(u, i, b.dist, ap, setup.rule)
            if played < interval:
                continue
            store, _ = decide_due(setup, b, ag, store, dec, frame, True)
            return store, frame, INTERVAL
        store, any_ready = decide_due(setup, b, ag, store, dec, frame, False)
        if any_ready:
            return store, frame, DECISION


@njit(cache=True)
def start_agents(setup, b, ag, store, dec):
    """A game's frame 0, after sim.game.start_game: reset the agents and take step (1). Returns
    (store, whether any unit is ready)."""
    reset_agents(ag)
    return decide_due(setup, b, ag, store, dec, 0, False)


@njit(cache=True)
def issue_actions(setup, b, ag, actions, frame: int) -> None:
    """The caller's decisions: unit i with ``actions[i] >= 0`` begins action 0 (evade) or 1 + k
    (attack enemy k, row n_blue + k). The caller has checked them against the action mask."""
    sc = setup.sc
    n_b = int(sc[SC_N_BLUE])
    for i in range(n_b):
        a = actions[i]
        if a < 0:
            continue
        begin_action(b.u, ag, i, n_b + a - 1 if a > 0 else -1, frame, setup.table, setup.ap, sc[SC_WIDTH],
                     sc[SC_HEIGHT])


@njit(cache=True)
def play_agent_game(seed: int, game: int, setup, weights, store, policy: int, tau: float, learn: bool, result,
                    rec):
    """Play game ``game`` of run ``seed`` with the networks ``weights`` deciding for blue (policy
    POLICY_*, temperature ``tau``); write its result row to ``result`` and its frames to Record
    ``rec``. If ``learn``, phase-two decisions are appended to ``store``, whose arrays may be
    reallocated. Returns (store, decisions, the total reward paid)."""
    sc = setup.sc
    n_b = int(sc[SC_N_BLUE])
    n = n_b + int(sc[SC_N_RED])
    b = new_battle(n)
    start_game(seed, game, sc, setup.table, b)
    record_frame(rec, 0, b)
    ag = new_agents(n_b)
    dec = Decider(True, policy, tau, learn, game, weights, new_scratch(setup.ap.input_size, weights.w1.shape[2], n))
    store, _ = start_agents(setup, b, ag, store, dec)
    store, _, _ = advance(setup, b, ag, store, dec, rec, 0, 0, result)
    return store, ag.decisions[0], ag.paid[0]


def make_setup(sc: np.ndarray, table: np.ndarray, ap: AgentParams, opponent: int, time_limit: int,
               rule: bool = True) -> Setup:
    """The Setup of a scenario array, unit table, agent settings, red script and time limit."""
    width, height = float(sc[SC_WIDTH]), float(sc[SC_HEIGHT])
    return Setup(sc, table, ap, int(opponent), int(time_limit), bool(rule), float(np.sqrt(width * width + height * height)))
