"""The PettingZoo and Gymnasium environments (issue 7): PettingZoo's own API and seeding tests, random
agents through hundreds of games, training's games and rewards for the same decisions, the end-of-game
reward rule, determinism."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("pettingzoo")
pytest.importorskip("gymnasium")

from gymnasium.utils.env_checker import check_env
from pettingzoo.test import parallel_api_test, parallel_seed_test

from starcraft_rl.agent.controller import play_agent_game
from starcraft_rl.agent.layout import input_size
from starcraft_rl.agent.sensing import sense_dense
from starcraft_rl.config import AgentConfig
from starcraft_rl.envs import gym_env, parallel_env
from starcraft_rl.learn.exploration import POLICY_GREEDY
from starcraft_rl.learn.qnet import ATTACK_NET, EVADE_NET, Weights, init_weights
from starcraft_rl.learn.transitions import new_store
from starcraft_rl.sim.battle import ALIVE, N_RESULTS, R_OUTCOME


def random_actions(env, obs, rng) -> dict[str, int]:
    return {a: int(rng.choice(np.flatnonzero(obs[a]["action_mask"]))) for a in env.agents}


def test_pettingzoo_parallel_api():
    parallel_api_test(parallel_env("3v3"), num_cycles=1000)
    parallel_api_test(parallel_env("2v3", opponent="kiter", decision_interval=6), num_cycles=1000)


def test_pettingzoo_seeding():
    parallel_seed_test(lambda: parallel_env("3v3", opponent="random"), num_cycles=200)


def test_spaces_follow_the_documented_layout():
    env = parallel_env("3v3")
    assert env.possible_agents == ["marine_0", "marine_1", "marine_2"]
    space = env.observation_space("marine_0")
    assert space["observation"].shape == (7, input_size(9, 6)) == (7, 747)
    assert space["action_mask"].shape == (7,)
    assert env.action_space("marine_1").n == 7
    obs, infos = env.reset(seed=0)
    for a in env.agents:
        assert obs[a] in space
        assert obs[a]["action_mask"].tolist() == [1, 1, 1, 1, 0, 0, 0]  # evade, 3 enemies, 3 empty slots
        assert not obs[a]["observation"][4:].any()
    assert not all(info["busy"] for info in infos.values())  # reset stops at the first decision
    assert env.state() in env.state_space
    assert parallel_env("12v12").action_space("marine_0").n == 13  # max_units grows to fit by default
    with pytest.raises(ValueError, match="max_units"):
        parallel_env("3v8", agent_config=AgentConfig(max_units=6))


def test_observation_rows_are_the_paper_inputs():
    env = parallel_env("3v3", opponent="attack_closest")
    obs, _ = env.reset(seed=4)
    rng = np.random.default_rng(0)
    for _ in range(8):
        obs, *_ = env.step(random_actions(env, obs, rng))
    u, ap, n_b, table, diag = env._b.u, env._ap, 3, env._setup.game.table, env._setup.diag
    for a in env.agents:
        i = env._index[a]
        want = sense_dense(u, i, -1, -1, table, ap, 3, 3, diag)
        np.testing.assert_array_equal(obs[a]["observation"][0], want.astype(np.float32))
        for k in range(3):
            row = obs[a]["observation"][1 + k]
            if u[n_b + k, ALIVE] == 1.0:
                prev = int(env._ag.prev_target[i])
                want = sense_dense(u, i, n_b + k, prev, table, ap, 3, 3, diag)
                np.testing.assert_array_equal(row, want.astype(np.float32))
            else:
                assert not row.any() and obs[a]["action_mask"][1 + k] == 0


def test_random_agents_through_hundreds_of_games():
    rng = np.random.default_rng(1)
    for scenario, opponent, interval, games in [("3v3", "focus_fire", None, 250), ("6v6", "builtin", None, 30),
                                                 ("4v3", "random", 12, 30)]:
        env = parallel_env(scenario, opponent=opponent, seed=7, decision_interval=interval)
        space = env.observation_space("marine_0")
        outcomes = set()
        for _ in range(games):
            obs, infos = env.reset()
            left = set(env.agents)
            frame = env.frame
            for _ in range(10_000):
                obs, rewards, terms, truncs, infos = env.step(random_actions(env, obs, rng))
                assert set(obs) == set(rewards) == set(terms) == set(infos) == left
                assert all(math.isfinite(r) for r in rewards.values())
                assert all(o in space for o in obs.values())
                assert env.frame > frame
                if interval:
                    assert env.frame - frame == interval or not env.agents
                frame = env.frame
                assert set(env.agents) == {a for a in left if not (terms[a] or truncs[a])}
                assert set(env.agents) <= left  # the agent set only shrinks, and only as units die
                for a in set(left) - set(env.agents):
                    assert terms[a] or truncs[a]
                    assert env._b.u[env._index[a], ALIVE] == 0.0 or not env.agents  # dead, or the game is over
                left = set(env.agents)
                if not env.agents:
                    outcomes.add(next(iter(infos.values()))["outcome"])
                    break
                # in action-completion steps someone always decides
                assert interval or not all(infos[a]["busy"] for a in env.agents)
            else:
                pytest.fail("an episode did not end")
            assert env.frame <= env.time_limit
        assert outcomes <= {-1, 0, 1}


def test_same_seed_same_trajectory():
    def trajectory(env, episodes: int, seed: int | None = 3):
        rng = np.random.default_rng(5)
        out = []
        for e in range(episodes):
            obs, _ = env.reset(seed=seed if e == 0 else None)
            while env.agents:
                acts = random_actions(env, obs, rng)
                obs, rewards, *_ = env.step(acts)
                out.append((env.frame, sorted(acts.items()), sorted(rewards.items()),
                            sum(float(o["observation"].sum()) for o in obs.values())))
        return out

    first = trajectory(parallel_env("3v3", opponent="random"), 3)
    assert first == trajectory(parallel_env("3v3", opponent="random"), 3)
    assert first != trajectory(parallel_env("3v3", opponent="random"), 3, seed=4)
    env = parallel_env("3v3", opponent="random", seed=3)  # the constructor's seed, episodes 0, 1, 2
    assert first == trajectory(env, 3, seed=None)
    env.reset(options={"game": 2})
    assert env.game == 2


def greedy_actions(obs, infos, agents, w) -> dict[str, int]:
    """The networks' greedy choice on the env's observation rows, for the agents that must decide."""
    w1, b1, w2, b2 = w
    acts = {}
    for a in agents:
        if infos[a]["busy"]:
            continue
        x = obs[a]["observation"].astype(np.float64)
        q = [float(w2[EVADE_NET] @ np.tanh(b1[EVADE_NET] + x[0] @ w1[EVADE_NET]) + b2[EVADE_NET])]
        for k in range(1, x.shape[0]):
            h = np.tanh(b1[ATTACK_NET] + x[k] @ w1[ATTACK_NET])
            q.append(float(w2[ATTACK_NET] @ h + b2[ATTACK_NET]) if obs[a]["action_mask"][k] else -np.inf)
        acts[a] = int(np.argmax(q))
    return acts


@pytest.mark.parametrize("end_reward", ["all", "living"])
@pytest.mark.parametrize("scenario", ["1v1", "1v2", "1v3"])
def test_the_same_decisions_play_trainings_game_and_pay_its_rewards(scenario, end_reward):
    """A greedy network policy in the env gives training's game (agent/controller.py
    play_agent_game): the result, the decisions, and step for step the reward of each stored
    transition, bit for bit. With one learning unit: where several decide in the same frame,
    training lets each see the orders its allies have just given, the parallel env shows them all
    the frame before anyone acts."""
    w = Weights(*init_weights(input_size(9, 6), 50, seed=2, output_scale=1.0))
    agent = AgentConfig(end_reward=end_reward)
    for game in range(6):
        env = parallel_env(scenario, opponent="focus_fire", seed=11, agent_config=agent)
        obs, infos = env.reset(options={"game": game})
        decisions, paid = 0, []
        while env.agents:
            acts = greedy_actions(obs, infos, env.agents, w)
            decisions += len(acts)
            obs, rewards, _, _, infos = env.step(acts)
            paid.append(rewards["marine_0"])

        result = np.zeros(N_RESULTS)
        store, n_dec, total = play_agent_game(11, game, env._setup, w, new_store(64, 4096), POLICY_GREEDY, 1.0,
                                              True, result, None)
        np.testing.assert_array_equal(result, env._result)
        assert n_dec == decisions == store.cnt[0] == len(paid)
        assert paid == store.R[: store.cnt[0]].tolist()  # one transition closes in each step
        assert math.isclose(total, sum(paid), abs_tol=1e-9)


def test_end_reward_living_pays_only_the_units_alive_at_the_end():
    """The same 3v3 episodes under end_reward=all and =living differ only in the last step, and
    only for agents that decided and are dead at the end (long steps, so that some are)."""
    w = Weights(*init_weights(input_size(9, 6), 50, seed=3, output_scale=1.0))
    envs = {rule: parallel_env("3v3", opponent="builtin", seed=5, decision_interval=50,
                               agent_config=AgentConfig(end_reward=rule)) for rule in ("all", "living")}
    differed = 0
    for game in range(12):
        steps = {}
        for rule, env in envs.items():
            obs, infos = env.reset(options={"game": game})
            steps[rule] = []
            while env.agents:
                obs, rewards, _, _, infos = env.step(greedy_actions(obs, infos, env.agents, w))
                steps[rule].append(rewards)
        assert len(steps["all"]) == len(steps["living"])
        assert steps["all"][:-1] == steps["living"][:-1]
        env = envs["living"]
        bonus = env._ap.loss_reward if env._result[R_OUTCOME] < 0.5 else env._ap.win_reward
        for a, r in steps["all"][-1].items():
            i = env._index[a]
            lived = env._b.u[i, ALIVE] == 1.0
            want = r if lived else r - bonus * env._ap.reward_scale
            assert math.isclose(steps["living"][-1][a], want, abs_tol=1e-12)
            differed += not lived
    assert differed > 0  # the case the rule is about happened


def test_decision_interval_steps_every_agent():
    env = parallel_env("3v3", decision_interval=8, opponent="attack_weakest")
    obs, infos = env.reset(seed=0)
    rng = np.random.default_rng(2)
    start = env.frame
    obs, _, _, _, infos = env.step(random_actions(env, obs, rng))
    assert env.frame == start + 8
    assert not any(info["busy"] for info in infos.values())  # the fight has begun: no one is in phase one


def test_masked_actions_evade_and_missing_actions_fail():
    env = parallel_env("3v3")
    _, infos = env.reset(seed=0)
    ready = [a for a in env.agents if not infos[a]["busy"]]
    acts = {a: 6 for a in env.agents}  # enemy slot 5 does not exist in 3v3
    _, _, _, _, infos = env.step(acts)
    assert all(infos[a]["invalid_action"] for a in ready)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="must act"):
        env.step({})


def test_time_limit_truncates_with_the_loss_reward():
    env = parallel_env("3v3", opponent="kiter", time_limit=30, phase_one="agent")
    env.reset(seed=0)
    while env.agents:
        _, rewards, terms, truncs, infos = env.step({a: 0 for a in env.agents})  # everyone evades
    assert all(truncs.values()) and not any(terms.values())
    assert env.frame == 30 and next(iter(infos.values()))["outcome"] == 0
    # nobody was within reach in 30 frames, so the last step pays the loss (or draw) reward alone
    assert all(r == env._ap.loss_reward * env._ap.reward_scale for r in rewards.values())


def test_gym_wrapper_controls_the_blue_side():
    env = gym_env("3v3", opponent="focus_fire")
    check_env(env, skip_render_check=True)
    obs, info = env.reset(seed=1)
    rng = np.random.default_rng(3)
    for _ in range(20):
        done = False
        while not done:
            action = [int(rng.choice(np.flatnonzero(m))) for m in obs["action_mask"]]
            obs, reward, terminated, truncated, info = env.step(action)
            assert obs in env.observation_space and math.isfinite(reward)
            assert math.isclose(reward, info["rewards"].sum())
            done = terminated or truncated
        assert info["outcome"] in (-1, 0, 1)
        obs, info = env.reset()


# --- TorchRL (issue 27): the environment as TorchRL's PettingZoo wrapper takes it ----------------------
def _torchrl_rollout(seed: int, steps: int = 400):
    torch = pytest.importorskip("torch")
    pytest.importorskip("torchrl")
    from torchrl.envs.libs.pettingzoo import PettingZooWrapper

    torch.manual_seed(seed)
    # use_mask: a dead marine stays in the group, masked; done_on_any=False: the episode ends with
    # the game, not with the first death
    env = PettingZooWrapper(parallel_env(scenario="3v3", opponent="builtin", seed=seed), use_mask=True,
                            done_on_any=False, categorical_actions=True, seed=seed)
    return env, env.rollout(steps, break_when_any_done=True)


def test_the_env_rolls_out_through_torchrls_pettingzoo_wrapper():
    env, ro = _torchrl_rollout(3)
    assert env.group_map == {"marine": ["marine_0", "marine_1", "marine_2"]}
    n = ro.batch_size[0]
    nxt = ro["next", "marine"]
    done = ro["next", "done"].squeeze(-1)
    assert done[-1] and not done[:-1].any()  # one episode: the game's end, not the first death
    # the wrapper writes the infos of the agents in the step's dicts: those alive going into it
    present = ro["marine", "mask"][-1]
    over = nxt["info", "over"].bool()
    assert present.any() and over[-1][present].all() and not over[:-1].any()
    outcome = nxt["info", "outcome"]
    assert int(outcome[-1][present][0]) in (-1, 0, 1) and not outcome[:-1].any()
    assert (outcome[-1][present] == outcome[-1][present][0]).all()
    mask = nxt["mask"]
    assert mask.shape == (n, 3) and mask[0].all()
    assert (mask[1:] <= mask[:-1]).all()  # a marine that left the game stays masked
    obs = nxt["observation", "observation"]
    assert obs.shape == (n, 3, 7, input_size(9, 6)) and nxt["action_mask"].shape == (n, 3, 7)


def test_torchrl_rollouts_of_one_seed_are_the_same():
    _, a = _torchrl_rollout(5)
    _, b = _torchrl_rollout(5)
    assert a.batch_size == b.batch_size
    assert (a == b).all()
