"""The learners (issue 4): kernels against torch autograd, known answers, determinism, checkpoints."""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd
import pytest
import torch

from starcraft_rl.run import checkpoint
from starcraft_rl.config import AgentConfig, LearnerConfig, TrainConfig
from starcraft_rl.learn.exploration import boltzmann, temperature
from starcraft_rl.learn.nfs import nfs_fit
from starcraft_rl.learn.qnet import init_weights, q_value, sgd_step, to_torch
from starcraft_rl.learn.sarsa import sarsa_update
from starcraft_rl.learn.transitions import T_GAME, T_NET, T_NEXT, T_NNZ, T_START, drop_games_before, new_store
from starcraft_rl.sim.rng import new_state
from starcraft_rl.run.train import Trainer, train


def _weights(d=40, h=6, seed=3):
    w1, b1, w2, b2 = init_weights(d, h, seed, 1.0, output_scale=1.0)
    return [np.ascontiguousarray(a) for a in (w1, b1, w2, b2)]


@pytest.mark.parametrize("net", [0, 1])
def test_kernel_gradient_step_matches_torch_autograd(net):
    w = _weights()
    idx = np.array([1, 4, 7, 20, 39])
    val = np.array([0.5, -1.0, 0.3, 2.0, 0.25])
    ref = to_torch(*w, net)
    x = torch.zeros(40, dtype=torch.float64)
    x[idx] = torch.tensor(val)
    q_ref = ref(x)
    (0.5 * (q_ref - 1.5) ** 2).backward()
    pre, h = np.zeros(6), np.zeros(6)
    q = sgd_step(*w, net, idx, val, 0, len(idx), 1.5, 0.1, pre, h)
    assert q == pytest.approx(q_ref.item(), abs=1e-12)
    with torch.no_grad():
        for p in ref.parameters():
            p -= 0.1 * p.grad
    stepped = to_torch(*w, net)
    for a, b in zip(ref.parameters(), stepped.parameters()):
        np.testing.assert_allclose(a.detach().numpy(), b.detach().numpy(), atol=1e-12)


def test_sparse_forward_matches_torch_dense():
    w = _weights()
    rng = np.random.default_rng(0)
    idx = np.sort(rng.choice(40, 12, replace=False))
    val = rng.normal(size=12)
    x = torch.zeros(40, dtype=torch.float64)
    x[idx] = torch.tensor(val)
    for net in (0, 1):
        q = q_value(*w, net, idx, val, 0, 12, np.zeros(6), np.zeros(6))
        assert q == pytest.approx(to_torch(*w, net)(x).item(), abs=1e-12)


def test_boltzmann_matches_eq4():
    q = np.array([0.3, -1.0, 2.0, 2.0])
    for tau in (0.51, 0.1, 5.0):
        p = boltzmann(q, tau)
        by_hand = np.exp(q / tau) / np.exp(q / tau).sum()
        np.testing.assert_allclose(p, by_hand, rtol=1e-12)
    assert temperature(0, 0.51, 0.995, 100) == 0.51
    assert temperature(99, 0.51, 0.995, 100) == 0.51
    assert temperature(250, 0.51, 0.995, 100) == pytest.approx(0.51 * 0.995**2)


def _chain_store():
    """Two one-hot states: A (input 0) -> B (input 1) -> end. r_A = 1, r_B = 3.
    With gamma = 0.5: Q(B) = 3, Q(A) = 1 + 0.5 * 3 = 2.5."""
    T, R, P_idx, P_val, cnt = new_store(8, 8)
    for k, (inp, r, nxt) in enumerate([(0, 1.0, 1), (1, 3.0, 0)]):
        T[k, T_NET], T[k, T_START], T[k, T_NNZ], T[k, T_NEXT], T[k, T_GAME] = 0, k, 1, nxt, 0
        R[k] = r
        P_idx[k], P_val[k] = inp, 1.0
    cnt[:] = (2, 2)
    return T, R, P_idx, P_val, cnt


def _q(w, inp):
    return q_value(*w, 0, np.array([inp]), np.array([1.0]), 0, 1, np.zeros(6), np.zeros(6))


def test_online_sarsa_converges_to_known_q_values():
    w = _weights(d=2)
    T, R, P_idx, P_val, cnt = _chain_store()
    pre, h = np.zeros(6), np.zeros(6)
    for _ in range(3000):
        sarsa_update(*w, T, R, P_idx, P_val, 0, 2, 0.5, 0.05, pre, h)
    assert _q(w, 1) == pytest.approx(3.0, abs=1e-3)
    assert _q(w, 0) == pytest.approx(2.5, abs=1e-3)


def test_nfs_reaches_its_fitted_targets():
    w = _weights(d=2)
    T, R, P_idx, P_val, cnt = _chain_store()
    mse = nfs_fit(*w, T, R, P_idx, P_val, 2, 0.5, 0.05, 30, 100, new_state(0, 0, 3), np.zeros(6), np.zeros(6))
    assert mse < 1e-6
    assert _q(w, 1) == pytest.approx(3.0, abs=1e-3)
    assert _q(w, 0) == pytest.approx(2.5, abs=1e-3)


def test_dropping_old_games_keeps_successor_links():
    T, R, P_idx, P_val, cnt = new_store(8, 8)
    for k in range(4):
        T[k] = (0, k, 1, 1 if k % 2 == 0 else 0, k // 2)
        R[k], P_idx[k], P_val[k] = k, k, 1.0
    cnt[:] = (4, 4)
    drop_games_before(T, R, P_idx, P_val, cnt, 1)
    assert list(cnt) == [2, 2]
    assert list(R[:2]) == [2.0, 3.0] and list(P_idx[:2]) == [2, 3]
    assert T[0, T_START] == 0 and T[0, T_NEXT] == 1 and T[1, T_NEXT] == 0


def _cfg(algo="sarsa", games=120, **kw):
    return TrainConfig(scenario="3v3", algo=LearnerConfig(name=algo, nfs_every=20, nfs_window=40), games=games,
                       seed=5, checkpoint_every=40, progress=False, **kw)


@pytest.mark.parametrize("algo", ["sarsa", "nfs"])
def test_same_seed_same_games_csv_and_resume_equals_uninterrupted(tmp_path, algo):
    train(_cfg(algo), tmp_path / "a")
    train(_cfg(algo), tmp_path / "b")
    a = (tmp_path / "a" / "games.csv").read_bytes()
    assert a == (tmp_path / "b" / "games.csv").read_bytes()

    # interrupted after game 100 (past the checkpoint at 80, rows 80..99 not yet written), then rerun
    class Stop(Exception):
        pass

    def stop_late(done, total, *_):
        if done >= 100:
            raise Stop

    with pytest.raises(Stop):
        train(_cfg(algo), tmp_path / "c", progress=stop_late)
    assert not (tmp_path / "c" / "summary.json").exists()
    train(_cfg(algo), tmp_path / "c")
    assert (tmp_path / "c" / "games.csv").read_bytes() == a
    df = pd.read_csv(tmp_path / "c" / "games.csv")
    assert list(df.game) == list(range(120))


def test_checkpoint_round_trip_and_3v3_networks_load_into_6v6(tmp_path):
    train(_cfg(games=40), tmp_path / "r3")
    blob = checkpoint.load(tmp_path / "r3" / "checkpoints" / "last.pt")
    assert blob["next_game"] == 40 and blob["version"]
    t = Trainer(_cfg(games=40), tmp_path / "r3")  # resumes: the same weights
    for a, b in zip(t.weights, blob["weights"]):
        np.testing.assert_array_equal(a, b)
    cfg6 = dataclasses.replace(_cfg(games=10), scenario="6v6", init=str(tmp_path / "r3"))
    t6 = Trainer(cfg6, tmp_path / "r6")
    for a, b in zip(t6.weights, blob["weights"]):
        np.testing.assert_array_equal(a, b)
    t6.play_one(0)  # and they play 6v6


def test_damaged_or_mismatched_checkpoint_gives_a_clear_error(tmp_path):
    train(_cfg(games=40), tmp_path / "r3")
    bad = tmp_path / "bad"
    (bad / "checkpoints").mkdir(parents=True)
    (bad / "checkpoints" / "last.pt").write_bytes(b"not a checkpoint")
    with pytest.raises(checkpoint.CheckpointError, match="damaged"):
        checkpoint.load(bad / "checkpoints" / "last.pt")
    cfg = dataclasses.replace(_cfg(games=10), agent=AgentConfig(max_units=3), init=str(tmp_path / "r3"))
    with pytest.raises(checkpoint.CheckpointError, match="inputs"):
        Trainer(cfg, tmp_path / "x")
    (tmp_path / "nothing").mkdir()
    with pytest.raises(checkpoint.CheckpointError, match="init='.*nothing' is not a run folder"):
        Trainer(dataclasses.replace(_cfg(games=10), init=str(tmp_path / "nothing")), tmp_path / "y")
    # a folder with its games but not its networks (a run published before weights.npz was kept)
    (tmp_path / "published").mkdir()
    (tmp_path / "published" / "games.csv").write_bytes((tmp_path / "r3" / "games.csv").read_bytes())
    with pytest.raises(checkpoint.CheckpointError, match="holds the run's games .* but not its networks"):
        Trainer(dataclasses.replace(_cfg(games=10), init=str(tmp_path / "published")), tmp_path / "z")


def test_final_weights_are_the_checkpoints_bit_for_bit_and_compact(tmp_path):
    train(_cfg("nfs", games=40), tmp_path / "r")
    weights, meta = checkpoint.load_weights(tmp_path / "r" / "weights.npz")
    blob = checkpoint.load(tmp_path / "r" / "checkpoints" / "last.pt")
    for a, b in zip(weights, blob["weights"]):
        assert a.dtype == np.float64 and np.array_equal(a, b)
    assert meta["games"] == 40 and meta["config"]["algo"]["name"] == "nfs"
    assert (tmp_path / "r" / "weights.npz").stat().st_size < 0.8e6  # 74,800 float64 numbers, compressed
    # without the checkpoint (a published run), the final networks are the same
    nets = checkpoint.final_networks(tmp_path / "r")
    (tmp_path / "r" / "checkpoints" / "last.pt").unlink()
    alone = checkpoint.final_networks(tmp_path / "r")
    assert alone.path.name == "weights.npz" and alone.games == 40 and alone.config == nets.config
    for a, b in zip(alone.weights, nets.weights):
        assert np.array_equal(a, b)
    (tmp_path / "r" / "weights.npz").write_bytes(b"not a zip")
    with pytest.raises(checkpoint.CheckpointError, match="damaged"):
        checkpoint.final_networks(tmp_path / "r")
