"""The machinery of the claims: what a claim is, how its verdict is reached.

A :class:`Claim` is one statement of the paper, a number or a sentence, as data
(``railride/data/claims/CHAPTER.toml``): where the paper makes it, the statement
in a few words, how we compute it, the criterion, the paper's number as printed
where there is one, and whether it can be judged for a vehicle other than Table 1's.
A *claim function*, registered with :func:`claim` under the same id, computes our
value from an :class:`~railride.results.Evidence` and returns a :class:`Finding`;
:func:`judge` turns the two into a :class:`Verdict`.

The criteria (``Claim.criterion``):

``value``
    ours within the tolerance of the paper's number (:func:`tolerance`): *holds within the tolerance*.
``upper_bound`` / ``lower_bound``
    the paper bounds a quantity ("under 30 km/h"): ours at most (at least) the
    bound, or beyond it by no more than the tolerance.
``majority``
    "most …": our share (a fraction) above one half.
``statement``
    a sentence judged by the claim function itself (``Finding.holds``), with its
    own criterion stated in words in the data.

**One tolerance rule** for every printed number (:func:`tolerance`): half a unit of the last digit the paper
prints, widened by how far our value moves over what the paper leaves open (:data:`UNKNOWNS`: the bending damping
ratio over its published range), for the paper's own vehicle.

**The verdicts.** *holds* (or *holds within the tolerance*) needs evidence for the claim; *does not hold* needs
evidence against it (a number outside its tolerance, an observation that contradicts the statement, fewer matches
than chance gives); a test that can show neither says *not shown* with its reason (:data:`UNDECIDED`: it cannot
decide, or found no more than chance). Where the paper's words allow more than one reading, each reading is
judged, and the verdict is *depends on the reading* unless they agree (:data:`DEPENDS`). For a vehicle other than
Table 1 a result about Table 1 *does not apply*.

Every claim records ``expected``, the verdict we found for the paper's vehicle
and reviewed; the tests check that it is still the verdict, and for a value
that does not hold, that it still deviates by ``known_deviation``,
so any change, for better or worse, is noticed.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from railride import formatting
from railride.paper import CLAIM_CHAPTERS, printed_value
from railride.results.base import Evidence

CHAPTERS = CLAIM_CHAPTERS
"""The book's chapters whose claims are data (``data/claims/CHAPTER.toml``), in the paper's order."""

CRITERIA = ("value", "upper_bound", "lower_bound", "majority", "statement")
"""How a claim is judged: ``value`` (ours within the tolerance of the paper's printed number), ``upper_bound`` /
``lower_bound`` (ours at most / at least the paper's bound, or beyond it within the tolerance), ``majority`` ("most":
a share above one half), ``statement`` (a sentence its function judges, with its criterion in words)."""

NUMBERED = CRITERIA[:3]
"""The criteria that judge our number against the paper's printed one (with its tolerance)."""

APPLIES = ("any", "table1")
"""``"any"``: the statement can be judged for any vehicle (at that vehicle's own resonance frequencies);
``"table1"``: a number or observation about the paper's own vehicle, shown but not judged for another."""

HOLDS = "holds"
"""The verdict of a claim its test shows: a statement found true, a bound not passed, "most" more than half."""

WITHIN = "holds within the tolerance"
"""The verdict of a printed number ours agrees with, to the one tolerance rule (:func:`tolerance`)."""

FAILS = "does not hold"
"""The verdict of a claim the test finds evidence against: a number outside its tolerance, an observation that
contradicts the statement, fewer matches than chance gives."""

UNDECIDED = "not shown"
"""The verdict of a test that shows neither the claim nor its opposite: it cannot decide (it lacks the power to pass),
or found no more than chance; the finding says which (``Finding.undecided``)."""

DEPENDS = "depends on the reading"
"""The verdict of a claim whose readings (which frequency, which equations, errata applied or not) disagree; each
reading's own verdict is shown beside it."""

NOT_APPLICABLE = "does not apply"
"""The verdict of a claim about the vehicle of Table 1, for another vehicle."""

STATUSES = (HOLDS, WITHIN, FAILS, UNDECIDED, DEPENDS)
"""The verdicts a claim can have for a vehicle it applies to (and be recorded with as ``expected``)."""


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
        The paper's number, in ``unit`` (``None`` for a statement without one; ``float(printed)`` for a number).
    unit : str
        Unit of ``paper`` and of our value (``""`` for a pure number, ``"fraction"`` for a share).
    printed : str
        A value or bound as the paper prints it (``"1.91"``, ``"2.42e9"``): its last digit sets the tolerance.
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
    threshold : str
        The threshold of ours the verdict rests on (a name of ``data/claims/thresholds.toml``), if any: the claim's
        function takes it as its keyword ``threshold``, and ``{threshold}`` in its texts prints it.

    Raises
    ------
    ValueError
        If a field is outside its domain (an unknown chapter, criterion or verdict; a bound without a number ...).

    Examples
    --------
    >>> from railride.claims import get_claim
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
    printed: str = ""
    digits: int = 3
    applies: str = "table1"
    criterion_text: str = ""
    known_deviation: float | None = None
    note: str = ""
    assumes: str = ""
    threshold: str = ""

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
        if self.criterion in NUMBERED:
            if not self.printed:
                raise ValueError(f"{where}: a {self.criterion} claim needs the paper's number as printed (printed)")
            try:
                paper = float(self.printed)
            except ValueError:
                raise ValueError(
                    f"{where}: printed must be a number as the paper prints it, got {self.printed!r}"
                ) from None
            if self.paper is not None and self.paper != paper:
                raise ValueError(f"{where}: paper ({self.paper!r}) and printed ({self.printed!r}) disagree")
            object.__setattr__(self, "paper", paper)
        elif self.printed:
            raise ValueError(f"{where}: printed is for a value or a bound, not a {self.criterion} claim")
        if self.criterion == "statement" and not self.criterion_text:
            raise ValueError(f"{where}: a statement needs its criterion in words (criterion_text)")
        if self.known_deviation is not None and self.expected != FAILS:
            raise ValueError(f"{where}: known_deviation is for a claim that does not hold")
        if not 1 <= self.digits <= 8:
            raise ValueError(f"{where}: digits must be 1-8, got {self.digits!r}")

    @property
    def rule(self) -> str:
        """The criterion in words, with the paper's number.

        Examples
        --------
        >>> from railride.claims import get_claim
        >>> get_claim("f-bounce").rule
        '1.17 Hz to half its last printed digit (0.005 Hz), and to how far ours moves over what the paper leaves open'
        """
        if self.criterion == "statement":
            return self.criterion_text
        if self.criterion == "majority":
            return self.criterion_text or "more than half"
        bound = _with_unit(self.printed, self.unit)
        half = _with_unit(formatting.sig(half_unit(self.printed), 2), self.unit)
        tol = f"to half its last printed digit ({half}), and to how far ours moves over what the paper leaves open"
        if self.criterion == "upper_bound":
            return f"at most {bound}, {tol}"
        if self.criterion == "lower_bound":
            return f"at least {bound}, {tol}"
        return f"{bound} {tol}"


def half_unit(printed: str) -> float:
    """Half a unit of the last digit of a number as printed: ``"1.91"`` -> 0.005, ``"365"`` -> 0.5, ``"2.42e9"`` ->
    0.005e9 (trailing zeros of an integer count as printed digits: ``"30"`` -> 0.5)."""
    mantissa, _, exponent = printed.lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    return 0.5 * 10.0 ** (int(exponent or 0) - decimals)


def tolerance(c: Claim, finding: Finding, paper_vehicle: bool) -> float:
    """The one tolerance rule: how far (relative) ours may lie from the paper's printed number and still agree.

    Half a unit of the paper's last printed digit (:func:`half_unit`), relative to the number, plus, for the paper's
    vehicle, the largest relative change of our value over what the paper leaves open (``finding.spread``, computed
    by :func:`railride.claims.evaluate` over :data:`UNKNOWNS`).

    Parameters
    ----------
    c : Claim
        A value or bound claim (with the paper's number as printed).
    finding : Finding
        What was found, with ``spread`` where it was computed.
    paper_vehicle : bool
        Whether the finding is for the paper's vehicle (another vehicle has no unknown).

    Returns
    -------
    float
        The relative tolerance.

    Raises
    ------
    ValueError
        If the claim has no printed number.

    Examples
    --------
    >>> from railride.claims import Finding, get_claim, tolerance
    >>> round(tolerance(get_claim("n-mv-c-250"), Finding(1.92, spread=(1.90, 1.95)), True), 4)
    0.0183
    """
    if c.paper is None or not c.printed:
        raise ValueError(f"claim {c.id!r} has no printed number to be judged against")
    rounding = half_unit(c.printed) / abs(c.paper)
    if not (paper_vehicle and finding.spread is not None and finding.value is not None):
        return rounding
    lo, hi = finding.spread
    return rounding + max(abs(lo - finding.value), abs(hi - finding.value)) / abs(c.paper)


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
        which :func:`judge` decides from ``value``, and for a test that cannot decide.
    undecided : str
        Why the test can show neither the claim nor its opposite (the verdict is then :data:`UNDECIDED`);
        empty when it decides.
    readings : tuple of (str, Finding)
        Other readings the paper's words allow, each named and judged like this one (the verdict is
        :data:`DEPENDS` unless they agree); this finding is the reading named by ``reading``.
    reading : str
        The name of this finding's reading, where there are others.
    facts : mapping of str to str
        Numbers of the finding as text at the precision they mean, for the claim's note (a template).
    spread : (float, float) or None
        Our value at the two ends of what the paper leaves open (:data:`UNKNOWNS`), filled in by
        :func:`railride.claims.evaluate` for a number judged against the paper's.

    Raises
    ------
    TypeError
        If ``value`` is not a number, or ``holds`` not a bool.
    ValueError
        If ``value`` is not finite.

    Examples
    --------
    >>> from railride.claims import Finding
    >>> Finding(46.3, "eq. (31), n = 2").value
    46.3
    """

    value: float | None
    detail: str = ""
    holds: bool | None = None
    undecided: str = ""
    readings: tuple[tuple[str, Finding], ...] = ()
    reading: str = ""
    facts: Mapping[str, str] = field(default_factory=dict)
    spread: tuple[float, float] | None = None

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
        object.__setattr__(self, "facts", MappingProxyType(dict(self.facts)))


@dataclass(frozen=True)
class Verdict:
    """A claim, what we found for one vehicle, and the verdict.

    Attributes
    ----------
    claim : Claim
    finding : Finding
    status : str
        One of :data:`STATUSES`, or :data:`NOT_APPLICABLE`.
    deviation : float or None
        ``ours / paper - 1`` where both are numbers.
    paper_vehicle : bool
        Whether the vehicle is the paper's.
    readings : tuple of (str, str)
        Each reading's name and its own verdict, where the claim has several (:attr:`Finding.readings`).
    tolerance : float or None
        The relative tolerance a printed number was judged with (:func:`tolerance`).

    Examples
    --------
    >>> from railride.claims import evaluate
    >>> v = evaluate(ids=["f-bounce"])[0]
    >>> v.status, v.ours
    ('holds within the tolerance', '1.175 Hz')
    """

    claim: Claim
    finding: Finding
    status: str
    deviation: float | None
    paper_vehicle: bool
    readings: tuple[tuple[str, str], ...] = ()
    tolerance: float | None = None

    @property
    def ours(self) -> str:
        """Our value as shown (with its unit; a share as a percentage), or ``"—"`` for a statement without one.

        Examples
        --------
        >>> from railride.claims import evaluate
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
        >>> from railride.claims import evaluate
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
        """The verdict in words: the status, the deviation from the paper where it matters, what was found, why a
        test could not decide, and the verdict of each reading.

        Examples
        --------
        >>> from railride.claims import evaluate
        >>> evaluate(ids=["v-eq30-pitch"])[0].text  # doctest: +NORMALIZE_WHITESPACE
        "does not hold; +7.3 % from the paper; eq. (30), n = 1, at the paper's 1.53 Hz; readings: pitch 1.53 Hz
        (Figs. 7-8): does not hold; pitch 1.46 Hz (as printed): does not hold"
        """
        parts = [self.status]
        if self.status == NOT_APPLICABLE:
            parts.append("a result for the vehicle of Table 1")
        elif self.deviation is not None and (self.claim.criterion == "value" or self.status != HOLDS):
            parts.append(f"{formatting.percent(self.deviation, 1)} from the paper")
        if self.status != NOT_APPLICABLE and self.finding.undecided:
            parts.append(self.finding.undecided)
        if self.finding.detail:
            parts.append(self.finding.detail)
        if self.readings and self.status != NOT_APPLICABLE:
            parts.append("readings: " + "; ".join(f"{name}: {status}" for name, status in self.readings))
        return "; ".join(parts)

    @property
    def note(self) -> str:
        """The recorded note on the claim, its template filled from the finding's facts, for the paper's vehicle only
        (it explains the verdict for Table 1).

        Examples
        --------
        >>> from railride.claims import evaluate
        >>> evaluate(ids=["v-eq31-bounce"])[0].note
        "a_c f is 40.01 km/h at 1.17 Hz: the bound holds to the paper's rounding."
        """
        if not self.paper_vehicle or not self.claim.note:
            return ""
        facts = dict(self.finding.facts)
        if self.finding.spread is not None:  # ours over what the paper leaves open, as the tolerance takes it
            facts |= {"spread_lo": self.finding.spread[0], "spread_hi": self.finding.spread[1]}
        try:
            return self.claim.note.format_map(facts)
        except (KeyError, IndexError, ValueError) as exc:
            raise ValueError(
                f"claim {self.claim.id!r}: its note names a fact its function does not give: {exc}"
            ) from None

    @property
    def holds(self) -> bool:
        """Whether the claim holds (also within the tolerance) for this vehicle.

        Examples
        --------
        >>> from railride.claims import evaluate
        >>> [v.holds for v in evaluate(ids=["f-bounce", "v-eq30-pitch"])]
        [True, False]
        """
        return self.status in (HOLDS, WITHIN)


# --------------------------------------------------------------------------- the registry
FUNCTIONS: dict[str, Callable[[Evidence], Finding]] = {}
"""Claim id -> the function that computes it, filled by :func:`claim` as the chapters' claim modules are imported."""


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
    >>> from railride.claims import claim_function
    >>> claim_function("f-pitch").__name__  # registered by railride.claims.model with @claim("f-pitch")
    'f_pitch'
    """

    def register(fn: Callable[[Evidence], Finding]) -> Callable[[Evidence], Finding]:
        if claim_id in FUNCTIONS and FUNCTIONS[claim_id] is not fn:
            raise ValueError(f"claim {claim_id!r} has two functions: {FUNCTIONS[claim_id].__name__}, {fn.__name__}")
        FUNCTIONS[claim_id] = fn
        return fn

    return register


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
        If the finding does not fit the criterion (no value where one is judged, no ``holds`` for a statement that
        decides).

    Examples
    --------
    >>> from railride.claims import Finding, get_claim, judge
    >>> c = get_claim("v-bogie-rigid-max")
    >>> judge(c, Finding(28.0), True).status, judge(c, Finding(31.0), True).status
    ('holds', 'does not hold')
    >>> judge(c, Finding(28.0, readings=(("other", Finding(31.0)),)), True).status
    'depends on the reading'
    """
    ours = finding.value
    numbered = c.criterion in NUMBERED
    deviation = ours / c.paper - 1.0 if (numbered and ours is not None and c.paper) else None
    if not paper_vehicle and c.applies == "table1":
        return Verdict(c, finding, NOT_APPLICABLE, None, paper_vehicle)
    status, tol = _status(c, finding, paper_vehicle)
    if not finding.readings:
        return Verdict(c, finding, status, deviation, paper_vehicle, tolerance=tol)
    named = [(finding.reading or "as computed", status)]
    named += [(name, _status(c, other, paper_vehicle)[0]) for name, other in finding.readings]
    if len({_side(s) for _, s in named}) > 1:
        status = DEPENDS
    return Verdict(c, finding, status, deviation, paper_vehicle, tuple(named), tol)


def _side(status: str) -> str:
    """What a verdict says of the claim: for it, against it, or neither (readings agree if their sides do)."""
    return {WITHIN: HOLDS}.get(status, status)


def _status(c: Claim, finding: Finding, paper_vehicle: bool) -> tuple[str, float | None]:
    """The verdict of one reading, and the tolerance a printed number was judged with."""
    if finding.undecided:
        return UNDECIDED, None
    ours = finding.value
    if c.criterion == "statement":
        if finding.holds is None:
            raise ValueError(f"claim {c.id!r} is a statement: its function must say whether it holds or why not")
        return (HOLDS if finding.holds else FAILS), None
    if ours is None:
        raise ValueError(f"claim {c.id!r} is judged on a number: its function found none")
    if c.criterion == "majority":
        return (HOLDS if ours > 0.5 else FAILS), None
    assert c.paper is not None
    deviation = ours / c.paper - 1.0
    tol = tolerance(c, finding, paper_vehicle)
    if c.criterion == "value":
        return (WITHIN if abs(deviation) <= tol else FAILS), tol
    beyond = deviation if c.criterion == "upper_bound" else -deviation
    return (HOLDS if beyond <= 0 else WITHIN if beyond <= tol else FAILS), tol
