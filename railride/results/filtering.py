"""The data of the filtering chapter: Figs. 4–8 (the wheelset planes and the filtering velocities)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from railride._checks import KMH
from railride.geometric import (
    PLANE_MOTIONS,
    FilterFamily,
    filtering_family,
    filtering_velocities,
    plane_inputs,
    wheelset_phases,
)
from railride.paper import FREQUENCIES_HZ, STRAY_PITCH_HZ, is_paper_vehicle, printed_value, resonance_frequencies
from railride.vehicle import PAPER_VEHICLE, Vehicle, checked_vehicle  # noqa: F401 (PAPER_VEHICLE: the doctests)

_MODES = ("bounce", "pitch", "bending")

N_MAX = 15
"""Largest ``n`` of eqs. (28)–(31) in the paper's Figs. 7–8 (section 4: ``n_max = 15``); the claims of the chapter
count the velocities up to it too."""

SIMULATION_SPEEDS_KMH = (20.0, 250.0)
"""The speed range of the paper's simulations [km/h] (the grey band of Figs. 7–8)."""


@dataclass(frozen=True)
class FilteringFrequencies:
    """The carbody frequencies at which the chapter evaluates eqs. (28)–(31), and what they are.

    Attributes
    ----------
    bounce_hz, pitch_hz, bending_hz : float
        The frequencies of Figs. 7–8 and of the claims [Hz] (:func:`~railride.paper.resonance_frequencies`).
    paper : bool
        Whether they are the paper's 1.17, 1.53 and 8 Hz (the vehicle of Table 1); else they are the vehicle's own
        carbody modes.
    beam_bending_hz : float
        The free-free bending frequency of the carbody beam alone (eq. 9, :func:`~railride.bending_frequency`) [Hz]:
        for Table 1 the paper's 8 Hz.
    coupled_bending_hz : float
        The carbody bending mode of the coupled vehicle (eq. 17, :func:`~railride.natural_frequencies`) [Hz]: for
        another vehicle, ``bending_hz``.
    text_pitch_hz : float or None
        The pitch frequency section 4 prints once beside its 1.53 Hz (:data:`~railride.paper.STRAY_PITCH_HZ`), a
        second reading of its sentences for Table 1; ``None`` for another vehicle (only its own pitch mode applies).
    """

    bounce_hz: float
    pitch_hz: float
    bending_hz: float
    paper: bool
    beam_bending_hz: float
    coupled_bending_hz: float
    text_pitch_hz: float | None


def filtering_frequencies(vehicle: Vehicle) -> FilteringFrequencies:
    """The carbody frequencies of Figs. 7–8 and of the chapter's claims for ``vehicle``, with the two bending
    frequencies named apart.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    FilteringFrequencies

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle.
    """
    from railride.beam import bending_frequency
    from railride.modal import natural_frequencies

    vehicle = checked_vehicle("vehicle", vehicle)
    paper = is_paper_vehicle(vehicle)
    f = resonance_frequencies(vehicle)
    coupled = float(natural_frequencies(vehicle)["carbody bending"])
    return FilteringFrequencies(
        f["bounce"],
        f["pitch"],
        f["bending"],
        paper,
        float(bending_frequency(vehicle)),
        coupled,
        STRAY_PITCH_HZ if paper else None,
    )


SKETCH_AMPLITUDE_M, SKETCH_RADIUS_M = 0.22, 0.32  # drawing scale of Fig. 4 only [m]: the irregularity is exaggerated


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
    """

    f_hz: float
    x_m: NDArray[np.float64]
    wheel_x_m: NDArray[np.float64]
    wavelength_m: dict[str, float]
    speed_kmh: dict[str, float]
    rail_m: dict[tuple[str, int], NDArray[np.float64]]
    plane_m: dict[tuple[str, int], NDArray[np.float64]]
    wheel_z_m: dict[tuple[str, int], NDArray[np.float64]]

    @property
    def bounce_only_kmh(self) -> float:
        """The speed of panel (a), eq. (29) with ``n = 1``: the wheelbase is one wavelength, the plane only bounces
        [km/h]."""
        return self.speed_kmh["a"]

    @property
    def pitch_only_kmh(self) -> float:
        """The speed of panel (b), eq. (28) with ``n = 0``: the wheelbase is half a wavelength, the plane only
        pitches [km/h]."""
        return self.speed_kmh["b"]

    def columns(self) -> dict[str, NDArray[np.float64]]:
        """``x_m`` and the rail and plane heights of each panel and instant.

        Returns
        -------
        dict of str to ndarray
            ``x_m``, then ``rail_<panel><instant>_m`` and ``plane_<panel><instant>_m``, all on the grid ``x_m``.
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
    >>> from railride import PAPER_VEHICLE
    >>> from railride.results import fig04_data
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
            rail[panel, instant] = SKETCH_AMPLITUDE_M * np.cos(wt + phase_x)
            z = SKETCH_AMPLITUDE_M * np.cos(wt + phase_w) + SKETCH_RADIUS_M
            wheels[panel, instant] = z
            plane[panel, instant] = z[1] + (x - wheel_x[1]) * (z[0] - z[1]) / (wheel_x[0] - wheel_x[1])
    return BogiePlaneData(float(f), x, wheel_x, wavelength, speeds, rail, plane, wheels)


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
    >>> from railride import PAPER_VEHICLE
    >>> from railride.results import fig05_data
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
    >>> from railride import PAPER_VEHICLE
    >>> from railride.results import fig06_data
    >>> fig06_data(PAPER_VEHICLE).patterns
    {'symmetrical': (1, -1, -1, 1), 'antisymmetrical': (1, -1, 1, -1)}
    """
    return _plane_sketch_data(vehicle, "pitch")


@dataclass(frozen=True)
class FilteringVelocity:
    """One filtering velocity: its speed, the equation and ``n`` that give it, and the frequency it is at.

    Attributes
    ----------
    speed_kmh : float
        The velocity [km/h].
    equation : int
        The paper's equation, 28 to 31.
    n : int
        Its ``n``.
    frequency : str
        ``"bounce"``, ``"pitch"`` or ``"bending"``: the carbody frequency it is at.
    """

    speed_kmh: float
    equation: int
    n: int
    frequency: str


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
    source : {"paper", "modes", "given"}
        What ``freq`` holds: the paper's frequencies (1.17, 1.53 and 8 Hz, those of Table 1; its 8 Hz is the
        free-free bending frequency of the carbody beam, eq. 9), the vehicle's own carbody modes (the bending one the
        coupled bending mode), or frequencies given by the caller.
    """

    equations: tuple[int, int]
    freq: dict[str, float]
    families: dict[tuple[str, int], FilterFamily]
    bounds: dict[int, tuple[tuple[float, str], ...]]
    source: str = "paper"

    def family(self, frequency: str, equation: int) -> FilterFamily:
        """The velocities of ``equation`` at the carbody frequency named ``frequency``.

        Parameters
        ----------
        frequency : {"bounce", "pitch", "bending"}
        equation : int
            One of :attr:`equations`.

        Returns
        -------
        FilterFamily

        Raises
        ------
        ValueError
            For a frequency or an equation the data does not hold.
        """
        if (frequency, equation) not in self.families:
            raise ValueError(
                f"no family for frequency {frequency!r} and equation {equation!r}: "
                f"the frequencies are {sorted(self.freq)}, the equations {list(self.equations)}"
            )
        return self.families[frequency, equation]

    def velocities(self, frequency: str | None = None) -> tuple[FilteringVelocity, ...]:
        """Every velocity of the figure, or those at one frequency, fastest first.

        Parameters
        ----------
        frequency : {"bounce", "pitch", "bending"}, optional
            Only the velocities at this frequency.

        Returns
        -------
        tuple of FilteringVelocity

        Raises
        ------
        ValueError
            For a frequency the data does not hold.
        """
        if frequency is not None and frequency not in self.freq:
            raise ValueError(f"frequency must be one of {sorted(self.freq)}, got {frequency!r}")
        out = [
            FilteringVelocity(float(v), eq, int(n), name)
            for (name, eq), fam in self.families.items()
            if frequency in (None, name)
            for n, v in zip(fam.n, fam.speed_kmh, strict=True)
        ]
        return tuple(sorted(out, key=lambda x: -x.speed_kmh))

    def columns(self) -> dict[str, NDArray]:
        """One row per velocity: ``equation``, ``frequency`` (name), ``f_hz``, ``n``, ``speed_kmh``.

        Returns
        -------
        dict of str to ndarray
            Five equal-length columns.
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
    paper = is_paper_vehicle(vehicle)
    own = resonance_frequencies(vehicle)  # the paper's for Table 1, else the vehicle's carbody modes
    freq = dict(own if freq is None else freq)
    if set(freq) != set(_MODES):
        raise ValueError(f"freq must name the frequencies {sorted(_MODES)}, got {sorted(freq)}")
    families = {}
    for name, f in freq.items():
        for fam in filtering_velocities(vehicle, f, n_max):
            if fam.equation in equations:
                families[name, fam.equation] = fam
    bounds: dict[int, tuple[tuple[float, str], ...]] = {eq: () for eq in equations}
    if paper:  # the text's bounds are claims about Table 1 only
        bounds = {eq: tuple((printed_value(i), name) for i, name in bound_ids[eq]) for eq in equations}
    source = "paper" if freq == FREQUENCIES_HZ else "modes" if freq == own else "given"
    return FilteringVelocityData(tuple(equations), freq, families, bounds, source)


def fig07_data(vehicle: Vehicle, freq: dict[str, float] | None = None, n_max: int = N_MAX) -> FilteringVelocityData:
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
    >>> from railride import PAPER_VEHICLE
    >>> from railride.results import fig07_data
    >>> d = fig07_data(PAPER_VEHICLE)
    >>> round(float(d.families["bending", 28].speed_kmh[0]), 2)  # 4 a_b f at 8 Hz
    147.46
    """
    ids = (("v-bogie-rigid-max", "pitch"), ("v-bogie-bending-second", "bending"))
    return _velocity_data(vehicle, (28, 29), {28: ids, 29: ids}, freq, n_max)


def fig08_data(vehicle: Vehicle, freq: dict[str, float] | None = None, n_max: int = N_MAX) -> FilteringVelocityData:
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
    >>> from railride import PAPER_VEHICLE
    >>> from railride.results import fig08_data
    >>> d = fig08_data(PAPER_VEHICLE)
    >>> [(value, name) for value, name in d.bounds[31]]
    [(40.0, 'bounce'), (50.0, 'pitch'), (274.0, 'bending')]
    """
    names = ("bounce", "pitch", "bending")
    ids = {eq: tuple((f"v-eq{eq}-{name}", name) for name in names) for eq in (30, 31)}
    return _velocity_data(vehicle, (30, 31), ids, freq, n_max)
