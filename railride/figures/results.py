"""Figures of the book's results chapter, Figs. 9–13 (the plots; their data from :mod:`railride.results`).

Each ``figNN_data(vehicle, ...)`` of :mod:`railride.results` computes what the paper's Fig. NN
shows for any vehicle, each ``plot_figNN(data)`` here draws it. The resonance frequencies at
which Figs. 9–10 are cut come from :func:`railride.paper.resonance_frequencies`
(the paper's 1.17, 1.53 and 8 Hz for Table 1, the vehicle's own modes
otherwise). Every comfort index is solved on a grid built for its vehicle
(:func:`railride.comfort_grid`). What the chapter reads off the figures (the
minima, the filtering velocity nearest each one, the verdicts on the paper's
statements) is computed in :mod:`railride.claims.results`; the readings that
are physics live in :mod:`railride.analysis` and :mod:`railride.geometric`.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D
from matplotlib.ticker import FixedFormatter, FixedLocator, NullFormatter, NullLocator

from railride.figures.filtering import EQUATION_STYLE, mark_families
from railride.figures.style import POINT_COLORS, paper_figure, styled
from railride.response import POINTS
from railride.results.results import CURVES_FIG10, Fig09Data, Fig10Data, Fig11Data, Fig12Data, Fig13Data
from railride.vehicle import PAPER_VEHICLE, Vehicle, checked_vehicle  # noqa: F401 (PAPER_VEHICLE: the doctests)

SPEED_TICKS_KMH = (20, 30, 50, 100, 150, 200, 250)
"""Labelled speeds of the logarithmic speed axes (Figs. 10, 11(b))."""


def _log_speed_axis(ax, lo: float, hi: float) -> None:
    """A logarithmic speed axis from ``lo`` to ``hi`` km/h, labelled at the round speeds of :data:`SPEED_TICKS_KMH`."""
    ax.set_xscale("log")
    ax.set_xlim(lo, hi)
    ticks = [t for t in SPEED_TICKS_KMH if lo <= t <= hi]
    ax.xaxis.set_major_locator(FixedLocator(ticks))
    ax.xaxis.set_major_formatter(FixedFormatter([f"{t:g}" for t in ticks]))
    ax.xaxis.set_minor_locator(NullLocator())
    ax.xaxis.set_minor_formatter(NullFormatter())


# --------------------------------------------------------------------------- Fig. 9


@styled
def plot_fig09(data: Fig09Data, *, ax=None):
    """Fig. 9: the PSD at C, B1 and B2 (three rows, shared axes), one line per speed, resonances dotted.

    Parameters
    ----------
    data : Fig09Data
        From :func:`fig09_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> from railride import PAPER_VEHICLE
    >>> from railride.figures import plot_fig09
    >>> from railride.results import fig09_data
    >>> fig = plot_fig09(fig09_data(PAPER_VEHICLE, speeds_kmh=[100.0, 200.0], f_hz=np.linspace(0.5, 20.0, 40)))
    >>> [ax.get_title() for ax in fig.axes]
    ['(a) point C', '(b) point B1', '(c) point B2']
    >>> [len(ax.get_lines()) for ax in fig.axes]  # two speeds and three resonance markers per panel
    [5, 5, 5]
    >>> [t.get_text() for t in fig.legends[0].get_texts()]  # below the panels, clear of the data
    ['100 km/h', '200 km/h', 'carbody modes: 1.17, 1.53, 8 Hz']
    >>> plt.close(fig)
    """
    fig, ax = paper_figure(9, 3, 1, height_in=7.4, ax=ax, sharex=True, sharey=True)
    shades = plt.cm.viridis(np.linspace(0.0, 0.85, data.speed_kmh.size))
    for k, point in enumerate(POINTS):
        for j, speed in enumerate(data.speed_kmh):
            ax[k].loglog(data.f_hz, data.psd[j, k], color=shades[j], lw=1.1, label=f"{speed:.0f} km/h")
        for fr in data.resonances_hz.values():
            ax[k].axvline(fr, color="0.55", ls=":", lw=0.8)
        ax[k].set_title(f"({'abc'[k]}) point {point}")
        ax[k].set_ylabel("PSD ((m/s²)²/(rad/s))")
    ax[-1].set_xlabel("frequency (Hz)")
    ax[-1].set_xlim(data.f_hz[0], data.f_hz[-1])
    ax[0].set_ylim(1e-8, 1.0)
    handles = ax[0].get_lines()[: data.speed_kmh.size]
    resonances = ", ".join(f"{x:.3g}" for x in data.resonances_hz.values())
    handles.append(Line2D([], [], color="0.55", ls=":", lw=0.8, label=f"carbody modes: {resonances} Hz"))
    fig.legend(handles=handles, loc="outside lower center", ncol=3)
    return fig


# --------------------------------------------------------------------------- Fig. 10


@styled
def plot_fig10(data: Fig10Data, *, ax=None):
    """Fig. 10: three rows (bounce at C, pitch at B1 and B2, bending at C) against speed, filtering ticks on top.

    Parameters
    ----------
    data : Fig10Data
        From :func:`fig10_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> from railride import PAPER_VEHICLE
    >>> from railride.figures import plot_fig10
    >>> from railride.results import fig10_data
    >>> fig = plot_fig10(fig10_data(PAPER_VEHICLE, speeds_kmh=np.linspace(100.0, 200.0, 11)))
    >>> [ax.get_title() for ax in fig.axes]
    ['(a) bounce resonance 1.17 Hz', '(b) pitch resonance 1.53 Hz', '(c) bending resonance 8 Hz']
    >>> [t.get_text() for t in fig.legends[0].get_texts()]  # one legend, below the panels
    ['PSD at C', 'PSD at B1', 'PSD at B2', 'eq. (28)', 'eq. (29)', 'eq. (30)', 'eq. (31)']
    >>> fig.axes[0].get_xscale()  # the filtering velocities crowd as 1/n: a logarithmic speed axis keeps them apart
    'log'
    >>> plt.close(fig)
    """
    fig, ax = paper_figure(10, 3, 1, height_in=7.8, ax=ax, sharex=True)
    lo, hi = float(data.speed_kmh[0]), float(data.speed_kmh[-1])
    for axis, (tag, mode) in zip(ax, (("a", "bounce"), ("b", "pitch"), ("c", "bending")), strict=True):
        mark_families(axis, data.families[mode], lo, hi)
        for point, m in CURVES_FIG10:
            if m == mode:
                axis.semilogy(
                    data.speed_kmh,
                    data.curve(point, mode),
                    color=POINT_COLORS[point],
                    lw=1.5,
                    label=f"PSD at {point}",
                )
        axis.set_title(f"({tag}) {mode} resonance {data.resonances_hz[mode]:.3g} Hz")
        axis.set_ylabel("PSD ((m/s²)²/(rad/s))")
        bottom, top = axis.get_ylim()
        axis.set_ylim(bottom, top * 30)  # head room for the rows of ticks
        _log_speed_axis(axis, lo, hi)
    ax[-1].set_xlabel("speed (km/h)")
    handles = {}
    for axis in ax:
        for line in axis.get_lines():
            handles.setdefault(line.get_label(), line)
    order = [f"PSD at {p}" for p in POINTS] + [f"eq. ({eq})" for eq in EQUATION_STYLE]
    fig.legend(handles=[handles[k] for k in order if k in handles], loc="outside lower center", ncol=4)
    return fig


# --------------------------------------------------------------------------- Fig. 11


@styled
def plot_fig11(data: Fig11Data, *, ax=None):
    """Fig. 11: (a) the spectrum at C near the bending peak; (b) the PSD at C at the free–free bending frequency
    ``f_c`` (eq. 9) against speed.

    Parameters
    ----------
    data : Fig11Data
        From :func:`fig11_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> from railride import PAPER_VEHICLE
    >>> from railride.figures import plot_fig11
    >>> from railride.results import fig11_data
    >>> d = fig11_data(PAPER_VEHICLE, bending_hz=[7.0, 10.0], f_hz=np.linspace(4.0, 12.0, 9),
    ...                speeds_kmh=[100.0, 150.0, 200.0])
    >>> fig = plot_fig11(d)
    >>> [len(ax.get_lines()) for ax in fig.axes]  # one line per bending frequency in each panel
    [2, 2]
    >>> [t.get_text() for t in fig.legends[0].get_texts()]
    ['$f_c$ = 7 Hz', '$f_c$ = 10 Hz']
    >>> plt.close(fig)
    """
    fig, ax = paper_figure(11, 2, 1, height_in=5.9, ax=ax)
    shades = plt.cm.plasma(np.linspace(0.0, 0.8, data.bending_hz.size))
    for fb, spec, at, col in zip(data.bending_hz, data.spectrum, data.at_bending, shades, strict=True):
        ax[0].semilogy(data.f_hz, spec[0], color=col, label=f"$f_c$ = {fb:g} Hz")
        ax[1].semilogy(data.speed_kmh, at, color=col, label=f"$f_c$ = {fb:g} Hz")
    ax[0].set_xlim(max(data.f_hz[0], data.bending_hz[0] - 3.0), min(data.f_hz[-1], data.bending_hz[-1] + 2.0))
    ax[0].set_ylim(1e-6, 0.1)
    ax[0].set_xlabel("frequency (Hz)")
    ax[0].set_ylabel("PSD ((m/s²)²/(rad/s))")
    ax[0].set_title(f"(a) PSD at C, {data.spectrum_speed_kmh:.0f} km/h")
    fig.legend(handles=ax[0].get_lines(), loc="outside lower center", ncol=min(4, data.bending_hz.size))
    ax[1].set_xlim(max(40.0, data.speed_kmh[0]), data.speed_kmh[-1])
    ax[1].set_xlabel("speed (km/h)")
    ax[1].set_ylabel("PSD at $f_c$ ((m/s²)²/(rad/s))")
    ax[1].set_title("(b) PSD at C at the free–free bending frequency $f_c$")
    return fig


# --------------------------------------------------------------------------- Fig. 12


@styled
def plot_fig12(data: Fig12Data, *, ax=None):
    """Fig. 12: N_MVZ at C, B1, B2 against speed (the paper's values at 250 km/h as circles, Table 1 only).

    Parameters
    ----------
    data : Fig12Data
        From :func:`fig12_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from railride import PAPER_VEHICLE
    >>> from railride.figures import plot_fig12
    >>> from railride.results import fig12_data
    >>> fig = plot_fig12(fig12_data(PAPER_VEHICLE, speeds_kmh=[100.0, 150.0, 250.0]))
    >>> [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    ['point C', 'point B1', 'point B2', 'paper, 250 km/h']
    >>> plt.close(fig)
    """
    fig, ax = paper_figure(12, height_in=3.3, ax=ax)
    for k, point in enumerate(POINTS):
        ax.plot(data.speed_kmh, data.n_mv[k], color=POINT_COLORS[point], label=f"point {point}")
        if data.paper_250 is not None:
            ax.plot(250.0, data.paper_250[point], "o", mfc="none", color=POINT_COLORS[point], ms=7)
    if data.paper_250 is not None:
        ax.plot([], [], "o", mfc="none", color="0.3", label="paper, 250 km/h")
    ax.set_xlabel("speed (km/h)")
    ax.set_ylabel("comfort index $N_{MVZ}$ (–)")
    ax.set_xlim(data.speed_kmh[0], data.speed_kmh[-1] + 5.0)
    ax.legend(loc="upper left")
    return fig


# --------------------------------------------------------------------------- Fig. 13


@styled
def plot_fig13(data: Fig13Data, *, ax=None):
    """Fig. 13: N_MVZ at C, B1, B2 (three rows) against the free–free bending frequency, one line per speed.

    Parameters
    ----------
    data : Fig13Data
        From :func:`fig13_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from railride import PAPER_VEHICLE
    >>> from railride.figures import plot_fig13
    >>> from railride.results import fig13_data
    >>> d = fig13_data(PAPER_VEHICLE, bending_hz=[7.0, 8.0, 10.0], speeds_kmh=[150.0, 250.0],
    ...                cut_speeds_kmh=[150.0, 250.0])
    >>> fig = plot_fig13(d)
    >>> [len(ax.get_lines()) for ax in fig.axes]  # one line per cut speed in each panel
    [2, 2, 2]
    >>> [t.get_text() for t in fig.legends[0].get_texts()]
    ['150 km/h', '250 km/h']
    >>> plt.close(fig)
    """
    fig, ax = paper_figure(13, 3, 1, height_in=6.8, ax=ax, sharex=True, sharey=True)
    shades = plt.cm.viridis(np.linspace(0.0, 0.85, len(data.cut_speeds_kmh)))
    for j, speed in enumerate(data.cut_speeds_kmh):
        cut = data.cut(speed)
        for k in range(3):
            ax[k].plot(data.bending_hz, cut[:, k], "-", color=shades[j], label=f"{speed:.0f} km/h")
    for k, point in enumerate(POINTS):
        ax[k].set_title(f"({'abc'[k]}) point {point}")
        ax[k].set_ylabel("$N_{MVZ}$ (–)")
    ax[-1].set_xlabel("free–free bending frequency $f_c$ (Hz)")
    fig.legend(handles=ax[0].get_lines(), loc="outside lower center", ncol=len(data.cut_speeds_kmh))
    return fig


@styled
def plot_nmv_minima(data: Fig13Data, *, ax=None):
    """The book's map of minima: every local minimum of N_MVZ against speed (:meth:`Fig13Data.minima`), per
    free–free bending frequency and point, over the filtering velocities of eqs. (30)–(31) at that frequency.

    Marker size grows with the depth of the minimum; the three points are drawn
    slightly apart in bending frequency so that coinciding minima stay visible.

    Parameters
    ----------
    data : Fig13Data
        From :func:`fig13_data`, with at least three speeds.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import numpy as np
    >>> import matplotlib.pyplot as plt
    >>> from railride import PAPER_VEHICLE
    >>> from railride.figures import plot_nmv_minima
    >>> from railride.results import fig13_data
    >>> d = fig13_data(PAPER_VEHICLE, bending_hz=[7.0, 8.0], speeds_kmh=np.arange(100.0, 251.0, 10.0))
    >>> fig = plot_nmv_minima(d)
    >>> ax = fig.axes[0]
    >>> len(ax.collections), ax.get_xlabel()  # one scatter per bending frequency and point
    (6, 'speed (km/h)')
    >>> [t.get_text() for t in fig.legends[0].get_texts()]  # below the axes, clear of the lines
    ['eq. (30)', 'eq. (31)', 'minimum at C', 'minimum at B1', 'minimum at B2']
    >>> plt.close(fig)
    """
    fig, ax = paper_figure("nmv-minima", height_in=4.4, ax=ax)
    for equation in (30, 31):
        color, ls = EQUATION_STYLE[equation]
        for n, line in enumerate(data.lines_kmh[equation].T):
            ax.plot(line, data.bending_hz, ls=ls, color=color, lw=0.9, label=f"eq. ({equation})" if n == 0 else None)
    for k, point in enumerate(POINTS):
        for i, (fb, m) in enumerate(zip(data.bending_hz, data.minima(point), strict=True)):
            ax.scatter(
                m.x,
                np.full(len(m), fb) + 0.025 * (k - 1),
                s=8 + 150 * m.prominence,
                color=POINT_COLORS[point],
                zorder=3,
                label=f"minimum at {point}" if i == 0 else None,
            )
    ax.set_xlim(data.speed_kmh[0], data.speed_kmh[-1])
    ax.set_ylim(data.bending_hz[0] - 0.1, data.bending_hz[-1] + 0.1)
    ax.set_xlabel("speed (km/h)")
    ax.set_ylabel("free–free bending frequency $f_c$ (Hz)")
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=3)
    return fig
