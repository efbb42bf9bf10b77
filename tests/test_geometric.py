"""Geometric filtering velocities (eqs. 28-31) against the wheelset kinematics they come from."""

import numpy as np
import pytest

import railride as rr

V = rr.PAPER_VEHICLE


def _phases(f_hz, speed_kmh):
    """exp(i omega d_j / V) for wheelsets 1-4: the input each wheelset sees from one harmonic."""
    return np.exp(2j * np.pi * f_hz * np.array(V.wheelset_offsets) / (speed_kmh / 3.6))


# combination of the four wheelset inputs that each equation filters (must vanish at its velocities)
_COMBINATIONS = {
    28: lambda p: p[0] + p[1],  # bounce of the front bogie's wheelset plane
    29: lambda p: p[0] - p[1],  # pitch of that plane
    30: lambda p: (p[0] + p[1]) + (p[2] + p[3]),  # symmetrical bounce of the two planes
    31: lambda p: (p[0] + p[1]) - (p[2] + p[3]),  # antisymmetrical bounce
}


@pytest.mark.parametrize("f_hz", [1.17, 1.53, 8.0])
def test_each_filtering_velocity_cancels_the_motion_it_is_said_to_filter(f_hz):
    for fam in rr.filtering_velocities(V, f_hz, n_max=15):
        for speed in fam.speed_kmh:
            assert abs(_COMBINATIONS[fam.equation](_phases(f_hz, speed))) < 1e-9


def test_carbody_wheelbase_pitch_combinations_vanish_with_their_bounce_partners():
    # eq. (30) also filters the antisymmetrical pitch, eq. (31) the symmetrical pitch (the paper's label fix)
    for fam in rr.filtering_velocities(V, 8.0):
        for speed in fam.speed_kmh:
            p = _phases(8.0, speed)
            antisym_pitch = (p[0] - p[1]) + (p[2] - p[3])
            sym_pitch = (p[0] - p[1]) - (p[2] - p[3])
            assert abs(antisym_pitch if fam.equation == 30 else sym_pitch if fam.equation == 31 else 0) < 1e-9


def test_families_have_the_papers_equation_numbers_labels_and_counts():
    fams = rr.filtering_velocities(V, 8.0, n_max=15)
    assert [f.equation for f in fams] == [28, 29, 30, 31]
    assert [len(f.n) for f in fams] == [16, 15, 16, 15]
    assert fams[3].motions == "antisymmetrical bounce and symmetrical pitch"
    for f in fams:
        assert np.all(np.diff(f.speed_kmh) < 0)


def test_velocities_scale_with_frequency():
    a = rr.filtering_velocities(V, 2.0)
    b = rr.filtering_velocities(V, 6.0)
    for fa, fb in zip(a, b, strict=True):
        np.testing.assert_allclose(fb.speed_kmh, 3 * fa.speed_kmh)


@pytest.mark.parametrize(
    ("f_hz", "n_max", "message"),
    [
        (0.0, 15, "f_hz"),
        (-1.0, 15, "f_hz"),
        (1e308, 15, "above the largest accepted frequency"),
        (1e-9, 15, "below the smallest accepted frequency"),
        (8.0, 0, "n_max"),
        (8.0, 10**8, "n_max"),
    ],
)
def test_bad_filtering_input_is_refused(f_hz, n_max, message):
    with pytest.raises(ValueError, match=message):
        rr.filtering_velocities(V, f_hz, n_max)


@pytest.mark.parametrize(
    ("f_hz", "n_max", "message"),
    [([1.17, 1.53], 15, "single real number"), ("8", 15, "f_hz"), (8.0, 2.5, "n_max"), (8.0, True, "n_max")],
)
def test_filtering_input_of_the_wrong_type_is_a_type_error(f_hz, n_max, message):
    with pytest.raises(TypeError, match=message):
        rr.filtering_velocities(V, f_hz, n_max)
