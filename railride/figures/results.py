"""Figures of the book's results chapter, Figs. 9–13 (compute/plot pairs, see :mod:`railride.figures.base`).

Each ``figNN_data(vehicle, ...)`` computes what the paper's Fig. NN shows for
any vehicle, each ``plot_figNN(data)`` draws it. The resonance frequencies at
which Figs. 9–10 are cut come from :func:`railride.paper.resonance_frequencies`
(the paper's 1.17, 1.53 and 8 Hz for Table 1, the vehicle's own modes
otherwise). Every comfort index is solved on a grid built for its vehicle
(:func:`railride.comfort_grid`). What the chapter reads off the figures (the
minima, the filtering velocity nearest each one, the verdicts on the paper's
statements) is computed in :mod:`railride.claims.results`; the readings that
are physics live in :mod:`railride.analysis` and :mod:`railride.geometric`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D
from matplotlib.ticker import FixedFormatter, FixedLocator, NullFormatter, NullLocator
from numpy.typing import NDArray

from railride import _checks
from railride.analysis import local_minima
from railride.comfort import comfort_grid, comfort_index
from railride.figures.base import PaperFigure
from railride.figures.filtering import EQUATION_STYLE, mark_families
from railride.geometric import FilterFamily, filtering_family, filtering_velocities, n_max_below
from railride.paper import PAPER_ITEMS, is_paper_vehicle, printed_value, resonance_frequencies
from railride.plotting import POINT_COLORS, paper_figure, styled
from railride.response import POINTS, PointTransfer, acceleration_psd, accepted_vehicle, point_transfer
from railride.vehicle import PAPER_VEHICLE, Vehicle, checked_vehicle  # noqa: F401 (PAPER_VEHICLE: the doctests)

__all__ = [
    "FIGURES",
    "BOOK_FIGURES",
    "F_FIG9_HZ",
    "SPEEDS_FIG10_KMH",
    "SPEEDS_FIG12_KMH",
    "BENDING_HZ_FIG11",
    "BENDING_HZ_FIG13",
    "CURVES_FIG10",
    "N_MAX",
    "Fig09Data",
    "Fig10Data",
    "Fig11Data",
    "Fig12Data",
    "Fig13Data",
    "fig09_data",
    "fig10_data",
    "fig11_data",
    "fig12_data",
    "fig13_data",
    "plot_fig09",
    "plot_fig10",
    "plot_fig11",
    "plot_fig12",
    "plot_fig13",
    "plot_nmv_minima",
]

F_FIG9_HZ = np.linspace(0.2, 20.0, 1981)
"""Frequency grid of Figs. 9 and 11 [Hz] (0.01 Hz steps)."""

SPEEDS_FIG10_KMH = np.linspace(20.0, 250.0, 11501)
"""Speed grid of Figs. 10 and 11(b) [km/h]: 0.02 km/h steps, fine enough for the dense low-speed minima at 8 Hz."""

SPEEDS_FIG12_KMH = np.arange(20.0, 250.01, 1.0)
"""Speed grid of Figs. 12 and 13 [km/h]."""

BENDING_HZ_FIG11 = (7.0, 8.0, 9.0, 10.0)
"""The paper's bending frequencies of Fig. 11 [Hz]."""

BENDING_HZ_FIG13 = tuple(float(x) for x in np.round(np.arange(7.0, 10.001, 0.1), 1))
"""The bending frequencies of Fig. 13 [Hz]: the paper's 7–10 Hz, in 0.1 Hz steps."""

N_MAX = 30
"""Smallest ``n_max`` of the predicted filtering velocities of Fig. 10 (raised where eqs. (28)–(31) at the bending
frequency need more to reach the lowest speed of the sweep, :func:`railride.geometric.n_max_below`)."""

CURVES_FIG10 = (("C", "bounce"), ("B1", "pitch"), ("B2", "pitch"), ("C", "bending"))
"""The curves of Fig. 10: (point, resonance), each mode at the point where it matters most."""

SPEED_TICKS_KMH = (20, 30, 50, 100, 150, 200, 250)
"""Labelled speeds of the logarithmic speed axes (Figs. 10, 11(b))."""

_MODES = ("bounce", "pitch", "bending")


def _speeds(name: str, speeds_kmh: object) -> NDArray[np.float64]:
    return np.ravel(_checks.speed_kmh(speeds_kmh, name))


def _log_speed_axis(ax, lo: float, hi: float) -> None:
    """A logarithmic speed axis from ``lo`` to ``hi`` km/h, labelled at the round speeds of :data:`SPEED_TICKS_KMH`."""
    ax.set_xscale("log")
    ax.set_xlim(lo, hi)
    ticks = [t for t in SPEED_TICKS_KMH if lo <= t <= hi]
    ax.xaxis.set_major_locator(FixedLocator(ticks))
    ax.xaxis.set_major_formatter(FixedFormatter([f"{t:g}" for t in ticks]))
    ax.xaxis.set_minor_locator(NullLocator())
    ax.xaxis.set_minor_formatter(NullFormatter())


def _resonances(vehicle: Vehicle, freq: Mapping[str, float] | None) -> dict[str, float]:
    out = resonance_frequencies(vehicle) if freq is None else {k: float(freq[k]) for k in _MODES}
    if not all(np.isfinite(v) and v > 0 for v in out.values()):
        raise ValueError(f"resonance frequencies must be finite and > 0 Hz, got {out}")
    return out


# --------------------------------------------------------------------------- Fig. 9


def _node(grid: NDArray[np.float64], value: float, name: str, unit: str) -> int:
    """Index of the sample of ``grid`` nearest ``value``, refused (``ValueError``) beyond half a grid step from it."""
    j = int(np.argmin(np.abs(grid - value)))
    steps = np.diff(grid)[max(j - 1, 0) : j + 1] if grid.size > 1 else np.array([0.0])
    tol = 0.5 * float(np.max(np.abs(steps))) + 1e-9 * max(abs(float(grid[j])), 1.0)
    if not abs(grid[j] - value) <= tol:
        raise ValueError(
            f"{name} = {value!r} {unit} is not within half a step of the sampled grid "
            f"({grid[0]:g}–{grid[-1]:g} {unit}, {grid.size} values); the nearest sample is {grid[j]:g} {unit}"
        )
    return j


def _choice(options: Sequence[str], value: str, name: str) -> int:
    """Index of ``value`` among ``options``, or ``ValueError`` naming the argument and the accepted values."""
    if value not in options:
        raise ValueError(f"{name} must be one of {', '.join(map(repr, options))}; got {value!r}")
    return list(options).index(value)


@dataclass(frozen=True)
class Fig09Data:
    """Acceleration PSD at C, B1, B2 for a few speeds (Fig. 9).

    Attributes
    ----------
    f_hz : ndarray, shape (n_f,)
    speed_kmh : ndarray, shape (n_v,)
    psd : ndarray, shape (n_v, 3, n_f)
        PSD of the vertical acceleration [(m/s²)²/(rad/s)] at C, B1, B2.
    resonances_hz : dict
        The carbody bounce, pitch and bending frequencies marked on the figure.
    track : str

    Examples
    --------
    >>> d = fig09_data(PAPER_VEHICLE, speeds_kmh=[100.0, 200.0], f_hz=[1.17, 1.53, 8.0])
    >>> d.psd.shape  # (speed, point C/B1/B2, frequency)
    (2, 3, 3)
    >>> d.resonances_hz, d.track
    ({'bounce': 1.17, 'pitch': 1.53, 'bending': 8.0}, 'low')
    """

    f_hz: NDArray[np.float64]
    speed_kmh: NDArray[np.float64]
    psd: NDArray[np.float64]
    resonances_hz: dict[str, float]
    track: str

    def at(self, speed_kmh: float, f_hz: float) -> NDArray[np.float64]:
        """PSD at C, B1, B2 at the sampled speed and frequency nearest the ones given.

        Parameters
        ----------
        speed_kmh : float
            Speed [km/h]; the nearest sample of ``self.speed_kmh`` is used (within half a step).
        f_hz : float
            Frequency [Hz]; the nearest sample of ``self.f_hz`` is used (within half a step).

        Returns
        -------
        ndarray, shape (3,)
            PSD [(m/s²)²/(rad/s)] at C, B1, B2.

        Raises
        ------
        ValueError
            If the speed or the frequency lies more than half a grid step from every sample.

        Examples
        --------
        >>> d = fig09_data(PAPER_VEHICLE, speeds_kmh=[100.0, 200.0], f_hz=[1.17, 1.53, 8.0])
        >>> p = d.at(200.0, 1.53)  # pitch at 200 km/h: its node is at the centre C
        >>> p.shape, bool(p[1] > 100 * p[0])
        ((3,), True)
        """
        j = _node(self.speed_kmh, speed_kmh, "speed_kmh", "km/h")
        return self.psd[j, :, _node(self.f_hz, f_hz, "f_hz", "Hz")]

    def band_share(self, speed_kmh: float, lo_hz: float, hi_hz: float) -> NDArray[np.float64]:
        """Highest PSD within ``[lo_hz, hi_hz]`` over the highest PSD overall, at C, B1, B2.

        Parameters
        ----------
        speed_kmh : float
            Speed [km/h]; the nearest sample of ``self.speed_kmh`` is used (within half a step).
        lo_hz, hi_hz : float
            The band [Hz], both ends included.

        Returns
        -------
        ndarray, shape (3,)
            The ratio at C, B1, B2, in (0, 1]; 1 where the band holds the highest peak.

        Raises
        ------
        ValueError
            If the speed lies more than half a grid step from every sample, or no frequency of
            ``self.f_hz`` lies in the band.

        Examples
        --------
        >>> d = fig09_data(PAPER_VEHICLE, speeds_kmh=[250.0])
        >>> d.band_share(250.0, 6.5, 9.5).round(2).tolist()  # the bending band: large at C, small at the bogies
        [0.39, 0.07, 0.03]
        >>> d.band_share(250.0, 0.0, 25.0).tolist()  # a band holding the whole grid
        [1.0, 1.0, 1.0]
        """
        p = self.psd[_node(self.speed_kmh, speed_kmh, "speed_kmh", "km/h")]
        band = (self.f_hz >= lo_hz) & (self.f_hz <= hi_hz)
        if not band.any():
            raise ValueError(f"no frequency of the grid lies in {lo_hz}-{hi_hz} Hz")
        return p[:, band].max(axis=1) / p.max(axis=1)

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """Long format: one row per (speed, frequency), one PSD column per point.

        Returns
        -------
        dict of str to ndarray
            ``speed_kmh, f_hz, psd_C_m2s4_per_rads, psd_B1_m2s4_per_rads, psd_B2_m2s4_per_rads``,
            each of length ``n_v * n_f``, speed by speed.

        Examples
        --------
        >>> d = fig09_data(PAPER_VEHICLE, speeds_kmh=[100.0, 200.0], f_hz=[1.0, 8.0, 20.0])
        >>> cols = d.columns()
        >>> cols["speed_kmh"].tolist(), cols["f_hz"].tolist()
        ([100.0, 100.0, 100.0, 200.0, 200.0, 200.0], [1.0, 8.0, 20.0, 1.0, 8.0, 20.0])
        >>> bool(np.all(cols["psd_B1_m2s4_per_rads"] == d.psd[:, 1, :].ravel()))
        True
        """
        n_v, _, n_f = self.psd.shape
        cols = {"speed_kmh": np.repeat(self.speed_kmh, n_f), "f_hz": np.tile(self.f_hz, n_v)}
        for k, p in enumerate(POINTS):
            cols[f"psd_{p}_m2s4_per_rads"] = self.psd[:, k, :].ravel()
        return cols


def fig09_data(
    vehicle: Vehicle,
    *,
    track: str = "low",
    speeds_kmh: Sequence[float] = (50.0, 100.0, 150.0, 200.0, 250.0),
    f_hz: Sequence[float] | None = None,
) -> Fig09Data:
    """The acceleration PSD at C, B1 and B2 at the speeds of Fig. 9 (eqs. 22–25).

    Parameters
    ----------
    vehicle : Vehicle
    track : {"low", "high"}
    speeds_kmh : sequence of float
        Speeds [km/h], > 0.
    f_hz : sequence of float, optional
        Frequency grid [Hz]; default :data:`F_FIG9_HZ`.

    Returns
    -------
    Fig09Data

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle.
    ValueError
        For a speed or frequency that is not finite and > 0, or an unknown track.

    Examples
    --------
    >>> d = fig09_data(PAPER_VEHICLE, speeds_kmh=[100.0], f_hz=[1.0, 8.0])
    >>> d.psd.shape, d.resonances_hz["bending"]
    ((1, 3, 2), 8.0)
    """
    v = accepted_vehicle(vehicle)  # refused in the words of every other comfort path
    f = F_FIG9_HZ if f_hz is None else _checks.frequency_grid("f_hz", f_hz)
    s = _speeds("speeds_kmh", speeds_kmh)
    psd = acceleration_psd(point_transfer(v, f), s, track)
    return Fig09Data(np.asarray(f, dtype=float), s, psd, resonance_frequencies(v), track)


@styled
def plot_fig09(data: Fig09Data, *, ax=None):
    """Fig. 9: the PSD at C, B1 and B2 (three rows, shared axes), one line per speed, resonances dotted.

    Parameters
    ----------
    data : Fig09Data
        From :func:`fig09_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = plot_fig09(fig09_data(PAPER_VEHICLE, speeds_kmh=[100.0, 200.0], f_hz=np.linspace(0.5, 20.0, 40)))
    >>> [ax.get_title() for ax in fig.axes]
    ['(a) point C', '(b) point B1', '(c) point B2']
    >>> [len(ax.get_lines()) for ax in fig.axes]  # two speeds and three resonance markers per panel
    [5, 5, 5]
    >>> [t.get_text() for t in fig.legends[0].get_texts()]  # below the panels, clear of the data
    ['100 km/h', '200 km/h', 'carbody modes: 1.17, 1.53, 8 Hz']
    >>> plt.close(fig)
    """
    fig, ax = paper_figure(9, 3, 1, height_in=7.4, ax=ax, sharex=True, sharey=True)
    shades = plt.cm.viridis(np.linspace(0.0, 0.85, data.speed_kmh.size))
    for k, point in enumerate(POINTS):
        for j, speed in enumerate(data.speed_kmh):
            ax[k].loglog(data.f_hz, data.psd[j, k], color=shades[j], lw=1.1, label=f"{speed:.0f} km/h")
        for fr in data.resonances_hz.values():
            ax[k].axvline(fr, color="0.55", ls=":", lw=0.8)
        ax[k].set_title(f"({'abc'[k]}) point {point}")
        ax[k].set_ylabel("PSD ((m/s²)²/(rad/s))")
    ax[-1].set_xlabel("frequency (Hz)")
    ax[-1].set_xlim(data.f_hz[0], data.f_hz[-1])
    ax[0].set_ylim(1e-8, 1.0)
    handles = ax[0].get_lines()[: data.speed_kmh.size]
    resonances = ", ".join(f"{x:.3g}" for x in data.resonances_hz.values())
    handles.append(Line2D([], [], color="0.55", ls=":", lw=0.8, label=f"carbody modes: {resonances} Hz"))
    fig.legend(handles=handles, loc="outside lower center", ncol=3)
    return fig


# --------------------------------------------------------------------------- Fig. 10


@dataclass(frozen=True)
class Fig10Data:
    """The acceleration PSD at the three resonance frequencies against speed (Fig. 10).

    Attributes
    ----------
    speed_kmh : ndarray, shape (n_v,)
    resonances_hz : dict
        The bounce, pitch and bending frequencies of the cut.
    psd : ndarray, shape (n_v, 3, 3)
        PSD [(m/s²)²/(rad/s)], axes (speed, point C/B1/B2, resonance bounce/pitch/bending).
    families : dict
        Resonance name -> the filtering velocities (eqs. 28–31) at that frequency, ``n <= n_max``.
    transfer : PointTransfer
        The solved transfer at the three frequencies.
    track : str
    n_max : int
        Largest ``n`` of ``families``.

    Examples
    --------
    >>> d = fig10_data(PAPER_VEHICLE, speeds_kmh=[100.0, 200.0])
    >>> d.psd.shape, d.n_max  # (speed, point, resonance)
    ((2, 3, 3), 30)
    >>> [(f.equation, round(float(f.speed_kmh[0]), 1)) for f in d.families["bending"]][2:]  # eqs. (30)-(31) at 8 Hz
    [(30, 1094.4), (31, 547.2)]
    """

    speed_kmh: NDArray[np.float64]
    resonances_hz: dict[str, float]
    psd: NDArray[np.float64]
    families: dict[str, tuple[FilterFamily, ...]]
    transfer: PointTransfer
    track: str
    n_max: int

    def curve(self, point: str, mode: str) -> NDArray[np.float64]:
        """The PSD at ``point`` at the frequency of ``mode`` against speed.

        Parameters
        ----------
        point : {"C", "B1", "B2"}
        mode : {"bounce", "pitch", "bending"}

        Returns
        -------
        ndarray, shape (n_v,)
            PSD [(m/s²)²/(rad/s)].

        Raises
        ------
        ValueError
            If ``point`` or ``mode`` is not one of those listed.

        Examples
        --------
        >>> d = fig10_data(PAPER_VEHICLE, speeds_kmh=[200.0])
        >>> at_c, at_b1 = d.curve("C", "pitch"), d.curve("B1", "pitch")
        >>> at_c.shape, bool(at_b1[0] > 100 * at_c[0])  # pitch hardly moves the centre C
        ((1,), True)
        """
        return self.psd[:, _choice(POINTS, point, "point"), _choice(_MODES, mode, "mode")]

    def label(self, point: str, mode: str) -> str:
        """``"C, 1.17 Hz"``: the point and the frequency of a curve.

        Parameters
        ----------
        point : str
            Written as given.
        mode : {"bounce", "pitch", "bending"}

        Returns
        -------
        str

        Raises
        ------
        ValueError
            If ``mode`` is not a key of ``resonances_hz``.

        Examples
        --------
        >>> d = fig10_data(PAPER_VEHICLE, speeds_kmh=[100.0])
        >>> d.label("B1", "pitch"), d.label("C", "bending")
        ('B1, 1.53 Hz', 'C, 8 Hz')
        """
        _choice(tuple(self.resonances_hz), mode, "mode")
        return f"{point}, {self.resonances_hz[mode]:.3g} Hz"

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """``speed_kmh`` and one PSD column per curve of the figure (``CURVES_FIG10``).

        Returns
        -------
        dict of str to ndarray
            ``speed_kmh, psd_C_bounce_m2s4_per_rads, psd_B1_pitch_m2s4_per_rads,
            psd_B2_pitch_m2s4_per_rads, psd_C_bending_m2s4_per_rads``, each of length ``n_v``.

        Examples
        --------
        >>> d = fig10_data(PAPER_VEHICLE, speeds_kmh=[100.0, 200.0])
        >>> cols = d.columns()
        >>> len(cols), bool(np.all(cols["psd_B2_pitch_m2s4_per_rads"] == d.curve("B2", "pitch")))
        (5, True)
        """
        cols = {"speed_kmh": self.speed_kmh}
        for point, mode in CURVES_FIG10:
            cols[f"psd_{point}_{mode}_m2s4_per_rads"] = self.curve(point, mode)
        return cols


def fig10_data(
    vehicle: Vehicle,
    *,
    track: str = "low",
    speeds_kmh: Sequence[float] | None = None,
    freq: Mapping[str, float] | None = None,
    n_max: int | None = None,
) -> Fig10Data:
    """The PSD at the carbody resonance frequencies against speed (Fig. 10).

    Parameters
    ----------
    vehicle : Vehicle
    track : {"low", "high"}
    speeds_kmh : sequence of float, optional
        Default :data:`SPEEDS_FIG10_KMH`.
    freq : mapping, optional
        ``{"bounce", "pitch", "bending"}`` frequencies [Hz]; default
        :func:`railride.paper.resonance_frequencies` of the vehicle.
    n_max : int, optional
        Largest ``n`` of the filtering velocities; default :data:`N_MAX`, or more where every family at the
        bending frequency needs more to reach below the lowest speed (:func:`railride.geometric.n_max_below`).

    Returns
    -------
    Fig10Data

    Examples
    --------
    >>> d = fig10_data(PAPER_VEHICLE, speeds_kmh=[100.0, 200.0])
    >>> d.psd.shape, d.label("C", "bounce")
    ((2, 3, 3), 'C, 1.17 Hz')
    >>> stiff = PAPER_VEHICLE.with_bending_frequency(12.0)  # its coupled bending mode: 12.1 Hz
    >>> fig10_data(stiff, speeds_kmh=[20.0, 250.0]).n_max  # the first n with 2 a_c f / n < 20 km/h
    42
    """
    v = accepted_vehicle(vehicle)  # refused in the words of every other comfort path
    fr = _resonances(v, freq)
    s = SPEEDS_FIG10_KMH if speeds_kmh is None else _speeds("speeds_kmh", speeds_kmh)
    if n_max is None:
        n_max = n_max_below(v, fr["bending"], float(np.min(s)), at_least=N_MAX)
    # solved at the distinct frequencies in ascending order (a vehicle may pitch below its bounce), then read back
    # in the order of _MODES
    nodes, order = np.unique([fr[m] for m in _MODES], return_inverse=True)
    tr = point_transfer(v, nodes)
    fams = {m: filtering_velocities(v, fr[m], n_max) for m in _MODES}
    psd = acceleration_psd(tr, s, track)[..., order]
    return Fig10Data(np.asarray(s, dtype=float), fr, psd, fams, tr, track, int(n_max))


@styled
def plot_fig10(data: Fig10Data, *, ax=None):
    """Fig. 10: three rows (bounce at C, pitch at B1 and B2, bending at C) against speed, filtering ticks on top.

    Parameters
    ----------
    data : Fig10Data
        From :func:`fig10_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = plot_fig10(fig10_data(PAPER_VEHICLE, speeds_kmh=np.linspace(100.0, 200.0, 11)))
    >>> [ax.get_title() for ax in fig.axes]
    ['(a) bounce frequency 1.17 Hz', '(b) pitch frequency 1.53 Hz', '(c) bending frequency 8 Hz']
    >>> [t.get_text() for t in fig.legends[0].get_texts()]  # one legend, below the panels
    ['PSD at C', 'PSD at B1', 'PSD at B2', 'eq. (28)', 'eq. (29)', 'eq. (30)', 'eq. (31)']
    >>> fig.axes[0].get_xscale()  # the filtering velocities crowd as 1/n: a logarithmic speed axis keeps them apart
    'log'
    >>> plt.close(fig)
    """
    fig, ax = paper_figure(10, 3, 1, height_in=7.8, ax=ax, sharex=True)
    lo, hi = float(data.speed_kmh[0]), float(data.speed_kmh[-1])
    for axis, (tag, mode) in zip(ax, (("a", "bounce"), ("b", "pitch"), ("c", "bending")), strict=True):
        mark_families(axis, data.families[mode], lo, hi)
        for point, m in CURVES_FIG10:
            if m == mode:
                axis.semilogy(
                    data.speed_kmh,
                    data.curve(point, mode),
                    color=POINT_COLORS[point],
                    lw=1.5,
                    label=f"PSD at {point}",
                )
        axis.set_title(f"({tag}) {mode} frequency {data.resonances_hz[mode]:.3g} Hz")
        axis.set_ylabel("PSD ((m/s²)²/(rad/s))")
        bottom, top = axis.get_ylim()
        axis.set_ylim(bottom, top * 30)  # head room for the rows of ticks
        _log_speed_axis(axis, lo, hi)
    ax[-1].set_xlabel("speed (km/h)")
    handles = {}
    for axis in ax:
        for line in axis.get_lines():
            handles.setdefault(line.get_label(), line)
    order = [f"PSD at {p}" for p in POINTS] + [f"eq. ({eq})" for eq in EQUATION_STYLE]
    fig.legend(handles=[handles[k] for k in order if k in handles], loc="outside lower center", ncol=4)
    return fig


# --------------------------------------------------------------------------- Fig. 11


@dataclass(frozen=True)
class Fig11Data:
    """The PSD at C for several carbody bending frequencies (Fig. 11).

    Attributes
    ----------
    bending_hz : ndarray, shape (n_b,)
        The bending frequencies set by the bending stiffness (eq. 9).
    vehicles : tuple of Vehicle
        The vehicle with each of them.
    f_hz : ndarray, shape (n_f,)
    spectrum_speed_kmh : float
        Speed of panel (a).
    spectrum : ndarray, shape (n_b, 3, n_f)
        PSD at C, B1, B2 at ``spectrum_speed_kmh`` (panel a shows C).
    speed_kmh : ndarray, shape (n_v,)
    at_bending : ndarray, shape (n_b, n_v)
        PSD at C at each bending frequency against speed (panel b).
    track : str

    Examples
    --------
    >>> d = fig11_data(PAPER_VEHICLE, bending_hz=[7.0, 10.0], f_hz=[8.0], speeds_kmh=[100.0, 200.0])
    >>> d.spectrum.shape, d.at_bending.shape
    ((2, 3, 1), (2, 2))
    >>> round(d.vehicles[1].bending_stiffness / d.vehicles[0].bending_stiffness, 4)  # EI ~ f_c² (eq. 9): (10/7)²
    2.0408
    """

    bending_hz: NDArray[np.float64]
    vehicles: tuple[Vehicle, ...]
    f_hz: NDArray[np.float64]
    spectrum_speed_kmh: float
    spectrum: NDArray[np.float64]
    speed_kmh: NDArray[np.float64]
    at_bending: NDArray[np.float64]
    track: str

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """Panel (b) in long format: ``bending_hz, speed_kmh, psd_C_at_fc_m2s4_per_rads``.

        Returns
        -------
        dict of str to ndarray
            Each of length ``n_b * n_v``, bending frequency by bending frequency.

        Examples
        --------
        >>> d = fig11_data(PAPER_VEHICLE, bending_hz=[7.0, 10.0], f_hz=[8.0], speeds_kmh=[100.0, 200.0])
        >>> cols = d.columns()
        >>> cols["bending_hz"].tolist(), cols["speed_kmh"].tolist()
        ([7.0, 7.0, 10.0, 10.0], [100.0, 200.0, 100.0, 200.0])
        >>> bool(np.all(cols["psd_C_at_fc_m2s4_per_rads"] == d.at_bending.ravel()))
        True
        """
        n_v = self.speed_kmh.size
        return {
            "bending_hz": np.repeat(self.bending_hz, n_v),
            "speed_kmh": np.tile(self.speed_kmh, self.bending_hz.size),
            "psd_C_at_fc_m2s4_per_rads": self.at_bending.ravel(),
        }


def fig11_data(
    vehicle: Vehicle,
    *,
    bending_hz: Sequence[float] = BENDING_HZ_FIG11,
    track: str = "low",
    spectrum_speed_kmh: float = 250.0,
    f_hz: Sequence[float] | None = None,
    speeds_kmh: Sequence[float] | None = None,
) -> Fig11Data:
    """The PSD at C with the carbody bending frequency set to each of ``bending_hz`` (Fig. 11).

    Parameters
    ----------
    vehicle : Vehicle
        The base vehicle; its bending stiffness is changed (:meth:`Vehicle.with_bending_frequency`).
    bending_hz : sequence of float
        Strictly increasing bending frequencies [Hz]; the paper's 7, 8, 9, 10 Hz by default.
    track : {"low", "high"}
    spectrum_speed_kmh : float
        Speed of the spectra of panel (a) [km/h].
    f_hz, speeds_kmh : sequence of float, optional
        Grids; default :data:`F_FIG9_HZ` and :data:`SPEEDS_FIG10_KMH`.

    Returns
    -------
    Fig11Data

    Examples
    --------
    >>> d = fig11_data(PAPER_VEHICLE, bending_hz=[7.0, 10.0], f_hz=[8.0], speeds_kmh=[100.0, 200.0])
    >>> d.at_bending.shape
    (2, 2)
    """
    v = accepted_vehicle(vehicle)  # the vehicle first: refused in the words of every other comfort path
    fb = _checks.frequency_grid("bending_hz", bending_hz)
    f = F_FIG9_HZ if f_hz is None else _checks.frequency_grid("f_hz", f_hz)
    s = SPEEDS_FIG10_KMH if speeds_kmh is None else _speeds("speeds_kmh", speeds_kmh)
    sp = float(
        _checks.speed_kmh(_checks.scalar("spectrum_speed_kmh", spectrum_speed_kmh, "km/h"), "spectrum_speed_kmh")
    )
    vehicles = tuple(accepted_vehicle(v.with_bending_frequency(float(x))) for x in fb)
    spectrum = np.stack([acceleration_psd(point_transfer(vb, f), sp, track) for vb in vehicles])
    at = np.stack(
        [acceleration_psd(point_transfer(vb, [x]), s, track)[:, 0, 0] for vb, x in zip(vehicles, fb, strict=True)]
    )
    return Fig11Data(fb, vehicles, np.asarray(f, dtype=float), sp, spectrum, np.asarray(s, dtype=float), at, track)


@styled
def plot_fig11(data: Fig11Data, *, ax=None):
    """Fig. 11: (a) the spectrum at C near the bending peak; (b) the PSD at C at the bending frequency vs speed.

    Parameters
    ----------
    data : Fig11Data
        From :func:`fig11_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> d = fig11_data(PAPER_VEHICLE, bending_hz=[7.0, 10.0], f_hz=np.linspace(4.0, 12.0, 9),
    ...                speeds_kmh=[100.0, 150.0, 200.0])
    >>> fig = plot_fig11(d)
    >>> [len(ax.get_lines()) for ax in fig.axes]  # one line per bending frequency in each panel
    [2, 2]
    >>> [t.get_text() for t in fig.legends[0].get_texts()]
    ['$f_c$ = 7 Hz', '$f_c$ = 10 Hz']
    >>> plt.close(fig)
    """
    fig, ax = paper_figure(11, 2, 1, height_in=5.9, ax=ax)
    shades = plt.cm.plasma(np.linspace(0.0, 0.8, data.bending_hz.size))
    for fb, spec, at, col in zip(data.bending_hz, data.spectrum, data.at_bending, shades, strict=True):
        ax[0].semilogy(data.f_hz, spec[0], color=col, label=f"$f_c$ = {fb:g} Hz")
        ax[1].semilogy(data.speed_kmh, at, color=col, label=f"$f_c$ = {fb:g} Hz")
    ax[0].set_xlim(max(data.f_hz[0], data.bending_hz[0] - 3.0), min(data.f_hz[-1], data.bending_hz[-1] + 2.0))
    ax[0].set_ylim(1e-6, 0.1)
    ax[0].set_xlabel("frequency (Hz)")
    ax[0].set_ylabel("PSD ((m/s²)²/(rad/s))")
    ax[0].set_title(f"(a) PSD at C, {data.spectrum_speed_kmh:.0f} km/h")
    fig.legend(handles=ax[0].get_lines(), loc="outside lower center", ncol=min(4, data.bending_hz.size))
    ax[1].set_xlim(max(40.0, data.speed_kmh[0]), data.speed_kmh[-1])
    ax[1].set_xlabel("speed (km/h)")
    ax[1].set_ylabel("PSD at $f_c$ ((m/s²)²/(rad/s))")
    ax[1].set_title("(b) PSD at C at the bending frequency $f_c$")
    return fig


# --------------------------------------------------------------------------- Fig. 12


@dataclass(frozen=True)
class Fig12Data:
    """The comfort index N_MVZ at C, B1, B2 against speed (Fig. 12).

    Attributes
    ----------
    speed_kmh : ndarray, shape (n_v,)
    n_mv : ndarray, shape (3, n_v)
        N_MVZ at C, B1, B2.
    paper_250 : dict or None
        The paper's values at 250 km/h (drawn as circles), only for the vehicle of Table 1.
    transfer : PointTransfer
        The transfer on the grid built for the vehicle and the speeds
        (``comfort_grid(vehicle=vehicle, speed_kmh=speeds)``), reusable for other speeds as high or higher.
    track : str

    Examples
    --------
    >>> d = fig12_data(PAPER_VEHICLE, speeds_kmh=[100.0, 250.0])
    >>> d.n_mv.shape, d.paper_250
    ((3, 2), {'C': 1.91, 'B1': 1.82, 'B2': 1.86})
    >>> print(fig12_data(PAPER_VEHICLE, speeds_kmh=[250.0], track="high").paper_250)  # printed for "low" only
    None
    """

    speed_kmh: NDArray[np.float64]
    n_mv: NDArray[np.float64]
    paper_250: dict[str, float] | None
    transfer: PointTransfer
    track: str

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """The curves of the figure: ``speed_kmh, N_MV_C, N_MV_B1, N_MV_B2``.

        Returns
        -------
        dict of str to ndarray
            Each of length ``n_v``.

        Examples
        --------
        >>> cols = fig12_data(PAPER_VEHICLE, speeds_kmh=[100.0, 250.0]).columns()
        >>> list(cols)
        ['speed_kmh', 'N_MV_C', 'N_MV_B1', 'N_MV_B2']
        >>> [round(float(x), 2) for x in cols["N_MV_C"]]  # comfort worsens with speed
        [0.68, 1.92]
        """
        return {"speed_kmh": self.speed_kmh, **{f"N_MV_{p}": self.n_mv[k] for k, p in enumerate(POINTS)}}


def fig12_data(vehicle: Vehicle, *, track: str = "low", speeds_kmh: Sequence[float] | None = None) -> Fig12Data:
    """The comfort index at C, B1, B2 against speed (Fig. 12, eqs. 26–27).

    Parameters
    ----------
    vehicle : Vehicle
    track : {"low", "high"}
    speeds_kmh : sequence of float, optional
        Default :data:`SPEEDS_FIG12_KMH`.

    Returns
    -------
    Fig12Data

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle.
    ValueError
        For a speed out of range, an unknown track, or a vehicle :func:`railride.comfort_index` refuses.

    Examples
    --------
    >>> d = fig12_data(PAPER_VEHICLE, speeds_kmh=[250.0])
    >>> round(float(d.n_mv[0, 0]), 3), d.paper_250["C"]
    (1.921, 1.91)
    """
    v = accepted_vehicle(vehicle)  # refused in the words of every other comfort path
    s = SPEEDS_FIG12_KMH if speeds_kmh is None else _speeds("speeds_kmh", speeds_kmh)
    tr = point_transfer(v, comfort_grid(vehicle=v, speed_kmh=s))
    ci = comfort_index(tr, s, track)
    n_mv = np.stack([np.atleast_1d(getattr(ci, p)) for p in POINTS])
    paper = None
    if is_paper_vehicle(v) and track == "low":
        paper = {p: printed_value(f"n-mv-{p.lower()}-250") for p in POINTS}
    return Fig12Data(np.asarray(s, dtype=float), n_mv, paper, tr, track)


@styled
def plot_fig12(data: Fig12Data, *, ax=None):
    """Fig. 12: N_MVZ at C, B1, B2 against speed (the paper's values at 250 km/h as circles, Table 1 only).

    Parameters
    ----------
    data : Fig12Data
        From :func:`fig12_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = plot_fig12(fig12_data(PAPER_VEHICLE, speeds_kmh=[100.0, 150.0, 250.0]))
    >>> [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    ['point C', 'point B1', 'point B2', 'paper, 250 km/h']
    >>> plt.close(fig)
    """
    fig, ax = paper_figure(12, height_in=3.3, ax=ax)
    for k, point in enumerate(POINTS):
        ax.plot(data.speed_kmh, data.n_mv[k], color=POINT_COLORS[point], label=f"point {point}")
        if data.paper_250 is not None:
            ax.plot(250.0, data.paper_250[point], "o", mfc="none", color=POINT_COLORS[point], ms=7)
    if data.paper_250 is not None:
        ax.plot([], [], "o", mfc="none", color="0.3", label="paper, 250 km/h")
    ax.set_xlabel("speed (km/h)")
    ax.set_ylabel("comfort index $N_{MVZ}$ (–)")
    ax.set_xlim(data.speed_kmh[0], data.speed_kmh[-1] + 5.0)
    ax.legend(loc="upper left")
    return fig


# --------------------------------------------------------------------------- Fig. 13


@dataclass(frozen=True)
class Fig13Data:
    """N_MVZ at C, B1, B2 against speed for each carbody bending frequency (Fig. 13 cuts it at a few speeds).

    Attributes
    ----------
    bending_hz : ndarray, shape (n_b,)
    speed_kmh : ndarray, shape (n_v,)
    n_mv : ndarray, shape (n_b, 3, n_v)
    cut_speeds_kmh : tuple of float
        The speeds of the curves of Fig. 13.
    lines_kmh : dict
        Equation (30, 31) -> filtering velocities at each bending frequency, shape (n_b, n), ``n <= 8``.
    track : str

    Examples
    --------
    >>> d = fig13_data(PAPER_VEHICLE, bending_hz=[7.0, 10.0], speeds_kmh=[150.0, 250.0], cut_speeds_kmh=[250.0])
    >>> d.n_mv.shape  # (bending frequency, point C/B1/B2, speed)
    (2, 3, 2)
    >>> d.lines_kmh[31].shape, d.lines_kmh[31][:, 0].round(1).tolist()  # eq. (31), n = 1: 2 a_c f_c
    ((2, 8), [478.8, 684.0])
    """

    bending_hz: NDArray[np.float64]
    speed_kmh: NDArray[np.float64]
    n_mv: NDArray[np.float64]
    cut_speeds_kmh: tuple[float, ...]
    lines_kmh: dict[int, NDArray[np.float64]]
    track: str

    def cut(self, speed_kmh: float) -> NDArray[np.float64]:
        """N_MVZ at C, B1, B2 against the bending frequency at the sampled speed nearest ``speed_kmh``.

        Parameters
        ----------
        speed_kmh : float
            Speed [km/h]; the nearest sample of ``self.speed_kmh`` is used (within half a step).

        Returns
        -------
        ndarray, shape (n_b, 3)
            Axes (bending frequency, point C/B1/B2).

        Raises
        ------
        ValueError
            If the speed lies more than half a grid step from every sample.

        Examples
        --------
        >>> d = fig13_data(PAPER_VEHICLE, bending_hz=[7.0, 10.0], speeds_kmh=[150.0, 250.0])
        >>> c = d.cut(250.0)
        >>> c.shape, c[:, 0].round(3).tolist()  # at C the stiffer carbody rides better
        ((2, 3), [2.187, 0.994])
        """
        return self.n_mv[:, :, _node(self.speed_kmh, speed_kmh, "speed_kmh", "km/h")]

    def minima(self, point: str, *, min_prominence: float = 0.001):
        """For each bending frequency, the local minima of N_MVZ against speed at ``point``.

        Parameters
        ----------
        point : {"C", "B1", "B2"}
        min_prominence : float
            Smallest depth of a minimum, in units of N_MVZ (:func:`railride.analysis.local_minima`).

        Returns
        -------
        list of Minima
            One :class:`~railride.analysis.Minima` per bending frequency, in the order of ``bending_hz``.

        Raises
        ------
        ValueError
            If ``point`` is not one of those listed (from :meth:`tuple.index`), or from
            :func:`~railride.analysis.local_minima` (e.g. fewer than three speeds).

        Examples
        --------
        >>> d = fig13_data(PAPER_VEHICLE, bending_hz=[7.0, 8.0], speeds_kmh=np.arange(100.0, 251.0, 10.0))
        >>> [m.x.round(0).tolist() for m in d.minima("C")]  # at C both minima move up with f_c ...
        [[121.0, 172.0], [135.0, 189.0]]
        >>> [m.x.round(0).tolist() for m in d.minima("B2")]  # ... at B2 the one near 120 km/h stays
        [[120.0], [120.0]]
        """
        k = _choice(POINTS, point, "point")
        return [local_minima(self.speed_kmh, c, min_prominence=min_prominence, log=False) for c in self.n_mv[:, k]]

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """The cuts of the figure in long format: ``speed_kmh, bending_hz, N_MV_C, N_MV_B1, N_MV_B2``.

        Returns
        -------
        dict of str to ndarray
            Each of length ``len(cut_speeds_kmh) * n_b``, cut by cut.

        Examples
        --------
        >>> d = fig13_data(PAPER_VEHICLE, bending_hz=[7.0, 10.0], speeds_kmh=[150.0, 250.0],
        ...                cut_speeds_kmh=[150.0, 250.0])
        >>> cols = d.columns()
        >>> cols["speed_kmh"].tolist(), cols["bending_hz"].tolist()
        ([150.0, 150.0, 250.0, 250.0], [7.0, 10.0, 7.0, 10.0])
        >>> bool(np.all(cols["N_MV_C"][2:] == d.cut(250.0)[:, 0]))
        True
        """
        cuts = [self.cut(s) for s in self.cut_speeds_kmh]
        return {
            "speed_kmh": np.repeat(np.asarray(self.cut_speeds_kmh, dtype=float), self.bending_hz.size),
            "bending_hz": np.tile(self.bending_hz, len(cuts)),
            **{f"N_MV_{p}": np.concatenate([c[:, k] for c in cuts]) for k, p in enumerate(POINTS)},
        }


def fig13_data(
    vehicle: Vehicle,
    *,
    bending_hz: Sequence[float] = BENDING_HZ_FIG13,
    track: str = "low",
    speeds_kmh: Sequence[float] | None = None,
    cut_speeds_kmh: Sequence[float] = (100.0, 150.0, 200.0, 250.0),
) -> Fig13Data:
    """N_MVZ against speed for each bending frequency (Fig. 13), each vehicle solved on a grid built for it.

    Parameters
    ----------
    vehicle : Vehicle
        The base vehicle; its bending stiffness is changed (:meth:`Vehicle.with_bending_frequency`).
    bending_hz : sequence of float
        Strictly increasing bending frequencies [Hz]; default :data:`BENDING_HZ_FIG13`.
    track : {"low", "high"}
    speeds_kmh : sequence of float, optional
        Default :data:`SPEEDS_FIG12_KMH`.
    cut_speeds_kmh : sequence of float
        The speeds drawn in Fig. 13.

    Returns
    -------
    Fig13Data

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle.
    ValueError
        For bending frequencies that are not strictly increasing and in range, a speed out of range, an unknown
        track, or a stiffened vehicle :func:`railride.comfort_index` refuses.

    Examples
    --------
    >>> d = fig13_data(PAPER_VEHICLE, bending_hz=[7.0, 10.0], speeds_kmh=[250.0], cut_speeds_kmh=[250.0])
    >>> [round(float(x), 3) for x in d.cut(250.0)[:, 0]]
    [2.187, 0.994]
    """
    v = accepted_vehicle(vehicle)  # refused in the words of every other comfort path
    fb = _checks.frequency_grid("bending_hz", bending_hz)
    s = SPEEDS_FIG12_KMH if speeds_kmh is None else _speeds("speeds_kmh", speeds_kmh)
    n_mv = np.empty((fb.size, 3, s.size))
    for i, x in enumerate(fb):
        c = comfort_index(v.with_bending_frequency(float(x)), s, track)  # on the grid built for this vehicle
        n_mv[i] = [np.atleast_1d(getattr(c, p)) for p in POINTS]
    lines = {eq: np.array([filtering_family(v, float(x), eq, 8).speed_kmh for x in fb]) for eq in (30, 31)}
    cuts = tuple(float(x) for x in _speeds("cut_speeds_kmh", cut_speeds_kmh))
    return Fig13Data(fb, np.asarray(s, dtype=float), n_mv, cuts, lines, track)


@styled
def plot_fig13(data: Fig13Data, *, ax=None):
    """Fig. 13: N_MVZ at C, B1, B2 (three rows) against the bending frequency, one line per speed.

    Parameters
    ----------
    data : Fig13Data
        From :func:`fig13_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> d = fig13_data(PAPER_VEHICLE, bending_hz=[7.0, 8.0, 10.0], speeds_kmh=[150.0, 250.0],
    ...                cut_speeds_kmh=[150.0, 250.0])
    >>> fig = plot_fig13(d)
    >>> [len(ax.get_lines()) for ax in fig.axes]  # one line per cut speed in each panel
    [2, 2, 2]
    >>> [t.get_text() for t in fig.legends[0].get_texts()]
    ['150 km/h', '250 km/h']
    >>> plt.close(fig)
    """
    fig, ax = paper_figure(13, 3, 1, height_in=6.8, ax=ax, sharex=True, sharey=True)
    shades = plt.cm.viridis(np.linspace(0.0, 0.85, len(data.cut_speeds_kmh)))
    for j, speed in enumerate(data.cut_speeds_kmh):
        cut = data.cut(speed)
        for k in range(3):
            ax[k].plot(data.bending_hz, cut[:, k], "-", color=shades[j], label=f"{speed:.0f} km/h")
    for k, point in enumerate(POINTS):
        ax[k].set_title(f"({'abc'[k]}) point {point}")
        ax[k].set_ylabel("$N_{MVZ}$ (–)")
    ax[-1].set_xlabel("bending frequency (Hz)")
    fig.legend(handles=ax[0].get_lines(), loc="outside lower center", ncol=len(data.cut_speeds_kmh))
    return fig


@styled
def plot_nmv_minima(data: Fig13Data, *, ax=None):
    """The book's map of minima: every local minimum of N_MVZ against speed, per bending frequency and point,
    over the filtering velocities of eqs. (30)–(31) at the bending frequency.

    Marker size grows with the depth of the minimum; the three points are drawn
    slightly apart in bending frequency so that coinciding minima stay visible.

    Parameters
    ----------
    data : Fig13Data
        From :func:`fig13_data`, with at least three speeds.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> d = fig13_data(PAPER_VEHICLE, bending_hz=[7.0, 8.0], speeds_kmh=np.arange(100.0, 251.0, 10.0))
    >>> fig = plot_nmv_minima(d)
    >>> ax = fig.axes[0]
    >>> len(ax.collections), ax.get_xlabel()  # one scatter per bending frequency and point
    (6, 'speed (km/h)')
    >>> [t.get_text() for t in fig.legends[0].get_texts()]  # below the axes, clear of the lines
    ['eq. (30)', 'eq. (31)', 'minimum at C', 'minimum at B1', 'minimum at B2']
    >>> plt.close(fig)
    """
    fig, ax = paper_figure("nmv-minima", height_in=4.4, ax=ax)
    for equation in (30, 31):
        color, ls = EQUATION_STYLE[equation]
        for n, line in enumerate(data.lines_kmh[equation].T):
            ax.plot(line, data.bending_hz, ls=ls, color=color, lw=0.9, label=f"eq. ({equation})" if n == 0 else None)
    for k, point in enumerate(POINTS):
        for i, (fb, m) in enumerate(zip(data.bending_hz, data.minima(point), strict=True)):
            ax.scatter(
                m.x,
                np.full(len(m), fb) + 0.025 * (k - 1),
                s=8 + 150 * m.prominence,
                color=POINT_COLORS[point],
                zorder=3,
                label=f"minimum at {point}" if i == 0 else None,
            )
    ax.set_xlim(data.speed_kmh[0], data.speed_kmh[-1])
    ax.set_ylim(data.bending_hz[0] - 0.1, data.bending_hz[-1] + 0.1)
    ax.set_xlabel("speed (km/h)")
    ax.set_ylabel("bending frequency (Hz)")
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=3)
    return fig


FIGURES: dict[str, PaperFigure] = {
    "fig09": PaperFigure("fig09", PAPER_ITEMS["fig-9"], fig09_data, plot_fig09),
    "fig10": PaperFigure("fig10", PAPER_ITEMS["fig-10"], fig10_data, plot_fig10),
    "fig11": PaperFigure("fig11", PAPER_ITEMS["fig-11"], fig11_data, plot_fig11),
    "fig12": PaperFigure("fig12", PAPER_ITEMS["fig-12"], fig12_data, plot_fig12),
    "fig13": PaperFigure("fig13", PAPER_ITEMS["fig-13"], fig13_data, plot_fig13),
}
"""The paper's figures this module reproduces, by key (``"figNN"``)."""

BOOK_FIGURES: dict[str, PaperFigure] = {
    "nmv-minima": PaperFigure(
        "nmv-minima", "Minima of N_MVZ against the bending frequency", fig13_data, plot_nmv_minima
    ),
}
"""The book's own figures in this chapter (not in the paper), by key."""
