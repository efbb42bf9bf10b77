"""Figures and tables of the book's comfort chapter (compute/plot pairs, see :mod:`railride.figures.base`).

Paper items: Fig. 2 (gains of ``W_a`` and ``W_b``), Fig. 3 (gain of ``W_ab``)
and Table 2 (the comfort classes). The weighting filters do not depend on the
vehicle; :func:`fig02_data` and :func:`fig03_data` take it anyway, so that every
figure of the paper has the same ``figNN_data(vehicle)`` signature for
``python -m railride reproduce``. The book's own tables and the weighted PSD
figure of the chapter follow the vehicle they are given.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from railride import formatting, paper
from railride._checks import band, frequency_scalar, speed_kmh
from railride.beam import mode_shape
from railride.comfort import (
    COMFORT_SCALE,
    DEFAULT_BANDS_HZ,
    ComfortIndex,
    comfort_category,
    comfort_grid,
    comfort_index,
    index_on_grid,
)
from railride.figures.base import PaperFigure
from railride.plotting import POINT_COLORS, paper_figure, styled
from railride.response import POINTS, acceleration_psd, accepted_vehicle, band_weights, point_transfer
from railride.vehicle import Vehicle, checked_vehicle
from railride.weighting import (
    EN12299_WB,
    HALF_POWER,
    PAPER_LITERAL_WB,
    SENSITIVE_BAND_HZ,
    GainPeak,
    WeightingConstants,
    gain_peak,
    weighting_gain,
)

__all__ = [
    "FIGURES",
    "PAPER_SENSITIVE_RANGE_HZ",
    "Fig02Data",
    "Fig03Data",
    "WeightedPsdData",
    "GridConvergence",
    "fig02_data",
    "plot_fig02",
    "fig03_data",
    "plot_fig03",
    "weighted_psd_data",
    "plot_weighted_psd",
    "table2_columns",
    "weighting_constants_columns",
    "reference_points_columns",
    "index_classes_columns",
    "band_split_columns",
    "literal_reading_columns",
    "grid_convergence",
    "default_grid_spacing",
]

PAPER_SENSITIVE_RANGE_HZ = SENSITIVE_BAND_HZ
"""The range of frequencies where, in the paper's words (section 3), the body is most sensitive [Hz]
(:data:`railride.weighting.SENSITIVE_BAND_HZ`; :mod:`railride.claims.comfort` judges it)."""

_F_PLOT_HZ = (0.1, 400.0)  # the frequency axis of Figs. 2 and 3


def _check_weighting(weighting: object) -> None:
    if not isinstance(weighting, WeightingConstants):
        raise TypeError(f"weighting must be a WeightingConstants, got {type(weighting).__name__}")


def _plot_grid(n_points: int) -> NDArray[np.float64]:
    if isinstance(n_points, bool) or not isinstance(n_points, (int, np.integer)) or n_points < 2:
        raise ValueError(f"n_points must be an integer >= 2, got {n_points!r}")
    return np.geomspace(*_F_PLOT_HZ, int(n_points))


# -- Fig. 2 ---------------------------------------------------------------------------------------------------------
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

    Examples
    --------
    >>> import railride as rr
    >>> d = fig02_data(rr.PAPER_VEHICLE, n_points=5)
    >>> round(float(d.f_hz[2]), 2)  # the middle of the log grid, sqrt(f_1 f_2)
    6.32
    >>> bool(np.allclose(d.gain_a, d.gain_a[::-1]))  # the band limitation is symmetric about it on a log axis
    True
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

        Examples
        --------
        >>> import railride as rr
        >>> cols = fig02_data(rr.PAPER_VEHICLE, n_points=50).columns()
        >>> list(cols), {c.shape for c in cols.values()}
        (['f_hz', 'gain_Wa', 'gain_Wb'], {(50,)})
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
    >>> d = fig02_data(rr.PAPER_VEHICLE)
    >>> round(float(d.gain_b[0]), 3)  # W_b starts at its static gain K
    0.4
    """
    checked_vehicle("vehicle", vehicle)
    _check_weighting(weighting)
    f = _plot_grid(n_points)
    return Fig02Data(f, weighting_gain(f, "a", weighting), weighting_gain(f, "b", weighting), weighting)


def _mark(ax, f0: float, label: str, y: float) -> None:
    ax.axvline(f0, color="0.55", lw=0.7, ls=":")
    ax.text(f0 * 1.08, y, label, color="0.3")


@styled
def plot_fig02(data: Fig02Data, *, ax=None):
    """Fig. 2: ``|W_a|`` (top) and ``|W_b|`` (bottom) on a logarithmic frequency axis, corners marked.

    Parameters
    ----------
    data : Fig02Data
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure
        Two rows sharing the frequency axis.

    Examples
    --------
    >>> import railride as rr
    >>> fig = plot_fig02(fig02_data(rr.PAPER_VEHICLE))
    >>> len(fig.axes)
    2
    """
    c = data.weighting
    fig, (ax_a, ax_b) = paper_figure(2, 2, 1, height_in=4.8, ax=ax, sharex=True, sharey=True)
    ax_a.semilogx(data.f_hz, data.gain_a, color="k")
    ax_b.semilogx(data.f_hz, data.gain_b, color="k")
    top = 1.12
    _mark(ax_a, c.f1, "$f_1$", top)
    _mark(ax_a, c.f2, "$f_2$", top)
    _mark(ax_b, c.f5, "$f_5$", top)
    _mark(ax_b, c.f6, "$f_6$", top)
    if c.f3 == c.f4:
        _mark(ax_b, c.f4, "$f_3 = f_4$", top)
    else:
        _mark(ax_b, c.f3, "$f_3$", top)
        _mark(ax_b, c.f4, "$f_4$", top - 0.12)
    ax_a.set_title("(a) band limitation $W_a$")
    ax_b.set_title("(b) frequency weighting $W_b$")
    ax_a.set_ylabel(r"gain $|W_a(i\,2\pi f)|$ (–)")
    ax_b.set_ylabel(r"gain $|W_b(i\,2\pi f)|$ (–)")
    ax_b.set_xlabel("frequency f (Hz)")
    ax_b.set_xlim(*_F_PLOT_HZ)
    ax_a.set_ylim(0, 1.25)
    return fig


# -- Fig. 3 ---------------------------------------------------------------------------------------------------------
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
        The maximum gain and the band within 3 dB of it, above ``1/√2`` of it
        (:func:`railride.weighting.gain_peak`).
    weighting : WeightingConstants

    Examples
    --------
    >>> import railride as rr
    >>> d = fig03_data(rr.PAPER_VEHICLE)
    >>> round(d.peak.gain, 3), [round(f, 1) for f in d.peak.band_hz]
    (1.057, [3.6, 21.8])
    >>> bool(d.gain_ab.max() <= d.peak.gain)  # no sample of the plotted curve exceeds the maximum
    True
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

        Examples
        --------
        >>> import railride as rr
        >>> cols = fig03_data(rr.PAPER_VEHICLE, n_points=50).columns()
        >>> fig2 = fig02_data(rr.PAPER_VEHICLE, n_points=50).columns()
        >>> list(cols), bool(np.allclose(cols["gain_Wab"], fig2["gain_Wa"] * fig2["gain_Wb"]))  # eq. (19)
        (['f_hz', 'gain_Wab'], True)
        """
        return {"f_hz": self.f_hz, "gain_Wab": self.gain_ab}


def fig03_data(
    vehicle: Vehicle, *, weighting: WeightingConstants = EN12299_WB, fraction: float = HALF_POWER, n_points: int = 800
) -> Fig03Data:
    """The data of Fig. 3: the gain of ``W_ab`` (eq. 19) over 0.1–400 Hz, its maximum and sensitive band.

    Parameters
    ----------
    vehicle : Vehicle
        Not used: the weighting does not depend on the vehicle. Taken for the
        uniform ``figNN_data(vehicle)`` signature of the paper's figures.
    weighting : WeightingConstants
        Constants of the filters (EN 12299 by default).
    fraction : float
        Share of the maximum gain that bounds the shaded band, 0 < fraction < 1.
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
        If ``n_points`` or ``fraction`` is out of range (see :func:`railride.weighting.gain_peak`).

    Examples
    --------
    >>> import railride as rr
    >>> d = fig03_data(rr.PAPER_VEHICLE)
    >>> round(d.peak.f_peak_hz, 1)
    8.4
    """
    checked_vehicle("vehicle", vehicle)
    _check_weighting(weighting)
    f = _plot_grid(n_points)
    peak = gain_peak("ab", weighting, fraction=fraction, f_range_hz=_F_PLOT_HZ)
    return Fig03Data(f, weighting_gain(f, "ab", weighting), peak, weighting)


@styled
def plot_fig03(data: Fig03Data, *, ax=None):
    """Fig. 3: ``|W_ab|`` on a logarithmic frequency axis, its most sensitive band shaded, 4 and 16 Hz marked.

    Parameters
    ----------
    data : Fig03Data
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import railride as rr
    >>> fig = plot_fig03(fig03_data(rr.PAPER_VEHICLE))
    >>> fig.axes[0].get_xlabel()
    'frequency f (Hz)'
    """
    fig, ax = paper_figure(3, height_in=3.4, ax=ax)
    ax.semilogx(data.f_hz, data.gain_ab, color="k", label="$|W_{ab}| = |W_a W_b|$")
    lo, hi = data.peak.band_hz
    level_db = formatting.sig(-20 * np.log10(data.peak.fraction), 2)
    # a background band (below the data and the grid), so labels over it stay legible
    ax.axvspan(lo, hi, color="#d68910", alpha=0.18, zorder=0.4, lw=0, label=f"within {level_db} dB of its maximum")
    for i, f0 in enumerate(PAPER_SENSITIVE_RANGE_HZ):
        label = f"the paper's {PAPER_SENSITIVE_RANGE_HZ[0]:g}–{PAPER_SENSITIVE_RANGE_HZ[1]:g} Hz" if i == 0 else None
        ax.axvline(f0, color="0.35", lw=0.9, ls="--", label=label)
        ax.text(f0 * 1.07, 1.13, f"{f0:g} Hz", color="0.25", va="center")
    ax.set_xlim(*_F_PLOT_HZ)
    ax.set_ylim(0, 1.22)
    ax.set_xlabel("frequency f (Hz)")
    ax.set_ylabel(r"gain $|W_{ab}(i\,2\pi f)|$ (–)")
    fig.legend(loc="outside upper center", ncols=2)
    return fig


# -- Table 2 and the book's tables ----------------------------------------------------------------------------------
def table2_columns() -> dict[str, list[str]]:
    """Table 2 as columns: each comfort class of :data:`railride.comfort.COMFORT_SCALE` and its range of N_MV.

    Each class holds its lower bound and excludes its upper one.

    Returns
    -------
    dict of str to list of str
        ``{"ride comfort index": [...], "significance": [...]}``, from the most comfortable class.

    Examples
    --------
    >>> cols = table2_columns()
    >>> cols["ride comfort index"][0], cols["significance"][-1]
    ('N_MV < 1', 'very uncomfortable')
    """
    ranges, lower = [], None
    for upper, _ in COMFORT_SCALE:
        if lower is None:
            ranges.append(f"N_MV < {upper:g}")
        elif np.isinf(upper):
            ranges.append(f"N_MV ≥ {lower:g}")
        else:
            ranges.append(f"{lower:g} ≤ N_MV < {upper:g}")
        lower = upper
    return {"ride comfort index": ranges, "significance": [label for _, label in COMFORT_SCALE]}


_CONSTANT_LABELS = {  # field: (symbol, unit, role, source)
    "f1": ("f_1", "Hz", "band limitation, high-pass corner", "paper"),
    "q1": ("Q_1", "–", "quality factor of the high-pass at f_1", "paper"),
    "f2": ("f_2", "Hz", "band limitation, low-pass corner", "paper"),
    "q_lowpass": (
        "Q at f_2",
        "–",
        "quality factor of the low-pass at f_2 (Q_1 unless set)",
        "EN 12299 (the paper prints Q_2)",
    ),
    "f3": ("f_3", "Hz", "acceleration–velocity transition, zero", "paper"),
    "f4": ("f_4", "Hz", "acceleration–velocity transition, poles", "paper"),
    "q2": ("Q_2", "–", "quality factor at f_4", "paper"),
    "f5": ("f_5", "Hz", "upward step, zeros", "paper"),
    "q3": ("Q_3", "–", "quality factor at f_5", "EN 12299 (not given in the paper)"),
    "f6": ("f_6", "Hz", "upward step, poles", "paper"),
    "q4": ("Q_4", "–", "quality factor at f_6", "paper"),
    "k": ("K", "–", "static gain of W_b", "paper"),
}


def weighting_constants_columns(weighting: WeightingConstants = EN12299_WB) -> dict[str, list]:
    """The constants of ``W_a`` and ``W_b`` as table columns, with symbol, unit, role and source.

    Parameters
    ----------
    weighting : WeightingConstants

    Returns
    -------
    dict of str to list
        Columns ``symbol, value, unit, role, source, field``; the low-pass row shows the
        quality factor in use (:attr:`~railride.weighting.WeightingConstants.lowpass_q`).

    Raises
    ------
    TypeError
        If ``weighting`` is not a :class:`~railride.weighting.WeightingConstants`.

    Examples
    --------
    >>> cols = weighting_constants_columns()
    >>> cols["symbol"][3], cols["value"][3]
    ('Q at f_2', 0.71)
    """
    _check_weighting(weighting)
    names = list(_CONSTANT_LABELS)
    values = [weighting.lowpass_q if n == "q_lowpass" else getattr(weighting, n) for n in names]
    return {
        "symbol": [_CONSTANT_LABELS[n][0] for n in names],
        "value": [float(x) for x in values],
        "unit": [_CONSTANT_LABELS[n][1] for n in names],
        "role": [_CONSTANT_LABELS[n][2] for n in names],
        "source": [_CONSTANT_LABELS[n][3] for n in names],
        "field": names,
    }


def reference_points_columns(vehicle: Vehicle) -> dict[str, list]:
    """Where the reference points C, B1, B2 sit on the carbody and the bending shape there (eqs. 22–23).

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    dict of str to list
        ``point``, ``x from rear end (m)`` (C at ``L_c/2``, B1 and B2 at the
        supports ``l_1, l_2 = L_c/2 ± a_c``), ``x − L_c/2 (m)`` and ``X_c(x) (–)``,
        the free–free bending shape of eq. (8).

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.

    Examples
    --------
    >>> import railride as rr
    >>> cols = reference_points_columns(rr.PAPER_VEHICLE)
    >>> cols["x from rear end (m)"]
    [13.0, 22.5, 3.5]
    """
    checked_vehicle("vehicle", vehicle)
    half = vehicle.carbody_length / 2
    x = [half, *vehicle.support_positions]
    return {
        "point": list(POINTS),
        "x from rear end (m)": [float(v) for v in x],
        "x − L_c/2 (m)": [float(v - half) for v in x],
        "X_c(x) (–)": [float(mode_shape(vehicle, v)) for v in x],
    }


def index_classes_columns(index: ComfortIndex) -> dict[str, list]:
    """N_MVZ at C, B1, B2 at one speed with its comfort class of Table 2.

    Parameters
    ----------
    index : ComfortIndex
        The result of :func:`railride.comfort_index` at a single speed.

    Returns
    -------
    dict of str to list
        ``point``, ``N_MVZ, <speed> km/h, <track> track``, ``class (Table 2)``.

    Raises
    ------
    TypeError
        If ``index`` is not a :class:`~railride.ComfortIndex`.
    ValueError
        If it holds more than one speed.

    Examples
    --------
    >>> import railride as rr
    >>> cols = index_classes_columns(rr.comfort_index(rr.PAPER_VEHICLE, 250.0))
    >>> list(cols), cols["class (Table 2)"]
    (['point', 'N_MVZ, 250 km/h, low track', 'class (Table 2)'], ['comfortable', 'comfortable', 'medium'])
    """
    if not isinstance(index, ComfortIndex):
        raise TypeError(f"index must be a ComfortIndex, got {type(index).__name__}")
    if np.ndim(index.speed_kmh) != 0:
        raise ValueError("index must be for a single speed; pass one speed to comfort_index")
    values = [float(getattr(index, p)) for p in POINTS]
    head = f"N_MVZ, {formatting.sig(float(index.speed_kmh), 3)} km/h, {index.track} track"
    return {"point": list(POINTS), head: values, "class (Table 2)": [comfort_category(x) for x in values]}


def band_split_columns(
    vehicle: Vehicle,
    speed_kmh: float = 250.0,
    track: str = "low",
    *,
    split_hz: float = 2.0,
    band_hz: tuple[float, float] = DEFAULT_BANDS_HZ["B1"],
) -> dict[str, list]:
    """N_MVZ² at B1 and B2 over the two halves of their band, split at ``split_hz``, and over the whole band.

    ``N_MVZ²`` is an integral over frequency (eq. 27), so the two parts add up
    to the whole. The three are computed on one transfer whose grid has the
    split as a node, so they add up to rounding error.

    Parameters
    ----------
    vehicle : Vehicle
    speed_kmh : float
        Running speed [km/h].
    track : {"low", "high"}
    split_hz : float
        Where to split the band [Hz], strictly inside it.
    band_hz : tuple of float
        The band of B1 and B2 [Hz] (eq. 27: 0.5–20 Hz).

    Returns
    -------
    dict of str to list
        ``band`` (a label such as "0.5–2 Hz"), ``N_MVZ² at B1``, ``N_MVZ² at B2``:
        rows for the lower part, the upper part and the whole band.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.
    ValueError
        If the split is not strictly inside the band (or for the inputs :func:`railride.comfort_index` refuses).

    Examples
    --------
    >>> import railride as rr
    >>> cols = band_split_columns(rr.PAPER_VEHICLE)
    >>> cols["band"]
    ['0.5–2 Hz', '2–20 Hz', '0.5–20 Hz']
    """
    checked_vehicle("vehicle", vehicle)
    if not isinstance(band_hz, (tuple, list)) or len(band_hz) != 2:
        raise TypeError(f"band_hz must be a pair (lower, upper) in Hz, got {band_hz!r}")
    lo, hi = band("band_hz", *band_hz)
    split = frequency_scalar("split_hz", split_hz)
    if not lo < split < hi:
        raise ValueError(f"split_hz must lie strictly inside the band {lo:g}–{hi:g} Hz, got {split_hz!r}")
    parts = ((lo, split), (split, hi), (lo, hi))
    # every edge a node, and the grid comfort_index builds for this vehicle at this speed
    grid = comfort_grid({"C": parts[0], "B1": parts[1], "B2": parts[2]}, vehicle=vehicle, speed_kmh=speed_kmh)
    transfer = point_transfer(vehicle, grid)
    rows = [comfort_index(transfer, speed_kmh, track, bands_hz={p: b for p in POINTS}) for b in parts]
    return {
        "band": [f"{a:g}–{b:g} Hz" for a, b in parts],
        "N_MVZ² at B1": [float(r.B1) ** 2 for r in rows],
        "N_MVZ² at B2": [float(r.B2) ** 2 for r in rows],
    }


def literal_reading_columns(
    vehicle: Vehicle,
    speed_kmh: float = 250.0,
    track: str = "low",
    *,
    literal: WeightingConstants = PAPER_LITERAL_WB,
) -> dict[str, list]:
    """N_MVZ at C, B1, B2 with the EN 12299 weighting and with another reading of it, and the change.

    By default the other reading is the paper's eq. (20) taken literally, with
    ``Q_2`` = 0.63 in the 100 Hz low-pass (:data:`railride.weighting.PAPER_LITERAL_WB`).

    Parameters
    ----------
    vehicle : Vehicle
    speed_kmh : float
        Running speed [km/h].
    track : {"low", "high"}
    literal : WeightingConstants
        The weighting compared with EN 12299.

    Returns
    -------
    dict of str to list
        ``point``, ``N_MVZ (EN 12299)``, ``N_MVZ (eq. 20 literal)``, ``change (%)``.

    Raises
    ------
    TypeError
        If ``vehicle`` or ``literal`` has the wrong type.
    ValueError
        If ``speed_kmh`` is not a single speed (or for the inputs :func:`railride.comfort_index` refuses).

    Examples
    --------
    >>> import railride as rr
    >>> cols = literal_reading_columns(rr.PAPER_VEHICLE)
    >>> all(-0.2 < c < 0 for c in cols["change (%)"])
    True
    """
    checked_vehicle("vehicle", vehicle)
    _check_weighting(literal)
    if np.ndim(speed_kmh) != 0:
        raise ValueError(f"speed_kmh must be a single speed, got {speed_kmh!r}")
    standard = comfort_index(vehicle, speed_kmh, track)
    other = comfort_index(vehicle, speed_kmh, track, weighting=literal)
    std = [float(getattr(standard, p)) for p in POINTS]
    lit = [float(getattr(other, p)) for p in POINTS]
    return {
        "point": list(POINTS),
        "N_MVZ (EN 12299)": std,
        "N_MVZ (eq. 20 literal)": lit,
        "change (%)": [100 * (b / a - 1) for a, b in zip(std, lit, strict=True)],
    }


# -- Convergence of the frequency grid ------------------------------------------------------------------------------
def default_grid_spacing() -> float:
    """The spacing of the default N_MVZ grid, :func:`railride.comfort_grid` called with no argument [Hz].

    Read from the grid itself (its largest step, to six significant digits), so it follows the library.

    Returns
    -------
    float
        The largest step of ``comfort_grid()`` [Hz].

    Examples
    --------
    >>> default_grid_spacing()
    0.04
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

    Examples
    --------
    >>> import railride as rr
    >>> g = grid_convergence(rr.PAPER_VEHICLE, [20.0, 250.0], spacings_hz=[0.04, 0.08])
    >>> g.df_hz.tolist(), g.n_mv.shape  # coarsest first; 2 spacings, 2 speeds, 3 points
    ([0.08, 0.04], (2, 2, 3))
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

        Examples
        --------
        >>> import railride as rr
        >>> cols = grid_convergence(rr.PAPER_VEHICLE, [250.0], spacings_hz=[0.08, 0.04]).columns()
        >>> list(cols), {c.shape for c in cols.values()}
        (['df_hz', 'N_MV_C_250kmh', 'N_MV_B1_250kmh', 'N_MV_B2_250kmh'], {(2,)})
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

        Examples
        --------
        >>> import railride as rr
        >>> g = grid_convergence(rr.PAPER_VEHICLE, [250.0], spacings_hz=[0.08, 0.04, 0.02])
        >>> change = g.max_change_pct()
        >>> change.shape, bool(np.all(change < 0.1))  # no halving moves an index by 0.1 %
        ((2,), True)
        """
        return 100 * np.abs(self.n_mv[:-1] / self.n_mv[1:] - 1).max(axis=(1, 2))

    def vehicle_change_pct(self) -> float:
        """Largest relative difference (%) of the vehicle's own grid from the finest uniform grid.

        Returns
        -------
        float
            Per cent, over all speeds and points.

        Examples
        --------
        >>> import railride as rr
        >>> g = grid_convergence(rr.PAPER_VEHICLE, [250.0], spacings_hz=[0.02, 0.01])
        >>> bool(g.vehicle_change_pct() < 0.05)
        True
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

        Examples
        --------
        >>> import railride as rr
        >>> t = grid_convergence(rr.PAPER_VEHICLE, [250.0], spacings_hz=[0.08, 0.04]).table_columns()
        >>> t["grid"]
        ['uniform, 0.08 Hz', 'uniform, 0.04 Hz', 'built for the vehicle']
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


# -- The weighted PSD (book-only figure) ----------------------------------------------------------------------------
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

    Examples
    --------
    The integral of the weighted PSD over the band gives back N_MVZ (eq. 26), here at C:

    >>> import railride as rr
    >>> from scipy.stats import norm
    >>> d = weighted_psd_data(rr.PAPER_VEHICLE)
    >>> band = d.in_band[0]  # point C, 0.5–10 Hz
    >>> integral = np.trapezoid(d.weighted[0][band], 2 * np.pi * d.f_hz[band])
    >>> n_c = 6 * norm.ppf(0.95) * np.sqrt(integral / np.pi)
    >>> bool(np.isclose(n_c, rr.comfort_index(rr.PAPER_VEHICLE, 250.0).C))
    True
    """

    f_hz: NDArray[np.float64]
    psd: NDArray[np.float64]
    gain2: NDArray[np.float64]
    in_band: NDArray[np.bool_]
    speed_kmh: float
    track: str

    @property
    def weighted(self) -> NDArray[np.float64]:
        """``psd · |W_ab|²``, shape (3, n), over the whole grid.

        Examples
        --------
        >>> import railride as rr
        >>> d = weighted_psd_data(rr.PAPER_VEHICLE)
        >>> d.weighted.shape == d.psd.shape
        True
        >>> near_peak = np.abs(d.f_hz - 8.4) < 0.5  # where |W_ab| > 1, weighting raises the PSD
        >>> bool(np.all(d.weighted[:, near_peak] > d.psd[:, near_peak]))
        True
        """
        return self.psd * self.gain2

    def columns(self) -> dict[str, NDArray]:
        """``f_hz``, and per point ``psd_<p>_m2s4_per_rads``, ``weighted_psd_<p>_m2s4_per_rads``, ``in_band_<p>``.

        Returns
        -------
        dict of str to ndarray
            Ten columns of ``n`` values; ``in_band_<p>`` is 0 or 1.

        Examples
        --------
        >>> import railride as rr
        >>> cols = weighted_psd_data(rr.PAPER_VEHICLE).columns()
        >>> len(cols), list(cols)[1:4]
        (10, ['psd_C_m2s4_per_rads', 'weighted_psd_C_m2s4_per_rads', 'in_band_C'])
        >>> bool(cols["in_band_B1"].all()), bool(cols["in_band_C"].all())  # B1 over the whole grid, C to 10 Hz
        (True, False)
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
    >>> d = weighted_psd_data(rr.PAPER_VEHICLE)
    >>> d.psd.shape == (3, d.f_hz.size)
    True
    """
    checked_vehicle("vehicle", vehicle)
    _check_weighting(weighting)
    if np.ndim(speed_kmh) != 0:
        raise ValueError(f"speed_kmh must be a single speed, got {speed_kmh!r}")
    f = comfort_grid(bands_hz, vehicle=vehicle, speed_kmh=speed_kmh, weighting=weighting)  # the grid N_MVZ uses
    psd = acceleration_psd(point_transfer(vehicle, f), speed_kmh, track)
    in_band = np.stack([band_weights(f, *bands_hz[p]) > 0 for p in POINTS])
    return WeightedPsdData(f, psd, weighting_gain(f, "ab", weighting) ** 2, in_band, float(speed_kmh), track)


@styled
def plot_weighted_psd(data: WeightedPsdData, *, ax=None):
    """The weighted PSD figure: one row per point, unweighted PSD light, weighted PSD over the band dark.

    The speed and the track are the title of the legend.

    Parameters
    ----------
    data : WeightedPsdData
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure
        Three rows sharing both axes.

    Examples
    --------
    >>> import railride as rr
    >>> fig = plot_weighted_psd(weighted_psd_data(rr.PAPER_VEHICLE))
    >>> [ax.get_title() for ax in fig.axes]
    ['point C', 'point B1', 'point B2']
    """
    fig, axes = paper_figure("weightedpsd", 3, 1, height_in=6.4, ax=ax, sharex=True, sharey=True)
    weighted = data.weighted
    for k, (ax, p) in enumerate(zip(axes, POINTS, strict=True)):
        inside = data.in_band[k]
        ax.semilogy(data.f_hz, data.psd[k], color=POINT_COLORS[p], lw=0.9, alpha=0.45, label="unweighted")
        ax.semilogy(data.f_hz[inside], weighted[k][inside], color=POINT_COLORS[p], label="weighted, in band")
        ax.set_title(f"point {p}")
        ax.set_ylabel("PSD ((m/s²)²/(rad/s))")
    top = 2.0 * float(data.psd.max())
    axes[0].set_ylim(top * 2e-7, top)
    axes[0].legend(loc="upper right", title=f"{formatting.sig(data.speed_kmh, 3)} km/h, {data.track}-quality track")
    axes[-1].set_xlabel("frequency f (Hz)")
    axes[-1].set_xlim(float(data.f_hz[0]), float(data.f_hz[-1]))
    return fig


FIGURES: dict[str, PaperFigure] = {
    "fig02": PaperFigure("fig02", paper.PAPER_ITEMS["fig-2"], fig02_data, plot_fig02),
    "fig03": PaperFigure("fig03", paper.PAPER_ITEMS["fig-3"], fig03_data, plot_fig03),
}
"""The paper's figures this module reproduces, by key (``"figNN"``)."""

BOOK_FIGURES: dict[str, PaperFigure] = {
    "weightedpsd": PaperFigure(
        "weightedpsd", "Weighted acceleration PSD at 250 km/h", weighted_psd_data, plot_weighted_psd
    ),
}
"""The book's own figures in this chapter (not in the paper), by key."""
