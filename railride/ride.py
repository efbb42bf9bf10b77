"""The comfort of a recorded ride: EN 12299's standard method on a measured acceleration record.

A record (:mod:`railride.records`: a phone's CSV export, resampled to a uniform rate, gravity and offsets removed)
goes through the same chain as the synthesised records of :mod:`railride.standard`:

1. the vertical axis weighted by the one digital ``W_ab`` (:func:`railride.simulation.digital_weighting`), started
   in the steady state of its first value (:func:`railride.simulation.apply_weighting` with ``start="held"``: a
   measured record is not periodic); with three axes the two horizontal ones by ``W_ad`` (``W_d``:
   :data:`railride.weighting.EN12299_WD`);
2. the 5-s rms values, their 95th percentile over each complete zone of :data:`ZONE_S`, ``6 a_P95``
   (:func:`railride.standard.zone_indices`): the vertical index ``N_MV`` of eq. (19) per zone, and with three
   axes EN 12299's full index of eq. (18), ``N_MV = 6 sqrt(a_XP95² + a_YP95² + a_ZP95²)``;
3. Sperling's ``W_z`` of each zone from the zone's acceleration PSD (:func:`railride.sperling.sperling_wz`);
4. the acceleration PSD of the whole record by Welch's method (:data:`PSD_SEGMENT_S`), and at a given speed the
   frequencies at which the vehicle's filtering velocities fall (:func:`railride.geometric.filtering_frequencies`),
   with a vehicle or track also the model's PSD at C for comparison.

A zone shorter than EN 12299's 300 s may be asked for (``zone_s``); the result then says it is not the standard's.
:func:`synthesised_record` makes a record the way a phone would give it (jittered stamps, gravity on one axis,
sensor noise, a stop at a station), from the model: an example, never a measurement.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from railride import _checks
from railride import formatting as fmt
from railride.comfort import comfort_category
from railride.geometric import FilteringFrequencies, filtering_frequencies
from railride.records import GRAVITY, MIN_RATE_HZ, Record, make_record, resample
from railride.response import POINTS, accepted_vehicle
from railride.sperling import SPERLING_BAND_HZ, sperling_wz
from railride.synthesis import ZONE_S
from railride.vehicle import PAPER_VEHICLE, Vehicle

PSD_SEGMENT_S = 10.0
"""Segment of Welch's method [s] (Hann window, half overlapping, each segment's mean removed): a resolution of
0.1 Hz, fine enough to place the filtering frequencies (at 160 km/h those of the carbody wheelbase are 2.3 Hz
apart), and about 60 segments averaged over a zone, so that the estimate scatters by about 13 %. Sperling's ``W_z``
integrates the same estimate over its band."""

FILTERING_MAX_HZ = 20.0
"""Highest filtering frequency listed at a speed [Hz]: the top of the comfort band."""

MODEL_PSD_BAND_HZ = (0.3, 30.0)
"""Band of the model's predicted PSD at C drawn beside a record's [Hz] (600 log-spaced frequencies)."""

SENSOR_NOISE = 0.01
"""RMS noise of a phone accelerometer on each axis [m/s²] in a synthesised record: a MEMS noise density of about
150 µg/√Hz over the 50 Hz of a 100 Hz record."""

STOP_RAMP_S = 20.0
"""In a synthesised record with a stop, the time over which the ride fades out before it and in after it [s]
(braking and starting, idealised as a change of amplitude)."""


@dataclass(frozen=True)
class ModelComparison:
    """The model's prediction beside a record: its acceleration PSD at C at the record's speed.

    Attributes
    ----------
    vehicle : Vehicle
        The vehicle modelled.
    track : str
        The track quality of eq. (2).
    f_hz : ndarray
        Frequencies [Hz], :data:`MODEL_PSD_BAND_HZ`.
    psd : ndarray
        One-sided acceleration PSD at C [(m/s²)²/Hz] (``2 G_C``, eq. 22).

    Examples
    --------
    >>> import numpy as np, railride as rr
    >>> from railride.ride import ModelComparison
    >>> ModelComparison(rr.PAPER_VEHICLE, "low", np.ones(2), np.ones(2)).track
    'low'
    """

    vehicle: Vehicle
    track: str
    f_hz: NDArray[np.float64]
    psd: NDArray[np.float64]


@dataclass(frozen=True)
class RideComfort:
    """The comfort of a recorded ride by EN 12299's standard method, zone by zone, and the record's spectrum.

    Attributes
    ----------
    source : str
        Where the record comes from.
    rows : int
        Samples as recorded.
    duration_s, median_rate_hz, jitter : float
        The record's length [s], median rate [Hz] and largest deviation of an interval from the median one.
    fs_hz : float
        The uniform rate the record was resampled to [Hz].
    resampling : str
        How.
    vertical, vertical_rule : str
        The vertical axis's column and why it is the vertical one.
    gravity_m_s2 : float
        The vertical axis's mean, removed (gravity and offset) [m/s²].
    tilt_deg : float or None
        The phone's tilt, for three axes with gravity [°].
    horizontal : tuple of str
        The horizontal axes' columns (three-axis records), else empty.
    zone_s : float
        Zone length [s].
    standard_zone : bool
        Whether it is EN 12299's 300 s.
    zone_start_s : ndarray, shape (Z,)
        Start of each complete zone [s after the first stamp].
    n_mv : ndarray, shape (Z,)
        The vertical index ``6 a_ZP95`` (eq. 19) of each zone.
    n_mv_horizontal : ndarray, shape (2, Z) or None
        ``6 a_XP95``, ``6 a_YP95`` of the horizontal axes (``W_ad``), for three axes.
    n_mv_full : ndarray, shape (Z,) or None
        EN 12299's full index (eq. 18), for three axes.
    w_z : ndarray, shape (Z,)
        Sperling's ``W_z`` (vertical) of each zone.
    rms_5s : ndarray, shape (W,)
        The 5-s rms of the ``W_ab``-weighted vertical acceleration, every complete window of the record [m/s²]:
        the ride's comfort as it goes.
    weighted : ndarray, shape (n,)
        The ``W_ab``-weighted vertical acceleration [m/s²], at ``fs_hz``.
    psd_f_hz, psd : ndarray
        Welch's estimate of the one-sided PSD of the vertical acceleration over the whole record (unweighted,
        gravity removed) [Hz], [(m/s²)²/Hz].
    unused_s : float
        The end of the record after the last complete zone, not counted [s].
    speed_kmh : float or None
        The running speed given [km/h].
    filtering : tuple of FilteringFrequencies
        At ``speed_kmh``: the frequencies of eqs. (28)–(31) up to :data:`FILTERING_MAX_HZ`; else empty.
    filtering_vehicle : Vehicle
        The vehicle whose wheelbases they are.
    model : ModelComparison or None
        The model's PSD at C, when a vehicle or track was given with the speed.
    weighting_error : float
        Largest gain error of the digital ``W_ab`` over 0.4–20 Hz.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.ride import ride_comfort, synthesised_record
    >>> res = ride_comfort(synthesised_record(rr.PAPER_VEHICLE, 160.0, duration_s=60.0), zone_s=30.0)
    >>> res.n_mv.shape, res.standard_zone, res.n_mv_full.shape
    ((2,), False, (2,))
    """

    source: str
    rows: int
    duration_s: float
    median_rate_hz: float
    jitter: float
    fs_hz: float
    resampling: str
    vertical: str
    vertical_rule: str
    gravity_m_s2: float
    tilt_deg: float | None
    horizontal: tuple[str, ...]
    zone_s: float
    standard_zone: bool
    zone_start_s: NDArray[np.float64]
    n_mv: NDArray[np.float64]
    n_mv_horizontal: NDArray[np.float64] | None
    n_mv_full: NDArray[np.float64] | None
    w_z: NDArray[np.float64]
    rms_5s: NDArray[np.float64]
    weighted: NDArray[np.float64]
    psd_f_hz: NDArray[np.float64]
    psd: NDArray[np.float64]
    unused_s: float
    speed_kmh: float | None
    filtering: tuple[FilteringFrequencies, ...]
    filtering_vehicle: Vehicle
    model: ModelComparison | None
    weighting_error: float

    def summary(self) -> str:
        """What the command line prints: the record, its vertical axis, and each zone's indices (2 decimals).

        Returns
        -------
        str
            Lines of text.

        Examples
        --------
        >>> import railride as rr
        >>> from railride.ride import ride_comfort, synthesised_record
        >>> res = ride_comfort(synthesised_record(rr.PAPER_VEHICLE, 160.0, duration_s=60.0), zone_s=30.0)
        >>> print(res.summary().splitlines()[0])
        Ride comfort by EN 12299's standard method (6 x P95 of the 5-s rms values of the weighted acceleration)
        """
        jitter = fmt.percent(self.jitter, 0, signed=False)
        lines = [
            "Ride comfort by EN 12299's standard method (6 x P95 of the 5-s rms values of the weighted acceleration)",
            f"  record: {self.source}",
            f"  {fmt.sig(self.duration_s, 4)} s, {self.rows} samples at {fmt.sig(self.median_rate_hz, 3)} Hz "
            f"(intervals up to {jitter} from the median), resampled to {fmt.sig(self.fs_hz, 3)} Hz: {self.resampling}",
            f"  vertical axis: {self.vertical!r}: {self.vertical_rule}; its mean "
            f"{fmt.sig(self.gravity_m_s2, 3)} m/s² (gravity and offset) removed",
        ]
        if self.horizontal:
            lines.append(f"  horizontal axes (W_d): {', '.join(repr(h) for h in self.horizontal)}")
        else:
            lines.append("  one vertical axis only: the full index of eq. (18) needs three axes")
        if self.standard_zone:
            lines.append(f"  zones of {fmt.sig(self.zone_s, 3)} s (EN 12299)")
        else:
            lines.append(f"  zones of {fmt.sig(self.zone_s, 3)} s: NON-STANDARD (EN 12299's zone is 300 s)")
        if self.unused_s >= 1.0:  # (a fraction of a second is the last sample or two, not worth a line)
            lines.append(f"  the last {fmt.sig(self.unused_s, 3)} s, less than a zone, are not counted")
        full = self.n_mv_full is not None
        lines.append(
            f"  {'zone':>4s} {'from':>7s}  {'N_MV vertical':>13s}  {'class':<20s}"
            + (f" {'N_MV full':>9s}" if full else "")
            + f" {'W_z':>5s}"
        )
        for z in range(self.n_mv.size):
            row = (
                f"  {z + 1:4d} {fmt.fixed(self.zone_start_s[z], 0):>5s} s  {fmt.fixed(self.n_mv[z], 2):>13s}  "
                f"{comfort_category(float(self.n_mv[z])):<20s}"
            )
            if full:
                row += f" {fmt.fixed(self.n_mv_full[z], 2):>9s}"
            lines.append(row + f" {fmt.fixed(self.w_z[z], 2):>5s}")
        if self.speed_kmh is not None:
            lines.append(
                f"  filtering frequencies at {fmt.sig(self.speed_kmh, 4)} km/h (eqs. 28-31, up to "
                f"{FILTERING_MAX_HZ:g} Hz), in Hz:"
            )
            for fam in self.filtering:
                freqs = ", ".join(fmt.sig(f, 3) for f in fam.f_hz) or "none"
                lines.append(f"    eq. ({fam.equation}) {fam.wheelbase} wheelbase: {freqs}")
        return "\n".join(lines)

    def as_dict(self) -> dict:
        """The result as plain numbers and lists (the command line's ``--json``, without the vehicle).

        Returns
        -------
        dict

        Examples
        --------
        >>> import railride as rr
        >>> from railride.ride import ride_comfort, synthesised_record
        >>> res = ride_comfort(synthesised_record(rr.PAPER_VEHICLE, 160.0, duration_s=60.0), zone_s=30.0)
        >>> d = res.as_dict()
        >>> len(d["N_MV"]), d["standard_zone"], len(d["rms_5s"])
        (2, False, 12)
        """

        def listed(x: NDArray[np.float64] | None) -> list | None:
            return None if x is None else np.asarray(x).tolist()

        return {
            "N_MV": listed(self.n_mv),
            "N_MV_full": listed(self.n_mv_full),
            "N_MV_horizontal": None
            if self.n_mv_horizontal is None
            else dict(zip(self.horizontal, listed(self.n_mv_horizontal), strict=True)),
            "W_z": listed(self.w_z),
            "zone_s": self.zone_s,
            "standard_zone": self.standard_zone,
            "zone_start_s": listed(self.zone_start_s),
            "unused_s": self.unused_s,
            "rms_5s": listed(self.rms_5s),
            "window_s": 5.0,
            "record": {
                "source": self.source,
                "rows": self.rows,
                "duration_s": self.duration_s,
                "median_rate_hz": self.median_rate_hz,
                "jitter": self.jitter,
                "resampled_hz": self.fs_hz,
                "resampling": self.resampling,
            },
            "vertical": {
                "column": self.vertical,
                "rule": self.vertical_rule,
                "mean_removed_m_s2": self.gravity_m_s2,
                "tilt_deg": self.tilt_deg,
            },
            "horizontal": list(self.horizontal),
            "speed_kmh": self.speed_kmh,
            "filtering_frequencies_hz": [
                {"equation": f.equation, "wheelbase": f.wheelbase, "n": f.n.tolist(), "f_hz": f.f_hz.tolist()}
                for f in self.filtering
            ],
            "model_psd_track": None if self.model is None else self.model.track,
            "weighting_error": self.weighting_error,
        }


def welch_psd(x: NDArray[np.float64], fs_hz: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """One-sided PSD of ``x`` by Welch's method {Welch 1967}: segments of :data:`PSD_SEGMENT_S` (or the record, if
    shorter), Hann window, half overlapping, each segment's mean removed.

    Parameters
    ----------
    x : ndarray, shape (n,)
        The signal, uniformly sampled.
    fs_hz : float
        Its rate [Hz].

    Returns
    -------
    f_hz : ndarray
        Frequencies [Hz], from 0 to ``fs / 2``.
    psd : ndarray
        [unit²/Hz]; ``∫ psd df`` is the signal's variance.

    Raises
    ------
    ValueError
        If ``x`` holds fewer than 16 samples.

    Examples
    --------
    >>> import numpy as np
    >>> from railride.ride import welch_psd
    >>> t = np.arange(40_000) / 400.0
    >>> f, p = welch_psd(np.sin(2 * np.pi * 4.0 * t), 400.0)
    >>> round(float(f[np.argmax(p)]), 1), round(float(np.sum(p) * (f[1] - f[0])), 3)  # the sine's mean square
    (4.0, 0.5)
    """
    from scipy import signal

    if x.size < 16:
        raise ValueError(f"a PSD needs at least 16 samples, got {x.size}")
    m = min(x.size, int(round(PSD_SEGMENT_S * fs_hz)))
    return signal.welch(x, fs_hz, window="hann", nperseg=m, noverlap=m // 2, detrend="constant", scaling="density")


def _sperling(x: NDArray[np.float64], fs_hz: float) -> float:
    """Sperling's ``W_z`` of one zone from its Welch PSD over :data:`railride.sperling.SPERLING_BAND_HZ` (the band's
    edges interpolated, so the integral runs exactly over the band)."""
    f, p = welch_psd(x, fs_hz)
    lo, hi = SPERLING_BAND_HZ
    inside = (f > lo) & (f < hi)
    grid = np.concatenate([[lo], f[inside], [hi]])
    return float(sperling_wz(grid, np.interp(grid, f, p)))


def ride_comfort(
    record: Record,
    *,
    zone_s: float = ZONE_S,
    speed_kmh: float | None = None,
    vehicle: Vehicle | None = None,
    track: str | None = None,
) -> RideComfort:
    """EN 12299's comfort of a recorded ride, zone by zone, and its spectrum beside the model (module docstring).

    Parameters
    ----------
    record : Record
        From :func:`railride.records.read_record` (or :func:`railride.records.make_record`).
    zone_s : float
        Zone length [s]: a whole number of 5-s windows; EN 12299's is :data:`ZONE_S`, a shorter one is reported as
        non-standard.
    speed_kmh : float, optional
        The running speed [km/h]: the frequencies of the filtering velocities are listed for it.
    vehicle : Vehicle, optional
        The vehicle whose wheelbases filter (default Table 1); given, with the speed, also the model's PSD at C.
    track : {"low", "high"}, optional
        The track of the model's PSD (default "low"); given, with the speed, the model's PSD at C.

    Returns
    -------
    RideComfort

    Raises
    ------
    TypeError
        If ``record`` is not a Record, ``vehicle`` not a Vehicle, a number of the wrong type.
    ValueError
        If the record is shorter than one zone (its length named), ``zone_s`` is not a whole number of 5-s
        windows, a vehicle or track is given without a speed, the speed or track is refused, or the vehicle is
        refused by the comfort index (an undamped mode).

    Examples
    --------
    >>> import railride as rr
    >>> from railride.ride import ride_comfort, synthesised_record
    >>> rec = synthesised_record(rr.PAPER_VEHICLE, 160.0, duration_s=310.0)
    >>> res = ride_comfort(rec, speed_kmh=160.0)
    >>> res.n_mv.shape, bool(0.5 < res.n_mv[0] < 3), round(res.unused_s)
    ((1,), True, 10)
    """
    from railride.simulation import apply_weighting, digital_weighting
    from railride.standard import checked_zone, zone_indices
    from railride.weighting import EN12299_WD

    if not isinstance(record, Record):
        raise TypeError(f"record must be a Record (railride.records.read_record), got {type(record).__name__}")
    zone, _ = checked_zone(zone_s)
    if speed_kmh is None and (vehicle is not None or track is not None):
        raise ValueError("the model's PSD beside the record needs the running speed (speed_kmh, --speed)")
    speed = None if speed_kmh is None else float(_checks.speed_kmh(_checks.scalar("speed_kmh", speed_kmh, "km/h")))
    filter_vehicle = PAPER_VEHICLE if vehicle is None else accepted_vehicle(vehicle)
    u = resample(record)
    fs = u.fs_hz
    per_zone = int(round(zone * fs))
    if u.acceleration.shape[1] < per_zone:  # (n samples cover n / fs seconds)
        hint = (
            " (EN 12299); zone_s (--zone-s) sets a shorter zone, which is then not the standard's"
            if zone == ZONE_S
            else ""
        )
        raise ValueError(
            f"{record.source}: it holds {u.acceleration.shape[1] / fs:.6g} s, shorter than one zone of {zone:g} s{hint}"
        )
    w_ab = digital_weighting(fs)
    vertical = u.acceleration[record.vertical]
    weighted = apply_weighting(vertical, w_ab, start="held")
    rms5, n_mv = zone_indices(weighted, fs, zone)
    n_zones = n_mv.size
    horizontal = record.horizontal
    n_h = full = None
    if horizontal:
        w_ad = digital_weighting(fs, weighting=EN12299_WD)
        n_h = zone_indices(apply_weighting(u.acceleration[list(horizontal)], w_ad, start="held"), fs, zone)[1]
        full = np.sqrt(n_mv**2 + np.sum(n_h**2, axis=0))
    w_z = np.array([_sperling(vertical[z * per_zone : (z + 1) * per_zone], fs) for z in range(n_zones)])
    f, psd = welch_psd(vertical, fs)
    filtering: tuple[FilteringFrequencies, ...] = ()
    model = None
    if speed is not None:
        filtering = filtering_frequencies(filter_vehicle, speed, FILTERING_MAX_HZ)
        if vehicle is not None or track is not None:
            model = _model_psd(filter_vehicle, speed, "low" if track is None else track)
    result = RideComfort(
        source=record.source,
        rows=record.time_s.size,
        duration_s=record.duration_s,
        median_rate_hz=record.median_rate_hz,
        jitter=record.jitter,
        fs_hz=fs,
        resampling=u.method,
        vertical=record.names[record.vertical],
        vertical_rule=record.vertical_rule,
        gravity_m_s2=float(u.means[record.vertical]),
        tilt_deg=record.tilt_deg,
        horizontal=tuple(record.names[i] for i in horizontal),
        zone_s=zone,
        standard_zone=zone == ZONE_S,
        zone_start_s=np.arange(n_zones) * zone,
        n_mv=n_mv,
        n_mv_horizontal=n_h,
        n_mv_full=full,
        w_z=w_z,
        rms_5s=rms5,
        weighted=weighted,
        psd_f_hz=f,
        psd=psd,
        unused_s=(vertical.size - n_zones * per_zone) / fs,
        speed_kmh=speed,
        filtering=filtering,
        filtering_vehicle=filter_vehicle,
        model=model,
        weighting_error=w_ab.max_gain_error,
    )
    for name in ("n_mv", "n_mv_full", "w_z", "rms_5s", "psd"):
        value = getattr(result, name)
        if value is not None:
            _checks.finite_result(name, value, f"the record {record.source}")
    return result


def _model_psd(vehicle: Vehicle, speed_kmh: float, track: str) -> ModelComparison:
    import railride as rr

    f = np.geomspace(*MODEL_PSD_BAND_HZ, 600)
    psd = 2.0 * rr.acceleration_psd(rr.point_transfer(vehicle, f), speed_kmh, track)[0]  # one-sided, at C
    return ModelComparison(vehicle, track, f, psd)


def synthesised_record(
    vehicle: Vehicle = PAPER_VEHICLE,
    speed_kmh: float = 160.0,
    track: str = "low",
    *,
    duration_s: float = 600.0,
    rate_hz: float = 100.0,
    jitter: float = 0.3,
    point: str = "C",
    stop: tuple[float, float] | None = None,
    noise_m_s2: float = SENSOR_NOISE,
    seed: int = 0,
) -> Record:
    """A record as a phone on the floor would export it, synthesised from the model: an example, not a measurement.

    The model's vertical acceleration at ``point`` on a seeded track of eq. (2) (:mod:`railride.standard`, 400 Hz,
    periodic steady state), sampled at jittered time stamps ``(i + jitter (u_i − 1/2)) / rate_hz`` (``u_i``
    uniform) through a cubic spline; gravity added on axis z, and on each of the three axes white sensor noise of
    ``noise_m_s2`` rms (the model is vertical only: the horizontal axes hold noise alone). With ``stop = (start,
    length)`` the vehicle stands at a station for ``length`` seconds from ``start``: the ride fades out over
    :data:`STOP_RAMP_S` before it and in after it (a change of amplitude standing in for braking and starting).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (accepted as by the comfort index).
    speed_kmh : float
        Running speed [km/h].
    track : {"low", "high"}
        Track quality (eq. 2).
    duration_s : float
        Length of the record [s], 5 s to 2 600 s.
    rate_hz : float
        The phone's nominal rate [Hz], at least :data:`railride.records.MIN_RATE_HZ`.
    jitter : float
        Spread of the stamps about the nominal ones, as a share of the interval, 0 to 0.9.
    point : {"C", "B1", "B2"}
        Where the phone lies.
    stop : (float, float), optional
        Start and length of a stop [s], inside the record.
    noise_m_s2 : float
        Sensor noise [m/s²], >= 0.
    seed : int
        Seed of the track (the standard method's realisation 0 of this seed) and of the stamps and noise.

    Returns
    -------
    Record
        Its ``source`` says it is synthesised.

    Raises
    ------
    TypeError
        For an argument of the wrong type.
    ValueError
        For a value out of range (named), or a vehicle the comfort index refuses.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.ride import synthesised_record
    >>> rec = synthesised_record(rr.PAPER_VEHICLE, 160.0, duration_s=30.0)
    >>> rec.names[rec.vertical], round(rec.median_rate_hz), rec.source.startswith("synthesised")
    ('Acceleration z (m/s^2)', 100, True)
    """
    from scipy.interpolate import CubicSpline

    from railride.simulation import carbody_acceleration, discrete_vehicle
    from railride.synthesis import wheelset_inputs

    vehicle = accepted_vehicle(vehicle)
    speed = float(_checks.speed_kmh(_checks.scalar("speed_kmh", speed_kmh, "km/h")))
    duration = _checks.positive_scalar("duration_s", duration_s, "s")
    if not 5.0 <= duration <= 2600.0:
        raise ValueError(f"duration_s must be from 5 to 2600 s, got {duration!r}")
    rate = _checks.positive_scalar("rate_hz", rate_hz, "Hz")
    if not MIN_RATE_HZ <= rate <= 1000.0:
        raise ValueError(f"rate_hz must be from {MIN_RATE_HZ:g} to 1000 Hz, got {rate!r}")
    spread = _checks.scalar("jitter", jitter, "")
    if not 0.0 <= spread <= 0.9:
        raise ValueError(f"jitter must be from 0 to 0.9 (a share of the interval), got {jitter!r}")
    if point not in POINTS:
        raise ValueError(f"point must be one of {', '.join(POINTS)}, got {_checks.show(point)}")
    noise = _checks.scalar("noise_m_s2", noise_m_s2, "m/s²")
    if not (math.isfinite(noise) and noise >= 0):
        raise ValueError(f"noise_m_s2 must be finite and >= 0, got {noise_m_s2!r}")
    seed = _checks.whole_number("seed", seed, (0, _checks.MAX_SEED))
    fs = 400.0
    sim_s = math.ceil(duration + 1.0)  # one period of the synthesised track, beyond the last stamp
    inputs = wheelset_inputs(vehicle, speed, track, seed=seed, duration_s=float(sim_s), fs_hz=fs)
    a = carbody_acceleration(discrete_vehicle(vehicle, fs), inputs)[POINTS.index(point)]
    rng = np.random.default_rng([seed, 2])
    n = int(math.floor(duration * rate)) + 1
    t = (np.arange(n) + spread * (rng.random(n) - 0.5)) / rate + spread / (2 * rate)
    vertical = CubicSpline(np.arange(a.size) / fs, a)(t)
    if stop is not None:
        vertical *= _stop_envelope(t, stop, duration)
    axes = {
        "Acceleration x (m/s^2)": noise * rng.standard_normal(n),
        "Acceleration y (m/s^2)": noise * rng.standard_normal(n),
        "Acceleration z (m/s^2)": GRAVITY + vertical + noise * rng.standard_normal(n),
    }
    source = (
        f"synthesised from the model, not measured: {speed:g} km/h on a {track}-quality track (eq. 2, seed {seed}), "
        f"point {point}, phone at {rate:g} Hz"
    )
    return make_record(t, axes, source=source)


def _stop_envelope(t: NDArray[np.float64], stop: object, duration: float) -> NDArray[np.float64]:
    """1 while running, 0 while standing, raised-cosine fades of :data:`STOP_RAMP_S` before and after the stop."""
    if not isinstance(stop, (tuple, list)) or len(stop) != 2:
        raise TypeError(f"stop must be a pair (start_s, length_s), got {_checks.show(stop)}")
    start = _checks.positive_scalar("stop start", stop[0], "s")
    length = _checks.positive_scalar("stop length", stop[1], "s")
    if start < STOP_RAMP_S or start + length + STOP_RAMP_S > duration:
        raise ValueError(
            f"the stop ({start:g} s for {length:g} s) must lie inside the record with {STOP_RAMP_S:g} s to brake and "
            f"start ({duration:g} s)"
        )
    fade_out = np.clip((start - t) / STOP_RAMP_S, 0.0, 1.0)  # 1 before braking, 0 at the stop
    fade_in = np.clip((t - start - length) / STOP_RAMP_S, 0.0, 1.0)  # 0 at the stop, 1 once started
    ramp = np.maximum(fade_out, fade_in)
    return 0.5 - 0.5 * np.cos(np.pi * ramp)
