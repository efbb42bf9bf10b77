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
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from railride import _checks
from railride._checks import band, frequency_grid, speed_ms
from railride._checks import speed_kmh as checked_speed_kmh
from railride.model import point_output_vectors, system_matrices
from railride.track import temporal_psd, track_coefficient
from railride.vehicle import Vehicle, checked_vehicle, wheelset_offsets

POINTS = ("C", "B1", "B2")
"""The carbody reference points: centre, above bogie 1 (front), above bogie 2 (rear)."""

DEFAULT_BAND_HZ = (0.5, 20.0)
"""Band of :func:`rms_acceleration` for a vehicle when none is given: the widest band of eqs. (26)–(27)."""

TAIL_GRADING = 8
"""Away from a resonance the automatic grid (:func:`resolving_grid`) steps at most ``d / 8``, ``d`` the distance
to the resonance frequency, so the tails of the peak are followed as closely as its top."""

HALVING_TOLERANCE = 5e-4
"""Accuracy of a vehicle's grid, checked after integrating: N_MVZ (or the rms) on the grid and on the grid
halved (a node inserted in every interval) must agree within 0.05 %, half the book's 0.1 % guarantee. The grid
is halved until they do (at most :data:`MAX_REFINEMENTS` times), and the result on the grid that passed is
returned, so the guarantee is verified, not assumed, for every vehicle."""

POSTERIORI_TOLERANCE = 2e-3
"""Accuracy check of a transfer built by hand (``PointTransfer(...)`` without modes, so the a-priori rules of
:func:`check_resolved` cannot be applied): the result on the grid and on every other node of it must agree
within 0.2 %; a transfer that fails is refused. A transfer from :func:`point_transfer` is checked a priori
instead (resonances and delay ripple resolved). Only the vehicle itself gets the verified 0.1 % guarantee
(:data:`HALVING_TOLERANCE`): pass the vehicle, or solve on ``comfort_grid(vehicle=..., speed_kmh=...)``."""

MAX_REFINEMENTS = 4
"""Largest number of halvings of a vehicle's grid when the check asks for it."""

MAX_NODES = _checks.MAX_NODES
"""Largest grid a vehicle is solved on (:data:`railride._checks.MAX_NODES`: the memory budget and the time)."""

DEFAULT_STEP_HZ = 0.04
"""Default (coarsest) spacing of an integration grid [Hz]: halving it changes N_MVZ of Table 1 by at most 0.01 %."""

_CHUNK = 2**20  # speeds x frequencies evaluated at once: bounds the memory of a sweep (~50 MB)


def _blocks(n_speeds: int, n_nodes: int) -> range:
    """Starts of the blocks of speeds evaluated at once (at most :data:`_CHUNK` speed-node pairs each)."""
    return range(0, n_speeds, max(1, _CHUNK // max(n_nodes, 1)))


@dataclass(frozen=True)
class PointTransfer:
    """Speed-independent transfer from the wheelset inputs to the carbody points.

    Attributes
    ----------
    f_hz : ndarray, shape (n_f,)
        Frequencies [Hz], strictly ascending.
    h : ndarray of complex, shape (3, 4, n_f)
        Displacement of point C, B1, B2 per unit displacement of wheelset 1–4.
    a_c, a_b : float
        Half wheelbases of the carbody and the bogie [m]; wheelset ``j`` sits
        at ``d_j = ±a_c ± a_b`` ahead of the carbody centre (eq. 1).
    resonances : tuple of (name, frequency_hz, damping_ratio), or None
        The vehicle's modes, filled in by :func:`point_transfer`; the integrals
        (:func:`rms_acceleration`, :func:`~railride.comfort.comfort_index`) use
        them to check that every mode is damped and the grid resolves it. A
        transfer built by hand has ``None``, and the integrals check their
        accuracy a posteriori instead (:data:`POSTERIORI_TOLERANCE`).

    Raises
    ------
    ValueError
        If ``f_hz`` is not a valid grid, ``h`` is not finite of shape ``(3, 4, n_f)``,
        or the half wheelbases are not finite, non-zero, ``|a_b| < |a_c|`` of one sign.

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
    resonances: tuple[tuple[str, float, float], ...] | None = None

    def __post_init__(self) -> None:
        f = frequency_grid("PointTransfer.f_hz", self.f_hz)
        h = np.asarray(self.h)
        if h.dtype.kind not in "iufc" or h.shape != (3, 4, f.size):
            raise ValueError(f"PointTransfer.h must be numbers of shape (3, 4, {f.size}), got shape {h.shape}")
        _checks.finite_result("PointTransfer.h", h, "this transfer")
        for name in ("a_c", "a_b"):
            value = _checks.scalar(f"PointTransfer.{name}", getattr(self, name), "m")
            if not np.isfinite(value) or value == 0:
                raise ValueError(f"PointTransfer.{name} must be finite and non-zero, got {value!r}")
            object.__setattr__(self, name, value)
        if abs(self.a_b) >= abs(self.a_c) or self.a_b * self.a_c < 0:
            raise ValueError(f"PointTransfer needs |a_b| < |a_c| with the same sign, got {self.a_b!r}, {self.a_c!r}")
        object.__setattr__(self, "f_hz", f)
        object.__setattr__(self, "h", h.astype(complex))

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

    @property
    def delay_period_hz(self) -> float:
        """Period [Hz per (m/s)] of the ripple of the longest wheelset delay: ``V / (2 (|a_c| + |a_b|))`` at 1 m/s.

        Examples
        --------
        >>> import railride as rr
        >>> t = rr.point_transfer(rr.PAPER_VEHICLE, [1.0])
        >>> round(t.delay_period_hz * 20 / 3.6, 4)  # at 20 km/h, in Hz
        0.2577
        """
        return 1.0 / (2 * (abs(self.a_c) + abs(self.a_b)))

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
        return PointTransfer(self.f_hz, self.h, -self.a_c, -self.a_b, self.resonances)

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
        v = speed_ms(speed_kmh)
        _checks.evaluations(v.size, self.f_hz.size, "the frequency response")
        flat = v.reshape(-1)
        out = np.empty((flat.size, 3, self.f_hz.size), dtype=complex)
        h1, h2, h3, h4 = (self.h[:, j] for j in range(4))
        for start in _blocks(flat.size, self.f_hz.size):
            part = flat[start : start + max(1, _CHUNK // self.f_hz.size)]
            slowness = (self.omega / part[:, None])[:, None, :]  # (block, 1, n_f) rad/m
            a = np.exp(1j * self.a_c * slowness)
            b = np.exp(1j * self.a_b * slowness)
            out[start : start + part.size] = a * (h1 * b + h2 * b.conj()) + a.conj() * (h3 * b + h4 * b.conj())
        return out.reshape(v.shape + (3, self.f_hz.size))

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


def modal_resonances(vehicle: Vehicle) -> tuple[tuple[str, float, float], ...]:
    """The vehicle's modes as ``(name, frequency_hz, damping_ratio)``: what every grid is built to resolve.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    tuple of (str, float, float)
        One entry per mode of :func:`railride.modes`, in its order.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle.
    """
    from railride.modal import modes  # late: modal -> model -> vehicle, no cycle at import

    return tuple((m.name, m.frequency_hz, m.damping_ratio) for m in modes(checked_vehicle("vehicle", vehicle)))


def accepted_vehicle(vehicle: object, name: str = "vehicle") -> Vehicle:
    """``vehicle`` if every comfort path (N_MVZ, the standard method, Sperling, every figure) accepts it.

    The one acceptance rule of the library for a vehicle whose response is
    computed: it is a :class:`~railride.Vehicle` (``TypeError`` otherwise)
    and every mode is damped above the floor (:func:`check_damped`,
    ``ValueError`` with the same message on every path). What grid its
    response is then integrated on is each path's business, by the one
    mechanism :func:`resolved_transfer`.

    Parameters
    ----------
    vehicle : Vehicle
    name : str
        The argument's name, for the message.

    Returns
    -------
    Vehicle
        ``vehicle`` itself.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle.
    ValueError
        If a mode is damped below :data:`~railride._checks.MIN_DAMPING_RATIO`.
    """
    vehicle = checked_vehicle(name, vehicle)
    check_damped(modal_resonances(vehicle))
    return vehicle


def point_transfer(vehicle: Vehicle, f_hz: ArrayLike) -> PointTransfer:
    """Solve the speed-independent transfer of eq. (17) on the grid ``f_hz``.

    One batched complex solve of the 7×7 dynamic stiffness per frequency,
    after checking that it is well conditioned: the mass-normalised dynamic
    stiffness ``M^-1/2 (K − omega² M + i omega C) M^-1/2`` must have a
    (Frobenius-norm) condition number below
    :data:`~railride._checks.MAX_CONDITION_NUMBER` at every node. The result
    serves every speed (see :meth:`PointTransfer.frf`).

    Parameters
    ----------
    vehicle : Vehicle
    f_hz : array_like, shape (n_f,)
        Strictly ascending frequencies [Hz] within
        :data:`~railride._checks.FREQUENCY_RANGE_HZ`.

    Returns
    -------
    PointTransfer
        With the vehicle's modes in ``resonances``.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle or ``f_hz`` not real numbers.
    ValueError
        If the grid is empty, not ascending or out of range, or the solve is
        ill-conditioned at some node (e.g. exactly at an undamped resonance).

    Examples
    --------
    >>> import railride as rr
    >>> from railride import point_transfer
    >>> t = point_transfer(rr.PAPER_VEHICLE, rr.comfort_grid())
    >>> t.f_hz[0], t.f_hz[-1], t.h.shape
    (np.float64(0.5), np.float64(20.0), (3, 4, 489))
    """
    vehicle = checked_vehicle("vehicle", vehicle)
    f = frequency_grid("f_hz", f_hz)
    _node_count(f.size)
    return _solve(vehicle, f, modal_resonances(vehicle))


def _node_count(n: int, why: str = "", limit: int = _checks.MAX_NODES) -> None:
    """``ValueError`` before anything is allocated if a grid of ``n`` nodes exceeds ``limit``."""
    if n > limit:
        raise ValueError(
            f"a frequency grid of {n} nodes{why} is more than the {limit} this solve may use (memory budget "
            f"{_checks.MEMORY_BUDGET_BYTES / 2**30:g} GiB, a few seconds): use a coarser df_hz or a higher lowest speed"
        )


def _solve(vehicle: Vehicle, f: NDArray[np.float64], resonances: tuple[tuple[str, float, float], ...]) -> PointTransfer:
    """The transfer on ``f``, solved in blocks of :data:`~railride._checks.SOLVE_BLOCK` nodes (bounded memory)."""
    s = system_matrices(vehicle)
    d = 1 / np.sqrt(np.diag(s.M))  # mass normalisation: every entry in 1/s^2, so the condition number means something
    out = point_output_vectors(vehicle)
    h = np.empty((3, 4, f.size), dtype=complex)
    for start in range(0, f.size, _checks.SOLVE_BLOCK):
        block = f[start : start + _checks.SOLVE_BLOCK]
        h[:, :, start : start + block.size] = _solve_block(s, d, out, block, resonances)
    _checks.finite_result("the transfer", h, "this vehicle and grid")
    return PointTransfer(f_hz=f, h=h, a_c=vehicle.a_c, a_b=vehicle.a_b, resonances=resonances)


def _solve_block(s, d, out, f, resonances) -> NDArray[np.complex128]:
    """``c_k (K - w² M + i w C)⁻¹ (R + i w P)`` on one block of nodes, refused where it is ill-conditioned."""
    w = 2 * np.pi * f[:, None, None]
    scaled = d[:, None] * (s.K - w**2 * s.M + 1j * w * s.C) * d  # (n_f, 7, 7)
    with np.errstate(all="ignore"):
        try:
            inv = np.linalg.inv(scaled)
        except np.linalg.LinAlgError:
            inv = np.full_like(scaled, np.inf)

        def frobenius(a: NDArray[np.complex128]) -> NDArray[np.float64]:
            return np.sqrt(np.einsum("fij,fij->f", a.real, a.real) + np.einsum("fij,fij->f", a.imag, a.imag))

        kappa = frobenius(scaled) * frobenius(inv)
    bad = ~np.isfinite(kappa) | (kappa > _checks.MAX_CONDITION_NUMBER)
    if np.any(bad):
        i = int(np.argmax(np.where(np.isfinite(kappa), kappa, np.inf)))
        near = min(resonances, key=lambda r: abs(r[1] - f[i]))
        why = (
            f"mode {near[0]!r} ({near[1]:.4g} Hz) is undamped there"
            if near[2] < _checks.MIN_DAMPING_RATIO
            else "the stiffness, damping and mass values are too far apart"
        )
        raise ValueError(
            f"the dynamic stiffness is ill-conditioned at {f[i]:.6g} Hz (condition number {kappa[i]:.1e} > "
            f"{_checks.MAX_CONDITION_NUMBER:.0e}): the solve would lose the digits the response needs; {why}"
        )
    # (K - w² M + i w C)⁻¹ = D inv D with D = diag(d): the inverse the condition number needed serves the solve
    q = (d[:, None] * inv * d) @ (s.R + 1j * w * s.P)  # (n_f, 7, 4)
    return np.einsum("kd,fdj->kjf", out, q)


def _transfer(model: object, what: str) -> PointTransfer:
    if isinstance(model, Vehicle):
        raise TypeError(
            f"{what} needs a PointTransfer, not a Vehicle: its result is sampled on the transfer's grid, so pass "
            "railride.point_transfer(vehicle, f_hz) (e.g. f_hz = railride.comfort_grid(vehicle=vehicle))"
        )
    if not isinstance(model, PointTransfer):
        raise TypeError(f"{what} needs a PointTransfer (from railride.point_transfer), got {type(model).__name__}")
    return model


def acceleration_psd(transfer: PointTransfer, speed_kmh: ArrayLike, track: str = "low") -> NDArray[np.float64]:
    """PSD of the vertical acceleration at C, B1, B2, ``G(omega) omega⁴ |H_k|²`` (eqs. 22–23).

    Units (m/s²)² per rad/s in the paper's convention, ``sigma² = (1/pi) ∫_0^∞ G d omega``
    (see :mod:`railride.track`), on the transfer's grid.

    Parameters
    ----------
    transfer : PointTransfer
        From :func:`point_transfer`.
    speed_kmh : array_like
        Running speed(s) [km/h] within :data:`~railride._checks.SPEED_RANGE_KMH`.
    track : {"low", "high"}
        Track quality (eq. 2).

    Returns
    -------
    ndarray
        PSD [(m/s²)² / (rad/s)], shape ``speed.shape + (3, n_f)``, rows C, B1, B2.

    Raises
    ------
    TypeError
        If ``transfer`` is not a PointTransfer: a Vehicle is refused with a
        message saying what to pass, since the PSD is only meaningful with its grid.
    ValueError
        For a speed outside :data:`~railride._checks.SPEED_RANGE_KMH` or an unknown track.

    Examples
    --------
    >>> import railride as rr
    >>> from railride import acceleration_psd
    >>> t = rr.point_transfer(rr.PAPER_VEHICLE, [1.0, 2.0, 4.0])
    >>> acceleration_psd(t, [200.0, 250.0]).shape
    (2, 3, 3)
    """
    transfer = _transfer(transfer, "acceleration_psd")
    a = track_coefficient(track)
    omega = transfer.omega
    kmh = checked_speed_kmh(speed_kmh)
    _checks.evaluations(kmh.size, omega.size, "the acceleration PSD")
    flat = kmh.reshape(-1)
    psd = np.empty((flat.size, 3, omega.size))
    for start in _blocks(flat.size, omega.size):
        part = flat[start : start + max(1, _CHUNK // omega.size)]
        g = temporal_psd(omega, part * _checks.KMH, a)  # (block, n_f)
        psd[start : start + part.size] = g[:, None, :] * omega**4 * np.abs(transfer.frf(part)) ** 2
    _checks.finite_result("the acceleration PSD", psd, lambda: f"speed_kmh = {_checks.show(speed_kmh)}")
    return psd.reshape(kmh.shape + (3, omega.size))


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
            f"band ({lo}, {hi}) Hz must start and end on grid nodes; the grid spans {f[0]:.6g}–{f[-1]:.6g} Hz"
        )
    inside = (f >= lo - tol) & (f <= hi + tol)
    w = np.zeros_like(f)
    d = np.diff(2 * np.pi * f)
    seg = inside[:-1] & inside[1:]
    w[:-1] += np.where(seg, d / 2, 0.0)
    w[1:] += np.where(seg, d / 2, 0.0)
    return w


def _every_other_node_weights(f: NDArray[np.float64], lo: float, hi: float) -> NDArray[np.float64]:
    """Trapezoid weights on every other node of the band (both edges kept), scattered back onto ``f``."""
    tol = 1e-9
    idx = np.flatnonzero((f >= lo - tol) & (f <= hi + tol))
    keep = np.unique(np.concatenate([idx[::2], idx[-1:]]))
    w = np.zeros_like(f)
    w[keep] = band_weights(f[keep], lo, hi)
    return w


def resolving_grid(
    edges_hz: ArrayLike,
    df_hz: float,
    resonances: tuple[tuple[str, float, float], ...] = (),
    delay_period_hz: float | None = None,
    max_nodes: int = _checks.MAX_NODES,
) -> NDArray[np.float64]:
    """A frequency grid with every edge a node, fine enough for every resonance and for the wheelset delays.

    Between consecutive ``edges_hz`` the nodes are evenly spaced at most
    ``min(df_hz, delay_period_hz / STEPS_PER_DELAY_PERIOD)`` apart (the grid of
    old when no refinement is needed, node for node). Each interval is then
    split evenly where a resonance ``(name, f_n, zeta)`` asks for finer steps:
    at most ``2 zeta f_n / STEPS_PER_HALF_POWER_WIDTH`` across its half-power
    width and at most ``d / TAIL_GRADING`` at a distance ``d`` from ``f_n``.

    Parameters
    ----------
    edges_hz : array_like
        Band edges [Hz]; each becomes a node.
    df_hz : float
        Largest spacing [Hz].
    resonances : tuple of (name, frequency_hz, damping_ratio)
        The modes to resolve (as in :attr:`PointTransfer.resonances`).
    delay_period_hz : float or None
        Ripple period of the wheelset delays at the lowest speed [Hz], or ``None``.
    max_nodes : int
        Largest grid accepted (default :data:`~railride._checks.MAX_NODES`).

    Returns
    -------
    ndarray
        Strictly increasing frequencies [Hz].
    """
    edges = np.unique(_checks.frequency("edges_hz", edges_hz))
    step = df_hz
    if delay_period_hz is not None:
        step = min(step, delay_period_hz / _checks.STEPS_PER_DELAY_PERIOD)
    counts = [int(np.ceil((hi - lo) / step - 1e-9)) for lo, hi in zip(edges[:-1], edges[1:], strict=True)]
    limit = f" (steps of {step:.3g} Hz over {edges[0]:g}–{edges[-1]:g} Hz)"
    _node_count(sum(counts) + 1, limit, max_nodes)
    pieces = [np.linspace(lo, hi, n + 1) for lo, hi, n in zip(edges[:-1], edges[1:], counts, strict=True)]
    base = np.unique(np.concatenate(pieces))
    sharp = [(fn, z * fn) for _, fn, z in resonances if z < 1]
    if not sharp:
        return base
    lo, hi = base[:-1], base[1:]
    need = np.full(lo.shape, np.inf)
    for fn, gamma in sharp:
        dmin = np.where((lo <= fn) & (fn <= hi), 0.0, np.minimum(np.abs(lo - fn), np.abs(hi - fn)))
        need = np.minimum(need, np.maximum(2 * gamma / _checks.STEPS_PER_HALF_POWER_WIDTH, dmin / TAIL_GRADING))
    parts = np.maximum(np.ceil(np.minimum((hi - lo) / need, 2.0 * _checks.MAX_NODES) - 1e-9), 1).astype(int)
    if np.all(parts == 1):
        return base
    _node_count(int(parts.sum()) + 1, " (refined for the resonances)", max_nodes)
    out = [base[:1]]
    for a, b, n in zip(lo, hi, parts, strict=True):
        out.append(np.linspace(a, b, n + 1)[1:] if n > 1 else np.array([b]))
    return np.concatenate(out)


def check_damped(resonances: tuple[tuple[str, float, float], ...] | None) -> None:
    """``ValueError`` unless every mode is damped above :data:`~railride._checks.MIN_DAMPING_RATIO`.

    The message is the same on every path (N_MVZ, the standard method, Sperling's W_z, every figure), so a
    vehicle refused by one is refused by all in the same words.

    Parameters
    ----------
    resonances : tuple of (name, frequency_hz, damping_ratio), or None
        The modes (:func:`modal_resonances`); ``None`` (a transfer built by hand) checks nothing.

    Raises
    ------
    ValueError
        Naming the first mode damped below the floor.
    """
    for name, fn, zeta in resonances or ():
        if zeta < _checks.MIN_DAMPING_RATIO:
            raise ValueError(
                f"mode {name!r} ({fn:.4g} Hz) is undamped (damping ratio {zeta:.2g}, below the floor "
                f"{_checks.MIN_DAMPING_RATIO:g}): the comfort index is unbounded at its resonance"
            )


def grid_problem(
    f_hz: NDArray[np.float64],
    resonances: tuple[tuple[str, float, float], ...] | None,
    delay_period_hz: float,
    speed_kmh: ArrayLike,
    bands: list[tuple[float, float]],
) -> str | None:
    """Why the grid ``f_hz`` is too coarse to integrate over ``bands`` at ``speed_kmh``, or ``None`` if it is not.

    The a-priori rules of every integrating path (N_MVZ, Sperling's W_z, the standard method's spectral lines):
    every resonance whose half-power width ``[f_n - zeta f_n, f_n + zeta f_n]`` meets a band spans at least
    :data:`~railride._checks.STEPS_PER_HALF_POWER_WIDTH` steps, and at the lowest speed every band has at least
    :data:`~railride._checks.STEPS_PER_DELAY_PERIOD` steps per period of the wheelset-delay ripple.

    Parameters
    ----------
    f_hz : ndarray
        Strictly ascending grid [Hz].
    resonances : tuple of (name, frequency_hz, damping_ratio), or None
        The modes to resolve (:func:`modal_resonances`); ``None``: only the delay ripple is checked.
    delay_period_hz : float
        Ripple period of the longest wheelset delay per m/s of speed (:attr:`PointTransfer.delay_period_hz`).
    speed_kmh : array_like
        The speeds [km/h] (the lowest sets the ripple period).
    bands : list of (lo, hi)
        The integration bands [Hz].

    Returns
    -------
    str or None
        The reason, in words, or ``None``.
    """
    f = np.asarray(f_hz, dtype=float)
    steps = np.diff(f)
    v_min = float(np.min(speed_kmh)) * _checks.KMH
    period = v_min * delay_period_hz
    for lo, hi in bands:
        inside = (f[:-1] >= lo - 1e-9) & (f[1:] <= hi + 1e-9)
        widest = float(steps[inside].max(initial=0.0))
        if widest > period / _checks.STEPS_PER_DELAY_PERIOD * (1 + 1e-9):
            return (
                f"the grid step {widest:.3g} Hz is too coarse for {v_min / _checks.KMH:.4g} km/h: the wheelset "
                f"delays make the response ripple with a period of {period:.3g} Hz, which needs at least "
                f"{_checks.STEPS_PER_DELAY_PERIOD} steps"
            )
        for name, fn, zeta in resonances or ():
            gamma = zeta * fn
            if zeta >= 1 or fn + gamma < lo or fn - gamma > hi:
                continue
            near = inside & (f[1:] > fn - gamma) & (f[:-1] < fn + gamma)
            widest = float(steps[near].max(initial=0.0))
            if widest > 2 * gamma / _checks.STEPS_PER_HALF_POWER_WIDTH * (1 + 1e-9):
                return (
                    f"the grid does not resolve mode {name!r} ({fn:.4g} Hz, damping ratio {zeta:.2g}): its "
                    f"half-power width {2 * gamma:.3g} Hz spans {2 * gamma / widest:.2g} grid steps, fewer than "
                    f"{_checks.STEPS_PER_HALF_POWER_WIDTH}"
                )
    return None


def check_resolved(
    transfer: PointTransfer, speed_kmh: NDArray[np.float64], bands: list[tuple[float, float]], remedy: str
) -> None:
    """Refuse (``ValueError``) to integrate ``transfer`` over ``bands`` at ``speed_kmh`` unless the grid is fine enough.

    With the transfer's modes: every mode damped (:func:`check_damped`); then the rules of
    :func:`grid_problem`. ``remedy`` says what to do instead.
    """
    check_damped(transfer.resonances)
    problem = grid_problem(transfer.f_hz, transfer.resonances, transfer.delay_period_hz, speed_kmh, bands)
    if problem is not None:
        raise ValueError(f"{problem}; {remedy}")


def _integrate(
    transfer: PointTransfer,
    speeds: NDArray[np.float64],
    a: float,
    bands: list[tuple[float, float]],
    gain2: NDArray[np.float64] | None,
    every_other: bool = True,
) -> tuple[NDArray[np.float64], NDArray[np.float64] | None]:
    """``(1/pi) ∫ G_k |W|² d omega`` per point on the grid and, with ``every_other``, on every other node of it
    (the grid halved the other way: the same PSD serves both), each of shape ``(n_speeds, 3)`` (speeds
    flattened, evaluated in chunks of bounded memory)."""
    f = transfer.f_hz
    gain = np.ones_like(f) if gain2 is None else gain2
    weights = np.stack([band_weights(f, lo, hi) for lo, hi in bands]) * gain
    if every_other:
        coarse = np.stack([_every_other_node_weights(f, lo, hi) for lo, hi in bands]) * gain
    flat = speeds.reshape(-1)
    chunk = max(1, _CHUNK // f.size)
    out = np.empty((flat.size, 3))
    half = np.empty((flat.size, 3))
    omega = transfer.omega
    for start in range(0, flat.size, chunk):
        part = flat[start : start + chunk]
        g = temporal_psd(omega, part * _checks.KMH, a)
        psd = g[:, None, :] * omega**4 * _frf_abs2(transfer, part)  # (chunk, 3, n_f), as eqs. (22)-(23)
        out[start : start + chunk] = np.einsum("skf,kf->sk", psd, weights) / np.pi
        if every_other:
            half[start : start + chunk] = np.einsum("skf,kf->sk", psd, coarse) / np.pi
    return out, (half if every_other else None)


def _frf_abs2(transfer: PointTransfer, speed_kmh: NDArray[np.float64]) -> NDArray[np.float64]:
    """``|H_k|²`` of :meth:`PointTransfer.frf` in real arithmetic, shape ``(n_speeds, 3, n_f)`` (speeds 1-D).

    With ``theta_1 = omega (a_c + a_b) / V`` and ``theta_2 = omega (a_c - a_b) / V`` the four delays give
    ``H = (h1 + h4) cos theta_1 + i (h1 - h4) sin theta_1 + (h2 + h3) cos theta_2 + i (h2 - h3) sin theta_2``:
    four real waves instead of complex exponentials and products (about a third faster).
    """
    slowness = transfer.omega / (speed_kmh[:, None] * _checks.KMH)  # (S, n_f) rad/m
    t1 = (transfer.a_c + transfer.a_b) * slowness
    t2 = (transfer.a_c - transfer.a_b) * slowness
    waves = (np.cos(t1)[:, None], np.sin(t1)[:, None], np.cos(t2)[:, None], np.sin(t2)[:, None])
    h1, h2, h3, h4 = (transfer.h[:, j] for j in range(4))
    terms = (h1 + h4, 1j * (h1 - h4), h2 + h3, 1j * (h2 - h3))  # (3, n_f) each
    re = sum(c.real * w for c, w in zip(terms, waves, strict=True))
    im = sum(c.imag * w for c, w in zip(terms, waves, strict=True))
    return re * re + im * im


def _change(coarse: NDArray[np.float64], fine: NDArray[np.float64]) -> NDArray[np.float64]:
    """Relative change of the square root (the rms, the index) from the coarse to the fine integral."""
    with np.errstate(all="ignore"):
        return np.where(fine > 0, np.abs(np.sqrt(coarse / fine) - 1), 0.0)


def _posteriori(change: NDArray[np.float64], what: str, remedy: str) -> None:
    if not np.all(change <= POSTERIORI_TOLERANCE):
        k = int(np.argmax(np.nanmax(np.where(np.isfinite(change), change, np.inf), axis=0)))
        raise ValueError(
            f"the grid does not resolve the response at {POINTS[k]}: on every other node {what} changes by "
            f"{100 * float(np.nanmax(change)):.2g} % (more than {100 * POSTERIORI_TOLERANCE:g} %); {remedy}"
        )


def band_integrals(
    transfer: PointTransfer,
    speed_kmh: ArrayLike,
    track: str,
    bands: list[tuple[float, float]],
    gain2: NDArray[np.float64] | None,
    what: str,
    remedy: str,
) -> NDArray[np.float64]:
    """``(1/pi) ∫ G_k(omega) |W(omega)|² d omega`` over the band of each point k (trapezoid rule).

    ``gain2`` is the squared weighting on the grid (``None``: unweighted).
    Checks the grid before integrating (:func:`check_resolved`), refuses a
    non-finite result and, for a transfer built by hand (no modes to check
    the grid against), compares with every other node
    (:data:`POSTERIORI_TOLERANCE`). Shape
    ``speed.shape + (3,)``.
    """
    speeds = checked_speed_kmh(speed_kmh)
    a = track_coefficient(track)
    _checks.evaluations(speeds.size, transfer.f_hz.size * (1 if transfer.resonances else 2), what)
    check_resolved(transfer, speeds, bands, remedy)
    out, half = _integrate(transfer, speeds, a, bands, gain2, every_other=transfer.resonances is None)
    _checks.finite_result(what, out, lambda: f"speed_kmh = {_checks.show(speed_kmh)}")
    if half is not None:  # built by hand: no modes to check the grid against
        _posteriori(_change(half, out), what, remedy)
    return out.reshape(speeds.shape + (3,))


def resolved_transfer(
    vehicle: Vehicle,
    bands: list[tuple[float, float]],
    speed_kmh: ArrayLike,
    df_hz: float,
    gain: Any = None,
    what: str = "the result",
    track: str = "low",
) -> tuple[PointTransfer, NDArray[np.float64]]:
    """Solve ``vehicle`` on a grid that passes every accuracy check for ``bands`` at ``speed_kmh``.

    Starts from :func:`resolving_grid` (band edges as nodes, resonances and
    delay ripple resolved a priori), then solves the grid and the grid halved
    and compares: while they differ by more than :data:`HALVING_TOLERANCE` the
    halved grid becomes the grid. Returns the grid that passed. ``gain(f)``
    gives the squared weighting on a grid (``None``: unweighted).

    Parameters
    ----------
    vehicle : Vehicle
    bands : list of (lo, hi)
        The band of each point C, B1, B2 [Hz].
    speed_kmh : float or array
        Running speeds [km/h].
    df_hz : float
        Largest spacing of the starting grid [Hz].
    gain : callable or None
        ``gain(f_hz)`` gives the squared weighting on a grid.
    what : str
        Names the result in error messages.
    track : {"low", "high"}

    Returns
    -------
    transfer : PointTransfer
        The vehicle solved on the accepted grid.
    integrals : ndarray, shape (n_speeds, 3)
        ``(1/pi) ∫ G_k |W|² d omega`` per (flattened) speed and point.
    """
    vehicle = checked_vehicle("vehicle", vehicle)
    speeds = checked_speed_kmh(speed_kmh)
    resonances = modal_resonances(vehicle)
    check_damped(resonances)
    delay = float(speeds.min()) * _checks.KMH / (2 * (vehicle.a_c + vehicle.a_b))
    edges = sorted({e for lo, hi in bands for e in (lo, hi)})
    # the grid is always checked once halved: it may have at most half the nodes one solve may use
    f = resolving_grid(edges, df_hz, resonances, delay, max_nodes=MAX_NODES // 2)
    _checks.evaluations(speeds.size, 2 * f.size, what)  # the grid halved is integrated at every speed
    a = track_coefficient(track)

    for _ in range(MAX_REFINEMENTS + 1):
        # the grid halved: its even nodes are the grid, so one solve and one PSD give both integrals
        finer = np.empty(2 * f.size - 1)
        finer[0::2], finer[1::2] = f, (f[1:] + f[:-1]) / 2
        fine_transfer = _solve(vehicle, finer, resonances)
        gain2 = None if gain is None else gain(finer)
        fine, coarse = _integrate(fine_transfer, speeds, a, bands, gain2, every_other=True)
        _checks.finite_result(what, fine, lambda: f"speed_kmh = {_checks.show(speed_kmh)}")
        change = _change(coarse, fine)
        if np.all(change <= HALVING_TOLERANCE):
            transfer = PointTransfer(f, fine_transfer.h[:, :, 0::2], vehicle.a_c, vehicle.a_b, resonances)
            return transfer, coarse
        if 2 * finer.size > MAX_NODES or speeds.size * 2 * finer.size > _checks.MAX_EVALUATIONS:
            break
        f = finer
    many = " at this many speeds" if 2 * finer.size <= MAX_NODES else ""
    raise ValueError(
        f"{what} is not converged even on {finer.size} nodes: halving the grid still changes it by "
        f"{100 * float(np.nanmax(change)):.2g} %; this vehicle's response is too sharp to integrate{many} "
        "within the memory and time of one call"
    )


def rms_acceleration(
    model: Vehicle | PointTransfer,
    speed_kmh: ArrayLike,
    track: str = "low",
    band_hz: tuple[float, float] | None = None,
) -> NDArray[np.float64]:
    """RMS vertical acceleration at C, B1, B2, ``sqrt((1/pi) ∫ G_k d omega)`` (eqs. 24–25) [m/s²].

    Integrates :func:`acceleration_psd` over ``band_hz`` by the trapezoid rule in ``omega``.

    Parameters
    ----------
    model : Vehicle or PointTransfer
        A vehicle (solved on a grid fine enough for its modes and the speeds,
        :func:`resolved_transfer`) or a transfer from :func:`point_transfer`.
    speed_kmh : array_like
        Running speed(s) [km/h] within :data:`~railride._checks.SPEED_RANGE_KMH`.
    track : {"low", "high"}
        Track quality (eq. 2).
    band_hz : (float, float), optional
        Integration band [Hz]; both edges must be nodes of the transfer's grid.
        Default: the transfer's whole grid, or :data:`DEFAULT_BAND_HZ` for a vehicle.

    Returns
    -------
    ndarray
        RMS acceleration [m/s²], shape ``speed.shape + (3,)`` (C, B1, B2).
        Unweighted; the comfort index weights it (:func:`railride.comfort_index`).

    Raises
    ------
    TypeError
        For a model that is neither a Vehicle nor a PointTransfer, or a speed of the wrong type.
    ValueError
        If the band is not ``lo < hi`` with both edges on grid nodes, for an unknown ``track``, a speed out
        of range, an undamped mode, or a grid that does not resolve the response.

    Examples
    --------
    >>> import railride as rr
    >>> from railride import rms_acceleration
    >>> t = rr.point_transfer(rr.PAPER_VEHICLE, rr.comfort_grid())
    >>> rms_acceleration(t, 250.0).round(3)  # 0.5–20 Hz
    array([0.236, 0.346, 0.425])
    >>> rms_acceleration(t, 250.0, band_hz=(0.5, 10.0)).shape
    (3,)
    """
    if isinstance(model, Vehicle):
        lo, hi = band("band_hz", *(DEFAULT_BAND_HZ if band_hz is None else _pair(band_hz)))
        speeds = checked_speed_kmh(speed_kmh)
        _, out = resolved_transfer(model, [(lo, hi)] * 3, speeds, DEFAULT_STEP_HZ, None, "the rms acceleration", track)
        return np.sqrt(out).reshape(speeds.shape + (3,))
    model = _transfer(model, "rms_acceleration")
    f = model.f_hz
    lo, hi = (f[0], f[-1]) if band_hz is None else band("band_hz", *_pair(band_hz))
    remedy = "pass the vehicle itself, or solve the transfer on a finer grid"
    return np.sqrt(band_integrals(model, speed_kmh, track, [(lo, hi)] * 3, None, "the rms acceleration", remedy))


def _pair(edges: Any) -> tuple[Any, Any]:
    if not isinstance(edges, (tuple, list)) or len(edges) != 2:
        raise TypeError(f"band_hz must be a pair (lower, upper) in Hz, got {_checks.show(edges)}")
    return edges[0], edges[1]
