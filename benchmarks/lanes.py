"""Would many games side by side in vector registers make the duel faster? The tick, measured both ways.

``python -m benchmarks.run lanes`` (opt-in: it measures a design that was not taken; about 20 s).

Issue 12 asks for the duel (3v3, ``random`` against ``attack_closest``) at 35,000 games a second
on one core. benchmarks/tick.py found what is left of the tick to be its work: movement, weapons
and the geometry, one unit at a time in scalar float64, with about a fifth of it lost to
mispredicted branches. The way SMAX plays many games at once suggested another design: the battle
state of G games laid out lane by lane (``U[field, unit, game]``), every rule written without
branches, so that one vector instruction does the same step for several games and no branch
depends on a game's state. This module is that tick, ``tick_lanes``, for battles of marines, and
times it against ``rules.tick`` on the same states.

- The states are those of benchmarks/tick.py: GAMES duel games played every frame in full
  (``tick.capture``), each tick's starting state kept. Lane g of the lane layout plays the g-th
  run of consecutive states, so the lanes hold different games, each in frame order.
- ``tick_lanes`` follows ``rules.tick`` rule by rule and plays the same games: every state's result
  (battle, events, geometry, dice, what changed) is compared with ``rules.tick``'s, and a difference
  raises. Its rules compute every branch for every lane and keep the right one with a select; what
  is rare (a bullet landing, a shot and its cooldown dice) is done game by game after the vector
  pass. The geometry is measured for every pair of opposing units every frame, since that is what
  refreshing only the moved units' pairs leaves, and the engine's integer ``xy_length`` is computed
  in float64 (exact for whole numbers: ``x >> 4`` of a whole x >= 0 is ``floor(x / 16)``).
- What it took for LLVM to vectorise these loops and run them fast, each checked in the generated
  code or timed: numba's ``error_model="numpy"`` (no zero test before a division); numba's
  ``noalias`` flag on the arguments (not exposed by ``njit``; registered below), without which
  some loops need more runtime overlap checks than LLVM allows and stay scalar; a target's fields
  gathered by its index (faster than selecting among all rows); and no store of a value that is a
  select between something and the same location's old value (``x = a if c else x``): LLVM turns
  that into a masked store, which is very slow on this machine's processor. So each vector loop
  writes its new values to scratch rows, and a second loop copies them back.
- Timing: ``rules.tick`` on each state in game order (as benchmarks/tick.py's "as played"), and
  ``tick_lanes`` on each batch of G states, for each G in LANES, PASSES passes interleaved, the
  least disturbed pass counting. Figures are counter ticks (x86 time-stamp counter) per game-tick.

The answer on the development machine (an AMD EPYC of family 23, Zen 1: AVX2, whose 256-bit
operations run as two 128-bit halves, so two float64 lanes per operation; slow division and square
root): ``tick_lanes`` costs more per game-tick than ``rules.tick``, at every G. A branch-free rule
does every path's work for every unit (both turning sums, three collision tests against every
other unit, every pair's distance), and two lanes an operation do not pay for that. It would also
have to play every frame, where the loop jumps over quiet ones (``rules.skip_quiet_ticks``), and the
scripts and the command latency would have to be rewritten the same way. README's Speed section
has the figures.
"""

from __future__ import annotations

import platform

import numpy as np
from numba import njit
from numba.core import cpu, options

from benchmarks.tick import X86_64, _cycles, _time, capture, tick_states
from starcraft_rl.sim.battle import (
    ALIVE,
    BLUE,
    BULLET_TARGET,
    BULLET_TIMER,
    COOLDOWN,
    DEALT,
    DIED,
    HIT_BY,
    HIT_ON,
    HP,
    HX,
    HY,
    IN_RANGE,
    KILLS,
    LOCK,
    N_EVENTS,
    N_FIELDS,
    ORDER,
    ORDER_ATTACK,
    ORDER_MOVE,
    ORDER_STOP,
    ORDER_TARGET,
    ORDER_X,
    ORDER_Y,
    RECEIVED,
    SHOT_TARGET,
    SHOTS,
    TEAM,
    TYPE,
    WINDUP,
    X,
    Y,
)
from starcraft_rl.sim.geometry import turn_toward
from starcraft_rl.sim.rng import GOLDEN, _mix
from starcraft_rl.sim.rules import CH_ALIVE, CH_EVENTS, CH_HP_BLUE, CH_HP_RED, CH_ORDER, CH_POS
from starcraft_rl.sim.scenarios import SC_HEIGHT, SC_N_BLUE, SC_N_RED, SC_WIDTH, game_of
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.settings import GameSettings
from starcraft_rl.sim.units import (
    ARMOR,
    BOX_DOWN,
    BOX_LEFT,
    BOX_RIGHT,
    BOX_UP,
    BULLET_DELAY,
    COS_ATTACK_ANGLE,
    COS_MOVE_ANGLE,
    COS_TURN,
    DAMAGE,
    FIRST_ATTACK_DELAY,
    MOVE_LOCK,
    REPEAT_ATTACK_DELAY,
    SIN_TURN,
    SPEED,
    WEAPON_RANGE,
)
from starcraft_rl.sim.units import COOLDOWN as NOMINAL_COOLDOWN

GAMES = 100
LANES = (4, 8, 16, 32, 64)
PASSES = 5
STEPS = ("timers", "bullets", "weapons", "movement", "geometry")

# numba keeps a flag that marks a function's pointer arguments noalias (its own gufunc kernels set
# it), but njit takes no option for it: register one, ``_noalias``, as numba's options module
# registers its own (``_nrt`` is such a mapping). Only for this benchmark.
if not hasattr(cpu.CPUTargetOptions, "_noalias"):
    cpu.CPUTargetOptions._noalias = options._mapping("noalias")

# not cached on disk: these functions call the package's, and numba's cache would not see an edit there
# (numba issue 1833); compiling them takes about 20 s
_inline = njit(cache=False, _nrt=False, error_model="numpy", inline="always")

# rows of the float scratch S (G columns)
S_TX, S_TY, S_TALIVE, S_TREACH = 0, 1, 2, 3  # the target's x, y, ALIVE and reach (weapons); goal x, y (movement)
S_PX, S_PY = 4, 5  # movement: the step's end point
S_HIT1, S_HIT2, S_HIT3 = 6, 7, 8  # movement: boxes overlapped at (px, py), (px, y), (x, py)
S_A, S_B, S_C, S_D, S_E, S_F = 9, 10, 11, 12, 13, 14  # a loop's new values, copied back by the next loop
N_SCRATCH = 15


@_inline
def xy_length_f(x: float, y: float) -> float:
    """geometry.xy_length on whole numbers held in floats, without integer shifts: for a whole
    v >= 0, ``v >> k`` is ``floor(v / 2**k)``, and every product here is exact."""
    a = abs(x)
    b = abs(y)
    mx = max(a, b)
    mn = min(a, b)
    v = mx - np.floor(mx * 0.0625) + np.floor(3.0 * mn * 0.125) - np.floor(mx * 0.015625) \
        + np.floor(3.0 * mn * 0.00390625)
    return v if np.floor(mx * 0.25) < mn else mx


@njit(cache=False, _nrt=False, error_model="numpy", _noalias=True)
def tick_lanes(U, E, R, D, rng, table, width: float, height: float, S, CI, CHG, cyc) -> None:
    """rules.tick for G battles of marines (unit type 0) side by side: U (N_FIELDS, n, G), E
    (N_EVENTS, n, G), R and D (n, n, G) the geometry cache, rng (G,) the engine's dice; CHG (G,)
    receives what each game's tick changed; S (N_SCRATCH, G) and CI int64 (3n, G) are scratch (CI
    rows [0, n): a bullet lands, [n, 2n): a shot fires, [2n, 3n): what each unit's rules changed).
    The teams are the same rows in every game. Adds each step's counter ticks to cyc (STEPS)."""
    c_0 = _cycles()
    n = U.shape[1]
    G = U.shape[2]
    dmg_hit = max(table[0, DAMAGE] - table[0, ARMOR], 0.5)  # rules.hit_damage, marine on marine
    cos_turn, sin_turn = table[0, COS_TURN], table[0, SIN_TURN]
    cos_atk, cos_move, speed = table[0, COS_ATTACK_ANGLE], table[0, COS_MOVE_ANGLE], table[0, SPEED]
    rep_delay, first_delay = table[0, REPEAT_ATTACK_DELAY], table[0, FIRST_ATTACK_DELAY]
    left, right, up, down = table[0, BOX_LEFT], table[0, BOX_RIGHT], table[0, BOX_UP], table[0, BOX_DOWN]
    c0 = float(int(right) + int(left) + 1)  # geometry.pair_constants of two marines
    c1 = float(int(left) + int(right) + 1)
    c2 = float(int(down) + int(up) + 1)
    c3 = float(int(up) + int(down) + 1)
    wr = float(int(table[0, WEAPON_RANGE]))
    xmax = width - 1.0 - right
    ymax = height - 1.0 - down

    # --- timers: rules.clear_events, rules.cool_down
    for k in range(N_EVENTS):
        v = -1.0 if (k == HIT_BY or k == HIT_ON) else 0.0
        for i in range(n):
            for g in range(G):
                E[k, i, g] = v
    for i in range(n):
        for g in range(G):
            c = U[COOLDOWN, i, g]
            lk = U[LOCK, i, g]
            S[S_A, g] = c - 1.0 if c > 0.0 else c
            S[S_B, g] = lk - 1.0 if lk > 0.0 else lk
        for g in range(G):
            U[COOLDOWN, i, g] = S[S_A, g]
            U[LOCK, i, g] = S[S_B, g]
    c_1 = _cycles()

    # --- bullets: rules.land_bullets; the timers in lanes, the landings game by game
    any_land = 0
    for i in range(n):
        for g in range(G):
            has = U[BULLET_TARGET, i, g] >= 0.0
            t = U[BULLET_TIMER, i, g]
            t2 = t - 1.0 if has else t
            S[S_A, g] = t2
            CI[i, g] = 1 if (has & (t2 <= 0.0)) else 0
        a = 0
        for g in range(G):
            U[BULLET_TIMER, i, g] = S[S_A, g]
            a |= CI[i, g]
        any_land |= a
    for g in range(G):
        CHG[g] = 0
    if any_land:
        for g in range(G):
            for i in range(n):
                if CI[i, g] == 0:
                    continue
                j = int(U[BULLET_TARGET, i, g])
                U[BULLET_TARGET, i, g] = -1.0
                if U[ALIVE, j, g] == 0.0 or U[HP, j, g] <= 0.0:
                    continue
                dmg = min(dmg_hit, U[HP, j, g])
                U[HP, j, g] -= dmg
                E[DEALT, i, g] += dmg
                E[RECEIVED, j, g] += dmg
                E[HIT_BY, j, g] = i
                E[HIT_ON, i, g] = j
                CHG[g] |= (CH_HP_BLUE if U[TEAM, j, g] == BLUE else CH_HP_RED) | CH_EVENTS
                if U[HP, j, g] <= 0.0:
                    U[HP, j, g] = 0.0
                    E[KILLS, i, g] += 1.0
            for j in range(n):
                if U[ALIVE, j, g] == 1.0 and U[HP, j, g] <= 0.0:
                    U[ALIVE, j, g] = 0.0
                    E[DIED, j, g] = 1.0
                    U[WINDUP, j, g] = 0.0
                    U[ORDER, j, g] = ORDER_STOP
                    CHG[g] |= CH_ALIVE | CH_ORDER
    c_2 = _cycles()

    # --- weapons: rules.fire_weapons; the shots (and their dice) game by game after the vector pass
    any_shot = 0
    for i in range(n):
        for g in range(G):  # the target's fields, gathered by index
            jv = U[ORDER_TARGET, i, g]
            ok = (jv >= 0.0) & (jv < n)
            jj = int(jv) if ok else 0
            a0, a1, a2, a3 = U[X, jj, g], U[Y, jj, g], U[ALIVE, jj, g], R[i, jj, g]
            S[S_TX, g] = a0 if ok else 0.0
            S[S_TY, g] = a1 if ok else 0.0
            S[S_TALIVE, g] = a2 if ok else 0.0
            S[S_TREACH, g] = a3 if ok else 0.0
        for g in range(G):
            alive = U[ALIVE, i, g] != 0.0
            att = U[ORDER, i, g] == ORDER_ATTACK
            j = U[ORDER_TARGET, i, g]
            valid = (j >= 0.0) & (S[S_TALIVE, g] != 0.0)
            inr = alive & att & valid & (S[S_TREACH, g] != 0.0)
            stop = alive & att & (not valid)
            w0 = U[WINDUP, i, g]
            o0 = U[ORDER, i, g]
            x, y, hx, hy = U[X, i, g], U[Y, i, g], U[HX, i, g], U[HY, i, g]
            locked = U[LOCK, i, g] != 0.0
            # rules._turn_unit (LLVM computes both of turn_toward's branches and selects)
            dx, dy = S[S_TX, g] - x, S[S_TY, g] - y
            dd = np.sqrt(dx * dx + dy * dy)
            nhx, nhy, fc = turn_toward(hx, hy, dx / dd, dy / dd, cos_turn, sin_turn)
            turns = inr & (not locked) & (not (dd < 1e-9))
            facing = fc if turns else 1.0
            # the attack under way, or one that starts
            wpos = w0 > 0.0
            w1 = w0 - 1.0
            ready = (not wpos) & (U[COOLDOWN, i, g] == 0.0)
            facing_locked = (hx * dx + hy * dy) / (dd + 1e-12)
            start = inr & ready & ((facing_locked if locked else facing) >= cos_atk)
            st = U[SHOT_TARGET, i, g]
            delay = rep_delay if st == j else first_delay  # rules._attack_delay
            fire = inr & wpos & (not (w1 > 0.0))
            w = w1 if (inr & wpos) else (delay if start else (w0 if inr else 0.0))
            S[S_A, g] = 1.0 if inr else 0.0
            S[S_B, g] = ORDER_STOP if stop else o0
            S[S_C, g] = nhx if turns else hx
            S[S_D, g] = nhy if turns else hy
            S[S_E, g] = w if alive else w0
            CI[n + i, g] = 1 if fire else 0
            CI[2 * n + i, g] = CH_ORDER if stop else 0
        a = 0
        for g in range(G):
            U[IN_RANGE, i, g] = S[S_A, g]
            U[ORDER, i, g] = S[S_B, g]
            U[HX, i, g] = S[S_C, g]
            U[HY, i, g] = S[S_D, g]
            U[WINDUP, i, g] = S[S_E, g]
            a |= CI[n + i, g]
        any_shot |= a
    if any_shot:
        for g in range(G):
            for i in range(n):  # row order, as the dice are drawn in rules.fire_weapons
                if CI[n + i, g] == 0:
                    continue
                z = rng[g] + GOLDEN  # rng.next_u64
                rng[g] = z
                jitter = float(_mix(z) & np.uint64(3)) - 1.0  # rules._fire
                j = U[ORDER_TARGET, i, g]
                U[COOLDOWN, i, g] = table[0, NOMINAL_COOLDOWN] + jitter
                U[LOCK, i, g] = table[0, MOVE_LOCK]
                U[BULLET_TARGET, i, g] = j
                U[BULLET_TIMER, i, g] = table[0, BULLET_DELAY]
                U[SHOT_TARGET, i, g] = j
                E[SHOTS, i, g] += 1.0
                CI[2 * n + i, g] |= CH_EVENTS
    c_3 = _cycles()

    # --- movement: rules.move_units, one unit at a time in row order, the games side by side
    for i in range(n):
        for g in range(G):  # an attack's goal: its target's position, gathered by index
            jv = U[ORDER_TARGET, i, g]
            ok = (U[ORDER, i, g] == ORDER_ATTACK) & (jv >= 0.0) & (jv < n)
            jj = int(jv) if ok else 0
            a0, a1 = U[X, jj, g], U[Y, jj, g]
            S[S_TX, g] = a0 if ok else 0.0
            S[S_TY, g] = a1 if ok else 0.0
        for g in range(G):
            order = U[ORDER, i, g]
            act = (U[ALIVE, i, g] != 0.0) & (not (U[LOCK, i, g] > 0.0)) & (order != ORDER_STOP) \
                & (not ((order == ORDER_ATTACK) & (U[IN_RANGE, i, g] == 1.0)))
            ox, oy = U[ORDER_X, i, g], U[ORDER_Y, i, g]
            tx, ty = S[S_TX, g], S[S_TY, g]
            isatt = order == ORDER_ATTACK
            gx = tx if isatt else ox
            gy = ty if isatt else oy
            x, y, hx, hy = U[X, i, g], U[Y, i, g], U[HX, i, g], U[HY, i, g]
            dx, dy = gx - x, gy - y
            dist = np.sqrt(dx * dx + dy * dy)
            near = dist < 1e-9
            arrive = act & near & (order == ORDER_MOVE)
            act = act & (not near)
            nhx, nhy, fc = turn_toward(hx, hy, dx / dist, dy / dist, cos_turn, sin_turn)
            S[S_A, g] = ORDER_STOP if arrive else order
            S[S_B, g] = nhx if act else hx
            S[S_C, g] = nhy if act else hy
            act = act & (fc > cos_move)
            onto = (order == ORDER_MOVE) & (dist <= speed)
            px = gx if onto else x + speed * nhx
            py = gy if onto else y + speed * nhy
            S[S_PX, g] = min(max(px, left), xmax)
            S[S_PY, g] = min(max(py, up), ymax)
            S[S_D, g] = 1.0 if act else 0.0
            S[S_F, g] = CH_ORDER if arrive else 0.0
            S[S_HIT1, g] = 0.0
            S[S_HIT2, g] = 0.0
            S[S_HIT3, g] = 0.0
        for g in range(G):
            U[ORDER, i, g] = S[S_A, g]
            U[HX, i, g] = S[S_B, g]
            U[HY, i, g] = S[S_C, g]
        for k in range(n):  # rules._free_at at the three points, against every other living unit
            if k == i:
                continue
            for g in range(G):
                bx, by = U[X, k, g], U[Y, k, g]
                al = U[ALIVE, k, g] == 1.0
                px, py = S[S_PX, g], S[S_PY, g]
                x, y = U[X, i, g], U[Y, i, g]
                # geometry.boxes_overlap_at, its x and y tests shared by the three points
                dxp, dxx, dyp, dyy = bx - px, bx - x, by - py, by - y
                oxp = (dxp < c0) & (-dxp < c1)
                oxx = (dxx < c0) & (-dxx < c1)
                oyp = (dyp < c2) & (-dyp < c3)
                oyy = (dyy < c2) & (-dyy < c3)
                h1, h2, h3 = S[S_HIT1, g], S[S_HIT2, g], S[S_HIT3, g]
                S[S_HIT1, g] = h1 + (1.0 if (al & oxp & oyp) else 0.0)
                S[S_HIT2, g] = h2 + (1.0 if (al & oxp & oyy) else 0.0)
                S[S_HIT3, g] = h3 + (1.0 if (al & oxx & oyp) else 0.0)
        for g in range(G):
            f1 = S[S_HIT1, g] == 0.0
            f2 = S[S_HIT2, g] == 0.0
            f3 = S[S_HIT3, g] == 0.0
            x, y = U[X, i, g], U[Y, i, g]
            px, py = S[S_PX, g], S[S_PY, g]
            nx = px if (f1 | f2) else x
            ny = py if f1 else (y if f2 else py)
            mv = (S[S_D, g] != 0.0) & (f1 | f2 | f3) & ((nx != x) | (ny != y))
            st = U[SHOT_TARGET, i, g]
            S[S_A, g] = nx if mv else x
            S[S_B, g] = ny if mv else y
            S[S_C, g] = -1.0 if mv else st
            S[S_E, g] = CH_POS if mv else 0.0
        for g in range(G):
            U[X, i, g] = S[S_A, g]
            U[Y, i, g] = S[S_B, g]
            U[SHOT_TARGET, i, g] = S[S_C, g]
            CI[2 * n + i, g] |= int(S[S_E, g]) | int(S[S_F, g])
    c_4 = _cycles()

    # --- geometry: every opposing pair in every game (what geometry.refresh_pairs and
    # drop_dead_from_geometry leave is a function of the positions and of who lives)
    for i in range(n):
        for j in range(i + 1, n):
            if U[TEAM, i, 0] == U[TEAM, j, 0]:
                continue
            for g in range(G):
                dx = np.trunc(U[X, j, g] - U[X, i, g])
                dy = np.trunc(U[Y, j, g] - U[Y, i, g])
                d = xy_length_f(dx, dy)
                D[i, j, g] = d
                D[j, i, g] = d
                both = (U[ALIVE, i, g] == 1.0) & (U[ALIVE, j, g] == 1.0)
                gx = max(max(dx - c0, -dx - c1), 0.0)
                gy = max(max(dy - c2, -dy - c3), 0.0)
                r = 1.0 if (both & (xy_length_f(gx, gy) <= wr)) else 0.0
                R[i, j, g] = r
                R[j, i, g] = r
    for g in range(G):
        c = CHG[g]
        for i in range(n):
            c |= CI[2 * n + i, g]
        CHG[g] = c
    c_5 = _cycles()
    cyc[0] += c_1 - c_0
    cyc[1] += c_2 - c_1
    cyc[2] += c_3 - c_2
    cyc[3] += c_4 - c_3
    cyc[4] += c_5 - c_4


def lane_buffers(n_units: int, lanes: int):
    """(U, E, R, D, rng, S, CI, CHG) for ``tick_lanes``."""
    return (np.zeros((N_FIELDS, n_units, lanes)), np.zeros((N_EVENTS, n_units, lanes)),
            np.zeros((n_units, n_units, lanes)), np.zeros((n_units, n_units, lanes)),
            np.zeros(lanes, dtype=np.uint64), np.zeros((N_SCRATCH, lanes)),
            np.zeros((3 * n_units, lanes), dtype=np.int64), np.zeros(lanes, dtype=np.int64))


@njit(cache=False)
def _to_lane(states, k: int, buf, g: int) -> None:
    """State k of ``states`` (tick.tick_states) into lane g of ``buf`` (lane_buffers)."""
    su, sev, sreach, sdist, srng, _ = states
    U, E, R, D, rng = buf[0], buf[1], buf[2], buf[3], buf[4]
    for i in range(su.shape[1]):
        for f in range(su.shape[2]):
            U[f, i, g] = su[k, i, f]
        for f in range(sev.shape[2]):
            E[f, i, g] = sev[k, i, f]
        for j in range(su.shape[1]):
            R[i, j, g] = sreach[k, i, j]
            D[i, j, g] = sdist[k, i, j]
    rng[g] = srng[k]


@njit(cache=False)
def _lane_differs(buf, g: int, out, k: int) -> bool:
    """Whether lane g of ``buf`` after tick_lanes differs from state k of ``out`` (rules.tick's)."""
    ou, oev, oreach, odist, orng, ochanged = out
    U, E, R, D, rng, CHG = buf[0], buf[1], buf[2], buf[3], buf[4], buf[7]
    if rng[g] != orng[k] or CHG[g] != ochanged[k]:
        return True
    for i in range(ou.shape[1]):
        for f in range(ou.shape[2]):
            if U[f, i, g] != ou[k, i, f]:
                return True
        for f in range(oev.shape[2]):
            if E[f, i, g] != oev[k, i, f]:
                return True
        for j in range(ou.shape[1]):
            if R[i, j, g] != oreach[k, i, j] or D[i, j, g] != odist[k, i, j]:
                return True
    return False


@njit(cache=False)
def _time_lanes(states, m: int, table, width: float, height: float, buf, out, cyc) -> int:
    """Play the first m states in batches of G (lane g of batch b: state g * (m // G) + b, so each
    lane plays consecutive states), adding counter ticks to cyc (STEPS, then the whole tick).
    Returns the index of the first state whose result differs from ``out``'s, or -1."""
    U, E, R, D, rng, S, CI, CHG = buf
    G = U.shape[2]
    nb = m // G
    bad = -1
    for b in range(nb):
        for g in range(G):
            _to_lane(states, g * nb + b, buf, g)
        t0 = _cycles()
        tick_lanes(U, E, R, D, rng, table, width, height, S, CI, CHG, cyc)
        cyc[5] += _cycles() - t0
        for g in range(G):
            if bad < 0 and _lane_differs(buf, g, out, g * nb + b):
                bad = g * nb + b
    return bad


def measure(games: int = GAMES, lanes: tuple[int, ...] = LANES, passes: int = PASSES, latency: int = 2) -> dict:
    """Counter ticks per game-tick of rules.tick (states in game order) and of tick_lanes with each
    lane count, on the ticks of ``games`` duel games: the least of ``passes`` interleaved passes,
    figure by figure. Raises if tick_lanes's results differ from rules.tick's."""
    game = game_of(GameSettings("3v3", latency=latency))
    sc, table = game.sc, game.table
    n_units = int(sc[SC_N_BLUE]) + int(sc[SC_N_RED])
    states = tick_states(games * 400, n_units)
    m, games = capture(0, 0, games, game, script_index("random"), script_index("attack_closest"), states)
    if np.any(states[0][:m, :, TYPE] != 0.0):
        raise ValueError("tick_lanes plays marines (unit type 0) only")
    w, h = sc[SC_WIDTH], sc[SC_HEIGHT]
    out = tick_states(m, n_units)
    bufs = {g: lane_buffers(n_units, g) for g in lanes}
    scalar, lane_runs = [], {g: [] for g in lanes}
    for _ in range(passes):
        cyc, walk_cyc = np.zeros(6, np.uint64), np.zeros(2, np.uint64)
        _time(states, m, table, w, h, 1, False, cyc, walk_cyc, out)  # rules.tick, as played
        scalar.append(cyc[5] / m)
        for g in lanes:
            cyc = np.zeros(6, np.uint64)
            bad = _time_lanes(states, m, table, w, h, bufs[g], out, cyc)
            if bad >= 0:
                raise AssertionError(f"tick_lanes ({g} lanes) differs from rules.tick at captured state {bad}")
            played = (m // g) * g
            lane_runs[g].append({"tick": cyc[5] / played, **{s: cyc[i] / played for i, s in enumerate(STEPS)}})
    rows = {g: {k: float(min(r[k] for r in rs)) for k in rs[0]} for g, rs in lane_runs.items()}
    return {"states": m, "games": games, "latency": latency, "scalar": float(min(scalar)), "lanes": rows}


def main(games: int = GAMES) -> None:
    if not X86_64:
        print(f"benchmarks.lanes reads the x86-64 time-stamp counter; this is {platform.machine()}: skipped")
        return
    r = measure(games)
    print(f"3v3 random (blue) vs attack_closest (red), latency {r['latency']}, seed 0, {r['games']} games: "
          f"{r['states']} ticks ({r['states'] / r['games']:.1f} a game, every frame)")
    print("cycle-counter ticks per game-tick (x86: the time-stamp counter, a constant rate), least of "
          f"{PASSES} passes")
    print(f"  {'rules.tick, one game at a time, in game order':48s} {r['scalar']:7.0f}")
    print(f"  {'tick_lanes':48s} {'tick':>7s}" + "".join(f" {s:>9s}" for s in STEPS) + "  vs rules.tick")
    for g, v in r["lanes"].items():
        print(f"  {f'  {g} games side by side':48s} {v['tick']:7.0f}" + "".join(f" {v[s]:9.0f}" for s in STEPS)
              + f"  {v['tick'] / r['scalar']:.2f}x the cost")


if __name__ == "__main__":
    main()
