"""The evader (agent/evader.py): the agent's controller deciding "evade" every time; it plays blue
in ``scrl duel`` only."""

from __future__ import annotations

import numpy as np

from starcraft_rl.agent.evader import evader_setup, play_evader_games
from starcraft_rl.config import DuelConfig
from starcraft_rl.learn.exploration import POLICY_EVADE, choose
from starcraft_rl.run.duel import duel_results
from starcraft_rl.sim.battle import R_OUTCOME, R_RED_ALIVE, R_RED_HP
from starcraft_rl.sim.rng import BLUE_STREAM, new_state
from starcraft_rl.sim.scenarios import make_scenario, scenario_array
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.settings import Game
from starcraft_rl.sim.units import unit_table

TABLE = unit_table()


def test_policy_evade_takes_candidate_zero_whatever_the_q_values_and_draws_no_dice():
    rng = new_state(0, 0, BLUE_STREAM)
    before = rng.copy()
    q = np.array([-5.0, 3.0, 9.0, 1.0])
    assert choose(q, 4, 1.0, POLICY_EVADE, rng, np.zeros(4)) == 0
    np.testing.assert_array_equal(rng, before)


def test_the_evader_never_fires_so_red_keeps_every_hit_point():
    # phase one (no enemy within 224 px) cannot shoot: weapon range ends 148 px from the centre;
    # from then on every decision is evade. So no red marine is ever hit.
    sc = scenario_array(make_scenario("3v3"))
    out = play_evader_games(0, np.arange(12, dtype=np.int64), evader_setup(Game(sc, TABLE, 2400, 0), script_index("attack_closest")))
    assert (out[:, R_RED_HP] == 3 * 40.0).all() and (out[:, R_RED_ALIVE] == 3).all()
    assert (out[:, R_OUTCOME] <= 0.0).all()


def test_a_duel_plays_the_evader_as_play_evader_games_on_any_number_of_workers():
    sc = scenario_array(make_scenario("3v3"))
    direct = play_evader_games(5, np.arange(10, dtype=np.int64),
                               evader_setup(Game(sc, TABLE, 600, DuelConfig().latency), script_index("builtin")))
    for workers in (1, 2):
        cfg = DuelConfig(blue="evader", red="builtin", games=10, seed=5, workers=workers, time_limit=600,
                         progress=False)
        np.testing.assert_array_equal(duel_results(cfg)[0], direct)
