"""Every experiment file turns into valid ``scrl train`` commands, and its comments say how to run it."""

from __future__ import annotations

import importlib.util
import shlex
from pathlib import Path

import pytest

from starcraft_rl import config
from starcraft_rl.sweep import main as sweep
from starcraft_rl.sim.scenarios import parse_sides

FILES = sorted(sweep.EXPERIMENTS_DIR.glob("*.yaml"))
PAPER_SIX = {"3v3_sarsa", "3v3_nfs", "6v6_sarsa", "6v6_nfs", "6v6_incremental_sarsa", "6v6_incremental_nfs"}


def test_the_papers_six_experiments_are_there():
    assert {f.stem for f in FILES} >= PAPER_SIX


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_experiment_values_are_valid(path):
    exp = sweep.load_experiment(path)
    parse_sides(exp.scenario)
    assert exp.algo in config.ALGOS
    assert exp.opponent in config.OPPONENTS
    assert exp.games > 0
    if exp.name in PAPER_SIX:
        assert (exp.games, exp.opponent) == (50000, "focus_fire")  # Sec. IV-A
        assert exp.name == f"{exp.scenario}_{'incremental_' * exp.incremental}{exp.algo}"
    if exp.incremental:
        start = sweep.load_experiment(path.with_name(f"{exp.init_from}.yaml"))
        assert not start.incremental and start.algo == exp.algo  # same learner (Sec. III-F)
        assert sum(parse_sides(start.scenario)) < sum(parse_sides(exp.scenario))  # from the smaller scenario


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_first_line_is_the_command_that_runs_it(path):
    first = path.read_text().splitlines()[0]
    assert first.startswith("# python -m starcraft_rl.sweep ")
    argv = shlex.split(first[1:])[3:]
    args = sweep.parse_args(argv)
    chosen = sweep.select(sweep.load_experiments(), args.experiments)
    assert path.stem in chosen


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_the_by_hand_command_in_the_comments_is_the_sweeps(path):
    line = next(ln for ln in path.read_text().splitlines() if ln.startswith("# One seed by hand: "))
    by_hand = line.removeprefix("# One seed by hand: ")
    exp = sweep.load_experiment(path)
    seed0 = sweep.plan({exp.name: exp}, seeds=1, out=Path("results"), trainer=("scrl",))[0]
    assert by_hand == shlex.join(seed0.command)


CLI = importlib.util.find_spec("starcraft_rl.cli") is not None and importlib.util.find_spec(
    "starcraft_rl.cli.validate"
)


@pytest.mark.skipif(
    not CLI, reason="starcraft_rl.cli (scrl train) is not there yet to check the commands against"
)
@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_every_command_passes_scrl_trains_own_checks(path, tmp_path):
    """Compose the real Hydra config of each run as ``scrl train`` would, with its keys, types and values checked."""
    from starcraft_rl import cli

    exp = sweep.load_experiment(path)
    experiments = {exp.name: exp}
    if exp.init_from:
        experiments[exp.init_from] = sweep.load_experiment(path.with_name(f"{exp.init_from}.yaml"))
    cli.register_configs()
    for run in sweep.plan(experiments, seeds=2, out=tmp_path, trainer=("scrl",)):
        if run.experiment != exp.name:
            continue
        if run.after:  # init must look like a finished run: its final networks are there
            (tmp_path / "runs" / run.after / "checkpoints").mkdir(parents=True, exist_ok=True)
            (tmp_path / "runs" / run.after / "checkpoints" / "last.pt").touch()
        assert run.command[:2] == ("scrl", "train")
        cli.preflight("train", list(run.command[2:]))
