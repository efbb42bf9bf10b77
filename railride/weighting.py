"""EN 12299 frequency weighting of acceleration: W_a, W_b and W_ab (paper eqs. 19–21), and W_d.

The weighting of vertical acceleration for comfort is ``W_ab = W_a · W_b``:
``W_a`` is the band limiting (second-order Butterworth high-pass at f_1 and
low-pass at f_2), ``W_b`` the frequency weighting proper (acceleration–velocity
transition at f_3, f_4 and an upward step between f_5 and f_6). Constants and
their numbering follow EN 12299:2009, Annex A; the paper's eq. (20) reuses
``Q_2`` for the low-pass and omits ``Q_3`` (see :data:`railride.paper.ERRATA`).

The horizontal (longitudinal and lateral) accelerations of the full index, eq. (18), are weighted by ``W_ad =
W_a · W_d``: the same band limiting, and the acceleration–velocity transition at ``f_3 = f_4 = 2 Hz`` (``Q = 0.63``,
``K = 1``) with no upward step, written ``f_5 = f_6 = ∞`` in the standard's table of constants (EN 12299, which takes
the weightings of ISO 2631-1, Annex A). :data:`EN12299_WD` holds them; every function here takes it where it takes
:data:`EN12299_WB` (``weighting_gain(f, "ab", EN12299_WD)`` is the gain of ``W_ad``).

Not to be confused with the *geometric filtering* of the wheelbases
(:mod:`railride.geometric`), which is kinematics, not a weighting.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from railride._checks import band, frequency, positive_scalar, show

if TYPE_CHECKING:  # scipy.signal is imported where a TransferFunction is built: it takes a second to import
    from scipy import signal


SENSITIVE_BAND_HZ = (4.0, 16.0)
"""The interval of the body's higher sensitivity to vertical vibration that the paper's section 3 names [Hz]."""


@dataclass(frozen=True)
class WeightingConstants:
    """Constants of the EN 12299 vertical weighting ``W_b`` with its band limiting (Annex A numbering).

    Frequencies in Hz, quality factors and the gain ``k`` dimensionless. ``q1``
    belongs to the high-pass at ``f1`` and, unless ``q_lowpass`` says otherwise,
    to the low-pass at ``f2`` too; ``q2`` belongs to ``f4``, ``q3`` to ``f5``,
    ``q4`` to ``f6``.

    Attributes
    ----------
    f1, f2 : float
        Corners of the band-limiting high-pass and low-pass of ``W_a`` (eq. 20) [Hz].
    q1 : float
        Quality factor of the high-pass at ``f1`` (EN 12299: 0.71 ≈ 1/√2, Butterworth).
    f3, f4, q2 : float
        Zero and poles (with their quality factor) of the acceleration–velocity transition of ``W_b`` (eq. 21).
    f5, q3, f6, q4 : float
        Zeros and poles of the upward step of ``W_b`` with their quality factors. ``f5 = f6 = math.inf`` (both):
        no upward step, as the standard writes it for ``W_d`` (:data:`EN12299_WD`); ``q3`` and ``q4`` are then
        unused.
    k : float
        Static gain of ``W_b``.
    q_lowpass : float or None
        Quality factor of the low-pass at ``f2``. ``None`` (the default) means
        ``q1``: in EN 12299 both band-limiting factors are second-order
        Butterworth sections with the same ``Q``. The paper's eq. (20) prints
        ``Q_2`` in the low-pass factor and then uses ``Q_2 = 0.63`` at ``f4`` in
        eq. (21): read literally, the 100 Hz low-pass would have ``Q = 0.63``
        (an erratum, see :data:`railride.paper.ERRATA`). ``q_lowpass=0.63``,
        i.e. :data:`PAPER_LITERAL_WB`, expresses that literal reading so its
        effect can be computed; a value stays attached to the low-pass even if
        ``q1`` is changed later with :func:`dataclasses.replace`.

    Raises
    ------
    ValueError
        If a constant (or a given ``q_lowpass``) is not a finite number > 0, but for ``f5 = f6 = inf`` together.

    Examples
    --------
    >>> from railride import EN12299_WB, WeightingConstants
    >>> from railride.weighting import EN12299_WD
    >>> WeightingConstants().lowpass_q == EN12299_WB.q1
    True
    >>> EN12299_WD.has_step, EN12299_WB.has_step
    (False, True)
    >>> WeightingConstants(q_lowpass=0.63).lowpass_q
    0.63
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
    q_lowpass: float | None = None

    def __post_init__(self) -> None:
        no_step = all(isinstance(v, (int, float)) and v == math.inf for v in (self.f5, self.f6))
        for name, value in self.__dict__.items():
            if (name == "q_lowpass" and value is None) or (no_step and name in ("f5", "f6")):
                continue
            positive_scalar(name, value, "")  # one of f5, f6 infinite alone is refused here

    @property
    def has_step(self) -> bool:
        """Whether the weighting has the upward step between ``f5`` and ``f6`` (False for ``f5 = f6 = inf``).

        Examples
        --------
        >>> from railride import EN12299_WB
        >>> EN12299_WB.has_step
        True
        """
        return self.f5 != math.inf

    @property
    def lowpass_q(self) -> float:
        """Quality factor actually used for the low-pass at ``f2``: ``q_lowpass``, or ``q1`` when it is ``None``.

        Examples
        --------
        >>> import dataclasses
        >>> from railride import EN12299_WB
        >>> from railride.weighting import PAPER_LITERAL_WB
        >>> EN12299_WB.lowpass_q, PAPER_LITERAL_WB.lowpass_q
        (0.71, 0.63)
        >>> dataclasses.replace(EN12299_WB, q1=0.5).lowpass_q  # unset: it follows q1
        0.5
        >>> dataclasses.replace(PAPER_LITERAL_WB, q1=0.5).lowpass_q  # set: it stays
        0.63
        """
        return self.q1 if self.q_lowpass is None else self.q_lowpass


EN12299_WB = WeightingConstants()
"""EN 12299:2009 constants for vertical comfort (W_b), Q_1 = 0.71 ≈ 1/√2 in both band-limiting factors."""

EN12299_WD = WeightingConstants(f3=2.0, f4=2.0, q2=0.63, f5=math.inf, f6=math.inf, k=1.0)
"""EN 12299 constants of ``W_d``, the weighting of horizontal (longitudinal and lateral) acceleration of the full
index, eq. (18): the band limiting of ``W_a``, the acceleration–velocity transition at 2 Hz (``Q = 0.63``), no
upward step (``f5 = f6 = ∞``), gain ``K = 1``. At 2 Hz its gain is ``√2 · 0.63`` (``s = i ω_3 = i ω_4``)."""

PAPER_LITERAL_WB = WeightingConstants(q_lowpass=EN12299_WB.q2)
"""The paper's eq. (20) read literally: the 100 Hz low-pass of ``W_a`` with ``Q_2`` = 0.63 instead of ``Q_1``.

Not the standard (see :class:`WeightingConstants`); kept to show how little the erratum matters."""


def second_order_factor(f_hz: float, q: float) -> NDArray[np.float64]:
    """Coefficients of the second-order factor ``s² + (2π f / q) s + (2π f)²`` of eqs. (20)–(21).

    The building block of :func:`weighting_wa` and :func:`weighting_wb` (and of the digital weighting of
    :mod:`railride.standard`, which factors the same polynomials into poles and zeros).

    Parameters
    ----------
    f_hz : float
        Corner frequency ``f`` [Hz], > 0.
    q : float
        Quality factor, > 0.

    Returns
    -------
    ndarray, shape (3,)
        ``[1, 2π f / q, (2π f)²]``, highest power first (:func:`numpy.polyval` order).

    Raises
    ------
    TypeError
        If ``f_hz`` or ``q`` is not one real number.
    ValueError
        If either is not finite and > 0.
    """
    w = 2 * np.pi * positive_scalar("f_hz", f_hz, "Hz")
    return np.array([1.0, w / positive_scalar("q", q, ""), w**2])


def weighting_wa(c: WeightingConstants = EN12299_WB) -> signal.TransferFunction:
    """Band-limiting filter ``W_a`` (eq. 20): ``s² (2π f2)² / ([s² + …f1…][s² + …f2…])``.

    Parameters
    ----------
    c : WeightingConstants
        The high-pass at ``c.f1`` takes ``c.q1``, the low-pass at ``c.f2`` takes ``c.lowpass_q``.

    Returns
    -------
    scipy.signal.TransferFunction

    Examples
    --------
    >>> from railride import weighting_wa
    >>> wa = weighting_wa()
    >>> len(wa.poles)
    4
    """
    return _transfer_function(*_wa_coefficients(c))


def weighting_wb(c: WeightingConstants = EN12299_WB) -> signal.TransferFunction:
    """Frequency weighting ``W_b`` (eq. 21), static gain ``K``.

    Parameters
    ----------
    c : WeightingConstants
        Constants (EN 12299 numbering: ``q2`` at ``f4``, ``q3`` at ``f5``, ``q4`` at ``f6``).

    Returns
    -------
    scipy.signal.TransferFunction

    Examples
    --------
    >>> from railride import weighting_gain
    >>> round(float(weighting_gain(1e-4, "b")), 6)
    0.4
    """
    return _transfer_function(*_wb_coefficients(c))


def weighting_wab(c: WeightingConstants = EN12299_WB) -> signal.TransferFunction:
    """Vertical comfort weighting ``W_ab = W_a · W_b`` (eq. 19).

    Parameters
    ----------
    c : WeightingConstants

    Returns
    -------
    scipy.signal.TransferFunction
        The product of :func:`weighting_wa` and :func:`weighting_wb`.

    Examples
    --------
    >>> from railride import weighting_wab
    >>> len(weighting_wab().poles)
    8
    """
    return _transfer_function(*_wab_coefficients(c))


_Coefficients = tuple[NDArray[np.float64], NDArray[np.float64]]


def _wa_coefficients(c: WeightingConstants) -> _Coefficients:
    """``(num, den)`` of ``W_a`` in descending powers of ``s``, ``den`` monic (eq. 20)."""
    num = np.array([(2 * np.pi * c.f2) ** 2, 0.0, 0.0])
    return num, np.polymul(second_order_factor(c.f1, c.q1), second_order_factor(c.f2, c.lowpass_q))


def step_factors(c: WeightingConstants) -> tuple[float, float, NDArray[np.float64], NDArray[np.float64]]:
    """The upward step of ``W_b`` (eq. 21): ``f5²``, ``f6²`` and its numerator and denominator factors; for constants
    without it (``W_d``, ``f5 = f6 = inf``) the limit, a factor of 1 with ``f6² / f5² -> 1``."""
    if not c.has_step:
        return 1.0, 1.0, np.ones(1), np.ones(1)
    return c.f5**2, c.f6**2, second_order_factor(c.f5, c.q3), second_order_factor(c.f6, c.q4)


def _wb_coefficients(c: WeightingConstants) -> _Coefficients:
    """``(num, den)`` of ``W_b`` (or ``W_d``: no upward step), ``den`` monic (eq. 21)."""
    f5_2, f6_2, step_num, step_den = step_factors(c)
    gain = 2 * np.pi * c.k * c.f4**2 * f6_2 / (c.f3 * f5_2)
    num = gain * np.polymul([1.0, 2 * np.pi * c.f3], step_num)
    return num, np.polymul(second_order_factor(c.f4, c.q2), step_den)


def _wab_coefficients(c: WeightingConstants) -> _Coefficients:
    """``(num, den)`` of ``W_ab = W_a · W_b`` (eq. 19)."""
    (na, da), (nb, db) = _wa_coefficients(c), _wb_coefficients(c)
    return np.polymul(na, nb), np.polymul(da, db)


def _transfer_function(num: NDArray[np.float64], den: NDArray[np.float64]) -> signal.TransferFunction:
    from scipy import signal

    return signal.TransferFunction(num, den)


def weighting_gain(f_hz: ArrayLike, which: str = "ab", c: WeightingConstants = EN12299_WB) -> NDArray[np.float64]:
    """Gain ``|H(i 2π f)|`` of ``W_a``, ``W_b`` or ``W_ab`` (with :data:`EN12299_WD`: ``W_d`` and ``W_ad``).

    Parameters
    ----------
    f_hz : float or array
        Frequencies [Hz] within :data:`~railride._checks.FREQUENCY_RANGE_HZ`.
    which : {"a", "b", "ab"}
        The filter: the band limiting, the weighting proper, or their product.
    c : WeightingConstants
        Its constants (:data:`EN12299_WB` vertical, :data:`EN12299_WD` horizontal).

    Returns
    -------
    ndarray
        The gain, shape of ``f_hz``.

    Raises
    ------
    TypeError
        If ``c`` is not a ``WeightingConstants``, ``which`` not a string or ``f_hz`` not real numbers.
    ValueError
        For an unknown ``which`` or a frequency that is empty, not finite or out of range.

    Examples
    --------
    >>> from railride import weighting_gain
    >>> from railride.weighting import PAPER_LITERAL_WB
    >>> round(float(weighting_gain(100.0, "a", PAPER_LITERAL_WB)), 3)  # a low-pass has gain Q at its corner
    0.63
    """
    filters = {"a": _wa_coefficients, "b": _wb_coefficients, "ab": _wab_coefficients}
    if not isinstance(which, str):
        raise TypeError(f"which must be a string, one of 'a', 'b', 'ab', got {type(which).__name__} {show(which)}")
    if which not in filters:
        raise ValueError(f"unknown weighting {show(which)}; expected one of 'a', 'b', 'ab'")
    if not isinstance(c, WeightingConstants):
        raise TypeError(f"c must be a WeightingConstants, got {type(c).__name__}")
    f = frequency("f_hz", f_hz)
    num, den = filters[which](c)
    s = 1j * (2 * np.pi * np.atleast_1d(f))  # H(s) on the imaginary axis, as scipy.signal.freqs evaluates it
    return np.abs(np.polyval(num, s) / np.polyval(den, s)).reshape(f.shape)


@dataclass(frozen=True)
class GainPeak:
    """The maximum of a weighting gain and the band where the gain stays above a share of it.

    Attributes
    ----------
    which : str
        The filter ("a", "b" or "ab").
    f_peak_hz : float
        Frequency of the maximum gain [Hz].
    gain : float
        The maximum gain.
    fraction : float
        The share of the maximum that defines the band.
    band_hz : tuple of float
        ``(lower, upper)`` frequencies where the gain equals ``fraction · gain`` [Hz].
    """

    which: str
    f_peak_hz: float
    gain: float
    fraction: float
    band_hz: tuple[float, float]


def gain_peak(
    which: str = "ab",
    c: WeightingConstants = EN12299_WB,
    *,
    fraction: float = 0.9,
    f_range_hz: tuple[float, float] = (0.1, 400.0),
) -> GainPeak:
    """Where a weighting is most sensitive: its maximum gain and the band above ``fraction`` of it.

    The maximum is located on a logarithmic grid of ``f_range_hz`` and refined
    by a bounded scalar search between the neighbouring nodes; the band edges
    are the roots of ``|H| − fraction · max |H|`` on either side (Brent's method).

    Parameters
    ----------
    which : {"a", "b", "ab"}
        The filter (see :func:`weighting_gain`).
    c : WeightingConstants
        Its constants.
    fraction : float
        Share of the maximum gain that bounds the band, 0 < fraction < 1.
    f_range_hz : tuple of float
        Frequencies searched [Hz].

    Returns
    -------
    GainPeak

    Raises
    ------
    ValueError
        If ``fraction`` is not in (0, 1), the range is not a band, or the gain
        above ``fraction`` of its maximum is not one band strictly inside the range.
    """
    from scipy.optimize import brentq, minimize_scalar

    share = positive_scalar("fraction", fraction, "")
    if share >= 1:
        raise ValueError(f"fraction must be < 1, got {fraction!r}")
    lo, hi = band("search", *f_range_hz)
    f = np.geomspace(lo, hi, 4001)
    g = weighting_gain(f, which, c)
    i = int(np.argmax(g))
    if i in (0, f.size - 1):
        raise ValueError(f"the gain of W_{which} has no interior maximum in {lo:g}–{hi:g} Hz")
    best = minimize_scalar(
        lambda x: -float(weighting_gain(np.exp(x), which, c)),
        bounds=(np.log(f[i - 1]), np.log(f[i + 1])),
        method="bounded",
        options={"xatol": 1e-10},
    )
    f_peak, g_peak = float(np.exp(best.x)), float(-best.fun)
    threshold = share * g_peak
    above = np.flatnonzero(g >= threshold)
    if above[0] == 0 or above[-1] == f.size - 1 or np.any(np.diff(above) != 1):
        raise ValueError(
            f"the gain of W_{which} above {share:g} of its maximum is not one band inside {lo:g}–{hi:g} Hz"
        )

    def excess(x: float) -> float:
        return float(weighting_gain(x, which, c)) - threshold

    edges = (brentq(excess, f[above[0] - 1], f[above[0]]), brentq(excess, f[above[-1]], f[above[-1] + 1]))
    return GainPeak(which, f_peak, g_peak, share, (float(edges[0]), float(edges[1])))
