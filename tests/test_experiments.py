"""Every experiment file is a Hydra experiment config that `scrl train experiment=<name>` runs, exactly as the
sweep runs it; its comments say how to run it; the paper's six keep their published names and folders."""

from __future__ import annotations

import dataclasses
import shlex
from pathlib import Path

import pytest
from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra
from omegaconf import OmegaConf, open_dict

from starcraft_rl import cli, conf, config, sweep
from starcraft_rl.run import folder
from starcraft_rl.sim.scenarios import parse_sides

EXPERIMENTS = Path(__file__).parent.parent / "experiments"
FILES = sorted(EXPERIMENTS.glob("*.yaml"))
PAPER_SIX = {"3v3_sarsa", "3v3_nfs", "6v6_sarsa", "6v6_nfs", "6v6_incremental_sarsa", "6v6_incremental_nfs"}


@pytest.fixture(scope="module")
def experiments():
    return sweep.load_experiments()


def composed(overrides: list[str]):
    """The config `scrl train *overrides` runs, and the run folder Hydra gives it."""
    conf.register_configs()
    GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=str(conf.conf_dir()), version_base="1.3"):
        cfg = compose("train", overrides=overrides, return_hydra_config=True)
    GlobalHydra.instance().clear()
    folder = Path(OmegaConf.select(cfg, "hydra.run.dir"))
    with open_dict(cfg):
        del cfg["hydra"]
    return OmegaConf.to_container(cfg, resolve=True), folder


def test_the_experiments_folder_is_the_experiment_config_group():
    assert (conf.conf_dir() / "experiment").resolve() == EXPERIMENTS.resolve()
    assert {f.stem for f in FILES} == set(conf.experiment_choices()) >= PAPER_SIX


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_experiment_values_are_valid(path, experiments):
    exp = experiments[path.stem]
    parse_sides(exp.scenario)
    assert exp.algo in config.ALGOS and exp.opponent in config.OPPONENTS and exp.games > 0
    if exp.name in PAPER_SIX:
        assert (exp.games, exp.opponent) == (50000, "focus_fire")  # Sec. IV-A
        assert exp.name == f"{exp.scenario}_{'incremental_' * bool(exp.init_from)}{exp.algo}"
    if exp.init_from:
        start = experiments[exp.init_from]
        assert not start.init_from and start.algo == exp.algo  # same learner (Sec. III-F)
        assert sum(parse_sides(start.scenario)) < sum(parse_sides(exp.scenario))  # from the smaller scenario


def test_the_experiments_play_the_published_runs_precision_and_scrl_train_the_faster_one(experiments):
    # results/ was trained in float64; until the next republish the experiments (the sweep, the
    # ablations, scrl train experiment=...) keep it, and a plain scrl train takes float32
    published = {f.parent.parent.name for f in (EXPERIMENTS.parent / "results" / "runs").glob("*/seed0/identity.json")}
    assert published == PAPER_SIX
    for name in PAPER_SIX:
        assert experiments[name].config.algo.precision == "float64"
        ident = (EXPERIMENTS.parent / "results" / "runs" / name / "seed0" / "identity.json").read_text()
        assert '"precision": "float64"' in ident
    assert config.TrainConfig().algo.precision == "float32"
    cfg, _ = composed(["algo=nfs", "scenario=3v3"])
    assert cfg["algo"]["precision"] == "float32"
    cfg, _ = composed(["experiment=3v3_nfs", "algo.precision=float32"])
    assert cfg["algo"]["precision"] == "float32"  # the command line still decides


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_the_header_is_hydras_then_the_command_that_runs_it(path):
    first, second = path.read_text().splitlines()[:2]
    assert first == "# @package _global_"
    assert second == f"# scrl train experiment={path.stem} seed=0"
    sweep_line = next(ln for ln in path.read_text().splitlines() if "scrl sweep" in ln)
    argv = shlex.split(sweep_line.split("scrl sweep", 1)[1])
    conf.register_configs()
    (job,) = cli.preflight("sweep", argv)
    assert path.stem in job.config.experiments


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_scrl_train_by_hand_runs_exactly_what_the_sweep_runs(path, experiments, tmp_path):
    """`scrl train experiment=X seed=3` and the sweep's command for (X, 3): the same config, the sweep's
    folder; they differ only in the runs root, which the sweep sets to <out>/runs."""
    (run,) = [r for r in sweep.plan(experiments, seeds=4, out=tmp_path) if r.name == f"{path.stem}/seed3"]
    assert run.command[:2] == ("scrl", "train")
    by_sweep, folder = composed(list(run.command[2:]))
    assert folder == run.folder
    by_hand, hand_folder = composed([f"experiment={path.stem}", "seed=3"])
    assert hand_folder == Path("runs") / path.stem / "seed3"
    root = str(tmp_path / "runs")
    assert by_sweep["runs"] == root and by_hand["runs"] == "runs"
    if by_hand["init"] is not None:  # the same seed's run under the same root
        assert by_hand["init"] == f"runs/{experiments[path.stem].init_from}/seed3"
        assert by_sweep["init"] == f"{root}/{experiments[path.stem].init_from}/seed3"
        assert Path(by_sweep["init"]) == next(
            r.folder for r in sweep.plan(experiments, 4, tmp_path) if r.name == run.after
        )
    for job in (by_sweep, by_hand):
        job.pop("runs"), job.pop("init")
    assert by_sweep == by_hand


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_every_command_passes_scrl_trains_own_checks(path, experiments, tmp_path):
    """The planned commands through `scrl train`'s checks (keys, types, values), as it would run them."""
    for run in sweep.plan(sweep.select(experiments, [path.stem]), seeds=2, out=tmp_path, games=100):
        if run.experiment != path.stem:
            continue
        if run.after:  # its init run must be there, finished: a stand-in of what its 3v3 run leaves
            start = tmp_path / "runs" / run.after
            start.mkdir(parents=True, exist_ok=True)
            before = dataclasses.replace(experiments[run.after.split("/")[0]].config, seed=run.seed, games=100)
            folder.write_json(start / folder.IDENTITY_FILE, folder.identity(before, start))
            folder.write_json(start / "summary.json", {"games": 100, "games_target": 100, "complete": True})
        cli.preflight("train", list(run.command[2:]))


def test_a_run_of_scrl_train_lands_where_the_report_and_the_sweep_look(tmp_path):
    """Without an experiment file, the folder follows the settings: <scenario>_<algo>, incremental with init."""
    assert composed(["scenario=3v3", "algo=nfs"])[1] == Path("runs/3v3_nfs/seed0")
    assert composed(["scenario=6v6", "algo=sarsa", "seed=2", f"init={tmp_path}"])[1] == Path(
        "runs/6v6_incremental_sarsa/seed2"
    )
    assert composed(["runs=elsewhere", "algo=nfs"])[1] == Path("elsewhere/3v3_nfs/seed0")


def test_the_sweep_runs_the_papers_six_and_make_baselines_the_ppo_three():
    assert set(config.PAPER_EXPERIMENTS) == PAPER_SIX
    assert set(config.BASELINE_EXPERIMENTS) | PAPER_SIX == {f.stem for f in FILES}
    conf.register_configs()
    (job,) = cli.preflight("sweep", ["dry_run=true"])
    assert job.config.experiments is None  # null: the paper's six (sweep/cli.py prepare)
