"""This checkout's speed against another commit's, measured in one sitting, interleaved.

``python -m benchmarks.ab [--base COMMIT] [--games N] [--rounds R] [--items ...] [--precisions ...]``
(``make bench-ab BASE=COMMIT``). The default base, ``BEFORE_SPEED_WORK``, is the last commit before the
learner kernels and the random shortcut were rewritten.

Why: this project's development machine changes speed by up to 2x from one day to the next and by
tens of percent from one minute to the next, even in CPU time (a virtual machine whose host is
shared), so two figures taken at different times say little. Here each item (a training run's
first GAMES games for a scenario and learner; a random-against-attack_closest duel) is played by
the base and by this checkout in turn, ROUNDS times, each in a fresh process pinned to one core
with every thread pool at one thread; the best round of each counts (the least disturbed), and
the ratio compares the two best.

The base is checked out into a temporary git worktree (removed at the end) and runs its own code
with its own defaults. If the base predates the command latency and the paper's dead-unit rule
(run identity format 2), this checkout runs with ``latency=0 agent.end_reward=all``, the rules the
base plays, so both play the same games; the last column says whether they did (the SHA-256 of
games.csv, or of the duel's result rows, agree). ``float32`` rows are this checkout's
``algo.precision=float32`` (other numbers by design; a base without the setting has none) against the
base's float64.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from starcraft_rl.compile_cache import FOLDER_PREFIX
from starcraft_rl.run.workers import THREAD_VARIABLES

BEFORE_SPEED_WORK = "e0a6c9f"
"""the code just before the speed work (learner kernels, float32, the random shortcut): the base
the speed figures of docs/speed.md and benchmarks/learn.py compare with"""
ITEMS = ("3v3-sarsa", "3v3-nfs", "6v6-sarsa", "6v6-nfs", "duel", "mirror-3v3", "mirror-6v6")
"""training runs; the duel (random against attack_closest, 3v3); focus_fire against itself from mirrored
starts. Each row gives games a second and frames a second (a change of the rules changes how long a
game lasts, so only frames compare then)"""
SCRIPTED = {"duel": {"scenario": "3v3", "mirror": False, "blue": "random", "red": "attack_closest"},
            "mirror-3v3": {"scenario": "3v3", "mirror": True, "blue": "focus_fire", "red": "focus_fire"},
            "mirror-6v6": {"scenario": "6v6", "mirror": True, "blue": "focus_fire", "red": "focus_fire"}}
PRECISIONS = ("float64", "float32")
DUEL_GAMES = 50000

# One measurement, run in a fresh interpreter inside the tree it measures (PYTHONPATH); prints one
# JSON line. Written against the APIs every version since BEFORE_SPEED_WORK has (run.train.train,
# sim.game.play_scripted_games), probing the settings a version may lack.
CHILD = r'''
import dataclasses, hashlib, inspect, json, os, sys, tempfile, time
from pathlib import Path
os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
spec = json.loads(sys.argv[1])
from starcraft_rl.config import AgentConfig, LearnerConfig, TrainConfig
has = {"latency": "latency" in {f.name for f in dataclasses.fields(TrainConfig)},
       "end_reward": "end_reward" in {f.name for f in dataclasses.fields(AgentConfig)},
       "precision": "precision" in {f.name for f in dataclasses.fields(LearnerConfig)}}
if spec["what"] == "probe":
    import starcraft_rl
    has["package"] = os.path.dirname(os.path.abspath(starcraft_rl.__file__))
    print(json.dumps(has))
    sys.exit(0)
if spec["what"] == "duel":
    import numpy as np
    from starcraft_rl.sim.game import play_scripted_games
    from starcraft_rl.sim.scenarios import make_scenario, scenario_array
    from starcraft_rl.sim.scripts import script_index
    from starcraft_rl.sim.units import unit_table
    scenario, mirror = spec.get("scenario", "3v3"), spec.get("mirror", False)
    blue, red = script_index(spec.get("blue", "random")), script_index(spec.get("red", "attack_closest"))
    latency = 0 if spec["old_rules"] else 2
    params = inspect.signature(play_scripted_games.py_func).parameters
    try:  # a version with one bundle of a game's settings: its own defaults (timing, formation)
        from starcraft_rl.sim.scenarios import game_of
        from starcraft_rl.sim.settings import GameSettings
        args = [game_of(GameSettings(scenario, mirror=mirror, latency=latency)), blue, red, True]
    except ImportError:
        sc, table = scenario_array(make_scenario(scenario, mirror=mirror)), unit_table()
        if "game" in params:  # a version whose loops read the game's settings as one bundle (sim/settings.py)
            from starcraft_rl.sim.settings import Game
            args = [Game(sc, table, 2400, latency), blue, red, True]
        else:
            args = [sc, table, blue, red, 2400, True]
            if "latency" in params:
                args.append(latency)
    play_scripted_games(0, np.arange(50, dtype=np.int64), *args)
    c0 = time.process_time()
    out = play_scripted_games(0, np.arange(spec["games"], dtype=np.int64), *args)
    cpu = time.process_time() - c0
    print(json.dumps({"games_per_second": spec["games"] / cpu, "frames_per_second": float(out[:, 1].sum()) / cpu,
                      "digest": hashlib.sha256(out.tobytes()).hexdigest()}))
    sys.exit(0)
from starcraft_rl.run.train import train
kw = {}
if spec["old_rules"]:
    if has["latency"]:
        kw["latency"] = 0
    if has["end_reward"]:
        kw["agent"] = AgentConfig(end_reward="all")
algo = {"name": spec["algo"]}
if has["precision"]:  # always named: the default changed (float32 since 2026-12-20)
    algo["precision"] = spec["precision"]
elif spec["precision"] != "float64":
    sys.exit(f"this version has no algo.precision: it computes in float64 only, not {spec['precision']}")
def cfg(n):
    return TrainConfig(scenario=spec["scenario"], algo=LearnerConfig(**algo), games=n, progress=False,
                       checkpoint_every=min(1000, n), **kw)
with tempfile.TemporaryDirectory() as d:
    train(cfg(min(50, spec["games"])), Path(d) / "warm")
    c0 = time.process_time()
    train(cfg(spec["games"]), Path(d) / "run")
    cpu = time.process_time() - c0
    games_csv = (Path(d) / "run" / "games.csv").read_bytes()
    digest = hashlib.sha256(games_csv).hexdigest()
    frames = sum(int(line.split(b",")[3]) for line in games_csv.splitlines()[1:])
print(json.dumps({"games_per_second": spec["games"] / cpu, "frames_per_second": frames / cpu, "digest": digest,
                  "precision": getattr(cfg(1).algo, "precision", "float64")}))
'''


class BenchError(Exception):
    pass


def _env(tree: Path) -> dict:
    """The environment of a measurement on ``tree``: its code first on the path, one thread per pool,
    and numba's cache as a fresh shell would choose it (a per-version folder that importing this
    package set here would hold another tree's code, or send a base without that mechanism there)."""
    env = dict(os.environ, PYTHONPATH=str(tree))
    for name in THREAD_VARIABLES:
        env[name] = "1"
    if Path(env.get("NUMBA_CACHE_DIR", "")).name.startswith(FOLDER_PREFIX):
        del env["NUMBA_CACHE_DIR"]
    return env


def measure(tree: Path, spec: dict) -> dict:
    """One measurement in a fresh interpreter on ``tree``'s code (its last output line, parsed)."""
    p = subprocess.run([sys.executable, "-c", CHILD, json.dumps(spec)], env=_env(tree), cwd=tree,
                       check=False, capture_output=True, text=True)
    lines = p.stdout.strip().splitlines()
    if p.returncode != 0 or not lines:
        tail = (p.stderr.strip().splitlines() or ["no output"])[-1]
        raise BenchError(f"measuring {spec} in {tree} failed: {tail}")
    return json.loads(lines[-1])


def _repo_root() -> Path:
    return Path(__file__).resolve().parent.parent


def resolve_commit(commit: str, repo: Path) -> str:
    p = subprocess.run(["git", "-C", str(repo), "rev-parse", "--verify", "--quiet", f"{commit}^{{commit}}"],
                       check=False, capture_output=True, text=True)
    if p.returncode != 0:
        raise BenchError(f"--base '{commit}' is not a commit of this repository ({repo})")
    return p.stdout.strip()


def _ran_in(result: dict, precision: str, tree: Path) -> None:
    """A training measurement reports the precision its run computed in: it must be the one asked
    for (a version whose default differs would otherwise measure its default under another name)."""
    if "precision" in result and result["precision"] != precision:
        raise BenchError(f"{tree}: a run asked for {precision} computed in {result['precision']}")


def compare(base_tree: Path, head_tree: Path, items, precisions, games: int, rounds: int, duel_games: int,
            report=print) -> list[dict]:
    """Interleaved rounds of every item on both trees; one row per item and precision."""
    probes = {}
    for tree in (base_tree, head_tree):  # each tree's processes must run that tree's code
        probes[tree] = measure(tree, {"what": "probe"})
        if not Path(probes[tree]["package"]).resolve().is_relative_to(Path(tree).resolve()):
            raise BenchError(f"processes on {tree} import starcraft_rl from {probes[tree]['package']}, not from that tree")
    old_rules = not probes[base_tree]["latency"]
    rows = []
    for item in items:
        if item in SCRIPTED:
            variants = [("float64", {"what": "duel", "games": duel_games, "old_rules": old_rules, **SCRIPTED[item]})]
        else:
            scenario, algo = item.split("-")
            variants = [(p, {"what": "train", "scenario": scenario, "algo": algo, "games": games,
                             "precision": p, "old_rules": old_rules}) for p in precisions]
        best: dict = {}
        for _ in range(rounds):
            base = measure(base_tree, {**variants[0][1], "precision": "float64"})
            _ran_in(base, "float64", base_tree)
            best["base"] = max(best.get("base", 0.0), base["games_per_second"])
            best["base_f"] = max(best.get("base_f", 0.0), base.get("frames_per_second", 0.0))
            best["base_digest"] = base["digest"]
            for precision, spec in variants:
                head = measure(head_tree, spec)
                _ran_in(head, precision, head_tree)
                best[precision] = max(best.get(precision, 0.0), head["games_per_second"])
                best[precision + "_f"] = max(best.get(precision + "_f", 0.0), head.get("frames_per_second", 0.0))
                best[precision + "_digest"] = head["digest"]
        for precision, _ in variants:
            row = {"item": item, "precision": precision if item not in SCRIPTED else "-", "base": best["base"],
                   "head": best[precision], "ratio": best[precision] / best["base"],
                   "base_frames": best["base_f"], "head_frames": best[precision + "_f"],
                   "frames_ratio": best[precision + "_f"] / best["base_f"] if best["base_f"] else float("nan"),
                   "same_games": best[precision + "_digest"] == best["base_digest"]}
            rows.append(row)
            report(f"  {row['item']:10s} {row['precision']:8s} {row['base']:9.0f} {row['head']:9.0f} "
                   f"{row['ratio']:6.2f}x {row['base_frames']:11.0f} {row['head_frames']:11.0f} "
                   f"{row['frames_ratio']:6.2f}x  {'yes' if row['same_games'] else 'no'}")
    return rows


def main(argv: list[str] | None = None) -> int:
    """``argv``: the options (none under benchmarks.run: the defaults)."""
    ap = argparse.ArgumentParser(prog="python -m benchmarks.ab", description=__doc__.split("\n\n")[0])
    ap.add_argument("--base", default=BEFORE_SPEED_WORK, help=f"commit to compare with (default {BEFORE_SPEED_WORK})")
    ap.add_argument("--games", type=int, default=2000, help="games of each training run (default 2000)")
    ap.add_argument("--duel-games", type=int, default=DUEL_GAMES, help=f"games of the duel (default {DUEL_GAMES})")
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds; the best counts (default 3)")
    ap.add_argument("--items", nargs="+", default=list(ITEMS), metavar="ITEM", help=f"of {', '.join(ITEMS)}")
    ap.add_argument("--precisions", nargs="+", default=list(PRECISIONS), metavar="P", help="float64 float32")
    args = ap.parse_args(argv or [])
    try:
        for name, value, allowed in (("--items", args.items, ITEMS), ("--precisions", args.precisions, PRECISIONS)):
            bad = [v for v in value if v not in allowed]
            if bad:
                raise BenchError(f"{name} '{bad[0]}' is not one of {', '.join(allowed)}")
        for name in ("games", "duel_games", "rounds"):
            if getattr(args, name) < 1:
                raise BenchError(f"--{name.replace('_', '-')} {getattr(args, name)} must be at least 1")
        repo = _repo_root()
        commit = resolve_commit(args.base, repo)
        with tempfile.TemporaryDirectory(prefix="scrl-ab-") as d:
            base_tree = Path(d) / "base"
            subprocess.run(["git", "-C", str(repo), "worktree", "add", "--detach", "--quiet", str(base_tree), commit],
                           check=True, capture_output=True)
            try:
                print(f"base {args.base} ({commit[:12]}) against this checkout ({repo}), "
                      f"best of {args.rounds} interleaved rounds, games/s and frames/s by CPU time on one core")
                print(f"  {'item':10s} {'precision':8s} {'base g/s':>9s} {'head g/s':>9s} {'ratio':>7s} "
                      f"{'base f/s':>11s} {'head f/s':>11s} {'ratio':>7s}  same games")
                compare(base_tree, repo, args.items, args.precisions, args.games, args.rounds, args.duel_games)
            finally:
                subprocess.run(["git", "-C", str(repo), "worktree", "remove", "--force", str(base_tree)],
                               check=False, capture_output=True)
                shutil.rmtree(base_tree, ignore_errors=True)
    except BenchError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
