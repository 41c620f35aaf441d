"""The simulator as standard environments: PettingZoo ``parallel_env`` (one agent per blue marine)
and Gymnasium ``gym_env`` (the blue side as one agent). Needs the ``pettingzoo`` extra:
``pip install 'starcraft_rl[pettingzoo]'``. The contract (observation layout, decision timing,
rewards, seeding) is in ``starcraft_rl/envs/parallel.py``."""

from __future__ import annotations

try:
    from starcraft_rl.envs.central import MarineCentralEnv, gym_env
    from starcraft_rl.envs.parallel import MarineParallelEnv, parallel_env
except ImportError as e:  # pragma: no cover - only without the extra
    if e.name not in ("pettingzoo", "gymnasium"):
        raise
    raise ImportError("starcraft_rl.envs needs pettingzoo and gymnasium: pip install 'starcraft_rl[pettingzoo]'") from e

__all__ = ["MarineCentralEnv", "MarineParallelEnv", "gym_env", "parallel_env"]
