"""The EN 12299 standard method in the time domain: N_MV = 6 a_P95 from 5-s rms values.

The paper evaluates comfort with a Gaussian shortcut, ``N_MVZ = 6 Phi⁻¹(0.95) sigma``
(eqs. 26–27). EN 12299 defines the index differently: the weighted
carbody acceleration is recorded over a 5-minute zone, its rms is taken over each
of the 60 consecutive 5-s windows, and ``N_MV = 6 a_P95`` with ``a_P95`` the 95th
percentile of those 60 values. This module computes that definition directly:

1. **Track.** A seeded realisation of the irregularity of eq. (2), periodic over the
   record: ``eta(t) = sum_k Re(c_k exp(i omega_k t))`` at the frequencies
   ``f_k = k / T`` (``T`` the record length) up to ``f_max_hz``. In the paper's
   convention (``sigma² = (1/pi) ∫ G d omega``, :mod:`railride.track`) the one-sided
   PSD per Hz is ``2 G``, so ``E|c_k|² = 2 · 2G(omega_k) · Δf``; the coefficients are
   circular complex Gaussian (a stationary Gaussian process), or of fixed modulus and
   random phase (``random_amplitudes=False``).
2. **Wheelsets.** ``z_wj(t) = eta(V t + d_j)`` (eq. 1) with ``d_j`` =
   :attr:`Vehicle.wheelset_offsets`: an exact fractional delay, the phase factor
   ``exp(i omega_k d_j / V)`` on each line. The input velocities are ``i omega_k``
   times the same spectrum (exact, no numerical differentiation).
3. **Vehicle.** The 7-DOF equations ``M p'' + C p' + K p = P z_w' + R z_w`` (eq. 17)
   as a state space with state ``(p, p')`` and inputs ``(z_w, z_w')``, discretised
   exactly for inputs that are linear between samples (first-order hold,
   :func:`scipy.signal.cont2discrete`; a zero-order hold would delay the input by
   half a sample, a phase error of ``pi f / fs``). The discrete system is
   diagonalised, and each mode, a first-order recursion, runs through
   :func:`scipy.signal.lfilter`. The record is the **periodic steady state**: the
   track repeats with period ``T``, and the initial modal state is the one that
   makes the response periodic too (closed form), so no run-in is discarded and no
   transient remains.
4. **Weighting.** ``W_ab`` (eqs. 20–21) as a digital filter: the bilinear transform
   of the analog zeros, poles and gain, prewarped at ``prewarp_hz``, run as
   second-order sections from the periodic state (the filter is first run over the
   tail of the record, long enough for its slowest pole to decay below 1e-15).
5. **Index.** 5-s rms values over the record, their 95th percentile
   (:func:`percentile_95`), ``N_MV = 6 a_P95`` (the partial vertical index).

The accuracy of the digitisation is stated, not assumed: with the defaults (400 Hz,
prewarp 12 Hz) the digital ``W_ab`` is within 0.4 % of ``weighting_gain`` over
0.4–20 Hz (:class:`DigitalWeighting` carries the measured maximum), and the hold
attenuates a harmonic at ``f`` by ``sinc²(f / fs)`` (0.13 % at 8 Hz).

The method keeps the rules of the other comfort paths (the vehicle accepted as by
:func:`railride.comfort_index`, the track's spectral lines as fine as any comfort grid),
stays within the memory budget (:data:`MAX_RECORD_SAMPLES`, :data:`MAX_TOTAL_SAMPLES`),
reports the sampling uncertainty of one record's ``N_MV`` with the value
(:attr:`StandardComfort.spread`), and can run on a non-stationary track of sections of
different quality (:func:`section_envelope`). There ``a_P95 / sigma`` leaves its stationary
value in either direction at the same overall rms: a rough stretch longer than the windows
above the 95th percentile (5 % of the zone) raises it, a shorter one can lower it, since the
percentile passes over it among windows the same overall rms has made smoother (the trust
chapter computes both). The stationary Gaussian case bounds the index neither way.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.stats import gamma

import railride as rr
from railride import _checks
from railride._checks import flag, positive_scalar, whole_number
from railride.response import accepted_vehicle, band_integrals, resolved_transfer
from railride.simulation import apply_weighting, carbody_acceleration, digital_weighting, discrete_vehicle
from railride.synthesis import (
    WINDOW_S,
    ZONE_S,
    checked_sections,
    line_count,
    record_samples,
    section_envelope,
    synthesis_period,
    wheelset_inputs,
)
from railride.track import track_coefficient

SIGMA_STEP_HZ = 0.01
"""Starting step of the grid of :func:`weighted_sigma` and :func:`window_statistics` for a vehicle [Hz] (refined
and verified by halving, as every grid; fine enough for the autocovariance over a 5-s window)."""
SPREAD_RECORDS = 50
"""Records of the spectral model behind the predicted sampling spread of N_MV (its own precision about 10 %)."""


# --------------------------------------------------------------------------- statistics
def window_rms(a: ArrayLike, fs_hz: float, window_s: float = WINDOW_S) -> NDArray[np.float64]:
    """RMS over consecutive, non-overlapping windows of ``window_s`` (last axis = time).

    Parameters
    ----------
    a : array_like, shape (..., n)
        Sampled records.
    fs_hz : float
        Sample rate [Hz].
    window_s : float
        Window length [s] (EN 12299: 5 s).

    Returns
    -------
    ndarray, shape (..., n_windows)

    Raises
    ------
    ValueError
        If the record is not a whole number of windows, or a window is not a
        whole number of samples.
    """
    x = _checks.real_array("a", a, "m/s²", copy=False)
    fs = positive_scalar("fs_hz", fs_hz, "Hz")
    w = positive_scalar("window_s", window_s, "s")
    m = int(round(w * fs))
    if m < 1 or abs(m - w * fs) > 1e-6 * max(1.0, w * fs):
        raise ValueError(f"window_s * fs_hz must be a whole number of samples, got {w!r} s at {fs!r} Hz")
    if x.shape[-1] % m:
        raise ValueError(
            f"the record ({x.shape[-1]} samples) is not a whole number of {w:g}-s windows ({m} samples); "
            "partial windows are not used by EN 12299"
        )
    return np.sqrt(np.mean(x.reshape(*x.shape[:-1], -1, m) ** 2, axis=-1))


def percentile_95(values: ArrayLike, method: str = "linear") -> NDArray[np.float64] | float:
    """95th percentile over the last axis.

    The default ``"linear"`` interpolates between order statistics at rank
    ``0.95 (n − 1)`` (Hyndman–Fan type 7, numpy's default): for the 60 windows of a
    5-minute zone, ``x_(57) + 0.05 (x_(58) − x_(57))`` with ``x_(i)`` the ``i``-th
    smallest. EN 12299 asks for the 95th percentile of the 60 values without
    fixing the interpolation; any of :func:`numpy.percentile`'s methods can be
    given (``"inverted_cdf"``: the 57th smallest value).

    Parameters
    ----------
    values : array_like, shape (..., n)
        The values (e.g. 5-s rms values), finite.
    method : str
        Interpolation method of :func:`numpy.percentile`.

    Returns
    -------
    float or ndarray, shape values.shape[:-1]

    Raises
    ------
    ValueError
        If there is no value or a value is not finite.
    """
    x = _checks.real_array("values", values, "", allow_empty=True, copy=False)
    if x.ndim < 1 or x.shape[-1] < 1 or not np.all(np.isfinite(x)):
        raise ValueError("percentile_95 needs at least one value, all finite")
    return np.percentile(x, 95.0, axis=-1, method=method)


def checked_zone(zone_s: object, window_s: float = WINDOW_S) -> tuple[float, int]:
    """A zone length [s] and its number of windows: a whole number (within 1e-9) of ``window_s``, at least one.
    Checked once here, for :func:`zone_indices` and for the callers that refuse a zone before any work."""
    zone = positive_scalar("zone_s", zone_s, "s")
    per_zone = int(round(zone / window_s))
    if per_zone < 1 or abs(zone / window_s - per_zone) > 1e-9:
        raise ValueError(f"zone_s must be a whole number of {window_s:g}-s windows, got {zone!r} s")
    return zone, per_zone


def zone_indices(
    a_weighted: ArrayLike, fs_hz: float, zone_s: float, window_s: float = WINDOW_S
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """EN 12299's statistic of a weighted acceleration: its 5-s rms values and ``6 a_P95`` of each complete zone.

    The one chain behind every index of the standard method: the synthesised records of
    :func:`standard_comfort_index` (one zone each), a measured ride (:func:`railride.ride.ride_comfort`) and a
    measured profile (:func:`railride.profile.profile_comfort`). The record is cut into consecutive windows of
    ``window_s`` (:func:`window_rms`; a partial window at the end is not used), the windows into consecutive zones
    of ``zone_s`` (a partial zone at the end is not used), and each zone gives ``6 a_P95``
    (:func:`percentile_95`, the partial index ``N_MV`` of eq. 19 for a vertical acceleration weighted by
    ``W_ab``; for a horizontal one weighted by ``W_ad``, the term ``6 a_P95`` of eq. 18).

    Parameters
    ----------
    a_weighted : array_like, shape (..., n)
        Weighted acceleration [m/s²], sampled at ``fs_hz``.
    fs_hz : float
        Sample rate [Hz].
    zone_s : float
        Zone length [s], a whole number of windows (EN 12299: 300 s).
    window_s : float
        Window length [s] (EN 12299: 5 s).

    Returns
    -------
    rms_5s : ndarray, shape (..., n_windows)
        The rms of every complete window [m/s²].
    n_mv : ndarray, shape (..., n_zones)
        ``6 a_P95`` of every complete zone.

    Raises
    ------
    ValueError
        If ``zone_s`` is not a whole number of windows, a window not a whole number of samples, or the record
        holds no complete zone.

    Examples
    --------
    >>> import numpy as np
    >>> from railride.standard import zone_indices
    >>> rms, n_mv = zone_indices(np.r_[np.ones(20), 2 * np.ones(20)], fs_hz=2.0, zone_s=10.0)
    >>> rms.tolist(), n_mv.tolist()  # two zones of two windows each
    ([1.0, 1.0, 2.0, 2.0], [6.0, 12.0])
    """
    x = _checks.real_array("a_weighted", a_weighted, "m/s²", copy=False)
    fs = positive_scalar("fs_hz", fs_hz, "Hz")
    w = positive_scalar("window_s", window_s, "s")
    zone, per_zone = checked_zone(zone_s, w)
    m = int(round(w * fs))
    rms5 = window_rms(x[..., : (x.shape[-1] // max(m, 1)) * m], fs, w)
    n_zones = rms5.shape[-1] // per_zone
    if n_zones < 1:
        raise ValueError(
            f"the record ({x.shape[-1] / fs:g} s) holds no complete zone of {zone:g} s ({per_zone} windows of {w:g} s)"
        )
    zones = rms5[..., : n_zones * per_zone].reshape(*rms5.shape[:-1], n_zones, per_zone)
    return rms5, 6.0 * percentile_95(zones)


def _wab2(f_hz: NDArray[np.float64]) -> NDArray[np.float64]:
    return rr.weighting_gain(f_hz, "ab") ** 2


def _weight_squared(weighting: object) -> Callable[[NDArray[np.float64]], NDArray[np.float64]]:
    """``|W_ab|²`` of ``weighting`` as a function of the frequency [Hz] (EN 12299's: :func:`_wab2`)."""
    if not isinstance(weighting, rr.WeightingConstants):
        raise TypeError(f"weighting must be a WeightingConstants, got {type(weighting).__name__}")
    if weighting == rr.EN12299_WB:
        return _wab2
    return lambda f_hz: rr.weighting_gain(f_hz, "ab", weighting) ** 2


def _weighted_mean_square(
    model: rr.Vehicle | rr.PointTransfer,
    speeds: NDArray[np.float64],
    track: str,
    band_hz: object,
    what: str,
    weighting: rr.WeightingConstants = rr.EN12299_WB,
) -> tuple[rr.PointTransfer, NDArray[np.float64], tuple[float, float]]:
    """The transfer and ``(1/pi) ∫_band G |H_ab|² d omega`` per (flattened) speed and point, on a checked grid.

    A vehicle is solved on the grid of :func:`railride.response.resolved_transfer` (refined and verified by
    halving, from :data:`SIGMA_STEP_HZ`); a transfer is checked against the same a-priori rules as in
    :func:`railride.comfort_index` (every mode damped, resonances and delay ripple resolved).
    """
    if not isinstance(band_hz, (tuple, list)) or len(band_hz) != 2:
        raise TypeError(f"band_hz must be a pair (lower, upper) in Hz, got {_checks.show(band_hz)}")
    band = _checks.band("band_hz", *band_hz)
    w2 = _weight_squared(weighting)
    if isinstance(model, rr.Vehicle):
        transfer, ms = resolved_transfer(model, [band] * 3, speeds, SIGMA_STEP_HZ, w2, what, track)
        return transfer, ms, band
    if not isinstance(model, rr.PointTransfer):
        raise TypeError(f"model must be a Vehicle or a PointTransfer, got {type(model).__name__}")
    remedy = "pass the vehicle itself, or solve the transfer on railride.comfort_grid(vehicle=vehicle, speed_kmh=...)"
    ms = band_integrals(model, speeds, track, [band] * 3, w2(model.f_hz), what, remedy)
    return model, ms.reshape(-1, 3), band


def weighted_sigma(
    model: rr.Vehicle | rr.PointTransfer, speed_kmh: ArrayLike, track: str = "low", *, band_hz: tuple[float, float]
) -> NDArray[np.float64]:
    """Spectral rms of the ``W_ab``-weighted acceleration at C, B1, B2 over ``band_hz`` [m/s²].

    ``sqrt((1/pi) ∫ G_k |H_ab|² d omega)`` by the trapezoid rule over the band; the same integrand as
    eqs. (26)–(27) without the factor ``6 Phi⁻¹(0.95)``, and the same accuracy rules: a vehicle is solved on a
    grid built and verified for it, a transfer is refused unless its grid resolves the response.

    Parameters
    ----------
    model : Vehicle or PointTransfer
        A vehicle, or a transfer solved on a grid that has the band edges as nodes.
    speed_kmh : float or array
        Running speed(s) [km/h].
    track : {"low", "high"}
        Track quality (eq. 2).
    band_hz : (float, float)
        Integration band [Hz].

    Returns
    -------
    ndarray, shape speed.shape + (3,)

    Raises
    ------
    TypeError
        For a model that is neither a Vehicle nor a PointTransfer, or a band that is not a pair.
    ValueError
        For a bad band, speed or track, an undamped mode, or a transfer whose grid does not resolve the response.
    """
    speeds = _checks.speed_kmh(speed_kmh)
    _, ms, _ = _weighted_mean_square(model, speeds, track, band_hz, "the weighted rms")
    return np.sqrt(ms).reshape(speeds.shape + (3,))


@dataclass(frozen=True)
class WindowStatistics:
    """Predicted scatter of the window mean square of a stationary Gaussian signal, from its spectrum.

    Attributes
    ----------
    sigma : ndarray
        RMS of the signal [m/s²].
    cv_mean_square : ndarray
        Coefficient of variation of the mean square over one window.
    p95_over_sigma : ndarray
        95 % quantile of the window rms over ``sigma``, with the mean square taken
        Gamma-distributed with the exact mean and variance (Satterthwaite).
    """

    sigma: NDArray[np.float64]
    cv_mean_square: NDArray[np.float64]
    p95_over_sigma: NDArray[np.float64]


def window_statistics(
    model: rr.Vehicle | rr.PointTransfer,
    speed_kmh: ArrayLike,
    track: str = "low",
    *,
    band_hz: tuple[float, float],
    window_s: float = WINDOW_S,
    q: float = 0.95,
    weighting: rr.WeightingConstants = rr.EN12299_WB,
) -> WindowStatistics:
    """How the 5-s rms values of the weighted acceleration scatter about sigma, from the spectrum alone.

    For a zero-mean Gaussian signal with autocovariance ``R(tau)``, the mean square over
    a window ``T`` has mean ``sigma²`` and variance
    ``(4/T) ∫_0^T (1 − tau/T) R(tau)² d tau``; ``R(tau) = ∫ S(f) cos(2 pi f tau) df`` with
    ``S = 2 G |H_ab|²`` the one-sided PSD per Hz of the weighted acceleration
    (paper convention, :mod:`railride.track`). A Gamma law with that mean and
    variance gives the quantile. This explains, without simulation, why
    ``a_P95`` is far below ``Phi⁻¹(0.95) sigma``: the window rms scatters by
    the square root of the narrow spread of an average over many periods, not
    like one instantaneous Gaussian value.

    It describes one window; the spread of ``N_MV`` over records also depends on how neighbouring windows
    are correlated (for a lightly damped vehicle, strongly): that is what
    :attr:`StandardComfort.spread` predicts.

    Parameters
    ----------
    model : Vehicle or PointTransfer
        A vehicle (solved on a grid built and verified for it), or a transfer solved on a grid that has the
        band edges as nodes and resolves the response (checked).
    speed_kmh : float or array
        Running speed(s) [km/h].
    track : {"low", "high"}
        Track quality (eq. 2).
    band_hz : (float, float)
        Band of the signal [Hz].
    window_s : float
        Window length [s].
    q : float
        Quantile, between 0 and 1.
    weighting : WeightingConstants
        The constants of ``W_ab`` (EN 12299's by default).

    Returns
    -------
    WindowStatistics
        Arrays of shape ``speed.shape + (3,)``.

    Raises
    ------
    TypeError
        For a model that is neither a Vehicle nor a PointTransfer, or a number of the wrong type.
    ValueError
        For an invalid band, window, quantile, speed or track, an undamped mode, or an unresolved grid.
    """
    t_w = positive_scalar("window_s", window_s, "s")
    qq = _checks.scalar("q", q, "")
    if not 0 < qq < 1:
        raise ValueError(f"q must be between 0 and 1, got {q!r}")
    speeds = _checks.speed_kmh(speed_kmh)
    transfer, _, band = _weighted_mean_square(model, speeds, track, band_hz, "the window statistics", weighting)
    f = transfer.f_hz
    from railride.response import band_weights

    _checks.evaluations(speeds.size, f.size * 4, "the window statistics")
    w = band_weights(f, *band) * _weight_squared(weighting)(f) / np.pi  # per rad/s -> one-sided, with d omega
    psd = rr.acceleration_psd(transfer, speeds, track) * w  # (..., 3, n_f): sigma² = sum over f
    tau = np.linspace(0.0, t_w, 1001)
    block = max(1, 2**22 // tau.size)  # frequency nodes per cosine table (at most 32 MB)
    r = sum(
        psd[..., i : i + block] @ np.cos(2 * np.pi * np.outer(f[i : i + block], tau)) for i in range(0, f.size, block)
    )  # (..., 3, n_tau): R(tau)
    var, quantile = gamma_rms_quantile(r, tau, t_w, qq)
    ms = r[..., 0]
    return WindowStatistics(np.sqrt(ms), np.sqrt(var) / ms, quantile)


def gamma_rms_quantile(
    r: NDArray[np.float64], tau: NDArray[np.float64], window_s: float, q: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """From the autocovariance ``R(tau)`` of a signal on ``tau`` = 0 … ``window_s`` (last axis): the variance of
    its mean square over a window, ``(4/T) ∫_0^T (1 − tau/T) R(tau)² d tau``, and the ``q`` quantile of the
    window's rms over ``sigma = sqrt(R(0))`` by the Gamma law of that mean and variance (Satterthwaite)."""
    var = 4.0 / window_s * np.trapezoid((1 - tau / window_s) * r**2, tau, axis=-1)
    k = r[..., 0] ** 2 / var
    return var, np.sqrt(gamma.ppf(q, k) / k)


# --------------------------------------------------------------------------- the index
@dataclass(frozen=True)
class StandardComfort:
    """EN 12299 partial vertical index by the standard method, per speed and realisation, with its uncertainty.

    Shapes: ``S`` is the shape of ``speed_kmh`` (``()`` for one speed), ``R`` the
    number of realisations, ``W`` the number of 5-s windows.

    Attributes
    ----------
    speed_kmh : float or ndarray, shape S
    C, B1, B2 : ndarray, shape S + (R,)
        ``N_MV = 6 a_P95`` at each point.
    spread : ndarray, shape S + (3,)
        The sampling uncertainty of one record's N_MV at C, B1, B2: its standard deviation over track
        realisations, predicted from the spectrum (:data:`SPREAD_RECORDS` records of the weighted acceleration
        synthesised from its line spectrum, the same model as the record; see :func:`standard_comfort_index`).
    rms_5s : ndarray, shape S + (R, 3, W)
        The 5-s rms values of the weighted acceleration [m/s²], points C, B1, B2.
    rms : ndarray, shape S + (R, 3)
        RMS of the weighted acceleration over the whole zone [m/s²].
    sigma : ndarray, shape S + (3,)
        The spectral rms over the same band as the synthesis, ``band_hz``: the sum over the record's spectral
        lines of the weighted PSD, i.e. the expected rms of the record [m/s²], the like-for-like check of ``rms``
        (for a track of ``sections``, its overall rms).
    band_hz : tuple of float
        Band of the synthesised track, first to last spectral line [Hz].
    track, seed, duration_s, fs_hz : as given
    synthesis_s : float
        Period of the synthesised track [s]: ``duration_s``, or a multiple of it when the lines ``1 / duration_s``
        apart were too coarse for a sharp resonance (the zone is then the first ``duration_s`` of it).
    sections : tuple of float or None
        Relative amplitudes of the track sections (a non-stationary track), or ``None`` (stationary).
    weighting_error : float
        Largest gain error of the digital ``W_ab`` over 0.4–20 Hz.
    """

    speed_kmh: float | NDArray[np.float64]
    C: NDArray[np.float64]
    B1: NDArray[np.float64]
    B2: NDArray[np.float64]
    spread: NDArray[np.float64]
    rms_5s: NDArray[np.float64]
    rms: NDArray[np.float64]
    sigma: NDArray[np.float64]
    band_hz: tuple[float, float]
    track: str
    seed: int
    duration_s: float
    fs_hz: float
    synthesis_s: float
    sections: tuple[float, ...] | None
    weighting_error: float

    def as_dict(self) -> dict[str, float | list[float]]:
        """``{"C": …, "B1": …, "B2": …}``: a number for one realisation, else a list, per speed.

        Returns
        -------
        dict
            Plain Python numbers or lists (for JSON).
        """
        out = {}
        for k in rr.POINTS:
            v = np.asarray(getattr(self, k))
            out[k] = (v[..., 0] if v.shape[-1] == 1 else v).tolist()
        return out

    def spread_dict(self) -> dict[str, float | list[float]]:
        """``{"C": …, "B1": …, "B2": …}``: the predicted standard deviation of one record's N_MV (for JSON).

        Returns
        -------
        dict
            A number per point for one speed, a list for several.
        """
        return {k: np.asarray(self.spread[..., j]).tolist() for j, k in enumerate(rr.POINTS)}

    @property
    def p95_over_sigma(self) -> NDArray[np.float64]:
        """``a_P95 / sigma`` per speed, realisation and point, shape S + (R, 3): about 1.23 on a stationary track."""
        n_mv = np.stack([np.asarray(getattr(self, k)) for k in rr.POINTS], axis=-1)  # S + (R, 3)
        return n_mv / 6.0 / np.asarray(self.sigma)[..., None, :]


def _progress(iterable, total: int, progress: bool | None):
    tty = sys.stderr is not None and sys.stderr.isatty()
    show = (total > 1 and tty) if progress is None else progress
    if not show or sys.stderr is None:
        return iterable
    from tqdm import tqdm

    return tqdm(iterable, total=total, desc="standard method", unit="speed", file=sys.stderr)


def _point_positions(vehicle: rr.Vehicle) -> NDArray[np.float64]:
    """Positions of C, B1, B2 ahead of the carbody centre [m]."""
    return np.array([0.0, vehicle.a_c, -vehicle.a_c])


def _spread_draws(n_lines: int, seed: int, random_amplitudes: bool) -> NDArray[np.complex128]:
    """The unit draws of the :data:`SPREAD_RECORDS` records of the spectral model, ``E|u|² = 1``: seeds
    ``[seed, r, 1]``, independent of the realisations ``[seed, r]``, the same at every speed."""
    u = np.empty((SPREAD_RECORDS, n_lines), dtype=complex)
    for r in range(SPREAD_RECORDS):
        rng = np.random.default_rng([seed, r, 1])
        if random_amplitudes:
            u[r] = (rng.standard_normal(n_lines) + 1j * rng.standard_normal(n_lines)) / np.sqrt(2.0)
        else:
            u[r] = np.exp(2j * np.pi * rng.random(n_lines))
    return u


def _spread(
    line_ms: NDArray[np.float64],
    draws: NDArray[np.complex128],
    synthesis_s: float,
    zone_s: float,
    f_max_hz: float,
    fs_hz: float,
    envelope: Callable[[NDArray[np.float64]], NDArray[np.float64]] | None,
) -> NDArray[np.float64]:
    """Standard deviation of ``6 a_P95`` over the records of the weighted acceleration synthesised from ``draws``.

    ``line_ms`` (3, L) is the mean square each spectral line ``k / synthesis_s`` adds to the weighted
    acceleration at C, B1, B2 (``2 G |H_ab omega² H_k|² / synthesis_s``). Each record is one inverse FFT per
    point, sampled at 4 ``f_max`` (whole samples per window: the mean square of a window of a signal
    band-limited to ``f_max`` needs no more) unless ``fs_hz`` is lower, multiplied by ``envelope(t)`` (3, n) for a
    track of sections, and analysed over the zone as the time-domain record is.
    """
    per_window = int(np.ceil(4 * f_max_hz * WINDOW_S - 1e-9))
    fs = min(fs_hz, per_window / WINDOW_S)
    n = int(round(synthesis_s * fs))
    zone = int(round(zone_s * fs))
    n_lines = line_ms.shape[-1]
    amp = np.sqrt(2.0 * line_ms) * n / 2  # a line Re(c e^{i w t}) of mean square |c|² / 2 is the bin n c / 2
    scale = None if envelope is None else envelope(np.arange(n) / fs)
    values = np.empty((draws.shape[0], 3))
    batch = max(1, 2**22 // (3 * n))  # records per inverse FFT (about 100 MB of spectra)
    for start in range(0, draws.shape[0], batch):
        u = draws[start : start + batch]
        spec = np.zeros((u.shape[0], 3, n // 2 + 1), dtype=complex)
        spec[:, :, 1 : n_lines + 1] = amp * u[:, None, :]
        a = np.fft.irfft(spec, n=n, axis=-1)
        if scale is not None:
            a *= scale
        values[start : start + u.shape[0]] = zone_indices(a[..., :zone], fs, zone_s)[1][..., 0]
    return values.std(axis=0, ddof=1)


def standard_comfort_index(
    vehicle: rr.Vehicle,
    speed_kmh: ArrayLike,
    track: str = "low",
    *,
    seed: int = 0,
    duration_s: float = ZONE_S,
    n_realisations: int = 1,
    fs_hz: float = 400.0,
    f_max_hz: float = 40.0,
    random_amplitudes: bool = True,
    sections: Sequence[float] | None = None,
    progress: bool | None = None,
) -> StandardComfort:
    """Partial vertical comfort index ``N_MV = 6 a_P95`` at C, B1, B2 by the EN 12299 standard method.

    See the module docstring for the steps. Unlike eqs. (26)–(27), the whole
    weighted signal counts (the synthesised band is ``1/T`` to ``f_max_hz``; the
    paper integrates 0.5–10 Hz at C and 0.5–20 Hz at B1, B2), and the 95th
    percentile is that of the 5-s rms values, not ``Phi⁻¹(0.95)`` times the rms.

    **The rules of the other methods.** The vehicle must be accepted as for
    :func:`railride.comfort_index` (every mode damped above 0.001, refused in the same words). The record is
    periodic, so its track is a line spectrum ``k / T``: those lines are the grid of the record's spectrum and
    must pass the rules of every comfort grid (:func:`railride.response.grid_problem`: 4 lines across the
    half-power width of every resonance above the weighting's 0.4 Hz corner, 4 per ripple period of the
    wheelset delays). If they are too far apart, the track is synthesised over 2, 4, … times the zone and the
    zone is its first ``duration_s`` (:attr:`StandardComfort.synthesis_s`); the Table 1 vehicle needs none of it.

    **Its uncertainty.** One record's N_MV is random: it depends on the track realisation. With the value,
    :attr:`StandardComfort.spread` gives its standard deviation over realisations, predicted by synthesising
    :data:`SPREAD_RECORDS` records of the weighted acceleration directly from its line spectrum (the same
    Gaussian model, in the frequency domain, some 20 times cheaper than the vehicle simulation) and taking the
    spread of their ``6 a_P95``. This keeps what a formula for one window (:func:`window_statistics`, Gamma
    distributed window mean squares) leaves out: neighbouring 5-s windows are correlated, strongly for a lightly
    damped vehicle, where the independent-window prediction falls to about half the observed spread. The tests
    compare the prediction with the spread over seeds 0–9.

    **A non-stationary track.** ``sections`` divides the zone into equal sections of different quality
    (:func:`section_envelope`, scaled to the track's overall rms): the 5-s rms values then follow the sections,
    and ``a_P95 / sigma`` leaves its stationary value of about 1.23: up where the rough sections cover more of the
    zone than the 5 % of windows above the percentile, possibly down where they cover less. For the spread the
    sections multiply the weighted acceleration at each point (C, B1, B2 at ``0, ±a_c``): a quasi-static
    approximation, close when a transition is long against the wheelbase.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (Table 1).
    speed_kmh : float or 1-D array
        Running speed(s) [km/h].
    track : {"low", "high"}
        Track quality (eq. 2).
    seed : int
        Non-negative seed; realisation ``r`` draws from ``default_rng([seed, r])``,
        the same numbers at every speed (common random numbers).
    duration_s : float
        Length of the zone [s]: at least 5 s and a whole number of 5-s windows
        (EN 12299: 300 s, 60 windows).
    n_realisations : int
        Independent track realisations per speed (1 to 1000).
    fs_hz, f_max_hz : float
        Sample rate and highest synthesised frequency [Hz].
    random_amplitudes : bool
        Gaussian line amplitudes (True) or random phases only (False).
    sections : sequence of float, optional
        Relative amplitudes of equal sections of the zone (a non-stationary track); ``None``: stationary.
    progress : bool or None
        Show a tqdm progress bar over the speeds; ``None``: only for several
        speeds and when stderr is a terminal.

    Returns
    -------
    StandardComfort

    Raises
    ------
    TypeError
        For a vehicle that is not a ``Vehicle``, or an argument of the wrong type (a bool, string, ``Decimal``
        or ``None`` for a number; a float or bool seed; a string for a flag).
    ValueError
        For a vehicle the comfort index refuses (an undamped mode), a speed out of range, an unknown track,
        a seed that is negative, a duration below 5 s or not a whole number of 5-s windows, a number of
        realisations outside 1–1000, a sample rate too low for the digital weighting (see
        :func:`digital_weighting`), or a call beyond the memory budget (:data:`MAX_RECORD_SAMPLES` per record,
        :data:`MAX_TOTAL_SAMPLES` in all).

    Examples
    --------
    >>> import railride as rr
    >>> from railride.standard import standard_comfort_index
    >>> res = standard_comfort_index(rr.PAPER_VEHICLE, 250.0, duration_s=60.0)
    >>> res.C.shape, res.rms_5s.shape
    ((1,), (1, 3, 12))
    """
    vehicle = accepted_vehicle(vehicle)
    speeds = _checks.speed_kmh(speed_kmh)
    if speeds.ndim > 1:
        raise ValueError(f"speed_kmh must be a number or a one-dimensional array, got shape {speeds.shape}")
    track_coefficient(track)
    seed = whole_number("seed", seed, (0, _checks.MAX_SEED))
    n_real = whole_number("n_realisations", n_realisations, (1, 1000))
    random_amplitudes = flag("random_amplitudes", random_amplitudes)
    if progress is not None:
        progress = flag("progress", progress)
    dur, fs, n = record_samples(duration_s, fs_hz)
    if dur < WINDOW_S - 1e-9:
        raise ValueError(f"duration_s must be at least {WINDOW_S:g} s (one window), got {dur!r}")
    if abs(dur / WINDOW_S - round(dur / WINDOW_S)) > 1e-9:
        raise ValueError(
            f"duration_s must be a whole number of {WINDOW_S:g}-s windows, got {dur!r} s "
            "(EN 12299 uses no partial window)"
        )
    n_win = int(round(dur / WINDOW_S))
    amps = checked_sections(sections, n_win)
    fmax = positive_scalar("f_max_hz", f_max_hz, "Hz")
    weighting = digital_weighting(fs)
    flat = np.atleast_1d(speeds)
    synthesis, line_ms, ms = synthesis_period(vehicle, flat, track, dur, fs, fmax, n_real)
    model = discrete_vehicle(vehicle, fs)
    draws = _spread_draws(line_ms.shape[-1], seed, random_amplitudes)
    rms5 = np.empty((flat.size, n_real, 3, n_win))
    n_mv = np.empty((flat.size, n_real, 3))
    rms = np.empty((flat.size, n_real, 3))
    spread = np.empty((flat.size, 3))
    positions = _point_positions(vehicle)
    for i in _progress(range(flat.size), flat.size, progress):
        v = float(flat[i]) * _checks.KMH

        def envelope(t: NDArray[np.float64], v: float = v) -> NDArray[np.float64]:
            return section_envelope(v * t + positions[:, None], amps, v * dur)[0]  # at C, B1, B2

        for r in range(n_real):
            inputs = wheelset_inputs(
                vehicle,
                float(flat[i]),
                track,
                seed=seed,
                realisation=r,
                duration_s=synthesis,
                fs_hz=fs,
                f_max_hz=fmax,
                random_amplitudes=random_amplitudes,
                sections=amps,
                zone_s=dur,
            )
            aw = apply_weighting(carbody_acceleration(model, inputs), weighting)[:, :n]  # the zone
            rms5[i, r], zone_mv = zone_indices(aw, fs, dur)  # the record is one zone
            n_mv[i, r] = zone_mv[:, 0]
            rms[i, r] = np.sqrt(np.mean(aw**2, axis=-1))
        spread[i] = _spread(line_ms[i], draws, synthesis, dur, fmax, fs, None if amps is None else envelope)
    shape = speeds.shape
    values = {k: n_mv[:, :, j].reshape(*shape, n_real) for j, k in enumerate(rr.POINTS)}
    k_lines = line_count(synthesis, fmax)
    return StandardComfort(
        speed_kmh=float(speeds) if speeds.ndim == 0 else speeds,
        spread=spread.reshape(*shape, 3),
        rms_5s=rms5.reshape(*shape, n_real, 3, n_win),
        rms=rms.reshape(*shape, n_real, 3),
        sigma=np.sqrt(ms).reshape(*shape, 3),
        band_hz=(1.0 / synthesis, k_lines / synthesis),
        track=track,
        seed=seed,
        duration_s=dur,
        fs_hz=fs,
        synthesis_s=synthesis,
        sections=amps,
        weighting_error=weighting.max_gain_error,
        **values,
    )
