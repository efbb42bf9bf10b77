"""Command line: ``python -m railride {comfort,modes,filtering,claims,reproduce,ride} …``.

A user mistake (bad number, unknown track, bad vehicle file: any ``ValueError``
or ``TypeError`` of the library) and a failure of the outside world (a folder
that cannot be written, a full disk, a read-only file system, a closed standard
output, a vehicle file whose read fails: any ``OSError``) print one line,
``railride: error: …`` naming the path and the system's reason, and exit with
status 2; no traceback. ``--json`` output is always valid JSON (:func:`_dumps`
refuses NaN and infinity). Output to a closed pipe (``… | head``) ends quietly
with status 141 (128 + SIGPIPE, as a C tool would). Only an unexpected internal
failure (a bug) prints one line ``railride: internal error: …`` and exits with
status 1. With standard error closed (``2>&-``) the line cannot be printed; the
status is the same.

``railride claims`` exits with status 0 once the claims are evaluated and
printed, whatever the verdicts: a claim that does not hold (or does not apply
to another vehicle) is a finding, not an error.

Ctrl-C (SIGINT) prints one line ``railride: interrupted`` and exits with status
130; SIGTERM (a CI timeout) and SIGHUP (a closed terminal) print one line and
exit with 128 + the signal's number. Either way every temporary file or folder
is removed first (``reproduce``'s export folder, a ``--plot`` being written):
nothing is left behind, and no traceback is printed. Long work shows a progress
bar on standard error when it is a terminal.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import sys
from collections.abc import Sequence
from typing import NoReturn

import numpy as np

from railride._checks import MESSAGE_LIMIT, short
from railride.chapter import describe_vehicle
from railride.claims.base import CHAPTERS
from railride.comfort import DEFAULT_BANDS_HZ, comfort_category, comfort_index, modes_near_band_edges
from railride.geometric import filtering_velocities
from railride.modal import modes, natural_frequencies
from railride.response import POINTS
from railride.track import TRACK_QUALITY
from railride.vehicle import PAPER_VEHICLE, Vehicle, vehicle_from_file

EXIT_USAGE = 2
"""Exit status of a refused input (argparse's convention)."""
EXIT_PIPE = 141
"""Exit status when the reader of stdout went away (128 + SIGPIPE)."""


def _one_line(message: str) -> str:
    return short(" ".join(str(message).split()), MESSAGE_LIMIT)


def _say(line: str) -> None:
    """One line on standard error, if there is one to write to (``2>&-`` closes it)."""
    try:
        sys.stderr.write(line + "\n")
        sys.stderr.flush()
    except (AttributeError, OSError, ValueError):
        pass


class _OutputError(Exception):
    """Standard output cannot be written (closed, full disk, an I/O error): an outside-world failure."""


def _os_reason(exc: OSError) -> str:
    """``path: reason`` of an ``OSError`` (the path once, the system's reason in words)."""
    reason = exc.strerror or str(exc)
    paths = [str(p) for p in (exc.filename, exc.filename2) if p is not None and str(p) not in reason]
    return ": ".join([*paths, reason]) if paths else reason


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_USAGE, f"railride: error: {_one_line(message)}\n")


def _dumps(data: object) -> str:
    """JSON text of ``data`` (every ``--json`` output goes through here): strict, never NaN or Infinity.

    Raises ``ValueError`` for a non-finite number, which JSON cannot carry.
    """
    try:
        return json.dumps(data, indent=2, allow_nan=False)
    except ValueError:
        raise ValueError("the result holds NaN or infinity, which is not a number JSON can carry") from None


def _vehicle(path: str | None) -> Vehicle:
    return PAPER_VEHICLE if path is None else vehicle_from_file(path)


def _speeds(items: list[str]) -> list[float]:
    """``--speed 100 200`` or ``--speed 100:250:10`` (start, stop, step, stop included when the steps reach it)."""
    out: list[float] = []
    for item in items:
        if ":" not in item:
            out.append(_number("--speed", item))
            continue
        parts = item.split(":")
        if len(parts) != 3:
            raise ValueError(f"--speed range {short(item, 40)!r} must be START:STOP:STEP in km/h, e.g. 100:250:10")
        start, stop, step = (_number("--speed", x) for x in parts)
        if not step > 0 or not stop >= start:
            raise ValueError(f"--speed range {short(item, 40)!r} needs STEP > 0 and STOP >= START")
        n = int((stop - start) / step + 1e-9) + 1
        if n > MAX_SPEEDS:
            raise ValueError(f"--speed range {short(item, 40)!r} gives {n} speeds; at most {MAX_SPEEDS} per call")
        out += [start + k * step for k in range(n)]
    if len(out) > MAX_SPEEDS:
        raise ValueError(f"--speed gives {len(out)} speeds; at most {MAX_SPEEDS} per call")
    return out


MAX_SPEEDS = 10_000
"""Most speeds one ``comfort`` call evaluates (a 1 km/h sweep over every accepted speed is 600)."""


def _number(flag: str, text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise ValueError(f"{flag} {short(text, 40)!r} is not a number") from None


def _beyond_the_default(args: argparse.Namespace) -> bool:
    """Whether ``comfort`` is asked for more than N_MVZ by the Gaussian method: another method, index or track."""
    return args.method != "gaussian" or args.index != "nmv" or args.seed is not None or args.sections is not None


def _cmd_comfort(args: argparse.Namespace) -> str:
    speeds = _speeds(args.speed)
    if args.profile is not None:
        if len(speeds) > 1:
            raise ValueError("--profile takes one --speed (the profile is ridden at one speed)")
        return _cmd_comfort_profile(args, speeds[0])
    if args.zone_s is not None or args.plot is not None:
        raise ValueError("--zone-s and --plot apply to --profile only")
    if _beyond_the_default(args):
        return _cmd_comfort_beyond(args, speeds)
    vehicle = _vehicle(args.vehicle)
    one = len(speeds) == 1
    ci = comfort_index(vehicle, speeds[0] if one else speeds, args.track)
    values = ci.as_dict()
    warnings = [w.text for w in modes_near_band_edges(vehicle)]
    for w in warnings:
        _say(f"railride: warning: {w}")
    if args.csv:
        return _csv(speeds, values)
    if args.json:
        return _dumps(
            {
                "N_MV": values,
                "speed_kmh": speeds[0] if one else speeds,
                "track": args.track,
                "bands_hz": {k: list(v) for k, v in DEFAULT_BANDS_HZ.items()},
                "warnings": warnings,
                "vehicle": vehicle.as_dict(),
                "vehicle_description": describe_vehicle(vehicle),
            }
        )
    head = f"N_MVZ on the {args.track}-quality track (EN 12299 partial index, eqs. 26-27), {describe_vehicle(vehicle)}"
    if one:
        lines = [f"{head}, at {speeds[0]:g} km/h"]
        lines += [f"  {k:3s} {v:6.3f}  {comfort_category(v)}" for k, v in values.items()]
        return "\n".join(lines)
    return _speed_table(head, speeds, values)


def _speed_table(title: str, speeds: list[float], values: dict) -> str:
    """``title`` over a table of one row per speed and one column per point."""
    lines = [title, f"  {'km/h':>7s}" + "".join(f" {p:>6s}" for p in values)]
    lines += [f"  {v:7g}" + "".join(f" {values[p][i]:6.3f}" for p in values) for i, v in enumerate(speeds)]
    return "\n".join(lines)


def _csv(speeds: list[float], values: dict, index: str = "N_MV") -> str:
    """``speed_kmh,N_MV_C,...`` (or another ``index``) with one row per speed, floats as ``railride reproduce``
    writes them."""
    from railride.tables import csv_text

    columns = {"speed_kmh": speeds, **{f"{index}_{p}": np.atleast_1d(v) for p, v in values.items()}}
    return csv_text(columns).rstrip("\n")


def _sections(text: str) -> list[float]:
    """``--sections 0.5,1,1.5``: relative amplitudes of the track sections (checked by the library)."""
    try:
        return [float(x) for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a comma-separated list of numbers: {short(text, 60)!r}") from None


def _cmd_comfort_beyond(args: argparse.Namespace, speeds: list[float]) -> str:
    """``--method standard`` (EN 12299 time-domain method) and ``--index sperling`` (W_z)."""
    if args.index == "sperling" and args.method != "gaussian":
        raise ValueError("--index sperling is computed from the PSD; it takes no --method")
    if args.seed is not None and args.method != "standard":
        raise ValueError("--seed applies to --method standard only")
    if args.sections is not None and args.method != "standard":
        raise ValueError("--sections applies to --method standard only")
    if args.method == "standard" and len(speeds) > 1:
        raise ValueError(
            "--method standard takes one --speed (each speed is a simulation of its own): run it per speed"
        )
    if args.csv and args.index != "sperling":
        raise ValueError("--csv applies to the comfort index N_MVZ and to --index sperling")
    one = len(speeds) == 1
    speed = speeds[0] if one else speeds
    vehicle = _vehicle(args.vehicle)
    spread: dict[str, float] = {}
    if args.index == "sperling":
        from railride.sperling import sperling_index

        wz = sperling_index(vehicle, speed, args.track)
        values, label = wz.as_dict(), "W_z"
        if args.csv:
            return _csv(speeds, values, "W_z")
        extra = {"band_hz": list(wz.band_hz)}
        where = f"at {speeds[0]:g} km/h" if one else f"at {len(speeds)} speeds"
        title = f"Sperling's W_z {where}, {args.track}-quality track (vertical), {describe_vehicle(vehicle)}"
    else:
        from railride.standard import standard_comfort_index  # (scipy.signal: imported for this command only)

        res = standard_comfort_index(
            vehicle, speed, args.track, seed=0 if args.seed is None else args.seed, sections=args.sections
        )
        values, label = res.as_dict(), "N_MV"
        spread = res.spread_dict()
        extra = {
            "method": "standard",
            "seed": res.seed,
            "duration_s": res.duration_s,
            "N_MV_sd": spread,
            "weighted_rms": dict(zip(POINTS, res.rms[0].tolist(), strict=True)),
            "spectral_sigma_same_band": dict(zip(POINTS, res.sigma.tolist(), strict=True)),
            "p95_over_sigma": dict(zip(POINTS, res.p95_over_sigma[0].tolist(), strict=True)),
            "band_hz": list(res.band_hz),
            "synthesis_s": res.synthesis_s,
            "sections": None if res.sections is None else list(res.sections),
        }
        track = "stationary" if res.sections is None else f"{len(res.sections)} sections"
        title = (
            f"N_MV by the EN 12299 standard method (6 x P95 of 5-s rms, {res.duration_s:g} s, seed {res.seed}, "
            f"{track}) at {speed:g} km/h, {args.track}-quality track, {describe_vehicle(vehicle)}; +/-: the standard "
            "deviation of one record's N_MV over track realisations"
        )
    if args.json:
        doc = {label: values, "speed_kmh": speed, "track": args.track, **extra, "vehicle": vehicle.as_dict()}
        return _dumps(doc | {"vehicle_description": describe_vehicle(vehicle)})
    if not one:
        return _speed_table(title, speeds, values)
    lines = [title] + [f"  {k:3s} {v:6.3f}" + (f" +/- {spread[k]:.3f}" if spread else "") for k, v in values.items()]
    return "\n".join(lines)


def _progress(desc: str, total: int):
    """A progress bar of ``total`` steps on standard error, shown only when it is a terminal (as ``reproduce``)."""
    from tqdm import tqdm

    show = sys.stderr is not None and sys.stderr.isatty()
    return tqdm(total=total, desc=desc, unit="step", disable=not show, file=sys.stderr)


def _plot_path(path: str | None) -> str | None:
    """``--plot FILE``, checked before any work: a PNG or PDF in a folder that exists."""
    if path is None:
        return None
    suffix = os.path.splitext(path)[1].lower()
    if suffix not in (".png", ".pdf"):
        raise ValueError(f"--plot {short(path, 100)}: the file must end in .png or .pdf")
    parent = os.path.dirname(path) or "."
    if not os.path.isdir(parent):
        raise ValueError(f"--plot {short(path, 100)}: its folder {short(parent, 100)} does not exist")
    if os.path.isdir(path):
        raise ValueError(f"--plot {short(path, 100)} is a folder")
    return path


def _save_plot(fig: object, path: str) -> None:
    """Write the figure to ``path`` whole or not at all: drawn in memory, written beside it, renamed into place."""
    import io
    import secrets

    buffer = io.BytesIO()
    kind = os.path.splitext(path)[1].lower()[1:]
    meta = {"Software": None} if kind == "png" else {"CreationDate": None, "Producer": None, "Creator": None}
    fig.savefig(buffer, format=kind, dpi=150, metadata=meta)
    tmp = os.path.join(os.path.dirname(path) or ".", f".{os.path.basename(path)}.tmp-{secrets.token_hex(4)}")
    try:
        with open(tmp, "xb") as fh:
            fh.write(buffer.getvalue())
        os.replace(tmp, path)
    except OSError as exc:
        raise OSError(exc.errno, f"cannot write {path}: {exc.strerror or exc}", path) from None
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def _cmd_ride(args: argparse.Namespace) -> str:
    """``railride ride RECORD``: EN 12299's comfort of a recorded ride (see :mod:`railride.ride`)."""
    from railride.records import read_record
    from railride.ride import ride_comfort
    from railride.synthesis import ZONE_S

    plot = _plot_path(args.plot)
    vehicle = None if args.vehicle is None else _vehicle(args.vehicle)
    with _progress("ride", 3 if plot else 2) as bar:
        record = read_record(args.record, time_column=args.time_column, column=args.column)
        bar.update()
        result = ride_comfort(
            record,
            zone_s=ZONE_S if args.zone_s is None else args.zone_s,
            speed_kmh=args.speed,
            vehicle=vehicle,
            track=args.track,
        )
        bar.update()
        if plot is not None:
            _draw(lambda: _ride_figure(result), plot)
            bar.update()
    if args.json:
        doc = result.as_dict()
        doc["plot"] = plot
        doc["vehicle"] = None if args.speed is None else result.filtering_vehicle.as_dict()
        return _dumps(doc)
    return result.summary() + ("" if plot is None else f"\n  plot written to {plot}")


def _ride_figure(result: object) -> object:
    from railride.figures.ride import plot_ride

    return plot_ride(result)


def _draw(make: object, path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")  # files only: no window, whatever the machine has
    _save_plot(make(), path)


def _cmd_comfort_profile(args: argparse.Namespace, speed_kmh: float) -> str:
    """``comfort --profile FILE --speed KMH``: a measured profile through the model (see :mod:`railride.profile`)."""
    if _beyond_the_default(args):
        raise ValueError("--profile runs EN 12299's standard method on the profile: it takes no --method, --index, "
                         "--seed or --sections")  # fmt: skip
    if args.track != "low":
        raise ValueError("--profile is the track: it takes no --track")
    from railride.profile import profile_comfort
    from railride.records import read_profile
    from railride.synthesis import ZONE_S

    plot = _plot_path(args.plot)
    vehicle = _vehicle(args.vehicle)
    with _progress("profile", 3 if plot else 2) as bar:
        profile = read_profile(args.profile)
        bar.update()
        result = profile_comfort(profile, speed_kmh, vehicle, zone_s=ZONE_S if args.zone_s is None else args.zone_s)
        bar.update()
        if plot is not None:
            from railride.figures.ride import plot_profile

            _draw(lambda: plot_profile(result), plot)
            bar.update()
    if args.json:
        return _dumps(
            {
                **result.as_dict(),
                "plot": plot,
                "vehicle": vehicle.as_dict(),
                "vehicle_description": describe_vehicle(vehicle),
            }
        )
    return result.summary() + ("" if plot is None else f"\n  plot written to {plot}")


def _cmd_modes(args: argparse.Namespace) -> str:
    vehicle = _vehicle(args.vehicle)
    found = modes(vehicle)
    if args.json:
        return _dumps(
            {
                "modes": [
                    {"name": m.name, "frequency_hz": m.frequency_hz, "damping_ratio": m.damping_ratio} for m in found
                ],
                "vehicle": vehicle.as_dict(),
                "vehicle_description": describe_vehicle(vehicle),
            }
        )
    lines = [f"{'mode':28s} {'f [Hz]':>8s} {'damping':>8s}"]
    lines += [f"{m.name:28s} {m.frequency_hz:8.3f} {m.damping_ratio:8.3f}" for m in found]
    return "\n".join(lines)


def _cmd_filtering(args: argparse.Namespace) -> str:
    vehicle = _vehicle(args.vehicle)
    if args.frequency is not None:
        at = [(None, args.frequency)]
    elif args.vehicle is not None:
        fn = natural_frequencies(vehicle)
        at = [(name, fn[name]) for name in ("carbody bounce", "carbody pitch", "carbody bending")]
    else:
        raise ValueError("give --frequency HZ, or --vehicle FILE to evaluate at the vehicle's own carbody modes")
    found = [(name, f, filtering_velocities(vehicle, f, args.nmax)) for name, f in at]
    if args.json:

        def families(fams):
            return [
                {
                    "equation": fam.equation,
                    "wheelbase": fam.wheelbase,
                    "motions": fam.motions,
                    "n": fam.n.tolist(),
                    "speed_kmh": fam.speed_kmh.tolist(),
                }
                for fam in fams
            ]

        if args.frequency is not None:
            doc: dict = {"frequency_hz": args.frequency, "n_max": args.nmax, "families": families(found[0][2])}
        else:
            modes_at = [{"mode": name, "frequency_hz": f, "families": families(fams)} for name, f, fams in found]
            doc = {"n_max": args.nmax, "modes": modes_at}
        return _dumps(doc | {"vehicle": vehicle.as_dict(), "vehicle_description": describe_vehicle(vehicle)})
    lines = [f"Geometric filtering velocities (km/h) of {describe_vehicle(vehicle)}, n up to {args.nmax}"]
    for name, f, fams in found:
        lines.append(f"at {f:g} Hz" if name is None else f"at the {name} mode, {f:.3f} Hz")
        for fam in fams:
            lines.append(f"  eq. ({fam.equation}) {fam.wheelbase} wheelbase, {fam.motions}:")
            cells = [f"n = {n}: {v:.1f}" for n, v in zip(fam.n.tolist(), fam.speed_kmh.tolist(), strict=True)]
            lines += ["    " + "; ".join(cells[i : i + 6]) for i in range(0, len(cells), 6)]
    return "\n".join(lines)


def _cmd_claims(args: argparse.Namespace) -> str:
    """The verdict on each of the paper's claims for the vehicle (see :mod:`railride.claims`).

    A selection that leaves no claim, or names a claim twice, is refused: its summary would count nothing, or
    one claim twice.
    """
    from railride import claims

    if args.ids is not None:
        twice = sorted({i for i in args.ids if args.ids.count(i) > 1})
        if twice:
            raise ValueError(f"--ids names claim {short(twice[0], 60)!r} more than once")
    vehicle = _vehicle(args.vehicle)
    verdicts = claims.evaluate(vehicle, chapter=args.chapter, section=args.section, ids=args.ids)
    if not verdicts:
        where = f"chapter {args.chapter!r}" if args.chapter is not None else f"section {args.section}"
        raise ValueError(f"none of the claims given with --ids is in {where}")
    summary = claims.summary(verdicts)
    if args.json:
        counts = claims.counts(verdicts)
        return _dumps(
            {
                "summary": summary,
                "counts": counts,
                "paper_vehicle": verdicts[0].paper_vehicle,
                "chapter": args.chapter,
                "section": args.section,
                "claims": claims.records(verdicts),
                "vehicle": vehicle.as_dict(),
                "vehicle_description": describe_vehicle(vehicle),
            }
        )
    width = shutil.get_terminal_size((100, 24)).columns if sys.stdout.isatty() else 100
    return f"{claims.text_table(verdicts, width=max(width, 40))}\n\n{summary}"


def _cmd_reproduce(args: argparse.Namespace) -> str:
    """Every reproduced figure and table of the paper into ``--out`` (see :mod:`railride.reproduce`)."""
    import matplotlib

    matplotlib.use("Agg")  # files only: no window, whatever the machine has
    from railride.reproduce import reproduce_all

    written = reproduce_all(
        args.out,
        _vehicle(args.vehicle),
        images=not args.data_only,
        progress=None if sys.stderr is not None else False,
    )
    if args.json:
        return _dumps({"out": args.out, "files": sorted(p.name for p in written)})
    from railride.catalogue import FIGURE_RANGE  # (imported by reproduce_all already)

    figures = [p for p in written if p.stem.startswith("fig")]
    kinds = ", ".join(dict.fromkeys(p.suffix[1:].upper() for p in figures))
    tables = ", ".join(dict.fromkeys(p.stem for p in written if p not in figures))
    return f"wrote {len(written)} files to {args.out}: figures {FIGURE_RANGE} ({kinds}), {tables}"


def _parser() -> _Parser:
    parser = _Parser(prog="railride", description="Ride comfort and geometric filtering of a railway vehicle.")
    sub = parser.add_subparsers(
        dest="command", required=True, metavar="{comfort,modes,filtering,claims,reproduce,ride}"
    )
    common = _Parser(add_help=False)
    common.add_argument("--vehicle", metavar="FILE", help="JSON or TOML file of parameter overrides (SI units)")
    common.add_argument("--json", action="store_true", help="print JSON")

    p = sub.add_parser("comfort", parents=[common], help="partial comfort index N_MVZ at C, B1, B2")
    p.add_argument(
        "--speed",
        nargs="+",
        required=True,
        metavar="KMH",
        help="running speed(s) in km/h: one, several (100 200 250) or a range START:STOP:STEP (100:250:10)",
    )
    p.add_argument("--csv", action="store_true", help="print the indices as CSV, one row per speed")
    p.add_argument("--track", default="low", help=f"track quality: {' or '.join(TRACK_QUALITY)} (default low)")
    p.add_argument(
        "--method",
        choices=("gaussian", "standard"),
        default="gaussian",
        help="gaussian: eqs. 26-27 (default); standard: EN 12299 time-domain method, 6 x P95 of 5-s rms",
    )
    p.add_argument("--seed", type=int, default=None, metavar="N", help="track realisation seed, >= 0 (standard method)")
    p.add_argument(
        "--index",
        choices=("nmv", "sperling"),
        default="nmv",
        help="nmv: comfort index N_MV (default); sperling: Sperling's ride index W_z",
    )
    p.add_argument(
        "--sections",
        type=_sections,
        default=None,
        metavar="A,B,...",
        help="standard method on a non-stationary track: relative amplitudes of equal sections of the zone",
    )
    p.add_argument("--profile", metavar="FILE", help="a measured track profile (CSV: distance in m, level in m or mm)")
    p.add_argument("--zone-s", type=float, metavar="S", help="with --profile: zone length in s (EN 12299: 300)")
    p.add_argument("--plot", metavar="FILE", help="with --profile: draw its PSD and the ride on it (PNG or PDF)")
    p.set_defaults(run=_cmd_comfort)

    p = sub.add_parser("modes", parents=[common], help="natural frequencies and damping ratios")
    p.set_defaults(run=_cmd_modes)

    p = sub.add_parser("filtering", parents=[common], help="geometric filtering velocities (eqs. 28-31)")
    p.add_argument(
        "--frequency",
        type=float,
        default=None,
        metavar="HZ",
        help="excitation frequency in Hz (without it, with --vehicle: at the vehicle's carbody bounce, pitch and "
        "bending modes)",
    )
    p.add_argument("--nmax", type=int, default=15, metavar="N", help="largest n (default 15)")
    p.set_defaults(run=_cmd_filtering)

    p = sub.add_parser(
        "claims",
        parents=[common],
        help="the verdict on each claim of the paper, for the vehicle",
        description="Evaluate the paper's claims for the vehicle (Table 1 by default) and print a table of verdicts "
        "and a one-line summary. Exit status 0 once they are evaluated, whatever the verdicts: a claim that does not "
        "hold is a finding, not an error.",
    )
    only = p.add_mutually_exclusive_group()
    only.add_argument("--chapter", choices=CHAPTERS, default=None, help="only the claims this chapter discusses")
    only.add_argument("--section", type=int, metavar="N", help="only the claims of section N (of the paper)")
    p.add_argument("--ids", nargs="+", default=None, metavar="ID", help="only these claims, in this order")
    p.set_defaults(run=_cmd_claims)

    p = sub.add_parser("reproduce", parents=[common], help="write every reproduced figure and table of the paper")
    p.add_argument("--out", required=True, metavar="DIR", help="output folder (created if missing)")
    p.add_argument(
        "--data-only",
        action="store_true",
        help="write the CSV and Markdown files only, not the figures' PNG and PDF (in about a third of the time)",
    )
    p.set_defaults(run=_cmd_reproduce)

    p = sub.add_parser(
        "ride",
        parents=[common],
        help="EN 12299's comfort of a recorded ride (a phone's or logger's CSV export)",
        description="N_MV of each 5-minute zone of an acceleration record, its 5-s rms values, Sperling's W_z, and "
        "with three axes the full N_MV; with --speed the frequencies of the filtering velocities, with --vehicle or "
        "--track also the model's PSD at C.",
    )
    p.add_argument("record", metavar="RECORD", help="CSV file: a time column in s, acceleration columns in m/s^2")
    p.add_argument("--time-column", metavar="NAME", help="the time column (default: the first in s)")
    p.add_argument("--column", metavar="NAME", help="the vertical acceleration column (default: the one with gravity)")
    p.add_argument("--zone-s", type=float, metavar="S", help="zone length in s (default EN 12299's 300)")
    p.add_argument("--speed", type=float, metavar="KMH", help="running speed in km/h: mark the filtering frequencies")
    p.add_argument("--track", default=None, help="with --speed: the model's PSD on this track (low or high)")
    p.add_argument("--plot", metavar="FILE", help="draw the ride and its PSD (PNG or PDF)")
    p.set_defaults(run=_cmd_ride)
    return parser


def _write(text: str) -> None:
    try:
        sys.stdout.write(text + "\n")
        sys.stdout.flush()
    except BrokenPipeError:
        raise
    except OSError as exc:
        raise _OutputError(f"cannot write to standard output: {exc.strerror or exc}") from None


def _reserve_standard_descriptors() -> None:
    """Put /dev/null on a closed descriptor 1 or 2, so no file this run opens can take its number.

    Python has already set ``sys.stdout`` / ``sys.stderr`` to ``None`` for a stream closed at start (that is
    what :func:`main` checks); this only keeps an output file from becoming "standard error" for a C library.
    """
    for fd in (1, 2):
        try:
            os.fstat(fd)
        except OSError:
            try:
                null = os.open(os.devnull, os.O_RDWR)
                if null != fd:
                    os.dup2(null, fd)
                    os.close(null)
            except OSError:
                pass


def _quiet_stdout() -> None:
    """Point stdout at /dev/null, so that the flush at exit of what could not be written stays quiet."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (AttributeError, OSError, ValueError):
        pass


class _Stopped(BaseException):
    """A stop signal (SIGINT, SIGTERM, SIGHUP) arrived: unwinds through every ``finally`` (which removes what is
    temporary) to :func:`main`, like ``KeyboardInterrupt`` and unlike it caught by no ``except Exception``."""

    def __init__(self, signum: int) -> None:
        super().__init__(signum)
        self.signum = signum


STOP_SIGNALS = tuple(getattr(signal, n) for n in ("SIGINT", "SIGTERM", "SIGHUP") if hasattr(signal, n))
"""The signals that stop the command line cleanly: Ctrl-C, a CI timeout, a closed terminal."""


def _on_stop(signum: int, frame: object) -> None:
    for s in STOP_SIGNALS:  # the cleanup that follows is not cut short by a second signal
        signal.signal(s, signal.SIG_IGN)
    raise _Stopped(signum)


def _catch_stops() -> dict:
    """Route the stop signals to :func:`_on_stop`; the previous handlers, to restore (none outside the main thread)."""
    try:
        return {s: signal.signal(s, _on_stop) for s in STOP_SIGNALS}
    except ValueError:  # not the main thread: signals are not ours to handle
        return {}


def _stopped_line(signum: int) -> str:
    if signum == getattr(signal, "SIGINT", None):
        return "railride: interrupted"
    return f"railride: stopped by {signal.Signals(signum).name}"


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line ``railride {comfort,modes,filtering,claims,reproduce,ride}`` and print its result.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments after the program name; ``None`` reads ``sys.argv[1:]``.

    Returns
    -------
    int
        The exit status: 0 once the result is printed (for ``claims`` whatever
        the verdicts: a claim that does not hold is a finding); 141 if stdout is a pipe
        its reader closed (nothing more is printed); 1 after one line
        ``railride: internal error: ...`` for an unexpected failure (a bug); 130 after Ctrl-C (one line
        ``railride: interrupted``), 128 + the signal's number after SIGTERM or SIGHUP (one line), every temporary
        file removed first.

    Raises
    ------
    SystemExit
        With status 2, after printing one line ``railride: error: ...`` to stderr,
        for a usage error, a value the library refuses (``ValueError`` or
        ``TypeError``) or a failure of the outside world (``OSError``: the line
        names the path and the system's reason; stdout closed or full); with
        status 0 after ``--help``.
    """
    _reserve_standard_descriptors()
    previous = _catch_stops()
    try:
        return _main(argv)
    except _Stopped as exc:  # every finally on the way has run: nothing temporary is left
        _say(_stopped_line(exc.signum))
        return 128 + exc.signum
    finally:
        for s, handler in previous.items():
            if handler is not None:  # (None: a handler not set from Python, which cannot be put back)
                signal.signal(s, handler)


def _main(argv: Sequence[str] | None) -> int:
    parser = _parser()
    try:
        args = parser.parse_args(argv)
        if sys.stdout is None:  # started with stdout closed (>&-): refuse before doing any work
            raise _OutputError("cannot write to standard output: it is closed")
        text = args.run(args)
        _write(text)
    except BrokenPipeError:
        # the reader closed the pipe: nothing more to say; point stdout at devnull so the flush at exit is quiet
        _quiet_stdout()
        return EXIT_PIPE
    except KeyboardInterrupt:  # SIGINT delivered another way than through our handler (a debugger, a thread)
        raise _Stopped(signal.SIGINT) from None
    except _OutputError as exc:
        _quiet_stdout()
        parser.error(str(exc))
    except (ValueError, TypeError) as exc:
        parser.error(str(exc))
    except OSError as exc:  # the outside world: a path that cannot be written, a full disk, a read-only system
        parser.error(_os_reason(exc))
    except Exception as exc:  # a bug, not a user mistake: still one line, never a traceback
        _say(f"railride: internal error: {_one_line(f'{type(exc).__name__}: {exc}')}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
