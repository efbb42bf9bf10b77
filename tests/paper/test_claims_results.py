"""The claims of sections 5 and 6, each function checked against a source of its own.

``tests/paper/test_claims.py`` checks every claim's verdict for Table 1 against the recorded one. Here each claim
function of :mod:`railride.claims.results` is checked against an independent computation of the same thing: the response
solved here with the library's primitives (``point_transfer``/``acceleration_psd``, ``comfort_index`` of the
vehicle itself) and read by hand, a closed form (the filtering velocities, written out), a limit case of its
threshold, or a synthetic input whose answer is known.
"""

from __future__ import annotations

import inspect
from dataclasses import FrozenInstanceError

import numpy as np
import pytest
from scipy.signal import find_peaks

import railride as rr
from railride import claims, evidence
from railride.analysis import MinimaChain, local_minima
from railride.claims import Evidence, match, readings
from railride.claims import results as cr
from railride.results import results as rres

V = rr.PAPER_VEHICLE
KMH = 3.6
F = {"bounce": 1.17, "pitch": 1.53, "bending": 8.0}  # the paper's frequencies, at which Table 1 is judged
SCAN = np.arange(20.0, 250.01, 5.0)
SPEEDS = np.arange(20.0, 250.01, 1.0)
PAST = np.arange(20.0, 300.01, 1.0)  # the sweep continued past 250 km/h, where a minimum's depth is measured
DEPTH = rr.paper.threshold("psd-minimum-depth").value  # decades of the PSD
RESOLUTION = rr.paper.threshold("comfort-resolution").value  # units of N_MVZ
WINDOW_PSD = rr.paper.threshold("match-window-psd").value  # km/h
WINDOW_N_MV = rr.paper.threshold("match-window-comfort").value  # km/h


@pytest.fixture(scope="module")
def ev():
    return Evidence(V)


@pytest.fixture(scope="module")
def finding(ev):
    return lambda claim_id, **kw: claims.claim_function(claim_id)(ev, **kw)


@pytest.fixture(scope="module")
def scan_psd():
    """PSD at C, B1, B2 every 5 km/h, solved here: (speed, point, frequency)."""
    f = np.linspace(0.2, 20.0, 1981)
    return f, rr.acceleration_psd(rr.point_transfer(V, f), SCAN)


@pytest.fixture(scope="module")
def n_mv():
    """N_MVZ at C, B1, B2 from 20 to 300 km/h, from the comfort index of the vehicle itself: (point, speed)."""
    ci = rr.comfort_index(V, PAST)
    return np.stack([ci.C, ci.B1, ci.B2])


def _comfort_minima(n_mv, depth=RESOLUTION):
    """The minima up to 250 km/h, their depth read on the index to 300 km/h."""
    out = []
    for y in n_mv:
        m = local_minima(PAST, y, min_prominence=depth, log=False)
        keep = m.x <= 250.0
        out.append(type(m)(m.x[keep], m.index[keep], m.value[keep], m.prominence[keep]))
    return out


def _psd_minima(f_hz, point=0, vehicle=V, depth=DEPTH, step=0.02):
    """Minima of the PSD at one point at one frequency against speed up to 250 km/h, solved here to 300 km/h."""
    speeds = np.arange(20.0, 300.0 + 1e-9, step)
    psd = rr.acceleration_psd(rr.point_transfer(vehicle, [f_hz]), speeds)[:, point, 0]
    x = local_minima(speeds, psd, min_prominence=depth).x
    return x[x <= 250.0 + 1e-9]


def _closed_form_velocities(f_hz, n_max=30):
    """Eqs. (28)-(31) written out [km/h]."""
    out = []
    for a in (V.a_b, V.a_c):
        out += [4 * a * f_hz / (2 * n + 1) * KMH for n in range(n_max + 1)]
        out += [2 * a * f_hz / n * KMH for n in range(1, n_max + 1)]
    return np.array(out)


# --------------------------------------------------------------------------- Fig. 9
def test_the_bounce_peak_dominates_the_centre_at_the_share_of_speeds_counted_by_hand(finding, scan_psd):
    f, psd = scan_psd
    top = f[np.argmax(psd[:, 0], axis=-1)]
    share = np.mean((top >= 2 * 1.17 - 1.35) & (top < 1.35))  # the bounce band, 0.99-1.35 Hz
    assert finding("psd-c-bounce-dominant").value == pytest.approx(share)
    assert share > 0.5


def test_pitch_or_bounce_dominate_above_both_bogies_at_the_share_counted_by_hand(finding, scan_psd):
    f, psd = scan_psd
    top = f[np.argmax(psd[:, 1:], axis=-1)]
    rigid = (top >= 0.99) & (top < 1.71)  # the bounce and pitch bands together
    assert finding("psd-bogies-rigid-dominant").value == pytest.approx(rigid.mean(axis=0).min())


def test_a_bending_peak_is_found_where_the_spectrum_has_a_prominent_local_maximum_near_8_hz(finding, scan_psd):
    f, psd = scan_psd
    fast = SCAN >= 200.0
    seen = np.zeros((fast.sum(), 3), dtype=bool)
    for i, j in enumerate(np.flatnonzero(fast)):
        for k in range(3):
            peaks, props = find_peaks(np.log10(psd[j, k]), prominence=0.3)
            seen[i, k] = np.any((f[peaks] > 6.5) & (f[peaks] < 9.5))
    assert finding("bending-peak-everywhere").value == pytest.approx(seen.mean(axis=0).min())
    # a threshold no peak reaches leaves none; the limit 0 keeps every local maximum
    assert finding("bending-peak-everywhere", threshold=50.0).value == 0.0
    assert finding("bending-peak-everywhere", threshold=0.0).value >= seen.mean(axis=0).min()


def test_the_bending_weight_at_the_centre_is_the_ratio_of_the_bending_peaks_and_follows_the_mode_shape(
    finding, scan_psd
):
    f, psd = scan_psd
    band = (f > 6.5) & (f < 9.5)
    top = psd[SCAN >= 200.0][:, :, band].max(axis=(0, 2))  # here the highest value in the band is the peak
    got = finding("bending-weight-centre")
    assert got.value == pytest.approx(top[0] / top[1:].max(), rel=1e-6)
    x_c, x_b = np.abs(rr.mode_shape(V, [V.carbody_length / 2, V.support_positions[0]]))
    assert got.holds and x_c > x_b  # the bending shape (eq. 8) is larger at the centre than at the supports


# --------------------------------------------------------------------------- Fig. 10
def test_the_bounce_curve_at_c_has_a_minimum_at_each_eq28_and_eq30_velocity_inside_the_sweep(finding):
    # at 1.17 Hz C responds alike to all four wheelsets: its input vanishes at 4 a f / (2n + 1), a = a_c or a_b
    expected = [4 * a * 1.17 / (2 * n + 1) * KMH for a in (V.a_c, V.a_b) for n in range(20)]
    inside = sorted(v for v in expected if 20.0 < v < 250.0)
    got = finding("response-not-monotonic")
    assert f"C, 1.17 Hz {len(inside)};" in got.detail and got.holds
    assert not finding("response-not-monotonic", threshold=100.0).holds  # no minimum is 100 decades deep


def _hand_count(minima, f_hz, window):
    pred = _closed_form_velocities(f_hz)
    return sum(np.min(np.abs(pred - x)) <= window for x in minima)


@pytest.mark.parametrize(("claim_id", "i", "point", "mode"), [
    ("minima-at-c-bounce", 0, "C", "bounce"),
    ("minima-at-b1-pitch", 1, "B1", "pitch"),
    ("minima-at-b2-pitch", 2, "B2", "pitch"),
    ("minima-at-c-bending", 3, "C", "bending"),
])  # fmt: skip
def test_each_fig10_match_claim_counts_its_minima_by_hand_and_holds_iff_holm_p_is_at_most_005(
    ev, finding, claim_id, i, point, mode
):
    x = _psd_minima(F[mode], rr.POINTS.index(point))
    k = _hand_count(x, F[mode], WINDOW_PSD)
    got = finding(claim_id)
    assert got.detail.startswith(f"{k} of {x.size} minima within {WINDOW_PSD:g} km/h")
    m = match.match_claims(ev)
    p_holm = evidence.holm_adjust(m.p_placebo)
    assert (got.holds is True) == (p_holm[i] <= 0.05)  # otherwise not shown, or fewer matches than chance
    assert f"power {m.power[i].power:.2f}" in got.detail  # every match claim reports the power of its test


def test_each_match_claim_leaves_out_exactly_the_placebo_scales_that_move_no_prediction_by_more_than_its_window(ev):
    m = match.match_claims(ev)
    for i, f_hz in enumerate([[1.17], [1.53], [1.53], [8.0], [1.17, 1.53, 8.0]]):
        v = np.concatenate([_closed_form_velocities(f, n_max=60) for f in f_hz])
        top = v[(v >= 20.0) & (v <= 250.0)].max()
        assert m.exclusion[i] == pytest.approx(m.window_kmh[i] / top)
        assert m.tests[i].exclusion == m.exclusion[i] and np.all(np.abs(np.log(m.tests[i].scales)) > m.exclusion[i])
    assert m.exclusion[0] == pytest.approx(WINDOW_PSD / (4 * V.a_c * 1.17 * KMH))  # eq. (30), n = 0, 160 km/h


def test_a_match_claim_judged_at_another_window_recomputes_that_claim_alone(ev, finding):
    wide = finding("minima-at-c-bending", threshold=2 * WINDOW_PSD)
    x = _psd_minima(8.0)
    assert wide.detail.startswith(f"{_hand_count(x, 8.0, 2 * WINDOW_PSD)} of {x.size} minima within")
    m = match.match_claims(ev, [WINDOW_PSD, WINDOW_PSD, WINDOW_PSD, 2 * WINDOW_PSD, WINDOW_N_MV])
    assert m.window_kmh[3] == 2 * WINDOW_PSD and m.k[0] == match.match_claims(ev).k[0]


def test_the_pooled_comfort_claim_merges_coincident_minima_before_counting(finding, n_mv):
    merged = evidence.merge_coincident([m.x for m in _comfort_minima(n_mv)], 3.0)
    k = sum(min(np.min(np.abs(_closed_form_velocities(f) - x)) for f in F.values()) <= WINDOW_N_MV for x in merged)
    got = finding("minima-at-comfort")
    assert got.detail.startswith(f"{k} of {merged.size} minima within {WINDOW_N_MV:g} km/h")
    assert merged.size < sum(len(m) for m in _comfort_minima(n_mv))  # C, B1, B2 share some of their minima


def test_the_highest_bending_minimum_is_where_the_psd_at_c_at_8_hz_is_lowest_near_200_kmh(finding):
    speeds = np.arange(190.0, 215.0, 0.001)  # a grid of its own, 20 times finer than Fig. 10's
    psd = rr.acceleration_psd(rr.point_transfer(V, [8.0]), speeds)[:, 0, 0]
    assert finding("bending-filtering-to-200").value == pytest.approx(speeds[np.argmin(psd)], abs=0.01)


def test_the_share_of_bending_minima_at_50_to_150_kmh_is_their_hand_count_on_each_grid_read(finding):
    got = finding("bending-minima-50-150")
    x = _psd_minima(8.0)
    assert got.value == pytest.approx(np.mean((x >= 50) & (x <= 150)))
    assert [name for name, _ in got.readings] == [f"a {h:g} km/h grid" for h in cr.READING_GRIDS_KMH]
    for h, (_, reading) in zip(cr.READING_GRIDS_KMH, got.readings, strict=True):
        y = _psd_minima(8.0, step=h)  # the same curve sampled on the coarser grid
        assert reading.value == pytest.approx(np.mean((y >= 50) & (y <= 150)))
    (v,) = claims.evaluate(ids=["bending-minima-50-150"])
    statuses = {s for _, s in v.readings}
    assert v.status == claims.DEPENDS and statuses == {claims.HOLDS, claims.FAILS}  # a coarse grid misses minima


def test_the_highest_bending_minimum_does_not_depend_on_the_grid_it_is_read_on(finding):
    got = finding("bending-filtering-to-200")
    assert {round(r.value, 0) for _, r in got.readings} == {round(got.value, 0)}
    (v,) = claims.evaluate(ids=["bending-filtering-to-200"])
    assert {s for _, s in v.readings} == {claims.FAILS} and "the grid does not decide" in v.note


def test_the_share_of_predicted_bending_velocities_at_50_to_150_kmh_is_counted_from_the_closed_forms(finding):
    def share(equations, n_max):
        family = {28: (V.a_b, 4), 29: (V.a_b, 2), 30: (V.a_c, 4), 31: (V.a_c, 2)}
        v = []
        for eq in equations:
            a, c = family[eq]
            n = np.arange(n_max + 1) if c == 4 else np.arange(1, n_max + 1)
            v += list(c * a * 8.0 / (2 * n + 1 if c == 4 else n) * KMH)
        v = np.array(v)
        v = v[(v >= 20.0) & (v <= 200.0)]
        return np.mean((v >= 50) & (v <= 150))

    got = finding("bending-velocities-50-150")
    assert got.value == pytest.approx(share((28, 29, 30, 31), 15))
    readings = dict(got.readings)
    assert readings["eqs. (30)-(31), n <= 15"].value == pytest.approx(share((30, 31), 15))
    assert readings["eqs. (28)-(31), every n"].value == pytest.approx(share((28, 29, 30, 31), 200))
    (v,) = claims.evaluate(ids=["bending-velocities-50-150"])
    assert v.status == claims.DEPENDS  # the carbody wheelbase's velocities alone put a majority at 50-150 km/h


# --------------------------------------------------------------------------- Fig. 11
@pytest.fixture(scope="module")
def at_fc():
    """The PSD at C at f_c against speed for the stiffened vehicles, solved here to 300 km/h: f_c -> (speeds, psd)."""
    speeds = np.arange(20.0, 300.001, 0.02)
    out = {}
    for fc in (7.0, 8.0, 9.0, 10.0):
        out[fc] = rr.acceleration_psd(rr.point_transfer(V.with_bending_frequency(fc), [fc]), speeds)[:, 0, 0]
    return speeds, out


def test_the_range_of_the_bending_minima_is_the_highest_minimum_at_each_bending_frequency(finding, at_fc):
    speeds, psd = at_fc
    top = []
    for fc in (7.0, 8.0, 9.0, 10.0):
        x = local_minima(speeds, psd[fc], min_prominence=DEPTH).x  # the depth of Fig. 10, past 250 km/h
        top.append(x[x <= 250.0].max())
    got = finding("stiffer-range-expands")
    assert got.value == pytest.approx(top[-1] / top[0], rel=1e-6)
    assert got.holds == bool(np.all(np.diff(top) > 0))
    cut = speeds <= 250.0 + 1e-9
    near_end = local_minima(speeds[cut], psd[10.0][cut], min_prominence=DEPTH).x.max()
    assert near_end < top[-1]  # cut at 250 km/h, the minimum near its end would look too shallow to count


def test_the_range_claim_is_not_shown_where_the_highest_minimum_moves_past_the_end_of_the_sweep():
    got = claims.claim_function("stiffer-range-expands")(Evidence(V, bending_hz=[8.0, 10.0, 12.0]))
    assert got.undecided and "past the end of the sweep" in got.undecided and got.holds is None


def test_the_bending_vibration_ratio_is_the_largest_psd_at_10_hz_over_that_at_7_hz(finding, at_fc):
    speeds, psd = at_fc
    top = {fc: y[speeds <= 250.0 + 1e-9].max() for fc, y in psd.items()}  # over the figure's 20-250 km/h
    got = finding("stiffer-bending-reduced")
    assert got.value == pytest.approx(top[10.0] / top[7.0], rel=1e-9)
    assert got.holds == all(top[a] > top[b] for a, b in ((7.0, 8.0), (8.0, 9.0), (9.0, 10.0)))


# --------------------------------------------------------------------------- Fig. 12
def test_the_rising_share_is_counted_on_the_comfort_index_of_the_vehicle(finding, n_mv):
    rising = np.mean(np.diff(n_mv[:, PAST <= 250.0], axis=1) > 0, axis=1)
    assert finding("comfort-rises").value == pytest.approx(rising.min())


def test_the_comfort_minima_are_those_of_the_comfort_index_of_the_vehicle_read_at_every_point_or_in_general(
    finding, n_mv
):
    minima = _comfort_minima(n_mv)
    got = finding("comfort-minima-exist")
    assert got.value == min(len(m) for m in minima)
    assert got.holds == (min(len(m) for m in minima) >= 1)
    ((name, general),) = got.readings
    assert name == "at one point at least" and general.holds == (max(len(m) for m in minima) >= 1)
    shallow = _comfort_minima(n_mv, depth=0.0)[1].prominence.max()  # B1's dips: shallower than the resolution
    assert 0 < shallow < RESOLUTION and len(minima[1]) == 0
    assert finding("comfort-minima-exist", threshold=0.5 * shallow).holds


def test_the_depth_share_below_150_kmh_and_the_count_share_add_up_from_the_minima(finding, n_mv):
    x = np.concatenate([m.x for m in _comfort_minima(n_mv)])
    depth = np.concatenate([m.prominence for m in _comfort_minima(n_mv)])
    assert finding("comfort-minima-below-150").value == pytest.approx(depth[x <= 150].sum() / depth.sum())
    assert finding("comfort-mainly-below-150").value == pytest.approx(np.mean(x <= 150))


def test_the_spread_below_80_kmh_is_the_largest_difference_of_the_three_indices(finding, n_mv):
    n_mv = n_mv[:, PAST <= 250.0]
    spread = n_mv.max(axis=0) - n_mv.min(axis=0)
    got = finding("comfort-close-below-80")
    assert got.value == pytest.approx(spread[SPEEDS <= 80].max())
    assert got.holds == (
        spread[SPEEDS <= 80].max() <= 0.2 and spread[SPEEDS <= 80].max() < 0.5 * spread[SPEEDS > 80].max()
    )
    assert not finding("comfort-close-below-80", threshold=0.0).holds


def test_the_bogies_highest_share_counts_the_speeds_above_80_kmh_where_c_is_not_the_largest(finding, n_mv):
    fast = n_mv[:, (PAST > 80) & (PAST <= 250)]
    assert finding("comfort-bogies-highest").value == pytest.approx(np.mean(np.argmax(fast, axis=0) != 0))


def test_the_centre_is_comparable_by_its_gap_to_the_bogie_mean_at_250_kmh(finding):
    ci = rr.comfort_index(V, [150.0, 250.0])
    gap = lambda i: ci.C[i] / ((ci.B1[i] + ci.B2[i]) / 2) - 1  # noqa: E731
    got = finding("comfort-centre-comparable")
    assert got.value == pytest.approx(abs(gap(1)), rel=1e-3)
    assert got.holds == (abs(gap(1)) <= 0.1 and abs(gap(1)) < abs(gap(0)))
    assert not finding("comfort-centre-comparable", threshold=0.0).holds


def test_the_ranking_at_250_kmh_is_the_order_of_the_three_indices():
    ci = rr.comfort_index(V, 250.0)
    order = sorted(rr.POINTS, key=lambda p: -ci.as_dict()[p])
    (v,) = claims.evaluate(ids=["ranking-250"])
    assert v.finding.detail == "ours " + " > ".join(order)
    assert v.holds == (order == ["C", "B2", "B1"])


def test_the_deepest_comfort_minimum_decides_where_the_filtering_is_most_visible(finding, n_mv):
    deepest = [m.prominence.max() if len(m) else 0.0 for m in _comfort_minima(n_mv)]
    got = finding("filtering-visible-at-centre")
    assert got.value == pytest.approx(deepest[0] / max(deepest[1:]))
    assert got.holds == (deepest[0] > max(deepest[1:]))


# --------------------------------------------------------------------------- Fig. 13
def test_the_change_over_the_bending_frequencies_is_at_least_the_change_between_7_and_10_hz(ev, finding):
    lo, hi = (rr.comfort_index(V.with_bending_frequency(fc), [100.0, 150.0, 200.0, 250.0]) for fc in (7.0, 10.0))
    ends = np.abs(np.stack([hi.C - lo.C, hi.B1 - lo.B1, hi.B2 - lo.B2]))  # (point, speed)
    change = np.array(
        [
            np.ptp(ev.compute(rres.fig13_data, bending_hz=rres.BENDING_HZ_FIG13, track="low").cut(s), axis=0)
            for s in (100.0, 150.0, 200.0, 250.0)
        ]
    ).T
    assert np.all(change >= ends - 1e-12)  # the range over 7-10 Hz contains both ends
    assert finding("bending-changes-comfort").value == pytest.approx(change.min())
    got = finding("bending-change-at-c")
    assert got.value == pytest.approx(change[0, -1] / np.delete(change.ravel(), 3).max())
    assert change[0, -1] >= ends[0, -1] > 1.0  # at C at 250 km/h a stiffer carbody gains more than a unit


def test_minima_chains_follow_a_synthetic_moving_minimum_and_drop_short_chains():
    fb = np.round(np.arange(7.0, 10.001, 0.1), 1)
    v = np.arange(20.0, 250.01, 1.0)
    moving = np.array([1.0 - 0.1 * np.exp(-((v - 15.0 * f) ** 2) / 20.0) for f in fb])
    short = np.array([1.0 - (0.1 if f < 7.5 else 0.0) * np.exp(-((v - 200.0) ** 2) / 20.0) for f in fb])
    n = np.stack([moving, moving, short], axis=1)  # (fb, point, speed)
    d = rres.Fig13Data(fb, v, n, (250.0,), {30: np.zeros((fb.size, 1)), 31: np.zeros((fb.size, 1))}, "low")
    chains = rres.minima_chains(d)
    assert len(chains["C"]) == 1 and chains["C"][0].rate == pytest.approx(1.0, abs=0.01)
    assert chains["B2"] == []  # followed over 0.4 Hz only


def test_minima_chain_columns_match_each_chain_to_the_nearest_rigid_body_velocity():
    rigid = [f for fr_hz in (1.17, 1.53) for f in rr.filtering_velocities(V, fr_hz)]
    c = MinimaChain(np.array([7.0, 8.0, 9.0]), np.array([53.0, 53.5, 54.0]))
    cols = rres.minima_chain_columns({"C": [c]}, rigid)
    assert cols["equation"] == [30] and cols["n"] == [1] and cols["f_hz"] == [1.17]  # 4 a_c f / 3 = 53.4 km/h
    assert cols["speed_mean_kmh"] == [53.5]


def test_the_moving_share_runs_from_all_minima_at_rate_0_to_none_at_rate_2(ev, finding):
    rates = [
        c.rate
        for chains in rres.minima_chains(
            ev.compute(rres.fig13_data, bending_hz=rres.BENDING_HZ_FIG13, track="low")
        ).values()
        for c in chains
    ]
    assert finding("comfort-minima-move").value == pytest.approx(np.mean(np.array(rates) > 0.5))
    assert finding("comfort-minima-move", threshold=-1.0).value == 1.0
    assert finding("comfort-minima-move", threshold=2.0).value == 0.0


# --------------------------------------------------------------------------- the helpers
def test_fig10_minima_of_the_bounce_curve_at_c_sit_on_eqs_28_and_30(ev):
    rows = rres.fig10_minima(ev.compute(rres.fig10_data, track="low"))
    bounce = [(e, x) for c, e, x in zip(rows["curve"], rows["equation"], rows["distance_kmh"], strict=True)
              if c == "C, 1.17 Hz"]  # fmt: skip
    assert len(bounce) == 5
    assert all(e in (28, 30) and abs(x) < 0.2 for e, x in bounce)
    assert {len(v) for v in rows.values()} == {len(rows["curve"])}


def test_comfort_minima_finds_the_minima_of_a_cosine_and_pairs_them_with_the_nearest_prediction():
    v = np.linspace(20.0, 200.0, 181)
    curve = 1.0 + 0.02 * np.cos(2 * np.pi * (v - 35.0) / 50.0)  # minima at 60, 110, 160 km/h
    fams = rr.filtering_velocities(V, 8.0)
    rows = rres.comfort_minima(rres.Fig12Data(v, np.stack([curve, curve + 1, curve * 2]), None, None, "low"), fams)
    assert rows["curve"] == ["C"] * 3 + ["B1"] * 3 + ["B2"] * 3
    np.testing.assert_allclose(rows["minimum_kmh"][:3], [60.0, 110.0, 160.0], atol=0.05)
    pred = np.concatenate([f.speed_kmh for f in fams])
    for x, p in zip(rows["minimum_kmh"], rows["predicted_kmh"], strict=True):
        assert p == pytest.approx(pred[np.argmin(np.abs(pred - x))])


def test_a_minimum_near_the_end_of_a_sweep_is_as_deep_as_its_flanks_past_the_end_make_it():
    v = np.arange(20.0, 300.01, 1.0)
    y = 2.0 - np.exp(-((v - 246.0) ** 2) / 50.0)  # a dip 1 deep at 246 km/h, whose right flank rises past 250
    cut = v <= 250.0
    alone = local_minima(v[cut], y[cut], min_prominence=0.0, log=False)
    assert alone.prominence.max() < 0.5  # the end of the sweep makes it look shallow
    m = rres.minima_past_end(v[cut], y[cut], v[~cut], y[~cut], min_prominence=0.5, log=False)
    assert m.x == pytest.approx([246.0]) and m.prominence[0] == pytest.approx(1.0, abs=1e-3)
    none = rres.minima_past_end(v[cut], y[cut], v[:0], y[:0], min_prominence=0.5, log=False)
    assert len(none) == 0  # without the continuation it would not count


def test_comfort_spread_of_hand_made_curves():
    speeds = np.array([20.0, 50.0, 80.0, 100.0, 200.0])
    n = np.array([[1.0, 1.0, 1.0, 1.0, 2.0], [1.2, 1.1, 1.0, 1.5, 1.0], [1.0, 1.0, 1.0, 1.2, 2.5]])  # C, B1, B2
    s = rres.comfort_spread(rres.Fig12Data(speeds, n, None, None, "low"), split_kmh=80.0)
    assert (s.low, s.low_at_kmh) == (pytest.approx(0.2), 20.0)
    assert (s.high, s.high_at_kmh) == (pytest.approx(1.5), 200.0)
    assert (s.relative_low, s.relative_low_at_kmh) == (pytest.approx(0.2 / (3.2 / 3)), 20.0)
    assert s.bogie_top_share == 1.0 and s.n_high == 2  # B1 at 100, B2 at 200
    with pytest.raises(ValueError, match="both sides"):
        rres.comfort_spread(rres.Fig12Data(speeds, n, None, None, "low"), split_kmh=300.0)
    with pytest.raises(FrozenInstanceError):
        s.low = 0.0


def test_the_bending_frequency_table_has_the_stiffness_of_eq9_and_velocities_proportional_to_f_c():
    d = rres.fig11_data(V, bending_hz=[7.0, 10.0], f_hz=np.linspace(6.0, 11.0, 501),
                      speeds_kmh=np.linspace(120.0, 250.0, 2601))  # fmt: skip
    t = rres.bending_frequency_table(d)
    assert t["ei_Nm2"] == [pytest.approx(rr.bending_stiffness_for(V, fb)) for fb in (7.0, 10.0)]
    assert t["v30_n2_kmh"] == [pytest.approx(4 * V.a_c * fb / 5 * KMH) for fb in (7.0, 10.0)]  # eq. (30), n = 2
    assert t["max_psd_at_fc"] == [pytest.approx(float(a.max())) for a in d.at_bending]


def test_sensitivity_judges_a_claim_at_each_threshold_and_refuses_a_claim_without_one(ev):
    vs = readings.sensitivity(ev, "comfort-close-below-80", [0.0, 0.2, 1.0])
    assert [v.status for v in vs] == [claims.FAILS, claims.HOLDS, claims.HOLDS]
    assert len({v.finding.value for v in vs}) == 1  # the value does not move, only the rule
    with pytest.raises(ValueError, match="no threshold of ours"):
        readings.sensitivity(ev, "n-mv-c-250", [1.0])
    for claim_id in readings.with_threshold():  # every claim with a threshold takes it as its keyword, by its default
        fn, c = claims.claim_function(claim_id), claims.get_claim(claim_id)
        assert inspect.signature(fn).parameters["threshold"].default == rr.paper.threshold(c.threshold).value, claim_id


def test_the_sensitivity_table_shows_each_verdict_or_each_reading_of_it(ev):
    t = rr.paper.threshold(claims.get_claim("rigid-filtering-low").threshold)
    vs = readings.sensitivity(ev, "rigid-filtering-low")
    plain = readings.sensitivity_table(ev, ["rigid-filtering-low"])
    assert plain["verdict"] == [v.status for v in vs] and plain["ours"] == [v.ours for v in vs]
    assert plain["claim"] == [vs[0].claim.statement] + [""] * (len(t.tried) - 1)
    by = readings.sensitivity_table(ev, ["rigid-filtering-low"], by_reading=True)
    names = [name for name, _ in vs[0].readings]
    assert len(names) > 1 and list(by) == ["claim", "threshold (ours)", *names]
    assert [[by[n][i] for n in names] for i in range(len(vs))] == [[s for _, s in v.readings] for v in vs]
    assert sum("(ours)" in x for x in by["threshold (ours)"]) == 1


def test_for_another_vehicle_the_claims_are_judged_at_its_own_frequencies():
    other = V.replace(carbody_mass=1.12 * V.carbody_mass, carbody_inertia=1.12 * V.carbody_inertia)
    ev = Evidence(other)
    fn = rr.natural_frequencies(other)
    assert ev.frequencies()["bending"] == pytest.approx(fn["carbody bending"])
    v = _closed_form_velocities(fn["carbody bending"], n_max=15)
    v = v[(v >= 20.0) & (v <= 200.0)]
    assert claims.claim_function("bending-velocities-50-150")(ev).value == pytest.approx(
        np.mean((v >= 50) & (v <= 150))
    )


# --------------------------------------------------------------------------- the thresholds and the words
def test_one_depth_for_every_minimum_of_the_psd_and_one_resolution_for_every_reading_of_the_index():
    psd = {"response-not-monotonic", "bending-filtering-to-200", "bending-minima-50-150", "stiffer-range-expands"}
    index = {"comfort-minima-exist", "comfort-minima-below-150", "bending-changes-comfort"}
    assert {claims.get_claim(i).threshold for i in psd} == {"psd-minimum-depth"}
    assert {claims.get_claim(i).threshold for i in index} == {"comfort-resolution"}
    assert rres.FIG10_PROMINENCE == DEPTH and rres.FIG12_PROMINENCE == RESOLUTION
    assert match.WINDOW_PSD_KMH == WINDOW_PSD and match.WINDOW_COMFORT_KMH == WINDOW_N_MV
    assert RESOLUTION == 2 * claims.base.half_unit(claims.get_claim("n-mv-c-250").printed)  # a printed digit


def test_every_note_of_the_chapter_is_filled_from_its_finding_for_table_1(paper_claim_verdicts):
    for v in paper_claim_verdicts:
        if v.claim.chapter == "results" and v.claim.note:
            assert v.note and "{" not in v.note and "}" not in v.note, v.claim.id
