"""The claims of section 3 (the comfort chapter): the EN 12299 weighting and the Gaussian comfort index.

The weighting claims are about the filters of eqs. (19)–(21) and do not depend
on the vehicle: they are judged the same for any. The Gaussian claim
(eqs. 26–27) is judged for the :class:`~railride.claims.Evidence`'s vehicle
and track at 250 km/h, the speed at which the paper quotes its indices.
"""

from __future__ import annotations

import math

import numpy as np

from railride import formatting
from railride.claims.base import Evidence, Finding, claim
from railride.comfort import DEFAULT_BANDS_HZ, comfort_grid
from railride.response import POINTS, point_transfer
from railride.vehicle import Vehicle, checked_vehicle
from railride.weighting import EN12299_WB, HALF_POWER, SENSITIVE_BAND_HZ, WeightingConstants, gain_peak, weighting_gain

__all__ = [
    "SENSITIVE_BAND_HZ",
    "HALF_POWER",
    "THIRD_OCTAVE",
    "PRINTED_CONSTANTS",
    "USED_CONSTANTS",
    "FIG2_RANGE_HZ",
    "GAUSSIAN_SPEED_KMH",
    "printed_weighting",
    "band_readings",
    "window_quantile_ratio",
    "wab_sensitive_band",
    "wab_constants_en12299",
    "wab_constants_complete",
    "wa_lowpass_q",
    "a95_gaussian",
]

THIRD_OCTAVE = 2 ** (1 / 3)
"""The ratio of a third-octave, the step at which EN 12299 and ISO 2631-1 tabulate their weightings."""

PRINTED_CONSTANTS = {
    "f1": 0.4,
    "f2": 100.0,
    "q1": 0.71,
    "f3": 16.0,
    "f4": 16.0,
    "f5": 2.5,
    "f6": 4.0,
    "q2": 0.63,
    "q4": 0.8,
    "k": 0.4,
}
"""The constants the paper prints under eqs. (20) and (21), typed from its text, by
:class:`~railride.weighting.WeightingConstants` field (frequencies in Hz)."""

USED_CONSTANTS = {20: ("f1", "q1", "f2", "q2"), 21: ("f3", "f4", "q2", "f5", "q3", "f6", "q4", "k")}
"""The constants each of eqs. (20) and (21) uses as printed (eq. 20 with ``Q_2`` in its low-pass factor)."""

FIG2_RANGE_HZ = (0.1, 400.0)
"""The frequencies of the paper's Figs. 2–3 [Hz]."""

GAUSSIAN_SPEED_KMH = 250.0
"""The speed at which the Gaussian shortcut is judged: the paper quotes its indices there [km/h]."""

_SYMBOL = {"q1": "Q_1", "q2": "Q_2", "q3": "Q_3", "q4": "Q_4", "k": "K"}


def _symbol(field: str) -> str:
    return _SYMBOL.get(field, f"f_{field[1:]}")


def printed_weighting() -> WeightingConstants:
    """The weighting of eqs. (20)–(21) as printed: the printed constants, ``Q_2`` in the low-pass of ``W_a``.

    ``Q_3``, which eq. (21) uses but the paper does not give, is the standard's.

    Returns
    -------
    WeightingConstants

    Examples
    --------
    >>> printed_weighting().lowpass_q, printed_weighting().q3
    (0.63, 0.8)
    """
    return WeightingConstants(**PRINTED_CONSTANTS, q_lowpass=PRINTED_CONSTANTS["q2"])


def band_readings(fractions: tuple[float, ...] = (0.9, HALF_POWER, 0.5)) -> dict[str, list]:
    """Where ``|W_ab|`` stays above each share of its maximum, set against the paper's 4–16 Hz.

    Two readings of "the higher sensitivity within 4–16 Hz": 4–16 Hz lies inside
    the band (every frequency of it weighted at least that much), or the band's
    edges lie within a third-octave (:data:`THIRD_OCTAVE`) of 4 and 16 Hz.

    Parameters
    ----------
    fractions : tuple of float
        Shares of the maximum gain, each in (0, 1).

    Returns
    -------
    dict of str to list
        A table: the share (–), its level (dB, ``20 log10 share``), the band's
        edges (Hz), and whether each reading holds (bool).

    Raises
    ------
    ValueError
        For a share outside (0, 1) (see :func:`railride.weighting.gain_peak`).

    Examples
    --------
    >>> r = band_readings()
    >>> [round(x, 1) for x in r["level (dB)"]], r["4–16 Hz inside the band"], r["edges within a third-octave"]
    ([-0.9, -3.0, -6.0], [False, True, True], [True, False, False])
    """
    lo, hi = SENSITIVE_BAND_HZ
    peaks = [gain_peak("ab", fraction=x, f_range_hz=FIG2_RANGE_HZ) for x in fractions]
    edges = [p.band_hz for p in peaks]
    return {
        "gain above, share of the maximum (–)": [p.fraction for p in peaks],
        "level (dB)": [20 * math.log10(p.fraction) for p in peaks],
        "from (Hz)": [a for a, _ in edges],
        "to (Hz)": [b for _, b in edges],
        "4–16 Hz inside the band": [a <= lo and hi <= b for a, b in edges],
        "edges within a third-octave": [max(a / lo, lo / a, b / hi, hi / b) <= THIRD_OCTAVE for a, b in edges],
    }


def window_quantile_ratio(vehicle: Vehicle, speed_kmh: float = GAUSSIAN_SPEED_KMH, track: str = "low") -> dict:
    """EN 12299's ``a_95`` over the rms, per point: the 95th percentile of the 5-s rms values divided by the rms.

    For a stationary Gaussian track, predicted from the spectrum alone
    (:func:`railride.standard.window_statistics`: the 5-s mean square as a Gamma
    variable with the mean and variance the spectrum gives), over each point's
    band of eqs. (26)–(27), on the grid :func:`railride.comfort_grid` builds for
    the vehicle at this speed. The paper's shortcut puts it at ``Φ⁻¹(0.95)``.

    Parameters
    ----------
    vehicle : Vehicle
    speed_kmh : float
        Running speed [km/h].
    track : {"low", "high"}
        Track quality; the ratio does not depend on it (the spectrum only scales).

    Returns
    -------
    dict of str to float
        ``{"C": …, "B1": …, "B2": …}``.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.
    ValueError
        For inputs :func:`railride.comfort_grid` refuses.

    Examples
    --------
    >>> import railride as rr
    >>> r = window_quantile_ratio(rr.PAPER_VEHICLE)
    >>> {p: round(x, 2) for p, x in r.items()}
    {'C': 1.23, 'B1': 1.2, 'B2': 1.23}
    """
    from railride.standard import window_statistics

    vehicle = checked_vehicle("vehicle", vehicle)
    transfer = point_transfer(vehicle, comfort_grid(vehicle=vehicle, speed_kmh=speed_kmh))
    out = {}
    for k, p in enumerate(POINTS):
        stats = window_statistics(transfer, speed_kmh, track, band_hz=DEFAULT_BANDS_HZ[p])
        out[p] = float(np.asarray(stats.p95_over_sigma)[k])
    return out


@claim("wab-sensitive-band")
def wab_sensitive_band(ev: Evidence) -> Finding:
    """The lowest gain of ``W_ab`` over 4–16 Hz, in dB below its maximum [dB].

    The claim holds if every frequency of 4–16 Hz is within 3 dB of the maximum
    (:data:`HALF_POWER`) and the maximum lies inside 4–16 Hz.

    Parameters
    ----------
    ev : Evidence
        Not used: the weighting is the same for every vehicle.

    Returns
    -------
    Finding

    Examples
    --------
    >>> import railride as rr
    >>> f = wab_sensitive_band(Evidence(rr.PAPER_VEHICLE))
    >>> round(f.value, 2), f.holds
    (-2.18, True)
    """
    lo, hi = SENSITIVE_BAND_HZ
    peak = gain_peak("ab", fraction=HALF_POWER, f_range_hz=FIG2_RANGE_HZ)
    f = np.geomspace(lo, hi, 801)
    share = weighting_gain(f, "ab") / peak.gain
    i = int(np.argmin(share))
    lowest_db = 20 * math.log10(float(share[i]))
    holds = bool(share[i] >= HALF_POWER and lo <= peak.f_peak_hz <= hi)
    b_lo, b_hi = peak.band_hz
    detail = (
        f"maximum {formatting.sig(peak.gain, 3)} at {formatting.sig(peak.f_peak_hz, 3)} Hz; lowest in "
        f"{lo:g}–{hi:g} Hz at {formatting.sig(float(f[i]), 2)} Hz; the 3-dB band is "
        f"{formatting.sig(b_lo, 3)}–{formatting.sig(b_hi, 3)} Hz"
    )
    return Finding(lowest_db, detail, holds)


@claim("wab-constants-en12299")
def wab_constants_en12299(ev: Evidence) -> Finding:
    """Whether every constant printed with eqs. (20)–(21) is EN 12299's (:data:`railride.EN12299_WB`).

    Parameters
    ----------
    ev : Evidence
        Not used: the weighting is the same for every vehicle.

    Returns
    -------
    Finding

    Examples
    --------
    >>> import railride as rr
    >>> wab_constants_en12299(Evidence(rr.PAPER_VEHICLE)).detail
    "10 of 10 printed constants equal EN 12299's"
    """
    differ = [n for n, v in PRINTED_CONSTANTS.items() if not math.isclose(v, getattr(EN12299_WB, n), rel_tol=1e-12)]
    detail = f"{len(PRINTED_CONSTANTS) - len(differ)} of {len(PRINTED_CONSTANTS)} printed constants equal EN 12299's"
    if differ:
        detail += "; " + ", ".join(
            f"{_symbol(n)} = {PRINTED_CONSTANTS[n]:g} printed, {getattr(EN12299_WB, n):g} in EN 12299" for n in differ
        )
    return Finding(None, detail, not differ)


@claim("wab-constants-complete")
def wab_constants_complete(ev: Evidence) -> Finding:
    """Whether the paper prints every constant eqs. (20)–(21) use.

    Parameters
    ----------
    ev : Evidence
        Not used: the weighting is the same for every vehicle.

    Returns
    -------
    Finding

    Examples
    --------
    >>> import railride as rr
    >>> f = wab_constants_complete(Evidence(rr.PAPER_VEHICLE))
    >>> f.holds, f.detail
    (False, 'not printed: Q_3 in eq. (21) (EN 12299: 0.8)')
    """
    missing = [(n, eq) for eq, names in USED_CONSTANTS.items() for n in names if n not in PRINTED_CONSTANTS]
    if not missing:
        return Finding(None, "every constant of eqs. (20)–(21) is printed", True)
    listed = ", ".join(f"{_symbol(n)} in eq. ({eq}) (EN 12299: {getattr(EN12299_WB, n):g})" for n, eq in missing)
    return Finding(None, f"not printed: {listed}", False)


@claim("wa-lowpass-q")
def wa_lowpass_q(ev: Evidence) -> Finding:
    """The largest relative difference between ``|W_a|`` as printed and EN 12299's over 0.1–400 Hz (a fraction).

    As printed, eq. (20) has ``Q_2`` = 0.63 in its 100 Hz low-pass factor
    (:func:`printed_weighting`); EN 12299 has ``Q_1`` = 0.71 in both band-limiting
    factors. The claim holds if the two gains agree within 1 %.

    Parameters
    ----------
    ev : Evidence
        Not used: the weighting is the same for every vehicle.

    Returns
    -------
    Finding

    Examples
    --------
    >>> import railride as rr
    >>> f = wa_lowpass_q(Evidence(rr.PAPER_VEHICLE))
    >>> round(f.value, 3), f.holds
    (0.113, False)
    """
    printed = printed_weighting()
    lo, hi = min(b[0] for b in DEFAULT_BANDS_HZ.values()), max(b[1] for b in DEFAULT_BANDS_HZ.values())
    f = np.union1d(np.geomspace(*FIG2_RANGE_HZ, 2001), [lo, hi, printed.f2])
    change = weighting_gain(f, "a", printed) / weighting_gain(f, "a") - 1
    i = int(np.argmax(np.abs(change)))
    inside = (f >= lo) & (f <= hi)
    j = int(np.argmax(np.abs(change[inside])))
    detail = (
        f"{formatting.percent(float(change[i]), 1)} at {formatting.sig(float(f[i]), 3)} Hz; within the "
        f"{lo:g}–{hi:g} Hz of eqs. (26)–(27) at most {formatting.percent(float(change[inside][j]), 2)} "
        f"(at {formatting.sig(float(f[inside][j]), 3)} Hz)"
    )
    worst = float(abs(change[i]))
    return Finding(worst, detail, worst <= 0.01)


@claim("a95-gaussian")
def a95_gaussian(ev: Evidence) -> Finding:
    """EN 12299's ``a_95`` over the rms at 250 km/h, the largest of C, B1 and B2 (the Gaussian shortcut: 1.645).

    Parameters
    ----------
    ev : Evidence
        The vehicle and its track.

    Returns
    -------
    Finding

    Examples
    --------
    >>> import railride as rr
    >>> f = a95_gaussian(Evidence(rr.PAPER_VEHICLE))
    >>> round(f.value, 2), f.detail
    (1.23, 'at 250 km/h: C 1.23, B1 1.20, B2 1.23 times the rms')
    """
    ratio = ev.compute(window_quantile_ratio, GAUSSIAN_SPEED_KMH, ev.track)
    each = ", ".join(f"{p} {formatting.fixed(x, 2)}" for p, x in ratio.items())
    return Finding(max(ratio.values()), f"at {GAUSSIAN_SPEED_KMH:g} km/h: {each} times the rms")
