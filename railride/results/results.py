"""The data of the results chapter: Figs. 9–13 for any vehicle, and what the chapter reads off them (the band of
the highest peak, the minima of the curves, their spread, the minima followed across bending frequencies).

The resonance frequencies at which Figs. 9–10 are cut come from :func:`railride.paper.resonance_frequencies` (the
paper's 1.17, 1.53 and 8 Hz for Table 1, the vehicle's own modes otherwise). Every comfort index is solved on a
grid built for its vehicle (:func:`railride.comfort_grid`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from railride import _checks
from railride.analysis import (
    Minima,
    MinimaChain,
    dominant_band,
    local_minima,
    match_filtering_velocities,
    resonance_bands,
    track_minima,
)
from railride.comfort import comfort_grid, comfort_index
from railride.geometric import FilterFamily, filtering_family, filtering_velocities, n_max_below
from railride.modal import natural_frequencies
from railride.paper import BENDING_HZ, is_paper_vehicle, printed_value, resonance_frequencies, threshold
from railride.response import POINTS, PointTransfer, acceleration_psd, accepted_vehicle, point_transfer
from railride.results.base import Evidence, fine_bending_hz
from railride.vehicle import PAPER_VEHICLE, Vehicle, checked_vehicle  # noqa: F401 (PAPER_VEHICLE: the doctests)

F_FIG9_HZ = np.linspace(0.2, 20.0, 1981)
"""Frequency grid of Figs. 9 and 11 [Hz] (0.01 Hz steps)."""


SPEEDS_FIG10_KMH = np.linspace(20.0, 250.0, 11501)
"""Speed grid of Figs. 10 and 11(b) [km/h]: 0.02 km/h steps, fine enough for the dense low-speed minima at 8 Hz."""


SPEEDS_FIG12_KMH = np.arange(20.0, 250.01, 1.0)
"""Speed grid of Figs. 12 and 13 [km/h]."""


BENDING_HZ_FIG13 = fine_bending_hz(min(BENDING_HZ), max(BENDING_HZ))
"""The bending frequencies of Fig. 13 [Hz]: the paper's 7–10 Hz, in 0.1 Hz steps."""


N_MAX = 30
"""Smallest ``n_max`` of the predicted filtering velocities of Fig. 10 (raised where eqs. (28)–(31) at the bending
frequency need more to reach the lowest speed of the sweep, :func:`railride.geometric.n_max_below`)."""


CURVES_FIG10 = (("C", "bounce"), ("B1", "pitch"), ("B2", "pitch"), ("C", "bending"))
"""The curves of Fig. 10: (point, resonance), each mode at the point where it matters most."""


_MODES = ("bounce", "pitch", "bending")


FIG10_PROMINENCE = threshold("psd-minimum-depth").value
"""Smallest depth of a minimum of the PSD against speed (Figs. 10-11) [decades] (``data/claims/thresholds.toml``)."""


FIG12_PROMINENCE = threshold("comfort-resolution").value
"""Smallest depth of a minimum of the comfort index (Figs. 12-13) [N_MVZ] (``data/claims/thresholds.toml``)."""


LOW_SPLIT_KMH = 80.0
"""The speed up to which the paper calls the three indices very close [km/h]."""


TAIL = 0.2
"""How far past the last speed of a sweep its curves are continued to measure the depth of the minima near its end,
as a fraction of that speed (250 km/h: to 300 km/h): at the top speeds the filtering velocities of eqs. (30)-(31) lie
a factor 1.2-1.25 apart, so the flank beyond a minimum near 250 km/h rises to its next maximum within it."""


def _tail(speed_kmh: NDArray[np.float64]) -> NDArray[np.float64]:
    """The speeds past the last of ``speed_kmh``, on its last step, up to ``(1 + TAIL)`` times it (and the highest
    accepted speed)."""
    if speed_kmh.size < 2:
        return np.empty(0)
    step, top = float(speed_kmh[-1] - speed_kmh[-2]), float(speed_kmh[-1])
    end = min((1.0 + TAIL) * top, _checks.SPEED_RANGE_KMH[1])
    return top + step * np.arange(1, int(np.floor((end - top) / step + 1e-9)) + 1)


def minima_past_end(
    speed_kmh: NDArray[np.float64],
    y: NDArray[np.float64],
    tail_speed_kmh: NDArray[np.float64],
    tail_y: NDArray[np.float64],
    *,
    min_prominence: float,
    log: bool = True,
) -> Minima:
    """The minima of ``y`` against speed within ``speed_kmh``, their depth measured on the curve continued over
    ``tail_speed_kmh`` (:func:`railride.analysis.local_minima`): a minimum near the last speed is as deep as its two
    flanks make it, not as shallow as the end of the sweep would.

    Returns
    -------
    Minima
        Those at or below the last of ``speed_kmh``, indices into ``speed_kmh``.
    """
    x, yy = np.concatenate([speed_kmh, tail_speed_kmh]), np.concatenate([y, tail_y])
    m = local_minima(x, yy, min_prominence=min_prominence, log=log)
    keep = m.x <= speed_kmh[-1]
    return Minima(m.x[keep], m.index[keep], m.value[keep], m.prominence[keep])


def _speeds(name: str, speeds_kmh: object) -> NDArray[np.float64]:
    return np.ravel(_checks.speed_kmh(speeds_kmh, name))


def _resonances(vehicle: Vehicle, freq: Mapping[str, float] | None) -> dict[str, float]:
    out = resonance_frequencies(vehicle) if freq is None else {k: float(freq[k]) for k in _MODES}
    if not all(np.isfinite(v) and v > 0 for v in out.values()):
        raise ValueError(f"resonance frequencies must be finite and > 0 Hz, got {out}")
    return out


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
    """

    f_hz: NDArray[np.float64]
    speed_kmh: NDArray[np.float64]
    psd: NDArray[np.float64]
    resonances_hz: dict[str, float]
    track: str

    def at(self, speed_kmh: float, f_hz: float) -> NDArray[np.float64]:
        """PSD at C, B1, B2 at the sampled speed and frequency nearest the ones given (``ValueError`` beyond half a
        grid step from every sample)."""
        j = _node(self.speed_kmh, speed_kmh, "speed_kmh", "km/h")
        return self.psd[j, :, _node(self.f_hz, f_hz, "f_hz", "Hz")]

    def band_share(self, speed_kmh: float, lo_hz: float, hi_hz: float) -> NDArray[np.float64]:
        """Highest PSD within ``[lo_hz, hi_hz]`` over the highest PSD overall, at C, B1, B2 (1 where the band holds
        the highest peak; ``ValueError`` for a speed off the grid or a band without a sample)."""
        p = self.psd[_node(self.speed_kmh, speed_kmh, "speed_kmh", "km/h")]
        band = (self.f_hz >= lo_hz) & (self.f_hz <= hi_hz)
        if not band.any():
            raise ValueError(f"no frequency of the grid lies in {lo_hz}-{hi_hz} Hz")
        return p[:, band].max(axis=1) / p.max(axis=1)

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """Long format, speed by speed: ``speed_kmh, f_hz, psd_C_m2s4_per_rads, psd_B1_..., psd_B2_...``."""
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
    >>> from railride import PAPER_VEHICLE
    >>> from railride.results import fig09_data
    >>> d = fig09_data(PAPER_VEHICLE, speeds_kmh=[100.0], f_hz=[1.0, 8.0])
    >>> d.psd.shape, d.resonances_hz["bending"]
    ((1, 3, 2), 8.0)
    """
    v = accepted_vehicle(vehicle)  # refused in the words of every other comfort path
    f = F_FIG9_HZ if f_hz is None else _checks.frequency_grid("f_hz", f_hz)
    s = _speeds("speeds_kmh", speeds_kmh)
    psd = acceleration_psd(point_transfer(v, f), s, track)
    return Fig09Data(np.asarray(f, dtype=float), s, psd, resonance_frequencies(v), track)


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
    """

    speed_kmh: NDArray[np.float64]
    resonances_hz: dict[str, float]
    psd: NDArray[np.float64]
    families: dict[str, tuple[FilterFamily, ...]]
    transfer: PointTransfer
    track: str
    n_max: int

    def curve(self, point: str, mode: str) -> NDArray[np.float64]:
        """The PSD [(m/s²)²/(rad/s)] at ``point`` (C, B1, B2) at the frequency of ``mode`` (bounce, pitch, bending)
        against speed; ``ValueError`` for another point or mode."""
        return self.psd[:, _choice(POINTS, point, "point"), _choice(_MODES, mode, "mode")]

    def label(self, point: str, mode: str) -> str:
        """``"C, 1.17 Hz"``: the point and the frequency of a curve."""
        _choice(tuple(self.resonances_hz), mode, "mode")
        return f"{point}, {self.resonances_hz[mode]:.3g} Hz"

    def minima(self, point: str, mode: str, *, min_prominence: float = FIG10_PROMINENCE) -> Minima:
        """The minima of :meth:`curve` at least ``min_prominence`` decades deep, their depth measured on the curve
        continued past the last speed (:func:`minima_past_end`)."""
        y, tail = self.curve(point, mode), _tail(self.speed_kmh)
        node = int(np.argmin(np.abs(self.transfer.f_hz - self.resonances_hz[mode])))  # the frequency of the cut
        extra = acceleration_psd(self.transfer, tail, self.track)[:, POINTS.index(point), node] if tail.size else tail
        return minima_past_end(self.speed_kmh, y, tail, extra, min_prominence=min_prominence, log=True)

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """``speed_kmh`` and one PSD column per curve of the figure (``psd_C_bounce_m2s4_per_rads``, ...)."""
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
    >>> from railride import PAPER_VEHICLE
    >>> from railride.results import fig10_data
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


@dataclass(frozen=True)
class Fig11Data:
    """The PSD at C for several free–free bending frequencies of the carbody (Fig. 11).

    Attributes
    ----------
    bending_hz : ndarray, shape (n_b,)
        The free–free bending frequencies of the carbody beam (eq. 9), each set by the bending stiffness; the
        coupled bending mode of each vehicle lies near, not at, it.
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
    """

    bending_hz: NDArray[np.float64]
    vehicles: tuple[Vehicle, ...]
    f_hz: NDArray[np.float64]
    spectrum_speed_kmh: float
    spectrum: NDArray[np.float64]
    speed_kmh: NDArray[np.float64]
    at_bending: NDArray[np.float64]
    track: str

    def minima(self, i: int, *, min_prominence: float = FIG10_PROMINENCE) -> Minima:
        """The minima of panel (b) for the ``i``-th bending frequency, at least ``min_prominence`` decades deep,
        their depth measured on the curve continued past the last speed (:func:`minima_past_end`)."""
        tail = _tail(self.speed_kmh)
        fb, vb = float(self.bending_hz[i]), self.vehicles[i]
        extra = acceleration_psd(point_transfer(vb, [fb]), tail, self.track)[:, 0, 0] if tail.size else tail
        return minima_past_end(self.speed_kmh, self.at_bending[i], tail, extra, min_prominence=min_prominence)

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """Panel (b) in long format, bending frequency by bending frequency: ``bending_hz, speed_kmh,
        psd_C_at_fc_m2s4_per_rads``."""
        n_v = self.speed_kmh.size
        return {
            "bending_hz": np.repeat(self.bending_hz, n_v),
            "speed_kmh": np.tile(self.speed_kmh, self.bending_hz.size),
            "psd_C_at_fc_m2s4_per_rads": self.at_bending.ravel(),
        }


def fig11_data(
    vehicle: Vehicle,
    *,
    bending_hz: Sequence[float] = BENDING_HZ,
    track: str = "low",
    spectrum_speed_kmh: float = 250.0,
    f_hz: Sequence[float] | None = None,
    speeds_kmh: Sequence[float] | None = None,
) -> Fig11Data:
    """The PSD at C with the free–free bending frequency of the carbody set to each of ``bending_hz`` (Fig. 11).

    Parameters
    ----------
    vehicle : Vehicle
        The base vehicle; its bending stiffness is changed (:meth:`Vehicle.with_bending_frequency`).
    bending_hz : sequence of float
        Strictly increasing free–free bending frequencies (eq. 9) [Hz]; the paper's 7, 8, 9, 10 Hz by default.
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
    >>> from railride import PAPER_VEHICLE
    >>> from railride.results import fig11_data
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
    """

    speed_kmh: NDArray[np.float64]
    n_mv: NDArray[np.float64]
    paper_250: dict[str, float] | None
    transfer: PointTransfer
    track: str

    def minima(self, point: str, *, min_prominence: float = FIG12_PROMINENCE) -> Minima:
        """The minima of the index at ``point`` at least ``min_prominence`` deep (units of N_MVZ), their depth
        measured on the index continued past the last speed (:func:`minima_past_end`; not without a transfer)."""
        k, tail = _choice(POINTS, point, "point"), _tail(self.speed_kmh)
        if self.transfer is None or not tail.size:
            tail = np.empty(0)
        extra = np.atleast_1d(getattr(comfort_index(self.transfer, tail, self.track), point)) if tail.size else tail
        return minima_past_end(self.speed_kmh, self.n_mv[k], tail, extra, min_prominence=min_prominence, log=False)

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """The curves of the figure: ``speed_kmh, N_MV_C, N_MV_B1, N_MV_B2``."""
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
    >>> from railride import PAPER_VEHICLE
    >>> from railride.results import fig12_data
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


@dataclass(frozen=True)
class Fig13Data:
    """N_MVZ at C, B1, B2 against speed for each free–free bending frequency of the carbody (Fig. 13 cuts it at a
    few speeds).

    Attributes
    ----------
    bending_hz : ndarray, shape (n_b,)
        Free–free bending frequencies of the carbody beam (eq. 9) [Hz].
    speed_kmh : ndarray, shape (n_v,)
    n_mv : ndarray, shape (n_b, 3, n_v)
    cut_speeds_kmh : tuple of float
        The speeds of the curves of Fig. 13.
    lines_kmh : dict
        Equation (30, 31) -> filtering velocities at each bending frequency, shape (n_b, n), ``n <= 8``.
    track : str
    tail_speed_kmh : ndarray, shape (n_t,)
        Speeds past the last one, on the same step (:func:`minima_past_end`); empty if not computed.
    tail_n_mv : ndarray, shape (n_b, 3, n_t)
        N_MVZ at them.
    """

    bending_hz: NDArray[np.float64]
    speed_kmh: NDArray[np.float64]
    n_mv: NDArray[np.float64]
    cut_speeds_kmh: tuple[float, ...]
    lines_kmh: dict[int, NDArray[np.float64]]
    track: str
    tail_speed_kmh: NDArray[np.float64] = field(default_factory=lambda: np.empty(0))
    tail_n_mv: NDArray[np.float64] | None = None

    def cut(self, speed_kmh: float) -> NDArray[np.float64]:
        """N_MVZ at C, B1, B2 against the bending frequency, shape (n_b, 3), at the sampled speed nearest
        ``speed_kmh`` (``ValueError`` beyond half a step from every sample)."""
        return self.n_mv[:, :, _node(self.speed_kmh, speed_kmh, "speed_kmh", "km/h")]

    def minima(self, point: str, *, min_prominence: float = FIG12_PROMINENCE) -> list[Minima]:
        """For each bending frequency, the minima of N_MVZ against speed at ``point`` at least ``min_prominence``
        deep, their depth measured on the index continued past the last speed (:func:`minima_past_end`)."""
        k = _choice(POINTS, point, "point")
        tails = self.tail_n_mv[:, k] if self.tail_n_mv is not None else [np.empty(0)] * self.bending_hz.size
        tail_speed = self.tail_speed_kmh if self.tail_n_mv is not None else np.empty(0)
        return [
            minima_past_end(self.speed_kmh, y, tail_speed, t, min_prominence=min_prominence, log=False)
            for y, t in zip(self.n_mv[:, k], tails, strict=True)
        ]

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """The cuts of the figure in long format, cut by cut: ``speed_kmh, bending_hz, N_MV_C, N_MV_B1, N_MV_B2``."""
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
    """N_MVZ against speed for each free–free bending frequency (Fig. 13), each vehicle solved on a grid built for
    it, and continued past the last speed (``tail_n_mv``, for the depth of the minima near it).

    Parameters
    ----------
    vehicle : Vehicle
        The base vehicle; its bending stiffness is changed (:meth:`Vehicle.with_bending_frequency`).
    bending_hz : sequence of float
        Strictly increasing free–free bending frequencies (eq. 9) [Hz]; default :data:`BENDING_HZ_FIG13`.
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
    >>> from railride import PAPER_VEHICLE
    >>> from railride.results import fig13_data
    >>> d = fig13_data(PAPER_VEHICLE, bending_hz=[7.0, 10.0], speeds_kmh=[250.0], cut_speeds_kmh=[250.0])
    >>> [round(float(x), 3) for x in d.cut(250.0)[:, 0]]
    [2.187, 0.994]
    """
    v = accepted_vehicle(vehicle)  # refused in the words of every other comfort path
    fb = _checks.frequency_grid("bending_hz", bending_hz)
    s = SPEEDS_FIG12_KMH if speeds_kmh is None else _speeds("speeds_kmh", speeds_kmh)
    tail = _tail(s)
    n_mv = np.empty((fb.size, 3, s.size + tail.size))
    for i, x in enumerate(fb):
        c = comfort_index(v.with_bending_frequency(float(x)), np.concatenate([s, tail]), track)  # on its own grid
        n_mv[i] = [np.atleast_1d(getattr(c, p)) for p in POINTS]
    lines = {eq: np.array([filtering_family(v, float(x), eq, 8).speed_kmh for x in fb]) for eq in (30, 31)}
    cuts = tuple(float(x) for x in _speeds("cut_speeds_kmh", cut_speeds_kmh))
    main, rest = n_mv[..., : s.size], n_mv[..., s.size :]
    return Fig13Data(fb, np.asarray(s, dtype=float), main, cuts, lines, track, tail, rest)


SCAN_SPEEDS_KMH = tuple(float(x) for x in np.arange(20.0, 250.01, 5.0))
"""Speeds at which the spectra of Fig. 9 are read [km/h]: the paper's 20–250 km/h every 5 km/h."""


def psd_scan(ev: Evidence):
    return ev.compute(fig09_data, track=ev.track, speeds_kmh=SCAN_SPEEDS_KMH)


def dominant_bands(ev: Evidence) -> NDArray[np.str_]:
    """The band of the highest PSD peak at C, B1, B2 at each speed of :data:`SCAN_SPEEDS_KMH`.

    Parameters
    ----------
    ev : Evidence
        The vehicle and what is computed for it.

    Returns
    -------
    ndarray of str, shape (n_speeds, 3)
        ``"bounce"``, ``"pitch"``, ``"bending"`` or ``"other"``
        (:func:`railride.analysis.resonance_bands` of the vehicle's resonance frequencies).

    Examples
    --------
    >>> import railride as rr
    >>> from railride.results import Evidence, dominant_bands
    >>> b = dominant_bands(Evidence(rr.PAPER_VEHICLE))
    >>> b.shape, [int((b[:, 0] == "bounce").sum()), int((b[:, 1] == "pitch").sum())]  # C: bounce; B1: pitch
    ((47, 3), [41, 31])
    """
    scan = psd_scan(ev)
    return dominant_band(scan.f_hz, scan.psd, resonance_bands(ev.frequencies()))


def _minima_columns(curves: Sequence[tuple[str, Minima, Sequence[FilterFamily]]]) -> dict[str, list]:
    names = ("curve", "minimum_kmh", "depth", "equation", "n", "f_hz", "predicted_kmh", "distance_kmh")
    cols: dict[str, list] = {k: [] for k in names}
    for label, minima, families in curves:
        for m, depth in zip(match_filtering_velocities(minima.x, families), minima.prominence, strict=True):
            row = (label, m.speed_kmh, float(depth), m.equation, m.n, m.f_hz, m.predicted_kmh, m.distance_kmh)
            for k, value in zip(names, row, strict=True):
                cols[k].append(value)
    return cols


def fig10_minima(data: Fig10Data, *, min_prominence: float = FIG10_PROMINENCE) -> dict[str, list]:
    """Minima of each curve of Fig. 10 and the nearest filtering velocity at the same frequency.

    Parameters
    ----------
    data : Fig10Data
    min_prominence : float
        Smallest depth of a minimum [decades of the PSD] (:meth:`Fig10Data.minima`).

    Returns
    -------
    dict of str to list
        Columns ``curve`` (``"C, 1.17 Hz"``), ``minimum_kmh, depth`` [decades], ``equation, n, f_hz,
        predicted_kmh, distance_kmh`` (the nearest filtering velocity and ``minimum − predicted``).

    Examples
    --------
    >>> import numpy as np, railride as rr
    >>> from railride.results import fig10_data, fig10_minima
    >>> rows = fig10_minima(fig10_data(rr.PAPER_VEHICLE, speeds_kmh=np.linspace(120.0, 200.0, 801)))
    >>> [(c, e, n) for c, e, n in zip(rows["curve"], rows["equation"], rows["n"]) if c == "C, 1.17 Hz"]
    [('C, 1.17 Hz', 30, 0)]
    """
    found = [(p, m, data.minima(p, m, min_prominence=min_prominence)) for p, m in CURVES_FIG10]
    return _minima_columns([(data.label(p, m), minima, data.families[m]) for p, m, minima in found])


def comfort_minima(
    data: Fig12Data, families: Sequence[FilterFamily], *, min_prominence: float = FIG12_PROMINENCE
) -> dict[str, list]:
    """Local minima of N_MVZ against speed at C, B1, B2 (Fig. 12) and the nearest filtering velocity among
    ``families``.

    Parameters
    ----------
    data : Fig12Data
    families : sequence of FilterFamily
        Predicted velocities, e.g. at the bounce, pitch and bending frequencies.
    min_prominence : float
        Smallest depth of a minimum [units of N_MVZ] (:meth:`Fig12Data.minima`).

    Returns
    -------
    dict of str to list
        Columns as :func:`fig10_minima`, ``curve`` naming the point.

    Examples
    --------
    >>> import numpy as np, railride as rr
    >>> from railride.results import comfort_minima
    >>> from railride.results.results import Fig12Data
    >>> v = np.linspace(20.0, 80.0, 61)
    >>> curve = 1.0 + 0.02 * np.cos(2 * np.pi * v / 30.0)  # minima at 45 and 75 km/h
    >>> d = Fig12Data(v, np.stack([curve] * 3), None, None, "low")
    >>> rows = comfort_minima(d, rr.filtering_velocities(rr.PAPER_VEHICLE, 8.0))
    >>> rows["curve"], [round(x, 1) for x in rows["minimum_kmh"][:2]]
    (['C', 'C', 'B1', 'B1', 'B2', 'B2'], [45.0, 75.0])
    """
    return _minima_columns([(p, data.minima(p, min_prominence=min_prominence), families) for p in POINTS])


@dataclass(frozen=True)
class ComfortSpread:
    """How far apart the indices at C, B1 and B2 are, up to a speed and above it (:func:`comfort_spread`).

    Attributes
    ----------
    split_kmh : float
        Speeds up to it are "low" [km/h].
    low, low_at_kmh : float
        The largest difference (highest minus lowest of the three) up to ``split_kmh`` [N_MVZ], and where [km/h].
    high, high_at_kmh : float
        The same above ``split_kmh``.
    relative_low, relative_low_at_kmh : float
        The largest difference up to ``split_kmh`` relative to the mean of the three, and where.
    bogie_top_share : float
        Share of the speeds above ``split_kmh`` at which B1 or B2 has the highest index.
    n_high : int
        How many speeds lie above ``split_kmh``.
    """

    split_kmh: float
    low: float
    low_at_kmh: float
    high: float
    high_at_kmh: float
    relative_low: float
    relative_low_at_kmh: float
    bogie_top_share: float
    n_high: int


def comfort_spread(data: Fig12Data, *, split_kmh: float = LOW_SPLIT_KMH) -> ComfortSpread:
    """How far apart the indices at C, B1 and B2 are, up to ``split_kmh`` and above it (the reading of Fig. 12).

    Parameters
    ----------
    data : Fig12Data
    split_kmh : float
        Speeds up to it count as "low" [km/h].

    Returns
    -------
    ComfortSpread

    Raises
    ------
    ValueError
        If either side of ``split_kmh`` holds no speed.

    Examples
    --------
    >>> import numpy as np
    >>> from railride.results import comfort_spread
    >>> from railride.results.results import Fig12Data
    >>> n = np.array([[1.0, 1.0, 1.0, 2.0], [1.2, 1.0, 1.5, 1.0], [1.0, 1.0, 1.2, 2.5]])
    >>> s = comfort_spread(Fig12Data(np.array([20.0, 80.0, 100.0, 200.0]), n, None, None, "low"))
    >>> round(s.low, 3), s.low_at_kmh, s.high, s.bogie_top_share
    (0.2, 20.0, 1.5, 1.0)
    """
    v, n = data.speed_kmh, data.n_mv
    low, high = v <= split_kmh, v > split_kmh
    if not (low.any() and high.any()):
        raise ValueError(f"the speeds must lie on both sides of split_kmh = {split_kmh}")
    spread = n.max(axis=0) - n.min(axis=0)
    rel = spread / n.mean(axis=0)
    i_low = int(np.argmax(np.where(low, spread, -np.inf)))
    i_rel = int(np.argmax(np.where(low, rel, -np.inf)))
    i_high = int(np.argmax(np.where(high, spread, -np.inf)))
    return ComfortSpread(
        split_kmh=float(split_kmh),
        low=float(spread[i_low]),
        low_at_kmh=float(v[i_low]),
        high=float(spread[i_high]),
        high_at_kmh=float(v[i_high]),
        relative_low=float(rel[i_rel]),
        relative_low_at_kmh=float(v[i_rel]),
        bogie_top_share=float(np.mean(np.argmax(n[:, high], axis=0) > 0)),
        n_high=int(high.sum()),
    )


def bending_frequency_table(data: Fig11Data, *, min_prominence: float = FIG10_PROMINENCE) -> dict[str, list]:
    """One row per free–free bending frequency of Fig. 11: stiffness, coupled mode, peaks, the highest minimum of
    panel (b).

    Parameters
    ----------
    data : Fig11Data
    min_prominence : float
        Smallest depth of a minimum of panel (b) [decades] (:meth:`Fig11Data.minima`).

    Returns
    -------
    dict of str to list
        Columns ``bending_hz`` (free–free, eq. 9), ``ei_Nm2``, ``coupled_hz`` (the vehicle's coupled bending
        mode), ``peak_psd_near_fc`` (the highest PSD at C within ±1 Hz of ``f_c`` at the speed of panel a),
        ``max_psd_at_fc`` (the largest PSD at C at ``f_c`` over the speeds), ``top_minimum_kmh, top_depth`` (the
        highest minimum of panel b; ``nan`` if there is none), ``v30_n2_kmh`` (eq. 30, ``n = 2`` at ``f_c``, which
        scales with it).

    Examples
    --------
    >>> import numpy as np, railride as rr
    >>> from railride.results import bending_frequency_table, fig11_data
    >>> t = bending_frequency_table(fig11_data(rr.PAPER_VEHICLE, bending_hz=[8.0], f_hz=[8.0],
    ...                                        speeds_kmh=np.linspace(150.0, 250.0, 2001)))
    >>> round(t["top_minimum_kmh"][0], 1), round(t["v30_n2_kmh"][0], 1), round(t["coupled_hz"][0], 2)
    (202.7, 218.9, 8.08)
    """
    rows: dict[str, list] = {}
    for i, (fb, vb, spec, at) in enumerate(
        zip(data.bending_hz, data.vehicles, data.spectrum, data.at_bending, strict=True)
    ):
        near = (data.f_hz >= fb - 1.0) & (data.f_hz <= fb + 1.0)
        minima = data.minima(i, min_prominence=min_prominence)
        v30 = next(f for f in filtering_velocities(vb, float(fb), 2) if f.equation == 30)
        for name, value in (
            ("bending_hz", float(fb)),
            ("ei_Nm2", vb.bending_stiffness),
            ("coupled_hz", float(natural_frequencies(vb)["carbody bending"])),
            ("peak_psd_near_fc", float(spec[0][near].max()) if near.any() else np.nan),
            ("max_psd_at_fc", float(at.max())),
            ("top_minimum_kmh", float(minima.x[-1]) if len(minima) else np.nan),
            ("top_depth", float(minima.prominence[-1]) if len(minima) else np.nan),
            ("v30_n2_kmh", float(v30.speed_kmh[2])),
        ):
            rows.setdefault(name, []).append(value)
    return rows


def minima_chains(
    data: Fig13Data, *, rel_tol: float = 0.03, min_span_hz: float = 0.999, min_prominence: float = FIG12_PROMINENCE
) -> dict[str, list[MinimaChain]]:
    """The minima of N_MVZ followed across the bending frequencies (:func:`railride.analysis.track_minima`).

    Parameters
    ----------
    data : Fig13Data
    rel_tol : float
        Largest relative step of a minimum from one bending frequency to the next.
    min_span_hz : float
        Keep only chains followed over at least this range of bending frequency [Hz].
    min_prominence : float
        Smallest depth of a minimum [units of N_MVZ] (:meth:`Fig13Data.minima`).

    Returns
    -------
    dict
        Point -> its chains.

    Examples
    --------
    >>> import numpy as np, railride as rr
    >>> from railride.results import fig13_data, minima_chains
    >>> d = fig13_data(rr.PAPER_VEHICLE, bending_hz=[7.9, 8.0, 8.1], speeds_kmh=np.arange(115.0, 160.0))
    >>> [(len(c), round(c.rate, 2)) for c in minima_chains(d, min_span_hz=0.15)["C"]]
    [(3, 0.93)]
    """
    out = {}
    for point in POINTS:
        minima = data.minima(point, min_prominence=min_prominence)
        chains = track_minima(data.bending_hz, [m.x for m in minima], rel_tol=rel_tol)
        out[point] = [c for c in chains if c.span >= min_span_hz]
    return out


def minima_chain_columns(chains: Mapping[str, Sequence[MinimaChain]], rigid: Sequence[FilterFamily]) -> dict:
    """Each chain of :func:`minima_chains` as a table row, with the nearest rigid-body filtering velocity.

    Columns ``point, fc_first_hz, fc_last_hz, speed_first_kmh, speed_last_kmh, speed_mean_kmh, rate, equation, n,
    f_hz, predicted_kmh, distance_kmh`` (``rigid``: the filtering velocities at the bounce and pitch frequencies,
    matched to each chain's mean speed).
    """
    names = ("point", "fc_first_hz", "fc_last_hz", "speed_first_kmh", "speed_last_kmh", "speed_mean_kmh", "rate")
    names += ("equation", "n", "f_hz", "predicted_kmh", "distance_kmh")
    cols: dict[str, list] = {k: [] for k in names}
    for point, point_chains in chains.items():
        for ch in point_chains:
            mean = float(ch.x.mean())
            (m,) = match_filtering_velocities([mean], rigid)
            row = (point, float(ch.parameter[0]), float(ch.parameter[-1]), float(ch.x[0]), float(ch.x[-1]), mean)
            row += (round(ch.rate, 2), m.equation, m.n, m.f_hz, m.predicted_kmh, m.distance_kmh)
            for name, value in zip(names, row, strict=True):
                cols[name].append(value)
    return cols
