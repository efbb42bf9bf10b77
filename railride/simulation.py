"""The vehicle and the weighting in the time domain: EN 12299's W_ab as a digital filter, and the 7-DOF vehicle of eq.
(17) integrated exactly on a first-order hold, from its periodic steady state or from a start.

The standard method (:mod:`railride.standard`) and a recorded ride (:mod:`railride.ride`) run through these.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import linalg, signal

import railride as rr
from railride import _checks
from railride._checks import positive_scalar
from railride.model import point_output_vectors, system_matrices
from railride.synthesis import WheelsetInputs
from railride.weighting import second_order_factor, step_factors

GAIN_CHECK_BAND_HZ = (0.4, 20.0)
"""Band over which the digital weighting is checked against the analog one [Hz]."""


MAX_WEIGHTING_ERROR = 0.01
"""Largest relative gain error of the digital W_ab accepted over :data:`GAIN_CHECK_BAND_HZ`."""


_N_CHECK = 2000


_DECAY = 1e-15  # a transient below this fraction of its initial value is gone


@dataclass(frozen=True)
class DigitalWeighting:
    """A digital ``W_ab`` and how far its gain is from the analog one.

    Attributes
    ----------
    sos : ndarray, shape (n_sections, 6)
        Second-order sections (:func:`scipy.signal.sosfilt`).
    fs_hz : float
        Sample rate [Hz].
    prewarp_hz : float
        Frequency at which the bilinear map is exact [Hz].
    max_gain_error : float
        ``max |(|H_d| / |H_a|) − 1|`` over :data:`GAIN_CHECK_BAND_HZ` (2000 log-spaced points).
    pole_radius : float
        Largest pole modulus (how slowly the filter forgets its initial state).
    """

    sos: NDArray[np.float64]
    fs_hz: float
    prewarp_hz: float
    max_gain_error: float
    pole_radius: float


def _analog_wab_zpk(c: rr.WeightingConstants) -> tuple[NDArray, NDArray, float]:
    """Zeros, poles and gain of ``W_ab = W_a W_b`` (eqs. 20–21, EN 12299 numbering), in rad/s; for constants without
    the upward step (``f5 = f6 = inf``, :data:`railride.weighting.EN12299_WD`) ``W_ad = W_a W_d``."""

    def roots(f_hz: float, q: float) -> NDArray[np.complex128]:
        return np.roots(second_order_factor(f_hz, q))  # the second-order factors of railride.weighting

    f5_2, f6_2, step_num, step_den = step_factors(c)  # the upward step of W_b (none for W_d: factors of 1, no roots)
    zeros = np.concatenate([[0.0, 0.0, -2 * np.pi * c.f3], np.roots(step_num)])
    poles = np.concatenate([roots(c.f1, c.q1), roots(c.f2, c.lowpass_q), roots(c.f4, c.q2), np.roots(step_den)])
    gain = (2 * np.pi * c.f2) ** 2 * 2 * np.pi * c.k * c.f4**2 * f6_2 / (c.f3 * f5_2)
    return zeros, poles, gain


def digital_weighting(
    fs_hz: float = 400.0, *, prewarp_hz: float = 12.0, weighting: rr.WeightingConstants | None = None
) -> DigitalWeighting:
    """Design the digital ``W_ab`` by the bilinear transform with prewarping.

    The analog ``W_ab`` has poles from 0.4 to 100 Hz; the bilinear map
    ``s = 2 fs' (z − 1)/(z + 1)`` with ``fs' = pi f_p / tan(pi f_p / fs)`` is exact at
    ``f_p`` and compresses the frequency axis elsewhere by ``tan``. The default
    ``f_p`` = 12 Hz splits the warping error between the bottom and the top of the
    0.4–20 Hz band (at 400 Hz: 0.39 % at most, against 0.61 % without prewarping).

    Parameters
    ----------
    fs_hz : float
        Sample rate [Hz], more than twice the 100 Hz low-pass of ``W_a``.
    prewarp_hz : float
        Prewarping frequency [Hz], below the Nyquist frequency.
    weighting : WeightingConstants, optional
        Constants of ``W_ab`` (default ``rr.EN12299_WB``).

    Returns
    -------
    DigitalWeighting

    Raises
    ------
    TypeError
        If ``weighting`` is not a ``WeightingConstants``, or a frequency not one real number.
    ValueError
        If a frequency is not finite and positive, ``fs_hz`` is not above 200 Hz,
        ``prewarp_hz`` is not below ``fs_hz / 2``, or the digital gain deviates from
        ``weighting_gain`` by more than :data:`MAX_WEIGHTING_ERROR` over 0.4–20 Hz.
    """
    c = rr.EN12299_WB if weighting is None else weighting
    if not isinstance(c, rr.WeightingConstants):
        raise TypeError(f"weighting must be a WeightingConstants, got {type(c).__name__}")
    fs = positive_scalar("fs_hz", fs_hz, "Hz")
    fp = positive_scalar("prewarp_hz", prewarp_hz, "Hz")
    if fs <= 2 * c.f2:
        raise ValueError(f"fs_hz must be above twice the {c.f2:g} Hz low-pass of W_a, got {fs!r}")
    if fp >= fs / 2:
        raise ValueError(f"prewarp_hz must be below the Nyquist frequency {fs / 2:g} Hz, got {fp!r}")
    z, p, k = _analog_wab_zpk(c)
    zd, pd, kd = signal.bilinear_zpk(z, p, k, np.pi * fp / np.tan(np.pi * fp / fs))
    sos = signal.zpk2sos(zd, pd, kd)
    f = np.geomspace(*GAIN_CHECK_BAND_HZ, _N_CHECK)
    _, h = signal.sosfreqz(sos, worN=f, fs=fs)
    err = float(np.max(np.abs(np.abs(h) / rr.weighting_gain(f, "ab", c) - 1)))
    if err > MAX_WEIGHTING_ERROR:
        raise ValueError(
            f"fs_hz = {fs:g} Hz is too low: the digital W_ab deviates from the analog one by "
            f"{100 * err:.2f} % over 0.4-20 Hz (limit {100 * MAX_WEIGHTING_ERROR:g} %)"
        )
    return DigitalWeighting(sos, fs, fp, err, float(np.max(np.abs(pd))))


def apply_weighting(a: ArrayLike, weighting: DigitalWeighting, *, start: str = "periodic") -> NDArray[np.float64]:
    """Filter records ``a`` (last axis = time) with the digital ``W_ab``, in periodic steady state or from a start.

    ``start="periodic"`` (a synthesised record, one period of a periodic signal): the filter state at the start
    is the one left by running it over the end of the record (enough samples for the slowest pole to decay by
    1e-15; the record is repeated if it is shorter). ``start="held"`` (a measured record, which is not periodic):
    the filter starts in the steady state of the record's first value held before it (the state of
    :func:`scipy.signal.sosfilt_zi`), so that the record begins without a step; the start differs from the
    periodic one only while the slowest pole forgets it (its time constant is 0.6 s for ``W_ab``).

    Parameters
    ----------
    a : array_like, shape (..., n)
        One period of each record (or a whole measured record), sampled at ``weighting.fs_hz``.
    weighting : DigitalWeighting
        From :func:`digital_weighting`.
    start : {"periodic", "held"}
        The filter's state at the first sample.

    Returns
    -------
    ndarray, shape (..., n)
        The weighted records.

    Raises
    ------
    ValueError
        For a ``start`` other than "periodic" or "held".

    """
    x = _checks.real_array("a", a, "m/s²", copy=False)
    if start not in ("periodic", "held"):
        raise ValueError(f"start must be 'periodic' or 'held', got {_checks.show(start)}")
    if start == "held":
        zi = signal.sosfilt_zi(weighting.sos)  # (sections, 2): the steady state of a unit input
        zi = zi.reshape(zi.shape[0], *([1] * (x.ndim - 1)), 2) * x[..., :1].reshape(1, *x.shape[:-1], 1)
        return signal.sosfilt(weighting.sos, x, axis=-1, zi=zi)[0]
    n = x.shape[-1]
    n_warm = int(np.ceil(np.log(_DECAY) / np.log(weighting.pole_radius)))
    reps = -(-n_warm // n)
    tail = np.concatenate([x] * reps, axis=-1)[..., -n_warm:] if reps > 1 else x[..., -n_warm:]
    zi = np.zeros((weighting.sos.shape[0], *x.shape[:-1], 2))
    _, zf = signal.sosfilt(weighting.sos, tail, axis=-1, zi=zi)
    y, _ = signal.sosfilt(weighting.sos, x, axis=-1, zi=zf)
    return y


@dataclass(frozen=True)
class DiscreteVehicle:
    """The exactly discretised (first-order hold) vehicle in modal form, outputs C, B1, B2.

    One member per conjugate pair of discrete eigenvalues (``weight`` 2, the real
    part is taken) and per real eigenvalue (``weight`` 1).

    Attributes
    ----------
    fs_hz : float
    eigenvalues : ndarray of complex, shape (m,)
    input_rows : ndarray of complex, shape (m, 8)
        Modal input map for ``(z_w, z_w')``.
    output_cols : ndarray of complex, shape (3, m)
        Carbody acceleration at C, B1, B2 per modal state (weights included).
    feedthrough : ndarray, shape (3, 8)
        Direct term of the held input.
    """

    fs_hz: float
    eigenvalues: NDArray[np.complex128]
    input_rows: NDArray[np.complex128]
    output_cols: NDArray[np.complex128]
    feedthrough: NDArray[np.float64]


def discrete_vehicle(vehicle: rr.Vehicle, fs_hz: float = 400.0) -> DiscreteVehicle:
    """Discretise eq. (17) exactly for piecewise-linear inputs and diagonalise it.

    State ``x = (p, p')``, input ``u = (z_w, z_w')``:
    ``x' = [[0, I], [−M⁻¹K, −M⁻¹C]] x + [[0, 0], [M⁻¹R, M⁻¹P]] u``; the
    acceleration at the points is ``c · p''`` with the rows ``c`` of
    :func:`railride.model.point_output_vectors`.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (Table 1).
    fs_hz : float
        Sample rate [Hz].

    Returns
    -------
    DiscreteVehicle

    Raises
    ------
    ValueError
        If ``fs_hz`` is not finite and positive, the vehicle has no damping (the
        periodic steady state does not exist), or the discrete system is not
        diagonalisable to working precision.
    """
    fs = positive_scalar("fs_hz", fs_hz, "Hz")
    s = system_matrices(vehicle)
    if not np.any(s.C):
        raise ValueError("the vehicle has no damping at all: its periodic steady state does not exist")
    n = s.M.shape[0]
    minv = np.linalg.inv(s.M)
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-minv @ s.K, -minv @ s.C]])
    b = np.block([[np.zeros((n, 8))], [minv @ s.R, minv @ s.P]])
    out = point_output_vectors(vehicle)
    c = out @ a[n:]
    d = out @ b[n:]
    ad, bd, cd, dd, _ = signal.cont2discrete((a, b, c, d), 1.0 / fs, method="foh")
    lam, vec = linalg.eig(ad)
    if np.linalg.cond(vec) > 1e8:
        raise ValueError("the discretised vehicle is not diagonalisable to working precision")
    if np.max(np.abs(lam)) >= 1.0:
        raise ValueError("the vehicle has an undamped mode: its periodic steady state does not exist")
    rows = np.linalg.solve(vec, bd)
    cols = cd @ vec
    real = np.abs(lam.imag) <= 1e-12 * np.abs(lam)
    keep = real | (lam.imag > 0)
    weight = np.where(real, 1.0, 2.0)[keep]
    return DiscreteVehicle(fs, lam[keep], rows[keep], cols[:, keep] * weight, dd)


def carbody_acceleration(
    model: DiscreteVehicle, inputs: WheelsetInputs, *, start: str = "periodic"
) -> NDArray[np.float64]:
    """Vertical carbody acceleration at C, B1, B2 [m/s²], periodic steady state or from rest, shape (3, n).

    Each mode obeys ``xi[n+1] = lambda xi[n] + g[n]``, a first-order recursion run by
    :func:`scipy.signal.lfilter`. ``start="periodic"``: a first pass from ``xi[0] = 0`` gives the state
    ``xi[N]`` after one period; the periodic solution starts from
    ``xi_p[0] = xi[N] / (1 − lambda^N)`` (then ``xi_p[N] = xi_p[0]``), and a second
    pass runs from there. ``start="rest"`` (inputs that are not periodic, a measured profile): the one pass
    from ``xi[0] = 0``; the caller discards the run-in while the slowest mode forgets the start
    (:func:`run_in_samples`).

    Parameters
    ----------
    model : DiscreteVehicle
        From :func:`discrete_vehicle`.
    inputs : WheelsetInputs
        One period of the wheelset inputs (or inputs from the start of a run), at the same sample rate.
    start : {"periodic", "rest"}
        The modal state at the first sample.

    Returns
    -------
    ndarray, shape (3, n)
        Acceleration at C, B1, B2.

    Raises
    ------
    TypeError
        If the arguments are of the wrong types.
    ValueError
        If their sample rates differ, or ``start`` is neither "periodic" nor "rest".

    """
    if not isinstance(model, DiscreteVehicle) or not isinstance(inputs, WheelsetInputs):
        raise TypeError(
            f"carbody_acceleration needs a DiscreteVehicle and WheelsetInputs, got {type(model).__name__} and "
            f"{type(inputs).__name__}"
        )
    if abs(model.fs_hz - inputs.fs_hz) > 1e-9 * model.fs_hz:
        raise ValueError(f"sample rates differ: vehicle {model.fs_hz:g} Hz, inputs {inputs.fs_hz:g} Hz")
    if start not in ("periodic", "rest"):
        raise ValueError(f"start must be 'periodic' or 'rest', got {_checks.show(start)}")
    u = np.concatenate([inputs.z, inputs.z_dot])  # (8, n)
    n = u.shape[1]
    g = model.input_rows.real @ u + 1j * (model.input_rows.imag @ u)  # (m, n), real products
    xi = np.empty_like(g)
    for i, lam in enumerate(model.eigenvalues):
        a = [1.0, -lam]
        if start == "rest":
            xi[i, 0] = 0.0
        else:
            end = signal.lfilter([1.0], a, g[i])[-1]  # xi[N] from xi[0] = 0
            xi[i, 0] = end / (1.0 - lam**n)  # periodic: xi[N] = xi[0]
        xi[i, 1:] = signal.lfilter([1.0], a, g[i, :-1], zi=[lam * xi[i, 0]])[0]
    return (model.output_cols @ xi).real + model.feedthrough @ u


def run_in_samples(model: DiscreteVehicle, weighting: DigitalWeighting, decay: float = 1e-6) -> int:
    """Samples a run from rest needs before its start is forgotten: the slowest pole of the vehicle or the weighting
    decays to ``decay`` of its initial value.

    Parameters
    ----------
    model : DiscreteVehicle
        From :func:`discrete_vehicle`.
    weighting : DigitalWeighting
        From :func:`digital_weighting`, at the same sample rate.
    decay : float
        Fraction of the initial transient left after the run-in, between 0 and 1.

    Returns
    -------
    int
        ``ceil(ln(decay) / ln(r))`` with ``r`` the largest pole modulus.

    Raises
    ------
    ValueError
        If ``decay`` is not between 0 and 1, or the sample rates differ.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.simulation import digital_weighting, discrete_vehicle, run_in_samples
    >>> n = run_in_samples(discrete_vehicle(rr.PAPER_VEHICLE), digital_weighting(400.0))
    >>> 10.0 < n / 400.0 < 60.0  # seconds
    True
    """
    d = _checks.positive_scalar("decay", decay, "")
    if d >= 1:
        raise ValueError(f"decay must be between 0 and 1, got {decay!r}")
    if abs(model.fs_hz - weighting.fs_hz) > 1e-9 * model.fs_hz:
        raise ValueError(f"sample rates differ: vehicle {model.fs_hz:g} Hz, weighting {weighting.fs_hz:g} Hz")
    r = max(float(np.max(np.abs(model.eigenvalues))), weighting.pole_radius)
    return int(np.ceil(np.log(d) / np.log(r)))
