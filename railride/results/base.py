"""What every result shares: the :class:`Evidence` that computes each result once per vehicle and track, and the
:class:`FigureData` contract of a figure's data (equal-length ``columns()`` for its CSV file).
"""

from __future__ import annotations

import inspect
from collections.abc import Callable, Hashable, Mapping, Sequence
from typing import Any, Protocol

import numpy as np
from numpy.typing import ArrayLike

from railride.paper import BENDING_HZ, is_paper_vehicle
from railride.vehicle import PAPER_VEHICLE, Vehicle, checked_vehicle


def fine_bending_hz(lo_hz: float, hi_hz: float) -> tuple[float, ...]:
    """The bending frequencies from ``lo_hz`` to ``hi_hz`` in 0.1 Hz steps, as Fig. 13 and its claims scan them."""
    return tuple(float(x) for x in np.round(np.arange(lo_hz, hi_hz + 1e-9, 0.1), 1))


class Evidence:
    """A vehicle, a track, and everything computed for them, each computed once.

    Claim functions ask for the data they need with :meth:`compute`; two claims
    (and a chapter's figures) that need the same data share one computation.

    The claims are judged on the same inputs as the chapter that shows them: its track and the bending
    frequencies it sweeps (Fig. 11 at ``bending_hz``, Fig. 13 over their range in 0.1 Hz steps).

    Parameters
    ----------
    vehicle : Vehicle
    track : {"low", "high"}
        The track quality of the paper's section 5 ("low").
    bending_hz : sequence of float, optional
        The free-free bending frequencies of Fig. 11 [Hz] (default the paper's 7, 8, 9, 10 Hz); Fig. 13 and the
        claims on it cover their range in 0.1 Hz steps (:attr:`bending_hz_fine`).

    Raises
    ------
    TypeError
        If ``vehicle`` is not a Vehicle.
    ValueError
        For an unknown track, or bending frequencies outside what a vehicle accepts.

    Examples
    --------
    >>> import railride as rr
    >>> from railride.results import Evidence
    >>> ev = Evidence(rr.PAPER_VEHICLE)
    >>> a = ev.compute(rr.natural_frequencies)
    >>> a is ev.compute(rr.natural_frequencies)  # computed once
    True
    """

    def __init__(
        self, vehicle: Vehicle = PAPER_VEHICLE, track: str = "low", bending_hz: Sequence[float] | None = None
    ) -> None:
        from railride.track import track_coefficient

        self.vehicle = checked_vehicle("vehicle", vehicle)
        track_coefficient(track)
        self.track = track
        self.paper_vehicle = is_paper_vehicle(self.vehicle)
        self.bending_hz = _bending_grid(BENDING_HZ if bending_hz is None else bending_hz)
        self._memo: dict[Hashable, Any] = {}

    @property
    def bending_hz_fine(self) -> tuple[float, ...]:
        """The bending frequencies of Fig. 13: the range of ``bending_hz`` in 0.1 Hz steps [Hz].

        Returns
        -------
        tuple of float

        Examples
        --------
        >>> import railride as rr
        >>> from railride.results import Evidence
        >>> Evidence(rr.PAPER_VEHICLE, bending_hz=[8.0, 8.5]).bending_hz_fine
        (8.0, 8.1, 8.2, 8.3, 8.4, 8.5)
        """
        return fine_bending_hz(min(self.bending_hz), max(self.bending_hz))

    def compute(self, fn: Callable[..., Any], *args: Hashable, **kwargs: Hashable) -> Any:
        """``fn(vehicle, *args, **kwargs)``, computed on the first call and remembered.

        Calls are the same when they bind the same values to ``fn``'s parameters, an
        argument equal to its default counting as left out: ``compute(fig13_data)`` (as
        ``reproduce`` draws Fig. 13) and ``compute(fig13_data, track="low")`` (as a claim
        asks for it) share one computation.

        Parameters
        ----------
        fn : callable
            A function of the vehicle (such as a figure's data function).
        *args, **kwargs : hashable
            Its further arguments.

        Returns
        -------
        object
            What ``fn`` returns.

        Examples
        --------
        >>> import railride as rr
        >>> from railride.results import Evidence
        >>> ev = Evidence(rr.PAPER_VEHICLE)
        >>> ev.compute(rr.comfort_index, 250.0) is ev.compute(rr.comfort_index, 250.0)
        True
        """
        key = _call_key(fn, args, kwargs)
        if key not in self._memo:
            self._memo[key] = fn(self.vehicle, *args, **kwargs)
        return self._memo[key]

    def frequencies(self) -> dict[str, float]:
        """The carbody bounce, pitch and bending frequencies the claims are judged at [Hz].

        The paper's 1.17, 1.53 and 8 Hz for Table 1, the vehicle's own modes otherwise
        (:func:`railride.paper.resonance_frequencies`).

        Returns
        -------
        dict
            ``{"bounce": f, "pitch": f, "bending": f}`` [Hz].

        Examples
        --------
        >>> import railride as rr
        >>> from railride.results import Evidence
        >>> Evidence(rr.PAPER_VEHICLE).frequencies()
        {'bounce': 1.17, 'pitch': 1.53, 'bending': 8.0}
        """
        from railride.paper import resonance_frequencies

        return self.compute(resonance_frequencies)


def _bending_grid(bending_hz: Sequence[float]) -> tuple[float, ...]:
    from railride._checks import ranged_array
    from railride.vehicle import BENDING_FREQUENCY_RANGE_HZ

    values = ranged_array(
        "bending_hz", bending_hz, "Hz", BENDING_FREQUENCY_RANGE_HZ, "bending frequency", "as a vehicle accepts"
    )
    if values.ndim != 1 or values.size < 2:
        raise ValueError(f"bending_hz must list at least two bending frequencies, got {list(np.atleast_1d(values))}")
    return tuple(float(x) for x in values)


def _call_key(fn: Callable[..., Any], args: tuple, kwargs: dict[str, Any]) -> Hashable:
    """What ``fn(vehicle, *args, **kwargs)`` is called with, by parameter name, leaving out every argument equal to
    its parameter's default (as given where ``fn`` has no signature these arguments fit)."""
    try:
        signature = inspect.signature(fn)
        bound = signature.bind(None, *args, **kwargs)
    except (TypeError, ValueError):  # no signature (a builtin), or one these arguments do not fit: fn will say so
        return (fn, args, tuple(sorted(kwargs.items())))
    given = list(bound.arguments.items())[1:]  # (not the vehicle)
    return (fn, tuple((k, v) for k, v in given if not _is_default(v, signature.parameters[k].default)))


def _is_default(value: Any, default: Any) -> bool:
    if value is default:
        return True
    try:
        return type(value) is type(default) and bool(value == default)
    except (TypeError, ValueError):  # (arrays)
        return False


class FigureData(Protocol):
    """The data behind one figure: any object with a ``columns()`` method.

    The compute function ``figNN_data`` of each paper figure returns one (a
    small frozen dataclass); :func:`write_csv` writes its columns.
    """

    def columns(self) -> Mapping[str, ArrayLike]:
        """Equal-length columns (name -> values) for a CSV file, units in the names (``f_hz``, ``psd_...``).

        Returns
        -------
        mapping of str to array_like
            Columns of equal length, in the order they are written.
        """
        ...
