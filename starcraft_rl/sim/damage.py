"""The engine's damage rule, in its own 1/256 fixed point: one hit of a weapon on a unit (OpenBW
``bwgame.h`` at commit 8265ec4, ``weapon_deal_damage``, l. 13658-13711; issue 26).

Hit points, shields and damage are integers in 1/256 of a point (``FP``), as the engine keeps them
(``fp8``). One hit, in the engine's order:

1. The damage is divided by the splash divisor (1, 2 or 4: a splash's inner, medium and outer ring,
   ``bullet_deal_splash_damage``) and is then at least half a point (``128``, l. 13662-13664).
2. Shields, if the unit has at least one whole point of them (l. 13671-13681): the shield armor (the
   Plasma Shields upgrade level) comes off the damage (if the damage is not larger, it is half a
   point), then the shields absorb as much of it as they hold. No unit armor, no size factor on this
   part.
3. Unit armor comes off what is left (to 0 at the least, l. 13684-13688).
4. The damage type against the unit's size (l. 13689-13706): explosive 50 / 75 / 100 %, concussive
   100 / 50 / 25 % against small / medium / large, normal 100 % (``SIZE_FACTORS``; fixed-point
   products round down).
5. If the shields took nothing, the hit points lose at least half a point (l. 13708): a hit partly
   absorbed by shields may leave the hit points as they were.

A weapon with several hits an attack (the zealot's two blades) deals each hit through all of this on
its own. Not here: shield and zerg regeneration (``update_unit_values``), splash geometry, upgrades
of damage (``weapon_damage_amount``), and what no ground unit of ours meets: a hallucination's double
damage, acid spores and the defensive matrix (before the floor) and the ignore-armor damage type.
"""

from __future__ import annotations

from starcraft_rl.sim.jit import inline_kernel

FP = 256
"""the engine's fixed point: 1/256 of a hit point (``fp8``)"""
HALF_POINT = 128

# unit sizes as the engine numbers them (units.dat; BWAPI UnitSizeTypes)
SIZE_INDEPENDENT = 0
SIZE_SMALL = 1
SIZE_MEDIUM = 2
SIZE_LARGE = 3
SIZES = {"small": SIZE_SMALL, "medium": SIZE_MEDIUM, "large": SIZE_LARGE}

# weapon damage types as the engine numbers them (weapons.dat; BWAPI DamageTypes)
DAMAGE_NONE = 0  # the engine's damage_type_none: no damage to anything
DAMAGE_EXPLOSIVE = 1
DAMAGE_CONCUSSIVE = 2
DAMAGE_NORMAL = 3
DAMAGE_TYPES = {"explosive": DAMAGE_EXPLOSIVE, "concussive": DAMAGE_CONCUSSIVE, "normal": DAMAGE_NORMAL}

SIZE_FACTORS = {
    DAMAGE_NONE: (0, 0, 0, 0),
    DAMAGE_EXPLOSIVE: (0, 128, 192, 256),  # independent, small, medium, large (l. 13691-13697)
    DAMAGE_CONCUSSIVE: (0, 256, 128, 64),  # l. 13698-13702
    DAMAGE_NORMAL: (256, 256, 256, 256),
}
"""the damage a type keeps against each size, in 256ths (the engine's ``damage *= N_fp8``)"""


@inline_kernel
def size_factor(damage_type: int, size: int) -> int:
    """SIZE_FACTORS[damage_type][size], in 256ths, as a compiled function can read it."""
    if damage_type == DAMAGE_EXPLOSIVE:
        return 0 if size == SIZE_INDEPENDENT else (128 if size == SIZE_SMALL else (192 if size == SIZE_MEDIUM else 256))
    if damage_type == DAMAGE_CONCUSSIVE:
        return 0 if size == SIZE_INDEPENDENT else (256 if size == SIZE_SMALL else (128 if size == SIZE_MEDIUM else 64))
    if damage_type == DAMAGE_NONE:
        return 0
    return 256


@inline_kernel
def deal_damage(damage: int, divisor: int, shields: int, armor: int, shield_armor: int, size: int,
                damage_type: int):
    """One hit of ``damage`` (1/256 points) with splash ``divisor`` on a unit with ``shields`` (1/256
    points), ``armor`` and ``shield_armor`` (1/256 points), of ``size`` (SIZE_*), from a weapon of
    ``damage_type`` (DAMAGE_*): (what its shields lose, what its hit points lose), both in 1/256
    points, in the order of the module docstring. The caller caps the hit points' loss at what the
    unit has (the engine kills it: ``unit_deal_damage``)."""
    damage = max(damage // divisor, HALF_POINT)
    shield_damage = 0
    if shields >= FP:
        if damage > shield_armor:
            damage -= shield_armor
        else:
            damage = HALF_POINT
        shield_damage = min(damage, shields)
        damage -= shield_damage
    damage = damage - armor if damage > armor else 0
    damage = (damage * size_factor(damage_type, size)) >> 8
    if shield_damage == 0 and damage < HALF_POINT:
        damage = HALF_POINT
    return shield_damage, damage
