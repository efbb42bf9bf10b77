"""EN 12299's standard method against the Gaussian shortcut, for the trust chapter (:mod:`railride.results.trust`).

One record's standard-method index is random. What the spectrum can say is computed from the spectrum; records are
drawn where the spread over records matters, and simulated in the time domain where the spectral model may fail:

* **records**: Gaussian records of the weighted carbody acceleration synthesised from its line spectrum, the lines
  ``k / T`` of :func:`railride.standard.standard_comfort_index` (the model its time-domain record realises, and the
  one behind its predicted spread), drawn independently at each speed. On a track of sections each point's record
  is multiplied by the amplitude of the track where the point is (a quasi-static model: it ignores the time the
  vehicle takes to respond and the length of its wheelbase);
* **from the spectrum alone**: the 5-s mean square of a Gaussian signal has the mean ``sigma²`` and a variance set
  by the autocovariance; a Gamma law with both gives the 95 % quantile of the 5-s rms
  (:func:`railride.standard.window_statistics`, computed here from the record's lines by one FFT per speed, fast
  enough for a 1 km/h grid that resolves the minima);
* **time-domain records** (:func:`railride.standard.standard_comfort_index`) check the quasi-static model on a
  rough stretch (:func:`rough_share_data`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.stats import norm

import railride as rr
from railride import _checks
from railride.standard import gamma_rms_quantile, percentile_95, standard_comfort_index
from railride.synthesis import (
    WINDOW_S,
    checked_sections,
    line_mean_squares,
    resolving_lines,
    section_envelope,
)

SPECTRAL_RECORDS = 100
"""Records per speed of :func:`standard_sweep_data` and :func:`rough_share_data`: the standard error of their mean
index is a tenth of one record's spread."""

_BLOCK = 10  # samples per block of a record's mean square: the resolution of a track's sections in a record
_STREAM = 2  # spawn key of the records' random numbers, apart from every stream of railride.standard


# --------------------------------------------------------------------------- the record's line spectrum
@dataclass(frozen=True)
class _Lines:
    """The line spectrum of the weighted acceleration of a standard-method record at C, B1, B2."""

    speed_kmh: NDArray[np.float64]  # (S,)
    f_hz: NDArray[np.float64]  # (L,): k / period
    ms: NDArray[np.float64]  # (S, 3, L): the mean square each line adds [(m/s²)²]
    period_s: float  # period of the synthesised track: the zone, or a multiple where its lines are too coarse
    duration_s: float  # the zone
    fs_hz: float  # sample rate of the synthesised records

    @property
    def n(self) -> int:
        """Samples of one period."""
        return int(round(self.period_s * self.fs_hz))


def _record_lines(
    vehicle: rr.Vehicle, speeds: NDArray[np.float64], track: str, duration_s: object, f_max_hz: object
) -> _Lines:
    """The lines of :func:`railride.standard.standard_comfort_index` at ``speeds``, by its rule.

    The lines are those of the time-domain method (:func:`railride.synthesis.resolving_lines`: the zone, its period
    doubled until the lines resolve the response), within the spectral budget of one solve. The
    records are sampled at 2.5 ``f_max`` (rounded up to whole blocks per window): above twice the highest line, so
    the mean square of a window of samples is that of the signal.
    """
    from railride.response import accepted_vehicle

    vehicle = accepted_vehicle(vehicle)
    dur = _checks.positive_scalar("duration_s", duration_s, "s")
    if dur < WINDOW_S - 1e-9 or abs(dur / WINDOW_S - round(dur / WINDOW_S)) > 1e-9:
        raise ValueError(f"duration_s must be a whole number of {WINDOW_S:g}-s windows (EN 12299), got {dur!r}")
    fmax = _checks.positive_scalar("f_max_hz", f_max_hz, "Hz")
    per_window = _BLOCK * int(np.ceil(2.5 * fmax * WINDOW_S / _BLOCK - 1e-9))
    fs = per_window / WINDOW_S

    def budget(period: float, n_lines: int, problem: str | None) -> None:
        if n_lines < 1 or n_lines > _checks.MAX_NODES:
            raise ValueError(
                f"a record of {period:g} s has {n_lines} spectral lines up to {fmax:g} Hz: at least 1 and at most "
                f"{_checks.MAX_NODES} (memory budget)"
            )

    period, f = resolving_lines(vehicle, speeds, dur, fmax, budget)
    ms = line_mean_squares(vehicle, speeds, track, f, period, "the records' line spectra")
    return _Lines(speeds, f, ms, period, dur, fs)


def _gamma_quantile(lines: _Lines, q: float = 0.95) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``sigma`` (S, 3) and the ``q`` quantile of the 5-s rms over ``sigma`` (S, 3), from the spectrum alone.

    The autocovariance ``R(tau) = sum_k ms_k cos(2 pi f_k tau)`` is one inverse FFT of the lines; the window mean
    square has mean ``R(0) = sigma²`` and variance ``(4/T) ∫_0^T (1 − tau/T) R(tau)² d tau``, and a Gamma law with
    both gives the quantile (:func:`railride.standard.gamma_rms_quantile`, as
    :func:`railride.standard.window_statistics` on a grid).
    """
    n, n_lines = lines.n, lines.f_hz.size
    m = int(round(WINDOW_S * lines.fs_hz))
    tau = np.arange(m + 1) / lines.fs_hz
    out = np.empty((2, *lines.ms.shape[:2]))
    for i in range(0, lines.ms.shape[0], 16):
        spec = np.zeros((*lines.ms[i : i + 16].shape[:2], n // 2 + 1))
        spec[..., 1 : n_lines + 1] = lines.ms[i : i + 16] * (n / 2)
        r = np.fft.irfft(spec, n=n, axis=-1)[..., : m + 1]
        out[:, i : i + 16] = np.sqrt(r[..., 0]), gamma_rms_quantile(r, tau, WINDOW_S, q)[1]
    return out[0], out[1]


def _block_mean_squares(lines: _Lines, i: int, n_records: int, seed: int) -> NDArray[np.float64]:
    """Mean square of ``n_records`` records at speed ``i`` over each block of the zone, shape (R, 3, n_blocks).

    Record ``r`` at speed ``i`` is ``sum_k Re(A_k e^{i omega_k t})`` with ``A_k`` circular Gaussian of mean square
    ``2 ms_k``, from ``numpy.random.SeedSequence(seed, spawn_key=(2, i))``: independent at every speed, and of
    the time-domain records (``[seed, r]``) and of the library's spread (``[seed, r, 1]``). Single precision: the
    mean square of a block is summed in double.
    """
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(_STREAM, i)))
    n, n_lines = lines.n, lines.f_hz.size
    zone = int(round(lines.duration_s * lines.fs_hz))
    amp = (np.sqrt(2.0 * lines.ms[i]) * (n / 2)).astype(np.float32)  # (3, L): the bin of a line is n A / 2
    out = np.empty((n_records, 3, zone // _BLOCK))
    batch = max(1, 2**23 // (3 * n))
    for start in range(0, n_records, batch):
        r = min(batch, n_records - start)
        u = rng.standard_normal((r, n_lines, 2), dtype=np.float32).view(np.complex64)[..., 0]  # E|u|² = 2
        spec = np.zeros((r, 3, n // 2 + 1), dtype=np.complex64)
        np.multiply(amp * np.float32(np.sqrt(0.5)), u[:, None, :], out=spec[..., 1 : n_lines + 1])
        a = np.fft.irfft(spec, n=n, axis=-1)[..., :zone]
        out[start : start + r] = np.einsum("...i,...i->...", *[a.reshape(r, 3, -1, _BLOCK)] * 2) / _BLOCK
    return out


def _section_blocks(
    vehicle: rr.Vehicle, speed_kmh: float, sections: Sequence[float], lines: _Lines
) -> NDArray[np.float64]:
    """``g²`` (:func:`railride.synthesis.section_envelope`) at the middle of each block at C, B1, B2, (3, n_blocks).

    A block is a tenth of a second at 100 Hz, a fifth of the shortest change of amplitude between sections (a
    tenth of a one-window section): the amplitude is sampled finely enough to place each section's edge."""
    v = float(speed_kmh) * _checks.KMH
    n_blocks = int(round(lines.duration_s * lines.fs_hz)) // _BLOCK
    t = (np.arange(n_blocks) + 0.5) * _BLOCK / lines.fs_hz
    x = v * t + np.array([0.0, vehicle.a_c, -vehicle.a_c])[:, None]  # where each point is
    return section_envelope(x, sections, v * lines.duration_s)[0] ** 2


def _indices(
    blocks: NDArray[np.float64], g2: NDArray[np.float64] | None, per_window: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``N_MV`` (3, R) and the 5-s rms values (R, 3, W) of records given by their block mean squares, on a track of
    mean square ``g2`` per block (None: stationary)."""
    ms = blocks if g2 is None else blocks * g2
    rms = np.sqrt(ms.reshape(*ms.shape[:2], -1, per_window).mean(axis=-1))
    return 6.0 * np.moveaxis(np.asarray(percentile_95(rms)), 0, -1), rms


def _records(name: str, value: object) -> int:
    return _checks.whole_number(name, value, (2, 10_000))


# --------------------------------------------------------------------------- the sweep
@dataclass(frozen=True)
class StandardSweep:
    """The standard method's ``N_MV`` over speed, from records and from the spectrum, and the paper's ``N_MVZ``.

    Attributes
    ----------
    speed_kmh : ndarray, shape (S,)
        Speeds of the records [km/h].
    records : ndarray, shape (3, S, R)
        ``N_MV = 6 a_P95`` of each record at C, B1, B2 on the stationary track (independent records at each speed).
    records_sectioned : ndarray, shape (3, S, R), or None
        The same records on the track of ``sections`` (same overall rms).
    rms_5s, rms_5s_sectioned : ndarray, shape (S, R, 3, W), or None
        Their 5-s rms values [m/s²].
    sigma : ndarray, shape (3, S)
        RMS of the weighted acceleration of a record, from its lines [m/s²] (the expectation of its zone rms).
    gamma_p95_over_sigma : ndarray, shape (3, S)
        The 95 % quantile of the 5-s rms over ``sigma``, from the spectrum alone (a Gamma law of the window mean
        square).
    gaussian : ComfortIndex
        The paper's ``N_MVZ`` (eqs. 26–27) at ``speed_kmh``.
    fine_speed_kmh : ndarray, shape (F,)
        A fine grid over the same speeds [km/h].
    fine_sigma, fine_p95_over_sigma : ndarray, shape (3, F)
        ``sigma`` and the Gamma quantile on the fine grid.
    fine_gaussian : ComfortIndex
        ``N_MVZ`` on the fine grid.
    sections : tuple of float or None
        Relative amplitudes of the sectioned track.
    seed : int
        Seed of the records.
    duration_s, period_s, fs_hz : float
        The zone, the period of the synthesised track and the records' sample rate.
    """

    speed_kmh: NDArray[np.float64]
    records: NDArray[np.float64]
    records_sectioned: NDArray[np.float64] | None
    rms_5s: NDArray[np.float64]
    rms_5s_sectioned: NDArray[np.float64] | None
    sigma: NDArray[np.float64]
    gamma_p95_over_sigma: NDArray[np.float64]
    gaussian: rr.ComfortIndex
    fine_speed_kmh: NDArray[np.float64]
    fine_sigma: NDArray[np.float64]
    fine_p95_over_sigma: NDArray[np.float64]
    fine_gaussian: rr.ComfortIndex
    sections: tuple[float, ...] | None
    seed: int
    duration_s: float
    period_s: float
    fs_hz: float

    @property
    def n_records(self) -> int:
        """Records per speed."""
        return int(self.records.shape[-1])

    def n_mv(self, *, sectioned: bool = False) -> NDArray[np.float64]:
        """``N_MV`` of every record at C, B1, B2, shape (3, S, R).

        Parameters
        ----------
        sectioned : bool
            The sectioned track instead of the stationary one.

        Returns
        -------
        ndarray

        Raises
        ------
        ValueError
            If ``sectioned`` and the sweep has no sectioned track.
        """
        if not sectioned:
            return self.records
        if self.records_sectioned is None:
            raise ValueError("this sweep has no sectioned track: pass sections= to standard_sweep_data")
        return self.records_sectioned

    def mean(self, *, sectioned: bool = False) -> NDArray[np.float64]:
        """The mean ``N_MV`` over the records, shape (3, S): the expectation, to its standard error."""
        return self.n_mv(sectioned=sectioned).mean(axis=-1)

    def spread(self, *, sectioned: bool = False) -> NDArray[np.float64]:
        """The standard deviation of one record's ``N_MV`` over the records, shape (3, S)."""
        return self.n_mv(sectioned=sectioned).std(axis=-1, ddof=1)

    def standard_error(self, *, sectioned: bool = False) -> NDArray[np.float64]:
        """The standard error of :meth:`mean`, shape (3, S)."""
        return self.spread(sectioned=sectioned) / np.sqrt(self.n_records)

    def p95_over_sigma(self, *, sectioned: bool = False) -> NDArray[np.float64]:
        """The mean ``a_P95 / sigma`` over the records, shape (3, S)."""
        return self.mean(sectioned=sectioned) / (6.0 * self.sigma)

    def n_mvz(self) -> NDArray[np.float64]:
        """The paper's ``N_MVZ`` at C, B1, B2, shape (3, S)."""
        return np.stack([np.asarray(getattr(self.gaussian, k), dtype=float) for k in rr.POINTS])

    def predicted(self) -> NDArray[np.float64]:
        """``6 sigma q`` on the fine grid, shape (3, F): the expectation of ``N_MV`` from the spectrum alone."""
        return 6.0 * self.fine_sigma * self.fine_p95_over_sigma

    def fine_n_mvz(self) -> NDArray[np.float64]:
        """``N_MVZ`` on the fine grid, shape (3, F)."""
        return np.stack([np.asarray(getattr(self.fine_gaussian, k), dtype=float) for k in rr.POINTS])


def standard_sweep_data(
    vehicle: rr.Vehicle,
    speed_kmh: ArrayLike,
    *,
    n_realisations: int = SPECTRAL_RECORDS,
    seed: int = 0,
    duration_s: float = 300.0,
    track: str = "low",
    sections: ArrayLike | None = None,
    fine_step_kmh: float = 1.0,
    f_max_hz: float = 40.0,
) -> StandardSweep:
    """The standard method's index at ``speed_kmh`` from records, on a fine grid from the spectrum, and ``N_MVZ``.

    At each speed, ``n_realisations`` independent records of the zone (see the module text); with ``sections``
    the same records on a track of sections of different quality and the same overall rms
    (:func:`railride.synthesis.section_envelope`, each point's record multiplied by the track's amplitude where the
    point is). Between the lowest and the highest speed, every ``fine_step_kmh``, the Gamma quantile of the 5-s
    rms from the spectrum alone.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    speed_kmh : array_like, shape (S,)
        Speeds [km/h].
    n_realisations : int
        Records per speed, 2 to 10 000.
    seed : int
        Seed of the records.
    duration_s : float
        The zone [s], a whole number of 5-s windows.
    track : {"low", "high"}
        Track quality (eq. 2).
    sections : array_like, optional
        Relative amplitudes of equal sections of the zone, at most one per window; None: the stationary track only.
    fine_step_kmh : float
        Step of the fine grid [km/h].
    f_max_hz : float
        Highest spectral line [Hz] (as :func:`railride.standard.standard_comfort_index`).

    Returns
    -------
    StandardSweep

    Raises
    ------
    TypeError
        For a vehicle, speed, seed or number of the wrong type (as :func:`railride.standard.standard_comfort_index`).
    ValueError
        For a speed, track, seed, zone or sections that :func:`railride.standard.standard_comfort_index` refuses,
        an undamped mode, fewer than 2 records, or more sections than windows.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.results import standard_sweep_data
    >>> sw = standard_sweep_data(rr.PAPER_VEHICLE, [100.0, 200.0], n_realisations=20, sections=[1.0, 3.0])
    >>> sw.records.shape, sw.fine_speed_kmh.size, bool((sw.mean(sectioned=True) > sw.mean()).all())
    ((3, 2, 20), 101, True)
    """
    speeds = np.atleast_1d(_checks.speed_kmh(speed_kmh)).astype(float)
    if speeds.ndim != 1:
        raise ValueError(f"speed_kmh must be a number or a one-dimensional array, got shape {speeds.shape}")
    n_rec = _records("n_realisations", n_realisations)
    seed = _checks.whole_number("seed", seed, (0, _checks.MAX_SEED))
    step = _checks.positive_scalar("fine_step_kmh", fine_step_kmh, "km/h")
    lo, hi = float(speeds.min()), float(speeds.max())
    fine = np.arange(lo, hi + 1e-9 * max(1.0, hi), step) if hi > lo else speeds[:1].copy()
    both = _record_lines(vehicle, np.concatenate([speeds, fine]), track, duration_s, f_max_hz)  # one transfer
    lines = _Lines(speeds, both.f_hz, both.ms[: speeds.size], both.period_s, both.duration_s, both.fs_hz)
    fine_lines = _Lines(fine, both.f_hz, both.ms[speeds.size :], both.period_s, both.duration_s, both.fs_hz)
    amps = checked_sections(sections, int(round(lines.duration_s / WINDOW_S)))
    per_window = int(round(WINDOW_S * lines.fs_hz)) // _BLOCK
    n_mv = np.empty((3, speeds.size, n_rec))
    n_sec = None if amps is None else np.empty_like(n_mv)
    rms = np.empty((speeds.size, n_rec, 3, int(round(lines.duration_s / WINDOW_S))))
    rms_sec = None if amps is None else np.empty_like(rms)
    for i, v in enumerate(speeds):
        blocks = _block_mean_squares(lines, i, n_rec, seed)
        n_mv[:, i], rms[i] = _indices(blocks, None, per_window)
        if amps is not None:
            n_sec[:, i], rms_sec[i] = _indices(blocks, _section_blocks(vehicle, v, amps, lines), per_window)
    sigma, q = _gamma_quantile(lines)
    fine_sigma, fine_q = _gamma_quantile(fine_lines)
    return StandardSweep(
        speed_kmh=speeds,
        records=n_mv,
        records_sectioned=n_sec,
        rms_5s=rms,
        rms_5s_sectioned=rms_sec,
        sigma=sigma.T,
        gamma_p95_over_sigma=q.T,
        gaussian=rr.comfort_index(vehicle, speeds, track),
        fine_speed_kmh=fine,
        fine_sigma=fine_sigma.T,
        fine_p95_over_sigma=fine_q.T,
        fine_gaussian=rr.comfort_index(vehicle, fine, track),
        sections=amps,
        seed=seed,
        duration_s=lines.duration_s,
        period_s=lines.period_s,
        fs_hz=lines.fs_hz,
    )


@dataclass(frozen=True)
class TrackSummary:
    """The standard method's expectation on one track against the paper's ``N_MVZ``, over the speeds and points of a
    sweep.

    Attributes
    ----------
    ratio_mean, ratio_min, ratio_max : float
        ``N_MV / N_MVZ`` (the mean over the records) over every speed and point.
    ratio_by_point : tuple of float
        Its mean over the speeds at C, B1, B2.
    p95_over_sigma : float
        The mean ``a_P95 / sigma``.
    spread_min, spread_max : float
        One record's standard deviation relative to the mean, over the speeds and points.
    n_above : int
        Cases (speed and point) where ``N_MVZ`` lies above the standard's mean.
    n_classes_differ : int
        Cases where the mean falls in another class of Table 2 than ``N_MVZ``.
    """

    ratio_mean: float
    ratio_min: float
    ratio_max: float
    ratio_by_point: tuple[float, ...]
    p95_over_sigma: float
    spread_min: float
    spread_max: float
    n_above: int
    n_classes_differ: int


@dataclass(frozen=True)
class MinimaKept:
    """The minima of ``N_MVZ`` at one point on the fine grid, and those the standard's expectation keeps.

    Attributes
    ----------
    point : str
    paper, standard : tuple of float
        Speeds of the minima of ``N_MVZ`` and of ``6 sigma q`` [km/h].
    sigma : tuple of float
        Speeds of the minima of ``6 q̄ sigma``, with ``q̄`` the mean of ``q`` over the grid: the whole band's rms
        alone [km/h].
    within_kmh : float
        A minimum is kept if another lies within this [km/h].
    """

    point: str
    paper: tuple[float, ...]
    standard: tuple[float, ...]
    sigma: tuple[float, ...]
    within_kmh: float

    def _unmatched(self, x: tuple[float, ...], y: tuple[float, ...]) -> tuple[float, ...]:
        return tuple(a for a in x if not any(abs(a - b) <= self.within_kmh for b in y))

    @property
    def kept(self) -> int:
        """Minima of ``N_MVZ`` with a minimum of ``6 sigma q`` within :attr:`within_kmh`."""
        return len(self.paper) - len(self.lost)

    @property
    def lost(self) -> tuple[float, ...]:
        """The minima of ``N_MVZ`` the standard's expectation does not keep [km/h]."""
        return self._unmatched(self.paper, self.standard)

    @property
    def lost_to_q(self) -> tuple[float, ...]:
        """Those of :attr:`lost` that the whole band's rms keeps: the change of ``q`` with speed removes them."""
        return tuple(x for x in self.lost if x not in self._unmatched(self.paper, self.sigma))


@dataclass(frozen=True)
class StandardSummary:
    """The numbers of the standard-method section, from a sweep (:func:`standard_summary`).

    ``N_MV / N_MVZ = (a_P95 / sigma) · (sigma / sigma_paper) / Phi⁻¹(0.95)``: the scatter of the 5-s rms values,
    the band (the whole signal against 0.5–10/20 Hz) and the Gaussian factor.

    Attributes
    ----------
    n_speeds, n_records, n_cases : int
        Speeds, records per speed, and speed–point cases of the sweep.
    duration_s : float
        The zone [s].
    gauss_factor : float
        ``Phi⁻¹(0.95)``.
    band_factor : float
        The mean ``sigma / sigma_paper``.
    gamma_p95_over_sigma : float
        The mean Gamma quantile of the 5-s rms over ``sigma`` (from the spectrum alone) at the sweep's speeds.
    gamma_error : float
        The largest ``|mean over the records / (6 sigma q) − 1|`` at the sweep's speeds and points.
    standard_error_max : float
        The largest standard error of a mean over the records, relative to it.
    stationary : TrackSummary
    sectioned : TrackSummary or None
    fine_ratio_min, fine_ratio_max : float
        ``6 sigma q / N_MVZ`` over the fine grid and the points.
    fine_step_kmh : float
        Step of the fine grid [km/h].
    minima : tuple of MinimaKept
        At C, B1, B2: the minima at least ``prominence`` deep on the fine grid.
    prominence : float
        Depth of a minimum (the results chapter's threshold ``comfort-resolution``, units of the index).
    """

    n_speeds: int
    n_records: int
    n_cases: int
    duration_s: float
    gauss_factor: float
    band_factor: float
    gamma_p95_over_sigma: float
    gamma_error: float
    standard_error_max: float
    stationary: TrackSummary
    sectioned: TrackSummary | None
    fine_ratio_min: float
    fine_ratio_max: float
    fine_step_kmh: float
    minima: tuple[MinimaKept, ...]
    prominence: float


def _track_summary(data: StandardSweep, sectioned: bool) -> TrackSummary:
    mean, n_mvz = data.mean(sectioned=sectioned), data.n_mvz()
    ratio = mean / n_mvz
    rel = data.spread(sectioned=sectioned) / mean
    differ = sum(
        rr.comfort_category(float(a)) != rr.comfort_category(float(b))
        for a, b in zip(mean.ravel(), n_mvz.ravel(), strict=True)
    )
    return TrackSummary(
        ratio_mean=float(ratio.mean()),
        ratio_min=float(ratio.min()),
        ratio_max=float(ratio.max()),
        ratio_by_point=tuple(float(x) for x in ratio.mean(axis=-1)),
        p95_over_sigma=float(data.p95_over_sigma(sectioned=sectioned).mean()),
        spread_min=float(rel.min()),
        spread_max=float(rel.max()),
        n_above=int(np.sum(n_mvz > mean)),
        n_classes_differ=int(differ),
    )


def standard_summary(data: StandardSweep) -> StandardSummary:
    """The numbers of the standard-method section, computed from a sweep.

    Parameters
    ----------
    data : StandardSweep
        From :func:`standard_sweep_data`.

    Returns
    -------
    StandardSummary

    Examples
    --------
    >>> import railride as rr
    >>> from railride.results import standard_summary, standard_sweep_data
    >>> sw = standard_sweep_data(rr.PAPER_VEHICLE, [100.0, 200.0], n_realisations=20)
    >>> s = standard_summary(sw)
    >>> bool(s.stationary.ratio_max < 1), s.sectioned is None, s.n_cases
    (True, True, 6)
    """
    from railride.analysis import local_minima
    from railride.evidence import MERGE_KMH
    from railride.paper import threshold

    n_mvz = data.n_mvz()
    sigma_paper = n_mvz / (6.0 * norm.ppf(0.95))
    prominence = threshold("comfort-resolution").value
    fine, predicted, fine_mvz = data.fine_speed_kmh, data.predicted(), data.fine_n_mvz()
    minima = []
    for k, point in enumerate(rr.POINTS):
        if fine.size < 3:
            paper = std = band = np.empty(0)
        else:
            paper = local_minima(fine, fine_mvz[k], min_prominence=prominence, log=False).x
            std = local_minima(fine, predicted[k], min_prominence=prominence, log=False).x
            band = local_minima(fine, 6.0 * data.fine_p95_over_sigma[k].mean() * data.fine_sigma[k],
                                min_prominence=prominence, log=False).x  # fmt: skip
        minima.append(MinimaKept(point, *(tuple(float(x) for x in m) for m in (paper, std, band)), MERGE_KMH))
    gamma_mean = 6.0 * data.sigma * data.gamma_p95_over_sigma
    fine_ratio = predicted / fine_mvz
    return StandardSummary(
        n_speeds=int(data.speed_kmh.size),
        n_records=data.n_records,
        n_cases=int(n_mvz.size),
        duration_s=float(data.duration_s),
        gauss_factor=float(norm.ppf(0.95)),
        band_factor=float((data.sigma / sigma_paper).mean()),
        gamma_p95_over_sigma=float(data.gamma_p95_over_sigma.mean()),
        gamma_error=float(np.max(np.abs(data.mean() / gamma_mean - 1))),
        standard_error_max=float(
            max(
                np.max(data.standard_error(sectioned=s) / data.mean(sectioned=s))
                for s in [False] + [True] * (data.records_sectioned is not None)
            )
        ),
        stationary=_track_summary(data, False),
        sectioned=None if data.records_sectioned is None else _track_summary(data, True),
        fine_ratio_min=float(fine_ratio.min()),
        fine_ratio_max=float(fine_ratio.max()),
        fine_step_kmh=float(np.mean(np.diff(fine))) if fine.size > 1 else 0.0,
        minima=tuple(minima),
        prominence=prominence,
    )


# --------------------------------------------------------------------------- a rough stretch
@dataclass(frozen=True)
class RoughShare:
    """When an uneven track raises the standard's index and when it lowers it: a rough stretch of a share of the
    zone, at the same overall rms, against the stationary track.

    The zone's ``W`` windows are ``W`` equal sections; the rough stretch is the last ``k`` of them, ``contrast``
    times the amplitude of the others (:func:`railride.synthesis.section_envelope` scales both to the overall rms).

    Attributes
    ----------
    speed_kmh : float
    share : ndarray, shape (W,)
        ``k / W``, ``k = 1 … W``: the share of the zone that is rough (1: the stationary track again).
    contrast : ndarray, shape (C,)
        Amplitude of the rough stretch over that of the rest.
    ratio, ratio_error : ndarray, shape (C, 3, W)
        The mean over the records of ``N_MV(rough stretch) / N_MV(stationary)`` at C, B1, B2 (the same records),
        and its standard error.
    stationary : ndarray, shape (3,)
        The mean ``N_MV`` of the records on the stationary track.
    check_sections : tuple of tuple of float
        The tracks simulated in the time domain.
    check_share : ndarray, shape (J,)
        Share of the zone where each checked track is rougher than its overall rms.
    check_ratio, check_ratio_error : ndarray, shape (J, 3)
        The records' mean ratio on each checked track and its standard error.
    simulated_ratio : ndarray, shape (J, 3)
        The same from ``n_simulated`` time-domain records (:func:`railride.standard.standard_comfort_index`,
        the checked track and the stationary one on the same realisations).
    simulated_error : ndarray, shape (J, 3)
        The standard error of :attr:`simulated_ratio` were the records' model right: the records' standard
        deviation of one ratio over ``sqrt(n_simulated)`` (a few records estimate their own scatter too poorly
        to judge by it).
    simulated_stationary : ndarray, shape (3, n_simulated)
        The time-domain records' ``N_MV`` on the stationary track.
    wheelset_span_s : float
        Time the vehicle's wheelsets take to pass one point, ``2 (a_c + a_b) / V`` [s]: how far the simulated
        vehicle spreads a change of the track that the records' quasi-static model puts at one point.
    n_records, n_simulated, seed : int
    """

    speed_kmh: float
    share: NDArray[np.float64]
    contrast: NDArray[np.float64]
    ratio: NDArray[np.float64]
    ratio_error: NDArray[np.float64]
    stationary: NDArray[np.float64]
    check_sections: tuple[tuple[float, ...], ...]
    check_share: NDArray[np.float64]
    check_ratio: NDArray[np.float64]
    check_ratio_error: NDArray[np.float64]
    simulated_ratio: NDArray[np.float64]
    simulated_error: NDArray[np.float64]
    simulated_stationary: NDArray[np.float64]
    wheelset_span_s: float
    n_records: int
    n_simulated: int
    seed: int

    @property
    def top_share(self) -> float:
        """The share of the windows above their 95th percentile (``1 − 0.95``): a stretch no longer can be passed
        over."""
        return 1.0 - 0.95

    def _beyond(self, point: str, sign: float) -> list[NDArray[np.float64]]:
        k = rr.POINTS.index(point)
        change = sign * (self.ratio[:, k] - 1) - 2 * self.ratio_error[:, k]
        return [self.share[(change[c] > 0) & (self.share < 1)] for c in range(self.contrast.size)]

    def lowering(self, point: str = "C") -> list[NDArray[np.float64]]:
        """For each contrast, the shares of a rough stretch that lower the index at ``point``: ratio below 1 by more
        than two standard errors.

        Parameters
        ----------
        point : {"C", "B1", "B2"}

        Returns
        -------
        list of ndarray
        """
        return self._beyond(point, -1.0)

    def raising(self, point: str = "C") -> list[NDArray[np.float64]]:
        """For each contrast, the shares of a rough stretch that raise the index at ``point``: ratio above 1 by more
        than two standard errors.

        Parameters
        ----------
        point : {"C", "B1", "B2"}

        Returns
        -------
        list of ndarray
        """
        return self._beyond(point, +1.0)

    def check_z(self) -> NDArray[np.float64]:
        """``(simulated − records) / combined standard error`` of the ratio on each checked track, (J, 3)."""
        return (self.simulated_ratio - self.check_ratio) / np.hypot(self.simulated_error, self.check_ratio_error)

    @property
    def check_bound(self) -> float:
        """The bound the largest ``|check_z|`` stays below 95 % of the time were the records' model right
        (Bonferroni over the ``3 J`` differences, each normal)."""
        return float(norm.ppf(1 - 0.025 / max(1, self.check_ratio.size)))


def rough_stretch(k: int, contrast: float, windows: int = 60) -> tuple[float, ...]:
    """The sections of a zone of ``windows`` windows whose last ``k`` are ``contrast`` times as rough.

    Parameters
    ----------
    k : int
        Windows of the rough stretch, 1 to ``windows``.
    contrast : float
        Its amplitude over that of the rest, > 0.
    windows : int
        Windows of the zone (EN 12299: 60).

    Returns
    -------
    tuple of float
        One relative amplitude per window (:func:`railride.synthesis.section_envelope`).
    """
    n = _checks.whole_number("windows", windows, (1, 10**6))
    k = _checks.whole_number("k", k, (1, n))
    c = _checks.positive_scalar("contrast", contrast, "")
    return (1.0,) * (n - k) + (float(c),) * k


def rough_share_data(
    vehicle: rr.Vehicle,
    speed_kmh: float,
    track: str = "low",
    *,
    contrasts: Sequence[float] = (2.0, 3.0, 5.0),
    checks: Sequence[Sequence[float]] = (),
    n_realisations: int = SPECTRAL_RECORDS,
    n_simulated: int = 3,
    seed: int = 0,
    duration_s: float = 300.0,
) -> RoughShare:
    """The standard's index on a rough stretch of every share of the zone against the stationary track, at one speed.

    Records as in :func:`standard_sweep_data` (the same records on every track); each track of ``checks`` is also
    simulated in the time domain, ``n_simulated`` records on it and on the stationary track with the same seed.

    Parameters
    ----------
    vehicle : Vehicle
    speed_kmh : float
        The speed [km/h].
    track : {"low", "high"}
        Track quality (eq. 2).
    contrasts : sequence of float
        Amplitudes of the rough stretch over the rest, > 0.
    checks : sequence of sequences of float
        Tracks of sections (:func:`railride.synthesis.section_envelope`) to check in the time domain.
    n_realisations : int
        Records, 2 to 10 000.
    n_simulated : int
        Time-domain records per checked track, 2 to 1000.
    seed : int
        Seed of the records and of the time-domain records.
    duration_s : float
        The zone [s].

    Returns
    -------
    RoughShare

    Raises
    ------
    TypeError
        As :func:`standard_sweep_data`.
    ValueError
        As :func:`standard_sweep_data`; for a contrast that is not positive.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.results import rough_share_data
    >>> rs = rough_share_data(rr.PAPER_VEHICLE, 200.0, n_realisations=20)
    >>> rs.ratio.shape, rs.share[[0, -1]].tolist()
    ((3, 3, 60), [0.016666666666666666, 1.0])
    """
    speed = float(_checks.speed_kmh(_checks.scalar("speed_kmh", speed_kmh, "km/h")))
    n_rec = _records("n_realisations", n_realisations)
    n_sim = _checks.whole_number("n_simulated", n_simulated, (2, 1000))
    seed = _checks.whole_number("seed", seed, (0, _checks.MAX_SEED))
    c = np.atleast_1d(_checks.positive_array("contrasts", contrasts, "")).astype(float)
    lines = _record_lines(vehicle, np.array([speed]), track, duration_s, 40.0)
    n_win = int(round(lines.duration_s / WINDOW_S))
    tracks = [checked_sections(s, int(round(lines.duration_s / WINDOW_S))) for s in checks]
    per_window = int(round(WINDOW_S * lines.fs_hz)) // _BLOCK
    blocks = _block_mean_squares(lines, 0, n_rec, seed)
    stationary, _ = _indices(blocks, None, per_window)  # (3, R)

    def ratio(sections: Sequence[float]) -> NDArray[np.float64]:
        return _indices(blocks, _section_blocks(vehicle, speed, sections, lines), per_window)[0] / stationary

    each = np.array([[ratio(rough_stretch(k, x, n_win)) for k in range(1, n_win + 1)] for x in c])  # (C, W, 3, R)
    checked = [ratio(s) for s in tracks]
    sim = [standard_comfort_index(vehicle, speed, track, seed=seed, n_realisations=n_sim, duration_s=lines.duration_s,
                                  sections=s) for s in [None, *tracks]]  # fmt: skip
    sim_n = [np.stack([getattr(run, k) for k in rr.POINTS]) for run in sim]  # (3, n_sim) each
    sim_r = [n / sim_n[0] for n in sim_n[1:]]

    def share(sections: Sequence[float]) -> float:
        g = section_envelope(np.linspace(0.0, 1.0, 6000, endpoint=False), sections, 1.0)[0]
        return float(np.mean(g > 1.0))

    def stack(values: list[NDArray[np.float64]], fn) -> NDArray[np.float64]:
        return np.array([fn(v) for v in values]).reshape(len(values), 3)

    return RoughShare(
        speed_kmh=speed,
        share=np.arange(1, n_win + 1) / n_win,
        contrast=c,
        ratio=np.moveaxis(each.mean(axis=-1), 1, 2),
        ratio_error=np.moveaxis(each.std(axis=-1, ddof=1) / np.sqrt(n_rec), 1, 2),
        stationary=stationary.mean(axis=-1),
        check_sections=tuple(tracks),
        check_share=np.array([share(s) for s in tracks]),
        check_ratio=stack(checked, lambda r: r.mean(axis=-1)),
        check_ratio_error=stack(checked, lambda r: r.std(axis=-1, ddof=1) / np.sqrt(n_rec)),
        simulated_ratio=stack(sim_r, lambda r: r.mean(axis=-1)),
        simulated_error=stack(checked, lambda r: r.std(axis=-1, ddof=1) / np.sqrt(n_sim)),
        simulated_stationary=sim_n[0],
        wheelset_span_s=2 * (vehicle.a_c + vehicle.a_b) / (speed * _checks.KMH),
        n_records=n_rec,
        n_simulated=n_sim,
        seed=seed,
    )


ROUGH_STRETCH = (1.0,) * 9 + (3.0,)
"""Relative amplitudes of the sectioned track of the chapter: a zone of ten equal sections, the last three times
as rough as the others (the same overall rms as the stationary track: :func:`railride.synthesis.section_envelope`)."""
