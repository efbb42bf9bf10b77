"""The weight of a match: would minima placed at random sit as close to the filtering velocities?

The results chapter pairs minima of response-versus-speed curves with the
geometric filtering velocities of eqs. (28)–(31) and counts how many lie within a
window (say 3 km/h) of one. Over 20–250 km/h, with the families at the
bounce, pitch and bending frequencies, the predicted velocities are so dense at
low speed that a large share of *all* speeds lies within the window of one. Two
pure functions measure this:

* :func:`chance_rate`: the share of the speed range within ``window`` of some
  predicted velocity, the probability that one speed drawn uniformly from the
  range "matches";
* :func:`match_test`: for ``m`` observed minima of which ``k`` match, the
  probability that ``m`` speeds drawn independently and uniformly from the range
  give ``k`` matches or more (exactly binomial, and by resampling as a check),
  and the same for the mean distance to the nearest prediction.

The null hypothesis (minima anywhere in the range, independently) ignores that
minima of a smooth curve cannot crowd closer than its structure allows; it is the
simplest reference, and a claim that does not beat it carries no weight.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.stats import binom

import railride as rr
from railride._checks import KMH, positive_array, positive_scalar
from railride.geometric import N_MAX_LIMIT

__all__ = ["SPEED_RANGE_KMH", "velocities_in_range", "chance_rate", "MatchTest", "match_test"]

SPEED_RANGE_KMH = (20.0, 250.0)
"""The speed range of the paper's Figs. 10 and 12 [km/h]."""


def _range(speed_range_kmh: object) -> tuple[float, float]:
    if not isinstance(speed_range_kmh, (tuple, list)) or len(speed_range_kmh) != 2:
        raise ValueError(f"speed_range_kmh must be a pair (lower, upper) in km/h, got {speed_range_kmh!r}")
    lo = positive_scalar("speed range lower edge", speed_range_kmh[0], "km/h")
    hi = positive_scalar("speed range upper edge", speed_range_kmh[1], "km/h")
    if lo >= hi:
        raise ValueError(f"speed range must have lower edge < upper edge, got ({lo!r}, {hi!r}) km/h")
    return lo, hi


def velocities_in_range(
    vehicle: rr.Vehicle,
    f_hz: Sequence[float],
    speed_range_kmh: tuple[float, float] = SPEED_RANGE_KMH,
    *,
    margin_kmh: float = 0.0,
) -> NDArray[np.float64]:
    """Every filtering velocity of eqs. (28)–(31) at the frequencies ``f_hz`` within the range ± ``margin_kmh``.

    ``n`` runs as far as needed for each family to reach below the range (no
    velocity in the range is missed), sorted ascending.

    Parameters
    ----------
    vehicle : Vehicle
        Supplies the half wheelbases.
    f_hz : sequence of float
        Frequencies [Hz] (e.g. the carbody resonance frequencies).
    speed_range_kmh : (float, float)
        The range [km/h].
    margin_kmh : float
        Also keep velocities this far outside the range (>= 0).

    Returns
    -------
    ndarray
        The velocities [km/h], ascending.

    Raises
    ------
    ValueError
        For an invalid range, margin or frequency.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.evidence import velocities_in_range
    >>> v = velocities_in_range(rr.PAPER_VEHICLE, [8.0], (200.0, 300.0))
    >>> [round(float(x), 1) for x in v]
    [218.9, 273.6]
    """
    lo, hi = _range(speed_range_kmh)
    margin = float(margin_kmh)
    if not np.isfinite(margin) or margin < 0:
        raise ValueError(f"margin_kmh must be finite and >= 0, got {margin_kmh!r}")
    freqs = positive_array("f_hz", list(f_hz), "Hz").ravel()  # refuses an empty list
    floor = max(lo - margin, 1e-9)
    out = []
    for f in freqs:
        # largest velocity of any family is 4 a_c f; the n-th is about 2 a f / n, so this n reaches below the floor
        n_max = int(np.ceil(4 * vehicle.a_c * f / KMH / floor)) + 1
        for fam in rr.filtering_velocities(vehicle, float(f), min(n_max, N_MAX_LIMIT)):
            out.append(fam.speed_kmh[(fam.speed_kmh >= lo - margin) & (fam.speed_kmh <= hi + margin)])
    return np.sort(np.concatenate(out))


def chance_rate(
    velocities_kmh: ArrayLike, window_kmh: float, speed_range_kmh: tuple[float, float] = SPEED_RANGE_KMH
) -> float:
    """Share of the speed range lying within ``window_kmh`` of at least one velocity.

    ``|[lo, hi] ∩ ⋃_i [v_i − w, v_i + w]| / (hi − lo)``. Velocities outside the
    range count with the part of their window that reaches into it.

    Parameters
    ----------
    velocities_kmh : array_like
        Predicted velocities [km/h].
    window_kmh : float
        Half-width of the window [km/h], > 0.
    speed_range_kmh : (float, float)
        The range [km/h].

    Returns
    -------
    float
        The share, between 0 and 1.

    Raises
    ------
    ValueError
        If the window is not finite and > 0, the range is invalid, or a velocity is
        not finite.

    Examples
    --------
    One velocity well inside the range covers ``2 w / (hi − lo)`` of it:

    >>> from railride.evidence import chance_rate
    >>> round(chance_rate([100.0], 3.0, (20.0, 250.0)) * 230.0, 12)
    6.0
    """
    lo, hi = _range(speed_range_kmh)
    w = positive_scalar("window_kmh", window_kmh, "km/h")
    v = np.sort(np.asarray(velocities_kmh, dtype=float).ravel())
    if not np.all(np.isfinite(v)):
        raise ValueError("velocities_kmh must be finite")
    start = np.clip(v - w, lo, hi)
    stop = np.clip(v + w, lo, hi)
    covered, reach = 0.0, lo
    for a, b in zip(start, stop, strict=True):  # sorted by start: merge the overlapping windows
        a = max(a, reach)
        if b > a:
            covered += b - a
            reach = b
    return float(covered / (hi - lo))


@dataclass(frozen=True)
class MatchTest:
    """How many minima match, and how likely as many would match by chance.

    Attributes
    ----------
    m, k : int
        Number of minima, and of those within the window of a prediction.
    window_kmh : float
    rate : float
        :func:`chance_rate` of the predictions.
    expected : float
        ``m · rate``, the number of matches expected by chance.
    p_binomial : float
        ``P(X >= k)`` for ``X ~ Binomial(m, rate)``: the exact chance probability.
    p_resampled : float
        The same estimated from ``n_draws`` sets of ``m`` uniform speeds
        (``(count + 1) / (n_draws + 1)``).
    mean_distance_kmh : float
        Mean distance of the minima to their nearest prediction.
    p_distance : float
        Share of the random sets whose mean distance is at most the observed one
        (resampled as above).
    n_draws : int
        Number of random sets drawn.

    Examples
    --------
    >>> from railride.evidence import match_test
    >>> match_test([100.0], [101.0], 3.0, n_draws=100).k
    1
    """

    m: int
    k: int
    window_kmh: float
    rate: float
    expected: float
    p_binomial: float
    p_resampled: float
    mean_distance_kmh: float
    p_distance: float
    n_draws: int


def _nearest_distance(x: NDArray[np.float64], v: NDArray[np.float64]) -> NDArray[np.float64]:
    """Distance from each ``x`` to the nearest of the sorted ``v``."""
    if v.size == 1:
        return np.abs(x - v[0])
    j = np.clip(np.searchsorted(v, x), 1, v.size - 1)
    return np.minimum(np.abs(x - v[j - 1]), np.abs(x - v[j]))


def match_test(
    minima_kmh: ArrayLike,
    velocities_kmh: ArrayLike,
    window_kmh: float = 3.0,
    speed_range_kmh: tuple[float, float] = SPEED_RANGE_KMH,
    *,
    n_draws: int = 20_000,
    seed: int = 0,
) -> MatchTest:
    """Test whether the minima sit closer to the predicted velocities than random speeds would.

    Parameters
    ----------
    minima_kmh : array_like
        Speeds of the observed minima [km/h], inside the range.
    velocities_kmh : array_like
        Predicted filtering velocities [km/h] (e.g. :func:`velocities_in_range`
        with a margin of one window, so that windows reaching into the range count).
    window_kmh : float
        A minimum matches if it lies within this distance of a prediction.
    speed_range_kmh : (float, float)
        Range over which the minima were sought.
    n_draws : int
        Random sets drawn for the resampled p-values (100 to 10⁷).
    seed : int
        Seed of ``numpy.random.default_rng``.

    Returns
    -------
    MatchTest

    Raises
    ------
    ValueError
        If there are no minima, a minimum lies outside the range, there is no
        prediction, or a parameter is out of its domain.

    Examples
    --------
    >>> from railride.evidence import match_test
    >>> t = match_test([50.0, 120.0], [50.5, 119.0, 200.0], 3.0, (20.0, 250.0), n_draws=1000)
    >>> t.k, round(t.rate, 4), round(t.p_binomial, 4)
    (2, 0.0783, 0.0061)
    """
    lo, hi = _range(speed_range_kmh)
    w = positive_scalar("window_kmh", window_kmh, "km/h")
    x = np.asarray(minima_kmh, dtype=float).ravel()
    v = np.sort(np.asarray(velocities_kmh, dtype=float).ravel())
    if x.size == 0:
        raise ValueError("minima_kmh must hold at least one minimum")
    if not np.all(np.isfinite(x)) or np.any((x < lo) | (x > hi)):
        raise ValueError(f"every minimum must be finite and within the range {lo:g}-{hi:g} km/h")
    if v.size == 0 or not np.all(np.isfinite(v)):
        raise ValueError("velocities_kmh must hold at least one finite velocity")
    if isinstance(n_draws, bool) or not isinstance(n_draws, (int, np.integer)) or not 100 <= n_draws <= 10**7:
        raise ValueError(f"n_draws must be a whole number from 100 to 10^7, got {n_draws!r}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative whole number, got {seed!r}")
    m = x.size
    dist = _nearest_distance(x, v)
    k = int(np.sum(dist <= w))
    rate = chance_rate(v, w, (lo, hi))
    rng = np.random.default_rng(seed)
    draws = rng.uniform(lo, hi, size=(int(n_draws), m))
    d_rand = _nearest_distance(draws, v)
    k_rand = np.sum(d_rand <= w, axis=1)
    mean_obs = float(dist.mean())
    return MatchTest(
        m=m,
        k=k,
        window_kmh=w,
        rate=rate,
        expected=m * rate,
        p_binomial=float(binom.sf(k - 1, m, rate)),
        p_resampled=float((np.sum(k_rand >= k) + 1) / (n_draws + 1)),
        mean_distance_kmh=mean_obs,
        p_distance=float((np.sum(d_rand.mean(axis=1) <= mean_obs) + 1) / (n_draws + 1)),
        n_draws=int(n_draws),
    )
