"""The network input layout (Sec. II-B1, II-B2), one documented place.

For grid size G (9) and M unit slots a side (``max_units``, 6 by default):

    offset                      size    what (all normalised, Sec. II-B2)
    0                           G*G     enemy positions: enemies in the cell / enemies at the start
    G*G                         G*G     ally positions (other allies) / allies at the start
    2 G*G                       G*G     enemy hit points: sum of hp / hp_max in the cell
    3 G*G                       G*G     ally hit points (other allies)
    4 G*G                       G*G     allies' targets: at each enemy's cell, allies attacking it / allies at start
    5 G*G                       G*G     enemies' targets: at each ally's cell (self too), enemies attacking it / enemies at start
    6 G*G                       G*G     candidate target's position: 1 in its cell (attack candidates only)
    7 G*G                       G*G     dangerousness (Fig. 2): min(1, sum of damage per shot of the enemies
                                        whose reach covers the cell centre / own hit points)*
    8 G*G                       G*G     supported positions: allies whose reach covers the cell / allies at start
    9 G*G + 0                   1       own hit points / hp_max
    9 G*G + 1                   1       weapon status: cooldown left / (nominal cooldown + 2)
    9 G*G + 2                   1       Euclidean distance to the candidate / arena diagonal (attack only)
    9 G*G + 3                   1       1 if the candidate is the unit's previous target (attack only)
    9 G*G + 4                   1       allies attacking the candidate / allies at start (attack only)
    9 G*G + 5                   1       enemies attacking this unit / enemies at start
    9 G*G + 6                   1       the candidate's hit points / hp_max (attack only)
    9 G*G + 7                   M - 1   hit points / hp_max of the other allies, nearest first, then zeros
    9 G*G + 7 + M - 1           M       hit points / hp_max of the enemies, nearest first, then zeros

Other unit types than the marine (issue 26; one size for every army, so that networks trained on
one army play another): every "hit points / hp_max" is (hit points + shields) / (hp_max +
shields_max) (sensing.life_fraction), and * a shot's damage is the enemy type's attack on this
unit's type through the damage rule (its hits, armor, size: rules.hit_damage; a firebat's three flames
all count, the most one attack can deal to one unit, though a unit usually stands in two), over this unit's hit
points and shields. For marines both are the paper's numbers, bit for bit.

With ``agent.own_type=true`` (off by default, so the published networks keep their 747 inputs) nine
entries follow the enemy slots, the unit's own type and weapon as scalars, each over a fixed scale
(``OWN_TYPE_SCALES``: a type always reads the same, whatever the army or the unit table):

    9 G*G + 2 M + 6 + 0         1       (hp_max + shields_max) / 200
    ... + 1                     1       shields_max / (hp_max + shields_max)
    ... + 2                     1       armor / 4
    ... + 3                     1       size: small 0, medium 0.5, large 1
    ... + 4                     1       weapon range / 256 px (edge to edge; melee 15)
    ... + 5                     1       damage an attack (damage a hit x hits) / 40
    ... + 6                     1       nominal cooldown / 32 frames
    ... + 7                     1       speed (px a frame: the walk cycle's mean, or the top speed) / 8
    ... + 8                     1       damage type: normal 0, concussive 0.5, explosive 1

Why these and not a one-hot type: they say what a type does (it reaches, hits, lasts and runs),
so a network trained on some types reads a new one's numbers; a one-hot entry of a type no run has
met would be a weight never trained. They are the same for every row of a unit, so they shift the
first layer's input of that unit's decisions. A marine-only battle (the paper's) gains nothing from
them: every learning unit reads the same nine numbers.

Size: 9 G^2 + 2 M + 6 = 747 for G = 9, M = 6. The paper reports 671 inputs without their layout; nine
9x9 grids alone are 729 cells, so its grids cannot all have been 9x9 or not all cells were inputs.
We keep every cell of every grid. The candidate's own hit points (entry 9 G*G + 6) are our reading of
"hit points of enemies" for the enemy being evaluated: without it the network must match the
candidate grid against the hit-point grid cell by cell, which a 50-unit MLP learns slowly. Grids are centred on the unit and turned with its facing: column =
forward distance, row = distance to the unit's right (y grows downward), both in cells.
Per-unit slots beyond the scenario's size are zero, so a network for M = 6 plays 3v3 unchanged
(Sec. III-F). The evade network sees the same vector with the attack-only entries zero.
"""

from __future__ import annotations

import math

N_GRIDS = 9
G_ENEMY_POS, G_ALLY_POS, G_ENEMY_HP, G_ALLY_HP, G_ALLY_TARGETS, G_ENEMY_TARGETS, G_CANDIDATE, G_DANGER, G_SUPPORT = range(9)
GRID_NAMES = (
    "enemy positions",
    "ally positions",
    "enemy hit points",
    "ally hit points",
    "allies' targets",
    "enemies' targets",
    "candidate target",
    "dangerousness",
    "supported positions",
)
S_HP, S_WEAPON, S_DIST, S_SAME, S_ALLIES_ON_TARGET, S_ENEMIES_ON_ME, S_TARGET_HP = range(7)
N_SCALARS = 7
OWN_LIFE, OWN_SHIELD_SHARE, OWN_ARMOR, OWN_SIZE, OWN_RANGE, OWN_DAMAGE, OWN_COOLDOWN, OWN_SPEED, OWN_DAMAGE_TYPE = range(9)
N_OWN_TYPE = 9
OWN_TYPE_NAMES = ("own life (hp + shields)", "own shield share", "own armor", "own size", "own weapon range",
                  "own damage an attack", "own cooldown", "own speed", "own damage type")
OWN_TYPE_SCALES = (200.0, 1.0, 4.0, 1.0, 256.0, 40.0, 32.0, 8.0, 1.0)
"""what each own-type entry is divided by (size and damage type are mapped to 0, 0.5, 1 first)"""


def input_size(grid_cells: int = 9, max_units: int = 6, own_type: bool = False) -> int:
    """Length of the input vector for G = grid_cells and M = max_units (and the own-type entries)."""
    return N_GRIDS * grid_cells * grid_cells + N_SCALARS + (max_units - 1) + max_units + (N_OWN_TYPE if own_type else 0)


def own_type_offset(grid_cells: int, max_units: int) -> int:
    """Where the own-type entries start (agent.own_type=true)."""
    return input_size(grid_cells, max_units)


def describe(grid_cells: int = 9, max_units: int = 6, own_type: bool = False) -> list[tuple[int, int, str]]:
    """(offset, size, name) of every block, in order."""
    g2 = grid_cells * grid_cells
    out = [(k * g2, g2, f"grid: {name}") for k, name in enumerate(GRID_NAMES)]
    base = N_GRIDS * g2
    names = ["own hit points", "weapon status", "distance to candidate", "same target as before",
             "allies attacking candidate", "enemies attacking me", "candidate hit points"]
    out += [(base + k, 1, n) for k, n in enumerate(names)]
    out.append((base + N_SCALARS, max_units - 1, "ally hit points, nearest first"))
    out.append((base + N_SCALARS + max_units - 1, max_units, "enemy hit points, nearest first"))
    if own_type:
        off = own_type_offset(grid_cells, max_units)
        out += [(off + k, 1, n) for k, n in enumerate(OWN_TYPE_NAMES)]
    return out


def candidate_blocks(grid_cells: int = 9) -> tuple[slice, slice]:
    """Two blocks of the input that hold every attack-only entry (sensing.candidate_features): the
    candidate's grid, and the scalars from the distance to the candidate to its hit points (the one
    shared scalar among them, enemies attacking me, is the same in every row). Outside them a
    candidate's vector is the evade vector, so a linear layer's output for a candidate is its output
    for the evade row plus the layer on these entries' difference (learn/ppo.py)."""
    g2 = grid_cells * grid_cells
    base = N_GRIDS * g2
    return slice(G_CANDIDATE * g2, (G_CANDIDATE + 1) * g2), slice(base + S_DIST, base + S_TARGET_HP + 1)


def layout_of(size: int, max_units: int) -> tuple[int, bool]:
    """(G, own_type) of an input vector of ``size`` entries for M = ``max_units`` (input_size's
    inverse; unique: the own-type entries are nine, and 9 G^2 + 9 is 9 G'^2 for no G >= 1)."""
    for own_type in (False, True):
        rest = size - N_SCALARS - (max_units - 1) - max_units - (N_OWN_TYPE if own_type else 0)
        g = math.isqrt(max(0, rest) // N_GRIDS)
        if g >= 1 and input_size(g, max_units, own_type) == size:
            return g, own_type
    raise ValueError(f"{size} inputs fit no grid size with max_units={max_units}")


def grid_cells_of(size: int, max_units: int) -> int:
    """The grid size G of an input vector of ``size`` entries for M = ``max_units``."""
    return layout_of(size, max_units)[0]
