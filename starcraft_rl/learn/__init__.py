"""The learners: two shared Q-networks (Sec. II-B), Boltzmann exploration (eq. 4), online Sarsa
(eq. 3) and neural-fitted Sarsa (Algorithm 1). Their names: registry.LEARNERS."""

from starcraft_rl.registry import LEARNERS

__all__ = ["LEARNERS"]
