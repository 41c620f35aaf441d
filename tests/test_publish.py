"""Published runs keep games.csv.gz (run/publish.py, ``scrl publish``): written deterministically, decompressed byte for
byte, and refused for a run that has not finished (one line, exit 2, nothing changed)."""

from __future__ import annotations

import gzip
import hashlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from fakeruns import bernoulli_games, write_fake_run

from starcraft_rl.run import layout, publish

REPO = Path(__file__).resolve().parent.parent


def snapshot(path: Path) -> dict[str, str]:
    return {str(p.relative_to(path)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(path.rglob("*")) if p.is_file()}


def test_compress_is_deterministic_and_round_trips_exactly(tmp_path):
    a = write_fake_run(tmp_path / "a" / "seed0", bernoulli_games(3000, 0.4, 1))
    plain = (a / "games.csv").read_bytes()
    b = Path(shutil.copytree(a, tmp_path / "b" / "seed0"))
    packed = publish.compress(a)
    assert packed == a / "games.csv.gz" and not (a / "games.csv").exists()
    data = packed.read_bytes()
    # the header: magic, deflate, no flags (no file name), mtime 0, extra flags 2 (level 9)
    assert data[:4] == b"\x1f\x8b\x08\x00" and data[4:8] == b"\x00\x00\x00\x00" and data[8] == 2
    assert gzip.decompress(data) == plain and len(data) < len(plain) / 2
    publish.compress(b)  # another folder, later: the same bytes
    assert (b / "games.csv.gz").read_bytes() == data
    assert publish.decompress(a) == a / "games.csv"
    assert (a / "games.csv").read_bytes() == plain and not (a / "games.csv.gz").exists()
    publish.compress(a)  # and back again: still the same bytes
    assert (a / "games.csv.gz").read_bytes() == data


def test_readers_take_either_file(tmp_path):
    run = write_fake_run(tmp_path / "x" / "seed0", [1, 0, 1, 1])
    assert publish.games_file(run) == run / "games.csv" and layout.games_written(run) == 4
    publish.compress(run)
    assert publish.games_file(run) == run / "games.csv.gz" and layout.games_written(run) == 4
    assert publish.read_games_bytes(run / "games.csv.gz").startswith(b"game,won,")
    assert publish.games_file(tmp_path / "nothing") == tmp_path / "nothing" / "games.csv"


def run_publish(root: Path, *more: str) -> subprocess.CompletedProcess:
    """``scrl publish runs=ROOT more...``, the real command."""
    return subprocess.run([sys.executable, "-m", "starcraft_rl.cli", "publish", f"runs={root}", *more],
                          capture_output=True, text=True, check=False, env={**os.environ, "PYTHONPATH": str(REPO)})


def test_publish_compresses_every_finished_run_and_skips_compressed_ones(tmp_path):
    runs = tmp_path / "runs"
    for seed in range(2):
        write_fake_run(runs / "3v3_nfs" / f"seed{seed}", bernoulli_games(50, 0.5, seed), seed=seed)
    publish.compress(runs / "3v3_nfs" / "seed1")
    result = run_publish(runs)
    assert result.returncode == 0, result.stderr
    assert result.stdout == "compressed 1 runs' games.csv into games.csv.gz; 1 were already compressed\n"
    assert sorted(p.name for p in runs.rglob("games.csv*")) == ["games.csv.gz", "games.csv.gz"]
    before = snapshot(runs)
    assert run_publish(runs).returncode == 0 and snapshot(runs) == before


@pytest.mark.parametrize("kind", ["no summary", "summary short of the games", "torn last row"])
def test_publish_refuses_an_unfinished_run_in_one_line_and_changes_nothing(tmp_path, kind):
    runs = tmp_path / "runs"
    write_fake_run(runs / "3v3_nfs" / "seed0", [1, 0, 1])
    run = write_fake_run(runs / "3v3_nfs" / "seed1", [1, 0, 1, 0], seed=1, complete=kind != "no summary")
    if kind == "summary short of the games":
        with open(run / "games.csv", "a") as f:
            f.write("4,1,0,900,3,0,1.0,0.5\n")
    if kind == "torn last row":
        with open(run / "games.csv", "a") as f:
            f.write("4,1,0,9")
    before = snapshot(runs)
    result = run_publish(runs)
    assert result.returncode == 2 and result.stdout == "" and len(result.stderr.splitlines()) == 1
    assert f"run folder '{run}'" in result.stderr and "only finished runs are published" in result.stderr
    assert snapshot(runs) == before


def test_publish_of_a_folder_without_runs_is_one_line(tmp_path):
    result = run_publish(tmp_path / "nowhere")
    assert result.returncode == 2 and result.stderr.startswith("error: runs=") and len(result.stderr.splitlines()) == 1
    result = run_publish(tmp_path)
    assert result.returncode == 2 and "holds no run folders" in result.stderr


def _runs_with_networks(runs, experiment: str, seeds: int, networks: str):
    """Finished fake runs of ``experiment``, seeds 0..seeds-1, each with a ``networks`` file."""
    for seed in range(seeds):
        folder = write_fake_run(runs / experiment / f"seed{seed}", bernoulli_games(20, 0.5, seed), seed=seed)
        (folder / networks).write_bytes(b"nets")


def test_publish_keeps_the_networks_of_the_seeds_named_only(tmp_path):
    runs = tmp_path / "runs"
    _runs_with_networks(runs, "3v3_nfs", 3, "weights.npz")
    result = run_publish(runs, "weights_seeds=[0]")
    assert result.returncode == 0, result.stderr
    assert sorted(p.parent.name for p in runs.rglob("weights.npz")) == ["seed0"]
    assert result.stdout.splitlines()[-1] == "removed weights.npz from 2 runs (networks kept: seeds 0)"
    bad = run_publish(runs, "weights_seeds=[zero]")
    assert bad.returncode == 2 and bad.stderr.startswith("error: ") and "zero" in bad.stderr
    assert len(bad.stderr.splitlines()) == 1 and (runs / "3v3_nfs" / "seed0" / "weights.npz").exists()


def test_publish_names_the_networks_it_removes_and_says_when_none_are_kept(tmp_path):
    runs = tmp_path / "runs"
    _runs_with_networks(runs, "3v3_ppo", 2, "policy.pt")
    result = run_publish(runs, "weights_seeds=[]")
    assert result.returncode == 0, result.stderr
    assert list(runs.rglob("policy.pt")) == []
    assert result.stdout.splitlines()[-1] == "removed policy.pt from 2 runs (networks kept: none)"
