"""The sweep through Hydra's submitit launcher (its local executor): the cluster path of docs/cluster.md."""

from __future__ import annotations

import importlib.util
import json

import pytest

from starcraft_rl.sweep import main as sweep

SUBMITIT = importlib.util.find_spec("hydra_plugins.hydra_submitit_launcher") is not None
TRAINER = importlib.util.find_spec("starcraft_rl.run.train") is not None and importlib.util.find_spec(
    "starcraft_rl.cli"
)

pytestmark = [
    pytest.mark.skipif(
        not SUBMITIT, reason="hydra-submitit-launcher is not installed (pip install -e '.[cluster]')"
    ),
    pytest.mark.skipif(
        not TRAINER, reason="starcraft_rl.run.train / starcraft_rl.cli (scrl train) not there yet"
    ),
]


def test_a_tiny_sweep_through_submitit_local(tmp_path, capsys):
    """Two multiruns, one after the other: 3v3 Sarsa (2 seeds), then 6v6 incremental Sarsa from them."""
    argv = [
        "--launcher",
        "submitit_local",
        "--launcher-override",
        "hydra.launcher.timeout_min=10",
        "--experiments",
        "6v6_incremental_sarsa",
        "--seeds",
        "2",
        "--games",
        "20",
        "--out",
        str(tmp_path),
    ]
    assert sweep.main(argv) == 0, capsys.readouterr().out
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
    assert sweep.main([*argv, "--no-report"]) == 0
    assert "0 trained, 4 finished before" in capsys.readouterr().out
