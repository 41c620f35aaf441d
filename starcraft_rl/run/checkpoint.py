"""A run's networks on disk: checkpoints to resume from, and the compact final weights.

A checkpoint (``checkpoints/last.pt``) holds torch ``state_dict``s of both networks, the config, the
package version and the run's position (the next game to play; every random draw derives from
(seed, game), so that is the whole random state), the NFS transition window, and the seconds spent
on the games so far (so that a run's wall time adds up over sittings). Loaded with
``weights_only=True``.

``weights.npz`` holds the final networks alone, written when a run reaches its target: the four
weight arrays as float64, compressed (about 0.6 MB for the paper's networks, less than the run's
games.csv), so that they load bit for bit as the run left them and a greedy evaluation or replay
from them plays exactly the games it would play from the checkpoint; float32 would halve the size
but could turn a near tie between two actions. Beside them, the run's config and game count as
JSON. ``final_networks`` reads whichever of the two files is further on.

A PPO run (run/ppo.py) keeps TorchRL's modules instead: its checkpoint (the same path) holds the
actor's, the critic's and the optimizer's state_dicts, and its final networks are ``policy.pt``
(save_ppo, load_ppo); ``played`` reads the next game of either kind.

All are written atomically (temporary file, then rename), so a kill leaves the previous one intact.
"""

from __future__ import annotations

import json
import os
import zipfile
from pathlib import Path
from typing import NamedTuple

import numpy as np
import torch

from starcraft_rl import __version__
from starcraft_rl.config import UsageError
from starcraft_rl.learn.qnet import NET_NAMES, QNet, Weights, from_torch, to_torch
from starcraft_rl.run.games import games_file

WEIGHTS_FILE = "weights.npz"
"""a run's final networks (save_weights)"""
CHECKPOINT = Path("checkpoints") / "last.pt"
"""a run's last checkpoint, in its run folder (save)"""

FORMAT = 1
WEIGHTS_FORMAT = 1
WEIGHT_NAMES = ("w1", "b1", "w2", "b2")


class CheckpointError(RuntimeError):
    pass


def save(path: Path, weights, next_game: int, config: dict, store=None, wall_time_s: float = 0.0,
         temperature_offset: int = 0) -> None:
    w1, b1, w2, b2 = weights
    blob = {
        "format": FORMAT,
        "version": __version__,
        "next_game": int(next_game),
        "wall_time_s": float(wall_time_s),
        "temperature_offset": int(temperature_offset),  # run/train.py Trainer.temperature_offset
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
    _save_torch(path, blob)


def _save_torch(path: Path, blob: dict) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    with open(tmp, "wb") as f:
        torch.save(blob, f)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def _load_torch(path: Path, what: str = "checkpoint") -> dict:
    try:
        blob = torch.load(path, map_location="cpu", weights_only=True)
    except FileNotFoundError:
        raise CheckpointError(f"{what} '{path}' does not exist") from None
    except Exception as e:  # noqa: BLE001 -- torch raises many kinds for a damaged file
        raise CheckpointError(f"{what} '{path}' is damaged or not a starcraft_rl {what} ({type(e).__name__})") from None
    if not isinstance(blob, dict):
        raise CheckpointError(f"{what} '{path}' is not a starcraft_rl {what}")
    return blob


def load(path: Path) -> dict:
    """The checkpoint as a dict with numpy ``weights`` (w1, b1, w2, b2); clear error if damaged, or
    if it is a PPO run's (load_ppo reads those)."""
    blob = _load_torch(path)
    if blob.get("learner") == PPO_LEARNER:
        raise CheckpointError(f"checkpoint '{path}' is an algo=ppo run's: {_PPO_ONLY}")
    if blob.get("format") != FORMAT or not all(n in blob for n in NET_NAMES):
        raise CheckpointError(f"checkpoint '{path}' is not a starcraft_rl checkpoint of format {FORMAT}")

    nets = []
    for name in NET_NAMES:
        m = QNet(blob["input_size"], blob["hidden"]).double()
        try:
            m.load_state_dict(blob[name])
        except Exception as e:  # noqa: BLE001 -- any failure to load is a damaged checkpoint
            raise CheckpointError(f"checkpoint '{path}': network '{name}' does not load ({e})") from None
        nets.append(m)
    blob["weights"] = from_torch(nets)
    if "store" in blob:
        s = blob["store"]
        blob["store"] = tuple(s[k].numpy().copy() for k in ("T", "R", "P_idx", "P_val"))
    return blob


def played(path: Path) -> int:
    """The next game of a checkpoint of either kind (the Q networks' or a PPO run's)."""
    blob = _load_torch(path)
    if blob.get("learner") == PPO_LEARNER:
        return int(_checked_ppo(blob, path, "checkpoint")["next_game"])
    return int(load(path)["next_game"])  # every network checked, as before PPO


# --- PPO runs (run/ppo.py): torch state_dicts of TorchRL's modules, not the four weight arrays ---------
PPO_LEARNER = "ppo"
PPO_FORMAT = 1
POLICY_FILE = "policy.pt"
"""a PPO run's final networks (save_ppo without an optimizer)"""
PPO_KEYS = ("actor", "critic")
_PPO_ONLY = ("its networks are TorchRL modules, which scrl train algo=ppo reads; the commands that play a "
             "run's networks (evaluate, replay, init= of sarsa and nfs) take algo=sarsa and algo=nfs runs")


def save_ppo(path: Path, games: int, config: dict, modules: dict, optimizer: dict | None = None,
             wall_time_s: float = 0.0) -> None:
    """A PPO run's networks after ``games`` games: ``modules`` the actor's and the critic's
    state_dicts (PPO_KEYS); a checkpoint has the optimizer's state and the seconds spent too (the
    final networks, POLICY_FILE, have neither). Atomic, as the others."""
    blob = {"format": PPO_FORMAT, "learner": PPO_LEARNER, "version": __version__, "next_game": int(games),
            "config": config, **{k: modules[k] for k in PPO_KEYS}}
    if optimizer is not None:
        blob["optimizer"] = optimizer
        blob["wall_time_s"] = float(wall_time_s)
    _save_torch(path, blob)


def _checked_ppo(blob: dict, path: Path, what: str) -> dict:
    if blob.get("learner") != PPO_LEARNER or blob.get("format") != PPO_FORMAT or not all(k in blob for k in PPO_KEYS):
        raise CheckpointError(f"{what} '{path}' is not an algo=ppo run's networks of format {PPO_FORMAT}")
    return blob


def load_ppo(path: Path) -> dict:
    """A PPO checkpoint or final networks (save_ppo) as saved; CheckpointError in one line otherwise."""
    return _checked_ppo(_load_torch(path, "networks"), path, "networks")


def final_ppo(run_dir: Path, key: str = "init") -> dict:
    """The networks a PPO run folder ends with: its POLICY_FILE or its last checkpoint, whichever is
    further on; CheckpointError saying what it lacks."""
    run_dir = Path(run_dir)
    found = [load_ppo(p) for p in (run_dir / POLICY_FILE, run_dir / CHECKPOINT) if p.is_file()]
    if not found:
        raise CheckpointError(f"{key}='{run_dir}' holds no algo=ppo networks ({POLICY_FILE} or {CHECKPOINT.as_posix()})")
    return max(found, key=lambda b: int(b["next_game"]))


def save_weights(path: Path, weights, games: int, config: dict, temperature_offset: int = 0) -> None:
    """The final networks ``weights`` (w1, b1, w2, b2) after ``games`` games, compact (see above);
    ``temperature_offset`` (run/train.py) is kept where it is not 0, so that a run that continues this
    one's temperature schedule continues it from where it really ended."""
    meta = {"format": WEIGHTS_FORMAT, "version": __version__, "games": int(games), "config": config}
    if temperature_offset:
        meta["temperature_offset"] = int(temperature_offset)
    arrays = {name: np.ascontiguousarray(a, dtype=np.float64) for name, a in zip(WEIGHT_NAMES, weights)}
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "wb") as f:
        np.savez_compressed(f, meta=np.array(json.dumps(meta)), **arrays)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def load_weights(path: Path) -> tuple[tuple, dict]:
    """(weights, meta) of a weights.npz; CheckpointError (one line) if missing, damaged or not ours."""
    path = Path(path)
    bad = f"weights '{path}' are damaged or not starcraft_rl networks"
    try:
        with np.load(path, allow_pickle=False) as z:
            meta = json.loads(str(z["meta"][()]))
            weights = Weights(*(np.ascontiguousarray(z[name]) for name in WEIGHT_NAMES))
    except FileNotFoundError:
        raise CheckpointError(f"weights '{path}' do not exist") from None
    except (zipfile.BadZipFile, OSError, ValueError, KeyError, EOFError) as e:
        raise CheckpointError(f"{bad} ({type(e).__name__})") from None
    w1, b1, w2, b2 = weights
    if (not isinstance(meta, dict) or meta.get("format") != WEIGHTS_FORMAT or w1.ndim != 3
            or b1.shape != (2, w1.shape[2]) or w2.shape != b1.shape or b2.shape != (2,)):
        raise CheckpointError(f"{bad} (format {WEIGHTS_FORMAT})")
    return weights, meta


def networks_file(run: str | Path, key: str = "run") -> Path:
    """The file holding a run folder's networks (its weights.npz, else its last checkpoint);
    UsageError (one line) saying what the folder lacks."""
    run_dir = Path(run)
    for path in (run_dir / WEIGHTS_FILE, run_dir / POLICY_FILE, run_dir / CHECKPOINT):
        if path.is_file():
            return path
    if games_file(run_dir).is_file() or (run_dir / "summary.json").is_file():
        how = "train it again with the command that made it (the same seed gives the same networks, bit for bit)"
        if run_dir.name.startswith("seed") and run_dir.name[4:].isdigit():
            how = (f"the published sweeps keep seed 0's only; `scrl train experiment={run_dir.parent.name} "
                   f"seed={run_dir.name[4:]}` trains them again, bit for bit")
        raise UsageError(
            f"{key}='{run}' holds the run's games but not its networks (no {WEIGHTS_FILE} or {POLICY_FILE}, no "
            f"{CHECKPOINT.as_posix()}): {how}"
        )
    raise UsageError(
        f"{key}='{run}' is not a run folder of `scrl train`: it holds no checkpoint "
        f"({CHECKPOINT.as_posix()}) and no final weights ({WEIGHTS_FILE})"
    )


class Networks(NamedTuple):
    """A run folder's networks as ``final_networks`` found them."""

    weights: Weights
    """(w1, b1, w2, b2), float64, contiguous"""
    config: dict
    """the run's config (TrainConfig as a dict)"""
    games: int
    """games played when they were written"""
    path: Path
    temperature_offset: int = 0
    """games its temperature schedule was ahead of its own games (run/train.py; 0 for most runs)"""


def final_networks(run_dir: Path, key: str = "run") -> Networks:
    """The networks a run folder ends with: its weights.npz or its last checkpoint, whichever is
    further on (the checkpoint, while an extended run is under way); CheckpointError saying what the
    folder lacks if it has neither."""
    run_dir = Path(run_dir)
    try:
        networks_file(run_dir, key)
    except ValueError as e:
        raise CheckpointError(str(e)) from None
    if (run_dir / POLICY_FILE).is_file():
        raise CheckpointError(f"{key}='{run_dir}' is an algo=ppo run: {_PPO_ONLY}")
    found = []
    if (run_dir / WEIGHTS_FILE).is_file():
        weights, meta = load_weights(run_dir / WEIGHTS_FILE)
        found.append(Networks(weights, meta["config"], int(meta["games"]), run_dir / WEIGHTS_FILE,
                              int(meta.get("temperature_offset", 0))))
    last = latest(run_dir)
    if last is not None:
        blob = load(last)
        if not found or int(blob["next_game"]) > found[0].games:
            weights = Weights(*(np.ascontiguousarray(a) for a in blob["weights"]))
            found = [Networks(weights, blob["config"], int(blob["next_game"]), last,
                              int(blob.get("temperature_offset", 0)))]
    return found[0]


def latest(run_dir: Path) -> Path | None:
    p = Path(run_dir) / "checkpoints" / "last.pt"
    return p if p.exists() else None


def weights_from_run(run_dir: Path, input_size: int, hidden: int, key: str = "init") -> Networks:
    """The final networks of a run folder, checked to fit a network of this input and hidden size."""
    nets = final_networks(run_dir, key)
    d, h = nets.weights[0].shape[1], nets.weights[0].shape[2]
    if (d, h) != (input_size, hidden):
        raise CheckpointError(
            f"networks in '{run_dir}' have {d} inputs and {h} hidden units; this run needs "
            f"{input_size} and {hidden} (agent.max_units, agent.grid_cells and algo.hidden must match)"
        )
    return nets
