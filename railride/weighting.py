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

from railride._checks import frequency, positive_array

__all__ = ["WeightingConstants", "EN12299_WB", "weighting_wa", "weighting_wb", "weighting_wab", "weighting_gain"]


@dataclass(frozen=True)
class WeightingConstants:
    """Constants of the EN 12299 vertical weighting ``W_b`` with its band limiting (Annex A numbering).

    Frequencies in Hz. ``q1`` is shared by the high-pass at ``f1`` and the
    low-pass at ``f2``; ``q2`` belongs to ``f4``, ``q3`` to ``f5``, ``q4`` to ``f6``.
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
    """Band-limiting filter ``W_a`` (eq. 20): ``s² (2π f2)² / ([s² + …f1…][s² + …f2…])``."""
    num = np.array([(2 * np.pi * c.f2) ** 2, 0.0, 0.0])
    den = np.polymul(_quad(c.f1, c.q1), _quad(c.f2, c.q1))
    return signal.TransferFunction(num, den)


def weighting_wb(c: WeightingConstants = EN12299_WB) -> signal.TransferFunction:
    """Frequency weighting ``W_b`` (eq. 21), static gain ``K``."""
    gain = 2 * np.pi * c.k * c.f4**2 * c.f6**2 / (c.f3 * c.f5**2)
    num = gain * np.polymul([1.0, 2 * np.pi * c.f3], _quad(c.f5, c.q3))
    den = np.polymul(_quad(c.f4, c.q2), _quad(c.f6, c.q4))
    return signal.TransferFunction(num, den)


def weighting_wab(c: WeightingConstants = EN12299_WB) -> signal.TransferFunction:
    """Vertical comfort weighting ``W_ab = W_a · W_b``."""
    wa, wb = weighting_wa(c), weighting_wb(c)
    return signal.TransferFunction(np.polymul(wa.num, wb.num), np.polymul(wa.den, wb.den))


def weighting_gain(f_hz: ArrayLike, which: str = "ab", c: WeightingConstants = EN12299_WB) -> NDArray[np.float64]:
    """Gain ``|H(i 2π f)|`` of ``W_a``, ``W_b`` or ``W_ab`` (``which`` = "a", "b", "ab")."""
    filters = {"a": weighting_wa, "b": weighting_wb, "ab": weighting_wab}
    if not isinstance(which, str) or which not in filters:
        raise ValueError(f"unknown weighting {which!r}; expected one of 'a', 'b', 'ab'")
    if not isinstance(c, WeightingConstants):
        raise TypeError(f"c must be a WeightingConstants, got {type(c).__name__}")
    f = frequency("f_hz", f_hz)
    tf = filters[which](c)
    _, h = signal.freqs(tf.num, tf.den, worN=2 * np.pi * np.atleast_1d(f))
    return np.abs(h).reshape(f.shape)
