"""Replays (issue 6): a recording is the game it records, frame for frame; the renderers write one
picture per drawn frame; a missing or damaged recording, a bad script or a run without networks
gives one clear line."""

from __future__ import annotations

import dataclasses
import json
import math
import os
import shutil
import subprocess
import zipfile

import numpy as np
import pytest
from PIL import Image

from starcraft_rl import cli
from starcraft_rl.agent.params import agent_params
from starcraft_rl.config import AgentConfig, ReplayConfig
from starcraft_rl.learn.qnet import init_weights
from starcraft_rl.run import checkpoint
from starcraft_rl.run.evaluate import play_policy
from starcraft_rl.sim import battle as B
from starcraft_rl.sim.game import play_scripted_games
from starcraft_rl.sim.scenarios import make_scenario, scenario_array
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.settings import Game, GameSettings
from starcraft_rl.sim.units import unit_table
from starcraft_rl.viz.inspect import battle_at
from starcraft_rl.viz.replay import RecordingError, record, render, replay


def _final_summary(u: np.ndarray) -> tuple:
    alive = u[:, B.ALIVE] == 1.0
    blue = u[:, B.TEAM] == B.BLUE
    return (int((alive & blue).sum()), int((alive & ~blue).sum()),
            float(u[alive & blue, B.HP].sum()), float(u[alive & ~blue, B.HP].sum()))


def _assert_last_frame_is_the_result(rec):
    r = rec.result
    nb, nr, hb, hr = _final_summary(rec.battle[-1])
    assert rec.frames == int(r[B.R_FRAMES])
    assert (nb, nr, hb, hr) == (r[B.R_BLUE_ALIVE], r[B.R_RED_ALIVE], r[B.R_BLUE_HP], r[B.R_RED_HP])


# --- recording ----------------------------------------------------------------------------------
def test_scripted_recording_is_the_simulators_game():
    rec = record.record_scripted(GameSettings("3v3", latency=0), "focus_fire", "builtin", seed=0, game=2)
    sc = scenario_array(make_scenario("3v3"))
    expected = play_scripted_games(0, np.array([2]), Game(sc, unit_table(), 2400, 0), script_index("focus_fire"),
                                   script_index("builtin"))[0]
    np.testing.assert_array_equal(rec.result, expected)
    _assert_last_frame_is_the_result(rec)
    final, _, _, frames = battle_at(GameSettings("3v3", latency=0), 0, 2, 10**6, "focus_fire", "builtin")  # an independent loop
    assert frames == rec.frames
    np.testing.assert_array_equal(rec.battle[-1], final)
    again = record.record_scripted(GameSettings("3v3", latency=0), "focus_fire", "builtin", seed=0, game=2)
    np.testing.assert_array_equal(again.battle, rec.battle)
    np.testing.assert_array_equal(again.events, rec.events)
    start = rec.battle[0]
    assert (start[:, B.ALIVE] == 1).all() and (start[:, B.HP] == 40).all() and (start[:, B.ORDER] == 0).all()


@pytest.mark.parametrize(("scenario", "blue", "red"), [("3v3", "focus_fire", "builtin"), ("6v6", "kiter", "random"),
                                                       ("5v6", "attack_weakest", "attack_closest"),
                                                       ("2marine+1firebat+1vulture_vs_2zealot+1dragoon", "builtin", "builtin"),
                                                       ("3marine_vs_2vulture+2zergling+1hydralisk", "focus_fire", "builtin")])
def test_events_rebuilt_from_the_battle_are_the_simulators(scenario, blue, red):
    rec = record.record_scripted(GameSettings(scenario, latency=0), blue, red, seed=4, game=1)
    assert rec.events[:, :, B.SHOTS].sum() > 0 and rec.events[:, :, B.DIED].sum() > 0
    table = unit_table(make_scenario(scenario).table_types)
    np.testing.assert_array_equal(record.events_from_battle(rec.battle, table), rec.events)


def test_every_unit_type_has_a_mark_and_renders(tmp_path):
    from starcraft_rl.sim.settings import UNIT_NAMES

    assert tuple(render.TYPE_MARKS) == UNIT_NAMES and len(set(render.TYPE_MARKS.values())) == len(UNIT_NAMES)
    rec = record.record_scripted(GameSettings("1marine+1firebat+1vulture_vs_1zergling+1hydralisk+1zealot+1dragoon",
                                              time_limit=20, latency=0), "builtin", "builtin", seed=0, game=0)
    assert render.unit_labels(rec) == ["0m", "1fb", "2vu", "3zl", "4hy", "5zt", "6dg"]
    assert render.render(rec, tmp_path / "all.gif", fps=12, skip=5) > 0 and (tmp_path / "all.gif").stat().st_size > 0


def _run_folder(tmp_path, scenario="3v3"):
    """A run folder holding random networks (output weights too, so that the agent's choices vary)."""
    agent = AgentConfig()
    d = agent_params(agent).input_size
    weights = tuple(np.ascontiguousarray(a) for a in init_weights(d, 8, 5, 1.0, output_scale=1.0))
    run = tmp_path / "run"
    checkpoint.save(run / "checkpoints" / "last.pt", weights, 10,
                    {"scenario": scenario, "agent": dataclasses.asdict(agent)})
    return run, weights, agent


def test_agent_recording_replays_to_the_same_final_state(tmp_path):
    run, weights, agent = _run_folder(tmp_path)
    cfg = ReplayConfig(run=str(run), scenario="3v3", opponent="focus_fire", seed=3, game=0,
                       out=str(tmp_path / "a.npz"))
    first = record.load(replay(cfg))
    second = record.load(replay(dataclasses.replace(cfg, out=str(tmp_path / "b.npz"))))
    np.testing.assert_array_equal(first.battle, second.battle)
    np.testing.assert_array_equal(first.result, second.result)
    # recording does not change the game: the same as evaluate's greedy play of game 0
    np.testing.assert_array_equal(first.result, play_policy(weights, agent, GameSettings("3v3"), "focus_fire",
                                                            1, 3)[0])
    _assert_last_frame_is_the_result(first)
    assert first.header["players"]["blue"] == {"kind": "run", "run": str(run), "policy": "greedy"}
    assert first.header["players"]["red"]["name"] == "focus_fire"
    orders = first.battle[1:, :3, B.ORDER]
    assert (orders == B.ORDER_ATTACK).any()
    assert (first.events[:, :3, B.SHOTS] > 0).any()


def test_a_saved_recording_loads_unchanged(tmp_path):
    rec = record.record_scripted(GameSettings("6v6", latency=0), "kiter", "builtin", seed=1, game=0)
    back = record.load(record.save(rec, tmp_path / "r.npz"))
    for name in ("battle", "events", "result"):
        np.testing.assert_array_equal(getattr(back, name), getattr(rec, name))
    assert back.header == json.loads(json.dumps(rec.header))
    assert back.header["scenario"]["width"] == make_scenario("6v6").width and back.header["seed"] == 1


LATER_5 = ("flingy_speed", "vel_x", "vel_y")
LATER_4 = ("hit_next", "bullet_x", "bullet_y", "bullet_speed", *LATER_5)


@pytest.mark.parametrize("fmt, later", [(2, ("shields", "walk_phase", "hits_left", *LATER_4)),
                                        (3, ("walk_phase", "hits_left", *LATER_4)), (4, LATER_4), (5, LATER_5)])
def test_a_format_2_3_4_or_5_recording_loads_with_the_later_fields_zero(tmp_path, fmt, later):
    # format 2 (before the shields field), 3 (before the walk phase and the hits to come), 4 (before
    # the firebat's next flame and the dragoon's flying shot) and 5 (before the vulture's flingy
    # movement; issue 26): the battle's first 28, 29, 31 or 35 fields
    n_fields = (record.FORMAT_2_FIELDS, record.FORMAT_3_FIELDS, record.FORMAT_4_FIELDS, record.FORMAT_5_FIELDS)[fmt - 2]
    rec = record.record_scripted(GameSettings("3v3", time_limit=60, latency=0), "focus_fire", "builtin", seed=2, game=0)
    path = tmp_path / "old.npz"
    header = {**rec.header, "frames": rec.frames, "format": fmt, "fields": list(record.FIELD_NAMES[:n_fields])}
    if fmt < 4:
        del header["scenario"]["types"]
    np.savez_compressed(path, header=np.array(json.dumps(header)), battle=rec.battle[:, :, :n_fields],
                        events=rec.events, result=rec.result)
    back = record.load(path)
    assert record.FIELD_NAMES[n_fields:] == later and not rec.battle[:, :, n_fields:].any()
    np.testing.assert_array_equal(back.battle, rec.battle)
    assert back.header["fields"] == list(record.FIELD_NAMES) and back.scenario.types == ((), (), rec.scenario.types,
                                                                                       rec.scenario.types)[fmt - 2]


# --- rendering ----------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def short_game():
    return record.record_scripted(GameSettings("3v3", time_limit=40, latency=0), "focus_fire", "builtin", seed=0, game=0)


@pytest.mark.parametrize(("skip", "grids_of"), [(1, None), (3, None), (7, 0)])
def test_gif_has_one_frame_per_drawn_frame(tmp_path, short_game, skip, grids_of):
    out = tmp_path / "g.gif"
    n = render.render(short_game, out, fps=12, skip=skip, grids_of=grids_of)
    states = short_game.frames + 1
    assert n == math.ceil((states - 1) / skip) + 1 == len(render.frame_indices(states, skip))
    with Image.open(out) as im:
        assert im.n_frames == n
        assert im.size == render.FramePainter(short_game, grids_of).size


def test_gif_frames_show_the_units_where_they_are(tmp_path, short_game):
    out = tmp_path / "g.gif"
    render.render(short_game, out, fps=12, skip=5)
    painter = render.FramePainter(short_game)
    blue = render._COLOURS[render.BLUE_UNIT]
    with Image.open(out) as im:
        for k, f in enumerate(render.frame_indices(short_game.frames + 1, 5)):
            im.seek(k)
            rgb = im.convert("RGB")
            pixels = np.asarray(rgb)
            for i in range(3):  # blue's units at their recorded positions (frames composed in order)
                x, y = painter._xy(short_game.battle[f, i, B.X], short_game.battle[f, i, B.Y])
                box = pixels[int(y) - 8: int(y) + 9, int(x) - 6: int(x) + 7]
                assert (box == blue).all(axis=2).mean() > 0.6, (f, i)


def test_a_recording_renders_again_the_same(tmp_path):
    cfg = ReplayConfig(scenario="3v3", blue="focus_fire", red="builtin", seed=0, time_limit=60,
                       out=str(tmp_path / "direct.gif"))
    replay(cfg)
    assert (tmp_path / "direct.npz").is_file()
    again = replay(ReplayConfig(file=str(tmp_path / "direct.npz"), out=str(tmp_path / "again.gif")))
    assert again.read_bytes() == (tmp_path / "direct.gif").read_bytes()
    assert not (tmp_path / "again.npz").exists()


def test_html_player_embeds_every_frame_and_its_script_runs(tmp_path, short_game):
    out = tmp_path / "p.html"
    n = render.render(short_game, out, fps=12, skip=2, grids_of=1)
    text = out.read_text()
    assert "http" not in text.split("<script>")[1]  # nothing fetched
    data = json.loads(text.split("const D = ")[1].split(";\nconst H")[0])
    assert len(data["frames"]) == n == len(render.frame_indices(short_game.frames + 1, 2))
    assert len(data["frames"][0]["grids"]) == 9
    node = shutil.which("node")
    if node is None:
        pytest.skip("node is not installed: the player's script is not run")
    script = text.split("<script>")[1].split("</script>")[0]
    stub = """
const ctx = new Proxy({}, {get: (t, k) => k in t ? t[k] : () => {}, set: (t, k, v) => (t[k] = v, true)});
const els = {};
const document = {getElementById: id => els[id] || (els[id] = {style: {}, getContext: () => ctx, value: '1'})};
let frames = 0;
function requestAnimationFrame(f) { if (frames++ < 3) f(1e6 * frames); }
"""
    tail = "\nfor (let i = 0; i < N; i++) draw(i);\nconsole.log('drew ' + N);\n"
    (tmp_path / "player.js").write_text(stub + script + tail)
    done = subprocess.run([node, str(tmp_path / "player.js")], capture_output=True, text=True,
                          timeout=60, check=False)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().endswith(f"drew {n}")


def test_mp4_frames_are_piped_to_ffmpeg(tmp_path, short_game, monkeypatch):
    """With a stand-in ffmpeg that keeps its input: every drawn frame arrives, as raw RGB."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    fake = bin_dir / "ffmpeg"
    fake.write_text('#!/bin/sh\nfor last; do :; done\ncat > "$last"\n')
    fake.chmod(0o755)
    monkeypatch.setenv("PATH", f"{bin_dir}{os.pathsep}{os.environ['PATH']}")
    out = tmp_path / "v.mp4"
    n = render.render(short_game, out, fps=24, skip=4)
    w, h = render.FramePainter(short_game).size
    assert w % 2 == 0 and h % 2 == 0
    assert out.stat().st_size == n * w * h * 3


# --- bad input ----------------------------------------------------------------------------------
def _damaged(tmp_path, kind: str):
    path = tmp_path / f"{kind}.npz"
    good = record.save(record.record_scripted(GameSettings("3v3", time_limit=30, latency=0), "focus_fire", "focus_fire", 0, 0),
                       tmp_path / "good.npz")
    if kind == "garbage":
        path.write_bytes(b"this is not a recording")
    elif kind == "truncated":
        path.write_bytes(good.read_bytes()[: good.stat().st_size // 2])
    elif kind == "no_header":
        np.savez_compressed(path, battle=np.zeros((2, 6, B.N_FIELDS)))
    elif kind == "wrong_shape":
        with np.load(good) as z:
            arrays = dict(z)
        arrays["battle"] = arrays["battle"][:-3]
        np.savez_compressed(path, **arrays)
    elif kind == "pickled":
        np.savez(path, header=np.array([{"format": 1}], dtype=object))
    return path


@pytest.mark.parametrize("kind", ["garbage", "truncated", "no_header", "wrong_shape", "pickled"])
def test_a_damaged_recording_gives_a_clear_error(tmp_path, kind):
    path = _damaged(tmp_path, kind)
    with pytest.raises(RecordingError, match="damaged or not a starcraft_rl replay recording") as e:
        record.load(path)
    assert len(str(e.value).splitlines()) == 1 and str(path) in str(e.value)


def test_a_missing_recording_gives_a_clear_error(tmp_path):
    with pytest.raises(RecordingError, match="does not exist"):
        record.load(tmp_path / "nothing.npz")


@pytest.mark.parametrize(
    ("args", "named"),
    [
        (["file={tmp}/nothing.npz"], "does not exist"),
        (["file={tmp}/garbage.npz"], "is damaged"),
        (["run={tmp}"], "holds no checkpoint"),
        (["opponent=nobody"], "opponent='nobody'"),
        (["blue=nobody"], "blue='nobody'"),
        (["grids_of=6"], "grids_of=6"),
        (["skip=0"], "skip=0"),
        (["out={tmp}/x.png"], ".gif, .mp4 or .html"),
    ],
)
def test_scrl_replay_rejects_bad_input_with_one_line(tmp_path, capsys, args, named):
    (tmp_path / "garbage.npz").write_bytes(b"PK\x03\x04 not really")
    argv = ["replay", *(a.format(tmp=tmp_path) for a in args)]
    if not any(a.startswith("out=") for a in argv):
        argv.append(f"out={tmp_path}/r.gif")
    assert cli.main(argv) == 2
    out, err = capsys.readouterr()
    assert out == "" and len(err.strip().splitlines()) == 1 and named in err, err
    assert not (tmp_path / "r.gif").exists()


def test_a_damaged_checkpoint_gives_one_line(tmp_path, capsys):
    (tmp_path / "checkpoints").mkdir()
    (tmp_path / "checkpoints" / "last.pt").write_bytes(b"nonsense")
    assert cli.main(["replay", f"run={tmp_path}", f"out={tmp_path}/r.gif"]) == 2
    assert "damaged" in capsys.readouterr().err


def test_zip_without_our_arrays_is_not_a_recording(tmp_path):
    path = tmp_path / "other.npz"
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("readme.txt", "hello")
    with pytest.raises(RecordingError, match="damaged"):
        record.load(path)
