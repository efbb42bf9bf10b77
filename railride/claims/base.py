"""The machinery of the claims: what a claim is, how its verdict is reached, and the shared computations.

A :class:`Claim` is one statement of the paper, a number or a sentence, as data
(``railride/data/claims/CHAPTER.toml``): where the paper makes it, the statement
in a few words, how we compute it, the criterion, the paper's value where there
is one, and whether it can be judged for a vehicle other than Table 1's. A
*claim function*, registered with :func:`claim` under the same id, computes our
value from an :class:`Evidence` (the vehicle and everything computed for it,
computed once and shared by the claims that need it) and returns a
:class:`Finding`; :func:`judge` turns the two into a :class:`Verdict`.

The criteria (``Claim.criterion``):

``value``
    ours within ``rel_tol`` of the paper's number: *holds within the tolerance*.
``upper_bound`` / ``lower_bound``
    the paper bounds a quantity ("under 30 km/h"): ours at most (at least) the
    bound, or beyond it by no more than ``rel_tol`` (the paper's rounding).
``majority``
    "most …": our share (a fraction) above one half.
``statement``
    a sentence judged by the claim function itself (``Finding.holds``), with its
    own criterion stated in words in the data.

Every claim records ``expected``, the verdict we found for the paper's vehicle
and reviewed; the tests check that it is still the verdict, and for a value
that does not hold, that it still deviates by ``known_deviation`` (± ``rel_tol``),
so any change, for better or worse, is noticed.
"""

from __future__ import annotations

import inspect
import math
import numbers
from collections.abc import Callable, Hashable, Iterable
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np

from railride import formatting
from railride.paper import CLAIM_CHAPTERS, claim_entries, is_paper_vehicle, printed_value
from railride.vehicle import PAPER_VEHICLE, Vehicle, checked_vehicle

__all__ = [
    "CHAPTERS",
    "CRITERIA",
    "APPLIES",
    "HOLDS",
    "WITHIN",
    "FAILS",
    "NOT_APPLICABLE",
    "Claim",
    "Finding",
    "Verdict",
    "Evidence",
    "claim",
    "all_claims",
    "get_claim",
    "claim_function",
    "judge",
    "evaluate",
    "paper_value",
    "summary",
    "columns",
    "records",
    "text_table",
]

CHAPTERS = CLAIM_CHAPTERS
"""The book's chapters whose claims are data (``data/claims/CHAPTER.toml``), in the paper's order."""

CRITERIA = ("value", "upper_bound", "lower_bound", "majority", "statement")
"""How a claim is judged (see the module docstring)."""

APPLIES = ("any", "table1")
"""``"any"``: the statement can be judged for any vehicle (at that vehicle's own resonance frequencies);
``"table1"``: a number or observation about the paper's own vehicle, shown but not judged for another."""

HOLDS = "holds"
WITHIN = "holds within the tolerance"
FAILS = "does not hold"
NOT_APPLICABLE = "does not apply"
"""The four verdicts. ``NOT_APPLICABLE``: a claim about the vehicle of Table 1, for another vehicle."""

STATUSES = (HOLDS, WITHIN, FAILS)


@dataclass(frozen=True)
class Claim:
    """One claim of the paper, as recorded in ``data/claims/CHAPTER.toml``.

    Attributes
    ----------
    id : str
        Key of the claim (unique in the book), e.g. ``"f-bounce"``.
    chapter : str
        The book chapter that discusses it (one of :data:`CHAPTERS`).
    section : int
        The section of the paper that makes it (2–6).
    where : str
        Where in the paper, e.g. ``"Section 4, on Fig. 7"``.
    statement : str
        The claim in a few words (ours, not the paper's sentence).
    computed : str
        How railride computes it.
    criterion : str
        One of :data:`CRITERIA`.
    criterion_text : str
        The criterion in words (for ``statement``; generated for the others).
    paper : float or None
        The paper's number, in ``unit`` (``None`` for a statement without one).
    unit : str
        Unit of ``paper`` and of our value (``""`` for a pure number, ``"fraction"`` for a share).
    rel_tol : float
        Relative tolerance of the criterion.
    digits : int
        Significant digits our value is shown with.
    applies : str
        One of :data:`APPLIES`.
    expected : str
        The verdict recorded for the paper's vehicle (one of ``holds``, ``holds within the tolerance``,
        ``does not hold``).
    known_deviation : float or None
        For a value or bound that does not hold: ``ours / paper - 1`` as measured and explained in ``note``.
    note : str
        What a reader of the verdict for Table 1 needs: why it does not hold, or how it holds.
    assumes : str
        A modelling choice of railride (not in the paper) the result depends on.

    Raises
    ------
    ValueError
        If a field is outside its domain (an unknown chapter, criterion or verdict; a bound without a number ...).

    Examples
    --------
    >>> c = get_claim("f-bounce")
    >>> c.section, c.paper, c.unit, c.criterion, c.applies
    (4, 1.17, 'Hz', 'value', 'table1')
    """

    id: str
    chapter: str
    section: int
    where: str
    statement: str
    computed: str
    criterion: str
    expected: str
    paper: float | None = None
    unit: str = ""
    rel_tol: float = 0.0
    digits: int = 3
    applies: str = "table1"
    criterion_text: str = ""
    known_deviation: float | None = None
    note: str = ""
    assumes: str = ""

    def __post_init__(self) -> None:
        where = f"claim {self.id!r}"
        if self.chapter not in CHAPTERS:
            raise ValueError(f"{where}: chapter must be one of {CHAPTERS}, got {self.chapter!r}")
        if self.criterion not in CRITERIA:
            raise ValueError(f"{where}: criterion must be one of {CRITERIA}, got {self.criterion!r}")
        if self.applies not in APPLIES:
            raise ValueError(f"{where}: applies must be one of {APPLIES}, got {self.applies!r}")
        if self.expected not in STATUSES:
            raise ValueError(f"{where}: expected must be one of {STATUSES}, got {self.expected!r}")
        if self.criterion in ("value", "upper_bound", "lower_bound") and self.paper is None:
            raise ValueError(f"{where}: a {self.criterion} claim needs the paper's number")
        if self.criterion == "statement" and not self.criterion_text:
            raise ValueError(f"{where}: a statement needs its criterion in words (criterion_text)")
        if not (math.isfinite(self.rel_tol) and self.rel_tol >= 0):
            raise ValueError(f"{where}: rel_tol must be finite and >= 0, got {self.rel_tol!r}")
        if self.known_deviation is not None and self.expected != FAILS:
            raise ValueError(f"{where}: known_deviation is for a claim that does not hold")
        if not 1 <= self.digits <= 8:
            raise ValueError(f"{where}: digits must be 1-8, got {self.digits!r}")

    @property
    def rule(self) -> str:
        """The criterion in words, with the paper's number.

        Examples
        --------
        >>> get_claim("f-bounce").rule
        'within 1 % of 1.17 Hz'
        """
        if self.criterion == "statement":
            return self.criterion_text
        if self.criterion == "majority":
            return self.criterion_text or "more than half"
        bound = _with_unit(formatting.sig(self.paper, 4), self.unit)
        tol = f" (to {formatting.percent(self.rel_tol, _decimals(self.rel_tol), signed=False)})" if self.rel_tol else ""
        if self.criterion == "upper_bound":
            return f"at most {bound}{tol}"
        if self.criterion == "lower_bound":
            return f"at least {bound}{tol}"
        return f"within {formatting.percent(self.rel_tol, _decimals(self.rel_tol), signed=False)} of {bound}"


def _decimals(fraction: float) -> int:
    """Decimals that show a tolerance such as 0.01 (1 %), 0.005 (0.5 %) or 0.001 (0.1 %) exactly."""
    for d in range(4):
        if abs(round(100 * fraction, d) - 100 * fraction) < 1e-12:
            return d
    return 4


def _with_unit(text: str, unit: str) -> str:
    return text if unit in ("", "fraction") else f"{text} {unit}"


@dataclass(frozen=True)
class Finding:
    """What a claim function found: our value and, for a statement, whether it holds.

    Attributes
    ----------
    value : float or None
        Our number, in the claim's unit (a share for ``majority``); ``None`` for a statement
        that has no single number.
    detail : str
        What was found, in words with the numbers (shown with the verdict).
    holds : bool or None
        For a ``statement``: the verdict of the claim function. ``None`` for the other criteria,
        which :func:`judge` decides from ``value``.

    Raises
    ------
    TypeError
        If ``value`` is not a number.
    ValueError
        If ``value`` is not finite.

    Examples
    --------
    >>> Finding(46.3, "eq. (31), n = 2").value
    46.3
    """

    value: float | None
    detail: str = ""
    holds: bool | None = None

    def __post_init__(self) -> None:
        if self.value is not None:
            if isinstance(self.value, (bool, np.bool_)) or not isinstance(self.value, numbers.Real):
                raise TypeError(f"a finding's value must be a real number, got {self.value!r}")
            value = float(self.value)
            if not math.isfinite(value):
                raise ValueError(f"a finding's value must be finite, got {value!r}")
            object.__setattr__(self, "value", value)
        if self.holds is not None and not isinstance(self.holds, (bool, np.bool_)):
            raise TypeError(f"a finding's holds must be a bool or None, got {self.holds!r}")
        if self.holds is not None:
            object.__setattr__(self, "holds", bool(self.holds))


@dataclass(frozen=True)
class Verdict:
    """A claim, what we found for one vehicle, and the verdict.

    Attributes
    ----------
    claim : Claim
    finding : Finding
    status : str
        :data:`HOLDS`, :data:`WITHIN`, :data:`FAILS` or :data:`NOT_APPLICABLE`.
    deviation : float or None
        ``ours / paper - 1`` where both are numbers.
    paper_vehicle : bool
        Whether the vehicle is the paper's.

    Examples
    --------
    >>> v = evaluate(ids=["f-bounce"])[0]
    >>> v.status, v.ours
    ('holds within the tolerance', '1.175 Hz')
    """

    claim: Claim
    finding: Finding
    status: str
    deviation: float | None
    paper_vehicle: bool

    @property
    def ours(self) -> str:
        """Our value as shown (with its unit; a share as a percentage), or ``"—"`` for a statement without one.

        Examples
        --------
        >>> evaluate(ids=["share-rigid-below-20"])[0].ours
        '71 %'
        """
        value = self.finding.value
        if value is None:
            return "—"
        if self.claim.unit == "fraction":
            return formatting.percent(value, 0, signed=False)
        return _with_unit(formatting.sig(value, self.claim.digits), self.claim.unit)

    @property
    def paper(self) -> str:
        """The paper's number as shown, or ``"—"``.

        Examples
        --------
        >>> [v.paper for v in evaluate(ids=["v-bogie-rigid-max", "share-rigid-below-20", "filtered-motions"])]
        ['30 km/h', 'most', '—']
        """
        c = self.claim
        if c.paper is None:
            return "—"
        if c.unit == "fraction":
            return "most" if c.criterion == "majority" else formatting.percent(c.paper, 0, signed=False)
        return _with_unit(formatting.sig(c.paper, 4), c.unit)

    @property
    def text(self) -> str:
        """The verdict in words: the status, then the deviation from the paper where it matters, then what was found.

        Examples
        --------
        >>> evaluate(ids=["v-eq30-pitch"])[0].text
        'does not hold; +7.3 % from the paper; eq. (30) at 1.53 Hz'
        """
        parts = [self.status]
        if self.status == NOT_APPLICABLE:
            parts.append("a result for the vehicle of Table 1")
        elif self.deviation is not None and (self.claim.criterion == "value" or self.status != HOLDS):
            parts.append(f"{formatting.percent(self.deviation, 1)} from the paper")
        if self.finding.detail:
            parts.append(self.finding.detail)
        return "; ".join(parts)

    @property
    def note(self) -> str:
        """The recorded note on the claim, for the paper's vehicle only (it explains the verdict for Table 1).

        Examples
        --------
        >>> evaluate(ids=["v-eq31-bounce"])[0].note
        "a_c f is 40.01 km/h at 1.17 Hz: the bound holds to the paper's rounding."
        """
        return self.claim.note if self.paper_vehicle else ""

    @property
    def holds(self) -> bool:
        """Whether the claim holds (also within the tolerance) for this vehicle.

        Examples
        --------
        >>> [v.holds for v in evaluate(ids=["f-bounce", "v-eq30-pitch"])]
        [True, False]
        """
        return self.status in (HOLDS, WITHIN)


# --------------------------------------------------------------------------- the shared computations
class Evidence:
    """A vehicle, a track, and everything computed for them, each computed once.

    Claim functions ask for the data they need with :meth:`compute`; two claims
    (and a chapter's figures) that need the same data share one computation.

    Parameters
    ----------
    vehicle : Vehicle
    track : {"low", "high"}
        The track quality of the paper's section 5 ("low").

    Examples
    --------
    >>> import railride as rr
    >>> ev = Evidence(rr.PAPER_VEHICLE)
    >>> a = ev.compute(rr.natural_frequencies)
    >>> a is ev.compute(rr.natural_frequencies)  # computed once
    True
    """

    def __init__(self, vehicle: Vehicle = PAPER_VEHICLE, track: str = "low") -> None:
        from railride.track import track_coefficient

        self.vehicle = checked_vehicle("vehicle", vehicle)
        track_coefficient(track)
        self.track = track
        self.paper_vehicle = is_paper_vehicle(self.vehicle)
        self._memo: dict[Hashable, Any] = {}

    def compute(self, fn: Callable[..., Any], *args: Hashable, **kwargs: Hashable) -> Any:
        """``fn(vehicle, *args, **kwargs)``, computed on the first call and remembered.

        Calls are the same when they bind the same values to ``fn``'s parameters, an
        argument equal to its default counting as left out: ``compute(fig13_data)`` (as
        ``reproduce`` draws Fig. 13) and ``compute(fig13_data, track="low")`` (as a claim
        asks for it) share one computation.

        Parameters
        ----------
        fn : callable
            A function of the vehicle (such as a figure's data function).
        *args, **kwargs : hashable
            Its further arguments.

        Returns
        -------
        object
            What ``fn`` returns.

        Examples
        --------
        >>> import railride as rr
        >>> ev = Evidence(rr.PAPER_VEHICLE)
        >>> ev.compute(rr.comfort_index, 250.0) is ev.compute(rr.comfort_index, 250.0)
        True
        """
        key = _call_key(fn, args, kwargs)
        if key not in self._memo:
            self._memo[key] = fn(self.vehicle, *args, **kwargs)
        return self._memo[key]

    def frequencies(self) -> dict[str, float]:
        """The carbody bounce, pitch and bending frequencies the claims are judged at [Hz].

        The paper's 1.17, 1.53 and 8 Hz for Table 1, the vehicle's own modes otherwise
        (:func:`railride.paper.resonance_frequencies`).

        Returns
        -------
        dict
            ``{"bounce": f, "pitch": f, "bending": f}`` [Hz].

        Examples
        --------
        >>> import railride as rr
        >>> Evidence(rr.PAPER_VEHICLE).frequencies()
        {'bounce': 1.17, 'pitch': 1.53, 'bending': 8.0}
        """
        from railride.paper import resonance_frequencies

        return self.compute(resonance_frequencies)


def _call_key(fn: Callable[..., Any], args: tuple, kwargs: dict[str, Any]) -> Hashable:
    """What ``fn(vehicle, *args, **kwargs)`` is called with, by parameter name, leaving out every argument equal to
    its parameter's default (as given where ``fn`` has no signature these arguments fit)."""
    try:
        signature = inspect.signature(fn)
        bound = signature.bind(None, *args, **kwargs)
    except (TypeError, ValueError):  # no signature (a builtin), or one these arguments do not fit: fn will say so
        return (fn, args, tuple(sorted(kwargs.items())))
    given = list(bound.arguments.items())[1:]  # (not the vehicle)
    return (fn, tuple((k, v) for k, v in given if not _is_default(v, signature.parameters[k].default)))


def _is_default(value: Any, default: Any) -> bool:
    if value is default:
        return True
    try:
        return type(value) is type(default) and bool(value == default)
    except (TypeError, ValueError):  # (arrays)
        return False


# --------------------------------------------------------------------------- the registry
_FUNCTIONS: dict[str, Callable[[Evidence], Finding]] = {}


def claim(claim_id: str) -> Callable[[Callable[[Evidence], Finding]], Callable[[Evidence], Finding]]:
    """Register the decorated function as the computation of claim ``claim_id``.

    Parameters
    ----------
    claim_id : str
        The id of an entry of ``data/claims/*.toml``.

    Returns
    -------
    callable
        The decorator; the function is returned unchanged.

    Raises
    ------
    ValueError
        If another function is already registered under ``claim_id``.

    Examples
    --------
    >>> claim_function("f-pitch").__name__  # registered by railride.claims.model with @claim("f-pitch")
    'f_pitch'
    """

    def register(fn: Callable[[Evidence], Finding]) -> Callable[[Evidence], Finding]:
        if claim_id in _FUNCTIONS and _FUNCTIONS[claim_id] is not fn:
            raise ValueError(f"claim {claim_id!r} has two functions: {_FUNCTIONS[claim_id].__name__}, {fn.__name__}")
        _FUNCTIONS[claim_id] = fn
        return fn

    return register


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
    >>> [c.id for c in all_claims()][:2]
    ['f-bounce', 'f-pitch']
    """
    _load_functions()
    out: list[Claim] = []
    for chapter, entry in claim_entries():
        out.append(Claim(chapter=chapter, **entry))
    ids = [c.id for c in out]
    twice = sorted({i for i in ids if ids.count(i) > 1})
    if twice:
        raise ValueError(f"claim ids must be unique, repeated: {', '.join(twice)}")
    missing = sorted(set(ids) - set(_FUNCTIONS))
    orphans = sorted(set(_FUNCTIONS) - set(ids))
    if missing or orphans:
        raise ValueError(f"claims without a function: {missing}; functions without a claim: {orphans}")
    return tuple(out)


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
    >>> claim_function("f-bounce")(Evidence(rr.PAPER_VEHICLE)).value > 1.1
    True
    """
    get_claim(claim_id)
    return _FUNCTIONS[claim_id]


paper_value = printed_value
"""The paper's number of a claim, in the claim's unit (:func:`railride.paper.printed_value`)."""


def judge(c: Claim, finding: Finding, paper_vehicle: bool) -> Verdict:
    """The verdict on claim ``c`` given what was found, for the paper's vehicle or another.

    Parameters
    ----------
    c : Claim
    finding : Finding
    paper_vehicle : bool
        For another vehicle a claim that applies to Table 1 only is :data:`NOT_APPLICABLE`.

    Returns
    -------
    Verdict

    Raises
    ------
    ValueError
        If the finding does not fit the criterion (no value where one is judged, no ``holds`` for a statement).

    Examples
    --------
    >>> c = get_claim("v-bogie-rigid-max")
    >>> judge(c, Finding(28.0), True).status, judge(c, Finding(31.0), True).status
    ('holds', 'does not hold')
    """
    ours = finding.value
    deviation = ours / c.paper - 1.0 if (ours is not None and c.paper) else None
    if not paper_vehicle and c.applies == "table1":
        return Verdict(c, finding, NOT_APPLICABLE, None, paper_vehicle)
    if c.criterion == "statement":
        if finding.holds is None:
            raise ValueError(f"claim {c.id!r} is a statement: its function must say whether it holds")
        return Verdict(c, finding, HOLDS if finding.holds else FAILS, deviation, paper_vehicle)
    if ours is None or deviation is None and c.criterion != "majority":
        raise ValueError(f"claim {c.id!r} is judged on a number: its function found none")
    if c.criterion == "majority":
        return Verdict(c, finding, HOLDS if ours > 0.5 else FAILS, None, paper_vehicle)
    assert c.paper is not None and deviation is not None
    if c.criterion == "value":
        status = WITHIN if abs(deviation) <= c.rel_tol else FAILS
    elif c.criterion == "upper_bound":
        status = HOLDS if ours <= c.paper else (WITHIN if deviation <= c.rel_tol else FAILS)
    else:
        status = HOLDS if ours >= c.paper else (WITHIN if -deviation <= c.rel_tol else FAILS)
    return Verdict(c, finding, status, deviation, paper_vehicle)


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
    >>> [v.status for v in evaluate(ids=["f-bounce", "v-eq30-pitch"])]
    ['holds within the tolerance', 'does not hold']
    """
    ev = vehicle if isinstance(vehicle, Evidence) else Evidence(vehicle)
    return [judge(c, _FUNCTIONS[c.id](ev), ev.paper_vehicle) for c in _select(chapter, section, ids)]


def summary(verdicts: Iterable[Verdict]) -> str:
    """How many of the claims hold, in one sentence.

    Parameters
    ----------
    verdicts : iterable of Verdict

    Returns
    -------
    str
        E.g. ``"17 of 21 claims hold (3 within the tolerance); 4 do not"``; for another vehicle the claims
        about Table 1 are counted apart.

    Examples
    --------
    >>> summary(evaluate(ids=["f-bounce", "v-eq30-pitch"]))
    '1 of 2 claims holds (1 within the tolerance); 1 does not'
    >>> import railride as rr
    >>> summary(evaluate(rr.PAPER_VEHICLE.replace(carbody_mass=40e3), ids=["f-bounce", "n-mv-c-250"]))
    'none of the 2 claims applies: they are about the vehicle of Table 1'
    """
    vs = list(verdicts)
    judged = [v for v in vs if v.status != NOT_APPLICABLE]
    n_na = len(vs) - len(judged)
    if not vs:
        return "no claims were selected"
    if not judged:
        if n_na == 1:
            return "the claim does not apply: it is about the vehicle of Table 1"
        return f"none of the {n_na} claims applies: they are about the vehicle of Table 1"
    n_hold = sum(v.holds for v in judged)
    n_within = sum(v.status == WITHIN for v in judged)
    n_fail = len(judged) - n_hold
    text = f"{n_hold} of {len(judged)} claims {'holds' if n_hold == 1 else 'hold'}"
    if n_within:
        text += f" ({n_within} within the tolerance)"
    if n_fail:
        text += f"; {n_fail} {'does' if n_fail == 1 else 'do'} not"
    if n_na:
        text += f"; {n_na} about the vehicle of Table 1 {'does' if n_na == 1 else 'do'} not apply"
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
                "note": v.note,
                "assumes": c.assumes,
            }
        )
    return out


def text_table(verdicts: Iterable[Verdict], width: int = 100) -> str:
    """The verdicts as a plain-text table for a terminal: id, paper, ours and the verdict, one line each.

    Parameters
    ----------
    verdicts : iterable of Verdict
    width : int
        Longest line [characters]; a long verdict is cut with '…'.

    Returns
    -------
    str

    Examples
    --------
    >>> print(text_table(evaluate(ids=["f-bounce", "v-eq30-pitch"]), width=80))
    claim            paper     ours       verdict
    f-bounce         1.17 Hz   1.175 Hz   holds within the tolerance; +0.4 % from t…
    v-eq30-pitch     65 km/h   69.8 km/h  does not hold; +7.3 % from the paper; eq.…
    """
    vs = list(verdicts)
    rows = [("claim", "paper", "ours", "verdict")] + [(v.claim.id, v.paper, v.ours, v.text) for v in vs]
    w = [max(len(r[i]) for r in rows) for i in range(3)]
    w[0] = max(w[0], 16)
    lines = []
    for r in rows:
        line = f"{r[0]:<{w[0]}} {r[1]:<{w[1]}}   {r[2]:<{w[2]}}  {r[3]}"
        lines.append(line if len(line) <= width else line[: width - 1] + "…")
    return "\n".join(line.rstrip() for line in lines)
