"""Vehicle parameters (paper Table 1) as a validated, frozen dataclass.

All fields are SI. The paper's table states the suspension per *bogie*
(secondary: ``2 c_zc``, ``2 k_zc``, ``2 c_xc``, ``2 k_xc``) and per *wheelset*
(primary: ``2 c_zb``, ``2 k_zb``); the factor 2 counts the two sides of the
vehicle. The fields below hold exactly those per-bogie / per-wheelset totals,
so the numbers of Table 1 are entered unchanged.

==================================  =========  ======================
field                               symbol     Table 1 value
==================================  =========  ======================
``carbody_mass``                    m_c        34.0e3 kg
``carbody_length``                  L_c        26 m
``carbody_inertia``                 J_c        1.96e6 kg m^2
``bending_stiffness``               EI         3.02e9 N m^2
``bending_damping_ratio``           zeta_c     not in the paper (0.02)
``bogie_mass``                      m_b        3.20e3 kg
``bogie_inertia``                   J_b        2.05e3 kg m^2
``carbody_wheelbase``               2 a_c      19.0 m
``bogie_wheelbase``                 2 a_b      2.56 m
``h_carbody``                       h_c        1.30 m
``h_bogie``                         h_b        0.20 m
``secondary_vertical_stiffness``    2 k_zc     1.2e6 N/m
``secondary_vertical_damping``      2 c_zc     34.3e3 N s/m
``secondary_longitudinal_stiffness`` 2 k_xc    4.00e6 N/m
``secondary_longitudinal_damping``  2 c_xc     50.0e3 N s/m
``primary_vertical_stiffness``      2 k_zb     2.2e6 N/m
``primary_vertical_damping``        2 c_zb     26.1e3 N s/m
==================================  =========  ======================

The carbody structural damping is absent from the paper (``mu`` in its eq. 4
has no value). It enters here as the modal damping ratio of the first bending
mode, ``zeta_c = c_mc / (2 m_mc omega_c)``; for the Kelvin–Voigt beam of eq. 4
this is ``zeta_c = mu * omega_c / (2 E)``. The preset uses 2 %, the middle of
the 1–3 % range measured on passenger carbodies (see the book's model chapter
for the sources and for how much the results depend on it).

Accepted values
---------------
Every field has a physical range, written down once in :data:`PARAMETER_RANGES`
with the reasoning for each bound (:func:`parameter_ranges_columns` gives it as a
table for the book); :data:`RELATIONS` lists the checks between fields
(wheelsets on the carbody, bogies apart, radius of gyration, bending
frequency). A value outside them is refused with a ``ValueError`` naming the
field, the value and the range; a value that is not a real number with a
``TypeError``. Vehicle files (:func:`vehicle_from_file`) are limited to
:data:`MAX_FILE_BYTES`, must be regular files, and every error names the file
and the key.
"""

from __future__ import annotations

import dataclasses
import json
import math
import numbers
import os
import tomllib
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

from railride import _checks
from railride._checks import MESSAGE_LIMIT, short, show
from railride.beam import bending_frequency, bending_stiffness_for

PUBLISHED_BENDING_DAMPING = (0.01, 0.03)
"""The bending damping ratio measured on the first bending modes of passenger carbodies (Carlbom 2000): the range of
what the paper leaves open (:data:`railride.paper.UNKNOWNS`); Table 1's vehicle takes its middle."""


PARAMETER_RANGES: dict[str, tuple[float, float, str, str]] = {
    # field: (lowest accepted, highest accepted, SI unit, reason and source)
    "carbody_mass": (
        5e3,
        2e5,
        "kg",
        "empty tram module ~10 t to loaded double-deck coach ~90 t, a factor 2 beyond (Table 1: 34 t)",
    ),
    "carbody_length": (5.0, 50.0, "m", "tram modules from ~6 m to coaches of 26–28 m, generous (Table 1: 26 m)"),
    "carbody_inertia": (
        1e3,
        2e8,
        "kg m^2",
        "m_c r^2 with radius of gyration r from 0.1 to 0.5 L_c over the mass and length ranges",
    ),
    "bending_stiffness": (
        1e7,
        1e12,
        "N m^2",
        "about 2.5 decades either side of Table 1 (3.02e9); f_c is checked as well",
    ),
    "bending_damping_ratio": (
        0.0,
        0.2,
        "-",
        f"measured carbody structural damping is {100 * PUBLISHED_BENDING_DAMPING[0]:g}–"
        f"{100 * PUBLISHED_BENDING_DAMPING[1]:g} %, "
        "damped floors reach ~8 %; 0.2 generous",
    ),
    "bogie_mass": (5e2, 2e4, "kg", "light tram bogie ~1.5 t to motor bogie ~15 t (Table 1: 3.2 t)"),
    "bogie_inertia": (1e2, 5e4, "kg m^2", "about 1.5 decades either side of Table 1 (2.05e3 kg m^2)"),
    "carbody_wheelbase": (
        2.0,
        45.0,
        "m",
        "bogie-centre distance of short tram modules to long coaches (Table 1: 19 m)",
    ),
    "bogie_wheelbase": (1.0, 4.5, "m", "passenger bogies 1.8–3 m, generous (Table 1: 2.56 m)"),
    "h_carbody": (0.0, 3.0, "m", "a lever arm within the carbody height (below the ~4.3 m loading gauge)"),
    "h_bogie": (0.0, 1.0, "m", "a lever arm within the bogie frame, below a wheel diameter"),
    "secondary_vertical_stiffness": (
        1e4,
        1e8,
        "N/m",
        "per bogie; two decades either side of Table 1 (1.2e6), > 0 to carry the body",
    ),
    "secondary_vertical_damping": (0.0, 5e6, "N s/m", "per bogie; up to ~150 times Table 1 (34.3e3)"),
    "secondary_longitudinal_stiffness": (0.0, 1e8, "N/m", "per bogie; up to 25 times Table 1 (4e6); 0: no link"),
    "secondary_longitudinal_damping": (0.0, 5e6, "N s/m", "per bogie; up to 100 times Table 1 (50e3)"),
    "primary_vertical_stiffness": (1e5, 1e9, "N/m", "per wheelset; ~1.3 decades below to 2.7 above Table 1 (2.2e6)"),
    "primary_vertical_damping": (0.0, 5e6, "N s/m", "per wheelset; up to ~200 times Table 1 (26.1e3)"),
}
"""Physical range of every :class:`Vehicle` field: ``(lo, hi, unit, reason)``, both bounds accepted.

Rail passenger vehicles, generous but finite: each bound is a factor of two or
more beyond the vehicles it is meant to cover, so that a student varying Table 1
is never refused while a typo (a stiffness of 1e24, a carbody of 1e200 m) always
is. Beyond the single fields, :class:`Vehicle` checks the geometry (wheelsets on
the carbody, bogies apart), the carbody radius of gyration and the first
bending frequency :data:`BENDING_FREQUENCY_RANGE_HZ`; see :data:`RELATIONS`.
"""

BENDING_FREQUENCY_RANGE_HZ = (1.0, 200.0)
"""Accepted first free–free bending frequency (eq. 9) [Hz]: below 1 Hz the carbody would bend below its own
suspension modes (not a carbody any more); above 200 Hz, ten times the top of the comfort band, it is rigid."""

BENDING_FREQUENCY_KEY = "bending_frequency_hz"
"""The vehicle-file key that sets the carbody's free-free bending frequency [Hz] in place of ``bending_stiffness``:
the stiffness is then that of eq. (9) for this carbody's mass, length (:meth:`Vehicle.with_bending_frequency`)."""


RADIUS_OF_GYRATION_RANGE = (0.1, 0.5)
"""Accepted carbody radius of gyration ``sqrt(J_c / m_c)`` as a fraction of ``L_c``: 0.5 is the upper limit
of any body whose mass lies within its length (all of it at the two ends), a uniform bar has 0.289 (Table 1:
0.292); 0.1 would put nearly all the mass at the centre."""

RELATIONS = (
    ("wheelsets on the carbody", "a_c + a_b < L_c / 2 (2 a_c + 2 a_b < L_c): every wheelset under the carbody"),
    ("bogies apart", "a_b < a_c (2 a_b < 2 a_c): the two bogies do not overlap"),
    ("radius of gyration", "0.1 L_c <= sqrt(J_c / m_c) <= 0.5 L_c"),
    ("bending frequency", "1 Hz <= f_c <= 200 Hz (eq. 9)"),
)
"""The checks :class:`Vehicle` makes between fields, after each field is within :data:`PARAMETER_RANGES`."""

MAX_FILE_BYTES = 1_000_000
"""Largest vehicle file read (1 MB): a file of 17 overrides is a few hundred bytes."""


def parameter_ranges_columns() -> dict[str, list[str]]:
    """:data:`PARAMETER_RANGES` as table columns (field, Table 1 value, lowest, highest, unit, reason) for the book.

    Returns
    -------
    dict of str to list of str
        One column per heading, one row per field, numbers formatted with ``:g``.

    Examples
    --------
    >>> from railride import parameter_ranges_columns
    >>> cols = parameter_ranges_columns()
    >>> cols["field"][0], cols["lowest"][0], cols["highest"][0], cols["unit"][0]
    ('carbody_mass', '5000', '200000', 'kg')
    """
    paper = PAPER_VEHICLE.as_dict()
    cols: dict[str, list[str]] = {k: [] for k in ("field", "Table 1", "lowest", "highest", "unit", "reason")}
    for name, (lo, hi, unit, reason) in PARAMETER_RANGES.items():
        for key, value in zip(cols, (name, f"{paper[name]:g}", f"{lo:g}", f"{hi:g}", unit, reason), strict=True):
            cols[key].append(value)
    return cols


def wheelset_offsets(a_c: float, a_b: float) -> tuple[float, float, float, float]:
    """Positions ``±a_c ± a_b`` of wheelsets 1–4 (front to rear) ahead of the carbody centre [m] (eq. 1)."""
    return (a_c + a_b, a_c - a_b, -a_c + a_b, -a_c - a_b)


def _field_value(name: str, value: object) -> float:
    """One field as a float within its range, or ``TypeError`` / ``ValueError`` naming it, the value and the range."""
    if name == BENDING_FREQUENCY_KEY:
        lo, hi, unit, reason = (*BENDING_FREQUENCY_RANGE_HZ, "Hz", "the carbody's first free-free bending mode")
    else:
        lo, hi, unit, reason = PARAMETER_RANGES[name]
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number in {unit}, got {type(value).__name__} {show(value)}")
    try:
        x = float(value)
    except OverflowError:
        raise ValueError(f"{name} = {show(value, 30)} is too large: accepted range {lo:g}–{hi:g} {unit}") from None
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite, got {show(value)}")
    if lo == 0 and x < 0:
        raise ValueError(f"{name} must be >= 0, got {x!r} (accepted range 0–{hi:g} {unit})")
    if lo > 0 and x <= 0:
        raise ValueError(f"{name} must be > 0, got {x!r} (accepted range {lo:g}–{hi:g} {unit})")
    if x < lo:
        raise ValueError(f"{name} = {x:.6g} {unit} is below the smallest accepted value, {lo:g} {unit} ({reason})")
    if x > hi:
        raise ValueError(f"{name} = {x:.6g} {unit} is above the largest accepted value, {hi:g} {unit} ({reason})")
    return x


@dataclass(frozen=True)
class Vehicle:
    """Parameters of the rigid–flexible vertical vehicle model (paper Table 1).

    Every value is in SI units; each field's symbol in the paper is given below.
    Construction validates every field and raises ``TypeError`` (not a real
    number) or ``ValueError`` (outside :data:`PARAMETER_RANGES`, or breaking
    one of :data:`RELATIONS`) naming the field, the value and the rule.
    Derive variants with :meth:`replace` or :meth:`with_bending_frequency`. The secondary and primary suspension
    values are the totals per bogie and per wheelset (both sides of the
    vehicle), as Table 1 states them.

    Attributes
    ----------
    carbody_mass : float
        ``m_c`` [kg].
    carbody_length : float
        ``L_c`` [m].
    carbody_inertia : float
        Pitch moment of inertia ``J_c`` [kg m²].
    bending_stiffness : float
        Flexural rigidity ``EI`` of the carbody beam [N m²].
    bending_damping_ratio : float
        Modal damping ratio ``zeta_c`` of the first bending mode, ``0 <= zeta_c <= 0.2``
        (not in the paper, which gives the carbody no structural damping; Table 1's vehicle takes the middle of
        the range measured on passenger carbodies).
    bogie_mass : float
        ``m_b`` [kg].
    bogie_inertia : float
        Bogie pitch moment of inertia ``J_b`` [kg m²].
    carbody_wheelbase : float
        Distance between the bogie pivots ``2 a_c`` [m]; ``2 a_c + 2 a_b < L_c``.
    bogie_wheelbase : float
        Distance between the wheelsets of a bogie ``2 a_b`` [m], shorter than ``2 a_c``.
    h_carbody : float
        Distance ``h_c`` of the secondary suspension plane from the carbody's neutral fibre [m].
    h_bogie : float
        Distance ``h_b`` of the secondary suspension plane from the bogie's centre of gravity [m].
    secondary_vertical_stiffness : float
        ``2 k_zc`` [N/m] per bogie.
    secondary_vertical_damping : float
        ``2 c_zc`` [N s/m] per bogie.
    secondary_longitudinal_stiffness : float
        ``2 k_xc`` [N/m] per bogie.
    secondary_longitudinal_damping : float
        ``2 c_xc`` [N s/m] per bogie.
    primary_vertical_stiffness : float
        ``2 k_zb`` [N/m] per wheelset.
    primary_vertical_damping : float
        ``2 c_zb`` [N s/m] per wheelset.

    Raises
    ------
    TypeError
        If a value is not a real number (a bool, a string, None, complex).
    ValueError
        If a value is not finite or outside its :data:`PARAMETER_RANGES` (the
        message names the field, the value and the range, with the reason), or
        if the fields break one of :data:`RELATIONS`: wheelsets beyond the
        carbody ends, overlapping bogies, a radius of gyration outside
        0.1–0.5 L_c, a first bending frequency outside 1–200 Hz.

    Examples
    --------
    >>> import railride as rr
    >>> rr.PAPER_VEHICLE.carbody_mass, rr.PAPER_VEHICLE.a_c
    (34000.0, 9.5)
    >>> rr.PAPER_VEHICLE.replace(bogie_wheelbase=4.0, carbody_wheelbase=3.5)
    Traceback (most recent call last):
    ...
    ValueError: bogie_wheelbase (2 a_b) must be shorter than carbody_wheelbase (2 a_c), ...
    >>> rr.PAPER_VEHICLE.replace(carbody_length=1e200)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: carbody_length = 1e+200 m is above the largest accepted value, 50 m (...)
    """

    carbody_mass: float
    carbody_length: float
    carbody_inertia: float
    bending_stiffness: float
    bending_damping_ratio: float
    bogie_mass: float
    bogie_inertia: float
    carbody_wheelbase: float
    bogie_wheelbase: float
    h_carbody: float
    h_bogie: float
    secondary_vertical_stiffness: float
    secondary_vertical_damping: float
    secondary_longitudinal_stiffness: float
    secondary_longitudinal_damping: float
    primary_vertical_stiffness: float
    primary_vertical_damping: float

    def __post_init__(self) -> None:
        for f in fields(self):
            object.__setattr__(self, f.name, _field_value(f.name, getattr(self, f.name)))
        if self.bogie_wheelbase >= self.carbody_wheelbase:
            raise ValueError(
                "bogie_wheelbase (2 a_b) must be shorter than carbody_wheelbase (2 a_c), "
                f"or the two bogies overlap: {self.bogie_wheelbase!r} m >= {self.carbody_wheelbase!r} m"
            )
        if self.carbody_wheelbase + self.bogie_wheelbase >= self.carbody_length:
            raise ValueError(
                "carbody_wheelbase + bogie_wheelbase (2 a_c + 2 a_b = "
                f"{self.carbody_wheelbase + self.bogie_wheelbase:.6g} m) must be shorter than carbody_length "
                f"(L_c = {self.carbody_length:.6g} m): the outer wheelsets would lie beyond the carbody ends"
            )
        r = math.sqrt(self.carbody_inertia / self.carbody_mass) / self.carbody_length
        lo, hi = RADIUS_OF_GYRATION_RANGE
        if not lo <= r <= hi:
            raise ValueError(
                f"carbody_inertia = {self.carbody_inertia:.6g} kg m^2 gives a radius of gyration "
                f"sqrt(J_c / m_c) = {r:.3g} L_c, outside {lo:g}–{hi:g} L_c (0.5: all the mass at the two ends; "
                "a uniform bar: 0.289)"
            )
        f_c = bending_frequency(self)
        lo, hi = BENDING_FREQUENCY_RANGE_HZ
        if not lo <= f_c <= hi:
            raise ValueError(
                f"bending_stiffness = {self.bending_stiffness:.6g} N m^2 puts the first bending frequency (eq. 9) at "
                f"{f_c:.4g} Hz, outside the accepted {lo:g}–{hi:g} Hz (a carbody bends above its suspension "
                "modes; above 200 Hz it is rigid for this model)"
            )

    # -- derived geometry -------------------------------------------------
    @property
    def a_c(self) -> float:
        """Half the carbody wheelbase, a_c [m].

        Examples
        --------
        >>> import railride as rr
        >>> rr.PAPER_VEHICLE.a_c
        9.5
        """
        return self.carbody_wheelbase / 2

    @property
    def a_b(self) -> float:
        """Half the bogie wheelbase, a_b [m].

        Examples
        --------
        >>> import railride as rr
        >>> rr.PAPER_VEHICLE.a_b
        1.28
        """
        return self.bogie_wheelbase / 2

    @property
    def mass_per_length(self) -> float:
        """Beam mass per unit length, rho_c = m_c / L_c [kg/m].

        Examples
        --------
        >>> import railride as rr
        >>> round(rr.PAPER_VEHICLE.mass_per_length, 1)
        1307.7
        """
        return self.carbody_mass / self.carbody_length

    @property
    def support_positions(self) -> tuple[float, float]:
        """Carbody support points l_1, l_2 = L_c/2 ± a_c [m], measured from the rear end.

        Examples
        --------
        >>> import railride as rr
        >>> rr.PAPER_VEHICLE.support_positions  # front bogie (1), rear bogie (2)
        (22.5, 3.5)
        """
        half = self.carbody_length / 2
        return (half + self.a_c, half - self.a_c)

    @property
    def wheelset_offsets(self) -> tuple[float, float, float, float]:
        """Longitudinal positions of wheelsets 1–4 ahead of the carbody centre [m] (eq. 1).

        ``a_c + a_b, a_c − a_b, −a_c + a_b, −a_c − a_b``, front to rear.

        Examples
        --------
        >>> import railride as rr
        >>> rr.PAPER_VEHICLE.wheelset_offsets
        (10.78, 8.22, -8.22, -10.78)
        """
        return wheelset_offsets(self.a_c, self.a_b)

    # -- variants ----------------------------------------------------------
    def replace(self, **changes: float) -> Vehicle:
        """Return a copy with some fields changed (validated like the original).

        Unknown names are refused (``ValueError``), listed compactly: at most
        four, then "and N more".

        Parameters
        ----------
        **changes : float
            New values by field name (SI units).

        Returns
        -------
        Vehicle
            A new vehicle; this one is unchanged.

        Raises
        ------
        TypeError
            If a new value is not a real number.
        ValueError
            If a name is not a field, or a new value breaks a rule of :class:`Vehicle`.

        Examples
        --------
        >>> import railride as rr
        >>> rr.PAPER_VEHICLE.replace(carbody_mass=40e3).carbody_mass
        40000.0
        >>> rr.PAPER_VEHICLE.replace(mass=1.0)
        Traceback (most recent call last):
        ...
        ValueError: unknown vehicle parameter(s): mass
        """
        unknown = sorted(set(changes) - {f.name for f in fields(self)})
        if unknown:
            raise ValueError(f"unknown vehicle parameter(s): {_name_list(unknown)}")
        return dataclasses.replace(self, **changes)

    def with_bending_frequency(self, f_hz: float) -> Vehicle:
        """Return a copy whose free–free bending frequency is ``f_hz`` (EI from eq. 9).

        Only ``bending_stiffness`` changes (see :func:`railride.bending_stiffness_for`).

        Parameters
        ----------
        f_hz : float
            Free–free bending frequency of the carbody beam [Hz], > 0.

        Returns
        -------
        Vehicle

        Raises
        ------
        ValueError
            If ``f_hz`` is not a single finite number > 0.

        Examples
        --------
        >>> import railride as rr
        >>> round(rr.bending_frequency(rr.PAPER_VEHICLE.with_bending_frequency(12.0)), 6)
        12.0
        """
        return self.replace(bending_stiffness=bending_stiffness_for(self, f_hz))

    def as_dict(self) -> dict[str, float]:
        """Field name to value, for JSON output and override files.

        Returns
        -------
        dict of str to float
            Every field, in declaration order.

        Examples
        --------
        >>> import railride as rr
        >>> d = rr.PAPER_VEHICLE.as_dict()
        >>> len(d), d["bogie_mass"]
        (17, 3200.0)
        """
        return dataclasses.asdict(self)


PAPER_VEHICLE = Vehicle(
    carbody_mass=34.0e3,
    carbody_length=26.0,
    carbody_inertia=1.96e6,
    bending_stiffness=3.02e9,
    bending_damping_ratio=0.02,
    bogie_mass=3.20e3,
    bogie_inertia=2.05e3,
    carbody_wheelbase=19.0,
    bogie_wheelbase=2.56,
    h_carbody=1.30,
    h_bogie=0.20,
    secondary_vertical_stiffness=1.2e6,
    secondary_vertical_damping=34.3e3,
    secondary_longitudinal_stiffness=4.00e6,
    secondary_longitudinal_damping=50.0e3,
    primary_vertical_stiffness=2.2e6,
    primary_vertical_damping=26.1e3,
)
"""The vehicle of the paper's Table 1, with the bending damping ratio the paper does not give chosen here."""


def _name_list(names: list[str], limit: int = 4) -> str:
    """``'a', 'b', 'c', 'd' and 7 more``: at most ``limit`` names, each cut to 40 characters."""
    shown = ", ".join(short(n, 40) for n in names[:limit])
    return shown if len(names) <= limit else f"{shown} and {len(names) - limit} more"


def _read_limited(path: Path) -> bytes:
    """The bytes of a regular file of at most :data:`MAX_FILE_BYTES`, checked before reading (``ValueError``)."""
    return _checks.read_limited(path, MAX_FILE_BYTES, "vehicle file")


class _DuplicateKey(Exception):
    """A JSON object names a key twice (the TOML parser refuses this itself)."""


def _unique_keys(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    """``object_pairs_hook`` of :func:`json.loads`: the object as a dict, refusing a key given twice."""
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise _DuplicateKey(key)
        out[key] = value
    return out


def load_overrides(path: str | Path) -> dict[str, Any]:
    """Read a JSON or TOML file of parameter overrides into a dict.

    The file must be a regular file (not a directory, device or FIFO) of at
    most :data:`MAX_FILE_BYTES`, checked before it is read; UTF-8 text; valid
    JSON or TOML, holding one table of names and values. The names and values
    are not checked here; :func:`vehicle_from_file` applies them.

    Parameters
    ----------
    path : str or Path
        A ``.json`` or ``.toml`` file (UTF-8) holding one table of ``name = value`` pairs.

    Returns
    -------
    dict
        The table as read.

    Raises
    ------
    TypeError
        If ``path`` is not a string or a path.
    ValueError
        Naming the file and the problem (missing, unreadable, too large, not a
        regular file, not UTF-8, not valid, a key given twice, nested too deeply,
        a number too long, not a table) and, for a read failure, the system's
        reason; no message is longer than :data:`railride._checks.MESSAGE_LIMIT` characters.
    """
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"vehicle file must be a path (str or Path), got {type(path).__name__}")
    path = Path(path)
    where = short(str(path), 100)
    suffix = path.suffix.lower()
    if suffix not in (".json", ".toml"):
        raise ValueError(f"vehicle file {where} must end in .json or .toml")
    raw = _read_limited(path)
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ValueError(f"vehicle file {where} is not UTF-8 text (byte {exc.start})") from None
    try:
        data = json.loads(text, object_pairs_hook=_unique_keys) if suffix == ".json" else tomllib.loads(text)
    except _DuplicateKey as exc:
        raise ValueError(
            short(f"vehicle file {where}: key {exc.args[0]!r} is given twice (only one value can hold)", MESSAGE_LIMIT)
        ) from None
    except RecursionError:
        raise ValueError(f"vehicle file {where} is nested too deeply to be a table of parameters") from None
    except (ValueError, tomllib.TOMLDecodeError) as exc:  # JSONDecodeError, TOMLDecodeError, too many digits
        if "integer string conversion" in str(exc):
            raise ValueError(f"vehicle file {where} holds an integer of more than 4300 digits") from None
        raise ValueError(
            short(f"vehicle file {where} is not valid {suffix[1:].upper()}: {exc}", MESSAGE_LIMIT)
        ) from None
    if not isinstance(data, dict):
        raise ValueError(f"vehicle file {where} must hold a table of parameter names and values")
    return data


def vehicle_from_file(path: str | Path, base: Vehicle = PAPER_VEHICLE) -> Vehicle:
    """The vehicle of a JSON/TOML file: ``base`` (Table 1) with the file's overrides applied.

    Every error is a ``ValueError`` that names the file, and the key where
    there is one: an unknown key (with the closest accepted one and the list of
    accepted keys), values that are not real numbers, values outside
    :data:`PARAMETER_RANGES`, impossible geometry. Besides the fields of
    :class:`Vehicle`, the key ``bending_frequency_hz`` sets the free-free bending
    frequency in place of ``bending_stiffness`` (:data:`BENDING_FREQUENCY_KEY`).
    This is what ``python -m railride ... --vehicle FILE`` reads.

    Parameters
    ----------
    path : str or Path
        A ``.json`` or ``.toml`` file of field names and SI values.
    base : Vehicle
        The vehicle the overrides apply to.

    Returns
    -------
    Vehicle

    Raises
    ------
    ValueError
        If the file is refused by :func:`load_overrides`, or a name is unknown or
        a value breaks a rule of :class:`Vehicle` (the message names the file and the key).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from railride import vehicle_from_file
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     path = pathlib.Path(tmp, "stiffer.json")
    ...     _ = path.write_text('{"primary_vertical_stiffness": 3.0e6}', encoding="utf-8")
    ...     vehicle_from_file(path).primary_vertical_stiffness
    3000000.0
    """
    overrides: dict[str, Any] = dict(load_overrides(path))
    where = short(str(path), 100)
    known = [f.name for f in fields(Vehicle)]
    accepted = [*known, BENDING_FREQUENCY_KEY]
    unknown = sorted(k for k in overrides if k not in accepted)
    if unknown:
        more = f" (and {len(unknown) - 1} more unknown)" if len(unknown) > 1 else ""
        raise ValueError(short(f"vehicle file {where}: {_unknown_key(unknown[0], accepted)}{more}", MESSAGE_LIMIT))
    f_hz = overrides.pop(BENDING_FREQUENCY_KEY, None)
    if f_hz is not None and "bending_stiffness" in overrides:
        raise ValueError(
            f"vehicle file {where}: give {BENDING_FREQUENCY_KEY!r} or 'bending_stiffness', not both "
            "(the frequency sets the stiffness, eq. 9)"
        )
    for key, value in [*overrides.items(), *([(BENDING_FREQUENCY_KEY, f_hz)] if f_hz is not None else [])]:
        try:
            _field_value(key, value)
        except (ValueError, TypeError) as exc:
            raise ValueError(short(f"vehicle file {where}: key {key!r}: {exc}", MESSAGE_LIMIT)) from None
    try:
        vehicle = base.replace(**overrides)
        return vehicle if f_hz is None else vehicle.with_bending_frequency(float(f_hz))
    except (ValueError, TypeError) as exc:
        raise ValueError(short(f"vehicle file {where}: {exc}", MESSAGE_LIMIT)) from None


def _braces(names: list[str]) -> str:
    """Names in brace notation: ``["up_a", "up_b", "side_a", "side_b"]`` -> ``{up,side}_{a,b}``."""
    if len(names) == 1:
        return names[0]
    heads = list(dict.fromkeys(n.partition("_")[0] for n in names))
    tails = list(dict.fromkeys(n.partition("_")[2] for n in names))
    if all("_" in n for n in names) and sorted(names) == sorted(f"{h}_{t}" for h in heads for t in tails):
        return f"{_braces(heads)}_{_braces(tails)}"
    return "{" + ",".join(names) + "}"


def _unknown_key(key: str, accepted: list[str]) -> str:
    """``unknown key 'x' (did you mean 'y'?); the accepted keys: ...``."""
    import difflib

    close = difflib.get_close_matches(key, accepted, n=1, cutoff=0.6)
    hint = f" (did you mean {close[0]!r}?)" if close else ""
    groups: dict[str, list[str]] = {}
    for name in accepted:
        first, _, rest = name.partition("_")
        groups.setdefault(first, []).append(rest)
    listed = ", ".join(f"{first}_{_braces(rest)}" for first, rest in groups.items())
    return f"unknown key {short(key, 30)!r}{hint}; accepted: {listed}"


def checked_vehicle(name: str, value: object, hint: str = "") -> Vehicle:
    """``value`` if it is a :class:`Vehicle`, else ``TypeError`` naming the argument ``name``.

    Parameters
    ----------
    name : str
        The argument's name, for the message.
    value : object
        What the caller passed.
    hint : str
        What to pass instead (default: how to make a vehicle).

    Returns
    -------
    Vehicle
        ``value`` itself.

    Raises
    ------
    TypeError
        If ``value`` is not a :class:`Vehicle`.
    """
    if not isinstance(value, Vehicle):
        extra = f"; {hint}" if hint else " (railride.PAPER_VEHICLE, or one made with Vehicle(...) or .replace(...))"
        raise TypeError(f"{name} must be a Vehicle, got {type(value).__name__} {show(value, 40)}{extra}")
    return value
