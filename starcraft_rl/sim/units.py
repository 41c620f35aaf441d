"""Unit types as data: one row per type, one column per stat (Brood War values, no upgrades).

A second unit type is a new row in ``UNIT_TYPES``; the rules read every number from the table.
Sources are in ../shared/reference/brood-war-marine.md (BWAPI UnitType.cpp / WeaponType.cpp, OpenBW).
"""

from __future__ import annotations

import math

import numpy as np

# Column indices of the unit table (compile-time constants inside numba code).
HP_MAX = 0
ARMOR = 1
DAMAGE = 2  # per hit, normal damage type (100% against every size)
COOLDOWN = 3  # nominal frames between shots; the engine adds uniform{-1,0,+1,+2}
WEAPON_RANGE = 4  # px, edge to edge between bounding boxes
BOX_LEFT = 5  # bounding box extents from the centre, px
BOX_UP = 6
BOX_RIGHT = 7
BOX_DOWN = 8
SPEED = 9  # px per frame, no acceleration
TURN_RATE = 10  # radians per frame
MOVE_ANGLE = 11  # radians: the unit stands while its heading is this far or more off its path
ATTACK_ANGLE = 12  # radians: the unit fires only when facing its target within this angle
FIRST_ATTACK_DELAY = 13  # frames from the start of an attack to the shot
REPEAT_ATTACK_DELAY = 14  # frames from weapon ready to the shot, in a repeated attack on one target
BULLET_DELAY = 15  # frames from the shot to the hit
MOVE_LOCK = 16  # frames after a shot before the unit may move or turn again
ACQUISITION_RANGE = 17  # px, box distance within which the built-in AI picks targets
SIGHT_RANGE = 18  # px
# timing=engine (rules.py): frames from an attack's start (its cooldown drawn) to its shot
ENGINE_FIRST_SHOT = 19  # a first attack (the attack animation starts from rest)
ENGINE_REPEAT_SHOT = 20  # a repeated attack (the animation still in its repeat loop)
# derived columns, filled by unit_table() so the compiled rules need no trigonometry
COS_TURN = 21
SIN_TURN = 22
COS_MOVE_ANGLE = 23
COS_ATTACK_ANGLE = 24
N_UNIT_FIELDS = 25
N_DATA_FIELDS = 21

FULL_TURN = 2.0 * math.pi

MARINE = {
    "hp_max": 40.0,  # BWAPI UnitType.cpp
    "armor": 0.0,
    "damage": 6.0,  # Gauss Rifle, BWAPI WeaponType.cpp
    "cooldown": 15.0,  # BWAPI WeaponType.cpp; OpenBW adds (lcg_rand & 3) - 1
    "weapon_range": 128.0,  # BWAPI WeaponType.cpp; OpenBW unit_target_in_range (box to box)
    "box_left": 8.0,  # BWAPI UnitType.cpp: 8 left, 9 up, 8 right, 10 down -> 17 x 20 px
    "box_up": 9.0,
    "box_right": 8.0,
    "box_down": 10.0,
    "speed": 4.0,  # BWAPI UnitType.cpp; no acceleration or halt distance
    "turn_rate": 40.0 / 256.0 * FULL_TURN,  # OpenBW update_unit_heading: 40/256 turn per frame
    "move_angle": math.radians(45.0),  # OpenBW update_current_speed_towards_waypoint
    # weapons.dat "attack angle" 16/256 of a turn for the Gauss Rifle (our reading of the data files;
    # the reference sheet does not list it). A marine turns 56 degrees a frame, so this costs at
    # most a frame or two.
    "attack_angle": 16.0 / 256.0 * FULL_TURN,
    "first_attack_delay": 3.0,  # marine iscript GndAttkInit (reference: "about 3 frames")
    "repeat_attack_delay": 1.0,  # marine iscript GndAttkRpt ("about 1 frame")
    "bullet_delay": 1.0,  # OpenBW bullet_state_init: the hit lands within 1 frame
    "move_lock": 6.0,  # iscript nobrk section after the shot ("about 6 frames (5-6)")
    "acquisition_range": 128.0,  # OpenBW set_acquisition_ranges
    "sight_range": 224.0,  # BWAPI UnitType.cpp, 7 tiles
    # timing=engine: the marine's iscript counted with OpenBW's interpreter (docs/engine-timing.md
    # section 2): GndAttkInit plays three frames with a "wait 1" between them, then GndAttkRpt's
    # "attackwith 1" fires, two frames after the start; a repeated attack (GndAttkRpt again, no
    # other animation since) fires in its start frame. SparCraft's AnimationFrameData (8 frames to a
    # first attack's end, 6 to a repeat's) agrees with the 6 frames of move_lock after the shot.
    # (timing=frame keeps first/repeat_attack_delay above, counted from the weapon being ready.)
    "engine_first_shot": 2.0,
    "engine_repeat_shot": 0.0,
}

UNIT_TYPES: dict[str, dict[str, float]] = {"marine": MARINE}
_FIELD_ORDER = list(MARINE.keys())
assert len(_FIELD_ORDER) == N_DATA_FIELDS


def unit_table(names: list[str] | tuple[str, ...] = ("marine",)) -> np.ndarray:
    """Stats of the named unit types, shape (n_types, N_UNIT_FIELDS), row i is type id i."""
    table = np.zeros((len(names), N_UNIT_FIELDS))
    for i, name in enumerate(names):
        row = UNIT_TYPES[name]
        for field in ("box_left", "box_up", "box_right", "box_down", "weapon_range"):
            # the engine's geometry is in whole pixels, and geometry.update_geometry relies on it
            if row[field] != int(row[field]) or row[field] < 0:
                raise ValueError(f"unit type {name!r}: {field}={row[field]} must be a whole number of pixels >= 0")
        table[i, :N_DATA_FIELDS] = [row[field] for field in _FIELD_ORDER]
    table[:, COS_TURN] = np.cos(table[:, TURN_RATE])
    table[:, SIN_TURN] = np.sin(table[:, TURN_RATE])
    table[:, COS_MOVE_ANGLE] = np.cos(table[:, MOVE_ANGLE])
    table[:, COS_ATTACK_ANGLE] = np.cos(table[:, ATTACK_ANGLE])
    return table


def shots_to_kill(attacker: str, defender: str) -> int:
    """Hits the attacker needs to kill a full-health defender (OpenBW weapon_deal_damage)."""
    a, d = UNIT_TYPES[attacker], UNIT_TYPES[defender]
    per_hit = max(a["damage"] - d["armor"], 0.5)
    return int(math.ceil(d["hp_max"] / per_hit))  # noqa: RUF046 -- the count of hits, an int whatever the input types
