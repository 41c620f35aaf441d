"""Unit types as data: one row per type, one column per stat (Brood War values, no upgrades).

A second unit type is a new row in ``UNIT_TYPES``; the rules read every number from the table.
Sources are in ../shared/reference/brood-war-marine.md (BWAPI UnitType.cpp / WeaponType.cpp, OpenBW).
"""

from __future__ import annotations

import math

import numpy as np

from starcraft_rl.sim.damage import DAMAGE_TYPES, FP, SIZES, deal_damage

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
# the engine's damage rule (sim/damage.py; COMBAT below has each type's numbers and sources)
SHIELDS_MAX = 21  # points (protoss); 0: none
SIZE = 22  # damage.SIZE_* (small, medium, large)
DAMAGE_TYPE = 23  # damage.DAMAGE_* of the ground weapon (DAMAGE above is its damage a hit)
HITS = 24  # hits an attack, each through the whole damage rule (the zealot's two blades)
HP_REGEN = 25  # 1/256 hit points a frame a hurt unit regains (zerg: 4; OpenBW update_unit_values)
ORDER_ON_READY = 26  # 1: the order runs in every frame the weapon is ready (the zergling's rule; timing=engine)
# derived columns, filled by unit_table() so the compiled rules need no trigonometry
COS_TURN = 27
SIN_TURN = 28
COS_MOVE_ANGLE = 29
COS_ATTACK_ANGLE = 30
N_UNIT_FIELDS = 31
N_DATA_FIELDS = 27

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
    # the damage rule's numbers, COMBAT["marine"]'s (tests/test_damage.py holds them equal)
    "shields_max": 0.0,
    "size": float(SIZES["small"]),
    "damage_type": float(DAMAGE_TYPES["normal"]),
    "hits": 1.0,
    "hp_regen": 0.0,  # no regeneration (the zerg's 4/256 a frame: ut_regens_hp)
    "order_on_ready": 0.0,  # the zergling's rule of update_unit_values (l. 1221-1222) only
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


# --- the ground combat units' combat numbers (issue 26) ------------------------------------------------
# Hit points, shields, armor and size: BWAPI ``bwapi/BWAPILIB/Source/UnitType.cpp`` at commit 5f2e40b
# (defaultMaxHP l. 559-562, defaultMaxSP l. 572-574, defaultArmorAmount l. 853-855, unitSize
# l. 1382-1387, groundWeaponHits l. 1362-1364); weapons: ``WeaponType.cpp`` (defaultWpnDamageAmt
# l. 152-156, wpnDamageCooldowns l. 171-175, wpnMaxRange l. 194-198, splash radii l. 203-219, damageType
# l. 401-408). ``hits``: the weapon's hits an attack (groundWeaponHits; the zealot's two blades are two
# separate hits, each through the whole damage rule, sim/damage.py). Only the marine plays yet: the
# others' movement and attack timing (iscript) come with their rows of UNIT_TYPES.
COMBAT: dict[str, dict] = {
    "marine": {"hp": 40, "shields": 0, "armor": 0, "size": "small", "weapon": "Gauss_Rifle", "damage": 6,
               "damage_type": "normal", "hits": 1, "cooldown": 15, "range": 128, "splash": (0, 0, 0)},
    # BWAPI: Flame_Thrower 8 concussive, 3 hits, splash 15/20/25 (Enemy_Splash); in the engine each hit is
    # a bullet placed ahead of the firebat (attack_with_forward_offset) that splashes where it lands, so
    # how many reach one target depends on where it stands: it is no attacker of shots_to_kill
    "firebat": {"hp": 50, "shields": 0, "armor": 1, "size": "small", "weapon": "Flame_Thrower", "damage": 8,
                "damage_type": "concussive", "hits": 3, "cooldown": 22, "range": 32, "splash": (15, 20, 25)},
    "vulture": {"hp": 80, "shields": 0, "armor": 0, "size": "medium", "weapon": "Fragmentation_Grenade",
                "damage": 20, "damage_type": "concussive", "hits": 1, "cooldown": 30, "range": 160,
                "splash": (0, 0, 0)},
    "zergling": {"hp": 35, "shields": 0, "armor": 0, "size": "small", "weapon": "Claws", "damage": 5,
                 "damage_type": "normal", "hits": 1, "cooldown": 8, "range": 15, "splash": (0, 0, 0)},
    "hydralisk": {"hp": 80, "shields": 0, "armor": 0, "size": "medium", "weapon": "Needle_Spines", "damage": 10,
                  "damage_type": "explosive", "hits": 1, "cooldown": 15, "range": 128, "splash": (0, 0, 0)},
    "zealot": {"hp": 100, "shields": 60, "armor": 1, "size": "small", "weapon": "Psi_Blades", "damage": 8,
               "damage_type": "normal", "hits": 2, "cooldown": 22, "range": 15, "splash": (0, 0, 0)},
    "dragoon": {"hp": 100, "shields": 80, "armor": 1, "size": "large", "weapon": "Phase_Disruptor", "damage": 20,
                "damage_type": "explosive", "hits": 1, "cooldown": 30, "range": 128, "splash": (0, 0, 0)},
}
SPLASH_ATTACKERS = ("firebat",)
"""weapons whose hits reach a target by splash geometry: no fixed count of shots to kill"""


def shots_to_kill(attacker: str, defender: str) -> int:
    """Attacks the attacker needs to kill a full-health defender, every hit landing, no upgrades and
    no regeneration: the engine's damage rule hit by hit (sim/damage.py, OpenBW weapon_deal_damage)."""
    if attacker in SPLASH_ATTACKERS:
        raise ValueError(f"{attacker}: its hits land by splash geometry, not a fixed count an attack")
    a, d = COMBAT[attacker], COMBAT[defender]
    hp, shields = d["hp"] * FP, d["shields"] * FP
    attacks = 0
    while hp > 0:
        attacks += 1
        for _ in range(a["hits"]):
            lost_shields, lost_hp = deal_damage.py_func(a["damage"] * FP, 1, shields, d["armor"] * FP, 0,
                                                        SIZES[d["size"]], DAMAGE_TYPES[a["damage_type"]])
            shields -= lost_shields
            hp -= lost_hp
            if hp <= 0:
                break
    return attacks
