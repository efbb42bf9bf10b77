"""Figures of the chapter "How far the paper can be trusted": compute (``*_data``) and plot (``plot_*``) apart.

Each ``plot_*`` function takes the data and returns the Figure; nothing here
computes physics beyond calling the library.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from matplotlib.colors import LogNorm
from numpy.typing import ArrayLike, NDArray
from scipy.stats import norm

import railride as rr
from railride import _checks
from railride.maps import ComfortBendingMap, FilteringLines, PsdMap
from railride.plotting import POINT_COLORS, paper_figure
from railride.sperling import sperling_index
from railride.standard import StandardComfort, standard_comfort_index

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
    "index_comparison_summary",
    "MatchClaims",
    "match_claims_data",
    "Sensitivity250",
    "sensitivity_250_data",
]

ALPHA = 0.05
"""A match claim survives if chance alone would do as well with probability below this."""

_LINE_STYLE = {28: ("#8e44ad", "-"), 29: ("#d68910", "-"), 30: ("0.15", "--"), 31: ("0.35", ":")}


@dataclass(frozen=True)
class StandardSweep:
    """The standard method and the paper's Gaussian shortcut over a set of speeds.

    Attributes
    ----------
    speed_kmh : ndarray, shape (S,)
        Speeds [km/h].
    standard : StandardComfort
        The standard method (:func:`railride.standard.standard_comfort_index`).
    gaussian : ComfortIndex
        The paper's N_MVZ (eqs. 26–27) at the same speeds.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> sw = ft.standard_sweep_data(rr.PAPER_VEHICLE, [100.0, 200.0], n_realisations=2, duration_s=5.0)
    >>> sw.n_mv().shape, sw.n_mvz().shape
    ((3, 2, 2), (3, 2))
    """

    speed_kmh: NDArray[np.float64]
    standard: StandardComfort
    gaussian: rr.ComfortIndex

    def n_mv(self) -> NDArray[np.float64]:
        """Standard-method N_MV at C, B1, B2.

        Returns
        -------
        ndarray, shape (3, S, R)

        Examples
        --------
        >>> import railride as rr
        >>> from railride.figures import trust as ft
        >>> sw = ft.standard_sweep_data(rr.PAPER_VEHICLE, [100.0, 200.0], n_realisations=2, duration_s=5.0)
        >>> bool((sw.n_mv() > 0).all())
        True
        """
        return np.stack([getattr(self.standard, k) for k in rr.POINTS])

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
    n_realisations: int = 4,
    seed: int = 0,
    duration_s: float = 300.0,
    track: str = "low",
) -> StandardSweep:
    """Run the standard method and eqs. (26)–(27) at the same speeds.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    speed_kmh : array_like, shape (S,)
        Speeds [km/h].
    n_realisations : int
        Track realisations per speed.
    seed : int
        Seed of the realisations.
    duration_s : float
        Length of the zone [s].
    track : {"low", "high"}
        Track quality (eq. 2).

    Returns
    -------
    StandardSweep

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> sw = ft.standard_sweep_data(rr.PAPER_VEHICLE, [100.0, 200.0], n_realisations=2, duration_s=5.0)
    >>> sw.standard.rms_5s.shape
    (2, 2, 3, 1)
    """
    speeds = _checks.speed_kmh(speed_kmh)
    std = standard_comfort_index(
        vehicle, speeds, track, seed=seed, duration_s=duration_s, n_realisations=n_realisations
    )
    return StandardSweep(speeds, std, rr.comfort_index(vehicle, speeds, track))


def plot_standard_vs_gaussian(data: StandardSweep):
    """(a) N_MV by the standard method (band: realisations) and the paper's N_MVZ; (b) their ratio.

    Parameters
    ----------
    data : StandardSweep
        From :func:`standard_sweep_data`.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> sw = ft.standard_sweep_data(rr.PAPER_VEHICLE, [100.0, 200.0], n_realisations=2, duration_s=5.0)
    >>> len(ft.plot_standard_vs_gaussian(sw).axes)
    2
    """
    fig, ax = paper_figure("trust-standard", 2, 1, figsize=(7.0, 7.0), sharex=True)
    n_mv, n_mvz = data.n_mv(), data.n_mvz()
    v = data.speed_kmh
    for k, point in enumerate(rr.POINTS):
        c = POINT_COLORS[point]
        ax[0].plot(v, n_mvz[k], color=c, lw=1.2, ls="--", label=f"{point}: paper's $N_{{MVZ}}$ (eqs. 26-27)")
        ax[0].fill_between(v, n_mv[k].min(axis=-1), n_mv[k].max(axis=-1), color=c, alpha=0.25, lw=0)
        ax[0].plot(v, n_mv[k].mean(axis=-1), color=c, lw=1.6, label=f"{point}: standard $N_{{MV}}$")
        ratio = n_mv[k] / n_mvz[k][:, None]
        ax[1].fill_between(v, ratio.min(axis=-1), ratio.max(axis=-1), color=c, alpha=0.2, lw=0)
        ax[1].plot(v, ratio.mean(axis=-1), color=c, lw=1.5, label=point)
    for bound, _ in rr.COMFORT_SCALE[:2]:
        ax[0].axhline(bound, color="0.5", lw=0.8, ls=":")
    ax[0].set_ylabel("comfort index (–)")
    ax[0].set_title("(a) standard method and Gaussian shortcut")
    ax[0].legend(loc="upper left", fontsize=9, ncol=2)
    ax[1].axhline(1.0, color="0.5", lw=0.8)
    ax[1].set_ylabel("$N_{MV}$ (standard) / $N_{MVZ}$ (paper)")
    ax[1].set_title("(b) ratio")
    ax[1].legend(loc="upper right", ncol=3)
    ax[1].set_xlabel("speed (km/h)")
    ax[1].set_xlim(v.min(), v.max())
    return fig


def plot_rms_distribution(data: StandardSweep, speed_kmh: float, point: str = "C"):
    """Histogram of the 5-s rms values over sigma at one speed (all realisations), with the two 95 % levels.

    Parameters
    ----------
    data : StandardSweep
        From :func:`standard_sweep_data`.
    speed_kmh : float
        The speed shown (the nearest of the sweep) [km/h].
    point : {"C", "B1", "B2"}
        The point shown.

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
    i = int(np.argmin(np.abs(data.speed_kmh - speed_kmh)))
    k = rr.POINTS.index(point)
    x = data.standard.rms_5s[i, :, k, :].ravel() / data.standard.sigma[i, k]
    fig, ax = paper_figure("trust-rms5", figsize=(7.0, 3.6))
    ax.hist(x, bins=30, color=POINT_COLORS[point], alpha=0.6, label="5-s rms / σ (all realisations)")
    ax.axvline(1.0, color="0.3", lw=1.0, label="σ (spectral)")
    p95 = np.percentile(data.standard.rms_5s[i, :, k, :], 95, axis=-1) / data.standard.sigma[i, k]
    ax.axvline(float(p95.mean()), color="k", lw=1.5, ls="--", label="P95 of the 60 values (mean over realisations)")
    ax.axvline(norm.ppf(0.95), color="#c0392b", lw=1.5, label=f"Φ⁻¹(0.95) = {norm.ppf(0.95):.3f} (eqs. 26-27)")
    ax.set_xlabel("5-s rms of the weighted acceleration / σ (–)")
    ax.set_ylabel("count")
    ax.set_title(f"point {point}, {float(data.speed_kmh[i]):.0f} km/h")
    ax.legend(loc="center right", fontsize=9)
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


def plot_index_comparison(data: IndexComparison):
    """(a) W_z against speed; (b) N_MVZ against speed, the three points in each.

    Parameters
    ----------
    data : IndexComparison
        From :func:`index_comparison_data`.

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
    fig, ax = paper_figure("trust-sperling", 2, 1, figsize=(7.0, 6.5), sharex=True)
    for k, point in enumerate(rr.POINTS):
        ax[0].plot(data.speed_kmh, data.w_z[k], color=POINT_COLORS[point], label=point)
        ax[1].plot(data.speed_kmh, data.n_mvz[k], color=POINT_COLORS[point], label=point)
    ax[0].set_ylabel("Sperling's $W_z$ (–)")
    ax[0].set_title("(a) Sperling's index")
    ax[1].set_ylabel("$N_{MVZ}$ (–)")
    ax[1].set_title("(b) the paper's comfort index")
    for a in ax:
        a.legend(loc="upper left")
    ax[1].set_xlabel("speed (km/h)")
    ax[1].set_xlim(data.speed_kmh.min(), data.speed_kmh.max())
    return fig


def _overlay_lines(ax, lines: tuple[FilteringLines, ...], equations, f_range, v_range, *, transpose: bool) -> None:
    """Draw ``V_n(f) = slope_n f`` for the chosen equations inside the plotted window."""
    f = np.linspace(*f_range, 200)
    for fam in lines:
        if fam.equation not in equations:
            continue
        color, ls = _LINE_STYLE[fam.equation]
        speeds = fam.speed_kmh(f)
        for j, row in enumerate(speeds):
            keep = (row >= v_range[0]) & (row <= v_range[1])
            if keep.sum() < 2:
                continue
            x, y = (row[keep], f[keep]) if transpose else (f[keep], row[keep])
            ax.plot(x, y, color=color, ls=ls, lw=0.7, label=f"eq. ({fam.equation})" if j == 0 else None)


def plot_psd_map(data: PsdMap, lines: tuple[FilteringLines, ...], *, equations=(30, 31), decades: float = 5.0):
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
    fig, ax = paper_figure("trust-psd-map", 3, 1, figsize=(7.0, 9.0), sharex=True)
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
        ax[0].legend(handles, labels, loc="lower right", fontsize=9, framealpha=0.8, frameon=True)
    fig.colorbar(mesh, ax=ax, label="acceleration PSD ((m/s²)²/(rad/s))", shrink=0.6)
    return fig


def plot_comfort_bending_map(
    data: ComfortBendingMap, lines: tuple[FilteringLines, ...], *, equations=(30, 31), trend_kmh: float | None = 30.0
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

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import railride as rr
    >>> from railride import maps
    >>> from railride.figures import trust as ft
    >>> m = maps.comfort_bending_map(rr.PAPER_VEHICLE, [100.0, 110.0, 120.0], [7.5, 8.5])
    >>> len(ft.plot_comfort_bending_map(m, maps.filtering_lines(rr.PAPER_VEHICLE, 3), trend_kmh=None).axes)
    6
    """
    from scipy.ndimage import uniform_filter1d

    fig, ax = paper_figure("trust-comfort-map", 3, 1, figsize=(7.0, 9.0), sharex=True)
    v_range = (float(data.speed_kmh[0]), float(data.speed_kmh[-1]))
    f_range = (float(data.bending_hz[0]), float(data.bending_hz[-1]))
    values = data.n_mv
    label = "$N_{MVZ}$ (–)"
    if trend_kmh is not None:
        step = float(np.mean(np.diff(data.speed_kmh)))
        size = max(3, int(round(trend_kmh / step)) | 1)
        values = data.n_mv / uniform_filter1d(data.n_mv, size, axis=-1, mode="nearest")
        label = f"$N_{{MVZ}}$ / its {trend_kmh:g}-km/h running mean (–)"
    for k, point in enumerate(rr.POINTS):
        mesh = ax[k].pcolormesh(
            data.speed_kmh, data.bending_hz, values[k], cmap="magma", shading="nearest", rasterized=True
        )
        _overlay_lines(ax[k], lines, equations, f_range, v_range, transpose=True)
        ax[k].set_xlim(*v_range)
        ax[k].set_ylim(*f_range)
        ax[k].set_title(f"({'abc'[k]}) point {point}")
        ax[k].set_ylabel("bending frequency (Hz)")
        ax[k].grid(False)
        fig.colorbar(mesh, ax=ax[k], label=label)
    ax[-1].set_xlabel("speed (km/h)")
    handles, labels = ax[0].get_legend_handles_labels()
    if handles:
        ax[0].legend(handles, labels, loc="upper right", fontsize=9, framealpha=0.8, frameon=True)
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
    ``pred_*`` values come from :func:`railride.standard.window_statistics`.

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
    >>> bool(s["ratio_max"] < 1)
    True
    """
    from railride.standard import window_statistics

    n_mv, n_mvz = data.n_mv(), data.n_mvz()  # (3, S, R), (3, S)
    std = data.standard
    sigma = np.moveaxis(std.sigma, -1, 0)  # (3, S)
    rms = np.moveaxis(std.rms, -1, 0)  # (3, S, R)
    p95 = n_mv / 6.0
    sigma_paper = n_mvz / (6.0 * norm.ppf(0.95))
    ratio = n_mv / n_mvz[..., None]
    stats = window_statistics(vehicle, data.speed_kmh, track, band_hz=std.band_hz)
    like = rms / sigma[..., None]
    classes_differ = sum(
        rr.comfort_category(float(a)) != rr.comfort_category(float(b))
        for a, b in zip(n_mv.mean(axis=-1).ravel(), n_mvz.ravel(), strict=True)
    )
    out = {
        "ratio_mean": float(ratio.mean()),
        "ratio_min": float(ratio.min()),
        "ratio_max": float(ratio.max()),
        "p95_over_sigma_mean": float((p95 / sigma[..., None]).mean()),
        "pred_p95_over_sigma_mean": float(stats.p95_over_sigma.mean()),
        "band_factor_mean": float((sigma / sigma_paper).mean()),
        "gauss_factor": float(norm.ppf(0.95)),
        "rms_over_sigma_mean": float(like.mean()),
        "rms_over_sigma_spread": float(like.std(axis=-1, ddof=1).mean()),
        "rms_over_sigma_maxdev": float(np.abs(like - 1).max()),
        "n_mv_spread_rel": float((n_mv.std(axis=-1, ddof=1) / n_mv.mean(axis=-1)).mean()),
        "cv_ms_pred_mean": float(stats.cv_mean_square.mean()),
        "n_cases": int(n_mvz.size),
        "n_classes_differ": int(classes_differ),
        "n_realisations": int(n_mv.shape[-1]),
        "n_speeds": int(data.speed_kmh.size),
        "duration_s": float(std.duration_s),
        "weighting_error_pct": 100 * float(std.weighting_error),
    }
    for k, point in enumerate(rr.POINTS):
        out[f"ratio_mean_{point}"] = float(ratio[k].mean())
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


@dataclass(frozen=True)
class MatchClaims:
    """Each claim "the minima sit at the filtering velocities", beside its chance rate and p-values.

    Attributes
    ----------
    claim : list of str
        What is claimed (figure, point, frequency).
    window_kmh : list of float
        Window of a match [km/h].
    m, k : list of int
        Minima, and minima within the window.
    rate, expected : list of float
        Chance rate and ``m * rate``.
    p_binomial, p_resampled, p_distance : list of float
        As in :class:`railride.evidence.MatchTest`.

    Examples
    --------
    >>> from railride.figures.trust import MatchClaims
    >>> MatchClaims(["x"], [3.0], [2], [1], [0.5], [1.0], [0.75], [0.75], [0.5]).columns()["verdict"]
    ['no better than chance']
    """

    claim: list[str]
    window_kmh: list[float]
    m: list[int]
    k: list[int]
    rate: list[float]
    expected: list[float]
    p_binomial: list[float]
    p_resampled: list[float]
    p_distance: list[float]

    def columns(self) -> dict[str, list]:
        """Table columns (p-values and rates rounded for display).

        Returns
        -------
        dict of str to list

        Examples
        --------
        >>> from railride.figures.trust import MatchClaims
        >>> MatchClaims(["x"], [3.0], [2], [2], [0.01], [0.02], [1e-4], [1e-4], [1e-4]).columns()["verdict"]
        ['survives (p < 0.05)']
        """
        return {
            "claim": self.claim,
            "window (km/h)": self.window_kmh,
            "minima": self.m,
            "within window": self.k,
            "chance rate": [round(x, 3) for x in self.rate],
            "expected by chance": [round(x, 1) for x in self.expected],
            "p (binomial)": [f"{x:.2g}" for x in self.p_binomial],
            "p (resampled)": [f"{x:.2g}" for x in self.p_resampled],
            "p (mean distance)": [f"{x:.2g}" for x in self.p_distance],
            "verdict": [f"survives (p < {ALPHA:g})" if p < ALPHA else "no better than chance" for p in self.p_binomial],
        }


def match_claims_data(vehicle: rr.Vehicle, track: str = "low", *, n_draws: int = 20_000, seed: int = 0) -> MatchClaims:
    """The match claims of the results chapter, recomputed, each with its chance rate and p-values.

    Fig. 10: minima at least 0.3 decades deep of the PSD against speed (0.02 km/h
    steps) at the resonance frequencies, matched within 2 km/h to the filtering
    velocities at the same frequency. Fig. 12: minima at least 0.001 deep of
    N_MVZ against speed (1 km/h steps) at the three points, matched within 3 km/h
    to the velocities at all three frequencies. The range is 20–250 km/h.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (its resonance frequencies: :func:`railride.paper.resonance_frequencies`).
    track : {"low", "high"}
        Track quality (eq. 2).
    n_draws : int
        Random sets for the resampled p-values.
    seed : int
        Seed of the resampling.

    Returns
    -------
    MatchClaims

    Examples
    --------
    >>> import railride as rr
    >>> from railride.figures import trust as ft
    >>> len(ft.match_claims_data(rr.PAPER_VEHICLE, n_draws=200).claim)
    5
    """
    from railride.analysis import local_minima
    from railride.evidence import match_test, velocities_in_range
    from railride.figures.results import fig10_data, fig12_data

    d10 = fig10_data(vehicle, track=track)  # the curves of Fig. 10 and Fig. 12 themselves
    f3 = [d10.resonances_hz[mode] for mode in ("bounce", "pitch", "bending")]
    rows: dict[str, list] = {name: [] for name in MatchClaims.__dataclass_fields__}

    def add(claim: str, minima: NDArray[np.float64], freqs: list[float], window: float) -> None:
        if minima.size == 0:
            return
        v = velocities_in_range(vehicle, freqs, margin_kmh=window)
        t = match_test(minima, v, window, n_draws=n_draws, seed=seed)
        for name, value in (
            ("claim", claim),
            ("window_kmh", window),
            ("m", t.m),
            ("k", t.k),
            ("rate", t.rate),
            ("expected", t.expected),
            ("p_binomial", t.p_binomial),
            ("p_resampled", t.p_resampled),
            ("p_distance", t.p_distance),
        ):
            rows[name].append(value)

    for label, k, fi in (("bounce", 0, 0), ("pitch", 1, 1), ("pitch", 2, 1), ("bending", 0, 2)):
        x = local_minima(d10.speed_kmh, d10.psd[:, k, fi], min_prominence=0.3).x
        add(f"Fig. 10: PSD at {rr.POINTS[k]}, {label} frequency ({f3[fi]:.3g} Hz)", x, [f3[fi]], 2.0)
    d12 = fig12_data(vehicle, track=track)
    pooled = [local_minima(d12.speed_kmh, d12.n_mv[k], min_prominence=0.001, log=False).x for k in range(3)]
    add("Fig. 12: N_MVZ at C, B1, B2 (pooled)", np.concatenate(pooled), f3, 3.0)
    return MatchClaims(**rows)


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
        return {
            "case": self.case,
            "C": [round(x, 3) for x in self.C],
            "B1": [round(x, 3) for x in self.B1],
            "B2": [round(x, 3) for x in self.B2],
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
