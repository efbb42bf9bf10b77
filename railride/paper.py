"""The paper as data: its published numbers, its errata, and ours computed beside them (the scorecard).

The published values live in ``data/published.toml``; :func:`published_values`
reads them. Every departure of the library from the printed text lives in
``data/errata.toml``, read into :data:`ERRATA`. :func:`reproduce` computes our value for each entry from the
library, and :func:`scorecard` puts both side by side with the deviation and a
verdict. The tests and the book's scorecard both use these functions, so the
two cannot drift apart.
"""

from __future__ import annotations

import tomllib
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from importlib import resources

import numpy as np

from railride.beam import bending_frequency, bending_stiffness_for
from railride.comfort import comfort_index
from railride.geometric import filtering_family
from railride.modal import natural_frequencies
from railride.vehicle import PAPER_VEHICLE, Vehicle, checked_vehicle

__all__ = [
    "is_paper_vehicle",
    "ERRATA",
    "NOT_APPLICABLE",
    "Erratum",
    "FREQUENCIES_HZ",
    "PAPER_ITEMS",
    "Comparison",
    "Published",
    "assert_reproduced",
    "compare",
    "published_values",
    "reproduce",
    "resonance_frequencies",
    "scorecard",
    "scorecard_columns",
    "errata_columns",
]

PAPER_ITEMS = {
    "fig-1": "The model of the railway vehicle",
    "table-1": "The parameters of the vehicle model",
    "table-2": "The significance of the ride comfort index",
    "fig-2": "Frequency weighting functions of W_a and W_b",
    "fig-3": "Frequency weighting function of W_ab",
    "fig-4": "Plane movements of the bogie wheelsets",
    "fig-5": "Bounce of the vehicle wheelset planes",
    "fig-6": "Pitch of the vehicle wheelset planes",
    "fig-7": "Filtering velocities of the bogie wheelbase",
    "fig-8": "Filtering velocities of the carbody wheelbase",
    "fig-9": "PSD of the carbody vertical acceleration at C, B1, B2",
    "fig-10": "PSD of the carbody acceleration at the resonance frequencies",
    "fig-11": "Influence of the bending frequency on the PSD",
    "fig-12": "Ride comfort index versus speed",
    "fig-13": "Ride comfort index versus bending frequency",
}
"""Every figure and table of the paper, by the glue key of the book cell that reproduces it."""

NOT_APPLICABLE = "paper's value does not apply (not the vehicle of Table 1)"
"""The verdict of every comparison with the paper for a vehicle other than Table 1."""

FREQUENCIES_HZ = {"bounce": 1.17, "pitch": 1.53, "bending": 8.0}
"""The resonance frequencies at which the paper evaluates eqs. (28)–(31) (Figs. 7–8)."""


def is_paper_vehicle(vehicle: Vehicle) -> bool:
    """Whether ``vehicle`` is the paper's: every field equal to that of :data:`~railride.PAPER_VEHICLE`.

    The paper's numbers are results for this vehicle only; for any other a comparison with them does not apply.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    bool

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.

    Examples
    --------
    >>> is_paper_vehicle(PAPER_VEHICLE), is_paper_vehicle(PAPER_VEHICLE.replace(carbody_mass=40e3))
    (True, False)
    """
    return checked_vehicle("vehicle", vehicle) == PAPER_VEHICLE


def resonance_frequencies(vehicle: Vehicle) -> dict[str, float]:
    """The carbody resonance frequencies a chapter evaluates filtering and PSD cuts at [Hz].

    For the vehicle of Table 1 these are the paper's own values
    (:data:`FREQUENCIES_HZ`: 1.17, 1.53 and 8 Hz), so that the reproduced figures
    are cut where the paper cut them; our coupled modes of that vehicle lie
    within 1.1 % of them (the scorecard checks it). For any other vehicle they
    are the vehicle's own carbody modes (:func:`railride.modal.natural_frequencies`).

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    dict
        ``{"bounce": f, "pitch": f, "bending": f}`` in Hz.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.

    Examples
    --------
    >>> resonance_frequencies(PAPER_VEHICLE)
    {'bounce': 1.17, 'pitch': 1.53, 'bending': 8.0}
    >>> round(resonance_frequencies(PAPER_VEHICLE.with_bending_frequency(10.0))["bending"], 2)
    10.08
    """
    if is_paper_vehicle(vehicle):
        return dict(FREQUENCIES_HZ)
    fn = natural_frequencies(vehicle)
    return {name: float(fn[f"carbody {name}"]) for name in ("bounce", "pitch", "bending")}


@dataclass(frozen=True)
class Erratum:
    """One departure from the printed paper: where, what was printed, what is used, and why.

    Attributes
    ----------
    location : str
        Where in the paper, e.g. ``"eq. (11)"``.
    printed : str
        What the paper prints there.
    implemented : str
        What the library uses instead.
    evidence : str
        Why: the inconsistency and what settles it.

    Examples
    --------
    >>> ERRATA[0].location
    'eq. (11)'
    """

    location: str
    printed: str
    implemented: str
    evidence: str


def _data(name: str) -> dict:
    return tomllib.loads(resources.files("railride").joinpath(f"data/{name}").read_text(encoding="utf-8"))


ERRATA: tuple[Erratum, ...] = tuple(Erratum(**entry) for entry in _data("errata.toml")["erratum"])
"""Every recorded departure from the printed text (``data/errata.toml``; the book shows this table)."""


@dataclass(frozen=True)
class Published:
    """One number the paper states (an entry of ``data/published.toml``).

    Attributes
    ----------
    id : str
        Key of the entry, e.g. ``"f_bounce"`` (see :func:`reproduce`).
    quantity : str
        What the number is, in words.
    value : float
        The published number, in ``unit``.
    unit : str
        Its unit (``""`` for a fraction).
    where : str
        Where the paper states it.
    comparison : {"value", "upper_bound", "majority"}
        How ours is judged (see :func:`compare`).
    rel_tol : float
        Relative tolerance of that judgement.
    reason : str
        For an entry that does not reproduce tightly: why, in words.
    known_deviation : float or None
        The relative deviation ``ours / value − 1`` measured and explained in ``reason``.
    assumes : str
        A modelling choice of the library, not in the paper, that the value depends on.

    Examples
    --------
    >>> e = published_values()[0]
    >>> e.id, e.value, e.unit, e.comparison
    ('f_bounce', 1.17, 'Hz', 'value')
    """

    id: str
    quantity: str
    value: float
    unit: str
    where: str
    comparison: str
    rel_tol: float
    reason: str = ""
    known_deviation: float | None = None
    assumes: str = ""


@cache
def published_values() -> tuple[Published, ...]:
    """All entries of ``data/published.toml``, in file order (read once, then cached).

    Returns
    -------
    tuple of Published

    Examples
    --------
    >>> [e.id for e in published_values()][:3]
    ['f_bounce', 'f_pitch', 'f_bending_beam']
    """
    return tuple(Published(**entry) for entry in _data("published.toml")["value"])


def _family(vehicle: Vehicle, equation: int, f_hz: float) -> np.ndarray:
    return filtering_family(vehicle, f_hz, equation).speed_kmh


def _below_max(vehicle: Vehicle, equations: tuple[int, ...], f_hz: float) -> float:
    """Largest filtering velocity of the given equations once each one's maximum is set aside."""
    return float(max(_family(vehicle, eq, f_hz)[1] for eq in equations))


def _share(vehicle: Vehicle, freqs: tuple[float, ...], limit_kmh: float, strict: bool) -> float:
    v = np.concatenate([_family(vehicle, eq, f) for f in freqs for eq in (30, 31)])
    return float(np.mean(v < limit_kmh if strict else v <= limit_kmh))


def _n_mv(vehicle: Vehicle, point: str) -> float:
    return float(getattr(comfort_index(vehicle, 250.0, "low"), point))


_B, _P, _F = FREQUENCIES_HZ["bounce"], FREQUENCIES_HZ["pitch"], FREQUENCIES_HZ["bending"]
_REPRODUCE: dict[str, Callable[[Vehicle], float]] = {
    "f_bounce": lambda v: natural_frequencies(v)["carbody bounce"],
    "f_pitch": lambda v: natural_frequencies(v)["carbody pitch"],
    "f_bending_beam": bending_frequency,
    "f_bending_vehicle": lambda v: natural_frequencies(v)["carbody bending"],
    "ei_7hz": lambda v: bending_stiffness_for(v, 7.0),
    "ei_10hz": lambda v: bending_stiffness_for(v, 10.0),
    "v_bogie_rigid_max": lambda v: float(max(_family(v, eq, f).max() for eq in (28, 29) for f in (_B, _P))),
    "v_bogie_bending_second": lambda v: _below_max(v, (28, 29), _F),
    "v_eq30_bounce": lambda v: _below_max(v, (30,), _B),
    "v_eq30_pitch": lambda v: _below_max(v, (30,), _P),
    "v_eq31_bounce": lambda v: _below_max(v, (31,), _B),
    "v_eq31_pitch": lambda v: _below_max(v, (31,), _P),
    "v_eq30_bending": lambda v: _below_max(v, (30,), _F),
    "v_eq31_bending": lambda v: _below_max(v, (31,), _F),
    "share_rigid_below_20": lambda v: _share(v, (_B, _P), 20.0, strict=True),
    "share_bending_below_150": lambda v: _share(v, (_F,), 150.0, strict=False),
    "n_mv_C_250": lambda v: _n_mv(v, "C"),
    "n_mv_B1_250": lambda v: _n_mv(v, "B1"),
    "n_mv_B2_250": lambda v: _n_mv(v, "B2"),
}


def reproduce(entry_id: str, vehicle: Vehicle = PAPER_VEHICLE) -> float:
    """Our value of the published quantity ``entry_id``, computed from the library.

    Parameters
    ----------
    entry_id : str
        The ``id`` of an entry of :func:`published_values`.
    vehicle : Vehicle
        The vehicle to compute for (the paper's values apply to Table 1's only).

    Returns
    -------
    float
        In the entry's unit.

    Raises
    ------
    ValueError
        For an unknown ``entry_id``.

    Examples
    --------
    >>> round(reproduce("f_bounce"), 3), round(reproduce("n_mv_C_250"), 2)
    (1.175, 1.92)
    """
    try:
        fn = _REPRODUCE[entry_id]
    except KeyError:
        raise ValueError(f"no published value with id {entry_id!r}") from None
    return float(fn(vehicle))


@dataclass(frozen=True)
class Comparison:
    """A published value, ours, the relative deviation and the verdict.

    Attributes
    ----------
    entry : Published
        The published value.
    ours : float
        Our value, in the entry's unit.
    deviation : float
        ``ours / entry.value − 1``.
    passed : bool
        Whether the entry's rule holds (what the tests assert).
    verdict : str
        The judgement in words, for the scorecard.

    Examples
    --------
    >>> c = compare(published_values()[0], 1.1745)
    >>> c.passed, round(c.deviation, 4), c.verdict
    (True, 0.0038, 'reproduced (+0.4 %)')
    """

    entry: Published
    ours: float
    deviation: float
    passed: bool
    verdict: str


def compare(entry: Published, ours: float) -> Comparison:
    """Judge ``ours`` against ``entry`` by the entry's comparison rule and tolerance.

    ``passed`` is what the tests assert: within ``rel_tol`` of the published
    value (or under the bound), or, for an entry with a ``known_deviation``,
    still that far from it within ``rel_tol``. The verdict says in words what a
    reader needs: reproduced, a bound that holds, or a deviation and its size.

    Parameters
    ----------
    entry : Published
        The published value and its rule.
    ours : float
        Our value, in the entry's unit.

    Returns
    -------
    Comparison

    Raises
    ------
    ValueError
        If the entry's ``comparison`` is not ``"value"``, ``"upper_bound"`` or ``"majority"``.

    Examples
    --------
    >>> f_bounce = published_values()[0]
    >>> compare(f_bounce, 1.3).verdict
    'NOT as recorded (+11.1 %)'
    """
    if entry.comparison not in ("value", "upper_bound", "majority"):
        raise ValueError(f"unknown comparison {entry.comparison!r} in entry {entry.id!r}")
    deviation = ours / entry.value - 1.0
    pct = f"{100 * deviation:+.1f} %"
    if entry.comparison == "majority":
        passed = ours > entry.value
        verdict = f"holds ({100 * ours:.0f} % of them)" if passed else f"NOT reproduced ({100 * ours:.0f} % of them)"
        return Comparison(entry, ours, deviation, passed, verdict)
    if entry.known_deviation is not None:
        passed = abs(deviation - entry.known_deviation) <= entry.rel_tol
        kind = "bound exceeded by" if entry.comparison == "upper_bound" else "deviates by"
        verdict = f"{kind} {pct} (see note)"
    elif entry.comparison == "value":
        passed = abs(deviation) <= entry.rel_tol
        verdict = f"reproduced ({pct})"
    else:
        passed = deviation <= entry.rel_tol
        verdict = "bound holds" if deviation <= 0 else f"holds to rounding ({100 * deviation:+.2f} %)"
    if not passed:
        verdict = f"NOT as recorded ({pct})"
    return Comparison(entry, ours, deviation, passed, verdict)


def scorecard(vehicle: Vehicle = PAPER_VEHICLE) -> list[Comparison]:
    """Every published value compared with ours, in file order.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle to compute for; the verdicts mean something only for Table 1's
        (see :func:`scorecard_columns` for other vehicles).

    Returns
    -------
    list of Comparison

    Examples
    --------
    >>> card = scorecard()
    >>> len(card) == len(published_values()), all(c.passed for c in card)
    (True, True)
    """
    return [compare(e, reproduce(e.id, vehicle)) for e in published_values()]


def assert_reproduced(*entry_ids: str, vehicle: Vehicle = PAPER_VEHICLE) -> list[Comparison]:
    """Compare the named entries and raise ``AssertionError`` listing every one outside its tolerance.

    The book's chapters call this, so a regression fails the notebook itself.

    Parameters
    ----------
    *entry_ids : str
        Ids of entries of :func:`published_values`.
    vehicle : Vehicle
        The vehicle to compute for.

    Returns
    -------
    list of Comparison
        One per id, in the order given (all passed).

    Raises
    ------
    ValueError
        For an unknown id.
    AssertionError
        If an entry's rule does not hold (the message lists each such entry).

    Examples
    --------
    >>> [c.verdict for c in assert_reproduced("f_bounce", "f_pitch")]
    ['reproduced (+0.4 %)', 'reproduced (+0.1 %)']
    """
    by_id = {e.id: e for e in published_values()}
    unknown = [i for i in entry_ids if i not in by_id]
    if unknown:
        raise ValueError(f"no published value with id(s) {', '.join(unknown)}")
    results = [compare(by_id[i], reproduce(i, vehicle)) for i in entry_ids]
    failed = [
        f"{c.entry.id}: ours {c.ours:.4g} vs paper {c.entry.value:.4g} ({c.verdict})" for c in results if not c.passed
    ]
    if failed:
        raise AssertionError("published values not reproduced:\n" + "\n".join(failed))
    return results


def scorecard_columns(vehicle: Vehicle = PAPER_VEHICLE) -> dict[str, list[str]]:
    """The scorecard as table columns (the book's table, and ``reproduce``'s CSV and Markdown).

    For the vehicle of Table 1 every published value is judged (:func:`scorecard`);
    for any other vehicle the paper's values do not apply: the columns show our
    value and the verdict says so.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    dict of str to list of str
        Columns ``id, quantity, where in the paper, paper, ours, unit, deviation, verdict``.

    Examples
    --------
    >>> cols = scorecard_columns()
    >>> len(cols["id"]) == len(published_values()), cols["verdict"][0]
    (True, 'reproduced (+0.4 %)')
    """
    entries = published_values()
    if vehicle == PAPER_VEHICLE:
        card = scorecard(vehicle)
        ours = [c.ours for c in card]
        deviation = ["—" if c.entry.comparison == "majority" else f"{100 * c.deviation:+.1f} %" for c in card]
        verdict = [c.verdict for c in card]
    else:
        ours = [reproduce(e.id, vehicle) for e in entries]
        deviation = ["—"] * len(entries)
        verdict = [NOT_APPLICABLE] * len(entries)
    return {
        "id": [e.id for e in entries],
        "quantity": [e.quantity for e in entries],
        "where in the paper": [e.where for e in entries],
        "paper": [f"{e.value:.4g}" for e in entries],
        "ours": [f"{x:.4g}" for x in ours],
        "unit": [e.unit for e in entries],
        "deviation": deviation,
        "verdict": verdict,
    }


def errata_columns() -> dict[str, list[str]]:
    """:data:`ERRATA` as table columns ``location, printed, implemented, evidence``.

    Returns
    -------
    dict of str to list of str
        Four equal-length columns, one row per erratum.

    Examples
    --------
    >>> len(errata_columns()["location"]) == len(ERRATA)
    True
    """
    return {name: [getattr(e, name) for e in ERRATA] for name in ("location", "printed", "implemented", "evidence")}
