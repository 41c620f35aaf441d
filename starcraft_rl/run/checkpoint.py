"""Checkpoints: torch ``state_dict``s of both networks, the config, the package version and the
run's position (the next game to play; every random draw derives from (seed, game), so that is
the whole random state), plus the NFS transition window. Loaded with ``weights_only=True``.
Written atomically (temporary file, then rename), so a kill leaves the previous one intact.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import torch

from starcraft_rl import __version__
from starcraft_rl.learn.qnet import NET_NAMES, Weights, from_torch, to_torch

FORMAT = 1


class CheckpointError(RuntimeError):
    pass


def save(path: Path, weights, next_game: int, config: dict, store=None) -> None:
    w1, b1, w2, b2 = weights
    blob = {
        "format": FORMAT,
        "version": __version__,
        "next_game": int(next_game),
        "config": config,
        "input_size": int(w1.shape[1]),
        "hidden": int(w1.shape[2]),
    }
    for net, name in enumerate(NET_NAMES):
        blob[name] = to_torch(w1, b1, w2, b2, net).state_dict()
    if store is not None:
        T, R, P_idx, P_val, cnt = store
        blob["store"] = {
            "T": torch.from_numpy(T[: cnt[0]].copy()),
            "R": torch.from_numpy(R[: cnt[0]].copy()),
            "P_idx": torch.from_numpy(P_idx[: cnt[1]].copy()),
            "P_val": torch.from_numpy(P_val[: cnt[1]].copy()),
        }
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    with open(tmp, "wb") as f:
        torch.save(blob, f)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def load(path: Path) -> dict:
    """The checkpoint as a dict with numpy ``weights`` (w1, b1, w2, b2); clear error if damaged."""
    try:
        blob = torch.load(path, map_location="cpu", weights_only=True)
    except FileNotFoundError:
        raise CheckpointError(f"checkpoint '{path}' does not exist") from None
    except Exception as e:  # torch raises many kinds for a damaged file
        raise CheckpointError(f"checkpoint '{path}' is damaged or not a starcraft_rl checkpoint ({type(e).__name__})") from None
    if not isinstance(blob, dict) or blob.get("format") != FORMAT or not all(n in blob for n in NET_NAMES):
        raise CheckpointError(f"checkpoint '{path}' is not a starcraft_rl checkpoint of format {FORMAT}")
    from starcraft_rl.learn.qnet import QNet

    nets = []
    for name in NET_NAMES:
        m = QNet(blob["input_size"], blob["hidden"]).double()
        try:
            m.load_state_dict(blob[name])
        except Exception as e:
            raise CheckpointError(f"checkpoint '{path}': network '{name}' does not load ({e})") from None
        nets.append(m)
    blob["weights"] = from_torch(nets)
    if "store" in blob:
        s = blob["store"]
        blob["store"] = tuple(s[k].numpy().copy() for k in ("T", "R", "P_idx", "P_val"))
    return blob


def latest(run_dir: Path) -> Path | None:
    p = Path(run_dir) / "checkpoints" / "last.pt"
    return p if p.exists() else None


def final_weights_path(run_dir: Path) -> Path:
    """The checkpoint holding a run's networks: its last one."""
    p = Path(run_dir) / "checkpoints" / "last.pt"
    if not p.exists():
        raise CheckpointError(f"'{run_dir}' holds no checkpoint (checkpoints/last.pt): is it a finished run folder?")
    return p


def weights_from_run(run_dir: Path, input_size: int, hidden: int):
    """The networks of a run folder, checked to fit a network of this input and hidden size."""
    blob = load(final_weights_path(run_dir))
    if blob["input_size"] != input_size or blob["hidden"] != hidden:
        raise CheckpointError(
            f"networks in '{run_dir}' have {blob['input_size']} inputs and {blob['hidden']} hidden units; "
            f"this run needs {input_size} and {hidden} (agent.max_units and agent.grid_cells must match)"
        )
    return Weights(*(np.ascontiguousarray(a) for a in blob["weights"])), blob
