"""The sweep through Hydra's submitit launcher (its local executor): the cluster path of docs/cluster.md."""

from __future__ import annotations

import importlib.util
import json

import pytest
from fakeruns import write_fake_run

from starcraft_rl import cli, sweep

SUBMITIT = importlib.util.find_spec("hydra_plugins.hydra_submitit_launcher") is not None


@pytest.mark.skipif(
    not SUBMITIT, reason="hydra-submitit-launcher is not installed (pip install -e '.[cluster]')"
)
def test_a_tiny_sweep_through_submitit_local(tmp_path, capsys):
    """Two multiruns, one after the other: 3v3 Sarsa (2 seeds), then 6v6 incremental Sarsa from them."""
    argv = [
        "launcher=submitit_local",
        'launcher_overrides=["hydra.launcher.timeout_min=10"]',
        "experiments=[6v6_incremental_sarsa]",
        "seeds=2",
        "games=20",
        f"out={tmp_path}",
    ]
    assert cli.main(["sweep", *argv]) == 0, capsys.readouterr().out
    out = capsys.readouterr().out
    assert "hydra/launcher=submitit_local" in out
    for name in ("3v3_sarsa", "6v6_incremental_sarsa"):
        for seed in (0, 1):
            folder = tmp_path / "runs" / name / f"seed{seed}"
            summary = json.loads((folder / "summary.json").read_text())
            assert summary["complete"] and summary["games"] == 20 and summary["seed"] == seed
    init = json.loads((tmp_path / "runs" / "6v6_incremental_sarsa" / "seed1" / "summary.json").read_text())[
        "init"
    ]
    assert init.endswith("3v3_sarsa/seed1")  # each job's init names its own seed's 3v3 run
    assert (tmp_path / "runs" / "3v3_sarsa" / ".submitit").is_dir()  # it did go through submitit
    assert (tmp_path / "table2.md").exists()

    # everything finished: a rerun submits nothing
    assert cli.main(["sweep", *argv, "report=false"]) == 0
    assert "nothing to train, all 4 runs have finished" in capsys.readouterr().out


def test_multirun_commands_for_a_hydra_launcher(tmp_path):
    experiments = sweep.load_experiments(overrides=["games=20"])
    runs = sweep.plan(sweep.select(experiments, ["6v6_incremental_nfs"]), seeds=3, out=tmp_path, games=20)
    first, incremental = sweep.multirun_commands(
        runs, tmp_path, "submitit_local", games=20, launcher_overrides=["hydra.launcher.timeout_min=5"]
    )
    assert first == (
        "scrl",
        "train",
        "-m",
        "experiment=3v3_nfs",
        "seed=0,1,2",
        "games=20",
        f"runs={tmp_path}/runs",
        "hydra/launcher=submitit_local",
        "hydra.launcher.timeout_min=5",
        f"hydra.sweep.dir={tmp_path}/runs/3v3_nfs",
        "hydra.sweep.subdir=seed${seed}",
    )
    assert (
        "experiment=6v6_incremental_nfs" in incremental
    )  # its init is its file's: ${runs}/3v3_nfs/seed${seed}
    assert f"hydra.sweep.dir={tmp_path}/runs/6v6_incremental_nfs" in incremental


def test_only_unfinished_seeds_go_to_the_launcher(tmp_path):
    experiments = sweep.load_experiments(overrides=["games=20"])
    runs = sweep.plan(sweep.select(experiments, ["3v3_sarsa"]), seeds=3, out=tmp_path, games=20)
    write_fake_run(runs[1].folder, [1] * 20, seed=1)  # (a folder of another seed is another run)
    todo = [r for r in runs if sweep.folder_state(r).kind != "finished"]
    (cmd,) = sweep.multirun_commands(todo, tmp_path, "submitit_slurm", games=20)
    assert "seed=0,2" in cmd
