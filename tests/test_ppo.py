"""algo=ppo (issue 27): parameter-shared PPO from TorchRL through our PettingZoo environment, in a
run folder with the other learners' guarantees: games.csv with the same columns, the same games for
the same seed, a Ctrl-C resumed to exactly the uninterrupted run, networks carried 3v3 -> 6v6, and
the loss averaged over the samples that are decisions (learn/ppo.py), checked against TorchRL's own."""

from __future__ import annotations

import dataclasses
import os
import signal
import subprocess
import sys

import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("torchrl")

from starcraft_rl.config import LearnerConfig, TrainConfig, UsageError
from starcraft_rl.learn import ppo
from starcraft_rl.run import checkpoint
from starcraft_rl.run.folder import COLUMNS, HEADER
from starcraft_rl.run.train import TrainingInterrupted, train

# TorchRL warns on every PettingZoo version but the one it was tested with (1.24.3); ours passes
# PettingZoo's API tests and TorchRL's rollouts
pytestmark = pytest.mark.filterwarnings("ignore:PettingZoo in TorchRL is tested:UserWarning")

ppo_algo = LearnerConfig(name="ppo", hidden=16, learning_rate=5e-4, discount=0.99, ppo_games_per_batch=4,
                         ppo_epochs=2, ppo_minibatches=2)


def cfg(**change) -> TrainConfig:
    base = TrainConfig(scenario="3v3", algo=ppo_algo, games=12, seed=3, opponent="builtin", checkpoint_every=8,
                       progress=False)
    return dataclasses.replace(base, **change)


def actor_params(run) -> dict:
    return checkpoint.load_ppo(run / checkpoint.POLICY_FILE)["actor"]


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    run = tmp_path_factory.mktemp("ppo") / "run"
    summary = train(cfg(), run)
    return run, summary


def test_a_tiny_ppo_run_writes_the_run_folder_of_every_learner(finished):
    run, summary = finished
    text = (run / "games.csv").read_text()
    assert text.startswith(HEADER)
    rows = [line.split(",") for line in text.splitlines()[1:]]
    assert [int(r[0]) for r in rows] == list(range(12)) and all(len(r) == len(COLUMNS) for r in rows)
    won, frames, decisions = (COLUMNS.index(c) for c in ("won", "frames", "decisions"))
    assert all(int(r[frames]) > 0 and int(r[decisions]) > 0 and r[won] in ("0", "1") for r in rows)
    assert summary["complete"] and summary["algo"] == "ppo" and summary["games"] == 12
    assert checkpoint.played(run / checkpoint.CHECKPOINT) == 12
    assert checkpoint.load_ppo(run / checkpoint.POLICY_FILE)["next_game"] == 12


def test_the_networks_learn_and_the_same_seed_gives_the_same_games(finished, tmp_path):
    run, _ = finished
    again = tmp_path / "again"
    train(cfg(), again)
    assert (again / "games.csv").read_bytes() == (run / "games.csv").read_bytes()
    a, b = actor_params(run), actor_params(again)
    assert all(torch.equal(a[k], b[k]) for k in a)
    other = tmp_path / "other"
    train(cfg(seed=4), other)
    assert (other / "games.csv").read_bytes() != (run / "games.csv").read_bytes()
    # three updates moved every parameter away from its initialisation (the games of seed 3's run
    # with games=3 are before the first update)
    first = tmp_path / "first"
    train(cfg(games=3), first)
    c = actor_params(first)
    assert all(not torch.equal(a[k], c[k]) for k in a)


def test_ctrl_c_in_a_batch_resumes_to_exactly_the_uninterrupted_run(finished, tmp_path, monkeypatch):
    from starcraft_rl.run.ppo import PPOTrainer

    play_one = PPOTrainer.play_one

    def interrupted_after_game_5(self, game):
        row = play_one(self, game)
        if game == 5:  # after the first update, in the second batch, before the checkpoint at 8
            os.kill(os.getpid(), signal.SIGINT)
        return row

    monkeypatch.setattr(PPOTrainer, "play_one", interrupted_after_game_5)
    with pytest.raises(TrainingInterrupted, match="stopped after game 6 of 12"):
        train(cfg(), tmp_path / "run")
    monkeypatch.undo()
    assert checkpoint.played(tmp_path / "run" / checkpoint.CHECKPOINT) == 6
    train(cfg(), tmp_path / "run")
    run, _ = finished
    assert (tmp_path / "run" / "games.csv").read_bytes() == (run / "games.csv").read_bytes()
    a, b = actor_params(run), actor_params(tmp_path / "run")
    assert all(torch.equal(a[k], b[k]) for k in a)


def test_a_run_stopped_inside_a_batch_and_extended_ends_as_one_long_run(finished, tmp_path):
    run = tmp_path / "run"
    train(cfg(games=6), run)  # its last batch, games 4-7, half played
    train(cfg(), run)
    straight, _ = finished
    assert (run / "games.csv").read_bytes() == (straight / "games.csv").read_bytes()
    a, b = actor_params(straight), actor_params(run)
    assert all(torch.equal(a[k], b[k]) for k in a)


def test_3v3_networks_start_a_6v6_run(finished, tmp_path):
    run, _ = finished
    six = tmp_path / "six"
    train(cfg(scenario="6v6", init=str(run), games=4), six)
    assert len((six / "games.csv").read_text().splitlines()) == 5
    # games=3 is before any update: the final networks are the 3v3 run's
    train(cfg(scenario="6v6", init=str(run), games=3), tmp_path / "three")
    a, b = actor_params(run), actor_params(tmp_path / "three")
    assert all(torch.equal(a[k], b[k]) for k in a)


def test_a_central_critic_does_not_carry_to_another_scenario(tmp_path):
    central = dataclasses.replace(ppo_algo, ppo_critic="central")
    train(cfg(algo=central, games=2), tmp_path / "three")
    with pytest.raises(checkpoint.CheckpointError, match="central critic fits one scenario"):
        train(cfg(algo=central, scenario="6v6", init=str(tmp_path / "three"), games=2), tmp_path / "six")


def test_commands_that_play_q_networks_refuse_a_ppo_run_in_one_line(finished):
    run, _ = finished
    with pytest.raises(checkpoint.CheckpointError, match="algo=ppo run") as e:
        checkpoint.final_networks(run)
    assert "\n" not in str(e.value)


@pytest.mark.parametrize(("key", "value"), [("ppo_critic", "global"), ("ppo_clip", 0.0), ("ppo_decision_interval", -1),
                                            ("precision", "float64"), ("ppo_games_per_batch", 0)])
def test_bad_ppo_settings_are_refused_naming_the_key(key, value):
    with pytest.raises(UsageError, match=f"algo.{key}="):
        dataclasses.replace(ppo_algo, **{key: value}).check()


# --- the loss: learn/ppo.py's masked means against TorchRL's own reduction ------------------------------
def _modules(seed: int, critic: str = "local"):
    from starcraft_rl.agent.layout import input_size

    torch.manual_seed(seed)
    return ppo.make_modules(3, 7, input_size(9, 6), dataclasses.replace(ppo_algo, ppo_critic=critic), 3)


def _batch(seed: int, games: int = 3, critic: str = "local"):
    from torchrl.envs.libs.pettingzoo import PettingZooWrapper
    from torchrl.envs.utils import ExplorationType, set_exploration_type

    from starcraft_rl.envs.parallel import MarineParallelEnv

    env = PettingZooWrapper(MarineParallelEnv("3v3", "builtin", seed, decision_interval=8), use_mask=True,
                            done_on_any=False, categorical_actions=True)
    modules = _modules(seed, critic)
    with torch.no_grad(), set_exploration_type(ExplorationType.RANDOM):
        episodes = [env.rollout(1000, modules.actor, auto_reset=False, tensordict=env.reset(options={"game": g}),
                                break_when_any_done=True) for g in range(games)]
    return modules, torch.cat(episodes, 0)


def test_gae_and_the_per_sample_losses_are_the_known_answers():
    from torchrl.objectives import ClipPPOLoss

    modules, data = _batch(1, games=1)
    loss = modules.loss
    ppo.estimate(modules, data)
    live = data.get(ppo.PRESENT)
    deciding = ppo.decisions(data)
    assert 0 < deciding.sum() < live.sum() < live.numel()  # dead units and phase one's busy steps are there
    # GAE by hand, unit by unit: delta = r + gamma V' (1 - terminated) - V, A = delta + gamma lambda (1 - done) A'
    g, lam = ppo_algo.discount, ppo_algo.ppo_lambda
    v = data.get((ppo.GROUP, "state_value")).squeeze(-1)
    v_next = data.get(("next", ppo.GROUP, "state_value")).squeeze(-1)
    r = data.get(("next", *ppo.REWARD)).squeeze(-1)
    term = data.get(("next", ppo.GROUP, "terminated")).squeeze(-1).float()
    done = data.get(("next", ppo.GROUP, "done")).squeeze(-1).float()
    want = torch.zeros_like(v)
    after = torch.zeros(v.shape[1])
    for t in reversed(range(v.shape[0])):
        after = r[t] + g * v_next[t] * (1 - term[t]) - v[t] + g * lam * (1 - done[t]) * after
        want[t] = after
    adv = data.get(ppo.ADVANTAGE).squeeze(-1)
    assert torch.allclose(adv[live], want[live], atol=1e-5)
    out = loss(data)
    # before any update the new policy is the old one: ratio 1, so the clipped objective is -A
    assert torch.allclose(out["loss_objective"], -adv, atol=1e-5)
    target = data.get((ppo.GROUP, "value_target")).squeeze(-1)
    huber = torch.nn.functional.smooth_l1_loss(v, target, reduction="none")
    assert torch.allclose(out["loss_critic"], ppo_algo.ppo_value_coeff * huber, atol=1e-6)
    # TorchRL's reduction="mean" is the plain mean of these entries: ours keeps the entries that count
    mean = ClipPPOLoss(modules.actor, modules.critic, clip_epsilon=ppo_algo.ppo_clip, entropy_coeff=ppo_algo.ppo_entropy,
                       critic_coeff=ppo_algo.ppo_value_coeff, loss_critic_type="smooth_l1", reduction="mean")
    mean.set_keys(action=(ppo.GROUP, "action"), sample_log_prob=(ppo.GROUP, "sample_log_prob"),
                  value=(ppo.GROUP, "state_value"), reward=ppo.REWARD, done=(ppo.GROUP, "done"),
                  terminated=(ppo.GROUP, "terminated"))
    assert torch.allclose(mean(data)["loss_objective"], out["loss_objective"].mean(), atol=1e-6)
    assert torch.allclose(ppo._masked_mean(out["loss_objective"], deciding), -adv[deciding].mean(), atol=1e-6)


def test_a_candidates_row_is_the_evade_row_but_for_its_candidate_blocks():
    # the premise of the attack network's first layer (learn/ppo.py CandidateScores), in real games
    from starcraft_rl.agent.layout import candidate_blocks

    # (a row the action mask forbids is zero: its score is never used)
    _, data = _batch(4, games=2)
    obs = data.get(ppo.OBSERVATION)
    allowed = data.get(ppo.ACTION_MASK) & data.get(ppo.PRESENT)[..., None]
    outside = torch.ones(obs.shape[-1], dtype=torch.bool)
    for b in candidate_blocks():
        outside[b] = False
    rows = obs[..., 1:, :][allowed[..., 1:]]  # every allowed attack's row, [rows, inputs]
    evade = obs[..., :1, :].expand_as(obs[..., 1:, :])[allowed[..., 1:]]
    assert rows.shape[0] > 100 and rows[:, ~outside].any()
    assert torch.equal(rows[:, outside], evade[:, outside])


def test_the_attack_network_is_the_mlp_on_every_row():
    modules = _modules(5)
    scores = modules.actor.module[0].module  # CandidateScores
    obs = torch.rand(4, 3, 7, scores.attack_in.in_features)
    obs[..., 1:, :] = obs[..., :1, :]  # candidates differ from the evade row only in their blocks
    for b in scores.blocks:  # (where the evade row's entries are not zero either: its shared scalar there)
        obs[..., 1:, b] = torch.rand(4, 3, 6, b.stop - b.start)
    mask = torch.ones(4, 3, 7, dtype=torch.bool)
    # by hand: the whole first layer on each candidate's row, then the rest of the network
    hidden = torch.tanh(obs[..., 1:4, :] @ scores.attack_in.weight.T + scores.attack_in.bias)
    want = scores.attack(hidden.transpose(-3, -2)).squeeze(-1).transpose(-1, -2)
    evade = scores.evade(obs[..., 0, :]).squeeze(-1)
    # from the rows, and from the batched environment's compact observation
    from starcraft_rl.envs.batched import compact

    packed = compact(obs, 3, scores.blocks)
    assert packed.shape == (4, 3, 747 + 3 * 86)
    for given in (obs, packed):
        logits, _ = scores(given, mask)
        assert torch.allclose(logits[..., 1:4], want, atol=1e-5) and not logits[..., 4:].any()
        assert torch.allclose(logits[..., 0], evade)
    critic = modules.critic.module
    assert torch.equal(critic(packed), critic(obs))


def test_masked_samples_play_no_part_in_the_update():
    # (the local critic's: a dead unit's entries are left out of the samples. A central critic reads a
    # dead unit's observation, zero in the environment, as part of the others' state, so not there.)
    grads = []
    for noise in (0.0, 1e3):
        m, d = _batch(2)
        dead = ~d.get(ppo.PRESENT)
        assert dead.any()
        obs = d.get(ppo.OBSERVATION)
        # an absurd input where the unit is dead: if it reached the loss, the gradient would change
        d.set(ppo.OBSERVATION, obs + noise * dead[..., None, None])
        opt = torch.optim.SGD(m.loss.parameters(), lr=0.0)
        ppo.update(m, opt, d, dataclasses.replace(ppo_algo, ppo_epochs=1, ppo_minibatches=1), torch.Generator().manual_seed(0))
        grads.append([p.grad.clone() for p in m.actor.parameters()])
    assert all(torch.allclose(a, b, atol=1e-6) for a, b in zip(*grads))


# --- the batched environment plays exactly the games TorchRL's PettingZoo wrapper plays ----------------
def _wrapper_game(seed: int, game: int, modules):
    from torchrl.envs.libs.pettingzoo import PettingZooWrapper

    from starcraft_rl.envs.parallel import MarineParallelEnv
    from starcraft_rl.run.ppo import PPO_STREAM, torch_seed

    env = PettingZooWrapper(MarineParallelEnv("3v3", "builtin", seed, decision_interval=8), use_mask=True,
                            done_on_any=False, categorical_actions=True)
    sampler = ppo.GameSampler(modules.actor)
    sampler.reset([torch_seed(seed, game, PPO_STREAM)])
    with torch.no_grad():
        return env.rollout(1000, sampler, auto_reset=False, tensordict=env.reset(options={"game": game}),
                           break_when_any_done=True)


def _batched_games(seed: int, games: list[int], modules, slots: int = 4):
    from starcraft_rl.envs.batched import MarineBatchEnv
    from starcraft_rl.envs.parallel import MarineParallelEnv
    from starcraft_rl.run.ppo import PPO_STREAM, torch_seed

    env = MarineBatchEnv(lambda: MarineParallelEnv("3v3", "builtin", seed, decision_interval=8), slots)
    env.next_games = games
    sampler = ppo.GameSampler(modules.actor)
    sampler.reset([torch_seed(seed, g, PPO_STREAM) for g in games] + [0] * (slots - len(games)))
    with torch.no_grad():
        return env, env.rollout(1000, sampler, auto_reset=False, tensordict=env.reset(), break_when_any_done=True)


KEYS = (ppo.OBSERVATION, ppo.ACTION_MASK, ppo.PRESENT, ppo.BUSY, (ppo.GROUP, "action"), (ppo.GROUP, "sample_log_prob"),
        ("next", *ppo.OBSERVATION), ("next", *ppo.PRESENT), ("next", *ppo.BUSY), ("next", *ppo.REWARD),
        ("next", ppo.GROUP, "terminated"), ("next", ppo.GROUP, "truncated"), ("next", ppo.GROUP, "done"))


def _same_rows(alone, key):
    """The wrapper's value of ``key``, an observation compacted as the batched environment's (its rows
    past the scenario's 3 enemies checked zero)."""
    from starcraft_rl.agent.layout import candidate_blocks
    from starcraft_rl.envs.batched import compact

    a = alone.get(key)
    if key[-1] == "observation":
        assert not a[..., 4:, :].any(), key
        a = compact(a, 3, candidate_blocks())
    return a


def test_the_batched_environment_plays_the_wrappers_games_whatever_shares_its_steps():
    modules = _modules(0)
    env, batched = _batched_games(7, [20, 21, 22], modules)
    assert batched.get(ppo.OBSERVATION).shape[-1] == 747 + 3 * 86
    for slot, game in enumerate((20, 21, 22)):
        alone = _wrapper_game(7, game, modules)
        t = alone.batch_size[0]
        for key in KEYS:
            a, b = _same_rows(alone, key), batched.get(key)[:t, slot]
            # the scores of a float32 product of another shape may round otherwise in the last bits
            assert torch.equal(a, b) if key != (ppo.GROUP, "sample_log_prob") else torch.allclose(a, b, atol=1e-5), (game, key)
        # after its end a game's units are out of the steps: masked, done
        assert not batched.get(("next", *ppo.PRESENT))[t - 1:, slot].any()
        assert batched.get(("next", ppo.GROUP, "done"))[t - 1:, slot].all()
        assert env.games[slot].over and env.games[slot].game == game
    assert not batched.get(ppo.PRESENT)[:, 3].any()  # the slot without a game
    # game 22 in another slot, beside other games: the same episode
    _, again = _batched_games(7, [22], modules, slots=2)
    t = _wrapper_game(7, 22, modules).batch_size[0]
    for key in KEYS:
        a, b = again.get(key)[:t, 0], batched.get(key)[:t, 2]
        assert torch.equal(a, b) if key != (ppo.GROUP, "sample_log_prob") else torch.allclose(a, b, atol=1e-5), key


def test_scrl_train_algo_ppo_runs_from_the_command_line(tmp_path):
    result = subprocess.run([sys.executable, "-m", "starcraft_rl.cli", "train", "algo=ppo", "scenario=3v3", "games=4",
                             "algo.ppo_games_per_batch=2", "progress=false", f"runs={tmp_path / 'runs'}"],
                            cwd=tmp_path, capture_output=True, text=True, timeout=900, check=False)
    assert result.returncode == 0, result.stderr
    run = tmp_path / "runs" / "3v3_ppo" / "seed0"
    assert len((run / "games.csv").read_text().splitlines()) == 5 and (run / checkpoint.POLICY_FILE).is_file()
    bad = subprocess.run([sys.executable, "-m", "starcraft_rl.cli", "train", "algo=ppo", "algo.ppo_critic=global",
                          f"runs={tmp_path / 'bad'}"], cwd=tmp_path, capture_output=True, text=True, timeout=300, check=False)
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1 and "ppo_critic" in bad.stderr
    assert not (tmp_path / "bad").exists()


def test_a_central_critic_gives_each_unit_its_own_value():
    from starcraft_rl.agent.layout import input_size

    torch.manual_seed(0)
    central = dataclasses.replace(ppo_algo, ppo_critic="central")
    modules = ppo.make_modules(3, 7, input_size(9, 6), central, 3)
    obs = torch.rand(5, 3, 7, input_size(9, 6))
    from tensordict import TensorDict

    value = modules.critic(TensorDict({ppo.OBSERVATION: obs}, batch_size=[5])).get((ppo.GROUP, "state_value"))
    assert value.shape == (5, 3, 1) and not torch.allclose(value[:, 0], value[:, 1])


def test_a_game_over_at_its_reset_still_ends_its_units_in_the_batched_environment():
    from starcraft_rl.envs.batched import MarineBatchEnv
    from starcraft_rl.envs.parallel import MarineParallelEnv

    # a time limit shorter than the opening walk: the game is over before anyone decides
    env = MarineBatchEnv(lambda: MarineParallelEnv("3v3", "builtin", 0, decision_interval=8, time_limit=5), 2)
    env.next_games = [0]
    modules = _modules(0)
    sampler = ppo.GameSampler(modules.actor)
    sampler.reset([1, 2])
    with torch.no_grad():
        ro = env.rollout(10, sampler, auto_reset=False, tensordict=env.reset(), break_when_any_done=True)
    assert ro.batch_size[0] == 1 and bool(ro.get(("next", "done")).all())
    assert ro.get(ppo.PRESENT)[0, 0].all() and not ro.get(("next", *ppo.PRESENT)).any()
    assert ro.get(("next", ppo.GROUP, "done"))[0, 0].all()
