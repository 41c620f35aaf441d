"""The Q-network of one action type (Sec. II-B, eq. 1, Fig. 1): input -> tanh(50) -> linear(1).

Two of them (attack, evade) are shared by all units. The hot path uses hand-written compiled
kernels on sparse inputs (the vision grids are mostly zero); ``QNet`` is the torch reference
definition, used for checkpoints users can load and to check the kernels' gradients in tests.

Weights as arrays (index 0 = attack network, 1 = evade network):
    w1: (2, D, H)  input-major, so the row of an active input is contiguous
    b1: (2, H)
    w2: (2, H)
    b2: (2,)
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import torch

from starcraft_rl.learn.tanh import tanh_into
from starcraft_rl.learn.vector import accumulate_rows, step_rows
from starcraft_rl.sim.jit import kernel

ATTACK_NET = 0
EVADE_NET = 1
NET_NAMES = ("attack", "evade")


@kernel
def hidden_pre(w1, b1, net: int, idx, val, start: int, nnz: int, h) -> None:
    """h = b1 + sum_k w1[idx_k] * val_k over the sparse input idx/val[start:start+nnz], summed in
    input order (learn/vector.py keeps h in registers)."""
    accumulate_rows(h, b1[net], w1, net, idx, val, start, nnz)


@kernel
def output_from_pre(w2, b2, net: int, pre, h) -> float:
    """Q = b2 + w2 . tanh(pre); the activations are written to h (learn/tanh.py: the C library's
    tanh, 8 at a time)."""
    tanh_into(pre, h)
    q = b2[net]
    for j in range(pre.shape[0]):
        q += w2[net, j] * h[j]
    return q


@kernel
def q_value(w1, b1, w2, b2, net: int, idx, val, start: int, nnz: int, pre, h) -> float:
    """Q of a sparse input; ``pre``/``h`` are scratch arrays of length H."""
    hidden_pre(w1, b1, net, idx, val, start, nnz, pre)
    return output_from_pre(w2, b2, net, pre, h)


@kernel
def outputs_together(w2, b2, nets, pre, h, n: int, q) -> None:
    """q[k] = output_from_pre(w2, b2, nets[k], pre[k], h[k]) for k < n: the activations into
    ``h[k]``, and each Q the same sum in the same order (b2, then + w2[j] * h[j] for j = 0, 1, ...),
    so the same bits; but the sums of four rows advance together, so that the processor overlaps
    their additions instead of waiting on each sum in turn (50 dependent additions a sum)."""
    for k in range(n):
        tanh_into(pre[k], h[k])
    hdim = pre.shape[1]
    for k0 in range(0, n, 4):
        # rows past n repeat the last one; their sums are not kept
        k1, k2, k3 = min(k0 + 1, n - 1), min(k0 + 2, n - 1), min(k0 + 3, n - 1)
        n0, n1, n2, n3 = nets[k0], nets[k1], nets[k2], nets[k3]
        a0, a1, a2, a3 = b2[n0], b2[n1], b2[n2], b2[n3]
        for j in range(hdim):
            a0 += w2[n0, j] * h[k0, j]
            a1 += w2[n1, j] * h[k1, j]
            a2 += w2[n2, j] * h[k2, j]
            a3 += w2[n3, j] * h[k3, j]
        q[k0] = a0
        if k0 + 1 < n:
            q[k0 + 1] = a1
        if k0 + 2 < n:
            q[k0 + 2] = a2
        if k0 + 3 < n:
            q[k0 + 3] = a3


@kernel
def sgd_step(w1, b1, w2, b2, net: int, idx, val, start: int, nnz: int, target: float, lr: float, pre, h) -> float:
    """One gradient step on 0.5 (Q(x) - target)^2 for a sparse input; returns Q before the step.

    This is eq. 3 for a network: Q <- Q + alpha [target - Q] becomes a step of alpha along the
    gradient of Q, scaled by the TD error.
    """
    q = q_value(w1, b1, w2, b2, net, idx, val, start, nnz, pre, h)
    step_after_forward(w1, b1, w2, b2, net, idx, val, start, nnz, target, lr, q, pre, h)
    return q


@kernel
def step_after_forward(w1, b1, w2, b2, net: int, idx, val, start: int, nnz: int, target: float, lr: float, q,
                       pre, h) -> None:
    """sgd_step's step, once its forward pass is done: ``q`` its Q, ``h`` its activations; ``pre``
    is overwritten (the hidden deltas)."""
    err = q - target
    hdim = h.shape[0]
    # delta of the hidden pre-activations (uses w2 before its update)
    for j in range(hdim):
        pre[j] = err * w2[net, j] * (1.0 - h[j] * h[j])
    for j in range(hdim):
        w2[net, j] -= lr * err * h[j]
    b2[net] -= lr * err
    for j in range(hdim):
        b1[net, j] -= lr * pre[j]
    step_rows(w1, net, idx, val, start, nnz, lr, pre)  # w1[idx_k] -= (lr val_k) pre


def init_weights(input_size: int, hidden: int, seed: int, scale: float = 1.0, output_scale: float = 0.0):
    """Both networks' weights from a generator derived from the run seed only (ours): hidden
    weights uniform in +-scale/sqrt(fan_in); output weights uniform in +-output_scale/sqrt(hidden),
    zero by default, so every Q starts at 0 and the first games explore all actions evenly
    instead of following the random network's arbitrary preferences."""
    rng = np.random.default_rng([seed, 0x51A7])
    w1 = rng.uniform(-1, 1, size=(2, input_size, hidden)) * scale / math.sqrt(input_size)
    b1 = rng.uniform(-1, 1, size=(2, hidden)) * scale / math.sqrt(input_size)
    w2 = rng.uniform(-1, 1, size=(2, hidden)) * output_scale / math.sqrt(hidden)
    b2 = np.zeros(2)
    return w1, b1, w2, b2


class QNet(torch.nn.Module):
    """Reference definition of one action type's network (eq. 1): Linear -> tanh -> Linear(1)."""

    def __init__(self, input_size: int, hidden: int = 50):
        super().__init__()
        self.hidden = torch.nn.Linear(input_size, hidden)
        self.out = torch.nn.Linear(hidden, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.out(torch.tanh(self.hidden(x))).squeeze(-1)


def to_torch(w1, b1, w2, b2, net: int) -> QNet:
    """The torch module holding network ``net`` of the kernel arrays (float64)."""
    d, h = w1.shape[1], w1.shape[2]
    m = QNet(d, h).double()
    with torch.no_grad():
        m.hidden.weight.copy_(torch.from_numpy(np.ascontiguousarray(w1[net].T)))
        m.hidden.bias.copy_(torch.from_numpy(b1[net]))
        m.out.weight.copy_(torch.from_numpy(w2[net][None, :]))
        m.out.bias.copy_(torch.tensor([b2[net]], dtype=torch.float64))
    return m


def from_torch(nets: list[QNet]):
    """Kernel arrays from the two torch modules [attack, evade]."""
    w1 = np.stack([n.hidden.weight.detach().double().numpy().T for n in nets]).copy()
    b1 = np.stack([n.hidden.bias.detach().double().numpy() for n in nets]).copy()
    w2 = np.stack([n.out.weight.detach().double().numpy()[0] for n in nets]).copy()
    b2 = np.array([float(n.out.bias.detach()[0]) for n in nets])
    return np.ascontiguousarray(w1), b1, w2, b2


class Weights(NamedTuple):
    """Both networks' kernel arrays as one bundle (layout in the module docstring)."""

    w1: np.ndarray
    b1: np.ndarray
    w2: np.ndarray
    b2: np.ndarray
