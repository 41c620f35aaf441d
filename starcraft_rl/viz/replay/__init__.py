"""``scrl replay``: record one game (a trained run's greedy agent or a script as blue) and render it.

``record.py`` plays and records a game and owns the recording's file format; ``render.py`` draws a
recording as an animated GIF, an MP4 or a self-contained HTML player.
"""

from __future__ import annotations

from pathlib import Path

from starcraft_rl import interrupt
from starcraft_rl.compile_cache import compiling
from starcraft_rl.config import AgentConfig, ReplayConfig
from starcraft_rl.paths import existing_file, existing_folder, output_file, replay_suffixes
from starcraft_rl.run.checkpoint import final_networks, networks_file
from starcraft_rl.run.folder import own_game_settings
from starcraft_rl.viz.replay import record, render
from starcraft_rl.viz.replay.record import Recording, RecordingError

__all__ = ["Recording", "RecordingError", "make_recording", "replay"]


def check_paths(cfg: ReplayConfig) -> None:
    """Before anything is played: ``run=`` holds networks, ``file=`` exists, ``out=`` can be written."""
    if cfg.run is not None:
        existing_folder("run", cfg.run, "the run folder of a `scrl train`")
        networks_file(cfg.run, "run")
    if cfg.file is not None:
        existing_file("file", cfg.file, "the recording (.npz) to render")
    output_file("out", cfg.out, replay_suffixes(), "a .gif, .mp4 or .html file (or .npz for the recording only)")


def make_recording(cfg: ReplayConfig, log=None) -> Recording:
    """The game ``cfg`` asks for: loaded from ``cfg.file``, or played now (``cfg.run``'s networks
    with the greedy policy as blue, in the run's own game settings unless ``cfg`` changes them,
    else the ``cfg.blue`` script) and recorded. ``log(line)`` hears which settings are the run's."""
    cfg.check()
    if cfg.file is not None:
        return record.load(cfg.file)
    red = cfg.opponent if cfg.opponent is not None else cfg.red
    if cfg.run is not None:
        nets = final_networks(cfg.run)  # weights.npz, or the last checkpoint if further on
        agent = AgentConfig(**nets.config["agent"])
        own = own_game_settings(cfg.run, nets.config)
        settings = cfg.game_settings(own)
        cfg.check_game(settings)
        if log is not None:
            same = "the run's own" if settings == own else f"the run's own: {own.described()}"
            log(f"replaying {cfg.run}: {settings.described()} ({same})")
        with compiling("the agent's game"):
            return record.record_agent(nets.weights, agent, settings, red, cfg.seed, cfg.game, run_label=str(cfg.run))
    settings = cfg.game_settings(None)
    if log is not None:
        log(f"replaying {cfg.blue_script()} against {red}: {settings.described()}")
    with compiling("the simulator"):
        return record.record_scripted(settings, cfg.blue_script(), red, cfg.seed, cfg.game)


def replay(cfg: ReplayConfig, log=None) -> Path:
    """Record (or load) the game, save the recording beside ``cfg.out`` (same name, ``.npz``; not
    when rendering ``cfg.file`` again), render it to ``cfg.out``; returns ``cfg.out``. Every value
    and the output path are checked first (``cfg.check()``); the files are written beside under
    temporary names and renamed at the end, so a failure leaves nothing half-written."""
    cfg.check()
    check_paths(cfg)
    out = Path(cfg.out)
    suffix = out.suffix.lower()
    if suffix == ".mp4":
        render.find_ffmpeg(out)  # before the game is played
    rec = make_recording(cfg, log)
    render.check_unit(rec, cfg.grids_of)
    done: list[tuple[Path, Path]] = []  # (temporary, final)
    try:
        if suffix == ".npz" or cfg.file is None:
            final = out if suffix == ".npz" else out.with_suffix(".npz")
            partial = final.with_name(f".{final.stem}.partial.npz")
            done.append((partial, final))  # before the write: an interrupted one is removed too
            record.save(rec, partial)
        if suffix != ".npz":
            partial = out.with_name(f".{out.stem}.partial{out.suffix}")
            done.append((partial, out))
            render.render(rec, partial, cfg.fps, cfg.skip, cfg.grids_of)
        with interrupt.deferred():  # a Ctrl-C waits for both renames: a recording and its render together
            for partial, final in done:
                partial.replace(final)
    finally:
        for partial, _ in done:
            partial.unlink(missing_ok=True)
    return out
