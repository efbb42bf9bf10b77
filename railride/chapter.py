"""What every chapter of the book does first and last: its vehicle, its shared style, its glued numbers.

The book's chapters are notebooks whose first code cell (tagged ``parameters``,
the papermill convention) names their inputs, at least ``vehicle_file``: a
JSON/TOML override file in the format of the command line's ``--vehicle``, or
``None`` for the paper's Table 1. The functions here turn those parameters
into a vehicle, say in words which vehicle a chapter runs, glue the numbers
the prose quotes (one dict per section) and compare with the paper only where
the paper's values apply: to the vehicle of Table 1.

Nothing here is physics; it keeps the notebooks short and uniform.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from railride.formatting import sig, significant
from railride.paper import NOT_APPLICABLE, Comparison, assert_reproduced, published_values, reproduce
from railride.vehicle import PAPER_VEHICLE, Vehicle, checked_vehicle, vehicle_from_file

__all__ = [
    "SHOW_DPI",
    "say",
    "show",
    "claims_table",
    "claims_notes",
    "setup",
    "chapter_vehicle",
    "is_paper_vehicle",
    "vehicle_changes",
    "describe_vehicle",
    "GLUED_DIGITS",
    "glue_values",
    "compare_with_paper",
    "html_table",
]


def say(text: str) -> Any:
    """Prose with computed numbers, shown as the output of the cell that computes them (Markdown).

    The chapters print every number a reader sees where it is computed: a cell
    ends with ``chapter.say(f"...")`` and its output is the sentence, rendered as
    Markdown in the HTML book and in JupyterLab alike (bold, lists, ``$math$``;
    no MyST roles, which only the book's Markdown cells understand). Format the
    numbers with :mod:`railride.formatting`, at the precision they mean.

    Parameters
    ----------
    text : str
        Markdown; surrounding blank lines and the common indentation are removed.

    Returns
    -------
    IPython.display.Markdown

    Raises
    ------
    TypeError
        If ``text`` is not a string.
    ValueError
        If ``text`` is empty, or holds a MyST role or directive (it would show raw in JupyterLab).

    Examples
    --------
    >>> say("The bounce frequency is **1.17 Hz**.").data
    'The bounce frequency is **1.17 Hz**.'
    """
    import re
    import textwrap

    from IPython.display import Markdown

    if not isinstance(text, str):
        raise TypeError(f"say() takes Markdown text, got {type(text).__name__}")
    body = textwrap.dedent(text).strip()
    if not body:
        raise ValueError("say() needs some text")
    if re.search(r"\{[a-z:-]+\}`|```\{", body):
        raise ValueError(f"say() text holds a MyST role or directive, which JupyterLab shows raw: {body[:60]!r}")
    return Markdown(body)


SHOW_DPI = 150
"""Resolution of the figures the chapters show [dpi]: drawn at 1.5 times the 100 dpi they are laid out at, so they
stay sharp on high-density screens (displayed at the layout's width)."""


def show(fig: Any) -> Any:
    """Show a matplotlib figure once, in the cell that makes it, as a PNG image at the book's layout width.

    The image does not depend on the notebook's matplotlib backend (nothing is registered
    with pyplot), so it is the same in the HTML book, in JupyterLab and under papermill.

    Parameters
    ----------
    fig : matplotlib.figure.Figure

    Returns
    -------
    None
        The image is displayed (``IPython.display.display``), not returned.

    Raises
    ------
    TypeError
        If ``fig`` is not a matplotlib figure.

    Examples
    --------
    >>> from railride.plotting import paper_figure
    >>> fig, ax = paper_figure("example")
    >>> show(fig)  # doctest: +SKIP
    """
    import io

    from IPython.display import Image, display
    from matplotlib.figure import Figure

    if not isinstance(fig, Figure):
        raise TypeError(f"show() takes a matplotlib Figure, got {type(fig).__name__}")
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=SHOW_DPI, bbox_inches="tight", metadata={"Software": None})
    png = buffer.getvalue()
    display(Image(data=png, format="png", width=int(round(_png_width(png) * fig.dpi / SHOW_DPI))))
    return None


def _png_width(png: bytes) -> int:
    return int.from_bytes(png[16:20], "big")  # the IHDR chunk: width, then height, as 4-byte integers


def claims_table(verdicts: Any, *, where: bool = False) -> Any:
    """The verdicts on some claims as a table for the book: the claim, the paper's value, ours and the verdict.

    Parameters
    ----------
    verdicts : iterable of railride.claims.Verdict
        From :func:`railride.claims.evaluate`.
    where : bool
        Add a column saying where in the paper each claim stands.

    Returns
    -------
    IPython.display.HTML
        A table without an index column (see :func:`html_table`).

    Raises
    ------
    ValueError
        If there are no verdicts.

    Examples
    --------
    >>> from railride import claims
    >>> t = claims_table(claims.evaluate(ids=["f-bounce"]))
    >>> "<td>1.175 Hz</td>" in t.data
    True
    """
    vs = list(verdicts)
    if not vs:
        raise ValueError("claims_table needs at least one verdict")
    columns: dict[str, list[str]] = {"claim": [v.claim.statement for v in vs]}
    if where:
        columns["where in the paper"] = [v.claim.where for v in vs]
    columns |= {
        "paper": [v.paper for v in vs],
        "ours": [v.ours for v in vs],
        "verdict": [v.text for v in vs],
    }
    return html_table(columns)


def claims_notes(verdicts: Any) -> Any:
    """The recorded notes and modelling assumptions behind some verdicts, as a Markdown list (empty if none).

    Parameters
    ----------
    verdicts : iterable of railride.claims.Verdict

    Returns
    -------
    IPython.display.Markdown
        One item per claim with a note (for the paper's vehicle), then one per modelling assumption.

    Examples
    --------
    >>> from railride import claims
    >>> print(claims_notes(claims.evaluate(ids=["v-eq30-pitch"])).data)
    - *Eq. (30) at the pitch frequency does not exceed 65 km/h, its largest velocity set aside*: ...
    """
    from IPython.display import Markdown

    vs = list(verdicts)
    lines = [f"- *{v.claim.statement}*: {v.note}" for v in vs if v.note]
    assumed: dict[str, list[str]] = {}
    for v in vs:
        if v.claim.assumes:
            assumed.setdefault(v.claim.assumes, []).append(v.claim.statement)
    lines += [f"- Assumed, not in the paper: {a} (for {len(s)} of these claims)." for a, s in assumed.items()]
    return Markdown("\n".join(lines) if lines else "No notes.")


def setup() -> None:
    """Show every table cell in full (no "..." truncation) in the chapters that still print DataFrames.

    Transitional: the figures keep their style in a context (:func:`railride.plotting.styled`), so nothing
    else is set.

    Examples
    --------
    >>> import pandas as pd
    >>> with pd.option_context("display.max_colwidth", 50):
    ...     setup()
    ...     pd.get_option("display.max_colwidth") is None
    True
    """
    import pandas as pd

    pd.set_option("display.max_colwidth", None)
    pd.set_option("display.max_columns", None)
    pd.set_option("display.width", 200)


def chapter_vehicle(vehicle_file: str | Path | None) -> Vehicle:
    """The vehicle a chapter runs: Table 1, or Table 1 with the overrides of ``vehicle_file``.

    Parameters
    ----------
    vehicle_file : str, Path or None
        A JSON or TOML file of parameter overrides (SI units, the format of
        ``python -m railride ... --vehicle FILE``), or ``None`` for the paper's vehicle.

    Returns
    -------
    Vehicle

    Raises
    ------
    ValueError
        If the file cannot be read or an override is refused (the message names the file and the key).
    TypeError
        If ``vehicle_file`` is neither ``None``, a string nor a path.

    Examples
    --------
    >>> chapter_vehicle(None) is PAPER_VEHICLE
    True
    """
    if vehicle_file is None:
        return PAPER_VEHICLE
    if not isinstance(vehicle_file, (str, Path)):
        raise TypeError(f"vehicle_file must be None or a file path, got {type(vehicle_file).__name__}")
    return vehicle_from_file(vehicle_file)


def is_paper_vehicle(vehicle: Vehicle) -> bool:
    """Whether ``vehicle`` has exactly the parameters of Table 1 (with the library's bending damping).

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    bool
        True only if every field equals that of :data:`~railride.PAPER_VEHICLE`.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.

    Examples
    --------
    >>> is_paper_vehicle(PAPER_VEHICLE), is_paper_vehicle(PAPER_VEHICLE.replace(carbody_mass=40e3))
    (True, False)
    """
    checked_vehicle("vehicle", vehicle)
    return vehicle == PAPER_VEHICLE


def vehicle_changes(vehicle: Vehicle) -> dict[str, tuple[float, float]]:
    """Fields where ``vehicle`` differs from Table 1: name -> (this vehicle's value, Table 1's value).

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    dict of str to (float, float)
        In field order; empty for the paper's vehicle.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.

    Examples
    --------
    >>> vehicle_changes(PAPER_VEHICLE.replace(carbody_mass=40e3))
    {'carbody_mass': (40000.0, 34000.0)}
    """
    checked_vehicle("vehicle", vehicle)
    ours, paper = vehicle.as_dict(), PAPER_VEHICLE.as_dict()
    return {k: (ours[k], paper[k]) for k in ours if ours[k] != paper[k]}


def describe_vehicle(vehicle: Vehicle) -> str:
    """One sentence naming the vehicle a chapter runs, for its prose (glued as text).

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    str
        Lower case, no final full stop; a changed field is listed with its Table 1 value.

    Raises
    ------
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.

    Examples
    --------
    >>> describe_vehicle(PAPER_VEHICLE)
    'the vehicle of Table 1 of the paper'
    >>> print(describe_vehicle(PAPER_VEHICLE.replace(carbody_mass=40.8e3)))
    a vehicle other than the paper's: Table 1 with carbody_mass = 40800 (Table 1: 34000)
    """
    changes = vehicle_changes(vehicle)
    if not changes:
        return "the vehicle of Table 1 of the paper"
    listed = ", ".join(f"{k} = {new:.6g} (Table 1: {old:.6g})" for k, (new, old) in changes.items())
    return f"a vehicle other than the paper's: Table 1 with {listed}"


GLUED_DIGITS = 7
"""Significant digits of every number :func:`glue_values` glues.

Far above the last-bit differences between CPUs (LAPACK and BLAS kernels differ
in the 15th or 16th digit), so the stored notebooks hold the same glued text on
every machine; and two digits above the most any chapter's prose formats
(``.4f`` of a value near 1, ``.4g``), so rounding once more for the prose gives
what the unrounded value would.
"""


def _plain(name: str, value: Any) -> Any:
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"glued value {name!r} is a bool; glue a number or a string")
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        out = float(value)
        if not np.isfinite(out):
            raise ValueError(f"glued value {name!r} is not finite: {out!r}")
        return out
    if isinstance(value, str):
        return value
    raise TypeError(f"glued value {name!r} must be a number or a string, got {type(value).__name__}")


def glue_values(values: Mapping[str, Any], *, digits: int = 4) -> str:
    """Glue every ``name: value`` of ``values`` for the prose (myst-nb ``{glue:text}``) and list them.

    Numbers are glued as plain Python ``int``/``float`` (so ``{glue:text}`name:.2f``` formats
    them), a float rounded to :data:`GLUED_DIGITS` significant digits and never a
    negative zero (:func:`railride.formatting.significant`); strings as text. The
    returned listing, one ``name = value`` per line rounded to ``digits``
    significant digits, is what the chapter prints in a cell hidden in the HTML
    (tag ``remove-cell``; glued values survive it): nbval compares it, so a
    changed number is reported by name.

    Parameters
    ----------
    values : mapping of str to number or str
        Glue keys and values; keys must be unique across the whole book.
    digits : int
        Significant digits of the listing.

    Returns
    -------
    str
        The listing, sorted by name.

    Raises
    ------
    TypeError
        If a value is not a number or a string (a bool is refused).
    ValueError
        If a number is not finite.

    Examples
    --------
    Skipped as a doctest: outside a Jupyter kernel myst-nb's ``glue`` prints each raw value.

    >>> print(glue_values({"f_bounce_hz": 1.1748, "n_points": 3}, digits=3))  # doctest: +SKIP
    f_bounce_hz = 1.17
    n_points = 3

    The value glued for a float:

    >>> significant(274.3481592795823, GLUED_DIGITS), significant(-0.0, GLUED_DIGITS)
    (274.3482, 0.0)
    """
    from myst_nb import glue

    lines = []
    for name in sorted(values):
        value = _plain(name, values[name])
        if isinstance(value, float):
            glue(name, significant(value, GLUED_DIGITS), display=False)
            shown = sig(value, digits)
        else:
            glue(name, value, display=False)
            shown = str(value)
        lines.append(f"{name} = {shown}")
    return "\n".join(lines)


def compare_with_paper(vehicle: Vehicle, *entry_ids: str) -> Any:
    """Our values of published quantities, compared with the paper's only for the paper's vehicle.

    For the vehicle of Table 1 the comparison is enforced (``AssertionError``
    naming every entry outside its recorded tolerance, see
    :func:`railride.paper.assert_reproduced`) and a table with the paper's
    value, ours, the deviation and the verdict is returned. For any other
    vehicle the paper's values do not apply: the table shows our values only,
    and its verdict column says so.

    Parameters
    ----------
    vehicle : Vehicle
    *entry_ids : str
        Ids of ``data/published.toml`` (see :func:`railride.paper.published_values`).

    Returns
    -------
    pandas.DataFrame
        One row per entry, indexed by the quantity. For another vehicle one
        line is also printed: "The paper's values do not apply: ...".

    Raises
    ------
    ValueError
        For an unknown id.
    AssertionError
        For the paper's vehicle, if a value is no longer reproduced as recorded.
    TypeError
        If ``vehicle`` is not a :class:`~railride.Vehicle`.

    Examples
    --------
    >>> compare_with_paper(PAPER_VEHICLE, "f_bounce")["verdict"].tolist()
    ['reproduced (+0.4 %)']
    >>> table = compare_with_paper(PAPER_VEHICLE.replace(carbody_mass=40e3), "f_bounce")
    The paper's values do not apply: this chapter runs a vehicle other than the paper's: ...
    >>> table["ours"].tolist()
    ['1.083']
    """
    import pandas as pd

    by_id = {e.id: e for e in published_values()}
    unknown = [i for i in entry_ids if i not in by_id]
    if unknown:
        raise ValueError(f"no published value with id(s) {', '.join(unknown)}")
    if is_paper_vehicle(vehicle):
        rows: list[Comparison] = assert_reproduced(*entry_ids)
        table = pd.DataFrame(
            {
                "paper": [f"{c.entry.value:.4g}" for c in rows],
                "ours": [f"{c.ours:.4g}" for c in rows],
                "unit": [c.entry.unit for c in rows],
                "verdict": [c.verdict for c in rows],
            },
            index=pd.Index([c.entry.quantity for c in rows], name="quantity"),
        )
        return table
    print(f"The paper's values do not apply: this chapter runs {describe_vehicle(vehicle)}.")
    ours = [reproduce(i, vehicle) for i in entry_ids]
    return pd.DataFrame(
        {
            "ours": [f"{x:.4g}" for x in ours],
            "unit": [by_id[i].unit for i in entry_ids],
            "verdict": [NOT_APPLICABLE] * len(entry_ids),
        },
        index=pd.Index([by_id[i].quantity for i in entry_ids], name="quantity"),
    )


def html_table(columns: Mapping[str, Any]) -> Any:
    """A table without an index column, as HTML for the book (glue it and show it with ``{glue:figure}``).

    Parameters
    ----------
    columns : mapping of str to sequence, or pandas.DataFrame
        Equal-length columns, shown in order with their names as headers; a
        DataFrame's index is dropped.

    Returns
    -------
    IPython.display.HTML
        Deterministic HTML (no random ids), every cell in full.

    Raises
    ------
    ValueError
        If the columns are empty.

    Examples
    --------
    >>> t = html_table({"point": ["C", "B1"], "N_MV": ["1.92", "1.86"]})
    >>> "<th>point</th>" in t.data and "<td>B1</td>" in t.data
    True
    """
    import pandas as pd
    from IPython.display import HTML

    frame = columns if isinstance(columns, pd.DataFrame) else pd.DataFrame(dict(columns))
    if frame.shape[1] == 0:
        raise ValueError("a table needs at least one column")
    return HTML(frame.to_html(index=False, escape=True, border=0, classes="dataframe railride-table"))
