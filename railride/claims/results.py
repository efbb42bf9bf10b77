"""The claims of sections 5 and 6 (the results chapter): the carbody response and the comfort index along the speed.

Each claim is judged on the chapter's own inputs (:class:`~railride.claims.Evidence`): its track, and the
free–free bending frequencies it sweeps (``ev.bending_hz`` for Fig. 11, their range in 0.1 Hz steps for Fig. 13),
at the vehicle's resonance frequencies (:meth:`Evidence.frequencies`: the paper's 1.17, 1.53 and 8 Hz for Table 1,
the vehicle's own coupled modes otherwise). The figures' data come from :mod:`railride.results.results` through
:meth:`Evidence.compute`, so the chapter's figures and these verdicts share one computation.

The paper's words are often qualitative ("dominated", "very close", "most", "high speed"). Where it gives no
number, the threshold is ours (``data/claims/thresholds.toml``, each with its reason); each claim function takes it
as the keyword ``threshold``, so that :mod:`railride.claims.readings` can show how a verdict moves with it. Where
the words allow more than one reading (which speed grid a figure was drawn on, which equations count, at every point
or in general), each reading is judged (:attr:`Finding.readings`). Whether the minima "sit at the filtering
velocities" is judged by the placebo tests of :mod:`railride.claims.match`, not by counting near misses.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from railride import formatting
from railride.analysis import band_peak, resonance_bands
from railride.claims.base import FAILS, HOLDS, UNDECIDED, Finding, claim
from railride.claims.filtering import HIGH_SPEED_KMH
from railride.claims.filtering import N_MAX as FIG7_N_MAX
from railride.claims.match import WINDOW_COMFORT_KMH, WINDOW_PSD_KMH, WINDOWS_KMH, match_claims
from railride.comfort import comfort_category, comfort_index
from railride.geometric import filtering_velocities
from railride.paper import UNKNOWNS, printed_value, threshold
from railride.response import POINTS
from railride.results.base import Evidence
from railride.results.results import (
    CURVES_FIG10,
    FIG10_PROMINENCE,
    FIG12_PROMINENCE,
    LOW_SPLIT_KMH,
    SPEEDS_FIG10_KMH,
    Fig10Data,
    Fig11Data,
    Fig12Data,
    Fig13Data,
    bending_frequency_table,
    comfort_minima,
    comfort_spread,
    dominant_bands,
    fig10_data,
    fig11_data,
    fig12_data,
    fig13_data,
    minima_chains,
    psd_scan,
)

SPEED_250_KMH = 250.0
"""The speed at which the paper quotes its comfort indices [km/h]."""

PEAK_PROMINENCE = threshold("psd-peak-prominence").value
CLOSE_SPREAD = threshold("very-close-spread").value
COMPARABLE = threshold("comparable-gap").value
MOVING_RATE = threshold("moving-rate").value

LOW_BAND_KMH = (50.0, 150.0)
"""The speeds of the paper's "most filtering velocities are found between 50 and 150 km/h" [km/h]."""

BELOW_150_KMH = 150.0
"""The speed up to which the paper finds the filtering in the comfort index most visible [km/h]."""

READING_GRIDS_KMH = (1.0, 2.0, 5.0)
"""Speed steps the paper's Fig. 10 may have been computed on (it does not say) [km/h]: 1 and 2 km/h bracket the
spacing of the crowded minima at the bending frequency below 50 km/h (1-3 km/h for Table 1), which a figure shows
apart only on a finer grid; 5 km/h is the step of a coarse sweep of 20-250 km/h."""


# --------------------------------------------------------------------------- the data, shared through the evidence
def _fig10(ev: Evidence, step_kmh: float | None = None) -> Fig10Data:
    if step_kmh is None:
        return ev.compute(fig10_data, track=ev.track)
    lo, hi = float(SPEEDS_FIG10_KMH[0]), float(SPEEDS_FIG10_KMH[-1])
    speeds = tuple(float(x) for x in np.arange(lo, hi + 1e-9, step_kmh))
    return ev.compute(fig10_data, track=ev.track, speeds_kmh=speeds)


def _fig11(ev: Evidence) -> Fig11Data:
    return ev.compute(fig11_data, bending_hz=ev.bending_hz, track=ev.track)


def _fig12(ev: Evidence) -> Fig12Data:
    return ev.compute(fig12_data, track=ev.track)


def _fig13(ev: Evidence) -> Fig13Data:
    return ev.compute(fig13_data, bending_hz=ev.bending_hz_fine, track=ev.track)


def _kmh(x: float) -> str:
    return f"{formatting.fixed(x, 1)} km/h"


def _share(x: float) -> str:
    return formatting.percent(x, 0, signed=False)


def _hz_range(values) -> str:
    return f"{min(values):g}–{max(values):g} Hz"


def _grid_name(step_kmh: float | None) -> str:
    if step_kmh is None:
        step = float(SPEEDS_FIG10_KMH[1] - SPEEDS_FIG10_KMH[0])
        return f"the figure's grid ({formatting.sig(step, 2)} km/h)"
    return f"a {step_kmh:g} km/h grid"


# --------------------------------------------------------------------------- section 5, Fig. 9
@claim("psd-c-bounce-dominant")
def c_bounce_dominant(ev: Evidence) -> Finding:
    """Share of the speeds (20–250 km/h, every 5 km/h) at which the highest PSD peak at C is the bounce peak."""
    b = dominant_bands(ev)[:, 0]
    n = {name: int(np.sum(b == name)) for name in ("bounce", "pitch", "bending", "other")}
    detail = f"bounce at {n['bounce']} of {b.size} speeds; pitch {n['pitch']}, bending {n['bending']}"
    return Finding(n["bounce"] / b.size, f"{detail}, elsewhere {n['other']}")


@claim("psd-bogies-rigid-dominant")
def bogies_rigid_dominant(ev: Evidence) -> Finding:
    """Share of the speeds at which the highest PSD peak above a bogie is the pitch or the bounce peak (the lower of
    B1's and B2's)."""
    b = dominant_bands(ev)
    parts, shares = [], []
    for k in (1, 2):
        rigid, pitch = int(np.isin(b[:, k], ("bounce", "pitch")).sum()), int(np.sum(b[:, k] == "pitch"))
        shares.append(rigid / b.shape[0])
        parts.append(f"{POINTS[k]}: {rigid} of {b.shape[0]} speeds (pitch {pitch})")
    return Finding(min(shares), "; ".join(parts))


def _bending_peaks(ev: Evidence, min_prominence: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The high speeds of the scan, and the bending peak at C, B1, B2 at each (0 where there is none)."""
    scan = psd_scan(ev)
    fast = scan.speed_kmh >= HIGH_SPEED_KMH
    lo, hi = resonance_bands(ev.frequencies())["bending"]
    return scan.speed_kmh[fast], band_peak(scan.f_hz, scan.psd[fast], lo, hi, min_prominence=min_prominence)


def _speeds(values) -> str:
    values = [f"{x:g}" for x in values]
    if not values:
        return "no speed"
    return (", ".join(values[:-1]) + " and " + values[-1]) if len(values) > 1 else values[0]


@claim("bending-peak-everywhere")
def bending_peak_everywhere(ev: Evidence, *, threshold: float = PEAK_PROMINENCE) -> Finding:
    """Share of the high speeds (200–250 km/h) with a bending peak at least ``threshold`` decades prominent in the
    PSD, at the point where it is lowest."""
    speeds, peaks = _bending_peaks(ev, threshold)
    seen = peaks > 0
    lo, hi = resonance_bands(ev.frequencies())["bending"]
    parts = []
    for k, p in enumerate(POINTS):
        text = f"{p} at {int(seen[:, k].sum())}" + (f" of {speeds.size} speeds" if k == 0 else "")
        if not seen[:, k].all():
            text += f" (none at {', '.join(f'{s:g}' for s in speeds[~seen[:, k]])} km/h)"
        parts.append(text)
    top = _fig10(ev).minima("C", "bending").x
    facts = {"gone": _speeds(speeds[~seen[:, 0]]), "top": formatting.fixed(top.max(), 1) if top.size else "none"}
    detail = f"bending band {formatting.sig(lo, 2)}–{formatting.sig(hi, 2)} Hz; " + "; ".join(parts)
    return Finding(float(seen.mean(axis=0).min()), detail, facts=facts)


@claim("bending-weight-centre")
def bending_weight_centre(ev: Evidence) -> Finding:
    """The highest bending peak at C over 200–250 km/h, over the higher of those at B1 and B2."""
    speeds, peaks = _bending_peaks(ev, PEAK_PROMINENCE)
    top = peaks.max(axis=0)
    other = float(top[1:].max())
    ratio = float(top[0]) / other if other > 0 else (1e6 if top[0] > 0 else 0.0)
    detail = ", ".join(f"{p} {formatting.sig(x, 3)}" for p, x in zip(POINTS, top, strict=True))
    return Finding(ratio, f"highest bending peaks {detail} (m/s²)²/(rad/s)", holds=ratio > 1.0)


# --------------------------------------------------------------------------- Fig. 10
@claim("response-not-monotonic")
def response_not_monotonic(ev: Evidence, *, threshold: float = FIG10_PROMINENCE) -> Finding:
    """The fewest minima of any curve of Fig. 10 (the PSD at a resonance frequency against speed)."""
    d = _fig10(ev)
    counts = {d.label(p, m): len(d.minima(p, m, min_prominence=threshold)) for p, m in CURVES_FIG10}
    fewest = min(counts.values())
    detail = "minima: " + "; ".join(f"{k} {n}" for k, n in counts.items())
    return Finding(fewest, detail, holds=fewest >= 1)


def _dense_below(ev: Evidence, f_hz: tuple[float, ...], window_kmh: float) -> float:
    """The speed below which every speed of the sweep lies within the window of a predicted velocity [km/h]."""
    from railride.evidence import velocities_in_range

    lo, hi = float(SPEEDS_FIG10_KMH[0]), float(SPEEDS_FIG10_KMH[-1])
    v = velocities_in_range(ev.vehicle, list(f_hz), (lo, hi), margin_kmh=window_kmh)
    gaps = np.flatnonzero(np.diff(v) > 2 * window_kmh)
    return float(v[gaps[0]] + window_kmh) if gaps.size else hi


def _match(ev: Evidence, i: int, window_kmh: float) -> Finding:
    m = match_claims(ev, [window_kmh if j == i else w for j, w in enumerate(WINDOWS_KMH)])
    pw = m.power[i]
    facts = {
        "k": str(m.k[i]),
        "m": str(m.m[i]),
        "expected": formatting.fixed(m.expected[i], 1),
        "p": formatting.sig(m.p_placebo[i], 2),
        "holm": formatting.sig(m.p_holm[i], 2),
        "compared": "fewer than" if m.k[i] < m.expected[i] else "no more than" if m.k[i] <= m.expected[i] else "above",
        "floor": formatting.fixed(pw.p_floor, 3),
        "dense": formatting.fixed(_dense_below(ev, tuple(_match_frequencies(ev, i)), window_kmh), 0),
    }
    detail = (
        f"{m.k[i]} of {m.m[i]} minima within {formatting.fixed(m.window_kmh[i], 0)} km/h, "
        f"{facts['expected']} expected at placebo scales; placebo p = {facts['p']}, Holm p = {facts['holm']} "
        f"(level {formatting.sig(m.alpha, 2)}, {len(m.claim)} claims); power {formatting.fixed(pw.power, 2)}"
    )
    verdict = m.verdicts[i]
    if verdict == UNDECIDED:
        return Finding(None, detail, undecided=m.reason(i), facts=facts)
    if verdict == FAILS:
        detail += f"; fewer matches than chance (lower-tail p = {formatting.sig(pw.p_lower, 2)})"
    return Finding(None, detail, holds=verdict == HOLDS, facts=facts)


def _match_frequencies(ev: Evidence, i: int) -> list[float]:
    f = ev.frequencies()
    return [f[CURVES_FIG10[i][1]]] if i < 4 else [f["bounce"], f["pitch"], f["bending"]]


@claim("minima-at-c-bounce")
def minima_at_c_bounce(ev: Evidence, *, threshold: float = WINDOW_PSD_KMH) -> Finding:
    """Whether the minima of the PSD at C at the bounce frequency sit at its filtering velocities (placebo test)."""
    return _match(ev, 0, threshold)


@claim("minima-at-b1-pitch")
def minima_at_b1_pitch(ev: Evidence, *, threshold: float = WINDOW_PSD_KMH) -> Finding:
    """Whether the minima of the PSD at B1 at the pitch frequency sit at its filtering velocities (placebo test)."""
    return _match(ev, 1, threshold)


@claim("minima-at-b2-pitch")
def minima_at_b2_pitch(ev: Evidence, *, threshold: float = WINDOW_PSD_KMH) -> Finding:
    """Whether the minima of the PSD at B2 at the pitch frequency sit at its filtering velocities (placebo test)."""
    return _match(ev, 2, threshold)


@claim("minima-at-c-bending")
def minima_at_c_bending(ev: Evidence, *, threshold: float = WINDOW_PSD_KMH) -> Finding:
    """Whether the minima of the PSD at C at the bending frequency sit at its filtering velocities (placebo test)."""
    return _match(ev, 3, threshold)


@claim("minima-at-comfort")
def minima_at_comfort(ev: Evidence, *, threshold: float = WINDOW_COMFORT_KMH) -> Finding:
    """Whether the minima of N_MVZ (C, B1, B2 pooled) sit at the filtering velocities of the three resonance
    frequencies (placebo test)."""
    return _match(ev, 4, threshold)


def _bending_minima(ev: Evidence, min_prominence: float, step_kmh: float | None = None) -> NDArray[np.float64]:
    return _fig10(ev, step_kmh).minima("C", "bending", min_prominence=min_prominence).x


def _top_minimum(ev: Evidence, min_prominence: float, step_kmh: float | None = None) -> Finding:
    x = _bending_minima(ev, min_prominence, step_kmh)
    if x.size == 0:
        return Finding(float(_fig10(ev).speed_kmh[0]), "no minimum: the value is the lowest speed of the sweep")
    return Finding(float(x.max()), f"the highest of {x.size} minima at least {min_prominence:g} decades deep")


@claim("bending-filtering-to-200")
def bending_filtering_to_200(ev: Evidence, *, threshold: float = FIG10_PROMINENCE) -> Finding:
    """The highest minimum of the PSD at C at the bending frequency (Fig. 10c) [km/h], on the figure's grid and on
    the grids of :data:`READING_GRIDS_KMH` (readings)."""
    found = _top_minimum(ev, threshold)
    others = tuple((_grid_name(h), _top_minimum(ev, threshold, h)) for h in READING_GRIDS_KMH)
    tops = [found.value] + [f.value for _, f in others]
    deepest = max(_depths_tried())
    deep = _bending_minima(ev, deepest)
    fams = filtering_velocities(ev.vehicle, ev.frequencies()["bending"], FIG7_N_MAX)
    named = sorted(
        (float(v), f"eq. ({f.equation}), n = {int(n)}, {formatting.fixed(v, 1)} km/h")
        for f in fams
        for n, v in zip(f.n, f.speed_kmh, strict=True)
    )
    below = [t for v, t in named if v <= found.value]
    above = [t for v, t in named if v > found.value]
    facts = {
        "top": formatting.fixed(found.value, 1),
        "grids": f"{formatting.fixed(min(tops), 1)}–{formatting.fixed(max(tops), 1)} km/h",
        "below": below[-1] if below else "none",
        "above": above[0] if above else "none",
        "deep": formatting.fixed(deep.max(), 1) if deep.size else "none",
        "deep_depth": f"{deepest:g} decade{'' if deepest == 1 else 's'}",
    }
    return Finding(found.value, found.detail, reading=_grid_name(None), readings=others, facts=facts)


def _depths_tried() -> tuple[float, ...]:
    return threshold("psd-minimum-depth").tried


def _in_band(x: NDArray[np.float64]) -> tuple[int, int, str]:
    lo, hi = LOW_BAND_KMH
    inside, below = int(np.sum((x >= lo) & (x <= hi))), int(np.sum(x < lo))
    return inside, below, f"{below} below {lo:g} km/h, {inside} at {lo:g}–{hi:g}, {int(np.sum(x > hi))} above"


def _band_share(x: NDArray[np.float64], what: str) -> Finding:
    inside, _, text = _in_band(x)
    return Finding(inside / x.size if x.size else 0.0, f"{x.size} {what}: {text}")


@claim("bending-minima-50-150")
def bending_minima_50_150(ev: Evidence, *, threshold: float = FIG10_PROMINENCE) -> Finding:
    """Share of the minima of the PSD at C at the bending frequency (Fig. 10c) that lie at 50–150 km/h, on the
    figure's grid and on the grids of :data:`READING_GRIDS_KMH` (readings)."""
    x = _bending_minima(ev, threshold)
    found = _band_share(x, "minima")
    others = tuple((_grid_name(h), _band_share(_bending_minima(ev, threshold, h), "minima")) for h in READING_GRIDS_KMH)
    inside, below, _ = _in_band(x)
    low = np.diff(x[x < LOW_BAND_KMH[0]])
    facts = {
        "inside": str(inside),
        "below": str(below),
        "m": str(x.size),
        "spacing": f"{formatting.fixed(low.min(), 1)}–{formatting.fixed(low.max(), 1)}" if low.size else "—",
        "shares": "; ".join(f"{name}: {_share(f.value)}" for name, f in others),
    }
    return Finding(found.value, found.detail, reading=_grid_name(None), readings=others, facts=facts)


def _velocities(ev: Evidence, equations: tuple[int, ...], n_max: int | None) -> NDArray[np.float64]:
    """The filtering velocities of ``equations`` at the bending frequency from the sweep's lowest speed to 200 km/h
    (``n <= n_max``, or every ``n`` that reaches into that range)."""
    from railride.geometric import n_max_below

    lo, f = float(_fig10(ev).speed_kmh[0]), ev.frequencies()["bending"]
    n = n_max if n_max is not None else n_max_below(ev.vehicle, f, lo, at_least=FIG7_N_MAX)
    v = np.concatenate([fam.speed_kmh for fam in filtering_velocities(ev.vehicle, f, n) if fam.equation in equations])
    return v[(v >= lo) & (v <= HIGH_SPEED_KMH)]


@claim("bending-velocities-50-150")
def bending_velocities_50_150(ev: Evidence) -> Finding:
    """Share of the filtering velocities at the bending frequency within the sweep up to 200 km/h that lie at
    50–150 km/h: eqs. (28)–(31) with ``n <= 15`` (Figs. 7–8), and as readings eqs. (30)–(31) alone (the carbody
    wheelbase) and every ``n`` down to the lowest speed."""
    lo = float(_fig10(ev).speed_kmh[0])
    span = f"{lo:g}–{HIGH_SPEED_KMH:g} km/h"
    cases = {
        f"eqs. (28)-(31), n <= {FIG7_N_MAX}": ((28, 29, 30, 31), FIG7_N_MAX),
        f"eqs. (30)-(31), n <= {FIG7_N_MAX}": ((30, 31), FIG7_N_MAX),
        "eqs. (28)-(31), every n": ((28, 29, 30, 31), None),
        "eqs. (30)-(31), every n": ((30, 31), None),
    }
    v = {name: _velocities(ev, eqs, n) for name, (eqs, n) in cases.items()}
    found = {name: _band_share(x, f"velocities at {span}") for name, x in v.items()}
    (first, main), *rest = found.items()
    counts = {name: _in_band(x) for name, x in v.items()}
    sizes = {name: x.size for name, x in v.items()}
    keys = list(cases)
    facts = {
        "inside": str(counts[keys[0]][0]),
        "below": str(counts[keys[0]][1]),
        "n": str(sizes[keys[0]]),
        "span": span,
        "inside30": str(counts[keys[1]][0]),
        "n30": str(sizes[keys[1]]),
        "inside_all": str(counts[keys[2]][0]),
        "n_all": str(sizes[keys[2]]),
    }
    return Finding(main.value, main.detail, reading=first, readings=tuple(rest), facts=facts)


# --------------------------------------------------------------------------- Fig. 11
@claim("stiffer-range-expands")
def stiffer_range_expands(ev: Evidence, *, threshold: float = FIG10_PROMINENCE) -> Finding:
    """The highest minimum of the PSD at C at ``f_c`` (Fig. 11b) at the highest free–free bending frequency over
    that at the lowest; holds if it rises from each bending frequency to the next. Where it falls because the
    highest minimum at the lower ``f_c``, moved in proportion to ``f_c``, would leave the sweep, that step cannot
    be compared (not shown)."""
    d = _fig11(ev)
    t = bending_frequency_table(d, min_prominence=threshold)
    top = np.nan_to_num(np.asarray(t["top_minimum_kmh"]), nan=0.0)
    fc = np.asarray(t["bending_hz"])
    shown = ", ".join(formatting.fixed(x, 1) if x > 0 else "none" for x in top)
    detail = f"highest minimum {shown} km/h at {', '.join(f'{x:g}' for x in fc)} Hz (free–free)"
    ratio = float(top[-1] / top[0]) if top[0] > 0 else 0.0
    end = float(d.speed_kmh[-1])
    falls = [i for i in range(fc.size - 1) if not top[i + 1] > top[i]]
    left = [i for i in falls if top[i] > 0 and top[i] * fc[i + 1] / fc[i] > end]
    if falls and len(left) == len(falls):
        steps = ", ".join(f"{fc[i]:g} → {fc[i + 1]:g} Hz" for i in left)
        why = f"the highest minimum moves past the end of the sweep ({end:g} km/h) at {steps}: those steps compare "
        return Finding(ratio, detail, undecided=why + "different minima")
    return Finding(ratio, detail, holds=not falls and top[0] > 0)


@claim("stiffer-bending-reduced")
def stiffer_bending_reduced(ev: Evidence) -> Finding:
    """The largest PSD at C at ``f_c`` (20–250 km/h) at the highest free–free bending frequency over that at the
    lowest; holds if it falls from each bending frequency to the next."""
    t = bending_frequency_table(_fig11(ev))
    peak = np.asarray(t["max_psd_at_fc"])
    detail = ", ".join(formatting.sig(x, 2) for x in peak) + " (m/s²)²/(rad/s)"
    detail += f" at {', '.join(f'{x:g}' for x in t['bending_hz'])} Hz (free–free)"
    return Finding(float(peak[-1] / peak[0]), f"largest PSD {detail}", holds=bool(np.all(np.diff(peak) < 0)))


# --------------------------------------------------------------------------- Fig. 12
@claim("comfort-rises")
def comfort_rises(ev: Evidence) -> Finding:
    """Share of the 1 km/h steps of Fig. 12 over which N_MVZ rises, at the point where it is lowest."""
    d = _fig12(ev)
    share = np.mean(np.diff(d.n_mv, axis=1) > 0, axis=1)
    rise = ", ".join(f"x{formatting.sig(x, 2)}" for x in d.n_mv[:, -1] / d.n_mv[:, 0])
    detail = f"rising over {_share(share[0])} of the steps at C, {_share(share[1])} at B1, {_share(share[2])} at B2"
    return Finding(float(share.min()), f"{detail}; from {d.speed_kmh[0]:g} to {d.speed_kmh[-1]:g} km/h {rise}")


def _comfort_minima(ev: Evidence, min_prominence: float = FIG12_PROMINENCE) -> dict[str, list]:
    freq = ev.frequencies()
    fams = [f for m in ("bounce", "pitch", "bending") for f in filtering_velocities(ev.vehicle, freq[m], FIG7_N_MAX)]
    return comfort_minima(_fig12(ev), fams, min_prominence=min_prominence)


def _per_point(rows: dict[str, list]) -> dict[str, list[float]]:
    return {p: [d for c, d in zip(rows["curve"], rows["depth"], strict=True) if c == p] for p in POINTS}


@claim("comfort-minima-exist")
def comfort_minima_exist(ev: Evidence, *, threshold: float = FIG12_PROMINENCE) -> Finding:
    """The fewest local minima of N_MVZ against speed at any of C, B1, B2 (Fig. 12), at least ``threshold`` deep;
    the reading "in general" asks for one at some point."""
    depth = _per_point(_comfort_minima(ev, threshold))
    dips = _per_point(_comfort_minima(ev, 0.0))
    counts = [len(depth[p]) for p in POINTS]
    parts = [
        f"{p} {n}" + (f" (deepest {formatting.fixed(max(depth[p]), 3)})" if n else "")
        for p, n in zip(POINTS, counts, strict=True)
    ]
    detail = f"minima at least {threshold:g} deep at " + ", ".join(parts)
    without = [p for p, n in zip(POINTS, counts, strict=True) if n == 0]
    facts = {
        "without": " and ".join(without) or "none of the points",
        "dip": " and ".join(f"{formatting.fixed(max(dips[p], default=0.0), 3)} at {p}" for p in without) or "—",
    }
    general = Finding(max(counts), detail, holds=max(counts) >= 1)
    return Finding(
        min(counts),
        detail,
        holds=min(counts) >= 1,
        reading="at every point",
        readings=(("at one point at least", general),),
        facts=facts,
    )


@claim("comfort-minima-below-150")
def comfort_minima_below_150(ev: Evidence, *, threshold: float = FIG12_PROMINENCE) -> Finding:
    """Share of the summed depth of the minima of N_MVZ (C, B1, B2) at least ``threshold`` deep found at or below
    150 km/h."""
    rows = _comfort_minima(ev, threshold)
    x, depth = np.asarray(rows["minimum_kmh"]), np.asarray(rows["depth"])
    low, high = float(depth[x <= BELOW_150_KMH].sum()), float(depth[x > BELOW_150_KMH].sum())
    detail = f"summed depth {formatting.fixed(low, 3)} at or below {BELOW_150_KMH:g} km/h, "
    detail += f"{formatting.fixed(high, 3)} above ({x.size} minima)"
    return Finding(low / (low + high) if low + high > 0 else 0.0, detail)


@claim("comfort-close-below-80")
def comfort_close_below_80(ev: Evidence, *, threshold: float = CLOSE_SPREAD) -> Finding:
    """The largest difference between the indices at C, B1 and B2 up to 80 km/h [units of N_MVZ]; holds if it is at
    most ``threshold`` and less than half the largest difference above 80 km/h."""
    s = comfort_spread(_fig12(ev))
    detail = (
        f"largest at {s.low_at_kmh:g} km/h, relative to the mean up to {_share(s.relative_low)} (at "
        f"{s.relative_low_at_kmh:g} km/h); above {LOW_SPLIT_KMH:g} km/h up to {formatting.fixed(s.high, 3)} "
        f"(at {s.high_at_kmh:g} km/h)"
    )
    facts = {"relative": _share(s.relative_low), "at": f"{s.relative_low_at_kmh:g}"}
    return Finding(s.low, detail, holds=s.low <= threshold and s.low < 0.5 * s.high, facts=facts)


@claim("comfort-bogies-highest")
def comfort_bogies_highest(ev: Evidence) -> Finding:
    """Share of the speeds above 80 km/h at which the highest of the three indices is at B1 or B2."""
    s = comfort_spread(_fig12(ev))
    n = s.n_high
    return Finding(
        s.bogie_top_share, f"at {int(round(s.bogie_top_share * n))} of {n} speeds above {LOW_SPLIT_KMH:g} km/h"
    )


def _gap(d: Fig12Data, speed: float) -> float:
    i = int(np.argmin(np.abs(d.speed_kmh - speed)))
    return float(d.n_mv[0, i] / d.n_mv[1:, i].mean() - 1.0)


@claim("comfort-centre-comparable")
def comfort_centre_comparable(ev: Evidence, *, threshold: float = COMPARABLE) -> Finding:
    """How far the index at C is from the mean of B1 and B2 at the highest speed of Fig. 12 (a fraction); holds if
    it is within ``threshold`` there and closer than at 150 km/h (it *becomes* comparable)."""
    d = _fig12(ev)
    top, mid = _gap(d, float(d.speed_kmh[-1])), _gap(d, BELOW_150_KMH)
    detail = f"C {formatting.percent(top, 1)} from the mean of B1 and B2 at {d.speed_kmh[-1]:g} km/h, "
    detail += f"{formatting.percent(mid, 1)} at {BELOW_150_KMH:g} km/h"
    return Finding(abs(top), detail, holds=abs(top) <= threshold and abs(top) < abs(mid))


def _n_mv_250(ev: Evidence, point: str) -> Finding:
    ci = ev.compute(comfort_index, SPEED_250_KMH, ev.track)
    value = float(getattr(ci, point))
    facts = {
        "b2_over_b1": formatting.percent(ci.B2 / ci.B1 - 1.0, 0, signed=False),
        "paper_b2_over_b1": formatting.percent(
            printed_value("n-mv-b2-250") / printed_value("n-mv-b1-250") - 1.0, 0, signed=False
        ),
    }
    if ev.paper_vehicle:  # ours over that range: the note's spread (evaluate)
        lo, hi = UNKNOWNS["bending_damping_ratio"]
        facts["damping"] = f"{formatting.sig(100 * lo, 2)}–{formatting.percent(hi, 0, signed=False)}"
    return Finding(value, comfort_category(value), facts=facts)


@claim("n-mv-c-250")
def n_mv_c_250(ev: Evidence) -> Finding:
    """N_MVZ at the carbody centre C at 250 km/h (eq. 26)."""
    return _n_mv_250(ev, "C")


@claim("n-mv-b1-250")
def n_mv_b1_250(ev: Evidence) -> Finding:
    """N_MVZ above the front bogie, B1, at 250 km/h (eq. 27)."""
    return _n_mv_250(ev, "B1")


@claim("n-mv-b2-250")
def n_mv_b2_250(ev: Evidence) -> Finding:
    """N_MVZ above the rear bogie, B2, at 250 km/h (eq. 27)."""
    return _n_mv_250(ev, "B2")


@claim("ranking-250")
def ranking_250(ev: Evidence) -> Finding:
    """Whether the three indices at 250 km/h rank as the paper's do, C > B2 > B1."""
    ci = ev.compute(comfort_index, SPEED_250_KMH, ev.track)
    order = sorted(POINTS, key=lambda p: -getattr(ci, p))
    dev = {p: formatting.percent(getattr(ci, p) / printed_value(f"n-mv-{p.lower()}-250") - 1.0, 1) for p in POINTS}
    facts = {"order": " > ".join(order), **{f"{p.lower()}_dev": x for p, x in dev.items()}}
    return Finding(None, "ours " + " > ".join(order), holds=order == ["C", "B2", "B1"], facts=facts)


# --------------------------------------------------------------------------- Fig. 13
def _changes(ev: Evidence) -> tuple[Fig13Data, NDArray[np.float64]]:
    d = _fig13(ev)
    return d, np.array([np.ptp(d.cut(s), axis=0) for s in d.cut_speeds_kmh])  # (cut speed, point)


@claim("bending-changes-comfort")
def bending_changes_comfort(ev: Evidence, *, threshold: float = FIG12_PROMINENCE) -> Finding:
    """The smallest change of N_MVZ over the free–free bending frequencies of Fig. 13, over the points and the four
    speeds of the figure [units of N_MVZ]; holds if it is at least ``threshold``."""
    d, change = _changes(ev)
    j, k = np.unravel_index(int(np.argmin(change)), change.shape)
    detail = f"over {_hz_range(d.bending_hz)}; smallest at {POINTS[k]}, {d.cut_speeds_kmh[j]:g} km/h"
    return Finding(float(change.min()), detail, holds=float(change.min()) >= threshold)


@claim("bending-change-at-c")
def bending_change_at_c(ev: Evidence) -> Finding:
    """The change of N_MVZ at C over the bending frequencies at the highest speed of Fig. 13, over the largest change
    at any other point or speed."""
    d, change = _changes(ev)
    top = float(change[-1, 0])
    rest = np.delete(change.ravel(), change.shape[1] * (change.shape[0] - 1))
    detail = f"over {_hz_range(d.bending_hz)}: {formatting.fixed(top, 3)} at C, {d.cut_speeds_kmh[-1]:g} km/h; "
    detail += f"the next largest {formatting.fixed(rest.max(), 3)}"
    return Finding(top / float(rest.max()), detail, holds=top > float(rest.max()))


@claim("comfort-minima-move")
def comfort_minima_move(ev: Evidence, *, threshold: float = MOVING_RATE) -> Finding:
    """Share of the minima of N_MVZ followed over at least 1 Hz of bending frequency whose speed rises with it at a
    rate ``d ln V / d ln f_c`` above ``threshold``."""
    d = _fig13(ev)
    chains = minima_chains(d)
    rates = np.array([c.rate for p in POINTS for c in chains[p]])
    moving = int(np.sum(rates > threshold))
    detail = f"{moving} of {rates.size} minima followed over 1 Hz or more of {_hz_range(d.bending_hz)}"
    return Finding(moving / rates.size if rates.size else 0.0, detail)


# --------------------------------------------------------------------------- section 6
@claim("comfort-mainly-below-150")
def comfort_mainly_below_150(ev: Evidence) -> Finding:
    """Share of the minima of N_MVZ (C, B1, B2 together, each counted, Fig. 12) found at or below 150 km/h."""
    x = np.asarray(_comfort_minima(ev)["minimum_kmh"])
    below = int(np.sum(x <= BELOW_150_KMH))
    return Finding(below / x.size if x.size else 0.0, f"{below} of {x.size} minima")


@claim("filtering-visible-at-centre")
def filtering_visible_at_centre(ev: Evidence) -> Finding:
    """The deepest minimum of N_MVZ at C over the deepest at B1 and B2 (Fig. 12)."""
    deepest = {p: max(d, default=0.0) for p, d in _per_point(_comfort_minima(ev)).items()}
    dips = {p: max(d, default=0.0) for p, d in _per_point(_comfort_minima(ev, 0.0)).items()}
    other = max(deepest["B1"], deepest["B2"])
    detail = ", ".join(f"{p} {formatting.fixed(x, 3) if x > 0 else 'none'}" for p, x in deepest.items())
    ratio = min(deepest["C"] / other, 1e6) if other > 0 else (1e6 if deepest["C"] > 0 else 0.0)
    facts = {p: formatting.fixed(deepest[p], 3) for p in POINTS} | {f"{p}_dip": formatting.fixed(dips[p], 3)
                                                                     for p in POINTS}  # fmt: skip
    return Finding(ratio, f"deepest minima {detail}", holds=deepest["C"] > other, facts=facts)
