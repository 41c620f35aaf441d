"""How the simulator's hot functions are compiled: numba, cached on disk, without reference counting.

``kernel`` compiles a function; ``inline_kernel`` compiles one that numba inlines into its callers
(numba IR inlining: same arithmetic, no call).

Both turn numba's runtime (NRT) off (``_nrt=False``, a numba compiler flag). With it on, every call
that passes arrays increments and decrements their reference counts with atomic operations; a
frame makes dozens of such calls, and these counts cost more than the rules themselves: turning
them off made scripted games 1.6x faster (3v3: 23,000 -> 37,000 games per second on one core
here), with bit-identical results. The price: these functions cannot allocate arrays (numba
refuses to compile one that does), so callers pass in every buffer. Functions that allocate (the
loops over games) keep the runtime and call these.
"""

from __future__ import annotations

from numba import njit

kernel = njit(cache=True, _nrt=False)
inline_kernel = njit(cache=True, inline="always", _nrt=False)
