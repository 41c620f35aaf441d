"""The compiled cache is never stale (starcraft_rl/compile_cache.py), and numba still honours the
private ``_nrt=False`` flag that sim/jit.py relies on."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from numba import njit
from numba.core.errors import NumbaError

import starcraft_rl
from starcraft_rl import compile_cache
from starcraft_rl.compile_cache import cache_base, cache_folder, prune, source_key
from starcraft_rl.sim.game import game_result

PACKAGE = Path(starcraft_rl.__file__).resolve().parent

# plays a scripted duel in a fresh process; prints the results and what numba's cache did
DUEL = """
import json, time
import numpy as np
import starcraft_rl
from starcraft_rl.sim.game import play_scripted_games as fn
from starcraft_rl.sim.scenarios import make_scenario, scenario_array
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.units import unit_table
t = time.perf_counter()
out = fn(0, np.arange(50, dtype=np.int64), scenario_array(make_scenario("3v3")), unit_table(),
         script_index("attack_closest"), script_index("focus_fire"), 2400, True)
"""
# the result row of a finished game (game.py), which inlines rules.count_alive
RESULT = """
import json, time
import numpy as np
import starcraft_rl
from starcraft_rl.sim.battle import ALIVE, N_RESULTS, place_units
from starcraft_rl.sim.game import game_result as fn
from starcraft_rl.sim.units import unit_table
u = place_units([(100.0, 100.0), (130.0, 100.0)], [(300.0, 100.0)], unit_table())
u[1, ALIVE] = 0.0  # blue's second marine is dead
out = np.zeros(N_RESULTS)
t = time.perf_counter()
fn(u, 10, False, out)
"""
REPORT = """
stats = fn.stats
print(json.dumps({"package": starcraft_rl.__file__, "seconds": time.perf_counter() - t,
                  "results": np.asarray(out).tolist(), "cache_path": stats.cache_path,
                  "hits": sum(stats.cache_hits.values()), "misses": sum(stats.cache_misses.values())}))
"""


def _run(code: str, copy: Path, base: Path) -> dict:
    env = dict(os.environ, PYTHONPATH=str(copy), NUMBA_CACHE_DIR=str(base))
    done = subprocess.run([sys.executable, "-c", code + REPORT], env=env, cwd=copy, check=False,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.strip().splitlines()[-1])


def _edit_reaches_the_cached_caller(tmp_path, code: str, module: str, original: str, edited: str):
    """Run ``code`` in a copy of the package (compiles, caches), again (loads), then after
    replacing ``original`` by ``edited`` in ``module``: returns the three reports."""
    copy, base = tmp_path / "src", tmp_path / "numba"
    shutil.copytree(PACKAGE, copy / "starcraft_rl", ignore=shutil.ignore_patterns("__pycache__"))
    first = _run(code, copy, base)
    assert Path(first["package"]).resolve().is_relative_to(copy)
    assert first["misses"] > 0 and Path(first["cache_path"]).is_relative_to(base)

    again = _run(code, copy, base)  # unedited: the compiled code comes from the cache
    assert again["hits"] > 0 and again["misses"] == 0
    assert again["cache_path"] == first["cache_path"]
    assert again["results"] == first["results"]

    path = copy / "starcraft_rl" / module
    text = path.read_text()
    assert text.count(original) == 1
    path.write_text(text.replace(original, edited))
    after = _run(code, copy, base)
    assert after["misses"] > 0 and after["cache_path"] != first["cache_path"]
    return first, again, after


def test_an_edit_in_a_callee_module_reaches_its_cached_caller(tmp_path):
    # numba alone would rerun game.py's cached game_result with the old, inlined count_alive
    original = "        if u[i, ALIVE] == 1.0 and u[i, TEAM] == team:\n            n += 1\n    return n"
    edited = original.replace("u[i, ALIVE] == 1.0 and ", "")  # the dead count too
    first, _, after = _edit_reaches_the_cached_caller(tmp_path, RESULT, "sim/rules.py", original, edited)
    # R_BLUE_ALIVE (column 2): one of two blue marines lives; after the edit both count
    assert first["results"][2] == 1.0 and after["results"][2] == 2.0


@pytest.mark.slow
def test_an_edit_in_a_script_reaches_the_cached_game_loop(tmp_path):
    # numba alone would rerun game.py's cached loop with the old, linked-in attack_closest
    original = "        if j >= 0:\n            attack(u, i, j)\n\n\n@kernel\ndef attack_weakest("
    edited = original.replace("attack(u, i, j)", "move(u, i, u[i, X], u[i, Y])")  # stand still
    first, again, after = _edit_reaches_the_cached_caller(tmp_path, DUEL, "sim/scripts.py", original, edited)
    res = np.array(after["results"])
    assert res[:, 0].max() <= 0.0 and not np.array_equal(res, first["results"])  # blue no longer fights
    assert np.array(first["results"])[:, 0].max() == 1.0
    assert after["seconds"] > 5 * again["seconds"]  # compiled afresh, not loaded


def test_the_key_changes_with_any_source_file(tmp_path):
    root = tmp_path / "pkg"
    (root / "sub").mkdir(parents=True)
    (root / "a.py").write_text("X = 1\n")
    (root / "sub" / "b.py").write_text("Y = 2\n")
    (root / "notes.txt").write_text("ignored")
    key = source_key(root)
    assert len(key) == 16 and source_key(root) == key
    (root / "notes.txt").write_text("still ignored")
    assert source_key(root) == key
    (root / "sub" / "b.py").write_text("Y = 3\n")
    assert source_key(root) != key
    (root / "sub" / "b.py").write_text("Y = 2\n")
    assert source_key(root) == key
    (root / "sub" / "b.py").rename(root / "b.py")  # same bytes, another module
    assert source_key(root) != key


def test_the_cache_lives_under_the_users_folders(tmp_path):
    home = Path.home() / ".cache" / "starcraft_rl" / "numba"
    assert cache_base({}) == home
    assert cache_base({"XDG_CACHE_HOME": str(tmp_path)}) == tmp_path / "starcraft_rl" / "numba"
    assert cache_base({"NUMBA_CACHE_DIR": str(tmp_path)}) == tmp_path  # the user's own: a subfolder of it
    # inherited from a parent process that configured it: the same base, not one level deeper
    assert cache_base({"NUMBA_CACHE_DIR": str(tmp_path / "starcraft_rl-0123456789abcdef")}) == tmp_path
    folder = cache_folder(PACKAGE, {"NUMBA_CACHE_DIR": str(tmp_path)})
    assert folder == tmp_path / f"starcraft_rl-{source_key(PACKAGE)}" and folder.is_dir()
    # a worker process, which inherits NUMBA_CACHE_DIR = folder, lands in the same folder
    assert cache_folder(PACKAGE, {"NUMBA_CACHE_DIR": str(folder)}) == folder


def test_this_process_caches_in_the_folder_of_its_source():
    import numba

    name = compile_cache.FOLDER_PREFIX + source_key()
    assert Path(numba.config.CACHE_DIR).name == name
    assert os.environ["NUMBA_CACHE_DIR"] == numba.config.CACHE_DIR


def test_old_source_versions_are_pruned(tmp_path):
    now = time.time()
    folders = []
    for k in range(12):
        p = tmp_path / f"starcraft_rl-{k:016x}"
        p.mkdir()
        age = 100 * 86400.0 if k == 0 else k * 600.0  # 0: unused for 100 days; 1..11: k x 10 minutes
        os.utime(p, (now - age, now - age))
        folders.append(p)
    mine = tmp_path / "mine"  # not ours: never touched
    mine.mkdir()
    current = folders[11].name
    # 0 is too old; 9 and 10 are beyond the 8 most recent others, but only those idle for min_idle_s go:
    # with 95 minutes, 10 (idle 100 min) goes and 9 (idle 90 min) stays
    removed = prune(tmp_path, current, keep=8, max_age_days=14.0, min_idle_s=95 * 60.0)
    assert sorted(removed) == sorted([folders[0], folders[10]])
    assert all(p.exists() for p in folders[1:10] + [folders[11], mine])
    # with the default idle time (1 h), 9 goes too
    removed = prune(tmp_path, current, keep=8, max_age_days=14.0)
    assert removed == [folders[9]]
    assert prune(tmp_path / "missing", current) == []


# --- numba's private _nrt flag (sim/jit.py compiles every kernel without numba's runtime) ---


def test_numba_still_honours_the_private_nrt_flag():
    # If a numba release drops or ignores _nrt, sim/jit.py's kernels silently change (or stop
    # compiling): fail here, loudly, and revisit jit.py and the numba bound in pyproject.toml.
    def allocates(n):
        return np.zeros(n)

    def adds(a):
        s = 0.0
        for i in range(a.shape[0]):
            s += a[i]
        return s

    with_rt, without = njit(adds), njit(_nrt=False)(adds)  # the flag is accepted
    assert with_rt(np.arange(4.0)) == without(np.arange(4.0)) == 6.0
    # without the runtime, no reference counting (what jit.py turns it off for)
    assert "NRT_" in next(iter(with_rt.inspect_llvm().values()))
    assert "NRT_" not in next(iter(without.inspect_llvm().values()))
    assert njit(allocates)(3).shape == (3,)  # with the runtime, allocating compiles
    with pytest.raises(NumbaError):  # without it, numba refuses: the runtime really is off
        njit(_nrt=False)(allocates)(3)
    assert game_result.targetoptions["_nrt"] is False  # and the simulator's kernels are built so


def test_a_slow_first_call_says_it_compiles_and_a_quick_one_says_nothing():
    import io
    import time as _time

    from starcraft_rl.compile_cache import compiling

    out = io.StringIO()
    with compiling("the simulator", after_s=0.05, file=out):
        _time.sleep(0.3)
    lines = out.getvalue().splitlines()
    assert len(lines) == 2 and lines[0].startswith("compiling the simulator (numba")
    assert lines[1].startswith("compiled the simulator in ")
    quick = io.StringIO()
    with compiling("the simulator", after_s=5.0, file=quick):
        pass
    assert quick.getvalue() == ""


def test_the_warm_up_covers_every_command_that_plays_games(tmp_path):
    """starcraft_rl.warm compiles each command's path (the commands are named in its steps)."""
    from starcraft_rl.warm import steps

    named = " ".join(what for what, _ in steps(tmp_path))
    for command in ("scrl duel", "blue=evader", "algo=sarsa algo.precision=float32", "algo=sarsa algo.precision=float64",
                    "algo=nfs algo.precision=float32", "algo=nfs algo.precision=float64", "scrl evaluate",
                    "scrl replay", "scrl replay run=", "scrl inspect"):
        assert command in named, command
