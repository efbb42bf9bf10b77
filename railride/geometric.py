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
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from railride import _checks
from railride._checks import KMH
from railride.vehicle import Vehicle

__all__ = ["N_MAX_LIMIT", "FilterFamily", "filtering_velocities"]

N_MAX_LIMIT = _checks.N_MAX_RANGE[1]
"""Largest ``n_max`` accepted (the paper uses 15); see :data:`railride._checks.N_MAX_RANGE`."""


@dataclass(frozen=True)
class FilterFamily:
    """Filtering velocities of one equation at one frequency.

    ``speed_kmh[i]`` belongs to ``n[i]``; the velocities decrease with ``n``.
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
        Eqs. (28)–(31), every velocity finite and > 0 [km/h].

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle, ``f_hz`` not one real number or ``n_max`` not an int.
    ValueError
        If ``f_hz`` is outside :data:`~railride._checks.FREQUENCY_RANGE_HZ` or ``n_max`` outside 1–10 000.

    Examples
    --------
    >>> from railride import PAPER_VEHICLE
    >>> round(float(filtering_velocities(PAPER_VEHICLE, 8.0)[2].speed_kmh[1]), 1)
    364.8
    """
    vehicle = _checks.vehicle("vehicle", vehicle)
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
