"""The carbody as a free–free Euler–Bernoulli beam (paper eqs. 7–9).

The first bending mode of a uniform free–free beam of length ``L`` has the
shape of eq. (8) with ``beta`` the first positive root of
``cos(beta L) cosh(beta L) = 1`` (eq. 9) other than zero. The root is found
numerically here (``beta L ≈ 4.7300``), never typed in.
"""

from __future__ import annotations

import math
from functools import cache
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from railride._checks import frequency_scalar, real_array, whole_number


class Beam(Protocol):
    """What the beam functions read of a vehicle: the carbody as a uniform beam (a ``Vehicle`` is one).

    Any object with these three read-only attributes will do.

    Attributes
    ----------
    carbody_length : float
        Beam length ``L_c`` [m].
    mass_per_length : float
        Mass per unit length ``rho_c`` [kg/m].
    bending_stiffness : float
        Flexural rigidity ``EI`` [N m²].
    """

    @property
    def carbody_length(self) -> float:
        """Beam length ``L_c`` [m]."""

    @property
    def mass_per_length(self) -> float:
        """Mass per unit length ``rho_c`` [kg/m]."""

    @property
    def bending_stiffness(self) -> float:
        """Flexural rigidity ``EI`` [N m²]."""


@cache
def first_free_free_root() -> float:
    """First non-zero root ``beta L`` of ``cos(x) cosh(x) = 1`` (eq. 9).

    Solved as ``cos(x) - 1/cosh(x) = 0`` (the same roots, better scaled) by
    Newton's method from ``3π/2``, the lower end of the bracket ``[3π/2, 2π]``
    where the function changes sign, until a step is below the float spacing
    (the same value as :func:`scipy.optimize.brentq` on that bracket, to the last
    bit, without importing scipy.optimize with ``import railride``). The result
    is cached.

    Returns
    -------
    float
        ``beta L`` (about 4.7300), dimensionless.

    Examples
    --------
    >>> import numpy as np
    >>> from railride import first_free_free_root
    >>> bl = first_free_free_root()
    >>> round(bl, 4), bool(abs(np.cos(bl) * np.cosh(bl) - 1) < 1e-10)
    (4.73, True)
    """
    x = 1.5 * math.pi
    for _ in range(50):
        step = (math.cos(x) - 1.0 / math.cosh(x)) / (-math.sin(x) + math.tanh(x) / math.cosh(x))
        x -= step
        if abs(step) <= 4 * math.ulp(x):  # (five steps: the function is rising and convex on the bracket)
            break
    return x


_BEAM_ATTRIBUTES = ("carbody_length", "mass_per_length", "bending_stiffness")

MODAL_MASS_POINTS_RANGE = (3, 1_000_001)
"""Accepted ``n_points`` of :func:`modal_mass`: Simpson's rule needs at least three nodes."""


def _beam(vehicle: object) -> Beam:
    """``vehicle`` if it reads as a beam (a ``Vehicle`` does), else ``TypeError`` naming the argument."""
    if not all(hasattr(vehicle, a) for a in _BEAM_ATTRIBUTES):
        raise TypeError(
            f"vehicle must be a Vehicle (or an object with {', '.join(_BEAM_ATTRIBUTES)}), got {type(vehicle).__name__}"
        )
    return vehicle  # type: ignore[return-value]


def _positions(vehicle: Beam, x: object) -> NDArray[np.float64]:
    """Positions along the carbody [m]: real, finite and within ``[0, L_c]`` (``TypeError`` / ``ValueError``)."""
    xa = real_array("x", x, "m")
    length = vehicle.carbody_length
    tol = 1e-9 * length
    if not np.all(np.isfinite(xa)) or np.any(xa < -tol) or np.any(xa > length + tol):
        bad = xa[~np.isfinite(xa) | (xa < -tol) | (xa > length + tol)].flat[0]
        raise ValueError(f"x must lie on the carbody, 0 <= x <= L_c = {length:g} m, got {float(bad)!r} m")
    return xa


def _beta(vehicle: Beam) -> float:
    return first_free_free_root() / vehicle.carbody_length


def _shape_ratio(bl: float) -> float:
    # (sin βL − sinh βL) / (cos βL − cosh βL), the constant of eq. (8)
    return (np.sin(bl) - np.sinh(bl)) / (np.cos(bl) - np.cosh(bl))


def mode_shape(vehicle: Beam, x: ArrayLike) -> NDArray[np.float64]:
    """Bending mode shape ``X_c(x)`` of eq. (8), ``x`` in metres from the rear end.

    Normalised as printed in the paper: ``X_c(0) = X_c(L) ≈ -2.04``, so that
    ``(1/L) ∫ X_c² dx ≈ 1.036`` (see :func:`modal_mass`).

    Parameters
    ----------
    vehicle : Beam
        Supplies ``L_c`` (a :class:`~railride.Vehicle` will do).
    x : array_like
        Positions along the carbody [m], ``0`` at the rear end, ``L_c`` at the front.

    Returns
    -------
    ndarray
        ``X_c(x)`` (dimensionless), same shape as ``x``.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a beam (a Vehicle) or ``x`` not real numbers.
    ValueError
        If a position is not finite or lies outside the carbody, ``0 <= x <= L_c``.

    Examples
    --------
    >>> import railride as rr
    >>> from railride import mode_shape
    >>> mode_shape(rr.PAPER_VEHICLE, [0.0, 13.0, 26.0]).round(3)  # ends and centre of the 26 m carbody
    array([-2.036,  1.237, -2.036])
    """
    vehicle = _beam(vehicle)
    x = _positions(vehicle, x)
    beta = _beta(vehicle)
    r = _shape_ratio(beta * vehicle.carbody_length)
    bx = beta * x
    return np.sin(bx) + np.sinh(bx) - r * (np.cos(bx) + np.cosh(bx))


def mode_slope(vehicle: Beam, x: ArrayLike) -> NDArray[np.float64]:
    """Slope ``dX_c/dx`` of the bending mode (analytic derivative of eq. 8) [1/m].

    Parameters
    ----------
    vehicle : Beam
        Supplies ``L_c`` (a :class:`~railride.Vehicle` will do).
    x : array_like
        Positions along the carbody [m] from the rear end.

    Returns
    -------
    ndarray
        ``dX_c/dx`` at ``x`` [1/m], same shape as ``x``.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a beam (a Vehicle) or ``x`` not real numbers.
    ValueError
        If a position is not finite or lies outside the carbody, ``0 <= x <= L_c``.

    Examples
    --------
    >>> import railride as rr
    >>> from railride import mode_slope
    >>> mode_slope(rr.PAPER_VEHICLE, [0.0, 13.0, 26.0]).round(3) + 0.0  # flat at the centre (symmetric mode)
    array([ 0.364,  0.   , -0.364])
    """
    vehicle = _beam(vehicle)
    x = _positions(vehicle, x)
    beta = _beta(vehicle)
    r = _shape_ratio(beta * vehicle.carbody_length)
    bx = beta * x
    return beta * (np.cos(bx) + np.cosh(bx) - r * (-np.sin(bx) + np.sinh(bx)))


def modal_mass(vehicle: Beam, n_points: int = 2001) -> float:
    """Modal mass ``m_mc = rho_c ∫_0^L X_c(x)² dx`` of the bending mode (eqs. 8, 12).

    Parameters
    ----------
    vehicle : Beam
        Supplies ``L_c`` and ``rho_c``.
    n_points : int
        Number of equally spaced nodes of Simpson's rule on ``[0, L_c]``.

    Returns
    -------
    float
        ``m_mc`` [kg].

    Raises
    ------
    TypeError
        If ``vehicle`` is not a beam or ``n_points`` is not an int.
    ValueError
        If ``n_points`` is outside :data:`MODAL_MASS_POINTS_RANGE` (fewer than 3 nodes cannot integrate).

    Examples
    --------
    >>> import railride as rr
    >>> from railride import modal_mass
    >>> v = rr.PAPER_VEHICLE
    >>> round(modal_mass(v) / v.carbody_mass, 4)  # (1/L) ∫ X_c² dx for the shape normalised as eq. (8)
    1.0359
    """
    from scipy.integrate import simpson

    vehicle = _beam(vehicle)
    n_points = whole_number("n_points", n_points, MODAL_MASS_POINTS_RANGE)
    x = np.linspace(0.0, vehicle.carbody_length, n_points)
    return float(vehicle.mass_per_length * simpson(mode_shape(vehicle, x) ** 2, x=x))


def bending_frequency(vehicle: Beam) -> float:
    """Free–free first bending frequency ``f_c = (βL)² / (2π L²) · sqrt(EI / rho_c)`` (eq. 9).

    This is the beam alone; on its suspension the carbody bends at a slightly
    higher frequency (:func:`railride.natural_frequencies`).

    Parameters
    ----------
    vehicle : Beam
        Supplies ``L_c``, ``rho_c`` and ``EI``.

    Returns
    -------
    float
        ``f_c`` [Hz].

    Raises
    ------
    TypeError
        If ``vehicle`` is not a beam (a Vehicle).

    Examples
    --------
    >>> import railride as rr
    >>> from railride import bending_frequency
    >>> round(bending_frequency(rr.PAPER_VEHICLE), 2)  # Table 1's EI: the paper's 8 Hz
    8.0
    """
    vehicle = _beam(vehicle)
    bl = first_free_free_root()
    omega = bl**2 / vehicle.carbody_length**2 * np.sqrt(vehicle.bending_stiffness / vehicle.mass_per_length)
    return float(omega / (2 * np.pi))


def bending_stiffness_for(vehicle: Beam, f_hz: float) -> float:
    """Bending stiffness ``EI`` that puts the free–free bending mode at ``f_hz`` (eq. 9 inverted).

    Parameters
    ----------
    vehicle : Beam
        Supplies ``L_c`` and ``rho_c`` (its own ``EI`` is not used).
    f_hz : float
        Target free–free bending frequency [Hz], finite and > 0.

    Returns
    -------
    float
        ``EI`` [N m²].

    Raises
    ------
    TypeError
        If ``vehicle`` is not a beam or ``f_hz`` not one real number.
    ValueError
        If ``f_hz`` is outside :data:`~railride._checks.FREQUENCY_RANGE_HZ`.

    Examples
    --------
    >>> import railride as rr
    >>> from railride import bending_frequency, bending_stiffness_for
    >>> ei = bending_stiffness_for(rr.PAPER_VEHICLE, 10.0)
    >>> f"{ei:.3e}", round(bending_frequency(rr.PAPER_VEHICLE.replace(bending_stiffness=ei)), 6)
    ('4.713e+09', 10.0)
    """
    vehicle = _beam(vehicle)
    f = frequency_scalar("bending frequency f_hz", f_hz)
    bl = first_free_free_root()
    omega = 2 * np.pi * f
    return float(vehicle.mass_per_length * (omega * vehicle.carbody_length**2 / bl**2) ** 2)
