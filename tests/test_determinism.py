"""Same seed, same games: a game's result depends only on (seed, game index), not on the batch,
the chunking or the number of worker processes that played it."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from starcraft_rl.config import DuelConfig
from starcraft_rl.run.duel import duel_results, run_duel
from starcraft_rl.sim.game import play_scripted_games
from starcraft_rl.sim.scenarios import make_scenario, scenario_array
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.units import unit_table

TABLE = unit_table()
PAIRS = [("focus_fire", "focus_fire"), ("builtin", "random"), ("kiter", "attack_weakest")]


def play(seed: int, games, scenario: str = "3v3", blue: str = "focus_fire", red: str = "focus_fire"):
    sc = scenario_array(make_scenario(scenario))
    games = np.asarray(games, dtype=np.int64)
    return play_scripted_games(seed, games, sc, TABLE, script_index(blue), script_index(red), 2400)


@pytest.mark.parametrize(("blue", "red"), PAIRS)
def test_the_same_seed_gives_the_same_results(blue, red):
    first = play(3, range(500), "6v6", blue, red)
    assert np.array_equal(first, play(3, range(500), "6v6", blue, red))
    assert not np.array_equal(first, play(4, range(500), "6v6", blue, red))


@pytest.mark.parametrize(("blue", "red"), PAIRS)
def test_a_game_is_the_same_alone_or_in_a_batch_of_1000(blue, red):
    batch = play(0, range(1000), "3v3", blue, red)
    for k in (0, 1, 137, 999):
        assert np.array_equal(play(0, [k], "3v3", blue, red)[0], batch[k])
    # in any order, and beside other games
    shuffled = np.random.default_rng(0).permutation(1000)
    assert np.array_equal(play(0, shuffled, "3v3", blue, red), batch[shuffled])


def test_two_workers_give_the_same_results_as_one():
    cfg = DuelConfig(scenario="3v3", blue="builtin", red="random", games=3000, seed=9, progress=False)
    one, _ = duel_results(cfg)
    two, _ = duel_results(dataclasses.replace(cfg, workers=2))
    assert np.array_equal(one, two)
    assert np.array_equal(one, play(9, range(3000), "3v3", "builtin", "random"))


def test_the_duel_summary_does_not_depend_on_the_workers():
    cfg = DuelConfig(scenario="5v6", blue="kiter", red="focus_fire", games=1200, seed=2, progress=False)
    one = run_duel(cfg)
    two = run_duel(dataclasses.replace(cfg, workers=2))
    one.pop("games_per_second"), two.pop("games_per_second")
    assert one == two
