"""Figures of the chapter "Your own ride" and of ``railride ride --plot`` / ``railride comfort --profile --plot``.

Each ``plot_*`` function takes a computed result (:class:`railride.ride.RideComfort`,
:class:`railride.profile.ProfileComfort`) and returns the Figure; nothing here computes a statistic.
"""

from __future__ import annotations

import numpy as np

from railride.figures.filtering import EQUATION_STYLE
from railride.figures.style import POINT_COLORS, paper_figure, styled
from railride.profile import ProfileComfort
from railride.response import POINTS
from railride.ride import RideComfort
from railride.synthesis import WINDOW_S
from railride.track import spatial_psd

_MEASURED = "#1f5a99"
_WEIGHTED = "0.8"
_P95 = "#c0392b"
_MODEL = "#2e8b57"
_PROFILE = "#8e44ad"


def _zone_words(result: RideComfort | ProfileComfort) -> str:
    return f"{result.zone_s:g}-s zones" + ("" if result.standard_zone else ", non-standard")


def _zones(ax, starts_min, zone_min) -> None:
    for start in [*starts_min, starts_min[-1] + zone_min]:
        ax.axvline(start, color="0.45", lw=0.8, ls=":")


@styled
def plot_ride(result: RideComfort, *, ax=None):
    """(a) The weighted vertical acceleration of a record, its 5-s rms and each zone's ``a_P95``; (b) its PSD.

    (a) Grey: the ``W_ab``-weighted vertical acceleration; blue: its 5-s rms values; red: ``a_P95 = N_MV / 6`` of
    each complete zone, over the zone; dotted: the zones' boundaries. (b) The one-sided PSD of the vertical
    acceleration (Welch), with the model's at C (dashed) if the result has it, and at the record's speed the
    frequencies of the filtering velocities of eqs. (28)–(31) (vertical lines, the styles of the filtering figures).

    Parameters
    ----------
    result : RideComfort
        From :func:`railride.ride.ride_comfort`.
    ax : sequence of two Axes, optional
        Draw into these instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures.ride import plot_ride
    >>> from railride.ride import ride_comfort, synthesised_record
    >>> res = ride_comfort(synthesised_record(rr.PAPER_VEHICLE, 160.0, duration_s=60.0), zone_s=30.0,
    ...                    speed_kmh=160.0)
    >>> len(plot_ride(res).axes)
    2
    """
    fig, ax = paper_figure("ride", 2, 1, height_in=6.6, ax=ax)
    t_min = np.arange(result.weighted.size) / result.fs_hz / 60.0
    ax[0].plot(t_min, result.weighted, color=_WEIGHTED, lw=0.5, rasterized=True, label="$W_{ab}$-weighted", zorder=1)
    w_min = WINDOW_S / 60.0
    edges = np.arange(result.rms_5s.size + 1) * w_min
    ax[0].stairs(result.rms_5s, edges, baseline=None, color=_MEASURED, lw=1.4, label="its 5-s rms", zorder=4)
    zone_min = result.zone_s / 60.0
    starts = result.zone_start_s / 60.0
    for k, start in enumerate(starts):
        ax[0].plot([start, start + zone_min], [result.n_mv[k] / 6.0] * 2, color=_P95, lw=2.0, zorder=3,
                   label="$a_{P95} = N_{MV}/6$ of a zone" if k == 0 else None)  # fmt: skip
    _zones(ax[0], starts, zone_min)
    top = float(np.max(np.abs(result.weighted)))
    ax[0].set_ylim(-1.05 * top, 1.05 * top)
    ax[0].set_xlim(0.0, t_min[-1])
    ax[0].set_xlabel("time (min)")
    ax[0].set_ylabel("acceleration (m/s²)")
    zone = _zone_words(result)
    ax[0].set_title(f"(a) vertical acceleration and its comfort ({zone})")

    f, p = result.psd_f_hz, result.psd
    keep = (f >= 0.3) & (f <= 30.0)
    ax[1].loglog(f[keep], p[keep], color=_MEASURED, lw=1.3, label="PSD of the record")
    if result.model is not None:
        ax[1].loglog(result.model.f_hz, result.model.psd, color=_MODEL, lw=1.2, ls="--", label="model at C")
    for fam in result.filtering:
        color, ls = EQUATION_STYLE[fam.equation]
        for i, fn in enumerate(fam.f_hz):
            if fn >= 0.3:
                ax[1].axvline(fn, color=color, ls=ls, lw=0.9, label=f"eq. ({fam.equation})" if i == 0 else None)
    ax[1].set_xlim(0.3, 30.0)
    ax[1].set_ylim(1e-2 * float(np.min(p[keep])), 3.0 * float(np.max(p[keep])))  # the model's notches go deeper
    ax[1].set_xlabel("frequency (Hz)")
    ax[1].set_ylabel("PSD ((m/s²)²/Hz)")
    speed = "" if result.speed_kmh is None else f", filtering at {result.speed_kmh:g} km/h"
    ax[1].set_title(f"(b) PSD of the vertical acceleration{speed}")
    handles = ax[0].get_legend_handles_labels()[0] + ax[1].get_legend_handles_labels()[0]
    fig.legend(handles=handles, loc="outside lower center", ncol=3)
    return fig


@styled
def plot_profile(result: ProfileComfort, *, ax=None):
    """(a) A profile's spatial PSD against eq. (2); (b) the 5-s rms at C, B1, B2 of the vehicle riding it.

    (a) The profile's ``S(Ω)`` (Welch, the paper's convention) and eq. (2) for the high- and low-quality tracks
    (dashed, dotted); shaded: the wavenumbers that reach the comfort band at the speed, over which the profile's
    equivalent ``A`` is taken. (b) The 5-s rms of the ``W_ab``-weighted acceleration at each point, after the run-in,
    with each zone's ``a_P95 = N_MV / 6`` (thick) and the zones' boundaries (dotted).

    Parameters
    ----------
    result : ProfileComfort
        From :func:`railride.profile.profile_comfort`.
    ax : sequence of two Axes, optional
        Draw into these instead of a new figure.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> from railride.figures.ride import plot_profile
    >>> from railride.profile import profile_comfort, synthesised_profile
    >>> len(plot_profile(profile_comfort(synthesised_profile(3000.0, seed=2), 160.0, zone_s=30.0)).axes)
    2
    """
    fig, ax = paper_figure("ride-profile", 2, 1, height_in=6.6, ax=ax)
    s = result.spectrum
    omega, psd = s.wavenumber_rad_m, s.psd
    keep = (omega >= s.band_rad_m[0] / 3) & (omega <= s.band_rad_m[1] * 1.5)
    ax[0].axvspan(*s.band_rad_m, color="0.92", lw=0)
    ax[0].loglog(omega[keep], psd[keep], color=_PROFILE, lw=1.2, label="profile (Welch)")
    for track, ls in (("high", "--"), ("low", ":")):
        ax[0].loglog(omega[keep], spatial_psd(omega[keep], track), color="0.1", ls=ls, lw=1.3,
                     label=f"eq. (2), {track} quality")  # fmt: skip
    ax[0].set_xlabel("wavenumber Ω (rad/m)")
    ax[0].set_ylabel("S(Ω) (m²/(rad/m))")
    ax[0].set_title(f"(a) the track: shaded, what reaches 0.5–20 Hz at {result.speed_kmh:g} km/h")

    w_min = WINDOW_S / 60.0
    edges = np.arange(result.rms_5s.shape[1] + 1) * w_min
    zone_min = result.zone_s / 60.0
    starts = np.arange(result.C.size) * zone_min
    for k, point in enumerate(POINTS):
        c = POINT_COLORS[point]
        ax[1].stairs(result.rms_5s[k], edges, baseline=None, color=c, lw=1.2, label=point)
        for z, start in enumerate(starts):
            ax[1].plot([start, start + zone_min], [getattr(result, point)[z] / 6.0] * 2, color=c, lw=2.6)
    _zones(ax[1], starts, zone_min)
    ax[1].set_xlim(0.0, edges[-1])
    ax[1].set_ylim(0.0, None)
    ax[1].set_xlabel("time after the run-in (min)")
    ax[1].set_ylabel("5-s rms (m/s²)")
    zone = _zone_words(result)
    ax[1].set_title(f"(b) the ride: 5-s rms and each zone's $a_{{P95}}$ ({zone})")
    handles = ax[0].get_legend_handles_labels()[0] + ax[1].get_legend_handles_labels()[0]
    fig.legend(handles=handles, loc="outside lower center", ncol=3)
    return fig
