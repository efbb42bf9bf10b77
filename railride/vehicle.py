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
"""

from __future__ import annotations

import dataclasses
import json
import math
import numbers
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

from railride.beam import bending_stiffness_for

__all__ = ["Vehicle", "PAPER_VEHICLE", "load_overrides", "vehicle_from_file"]

# Fields that may be zero (dampers, distances of the suspension plane).
_NON_NEGATIVE = {
    "bending_damping_ratio",
    "h_carbody",
    "h_bogie",
    "secondary_vertical_damping",
    "secondary_longitudinal_damping",
    "secondary_longitudinal_stiffness",
    "primary_vertical_damping",
}


def wheelset_offsets(a_c: float, a_b: float) -> tuple[float, float, float, float]:
    """Positions ``±a_c ± a_b`` of wheelsets 1–4 (front to rear) ahead of the carbody centre [m] (eq. 1)."""
    return (a_c + a_b, a_c - a_b, -a_c + a_b, -a_c - a_b)


@dataclass(frozen=True)
class Vehicle:
    """Parameters of the rigid–flexible vertical vehicle model (paper Table 1).

    Every value is in SI units; see the module docstring for the symbols.
    Construction validates every field and raises ``ValueError`` naming the
    field and the rule it breaks. Derive variants with :meth:`replace` or
    :meth:`with_bending_frequency`. The secondary and primary suspension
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
        Modal damping ratio ``zeta_c`` of the first bending mode, ``0 <= zeta_c < 1``
        (not in the paper; see the module docstring).
    bogie_mass : float
        ``m_b`` [kg].
    bogie_inertia : float
        Bogie pitch moment of inertia ``J_b`` [kg m²].
    carbody_wheelbase : float
        Distance between the bogie pivots ``2 a_c`` [m], shorter than ``L_c``.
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
    ValueError
        If a value is not a real number (a bool is refused) or not finite; if a
        value is not > 0 (the dampers, ``bending_damping_ratio``, ``h_carbody``,
        ``h_bogie`` and ``secondary_longitudinal_stiffness`` may be 0, not
        negative); if ``bending_damping_ratio >= 1``; if
        ``carbody_wheelbase >= carbody_length`` or ``bogie_wheelbase >= carbody_wheelbase``.

    Examples
    --------
    >>> import railride as rr
    >>> rr.PAPER_VEHICLE.carbody_mass, rr.PAPER_VEHICLE.a_c
    (34000.0, 9.5)
    >>> rr.PAPER_VEHICLE.replace(bogie_wheelbase=20.0)
    Traceback (most recent call last):
    ...
    ValueError: bogie_wheelbase (2 a_b) must be shorter than carbody_wheelbase (2 a_c), ...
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
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, numbers.Real):
                raise ValueError(f"{f.name} must be a real number, got {value!r}")
            if not math.isfinite(value):
                raise ValueError(f"{f.name} must be finite, got {value!r}")
            if f.name in _NON_NEGATIVE:
                if value < 0:
                    raise ValueError(f"{f.name} must be >= 0, got {value!r}")
            elif value <= 0:
                raise ValueError(f"{f.name} must be > 0, got {value!r}")
            object.__setattr__(self, f.name, float(value))
        if self.bending_damping_ratio >= 1:
            raise ValueError(
                "bending_damping_ratio must be < 1 (an underdamped bending mode), "
                f"got {self.bending_damping_ratio!r}"
            )
        if self.carbody_wheelbase >= self.carbody_length:
            raise ValueError(
                "carbody_wheelbase (2 a_c) must be shorter than carbody_length (L_c): "
                f"{self.carbody_wheelbase!r} >= {self.carbody_length!r}"
            )
        if self.bogie_wheelbase >= self.carbody_wheelbase:
            raise ValueError(
                "bogie_wheelbase (2 a_b) must be shorter than carbody_wheelbase (2 a_c), "
                "or the two bogies overlap: "
                f"{self.bogie_wheelbase!r} >= {self.carbody_wheelbase!r}"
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
            raise ValueError(f"unknown vehicle parameter(s): {', '.join(unknown)}")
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
"""The vehicle of the paper's Table 1 (bending damping ratio chosen here, see module doc)."""


def load_overrides(path: str | Path) -> dict[str, Any]:
    """Read a JSON or TOML file of parameter overrides into a dict.

    The names and values are not checked here; :func:`vehicle_from_file` applies them.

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
    ValueError
        For an extension other than ``.json``/``.toml``, a file that cannot be
        read or is not UTF-8, invalid JSON/TOML, or a document that is not a table.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     path = pathlib.Path(tmp, "heavier.toml")
    ...     _ = path.write_text("carbody_mass = 40.0e3", encoding="utf-8")
    ...     load_overrides(path)
    {'carbody_mass': 40000.0}
    """
    path = Path(path)
    if path.suffix.lower() not in (".json", ".toml"):
        raise ValueError(f"vehicle file {path} must end in .json or .toml")
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ValueError(f"cannot read vehicle file {path}: {exc.strerror}") from None
    except UnicodeDecodeError:
        raise ValueError(f"vehicle file {path} is not UTF-8 text") from None
    try:
        data = json.loads(text) if path.suffix.lower() == ".json" else tomllib.loads(text)
    except (json.JSONDecodeError, tomllib.TOMLDecodeError) as exc:
        raise ValueError(f"vehicle file {path} is not valid {path.suffix[1:].upper()}: {exc}") from None
    if not isinstance(data, dict):
        raise ValueError(f"vehicle file {path} must hold a table of parameter names and values")
    return data


def vehicle_from_file(path: str | Path, base: Vehicle = PAPER_VEHICLE) -> Vehicle:
    """``base`` with the overrides of a JSON/TOML file applied (see :func:`load_overrides`).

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
        a value breaks a rule of :class:`Vehicle` (the message names the file).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     path = pathlib.Path(tmp, "stiffer.json")
    ...     _ = path.write_text('{"primary_vertical_stiffness": 3.0e6}', encoding="utf-8")
    ...     vehicle_from_file(path).primary_vertical_stiffness
    3000000.0
    """
    overrides: Mapping[str, Any] = load_overrides(path)
    try:
        return base.replace(**overrides)
    except (ValueError, TypeError) as exc:
        raise ValueError(f"vehicle file {path}: {exc}") from None
