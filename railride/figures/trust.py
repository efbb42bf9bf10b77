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
from railride.maps import ComfortBendingMap, FilteringLines, PsdMap
from railride.plotting import POINT_COLORS, paper_figure
from railride.sperling import sperling_index
from railride.standard import StandardComfort, standard_comfort_index

__all__ = [
    "StandardSweep",
    "standard_sweep_data",
    "plot_standard_vs_gaussian",
    "plot_rms_distribution",
    "IndexComparison",
    "index_comparison_data",
    "plot_index_comparison",
    "plot_psd_map",
    "plot_comfort_bending_map",
]

_LINE_STYLE = {28: ("#8e44ad", "-"), 29: ("#d68910", "-"), 30: ("0.15", "--"), 31: ("0.35", ":")}


@dataclass(frozen=True)
class StandardSweep:
    """The standard method and the paper's Gaussian shortcut over a set of speeds."""

    speed_kmh: NDArray[np.float64]
    standard: StandardComfort
    gaussian: rr.ComfortIndex

    def n_mv(self) -> NDArray[np.float64]:
        """Standard-method N_MV, shape (3, S, R)."""
        return np.stack([getattr(self.standard, k) for k in rr.POINTS])

    def n_mvz(self) -> NDArray[np.float64]:
        """The paper's N_MVZ, shape (3, S)."""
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
    """Run the standard method and eqs. (26)–(27) at the same speeds."""
    speeds = np.asarray(speed_kmh, dtype=float)
    std = standard_comfort_index(
        vehicle, speeds, track, seed=seed, duration_s=duration_s, n_realisations=n_realisations
    )
    return StandardSweep(speeds, std, rr.comfort_index(vehicle, speeds, track))


def plot_standard_vs_gaussian(data: StandardSweep):
    """(a) N_MV by the standard method (band: realisations) and the paper's N_MVZ; (b) their ratio."""
    fig, ax = paper_figure("trust-standard", 1, 2, figsize=(11.0, 4.0))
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
    ax[0].legend(loc="upper left", fontsize=7, ncol=2)
    ax[1].axhline(1.0, color="0.5", lw=0.8)
    ax[1].set_ylabel("$N_{MV}$ (standard) / $N_{MVZ}$ (paper)")
    ax[1].set_title("(b) ratio")
    ax[1].legend(loc="lower right")
    for a in ax:
        a.set_xlabel("speed (km/h)")
        a.set_xlim(v.min(), v.max())
    return fig


def plot_rms_distribution(data: StandardSweep, speed_kmh: float, point: str = "C"):
    """Histogram of the 5-s rms values over sigma at one speed (all realisations), with the two 95 % levels."""
    i = int(np.argmin(np.abs(data.speed_kmh - speed_kmh)))
    k = rr.POINTS.index(point)
    x = data.standard.rms_5s[i, :, k, :].ravel() / data.standard.sigma[i, k]
    fig, ax = paper_figure("trust-rms5", figsize=(7.0, 3.6))
    ax.hist(x, bins=30, color=POINT_COLORS[point], alpha=0.6, label="5-s rms / σ (all realisations)")
    ax.axvline(1.0, color="0.3", lw=1.0, label="σ (spectral)")
    p95 = np.percentile(data.standard.rms_5s[i, :, k, :], 95, axis=-1) / data.standard.sigma[i, k]
    ax.axvline(float(p95.mean()), color="k", lw=1.5, ls="--", label="P95 of the 60 values (mean over realisations)")
    ax.axvline(norm.ppf(0.95), color="#c0392b", lw=1.5, label="Φ⁻¹(0.95) = 1.645 (eqs. 26-27)")
    ax.set_xlabel("5-s rms of the weighted acceleration / σ (–)")
    ax.set_ylabel("count")
    ax.set_title(f"point {point}, {float(data.speed_kmh[i]):.0f} km/h")
    ax.legend(loc="upper right", fontsize=8)
    return fig


@dataclass(frozen=True)
class IndexComparison:
    """Sperling's W_z and the paper's N_MVZ at the same speeds."""

    speed_kmh: NDArray[np.float64]
    w_z: NDArray[np.float64]  # (3, S)
    n_mvz: NDArray[np.float64]  # (3, S)


def index_comparison_data(vehicle: rr.Vehicle, speed_kmh: ArrayLike, track: str = "low") -> IndexComparison:
    """W_z and N_MVZ at C, B1, B2 over ``speed_kmh``."""
    speeds = np.asarray(speed_kmh, dtype=float)
    wz = sperling_index(vehicle, speeds, track)
    ci = rr.comfort_index(vehicle, speeds, track)
    return IndexComparison(
        speeds, np.stack([getattr(wz, k) for k in rr.POINTS]), np.stack([getattr(ci, k) for k in rr.POINTS])
    )


def plot_index_comparison(data: IndexComparison):
    """(a) W_z against speed; (b) N_MVZ against speed, the three points in each."""
    fig, ax = paper_figure("trust-sperling", 1, 2, figsize=(11.0, 3.8))
    for k, point in enumerate(rr.POINTS):
        ax[0].plot(data.speed_kmh, data.w_z[k], color=POINT_COLORS[point], label=point)
        ax[1].plot(data.speed_kmh, data.n_mvz[k], color=POINT_COLORS[point], label=point)
    ax[0].set_ylabel("Sperling's $W_z$ (–)")
    ax[0].set_title("(a) Sperling's index")
    ax[1].set_ylabel("$N_{MVZ}$ (–)")
    ax[1].set_title("(b) the paper's comfort index")
    for a in ax:
        a.set_xlabel("speed (km/h)")
        a.set_xlim(data.speed_kmh.min(), data.speed_kmh.max())
        a.legend(loc="upper left")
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
    """The acceleration PSD over speed × frequency at C, B1, B2 with the filtering lines ``V_n(f)`` overlaid."""
    fig, ax = paper_figure("9-map", 1, 3, figsize=(12.0, 4.2), sharey=True)
    top = float(data.psd.max())
    normer = LogNorm(vmin=top * 10**-decades, vmax=top)
    v_range = (float(data.speed_kmh[0]), float(data.speed_kmh[-1]))
    f_range = (float(data.f_hz[0]), float(data.f_hz[-1]))
    mesh = None
    for k, point in enumerate(rr.POINTS):
        mesh = ax[k].pcolormesh(data.speed_kmh, data.f_hz, np.clip(data.psd[k].T, top * 10**-decades, None),
                                norm=normer, cmap="viridis", shading="nearest", rasterized=True)
        _overlay_lines(ax[k], lines, equations, f_range, v_range, transpose=True)
        ax[k].set_xlim(*v_range)
        ax[k].set_ylim(*f_range)
        ax[k].set_yscale("log")
        ax[k].set_title(f"({'abc'[k]}) point {point}")
        ax[k].set_xlabel("speed (km/h)")
        ax[k].grid(False)
    ax[0].set_ylabel("frequency (Hz)")
    handles, labels = ax[0].get_legend_handles_labels()
    if handles:
        ax[2].legend(handles, labels, loc="lower right", fontsize=8, framealpha=0.8, frameon=True)
    fig.colorbar(mesh, ax=ax, label="acceleration PSD ((m/s²)²/(rad/s))", shrink=0.9)
    return fig


def plot_comfort_bending_map(
    data: ComfortBendingMap, lines: tuple[FilteringLines, ...], *, equations=(30, 31), trend_kmh: float | None = 30.0
):
    """N_MVZ over speed × bending frequency at C, B1, B2, with the filtering lines of the bending family.

    With ``trend_kmh`` the colour is N_MVZ divided by its running mean over that
    many km/h of speed (the steady rise with speed removed, so the minima show as
    dark bands); with None, N_MVZ itself.
    """
    from scipy.ndimage import uniform_filter1d

    fig, ax = paper_figure("13-map", 1, 3, figsize=(12.0, 4.0), sharey=True)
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
        mesh = ax[k].pcolormesh(data.speed_kmh, data.bending_hz, values[k], cmap="magma", shading="nearest",
                                rasterized=True)
        _overlay_lines(ax[k], lines, equations, f_range, v_range, transpose=True)
        ax[k].set_xlim(*v_range)
        ax[k].set_ylim(*f_range)
        ax[k].set_title(f"({'abc'[k]}) point {point}")
        ax[k].set_xlabel("speed (km/h)")
        ax[k].grid(False)
        fig.colorbar(mesh, ax=ax[k], label=label, shrink=0.85)
    ax[0].set_ylabel("bending frequency (Hz)")
    handles, labels = ax[0].get_legend_handles_labels()
    if handles:
        ax[0].legend(handles, labels, loc="upper left", fontsize=8, framealpha=0.8, frameon=True)
    return fig
