"""The trust chapter's data and figure functions: numbers against independent computations, figures labelled."""

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

import railride as rr  # noqa: E402
from railride import maps  # noqa: E402
from railride.figures import trust as ft  # noqa: E402

V = rr.PAPER_VEHICLE


@pytest.fixture(scope="module")
def sweep():
    return ft.standard_sweep_data(V, [100.0, 250.0], n_realisations=2, duration_s=30.0)


def test_ranking_orders_points_by_decreasing_value():
    assert ft.ranking({"C": 1.0, "B1": 3.0, "B2": 2.0}) == "B1 > B2 > C"


def test_standard_summary_ratio_factorises_into_scatter_band_and_gaussian_factor(sweep):
    s = ft.standard_summary(sweep, V)
    n_mv, n_mvz = sweep.n_mv(), sweep.n_mvz()
    assert s["ratio_mean"] == pytest.approx(float((n_mv / n_mvz[..., None]).mean()))
    # N_MV / N_MVZ = (a_P95 / sigma) (sigma / sigma_paper) / 1.645 holds case by case; check it on the means loosely
    assert s["ratio_mean"] == pytest.approx(
        s["p95_over_sigma_mean"] * s["band_factor_mean"] / s["gauss_factor"], rel=0.05
    )
    assert 0 <= s["n_classes_differ"] <= s["n_cases"] == 6


def test_sensitivity_base_case_is_the_comfort_index_and_reversal_swaps_b1_b2():
    s = ft.sensitivity_250_data(V)
    ci = rr.comfort_index(V, 250.0)
    assert (s.C[0], s.B1[0], s.B2[0]) == pytest.approx((ci.C, ci.B1, ci.B2), rel=1e-12)
    i = s.case.index("running backwards")
    assert (s.B1[i], s.B2[i], s.C[i]) == pytest.approx((ci.B2, ci.B1, ci.C), rel=1e-9)
    assert set(s.columns()) >= {"case", "C", "B1", "B2", "ranking"}


def test_match_claims_rows_are_match_tests_of_the_recomputed_minima():
    mc = ft.match_claims_data(V, n_draws=500)
    assert len(mc.claim) == 5 and all(0 < p <= 1 for p in mc.p_binomial)
    assert all(0 <= k <= m for k, m in zip(mc.k, mc.m, strict=True))
    assert mc.expected == pytest.approx([m * r for m, r in zip(mc.m, mc.rate, strict=True)])


def test_index_comparison_counts_minima_and_rank_correlation():
    ic = ft.index_comparison_data(V, np.arange(20.0, 250.01, 2.0))
    s = ft.index_comparison_summary(ic)
    assert all(-1 <= s[f"spearman_{p}"] <= 1 for p in rr.POINTS)
    assert 0 <= s["share_same_point_order"] <= s["share_same_top_point"] <= 1


def test_plots_return_labelled_figures(sweep):
    figs = [
        ft.plot_standard_vs_gaussian(sweep),
        ft.plot_rms_distribution(sweep, 250.0, "B2"),
        ft.plot_index_comparison(ft.index_comparison_data(V, [50.0, 100.0, 150.0])),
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
