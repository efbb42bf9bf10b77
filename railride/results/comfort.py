"""The data of the comfort chapter: Figs. 2–3, the weighted PSD, the convergence of the grid, the bands of W_ab and
the 95th percentile of the 5-s rms."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from railride import formatting
from railride._checks import band, frequency_scalar, positive_scalar, speed_kmh
from railride.comfort import (
    DEFAULT_BANDS_HZ,
    ComfortIndex,
    comfort_grid,
    comfort_index,
    index_on_grid,
)
from railride.paper import threshold
from railride.response import POINTS, acceleration_psd, accepted_vehicle, band_weights, point_transfer
from railride.vehicle import Vehicle, checked_vehicle
from railride.weighting import (
    EN12299_WB,
    SENSITIVE_BAND_HZ,
    GainPeak,
    WeightingConstants,
    gain_peak,
    weighting_gain,
)

FIG2_RANGE_HZ = (0.1, 400.0)
"""The frequencies of the paper's Figs. 2–3 [Hz]."""


def check_weighting(weighting: object) -> None:
    if not isinstance(weighting, WeightingConstants):
        raise TypeError(f"weighting must be a WeightingConstants, got {type(weighting).__name__}")


def _plot_grid(n_points: int) -> NDArray[np.float64]:
    if isinstance(n_points, bool) or not isinstance(n_points, (int, np.integer)) or n_points < 2:
        raise ValueError(f"n_points must be an integer >= 2, got {n_points!r}")
    return np.geomspace(*FIG2_RANGE_HZ, int(n_points))


@dataclass(frozen=True)
class Fig02Data:
    """Gains of the band limitation ``W_a`` and the weighting ``W_b`` (Fig. 2).

    Attributes
    ----------
    f_hz : ndarray, shape (n,)
        Frequencies [Hz], logarithmically spaced over 0.1–400 Hz.
    gain_a, gain_b : ndarray, shape (n,)
        ``|W_a(i 2π f)|`` and ``|W_b(i 2π f)|``.
    weighting : WeightingConstants
        The constants (their corner frequencies are marked on the figure).
    """

    f_hz: NDArray[np.float64]
    gain_a: NDArray[np.float64]
    gain_b: NDArray[np.float64]
    weighting: WeightingConstants

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """``f_hz, gain_Wa, gain_Wb`` (dimensionless gains).

        Returns
        -------
        dict of str to ndarray
            Three columns of ``n`` values.
        """
        return {"f_hz": self.f_hz, "gain_Wa": self.gain_a, "gain_Wb": self.gain_b}


def fig02_data(vehicle: Vehicle, *, weighting: WeightingConstants = EN12299_WB, n_points: int = 800) -> Fig02Data:
    """The data of Fig. 2: the gains of ``W_a`` (eq. 20) and ``W_b`` (eq. 21) over 0.1–400 Hz.

    Parameters
    ----------
    vehicle : Vehicle
        Not used: the weighting does not depend on the vehicle. Taken for the
        uniform ``figNN_data(vehicle)`` signature of the paper's figures.
    weighting : WeightingConstants
        Constants of the filters (EN 12299 by default).
    n_points : int
        Number of frequencies, >= 2.

    Returns
    -------
    Fig02Data

    Raises
    ------
    TypeError
        If ``vehicle`` or ``weighting`` has the wrong type.
    ValueError
        If ``n_points`` is not an integer >= 2.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.results import fig02_data
    >>> d = fig02_data(rr.PAPER_VEHICLE)
    >>> round(float(d.gain_b[0]), 3)  # W_b starts at its static gain K
    0.4
    """
    checked_vehicle("vehicle", vehicle)
    check_weighting(weighting)
    f = _plot_grid(n_points)
    return Fig02Data(f, weighting_gain(f, "a", weighting), weighting_gain(f, "b", weighting), weighting)


@dataclass(frozen=True)
class Fig03Data:
    """Gain of the vertical comfort weighting ``W_ab = W_a W_b`` (Fig. 3) and where it peaks.

    Attributes
    ----------
    f_hz : ndarray, shape (n,)
        Frequencies [Hz], logarithmically spaced over 0.1–400 Hz.
    gain_ab : ndarray, shape (n,)
        ``|W_ab(i 2π f)|``.
    peak : GainPeak
        The maximum gain and the band of high gain, within a level of the maximum (ours by default,
        :func:`sensitive_level_db`; :func:`railride.weighting.gain_peak`).
    weighting : WeightingConstants
    """

    f_hz: NDArray[np.float64]
    gain_ab: NDArray[np.float64]
    peak: GainPeak
    weighting: WeightingConstants

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """``f_hz, gain_Wab`` (dimensionless gain).

        Returns
        -------
        dict of str to ndarray
            Two columns of ``n`` values.
        """
        return {"f_hz": self.f_hz, "gain_Wab": self.gain_ab}


def fig03_data(
    vehicle: Vehicle,
    *,
    weighting: WeightingConstants = EN12299_WB,
    level_db: float | None = None,
    n_points: int = 800,
) -> Fig03Data:
    """The data of Fig. 3: the gain of ``W_ab`` (eq. 19) over 0.1–400 Hz, its maximum and its band of high gain.

    Parameters
    ----------
    vehicle : Vehicle
        Not used: the weighting does not depend on the vehicle. Taken for the
        uniform ``figNN_data(vehicle)`` signature of the paper's figures.
    weighting : WeightingConstants
        Constants of the filters (EN 12299 by default).
    level_db : float, optional
        How far below its maximum the gain of the shaded band may lie [dB], > 0; ours by default
        (:func:`sensitive_level_db`, the threshold the claim ``wab-sensitive-band`` is judged with).
    n_points : int
        Number of frequencies, >= 2.

    Returns
    -------
    Fig03Data

    Raises
    ------
    TypeError
        If ``vehicle`` or ``weighting`` has the wrong type.
    ValueError
        If ``n_points`` or ``level_db`` is out of range (see :func:`railride.weighting.gain_peak`).

    Examples
    --------
    >>> import railride as rr
    >>> from railride.results import fig03_data
    >>> d = fig03_data(rr.PAPER_VEHICLE)
    >>> round(d.peak.f_peak_hz, 1)
    8.4
    """
    checked_vehicle("vehicle", vehicle)
    check_weighting(weighting)
    f = _plot_grid(n_points)
    level = sensitive_level_db() if level_db is None else level_db
    peak = gain_peak("ab", weighting, fraction=level_share(level), f_range_hz=FIG2_RANGE_HZ)
    return Fig03Data(f, weighting_gain(f, "ab", weighting), peak, weighting)


def default_grid_spacing() -> float:
    """The spacing of the default N_MVZ grid, :func:`railride.comfort_grid` called with no argument [Hz].

    Read from the grid itself (its largest step, to six significant digits), so it follows the library.

    Returns
    -------
    float
        The largest step of ``comfort_grid()`` [Hz].
    """
    return float(f"{float(np.diff(comfort_grid()).max()):.6g}")


@dataclass(frozen=True)
class GridConvergence:
    """N_MVZ at C, B1, B2 computed on uniform grids of decreasing spacing, and on the grid built for the vehicle.

    The uniform grids are deliberately not refined for the vehicle (the coarsest
    may not resolve its resonances): how far they are from converged is what the
    study measures. The last result is :func:`railride.comfort_index`'s own, on
    ``comfort_grid(vehicle=vehicle, speed_kmh=speeds)``.

    Attributes
    ----------
    df_hz : ndarray, shape (n,)
        Spacings of the uniform grids [Hz], decreasing.
    speeds_kmh : ndarray, shape (m,)
        Speeds [km/h].
    track : str
    n_mv : ndarray, shape (n, m, 3)
        N_MVZ for each spacing, speed and point (points in the order of :data:`railride.POINTS`).
    nodes : ndarray of int, shape (n,)
        Nodes of each uniform grid.
    vehicle_n_mv : ndarray, shape (m, 3)
        N_MVZ of :func:`railride.comfort_index` on the grid built for the vehicle.
    vehicle_nodes : int
        Nodes of that grid.
    """

    df_hz: NDArray[np.float64]
    speeds_kmh: NDArray[np.float64]
    track: str
    n_mv: NDArray[np.float64]
    nodes: NDArray[np.int_]
    vehicle_n_mv: NDArray[np.float64]
    vehicle_nodes: int

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """``df_hz`` and one column ``N_MV_<point>_<speed>kmh`` per speed and point.

        Returns
        -------
        dict of str to ndarray
            ``1 + 3 m`` columns, each with one value per spacing.
        """
        out = {"df_hz": self.df_hz}
        for j, s in enumerate(self.speeds_kmh):
            for k, p in enumerate(POINTS):
                out[f"N_MV_{p}_{s:g}kmh"] = self.n_mv[:, j, k]
        return out

    def max_change_pct(self) -> NDArray[np.float64]:
        """Largest relative change (%) of any index from each spacing to the next finer one, shape (n − 1,).

        Returns
        -------
        ndarray, shape (n − 1,)
            Per cent, over all speeds and points.
        """
        return 100 * np.abs(self.n_mv[:-1] / self.n_mv[1:] - 1).max(axis=(1, 2))

    def vehicle_change_pct(self) -> float:
        """Largest relative difference (%) of the vehicle's own grid from the finest uniform grid.

        Returns
        -------
        float
            Per cent, over all speeds and points.
        """
        return float(100 * np.abs(self.vehicle_n_mv / self.n_mv[-1] - 1).max())

    def table_columns(self) -> dict[str, list[str]]:
        """The study as a table for the book: one row per grid, its nodes and how much its indices move.

        Returns
        -------
        dict of str to list of str
            ``grid``, ``nodes``, the largest change (%) when the grid is halved (the
            next row), and the largest difference (%) from the finest uniform grid;
            formatted (3 significant digits), "—" where a row has no such value.
        """
        finest = 100 * np.abs(self.n_mv / self.n_mv[-1] - 1).max(axis=(1, 2))
        halving = [formatting.sig(x, 3) for x in self.max_change_pct()]
        return {
            "grid": [f"uniform, {formatting.sig(d, 3)} Hz" for d in self.df_hz] + ["built for the vehicle"],
            "nodes": [str(int(n)) for n in self.nodes] + [str(self.vehicle_nodes)],
            "largest change when halved (%)": [*halving, "—", "—"],
            "largest difference from the finest uniform grid (%)": [
                *(formatting.sig(x, 3) for x in finest[:-1]),
                "—",
                formatting.sig(self.vehicle_change_pct(), 3),
            ],
        }


def grid_convergence(
    vehicle: Vehicle,
    speeds_kmh: ArrayLike = (20.0, 250.0),
    track: str = "low",
    *,
    spacings_hz: ArrayLike | None = None,
) -> GridConvergence:
    """N_MVZ (eqs. 26–27) on the grid :func:`railride.comfort_grid` of each spacing, to show it is converged.

    For each spacing the transfer is solved on the uniform ``comfort_grid(df_hz=spacing)``,
    deliberately not built for the vehicle, and integrated there by the trapezoid
    rule of :func:`railride.comfort_index` on that grid and nothing else: without
    the accuracy checks of :func:`railride.comfort_index`, which would refuse the
    coarsest grids (that accuracy is what this table measures). The vehicle is
    then solved by :func:`railride.comfort_index` itself, on the grid built for it
    (``comfort_grid(vehicle=vehicle, speed_kmh=speeds_kmh)``), to compare.

    Parameters
    ----------
    vehicle : Vehicle
    speeds_kmh : array_like
        Speeds [km/h].
    track : {"low", "high"}
    spacings_hz : array_like or None
        Grid spacings [Hz], each at most :data:`railride.comfort.MAX_DF_HZ`; ``None``:
        twice the default spacing (:func:`default_grid_spacing`), the default, its half and its quarter.

    Returns
    -------
    GridConvergence
        Spacings sorted from the coarsest to the finest.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.
    ValueError
        For fewer than two spacings, or inputs :func:`railride.comfort_grid` or
        :func:`railride.comfort_index` refuse.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.results import grid_convergence
    >>> g = grid_convergence(rr.PAPER_VEHICLE, [250.0], spacings_hz=[0.08, 0.04])
    >>> bool(g.max_change_pct()[0] < 0.1)
    True
    """
    accepted_vehicle(vehicle)  # the study is of a vehicle the comfort index accepts, refused in its words
    d = default_grid_spacing()
    spacings = np.array([2 * d, d, d / 2, d / 4] if spacings_hz is None else spacings_hz, dtype=float).ravel()
    if spacings.size < 2:
        raise ValueError("spacings_hz must hold at least two spacings to compare")
    spacings = np.sort(spacings)[::-1]
    speeds = np.atleast_1d(speed_kmh(speeds_kmh)).ravel()
    rows, nodes = [], []
    for df in spacings:
        ci = index_on_grid(point_transfer(vehicle, comfort_grid(df_hz=float(df))), speeds, track)
        rows.append(np.stack([np.atleast_1d(getattr(ci, p)) for p in POINTS], axis=-1))
        nodes.append(comfort_grid(df_hz=float(df)).size)
    own = comfort_index(vehicle, speeds, track)
    own_n_mv = np.stack([np.atleast_1d(getattr(own, p)) for p in POINTS], axis=-1)
    own_nodes = comfort_grid(vehicle=vehicle, speed_kmh=speeds).size
    return GridConvergence(spacings, speeds, track, np.array(rows), np.array(nodes), own_n_mv, int(own_nodes))


@dataclass(frozen=True)
class WeightedPsdData:
    """The integrands of eqs. (26)–(27): the acceleration PSD at C, B1, B2, unweighted and weighted.

    Attributes
    ----------
    f_hz : ndarray, shape (n,)
        The frequency grid of :func:`railride.comfort_grid` [Hz].
    psd : ndarray, shape (3, n)
        Vertical acceleration PSD (eqs. 22–23) [(m/s²)²/(rad/s)], paper's convention.
    gain2 : ndarray, shape (n,)
        ``|W_ab|²``.
    in_band : ndarray of bool, shape (3, n)
        Whether each frequency lies in the point's integration band.
    speed_kmh : float
    track : str
    """

    f_hz: NDArray[np.float64]
    psd: NDArray[np.float64]
    gain2: NDArray[np.float64]
    in_band: NDArray[np.bool_]
    speed_kmh: float
    track: str

    @property
    def weighted(self) -> NDArray[np.float64]:
        """``psd · |W_ab|²``, shape (3, n), over the whole grid."""
        return self.psd * self.gain2

    def columns(self) -> dict[str, NDArray]:
        """``f_hz``, and per point ``psd_<p>_m2s4_per_rads``, ``weighted_psd_<p>_m2s4_per_rads``, ``in_band_<p>``.

        Returns
        -------
        dict of str to ndarray
            Ten columns of ``n`` values; ``in_band_<p>`` is 0 or 1.
        """
        out: dict[str, NDArray] = {"f_hz": self.f_hz}
        for k, p in enumerate(POINTS):
            out[f"psd_{p}_m2s4_per_rads"] = self.psd[k]
            out[f"weighted_psd_{p}_m2s4_per_rads"] = self.weighted[k]
            out[f"in_band_{p}"] = self.in_band[k].astype(int)
        return out


def weighted_psd_data(
    vehicle: Vehicle,
    *,
    speed_kmh: float = 250.0,
    track: str = "low",
    weighting: WeightingConstants = EN12299_WB,
    bands_hz: dict[str, tuple[float, float]] = DEFAULT_BANDS_HZ,
) -> WeightedPsdData:
    """The acceleration PSD of the carbody points with and without the weighting ``|W_ab|²``, at one speed.

    ``N_MVZ = 6 Φ⁻¹(0.95) sqrt((1/π) ∫_band weighted dω)`` (eqs. 26–27).

    Parameters
    ----------
    vehicle : Vehicle
    speed_kmh : float
        Running speed [km/h].
    track : {"low", "high"}
    weighting : WeightingConstants
    bands_hz : dict
        Integration band per point [Hz].

    Returns
    -------
    WeightedPsdData

    Raises
    ------
    TypeError
        If ``vehicle`` or ``weighting`` has the wrong type.
    ValueError
        If the speed is not a single number > 0, or for inputs :func:`railride.comfort_grid` refuses.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.results import weighted_psd_data
    >>> d = weighted_psd_data(rr.PAPER_VEHICLE)
    >>> d.psd.shape == (3, d.f_hz.size)
    True
    """
    checked_vehicle("vehicle", vehicle)
    check_weighting(weighting)
    if np.ndim(speed_kmh) != 0:
        raise ValueError(f"speed_kmh must be a single speed, got {speed_kmh!r}")
    f = comfort_grid(bands_hz, vehicle=vehicle, speed_kmh=speed_kmh, weighting=weighting)  # the grid N_MVZ uses
    psd = acceleration_psd(point_transfer(vehicle, f), speed_kmh, track)
    in_band = np.stack([band_weights(f, *bands_hz[p]) > 0 for p in POINTS])
    return WeightedPsdData(f, psd, weighting_gain(f, "ab", weighting) ** 2, in_band, float(speed_kmh), track)


THIRD_OCTAVE = 2 ** (1 / 3)
"""The ratio of a third-octave, the step at which EN 12299 and ISO 2631-1 tabulate their weightings."""


PRINTED_CONSTANTS = {
    "f1": 0.4,
    "f2": 100.0,
    "q1": 0.71,
    "f3": 16.0,
    "f4": 16.0,
    "f5": 2.5,
    "f6": 4.0,
    "q2": 0.63,
    "q4": 0.8,
    "k": 0.4,
}
"""The constants the paper prints under eqs. (20) and (21), typed from its text, by
:class:`~railride.weighting.WeightingConstants` field (frequencies in Hz)."""


USED_CONSTANTS = {20: ("f1", "q1", "f2", "q2"), 21: ("f3", "f4", "q2", "f5", "q3", "f6", "q4", "k")}
"""The constants each of eqs. (20) and (21) uses as printed (eq. 20 with ``Q_2`` in its low-pass factor)."""


GAUSSIAN_SPEED_KMH = 250.0
"""The speed at which the Gaussian shortcut is judged: the paper quotes its indices there [km/h]."""


def printed_weighting() -> WeightingConstants:
    """The weighting of eqs. (20)–(21) as printed: the printed constants, ``Q_2`` in the low-pass of ``W_a``.

    ``Q_3``, which eq. (21) uses but the paper does not give, is the standard's.

    Returns
    -------
    WeightingConstants

    Examples
    --------
    >>> from railride.results import printed_weighting
    >>> printed_weighting().lowpass_q, printed_weighting().q3
    (0.63, 0.8)
    """
    return WeightingConstants(**PRINTED_CONSTANTS, q_lowpass=PRINTED_CONSTANTS["q2"])


# -- the band of high gain of W_ab and the paper's 4-16 Hz ----------------------------------------------------------

SENSITIVE_LEVEL = "sensitive-band-level"
"""The threshold of ours (``data/claims/thresholds.toml``) that says how far below its maximum the gain of ``W_ab``
still counts as high [dB]: the paper names no level for its "higher sensitivity"."""


def sensitive_level_db() -> float:
    """The level below the maximum gain of ``W_ab`` within which its gain counts as high: ours, :data:`SENSITIVE_LEVEL`
    [dB]."""
    return threshold(SENSITIVE_LEVEL).value


def level_share(level_db: float) -> float:
    """The share of the maximum gain ``level_db`` decibels below it, ``10^(-level_db / 20)``; a ``TypeError`` or
    ``ValueError`` for a level that is not one finite number > 0."""
    return 10.0 ** (-positive_scalar("level_db", level_db, "dB") / 20.0)


def _db(share: float) -> float:
    return 20.0 * math.log10(share)


@dataclass(frozen=True)
class SensitiveBand:
    """Where the gain of ``W_ab`` stays within a level of its maximum, set against the paper's 4–16 Hz.

    The paper reads Fig. 3 as the weighting taking "into account the higher sensitivity of the human body to
    vertical vibrations within the frequency interval of 4 Hz and 16 Hz". Two readings of it are judged here:
    :attr:`inside` (4–16 Hz lies inside the band of high gain, the maximum among it) and :attr:`edges_near` (the
    band *is* 4–16 Hz: each edge within a third-octave, :data:`THIRD_OCTAVE`, of 4 and 16 Hz).

    Attributes
    ----------
    level_db : float
        How far below the maximum the gain still counts as high [dB].
    peak : GainPeak
        The maximum and the band within ``level_db`` of it (:func:`railride.weighting.gain_peak`).
    lowest_db : float
        The lowest gain within 4–16 Hz relative to the maximum [dB] (negative).
    lowest_hz : float
        Where it lies [Hz].
    weighting : WeightingConstants
    """

    level_db: float
    peak: GainPeak
    lowest_db: float
    lowest_hz: float
    weighting: WeightingConstants

    @property
    def band_hz(self) -> tuple[float, float]:
        """The band of high gain [Hz]."""
        return self.peak.band_hz

    @property
    def inside(self) -> bool:
        """The first reading: every frequency of 4–16 Hz within ``level_db`` of the maximum, the maximum among them."""
        lo, hi = SENSITIVE_BAND_HZ
        return bool(-self.lowest_db <= self.level_db and lo <= self.peak.f_peak_hz <= hi)

    @property
    def edge_ratios(self) -> tuple[float, float]:
        """How far each edge of the band lies from 4 and from 16 Hz, as a ratio of frequencies >= 1."""
        (lo, hi), (a, b) = SENSITIVE_BAND_HZ, self.band_hz
        return max(a / lo, lo / a), max(b / hi, hi / b)

    @property
    def edges_near(self) -> bool:
        """The second reading: each edge of the band within a third-octave of 4 and of 16 Hz."""
        return max(self.edge_ratios) <= THIRD_OCTAVE


def sensitive_band(level_db: float | None = None, weighting: WeightingConstants = EN12299_WB) -> SensitiveBand:
    """The band of high gain of ``W_ab`` at a level below its maximum, and the two readings of the paper's 4–16 Hz.

    Parameters
    ----------
    level_db : float, optional
        Decibels below the maximum, > 0; by default ours (:func:`sensitive_level_db`).
    weighting : WeightingConstants
        The constants of ``W_ab`` (EN 12299 by default; :func:`printed_weighting` for eq. (20) as printed).

    Returns
    -------
    SensitiveBand

    Raises
    ------
    TypeError
        If ``weighting`` is not a WeightingConstants.
    ValueError
        For a level that is not a number > 0, or one whose band is not inside 0.1–400 Hz.

    """
    check_weighting(weighting)
    level = sensitive_level_db() if level_db is None else positive_scalar("level_db", level_db, "dB")
    peak = gain_peak("ab", weighting, fraction=level_share(level), f_range_hz=FIG2_RANGE_HZ)
    f = np.geomspace(*SENSITIVE_BAND_HZ, 801)
    share = weighting_gain(f, "ab", weighting) / peak.gain
    i = int(np.argmin(share))
    return SensitiveBand(float(level), peak, _db(float(share[i])), float(f[i]), weighting)


def band_readings(
    levels_db: tuple[float, ...] | None = None, weighting: WeightingConstants = EN12299_WB
) -> tuple[SensitiveBand, ...]:
    """:func:`sensitive_band` at several levels: how the two readings of the paper's 4–16 Hz move with the level.

    Parameters
    ----------
    levels_db : tuple of float, optional
        Decibels below the maximum; by default the values our threshold is tried at
        (``tried`` of :data:`SENSITIVE_LEVEL`).
    weighting : WeightingConstants

    Returns
    -------
    tuple of SensitiveBand
        One per level, in the order given.

    Raises
    ------
    ValueError
        As :func:`sensitive_band`.

    Examples
    --------
    >>> from railride.results import band_readings
    >>> [(b.level_db, b.inside, b.edges_near) for b in band_readings((1.0, 3.0))]
    [(1.0, False, True), (3.0, True, False)]
    """
    levels = threshold(SENSITIVE_LEVEL).tried if levels_db is None else levels_db
    return tuple(sensitive_band(x, weighting) for x in levels)


@dataclass(frozen=True)
class ReadingLevels:
    """The levels below the maximum gain of ``W_ab`` at which each reading of the paper's 4–16 Hz holds [dB].

    Attributes
    ----------
    inside_from_db : float or None
        The first reading (:attr:`SensitiveBand.inside`) holds at this level and above (``None``: at none).
    edges_db : (float, float) or None
        The second (:attr:`SensitiveBand.edges_near`) holds from the first level up to the second.
    both_db : (float, float) or None
        Where both hold (``None``: at no level).
    weighting : WeightingConstants
    """

    inside_from_db: float | None
    edges_db: tuple[float, float] | None
    both_db: tuple[float, float] | None
    weighting: WeightingConstants


def reading_levels(weighting: WeightingConstants = EN12299_WB) -> ReadingLevels:
    """At which levels each reading of the paper's 4–16 Hz holds, from the gain at 4 and 16 Hz and a third-octave off.

    The gain of ``W_ab`` rises to its maximum and falls after it (checked over 0.1–400 Hz), so the band within a
    level ``L`` of the maximum reaches below a frequency ``f`` under the peak exactly when ``L`` is at least the
    gain's distance from the maximum at ``f`` (in dB), and likewise above it: the readings hold over intervals of
    ``L`` bounded by the gain at 4 and 16 Hz and at a third-octave on either side of them.

    Parameters
    ----------
    weighting : WeightingConstants

    Returns
    -------
    ReadingLevels

    Raises
    ------
    TypeError
        If ``weighting`` is not a WeightingConstants.
    ValueError
        If the gain does not rise to a single maximum and fall after it over 0.1–400 Hz.

    """
    check_weighting(weighting)
    f = np.geomspace(*FIG2_RANGE_HZ, 4001)
    g = weighting_gain(f, "ab", weighting)
    top = int(np.argmax(g))
    if np.any(np.diff(g[: top + 1]) < 0) or np.any(np.diff(g[top:]) > 0):
        raise ValueError("the gain of W_ab does not rise to one maximum and fall after it over 0.1–400 Hz")
    peak = gain_peak("ab", weighting, fraction=0.5, f_range_hz=FIG2_RANGE_HZ)
    (lo, hi), t = SENSITIVE_BAND_HZ, THIRD_OCTAVE

    def below(f_hz: float) -> float:  # how far below the maximum the gain at f_hz lies [dB]
        return -_db(float(weighting_gain(f_hz, "ab", weighting)) / peak.gain)

    inside = max(below(lo), below(hi)) if lo <= peak.f_peak_hz <= hi else None
    e_lo, e_hi = max(below(lo * t), below(hi / t)), min(below(lo / t), below(hi * t))
    edges = (e_lo, e_hi) if e_lo < e_hi else None
    both = None
    if inside is not None and edges is not None and max(inside, edges[0]) < edges[1]:
        both = (max(inside, edges[0]), edges[1])
    return ReadingLevels(inside, edges, both, weighting)


# -- the reference points, the literal reading and the band split (the book's tables) ------------------------------


@dataclass(frozen=True)
class ReferencePoints:
    """Where the reference points C, B1, B2 sit on the carbody and the bending shape there (eqs. 22–23).

    Attributes
    ----------
    x_m : tuple of float
        Positions from the rear end [m]: C at ``L_c/2``, B1 and B2 at the supports ``L_c/2 ± a_c``.
    half_length_m : float
        ``L_c/2`` [m].
    shape : tuple of float
        The free–free bending shape ``X_c(x)`` of eq. (8) at each point (–).
    """

    x_m: tuple[float, float, float]
    half_length_m: float
    shape: tuple[float, float, float]

    @property
    def centre_over_support(self) -> float:
        """``X_c`` at C over ``X_c`` at B1 (= at B2): how the bending is seen at the centre against the supports."""
        return self.shape[0] / self.shape[1]


def reference_points(vehicle: Vehicle) -> ReferencePoints:
    """The reference points of the carbody and the bending shape there (a ``TypeError`` for a non-vehicle)."""
    from railride.beam import mode_shape

    checked_vehicle("vehicle", vehicle)
    half = vehicle.carbody_length / 2
    x = (float(half), *(float(v) for v in vehicle.support_positions))
    return ReferencePoints(x, float(half), tuple(float(mode_shape(vehicle, v)) for v in x))


@dataclass(frozen=True)
class LiteralReading:
    """N_MVZ at C, B1, B2 with EN 12299's weighting and with another reading of it (by default eq. (20) as printed).

    Attributes
    ----------
    standard, literal : ComfortIndex
        The indices with each weighting, at one speed.
    weighting : WeightingConstants
        The other reading.
    """

    standard: ComfortIndex
    literal: ComfortIndex
    weighting: WeightingConstants

    def change(self, point: str) -> float:
        """``literal / standard - 1`` at a point (a fraction)."""
        return float(getattr(self.literal, point)) / float(getattr(self.standard, point)) - 1.0

    @property
    def largest_change(self) -> float:
        """The largest ``|literal / standard - 1|`` over the three points (a fraction)."""
        return max(abs(self.change(p)) for p in POINTS)


def literal_reading(
    vehicle: Vehicle, speed_kmh: float = 250.0, track: str = "low", *, literal: WeightingConstants | None = None
) -> LiteralReading:
    """N_MVZ with the EN 12299 weighting and with eq. (20) read literally (``Q_2`` = 0.63 in the 100 Hz low-pass).

    Parameters
    ----------
    vehicle : Vehicle
    speed_kmh : float
        Running speed [km/h].
    track : {"low", "high"}
    literal : WeightingConstants, optional
        The weighting compared with EN 12299's; by default :func:`printed_weighting`.

    Returns
    -------
    LiteralReading

    Raises
    ------
    TypeError
        If ``vehicle`` or ``literal`` has the wrong type.
    ValueError
        If ``speed_kmh`` is not a single speed (or for the inputs :func:`railride.comfort_index` refuses).

    """
    checked_vehicle("vehicle", vehicle)
    other = printed_weighting() if literal is None else literal
    check_weighting(other)
    if np.ndim(speed_kmh) != 0:
        raise ValueError(f"speed_kmh must be a single speed, got {speed_kmh!r}")
    return LiteralReading(
        comfort_index(vehicle, speed_kmh, track), comfort_index(vehicle, speed_kmh, track, weighting=other), other
    )


RIGID_BODY_MODES = ("carbody bounce", "carbody pitch")
"""The carbody's rigid-body modes, whose combination makes the bogie points differ at low frequency."""


def rigid_body_split_hz(vehicle: Vehicle) -> float:
    """Where to split the band of the bogie points [Hz]: half way, on a log scale, from the higher of the carbody's
    bounce and pitch ``f_r`` to the lowest other mode above it ``f_n`` (``sqrt(f_r f_n)``; ``2 f_r`` if none)."""
    from railride.modal import natural_frequencies

    f = natural_frequencies(checked_vehicle("vehicle", vehicle))
    rigid = max(f[m] for m in RIGID_BODY_MODES)
    above = [x for m, x in f.items() if m not in RIGID_BODY_MODES and x > rigid]
    return float(math.sqrt(rigid * min(above))) if above else 2.0 * rigid


@dataclass(frozen=True)
class BandSplit:
    """N_MVZ² at B1 and B2 over the two parts of their band split at one frequency, and over the whole band.

    Attributes
    ----------
    split_hz : float
        Where the band is split [Hz].
    band_hz : (float, float)
        The band of B1 and B2 [Hz].
    below : tuple of str
        The vehicle's modes below the split (:func:`railride.natural_frequencies`), in rising frequency.
    lower, upper, whole : ComfortIndex
        N_MVZ over each part and over the whole band (the B1, B2 values; C is computed over the same part).
    speed_kmh : float
    track : str
    """

    split_hz: float
    band_hz: tuple[float, float]
    below: tuple[str, ...]
    lower: ComfortIndex
    upper: ComfortIndex
    whole: ComfortIndex
    speed_kmh: float
    track: str

    def excess(self, part: str) -> float:
        """``N_MVZ²`` at B2 minus that at B1 over ``part`` (``"lower"``, ``"upper"`` or ``"whole"``)."""
        index = {"lower": self.lower, "upper": self.upper, "whole": self.whole}[part]
        return float(index.B2) ** 2 - float(index.B1) ** 2


def band_split(
    vehicle: Vehicle,
    speed_kmh: float = 250.0,
    track: str = "low",
    *,
    split_hz: float | None = None,
    band_hz: tuple[float, float] = DEFAULT_BANDS_HZ["B1"],
) -> BandSplit:
    """N_MVZ² at B1 and B2 over the two parts of their band, split at ``split_hz``, and over the whole band.

    ``N_MVZ²`` is an integral over frequency (eq. 27), so the two parts add up to the whole. The three are computed
    on one transfer whose grid has the split as a node (the grid :func:`railride.comfort_index` builds for the
    vehicle at this speed), so they add up to rounding error.

    Parameters
    ----------
    vehicle : Vehicle
    speed_kmh : float
        Running speed [km/h].
    track : {"low", "high"}
    split_hz : float, optional
        Where to split [Hz], strictly inside the band; by default between the carbody's rigid-body modes and the
        next mode (:func:`rigid_body_split_hz`).
    band_hz : tuple of float
        The band of B1 and B2 [Hz] (eq. 27: 0.5–20 Hz).

    Returns
    -------
    BandSplit

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`, or ``band_hz`` not a pair.
    ValueError
        If the split is not strictly inside the band (or for the inputs :func:`railride.comfort_index` refuses).

    """
    from railride.modal import natural_frequencies

    checked_vehicle("vehicle", vehicle)
    if not isinstance(band_hz, (tuple, list)) or len(band_hz) != 2:
        raise TypeError(f"band_hz must be a pair (lower, upper) in Hz, got {band_hz!r}")
    lo, hi = band("band_hz", *band_hz)
    split = rigid_body_split_hz(vehicle) if split_hz is None else frequency_scalar("split_hz", split_hz)
    if not lo < split < hi:
        raise ValueError(f"split_hz must lie strictly inside the band {lo:g}–{hi:g} Hz, got {split!r}")
    if np.ndim(speed_kmh) != 0:
        raise ValueError(f"speed_kmh must be a single speed, got {speed_kmh!r}")
    parts = ((lo, split), (split, hi), (lo, hi))
    # every edge a node, and the grid comfort_index builds for this vehicle at this speed
    grid = comfort_grid({"C": parts[0], "B1": parts[1], "B2": parts[2]}, vehicle=vehicle, speed_kmh=speed_kmh)
    transfer = point_transfer(vehicle, grid)
    rows = [comfort_index(transfer, speed_kmh, track, bands_hz={p: b for p in POINTS}) for b in parts]
    below = tuple(m for m, x in sorted(natural_frequencies(vehicle).items(), key=lambda kv: kv[1]) if x < split)
    return BandSplit(float(split), (lo, hi), below, *rows, float(speed_kmh), track)


# -- the Gaussian hypothesis ------------------------------------------------------------------------------------


def window_quantile_ratio(
    vehicle: Vehicle,
    speed_kmh: float = GAUSSIAN_SPEED_KMH,
    track: str = "low",
    *,
    weighting: WeightingConstants = EN12299_WB,
) -> dict:
    """EN 12299's ``a_95`` over the rms, per point: the 95th percentile of the 5-s rms values divided by the rms.

    For a stationary Gaussian track, predicted from the spectrum alone
    (:func:`railride.standard.window_statistics`: the 5-s mean square as a Gamma
    variable with the mean and variance the spectrum gives), over each point's
    band of eqs. (26)–(27), on the grid :func:`railride.comfort_grid` builds for
    the vehicle at this speed. The paper's shortcut puts it at ``Φ⁻¹(0.95)``.

    Parameters
    ----------
    vehicle : Vehicle
    speed_kmh : float
        Running speed [km/h].
    track : {"low", "high"}
        Track quality; the ratio does not depend on it (the spectrum only scales).
    weighting : WeightingConstants
        The weighting of the acceleration (EN 12299's by default; :func:`printed_weighting` for eq. (20) as
        printed), which the window statistics apply.

    Returns
    -------
    dict of str to float
        ``{"C": …, "B1": …, "B2": …}``.

    Raises
    ------
    TypeError
        If ``vehicle`` or ``weighting`` has the wrong type.
    ValueError
        For inputs :func:`railride.comfort_grid` refuses.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.results import window_quantile_ratio
    >>> r = window_quantile_ratio(rr.PAPER_VEHICLE)
    >>> {p: round(x, 2) for p, x in r.items()}
    {'C': 1.23, 'B1': 1.2, 'B2': 1.23}
    """
    from railride.standard import window_statistics

    vehicle = checked_vehicle("vehicle", vehicle)
    check_weighting(weighting)
    transfer = point_transfer(vehicle, comfort_grid(vehicle=vehicle, speed_kmh=speed_kmh, weighting=weighting))
    out = {}
    for k, p in enumerate(POINTS):
        stats = window_statistics(transfer, speed_kmh, track, band_hz=DEFAULT_BANDS_HZ[p], weighting=weighting)
        out[p] = float(np.asarray(stats.p95_over_sigma)[k])
    return out
