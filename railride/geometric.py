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

from railride._checks import KMH, positive_scalar
from railride.vehicle import Vehicle

__all__ = ["N_MAX_LIMIT", "FilterFamily", "filtering_velocities"]

N_MAX_LIMIT = 10_000
"""Largest ``n_max`` accepted (the paper uses 15)."""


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
    ValueError
        If ``f_hz`` is not a single finite number > 0, ``n_max`` is not a whole
        number from 1 to :data:`N_MAX_LIMIT` (a bool is refused), or ``f_hz`` is
        so large that a velocity overflows.

    Examples
    --------
    >>> import railride as rr
    >>> for fam in filtering_velocities(rr.PAPER_VEHICLE, 1.17, n_max=2):
    ...     print(fam.equation, fam.wheelbase, fam.speed_kmh.round(1))
    28 bogie [21.6  7.2  4.3]
    29 bogie [10.8  5.4]
    30 carbody [160.1  53.4  32. ]
    31 carbody [80. 40.]
    """
    f = positive_scalar("f_hz", f_hz, "Hz")
    if isinstance(n_max, bool) or not isinstance(n_max, (int, np.integer)) or not 1 <= n_max <= N_MAX_LIMIT:
        raise ValueError(f"n_max must be a whole number from 1 to {N_MAX_LIMIT}, got {n_max!r}")
    out = []
    for eq, wheelbase, motions, kind in _FAMILIES:
        a = vehicle.a_b if wheelbase == "bogie" else vehicle.a_c
        if kind == "odd":
            n = np.arange(0, n_max + 1)
            v = 4 * a * f / (2 * n + 1)
        else:
            n = np.arange(1, n_max + 1)
            v = 2 * a * f / n
        if not np.all(np.isfinite(v)):
            raise ValueError(f"f_hz = {f!r} Hz is too large: the filtering velocities overflow")
        out.append(FilterFamily(eq, wheelbase, motions, f, n, v / KMH))
    return tuple(out)
