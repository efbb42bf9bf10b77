"""Figures of the chapter "How far the paper can be trusted": compute (``*_data``) and plot (``plot_*``) apart.

Each ``plot_*`` function takes the data and returns the Figure; nothing here
computes physics beyond calling the library.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from matplotlib.colors import LogNorm
from matplotlib.ticker import FixedLocator, MaxNLocator, NullLocator, PercentFormatter
from scipy.stats import norm

import railride as rr
from railride.figures.filtering import EQUATION_STYLE
from railride.figures.style import POINT_COLORS, paper_figure, styled
from railride.results.maps import ComfortBendingMap, FilteringLines, PsdMap
from railride.results.standard import RoughShare, StandardSweep
from railride.results.trust import IndexComparison


@styled
def plot_standard_vs_gaussian(data: StandardSweep, *, ax=None):
    """(a) The standard method's N_MV and the paper's N_MVZ over speed; (b) their ratio, stationary and sectioned.

    Lines: on the fine grid, the expectation of N_MV from the spectrum alone (``6 sigma q``, solid) and N_MVZ
    (dashed, (a)). Markers: the mean over the records at each speed of the sweep, with bars of ± one record's
    standard deviation (circles: stationary track; triangles: the sectioned track, if the sweep has one). Dotted
    (a): the class boundaries of Table 2.

    Parameters
    ----------
    data : StandardSweep
        From :func:`railride.results.standard_sweep_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import plot_standard_vs_gaussian
    >>> from railride.results import standard_sweep_data
    >>> sw = standard_sweep_data(rr.PAPER_VEHICLE, [100.0, 200.0], n_realisations=10, sections=[1.0, 3.0])
    >>> fig = plot_standard_vs_gaussian(sw)
    >>> len(fig.axes), len(fig.legends)   # one legend, below the panels
    (2, 1)
    """
    fig, ax = paper_figure("trust-standard", 2, 1, height_in=6.4, ax=ax, sharex=True)
    v, fine = data.speed_kmh, data.fine_speed_kmh
    n_mvz, fine_mvz, predicted = data.n_mvz(), data.fine_n_mvz(), data.predicted()
    runs = [(False, "o")] + ([] if data.records_sectioned is None else [(True, "^")])
    for k, point in enumerate(rr.POINTS):
        c = POINT_COLORS[point]
        ax[0].plot(fine, fine_mvz[k], color=c, lw=1.1, ls="--")
        ax[0].plot(fine, predicted[k], color=c, lw=1.4, label=point)
        ax[1].plot(fine, predicted[k] / fine_mvz[k], color=c, lw=1.2)
        for sectioned, marker in runs:
            mean, sd = data.mean(sectioned=sectioned)[k], data.spread(sectioned=sectioned)[k]
            style = {"color": c, "marker": marker, "ms": 4.5, "ls": "none", "capsize": 2, "lw": 0.9}
            if not sectioned:
                ax[0].errorbar(v, mean, yerr=sd, **style)
            ax[1].errorbar(v, mean / n_mvz[k], yerr=sd / n_mvz[k], mfc="none" if sectioned else c, **style)
    for bound, _ in rr.COMFORT_SCALE[:2]:
        ax[0].axhline(bound, color="0.5", lw=0.8, ls=":")
    ax[0].set_ylabel("comfort index (–)")
    ax[0].set_title("(a) standard $N_{MV}$ (solid, markers), paper's $N_{MVZ}$ (dashed)")
    ax[1].axhline(1.0, color="0.5", lw=0.8)
    ax[1].set_ylabel("$N_{MV}$ / $N_{MVZ}$ (–)")
    sec = ", sectioned track (triangles)" if len(runs) > 1 else ""
    ax[1].set_title(f"(b) ratio: stationary (line, circles){sec}")
    ax[1].set_xlabel("speed (km/h)")
    ax[1].set_xlim(fine.min() - 2.0, fine.max() + 2.0)
    fig.legend(
        handles=[line for line in ax[0].get_lines() if line.get_label() in rr.POINTS],
        loc="outside lower center",
        ncol=3,
    )
    return fig


@styled
def plot_rms_distribution(data: StandardSweep, speed_kmh: float, point: str = "C", *, ax=None):
    """Histogram of the records' 5-s rms values over sigma at one speed, with the mean 95th percentile of each track.

    With a sectioned track in the sweep, its 5-s values are drawn too (outlined), with their mean 95th percentile.

    Parameters
    ----------
    data : StandardSweep
        From :func:`railride.results.standard_sweep_data`.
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
    >>> from railride.figures import plot_rms_distribution
    >>> from railride.results import standard_sweep_data
    >>> sw = standard_sweep_data(rr.PAPER_VEHICLE, [100.0, 200.0], n_realisations=10)
    >>> plot_rms_distribution(sw, 200.0, "B2").axes[0].get_title()
    'point B2, 200 km/h, 10 records'
    """
    from railride.formatting import fixed

    i = int(np.argmin(np.abs(data.speed_kmh - speed_kmh)))
    k = rr.POINTS.index(point)
    fig, ax = paper_figure("trust-rms5", height_in=4.2, ax=ax)
    runs = [(data.rms_5s, False)] + ([] if data.rms_5s_sectioned is None else [(data.rms_5s_sectioned, True)])
    sigma = float(data.sigma[k, i])
    top = max(float(rms[i, :, k].max()) / sigma for rms, _ in runs)
    bins = np.linspace(0.0, 1.05 * top, 50)
    for rms, sectioned in runs:
        x = rms[i, :, k].ravel() / sigma
        p95 = float(data.p95_over_sigma(sectioned=sectioned)[k, i])
        if sectioned:
            ax.hist(x, bins=bins, histtype="step", color="k", lw=1.2, label="5-s rms / σ, sectioned track")
            ax.axvline(p95, color="k", lw=1.5, ls="-.", label=f"its mean P95: {fixed(p95, 2)} σ")
        else:
            ax.hist(x, bins=bins, color=POINT_COLORS[point], alpha=0.6, label="5-s rms / σ, stationary track")
            ax.axvline(p95, color="k", lw=1.5, ls="--", label=f"its mean P95: {fixed(p95, 2)} σ")
    ax.axvline(norm.ppf(0.95), color="#c0392b", lw=1.5, label=f"Φ⁻¹(0.95) = {fixed(norm.ppf(0.95), 3)} (eqs. 26-27)")
    ax.set_xlabel("5-s rms of the weighted acceleration / σ (–)")
    ax.set_ylabel("count")
    ax.set_title(f"point {point}, {fixed(float(data.speed_kmh[i]), 0)} km/h, {data.n_records} records")
    fig.legend(loc="outside lower center", ncol=2)
    return fig


@styled
def plot_rough_share(data: RoughShare, point: str = "C", *, ax=None):
    """The standard's index on a rough stretch over its value on the stationary track, against the rough share.

    Lines: the mean over the records for each contrast; open markers: the records on each checked track, filled
    markers with bars of ± 2 standard errors (:attr:`RoughShare.simulated_error`): the time-domain simulation of
    the same tracks; dotted: the share of the windows above the 95th percentile.

    Parameters
    ----------
    data : RoughShare
        From :func:`railride.results.rough_share_data`.
    point : {"C", "B1", "B2"}
        The point shown.
    ax : Axes, optional
        Draw into this axes instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import plot_rough_share
    >>> from railride.results import rough_share_data
    >>> rs = rough_share_data(rr.PAPER_VEHICLE, 200.0, n_realisations=10)
    >>> plot_rough_share(rs).axes[0].get_xlabel()
    'share of the zone that is rough'
    """
    from railride.formatting import fixed, sig

    k = rr.POINTS.index(point)
    fig, ax = paper_figure("trust-share", height_in=4.0, ax=ax)
    shades = np.linspace(0.35, 0.0, data.contrast.size) if data.contrast.size > 1 else [0.0]
    for c, shade in zip(range(data.contrast.size), shades, strict=True):
        ax.plot(data.share, data.ratio[c, k], color=str(shade), lw=1.4,
                label=f"rough stretch {sig(float(data.contrast[c]), 2)} × as rough")  # fmt: skip
    for j in range(data.check_share.size):
        x = data.check_share[j]
        ax.plot(x, data.check_ratio[j, k], "o", mfc="none", mec=POINT_COLORS[point], ms=7,
                label="records, checked track" if j == 0 else None)  # fmt: skip
        ax.errorbar(x, data.simulated_ratio[j, k], yerr=2 * data.simulated_error[j, k], fmt="s", ms=4,
                    color=POINT_COLORS[point], capsize=3,
                    label=f"time domain, {data.n_simulated} records" if j == 0 else None)  # fmt: skip
    ax.axhline(1.0, color="0.5", lw=0.8)
    ax.axvline(data.top_share, color="0.5", lw=0.8, ls=":")
    ax.set_xscale("log")
    ax.xaxis.set_major_locator(FixedLocator([0.02, 0.05, 0.1, 0.2, 0.5, 1.0]))
    ax.xaxis.set_minor_locator(NullLocator())
    ax.xaxis.set_major_formatter(PercentFormatter(1.0, decimals=0))
    ax.set_xlabel("share of the zone that is rough")
    ax.set_ylabel("$N_{MV}$ / $N_{MV}$ stationary (–)")
    ax.set_title(f"point {point}, {fixed(data.speed_kmh, 0)} km/h, the same overall rms")
    fig.legend(loc="outside lower center", ncol=2)
    return fig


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
    >>> from railride.figures import plot_index_comparison
    >>> from railride.results import index_comparison_data
    >>> len(plot_index_comparison(index_comparison_data(rr.PAPER_VEHICLE, [100.0, 200.0])).axes)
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
        From :func:`railride.results.maps.psd_map`.
    lines : tuple of FilteringLines
        From :func:`railride.results.maps.filtering_lines`.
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
    >>> from railride.figures import plot_psd_map
    >>> from railride.results import maps
    >>> m = maps.psd_map(rr.PAPER_VEHICLE, [50.0, 100.0], [1.0, 8.0])
    >>> len(plot_psd_map(m, maps.filtering_lines(rr.PAPER_VEHICLE, 3)).axes)   # three panels and a colour bar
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
    many km/h of speed (:meth:`ComfortBendingMap.detrended`: the steady rise with speed removed, so the minima
    show as dark bands); with None, N_MVZ itself.

    Parameters
    ----------
    data : ComfortBendingMap
        From :func:`railride.results.maps.comfort_bending_map`.
    lines : tuple of FilteringLines
        From :func:`railride.results.maps.filtering_lines`.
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
    >>> from railride.figures import plot_comfort_bending_map
    >>> from railride.results import maps
    >>> m = maps.comfort_bending_map(rr.PAPER_VEHICLE, [100.0, 110.0, 120.0], [7.5, 8.5])  # 3 panels, 1 colour bar
    >>> len(plot_comfort_bending_map(m, maps.filtering_lines(rr.PAPER_VEHICLE, 3), trend_kmh=None).axes)
    4
    """
    fig, ax = paper_figure("trust-comfort-map", 3, 1, height_in=7.7, ax=ax, sharex=True)
    v_range = (float(data.speed_kmh[0]), float(data.speed_kmh[-1]))
    f_range = (float(data.bending_hz[0]), float(data.bending_hz[-1]))
    values = data.n_mv if trend_kmh is None else data.detrended(trend_kmh)
    label = "$N_{MVZ}$ (–)" if trend_kmh is None else f"$N_{{MVZ}}$ / {trend_kmh:g}-km/h running mean (–)"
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
        ax[k].set_ylabel("free-free bending (Hz)")
        ax[k].grid(False)
    fig.colorbar(mesh, ax=ax, label=label, shrink=0.6)
    ax[-1].set_xlabel("speed (km/h)")
    handles, labels = ax[0].get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="outside lower center", ncol=len(labels))
    return fig


# --------------------------------------------------------------------------- the match claims (railride.evidence)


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
    """

    ax: object
    bars: object
    observed: object


def plot_placebo_distribution(data, *, ax=None) -> PlaceboPlot:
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
    >>> from railride.claims.match import match_claims_data
    >>> from railride.figures import plot_placebo_distribution
    >>> c = match_claims_data(rr.PAPER_VEHICLE, n_draws=200)
    >>> fig, axes = plt.subplots(1, 2)
    >>> drawn = [plot_placebo_distribution(c.distribution(i), ax=a) for i, a in enumerate(axes)]
    >>> drawn[1].ax is axes[1], drawn[1].ax.get_xlabel()
    (True, 'minima within 2 km/h')
    >>> plt.close(fig)
    """
    from railride.figures.style import house_style
    from railride.formatting import fixed, sig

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
def plot_placebo_distributions(data, *, ax=None):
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
    >>> from railride.claims.match import match_claims_data
    >>> from railride.figures import plot_placebo_distributions
    >>> fig = plot_placebo_distributions(match_claims_data(rr.PAPER_VEHICLE, n_draws=200))
    >>> len(fig.axes), fig.axes[0].get_title()
    (5, 'PSD at C, bounce (Fig. 10a): 5 of 5, p = 0.005')
    """
    n = len(data.claim)
    fig, axes = paper_figure("trust-placebo", n, 1, height_in=1.75 * n + 0.6, ax=ax)
    drawn = [plot_placebo_distribution(data.distribution(i), ax=a) for i, a in enumerate(np.ravel(axes))]
    fig.legend(handles=[drawn[0].bars, drawn[0].observed], loc="outside lower center", ncol=2)
    return fig
