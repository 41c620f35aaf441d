"""The agent's controller (agent/controller.py): the end-of-game reward rule as training pays it."""

from __future__ import annotations

import numpy as np
import pytest

from starcraft_rl.agent.controller import make_setup, play_agent_game
from starcraft_rl.agent.params import agent_params
from starcraft_rl.config import AgentConfig
from starcraft_rl.learn.exploration import POLICY_BOLTZMANN
from starcraft_rl.learn.qnet import (
    ATTACK_NET,
    EVADE_NET,
    Weights,
    init_weights,
    output_from_pre,
    outputs_together,
)
from starcraft_rl.learn.transitions import new_store
from starcraft_rl.sim.battle import ALIVE, N_RESULTS, R_FRAMES, R_OUTCOME, R_TIMEOUT
from starcraft_rl.sim.game import new_record
from starcraft_rl.sim.scenarios import make_scenario, scenario_array
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.settings import Game
from starcraft_rl.sim.units import unit_table


def test_end_reward_living_leaves_out_every_dead_unit():
    """The same training games under end_reward=all and =living: the same play and transitions;
    the rewards differ by the end-of-game reward exactly on the last transitions of the units dead
    at the end (the paper's rule, Sec. III-D2: a dead unit keeps the dead-unit reward), those killed
    in the last frame included."""
    scn = make_scenario("3v3")
    w = Weights(*init_weights(agent_params(AgentConfig()).input_size, 50, seed=4, output_scale=1.0))
    left_out = 0
    for game in range(10):
        runs = {}
        for rule in ("all", "living"):
            ap = agent_params(AgentConfig(end_reward=rule))
            setup = make_setup(Game(scenario_array(scn), unit_table(), 2400, 2), ap, script_index("builtin"))
            result, rec = np.zeros(N_RESULTS), new_record(2401, scn.n_units)
            store, _, paid = play_agent_game(1, game, setup, w, new_store(64, 4096), POLICY_BOLTZMANN, 0.5,
                                                     True, result, rec)
            runs[rule] = (store, result, rec, paid)
        (s_all, r_all, rec, paid_all), (s_liv, r_liv, _, paid_liv) = runs["all"], runs["living"]
        n = s_all.cnt[0]
        np.testing.assert_array_equal(r_all, r_liv)
        np.testing.assert_array_equal(s_all.T[:n], s_liv.T[:n])
        ap = agent_params(AgentConfig())
        bonus = (ap.win_reward if r_all[R_OUTCOME] > 0.5 else ap.loss_reward) * ap.reward_scale
        diff = s_all.R[:n] - s_liv.R[:n]
        end = int(r_all[R_FRAMES])
        dead = [i for i in range(scn.n_blue) if rec.battle[end, i, ALIVE] == 0.0]
        assert np.count_nonzero(diff) == len(dead)  # every blue unit decides in these games
        assert np.allclose(diff[diff != 0], bonus, atol=1e-12)
        assert np.isclose(paid_all - paid_liv, bonus * len(dead))
        left_out += len(dead)
    assert left_out > 0


def test_a_full_store_grows_mid_game_without_changing_anything():
    """advance cannot allocate: when the store is full it stops and play_agent_game grows it; the
    decisions and rewards are those of a store that never fills."""
    scn = make_scenario("6v6")
    ap = agent_params(AgentConfig())
    setup = make_setup(Game(scenario_array(scn), unit_table(), 2400, 0), ap, script_index("focus_fire"))
    w = Weights(*init_weights(ap.input_size, 50, seed=7, output_scale=1.0))
    runs = []
    for store in (new_store(2, ap.input_size), new_store(4096, 1 << 20)):
        for game in range(5):
            store, decisions, paid = play_agent_game(2, game, setup, w, store, POLICY_BOLTZMANN, 0.5, True,
                                                     np.zeros(N_RESULTS), None)
        runs.append((store, decisions, paid))
    (small, d1, p1), (big, d2, p2) = runs
    n, m = big.cnt
    assert small.T.shape[0] >= n > 2 and (d1, p1) == (d2, p2)
    np.testing.assert_array_equal(small.cnt, big.cnt)
    for name in ("T", "R"):
        np.testing.assert_array_equal(getattr(small, name)[:n], getattr(big, name)[:n])
    for name in ("P_idx", "P_val"):
        np.testing.assert_array_equal(getattr(small, name)[:m], getattr(big, name)[:m])


def test_a_timeout_pays_timeout_reward_and_a_dead_unit_no_end_reward():
    """Games stopped by a short time limit: every living unit's last transition gets exactly
    timeout_reward on top of the same game with timeout_reward = 0; no other reward changes, and a
    dead unit's transitions none."""
    scn = make_scenario("3v3")
    w = Weights(*init_weights(agent_params(AgentConfig()).input_size, 50, seed=4, output_scale=1.0))
    seen = 0
    for game in range(6):
        runs = {}
        for x in (0.0, -7.0):
            ap = agent_params(AgentConfig(timeout_reward=x))
            setup = make_setup(Game(scenario_array(scn), unit_table(), 150, 2), ap, script_index("builtin"))
            result, rec = np.zeros(N_RESULTS), new_record(151, scn.n_units)
            store, _, paid = play_agent_game(3, game, setup, w, new_store(64, 4096), POLICY_BOLTZMANN, 0.5,
                                             True, result, rec)
            runs[x] = (store, result, rec, paid)
        (s0, r0, rec, p0), (s7, r7, _, p7) = runs[0.0], runs[-7.0]
        np.testing.assert_array_equal(r0, r7)
        if r0[R_TIMEOUT] == 0.0:
            continue
        n = s0.cnt[0]
        diff = s7.R[:n] - s0.R[:n]
        living = [i for i in range(scn.n_blue) if rec.battle[150, i, ALIVE] == 1.0]
        assert np.count_nonzero(diff) == len(living) > 0
        assert np.allclose(diff[diff != 0], -7.0 / 60.0, atol=1e-12)
        assert np.isclose(p7 - p0, -7.0 / 60.0 * len(living))
        seen += 1
    assert seen > 0


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_outputs_together_are_each_networks_output_bit_for_bit(dtype):
    # outputs_together advances four sums at once; each must still be output_from_pre's sum, for
    # any number of rows (groups of four, and the rows past the last one) and any mix of networks
    rng = np.random.default_rng(3)
    h = 50
    w2 = rng.normal(size=(2, h)).astype(dtype)
    b2 = rng.normal(size=2).astype(dtype)
    for nc in range(1, 14):
        pre = rng.normal(size=(nc + 2, h)).astype(dtype)
        hb = np.zeros_like(pre)
        q = np.full(nc + 2, 7.0)
        nets = rng.integers(0, 2, nc + 2) if nc % 2 else np.array([EVADE_NET] + [ATTACK_NET] * (nc + 1))
        outputs_together(w2, b2, nets, pre, hb, nc, q)
        for k in range(nc):
            one = np.zeros(h, dtype)
            expected = output_from_pre(w2, b2, nets[k], pre[k], one)
            assert q[k] == expected
            np.testing.assert_array_equal(hb[k], one)
        assert (q[nc:] == 7.0).all()  # nothing written past the candidates
