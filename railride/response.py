"""Frequency response of the carbody points C, B1, B2 and their acceleration PSD (eqs. 1, 17, 22–25).

The speed enters the response only through the time delays between the
wheelsets (eq. 1): wheelset ``j`` at ``d_j`` ahead of the carbody centre meets
the harmonic irregularity ``e^{i Omega x}`` with the phase ``e^{i omega d_j / V}``.
The transfer from the four wheelset inputs to the three points,

    h_kj(omega) = c_k · (K − omega² M + i omega C)⁻¹ (R + i omega P)[:, j],

is therefore speed independent. :func:`point_transfer` solves it once per
frequency grid; :meth:`PointTransfer.frf` then combines it with the delays for
any number of speeds at the cost of a few multiplications.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from railride._checks import band, positive_array, speed_ms
from railride.model import point_output_vectors, system_matrices
from railride.track import temporal_psd, track_coefficient
from railride.vehicle import Vehicle, wheelset_offsets

__all__ = ["POINTS", "PointTransfer", "point_transfer", "acceleration_psd", "rms_acceleration"]

POINTS = ("C", "B1", "B2")
"""The carbody reference points: centre, above bogie 1 (front), above bogie 2 (rear)."""


@dataclass(frozen=True)
class PointTransfer:
    """Speed-independent transfer from the wheelset inputs to the carbody points.

    Attributes
    ----------
    f_hz : ndarray, shape (n_f,)
        Frequencies [Hz].
    h : ndarray of complex, shape (3, 4, n_f)
        Displacement of point C, B1, B2 per unit displacement of wheelset 1–4.
    a_c, a_b : float
        Half wheelbases of the carbody and the bogie [m]; wheelset ``j`` sits
        at ``d_j = ±a_c ± a_b`` ahead of the carbody centre (eq. 1).

    Examples
    --------
    >>> import railride as rr
    >>> t = rr.point_transfer(rr.PAPER_VEHICLE, [1.0, 2.0, 4.0])
    >>> t.h.shape, t.frf(250.0).shape, t.frf([100.0, 200.0]).shape
    ((3, 4, 3), (3, 3), (2, 3, 3))
    """

    f_hz: NDArray[np.float64]
    h: NDArray[np.complex128]
    a_c: float
    a_b: float

    @property
    def omega(self) -> NDArray[np.float64]:
        """Angular frequencies ``omega = 2π f`` [rad/s].

        Examples
        --------
        >>> import railride as rr
        >>> rr.point_transfer(rr.PAPER_VEHICLE, [1.0, 2.0]).omega.round(4)
        array([ 6.2832, 12.5664])
        """
        return 2 * np.pi * self.f_hz

    @property
    def wheelset_offsets(self) -> NDArray[np.float64]:
        """``d_j`` for wheelsets 1–4 [m]: ``a_c + a_b, a_c − a_b, −a_c + a_b, −a_c − a_b``.

        Examples
        --------
        >>> import railride as rr
        >>> rr.point_transfer(rr.PAPER_VEHICLE, [1.0]).wheelset_offsets
        array([ 10.78,   8.22,  -8.22, -10.78])
        """
        return np.array(wheelset_offsets(self.a_c, self.a_b))

    def reversed(self) -> PointTransfer:
        """The same vehicle running the other way: every wheelset delay changes sign.

        By the mirror symmetry of the vehicle this swaps the responses at B1 and B2.

        Returns
        -------
        PointTransfer
            Same grid and ``h``, with ``a_c`` and ``a_b`` negated.

        Examples
        --------
        >>> import numpy as np
        >>> import railride as rr
        >>> t = rr.point_transfer(rr.PAPER_VEHICLE, [1.0, 2.0])
        >>> bool(np.allclose(t.reversed().frf(250.0)[1], t.frf(250.0)[2]))  # B1 backwards is B2 forwards
        True
        """
        return PointTransfer(self.f_hz, self.h, -self.a_c, -self.a_b)

    def frf(self, speed_kmh: ArrayLike) -> NDArray[np.complex128]:
        """Displacement response of C, B1, B2 to the track level, ``H_k(omega, V)``.

        ``H_k = sum_j h_kj exp(i omega d_j / V)`` (eqs. 1, 22–23); the
        acceleration response is ``−omega² H``. With ``d_j = ±a_c ± a_b`` the
        four delays factor into ``A = exp(i omega a_c / V)`` and
        ``B = exp(i omega a_b / V)``: ``H_k = A (h_k1 B + h_k2 B̄) + Ā (h_k3 B + h_k4 B̄)``,
        two complex exponentials per speed and frequency instead of four.

        Parameters
        ----------
        speed_kmh : array_like
            Running speed(s) [km/h], finite and > 0.

        Returns
        -------
        ndarray of complex
            ``H_k`` (m of carbody per m of track), shape ``speed.shape + (3, n_f)``.

        Raises
        ------
        ValueError
            If a speed is not finite and > 0.

        Examples
        --------
        >>> import railride as rr
        >>> t = rr.point_transfer(rr.PAPER_VEHICLE, [1.0, 2.0])
        >>> abs(t.frf(250.0)).round(3)  # rows C, B1, B2; columns 1 Hz, 2 Hz
        array([[2.163, 0.09 ],
               [2.152, 1.374],
               [2.689, 1.333]])
        """
        slowness = (self.omega / speed_ms(speed_kmh)[..., None])[..., None, :]  # (..., 1, n_f) rad/m
        a = np.exp(1j * self.a_c * slowness)
        b = np.exp(1j * self.a_b * slowness)
        h1, h2, h3, h4 = (self.h[:, j] for j in range(4))
        return a * (h1 * b + h2 * b.conj()) + a.conj() * (h3 * b + h4 * b.conj())


    def acceleration_frf(self, speed_kmh: ArrayLike) -> NDArray[np.complex128]:
        """Acceleration response of C, B1, B2 per unit track level, ``−omega² H_k(omega, V)``.

        Parameters
        ----------
        speed_kmh : array_like
            Running speed(s) [km/h], finite and > 0.

        Returns
        -------
        ndarray of complex
            [(m/s²) per m], shape ``speed.shape + (3, n_f)``.

        Raises
        ------
        ValueError
            If a speed is not finite and > 0.

        Examples
        --------
        >>> import numpy as np
        >>> import railride as rr
        >>> t = rr.point_transfer(rr.PAPER_VEHICLE, [1.0, 2.0])
        >>> bool(np.allclose(t.acceleration_frf(250.0), -t.omega**2 * t.frf(250.0)))
        True
        """
        return -(self.omega**2) * self.frf(speed_kmh)


def point_transfer(vehicle: Vehicle, f_hz: ArrayLike) -> PointTransfer:
    """Solve the speed-independent transfer of eq. (17) on the grid ``f_hz``.

    One batched complex solve of the 7×7 dynamic stiffness per frequency;
    the result serves every speed (see :meth:`PointTransfer.frf`).

    Parameters
    ----------
    vehicle : Vehicle
    f_hz : array_like
        Frequencies [Hz], finite and > 0; a scalar or a one-dimensional array.

    Returns
    -------
    PointTransfer

    Raises
    ------
    ValueError
        If a frequency is not finite and > 0, or ``f_hz`` has more than one dimension.

    Examples
    --------
    >>> import railride as rr
    >>> t = point_transfer(rr.PAPER_VEHICLE, rr.comfort_grid())
    >>> t.f_hz[0], t.f_hz[-1], t.h.shape
    (np.float64(0.5), np.float64(20.0), (3, 4, 489))
    """
    f = np.atleast_1d(positive_array("f_hz", f_hz, "Hz"))
    if f.ndim != 1:
        raise ValueError(f"f_hz must be one-dimensional, got shape {f.shape}")
    s = system_matrices(vehicle)
    w = 2 * np.pi * f[:, None, None]
    dyn = s.K - w**2 * s.M + 1j * w * s.C  # (n_f, 7, 7)
    rhs = s.R + 1j * w * s.P  # (n_f, 7, 4)
    q = np.linalg.solve(dyn, rhs)  # (n_f, 7, 4)
    h = np.einsum("kd,fdj->kjf", point_output_vectors(vehicle), q)
    return PointTransfer(f_hz=f, h=h, a_c=vehicle.a_c, a_b=vehicle.a_b)


def acceleration_psd(transfer: PointTransfer, speed_kmh: ArrayLike, track: str = "low") -> NDArray[np.float64]:
    """PSD of the vertical acceleration at C, B1, B2, ``G(omega) omega⁴ |H_k|²`` (eqs. 22–23).

    Units (m/s²)² per rad/s in the paper's convention, ``sigma² = (1/pi) ∫_0^∞ G d omega``
    (see :mod:`railride.track`), on the transfer's grid.

    Parameters
    ----------
    transfer : PointTransfer
        From :func:`point_transfer`.
    speed_kmh : array_like
        Running speed(s) [km/h], finite and > 0.
    track : {"low", "high"}
        Track quality (eq. 2).

    Returns
    -------
    ndarray
        PSD [(m/s²)² / (rad/s)], shape ``speed.shape + (3, n_f)``, rows C, B1, B2.

    Raises
    ------
    ValueError
        For an unknown ``track`` or a speed that is not finite and > 0.

    Examples
    --------
    >>> import railride as rr
    >>> t = rr.point_transfer(rr.PAPER_VEHICLE, [1.0, 2.0, 4.0])
    >>> acceleration_psd(t, [200.0, 250.0]).shape
    (2, 3, 3)
    """
    a = track_coefficient(track)
    omega = transfer.omega
    g = temporal_psd(omega, speed_ms(speed_kmh), a)  # (..., n_f)
    return g[..., None, :] * omega**4 * np.abs(transfer.frf(speed_kmh)) ** 2


def band_weights(f_hz: NDArray[np.float64], lo_hz: float, hi_hz: float) -> NDArray[np.float64]:
    """Trapezoid weights over ``omega`` that integrate a sampled function on ``[lo, hi]`` Hz.

    ``lo`` and ``hi`` must be nodes of the grid (within 1e-9 Hz) and the grid
    ascending; anything outside the band gets weight zero.
    """
    lo, hi = band("integration", lo_hz, hi_hz)
    f = np.asarray(f_hz, dtype=float)
    if np.any(np.diff(f) <= 0):
        raise ValueError("frequency grid must be strictly ascending")
    tol = 1e-9
    if not (np.any(np.abs(f - lo) < tol) and np.any(np.abs(f - hi) < tol)):
        raise ValueError(
            f"band ({lo}, {hi}) Hz must start and end on grid nodes; the grid spans "
            f"{f[0]:.6g}–{f[-1]:.6g} Hz"
        )
    inside = (f >= lo - tol) & (f <= hi + tol)
    w = np.zeros_like(f)
    d = np.diff(2 * np.pi * f)
    seg = inside[:-1] & inside[1:]
    w[:-1] += np.where(seg, d / 2, 0.0)
    w[1:] += np.where(seg, d / 2, 0.0)
    return w


def rms_acceleration(
    transfer: PointTransfer,
    speed_kmh: ArrayLike,
    track: str = "low",
    band_hz: tuple[float, float] | None = None,
) -> NDArray[np.float64]:
    """RMS vertical acceleration at C, B1, B2, ``sqrt((1/pi) ∫ G_k d omega)`` (eqs. 24–25) [m/s²].

    Integrates :func:`acceleration_psd` over ``band_hz`` by the trapezoid rule in ``omega``.

    Parameters
    ----------
    transfer : PointTransfer
        From :func:`point_transfer`.
    speed_kmh : array_like
        Running speed(s) [km/h], finite and > 0.
    track : {"low", "high"}
        Track quality (eq. 2).
    band_hz : (float, float), optional
        Integration band [Hz]; both edges must be nodes of the transfer's grid.
        Default: the whole grid.

    Returns
    -------
    ndarray
        RMS acceleration [m/s²], shape ``speed.shape + (3,)`` (C, B1, B2).
        Unweighted; the comfort index weights it (:func:`railride.comfort_index`).

    Raises
    ------
    ValueError
        If the band is not ``0 < lo < hi`` with both edges on grid nodes, for an
        unknown ``track``, or for a speed that is not finite and > 0.

    Examples
    --------
    >>> import railride as rr
    >>> t = rr.point_transfer(rr.PAPER_VEHICLE, rr.comfort_grid())
    >>> rms_acceleration(t, 250.0).round(3)  # 0.5–20 Hz
    array([0.236, 0.346, 0.425])
    >>> rms_acceleration(t, 250.0, band_hz=(0.5, 10.0)).shape
    (3,)
    """
    f = transfer.f_hz
    lo, hi = band_hz if band_hz is not None else (f[0], f[-1])
    w = band_weights(f, lo, hi)
    return np.sqrt(acceleration_psd(transfer, speed_kmh, track) @ w / np.pi)
