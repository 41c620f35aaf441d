"""The learners (issue 4): kernels against torch autograd, known answers, determinism, checkpoints."""

from __future__ import annotations

import dataclasses
import hashlib
import math

import numpy as np
import pandas as pd
import pytest
import torch
from numba import njit

from starcraft_rl.config import AgentConfig, LearnerConfig, TrainConfig
from starcraft_rl.learn.exploration import boltzmann, temperature
from starcraft_rl.learn.nfs import nfs_fit
from starcraft_rl.learn.qnet import init_weights, q_value, sgd_step, to_torch
from starcraft_rl.learn.sarsa import sarsa_target, sarsa_update
from starcraft_rl.learn.tanh import tanh_into
from starcraft_rl.learn.transitions import T_GAME, T_NET, T_NEXT, T_NNZ, T_START, drop_games_before, new_store
from starcraft_rl.learn.vector import accumulate_rows, nonzeros, step_rows
from starcraft_rl.run import checkpoint
from starcraft_rl.run.train import Trainer, train
from starcraft_rl.sim.rng import new_state, randint


def _weights(d=40, h=6, seed=3):
    w1, b1, w2, b2 = init_weights(d, h, seed, 1.0, output_scale=1.0)
    return [np.ascontiguousarray(a) for a in (w1, b1, w2, b2)]


# tolerance of the kernels against torch's float64 autograd: float64 agrees to rounding; float32
# (algo.precision=float32) to single precision, relative to the size of the weights and steps
GRADIENT_TOLERANCE = {np.float64: 1e-12, np.float32: 2e-6}


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
@pytest.mark.parametrize("hidden", [6, 50])  # 50: the vector kernels; 6 (< one vector): the plain loops
@pytest.mark.parametrize("net", [0, 1])
def test_kernel_gradient_step_matches_torch_autograd(net, hidden, dtype):
    w = _weights(h=hidden)
    idx = np.array([1, 4, 7, 20, 39])
    val = np.array([0.5, -1.0, 0.3, 2.0, 0.25])
    ref = to_torch(*w, net)
    x = torch.zeros(40, dtype=torch.float64)
    x[idx] = torch.tensor(val)
    q_ref = ref(x)
    (0.5 * (q_ref - 1.5) ** 2).backward()
    wk = [a.astype(dtype) for a in w]
    ref32 = to_torch(*wk, net)  # the same start, rounded to dtype
    x32 = ref32(x)
    (0.5 * (x32 - 1.5) ** 2).backward()
    pre, h = np.zeros(hidden, dtype), np.zeros(hidden, dtype)
    q = sgd_step(*wk, net, idx, val, 0, len(idx), 1.5, 0.1, pre, h)
    tol = GRADIENT_TOLERANCE[dtype]
    assert q == pytest.approx(x32.item(), abs=tol)
    with torch.no_grad():
        for p in ref32.parameters():
            p -= 0.1 * p.grad
    stepped = to_torch(*wk, net)
    for a, b in zip(ref32.parameters(), stepped.parameters()):
        np.testing.assert_allclose(a.detach().numpy(), b.detach().numpy(), atol=tol)
    if dtype == np.float64:
        assert q == pytest.approx(q_ref.item(), abs=1e-12)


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


def _random_store(rng, n=37, d=40):
    """n transitions of random sparse inputs of both networks, in chains of random length (the
    last of each terminal), as games leave them."""
    T, R, P_idx, P_val, cnt = new_store(n, n * 12)
    p = 0
    for k in range(n):
        nnz = int(rng.integers(1, 12))
        T[k, T_NET], T[k, T_START], T[k, T_NNZ], T[k, T_GAME] = int(rng.integers(0, 2)), p, nnz, 0
        T[k, T_NEXT] = int(rng.integers(1, 4)) if k + 3 < n and rng.random() < 0.8 else 0
        R[k] = rng.normal()
        P_idx[p:p + nnz] = np.sort(rng.choice(d, nnz, replace=False))
        P_val[p:p + nnz] = rng.uniform(0.1, 1.0, nnz)
        p += nnz
    cnt[:] = (n, p)
    return T, R, P_idx, P_val, cnt


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_the_learners_are_their_definitions_step_for_step_bit_for_bit(dtype):
    # sarsa_update and nfs_fit run the target's and the steps' forward passes side by side; each
    # must stay, bit for bit, sarsa_target then sgd_step, one transition after another
    rng = np.random.default_rng(11)
    T, R, P_idx, P_val, _ = _random_store(rng)
    n = T.shape[0]
    w = [a.astype(dtype) for a in _weights(d=40, h=6)]
    mine, ref = [a.copy() for a in w], [a.copy() for a in w]
    pre, h = np.zeros(6, dtype), np.zeros(6, dtype)
    sarsa_update(*mine, T, R, P_idx, P_val, 0, n, 0.5, 0.05, pre, h)
    for k in range(n):
        target = sarsa_target(*ref, T, R, P_idx, P_val, k, 0.5, pre, h)
        sgd_step(*ref, T[k, T_NET], P_idx, P_val, T[k, T_START], T[k, T_NNZ], target, 0.05, pre, h)
    for a, b in zip(mine, ref):
        np.testing.assert_array_equal(a, b)
    # Algorithm 1 as nfs.py states it: targets with the pass's network, then a shuffled epoch
    mine, ref = [a.copy() for a in w], [a.copy() for a in w]
    nfs_fit(*mine, T, R, P_idx, P_val, n, 0.5, 0.05, 3, 2, new_state(4, 0, 3), pre, h)
    state = new_state(4, 0, 3)
    order = np.arange(n)
    for _ in range(3):
        targets = [sarsa_target(*ref, T, R, P_idx, P_val, k, 0.5, pre, h) for k in range(n)]
        for _ in range(2):
            for k in range(n - 1, 0, -1):
                j = randint(state, k + 1)
                order[k], order[j] = order[j], order[k]
            for k in order:
                sgd_step(*ref, T[k, T_NET], P_idx, P_val, T[k, T_START], T[k, T_NNZ], targets[k], 0.05, pre, h)
    for a, b in zip(mine, ref):
        np.testing.assert_array_equal(a, b)


def test_online_sarsa_converges_to_known_q_values():
    w = _weights(d=2)
    T, R, P_idx, P_val, _cnt = _chain_store()
    pre, h = np.zeros(6), np.zeros(6)
    for _ in range(3000):
        sarsa_update(*w, T, R, P_idx, P_val, 0, 2, 0.5, 0.05, pre, h)
    assert _q(w, 1) == pytest.approx(3.0, abs=1e-3)
    assert _q(w, 0) == pytest.approx(2.5, abs=1e-3)


def test_nfs_reaches_its_fitted_targets():
    w = _weights(d=2)
    T, R, P_idx, P_val, _cnt = _chain_store()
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
    with pytest.raises(checkpoint.CheckpointError, match="holds the run's games but not its networks"):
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


# --- the vector kernels (learn/vector.py, learn/tanh.py): exact in float64 ---------------------


@njit
def _plain_accumulate(out, init, w, net, idx, val, start, nnz):
    for j in range(out.shape[0]):
        out[j] = init[j]
    for k in range(start, start + nnz):
        for j in range(out.shape[0]):
            out[j] += w[net, idx[k], j] * val[k]


@njit
def _plain_step(w, net, idx, val, start, nnz, lr, d):
    for k in range(start, start + nnz):
        v = lr * val[k]
        for j in range(d.shape[0]):
            w[net, idx[k], j] -= v * d[j]


@njit
def _vector_accumulate(out, init, w, net, idx, val, start, nnz):
    accumulate_rows(out, init, w, net, idx, val, start, nnz)


@njit
def _vector_step(w, net, idx, val, start, nnz, lr, d):
    step_rows(w, net, idx, val, start, nnz, lr, d)


@pytest.mark.parametrize("hidden", [3, 8, 13, 50, 64, 65, 130])
def test_vector_row_kernels_give_the_bits_of_the_plain_loops(hidden):
    rng = np.random.default_rng(hidden)
    w = rng.normal(size=(2, 60, hidden))
    init = rng.normal(size=hidden)
    idx = np.concatenate([rng.choice(60, 25, replace=False), [7, 7]]).astype(np.int64)  # a repeated row too
    val = rng.normal(size=len(idx))
    a, b = np.zeros(hidden), np.zeros(hidden)
    _vector_accumulate(a, init, w, 1, idx, val, 2, 24)
    _plain_accumulate(b, init, w, 1, idx, val, 2, 24)
    assert a.tobytes() == b.tobytes()
    wa, wb, d = w.copy(), w.copy(), rng.normal(size=hidden)
    _vector_step(wa, 1, idx, val, 0, len(idx), 0.01, d)
    _plain_step(wb, 1, idx, val, 0, len(idx), 0.01, d)
    assert wa.tobytes() == wb.tobytes() and (wa[0] == w[0]).all() and not (wa[1] == w[1]).all()


@njit
def _nonzeros(x, idx, val):
    return nonzeros(x, idx, val)


def test_nonzeros_lists_every_nonzero_entry_in_order():
    rng = np.random.default_rng(0)
    x = np.where(rng.random(747) < 0.15, rng.normal(size=747), 0.0)
    x[[0, 8, 745, 746]] = (1.0, np.nan, -0.0, 2.0)  # nan counts as != 0, -0.0 does not
    idx, val = np.zeros(747, dtype=np.int64), np.zeros(747)
    n = _nonzeros(x, idx, val)
    want = np.flatnonzero(x != 0.0)
    assert n == len(want) and (idx[:n] == want).all() and val[:n].tobytes() == x[want].tobytes()


def _tanh_sample():
    """2^20 doubles of every exponent from 2^-63 to 32, either sign, random mantissas."""
    rng = np.random.default_rng(12)
    n = 1 << 20
    mant = rng.integers(0, 1 << 52, n, dtype=np.int64)
    expo = rng.integers(0x3C0, 0x404, n, dtype=np.int64)
    sign = rng.integers(0, 2, n, dtype=np.int64) << 63
    return (mant | (expo << 52) | sign).view(np.float64)


# sha256 of glibc 2.36's tanh (x86-64, with its FMA build of expm1) on _tanh_sample(): the C
# library the published runs were made with
GLIBC_TANH_SHA256 = "dd3b245bc732633add22bb2f69844b2fe4ee82d89cbfcc4607dff6b41d50f970"


@njit
def _tanh_kernel(x, y):
    tanh_into(x, y)


@njit
def _tanh_library(x, y):
    for j in range(x.shape[0]):
        y[j] = math.tanh(x[j])


def test_tanh_kernel_gives_the_bits_of_glibc_on_any_machine():
    x = _tanh_sample()
    y = np.empty_like(x)
    _tanh_kernel(x, y)
    assert hashlib.sha256(y.tobytes()).hexdigest() == GLIBC_TANH_SHA256
    specials = np.tile([0.0, -0.0, np.inf, -np.inf, 22.0, -1e300, 5e-324, -5e-324], 2)  # 16: two vectors
    out = np.empty_like(specials)
    _tanh_kernel(specials, out)
    assert out.tobytes() == np.tile([0.0, -0.0, 1.0, -1.0, 1.0, -1.0, 5e-324, -5e-324], 2).tobytes()
    y9 = np.empty(9)
    _tanh_kernel(np.full(9, np.nan), y9)
    assert np.isnan(y9).all()


def test_tanh_kernel_equals_this_c_library_where_it_is_glibcs():
    x = _tanh_sample()
    lib = np.empty_like(x)
    _tanh_library(x, lib)
    if hashlib.sha256(lib.tobytes()).hexdigest() != GLIBC_TANH_SHA256:
        pytest.skip("this C library's tanh is not glibc 2.36's (x86-64, FMA) that the published runs used")
    rng = np.random.default_rng(1)
    x = np.concatenate([rng.normal(size=1 << 18) * s for s in (0.1, 1.0, 3.0, 10.0)])
    y, lib = np.empty_like(x), np.empty_like(x)
    _tanh_kernel(x, y)
    _tanh_library(x, lib)
    assert y.tobytes() == lib.tobytes()


def test_float32_tanh_is_within_6_ulp():
    x = np.concatenate([np.linspace(-12, 12, 1 << 20), [0.0, 3e-4, -5e-4, 100.0]]).astype(np.float32)
    y = np.empty_like(x)
    _tanh_kernel(x, y)
    exact = np.tanh(x.astype(np.float64))
    ulp = np.abs(y - exact) / np.spacing(np.abs(exact).astype(np.float32)).astype(np.float64)
    assert ulp.max() <= 6


def test_float32_runs_are_deterministic_and_resume_from_their_checkpoints(tmp_path):
    cfg = dataclasses.replace(_cfg(games=60), algo=LearnerConfig(name="sarsa", precision="float32"))
    train(cfg, tmp_path / "a")
    train(cfg, tmp_path / "b")
    a = (tmp_path / "a" / "games.csv").read_bytes()
    assert a == (tmp_path / "b" / "games.csv").read_bytes()
    t = Trainer(cfg, tmp_path / "a")  # resumes with float32 weights equal to the checkpoint's
    assert all(w.dtype == np.float32 for w in t.weights)
    blob = checkpoint.load(tmp_path / "a" / "checkpoints" / "last.pt")
    for mine, saved in zip(t.weights, blob["weights"]):
        np.testing.assert_array_equal(mine, saved)
