"""Every figure of the paper (and the book's own), drawn from data the library computes.

One module per chapter: :mod:`~railride.figures.model` (Fig. 1),
:mod:`~railride.figures.comfort` (Figs. 2–3), :mod:`~railride.figures.filtering`
(Figs. 4–8), :mod:`~railride.figures.results` (Figs. 9–13) and
:mod:`~railride.figures.trust` (the chapter beyond the paper). Each defines
``figNN_data`` / ``plot_figNN`` pairs (see :mod:`railride.figures.base`) and lists
the paper's figures it reproduces in ``FIGURES``; :data:`PAPER_FIGURES` collects
them for ``python -m railride reproduce``.
"""

from railride.figures import comfort, filtering, model, results, trust
from railride.figures.base import PaperFigure

__all__ = ["PAPER_FIGURES", "BOOK_FIGURES", "PaperFigure"]

PAPER_FIGURES: dict[str, PaperFigure] = dict(
    sorted({**model.FIGURES, **comfort.FIGURES, **filtering.FIGURES, **results.FIGURES}.items())
)
"""Key (``"fig01"`` … ``"fig13"``) -> the reproduced paper figure."""

BOOK_FIGURES: dict[str, PaperFigure] = {
    **model.BOOK_FIGURES,
    **comfort.BOOK_FIGURES,
    **filtering.BOOK_FIGURES,
    **results.BOOK_FIGURES,
    **trust.BOOK_FIGURES,
}
"""Key -> the book's own figures (not in the paper), each drawn from data the library computes."""
