"""Regenerate the book's executed notebooks from their text sources.

Usage: python tools/run_notebooks.py [CHAPTER ...]   (default: every MyST notebook under book/)

Each chapter's source is the MyST Markdown file ``book/CHAPTER.md`` (a jupytext
notebook, reviewed as a diff); the executed ``book/CHAPTER.ipynb`` beside it is
derived from it here: read with jupytext, executed in a fresh kernel from the
``book/`` folder, written without timing metadata. nbval, the download button,
papermill and students use the ``.ipynb``; ``tests/test_book.py`` fails when the
two disagree. The wall time of each chapter is printed (the README's timing
table comes from this output).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import jupytext
import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
BOOK = ROOT / "book"


def chapter_sources() -> list[Path]:
    """The MyST notebooks of the book (Markdown files with a jupytext header)."""
    return sorted(p for p in BOOK.glob("*.md") if p.read_text(encoding="utf-8").startswith("---\njupytext:"))


def _merged_streams(outputs: list) -> list:
    """Adjacent stream outputs of one name joined: how the kernel chunks a cell's prints is timing, not content."""
    merged: list = []
    for out in outputs:
        last = merged[-1] if merged else None
        if out.output_type == "stream" and last is not None and last.output_type == "stream" and last.name == out.name:
            merged[-1].text += out.text
        else:
            merged.append(out)
    return merged


def run(source: Path) -> float:
    """Execute ``source`` (a ``.md`` notebook) and write the ``.ipynb`` beside it; return the wall time [s]."""
    nb = jupytext.read(source)
    for i, cell in enumerate(nb.cells):  # jupytext draws random ids: make them deterministic before executing
        cell.id = f"cell-{i:03d}"
    start = time.perf_counter()
    client = NotebookClient(
        nb, timeout=600, kernel_name="python3", record_timing=False, resources={"metadata": {"path": str(BOOK)}}
    )
    client.execute()
    elapsed = time.perf_counter() - start
    for cell in nb.cells:  # no dates in the stored notebook: diffs show what changed
        cell.metadata.pop("execution", None)
        if cell.cell_type == "code":
            cell.outputs = _merged_streams(cell.outputs)
    nb.metadata.get("jupytext", {}).pop("text_representation", None)
    nbformat.write(nb, source.with_suffix(".ipynb"))
    return elapsed


def main(argv: list[str]) -> int:
    names = [Path(a).stem for a in argv]
    sources = [BOOK / f"{n}.md" for n in names] if names else chapter_sources()
    total = 0.0
    for source in sources:
        elapsed = run(source)
        total += elapsed
        print(f"{source.stem:32s} {elapsed:6.1f} s")
    print(f"{'total':32s} {total:6.1f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
