"""The contract between the library's figure functions, the book and ``python -m railride reproduce``.

Each paper figure ``N`` has a compute function ``figNN_data(vehicle, ...)`` returning
a small frozen dataclass (the data behind the figure, with a ``columns()`` method
giving equal-length columns for a CSV file) and a plot function ``plot_figNN(data)``
returning a :class:`matplotlib.figure.Figure` (the compute/plot split of
python-control's ``*_response`` / ``*_plot``). The book's chapters and the
``reproduce`` command call the same pair, so the two cannot drift apart.
"""

from __future__ import annotations

import csv
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from railride.vehicle import Vehicle

__all__ = ["FigureData", "PaperFigure", "write_csv", "markdown_table"]


class FigureData(Protocol):
    """The data behind one figure: any object with a ``columns()`` method.

    The compute function ``figNN_data`` of each paper figure returns one (a
    small frozen dataclass); :func:`write_csv` writes its columns.
    """

    def columns(self) -> Mapping[str, ArrayLike]:
        """Equal-length columns (name -> values) for a CSV file, units in the names (``f_hz``, ``psd_...``).

        Returns
        -------
        mapping of str to array_like
            Columns of equal length, in the order they are written.
        """
        ...


@dataclass(frozen=True)
class PaperFigure:
    """One reproduced figure of the paper: its key (``"fig09"``), title, compute and plot functions.

    Attributes
    ----------
    key : str
        ``"figNN"``, two digits: the file stem of ``python -m railride reproduce``.
    title : str
        The paper's caption, shortened.
    data : callable
        ``data(vehicle)`` computes the :class:`FigureData` behind the figure.
    plot : callable
        ``plot(data)`` draws it and returns a :class:`matplotlib.figure.Figure`.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> import railride as rr
    >>> from railride.sensitivity import comfort_sweep
    >>> def data(vehicle):
    ...     return comfort_sweep(vehicle, "bending_damping_ratio", [0.01, 0.03])
    >>> def plot(sweep):
    ...     fig, ax = plt.subplots()
    ...     ax.plot(sweep.values, sweep.n_mv)
    ...     return fig
    >>> item = PaperFigure("fig99", "N_MVZ against the bending damping ratio", data, plot)
    >>> plt.close(item.plot(item.data(rr.PAPER_VEHICLE)))
    """

    key: str
    title: str
    data: Callable[[Vehicle], FigureData]
    plot: Callable[[Any], Any]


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

    Examples
    --------
    >>> import pathlib, tempfile
    >>> with tempfile.TemporaryDirectory() as tmp:
    ...     path = pathlib.Path(tmp, "psd.csv")
    ...     write_csv({"f_hz": [0.5, 1.0], "psd": [1 / 3, 2e-7]}, path)
    ...     print(path.read_text(encoding="utf-8"), end="")
    f_hz,psd
    0.5,0.3333333333
    1,2e-07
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
    with open(path, "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh, lineterminator="\n")
        writer.writerow(list(cols))
        writer.writerows(zip(*(_cells(v) for v in cols.values()), strict=True))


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

    Examples
    --------
    >>> print(markdown_table({"point": ["C", "B1"], "N_MV": [1.9205633148, 1.86]}), end="")
    | point | N_MV |
    |---|---|
    | C | 1.920563315 |
    | B1 | 1.86 |
    """
    cols = {k: list(np.asarray(v, dtype=object).ravel()) for k, v in columns.items()}
    head = "| " + " | ".join(cols) + " |"
    rule = "|" + "|".join("---" for _ in cols) + "|"
    rows = [
        "| " + " | ".join(_cell(x).replace("|", "\\|") for x in row) + " |" for row in zip(*cols.values(), strict=True)
    ]
    return "\n".join([head, rule, *rows]) + "\n"
