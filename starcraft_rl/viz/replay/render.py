"""Drawing a recording: animated GIF, MP4 (through ffmpeg) or a self-contained HTML player.

Frames are drawn with PIL straight into palette images (no matplotlib figure per frame), and the
GIF is written one frame at a time (each frame cropped to what changed), so a 1000-frame game
renders in a few seconds and in constant memory. What a frame shows:

- units as their boxes in team colour, a black tick for the facing, a hit-point bar above;
  dead units faded, a cross in the frame they die;
- weapon reach as a faint circle (range 128 px box to box = 145 px centre to centre beside a marine);
- attack orders as a line to the target; move orders (an agent's evade, a kiter's step back) as a
  purple arrow to the move point;
- shots as a yellow line from the shooter to its target, hits as an orange ring on the unit hit
  (with ``skip`` > 1, every shot and hit since the previous drawn frame is shown);
- with ``grids_of=<unit>``, that unit's nine vision grids (``agent.sensing.sense_dense``), turned
  with its facing (forward is up), beside the arena, the unit ringed in the arena.
"""

from __future__ import annotations

import itertools
import json
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np

from starcraft_rl.agent.layout import N_GRIDS
from starcraft_rl.agent.params import agent_params
from starcraft_rl.agent.sensing import sense_dense
from starcraft_rl.registry import RENDER_FORMATS
from starcraft_rl.sim import battle as B
from starcraft_rl.sim.units import BOX_DOWN, BOX_LEFT, BOX_RIGHT, BOX_UP, HP_MAX, WEAPON_RANGE, unit_table
from starcraft_rl.viz.replay.record import Recording, player_label

GAME_FPS = 23.81  # game frames a second at Fastest
MAX_GIF_FPS = 50.0  # GIF delays are in 1/100 s and browsers slow down delays under 2/100 s
FINAL_HOLD_MS = 1500  # the last frame stays this long before the GIF loops
FORMATS = RENDER_FORMATS

# --- the palette: fixed, so every frame shares it and needs no quantising ----------------------
BG, INK, BLUE_UNIT, RED_UNIT, BLUE_FAINT, RED_FAINT, BLUE_DEAD, RED_DEAD = range(8)
HP_GOOD, HP_MID, HP_LOW, HP_BACK, SHOT, HIT, MOVE, BLUE_LINE, RED_LINE, WHITE, GREY, TILE = range(8, 20)
RAMP0, RAMP_LEVELS = 32, 64
TRANSPARENT = 255  # GIF: pixels of a frame that did not change
_UNCHANGED = [255] + [0] * 255  # palette-index difference 0 -> mask on
_COLOURS = {
    BG: (244, 241, 232), INK: (20, 20, 20), BLUE_UNIT: (31, 119, 180), RED_UNIT: (214, 39, 40),
    BLUE_FAINT: (196, 212, 220), RED_FAINT: (236, 200, 192), BLUE_DEAD: (200, 211, 216),
    RED_DEAD: (230, 205, 200), HP_GOOD: (44, 160, 44), HP_MID: (230, 170, 0), HP_LOW: (200, 20, 20),
    HP_BACK: (70, 70, 70), SHOT: (255, 205, 0), HIT: (255, 110, 0), MOVE: (128, 60, 180),
    BLUE_LINE: (110, 160, 205), RED_LINE: (225, 120, 120), WHITE: (252, 252, 250), GREY: (100, 100, 100),
    TILE: (234, 230, 218),
}
TEAM_UNIT = (BLUE_UNIT, RED_UNIT)
TEAM_FAINT = (BLUE_FAINT, RED_FAINT)
TEAM_DEAD = (BLUE_DEAD, RED_DEAD)
TEAM_LINE = (BLUE_LINE, RED_LINE)
BANNER, LEGEND = 36, 18  # px above and below the arena
GRID_CELL = 12  # px per vision-grid cell
GRID_TITLES = ("enemy pos", "ally pos", "enemy hp", "ally hp", "allies' targets", "enemies' targets",
               "candidate", "danger", "support")


def palette() -> list[int]:
    """The 256-colour palette, flat [r, g, b, ...]: named colours, then a magma ramp for grids."""
    from matplotlib import colormaps

    pal = [0] * (256 * 3)
    for k, rgb in _COLOURS.items():
        pal[3 * k: 3 * k + 3] = rgb
    ramp = colormaps["magma"](np.linspace(0.0, 0.95, RAMP_LEVELS))[:, :3]
    for k, rgb in enumerate(ramp):
        pal[3 * (RAMP0 + k): 3 * (RAMP0 + k) + 3] = [round(255 * c) for c in rgb]
    return pal


def frame_indices(n_states: int, skip: int) -> list[int]:
    """The recorded frames drawn: every ``skip``-th from 0, and always the last."""
    if skip < 1:
        raise ValueError(f"skip={skip}: must be at least 1 (draw every skip-th frame)")
    idx = list(range(0, n_states, skip))
    if idx[-1] != n_states - 1:
        idx.append(n_states - 1)
    return idx


def vision_grids(rec: Recording, unit: int, f: int, table=None) -> tuple[np.ndarray, int] | None:
    """Unit ``unit``'s nine vision grids at frame ``f``, shape (9, G, G) indexed [grid, right, forward],
    and the enemy taken as the attack candidate (its attack target, else its closest living enemy);
    None if the unit is dead."""
    u = rec.battle[f]
    if u[unit, B.ALIVE] != 1.0:
        return None
    table = unit_table(rec.scenario.table_types) if table is None else table
    agent = rec.agent
    scn = rec.scenario
    team = u[unit, B.TEAM]
    enemies = [k for k in range(u.shape[0]) if u[k, B.TEAM] != team and u[k, B.ALIVE] == 1.0]
    cand = -1
    if u[unit, B.ORDER] == B.ORDER_ATTACK and int(u[unit, B.ORDER_TARGET]) in enemies:
        cand = int(u[unit, B.ORDER_TARGET])
    elif enemies:
        cand = min(enemies, key=lambda k: math.hypot(u[k, B.X] - u[unit, B.X], u[k, B.Y] - u[unit, B.Y]))
    n_ally0, n_enemy0 = (scn.n_blue, scn.n_red) if team == B.BLUE else (scn.n_red, scn.n_blue)
    x = sense_dense(u, unit, cand, -1, table, agent_params(agent), n_ally0, n_enemy0,
                    float(math.hypot(scn.width, scn.height)))
    g = agent.grid_cells
    return x[: N_GRIDS * g * g].reshape(N_GRIDS, g, g), cand


TYPE_MARKS = {"marine": "m", "firebat": "fb", "vulture": "vu", "zergling": "zl", "hydralisk": "hy", "zealot": "zt",
              "dragoon": "dg"}
"""the mark after a unit's row number in a scenario of other types than the marine, one a type of
settings.UNIT_NAMES (tests/test_replay.py holds them to it)"""


def unit_labels(rec: Recording) -> list[str]:
    """Each unit's label: its row, and with other types than the marine its type's mark (``3zl``)."""
    scn = rec.scenario
    if not scn.types:
        return [str(i) for i in range(scn.n_units)]
    return [f"{i}{TYPE_MARKS[t]}" for i, t in enumerate(scn.type_names)]


def _type_legend(rec: Recording) -> str:
    if not rec.scenario.types:
        return ""
    return "   box: the unit's size; " + ", ".join(f"{TYPE_MARKS[t]}: {t}" for t in rec.scenario.table_types)


def check_unit(rec: Recording, grids_of: int | None) -> None:
    n = rec.battle.shape[1]
    if grids_of is not None and not (isinstance(grids_of, int) and 0 <= grids_of < n):
        raise ValueError(f"grids_of={grids_of!r}: scenario {rec.scenario.name} has units 0 to {n - 1}")


# --- one frame as a picture ---------------------------------------------------------------------
class FramePainter:
    """Draws frames of one recording as palette images of one size (``size``)."""

    def __init__(self, rec: Recording, grids_of: int | None = None, max_side: int = 960):
        from PIL import Image, ImageDraw, ImageFont

        check_unit(rec, grids_of)
        self.rec, self.grids_of = rec, grids_of
        self.table = unit_table(rec.scenario.table_types)
        scn = rec.scenario
        self.s = max_side / max(scn.width, scn.height)  # small arenas drawn larger, large ones fit
        self.arena_w, self.arena_h = math.ceil(scn.width * self.s), math.ceil(scn.height * self.s)
        self.g = rec.agent.grid_cells
        self.panel_w = 0 if grids_of is None else 3 * (self.g * GRID_CELL + 10) + 10
        panel_h = 0 if grids_of is None else 20 + 3 * (self.g * GRID_CELL + 18)
        w = self.arena_w + self.panel_w
        h = max(BANNER + self.arena_h + LEGEND, panel_h)
        self.size = (w + w % 2, h + h % 2)  # even, for the MP4 encoder
        self.font = ImageFont.load_default(size=12)
        self.small = ImageFont.load_default(size=10)
        self.palette = palette()
        self.Image, self.ImageDraw = Image, ImageDraw
        bg = Image.new("P", self.size, WHITE)
        bg.putpalette(self.palette)
        d = ImageDraw.Draw(bg)
        d.rectangle([0, BANNER, self.arena_w - 1, BANNER + self.arena_h - 1], fill=BG)
        tile = 32.0 * self.s  # a Brood War tile, for scale
        for k in range(1, int(scn.width // 32) + 1):
            d.line([(k * tile, BANNER), (k * tile, BANNER + self.arena_h - 1)], fill=TILE)
        for k in range(1, int(scn.height // 32) + 1):
            d.line([(0, BANNER + k * tile), (self.arena_w - 1, BANNER + k * tile)], fill=TILE)
        d.rectangle([0, BANNER, self.arena_w - 1, BANNER + self.arena_h - 1], outline=GREY)
        players = rec.header["players"]
        title = (f"{scn.name} ({scn.formation} start, {rec.timing} timing)   blue: {player_label(players['blue'])}"
                 f"   red: {player_label(players['red'])}   seed {rec.header['seed']}, game {rec.header['game']}")
        d.text((6, 3), title, fill=INK, font=self.font)
        d.text((6, BANNER + self.arena_h + 3), "line: attack order   purple arrow: move (evade)   yellow: "
               "shot   orange ring: hit   circle: weapon reach   tiles: 32 px" + _type_legend(rec), fill=GREY,
               font=self.small)
        if grids_of is not None:
            ox = self.arena_w + 10
            team = "blue" if rec.battle[0, grids_of, B.TEAM] == B.BLUE else "red"
            d.text((ox, 3), f"vision grids of unit {grids_of} ({team}), forward is up", fill=INK, font=self.font)
            for k in range(9):
                gx, gy = self._grid_origin(k)
                d.text((gx, gy - 13), GRID_TITLES[k], fill=INK, font=self.small)
        self.background = bg
        self.glyphs: dict[str, tuple] = {}
        self.labels = [self._label(text) for text in unit_labels(rec)]  # drawing text is slow

    def _text(self, im, x: float, y: int, text: str, colour: int) -> None:
        """``text`` in the status line, from glyphs drawn once (FreeType per frame costs more than
        the rest of the frame)."""
        for ch in text:
            if ch not in self.glyphs:
                self.glyphs[ch] = (self._label(ch, self.font), self.font.getlength(ch))
            (mask, left), advance = self.glyphs[ch]
            if ch != " ":
                im.paste(colour, (round(x) + left, y), mask)
            x += advance

    def _label(self, text: str, font=None):
        """``text`` as a mask to paste: glyphs drawn once, not every frame."""
        font = font or self.small
        left, _, right, bottom = font.getbbox(text)
        left = min(left, 0)
        mask = self.Image.new("1", (max(1, right - left + 1), max(1, bottom + 1)), 0)
        self.ImageDraw.Draw(mask).text((-left, 0), text, fill=1, font=font)
        return mask, left

    def _grid_origin(self, k: int) -> tuple[int, int]:
        side = self.g * GRID_CELL
        return self.arena_w + 10 + (k % 3) * (side + 10), 20 + 14 + (k // 3) * (side + 18)

    def _xy(self, x: float, y: float) -> tuple[float, float]:
        return x * self.s, BANNER + y * self.s

    def paint(self, f: int, since: int):
        """Frame ``f``, with the shots, hits and deaths of frames since+1 .. f."""
        rec, s, t = self.rec, self.s, self.table
        u = rec.battle[f]
        im = self.background.copy()
        d = self.ImageDraw.Draw(im)
        n = u.shape[0]
        alive = u[:, B.ALIVE] == 1.0
        teams = u[:, B.TEAM].astype(int)
        types = u[:, B.TYPE].astype(int)
        # weapon reach, under everything
        for i in np.flatnonzero(alive):
            x, y = self._xy(u[i, B.X], u[i, B.Y])
            r = (t[types[i], WEAPON_RANGE] + t[types[i], BOX_LEFT] + t[types[i], BOX_RIGHT] + 1.0) * s
            d.ellipse([x - r, y - r, x + r, y + r], outline=TEAM_FAINT[teams[i]])
        # orders
        for i in np.flatnonzero(alive):
            x, y = self._xy(u[i, B.X], u[i, B.Y])
            if u[i, B.ORDER] == B.ORDER_ATTACK:
                j = int(u[i, B.ORDER_TARGET])
                d.line([(x, y), self._xy(u[j, B.X], u[j, B.Y])], fill=TEAM_LINE[teams[i]], width=1)
            elif u[i, B.ORDER] == B.ORDER_MOVE:
                px, py = self._xy(u[i, B.ORDER_X], u[i, B.ORDER_Y])
                _arrow(d, x, y, px, py, MOVE)
        # units
        for i in range(n):
            x, y = self._xy(u[i, B.X], u[i, B.Y])
            ty = types[i]
            box = [x - t[ty, BOX_LEFT] * s, y - t[ty, BOX_UP] * s, x + t[ty, BOX_RIGHT] * s, y + t[ty, BOX_DOWN] * s]
            if not alive[i]:
                d.rectangle(box, fill=TEAM_DEAD[teams[i]])
                continue
            d.rectangle(box, fill=TEAM_UNIT[teams[i]])
            d.line([(x, y), (x + 12 * s * u[i, B.HX], y + 12 * s * u[i, B.HY])], fill=INK, width=2)
            frac = u[i, B.HP] / t[ty, HP_MAX]
            top = box[1] - 6
            d.rectangle([x - 10, top, x + 10, top + 3], fill=HP_BACK)
            colour = HP_GOOD if frac > 0.5 else (HP_MID if frac > 0.25 else HP_LOW)
            d.rectangle([x - 10, top, x - 10 + 20 * frac, top + 3], fill=colour)
            mask, left = self.labels[i]
            im.paste(INK, (int(box[2] + 2) + left, int(box[3] - 6)), mask)
        if self.grids_of is not None and alive[self.grids_of]:
            x, y = self._xy(u[self.grids_of, B.X], u[self.grids_of, B.Y])
            d.ellipse([x - 17, y - 17, x + 17, y + 17], outline=INK, width=2)
        # events since the previous drawn frame: shots, hits, deaths
        for e in range(since + 1, f + 1):
            ev, ue = rec.events[e], rec.battle[e]
            for i in np.flatnonzero(ev[:, B.SHOTS] > 0):
                j = int(ue[i, B.BULLET_TARGET])
                x, y = self._xy(ue[i, B.X], ue[i, B.Y])
                d.line([(x, y), self._xy(ue[j, B.X], ue[j, B.Y])], fill=SHOT, width=2)
                d.ellipse([x - 4, y - 4, x + 4, y + 4], fill=SHOT)
            for i in np.flatnonzero(ev[:, B.HIT_ON] >= 0):
                j = int(ev[i, B.HIT_ON])
                x, y = self._xy(ue[j, B.X], ue[j, B.Y])
                d.ellipse([x - 11, y - 11, x + 11, y + 11], outline=HIT, width=2)
            for i in np.flatnonzero(ev[:, B.DIED] > 0):
                x, y = self._xy(ue[i, B.X], ue[i, B.Y])
                d.line([(x - 10, y - 10), (x + 10, y + 10)], fill=INK, width=3)
                d.line([(x - 10, y + 10), (x + 10, y - 10)], fill=INK, width=3)
        # the clock and the score
        hp = [u[alive & (teams == k), B.HP].sum() for k in (B.BLUE, B.RED)]
        cnt = [int((alive & (teams == k)).sum()) for k in (B.BLUE, B.RED)]
        self._text(im, 6, 19, f"frame {f:4d} / {rec.frames}   {f / GAME_FPS:5.1f} s", INK)
        self._text(im, 230, 19, f"blue {cnt[0]} ({hp[0]:.0f} hp)", BLUE_UNIT)
        self._text(im, 350, 19, f"red {cnt[1]} ({hp[1]:.0f} hp)", RED_UNIT)
        if f == rec.frames:
            self._text(im, 470, 19, _outcome(rec), INK)
        if self.grids_of is not None:
            self._paint_grids(d, f)
        return im

    def _paint_grids(self, d, f: int) -> None:
        got = vision_grids(self.rec, self.grids_of, f, self.table)
        side = self.g * GRID_CELL
        for k in range(9):
            gx, gy = self._grid_origin(k)
            if got is None:
                d.rectangle([gx, gy, gx + side - 1, gy + side - 1], fill=BG, outline=GREY)
                d.text((gx + 4, gy + side // 2 - 6), "dead", fill=GREY, font=self.small)
                continue
            grid = np.rot90(got[0][k], 1)  # rows: forward, largest at the top; columns: to the right
            level = RAMP0 + np.clip(np.round(grid * (RAMP_LEVELS - 1)), 0, RAMP_LEVELS - 1).astype(int)
            for r in range(self.g):
                for c in range(self.g):
                    x0, y0 = gx + c * GRID_CELL, gy + r * GRID_CELL
                    d.rectangle([x0, y0, x0 + GRID_CELL - 1, y0 + GRID_CELL - 1], fill=int(level[r, c]))
            mid = (self.g // 2) * GRID_CELL
            d.rectangle([gx + mid, gy + mid, gx + mid + GRID_CELL - 1, gy + mid + GRID_CELL - 1], outline=WHITE)
            if k == 6 and got[1] >= 0:
                d.text((gx + side - 52, gy - 13), f"(unit {got[1]})", fill=GREY, font=self.small)


def _outcome(rec: Recording) -> str:
    r = rec.result
    if r[B.R_TIMEOUT] > 0.5:
        return "time limit: draw"
    return {1: "blue wins", -1: "red wins"}.get(int(r[B.R_OUTCOME]), "draw")


def _arrow(d, x0: float, y0: float, x1: float, y1: float, colour: int) -> None:
    d.line([(x0, y0), (x1, y1)], fill=colour, width=2)
    length = math.hypot(x1 - x0, y1 - y0)
    if length < 1e-6:
        return
    ux, uy = (x1 - x0) / length, (y1 - y0) / length
    head = min(8.0, length)
    bx, by = x1 - head * ux, y1 - head * uy
    d.polygon([(x1, y1), (bx - 4 * uy, by + 4 * ux), (bx + 4 * uy, by - 4 * ux)], fill=colour)


# --- writers ------------------------------------------------------------------------------------
def _delays_ms(count: int, fps: float) -> list[int]:
    """GIF delays (multiples of 10 ms) whose running sum follows count frames at ``fps``."""
    ends = [round(k * 100.0 / fps) * 10 for k in range(count + 1)]
    out = [max(10, b - a) for a, b in itertools.pairwise(ends)]
    out[-1] = max(out[-1], FINAL_HOLD_MS)
    return out


def write_gif(rec: Recording, out: Path, fps: float, skip: int, grids_of: int | None = None) -> int:
    """Write the animated GIF, frame by frame (each cropped to what changed); returns frames written."""
    from PIL import GifImagePlugin, ImageChops

    if not 0 < fps <= MAX_GIF_FPS:
        raise ValueError(f"fps={fps}: a GIF plays at most {MAX_GIF_FPS:.0f} frames a second; use skip to "
                         "speed it up (real time is fps = 23.81 / skip)")
    painter = FramePainter(rec, grids_of)
    idx = frame_indices(rec.battle.shape[0], skip)
    delays = _delays_ms(len(idx), fps)
    with open(out, "wb") as fp:
        prev, since = None, -1
        for k, f in enumerate(idx):
            im = painter.paint(f, since)
            since = f
            if prev is None:
                header, _ = GifImagePlugin.getheader(im, info={"loop": 0, "duration": delays[0]})
                fp.write(b"".join(header))
                frame, offset = im, (0, 0)
                info = {}
            else:
                # only what changed: cropped to its box, unchanged pixels in it transparent
                delta = ImageChops.subtract_modulo(im, prev)
                bbox = delta.getbbox() or (0, 0, 1, 1)
                frame, offset = im.crop(bbox), bbox[:2]
                frame.paste(TRANSPARENT, mask=delta.crop(bbox).point(_UNCHANGED, "1"))
                info = {"transparency": TRANSPARENT}
            fp.write(b"".join(GifImagePlugin.getdata(frame, offset, duration=delays[k], **info)))
            prev = im
        fp.write(b";")
    return len(idx)


def find_ffmpeg(out: Path) -> str:
    """The ffmpeg on PATH; ValueError (one line) if there is none."""
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        raise ValueError(f"out={str(out)!r}: an MP4 needs ffmpeg on PATH, and there is none; "
                         "use out=*.gif or out=*.html")
    return ffmpeg


def write_mp4(rec: Recording, out: Path, fps: float, skip: int, grids_of: int | None = None) -> int:
    """Pipe the frames to ffmpeg (H.264, yuv420p); returns frames written."""
    ffmpeg = find_ffmpeg(out)
    if fps <= 0:
        raise ValueError(f"fps={fps}: must be more than 0")
    painter = FramePainter(rec, grids_of)
    idx = frame_indices(rec.battle.shape[0], skip)
    w, h = painter.size
    cmd = [ffmpeg, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{w}x{h}",
           "-framerate", f"{fps:g}", "-i", "-", "-c:v", "libx264", "-pix_fmt", "yuv420p", str(out)]
    proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        since = -1
        for f in idx:
            proc.stdin.write(painter.paint(f, since).convert("RGB").tobytes())
            since = f
    except BrokenPipeError:
        pass
    finally:
        proc.stdin.close()
        err = proc.stderr.read().decode(errors="replace").strip()
        code = proc.wait()
    if code != 0:
        raise ValueError(f"ffmpeg failed (exit {code}): {err.splitlines()[-1] if err else 'no message'}")
    return len(idx)


def html_data(rec: Recording, skip: int, grids_of: int | None = None) -> dict:
    """What the HTML player draws, per drawn frame: units [x, y, hx, hy, hp, alive, team, order,
    target, ox, oy], shots [[i, j]], hits [j], deaths [i], and (grids_of) the grids as 0..99."""
    check_unit(rec, grids_of)
    table = unit_table(rec.scenario.table_types)
    idx = frame_indices(rec.battle.shape[0], skip)
    frames, since = [], -1
    for f in idx:
        u = rec.battle[f]
        units = np.column_stack([
            np.round(u[:, B.X], 1), np.round(u[:, B.Y], 1), np.round(u[:, B.HX], 2), np.round(u[:, B.HY], 2),
            u[:, B.HP], u[:, B.ALIVE], u[:, B.TEAM], u[:, B.ORDER], u[:, B.ORDER_TARGET],
            np.round(u[:, B.ORDER_X], 1), np.round(u[:, B.ORDER_Y], 1),
        ]).tolist()
        shots, hits, deaths = [], [], []
        for e in range(since + 1, f + 1):
            ev = rec.events[e]
            shots += [[int(i), int(rec.battle[e][i, B.BULLET_TARGET])] for i in np.flatnonzero(ev[:, B.SHOTS] > 0)]
            hits += [int(ev[i, B.HIT_ON]) for i in np.flatnonzero(ev[:, B.HIT_ON] >= 0)]
            deaths += [int(i) for i in np.flatnonzero(ev[:, B.DIED] > 0)]
        frame = {"f": int(f), "u": units, "shots": shots, "hits": hits, "deaths": deaths}
        if grids_of is not None:
            got = vision_grids(rec, grids_of, f, table)
            if got is not None:
                q = np.clip(np.round(np.rot90(got[0], 1, axes=(1, 2)) * 99), 0, 99).astype(int)
                frame["grids"] = q.reshape(9, -1).tolist()
                frame["cand"] = int(got[1])
        frames.append(frame)
        since = f
    t = table[rec.battle[0][:, B.TYPE].astype(int)]  # each unit's row
    return {
        "header": rec.header, "result": rec.result.tolist(), "outcome": _outcome(rec), "grids_of": grids_of,
        "grid_titles": list(GRID_TITLES), "boxes": t[:, [BOX_LEFT, BOX_UP, BOX_RIGHT, BOX_DOWN]].tolist(),
        "reaches": (t[:, WEAPON_RANGE] + t[:, BOX_LEFT] + t[:, BOX_RIGHT] + 1.0).tolist(),
        "hp_maxes": t[:, HP_MAX].tolist(), "labels": unit_labels(rec), "frames": frames,
        "blue": player_label(rec.header["players"]["blue"]), "red": player_label(rec.header["players"]["red"]),
    }


def write_html(rec: Recording, out: Path, fps: float, skip: int, grids_of: int | None = None) -> int:
    """A self-contained HTML page: the frames as JSON and a small canvas player (no network)."""
    if fps <= 0:
        raise ValueError(f"fps={fps}: must be more than 0")
    data = html_data(rec, skip, grids_of)
    data["fps"] = fps
    text = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
    out.write_text(_HTML.replace("/*DATA*/null", text), encoding="utf-8")
    return len(data["frames"])


WRITERS = {".gif": write_gif, ".mp4": write_mp4, ".html": write_html}


def render(rec: Recording, out: str | Path, fps: float = 12.0, skip: int = 2, grids_of: int | None = None) -> int:
    """Render ``rec`` to ``out`` (.gif, .mp4 or .html by its suffix); returns the frames written."""
    out = Path(out)
    writer = WRITERS.get(out.suffix.lower())
    if writer is None:
        raise ValueError(f"out={str(out)!r}: give a .gif, .mp4 or .html file (or .npz for the recording only)")
    frame_indices(rec.battle.shape[0], skip)  # checks skip
    out.parent.mkdir(parents=True, exist_ok=True)
    return writer(rec, out, fps, skip, grids_of)


_HTML = """<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>starcraft_rl replay</title>
<style>
body{font:13px sans-serif;margin:12px;background:#fff;color:#222}
#bar{margin:6px 0}#bar *{vertical-align:middle;margin-right:6px}#slider{width:420px}
canvas{border:1px solid #999}
</style></head><body>
<div id="title"></div>
<div id="bar"><button id="play">pause</button><input id="slider" type="range" min="0" value="0">
<span id="clock"></span> speed <select id="speed"><option>0.25</option><option>0.5</option>
<option selected>1</option><option>2</option><option>4</option></select></div>
<canvas id="arena"></canvas> <canvas id="grids"></canvas>
<div style="color:#666">line: attack order &middot; purple arrow: move (evade) &middot; yellow: shot &middot;
orange ring: hit &middot; circle: weapon reach &middot; grids turned with the unit's facing, forward up</div>
<script>
const D = /*DATA*/null;
const H = D.header, S = H.scenario, N = D.frames.length;
const scale = 960 / Math.max(S.width, S.height);
const cv = document.getElementById('arena'), cx = cv.getContext('2d');
cv.width = Math.ceil(S.width * scale); cv.height = Math.ceil(S.height * scale);
const gv = document.getElementById('grids'), gx = gv.getContext('2d'), G = H.agent.grid_cells, CELL = 12;
if (D.grids_of === null) gv.style.display = 'none';
else { gv.width = 3 * (G * CELL + 10) + 10; gv.height = 3 * (G * CELL + 18) + 6; }
const slider = document.getElementById('slider'); slider.max = N - 1;
document.getElementById('title').textContent = S.name + ' (' + S.formation + ' start, ' + H.timing +
  ' timing)   blue: ' + D.blue + '   red: ' + D.red +
  '   seed ' + H.seed + ', game ' + H.game + '   (' + H.frames + ' frames; ' + D.outcome + ')';
const TEAM = ['#1f77b4', '#d62728'], FAINT = ['#c4d4dc', '#ecc8c0'], DEAD = ['#c8d3d8', '#e6cdc8'],
      LINE = ['#6ea0cd', '#e17878'];
function magma(v) { const t = Math.max(0, Math.min(1, v));
  const r = Math.round(255 * Math.min(1, 1.6 * t)), g = Math.round(255 * Math.max(0, 1.5 * t - 0.5)),
        b = Math.round(255 * (0.35 + 0.4 * Math.sin(Math.PI * t)));
  return 'rgb(' + r + ',' + g + ',' + Math.min(255, b) + ')'; }
function draw(k) {
  const fr = D.frames[k], U = fr.u, s = scale;
  cx.fillStyle = '#f4f1e8'; cx.fillRect(0, 0, cv.width, cv.height);
  U.forEach((q, i) => { if (q[5] !== 1) return; cx.strokeStyle = FAINT[q[6]]; cx.lineWidth = 1; cx.beginPath();
    cx.arc(q[0] * s, q[1] * s, D.reaches[i] * s, 0, 2 * Math.PI); cx.stroke(); });
  for (const q of U) { if (q[5] !== 1) continue;
    if (q[7] === 1) { const t = U[q[8]]; cx.strokeStyle = LINE[q[6]]; cx.lineWidth = 1; cx.beginPath();
      cx.moveTo(q[0] * s, q[1] * s); cx.lineTo(t[0] * s, t[1] * s); cx.stroke(); }
    else if (q[7] === 2) arrow(q[0] * s, q[1] * s, q[9] * s, q[10] * s); }
  U.forEach((q, i) => { const x = q[0] * s, y = q[1] * s, b = D.boxes[i];
    cx.fillStyle = q[5] === 1 ? TEAM[q[6]] : DEAD[q[6]];
    cx.fillRect(x - b[0] * s, y - b[1] * s, (b[0] + b[2]) * s, (b[1] + b[3]) * s);
    if (q[5] !== 1) return;
    cx.strokeStyle = '#141414'; cx.lineWidth = 2; cx.beginPath(); cx.moveTo(x, y);
    cx.lineTo(x + 12 * s * q[2], y + 12 * s * q[3]); cx.stroke();
    const f = q[4] / D.hp_maxes[i], top = y - b[1] * s - 6;
    cx.fillStyle = '#464646'; cx.fillRect(x - 10, top, 20, 4);
    cx.fillStyle = f > 0.5 ? '#2ca02c' : (f > 0.25 ? '#e6aa00' : '#c81414'); cx.fillRect(x - 10, top, 20 * f, 4);
    cx.fillStyle = '#141414'; cx.font = '10px sans-serif'; cx.fillText(D.labels[i], x + b[2] * s + 2, y + b[3] * s);
    if (i === D.grids_of) { cx.lineWidth = 2; cx.beginPath(); cx.arc(x, y, 17, 0, 2 * Math.PI); cx.stroke(); } });
  for (const [i, j] of fr.shots) { const a = U[i], t = U[j]; cx.strokeStyle = '#ffcd00'; cx.lineWidth = 2;
    cx.beginPath(); cx.moveTo(a[0] * s, a[1] * s); cx.lineTo(t[0] * s, t[1] * s); cx.stroke();
    cx.fillStyle = '#ffcd00'; cx.beginPath(); cx.arc(a[0] * s, a[1] * s, 4, 0, 2 * Math.PI); cx.fill(); }
  for (const j of fr.hits) { const t = U[j]; cx.strokeStyle = '#ff6e00'; cx.lineWidth = 2; cx.beginPath();
    cx.arc(t[0] * s, t[1] * s, 11, 0, 2 * Math.PI); cx.stroke(); }
  for (const i of fr.deaths) { const t = U[i], x = t[0] * s, y = t[1] * s; cx.strokeStyle = '#141414';
    cx.lineWidth = 3; cx.beginPath(); cx.moveTo(x - 10, y - 10); cx.lineTo(x + 10, y + 10);
    cx.moveTo(x - 10, y + 10); cx.lineTo(x + 10, y - 10); cx.stroke(); }
  let nb = 0, nr = 0, hb = 0, hr = 0;
  for (const q of U) if (q[5] === 1) { if (q[6] === 0) { nb++; hb += q[4]; } else { nr++; hr += q[4]; } }
  document.getElementById('clock').textContent = 'frame ' + fr.f + ' / ' + H.frames + '   ' +
    (fr.f / 23.81).toFixed(1) + ' s   blue ' + nb + ' (' + hb + ' hp)   red ' + nr + ' (' + hr + ' hp)';
  slider.value = k;
  if (D.grids_of !== null) drawGrids(fr);
}
function arrow(x0, y0, x1, y1) { cx.strokeStyle = cx.fillStyle = '#803cb4'; cx.lineWidth = 2; cx.beginPath();
  cx.moveTo(x0, y0); cx.lineTo(x1, y1); cx.stroke(); const L = Math.hypot(x1 - x0, y1 - y0); if (L < 1e-6) return;
  const ux = (x1 - x0) / L, uy = (y1 - y0) / L, h = Math.min(8, L), bx = x1 - h * ux, by = y1 - h * uy;
  cx.beginPath(); cx.moveTo(x1, y1); cx.lineTo(bx - 4 * uy, by + 4 * ux); cx.lineTo(bx + 4 * uy, by - 4 * ux);
  cx.fill(); }
function drawGrids(fr) { gx.fillStyle = '#fff'; gx.fillRect(0, 0, gv.width, gv.height); gx.font = '10px sans-serif';
  for (let k = 0; k < 9; k++) { const ox = 10 + (k % 3) * (G * CELL + 10), oy = 14 + Math.floor(k / 3) * (G * CELL + 18);
    gx.fillStyle = '#141414'; gx.fillText(D.grid_titles[k] + (k === 6 && fr.cand >= 0 ? ' (unit ' + fr.cand + ')' : ''), ox, oy - 3);
    if (!fr.grids) { gx.fillStyle = '#f4f1e8'; gx.fillRect(ox, oy, G * CELL, G * CELL); continue; }
    const g = fr.grids[k];
    for (let r = 0; r < G; r++) for (let c = 0; c < G; c++) { gx.fillStyle = magma(g[r * G + c] / 99);
      gx.fillRect(ox + c * CELL, oy + r * CELL, CELL, CELL); } } }
let k = 0, playing = true, last = 0;
function tick(t) { const speed = parseFloat(document.getElementById('speed').value);
  if (playing && t - last >= 1000 / (D.fps * speed)) { last = t; draw(k); k = (k + 1) % N; }
  requestAnimationFrame(tick); }
document.getElementById('play').onclick = function () { playing = !playing; this.textContent = playing ? 'pause' : 'play'; };
slider.oninput = function () { playing = false; document.getElementById('play').textContent = 'play';
  k = parseInt(this.value); draw(k); };
draw(0); requestAnimationFrame(tick);
</script></body></html>
"""
