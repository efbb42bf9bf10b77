"""The trust chapter's data and figure functions: numbers against independent computations, figures labelled."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot  # noqa: E402  (the figures are closed with matplotlib.pyplot.close)
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

import railride as rr  # noqa: E402
from railride import evidence, tables  # noqa: E402
from railride.claims import match
from railride.figures import trust as ft  # noqa: E402
from railride.results import maps  # noqa: E402
from railride.results import standard as rs
from railride.results import trust as rt

V = rr.PAPER_VEHICLE


@pytest.fixture(scope="module")
def sweep():
    return rs.standard_sweep_data(V, [100.0, 250.0], n_realisations=40, sections=[1.0, 3.0])


def test_ranking_orders_points_by_decreasing_value():
    assert rt.ranking({"C": 1.0, "B1": 3.0, "B2": 2.0}) == "B1 > B2 > C"


def test_the_quantile_from_the_record_lines_is_window_statistics_on_its_own_grid(sweep):
    from railride.standard import window_statistics

    ws = window_statistics(V, sweep.speed_kmh, band_hz=(1 / 300, 40.0))  # a verified grid, cosine sums
    np.testing.assert_allclose(sweep.gamma_p95_over_sigma, ws.p95_over_sigma.T, rtol=1e-4)
    np.testing.assert_allclose(sweep.sigma, ws.sigma.T, rtol=1e-4)
    i = int(np.flatnonzero(sweep.fine_speed_kmh == 250.0)[0])  # the fine grid holds the same numbers
    np.testing.assert_allclose(sweep.fine_p95_over_sigma[:, i], sweep.gamma_p95_over_sigma[:, 1], rtol=1e-9)


def test_the_records_at_each_speed_are_drawn_independently_and_reproducibly():
    a = rs.standard_sweep_data(V, [100.0, 101.0], n_realisations=200, seed=4)
    # nearly the same spectrum at both speeds: common random numbers would correlate the records almost fully
    r = np.corrcoef(a.records[0, 0], a.records[0, 1])[0, 1]
    assert abs(r) < 0.25
    b = rs.standard_sweep_data(V, [100.0, 101.0], n_realisations=200, seed=4)
    np.testing.assert_array_equal(a.records, b.records)
    assert not np.array_equal(a.records, rs.standard_sweep_data(V, [100.0, 101.0], n_realisations=200).records)


def test_the_summary_is_the_records_against_the_papers_index(sweep):
    s = rs.standard_summary(sweep)
    ratio = sweep.n_mv().mean(axis=-1) / sweep.n_mvz()
    assert (s.stationary.ratio_min, s.stationary.ratio_max) == pytest.approx((ratio.min(), ratio.max()))
    # N_MV / N_MVZ = (a_P95 / sigma) (sigma / sigma_paper) / 1.645, case by case
    sigma_paper = sweep.n_mvz() / (6 * s.gauss_factor)
    np.testing.assert_allclose(ratio, sweep.p95_over_sigma() * (sweep.sigma / sigma_paper) / s.gauss_factor)
    classes = [
        rr.comfort_category(a) != rr.comfort_category(b)
        for a, b in zip(ratio.ravel() * sweep.n_mvz().ravel(), sweep.n_mvz().ravel(), strict=True)
    ]
    assert s.stationary.n_classes_differ == sum(classes) and s.n_cases == 6
    assert s.sectioned.ratio_min > s.stationary.ratio_max  # on this track the rough half lifts it


def test_the_minima_the_standard_keeps_are_the_minima_of_n_mvz_on_the_fine_grid(sweep):
    from railride.analysis import local_minima

    s = rs.standard_summary(sweep)
    ci = rr.comfort_index(V, np.arange(100.0, 250.0 + 1e-9, 1.0))
    for m, p in zip(s.minima, rr.POINTS, strict=True):
        depth = rr.paper.threshold("comfort-resolution").value
        paper = local_minima(np.arange(100.0, 251.0), getattr(ci, p), min_prominence=depth, log=False).x
        assert m.point == p and m.paper == pytest.approx(tuple(paper))
        lost = [x for x in paper if not any(abs(x - y) <= 3.0 for y in m.standard)]
        assert m.kept == len(paper) - len(lost) and m.lost == pytest.approx(tuple(lost))


def test_the_sectioned_track_keeps_the_overall_rms_and_raises_the_index_above_the_stationary_one(sweep):
    assert sweep.sections == (1.0, 3.0)
    ms = (sweep.rms_5s_sectioned**2).mean(axis=(1, 3)) / (sweep.rms_5s**2).mean(axis=(1, 3))  # per speed, point
    np.testing.assert_allclose(ms, 1.0, atol=0.05)  # the same records, the same overall mean square
    assert (sweep.mean(sectioned=True) > sweep.mean() + 3 * sweep.standard_error(sectioned=True)).all()


def test_a_sweep_without_sections_refuses_the_sectioned_values_and_one_record_is_refused():
    sw = rs.standard_sweep_data(V, [100.0], n_realisations=2, duration_s=5.0)
    with pytest.raises(ValueError, match="sections"):
        sw.n_mv(sectioned=True)
    with pytest.raises(ValueError, match="n_realisations"):
        rs.standard_sweep_data(V, [100.0], n_realisations=1)
    with pytest.raises(ValueError, match="windows"):
        rs.standard_sweep_data(V, [100.0], n_realisations=2, duration_s=10.0, sections=[1.0, 2.0, 3.0])


def test_the_standard_table_shows_each_index_with_its_spread_and_class(sweep):
    t = tables.standard_table(sweep, 250.0)
    i = 1
    assert t["point"] == list(rr.POINTS)
    for k in range(len(rr.POINTS)):
        mean, sd = sweep.records[k, i].mean(), sweep.records[k, i].std(ddof=1)
        assert t["N_MV, stationary"][k] == f"{mean:.2f} ± {sd:.2f}"
        assert t["N_MVZ, eqs. (26)-(27)"][k] == f"{sweep.n_mvz()[k, i]:.2f}"
        assert t["class: N_MVZ / stationary / sectioned"][k].split(" / ")[1] == rr.comfort_category(mean)


TRACKS = {"short": rs.rough_stretch(2, 3.0), "long": rs.rough_stretch(6, 3.0)}  # 2 and 6 of 60 windows, 3 × as rough


@pytest.fixture(scope="module")
def time_domain():
    """Four zones at 250 km/h simulated in the time domain on the stationary track and on two rough stretches, the
    same realisations on every track (paired)."""
    from railride.standard import standard_comfort_index

    runs = {name: standard_comfort_index(V, 250.0, seed=7, n_realisations=4, sections=s) for name, s in
            {"stationary": None, **TRACKS}.items()}  # fmt: skip
    return {name: np.stack([getattr(run, p) for p in rr.POINTS]) for name, run in runs.items()}  # (3, 4) each


def test_a_rough_stretch_shorter_than_the_percentile_passes_over_lowers_the_index_and_a_longer_one_raises_it(
    time_domain,
):
    share = rs.rough_share_data(V, 250.0, contrasts=[3.0])
    for name, k, sign in (("short", 2, -1), ("long", 6, +1)):  # at C, where the chapter states it
        paired = time_domain[name][0] / time_domain["stationary"][0]  # the records of one realisation each
        mean, se = paired.mean(), paired.std(ddof=1) / np.sqrt(paired.size)
        assert sign * (mean - 1) > 2 * se, (name, mean, se)  # the simulation
        records = share.ratio[0, 0, k - 1]
        assert sign * (records - 1) > 0  # the records say the same
        assert records == pytest.approx(mean, abs=4 * se)  # and agree with it
    assert share.top_share == pytest.approx(0.05) and share.lowering("C")[0].max() <= share.top_share


def test_the_records_on_the_stationary_track_are_the_time_domain_records_in_distribution(time_domain, sweep):
    sim = time_domain["stationary"]  # (3, 4)
    se = np.hypot(sim.std(axis=-1, ddof=1) / 2, sweep.standard_error()[:, 1])
    np.testing.assert_allclose(sim.mean(axis=-1), sweep.mean()[:, 1], atol=3 * se.max())


def test_the_rough_share_checks_are_the_time_domain_simulation_of_the_same_tracks(time_domain):
    share = rs.rough_share_data(V, 250.0, contrasts=[3.0], checks=[TRACKS["short"]], n_realisations=20,
                                n_simulated=4, seed=7)  # fmt: skip
    np.testing.assert_allclose(share.simulated_stationary, time_domain["stationary"], rtol=1e-12)
    paired = time_domain["short"] / time_domain["stationary"]
    np.testing.assert_allclose(share.simulated_ratio[0], paired.mean(axis=-1), rtol=1e-12)
    # its error bars are the records' scatter for so many records: 20 records' standard error, scaled to 4
    np.testing.assert_allclose(share.simulated_error, share.check_ratio_error * np.sqrt(20 / 4), rtol=1e-12)
    assert share.check_share == pytest.approx([2 / 60], abs=0.005)
    assert share.wheelset_span_s == pytest.approx(2 * (V.a_c + V.a_b) / (250 / 3.6))


def test_sensitivity_base_case_is_the_comfort_index_and_reversal_swaps_b1_b2():
    s = rt.sensitivity_250_data(V)
    ci = rr.comfort_index(V, 250.0)
    assert (s.C[0], s.B1[0], s.B2[0]) == pytest.approx((ci.C, ci.B1, ci.B2), rel=1e-12)
    i = s.case.index("running backwards")
    assert (s.B1[i], s.B2[i], s.C[i]) == pytest.approx((ci.B2, ci.B1, ci.C), rel=1e-9)
    cols = s.columns()
    assert list(cols)[:5] == ["case", "N_MVZ at C", "at B1", "at B2", "ranking"]
    assert cols["at B2"][0] == f"{ci.B2:.3f}" and cols["ranking"][0] == rt.ranking(
        {p: getattr(ci, p) for p in rr.POINTS}
    )


@pytest.fixture(scope="module")
def claims():
    return match.match_claims_data(V, n_draws=1000, seed=3)


def test_match_claims_of_fig10_are_placebo_tests_of_the_minima_recomputed_from_the_curves(claims):
    from railride.analysis import local_minima
    from railride.results.results import fig10_data

    d10 = fig10_data(V)
    for i, (point, mode) in enumerate([("C", "bounce"), ("B1", "pitch"), ("B2", "pitch"), ("C", "bending")]):
        x = d10.minima(point, mode).x  # the results chapter's definition of a minimum (its depth past 250 km/h)
        assert np.array_equal(x, local_minima(d10.speed_kmh, d10.curve(point, mode), min_prominence=0.3).x)
        w, excl = claims.window_kmh[i], claims.exclusion[i]  # the claim's window and the band it leaves out
        t = evidence.placebo_test(V, [d10.resonances_hz[mode]], x, w, (20.0, 250.0), exclusion=excl, n_draws=1000,
                                  seed=3)  # fmt: skip
        assert point in claims.claim[i] and mode in claims.claim[i]
        assert (claims.m[i], claims.k[i], claims.p_placebo[i]) == (t.m, t.k, t.p_value)
        np.testing.assert_array_equal(claims.tests[i].k_placebo, t.k_placebo)


def _components(groups, within):
    """Connected components of the graph joining minima of different curves closer than ``within`` (brute force)."""
    pts = [(x, g) for g, xs in enumerate(groups) for x in xs]
    parent = list(range(len(pts)))

    def root(i):
        while parent[i] != i:
            i = parent[i]
        return i

    for i, (xi, gi) in enumerate(pts):
        for j, (xj, gj) in enumerate(pts):
            if gi != gj and abs(xi - xj) <= within:
                parent[root(i)] = root(j)
    return len({root(i) for i in range(len(pts))})


def test_the_pooled_claim_counts_each_group_of_coincident_minima_once(claims):
    from railride.results.results import fig12_data

    d12 = fig12_data(V)
    groups = [d12.minima(p).x for p in rr.POINTS]  # the results chapter's definition of a minimum of the index
    assert claims.m[-1] == _components(groups, 3.0) < sum(len(g) for g in groups)
    merged = evidence.merge_coincident(groups, 3.0)
    w = claims.window_kmh[-1]
    v = evidence.velocities_in_range(V, list(rr.paper.resonance_frequencies(V).values()), margin_kmh=w)
    assert claims.k[-1] == evidence.match_count(merged, v, w)


def test_the_verdicts_are_holm_adjusted_placebo_p_values(claims):
    np.testing.assert_allclose(claims.p_holm, evidence.holm_adjust(claims.p_placebo))
    assert claims.survives == [p <= match.ALPHA for p in claims.p_holm]
    assert [t.p_value for t in claims.tests] == claims.p_placebo
    cols = claims.columns()
    assert len(cols["verdict"]) == 5 and cols["Holm"]
    assert cols["verdict"] == ["holds" if ok else "not shown" for ok in claims.survives]
    assert cols["matched"] == [f"{k} of {m}" for k, m in zip(claims.k, claims.m, strict=True)]
    assert claims.speed_range_kmh == [(20.0, 250.0)] * 5


def test_the_uniform_null_column_is_the_binomial_tail_of_the_chance_rate(claims):
    from scipy.stats import binom

    for m, k, rate, p in zip(claims.m, claims.k, claims.rate, claims.p_uniform, strict=True):
        assert p == pytest.approx(binom.sf(k - 1, m, rate))


def test_for_the_paper_vehicle_the_uniform_null_overstates_every_claim(claims):
    assert all(u < p for u, p in zip(claims.p_uniform, claims.p_placebo, strict=True))


def test_a_non_vehicle_is_refused_with_a_type_error():
    with pytest.raises(TypeError, match="vehicle"):
        match.match_claims_data("paper", n_draws=100)
    with pytest.raises(ValueError, match="alpha"):
        match.match_claims_data(V, n_draws=100, alpha=1.5)


@pytest.fixture(scope="module")
def grid():
    return match.match_sensitivity_data(V, windows_kmh=[1.0, 3.0, 5.0], prominence_factors=[1.0, 3.0], n_draws=300)


def test_the_sensitivity_at_the_claims_own_settings_is_the_claims_table():
    s = match.match_sensitivity_data(V, windows_kmh=None, prominence_factors=[1.0], n_draws=300, seed=3)
    c = match.match_claims_data(V, n_draws=300, seed=3)
    assert s.claim == c.claim and s.window_kmh == c.window_kmh
    assert (s.m, s.k, s.p_placebo, s.p_holm) == (c.m, c.k, c.p_placebo, c.p_holm)


def test_a_wider_window_never_loses_a_match_and_a_higher_threshold_never_adds_a_minimum(grid):
    rows = list(zip(grid.claim, grid.window_kmh, grid.prominence_factor, grid.m, grid.k, strict=True))
    for claim in set(grid.claim):
        for factor in (1.0, 3.0):
            ks = [k for c, w, f, m, k in rows if c == claim and f == factor]
            assert ks == sorted(ks)
        if "pooled" not in claim:  # one curve: the minima at a higher threshold are a subset
            for w in (1.0, 3.0, 5.0):
                ms = [m for c, w_, f, m, k in rows if c == claim and w_ == w]
                assert ms == sorted(ms, reverse=True)


def test_each_setting_of_the_grid_is_holm_adjusted_on_its_own(grid):
    for start in range(0, len(grid.claim), 5):  # rows: claims within a setting
        block = slice(start, start + 5)
        assert len(set(grid.claim[block])) == 5 and len(set(grid.window_kmh[block])) == 1
        np.testing.assert_allclose(grid.p_holm[block], evidence.holm_adjust(grid.p_placebo[block]))
    summary = grid.summary()
    assert summary["settings"] == [6] * 5 and summary["claim"] == list(dict.fromkeys(grid.claim))
    held = grid.settings_held()
    assert list(held) == [grid.label[c] for c in summary["claim"]]
    assert [f"{h} of {n}" for h, n in held.values()] == summary["survives in"]


def test_a_speed_range_of_the_grid_is_the_placebo_test_of_the_minima_inside_it():
    from railride.analysis import local_minima
    from railride.results.results import fig10_data

    s = match.match_sensitivity_data(
        V, windows_kmh=None, prominence_factors=[1.0], speed_ranges_kmh=[(50.0, 250.0)], n_draws=300
    )
    d10 = fig10_data(V)
    x = local_minima(d10.speed_kmh, d10.curve("C", "bending"), min_prominence=0.3).x
    x = x[x >= 50.0]
    t = evidence.placebo_test(V, [8.0], x, 2.0, (50.0, 250.0), exclusion=s.exclusion[3], n_draws=300)
    assert (s.m[3], s.k[3], s.p_placebo[3], s.speed_range_kmh[3]) == (t.m, t.k, t.p_value, (50.0, 250.0))
    table = s.table("speeds")
    assert list(table) == ["claim", "50–250 km/h"] and table["claim"][3] == "PSD at C, bending (Fig. 10c)"
    with pytest.raises(ValueError, match="within"):
        match.match_sensitivity_data(V, speed_ranges_kmh=[(10.0, 250.0)], n_draws=100)
    with pytest.raises(TypeError, match="pair"):
        match.match_sensitivity_data(V, speed_ranges_kmh=[50.0], n_draws=100)


def test_the_window_table_has_one_column_per_window_and_marks_the_claims_that_hold(grid):
    with pytest.raises(ValueError, match="prominence"):
        grid.table("window")  # two prominence thresholds per claim: not one table
    s = match.match_sensitivity_data(V, windows_kmh=[1.0, 3.0], prominence_factors=[1.0], n_draws=300)
    t = s.table("window")
    assert list(t) == ["claim", "1 km/h", "3 km/h"]
    for i, (w, ok) in enumerate(zip(s.window_kmh, s.survives, strict=True)):
        cell = t[f"{w:.0f} km/h"][i % 5]
        assert cell.startswith(f"{s.k[i]}/{s.m[i]}, ") and cell.endswith("✓") == ok


def test_a_placebo_setting_of_the_grid_is_the_placebo_test_with_that_setting():
    s = match.match_sensitivity_data(
        V, windows_kmh=None, prominence_factors=[1.0], scale_ranges=((0.5, 2.0),), exclusions=[0.0], n_draws=300
    )
    from railride.analysis import local_minima
    from railride.results.results import fig10_data

    c = match.match_claims_data(V, n_draws=300)
    d10 = fig10_data(V)
    x = local_minima(d10.speed_kmh, d10.curve("C", "bounce"), min_prominence=0.3).x
    t = evidence.placebo_test(V, [1.17], x, 2.0, scale_range=(0.5, 2.0), exclusion=0.0, n_draws=300)
    assert (s.p_placebo[0], s.scale_range[0], s.exclusion[0]) == (t.p_value, (0.5, 2.0), 0.0)
    assert t.p_value != c.p_placebo[0]


def test_the_tables_by_the_placebos_own_settings_are_the_placebo_test_with_each_setting():
    from railride.analysis import local_minima
    from railride.results.results import fig10_data

    x = local_minima(fig10_data(V).speed_kmh, fig10_data(V).curve("C", "bounce"), min_prominence=0.3).x
    by_band = match.match_sensitivity_data(V, windows_kmh=None, prominence_factors=[1.0], exclusions=[0.0, 0.03],
                                           n_draws=300)  # fmt: skip
    by_scales = match.match_sensitivity_data(V, windows_kmh=None, prominence_factors=[1.0],
                                             scale_ranges=((0.8, 1.25), (0.5, 2.0)), n_draws=300)  # fmt: skip
    band, scales = by_band.table("exclusion"), by_scales.table("scales")
    assert list(band) == ["claim", "none excluded", "|ln s| ≤ 0.03"] and list(scales) == [
        "claim",
        "s 0.8–1.25",
        "s 0.5–2",
    ]
    for table, column, kwargs in (
        (band, "none excluded", {"exclusion": 0.0}),
        (scales, "s 0.5–2", {"scale_range": (0.5, 2.0)}),
    ):
        t = evidence.placebo_test(V, [1.17], x, 2.0, n_draws=300, **kwargs)
        assert table[column][0].startswith(f"{t.k}/{t.m}, ")
    assert by_band.exclusion[0] == 0.0  # the rows of the first setting come first
    assert band["none excluded"][0].endswith("✓") == by_band.survives[0]
    with pytest.raises(ValueError, match="by must be one of"):
        by_band.table("seed")


def test_the_placebo_distribution_is_the_histogram_of_the_placebo_counts(claims):
    for i in range(len(claims.claim)):
        d = match.placebo_distribution_data(claims, i)
        t = claims.tests[i]
        np.testing.assert_allclose(d.share * t.n_draws, [np.sum(t.k_placebo == c) for c in range(t.m + 1)])
        assert d.p_value == pytest.approx((d.share[d.k :].sum() * d.n_draws + 1) / (d.n_draws + 1))
    assert match.placebo_distribution_data(claims, claims.claim[2]).claim == claims.claim[2]
    with pytest.raises(ValueError, match="no claim"):
        match.placebo_distribution_data(claims, "Fig. 99")
    with pytest.raises(TypeError, match="MatchClaims"):
        match.placebo_distribution_data({"claim": []}, 0)
    with pytest.raises(TypeError, match="position"):
        match.placebo_distribution_data(claims, 1.0)


def test_the_placebo_plot_draws_into_the_given_axes_and_returns_what_it_drew(claims):
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2)
    before = plt.get_fignums()
    d = match.placebo_distribution_data(claims, 4)
    drawn = ft.plot_placebo_distribution(d, ax=axes[1])
    assert drawn.ax is axes[1] and plt.get_fignums() == before and not axes[0].patches
    np.testing.assert_allclose([b.get_height() for b in drawn.bars], d.share)
    assert drawn.observed.get_xdata()[0] == d.k and drawn.ax.get_xlabel() and drawn.ax.get_ylabel()
    plt.close(fig)


def test_the_placebo_plot_changes_no_global_style(claims):
    import matplotlib.pyplot as plt

    rc = dict(matplotlib.rcParams)
    drawn = ft.plot_placebo_distribution(match.placebo_distribution_data(claims, 0))
    assert dict(matplotlib.rcParams) == rc
    assert drawn.ax.figure.get_facecolor()[:3] == (1.0, 1.0, 1.0)  # the house style, inside its context
    plt.close(drawn.ax.figure)


def test_index_comparison_counts_minima_and_rank_correlation():
    from scipy.stats import spearmanr

    from railride.analysis import local_minima

    ic = rt.index_comparison_data(V, np.arange(20.0, 250.01, 2.0))
    s = rt.index_comparison_summary(ic)
    assert s.spearman[2] == pytest.approx(spearmanr(ic.w_z[2], ic.n_mvz[2]).statistic)
    assert s.minima_w_z[0] == len(local_minima(ic.speed_kmh, ic.w_z[0], log=False))
    assert 0 <= s.share_same_point_order <= s.share_same_top_point <= 1


def test_the_placebo_figure_has_one_panel_per_claim_titled_with_its_count(claims):
    fig = ft.plot_placebo_distributions(claims)
    assert len(fig.axes) == len(claims.claim)
    for ax, label, k, m in zip(fig.axes, claims.label, claims.k, claims.m, strict=True):
        assert ax.get_title().startswith(f"{label}: {k} of {m}, p = ")
    matplotlib.pyplot.close(fig)


def test_the_maps_and_the_placebo_plot_use_the_shared_equation_style():
    from railride.figures.filtering import EQUATION_STYLE

    fig = ft.plot_psd_map(maps.psd_map(V, np.arange(20.0, 250.1, 5.0), [1.0, 2.0, 8.0]), maps.filtering_lines(V, 5))
    for line in fig.axes[0].get_lines():
        eq = int(line.get_label()[5:7]) if line.get_label().startswith("eq.") else None
        if eq is not None:
            assert (line.get_color(), line.get_linestyle()) == (EQUATION_STYLE[eq][0], EQUATION_STYLE[eq][1])
    assert {t.get_text() for t in fig.legends[0].get_texts()} == {"eq. (30)", "eq. (31)"}
    matplotlib.pyplot.close(fig)


def test_every_figure_of_the_chapter_is_registered_for_the_legibility_test():
    from railride.catalogue import BOOK_FIGURES

    assert {
        "trust-standard",
        "trust-rms5",
        "trust-sperling",
        "trust-placebo",
        "trust-psd-map",
        "trust-comfort-map",
    } <= set(BOOK_FIGURES)


def test_plots_return_labelled_figures(sweep):
    figs = [
        ft.plot_standard_vs_gaussian(sweep),
        ft.plot_rms_distribution(sweep, 250.0, "B2"),
        ft.plot_rough_share(rs.rough_share_data(V, 250.0, n_realisations=10), "B1"),
        ft.plot_index_comparison(rt.index_comparison_data(V, [50.0, 100.0, 150.0])),
        ft.plot_psd_map(maps.psd_map(V, [50.0, 100.0, 150.0], [1.0, 2.0, 8.0]), maps.filtering_lines(V, 5)),
        ft.plot_comfort_bending_map(
            maps.comfort_bending_map(V, np.arange(50.0, 80.1, 5.0), [7.5, 8.5]), maps.filtering_lines(V, 5)
        ),
    ]
    for fig in figs:
        assert isinstance(fig, Figure)
        for ax in fig.axes:
            if ax.get_label() == "<colorbar>":
                continue
            assert ax.get_xlabel() or ax.get_ylabel()
        matplotlib.pyplot.close(fig)


def test_the_rough_share_figure_is_legible_on_a_phone():
    # the book's other figures are checked by tests/book/test_figures_legible.py from the catalogue
    from legibility import problems

    fig = ft.plot_rough_share(rs.rough_share_data(V, 250.0, checks=[TRACKS["short"]], n_realisations=20, seed=7))
    assert not problems(fig)
    matplotlib.pyplot.close(fig)


def test_the_comfort_map_divided_by_its_running_mean_is_one_where_the_index_rises_steadily():
    v = np.arange(40.0, 100.0 + 1e-9, 1.0)
    steady = maps.ComfortBendingMap(v, np.array([8.0]), np.broadcast_to(0.01 * v, (3, 1, v.size)).copy(), "low")
    inner = steady.detrended(30.0)[..., 15:-15]  # away from the ends, the running mean of a line is the line
    np.testing.assert_allclose(inner, 1.0, rtol=1e-12)
    with pytest.raises(ValueError, match="trend_kmh"):
        steady.detrended(-1.0)
