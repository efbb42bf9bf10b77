"""The claims of section 4 (the filtering chapter): the filtering velocities and the bounds the text reads off them.

Every velocity here is a filtering velocity of eqs. (28)–(31) (:func:`railride.filtering_velocities`, ``n <= 15`` as
in the paper's Figs. 7–8, :data:`~railride.results.filtering.N_MAX`) at the carbody frequencies of
:meth:`Evidence.frequencies`: the paper's 1.17, 1.53 and 8 Hz for its own vehicle (the 8 Hz is the free-free bending
frequency of its carbody beam), the vehicle's own modes for any other (the coupled bending mode).

The readings the paper's words allow, each judged (:data:`~railride.claims.DEPENDS` unless they agree):

* the pitch frequency: the paragraph on Fig. 8 prints it as 1.46 Hz (:data:`~railride.paper.STRAY_PITCH_HZ`), the
  figures and the rest of the paper use 1.53 Hz; its claims are judged at both, for Table 1 (another vehicle has
  its own pitch mode only);
* the label of eq. (31): the text prints that of eq. (30), the caption of Fig. 8(b) the one the kinematics give (the
  errata). Only ``filtered-motions`` depends on it: read with the printed label, the sentences on the "symmetrical
  bounce and antisymmetrical pitch" (55, 65, 365 km/h) would take in eq. (31)'s velocities too, whose largest below
  its maximum, ``a_c f``, lies below eq. (30)'s ``4 a_c f / 3`` for any vehicle, so their numbers are the same;
* what is set aside: the paragraph on Fig. 8 sets the largest velocity of each family aside; its "most" and the
  conclusion of the section are judged with and without it.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import replace

import numpy as np

from railride import formatting
from railride.claims.base import Finding, claim
from railride.geometric import FILTERED_MOTIONS, filtering_check, filtering_family
from railride.paper import STRAY_PITCH_HZ, threshold
from railride.results.base import Evidence
from railride.results.filtering import N_MAX

LOW_SPEED_KMH = threshold("low-speed").value
"""The largest speed the claims call low (a threshold of ours, ``data/claims/thresholds.toml``) [km/h]."""

HIGH_SPEED_KMH = threshold("high-speed").value
"""The smallest speed the claims call high (a threshold of ours: the EU's high-speed lines) [km/h]."""

VERY_LOW_KMH = 20.0
"""The paper's "very low values, under 20 km/h" (section 4, on Fig. 8) [km/h]."""

BENDING_MOST_KMH = 150.0
"""The paper's "most of the filtering velocities do not exceed 150 km/h" at the bending frequency [km/h]."""

PRINTED_FILTERED_MOTIONS = {**FILTERED_MOTIONS, 31: FILTERED_MOTIONS[30]}
"""The motions each of eqs. (28)–(31) filters as the text of section 4 labels them: eq. (31) with the label of eq. (30)
repeated (the errata; the caption of Fig. 8(b) gives :data:`~railride.geometric.FILTERED_MOTIONS`)."""

_EXCITED = 1e-3  # a motion at least this share of its input is excited (the filtered ones are at round-off, < 1e-9)
_VANISHED = 1e-9

_SETS = ("every velocity", "each family's largest set aside")


def _speeds(ev: Evidence, f_hz: float, equation: int) -> np.ndarray:
    return ev.compute(filtering_family, f_hz, equation, N_MAX).speed_kmh


def _hz(f_hz: float) -> str:
    return f"{formatting.sig(f_hz, 3)} Hz"


def _at(ev: Evidence, mode: str, f_hz: float | None = None) -> str:
    """Where a velocity is evaluated, the frequency named as what it is: the paper's, the one the sentence prints,
    or the vehicle's own mode (the bending one the coupled bending mode)."""
    own = ev.frequencies()[mode]
    f = own if f_hz is None else f_hz
    if f != own:
        return f"the printed {_hz(f)}"
    if ev.paper_vehicle:
        return f"the paper's {_hz(f)}"
    return f"its coupled bending mode, {_hz(f)}" if mode == "bending" else f"its carbody {mode} mode, {_hz(f)}"


def _pitch_readings(ev: Evidence) -> list[tuple[str, float]]:
    """The pitch frequencies the paragraph on Fig. 8 can be read at: for Table 1 that of Figs. 7–8 and the one the
    paragraph prints; for another vehicle its own pitch mode only (no reading)."""
    own = ev.frequencies()["pitch"]
    if not ev.paper_vehicle:
        return [("", own)]
    return [(f"pitch {_hz(own)} (Figs. 7-8)", own), (f"pitch {_hz(STRAY_PITCH_HZ)} (as printed)", STRAY_PITCH_HZ)]


def _read(found: Sequence[tuple[str, Finding]], facts: dict[str, str] | None = None) -> Finding:
    """The first finding, with the others as its readings (none if there is one) and the facts for the note."""
    (name, main), *others = found
    main = replace(main, facts={**main.facts, **(facts or {})})
    return replace(main, reading=name, readings=tuple(others)) if others else main


def _second(ev: Evidence, mode: str, equation: int, f_hz: float | None = None) -> Finding:
    """The largest velocity of a carbody family once its own largest is set aside (the text's reading of Fig. 8)."""
    f = ev.frequencies()[mode] if f_hz is None else f_hz
    n = 1 if equation == 30 else 2
    return Finding(float(_speeds(ev, f, equation)[1]), f"eq. ({equation}), n = {n}, at {_at(ev, mode, f)}")


def _at_pitch(ev: Evidence, equation: int) -> Finding:
    """:func:`_second` at each pitch frequency the sentence can be read at, with the facts for the note."""
    readings = _pitch_readings(ev)
    found = [(name, _second(ev, "pitch", equation, f)) for name, f in readings]
    facts = {"f_fig": formatting.sig(readings[0][1], 3), "v_fig": _kmh(found[0][1].value)}
    if len(found) > 1:
        facts |= {"f_text": formatting.sig(readings[1][1], 3), "v_text": _kmh(found[1][1].value)}
    return _read(found, facts)


def _kmh(value: float | None, digits: int = 3) -> str:
    return formatting.sig(float(value), digits) if value is not None else ""


@claim("v-bogie-rigid-max")
def bogie_rigid_max(ev: Evidence) -> Finding:
    """Largest bogie-wheelbase filtering velocity (eqs. 28–29) at the bounce and pitch frequencies [km/h]."""
    values = {}
    for mode in ("bounce", "pitch"):
        for eq in (28, 29):
            values[mode, eq] = float(_speeds(ev, ev.frequencies()[mode], eq).max())
    (mode, eq), top = max(values.items(), key=lambda kv: kv[1])
    return Finding(top, f"eq. ({eq}), n = {0 if eq == 28 else 1}, at {_at(ev, mode)}")


@claim("v-bogie-bending-second")
def bogie_bending_second(ev: Evidence) -> Finding:
    """Largest bogie-wheelbase velocity at the bending frequency, the largest of each equation (each diagram of
    Fig. 7) set aside [km/h].

    With the facts ``v29`` (the largest of eq. 29, set aside) and ``v`` for the note.
    """
    f = ev.frequencies()["bending"]
    rest = {eq: float(_speeds(ev, f, eq)[1]) for eq in (28, 29)}
    eq = max(rest, key=rest.get)
    largest29 = float(_speeds(ev, f, 29)[0])
    detail = f"eq. ({eq}), n = {1 if eq == 28 else 2}, at {_at(ev, 'bending')}"
    return Finding(rest[eq], detail, facts={"v": _kmh(rest[eq]), "v29": _kmh(largest29)})


@claim("v-eq30-bounce")
def eq30_bounce(ev: Evidence) -> Finding:
    """Eq. (30) at the bounce frequency, its largest set aside: ``4 a_c f / 3`` [km/h]."""
    return _second(ev, "bounce", 30)


@claim("v-eq30-pitch")
def eq30_pitch(ev: Evidence) -> Finding:
    """Eq. (30) at the pitch frequency, its largest set aside, ``4 a_c f / 3`` [km/h]; for Table 1 at the 1.53 Hz of
    Figs. 7–8 and, a second reading, at the 1.46 Hz the sentence prints.

    With the facts ``f_fig``, ``v_fig`` (and ``f_text``, ``v_text``) for the note.
    """
    return _at_pitch(ev, 30)


@claim("v-eq31-bounce")
def eq31_bounce(ev: Evidence) -> Finding:
    """Eq. (31) at the bounce frequency, its largest set aside: ``a_c f`` [km/h].

    With the facts ``v`` (four digits) and ``f`` for the note.
    """
    found = _second(ev, "bounce", 31)
    return replace(found, facts={"v": _kmh(found.value, 4), "f": formatting.sig(ev.frequencies()["bounce"], 3)})


@claim("v-eq31-pitch")
def eq31_pitch(ev: Evidence) -> Finding:
    """Eq. (31) at the pitch frequency, its largest set aside, ``a_c f`` [km/h]; for Table 1 at 1.53 and 1.46 Hz.

    With the facts ``f_fig``, ``v_fig`` (and ``f_text``, ``v_text``) for the note.
    """
    return _at_pitch(ev, 31)


@claim("v-eq30-bending")
def eq30_bending(ev: Evidence) -> Finding:
    """Eq. (30) at the bending frequency, its largest set aside [km/h]."""
    return _second(ev, "bending", 30)


@claim("v-eq31-bending")
def eq31_bending(ev: Evidence) -> Finding:
    """Eq. (31) at the bending frequency, its largest set aside [km/h]."""
    return _second(ev, "bending", 31)


def _share(ev: Evidence, freqs: Sequence[float], limit_kmh: float, below: Callable, relation: str) -> list[Finding]:
    """The share of the velocities of eqs. (30)–(31) at ``freqs`` that are ``below`` the limit: every one, and each
    family's largest set aside (the two readings, in :data:`_SETS` order; each detail gives both counts)."""
    counts = []
    for aside in (False, True):
        v = np.concatenate([_speeds(ev, f, eq)[1 if aside else 0 :] for f in freqs for eq in (30, 31)])
        inside = below(v, limit_kmh)
        counts.append((float(np.mean(inside)), int(inside.sum()), v.size))
    (_, k0, n0), (_, k1, n1) = counts
    detail = f"{k0} of {n0} velocities {relation} {limit_kmh:g} km/h, {k1} of {n1} with each family's largest set aside"
    return [Finding(share, detail) for share, _, _ in counts]


@claim("share-rigid-below-20")
def share_rigid_below_20(ev: Evidence) -> Finding:
    """Share of the carbody-wheelbase velocities (eqs. 30–31) below 20 km/h at the bounce and pitch frequencies.

    Read with every velocity and with each family's largest set aside, and for Table 1 at both pitch frequencies
    of the paragraph (1.53 and 1.46 Hz).
    """
    bounce = ev.frequencies()["bounce"]
    found = []
    for pitch_name, pitch in _pitch_readings(ev):
        shares = _share(ev, (bounce, pitch), VERY_LOW_KMH, np.less, "below")
        for set_name, finding in zip(_SETS, shares, strict=True):
            found.append((f"{set_name}, {pitch_name}" if pitch_name else set_name, finding))
    return _read(found)


@claim("share-bending-below-150")
def share_bending_below_150(ev: Evidence) -> Finding:
    """Share of the carbody-wheelbase velocities at the bending frequency at most 150 km/h, every velocity and each
    family's largest set aside.
    """
    shares = _share(ev, (ev.frequencies()["bending"],), BENDING_MOST_KMH, np.less_equal, "at most")
    return _read(list(zip(_SETS, shares, strict=True)))


def _motions_check(cols, labels) -> Finding:
    """Whether each equation filters exactly the motions ``labels`` give it, at every velocity of ``cols``."""
    motions = list(cols["motion"])
    filtered, unfiltered = [], []
    for eq, names in labels.items():
        amp = np.asarray(cols[f"eq. ({eq})"])
        for i, name in enumerate(motions):
            (filtered if name in names else unfiltered).append(float(amp[i]))
    worst_filtered, least_unfiltered = max(filtered), min(unfiltered)
    holds = worst_filtered < _VANISHED and least_unfiltered > _EXCITED
    if worst_filtered < _VANISHED:
        head = "every motion named vanishes (below 1e-9 of its input)"
    else:
        head = f"a motion named stays at {_share_text(worst_filtered)} of its input"
    if least_unfiltered > _EXCITED:
        tail = f"the others excited at {_share_text(least_unfiltered)} of their input or more"
    else:
        tail = "a motion not named vanishes too"
    return Finding(None, f"{head}; {tail}", holds, facts={"left": _share_text(worst_filtered)})


def _share_text(x: float) -> str:
    return formatting.percent(x, 0, signed=False)


@claim("filtered-motions")
def filtered_motions(ev: Evidence) -> Finding:
    """Whether each of eqs. (28)–(31) filters exactly the wheelset-plane motions the paper names (Figs. 4–6).

    At every filtering velocity of an equation (``n <= 15``, at the bounce frequency) the plane motions it filters
    must vanish (below 1e-9), and each motion it does not filter must be excited at one of them at least. Eq. (31)
    is read with the label of the caption of Fig. 8(b) (the errata) and with the one the text prints (that of
    eq. 30). Pure kinematics: the verdict is the same for any wheelset geometry.

    With the fact ``left`` (the largest motion left that the printed label says is filtered) for the note.
    """
    cols = ev.compute(filtering_check, ev.frequencies()["bounce"], N_MAX)
    errata, printed = _motions_check(cols, FILTERED_MOTIONS), _motions_check(cols, PRINTED_FILTERED_MOTIONS)
    return _read(
        [("eq. (31) as the caption of Fig. 8(b) labels it", errata), ("eq. (31) as the text labels it", printed)],
        {"left": printed.facts["left"]},
    )


_ASIDE = "each carbody family's largest set aside"


def _top(ev: Evidence, modes: Sequence[str], aside: bool) -> Finding:
    """The largest velocity of eqs. (28)–(31) at the frequencies ``modes``, and where it is: the carbody families'
    largest set aside if ``aside`` (the bogie families count in full, as the text reads Fig. 7)."""
    values = {}
    for mode in modes:
        for eq in (28, 29, 30, 31):
            k = 1 if (aside and eq in (30, 31)) else 0
            values[mode, eq, k + (eq in (29, 31))] = float(_speeds(ev, ev.frequencies()[mode], eq)[k])
    (mode, eq, n), top = max(values.items(), key=lambda kv: kv[1])
    return Finding(top, f"eq. ({eq}), n = {n}, at {_at(ev, mode)}")


@claim("rigid-filtering-low")
def rigid_filtering_low(ev: Evidence, *, threshold: float = LOW_SPEED_KMH) -> Finding:
    """Largest filtering velocity at the bounce and pitch frequencies [km/h], and whether it is low (at most
    ``threshold``).

    Read with each carbody family's largest set aside (the section's analysis, which its conclusion summarises)
    and with every velocity (the paper's Conclusions repeat the sentence without the analysis).

    ``threshold`` is the largest speed called low [km/h] (ours: ``low-speed`` of ``data/claims/thresholds.toml``).
    With the facts ``aside``, ``every`` (the largest velocity of each reading) and ``where`` for the note.
    """
    found = [(name, _top(ev, ("bounce", "pitch"), aside)) for aside, name in ((True, _ASIDE), (False, _SETS[0]))]
    found = [(name, replace(f, holds=f.value <= threshold)) for name, f in found]
    facts = {"aside": _kmh(found[0][1].value), "every": _kmh(found[1][1].value), "where": found[1][1].detail}
    return _read(found, facts)


@claim("bending-filtering-high")
def bending_filtering_high(ev: Evidence, *, threshold: float = HIGH_SPEED_KMH) -> Finding:
    """Largest filtering velocity at the bending frequency [km/h], and whether it reaches high speed (at least
    ``threshold``).

    Read with each carbody family's largest set aside (the section's analysis) and with every velocity.

    ``threshold`` is the smallest speed called high [km/h] (ours: ``high-speed`` of ``data/claims/thresholds.toml``).
    """
    found = [(name, _top(ev, ("bending",), aside)) for aside, name in ((True, _ASIDE), (False, _SETS[0]))]
    return _read([(name, replace(f, holds=f.value >= threshold)) for name, f in found])
