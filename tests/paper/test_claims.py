"""The paper's claims as data: every claim is computed, judged by its recorded rule, and its verdict is what we found.

For the vehicle of Table 1 each claim's verdict must be the one recorded in ``data/claims/*.toml``
(``expected``) and, for a number that does not hold, its deviation the recorded ``known_deviation`` within the
claim's tolerance: a change in either direction is noticed. For other vehicles every claim is still computed; the
claims about Table 1's own numbers say they do not apply, the others are judged.
"""

from __future__ import annotations

import json
import math
import re

import pytest

import railride as rr
from railride import claims
from railride.claims import DEPENDS, FAILS, HOLDS, NOT_APPLICABLE, UNDECIDED, WITHIN, Claim, Evidence, Finding, judge
from railride.claims.readings import sensitivity

CLAIMS = claims.all_claims()
IDS = [c.id for c in CLAIMS]
KMH = 3.6


@pytest.fixture(scope="module")
def paper_verdicts(paper_claim_verdicts):
    return {v.claim.id: v for v in paper_claim_verdicts}


@pytest.fixture(scope="module")
def other_verdicts():
    vehicle = rr.PAPER_VEHICLE.replace(carbody_mass=1.12 * 34e3, carbody_inertia=1.12 * 1.96e6).with_bending_frequency(
        9.3
    )
    return vehicle, {v.claim.id: v for v in claims.evaluate(vehicle)}


# --------------------------------------------------------------------------- the data
def test_every_claim_has_a_unique_id_and_a_function_and_every_function_a_claim():
    assert len(IDS) == len(set(IDS))
    for c in CLAIMS:
        assert callable(claims.claim_function(c.id))


def test_the_published_numbers_of_the_paper_are_claims():
    numbers = {c.id for c in CLAIMS if c.paper is not None and c.criterion in ("value", "upper_bound")}
    for expected in ("f-bounce", "f-pitch", "ei-7hz", "v-eq30-pitch", "n-mv-c-250", "n-mv-b2-250"):
        assert expected in numbers


def test_every_claim_says_where_the_paper_makes_it_what_it_claims_and_how_it_is_computed():
    for c in CLAIMS:
        assert c.where and c.statement and c.computed and c.rule, c.id
        assert 2 <= c.section <= 6, c.id


def test_a_claim_that_does_not_hold_for_table_1_explains_why():
    for c in CLAIMS:
        if c.expected == FAILS:
            assert c.note, f"{c.id}: a claim recorded as not holding needs its note"


@pytest.mark.parametrize(
    ("fields", "message"),
    [
        ({"criterion": "roughly"}, "criterion must be one of"),
        ({"applies": "some"}, "applies must be one of"),
        ({"expected": "maybe"}, "expected must be one of"),
        ({"criterion": "upper_bound", "printed": ""}, "needs the paper's number as printed"),
        ({"printed": "about 1"}, "printed must be a number"),
        ({"paper": 2.0}, "disagree"),
        ({"criterion": "statement", "printed": ""}, "needs its criterion in words"),
        ({"criterion": "majority", "paper": 0.5}, "printed is for a value or a bound"),
        ({"known_deviation": 0.1}, "known_deviation is for a claim that does not hold"),
        ({"chapter": "appendix"}, "chapter must be one of"),
    ],
)
def test_a_malformed_claim_is_refused_with_the_field_named(fields, message):
    base = dict(
        id="x",
        chapter="filtering",
        section=4,
        where="w",
        statement="s",
        computed="c",
        criterion="value",
        expected=HOLDS,
        printed="1.0",
    )
    with pytest.raises(ValueError, match=message):
        Claim(**(base | fields))


# --------------------------------------------------------------------------- the rules, on findings made up here
def _claim(criterion: str, printed: str = "10.0", applies: str = "any") -> Claim:
    numbered = criterion in ("value", "upper_bound", "lower_bound")
    return Claim(
        id="t",
        chapter="filtering",
        section=4,
        where="w",
        statement="s",
        computed="c",
        criterion=criterion,
        expected=HOLDS,
        printed=printed if numbered else "",
        paper=0.5 if criterion == "majority" else None,
        applies=applies,
        criterion_text="t" if criterion == "statement" else "",
    )


@pytest.mark.parametrize(
    ("printed", "half"),
    [("1.91", 0.005), ("365", 0.5), ("30", 0.5), ("8", 0.5), ("2.42e9", 0.005e9), ("1.645", 0.0005), ("0.5e-3", 5e-5)],
)
def test_a_printed_number_is_good_to_half_its_last_digit(printed, half):
    assert claims.base.half_unit(printed) == pytest.approx(half)


@pytest.mark.parametrize(
    ("criterion", "ours", "status"),
    [
        ("value", 10.04, WITHIN),  # "10.0": half a unit of its last digit is 0.05
        ("value", 10.06, FAILS),
        ("value", 9.96, WITHIN),
        ("upper_bound", 9.0, HOLDS),
        ("upper_bound", 10.0, HOLDS),
        ("upper_bound", 10.04, WITHIN),
        ("upper_bound", 10.2, FAILS),
        ("lower_bound", 11.0, HOLDS),
        ("lower_bound", 9.96, WITHIN),
        ("lower_bound", 9.0, FAILS),
    ],
)
def test_a_number_is_judged_to_the_papers_printed_precision(criterion, ours, status):
    v = judge(_claim(criterion), Finding(ours), paper_vehicle=True)
    assert v.status == status
    assert v.deviation == pytest.approx(ours / 10.0 - 1)
    assert v.tolerance == pytest.approx(0.005)


def test_what_the_paper_leaves_open_widens_the_tolerance_for_its_vehicle_only():
    # ours moves from 10.1 to 10.3 over the unknown: 10.2 is 2 % off "10.0", within 0.5 % + 1 % only if widened
    found = Finding(10.14, spread=(10.04, 10.24))
    assert judge(_claim("value"), found, paper_vehicle=True).tolerance == pytest.approx(0.005 + 0.01)
    assert judge(_claim("value"), found, paper_vehicle=True).status == WITHIN
    assert judge(_claim("value"), found, paper_vehicle=False).status == FAILS  # another vehicle: its own, known


def test_the_ends_of_what_the_paper_leaves_open_keep_the_chapters_inputs():
    from railride.claims.registry import _unknown_ends

    ev = Evidence(rr.PAPER_VEHICLE, "high", bending_hz=[6.0, 8.0])
    ends = _unknown_ends(ev)
    ((name, span),) = rr.paper.UNKNOWNS.items()
    assert [getattr(e.vehicle, name) for e in ends] == list(span)
    assert all(e.track == "high" and e.bending_hz == (6.0, 8.0) for e in ends)


def test_most_means_more_than_half():
    c = _claim("majority")
    assert judge(c, Finding(0.51), True).status == HOLDS
    assert judge(c, Finding(0.5), True).status == FAILS


def test_a_statement_is_judged_by_its_function():
    c = _claim("statement")
    assert judge(c, Finding(None, "found", holds=True), True).status == HOLDS
    assert judge(c, Finding(None, "found", holds=False), True).status == FAILS
    with pytest.raises(ValueError, match="must say whether it holds"):
        judge(c, Finding(None), True)


def test_a_test_that_cannot_decide_says_so_with_its_reason_whatever_the_criterion():
    for criterion in ("statement", "value", "majority"):
        v = judge(_claim(criterion), Finding(None, undecided="too few minima"), True)
        assert v.status == UNDECIDED and not v.holds
        assert "too few minima" in v.text


def test_readings_that_disagree_make_the_verdict_depend_on_the_reading():
    c = _claim("upper_bound")
    agree = judge(c, Finding(9.0, reading="a", readings=(("b", Finding(10.04)),)), True)  # holds, within: agree
    assert agree.status == HOLDS and agree.readings == (("a", HOLDS), ("b", WITHIN))
    differ = judge(c, Finding(9.0, reading="a", readings=(("b", Finding(12.0)),)), True)
    assert differ.status == DEPENDS and not differ.holds
    assert "readings: a: holds; b: does not hold" in differ.text


def test_a_claim_about_table_1_does_not_apply_to_another_vehicle_but_a_general_one_is_judged():
    assert judge(_claim("value", applies="table1"), Finding(10.0), paper_vehicle=False).status == NOT_APPLICABLE
    assert judge(_claim("value", applies="any"), Finding(10.0), paper_vehicle=False).status == WITHIN


def test_a_note_is_a_template_filled_from_the_finding():
    c = Claim(**{**_claim("statement").__dict__, "note": "{k} of {m} minima match"})
    assert judge(c, Finding(None, holds=True, facts={"k": "3", "m": "5"}), True).note == "3 of 5 minima match"
    with pytest.raises(ValueError, match="names a fact its function does not give"):
        _ = judge(c, Finding(None, holds=True), True).note


def test_a_finding_is_a_finite_number_or_none():
    with pytest.raises(ValueError, match="finite"):
        Finding(math.nan)
    with pytest.raises(TypeError, match="number"):
        Finding("1.2")  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="number"):
        Finding(True)  # type: ignore[arg-type]


# --------------------------------------------------------------------------- the paper's vehicle
@pytest.mark.parametrize("claim_id", IDS)
def test_the_verdict_for_table_1_is_the_one_recorded(paper_verdicts, claim_id):
    v = paper_verdicts[claim_id]
    assert v.status == v.claim.expected, f"{claim_id}: {v.text}"
    if v.claim.known_deviation is not None:
        assert v.deviation == pytest.approx(v.claim.known_deviation, abs=1e-3), claim_id


def test_the_section_4_velocities_are_the_closed_forms_of_eqs_28_to_31():
    ev = Evidence(rr.PAPER_VEHICLE)
    a_c, a_b = rr.PAPER_VEHICLE.a_c, rr.PAPER_VEHICLE.a_b
    f_b, f_p, f_e = 1.17, 1.53, 8.0
    cf = claims.claim_function
    assert cf("v-bogie-rigid-max")(ev).value == pytest.approx(4 * a_b * f_p * KMH)  # eq. (28), n = 0
    assert cf("v-eq30-bounce")(ev).value == pytest.approx(4 * a_c * f_b / 3 * KMH)  # eq. (30), n = 1
    assert cf("v-eq30-pitch")(ev).value == pytest.approx(4 * a_c * f_p / 3 * KMH)
    assert cf("v-eq31-bounce")(ev).value == pytest.approx(a_c * f_b * KMH)  # eq. (31), n = 2
    assert cf("v-eq31-pitch")(ev).value == pytest.approx(a_c * f_p * KMH)
    assert cf("v-eq30-bending")(ev).value == pytest.approx(4 * a_c * f_e / 3 * KMH)
    assert cf("v-eq31-bending")(ev).value == pytest.approx(a_c * f_e * KMH)
    # eqs. (28)-(29) at 8 Hz with each maximum set aside: 4 a_b f / 3 (eq. 28, n = 1) and a_b f (eq. 29, n = 2)
    assert cf("v-bogie-bending-second")(ev).value == pytest.approx(max(4 * a_b * f_e / 3, a_b * f_e) * KMH)


def test_the_shares_count_the_velocities_of_eqs_30_and_31_by_hand():
    a_c = rr.PAPER_VEHICLE.a_c
    v = [4 * a_c * f / (2 * n + 1) * KMH for f in (1.17, 1.53) for n in range(16)]
    v += [2 * a_c * f / n * KMH for f in (1.17, 1.53) for n in range(1, 16)]
    share = sum(x < 20.0 for x in v) / len(v)
    assert claims.claim_function("share-rigid-below-20")(Evidence()).value == pytest.approx(share)


def test_the_claims_on_the_paragraph_that_prints_1_46_hz_are_judged_at_both_pitch_frequencies_for_table_1_only():
    a_c = rr.PAPER_VEHICLE.a_c
    verdicts = {v.claim.id: v for v in claims.evaluate(ids=["v-eq30-pitch", "v-eq31-pitch", "share-rigid-below-20"])}
    for claim_id, rest in (("v-eq30-pitch", 4 * a_c / 3), ("v-eq31-pitch", a_c)):  # eq. (30), n = 1; eq. (31), n = 2
        v = verdicts[claim_id]
        assert v.finding.value == pytest.approx(rest * 1.53 * KMH)
        (_, at_printed), *_ = v.finding.readings
        assert at_printed.value == pytest.approx(rest * rr.paper.STRAY_PITCH_HZ * KMH)
    assert [s for _, s in verdicts["v-eq30-pitch"].readings] == [FAILS, FAILS]  # 69.8 and 66.6 km/h against 65
    assert [s for _, s in verdicts["v-eq31-pitch"].readings] == [FAILS, HOLDS]  # 52.3 and 49.9 km/h against 50
    assert len(verdicts["share-rigid-below-20"].readings) == 4  # x (every velocity, the largest set aside)
    other = rr.PAPER_VEHICLE.replace(carbody_mass=40e3)
    (v,) = claims.evaluate(Evidence(other), ids=["share-rigid-below-20"])
    assert [name for name, _ in v.readings] == ["every velocity", "each family's largest set aside"]
    pitch = rr.natural_frequencies(other)["carbody pitch"]
    alone = claims.claim_function("v-eq31-pitch")(Evidence(other))  # another vehicle: its own pitch mode, no reading
    assert alone.value == pytest.approx(a_c * pitch * KMH) and not alone.readings
    assert alone.detail == f"eq. (31), n = 2, at its carbody pitch mode, {pitch:.3g} Hz"


def test_eq_31_read_with_the_label_the_text_prints_does_not_filter_what_it_names_for_any_geometry():
    for vehicle in (rr.PAPER_VEHICLE, rr.PAPER_VEHICLE.replace(carbody_wheelbase=15.0, bogie_wheelbase=2.9)):
        (v,) = claims.evaluate(Evidence(vehicle), ids=["filtered-motions"])
        assert dict(v.readings) == {
            "eq. (31) as the caption of Fig. 8(b) labels it": HOLDS,
            "eq. (31) as the text labels it": FAILS,
        }
        assert v.status == DEPENDS


def test_the_conclusions_on_low_and_high_speeds_are_read_with_and_without_the_largest_velocities():
    a_b, a_c = rr.PAPER_VEHICLE.a_b, rr.PAPER_VEHICLE.a_c
    low, high = claims.evaluate(ids=["rigid-filtering-low", "bending-filtering-high"])
    aside, every = low.finding, dict(low.finding.readings)["every velocity"]
    assert aside.value == pytest.approx(max(4 * a_c / 3, a_c, 4 * a_b) * 1.53 * KMH)  # eq. (30), n = 1
    assert every.value == pytest.approx(4 * a_c * 1.53 * KMH)  # eq. (30), n = 0: 209 km/h
    assert [s for _, s in low.readings] == [HOLDS, FAILS]  # at most 100 km/h (ours)
    assert high.finding.value == pytest.approx(4 * a_c * 8.0 / 3 * KMH)
    assert dict(high.finding.readings)["every velocity"].value == pytest.approx(4 * a_c * 8.0 * KMH)
    moved = sensitivity(Evidence(), "rigid-filtering-low", [250.0])[0]
    assert moved.status == HOLDS  # every velocity below 250 km/h


def test_the_bending_stiffness_for_a_frequency_inverts_the_bending_frequency():
    ev = Evidence(rr.PAPER_VEHICLE)
    ei = claims.claim_function("ei-10hz")(ev).value
    assert rr.bending_frequency(rr.PAPER_VEHICLE.replace(bending_stiffness=ei)) == pytest.approx(10.0, rel=1e-9)


def test_the_comfort_claims_are_the_comfort_index_at_250_kmh(paper_verdicts):
    ci = rr.comfort_index(rr.PAPER_VEHICLE, 250.0)
    for point in rr.POINTS:
        assert paper_verdicts[f"n-mv-{point.lower()}-250"].finding.value == ci.as_dict()[point]


# --------------------------------------------------------------------------- another vehicle
def test_for_another_vehicle_every_claim_is_computed_and_the_claims_about_table_1_do_not_apply(other_verdicts):
    vehicle, verdicts = other_verdicts
    for claim_id, v in verdicts.items():
        if v.claim.applies == "table1":
            assert v.status == NOT_APPLICABLE, claim_id
            assert v.note == "", f"{claim_id}: the note about Table 1 must not be shown for another vehicle"
        else:
            assert v.status in claims.STATUSES, claim_id
        assert v.finding.value is None or math.isfinite(v.finding.value)


def test_for_another_vehicle_the_values_are_its_own_at_its_own_frequencies(other_verdicts):
    vehicle, verdicts = other_verdicts
    fn = rr.natural_frequencies(vehicle)
    assert verdicts["f-bending-vehicle"].finding.value == pytest.approx(fn["carbody bending"])
    assert verdicts["v-eq30-bending"].finding.value == pytest.approx(4 * vehicle.a_c * fn["carbody bending"] / 3 * KMH)
    assert verdicts["f-bending-beam"].finding.value == pytest.approx(9.3, rel=1e-9)
    assert "EI = 3.02e9" not in verdicts["f-bending-beam"].text


def test_the_evidence_computes_each_thing_once_and_the_verdicts_do_not_depend_on_sharing_it(
    paper_evidence, paper_claim_verdicts
):
    # the session's Evidence has served every claim (and the other tests of this worker's group): evaluating again
    # computes nothing, and a fresh Evidence, shared by nothing, gives the same verdicts
    shared = [v.text for v in paper_claim_verdicts]
    calls = len(paper_evidence._memo)
    assert [v.text for v in claims.evaluate(paper_evidence)] == shared
    assert len(paper_evidence._memo) == calls  # nothing recomputed
    assert [v.text for v in claims.evaluate(rr.PAPER_VEHICLE)] == shared


def test_a_call_with_its_defaults_spelt_out_shares_the_computation_of_the_bare_call():
    ev = Evidence(rr.PAPER_VEHICLE)
    bare = ev.compute(rr.comfort_index, 250.0)
    assert ev.compute(rr.comfort_index, 250.0, "low") is bare
    assert ev.compute(rr.comfort_index, speed_kmh=250.0, track="low") is bare
    assert ev.compute(rr.comfort_index, 250.0, "high") is not bare  # another value: another computation
    assert len(ev._memo) == 2


def test_a_call_whose_defaults_are_not_hashable_is_remembered_as_given():
    def data(vehicle, *, speeds_kmh=[50.0, 100.0]):  # noqa: B006 (the unhashable default is the point)
        return [vehicle.carbody_mass * v for v in speeds_kmh]

    ev = Evidence(rr.PAPER_VEHICLE)
    assert ev.compute(data) is ev.compute(data)
    assert ev.compute(data, speeds_kmh=(50.0,)) == [rr.PAPER_VEHICLE.carbody_mass * 50.0]


# --------------------------------------------------------------------------- selection and summaries
def test_a_section_selects_its_claims_and_an_unknown_one_is_refused():
    assert {v.claim.section for v in claims.evaluate(section=4)} == {4}
    with pytest.raises(ValueError, match="sections"):
        claims.evaluate(section=9)
    with pytest.raises(TypeError, match="whole number"):
        claims.evaluate(section="4")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="no claim"):
        claims.evaluate(ids=["no-such-claim"])
    with pytest.raises(TypeError):
        claims.evaluate("paper")  # type: ignore[arg-type]


def test_the_summary_counts_what_holds(paper_verdicts):
    vs = list(paper_verdicts.values())
    n_hold = sum(v.holds for v in vs)
    assert claims.summary(vs).startswith(f"{n_hold} of {len(vs)} claims hold")


def test_the_paper_value_of_a_claim_is_its_number():
    assert claims.paper_value("n-mv-b2-250") == 1.86
    with pytest.raises(ValueError, match="states no number"):
        claims.paper_value("filtered-motions")


def test_every_verdict_serialises_to_strict_json(paper_verdicts):
    for v in paper_verdicts.values():
        json.dumps({"ours": v.finding.value, "text": v.text, "paper": v.claim.paper}, allow_nan=False)


def test_the_readme_types_no_count_the_registries_compute(paper_verdicts):
    """The README says where the verdict on the claims is (``railride claims``, the book) and types none of the
    counts the code knows: of the claims and their verdicts for Table 1, of the paper's figures, of the files
    ``railride reproduce`` writes. A typed count goes stale when a claim or a figure is added."""
    import re
    from pathlib import Path

    from railride.catalogue import FIGURE_RANGE, PAPER_FIGURES
    from railride.reproduce import DATA_NAMES, OUTPUT_NAMES

    readme = (Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")
    verdicts = list(paper_verdicts.values())
    assert "railride claims" in readme, "the README must say where the verdict on the claims is"
    assert claims.summary(verdicts) not in readme
    assert FIGURE_RANGE not in readme and next(reversed(PAPER_FIGURES)) not in readme
    counts = {
        "claims": len(claims.all_claims()),
        "claims that hold for Table 1": sum(v.holds for v in verdicts),
        "claims that hold within the tolerance": sum(v.status == claims.WITHIN for v in verdicts),
        "claims that do not hold": sum(v.status == claims.FAILS for v in verdicts),
        "paper figures": len(PAPER_FIGURES),
        "files of railride reproduce": len(OUTPUT_NAMES),
        "files of railride reproduce --data-only": len(DATA_NAMES),
    }
    # a count is typed where the number stands before what it counts ("45 files", "40 of 56 claims", "16 do not")
    nouns = r"(?:claims?|files?|figures?|CSV|hold|do not|within)"
    typed = {
        what: n
        for what, n in counts.items()
        if re.search(rf"(?<![\w.,]){n}(?![\w.,])\s+(?:[\w-]+\s+){{0,2}}{nouns}", readme)
    }
    assert not typed, f"README.md types counts the code computes: {typed}"


def test_the_summary_says_when_no_selected_claim_applies_to_the_vehicle():
    other = rr.PAPER_VEHICLE.replace(carbody_mass=40e3)
    table1_only = claims.evaluate(other, ids=["f-bounce", "n-mv-c-250"])
    assert all(v.status == NOT_APPLICABLE for v in table1_only)
    assert claims.summary(table1_only) == "none of the 2 claims applies: they are about the vehicle of Table 1"
    assert claims.summary(table1_only[:1]) == "the claim does not apply: it is about the vehicle of Table 1"
    mixed = claims.evaluate(other, ids=["f-bounce", "comfort-rises"])
    assert claims.summary(mixed).endswith("; 1 about the vehicle of Table 1 does not apply")
    assert claims.summary([]) == "no claims were selected"


# --------------------------------------------------------------------------- words computed, not typed
def _papers_numbers() -> set[float]:
    """Every number the paper prints that the claims' texts may quote: the claims' printed values, its resonance
    frequencies (and the stray pitch frequency it names once), its bending frequencies, the constants it prints
    under eqs. (20)-(21), the bands and the quantile order of eqs. (26)-(27)."""
    from railride.comfort import DEFAULT_BANDS_HZ
    from railride.results.comfort import PRINTED_CONSTANTS

    out = {float(c.printed) for c in CLAIMS if c.printed}
    out |= set(rr.paper.FREQUENCIES_HZ.values()) | set(rr.paper.BENDING_HZ) | {rr.paper.STRAY_PITCH_HZ}
    out |= set(PRINTED_CONSTANTS.values()) | {x for band in DEFAULT_BANDS_HZ.values() for x in band} | {0.95}
    return out


@pytest.mark.parametrize("chapter", claims.CHAPTERS)
def test_no_claim_text_types_a_decimal_that_is_not_the_papers_own_number(chapter):
    """A claim's note, criterion and how it is computed hold no typed decimal: a number of ours comes from the
    finding (a template field such as ``{k}``) or from a threshold (``{threshold}``, data/claims/thresholds.toml)."""
    allowed = _papers_numbers()
    raw = {entry["id"]: entry for ch, entry in rr.paper.claim_entries() if ch == chapter}
    typed = []
    for claim_id, entry in raw.items():
        for field in ("note", "criterion_text", "computed", "statement"):
            for token in re.findall(r"(?<![\w.{])\d+\.\d+(?![\w.}])", entry.get(field, "")):
                if float(token) not in allowed:
                    typed.append(f"{claim_id}.{field}: {token}")
    assert not typed, f"decimals typed in data/claims/{chapter}.toml (compute them into the finding's facts): {typed}"


# --------------------------------------------------------------------------- the verdicts of the match claims
def _match_claims(m, k, expected, p_holm, power, p_lower):
    from railride.claims.match import MatchClaims
    from railride.evidence import MatchPower

    n = len(m)
    return MatchClaims(
        claim=[f"c{i}" for i in range(n)], label=[f"c{i}" for i in range(n)], speed_range_kmh=[(20.0, 250.0)] * n,
        window_kmh=[2.0] * n, prominence=[0.3] * n, m=m, k=k, rate=[0.5] * n, p_uniform=[0.5] * n,
        expected=expected, p_placebo=p_holm, p_holm=p_holm, tests=(),
        power=tuple(MatchPower(pw, 0.05, 0.01, pl) for pw, pl in zip(power, p_lower, strict=True)),
        alpha=0.05, merge_kmh=3.0, exclusion=[0.01] * n,
    )  # fmt: skip


def test_each_verdict_of_a_match_claim_is_tripped_by_its_own_case():
    c = _match_claims(
        m=[5, 23, 5, 5, 0],
        k=[5, 23, 0, 3, 0],
        expected=[2.0, 20.9, 3.0, 3.0, 0.0],
        p_holm=[0.001, 0.4, 1.0, 0.5, 1.0],
        power=[1.0, 0.2, 1.0, 1.0, 0.0],
        p_lower=[1.0, 0.9, 0.01, 0.4, 1.0],
    )
    assert c.verdicts == ["holds", "not shown", "does not hold", "not shown", "not shown"]
    assert "cannot decide" in c.reason(1) and "so dense" in c.reason(1) and "20.9 of the 23" in c.reason(1)
    assert c.reason(2) == "" and c.reason(0) == ""  # decided: no reason needed
    assert "no more matches than chance" in c.reason(3)  # it had the power, and found nothing
    assert "no minimum" in c.reason(4)
