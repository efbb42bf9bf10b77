"""The paper's published numbers (railride/data/published.toml), each against ours with its stated tolerance."""

import pytest

from railride import paper

ENTRIES = paper.published_values()
TIGHT = 0.03


@pytest.mark.parametrize("entry", ENTRIES, ids=[e.id for e in ENTRIES])
def test_published_value_is_reproduced_within_its_tolerance(entry):
    result = paper.compare(entry, paper.reproduce(entry.id))
    assert result.passed, (
        f"{entry.id} ({entry.where}): paper {entry.value:g} {entry.unit}, ours {result.ours:.6g}, "
        f"deviation {100 * result.deviation:+.2f} % beyond {100 * entry.rel_tol:.1f} %"
    )


@pytest.mark.parametrize("entry", ENTRIES, ids=[e.id for e in ENTRIES])
def test_tolerances_are_tight_and_every_known_deviation_is_explained(entry):
    assert entry.rel_tol <= TIGHT, f"{entry.id}: tolerance {entry.rel_tol} is not tight"
    if entry.known_deviation is not None:
        assert len(entry.reason) > 40, f"{entry.id}: a known deviation needs its reason"


@pytest.mark.parametrize("entry", [e for e in ENTRIES if e.known_deviation is not None], ids=lambda e: e.id)
def test_every_recorded_deviation_in_the_toml_lies_beyond_the_tight_tolerance(entry):
    # The TOML's own numbers: a recorded deviation is one no tight tolerance would pass (an upper bound: exceeded).
    # That the computed value still shows it is the first test's check (compare() with the known deviation fails
    # a value that a fix brought back to the paper, so the note cannot go stale).
    if entry.comparison == "upper_bound":
        assert entry.known_deviation > 0
    else:
        assert abs(entry.known_deviation) > TIGHT


def test_every_published_value_has_a_reproduction_and_location():
    for e in ENTRIES:
        assert e.where and e.quantity and e.unit
        assert e.comparison in {"value", "upper_bound", "majority"}
    assert len({e.id for e in ENTRIES}) == len(ENTRIES)


def test_comparison_fails_outside_the_tolerance():
    entry = paper.Published("x", "q", 2.0, "-", "nowhere", "value", 0.01)
    assert paper.compare(entry, 2.01).passed
    assert not paper.compare(entry, 2.1).passed
    bound = paper.Published("y", "q", 50.0, "km/h", "nowhere", "upper_bound", 0.0)
    assert paper.compare(bound, 49.0).passed and not paper.compare(bound, 50.5).passed
    known = paper.Published("z", "q", 2.0, "-", "nowhere", "value", 0.01, "a reason", known_deviation=0.1)
    assert paper.compare(known, 2.2).passed
    assert not paper.compare(known, 2.0).passed  # back at the paper's value: the note is now wrong
    assert not paper.compare(known, 2.3).passed


def test_assert_reproduced_raises_with_the_deviation_for_a_wrong_vehicle():
    from railride import PAPER_VEHICLE

    soft = PAPER_VEHICLE.replace(secondary_vertical_stiffness=0.6e6)
    with pytest.raises(AssertionError, match="f_bounce: ours"):
        paper.assert_reproduced("f_bounce", vehicle=soft)


def test_unknown_published_id_is_refused():
    with pytest.raises(ValueError, match="no published value"):
        paper.reproduce("n_mv_D_250")
