"""The weight of the evidence: chance rates and match tests against closed forms."""

import numpy as np
import pytest
from scipy.stats import binom

import railride as rr
from railride.evidence import chance_rate, match_test, velocities_in_range


def test_one_interior_velocity_covers_twice_the_window():
    assert chance_rate([100.0], 3.0, (20.0, 250.0)) == pytest.approx(6.0 / 230.0)


def test_a_velocity_at_the_edge_covers_only_the_part_inside():
    assert chance_rate([20.0], 3.0, (20.0, 250.0)) == pytest.approx(3.0 / 230.0)
    assert chance_rate([18.0], 3.0, (20.0, 250.0)) == pytest.approx(1.0 / 230.0)
    assert chance_rate([300.0], 3.0, (20.0, 250.0)) == 0.0


def test_overlapping_windows_are_counted_once():
    assert chance_rate([100.0, 102.0], 3.0, (20.0, 250.0)) == pytest.approx(8.0 / 230.0)
    assert chance_rate(np.arange(20.0, 251.0, 1.0), 3.0, (20.0, 250.0)) == pytest.approx(1.0)


def test_chance_rate_of_the_paper_families_equals_the_share_of_a_fine_speed_grid():
    # second method: the share of 2.3 million evenly spaced speeds within 3 km/h of some predicted velocity
    v = velocities_in_range(rr.PAPER_VEHICLE, [1.17, 1.53, 8.0], margin_kmh=3.0)
    grid = np.linspace(20.0, 250.0, 2_300_001)
    j = np.clip(np.searchsorted(v, grid), 1, v.size - 1)
    near = np.minimum(np.abs(grid - v[j - 1]), np.abs(grid - v[j])) <= 3.0
    assert chance_rate(v, 3.0) == pytest.approx(near.mean(), abs=1e-5)
    assert chance_rate(v, 3.0) > 0.3  # a large share of all speeds matches by chance


def test_velocities_in_range_misses_none_of_the_filtering_velocities():
    v = velocities_in_range(rr.PAPER_VEHICLE, [8.0], (20.0, 250.0))
    ref = np.concatenate([fam.speed_kmh for fam in rr.filtering_velocities(rr.PAPER_VEHICLE, 8.0, 2000)])
    np.testing.assert_allclose(v, np.sort(ref[(ref >= 20.0) & (ref <= 250.0)]))


def test_binomial_p_value_is_the_tail_of_the_closed_form():
    t = match_test([50.0, 120.0, 180.0], [50.5, 119.0, 200.0], 3.0, (20.0, 250.0), n_draws=1000)
    rate = 18.0 / 230.0
    assert t.rate == pytest.approx(rate)
    assert t.k == 2 and t.expected == pytest.approx(3 * rate)
    assert t.p_binomial == pytest.approx(binom.sf(1, 3, rate))


def test_resampled_p_value_agrees_with_the_binomial_one():
    v = velocities_in_range(rr.PAPER_VEHICLE, [8.0], margin_kmh=3.0)
    minima = np.array([25.0, 40.0, 66.0, 90.0, 130.0, 160.0, 200.0, 230.0])
    t = match_test(minima, v, 3.0, n_draws=40_000, seed=1)
    se = np.sqrt(t.p_binomial * (1 - t.p_binomial) / t.n_draws)
    assert abs(t.p_resampled - t.p_binomial) < 5 * se + 1 / t.n_draws


def test_minima_exactly_on_the_predictions_have_zero_mean_distance():
    t = match_test([50.0, 120.0], [50.0, 120.0], 3.0, n_draws=500)
    assert t.mean_distance_kmh == 0.0 and t.k == 2
    assert t.p_distance == pytest.approx(1 / 501)


def test_the_test_is_deterministic_for_a_seed():
    a = match_test([60.0, 70.0], [61.0], 3.0, n_draws=500, seed=4)
    b = match_test([60.0, 70.0], [61.0], 3.0, n_draws=500, seed=4)
    assert a == b


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"minima_kmh": []}, "at least one minimum"),
        ({"minima_kmh": [10.0]}, "within the range"),
        ({"velocities_kmh": []}, "at least one finite velocity"),
        ({"window_kmh": 0.0}, "window_kmh"),
        ({"n_draws": 10}, "n_draws"),
        ({"seed": -2}, "seed"),
        ({"speed_range_kmh": (250.0, 20.0)}, "lower edge < upper edge"),
    ],
)
def test_bad_inputs_are_refused(kwargs, message):
    args = {"minima_kmh": [100.0], "velocities_kmh": [101.0], "window_kmh": 3.0, **kwargs}
    with pytest.raises(ValueError, match=message):
        match_test(**args)


def test_psd_map_is_the_library_psd_rearranged_by_point():
    from railride.maps import psd_map

    m = psd_map(rr.PAPER_VEHICLE, [60.0, 180.0], [1.17, 1.53, 8.0])
    ref = rr.acceleration_psd(rr.point_transfer(rr.PAPER_VEHICLE, [1.17, 1.53, 8.0]), [60.0, 180.0])
    np.testing.assert_allclose(m.psd, np.moveaxis(ref, 1, 0), rtol=1e-12)


def test_filtering_lines_give_the_filtering_velocities_at_any_frequency():
    from railride.maps import filtering_lines

    lines = filtering_lines(rr.PAPER_VEHICLE, 15)
    for line, fam in zip(lines, rr.filtering_velocities(rr.PAPER_VEHICLE, 8.0, 15), strict=True):
        np.testing.assert_allclose(line.speed_kmh(8.0), fam.speed_kmh, rtol=1e-12)
        np.testing.assert_allclose(line.frequency_hz(fam.speed_kmh)[np.arange(fam.n.size), np.arange(fam.n.size)], 8.0)


def test_comfort_bending_map_row_is_the_comfort_index_of_that_vehicle():
    from railride.maps import comfort_bending_map

    m = comfort_bending_map(rr.PAPER_VEHICLE, [100.0, 250.0], [7.5, 9.0])
    ci = rr.comfort_index(rr.PAPER_VEHICLE.with_bending_frequency(9.0), [100.0, 250.0])
    np.testing.assert_allclose(m.n_mv[:, 1], [ci.C, ci.B1, ci.B2], rtol=1e-12)
    with pytest.raises(ValueError, match="ascending"):
        comfort_bending_map(rr.PAPER_VEHICLE, [250.0, 100.0], [7.5, 9.0])
