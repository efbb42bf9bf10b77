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
from numpy.typing import ArrayLike

from railride.vehicle import Vehicle

__all__ = ["FigureData", "PaperFigure", "write_csv", "markdown_table"]


class FigureData(Protocol):
    """The data behind one figure."""

    def columns(self) -> Mapping[str, ArrayLike]:
        """Equal-length columns (name -> values) for a CSV file, units in the names (``f_hz``, ``psd_...``)."""
        ...


@dataclass(frozen=True)
class PaperFigure:
    """One reproduced figure of the paper: its key (``"fig09"``), title, compute and plot functions."""

    key: str
    title: str
    data: Callable[[Vehicle], FigureData]
    plot: Callable[[Any], Any]


def _cell(value: Any) -> str:
    if isinstance(value, (float, np.floating)):
        return f"{float(value):.10g}"
    return str(value)


def write_csv(columns: Mapping[str, ArrayLike], path: str | Path) -> None:
    """Write equal-length ``columns`` to ``path`` as CSV, floats with 10 significant digits (byte-identical reruns).

    Raises
    ------
    ValueError
        If the columns are empty or of different lengths, or a number is not finite.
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
        for row in zip(*cols.values(), strict=True):
            writer.writerow([_cell(x) for x in row])


def markdown_table(columns: Mapping[str, ArrayLike]) -> str:
    """Equal-length ``columns`` as a GitHub-flavoured Markdown table (values formatted like :func:`write_csv`)."""
    cols = {k: list(np.asarray(v, dtype=object).ravel()) for k, v in columns.items()}
    head = "| " + " | ".join(cols) + " |"
    rule = "|" + "|".join("---" for _ in cols) + "|"
    rows = [
        "| " + " | ".join(_cell(x).replace("|", "\\|") for x in row) + " |"
        for row in zip(*cols.values(), strict=True)
    ]
    return "\n".join([head, rule, *rows]) + "\n"
