"""How a result depends on one vehicle parameter: the comfort index swept over the values of a field.

The paper leaves some values out (the carbody structural damping) and the
chapters show how much the comfort index depends on them. One function does
that sweep for every chapter, so the tables cannot disagree.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache

import numpy as np
from numpy.typing import NDArray

from railride import _checks
from railride.comfort import comfort_index
from railride.response import POINTS
from railride.vehicle import Vehicle, checked_vehicle


@dataclass(frozen=True)
class ComfortSweep:
    """N_MVZ at C, B1, B2 for each value of one vehicle field.

    Attributes
    ----------
    field : str
        The :class:`~railride.Vehicle` field that was varied.
    values : ndarray, shape (n,)
        Its values (SI units of the field).
    speed_kmh : float
        Running speed [km/h].
    track : str
        Track quality.
    n_mv : ndarray, shape (n, 3)
        N_MVZ at C, B1, B2 (columns in the order of :data:`railride.POINTS`).
    """

    field: str
    values: NDArray[np.float64]
    speed_kmh: float
    track: str
    n_mv: NDArray[np.float64]

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """``{field: values, "N_MV_C": …, "N_MV_B1": …, "N_MV_B2": …}`` (for a table or a CSV file).

        Returns
        -------
        dict of str to ndarray
            Four equal-length columns.
        """
        return {self.field: self.values, **{f"N_MV_{p}": self.n_mv[:, k] for k, p in enumerate(POINTS)}}


def comfort_sweep(
    vehicle: Vehicle, field: str, values: Sequence[float], speed_kmh: float = 250.0, track: str = "low"
) -> ComfortSweep:
    """The comfort index N_MVZ (eqs. 26–27) at one speed for each value of one vehicle field.

    Parameters
    ----------
    vehicle : Vehicle
        The base vehicle; every other field is kept.
    field : str
        Name of the field to vary, e.g. ``"bending_damping_ratio"``.
    values : sequence of float
        Values of the field (each validated like any vehicle).
    speed_kmh : float
        Running speed [km/h].
    track : {"low", "high"}
        Track quality (eq. 2).

    Returns
    -------
    ComfortSweep

    Raises
    ------
    ValueError
        For an unknown field, an empty ``values``, or a value the vehicle refuses.
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`, ``field`` not a string, or a number of the wrong type.

    Examples
    --------
    >>> import railride as rr
    >>> from railride import comfort_sweep
    >>> s = comfort_sweep(rr.PAPER_VEHICLE, "bending_damping_ratio", [0.01, 0.03])
    >>> bool(s.n_mv[0, 0] > s.n_mv[1, 0])  # more structural damping, less response at the centre
    True
    """
    checked_vehicle("vehicle", vehicle)
    _field(field)
    vals = _checks.real_array("values", values, "(SI units of the field)").ravel()
    speed = float(_checks.speed_kmh(_checks.scalar("speed_kmh", speed_kmh, "km/h")))
    rows = []
    for x in vals:
        ci = comfort_index(vehicle.replace(**{field: float(x)}), speed, track)
        rows.append([ci.C, ci.B1, ci.B2])
    return ComfortSweep(field, vals, speed, track, np.array(rows))


def _field(field: object) -> str:
    if not isinstance(field, str):
        raise TypeError(f"field must be the name of a Vehicle field (a string), got {_checks.show(field)}")
    return field


def value_for_index(
    vehicle: Vehicle,
    field: str,
    point: str,
    n_mv: float,
    bracket: tuple[float, float],
    speed_kmh: float = 250.0,
    track: str = "low",
) -> float:
    """The value of one vehicle field at which N_MVZ (eqs. 26–27) at ``point`` equals ``n_mv``.

    Brent's method on ``bracket``, to 1e-6 of the field's value (relative).

    Parameters
    ----------
    vehicle : Vehicle
        The base vehicle; every other field is kept.
    field : str
        Name of the field to vary, e.g. ``"bending_damping_ratio"``.
    point : {"C", "B1", "B2"}
        Reference point of the carbody.
    n_mv : float
        Target comfort index.
    bracket : (float, float)
        Two values of the field between which N_MVZ - ``n_mv`` changes sign.
    speed_kmh : float
        Running speed [km/h].
    track : {"low", "high"}
        Track quality (eq. 2).

    Returns
    -------
    float
        The field's value (SI units of the field).

    Raises
    ------
    ValueError
        For an unknown point or field, a value the vehicle refuses, a target
        that is not finite and > 0, or a bracket whose ends do not enclose the target.
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`, ``field`` or ``point`` not a string, ``bracket``
        not a pair, or a number of the wrong type.
    """
    from scipy.optimize import brentq

    checked_vehicle("vehicle", vehicle)
    _field(field)
    if not isinstance(point, str):
        raise TypeError(f"point must be a string, one of {', '.join(POINTS)}, got {_checks.show(point)}")
    if point not in POINTS:
        raise ValueError(f"point must be one of {', '.join(POINTS)}, got {point!r}")
    target = _checks.scalar("n_mv", n_mv, "")
    if not np.isfinite(target) or target <= 0:
        raise ValueError(f"n_mv must be finite and > 0, got {n_mv!r}")
    if not isinstance(bracket, (tuple, list)) or len(bracket) != 2:
        raise TypeError(f"bracket must be a pair (lower, upper), got {_checks.show(bracket)}")
    lo, hi = (_checks.scalar("bracket", b, "") for b in bracket)
    if not lo < hi:
        raise ValueError(f"bracket must be (lower, upper) with lower < upper, got {bracket!r}")

    @cache  # brentq evaluates the bracket ends again: each value is solved once
    def excess(x: float) -> float:
        return float(getattr(comfort_index(vehicle.replace(**{field: x}), speed_kmh, track), point)) - target

    f_lo, f_hi = excess(lo), excess(hi)
    if f_lo * f_hi > 0:
        raise ValueError(
            f"N_MVZ at {point} does not cross {target:g} between {field} = {lo:g} and {hi:g} "
            f"(it is {f_lo + target:.4g} and {f_hi + target:.4g})"
        )
    return float(brentq(excess, lo, hi, xtol=1e-6 * max(abs(lo), abs(hi)), rtol=1e-10))
