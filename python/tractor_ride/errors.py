"""Typed errors of tractor-ride.

Every error raised on bad input is a subclass of :class:`TractorRideError`, so a caller can
catch them all, and of :class:`ValueError` where the input value is at fault. The message names
the parameter (or file, line, channel), the value given, the unit and what is allowed.

The command line prints the message of a :class:`TractorRideError` as one line and exits with
1 (2 for a :class:`UsageError`); any other exception is a bug and keeps its traceback.
"""

from __future__ import annotations

__all__ = [
    "TractorRideError",
    "ParameterError",
    "UnitError",
    "ModelError",
    "EquilibriumError",
    "SolverError",
    "RoadError",
    "RecordError",
    "BudgetError",
    "StudyError",
    "StoreError",
    "ClusterError",
    "OutputError",
    "UsageError",
    "DependencyError",
    "PlausibilityWarning",
]


class TractorRideError(Exception):
    """Base class of every error raised by tractor-ride."""


class ParameterError(TractorRideError, ValueError):
    """A parameter (or parameter file) is unknown, of the wrong unit, non-finite or out of range.

    An unknown name read from a parameter set (``params["chassis.mas"]``) raises the subclass
    :class:`UnknownParameterError`, which is a :class:`KeyError` too."""


class UnknownParameterError(ParameterError, KeyError):
    """A parameter name that is not in the schema; the message names close matches.

    Also a :class:`KeyError`, so that a parameter set keeps the semantics of a mapping
    (``"x" in params`` is False, ``params.get("x")`` is None) while the error a caller sees
    is the project's, with a readable message (not the quoted key of a bare KeyError).
    """

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


class UnitError(ParameterError):
    """A value carries a unit that cannot be read or does not fit the quantity."""


class ModelError(TractorRideError, ValueError):
    """A model configuration that cannot be built (for example an unknown case or channel)."""


class EquilibriumError(ModelError):
    """The set-up cannot carry its static load (travel, precharge, tyre lift-off at rest)."""


class SolverError(TractorRideError, RuntimeError):
    """The integration failed: step-size underflow, non-finite state or work budget exhausted.

    Attributes
    ----------
    time : float
        Simulated time at the failure [s].
    quantity : str
        Name of the state or quantity that failed.
    """

    def __init__(self, message: str, time: float = float("nan"), quantity: str = ""):
        super().__init__(message)
        self.time = time
        self.quantity = quantity


class RoadError(TractorRideError, ValueError):
    """A road profile or track file that cannot be used."""


class RecordError(TractorRideError, ValueError):
    """A measured record (rig test, measured channel) that cannot be used."""


class BudgetError(ParameterError):
    """A run or road whose arrays would exceed the memory budget
    (:data:`tractor_ride.limits.OUTPUT_BUDGET`); the message gives the figure."""


class StudyError(TractorRideError, RuntimeError):
    """A study whose runs failed: all of them, or some where the caller asked for all.

    Attributes
    ----------
    failed : dict of str to str
        The failed cases or points and their errors.
    """

    def __init__(self, message: str, failed=None):
        super().__init__(message)
        self.failed = dict(failed or {})


class StoreError(TractorRideError, OSError):
    """A study store (SQLite file) that cannot be opened, read or written: damaged, not a
    tractor-ride store, or in a folder that cannot be written. Never overwritten."""


class ClusterError(TractorRideError, ConnectionError):
    """A Dask scheduler address that is malformed or cannot be reached."""


class OutputError(TractorRideError, OSError):
    """An output folder or file that cannot be written."""


class UsageError(TractorRideError, ValueError):
    """A command-line option that does not apply to the command, or options that conflict
    (the command line exits with 2, as for any other usage error)."""


class DependencyError(TractorRideError, ImportError):
    """An optional dependency that a feature needs is not installed (the message says what to
    install)."""


class PlausibilityWarning(UserWarning):
    """An input or a result that is valid but outside what a tractor ride makes plausible: a
    parameter outside its plausible band, a spatial run on a one-strip road, tyre loads of
    several times the static load (:mod:`tractor_ride.plausibility` lists the rules). Issued
    through :mod:`warnings`; the command line prints it as ``tractor-ride: warning: ...``."""
