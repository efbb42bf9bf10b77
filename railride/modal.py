"""Modal analysis of the damped 7-DOF model: natural frequencies, damping ratios, named modes."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import eig

from railride import _checks
from railride.model import system_matrices
from railride.vehicle import Vehicle, checked_vehicle

# Kind of motion each coordinate carries: carbody bounce/pitch/bending, bogie bounce/pitch.
_KINDS = ("carbody bounce", "carbody pitch", "carbody bending", "bogie bounce", "bogie pitch")
_DOF_KIND = np.array([0, 1, 2, 3, 4, 3, 4])
_SLOTS = (0, 1, 2, 3, 3, 4, 4)  # one mode each for the carbody, two each for the bogies


@dataclass(frozen=True)
class Mode:
    """One vibration mode.

    Attributes
    ----------
    name : str
        Body and motion, e.g. "carbody bending" or "bogie bounce, in phase".
    frequency_hz : float
        Undamped natural frequency ``|lambda| / 2π`` [Hz].
    damping_ratio : float
        ``−Re(lambda) / |lambda|``.
    shape : ndarray of complex, shape (7,)
        Displacement part of the eigenvector, largest entry scaled to 1
        (coordinates in the order of :data:`railride.DOF_NAMES`).
    energy_share : float
        Share of the mode's kinetic energy, ``M_ii |shape_i|²``, in the motion it is named after
        (for a bogie mode, in that motion of both bogies), between 0 and 1.

    Examples
    --------
    >>> import railride as rr
    >>> m = rr.modes(rr.PAPER_VEHICLE)[0]
    >>> m.name, round(m.frequency_hz, 3), round(m.damping_ratio, 3), round(m.energy_share, 3)
    ('carbody bounce', 1.175, 0.09, 0.991)
    """

    name: str
    frequency_hz: float
    damping_ratio: float
    shape: NDArray[np.complex128]
    energy_share: float


def _mac(a: NDArray[np.complex128], b: NDArray[np.complex128]) -> float:
    """Modal assurance criterion: 1 for parallel shapes, 0 for orthogonal ones."""
    return float(abs(np.vdot(a, b)) ** 2 / (np.vdot(a, a).real * np.vdot(b, b).real))


def _pairs(lam: NDArray[np.complex128], vec: NDArray[np.complex128]) -> list[tuple[float, float, NDArray]]:
    """(omega_n, zeta, shape) per mode from the 14 state-space eigenpairs.

    Underdamped modes are the eigenvalues with positive imaginary part:
    ``omega_n = |lambda|``, ``zeta = −Re(lambda) / |lambda|``. An overdamped
    mode shows as two real eigenvalues (for one degree of freedom, a slow root
    near ``−k/c`` and a fast one near ``−c/m``); the real roots are paired by
    the similarity of their displacement shapes (largest MAC first), and
    ``omega_n = sqrt(lambda_1 lambda_2)``, ``zeta = −(lambda_1 + lambda_2) / (2 omega_n) ≥ 1``.
    """
    out = []
    cplx = np.abs(lam.imag) > 1e-9 * np.abs(lam)
    for i in np.flatnonzero(cplx & (lam.imag > 0)):
        out.append((abs(lam[i]), -lam[i].real / abs(lam[i]), vec[:7, i]))
    free = list(np.flatnonzero(~cplx))
    candidates = sorted(
        ((_mac(vec[:7, i], vec[:7, j]), i, j) for k, i in enumerate(free) for j in free[k + 1 :]), reverse=True
    )
    for _, i, j in candidates:
        if i in free and j in free:
            free.remove(i)
            free.remove(j)
            wn = float(np.sqrt(lam[i].real * lam[j].real))
            slow = i if abs(lam[i]) < abs(lam[j]) else j
            out.append((wn, -(lam[i].real + lam[j].real) / (2 * wn), vec[:7, slow]))
    return out


def modes(vehicle: Vehicle) -> tuple[Mode, ...]:
    """The seven modes of the vehicle, sorted by frequency.

    Each mode is named by the motion that holds the largest share of its
    kinetic energy, ``M_ii |phi_i|²``, with one name per carbody motion and two
    per bogie motion (an optimal assignment); of the two bogie modes of a kind,
    the one whose front and rear bogies move more nearly together is "in phase",
    the other "anti-phase", so the seven names are always distinct.

    The eigenvalues ``lambda`` are those of the first-order form of eq. (17)
    without input. An overdamped mode (two real eigenvalues) is reported with
    ``omega_n = sqrt(lambda_1 lambda_2)`` and a damping ratio >= 1.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    tuple of Mode
        Seven modes in increasing natural frequency.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.vehicle.Vehicle` (a name such as ``"paper"`` is not one).
    ValueError
        If the eigenvalues spread over more than :data:`railride._checks.MAX_EIGENVALUE_SPREAD` (the slow modes
        would lose their digits), or a frequency or damping ratio comes out non-finite.

    Examples
    --------
    >>> import railride as rr
    >>> for m in rr.modes(rr.PAPER_VEHICLE)[:3]:
    ...     print(f"{m.name:24s} {m.frequency_hz:6.3f} Hz  zeta = {m.damping_ratio:.3f}")
    carbody bounce            1.175 Hz  zeta = 0.090
    carbody pitch             1.532 Hz  zeta = 0.114
    bogie bounce, anti-phase  6.690 Hz  zeta = 0.334
    """
    vehicle = checked_vehicle("vehicle", vehicle, "pass railride.PAPER_VEHICLE or a Vehicle, not a name")
    s = system_matrices(vehicle)
    n = 7
    minv = np.linalg.inv(s.M)
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-minv @ s.K, -minv @ s.C]])
    lam, vec = eig(a)
    size = np.abs(lam)
    if not np.all(np.isfinite(lam)) or size.min() <= 0 or size.max() / size.min() > _checks.MAX_EIGENVALUE_SPREAD:
        spread = size.max() / size.min() if size.min() > 0 else np.inf
        raise ValueError(
            f"the vehicle's eigenvalues spread over a ratio of {spread:.1e} (limit "
            f"{_checks.MAX_EIGENVALUE_SPREAD:.0e}): its stiffness, damping and mass values are too far apart for "
            "the modal analysis to keep its digits"
        )
    found = _pairs(lam, vec)
    energy = np.array([np.diag(s.M) * np.abs(shape) ** 2 for _, _, shape in found])
    share = np.zeros((len(found), len(_KINDS)))
    for kind in range(len(_KINDS)):
        share[:, kind] = energy[:, _DOF_KIND == kind].sum(axis=1)
    share /= share.sum(axis=1, keepdims=True)
    from scipy.optimize import linear_sum_assignment  # slow to import: only where it is used

    rows, cols = linear_sum_assignment(-share[:, list(_SLOTS)])
    result = []
    pairs: dict[str, list[tuple[float, float, float, NDArray[np.complex128], float]]] = {}
    for r, c in zip(rows, cols, strict=True):
        wn, zeta, shape = found[r]
        shape = shape / shape[np.argmax(np.abs(shape))]
        kind = _KINDS[_SLOTS[c]]
        named = float(share[r, _SLOTS[c]])
        if kind.startswith("bogie"):
            front, rear = (3, 5) if kind == "bogie bounce" else (4, 6)
            # +1: front and rear bogie move together, -1: against each other
            phase = (shape[front] * np.conj(shape[rear])).real / max(abs(shape[front]) * abs(shape[rear]), 1e-300)
            pairs.setdefault(kind, []).append((phase, wn, zeta, shape, named))
        else:
            result.append(Mode(kind, float(wn / (2 * np.pi)), float(zeta), shape, named))
    for kind, members in pairs.items():
        # of the two modes of a kind, the more in-phase one is "in phase": the names stay distinct
        members.sort(key=lambda m: m[0], reverse=True)
        for (_, wn, zeta, shape, named), label in zip(members, ("in phase", "anti-phase"), strict=True):
            result.append(Mode(f"{kind}, {label}", float(wn / (2 * np.pi)), float(zeta), shape, named))
    for m in result:
        _checks.finite_result(
            f"the frequency and damping ratio of mode {m.name!r}", [m.frequency_hz, m.damping_ratio], "this vehicle"
        )
    return tuple(sorted(result, key=lambda m: m.frequency_hz))


def natural_frequencies(vehicle: Vehicle) -> dict[str, float]:
    """Mode name → undamped natural frequency, from :func:`modes`.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    dict of str to float
        Natural frequency [Hz] by mode name, in increasing frequency.

    Raises
    ------
    TypeError, ValueError
        As :func:`modes`.

    Examples
    --------
    >>> import railride as rr
    >>> from railride import natural_frequencies
    >>> fn = natural_frequencies(rr.PAPER_VEHICLE)
    >>> round(fn["carbody bounce"], 3), round(fn["carbody pitch"], 3), round(fn["carbody bending"], 3)
    (1.175, 1.532, 8.088)
    """
    return {m.name: m.frequency_hz for m in modes(vehicle)}
