"""The book's one plotting style: light opaque backgrounds, labelled axes with units, paper figure numbers."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

import matplotlib as mpl
import matplotlib.pyplot as plt

__all__ = ["STYLE", "POINT_COLORS", "house_style", "apply_house_style", "paper_figure"]

STYLE = {
    "figure.facecolor": "white",
    "axes.facecolor": "white",
    "savefig.facecolor": "white",
    "savefig.transparent": False,
    "figure.figsize": (7.0, 3.6),
    "figure.dpi": 100,
    "axes.grid": True,
    "grid.color": "0.85",
    "grid.linewidth": 0.6,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.prop_cycle": mpl.cycler(color=["#1f5a99", "#c0392b", "#2e8b57", "#8e44ad", "#d68910", "#566573"]),
    "font.size": 10,
    "axes.titlesize": 10,
    "legend.fontsize": 9,
    "legend.frameon": False,
    "lines.linewidth": 1.4,
}
"""rcParams of the house style."""

POINT_COLORS = {"C": "#1f5a99", "B1": "#c0392b", "B2": "#2e8b57"}
"""One colour per carbody reference point, used by every figure."""


def apply_house_style() -> None:
    """Set the house style (:data:`STYLE`) for the rest of the session (notebooks call this once).

    Examples
    --------
    >>> import matplotlib as mpl
    >>> with mpl.rc_context():  # undone at the end of the block
    ...     apply_house_style()
    ...     mpl.rcParams["axes.spines.top"], mpl.rcParams["figure.facecolor"]
    (False, 'white')
    """
    mpl.rcParams.update(STYLE)


@contextmanager
def house_style() -> Iterator[None]:
    """The house style inside a ``with`` block only.

    Yields
    ------
    None
        The style (:data:`STYLE`) holds until the block ends; the previous rcParams return after it.

    Examples
    --------
    >>> import matplotlib as mpl
    >>> with house_style():
    ...     mpl.rcParams["figure.figsize"]
    [7.0, 3.6]
    """
    with mpl.rc_context(STYLE):
        yield


def paper_figure(number: int | str, nrows: int = 1, ncols: int = 1, **kwargs):
    """A new figure tagged with the paper's figure number (``fig.railride_paper_figure``).

    Parameters
    ----------
    number : int or str
        The paper's figure number (stored as a string).
    nrows, ncols : int
        Grid of axes, as for :func:`matplotlib.pyplot.subplots`.
    **kwargs
        Passed on to :func:`matplotlib.pyplot.subplots` (not ``layout``, which is ``"constrained"``).

    Returns
    -------
    fig : matplotlib.figure.Figure
    axes : matplotlib.axes.Axes or ndarray of Axes
        As :func:`matplotlib.pyplot.subplots` returns them.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, axes = paper_figure(12, ncols=3)
    >>> fig.railride_paper_figure, axes.shape
    ('12', (3,))
    >>> plt.close(fig)
    """
    fig, axes = plt.subplots(nrows, ncols, layout="constrained", **kwargs)
    fig.railride_paper_figure = str(number)
    return fig, axes
