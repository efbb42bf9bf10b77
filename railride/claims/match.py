"""The five claims that minima sit at the filtering velocities (Figs. 10 and 12), tested against placebo-scaled
predictions (:mod:`railride.evidence`), adjusted together by Holm's method.

The definitions are the results chapter's (data/claims/thresholds.toml): the minima of each curve of Fig. 10 at
least ``psd-minimum-depth`` deep, matched within ``match-window-psd`` to the velocities of eqs. (28)-(31) at the same
frequency; the minima of N_MVZ at C, B1 and B2 (Fig. 12) at least ``comfort-resolution`` deep, coincident ones once,
matched within ``match-window-comfort`` to the velocities at the three resonance frequencies. Every minimum is sought
with its depth measured past the end of the sweep (:func:`railride.results.results.minima_past_end`).

**The excluded band, from the window.** A placebo scale ``s`` moves a prediction at ``V`` by ``|s - 1| V``. One that
moves no prediction within the sweep by more than the window matches exactly the minima the true predictions match:
it is a copy of the claim, not a placebo. Each claim therefore leaves out ``|ln s| <= w / V_top``, its window ``w``
over the highest of its predicted velocities within the sweep (:func:`copy_band`): for Table 1, 2 km/h over
160 km/h (eq. 30, ``n = 0``, at 1.17 Hz) for the bounce claim. The trust chapter shows the verdicts over other bands.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

import railride as rr
from railride import _checks, evidence
from railride.claims.base import FAILS, HOLDS, UNDECIDED
from railride.paper import threshold
from railride.results.base import Evidence
from railride.results.results import (
    CURVES_FIG10,
    FIG10_PROMINENCE,
    FIG12_PROMINENCE,
    fig10_data,
    fig12_data,
)

ALPHA = 0.05
"""Family-wise level of the match claims: a claim survives if its Holm-adjusted placebo p-value is at most this."""


WINDOW_PSD_KMH = threshold("match-window-psd").value
"""Window of a match of a minimum of Fig. 10 [km/h] (``data/claims/thresholds.toml``)."""


WINDOW_COMFORT_KMH = threshold("match-window-comfort").value
"""Window of a match of a minimum of N_MVZ (Fig. 12) [km/h] (``data/claims/thresholds.toml``)."""


WINDOWS_KMH = (WINDOW_PSD_KMH,) * len(CURVES_FIG10) + (WINDOW_COMFORT_KMH,)
"""Each match claim's own window: the curves of Fig. 10 (:data:`~railride.results.results.CURVES_FIG10`), then the
pooled index of Fig. 12 [km/h]."""


def copy_band(
    vehicle: rr.Vehicle, f_hz: Sequence[float], window_kmh: float, speed_range_kmh: tuple[float, float]
) -> float:
    """The excluded band ``|ln s| <=`` of a match claim: its window over the highest filtering velocity of eqs.
    (28)-(31) at ``f_hz`` within the speed range (a scale closer to 1 moves no prediction there by more than the
    window; see the module text).

    Examples
    --------
    >>> import railride as rr
    >>> from railride.claims.match import copy_band
    >>> round(copy_band(rr.PAPER_VEHICLE, [1.17], 2.0, (20.0, 250.0)), 4)  # 2 km/h over eq. (30), n = 0: 160 km/h
    0.0125
    """
    v = evidence.velocities_in_range(vehicle, list(f_hz), speed_range_kmh)
    top = float(v.max()) if v.size else float(speed_range_kmh[1])
    return float(window_kmh) / top


@dataclass(frozen=True)
class _Claim:
    """One match claim: how its minima are found (at a prominence), the frequencies of its predictions."""

    name: str
    label: str  # short, for a table row or a panel title
    speed_kmh: NDArray[np.float64]
    find: Callable[[float], list[NDArray[np.float64]]]  # prominence -> the minima of each curve pooled
    f_hz: tuple[float, ...]
    window_kmh: float
    prominence: float

    def minima(self, factor: float, merge_kmh: float) -> NDArray[np.float64]:
        """The minima at ``factor`` times the claim's prominence threshold, coincident ones once."""
        return evidence.merge_coincident(self.find(factor * self.prominence), merge_kmh)

    @property
    def sweep(self) -> tuple[float, float]:
        return float(self.speed_kmh[0]), float(self.speed_kmh[-1])


def _match_claims(vehicle: rr.Vehicle, track: str, windows_kmh: Sequence[float] | None = None) -> tuple[_Claim, ...]:
    """The results chapter's five match claims: the four curves of Fig. 10 and the pooled curves of Fig. 12 (each
    with its own window, or those given)."""
    from railride.vehicle import checked_vehicle

    vehicle = checked_vehicle("vehicle", vehicle)
    d10 = fig10_data(vehicle, track=track)  # the curves of Fig. 10 and Fig. 12 themselves
    d12 = fig12_data(vehicle, track=track)
    f3 = tuple(d10.resonances_hz[mode] for mode in ("bounce", "pitch", "bending"))
    windows = list(WINDOWS_KMH) if windows_kmh is None else _grid("windows_kmh", windows_kmh)
    if len(windows) != 5:
        raise ValueError(f"windows_kmh must give one window per match claim (5), got {len(windows)}")

    def fig10(point: str, mode: str) -> Callable[[float], list[NDArray[np.float64]]]:
        return lambda prominence: [d10.minima(point, mode, min_prominence=prominence).x]

    claims = [
        _Claim(
            f"Fig. 10: PSD at {point}, {mode} frequency ({d10.resonances_hz[mode]:.3g} Hz)",
            f"PSD at {point}, {mode} (Fig. 10{'abbc'[i]})",
            d10.speed_kmh,
            fig10(point, mode),
            (d10.resonances_hz[mode],),
            windows[i],
            FIG10_PROMINENCE,
        )
        for i, (point, mode) in enumerate(CURVES_FIG10)
    ]
    claims.append(
        _Claim(
            "Fig. 12: N_MVZ at C, B1, B2 (pooled, coincident minima once)",
            "N_MVZ, C+B1+B2 pooled (Fig. 12)",
            d12.speed_kmh,
            lambda prominence: [d12.minima(p, min_prominence=prominence).x for p in rr.POINTS],
            f3,
            windows[4],
            FIG12_PROMINENCE,
        )
    )
    return tuple(claims)


def _grid(name: str, values: object) -> list[float]:
    from railride._checks import positive_array

    return [float(x) for x in np.atleast_1d(positive_array(name, values, "")).ravel()]


def _alpha(alpha: object) -> float:
    from railride._checks import scalar

    a = scalar("alpha", alpha, "")
    if not 0 < a < 1:
        raise ValueError(f"alpha must lie strictly between 0 and 1, got {alpha!r}")
    return a


@dataclass(frozen=True)
class MatchClaims:
    """Each claim "the minima sit at the filtering velocities", tested against placebo-scaled predictions.

    One entry per claim in each list. The p-value is that of the placebo null
    (:func:`railride.evidence.placebo_test`), adjusted across the claims by
    Holm's method (:func:`railride.evidence.holm_adjust`); a claim survives if
    the adjusted value is at most ``alpha``. The uniform null
    (:func:`railride.evidence.uniform_null_p`) is kept beside it to show how far it
    overstates the evidence.

    Attributes
    ----------
    claim : list of str
        What is claimed (figure, point, frequency).
    label : list of str
        The same, short (a table row, a panel title).
    speed_range_kmh : list of (float, float)
        The speeds the minima were sought in and the placebo test counts over [km/h].
    window_kmh : list of float
        Window of a match [km/h].
    prominence : list of float
        Smallest depth of a minimum (decades of the PSD for Fig. 10, units of N_MVZ for Fig. 12).
    m, k : list of int
        Minima (coincident minima of C, B1, B2 once), and minima within the window.
    rate : list of float
        Chance rate of the window (:func:`railride.evidence.chance_rate`).
    p_uniform : list of float
        P-value of the uniform null (anti-conservative; 1 for a claim without minima).
    expected : list of float
        Mean number of matches over the placebo scales.
    p_placebo : list of float
        P-value of the placebo null.
    p_holm : list of float
        ``p_placebo`` adjusted by Holm's method across the claims.
    tests : tuple of PlaceboTest
        The placebo tests themselves (their distributions: :func:`placebo_distribution_data`).
    power : tuple of MatchPower
        How well each test can decide (:func:`railride.evidence.match_power`, at the level ``alpha`` over the number of
        claims: what Holm's first step asks of a claim, which passes it whatever the others find).
    alpha : float
        Family-wise level of the verdicts.
    merge_kmh : float
        Coincident minima of different curves within this distance count once [km/h].
    exclusion : list of float
        Each claim's excluded band of placebo scales, ``|ln s| <=`` (:func:`copy_band` by default).
    """

    claim: list[str]
    label: list[str]
    speed_range_kmh: list[tuple[float, float]]
    window_kmh: list[float]
    prominence: list[float]
    m: list[int]
    k: list[int]
    rate: list[float]
    p_uniform: list[float]
    expected: list[float]
    p_placebo: list[float]
    p_holm: list[float]
    tests: tuple[evidence.PlaceboTest, ...]
    power: tuple[evidence.MatchPower, ...]
    alpha: float
    merge_kmh: float
    exclusion: list[float]

    @property
    def survives(self) -> list[bool]:
        """Whether each claim holds at the family-wise level ``alpha`` (Holm-adjusted p <= alpha).

        Returns
        -------
        list of bool
        """
        return [p <= self.alpha for p in self.p_holm]

    @property
    def verdicts(self) -> list[str]:
        """Each claim's verdict: holds (Holm-adjusted p at most ``alpha``); does not hold (fewer matches than
        chance: lower-tail p at most ``alpha``); not shown otherwise, the test lacking the power to pass
        (:data:`railride.evidence.POWER_MIN`) or finding no more than chance.

        Returns
        -------
        list of str
        """
        return [
            HOLDS if ok else FAILS if pw.p_lower <= self.alpha else UNDECIDED
            for ok, pw in zip(self.survives, self.power, strict=True)
        ]

    def reason(self, i: int) -> str:
        """Why claim ``i`` is not shown, in words ("" where the test decided).

        Parameters
        ----------
        i : int
            Index of the claim.

        Returns
        -------
        str
        """
        from railride.formatting import fixed, percent

        if self.verdicts[i] != UNDECIDED:
            return ""
        pw, m = self.power[i], self.m[i]
        if m == 0:
            return "the test cannot decide: no minimum to match"
        if pw.power < evidence.POWER_MIN:
            minima = "minimum" if m == 1 else "minima"
            why = (
                f"the predictions are so dense that wrong scales match {fixed(self.expected[i], 1)} of the {m} "
                f"{minima} on average"
                if self.expected[i] > m / 2
                else f"{m} {minima} {'is' if m == 1 else 'are'} too few"
            )
            return (
                f"the test cannot decide: were the claim true, it would pass in {percent(pw.power, 0, signed=False)} "
                f"of the cases ({why}; with every minimum on a prediction, p = {fixed(pw.p_floor, 3)})"
            )
        return "no more matches than chance gives, though the test could have shown them"

    def distribution(self, claim: int | str = 0) -> PlaceboDistribution:
        """The placebo distribution of one claim (:func:`placebo_distribution_data`), by index or name."""
        return placebo_distribution_data(self, claim)

    def columns(self) -> dict[str, list]:
        """Table columns, numbers as text at the precision they mean, short headers (a 752 px column).

        Returns
        -------
        dict of str to list
            ``claim`` (short), ``window``, ``matched`` (k of m), ``by chance`` (the mean count at wrong scales),
            ``p`` (the placebo test's), ``Holm`` (adjusted), ``power``, ``band`` (the scales left out, ``|ln s|`` at
            most this) and ``verdict`` (the uniform null's p-values, anti-conservative, are ``p_uniform``).
        """
        from railride.formatting import fixed, sig

        return {
            "claim": self.label,
            "window": [f"{fixed(w, 0)} km/h" for w in self.window_kmh],
            "matched": [f"{k} of {m}" for k, m in zip(self.k, self.m, strict=True)],
            "by chance": [fixed(x, 1) for x in self.expected],
            "p": [sig(p, 2) for p in self.p_placebo],
            "Holm": [sig(p, 2) for p in self.p_holm],
            "power": [fixed(pw.power, 2) for pw in self.power],
            "band": [sig(x, 2) for x in self.exclusion],
            "verdict": self.verdicts,
        }


def _test_claims(
    vehicle: rr.Vehicle,
    claims: tuple[_Claim, ...],
    minima: list[NDArray[np.float64]],
    windows: list[float],
    ranges: list[tuple[float, float]] | None = None,
    exclusion: float | None = None,
    **placebo,
) -> list[evidence.PlaceboTest]:
    """The placebo test of each claim; ``exclusion`` None: each leaves out its own :func:`copy_band`."""
    if ranges is None:
        ranges = [c.sweep for c in claims]
    return [
        evidence.placebo_test(
            vehicle,
            c.f_hz,
            x,
            w,
            r,
            exclusion=copy_band(vehicle, c.f_hz, w, r) if exclusion is None else exclusion,
            **placebo,
        )
        for c, x, w, r in zip(claims, minima, windows, ranges, strict=True)
    ]


def _ranges(ranges: object, own: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """The speed ranges of :func:`match_sensitivity_data`, each a pair within every claim's own range."""
    if isinstance(ranges, (str, bytes)) or not isinstance(ranges, (tuple, list)) or not ranges:
        raise TypeError(f"speed_ranges_kmh must be a non-empty sequence of (lower, upper) pairs, got {ranges!r}")
    out = []
    for r in ranges:
        if not isinstance(r, (tuple, list)) or len(r) != 2:
            raise TypeError(f"each speed range must be a pair (lower, upper) in km/h, got {r!r}")
        lo, hi = (_checks.speed_kmh(v) for v in r)
        lo, hi = float(lo), float(hi)
        if not all(a <= lo < hi <= b for a, b in own):
            raise ValueError(f"speed range ({lo:g}, {hi:g}) km/h must lie within each claim's own, {own[0]} km/h")
        out.append((lo, hi))
    return out


def match_claims_data(
    vehicle: rr.Vehicle,
    track: str = "low",
    *,
    windows_kmh: Sequence[float] | None = None,
    n_draws: int = 10_000,
    seed: int = 0,
    scale_range: tuple[float, float] = evidence.PLACEBO_SCALE_RANGE,
    exclusion: float | None = None,
    merge_kmh: float = evidence.MERGE_KMH,
    alpha: float = ALPHA,
) -> MatchClaims:
    """The match claims of the results chapter, recomputed and tested against placebo-scaled predictions.

    Fig. 10: the minima of the PSD against speed at the resonance frequencies (0.02 km/h steps), matched within
    :data:`WINDOW_PSD_KMH` to the filtering velocities at the same frequency. Fig. 12: the minima of N_MVZ against
    speed (1 km/h steps) at C, B1 and B2, pooled with the coincident ones counted once
    (:func:`railride.evidence.merge_coincident`), matched within :data:`WINDOW_COMFORT_KMH` to the velocities at all
    three frequencies (the definitions: the module text). :func:`match_sensitivity_data` shows what the verdicts do
    when they change. All claims use the same seed.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (its resonance frequencies: :func:`railride.paper.resonance_frequencies`).
    track : {"low", "high"}
        Track quality (eq. 2).
    windows_kmh : sequence of 5 float, optional
        The window of each claim [km/h]; default their thresholds of ours.
    n_draws : int
        Placebo scales per claim.
    seed : int
        Seed of the placebo scales.
    scale_range : (float, float)
        Range of the placebo scales (:data:`railride.evidence.PLACEBO_SCALE_RANGE`).
    exclusion : float, optional
        Placebo scales with ``|ln s| <= exclusion`` are left out; default each claim's :func:`copy_band`.
    merge_kmh : float
        Merging distance of coincident minima [km/h].
    alpha : float
        Family-wise level of the verdicts.

    Returns
    -------
    MatchClaims

    Raises
    ------
    ValueError
        If ``alpha`` is not strictly between 0 and 1, or ``windows_kmh`` does not give five positive windows (the
        other arguments: as the functions of :mod:`railride.evidence`).
    """
    alpha = _alpha(alpha)
    claims = _match_claims(vehicle, track, windows_kmh)
    minima = [c.minima(1.0, merge_kmh) for c in claims]
    windows = [c.window_kmh for c in claims]
    tests = _test_claims(
        vehicle, claims, minima, windows, None, exclusion, scale_range=scale_range, n_draws=n_draws, seed=seed
    )
    rate, p_uniform = [], []
    for c, x, w in zip(claims, minima, windows, strict=True):
        v = evidence.velocities_in_range(vehicle, c.f_hz, c.sweep, margin_kmh=w)
        rate.append(evidence.chance_rate(v, w, c.sweep))
        p_uniform.append(evidence.uniform_null_p(x, v, w, c.sweep) if x.size else 1.0)
    p = [t.p_value for t in tests]
    return MatchClaims(
        claim=[c.name for c in claims],
        label=[c.label for c in claims],
        speed_range_kmh=[c.sweep for c in claims],
        window_kmh=windows,
        prominence=[c.prominence for c in claims],
        m=[t.m for t in tests],
        k=[t.k for t in tests],
        rate=rate,
        p_uniform=p_uniform,
        expected=[t.expected for t in tests],
        p_placebo=p,
        p_holm=[float(x) for x in evidence.holm_adjust(p)],
        tests=tuple(tests),
        # judged at alpha / n, the level Holm's first step asks of a claim (enough whatever the others find):
        # at alpha itself a claim that only Holm's later steps could pass would count as having the power
        power=tuple(
            evidence.match_power(vehicle, c.f_hz, t, x, c.sweep, alpha / len(claims))
            for c, t, x in zip(claims, tests, minima, strict=True)
        ),
        alpha=alpha,
        merge_kmh=float(merge_kmh),
        exclusion=[t.exclusion for t in tests],
    )


SENSITIVITY_SCALE_RANGES = ((0.8, 1.25), evidence.PLACEBO_SCALE_RANGE, (0.6, 1 / 0.6), (0.5, 2.0))
"""Placebo scale ranges for :func:`match_sensitivity_data`: narrower and wider than the default, up to the octave
(``0.5–2``, where the harmonics ``s = 1/2, 2`` of the filtering lattice enter)."""


SENSITIVITY_EXCLUSIONS = (0.0, 0.01, 0.03, 0.1)
"""Excluded bands ``|ln s| <=`` for :func:`match_sensitivity_data`, each applied to every claim: none, about the
claims' own (:func:`copy_band`: 0.009-0.014 for Table 1), three and ten times that."""


@dataclass(frozen=True)
class MatchSensitivity:
    """The match claims' verdicts over a grid of windows, prominence thresholds and placebo settings.

    One row per claim and setting. At each setting the p-values of all claims are
    adjusted together (Holm), as in :class:`MatchClaims`.

    Attributes
    ----------
    claim : list of str
        The claim (as in :class:`MatchClaims`).
    window_kmh : list of float
        Window of a match [km/h].
    prominence_factor : list of float
        The prominence threshold as a multiple of the claim's own (:class:`MatchClaims` ``prominence``).
    speed_range_kmh : list of (float, float)
        The speeds the minima are counted in [km/h].
    scale_range : list of (float, float)
        Range of the placebo scales.
    exclusion : list of float
        Excluded band of ``|ln s|``.
    m, k : list of int
        Minima and matches.
    p_placebo, p_holm : list of float
        Placebo p-value and its Holm adjustment across the claims of the same setting.
    alpha : float
        Family-wise level.
    n_draws, seed : int
        Placebo scales per test and their seed.
    label : dict of str to str, optional
        Claim -> its short label (:class:`MatchClaims` ``label``), for :meth:`table`.
    """

    claim: list[str]
    window_kmh: list[float]
    prominence_factor: list[float]
    speed_range_kmh: list[tuple[float, float]]
    scale_range: list[tuple[float, float]]
    exclusion: list[float]
    m: list[int]
    k: list[int]
    p_placebo: list[float]
    p_holm: list[float]
    alpha: float
    n_draws: int
    seed: int
    label: dict[str, str] | None = None

    @property
    def survives(self) -> list[bool]:
        """Whether the claim of each row holds at that setting (Holm-adjusted p <= alpha).

        Returns
        -------
        list of bool
        """
        return [p <= self.alpha for p in self.p_holm]

    def columns(self) -> dict[str, list]:
        """One row per claim and setting, numbers as text.

        Returns
        -------
        dict of str to list
        """
        from railride.formatting import fixed, sig

        return {
            "claim": self.claim,
            "window (km/h)": [fixed(w, 1) for w in self.window_kmh],
            "prominence (× the claim's)": [sig(f, 2) for f in self.prominence_factor],
            "speeds (km/h)": [f"{fixed(a, 0)}–{fixed(b, 0)}" for a, b in self.speed_range_kmh],
            "placebo scales": [
                f"{sig(a, 2)}–{sig(b, 3)} without |ln s| ≤ {sig(x, 2)}"
                for (a, b), x in zip(self.scale_range, self.exclusion, strict=True)
            ],
            "minima": self.m,
            "within window": self.k,
            "p, placebo scales": [sig(p, 2) for p in self.p_placebo],
            "p, Holm": [sig(p, 2) for p in self.p_holm],
            "survives": ["yes" if ok else "no" for ok in self.survives],
        }

    def table(self, by: str) -> dict[str, list]:
        """The verdicts as a compact table: one row per claim, one column per value of the setting ``by``.

        Each cell is ``k/m, p`` with ``p`` the Holm-adjusted placebo p-value, and "✓" where the claim holds.
        Each claim must have one value of every other setting (its rows differ in ``by`` only).

        Parameters
        ----------
        by : {"window", "speeds", "scales", "exclusion"}
            The setting of the columns: the window of a match, the speed range, the range of the placebo scales or
            the excluded band of scales about 1.

        Returns
        -------
        dict of str to list
            ``claim`` and one column per value (``"2 km/h"``, ``"30–250 km/h"``, ``"s 0.71–1.41"``,
            ``"|ln s| ≤ 0.03"``).

        Raises
        ------
        ValueError
            For another ``by``, or if another setting varies across the rows.
        """
        from railride.formatting import fixed, sig

        keys = {
            "window": (self.window_kmh, lambda w: f"{fixed(w, 0) if w == round(w) else fixed(w, 1)} km/h"),
            "speeds": (self.speed_range_kmh, lambda r: f"{fixed(r[0], 0)}–{fixed(r[1], 0)} km/h"),
            "scales": (self.scale_range, lambda r: f"s {sig(r[0], 2)}–{sig(r[1], 3)}"),
            "exclusion": (self.exclusion, lambda x: f"|ln s| ≤ {sig(x, 2)}" if x > 0 else "none excluded"),
        }
        setting = {"scales": "placebo scales"}.get(by, by)  # the name of ``by`` among the settings
        if by not in keys:
            raise ValueError(f"by must be one of {sorted(keys)}, got {by!r}")
        fixed_settings = {  # not the exclusion: each claim's own band follows its window and speed range (copy_band)
            "window": self.window_kmh,
            "prominence": self.prominence_factor,
            "speeds": self.speed_range_kmh,
            "placebo scales": self.scale_range,
        }
        names = list(dict.fromkeys(self.claim))
        for name, values in fixed_settings.items():
            for c in names if name != setting else ():
                seen = {v for v, c_ in zip(values, self.claim, strict=True) if c_ == c}
                if len(seen) > 1:
                    raise ValueError(f"the table by {by!r} needs one value of the {name} per claim, got {sorted(seen)}")
        values, label = keys[by]
        cells = list(zip(self.claim, values, strict=True))
        if len(set(cells)) < len(cells):  # several excluded bands for one claim and one value of `by`
            raise ValueError(f"the table by {by!r} needs one value of the exclusion per claim and {by}")
        out: dict[str, list] = {"claim": [(self.label or {}).get(c, c) for c in names]}
        for value in dict.fromkeys(values):
            cells = {}
            for i, (c, v) in enumerate(zip(self.claim, values, strict=True)):
                if v == value:
                    mark = " ✓" if self.survives[i] else ""
                    cells[c] = f"{self.k[i]}/{self.m[i]}, {sig(self.p_holm[i], 2)}{mark}"
            out[label(value)] = [cells[c] for c in names]
        return out

    def settings_held(self) -> dict[str, tuple[int, int]]:
        """Per claim (by its short label, else its name): in how many settings it holds, and how many there are.

        Returns
        -------
        dict of str to (int, int)
        """
        out: dict[str, tuple[int, int]] = {}
        for c, ok in zip(self.claim, self.survives, strict=True):
            key = (self.label or {}).get(c, c)
            held, n = out.get(key, (0, 0))
            out[key] = (held + int(ok), n + 1)
        return out

    def summary(self) -> dict[str, list]:
        """Per claim: in how many settings it survives, and the range of its placebo and Holm p-values.

        Returns
        -------
        dict of str to list
            ``claim, settings, survives in, p placebo (min–max), p Holm (min–max)``.
        """
        from railride.formatting import sig

        names = list(dict.fromkeys(self.claim))
        out: dict[str, list] = {k: [] for k in ("claim", "settings", "survives in")}
        out["p placebo (min–max)"], out["p Holm (min–max)"] = [], []
        for name in names:
            rows = [i for i, c in enumerate(self.claim) if c == name]
            p = [self.p_placebo[i] for i in rows]
            q = [self.p_holm[i] for i in rows]
            out["claim"].append(name)
            out["settings"].append(len(rows))
            out["survives in"].append(f"{sum(self.survives[i] for i in rows)} of {len(rows)}")
            out["p placebo (min–max)"].append(f"{sig(min(p), 2)}–{sig(max(p), 2)}")
            out["p Holm (min–max)"].append(f"{sig(min(q), 2)}–{sig(max(q), 2)}")
        return out


def match_sensitivity_data(
    vehicle: rr.Vehicle,
    track: str = "low",
    *,
    windows_kmh: ArrayLike | None = (1.0, 2.0, 3.0, 4.0, 5.0),
    prominence_factors: ArrayLike = (1 / 3, 1.0, 3.0),
    scale_ranges: tuple[tuple[float, float], ...] = (evidence.PLACEBO_SCALE_RANGE,),
    exclusions: Sequence[float | None] = (None,),
    speed_ranges_kmh: Sequence[tuple[float, float]] | None = None,
    n_draws: int = 2_000,
    seed: int = 0,
    merge_kmh: float = evidence.MERGE_KMH,
    alpha: float = ALPHA,
) -> MatchSensitivity:
    """The verdicts of :func:`match_claims_data` over every combination of the settings given.

    The windows and prominence thresholds of the claims were chosen after looking
    at the curves; this shows whether the verdicts depend on them. The default grid
    is every window from 1 to 5 km/h (the same for all claims) and each claim's
    threshold divided and multiplied by 3, with the default placebo settings; pass
    ``windows_kmh=None`` (each claim's own window), ``prominence_factors=[1.0]``,
    ``scale_ranges=SENSITIVITY_SCALE_RANGES`` and ``exclusions=SENSITIVITY_EXCLUSIONS``
    to show what the placebo settings do instead, or ``speed_ranges_kmh`` to count
    the minima and test them over part of the speeds only (where the filtering
    velocities crowd less, above 50 km/h say).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    track : {"low", "high"}
        Track quality (eq. 2).
    windows_kmh : array_like or None
        Windows [km/h], each applied to every claim; None: each claim's own.
    prominence_factors : array_like
        Multiples of each claim's prominence threshold, > 0.
    scale_ranges : sequence of (float, float)
        Ranges of the placebo scales.
    exclusions : sequence of float or None
        Excluded bands of ``|ln s|``, each applied to every claim; None: each claim's own (:func:`copy_band`).
    speed_ranges_kmh : sequence of (float, float), optional
        Speed ranges [km/h] within each claim's own (20–250 km/h): only the minima inside one are counted, and
        the placebo test runs over it. None: each claim's own range.
    n_draws : int
        Placebo scales per test (the grid runs many tests: fewer than :func:`match_claims_data`).
    seed : int
        Seed of the placebo scales (the same for every test).
    merge_kmh : float
        Merging distance of coincident minima [km/h].
    alpha : float
        Family-wise level of the verdicts.

    Returns
    -------
    MatchSensitivity
        Rows ordered by scale range, exclusion, prominence factor, speed range, window, claim.

    Raises
    ------
    TypeError
        If ``scale_ranges`` or ``speed_ranges_kmh`` is not a sequence of pairs, or a value has the wrong type.
    ValueError
        If a grid is empty or holds a value outside its domain, a speed range does not lie within a claim's, or
        ``alpha`` is not in (0, 1).
    """
    alpha = _alpha(alpha)
    if isinstance(scale_ranges, (str, bytes)) or not isinstance(scale_ranges, (tuple, list)) or not scale_ranges:
        raise TypeError(f"scale_ranges must be a non-empty sequence of (lower, upper) pairs, got {scale_ranges!r}")
    factors = _grid("prominence_factors", prominence_factors)
    from railride._checks import real_array

    if isinstance(exclusions, (str, bytes)) or not isinstance(exclusions, (tuple, list)) or not exclusions:
        raise TypeError(f"exclusions must be a non-empty sequence of bands (or None), got {exclusions!r}")
    excl = [None if x is None else float(real_array("exclusions", x, "")) for x in exclusions]
    claims = _match_claims(vehicle, track)
    own = [c.sweep for c in claims]
    range_sets = [own] if speed_ranges_kmh is None else [[r] * len(claims) for r in _ranges(speed_ranges_kmh, own)]
    window_sets = [[c.window_kmh for c in claims]]
    if windows_kmh is not None:
        window_sets = [[w] * len(claims) for w in _grid("windows_kmh", windows_kmh)]
    rows: dict[str, list] = {
        name: []
        for name in (
            "claim",
            "window_kmh",
            "prominence_factor",
            "speed_range_kmh",
            "scale_range",
            "exclusion",
            "m",
            "k",
            "p_placebo",
            "p_holm",
        )
    }
    for scale_range in scale_ranges:
        for x in excl:
            for factor in factors:
                found = [c.minima(factor, merge_kmh) for c in claims]
                for ranges, windows in itertools.product(range_sets, window_sets):
                    minima = [m[(m >= lo) & (m <= hi)] for m, (lo, hi) in zip(found, ranges, strict=True)]
                    tests = _test_claims(
                        vehicle, claims, minima, windows, ranges, x, scale_range=scale_range, n_draws=n_draws, seed=seed
                    )
                    p = [t.p_value for t in tests]
                    for c, r, w, t, q in zip(claims, ranges, windows, tests, evidence.holm_adjust(p), strict=True):
                        for name, value in (
                            ("claim", c.name),
                            ("window_kmh", w),
                            ("prominence_factor", factor),
                            ("speed_range_kmh", r),
                            ("scale_range", tuple(t.scale_range)),
                            ("exclusion", t.exclusion),
                            ("m", t.m),
                            ("k", t.k),
                            ("p_placebo", t.p_value),
                            ("p_holm", float(q)),
                        ):
                            rows[name].append(value)
    return MatchSensitivity(
        **rows, alpha=alpha, n_draws=int(n_draws), seed=int(seed), label={c.name: c.label for c in claims}
    )


@dataclass(frozen=True)
class PlaceboDistribution:
    """The placebo distribution of one claim: how often a wrong scale gives each number of matches.

    Attributes
    ----------
    claim : str
        The claim.
    label : str
        The claim, short.
    m, k : int
        Minima, and matches at the true scale.
    count : ndarray of int, shape (m + 1,)
        The possible numbers of matches, 0 to ``m``.
    share : ndarray, shape (m + 1,)
        Share of the placebo scales giving each count (sums to 1).
    p_value : float
        The claim's placebo p-value.
    n_draws : int
        Number of placebo scales.
    window_kmh : float
        Window of a match [km/h].
    """

    claim: str
    label: str
    m: int
    k: int
    count: NDArray[np.int64]
    share: NDArray[np.float64]
    p_value: float
    n_draws: int
    window_kmh: float


def placebo_distribution_data(claims: MatchClaims, claim: int | str = 0) -> PlaceboDistribution:
    """The placebo distribution of one claim of :func:`match_claims_data`, for a figure.

    Parameters
    ----------
    claims : MatchClaims
        From :func:`match_claims_data`.
    claim : int or str
        Position of the claim in ``claims.claim``, or the claim itself.

    Returns
    -------
    PlaceboDistribution

    Raises
    ------
    TypeError
        If ``claims`` is not a MatchClaims or ``claim`` is neither an int nor a str.
    ValueError
        If there is no such claim.
    """
    if not isinstance(claims, MatchClaims):
        raise TypeError(f"claims must be a MatchClaims (from match_claims_data), got {type(claims).__name__}")
    if isinstance(claim, str):
        if claim not in claims.claim:
            raise ValueError(f"no claim {claim!r}; the claims are {claims.claim}")
        i = claims.claim.index(claim)
    elif isinstance(claim, (int, np.integer)) and not isinstance(claim, (bool, np.bool_)):
        if not -len(claims.claim) <= claim < len(claims.claim):
            raise ValueError(f"claim must be a position from 0 to {len(claims.claim) - 1}, got {claim}")
        i = int(claim) % len(claims.claim)
    else:
        raise TypeError(f"claim must be a position (int) or a claim (str), got {type(claim).__name__} {claim!r}")
    t = claims.tests[i]
    counts = np.bincount(t.k_placebo, minlength=t.m + 1)
    return PlaceboDistribution(
        claim=claims.claim[i],
        label=claims.label[i],
        m=t.m,
        k=t.k,
        count=np.arange(t.m + 1),
        share=counts / t.n_draws,
        p_value=t.p_value,
        n_draws=t.n_draws,
        window_kmh=t.window_kmh,
    )


def match_claims(ev: Evidence, windows_kmh: Sequence[float] | None = None) -> MatchClaims:
    """The five match claims of Figs. 10 and 12 for ``ev`` (computed once per set of windows), in the order C bounce,
    B1 pitch, B2 pitch, C bending (Fig. 10), the pooled index (Fig. 12); ``windows_kmh``: one per claim, default
    each its own."""
    windows = None if windows_kmh is None else tuple(float(w) for w in windows_kmh)
    if windows == WINDOWS_KMH:
        windows = None  # the claims' own windows: one computation with the default call
    return ev.compute(match_claims_data, ev.track, windows_kmh=windows)
