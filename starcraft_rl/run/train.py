"""One training run as a plain function: ``train(cfg, run_dir)``.

config -> the run folder checked and locked (run/folder.py) -> networks (fresh, from ``init``, or
resumed) -> games one by one in the agent's compiled loop (agent/controller.py) -> the learner's update (online Sarsa
after every game, NFS every ``nfs_every`` games; algo=ppo: run/ppo.py's PPOTrainer, TorchRL's rollouts
and PPO every ``ppo_games_per_batch`` games) -> games.csv rows and checkpoints -> at the target, the
final networks (weights.npz; a PPO run's policy.pt) and summary.json. Ctrl-C lets the game under way finish, saves a checkpoint
there and raises ``TrainingInterrupted``; the same call resumes it.
"""

from __future__ import annotations

import json
import platform
import time
from collections import deque
from pathlib import Path

import numpy as np

from starcraft_rl import __version__, interrupt
from starcraft_rl.agent.controller import make_setup, play_agent_game
from starcraft_rl.agent.params import agent_params
from starcraft_rl.compile_cache import compiling
from starcraft_rl.config import TrainConfig
from starcraft_rl.learn import needs_torchrl
from starcraft_rl.learn.exploration import POLICY_BOLTZMANN, temperature
from starcraft_rl.learn.nfs import nfs_fit
from starcraft_rl.learn.qnet import Weights, init_weights
from starcraft_rl.learn.sarsa import sarsa_update
from starcraft_rl.learn.transitions import Store, drop_games_before, new_store
from starcraft_rl.run import checkpoint, publish
from starcraft_rl.run import folder as runlog
from starcraft_rl.run.folder import GameRow
from starcraft_rl.sim.battle import N_RESULTS, R_BLUE_ALIVE, R_FRAMES, R_OUTCOME, R_RED_ALIVE
from starcraft_rl.sim.rng import new_state
from starcraft_rl.sim.scenarios import game_of
from starcraft_rl.sim.scripts import script_index

NFS_STREAM = 3  # random stream of the NFS shuffles: (seed, fit index, NFS_STREAM)
LIVE_ROWS_EVERY = 100  # games between writes of games.csv rows (checkpoints: cfg.checkpoint_every)


class TrainingInterrupted(KeyboardInterrupt):
    """Ctrl-C stopped a run between two games, after saving a checkpoint there (the message says
    where); ``scrl train`` prints the message and exits with status 130."""


def _StopOnInterrupt() -> interrupt.deferred:
    """SIGINT sets ``requested`` instead of raising KeyboardInterrupt (starcraft_rl/interrupt.py: the
    signal arrives inside a compiled game, where Python cannot stop cleanly), and the loop checks the
    flag between games; a run whose last game was under way when it came is complete, not interrupted."""
    return interrupt.deferred(raise_at_end=False)


def machine() -> str:
    return f"{platform.processor() or platform.machine()}, {platform.system()} {platform.release()}, python {platform.python_version()}"


class Trainer:
    """The state of one run between games (kept small: weights, the store, the game index)."""

    def __init__(self, cfg: TrainConfig, run_dir: Path):
        cfg.check()
        self.cfg = cfg
        self.run_dir = Path(run_dir)
        self.settings = cfg.game_settings()
        self.ap = agent_params(cfg.agent)
        self.setup = make_setup(game_of(self.settings), self.ap, script_index(cfg.opponent))
        self.store = new_store()
        self.compiled = False
        """the first game (and, for NFS, the first fit) of this sitting has been played"""
        self.next_game = 0
        self.wall_before = 0.0
        """seconds spent on the games before this sitting (from the checkpoint)"""
        self.temperature_offset = 0
        """games the temperature schedule is ahead of this run's own (init_exploration=continue: the
        init run's games; kept in the checkpoint, so a resumed run keeps it)"""
        d = self.ap.input_size
        h = cfg.algo.hidden
        ckpt = checkpoint.latest(self.run_dir)
        if ckpt is not None:
            blob = checkpoint.load(ckpt)
            self.weights = Weights(*(np.ascontiguousarray(a) for a in blob["weights"]))
            if self.weights[0].shape[1:] != (d, h):
                raise checkpoint.CheckpointError(f"checkpoint '{ckpt}' does not fit this run's networks")
            self.next_game = int(blob["next_game"])
            self.wall_before = float(blob.get("wall_time_s", 0.0))
            self.temperature_offset = int(blob.get("temperature_offset", 0))
            if "store" in blob:
                T, R, P_idx, P_val = blob["store"]
                self._load_store(T, R, P_idx, P_val)
        elif cfg.init:
            # Sec. III-F: "we can simply reuse the trained neural networks": every network and
            # layer is carried, and the exploration starts as a fresh run's does (the temperature
            # schedule of this run's own games, from algo.temperature_start); the paper says nothing
            # else about the start, so that is our reading (docs/engine-timing.md section 7).
            # init_output=zero (an ablation) zeroes the output layer, as a fresh run's;
            # init_exploration=continue (another) starts the schedule where the init run's ended.
            carried = checkpoint.weights_from_run(Path(cfg.init), d, h)
            w1, b1, w2, b2 = carried.weights
            if cfg.init_exploration == "continue":  # where the init run's own schedule ended
                self.temperature_offset = carried.temperature_offset + carried.games
            if cfg.init_output == "zero":
                w2, b2 = np.zeros_like(w2), np.zeros_like(b2)
            self.weights = Weights(w1, b1, w2, b2)
        else:
            self.weights = Weights(*init_weights(d, h, cfg.seed, cfg.algo.init_scale, cfg.algo.output_init_scale))
        # algo.precision=float32: the kernels compile for float32 weights (checkpoints keep float64)
        dtype = np.float32 if cfg.algo.precision == "float32" else np.float64
        self.weights = Weights(*(np.ascontiguousarray(a, dtype=dtype) for a in self.weights))
        # eq. 4's temperature applies to Q in the units named by agent.temperature_units
        self.tau_units = cfg.agent.reward_scale if cfg.agent.temperature_units == "raw" else 1.0
        self.pre = np.zeros(h, dtype)
        self.hbuf = np.zeros(h, dtype)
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
        return temperature(self.temperature_offset + game, a.temperature_start, a.temperature_decay, a.temperature_every)

    def play_one(self, game: int) -> GameRow:
        """Play and learn from one game; returns its games.csv row. The first game of a sitting, and
        its first NFS fit, say so if they compile (compile_cache.compiling)."""
        if self.compiled:
            return self._play_one(game)
        with compiling(f"the {self.cfg.algo.name} training game ({self.cfg.algo.precision})"):
            row = self._play_one(game)
        self.compiled = self.cfg.algo.name == "sarsa" or (game + 1) % self.cfg.algo.nfs_every == 0
        return row

    def _play_one(self, game: int) -> GameRow:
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

    def finish(self, games: int) -> None:
        """The final networks (weights.npz) at the run's target."""
        checkpoint.save_weights(self.run_dir / checkpoint.WEIGHTS_FILE, self.weights, games,
                                runlog.recorded_config(self.cfg, self.run_dir), self.temperature_offset)

    def save(self, wall_time_s: float | None = None) -> None:
        """A checkpoint at ``next_game``, with the seconds spent on all games before it."""
        checkpoint.save(self.run_dir / checkpoint.CHECKPOINT, self.weights, self.next_game,
                        runlog.recorded_config(self.cfg, self.run_dir),
                        self.store if self.cfg.algo.name == "nfs" else None,
                        self.wall_before if wall_time_s is None else wall_time_s, self.temperature_offset)


def make_trainer(cfg: TrainConfig, run_dir: Path):
    """The run's state between games: Trainer (sarsa, nfs), or run/ppo.py's PPOTrainer (ppo, whose
    torch and TorchRL are imported only then)."""
    if cfg.algo.name == "ppo":
        from starcraft_rl.run.ppo import PPOTrainer

        return PPOTrainer(cfg, run_dir)
    return Trainer(cfg, run_dir)


def train(cfg: TrainConfig, run_dir: Path, progress=None) -> dict:
    """Train one run into ``run_dir``: start it, resume it from its last checkpoint, or, if it is
    complete at ``cfg.games``, change nothing. The folder is locked first and checked against the
    config (run/folder.py: RunFolderError, nothing written).

    ``progress``: a callable(done_games, total, window_win_ratio, temperature, games_per_second) or
    None; the CLI passes a rich progress bar. Returns the summary (also written to summary.json).
    Raises TrainingInterrupted after a Ctrl-C (checkpoint saved at the last finished game).
    """
    cfg.check()
    if cfg.algo.name == "ppo":
        needs_torchrl()  # before the folder is touched
    run_dir = Path(run_dir)
    runlog.check_paths(cfg, run_dir)
    if runlog.check_run(cfg, run_dir).status == "complete":
        return runlog.read_summary(run_dir)  # left as it is: not even locked
    with runlog.lock(run_dir):
        state = runlog.check_run(cfg, run_dir)  # again, now that no one else can write there
        if state.status == "complete":
            return runlog.read_summary(run_dir)
        with _StopOnInterrupt() as stop:
            trainer = make_trainer(cfg, run_dir)
            _begin(cfg, run_dir, trainer)
            if progress is None and cfg.progress:
                with progress_bar(f"{cfg.scenario} {cfg.algo.name} seed {cfg.seed}") as bar:
                    return _train(cfg, run_dir, trainer, bar, stop)
            return _train(cfg, run_dir, trainer, progress, stop)


def _begin(cfg: TrainConfig, run_dir: Path, trainer: Trainer) -> None:
    """The folder made ready for this sitting's first game (check_run has passed): its identity
    recorded, games.csv (decompressed if the run was published) cut back to the checkpoint, a summary of an earlier target removed (the run
    is being extended), and a first checkpoint if there was none."""
    ident = runlog.identity(cfg, run_dir)
    path = run_dir / runlog.IDENTITY_FILE
    if not path.exists() or json.loads(path.read_text()) != ident:
        runlog.write_json(path, ident)
    publish.decompress(run_dir)  # a published run's games.csv.gz back to games.csv, byte for byte
    runlog.truncate_to(run_dir / "games.csv", trainer.next_game)
    (run_dir / "summary.json").unlink(missing_ok=True)
    if checkpoint.latest(run_dir) is None:
        trainer.save()  # so that rows never exist without the checkpoint they belong to


def progress_line(title: str, done: int, total: int, win: float, tau: float, gps: float) -> str:
    """The progress bar's values as one plain line (train.log)."""
    return f"{title} {done}/{total} win(500) {win:.3f}  tau {tau:.3f}  {gps:,.0f} games/s"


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
        if exc[0] is not None and issubclass(exc[0], KeyboardInterrupt):
            # the interruption's one line says where it stopped: the bar goes (a terminal's is
            # erased; a log file would get a last line of it, so it gets nothing)
            console = self.progress.console
            if console.is_terminal:
                self.progress.live.transient = True
            else:
                import io

                console.file = io.StringIO()
        self.progress.stop()
        return False


_COMPILE_EVENT = "numba:compiler_lock"


class _PlayingClock:
    """Seconds since this sitting began, less the time numba spent compiling or loading compiled code
    from its cache meanwhile: the time it held its compiler lock, which it takes for both (its
    "numba:compiler_lock" events, timed by numba's own TimingListener; nested holds count once).
    That happens in a sitting's first game, first learner update and first NFS fit, and was most of
    a short run's seconds: games_per_second was the compile's more than the games'. Listening costs
    nothing between compiles (numba calls listeners only on its events)."""

    def __init__(self):
        from numba.core import event

        self._t0 = time.perf_counter()
        self._listener = event.TimingListener()
        event.register(_COMPILE_EVENT, self._listener)
        self._stopped: float | None = None

    def compiling_s(self) -> float:
        return self._listener.duration if self._listener.done else 0.0

    def seconds(self) -> float:
        end = time.perf_counter() if self._stopped is None else self._stopped
        return max(end - self._t0 - self.compiling_s(), 0.0)

    def close(self) -> None:
        from numba.core import event

        if self._stopped is None:
            self._stopped = time.perf_counter()
            event.unregister(_COMPILE_EVENT, self._listener)


def _train(cfg: TrainConfig, run_dir: Path, trainer: Trainer, progress, stop: interrupt.deferred) -> dict:
    csv = run_dir / "games.csv"
    recent: deque[int] = deque(maxlen=500)
    last1000: deque[int] = deque(maxlen=1000)
    if trainer.next_game > 0:  # refill the windows from the log
        import pandas as pd  # pandas: only to resume

        won = pd.read_csv(csv)["won"].to_numpy()
        recent.extend(won[-500:].tolist())
        last1000.extend(won[-1000:].tolist())
    start_game = trainer.next_game
    clock = _PlayingClock()
    rows: list[GameRow] = []
    last_report = 0.0
    done = start_game
    try:
        for game in range(start_game, cfg.games):
            if stop.requested:
                break
            row = trainer.play_one(game)
            rows.append(row)
            recent.append(row.won)
            last1000.append(row.won)
            done = game + 1
            if done % cfg.checkpoint_every == 0 or done == cfg.games:
                runlog.append_rows(csv, rows)
                rows = []
                trainer.next_game = done
                trainer.save(trainer.wall_before + clock.seconds())
            elif done % LIVE_ROWS_EVERY == 0:
                # rows also reach games.csv between checkpoints, unsynced, so that its length is the run's
                # progress (the sweep's display); a resume cuts it back to the checkpoint anyway
                with open(csv, "a") as f:
                    f.write("".join(runlog.format_row(r) for r in rows))
                rows = []
            now = time.perf_counter()
            if progress is not None and (now - last_report > 0.25 or done == cfg.games):
                last_report = now
                gps = (done - start_game) / max(clock.seconds(), 1e-9)
                progress(done, cfg.games, sum(recent) / max(len(recent), 1), row.temperature, gps)
    finally:
        clock.close()
    wall = trainer.wall_before + clock.seconds()
    if done < cfg.games:  # stopped by Ctrl-C: keep every finished game
        runlog.append_rows(csv, rows)
        trainer.next_game = done
        trainer.save(wall)
        raise TrainingInterrupted(
            f"stopped after game {done} of {cfg.games}; run folder '{run_dir}' saved there, "
            "and the same command resumes it"
        )
    trainer.finish(cfg.games)
    summary = {
        "games": cfg.games,
        "games_target": cfg.games,
        "complete": True,
        "win_ratio_last_1000": sum(last1000) / max(len(last1000), 1),
        # seconds spent on the run's games over all its sittings (games replayed after a kill count once),
        # numba's compiling and loading of compiled code left out (_PlayingClock): so is games_per_second
        "wall_time_s": wall,
        "games_per_second": cfg.games / max(wall, 1e-9),
        "scenario": cfg.scenario,
        "algo": cfg.algo.name,
        "seed": cfg.seed,
        "opponent": cfg.opponent,
        "init": runlog.recorded_init(cfg.init, run_dir),
        "version": __version__,
        "machine": machine(),
    }
    runlog.write_json(run_dir / "summary.json", summary)
    return summary
