"""The partial ride comfort index N_MVZ of EN 12299 (paper eqs. 26–27) and the comfort classes of Table 2.

The acceleration PSD at each point is weighted with ``W_ab`` of EN 12299
(:mod:`railride.weighting`) and integrated over the point's band.

Under the paper's Gaussian hypothesis the 95 % quantile of the weighted rms is
``Phi⁻¹(0.95) ≈ 1.645`` times it, and ``N_MVZ = 6 a_95`` (eqs. 26–27).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.special import ndtri

from railride import _checks
from railride._checks import band, positive_scalar
from railride.response import (
    DEFAULT_STEP_HZ,
    POINTS,
    PointTransfer,
    acceleration_psd,
    band_integrals,
    band_weights,
    check_damped,
    modal_resonances,
    resolved_transfer,
    resolving_grid,
)
from railride.track import track_coefficient
from railride.vehicle import Vehicle, checked_vehicle
from railride.weighting import EN12299_WB, WeightingConstants, weighting_gain

DEFAULT_BANDS_HZ = {"C": (0.5, 10.0), "B1": (0.5, 20.0), "B2": (0.5, 20.0)}
"""Integration bands of eqs. (26)–(27): 0.5–10 Hz at the centre, 0.5–20 Hz above the bogies."""

MAX_DF_HZ = _checks.STEP_RANGE_HZ[1]
"""Coarsest frequency spacing accepted for N_MVZ [Hz]: coarser grids miss the resonance peaks and the
filtering notches (on a 0.5 Hz grid the index is off by several per cent)."""


def _checked_bands(bands_hz: object) -> dict[str, tuple[float, float]]:
    if not isinstance(bands_hz, dict):
        raise TypeError(f"bands_hz must be a dict giving a band for each of {POINTS}, got {_checks.show(bands_hz)}")
    if set(bands_hz) != set(POINTS):
        raise ValueError(
            f"bands_hz must give a band for each of {POINTS}, got {_checks.show(sorted(map(str, bands_hz)))}"
        )
    out = {}
    for name in POINTS:
        edges = bands_hz[name]
        if not isinstance(edges, (tuple, list)):
            raise TypeError(f"band of {name} must be a pair (lower, upper) in Hz, got {_checks.show(edges)}")
        if len(edges) != 2:
            raise ValueError(f"band of {name} must be a pair (lower, upper) in Hz, got {_checks.show(edges)}")
        out[name] = band(name, *edges)
    return out


def checked_step(df_hz: object) -> float:
    """The grid spacing ``df_hz`` [Hz] of every integrating path, within :data:`~railride._checks.STEP_RANGE_HZ`.

    One rule for N_MVZ, Sperling's W_z and the standard method's sigma: at most
    :data:`MAX_DF_HZ` (coarser grids miss the resonance peaks), at least 1e-4 Hz
    (the node budget, :data:`~railride._checks.MAX_NODES`).

    Parameters
    ----------
    df_hz : float
        Largest spacing of the starting grid [Hz].

    Returns
    -------
    float

    Raises
    ------
    TypeError
        If ``df_hz`` is not one real number.
    ValueError
        If it is not finite, or outside 1e-4–0.1 Hz.
    """
    step = positive_scalar("df_hz", df_hz, "Hz")
    if step > MAX_DF_HZ:
        raise ValueError(f"df_hz must be at most {MAX_DF_HZ} Hz to resolve the response, got {step!r}")
    if step < _checks.STEP_RANGE_HZ[0]:
        raise ValueError(
            f"df_hz must be at least {_checks.STEP_RANGE_HZ[0]:g} Hz (finer grids exceed the node budget of one "
            f"call), got {step!r}"
        )
    return step


def comfort_grid(
    bands_hz: dict[str, tuple[float, float]] = DEFAULT_BANDS_HZ,
    df_hz: float = DEFAULT_STEP_HZ,
    *,
    vehicle: Vehicle | None = None,
    speed_kmh: ArrayLike | None = None,
    weighting: WeightingConstants = EN12299_WB,
) -> NDArray[np.float64]:
    """Frequency grid [Hz] spanning all bands, with every band edge a node and spacing at most ``df_hz``.

    Without a vehicle: evenly spaced between band edges. With ``vehicle``, the
    grid is refined where its modes ask for it (:func:`~railride.response.resolving_grid`:
    at least 4 steps across every half-power width). With ``speed_kmh`` as
    well, it also has at least 4 steps per ripple period of the wheelset
    delays at the lowest speed, and it is halved until halving it once more
    changes N_MVZ by at most 0.05 % (:func:`~railride.response.resolved_transfer`):
    this is the grid :func:`comfort_index` solves a vehicle on.

    Parameters
    ----------
    bands_hz : dict
        ``{"C": (lo, hi), "B1": (lo, hi), "B2": (lo, hi)}`` [Hz], ``lo < hi``.
    df_hz : float
        Largest spacing [Hz], from 1e-5 to :data:`MAX_DF_HZ`.
    vehicle : Vehicle, optional
        Refine for its modes.
    speed_kmh : float or array, optional
        With ``vehicle``: refine for the lowest of these speeds and check the result a posteriori.
    weighting : WeightingConstants
        The weighting of the a-posteriori check.

    Returns
    -------
    ndarray
        Strictly increasing frequencies [Hz], every band edge among them.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle, or ``speed_kmh`` is given without one.
    ValueError
        For a malformed band, a spacing outside 1e-5–0.1 Hz, a speed out of
        range, or a vehicle with an undamped mode.

    Examples
    --------
    >>> from railride import comfort_grid
    >>> f = comfort_grid()
    >>> float(f[0]), float(f[-1]), f.size, bool(10.0 in f)
    (0.5, 20.0, 489, True)
    >>> import railride as rr
    >>> light = rr.PAPER_VEHICLE.replace(secondary_vertical_damping=1e3, primary_vertical_damping=1e3)
    >>> comfort_grid(vehicle=light).size > f.size  # refined around its sharp bounce and pitch resonances
    True
    """
    step = checked_step(df_hz)
    edges = sorted({e for lo, hi in _checked_bands(bands_hz).values() for e in (lo, hi)})
    if vehicle is None:
        if speed_kmh is not None:
            raise TypeError("comfort_grid: speed_kmh needs the vehicle (its wheelbases set the delay ripple)")
        return resolving_grid(edges, step)
    vehicle = checked_vehicle("vehicle", vehicle)
    if speed_kmh is None:
        resonances = modal_resonances(vehicle)
        check_damped(resonances)
        return resolving_grid(edges, step, resonances)
    bands = _checked_bands(bands_hz)
    transfer, _ = resolved_transfer(
        vehicle,
        [bands[k] for k in POINTS],
        speed_kmh,
        step,
        lambda f: weighting_gain(f, "ab", weighting) ** 2,
        "the comfort index",
    )
    return transfer.f_hz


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
    df_hz: float = DEFAULT_STEP_HZ,
    weighting: WeightingConstants = EN12299_WB,
) -> ComfortIndex:
    """Partial ride comfort index ``N_MVZ`` at C, B1, B2 (eqs. 26–27).

    ``N_MVZ = 6 Phi⁻¹(0.95) sqrt((1/pi) ∫ G_k(omega) |H_ab(omega)|² d omega)``
    over each point's band (trapezoid rule on the grid).

    Accuracy is checked before integrating: every mode of the vehicle must be
    damped above :data:`~railride._checks.MIN_DAMPING_RATIO`, and the grid
    must resolve every resonance in the bands (at least 4 steps across its
    half-power width ``2 zeta f_n``) and the ripple of the wheelset delays at
    the lowest speed (at least 4 steps per period). A vehicle is solved on a
    grid built to satisfy both (:func:`comfort_grid`); a transfer whose grid
    does not is refused with the reason.

    Parameters
    ----------
    model : Vehicle or PointTransfer
        A vehicle (its transfer is solved on ``comfort_grid(bands_hz, df_hz,
        vehicle=model, speed_kmh=speed_kmh)``), or a transfer already solved,
        reused across calls for cheap sweeps.
    speed_kmh : float or array
        Running speed(s) [km/h] within :data:`~railride._checks.SPEED_RANGE_KMH` (1–600 km/h).
    track : {"low", "high"}
        Track quality (eq. 2).
    bands_hz : dict
        Band per point [Hz]; defaults to 0.5–10 Hz at C, 0.5–20 Hz at B1/B2.
    df_hz : float
        Coarsest grid spacing when ``model`` is a vehicle (refined where needed).
    weighting : WeightingConstants
        Constants of ``W_ab``.

    Returns
    -------
    ComfortIndex
        N_MVZ at C, B1 and B2; floats for one speed, arrays of the speed's shape otherwise.

    Raises
    ------
    TypeError
        For a model that is neither a Vehicle nor a PointTransfer, speeds of the
        wrong type (bool, str, complex, None, Decimal, a masked array), bands that
        are not a dict of pairs, or a weighting that is not a ``WeightingConstants``.
    ValueError
        For a speed out of range, an unknown track, a malformed band, an
        undamped mode ("mode 'carbody bounce' is undamped …"), or a transfer
        whose grid does not resolve the response.

    Examples
    --------
    >>> import railride as rr
    >>> from railride import comfort_grid, comfort_index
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
        raise TypeError(f"weighting must be a WeightingConstants, got {type(weighting).__name__}")
    speeds = _checks.speed_kmh(speed_kmh)
    track_coefficient(track)  # an unknown track is refused before any solve
    if isinstance(model, Vehicle):
        _, mean_square = resolved_transfer(
            model,
            [bands_hz[k] for k in POINTS],
            speeds,
            checked_step(df_hz),
            lambda f: weighting_gain(f, "ab", weighting) ** 2,
            "the comfort index",
            track,
        )
        mean_square = mean_square.reshape(speeds.shape + (3,))
        return _result(speeds, track, mean_square)
    if not isinstance(model, PointTransfer):
        raise TypeError(f"model must be a Vehicle or a PointTransfer, got {type(model).__name__}")
    f = model.f_hz
    if np.diff(f).max(initial=0.0) > MAX_DF_HZ + 1e-12:
        raise ValueError(f"the transfer's frequency grid is coarser than {MAX_DF_HZ} Hz; solve it on comfort_grid()")
    remedy = (
        "solve the transfer on railride.comfort_grid(vehicle=vehicle, speed_kmh=speeds), or pass the vehicle itself"
    )
    mean_square = band_integrals(
        model,
        speeds,
        track,
        [bands_hz[k] for k in POINTS],
        weighting_gain(f, "ab", weighting) ** 2,
        "the comfort index",
        remedy,
    )
    return _result(speeds, track, mean_square)


def index_on_grid(
    transfer: PointTransfer,
    speed_kmh: ArrayLike,
    track: str = "low",
    bands_hz: dict[str, tuple[float, float]] = DEFAULT_BANDS_HZ,
    weighting: WeightingConstants = EN12299_WB,
) -> ComfortIndex:
    """N_MVZ by the trapezoid rule of :func:`comfort_index` on the transfer's grid, *without* its accuracy checks.

    Only for studies of that accuracy (the grid-convergence table of the book evaluates deliberately coarse
    grids); the inputs are validated and the result is finite, but whether the grid resolves the response is
    exactly what such a study measures, so it is not checked here. Use :func:`comfort_index` for a result.

    Parameters
    ----------
    transfer : PointTransfer
        Solved on a grid that has every band edge as a node.
    speed_kmh : float or array
        Running speed(s) [km/h].
    track : {"low", "high"}
        Track quality (eq. 2).
    bands_hz : dict
        Band per point [Hz].
    weighting : WeightingConstants
        Constants of ``W_ab``.

    Returns
    -------
    ComfortIndex

    Raises
    ------
    TypeError
        If ``transfer`` is not a PointTransfer or ``weighting`` not a WeightingConstants.
    """
    if not isinstance(transfer, PointTransfer):
        raise TypeError(f"transfer must be a PointTransfer, got {type(transfer).__name__}")
    if not isinstance(weighting, WeightingConstants):
        raise TypeError(f"weighting must be a WeightingConstants, got {type(weighting).__name__}")
    bands = _checked_bands(bands_hz)
    speeds = _checks.speed_kmh(speed_kmh)
    f = transfer.f_hz
    weights = np.stack([band_weights(f, *bands[k]) for k in POINTS]) * weighting_gain(f, "ab", weighting) ** 2
    psd = acceleration_psd(transfer, speeds, track)  # (..., 3, n_f)
    out = np.einsum("...kf,kf->...k", psd, weights) / np.pi
    _checks.finite_result("the comfort index", out, lambda: f"speed_kmh = {_checks.show(speed_kmh)}")
    return _result(speeds, track, out)


def _result(speeds: NDArray[np.float64], track: str, mean_square: NDArray[np.float64]) -> ComfortIndex:
    n_mv = 6 * ndtri(0.95) * np.sqrt(mean_square)  # ndtri: the normal quantile, scipy.stats.norm.ppf
    values = {k: (float(n_mv[..., i]) if n_mv.ndim == 1 else n_mv[..., i]) for i, k in enumerate(POINTS)}
    return ComfortIndex(speed_kmh=float(speeds) if speeds.ndim == 0 else speeds, track=track, **values)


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
    TypeError
        If ``n_mv`` is not one real number.
    ValueError
        If ``n_mv`` is negative or not finite.

    Examples
    --------
    >>> from railride import comfort_category
    >>> comfort_category(0.8), comfort_category(1.92), comfort_category(2.0)
    ('very comfortable', 'comfortable', 'medium')
    """
    value = _checks.scalar("comfort index n_mv", n_mv, "")
    if not np.isfinite(value) or value < 0:
        raise ValueError(f"comfort index must be finite and >= 0, got {n_mv!r}")
    return next(label for bound, label in COMFORT_SCALE if value < bound)


@dataclass(frozen=True)
class BandEdgeMode:
    """A carbody mode that lies within its half-power width of an edge of a point's integration band.

    Attributes
    ----------
    point : str
        The point whose band it is (``"C"``, ``"B1"``, ``"B2"``).
    mode : str
        The mode's name (:func:`railride.modes`).
    f_hz : float
        Its natural frequency [Hz].
    edge_hz : float
        The band edge it is near [Hz].
    width_hz : float
        Its half-power width ``2 zeta f`` [Hz].

    Examples
    --------
    >>> from railride import BandEdgeMode
    >>> BandEdgeMode("C", "carbody bending", 10.09, 10.0, 0.78).edge_hz
    10.0
    """

    point: str
    mode: str
    f_hz: float
    edge_hz: float
    width_hz: float

    @property
    def text(self) -> str:
        """The warning in words.

        Examples
        --------
        >>> from railride import BandEdgeMode
        >>> print(BandEdgeMode("C", "carbody bending", 10.09, 10.0, 0.78).text)  # doctest: +ELLIPSIS
        the coupled bending mode (10.09 Hz) lies within its half-power width (0.78 Hz) of the 10 Hz edge of ...
        """
        name = "coupled bending" if self.mode == "carbody bending" else self.mode  # the vehicle's mode, not the beam's
        return (
            f"the {name} mode ({self.f_hz:.2f} Hz) lies within its half-power width ({self.width_hz:.2f} Hz) of "
            f"the {self.edge_hz:g} Hz edge of the band of {self.point}: a small change of the vehicle moves part of "
            "its peak across the edge, and the index with it"
        )


def modes_near_band_edges(
    vehicle: Vehicle, bands_hz: Mapping[str, tuple[float, float]] | None = None
) -> list[BandEdgeMode]:
    """The carbody modes within their half-power width ``2 zeta f`` of an edge of an integration band (eqs. 26-27).

    The index integrates the weighted PSD over a band with hard edges; a carbody resonance (bounce, pitch, bending)
    whose peak straddles an edge makes the index sensitive to where exactly the mode lies (the issue-25 student's
    bending mode at 10.09 Hz, just above C's 10 Hz edge, changes C by 15 % when the carbody is stiffened to 12 Hz).
    The heavily damped bogie modes (damping ratios near 0.35, peaks several Hz wide) are left out: their broad
    peaks straddle some edge for any vehicle and carry little of the carbody's acceleration.

    Parameters
    ----------
    vehicle : Vehicle
    bands_hz : mapping of str to (float, float), optional
        Band per point [Hz]; default :data:`DEFAULT_BANDS_HZ`.

    Returns
    -------
    list of BandEdgeMode
        In point and mode order (empty when no carbody mode is near an edge).

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle.
    ValueError
        For a malformed band.

    Examples
    --------
    >>> import railride as rr
    >>> from railride import modes_near_band_edges
    >>> modes_near_band_edges(rr.PAPER_VEHICLE)  # Table 1: every carbody mode clear of the band edges
    []
    >>> light = rr.PAPER_VEHICLE.replace(carbody_mass=28e3, carbody_inertia=1.61e6, bending_stiffness=3.8813e9)
    >>> [(w.point, w.edge_hz) for w in modes_near_band_edges(light)]
    [('C', 10.0)]
    """
    from railride.modal import modes

    bands = _checked_bands(DEFAULT_BANDS_HZ if bands_hz is None else bands_hz)
    found = [m for m in modes(checked_vehicle("vehicle", vehicle)) if m.name.startswith("carbody")]
    out = []
    for point, (lo, hi) in bands.items():
        for m in found:
            width = 2.0 * m.damping_ratio * m.frequency_hz
            for edge in (lo, hi):
                if abs(m.frequency_hz - edge) <= width:
                    out.append(BandEdgeMode(point, m.name, float(m.frequency_hz), float(edge), float(width)))
    return out
