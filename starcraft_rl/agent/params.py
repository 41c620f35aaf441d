"""The agent's settings as the compiled code takes them: ``AgentParams``, a typed bundle built once
from ``config.AgentConfig`` (read by name, ``ap.near_distance``).

The sensing kernels index it by position with the ``AP_*`` constants (``ap[AP_GRID]``), which are
the fields' positions: numba reads a constant index into a named tuple at compile time.
"""

from __future__ import annotations

from typing import NamedTuple, get_type_hints

from starcraft_rl.agent.layout import input_size
from starcraft_rl.config import AgentConfig


class AgentParams(NamedTuple):
    """The AgentConfig fields of the same names (config.py documents them), and three derived."""

    max_units: int
    grid_cells: int
    cell_size: float
    near_distance: float
    action_time_limit: int
    reach_margin: float
    surrounded_threshold: float
    evade_hold_frames: int
    stmr_decay: float
    kill_reward: float
    win_reward: float
    loss_reward: float
    reward_scale: float
    dead_reward_mean: bool
    """agent.dead_reward == mean_living"""
    input_size: int
    """layout.input_size(grid_cells, max_units)"""
    end_reward_all: bool
    """agent.end_reward == all"""
    timeout_reward: float
    own_type: bool
    """agent.own_type: the unit's own type and weapon are inputs (layout.py)"""


(AP_MAX_UNITS, AP_GRID, AP_CELL, AP_NEAR, AP_TIME_LIMIT, AP_REACH_MARGIN, AP_SURROUNDED, AP_HOLD, AP_KAPPA,
 AP_KILL, AP_WIN, AP_LOSS, AP_SCALE, AP_DEAD_MEAN, AP_INPUT_SIZE, AP_END_ALL, AP_TIMEOUT, AP_OWN_TYPE) = range(len(AgentParams._fields))
N_AP = len(AgentParams._fields)


def agent_params(cfg: AgentConfig) -> AgentParams:
    """The bundle; UsageError (config.py) if a setting is out of bounds."""
    cfg.check()
    hints = get_type_hints(AgentParams)
    same = {name: hints[name](getattr(cfg, name)) for name in AgentParams._fields if hasattr(cfg, name)}
    return AgentParams(**same, dead_reward_mean=cfg.dead_reward == "mean_living",
                       input_size=input_size(cfg.grid_cells, cfg.max_units, cfg.own_type), end_reward_all=cfg.end_reward == "all")
