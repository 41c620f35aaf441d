"""The engine's damage rule (starcraft_rl/sim/damage.py, OpenBW weapon_deal_damage) and the ground combat
units' numbers (sim/units.py COMBAT; issue 26): shots to kill for every attacker and target pair,
written out by hand from the unit numbers and the rule, not computed by the code under test."""

from __future__ import annotations

import numpy as np
import pytest

from starcraft_rl.sim.damage import (
    DAMAGE_CONCUSSIVE,
    DAMAGE_EXPLOSIVE,
    DAMAGE_NORMAL,
    DAMAGE_TYPES,
    FP,
    SIZE_FACTORS,
    SIZE_LARGE,
    SIZE_MEDIUM,
    SIZE_SMALL,
    SIZES,
    deal_damage,
    size_factor,
)
from starcraft_rl.sim.units import COMBAT, MARINE, SPLASH_ATTACKERS, shots_to_kill

TARGETS = ("marine", "firebat", "vulture", "zergling", "hydralisk", "zealot", "dragoon")
SHOTS = {
    # attacks to kill, every hit landing, no upgrades, no regeneration. Per hit, in points (1/256 exact):
    # marine 6 normal: 6, firebat 5 (armor 1), zealot 6 on shields then 5, dragoon 6 on shields then 5
    "marine":    (7, 10, 14, 6, 14, 30, 34),
    # vulture 20 concussive: 20 small, 10 medium, 4.75 large after armor ((20 - 1) x 1/4)
    "vulture":   (2, 3, 8, 2, 8, 9, 26),
    # zergling 5 normal: 5, 4 against armor 1
    "zergling":  (8, 13, 16, 7, 16, 37, 41),
    # hydralisk 10 explosive: 5 small (4.5 after armor), 7.5 medium, 9 large after armor; shields take 10
    "hydralisk": (8, 12, 11, 7, 11, 29, 20),
    # zealot two hits of 8 normal an attack: 16, 14 against armor 1
    "zealot":    (3, 4, 5, 3, 5, 11, 13),
    # dragoon 20 explosive: 10 small (9.5 after armor), 15 medium, 19 large after armor; shields take 20
    "dragoon":   (4, 6, 6, 4, 6, 14, 10),
}


@pytest.mark.parametrize("attacker", list(SHOTS))
def test_shots_to_kill_every_pair(attacker):
    assert tuple(shots_to_kill(attacker, t) for t in TARGETS) == SHOTS[attacker]


def test_the_canonical_cases():
    assert shots_to_kill("dragoon", "marine") == 4  # 20 explosive x 0.5 against small
    assert shots_to_kill("zealot", "zergling") == 3  # 16 an attack, 35 hit points
    assert shots_to_kill("marine", "zealot") == 30  # 10 for the 60 shields, then 5 a shot
    assert shots_to_kill("marine", "marine") == 7


def test_the_firebat_has_no_fixed_count():
    assert SPLASH_ATTACKERS == ("firebat",) and COMBAT["firebat"]["splash"] == (15, 20, 25)
    with pytest.raises(ValueError, match="splash"):
        shots_to_kill("firebat", "zergling")


def test_shields_absorb_before_armor_and_size():
    # a dragoon's 20 explosive on a zealot's full shields: all 20 to the shields, nothing to the hit points
    assert deal_damage(20 * FP, 1, 60 * FP, FP, 0, SIZE_SMALL, DAMAGE_EXPLOSIVE) == (20 * FP, 0)
    # 2 points of shields left: they take 2, the other 18 lose the armor, then half (explosive, small)
    assert deal_damage(20 * FP, 1, 2 * FP, FP, 0, SIZE_SMALL, DAMAGE_EXPLOSIVE) == (2 * FP, (17 * FP) // 2)
    # partly absorbed, what is left below armor: the hit points keep everything (no half-point floor)
    assert deal_damage(6 * FP, 1, 5 * FP + 200, FP, 0, SIZE_SMALL, DAMAGE_NORMAL) == (5 * FP + 200, 0)
    # less than a whole point of shields does not absorb
    assert deal_damage(6 * FP, 1, 255, FP, 0, SIZE_SMALL, DAMAGE_NORMAL) == (0, 5 * FP)
    # shield armor: off the damage first; a hit not larger than it is half a point
    assert deal_damage(6 * FP, 1, 60 * FP, 0, 2 * FP, SIZE_SMALL, DAMAGE_NORMAL) == (4 * FP, 0)
    assert deal_damage(FP, 1, 60 * FP, 0, 2 * FP, SIZE_SMALL, DAMAGE_NORMAL) == (FP // 2, 0)


def test_armor_size_splash_and_the_half_point_floor():
    assert deal_damage(6 * FP, 1, 0, 0, 0, SIZE_SMALL, DAMAGE_NORMAL) == (0, 6 * FP)
    assert deal_damage(20 * FP, 1, 0, 0, 0, SIZE_MEDIUM, DAMAGE_CONCUSSIVE) == (0, 10 * FP)
    assert deal_damage(20 * FP, 1, 0, FP, 0, SIZE_LARGE, DAMAGE_CONCUSSIVE) == (0, (19 * FP) // 4)
    assert deal_damage(10 * FP, 1, 0, 0, 0, SIZE_MEDIUM, DAMAGE_EXPLOSIVE) == (0, (15 * FP) // 2)
    assert deal_damage(5 * FP, 1, 0, 10 * FP, 0, SIZE_SMALL, DAMAGE_NORMAL) == (0, FP // 2)  # armor above damage
    # a splash's medium and outer rings: the damage halved and quartered first, then the rest
    assert deal_damage(8 * FP, 2, 0, FP, 0, SIZE_SMALL, DAMAGE_CONCUSSIVE) == (0, 3 * FP)
    assert deal_damage(8 * FP, 4, 0, FP, 0, SIZE_MEDIUM, DAMAGE_CONCUSSIVE) == (0, FP // 2)  # 1 x 1/2, floored


def test_the_compiled_rule_and_its_table_agree():
    for damage_type, factors in SIZE_FACTORS.items():
        for size, factor in enumerate(factors):
            assert size_factor(damage_type, size) == size_factor.py_func(damage_type, size) == factor
    for args in [(20 * FP, 1, 2 * FP, FP, 0, SIZE_SMALL, DAMAGE_EXPLOSIVE), (8 * FP, 4, 0, FP, 0, SIZE_MEDIUM, 2)]:
        assert deal_damage(*args) == deal_damage.py_func(*args)


def test_the_marines_numbers_are_the_tables():
    m = COMBAT["marine"]
    assert (m["hp"], m["armor"], m["damage"], m["cooldown"], m["range"]) == (
        MARINE["hp_max"], MARINE["armor"], MARINE["damage"], MARINE["cooldown"], MARINE["weapon_range"])
    assert (m["shields"], SIZES[m["size"]], DAMAGE_TYPES[m["damage_type"]], m["hits"]) == (
        MARINE["shields_max"], MARINE["size"], MARINE["damage_type"], MARINE["hits"])


# --- the same attacks landed by the simulator (rules.land_bullets) ---------------------------------------
def _table(*names):
    """Unit table rows with the marine's movement and timing and each named type's combat numbers: every
    pair of the seven alike (the damage rule is the same for all, whatever a type's movement and timing)."""
    from starcraft_rl.sim import units as U

    rows = []
    for name in names:
        c, r = COMBAT[name], U.unit_table()[0].copy()
        r[[U.HP_MAX, U.SHIELDS_MAX, U.ARMOR, U.DAMAGE, U.HITS]] = c["hp"], c["shields"], c["armor"], c["damage"], c["hits"]
        r[U.SIZE], r[U.DAMAGE_TYPE] = SIZES[c["size"]], DAMAGE_TYPES[c["damage_type"]]
        rows.append(r)
    return np.array(rows)


def _attacks_to_kill(attacker: str, target: str, after: int = 0):
    """Attacks of ``attacker`` landed on a full-health ``target`` by land_bullets until it dies; and its
    (hit points, shields) after ``after`` of them."""
    from starcraft_rl.sim import battle as B
    from starcraft_rl.sim.rules import land_bullets

    table = _table(attacker, target)
    u = B.place_units([(100.0, 100.0)], [(140.0, 100.0)], table)
    u[1, B.TYPE], u[1, B.HP], u[1, B.SHIELDS] = 1.0, table[1, 0], COMBAT[target]["shields"]
    attacks, seen = 0, None
    while u[1, B.ALIVE] == 1.0 and attacks < 200:
        u[0, B.BULLET_TARGET], u[0, B.BULLET_TIMER] = 1.0, 1.0
        ev = B.empty_events(2)
        land_bullets(u, ev, table)
        attacks += 1
        assert ev[0, B.DEALT] == ev[1, B.RECEIVED] > 0.0
        if attacks == after:
            seen = (u[1, B.HP], u[1, B.SHIELDS])
    return attacks, seen


@pytest.mark.parametrize("attacker", list(SHOTS))
def test_the_simulator_lands_the_shots_to_kill_of_every_pair(attacker):
    assert tuple(_attacks_to_kill(attacker, t)[0] for t in TARGETS) == SHOTS[attacker]


def test_shields_go_first_in_the_simulator():
    # a marine on a zealot: 6 a shot to the 60 shields (10 shots), then 5 to the hit points (armor 1)
    assert _attacks_to_kill("marine", "zealot", after=1)[1] == (100.0, 54.0)
    assert _attacks_to_kill("marine", "zealot", after=10)[1] == (100.0, 0.0)
    assert _attacks_to_kill("marine", "zealot", after=11)[1] == (95.0, 0.0)
    # a zealot's two blades on a marine: 16 an attack
    assert _attacks_to_kill("zealot", "marine", after=1)[1] == (24.0, 0.0)


def test_shields_and_zerg_hit_points_regenerate_a_frame_at_a_time():
    from starcraft_rl.sim import battle as B
    from starcraft_rl.sim.rules import (
        CH_HP_BLUE,
        CH_HP_RED,
        SHIELD_REGEN,
        quiet_ticks,
        regenerate,
        regenerates,
    )
    from starcraft_rl.sim.units import HP_REGEN

    table = _table("zealot", "zergling")
    table[1, HP_REGEN] = 4.0  # the zerg's (its row in units.UNIT_TYPES comes with its movement)
    assert SHIELD_REGEN == 7 and regenerates(table) and not regenerates(_table("marine"))
    u = B.place_units([(100.0, 100.0)], [(300.0, 100.0), (300.0, 140.0)], table)
    u[1:, B.TYPE] = 1.0
    u[0, B.SHIELDS], u[0, B.HP] = 50.0, 90.0  # a zealot's hit points do not grow back
    u[1, B.HP], u[1, B.SHIELDS] = 20.0, 0.0
    u[2, B.HP], u[2, B.SHIELDS], u[2, B.ALIVE] = 0.0, 0.0, 0.0  # the dead regain nothing
    assert regenerate(u, table) == CH_HP_BLUE | CH_HP_RED
    assert (u[0, B.SHIELDS], u[0, B.HP], u[1, B.HP], u[2, B.HP]) == (50.0 + 7 / 256, 90.0, 20.0 + 4 / 256, 0.0)
    assert quiet_ticks(u, table, np.zeros((3, 3)), 10) == 0  # every tick changes hit points now
    u[0, B.SHIELDS], u[1, B.HP] = 60.0 - 1 / 256, 35.0
    regenerate(u, table)
    assert (u[0, B.SHIELDS], u[1, B.HP]) == (60.0, 35.0)  # capped at the maximum
    assert regenerate(u, table) == 0
    assert quiet_ticks(u, table, np.zeros((3, 3)), 10) == 10  # the same battle, nothing regenerating: quiet
