"""Every accepted size fits the memory budget and is checked before anything is allocated; every public function
refuses an argument of the wrong type with ``TypeError``, as the book's page "What railride refuses" says.

The sizes beyond the bounds are refused at once (the tests run in milliseconds where the unbounded calls took
minutes and gigabytes); the bounds themselves are measured, not asserted here (no wall-clock limits in tests):
see the constants of ``railride._checks`` and ``railride.standard``.
"""

from __future__ import annotations

from decimal import Decimal

import numpy as np
import pytest

import railride as rr
from railride import _checks, catalogue
from railride import standard as st
from railride import synthesis as syn
from railride.results import maps
from railride.results import results as rres
from railride.results import standard as rs
from railride.sensitivity import comfort_sweep, value_for_index
from railride.sperling import sperling_index

V = rr.PAPER_VEHICLE


@pytest.fixture(scope="module")
def transfer():
    return rr.point_transfer(V, rr.comfort_grid())


# -- bounded by what the machine can carry -----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("call", "phrase"),
    [
        (lambda: rr.comfort_index(V, 250.0, df_hz=1e-5), "df_hz must be at least 0.0001 Hz"),
        (lambda: sperling_index(V, 250.0, df_hz=1e-12), "df_hz must be at least 0.0001 Hz"),
        (lambda: rr.comfort_grid(df_hz=1e-5), "df_hz must be at least 0.0001 Hz"),
        (lambda: sperling_index(V, 250.0, df_hz=1e-4), r"grid of 295001 nodes .* more than the 200000"),
        (
            lambda: rr.comfort_index(
                V, 250.0, bands_hz={"C": (1e-4, 1e3), "B1": (0.5, 20.0), "B2": (0.5, 20.0)}, df_hz=1e-3
            ),  # fmt: skip
            r"grid of \d+ nodes",
        ),
        (lambda: rr.point_transfer(V, np.linspace(0.5, 20.0, 400_001)), "more than the 400000"),
        (lambda: rr.comfort_index(V, np.linspace(20.0, 250.0, 10**6)), "evaluations, more than"),
        (lambda: st.standard_comfort_index(V, 250.0, duration_s=1e6), "more than the 1048576 one record may hold"),
        (lambda: st.standard_comfort_index(V, 250.0, n_realisations=1000), "more than the 8388608 one call"),
        (lambda: st.standard_comfort_index(V, np.linspace(20, 250, 70)), "more than the 8388608 one call"),
        (lambda: syn.wheelset_inputs(V, 250.0, duration_s=1e6), "one record may hold"),
    ],
    ids=[
        "comfort df 1e-5",
        "sperling df 1e-12",
        "grid df 1e-5",
        "sperling 0.5-30 Hz at 1e-4",
        "a band to 1 kHz",
        "a transfer of 400 001 nodes",
        "a million speeds",
        "a record of 1e6 s",
        "1000 records",
        "70 speeds of 5 minutes",
        "wheelset inputs of 1e6 s",
    ],
)
def test_a_call_beyond_the_memory_budget_is_refused_before_anything_is_allocated(call, phrase):
    with pytest.raises(ValueError, match=phrase):
        call()


def test_the_psd_and_the_frf_are_bounded_by_the_evaluations_of_one_call(transfer):
    speeds = np.linspace(20.0, 250.0, _checks.MAX_EVALUATIONS // transfer.f_hz.size + 1)
    for call in (rr.acceleration_psd, lambda t, s: t.frf(s)):
        with pytest.raises(ValueError, match="evaluations, more than"):
            call(transfer, speeds)


def test_the_psd_is_computed_in_blocks_that_give_the_same_numbers(transfer):
    # more speeds than one block: the blocked evaluation equals the speed-by-speed one
    speeds = np.linspace(20.0, 250.0, 3 * (2**20 // transfer.f_hz.size) + 7)
    psd = rr.acceleration_psd(transfer, speeds)
    for i in (0, 2144, speeds.size - 1):
        np.testing.assert_array_equal(psd[i], rr.acceleration_psd(transfer, speeds[i]))


def test_the_finest_accepted_step_is_solved_and_agrees_with_the_default(paper_vehicle):
    bands = {"C": (0.5, 4.0), "B1": (0.5, 4.0), "B2": (0.5, 4.0)}  # 35 000 nodes at 1e-4 Hz, then halved
    fine = rr.comfort_index(paper_vehicle, 250.0, df_hz=1e-4, bands_hz=bands)
    default = rr.comfort_index(paper_vehicle, 250.0, bands_hz=bands)
    np.testing.assert_allclose(list(fine.as_dict().values()), list(default.as_dict().values()), rtol=5e-4)


def test_a_large_transfer_is_solved_in_blocks_node_for_node_as_a_small_one(paper_vehicle):
    f = np.linspace(0.5, 20.0, 2 * _checks.SOLVE_BLOCK + 3)
    big = rr.point_transfer(paper_vehicle, f)
    for i in (0, _checks.SOLVE_BLOCK, f.size - 1):
        np.testing.assert_allclose(
            big.h[:, :, i], rr.point_transfer(paper_vehicle, f[i : i + 1]).h[:, :, 0], rtol=1e-13
        )


# -- types -------------------------------------------------------------------------------------------------------

NOT_A_SPEED = [True, np.bool_(True), Decimal("250"), "250", None, memoryview(b"x"), b"250", 250 + 0j,
               np.ma.masked_array([250.0], mask=[True])]  # fmt: skip
NOT_A_VEHICLE = ["paper", None, {"carbody_mass": 34e3}, 42]


def _speed_calls(transfer):
    return {
        "comfort_index": lambda s: rr.comfort_index(V, s),
        "comfort_index (transfer)": lambda s: rr.comfort_index(transfer, s),
        "rms_acceleration": lambda s: rr.rms_acceleration(transfer, s),
        "acceleration_psd": lambda s: rr.acceleration_psd(transfer, s),
        "sperling_index": lambda s: sperling_index(transfer, s),
        "standard_comfort_index": lambda s: st.standard_comfort_index(V, s, duration_s=5.0),
        "wheelset_inputs": lambda s: syn.wheelset_inputs(V, s, duration_s=5.0),
        "weighted_sigma": lambda s: st.weighted_sigma(transfer, s, band_hz=(0.5, 10.0)),
        "fig09_data": lambda s: rres.fig09_data(V, speeds_kmh=s, f_hz=[1.0]),
        "fig12_data": lambda s: rres.fig12_data(V, speeds_kmh=s),
        "comfort_sweep": lambda s: comfort_sweep(V, "bending_damping_ratio", [0.02], speed_kmh=s),
        "standard_sweep_data": lambda s: rs.standard_sweep_data(V, s, n_realisations=1, duration_s=5.0),
    }


@pytest.mark.parametrize("speed", NOT_A_SPEED, ids=[type(s).__name__ for s in NOT_A_SPEED])
def test_a_speed_of_the_wrong_type_is_a_type_error_naming_it_everywhere(speed, transfer):
    for name, call in _speed_calls(transfer).items():
        if speed is None and name == "fig12_data":
            continue  # None is its default: the speeds of the figure
        with pytest.raises(TypeError, match="speed") as info:
            call(speed)
        assert "nan" not in str(info.value), (name, info.value)


@pytest.mark.parametrize("vehicle", NOT_A_VEHICLE, ids=[type(v).__name__ for v in NOT_A_VEHICLE])
def test_an_argument_that_is_not_a_vehicle_is_a_type_error_everywhere(vehicle):
    calls = [
        lambda: rr.comfort_index(vehicle, 250.0),
        lambda: st.standard_comfort_index(vehicle, 250.0, duration_s=5.0),
        lambda: syn.wheelset_inputs(vehicle, 250.0, duration_s=5.0),
        lambda: st.window_statistics(vehicle, 250.0, band_hz=(0.5, 20.0)),
        lambda: st.weighted_sigma(vehicle, 250.0, band_hz=(0.5, 20.0)),
        lambda: sperling_index(vehicle, 250.0),
        lambda: maps.psd_map(vehicle, [100.0, 200.0], [1.0, 2.0]),
        lambda: maps.comfort_bending_map(vehicle, [100.0, 200.0], [7.0, 8.0]),
        lambda: maps.filtering_lines(vehicle),
        lambda: comfort_sweep(vehicle, "carbody_mass", [34e3]),
        lambda: value_for_index(vehicle, "carbody_mass", "C", 1.9, (3e4, 4e4)),
        lambda: rr.response.accepted_vehicle(vehicle),
    ] + [lambda item=item: item.data(vehicle) for item in catalogue.PAPER_FIGURES.values()]
    if vehicle is not None:  # None is comfort_grid's default: a grid without a vehicle
        calls.append(lambda: rr.comfort_grid(vehicle=vehicle))
    for call in calls:
        with pytest.raises(TypeError, match="(vehicle|model) must be a Vehicle"):
            call()


@pytest.mark.parametrize(
    ("kwargs", "phrase"),
    [
        ({"seed": 1.0}, "seed must be a whole number"),
        ({"seed": np.bool_(True)}, "seed must be a whole number"),
        ({"seed": "0"}, "seed must be a whole number"),
        ({"random_amplitudes": "no"}, "random_amplitudes must be True or False"),
        ({"random_amplitudes": 1}, "random_amplitudes must be True or False"),
        ({"realisation": 0.0}, "realisation must be a whole number"),
        ({"duration_s": Decimal("5")}, "duration_s must be a single real number"),
        ({"f_max_hz": "40"}, "f_max_hz must be a single real number"),
    ],
)
def test_the_standard_methods_inputs_of_the_wrong_type_are_type_errors(kwargs, phrase):
    with pytest.raises(TypeError, match=phrase):
        syn.wheelset_inputs(V, 100.0, **{"duration_s": 5.0, **kwargs})


@pytest.mark.parametrize(
    "call",
    [
        lambda: rr.comfort_index(V, 250.0, df_hz=True),
        lambda: rr.comfort_index(V, 250.0, df_hz="0.04"),
        lambda: sperling_index(V, 250.0, df_hz=Decimal("0.04")),
        lambda: sperling_index(V, 250.0, band_hz="0.5-30"),
        lambda: rr.weighting_gain(1.0, which=2),
        lambda: st.window_statistics(V, 250.0, band_hz=(0.5, 20.0), q="0.95"),
        lambda: st.percentile_95(["a", "b"]),
        lambda: st.window_rms("signal", 400.0),
        lambda: comfort_sweep(V, 3, [1.0]),
        lambda: value_for_index(V, "carbody_mass", 1, 1.9, (3e4, 4e4)),
        lambda: value_for_index(V, "carbody_mass", "C", "1.9", (3e4, 4e4)),
        lambda: rres.fig13_data(V, bending_hz=["7"]),
        lambda: rres.fig11_data(V, spectrum_speed_kmh=[250.0]),
    ],
)
def test_other_arguments_of_the_wrong_type_are_type_errors(call):
    with pytest.raises(TypeError):
        call()


def test_speed_none_is_reported_as_none_not_as_nan():
    with pytest.raises(TypeError, match="got None"):
        st.standard_comfort_index(V, None)
