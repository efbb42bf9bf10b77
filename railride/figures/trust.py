"""Figures of the chapter "How far the paper can be trusted": compute (``*_data``) and plot (``plot_*``) apart.

Each ``plot_*`` function takes the data and returns the Figure; nothing here
computes physics beyond calling the library.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from matplotlib.colors import LogNorm
from matplotlib.ticker import MaxNLocator
from numpy.typing import ArrayLike, NDArray
from scipy.stats import norm

import railride as rr
from railride import _checks, evidence
from railride.figures.base import PaperFigure
from railride.figures.filtering import EQUATION_STYLE
from railride.maps import ComfortBendingMap, FilteringLines, PsdMap
from railride.plotting import POINT_COLORS, paper_figure, styled
from railride.sperling import sperling_index
from railride.standard import StandardComfort, percentile_95, standard_comfort_index

__all__ = [
    "ALPHA",
    "StandardSweep",
    "standard_sweep_data",
    "plot_standard_vs_gaussian",
    "plot_rms_distribution",
    "IndexComparison",
    "index_comparison_data",
    "plot_index_comparison",
    "plot_psd_map",
    "plot_comfort_bending_map",
    "ranking",
    "standard_summary",
    "standard_table",
    "index_comparison_summary",
    "MatchClaims",
    "match_claims_data",
    "SENSITIVITY_SCALE_RANGES",
    "SENSITIVITY_EXCLUSIONS",
    "MatchSensitivity",
    "match_sensitivity_data",
    "PlaceboDistribution",
    "placebo_distribution_data",
    "PlaceboPlot",
    "plot_placebo_distribution",
    "plot_placebo_distributions",
    "ROUGH_STRETCH",
    "BOOK_FIGURES",
    "Sensitivity250",
    "sensitivity_250_data",
]

ALPHA = 0.05
"""Family-wise level of the match claims: a claim survives if its Holm-adjusted placebo p-value is at most this."""


@dataclass(frozen=True)
class StandardSweep:
    """The standard method and the paper's Gaussian shortcut over a set of speeds, on a stationary track and,
    optionally, on a track of sections of different quality.

    Attributes
    ----------
    speed_kmh : ndarray, shape (S,)
        Speeds [km/h].
    standard : StandardComfort
        The standard method on the stationary Gaussian track (:func:`railride.standard.standard_comfort_index`).
    gaussian : ComfortIndex
        The paper's N_MVZ (eqs. 26–27) at the same speeds.
    sectioned : StandardComfort or None
        The standard method on the track of ``standard_sweep_data(..., sections=...)`` (the same realisations,
        the same overall rms), or None.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> sw = ft.standard_sweep_data(rr.PAPER_VEHICLE, [100.0, 200.0], n_realisations=2, duration_s=10.0,
    ...                             sections=[1.0, 3.0])
    >>> sw.n_mv().shape, sw.n_mvz().shape, sw.n_mv(sectioned=True).shape
    ((3, 2, 2), (3, 2), (3, 2, 2))
    """

    speed_kmh: NDArray[np.float64]
    standard: StandardComfort
    gaussian: rr.ComfortIndex
    sectioned: StandardComfort | None = None

    def _run(self, sectioned: bool) -> StandardComfort:
        if not sectioned:
            return self.standard
        if self.sectioned is None:
            raise ValueError("this sweep has no sectioned track: pass sections= to standard_sweep_data")
        return self.sectioned

    def n_mv(self, *, sectioned: bool = False) -> NDArray[np.float64]:
        """Standard-method N_MV at C, B1, B2.

        Parameters
        ----------
        sectioned : bool
            The track of sections instead of the stationary one.

        Returns
        -------
        ndarray, shape (3, S, R)

        Raises
        ------
        ValueError
            If ``sectioned`` and the sweep has no sectioned track.

        Examples
        --------
        >>> import railride as rr
        >>> from railride.figures import trust as ft
        >>> sw = ft.standard_sweep_data(rr.PAPER_VEHICLE, [100.0, 200.0], n_realisations=2, duration_s=5.0)
        >>> bool((sw.n_mv() > 0).all())
        True
        """
        run = self._run(sectioned)
        return np.stack([getattr(run, k) for k in rr.POINTS])

    def spread(self, *, sectioned: bool = False) -> NDArray[np.float64]:
        """The predicted standard deviation of one record's N_MV (:attr:`StandardComfort.spread`) at C, B1, B2.

        Parameters
        ----------
        sectioned : bool
            The track of sections instead of the stationary one.

        Returns
        -------
        ndarray, shape (3, S)

        Raises
        ------
        ValueError
            If ``sectioned`` and the sweep has no sectioned track.

        Examples
        --------
        >>> import railride as rr
        >>> from railride.figures import trust as ft
        >>> sw = ft.standard_sweep_data(rr.PAPER_VEHICLE, [100.0, 200.0], n_realisations=1, duration_s=60.0)
        >>> bool((sw.spread() < 0.2 * sw.n_mv()[..., 0]).all())
        True
        """
        return np.moveaxis(np.asarray(self._run(sectioned).spread), -1, 0)

    def n_mvz(self) -> NDArray[np.float64]:
        """The paper's N_MVZ at C, B1, B2.

        Returns
        -------
        ndarray, shape (3, S)

        Examples
        --------
        >>> import railride as rr
        >>> from railride.figures import trust as ft
        >>> sw = ft.standard_sweep_data(rr.PAPER_VEHICLE, [100.0, 200.0], n_realisations=2, duration_s=5.0)
        >>> bool((sw.n_mvz() > sw.n_mv().mean(axis=-1)).all())   # the shortcut lies above the standard method
        True
        """
        return np.stack([np.asarray(getattr(self.gaussian, k)) for k in rr.POINTS])


def standard_sweep_data(
    vehicle: rr.Vehicle,
    speed_kmh: ArrayLike,
    *,
    n_realisations: int = 1,
    seed: int = 0,
    duration_s: float = 300.0,
    track: str = "low",
    sections: ArrayLike | None = None,
) -> StandardSweep:
    """Run the standard method and eqs. (26)–(27) at the same speeds; with ``sections``, also on a sectioned track.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    speed_kmh : array_like, shape (S,)
        Speeds [km/h].
    n_realisations : int
        Track realisations per speed (the spread of one record is predicted: :attr:`StandardComfort.spread`).
    seed : int
        Seed of the realisations (the sectioned track uses the same ones).
    duration_s : float
        Length of the zone [s].
    track : {"low", "high"}
        Track quality (eq. 2).
    sections : array_like, optional
        Relative amplitudes of equal sections of the zone (:func:`railride.standard.section_envelope`: the same
        overall rms); None: the stationary track only.

    Returns
    -------
    StandardSweep

    Raises
    ------
    TypeError, ValueError
        As :func:`railride.standard.standard_comfort_index`.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> sw = ft.standard_sweep_data(rr.PAPER_VEHICLE, [100.0, 200.0], n_realisations=2, duration_s=5.0)
    >>> sw.standard.rms_5s.shape, sw.sectioned is None
    ((2, 2, 3, 1), True)
    """
    speeds = _checks.speed_kmh(speed_kmh)

    def run(sec: ArrayLike | None) -> StandardComfort:
        return standard_comfort_index(
            vehicle, speeds, track, seed=seed, duration_s=duration_s, n_realisations=n_realisations, sections=sec
        )

    std = run(None)
    sec = None if sections is None else run(sections)
    return StandardSweep(speeds, std, rr.comfort_index(vehicle, speeds, track), sec)


def _band(ax, v, mid, half, color, alpha):
    ax.fill_between(v, mid - half, mid + half, color=color, alpha=alpha, lw=0)


@styled
def plot_standard_vs_gaussian(data: StandardSweep, *, ax=None):
    """(a) N_MV by the standard method and the paper's N_MVZ; (b) their ratio, stationary and sectioned track.

    Solid: the mean over the realisations, band: ± 2 predicted standard deviations of that mean
    (:attr:`StandardComfort.spread` / sqrt(R)); dashed (a): the paper's N_MVZ; dash-dotted (b): the sectioned
    track, if the sweep has one. Dotted (a): the class boundaries of Table 2.

    Parameters
    ----------
    data : StandardSweep
        From :func:`standard_sweep_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> sw = ft.standard_sweep_data(rr.PAPER_VEHICLE, [100.0, 200.0], n_realisations=2, duration_s=5.0)
    >>> fig = ft.plot_standard_vs_gaussian(sw)
    >>> len(fig.axes), len(fig.legends)   # one legend, below the panels
    (2, 1)
    """
    fig, ax = paper_figure("trust-standard", 2, 1, height_in=6.4, ax=ax, sharex=True)
    n_mvz, v = data.n_mvz(), data.speed_kmh
    r = data.n_mv().shape[-1]
    runs = [False] if data.sectioned is None else [False, True]
    for k, point in enumerate(rr.POINTS):
        c = POINT_COLORS[point]
        ax[0].plot(v, n_mvz[k], color=c, lw=1.2, ls="--")
        for sectioned in runs:
            n_mv = data.n_mv(sectioned=sectioned)[k].mean(axis=-1)
            half = 2 * data.spread(sectioned=sectioned)[k] / np.sqrt(r)
            ls = "-." if sectioned else "-"
            if not sectioned:
                _band(ax[0], v, n_mv, half, c, 0.25)
                ax[0].plot(v, n_mv, color=c, lw=1.6, label=point)
            _band(ax[1], v, n_mv / n_mvz[k], half / n_mvz[k], c, 0.2)
            ax[1].plot(v, n_mv / n_mvz[k], color=c, lw=1.5, ls=ls)
    for bound, _ in rr.COMFORT_SCALE[:2]:
        ax[0].axhline(bound, color="0.5", lw=0.8, ls=":")
    ax[0].set_ylabel("comfort index (–)")
    ax[0].set_title("(a) standard $N_{MV}$ (solid), paper's $N_{MVZ}$ (dashed)")
    ax[1].axhline(1.0, color="0.5", lw=0.8)
    ax[1].set_ylabel("$N_{MV}$ / $N_{MVZ}$ (–)")
    ax[1].set_title("(b) ratio: stationary (solid)" + (", sectioned track (dash-dot)" if len(runs) > 1 else ""))
    ax[1].set_xlabel("speed (km/h)")
    ax[1].set_xlim(v.min(), v.max())
    fig.legend(
        handles=[line for line in ax[0].get_lines() if line.get_label() in rr.POINTS],
        loc="outside lower center",
        ncol=3,
    )
    return fig


@styled
def plot_rms_distribution(data: StandardSweep, speed_kmh: float, point: str = "C", *, ax=None):
    """Histogram of the 5-s rms values over sigma at one speed (all realisations), with the two 95 % levels.

    With a sectioned track in the sweep, its 5-s values are drawn too (outlined), with their 95th percentile.

    Parameters
    ----------
    data : StandardSweep
        From :func:`standard_sweep_data`.
    speed_kmh : float
        The speed shown (the nearest of the sweep) [km/h].
    point : {"C", "B1", "B2"}
        The point shown.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> sw = ft.standard_sweep_data(rr.PAPER_VEHICLE, [100.0, 200.0], n_realisations=2, duration_s=5.0)
    >>> ft.plot_rms_distribution(sw, 200.0, "B2").axes[0].get_title()
    'point B2, 200 km/h'
    """
    from railride.formatting import fixed

    i = int(np.argmin(np.abs(data.speed_kmh - speed_kmh)))
    k = rr.POINTS.index(point)
    fig, ax = paper_figure("trust-rms5", height_in=4.2, ax=ax)
    runs = [(data.standard, False)] + ([] if data.sectioned is None else [(data.sectioned, True)])
    top = max(float(run.rms_5s[i, :, k, :].max() / run.sigma[i, k]) for run, _ in runs)
    bins = np.linspace(0.0, 1.05 * top, 40)
    for run, sectioned in runs:
        x = run.rms_5s[i, :, k, :].ravel() / run.sigma[i, k]
        p95 = float(np.mean(percentile_95(run.rms_5s[i, :, k, :]))) / float(run.sigma[i, k])
        if sectioned:
            ax.hist(x, bins=bins, histtype="step", color="k", lw=1.2, label="5-s rms / σ, sectioned track")
            ax.axvline(p95, color="k", lw=1.5, ls="-.", label=f"its P95: {fixed(p95, 2)} σ")
        else:
            ax.hist(x, bins=bins, color=POINT_COLORS[point], alpha=0.6, label="5-s rms / σ, stationary track")
            ax.axvline(p95, color="k", lw=1.5, ls="--", label=f"its P95: {fixed(p95, 2)} σ")
    ax.axvline(norm.ppf(0.95), color="#c0392b", lw=1.5, label=f"Φ⁻¹(0.95) = {fixed(norm.ppf(0.95), 3)} (eqs. 26-27)")
    ax.set_xlabel("5-s rms of the weighted acceleration / σ (–)")
    ax.set_ylabel("count")
    ax.set_title(f"point {point}, {fixed(float(data.speed_kmh[i]), 0)} km/h")
    fig.legend(loc="outside lower center", ncol=2)
    return fig


@dataclass(frozen=True)
class IndexComparison:
    """Sperling's W_z and the paper's N_MVZ at the same speeds.

    Attributes
    ----------
    speed_kmh : ndarray, shape (S,)
        Speeds [km/h].
    w_z : ndarray, shape (3, S)
        Sperling's index at C, B1, B2.
    n_mvz : ndarray, shape (3, S)
        N_MVZ (eqs. 26–27) at C, B1, B2.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> ft.index_comparison_data(rr.PAPER_VEHICLE, [100.0, 200.0]).w_z.shape
    (3, 2)
    """

    speed_kmh: NDArray[np.float64]
    w_z: NDArray[np.float64]  # (3, S)
    n_mvz: NDArray[np.float64]  # (3, S)


def index_comparison_data(vehicle: rr.Vehicle, speed_kmh: ArrayLike, track: str = "low") -> IndexComparison:
    """W_z and N_MVZ at C, B1, B2 over ``speed_kmh``.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    speed_kmh : array_like, shape (S,)
        Speeds [km/h].
    track : {"low", "high"}
        Track quality (eq. 2).

    Returns
    -------
    IndexComparison

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> ft.index_comparison_data(rr.PAPER_VEHICLE, [100.0, 200.0]).n_mvz.shape
    (3, 2)
    """
    speeds = _checks.speed_kmh(speed_kmh)
    wz = sperling_index(vehicle, speeds, track)
    ci = rr.comfort_index(vehicle, speeds, track)
    return IndexComparison(
        speeds, np.stack([getattr(wz, k) for k in rr.POINTS]), np.stack([getattr(ci, k) for k in rr.POINTS])
    )


@styled
def plot_index_comparison(data: IndexComparison, *, ax=None):
    """(a) W_z against speed; (b) N_MVZ against speed, the three points in each.

    Parameters
    ----------
    data : IndexComparison
        From :func:`index_comparison_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> len(ft.plot_index_comparison(ft.index_comparison_data(rr.PAPER_VEHICLE, [100.0, 200.0])).axes)
    2
    """
    fig, ax = paper_figure("trust-sperling", 2, 1, height_in=5.8, ax=ax, sharex=True)
    for k, point in enumerate(rr.POINTS):
        ax[0].plot(data.speed_kmh, data.w_z[k], color=POINT_COLORS[point], label=point)
        ax[1].plot(data.speed_kmh, data.n_mvz[k], color=POINT_COLORS[point], label=point)
    ax[0].set_ylabel("Sperling's $W_z$ (–)")
    ax[0].set_title("(a) Sperling's index")
    ax[1].set_ylabel("$N_{MVZ}$ (–)")
    ax[1].set_title("(b) the paper's comfort index")
    fig.legend(handles=ax[0].get_lines(), loc="outside lower center", ncol=3)
    ax[1].set_xlabel("speed (km/h)")
    ax[1].set_xlim(data.speed_kmh.min(), data.speed_kmh.max())
    return fig


def _overlay_lines(ax, lines: tuple[FilteringLines, ...], equations, f_range, v_range, *, transpose: bool) -> None:
    """Draw ``V_n(f) = slope_n f`` for the chosen equations inside the plotted window."""
    f = np.linspace(*f_range, 200)
    for fam in lines:
        if fam.equation not in equations:
            continue
        color, ls = EQUATION_STYLE[fam.equation]
        speeds = fam.speed_kmh(f)
        label = f"eq. ({fam.equation})"
        for row in speeds:
            keep = (row >= v_range[0]) & (row <= v_range[1])
            if keep.sum() < 2:
                continue
            x, y = (row[keep], f[keep]) if transpose else (f[keep], row[keep])
            ax.plot(x, y, color=color, ls=ls, lw=0.8, label=label)
            label = None  # one legend entry per family


@styled
def plot_psd_map(data: PsdMap, lines: tuple[FilteringLines, ...], *, equations=(30, 31), decades: float = 5.0, ax=None):
    """The acceleration PSD over speed × frequency at C, B1, B2 with the filtering lines ``V_n(f)`` overlaid.

    Parameters
    ----------
    data : PsdMap
        From :func:`railride.maps.psd_map`.
    lines : tuple of FilteringLines
        From :func:`railride.maps.filtering_lines`.
    equations : sequence of int
        The equations whose lines are drawn.
    decades : float
        Range of the logarithmic colour scale below the maximum.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import railride as rr
    >>> from railride import maps
    >>> from railride.figures import trust as ft
    >>> m = maps.psd_map(rr.PAPER_VEHICLE, [50.0, 100.0], [1.0, 8.0])
    >>> len(ft.plot_psd_map(m, maps.filtering_lines(rr.PAPER_VEHICLE, 3)).axes)   # three panels and a colour bar
    4
    """
    fig, ax = paper_figure("trust-psd-map", 3, 1, height_in=7.7, ax=ax, sharex=True)
    top = float(data.psd.max())
    normer = LogNorm(vmin=top * 10**-decades, vmax=top)
    v_range = (float(data.speed_kmh[0]), float(data.speed_kmh[-1]))
    f_range = (float(data.f_hz[0]), float(data.f_hz[-1]))
    mesh = None
    for k, point in enumerate(rr.POINTS):
        mesh = ax[k].pcolormesh(
            data.speed_kmh,
            data.f_hz,
            np.clip(data.psd[k].T, top * 10**-decades, None),
            norm=normer,
            cmap="viridis",
            shading="nearest",
            rasterized=True,
        )
        _overlay_lines(ax[k], lines, equations, f_range, v_range, transpose=True)
        ax[k].set_xlim(*v_range)
        ax[k].set_ylim(*f_range)
        ax[k].set_yscale("log")
        ax[k].set_title(f"({'abc'[k]}) point {point}")
        ax[k].set_ylabel("frequency (Hz)")
        ax[k].grid(False)
    ax[-1].set_xlabel("speed (km/h)")
    handles, labels = ax[0].get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="outside lower center", ncol=len(labels))
    fig.colorbar(mesh, ax=ax, label="acceleration PSD ((m/s²)²/(rad/s))", shrink=0.6)
    return fig


@styled
def plot_comfort_bending_map(
    data: ComfortBendingMap,
    lines: tuple[FilteringLines, ...],
    *,
    equations=(30, 31),
    trend_kmh: float | None = 30.0,
    ax=None,
):
    """N_MVZ over speed × bending frequency at C, B1, B2, with the filtering lines of the bending family.

    With ``trend_kmh`` the colour is N_MVZ divided by its running mean over that
    many km/h of speed (the steady rise with speed removed, so the minima show as
    dark bands); with None, N_MVZ itself.

    Parameters
    ----------
    data : ComfortBendingMap
        From :func:`railride.maps.comfort_bending_map`.
    lines : tuple of FilteringLines
        From :func:`railride.maps.filtering_lines`.
    equations : sequence of int
        The equations whose lines are drawn.
    trend_kmh : float or None
        Width of the running mean divided out [km/h], or None.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import railride as rr
    >>> from railride import maps
    >>> from railride.figures import trust as ft
    >>> m = maps.comfort_bending_map(rr.PAPER_VEHICLE, [100.0, 110.0, 120.0], [7.5, 8.5])  # 3 panels, 1 colour bar
    >>> len(ft.plot_comfort_bending_map(m, maps.filtering_lines(rr.PAPER_VEHICLE, 3), trend_kmh=None).axes)
    4
    """
    from scipy.ndimage import uniform_filter1d

    fig, ax = paper_figure("trust-comfort-map", 3, 1, height_in=7.7, ax=ax, sharex=True)
    v_range = (float(data.speed_kmh[0]), float(data.speed_kmh[-1]))
    f_range = (float(data.bending_hz[0]), float(data.bending_hz[-1]))
    values = data.n_mv
    label = "$N_{MVZ}$ (–)"
    if trend_kmh is not None:
        step = float(np.mean(np.diff(data.speed_kmh)))
        size = max(3, int(round(trend_kmh / step)) | 1)
        values = data.n_mv / uniform_filter1d(data.n_mv, size, axis=-1, mode="nearest")
        label = f"$N_{{MVZ}}$ / {trend_kmh:g}-km/h running mean (–)"
    lo, hi = float(values.min()), float(values.max())
    mesh = None
    for k, point in enumerate(rr.POINTS):
        mesh = ax[k].pcolormesh(
            data.speed_kmh,
            data.bending_hz,
            values[k],
            cmap="magma",
            vmin=lo,
            vmax=hi,
            shading="nearest",
            rasterized=True,
        )
        _overlay_lines(ax[k], lines, equations, f_range, v_range, transpose=True)
        ax[k].set_xlim(*v_range)
        ax[k].set_ylim(*f_range)
        ax[k].set_title(f"({'abc'[k]}) point {point}")
        ax[k].set_ylabel("bending freq. (Hz)")
        ax[k].grid(False)
    fig.colorbar(mesh, ax=ax, label=label, shrink=0.6)
    ax[-1].set_xlabel("speed (km/h)")
    handles, labels = ax[0].get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="outside lower center", ncol=len(labels))
    return fig


# --------------------------------------------------------------------------- numbers for the prose and tables
def ranking(values: dict[str, float]) -> str:
    """The points ordered by decreasing value, e.g. ``"C > B2 > B1"``.

    Parameters
    ----------
    values : dict of str to float
        Value per point.

    Returns
    -------
    str

    Examples
    --------
    >>> ranking({"C": 1.91, "B1": 1.82, "B2": 1.86})
    'C > B2 > B1'
    """
    return " > ".join(sorted(values, key=lambda k: -values[k]))


def standard_summary(data: StandardSweep, vehicle: rr.Vehicle, track: str = "low") -> dict[str, float]:
    """The numbers of the standard-method section, computed from a sweep.

    ``N_MV / N_MVZ = (a_P95 / sigma) · (sigma / sigma_paper) / Phi⁻¹(0.95)``: the
    scatter of the 5-s rms values, the band (whole signal against 0.5–10/20 Hz) and
    the Gaussian factor. ``rms_over_sigma_*`` is the like-for-like check; the
    ``pred_*`` values come from :func:`railride.standard.window_statistics`;
    ``spread_rel_*`` is the predicted standard deviation of one record's N_MV
    (:attr:`StandardComfort.spread`) relative to N_MV. With a sectioned track,
    the ``sec_*`` values are the same for it.

    Parameters
    ----------
    data : StandardSweep
        From :func:`standard_sweep_data`.
    vehicle : Vehicle
        The vehicle of the sweep.
    track : {"low", "high"}
        Its track quality.

    Returns
    -------
    dict of str to float
        Named numbers (ratios, factors, spreads, counts).

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> sw = ft.standard_sweep_data(rr.PAPER_VEHICLE, [100.0, 200.0], n_realisations=2, duration_s=5.0)
    >>> s = ft.standard_summary(sw, rr.PAPER_VEHICLE)
    >>> bool(s["ratio_max"] < 1), "sec_ratio_max" in s
    (True, False)
    """
    from railride.standard import window_statistics

    n_mvz = data.n_mvz()  # (3, S)
    std = data.standard
    sigma = np.moveaxis(std.sigma, -1, 0)  # (3, S)
    sigma_paper = n_mvz / (6.0 * norm.ppf(0.95))
    stats = window_statistics(vehicle, data.speed_kmh, track, band_hz=std.band_hz)
    like = np.moveaxis(std.rms, -1, 0) / sigma[..., None]  # (3, S, R)

    def classes_differ(n_mv: NDArray[np.float64]) -> int:
        return sum(
            rr.comfort_category(float(a)) != rr.comfort_category(float(b))
            for a, b in zip(n_mv.mean(axis=-1).ravel(), n_mvz.ravel(), strict=True)
        )

    out: dict[str, float] = {"gauss_factor": float(norm.ppf(0.95)), "n_cases": int(n_mvz.size)}
    out["band_factor_mean"] = float((sigma / sigma_paper).mean())
    out["pred_p95_over_sigma_mean"] = float(stats.p95_over_sigma.mean())
    out["cv_ms_pred_mean"] = float(stats.cv_mean_square.mean())
    out["rms_over_sigma_mean"] = float(like.mean())
    out["rms_over_sigma_maxdev"] = float(np.abs(like - 1).max())
    out["n_realisations"] = int(std.C.shape[-1])
    out["n_speeds"] = int(data.speed_kmh.size)
    out["duration_s"] = float(std.duration_s)
    out["weighting_error_pct"] = 100 * float(std.weighting_error)
    for prefix, sectioned in [("", False)] + ([("sec_", True)] if data.sectioned is not None else []):
        n_mv = data.n_mv(sectioned=sectioned)  # (3, S, R)
        ratio = n_mv / n_mvz[..., None]
        rel = data.spread(sectioned=sectioned) / n_mv.mean(axis=-1)
        out[prefix + "ratio_mean"] = float(ratio.mean())
        out[prefix + "ratio_min"] = float(ratio.min())
        out[prefix + "ratio_max"] = float(ratio.max())
        for k, point in enumerate(rr.POINTS):
            out[f"{prefix}ratio_mean_{point}"] = float(ratio[k].mean())
        out[prefix + "p95_over_sigma_mean"] = float(np.moveaxis(data._run(sectioned).p95_over_sigma, -1, 0).mean())
        out[prefix + "spread_rel_min"] = float(rel.min())
        out[prefix + "spread_rel_max"] = float(rel.max())
        out[prefix + "n_above"] = int(np.sum(n_mv.mean(axis=-1) > n_mvz))
        out[prefix + "n_classes_differ"] = int(classes_differ(n_mv))
    return out


def standard_table(data: StandardSweep, speed_kmh: float) -> dict[str, list[str]]:
    """N_MVZ and the standard method's N_MV (± its predicted spread) at one speed of a sweep, with the classes.

    Parameters
    ----------
    data : StandardSweep
        From :func:`standard_sweep_data`.
    speed_kmh : float
        The speed (the nearest of the sweep) [km/h].

    Returns
    -------
    dict of str to list of str
        One row per point: ``point``, the paper's N_MVZ, N_MV on the stationary track and (if the sweep has one)
        on the sectioned track, each ``mean ± spread`` of one record, and the class of Table 2 of each.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> sw = ft.standard_sweep_data(rr.PAPER_VEHICLE, [250.0], duration_s=60.0)
    >>> t = ft.standard_table(sw, 250.0)
    >>> list(t)
    ['point', 'N_MVZ, eqs. (26)-(27)', 'N_MV, stationary', 'class: N_MVZ / stationary']
    """
    from railride.formatting import fixed

    i = int(np.argmin(np.abs(data.speed_kmh - speed_kmh)))
    n_mvz = data.n_mvz()[:, i]
    out: dict[str, list[str]] = {"point": list(rr.POINTS), "N_MVZ, eqs. (26)-(27)": [fixed(x, 2) for x in n_mvz]}
    classes = [[rr.comfort_category(float(x))] for x in n_mvz]
    runs = [("stationary", False)] + ([("sectioned", True)] if data.sectioned is not None else [])
    for name, sectioned in runs:
        mean = data.n_mv(sectioned=sectioned)[:, i].mean(axis=-1)
        sd = data.spread(sectioned=sectioned)[:, i]
        out[f"N_MV, {name}"] = [f"{fixed(m, 2)} ± {fixed(d, 2)}" for m, d in zip(mean, sd, strict=True)]
        for c, m in zip(classes, mean, strict=True):
            c.append(rr.comfort_category(float(m)))
    out["class: " + " / ".join(["N_MVZ"] + [name for name, _ in runs])] = [" / ".join(c) for c in classes]
    return out


def index_comparison_summary(data: IndexComparison) -> dict[str, float]:
    """Rank agreement of W_z and N_MVZ over speed (Spearman) and over points, and their local minima.

    Parameters
    ----------
    data : IndexComparison
        From :func:`index_comparison_data`.

    Returns
    -------
    dict of str to float
        ``spearman_<point>``, ``n_min_wz_<point>``, ``n_min_nmv_<point>``,
        ``share_same_point_order``, ``share_same_top_point``.

    Examples
    --------
    >>> import numpy as np, railride as rr
    >>> from railride.figures import trust as ft
    >>> s = ft.index_comparison_summary(ft.index_comparison_data(rr.PAPER_VEHICLE, np.arange(100.0, 200.0, 10.0)))
    >>> bool(s["spearman_B1"] > 0.9)
    True
    """
    from scipy.stats import spearmanr

    from railride.analysis import local_minima

    out: dict[str, float] = {}
    for k, point in enumerate(rr.POINTS):
        out[f"spearman_{point}"] = float(spearmanr(data.w_z[k], data.n_mvz[k]).statistic)
        out[f"n_min_wz_{point}"] = len(local_minima(data.speed_kmh, data.w_z[k], log=False))
        out[f"n_min_nmv_{point}"] = len(local_minima(data.speed_kmh, data.n_mvz[k], log=False))
    same_order = np.all(np.argsort(-data.w_z, axis=0) == np.argsort(-data.n_mvz, axis=0), axis=0)
    out["share_same_point_order"] = float(same_order.mean())
    out["share_same_top_point"] = float(np.mean(np.argmax(data.w_z, axis=0) == np.argmax(data.n_mvz, axis=0)))
    return out


# --------------------------------------------------------------------------- the match claims (railride.evidence)

_FIG10_CLAIMS = (("C", "bounce"), ("B1", "pitch"), ("B2", "pitch"), ("C", "bending"))
_FIG10_WINDOW_KMH, _FIG10_PROMINENCE = 2.0, 0.3  # the results chapter's choices: km/h, decades of the PSD
_FIG12_WINDOW_KMH, _FIG12_PROMINENCE = 3.0, 0.001  # km/h, units of N_MVZ


@dataclass(frozen=True)
class _Claim:
    """One match claim: the curves whose minima are pooled, and the frequencies of its predictions."""

    name: str
    label: str  # short, for a table row or a panel title
    speed_kmh: NDArray[np.float64]
    curves: tuple[NDArray[np.float64], ...]
    log: bool  # prominence in decades (PSD) or in units of the curve (N_MVZ)
    f_hz: tuple[float, ...]
    window_kmh: float
    prominence: float

    def minima(self, factor: float, merge_kmh: float) -> NDArray[np.float64]:
        """The minima at ``factor`` times the claim's prominence threshold, coincident ones once."""
        from railride.analysis import local_minima

        groups = [
            local_minima(self.speed_kmh, y, min_prominence=factor * self.prominence, log=self.log).x
            for y in self.curves
        ]
        return evidence.merge_coincident(groups, merge_kmh)


def _match_claims(vehicle: rr.Vehicle, track: str) -> tuple[_Claim, ...]:
    """The results chapter's five match claims: the four curves of Fig. 10 and the pooled curves of Fig. 12."""
    from railride.figures.results import fig10_data, fig12_data
    from railride.vehicle import checked_vehicle

    vehicle = checked_vehicle("vehicle", vehicle)
    d10 = fig10_data(vehicle, track=track)  # the curves of Fig. 10 and Fig. 12 themselves
    f3 = tuple(d10.resonances_hz[mode] for mode in ("bounce", "pitch", "bending"))
    claims = [
        _Claim(
            f"Fig. 10: PSD at {point}, {mode} frequency ({d10.resonances_hz[mode]:.3g} Hz)",
            f"PSD at {point}, {mode} (Fig. 10{'abbc'[i]})",
            d10.speed_kmh,
            (d10.curve(point, mode),),
            True,
            (d10.resonances_hz[mode],),
            _FIG10_WINDOW_KMH,
            _FIG10_PROMINENCE,
        )
        for i, (point, mode) in enumerate(_FIG10_CLAIMS)
    ]
    d12 = fig12_data(vehicle, track=track)
    claims.append(
        _Claim(
            "Fig. 12: N_MVZ at C, B1, B2 (pooled, coincident minima once)",
            "N_MVZ, C+B1+B2 pooled (Fig. 12)",
            d12.speed_kmh,
            tuple(d12.n_mv),
            False,
            f3,
            _FIG12_WINDOW_KMH,
            _FIG12_PROMINENCE,
        )
    )
    return tuple(claims)


def _grid(name: str, values: object) -> list[float]:
    from railride._checks import positive_array

    return [float(x) for x in np.atleast_1d(positive_array(name, values, "")).ravel()]


def _alpha(alpha: object) -> float:
    from railride._checks import scalar

    a = scalar("alpha", alpha, "")
    if not 0 < a < 1:
        raise ValueError(f"alpha must lie strictly between 0 and 1, got {alpha!r}")
    return a


@dataclass(frozen=True)
class MatchClaims:
    """Each claim "the minima sit at the filtering velocities", tested against placebo-scaled predictions.

    One entry per claim in each list. The p-value is that of the placebo null
    (:func:`railride.evidence.placebo_test`), adjusted across the claims by
    Holm's method (:func:`railride.evidence.holm_adjust`); a claim survives if
    the adjusted value is at most ``alpha``. The uniform null
    (:func:`railride.evidence.uniform_null_p`) is kept beside it to show how far it
    overstates the evidence.

    Attributes
    ----------
    claim : list of str
        What is claimed (figure, point, frequency).
    label : list of str
        The same, short (a table row, a panel title).
    speed_range_kmh : list of (float, float)
        The speeds the minima were sought in and the placebo test counts over [km/h].
    window_kmh : list of float
        Window of a match [km/h].
    prominence : list of float
        Smallest depth of a minimum (decades of the PSD for Fig. 10, units of N_MVZ for Fig. 12).
    m, k : list of int
        Minima (coincident minima of C, B1, B2 once), and minima within the window.
    rate : list of float
        Chance rate of the window (:func:`railride.evidence.chance_rate`).
    p_uniform : list of float
        P-value of the uniform null (anti-conservative; 1 for a claim without minima).
    expected : list of float
        Mean number of matches over the placebo scales.
    p_placebo : list of float
        P-value of the placebo null.
    p_holm : list of float
        ``p_placebo`` adjusted by Holm's method across the claims.
    tests : tuple of PlaceboTest
        The placebo tests themselves (their distributions: :func:`placebo_distribution_data`).
    alpha : float
        Family-wise level of the verdicts.
    merge_kmh : float
        Coincident minima of different curves within this distance count once [km/h].

    Examples
    --------
    >>> from railride.figures.trust import MatchClaims
    >>> c = MatchClaims(["x"], ["x"], [(20.0, 250.0)], [3.0], [0.3], [2], [1], [0.5], [0.75], [1.0], [0.6], [0.6],
    ...                 (), 0.05, 3.0)
    >>> c.survives, c.columns()["verdict"]
    ([False], ['not shown'])
    """

    claim: list[str]
    label: list[str]
    speed_range_kmh: list[tuple[float, float]]
    window_kmh: list[float]
    prominence: list[float]
    m: list[int]
    k: list[int]
    rate: list[float]
    p_uniform: list[float]
    expected: list[float]
    p_placebo: list[float]
    p_holm: list[float]
    tests: tuple[evidence.PlaceboTest, ...]
    alpha: float
    merge_kmh: float

    @property
    def survives(self) -> list[bool]:
        """Whether each claim holds at the family-wise level ``alpha`` (Holm-adjusted p <= alpha).

        Returns
        -------
        list of bool

        Examples
        --------
        >>> from railride.figures.trust import MatchClaims
        >>> c = MatchClaims(["x", "y"], ["x", "y"], [(20.0, 250.0)] * 2, [3.0] * 2, [0.3] * 2, [5, 5], [5, 2],
        ...                 [0.3] * 2, [1e-3, 0.5], [2.0] * 2, [1e-4, 0.3], [2e-4, 0.3], (), 0.05, 3.0)
        >>> c.survives
        [True, False]
        """
        return [p <= self.alpha for p in self.p_holm]

    def columns(self) -> dict[str, list]:
        """Table columns, numbers as text at the precision they mean, short headers (a 752 px column).

        Returns
        -------
        dict of str to list
            ``claim`` (short), ``window (km/h)``, ``matched`` (k of m), ``placebo mean`` (the mean count at
            wrong scales), ``p, placebo``, ``p, Holm``, ``p, uniform`` (anti-conservative) and ``verdict``.

        Examples
        --------
        >>> from railride.figures.trust import MatchClaims
        >>> c = MatchClaims(["x"], ["x"], [(20.0, 250.0)], [3.0], [0.3], [5], [5], [0.3], [2.4e-3], [2.0], [1e-4],
        ...                 [1e-4], (), 0.05, 3.0)
        >>> cols = c.columns()
        >>> cols["matched"], cols["p, placebo"], cols["p, uniform"], cols["verdict"]
        (['5 of 5'], ['0.0001'], ['0.0024'], ['holds'])
        """
        from railride.formatting import fixed, sig

        return {
            "claim": self.label,
            "window (km/h)": [fixed(w, 0) for w in self.window_kmh],
            "matched": [f"{k} of {m}" for k, m in zip(self.k, self.m, strict=True)],
            "placebo mean": [fixed(x, 1) for x in self.expected],
            "p, placebo": [sig(p, 2) for p in self.p_placebo],
            "p, Holm": [sig(p, 2) for p in self.p_holm],
            "p, uniform": [sig(p, 2) for p in self.p_uniform],
            "verdict": ["holds" if ok else "not shown" for ok in self.survives],
        }


def _test_claims(
    vehicle: rr.Vehicle,
    claims: tuple[_Claim, ...],
    minima: list[NDArray[np.float64]],
    windows: list[float],
    ranges: list[tuple[float, float]] | None = None,
    **placebo,
) -> list[evidence.PlaceboTest]:
    if ranges is None:
        ranges = [(float(c.speed_kmh[0]), float(c.speed_kmh[-1])) for c in claims]
    return [
        evidence.placebo_test(vehicle, c.f_hz, x, w, r, **placebo)
        for c, x, w, r in zip(claims, minima, windows, ranges, strict=True)
    ]


def _ranges(ranges: object, own: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """The speed ranges of :func:`match_sensitivity_data`, each a pair within every claim's own range."""
    if isinstance(ranges, (str, bytes)) or not isinstance(ranges, (tuple, list)) or not ranges:
        raise TypeError(f"speed_ranges_kmh must be a non-empty sequence of (lower, upper) pairs, got {ranges!r}")
    out = []
    for r in ranges:
        if not isinstance(r, (tuple, list)) or len(r) != 2:
            raise TypeError(f"each speed range must be a pair (lower, upper) in km/h, got {r!r}")
        lo, hi = (_checks.speed_kmh(v) for v in r)
        lo, hi = float(lo), float(hi)
        if not all(a <= lo < hi <= b for a, b in own):
            raise ValueError(f"speed range ({lo:g}, {hi:g}) km/h must lie within each claim's own, {own[0]} km/h")
        out.append((lo, hi))
    return out


def match_claims_data(
    vehicle: rr.Vehicle,
    track: str = "low",
    *,
    n_draws: int = 10_000,
    seed: int = 0,
    scale_range: tuple[float, float] = evidence.PLACEBO_SCALE_RANGE,
    exclusion: float = evidence.PLACEBO_EXCLUSION,
    merge_kmh: float = evidence.MERGE_KMH,
    alpha: float = ALPHA,
) -> MatchClaims:
    """The match claims of the results chapter, recomputed and tested against placebo-scaled predictions.

    Fig. 10: minima at least 0.3 decades deep of the PSD against speed (0.02 km/h
    steps) at the resonance frequencies, matched within 2 km/h to the filtering
    velocities at the same frequency. Fig. 12: minima at least 0.001 deep of
    N_MVZ against speed (1 km/h steps) at C, B1 and B2, pooled with the coincident
    ones counted once (:func:`railride.evidence.merge_coincident`), matched within
    3 km/h to the velocities at all three frequencies. These are the choices the
    results chapter made after looking at the curves;
    :func:`match_sensitivity_data` shows what the verdicts do when they change.
    All claims use the same placebo scales (same seed).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (its resonance frequencies: :func:`railride.paper.resonance_frequencies`).
    track : {"low", "high"}
        Track quality (eq. 2).
    n_draws : int
        Placebo scales per claim.
    seed : int
        Seed of the placebo scales.
    scale_range : (float, float)
        Range of the placebo scales (:data:`railride.evidence.PLACEBO_SCALE_RANGE`).
    exclusion : float
        Placebo scales with ``|ln s| <= exclusion`` are left out.
    merge_kmh : float
        Merging distance of coincident minima [km/h].
    alpha : float
        Family-wise level of the verdicts.

    Returns
    -------
    MatchClaims

    Raises
    ------
    ValueError
        If ``alpha`` is not strictly between 0 and 1 (the other arguments: as the functions of
        :mod:`railride.evidence`).

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> c = ft.match_claims_data(rr.PAPER_VEHICLE, n_draws=200)
    >>> len(c.claim), c.m[-1], c.k[-1]   # the pooled claim of Fig. 12: 9 of 11 minima
    (5, 11, 9)
    """
    alpha = _alpha(alpha)
    claims = _match_claims(vehicle, track)
    minima = [c.minima(1.0, merge_kmh) for c in claims]
    windows = [c.window_kmh for c in claims]
    tests = _test_claims(
        vehicle, claims, minima, windows, scale_range=scale_range, exclusion=exclusion, n_draws=n_draws, seed=seed
    )
    rate, p_uniform = [], []
    for c, x, w in zip(claims, minima, windows, strict=True):
        sweep = (float(c.speed_kmh[0]), float(c.speed_kmh[-1]))
        v = evidence.velocities_in_range(vehicle, c.f_hz, sweep, margin_kmh=w)
        rate.append(evidence.chance_rate(v, w, sweep))
        p_uniform.append(evidence.uniform_null_p(x, v, w, sweep) if x.size else 1.0)
    p = [t.p_value for t in tests]
    return MatchClaims(
        claim=[c.name for c in claims],
        label=[c.label for c in claims],
        speed_range_kmh=[(float(c.speed_kmh[0]), float(c.speed_kmh[-1])) for c in claims],
        window_kmh=windows,
        prominence=[c.prominence for c in claims],
        m=[t.m for t in tests],
        k=[t.k for t in tests],
        rate=rate,
        p_uniform=p_uniform,
        expected=[t.expected for t in tests],
        p_placebo=p,
        p_holm=[float(x) for x in evidence.holm_adjust(p)],
        tests=tuple(tests),
        alpha=alpha,
        merge_kmh=float(merge_kmh),
    )


SENSITIVITY_SCALE_RANGES = ((0.8, 1.25), evidence.PLACEBO_SCALE_RANGE, (0.6, 1 / 0.6), (0.5, 2.0))
"""Placebo scale ranges for :func:`match_sensitivity_data`: narrower and wider than the default, up to the octave
(``0.5–2``, where the harmonics ``s = 1/2, 2`` of the filtering lattice enter)."""

SENSITIVITY_EXCLUSIONS = (0.0, 0.01, 0.03, 0.1)
"""Excluded bands ``|ln s| <=`` for :func:`match_sensitivity_data`: none, a third of the default, the default, and
three times it."""


@dataclass(frozen=True)
class MatchSensitivity:
    """The match claims' verdicts over a grid of windows, prominence thresholds and placebo settings.

    One row per claim and setting. At each setting the p-values of all claims are
    adjusted together (Holm), as in :class:`MatchClaims`.

    Attributes
    ----------
    claim : list of str
        The claim (as in :class:`MatchClaims`).
    window_kmh : list of float
        Window of a match [km/h].
    prominence_factor : list of float
        The prominence threshold as a multiple of the claim's own (:class:`MatchClaims` ``prominence``).
    speed_range_kmh : list of (float, float)
        The speeds the minima are counted in [km/h].
    scale_range : list of (float, float)
        Range of the placebo scales.
    exclusion : list of float
        Excluded band of ``|ln s|``.
    m, k : list of int
        Minima and matches.
    p_placebo, p_holm : list of float
        Placebo p-value and its Holm adjustment across the claims of the same setting.
    alpha : float
        Family-wise level.
    n_draws, seed : int
        Placebo scales per test and their seed.
    label : dict of str to str, optional
        Claim -> its short label (:class:`MatchClaims` ``label``), for :meth:`table`.

    Examples
    --------
    >>> from railride.figures.trust import MatchSensitivity
    >>> s = MatchSensitivity(["x", "x"], [1.0, 2.0], [1.0, 1.0], [(20.0, 250.0)] * 2, [(0.7, 1.4)] * 2, [0.03] * 2,
    ...                      [4, 4], [4, 3], [0.001, 0.2], [0.005, 0.6], 0.05, 2000, 0)
    >>> s.summary()["survives in"]
    ['1 of 2']
    """

    claim: list[str]
    window_kmh: list[float]
    prominence_factor: list[float]
    speed_range_kmh: list[tuple[float, float]]
    scale_range: list[tuple[float, float]]
    exclusion: list[float]
    m: list[int]
    k: list[int]
    p_placebo: list[float]
    p_holm: list[float]
    alpha: float
    n_draws: int
    seed: int
    label: dict[str, str] | None = None

    @property
    def survives(self) -> list[bool]:
        """Whether the claim of each row holds at that setting (Holm-adjusted p <= alpha).

        Returns
        -------
        list of bool

        Examples
        --------
        >>> from railride.figures.trust import MatchSensitivity
        >>> s = MatchSensitivity(["x"], [1.0], [1.0], [(20.0, 250.0)], [(0.7, 1.4)], [0.03], [4], [4], [0.001],
        ...                      [0.005], 0.05, 2000, 0)
        >>> s.survives
        [True]
        """
        return [p <= self.alpha for p in self.p_holm]

    def columns(self) -> dict[str, list]:
        """One row per claim and setting, numbers as text.

        Returns
        -------
        dict of str to list

        Examples
        --------
        >>> from railride.figures.trust import MatchSensitivity
        >>> s = MatchSensitivity(["x"], [1.0], [1 / 3], [(20.0, 250.0)], [(2**-0.5, 2**0.5)], [0.03], [4], [4],
        ...                      [0.001], [0.005], 0.05, 2000, 0)
        >>> s.columns()["placebo scales"], s.columns()["prominence (× the claim's)"]
        (['0.71–1.41 without |ln s| ≤ 0.03'], ['0.33'])
        """
        from railride.formatting import fixed, sig

        return {
            "claim": self.claim,
            "window (km/h)": [fixed(w, 1) for w in self.window_kmh],
            "prominence (× the claim's)": [sig(f, 2) for f in self.prominence_factor],
            "speeds (km/h)": [f"{fixed(a, 0)}–{fixed(b, 0)}" for a, b in self.speed_range_kmh],
            "placebo scales": [
                f"{sig(a, 2)}–{sig(b, 3)} without |ln s| ≤ {sig(x, 2)}"
                for (a, b), x in zip(self.scale_range, self.exclusion, strict=True)
            ],
            "minima": self.m,
            "within window": self.k,
            "p, placebo scales": [sig(p, 2) for p in self.p_placebo],
            "p, Holm": [sig(p, 2) for p in self.p_holm],
            "survives": ["yes" if ok else "no" for ok in self.survives],
        }

    def table(self, by: str) -> dict[str, list]:
        """The verdicts as a compact table: one row per claim, one column per value of the setting ``by``.

        Each cell is ``k/m, p`` with ``p`` the Holm-adjusted placebo p-value, and "✓" where the claim holds.
        Each claim must have one value of every other setting (its rows differ in ``by`` only).

        Parameters
        ----------
        by : {"window", "speeds"}
            The setting of the columns: the window of a match, or the speed range.

        Returns
        -------
        dict of str to list
            ``claim`` and one column per value (``"2 km/h"``, ``"30–250 km/h"``).

        Raises
        ------
        ValueError
            For another ``by``, or if another setting varies across the rows.

        Examples
        --------
        >>> from railride.figures.trust import MatchSensitivity
        >>> s = MatchSensitivity(["x", "x"], [1.0, 2.0], [1.0, 1.0], [(20.0, 250.0)] * 2, [(0.7, 1.4)] * 2,
        ...                      [0.03] * 2, [4, 4], [4, 3], [0.001, 0.2], [0.005, 0.6], 0.05, 2000, 0)
        >>> s.table("window")
        {'claim': ['x'], '1 km/h': ['4/4, 0.005 ✓'], '2 km/h': ['3/4, 0.6']}
        """
        from railride.formatting import fixed, sig

        keys = {
            "window": (self.window_kmh, lambda w: f"{fixed(w, 0) if w == round(w) else fixed(w, 1)} km/h"),
            "speeds": (self.speed_range_kmh, lambda r: f"{fixed(r[0], 0)}–{fixed(r[1], 0)} km/h"),
        }
        if by not in keys:
            raise ValueError(f"by must be one of {sorted(keys)}, got {by!r}")
        fixed_settings = {
            "window": self.window_kmh,
            "prominence": self.prominence_factor,
            "speeds": self.speed_range_kmh,
            "placebo scales": self.scale_range,
            "exclusion": self.exclusion,
        }
        names = list(dict.fromkeys(self.claim))
        for name, values in fixed_settings.items():
            for c in names if name != by else ():
                seen = {v for v, c_ in zip(values, self.claim, strict=True) if c_ == c}
                if len(seen) > 1:
                    raise ValueError(f"the table by {by!r} needs one value of the {name} per claim, got {sorted(seen)}")
        values, label = keys[by]
        out: dict[str, list] = {"claim": [(self.label or {}).get(c, c) for c in names]}
        for value in dict.fromkeys(values):
            cells = {}
            for i, (c, v) in enumerate(zip(self.claim, values, strict=True)):
                if v == value:
                    mark = " ✓" if self.survives[i] else ""
                    cells[c] = f"{self.k[i]}/{self.m[i]}, {sig(self.p_holm[i], 2)}{mark}"
            out[label(value)] = [cells[c] for c in names]
        return out

    def settings_held(self) -> dict[str, tuple[int, int]]:
        """Per claim (by its short label, else its name): in how many settings it holds, and how many there are.

        Returns
        -------
        dict of str to (int, int)

        Examples
        --------
        >>> from railride.figures.trust import MatchSensitivity
        >>> s = MatchSensitivity(["x", "x"], [1.0, 2.0], [1.0, 1.0], [(20.0, 250.0)] * 2, [(0.7, 1.4)] * 2,
        ...                      [0.03] * 2, [4, 4], [4, 3], [0.001, 0.2], [0.005, 0.6], 0.05, 2000, 0, {"x": "X"})
        >>> s.settings_held()
        {'X': (1, 2)}
        """
        out: dict[str, tuple[int, int]] = {}
        for c, ok in zip(self.claim, self.survives, strict=True):
            key = (self.label or {}).get(c, c)
            held, n = out.get(key, (0, 0))
            out[key] = (held + int(ok), n + 1)
        return out

    def summary(self) -> dict[str, list]:
        """Per claim: in how many settings it survives, and the range of its placebo and Holm p-values.

        Returns
        -------
        dict of str to list
            ``claim, settings, survives in, p placebo (min–max), p Holm (min–max)``.

        Examples
        --------
        >>> from railride.figures.trust import MatchSensitivity
        >>> s = MatchSensitivity(["x", "x"], [1.0, 2.0], [1.0, 1.0], [(20.0, 250.0)] * 2, [(0.7, 1.4)] * 2,
        ...                      [0.03] * 2, [4, 4], [4, 3], [0.001, 0.2], [0.005, 0.6], 0.05, 2000, 0)
        >>> s.summary()["p Holm (min–max)"]
        ['0.005–0.6']
        """
        from railride.formatting import sig

        names = list(dict.fromkeys(self.claim))
        out: dict[str, list] = {k: [] for k in ("claim", "settings", "survives in")}
        out["p placebo (min–max)"], out["p Holm (min–max)"] = [], []
        for name in names:
            rows = [i for i, c in enumerate(self.claim) if c == name]
            p = [self.p_placebo[i] for i in rows]
            q = [self.p_holm[i] for i in rows]
            out["claim"].append(name)
            out["settings"].append(len(rows))
            out["survives in"].append(f"{sum(self.survives[i] for i in rows)} of {len(rows)}")
            out["p placebo (min–max)"].append(f"{sig(min(p), 2)}–{sig(max(p), 2)}")
            out["p Holm (min–max)"].append(f"{sig(min(q), 2)}–{sig(max(q), 2)}")
        return out


def match_sensitivity_data(
    vehicle: rr.Vehicle,
    track: str = "low",
    *,
    windows_kmh: ArrayLike | None = (1.0, 2.0, 3.0, 4.0, 5.0),
    prominence_factors: ArrayLike = (1 / 3, 1.0, 3.0),
    scale_ranges: tuple[tuple[float, float], ...] = (evidence.PLACEBO_SCALE_RANGE,),
    exclusions: ArrayLike = (evidence.PLACEBO_EXCLUSION,),
    speed_ranges_kmh: Sequence[tuple[float, float]] | None = None,
    n_draws: int = 2_000,
    seed: int = 0,
    merge_kmh: float = evidence.MERGE_KMH,
    alpha: float = ALPHA,
) -> MatchSensitivity:
    """The verdicts of :func:`match_claims_data` over every combination of the settings given.

    The windows and prominence thresholds of the claims were chosen after looking
    at the curves; this shows whether the verdicts depend on them. The default grid
    is every window from 1 to 5 km/h (the same for all claims) and each claim's
    threshold divided and multiplied by 3, with the default placebo settings; pass
    ``windows_kmh=None`` (each claim's own window), ``prominence_factors=[1.0]``,
    ``scale_ranges=SENSITIVITY_SCALE_RANGES`` and ``exclusions=SENSITIVITY_EXCLUSIONS``
    to show what the placebo settings do instead, or ``speed_ranges_kmh`` to count
    the minima and test them over part of the speeds only (where the filtering
    velocities crowd less, above 50 km/h say).

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    track : {"low", "high"}
        Track quality (eq. 2).
    windows_kmh : array_like or None
        Windows [km/h], each applied to every claim; None: each claim's own.
    prominence_factors : array_like
        Multiples of each claim's prominence threshold, > 0.
    scale_ranges : sequence of (float, float)
        Ranges of the placebo scales.
    exclusions : array_like
        Excluded bands of ``|ln s|``.
    speed_ranges_kmh : sequence of (float, float), optional
        Speed ranges [km/h] within each claim's own (20–250 km/h): only the minima inside one are counted, and
        the placebo test runs over it. None: each claim's own range.
    n_draws : int
        Placebo scales per test (the grid runs many tests: fewer than :func:`match_claims_data`).
    seed : int
        Seed of the placebo scales (the same for every test).
    merge_kmh : float
        Merging distance of coincident minima [km/h].
    alpha : float
        Family-wise level of the verdicts.

    Returns
    -------
    MatchSensitivity
        Rows ordered by scale range, exclusion, prominence factor, speed range, window, claim.

    Raises
    ------
    TypeError
        If ``scale_ranges`` or ``speed_ranges_kmh`` is not a sequence of pairs, or a value has the wrong type.
    ValueError
        If a grid is empty or holds a value outside its domain, a speed range does not lie within a claim's, or
        ``alpha`` is not in (0, 1).

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> s = ft.match_sensitivity_data(rr.PAPER_VEHICLE, windows_kmh=[2.0, 4.0], prominence_factors=[1.0],
    ...                               n_draws=200)
    >>> len(s.claim), s.summary()["settings"]
    (10, [2, 2, 2, 2, 2])
    >>> s = ft.match_sensitivity_data(rr.PAPER_VEHICLE, windows_kmh=None, prominence_factors=[1.0], n_draws=200,
    ...                               speed_ranges_kmh=[(20.0, 250.0), (50.0, 250.0)])
    >>> s.table("speeds")["claim"][0], list(s.table("speeds"))[1:]
    ('PSD at C, bounce (Fig. 10a)', ['20–250 km/h', '50–250 km/h'])
    """
    alpha = _alpha(alpha)
    if isinstance(scale_ranges, (str, bytes)) or not isinstance(scale_ranges, (tuple, list)) or not scale_ranges:
        raise TypeError(f"scale_ranges must be a non-empty sequence of (lower, upper) pairs, got {scale_ranges!r}")
    factors = _grid("prominence_factors", prominence_factors)
    from railride._checks import real_array

    excl = [float(x) for x in np.atleast_1d(real_array("exclusions", exclusions, "")).ravel()]
    claims = _match_claims(vehicle, track)
    own = [(float(c.speed_kmh[0]), float(c.speed_kmh[-1])) for c in claims]
    range_sets = [own] if speed_ranges_kmh is None else [[r] * len(claims) for r in _ranges(speed_ranges_kmh, own)]
    window_sets = [[c.window_kmh for c in claims]]
    if windows_kmh is not None:
        window_sets = [[w] * len(claims) for w in _grid("windows_kmh", windows_kmh)]
    rows: dict[str, list] = {
        name: []
        for name in (
            "claim",
            "window_kmh",
            "prominence_factor",
            "speed_range_kmh",
            "scale_range",
            "exclusion",
            "m",
            "k",
            "p_placebo",
            "p_holm",
        )
    }
    for scale_range in scale_ranges:
        for x in excl:
            for factor in factors:
                found = [c.minima(factor, merge_kmh) for c in claims]
                for ranges, windows in itertools.product(range_sets, window_sets):
                    minima = [x[(x >= lo) & (x <= hi)] for x, (lo, hi) in zip(found, ranges, strict=True)]
                    tests = _test_claims(
                        vehicle,
                        claims,
                        minima,
                        windows,
                        ranges,
                        scale_range=scale_range,
                        exclusion=x,
                        n_draws=n_draws,
                        seed=seed,
                    )
                    p = [t.p_value for t in tests]
                    for c, r, w, t, q in zip(claims, ranges, windows, tests, evidence.holm_adjust(p), strict=True):
                        for name, value in (
                            ("claim", c.name),
                            ("window_kmh", w),
                            ("prominence_factor", factor),
                            ("speed_range_kmh", r),
                            ("scale_range", tuple(t.scale_range)),
                            ("exclusion", t.exclusion),
                            ("m", t.m),
                            ("k", t.k),
                            ("p_placebo", t.p_value),
                            ("p_holm", float(q)),
                        ):
                            rows[name].append(value)
    return MatchSensitivity(
        **rows, alpha=alpha, n_draws=int(n_draws), seed=int(seed), label={c.name: c.label for c in claims}
    )


@dataclass(frozen=True)
class PlaceboDistribution:
    """The placebo distribution of one claim: how often a wrong scale gives each number of matches.

    Attributes
    ----------
    claim : str
        The claim.
    label : str
        The claim, short.
    m, k : int
        Minima, and matches at the true scale.
    count : ndarray of int, shape (m + 1,)
        The possible numbers of matches, 0 to ``m``.
    share : ndarray, shape (m + 1,)
        Share of the placebo scales giving each count (sums to 1).
    p_value : float
        The claim's placebo p-value.
    n_draws : int
        Number of placebo scales.
    window_kmh : float
        Window of a match [km/h].

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> d = ft.placebo_distribution_data(ft.match_claims_data(rr.PAPER_VEHICLE, n_draws=500), 0)
    >>> d.count.tolist(), d.k
    ([0, 1, 2, 3, 4, 5], 5)
    """

    claim: str
    label: str
    m: int
    k: int
    count: NDArray[np.int64]
    share: NDArray[np.float64]
    p_value: float
    n_draws: int
    window_kmh: float


def placebo_distribution_data(claims: MatchClaims, claim: int | str = 0) -> PlaceboDistribution:
    """The placebo distribution of one claim of :func:`match_claims_data`, for a figure.

    Parameters
    ----------
    claims : MatchClaims
        From :func:`match_claims_data`.
    claim : int or str
        Position of the claim in ``claims.claim``, or the claim itself.

    Returns
    -------
    PlaceboDistribution

    Raises
    ------
    TypeError
        If ``claims`` is not a MatchClaims or ``claim`` is neither an int nor a str.
    ValueError
        If there is no such claim.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> c = ft.match_claims_data(rr.PAPER_VEHICLE, n_draws=500)
    >>> d = ft.placebo_distribution_data(c, c.claim[-1])
    >>> d.m, d.k, round(float(d.share.sum()), 12)
    (11, 9, 1.0)
    """
    if not isinstance(claims, MatchClaims):
        raise TypeError(f"claims must be a MatchClaims (from match_claims_data), got {type(claims).__name__}")
    if isinstance(claim, str):
        if claim not in claims.claim:
            raise ValueError(f"no claim {claim!r}; the claims are {claims.claim}")
        i = claims.claim.index(claim)
    elif isinstance(claim, (int, np.integer)) and not isinstance(claim, (bool, np.bool_)):
        if not -len(claims.claim) <= claim < len(claims.claim):
            raise ValueError(f"claim must be a position from 0 to {len(claims.claim) - 1}, got {claim}")
        i = int(claim) % len(claims.claim)
    else:
        raise TypeError(f"claim must be a position (int) or a claim (str), got {type(claim).__name__} {claim!r}")
    t = claims.tests[i]
    counts = np.bincount(t.k_placebo, minlength=t.m + 1)
    return PlaceboDistribution(
        claim=claims.claim[i],
        label=claims.label[i],
        m=t.m,
        k=t.k,
        count=np.arange(t.m + 1),
        share=counts / t.n_draws,
        p_value=t.p_value,
        n_draws=t.n_draws,
        window_kmh=t.window_kmh,
    )


@dataclass(frozen=True, eq=False)
class PlaceboPlot:
    """What :func:`plot_placebo_distribution` drew.

    Attributes
    ----------
    ax : matplotlib.axes.Axes
        The axes drawn into.
    bars : matplotlib.container.BarContainer
        One bar per number of matches (the placebo distribution).
    observed : matplotlib.lines.Line2D
        The vertical line at the observed number of matches.

    Examples
    --------
    >>> import matplotlib.pyplot as plt, railride as rr
    >>> from railride.figures import trust as ft
    >>> d = ft.placebo_distribution_data(ft.match_claims_data(rr.PAPER_VEHICLE, n_draws=200), 1)
    >>> drawn = ft.plot_placebo_distribution(d)
    >>> len(drawn.bars), drawn.observed.get_xdata()[0]
    (6, 2)
    >>> plt.close(drawn.ax.figure)
    """

    ax: object
    bars: object
    observed: object


def plot_placebo_distribution(data: PlaceboDistribution, *, ax=None) -> PlaceboPlot:
    """Bars: the share of placebo scales giving each number of matches; a line: the number at the true scale.

    Draws into ``ax`` if given (python-control's pattern: a figure of several
    claims passes one axes each); otherwise into a new figure in the house style.
    No global style is changed.

    Parameters
    ----------
    data : PlaceboDistribution
        From :func:`placebo_distribution_data`.
    ax : matplotlib.axes.Axes, optional
        The axes to draw into.

    Returns
    -------
    PlaceboPlot
        The axes, the bars and the line drawn.

    Examples
    --------
    >>> import matplotlib.pyplot as plt, railride as rr
    >>> from railride.figures import trust as ft
    >>> c = ft.match_claims_data(rr.PAPER_VEHICLE, n_draws=200)
    >>> fig, axes = plt.subplots(1, 2)
    >>> drawn = [ft.plot_placebo_distribution(ft.placebo_distribution_data(c, i), ax=a) for i, a in enumerate(axes)]
    >>> drawn[1].ax is axes[1], drawn[1].ax.get_xlabel()
    (True, 'minima within 2 km/h')
    >>> plt.close(fig)
    """
    from railride.formatting import fixed, sig
    from railride.plotting import house_style

    if ax is None:
        with house_style():
            _, ax = paper_figure("trust-placebo-one", height_in=3.4)
    bars = ax.bar(
        data.count, data.share, width=0.8, color="0.65", label=f"{data.n_draws:,} placebo scales".replace(",", " ")
    )
    observed = ax.axvline(data.k, color="#c0392b", lw=2.0, label="true scale")
    ax.set_xlim(-0.6, data.m + 0.6)
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_ylim(0.0, 1.3 * float(data.share.max()))
    ax.set_xlabel(f"minima within {fixed(data.window_kmh, 0)} km/h")
    ax.set_ylabel("share of scales")
    ax.set_title(f"{data.label}: {data.k} of {data.m}, p = {sig(data.p_value, 2)}")
    return PlaceboPlot(ax, bars, observed)


@styled
def plot_placebo_distributions(data: MatchClaims, *, ax=None):
    """The placebo distribution of every match claim, one panel each (:func:`plot_placebo_distribution`).

    Parameters
    ----------
    data : MatchClaims
        From :func:`match_claims_data`.
    ax : sequence of Axes, optional
        Draw into these, one per claim, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> fig = ft.plot_placebo_distributions(ft.match_claims_data(rr.PAPER_VEHICLE, n_draws=200))
    >>> len(fig.axes), fig.axes[0].get_title()
    (5, 'PSD at C, bounce (Fig. 10a): 5 of 5, p = 0.005')
    """
    n = len(data.claim)
    fig, axes = paper_figure("trust-placebo", n, 1, height_in=1.75 * n + 0.6, ax=ax)
    drawn = [plot_placebo_distribution(placebo_distribution_data(data, i), ax=a) for i, a in enumerate(np.ravel(axes))]
    fig.legend(handles=[drawn[0].bars, drawn[0].observed], loc="outside lower center", ncol=2)
    return fig


@dataclass(frozen=True)
class Sensitivity250:
    """N_MVZ at C, B1, B2 near 250 km/h for each choice the paper leaves open.

    Attributes
    ----------
    case : list of str
        What was changed (the first is the base case).
    C, B1, B2 : list of float
        N_MVZ at each point.

    Examples
    --------
    >>> from railride.figures.trust import Sensitivity250
    >>> Sensitivity250(["base"], [1.9], [1.8], [2.0]).ranking()
    ['B2 > C > B1']
    """

    case: list[str]
    C: list[float]
    B1: list[float]
    B2: list[float]

    def ranking(self) -> list[str]:
        """The order of the points in each case.

        Returns
        -------
        list of str

        Examples
        --------
        >>> from railride.figures.trust import Sensitivity250
        >>> Sensitivity250(["a", "b"], [1.9, 1.0], [1.8, 2.0], [2.0, 3.0]).ranking()
        ['B2 > C > B1', 'B2 > B1 > C']
        """
        return [ranking({"C": c, "B1": b1, "B2": b2}) for c, b1, b2 in zip(self.C, self.B1, self.B2, strict=True)]

    def columns(self) -> dict[str, list]:
        """Table columns: the indices rounded, the ranking and the class of Table 2 at B2.

        Returns
        -------
        dict of str to list

        Examples
        --------
        >>> from railride.figures.trust import Sensitivity250
        >>> Sensitivity250(["base"], [1.9], [1.8], [2.0]).columns()["class at B2 (Table 2)"]
        ['medium']
        """
        from railride.formatting import fixed

        return {
            "case": self.case,
            "N_MVZ at C": [fixed(x, 3) for x in self.C],
            "at B1": [fixed(x, 3) for x in self.B1],
            "at B2": [fixed(x, 3) for x in self.B2],
            "ranking": self.ranking(),
            "class at B2 (Table 2)": [rr.comfort_category(x) for x in self.B2],
        }


def sensitivity_250_data(vehicle: rr.Vehicle, track: str = "low", speed_kmh: float = 250.0) -> Sensitivity250:
    """N_MVZ near ``speed_kmh`` under each open choice: bending damping, the Q values of W_ab, direction, speed.

    * bending damping ratio 0, 1, 3, 5 % (the vehicle's own value is the base case);
    * ``Q_3`` of ``W_b`` at ``f_5`` (not given by the paper) 0.63 instead of the standard's 0.8;
    * the literal reading of eq. (20): ``Q = 0.63`` on the 100 Hz low-pass of ``W_a``
      (emulated by the gain ratio on the transfer, as in the comfort chapter);
    * running backwards (every wheelset delay reversed);
    * the speed 5 and 10 km/h either side.

    Parameters
    ----------
    vehicle : Vehicle
        The base vehicle.
    track : {"low", "high"}
        Track quality (eq. 2).
    speed_kmh : float
        The speed [km/h].

    Returns
    -------
    Sensitivity250

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> ft.sensitivity_250_data(rr.PAPER_VEHICLE).ranking()[0]
    'B2 > C > B1'
    """
    from dataclasses import replace

    from railride.weighting import PAPER_LITERAL_WB

    cases: list[tuple[str, rr.ComfortIndex]] = []
    speeds = [speed_kmh + dv for dv in (-10.0, -5.0, 0.0, 5.0, 10.0)]
    tr = rr.point_transfer(vehicle, rr.comfort_grid(vehicle=vehicle, speed_kmh=speeds))  # built for this vehicle
    cases.append(
        (
            f"base ({100 * vehicle.bending_damping_ratio:g} % bending damping, Q_3 = 0.8)",
            rr.comfort_index(tr, speed_kmh, track),
        )
    )
    for zeta in (0.0, 0.01, 0.03, 0.05):
        if abs(zeta - vehicle.bending_damping_ratio) > 1e-12:
            cases.append(
                (
                    f"bending damping {100 * zeta:g} %",
                    rr.comfort_index(vehicle.replace(bending_damping_ratio=zeta), speed_kmh, track),
                )
            )
    c = rr.EN12299_WB
    q3 = replace(c, q3=c.q2)
    cases.append((f"W_b: Q_3 = {c.q2:g} at f_5", rr.comfort_index(tr, speed_kmh, track, weighting=q3)))
    cases.append(
        (
            f"W_a: Q = {PAPER_LITERAL_WB.lowpass_q:g} on the {c.f2:g} Hz low-pass (literal eq. 20)",
            rr.comfort_index(tr, speed_kmh, track, weighting=PAPER_LITERAL_WB),
        )
    )
    cases.append(("running backwards", rr.comfort_index(tr.reversed(), speed_kmh, track)))
    for dv in (-10.0, -5.0, 5.0, 10.0):
        cases.append((f"speed {speed_kmh + dv:g} km/h", rr.comfort_index(tr, speed_kmh + dv, track)))
    return Sensitivity250(
        [name for name, _ in cases],
        [float(ci.C) for _, ci in cases],
        [float(ci.B1) for _, ci in cases],
        [float(ci.B2) for _, ci in cases],
    )


ROUGH_STRETCH = (1.0,) * 9 + (3.0,)
"""Relative amplitudes of the sectioned track of the chapter: a zone of ten equal sections, the last three times
as rough as the others (the same overall rms as the stationary track: :func:`railride.standard.section_envelope`)."""


def _standard_figure(vehicle: rr.Vehicle) -> StandardSweep:
    return standard_sweep_data(vehicle, [50.0, 150.0, 250.0], sections=ROUGH_STRETCH)


def _psd_map_figure(vehicle: rr.Vehicle) -> tuple[PsdMap, tuple[FilteringLines, ...]]:
    from railride import maps

    speeds = np.arange(20.0, 250.0 + 1e-9, 1.0)
    return maps.psd_map(vehicle, speeds, np.geomspace(0.3, 20.0, 300)), maps.filtering_lines(vehicle, 30)


def _comfort_map_figure(vehicle: rr.Vehicle) -> tuple[ComfortBendingMap, tuple[FilteringLines, ...]]:
    from railride import maps

    speeds = np.arange(40.0, 250.0 + 1e-9, 2.0)
    bending = np.round(np.arange(7.0, 10.0 + 1e-9, 0.25), 2)
    return maps.comfort_bending_map(vehicle, speeds, bending), maps.filtering_lines(vehicle, 10)


BOOK_FIGURES: dict[str, PaperFigure] = {
    "trust-standard": PaperFigure(
        "trust-standard", "Standard method against the Gaussian shortcut", _standard_figure, plot_standard_vs_gaussian
    ),
    "trust-rms5": PaperFigure(
        "trust-rms5",
        "The 5-s rms values at 250 km/h",
        _standard_figure,
        lambda data: plot_rms_distribution(data, 250.0, "C"),
    ),
    "trust-sperling": PaperFigure(
        "trust-sperling",
        "Sperling's index and the comfort index",
        lambda vehicle: index_comparison_data(vehicle, np.arange(20.0, 250.0 + 1e-9, 1.0)),
        plot_index_comparison,
    ),
    "trust-placebo": PaperFigure(
        "trust-placebo",
        "Placebo distributions of the match claims",
        lambda vehicle: match_claims_data(vehicle, n_draws=2000),
        plot_placebo_distributions,
    ),
    "trust-psd-map": PaperFigure(
        "trust-psd-map", "The acceleration PSD as a map", _psd_map_figure, lambda data: plot_psd_map(*data)
    ),
    "trust-comfort-map": PaperFigure(
        "trust-comfort-map",
        "The comfort index as a map",
        _comfort_map_figure,
        lambda data: plot_comfort_bending_map(*data),
    ),
}
"""The book's own figures in this chapter (beyond the paper), by key: each drawn as the chapter draws it (the
legibility test checks them for Table 1; the grids are coarser than the chapter's where that only thins the data)."""
