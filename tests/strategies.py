"""Random vehicles for the tests: overrides of Table 1 drawn with a fixed seed.

A minimal version: :func:`draw_vehicle_overrides` is the one function the papermill re-runs need (the property
tests' module of the same name on another branch has the same function; one of the two is kept at merge).
"""

from __future__ import annotations

import numpy as np

import railride as rr
from railride.formatting import significant

# Field -> range of the factor on Table 1's value, drawn uniformly.
FACTORS = {
    # masses and inertias
    "carbody_mass": (0.7, 1.3),
    "carbody_inertia": (0.7, 1.3),
    "bogie_mass": (0.7, 1.3),
    "bogie_inertia": (0.7, 1.3),
    # stiffnesses (the bending stiffness through the bending frequency, below)
    "secondary_vertical_stiffness": (0.7, 1.3),
    "secondary_longitudinal_stiffness": (0.7, 1.3),
    "primary_vertical_stiffness": (0.7, 1.3),
    # vertical dampers
    "secondary_vertical_damping": (0.5, 1.3),
    "primary_vertical_damping": (0.5, 1.3),
}
BENDING_HZ = (6.5, 12.0)
"""Range of the first free-free bending frequency [Hz]; its EI is that of
:meth:`railride.Vehicle.with_bending_frequency` on the drawn vehicle."""
DIGITS = 4
"""Significant digits of every drawn value: a vehicle description (``.6g``) shows each one exactly."""


def draw_vehicle_overrides(seed: int) -> dict[str, float]:
    """Overrides of Table 1 (the format of a ``--vehicle`` file) for a random vehicle other than the paper's.

    Every mass, inertia and stiffness is Table 1's times a factor from 0.7 to 1.3, each vertical damper's a factor
    from 0.5 to 1.3, and the bending stiffness puts the first bending frequency between 6.5 and 12 Hz. Values are
    rounded to 4 significant digits. The same seed gives the same overrides.
    """
    rng = np.random.default_rng(seed)
    table1 = rr.PAPER_VEHICLE.as_dict()
    out = {name: significant(table1[name] * rng.uniform(lo, hi), DIGITS) for name, (lo, hi) in FACTORS.items()}
    vehicle = rr.PAPER_VEHICLE.replace(**out)
    f_bending = rng.uniform(*BENDING_HZ)
    out["bending_stiffness"] = significant(vehicle.with_bending_frequency(f_bending).bending_stiffness, DIGITS)
    rr.PAPER_VEHICLE.replace(**out)  # accepted, or the draw is a bug of this function
    return out
