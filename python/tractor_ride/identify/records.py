"""Rig-test records for :mod:`tractor_ride.identify`: reading CSV files to SI.

:class:`RigRecord` and :func:`read_record`: a CSV file whose first column is time and whose
other columns are channels, each header cell written ``name [unit]`` (for example
``time [s],acc [m/s^2]``); units are read with :func:`tractor_ride.units.parse_quantity`, and
``g`` is accepted as an acceleration unit (9.80665 m/s^2). Lines starting with ``#`` and blank
lines are skipped; every error names the file and line. The checks on sampled signals are in
:mod:`tractor_ride.identify.checks`, the parameter fragments in
:mod:`tractor_ride.identify.fragments`.
"""

from __future__ import annotations

import csv
import math
import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

import numpy as np

from ..errors import RecordError, UnitError
from ..units import SI_UNIT, parse_quantity

__all__ = ["RigRecord", "read_record", "as_record"]

G0 = 9.80665  # standard gravity [m/s^2], for channels recorded in g

# order in which the dimension of a channel is guessed from its unit
_INFER_ORDER = ("time", "acceleration", "velocity", "force", "length", "dimensionless",
                "angle", "frequency", "stiffness", "damping", "pressure", "mass")

_HEADER_CELL = re.compile(r"^\s*([^\[\]]*?)\s*(?:\[([^\[\]]*)\])?\s*$")


# ---------------------------------------------------------------------------------------------
# records


@dataclass(frozen=True, eq=False)
class RigRecord:
    """A sampled rig-test record: a time base and named channels in SI units.

    Parameters
    ----------
    time : numpy.ndarray
        Sample times [s], strictly increasing and uniformly spaced.
    channels : dict of str to numpy.ndarray
        Channel values in the SI unit of their dimension, one value per sample.
    dimensions : dict of str to str
        Dimension of each channel (``"acceleration"``, ``"force"``, ...).
    source : str
        File name (or a label) used in error messages.
    lines : numpy.ndarray, optional
        File line number of each sample, for error messages.
    """

    time: np.ndarray
    channels: dict
    dimensions: dict
    source: str = "record"
    lines: np.ndarray | None = None

    def __post_init__(self):
        t = np.asarray(self.time, dtype=float)
        if t.ndim != 1 or t.size < 2:
            raise RecordError(f"{self.source}: needs at least 2 samples, got {t.size}")
        for name, v in self.channels.items():
            if np.shape(v) != t.shape:
                raise RecordError(
                    f"{self.source}: channel {name!r} has {np.size(v)} samples, time has "
                    f"{t.size} (mismatched lengths)")
        dt = np.diff(t)
        if np.any(~(dt > 0)):
            i = int(np.flatnonzero(~(dt > 0))[0]) + 1
            raise RecordError(
                f"{self.where(i)}: time {t[i]!r} s does not exceed the previous sample "
                f"{t[i - 1]!r} s; time must be strictly increasing")
        med = float(np.median(dt))
        off = np.abs(dt - med) > 0.01 * med
        if np.any(off):
            i = int(np.flatnonzero(off)[0]) + 1
            raise RecordError(
                f"{self.where(i)}: non-uniform sampling, time step {dt[i - 1]:.6g} s against "
                f"the median {med:.6g} s; resample the record to a uniform time base")
        t.setflags(write=False)
        object.__setattr__(self, "time", t)

    @property
    def fs(self) -> float:
        """Sampling rate [Hz], from the mean time step."""
        return float((self.time.size - 1) / (self.time[-1] - self.time[0]))

    def where(self, i: int) -> str:
        """Location of sample ``i`` for messages: ``file:line N`` or ``source, sample i``."""
        if self.lines is not None:
            return f"{self.source}:line {int(self.lines[i])}"
        return f"{self.source}, sample {i}"

    def channel(self, name: str, dimension: str | None = None) -> np.ndarray:
        """Values of one channel [SI unit of its dimension].

        Parameters
        ----------
        name : str
            Channel name as in the header.
        dimension : str, optional
            Required dimension; a channel of another dimension is refused.
        """
        if name not in self.channels:
            raise RecordError(
                f"{self.source}: no channel {name!r}; channels are "
                f"{', '.join(repr(c) for c in self.channels) or 'none'}")
        if dimension is not None and self.dimensions[name] != dimension:
            raise RecordError(
                f"{self.source}: channel {name!r} is a {self.dimensions[name]}, expected a "
                f"{dimension} [{SI_UNIT[dimension]}]")
        return np.asarray(self.channels[name], dtype=float)

    def names(self, dimension: str | None = None) -> list[str]:
        """Channel names, optionally only those of one dimension, in file order."""
        return [n for n in self.channels if dimension is None or self.dimensions[n] == dimension]


def _unit_factor(unit: str, dimension: str, name: str) -> float:
    """SI factor of ``unit`` in ``dimension`` (``g`` accepted for acceleration)."""
    if dimension == "acceleration" and unit.strip() == "g":
        return G0
    return parse_quantity(f"1 {unit}", dimension, name)


def _infer_dimension(unit: str, name: str) -> tuple[str, float]:
    """Dimension and SI factor of a channel from its unit alone."""
    if unit.strip() == "g":
        return "acceleration", G0
    for dim in _INFER_ORDER:
        try:
            return dim, parse_quantity(f"1 {unit}", dim, name)
        except UnitError:
            continue
    raise UnitError(f"unit {unit!r} of channel {name!r} is not a known unit")


def _cells(src: str, line: int, text: str, delimiter: str = ",") -> list[str]:
    """The cells of one CSV line, or a RecordError naming the file and line."""
    try:
        return next(csv.reader([text], delimiter=delimiter))
    except csv.Error as exc:
        raise RecordError(f"{src}:line {line}: not a CSV line ({exc})") from None


def read_record(path, dimensions: Mapping[str, str] | None = None) -> RigRecord:
    """Read a rig-test record from a CSV file.

    The first non-comment line is the header, one cell per column written ``name [unit]``;
    the first column is time (``time [s]``, ``t [ms]``, ...), the others are channels, for
    example ``time [s],base [m/s^2],mass [m/s^2]`` or ``time [s],slip [%],force [kN]``.
    Values are converted to SI. Lines starting with ``#`` and blank lines are skipped.

    Parameters
    ----------
    path : str or os.PathLike
        The CSV file.
    dimensions : mapping of str to str, optional
        Required dimension of named channels (``{"acc": "acceleration"}``); a unit that does
        not belong to it is refused. Other channels take the dimension their unit implies.

    Returns
    -------
    RigRecord
        Time [s] and channels [SI].

    Raises
    ------
    RecordError
        For a missing file, a header without units, a row with the wrong number of fields, a
        cell that is not a finite number, or a time base that is not strictly increasing and
        uniform; the message names the file and line.
    """
    p = Path(path)
    src = str(p)
    dims_wanted = dict(dimensions or {})
    try:
        text = p.read_text(encoding="utf-8-sig")
    except OSError as exc:
        raise RecordError(f"{src}: cannot read the record ({exc.strerror or exc})") from None
    except UnicodeDecodeError as exc:
        line = p.read_bytes()[:exc.start].count(b"\n") + 1
        raise RecordError(f"{src}:line {line}: not a text record (byte {exc.start} is not "
                          f"UTF-8); a record is a CSV table such as 'time [s],acc [m/s^2]'") \
            from None
    if "\x00" in text:
        line = text[:text.index("\x00")].count("\n") + 1
        raise RecordError(f"{src}:line {line}: not a text record (it holds NUL bytes)")
    rows = [(i + 1, line) for i, line in enumerate(text.splitlines())
            if line.strip() and not line.lstrip().startswith("#")]
    if not rows:
        raise RecordError(f"{src}: empty file, expected a header such as 'time [s],acc [m/s^2]'")
    hline, htext = rows[0]
    # the header's separator: a comma, else a semicolon, else a tab (road files' rule,
    # road/files.py; the exports of loggers that write decimal commas)
    delim = next((c for c in (",", ";", "\t") if c in htext), ",")
    header = _cells(src, hline, htext, delim)
    names, factors, dims = [], [], []
    for col, cell in enumerate(header):
        m = _HEADER_CELL.match(cell)
        name = m.group(1) if m else cell.strip()
        unit = m.group(2) if m else None
        if not name:
            raise RecordError(f"{src}:line {hline}: column {col + 1} has no name")
        if name in names:
            raise RecordError(f"{src}:line {hline}: column name {name!r} appears twice")
        if unit is None:
            raise RecordError(
                f"{src}:line {hline}: column {name!r} has no unit; write it as "
                f"'{name} [unit]', for example 'time [s]' or 'acc [m/s^2]' ('[-]' if none)")
        try:
            if col == 0:
                dim, fac = "time", _unit_factor(unit, "time", name)
            elif name in dims_wanted:
                dim = dims_wanted[name]
                fac = _unit_factor(unit, dim, name)
            else:
                dim, fac = _infer_dimension(unit, name)
        except UnitError as exc:
            what = "the first column must be time; " if col == 0 else ""
            raise RecordError(f"{src}:line {hline}: {what}{exc}") from None
        names.append(name)
        factors.append(fac)
        dims.append(dim)
    missing = [n for n in dims_wanted if n not in names]
    if missing:
        raise RecordError(f"{src}:line {hline}: no column {missing[0]!r}; columns are "
                          f"{', '.join(repr(n) for n in names)}")
    ncol = len(names)
    data = np.empty((len(rows) - 1, ncol))
    lines = np.empty(len(rows) - 1, dtype=int)
    for r, (lineno, line) in enumerate(rows[1:]):
        fields = _cells(src, lineno, line, delim)
        if len(fields) != ncol:
            raise RecordError(
                f"{src}:line {lineno}: {len(fields)} fields, the header has {ncol} "
                f"(mismatched lengths)")
        for c, cell in enumerate(fields):
            try:
                v = float(cell)
            except ValueError:
                raise RecordError(
                    f"{src}:line {lineno}: column {names[c]!r}: {cell.strip()!r} is not a "
                    f"number") from None
            if not math.isfinite(v):
                raise RecordError(
                    f"{src}:line {lineno}: column {names[c]!r}: non-finite value "
                    f"{cell.strip()!r}")
            data[r, c] = v * factors[c]
        lines[r] = lineno
    if data.shape[0] < 2:
        raise RecordError(f"{src}: {data.shape[0]} data row(s), a record needs at least 2")
    channels = {n: data[:, c].copy() for c, n in enumerate(names) if c > 0}
    return RigRecord(time=data[:, 0].copy(), channels=channels,
                     dimensions={n: d for n, d in zip(names[1:], dims[1:])}, source=src,
                     lines=lines)


def as_record(source) -> RigRecord | None:
    """A :class:`RigRecord` from a record or a CSV path; None for anything else (arrays).

    Parameters
    ----------
    source : RigRecord, str, os.PathLike or array_like
        What the caller passed as a record.

    Returns
    -------
    RigRecord or None
    """
    if isinstance(source, RigRecord):
        return source
    if isinstance(source, (str, os.PathLike)):
        return read_record(source)
    return None


