"""A measured ride or track profile read from a CSV file: dialect, columns, the vertical axis, time stamps, resampling.

What a phone sensor app or a logger exports, read as it is:

* **The dialect** (:mod:`railride.csvtable`). A header row, then one row per sample. The separator is the first of
  tab, semicolon and comma that occurs in the header outside quotes; with a tab or a semicolon a comma in a value
  is its decimal comma (``9,81``), with a comma the decimal mark is the point. Fields may be quoted
  (``"Time (s)"``); the text is UTF-8 (a byte-order mark is dropped). A blank line inside the data, a row with
  more or fewer fields than the header, a value that is not a number or not finite: one ``ValueError`` naming the
  file, the row (the header is row 1) and the rule.
* **The columns.** Each header names its unit in brackets: ``Time (s)``, ``Acceleration z (m/s^2)``,
  ``Distance [m]``. The time is the first column in seconds, the accelerations every other column in m/s²
  (``m/s^2``, ``m/s²``, ``m/s2``, ``m s^-2``); a column equal to the root-sum-square of the other accelerations
  (phyphox's "Absolute acceleration") is their magnitude, not an axis, and is left out
  (:data:`MAGNITUDE_TOLERANCE`). ``time_column=`` / ``column=`` name a column explicitly (its header text, with or
  without its unit, in any case); a named column without a unit is taken in seconds or m/s² as named, one whose
  unit says otherwise is refused.
* **The vertical axis** (:func:`vertical_axis`, the rule said in words with the result): a named column; else
  the only acceleration column; else the axis that carries gravity, the one whose mean is largest, if it exceeds
  :data:`GRAVITY_SHARE` of ``g`` (a phone lying flat on the floor: with three axes their mean must add up to
  ``g`` within :data:`GRAVITY_TOLERANCE`, and the phone may be tilted by at most :data:`MAX_TILT_DEG`); else,
  when the app has removed gravity ("linear acceleration"), the axis named ``z``, normal to the screen on Android
  and iOS alike, vertical for a phone lying flat. Gravity and any offset are removed by taking out each axis's mean.
* **The time stamps** (:class:`Record`): strictly ascending (a time that repeats or runs backwards is refused),
  no interval longer than :data:`MAX_GAP_S`, a median rate of at least :data:`MIN_RATE_HZ`; irregular stamps (a
  phone's, with jitter of tens of per cent) are welcome. :func:`resample` puts them on a uniform grid of
  :func:`resample_rate` by a cubic spline through the stamps (:data:`RESAMPLING`).
* **Bounds.** A file of at most :data:`railride.csvtable.MAX_FILE_BYTES` (its size checked before it is read),
  at most :data:`railride.csvtable.MAX_ROWS` rows (counted before they are parsed), at most :data:`MAX_SAMPLES`
  samples once resampled.

A track profile (:class:`Profile`, :func:`read_profile`) follows the same dialect: the distance is the first column
in m, the vertical irregularity the next column in m or mm; the distances strictly ascending, regular or not. Its
own sampling rules depend on the speed at which a vehicle runs it (:mod:`railride.profile`).

:func:`record_csv` and :func:`profile_csv` write the format back (phyphox's layout), for the book's examples and
the tests.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from railride import _checks
from railride._checks import short, show
from railride.csvtable import choose_column, format_columns, read_table, unit_of

MAX_SAMPLES = 2**22
"""Most samples a record may hold once resampled (per axis): 2.9 hours at 400 Hz. Measured at the bounds (a file of
236 MiB, 4.19 million rows at 400 Hz, read, resampled one axis at a time, evaluated and drawn): 0.9 GiB peak and
9 s of CPU, inside :data:`railride._checks.MEMORY_BUDGET_BYTES`."""

MIN_RATE_HZ = 90.0
"""Lowest median sample rate of a record [Hz]. The cubic spline that resamples the record keeps a 20 Hz component
(the top of the band EN 12299's weighting is checked over, :data:`railride.simulation.GAIN_CHECK_BAND_HZ`) within
1 % at 90 Hz: its gain at ``f / fs = x`` is ``sinc⁴(x) · 3 / (2 + cos 2πx)``, 0.992 at 20 / 90 (0.990 measured
with stamps jittered by ±15 %). A phone at its nominal 100 Hz passes; a 50 Hz record would lose 17 % at 20 Hz."""

MAX_GAP_S = 0.05
"""Longest interval between two time stamps [s]: the period of 20 Hz, the top of the comfort band. Across a longer
gap the record holds nothing of the band's top, and a spline would invent it; 50 ms is five intervals of a
100 Hz phone, so a dropped sample or two passes."""

RESAMPLE_HZ = 400.0
"""The uniform rate a record is resampled to [Hz]: the rate of the standard method (:mod:`railride.standard`),
at which the digital ``W_ab`` is within 0.4 % of the analog one. A record sampled faster is resampled to the
smallest multiple of 400 Hz at or above its own rate (:func:`resample_rate`), so that nothing it holds above the
new Nyquist frequency can fold into the band."""

RESAMPLING = "cubic spline through the time stamps (not-a-knot), evaluated on the uniform grid"
"""The resampling method, in the words every result states it in (:func:`resample`). A record whose stamps are
already uniform at the rate of :func:`resample_rate` is used as it is."""

GRAVITY = 9.80665
"""Standard gravity [m/s²] (the conventional value; the local one differs by less than 0.3 %)."""

GRAVITY_SHARE = 0.5
"""An axis whose mean exceeds this share of :data:`GRAVITY` carries gravity: it is the vertical one (a phone lying
flat on the floor, tilted by less than 60°)."""

GRAVITY_TOLERANCE = 0.1
"""With three axes, the length of their mean vector is gravity within 10 % (a record with gravity: curves and
braking move the mean by a few per cent at most), or below 10 % of it (the app removed gravity); anything between,
or beyond, means the values are not in m/s² (a unit of g, say) and the record is refused."""

MAX_TILT_DEG = 10.0
"""Largest tilt of a phone whose vertical axis is chosen by gravity [°]: the angle between that axis and the mean
acceleration. A tilt ``θ`` mixes ``sin θ`` of the horizontal acceleration into the vertical axis (17 % at 10°) and
keeps ``cos θ`` of the vertical one; a coach's floor on a curve's cant is tilted by up to 6°. Name the column with
``column=`` to take it as it is."""

MAGNITUDE_TOLERANCE = 1e-3
"""A column is the magnitude of the other acceleration columns when their root-sum-square differs from it by less
than this share of its rms (phyphox writes nine digits)."""

_TIME_UNITS = {"s", "sec", "secs", "second", "seconds"}
_ACCELERATION_UNITS = {"m/s^2", "m/s2", "ms^-2", "m*s^-2", "m·s^-2", "m.s^-2", "ms-2", "m/s/s", "m/sec^2"}
_LENGTH_UNITS = {"m": 1.0, "mm": 1e-3}


# --------------------------------------------------------------------------- a record
def _stamp_problem(t: NDArray[np.float64], row: Callable[[int], str]) -> str | None:
    """The first time-stamp rule ``t`` breaks, in words, or None."""
    if t.size < 2:
        return f"it holds {t.size} sample{'s' if t.size != 1 else ''}; a record needs a few minutes of them"
    d = np.diff(t)
    bad = np.flatnonzero(d <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        how = "repeats the time of" if d[i - 1] == 0 else f"runs backwards from {t[i - 1]:.6g} s at"
        return f"{row(i)}: the time {t[i]:.6g} s {how} {row(i - 1)} (the time stamps must be strictly ascending)"
    gap = np.flatnonzero(d > MAX_GAP_S)
    if gap.size:
        i = int(gap[0]) + 1
        return (
            f"{row(i)}: a gap of {d[i - 1]:.3g} s after {row(i - 1)} ({t[i - 1]:.6g} s), longer than the "
            f"{MAX_GAP_S:g} s a record may skip (the period of 20 Hz, the top of the comfort band)"
        )
    rate = 1.0 / float(np.median(d))
    if rate < MIN_RATE_HZ:
        return (
            f"it is sampled at {rate:.3g} Hz (the median interval), below the {MIN_RATE_HZ:g} Hz at which "
            "resampling keeps the comfort band to 20 Hz within 1 %"
        )
    return None


@dataclass(frozen=True)
class Record:
    """A measured (or synthesised) acceleration record: time stamps as recorded, the axes, the vertical one.

    Constructed through :func:`read_record` or :func:`make_record`, which choose the vertical axis; the
    constructor checks the time stamps (the rules of the module docstring) and the shapes.

    Attributes
    ----------
    time_s : ndarray, shape (n,)
        Time stamps [s], strictly ascending, regular or not.
    acceleration : ndarray, shape (k, n)
        Acceleration of each axis as recorded [m/s²] (gravity included, if the app kept it).
    names : tuple of str
        The column name of each axis.
    vertical : int
        Index of the vertical axis in ``names``.
    vertical_rule : str
        Why that axis is the vertical one, in words.
    time_name : str
        The name of the time column.
    source : str
        Where the record comes from ("record my_ride.csv", "synthesised from the model: ...").

    Raises
    ------
    TypeError
        If the arrays are not real numbers.
    ValueError
        If the shapes disagree, a value is not finite, the vertical index is not an axis, or the stamps break a
        rule (repeat, run backwards, a gap longer than :data:`MAX_GAP_S`, a median rate below :data:`MIN_RATE_HZ`).

    Examples
    --------
    >>> import numpy as np
    >>> from railride.records import make_record
    >>> t = np.arange(1000) / 100.0
    >>> rec = make_record(t, {"Acceleration z (m/s^2)": 9.81 + 0.1 * np.sin(2 * np.pi * t)})
    >>> rec.names, round(rec.duration_s, 2), round(rec.median_rate_hz, 1)
    (('Acceleration z (m/s^2)',), 9.99, 100.0)
    """

    time_s: NDArray[np.float64]
    acceleration: NDArray[np.float64]
    names: tuple[str, ...]
    vertical: int
    vertical_rule: str
    time_name: str = "Time (s)"
    source: str = "arrays"

    def __post_init__(self) -> None:
        t = _checks.real_array("time_s", self.time_s, "s")
        a = _checks.real_array("acceleration", self.acceleration, "m/s²")
        if t.ndim != 1 or a.ndim != 2 or a.shape[1] != t.size or a.shape[0] != len(self.names) or a.shape[0] < 1:
            raise ValueError(
                f"a record needs time_s of shape (n,) and acceleration of shape (axes, n) with one name per axis, got "
                f"{t.shape}, {a.shape} and {len(self.names)} names"
            )
        for name, values in (("time_s", t), ("acceleration", a)):
            if not np.all(np.isfinite(values)):
                raise ValueError(f"{name} holds a value that is not finite")
        if not isinstance(self.vertical, (int, np.integer)) or not 0 <= self.vertical < len(self.names):
            raise ValueError(
                f"vertical must be the index of an axis, 0 to {len(self.names) - 1}, got {show(self.vertical)}"
            )
        problem = _stamp_problem(t, lambda i: f"sample {i}")
        if problem is not None:
            raise ValueError(f"time_s: {problem}")
        object.__setattr__(self, "time_s", t)
        object.__setattr__(self, "acceleration", a)
        object.__setattr__(self, "names", tuple(str(n) for n in self.names))
        object.__setattr__(self, "vertical", int(self.vertical))

    @property
    def duration_s(self) -> float:
        """From the first stamp to the last [s].

        Examples
        --------
        >>> import numpy as np
        >>> from railride.records import make_record
        >>> make_record(np.arange(101) / 100.0, {"z": np.zeros(101)}, vertical="z").duration_s
        1.0
        """
        return float(self.time_s[-1] - self.time_s[0])

    @property
    def median_rate_hz(self) -> float:
        """One over the median interval between stamps [Hz].

        Examples
        --------
        >>> import numpy as np
        >>> from railride.records import make_record
        >>> round(make_record(np.arange(200) / 100.0, {"z": np.zeros(200)}, vertical="z").median_rate_hz, 6)
        100.0
        """
        return float(1.0 / np.median(np.diff(self.time_s)))

    @property
    def jitter(self) -> float:
        """The largest deviation of an interval from the median one, as a share of it.

        Examples
        --------
        >>> import numpy as np
        >>> from railride.records import make_record
        >>> t = np.arange(200) / 100.0
        >>> t[50] += 0.002
        >>> round(make_record(t, {"z": np.zeros(200)}, vertical="z").jitter, 3)
        0.2
        """
        d = np.diff(self.time_s)
        return float(np.max(np.abs(d / np.median(d) - 1)))

    @property
    def horizontal(self) -> tuple[int, ...]:
        """Indices of the horizontal axes: the two others, when the record has three axes; else none.

        Examples
        --------
        >>> import numpy as np
        >>> from railride.records import make_record
        >>> z = np.zeros(200)
        >>> make_record(np.arange(200) / 100.0, {"x": z, "y": z, "z": z + 9.81}).horizontal
        (0, 1)
        """
        if len(self.names) != 3:
            return ()
        return tuple(i for i in range(3) if i != self.vertical)

    @property
    def tilt_deg(self) -> float | None:
        """Angle between the vertical axis and the mean acceleration [°], for three axes with gravity; else None.

        Examples
        --------
        >>> import numpy as np
        >>> from railride.records import make_record
        >>> z = np.zeros(200)
        >>> g = 9.81
        >>> rec = make_record(np.arange(200) / 100.0, {"x": z + g * np.sin(0.05), "y": z, "z": z + g * np.cos(0.05)})
        >>> round(rec.tilt_deg, 3)  # 0.05 rad
        2.865
        """
        mean = self.acceleration.mean(axis=1)
        norm = float(np.linalg.norm(mean))
        if len(self.names) != 3 or norm < GRAVITY_SHARE * GRAVITY:
            return None
        return _tilt_deg(mean, self.vertical)


def _tilt_deg(mean: NDArray[np.float64], vertical: int) -> float:
    """The angle between the mean acceleration (gravity) and the axis ``vertical`` [deg]."""
    norm = float(np.linalg.norm(mean))
    return math.degrees(math.acos(min(1.0, abs(float(mean[vertical])) / norm)))


def vertical_axis(
    names: tuple[str, ...], acceleration: NDArray[np.float64], named: int | None = None
) -> tuple[int, str]:
    """Which axis is vertical, and the rule that says so (the rule of the module docstring).

    Parameters
    ----------
    names : tuple of str
        The axes' column names.
    acceleration : ndarray, shape (k, n)
        Their values [m/s²], as recorded.
    named : int, optional
        The index of an axis named explicitly (``column=``): it is the vertical one.

    Returns
    -------
    index : int
    rule : str
        The rule, in words.

    Raises
    ------
    ValueError
        If the three axes' mean is neither gravity nor about zero (:data:`GRAVITY_TOLERANCE`: not m/s²), the phone
        is tilted by more than :data:`MAX_TILT_DEG`, or no axis carries gravity and none is named ``z``.

    Examples
    --------
    >>> import numpy as np
    >>> from railride.records import vertical_axis
    >>> a = np.array([[0.1, -0.1], [0.0, 0.2], [9.8, 9.82]])
    >>> vertical_axis(("x", "y", "z"), a)[0]
    2
    """
    if named is not None:
        return named, "named explicitly"
    if len(names) == 1:
        return 0, "the only acceleration column"
    mean = acceleration.mean(axis=1)
    norm = float(np.linalg.norm(mean))
    if len(names) == 3 and not (abs(norm / GRAVITY - 1) <= GRAVITY_TOLERANCE or norm <= GRAVITY_TOLERANCE * GRAVITY):
        raise ValueError(
            f"the three axes' mean acceleration is {norm:.3g} m/s², neither gravity ({GRAVITY:.3g} m/s²) nor about "
            "zero (gravity removed by the app): are the values in m/s²?"
        )
    i = int(np.argmax(np.abs(mean)))
    if abs(mean[i]) >= GRAVITY_SHARE * GRAVITY:
        tilt = _tilt_deg(mean, i)
        if tilt > MAX_TILT_DEG:
            raise ValueError(
                f"the phone lies tilted by {tilt:.3g}° (gravity is not along one axis; at most {MAX_TILT_DEG:g}°): "
                "lay it flat, or name the vertical column explicitly (--column) to take it as it is"
            )
        return i, f"it carries gravity ({abs(float(mean[i])):.3g} m/s², tilt {tilt:.1f}°)"
    for j, name in enumerate(names):
        if re.search(r"(?:^|[^a-z])z$", unit_of(name).name.lower()):
            return j, "gravity is removed, and axis z is normal to the phone's screen (vertical when it lies flat)"
    raise ValueError("no axis carries gravity and none is named z: name the vertical column explicitly (--column)")


def _magnitudes(acc: NDArray[np.float64]) -> list[int]:
    """The column equal to the root-sum-square of all the other acceleration columns (their magnitude), if any.

    With gravity on one axis and little on the others, that axis too is close to the root-sum-square of the rest
    (the magnitude among them); the magnitude is the larger of the two at every row, so of the columns that match
    the one with the largest mean is taken."""
    if acc.shape[0] < 3:
        return []
    found = []
    total = np.sum(acc**2, axis=0)
    for j in range(acc.shape[0]):
        rss = np.sqrt(np.maximum(total - acc[j] ** 2, 0.0))
        scale = float(np.sqrt(np.mean(acc[j] ** 2)))
        if scale > 0 and float(np.sqrt(np.mean((acc[j] - rss) ** 2))) <= MAGNITUDE_TOLERANCE * scale:
            found.append(j)
    return [max(found, key=lambda j: float(np.mean(acc[j])))] if found else []


def make_record(
    time_s: ArrayLike,
    accelerations: Mapping[str, ArrayLike],
    *,
    vertical: str | None = None,
    time_name: str = "Time (s)",
    source: str = "arrays",
) -> Record:
    """A :class:`Record` from arrays: the vertical axis chosen by the rule of :func:`vertical_axis`.

    Parameters
    ----------
    time_s : array_like, shape (n,)
        Time stamps [s].
    accelerations : mapping of str to array_like
        Column name -> acceleration [m/s²], each of shape (n,).
    vertical : str, optional
        The name of the vertical axis (else chosen by the rule).
    time_name : str
        The name of the time column (for :func:`record_csv`).
    source : str
        Where the record comes from.

    Returns
    -------
    Record

    Raises
    ------
    TypeError
        If ``accelerations`` is not a mapping of names to arrays.
    ValueError
        If it is empty, ``vertical`` names no axis, the vertical axis cannot be chosen, or the stamps break a rule.

    Examples
    --------
    >>> import numpy as np
    >>> from railride.records import make_record
    >>> t = np.arange(500) / 100.0
    >>> z = np.zeros(500)
    >>> rec = make_record(t, {"Acceleration x (m/s^2)": z, "Acceleration y (m/s^2)": z,
    ...                       "Acceleration z (m/s^2)": z + 9.81})
    >>> rec.names[rec.vertical], rec.vertical_rule
    ('Acceleration z (m/s^2)', 'it carries gravity (9.81 m/s², tilt 0.0°)')
    """
    if not isinstance(accelerations, Mapping) or not accelerations:
        raise TypeError(
            f"accelerations must be a non-empty mapping of column names to arrays, got {show(accelerations)}"
        )
    names = tuple(str(k) for k in accelerations)
    rows = [
        _checks.real_array(f"accelerations[{n!r}]", v, "m/s²")
        for n, v in zip(names, accelerations.values(), strict=True)
    ]
    t = _checks.real_array("time_s", time_s, "s")
    if any(r.shape != t.shape for r in rows):
        raise ValueError(f"every acceleration must have the shape of time_s {t.shape}")
    acc = np.array(rows, dtype=float)
    named = None
    if vertical is not None:
        if vertical not in names:
            raise ValueError(f"vertical = {show(vertical)} names no axis; the axes are {', '.join(names)}")
        named = names.index(vertical)
    if not np.all(np.isfinite(acc)):
        raise ValueError("accelerations hold a value that is not finite")
    index, rule = vertical_axis(names, acc, named)
    return Record(t, acc, names, index, rule, time_name, source)


def read_record(path: str | Path, *, time_column: str | None = None, column: str | None = None) -> Record:
    """Read a phone's or logger's CSV export as it is (the rules of the module docstring).

    Parameters
    ----------
    path : str or Path
        The CSV file.
    time_column : str, optional
        The time column, in seconds (default: the first column whose unit is s).
    column : str, optional
        The vertical acceleration column, in m/s² (default: the rule of :func:`vertical_axis`); the other columns
        in m/s² stay the horizontal axes.

    Returns
    -------
    Record

    Raises
    ------
    TypeError
        If ``path`` is not a path or a column name not a string.
    ValueError
        For a file that cannot be read, is too large, not UTF-8, empty, a header alone, a row that breaks the
        dialect, a value that is not a finite number, a missing or ambiguous column, a vertical axis that cannot be
        chosen, or time stamps that break a rule: one message naming the file, the row and the rule.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from railride.records import read_record
    >>> rows = "\\n".join(f"{i / 100:.2f};0,01;-0,02;9,8{i % 3}" for i in range(1000))
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "phone.csv"
    >>> _ = path.write_text('"Time (s)";"ax (m/s^2)";"ay (m/s^2)";"az (m/s^2)"\\n' + rows + "\\n")
    >>> rec = read_record(path)
    >>> rec.names[rec.vertical], round(rec.median_rate_hz)
    ('az (m/s^2)', 100)
    """
    table = read_table(path, "record")
    t_col = choose_column(table, "--time-column", time_column, _TIME_UNITS, "seconds", set())
    v_col = None if column is None else choose_column(table, "--column", column, _ACCELERATION_UNITS, "m/s^2", {t_col})
    axes = [i for i, c in enumerate(table.columns) if i != t_col and c.unit in _ACCELERATION_UNITS]
    if v_col is not None and v_col not in axes:
        axes.insert(0, v_col)
    if not axes:
        known = ", ".join(repr(c.header) for c in table.columns)
        raise ValueError(
            short(
                f"{table.where}: no column is in m/s^2 (units in brackets, e.g. 'Acceleration z (m/s^2)'); the columns "
                f"are {known}; name the vertical one with --column",
                290,
            )
        )
    values = table.values([t_col, *axes])
    t, acc = values[0], values[1:]
    problem = _stamp_problem(t, lambda i: f"row {i + 2}")
    if problem is not None:
        raise ValueError(f"{table.where}: {problem}")
    magnitude = [j for j in _magnitudes(acc) if axes[j] != v_col]
    keep = [j for j in range(len(axes)) if j not in magnitude]
    names = tuple(table.columns[axes[j]].header for j in keep)
    acc = acc[keep]
    named = None if v_col is None else [axes[j] for j in keep].index(v_col)
    try:
        index, rule = vertical_axis(names, acc, named)
    except ValueError as exc:
        raise ValueError(f"{table.where}: {exc}") from None
    if magnitude:
        rule += f"; {table.columns[axes[magnitude[0]]].header!r} is the magnitude of the others, left out"
    return Record(t, acc, names, index, rule, table.columns[t_col].header, table.where)


def resample_rate(median_rate_hz: float) -> float:
    """The uniform rate a record sampled at ``median_rate_hz`` is resampled to: :data:`RESAMPLE_HZ`, or its smallest
    multiple at or above the record's rate.

    Parameters
    ----------
    median_rate_hz : float
        The record's median rate [Hz].

    Returns
    -------
    float
        The rate [Hz].

    Raises
    ------
    ValueError
        If the rate is not finite and > 0.

    Examples
    --------
    >>> from railride.records import resample_rate
    >>> resample_rate(100.0), resample_rate(400.0), resample_rate(500.0)
    (400.0, 400.0, 800.0)
    """
    rate = _checks.positive_scalar("median_rate_hz", median_rate_hz, "Hz")
    return RESAMPLE_HZ * max(1, math.ceil(rate / RESAMPLE_HZ - 1e-9))


@dataclass(frozen=True)
class Resampled:
    """A record on a uniform grid, each axis's mean (gravity, offset) removed.

    Attributes
    ----------
    fs_hz : float
        The uniform rate [Hz]; sample ``i`` is at ``i / fs_hz`` after the first stamp.
    acceleration : ndarray, shape (k, n)
        The axes, their means removed [m/s²].
    means : ndarray, shape (k,)
        The removed means [m/s²].
    method : str
        How the samples were obtained (:data:`RESAMPLING`, or "used as recorded").

    Examples
    --------
    >>> import numpy as np
    >>> from railride.records import Resampled
    >>> Resampled(400.0, np.zeros((1, 4)), np.zeros(1), "used as recorded").acceleration.shape
    (1, 4)
    """

    fs_hz: float
    acceleration: NDArray[np.float64]
    means: NDArray[np.float64]
    method: str


def resample(record: Record) -> Resampled:
    """Put a record on a uniform grid (:func:`resample_rate`, :data:`RESAMPLING`) and remove each axis's mean.

    Parameters
    ----------
    record : Record

    Returns
    -------
    Resampled

    Raises
    ------
    TypeError
        If ``record`` is not a :class:`Record`.
    ValueError
        If the resampled record would hold more than :data:`MAX_SAMPLES` samples.

    Examples
    --------
    >>> import numpy as np
    >>> from railride.records import make_record, resample
    >>> t = (np.arange(1500) + 0.3 * np.random.default_rng(0).random(1500)) / 150.0  # 150 Hz, jittered
    >>> u = resample(make_record(t, {"z": np.sin(2 * np.pi * t)}, vertical="z"))
    >>> u.fs_hz, bool(np.allclose(u.acceleration[0][:400], np.sin(2 * np.pi * (t[0] + np.arange(400) / 400.0)),
    ...                           atol=1e-4))
    (400.0, True)
    """
    from scipy.interpolate import CubicSpline

    if not isinstance(record, Record):
        raise TypeError(f"record must be a Record, got {type(record).__name__}")
    fs = resample_rate(record.median_rate_hz)
    t = record.time_s - record.time_s[0]
    n = int(math.floor(t[-1] * fs + 1e-9)) + 1
    if n > MAX_SAMPLES:
        raise ValueError(
            f"the record ({record.duration_s:.6g} s) holds {n} samples at {fs:g} Hz, more than the {MAX_SAMPLES} one "
            f"record may hold (memory budget): at most {MAX_SAMPLES / fs:.0f} s; split it"
        )
    uniform = t.size == n and np.max(np.abs(t - np.arange(n) / fs)) <= 1e-6 / fs
    if uniform:
        acc, method = record.acceleration.copy(), "used as recorded (uniform stamps)"
    else:
        grid = np.arange(n) / fs
        acc = np.empty((record.acceleration.shape[0], n))
        for k, axis in enumerate(record.acceleration):  # one axis at a time: the spline's memory once, not thrice
            acc[k] = CubicSpline(t, axis)(grid)
        method = RESAMPLING
    means = acc.mean(axis=1)
    acc -= means[:, None]
    return Resampled(fs, acc, means, method)


def record_csv(record: Record, *, delimiter: str = ",", decimal: str = ".", digits: int = 9) -> str:
    """The record as a phone app exports it (phyphox's layout): a quoted header, then time and axes, one row each.

    Parameters
    ----------
    record : Record
    delimiter : {",", ";", "\\t"}
        The separator.
    decimal : {".", ","}
        The decimal mark (a comma needs a tab or semicolon separator).
    digits : int
        Significant digits of each value (phyphox writes nine).

    Returns
    -------
    str
        The CSV text, ending with a newline.

    Raises
    ------
    TypeError
        If ``digits`` is not a whole number.
    ValueError
        For an unknown separator or decimal mark, a decimal comma with a comma separator, or ``digits`` outside
        1–17.

    Examples
    --------
    >>> import numpy as np
    >>> from railride.records import make_record, record_csv
    >>> rec = make_record(np.arange(200) / 100.0, {"Acceleration z (m/s^2)": np.full(200, 9.81)})
    >>> print(record_csv(rec, delimiter=";", decimal=",")[:52])
    "Time (s)";"Acceleration z (m/s^2)"
    0;9,81
    0,01;9,81
    """
    header = delimiter.join(f'"{n}"' for n in (record.time_name, *record.names))
    return header + "\n" + format_columns([record.time_s, *record.acceleration], delimiter, decimal, digits) + "\n"


# --------------------------------------------------------------------------- a profile
@dataclass(frozen=True)
class Profile:
    """A measured (or synthesised) vertical track profile: distance and irregularity, regular or not.

    Attributes
    ----------
    distance_m : ndarray, shape (n,)
        Distance along the track [m], strictly ascending.
    level_m : ndarray, shape (n,)
        Vertical irregularity [m].
    names : tuple of str
        The column names of distance and level.
    source : str
        Where the profile comes from.

    Raises
    ------
    TypeError
        If the arrays are not real numbers.
    ValueError
        If they differ in shape, hold fewer than 2 points, a value that is not finite, or distances that are
        not strictly ascending.

    Examples
    --------
    >>> import numpy as np
    >>> from railride.records import Profile
    >>> p = Profile(np.arange(5.0), np.zeros(5))
    >>> p.length_m, p.spacing_m
    (4.0, 1.0)
    """

    distance_m: NDArray[np.float64]
    level_m: NDArray[np.float64]
    names: tuple[str, str] = ("Distance (m)", "Irregularity (m)")
    source: str = "arrays"

    def __post_init__(self) -> None:
        x = _checks.real_array("distance_m", self.distance_m, "m")
        z = _checks.real_array("level_m", self.level_m, "m")
        if x.ndim != 1 or x.shape != z.shape or x.size < 2:
            raise ValueError(
                f"a profile needs distance_m and level_m of one shape (n,), n >= 2, got {x.shape}, {z.shape}"
            )
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(z))):
            raise ValueError("a profile holds a value that is not finite")
        problem = _ascending(x, "distance", "m", lambda i: f"point {i}")
        if problem is not None:
            raise ValueError(f"distance_m: {problem}")
        object.__setattr__(self, "distance_m", x)
        object.__setattr__(self, "level_m", z)

    @property
    def length_m(self) -> float:
        """From the first point to the last [m].

        Examples
        --------
        >>> import numpy as np
        >>> from railride.records import Profile
        >>> Profile(np.array([0.0, 0.3, 1.0]), np.zeros(3)).length_m
        1.0
        """
        return float(self.distance_m[-1] - self.distance_m[0])

    @property
    def spacing_m(self) -> float:
        """The median interval between points [m].

        Examples
        --------
        >>> import numpy as np
        >>> from railride.records import Profile
        >>> Profile(np.array([0.0, 0.25, 0.5, 1.0]), np.zeros(4)).spacing_m
        0.25
        """
        return float(np.median(np.diff(self.distance_m)))

    @property
    def longest_interval_m(self) -> float:
        """The longest interval between two points [m].

        Examples
        --------
        >>> import numpy as np
        >>> from railride.records import Profile
        >>> Profile(np.array([0.0, 0.25, 0.5, 1.0]), np.zeros(4)).longest_interval_m
        0.5
        """
        return float(np.max(np.diff(self.distance_m)))


def _ascending(x: NDArray[np.float64], what: str, unit: str, row: Callable[[int], str]) -> str | None:
    d = np.diff(x)
    bad = np.flatnonzero(d <= 0)
    if not bad.size:
        return None
    i = int(bad[0]) + 1
    how = "repeats that of" if d[i - 1] == 0 else f"runs backwards from {x[i - 1]:.6g} {unit} at"
    return f"{row(i)}: the {what} {x[i]:.6g} {unit} {how} {row(i - 1)} (it must be strictly ascending)"


def make_profile(distance_m: ArrayLike, level_m: ArrayLike, *, source: str = "arrays") -> Profile:
    """A :class:`Profile` from arrays (checked as the constructor checks it).

    Parameters
    ----------
    distance_m : array_like
        Distance along the track [m], strictly ascending.
    level_m : array_like
        Vertical irregularity [m].
    source : str
        Where the profile comes from.

    Returns
    -------
    Profile

    Examples
    --------
    >>> import numpy as np
    >>> from railride.records import make_profile
    >>> make_profile(np.arange(3.0), np.zeros(3)).length_m
    2.0
    """
    return Profile(_checks.real_array("distance_m", distance_m, "m"), _checks.real_array("level_m", level_m, "m"),
                   source=source)  # fmt: skip


def read_profile(path: str | Path, *, distance_column: str | None = None, column: str | None = None) -> Profile:
    """Read a measured vertical track profile from a CSV file (the dialect of :func:`read_record`).

    Parameters
    ----------
    path : str or Path
        The CSV file: a distance column in m and a vertical-irregularity column in m or mm.
    distance_column : str, optional
        The distance column (default: the first column in m).
    column : str, optional
        The irregularity column (default: the first other column in m or mm).

    Returns
    -------
    Profile
        Levels in m.

    Raises
    ------
    TypeError
        If ``path`` is not a path or a column name not a string.
    ValueError
        As :func:`read_record` for the dialect and the values; for distances that are not strictly ascending.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from railride.records import read_profile
    >>> rows = "\\n".join(f"{0.25 * i:.2f},{(i % 5) - 2}" for i in range(400))
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "profile.csv"
    >>> _ = path.write_text("Distance (m),Level (mm)\\n" + rows + "\\n")
    >>> p = read_profile(path)
    >>> p.spacing_m, float(p.level_m.max())
    (0.25, 0.002)
    """
    table = read_table(path, "profile")
    x_col = choose_column(table, "distance_column", distance_column, {"m"}, "m", set())
    z_col = choose_column(table, "column", column, _LENGTH_UNITS, "m or mm", {x_col})
    x, z = table.values([x_col, z_col])
    problem = _ascending(x, "distance", "m", lambda i: f"row {i + 2}")
    if problem is not None:
        raise ValueError(f"{table.where}: {problem}")
    scale = _LENGTH_UNITS.get(table.columns[z_col].unit or "m", 1.0)
    names = (table.columns[x_col].header, table.columns[z_col].header)
    return Profile(x, z * scale, names, table.where)


def profile_csv(profile: Profile, *, delimiter: str = ",", decimal: str = ".") -> str:
    """The profile as CSV text: a quoted header ``"Distance (m)","Irregularity (m)"``, then one row per point.

    Parameters
    ----------
    profile : Profile
    delimiter : {",", ";", "\\t"}
        The separator.
    decimal : {".", ","}
        The decimal mark.

    Returns
    -------
    str
        The CSV text (levels in m, nine significant digits), ending with a newline.

    Raises
    ------
    ValueError
        For an unknown separator or decimal mark, or a decimal comma with a comma separator.

    Examples
    --------
    >>> import numpy as np
    >>> from railride.records import Profile, profile_csv
    >>> print(profile_csv(Profile(np.arange(2.0), np.array([0.0, 1e-3]))))
    "Distance (m)","Irregularity (m)"
    0,0
    1,0.001
    <BLANKLINE>
    """
    header = delimiter.join('"' + n + '"' for n in ("Distance (m)", "Irregularity (m)"))
    return header + "\n" + format_columns([profile.distance_m, profile.level_m], delimiter, decimal) + "\n"
