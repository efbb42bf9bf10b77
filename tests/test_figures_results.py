"""Tests of railride.figures.results: the data behind Figs. 9-13 and the tables the results chapter reads off them.

Each claim is checked against an independent source: a closed form (the filtering velocities, the phase of a
delayed input, the scaling of the PSD with the track coefficient), a second way to compute the same number
(the comfort index of the vehicle against the one of its solved transfer), a symmetry (running backwards swaps
B1 and B2), or a synthetic curve whose minima are known.
"""

import inspect

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import railride as rr  # noqa: E402
from railride.analysis import MinimaChain  # noqa: E402
from railride.figures import PAPER_FIGURES  # noqa: E402
from railride.figures import results as fr  # noqa: E402
from railride.paper import PAPER_ITEMS  # noqa: E402

V = rr.PAPER_VEHICLE
OTHER = V.replace(carbody_mass=40.8e3)


def _labelled(ax):
    return bool(ax.get_xlabel() or not ax.get_xticklabels()[0].get_visible()) and bool(ax.get_ylabel())


# --- the registry -----------------------------------------------------------------------------------------------


def test_figures_9_to_13_are_registered_with_the_papers_titles_and_callable_with_the_vehicle_alone():
    assert sorted(fr.FIGURES) == ["fig09", "fig10", "fig11", "fig12", "fig13"]
    for key, fig in fr.FIGURES.items():
        assert PAPER_FIGURES[key] is fig
        assert fig.title == PAPER_ITEMS[f"fig-{int(key[3:])}"]
        params = list(inspect.signature(fig.data).parameters.values())
        assert params[0].name == "vehicle"
        assert all(p.default is not inspect.Parameter.empty for p in params[1:])


# --- Fig. 9 -----------------------------------------------------------------------------------------------------


def test_fig09_psd_scales_with_the_track_coefficient_and_its_columns_are_long_format():
    low = fr.fig09_data(V, speeds_kmh=[100.0, 200.0], f_hz=[1.0, 2.0, 8.0])
    high = fr.fig09_data(V, track="high", speeds_kmh=[100.0, 200.0], f_hz=[1.0, 2.0, 8.0])
    np.testing.assert_allclose(high.psd / low.psd, rr.TRACK_QUALITY["high"] / rr.TRACK_QUALITY["low"], rtol=1e-12)
    cols = low.columns()
    assert {len(c) for c in cols.values()} == {6}
    assert cols["speed_kmh"].tolist() == [100.0] * 3 + [200.0] * 3
    np.testing.assert_array_equal(cols["psd_B1_m2s4_per_rads"][3:], low.psd[1, 1])


def test_fig09_psd_at_c_vanishes_at_the_eq30_n0_velocity_of_the_bounce_frequency():
    # at 1.17 Hz C responds alike to all four wheelsets (|h2/h1| ~ 1), so V = 4 a_c f filters it almost entirely
    v30 = 4 * V.a_c * 1.17 * 3.6
    d = fr.fig09_data(V, speeds_kmh=[v30, 0.8 * v30], f_hz=[1.17])
    assert d.psd[0, 0, 0] < 1e-4 * d.psd[1, 0, 0]


def test_fig09_band_share_is_one_for_a_band_holding_the_maximum_and_at_picks_the_nearest_sample():
    d = fr.fig09_data(V, speeds_kmh=[250.0])
    np.testing.assert_allclose(d.band_share(250.0, 0.2, 20.0), 1.0)
    assert np.all(d.band_share(250.0, 6.5, 9.5) < 1.0)
    np.testing.assert_array_equal(d.at(250.0, 8.004), d.psd[0, :, np.argmin(np.abs(d.f_hz - 8.0))])
    with pytest.raises(ValueError):
        d.band_share(250.0, 30.0, 40.0)


def test_fig09_lookups_off_the_sampled_grid_are_refused_not_rounded():
    d = fr.fig09_data(V, speeds_kmh=[200.0, 250.0])
    with pytest.raises(ValueError, match="speed_kmh = 300.0 km/h is not within half a step"):
        d.at(300.0, 8.0)
    with pytest.raises(ValueError, match="f_hz = 50.0 Hz"):
        d.at(250.0, 50.0)
    with pytest.raises(ValueError, match="point must be one of"):
        fr.fig10_data(V, speeds_kmh=[200.0]).curve("D", "pitch")


def test_plot_fig09_stacks_the_three_points_in_rows_with_labelled_axes():
    fig = fr.plot_fig09(fr.fig09_data(V, speeds_kmh=[100.0], f_hz=np.linspace(0.5, 10, 50)))
    axes = fig.axes
    assert len(axes) == 3
    xs = {round(a.get_position().x0, 3) for a in axes}
    assert len(xs) == 1  # one column
    assert all(a.get_ylabel() for a in axes) and axes[-1].get_xlabel()
    assert fig.get_figwidth() <= 7.0


def test_resonance_bands_of_the_papers_frequencies_and_their_rule():
    bands = fr.resonance_bands(rr.paper.FREQUENCIES_HZ)
    np.testing.assert_allclose(bands["bounce"], (0.99, 1.35))
    np.testing.assert_allclose(bands["pitch"], (1.35, 1.71))
    np.testing.assert_allclose(bands["bending"], (6.5, 9.5))
    with pytest.raises(ValueError):
        fr.resonance_bands({"bounce": 1.6, "pitch": 1.5, "bending": 8.0})


def test_dominant_peaks_names_the_band_that_holds_each_top_frequency():
    scan = fr.dominant_peaks(V, speeds_kmh=[40.0, 120.0, 168.0, 240.0])
    bands = fr.resonance_bands(rr.paper.resonance_frequencies(V))
    for f, name in zip(scan.f_top_hz.ravel(), scan.band.ravel(), strict=True):
        inside = [b for b, (lo, hi) in bands.items() if lo <= f < hi]
        assert name == (inside[0] if inside else "other")
    assert sum(scan.counts()["C"]) == 4


# --- Fig. 10 ----------------------------------------------------------------------------------------------------


def test_fig10_is_cut_at_the_papers_frequencies_for_table_1_and_at_the_vehicles_own_modes_otherwise():
    assert fr.fig10_data(V, speeds_kmh=[100.0]).resonances_hz == rr.paper.FREQUENCIES_HZ
    fn = rr.natural_frequencies(OTHER)
    got = fr.fig10_data(OTHER, speeds_kmh=[100.0]).resonances_hz
    assert got == {m: pytest.approx(fn[f"carbody {m}"]) for m in ("bounce", "pitch", "bending")}


def test_fig10_minima_of_the_bounce_curve_at_c_sit_on_eqs_28_and_30():
    d = fr.fig10_data(V, speeds_kmh=np.linspace(20.0, 250.0, 11501))
    rows = fr.fig10_minima(d)
    bounce = [
        (e, x)
        for c, e, x in zip(rows["curve"], rows["equation"], rows["distance_kmh"], strict=True)
        if c == "C, 1.17 Hz"
    ]
    assert len(bounce) == 5
    assert all(e in (28, 30) and abs(x) < 0.2 for e, x in bounce)
    assert {len(v) for v in rows.values()} == {len(rows["curve"])}


def test_outer_phase_rate_is_the_derivative_of_the_outer_wheelset_phase():
    f, v0 = 8.0, 20.0
    d = V.a_c + V.a_b
    phase = lambda kmh: 2 * np.pi * f * d / (kmh / 3.6)  # noqa: E731
    h = 1e-4
    numeric = (phase(v0 - h) - phase(v0 + h)) / (2 * h)
    assert fr.outer_phase_rate(V, f, v0) == pytest.approx(numeric, rel=1e-8)


@pytest.mark.parametrize("f_hz", [8.0, 10.09, 12.5])
def test_n_max_below_is_the_smallest_n_max_taking_every_family_below_the_speed(f_hz):
    n = fr.n_max_below(V, f_hz, 20.0, at_least=1)
    lowest = lambda k: max(fam.speed_kmh.min() for fam in rr.filtering_velocities(V, f_hz, k))  # noqa: E731
    assert lowest(n) < 20.0 <= lowest(n - 1)
    assert fr.n_max_below(V, f_hz, 20.0, at_least=n + 5) == n + 5


def test_plot_fig10_has_three_rows_of_labelled_axes():
    fig = fr.plot_fig10(fr.fig10_data(V, speeds_kmh=np.linspace(20.0, 250.0, 200)))
    assert len(fig.axes) == 3 and all(a.get_ylabel() for a in fig.axes) and fig.axes[-1].get_xlabel()


# --- Fig. 11 ----------------------------------------------------------------------------------------------------


def test_fig11_vehicles_have_the_bending_stiffness_of_eq9_and_their_coupled_mode_near_it():
    d = fr.fig11_data(
        V, bending_hz=[7.0, 10.0], f_hz=np.linspace(6.0, 11.0, 501), speeds_kmh=np.linspace(120.0, 250.0, 2601)
    )
    t = fr.bending_frequency_table(d)
    for fb, ei, coupled in zip(t["bending_hz"], t["ei_Nm2"], t["coupled_bending_hz"], strict=True):
        assert ei == pytest.approx(rr.bending_stiffness_for(V, fb))
        assert coupled == pytest.approx(fb, rel=0.015)
    assert t["ei_paper_Nm2"] == [pytest.approx(2.42e9, rel=0.01), pytest.approx(4.93e9, rel=0.01)]
    # the velocities of eq. (30) scale with f_c, and the highest minimum moves up with them
    assert t["v30_n2_kmh"][1] / t["v30_n2_kmh"][0] == pytest.approx(10 / 7)
    assert t["top_minimum_kmh"][1] > t["top_minimum_kmh"][0]
    assert t["max_psd_at_fc"][1] < t["max_psd_at_fc"][0]
    other = fr.bending_frequency_table(fr.fig11_data(OTHER, bending_hz=[7.0], f_hz=[7.0], speeds_kmh=[100, 150, 200]))
    assert np.isnan(other["ei_paper_Nm2"][0])


def test_plot_fig11_has_two_rows():
    d = fr.fig11_data(V, bending_hz=[7.0, 8.0], f_hz=np.linspace(4, 12, 81), speeds_kmh=np.linspace(40, 250, 100))
    fig = fr.plot_fig11(d)
    assert len(fig.axes) == 2 and all(a.get_xlabel() and a.get_ylabel() for a in fig.axes)


# --- Fig. 12 ----------------------------------------------------------------------------------------------------


def test_fig12_at_250_kmh_equals_the_comfort_index_of_the_vehicle_and_the_circles_are_table_1s_only():
    d = fr.fig12_data(V, speeds_kmh=[100.0, 250.0])
    ci = rr.comfort_index(V, 250.0)
    np.testing.assert_allclose(d.n_mv[:, 1], [ci.C, ci.B1, ci.B2], rtol=1e-12)
    assert d.paper_250 == {"C": 1.91, "B1": 1.82, "B2": 1.86}
    assert fr.fig12_data(OTHER, speeds_kmh=[250.0]).paper_250 is None
    assert fr.fig12_data(V, track="high", speeds_kmh=[250.0]).paper_250 is None


def test_running_the_fig12_transfer_backwards_swaps_b1_and_b2():
    d = fr.fig12_data(V, speeds_kmh=[60.0, 150.0, 250.0])
    back = rr.comfort_index(d.transfer.reversed(), d.speed_kmh)
    np.testing.assert_allclose(back.B1, d.n_mv[2], rtol=1e-10)
    np.testing.assert_allclose(back.B2, d.n_mv[1], rtol=1e-10)
    np.testing.assert_allclose(back.C, d.n_mv[0], rtol=1e-10)


def _synthetic12(n_mv, speeds):
    return fr.Fig12Data(np.asarray(speeds, float), np.asarray(n_mv, float), None, None, "low")


def test_comfort_spread_of_hand_made_curves():
    speeds = [20.0, 50.0, 80.0, 100.0, 200.0]
    n_mv = [
        [1.0, 1.0, 1.0, 1.0, 2.0],  # C
        [1.2, 1.1, 1.0, 1.5, 1.0],  # B1
        [1.0, 1.0, 1.0, 1.2, 2.5],
    ]  # B2
    s = fr.comfort_spread(_synthetic12(n_mv, speeds), split_kmh=80.0, from_kmh=30.0)
    assert s["abs_low"] == pytest.approx(0.2)
    assert (s["abs_high"], s["v_abs_high"]) == (pytest.approx(1.5), 200.0)
    assert (s["rel_low"], s["v_rel_low"]) == (pytest.approx(0.2 / (3.2 / 3)), 20.0)
    assert s["rel_low_from"] == pytest.approx(0.1 / (3.1 / 3))
    assert s["share_bogie_top_high"] == 1.0  # B1 at 100, B2 at 200
    with pytest.raises(ValueError):
        fr.comfort_spread(_synthetic12(n_mv, speeds), split_kmh=300.0)


def test_comfort_minima_finds_the_minima_of_a_cosine_and_pairs_them_with_the_nearest_prediction():
    v = np.linspace(20.0, 200.0, 181)
    curve = 1.0 + 0.01 * np.cos(2 * np.pi * (v - 35.0) / 50.0)  # minima at 60, 110, 160 km/h
    fams = rr.filtering_velocities(V, 8.0)
    rows = fr.comfort_minima(v, np.stack([curve, curve + 1, curve * 2]), fams)
    assert rows["point"] == ["C"] * 3 + ["B1"] * 3 + ["B2"] * 3
    np.testing.assert_allclose(rows["minimum_kmh"][:3], [60.0, 110.0, 160.0], atol=0.05)
    pred = np.concatenate([f.speed_kmh for f in fams])
    for x, p in zip(rows["minimum_kmh"], rows["predicted_kmh"], strict=True):
        assert p == pytest.approx(pred[np.argmin(np.abs(pred - x))])


def test_plot_fig12_draws_the_papers_circles_only_for_table_1():
    n_lines = lambda d: len(fr.plot_fig12(d).axes[0].lines)  # noqa: E731
    assert n_lines(fr.fig12_data(V, speeds_kmh=[100.0, 250.0])) == 3 + 3 + 1
    assert n_lines(fr.fig12_data(OTHER, speeds_kmh=[100.0, 250.0])) == 3


# --- Fig. 13 ----------------------------------------------------------------------------------------------------


def test_fig13_rows_equal_the_comfort_index_of_the_stiffened_vehicle_and_the_lines_scale_with_f():
    d = fr.fig13_data(V, bending_hz=[7.0, 8.5], speeds_kmh=[100.0, 250.0], cut_speeds_kmh=[250.0])
    ci = rr.comfort_index(V.with_bending_frequency(8.5), [100.0, 250.0])
    np.testing.assert_allclose(d.n_mv[1], [ci.C, ci.B1, ci.B2], rtol=1e-12)
    np.testing.assert_allclose(d.cut(250.0)[1], [ci.C[1], ci.B1[1], ci.B2[1]], rtol=1e-12)
    np.testing.assert_allclose(d.lines_kmh[30][1] / d.lines_kmh[30][0], 8.5 / 7.0)
    assert {len(c) for c in d.columns().values()} == {2}


def test_minima_chains_follow_a_synthetic_moving_minimum_and_drop_short_chains():
    fb = np.round(np.arange(7.0, 10.001, 0.1), 1)
    v = np.arange(20.0, 250.01, 1.0)
    moving = np.array([1.0 - 0.1 * np.exp(-((v - 15.0 * f) ** 2) / 20.0) for f in fb])
    short = np.array([1.0 - (0.1 if f < 7.5 else 0.0) * np.exp(-((v - 200.0) ** 2) / 20.0) for f in fb])
    n_mv = np.stack([moving, moving, short], axis=1)  # (fb, point, speed)
    d = fr.Fig13Data(fb, v, n_mv, (250.0,), {30: np.zeros((fb.size, 1)), 31: np.zeros((fb.size, 1))}, "low")
    chains = fr.minima_chains(d)
    assert len(chains["C"]) == 1 and chains["C"][0].rate == pytest.approx(1.0, abs=0.01)
    assert chains["B2"] == []  # followed over 0.4 Hz only


def test_minima_chain_columns_match_each_chain_to_the_nearest_rigid_body_velocity():
    rigid = [f for fr_hz in (1.17, 1.53) for f in rr.filtering_velocities(V, fr_hz)]
    c = MinimaChain(np.array([7.0, 8.0, 9.0]), np.array([53.0, 53.5, 54.0]))
    cols = fr.minima_chain_columns({"C": [c]}, rigid)
    assert cols["equation"] == [30] and cols["n"] == [1] and cols["f_hz"] == [1.17]  # 4 a_c f / 3 = 53.4 km/h
    assert cols["speed_mean_kmh"] == [53.5]


def test_plot_fig13_and_the_map_of_minima_have_labelled_axes():
    d = fr.fig13_data(V, bending_hz=[7.0, 8.0], speeds_kmh=np.arange(100.0, 160.0), cut_speeds_kmh=[100.0, 150.0])
    fig = fr.plot_fig13(d)
    assert len(fig.axes) == 3 and all(a.get_ylabel() for a in fig.axes) and fig.axes[-1].get_xlabel()
    fig = fr.plot_nmv_minima(d)
    assert fig.axes[0].get_xlabel() and fig.axes[0].get_ylabel()


@pytest.mark.parametrize("bad", [[], [8.0, 7.0], [0.0, 1.0], [np.nan]])
def test_bending_frequencies_must_be_positive_and_increasing(bad):
    with pytest.raises(ValueError):
        fr.fig13_data(V, bending_hz=bad, speeds_kmh=[100.0])


def test_figure_data_refuses_a_non_vehicle():
    with pytest.raises(TypeError):
        fr.fig09_data("Table 1")
