"""The claims of section 3 (the comfort chapter): the EN 12299 weighting and the Gaussian comfort index.

The weighting claims are about the filters of eqs. (19)–(21) and do not depend
on the vehicle: they are judged the same for any. The Gaussian claim
(eqs. 26–27) is judged for the :class:`~railride.claims.Evidence`'s vehicle
and track at 250 km/h, the speed at which the paper quotes its indices.

Eq. (20) as printed puts ``Q_2`` in the low-pass of ``W_a`` (an erratum, :func:`printed_weighting`); the library
follows EN 12299. Where the printed equation would give a claim another verdict, it is a reading of that claim.
"""

from __future__ import annotations

import math

import numpy as np

from railride import formatting
from railride.claims.base import FAILS, HOLDS, Finding, claim, half_unit
from railride.comfort import DEFAULT_BANDS_HZ
from railride.paper import threshold as threshold_of
from railride.results.base import Evidence
from railride.results.comfort import (
    FIG2_RANGE_HZ,
    GAUSSIAN_SPEED_KMH,
    PRINTED_CONSTANTS,
    SENSITIVE_LEVEL,
    USED_CONSTANTS,
    ReadingLevels,
    SensitiveBand,
    printed_weighting,
    reading_levels,
    sensitive_band,
    sensitive_level_db,
    window_quantile_ratio,
)
from railride.weighting import EN12299_WB, SENSITIVE_BAND_HZ, weighting_gain

_SYMBOL = {"q1": "Q_1", "q2": "Q_2", "q3": "Q_3", "q4": "Q_4", "k": "K"}

LEVEL_DB = sensitive_level_db()
"""How far below its maximum the gain of ``W_ab`` still counts as high, ours [dB] (``sensitive-band-level``)."""

PRINTED = "eq. (20) as printed"
"""The suffix of a reading that applies the paper's eq. (20) literally (``Q_2`` in the low-pass of ``W_a``)."""

INSIDE = "4–16 Hz inside the band of high gain"
EDGES = "the band of high gain is 4–16 Hz, its edges to a third-octave"
"""The two readings of the paper's "higher sensitivity ... within the frequency interval of 4 Hz and 16 Hz"."""


def _symbol(field: str) -> str:
    return _SYMBOL.get(field, f"f_{field[1:]}")


def _verdict(holds: bool) -> str:
    return HOLDS if holds else FAILS


def _levels(r: ReadingLevels) -> str:
    if r.both_db is None:
        return "at no level"
    lo, hi = r.both_db
    return f"from {formatting.fixed(lo, 2)} to {formatting.fixed(hi, 2)} dB below the maximum"


def _band(b: SensitiveBand) -> str:
    return f"{formatting.sig(b.band_hz[0], 3)}–{formatting.sig(b.band_hz[1], 3)} Hz"


@claim("wab-sensitive-band")
def wab_sensitive_band(ev: Evidence, *, threshold: float = LEVEL_DB) -> Finding:
    """Whether ``W_ab`` weights 4–16 Hz most, in two readings, with the gain within ``threshold`` dB of its maximum
    counted as high.

    Read as "4–16 Hz inside the band of high gain" (every frequency of it within ``threshold`` of the maximum, the
    maximum among them), and as "the band of high gain is 4–16 Hz" (each edge within a third-octave of 4 and
    16 Hz). Each is judged with EN 12299's ``W_a`` and, where that changes its verdict, with eq. (20) as printed.
    The value is the lowest gain within 4–16 Hz relative to the maximum [dB].

    ``threshold`` is the level [dB] (:data:`LEVEL_DB` by default).
    """
    level = float(threshold)
    std, lit = sensitive_band(level), sensitive_band(level, printed_weighting())
    readings: list[tuple[str, Finding]] = [(EDGES, Finding(None, f"the band is {_band(std)}", std.edges_near))]
    for name, ours, printed in ((INSIDE, std.inside, lit.inside), (EDGES, std.edges_near, lit.edges_near)):
        if ours != printed:
            readings.append((f"{name}, {PRINTED}", Finding(None, f"the band is {_band(lit)}", printed)))
    lo, hi = SENSITIVE_BAND_HZ
    detail = (
        f"maximum {formatting.sig(std.peak.gain, 3)} at {formatting.sig(std.peak.f_peak_hz, 3)} Hz; within "
        f"{formatting.sig(level, 2)} dB of it over {_band(std)}; the lowest gain in {lo:g}–{hi:g} Hz "
        f"{formatting.fixed(-std.lowest_db, 2)} dB below it, at {formatting.sig(std.lowest_hz, 2)} Hz"
    )
    if len(readings) == 1:
        detail += f"; the same verdicts with {PRINTED}"
    ours_levels, printed_levels = reading_levels(), reading_levels(printed_weighting())
    facts = {
        "level": f"{formatting.sig(level, 2)} dB",
        "reason": threshold_of(SENSITIVE_LEVEL).reason,
        "band": _band(std),
        "lowest": f"{formatting.fixed(-std.lowest_db, 2)} dB",
        "inside": _verdict(std.inside),
        "edges": _verdict(std.edges_near),
        "both": _levels(ours_levels),
        "both_printed": _levels(printed_levels),
    }
    return Finding(std.lowest_db, detail, std.inside, reading=INSIDE, readings=tuple(readings), facts=facts)


@claim("wab-constants-en12299")
def wab_constants_en12299(ev: Evidence) -> Finding:
    """Whether every constant printed with eqs. (20)–(21) is EN 12299's (:data:`railride.EN12299_WB`)."""
    differ = [n for n, v in PRINTED_CONSTANTS.items() if not math.isclose(v, getattr(EN12299_WB, n), rel_tol=1e-12)]
    detail = f"{len(PRINTED_CONSTANTS) - len(differ)} of {len(PRINTED_CONSTANTS)} printed constants equal EN 12299's"
    if differ:
        detail += "; " + ", ".join(
            f"{_symbol(n)} = {PRINTED_CONSTANTS[n]:g} printed, {getattr(EN12299_WB, n):g} in EN 12299" for n in differ
        )
    return Finding(None, detail, not differ)


@claim("wab-constants-complete")
def wab_constants_complete(ev: Evidence) -> Finding:
    """Whether the paper prints every constant eqs. (20)–(21) use."""
    missing = [(n, eq) for eq, names in USED_CONSTANTS.items() for n in names if n not in PRINTED_CONSTANTS]
    if not missing:
        return Finding(None, "every constant of eqs. (20)–(21) is printed", True)
    listed = ", ".join(f"{_symbol(n)} in eq. ({eq}) (EN 12299: {getattr(EN12299_WB, n):g})" for n, eq in missing)
    facts = {
        "missing": ", ".join(f"{_symbol(n)} (eq. {eq})" for n, eq in missing),
        "standard": ", ".join(f"{_symbol(n)} = {getattr(EN12299_WB, n):g}" for n, _ in missing),
    }
    return Finding(None, f"not printed: {listed}", False, facts=facts)


@claim("wa-lowpass-q")
def wa_lowpass_q(ev: Evidence) -> Finding:
    """The largest relative difference between ``|W_a|`` as printed and EN 12299's over 0.1–400 Hz (a fraction).

    As printed, eq. (20) has ``Q_2`` = 0.63 in its 100 Hz low-pass factor (:func:`printed_weighting`); EN 12299 has
    ``Q_1`` = 0.71 in both band-limiting factors. The claim holds if the two gains agree, at every frequency of
    Fig. 2, within what rounding ``Q_1`` to its printed digits can change (half a unit of its last digit, the one
    tolerance rule of the claims).
    """
    from dataclasses import replace

    printed = printed_weighting()
    lo, hi = min(b[0] for b in DEFAULT_BANDS_HZ.values()), max(b[1] for b in DEFAULT_BANDS_HZ.values())
    f = np.union1d(np.geomspace(*FIG2_RANGE_HZ, 2001), [lo, hi, printed.f2])
    standard = weighting_gain(f, "a")
    change = weighting_gain(f, "a", printed) / standard - 1
    half = half_unit(f"{PRINTED_CONSTANTS['q1']:g}")  # half a unit of the last digit of Q_1 as printed
    rounding = max(
        float(np.abs(weighting_gain(f, "a", replace(EN12299_WB, q_lowpass=EN12299_WB.q1 + d)) / standard - 1).max())
        for d in (-half, half)
    )
    i = int(np.argmax(np.abs(change)))
    inside = (f >= lo) & (f <= hi)
    j = int(np.argmax(np.abs(change[inside])))
    worst, in_band = float(abs(change[i])), float(change[inside][j])
    detail = (
        f"{formatting.percent(float(change[i]), 1)} at {formatting.sig(float(f[i]), 3)} Hz, where rounding Q_1 "
        f"moves the gain by {formatting.percent(rounding, 1, signed=False)}; within the {lo:g}–{hi:g} Hz of "
        f"eqs. (26)–(27) at most {formatting.percent(in_band, 2)} (at {formatting.sig(float(f[inside][j]), 3)} Hz)"
    )
    facts = {
        "gain_printed": formatting.fixed(float(weighting_gain(printed.f2, "a", printed)), 2),
        "gain_standard": formatting.fixed(float(weighting_gain(printed.f2, "a")), 2),
        "in_band": formatting.percent(abs(in_band), 2, signed=False),
        "in_band_hz": f"{formatting.sig(float(f[inside][j]), 3)} Hz",
    }
    return Finding(worst, detail, worst <= rounding, facts=facts)


def _ratio_text(ratio: dict[str, float]) -> str:
    return ", ".join(f"{p} {formatting.fixed(x, 2)}" for p, x in ratio.items())


@claim("a95-gaussian")
def a95_gaussian(ev: Evidence) -> Finding:
    """EN 12299's ``a_95`` over the rms at 250 km/h, the largest of C, B1 and B2 (the Gaussian shortcut: 1.645).

    Computed with EN 12299's ``W_a`` and with eq. (20) as printed, two readings judged alike.
    """
    from railride.formatting import percent
    from railride.paper import printed_value

    ratio = ev.compute(window_quantile_ratio, GAUSSIAN_SPEED_KMH, ev.track)
    printed = ev.compute(window_quantile_ratio, GAUSSIAN_SPEED_KMH, ev.track, weighting=printed_weighting())
    detail = f"at {GAUSSIAN_SPEED_KMH:g} km/h: {_ratio_text(ratio)} times the rms"
    readings = (
        (PRINTED, Finding(max(printed.values()), _ratio_text(printed))),
    )  # judged alike; DEPENDS if they differ
    excess = [printed_value("a95-gaussian") / x - 1 for x in ratio.values()]
    facts = {
        "lowest": formatting.fixed(min(ratio.values()), 2),
        "highest": formatting.fixed(max(ratio.values()), 2),
        "excess": f"{percent(min(excess), 0, signed=False)} to {percent(max(excess), 0, signed=False)}",
    }
    return Finding(max(ratio.values()), detail, readings=readings, reading="EN 12299's W_a", facts=facts)
