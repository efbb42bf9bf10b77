"""Every reproduced figure and table of the paper, written to a folder without Jupyter.

``python -m railride reproduce --out DIR [--vehicle FILE]`` calls :func:`reproduce_all`.
For each paper figure it calls the same compute and plot functions as the book
(:data:`railride.figures.PAPER_FIGURES`), so the export and the book cannot drift
apart, and writes ``figNN.png``, ``figNN.pdf`` and the data behind it,
``figNN.csv``; Tables 1 and 2 and the reproduction scorecard go to ``table01``,
``table02`` and ``scorecard`` as CSV and Markdown. CSV files are byte-identical
from one run to the next.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path

from railride.vehicle import PAPER_VEHICLE, Vehicle, checked_vehicle

__all__ = ["reproduce_all"]


def _writers(vehicle: Vehicle) -> list[Callable[[Path], list[Path]]]:
    """One writer per item, in order; a writer takes the output folder and returns the files it wrote."""
    import matplotlib.pyplot as plt

    from railride.figures import PAPER_FIGURES
    from railride.figures.base import markdown_table, write_csv
    from railride.figures.comfort import table2_columns
    from railride.figures.model import table1_columns
    from railride.paper import scorecard_columns
    from railride.plotting import house_style

    def figure(key: str) -> Callable[[Path], list[Path]]:
        item = PAPER_FIGURES[key]

        def write(out: Path) -> list[Path]:
            with house_style():
                data = item.data(vehicle)
                fig = item.plot(data)
                paths = [out / f"{key}.png", out / f"{key}.pdf", out / f"{key}.csv"]
                fig.savefig(paths[0], dpi=150, metadata={"Software": None})
                fig.savefig(paths[1], metadata={"CreationDate": None, "Producer": None, "Creator": None})
                plt.close(fig)
            write_csv(data.columns(), paths[2])
            return paths

        return write

    def table(name: str, columns: Callable[[], dict]) -> Callable[[Path], list[Path]]:
        def write(out: Path) -> list[Path]:
            cols = columns()
            paths = [out / f"{name}.csv", out / f"{name}.md"]
            write_csv(cols, paths[0])
            paths[1].write_text(markdown_table(cols), encoding="utf-8")
            return paths

        return write

    return [figure(key) for key in PAPER_FIGURES] + [
        table("table01", lambda: table1_columns(vehicle)),
        table("table02", table2_columns),
        table("scorecard", lambda: scorecard_columns(vehicle)),
    ]


def reproduce_all(out_dir: str | Path, vehicle: Vehicle = PAPER_VEHICLE, *, progress: bool | None = None) -> list[Path]:
    """Write every reproduced figure (PNG, PDF, CSV) and table (CSV, Markdown) of the paper into ``out_dir``.

    Parameters
    ----------
    out_dir : str or Path
        Output folder; created if missing (its parent must exist).
    vehicle : Vehicle
        The vehicle to compute for. For a vehicle other than Table 1 the
        scorecard's verdict column says that the paper's values do not apply.
    progress : bool, optional
        Show a progress bar on stderr; by default only when stderr is a terminal.

    Returns
    -------
    list of Path
        The files written, in order.

    Raises
    ------
    ValueError
        If ``out_dir`` exists and is not a folder, or its parent does not exist.
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.

    Examples
    --------
    Skipped as a doctest: it writes every figure and table, which takes several seconds.

    >>> import tempfile
    >>> files = reproduce_all(tempfile.mkdtemp(), progress=False)  # doctest: +SKIP
    >>> sorted(p.name for p in files)[:3]  # doctest: +SKIP
    ['fig01.csv', 'fig01.pdf', 'fig01.png']
    """
    from tqdm import tqdm

    checked_vehicle("vehicle", vehicle)
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise ValueError(f"output folder {out} exists and is not a folder")
    if not out.parent.is_dir():
        raise ValueError(f"cannot create output folder {out}: its parent {out.parent} does not exist")
    out.mkdir(exist_ok=True)
    show = sys.stderr.isatty() if progress is None else progress
    written: list[Path] = []
    for write in tqdm(_writers(vehicle), desc="reproducing", unit="item", disable=not show, file=sys.stderr):
        written += write(out)
    return written
