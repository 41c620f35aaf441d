"""``scrl replay``: record one game (a trained run's greedy agent or a script as blue) and render it.

``record.py`` plays and records a game and owns the recording's file format; ``render.py`` draws a
recording as an animated GIF, an MP4 or a self-contained HTML player.
"""

from __future__ import annotations

from pathlib import Path

from starcraft_rl.config import ReplayConfig
from starcraft_rl.viz.replay import record, render
from starcraft_rl.viz.replay.record import Recording, RecordingError

__all__ = ["Recording", "RecordingError", "make_recording", "replay"]


def make_recording(cfg: ReplayConfig) -> Recording:
    """The game ``cfg`` asks for: loaded from ``cfg.file``, or played now (``cfg.run``'s networks
    with the greedy policy as blue, else the ``cfg.blue`` script) and recorded."""
    from starcraft_rl.sim.scripts import SCRIPTS

    if cfg.file is not None:
        return record.load(cfg.file)
    red = cfg.opponent if cfg.opponent is not None else cfg.red
    key = "opponent" if cfg.opponent is not None else "red"
    if red not in SCRIPTS:
        raise ValueError(f"{key}={red!r} is not one of {', '.join(SCRIPTS)}")
    if cfg.time_limit < 1:
        raise ValueError(f"time_limit={cfg.time_limit}: must be at least 1 frame")
    if cfg.run is not None:
        weights, agent, _ = record.load_run(cfg.run)
        return record.record_agent(weights, agent, cfg.scenario, red, cfg.seed, cfg.game, cfg.time_limit,
                                   run_label=str(cfg.run))
    return record.record_scripted(cfg.scenario, cfg.blue, red, cfg.seed, cfg.game, cfg.time_limit)


def replay(cfg: ReplayConfig) -> Path:
    """Record (or load) the game, save the recording beside ``cfg.out`` (same name, ``.npz``; not
    when rendering ``cfg.file`` again), render it to ``cfg.out``; returns ``cfg.out``."""
    out = Path(cfg.out)
    suffix = out.suffix.lower()
    if suffix not in (*render.FORMATS, ".npz"):
        raise ValueError(f"out={cfg.out!r}: give a .gif, .mp4 or .html file (or .npz for the recording only)")
    if isinstance(cfg.skip, bool) or not isinstance(cfg.skip, int) or cfg.skip < 1:
        raise ValueError(f"skip={cfg.skip!r}: must be an integer of at least 1 (draw every skip-th frame)")
    if not cfg.fps > 0:
        raise ValueError(f"fps={cfg.fps!r}: must be more than 0 (drawn frames a second)")
    if suffix == ".mp4":
        render.find_ffmpeg(out)  # before the game is played
    rec = make_recording(cfg)
    render.check_unit(rec, cfg.grids_of)
    if suffix == ".npz":
        return record.save(rec, out)
    if cfg.file is None:
        record.save(rec, out.with_suffix(".npz"))
    render.render(rec, out, cfg.fps, cfg.skip, cfg.grids_of)
    return out
