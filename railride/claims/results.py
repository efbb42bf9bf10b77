"""The claims of section 5 (the results chapter): the carbody response and the comfort index along the speed.

The response and the comfort index are computed on the paper's low-quality
track (eq. 2) unless the :class:`~railride.claims.Evidence` names another.
"""

from __future__ import annotations

from railride.claims.base import Evidence, Finding, claim
from railride.comfort import comfort_category, comfort_index

__all__ = ["SPEED_250_KMH", "n_mv_c_250", "n_mv_b1_250", "n_mv_b2_250"]

SPEED_250_KMH = 250.0
"""The speed at which the paper quotes its comfort indices [km/h]."""


def _n_mv_250(ev: Evidence, point: str) -> Finding:
    value = float(getattr(ev.compute(comfort_index, SPEED_250_KMH, ev.track), point))
    return Finding(value, comfort_category(value))


@claim("n-mv-c-250")
def n_mv_c_250(ev: Evidence) -> Finding:
    """N_MVZ at the carbody centre C at 250 km/h (eq. 26).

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
    >>> f = n_mv_c_250(Evidence(rr.PAPER_VEHICLE))
    >>> round(f.value, 2), f.detail
    (1.92, 'comfortable')
    """
    return _n_mv_250(ev, "C")


@claim("n-mv-b1-250")
def n_mv_b1_250(ev: Evidence) -> Finding:
    """N_MVZ above the front bogie, B1, at 250 km/h (eq. 27).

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
    >>> round(n_mv_b1_250(Evidence(rr.PAPER_VEHICLE)).value, 2)
    1.86
    """
    return _n_mv_250(ev, "B1")


@claim("n-mv-b2-250")
def n_mv_b2_250(ev: Evidence) -> Finding:
    """N_MVZ above the rear bogie, B2, at 250 km/h (eq. 27).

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
    >>> round(n_mv_b2_250(Evidence(rr.PAPER_VEHICLE)).value, 2)
    2.02
    """
    return _n_mv_250(ev, "B2")
