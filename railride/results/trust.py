"""The data of the trust chapter: EN 12299's standard method against the Gaussian shortcut
(:mod:`railride.results.standard`), Sperling's index, and the sensitivity of the indices at 250 km/h."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

import railride as rr
from railride import _checks
from railride.sperling import sperling_index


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
    >>> from railride.results import index_comparison_data
    >>> index_comparison_data(rr.PAPER_VEHICLE, [100.0, 200.0]).n_mvz.shape
    (3, 2)
    """
    speeds = _checks.speed_kmh(speed_kmh)
    wz = sperling_index(vehicle, speeds, track)
    ci = rr.comfort_index(vehicle, speeds, track)
    return IndexComparison(
        speeds, np.stack([getattr(wz, k) for k in rr.POINTS]), np.stack([getattr(ci, k) for k in rr.POINTS])
    )


def ranking(values: dict[str, float]) -> str:
    """The points ordered by decreasing value, e.g. ``"C > B2 > B1"``.

    Parameters
    ----------
    values : dict of str to float
        Value per point.

    Returns
    -------
    str
    """
    return " > ".join(sorted(values, key=lambda k: -values[k]))


@dataclass(frozen=True)
class IndexAgreement:
    """How alike Sperling's ``W_z`` and the paper's ``N_MVZ`` rank the speeds and the points, and their minima.

    Attributes
    ----------
    spearman : tuple of float
        Rank correlation (Spearman) of ``W_z`` and ``N_MVZ`` over speed at C, B1, B2.
    minima_w_z, minima_n_mvz : tuple of int
        Strict local minima of each index over speed at C, B1, B2 (any depth, on the grid of the data).
    share_same_point_order : float
        Share of the speeds at which both order the three points alike.
    share_same_top_point : float
        Share of the speeds at which both put the same point highest.
    """

    spearman: tuple[float, ...]
    minima_w_z: tuple[int, ...]
    minima_n_mvz: tuple[int, ...]
    share_same_point_order: float
    share_same_top_point: float


def index_comparison_summary(data: IndexComparison) -> IndexAgreement:
    """Rank agreement of W_z and N_MVZ over speed (Spearman) and over points, and their local minima.

    Parameters
    ----------
    data : IndexComparison
        From :func:`index_comparison_data`.

    Returns
    -------
    IndexAgreement

    Examples
    --------
    >>> import numpy as np, railride as rr
    >>> from railride.results import index_comparison_data, index_comparison_summary
    >>> s = index_comparison_summary(index_comparison_data(rr.PAPER_VEHICLE, np.arange(100.0, 200.0, 10.0)))
    >>> bool(s.spearman[1] > 0.9)
    True
    """
    from scipy.stats import spearmanr

    from railride.analysis import local_minima

    same_order = np.all(np.argsort(-data.w_z, axis=0) == np.argsort(-data.n_mvz, axis=0), axis=0)
    return IndexAgreement(
        spearman=tuple(float(spearmanr(data.w_z[k], data.n_mvz[k]).statistic) for k in range(len(rr.POINTS))),
        minima_w_z=tuple(len(local_minima(data.speed_kmh, y, log=False)) for y in data.w_z),
        minima_n_mvz=tuple(len(local_minima(data.speed_kmh, y, log=False)) for y in data.n_mvz),
        share_same_point_order=float(same_order.mean()),
        share_same_top_point=float(np.mean(np.argmax(data.w_z, axis=0) == np.argmax(data.n_mvz, axis=0))),
    )


@dataclass(frozen=True)
class Sensitivity250:
    """N_MVZ at C, B1, B2 near 250 km/h for each choice the paper leaves open.

    Attributes
    ----------
    case : list of str
        What was changed (the first is the base case).
    C, B1, B2 : list of float
        N_MVZ at each point.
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
        """
        return [ranking({"C": c, "B1": b1, "B2": b2}) for c, b1, b2 in zip(self.C, self.B1, self.B2, strict=True)]

    def columns(self) -> dict[str, list]:
        """Table columns: the indices rounded, the ranking and the class of Table 2 at B2.

        Returns
        -------
        dict of str to list
        """
        from railride.formatting import fixed

        return {
            "case": self.case,
            "N_MVZ at C": [fixed(x, 3) for x in self.C],
            "at B1": [fixed(x, 3) for x in self.B1],
            "at B2": [fixed(x, 3) for x in self.B2],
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
    >>> from railride.results import sensitivity_250_data
    >>> sensitivity_250_data(rr.PAPER_VEHICLE).ranking()[0]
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
