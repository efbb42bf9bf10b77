"""The claims the model chapter checks: the carbody's natural frequencies and the bending stiffness (eqs. 7–9, 17).

The paper states its vehicle's carbody frequencies (1.17, 1.53 and 8 Hz) in
sections 4 and 5 and the bending moduli of its bending-frequency study in
section 5; all of them are results for the vehicle of Table 1.
"""

from __future__ import annotations

from railride import formatting
from railride.beam import bending_frequency, bending_stiffness_for
from railride.claims.base import Evidence, Finding, claim
from railride.modal import natural_frequencies

__all__ = ["f_bounce", "f_pitch", "f_bending_beam", "f_bending_vehicle", "ei_7hz", "ei_10hz"]


def _mode(ev: Evidence, name: str) -> float:
    return float(ev.compute(natural_frequencies)[name])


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

    Examples
    --------
    >>> import railride as rr
    >>> round(f_bending_vehicle(Evidence(rr.PAPER_VEHICLE)).value, 2)
    8.09
    """
    return Finding(_mode(ev, "carbody bending"))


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
