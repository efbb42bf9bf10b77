"""The weight of a match: do the minima sit at the filtering velocities more closely than at wrong ones?

The results chapter pairs minima of response-versus-speed curves with the
geometric filtering velocities of eqs. (28)–(31) and counts how many lie within a
window (say 3 km/h) of one. Whether that count means anything depends on what
"chance" is allowed to look like.

**Why a uniform null is not enough.** The filtering velocities of one family are
``V_j = 4 a f / j`` (eqs. 28–31 together, ``j = 1, 2, …``): they crowd as
``1/j``, so at low speed a large share of *all* speeds lies within the window of
one (:func:`chance_rate`; for the paper's vehicle at 8 Hz every speed from 20 to
60 km/h lies within 2 km/h of one). The minima of the response curves crowd the same way, for the same
kinematic reason: the wheelset phases ``omega d / V`` turn faster at low speed.
Minima placed uniformly in speed (:func:`uniform_null_p`) put most of their mass
where the predictions are sparse, so a crowded set of minima beats that null even
when it has nothing to do with the filtering: the uniform null is
anti-conservative. It is kept only to show by how much.

**The placebo null (scaled predictions).** :func:`placebo_test` keeps the minima
where they are and keeps the structure of the predictions (their ``1/j``
crowding, the coincidences between families and between frequencies): it scales
*all* predicted velocities of the claim by one placebo factor ``s``, which is the
same as evaluating eqs. (28)–(31) at a wrong frequency ``s f`` (or for wheelbases
``s`` times the vehicle's). The statistic is the number ``k(s)`` of minima within
the window of a scaled prediction; the claim has weight only if ``k(1)`` is
exceptional among the ``k(s)``. The p-value is ``(#{k(s_i) >= k(1)} + 1) / (n + 1)``
over ``n`` seeded draws ``s_i``, the usual Monte Carlo form, which is never zero.
The null hypothesis is that the minima do not know the true scale: the true
``s = 1`` is one more placebo. A simulation in the tests draws minima that crowd
like the predictions but at an unrelated scale (400 claims of 10 minima at 8 Hz):
the placebo test rejects at most at the stated rate (ties in ``k`` count against
the claim, which makes it conservative; with the ties split at random its
p-values are uniform), the uniform null rejects about 40 % of them at 0.05.

The parameters and why (the trust chapter shows how each verdict moves with them):

* the scale is log-uniform (a factor and its inverse are equally likely) over
  :data:`PLACEBO_SCALE_RANGE`, half an octave either side of 1. It must stay
  inside the octave: the combined lattice ``{4 a f / j}`` scaled by 2 contains
  the lattice itself (``8 a f / 2j = 4 a f / j``), so ``s = 1/2`` and ``s = 2``
  are harmonics, not placebos. Within half an octave the lowest-order harmonics
  are ``s = 3/4`` and ``4/3`` (a third and a quarter of the scaled predictions
  fall on true ones), and the density of the predictions in the range changes by
  a factor between 0.71 and 1.41.
* scales within :data:`PLACEBO_EXCLUSION` of 1 (``|ln s| <= 0.03``) are left
  out: a 3 % scale moves a prediction at 100 km/h by 3 km/h, one window, so
  closer placebos reproduce the true predictions inside the window over most of
  the range and are copies of the claim, not placebos. With no exclusion the
  p-value of a perfect match cannot fall below the share of the range such
  near-copies occupy (a few per cent), whatever the evidence.
  This is the default of :func:`placebo_test`; the match claims of the results
  chapter each leave out the band that fits their own window, the scales that
  move no prediction within their sweep by more than it
  (:func:`railride.claims.match.copy_band`).

Two more rules make the family of claims fair:

* :func:`merge_coincident`: minima of different curves (C, B1, B2) closer than
  :data:`MERGE_KMH` are one feature of the vehicle seen at three points, not three
  independent matches; they count once, at their mean.
* :func:`holm_adjust`: several claims are tested at once; Holm's step-down
  adjustment keeps the probability of declaring *any* false claim below
  ``alpha`` whatever the dependence between the claims (they share the vehicle and
  partly the curves), and is uniformly more powerful than Bonferroni's.
  Benjamini–Hochberg would control the false discovery rate instead, which needs
  positive dependence and answers a different question (what share of the
  declared claims is false), weaker than a book's "this claim holds".
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from railride import _checks
from railride._checks import KMH, positive_array, positive_scalar, real_array, scalar, show, whole_number
from railride.geometric import N_MAX_LIMIT, filtering_velocities
from railride.vehicle import Vehicle, checked_vehicle

SWEEP_RANGE_KMH = (20.0, 250.0)
"""The paper's speed sweep, the range of its Figs. 10 and 12 [km/h] (not the accepted speeds,
:data:`railride._checks.SPEED_RANGE_KMH`)."""

PLACEBO_SCALE_RANGE = (2**-0.5, 2**0.5)
"""Range of the placebo scale factor ``s`` (log-uniform): half an octave either side of 1 (see the module text)."""

PLACEBO_EXCLUSION = 0.03
"""Placebo scales with ``|ln s|`` at most this are left out: they move a prediction at 100 km/h by less than
3 km/h, one window (see the module text)."""

MERGE_KMH = 3.0
"""Minima of different curves closer than this [km/h] are one feature (:func:`merge_coincident`); the largest
gap between the coincident minima of the paper's vehicle at C, B1 and B2 is 1.2 km/h."""

N_DRAWS_RANGE = (100, 10**7)
"""Accepted number of placebo draws: fewer than 100 cannot resolve p = 0.01; more only costs time."""

_CHUNK = 65_536  # placebo scales evaluated per block (bounds the memory of the vectorised count)


def _range(speed_range_kmh: object) -> tuple[float, float]:
    if not isinstance(speed_range_kmh, (tuple, list)):
        raise TypeError(f"speed_range_kmh must be a pair (lower, upper) in km/h, got {show(speed_range_kmh)}")
    if len(speed_range_kmh) != 2:
        raise ValueError(f"speed_range_kmh must be a pair (lower, upper) in km/h, got {show(speed_range_kmh)}")
    edges = []
    for name, value in zip(("lower", "upper"), speed_range_kmh, strict=True):
        scalar(f"speed range {name} edge", value, "km/h")
        edges.append(float(_checks.speed_kmh(value, f"speed range {name} edge")))
    lo, hi = edges
    if lo >= hi:
        raise ValueError(f"speed range must have lower edge < upper edge, got ({lo!r}, {hi!r}) km/h")
    return lo, hi


def _velocities_between(vehicle: Vehicle, freqs: NDArray[np.float64], lo: float, hi: float) -> NDArray[np.float64]:
    """Every filtering velocity (eqs. 28–31) at ``freqs`` in ``[lo, hi]`` km/h, ``lo > 0``, ascending."""
    out = []
    for f in freqs:
        # the n-th velocity of every family is below 4 a_c f / n (a_b < a_c), so this n reaches below lo
        n_max = int(np.ceil(4 * vehicle.a_c * f / KMH / lo)) + 1
        if n_max > N_MAX_LIMIT:
            raise ValueError(
                f"the filtering velocities at {f:g} Hz down to {lo:.3g} km/h need n up to {n_max}, above the "
                f"limit {N_MAX_LIMIT}: raise the lower edge of the range or narrow the window"
            )
        for fam in filtering_velocities(vehicle, float(f), n_max):
            out.append(fam.speed_kmh[(fam.speed_kmh >= lo) & (fam.speed_kmh <= hi)])
    return np.sort(np.concatenate(out))


def velocities_in_range(
    vehicle: Vehicle,
    f_hz: Sequence[float],
    speed_range_kmh: tuple[float, float] = SWEEP_RANGE_KMH,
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
        The range [km/h], two accepted running speeds (:data:`railride._checks.SPEED_RANGE_KMH`).
    margin_kmh : float
        Also keep velocities this far outside the range (>= 0, below the lower edge).

    Returns
    -------
    ndarray
        The velocities [km/h], ascending.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle, or a number or the range has the wrong type.
    ValueError
        For an invalid range, margin or frequency, or a lower edge so low that the
        families would need ``n`` beyond :data:`railride.geometric.N_MAX_LIMIT`.
    """
    vehicle = checked_vehicle("vehicle", vehicle)
    lo, hi = _range(speed_range_kmh)
    margin = scalar("margin_kmh", margin_kmh, "km/h")
    if not np.isfinite(margin) or margin < 0 or margin >= lo:
        raise ValueError(f"margin_kmh must be finite, >= 0 and below the lower edge {lo:g} km/h, got {margin_kmh!r}")
    freqs = np.atleast_1d(_checks.frequency("f_hz", f_hz)).ravel()  # refuses an empty list
    return _velocities_between(vehicle, freqs, lo - margin, hi + margin)


def _velocities(name: str, velocities_kmh: ArrayLike) -> NDArray[np.float64]:
    v = np.sort(np.atleast_1d(positive_array(name, velocities_kmh, "km/h")).ravel())
    return v


def _minima(minima_kmh: ArrayLike, lo: float | None = None, hi: float | None = None) -> NDArray[np.float64]:
    x = np.atleast_1d(real_array("minima_kmh", minima_kmh, "km/h", allow_empty=True)).ravel()
    if not np.all(np.isfinite(x)):
        raise ValueError("minima_kmh must be finite")
    if lo is not None and np.any((x < lo) | (x > hi)):
        bad = float(x[(x < lo) | (x > hi)][0])
        raise ValueError(f"every minimum must lie within the range {lo:g}-{hi:g} km/h, got {bad:g} km/h")
    return x


def chance_rate(
    velocities_kmh: ArrayLike, window_kmh: float, speed_range_kmh: tuple[float, float] = SWEEP_RANGE_KMH
) -> float:
    """Share of the speed range lying within ``window_kmh`` of at least one velocity.

    ``|[lo, hi] ∩ ⋃_i [v_i − w, v_i + w]| / (hi − lo)``: the probability that one
    speed drawn uniformly from the range "matches" (the uniform null). Velocities
    outside the range count with the part of their window that reaches into it.

    Parameters
    ----------
    velocities_kmh : array_like
        Predicted velocities [km/h], finite and > 0.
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
    TypeError
        If an argument has the wrong type.
    ValueError
        If the window is not finite and > 0, the range is invalid, or a velocity is
        not finite and > 0.
    """
    lo, hi = _range(speed_range_kmh)
    w = positive_scalar("window_kmh", window_kmh, "km/h")
    v = _velocities("velocities_kmh", velocities_kmh)
    start = np.clip(v - w, lo, hi)
    stop = np.clip(v + w, lo, hi)
    covered, reach = 0.0, lo
    for a, b in zip(start, stop, strict=True):  # sorted by start: merge the overlapping windows
        a = max(a, reach)
        if b > a:
            covered += b - a
            reach = b
    return float(covered / (hi - lo))


def _counts(x: NDArray[np.float64], v: NDArray[np.float64], w: float, s: NDArray[np.float64]) -> NDArray[np.int64]:
    """``k(s)``: number of ``x`` within ``w`` of some ``s * v`` (``v`` sorted), for each scale ``s``."""
    out = np.zeros(s.size, dtype=np.int64)
    if x.size == 0 or v.size == 0:  # no minimum, or no prediction near the range: nothing matches
        return out
    for i in range(0, s.size, _CHUNK):
        sc = s[i : i + _CHUNK, None]
        j = np.searchsorted(v, x[None, :] / sc)  # s v is sorted like v: x's neighbours are s v[j - 1], s v[j]
        below, above = v[np.clip(j - 1, 0, v.size - 1)], v[np.clip(j, 0, v.size - 1)]
        d = np.minimum(np.abs(x - sc * below), np.abs(x - sc * above))
        out[i : i + _CHUNK] = np.sum(d <= w, axis=1)
    return out


def placebo_counts(
    minima_kmh: ArrayLike, velocities_kmh: ArrayLike, window_kmh: float, scales: ArrayLike
) -> NDArray[np.int64]:
    """For each scale ``s``: how many minima lie within ``window_kmh`` of some velocity times ``s``.

    ``k(s) = #{i : min_j |x_i − s v_j| <= w}``; ``k(1)`` is :func:`match_count`.
    The velocities must cover ``[(lo − w) / s, (hi + w) / s]`` for every scale and
    every minimum in ``[lo, hi]`` (:func:`placebo_test` sees to it).

    Parameters
    ----------
    minima_kmh : array_like
        Speeds of the minima [km/h] (may be empty: every count is then 0).
    velocities_kmh : array_like
        Predicted velocities [km/h], finite and > 0, at least one.
    window_kmh : float
        Half-width of the window [km/h], > 0.
    scales : array_like
        Scale factors, finite and > 0.

    Returns
    -------
    ndarray of int
        ``k(s)`` for each scale, in the order given.

    Raises
    ------
    TypeError
        If an argument has the wrong type.
    ValueError
        If a value is empty (velocities, scales), not finite, or not > 0.
    """
    x = _minima(minima_kmh)
    v = _velocities("velocities_kmh", velocities_kmh)
    w = positive_scalar("window_kmh", window_kmh, "km/h")
    s = np.atleast_1d(positive_array("scales", scales, "")).ravel()
    return _counts(x, v, w, s)


def match_count(minima_kmh: ArrayLike, velocities_kmh: ArrayLike, window_kmh: float) -> int:
    """Number of minima within ``window_kmh`` of at least one predicted velocity.

    Parameters
    ----------
    minima_kmh : array_like
        Speeds of the minima [km/h] (may be empty).
    velocities_kmh : array_like
        Predicted velocities [km/h], finite and > 0, at least one.
    window_kmh : float
        Half-width of the window [km/h], > 0.

    Returns
    -------
    int
        The count ``k`` (a distance equal to the window counts).

    Raises
    ------
    TypeError, ValueError
        As :func:`placebo_counts`.
    """
    return int(placebo_counts(minima_kmh, velocities_kmh, window_kmh, [1.0])[0])


def uniform_null_p(
    minima_kmh: ArrayLike,
    velocities_kmh: ArrayLike,
    window_kmh: float,
    speed_range_kmh: tuple[float, float] = SWEEP_RANGE_KMH,
) -> float:
    """P-value of the *uniform null* (anti-conservative, for comparison only): ``P(X >= k)``, ``X ~ B(m, rate)``.

    The probability that ``m`` speeds drawn independently and uniformly from the
    range would give ``k`` matches or more, ``rate`` being :func:`chance_rate`.
    It ignores that minima crowd at low speed like the predictions, and so
    overstates the evidence (see the module text); :func:`placebo_test` is the
    test to use.

    Parameters
    ----------
    minima_kmh : array_like
        Speeds of the ``m`` minima [km/h], within the range (at least one).
    velocities_kmh : array_like
        Predicted velocities [km/h], covering the range ± one window (e.g.
        :func:`velocities_in_range` with ``margin_kmh=window_kmh``).
    window_kmh : float
        Half-width of the window [km/h], > 0.
    speed_range_kmh : (float, float)
        The range the minima were sought in [km/h].

    Returns
    -------
    float
        The binomial tail, in (0, 1].

    Raises
    ------
    TypeError
        If an argument has the wrong type.
    ValueError
        If there is no minimum, a minimum lies outside the range, or another value is invalid.
    """
    lo, hi = _range(speed_range_kmh)
    x = _minima(minima_kmh, lo, hi)
    if x.size == 0:
        raise ValueError("minima_kmh must hold at least one minimum")
    k = match_count(x, velocities_kmh, window_kmh)
    rate = chance_rate(velocities_kmh, window_kmh, (lo, hi))
    from scipy.stats import binom  # scipy.stats takes a second to import: only where it is used

    return float(binom.sf(k - 1, x.size, rate))


def merge_coincident(groups: Sequence[ArrayLike], within_kmh: float = MERGE_KMH) -> NDArray[np.float64]:
    """Minima of several curves with the coincident ones counted once, at their mean.

    The minima of all curves are taken in ascending order (ties by curve order).
    Each opens a cluster unless it lies within ``within_kmh`` of the first
    (lowest) member of the open cluster *and* its curve has no member there yet,
    in which case it joins it. A cluster is thus at most ``within_kmh`` wide and
    holds at most one minimum per curve: two minima of one curve are never merged
    (they are two features of that curve), and with one curve nothing merges.

    Parameters
    ----------
    groups : sequence of array_like
        One array of minima [km/h] per curve (an empty array for a curve without minima);
        a 2-D array is one row per curve.
    within_kmh : float
        Merging distance [km/h], finite and >= 0.

    Returns
    -------
    ndarray
        The mean of each cluster [km/h], ascending.

    Raises
    ------
    TypeError
        If ``groups`` is not a sequence of arrays (a number in place of a curve's array) or a value is not real.
    ValueError
        If a minimum is not finite or ``within_kmh`` is negative or not finite.
    """
    if isinstance(groups, np.ndarray) and groups.ndim == 2:  # one row per curve
        groups = list(groups)
    if isinstance(groups, (str, bytes)) or not isinstance(groups, Sequence):
        raise TypeError(f"groups must be a sequence of arrays of minima, one per curve, got {show(groups)}")
    within = scalar("within_kmh", within_kmh, "km/h")
    if not np.isfinite(within) or within < 0:
        raise ValueError(f"within_kmh must be finite and >= 0, got {within_kmh!r}")
    points: list[tuple[float, int]] = []
    for g, group in enumerate(groups):
        if np.ndim(group) == 0:
            raise TypeError(f"groups[{g}] must be an array of minima (one curve), got {show(group)}")
        x = _minima(group)
        points += [(float(v), g) for v in x]
    points.sort()
    means: list[float] = []
    first, members, curves = 0.0, [], set()
    for x, g in points:
        if members and x - first <= within and g not in curves:
            members.append(x)
            curves.add(g)
            continue
        if members:
            means.append(float(np.mean(members)))
        first, members, curves = x, [x], {g}
    if members:
        means.append(float(np.mean(members)))
    return np.asarray(means, dtype=float)


def holm_adjust(p_values: ArrayLike) -> NDArray[np.float64]:
    """Holm's step-down adjusted p-values: a claim holds at family-wise level ``alpha`` if its value is <= ``alpha``.

    With the ``m`` p-values sorted, ``p_(1) <= … <= p_(m)``, the adjusted value of
    the ``i``-th is ``max_{j <= i} min(1, (m − j + 1) p_(j))``. Rejecting where it
    is <= ``alpha`` is Holm's procedure, the closed test of Bonferroni tests: the
    probability of declaring any true null false stays <= ``alpha`` under any
    dependence between the tests.

    Parameters
    ----------
    p_values : array_like, shape (m,)
        The p-values, each in [0, 1].

    Returns
    -------
    ndarray, shape (m,)
        The adjusted p-values, in the order given; each >= its p-value and <= 1.

    Raises
    ------
    TypeError
        If ``p_values`` are not real numbers.
    ValueError
        If they are empty, not one-dimensional, or outside [0, 1].
    """
    p = real_array("p_values", p_values, "")
    if p.ndim != 1:
        raise ValueError(f"p_values must be one-dimensional, got shape {p.shape}")
    if not np.all(np.isfinite(p)) or np.any((p < 0) | (p > 1)):
        raise ValueError(f"p_values must lie in [0, 1], got {show(p.tolist())}")
    m = p.size
    order = np.argsort(p, kind="stable")
    adjusted = np.minimum(1.0, np.maximum.accumulate((m - np.arange(m)) * p[order]))
    out = np.empty(m)
    out[order] = adjusted
    return out


def _scale_range(scale_range: object, exclusion: object) -> tuple[float, float, float]:
    if not isinstance(scale_range, (tuple, list)):
        raise TypeError(f"scale_range must be a pair (lower, upper) of scale factors, got {show(scale_range)}")
    if len(scale_range) != 2:
        raise ValueError(f"scale_range must be a pair (lower, upper) of scale factors, got {show(scale_range)}")
    lo = positive_scalar("scale_range lower edge", scale_range[0], "")
    hi = positive_scalar("scale_range upper edge", scale_range[1], "")
    x = scalar("exclusion", exclusion, "")
    if not lo < 1 < hi:
        raise ValueError(f"scale_range must hold 1 strictly inside, got ({lo!r}, {hi!r})")
    if not np.isfinite(x) or x < 0 or x >= min(-np.log(lo), np.log(hi)):
        raise ValueError(
            f"exclusion must be >= 0 and below min(-ln {lo:g}, ln {hi:g}) = {min(-np.log(lo), np.log(hi)):.3g} "
            f"(placebos on both sides of 1), got {exclusion!r}"
        )
    return lo, hi, x


def placebo_scales(
    n_draws: int,
    scale_range: tuple[float, float] = PLACEBO_SCALE_RANGE,
    exclusion: float = PLACEBO_EXCLUSION,
    *,
    seed: int = 0,
) -> NDArray[np.float64]:
    """``n_draws`` placebo scale factors, log-uniform on ``scale_range`` without ``|ln s| <= exclusion``.

    ``ln s`` is uniform on ``[ln lo, −exclusion) ∪ (exclusion, ln hi]``, drawn
    with ``numpy.random.default_rng(seed)``.

    Parameters
    ----------
    n_draws : int
        Number of scales, within :data:`N_DRAWS_RANGE`.
    scale_range : (float, float)
        ``(lo, hi)`` with ``0 < lo < 1 < hi``.
    exclusion : float
        Half-width of the excluded band of ``ln s`` around 0, >= 0 and below ``min(−ln lo, ln hi)``.
    seed : int
        Seed, >= 0.

    Returns
    -------
    ndarray, shape (n_draws,)
        The scale factors.

    Raises
    ------
    TypeError
        If an argument has the wrong type (a float ``n_draws``, a bool ``seed``, …).
    ValueError
        If a value is outside its domain.
    """
    n = whole_number("n_draws", n_draws, N_DRAWS_RANGE)
    seed = whole_number("seed", seed, (0, _checks.MAX_SEED))
    lo, hi, x = _scale_range(scale_range, exclusion)
    below = -x - np.log(lo)  # length of the lower piece of ln s
    u = np.random.default_rng(seed).uniform(0.0, below + np.log(hi) - x, size=n)
    return np.exp(np.where(u < below, np.log(lo) + u, x + (u - below)))


@dataclass(frozen=True, eq=False)
class PlaceboTest:
    """How many minima match the predictions, and how many match the placebo-scaled predictions.

    Attributes
    ----------
    m, k : int
        Number of minima, and of those within the window of a prediction (``k(1)``).
    window_kmh : float
        Half-width of the window [km/h].
    scales : ndarray, shape (n_draws,)
        The placebo scale factors drawn (:func:`placebo_scales`).
    k_placebo : ndarray of int, shape (n_draws,)
        ``k(s)`` for each placebo scale: the placebo distribution.
    p_value : float
        ``(#{k_placebo >= k} + 1) / (n_draws + 1)``.
    n_draws, seed : int
        Number of placebos and the seed they were drawn with.
    scale_range : (float, float)
        Range of the placebo scales.
    exclusion : float
        Excluded band ``|ln s| <= exclusion``.
    expected : float
        Mean of ``k_placebo``: the count a wrong scale gives on average (a property).
    """

    m: int
    k: int
    window_kmh: float
    scales: NDArray[np.float64]
    k_placebo: NDArray[np.int64]
    p_value: float
    n_draws: int
    seed: int
    scale_range: tuple[float, float]
    exclusion: float

    @property
    def expected(self) -> float:
        """Mean number of matches over the placebo scales.

        Returns
        -------
        float
        """
        return float(self.k_placebo.mean())


def placebo_test(
    vehicle: Vehicle,
    f_hz: Sequence[float],
    minima_kmh: ArrayLike,
    window_kmh: float = 3.0,
    speed_range_kmh: tuple[float, float] = SWEEP_RANGE_KMH,
    *,
    scale_range: tuple[float, float] = PLACEBO_SCALE_RANGE,
    exclusion: float = PLACEBO_EXCLUSION,
    n_draws: int = 10_000,
    seed: int = 0,
) -> PlaceboTest:
    """Test whether the minima sit at the filtering velocities at ``f_hz`` more than at placebo-scaled ones.

    The predictions are every filtering velocity of eqs. (28)–(31) at all the
    frequencies ``f_hz`` (:func:`velocities_in_range`), computed far enough beyond
    the range that every scaled prediction that can reach a minimum is present.
    All of them are scaled by the same placebo factor (:func:`placebo_scales`);
    see the module text for the null hypothesis and the choice of the parameters.

    Parameters
    ----------
    vehicle : Vehicle
        Supplies the half wheelbases.
    f_hz : sequence of float
        Frequencies of the predictions [Hz].
    minima_kmh : array_like
        Speeds of the observed minima [km/h], within the range (none: ``p = 1``).
    window_kmh : float
        A minimum matches if it lies within this distance of a prediction [km/h],
        > 0 and below the lower edge of the range.
    speed_range_kmh : (float, float)
        Range over which the minima were sought [km/h].
    scale_range : (float, float)
        Range of the placebo scales, ``lo < 1 < hi``.
    exclusion : float
        Scales with ``|ln s| <= exclusion`` are not placebos.
    n_draws : int
        Number of placebo scales, within :data:`N_DRAWS_RANGE`.
    seed : int
        Seed of the placebo scales.

    Returns
    -------
    PlaceboTest

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle or another argument has the wrong type.
    ValueError
        If a minimum lies outside the range, the window reaches below 0 km/h, or a
        parameter is outside its domain.
    """
    vehicle = checked_vehicle("vehicle", vehicle)
    freqs = np.atleast_1d(_checks.frequency("f_hz", f_hz)).ravel()
    lo, hi = _range(speed_range_kmh)
    w = positive_scalar("window_kmh", window_kmh, "km/h")
    if w >= lo:
        raise ValueError(
            f"window_kmh = {w:g} km/h reaches below 0 km/h from the lower edge {lo:g} km/h of the range, "
            "where the filtering velocities are infinitely dense"
        )
    x = _minima(minima_kmh, lo, hi)
    s_lo, s_hi, _ = _scale_range(scale_range, exclusion)
    scales = placebo_scales(n_draws, scale_range, exclusion, seed=seed)
    v = _velocities_between(vehicle, freqs, (lo - w) / s_hi, (hi + w) / s_lo)
    k, k_placebo, p = _placebo_p(x, v, w, scales)
    return PlaceboTest(
        m=int(x.size),
        k=k,
        window_kmh=w,
        scales=scales,
        k_placebo=k_placebo,
        p_value=p,
        n_draws=int(scales.size),
        seed=int(seed),
        scale_range=(s_lo, s_hi),
        exclusion=float(exclusion),
    )


def _placebo_p(
    x: NDArray[np.float64], v: NDArray[np.float64], w: float, scales: NDArray[np.float64]
) -> tuple[int, NDArray[np.int64], float]:
    """The matches ``k`` of the minima ``x`` within ``w`` of the velocities ``v``, the matches at each placebo scale,
    and the placebo p-value: the share of scales matching at least as many, counting the true one."""
    k = int(_counts(x, v, w, np.ones(1))[0])
    k_placebo = _counts(x, v, w, scales)
    return k, k_placebo, float((np.sum(k_placebo >= k) + 1) / (scales.size + 1))


POWER_MIN = 0.8
"""A match test whose power is below this cannot decide: if the claim were true, it would say so less than four
times in five (the conventional 80 % of study design, Cohen 1988). Its verdict is "not shown", with the reason."""

POWER_SIMULATIONS = 200
"""Claims simulated as true per power estimate: the power is then known to about ±0.03 near 0.8."""

POWER_DRAWS = 2000
"""Placebo scales per simulated claim (the first of the test's own): enough to resolve p-values near 0.05."""


@dataclass(frozen=True)
class MatchPower:
    """How well a placebo test can decide: its power, and how far below chance the observed count lies.

    Attributes
    ----------
    power : float
        Share of simulated true claims the test would declare (p at most ``level``): the observed minima moved to
        their nearest predictions, each displaced by an offset drawn from those of the observed matches.
    level : float
        The p-value a simulated claim had to reach.
    p_floor : float
        The p-value of the most favourable true claim: every minimum exactly on its nearest prediction.
    p_lower : float
        ``(#{k_placebo <= k} + 1) / (n + 1)``: how exceptional the observed count is *below* chance (evidence
        against the claim when it is small).
    """

    power: float
    level: float
    p_floor: float
    p_lower: float


def match_power(
    vehicle: Vehicle,
    f_hz: Sequence[float],
    test: PlaceboTest,
    minima_kmh: ArrayLike,
    speed_range_kmh: tuple[float, float],
    level: float,
    *,
    n_sims: int = POWER_SIMULATIONS,
    n_draws: int | None = None,
    seed: int = 0,
) -> MatchPower:
    """The power of a placebo test (:func:`placebo_test`), simulated, and its lower-tail p-value.

    "The minima sit at the filtering velocities" is simulated as true by moving each observed minimum to the
    prediction nearest it and displacing it by an offset drawn (with a random sign) from those of the observed
    minima within the window (none matched: no offset, the most favourable case). Each simulated set is tested
    against the same placebo scales as the observed one (the first ``n_draws`` of them); the power is the share
    of sets whose p-value is at most ``level``. The predictions crowd where the minima do, so a dense family
    leaves the test little power whatever the minima do.

    Parameters
    ----------
    vehicle : Vehicle
    f_hz : sequence of float
        Frequencies of the predictions [Hz] (those of the test).
    test : PlaceboTest
        The observed test.
    minima_kmh : array_like
        The observed minima [km/h] (those of the test).
    speed_range_kmh : (float, float)
        The range of the test [km/h].
    level : float
        The p-value a claim must reach to be declared, in (0, 1).
    n_sims : int
        Simulated claims.
    n_draws : int, optional
        Placebo scales per simulated claim, the first of the test's; default :data:`POWER_DRAWS`, or all the
        test's where it drew fewer.
    seed : int
        Seed of the simulated offsets.

    Returns
    -------
    MatchPower

    Raises
    ------
    ValueError
        If ``level`` is not in (0, 1), or an argument is outside its domain (as :func:`placebo_test`).
    """
    vehicle = checked_vehicle("vehicle", vehicle)
    level = scalar("level", level, "")
    if not 0 < level < 1:
        raise ValueError(f"level must lie strictly between 0 and 1, got {level!r}")
    n_sims = whole_number("n_sims", n_sims, (1, 100_000))
    n_draws = min(POWER_DRAWS, test.n_draws) if n_draws is None else whole_number("n_draws", n_draws, (1, test.n_draws))
    lo, hi = _range(speed_range_kmh)
    x = _minima(minima_kmh, lo, hi)
    w = test.window_kmh
    scales = test.scales[:n_draws]
    p_lower = float((np.sum(test.k_placebo <= test.k) + 1) / (test.n_draws + 1))
    if x.size == 0:
        return MatchPower(0.0, level, 1.0, p_lower)
    s_lo, s_hi = test.scale_range
    freqs = np.atleast_1d(_checks.frequency("f_hz", f_hz)).ravel()
    v = _velocities_between(vehicle, freqs, (lo - w) / s_hi, (hi + w) / s_lo)
    inside = v[(v >= lo) & (v <= hi)]
    if inside.size == 0:
        return MatchPower(0.0, level, 1.0, p_lower)
    nearest = inside[np.argmin(np.abs(x[:, None] - inside[None, :]), axis=1)]
    offsets = np.abs(x - nearest)
    pool = offsets[offsets <= w]
    pool = pool if pool.size else np.zeros(1)

    def p_value(xs: NDArray[np.float64]) -> float:
        return _placebo_p(np.clip(xs, lo, hi), v, w, scales)[2]

    rng = np.random.default_rng(seed)
    draws = rng.choice(pool, size=(n_sims, x.size)) * rng.choice((-1.0, 1.0), size=(n_sims, x.size))
    ps = np.array([p_value(nearest + d) for d in draws])
    return MatchPower(float(np.mean(ps <= level)), level, p_value(nearest), p_lower)
