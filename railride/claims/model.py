"""The claims the model chapter checks: the model's modes, its equations of motion, its frequencies and moduli.

Section 2 of the paper states what the model is for (the vertical modes that
matter for ride comfort) and prints the equations of motion that make up
eq. (17); both are judged here for any vehicle. The carbody frequencies (1.17,
1.53 and 8 Hz, sections 4 and 5) and the bending moduli of the section-5
study are results for the vehicle of Table 1.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from railride import formatting
from railride.beam import bending_frequency, bending_stiffness_for, modal_mass, mode_shape, mode_slope
from railride.claims.base import Evidence, Finding, claim, paper_value
from railride.comfort import DEFAULT_BANDS_HZ
from railride.modal import modes, natural_frequencies
from railride.model import DOF_NAMES, system_matrices
from railride.vehicle import PAPER_VEHICLE, Vehicle, checked_vehicle

__all__ = [
    "COMFORT_BAND_HZ",
    "SYMMETRY_RTOL",
    "ModuliConsistency",
    "moduli_consistency",
    "force_matrices",
    "comfort_modes",
    "eq17_symmetric",
    "f_bounce",
    "f_pitch",
    "f_bending_beam",
    "f_bending_vehicle",
    "ei_7hz",
    "ei_10hz",
]

COMFORT_BAND_HZ = (
    min(lo for lo, _ in DEFAULT_BANDS_HZ.values()),
    max(hi for _, hi in DEFAULT_BANDS_HZ.values()),
)
"""The widest band the comfort index integrates (eqs. 26–27): 0.5–20 Hz, above the bogies [Hz]."""

SYMMETRY_RTOL = 1e-12
"""A matrix is symmetric when no ``|A_ij - A_ji|`` exceeds this fraction of its largest entry (rounding only)."""


def _mode(ev: Evidence, name: str) -> float:
    return float(ev.compute(natural_frequencies)[name])


# --------------------------------------------------------------------------- section 2: the model
@claim("model-modes")
def comfort_modes(ev: Evidence) -> Finding:
    """Whether the model has the distinct vertical modes the paper names, the carbody's inside the comfort band.

    Each of the seven modes (:func:`railride.modes`) must hold more than half of
    its kinetic energy in the motion it is named after (carbody bounce, pitch,
    bending; bogie bounce, pitch), and the carbody's three must lie within
    :data:`COMFORT_BAND_HZ`. The value is the smallest of the seven energy shares.

    Parameters
    ----------
    ev : Evidence
        The vehicle and what is computed for it.

    Returns
    -------
    Finding

    Examples
    --------
    >>> import railride as rr
    >>> f = comfort_modes(Evidence(rr.PAPER_VEHICLE))
    >>> f.holds, formatting.percent(f.value, 0, signed=False)
    (True, '97 %')
    """
    found = ev.compute(modes)
    weakest = min(found, key=lambda m: m.energy_share)
    carbody = [m for m in found if m.name.startswith("carbody")]
    lo, hi = COMFORT_BAND_HZ
    outside = [m for m in carbody if not lo <= m.frequency_hz <= hi]
    share = formatting.percent(weakest.energy_share, 0, signed=False)
    at = ", ".join(f"{formatting.sig(m.frequency_hz, 3)} Hz" for m in carbody)
    detail = f"each mode holds {share} or more of its kinetic energy in its named motion (least: {weakest.name}); "
    if outside:
        detail += f"outside {lo:g}–{hi:g} Hz: " + ", ".join(m.name for m in outside) + f" (carbody modes at {at})"
    else:
        detail += f"the carbody modes at {at}, within {lo:g}–{hi:g} Hz"
    return Finding(weakest.energy_share, detail, weakest.energy_share > 0.5 and not outside)


def _generalised_forces(
    v: Vehicle, vertical: float, longitudinal: float, primary: float, modal: float, printed: bool
) -> NDArray[np.float64]:
    """``Q[r]``: the linear form of the right-hand side of the equation of coordinate ``r`` (eqs. 10–14).

    The coefficients are the stiffnesses (for K) or the damper coefficients (for C) of eqs. (5), (6), (15),
    (16) and of the bending mode (eq. 12).
    """
    e = np.eye(7)
    ends = v.support_positions
    x_at, dx_at = mode_shape(v, ends), mode_slope(v, ends)
    h_c, h_b, a_b = v.h_carbody, v.h_bogie, v.a_b
    q = np.zeros((7, 7))
    for i, (arm, zb, thb) in enumerate(((v.a_c, 3, 4), (-v.a_c, 5, 6))):  # l_i - L_c/2 = ±a_c
        w = e[0] + arm * e[1] + x_at[i] * e[2]  # w_c(l_i), eq. (7)
        slope = e[1] + dx_at[i] * e[2]  # ∂w_c/∂x at l_i
        f_zc = -vertical * (w - e[zb])  # eq. (5)
        f_xc = longitudinal * (h_c * slope + h_b * e[thb])  # eq. (6)
        q[0] += f_zc  # eq. (10)
        q[1] += arm * f_zc + (1.0 if printed else -1.0) * h_c * f_xc  # eq. (11): printed +, erratum −
        q[2] += x_at[i] * f_zc - h_c * dx_at[i] * f_xc  # eq. (12)
        q[zb] -= f_zc  # eq. (13)
        q[thb] -= h_b * f_xc  # eq. (14), the free index read as the bogie's own
        for lead in (1.0, -1.0):  # wheelset 1 (3) leads bogie 1 (2), wheelset 2 (4) trails
            sign = (1.0 if i == 0 else -1.0) if printed else lead  # eqs. (15)-(16): printed one sign per bogie
            f_zb = -primary * (e[zb] + sign * a_b * e[thb])
            q[zb] += f_zb  # eq. (13)
            q[thb] += lead * a_b * f_zb  # eq. (14): a_b Σ ±F_zbi
    q[2] -= modal * e[2]  # eq. (12): k_mc T_c (c_mc T_c') on the left-hand side
    return q


def force_matrices(vehicle: Vehicle, *, printed: bool) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """K and C of eq. (17) assembled term by term from the force equations (5)–(6) and (10)–(16).

    With ``printed=True`` the equations are taken as the paper prints them:
    ``+ Σ h_c F_xci`` in eq. (11), and in eqs. (15)–(16) one sign of ``a_b θ_b``
    for both wheelsets of a bogie. The free index of eq. (14) is read as each
    bogie's own ``F_xc`` (the printed text gives it no other meaning). With
    ``printed=False`` the errata are applied (:data:`railride.ERRATA`); the
    result is then the energy assembly of :func:`railride.system_matrices`,
    reached by another route.

    Parameters
    ----------
    vehicle : Vehicle
    printed : bool
        The equations as printed, or with the errata.

    Returns
    -------
    K, C : ndarray, shape (7, 7)
        Rows are the equations, columns the coordinates, both in the order of :data:`railride.DOF_NAMES`.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.

    Examples
    --------
    >>> import railride as rr
    >>> k, _ = force_matrices(rr.PAPER_VEHICLE, printed=True)
    >>> i, j = rr.DOF_NAMES.index("theta_c"), rr.DOF_NAMES.index("theta_b1")
    >>> float(k[i, j] / 1e6), float(k[j, i] / 1e6)  # eq. (11) as printed: -2 k_xc h_c h_b against +2 k_xc h_c h_b
    (-1.04, 1.04)
    """
    v = checked_vehicle("vehicle", vehicle)
    m_mc = modal_mass(v)
    omega_c = 2 * np.pi * bending_frequency(v)
    k_mc, c_mc = omega_c**2 * m_mc, 2 * v.bending_damping_ratio * omega_c * m_mc
    k = _generalised_forces(
        v,
        v.secondary_vertical_stiffness,
        v.secondary_longitudinal_stiffness,
        v.primary_vertical_stiffness,
        k_mc,
        printed,
    )
    c = _generalised_forces(
        v, v.secondary_vertical_damping, v.secondary_longitudinal_damping, v.primary_vertical_damping, c_mc, printed
    )
    return -k, -c


def _label(i: int) -> str:
    return DOF_NAMES[i].replace("theta", "θ")


def _asymmetric_pairs(a: NDArray[np.float64]) -> list[tuple[int, int]]:
    limit = SYMMETRY_RTOL * np.max(np.abs(a))
    return [(i, j) for i in range(7) for j in range(i + 1, 7) if abs(a[i, j] - a[j, i]) > limit]


@claim("eq17-symmetric")
def eq17_symmetric(ev: Evidence) -> Finding:
    """Whether the printed eqs. (5)–(16) assemble into eq. (17) with symmetric stiffness and damping matrices.

    :func:`force_matrices` as printed; the finding also says whether, with the
    errata, the same term-by-term assembly equals the energy assembly of
    :func:`railride.system_matrices`.

    Parameters
    ----------
    ev : Evidence
        The vehicle and what is computed for it.

    Returns
    -------
    Finding

    Examples
    --------
    >>> import railride as rr
    >>> f = eq17_symmetric(Evidence(rr.PAPER_VEHICLE))
    >>> f.holds, f.detail.split(";")[0]
    (False, 'as printed, 4 pairs of entries of K and 4 of C differ')
    """
    k, c = ev.compute(force_matrices, printed=True)
    bad_k, bad_c = _asymmetric_pairs(k), _asymmetric_pairs(c)
    holds = not bad_k and not bad_c
    energy = ev.compute(system_matrices)
    k_fix, c_fix = ev.compute(force_matrices, printed=False)
    gap = max(
        np.max(np.abs(k_fix - energy.K)) / np.max(np.abs(energy.K)),
        np.max(np.abs(c_fix - energy.C)) / np.max(np.abs(energy.C)),
    )
    if holds:
        head = "as printed, K and C are symmetric"
    else:
        head = f"as printed, {len(bad_k)} pairs of entries of K and {len(bad_c)} of C differ"
        pairs = ", ".join(f"{_label(i)}–{_label(j)}" for i, j in bad_k)
        head += f"; in K: {pairs}" if bad_k else ""
    agree = "equal" if gap <= SYMMETRY_RTOL else f"differ by {formatting.sig(gap, 2)} of the largest entry from"
    return Finding(None, f"{head}; with the errata they {agree} the energy assembly (within 1e-12)", holds)


# --------------------------------------------------------------------------- the carbody frequencies
@claim("f-bounce")
def f_bounce(ev: Evidence) -> Finding:
    """The carbody bounce frequency of the coupled vehicle (eq. 17) [Hz].

    Parameters
    ----------
    ev : Evidence
        The vehicle and what is computed for it.

    Returns
    -------
    Finding

    Examples
    --------
    >>> import railride as rr
    >>> round(f_bounce(Evidence(rr.PAPER_VEHICLE)).value, 3)
    1.175
    """
    return Finding(_mode(ev, "carbody bounce"))


@claim("f-pitch")
def f_pitch(ev: Evidence) -> Finding:
    """The carbody pitch frequency of the coupled vehicle (eq. 17) [Hz].

    Parameters
    ----------
    ev : Evidence
        The vehicle and what is computed for it.

    Returns
    -------
    Finding

    Examples
    --------
    >>> import railride as rr
    >>> round(f_pitch(Evidence(rr.PAPER_VEHICLE)).value, 3)
    1.532
    """
    return Finding(_mode(ev, "carbody pitch"))


@claim("f-bending-beam")
def f_bending_beam(ev: Evidence) -> Finding:
    """The first bending frequency of the free–free carbody beam, eq. (9) with the vehicle's EI [Hz].

    Parameters
    ----------
    ev : Evidence
        The vehicle and what is computed for it.

    Returns
    -------
    Finding

    Examples
    --------
    >>> import railride as rr
    >>> f_bending_beam(Evidence(rr.PAPER_VEHICLE)).detail
    'EI = 3.02e9 N m2'
    """
    ei = formatting.sig(ev.vehicle.bending_stiffness, 3)
    return Finding(float(ev.compute(bending_frequency)), f"EI = {ei} N m2")


@claim("f-bending-vehicle")
def f_bending_vehicle(ev: Evidence) -> Finding:
    """The carbody bending frequency of the suspended vehicle (eq. 17) [Hz].

    Parameters
    ----------
    ev : Evidence
        The vehicle and what is computed for it.

    Returns
    -------
    Finding
        With how far it lies above the free–free beam's frequency.

    Examples
    --------
    >>> import railride as rr
    >>> f = f_bending_vehicle(Evidence(rr.PAPER_VEHICLE))
    >>> round(f.value, 2), f.detail
    (8.09, '+1.0 % from the free-free beam (8.005 Hz)')
    """
    f_vehicle, f_beam = _mode(ev, "carbody bending"), float(ev.compute(bending_frequency))
    return Finding(
        f_vehicle,
        f"{formatting.percent(f_vehicle / f_beam - 1, 1)} from the free-free beam ({formatting.sig(f_beam, 4)} Hz)",
    )


# --------------------------------------------------------------------------- the bending moduli of section 5
def _ei(ev: Evidence, f_hz: float) -> Finding:
    mass = formatting.sig(ev.vehicle.carbody_mass / ev.vehicle.carbody_length, 4)
    return Finding(float(ev.compute(bending_stiffness_for, f_hz)), f"from eq. (9) with m_c / L_c = {mass} kg/m")


@claim("ei-7hz")
def ei_7hz(ev: Evidence) -> Finding:
    """The bending stiffness EI that puts the beam's first bending frequency at 7 Hz, eq. (9) [N m²].

    Parameters
    ----------
    ev : Evidence
        The vehicle and what is computed for it.

    Returns
    -------
    Finding

    Examples
    --------
    >>> import railride as rr
    >>> formatting.sig(ei_7hz(Evidence(rr.PAPER_VEHICLE)).value, 3)
    '2.31e9'
    """
    return _ei(ev, 7.0)


@claim("ei-10hz")
def ei_10hz(ev: Evidence) -> Finding:
    """The bending stiffness EI that puts the beam's first bending frequency at 10 Hz, eq. (9) [N m²].

    Parameters
    ----------
    ev : Evidence
        The vehicle and what is computed for it.

    Returns
    -------
    Finding

    Examples
    --------
    >>> import railride as rr
    >>> formatting.sig(ei_10hz(Evidence(rr.PAPER_VEHICLE)).value, 3)
    '4.71e9'
    """
    return _ei(ev, 10.0)


@dataclass(frozen=True)
class ModuliConsistency:
    """How the paper's bending moduli for 7 and 10 Hz (section 5) relate to eq. (9) and to Table 1.

    Attributes
    ----------
    ei_paper : dict
        Frequency [Hz] -> the paper's EI [N m²] (claims ``ei-7hz``, ``ei-10hz``).
    ei_eq9 : dict
        Frequency [Hz] -> EI from eq. (9) for the vehicle's beam [N m²].
    ratio_paper, ratio_eq9 : float
        EI(10 Hz) / EI(7 Hz): the paper's, and eq. (9)'s ``(10/7)²``.
    ei_8hz_implied : dict
        Frequency [Hz] -> the EI for 8 Hz the paper's value at that frequency implies (eq. 9 scaling) [N m²].
    ei_8hz_eq9 : float
        EI for exactly 8 Hz from eq. (9) [N m²].
    mass_excess : dict
        Frequency [Hz] -> relative excess of mass per length over ``m_c / L_c`` that would give the paper's
        EI at that frequency (eq. 9 fixes EI / rho).

    Examples
    --------
    >>> c = moduli_consistency()
    >>> c.ei_paper
    {7.0: 2420000000.0, 10.0: 4930000000.0}
    >>> {f: round(x, 3) for f, x in c.mass_excess.items()}  # both moduli imply about 5 % more mass per length
    {7.0: 0.048, 10.0: 0.046}
    """

    ei_paper: dict[float, float]
    ei_eq9: dict[float, float]
    ratio_paper: float
    ratio_eq9: float
    ei_8hz_implied: dict[float, float]
    ei_8hz_eq9: float
    mass_excess: dict[float, float]


def moduli_consistency(vehicle: Vehicle = PAPER_VEHICLE) -> ModuliConsistency:
    """Compare the paper's EI for 7 and 10 Hz (claims ``ei-7hz``, ``ei-10hz``) with eq. (9) for ``vehicle``.

    The paper's values belong to the vehicle of Table 1, the default; for another
    vehicle the comparison is computed all the same but says nothing about the paper.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    ModuliConsistency

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.

    Examples
    --------
    >>> c = moduli_consistency()
    >>> round(c.ratio_eq9, 4), round(c.ei_8hz_eq9 / 1e9, 3)
    (2.0408, 3.016)
    """
    v = checked_vehicle("vehicle", vehicle)
    ei_paper = {7.0: paper_value("ei-7hz"), 10.0: paper_value("ei-10hz")}
    ei_eq9 = {f: bending_stiffness_for(v, f) for f in ei_paper}
    ei_8 = bending_stiffness_for(v, 8.0)
    return ModuliConsistency(
        ei_paper=ei_paper,
        ei_eq9=ei_eq9,
        ratio_paper=ei_paper[10.0] / ei_paper[7.0],
        ratio_eq9=ei_eq9[10.0] / ei_eq9[7.0],
        ei_8hz_implied={f: ei_8 * ei_paper[f] / ei_eq9[f] for f in ei_paper},
        ei_8hz_eq9=ei_8,
        mass_excess={f: ei_paper[f] / ei_eq9[f] - 1.0 for f in ei_paper},
    )
