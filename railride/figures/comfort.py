"""Figures of the book's comfort chapter (the plots; their data from :mod:`railride.results`).

Paper items: Fig. 2 (gains of ``W_a`` and ``W_b``), Fig. 3 (gain of ``W_ab``)
and Table 2 (the comfort classes, :mod:`railride.tables`). The weighting filters do not depend on the
vehicle; :func:`railride.results.fig02_data` and :func:`~railride.results.fig03_data` take it anyway, so that every
figure of the paper has the same ``figNN_data(vehicle)`` signature for
``python -m railride reproduce``. The book's own tables and the weighted PSD
figure of the chapter follow the vehicle they are given.
"""

from __future__ import annotations

import numpy as np

from railride import formatting
from railride.figures.style import POINT_COLORS, paper_figure, styled
from railride.response import POINTS
from railride.results.comfort import FIG2_RANGE_HZ, Fig02Data, Fig03Data, WeightedPsdData
from railride.weighting import SENSITIVE_BAND_HZ

# -- Fig. 2 ---------------------------------------------------------------------------------------------------------


def _mark(ax, f0: float, label: str, y: float) -> None:
    ax.axvline(f0, color="0.55", lw=0.7, ls=":")
    ax.text(f0 * 1.08, y, label, color="0.3")


@styled
def plot_fig02(data: Fig02Data, *, ax=None):
    """Fig. 2: ``|W_a|`` (top) and ``|W_b|`` (bottom) on a logarithmic frequency axis, corners marked.

    Parameters
    ----------
    data : Fig02Data
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure
        Two rows sharing the frequency axis.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import plot_fig02
    >>> from railride.results import fig02_data
    >>> fig = plot_fig02(fig02_data(rr.PAPER_VEHICLE))
    >>> len(fig.axes)
    2
    """
    c = data.weighting
    fig, (ax_a, ax_b) = paper_figure(2, 2, 1, height_in=4.8, ax=ax, sharex=True, sharey=True)
    ax_a.semilogx(data.f_hz, data.gain_a, color="k")
    ax_b.semilogx(data.f_hz, data.gain_b, color="k")
    top = 1.12
    _mark(ax_a, c.f1, "$f_1$", top)
    _mark(ax_a, c.f2, "$f_2$", top)
    _mark(ax_b, c.f5, "$f_5$", top)
    _mark(ax_b, c.f6, "$f_6$", top)
    if c.f3 == c.f4:
        _mark(ax_b, c.f4, "$f_3 = f_4$", top)
    else:
        _mark(ax_b, c.f3, "$f_3$", top)
        _mark(ax_b, c.f4, "$f_4$", top - 0.12)
    ax_a.set_title("(a) band limitation $W_a$")
    ax_b.set_title("(b) frequency weighting $W_b$")
    ax_a.set_ylabel(r"gain $|W_a(i\,2\pi f)|$ (–)")
    ax_b.set_ylabel(r"gain $|W_b(i\,2\pi f)|$ (–)")
    ax_b.set_xlabel("frequency f (Hz)")
    ax_b.set_xlim(*FIG2_RANGE_HZ)
    ax_a.set_ylim(0, 1.25)
    return fig


# -- Fig. 3 ---------------------------------------------------------------------------------------------------------


@styled
def plot_fig03(data: Fig03Data, *, ax=None):
    """Fig. 3: ``|W_ab|`` on a logarithmic frequency axis, its most sensitive band shaded, 4 and 16 Hz marked.

    Parameters
    ----------
    data : Fig03Data
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import plot_fig03
    >>> from railride.results import fig03_data
    >>> fig = plot_fig03(fig03_data(rr.PAPER_VEHICLE))
    >>> fig.axes[0].get_xlabel()
    'frequency f (Hz)'
    """
    fig, ax = paper_figure(3, height_in=3.4, ax=ax)
    ax.semilogx(data.f_hz, data.gain_ab, color="k", label="$|W_{ab}| = |W_a W_b|$")
    lo, hi = data.peak.band_hz
    level_db = formatting.sig(-20 * np.log10(data.peak.fraction), 2)
    # a background band (below the data and the grid), so labels over it stay legible
    ax.axvspan(lo, hi, color="#d68910", alpha=0.18, zorder=0.4, lw=0, label=f"within {level_db} dB of its maximum")
    for i, f0 in enumerate(SENSITIVE_BAND_HZ):
        label = f"the paper's {SENSITIVE_BAND_HZ[0]:g}–{SENSITIVE_BAND_HZ[1]:g} Hz" if i == 0 else None
        ax.axvline(f0, color="0.35", lw=0.9, ls="--", label=label)
        ax.text(f0 * 1.07, 1.13, f"{f0:g} Hz", color="0.25", va="center")
    ax.set_xlim(*FIG2_RANGE_HZ)
    ax.set_ylim(0, 1.22)
    ax.set_xlabel("frequency f (Hz)")
    ax.set_ylabel(r"gain $|W_{ab}(i\,2\pi f)|$ (–)")
    fig.legend(loc="outside upper center", ncols=2)
    return fig


# -- The weighted PSD (book-only figure) ----------------------------------------------------------------------------


@styled
def plot_weighted_psd(data: WeightedPsdData, *, ax=None):
    """The weighted PSD figure: one row per point, unweighted PSD light, weighted PSD over the band dark.

    The speed and the track are the title of the legend.

    Parameters
    ----------
    data : WeightedPsdData
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure
        Three rows sharing both axes.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import plot_weighted_psd
    >>> from railride.results import weighted_psd_data
    >>> fig = plot_weighted_psd(weighted_psd_data(rr.PAPER_VEHICLE))
    >>> [ax.get_title() for ax in fig.axes]
    ['point C', 'point B1', 'point B2']
    """
    fig, axes = paper_figure("weightedpsd", 3, 1, height_in=6.4, ax=ax, sharex=True, sharey=True)
    weighted = data.weighted
    for k, (ax, p) in enumerate(zip(axes, POINTS, strict=True)):
        inside = data.in_band[k]
        ax.semilogy(data.f_hz, data.psd[k], color=POINT_COLORS[p], lw=0.9, alpha=0.45, label="unweighted")
        ax.semilogy(data.f_hz[inside], weighted[k][inside], color=POINT_COLORS[p], label="weighted, in band")
        ax.set_title(f"point {p}")
        ax.set_ylabel("PSD ((m/s²)²/(rad/s))")
    top = 2.0 * float(data.psd.max())
    axes[0].set_ylim(top * 2e-7, top)
    axes[0].legend(loc="upper right", title=f"{formatting.sig(data.speed_kmh, 3)} km/h, {data.track}-quality track")
    axes[-1].set_xlabel("frequency f (Hz)")
    axes[-1].set_xlim(float(data.f_hz[0]), float(data.f_hz[-1]))
    return fig
