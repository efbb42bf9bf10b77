"""The one rule of railride, enforced here: a result is finite and means what it says, or the call is refused.

Every public function validates its arguments with the helpers below and checks
its result with :func:`finite_result`. A refusal is

* ``TypeError`` when an argument has the wrong *type* (a bool, a string, a
  complex number, ``None``, an object that is not a vehicle …), and
* ``ValueError`` when it has the right type but a value the model cannot give a
  meaning to (empty, not finite, outside the accepted range, a grid too coarse
  for the answer asked of it …),

with a message that names the argument (or field), the value and the rule.
The accepted ranges of the arguments are the constants of this module; the
physical ranges of the vehicle parameters are :data:`railride.vehicle.PARAMETER_RANGES`.
"""

from __future__ import annotations

import numbers
import os
import stat
from collections.abc import Callable
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

KMH = 1 / 3.6
"""One km/h in m/s."""

SPEED_RANGE_KMH = (1.0, 600.0)
"""Accepted running speeds [km/h]. The upper bound is above the wheel–rail speed record (574.8 km/h, 2007):
nothing faster runs on rails. Below 1 km/h a vehicle is not *running* in the sense of EN 12299 (the paper's
sweeps start at 20 km/h), every wavelength of the comfort band is shorter than 0.6 m, far outside the track
spectrum of eq. (2), and the wheelset delays ``d / V`` grow so large that the frequency grid would need
tens of thousands of nodes to follow them."""

FREQUENCY_RANGE_HZ = (1e-4, 1e3)
"""Accepted frequencies [Hz]. 1e-4 Hz (a period of almost 3 hours) is quasi-static for every mode of the
model; 1 kHz is ten times the EN 12299 band limit f_2 = 100 Hz and far above what a model with rigid bogies
and one bending mode can describe. Outside this range the results would be finite only by accident
(overflowing filtering velocities, underflowing PSDs)."""

N_MAX_RANGE = (1, 10_000)
"""Accepted ``n_max`` for the filtering velocities (the paper uses 15). At ``n = 10 000`` every filtering
velocity of an accepted vehicle at 8 Hz is below 0.2 km/h; the bound also keeps the output small."""

STEP_RANGE_HZ = (1e-4, 0.1)
"""Accepted spacing ``df_hz`` of a comfort grid [Hz]: coarser grids miss the resonance peaks and the
filtering notches (on a 0.5 Hz grid N_MVZ is off by several per cent); 1e-4 Hz puts 195 000 nodes on the
0.5–20 Hz band, and the check that halves the grid doubles that, which is as far as :data:`MAX_NODES` goes. A
finer step is never needed: the grid is refined automatically where a resonance or the wheelset delays ask for
it."""

MEMORY_BUDGET_BYTES = 2 * 1024**3
"""The memory one call may use: 2 GiB. Every size a caller chooses (grid nodes, speeds, samples of a record,
records) is bounded below so that the arrays of one call fit this budget, and it is checked *before* anything
is allocated; the bounds below say what each costs."""

MAX_SEED = 2**63 - 1
"""Largest seed of a random draw (any non-negative 64-bit integer)."""

MAX_NODES = 400_000
"""Largest frequency grid solved for a vehicle [nodes]. A solved node keeps 12 complex transfer values (192 B);
the 7×7 solves run in blocks of :data:`SOLVE_BLOCK` nodes, so a 400 000-node transfer holds 77 MB and its solve
about 60 MB more. The bound is set by time rather than memory: about 18 µs of CPU per node on the project's
2-core machine (measured at the bound: 7 s of CPU, 290 MiB peak)."""

SOLVE_BLOCK = 16_384
"""Frequency nodes solved at once (the 7×7 dynamic stiffness, its inverse and its condition number take about
3.5 kB per node: 57 MB per block)."""

MAX_EVALUATIONS = 2**23
"""Largest number of (speed, frequency node) pairs one call evaluates: about 8.4 million, e.g. 17 000 speeds on
the default 489-node grid. A returned PSD takes 24 B per pair (200 MB at the bound), an FRF 48 B; the evaluation
runs in blocks of bounded memory, at about 0.6 µs of CPU per pair on the project's 2-core machine (measured at
the bound: a PSD in 5 s of CPU, 500 MiB peak)."""

MIN_DAMPING_RATIO = 1e-3
"""Floor on the damping ratio of every mode before a response is integrated. Below 0.1 % of critical the
resonance is so sharp that N_MVZ is dominated by an idealisation (measured carbody structural damping is
1–3 %, suspension modes are damped 5–40 %); at zero it is unbounded. Such a mode is refused as undamped."""

STEPS_PER_HALF_POWER_WIDTH = 4
"""Grid steps required across the half-power width ``2 zeta f_n`` of every resonance that is integrated
(the trapezoid error of a sampled resonance peak on a uniform grid falls like ``exp(-2 pi zeta f_n / df)``).
A rule checked before integrating; the accuracy itself is then verified by halving the grid
(:data:`railride.response.HALVING_TOLERANCE`)."""

STEPS_PER_DELAY_PERIOD = 4
"""Grid steps required per period ``V / (2 (a_c + a_b))`` [Hz] of the ripple that the wheelset delays put
into the response (the longest delay is between wheelsets 1 and 4); at low speed this ripple, not the
resonances, sets the grid spacing."""

MAX_CONDITION_NUMBER = 1e11
"""Largest condition number accepted for the mass-normalised dynamic stiffness
``M^-1/2 (K - omega^2 M + i omega C) M^-1/2`` on a frequency grid. The solve loses about ``log10(kappa)`` of
the 16 digits of a double; at the limit the relative error ``kappa * eps`` is 1e-5, a hundred times below
the 0.1 % grid tolerance of N_MVZ."""

MAX_EIGENVALUE_SPREAD = 1e10
"""Largest ratio ``max |lambda| / min |lambda|`` of the state-space eigenvalues accepted by the modal
analysis: the eigenvalue solver perturbs every eigenvalue by about ``eps max |lambda|``, so beyond this
ratio the slowest mode keeps fewer than 6 correct digits."""

MESSAGE_LIMIT = 400
"""Longest error message [characters]: one terminal line and a half; room for a path, the value and the rule, and
for the list of accepted keys that an unknown vehicle-file key is answered with."""


def short(text: str, limit: int = 60) -> str:
    """``text`` cut to at most ``limit`` characters, with '…' where it was cut."""
    text = str(text)
    return text if len(text) <= limit else text[: max(limit - 1, 0)] + "…"


def show(value: object, limit: int = 60) -> str:
    """A short ``repr`` of ``value`` for an error message (never longer than ``limit`` characters)."""
    try:
        text = repr(value)
    except Exception:  # a hostile __repr__ must not replace the real error
        text = f"<{type(value).__name__}>"
    return short(text, limit)


def _kind(value: object) -> str:
    return type(value).__name__


_NOT_NUMBERS = (bool, np.bool_, str, bytes, bytearray, memoryview, complex, np.complexfloating, dict)


def real_array(
    name: str, values: ArrayLike, unit: str, *, allow_empty: bool = False, copy: bool = True
) -> NDArray[np.float64]:
    """``values`` as a float array of real numbers, or ``TypeError`` naming ``name``.

    Refuses ``None``, bools, strings, bytes and other buffers (``memoryview``,
    ``bytearray``), complex numbers, ``Decimal`` and other objects, masked
    arrays (their mask would be ignored) and ragged sequences (``TypeError``),
    and empty arrays (``ValueError``, unless ``allow_empty``). The values are
    not checked for finiteness here. ``copy=False`` returns a float array given as it is (for long signals).
    """
    if isinstance(values, numbers.Real) and not isinstance(values, (bool, np.bool_)):
        try:
            return np.asarray(float(values))
        except OverflowError:
            raise ValueError(f"{name} = {show(values)} {unit} is too large for a float") from None
    if values is None or isinstance(values, _NOT_NUMBERS):
        raise TypeError(f"{name} must be a real number or an array of real numbers in {unit}, got {show(values)}")
    if isinstance(values, np.ma.MaskedArray):
        raise TypeError(
            f"{name} must not be a masked array (its mask would be ignored); pass values.compressed() or "
            f"values.filled(...), got {show(values)}"
        )
    try:
        arr = np.asarray(values)
    except (TypeError, ValueError, OverflowError):
        raise TypeError(
            f"{name} must be a real number or an array of real numbers in {unit}, got {show(values)}"
        ) from None
    if arr.dtype.kind not in "iuf":
        what = {"b": "bools", "c": "complex numbers", "U": "strings", "S": "bytes"}.get(arr.dtype.kind, "objects")
        raise TypeError(f"{name} must hold real numbers in {unit}, got {what}: {show(values)}")
    if not isinstance(values, np.ndarray) and arr.dtype.kind in "iuf":
        # a list like [True, 250.0] converts silently to numbers: refuse the bools in it
        flat = np.asarray(values, dtype=object).ravel()
        if any(isinstance(v, (bool, np.bool_)) for v in flat):
            raise TypeError(f"{name} must hold real numbers in {unit}, not bools: {show(values)}")
    if arr.size == 0 and not allow_empty:
        raise ValueError(f"{name} must not be empty")
    try:
        return arr.astype(float, copy=copy)
    except OverflowError:
        raise ValueError(f"{name} holds a number too large for a float: {show(values)}") from None


def positive_array(name: str, values: ArrayLike, unit: str, *, allow_empty: bool = False) -> NDArray[np.float64]:
    """``values`` as a float array whose every entry is finite and > 0, or ``TypeError`` / ``ValueError``."""
    arr = real_array(name, values, unit, allow_empty=allow_empty)
    bad = ~np.isfinite(arr) | (arr <= 0)
    if np.any(bad):
        first = arr[bad].flat[0]
        raise ValueError(f"{name} must be finite and > 0 {unit}, got {float(first)!r}")
    return arr


def ranged_array(
    name: str, values: ArrayLike, unit: str, limits: tuple[float, float], what: str, reason: str
) -> NDArray[np.float64]:
    """``values`` finite, > 0 and within ``limits`` (inclusive), or an error naming ``name``, value and range."""
    arr = positive_array(name, values, unit)
    lo, hi = limits
    if np.any(arr < lo):
        first = float(arr[arr < lo].flat[0])
        raise ValueError(f"{name} = {first:.6g} {unit} is below the smallest accepted {what}, {lo:g} {unit} ({reason})")
    if np.any(arr > hi):
        first = float(arr[arr > hi].flat[0])
        raise ValueError(f"{name} = {first:.6g} {unit} is above the largest accepted {what}, {hi:g} {unit} ({reason})")
    return arr


def scalar(name: str, value: object, unit: str) -> float:
    """One real number (not a bool, a string, complex or an array), or ``TypeError`` naming ``name``."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a single real number in {unit}, got {_kind(value)} {show(value)}")
    return float(real_array(name, value, unit))


def positive_scalar(name: str, value: object, unit: str) -> float:
    """One finite number > 0, or ``TypeError`` (wrong type) / ``ValueError`` (wrong value) naming ``name``."""
    scalar(name, value, unit)
    return float(positive_array(name, value, unit))


def speed_kmh(speed: ArrayLike, name: str = "speed_kmh") -> NDArray[np.float64]:
    """Validated running speed(s) in km/h, within :data:`SPEED_RANGE_KMH`."""
    return ranged_array(
        name,
        speed,
        "km/h",
        SPEED_RANGE_KMH,
        "speed",
        "a running vehicle, up to the wheel-rail speed record of 575 km/h",
    )


def speed_ms(speed: ArrayLike, name: str = "speed_kmh") -> NDArray[np.float64]:
    """Validated speed in m/s from km/h (see :func:`speed_kmh`)."""
    return speed_kmh(speed, name) * KMH


def frequency(name: str, f_hz: ArrayLike) -> NDArray[np.float64]:
    """Validated frequency (or array of frequencies) in Hz, within :data:`FREQUENCY_RANGE_HZ`."""
    return ranged_array(
        name, f_hz, "Hz", FREQUENCY_RANGE_HZ, "frequency", "quasi-static below, beyond the model's validity above"
    )


def frequency_scalar(name: str, f_hz: object) -> float:
    """One validated frequency in Hz (see :func:`frequency`)."""
    scalar(name, f_hz, "Hz")
    return float(frequency(name, f_hz))


def frequency_grid(name: str, f_hz: ArrayLike) -> NDArray[np.float64]:
    """A validated frequency grid: one-dimensional, non-empty, strictly ascending, every node in range [Hz]."""
    f = np.atleast_1d(frequency(name, f_hz))
    if f.ndim != 1:
        raise ValueError(f"{name} must be one-dimensional, got shape {f.shape}")
    if f.size > 1 and np.any(np.diff(f) <= 0):
        i = int(np.flatnonzero(np.diff(f) <= 0)[0])
        raise ValueError(f"{name} must be strictly ascending, got {f[i]:.6g} Hz followed by {f[i + 1]:.6g} Hz")
    return f


def flag(name: str, value: object) -> bool:
    """A bool (``True``/``False`` or ``numpy.bool_``), or ``TypeError`` naming ``name`` (``"no"`` is not a flag)."""
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False, got {_kind(value)} {show(value)}")
    return bool(value)


def evaluations(n_speeds: int, n_nodes: int, what: str) -> None:
    """``ValueError`` before allocating if ``n_speeds × n_nodes`` exceeds :data:`MAX_EVALUATIONS`."""
    if n_speeds * n_nodes > MAX_EVALUATIONS:
        raise ValueError(
            f"{what} at {n_speeds} speeds on {n_nodes} frequency nodes is {n_speeds * n_nodes:.3g} evaluations, more "
            f"than the {MAX_EVALUATIONS:.3g} one call may use (memory budget {MEMORY_BUDGET_BYTES / 2**30:g} GiB); "
            "use fewer speeds per call"
        )


def whole_number(name: str, value: object, limits: tuple[int, int]) -> int:
    """An integer within ``limits`` (inclusive); ``TypeError`` for bools, floats and other types."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} must be a whole number (int), got {_kind(value)} {show(value)}")
    lo, hi = limits
    if not lo <= value <= hi:
        raise ValueError(f"{name} must be a whole number from {lo} to {hi}, got {show(value)}")
    return int(value)


def band(name: str, lo_hz: object, hi_hz: object) -> tuple[float, float]:
    """A validated frequency band ``lo < hi`` in Hz, both edges accepted frequencies."""
    lo = frequency_scalar(f"{name} lower edge", lo_hz)
    hi = frequency_scalar(f"{name} upper edge", hi_hz)
    if lo >= hi:
        raise ValueError(f"{name} band must have lower edge < upper edge, got ({lo!r}, {hi!r}) Hz")
    return lo, hi


def finite_result(what: str, values: ArrayLike, cause: str | Callable[[], str]) -> None:
    """``ValueError`` if any entry of the result ``values`` is NaN or infinite: a result is never non-finite.

    ``what`` names the result, ``cause`` says which inputs produced it (so the message can name them); a
    callable is only called to build the message.
    """
    arr = np.asarray(values)
    if arr.dtype == object:
        arr = arr.astype(complex)
    if not np.all(np.isfinite(arr)):
        bad = arr[~np.isfinite(arr)].flat[0]
        text = cause() if callable(cause) else cause
        raise ValueError(
            short(
                f"{what} is not finite ({bad}) for {text}: the inputs are outside what the model can compute",
                MESSAGE_LIMIT,
            )
        )


def read_limited(path: str | os.PathLike, limit: int, what: str) -> bytes:
    """The bytes of the regular file ``path`` of at most ``limit`` bytes, its size checked before it is read.

    ``what`` names the file in every message (``"vehicle file"``, ``"record"``): ``ValueError`` for a path that
    cannot be read (with the system's reason), a directory, a device, FIFO or socket (opened without blocking, so
    a FIFO swapped in after the check cannot hang the read), a file larger than ``limit`` (a sparse file of
    gigabytes is refused from its size, before a byte is read), or a read that fails.
    """
    where = short(str(path), 100)
    try:
        info = Path(path).stat()
    except (OSError, ValueError) as exc:
        raise ValueError(f"cannot read {what} {where}: {getattr(exc, 'strerror', None) or exc}") from None
    if not stat.S_ISREG(info.st_mode):
        kind = "a directory" if stat.S_ISDIR(info.st_mode) else "not a regular file (a device, FIFO or socket)"
        raise ValueError(f"{what} {where} is {kind}")
    if info.st_size > limit:
        raise ValueError(f"{what} {where} is {info.st_size} bytes, larger than the {limit} byte limit")
    try:
        # O_NONBLOCK: if the path was swapped for a FIFO after the check, opening it must not hang
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
    except OSError as exc:
        raise ValueError(f"cannot read {what} {where}: {exc.strerror}") from None
    with os.fdopen(fd, "rb") as fh:
        if not stat.S_ISREG(os.fstat(fh.fileno()).st_mode):
            raise ValueError(f"{what} {where} is not a regular file")
        try:
            data = fh.read(limit + 1)
        except OSError as exc:  # e.g. /proc/self/mem: a "regular file" whose read fails
            raise ValueError(f"cannot read {what} {where}: {exc.strerror or exc}") from None
    if len(data) > limit:
        raise ValueError(f"{what} {where} is larger than the {limit} byte limit")
    return data
