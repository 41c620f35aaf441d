"""``python -m starcraft_rl.warm`` (run by ``make install``): compile the commands' hot code once.

numba compiles a function the first time a process calls it and keeps the result on disk, in a
folder keyed by the package's source (compile_cache.py). Without this step the first ``scrl``
command after an install would spend a minute or more compiling before it plays a game; here each
command's compiled path is compiled by the command itself, on the smallest real work (a game or
two, in a temporary folder), so that later commands, and the tests, load it from the cache. Each
step prints one line when it starts and one when it is done. Nothing is written outside the
temporary folder and numba's cache.
"""

from __future__ import annotations

import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

from starcraft_rl import compile_cache
from starcraft_rl.config import (
    DuelConfig,
    EvaluateConfig,
    InspectConfig,
    LearnerConfig,
    ReplayConfig,
    TrainConfig,
)


def steps(folder: Path) -> list[tuple[str, Callable[[], object]]]:
    """(what, call) for every command's compiled path; the calls use ``folder`` for their files."""
    from starcraft_rl.run.duel import run_duel
    from starcraft_rl.run.evaluate import evaluate
    from starcraft_rl.run.train import train
    from starcraft_rl.viz.inspect import inspect
    from starcraft_rl.viz.replay import replay

    run = folder / "runs" / "3v3_sarsa" / "seed0"
    out = [("scrl duel: the scripted game loop and every script", lambda: run_duel(DuelConfig(games=2, progress=False))),
           ("scrl duel blue=evader: the agent's controller", lambda: run_duel(DuelConfig(blue="evader", games=1,
                                                                                      progress=False)))]
    for name, label in (("sarsa", "online Sarsa"), ("nfs", "NFS")):
        for precision in ("float32", "float64"):
            target = run if (name, precision) == ("sarsa", "float32") else folder / "runs" / f"{name}_{precision}"
            algo = LearnerConfig(name=name, precision=precision, nfs_every=1)  # nfs_every=1: a fit after a game
            cfg = TrainConfig(algo=algo, games=2, checkpoint_every=1, progress=False)
            out.append((f"scrl train algo={name} algo.precision={precision}: {label}'s games and updates",
                        lambda cfg=cfg, target=target: train(cfg, target)))
    out += [
        ("scrl evaluate: greedy play of a run", lambda: evaluate(EvaluateConfig(run=str(run), games=1, progress=False),
                                                                lambda line: None)),
        ("scrl replay: a recorded scripted game", lambda: replay(ReplayConfig(out=str(folder / "s.npz")))),
        ("scrl replay run=: a recorded agent's game", lambda: replay(ReplayConfig(run=str(run), out=str(folder / "a.npz")))),
        ("scrl inspect: the vision grids", lambda: inspect(InspectConfig(out=str(folder / "g.png")))),
    ]
    try:
        import pettingzoo  # noqa: F401  (the environments are an extra)
    except ImportError:
        return out

    def environment() -> None:
        import numpy as np

        from starcraft_rl.envs import parallel_env

        env = parallel_env(seed=0)
        obs, _ = env.reset()
        rng = np.random.default_rng(0)
        for _ in range(3):
            if not env.agents:
                break
            obs, *_ = env.step({a: int(rng.choice(np.flatnonzero(obs[a]["action_mask"]))) for a in env.agents})

    return [*out, ("the PettingZoo environment's steps", environment)]


def main() -> int:
    compile_cache.notices = False  # each step's line says what compiles
    started = time.perf_counter()
    print("compiling the hot code of every command once (numba; cached for later commands and the tests)",
          flush=True)
    with tempfile.TemporaryDirectory(prefix="scrl-warm-") as tmp:
        todo = steps(Path(tmp))
        for k, (what, call) in enumerate(todo, 1):
            t0 = time.perf_counter()
            print(f"  [{k}/{len(todo)}] {what} ...", end="", flush=True)
            call()
            print(f" {time.perf_counter() - t0:.0f} s", flush=True)
    print(f"compiled in {time.perf_counter() - started:.0f} s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
