"""Figures of the book's filtering chapter (compute/plot pairs, see :mod:`railride.figures.base`)."""

from __future__ import annotations

from railride.figures.base import PaperFigure

__all__ = ["FIGURES"]

FIGURES: dict[str, PaperFigure] = {}
"""The paper's figures this module reproduces, by key (``"figNN"``)."""
