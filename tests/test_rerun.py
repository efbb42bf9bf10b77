"""Every chapter re-runs to the end on vehicles other than the paper's, and follows the vehicle it is given.

Each chapter notebook's first code cell is tagged ``parameters`` (papermill) and
holds ``vehicle_file``. Here every chapter is executed through papermill, from
the repository root as a student would, on two vehicles that are not Table 1:
``stiff_carbody.toml`` (a different bending frequency) and ``heavy_damped.toml``
(different masses and damping). The results chapter's 250 km/h table must equal
what the command line prints for the same vehicle file.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
CHAPTERS = sorted((ROOT / "book").glob("*.ipynb"))
VEHICLES = sorted((ROOT / "tests" / "data" / "vehicles").glob("*.toml"))
NOT_APPLICABLE = ("paper's values do not apply", "Not applicable to this vehicle")


def _glued(nb) -> dict[str, str]:
    """Glue key -> text/plain of the value, read from the executed notebook's outputs."""
    out = {}
    for cell in nb.cells:
        for o in cell.get("outputs", []):
            name = o.get("metadata", {}).get("scrapbook", {}).get("name")
            if name:  # myst-nb stores the value under a papermill.record MIME type ending in text/plain
                data = o.get("data", {})
                out[name] = next((v for k, v in data.items() if k.endswith("text/plain")), "")
    return out


def _text(nb) -> str:
    parts = []
    for cell in nb.cells:
        for o in cell.get("outputs", []):
            parts.append(o.get("text", ""))
            parts.append(o.get("data", {}).get("text/plain", ""))
    return "\n".join(parts)


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    """Run each (chapter, vehicle) once, lazily; the executed notebook by key."""
    import papermill as pm

    cache = {}

    def run(chapter: Path, vehicle: Path):
        key = (chapter.stem, vehicle.stem)
        if key not in cache:
            out = tmp_path_factory.mktemp("rerun") / f"{chapter.stem}-{vehicle.stem}.ipynb"
            pm.execute_notebook(
                str(chapter),
                str(out),
                parameters={"vehicle_file": str(vehicle.relative_to(ROOT))},
                cwd=str(ROOT),
                kernel_name="python3",
                progress_bar=False,
                log_output=False,
            )
            cache[key] = nbformat.read(out, as_version=4)
        return cache[key]

    return run


def test_there_are_chapters_and_test_vehicles():
    assert len(CHAPTERS) >= 5 and len(VEHICLES) >= 2


@pytest.mark.parametrize("chapter", CHAPTERS, ids=[c.stem for c in CHAPTERS])
def test_chapter_starts_with_a_parameters_cell_holding_vehicle_file(chapter):
    nb = nbformat.read(chapter, as_version=4)
    first = next(c for c in nb.cells if c.cell_type == "code")
    assert "parameters" in first.metadata.get("tags", []), f"{chapter.name}: first code cell is not tagged parameters"
    assert "vehicle_file = None" in first.source


@pytest.mark.parametrize("vehicle", VEHICLES, ids=[v.stem for v in VEHICLES])
@pytest.mark.parametrize("chapter", CHAPTERS, ids=[c.stem for c in CHAPTERS])
def test_chapter_runs_to_the_end_on_another_vehicle_and_says_the_paper_does_not_apply(executed, chapter, vehicle):
    nb = executed(chapter, vehicle)
    text = _text(nb)
    assert "Traceback" not in text
    uses_paper_values = "compare_with_paper" in chapter.read_text() or "scorecard_columns" in chapter.read_text()
    if uses_paper_values:
        assert any(phrase in text for phrase in NOT_APPLICABLE), (
            f"{chapter.name} compares with the paper but never says that the paper's values do not apply"
        )
    assert "Table 1 with" in text or "vehicle other than the paper" in text, "the chapter does not name its vehicle"


@pytest.mark.parametrize("vehicle", VEHICLES, ids=[v.stem for v in VEHICLES])
def test_results_250_kmh_table_equals_the_command_line(executed, vehicle):
    nb = executed(ROOT / "book" / "results.ipynb", vehicle)
    glued = _glued(nb)
    cli = subprocess.run(
        [sys.executable, "-m", "railride", "comfort", "--speed", "250", "--vehicle", str(vehicle), "--json"],
        capture_output=True,
        text=True,
        check=True,
        cwd=ROOT,
    )
    expected = json.loads(cli.stdout)["N_MV"]
    for point in ("C", "B1", "B2"):
        ours = float(glued[f"results_nmv250_{point}"])
        assert ours == pytest.approx(expected[point], rel=1e-12), point
