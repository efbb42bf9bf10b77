"""The track in the time domain: the vertical profile under the four wheelsets synthesised from eq. (2) as a line
spectrum, with the wheelsets' delays, on a stationary track or one of sections of different roughness.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

import railride as rr
from railride import _checks
from railride._checks import MAX_SEED, flag, positive_scalar, speed_ms, whole_number
from railride.response import grid_problem, modal_resonances
from railride.track import temporal_psd, track_coefficient
from railride.vehicle import checked_vehicle

WINDOW_S = 5.0
"""Length of the EN 12299 rms windows [s]: the standard method's, and the shortest a section of a track may be."""

ZONE_S = 300.0
"""EN 12299's zone [s]: five minutes, 60 windows of 5 s, each zone one index."""

MAX_RECORD_SAMPLES = 2**20
"""Most samples one synthesised record may hold: about 1.05 million, 2 621 s (44 minutes, nine EN 12299 zones) at
400 Hz. A record is simulated alone, at about 500 B per sample (the four wheelset inputs and rates, each mode's
recursion, the three weighted outputs) plus its spectral lines and the records of the predicted spread: measured
630 MiB and 11 s of CPU at the bound, inside :data:`railride._checks.MEMORY_BUDGET_BYTES`."""


MAX_TOTAL_SAMPLES = 2**23
"""Most samples one call may simulate over all its speeds and records: 8.4 million, 69 records of 5 minutes at
400 Hz. The records run one after another (memory as one record: 280 MiB measured), at about 2.5 µs of CPU per
sample on the project's 2-core machine: 21 s at the bound."""


SECTION_TRANSITION = 0.1
"""Length of the smooth (raised-cosine) change of amplitude between two track sections, as a fraction of a
section: the track level has no step, and the vehicle sees the new quality come in over about a tenth of a
section."""


@dataclass(frozen=True)
class WheelsetInputs:
    """Track level and its rate under wheelsets 1–4, sampled over one period of the record.

    Attributes
    ----------
    fs_hz : float
        Sample rate [Hz]; sample ``n`` is at ``t = n / fs``.
    z, z_dot : ndarray, shape (4, n)
        ``z_wj(t)`` [m] and ``dz_wj/dt`` [m/s].
    f_hz : ndarray, shape (n_lines,)
        Frequencies of the spectral lines ``k / T`` [Hz].
    coefficients : ndarray of complex, shape (n_lines,)
        ``c_k`` of the irregularity seen by the carbody centre, ``eta(Vt) = Σ Re(c_k e^{i omega_k t})`` [m].
    """

    fs_hz: float
    z: NDArray[np.float64]
    z_dot: NDArray[np.float64]
    f_hz: NDArray[np.float64]
    coefficients: NDArray[np.complex128]


def record_samples(duration_s: object, fs_hz: object) -> tuple[float, float, int]:
    dur = positive_scalar("duration_s", duration_s, "s")
    fs = positive_scalar("fs_hz", fs_hz, "Hz")
    if dur * fs > MAX_RECORD_SAMPLES:
        raise ValueError(
            f"duration_s * fs_hz = {dur:g} s x {fs:g} Hz = {dur * fs:.3g} samples, more than the {MAX_RECORD_SAMPLES} "
            f"one record may hold (memory budget {_checks.MEMORY_BUDGET_BYTES / 2**30:g} GiB): at {fs:g} Hz at most "
            f"{MAX_RECORD_SAMPLES / fs:.0f} s"
        )
    n = int(round(dur * fs))
    if abs(n - dur * fs) > 1e-6 * max(1.0, dur * fs):
        raise ValueError(f"duration_s * fs_hz must be a whole number of samples, got {dur!r} s at {fs!r} Hz")
    return dur, fs, n


def _unit_draws(n_lines: int, seed: int, realisation: int, random_amplitudes: bool) -> NDArray[np.complex128]:
    """Complex coefficients of unit mean square modulus, ``E|u|² = 2``, one per line."""
    rng = np.random.default_rng([seed, realisation])
    if random_amplitudes:
        return rng.standard_normal(n_lines) + 1j * rng.standard_normal(n_lines)
    return np.sqrt(2.0) * np.exp(2j * np.pi * rng.random(n_lines))


def checked_sections(sections: object, n_max: int) -> tuple[float, ...] | None:
    """The relative amplitudes of the track sections: ``None``, or 1 to ``n_max`` finite values >= 0, not all 0."""
    if sections is None:
        return None
    amps = np.atleast_1d(_checks.real_array("sections", sections, "(relative amplitudes)"))
    if amps.ndim != 1:
        raise ValueError(f"sections must be a one-dimensional sequence of relative amplitudes, got shape {amps.shape}")
    if not np.all(np.isfinite(amps)) or np.any(amps < 0) or not np.any(amps > 0):
        raise ValueError(
            f"sections must hold finite relative amplitudes >= 0, not all zero, got {_checks.show(sections)}"
        )
    if amps.size > n_max:
        raise ValueError(
            f"sections holds {amps.size} sections, more than the {n_max} 5-s windows of the zone: a section shorter "
            "than a window has no rms of its own"
        )
    return tuple(float(a) for a in amps)


def section_envelope(
    x_m: ArrayLike, sections: Sequence[float], length_m: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The amplitude ``g(x)`` of a track made of equal sections of different quality, and its slope ``g'(x)``.

    The zone ``[0, length_m)`` is divided into ``len(sections)`` equal sections; section ``i`` has the relative
    amplitude ``sections[i]``, and between two sections the amplitude changes smoothly (a raised cosine over
    :data:`SECTION_TRANSITION` of a section, centred on the boundary; the last section leads back into the
    first, so ``g`` is periodic). ``g`` is scaled to a mean square of 1 over the zone: a track ``g(x) eta(x)``
    keeps the overall rms of ``eta`` (eq. 2), and only its distribution along the line changes.

    Parameters
    ----------
    x_m : array_like
        Positions along the track [m] (any real values: the zone repeats).
    sections : sequence of float
        Relative amplitudes, >= 0, not all zero.
    length_m : float
        Length of the zone [m], > 0.

    Returns
    -------
    g : ndarray
        The amplitude at each position (dimensionless), the shape of ``x_m``.
    slope : ndarray
        ``dg/dx`` [1/m].

    Raises
    ------
    TypeError
        If an argument is not real numbers.
    ValueError
        If ``sections`` is empty, negative, all zero or not finite, or ``length_m`` not finite and > 0.
    """
    amps = np.asarray(checked_sections(sections, 10**6), dtype=float)
    length = positive_scalar("length_m", length_m, "m")
    x = np.mod(_checks.real_array("x_m", x_m, "m"), length)
    n = amps.size
    sec = length / n
    w = SECTION_TRANSITION * sec
    i = np.minimum((x // sec).astype(int), n - 1)
    prev, here, nxt = amps[i - 1], amps[i], amps[(i + 1) % n]
    u_in = (x - i * sec) / w + 0.5  # < 1: coming in from the previous section
    u_out = (x - (i + 1) * sec) / w + 0.5  # > 0: leaving for the next one
    entering, leaving = u_in < 1, u_out > 0
    lo = np.where(entering, prev, here)
    hi = np.where(entering, here, np.where(leaving, nxt, here))
    u = np.where(entering, u_in, np.where(leaving, u_out, 0.0))
    g = lo + (hi - lo) * (1 - np.cos(np.pi * u)) / 2
    slope = (hi - lo) * np.pi / 2 * np.sin(np.pi * u) / w
    # mean square over the zone, exactly: plateaus, and each transition a -> b, whose mean of g² is
    # a² + a (b - a) + 3/8 (b - a)² (the mean of ((1 - cos(pi u)) / 2)² over u in [0, 1] is 3/8)
    a, b = np.roll(amps, 1), amps
    ms = (np.sum(amps**2) * (sec - w) + w * np.sum(a**2 + a * (b - a) + 0.375 * (b - a) ** 2)) / length
    scale = 1 / np.sqrt(ms)
    return g * scale, slope * scale


def line_count(duration_s: float, f_max_hz: float) -> int:
    return int(np.floor(f_max_hz * duration_s + 1e-9))


def wheelset_inputs(
    vehicle: rr.Vehicle,
    speed_kmh: float,
    track: str = "low",
    *,
    seed: int = 0,
    realisation: int = 0,
    duration_s: float = ZONE_S,
    fs_hz: float = 400.0,
    f_max_hz: float = 40.0,
    random_amplitudes: bool = True,
    sections: Sequence[float] | None = None,
    zone_s: float | None = None,
) -> WheelsetInputs:
    """A seeded track realisation of eq. (2) under the four wheelsets (eq. 1), periodic over ``duration_s``.

    Parameters
    ----------
    vehicle : Vehicle
        Supplies the wheelset offsets ``d_j``.
    speed_kmh : float
        Running speed [km/h].
    track : {"low", "high"}
        Track quality (eq. 2).
    seed, realisation : int
        The random numbers come from ``numpy.random.default_rng([seed, realisation])``
        and depend on neither the speed nor the vehicle: realisation ``r`` uses the
        same unit draws at every speed (common random numbers).
    duration_s : float
        Record length ``T`` [s]; the spectral lines are ``k / T``.
    fs_hz : float
        Sample rate [Hz].
    f_max_hz : float
        Highest line [Hz], below ``fs_hz / 2``.
    random_amplitudes : bool
        Gaussian coefficients (True) or fixed modulus with random phase (False);
        with False the mean square of any linear response over the record equals
        the discrete spectral sum exactly.
    sections : sequence of float, optional
        A non-stationary track: the relative amplitudes of equal sections of the
        zone (:func:`section_envelope`); the level under wheelset ``j`` is
        ``g(x_j) eta(x_j)`` at ``x_j = V t + d_j``. ``None``: a stationary track.
    zone_s : float, optional
        With ``sections``: the time [s] the vehicle takes over the zone the sections divide; a whole fraction of
        ``duration_s`` (the zone repeats). Default ``duration_s``.

    Returns
    -------
    WheelsetInputs
        ``coefficients`` are those of the stationary ``eta``, before the sections' amplitudes.

    Raises
    ------
    TypeError
        For an argument of the wrong type (a vehicle that is not a ``Vehicle``, a bool or string for a
        number, a float seed, a string for ``random_amplitudes``).
    ValueError
        For a speed or frequency that is not finite and positive, an unknown track,
        ``f_max_hz`` not below the Nyquist frequency, a record shorter than one
        period of ``f_max`` or longer than :data:`MAX_RECORD_SAMPLES`, a non-integer
        sample count, or sections that are not relative amplitudes of a whole fraction of the record.
    """
    vehicle = checked_vehicle("vehicle", vehicle)
    v = float(speed_ms(_checks.scalar("speed_kmh", speed_kmh, "km/h")))
    a = track_coefficient(track)
    seed = whole_number("seed", seed, (0, MAX_SEED))
    realisation = whole_number("realisation", realisation, (0, MAX_SEED))
    random_amplitudes = flag("random_amplitudes", random_amplitudes)
    dur, fs, n = record_samples(duration_s, fs_hz)
    fmax = positive_scalar("f_max_hz", f_max_hz, "Hz")
    if fmax >= fs / 2:
        raise ValueError(f"f_max_hz must be below the Nyquist frequency {fs / 2:g} Hz, got {fmax!r}")
    zone = dur if zone_s is None else positive_scalar("zone_s", zone_s, "s")
    if abs(dur / zone - round(dur / zone)) > 1e-9 or round(dur / zone) < 1:
        raise ValueError(f"zone_s = {zone:g} s must be a whole fraction of duration_s = {dur:g} s")
    amps = checked_sections(sections, max(1, int(round(zone / WINDOW_S))))
    k = np.arange(1, line_count(dur, fmax) + 1)
    if k.size == 0:
        raise ValueError(f"duration_s = {dur!r} s holds no spectral line up to f_max_hz = {fmax!r} Hz")
    f = k / dur
    omega = 2 * np.pi * f
    g = temporal_psd(omega, np.array(v), a)  # paper convention, per rad/s
    coef = np.sqrt(2 * g / dur) * _unit_draws(k.size, seed, realisation, random_amplitudes)
    d = np.asarray(vehicle.wheelset_offsets, dtype=float)
    spec = np.zeros((4, n // 2 + 1), dtype=complex)
    spec[:, k] = 0.5 * n * coef * np.exp(1j * np.outer(d / v, omega))  # z_wj(t) = eta(V t + d_j)
    z = np.fft.irfft(spec, n=n, axis=-1)
    spec[:, k] *= 1j * omega
    z_dot = np.fft.irfft(spec, n=n, axis=-1)
    if amps is not None:
        x = v * (np.arange(n) / fs) + d[:, None]  # (4, n): where each wheelset is
        env, slope = section_envelope(x, amps, v * zone)
        z_dot = env * z_dot + v * slope * z  # d/dt [g(V t + d) eta(V t + d)]
        z = env * z
    return WheelsetInputs(fs, z, z_dot, f, coef)


def resolving_lines(
    vehicle: rr.Vehicle,
    speeds: NDArray[np.float64],
    zone_s: float,
    f_max_hz: float,
    budget: Callable[[float, int, str | None], None],
) -> tuple[float, NDArray[np.float64]]:
    """The lines ``k / T`` of the shortest period ``T = m · zone_s`` (m = 1, 2, 4, …) resolving the weighted response.

    The lines are the grid of a record's spectrum: they must pass the a-priori rules of every integrating grid
    (:func:`railride.response.grid_problem`: every resonance of the band from the weighting's high-pass corner ``f1``
    to ``f_max`` spans 4 lines across its half-power width, the wheelset-delay ripple 4 lines per period).
    ``budget(T, n_lines, problem)`` is called before each period is tried (``problem``: what the previous one lacked,
    ``None`` for the zone itself) and raises if it exceeds its caller's budget. Returns ``T`` and the lines [Hz].
    """
    resonances = modal_resonances(vehicle)
    delay = 1.0 / (2 * (vehicle.a_c + vehicle.a_b))
    bands = [(min(rr.EN12299_WB.f1, f_max_hz / 2), f_max_hz)] * 3
    period, problem = zone_s, None
    while True:
        n_lines = line_count(period, f_max_hz)
        budget(period, n_lines, problem)
        f = np.arange(1, n_lines + 1) / period
        problem = grid_problem(f, resonances, delay, speeds, bands)
        if problem is None:
            return period, f
        period *= 2


def line_mean_squares(
    vehicle: rr.Vehicle, speeds: NDArray[np.float64], track: str, f_hz: NDArray[np.float64], period_s: float, what: str
) -> NDArray[np.float64]:
    """The mean square each line ``f_hz`` of a track of period ``period_s`` adds to the ``W_ab``-weighted acceleration
    at C, B1, B2 (the one-sided ``2 G`` per Hz times the line spacing), shape (S, 3, L) [(m/s²)²]; ``what`` names
    the computation in the budget's error."""
    _checks.evaluations(speeds.size, f_hz.size, what)
    transfer = rr.point_transfer(vehicle, f_hz)
    w2 = rr.weighting_gain(f_hz, "ab") ** 2
    ms = np.empty((speeds.size, 3, f_hz.size))
    for i in range(0, speeds.size, 16):  # about 10 MB of complex transfer per block
        ms[i : i + 16] = 2.0 * rr.acceleration_psd(transfer, speeds[i : i + 16], track) * w2 / period_s
    return ms


def synthesis_period(
    vehicle: rr.Vehicle, speeds: NDArray[np.float64], track: str, dur: float, fs: float, fmax: float, n_real: int
) -> tuple[float, NDArray[np.float64], NDArray[np.float64]]:
    """The period of the time-domain records (:func:`resolving_lines`, every size checked against the budget before
    it is allocated). Returns the period, the mean square each line adds at each speed and point, shape (S, 3, L),
    and their sum, (S, 3).
    """

    def budget(synthesis: float, n_lines: int, problem: str | None) -> None:
        first = problem is None
        if n_lines < 1:
            raise ValueError(f"duration_s = {dur!r} s holds no spectral line up to f_max_hz = {fmax!r} Hz")
        samples = synthesis * fs
        total = samples * speeds.size * n_real
        if first and n_lines > _checks.MAX_NODES:
            raise ValueError(
                f"duration_s * f_max_hz = {n_lines} spectral lines, more than the {_checks.MAX_NODES} one solve may "
                "use (memory and time budget); use a shorter zone or a lower f_max_hz"
            )
        if total > MAX_TOTAL_SAMPLES:
            longer = "" if first else f" (the track is {synthesis:g} s long: with one of {dur:g} s {problem})"
            raise ValueError(
                f"{speeds.size} speeds x {n_real} records of {synthesis:g} s at {fs:g} Hz is {total:.3g} samples"
                f"{longer}, more than the {MAX_TOTAL_SAMPLES} one call may simulate (memory and time budget); use "
                "fewer speeds or records per call"
            )
        if samples > MAX_RECORD_SAMPLES or n_lines > _checks.MAX_NODES:
            raise ValueError(
                f"the standard method: with a track of {synthesis / 2:g} s {problem}, and a longer track would "
                f"exceed the {MAX_RECORD_SAMPLES} samples one record may hold (memory budget)"
            )

    synthesis, f = resolving_lines(vehicle, speeds, dur, fmax, budget)
    line_ms = line_mean_squares(vehicle, speeds, track, f, synthesis, "the standard method's line spectrum")
    return synthesis, line_ms, line_ms.sum(axis=-1)
