"""Text tables: every table of the book and of ``railride reproduce`` as columns of text at the precision they
mean, and the CSV and Markdown writers."""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

import railride as rr
from railride import formatting, paper
from railride.comfort import (
    COMFORT_SCALE,
    ComfortIndex,
    comfort_category,
)
from railride.modal import modes
from railride.model import system_matrices
from railride.response import POINTS
from railride.results.comfort import (
    BandSplit,
    LiteralReading,
    ReferencePoints,
    SensitiveBand,
    check_weighting,
)
from railride.results.model import Fig01Data
from railride.sensitivity import ComfortSweep
from railride.vehicle import PAPER_VEHICLE, PARAMETER_RANGES, Vehicle, checked_vehicle
from railride.weighting import (
    EN12299_WB,
    WeightingConstants,
)

if TYPE_CHECKING:  # the standard method's module loads scipy.stats: a second the other tables need not wait
    from railride.results.standard import StandardSweep

_CSV_DIGITS = 10
"""Significant digits of a float in a CSV or Markdown table (:func:`write_csv`, :func:`markdown_table`)."""


def _float_text(x: float) -> str:
    # ``g`` rounds to the significant digits; ``+ 0.0`` turns a negative zero into ``0``
    return f"{x + 0.0:.{_CSV_DIGITS}g}"


def _cell(value: Any) -> str:
    """One table cell: a float with ``_CSV_DIGITS`` significant digits and never ``-0``; anything else as text."""
    if isinstance(value, (float, np.floating)):
        return _float_text(float(value))
    return str(value)


def _cells(values: NDArray[Any]) -> list[str]:
    """:func:`_cell` of every entry of a flat column; a column of floats converted to Python floats at once."""
    if values.dtype.kind == "f":
        return [_float_text(x) for x in values.astype(np.float64).tolist()]
    return [_cell(x) for x in values]


def write_csv(columns: Mapping[str, ArrayLike], path: str | Path) -> None:
    """Write equal-length ``columns`` to ``path`` as CSV, floats with 10 significant digits (byte-identical reruns).

    One header row of column names, then one row per entry; ``\n`` line ends, UTF-8; a zero is written ``0``,
    never ``-0``.

    Parameters
    ----------
    columns : mapping of str to array_like
        Column name -> values (each flattened), all of the same length.
    path : str or Path
        The file to write (replaced if it exists).

    Raises
    ------
    ValueError
        If the columns are empty or of different lengths, or a number is not finite.
    """
    with open(path, "w", newline="", encoding="utf-8") as fh:
        fh.write(csv_text(columns))


def csv_text(columns: Mapping[str, ArrayLike]) -> str:
    """The CSV text :func:`write_csv` writes: a header row, then one row per entry, ``\\n`` line ends.

    Raises ``ValueError`` if the columns are empty or of different lengths, or a number is not finite.
    """
    cols = {k: np.asarray(v).ravel() for k, v in columns.items()}
    if not cols:
        raise ValueError("no columns to write")
    lengths = {k: v.size for k, v in cols.items()}
    if len(set(lengths.values())) != 1:
        raise ValueError(f"columns must have equal lengths, got {lengths}")
    for k, v in cols.items():
        if v.dtype.kind in "fc" and not np.all(np.isfinite(v)):
            raise ValueError(f"column {k!r} holds a value that is not finite")
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(list(cols))
    writer.writerows(zip(*(_cells(v) for v in cols.values()), strict=True))
    return buffer.getvalue()


def markdown_table(columns: Mapping[str, ArrayLike]) -> str:
    """Equal-length ``columns`` as a GitHub-flavoured Markdown table (values formatted like :func:`write_csv`).

    A ``|`` inside a value is escaped.

    Parameters
    ----------
    columns : mapping of str to array_like
        Column name -> values, all of the same length.

    Returns
    -------
    str
        Header, rule and one line per row, ending in a newline.
    """
    cols = {k: list(np.asarray(v, dtype=object).ravel()) for k, v in columns.items()}
    head = "| " + " | ".join(cols) + " |"
    rule = "|" + "|".join("---" for _ in cols) + "|"
    rows = [
        "| " + " | ".join(_cell(x).replace("|", "\\|") for x in row) + " |" for row in zip(*cols.values(), strict=True)
    ]
    return "\n".join([head, rule, *rows]) + "\n"


def dimensions_columns(data: Fig01Data) -> dict[str, list[str]]:
    """The dimensions behind the drawing of Fig. 1 as a table for the book (lengths in metres, 2 decimals).

    Parameters
    ----------
    data : Fig01Data

    Returns
    -------
    dict of str to list of str
        ``dimension``, ``symbol``, ``value (m)``, ``measured from``: one row per dimension.
    """
    cols = data.columns()
    return {
        "dimension": cols["item"],
        "symbol": cols["symbol"],
        "value (m)": [formatting.fixed(x, 2) for x in cols["value_m"]],
        "measured from": cols["measured_from"],
    }


# field -> symbol, quantity, display scale, display unit, note (presentation only; values come from the vehicle)
_TABLE1 = {
    "carbody_mass": ("m_c", "carbody mass", 1e3, "10³ kg", ""),
    "carbody_length": ("L_c", "carbody length", 1.0, "m", ""),
    "carbody_inertia": ("J_c", "carbody pitch inertia", 1e6, "10⁶ kg·m²", ""),
    "bending_stiffness": ("EI", "carbody bending modulus", 1e9, "10⁹ N·m²", ""),
    "bending_damping_ratio": ("ζ_c", "carbody bending damping ratio", 1.0, "–", "not in the paper: chosen here"),
    "bogie_mass": ("m_b", "bogie suspended mass", 1e3, "10³ kg", "per bogie"),
    "bogie_inertia": ("J_b", "bogie pitch inertia", 1e3, "10³ kg·m²", "per bogie"),
    "carbody_wheelbase": ("2a_c", "carbody wheelbase", 1.0, "m", ""),
    "bogie_wheelbase": ("2a_b", "bogie wheelbase", 1.0, "m", ""),
    "h_carbody": ("h_c", "suspension plane to carbody medium fibre", 1.0, "m", ""),
    "h_bogie": ("h_b", "suspension plane to bogie centre of gravity", 1.0, "m", ""),
    "secondary_vertical_stiffness": ("2k_zc", "secondary vertical stiffness", 1e6, "MN/m", "per bogie, both sides"),
    "secondary_vertical_damping": ("2c_zc", "secondary vertical damping", 1e3, "kN·s/m", "per bogie, both sides"),
    "secondary_longitudinal_stiffness": (
        "2k_xc",
        "secondary longitudinal stiffness",
        1e6,
        "MN/m",
        "per bogie, both sides",
    ),
    "secondary_longitudinal_damping": (
        "2c_xc",
        "secondary longitudinal damping",
        1e3,
        "kN·s/m",
        "per bogie, both sides",
    ),
    "primary_vertical_stiffness": ("2k_zb", "primary vertical stiffness", 1e6, "MN/m", "per wheelset, both sides"),
    "primary_vertical_damping": ("2c_zb", "primary vertical damping", 1e3, "kN·s/m", "per wheelset, both sides"),
}


def table1_columns(vehicle: Vehicle = PAPER_VEHICLE) -> dict[str, list[str]]:
    """Table 1 of the paper as table columns, with the values of ``vehicle``.

    Columns ``symbol, quantity, value, unit, field, note``: the value is the
    vehicle's, in the unit shown (4 significant digits); ``field`` is the name
    to use with :meth:`~railride.Vehicle.replace`. For a vehicle other than
    Table 1 a column ``Table 1`` adds the paper's value beside it.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    dict of str to list of str

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.
    """
    v = checked_vehicle("vehicle", vehicle)
    ours, printed = v.as_dict(), PAPER_VEHICLE.as_dict()
    fields = list(_TABLE1)
    cols: dict[str, list[str]] = {
        "symbol": [_TABLE1[f][0] for f in fields],
        "quantity": [_TABLE1[f][1] for f in fields],
        "value": [f"{ours[f] / _TABLE1[f][2]:.4g}" for f in fields],
    }
    if v != PAPER_VEHICLE:
        cols["Table 1"] = [f"{printed[f] / _TABLE1[f][2]:.4g}" for f in fields]
    cols["unit"] = [_TABLE1[f][3] for f in fields]
    cols["field"] = fields
    cols["note"] = [_TABLE1[f][4] for f in fields]
    return cols


def ranges_columns() -> dict[str, list[str]]:
    """The range the library accepts for each parameter of Table 1, in the units of :func:`table1_columns`.

    The bounds are :data:`railride.vehicle.PARAMETER_RANGES` (SI there), scaled to the
    unit in which Table 1 shows the parameter.

    Returns
    -------
    dict of str to list of str
        ``symbol``, ``lowest``, ``highest``, ``unit``, ``why these bounds``: one row per parameter, in the
        order of Table 1.
    """
    fields = list(_TABLE1)
    scale = {f: _TABLE1[f][2] for f in fields}
    return {
        "symbol": [_TABLE1[f][0] for f in fields],
        "lowest": [f"{PARAMETER_RANGES[f][0] / scale[f]:.4g}" for f in fields],
        "highest": [f"{PARAMETER_RANGES[f][1] / scale[f]:.4g}" for f in fields],
        "unit": [_TABLE1[f][3] for f in fields],
        "why these bounds": [PARAMETER_RANGES[f][3] for f in fields],
    }


_DOF_LABELS = ("z_c", "θ_c", "T_c", "z_b1", "θ_b1", "z_b2", "θ_b2")


def stiffness_columns(vehicle: Vehicle) -> dict[str, list[str]]:
    """The stiffness matrix K of eq. (17) as a table, in 10⁶ SI units (N/m, N/rad, N·m/rad), 3 decimals.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    dict of str to list of str
        A first column naming the row's coordinate, then one column per coordinate
        (:data:`railride.DOF_NAMES`, written with Greek letters).

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.
    """
    k = system_matrices(checked_vehicle("vehicle", vehicle)).K / 1e6
    noise = 1e-9 * float(np.max(np.abs(k)))  # below this an entry is zero in exact arithmetic
    cols = {"K (10⁶ SI)": list(_DOF_LABELS)}
    cols |= {label: [formatting.fixed(x, 3, zero=noise) for x in k[:, j]] for j, label in enumerate(_DOF_LABELS)}
    return cols


def modes_columns(vehicle: Vehicle) -> dict[str, list[str]]:
    """The seven modes of the vehicle (:func:`railride.modes`) as a table for the book, by frequency.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    dict of str to list of str
        ``mode``, ``frequency (Hz)`` (3 decimals), ``damping ratio (%)`` (1 decimal) and
        ``energy in the named motion (%)`` (its share of the kinetic energy, 1 decimal).

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.
    """
    found = modes(checked_vehicle("vehicle", vehicle))
    return {
        "mode": [m.name for m in found],
        "frequency (Hz)": [formatting.fixed(m.frequency_hz, 3) for m in found],
        "damping ratio (%)": [formatting.fixed(100 * m.damping_ratio, 1) for m in found],
        "energy in the named motion (%)": [formatting.fixed(100 * m.energy_share, 1) for m in found],
    }


def errata_columns() -> dict[str, list[str]]:
    """The departures from the printed equations of section 2 (eqs. 1–17) as a table for the book.

    The rows of :data:`railride.ERRATA` whose location is one of eqs. (1)–(17).

    Returns
    -------
    dict of str to list of str
        ``where``, ``printed``, ``implemented``, ``why``.
    """
    import re

    rows = [e for e in paper.ERRATA if (m := re.match(r"eq\. \((\d+)\)", e.location)) and int(m[1]) <= 17]
    return {
        "where": [e.location for e in rows],
        "printed": [e.printed for e in rows],
        "implemented": [e.implemented for e in rows],
        "why": [e.evidence for e in rows],
    }


def damping_columns(
    sweep: ComfortSweep, published: tuple[float, float] | None = None, own: float | None = None
) -> dict[str, list[str]]:
    """The comfort index against the bending damping ratio (a :func:`railride.sensitivity.comfort_sweep`).

    Parameters
    ----------
    sweep : ComfortSweep
        A sweep of ``bending_damping_ratio``.
    published : (float, float), optional
        The published range of the ratio (:data:`railride.paper.UNKNOWNS`): its two rows are marked.
    own : float, optional
        The vehicle's own ratio: its row is marked.

    Returns
    -------
    dict of str to list of str
        ``ζ_c (%)``, ``N_MVZ at C``, ``at B1``, ``at B2`` (3 decimals) and ``B2 vs B1 (%)`` (``B2 / B1 - 1``,
        1 decimal); with ``published`` or ``own``, a last column ``row`` saying which rows they are.

    Raises
    ------
    ValueError
        If the sweep varies another field.
    """
    if sweep.field != "bending_damping_ratio":
        raise ValueError(f"the sweep must vary bending_damping_ratio, got {sweep.field!r}")
    n = sweep.n_mv
    cols = {
        "ζ_c (%)": [formatting.fixed(100 * z, 1) for z in sweep.values],
        "N_MVZ at C": [formatting.fixed(x, 3) for x in n[:, 0]],
        "at B1": [formatting.fixed(x, 3) for x in n[:, 1]],
        "at B2": [formatting.fixed(x, 3) for x in n[:, 2]],
        "B2 vs B1 (%)": [formatting.fixed(100 * (b2 / b1 - 1), 1) for b1, b2 in n[:, 1:]],
    }
    if published is not None or own is not None:
        marks = []
        for z in sweep.values:
            said = []
            if published is not None and np.isclose(z, published[0], rtol=1e-12, atol=0.0):
                said.append("low end of the published range")
            if published is not None and np.isclose(z, published[1], rtol=1e-12, atol=0.0):
                said.append("high end of the published range")
            if own is not None and np.isclose(z, own, rtol=1e-12, atol=0.0):
                said.append("this vehicle's")
            marks.append(", ".join(said))
        cols["row"] = marks
    return cols


def unknowns_columns(verdicts: Sequence[Any]) -> dict[str, list[str]]:
    """How far some printed numbers' tolerance is widened by what the paper leaves open, as a table for the book.

    For each verdict on a printed number (:func:`railride.claims.evaluate`): the paper's number, ours, ours at the
    two ends of :data:`railride.paper.UNKNOWNS` (``Finding.spread``, for the paper's vehicle only), the tolerance it
    was judged with, and the verdict.

    Parameters
    ----------
    verdicts : sequence of railride.claims.Verdict

    Returns
    -------
    dict of str to list of str
        ``claim``, ``paper``, ``ours``, ``ours over`` each unknown and its range, ``tolerance``, ``verdict``; ``—``
        where a verdict has no spread or tolerance (another vehicle).
    """
    rows = list(verdicts)

    def spread(v: Any) -> str:
        s = v.finding.spread if v.paper_vehicle else None
        return "—" if s is None else f"{formatting.sig(s[0], v.claim.digits)}–{formatting.sig(s[1], v.claim.digits)}"

    def tol(v: Any) -> str:
        return "—" if v.tolerance is None else formatting.percent(v.tolerance, 1, signed=False)

    over = "ours over " + ", ".join(f"{name} {lo:g}–{hi:g}" for name, (lo, hi) in paper.UNKNOWNS.items())
    return {
        "claim": [v.claim.statement for v in rows],
        "paper": [v.paper for v in rows],
        "ours": [v.ours for v in rows],
        over: [spread(v) for v in rows],
        "tolerance": [tol(v) for v in rows],
        "verdict": [v.status for v in rows],
    }


def table2_columns() -> dict[str, list[str]]:
    """Table 2 as columns: each comfort class of :data:`railride.comfort.COMFORT_SCALE` and its range of N_MV.

    Each class holds its lower bound and excludes its upper one.

    Returns
    -------
    dict of str to list of str
        ``{"ride comfort index": [...], "significance": [...]}``, from the most comfortable class.
    """
    ranges, lower = [], None
    for upper, _ in COMFORT_SCALE:
        if lower is None:
            ranges.append(f"N_MV < {upper:g}")
        elif np.isinf(upper):
            ranges.append(f"N_MV ≥ {lower:g}")
        else:
            ranges.append(f"{lower:g} ≤ N_MV < {upper:g}")
        lower = upper
    return {"ride comfort index": ranges, "significance": [label for _, label in COMFORT_SCALE]}


_CONSTANT_LABELS = {  # field: (symbol, unit, role, source)
    "f1": ("f_1", "Hz", "band limitation, high-pass corner", "paper"),
    "q1": ("Q_1", "–", "quality factor of the high-pass at f_1", "paper"),
    "f2": ("f_2", "Hz", "band limitation, low-pass corner", "paper"),
    "q_lowpass": (
        "Q at f_2",
        "–",
        "quality factor of the low-pass at f_2 (Q_1 unless set)",
        "EN 12299 (the paper prints Q_2)",
    ),
    "f3": ("f_3", "Hz", "acceleration–velocity transition, zero", "paper"),
    "f4": ("f_4", "Hz", "acceleration–velocity transition, poles", "paper"),
    "q2": ("Q_2", "–", "quality factor at f_4", "paper"),
    "f5": ("f_5", "Hz", "upward step, zeros", "paper"),
    "q3": ("Q_3", "–", "quality factor at f_5", "EN 12299 (not given in the paper)"),
    "f6": ("f_6", "Hz", "upward step, poles", "paper"),
    "q4": ("Q_4", "–", "quality factor at f_6", "paper"),
    "k": ("K", "–", "static gain of W_b", "paper"),
}


def weighting_constants_columns(weighting: WeightingConstants = EN12299_WB) -> dict[str, list[str]]:
    """The constants of ``W_a`` and ``W_b`` as table columns, with symbol, unit, role and source.

    Parameters
    ----------
    weighting : WeightingConstants

    Returns
    -------
    dict of str to list of str
        Columns ``symbol, value, unit, role, source`` (values to 3 significant digits); the low-pass row shows the
        quality factor in use (:attr:`~railride.weighting.WeightingConstants.lowpass_q`).

    Raises
    ------
    TypeError
        If ``weighting`` is not a :class:`~railride.weighting.WeightingConstants`.
    """
    check_weighting(weighting)
    names = list(_CONSTANT_LABELS)
    values = [weighting.lowpass_q if n == "q_lowpass" else getattr(weighting, n) for n in names]
    return {
        "symbol": [_CONSTANT_LABELS[n][0] for n in names],
        "value": [formatting.sig(float(x), 3) for x in values],
        "unit": [_CONSTANT_LABELS[n][1] for n in names],
        "role": [_CONSTANT_LABELS[n][2] for n in names],
        "source": [_CONSTANT_LABELS[n][3] for n in names],
    }


def _yes(flag: bool) -> str:
    return "yes" if flag else "no"


def band_readings_columns(bands: Sequence[SensitiveBand]) -> dict[str, list[str]]:
    """The band of high gain of ``W_ab`` at several levels and whether each reading of the paper's 4–16 Hz holds.

    Parameters
    ----------
    bands : sequence of SensitiveBand
        From :func:`railride.results.band_readings`.

    Returns
    -------
    dict of str to list of str
        ``level below the maximum (dB)``, ``share of the maximum``, ``band (Hz)``, and ``yes``/``no`` for each
        reading.
    """
    edges = [b.band_hz for b in bands]
    return {
        "level below the maximum (dB)": [formatting.sig(b.level_db, 2) for b in bands],
        "share of the maximum gain": [formatting.fixed(b.peak.fraction, 2) for b in bands],
        "band of high gain (Hz)": [f"{formatting.sig(lo, 3)}–{formatting.sig(hi, 3)}" for lo, hi in edges],
        "4–16 Hz inside the band": [_yes(b.inside) for b in bands],
        "the band is 4–16 Hz (edges to a third-octave)": [_yes(b.edges_near) for b in bands],
    }


def reference_points_columns(points: ReferencePoints) -> dict[str, list[str]]:
    """Where the reference points C, B1, B2 sit on the carbody and the bending shape there (eqs. 22–23).

    Parameters
    ----------
    points : ReferencePoints
        From :func:`railride.results.comfort.reference_points`.

    Returns
    -------
    dict of str to list of str
        ``point``, ``x from rear end (m)`` (C at ``L_c/2``, B1 and B2 at the supports ``l_1, l_2 = L_c/2 ± a_c``),
        ``x − L_c/2 (m)`` and ``X_c(x) (–)``, the free–free bending shape of eq. (8) (3 decimals).
    """
    return {
        "point": list(POINTS),
        "x from rear end (m)": [formatting.sig(x, 4) for x in points.x_m],
        "x − L_c/2 (m)": [formatting.sig(x - points.half_length_m, 4) for x in points.x_m],
        "X_c(x) (–)": [formatting.fixed(x, 3) for x in points.shape],
    }


def index_classes_columns(index: ComfortIndex) -> dict[str, list[str]]:
    """N_MVZ at C, B1, B2 at one speed (3 decimals) with its comfort class of Table 2.

    Parameters
    ----------
    index : ComfortIndex
        The result of :func:`railride.comfort_index` at a single speed.

    Returns
    -------
    dict of str to list of str
        ``point``, ``N_MVZ, <speed> km/h, <track> track``, ``class (Table 2)``.

    Raises
    ------
    TypeError
        If ``index`` is not a :class:`~railride.ComfortIndex`.
    ValueError
        If it holds more than one speed.
    """
    if not isinstance(index, ComfortIndex):
        raise TypeError(f"index must be a ComfortIndex, got {type(index).__name__}")
    if np.ndim(index.speed_kmh) != 0:
        raise ValueError("index must be for a single speed; pass one speed to comfort_index")
    values = [float(getattr(index, p)) for p in POINTS]
    head = f"N_MVZ, {formatting.sig(float(index.speed_kmh), 3)} km/h, {index.track} track"
    return {
        "point": list(POINTS),
        head: [formatting.fixed(x, 3) for x in values],
        "class (Table 2)": [comfort_category(x) for x in values],
    }


def band_split_columns(split: BandSplit) -> dict[str, list[str]]:
    """N_MVZ² at B1 and B2 over the two parts of their band and over the whole band (3 decimals).

    Parameters
    ----------
    split : BandSplit
        From :func:`railride.results.comfort.band_split`.

    Returns
    -------
    dict of str to list of str
        ``band`` (a label such as "0.5–3.2 Hz"), ``N_MVZ² at B1``, ``N_MVZ² at B2``, ``B2 − B1``: rows for the
        lower part, the upper part and the whole band.
    """
    (lo, hi), s = split.band_hz, split.split_hz
    rows = (("lower", lo, s), ("upper", s, hi), ("whole", lo, hi))
    index = {"lower": split.lower, "upper": split.upper, "whole": split.whole}
    return {
        "band": [f"{formatting.sig(a, 2)}–{formatting.sig(b, 2)} Hz" for _, a, b in rows],
        "N_MVZ² at B1": [formatting.fixed(float(index[r].B1) ** 2, 3) for r, _, _ in rows],
        "N_MVZ² at B2": [formatting.fixed(float(index[r].B2) ** 2, 3) for r, _, _ in rows],
        "B2 − B1": [formatting.fixed(split.excess(r), 3) for r, _, _ in rows],
    }


def literal_reading_columns(reading: LiteralReading) -> dict[str, list[str]]:
    """N_MVZ at C, B1, B2 with the EN 12299 weighting and with eq. (20) read literally, and the change.

    Parameters
    ----------
    reading : LiteralReading
        From :func:`railride.results.comfort.literal_reading`.

    Returns
    -------
    dict of str to list of str
        ``point``, ``N_MVZ (EN 12299)``, ``N_MVZ (eq. 20 as printed)`` (4 decimals), ``change (%)`` (2 decimals).
    """
    return {
        "point": list(POINTS),
        "N_MVZ (EN 12299)": [formatting.fixed(float(getattr(reading.standard, p)), 4) for p in POINTS],
        "N_MVZ (eq. 20 as printed)": [formatting.fixed(float(getattr(reading.literal, p)), 4) for p in POINTS],
        "change (%)": [formatting.fixed(100 * reading.change(p), 2) for p in POINTS],
    }


def minima_table(cols: Mapping[str, Sequence], depth_unit: str = "decades") -> dict[str, list[str]]:
    """The columns of :func:`fig10_minima` or :func:`comfort_minima` as text for a table, with human headers.

    Parameters
    ----------
    cols : mapping
        From :func:`fig10_minima` or :func:`comfort_minima`.
    depth_unit : {"decades", "N_MVZ"}
        The unit of the depth (decades of a PSD, or units of the comfort index: 3 decimals).

    Returns
    -------
    dict of str to list of str
    """
    nearest = zip(cols["equation"], cols["n"], cols["f_hz"], strict=True)
    return {
        "curve": list(cols["curve"]),
        "minimum (km/h)": [formatting.fixed(x, 1) for x in cols["minimum_kmh"]],
        f"depth ({depth_unit})": [formatting.fixed(x, 1 if depth_unit == "decades" else 3) for x in cols["depth"]],
        "nearest": [f"eq. ({e}), n = {n}, {formatting.sig(f, 3)} Hz" for e, n, f in nearest],
        "predicted (km/h)": [formatting.fixed(x, 1) for x in cols["predicted_kmh"]],
        "distance (km/h)": [formatting.fixed(x, 1) for x in cols["distance_kmh"]],
    }


def chains_table(cols: Mapping[str, Sequence]) -> dict[str, list[str]]:
    """The columns of :func:`minima_chain_columns` as text for a table, with human headers.

    Parameters
    ----------
    cols : mapping
        From :func:`minima_chain_columns`.

    Returns
    -------
    dict of str to list of str
    """
    rows = list(
        zip(cols["fc_first_hz"], cols["fc_last_hz"], cols["speed_first_kmh"], cols["speed_last_kmh"], strict=True)
    )
    nearest = zip(cols["equation"], cols["n"], cols["f_hz"], strict=True)
    return {
        "point": list(cols["point"]),
        "free–free f_c (Hz)": [f"{formatting.fixed(a, 1)}–{formatting.fixed(b, 1)}" for a, b, _, _ in rows],
        "speed (km/h)": [f"{formatting.fixed(x, 1)} → {formatting.fixed(y, 1)}" for _, _, x, y in rows],
        "rate": [formatting.fixed(r, 2) for r in cols["rate"]],
        "nearest at bounce/pitch freq.": [f"eq. ({e}), n = {n}, {formatting.sig(f, 3)} Hz" for e, n, f in nearest],
        "its speed (km/h)": [formatting.fixed(x, 1) for x in cols["predicted_kmh"]],
    }


def bending_table(table: Mapping[str, Sequence]) -> dict[str, list[str]]:
    """:func:`bending_frequency_table` as text for a table: one row per quantity, one column per free–free bending
    frequency (the coupled bending mode of each vehicle in a row of its own).

    Parameters
    ----------
    table : mapping
        From :func:`bending_frequency_table`.

    Returns
    -------
    dict of str to list of str
    """
    rows = {
        "EI (10⁹ N m²)": [formatting.fixed(x / 1e9, 3) for x in table["ei_Nm2"]],
        "coupled bending mode (Hz)": [formatting.fixed(x, 2) for x in table["coupled_hz"]],
        "peak PSD at C near f_c, panel (a)": [formatting.sig(x, 3) for x in table["peak_psd_near_fc"]],
        "largest PSD at C at f_c, all speeds": [formatting.sig(x, 3) for x in table["max_psd_at_fc"]],
        "highest minimum of (b) (km/h)": [
            "none" if np.isnan(x) else formatting.fixed(x, 1) for x in table["top_minimum_kmh"]
        ],
        "eq. (30), n = 2 (km/h)": [formatting.fixed(x, 1) for x in table["v30_n2_kmh"]],
    }
    out = {"at the free–free f_c (PSD in (m/s²)²/(rad/s))": list(rows)}
    for i, fb in enumerate(table["bending_hz"]):
        out[f"{fb:g} Hz"] = [r[i] for r in rows.values()]
    return out


def standard_table(data: StandardSweep, speed_kmh: float) -> dict[str, list[str]]:
    """N_MVZ and the standard method's N_MV (the mean of the records ± one record's spread) at one speed of a sweep,
    with the classes of Table 2.

    Parameters
    ----------
    data : StandardSweep
        From :func:`standard_sweep_data`.
    speed_kmh : float
        The speed (the nearest of the sweep) [km/h].

    Returns
    -------
    dict of str to list of str
        One row per point: ``point``, the paper's N_MVZ, N_MV on the stationary track and (if the sweep has one)
        on the sectioned track, each ``mean ± standard deviation of one record``, and the class of Table 2 of
        N_MVZ and of each mean.
    """
    from railride.formatting import fixed

    i = int(np.argmin(np.abs(data.speed_kmh - speed_kmh)))
    n_mvz = data.n_mvz()[:, i]
    out: dict[str, list[str]] = {"point": list(rr.POINTS), "N_MVZ, eqs. (26)-(27)": [fixed(x, 2) for x in n_mvz]}
    classes = [[rr.comfort_category(float(x))] for x in n_mvz]
    runs = [("stationary", False)] + ([("sectioned", True)] if data.records_sectioned is not None else [])
    for name, sectioned in runs:
        mean, sd = data.mean(sectioned=sectioned)[:, i], data.spread(sectioned=sectioned)[:, i]
        out[f"N_MV, {name}"] = [f"{fixed(m, 2)} ± {fixed(d, 2)}" for m, d in zip(mean, sd, strict=True)]
        for c, m in zip(classes, mean, strict=True):
            c.append(rr.comfort_category(float(m)))
    out["class: " + " / ".join(["N_MVZ"] + [name for name, _ in runs])] = [" / ".join(c) for c in classes]
    return out
