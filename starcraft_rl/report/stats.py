"""The numbers of Figures 3-5 and Table II, the comparisons between experiments, and the win-rate
interval every command reports (duel, evaluate, report); no plotting, no files.

Results come in as arrays, or dicts of arrays keyed by experiment. ``won`` is one run's
``games.csv`` ``won`` column in game order, shape ``(n_games,)``, 0 or 1.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from statistics import NormalDist

import numpy as np

BLOCK = 500
"""games per point of Figures 3-5 (Sec. IV, Fig. 3 caption)"""
WINDOW = 1000
"""Table II: win ratio over each run's last 1000 games"""
TRAPPED_DRAW_RATIO = 0.9
"""a seed is trapped when more than this share of its last WINDOW games are draws: it has settled on
not ending games (evading until the time limit) instead of winning them, and its win ratio says
little about what it learnt. Ours, not the paper's (it reports no draws): 0.9 leaves room for the
odd game that still ends in a win or loss"""


def block_size(n_games: int, block: int = BLOCK, min_blocks: int = 5) -> int:
    """``block``, or a smaller one giving ``min_blocks`` points when runs are too short for it
    (a quick sweep of a few hundred games still gets a curve; ours, the paper always has 500)."""
    if n_games >= block * min_blocks:
        return block
    return max(1, n_games // min_blocks)


def block_win_ratios(won: np.ndarray, block: int = BLOCK) -> np.ndarray:
    """Win ratio of each full block of ``block`` games: ``(n_games,)`` -> ``(n_games // block,)``.

    A last, incomplete block is dropped (a point from fewer games would be noisier than the others).
    """
    won = np.asarray(won, dtype=float)
    n = len(won) // block
    return won[: n * block].reshape(n, block).mean(axis=1)


def stack_blocks(curves: Sequence[np.ndarray]) -> np.ndarray:
    """Per-seed block curves ``[(n_blocks_i,), ...]`` -> ``(n_seeds, max_i n_blocks_i)``, NaN-padded
    where a seed has fewer blocks (a run still going, or stopped early)."""
    width = max((len(c) for c in curves), default=0)
    out = np.full((len(curves), width), np.nan)
    for i, c in enumerate(curves):
        out[i, : len(c)] = c
    return out


@dataclass(frozen=True)
class Band:
    """Mean over seeds with a 68% band, one value per block; every array has shape ``(n_blocks,)``."""

    games: np.ndarray
    """games played at the end of each block: block, 2 block, ..."""
    mean: np.ndarray
    low: np.ndarray
    """mean - one standard error of the mean; equal to mean where only one seed has the block"""
    high: np.ndarray
    """mean + one standard error of the mean"""
    n_seeds: np.ndarray
    """seeds that reached each block"""
    block: int


def mean_band(blocks: np.ndarray, block: int = BLOCK) -> Band:
    """Mean over seeds +- one standard error, from ``blocks`` of shape ``(n_seeds, n_blocks)`` (NaN: no data).

    The band is the paper's "68% confidence interval" (Fig. 3-5) read as mean +- s.e., s.e. =
    sample std (ddof=1) / sqrt(n): a 68% interval under a normal approximation. With one seed
    there is no spread to measure and the band is the mean line itself.
    """
    blocks = np.atleast_2d(np.asarray(blocks, dtype=float))
    n = np.sum(~np.isnan(blocks), axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        total = np.nansum(blocks, axis=0)
        mean = np.where(n > 0, total / np.maximum(n, 1), np.nan)
        sq = np.nansum((blocks - mean) ** 2, axis=0)
        se = np.where(n > 1, np.sqrt(sq / np.maximum(n - 1, 1)) / np.sqrt(np.maximum(n, 1)), 0.0)
    games = block * np.arange(1, blocks.shape[1] + 1)
    return Band(games=games, mean=mean, low=mean - se, high=mean + se, n_seeds=n, block=block)


def wilson_interval(successes: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """Wilson score interval for a binomial proportion ``successes / n`` (Wilson 1927).

    Unlike the normal approximation it stays inside [0, 1] and is sensible at 0 or n successes.
    Returns (nan, nan) for n == 0.
    """
    if n <= 0:
        return math.nan, math.nan
    if not 0 <= successes <= n:
        raise ValueError(f"successes={successes} must lie in [0, n={n}]")
    z = NormalDist().inv_cdf(0.5 + confidence / 2.0)
    p = successes / n
    z2n = z * z / n
    centre = (p + z2n / 2.0) / (1.0 + z2n)
    half = z * math.sqrt(p * (1.0 - p) / n + z2n / (4.0 * n)) / (1.0 + z2n)
    low = 0.0 if successes == 0 else max(0.0, centre - half)  # exact at the ends; rounding is not
    high = 1.0 if successes == n else min(1.0, centre + half)
    return low, high


def last_window_win_ratio(won: np.ndarray, window: int = WINDOW) -> float:
    """Win ratio of the last ``window`` games of ``won`` ``(n_games,)``; all of them if fewer; NaN if none.
    The same of a run's ``draw`` column ``(n_games,)`` 0/1 is its draw ratio."""
    won = np.asarray(won, dtype=float)
    return float(won[-window:].mean()) if len(won) else math.nan


def trapped_seeds(draw_ratios: np.ndarray, threshold: float = TRAPPED_DRAW_RATIO) -> int:
    """Seeds whose last-window draw ratio ``(n_seeds,)`` is over ``threshold`` (NaN: not trapped)."""
    d = np.asarray(draw_ratios, dtype=float)
    return int(np.sum(d[~np.isnan(d)] > threshold))


@dataclass(frozen=True)
class Summary:
    """Mean, standard deviation and best of one experiment's per-seed values (Table II's columns)."""

    mean: float
    std: float
    """sample standard deviation (ddof=1); NaN for one seed (the paper does not say which it used)"""
    best: float
    n: int


def summarise(values: np.ndarray) -> Summary:
    """``values``: ``(n_seeds,)`` per-seed win ratios -> their Summary (all NaN if there are none)."""
    v = np.asarray(values, dtype=float)
    v = v[~np.isnan(v)]
    if len(v) == 0:
        return Summary(math.nan, math.nan, math.nan, 0)
    std = float(np.std(v, ddof=1)) if len(v) > 1 else math.nan
    return Summary(float(np.mean(v)), std, float(np.max(v)), len(v))


@dataclass(frozen=True)
class Difference:
    """mean(a) - mean(b) with a two-sided interval from Welch's t (unequal variances)."""

    diff: float
    low: float
    high: float
    df: float
    """Welch-Satterthwaite degrees of freedom"""
    n_a: int
    n_b: int
    confidence: float

    @property
    def excludes_zero(self) -> bool:
        return bool(self.low > 0 or self.high < 0)


def welch_difference(a: np.ndarray, b: np.ndarray, confidence: float = 0.95) -> Difference:
    """Difference of means of ``a`` ``(n_a,)`` and ``b`` ``(n_b,)`` with a Welch t interval.

    diff +- t_{(1+confidence)/2, df} * sqrt(s_a^2/n_a + s_b^2/n_b), df from Welch-Satterthwaite.
    Needs two values a side for an interval; with fewer (or no spread at all) the bounds are NaN
    (resp. the diff itself).
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    a, b = a[~np.isnan(a)], b[~np.isnan(b)]
    if len(a) == 0 or len(b) == 0:
        return Difference(math.nan, math.nan, math.nan, math.nan, len(a), len(b), confidence)
    diff = float(a.mean() - b.mean())
    if len(a) < 2 or len(b) < 2:
        return Difference(diff, math.nan, math.nan, math.nan, len(a), len(b), confidence)
    va, vb = a.var(ddof=1) / len(a), b.var(ddof=1) / len(b)
    se = math.sqrt(va + vb)
    if se == 0.0:
        return Difference(diff, diff, diff, math.inf, len(a), len(b), confidence)
    df = (va + vb) ** 2 / (va**2 / (len(a) - 1) + vb**2 / (len(b) - 1))
    half = student_t_quantile((1 + confidence) / 2, df) * se
    return Difference(diff, diff - half, diff + half, float(df), len(a), len(b), confidence)


# ---------------------------------------------------------------- Student's t, without scipy


def _betacf(a: float, b: float, x: float) -> float:
    """Continued fraction of the incomplete beta function (modified Lentz; Numerical Recipes 6.4)."""
    tiny, eps = 1e-300, 1e-15
    qab, qap, qam = a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 500):
        m2 = 2 * m
        for num in (
            m * (b - m) * x / ((qam + m2) * (a + m2)),
            -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2)),
        ):
            d = 1.0 + num * d
            d = 1.0 / (d if abs(d) > tiny else tiny)
            c = 1.0 + num / c
            c = c if abs(c) > tiny else tiny
            h *= d * c
        if abs(d * c - 1.0) < eps:
            break
    return h


def regularized_beta(x: float, a: float, b: float) -> float:
    """I_x(a, b), the regularized incomplete beta function, for 0 <= x <= 1."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    log_front = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x)
    if x < (a + 1.0) / (a + b + 2.0):
        return math.exp(log_front) * _betacf(a, b, x) / a
    return 1.0 - math.exp(log_front) * _betacf(b, a, 1.0 - x) / b


def student_t_cdf(t: float, df: float) -> float:
    """P(T <= t) for Student's t with ``df`` (real, > 0) degrees of freedom."""
    tail = 0.5 * regularized_beta(df / (df + t * t), df / 2.0, 0.5)
    return 1.0 - tail if t > 0 else tail


def student_t_quantile(p: float, df: float) -> float:
    """The ``p`` quantile of Student's t (0 < p < 1), by bisection on the CDF; the normal one for df = inf."""
    if not 0.0 < p < 1.0:
        raise ValueError(f"p must be in (0, 1), got {p}")
    if p < 0.5:
        return -student_t_quantile(1.0 - p, df)
    if df > 1e8:  # the normal limit; the beta function loses precision past here
        return NormalDist().inv_cdf(p)
    lo, hi = 0.0, 1.0
    while student_t_cdf(hi, df) < p:
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if student_t_cdf(mid, df) < p:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-12 * max(1.0, hi):
            break
    return 0.5 * (lo + hi)
