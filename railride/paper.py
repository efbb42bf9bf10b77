"""The paper as data: its figures and tables, its resonance frequencies, its vehicle, and its errata.

Every departure of the library from the printed text lives in
``data/errata.toml``, read into :data:`ERRATA`. The paper's claims, its numbers
and statements, are the entries of ``data/claims/CHAPTER.toml``
(:func:`claim_entries`, :func:`printed_value`); :mod:`railride.claims` judges
them for any vehicle.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from functools import cache
from importlib import resources
from types import MappingProxyType
from typing import Any

from railride.modal import natural_frequencies
from railride.vehicle import PAPER_VEHICLE, PUBLISHED_BENDING_DAMPING, Vehicle, checked_vehicle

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
"""Every figure and table of the paper, by the name of the book cell that reproduces it (``fig-9``, ``table-1``)."""

BENDING_HZ = (7.0, 8.0, 9.0, 10.0)
"""The carbody's free-free bending frequencies of the paper's Fig. 11, the ends of its Fig. 13 [Hz]."""

STRAY_PITCH_HZ = 1.46
"""The carbody pitch frequency the paper names once, in section 4, beside its 1.53 Hz everywhere else [Hz]."""

FREQUENCIES_HZ = {"bounce": 1.17, "pitch": 1.53, "bending": 8.0}
"""The resonance frequencies at which the paper evaluates eqs. (28)–(31) (Figs. 7–8)."""


UNKNOWNS = {"bending_damping_ratio": PUBLISHED_BENDING_DAMPING}
"""What Table 1 leaves open that the paper's numbers depend on, and the range it can take: the carbody's bending
damping ratio, 1-3 % as measured on passenger carbodies (the model chapter; railride's choice is 2 %). A vehicle is
the paper's whatever these are (:func:`is_paper_vehicle`), and a printed number's tolerance is widened by how far our
value moves over this range (:func:`railride.claims.tolerance`)."""


def is_paper_vehicle(vehicle: Vehicle) -> bool:
    """Whether ``vehicle`` is the paper's: every field Table 1 gives equal to that of :data:`~railride.PAPER_VEHICLE`
    (what it leaves open, :data:`UNKNOWNS`, may take any value).

    The paper's numbers are results for this vehicle only; for any other the claims about them do not apply
    (:data:`railride.claims.NOT_APPLICABLE`).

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
    """
    ours, paper = checked_vehicle("vehicle", vehicle).as_dict(), PAPER_VEHICLE.as_dict()
    return all(ours[k] == paper[k] for k in paper if k not in UNKNOWNS)


def resonance_frequencies(vehicle: Vehicle) -> dict[str, float]:
    """The carbody resonance frequencies a chapter evaluates filtering and PSD cuts at [Hz].

    For the vehicle of Table 1 these are the paper's own values
    (:data:`FREQUENCIES_HZ`: 1.17, 1.53 and 8 Hz), so that the reproduced figures
    are cut where the paper cut them; our coupled modes of that vehicle lie
    within 1.1 % of them (the claims ``f-bounce``, ``f-pitch`` and ``f-bending-vehicle`` check it).
    For any other vehicle they are the vehicle's own carbody modes (:func:`railride.modal.natural_frequencies`).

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
    """

    location: str
    printed: str
    implemented: str
    evidence: str


def _data(name: str) -> dict:
    return tomllib.loads(resources.files("railride").joinpath(f"data/{name}").read_text(encoding="utf-8"))


ERRATA: tuple[Erratum, ...] = tuple(Erratum(**entry) for entry in _data("errata.toml")["erratum"])
"""Every recorded departure from the printed text (``data/errata.toml``; the book shows this table)."""


def errata_columns() -> dict[str, list[str]]:
    """:data:`ERRATA` as table columns ``location, printed, implemented, evidence``.

    Returns
    -------
    dict of str to list of str
        Four equal-length columns, one row per erratum.
    """
    return {name: [getattr(e, name) for e in ERRATA] for name in ("location", "printed", "implemented", "evidence")}


CLAIM_CHAPTERS = ("model", "comfort", "filtering", "results")
"""The book's chapters whose claims are data (``data/claims/CHAPTER.toml``), in the paper's order."""


@cache
def claim_entries() -> tuple[tuple[str, MappingProxyType[str, Any]], ...]:
    """Every entry of ``data/claims/CHAPTER.toml``, chapter by chapter in the paper's order, each in file order.

    The fields as written (read once); :func:`railride.claims.all_claims` validates them into claims.

    Returns
    -------
    tuple of (str, mapping)
        ``(chapter, fields)`` per claim; the mappings are read-only.
    """
    return tuple(
        (chapter, MappingProxyType(entry))
        for chapter in CLAIM_CHAPTERS
        for entry in _data(f"claims/{chapter}.toml").get("claim", [])
    )


@dataclass(frozen=True)
class Threshold:
    """A number of ours that the paper's words leave open (``data/claims/thresholds.toml``), with its reason.

    Attributes
    ----------
    name : str
        Its key, named by the claims that use it.
    value : float
        The value every function, criterion text, table and sentence uses.
    unit : str
        Its unit (``""`` for a pure number).
    meaning : str
        What it bounds, in a few words.
    reason : str
        Why this value: the paper's words, the resolution of its figure, a convention.
    tried : tuple of float
        The values the chapters try to show how a verdict moves with it.
    """

    name: str
    value: float
    unit: str
    meaning: str
    reason: str
    tried: tuple[float, ...]

    @property
    def text(self) -> str:
        """The value with its unit, as the texts print it (``"0.3 decades"``)."""
        from railride.formatting import sig

        return (
            f"{sig(self.value, 3)} {self.unit}".strip() if self.unit != "fraction" else f"{sig(100 * self.value, 3)} %"
        )


@cache
def thresholds() -> MappingProxyType[str, Threshold]:
    """Every threshold of ours, by name (``data/claims/thresholds.toml``, read once)."""
    out = {}
    for name, fields in _data("claims/thresholds.toml").items():
        out[name] = Threshold(
            name,
            float(fields["value"]),
            fields["unit"],
            fields["meaning"],
            fields["reason"],
            tuple(float(x) for x in fields["tried"]),
        )
    return MappingProxyType(out)


def threshold(name: str) -> Threshold:
    """The threshold of ours named ``name`` (:func:`thresholds`); a ``ValueError`` lists the names for another."""
    found = thresholds()
    if name not in found:
        raise ValueError(f"no threshold {name!r}; the thresholds: {', '.join(found)}")
    return found[name]


def printed_value(claim_id: str) -> float:
    """The number the paper prints for claim ``claim_id`` (its ``printed`` field, else ``paper``), in the claim's unit.

    Parameters
    ----------
    claim_id : str
        An id of ``data/claims`` (e.g. ``"f-bounce"``, ``"n-mv-c-250"``).

    Returns
    -------
    float

    Raises
    ------
    TypeError
        If ``claim_id`` is not a string.
    ValueError
        For an unknown id, or a claim without a number.

    Examples
    --------
    >>> from railride.paper import printed_value
    >>> printed_value("v-bogie-rigid-max")
    30.0
    """
    if not isinstance(claim_id, str):
        raise TypeError(f"a claim id is a string, got {type(claim_id).__name__}")
    fields = next((f for _, f in claim_entries() if f.get("id") == claim_id), None)
    if fields is None:
        raise ValueError(f"no claim with id {claim_id!r}")
    if fields.get("printed"):
        return float(fields["printed"])
    if fields.get("paper") is None:
        raise ValueError(f"claim {claim_id!r} states no number")
    return float(fields["paper"])
