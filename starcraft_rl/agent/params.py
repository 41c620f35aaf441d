"""The agent's settings as a float array for the compiled loop (indices named here, values from
``config.AgentConfig``)."""

from __future__ import annotations

import numpy as np

from starcraft_rl.agent.layout import input_size
from starcraft_rl.config import AgentConfig

AP_MAX_UNITS = 0
AP_GRID = 1
AP_CELL = 2
AP_NEAR = 3
AP_TIME_LIMIT = 4
AP_REACH_MARGIN = 5
AP_SURROUNDED = 6
AP_HOLD = 7
AP_KAPPA = 8
AP_KILL = 9
AP_WIN = 10
AP_LOSS = 11
AP_SCALE = 12
AP_DEAD_MEAN = 13
AP_INPUT_SIZE = 14
N_AP = 15



def agent_params(cfg: AgentConfig) -> np.ndarray:
    """The array; UsageError (config.py) if a setting is out of bounds."""
    cfg.check()
    p = np.zeros(N_AP)
    p[AP_MAX_UNITS] = cfg.max_units
    p[AP_GRID] = cfg.grid_cells
    p[AP_CELL] = cfg.cell_size
    p[AP_NEAR] = cfg.near_distance
    p[AP_TIME_LIMIT] = cfg.action_time_limit
    p[AP_REACH_MARGIN] = cfg.reach_margin
    p[AP_SURROUNDED] = cfg.surrounded_threshold
    p[AP_HOLD] = cfg.evade_hold_frames
    p[AP_KAPPA] = cfg.stmr_decay
    p[AP_KILL] = cfg.kill_reward
    p[AP_WIN] = cfg.win_reward
    p[AP_LOSS] = cfg.loss_reward
    p[AP_SCALE] = cfg.reward_scale
    p[AP_DEAD_MEAN] = 1.0 if cfg.dead_reward == "mean_living" else 0.0
    p[AP_INPUT_SIZE] = input_size(cfg.grid_cells, cfg.max_units)
    return p
