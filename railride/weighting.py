"""EN 12299 frequency weighting of vertical acceleration: W_a, W_b and W_ab (paper eqs. 19–21).

The weighting of vertical acceleration for comfort is ``W_ab = W_a · W_b``:
``W_a`` is the band limiting (second-order Butterworth high-pass at f_1 and
low-pass at f_2), ``W_b`` the frequency weighting proper (acceleration–velocity
transition at f_3, f_4 and an upward step between f_5 and f_6). Constants and
their numbering follow EN 12299:2009, Annex A; the paper's eq. (20) reuses
``Q_2`` for the low-pass and omits ``Q_3`` (see :data:`railride.paper.ERRATA`).

Not to be confused with the *geometric filtering* of the wheelbases
(:mod:`railride.geometric`), which is kinematics, not a weighting.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import signal

from railride._checks import positive_array

__all__ = ["WeightingConstants", "EN12299_WB", "weighting_wa", "weighting_wb", "weighting_wab", "weighting_gain"]


@dataclass(frozen=True)
class WeightingConstants:
    """Constants of the EN 12299 vertical weighting ``W_b`` with its band limiting (Annex A numbering).

    Frequencies in Hz. ``q1`` is shared by the high-pass at ``f1`` and the
    low-pass at ``f2``; ``q2`` belongs to ``f4``, ``q3`` to ``f5``, ``q4`` to ``f6``.
    The defaults are those of EN 12299 for vertical comfort (:data:`EN12299_WB`).

    Attributes
    ----------
    f1, f2 : float
        Corner frequencies of the band-limiting high-pass and low-pass ``W_a`` [Hz].
    q1 : float
        Quality factor of both band-limiting filters.
    f3, f4 : float
        Acceleration–velocity transition of ``W_b`` [Hz].
    q2 : float
        Quality factor at ``f4``.
    f5, f6 : float
        Upward step of ``W_b`` [Hz].
    q3, q4 : float
        Quality factors at ``f5`` and ``f6``.
    k : float
        Gain constant of ``W_b``.

    Raises
    ------
    ValueError
        If a constant is not a finite number > 0.

    Examples
    --------
    >>> c = WeightingConstants(q1=0.5)
    >>> c.q1, c.f1
    (0.5, 0.4)
    """

    f1: float = 0.4
    f2: float = 100.0
    q1: float = 0.71
    f3: float = 16.0
    f4: float = 16.0
    q2: float = 0.63
    f5: float = 2.5
    q3: float = 0.8
    f6: float = 4.0
    q4: float = 0.8
    k: float = 0.4

    def __post_init__(self) -> None:
        for name, value in self.__dict__.items():
            positive_array(name, value, "")


EN12299_WB = WeightingConstants()
"""EN 12299:2009 constants for vertical comfort (W_b), Q_1 = 0.71 ≈ 1/√2."""


def _quad(f_hz: float, q: float) -> NDArray[np.float64]:
    """Coefficients of ``s² + (2π f / q) s + (2π f)²``."""
    w = 2 * np.pi * f_hz
    return np.array([1.0, w / q, w**2])


def weighting_wa(c: WeightingConstants = EN12299_WB) -> signal.TransferFunction:
    """Band-limiting filter ``W_a`` (eq. 20): ``s² (2π f2)² / ([s² + …f1…][s² + …f2…])``.

    Second-order high-pass at ``f1`` times second-order low-pass at ``f2``,
    both with quality factor ``q1`` (EN 12299 numbering; see the errata for eq. 20).

    Parameters
    ----------
    c : WeightingConstants
        Filter constants.

    Returns
    -------
    scipy.signal.TransferFunction
        Continuous-time ``W_a(s)``, numerator of degree 2 and denominator of degree 4.

    Examples
    --------
    >>> wa = weighting_wa()
    >>> wa.num.size - 1, wa.den.size - 1
    (2, 4)
    """
    num = np.array([(2 * np.pi * c.f2) ** 2, 0.0, 0.0])
    den = np.polymul(_quad(c.f1, c.q1), _quad(c.f2, c.q1))
    return signal.TransferFunction(num, den)


def weighting_wb(c: WeightingConstants = EN12299_WB) -> signal.TransferFunction:
    """Frequency weighting ``W_b`` (eq. 21), static gain ``K``.

    Parameters
    ----------
    c : WeightingConstants
        Filter constants.

    Returns
    -------
    scipy.signal.TransferFunction
        Continuous-time ``W_b(s)``, numerator of degree 3 and denominator of degree 4.

    Examples
    --------
    >>> wb = weighting_wb()
    >>> wb.num.size - 1, wb.den.size - 1
    (3, 4)
    """
    gain = 2 * np.pi * c.k * c.f4**2 * c.f6**2 / (c.f3 * c.f5**2)
    num = gain * np.polymul([1.0, 2 * np.pi * c.f3], _quad(c.f5, c.q3))
    den = np.polymul(_quad(c.f4, c.q2), _quad(c.f6, c.q4))
    return signal.TransferFunction(num, den)


def weighting_wab(c: WeightingConstants = EN12299_WB) -> signal.TransferFunction:
    """Vertical comfort weighting ``W_ab = W_a · W_b``, the weighting of N_MVZ (eqs. 19, 26–27).

    Parameters
    ----------
    c : WeightingConstants
        Filter constants.

    Returns
    -------
    scipy.signal.TransferFunction
        The product of :func:`weighting_wa` and :func:`weighting_wb`.

    Examples
    --------
    >>> wab = weighting_wab()
    >>> wab.num.size - 1, wab.den.size - 1
    (5, 8)
    """
    wa, wb = weighting_wa(c), weighting_wb(c)
    return signal.TransferFunction(np.polymul(wa.num, wb.num), np.polymul(wa.den, wb.den))


def weighting_gain(f_hz: ArrayLike, which: str = "ab", c: WeightingConstants = EN12299_WB) -> NDArray[np.float64]:
    """Gain ``|H(i 2π f)|`` of ``W_a``, ``W_b`` or ``W_ab`` (eqs. 19–21).

    Parameters
    ----------
    f_hz : array_like
        Frequencies [Hz], finite and > 0.
    which : {"a", "b", "ab"}
        The filter: :func:`weighting_wa`, :func:`weighting_wb` or :func:`weighting_wab`.
    c : WeightingConstants
        Filter constants.

    Returns
    -------
    ndarray
        Gain (dimensionless), same shape as ``f_hz``.

    Raises
    ------
    ValueError
        For an unknown ``which``, or a frequency that is not finite and > 0.

    Examples
    --------
    >>> weighting_gain([0.5, 5.0, 20.0]).round(3)
    array([0.337, 0.957, 0.798])
    >>> float(weighting_gain(5.0, "a").round(3))  # W_a passes the comfort band unchanged
    1.0
    """
    filters = {"a": weighting_wa, "b": weighting_wb, "ab": weighting_wab}
    if which not in filters:
        raise ValueError(f"unknown weighting {which!r}; expected one of 'a', 'b', 'ab'")
    f = positive_array("f_hz", f_hz, "Hz")
    tf = filters[which](c)
    _, h = signal.freqs(tf.num, tf.den, worN=2 * np.pi * np.atleast_1d(f))
    return np.abs(h).reshape(f.shape)
