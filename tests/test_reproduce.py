"""``railride reproduce`` writes every paper figure and table from the same functions as the book, reproducibly."""

from __future__ import annotations

import csv
import json

import pytest

from railride.figures import PAPER_FIGURES
from railride.paper import PAPER_ITEMS

FIGURE_KEYS = [f"fig{int(k.split('-')[1]):02d}" for k in PAPER_ITEMS if k.startswith("fig-")]


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    from railride.cli import main

    out = [tmp_path_factory.mktemp("rep") / "out", tmp_path_factory.mktemp("rep") / "out"]
    for o in out:
        assert main(["reproduce", "--out", str(o)]) == 0
    return out


def test_every_paper_figure_is_registered_for_the_export():
    assert sorted(PAPER_FIGURES) == sorted(FIGURE_KEYS)


def test_reproduce_writes_png_pdf_and_csv_of_every_figure_and_csv_and_markdown_of_the_tables(two_runs):
    names = {p.name for p in two_runs[0].iterdir()}
    for key in FIGURE_KEYS:
        assert {f"{key}.png", f"{key}.pdf", f"{key}.csv"} <= names, key
    for table in ("table01", "table02", "scorecard"):
        assert {f"{table}.csv", f"{table}.md"} <= names, table
    assert all((two_runs[0] / n).stat().st_size > 0 for n in names)


def test_two_runs_give_byte_identical_csv_and_markdown(two_runs):
    first, second = two_runs
    for path in sorted(first.glob("*.csv")) + sorted(first.glob("*.md")):
        assert path.read_bytes() == (second / path.name).read_bytes(), path.name


def test_figure_csv_equals_the_data_the_book_plots(two_runs):
    from railride import PAPER_VEHICLE

    data = PAPER_FIGURES["fig12"].data(PAPER_VEHICLE)
    with open(two_runs[0] / "fig12.csv", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    cols = data.columns()
    assert list(rows[0]) == list(cols)
    first = next(iter(cols))
    assert len(rows) == len(cols[first])
    assert float(rows[-1][first]) == pytest.approx(float(list(cols[first])[-1]), rel=1e-9)


def test_scorecard_of_another_vehicle_says_the_paper_does_not_apply(tmp_path):
    from railride.cli import main

    vehicle = tmp_path / "v.toml"
    vehicle.write_text("carbody_mass = 40800.0\n")
    out = tmp_path / "out"
    assert main(["reproduce", "--out", str(out), "--vehicle", str(vehicle), "--json"]) == 0
    with open(out / "scorecard.csv", encoding="utf-8") as fh:
        verdicts = {row["verdict"] for row in csv.DictReader(fh)}
    assert verdicts == {"paper's value does not apply (not the vehicle of Table 1)"}


def test_reproduce_refuses_an_output_path_that_is_a_file(tmp_path, capsys):
    from railride.cli import main

    target = tmp_path / "a_file"
    target.write_text("x")
    with pytest.raises(SystemExit) as exc:
        main(["reproduce", "--out", str(target)])
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("railride: error: output folder")


def test_reproduce_json_lists_the_files(tmp_path, capsys):
    from railride.cli import main

    assert main(["reproduce", "--out", str(tmp_path / "o"), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert "fig13.pdf" in doc["files"] and "scorecard.md" in doc["files"]
