"""Figures of the book's filtering chapter, Figs. 4–8 (the plots; their data from :mod:`railride.results`).

Figs. 4–6 are kinematic sketches of the wheelset planes of section 4: the
bogie plane on a harmonic irregularity at the two filtering wavelengths
(Fig. 4), and the sign patterns of the bounce (Fig. 5) and pitch (Fig. 6) of
the two bogie planes, drawn at the vehicle's wheelset positions. Figs. 7–8
plot the filtering velocities of eqs. (28)–(31) against ``n`` at the carbody
resonance frequencies. :func:`mark_filtering` marks the filtering velocities
on a speed axis (for the PSD figures of the results chapter).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.ticker import MaxNLocator

from railride.figures.style import paper_figure, styled
from railride.geometric import (
    FilterFamily,
    filtering_velocities,
)
from railride.results.filtering import (
    SIMULATION_SPEEDS_KMH,
    SKETCH_RADIUS_M,
    BogiePlaneData,
    FilteringVelocityData,
    PlaneSketchData,
)
from railride.vehicle import PAPER_VEHICLE, Vehicle, checked_vehicle  # noqa: F401 (PAPER_VEHICLE: the doctests)

FREQUENCY_STYLE = {"bounce": ("o", "#1f5a99"), "pitch": ("s", "#c0392b"), "bending": ("^", "#2e8b57")}
"""Marker and colour of each carbody resonance frequency in Figs. 7–8."""

EQUATION_STYLE = {28: ("#8e44ad", "-"), 29: ("#d68910", "-"), 30: ("0.25", "--"), 31: ("#7f8c8d", ":")}
"""Colour and line style of each family of filtering velocities, eqs. (28)–(31), in every figure that marks them."""
_WHEEL, _PLANE, _RAIL = "#1f5a99", "#c0392b", "0.45"
_LIFT, _WHEEL_RADIUS = 0.45, 0.42  # drawing scale of Figs. 5-6 only [m]


# -- Fig. 4 ---------------------------------------------------------------------------------------------------------


def _draw_bogie(ax, data: BogiePlaneData, panel: str, title: str) -> None:
    ends = np.abs(data.wheel_x_m).max() + 0.62  # the plane drawn a little past the wheels
    shown = np.abs(data.x_m) <= ends
    for instant, style, alpha in ((0, "-", 1.0), (1, "--", 0.55)):
        ax.plot(data.x_m, data.rail_m[panel, instant], style, color=_RAIL, lw=1.0, alpha=alpha)
        for xj, zj in zip(data.wheel_x_m, data.wheel_z_m[panel, instant], strict=True):
            ax.add_patch(_circle((xj, zj), SKETCH_RADIUS_M, style, alpha))
        ax.plot(data.x_m[shown], data.plane_m[panel, instant][shown], style, color=_PLANE, lw=2.0, alpha=alpha)
        ax.plot(0.0, data.wheel_z_m[panel, instant].mean(), "o", color=_PLANE, ms=4, alpha=alpha)
    ax.set_title(title)
    ax.set_xlabel("position along the bogie (m)")
    ax.set_ylabel("height (m)")
    ax.set_aspect("equal")
    ax.set_ylim(-0.45, 1.05)


def _circle(center, radius, style, alpha):
    import matplotlib.pyplot as plt

    return plt.Circle(center, radius, fill=False, ls=style, color=_WHEEL, alpha=alpha)


@styled
def plot_fig04(data: BogiePlaneData, *, ax=None):
    """Fig. 4: (a) the plane only bounces (wheelbase one wavelength), (b) it only pitches (half a wavelength).

    Parameters
    ----------
    data : BogiePlaneData
        From :func:`fig04_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from railride import PAPER_VEHICLE
    >>> from railride.figures import plot_fig04
    >>> from railride.results import fig04_data
    >>> fig = plot_fig04(fig04_data(PAPER_VEHICLE))
    >>> [ax.get_title()[:10] for ax in fig.axes]
    ['(a) bounce', '(b) pitch:']
    """
    fig, ax = paper_figure(4, 2, 1, height_in=3.9, ax=ax)
    lam = data.wavelength_m
    _draw_bogie(ax[0], data, "a", f"(a) bounce: $\\lambda$ = {lam['a']:.2f} m = $2a_b$")
    _draw_bogie(ax[1], data, "b", f"(b) pitch: $\\lambda$ = {lam['b']:.2f} m = $4a_b$")
    return fig


# -- Figs. 5 and 6 --------------------------------------------------------------------------------------------------


def _draw_vehicle(ax, data: PlaneSketchData, pattern, title: str) -> None:
    import matplotlib.pyplot as plt

    half, d, r = data.carbody_length_m / 2, data.offsets_m, _WHEEL_RADIUS
    ax.add_patch(plt.Rectangle((-half, 2.0), 2 * half, 1.4, fill=False, color="0.7", lw=1.0))
    ax.annotate("", xy=(half - 0.5, 3.9), xytext=(half - 4.5, 3.9), arrowprops={"arrowstyle": "->", "color": "0.4"})
    ax.text(half - 4.5, 4.1, "direction of travel", color="0.4")
    ax.axhline(0.0, color="0.8", lw=0.8)
    for sign, style, alpha in ((1, "-", 1.0), (-1, "--", 0.55)):
        z = sign * _LIFT * np.array(pattern, dtype=float) + r
        for xj, zj in zip(d, z, strict=True):
            ax.add_patch(plt.Circle((xj, zj), r, fill=False, ls=style, color=_WHEEL, alpha=alpha))
        for k in (0, 2):  # the plane of each bogie, extended past its wheels
            xa, xb, za, zb = d[k], d[k + 1], z[k], z[k + 1]
            ends = np.array([xb - 0.9, xa + 0.9])
            ax.plot(ends, zb + (ends - xb) * (za - zb) / (xa - xb), style, color=_PLANE, lw=2.0, alpha=alpha)
    ax.set_xlim(-half - 1.0, half + 1.0)
    ax.set_ylim(-0.6, 4.6)
    ax.set_aspect("equal")
    ax.set_title(title)
    ax.set_xlabel("position ahead of the carbody centre (m)")
    ax.set_yticks([])
    ax.grid(False)


def _plot_planes(number: int, data: PlaneSketchData, ax=None):
    fig, ax = paper_figure(number, 2, 1, height_in=3.8, ax=ax)
    for axis, label, (sym, pattern) in zip(ax, "ab", data.patterns.items(), strict=True):
        _draw_vehicle(axis, data, pattern, f"({label}) {sym} {data.kind}")
    return fig


@styled
def plot_fig05(data: PlaneSketchData, *, ax=None):
    """Fig. 5: (a) symmetrical and (b) antisymmetrical bounce of the bogie planes, two instants.

    Parameters
    ----------
    data : PlaneSketchData
        From :func:`fig05_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from railride import PAPER_VEHICLE
    >>> from railride.figures import plot_fig05
    >>> from railride.results import fig05_data
    >>> [ax.get_title() for ax in plot_fig05(fig05_data(PAPER_VEHICLE)).axes]
    ['(a) symmetrical bounce', '(b) antisymmetrical bounce']
    """
    return _plot_planes(5, data, ax)


@styled
def plot_fig06(data: PlaneSketchData, *, ax=None):
    """Fig. 6: (a) symmetrical and (b) antisymmetrical pitch of the bogie planes, two instants.

    Parameters
    ----------
    data : PlaneSketchData
        From :func:`fig06_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from railride import PAPER_VEHICLE
    >>> from railride.figures import plot_fig06
    >>> from railride.results import fig06_data
    >>> [ax.get_title() for ax in plot_fig06(fig06_data(PAPER_VEHICLE)).axes]
    ['(a) symmetrical pitch', '(b) antisymmetrical pitch']
    """
    return _plot_planes(6, data, ax)


# -- Figs. 7 and 8 --------------------------------------------------------------------------------------------------


_PANEL_TITLES = {
    28: "(a) eq. (28): bounce of the bogie planes",
    29: "(b) eq. (29): pitch of the bogie planes",
    30: "(a) eq. (30): symmetrical bounce, antisymmetrical pitch",
    31: "(b) eq. (31): antisymmetrical bounce, symmetrical pitch",
}


_FREQUENCY_NAMES = {"paper": {}, "modes": {"bending": "coupled bending"}, "given": {}}
_LEGEND_TITLES = {
    "paper": "the paper's frequencies",
    "modes": "the vehicle's carbody modes",
    "given": "frequencies given",
}


def _velocity_panel(ax, data: FilteringVelocityData, equation: int) -> None:
    ax.axhspan(*SIMULATION_SPEEDS_KMH, color="0.93", zorder=0)
    n_max = 0
    for name, f in data.freq.items():
        fam = data.families[name, equation]
        marker, color = FREQUENCY_STYLE[name]
        label = f"{_FREQUENCY_NAMES[data.source].get(name, name)}, {f:.3g} Hz"
        ax.semilogy(fam.n, fam.speed_kmh, marker, color=color, ms=4, ls="none", label=label)
        n_max = max(n_max, int(fam.n.max()))
    # the text's bounds: a dotted line that stops short of its label, so the label is never struck through;
    # of two bounds close together, the lower label goes under its line and the upper one over it
    bounds = sorted(data.bounds[equation])
    for i, (value, name) in enumerate(bounds):
        color = FREQUENCY_STYLE[name][1]
        ax.hlines(value, -0.5, n_max + 0.3, color=color, ls=":", lw=1.0)
        close = (i > 0 and value / bounds[i - 1][0] < 1.6) or (i + 1 < len(bounds) and bounds[i + 1][0] / value < 1.6)
        above = not close or i % 2 == 1
        ax.text(n_max + 0.5, value, f"{value:g}", color=color, va="bottom" if above else "top", fontsize=10)
    ax.set_title(_PANEL_TITLES[equation], loc="left")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_ylabel("velocity (km/h)")
    ax.set_xlim(-0.5, n_max + 2.5)


def _plot_velocities(number: int, data: FilteringVelocityData, ax=None):
    fig, ax = paper_figure(number, 2, 1, height_in=5.6, ax=ax, sharex=True)
    for axis, eq in zip(ax, data.equations, strict=True):
        _velocity_panel(axis, data, eq)
    ax[1].set_xlabel("n")
    handles, labels = ax[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=len(labels), title=_LEGEND_TITLES[data.source])
    return fig


@styled
def plot_fig07(data: FilteringVelocityData, *, ax=None):
    """Fig. 7: eqs. (28) and (29) against ``n``, log speed axis; grey: 20–250 km/h; dotted: the text's bounds.

    Parameters
    ----------
    data : FilteringVelocityData
        From :func:`fig07_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from railride import PAPER_VEHICLE
    >>> from railride.figures import plot_fig07
    >>> from railride.results import fig07_data
    >>> fig = plot_fig07(fig07_data(PAPER_VEHICLE))
    >>> [ax.get_title("left") for ax in fig.axes]
    ['(a) eq. (28): bounce of the bogie planes', '(b) eq. (29): pitch of the bogie planes']
    """
    return _plot_velocities(7, data, ax)


@styled
def plot_fig08(data: FilteringVelocityData, *, ax=None):
    """Fig. 8: eqs. (30) and (31) against ``n``, log speed axis; grey: 20–250 km/h; dotted: the text's values.

    Parameters
    ----------
    data : FilteringVelocityData
        From :func:`fig08_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from railride import PAPER_VEHICLE
    >>> from railride.figures import plot_fig08
    >>> from railride.results import fig08_data
    >>> fig = plot_fig08(fig08_data(PAPER_VEHICLE))
    >>> fig.axes[0].get_yscale()
    'log'
    """
    return _plot_velocities(8, data, ax)


# -- marks on a speed axis ------------------------------------------------------------------------------------------


def mark_filtering(
    ax, vehicle: Vehicle, f_hz: float, n_max: int = 15, speed_range_kmh: tuple[float, float] = SIMULATION_SPEEDS_KMH
) -> None:
    """Mark the filtering velocities of eqs. (28)–(31) at ``f_hz`` on an axis whose x is the speed in km/h.

    One row of ticks per equation along the top of the panel (labelled
    ``"eq. (28)"`` … for a legend) and faint vertical lines at the velocities of
    eqs. (30)–(31), only those inside ``speed_range_kmh``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    vehicle : Vehicle
    f_hz : float
        Frequency [Hz], > 0.
    n_max : int
        Largest ``n``.
    speed_range_kmh : (float, float)
        Speeds marked [km/h].

    Raises
    ------
    ValueError
        As :func:`~railride.filtering_velocities`, or for a speed range that is not ``0 <= low < high``.
    """
    low, high = (float(s) for s in speed_range_kmh)
    if not (np.isfinite(low) and np.isfinite(high) and 0 <= low < high):
        raise ValueError(f"speed_range_kmh must be (low, high) with 0 <= low < high, got {speed_range_kmh!r}")
    mark_families(ax, filtering_velocities(checked_vehicle("vehicle", vehicle), f_hz, n_max), low, high)


def mark_families(ax, families: Sequence[FilterFamily], low: float, high: float) -> None:
    """The drawing of :func:`mark_filtering` for families already computed (Fig. 10 reuses it).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    families : sequence of FilterFamily
        One row of ticks each, in order.
    low, high : float
        Speeds marked [km/h], ``low < high``.
    """
    for row, fam in enumerate(families):
        inside = fam.speed_kmh[(fam.speed_kmh >= low) & (fam.speed_kmh <= high)]
        ax.plot(
            inside,
            np.full(inside.size, 0.97 - 0.05 * row),
            "|",
            ms=7,
            mew=1.3,
            color=EQUATION_STYLE[fam.equation][0],
            transform=ax.get_xaxis_transform(),
            label=f"eq. ({fam.equation})",
        )
        if fam.equation in (30, 31):
            for speed in inside:
                color, ls = EQUATION_STYLE[fam.equation]
                ax.axvline(speed, color=color, lw=0.5, alpha=0.35, ls=ls)
