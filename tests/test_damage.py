"""The engine's damage rule (starcraft_rl/sim/damage.py, OpenBW weapon_deal_damage) and the ground combat
units' numbers (sim/units.py COMBAT; issue 26): shots to kill for every attacker and target pair,
written out by hand from the unit numbers and the rule, not computed by the code under test."""

from __future__ import annotations

import pytest

from starcraft_rl.sim.damage import (
    DAMAGE_CONCUSSIVE,
    DAMAGE_EXPLOSIVE,
    DAMAGE_NORMAL,
    FP,
    SIZE_FACTORS,
    SIZE_LARGE,
    SIZE_MEDIUM,
    SIZE_SMALL,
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
