"""The words of the trust chapter that depend on the vehicle, each checked against its fact computed here.

The chapter runs at its parameters' defaults (the low-quality track, 20–250 km/h, the standard method's records every
25 km/h down from 250 km/h, seed 0, contrasts 2, 3 and 5), as the re-runs leave them. The facts are computed from the
spectrum and the records (no time-domain simulation), which is what the sentences below choose their words by.
"""

from __future__ import annotations

import numpy as np

import railride as rr
from railride import claims
from railride.formatting import fixed, sig
from railride.paper import is_paper_vehicle
from railride.results import standard as rs
from railride.results import trust as rt

TRACK = "low"
SPEED_HI_KMH = 250.0
SPEEDS_KMH = np.arange(25.0, SPEED_HI_KMH + 1e-9, 25.0)  # the chapter's sweep: its fine grid covers the same range
CONTRASTS = (2.0, 3.0, 5.0)
MATCH_IDS = [
    "minima-at-c-bounce",
    "minima-at-b1-pitch",
    "minima-at-b2-pitch",
    "minima-at-c-bending",
    "minima-at-comfort",
]


def check(vehicle: rr.Vehicle, text: str) -> list[str]:
    """One message per vehicle-dependent sentence of ``book/trust.md`` that does not say what is true for
    ``vehicle`` (empty: every one does)."""
    shown = " ".join(text.split())  # the sentences as displayed, their line breaks as spaces
    problems: list[str] = []

    def says(fact: str, sentence: str) -> None:
        if " ".join(fact.split()) not in shown:
            problems.append(f"{sentence}: the chapter should say {fact!r}")

    def never(words: str, sentence: str) -> None:
        if words in shown:
            problems.append(f"{sentence}: the chapter says {words!r}, which is false for this vehicle")

    # the shape of the curves: which minima of N_MVZ the standard's expected index keeps (the fine grid only)
    summary = rs.standard_summary(rs.standard_sweep_data(vehicle, SPEEDS_KMH, track=TRACK, n_realisations=2))
    kept = "; ".join(f"{m.point} {m.kept} of {len(m.paper)}" for m in summary.minima)
    says(f"within {fixed(summary.minima[0].within_kmh, 0)} km/h at {kept}.", "the minima the standard keeps")
    if any(m.lost for m in summary.minima):
        never("It keeps every one", "the minima the standard keeps")
        for m in summary.minima:
            if m.lost:
                says(f"at {m.point} near " + ", ".join(fixed(x, 0) for x in m.lost) + " km/h", "the minima lost")
    else:
        says("It keeps every one", "the minima the standard keeps")

    # a rough stretch: at which contrasts it can lower the index at C, and so whether the stationary value bounds it
    share = rs.rough_share_data(vehicle, SPEED_HI_KMH, TRACK, contrasts=CONTRASTS)
    for c, low, up in zip(CONTRASTS, share.lowering("C"), share.raising("C"), strict=True):
        head = f"a stretch {sig(c, 2)} times as rough as the rest"
        says(f"{head} {'lowers it on' if low.size else 'raises it on' if up.size else 'leaves it'}", "raise or lower")
    lowers = any(x.size for p in rr.POINTS for x in share.lowering(p))
    raises = any(x.size for p in rr.POINTS for x in share.raising(p))
    if lowers and raises:
        says("bounds the standard's index neither from above nor from below", "the bound the stationary value is not")
    else:
        never("neither from above nor from below", "the bound the stationary value is not")
    never("lower bound", "no lower bound (issue 23)")

    # the point the bending damping moves most at 250 km/h
    sens = rt.sensitivity_250_data(vehicle, TRACK)
    rows = [i for i, case in enumerate(sens.case) if i == 0 or case.startswith("bending damping")]
    moved = {p: np.ptp([getattr(sens, p)[i] for i in rows]) for p in rr.POINTS}
    says(f"The bending damping moves {max(moved, key=moved.get)} most", "the point the bending damping moves")

    # the verdicts on the match claims, in the categories the claims give
    verdicts = claims.evaluate(claims.Evidence(vehicle, TRACK), ids=MATCH_IDS)
    says(f"For this vehicle {claims.summary(verdicts)}", "the match claims' verdicts")

    # the paper's values at 250 km/h are the paper's vehicle's
    if not is_paper_vehicle(vehicle):
        says("they are about Table 1 and do not apply to this page's vehicle", "the paper's values at 250 km/h")
    return problems
