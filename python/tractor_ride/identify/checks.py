"""Checks on sampled rig signals shared by the identifications, and uncertainty propagation.

Each check raises :class:`tractor_ride.errors.RecordError` (or ``ParameterError`` for a bad
argument) with a message that says what is wrong and where (file, line or sample).
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np

from ..errors import ParameterError, RecordError, UnitError
from ..units import SI_UNIT, to_si
from .records import RigRecord



def sample_rate(fs, name: str = "fs") -> float:
    """A finite positive sampling rate, or a ParameterError.

    Parameters
    ----------
    fs : float or str
        Sampling rate [Hz], a number or text such as ``"500 Hz"``.
    name : str
        Name in messages.

    Returns
    -------
    float
        Sampling rate [Hz].
    """
    try:
        f = to_si(fs, "frequency", name)
    except UnitError as exc:
        raise ParameterError(str(exc)) from None
    if not (math.isfinite(f) and f > 0):
        raise ParameterError(f"{name} = {fs!r} Hz: must be a finite positive sampling rate")
    return f


def positive(value, dimension: str, name: str) -> float:
    """A finite positive SI value from a number or text with a unit, or a ParameterError.

    Parameters
    ----------
    value : float or str
        The value, SI or text with a unit (``"1200 kg"``); None means missing.
    dimension : str
        Its dimension (see :data:`tractor_ride.units.DIMENSIONS`).
    name : str
        Name in messages.

    Returns
    -------
    float
        The SI value.
    """
    if value is None:
        raise ParameterError(f"{name} is required [{SI_UNIT[dimension]}]")
    v = to_si(value, dimension, name)
    if not (math.isfinite(v) and v > 0):
        # text carries its own unit ("0 kg"); a bare number is in the SI unit
        shown = repr(value) if isinstance(value, str) else f"{value!r} {SI_UNIT[dimension]}"
        raise ParameterError(f"{name} = {shown}: must be a finite positive number "
                             f"[{SI_UNIT[dimension]}]")
    return v


def locator(source: str, fs: float, record: RigRecord | None) -> Callable[[int], str]:
    """Function giving the location of sample i: file line for records, else sample and time.

    Parameters
    ----------
    source : str
        Name of the signal for arrays.
    fs : float
        Sampling rate [Hz], for the time of a sample.
    record : RigRecord or None
        The record the signal came from, if any.

    Returns
    -------
    callable
        ``where(i) -> str``.
    """
    if record is not None:
        return record.where
    return lambda i: f"{source}: sample {i} (t = {i / fs:.6g} s)"


def check_signal(x, name: str, where: Callable[[int], str], min_samples: int,
                 clip_check: bool = True) -> np.ndarray:
    """A 1-D finite float array of at least ``min_samples`` samples, not clipped.

    Parameters
    ----------
    x : array_like
        The signal.
    name : str
        Its name in messages.
    where : callable
        Location of a sample index for messages.
    min_samples : int
        Fewest samples accepted.
    clip_check : bool
        Also refuse a signal that sits at its extreme value for 3 or more consecutive samples,
        or for 4 or more samples in all (the mark of a saturated sensor or amplifier).
    """
    try:
        a = np.array(x, dtype=float)  # a copy: results never share the caller's buffer
    except (TypeError, ValueError):
        raise RecordError(f"{name}: not a numeric array") from None
    if a.ndim != 1:
        raise RecordError(f"{name}: expected a 1-D array of samples, got shape {a.shape}")
    if a.size < min_samples:
        raise RecordError(
            f"{name}: record too short, {a.size} samples; at least {min_samples} needed")
    bad = ~np.isfinite(a)
    if np.any(bad):
        i = int(np.flatnonzero(bad)[0])
        raise RecordError(f"{where(i)}: {name} has a non-finite value ({a[i]!r})")
    if clip_check:
        check_clipping(a, name, where)
    return a


def check_clipping(a: np.ndarray, name: str, where: Callable[[int], str],
                   ignore_leading: bool = False) -> None:
    """Refuse a signal that is flat at its maximum or minimum (a saturated channel).

    Parameters
    ----------
    a : numpy.ndarray
        The signal.
    name : str
        Its name in messages.
    where : callable
        Location of a sample index for messages.
    ignore_leading : bool
        Do not take a flat run at the very start of the record (a pre-trigger level, such as
        the free fall before a drop test's impact) as clipping.

    Raises
    ------
    RecordError
        When 3 or more consecutive samples, or 4 or more in all, sit at the extreme value.
    """
    if ignore_leading and a.size > 1 and a[1] == a[0]:
        k = int(np.argmax(a != a[0])) if np.any(a != a[0]) else a.size
        a = a[k:]
        where_inner = where
        where = lambda i: where_inner(i + k)  # noqa: E731
        if a.size == 0:
            return
    lo, hi = float(a.min()), float(a.max())
    span = hi - lo
    if span <= 0:
        return
    tol = 1e-9 * span
    for level, kind in ((hi, "maximum"), (lo, "minimum")):
        at = np.abs(a - level) <= tol
        n_at = int(at.sum())
        # longest run of consecutive samples at the level
        edges = np.diff(np.concatenate(([0], at.astype(np.int8), [0])))
        starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)
        run = int((ends - starts).max())
        if run >= 3 or n_at >= 4:
            i = int(starts[np.argmax(ends - starts)])
            raise RecordError(
                f"{where(i)}: {name} is clipped at its {kind} {level:.6g}: {n_at} samples sit "
                f"at that value ({run} in a row); the sensor or amplifier saturated, re-record "
                f"with a larger range")


def check_same_length(a: np.ndarray, b: np.ndarray, name_a: str, name_b: str) -> None:
    """Refuse two channels of different lengths.

    Parameters
    ----------
    a, b : numpy.ndarray
        The channels.
    name_a, name_b : str
        Their names in the message.
    """
    if a.shape != b.shape:
        raise RecordError(
            f"mismatched lengths: {name_a} has {a.size} samples, {name_b} has {b.size}")



def propagate(f: Callable[[np.ndarray], np.ndarray], x: np.ndarray, cov: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray]:
    """Values and standard deviations of ``f(x)`` by first-order propagation of ``cov``.

    Parameters
    ----------
    f : callable
        Function of the input vector, returning a vector.
    x : numpy.ndarray
        Input values.
    cov : numpy.ndarray
        Covariance of the inputs.

    Returns
    -------
    values, std : numpy.ndarray
        ``f(x)`` and the standard deviation of each output; the Jacobian is taken by central
        differences with steps scaled to each input.
    """
    x = np.asarray(x, dtype=float)
    y0 = np.atleast_1d(f(x))
    jac = np.empty((y0.size, x.size))
    for j in range(x.size):
        h = 1e-6 * max(abs(x[j]), math.sqrt(abs(cov[j, j])) if cov[j, j] > 0 else 0.0, 1e-12)
        xp, xm = x.copy(), x.copy()
        xp[j] += h
        xm[j] -= h
        jac[:, j] = (np.atleast_1d(f(xp)) - np.atleast_1d(f(xm))) / (2 * h)
    var = np.einsum("ij,jk,ik->i", jac, cov, jac)
    return y0, np.sqrt(np.clip(var, 0.0, None))

