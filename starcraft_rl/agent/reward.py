"""The reward (Sec. III-D): per frame R = damage done - damage received + 60 kills (eq. 5), summed
over an action with the short-term memory decay (STMR), and the dead-unit and end-of-game rules.

STMR: at the end of an action, r_t = sum_i R_i kappa^(f - i) over the action's frames. We apply
kappa once per frame (the paper's "when time passes ... decreases by a decaying factor"; the frame
is the game's unit of time), incrementally: m <- kappa m + R_frame, so r_t = m at the action's end.
Kills count for the unit whose bullet killed (eq. 5 per unit). A unit that dies receives the mean
of its living allies' running rewards at that moment (Sec. III-D2; ``dead_reward=own`` keeps its
own), as a terminal transition; at the game's end the last transition of every unit that decided
and is alive at the end (``end_reward=living``, the default; ``all``: dead or alive) also gets the
win, loss or timeout reward.

The paper, Sec. III-D2: "it is not correct nor fair to just give a negative reward (we did not
achieve good results by punishing dead units). Consequently, the reward of a dead unit during the
game is the average reward of all living units in the next state." So a unit that died keeps the
dead-unit reward as its last, terminal reward, and the win/loss reward goes to the living only.
"In the next state" is read at the frame of the death: the dead unit's transition ends there, and
with action-completion steps (Sec. III-C) each living ally reaches its own next state at its own
frame, so there is no one later frame that is everyone's next state; an environment must also pay a
dead agent in the step in which it dies. All rewards are multiplied by ``reward_scale`` when paid. Where and when each rule is
applied, for training and the environments alike: agent/controller.py.
"""

from __future__ import annotations

from numba import njit

from starcraft_rl.sim.battle import ALIVE, DEALT, KILLS, RECEIVED
from starcraft_rl.sim.jit import inline_kernel, kernel


@inline_kernel
def frame_reward(ev, i: int, ap) -> float:
    """eq. 5 for unit i in the frame just played."""
    return ev[i, DEALT] - ev[i, RECEIVED] + ap.kill_reward * ev[i, KILLS]


@inline_kernel
def stmr_step(memory: float, r_frame: float, ap) -> float:
    """One frame of the short-term memory reward: kappa * memory + R."""
    return ap.stmr_decay * memory + r_frame


@kernel
def dead_unit_reward(memory, open_mask, alive_mask, i: int, use_mean: bool) -> float:
    """Reward of unit i, which died this frame (Sec. III-D2): the mean running reward of the living
    allies with an action under way, or its own if none (or if ``use_mean`` is off)."""
    if use_mean:
        s, c = 0.0, 0
        for a in range(memory.shape[0]):
            if alive_mask[a] and open_mask[a]:
                s += memory[a]
                c += 1
        if c > 0:
            return s / c
    return memory[i]


def stmr(rewards, kappa: float = 0.8) -> float:
    """r_t = sum_i R_i kappa^(f - i) for per-frame rewards R_0..R_f (a reference for tests)."""
    f = len(rewards) - 1
    return float(sum(r * kappa ** (f - i) for i, r in enumerate(rewards)))


@njit(cache=True, inline="always")
def end_reward_due(u, ev, i: int, decided: bool, ap) -> bool:
    """Whether blue unit i gets the end-of-game reward (``agent.end_reward``): ``all``, if it decided
    in this game; ``living``, if it also is alive at the end (a unit killed in the last frame was
    paid the dead-unit reward, like any other dead unit)."""
    return decided and (ap.end_reward_all or u[i, ALIVE] == 1.0)
