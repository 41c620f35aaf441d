"""The names a command line may choose, in one place at the bottom of the package.

Every allowed choice a config checks (config.py) comes from here, and the code that implements
each name takes its list from here too (sim/scripts.py dispatches on ``SCRIPTS``' order,
learn/__init__.py names ``LEARNERS``, agent/evader.py ``AGENT_PLAYERS``, viz/replay/render.py
``RENDER_FORMATS``), so a name can be checked without importing numba, torch or matplotlib, and no
config reaches up into the code that uses it. This module imports nothing of the package.
"""

from __future__ import annotations

SCRIPTS = ("focus_fire", "builtin", "attack_closest", "attack_weakest", "kiter", "random", "legacy_builtin",
           "builtin_nochase", "no_overkill", "weakest_closest", "builtin_guard")
"""the scripted players (sim/scripts.py, one compiled function each, dispatched by position here);
any of them plays either side"""
ENGINE_SCRIPTS = ("builtin", "legacy_builtin", "builtin_nochase", "builtin_guard")
"""the scripts that model the engine's own unit AI: they give no commands, so no command latency
applies to them (sim/latency.py)"""
AGENT_PLAYERS = ("evader",)
"""players that drive blue through the agent's controller, not scripts (agent/evader.py): blue only"""
LEARNERS = ("sarsa", "nfs", "ppo")
"""the learners by name: ``sarsa`` (learn/sarsa.py, eq. 3), ``nfs`` (learn/nfs.py, Algorithm 1) and
``ppo`` (learn/ppo.py, parameter-shared PPO from TorchRL: a modern baseline beside the paper's);
each has its conf/algo/<name>.yaml, and run/train.py applies the one a run names"""
RENDER_FORMATS = (".gif", ".mp4", ".html")
"""what viz/replay/render.py draws a recording as (by the suffix of ``out=``)"""
RECORDING_SUFFIX = ".npz"
"""a replay recording (viz/replay/record.py)"""

assert set(ENGINE_SCRIPTS) <= set(SCRIPTS)
