"""``scrl``: bad input gives one clear line and exit 2 (no traceback, no files); good input runs;
every config file composes. Most checks call the plain functions; a few run the real command."""

from __future__ import annotations

import dataclasses
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from omegaconf import OmegaConf

from starcraft_rl import cli, conf
from starcraft_rl.config import DuelConfig, TrainConfig, UsageError
from starcraft_rl.run.duel import SUMMARY_FIELDS, run_duel


def scrl(*args: str, cwd) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "starcraft_rl.cli", *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )


def finished_run(folder):
    """A folder that looks like a finished run to the checks (its checkpoint is a stand-in)."""
    (folder / "checkpoints").mkdir(parents=True)
    (folder / "checkpoints" / "last.pt").write_bytes(b"")
    return folder


# --- the real command, in a subprocess ------------------------------------------------------------
@pytest.mark.parametrize(
    ("args", "named"),
    [
        (["duel", "scenario=foo"], "foo"),
        (["duel", "games=-3"], "games=-3"),
        (["duel", "games=many"], "many"),
        (["duel", "red=nobody"], "nobody"),
        (["train", "colour=blue"], "colour"),
    ],
)
def test_bad_input_gives_one_line_exit_2_and_no_files(tmp_path, args, named):
    result = scrl(*args, cwd=tmp_path)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and named in lines[0], result.stderr
    assert "Traceback" not in result.stderr + result.stdout and result.stdout == ""
    assert list(tmp_path.iterdir()) == []


def test_duel_json_is_one_object_and_writes_nothing(tmp_path):
    result = scrl(
        "duel",
        "scenario=3v3",
        "blue=attack_closest",
        "red=focus_fire",
        "games=300",
        "format=json",
        cwd=tmp_path,
    )
    assert result.returncode == 0, result.stderr
    summary = json.loads(result.stdout)
    assert tuple(summary) == SUMMARY_FIELDS and summary["games"] == 300
    assert summary["wins"] + summary["draws"] + summary["losses"] == 300
    assert list(tmp_path.iterdir()) == []


def test_scrl_help_lists_every_command_with_an_example(tmp_path):
    result = scrl("--help", cwd=tmp_path)
    assert result.returncode == 0
    for name in ("duel", "train", "evaluate", "inspect", "report", "replay", "sweep", "ablations", "calibration",
                 "publish"):
        assert f"\n  {name} " in result.stdout and f"e.g. scrl {name}" in result.stdout


# --- in process: cli.main and the plain functions ----------------------------------------------
@pytest.mark.parametrize(
    ("args", "named"),
    [
        (["duel", "scenario=0v3"], "0v3"),
        (["duel", "scenario=3v65"], "3v65"),
        (["duel", "blue=foo"], "focus_fire, builtin"),
        (["duel", "games=1.5"], "games=1.5"),
        (["duel", "workers=0"], "workers=0"),
        (["duel", "progress=perhaps"], "perhaps"),
        (["duel", "nonsense=1"], "allowed: blue"),
        (["duel", "+nonsense=1"], "nonsense"),
        (["duel", "seed=0,1"], "--multirun"),
        (["duel", "--cfg", "everything"], "everything"),
        (["train", "algo=dqn"], "nfs, ppo, sarsa"),
        (["train", "opponent=foo"], "opponent='foo'"),
        (["train", "algo.hidden=0"], "algo.hidden=0"),
        (["train", "algo.precision=float16"], "float64, float32"),
        (["train", "algo.colour=1"], "algo.colour"),
        (["train", "agent.stmr_decay=2"], "agent.stmr_decay"),
        (["train", "-m", "seed=0,1", "scenario=1v0"], "1v0"),
        (["train", "scenario=12v12"], "agent.max_units=6"),
        (["evaluate"], "run is required"),
        (["evaluate", "run=/no/such/run"], "/no/such/run"),
        (["inspect", "unit=6"], "unit=6"),
        (["replay", "opponent=nobody"], "opponent='nobody'"),
        (["replay", "skip=0"], "skip=0"),
        (["replay", "grids_of=9"], "grids_of=9"),
        (["replay", "file=/no/such.npz"], "/no/such.npz"),
        # every enumerated setting, an upper bound on every count, one spelling per scenario
        (["train", "agent.temperature_units=kelvin"], "agent.temperature_units='kelvin' is not one of raw, scaled"),
        (["train", "agent.dead_reward=nobody"], "agent.dead_reward='nobody'"),
        (["duel", "scenario=03v3"], "scenario='03v3': write it 3v3"),
        (["duel", "scenario=3V3"], "scenario='3V3': write it 3v3"),
        (["train", "scenario=6v06"], "write it 6v6"),
        # armies of other types (issue 26): one spelling, playable types only, today's rules only
        (["duel", "scenario=1zealot+3marine_vs_1zergling"], "in the order marine, firebat, vulture, zergling, hydralisk, zealot, dragoon"),
        (["duel", "scenario=3marine_vs_3marine"], "write it 3v3"),
        (["duel", "scenario=3marine_vs_3Zergling"], "write it 3marine_vs_3zergling"),
        (["duel", "scenario=3marine_vs_4zergling", "timing=frame"], "needs timing=engine"),
        (["train", "scenario=3marine_vs_4zergling", "formation=line"], "needs formation=placed"),
        (["duel", "games=10000000000"], "games=10000000000: must be an integer in [1, 1,000,000,000]"),
        (["train", "games=100000000"], "games=100000000"),
        (["duel", "time_limit=1000000"], "time_limit=1000000"),
        (["duel", "red=evader"], "red='evader' plays blue only"),
        (["duel", "blue=nobody"], "blue='nobody' is not one of focus_fire"),
        (["train", "algo.hidden=100000"], "algo.hidden=100000"),
        (["train", "agent.max_units=65"], "agent.max_units=65"),
        (["train", "agent.cell_size=inf"], "agent.cell_size=inf"),
        (["inspect", "frame=100000"], "frame=100000"),
        (["replay", "scenario=64v64", "time_limit=86400"], "GiB"),
        (["replay", "fps=100000"], "fps=100000"),
        # output paths
        (["train", "hydra.run.dir="], "hydra.run.dir='': give the run folder"),
        (["inspect", "out=grids"], "out='grids': give a file name ending in .avif, .eps"),
        (["inspect", "out=grids.xyz"], "out='grids.xyz'"),
        (["inspect", "out="], "out=''"),
        (["replay", "out=replay.txt"], "out='replay.txt': give a .gif, .mp4 or .html file"),
        (["nonsense"], "commands: duel"),
        ([], "no command"),
    ],
)
def test_main_rejects_bad_input_with_one_line(capsys, args, named):
    assert cli.main(args) == 2
    out, err = capsys.readouterr()
    assert out == "" and len(err.strip().splitlines()) == 1 and named in err, err


def test_the_lists_of_allowed_names_are_the_registries():
    from starcraft_rl import config
    from starcraft_rl.learn import LEARNERS
    from starcraft_rl.sim.scripts import SCRIPTS

    assert config.OPPONENTS is SCRIPTS and config.ALGOS is LEARNERS
    assert sorted(p.stem for p in (conf.conf_dir() / "algo").glob("*.yaml")) == sorted(LEARNERS)


def _unwritable(tmp_path):
    """A folder nobody here may write into (as root, a chmod does not stop us: /proc/1 does)."""
    if os.geteuid() == 0:
        return Path("/proc/1")
    folder = tmp_path / "read-only"
    folder.mkdir()
    folder.chmod(0o555)
    return folder


@pytest.mark.parametrize("command", ["train", "inspect", "replay"])
@pytest.mark.parametrize("where", ["through a file", "unwritable", "a folder"])
def test_an_output_path_that_cannot_be_written_is_refused_before_any_work(tmp_path, monkeypatch, capsys, command, where):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "a_file").write_text("x")
    (tmp_path / "a_folder.png").mkdir()
    (tmp_path / "a_folder.gif").mkdir()
    base = {"through a file": tmp_path / "a_file" / "sub", "unwritable": _unwritable(tmp_path) / "sub"}
    if command == "train":
        if where == "a folder":
            (tmp_path / "a_folder").mkdir()
        path = base.get(where, tmp_path / "a_file")
        args = ["train", f"hydra.run.dir={path}"]
        key, said = "hydra.run.dir", {"through a file": "is a file", "unwritable": "cannot write into",
                                      "a folder": "is a file"}[where]
    else:
        suffix = ".png" if command == "inspect" else ".gif"
        path = base[where] / f"out{suffix}" if where in base else tmp_path / f"a_folder{suffix}"
        args = [command, f"out={path}"]
        key, said = "out", {"through a file": "is a file", "unwritable": "cannot write into",
                            "a folder": "is a folder"}[where]
    before = sorted(p.name for p in tmp_path.rglob("*"))
    assert cli.main(args) == 2
    out, err = capsys.readouterr()
    assert out == "" and err.count("\n") == 1 and f"error: {key}=" in err and said in err, err
    assert sorted(p.name for p in tmp_path.rglob("*")) == before and (tmp_path / "a_file").read_text() == "x"


def test_inspect_refuses_a_frame_past_the_end_and_a_dead_unit(tmp_path, monkeypatch, capsys):
    import re

    monkeypatch.chdir(tmp_path)
    old = ["timing=frame", "formation=line"]  # a game in which unit 0 dies (run format 2's rules)
    assert cli.main(["inspect", "frame=80000", "out=g.png", *old]) == 2
    err = capsys.readouterr().err
    end = int(re.search(r"ends at frame (\d+); give frame=0 to \1\n$", err)[1])
    assert cli.main(["inspect", f"frame={end}", "unit=0", "out=g.png", *old]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"unit=0 is dead at frame {end}" in err and "alive then: " in err
    assert list(tmp_path.iterdir()) == []
    assert cli.main(["inspect", "frame=40", "unit=0", "out=g.png"]) == 0  # the README's example
    assert [p.name for p in tmp_path.iterdir()] == ["g.png"]


def test_evaluate_and_replay_name_what_a_published_run_lacks(tmp_path, capsys):
    (tmp_path / "games.csv").write_text("game,won\n0,1\n")
    for command in ("evaluate", "replay"):
        assert cli.main([command, f"run={tmp_path}", "out=r.gif"][: 2 if command == "evaluate" else 3]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "holds the run's games but not its networks" in err
        assert "train it again with the command that made it" in err


def test_a_published_seed_without_networks_is_told_how_to_train_them(tmp_path, capsys):
    """The published sweeps keep seed 0's networks only (make publish): the message names the command
    that trains another seed's again."""
    run = tmp_path / "runs" / "3v3_nfs" / "seed3"
    run.mkdir(parents=True)
    (run / "games.csv.gz").write_bytes(b"")
    assert cli.main(["evaluate", f"run={run}"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "`scrl train experiment=3v3_nfs seed=3` trains them again" in err


def test_duel_prints_its_config_as_hydra_does(capsys):
    assert cli.main(["duel", "scenario=6v6", "games=7", "--cfg", "job"]) == 0
    printed = OmegaConf.create(capsys.readouterr().out)
    assert printed.scenario == "6v6" and printed.games == 7 and printed.blue == "attack_closest"


def test_train_runs_in_a_folder_named_by_scenario_algo_and_seed(capsys):
    assert cli.main(["train", "algo=nfs", "scenario=6v6", "seed=7", "--cfg", "all", "--resolve"]) == 0
    assert "dir: runs/6v6_nfs/seed7" in capsys.readouterr().out  # run/layout.py: <runs>/<experiment>/seed<k>
    assert cli.main(["train", "hydra.run.dir=/tmp/elsewhere", "--cfg", "all", "--resolve"]) == 0
    assert "dir: /tmp/elsewhere" in capsys.readouterr().out


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"games": -1}, "games=-1"),
        ({"games": 0}, "games=0"),
        ({"scenario": "3x3"}, "3x3"),
        ({"blue": "foo"}, "blue='foo'"),
        ({"format": "xml"}, "format='xml'"),
        ({"time_limit": 0}, "time_limit=0"),
        ({"seed": -1}, "seed=-1"),
    ],
)
def test_run_duel_rejects_bad_config(change, message):
    with pytest.raises(UsageError, match=message.replace("(", r"\(")):
        run_duel(dataclasses.replace(DuelConfig(progress=False), **change))


def test_run_duel_summary_adds_up():
    s = run_duel(DuelConfig(games=500, seed=1, progress=False))
    assert tuple(s) == SUMMARY_FIELDS
    assert s["wins"] + s["draws"] + s["losses"] == s["games"] == 500
    assert s["win_rate_low"] <= s["win_rate"] == s["wins"] / 500 <= s["win_rate_high"]
    assert 0 < s["mean_frames"] < 2400 and s["games_per_second"] > 0


# --- every config file composes into its dataclass ------------------------------------------------
def compose(command: str, overrides: list[str]):
    from hydra import compose as hydra_compose
    from hydra import initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    conf.register_configs()
    GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=str(conf.conf_dir()), version_base="1.3"):
        return OmegaConf.to_object(hydra_compose(config_name=command, overrides=overrides))


@pytest.mark.parametrize("command", sorted(cli.COMMANDS))
def test_every_command_config_composes_into_its_dataclass(command, tmp_path):
    overrides = {"evaluate": [f"run={finished_run(tmp_path)}"], "report": [f"runs={tmp_path}"],
                 "publish": [f"runs={tmp_path}"],
                 # its default out= is results/calibration.md, whose folder check() probes: not from a test
                 "calibration": [f"out={tmp_path / 'calibration.md'}"]}.get(command, [])
    obj = compose(command, overrides)
    assert type(obj) is cli.COMMANDS[command].schema
    obj.check()  # the defaults are valid


@pytest.mark.parametrize("algo", conf.algo_choices())
def test_every_algo_file_selects_its_learner(algo):
    cfg = compose("train", [f"algo={algo}"])
    assert isinstance(cfg, TrainConfig) and cfg.algo.name == algo
    cfg.check()


def test_algo_ppo_pays_the_end_reward_to_every_unit_and_a_command_line_overrides_it():
    """conf/algo/ppo.yaml sets agent.end_reward=all (results/baselines/end_reward); the paper's
    learners keep its rule, and agent.end_reward= on the command line still wins over the file."""
    assert compose("train", ["algo=ppo"]).agent.end_reward == "all"
    assert compose("train", ["experiment=6v6_incremental_ppo"]).agent.end_reward == "all"
    assert compose("train", ["algo=ppo", "agent.end_reward=living"]).agent.end_reward == "living"
    for algo in ("sarsa", "nfs"):
        assert compose("train", [f"algo={algo}"]).agent.end_reward == "living"


# --- the thin wrappers hand the typed config to the plain functions ----------------------------
def test_train_gets_its_typed_config_and_hydras_run_folder(tmp_path, monkeypatch, capsys):
    import types

    calls = []
    fake = types.ModuleType("starcraft_rl.run.train")
    fake.train = lambda cfg, run_dir, progress=None: calls.append((cfg, run_dir)) or {}
    monkeypatch.setitem(sys.modules, "starcraft_rl.run.train", fake)
    run_dir = tmp_path / "run"
    assert cli.main(["train", "algo=nfs", "seed=3", "games=10", f"hydra.run.dir={run_dir}"]) == 0
    ((cfg, given),) = calls
    assert isinstance(cfg, TrainConfig) and cfg.algo.name == "nfs" and cfg.seed == 3 and cfg.games == 10
    assert given == run_dir and (run_dir / ".hydra" / "config.yaml").is_file()


def test_evaluate_prints_the_plain_functions_summary(tmp_path, monkeypatch, capsys):
    import types

    fake = types.ModuleType("starcraft_rl.run.evaluate")
    fake.evaluate = lambda cfg, log=None: {"games": cfg.games, "opponent": cfg.opponent}
    fake.check_paths = lambda cfg: None
    monkeypatch.setitem(sys.modules, "starcraft_rl.run.evaluate", fake)
    run = finished_run(tmp_path / "run")
    monkeypatch.chdir(tmp_path)
    assert cli.main(["evaluate", f"run={run}", "games=12", "format=json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"games": 12, "opponent": "builtin"}
    assert list(tmp_path.iterdir()) == [run]


def test_an_input_error_inside_a_command_is_one_line_too(tmp_path, monkeypatch, capsys):
    import types

    def evaluate(cfg, log=None):
        raise ValueError("scenario '12v12' needs more unit slots than the run's networks have (6 a side)")

    fake = types.ModuleType("starcraft_rl.run.evaluate")
    fake.evaluate = evaluate
    fake.check_paths = lambda cfg: None
    monkeypatch.setitem(sys.modules, "starcraft_rl.run.evaluate", fake)
    assert cli.main(["evaluate", f"run={finished_run(tmp_path)}", "scenario=12v12"]) == 2
    out, err = capsys.readouterr()
    assert (
        out == ""
        and err == "error: scenario '12v12' needs more unit slots than the run's networks have (6 a side)\n"
    )


# --- experiment= fixes what its file fixes (issue 28) ------------------------------------------------
@pytest.mark.parametrize(
    ("args", "named"),
    [
        (["experiment=3v3_nfs", "scenario=6v6", "games=10"], "scenario=6v6: experiment=3v3_nfs fixes scenario=3v3"),
        (["experiment=3v3_nfs", "algo=sarsa"], "algo=sarsa: experiment=3v3_nfs fixes algo.name=nfs"),
        (["experiment=3v3_nfs", "algo.name=sarsa"], "experiment=3v3_nfs fixes algo.name=nfs"),
        (["experiment=6v6_incremental_nfs", "init=null"], "init=null: experiment=6v6_incremental_nfs fixes init="),
        (["experiment=3v3_sarsa", "init=/tmp"], "init=/tmp: experiment=3v3_sarsa fixes init=null"),
        (["experiment=6v6_incremental_nfs", "init=elsewhere/3v3_sarsa/seed0"],
         ("fixes init=runs/3v3_nfs/seed0 (its runs are filed as 6v6_incremental_nfs); leave init out (or name "
          "its run of the same seed under another runs root, .../3v3_nfs/seed0)")),
        (["experiment=6v6_incremental_nfs", "init=elsewhere/3v3_nfs/seed1"], "experiment=6v6_incremental_nfs fixes init="),
        (["-m", "experiment=3v3_nfs,6v6_nfs", "scenario=6v6"], "experiment=3v3_nfs fixes scenario=3v3"),
    ],
)
def test_an_override_that_contradicts_the_experiment_is_refused(tmp_path, monkeypatch, capsys, args, named):
    monkeypatch.chdir(tmp_path)
    assert cli.main(["train", *args]) == 2
    out, err = capsys.readouterr()
    assert out == "" and len(err.strip().splitlines()) == 1 and named in err, err
    assert list(tmp_path.iterdir()) == []


def test_what_an_experiment_fixes_comes_from_its_file():
    assert conf.experiment_fixes("3v3_nfs") == {"scenario": "3v3", "algo.name": "nfs", "init": None}
    assert conf.experiment_fixes("6v6_incremental_sarsa")["init"] == "${runs}/3v3_sarsa/seed${seed}"
    for name in conf.experiment_choices():
        assert not set(conf.experiment_fixes(name)) & set(conf.EXPERIMENT_FREE)


@pytest.mark.parametrize(
    "args",
    [
        ["experiment=3v3_nfs", "scenario=3v3", "algo=nfs", "init=null"],  # the file's own values
        ["experiment=3v3_nfs", "games=10", "opponent=builtin", "algo.precision=float32", "seed=3"],
        ["experiment=3v3_sarsa", "agent.end_reward=all", "algo.nfs_window=200", "latency=0"],  # ablations
        ["experiment=6v6_incremental_nfs", "init=runs/3v3_nfs/seed0/"],
        ["experiment=6v6_incremental_nfs", "init=elsewhere/default/3v3_nfs/seed0"],  # another runs root
    ],
)
def test_the_free_keys_and_the_files_own_values_pass(capsys, args):
    assert cli.main(["train", *args, "--cfg", "job"]) == 0, capsys.readouterr().err


# --- output roots: not empty, not the file-system root, not a file (issue 28) ----------------------
@pytest.mark.parametrize(
    ("args", "named"),
    [
        (["train", "runs=", "games=10"], "runs='': give a folder"),
        (["train", "runs=/", "games=10"], "runs='/' is the file-system root"),
        (["train", "runs=//", "games=10"], "runs='//' is the file-system root"),
        (["train", "runs=a_file", "games=10"], "runs='a_file' is a file"),
        (["sweep", "out=/"], "out='/' is the file-system root"),
        (["sweep", "out="], "out='': give a folder"),
        (["sweep", "out=a_file"], "out='a_file' is a file"),
        (["ablations", "runs=/"], "runs='/' is the file-system root"),
        (["ablations", "out=/"], "out='/' is the file-system root"),
        (["ablations", "runs=a_file"], "runs='a_file' is a file"),
        (["report", "runs=.", "out=/"], "out='/' is the file-system root"),
        (["report", "runs=.", "out="], "out='': give a folder"),
        (["report", "runs=.", "out=a_file"], "out='a_file' is a file"),
    ],
)
def test_an_output_root_that_is_empty_the_root_or_a_file_is_refused(tmp_path, monkeypatch, capsys, args, named):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "a_file").write_text("x")
    assert cli.main(args) == 2
    out, err = capsys.readouterr()
    assert out == "" and len(err.strip().splitlines()) == 1 and named in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file"]


# --- the override parser's and OmegaConf's raw errors, as one line that says what to do (issue 28) ------
@pytest.mark.parametrize("value", ["my&file.png", "a[b.png", "a=b.png", "grüße.png"])
def test_a_value_the_grammar_cannot_read_is_told_to_be_quoted(capsys, value):
    assert cli.main(["inspect", f"out={value}"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"out={value}: " in err and f"""on the shell "out='{value}'\"""" in err, err
    assert "Exception" not in err
    # and quoted as it says, the value is read as it is
    assert cli.main(["inspect", f"out='{value}'", "--cfg", "job"]) == 0
    assert OmegaConf.create(capsys.readouterr().out).out == value


@pytest.mark.parametrize(("args", "named"), [(["train", "games=1e4"], "games=10000.0: an integer is expected"),
                                             (["duel", "seed=1.0"], "seed=1.0: an integer is expected"),
                                             (["train", "-m", "seed=0,1.0"], "seed=1.0: an integer is expected")])
def test_an_integer_written_as_a_float_is_one_clean_line(capsys, args, named):
    assert cli.main(args) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and named in err and "merging" not in err, err


def test_a_multirun_puts_its_runs_in_their_folders_and_hydras_multirun_yaml_elsewhere(tmp_path, monkeypatch):
    """-m dropped Hydra's multirun.yaml into the runs root, among the runs (issue 28): the jobs' folders
    are absolute, and Hydra's sweep folder is its default one (multirun/DATE/TIME, ignored by git)."""
    monkeypatch.chdir(tmp_path)
    jobs = cli.preflight("train", ["-m", "seed=0,1", "runs=R"])
    assert [job.run_dir for job in jobs] == [tmp_path / "R" / "3v3_sarsa" / f"seed{k}" for k in (0, 1)]
    conf.register_configs()
    from hydra import compose, initialize_config_dir

    with initialize_config_dir(config_dir=str(conf.conf_dir()), version_base="1.3"):
        cfg = compose("train", overrides=["runs=R"], return_hydra_config=True)
        sweep_dir = Path(str(cfg.hydra.sweep.dir))
    assert sweep_dir.parts[0] == "multirun" and not (tmp_path / sweep_dir).is_relative_to(tmp_path / "R")


def test_run_folder_errors_name_runs_not_hydras_key(tmp_path, monkeypatch, capsys):
    """The documented way to choose a run folder is runs= (and the settings): the errors say so, and
    name hydra.run.dir only where the command line gave it."""
    from starcraft_rl.run import folder

    monkeypatch.chdir(tmp_path)
    run = tmp_path / "R" / "3v3_sarsa" / "seed0"
    run.mkdir(parents=True)
    folder.write_json(run / folder.IDENTITY_FILE, folder.identity(TrainConfig(opponent="builtin"), run))
    assert cli.main(["train", "runs=R"]) == 2
    err = capsys.readouterr().err
    assert "holds another run" in err and "another runs= or seed=" in err and "hydra" not in err, err
    assert cli.main(["train", f"runs={_unwritable(tmp_path)}"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: runs=") and "cannot write into" in err and "hydra" not in err, err


def test_duel_help_lists_every_player_of_the_registry(tmp_path):
    from starcraft_rl.registry import AGENT_PLAYERS, SCRIPTS

    result = scrl("duel", "--help", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    (line,) = [line for line in result.stdout.splitlines() if line.startswith("players: ")]
    listed = [name.split(" (")[0] for name in line.removeprefix("players: ").split(", ")]
    assert listed == [*SCRIPTS, *AGENT_PLAYERS] and len(listed) == 12


@pytest.mark.skipif(not (Path(__file__).resolve().parent.parent / ".git").exists(), reason="not a git checkout")
def test_the_readme_examples_outputs_are_ignored_and_the_published_ones_are_not():
    repo = Path(__file__).resolve().parent.parent
    examples = ["grids.png", "replay.gif", "replay.mp4", "replay.html", "replay.npz"]
    published = ["results/grids.png", "results/replays/3v3_scripted.npz", "results/replays/3v3_scripted.gif"]
    result = subprocess.run(["git", "check-ignore", *examples, *published], cwd=repo, capture_output=True,
                            text=True, check=False)
    assert result.stdout.split() == examples, result.stdout + result.stderr
