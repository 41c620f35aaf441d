"""One training run as a plain function: ``train(cfg, run_dir)``.

config -> scenario, agent settings, networks (fresh, from ``init``, or resumed) -> games one by
one in the agent's compiled loop (agent/controller.py) -> the learner's update (online Sarsa
after every game, NFS every ``nfs_every`` games) -> games.csv rows, checkpoints, summary.json.
"""

from __future__ import annotations

import dataclasses
import platform
import time
from collections import deque
from pathlib import Path

import numpy as np

from starcraft_rl import __version__
from starcraft_rl.agent.controller import make_setup, play_agent_game
from starcraft_rl.agent.params import agent_params
from starcraft_rl.config import ALGOS, OPPONENTS, TrainConfig
from starcraft_rl.learn.exploration import POLICY_BOLTZMANN, temperature
from starcraft_rl.learn.nfs import nfs_fit
from starcraft_rl.learn.qnet import Weights, init_weights
from starcraft_rl.learn.sarsa import sarsa_update
from starcraft_rl.learn.transitions import Store, drop_games_before, new_store
from starcraft_rl.run import checkpoint
from starcraft_rl.run import folder as runlog
from starcraft_rl.run.folder import GameRow
from starcraft_rl.sim.battle import N_RESULTS, R_BLUE_ALIVE, R_FRAMES, R_OUTCOME, R_RED_ALIVE
from starcraft_rl.sim.rng import new_state
from starcraft_rl.sim.scenarios import make_scenario, scenario_array
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.units import unit_table

NFS_STREAM = 3  # random stream of the NFS shuffles: (seed, fit index, NFS_STREAM)


def check_train_config(cfg: TrainConfig) -> None:
    """Raise ValueError naming the first bad value and what is allowed."""
    make_scenario(cfg.scenario)
    if cfg.opponent not in OPPONENTS:
        raise ValueError(f"opponent='{cfg.opponent}' is not one of {', '.join(OPPONENTS)}")
    if cfg.algo.name not in ALGOS:
        raise ValueError(f"algo='{cfg.algo.name}' is not one of {', '.join(ALGOS)}")
    for key in ("games", "checkpoint_every", "time_limit"):
        if getattr(cfg, key) < 1:
            raise ValueError(f"{key}={getattr(cfg, key)} must be a positive integer")
    for key in ("nfs_every", "nfs_passes", "nfs_window", "nfs_epochs", "temperature_every", "hidden"):
        if getattr(cfg.algo, key) < 1:
            raise ValueError(f"algo.{key}={getattr(cfg.algo, key)} must be a positive integer")
    n_blue, n_red = make_scenario(cfg.scenario).n_blue, make_scenario(cfg.scenario).n_red
    if max(n_blue, n_red) > cfg.agent.max_units:
        raise ValueError(
            f"scenario '{cfg.scenario}' has more units a side than agent.max_units={cfg.agent.max_units}; "
            "raise agent.max_units (the networks' input size follows it)"
        )
    if cfg.algo.temperature_start <= 0:
        raise ValueError(f"algo.temperature_start={cfg.algo.temperature_start} must be positive")


def machine() -> str:
    return f"{platform.processor() or platform.machine()}, {platform.system()} {platform.release()}, python {platform.python_version()}"


class Trainer:
    """The state of one run between games (kept small: weights, the store, the game index)."""

    def __init__(self, cfg: TrainConfig, run_dir: Path):
        check_train_config(cfg)
        self.cfg = cfg
        self.run_dir = Path(run_dir)
        self.scenario = make_scenario(cfg.scenario)
        self.ap = agent_params(cfg.agent)
        self.setup = make_setup(scenario_array(self.scenario), unit_table(), self.ap, script_index(cfg.opponent),
                                cfg.time_limit)
        self.store = new_store()
        self.next_game = 0
        d = self.ap.input_size
        h = cfg.algo.hidden
        ckpt = checkpoint.latest(self.run_dir)
        if ckpt is not None:
            self.weights, blob = checkpoint.weights_from_run(self.run_dir, d, h)
            self.next_game = int(blob["next_game"])
            if "store" in blob:
                T, R, P_idx, P_val = blob["store"]
                self._load_store(T, R, P_idx, P_val)
        elif cfg.init:
            self.weights, _ = checkpoint.weights_from_run(Path(cfg.init), d, h)
        else:
            self.weights = Weights(*init_weights(d, h, cfg.seed, cfg.algo.init_scale, cfg.algo.output_init_scale))
        # eq. 4's temperature applies to Q in the units named by agent.temperature_units
        self.tau_units = cfg.agent.reward_scale if cfg.agent.temperature_units == "raw" else 1.0
        self.pre = np.zeros(h)
        self.hbuf = np.zeros(h)
        self.result = np.zeros(N_RESULTS)

    def _load_store(self, T, R, P_idx, P_val) -> None:
        Ts, Rs, Is, Vs, cnt = new_store(max(len(R), 16), max(len(P_idx), 16))
        Ts[: len(R)] = T
        Rs[: len(R)] = R
        Is[: len(P_idx)] = P_idx
        Vs[: len(P_idx)] = P_val
        cnt[:] = (len(R), len(P_idx))
        self.store = Store(Ts, Rs, Is, Vs, cnt)

    def temperature(self, game: int) -> float:
        a = self.cfg.algo
        return temperature(game, a.temperature_start, a.temperature_decay, a.temperature_every)

    def play_one(self, game: int) -> GameRow:
        """Play and learn from one game; returns its games.csv row."""
        a = self.cfg.algo
        tau = self.temperature(game)
        w1, b1, w2, b2 = self.weights
        first = int(self.store.cnt[0])
        # the networks learn scaled rewards; eq. 4's temperature is in the paper's raw reward units
        self.store, decisions, reward = play_agent_game(self.cfg.seed, game, self.setup, self.weights, self.store,
                                                        POLICY_BOLTZMANN, tau * self.tau_units, True, self.result, None)
        T, R, P_idx, P_val, cnt = self.store
        if a.name == "sarsa":
            sarsa_update(w1, b1, w2, b2, T, R, P_idx, P_val, first, int(cnt[0]), a.discount, a.learning_rate, self.pre, self.hbuf)
            cnt[:] = 0
        elif (game + 1) % a.nfs_every == 0:
            rng = new_state(self.cfg.seed, game // a.nfs_every, NFS_STREAM)
            nfs_fit(w1, b1, w2, b2, T, R, P_idx, P_val, int(cnt[0]), a.discount, a.learning_rate,
                    a.nfs_passes, a.nfs_epochs, rng, self.pre, self.hbuf)
            # keep the last nfs_window games (counting this one) for the next fit
            drop_games_before(T, R, P_idx, P_val, cnt, game + 1 - a.nfs_window + a.nfs_every)
        res = self.result
        return GameRow(game, int(res[R_OUTCOME] > 0.5), int(res[R_OUTCOME] == 0.0), int(res[R_FRAMES]),
                       int(res[R_BLUE_ALIVE]), int(res[R_RED_ALIVE]), float(reward), tau, int(decisions))

    def save(self, path: Path | None = None) -> None:
        checkpoint.save(path or self.run_dir / "checkpoints" / "last.pt", self.weights, self.next_game,
                        dataclasses.asdict(self.cfg), self.store if self.cfg.algo.name == "nfs" else None)


def train(cfg: TrainConfig, run_dir: Path, progress=None) -> dict:
    """Train one run into ``run_dir`` (resuming from its last checkpoint if there is one).

    ``progress``: a callable(done_games, total, window_win_ratio, temperature, games_per_second) or
    None; the CLI passes a rich progress bar. Returns the summary (also written to summary.json).
    """
    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    trainer = Trainer(cfg, run_dir)
    if progress is None and cfg.progress:
        with progress_bar(f"{cfg.scenario} {cfg.algo.name} seed {cfg.seed}") as bar:
            return _train(cfg, run_dir, trainer, bar)
    return _train(cfg, run_dir, trainer, progress)


class progress_bar:
    """A rich progress bar on stderr: games, win ratio of the last 500, temperature, games/s, time left."""

    def __init__(self, title: str):
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

        self.progress = Progress(
            TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(),
            TextColumn("win(500) {task.fields[win]:.3f}  tau {task.fields[tau]:.3f}  {task.fields[gps]:,.0f} games/s"),
            TimeRemainingColumn(), console=Console(stderr=True), transient=False,
        )
        self.title = title

    def __enter__(self):
        self.progress.start()
        self.task = self.progress.add_task(self.title, total=None, win=0.0, tau=0.0, gps=0.0)
        return self

    def __call__(self, done, total, win, tau, gps):
        self.progress.update(self.task, completed=done, total=total, win=win, tau=tau, gps=gps)

    def __exit__(self, *exc):
        self.progress.stop()
        return False


def _train(cfg: TrainConfig, run_dir: Path, trainer: Trainer, progress) -> dict:
    csv = run_dir / "games.csv"
    runlog.truncate_to(csv, trainer.next_game)
    recent: deque[int] = deque(maxlen=500)
    last1000: deque[int] = deque(maxlen=1000)
    if trainer.next_game > 0:  # refill the windows from the log
        import pandas as pd

        won = pd.read_csv(csv)["won"].to_numpy()
        recent.extend(won[-500:].tolist())
        last1000.extend(won[-1000:].tolist())
    start_game = trainer.next_game
    t0 = time.perf_counter()
    rows: list[GameRow] = []
    last_report = 0.0
    for game in range(trainer.next_game, cfg.games):
        row = trainer.play_one(game)
        rows.append(row)
        recent.append(row.won)
        last1000.append(row.won)
        done = game + 1
        if done % cfg.checkpoint_every == 0 or done == cfg.games:
            runlog.append_rows(csv, rows)
            rows = []
            trainer.next_game = done
            trainer.save()
        now = time.perf_counter()
        if progress is not None and (now - last_report > 0.25 or done == cfg.games):
            last_report = now
            gps = (done - start_game) / max(now - t0, 1e-9)
            progress(done, cfg.games, sum(recent) / max(len(recent), 1), row.temperature, gps)
    wall = time.perf_counter() - t0
    prev = {}
    summary_path = run_dir / "summary.json"
    if summary_path.exists():
        import json

        prev = json.loads(summary_path.read_text())
    wall_total = wall + (prev.get("wall_time_s", 0.0) if prev.get("games", 0) < cfg.games else 0.0)
    summary = {
        "games": cfg.games,
        "games_target": cfg.games,
        "complete": True,
        "win_ratio_last_1000": sum(last1000) / max(len(last1000), 1),
        "wall_time_s": wall_total,
        "games_per_second": (cfg.games - start_game) / max(wall, 1e-9) if cfg.games > start_game else prev.get("games_per_second", 0.0),
        "scenario": cfg.scenario,
        "algo": cfg.algo.name,
        "seed": cfg.seed,
        "opponent": cfg.opponent,
        "init": cfg.init,
        "version": __version__,
        "machine": machine(),
    }
    runlog.write_json(summary_path, summary)
    return summary
