"""Checks shared by the comfort and spectra functions (private)."""

from __future__ import annotations

import math

import numpy as np

from ..errors import ParameterError

_INF = math.inf
_Q1 = 1.0 / math.sqrt(2.0)


def _as_signal(x, name: str = "signal", min_size: int = 2) -> np.ndarray:
    """A 1-D finite float array of at least ``min_size`` samples, or a ParameterError naming it."""
    a = np.asarray(x, dtype=float)
    if a.ndim != 1 or a.size < min_size:
        raise ParameterError(f"{name}: expected a 1-D array of at least {min_size} samples, "
                             f"got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        i = int(np.flatnonzero(~np.isfinite(a))[0])
        raise ParameterError(f"{name}: sample {i} is {a[i]}; all samples must be finite")
    return a


#: The dimension of each unit :func:`_check_positive` is given, for a value as text with its
#: own unit ('4 h', '1 kHz').
_DIMENSIONS = {"Hz": "frequency", "s": "time"}


def _check_positive(value, name: str, unit: str) -> float:
    """``value`` [``unit``] as a finite float > 0 (text with a unit of the same dimension
    converted, '4 h' for a time in s), or a ParameterError naming it."""
    if isinstance(value, str) and unit in _DIMENSIONS:
        from ..units import to_si

        value = to_si(value, _DIMENSIONS[unit], name)
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} = {value!r}: expected a number [{unit}]") from None
    if not (math.isfinite(v) and v > 0.0):
        raise ParameterError(f"{name} = {value!r} [{unit}]: must be finite and > 0")
    return v

