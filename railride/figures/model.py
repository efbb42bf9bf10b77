"""The plots of the book's model chapter, each drawn from the data :mod:`railride.results.model` computes.

* Fig. 1, the model drawn from the vehicle's geometry: :func:`plot_fig01` (of :func:`~railride.results.fig01_data`);
* the carbody's deflection in its three modes of the suspended vehicle, the bending one the coupled mode, not the
  free–free beam: :func:`plot_mode_shapes` (of :func:`~railride.results.mode_shapes_data`);
* the track spectrum of eqs. (2)–(3): :func:`plot_track_psd` (of :func:`~railride.results.track_psd_data`).

The chapter's tables (Table 1, the accepted ranges, the stiffness matrix, the modes, the damping study) are text
columns of :mod:`railride.tables`.
"""

from __future__ import annotations

import numpy as np

from railride.figures.style import MIN_FONT_PT, POINT_COLORS, paper_figure, styled
from railride.results.model import Fig01Data, ModeShapesData, TrackPsdData
from railride.track import OMEGA_C, OMEGA_R

# -- Fig. 1: the model ---------------------------------------------------------------------------------------------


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
    >>> import railride as rr
    >>> from railride.figures import plot_fig01
    >>> from railride.results import fig01_data
    >>> fig = plot_fig01(fig01_data(rr.PAPER_VEHICLE))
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


# -- eq. (17) and the modes of the suspended vehicle ---------------------------------------------------------------


_MODE_TITLES = {"carbody bending": "coupled carbody bending"}
"""Panel titles that name a mode apart from a quantity of the same name (the free–free beam's bending, eq. 9)."""


@styled
def plot_mode_shapes(data: ModeShapesData, *, ax=None):
    """Three rows, one per carbody mode of the suspended vehicle: ``w_c(x)`` with the reference points marked.

    The bending panel is the coupled bending mode (eq. 17), titled apart from the free–free beam (eq. 9).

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
    >>> import railride as rr
    >>> from railride.figures import plot_mode_shapes
    >>> from railride.results import mode_shapes_data
    >>> fig = plot_mode_shapes(mode_shapes_data(rr.PAPER_VEHICLE))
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
        ax.set_title(f"{_MODE_TITLES.get(name, name)}, {f:.2f} Hz")
        ax.set_ylabel("deflection (–)")
        ax.set_ylim(-1.15, 1.15)
    axes[0].legend(loc="lower center", ncols=3)
    axes[-1].set_xlabel("position along the carbody from the rear end, x (m)")
    return fig


# -- the track irregularity ----------------------------------------------------------------------------------------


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
    >>> from railride.figures import plot_track_psd
    >>> from railride.results import track_psd_data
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
