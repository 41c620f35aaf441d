"""Typed configuration of every ``scrl`` command: the contract between Hydra and the code.

Hydra composes YAML from ``conf/`` over these structured configs (so it validates every key and
type); each command converts its config to these objects once, at the entry point. Defaults are
the paper's (Table I, Sec. III/IV: ../shared/paper, ../shared/reference/paper-table1.csv) unless
marked (ours), in which case the docstring says why.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

OPPONENTS = ("focus_fire", "builtin", "attack_closest", "attack_weakest", "kiter", "random")
PRECISIONS = ("float64", "float32")
ALGOS = ("sarsa", "nfs")
FORMATS = ("text", "json")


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
    """added on a lost game, a draw or a timeout (ours)"""
    reward_scale: float = 0.016666666666666666
    """rewards are multiplied by this before learning (ours: 1/60, a kill is worth 1) to keep the
    targets in the tanh network's comfortable range; the Boltzmann temperature stays in the paper's
    raw reward units (eq. 4 is applied to Q / reward_scale), so exploration is the paper's"""
    temperature_units: str = "raw"
    """what eq. 4's temperature divides: ``raw`` Q in the paper's reward units (Q / reward_scale) or
    ``scaled`` Q as the networks hold it (a kill = 1)"""
    dead_reward: str = "mean_living"
    """reward of a unit that dies mid-action: ``mean_living`` (the mean reward of its living allies'
    actions under way, Sec. III-D2) or ``own`` (its own STMR)"""


@dataclass
class LearnerConfig:
    """Online Sarsa (eq. 3) or neural-fitted Sarsa (Algorithm 1); two shared MLPs (Sec. II-B)."""

    name: str = "sarsa"
    """``sarsa`` (online, updates after every game) or ``nfs`` (neural-fitted, every nfs_every games)"""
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
    precision: str = "float64"
    """the networks' arithmetic (ours): ``float64`` (exact: the published runs) or ``float32`` (weights,
    activations and updates in single precision with fused multiply-adds: faster, other numbers)"""


@dataclass
class TrainConfig:
    scenario: str = "3v3"
    algo: LearnerConfig = field(default_factory=LearnerConfig)
    agent: AgentConfig = field(default_factory=AgentConfig)
    seed: int = 0
    games: int = 50000
    """games per run (Sec. IV-A: 50,000 to 60,000)"""
    opponent: str = "focus_fire"
    init: Optional[str] = None
    """a run folder whose final networks start this run (incremental learning, Sec. III-F)"""
    time_limit: int = 2400
    """frames before a game is stopped (100 game seconds); a stopped game is not a win"""
    checkpoint_every: int = 1000
    """games between checkpoints (a resumed run restarts from the last one)"""
    progress: bool = True


@dataclass
class DuelConfig:
    scenario: str = "3v3"
    blue: str = "attack_closest"
    red: str = "focus_fire"
    games: int = 10000
    seed: int = 0
    workers: int = 1
    time_limit: int = 2400
    mirror: bool = False
    """red starts as blue's mirror image (same jitter), for unbiased mirror matches"""
    format: str = "text"
    progress: bool = True


@dataclass
class EvaluateConfig:
    run: str = "???"
    games: int = 1000
    opponent: str = "builtin"
    scenario: Optional[str] = None
    """default: the run's own scenario"""
    seed: int = 1_000_003
    """evaluation games use their own seed so they never repeat training games"""
    workers: int = 1
    time_limit: int = 2400
    format: str = "text"


@dataclass
class InspectConfig:
    scenario: str = "3v3"
    seed: int = 0
    game: int = 0
    frame: int = 120
    unit: int = 0
    blue: str = "focus_fire"
    red: str = "focus_fire"
    out: str = "grids.png"
    agent: AgentConfig = field(default_factory=AgentConfig)


@dataclass
class ReportConfig:
    """``scrl report``: tables and figures from finished runs."""

    runs: str = "runs"
    """the folder holding `scrl train` run folders"""
    out: str = "results"
    """where the tables and figures go"""


@dataclass
class ReplayConfig:
    """``scrl replay``: record one game and render it."""

    run: Optional[str] = None
    """a run folder whose greedy agent plays blue; null: the ``blue`` script plays"""
    scenario: str = "3v3"
    blue: str = "focus_fire"
    red: str = "focus_fire"
    seed: int = 0
    game: int = 0
    """game index: with the seed, fixes the game's random streams"""
    time_limit: int = 2400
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
