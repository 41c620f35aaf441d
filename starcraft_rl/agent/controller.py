"""The learning agent's controller: one per-unit state, one frame loop, one place per reward rule.

Training, evaluation, replays (``play_agent_game``) and the environments (envs/parallel.py) all
play the agent's games through ``advance``. A game is, frame after frame:

    (1) decisions (``next_due``): every living blue unit whose action has finished
        (actions.action_finished) closes it, which pays its short-term memory reward, and starts
        the next: the simple rule's while no enemy is near (phase one, Sec. II-B3), otherwise one
        it must decide (phase two)
    (2) the opponent's script gives red's orders (sim.game.script_turn)
    (3) the simulator ticks, after the commands due take effect (sim.game.deliver, play_tick)
    (4) the short-term memory reward of every action under way takes the frame's reward (eq. 5)
    (5) a unit that died closes its action with the dead-unit reward (Sec. III-D2)
    (6) if the game is over (sim.game.game_over): every action still under way is closed and the
        end-of-game reward paid by ``agent.end_reward`` (reward.end_reward_due); else (1) again

Steps (2), (3) and the test of (6) are the simulator's frame (sim/game.py), the same steps the
scripted loop plays; (4), (5) and the rewards of (6) are the agent's.

``start_agents`` starts the agents of a game (after sim.game.start_game) with (1) at frame 0 due;
``advance`` takes it, then plays (2) to (6) and (1) of each next frame until a decision is due or
the game ends. Who decides is the ``Decider``'s ``inline``:

- inline (``play_agent_game``): the networks decide inside (1), unit after unit in row order, each
  seeing the orders its allies have just given; phase-two decisions are appended to the
  transition store when learning. ``advance`` runs to the game's end.
- not inline (the environments): the units that must decide are marked ``ready`` and ``advance``
  returns DECISION; the caller starts their actions (``issue_actions``) and calls it again. The
  units of one frame then decide simultaneously, on that frame's state.
  ``interval > 0`` instead stops every ``interval`` frames, with every living unit's action over.

Every reward is paid once, here, into the unit's ``reward`` (times ``reward_scale``), the game's
``paid`` total (games.csv ``reward``) and, for a stored transition, its R.

Speed: ``advance`` and the frame steps are compiled without numba's reference counting (sim/jit.py),
all in one function, so a frame costs what the simulator's tick and the agent's rules cost and
nothing for passing the bundles around; it cannot allocate, so when the transition store is full it
returns NEED_ROOM and ``play_agent_game`` grows the store and calls it again (the decisions go on
where they stopped).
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
from starcraft_rl.learn.qnet import ATTACK_NET, EVADE_NET, Weights, hidden_pre, outputs_together
from starcraft_rl.learn.transitions import T_GAME, T_NET, T_NEXT, T_NNZ, T_START, Store, reserve
from starcraft_rl.learn.vector import accumulate_rows, nonzeros
from starcraft_rl.sim.battle import ALIVE, BLUE, DIED, R_OUTCOME, R_TIMEOUT, RED
from starcraft_rl.sim.game import (
    deliver,
    game_over,
    new_battle,
    play_tick,
    record_frame,
    script_turn,
    start_game,
)
from starcraft_rl.sim.jit import inline_kernel, kernel
from starcraft_rl.sim.latency import commit_commands, view_commands
from starcraft_rl.sim.scenarios import SC_HEIGHT, SC_N_BLUE, SC_WIDTH
from starcraft_rl.sim.scripts import attack
from starcraft_rl.sim.settings import Game

# why advance() stopped
DECISION = 0  # a unit must decide (action-completion steps)
INTERVAL = 1  # ``interval`` frames have been played
GAME_OVER = 2
NEED_ROOM = 3  # the transition store must grow before the next decision is stored

CANDIDATE_ENTRIES = 8  # room for candidate_features' (index, value) pairs (it writes at most 5)


class Setup(NamedTuple):
    """What stays fixed over a run's games."""

    game: Game  # the game's settings (sim/settings.py): scenario array, unit table, time limit, latency
    ap: AgentParams
    opponent: int  # red's script (scripts.SCRIPTS index)
    rule: bool  # phase one: the simple rule drives units with no enemy near; False: they decide from frame 0
    diag: float  # the arena's diagonal, px (the distance input's normaliser)


class AgentState(NamedTuple):
    """The blue units' agent state, one entry per blue unit (``new_agents``, ``start_agents``)."""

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
    due: np.ndarray  # int64[2]: step (1) of the current frame still to do: [from row (-1: none), everyone]


class Scratch(NamedTuple):
    """Buffers for scoring a decision's candidates and writing observations (``new_scratch``)."""

    x: np.ndarray  # (input_size,) the shared input
    nz_idx: np.ndarray  # (input_size,) its non-zeros
    nz_val: np.ndarray
    q: np.ndarray  # (n_units + 1,) Q of each candidate
    probs: np.ndarray  # (n_units + 1,) exploration probabilities
    cand: np.ndarray  # (n_units + 1,) candidate k's target row (-1 evade)
    nets: np.ndarray  # (n_units + 1,) candidate k's network: EVADE_NET for 0, ATTACK_NET for the others
    h0: np.ndarray  # (hidden,) the attack network's hidden pre-activation of the shared input
    pre: np.ndarray  # (n_units + 1, hidden) candidate k's hidden pre-activation
    hb: np.ndarray  # (n_units + 1, hidden) its activations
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
                    np.zeros(n_blue, dtype=np.bool_), np.zeros(1), np.zeros(1, dtype=np.int64),
                    np.zeros(2, dtype=np.int64))
    start_agents(ag)
    return ag


@kernel
def start_agents(ag) -> None:
    """A game's start (after sim.game.start_game): no action, nothing open, nothing paid; step (1)
    of frame 0 is due (``advance`` takes it first)."""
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
    ag.due[0] = 0
    ag.due[1] = 0


@njit(cache=True)
def new_scratch(input_size: int, hidden: int, n_units: int, w1) -> Scratch:
    """Buffers for scoring a decision; the hidden layer's in the networks' precision (``w1.dtype``,
    algo.precision)."""
    nets = np.full(n_units + 1, ATTACK_NET, dtype=np.int64)
    nets[0] = EVADE_NET
    return Scratch(np.zeros(input_size), np.zeros(input_size, dtype=np.int64), np.zeros(input_size),
                   np.zeros(n_units + 1), np.zeros(n_units + 1), np.zeros(n_units + 1, dtype=np.int64),
                   nets, np.zeros(hidden, w1.dtype), np.zeros((n_units + 1, hidden), w1.dtype),
                   np.zeros((n_units + 1, hidden), w1.dtype),
                   np.zeros(CANDIDATE_ENTRIES, dtype=np.int64), np.zeros(CANDIDATE_ENTRIES),
                   np.zeros(n_units, dtype=np.int64), np.zeros(n_units))


# --- scoring a decision ---------------------------------------------------------------------------
@kernel
def score_candidates(u, i: int, table, ap, n_b: int, diag: float, prev_target: int, w, s):
    """Q of every candidate of blue unit i: s.q[0] evade (s.cand[0] = -1), s.q[k] attack s.cand[k].

    Senses the candidate-independent input once (its non-zeros go to s.nz_idx/nz_val), runs the
    evade network's hidden layer on it, and the attack network's hidden layer once; each enemy
    then adds only its few candidate entries. The outputs come last, all together
    (qnet.outputs_together). Returns (number of candidates, number of shared non-zeros).
    """
    n = u.shape[0]
    x, nz_idx, nz_val, cand, h0, pre, cidx, cval = (s.x, s.nz_idx, s.nz_val, s.cand, s.h0, s.pre, s.cidx, s.cval)
    w1 = w.w1
    sense_shared(u, i, table, ap, n_b, n - n_b, x, s.order_buf, s.dist_buf)
    nnz = nonzeros(x, nz_idx, nz_val)
    hidden_pre(w1, w.b1, EVADE_NET, nz_idx, nz_val, 0, nnz, pre[0])
    cand[0] = -1
    hidden_pre(w1, w.b1, ATTACK_NET, nz_idx, nz_val, 0, nnz, h0)
    nc = 1
    for j in range(n_b, n):
        if u[j, ALIVE] == 0.0:
            continue
        m = candidate_features(u, i, j, prev_target, table, ap, n_b, diag, cidx, cval)
        accumulate_rows(pre[nc], h0, w1, ATTACK_NET, cidx, cval, 0, m)
        cand[nc] = j
        nc += 1
    outputs_together(w.w2, w.b2, s.nets, pre, s.hb, nc, s.q)
    return nc, nnz


# --- the frame steps --------------------------------------------------------------------------------
@inline_kernel
def _pay(ag, i: int, x: float) -> None:
    ag.reward[i] += x
    ag.paid[0] += x


@inline_kernel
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


@inline_kernel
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


@inline_kernel
def _phase_one(u, i: int, dist, ap, rule: bool) -> bool:
    """Unit i is in phase one (no enemy near, Sec. II-B3) and the simple rule gives its order."""
    if rule and not enemy_near(u, i, dist, ap):
        j = rule_target(u, i, dist)
        if j >= 0:
            attack(u, i, j)
        return True
    return False


@inline_kernel
def _has_room(store, input_size: int) -> bool:
    """Room in the store for one more decision (its input has at most input_size + the candidate's
    entries)."""
    cnt = store.cnt
    return cnt[0] + 1 <= store.T.shape[0] and cnt[1] + input_size + CANDIDATE_ENTRIES <= store.P_idx.shape[0]


@inline_kernel
def _store_decision(setup, b, ag, store, dec, i: int, j: int, nnz: int) -> None:
    """Append unit i's decision (its shared input in scratch, candidate j) as a transition (the
    store has room) and link its previous one to it."""
    s, T, R, P_idx, P_val, cnt = dec.scratch, store.T, store.R, store.P_idx, store.P_val, store.cnt
    m = 0
    if j >= 0:
        m = candidate_features(b.u, i, j, ag.prev_target[i], setup.game.table, setup.ap, int(setup.game.sc[SC_N_BLUE]),
                               setup.diag, s.cidx, s.cval)
    t = cnt[0]
    p0 = cnt[1]
    # copied through views indexed by the loop's counter (P_idx[p0 + e] would test every index
    # for a negative value, and the copy would not vectorise)
    pi, pv = P_idx[p0 : p0 + nnz], P_val[p0 : p0 + nnz]
    for e in range(nnz):
        pi[e] = s.nz_idx[e]
        pv[e] = s.nz_val[e]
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


@kernel
def _decide(setup, b, ag, store, dec, i: int, frame: int) -> None:
    """The networks decide for unit i (evade or attack a living enemy) with the Decider's policy;
    the decision is stored if learning (the store has room) and the action begins."""
    u, sc, s = b.u, setup.game.sc, dec.scratch
    nc, nnz = score_candidates(u, i, setup.game.table, setup.ap, int(sc[SC_N_BLUE]), setup.diag, ag.prev_target[i],
                               dec.weights, s)
    k = choose(s.q, nc, dec.tau, dec.policy, b.rng_b, s.probs)
    j = s.cand[k]
    ag.decisions[0] += 1
    if dec.learn:
        _store_decision(setup, b, ag, store, dec, i, j, nnz)
    begin_action(u, ag, i, j, frame, setup.game.table, setup.ap, sc[SC_WIDTH], sc[SC_HEIGHT])


@inline_kernel
def next_due(setup, b, ag, R, frame: int, everyone: bool, first: int) -> int:
    """Step (1) at ``frame`` from blue row ``first`` on: every living unit whose action has
    finished (``everyone``: every living unit) closes it; the rule gives the next order of those in
    phase one. Returns the row of the first that must decide (n_blue if none): it decides, then
    step (1) goes on from the next row, so that units decide in row order."""
    u, ap = b.u, setup.ap
    n_b = int(setup.game.sc[SC_N_BLUE])
    for i in range(first, n_b):
        if u[i, ALIVE] == 0.0:
            continue
        if not everyone and not action_finished(u, b.ev, i, ag.act[i], ag.target[i], ag.start[i], frame, ap):
            continue
        close_action(ag, R, i, ap.reward_scale)
        if _phase_one(u, i, b.dist, ap, setup.rule):
            ag.act[i] = ACT_RULE
            continue
        return i
    return n_b


@inline_kernel
def stmr_frame(ev, ag, ap, n_b: int) -> None:
    """Step (4): eq. 5 of the frame just played, into every running short-term memory reward."""
    for i in range(n_b):
        if ag.open[i]:
            ag.stmr[i] = stmr_step(ag.stmr[i], frame_reward(ev, i, ap), ap)


@inline_kernel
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


@inline_kernel
def end_game(u, ev, ag, R, ap, n_b: int, won: bool, timeout: bool) -> None:
    """Step (6) at the game's end: every action under way is closed, and the units that are due it
    (reward.end_reward_due) get win_reward if blue won, timeout_reward if the time limit stopped the
    game, loss_reward otherwise (a loss, or both sides emptied in one frame), on their last
    transition."""
    scale = ap.reward_scale
    for i in range(n_b):
        close_action(ag, R, i, scale)
        ag.ready[i] = False
        if end_reward_due(u, ev, i, ag.decided[i], ap):
            bonus = (ap.win_reward if won else (ap.timeout_reward if timeout else ap.loss_reward)) * scale
            _pay(ag, i, bonus)
            if ag.last[i] >= 0:
                R[ag.last[i]] += bonus


@inline_kernel
def play_frame(setup, b, ag, R, frame: int, result) -> bool:
    """Steps (2) to (6) of the frame after ``frame``: returns whether the game is over (its result
    row is then in ``result``)."""
    u, ev, game, ap = b.u, b.ev, setup.game, setup.ap
    n_b = int(game.sc[SC_N_BLUE])
    if game.latency > 0:  # blue's orders of step (1) become commands (sim/latency.py)
        commit_commands(u, b.cmd, BLUE, frame)
    script_turn(game, b, setup.opponent, RED, b.mem_r, b.rng_r, frame)
    deliver(game, b, frame)
    play_tick(game, b, frame)
    frame += 1
    stmr_frame(ev, ag, ap, n_b)
    dead_units(u, ev, ag, R, ap, n_b)
    if game_over(u, frame, game.time_limit, result):
        end_game(u, ev, ag, R, ap, n_b, result[R_OUTCOME] > 0.5, result[R_TIMEOUT] > 0.5)
        return True
    return False


@kernel
def advance(setup, b, ag, store, dec, rec, frame: int, interval: int, result):
    """Take the due step (1), then play frames until a decision is due or the game ends; returns
    (frame, why): DECISION, INTERVAL, GAME_OVER (the result row is then in ``result``) or
    NEED_ROOM (grow the store and call again).

    interval 0 (action-completion steps, Sec. III-C): stop after the first frame at which a unit
    must decide (never, inline). interval > 0: stop after ``interval`` frames; every living unit's
    action is then over and all but those in phase one must decide; in between, units in phase one
    follow the rule every frame. Every frame goes to Record ``rec`` (if it has room; or None).
    """
    n_b = int(setup.game.sc[SC_N_BLUE])
    played = 0
    while True:
        if ag.due[0] < 0:  # step (1) is done: play the next frame
            over = play_frame(setup, b, ag, store.R, frame, result)
            frame += 1
            played += 1
            if rec is not None:  # the battle is the tick's: the agent's steps do not change it
                record_frame(rec, frame, b)
            if over:
                return frame, GAME_OVER
            if interval > 0:
                if setup.game.latency > 0:
                    view_commands(b.u, b.cmd, BLUE)
                for i in range(n_b):
                    if b.u[i, ALIVE] == 1.0 and ag.act[i] == ACT_RULE:
                        _phase_one(b.u, i, b.dist, setup.ap, setup.rule)
                if played < interval:
                    continue
            ag.due[0] = 0
            ag.due[1] = 1 if interval > 0 else 0
        everyone = ag.due[1] == 1
        any_ready = False
        if setup.game.latency > 0:  # blue's controller sees its commands in flight (sim/latency.py)
            view_commands(b.u, b.cmd, BLUE)
        i = next_due(setup, b, ag, store.R, frame, everyone, ag.due[0])
        while i < n_b:
            if dec.inline:
                if dec.learn and not _has_room(store, setup.ap.input_size):
                    ag.due[0] = i
                    return frame, NEED_ROOM
                _decide(setup, b, ag, store, dec, i, frame)
            else:
                ag.act[i] = ACT_NONE
                ag.ready[i] = True
                any_ready = True
            i = next_due(setup, b, ag, store.R, frame, everyone, i + 1)
        ag.due[0] = -1
        if everyone:
            return frame, INTERVAL
        if any_ready:
            return frame, DECISION


@njit(cache=True)
def issue_actions(setup, b, ag, actions, frame: int) -> None:
    """The caller's decisions: unit i with ``actions[i] >= 0`` begins action 0 (evade) or 1 + k
    (attack enemy k, row n_blue + k). The caller has checked them against the action mask."""
    sc = setup.game.sc
    n_b = int(sc[SC_N_BLUE])
    for i in range(n_b):
        a = actions[i]
        if a < 0:
            continue
        begin_action(b.u, ag, i, n_b + a - 1 if a > 0 else -1, frame, setup.game.table, setup.ap, sc[SC_WIDTH],
                     sc[SC_HEIGHT])


@njit(cache=True)
def play_agent_game(seed: int, game: int, setup, weights, store, policy: int, tau: float, learn: bool, result,
                    rec):
    """Play game ``game`` of run ``seed`` with the networks ``weights`` deciding for blue (policy
    POLICY_*, temperature ``tau``); write its result row to ``result`` and its frames to Record
    ``rec`` (or None). If ``learn``, phase-two decisions are appended to ``store``, whose arrays may be
    reallocated. Returns (store, decisions, the total reward paid)."""
    sc = setup.game.sc
    n_b = int(sc[SC_N_BLUE])
    b = new_battle(setup.game)
    start_game(seed, game, setup.game, b)
    if rec is not None:
        record_frame(rec, 0, b)
    ag = new_agents(n_b)
    dec = Decider(True, policy, tau, learn, game, weights,
                  new_scratch(setup.ap.input_size, weights.w1.shape[2], b.u.shape[0], weights.w1))
    # frame and interval as int64 variables, not the literal 0: numba compiles a function once
    # for each literal value an argument takes, so advance (and all it inlines: the frame, the
    # scripts) would be compiled once more, about a third of a training run's compile time
    frame, interval = np.int64(0), np.int64(0)
    frame, why = advance(setup, b, ag, store, dec, rec, frame, interval, result)
    while why == NEED_ROOM:
        T, R, P_idx, P_val = reserve(store.T, store.R, store.P_idx, store.P_val, store.cnt, 1,
                                     setup.ap.input_size + CANDIDATE_ENTRIES)
        store = Store(T, R, P_idx, P_val, store.cnt)
        frame, why = advance(setup, b, ag, store, dec, rec, frame, interval, result)
    return store, ag.decisions[0], ag.paid[0]


def make_setup(game: Game, ap: AgentParams, opponent: int, rule: bool = True) -> Setup:
    """The Setup of a game's settings (sim/settings.py Game), agent settings and red script; its
    games' Battles are made from the same Game (``new_battle(setup.game)``)."""
    width, height = float(game.sc[SC_WIDTH]), float(game.sc[SC_HEIGHT])
    return Setup(game, ap, int(opponent), bool(rule), float(np.sqrt(width * width + height * height)))
