"""The learners: two shared Q-networks (Sec. II-B), Boltzmann exploration (eq. 4), online Sarsa
(eq. 3) and neural-fitted Sarsa (Algorithm 1); and parameter-shared PPO from TorchRL (ppo.py), a
modern baseline beside them. Their names: registry.LEARNERS."""

from starcraft_rl.registry import LEARNERS

__all__ = ["LEARNERS", "needs_torchrl"]


def needs_torchrl() -> None:
    """algo=ppo's libraries are an extra (pyproject.toml ``torchrl``): UsageError in one line if one
    is missing (checked before a run folder is touched; imports none of them)."""
    import importlib.util

    from starcraft_rl.config import UsageError

    missing = [m for m in ("torchrl", "tensordict", "pettingzoo", "gymnasium") if importlib.util.find_spec(m) is None]
    if missing:
        raise UsageError(f"algo=ppo needs {', '.join(missing)}, not installed here: pip install -e '.[torchrl]'")
