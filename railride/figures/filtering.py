"""Figures of the book's filtering chapter, Figs. 4–8 (compute/plot pairs, see :mod:`railride.figures.base`).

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
from dataclasses import dataclass

import numpy as np
from matplotlib.ticker import MaxNLocator
from numpy.typing import NDArray

from railride._checks import KMH
from railride.figures.base import PaperFigure
from railride.geometric import (
    PLANE_MOTIONS,
    FilterFamily,
    filtering_family,
    filtering_velocities,
    plane_inputs,
    wheelset_phases,
)
from railride.paper import PAPER_ITEMS, is_paper_vehicle, printed_value, resonance_frequencies
from railride.plotting import paper_figure, styled
from railride.vehicle import PAPER_VEHICLE, Vehicle, checked_vehicle  # noqa: F401 (PAPER_VEHICLE: the doctests)

__all__ = [
    "FIGURES",
    "FREQUENCY_STYLE",
    "EQUATION_STYLE",
    "SIMULATION_SPEEDS_KMH",
    "BogiePlaneData",
    "PlaneSketchData",
    "FilteringVelocityData",
    "fig04_data",
    "plot_fig04",
    "fig05_data",
    "plot_fig05",
    "fig06_data",
    "plot_fig06",
    "fig07_data",
    "plot_fig07",
    "fig08_data",
    "plot_fig08",
    "mark_families",
    "mark_filtering",
]

SIMULATION_SPEEDS_KMH = (20.0, 250.0)
"""The speed range of the paper's simulations [km/h] (the grey band of Figs. 7–8)."""

FREQUENCY_STYLE = {"bounce": ("o", "#1f5a99"), "pitch": ("s", "#c0392b"), "bending": ("^", "#2e8b57")}
"""Marker and colour of each carbody resonance frequency in Figs. 7–8."""

EQUATION_STYLE = {28: ("#8e44ad", "-"), 29: ("#d68910", "-"), 30: ("0.25", "--"), 31: ("#7f8c8d", ":")}
"""Colour and line style of each family of filtering velocities, eqs. (28)–(31), in every figure that marks them."""
_WHEEL, _PLANE, _RAIL = "#1f5a99", "#c0392b", "0.45"
_AMPLITUDE, _RADIUS = 0.22, 0.32  # drawing scale of Fig. 4 only [m]: the irregularity is exaggerated
_LIFT, _WHEEL_RADIUS = 0.45, 0.42  # drawing scale of Figs. 5-6 only [m]


# -- Fig. 4 ---------------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class BogiePlaneData:
    """The front bogie's wheelset plane on a harmonic irregularity, at two instants half a period apart.

    Attributes
    ----------
    f_hz : float
        Frequency of the harmonic [Hz].
    x_m : ndarray
        Position along the bogie from its centre [m] (the drawing grid).
    wheel_x_m : ndarray, shape (2,)
        Positions of wheelsets 1 and 2 from the bogie centre [m].
    wavelength_m, speed_kmh : dict
        Panel ``"a"`` (eq. 29, ``n = 1``: only bounce left) and ``"b"`` (eq. 28,
        ``n = 0``: only pitch left) -> the wavelength ``V / f`` [m] and the speed [km/h].
    rail_m, plane_m : dict
        ``(panel, instant)`` -> height of the rail and of the plane through the
        wheel centres on ``x_m`` [m, exaggerated]; instant 0 is the extreme of the
        motion left, instant 1 half a period later.
    wheel_z_m : dict
        ``(panel, instant)`` -> heights of the two wheel centres [m].

    Examples
    --------
    >>> d = fig04_data(PAPER_VEHICLE)
    >>> d.wheel_x_m.round(6).tolist()  # ± a_b about the bogie centre
    [1.28, -1.28]
    >>> [round(float(np.ptp(d.wheel_z_m["a", i])), 9) for i in (0, 1)]  # (a) wheels level: the plane only bounces
    [0.0, 0.0]
    >>> [round(float(d.wheel_z_m["b", i].mean()), 2) for i in (0, 1)]  # (b) its centre stays put: it only pitches
    [0.32, 0.32]
    """

    f_hz: float
    x_m: NDArray[np.float64]
    wheel_x_m: NDArray[np.float64]
    wavelength_m: dict[str, float]
    speed_kmh: dict[str, float]
    rail_m: dict[tuple[str, int], NDArray[np.float64]]
    plane_m: dict[tuple[str, int], NDArray[np.float64]]
    wheel_z_m: dict[tuple[str, int], NDArray[np.float64]]

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """``x_m`` and the rail and plane heights of each panel and instant.

        Returns
        -------
        dict of str to ndarray
            ``x_m``, then ``rail_<panel><instant>_m`` and ``plane_<panel><instant>_m``, all on the grid ``x_m``.

        Examples
        --------
        >>> cols = fig04_data(PAPER_VEHICLE).columns()
        >>> list(cols)[:3], len(cols), {c.shape for c in cols.values()}
        (['x_m', 'rail_a0_m', 'plane_a0_m'], 9, {(400,)})
        """
        cols = {"x_m": self.x_m}
        for key in self.rail_m:
            cols[f"rail_{key[0]}{key[1]}_m"] = self.rail_m[key]
            cols[f"plane_{key[0]}{key[1]}_m"] = self.plane_m[key]
        return cols


def fig04_data(vehicle: Vehicle, f_hz: float | None = None) -> BogiePlaneData:
    """Data of Fig. 4: the front bogie plane at the two filtering wavelengths of the bogie wheelbase.

    The wheel heights follow the wheelsets' phases (:func:`~railride.geometric.wheelset_phases`,
    eq. 1); each panel is drawn at the instant its remaining motion is largest
    (the phase of :func:`~railride.geometric.plane_inputs`) and half a period later.

    Parameters
    ----------
    vehicle : Vehicle
    f_hz : float, optional
        Frequency [Hz]; default the vehicle's carbody bounce frequency
        (:func:`~railride.paper.resonance_frequencies`).

    Returns
    -------
    BogiePlaneData

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle.
    ValueError
        If ``f_hz`` is not finite and > 0.

    Examples
    --------
    >>> d = fig04_data(PAPER_VEHICLE)
    >>> round(d.wavelength_m["a"], 3), round(d.wavelength_m["b"], 3)  # 2 a_b and 4 a_b
    (2.56, 5.12)
    """
    vehicle = checked_vehicle("vehicle", vehicle)
    f = resonance_frequencies(vehicle)["bounce"] if f_hz is None else f_hz
    speeds = {
        "a": float(filtering_family(vehicle, f, 29).speed_kmh[0]),
        "b": float(filtering_family(vehicle, f, 28).speed_kmh[0]),
    }
    left = {"a": "front bogie bounce", "b": "front bogie pitch"}  # the motion each panel keeps
    wheel_x = np.array(vehicle.wheelset_offsets[:2]) - vehicle.a_c
    x = np.linspace(-2 * vehicle.a_b, 2 * vehicle.a_b, 400)
    rail, plane, wheels, wavelength = {}, {}, {}, {}
    for panel, speed in speeds.items():
        wavelength[panel] = speed * KMH / f  # lambda = V / f
        phase_x = wheelset_phases(x + vehicle.a_c, f, speed)  # the rail under each x, as a wheelset there
        phase_w = wheelset_phases(vehicle, f, speed)[:2]
        start = -float(np.angle(plane_inputs(vehicle, f, speed)[left[panel]]))
        for instant in (0, 1):
            wt = start + np.pi * instant
            rail[panel, instant] = _AMPLITUDE * np.cos(wt + phase_x)
            z = _AMPLITUDE * np.cos(wt + phase_w) + _RADIUS
            wheels[panel, instant] = z
            plane[panel, instant] = z[1] + (x - wheel_x[1]) * (z[0] - z[1]) / (wheel_x[0] - wheel_x[1])
    return BogiePlaneData(float(f), x, wheel_x, wavelength, speeds, rail, plane, wheels)


def _draw_bogie(ax, data: BogiePlaneData, panel: str, title: str) -> None:
    ends = np.abs(data.wheel_x_m).max() + 0.62  # the plane drawn a little past the wheels
    shown = np.abs(data.x_m) <= ends
    for instant, style, alpha in ((0, "-", 1.0), (1, "--", 0.55)):
        ax.plot(data.x_m, data.rail_m[panel, instant], style, color=_RAIL, lw=1.0, alpha=alpha)
        for xj, zj in zip(data.wheel_x_m, data.wheel_z_m[panel, instant], strict=True):
            ax.add_patch(_circle((xj, zj), _RADIUS, style, alpha))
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


@dataclass(frozen=True)
class PlaneSketchData:
    """Sign patterns of the two bogie planes' bounce (Fig. 5) or pitch (Fig. 6) at the vehicle's wheelsets.

    Attributes
    ----------
    kind : {"bounce", "pitch"}
    offsets_m : ndarray, shape (4,)
        Wheelset positions ahead of the carbody centre [m].
    carbody_length_m : float
    patterns : dict
        ``"symmetrical"`` and ``"antisymmetrical"`` -> signs of wheelsets 1–4
        (:data:`railride.geometric.PLANE_MOTIONS`).

    Examples
    --------
    >>> d = fig06_data(PAPER_VEHICLE)
    >>> d.kind, d.offsets_m.tolist()
    ('pitch', [10.78, 8.22, -8.22, -10.78])
    >>> signs = d.patterns["symmetrical"]
    >>> signs == signs[::-1]  # in symmetrical pitch the rear bogie mirrors the front one
    True
    """

    kind: str
    offsets_m: NDArray[np.float64]
    carbody_length_m: float
    patterns: dict[str, tuple[int, int, int, int]]

    def columns(self) -> dict[str, NDArray]:
        """``wheelset``, ``d_m`` and the sign of each wheelset in each pattern.

        Returns
        -------
        dict of str to ndarray
            Four columns of four rows (wheelsets 1–4).

        Examples
        --------
        >>> cols = fig05_data(PAPER_VEHICLE).columns()
        >>> list(cols)
        ['wheelset', 'd_m', 'sign_symmetrical_bounce', 'sign_antisymmetrical_bounce']
        >>> cols["sign_antisymmetrical_bounce"].tolist()
        [1, 1, -1, -1]
        """
        cols: dict[str, NDArray] = {"wheelset": np.arange(1, 5), "d_m": self.offsets_m}
        for sym, signs in self.patterns.items():
            cols[f"sign_{sym}_{self.kind}"] = np.array(signs)
        return cols


def _plane_sketch_data(vehicle: Vehicle, kind: str) -> PlaneSketchData:
    vehicle = checked_vehicle("vehicle", vehicle)
    patterns = {sym: PLANE_MOTIONS[f"{sym} {kind}"] for sym in ("symmetrical", "antisymmetrical")}
    return PlaneSketchData(kind, np.array(vehicle.wheelset_offsets), vehicle.carbody_length, patterns)


def fig05_data(vehicle: Vehicle) -> PlaneSketchData:
    """Data of Fig. 5: symmetrical and antisymmetrical bounce of the two bogie planes.

    Parameters
    ----------
    vehicle : Vehicle
        Supplies the wheelset offsets and the carbody length.

    Returns
    -------
    PlaneSketchData

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle.

    Examples
    --------
    >>> fig05_data(PAPER_VEHICLE).patterns
    {'symmetrical': (1, 1, 1, 1), 'antisymmetrical': (1, 1, -1, -1)}
    """
    return _plane_sketch_data(vehicle, "bounce")


def fig06_data(vehicle: Vehicle) -> PlaneSketchData:
    """Data of Fig. 6: symmetrical and antisymmetrical pitch of the two bogie planes.

    Parameters
    ----------
    vehicle : Vehicle
        Supplies the wheelset offsets and the carbody length.

    Returns
    -------
    PlaneSketchData

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle.

    Examples
    --------
    >>> fig06_data(PAPER_VEHICLE).patterns
    {'symmetrical': (1, -1, -1, 1), 'antisymmetrical': (1, -1, 1, -1)}
    """
    return _plane_sketch_data(vehicle, "pitch")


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
    >>> [ax.get_title() for ax in plot_fig06(fig06_data(PAPER_VEHICLE)).axes]
    ['(a) symmetrical pitch', '(b) antisymmetrical pitch']
    """
    return _plot_planes(6, data, ax)


# -- Figs. 7 and 8 --------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class FilteringVelocityData:
    """Filtering velocities of two of eqs. (28)–(31) at the carbody resonance frequencies.

    Attributes
    ----------
    equations : tuple of int
        The equation of panel (a) and of panel (b).
    freq : dict
        ``"bounce"``, ``"pitch"``, ``"bending"`` -> frequency [Hz].
    families : dict
        ``(frequency name, equation)`` -> :class:`~railride.geometric.FilterFamily`.
    bounds : dict
        Equation -> ``((value_kmh, frequency name), ...)``: the bounds the paper's
        text quotes for the vehicle of Table 1 (empty for any other vehicle).

    Examples
    --------
    >>> d = fig07_data(PAPER_VEHICLE)
    >>> d.equations, d.freq
    ((28, 29), {'bounce': 1.17, 'pitch': 1.53, 'bending': 8.0})
    >>> d.bounds[28]
    ((30.0, 'pitch'), (50.0, 'bending'))
    >>> fig07_data(PAPER_VEHICLE.replace(carbody_mass=40e3)).bounds  # the text's bounds are for Table 1 only
    {28: (), 29: ()}
    """

    equations: tuple[int, int]
    freq: dict[str, float]
    families: dict[tuple[str, int], FilterFamily]
    bounds: dict[int, tuple[tuple[float, str], ...]]

    def columns(self) -> dict[str, NDArray]:
        """One row per velocity: ``equation``, ``frequency`` (name), ``f_hz``, ``n``, ``speed_kmh``.

        Returns
        -------
        dict of str to ndarray
            Five equal-length columns.

        Examples
        --------
        >>> cols = fig07_data(PAPER_VEHICLE).columns()
        >>> rows = (cols["equation"] == 28) & (cols["frequency"] == "bending")
        >>> v = cols["speed_kmh"][rows] * (2 * cols["n"][rows] + 1)  # eq. (28): V (2n + 1) = 4 a_b f
        >>> bool(np.allclose(v, 4 * 1.28 * 8.0 * 3.6)), len(cols["n"])
        (True, 93)
        """
        fams = list(self.families.items())
        return {
            "equation": np.concatenate([np.full(f.n.size, eq) for (_, eq), f in fams]),
            "frequency": np.concatenate([np.full(f.n.size, name) for (name, _), f in fams]),
            "f_hz": np.concatenate([np.full(f.n.size, f.f_hz) for _, f in fams]),
            "n": np.concatenate([f.n for _, f in fams]),
            "speed_kmh": np.concatenate([f.speed_kmh for _, f in fams]),
        }


def _velocity_data(vehicle, equations, bound_ids, freq, n_max) -> FilteringVelocityData:
    vehicle = checked_vehicle("vehicle", vehicle)
    freq = dict(resonance_frequencies(vehicle) if freq is None else freq)
    if set(freq) != set(FREQUENCY_STYLE):
        raise ValueError(f"freq must name the frequencies {sorted(FREQUENCY_STYLE)}, got {sorted(freq)}")
    families = {}
    for name, f in freq.items():
        for fam in filtering_velocities(vehicle, f, n_max):
            if fam.equation in equations:
                families[name, fam.equation] = fam
    bounds: dict[int, tuple[tuple[float, str], ...]] = {eq: () for eq in equations}
    if is_paper_vehicle(vehicle):  # the text's bounds are claims about Table 1 only
        bounds = {eq: tuple((printed_value(i), name) for i, name in bound_ids[eq]) for eq in equations}
    return FilteringVelocityData(tuple(equations), freq, families, bounds)


def fig07_data(vehicle: Vehicle, freq: dict[str, float] | None = None, n_max: int = 15) -> FilteringVelocityData:
    """Data of Fig. 7: the bogie-wheelbase velocities of eqs. (28) and (29) at the resonance frequencies.

    Parameters
    ----------
    vehicle : Vehicle
    freq : dict, optional
        ``{"bounce": f, "pitch": f, "bending": f}`` [Hz]; default
        :func:`~railride.paper.resonance_frequencies` of the vehicle.
    n_max : int
        Largest ``n`` (the paper: 15).

    Returns
    -------
    FilteringVelocityData

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle.
    ValueError
        If ``freq`` does not name the three frequencies, or as :func:`~railride.filtering_velocities`.

    Examples
    --------
    >>> d = fig07_data(PAPER_VEHICLE)
    >>> round(float(d.families["bending", 28].speed_kmh[0]), 2)  # 4 a_b f at 8 Hz
    147.46
    """
    ids = (("v-bogie-rigid-max", "pitch"), ("v-bogie-bending-second", "bending"))
    return _velocity_data(vehicle, (28, 29), {28: ids, 29: ids}, freq, n_max)


def fig08_data(vehicle: Vehicle, freq: dict[str, float] | None = None, n_max: int = 15) -> FilteringVelocityData:
    """Data of Fig. 8: the carbody-wheelbase velocities of eqs. (30) and (31) at the resonance frequencies.

    Parameters
    ----------
    vehicle : Vehicle
    freq : dict, optional
        ``{"bounce": f, "pitch": f, "bending": f}`` [Hz]; default
        :func:`~railride.paper.resonance_frequencies` of the vehicle.
    n_max : int
        Largest ``n`` (the paper: 15).

    Returns
    -------
    FilteringVelocityData

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle.
    ValueError
        If ``freq`` does not name the three frequencies, or as :func:`~railride.filtering_velocities`.

    Examples
    --------
    >>> d = fig08_data(PAPER_VEHICLE)
    >>> [(value, name) for value, name in d.bounds[31]]
    [(40.0, 'bounce'), (50.0, 'pitch'), (274.0, 'bending')]
    """
    names = ("bounce", "pitch", "bending")
    ids = {eq: tuple((f"v-eq{eq}-{name}", name) for name in names) for eq in (30, 31)}
    return _velocity_data(vehicle, (30, 31), ids, freq, n_max)


_PANEL_TITLES = {
    28: "(a) eq. (28): bounce of the bogie planes",
    29: "(b) eq. (29): pitch of the bogie planes",
    30: "(a) eq. (30): symmetrical bounce, antisymmetrical pitch",
    31: "(b) eq. (31): antisymmetrical bounce, symmetrical pitch",
}


def _velocity_panel(ax, data: FilteringVelocityData, equation: int) -> None:
    ax.axhspan(*SIMULATION_SPEEDS_KMH, color="0.93", zorder=0)
    n_max = 0
    for name, f in data.freq.items():
        fam = data.families[name, equation]
        marker, color = FREQUENCY_STYLE[name]
        ax.semilogy(fam.n, fam.speed_kmh, marker, color=color, ms=4, ls="none", label=f"{name}, {f:.3g} Hz")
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
    fig.legend(handles, labels, loc="outside lower center", ncol=len(labels))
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

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> mark_filtering(ax, PAPER_VEHICLE, 8.0)
    >>> sorted({line.get_label() for line in ax.lines if line.get_label().startswith("eq.")})
    ['eq. (28)', 'eq. (29)', 'eq. (30)', 'eq. (31)']
    >>> plt.close(fig)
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

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> mark_families(ax, filtering_velocities(PAPER_VEHICLE, 1.17), 20.0, 250.0)
    >>> len([line for line in ax.lines if line.get_label() == "eq. (30)"])
    1
    >>> plt.close(fig)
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


FIGURES: dict[str, PaperFigure] = {
    "fig04": PaperFigure("fig04", PAPER_ITEMS["fig-4"], fig04_data, plot_fig04),
    "fig05": PaperFigure("fig05", PAPER_ITEMS["fig-5"], fig05_data, plot_fig05),
    "fig06": PaperFigure("fig06", PAPER_ITEMS["fig-6"], fig06_data, plot_fig06),
    "fig07": PaperFigure("fig07", PAPER_ITEMS["fig-7"], fig07_data, plot_fig07),
    "fig08": PaperFigure("fig08", PAPER_ITEMS["fig-8"], fig08_data, plot_fig08),
}
"""The paper's figures this module reproduces, by key (``"figNN"``)."""

BOOK_FIGURES: dict[str, PaperFigure] = {}
"""The book's own figures in this chapter (not in the paper), by key."""
