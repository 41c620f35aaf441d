"""``scrl inspect``: the battlefield at one frame beside the nine vision grids of one unit, in the
spirit of the paper's Fig. 2."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from starcraft_rl import interrupt
from starcraft_rl.agent.layout import GRID_NAMES, N_GRIDS
from starcraft_rl.agent.params import agent_params
from starcraft_rl.agent.sensing import sense_dense
from starcraft_rl.compile_cache import compiling
from starcraft_rl.config import AgentConfig, InspectConfig, UsageError
from starcraft_rl.paths import image_suffixes, output_file
from starcraft_rl.sim.battle import (
    ALIVE,
    HP,
    HX,
    HY,
    ORDER,
    ORDER_ATTACK,
    ORDER_TARGET,
    R_FRAMES,
    TEAM,
    TYPE,
    X,
    Y,
)
from starcraft_rl.sim.game import new_record, record_scripted_game
from starcraft_rl.sim.scenarios import arena_of, game_of
from starcraft_rl.sim.scripts import script_index
from starcraft_rl.sim.settings import GameSettings
from starcraft_rl.sim.units import BOX_DOWN, BOX_LEFT, BOX_RIGHT, BOX_UP, HP_MAX, WEAPON_RANGE


def battle_at(settings: GameSettings, seed: int, game: int, frame: int, blue: str, red: str):
    """(battle matrix, Scenario, unit table, frame) of a scripted game of ``settings`` after
    ``frame`` frames, or at its end if sooner; the game is the simulator's
    (``sim.game.record_scripted_game``)."""
    scn = arena_of(settings)
    g = game_of(settings)
    rec = new_record(min(frame, settings.time_limit) + 1, scn.n_units)
    with interrupt.deferred():  # Ctrl-C: after the compiled game (starcraft_rl/interrupt.py)
        result = record_scripted_game(seed, game, g, script_index(blue), script_index(red), rec)
    f = min(frame, int(result[R_FRAMES]))
    return rec.battle[f].copy(), scn, g.table, f


def check_paths(cfg: InspectConfig) -> None:
    """``out=`` is an image file matplotlib writes, in a writable folder."""
    output_file("out", cfg.out, image_suffixes())


def draw_battle(ax, u, scn, table, highlight: int = -1, reach_margin: float = AgentConfig.reach_margin):
    """Units (boxes, facing arrows, hit-point bars), weapon reach (weapon range + ``reach_margin``,
    the circles of the vision grids) and attack lines on ``ax``; sizes from the unit table."""
    from matplotlib.patches import Circle, Rectangle  # matplotlib: only when drawing

    ax.set_xlim(0, scn.width)
    ax.set_ylim(scn.height, 0)
    ax.set_aspect("equal")
    ax.set_facecolor("#f4f1e8")
    for i in range(u.shape[0]):
        alive = u[i, ALIVE] == 1.0
        colour = "tab:blue" if u[i, TEAM] == 0 else "tab:red"
        x, y = u[i, X], u[i, Y]
        t = table[int(u[i, TYPE])]
        left, up = t[BOX_LEFT], t[BOX_UP]
        w, h = left + t[BOX_RIGHT] + 1, up + t[BOX_DOWN] + 1  # the box holds both extents and the centre
        ax.add_patch(Rectangle((x - left, y - up), w, h, color=colour, alpha=0.9 if alive else 0.2, lw=0))
        if not alive:
            continue
        ax.add_patch(Circle((x, y), t[WEAPON_RANGE] + reach_margin, fill=False, color=colour, alpha=0.25, lw=0.8))
        ax.arrow(x, y, 0.7 * h * u[i, HX], 0.7 * h * u[i, HY], width=1.2, color="k", length_includes_head=True)
        bar = w + 3  # the hit-point bar, above the box
        ax.add_patch(Rectangle((x - bar / 2, y - up - 7), bar * u[i, HP] / t[HP_MAX], 3, color="tab:green"))
        if u[i, ORDER] == ORDER_ATTACK:
            j = int(u[i, ORDER_TARGET])
            ax.plot([x, u[j, X]], [y, u[j, Y]], color=colour, alpha=0.5, lw=0.8)
        ax.text(x + w / 2 + 1.5, y + h / 2 + 4, str(i), fontsize=7)
        if i == highlight:
            ax.add_patch(Circle((x, y), max(w, h) * 0.8, fill=False, color="k", lw=1.5))
    ax.set_title("battlefield (px); circles: weapon reach")
    return ax


def inspect(cfg: InspectConfig) -> Path:
    """Write the figure to ``cfg.out`` and return its path. UsageError (one line, nothing written)
    for a frame past the game's end or a unit dead at that frame."""
    import matplotlib  # matplotlib: only when drawing

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cfg.check()
    check_paths(cfg)
    with compiling("the simulator"):
        u, scn, table, f = battle_at(cfg.game_settings(), cfg.seed, cfg.game, cfg.frame, cfg.blue, cfg.red)
    game = f"game {cfg.game} of seed {cfg.seed} ({cfg.blue} vs {cfg.red})"
    if f < cfg.frame:
        raise UsageError(f"frame={cfg.frame}: {game} ends at frame {f}; give frame=0 to {f}")
    if u[cfg.unit, ALIVE] != 1.0:
        living = [str(k) for k in range(scn.n_units) if u[k, ALIVE] == 1.0]
        raise UsageError(f"unit={cfg.unit} is dead at frame {f} of {game}; alive then: {', '.join(living)}")
    ap = agent_params(cfg.agent)
    i = cfg.unit
    own = u[i, TEAM]
    enemies = [k for k in range(scn.n_units) if u[k, TEAM] != own and u[k, ALIVE] == 1.0]
    cand = int(u[i, ORDER_TARGET]) if u[i, ORDER] == ORDER_ATTACK else (enemies[0] if enemies else -1)
    n_ally0 = scn.n_blue if own == 0 else scn.n_red
    n_enemy0 = scn.n_red if own == 0 else scn.n_blue
    diag = float(np.hypot(scn.width, scn.height))
    x = sense_dense(u, i, cand, -1, table, ap, n_ally0, n_enemy0, diag)
    g = cfg.agent.grid_cells
    fig = plt.figure(figsize=(15, 6.5))
    gs = fig.add_gridspec(3, 6)
    ax = fig.add_subplot(gs[:, :3])
    draw_battle(ax, u, scn, table, highlight=i, reach_margin=cfg.agent.reach_margin)
    ax.set_title(f"{cfg.scenario} ({cfg.formation} start, {cfg.timing} timing), seed {cfg.seed}, game {cfg.game}, "
                 f"frame {f}; unit {i} ringed")
    for k in range(N_GRIDS):
        a = fig.add_subplot(gs[k // 3, 3 + k % 3])
        grid = x[k * g * g:(k + 1) * g * g].reshape(g, g)
        # rows = to the unit's right, columns = forward: show forward as up
        a.imshow(np.rot90(grid, 1), cmap="magma", vmin=0, vmax=max(1e-9, float(grid.max()) or 1.0))
        a.set_title(GRID_NAMES[k] + (f" (enemy {cand})" if k == 6 else ""), fontsize=8)
        a.set_xticks([])
        a.set_yticks([])
    fig.suptitle("vision grids of the unit, turned with its facing (forward is up), 9x9 cells of "
                 f"{cfg.agent.cell_size:.0f} px", fontsize=10)
    fig.tight_layout()
    out = Path(cfg.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    # written beside, then renamed: a failed or interrupted write leaves no half a picture
    partial = out.with_name(f".{out.name}.partial{out.suffix}")
    try:
        fig.savefig(partial, dpi=110, format=out.suffix[1:].lower())
        partial.replace(out)
    finally:
        plt.close(fig)
        partial.unlink(missing_ok=True)
    return out
