"""The comfort of a recorded ride: closed forms, the standard method's own chain as a second method, the model.

A sine gives ``6 |W(f)| A / sqrt 2``; the acceleration the standard method synthesises, read as a record, gives the
standard method's N_MV; the PSD of a synthesised record agrees with the model's; the filtering frequencies at a speed
are eqs. (28)-(31) solved for the frequency.
"""

from __future__ import annotations

import math
from decimal import Decimal

import numpy as np
import pytest

import railride as rr
from railride import simulation as sim
from railride import standard as st
from railride import synthesis as syn
from railride.geometric import filtering_frequencies
from railride.records import GRAVITY, make_record
from railride.ride import ride_comfort, synthesised_record
from railride.sperling import sperling_weighting
from railride.synthesis import ZONE_S
from railride.weighting import EN12299_WD, weighting_gain

V = rr.PAPER_VEHICLE


def _sine_record(f_hz, amplitude, *, rate=400.0, jitter=0.0, duration=ZONE_S, axis="z", seed=0):
    """A phone lying flat: gravity on z, a sine of ``amplitude`` at ``f_hz`` on ``axis``, stamps jittered."""
    rng = np.random.default_rng(seed)
    n = int(duration * rate) + 1
    t = (np.arange(n) + jitter * (rng.random(n) - 0.5)) / rate + jitter / (2 * rate)
    axes = {k: np.zeros(n) for k in "xyz"}
    axes["z"] = axes["z"] + GRAVITY
    axes[axis] = axes[axis] + amplitude * np.sin(2 * np.pi * f_hz * t)
    return make_record(t, {f"Acceleration {k} (m/s^2)": v for k, v in axes.items()})


@pytest.mark.parametrize(("f_hz", "rate", "jitter", "rtol"), [(2.0, 400.0, 0.0, 5e-3), (8.0, 400.0, 0.0, 5e-3),
                                                              (8.0, 100.0, 0.3, 1e-2)])  # fmt: skip
def test_a_vertical_sine_gives_6_wab_a_over_sqrt2_in_every_zone(f_hz, rate, jitter, rtol):
    # the digital W_ab is within 0.4 % of the analog gain; the spline from 100 Hz keeps 8 Hz within 0.1 %
    a = 0.3
    res = ride_comfort(_sine_record(f_hz, a, rate=rate, jitter=jitter, duration=2 * ZONE_S))
    expected = 6 * weighting_gain(f_hz, "ab") * a / math.sqrt(2)
    np.testing.assert_allclose(res.n_mv, expected, rtol=rtol)
    assert res.n_mv.size == 2 and res.standard_zone


def test_a_horizontal_sine_gives_6_wad_a_over_sqrt2_and_the_full_index_adds_the_axes_in_quadrature():
    a, f = 0.2, 1.5
    res = ride_comfort(_sine_record(f, a, axis="x"))
    expected = 6 * weighting_gain(f, "ab", EN12299_WD) * a / math.sqrt(2)
    np.testing.assert_allclose(res.n_mv_horizontal[0], expected, rtol=6e-3)  # the digital W_ad: 0.53 %
    np.testing.assert_allclose(res.n_mv_horizontal[1], 0.0, atol=1e-9)
    np.testing.assert_allclose(res.n_mv_full, np.sqrt(res.n_mv**2 + res.n_mv_horizontal[0] ** 2), rtol=1e-12)
    assert res.n_mv[0] < 1e-9  # nothing on z but gravity, which is removed


def test_sperlings_wz_of_a_sine_is_its_closed_form():
    # W_z = 4.42 (B(f)^2 a^2 / 2)^0.15 for a harmonic of amplitude a (m/s^2)
    a, f = 0.5, 4.0
    res = ride_comfort(_sine_record(f, a))
    expected = 4.42 * (sperling_weighting(f) ** 2 * a**2 / 2) ** 0.15
    np.testing.assert_allclose(res.w_z, expected, rtol=2e-3)


@pytest.fixture(scope="module")
def standard_zone():
    """One zone of the standard method's own synthesised acceleration at C (seed 7, 250 km/h) and its N_MV."""
    res = st.standard_comfort_index(V, 250.0, seed=7)
    inputs = syn.wheelset_inputs(V, 250.0, seed=7, duration_s=ZONE_S)
    a = sim.carbody_acceleration(sim.discrete_vehicle(V, 400.0), inputs)
    return res, a


def test_the_standard_methods_acceleration_read_as_a_record_gives_its_n_mv(standard_zone):
    # the same acceleration at C through `ride` (a record: filter started held, not periodic) and through the
    # standard method: the 5-s rms values agree once the filter's start is forgotten (time constant 0.6 s), and
    # the 95th percentile of the 60 values with them
    res, a = standard_zone
    t = np.arange(a.shape[1]) / 400.0
    record = make_record(t, {"Acceleration z (m/s^2)": GRAVITY + a[0]})
    ride = ride_comfort(record)
    assert ride.resampling.startswith("used as recorded") and ride.n_mv.size == 1
    np.testing.assert_allclose(ride.rms_5s[1:], res.rms_5s[0, 0, 1:], rtol=1e-4)
    np.testing.assert_allclose(ride.n_mv[0], res.C[0], rtol=1e-3)


def test_the_psd_of_a_synthesised_record_is_the_models_at_c():
    # a time-domain simulation, sampled at a phone's jittered stamps and resampled, against the frequency-domain
    # model: the band powers over 1-10 Hz agree within Welch's sampling spread (60 segments: about 4 % per band)
    rec = synthesised_record(V, 200.0, duration_s=600.0, noise_m_s2=0.0, seed=2)
    res = ride_comfort(rec, speed_kmh=200.0, vehicle=V)
    f, p = res.psd_f_hz, res.psd
    model = np.interp(f, res.model.f_hz, res.model.psd)
    for lo, hi in ((1.0, 2.0), (2.0, 5.0), (5.0, 10.0)):
        band = (f >= lo) & (f < hi)
        assert np.sum(p[band]) == pytest.approx(np.sum(model[band]), rel=0.12), (lo, hi)


def test_a_record_shorter_than_a_zone_is_refused_with_its_length_and_a_shorter_zone_is_called_non_standard():
    rec = _sine_record(2.0, 0.1, duration=100.0)
    with pytest.raises(ValueError, match=r"it holds 100.002 s, shorter than one zone of 300 s \(EN 12299\); zone_s"):
        ride_comfort(rec)
    res = ride_comfort(rec, zone_s=30.0)
    assert res.n_mv.size == 3 and not res.standard_zone and "NON-STANDARD" in res.summary()
    assert res.unused_s == pytest.approx(10.0 + 1 / 400.0)
    with pytest.raises(ValueError, match="whole number of 5-s windows"):
        ride_comfort(rec, zone_s=12.0)


def test_a_stop_at_a_station_leaves_the_sensor_noise_alone():
    noise = 0.01
    rec = synthesised_record(V, 160.0, duration_s=300.0, stop=(100.0, 60.0), noise_m_s2=noise, seed=1)
    standing = (rec.time_s > 105.0) & (rec.time_s < 155.0)
    z = rec.acceleration[rec.vertical]
    assert np.std(z[standing]) == pytest.approx(noise, rel=0.1)
    assert np.std(z[rec.time_s < 70.0]) > 5 * noise
    jitter = np.diff(rec.time_s) * 100.0
    assert 0.7 - 1e-9 <= jitter.min() and jitter.max() <= 1.3 + 1e-9 and rec.source.startswith("synthesised")


def test_the_filtering_frequencies_at_a_speed_are_eqs_28_to_31_solved_for_the_frequency():
    v = 160.0 / 3.6
    fams = {f.equation: f for f in filtering_frequencies(V, 160.0, f_max_hz=20.0)}
    a_b, a_c = V.a_b, V.a_c
    closed = {
        28: [(2 * n + 1) * v / (4 * a_b) for n in range(10)],
        29: [n * v / (2 * a_b) for n in range(1, 10)],
        30: [(2 * n + 1) * v / (4 * a_c) for n in range(40)],
        31: [n * v / (2 * a_c) for n in range(1, 40)],
    }
    for eq, values in closed.items():
        np.testing.assert_allclose(fams[eq].f_hz, [f for f in values if f <= 20.0], rtol=1e-12)
        # at each frequency the speed is a filtering velocity of that order
        for n, f in zip(fams[eq].n, fams[eq].f_hz, strict=True):
            fam = rr.filtering_velocities(V, f, max(int(n), 1))[eq - 28]
            assert fam.speed_kmh[list(fam.n).index(n)] == pytest.approx(160.0, rel=1e-12)


def test_a_vehicle_or_track_needs_a_speed_and_a_refused_vehicle_is_refused():
    rec = _sine_record(2.0, 0.1)
    with pytest.raises(ValueError, match="needs the running speed"):
        ride_comfort(rec, vehicle=V)
    with pytest.raises(ValueError, match="needs the running speed"):
        ride_comfort(rec, track="high")
    with pytest.raises(ValueError, match="unknown track quality"):
        ride_comfort(rec, speed_kmh=100.0, track="medium")
    with pytest.raises(ValueError, match="undamped"):
        ride_comfort(rec, speed_kmh=100.0, vehicle=V.replace(secondary_vertical_damping=0.0,
                                                             primary_vertical_damping=0.0))  # fmt: skip
    with pytest.raises(TypeError, match="record must be a Record"):
        ride_comfort("ride.csv")


def test_every_number_of_the_result_is_finite_and_its_json_is_strict():
    import json

    res = ride_comfort(synthesised_record(V, 120.0, duration_s=320.0, seed=3), speed_kmh=120.0, track="high")
    text = json.dumps(res.as_dict(), allow_nan=False)
    back = json.loads(text)
    assert back["N_MV"] == res.n_mv.tolist() and back["model_psd_track"] == "high"
    assert len(back["N_MV_full"]) == 1 and back["vertical"]["column"] == "Acceleration z (m/s^2)"


NOT_A_SPEED = [True, "160", Decimal("160"), 160 + 0j, [160.0]]
NOT_A_VEHICLE = ["paper", {"carbody_mass": 34e3}, 42]


@pytest.mark.parametrize("speed", NOT_A_SPEED, ids=[type(s).__name__ for s in NOT_A_SPEED])
def test_a_speed_of_the_wrong_type_is_a_type_error_naming_it(speed):
    rec = synthesised_record(V, 160.0, duration_s=5.0)
    from railride.profile import profile_comfort, synthesised_profile

    calls = [
        lambda: ride_comfort(rec, zone_s=5.0, speed_kmh=speed),
        lambda: synthesised_record(V, speed, duration_s=5.0),
        lambda: filtering_frequencies(V, speed),
        lambda: profile_comfort(synthesised_profile(100.0), speed),
    ]
    for call in calls:
        with pytest.raises(TypeError, match="speed_kmh"):
            call()


@pytest.mark.parametrize("vehicle", NOT_A_VEHICLE, ids=[type(v).__name__ for v in NOT_A_VEHICLE])
def test_an_argument_that_is_not_a_vehicle_is_a_type_error(vehicle):
    rec = synthesised_record(V, 160.0, duration_s=5.0)
    from railride.profile import profile_comfort, run_in_s, synthesised_profile

    calls = [
        lambda: ride_comfort(rec, zone_s=5.0, speed_kmh=160.0, vehicle=vehicle),
        lambda: synthesised_record(vehicle, 160.0, duration_s=5.0),
        lambda: filtering_frequencies(vehicle, 160.0),
        lambda: profile_comfort(synthesised_profile(100.0), 160.0, vehicle),
        lambda: run_in_s(vehicle),
    ]
    for call in calls:
        with pytest.raises(TypeError, match="vehicle must be a Vehicle"):
            call()
