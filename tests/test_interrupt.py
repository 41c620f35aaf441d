"""Ctrl-C in every command: one line on stderr, exit status 130, nothing half-written.

Each command runs as ``python -m starcraft_rl.cli`` in a session of its own, its stderr on a pseudo
terminal (as at a terminal: the progress bars draw, and their counts are the sign that games are being
played), and SIGINT goes to its whole process group (as Ctrl-C does: workers and a sweep's runs get it
too) once the command shows it is at work. Before starcraft_rl/interrupt.py, ``scrl evaluate`` died
of a segmentation fault here (numba boxing a named tuple while Python raised KeyboardInterrupt).
"""

from __future__ import annotations

import json
import os
import pty
import re
import select
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PUBLISHED = ROOT / "results" / "runs" / "3v3_nfs" / "seed0"
ANSI = re.compile(r"\x1b(\[[0-9;?]*[ -/]*[@-~]|\][^\x07]*\x07|[@-Z\\-_])")


class Command:
    """``scrl args`` started in its own session, stderr on a pseudo terminal, stdout on a pipe."""

    def __init__(self, args: list[str], cwd: Path, prelude: str = ""):
        """``prelude``: Python run in the command's process before ``scrl`` (a test's slowdown)."""
        master, slave = pty.openpty()
        env = {**os.environ, "PYTHONPATH": str(ROOT), "COLUMNS": "200"}
        start = ["-m", "starcraft_rl.cli"]
        if prelude:
            start = ["-c", f"{prelude}\nimport sys\nfrom starcraft_rl.cli import main\nsys.exit(main())"]
        self.proc = subprocess.Popen(
            [sys.executable, *start, *args], cwd=cwd, env=env, stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE, stderr=slave, start_new_session=True,
        )
        os.close(slave)
        self.master = master
        self.raw = b""

    def _read(self, timeout: float) -> bool:
        """Read what stderr has; False once it is closed."""
        ready, _, _ = select.select([self.master], [], [], timeout)
        if not ready:
            return True
        try:
            data = os.read(self.master, 1 << 16)
        except OSError:  # EIO: the other end is closed
            return False
        self.raw += data
        return bool(data)

    @property
    def text(self) -> str:
        return ANSI.sub("", self.raw.decode(errors="replace")).replace("\r", "\n")

    def wait_for(self, ready, limit: float = 300.0) -> None:
        deadline = time.monotonic() + limit
        while not ready():
            assert self.proc.poll() is None, f"ended (exit {self.proc.returncode}) before the interrupt:\n{self.text}"
            assert time.monotonic() < deadline, f"no sign of work in {limit:.0f} s:\n{self.text}"
            self._read(0.01)

    def interrupt(self, limit: float = 60.0) -> tuple[int, str, str]:
        """Ctrl-C to the process group; (exit status, stderr, stdout) once it has ended."""
        os.killpg(self.proc.pid, signal.SIGINT)
        deadline = time.monotonic() + limit
        while self.proc.poll() is None:
            assert time.monotonic() < deadline, f"still running {limit:.0f} s after Ctrl-C:\n{self.text}"
            self._read(0.05)
        while self._read(0.05):
            pass
        os.close(self.master)
        out = self.proc.stdout.read().decode()
        self.proc.stdout.close()
        _no_process_left(self.proc.pid)
        return self.proc.returncode, self.text, out


def _no_process_left(group: int) -> None:
    """No process of the command's group (its workers, a sweep's runs) outlives it for long."""
    deadline = time.monotonic() + 20
    while True:
        try:
            os.killpg(group, 0)
        except ProcessLookupError:
            return
        assert time.monotonic() < deadline, "a worker of the interrupted command is still running"
        time.sleep(0.05)


def assert_interrupted(code: int, err: str, start: str = "interrupted") -> str:
    """Exit 130, no traceback, and the last line of stderr is the one line; returns it."""
    lines = [line.strip() for line in err.splitlines() if line.strip()]
    assert code == 130, err
    assert "Traceback" not in err and "Error" not in err, err
    assert lines and lines[-1].startswith(start), err
    assert sum(line.startswith("interrupted") for line in lines) == 1, err
    return lines[-1]


def _counted(err: str, total: str) -> bool:
    """A progress bar has counted games: ``N/total`` with N > 0."""
    return re.search(rf"(?<![\d,])[1-9][\d,]*/{total}\b", err) is not None


def _rows(csv: Path) -> int:
    try:
        return csv.read_bytes().count(b"\n") - 1
    except FileNotFoundError:
        return -1


def _leftovers(folder: Path) -> list[str]:
    """Files under ``folder`` whose names say they were being written."""
    return sorted(str(p) for p in folder.rglob("*") if ".tmp" in p.name or ".partial" in p.name
                  or p.name.startswith((".report-", ".ablations-")))


# --- commands that play games: Ctrl-C lands while compiled games run ---------------------------
@pytest.mark.skipif(not (PUBLISHED / "weights.npz").exists(), reason="the published 3v3_nfs seed 0 networks")
def test_evaluate(tmp_path):
    """The crash of issue 28: in-process games (workers=1), Ctrl-C between chunks' games."""
    cmd = Command(["evaluate", f"run={PUBLISHED}", "games=16000"], tmp_path)
    cmd.wait_for(lambda: _counted(cmd.text, "16000"))
    code, err, out = cmd.interrupt()
    assert_interrupted(code, err)
    assert out == "" and list(tmp_path.iterdir()) == []


def test_duel_with_workers(tmp_path):
    """Games in forked workers: the parent stops, its workers are ended, nothing is printed but the line."""
    cmd = Command(["duel", "scenario=3v3", "blue=attack_closest", "red=focus_fire", "games=2000000", "workers=2"],
                  tmp_path)
    cmd.wait_for(lambda: _counted(cmd.text, "2000000"))
    code, err, out = cmd.interrupt()
    assert_interrupted(code, err)
    assert out == "" and list(tmp_path.iterdir()) == []


def test_train_keeps_its_checkpoint_and_logs_the_sitting(tmp_path):
    """A direct ``scrl train``: the checkpoint at the last finished game, games.csv as long, and train.log
    has the sitting's command, its last progress line and the interruption's line."""
    from starcraft_rl.run import checkpoint

    run = tmp_path / "runs" / "3v3_sarsa" / "seed0"
    cmd = Command(["train", "experiment=3v3_sarsa", "games=100000", "runs=runs"], tmp_path)
    cmd.wait_for(lambda: _rows(run / "games.csv") >= 100)
    code, err, out = cmd.interrupt()
    assert out == ""
    line = assert_interrupted(code, err)
    stopped = checkpoint.load(run / "checkpoints" / "last.pt")["next_game"]
    assert line.startswith(f"interrupted: stopped after game {stopped} of 100000;")
    assert _rows(run / "games.csv") == stopped and not (run / "summary.json").exists()
    assert _leftovers(tmp_path) == []
    log = [line for line in (run / "train.log").read_text().splitlines() if line]
    assert log[0].startswith("# ") and log[0].endswith("scrl train experiment=3v3_sarsa games=100000 runs=runs")
    shown = re.fullmatch(r"3v3 sarsa seed 0 (\d+)/100000 win\(500\) .* games/s", log[1])
    assert shown and int(shown[1]) <= stopped, log  # the bar's last update: at most 0.25 s before the stop
    assert log[2] == line and len(log) == 3


def test_calibration(tmp_path):
    """A study of many duels in workers: stopped in one of them, its table not written."""
    out = tmp_path / "calibration.md"
    cmd = Command(["calibration", "games=20000", "workers=2", f"out={out}"], tmp_path)
    cmd.wait_for(lambda: "start-up)\n" in cmd.text)  # its first cell is done; the next ones are playing
    code, err, _ = cmd.interrupt()
    assert_interrupted(code, err)
    assert list(tmp_path.iterdir()) == []


def test_an_environment_loop_raises_keyboard_interrupt(tmp_path):
    """The PettingZoo environment's own step loop, in a plain script: a KeyboardInterrupt there."""
    script = tmp_path / "loop.py"
    script.write_text(
        "import sys\n"
        "from starcraft_rl.envs import parallel_env\n"
        "env = parallel_env('3v3')\n"
        "steps = 0\n"
        "try:\n"
        "    while True:\n"
        "        env.reset(seed=steps)\n"
        "        while env.agents:\n"
        "            env.step({a: 0 for a in env.agents})\n"
        "            steps += 1\n"
        "            if steps == 200:\n"
        "                print('stepping', file=sys.stderr, flush=True)\n"
        "except KeyboardInterrupt:\n"
        "    print('interrupted after', steps, 'steps', file=sys.stderr)\n"
        "    sys.exit(130)\n"
    )
    master, slave = pty.openpty()
    proc = subprocess.Popen([sys.executable, str(script)], cwd=tmp_path, env={**os.environ, "PYTHONPATH": str(ROOT)},
                            stderr=slave, stdin=subprocess.DEVNULL, start_new_session=True)
    os.close(slave)
    cmd = Command.__new__(Command)
    cmd.proc, cmd.master, cmd.raw = proc, master, b""
    cmd.proc.stdout = open(os.devnull, "rb")  # noqa: SIM115 -- closed by interrupt()
    # the whole line: print writes the word and its newline apart, and a Ctrl-C between the two
    # would end the line there ("steppinginterrupted ...")
    cmd.wait_for(lambda: "stepping\n" in cmd.text)
    code, err, _ = cmd.interrupt()
    assert_interrupted(code, err)


# --- commands that play one game and draw it: Ctrl-C lands while they draw or write ------------
def test_replay_leaves_no_partial_file(tmp_path):
    out = tmp_path / "replay.gif"
    cmd = Command(["replay", "scenario=3v3", "blue=focus_fire", "red=attack_closest", f"out={out}"], tmp_path)
    cmd.wait_for(lambda: any(tmp_path.glob(".replay.partial*")))
    code, err, _ = cmd.interrupt()
    assert_interrupted(code, err)
    assert list(tmp_path.iterdir()) == []


# The picture is written, then the command waits before renaming it (slowed in its process, so that
# Ctrl-C lands while the half-finished file is there, however fast the machine draws).
_SLOW_SAVING = """
import time
import matplotlib.figure
_savefig = matplotlib.figure.Figure.savefig
def savefig(self, *args, **kwargs):
    _savefig(self, *args, **kwargs)
    time.sleep(30)
matplotlib.figure.Figure.savefig = savefig
"""


def test_inspect_leaves_no_partial_file(tmp_path):
    """inspect plays a few frames and draws: Ctrl-C once its picture is written beside the final name."""
    out = tmp_path / "grids.png"
    cmd = Command(["inspect", "scenario=3v3", "seed=0", "frame=40", "unit=0", f"out={out}"], tmp_path, _SLOW_SAVING)
    cmd.wait_for(lambda: any(tmp_path.glob(".grids.png.partial*")))
    code, err, _ = cmd.interrupt()
    assert_interrupted(code, err)
    assert list(tmp_path.iterdir()) == []


# The report's two stages, each slowed in the command's process so that Ctrl-C lands inside it (on
# a fast machine the whole report takes under a second after its staging folder appears, and an
# unslowed test raced it: CI saw the report end, exit 0, before the Ctrl-C came).
_SLOW_DRAWING = """
import time
from starcraft_rl.report import table2
_write_csv = table2.write_csv
def write_csv(*args, **kwargs):
    time.sleep(30)
    return _write_csv(*args, **kwargs)
table2.write_csv = write_csv
"""
_TABLES = sorted(["fig3.png", "fig4.png", "fig5.png", "table2.csv", "table2.md"])
_SLOW_REPLACING = f"""
import os, time
_replace = os.replace
def replace(src, dst, *args, **kwargs):
    _replace(src, dst, *args, **kwargs)
    if os.path.basename(str(src)) in {tuple(_TABLES)!r}:
        time.sleep(1)
os.replace = replace
"""


@pytest.mark.parametrize("stage", ["drawing", "replacing"])
def test_report_leaves_the_old_tables_or_the_new_ones(tmp_path, stage):
    """Ctrl-C while the tables are drawn in the staging folder leaves none; Ctrl-C while they are
    moved into place waits for the whole set (interrupt.deferred), then stops: exit 130 either way."""
    sys.path.insert(0, str(Path(__file__).parent))
    from fakeruns import write_fake_sweep

    runs, out = tmp_path / "runs", tmp_path / "out"
    write_fake_sweep(runs, games=3000, seeds=3)
    prelude = _SLOW_DRAWING if stage == "drawing" else _SLOW_REPLACING
    cmd = Command(["report", f"runs={runs}", f"out={out}"], tmp_path, prelude)
    if stage == "drawing":
        cmd.wait_for(lambda: out.is_dir() and any(out.glob(".report-*")))
    else:
        cmd.wait_for(lambda: (out / "fig3.png").exists())
    code, err, _ = cmd.interrupt()
    assert_interrupted(code, err)
    assert _leftovers(out) == []
    assert sorted(p.name for p in out.iterdir()) == ([] if stage == "drawing" else _TABLES)


# --- studies: their runs are scrl train children, stopped with a checkpoint -------------------
def _first_run_playing(folder: Path) -> bool:
    try:
        return any(_rows(csv) >= 100 for csv in folder.rglob("games.csv"))
    except FileNotFoundError:  # a folder the command made and removed while it was walked (a write probe)
        return False


def _runs_stopped_cleanly(folder: Path) -> None:
    from starcraft_rl.run import checkpoint

    runs = [csv.parent for csv in folder.rglob("games.csv")]
    assert runs
    for run in runs:
        if not (run / "summary.json").exists():
            assert _rows(run / "games.csv") == checkpoint.load(run / "checkpoints" / "last.pt")["next_game"]
    assert _leftovers(folder) == []


def test_sweep(tmp_path):
    out = tmp_path / "sweep"
    cmd = Command(["sweep", "games=100000", "seeds=1", "workers=1", "experiments=[3v3_sarsa]", f"out={out}"],
                  tmp_path)
    cmd.wait_for(lambda: _first_run_playing(out))
    code, err, shown = cmd.interrupt()
    assert code == 130, err
    # the sweep's own closing lines (its display, on stdout): what stopped and how to resume
    assert shown.rstrip().endswith("Stopped; rerun the same command to resume (finished runs are skipped)."), shown
    assert "Traceback" not in err, err
    _runs_stopped_cleanly(out)


def test_ablations(tmp_path):
    out = tmp_path / "ablations"
    cmd = Command(["ablations", "games=100000", "seeds=1", "workers=1", "experiments=[3v3_sarsa]",
                   "variants=[reward_scale_1]", f"out={out}"], tmp_path)
    cmd.wait_for(lambda: _first_run_playing(out))
    code, err, _ = cmd.interrupt()
    assert code == 130, err
    assert "Traceback" not in err, err
    _runs_stopped_cleanly(out)


# --- the mechanism itself, in this process ------------------------------------------------------
def test_deferred_holds_sigint_until_the_block_ends_or_check():
    from starcraft_rl import interrupt

    before = signal.getsignal(signal.SIGINT)
    with pytest.raises(KeyboardInterrupt), interrupt.deferred():
        signal.raise_signal(signal.SIGINT)
        assert interrupt.requested()  # not raised yet: the handler only noted it
        with interrupt.deferred():  # nested: one handler
            pass
        assert interrupt.requested()
    assert signal.getsignal(signal.SIGINT) is before and not interrupt.requested()
    with pytest.raises(KeyboardInterrupt), interrupt.deferred():
        signal.raise_signal(signal.SIGINT)
        interrupt.check()
        raise AssertionError("check() raises")
    with interrupt.deferred(raise_at_end=False) as stop:  # train's loop: it reads the flag and stops itself
        signal.raise_signal(signal.SIGINT)
        assert stop.requested
    assert signal.getsignal(signal.SIGINT) is before and not interrupt.requested()


def test_games_per_second_leaves_out_the_compile(tmp_path, monkeypatch):
    """summary.json's wall time and games_per_second count the games, not numba's compiling."""
    from numba.core import event

    from starcraft_rl.config import TrainConfig
    from starcraft_rl.run import train as train_module

    real = train_module.Trainer.play_one
    compile_s = 2.0

    def play_one(self, game):  # the first game "compiles" for 2 s, as numba reports it
        if game == 0:
            with event.trigger_event(train_module._COMPILE_EVENT):
                time.sleep(compile_s)
        return real(self, game)

    monkeypatch.setattr(train_module.Trainer, "play_one", play_one)
    start = time.perf_counter()
    summary = train_module.train(TrainConfig(scenario="3v3", games=20, progress=False), tmp_path / "run")
    elapsed = time.perf_counter() - start
    assert summary["wall_time_s"] < elapsed - compile_s + 0.05
    assert summary["games_per_second"] == pytest.approx(20 / summary["wall_time_s"])
    assert json.loads((tmp_path / "run" / "summary.json").read_text())["wall_time_s"] == summary["wall_time_s"]


def test_a_direct_train_writes_its_sittings_to_train_log(tmp_path, monkeypatch, capsys):
    """train.log as a sweep's runs have it: each sitting's command line, its last progress line (and
    how it ended if it did not finish); Hydra's empty job log is gone."""
    from starcraft_rl import cli

    monkeypatch.chdir(tmp_path)
    assert cli.main(["train", "experiment=3v3_sarsa", "games=20", "runs=runs", "progress=false"]) == 0
    assert cli.main(["train", "experiment=3v3_sarsa", "games=30", "runs=runs", "progress=false"]) == 0  # extended
    log = (tmp_path / "runs" / "3v3_sarsa" / "seed0" / "train.log").read_text().splitlines()
    assert log[0] == "" and log[3] == ""
    for header, command, line, games in ((log[1], "games=20", log[2], 20), (log[4], "games=30", log[5], 30)):
        assert re.fullmatch(rf"# \S+ scrl train experiment=3v3_sarsa {command} runs=runs progress=false", header)
        assert re.fullmatch(rf"3v3 sarsa seed 0 {games}/{games} win\(500\) \d\.\d{{3}}  tau .* games/s", line), log
    assert len(log) == 6
    capsys.readouterr()
