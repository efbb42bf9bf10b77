"""How a verdict moves with a threshold of ours: each claim whose criterion rests on a number the paper does not give
is judged again at other values of it."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from railride import formatting
from railride.claims.base import Verdict, judge
from railride.claims.registry import all_claims, claim_function, get_claim
from railride.paper import threshold
from railride.results.base import Evidence


def with_threshold() -> list[str]:
    """The ids of the claims whose verdict rests on a threshold of ours, in the registry's order."""
    return [c.id for c in all_claims() if c.threshold]


def sensitivity(ev: Evidence, claim_id: str, values: Sequence[float] | None = None) -> list[Verdict]:
    """The verdict on one claim for each value of its threshold of ours (its ``threshold`` in the data).

    Parameters
    ----------
    ev : Evidence
        The vehicle and what is computed for it.
    claim_id : str
        A claim with a threshold of ours (:func:`with_threshold`).
    values : sequence of float, optional
        The thresholds to try; by default those the threshold's data lists (``tried``).

    Returns
    -------
    list of Verdict
        One per value, judged as :func:`railride.claims.evaluate` judges the claim.

    Raises
    ------
    ValueError
        If the claim has no threshold of ours.
    """
    fn, c = claim_function(claim_id), get_claim(claim_id)
    if not c.threshold:
        raise ValueError(f"claim {claim_id!r} has no threshold of ours; those with one: {', '.join(with_threshold())}")
    tried = threshold(c.threshold).tried if values is None else values
    return [judge(c, fn(ev, threshold=float(x)), ev.paper_vehicle) for x in tried]


def sensitivity_table(
    ev: Evidence, values: Mapping[str, Sequence[float] | None] | Sequence[str], *, by_reading: bool = False
) -> dict[str, list[str]]:
    """The verdicts of :func:`sensitivity` for several claims as table columns: one row per claim and threshold.

    Parameters
    ----------
    ev : Evidence
        The vehicle and what is computed for it.
    values : mapping or sequence of str
        Claim id -> the thresholds to try, or the claim ids alone (each tried at its data's values).
    by_reading : bool
        One verdict column per reading of the claims (:attr:`Verdict.readings`, named as they are) instead of
        ``ours`` and ``verdict``.

    Returns
    -------
    dict of str to list of str
        Columns ``claim`` (the statement, on the first row of each claim), ``threshold (ours)``, then ``ours`` and
        ``verdict``, or the readings.

    Raises
    ------
    ValueError
        As :func:`sensitivity`.
    """
    rows: list[dict[str, str]] = []
    chosen = dict(values) if isinstance(values, Mapping) else dict.fromkeys(values)
    for claim_id, xs in chosen.items():
        t = threshold(get_claim(claim_id).threshold) if get_claim(claim_id).threshold else None
        xs = t.tried if (xs is None and t is not None) else xs
        for i, v in enumerate(sensitivity(ev, claim_id, xs)):
            x = xs[i]
            mark = " (ours)" if t is not None and x == t.value else ""
            unit = f" {t.unit}" if t is not None and t.unit not in ("", "fraction") else ""
            shown = (
                formatting.percent(x, 0, signed=False)
                if t is not None and t.unit == "fraction"
                else formatting.sig(x, 3)
            )
            row = {
                "claim": v.claim.statement if i == 0 else "",
                "threshold (ours)": f"{t.meaning if t else ''}: {shown}{unit}{mark}",
            }
            if by_reading:
                row |= dict(v.readings or (("verdict", v.status),))
            else:
                row |= {"ours": v.ours, "verdict": v.status}
            rows.append(row)
    names = list(dict.fromkeys(name for row in rows for name in row))
    return {name: [row.get(name, "") for row in rows] for name in names}
