"""Vertical track irregularity: the PSD of eqs. (2)–(3) (ORE B176 form).

``S(Omega) = A Omega_c² / ((Omega² + Omega_r²)(Omega² + Omega_c²))`` over the
wavenumber ``Omega`` [rad/m], and, seen from a vehicle at speed ``V``,
``G(omega) = S(omega / V) / V`` over the angular frequency [rad/s].

Convention: the paper's variances are ``sigma² = (1/pi) ∫_0^∞ G d omega``
(eqs. 24–25), i.e. ``G`` is the two-sided density of the ``(1/2pi) ∫_{-∞}^{∞}``
Fourier convention. The one-sided density per Hz is ``2 G``; per rad/s, ``G / pi``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from railride import _checks
from railride._checks import frequency, speed_ms

OMEGA_C = 0.8246
"""Cut-off wavenumber Omega_c [rad/m] (eq. 2)."""
OMEGA_R = 0.0206
"""Cut-off wavenumber Omega_r [rad/m] (eq. 2)."""
TRACK_QUALITY = {"high": 4.032e-7, "low": 1.080e-6}
"""Coefficient A [m rad] of eq. (2) by track quality (ORE B176 low and high irregularity level)."""


def track_coefficient(track: str) -> float:
    """Coefficient ``A`` of eq. (2) for a track quality name.

    Parameters
    ----------
    track : {"low", "high"}
        Track quality (a key of :data:`TRACK_QUALITY`).

    Returns
    -------
    float
        ``A`` [m rad].

    Raises
    ------
    TypeError
        If ``track`` is not a string.
    ValueError
        If ``track`` is not a key of :data:`TRACK_QUALITY`.
    """
    known = ", ".join(repr(k) for k in TRACK_QUALITY)
    if not isinstance(track, str):
        raise TypeError(f"track must be a string, one of {known}, got {type(track).__name__} {_checks.show(track)}")
    try:
        return TRACK_QUALITY[track]
    except KeyError:
        raise ValueError(f"unknown track quality {_checks.show(track)}; expected one of {known}") from None


def spatial_psd(wavenumber: ArrayLike, track: str = "low") -> NDArray[np.float64]:
    """Track PSD ``S(Omega)`` of eq. (2) at wavenumbers ``Omega``.

    Parameters
    ----------
    wavenumber : array_like
        Spatial angular frequency ``Omega`` [rad/m].
    track : {"low", "high"}
        Track quality.

    Returns
    -------
    ndarray
        ``S(Omega)`` [m² / (rad/m)], same shape as ``wavenumber``.

    Raises
    ------
    TypeError
        If ``wavenumber`` is not real numbers.
    ValueError
        For an unknown ``track``, or a wavenumber that is negative or not finite.

    Examples
    --------
    >>> import numpy as np
    >>> from railride import spatial_psd
    >>> s = spatial_psd([0.1, 1.0])
    >>> bool(s[0] > s[1])  # the irregularity falls off with the wavenumber
    True
    >>> bool(np.isclose(spatial_psd(0.1, "high") / spatial_psd(0.1, "low"), 4.032 / 10.80))
    True
    """
    a = track_coefficient(track)
    om = _checks.real_array("wavenumber", wavenumber, "rad/m")
    if not np.all(np.isfinite(om)) or np.any(om < 0):
        raise ValueError(f"wavenumber must be finite and >= 0 rad/m, got {_checks.show(wavenumber)}")
    return a * OMEGA_C**2 / ((om**2 + OMEGA_R**2) * (om**2 + OMEGA_C**2))


def temporal_psd(omega: NDArray[np.float64], speed: NDArray[np.float64], a: float) -> NDArray[np.float64]:
    """``G(omega, V) = S(omega / V) / V`` of eq. (3) in SI, broadcasting speed against frequency.

    No input is checked: this is the kernel behind :func:`track_psd`, which
    validates and converts its inputs.

    Parameters
    ----------
    omega : ndarray
        Angular frequencies [rad/s].
    speed : ndarray
        Speeds [m/s] (any shape).
    a : float
        Track coefficient ``A`` [m rad] (see :func:`track_coefficient`).

    Returns
    -------
    ndarray
        ``G`` [m² / (rad/s)] of shape ``speed.shape + omega.shape``.
    """
    v = np.asarray(speed)[..., None]
    return a * OMEGA_C**2 * v**3 / ((omega**2 + (v * OMEGA_C) ** 2) * (omega**2 + (v * OMEGA_R) ** 2))


def track_psd(f_hz: ArrayLike, speed_kmh: ArrayLike, track: str = "low") -> NDArray[np.float64]:
    """Track PSD ``G(omega)`` of eq. (3) seen at ``speed_kmh``, at ``omega = 2π f_hz``.

    Parameters
    ----------
    f_hz : array_like
        Frequencies [Hz] within :data:`~railride._checks.FREQUENCY_RANGE_HZ`.
    speed_kmh : array_like
        Running speeds [km/h] within :data:`~railride._checks.SPEED_RANGE_KMH`.
    track : {"low", "high"}
        Track quality.

    Returns
    -------
    ndarray
        ``G`` [m² / (rad/s)] of shape ``speed.shape + f.shape``.

    Raises
    ------
    TypeError
        For frequencies or speeds that are not real numbers (bool, str, complex, None).
    ValueError
        For an unknown ``track``, or a frequency or speed that is empty, not finite or out of range.

    Examples
    --------
    >>> from railride import track_psd
    >>> track_psd([1.0, 2.0, 4.0], [100.0, 200.0]).shape
    (2, 3)
    >>> print(f"{track_psd(1.0, 250.0)[0]:.3e}")
    1.785e-06
    """
    a = track_coefficient(track)
    f = frequency("f_hz", f_hz)
    return temporal_psd(2 * np.pi * f, speed_ms(speed_kmh), a)
