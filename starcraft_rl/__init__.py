"""starcraft_rl: online and neural-fitted Sarsa for Brood War marine micro (Shantia, Begue, Wiering 2011)."""

__version__ = "0.1.0"
