"""Reading sampled response curves: where are their minima, and which filtering velocity explains each one.

The book's results chapter checks the paper's claim that the dips of a
response-versus-speed curve sit at the geometric filtering velocities of
eqs. (28)–(31). Two steps, kept apart so each can be tested on its own:

* :func:`local_minima` finds the interior local minima of a sampled curve,
  keeps those deeper than a prominence threshold and refines each location
  with the parabola through the sample and its two neighbours;
* :func:`match_filtering_velocities` pairs each minimum with the nearest
  predicted filtering velocity of a set of :class:`~railride.geometric.FilterFamily`
  (any equations, any frequencies) and reports the distance.

Nothing here knows about vehicles: the functions work on any curve.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.signal import find_peaks

from railride._checks import positive_array
from railride.geometric import FilterFamily

__all__ = ["Minima", "FilterMatch", "PeakDip", "local_minima", "match_filtering_velocities", "dip_between_peaks"]


@dataclass(frozen=True)
class Minima:
    """Interior local minima of a sampled curve ``y(x)``.

    Attributes
    ----------
    x : ndarray, shape (m,)
        Location of each minimum, refined between samples by a parabola.
    index : ndarray of int, shape (m,)
        Index of the lowest sample of each minimum.
    value : ndarray, shape (m,)
        ``y`` at that sample.
    prominence : ndarray, shape (m,)
        Depth of each minimum below the lower of its two bounding maxima, in
        decades of ``y`` (``log=True``) or in units of ``y`` (``log=False``).

    Examples
    --------
    >>> m = local_minima([0.0, 1.0, 2.0, 3.0, 4.0], [3.0, 1.0, 2.0, 0.5, 4.0])
    >>> len(m), m.index.tolist(), m.value.tolist()
    (2, [1, 3], [1.0, 0.5])
    """

    x: NDArray[np.float64]
    index: NDArray[np.int64]
    value: NDArray[np.float64]
    prominence: NDArray[np.float64]

    def __len__(self) -> int:
        return int(self.x.size)


@dataclass(frozen=True)
class FilterMatch:
    """A curve minimum and the predicted filtering velocity nearest to it.

    Attributes
    ----------
    speed_kmh : float
        Speed of the observed minimum [km/h].
    predicted_kmh : float
        The nearest filtering velocity [km/h].
    equation : int
        Its equation (28–31, see :class:`~railride.geometric.FilterFamily`).
    n : int
        Its order ``n``.
    f_hz : float
        The frequency it was computed at [Hz].
    distance_kmh : float
        ``speed_kmh − predicted_kmh`` [km/h].

    Examples
    --------
    >>> import railride as rr
    >>> fams = rr.filtering_velocities(rr.PAPER_VEHICLE, 1.17)
    >>> m = match_filtering_velocities([82.0], fams)[0]
    >>> m.equation, m.n, round(m.predicted_kmh, 1), round(m.distance_kmh, 1)
    (31, 1, 80.0, 2.0)
    """

    speed_kmh: float
    predicted_kmh: float
    equation: int
    n: int
    f_hz: float
    distance_kmh: float


def _vertex(x: NDArray[np.float64], y: NDArray[np.float64], i: int) -> float:
    """Abscissa of the vertex of the parabola through samples ``i − 1, i, i + 1`` (``x[i]`` if degenerate)."""
    x0, x1, x2 = x[i - 1], x[i], x[i + 1]
    y0, y1, y2 = y[i - 1], y[i], y[i + 1]
    num = (x1 - x0) ** 2 * (y1 - y2) - (x1 - x2) ** 2 * (y1 - y0)
    den = (x1 - x0) * (y1 - y2) - (x1 - x2) * (y1 - y0)
    if den == 0:
        return float(x1)
    xv = x1 - 0.5 * num / den
    return float(np.clip(xv, x0, x2))


def local_minima(x: ArrayLike, y: ArrayLike, *, min_prominence: float = 0.0, log: bool = True) -> Minima:
    """Interior local minima of the sampled curve ``y(x)``.

    Parameters
    ----------
    x : array_like, shape (n,)
        Sample positions, strictly increasing and finite, ``n >= 3``.
    y : array_like, shape (n,)
        Sample values, finite; strictly positive when ``log`` is true.
    min_prominence : float
        Keep only minima at least this deep (see ``log``); ``0`` keeps every
        strict local minimum.
    log : bool
        Measure the prominence in decades of ``y`` (``log10``), the natural
        scale of a spectral density plotted on a log axis. If false, in units
        of ``y``.

    Returns
    -------
    Minima
        In increasing ``x``. A minimum at either end of the range is not
        reported (it cannot be told from a monotonic stretch). The location is
        refined with the parabola through the lowest sample and its two
        neighbours on the linear ``y`` scale, which is exact for a curve that is
        quadratic near its minimum (such as ``|H|²`` at a zero of ``H``).

    Raises
    ------
    ValueError
        If the arrays are not one-dimensional of equal length ``>= 3``, ``x``
        is not strictly increasing, a value is not finite, ``y`` is not
        positive while ``log`` is true, or ``min_prominence`` is negative.

    Examples
    --------
    A parabola sampled off its vertex: the refined location is the vertex.

    >>> import numpy as np
    >>> x = np.linspace(0.0, 1.0, 11)
    >>> m = local_minima(x, 1.0 + (x - 0.43) ** 2)
    >>> m.index.tolist(), round(float(m.x[0]), 6)
    ([4], 0.43)
    """
    xa = np.asarray(x, dtype=float)
    ya = np.asarray(y, dtype=float)
    if xa.ndim != 1 or ya.ndim != 1 or xa.size != ya.size:
        raise ValueError(f"x and y must be one-dimensional of equal length, got shapes {xa.shape} and {ya.shape}")
    if xa.size < 3:
        raise ValueError(f"need at least 3 samples to find an interior minimum, got {xa.size}")
    if not (np.all(np.isfinite(xa)) and np.all(np.isfinite(ya))):
        raise ValueError("x and y must be finite")
    if np.any(np.diff(xa) <= 0):
        raise ValueError("x must be strictly increasing")
    if log and np.any(ya <= 0):
        raise ValueError("y must be > 0 when log=True (the prominence is measured in decades)")
    prom = float(min_prominence)
    if not np.isfinite(prom) or prom < 0:
        raise ValueError(f"min_prominence must be finite and >= 0, got {min_prominence!r}")
    scale = np.log10(ya) if log else ya
    idx, props = find_peaks(-scale, prominence=(prom, None))
    if prom == 0:
        keep = props["prominences"] > 0
        idx, proms = idx[keep], props["prominences"][keep]
    else:
        proms = props["prominences"]
    refined = np.array([_vertex(xa, ya, int(i)) for i in idx], dtype=float)
    return Minima(x=refined, index=idx.astype(np.int64), value=ya[idx], prominence=np.asarray(proms, dtype=float))


def match_filtering_velocities(speeds_kmh: ArrayLike, families: Sequence[FilterFamily]) -> tuple[FilterMatch, ...]:
    """Pair each speed with the nearest filtering velocity among ``families``.

    Parameters
    ----------
    speeds_kmh : array_like
        Speeds of the observed minima [km/h], finite and > 0 (any shape; flattened).
    families : sequence of FilterFamily
        Predicted velocities, e.g. ``rr.filtering_velocities(vehicle, f_hz)``,
        possibly concatenated over several frequencies.

    Returns
    -------
    tuple of FilterMatch
        One per speed, in the order given. On a tie the family listed first wins.

    Raises
    ------
    ValueError
        If ``families`` is empty or holds no velocity, an entry is not a
        ``FilterFamily``, or a speed is not finite and > 0.

    Examples
    --------
    >>> import railride as rr
    >>> fams = rr.filtering_velocities(rr.PAPER_VEHICLE, 8.0)
    >>> [(m.equation, m.n, round(m.predicted_kmh, 1)) for m in match_filtering_velocities([150.0, 98.0], fams)]
    [(28, 0, 147.5), (30, 5, 99.5)]
    """
    sp = positive_array("speeds_kmh", speeds_kmh, "km/h").ravel()
    fams = list(families)
    if not fams:
        raise ValueError("families must hold at least one FilterFamily")
    for fam in fams:
        if not isinstance(fam, FilterFamily):
            raise ValueError(f"families must hold FilterFamily objects, got {type(fam).__name__}")
    pred = np.concatenate([np.asarray(f.speed_kmh, dtype=float) for f in fams])
    if pred.size == 0:
        raise ValueError("families hold no filtering velocity")
    eq = np.concatenate([np.full(f.speed_kmh.size, f.equation) for f in fams])
    nn = np.concatenate([np.asarray(f.n) for f in fams])
    ff = np.concatenate([np.full(f.speed_kmh.size, f.f_hz) for f in fams])
    out = []
    for s in sp:
        j = int(np.argmin(np.abs(pred - s)))
        out.append(FilterMatch(float(s), float(pred[j]), int(eq[j]), int(nn[j]), float(ff[j]), float(s - pred[j])))
    return tuple(out)


@dataclass(frozen=True)
class PeakDip:
    """The two highest peaks of a sampled curve in a window and the lowest sample between them.

    Attributes
    ----------
    x_peaks : tuple of float
        Positions of the two peaks, in increasing ``x``.
    y_peaks : tuple of float
        Their values.
    x_dip : float
        Position of the lowest sample between them.
    ratio : float
        Its value over the lower of the two peaks (1 would be no dip at all).

    Examples
    --------
    >>> d = dip_between_peaks([0, 1, 2, 3, 4, 5, 6], [1, 4, 2, 1, 3, 2, 1], -1, 7)
    >>> d.x_peaks, d.y_peaks, d.x_dip
    ((1.0, 4.0), (4.0, 3.0), 3.0)
    >>> round(d.ratio, 4)  # the dip over the lower peak, 1 / 3
    0.3333
    """

    x_peaks: tuple[float, float]
    y_peaks: tuple[float, float]
    x_dip: float
    ratio: float


def dip_between_peaks(x: ArrayLike, y: ArrayLike, lo: float, hi: float) -> PeakDip | None:
    """How deep a sampled curve falls between its two highest local maxima inside ``lo < x < hi``.

    Used on an acceleration PSD to tell a deep filtering notch between the
    bounce and the pitch peak from a shallow saddle.

    Parameters
    ----------
    x, y : array_like, shape (n,)
        Samples, ``x`` strictly increasing, all finite, ``y > 0``.
    lo, hi : float
        The open window searched, ``lo < hi``.

    Returns
    -------
    PeakDip or None
        ``None`` if the window holds fewer than two strict local maxima (there
        is no pair of peaks to compare).

    Raises
    ------
    ValueError
        If the arrays are not one-dimensional of equal length, not finite,
        ``x`` is not increasing, ``y`` is not positive, or ``lo >= hi``.

    Examples
    --------
    >>> x = np.linspace(0.0, 3.0, 301)
    >>> y = 1.5 + np.cos(2 * np.pi * x)  # maxima at x = 1 and 2, minimum 0.5 at x = 1.5
    >>> d = dip_between_peaks(x, y, 0.5, 2.5)
    >>> round(d.x_dip, 3), round(d.ratio, 3)
    (1.5, 0.2)
    """
    xa, ya = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if xa.ndim != 1 or ya.ndim != 1 or xa.size != ya.size:
        raise ValueError(f"x and y must be one-dimensional of equal length, got shapes {xa.shape} and {ya.shape}")
    if not (np.all(np.isfinite(xa)) and np.all(np.isfinite(ya))):
        raise ValueError("x and y must be finite")
    if np.any(np.diff(xa) <= 0):
        raise ValueError("x must be strictly increasing")
    if np.any(ya <= 0):
        raise ValueError("y must be > 0")
    if not float(lo) < float(hi):
        raise ValueError(f"the window must have lo < hi, got ({lo!r}, {hi!r})")
    inside = (xa > lo) & (xa < hi)
    xw, yw = xa[inside], ya[inside]
    peaks, _ = find_peaks(yw)
    if peaks.size < 2:
        return None
    two = np.sort(peaks[np.argsort(yw[peaks])[-2:]])
    dip = two[0] + int(np.argmin(yw[two[0] : two[1] + 1]))
    return PeakDip(
        x_peaks=(float(xw[two[0]]), float(xw[two[1]])),
        y_peaks=(float(yw[two[0]]), float(yw[two[1]])),
        x_dip=float(xw[dip]),
        ratio=float(yw[dip] / yw[two].min()),
    )
