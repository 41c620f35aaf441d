"""starcraft_rl: online and neural-fitted Sarsa for Brood War marine micro (Shantia, Begue, Wiering 2011)."""

from starcraft_rl import compile_cache

# before any submodule defines a compiled function: numba's cache, keyed by the whole package's source
compile_cache.configure()

__version__ = "0.1.0"
