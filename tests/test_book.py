"""The book: every figure and table of the paper has a reproducing cell, and notebooks are stored executed."""

import json
import re
from pathlib import Path

import pytest

from railride.paper import PAPER_ITEMS

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "book").glob("*.ipynb"))
TOC = (ROOT / "_toc.yml").read_text()


def _cells(path):
    return json.loads(path.read_text())["cells"]


def _source(cell):
    return "".join(cell["source"]) if isinstance(cell["source"], list) else cell["source"]


def _glued():
    """Glue key -> notebooks, read from the stored outputs (what the executed cells actually glued)."""
    keys = {}
    for nb in NOTEBOOKS:
        for cell in _cells(nb):
            for out in cell.get("outputs", []):
                name = out.get("metadata", {}).get("scrapbook", {}).get("name")
                if name:
                    keys.setdefault(name, []).append(nb.name)
    return keys


def _figure_directives():
    found = set()
    for nb in NOTEBOOKS:
        for cell in _cells(nb):
            if cell["cell_type"] == "markdown":
                found |= set(re.findall(r"```\{glue:figure\}\s+([\w-]+)", _source(cell)))
    return found


def _shown_items():
    """Paper item (``fig-9``, ``table-1``) -> notebooks whose executed cells show it with its caption.

    A figure: a code cell named by its ``mystnb.figure.name`` metadata that stores an image, followed by its
    caption (the next Markdown cell, or the cell's own Markdown output) starting with "**Fig. N.**". A table: a
    Markdown cell holding the caption "**Table N.**" and the label ``(table-N)=``, followed by a code cell that
    stores an HTML table.
    """
    shown = {}
    for nb in NOTEBOOKS:
        cells = _cells(nb)
        for i, cell in enumerate(cells):
            after = cells[i + 1] if i + 1 < len(cells) else None
            if cell["cell_type"] == "code":
                name = cell.get("metadata", {}).get("mystnb", {}).get("figure", {}).get("name", "")
                if not name.startswith("fig-"):
                    continue
                images = [o for o in cell.get("outputs", []) if "image/png" in o.get("data", {})]
                caption = f"**Fig. {name.split('-')[1]}.**"
                texts = [_source(after)] if after and after["cell_type"] == "markdown" else []
                texts += [
                    "".join(o["data"]["text/markdown"])
                    for o in (after or {}).get("outputs", [])
                    if "text/markdown" in o.get("data", {})
                ]
                if images and any(t.lstrip().startswith(caption) for t in texts):
                    shown.setdefault(name, []).append(nb.name)
            else:
                for number in re.findall(r"\(table-(\d+)\)=", _source(cell)):
                    tables = [
                        o
                        for o in (after or {}).get("outputs", [])
                        if "<table" in "".join(o.get("data", {}).get("text/html", ""))
                    ]
                    if f"**Table {number}.**" in _source(cell) and tables:
                        shown.setdefault(f"table-{number}", []).append(nb.name)
    return shown


@pytest.mark.parametrize("item", sorted(PAPER_ITEMS))
def test_every_paper_figure_and_table_is_reproduced_once_and_captioned(item):
    shown = _shown_items()
    glued = _glued()  # chapters not yet rewritten still glue their figures
    if item in glued and item not in shown:
        assert len(glued[item]) == 1, f"{item} is glued more than once: {glued[item]}"
        assert item in _figure_directives(), f"{item} is glued but never shown with a {{glue:figure}} caption"
        return
    assert item in shown, f"{item} ({PAPER_ITEMS[item]}) is not shown with its caption by any notebook"
    assert len(shown[item]) == 1, f"{item} is shown more than once: {shown[item]}"


def test_every_chapter_notebook_is_in_the_table_of_contents():
    assert NOTEBOOKS
    for nb in NOTEBOOKS:
        assert f"book/{nb.stem}" in TOC


@pytest.mark.parametrize("nb", NOTEBOOKS, ids=[n.name for n in NOTEBOOKS])
def test_notebook_is_stored_executed_without_errors_or_stderr(nb):
    for i, cell in enumerate(_cells(nb)):
        if cell["cell_type"] != "code":
            continue
        assert cell["execution_count"] is not None, f"cell {i} was never executed"
        for out in cell["outputs"]:
            assert out["output_type"] != "error", f"cell {i} stores an error"
            assert out.get("name") != "stderr", f"cell {i} stores stderr output"


@pytest.mark.parametrize("nb", NOTEBOOKS, ids=[n.name for n in NOTEBOOKS])
def test_notebook_outputs_carry_no_machine_specific_text(nb):
    text = nb.read_text()
    assert "/work/" not in text and "/home/" not in text and "/tmp/" not in text
    assert not re.search(r"at 0x[0-9a-f]{6,}", text)
    assert not re.search(r"\d{4}-\d{2}-\d{2}T\d{2}:\d{2}", text), "timestamps stored in the notebook"


SOURCES = sorted(p for p in (ROOT / "book").glob("*.md") if p.read_text(encoding="utf-8").startswith("---\njupytext:"))


def _cell_key(cell):
    tags = tuple(cell.get("metadata", {}).get("tags", []))
    return (cell["cell_type"], _source(cell).strip(), tags)


def test_every_chapter_has_a_text_source_and_an_executed_notebook():
    assert {p.stem for p in SOURCES} == {p.stem for p in NOTEBOOKS}


@pytest.mark.parametrize("src", SOURCES, ids=[p.name for p in SOURCES])
def test_executed_notebook_has_the_cells_of_its_text_source(src):
    import jupytext

    text = jupytext.read(src)
    stored = json.loads(src.with_suffix(".ipynb").read_text())
    want = [_cell_key(c) for c in text.cells]
    got = [_cell_key(c) for c in stored["cells"]]
    assert got == want, f"{src.with_suffix('.ipynb').name} is stale: run tools/run_notebooks.py {src.stem}"
