"""The claims the model chapter checks: the model's modes, its equations of motion, its frequencies and moduli.

Section 2 of the paper states what the model is for (the vertical modes that
matter for ride comfort) and prints the equations of motion that make up
eq. (17); both are judged here for any vehicle. The carbody frequencies (1.17,
1.53 and 8 Hz, sections 4 and 5) and the bending moduli of the section-5
study are results for the vehicle of Table 1.

Two frequencies of the bending are kept apart: the first bending frequency of the free–free carbody beam (eq. 9,
:func:`railride.bending_frequency`), and the coupled bending mode of the vehicle on its suspension (eq. 17,
``"carbody bending"`` of :func:`railride.natural_frequencies`). Where the paper's "bending frequency" can mean
either, the claim judges both readings.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from railride import formatting
from railride.beam import bending_frequency, bending_stiffness_for
from railride.claims.base import Finding, claim
from railride.comfort import DEFAULT_BANDS_HZ
from railride.modal import modes, natural_frequencies
from railride.model import DOF_NAMES, system_matrices
from railride.results.base import Evidence
from railride.results.model import EQ14_READINGS, coupled_bending_stiffness_for, force_matrices, moduli_consistency

COMFORT_BAND_HZ = (
    min(lo for lo, _ in DEFAULT_BANDS_HZ.values()),
    max(hi for _, hi in DEFAULT_BANDS_HZ.values()),
)
"""The widest band the comfort index integrates (eqs. 26–27): 0.5–20 Hz, above the bogies [Hz]."""

COMMON_BAND_HZ = (
    max(lo for lo, _ in DEFAULT_BANDS_HZ.values()),
    min(hi for _, hi in DEFAULT_BANDS_HZ.values()),
)
"""The band every point's index integrates (eqs. 26–27): 0.5–10 Hz, the band of the centre C [Hz]."""

SYMMETRY_RTOL = 1e-12
"""Rounding: a matrix is symmetric when no ``|A_ij - A_ji|`` exceeds this fraction of its largest entry. Its entries
are sums of a few products, exact to about 1e-16 of the largest; the printed equations' asymmetries are of the order
of the entries themselves (a percent of the largest), so no value between the two moves the verdict."""


def _mode(ev: Evidence, name: str) -> float:
    return float(ev.compute(natural_frequencies)[name])


# --------------------------------------------------------------------------- section 2: the model
def _band_part(ev: Evidence, band: tuple[float, float], where: str) -> tuple[str, bool]:
    """Whether the carbody's three modes lie within ``band``, in words, and whether they do."""
    carbody = [m for m in ev.compute(modes) if m.name.startswith("carbody")]
    lo, hi = band
    outside = [m.name for m in carbody if not lo <= m.frequency_hz <= hi]
    if outside:
        return f"outside {lo:g}–{hi:g} Hz ({where}): {', '.join(outside)}", False
    return f"within {lo:g}–{hi:g} Hz ({where})", True


@claim("model-modes")
def comfort_modes(ev: Evidence) -> Finding:
    """Whether the model has the distinct vertical modes the paper names, the carbody's where the comfort index looks.

    Each of the seven modes (:func:`railride.modes`) must hold more than half of
    its kinetic energy in the motion it is named after (carbody bounce, pitch,
    bending; bogie bounce, pitch), and the carbody's three must lie within the
    band of the comfort index. Which band the paper's "relevant for the ride
    comfort" asks for is open, so two readings are judged: the band of some
    point (:data:`COMFORT_BAND_HZ`, above the bogies) and the band of every
    point (:data:`COMMON_BAND_HZ`, the centre's). The value is the smallest of
    the seven energy shares.
    """
    found = ev.compute(modes)
    weakest = min(found, key=lambda m: m.energy_share)
    distinct = weakest.energy_share > 0.5
    at = ", ".join(f"{formatting.sig(m.frequency_hz, 3)} Hz" for m in found if m.name.startswith("carbody"))
    share = formatting.percent(weakest.energy_share, 0, signed=False)
    head = f"each mode holds {share} or more of its kinetic energy in its named motion (least: {weakest.name})"
    some, in_some = _band_part(ev, COMFORT_BAND_HZ, "above the bogies")
    every, in_every = _band_part(ev, COMMON_BAND_HZ, "at C, the band every point integrates")
    return Finding(
        weakest.energy_share,
        f"{head}; the carbody modes at {at}: {some}; {every}",
        distinct and in_some,
        reading="in the band of some point",
        readings=(("in the band of every point", Finding(weakest.energy_share, holds=distinct and in_every)),),
    )


def _label(i: int) -> str:
    return DOF_NAMES[i].replace("theta", "θ")


def _asymmetric_pairs(a: NDArray[np.float64]) -> list[tuple[int, int]]:
    limit = SYMMETRY_RTOL * np.max(np.abs(a))
    return [(i, j) for i in range(7) for j in range(i + 1, 7) if abs(a[i, j] - a[j, i]) > limit]


def _symmetry_finding(ev: Evidence, eq14_index: str) -> Finding:
    k, c = ev.compute(force_matrices, printed=True, eq14_index=eq14_index)
    bad_k, bad_c = _asymmetric_pairs(k), _asymmetric_pairs(c)
    if not bad_k and not bad_c:
        return Finding(None, "K and C are symmetric", True)
    largest = max(np.max(np.abs(k - k.T)) / np.max(np.abs(k)), np.max(np.abs(c - c.T)) / np.max(np.abs(c)))
    detail = f"{len(bad_k)} pairs of entries of K and {len(bad_c)} of C differ"
    detail += f" (by up to {formatting.percent(largest, 1, signed=False)} of the largest entry)"
    if bad_k:
        detail += ", in K " + ", ".join(f"{_label(i)}–{_label(j)}" for i, j in bad_k)
    return Finding(None, detail, False)


@claim("eq17-symmetric")
def eq17_symmetric(ev: Evidence) -> Finding:
    """Whether the printed eqs. (5)–(16) assemble into eq. (17) with symmetric stiffness and damping matrices.

    :func:`~railride.results.force_matrices` as printed, under both readings of the free index of eq. (14)
    (:data:`~railride.results.model.EQ14_READINGS`); the finding also says whether, with the errata, the same
    term-by-term assembly equals the energy assembly of :func:`railride.system_matrices` (to rounding,
    :data:`SYMMETRY_RTOL`).
    """
    own, both = (_symmetry_finding(ev, key) for key in EQ14_READINGS)
    energy = ev.compute(system_matrices)
    k_fix, c_fix = ev.compute(force_matrices, printed=False)
    gap = max(
        np.max(np.abs(k_fix - energy.K)) / np.max(np.abs(energy.K)),
        np.max(np.abs(c_fix - energy.C)) / np.max(np.abs(energy.C)),
    )
    rounding = formatting.sig(SYMMETRY_RTOL, 1)
    agree = "equal" if gap <= SYMMETRY_RTOL else f"differ by {formatting.sig(gap, 2)} of the largest entry from"
    errata = f"with the errata K and C {agree} the energy assembly (to {rounding} of the largest entry)"
    return Finding(
        None,
        f"as printed, {own.detail}; with eq. (14) summed over both bogies, {both.detail}; {errata}",
        own.holds,
        reading=EQ14_READINGS["own"],
        readings=((EQ14_READINGS["both"], both),),
    )


# --------------------------------------------------------------------------- the carbody frequencies
@claim("f-bounce")
def f_bounce(ev: Evidence) -> Finding:
    """The carbody bounce frequency of the coupled vehicle (eq. 17) [Hz]."""
    return Finding(_mode(ev, "carbody bounce"))


@claim("f-pitch")
def f_pitch(ev: Evidence) -> Finding:
    """The carbody pitch frequency of the coupled vehicle (eq. 17) [Hz]."""
    return Finding(_mode(ev, "carbody pitch"))


@claim("f-bending-beam")
def f_bending_beam(ev: Evidence) -> Finding:
    """The first bending frequency of the free–free carbody beam, eq. (9) with the vehicle's EI [Hz]."""
    ei = formatting.sig(ev.vehicle.bending_stiffness, 3)
    return Finding(float(ev.compute(bending_frequency)), f"the free–free beam of eq. (9) with EI = {ei} N m2")


@claim("f-bending-vehicle")
def f_bending_vehicle(ev: Evidence) -> Finding:
    """The coupled bending mode of the vehicle on its suspension (eq. 17) [Hz].

    With how far it lies from the free–free beam's frequency (eq. 9).
    """
    f_vehicle, f_beam = _mode(ev, "carbody bending"), float(ev.compute(bending_frequency))
    shift, beam = formatting.percent(f_vehicle / f_beam - 1, 1), formatting.sig(f_beam, 4)
    return Finding(f_vehicle, f"{shift} from the free–free beam of eq. (9), {beam} Hz")


# --------------------------------------------------------------------------- the bending moduli of section 5
def _ei(ev: Evidence, f_hz: float) -> Finding:
    """EI for ``f_hz`` in both readings of the paper's "bending frequency", with the facts of the claims' note."""
    v = ev.vehicle
    beam = float(ev.compute(bending_stiffness_for, f_hz))
    coupled = float(ev.compute(coupled_bending_stiffness_for, f_hz))
    mass = formatting.sig(v.carbody_mass / v.carbody_length, 4)
    mc = ev.compute(moduli_consistency)
    paper = mc.ei_paper[f_hz]
    facts = {
        "ratio_paper": formatting.fixed(mc.ratio_paper, 3),
        "ratio_eq9": formatting.fixed(mc.ratio_eq9, 3),
        "ei_8hz": formatting.sig(mc.ei_8hz_implied[f_hz] / 1e9, 3),
        "ei_table1": formatting.sig(v.bending_stiffness / 1e9, 3),
        "mass_excess": formatting.percent(mc.mass_excess[f_hz], 1),
        "deviation": formatting.percent(beam / paper - 1, 1),
        "coupled": formatting.percent(coupled / paper - 1, 1),
    }
    coupled_text = f"{formatting.sig(coupled, 3)} N m2"
    coupled_text += f" ({facts['coupled']} from the paper)" if ev.paper_vehicle else ""
    return Finding(
        beam,
        f"from eq. (9) with m_c / L_c = {mass} kg/m; for the coupled bending mode at {f_hz:g} Hz, {coupled_text}",
        reading=f"the free–free beam at {f_hz:g} Hz",
        readings=(
            (f"the coupled bending mode at {f_hz:g} Hz", Finding(coupled)),  # its spread: as the claim's (evaluate)
        ),
        facts=facts,
    )


@claim("ei-7hz")
def ei_7hz(ev: Evidence) -> Finding:
    """The bending stiffness EI that puts the bending frequency at 7 Hz: the free–free beam's (eq. 9) and, the
    other reading, the coupled bending mode's (eq. 17) [N m²].
    """
    return _ei(ev, 7.0)


@claim("ei-10hz")
def ei_10hz(ev: Evidence) -> Finding:
    """The bending stiffness EI that puts the bending frequency at 10 Hz: the free–free beam's (eq. 9) and, the
    other reading, the coupled bending mode's (eq. 17) [N m²].
    """
    return _ei(ev, 10.0)
