"""Every claim: read from ``data/claims/CHAPTER.toml``, joined to its function, evaluated for a vehicle and shown as a
table, records for JSON, or a summary."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import replace
from functools import cache
from typing import Any

from railride.claims.base import (
    CHAPTERS,
    DEPENDS,
    FAILS,
    FUNCTIONS,
    HOLDS,
    NOT_APPLICABLE,
    NUMBERED,
    UNDECIDED,
    WITHIN,
    Claim,
    Finding,
    Verdict,
    judge,
)
from railride.paper import UNKNOWNS, claim_entries, threshold
from railride.results.base import Evidence
from railride.vehicle import PAPER_VEHICLE, Vehicle


@cache
def all_claims() -> tuple[Claim, ...]:
    """Every claim, chapter by chapter in the paper's order, each chapter's in file order (read once).

    Returns
    -------
    tuple of Claim

    Raises
    ------
    ValueError
        If an id appears twice, or a claim has no function (or a function no claim).

    Examples
    --------
    >>> from railride.claims import all_claims
    >>> [c.id for c in all_claims()][:2]
    ['f-bounce', 'f-pitch']
    """
    _load_functions()
    out: list[Claim] = []
    for chapter, entry in claim_entries():
        out.append(Claim(chapter=chapter, **_with_threshold(entry)))
    ids = [c.id for c in out]
    twice = sorted({i for i in ids if ids.count(i) > 1})
    if twice:
        raise ValueError(f"claim ids must be unique, repeated: {', '.join(twice)}")
    missing = sorted(set(ids) - set(FUNCTIONS))
    orphans = sorted(set(FUNCTIONS) - set(ids))
    if missing or orphans:
        raise ValueError(f"claims without a function: {missing}; functions without a claim: {orphans}")
    return tuple(out)


_TEXTS = ("statement", "computed", "criterion_text", "note")


def _with_threshold(entry: Mapping[str, Any]) -> dict[str, Any]:
    """The entry's fields, ``{threshold}`` in its texts replaced by the value of its threshold of ours."""
    fields = dict(entry)
    if fields.get("threshold"):
        value = threshold(fields["threshold"]).text
        for key in _TEXTS:
            if key in fields:
                fields[key] = fields[key].replace("{threshold}", value)
    return fields


def _load_functions() -> None:
    # the chapters' claim functions register themselves on import
    from railride.claims import comfort, filtering, model, results  # noqa: F401


def get_claim(claim_id: str) -> Claim:
    """The claim with id ``claim_id``.

    Parameters
    ----------
    claim_id : str

    Returns
    -------
    Claim

    Raises
    ------
    TypeError
        If ``claim_id`` is not a string.
    ValueError
        For an unknown id.

    Examples
    --------
    >>> from railride.claims import get_claim
    >>> get_claim("n-mv-c-250").paper
    1.91
    """
    if not isinstance(claim_id, str):
        raise TypeError(f"a claim id is a string, got {type(claim_id).__name__}")
    for c in all_claims():
        if c.id == claim_id:
            return c
    raise ValueError(f"no claim with id {claim_id!r}")


def claim_function(claim_id: str) -> Callable[[Evidence], Finding]:
    """The function that computes claim ``claim_id`` from an :class:`Evidence`.

    Parameters
    ----------
    claim_id : str

    Returns
    -------
    callable

    Raises
    ------
    TypeError, ValueError
        As :func:`get_claim`.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.claims import claim_function
    >>> from railride.results import Evidence
    >>> claim_function("f-bounce")(Evidence(rr.PAPER_VEHICLE)).value > 1.1
    True
    """
    get_claim(claim_id)
    return FUNCTIONS[claim_id]


def _select(chapter: str | None, section: int | None, ids: Iterable[str] | None) -> list[Claim]:
    if chapter is not None and chapter not in CHAPTERS:
        raise ValueError(f"chapter must be one of {CHAPTERS}, got {chapter!r}")
    if section is not None:
        if isinstance(section, bool) or not isinstance(section, int):
            raise TypeError(f"section must be a whole number, got {type(section).__name__}")
        known = sorted({c.section for c in all_claims()})
        if section not in known:
            raise ValueError(f"the claims come from sections {known} of the paper, got section {section}")
    if isinstance(ids, str):
        raise TypeError("ids must be a list of claim ids, not one string")
    chosen = [get_claim(i) for i in ids] if ids is not None else list(all_claims())
    return [
        c for c in chosen if (chapter is None or c.chapter == chapter) and (section is None or c.section == section)
    ]


def evaluate(
    vehicle: Vehicle | Evidence = PAPER_VEHICLE,
    *,
    chapter: str | None = None,
    section: int | None = None,
    ids: Iterable[str] | None = None,
) -> list[Verdict]:
    """The verdict on every selected claim for ``vehicle``.

    Parameters
    ----------
    vehicle : Vehicle or Evidence
        The vehicle (with the low-quality track of the paper's section 5), or an
        :class:`Evidence` already holding computed data to reuse.
    chapter : str, optional
        Only the claims a chapter discusses.
    section : int, optional
        Only the claims of one section of the paper.
    ids : list of str, optional
        Only these claims, in this order.

    Returns
    -------
    list of Verdict

    Raises
    ------
    TypeError
        If ``vehicle`` is neither a Vehicle nor an Evidence, or a selector has the wrong type.
    ValueError
        For an unknown chapter, section or id, or a vehicle the library refuses.

    Examples
    --------
    >>> from railride.claims import evaluate
    >>> [v.status for v in evaluate(ids=["f-bounce", "v-eq30-pitch"])]
    ['holds within the tolerance', 'does not hold']
    """
    ev = vehicle if isinstance(vehicle, Evidence) else Evidence(vehicle)
    return [judge(c, _finding(c, ev), ev.paper_vehicle) for c in _select(chapter, section, ids)]


def _finding(c: Claim, ev: Evidence) -> Finding:
    """What the claim function finds for ``ev``; for a printed number of the paper's vehicle, also ours at the ends of
    what the paper leaves open (:data:`~railride.claims.base.UNKNOWNS`), which widens its tolerance."""
    found = FUNCTIONS[c.id](ev)
    if not (ev.paper_vehicle and c.criterion in NUMBERED):
        return found
    ends = [FUNCTIONS[c.id](other) for other in _unknown_ends(ev)]
    readings = tuple(
        (name, _spread(f, [dict(e.readings).get(name) for e in ends])) for name, f in found.readings
    )  # each reading with its own spread over the unknowns
    return replace(_spread(found, ends), readings=readings)


def _spread(found: Finding, ends: list[Finding | None]) -> Finding:
    """``found`` with ``spread``: its value's range over the findings at the unknowns' ends (none if one lacks it)."""
    values = [e.value for e in ends if e is not None]
    if found.value is None or len(values) != len(ends) or None in values:
        return found
    return replace(found, spread=(min(values), max(values)))


def _unknown_ends(ev: Evidence) -> tuple[Evidence, ...]:
    """The vehicle at each end of every unknown's range, each an Evidence kept with ``ev`` (computed once)."""
    return ev.compute(_ends, ev.track, ev.bending_hz)


def _ends(vehicle: Vehicle, track: str, bending_hz: tuple[float, ...]) -> tuple[Evidence, ...]:
    return tuple(
        Evidence(vehicle.replace(**{name: value}), track, bending_hz=bending_hz)
        for name, span in UNKNOWNS.items()
        for value in span
    )  # on the chapter's inputs, as the claim itself


COUNTED = (HOLDS, WITHIN, FAILS, UNDECIDED, DEPENDS, NOT_APPLICABLE)
"""The verdicts :func:`counts` and :func:`summary` count, in the order they name them."""


def counts(verdicts: Iterable[Verdict]) -> dict[str, int]:
    """How many verdicts have each status of :data:`COUNTED` (zeros included).

    Parameters
    ----------
    verdicts : iterable of Verdict

    Returns
    -------
    dict of str to int

    Examples
    --------
    >>> from railride.claims import counts, evaluate
    >>> counts(evaluate(ids=["f-bounce", "v-eq30-pitch"]))["does not hold"]
    1
    """
    vs = list(verdicts)
    return {s: sum(v.status == s for v in vs) for s in COUNTED}


def summary(verdicts: Iterable[Verdict]) -> str:
    """How many of the claims hold, in one sentence: those that hold, do not, are not shown or depend on the reading.

    Parameters
    ----------
    verdicts : iterable of Verdict

    Returns
    -------
    str
        E.g. ``"17 of 21 claims hold (3 within the tolerance); 2 do not; 2 are not shown (no evidence either
        way)"``; for another vehicle the claims about Table 1 are counted apart.

    Examples
    --------
    >>> from railride.claims import evaluate, summary
    >>> summary(evaluate(ids=["f-bounce", "v-eq30-pitch"]))
    '1 of 2 claims holds (1 within the tolerance); 1 does not'
    >>> import railride as rr
    >>> summary(evaluate(rr.PAPER_VEHICLE.replace(carbody_mass=40e3), ids=["f-bounce", "n-mv-c-250"]))
    'none of the 2 claims applies: they are about the vehicle of Table 1'
    """
    vs = list(verdicts)
    n = counts(vs)
    n_na, n_judged = n[NOT_APPLICABLE], len(vs) - n[NOT_APPLICABLE]
    if not vs:
        return "no claims were selected"
    if not n_judged:
        if n_na == 1:
            return "the claim does not apply: it is about the vehicle of Table 1"
        return f"none of the {n_na} claims applies: they are about the vehicle of Table 1"

    def verb(k: int, one: str, many: str) -> str:
        return one if k == 1 else many

    n_hold = n[HOLDS] + n[WITHIN]
    text = f"{n_hold} of {n_judged} claims {verb(n_hold, 'holds', 'hold')}"
    if n[WITHIN]:
        text += f" ({n[WITHIN]} within the tolerance)"
    if n[FAILS]:
        text += f"; {n[FAILS]} {verb(n[FAILS], 'does', 'do')} not"
    if n[UNDECIDED]:
        text += f"; {n[UNDECIDED]} {verb(n[UNDECIDED], 'is', 'are')} not shown (no evidence either way)"
    if n[DEPENDS]:
        text += f"; {n[DEPENDS]} {verb(n[DEPENDS], 'depends', 'depend')} on the reading of the paper's words"
    if n_na:
        text += f"; {n_na} about the vehicle of Table 1 {verb(n_na, 'does', 'do')} not apply"
    return text


def columns(verdicts: Iterable[Verdict]) -> dict[str, list[str]]:
    """The verdicts as table columns (``railride reproduce``'s ``claims.csv`` and ``claims.md``).

    Parameters
    ----------
    verdicts : iterable of Verdict

    Returns
    -------
    dict of str to list of str
        Columns ``id, section, where in the paper, claim, paper, ours, verdict, note``.

    Examples
    --------
    >>> from railride.claims import columns, evaluate
    >>> cols = columns(evaluate(ids=["f-bounce"]))
    >>> cols["ours"], cols["verdict"]
    (['1.175 Hz'], ['holds within the tolerance; +0.4 % from the paper'])
    """
    vs = list(verdicts)
    return {
        "id": [v.claim.id for v in vs],
        "section": [str(v.claim.section) for v in vs],
        "where in the paper": [v.claim.where for v in vs],
        "claim": [v.claim.statement for v in vs],
        "paper": [v.paper for v in vs],
        "ours": [v.ours for v in vs],
        "verdict": [v.text for v in vs],
        "note": [v.note for v in vs],
    }


def records(verdicts: Iterable[Verdict]) -> list[dict[str, Any]]:
    """The verdicts as plain records for JSON: every field of the claim, our value and the verdict.

    Parameters
    ----------
    verdicts : iterable of Verdict

    Returns
    -------
    list of dict
        One dict per verdict; numbers are floats (or ``None``), never NaN.

    Examples
    --------
    >>> from railride.claims import evaluate, records
    >>> r = records(evaluate(ids=["v-eq30-pitch"]))[0]
    >>> r["status"], r["paper"], round(r["ours"], 1), r["unit"]
    ('does not hold', 65.0, 69.8, 'km/h')
    """
    out = []
    for v in verdicts:
        c = v.claim
        out.append(
            {
                "id": c.id,
                "section": c.section,
                "where": c.where,
                "statement": c.statement,
                "computed": c.computed,
                "criterion": c.rule,
                "applies": "any vehicle" if c.applies == "any" else "the vehicle of Table 1",
                "paper": c.paper,
                "unit": c.unit,
                "ours": v.finding.value,
                "shown": v.ours,
                "status": v.status,
                "verdict": v.text,
                "deviation": v.deviation,
                "tolerance": v.tolerance,
                "undecided": v.finding.undecided if v.status != NOT_APPLICABLE else "",
                "readings": [{"reading": name, "status": status} for name, status in v.readings],
                "note": v.note,
                "assumes": c.assumes,
            }
        )
    return out


def text_table(verdicts: Iterable[Verdict], width: int = 100) -> str:
    """The verdicts as plain text for a terminal: each claim's id and statement, then the paper's number, ours and
    the whole verdict, wrapped to ``width``.

    Parameters
    ----------
    verdicts : iterable of Verdict
    width : int
        Longest line [characters], at least 40.

    Returns
    -------
    str

    Raises
    ------
    ValueError
        If ``width`` is below 40.

    Examples
    --------
    >>> from railride.claims import evaluate, text_table
    >>> print(text_table(evaluate(ids=["v-eq30-pitch"]), width=72))
    v-eq30-pitch  Eq. (30) at the pitch frequency does not exceed 65 km/h,
                  its largest velocity set aside
                  paper 65 km/h, ours 69.8 km/h: does not hold; +7.3 % from
                  the paper; eq. (30), n = 1, at the paper's 1.53 Hz;
                  readings: pitch 1.53 Hz (Figs. 7-8): does not hold; pitch
                  1.46 Hz (as printed): does not hold
    """
    import textwrap

    width = int(width)
    if width < 40:
        raise ValueError(f"width must be at least 40 characters, got {width}")
    vs = list(verdicts)
    indent = min(max((len(v.claim.id) for v in vs), default=0), 28) + 2
    blocks = []
    for v in vs:
        head = textwrap.wrap(v.claim.statement, width - indent) or [""]
        body = textwrap.wrap(f"paper {v.paper}, ours {v.ours}: {v.text}", width - indent)
        first = f"{v.claim.id:<{indent}}" if len(v.claim.id) < indent else f"{v.claim.id}\n{' ' * indent}"
        blocks.append(first + head[0] + "".join(f"\n{' ' * indent}{line}" for line in head[1:] + body))
    return "\n".join(blocks)
