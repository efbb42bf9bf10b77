"""The 7-DOF rigid–flexible vertical model, ``M p'' + C p' + K p = P z_w' + R z_w`` (paper eq. 17).

Coordinates ``p = (z_c, theta_c, T_c, z_b1, theta_b1, z_b2, theta_b2)``: carbody
bounce, pitch and bending (modal coordinate of eq. 7), then bounce and pitch of
the front bogie (1) and the rear bogie (2). Positive pitch lifts the front.
The input ``z_w`` holds the track level under wheelsets 1–4 (front to rear, eq. 1).

Assembly from energy
--------------------
Every spring and damper is one *connection*: its deflection is linear in the
coordinates and the inputs, ``delta = b · p - e · z_w``. A spring of stiffness
``k`` stores ``k delta² / 2`` and a damper of coefficient ``c`` dissipates
``c delta'² / 2``; Lagrange's equations then give

    K += k b bᵀ,   R += k b eᵀ,   C += c b bᵀ,   P += c b eᵀ,

so ``K`` and ``C`` are symmetric by construction. The connections are

* secondary vertical, bogie i: ``delta = w_c(l_i) - z_bi``
  with ``w_c(l_i) = z_c ± a_c theta_c + X_c(l_i) T_c`` (eqs. 5, 7);
* secondary longitudinal, bogie i: ``delta = h_c w_c'(l_i) + h_b theta_bi``
  with ``w_c'(l_i) = theta_c + X_c'(l_i) T_c`` (eq. 6);
* primary vertical, wheelset j on bogie i: ``delta = z_bi ± a_b theta_bi - z_wj``,
  ``+`` for the leading wheelset of the bogie (eqs. 15–16 corrected, see below);
* bending mode: modal stiffness ``k_mc = omega_c² m_mc`` and modal damping
  ``c_mc = 2 zeta_c omega_c m_mc`` on ``T_c`` (eq. 12).

Departures from the printed equations
-------------------------------------
The list :data:`railride.paper.ERRATA` (data in ``data/errata.toml``) records
each place where the printed text is inconsistent with itself or with the
physics, what is implemented instead and the evidence. The book renders it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from railride import _checks
from railride.beam import bending_frequency, modal_mass, mode_shape, mode_slope
from railride.vehicle import Vehicle, checked_vehicle

DOF_NAMES = ("z_c", "theta_c", "T_c", "z_b1", "theta_b1", "z_b2", "theta_b2")
"""Names of the seven coordinates, in the order of ``p``."""


@dataclass(frozen=True)
class SystemMatrices:
    """Matrices of eq. (17): ``M p'' + C p' + K p = P z_w' + R z_w``.

    Rows and columns of the 7×7 matrices follow :data:`DOF_NAMES`; the four
    columns of ``P`` and ``R`` are wheelsets 1–4, front to rear.

    Attributes
    ----------
    M : ndarray, shape (7, 7)
        Mass matrix (diagonal; the bending entry is the modal mass ``m_mc``).
    C : ndarray, shape (7, 7)
        Damping matrix, symmetric.
    K : ndarray, shape (7, 7)
        Stiffness matrix, symmetric positive definite.
    P : ndarray, shape (7, 4)
        Input matrix of the track velocity ``z_w'`` (primary dampers).
    R : ndarray, shape (7, 4)
        Input matrix of the track level ``z_w`` (primary springs).
    """

    M: NDArray[np.float64]
    C: NDArray[np.float64]
    K: NDArray[np.float64]
    P: NDArray[np.float64]
    R: NDArray[np.float64]


def _bending_constants(vehicle: Vehicle) -> tuple[float, float, float]:
    """Modal mass, modal stiffness and modal damping of the bending mode (eq. 12)."""
    m_mc = modal_mass(vehicle)
    omega_c = 2 * np.pi * bending_frequency(vehicle)
    return m_mc, omega_c**2 * m_mc, 2 * vehicle.bending_damping_ratio * omega_c * m_mc


def system_matrices(vehicle: Vehicle) -> SystemMatrices:
    """Assemble ``M, C, K, P, R`` of eq. (17) from the energy of each connection.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (Table 1).

    Returns
    -------
    SystemMatrices
        ``K`` and ``C`` symmetric; ``K`` positive definite.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.vehicle.Vehicle`.

    Examples
    --------
    >>> import numpy as np
    >>> import railride as rr
    >>> from railride import system_matrices
    >>> s = system_matrices(rr.PAPER_VEHICLE)
    >>> bool(np.allclose(s.K, s.K.T)), bool(np.all(np.linalg.eigvalsh(s.K) > 0))
    (True, True)
    >>> s.M[0, 0] == rr.PAPER_VEHICLE.carbody_mass
    np.True_
    """
    v = checked_vehicle("vehicle", vehicle)
    m_mc, k_mc, c_mc = _bending_constants(v)
    l_pos = v.support_positions
    x_at = mode_shape(v, l_pos)
    dx_at = mode_slope(v, l_pos)

    M = np.diag([v.carbody_mass, v.carbody_inertia, m_mc, v.bogie_mass, v.bogie_inertia, v.bogie_mass, v.bogie_inertia])
    K = np.zeros((7, 7))
    C = np.zeros((7, 7))
    P = np.zeros((7, 4))
    R = np.zeros((7, 4))
    K[2, 2] += k_mc
    C[2, 2] += c_mc

    def connect(k: float, c: float, b: NDArray[np.float64], wheelset: int | None = None) -> None:
        K[:] += k * np.outer(b, b)
        C[:] += c * np.outer(b, b)
        if wheelset is not None:
            R[:, wheelset] += k * b
            P[:, wheelset] += c * b

    for i, sign in enumerate((+1.0, -1.0)):  # bogie 1 (front), bogie 2 (rear)
        zb, thb = 3 + 2 * i, 4 + 2 * i
        b = np.zeros(7)
        b[[0, 1, 2, zb]] = (1.0, sign * v.a_c, x_at[i], -1.0)
        connect(v.secondary_vertical_stiffness, v.secondary_vertical_damping, b)

        b = np.zeros(7)
        b[[1, 2, thb]] = (v.h_carbody, v.h_carbody * dx_at[i], v.h_bogie)
        connect(v.secondary_longitudinal_stiffness, v.secondary_longitudinal_damping, b)

        for j, lead in enumerate((+1.0, -1.0)):  # leading, trailing wheelset of bogie i
            b = np.zeros(7)
            b[[zb, thb]] = (1.0, lead * v.a_b)
            connect(v.primary_vertical_stiffness, v.primary_vertical_damping, b, wheelset=2 * i + j)

    return SystemMatrices(M=M, C=C, K=K, P=P, R=R)


def output_vectors(vehicle: Vehicle, x_m: ArrayLike) -> NDArray[np.float64]:
    """Rows map ``p`` to the vertical deflection ``w_c(x)`` of the carbody at positions ``x_m`` (eq. 7).

    ``w_c(x) = z_c + (x − L_c/2) theta_c + X_c(x) T_c``: the rigid bounce, the
    rigid pitch about the centre and the first bending mode; the bogie
    coordinates do not enter.

    Parameters
    ----------
    vehicle : Vehicle
    x_m : array_like
        Positions along the carbody [m], measured from its rear end, each in ``[0, L_c]``.

    Returns
    -------
    ndarray, shape ``x_m.shape + (7,)``
        ``output_vectors(v, x) @ p`` is ``w_c(x)`` for the coordinates ``p`` (order of :data:`DOF_NAMES`).

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle or ``x_m`` not real numbers.
    ValueError
        If a position is not finite or lies outside the carbody, ``0 <= x_m <= L_c``.
    """
    vehicle = checked_vehicle("vehicle", vehicle)
    x = _checks.real_array("x_m", x_m, "m", allow_empty=True)
    length = vehicle.carbody_length
    bad = ~np.isfinite(x) | (x < 0.0) | (x > length)
    if np.any(bad):
        first = x[bad].flat[0] if x.ndim else x.item()
        raise ValueError(f"x_m must be finite and within the carbody, 0 <= x_m <= L_c = {length:g} m, got {first!r}")
    out = np.zeros((*x.shape, 7))
    out[..., 0] = 1.0
    out[..., 1] = x - length / 2
    out[..., 2] = mode_shape(vehicle, x)
    return out


def point_output_vectors(vehicle: Vehicle) -> NDArray[np.float64]:
    """Rows map ``p`` to the vertical displacement of the carbody at C, B1, B2 (eqs. 22–23).

    :func:`output_vectors` at ``x = L_c/2, l_1, l_2``.

    Parameters
    ----------
    vehicle : Vehicle
        Supplies ``L_c``, the support positions ``l_1, l_2`` and the mode shape.

    Returns
    -------
    ndarray, shape (3, 7)
        Row ``k`` gives ``w_c`` at point C, B1, B2 as a linear form in the
        coordinates of :data:`DOF_NAMES`; only the carbody columns are non-zero.
    """
    return output_vectors(vehicle, [vehicle.carbody_length / 2, *vehicle.support_positions])
