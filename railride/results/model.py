"""The data of the model chapter: Fig. 1, the carbody mode shapes, the track spectrum, eq. (17) as printed, the
moduli of Table 1, the modes beside the free–free beam (:func:`mode_summary`) and the comfort index over the published
range of the bending damping (:func:`damping_range`)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from railride._checks import speed_kmh as speed_kmh_checked
from railride._checks import whole_number
from railride.beam import bending_frequency, bending_stiffness_for, modal_mass, mode_shape, mode_slope
from railride.modal import modes
from railride.model import output_vectors, point_output_vectors
from railride.paper import printed_value
from railride.sensitivity import ComfortSweep
from railride.track import TRACK_QUALITY, spatial_psd, track_psd
from railride.vehicle import PAPER_VEHICLE, Vehicle, checked_vehicle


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
    >>> from railride import PAPER_VEHICLE
    >>> from railride.results import fig01_data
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
    >>> from railride import PAPER_VEHICLE
    >>> from railride.results import mode_shapes_data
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
    >>> from railride.results import track_psd_data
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


def _generalised_forces(
    v: Vehicle, vertical: float, longitudinal: float, primary: float, modal: float, printed: bool, eq14_index: str
) -> NDArray[np.float64]:
    """``Q[r]``: the linear form of the right-hand side of the equation of coordinate ``r`` (eqs. 10–14).

    The coefficients are the stiffnesses (for K) or the damper coefficients (for C) of eqs. (5), (6), (15),
    (16) and of the bending mode (eq. 12); ``eq14_index`` reads the free index of eq. (14) (:data:`EQ14_READINGS`).
    """
    e = np.eye(7)
    ends = v.support_positions
    x_at, dx_at = mode_shape(v, ends), mode_slope(v, ends)
    h_c, h_b, a_b = v.h_carbody, v.h_bogie, v.a_b
    q = np.zeros((7, 7))
    f_xc_both = np.zeros(7)
    for i, (arm, zb, thb) in enumerate(((v.a_c, 3, 4), (-v.a_c, 5, 6))):  # l_i - L_c/2 = ±a_c
        w = e[0] + arm * e[1] + x_at[i] * e[2]  # w_c(l_i), eq. (7)
        slope = e[1] + dx_at[i] * e[2]  # ∂w_c/∂x at l_i
        f_zc = -vertical * (w - e[zb])  # eq. (5)
        f_xc = longitudinal * (h_c * slope + h_b * e[thb])  # eq. (6)
        q[0] += f_zc  # eq. (10)
        q[1] += arm * f_zc + (1.0 if printed else -1.0) * h_c * f_xc  # eq. (11): printed +, erratum −
        q[2] += x_at[i] * f_zc - h_c * dx_at[i] * f_xc  # eq. (12)
        q[zb] -= f_zc  # eq. (13)
        f_xc_both += f_xc
        if eq14_index == "own":
            q[thb] -= h_b * f_xc  # eq. (14), the free index read as the bogie's own
        for lead in (1.0, -1.0):  # wheelset 1 (3) leads bogie 1 (2), wheelset 2 (4) trails
            sign = (1.0 if i == 0 else -1.0) if printed else lead  # eqs. (15)-(16): printed one sign per bogie
            f_zb = -primary * (e[zb] + sign * a_b * e[thb])
            q[zb] += f_zb  # eq. (13)
            q[thb] += lead * a_b * f_zb  # eq. (14): a_b Σ ±F_zbi
    if eq14_index == "both":
        for thb in (4, 6):
            q[thb] -= h_b * f_xc_both  # eq. (14), the free index read as summed over both bogies
    q[2] -= modal * e[2]  # eq. (12): k_mc T_c (c_mc T_c') on the left-hand side
    return q


EQ14_READINGS = {
    "own": "eq. (14) with each bogie's own F_xc",
    "both": "eq. (14) with F_xc summed over both bogies",
}
"""The readings of the free index ``i`` of ``- h_b F_xci`` in the printed eq. (14), by key of :func:`force_matrices`."""


def force_matrices(
    vehicle: Vehicle, *, printed: bool, eq14_index: str = "own"
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """K and C of eq. (17) assembled term by term from the force equations (5)–(6) and (10)–(16).

    With ``printed=True`` the equations are taken as the paper prints them:
    ``+ Σ h_c F_xci`` in eq. (11), and in eqs. (15)–(16) one sign of ``a_b θ_b``
    for both wheelsets of a bogie. The printed eq. (14) leaves the index ``i`` of
    ``- h_b F_xci`` free; ``eq14_index`` chooses how it is read (:data:`EQ14_READINGS`):
    each bogie's own ``F_xc`` (``"own"``, the erratum's reading) or the sum over
    both bogies (``"both"``). With ``printed=False`` the errata are applied
    (:data:`railride.ERRATA`); the result is then the energy assembly of
    :func:`railride.system_matrices`, reached by another route.

    Parameters
    ----------
    vehicle : Vehicle
    printed : bool
        The equations as printed, or with the errata.
    eq14_index : {"own", "both"}
        The reading of the free index of eq. (14) (with ``printed=False`` only ``"own"``, the erratum).

    Returns
    -------
    K, C : ndarray, shape (7, 7)
        Rows are the equations, columns the coordinates, both in the order of :data:`railride.DOF_NAMES`.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.
    ValueError
        If ``eq14_index`` is not a key of :data:`EQ14_READINGS`, or is ``"both"`` with the errata.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.results import force_matrices
    >>> k, _ = force_matrices(rr.PAPER_VEHICLE, printed=True)
    >>> i, j = rr.DOF_NAMES.index("theta_c"), rr.DOF_NAMES.index("theta_b1")
    >>> float(k[i, j] / 1e6), float(k[j, i] / 1e6)  # eq. (11) as printed: -2 k_xc h_c h_b against +2 k_xc h_c h_b
    (-1.04, 1.04)
    """
    v = checked_vehicle("vehicle", vehicle)
    if eq14_index not in EQ14_READINGS:
        raise ValueError(f"eq14_index must be one of {', '.join(map(repr, EQ14_READINGS))}, got {eq14_index!r}")
    if not printed and eq14_index != "own":
        raise ValueError("with the errata (printed=False) eq. (14) takes each bogie's own F_xc: eq14_index='own'")
    m_mc = modal_mass(v)
    omega_c = 2 * np.pi * bending_frequency(v)
    k_mc, c_mc = omega_c**2 * m_mc, 2 * v.bending_damping_ratio * omega_c * m_mc
    springs = (v.secondary_vertical_stiffness, v.secondary_longitudinal_stiffness, v.primary_vertical_stiffness)
    dampers = (v.secondary_vertical_damping, v.secondary_longitudinal_damping, v.primary_vertical_damping)
    k = _generalised_forces(v, *springs, k_mc, printed, eq14_index)
    c = _generalised_forces(v, *dampers, c_mc, printed, eq14_index)
    return -k, -c


@dataclass(frozen=True)
class ModuliConsistency:
    """How the paper's bending moduli for 7 and 10 Hz (section 5) relate to eq. (9) and to Table 1.

    Attributes
    ----------
    ei_paper : dict
        Frequency [Hz] -> the paper's EI [N m²] (claims ``ei-7hz``, ``ei-10hz``).
    ei_eq9 : dict
        Frequency [Hz] -> EI from eq. (9) for the vehicle's beam [N m²].
    ratio_paper, ratio_eq9 : float
        EI(10 Hz) / EI(7 Hz): the paper's, and eq. (9)'s ``(10/7)²``.
    ei_8hz_implied : dict
        Frequency [Hz] -> the EI for 8 Hz the paper's value at that frequency implies (eq. 9 scaling) [N m²].
    ei_8hz_eq9 : float
        EI for exactly 8 Hz from eq. (9) [N m²].
    mass_excess : dict
        Frequency [Hz] -> relative excess of mass per length over ``m_c / L_c`` that would give the paper's
        EI at that frequency (eq. 9 fixes EI / rho).
    """

    ei_paper: dict[float, float]
    ei_eq9: dict[float, float]
    ratio_paper: float
    ratio_eq9: float
    ei_8hz_implied: dict[float, float]
    ei_8hz_eq9: float
    mass_excess: dict[float, float]


def moduli_consistency(vehicle: Vehicle = PAPER_VEHICLE) -> ModuliConsistency:
    """Compare the paper's EI for 7 and 10 Hz (claims ``ei-7hz``, ``ei-10hz``) with eq. (9) for ``vehicle``.

    The paper's values belong to the vehicle of Table 1, the default; for another
    vehicle the comparison is computed all the same but says nothing about the paper.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    ModuliConsistency

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.

    Examples
    --------
    >>> from railride.results import moduli_consistency
    >>> c = moduli_consistency()
    >>> round(c.ratio_eq9, 4), round(c.ei_8hz_eq9 / 1e9, 3)
    (2.0408, 3.016)
    """
    v = checked_vehicle("vehicle", vehicle)
    ei_paper = {7.0: printed_value("ei-7hz"), 10.0: printed_value("ei-10hz")}
    ei_eq9 = {f: bending_stiffness_for(v, f) for f in ei_paper}
    ei_8 = bending_stiffness_for(v, 8.0)
    return ModuliConsistency(
        ei_paper=ei_paper,
        ei_eq9=ei_eq9,
        ratio_paper=ei_paper[10.0] / ei_paper[7.0],
        ratio_eq9=ei_eq9[10.0] / ei_eq9[7.0],
        ei_8hz_implied={f: ei_8 * ei_paper[f] / ei_eq9[f] for f in ei_paper},
        ei_8hz_eq9=ei_8,
        mass_excess={f: ei_paper[f] / ei_eq9[f] - 1.0 for f in ei_paper},
    )


def coupled_bending_stiffness_for(vehicle: Vehicle, f_hz: float) -> float:
    """The bending stiffness EI that puts the vehicle's coupled bending mode (eq. 17) at ``f_hz`` [N m²].

    The free–free beam of eq. (9) bends at ``f_hz`` with :func:`railride.bending_stiffness_for`; on its suspension the
    carbody bends at another frequency (:func:`railride.natural_frequencies`, ``"carbody bending"``). This is the EI
    for which that coupled mode, not the beam, lies at ``f_hz``: Brent's method on the coupled frequency, to 1e-9
    of EI, starting from the beam's EI.

    Parameters
    ----------
    vehicle : Vehicle
        Every field but ``bending_stiffness`` is kept.
    f_hz : float
        The coupled bending frequency wanted [Hz].

    Returns
    -------
    float
        EI [N m²].

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.
    ValueError
        If no EI the vehicle accepts, with the beam between half and twice ``f_hz``, puts the coupled mode there.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.results import coupled_bending_stiffness_for
    >>> ei = coupled_bending_stiffness_for(rr.PAPER_VEHICLE, 8.0)
    >>> round(rr.natural_frequencies(rr.PAPER_VEHICLE.replace(bending_stiffness=ei))["carbody bending"], 6)
    8.0
    """
    from scipy.optimize import brentq

    from railride.modal import natural_frequencies

    v = checked_vehicle("vehicle", vehicle)
    beam = bending_stiffness_for(v, f_hz)

    def excess(log_ei: float) -> float:
        return natural_frequencies(v.replace(bending_stiffness=float(np.exp(log_ei))))["carbody bending"] - f_hz

    lo, hi = np.log(beam / 4.0), np.log(beam * 4.0)  # the beam between f/2 and 2 f
    try:
        return float(np.exp(brentq(excess, lo, hi, xtol=1e-9)))
    except ValueError:
        raise ValueError(
            f"no bending stiffness with the free-free beam between {f_hz / 2:g} and {2 * f_hz:g} Hz puts the coupled "
            f"bending mode of this vehicle at {f_hz:g} Hz"
        ) from None


@dataclass(frozen=True)
class ModeSummary:
    """The seven modes of a vehicle and what the model chapter says of them, for its prose.

    Attributes
    ----------
    names : tuple of str
        The modes (:func:`railride.modes`), by increasing frequency.
    frequency_hz : tuple of float
        Their natural frequencies [Hz].
    damping_ratio : tuple of float
        Their damping ratios.
    beam_hz : float
        The first bending frequency of the free–free carbody beam, eq. (9) [Hz].
    coupled_bending_hz : float
        The coupled bending mode of the vehicle on its suspension, eq. (17) [Hz].
    coupled_bending_damping_ratio : float
        The damping ratio of that mode (the material's and the suspension dampers' together).
    material_damping_ratio : float
        The beam's own structural damping ratio ``ζ_c`` (Table 1's choice, :attr:`Vehicle.bending_damping_ratio`).
    bogie_below, bogie_above : tuple of str
        The bogie modes below and above the coupled bending mode, by frequency.
    pair_gap : dict
        ``"bogie bounce"``, ``"bogie pitch"`` -> relative gap between the in-phase and the anti-phase mode.
    bands_hz : dict
        Point -> its integration band of the comfort index (eqs. 26–27) [Hz].
    outside_band : dict
        Point -> the carbody modes outside its band (an empty tuple: all three inside).
    """

    names: tuple[str, ...]
    frequency_hz: tuple[float, ...]
    damping_ratio: tuple[float, ...]
    beam_hz: float
    coupled_bending_hz: float
    coupled_bending_damping_ratio: float
    material_damping_ratio: float
    bogie_below: tuple[str, ...]
    bogie_above: tuple[str, ...]
    pair_gap: dict[str, float]
    bands_hz: dict[str, tuple[float, float]]
    outside_band: dict[str, tuple[str, ...]]

    @property
    def shift(self) -> float:
        """How far the coupled bending mode lies from the free–free beam: ``coupled / beam - 1``.

        Returns
        -------
        float

        Examples
        --------
        >>> from railride import PAPER_VEHICLE
        >>> from railride.results import mode_summary
        >>> round(mode_summary(PAPER_VEHICLE).shift, 4)
        0.0103
        """
        return self.coupled_bending_hz / self.beam_hz - 1.0


def mode_summary(vehicle: Vehicle) -> ModeSummary:
    """The modes of the vehicle, its free–free beam and its coupled bending mode side by side, and the comfort bands.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    ModeSummary

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.

    Examples
    --------
    >>> from railride import PAPER_VEHICLE
    >>> from railride.results import mode_summary
    >>> s = mode_summary(PAPER_VEHICLE)
    >>> round(s.beam_hz, 3), round(s.coupled_bending_hz, 3)
    (8.005, 8.088)
    >>> s.bogie_below, s.bogie_above
    (('bogie bounce, anti-phase', 'bogie bounce, in phase'), ('bogie pitch, in phase', 'bogie pitch, anti-phase'))
    """
    from railride.comfort import DEFAULT_BANDS_HZ

    v = checked_vehicle("vehicle", vehicle)
    found = modes(v)
    by_name = {m.name: m for m in found}
    bending = by_name["carbody bending"]
    bogies = [m for m in found if m.name.startswith("bogie")]
    gap = {}
    for kind in ("bogie bounce", "bogie pitch"):
        a, b = (by_name[f"{kind}, {phase}"].frequency_hz for phase in ("in phase", "anti-phase"))
        gap[kind] = abs(a - b) / (0.5 * (a + b))
    carbody = [m for m in found if m.name.startswith("carbody")]
    bands = {p: (float(lo), float(hi)) for p, (lo, hi) in DEFAULT_BANDS_HZ.items()}
    return ModeSummary(
        names=tuple(m.name for m in found),
        frequency_hz=tuple(m.frequency_hz for m in found),
        damping_ratio=tuple(m.damping_ratio for m in found),
        beam_hz=float(bending_frequency(v)),
        coupled_bending_hz=bending.frequency_hz,
        coupled_bending_damping_ratio=bending.damping_ratio,
        material_damping_ratio=v.bending_damping_ratio,
        bogie_below=tuple(m.name for m in bogies if m.frequency_hz < bending.frequency_hz),
        bogie_above=tuple(m.name for m in bogies if m.frequency_hz >= bending.frequency_hz),
        pair_gap=gap,
        bands_hz=bands,
        outside_band={
            p: tuple(m.name for m in carbody if not lo <= m.frequency_hz <= hi) for p, (lo, hi) in bands.items()
        },
    )


@dataclass(frozen=True)
class DampingRange:
    """How far the comfort index moves when the bending damping ratio spans a range (a comfort sweep's two rows).

    Attributes
    ----------
    span : (float, float)
        The lowest and highest damping ratio (e.g. the published range, :data:`railride.claims.UNKNOWNS`).
    points : tuple of str
        "C", "B1", "B2".
    n_mv_low, n_mv_high : tuple of float
        N_MVZ at each point at the two ends.
    speed_kmh : float
    track : str
    """

    span: tuple[float, float]
    points: tuple[str, ...]
    n_mv_low: tuple[float, ...]
    n_mv_high: tuple[float, ...]
    speed_kmh: float
    track: str

    @property
    def change(self) -> tuple[float, ...]:
        """The relative change of N_MVZ at each point from the low to the high end: ``high / low - 1``.

        Returns
        -------
        tuple of float

        Examples
        --------
        >>> from railride.results.model import DampingRange
        >>> DampingRange((0.01, 0.03), ("C",), (2.0,), (1.5,), 250.0, "low").change
        (-0.25,)
        """
        return tuple(h / lo - 1.0 for lo, h in zip(self.n_mv_low, self.n_mv_high, strict=True))

    @property
    def most_moved(self) -> str:
        """The point whose index moves most over the range (relative).

        Returns
        -------
        str

        Examples
        --------
        >>> from railride.results.model import DampingRange
        >>> DampingRange((0.01, 0.03), ("C", "B1"), (2.0, 1.9), (1.5, 1.8), 250.0, "low").most_moved
        'C'
        """
        return self.points[int(np.argmax(np.abs(self.change)))]


def damping_range(sweep: ComfortSweep, span: tuple[float, float]) -> DampingRange:
    """The rows of a sweep of the bending damping ratio at the two ends of ``span``.

    Parameters
    ----------
    sweep : ComfortSweep
        A :func:`railride.comfort_sweep` of ``bending_damping_ratio`` that holds both ends of ``span``.
    span : (float, float)
        The lowest and highest damping ratio.

    Returns
    -------
    DampingRange

    Raises
    ------
    ValueError
        If the sweep varies another field, or does not hold both ends of ``span``.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.results import damping_range
    >>> sweep = rr.comfort_sweep(rr.PAPER_VEHICLE, "bending_damping_ratio", [0.01, 0.02, 0.03])
    >>> [round(c, 3) for c in damping_range(sweep, (0.01, 0.03)).change]
    [-0.202, -0.09, -0.067]
    """
    from railride.response import POINTS

    if sweep.field != "bending_damping_ratio":
        raise ValueError(f"the sweep must vary bending_damping_ratio, got {sweep.field!r}")
    rows = []
    for end in span:
        hit = np.flatnonzero(np.isclose(sweep.values, end, rtol=1e-12, atol=0.0))
        if hit.size == 0:
            raise ValueError(f"the sweep holds no bending_damping_ratio = {end:g} (it holds {sweep.values.tolist()})")
        rows.append(tuple(float(x) for x in sweep.n_mv[hit[0]]))
    return DampingRange((float(span[0]), float(span[1])), tuple(POINTS), rows[0], rows[1], sweep.speed_kmh, sweep.track)
