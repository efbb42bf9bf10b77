"""Geometric filtering velocities of the bogie and carbody wheelbases (paper eqs. 28–31).

Over a harmonic irregularity of wavelength ``V / f``, two wheelsets a distance
``2a`` apart see inputs whose sum (the *bounce* of the plane through them)
vanishes when ``2a`` is an odd number of half wavelengths, and whose
difference (the *pitch*) vanishes when it is a whole number of wavelengths:

* bounce filtered at ``V = 4 a f / (2n + 1)``, ``n = 0, 1, …`` (eqs. 28, 30);
* pitch filtered at ``V = 2 a f / n``, ``n = 1, 2, …`` (eqs. 29, 31).

For the carbody wheelbase ``2 a_c`` the "bounce" and "pitch" are those of the
pair of bogie planes: eq. (30) filters their symmetrical bounce and
antisymmetrical pitch, eq. (31) their antisymmetrical bounce and symmetrical
pitch (the paper prints the label of eq. 30 for both; see the errata).

The kinematics behind the formulas are here too: :func:`wheelset_phases` gives
the phase ``omega d_j / V`` by which wheelset ``j`` leads the carbody centre
over one harmonic (eq. 1), :func:`plane_inputs` the bounce and pitch of the
wheelset planes it produces (:data:`PLANE_MOTIONS`), and
:func:`filtering_check` how much of each plane motion is left at the
filtering velocities of each equation (zero for the motions
:data:`FILTERED_MOTIONS` says it filters).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from railride import _checks
from railride._checks import KMH, positive_array
from railride.vehicle import Vehicle, checked_vehicle

N_MAX_LIMIT = _checks.N_MAX_RANGE[1]
"""Largest ``n_max`` accepted (the paper uses 15); see :data:`railride._checks.N_MAX_RANGE`."""


@dataclass(frozen=True)
class FilterFamily:
    """Filtering velocities of one equation at one frequency.

    ``speed_kmh[i]`` belongs to ``n[i]``; the velocities decrease with ``n``.

    Attributes
    ----------
    equation : int
        Paper equation number, 28 to 31.
    wheelbase : str
        ``"bogie"`` (``2 a_b``) or ``"carbody"`` (``2 a_c``).
    motions : str
        The motions this family filters, in words.
    f_hz : float
        Excitation frequency [Hz].
    n : ndarray of int
        Order ``n`` of each velocity (from 0 for eqs. 28 and 30, from 1 for eqs. 29 and 31).
    speed_kmh : ndarray
        Filtering velocity for each ``n`` [km/h].

    Examples
    --------
    >>> import railride as rr
    >>> fam = rr.filtering_velocities(rr.PAPER_VEHICLE, 8.0, n_max=3)[0]
    >>> fam.equation, fam.wheelbase, fam.n.tolist(), fam.speed_kmh.round(1).tolist()
    (28, 'bogie', [0, 1, 2, 3], [147.5, 49.2, 29.5, 21.1])
    """

    equation: int
    wheelbase: str
    motions: str
    f_hz: float
    n: NDArray[np.int64]
    speed_kmh: NDArray[np.float64]


_FAMILIES = (
    (28, "bogie", "symmetrical and antisymmetrical bounce", "odd"),
    (29, "bogie", "symmetrical and antisymmetrical pitch", "whole"),
    (30, "carbody", "symmetrical bounce and antisymmetrical pitch", "odd"),
    (31, "carbody", "antisymmetrical bounce and symmetrical pitch", "whole"),
)


def filtering_velocities(vehicle: Vehicle, f_hz: float, n_max: int = 15) -> tuple[FilterFamily, ...]:
    """The four families of filtering velocities (eqs. 28–31) at frequency ``f_hz``.

    Parameters
    ----------
    vehicle : Vehicle
        Supplies the half wheelbases ``a_b`` and ``a_c``.
    f_hz : float
        Excitation frequency [Hz], > 0.
    n_max : int
        Largest ``n``; eqs. (28), (30) use ``n = 0 … n_max``, eqs. (29), (31) ``n = 1 … n_max``.

    Returns
    -------
    tuple of FilterFamily
        The families of eqs. (28), (29), (30), (31), in this order.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle, ``f_hz`` not one real number or ``n_max`` not an int (a bool is refused).
    ValueError
        If ``f_hz`` is outside :data:`~railride._checks.FREQUENCY_RANGE_HZ` or ``n_max`` outside 1 to
        :data:`N_MAX_LIMIT`.

    Examples
    --------
    >>> import railride as rr
    >>> from railride import filtering_velocities
    >>> for fam in filtering_velocities(rr.PAPER_VEHICLE, 1.17, n_max=2):
    ...     print(fam.equation, fam.wheelbase, fam.speed_kmh.round(1))
    28 bogie [21.6  7.2  4.3]
    29 bogie [10.8  5.4]
    30 carbody [160.1  53.4  32. ]
    31 carbody [80. 40.]
    """
    vehicle = checked_vehicle("vehicle", vehicle)
    f = _checks.frequency_scalar("f_hz", f_hz)
    n_max = _checks.whole_number("n_max", n_max, _checks.N_MAX_RANGE)
    out = []
    for eq, wheelbase, motions, kind in _FAMILIES:
        a = vehicle.a_b if wheelbase == "bogie" else vehicle.a_c
        if kind == "odd":
            n = np.arange(0, n_max + 1)
            v = 4 * a * f / (2 * n + 1)
        else:
            n = np.arange(1, n_max + 1)
            v = 2 * a * f / n
        _checks.finite_result(f"the filtering velocities of eq. ({eq})", v, f"f_hz = {f!r} Hz")
        out.append(FilterFamily(eq, wheelbase, motions, f, n, v / KMH))
    return tuple(out)


def filtering_family(vehicle: Vehicle, f_hz: float, equation: int, n_max: int = 15) -> FilterFamily:
    """The one family of :func:`filtering_velocities` that belongs to ``equation`` (28, 29, 30 or 31).

    Parameters
    ----------
    vehicle : Vehicle
    f_hz : float
        Excitation frequency [Hz].
    equation : {28, 29, 30, 31}
        The equation of the paper.
    n_max : int
        Largest ``n``.

    Returns
    -------
    FilterFamily

    Raises
    ------
    ValueError
        For an equation other than 28–31, or as :func:`filtering_velocities`.
    """
    by_equation = {fam.equation: fam for fam in filtering_velocities(vehicle, f_hz, n_max)}
    if equation not in by_equation:
        raise ValueError(f"equation must be one of {sorted(by_equation)}, got {_checks.show(equation)}")
    return by_equation[equation]


PLANE_MOTIONS: dict[str, tuple[int, int, int, int]] = {
    "front bogie bounce": (1, 1, 0, 0),
    "front bogie pitch": (1, -1, 0, 0),
    "rear bogie bounce": (0, 0, 1, 1),
    "rear bogie pitch": (0, 0, 1, -1),
    "symmetrical bounce": (1, 1, 1, 1),
    "antisymmetrical bounce": (1, 1, -1, -1),
    "symmetrical pitch": (1, -1, -1, 1),
    "antisymmetrical pitch": (1, -1, 1, -1),
}
"""Motions of the wheelset planes (Figs. 4–6) as the signs they give wheelsets 1–4 (front to rear).

A bogie plane bounces when its two wheelsets move together and pitches when
they move apart; the two bogie planes bounce (or pitch) symmetrically when
the pattern is mirror-symmetric about the carbody centre, antisymmetrically
when it is mirror-antisymmetric.
"""

FILTERED_MOTIONS: dict[int, tuple[str, ...]] = {
    28: ("front bogie bounce", "rear bogie bounce", "symmetrical bounce", "antisymmetrical bounce"),
    29: ("front bogie pitch", "rear bogie pitch", "symmetrical pitch", "antisymmetrical pitch"),
    30: ("symmetrical bounce", "antisymmetrical pitch"),
    31: ("antisymmetrical bounce", "symmetrical pitch"),
}
"""The plane motions (keys of :data:`PLANE_MOTIONS`) each of eqs. (28)–(31) filters (eq. 31: see the errata)."""


def _offsets(vehicle_or_offsets: Vehicle | ArrayLike) -> NDArray[np.float64]:
    if isinstance(vehicle_or_offsets, Vehicle):
        return np.array(vehicle_or_offsets.wheelset_offsets)
    try:
        d = np.asarray(vehicle_or_offsets, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(
            f"vehicle_or_offsets must be a Vehicle or a sequence of wheelset offsets in m, got {vehicle_or_offsets!r}"
        ) from None
    if d.ndim != 1 or d.size == 0 or not np.all(np.isfinite(d)):
        raise ValueError(f"wheelset offsets must be a non-empty 1-D sequence of finite numbers in m, got {d!r}")
    return d


def wheelset_phases(
    vehicle_or_offsets: Vehicle | ArrayLike, f_hz: ArrayLike, speed_kmh: ArrayLike
) -> NDArray[np.float64]:
    """The phase ``omega d_j / V`` by which each wheelset leads the carbody centre (eq. 1) [rad].

    Over the harmonic irregularity ``eta(x) = exp(i Omega x)`` with
    ``Omega = omega / V``, wheelset ``j``, a distance ``d_j`` ahead of the
    carbody centre, moves as ``exp(i omega t) exp(i omega d_j / V)``.

    Parameters
    ----------
    vehicle_or_offsets : Vehicle or array_like of float
        A vehicle (its :attr:`~railride.Vehicle.wheelset_offsets` ``±a_c ± a_b``)
        or the offsets ``d_j`` themselves [m], positive ahead of the centre.
    f_hz : float or array_like
        Frequency [Hz], > 0.
    speed_kmh : float or array_like
        Running speed [km/h], > 0; broadcast against ``f_hz``.

    Returns
    -------
    ndarray of float, shape ``broadcast(f_hz, speed_kmh).shape + (n_wheelsets,)``
        ``2 pi f d_j / V``.

    Raises
    ------
    ValueError
        If a frequency is outside :data:`~railride._checks.FREQUENCY_RANGE_HZ`, a speed
        is not finite and > 0 (any running speed: this is kinematics), an offset is not
        finite, ``f_hz`` and ``speed_kmh`` do not broadcast, or a phase overflows.
    TypeError
        If ``vehicle_or_offsets`` is neither a vehicle nor numbers.
    """
    d = _offsets(vehicle_or_offsets)
    f = _checks.frequency("f_hz", f_hz)
    # kinematics: any running speed, not only the 1-600 km/h of the dynamic response (n = 0 of eq. 30 at 8 Hz is
    # 1094 km/h); a non-finite phase is still refused
    speed = positive_array("speed_kmh", speed_kmh, "km/h") * KMH
    try:
        omega, v = np.broadcast_arrays(2 * np.pi * f, speed)
    except ValueError:
        raise ValueError(f"f_hz of shape {f.shape} and speed_kmh of shape {speed.shape} do not broadcast") from None
    phases = (omega / v)[..., None] * d
    _checks.finite_result("the wheelset phases", phases, lambda: f"speed_kmh = {_checks.show(speed_kmh)}")
    return phases


def plane_inputs(
    vehicle_or_offsets: Vehicle | ArrayLike, f_hz: ArrayLike, speed_kmh: ArrayLike
) -> dict[str, NDArray[np.complex128]]:
    """Complex amplitude of each wheelset-plane motion per unit amplitude of a harmonic irregularity.

    For the sign pattern ``u`` of a motion (:data:`PLANE_MOTIONS`) this is
    ``sum_j u_j exp(i omega d_j / V) / sum_j |u_j|``: the mean height of the
    wheelsets for a bounce, and for a pitch the rise ``a_b theta`` of the plane
    at its wheelsets (``theta`` the pitch angle; for the pair of planes, their
    mean). Its modulus is 1 when the irregularity drives the motion fully and 0
    when the motion is filtered.

    Parameters
    ----------
    vehicle_or_offsets : Vehicle or array_like of 4 floats
        The vehicle, or the offsets ``d_j`` of wheelsets 1–4 [m] (front to rear).
    f_hz : float or array_like
        Frequency [Hz], > 0.
    speed_kmh : float or array_like
        Running speed [km/h], > 0; broadcast against ``f_hz``.

    Returns
    -------
    dict of str to ndarray of complex
        Motion name -> amplitude, shape ``broadcast(f_hz, speed_kmh).shape``.

    Raises
    ------
    ValueError
        As :func:`wheelset_phases`, or if there are not four offsets.
    """
    d = _offsets(vehicle_or_offsets)
    if d.size != 4:
        raise ValueError(f"plane_inputs needs the offsets of four wheelsets, got {d.size}")
    p = np.exp(1j * wheelset_phases(d, f_hz, speed_kmh))
    return {name: p @ np.array(u, dtype=float) / np.abs(u).sum() for name, u in PLANE_MOTIONS.items()}


def filtering_check(vehicle: Vehicle, f_hz: float, n_max: int = 15) -> dict[str, Sequence]:
    """How much of each wheelset-plane motion is left at the filtering velocities of each equation.

    For every motion of :data:`PLANE_MOTIONS` and every equation (28)–(31),
    the largest ``|plane_inputs|`` over that equation's velocities ``n <= n_max``
    at ``f_hz``. A zero means the motion vanishes at every one of them: the
    equation filters it (:data:`FILTERED_MOTIONS`).

    Parameters
    ----------
    vehicle : Vehicle
    f_hz : float
        Frequency [Hz], > 0.
    n_max : int
        Largest ``n`` (as :func:`filtering_velocities`).

    Returns
    -------
    dict
        Columns ``"motion"`` (the names) and ``"eq. (28)"`` … ``"eq. (31)"``
        (arrays of the largest modulus, between 0 and 1).

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.
    ValueError
        As :func:`filtering_velocities`.
    """
    checked_vehicle("vehicle", vehicle)
    columns: dict[str, Sequence] = {"motion": list(PLANE_MOTIONS)}
    for fam in filtering_velocities(vehicle, f_hz, n_max):
        z = plane_inputs(vehicle, fam.f_hz, fam.speed_kmh)
        columns[f"eq. ({fam.equation})"] = np.array([np.abs(z[name]).max() for name in PLANE_MOTIONS])
    return columns


def n_max_below(vehicle: Vehicle, f_hz: float, speed_kmh: float, *, at_least: int = 1) -> int:
    """The smallest ``n_max`` (and at least ``at_least``) for which every family of eqs. (28)–(31) at ``f_hz``
    reaches below ``speed_kmh``.

    The slowest family to come down is eq. (31), ``V = 2 a_c f / n``: it is below ``V_0``
    once ``n > 2 a_c f / V_0``; eqs. (28)–(30) are then below too (``a_b < a_c``,
    ``4 a f / (2n + 1) < 2 a_c f / n``).

    Parameters
    ----------
    vehicle : Vehicle
    f_hz : float
        Frequency [Hz].
    speed_kmh : float
        Speed every family must reach below [km/h], > 0.
    at_least : int
        Lower bound of the result.

    Returns
    -------
    int

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle, a number is of the wrong type.
    ValueError
        If the frequency or the speed is out of range, or the result would exceed :data:`N_MAX_LIMIT`.
    """
    v = checked_vehicle("vehicle", vehicle)
    s = _checks.positive_scalar("speed_kmh", speed_kmh, "km/h")
    floor = _checks.whole_number("at_least", at_least, _checks.N_MAX_RANGE)
    v31_1 = float(filtering_family(v, f_hz, 31, 1).speed_kmh[0])  # 2 a_c f
    n = max(int(np.floor(v31_1 / s)) + 1, floor)
    if n > N_MAX_LIMIT:
        raise ValueError(f"reaching below {s:g} km/h at {f_hz} Hz needs n_max = {n} > {N_MAX_LIMIT}")
    return n


def outer_phase_rate(vehicle: Vehicle, f_hz: float, speed_kmh: float) -> float:
    """How fast the phase ``omega d / V`` of the outermost wheelset changes with speed [rad per km/h].

    ``|d(omega d / V)/dV| = omega |d| / V²`` for the outermost wheelset, ``|d| = a_c + a_b``
    (eq. 1), per km/h of speed: the step a speed grid must resolve to follow a
    response against speed.

    Parameters
    ----------
    vehicle : Vehicle
    f_hz : float
        Frequency [Hz].
    speed_kmh : float
        Speed [km/h].

    Returns
    -------
    float

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle, a number is of the wrong type.
    ValueError
        If the frequency or the speed is out of range.
    """
    v = checked_vehicle("vehicle", vehicle)
    omega = 2 * np.pi * _checks.frequency_scalar("f_hz", f_hz)
    d = float(np.max(np.abs(v.wheelset_offsets)))
    speed = float(_checks.speed_ms(_checks.scalar("speed_kmh", speed_kmh, "km/h")))
    return omega * d / speed**2 * KMH


@dataclass(frozen=True)
class FilteringFrequencies:
    """The frequencies at which one family of filtering velocities (one of eqs. 28–31) equals a given speed.

    Attributes
    ----------
    equation : int
        Paper equation number, 28 to 31.
    wheelbase : str
        ``"bogie"`` or ``"carbody"``.
    motions : str
        The motions this family filters, in words.
    speed_kmh : float
        The running speed [km/h].
    n : ndarray of int
        Order ``n`` of each frequency.
    f_hz : ndarray
        The frequency of each ``n`` [Hz], ascending: at ``f_hz[i]`` the speed is the filtering velocity of ``n[i]``.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.geometric import filtering_frequencies
    >>> fam = filtering_frequencies(rr.PAPER_VEHICLE, 160.0, f_max_hz=10.0)[0]
    >>> fam.equation, fam.n.tolist(), fam.f_hz.round(2).tolist()  # V / (4 a_b) times 1, 3, ...
    (28, [0], [8.68])
    """

    equation: int
    wheelbase: str
    motions: str
    speed_kmh: float
    n: NDArray[np.int64]
    f_hz: NDArray[np.float64]


def filtering_frequencies(
    vehicle: Vehicle, speed_kmh: float, f_max_hz: float = 20.0
) -> tuple[FilteringFrequencies, ...]:
    """Where in a spectrum measured at ``speed_kmh`` the filtering of eqs. (28)–(31) falls, up to ``f_max_hz``.

    A filtering velocity is proportional to the frequency (``V = c_n f``, :func:`filtering_velocities`), so at a
    given speed ``V`` the family filters the frequencies ``f_n = V / c_n``: with ``c_n`` the filtering velocities at
    1 Hz, these are the frequencies at which the speed is a filtering velocity (for eq. 28 ``(2n + 1) V / (4 a_b)``).

    Parameters
    ----------
    vehicle : Vehicle
        Supplies the half wheelbases.
    speed_kmh : float
        Running speed [km/h].
    f_max_hz : float
        Highest frequency listed [Hz].

    Returns
    -------
    tuple of FilteringFrequencies
        The families of eqs. (28), (29), (30), (31), in this order (a family may list no frequency).

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle or a number of the wrong type.
    ValueError
        If the speed or ``f_max_hz`` is out of range, or the frequencies below ``f_max_hz`` would need more orders
        than :data:`N_MAX_LIMIT`.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.geometric import filtering_frequencies
    >>> for fam in filtering_frequencies(rr.PAPER_VEHICLE, 250.0, f_max_hz=6.0):  # 2 a_c = 19 m, 2 a_b = 2.56 m
    ...     print(fam.equation, fam.f_hz.round(2))
    28 []
    29 []
    30 [1.83 5.48]
    31 [3.65]
    """
    v = checked_vehicle("vehicle", vehicle)
    speed = float(_checks.speed_kmh(_checks.scalar("speed_kmh", speed_kmh, "km/h")))
    f_max = _checks.frequency_scalar("f_max_hz", f_max_hz)
    # the largest n with f_n <= f_max over every family: f_n <= (2n + 1) V / (4 a_b) at most
    n_max = int(np.ceil(f_max * 4 * max(v.a_b, v.a_c) / (speed * KMH))) + 1
    if n_max > N_MAX_LIMIT:
        raise ValueError(
            f"the filtering frequencies below {f_max:g} Hz at {speed:g} km/h need n up to {n_max}, more than "
            f"{N_MAX_LIMIT}: use a lower f_max_hz"
        )
    out = []
    for fam in filtering_velocities(v, 1.0, max(n_max, 1)):
        f = speed / fam.speed_kmh  # c_n = fam.speed_kmh at 1 Hz
        keep = f <= f_max * (1 + 1e-12)
        out.append(FilteringFrequencies(fam.equation, fam.wheelbase, fam.motions, speed, fam.n[keep], f[keep]))
    return tuple(out)
