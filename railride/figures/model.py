"""Figures and tables of the book's model chapter (compute/plot pairs, see :mod:`railride.figures.base`).

* Fig. 1, the model drawn from the vehicle's geometry: :func:`fig01_data` / :func:`plot_fig01`, and its
  dimensions as a table (:func:`dimensions_columns`);
* Table 1, the vehicle's parameters: :func:`table1_columns`, with the ranges the library accepts in the
  same units (:func:`ranges_columns`);
* the book's own: the stiffness matrix of eq. (17) (:func:`stiffness_columns`), the seven modes
  (:func:`modes_columns`), the carbody's deflection in its three modes (:func:`mode_shapes_data` /
  :func:`plot_mode_shapes`) and the track spectrum of eqs. (2)–(3) (:func:`track_psd_data` /
  :func:`plot_track_psd`).

The tables are for the book: human headers with units, values formatted at the precision they mean.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from railride import formatting, paper
from railride._checks import speed_kmh as speed_kmh_checked
from railride._checks import whole_number
from railride.beam import mode_shape
from railride.figures.base import PaperFigure
from railride.modal import modes
from railride.model import output_vectors, point_output_vectors, system_matrices
from railride.plotting import MIN_FONT_PT, POINT_COLORS, paper_figure, styled
from railride.sensitivity import ComfortSweep
from railride.track import OMEGA_C, OMEGA_R, TRACK_QUALITY, spatial_psd, track_psd
from railride.vehicle import PAPER_VEHICLE, PARAMETER_RANGES, Vehicle, checked_vehicle

__all__ = [
    "FIGURES",
    "BOOK_FIGURES",
    "Fig01Data",
    "fig01_data",
    "plot_fig01",
    "dimensions_columns",
    "table1_columns",
    "ranges_columns",
    "errata_columns",
    "stiffness_columns",
    "modes_columns",
    "damping_columns",
    "ModeShapesData",
    "mode_shapes_data",
    "plot_mode_shapes",
    "TrackPsdData",
    "track_psd_data",
    "plot_track_psd",
]


# -- Fig. 1: the model ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Fig01Data:
    """The geometry the drawing of the model needs, in metres.

    Attributes
    ----------
    carbody_length : float
        L_c; the carbody spans ``0 <= x <= L_c`` from its rear end.
    support_positions : (float, float)
        l_1 (front bogie) and l_2 (rear bogie), from the rear end.
    wheelset_positions : (float, float, float, float)
        Wheelsets 1–4 (front to rear), from the rear end.
    a_b : float
        Half the bogie wheelbase.
    h_carbody, h_bogie : float
        Secondary suspension plane to the carbody's medium fibre, and to the bogie's centre of gravity.
    x_m : ndarray
        Positions along the carbody for the bending shape.
    bending_shape : ndarray
        ``X_c(x_m)`` of eq. (8) scaled to a largest magnitude of 1.

    Examples
    --------
    >>> d = fig01_data(PAPER_VEHICLE)
    >>> d.carbody_length, d.x_m.shape
    (26.0, (201,))
    >>> bool(np.allclose(d.bending_shape, d.bending_shape[::-1]))  # the first bending shape is symmetric
    True
    """

    carbody_length: float
    support_positions: tuple[float, float]
    wheelset_positions: tuple[float, float, float, float]
    a_b: float
    h_carbody: float
    h_bogie: float
    x_m: NDArray[np.float64]
    bending_shape: NDArray[np.float64]

    def columns(self) -> dict[str, list]:
        """One row per dimension of the drawing: ``item``, ``symbol``, ``value_m``, ``measured_from``.

        Returns
        -------
        dict of str to list
            Four equal-length columns, one row per dimension (11 rows).

        Examples
        --------
        >>> cols = fig01_data(PAPER_VEHICLE).columns()
        >>> list(cols), len(cols["item"])
        (['item', 'symbol', 'value_m', 'measured_from'], 11)
        >>> cols["symbol"][:3], cols["value_m"][:3]
        (['L_c', 'L_c/2', 'l_1'], [26.0, 13.0, 22.5])
        """
        l1, l2 = self.support_positions
        rows = [
            ("carbody front end", "L_c", self.carbody_length, "carbody rear end"),
            ("reference point C", "L_c/2", self.carbody_length / 2, "carbody rear end"),
            ("support of bogie 1, point B1", "l_1", l1, "carbody rear end"),
            ("support of bogie 2, point B2", "l_2", l2, "carbody rear end"),
            *(
                (f"wheelset {j}", f"x_w{j}", x, "carbody rear end")
                for j, x in enumerate(self.wheelset_positions, start=1)
            ),
            ("half bogie wheelbase", "a_b", self.a_b, "bogie pivot"),
            ("carbody medium fibre", "h_c", self.h_carbody, "secondary suspension plane"),
            ("bogie centre of gravity", "h_b", self.h_bogie, "secondary suspension plane"),
        ]
        names = ("item", "symbol", "value_m", "measured_from")
        return {name: [row[k] for row in rows] for k, name in enumerate(names)}


def fig01_data(vehicle: Vehicle, n_points: int = 201) -> Fig01Data:
    """The dimensions of the model of Fig. 1, from the vehicle.

    Parameters
    ----------
    vehicle : Vehicle
    n_points : int
        Samples of the bending shape along the carbody (at least 3).

    Returns
    -------
    Fig01Data

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.
    ValueError
        If ``n_points < 3``.

    Examples
    --------
    >>> d = fig01_data(PAPER_VEHICLE)
    >>> d.support_positions, [round(x, 2) for x in d.wheelset_positions]
    ((22.5, 3.5), [23.78, 21.22, 4.78, 2.22])
    """
    v = checked_vehicle("vehicle", vehicle)
    if int(n_points) != n_points or n_points < 3:
        raise ValueError(f"n_points must be an integer >= 3, got {n_points!r}")
    half = v.carbody_length / 2
    x = np.linspace(0.0, v.carbody_length, int(n_points))
    shape = mode_shape(v, x)
    return Fig01Data(
        carbody_length=v.carbody_length,
        support_positions=v.support_positions,
        wheelset_positions=tuple(half + d for d in v.wheelset_offsets),
        a_b=v.a_b,
        h_carbody=v.h_carbody,
        h_bogie=v.h_bogie,
        x_m=x,
        bending_shape=shape / np.max(np.abs(shape)),
    )


_ASPECT = 2.2  # one vertical drawing unit is shown as long as 2.2 m along the vehicle
_INK, _COORD, _INPUT, _BEND = "k", "#1f5a99", "#c0392b", "#8e44ad"
_CARBODY_FILL, _BOGIE_FILL = "#e8eef6", "#f4f4f4"
_FS = MIN_FONT_PT  # font size of the smallest labels [pt]: legible on a phone


def _spring(ax, p0, p1, n=5, width=0.22, lead=0.1):
    """Zig-zag spring from p0 to p1."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    length = np.hypot(*(p1 - p0))
    t = (p1 - p0) / length
    nrm = np.array([-t[1], t[0]])
    s = np.linspace(lead, length - lead, 2 * n + 1)
    off = np.zeros_like(s)
    off[1:-1:2], off[2:-1:2] = width / 2, -width / 2
    pts = np.vstack([p0, p0 + np.outer(s, t) + np.outer(off, nrm), p1])
    ax.plot(pts[:, 0], pts[:, 1], color=_INK, lw=0.8)


def _damper(ax, p0, p1, width=0.24):
    """Dashpot from p0 to p1: a piston rod in an open cylinder."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    length = np.hypot(*(p1 - p0))
    t = (p1 - p0) / length
    nrm = np.array([-t[1], t[0]]) * width / 2
    a, b, piston = (p0 + f * length * t for f in (0.3, 0.72, 0.52))
    segments = (
        (p0, a),
        (a + nrm, a - nrm),
        (a + nrm, b + nrm),
        (a - nrm, b - nrm),
        (piston + 0.75 * nrm, piston - 0.75 * nrm),
        (piston, p1),
    )
    for q0, q1 in segments:
        ax.plot([q0[0], q1[0]], [q0[1], q1[1]], color=_INK, lw=0.8)


def _dimension(ax, p0, p1, label, offset=(0.0, 0.0)):
    """Dimension line with arrow heads at both ends and its label."""
    ax.annotate(
        "",
        xy=p1,
        xytext=p0,
        arrowprops=dict(arrowstyle="<|-|>", lw=0.6, color="0.3", shrinkA=0, shrinkB=0, mutation_scale=6),
    )
    mid = (np.asarray(p0, float) + np.asarray(p1, float)) / 2 + np.asarray(offset)
    ax.text(*mid, label, ha="center", va="center", fontsize=_FS, color="0.1", bbox=dict(fc="white", ec="none", pad=0.3))


def _up_arrow(ax, x, y0, y1, label, color, side=1, label_y=None):
    """A coordinate or input counted positive upwards, labelled right (side=1) or left (side=-1)."""
    ax.annotate(
        "",
        xy=(x, y1),
        xytext=(x, y0),
        arrowprops=dict(arrowstyle="-|>", lw=1.0, color=color, shrinkA=0, shrinkB=0, mutation_scale=8),
    )
    ax.text(
        x + 0.2 * side,
        y1 if label_y is None else label_y,
        label,
        ha="left" if side > 0 else "right",
        va="top" if label_y is None else "center",
        fontsize=_FS + 1,
        color=color,
    )


def _pitch_arrow(ax, x, y, label, r=0.7, background="white"):
    """Counter-clockwise arc: a positive pitch lifts the front (the right-hand end).

    The label sits on a box of the body's own colour, so the lines of the drawing behind it stop short of it.
    """
    from matplotlib.patches import Arc

    ax.add_patch(Arc((x, y), 2 * r, 2 * r / _ASPECT, theta1=-50, theta2=55, color=_COORD, lw=1.0))
    tip = np.array([x + r * np.cos(np.radians(55)), y + r / _ASPECT * np.sin(np.radians(55))])
    ax.annotate(
        "",
        xy=tip + [-0.25, 0.04],
        xytext=tip,
        arrowprops=dict(arrowstyle="-|>", lw=1.0, color=_COORD, shrinkA=0, shrinkB=0, mutation_scale=7),
    )
    ax.text(
        x + r + 0.15,
        y,
        label,
        ha="left",
        va="center",
        fontsize=_FS + 1,
        color=_COORD,
        bbox=dict(fc=background, ec="none", pad=0.4),
    )


@styled
def plot_fig01(data: Fig01Data, *, ax=None):
    """Draw the model of Fig. 1: horizontal positions to scale, the vertical direction schematic.

    Parameters
    ----------
    data : Fig01Data
        From :func:`fig01_data`.
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure
        One axes, without frame (a drawing, not a plot), 7 in wide.

    Examples
    --------
    >>> fig = plot_fig01(fig01_data(PAPER_VEHICLE))
    >>> fig.get_size_inches().tolist()
    [6.0, 2.9]
    """
    from matplotlib.patches import Ellipse, Rectangle

    L = data.carbody_length
    x_ws = data.wheelset_positions
    l1, l2 = data.support_positions
    R = 0.45  # wheel radius [m], for the drawing only
    y_axle, y_box = R / _ASPECT, 2 * R / _ASPECT  # wheel centre, axle box (drawing units)
    y_bf = (1.25, 1.6)  # bogie frame bottom and top
    y_b = sum(y_bf) / 2  # bogie centre of gravity
    y_s = 1.9  # plane of the secondary suspension
    y_cb = (2.75, 3.25)  # carbody bottom and top
    y_c = sum(y_cb) / 2  # carbody medium fibre

    fig, ax = paper_figure(1, height_in=2.9, ax=ax)
    ax.set_aspect(_ASPECT)
    ax.axis("off")
    ax.set_xlim(-2.2, L + 2.4)
    ax.set_ylim(-1.5, 4.45)

    # rigid track, wheelsets, primary suspension, track inputs
    ax.plot([-0.8, L + 0.8], [0, 0], color=_INK, lw=1.4)
    for x0 in np.arange(-0.6, L + 0.8, 0.5):
        ax.plot([x0, x0 - 0.3], [0, -0.1], color="0.55", lw=0.5)
    for j, xw in enumerate(x_ws, start=1):
        ax.add_patch(Ellipse((xw, y_axle), 2 * R, 2 * R / _ASPECT, fc="0.88", ec=_INK, lw=0.9))
        ax.plot(xw, y_axle, ".", color=_INK, ms=2.5)
        side = 1 if j in (1, 3) else -1  # labels outwards of each wheelset pair
        _up_arrow(ax, xw, -0.6, -0.02, f"$z_{{w{j}}}$", _INPUT, side=side, label_y=-0.45)
        ax.plot([xw - 0.42, xw + 0.42], [y_box, y_box], color=_INK, lw=1.0)
        _spring(ax, (xw - 0.25, y_box), (xw - 0.25, y_bf[0]), n=3, width=0.24)
        _damper(ax, (xw + 0.25, y_box), (xw + 0.25, y_bf[0]), width=0.24)

    # bogies, secondary vertical suspension, longitudinal element (on the inner side of each bogie)
    half = data.a_b + 0.5
    for i, (lb, inner) in enumerate(((l1, -1.0), (l2, +1.0)), start=1):
        ax.add_patch(Rectangle((lb - half, y_bf[0]), 2 * half, y_bf[1] - y_bf[0], fc=_BOGIE_FILL, ec=_INK, lw=0.9))
        ax.plot(lb, y_b, "o", ms=3.5, mfc="white", mec=_INK)
        _spring(ax, (lb - 0.35, y_bf[1]), (lb - 0.35, y_cb[0]), n=4, width=0.3)
        _damper(ax, (lb + 0.35, y_bf[1]), (lb + 0.35, y_cb[0]), width=0.3)
        xa, xb = lb + inner * 1.0, lb + inner * 2.6  # bracket on the bogie, bracket under the carbody
        ax.plot([xa, xa], [y_bf[1], y_s + 0.09], color=_INK, lw=1.0)
        ax.plot([xb, xb], [y_s - 0.09, y_cb[0]], color=_INK, lw=1.0)
        for xx in (xa, xb):
            ax.plot([xx, xx], [y_s - 0.09, y_s + 0.09], color=_INK, lw=1.0)
        _spring(ax, (xa, y_s + 0.09), (xb, y_s + 0.09), n=4, width=0.09, lead=0.2)
        _damper(ax, (xa, y_s - 0.09), (xb, y_s - 0.09), width=0.1)
        _up_arrow(ax, lb - inner * (half + 0.35), y_b - 0.1, y_b + 0.5, f"$z_{{b{i}}}$", _COORD, side=-inner)
        _pitch_arrow(ax, lb, y_b, rf"$\theta_{{b{i}}}$", r=0.55, background=_BOGIE_FILL)

    # carbody: the beam, its medium fibre, the (exaggerated) first bending shape, coordinates, reference points
    ax.add_patch(Rectangle((0, y_cb[0]), L, y_cb[1] - y_cb[0], fc=_CARBODY_FILL, ec=_INK, lw=1.0))
    ax.plot([0, L], [y_c, y_c], color="0.45", lw=0.6, ls="-.")
    ax.plot(data.x_m, y_c + 0.2 * data.bending_shape, color=_BEND, lw=1.0, ls="--")
    _up_arrow(ax, L / 2 - 1.6, y_c, y_cb[1] + 0.65, "$z_c$", _COORD, side=-1)
    _pitch_arrow(ax, L / 2, y_c, r"$\theta_c$", r=1.0, background=_CARBODY_FILL)
    for name, xp in (("C", L / 2), ("B1", l1), ("B2", l2)):
        ax.plot(xp, y_c, "s", ms=4.5, color=POINT_COLORS[name], zorder=5)
        tex = name if len(name) == 1 else f"{name[0]}_{name[1]}"
        ax.text(xp, y_cb[1] + 0.2, f"${tex}$", ha="center", va="bottom", fontsize=_FS + 2, color=POINT_COLORS[name])
    ax.text(L / 2 + 1.2, y_cb[0] - 0.16, r"bending $X_c T_c$", color=_BEND, fontsize=_FS, ha="left", va="top")

    # element labels on the rear bogie (Table 1 gives totals per bogie and per wheelset, hence the factor 2)
    ax.text(x_ws[2] + 0.55, (y_box + y_bf[0]) / 2, "$2k_{zb}$, $2c_{zb}$", ha="left", va="center", fontsize=_FS)
    ax.text(l2 - 0.6, y_cb[0] - 0.3, "$2k_{zc}$, $2c_{zc}$", ha="right", va="center", fontsize=_FS)
    ax.text(l2 + 4.4, y_s, "$2k_{xc}$, $2c_{xc}$", ha="left", va="center", fontsize=_FS)

    # dimensions
    top = 4.15
    for x0 in (0, L):
        ax.plot([x0, x0], [y_cb[1], top + 0.1], color="0.5", lw=0.5)
    _dimension(ax, (0, top), (L, top), "$L_c$")
    for x0 in (l1, l2):
        ax.plot([x0, x0], [-1.4, y_b], color="0.5", lw=0.5, ls=":")
    _dimension(ax, (l2, -1.3), (l1, -1.3), "$2a_c$")
    for xa_, xb_ in ((x_ws[1], x_ws[0]), (x_ws[3], x_ws[2])):
        for x0 in (xa_, xb_):
            ax.plot([x0, x0], [-0.65, -0.95], color="0.5", lw=0.5)
        _dimension(ax, (xa_, -0.85), (xb_, -0.85), "$2a_b$")
    xd = l2 + 3.3  # just inside the longitudinal element of the rear bogie
    for y0, x_from in ((y_s, l2 + 2.6), (y_b, l2 + half)):
        ax.plot([x_from, xd + 0.2], [y0, y0], color="0.5", lw=0.5)
    _dimension(ax, (xd, y_s), (xd, y_c), "$h_c$", offset=(0.55, 0))
    _dimension(ax, (xd, y_b), (xd, y_s), "$h_b$", offset=(0.55, 0))

    # direction of travel
    ax.annotate(
        "",
        xy=(L + 2.2, y_c),
        xytext=(L + 0.3, y_c),
        arrowprops=dict(arrowstyle="-|>", lw=1.0, color=_INK, mutation_scale=9),
    )
    ax.text(L + 1.25, y_c + 0.1, "$V$", ha="center", va="bottom", fontsize=_FS + 1)
    return fig


def dimensions_columns(data: Fig01Data) -> dict[str, list[str]]:
    """The dimensions behind the drawing of Fig. 1 as a table for the book (lengths in metres, 2 decimals).

    Parameters
    ----------
    data : Fig01Data

    Returns
    -------
    dict of str to list of str
        ``dimension``, ``symbol``, ``value (m)``, ``measured from``: one row per dimension.

    Examples
    --------
    >>> cols = dimensions_columns(fig01_data(PAPER_VEHICLE))
    >>> list(cols), cols["value (m)"][2]
    (['dimension', 'symbol', 'value (m)', 'measured from'], '22.50')
    """
    cols = data.columns()
    return {
        "dimension": cols["item"],
        "symbol": cols["symbol"],
        "value (m)": [formatting.fixed(x, 2) for x in cols["value_m"]],
        "measured from": cols["measured_from"],
    }


# -- Table 1: the parameters ---------------------------------------------------------------------------------------

# field -> symbol, quantity, display scale, display unit, note (presentation only; values come from the vehicle)
_TABLE1 = {
    "carbody_mass": ("m_c", "carbody mass", 1e3, "10³ kg", ""),
    "carbody_length": ("L_c", "carbody length", 1.0, "m", ""),
    "carbody_inertia": ("J_c", "carbody pitch inertia", 1e6, "10⁶ kg·m²", ""),
    "bending_stiffness": ("EI", "carbody bending modulus", 1e9, "10⁹ N·m²", ""),
    "bending_damping_ratio": ("ζ_c", "carbody bending damping ratio", 1.0, "–", "not in the paper: chosen here"),
    "bogie_mass": ("m_b", "bogie suspended mass", 1e3, "10³ kg", "per bogie"),
    "bogie_inertia": ("J_b", "bogie pitch inertia", 1e3, "10³ kg·m²", "per bogie"),
    "carbody_wheelbase": ("2a_c", "carbody wheelbase", 1.0, "m", ""),
    "bogie_wheelbase": ("2a_b", "bogie wheelbase", 1.0, "m", ""),
    "h_carbody": ("h_c", "suspension plane to carbody medium fibre", 1.0, "m", ""),
    "h_bogie": ("h_b", "suspension plane to bogie centre of gravity", 1.0, "m", ""),
    "secondary_vertical_stiffness": ("2k_zc", "secondary vertical stiffness", 1e6, "MN/m", "per bogie, both sides"),
    "secondary_vertical_damping": ("2c_zc", "secondary vertical damping", 1e3, "kN·s/m", "per bogie, both sides"),
    "secondary_longitudinal_stiffness": (
        "2k_xc",
        "secondary longitudinal stiffness",
        1e6,
        "MN/m",
        "per bogie, both sides",
    ),
    "secondary_longitudinal_damping": (
        "2c_xc",
        "secondary longitudinal damping",
        1e3,
        "kN·s/m",
        "per bogie, both sides",
    ),
    "primary_vertical_stiffness": ("2k_zb", "primary vertical stiffness", 1e6, "MN/m", "per wheelset, both sides"),
    "primary_vertical_damping": ("2c_zb", "primary vertical damping", 1e3, "kN·s/m", "per wheelset, both sides"),
}


def table1_columns(vehicle: Vehicle = PAPER_VEHICLE) -> dict[str, list[str]]:
    """Table 1 of the paper as table columns, with the values of ``vehicle``.

    Columns ``symbol, quantity, value, unit, field, note``: the value is the
    vehicle's, in the unit shown (4 significant digits); ``field`` is the name
    to use with :meth:`~railride.Vehicle.replace`. For a vehicle other than
    Table 1 a column ``Table 1`` adds the paper's value beside it.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    dict of str to list of str

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.

    Examples
    --------
    >>> cols = table1_columns()
    >>> cols["symbol"][0], cols["value"][0], cols["unit"][0], "Table 1" in cols
    ('m_c', '34', '10³ kg', False)
    >>> table1_columns(PAPER_VEHICLE.replace(carbody_mass=40.8e3))["Table 1"][0]
    '34'
    """
    v = checked_vehicle("vehicle", vehicle)
    ours, printed = v.as_dict(), PAPER_VEHICLE.as_dict()
    fields = list(_TABLE1)
    cols: dict[str, list[str]] = {
        "symbol": [_TABLE1[f][0] for f in fields],
        "quantity": [_TABLE1[f][1] for f in fields],
        "value": [f"{ours[f] / _TABLE1[f][2]:.4g}" for f in fields],
    }
    if v != PAPER_VEHICLE:
        cols["Table 1"] = [f"{printed[f] / _TABLE1[f][2]:.4g}" for f in fields]
    cols["unit"] = [_TABLE1[f][3] for f in fields]
    cols["field"] = fields
    cols["note"] = [_TABLE1[f][4] for f in fields]
    return cols


# -- the modes of the suspended vehicle ----------------------------------------------------------------------------


def ranges_columns() -> dict[str, list[str]]:
    """The range the library accepts for each parameter of Table 1, in the units of :func:`table1_columns`.

    The bounds are :data:`railride.vehicle.PARAMETER_RANGES` (SI there), scaled to the
    unit in which Table 1 shows the parameter.

    Returns
    -------
    dict of str to list of str
        ``symbol``, ``lowest``, ``highest``, ``unit``, ``why these bounds``: one row per parameter, in the
        order of Table 1.

    Examples
    --------
    >>> cols = ranges_columns()
    >>> cols["symbol"][0], cols["lowest"][0], cols["highest"][0], cols["unit"][0]
    ('m_c', '5', '200', '10³ kg')
    """
    fields = list(_TABLE1)
    scale = {f: _TABLE1[f][2] for f in fields}
    return {
        "symbol": [_TABLE1[f][0] for f in fields],
        "lowest": [f"{PARAMETER_RANGES[f][0] / scale[f]:.4g}" for f in fields],
        "highest": [f"{PARAMETER_RANGES[f][1] / scale[f]:.4g}" for f in fields],
        "unit": [_TABLE1[f][3] for f in fields],
        "why these bounds": [PARAMETER_RANGES[f][3] for f in fields],
    }


# -- eq. (17) and the modes of the suspended vehicle ---------------------------------------------------------------

_DOF_LABELS = ("z_c", "θ_c", "T_c", "z_b1", "θ_b1", "z_b2", "θ_b2")


def stiffness_columns(vehicle: Vehicle) -> dict[str, list[str]]:
    """The stiffness matrix K of eq. (17) as a table, in 10⁶ SI units (N/m, N/rad, N·m/rad), 3 decimals.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    dict of str to list of str
        A first column naming the row's coordinate, then one column per coordinate
        (:data:`railride.DOF_NAMES`, written with Greek letters).

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.

    Examples
    --------
    >>> cols = stiffness_columns(PAPER_VEHICLE)
    >>> list(cols)[:3], cols["z_c"][0], cols["θ_b1"][1]
    (['K (10⁶ SI)', 'z_c', 'θ_c'], '2.400', '1.040')
    """
    k = system_matrices(checked_vehicle("vehicle", vehicle)).K / 1e6
    noise = 1e-9 * float(np.max(np.abs(k)))  # below this an entry is zero in exact arithmetic
    cols = {"K (10⁶ SI)": list(_DOF_LABELS)}
    cols |= {label: [formatting.fixed(x, 3, zero=noise) for x in k[:, j]] for j, label in enumerate(_DOF_LABELS)}
    return cols


def modes_columns(vehicle: Vehicle) -> dict[str, list[str]]:
    """The seven modes of the vehicle (:func:`railride.modes`) as a table for the book, by frequency.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    dict of str to list of str
        ``mode``, ``frequency (Hz)`` (3 decimals), ``damping ratio (%)`` (1 decimal) and
        ``kinetic energy in the named motion (%)`` (1 decimal).

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.

    Examples
    --------
    >>> cols = modes_columns(PAPER_VEHICLE)
    >>> cols["mode"][:2], cols["frequency (Hz)"][0], cols["damping ratio (%)"][0]
    (['carbody bounce', 'carbody pitch'], '1.175', '9.0')
    """
    found = modes(checked_vehicle("vehicle", vehicle))
    return {
        "mode": [m.name for m in found],
        "frequency (Hz)": [formatting.fixed(m.frequency_hz, 3) for m in found],
        "damping ratio (%)": [formatting.fixed(100 * m.damping_ratio, 1) for m in found],
        "kinetic energy in the named motion (%)": [formatting.fixed(100 * m.energy_share, 1) for m in found],
    }


def errata_columns() -> dict[str, list[str]]:
    """The departures from the printed equations of section 2 (eqs. 1–17) as a table for the book.

    The rows of :data:`railride.ERRATA` whose location is one of eqs. (1)–(17).

    Returns
    -------
    dict of str to list of str
        ``where``, ``printed``, ``implemented``, ``why``.

    Examples
    --------
    >>> errata_columns()["where"][:2]
    ['eq. (11)', 'eq. (4), right-hand side']
    """
    import re

    rows = [e for e in paper.ERRATA if (m := re.match(r"eq\. \((\d+)\)", e.location)) and int(m[1]) <= 17]
    return {
        "where": [e.location for e in rows],
        "printed": [e.printed for e in rows],
        "implemented": [e.implemented for e in rows],
        "why": [e.evidence for e in rows],
    }


def damping_columns(sweep: ComfortSweep) -> dict[str, list[str]]:
    """The comfort index against the bending damping ratio (a :func:`railride.sensitivity.comfort_sweep`).

    Parameters
    ----------
    sweep : ComfortSweep
        A sweep of ``bending_damping_ratio``.

    Returns
    -------
    dict of str to list of str
        ``ζ_c (%)``, ``N_MVZ at C``, ``at B1``, ``at B2`` (3 decimals) and ``B2 above B1 (%)`` (1 decimal).

    Raises
    ------
    ValueError
        If the sweep varies another field.

    Examples
    --------
    >>> from railride.sensitivity import comfort_sweep
    >>> cols = damping_columns(comfort_sweep(PAPER_VEHICLE, "bending_damping_ratio", [0.02]))
    >>> cols["ζ_c (%)"], cols["N_MVZ at C"]
    (['2.0'], ['1.921'])
    """
    if sweep.field != "bending_damping_ratio":
        raise ValueError(f"the sweep must vary bending_damping_ratio, got {sweep.field!r}")
    n = sweep.n_mv
    return {
        "ζ_c (%)": [formatting.fixed(100 * z, 1) for z in sweep.values],
        "N_MVZ at C": [formatting.fixed(x, 3) for x in n[:, 0]],
        "at B1": [formatting.fixed(x, 3) for x in n[:, 1]],
        "at B2": [formatting.fixed(x, 3) for x in n[:, 2]],
        "B2 above B1 (%)": [formatting.fixed(100 * (b2 / b1 - 1), 1) for b1, b2 in n[:, 1:]],
    }


_CARBODY_MODES = ("carbody bounce", "carbody pitch", "carbody bending")


@dataclass(frozen=True)
class ModeShapesData:
    """The carbody's vertical deflection along its length in its three modes (eq. 7 with each mode's shape).

    Attributes
    ----------
    x_m : ndarray, shape (n,)
        Position from the rear end [m].
    names : tuple of str
        "carbody bounce", "carbody pitch", "carbody bending".
    frequency_hz : tuple of float
        Each mode's natural frequency [Hz].
    deflection : ndarray, shape (3, n)
        ``w_c(x)`` of each mode, scaled to a largest magnitude of 1 along the carbody and a
        front end (``x = L_c``) that moves up (real).
    point_x_m : dict
        Position of each reference point C, B1, B2 [m].
    point_deflection : ndarray, shape (3, 3)
        ``w_c`` at C, B1, B2 (columns) for each mode (rows), same scaling.

    Examples
    --------
    >>> d = mode_shapes_data(PAPER_VEHICLE)
    >>> d.deflection.shape, [round(f, 2) for f in d.frequency_hz]
    ((3, 261), [1.17, 1.53, 8.09])
    >>> bool(np.allclose(d.deflection[1], -d.deflection[1][::-1]))  # pitch is antisymmetric about C
    True
    """

    x_m: NDArray[np.float64]
    names: tuple[str, ...]
    frequency_hz: tuple[float, ...]
    deflection: NDArray[np.float64]
    point_x_m: dict[str, float]
    point_deflection: NDArray[np.float64]

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """``x_m`` and one column per mode, ``w_bounce``, ``w_pitch``, ``w_bending`` (dimensionless).

        Returns
        -------
        dict of str to ndarray
            Four columns of the length of ``x_m``.

        Examples
        --------
        >>> cols = mode_shapes_data(PAPER_VEHICLE).columns()
        >>> list(cols), {c.shape for c in cols.values()}
        (['x_m', 'w_bounce', 'w_pitch', 'w_bending'], {(261,)})
        """
        return {"x_m": self.x_m, **{f"w_{n.split()[-1]}": w for n, w in zip(self.names, self.deflection, strict=True)}}


def mode_shapes_data(vehicle: Vehicle, n_points: int = 261) -> ModeShapesData:
    """The deflection ``w_c(x)`` of the carbody in its bounce, pitch and bending modes.

    Each mode's displacement vector (:func:`railride.modes`) is mapped to the
    carbody by :func:`railride.model.output_vectors` and scaled by its value
    where its magnitude is largest, with the sign that lifts the front end; the
    grid always holds both ends and the centre, where that largest value lies
    for these three shapes.

    Parameters
    ----------
    vehicle : Vehicle
    n_points : int
        Samples along the carbody; an even number is raised by one so that the centre is a sample.

    Returns
    -------
    ModeShapesData

    Raises
    ------
    ValueError
        If ``n_points < 3``.

    Examples
    --------
    >>> d = mode_shapes_data(PAPER_VEHICLE)
    >>> [round(float(w), 2) for w in d.point_deflection[1, 1:]]  # pitch at B1, B2
    [0.73, -0.73]
    """
    v = checked_vehicle("vehicle", vehicle)
    if int(n_points) != n_points or n_points < 3:
        raise ValueError(f"n_points must be an integer >= 3, got {n_points!r}")
    n = int(n_points) | 1
    x = np.linspace(0.0, v.carbody_length, n)
    points = {"C": v.carbody_length / 2, "B1": v.support_positions[0], "B2": v.support_positions[1]}
    by_name = {m.name: m for m in modes(v)}
    rows_x, rows_p = output_vectors(v, x), point_output_vectors(v)  # rows C, B1, B2: the order of ``points``
    deflection, at_points = [], []
    for name in _CARBODY_MODES:
        w = rows_x @ by_name[name].shape
        scale = w[np.argmax(np.abs(w))]
        scale *= np.sign((w[-1] / scale).real) or 1.0  # the front end moves up
        deflection.append((w / scale).real)
        at_points.append((rows_p @ by_name[name].shape / scale).real)
    return ModeShapesData(
        x_m=x,
        names=_CARBODY_MODES,
        frequency_hz=tuple(by_name[nm].frequency_hz for nm in _CARBODY_MODES),
        deflection=np.array(deflection),
        point_x_m=points,
        point_deflection=np.array(at_points),
    )


@styled
def plot_mode_shapes(data: ModeShapesData, *, ax=None):
    """Three rows, one per carbody mode: ``w_c(x)`` with the reference points marked.

    Parameters
    ----------
    data : ModeShapesData
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = plot_mode_shapes(mode_shapes_data(PAPER_VEHICLE))
    >>> len(fig.axes), fig.axes[-1].get_xlabel()
    (3, 'position along the carbody from the rear end, x (m)')
    """
    fig, axes = paper_figure("modeshapes", 3, 1, height_in=5.1, ax=ax, sharex=True)
    for ax, name, f, w, wp in zip(
        axes, data.names, data.frequency_hz, data.deflection, data.point_deflection, strict=True
    ):
        ax.plot(data.x_m, w, color="k")
        ax.axhline(0, color="0.5", lw=0.6)
        for (p, xp), y in zip(data.point_x_m.items(), wp, strict=True):
            ax.plot(xp, y, "s", color=POINT_COLORS[p], label=p)
        ax.set_title(f"{name}, {f:.2f} Hz")
        ax.set_ylabel("deflection (–)")
        ax.set_ylim(-1.15, 1.15)
    axes[0].legend(loc="lower center", ncols=3)
    axes[-1].set_xlabel("position along the carbody from the rear end, x (m)")
    return fig


# -- the track irregularity ----------------------------------------------------------------------------------------


@dataclass(frozen=True)
class TrackPsdData:
    """The track irregularity PSD over wavenumber (eq. 2) and over frequency at a few speeds (eq. 3).

    Attributes
    ----------
    wavenumber_rad_per_m : ndarray, shape (n,)
    spatial : dict
        Track quality -> ``S(Omega)`` [m²/(rad/m)].
    f_hz : ndarray, shape (n,)
    speeds_kmh : tuple of float
    temporal : dict
        ``(track quality, speed_kmh)`` -> ``G(omega)`` [m²/(rad/s)] at ``omega = 2π f_hz``.

    Examples
    --------
    >>> d = track_psd_data(speeds_kmh=(100.0,), n_points=50)
    >>> d.wavenumber_rad_per_m.shape, sorted(d.temporal)
    ((50,), [('high', 100.0), ('low', 100.0)])
    >>> bool(np.all(d.spatial["high"] < d.spatial["low"]))  # the better track is smoother at every wavenumber
    True
    """

    wavenumber_rad_per_m: NDArray[np.float64]
    spatial: dict[str, NDArray[np.float64]]
    f_hz: NDArray[np.float64]
    speeds_kmh: tuple[float, ...]
    temporal: dict[tuple[str, float], NDArray[np.float64]]

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """Equal-length columns: the wavenumber grid and ``S`` per track, the frequency grid and ``G`` per case.

        Returns
        -------
        dict of str to ndarray
            ``wavenumber_rad_per_m``, ``S_<track>_m2_per_rad_per_m``, ``f_hz`` and
            ``G_<track>_<speed>kmh_m2_per_rad_per_s``, all of ``n_points`` values.

        Examples
        --------
        >>> cols = track_psd_data(speeds_kmh=(250.0,), n_points=10).columns()
        >>> list(cols)[:2], len(cols), {c.shape for c in cols.values()}
        (['wavenumber_rad_per_m', 'S_high_m2_per_rad_per_m'], 6, {(10,)})
        """
        cols = {"wavenumber_rad_per_m": self.wavenumber_rad_per_m}
        cols |= {f"S_{t}_m2_per_rad_per_m": s for t, s in self.spatial.items()}
        cols["f_hz"] = self.f_hz
        cols |= {f"G_{t}_{v:g}kmh_m2_per_rad_per_s": g for (t, v), g in self.temporal.items()}
        return cols


def track_psd_data(speeds_kmh: Sequence[float] = (100.0, 250.0), n_points: int = 400) -> TrackPsdData:
    """Eqs. (2)–(3) for both track qualities: over 1e-3–10 rad/m and 0.1–50 Hz (log grids).

    Parameters
    ----------
    speeds_kmh : sequence of float
        Speeds at which the vehicle sees the track [km/h].
    n_points : int
        Points of each grid.

    Returns
    -------
    TrackPsdData

    Raises
    ------
    TypeError
        For a speed that is not a real number, or ``n_points`` that is not an int.
    ValueError
        For a speed outside 1–600 km/h, or ``n_points < 2``.

    Examples
    --------
    >>> d = track_psd_data()
    >>> sorted(d.spatial), d.speeds_kmh
    (['high', 'low'], (100.0, 250.0))
    """
    n_points = whole_number("n_points", n_points, (2, 100_000))
    speeds = tuple(float(s) for s in np.atleast_1d(speed_kmh_checked(speeds_kmh)))
    wavenumber = np.logspace(-3, 1, int(n_points))
    f_hz = np.logspace(-1, np.log10(50.0), int(n_points))
    tracks = tuple(TRACK_QUALITY)
    return TrackPsdData(
        wavenumber_rad_per_m=wavenumber,
        spatial={t: spatial_psd(wavenumber, t) for t in tracks},
        f_hz=f_hz,
        speeds_kmh=speeds,
        temporal={(t, s): track_psd(f_hz, s, t) for t in tracks for s in speeds},
    )


@styled
def plot_track_psd(data: TrackPsdData, *, ax=None):
    """Two rows: (a) ``S(Omega)`` with the two cut-off wavenumbers, (b) ``G(omega)`` at each speed.

    Solid lines: low-quality track; dashed: high-quality track.

    Parameters
    ----------
    data : TrackPsdData
    ax : Axes or sequence of Axes, optional
        Draw into these, as many as the figure has panels, instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> fig = plot_track_psd(track_psd_data())
    >>> [ax.get_xlabel() for ax in fig.axes]
    ['wavenumber Ω (rad/m)', 'frequency f (Hz)']
    """
    styles = {"low": "-", "high": "--"}
    colors = ("#1f5a99", "#c0392b", "#2e8b57", "#8e44ad")
    fig, (ax_s, ax_g) = paper_figure("trackpsd", 2, 1, height_in=5.5, ax=ax)
    for track, s in data.spatial.items():
        ax_s.loglog(data.wavenumber_rad_per_m, s, ls=styles.get(track, ":"), color="k", label=f"{track} quality")
    for om, name in ((OMEGA_R, r"$\Omega_r$"), (OMEGA_C, r"$\Omega_c$")):
        ax_s.axvline(om, color="0.5", lw=0.7, ls=":")
        ax_s.text(om * 1.15, float(min(s.min() for s in data.spatial.values())) * 3, name, color="0.3")
    for (track, speed), g in data.temporal.items():
        color = colors[data.speeds_kmh.index(speed) % len(colors)]
        ax_g.loglog(data.f_hz, g, ls=styles.get(track, ":"), color=color, label=f"{speed:g} km/h, {track} quality")
    ax_s.set_xlabel("wavenumber Ω (rad/m)")
    ax_s.set_ylabel("S(Ω) (m²/(rad/m))")
    ax_s.set_title("(a) over wavenumber, eq. (2)")
    ax_s.legend(loc="lower left")
    ax_g.set_xlabel("frequency f (Hz)")
    ax_g.set_ylabel("G(ω) (m²/(rad/s))")
    ax_g.set_title("(b) seen by the vehicle, eq. (3)")
    ax_g.legend(loc="lower left")
    return fig


FIGURES: dict[str, PaperFigure] = {
    "fig01": PaperFigure("fig01", paper.PAPER_ITEMS["fig-1"], fig01_data, plot_fig01),
}
"""The paper's figures this module reproduces, by key (``"figNN"``)."""

BOOK_FIGURES: dict[str, PaperFigure] = {
    "modeshapes": PaperFigure("modeshapes", "The carbody's mode shapes", mode_shapes_data, plot_mode_shapes),
    "trackpsd": PaperFigure("trackpsd", "The track PSD (eqs. 2-3)", lambda vehicle: track_psd_data(), plot_track_psd),
}
"""The book's own figures in this chapter (not in the paper), by key."""
