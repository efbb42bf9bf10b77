"""The partial ride comfort index N_MVZ of EN 12299 (paper eqs. 26–27) and the comfort classes of Table 2.

The acceleration PSD at each point is weighted with ``W_ab`` of EN 12299
(:mod:`railride.weighting`) and integrated over the point's band.

Under the paper's Gaussian hypothesis the 95 % quantile of the weighted rms is
``Phi⁻¹(0.95) ≈ 1.645`` times it, and ``N_MVZ = 6 a_95`` (eqs. 26–27).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.stats import norm

from railride._checks import band, positive_scalar
from railride.model import system_matrices
from railride.response import POINTS, PointTransfer, acceleration_psd, band_weights, point_transfer
from railride.vehicle import Vehicle
from railride.weighting import EN12299_WB, WeightingConstants, weighting_gain

__all__ = [
    "DEFAULT_BANDS_HZ",
    "MAX_DF_HZ",
    "comfort_grid",
    "ComfortIndex",
    "comfort_index",
    "COMFORT_SCALE",
    "comfort_category",
]


DEFAULT_BANDS_HZ = {"C": (0.5, 10.0), "B1": (0.5, 20.0), "B2": (0.5, 20.0)}
"""Integration bands of eqs. (26)–(27): 0.5–10 Hz at the centre, 0.5–20 Hz above the bogies."""

MAX_DF_HZ = 0.1
"""Coarsest frequency spacing accepted for N_MVZ [Hz]: coarser grids miss the resonance peaks and the
filtering notches (on a 0.5 Hz grid the index is off by several per cent)."""


def _checked_bands(bands_hz: object) -> dict[str, tuple[float, float]]:
    if not isinstance(bands_hz, dict) or set(bands_hz) != set(POINTS):
        got = sorted(bands_hz) if isinstance(bands_hz, dict) else bands_hz
        raise ValueError(f"bands_hz must give a band for each of {POINTS}, got {got!r}")
    out = {}
    for name, edges in bands_hz.items():
        if not isinstance(edges, (tuple, list)) or len(edges) != 2:
            raise ValueError(f"band of {name} must be a pair (lower, upper) in Hz, got {edges!r}")
        out[name] = band(name, *edges)
    return out


def comfort_grid(
    bands_hz: dict[str, tuple[float, float]] = DEFAULT_BANDS_HZ, df_hz: float = 0.04
) -> NDArray[np.float64]:
    """Frequency grid spanning all bands, with every band edge a node and spacing at most ``df_hz``.

    Between consecutive band edges the grid is uniform, so the trapezoid rule
    of :func:`comfort_index` integrates each band exactly to its edges.

    Parameters
    ----------
    bands_hz : dict
        ``{"C": (lo, hi), "B1": (lo, hi), "B2": (lo, hi)}`` [Hz], ``0 < lo < hi``.
    df_hz : float
        Largest spacing [Hz], > 0 and at most :data:`MAX_DF_HZ`.

    Returns
    -------
    ndarray
        Strictly increasing frequencies [Hz].

    Raises
    ------
    ValueError
        If ``df_hz`` is not a single finite number > 0 or exceeds :data:`MAX_DF_HZ`,
        or ``bands_hz`` does not give a valid band for exactly the points C, B1, B2.

    Examples
    --------
    >>> f = comfort_grid()
    >>> float(f[0]), float(f[-1]), f.size, bool(10.0 in f)
    (0.5, 20.0, 489, True)
    """
    step = positive_scalar("df_hz", df_hz, "Hz")
    if step > MAX_DF_HZ:
        raise ValueError(f"df_hz must be at most {MAX_DF_HZ} Hz to resolve the response, got {step!r}")
    edges = sorted({e for lo, hi in _checked_bands(bands_hz).values() for e in (lo, hi)})
    pieces = []
    for lo, hi in zip(edges[:-1], edges[1:], strict=True):
        pieces.append(np.linspace(lo, hi, int(np.ceil((hi - lo) / step - 1e-9)) + 1))
    return np.unique(np.concatenate(pieces))


@dataclass(frozen=True)
class ComfortIndex:
    """Partial comfort index N_MVZ at the three carbody points, for one speed or an array of speeds.

    Attributes
    ----------
    speed_kmh : float or ndarray
        Running speed(s) [km/h], as given.
    C, B1, B2 : float or ndarray
        N_MVZ at the carbody centre and above the front and rear bogies
        (eqs. 26–27); arrays of the speed's shape for several speeds.
    track : str
        Track quality.

    Examples
    --------
    >>> import railride as rr
    >>> ci = rr.comfort_index(rr.PAPER_VEHICLE, 250.0)
    >>> round(ci.C, 2), round(ci.B1, 2), round(ci.B2, 2), ci.track
    (1.92, 1.86, 2.02, 'low')
    """

    speed_kmh: float | NDArray[np.float64]
    C: float | NDArray[np.float64]
    B1: float | NDArray[np.float64]
    B2: float | NDArray[np.float64]
    track: str = field(default="low")

    def as_dict(self) -> dict[str, float | list[float]]:
        """``{"C": …, "B1": …, "B2": …}`` with plain Python numbers (for JSON).

        Returns
        -------
        dict of str to float or list of float
            A float per point for one speed, a (nested) list for an array of speeds.

        Examples
        --------
        >>> import railride as rr
        >>> ci = rr.comfort_index(rr.PAPER_VEHICLE, [200.0, 300.0])
        >>> {k: [round(x, 2) for x in v] for k, v in ci.as_dict().items()}
        {'C': [0.84, 1.93], 'B1': [1.4, 1.94], 'B2': [1.46, 2.44]}
        """
        return {k: np.asarray(getattr(self, k)).tolist() for k in POINTS}


def comfort_index(
    model: Vehicle | PointTransfer,
    speed_kmh: ArrayLike,
    track: str = "low",
    *,
    bands_hz: dict[str, tuple[float, float]] = DEFAULT_BANDS_HZ,
    df_hz: float = 0.04,
    weighting: WeightingConstants = EN12299_WB,
) -> ComfortIndex:
    """Partial ride comfort index ``N_MVZ`` at C, B1, B2 (eqs. 26–27).

    ``N_MVZ = 6 Phi⁻¹(0.95) sqrt((1/pi) ∫ G_k(omega) |H_ab(omega)|² d omega)``
    over each point's band (trapezoid rule on the grid).

    Parameters
    ----------
    model : Vehicle or PointTransfer
        A vehicle (its transfer is solved on :func:`comfort_grid`), or a
        transfer already solved, reused across calls for cheap sweeps.
    speed_kmh : float or array
        Running speed(s) [km/h], > 0.
    track : {"low", "high"}
        Track quality (eq. 2).
    bands_hz : dict
        Band per point [Hz]; defaults to 0.5–10 Hz at C, 0.5–20 Hz at B1/B2.
    df_hz : float
        Grid spacing when ``model`` is a vehicle.
    weighting : WeightingConstants
        Constants of ``W_ab``.

    Returns
    -------
    ComfortIndex
        N_MVZ at C, B1 and B2; floats for one speed, arrays of the speed's shape otherwise.

    Raises
    ------
    ValueError
        If ``bands_hz`` is not a valid band for each of C, B1, B2; ``weighting``
        is not a :class:`~railride.WeightingConstants`; ``model`` is neither a
        vehicle nor a transfer; the vehicle has no damping at all (unbounded
        response); the grid (``df_hz`` or the transfer's) is coarser than
        :data:`MAX_DF_HZ` or does not hold the band edges; for an unknown
        ``track`` or a speed that is not finite and > 0.

    Examples
    --------
    >>> import railride as rr
    >>> ci = comfort_index(rr.PAPER_VEHICLE, 250.0, "low")
    >>> print(f"C {ci.C:.2f}, B1 {ci.B1:.2f}, B2 {ci.B2:.2f}")
    C 1.92, B1 1.86, B2 2.02

    A transfer solved once serves many speeds:

    >>> t = rr.point_transfer(rr.PAPER_VEHICLE, comfort_grid())
    >>> comfort_index(t, [200.0, 300.0]).C.round(2)
    array([0.84, 1.93])
    """
    bands_hz = _checked_bands(bands_hz)
    if not isinstance(weighting, WeightingConstants):
        raise ValueError(f"weighting must be a WeightingConstants, got {type(weighting).__name__}")
    if isinstance(model, Vehicle):
        if not np.any(system_matrices(model).C):
            raise ValueError("the vehicle has no damping at all: its resonant response, and N_MVZ, are unbounded")
        model = point_transfer(model, comfort_grid(bands_hz, df_hz))
    elif not isinstance(model, PointTransfer):
        raise ValueError(f"model must be a Vehicle or a PointTransfer, got {type(model).__name__}")
    f = model.f_hz
    if np.diff(f).max(initial=0.0) > MAX_DF_HZ + 1e-12:
        raise ValueError(f"the transfer's frequency grid is coarser than {MAX_DF_HZ} Hz; solve it on comfort_grid()")
    weights = np.stack([band_weights(f, *bands_hz[k]) for k in POINTS])  # (3, n_f)
    weights *= weighting_gain(f, "ab", weighting) ** 2
    psd = acceleration_psd(model, speed_kmh, track)  # (..., 3, n_f)
    n_mv = 6 * norm.ppf(0.95) * np.sqrt(np.einsum("...kf,kf->...k", psd, weights) / np.pi)
    speed = np.asarray(speed_kmh, dtype=float)
    values = {k: (float(n_mv[..., i]) if n_mv.ndim == 1 else n_mv[..., i]) for i, k in enumerate(POINTS)}
    return ComfortIndex(speed_kmh=float(speed) if speed.ndim == 0 else speed, track=track, **values)


COMFORT_SCALE = (
    (1.0, "very comfortable"),
    (2.0, "comfortable"),
    (4.0, "medium"),
    (5.0, "uncomfortable"),
    (np.inf, "very uncomfortable"),
)
"""Table 2: upper bound (exclusive) of N_MV for each comfort class."""


def comfort_category(n_mv: float) -> str:
    """Comfort class of Table 2 for an index value (see :data:`COMFORT_SCALE`).

    Parameters
    ----------
    n_mv : float
        A comfort index N_MV (or N_MVZ), finite and >= 0.

    Returns
    -------
    str
        The class; a value on a bound belongs to the class above it.

    Raises
    ------
    ValueError
        If ``n_mv`` is negative or not finite.

    Examples
    --------
    >>> comfort_category(0.8), comfort_category(1.92), comfort_category(2.0)
    ('very comfortable', 'comfortable', 'medium')
    """
    value = float(n_mv)
    if not np.isfinite(value) or value < 0:
        raise ValueError(f"comfort index must be finite and >= 0, got {n_mv!r}")
    return next(label for bound, label in COMFORT_SCALE if value < bound)
