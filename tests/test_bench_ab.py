"""benchmarks/ab.py: the same-sitting comparison with another commit (on tiny budgets, with this
checkout as both sides, so nothing is checked out or compiled anew)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from benchmarks import ab

REPO = Path(__file__).resolve().parent.parent


def test_compare_same_tree_plays_the_same_games():
    lines = []
    rows = ab.compare(REPO, REPO, ["3v3-sarsa", "duel", "mirror-6v6"], ["float64"], games=20, rounds=1,
                      duel_games=200, report=lines.append)
    assert [(r["item"], r["precision"]) for r in rows] == [("3v3-sarsa", "float64"), ("duel", "-"), ("mirror-6v6", "-")]
    for r in rows:
        # two fresh processes on the same code and seed: the same games.csv / duel results
        assert r["same_games"], r
        assert r["base"] > 0 and r["head"] > 0 and abs(r["ratio"] - r["head"] / r["base"]) < 1e-12
        # a game lasts 100 frames or more: frames a second are games a second times that
        assert r["head_frames"] > 100 * r["head"] and abs(r["frames_ratio"] - r["head_frames"] / r["base_frames"]) < 1e-12
    assert len(lines) == 3 and "yes" in lines[0]


@pytest.mark.parametrize("precision", ["float64", "float32"])
def test_a_training_measurement_runs_in_the_precision_it_names(precision):
    # the default precision is float32 now: a float64 row must still compute in float64
    spec = {"what": "train", "scenario": "3v3", "algo": "sarsa", "games": 5, "precision": precision,
            "old_rules": False}
    assert ab.measure(REPO, spec)["precision"] == precision
    with pytest.raises(ab.BenchError, match="asked for float64 computed in float32"):
        ab._ran_in({"precision": "float32"}, "float64", REPO)


def test_bad_base_is_one_line_and_exit_2():
    p = subprocess.run([sys.executable, "-m", "benchmarks.ab", "--base", "no-such-commit-xyz"], cwd=REPO,
                       check=False, capture_output=True, text=True)
    assert p.returncode == 2
    assert p.stderr.strip().splitlines() == [
        f"error: --base 'no-such-commit-xyz' is not a commit of this repository ({REPO})"]
    assert "Traceback" not in p.stderr


def test_bad_item_is_one_line_and_exit_2():
    p = subprocess.run([sys.executable, "-m", "benchmarks.ab", "--items", "9v9-sarsa"], cwd=REPO,
                       check=False, capture_output=True, text=True)
    assert p.returncode == 2
    assert p.stderr.strip() == f"error: --items '9v9-sarsa' is not one of {', '.join(ab.ITEMS)}"


def test_ab_is_opt_in_under_benchmarks_run():
    from benchmarks import run

    assert "ab" in run.benchmark_names() and "ab" in run.OPT_IN
