"""A measured vertical track profile through the model, and its spatial PSD against eq. (2).

The four wheelsets ride the profile (:class:`railride.records.Profile`) with their true delays: at speed ``V``
wheelset ``j`` is at ``x_0 + a_c + a_b + V t + d_j`` (eq. 1, the vehicle running towards increasing distance,
its rear wheelset starting at the profile's first point), and its level and rate are the profile's cubic spline
and ``V`` times its slope there (the profile's straight-line trend removed: a constant slope moves no mass). The
vehicle (:func:`railride.simulation.discrete_vehicle`) starts at rest; the first :func:`run_in_s` seconds, until its
slowest mode and the weighting have forgotten the start (:data:`RUN_IN_DECAY`), are not counted. Then EN 12299's
own statistic (:func:`railride.standard.zone_indices`) gives ``N_MV`` at C, B1 and B2 for every complete zone the
profile covers at that speed.

A profile is a record of the track level in time once a vehicle runs it: it obeys the sampling rules of a record
(:mod:`railride.records`) at the speed, its median spacing at least ``V / MIN_RATE_HZ`` and no interval longer
than ``V · MAX_GAP_S``.

Its spatial PSD (Welch's method over the profile resampled at its median spacing, in the paper's convention
``σ² = (1/π) ∫ S dΩ``) is compared with eq. (2) over the wavenumbers that reach the comfort band at the speed
(:data:`COMFORT_BAND_HZ`): the coefficient ``A`` of eq. (2) that gives the profile's variance over that band, and
where it lies between the paper's high- and low-quality tracks (:class:`ProfileSpectrum`).

:func:`synthesised_profile` draws a profile from eq. (2): an example, never a measurement.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from railride import _checks
from railride import formatting as fmt
from railride.comfort import comfort_category
from railride.records import MAX_GAP_S, MIN_RATE_HZ, Profile
from railride.response import DEFAULT_BAND_HZ, POINTS, accepted_vehicle
from railride.synthesis import ZONE_S
from railride.track import TRACK_QUALITY, spatial_psd, track_coefficient
from railride.vehicle import PAPER_VEHICLE, Vehicle

RUN_IN_DECAY = 1e-6
"""The vehicle starts on the profile at rest; the run-in lasts until its slowest mode (or the weighting's) has
decayed to this share of its start (:func:`railride.simulation.run_in_samples`): about 21 s for Table 1."""

COMFORT_BAND_HZ = DEFAULT_BAND_HZ
"""The band of the comfort index (eqs. 26–27) [Hz]: the profile's wavelengths that reach it at the speed,
``V / 20 Hz`` to ``V / 0.5 Hz``, are those its PSD is compared with eq. (2) over."""

SEGMENT_PERIODS = 16
"""Welch's segment for the spatial PSD holds this many of the band's longest wavelength ``V / 0.5 Hz``: the window's
leakage from the steep long-wavelength end of the spectrum then biases the band's variance by about 2 % (measured
on profiles drawn from eq. 2: 4 % with 4 wavelengths, 2 % with 8), below its sampling spread of about 4 % for a
30 km profile; a profile shorter than one segment is refused."""


@dataclass(frozen=True)
class ProfileSpectrum:
    """A profile's spatial PSD, and where it lies against eq. (2).

    Attributes
    ----------
    wavenumber_rad_m : ndarray
        ``Ω`` [rad/m], from 0 to the profile's Nyquist wavenumber.
    psd : ndarray
        ``S(Ω)`` [m²/(rad/m)], in the paper's convention (``σ² = (1/π) ∫ S dΩ``): half the one-sided density per
        cycle/m.
    band_rad_m : tuple of float
        The wavenumbers compared with eq. (2), ``2π f / V`` over :data:`COMFORT_BAND_HZ`.
    a_equivalent : float
        The ``A`` of eq. (2) that gives the profile's variance over the band [m rad].
    a_spread : float
        Its sampling spread [m rad]: the standard deviation of the values of Welch's non-overlapping segments over
        the square root of their number.
    position : float
        ``ln(A / A_high) / ln(A_low / A_high)``: 0 the paper's high-quality track, 1 its low-quality one.
    verdict : str
        In words: at the high- or the low-quality track (within twice the spread), else smoother than the
        high-quality track, between the two, or rougher than the low-quality one.

    Examples
    --------
    >>> import numpy as np
    >>> from railride.profile import ProfileSpectrum
    >>> ProfileSpectrum(np.ones(2), np.ones(2), (0.1, 1.0), 1e-6, 1e-7, 0.9, "between").verdict
    'between'
    """

    wavenumber_rad_m: NDArray[np.float64]
    psd: NDArray[np.float64]
    band_rad_m: tuple[float, float]
    a_equivalent: float
    a_spread: float
    position: float
    verdict: str


def _detrended(profile: Profile) -> NDArray[np.float64]:
    """The level with its least-squares straight line removed."""
    x = profile.distance_m - profile.distance_m.mean()
    z = profile.level_m
    slope = float(np.dot(x, z - z.mean()) / np.dot(x, x))
    return z - z.mean() - slope * x


def _sampling_problem(profile: Profile, v: float) -> str | None:
    """The record rule the profile breaks at ``v`` m/s, in words, or None."""
    rate = v / profile.spacing_m
    if rate < MIN_RATE_HZ:
        return (
            f"its median spacing {profile.spacing_m:.3g} m gives {rate:.3g} samples per second at {v / _checks.KMH:g} "
            f"km/h, fewer than the {MIN_RATE_HZ:g} a record needs to keep the comfort band to 20 Hz (a spacing of at "
            f"most {v / MIN_RATE_HZ:.3g} m)"
        )
    if profile.longest_interval_m > v * MAX_GAP_S:
        i = int(np.argmax(np.diff(profile.distance_m)))
        return (
            f"the interval of {profile.longest_interval_m:.3g} m after {profile.distance_m[i]:.6g} m is a gap of "
            f"{profile.longest_interval_m / v:.3g} s at {v / _checks.KMH:g} km/h, longer than the {MAX_GAP_S:g} s a "
            "record may skip"
        )
    return None


def profile_spectrum(profile: Profile, speed_kmh: float) -> ProfileSpectrum:
    """The profile's spatial PSD and its place between the paper's tracks at ``speed_kmh`` (module docstring).

    Parameters
    ----------
    profile : Profile
        The profile.
    speed_kmh : float
        The speed that sets the band of wavelengths compared [km/h].

    Returns
    -------
    ProfileSpectrum

    Raises
    ------
    TypeError
        If ``profile`` is not a Profile, or the speed not a number.
    ValueError
        If the speed is out of range, or the profile breaks a sampling rule at it.

    Examples
    --------
    >>> from railride.profile import profile_spectrum, synthesised_profile
    >>> s = profile_spectrum(synthesised_profile(20_000.0, "high", seed=1), 160.0)
    >>> s.verdict, bool(abs(s.a_equivalent / 4.032e-7 - 1) < 3 * s.a_spread / 4.032e-7)
    ('at the high-quality track', True)
    """
    from scipy import signal
    from scipy.interpolate import CubicSpline

    if not isinstance(profile, Profile):
        raise TypeError(f"profile must be a Profile (railride.records.read_profile), got {type(profile).__name__}")
    v = float(_checks.speed_ms(_checks.scalar("speed_kmh", speed_kmh, "km/h")))
    problem = _sampling_problem(profile, v)
    if problem is not None:
        raise ValueError(f"{profile.source}: {problem}")
    dx = profile.spacing_m
    n = int(math.floor(profile.length_m / dx + 1e-9)) + 1
    z = CubicSpline(profile.distance_m, _detrended(profile))(profile.distance_m[0] + np.arange(n) * dx)
    lo_hz, hi_hz = COMFORT_BAND_HZ
    m = min(n, int(round(SEGMENT_PERIODS * v / lo_hz / dx)))
    k, p = signal.welch(z, 1.0 / dx, window="hann", nperseg=m, noverlap=m // 2, detrend="constant")
    omega, s = 2 * np.pi * k, p / 2.0  # per cycle/m one-sided -> the paper's S per rad/m
    band = (2 * np.pi * lo_hz / v, 2 * np.pi * hi_hz / v)
    inside = (omega >= band[0]) & (omega <= band[1])
    if np.count_nonzero(inside) < 2 or profile.length_m < SEGMENT_PERIODS * v / lo_hz:
        raise ValueError(
            f"{profile.source}: it ({profile.length_m:.6g} m) is too short to resolve the wavelengths up to "
            f"{v / lo_hz:.3g} m that reach the comfort band at {speed_kmh:g} km/h: it needs "
            f"{SEGMENT_PERIODS * v / lo_hz:.4g} m"
        )
    shape = float(np.trapezoid(spatial_psd(omega[inside], "low") / track_coefficient("low"), omega[inside]))
    a_eq = float(np.trapezoid(s[inside], omega[inside])) / shape
    # the spread: Welch's segments that do not overlap are independent estimates of A
    _, _, each = signal.spectrogram(z, 1.0 / dx, window="hann", nperseg=m, noverlap=0, detrend="constant")
    a_each = np.trapezoid(each[inside] / 2.0, omega[inside], axis=0) / shape
    a_sd = float(np.std(a_each, ddof=1) / np.sqrt(a_each.size)) if a_each.size > 1 else math.inf
    a_high, a_low = TRACK_QUALITY["high"], TRACK_QUALITY["low"]
    position = math.log(a_eq / a_high) / math.log(a_low / a_high) if a_eq > 0 else -math.inf
    if abs(a_eq - a_high) <= 2 * a_sd:
        verdict = "at the high-quality track"
    elif abs(a_eq - a_low) <= 2 * a_sd:
        verdict = "at the low-quality track"
    elif position < 0:
        verdict = "smoother than the high-quality track"
    elif position <= 1:
        verdict = "between the high- and low-quality tracks"
    else:
        verdict = "rougher than the low-quality track"
    _checks.finite_result("the profile's equivalent A", [a_eq, position], profile.source)
    return ProfileSpectrum(omega, s, band, a_eq, a_sd, position, verdict)


def run_in_s(vehicle: Vehicle, fs_hz: float = 400.0) -> float:
    """The run-in of a vehicle started at rest on a profile [s] (:data:`RUN_IN_DECAY`).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    fs_hz : float
        The simulation's rate [Hz].

    Returns
    -------
    float

    Examples
    --------
    >>> import railride as rr
    >>> from railride.profile import run_in_s
    >>> round(run_in_s(rr.PAPER_VEHICLE))
    21
    """
    from railride.simulation import digital_weighting, discrete_vehicle, run_in_samples

    model = discrete_vehicle(accepted_vehicle(vehicle), fs_hz)
    return run_in_samples(model, digital_weighting(fs_hz), RUN_IN_DECAY) / fs_hz


@dataclass(frozen=True)
class ProfileComfort:
    """EN 12299's ``N_MV`` at C, B1, B2 for every complete zone of a measured profile at one speed.

    Attributes
    ----------
    source : str
        Where the profile comes from.
    points : int
        Its points.
    length_m, spacing_m : float
        Its length and median spacing [m].
    speed_kmh : float
        Running speed [km/h].
    vehicle : Vehicle
        The vehicle.
    zone_s : float
        Zone length [s].
    standard_zone : bool
        Whether it is EN 12299's 300 s.
    run_in_s : float
        The run-in, not counted [s].
    zone_start_m : ndarray, shape (Z,)
        Where each zone starts: the carbody centre's distance along the profile [m].
    C, B1, B2 : ndarray, shape (Z,)
        ``N_MV = 6 a_P95`` of each zone at each point.
    rms_5s : ndarray, shape (3, W)
        The 5-s rms of the weighted acceleration at C, B1, B2, every window of the zones [m/s²].
    unused_m : float
        The profile's end beyond the last complete zone, not run [m].
    spectrum : ProfileSpectrum
        The profile's spatial PSD against eq. (2).
    weighting_error : float
        Largest gain error of the digital ``W_ab`` over 0.4–20 Hz.

    Examples
    --------
    >>> from railride.profile import profile_comfort, synthesised_profile
    >>> res = profile_comfort(synthesised_profile(3000.0, seed=2), 160.0, zone_s=30.0)
    >>> res.C.shape == res.B1.shape, res.standard_zone
    (True, False)
    """

    source: str
    points: int
    length_m: float
    spacing_m: float
    speed_kmh: float
    vehicle: Vehicle
    zone_s: float
    standard_zone: bool
    run_in_s: float
    zone_start_m: NDArray[np.float64]
    C: NDArray[np.float64]
    B1: NDArray[np.float64]
    B2: NDArray[np.float64]
    rms_5s: NDArray[np.float64]
    unused_m: float
    spectrum: ProfileSpectrum
    weighting_error: float

    def summary(self) -> str:
        """What the command line prints: the profile, each zone's ``N_MV`` at C, B1, B2, and its place against eq. (2).

        Returns
        -------
        str

        Examples
        --------
        >>> from railride.profile import profile_comfort, synthesised_profile
        >>> res = profile_comfort(synthesised_profile(3000.0, seed=2), 160.0, zone_s=30.0)
        >>> print(res.summary().splitlines()[0])
        N_MV by EN 12299's standard method on a measured profile, at 160 km/h (6 x P95 of the 5-s rms values)
        """
        s = self.spectrum
        zone = f"{fmt.sig(self.zone_s, 3)} s" + ("" if self.standard_zone else " (NON-STANDARD: EN 12299's is 300 s)")
        lines = [
            f"N_MV by EN 12299's standard method on a measured profile, at {fmt.sig(self.speed_kmh, 4)} km/h "
            "(6 x P95 of the 5-s rms values)",
            f"  profile: {self.source}",
            f"  {fmt.fixed(self.length_m, 0)} m, {self.points} points, median spacing {fmt.sig(self.spacing_m, 3)} m; "
            f"the wheelsets ride it with their delays, from rest: the first {fmt.sig(self.run_in_s, 3)} s are a run-in",
            f"  zones of {zone}; {fmt.fixed(self.unused_m, 0)} m at the end, less than a zone, are not run",
            f"  {'zone':>4s} {'from':>9s}  " + "  ".join(f"{p:>5s}" for p in POINTS) + "  class at the worst point",
        ]
        for z in range(self.C.size):
            values = [float(getattr(self, p)[z]) for p in POINTS]
            lines.append(
                f"  {z + 1:4d} {fmt.fixed(self.zone_start_m[z], 0):>7s} m  "
                + "  ".join(f"{fmt.fixed(v, 2):>5s}" for v in values)
                + f"  {comfort_category(max(values))}"
            )
        lo, hi = (2 * np.pi / w for w in s.band_rad_m)
        lines.append(
            f"  track: over the wavelengths {fmt.sig(hi, 3)}-{fmt.sig(lo, 3)} m (0.5-20 Hz at this speed) the "
            f"profile is eq. (2) with A = {fmt.sig(s.a_equivalent, 3)} +/- {fmt.sig(s.a_spread, 2)} m rad: {s.verdict} "
            f"(high {fmt.sig(TRACK_QUALITY['high'], 4)}, low {fmt.sig(TRACK_QUALITY['low'], 4)}; position "
            f"{fmt.fixed(s.position, 2)} on 0 = high to 1 = low)"
        )
        return "\n".join(lines)

    def as_dict(self) -> dict:
        """The result as plain numbers and lists (the command line's ``--json``, without the vehicle).

        Returns
        -------
        dict

        Examples
        --------
        >>> from railride.profile import profile_comfort, synthesised_profile
        >>> d = profile_comfort(synthesised_profile(3000.0, seed=2), 160.0, zone_s=30.0).as_dict()
        >>> sorted(d["N_MV"]), d["track"]["A_low"]
        (['B1', 'B2', 'C'], 1.08e-06)
        """
        s = self.spectrum
        return {
            "N_MV": {p: getattr(self, p).tolist() for p in POINTS},
            "method": "standard (EN 12299, 6 x P95 of 5-s rms) on the measured profile",
            "speed_kmh": self.speed_kmh,
            "zone_s": self.zone_s,
            "standard_zone": self.standard_zone,
            "zone_start_m": self.zone_start_m.tolist(),
            "run_in_s": self.run_in_s,
            "unused_m": self.unused_m,
            "profile": {
                "source": self.source,
                "points": self.points,
                "length_m": self.length_m,
                "spacing_m": self.spacing_m,
            },
            "track": {
                "band_rad_m": list(s.band_rad_m),
                "A_equivalent": s.a_equivalent,
                "A_spread": s.a_spread,
                "A_high": TRACK_QUALITY["high"],
                "A_low": TRACK_QUALITY["low"],
                "position": s.position,
                "verdict": s.verdict,
            },
            "weighting_error": self.weighting_error,
        }


def profile_comfort(
    profile: Profile,
    speed_kmh: float,
    vehicle: Vehicle = PAPER_VEHICLE,
    *,
    zone_s: float = ZONE_S,
    fs_hz: float = 400.0,
) -> ProfileComfort:
    """EN 12299's ``N_MV`` at C, B1, B2 over every complete zone of a measured profile (module docstring).

    Parameters
    ----------
    profile : Profile
        From :func:`railride.records.read_profile` (or :func:`railride.records.make_profile`).
    speed_kmh : float
        Running speed [km/h].
    vehicle : Vehicle
        The vehicle (accepted as by the comfort index).
    zone_s : float
        Zone length [s], a whole number of 5-s windows (EN 12299: 300 s; a shorter one is reported as
        non-standard).
    fs_hz : float
        The simulation's rate [Hz] (the standard method's 400 Hz).

    Returns
    -------
    ProfileComfort

    Raises
    ------
    TypeError
        If ``profile`` is not a Profile, ``vehicle`` not a Vehicle, or a number of the wrong type.
    ValueError
        If the profile is shorter than the run-in and one zone at the speed plus the distance between the outer
        wheelsets (the length needed named), breaks a sampling rule at the speed, would need more samples than one
        record may hold, or the vehicle, speed or zone is refused.

    Examples
    --------
    >>> from railride.profile import profile_comfort, synthesised_profile
    >>> res = profile_comfort(synthesised_profile(20_000.0, seed=3), 160.0)
    >>> res.C.size, bool(0.3 < res.C[0] < 1.0)
    (1, True)
    """
    from scipy.interpolate import CubicSpline

    from railride.simulation import (
        apply_weighting,
        carbody_acceleration,
        digital_weighting,
        discrete_vehicle,
        run_in_samples,
    )
    from railride.standard import checked_zone, zone_indices
    from railride.synthesis import MAX_RECORD_SAMPLES, WheelsetInputs

    if not isinstance(profile, Profile):
        raise TypeError(f"profile must be a Profile (railride.records.read_profile), got {type(profile).__name__}")
    vehicle = accepted_vehicle(vehicle)
    speed = float(_checks.speed_kmh(_checks.scalar("speed_kmh", speed_kmh, "km/h")))
    v = speed * _checks.KMH
    zone, _ = checked_zone(zone_s)
    fs = _checks.positive_scalar("fs_hz", fs_hz, "Hz")
    problem = _sampling_problem(profile, v)
    if problem is not None:
        raise ValueError(f"{profile.source}: {problem}")
    model = discrete_vehicle(vehicle, fs)
    weighting = digital_weighting(fs)
    n_run = run_in_samples(model, weighting, RUN_IN_DECAY)
    span = 2 * (vehicle.a_c + vehicle.a_b)  # from the rear wheelset to the front one
    per_zone = int(round(zone * fs))
    n_zones = int(math.floor(((profile.length_m - span) / v * fs - n_run) / per_zone + 1e-9))
    if n_zones < 1:
        need = v * (n_run / fs + zone) + span
        raise ValueError(
            f"{profile.source}: it is {profile.length_m:.6g} m long; at {speed:g} km/h one zone of {zone:g} s "
            f"needs {need:.6g} m: {v * zone:.6g} m for the zone, {v * n_run / fs:.4g} m for the run-in "
            f"({n_run / fs:.3g} s from rest) and {span:.4g} m between the outer wheelsets"
        )
    n = n_run + n_zones * per_zone
    if n > MAX_RECORD_SAMPLES:
        fit = (MAX_RECORD_SAMPLES - n_run) // per_zone
        raise ValueError(
            f"the profile covers {n_zones} zones at {speed:g} km/h, {n} samples at {fs:g} Hz, more than the "
            f"{MAX_RECORD_SAMPLES} one run may hold (memory budget): split it into profiles of at most {fit} zones"
        )
    spline = CubicSpline(profile.distance_m, _detrended(profile))
    slope = spline.derivative()
    x = profile.distance_m[0] + vehicle.a_c + vehicle.a_b + v * (np.arange(n) / fs)
    where = x + np.asarray(vehicle.wheelset_offsets, dtype=float)[:, None]  # (4, n)
    inputs = WheelsetInputs(fs, spline(where), v * slope(where), np.empty(0), np.empty(0, dtype=complex))
    acc = carbody_acceleration(model, inputs, start="rest")
    weighted = apply_weighting(acc, weighting, start="held")[:, n_run:]
    rms5, n_mv = zone_indices(weighted, fs, zone)
    _checks.finite_result("N_MV", n_mv, f"{profile.source} at {speed:g} km/h")
    spectrum = profile_spectrum(profile, speed)
    run_in = n_run / fs
    return ProfileComfort(
        source=profile.source,
        points=profile.distance_m.size,
        length_m=profile.length_m,
        spacing_m=profile.spacing_m,
        speed_kmh=speed,
        vehicle=vehicle,
        zone_s=zone,
        standard_zone=zone == ZONE_S,
        run_in_s=run_in,
        zone_start_m=x[n_run + np.arange(n_zones) * per_zone] - profile.distance_m[0],
        C=n_mv[0],
        B1=n_mv[1],
        B2=n_mv[2],
        rms_5s=rms5,
        unused_m=profile.length_m - span - v * n / fs,
        spectrum=spectrum,
        weighting_error=weighting.max_gain_error,
    )


def synthesised_profile(
    length_m: float,
    track: str = "low",
    *,
    spacing_m: float = 0.25,
    jitter: float = 0.0,
    seed: int = 0,
) -> Profile:
    """A profile drawn from eq. (2): an example, not a measurement.

    A stationary Gaussian realisation ``η(x) = Σ Re(c_k e^{iΩ_k x})`` over the lines ``Ω_k = 2πk / L`` up to the
    wavelength of four spacings, ``E|c_k|² = 4 S(Ω_k) / L`` (the mean square of each line is ``(1/π) S ΔΩ``, the
    paper's convention), sampled at ``(i + jitter (u_i − 1/2)) · spacing_m`` (``u_i`` uniform) through a cubic
    spline.

    Parameters
    ----------
    length_m : float
        Length [m], 10 m to 200 km.
    track : {"low", "high"}
        Track quality (eq. 2).
    spacing_m : float
        Nominal spacing of the points [m], 0.01 to 10 m.
    jitter : float
        Spread of the points about the nominal ones, as a share of the spacing, 0 to 0.9.
    seed : int
        Seed of the draw (``numpy.random.default_rng([seed, 3])``).

    Returns
    -------
    Profile
        Its ``source`` says it is synthesised.

    Raises
    ------
    ValueError
        For a value out of range (named), or more than 2²³ points.

    Examples
    --------
    >>> import numpy as np
    >>> from railride.profile import synthesised_profile
    >>> p = synthesised_profile(2000.0, seed=1)
    >>> p.spacing_m, p.distance_m.size, bool(1e-3 < np.std(p.level_m) < 2e-2)
    (0.25, 8001, True)
    """
    from scipy.interpolate import CubicSpline

    length = _checks.positive_scalar("length_m", length_m, "m")
    if not 10.0 <= length <= 2e5:
        raise ValueError(f"length_m must be from 10 m to 200 km, got {length!r}")
    dx = _checks.positive_scalar("spacing_m", spacing_m, "m")
    if not 0.01 <= dx <= 10.0:
        raise ValueError(f"spacing_m must be from 0.01 to 10 m, got {spacing_m!r}")
    spread = _checks.scalar("jitter", jitter, "")
    if not 0.0 <= spread <= 0.9:
        raise ValueError(f"jitter must be from 0 to 0.9 (a share of the spacing), got {jitter!r}")
    seed = _checks.whole_number("seed", seed, (0, _checks.MAX_SEED))
    a = track_coefficient(track)
    n = int(math.floor(length / dx + 1e-9)) + 1
    if n > 2**23:
        raise ValueError(f"the profile would hold {n} points, more than 2**23: use a larger spacing or a shorter one")
    m = 2 * n  # the periodic realisation is twice the profile: its ends need not meet
    period = m * dx
    k = np.arange(1, int(period / (4 * dx)) + 1)
    omega = 2 * np.pi * k / period
    rng = np.random.default_rng([seed, 3])
    c = np.sqrt(2 * spatial_psd(omega, track) / period) * (
        rng.standard_normal(k.size) + 1j * rng.standard_normal(k.size)
    )
    spec = np.zeros(m // 2 + 1, dtype=complex)
    spec[k] = 0.5 * m * c
    level = np.fft.irfft(spec, n=m)
    x = (np.arange(n) + spread * (rng.random(n) - 0.5)) * dx + spread * dx / 2
    z = CubicSpline(np.arange(m) * dx, level)(x) if spread else level[:n]
    source = f"synthesised from eq. (2), not measured: {track}-quality track (A = {a:g} m rad), seed {seed}"
    return Profile(x, z, source=source)
