"""Typed configuration of every ``scrl`` command, and the checks of its values.

Hydra composes YAML from ``conf/`` over these structured configs (so it validates every key and
type); each command converts its config to these objects once, at the entry point, and calls the
object's ``check()``: every value, against the choices of the registry (starcraft_rl/registry.py:
players, learners) or the bounds below. A bad value raises ``UsageError``, whose message is one
line naming it and what is allowed (``scrl`` prints it and exits with status 2). The plain
functions (``train``, ``run_duel``, ...) call ``check()`` too, so a config fails the same way from
the command line and from Python. Checks that touch the file system (run folders, output files)
are not here: the entry points make them (starcraft_rl/paths.py and each command's module).

This module imports only the registry and sim/settings.py (a game's defaults and bounds), neither
of which imports numba: so reading the configs (``scrl --help``) compiles nothing, and no config
reaches up into the code that uses it. A command's game settings are one bundle,
``GameSettings`` (sim/settings.py), built by the config's ``game()``.

Defaults are the paper's (Table I, Sec. III/IV: ../shared/paper, ../shared/reference/paper-table1.csv)
unless marked (ours), in which case the docstring says why.
"""

from __future__ import annotations

import math
import numbers
import os
import re
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any, Optional

from starcraft_rl import registry
from starcraft_rl.sim.settings import (
    FORMATION,
    FORMATIONS,
    LATENCY,
    MAX_LATENCY,
    MAX_SIDE,
    MAX_TIME_LIMIT,
    PLAYABLE,
    TIME_LIMIT,
    TIMING,
    TIMINGS,
    GameSettings,
    ScenarioError,
    check_rules,
    parse_armies,
    scenario_name,
)

PRECISIONS = ("float64", "float32")
"""``algo.precision``: see LearnerConfig"""
PPO_CRITICS = ("local", "central")
"""``algo.ppo_critic``: see LearnerConfig"""
INIT_OUTPUTS = ("keep", "zero")
"""``init_output``: see TrainConfig"""
INIT_EXPLORATIONS = ("restart", "continue")
"""``init_exploration``: see TrainConfig"""
FORMATS = ("text", "json")
"""``format=``: readable lines or one JSON object"""
TEMPERATURE_UNITS = ("raw", "scaled")
"""``agent.temperature_units``: see AgentConfig"""
DEAD_REWARDS = ("mean_living", "own")
"""``agent.dead_reward``: see AgentConfig"""
END_REWARDS = ("all", "living")
"""``agent.end_reward``: see AgentConfig"""

# Upper bounds: far above any run of the paper, low enough that a typo fails at once rather than
# after hours or a memory error.
MAX_TRAIN_GAMES = 10_000_000
"""games of one training run: 200 times the paper's 50,000 (games.csv about 400 MB)"""
MAX_GAMES = 1_000_000_000
"""games of a duel or an evaluation (a few hours at full speed)"""
MAX_WORKERS = 256
MAX_HIDDEN = 4096
MAX_GRID_CELLS = 63
MAX_PASSES = 1000
"""NFS passes or epochs of one fit"""
MAX_FPS = 1000.0
MAX_RECORDING_BYTES = 2 * 2**30
"""a replay keeps every frame in memory: (time_limit + 1) x units x RECORDED_NUMBERS numbers of 8 bytes"""
RECORDED_NUMBERS = 45
"""numbers a recording keeps per unit and frame: the battle matrix's 38 columns and the events' 7
(sim/battle.py N_FIELDS + N_EVENTS; tests/test_replay.py holds the two equal)"""
SEED_LIMIT = 2**63
"""the random streams take the seed as an unsigned 64-bit integer (sim/rng.py)"""


class UsageError(ValueError):
    """Bad user input. The message is one line: the bad value and what is allowed."""


OPPONENTS = registry.SCRIPTS
"""the scripted players any side may be"""
ALGOS = registry.LEARNERS


# --- value checks: each raises UsageError naming the key, the value and what is allowed ---------
def _number(value: Any) -> bool:
    return not isinstance(value, bool) and isinstance(value, numbers.Real) and math.isfinite(value)


def _integer(value: Any) -> bool:
    return not isinstance(value, bool) and isinstance(value, numbers.Integral)  # numpy integers too


def one_of(key: str, value: Any, choices: Iterable[str]) -> None:
    choices = tuple(choices)
    if value not in choices:
        raise UsageError(f"{key}={value!r} is not one of {', '.join(choices)}")


def within(key: str, value: Any, low: float, high: float, what: str = "") -> None:
    if not _number(value) or not low <= value <= high:
        hint = f" ({what})" if what else ""
        raise UsageError(f"{key}={value!r}: must lie in [{low:g}, {high:g}]{hint}")


def above(key: str, value: Any, low: float, what: str = "") -> None:
    """A finite number more than ``low``."""
    if not _number(value) or value <= low:
        hint = f" ({what})" if what else ""
        raise UsageError(f"{key}={value!r}: must be a finite number more than {low:g}{hint}")


def finite(key: str, value: Any) -> None:
    if not _number(value):
        raise UsageError(f"{key}={value!r}: must be a finite number")


def count(key: str, value: Any, low: int, high: int, what: str = "") -> None:
    """An integer in [low, high]."""
    if not _integer(value) or not low <= value <= high:
        hint = f" ({what})" if what else ""
        raise UsageError(f"{key}={value!r}: must be an integer in [{low:,}, {high:,}]{hint}")


def seed(key: str, value: Any) -> None:
    if not _integer(value) or not 0 <= value < SEED_LIMIT:
        raise UsageError(f"{key}={value!r}: must be an integer in [0, 2^63)")


def script(key: str, value: Any) -> None:
    """A scripted player's name (registry.SCRIPTS)."""
    one_of(key, value, registry.SCRIPTS)


def blue_player(key: str, value: Any) -> None:
    """A player for blue in ``scrl duel``: a script, or one of the players that drive blue through
    the agent's controller (registry.AGENT_PLAYERS)."""
    one_of(key, value, registry.SCRIPTS + registry.AGENT_PLAYERS)


def red_player(key: str, value: Any) -> None:
    """A script for red; an agent player is refused by name (the controller drives blue only)."""
    if value in registry.AGENT_PLAYERS:
        raise UsageError(f"{key}={value!r} plays blue only (the agent's controller drives blue units); "
                         f"{key} is one of {', '.join(registry.SCRIPTS)}")
    one_of(key, value, registry.SCRIPTS)


def scenario_sides(key: str, value: Any) -> tuple[int, int]:
    """(n_blue, n_red) of a scenario name, which must be spelt exactly as sim/settings.py
    ``scenario_name`` writes it (``3v3``, not ``03v3``, ``3V3`` or `` 3v3``; ``3marine_vs_4zergling``):
    the name is part of the run folder's name, so two spellings of one scenario would be two run
    folders."""
    text = str(value)
    try:
        blue, red = parse_armies(text.strip().lower())
    except ScenarioError as e:
        raise UsageError(str(e).replace("scenario", key, 1) if key != "scenario" else str(e)) from None
    name = scenario_name(blue, red)
    if text != name:
        raise UsageError(f"{key}={value!r}: write it {name} (one spelling per scenario)")
    return len(blue), len(red)


def units_of(key: str, value: Any, n_units: int, scenario: str) -> None:
    if not _integer(value) or not 0 <= value < n_units:
        raise UsageError(f"{key}={value!r}: scenario {scenario} has units 0 to {n_units - 1}")


def fits_networks(scenario: str, n_blue: int, n_red: int, max_units: int) -> None:
    if max(n_blue, n_red) > max_units:
        raise UsageError(
            f"scenario '{scenario}' has more units a side than agent.max_units={max_units}; "
            "raise agent.max_units (the networks' input size follows it)"
        )


def at_least(key: str, value: Any, low: float, what: str = "") -> None:
    """A finite number of at least ``low``."""
    if not _number(value) or value < low:
        hint = f" ({what})" if what else ""
        raise UsageError(f"{key}={value!r}: must be a finite number of at least {low:g}{hint}")


def non_empty(key: str, value: Any, what: str) -> None:
    """A path-like value that is given (its file or folder is checked at the entry point)."""
    if value is None or not str(value).strip():
        raise UsageError(f"{key}={value!r}: give {what}")


def output_root(key: str, value: Any, what: str) -> None:
    """A folder that outputs go under: given, and not the file-system root (``runs=`` empty would
    put a run at ``/3v3_sarsa/seed0``). That it is no file is checked at the entry point."""
    non_empty(key, value, what)
    path = os.path.abspath(os.path.expanduser(str(value)))
    if os.path.dirname(path) == path:
        raise UsageError(f"{key}={value!r} is the file-system root: give a folder below it")


# --- the configs ----------------------------------------------------------------------------------
@dataclass
class AgentConfig:
    """What the learning units see and do (Sec. II-B, III-B..D)."""

    max_units: int = 6
    """per-unit input slots a side: fixed by the largest scenario the networks are for (Sec. III-F);
    6 so that 3v3 networks load into 6v6 unchanged"""
    grid_cells: int = 9
    """vision grids are grid_cells x grid_cells (Table I: 9x9)"""
    cell_size: float = 32.0
    """px per grid cell (ours: one Brood War tile; a 9x9 grid then spans 288 px, past weapon reach)"""
    near_distance: float = 224.0
    """px: the networks decide once an enemy centre is this close; farther, the simple hit-point rule
    decides (Sec. II-B3). Ours: the marine's sight range (7 tiles)"""
    action_time_limit: int = 48
    """frames after which an unfinished action is cancelled (Sec. III-B; ours: 2 game seconds)"""
    reach_margin: float = 17.0
    """px added to weapon range for the rotation-invariant reach circles of the dangerousness and
    support grids (ours: range is box to box; 17 px is a marine's width)"""
    surrounded_threshold: float = 0.25
    """an evading unit whose mean escape vector is shorter than this fraction of weapon range is
    surrounded and stays (Sec. III-B; the threshold is ours)"""
    evade_hold_frames: int = 8
    """frames a surrounded unit holds before it decides again (ours)"""
    stmr_decay: float = 0.8
    """kappa of the short-term memory reward, applied per frame (Table I; Sec. III-D)"""
    kill_reward: float = 60.0
    """reward per kill in R_i = dealt - received + 60 kills (eq. 5)"""
    win_reward: float = 60.0
    """added to every unit's last reward of a won game (Sec. III-D2; value ours: one kill)"""
    loss_reward: float = -60.0
    """added on a lost game or a draw by mutual destruction (ours: minus one kill)"""
    timeout_reward: float = -60.0
    """added on a game stopped by the time limit (ours; the paper plays until a team is gone, so it
    has none: the default punishes a stalemate like a loss, as before this setting existed)"""
    reward_scale: float = 0.016666666666666666
    """rewards are multiplied by this before learning (ours: 1/60, a kill is worth 1) to keep the
    targets in the tanh network's comfortable range; the Boltzmann temperature stays in the paper's
    raw reward units (eq. 4 is applied to Q / reward_scale), so exploration is the paper's"""
    temperature_units: str = "raw"
    """what eq. 4's temperature divides (TEMPERATURE_UNITS): ``raw`` Q in the paper's reward units
    (Q / reward_scale) or ``scaled`` Q as the networks hold it (a kill = 1)"""
    dead_reward: str = "mean_living"
    """reward of a unit that dies mid-action (DEAD_REWARDS): ``mean_living`` (the mean reward of its
    living allies' actions under way, Sec. III-D2) or ``own`` (its own STMR)"""

    end_reward: str = "living"
    """who gets win_reward / loss_reward / timeout_reward at the game's end (END_REWARDS), on its last
    decision's reward: ``living`` only the units alive at the end (the paper, Sec. III-D2: a dead unit's
    reward is the living units' mean, "we did not achieve good results by punishing dead units"), or
    ``all`` every unit that decided in the game, dead or alive (the runs published before format 2, and
    algo=ppo's: conf/algo/ppo.yaml says why).
    Training and the environments pay by this one rule (agent/controller.py)"""
    own_type: bool = False
    """the unit's own type and weapon as nine more inputs (agent/layout.py says which): for armies
    whose learning units are of several types (issue 26). Off by default: the paper's inputs, the
    published networks' 747, and a marine-only battle, where every unit reads the same nine numbers,
    gains nothing from them"""

    def check(self, prefix: str = "agent.") -> None:
        count(prefix + "max_units", self.max_units, 1, MAX_SIDE, "input slots a side")
        count(prefix + "grid_cells", self.grid_cells, 1, MAX_GRID_CELLS)
        above(prefix + "cell_size", self.cell_size, 0, "px")
        above(prefix + "near_distance", self.near_distance, 0, "px")
        count(prefix + "action_time_limit", self.action_time_limit, 1, MAX_TIME_LIMIT, "frames")
        at_least(prefix + "reach_margin", self.reach_margin, 0, "px")
        at_least(prefix + "surrounded_threshold", self.surrounded_threshold, 0)
        count(prefix + "evade_hold_frames", self.evade_hold_frames, 0, MAX_TIME_LIMIT, "frames")
        within(prefix + "stmr_decay", self.stmr_decay, 0.0, 1.0)
        for key in ("kill_reward", "win_reward", "loss_reward", "timeout_reward"):
            finite(prefix + key, getattr(self, key))
        above(prefix + "reward_scale", self.reward_scale, 0)
        one_of(prefix + "temperature_units", self.temperature_units, TEMPERATURE_UNITS)
        one_of(prefix + "dead_reward", self.dead_reward, DEAD_REWARDS)
        one_of(prefix + "end_reward", self.end_reward, END_REWARDS)


@dataclass
class LearnerConfig:
    """Online Sarsa (eq. 3) or neural-fitted Sarsa (Algorithm 1); two shared MLPs (Sec. II-B)."""

    name: str = "sarsa"
    """``sarsa`` (online, updates after every game), ``nfs`` (neural-fitted, every nfs_every games) or
    ``ppo`` (parameter-shared PPO from TorchRL, a modern baseline: the ppo_* settings); the names are
    registry.LEARNERS, one conf/algo/<name>.yaml each"""
    hidden: int = 50
    """tanh hidden units, linear output (Table I)"""
    learning_rate: float = 0.001
    """alpha of eq. 3 and the SGD step of NFS fitting (Table I)"""
    discount: float = 0.5
    """gamma (Table I)"""
    temperature_start: float = 0.51
    """Boltzmann temperature at the start (Table I)"""
    temperature_decay: float = 0.995
    """multiplied in every temperature_every games (Table I, Sec. IV-A)"""
    temperature_every: int = 100
    """games between temperature drops (Sec. IV-A)"""
    nfs_every: int = 50
    """NFS: games between fits (Sec. IV-A)"""
    nfs_passes: int = 5
    """NFS: N of Algorithm 1, target rebuilds per fit"""
    nfs_window: int = 50
    """NFS: games whose transitions form D (ours: the last nfs_every games; larger keeps more)"""
    nfs_epochs: int = 1
    """NFS: SGD epochs over D in each pass (ours)"""
    init_scale: float = 1.0
    """hidden weights start uniform in +-init_scale/sqrt(fan_in) (ours: the usual MLP initialisation)"""
    output_init_scale: float = 0.0
    """output weights start uniform in +-output_init_scale/sqrt(hidden); 0 (ours) starts every Q at 0,
    so early games explore all actions evenly rather than the random network's whims"""
    precision: str = "float32"
    """the networks' arithmetic (ours): ``float32`` (weights, activations and updates in single
    precision with fused multiply-adds, each rounded once, so the same numbers on every machine; the
    faster) or ``float64`` (separate multiplies and adds in double precision: the published runs,
    whose experiments/ files pin it until the next republish)"""
    # PPO (algo=ppo, learn/ppo.py, run/ppo.py): hidden, learning_rate and discount above are its own too
    # (conf/algo/ppo.yaml sets them); the temperature and nfs settings play no part in it. Defaults: the
    # MAPPO paper's SMAC settings (Yu et al. 2022, "The Surprising Effectiveness of PPO in Cooperative
    # Multi-Agent Games", Appendix, Tables of common and SMAC hyperparameters) where it has one
    ppo_depth: int = 2
    """PPO: hidden layers of every network, each ``hidden`` wide, tanh (MAPPO: 2 layers of 64)"""
    ppo_lambda: float = 0.95
    """PPO: GAE's lambda (MAPPO: 0.95)"""
    ppo_clip: float = 0.2
    """PPO: the ratio clip epsilon (MAPPO on SMAC: 0.2 on most maps)"""
    ppo_epochs: int = 5
    """PPO: passes over each batch (MAPPO on SMAC: 5 on the hard maps, 15 on the easy ones)"""
    ppo_minibatches: int = 1
    """PPO: minibatches a pass (MAPPO on SMAC: 1)"""
    ppo_entropy: float = 0.01
    """PPO: the entropy bonus' coefficient (MAPPO: 0.01)"""
    ppo_value_coeff: float = 1.0
    """PPO: the critic loss' weight (MAPPO: 1)"""
    ppo_max_grad_norm: float = 10.0
    """PPO: the gradient's norm is clipped to this (MAPPO: 10)"""
    ppo_games_per_batch: int = 32
    """PPO: games played with the same networks before an update (ours: MAPPO collects 3,200 steps a
    batch on SMAC; the first 32 games of a run against builtin hold 1,238 live unit-steps at 3v3 and
    2,280 at 6v6, seed 0)"""
    ppo_decision_interval: int = 8
    """PPO: frames between the units' decisions (SMAC's step_mul of 8, as MAPPO's runs); 0 is the
    paper's decision points instead (Sec. III-C: when a unit's action completes), at which the units
    that are still busy have steps without a decision (envs/parallel.py)"""
    ppo_critic: str = "local"
    """PPO: ``local`` (IPPO: each unit's value from its own inputs, one network for all) or ``central``
    (MAPPO: each unit's value from every unit's inputs, TorchRL's centralised MultiAgentMLP with a head
    a unit, as the rewards are a unit's; its size then depends on the scenario, so its networks do not
    carry to another scenario)"""

    def check(self, prefix: str = "algo.") -> None:
        one_of(prefix + "name", self.name, registry.LEARNERS)
        count(prefix + "hidden", self.hidden, 1, MAX_HIDDEN, "hidden units")
        above(prefix + "learning_rate", self.learning_rate, 0)
        within(prefix + "discount", self.discount, 0.0, 1.0)
        above(prefix + "temperature_start", self.temperature_start, 0)
        above(prefix + "temperature_decay", self.temperature_decay, 0)
        within(prefix + "temperature_decay", self.temperature_decay, 0.0, 1.0)
        count(prefix + "temperature_every", self.temperature_every, 1, MAX_TRAIN_GAMES, "games")
        count(prefix + "nfs_every", self.nfs_every, 1, MAX_TRAIN_GAMES, "games")
        count(prefix + "nfs_passes", self.nfs_passes, 1, MAX_PASSES)
        count(prefix + "nfs_window", self.nfs_window, 1, MAX_TRAIN_GAMES, "games")
        count(prefix + "nfs_epochs", self.nfs_epochs, 1, MAX_PASSES)
        above(prefix + "init_scale", self.init_scale, 0)
        at_least(prefix + "output_init_scale", self.output_init_scale, 0)
        one_of(prefix + "precision", self.precision, PRECISIONS)
        count(prefix + "ppo_depth", self.ppo_depth, 1, 16, "hidden layers")
        within(prefix + "ppo_lambda", self.ppo_lambda, 0.0, 1.0)
        above(prefix + "ppo_clip", self.ppo_clip, 0, "the ratio is clipped to [1 - clip, 1 + clip]")
        within(prefix + "ppo_clip", self.ppo_clip, 0.0, 0.999, "below 1: 1 - clip must stay positive")
        count(prefix + "ppo_epochs", self.ppo_epochs, 1, MAX_PASSES)
        count(prefix + "ppo_minibatches", self.ppo_minibatches, 1, MAX_PASSES)
        at_least(prefix + "ppo_entropy", self.ppo_entropy, 0)
        above(prefix + "ppo_value_coeff", self.ppo_value_coeff, 0, "the critic must learn: GAE needs its values")
        above(prefix + "ppo_max_grad_norm", self.ppo_max_grad_norm, 0)
        count(prefix + "ppo_games_per_batch", self.ppo_games_per_batch, 1, MAX_TRAIN_GAMES, "games")
        count(prefix + "ppo_decision_interval", self.ppo_decision_interval, 0, MAX_TIME_LIMIT,
              "frames, or 0 for the paper's decision points")
        one_of(prefix + "ppo_critic", self.ppo_critic, PPO_CRITICS)
        if self.name == "ppo" and self.precision != "float32":
            raise UsageError(f"{prefix}precision={self.precision!r}: algo=ppo computes in float32 (torch) only")


# A game's settings (sim/settings.py: each default and where it comes from). Every command that plays
# games has the same two keys, checked by one function; ``game_settings()`` builds the bundle the loops read.


def game_limits(time_limit: Any, latency: Any, timing: Any = TIMING, formation: Any = FORMATION,
                scenario: Any = None) -> None:
    """The time limit, the command latency, the timing and the start formation of a game, and (with
    ``scenario``, already checked) that its armies play under them (sim/settings.py check_rules)."""
    count("time_limit", time_limit, 1, MAX_TIME_LIMIT, "frames")
    count("latency", latency, 0, MAX_LATENCY, "frames")
    one_of("timing", timing, TIMINGS)
    one_of("formation", formation, FORMATIONS)
    if scenario is not None:
        try:
            check_rules(str(scenario), timing, formation)
        except ScenarioError as e:
            raise UsageError(str(e)) from None


TIMING_DOC = """how orders act (sim/rules.py): ``engine`` (the default), the engine's order timer, committed
shots and chases to a remembered point; ``frame``, the rules of run formats 1 and 2"""
FORMATION_DOC = """how each side starts (sim/scenarios.py): ``placed`` (the default), around its start point as
the engine places units a map creates; ``line``, the start of run formats 1 and 2; ``columns``,
columns of 2"""


def recording_fits(settings: GameSettings) -> None:
    """A replay keeps every frame in memory: refuse one that would not fit MAX_RECORDING_BYTES."""
    n = settings.n_units
    size = (settings.time_limit + 1) * n * RECORDED_NUMBERS * 8
    if size > MAX_RECORDING_BYTES:
        raise UsageError(
            f"time_limit={settings.time_limit}: a recording of {n} units that long needs "
            f"{size / 2**30:.1f} GiB; at most {MAX_RECORDING_BYTES / 2**30:.0f} GiB, so lower time_limit"
        )


@dataclass
class TrainConfig:
    """``scrl train``: one training run into its run folder (run/folder.py says what it holds)."""

    scenario: str = "3v3"
    algo: LearnerConfig = field(default_factory=LearnerConfig)
    agent: AgentConfig = field(default_factory=AgentConfig)
    seed: int = 0
    games: int = 50000
    """games per run (Sec. IV-A: 50,000 to 60,000); raising it on a finished run extends the run"""
    opponent: str = "focus_fire"
    init: Optional[str] = None
    """a run folder whose final networks start this run (incremental learning, Sec. III-F)"""
    init_output: str = "keep"
    """with ``init``, what of the carried networks' output layer starts this run (INIT_OUTPUTS):
    ``keep`` (Sec. III-F's "reuse the trained neural networks": every weight carried) or ``zero``
    (the output layer zeroed at load, as a fresh run's: the hidden features carried, the first
    actions uniform; for the ablations)"""
    init_exploration: str = "restart"
    """with ``init``, where this run's temperature schedule starts (INIT_EXPLORATIONS): ``restart``
    (game 0's temperature, as a fresh run's: our reading of Sec. III-F, run/train.py) or ``continue``
    (where the init run's schedule ended: the temperature of its games count, as if one run went on
    at the larger scenario; for the ablations)"""
    time_limit: int = TIME_LIMIT
    """frames before a game is stopped, a draw (sim/settings.py TIME_LIMIT); a stopped game is not a win"""
    latency: int = LATENCY
    """frames before a commanded order takes effect, for the agent and every script alike (not the
    engine's own ``builtin``): BWAPI's single-player latency (sim/settings.py LATENCY); 0: none"""
    timing: str = TIMING
    """``engine`` (the default) or ``frame`` (TIMING_DOC)"""
    formation: str = FORMATION
    """``placed`` (the default), ``line`` or ``columns`` (FORMATION_DOC)"""
    checkpoint_every: int = 1000
    """games between checkpoints (a resumed run restarts from the last one)"""
    progress: bool = True
    runs: str = "runs"
    """the runs root: the run goes to <runs>/<experiment>/seed<seed> (starcraft_rl/run/layout.py), and an
    experiment's init names another run under it"""

    def check(self) -> None:
        n_blue, n_red = scenario_sides("scenario", self.scenario)
        self.algo.check()
        self.agent.check()
        fits_networks(self.scenario, n_blue, n_red, self.agent.max_units)
        seed("seed", self.seed)
        count("games", self.games, 1, MAX_TRAIN_GAMES, "a count of games")
        script("opponent", self.opponent)
        if self.init is not None:
            # that it is a run folder with networks is checked by train() (run/train.py check_paths)
            non_empty("init", self.init, "a run folder whose networks start this run")
        one_of("init_output", self.init_output, INIT_OUTPUTS)
        one_of("init_exploration", self.init_exploration, INIT_EXPLORATIONS)
        if self.init is None:
            for key, value, default in (("init_output", self.init_output, "keep"),
                                        ("init_exploration", self.init_exploration, "restart")):
                if value != default:
                    raise UsageError(f"{key}={value!r} needs init=<a finished run folder>: it says how a run "
                                     "that starts from another's networks begins")
        game_limits(self.time_limit, self.latency, self.timing, self.formation, self.scenario)
        count("checkpoint_every", self.checkpoint_every, 1, MAX_TRAIN_GAMES, "games")
        output_root("runs", self.runs, "a folder for the runs (runs/ by default)")

    def game_settings(self) -> GameSettings:
        return GameSettings(self.scenario, False, self.time_limit, self.latency, self.timing, self.formation)


@dataclass
class DuelConfig:
    """``scrl duel``: scripted players against each other."""

    scenario: str = "3v3"
    blue: str = "attack_closest"
    red: str = "focus_fire"
    games: int = 10000
    seed: int = 0
    workers: int = 1
    time_limit: int = TIME_LIMIT
    """frames before a game is stopped, a draw (sim/settings.py TIME_LIMIT)"""
    latency: int = LATENCY
    """frames before a commanded order takes effect, for the agent and every script alike (not the
    engine's own ``builtin``): BWAPI's single-player latency (sim/settings.py LATENCY); 0: none"""
    mirror: bool = False
    """red starts as blue's mirror image (same jitter), for unbiased mirror matches"""
    timing: str = TIMING
    """``engine`` (the default) or ``frame`` (TIMING_DOC)"""
    formation: str = FORMATION
    """``placed`` (the default), ``line`` or ``columns`` (FORMATION_DOC)"""
    format: str = "text"
    progress: bool = True

    def check(self) -> None:
        scenario_sides("scenario", self.scenario)
        blue_player("blue", self.blue)
        red_player("red", self.red)
        count("games", self.games, 1, MAX_GAMES, "a count of games")
        seed("seed", self.seed)
        count("workers", self.workers, 1, MAX_WORKERS)
        game_limits(self.time_limit, self.latency, self.timing, self.formation, self.scenario)
        one_of("format", self.format, FORMATS)

    def game_settings(self) -> GameSettings:
        return GameSettings(self.scenario, bool(self.mirror), self.time_limit, self.latency, self.timing,
                            self.formation)


@dataclass
class EvaluateConfig:
    """``scrl evaluate``: a run's greedy agent against a scripted player, in the run's own games
    (scenario, time limit, latency) unless a key here changes them."""

    run: str = "???"
    """a run folder: its final networks (weights.npz, else its last checkpoint)"""
    games: int = 1000
    opponent: str = "builtin"
    scenario: Optional[str] = None
    """default (null): the run's own scenario"""
    seed: int = 1_000_003
    """evaluation games use their own seed so they never repeat training games"""
    workers: int = 1
    time_limit: Optional[int] = None
    """frames before a game is stopped; default (null): the run's own"""
    latency: Optional[int] = None
    """frames before a commanded order takes effect (sim/latency.py); default (null): the run's own"""
    timing: Optional[str] = None
    """default (null): the run's own (TIMING_DOC)"""
    formation: Optional[str] = None
    """default (null): the run's own (FORMATION_DOC)"""
    format: str = "text"
    progress: bool = True

    def check(self) -> None:
        non_empty("run", self.run, "the run folder of a `scrl train`")
        count("games", self.games, 1, MAX_GAMES, "a count of games")
        script("opponent", self.opponent)
        if self.scenario is not None:
            scenario_sides("scenario", self.scenario)
        seed("seed", self.seed)
        count("workers", self.workers, 1, MAX_WORKERS)
        own_game_limits(self.time_limit, self.latency, self.timing, self.formation)
        one_of("format", self.format, FORMATS)

    def game_settings(self, own: GameSettings) -> GameSettings:
        """The games to play: the run's own settings ``own``, with what this config changes."""
        return changed_settings(own, self.scenario, self.time_limit, self.latency, self.timing, self.formation)


def own_game_limits(time_limit: Any, latency: Any, timing: Any = None, formation: Any = None) -> None:
    """game_limits for the keys that default (None) to a run's own."""
    game_limits(TIME_LIMIT if time_limit is None else time_limit, LATENCY if latency is None else latency,
                TIMING if timing is None else timing, FORMATION if formation is None else formation)


def changed_settings(own: GameSettings, scenario: Optional[str], time_limit: Optional[int],
                     latency: Optional[int], timing: Optional[str] = None,
                     formation: Optional[str] = None) -> GameSettings:
    """``own`` with each of the given (not None) settings in its place (a UsageError if the armies do not
    play under the timing and formation that gives: sim/settings.py check_rules)."""
    try:
        return GameSettings(own.scenario if scenario is None else scenario, own.mirror,
                            own.time_limit if time_limit is None else time_limit,
                            own.latency if latency is None else latency,
                            own.timing if timing is None else timing,
                            own.formation if formation is None else formation)
    except ScenarioError as e:
        raise UsageError(str(e)) from None


@dataclass
class InspectConfig:
    """``scrl inspect``: one unit's vision grids at one frame of a scripted game."""

    scenario: str = "3v3"
    seed: int = 0
    game: int = 0
    frame: int = 40
    """frames played before the picture; at most the game's length (40: results/grids.png; by
    frame 120 of the default game, unit 0 is dead)"""
    unit: int = 0
    """a unit row (blue first, then red), alive at ``frame``"""
    blue: str = "focus_fire"
    red: str = "focus_fire"
    latency: int = LATENCY
    """frames before a commanded order takes effect, for the agent and every script alike (not the
    engine's own ``builtin``): BWAPI's single-player latency (sim/settings.py LATENCY); 0: none"""
    timing: str = TIMING
    """``engine`` (the default) or ``frame`` (TIMING_DOC)"""
    formation: str = FORMATION
    """``placed`` (the default), ``line`` or ``columns`` (FORMATION_DOC)"""
    out: str = "grids.png"
    """an image file; its suffix picks the format (.png, .pdf, .svg, ...)"""
    agent: AgentConfig = field(default_factory=AgentConfig)

    def check(self) -> None:
        n_blue, n_red = scenario_sides("scenario", self.scenario)
        seed("seed", self.seed)
        count("game", self.game, 0, MAX_GAMES, "a game index")
        count("frame", self.frame, 0, MAX_TIME_LIMIT, "frames played")
        units_of("unit", self.unit, n_blue + n_red, self.scenario)
        script("blue", self.blue)
        script("red", self.red)
        game_limits(TIME_LIMIT, self.latency, self.timing, self.formation, self.scenario)
        self.agent.check()
        non_empty("out", self.out, "an image file name")

    def game_settings(self) -> GameSettings:
        """The game's settings: its time limit is TIME_LIMIT (a frame past the game's end is refused)."""
        return GameSettings(self.scenario, False, TIME_LIMIT, self.latency, self.timing, self.formation)


@dataclass
class ReportConfig:
    """``scrl report``: tables and figures from finished runs."""

    runs: str = "runs"
    """the folder holding `scrl train` run folders"""
    out: str = "results"
    """where the tables and figures go"""
    games: Optional[int] = None
    """compare every finished run over its first ``games`` games (runs with fewer are refused);
    null: each run's own games, refused where an experiment's finished seeds played different numbers"""
    beside: Optional[str] = None
    """another folder of runs, read only: its finished runs of the experiments ``runs`` has none of are
    reported too (the paper's learners' published runs beside the baselines'); null: none"""

    def check(self) -> None:
        non_empty("runs", self.runs, "the folder holding `scrl train` runs")
        if self.beside is not None:
            non_empty("beside", self.beside, "a folder of `scrl train` runs to show beside them")
        output_root("out", self.out, "a folder for the tables and figures")
        if self.games is not None:
            count("games", self.games, 1, MAX_GAMES, "the games of each run to compare over")


REPLAY_SCENARIO = "3v3"
"""``scrl replay``'s scenario without ``run=`` (with it: the run's own)"""
REPLAY_BLUE = "focus_fire"
"""``scrl replay``'s blue script without ``run=`` and ``blue=``"""


@dataclass
class ReplayConfig:
    """``scrl replay``: record one game and render it. With ``run=`` the game is one of the run's
    own (its scenario, time limit and latency) unless a key here changes them."""

    run: Optional[str] = None
    """a run folder whose greedy agent plays blue; null: the ``blue`` script plays"""
    scenario: Optional[str] = None
    """default (null): the run's own scenario with ``run=``, else 3v3 (REPLAY_SCENARIO)"""
    blue: Optional[str] = None
    """the script that plays blue without ``run=`` (default: REPLAY_BLUE, focus_fire); refused with
    ``run=``, whose agent plays blue"""
    red: str = "focus_fire"
    seed: int = 0
    game: int = 0
    """game index: with the seed, fixes the game's random streams"""
    time_limit: Optional[int] = None
    """frames before a game is stopped; default (null): the run's own with ``run=``, else
    sim/settings.py TIME_LIMIT"""
    latency: Optional[int] = None
    """frames before a commanded order takes effect (sim/latency.py); default (null): the run's own
    with ``run=``, else sim/settings.py LATENCY"""
    timing: Optional[str] = None
    """default (null): the run's own with ``run=``, else sim/settings.py TIMING (TIMING_DOC)"""
    formation: Optional[str] = None
    """default (null): the run's own with ``run=``, else sim/settings.py FORMATION (FORMATION_DOC)"""
    out: str = "replay.gif"
    """.gif, .mp4 (needs ffmpeg on PATH) or .html (a self-contained player); the recording goes beside
    it as .npz (out=*.npz writes the recording only)"""
    opponent: Optional[str] = None
    """the red script under the name `scrl evaluate` uses; when given it replaces ``red``"""
    file: Optional[str] = None
    """a recording (.npz) to render again; no game is played"""
    fps: float = 12.0
    """drawn frames a second of playback; 12 with skip=2 is real time at Fastest (23.81 frames/s)"""
    skip: int = 2
    """draw every skip-th frame (shots and hits in between are still shown)"""
    grids_of: Optional[int] = None
    """a unit row whose nine vision grids are drawn beside the arena"""

    def check(self) -> None:
        if self.file is not None:
            non_empty("file", self.file, "a recording (.npz) to render")
            # a recording is rendered as it was played: a setting of the game would be ignored
            for key in ("run", "scenario", "blue", "opponent", "time_limit", "latency", "timing", "formation"):
                if getattr(self, key) is not None:
                    raise UsageError(f"{key}= plays a new game; file= renders a recording as it was played: "
                                     f"give one of the two")
        if self.run is not None:
            non_empty("run", self.run, "the run folder of a `scrl train`")
            if self.blue is not None:
                raise UsageError(f"blue={self.blue!r}: with run= the run's agent plays blue; leave blue out")
        if self.scenario is not None:
            scenario_sides("scenario", self.scenario)
        if self.blue is not None:
            script("blue", self.blue)
        script("red", self.red)
        if self.opponent is not None:
            script("opponent", self.opponent)
        seed("seed", self.seed)
        count("game", self.game, 0, MAX_GAMES, "a game index")
        own_game_limits(self.time_limit, self.latency, self.timing, self.formation)
        above("fps", self.fps, 0, "drawn frames a second")
        within("fps", self.fps, 0, MAX_FPS, "drawn frames a second")
        count("skip", self.skip, 1, MAX_TIME_LIMIT, "draw every skip-th frame")
        non_empty("out", self.out, "a .gif, .mp4 or .html file (or .npz for the recording only)")
        if self.file is None and self.run is None:
            self.check_game(self.game_settings(None))

    def game_settings(self, own: Optional[GameSettings]) -> GameSettings:
        """The game to play: ``own`` (a run's) or the defaults, with what this config changes."""
        return changed_settings(own or GameSettings(REPLAY_SCENARIO), self.scenario, self.time_limit, self.latency,
                                self.timing, self.formation)

    def blue_script(self) -> str:
        return REPLAY_BLUE if self.blue is None else self.blue

    def check_game(self, settings: GameSettings) -> None:
        """What can be checked once the game's settings are known (a run's, for ``run=``)."""
        recording_fits(settings)
        if self.grids_of is not None:
            units_of("grids_of", self.grids_of, settings.n_units, settings.scenario)


# =================================================================================================
# --- studies: scrl sweep, scrl ablations, scrl calibration, scrl publish ---------------------------
# The commands that run many games or runs at once. Each is a Hydra app like the others
# (conf/<command>.yaml over the dataclass below); checks that need the experiment files, the ablation
# files or the run folders happen where those are read (sweep/, run/publish.py), still before any work.
# =================================================================================================
PUBLISHED_SWEEP_SEEDS = 5
"""seeds of every experiment (Sec. IV-A) in the published results"""
MAX_SWEEP_SEEDS = 1000
PAPER_EXPERIMENTS = ("3v3_sarsa", "3v3_nfs", "6v6_sarsa", "6v6_nfs", "6v6_incremental_sarsa", "6v6_incremental_nfs")
"""the paper's six experiments (Table II): what ``scrl sweep`` runs unless ``experiments=`` names others"""
BASELINE_EXPERIMENTS = ("3v3_ppo", "6v6_ppo", "6v6_incremental_ppo")
"""the modern baseline's experiments (algo=ppo, issue 27): ``make baselines``"""
ABLATION_EXPERIMENTS = ("3v3_sarsa", "3v3_nfs", "6v6_sarsa", "6v6_nfs")
"""the experiment files (conf/experiment) an ablation variant is run on unless it names others"""
ABLATION_INCREMENTAL = ("6v6_incremental_sarsa", "6v6_incremental_nfs")
"""the incremental experiments, run by the variants that name them (AblationVariant.experiments): the
default and the variants of how the 3v3 networks are carried over. Every one of them starts from the
default's 3v3 run of its learner and seed, so that a variant changes the carrying-over alone (were the
start a run of the variant's own, every variant would change the 3v3 training as well)."""
ABLATION_ALL = ABLATION_EXPERIMENTS + ABLATION_INCREMENTAL
PUBLISHED_ABLATION_GAMES = 20_000
PUBLISHED_ABLATION_SEEDS = 3
CALIBRATION_OUT = "results/calibration.md"
UNIT_TYPE_ENEMIES = tuple(t for t in PLAYABLE if t != "marine")
"""the armies ``scrl unit-types`` sets the marines against, beside marines themselves (issue 26)"""
PUBLISHED_UNIT_TYPES = {"games": 20_000, "seeds": 3, "duel_games": 2000, "eval_games": 2000}
"""``scrl unit-types``' published settings (results/unit-types), with every enemy and the default start"""


def file_names(key: str, value: Any, what: str) -> None:
    """A list of names, each of lower-case letters, digits and ``_`` (file stems under conf/), none twice."""
    if value is None:
        return
    for name in value:
        if not isinstance(name, str) or not re.fullmatch(r"[a-z0-9_]+", name):
            raise UsageError(f"{key}: {name!r} is not {what} (lower-case letters, digits and _)")
    if len(set(value)) != len(value):
        raise UsageError(f"{key}={list(value)}: a name is given twice")


def workers_or_all(key: str, value: Any) -> None:
    if value is not None:
        count(key, value, 1, MAX_WORKERS, "runs or processes at once; null: every core")


@dataclass
class SweepConfig:
    """``scrl sweep``: the paper's experiments x seeds as ``scrl train`` runs, then the report
    (sweep/cli.py). Without ``out``, the published settings go to the published folders and any
    others to a folder of their own under outputs/."""

    games: Optional[int] = None
    """games a run; null: the experiment files' (50,000)"""
    seeds: int = PUBLISHED_SWEEP_SEEDS
    """seeds 0..seeds-1 of every experiment"""
    workers: Optional[int] = None
    """runs at once here; null: every core"""
    out: Optional[str] = None
    """runs go to OUT/runs, the report and sweep.json to OUT; null: results (results/builtin against
    builtin) for the published settings, else outputs/sweep_<games>games_<seeds>seeds[_<opponent>]"""
    opponent: Optional[str] = None
    """scripted opponent of every run; null: the experiment files' (focus_fire)"""
    experiments: Optional[list[str]] = None
    """only these experiment files (and the runs they start from); null: the paper's six
    (PAPER_EXPERIMENTS; the baselines, BASELINE_EXPERIMENTS, are ``make baselines``)"""
    beside: Optional[str] = None
    """another runs folder whose finished runs the report shows too, for the experiments this sweep
    has none of (read only; ReportConfig.beside): ``make baselines`` puts the published runs of the
    paper's learners beside PPO's"""
    replace: bool = False
    """delete run folders under OUT that hold a run of another games count, opponent or learner, and
    train them again (without it the sweep refuses to start)"""
    dry_run: bool = False
    """print the plan and stop"""
    report: bool = True
    """write the report (scrl report) at the end"""
    launcher: str = "local"
    """'local' (child processes here) or a Hydra launcher: submitit_slurm, submitit_local, ..."""
    launcher_overrides: list[str] = field(default_factory=list)
    """extra Hydra overrides for the launcher, e.g. ['hydra.launcher.partition=cpu']"""

    def check(self) -> None:
        if self.games is not None:
            count("games", self.games, 1, MAX_TRAIN_GAMES, "games a run")
        count("seeds", self.seeds, 1, MAX_SWEEP_SEEDS, "seeds 0..seeds-1")
        workers_or_all("workers", self.workers)
        if self.out is not None:
            output_root("out", self.out, "a folder (or leave it out)")
        if self.opponent is not None:
            script("opponent", self.opponent)
        file_names("experiments", self.experiments, "an experiment file's name")
        if self.beside is not None:
            non_empty("beside", self.beside, "a runs folder to show beside this sweep's, or leave it out")
        if not self.launcher or not all(c.isalnum() or c == "_" for c in self.launcher):
            raise UsageError(f"launcher={self.launcher!r}: 'local' or a Hydra launcher's name")
        for o in self.launcher_overrides:
            if "=" not in o:
                raise UsageError(f"launcher_overrides: {o!r} is not a key=value override")


@dataclass
class AblationVariant:
    """One file of conf/ablation/: one of our free choices changed from the default (its name is
    the file's stem: its runs' folder and its row in the table)."""

    changes: str = "???"
    """what it changes, for the table"""
    overrides: list[str] = field(default_factory=list)
    """``key=value`` overrides of ``scrl train``; ``{games}`` is replaced by the runs' games"""
    learners: list[str] = field(default_factory=lambda: ["sarsa", "nfs"])
    """the learners it applies to (``algo.nfs_*`` means nothing to online Sarsa)"""
    experiments: list[str] = field(default_factory=lambda: list(ABLATION_EXPERIMENTS))
    """the experiments it applies to (ABLATION_ALL), with the learners above: the four base ones, or
    the incremental ones (ABLATION_INCREMENTAL) for a variant of the carrying-over"""

    def check(self, key: str = "learners") -> None:
        if not self.learners:
            raise UsageError(f"{key}: name at least one learner ({', '.join(registry.LEARNERS)})")
        for learner in self.learners:
            one_of(key, learner, registry.LEARNERS)
        if not self.experiments:
            raise UsageError(f"experiments: name at least one experiment ({', '.join(ABLATION_ALL)})")
        for name in self.experiments:
            one_of("experiments", name, ABLATION_ALL)
        for o in self.overrides:
            if "=" not in o:
                raise UsageError(f"overrides: {o!r} is not a key=value override of scrl train")


@dataclass
class AblationsConfig:
    """``scrl ablations``: the base experiments against builtin with the default and with one choice
    changed at a time (conf/ablation/<variant>.yaml), then the table (sweep/ablations.py)."""

    games: int = PUBLISHED_ABLATION_GAMES
    """games a run"""
    seeds: int = PUBLISHED_ABLATION_SEEDS
    """seeds 0..seeds-1 of every variant and experiment"""
    workers: Optional[int] = None
    """runs at once; null: every core"""
    out: Optional[str] = None
    """table.md, table.csv, runs.csv and the figure; null: results/ablations for the published settings,
    else outputs/ablations_<games>games_<seeds>seeds"""
    runs: Optional[str] = None
    """the runs root; null: outputs/ablations/runs for the published games, else OUT/runs; never inside
    results/"""
    variants: Optional[list[str]] = None
    """the variants (files of conf/ablation/), in the table's order; ``default``, the baseline, is always
    run, first; conf/ablations.yaml lists every file (the published table's order); null: every file, by
    name"""
    experiments: Optional[list[str]] = None
    """only these of ABLATION_ALL (an incremental one brings the default's 3v3 runs it starts from);
    null: all six"""
    replace: bool = False
    """delete run folders that hold a run of another games count, opponent or learner and train them
    again (without it: refused)"""
    dry_run: bool = False
    """print the plan and stop"""

    def check(self) -> None:
        count("games", self.games, 1, MAX_TRAIN_GAMES, "games a run")
        count("seeds", self.seeds, 1, MAX_SWEEP_SEEDS, "seeds 0..seeds-1")
        workers_or_all("workers", self.workers)
        for key in ("out", "runs"):
            value = getattr(self, key)
            if value is not None:
                output_root(key, value, "a folder (or leave it out)")
        file_names("variants", self.variants, "a variant's name")
        if self.experiments is not None:
            for name in self.experiments:
                one_of("experiments", name, ABLATION_ALL)
            file_names("experiments", self.experiments, "an experiment file's name")


@dataclass
class UnitTypesConfig:
    """``scrl unit-types``: marines learning against ``builtin`` armies of each other unit type, each army
    sized by a calibration duel so that ``builtin`` against ``builtin`` is near even; beside them the
    scripts, and the marine-against-marine networks played greedily and trained on (sweep/unit_types.py)."""

    games: int = PUBLISHED_UNIT_TYPES["games"]
    """games a training run"""
    seeds: int = PUBLISHED_UNIT_TYPES["seeds"]
    """seeds 0..seeds-1 of every (army, learner, start)"""
    duel_games: int = PUBLISHED_UNIT_TYPES["duel_games"]
    """games of each calibration cell and of each script's row (seed 0)"""
    eval_games: int = PUBLISHED_UNIT_TYPES["eval_games"]
    """games of each greedy play of the carried networks (scrl evaluate's seed)"""
    enemies: Optional[list[str]] = None
    """the armies' unit types (of UNIT_TYPE_ENEMIES); null: every one. The marines' own army (6v6) is
    always played: it is what the others are compared with"""
    start: str = "results/builtin/runs"
    """the runs root whose ``6v6_sarsa/seed0`` and ``6v6_nfs/seed0`` networks (the published runs against
    builtin) are carried into every army"""
    workers: Optional[int] = None
    """runs (and duel processes) at once; null: every core"""
    out: Optional[str] = None
    """the tables and the figure; null: results/unit-types for the published settings, else
    outputs/unit-types_<games>games_<seeds>seeds"""
    runs: Optional[str] = None
    """the runs root; null: outputs/unit-types/runs for the published games, else OUT/runs; never inside
    results/"""
    replace: bool = False
    """delete run folders that hold a run of another games count, opponent or learner and train them
    again (without it: refused)"""
    dry_run: bool = False
    """play the calibration, print the plan and stop"""

    def check(self) -> None:
        count("games", self.games, 1, MAX_TRAIN_GAMES, "games a run")
        count("seeds", self.seeds, 1, MAX_SWEEP_SEEDS, "seeds 0..seeds-1")
        count("duel_games", self.duel_games, 1, MAX_GAMES, "games a calibration cell or script")
        count("eval_games", self.eval_games, 1, MAX_GAMES, "games a greedy play")
        if self.enemies is not None:
            if not list(self.enemies):
                raise UsageError(f"enemies=[]: name at least one of {', '.join(UNIT_TYPE_ENEMIES)} (or leave it out)")
            for name in self.enemies:
                one_of("enemies", name, UNIT_TYPE_ENEMIES)
            file_names("enemies", self.enemies, "a unit type's name")
        non_empty("start", self.start, "a runs root holding 6v6_sarsa/seed0 and 6v6_nfs/seed0")
        workers_or_all("workers", self.workers)
        for key in ("out", "runs"):
            value = getattr(self, key)
            if value is not None:
                output_root(key, value, "a folder (or leave it out)")

    @property
    def published(self) -> bool:
        """The published settings: every enemy, the default start, PUBLISHED_UNIT_TYPES."""
        return (all(getattr(self, k) == v for k, v in PUBLISHED_UNIT_TYPES.items())
                and (self.enemies is None or set(self.enemies) == set(UNIT_TYPE_ENEMIES))
                and self.start == UnitTypesConfig.start)


@dataclass
class CalibrationConfig:
    """``scrl calibration``: every scripted player, and the evader, as blue against builtin at 3v3, 6v6
    and 15v16, as one markdown table (run/calibration.py)."""

    games: int = 2000
    """games a row"""
    seed: int = 0
    """run seed of every duel"""
    workers: Optional[int] = None
    """processes; null: every core (the table does not depend on it)"""
    out: str = CALIBRATION_OUT
    """the markdown file to write"""

    def check(self) -> None:
        # the duel's own bounds (DuelConfig.check)
        count("games", self.games, 1, MAX_GAMES, "a count of games")
        seed("seed", self.seed)
        workers_or_all("workers", self.workers)
        if not str(self.out).strip() or not str(self.out).lower().endswith(".md"):
            raise UsageError(f"out={self.out!r}: give a file name ending in .md")


@dataclass
class PublishConfig:
    """``scrl publish``: store a sweep's finished runs as published (run/publish.py): games.csv.gz,
    and weights.npz only for the seeds asked."""

    runs: str = "???"
    """a folder of run folders, e.g. results/runs"""
    weights_seeds: Optional[list[int]] = None
    """keep weights.npz only in the runs of these seeds (e.g. [0]); null: keep all"""

    def check(self) -> None:
        non_empty("runs", self.runs, "the folder holding run folders")
        if self.weights_seeds is not None:
            for k in self.weights_seeds:
                seed("weights_seeds", k)
