"""Unit types as data: one row per type, one column per stat (Brood War values, no upgrades).

A unit type is a row of ``UNIT_TYPES``; the rules read every number from the table. The marine's
sources are in ../shared/reference/brood-war-marine.md (BWAPI UnitType.cpp / WeaponType.cpp, OpenBW);
the other types' numbers are in ``COMBAT`` below (BWAPI, with file and line) and their timing and
movement are read from the game's iscript and flingy.dat (docs/unit-types.md: where each number comes
from and how a frame is counted).

Which types play: the rows of ``UNIT_TYPES`` (``settings.PLAYABLE``, the scenario names' spelling).
All seven play. Six move by their Walking script (a fixed step a frame); the vulture moves by its
flingy.dat physics (``ACCEL``, ``TOP_SPEED``: rules._move_flingy).
"""

from __future__ import annotations

import math

import numpy as np

from starcraft_rl.sim.damage import DAMAGE_TYPES, FP, SIZES, deal_damage
from starcraft_rl.sim.settings import PLAYABLE, UNIT_NAMES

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
SPEED = 9  # px per frame: a walk cycle's mean (WALK_* below is what the tick moves; no acceleration)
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
HIT_GAP = 27  # frames between an attack's hits (the zealot's second blade); 0: all hits at once
# splash (the firebat's flames, rules.land_bullets): each hit lands at a point SHIFT_k px ahead of the
# attacker and hits every enemy whose box is within SPLASH_OUTER px of it (full damage within
# SPLASH_INNER, half within SPLASH_MEDIUM, a quarter beyond); SPLASH_OUTER 0: no splash
SPLASH_INNER = 28
SPLASH_MEDIUM = 29
SPLASH_OUTER = 30
SHIFT_0 = 31  # SHIFT_0 .. SHIFT_0 + MAX_HITS - 1: px ahead of the attacker of hit k's point
MAX_HITS = 3
# a flying shot (the dragoon's Phase Disruptor, rules._fly): the bullet's flingy.dat acceleration and top
# speed, 1/256 px a frame; FLIGHT_TOP 0: the shot does not fly (it lands BULLET_DELAY frames on)
FLIGHT_ACCEL = SHIFT_0 + MAX_HITS
FLIGHT_TOP = FLIGHT_ACCEL + 1
FLIGHT_FOLLOWS = FLIGHT_TOP + 1  # 1: the bullet follows its target (the dragoon's); 0: it flies to the point
# its target stood at when it was made (the vulture's grenade; weapons.dat "fly"), its flight then known at once
FLIGHT_FORWARD = FLIGHT_FOLLOWS + 1  # px ahead of the shooter (along its heading) where the bullet is made
# a unit the engine moves by its flingy.dat physics (movement type 0, the vulture; rules._move_flingy):
# its acceleration and top speed in 1/256 px a frame; ACCEL 0: the unit moves by its walk cycle below
ACCEL = FLIGHT_FORWARD + 1
TOP_SPEED = ACCEL + 1
# walking: px moved in each frame of the walk cycle (the iscript's Walking "move" opcodes, one a frame)
WALK_LEN = TOP_SPEED + 1  # frames in the cycle
WALK_0 = WALK_LEN + 1  # WALK_0 .. WALK_0 + MAX_WALK - 1: the steps
MAX_WALK = 8
N_DATA_FIELDS = WALK_0 + MAX_WALK
# derived columns, filled by unit_table() so the compiled rules need no trigonometry
COS_TURN = N_DATA_FIELDS
SIN_TURN = N_DATA_FIELDS + 1
COS_MOVE_ANGLE = N_DATA_FIELDS + 2
COS_ATTACK_ANGLE = N_DATA_FIELDS + 3
COS_VELOCITY_TURN = N_DATA_FIELDS + 4  # a flingy mover's velocity turns at half its turn rate (unit_turn_rate)
SIN_VELOCITY_TURN = N_DATA_FIELDS + 5
N_UNIT_FIELDS = N_DATA_FIELDS + 6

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
    "hit_gap": 0.0,  # one hit an attack
    "splash_inner": 0.0,  # no splash (the firebat's flames: FIREBAT)
    "splash_medium": 0.0,
    "splash_outer": 0.0,
    "shift_0": 0.0,
    "shift_1": 0.0,
    "shift_2": 0.0,
    "flight_accel": 0.0,  # the Gauss Rifle's bullet appears at its target: no flight
    "flight_top": 0.0,
    "flight_follows": 0.0,
    "flight_forward": 0.0,
    "accel": 0.0,  # moved by its Walking script (flingy.dat movement type 2), not by acceleration
    "top_speed": 0.0,
    # the marine's Walking script moves 4 px in each of its 8 frames (iscript @0x71b6)
    "walk": (4.0,),
}

_TURN = 1.0 / 256.0 * FULL_TURN  # the engine's unit of direction: 1/256 of a turn


def _iscript_mover(**numbers) -> dict:
    """A row for a unit the engine moves by its Walking script (flingy movement type 2, like the
    marine): it stands while its heading is 45 degrees or more off its path, and turns at its
    flingy.dat turn rate. ``timing=frame``'s fields are NaN: that timing is run formats 1 and 2's,
    marines only (settings.py refuses other types with it). ``speed`` is the walk cycle's mean."""
    row = {**MARINE, "move_angle": math.radians(45.0), "first_attack_delay": math.nan,
           "repeat_attack_delay": math.nan, "bullet_delay": 1.0}
    row.update(numbers)
    row["speed"] = sum(row["walk"]) / len(row["walk"])
    assert row.keys() == MARINE.keys()
    return row


# Numbers: COMBAT below (BWAPI UnitType.cpp / WeaponType.cpp lines); boxes, sight and acquisition
# ranges: docs/unit-types.md section 1; turn rates, attack angles and the walk cycles from flingy.dat,
# weapons.dat and the iscript (ICE's copy of the game's data, checked against a second copy), and the
# frames of each attack from the iscript counted with OpenBW's interpreter: docs/unit-types.md
# sections 2-4. Frame 0 is the frame an attack starts (its cooldown drawn, attack_unit_fire_weapon).
ZERGLING = _iscript_mover(
    hp_max=35.0, armor=0.0, damage=5.0, cooldown=8.0, weapon_range=15.0,
    box_left=8.0, box_up=4.0, box_right=7.0, box_down=11.0,
    turn_rate=27.0 * _TURN, attack_angle=16.0 * _TURN,
    move_lock=3.0,  # the hit at frame 1, nobrkcodeend + gotorepeatattk at frame 4
    acquisition_range=96.0, sight_range=160.0,
    engine_first_shot=1.0, engine_repeat_shot=1.0,  # GndAttkInit is GndAttkRpt: attackmelee at frame 1
    shields_max=0.0, size=float(SIZES["small"]), damage_type=float(DAMAGE_TYPES["normal"]), hits=1.0,
    hp_regen=4.0, order_on_ready=1.0, hit_gap=0.0,
    # ZerglingWalking: move 2, 8, 9, 5, 6, 7, 2, loop; the iscript runs again after the movement in a
    # walk's first frame, so a cycle moves 8, 9, 5, 6, 7, 2, 2 (docs/unit-types.md section 4)
    walk=(8.0, 9.0, 5.0, 6.0, 7.0, 2.0, 2.0),
)
HYDRALISK = _iscript_mover(
    hp_max=80.0, armor=0.0, damage=10.0, cooldown=15.0, weapon_range=128.0,
    box_left=10.0, box_up=10.0, box_right=10.0, box_down=12.0,
    turn_rate=27.0 * _TURN, attack_angle=16.0 * _TURN,
    move_lock=2.0,  # the shot, then two frames to gotorepeatattk
    acquisition_range=128.0, sight_range=192.0,
    engine_first_shot=4.0, engine_repeat_shot=0.0,  # GndAttkInit's four frames, then GndAttkRpt's attack
    shields_max=0.0, size=float(SIZES["medium"]), damage_type=float(DAMAGE_TYPES["explosive"]), hits=1.0,
    hp_regen=4.0, order_on_ready=0.0, hit_gap=0.0,
    walk=(2.0, 2.0, 6.0, 6.0, 6.0, 2.0, 2.0),  # HydraliskWalking: move 2, 2, 2, 6, 6, 6, 2, loop
)
ZEALOT = _iscript_mover(
    hp_max=100.0, armor=1.0, damage=8.0, cooldown=22.0, weapon_range=15.0,
    box_left=11.0, box_up=5.0, box_right=11.0, box_down=13.0,
    turn_rate=40.0 * _TURN, attack_angle=16.0 * _TURN,
    move_lock=4.0,  # from the first blade (frame 3 of a first attack) to gotorepeatattk (frame 7)
    acquisition_range=96.0, sight_range=224.0,
    engine_first_shot=3.0, engine_repeat_shot=2.0,  # the first attackmelee; the second comes hit_gap later
    shields_max=60.0, size=float(SIZES["small"]), damage_type=float(DAMAGE_TYPES["normal"]), hits=2.0,
    hp_regen=0.0, order_on_ready=0.0, hit_gap=2.0,
    walk=(4.0,),  # ZealotWalking: move 4 in each of its 8 frames
)

# The firebat's Flame Thrower (weapons.dat, ICE's copy: behaviour 5 "appear at source unit", hit type 3
# enemy splash, radii 15/20/25, damage 8 concussive, factor 1, upward offset 0). Its attack script
# (iscript 69, docs/unit-types.md section 3) makes three flames with ``attkshiftproj 24``, ``52`` and
# ``80`` at frames 0, 1 and 2 of every attack (first or repeated): each a bullet at the firebat's
# position plus 24, 52 or 80 px along its heading (``fire_weapon``, l. 14519-14534), whose script
# (iscript 292: ``wait 5, domissiledmg``) deals its splash 5 frames later (``bullet_deal_splash_damage``,
# l. 13775-13822). A flame is made only while the firebat has its target (``attack_with_forward_offset``,
# l. 14696-14701): rules.land_bullets drops the flames not yet made when the firebat or its target dies.
FIREBAT = _iscript_mover(
    hp_max=50.0, armor=1.0, damage=8.0, cooldown=22.0, weapon_range=32.0,
    box_left=11.0, box_up=7.0, box_right=11.0, box_down=14.0,
    turn_rate=40.0 * _TURN, attack_angle=16.0 * _TURN,
    bullet_delay=6.0,  # the first flame's splash 5 frames after the attack starts; the tick lands a hit
    # at the start of the next tick (a marine's hit, dealt in its shot's frame, has bullet_delay 1)
    move_lock=9.0,  # the FlameThrower overlay (image 421, iscript 312): nobrkcodeend, gotorepeatattk at frame 9
    acquisition_range=96.0, sight_range=224.0,
    engine_first_shot=0.0, engine_repeat_shot=0.0,  # the first attkshiftproj at frame 0 of either
    shields_max=0.0, size=float(SIZES["small"]), damage_type=float(DAMAGE_TYPES["concussive"]), hits=3.0,
    hp_regen=0.0, order_on_ready=0.0, hit_gap=1.0,  # three flames, a frame apart
    splash_inner=15.0, splash_medium=20.0, splash_outer=25.0, shift_0=24.0, shift_1=52.0, shift_2=80.0,
    walk=(4.0,),  # FirebatWalking: move 4 in each of its 8 frames
)

# The dragoon: its Phase Disruptor's bullet follows its target (weapons.dat behaviour 1, flingy 159:
# top speed 17067, acceleration 850, in 1/256 px a frame; ICE's copy, docs/unit-types.md section 3),
# made at the dragoon's centre (forward and upward offsets 0) by ``attackwith`` at frame 7 of a first
# attack and frame 1 of a repeat (iscript 153: GndAttkInit's six frames, then GndAttkRpt's two). Its
# script has no nobrk: as for every type here, a new order before the shot cancels it.
DRAGOON = _iscript_mover(
    hp_max=100.0, armor=1.0, damage=20.0, cooldown=30.0, weapon_range=128.0,
    box_left=15.0, box_up=15.0, box_right=16.0, box_down=16.0,
    turn_rate=40.0 * _TURN, attack_angle=128.0 * _TURN,  # Phase Disruptor: 128/256, a half turn
    bullet_delay=1.0,  # the shot's tick marker (battle.BULLET_TIMER); it lands when it reaches its target
    move_lock=1.0,  # gotorepeatattk one frame after attackwith
    acquisition_range=128.0, sight_range=256.0,  # units.dat 0 tiles, raised to the weapon's 4
    engine_first_shot=7.0, engine_repeat_shot=1.0,
    shields_max=80.0, size=float(SIZES["large"]), damage_type=float(DAMAGE_TYPES["explosive"]), hits=1.0,
    hp_regen=0.0, order_on_ready=0.0, hit_gap=0.0,
    flight_accel=850.0, flight_top=17067.0, flight_follows=1.0,
    # DragoonWalking: move 4, 6, 8, 8, 2, 2, 6, 6, loop (iscript.lua 9331-9357); as for the zergling, a
    # walk's first frame runs the script past its first move, so a cycle moves:
    walk=(6.0, 8.0, 8.0, 2.0, 2.0, 6.0, 6.0, 4.0),
)

# The vulture: the one unit here the engine moves by its flingy.dat physics (movement type 0; flingy 88:
# top speed 1707, acceleration 100, halt distance 14569, turn rate 40; ICE's copy of flingy.dat,
# docs/unit-types.md section 4). BWAPI's topSpeed 6.4 px is a rounding; 1707 / 256 = 6.67 px a frame,
# and 1707^2 / (2 x 100) = 14569 is BWAPI's own halt distance. No Walking script moves it (its
# Walking is ``wait 125``): rules._move_flingy accelerates it, turns its velocity at half its turn
# rate, brakes it within its halt distance, and slides it to a stop. Its Fragmentation Grenade
# (weapons.dat behaviour 0 "fly", flingy 145: top speed 8533, acceleration 667; made 20 px ahead of
# it, attack angle 64/256) is fired by ``wait 1, attackwith 1, gotorepeatattk`` (iscript 86, its
# GndAttkInit and GndAttkRpt alike): at frame 0 of either attack, no lock after it.
VULTURE = {
    **MARINE,
    "hp_max": 80.0, "armor": 0.0, "damage": 20.0, "cooldown": 30.0, "weapon_range": 160.0,
    "box_left": 16.0, "box_up": 16.0, "box_right": 15.0, "box_down": 15.0,
    "speed": 1707.0 / 256.0,  # its top speed, px a frame
    "turn_rate": 40.0 * _TURN,
    "move_angle": math.pi,  # a flingy mover never stands to turn (the 45 degree rule is movement type 2's)
    "attack_angle": 64.0 * _TURN,
    "first_attack_delay": math.nan, "repeat_attack_delay": math.nan,  # timing=frame: marines only
    "bullet_delay": 1.0,  # unused: the grenade's flight is counted at the shot (rules._launch)
    "move_lock": 0.0,  # gotorepeatattk right after attackwith
    "acquisition_range": 160.0,  # units.dat 0 tiles, raised to the weapon's 5 (set_acquisition_ranges)
    "sight_range": 256.0,  # BWAPI UnitType.cpp: 8 tiles
    "engine_first_shot": 0.0, "engine_repeat_shot": 0.0,
    "shields_max": 0.0, "size": float(SIZES["medium"]), "damage_type": float(DAMAGE_TYPES["concussive"]),
    "hits": 1.0, "hp_regen": 0.0, "order_on_ready": 0.0, "hit_gap": 0.0,
    "flight_accel": 667.0, "flight_top": 8533.0, "flight_follows": 0.0, "flight_forward": 20.0,
    "accel": 100.0, "top_speed": 1707.0,
    "walk": (1707.0 / 256.0,),  # unused (ACCEL > 0)
}

UNIT_TYPES: dict[str, dict] = {"marine": MARINE, "firebat": FIREBAT, "vulture": VULTURE, "zergling": ZERGLING,
                               "hydralisk": HYDRALISK, "zealot": ZEALOT, "dragoon": DRAGOON}
"""the types that play, in the order of settings.UNIT_NAMES"""
_FIELD_ORDER = [k for k in MARINE if k != "walk"]
assert len(_FIELD_ORDER) == WALK_LEN


def unit_table(names: list[str] | tuple[str, ...] = ("marine",)) -> np.ndarray:
    """Stats of the named unit types, shape (n_types, N_UNIT_FIELDS), row i is type id i."""
    table = np.zeros((len(names), N_UNIT_FIELDS))
    for i, name in enumerate(names):
        row = UNIT_TYPES[name]
        for field in ("box_left", "box_up", "box_right", "box_down", "weapon_range"):
            # the engine's geometry is in whole pixels, and geometry.update_geometry relies on it
            if row[field] != int(row[field]) or row[field] < 0:
                raise ValueError(f"unit type {name!r}: {field}={row[field]} must be a whole number of pixels >= 0")
        walk = row["walk"]
        if not 1 <= len(walk) <= MAX_WALK:
            raise ValueError(f"unit type {name!r}: a walk cycle of 1 to {MAX_WALK} frames, got {len(walk)}")
        table[i, :WALK_LEN] = [row[field] for field in _FIELD_ORDER]
        table[i, WALK_LEN] = len(walk)
        table[i, WALK_0:WALK_0 + len(walk)] = walk
    table[:, COS_TURN] = np.cos(table[:, TURN_RATE])
    table[:, SIN_TURN] = np.sin(table[:, TURN_RATE])
    table[:, COS_MOVE_ANGLE] = np.cos(table[:, MOVE_ANGLE])
    table[:, COS_ATTACK_ANGLE] = np.cos(table[:, ATTACK_ANGLE])
    table[:, COS_VELOCITY_TURN] = np.cos(table[:, TURN_RATE] / 2.0)
    table[:, SIN_VELOCITY_TURN] = np.sin(table[:, TURN_RATE] / 2.0)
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

assert tuple(UNIT_TYPES) == PLAYABLE and tuple(COMBAT) == UNIT_NAMES, "sim/settings.py names the types in this order"
