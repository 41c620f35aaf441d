"""How the simulator's hot functions are compiled: numba, cached on disk, without reference counting.

``kernel`` compiles a function; ``inline_kernel`` compiles one that numba inlines into its callers
(numba IR inlining: same arithmetic, no call).

Both turn numba's runtime (NRT) off (``_nrt=False``, a numba compiler flag). With it on, every call
that passes arrays increments and decrements their reference counts with atomic operations; a
frame makes dozens of such calls, and these counts cost more than the rules themselves: turning
them off made scripted games 1.6x faster (3v3: 23,000 -> 37,000 games per second on one core
here), with bit-identical results. The price: these functions cannot allocate arrays (numba
refuses to compile one that does), so callers pass in every buffer. Functions that allocate (the
loops over games) keep the runtime and call these. ``_nrt`` is private to numba:
tests/test_compile_cache.py fails loudly if a release drops or ignores it, and pyproject.toml bounds
numba to the versions tested.

Compiled code is cached on disk (``cache=True``), in a folder keyed by the source of the whole
package (starcraft_rl/compile_cache.py): ``~/.cache/starcraft_rl/numba/starcraft_rl-<hash>``
(``$XDG_CACHE_HOME/starcraft_rl/numba/...`` if set; a subfolder of ``NUMBA_CACHE_DIR`` if the user
set one). numba alone would check only each function's own file, so a caller compiled in one module
would keep the old code of an edited function of another (numba issue 1833); keyed by the whole
package, an edit anywhere means a fresh compile (about two minutes for ``scrl duel`` on the 2-core
development machine), and no cache is ever stale. Folders of old versions are pruned (unused for
14 days, or beyond the 8 most recent).
"""

from __future__ import annotations

from numba import njit

kernel = njit(cache=True, _nrt=False)
inline_kernel = njit(cache=True, inline="always", _nrt=False)
