"""Reading and writing road profiles and two-strip tracks as text tables.

File format
-----------
A plain-text table, comma-, semicolon-, tab- or whitespace-separated (the separator is taken
from the header line: the first of ``,`` ``;`` tab found, else whitespace)::

    # tractor-ride track: any comment lines start with '#'
    # spacing = 0.1 m          <- optional: only when there is no distance column
    distance [m], left [mm], right [mm]
    0.0, 0.00, 0.00
    0.1, 1.25, -0.40
    ...

* Lines that are blank or start with ``#`` are comments. A comment ``# spacing = <length>``
  gives a fixed spacing for a file without a distance column.
* The first other line is the header. Every column is named with its unit in brackets,
  ``name [unit]``; a length unit of :data:`tractor_ride.units.DIMENSIONS` (m, mm, cm, km, um).
  In a whitespace-separated file names cannot contain spaces.
* Column names, case-insensitive: distance ``distance``, ``x``, ``s``, ``position``,
  ``chainage``, ``station``; elevation (measured profiles) ``elevation``, ``z``, ``height``,
  ``h``, ``profile``; strips (tracks) ``left``/``right``, also ``z_left``, ``left_elevation``,
  ``elevation_left`` and so on. Other columns are read and ignored: they must be numbers, and
  a unit in their header must be a length's (a ``speed [m/s]`` column is refused).
* Each following line is one point; every column a finite number. Distances increase strictly.

Every problem raises :class:`~tractor_ride.errors.RoadError` with a message
``"<file>: line <n>: <problem>"``.

Large files: the rows are parsed by pyarrow's CSV reader (pandas' C reader for files with
comment lines among the rows or a whitespace separator) into arrays allocated once from the
number of lines, so a 10-million-row track loads in seconds and its memory stays a small
multiple of the data (``benchmarks/road_load.py`` records the figures); a file they refuse is
scanned line by line for the message. The arrays must fit the memory budget
(:data:`tractor_ride.limits.OUTPUT_BUDGET`).
"""

from __future__ import annotations

import os
import re

import numpy as np

from ..errors import RoadError, UnitError
from ..limits import array_bytes, check_budget
from ..units import parse_quantity
from .profile import Profile, Track, write_table  # noqa: F401 (write_table: files' writer)

__all__ = ["load_profile", "load_track", "load_file", "write_table"]

DISTANCE_NAMES = ("distance", "x", "s", "position", "chainage", "station")
ELEVATION_NAMES = ("elevation", "z", "height", "h", "profile")
_HEADER_CELL = re.compile(r"^\s*([^\[\]]+?)\s*\[([^\]]*)\]\s*$")
_WS_HEADER = re.compile(r"([^\s\[\]]+)\s*\[([^\]]*)\]")
_SPACING = re.compile(r"^#\s*spacing\s*[=:]\s*(.+?)\s*$", re.IGNORECASE)


class _Table:
    """Columns (SI, by lower-case name), the line of each row (found when a message needs it)
    and the file's metadata."""

    def __init__(self, path):
        self.path = os.fspath(path)
        self.columns: dict[str, np.ndarray] = {}
        self.units: dict[str, str] = {}
        self.n_rows = 0
        self.header_line = 0
        self.data_offset = 0
        self.spacing = None
        self.spacing_line = 0
        self._lines: np.ndarray | None = None

    def error(self, line, problem):
        where = f"line {line}: " if line else ""
        return RoadError(f"{self.path}: {where}{problem}")

    def line_of(self, i: int) -> int:
        """File line number of data row ``i`` (negative from the end), by one scan of the file
        the first time a message needs it."""
        if self._lines is None:
            lines = np.empty(self.n_rows, dtype=np.int64)
            k = 0
            with open(self.path, "rb") as fh:
                fh.seek(self.data_offset)
                for number, raw in enumerate(fh, start=self.header_line + 1):
                    s = raw.strip()
                    if s and not s.startswith(b"#") and k < self.n_rows:
                        lines[k] = number
                        k += 1
            self._lines = lines
        return int(self._lines[i]) if self.n_rows else self.header_line


def _length_factor(name, unit):
    """SI factor of a length unit, or None when ``unit`` is not one."""
    try:
        return parse_quantity(f"1 {unit}", "length", name)
    except UnitError:
        return None


#: Rows parsed per block of the fast readers (bounds the memory beside the result).
BLOCK_ROWS = 1 << 20


def _read_header(t: _Table, fh):
    """Comments, the spacing comment and the header line; leaves ``fh`` at the first data line.
    Returns (names, factors, separator)."""
    number = 0
    while True:
        raw = fh.readline()
        if not raw:
            raise t.error(0, "no header line; the first non-comment line must name the columns "
                             "with units, like 'distance [m], elevation [mm]'")
        number += 1
        try:
            line = raw.decode("utf-8-sig" if number == 1 else "utf-8").strip()
        except UnicodeDecodeError:
            raise t.error(number, "not a text table (the line is not UTF-8 text); a road file "
                                  "is a table such as 'distance [m], elevation [mm]'") from None
        if "\x00" in line:
            raise t.error(number, "not a text table (it holds NUL bytes)")
        if not line or line.startswith("#"):
            m = _SPACING.match(line)
            if m:
                try:
                    t.spacing = parse_quantity(m.group(1), "length", "spacing")
                except UnitError as exc:
                    raise t.error(number, f"spacing {m.group(1)!r} is not a length: {exc}")
                t.spacing_line = number
            continue
        break
    sep = next((c for c in (",", ";", "\t") if c in line), None)
    if sep is None:
        cells = _WS_HEADER.findall(line)
        rest = _WS_HEADER.sub("", line).strip()
        if not cells or rest:
            raise t.error(number, f"header {line[:80]!r} must name every column with its "
                                  f"unit in brackets, like 'distance [m] elevation [mm]'")
    else:
        cells = []
        for cell in line.split(sep):
            m = _HEADER_CELL.match(cell)
            if not m:
                raise t.error(number, f"header column {cell.strip()[:40]!r} names no unit; "
                                      f"write it like 'elevation [mm]'")
            cells.append(m.groups())
    names, factors = [], []
    for name, unit in cells:
        key = name.strip().lower()
        if key in names:
            raise t.error(number, f"column {name!r} appears twice in the header")
        f = _length_factor(key, unit)
        if f is None:
            raise t.error(number, f"column {name!r}: unit {unit!r} is not a length "
                                  f"unit; allowed: m, mm, cm, km, um")
        names.append(key)
        factors.append(f)
        t.units[key] = unit.strip()
    t.header_line = number
    t.data_offset = fh.tell()
    return names, factors, sep


def _count_lines(fh, start: int) -> int:
    """Lines from byte ``start`` to the end (an upper bound of the data rows)."""
    fh.seek(start)
    n, last = 0, b"\n"
    for block in iter(lambda: fh.read(1 << 20), b""):
        n += block.count(b"\n")
        last = block[-1:]
    fh.seek(start)
    return n + (last != b"\n")


def _fill_arrow(fh, names, sep, out, progress, total) -> int:
    """Data rows into ``out`` with pyarrow's CSV reader (threads, exact float parsing);
    raises ValueError (pyarrow.ArrowInvalid) on anything it cannot parse."""
    import pyarrow as pa
    from pyarrow import csv as pacsv

    cols = [f"c{j}" for j in range(len(names))]
    reader = pacsv.open_csv(
        fh, read_options=pacsv.ReadOptions(column_names=cols, block_size=1 << 20),
        parse_options=pacsv.ParseOptions(delimiter=sep, ignore_empty_lines=True),
        convert_options=pacsv.ConvertOptions(column_types={c: pa.float64() for c in cols}))
    k = 0
    try:
        for batch in reader:
            m = batch.num_rows
            if k + m > out[0].size:
                raise ValueError("more rows than lines")
            for j in range(len(cols)):
                col = batch.column(j)
                if col.null_count:
                    raise ValueError("empty or NaN cell")
                out[j][k:k + m] = col.to_numpy(zero_copy_only=False)
            k += m
            if progress is not None:
                progress(k, total)
    finally:
        reader.close()  # its read-ahead threads stop before anyone else reads the file
    return k


def _fill_pandas(fh, names, sep, out, progress, total) -> int:
    """Data rows into ``out`` with pandas' C reader (comment lines, whitespace separators);
    raises ValueError (pandas' ParserError included) on anything it cannot parse."""
    import pandas as pd

    reader = pd.read_csv(fh, sep=sep or r"\s+", header=None, names=list(range(len(names))),
                         comment="#", skip_blank_lines=True, dtype=np.float64, engine="c",
                         chunksize=BLOCK_ROWS,
                         skipinitialspace=True)
    k = 0
    with reader:
        for chunk in reader:
            m = len(chunk)
            if k + m > out[0].size:
                raise ValueError("more rows than lines")
            for j in range(len(names)):
                out[j][k:k + m] = chunk[j].to_numpy(dtype=np.float64)
            k += m
            if progress is not None:
                progress(k, total)
    return k


def _scan(t: _Table, names, sep):
    """The first bad data line, line by line (the message of a file the fast readers refused):
    raises RoadError naming the line and the problem; returns if it finds none."""
    with open(t.path, "rb") as fh:
        fh.seek(t.data_offset)
        for number, raw in enumerate(fh, start=t.header_line + 1):
            try:
                line = raw.decode("utf-8").strip()
            except UnicodeDecodeError:
                raise t.error(number, "not UTF-8 text") from None
            if not line or line.startswith("#"):
                continue
            cells = line.split(sep) if sep else line.split()
            if len(cells) != len(names):
                raise t.error(number, f"{len(cells)} values, but the header on line "
                                      f"{t.header_line} names {len(names)} columns")
            for name, cell in zip(names, cells):
                try:
                    v = float(cell)
                except ValueError:
                    raise t.error(number, f"{name} = {cell.strip()[:40]!r} is not a number") \
                        from None
                if not np.isfinite(v):
                    raise t.error(number, f"{name} = {cell.strip()!r} is not finite")


def _read_table(path, progress=None) -> _Table:
    """Read a road table: the header by hand, the rows with pyarrow (or pandas' C reader for
    comment lines and whitespace separators) into arrays allocated once; a file they refuse
    is scanned line by line for the message. ``progress(rows, upper bound)`` is called per
    block of rows."""
    t = _Table(path)
    try:
        fh = open(t.path, "rb")
    except OSError as exc:
        raise RoadError(f"{t.path}: cannot read the file ({exc.strerror or exc})") from None
    with fh:
        names, factors, sep = _read_header(t, fh)
        total = _count_lines(fh, t.data_offset)
        check_budget(array_bytes(total, len(names) + 2),
                     f"the {len(names)} columns of {total} lines of {t.path}", "read a shorter road")
        out = [np.empty(total) for _ in names]
        n = None
        readers = []
        if sep is not None and len(sep) == 1:
            try:
                import pyarrow  # noqa: F401

                readers.append(_fill_arrow)
            except ImportError:  # the pandas reader does the same, slower
                pass
        readers.append(_fill_pandas)
        for fill in readers:
            # each reader on a file object of its own: a reader that failed may still have
            # read ahead from the one it had (pyarrow reads in threads)
            with open(t.path, "rb") as data:
                data.seek(t.data_offset)
                try:
                    n = fill(data, names, sep, out, progress, total)
                    break
                except ValueError:  # a cell or row the reader refused: the next, then the scan
                    continue
        if n is None:
            _scan(t, names, sep)
            raise t.error(0, "cannot be read as a table of numbers")
    t.n_rows = n
    for j, name in enumerate(names):
        col = out[j]
        if n < col.size:
            col.resize(n, refcheck=False)  # in place: the rows were fewer than the lines
        if not np.isfinite(col).all():  # NaN, inf or an empty cell: the scan names the line
            _scan(t, names, sep)
            i = int(np.flatnonzero(~np.isfinite(col))[0])
            raise t.error(t.line_of(i), f"{name} = {col[i]!r} is not finite")
        if factors[j] != 1.0:
            col *= factors[j]
        col.setflags(write=False)  # owned and read-only: a Profile takes it without a copy
        t.columns[name] = col
    return t


def _pick(table, accepted, what, required=True):
    for name in table.columns:
        if name in accepted:
            return name
    if required:
        raise table.error(table.header_line, f"no {what} column; found "
                                             f"{', '.join(repr(c) for c in table.columns)}, "
                                             f"expected one of {', '.join(accepted)}")
    return None


def _strip_names(side):
    return (side, side[0], f"z_{side}", f"{side}_elevation", f"elevation_{side}",
            f"{side} elevation", f"elevation {side}", f"{side}_z", f"z{side[0]}")


def _distances(table, min_points):
    n = table.n_rows
    if n < min_points:
        last = table.line_of(-1) if n else table.header_line
        raise table.error(last, f"only {n} data points; at least {min_points} are needed")
    name = _pick(table, DISTANCE_NAMES, "distance", required=False)
    if name is None:
        if table.spacing is None:
            raise table.error(table.header_line, "no distance column and no '# spacing = "
                                                 "<length>' comment giving a fixed spacing")
        if not table.spacing > 0:
            raise table.error(table.spacing_line, f"spacing {table.spacing} m must be positive")
        return np.arange(n) * table.spacing, None
    x = table.columns[name]
    d = np.diff(x)
    if np.any(d <= 0):
        i = int(np.flatnonzero(d <= 0)[0])
        a, b = table.line_of(i), table.line_of(i + 1)
        if d[i] == 0:
            raise table.error(b, f"distance {x[i + 1]:g} m duplicates the distance on line "
                                 f"{a}; distances must increase strictly")
        raise table.error(b, f"distance {x[i + 1]:g} m is less than {x[i]:g} m on line {a}; "
                             f"distances must increase strictly")
    return x, name


def _check_length(table, profile, min_length):
    if min_length is not None and profile.length < float(min_length):
        raise table.error(table.line_of(-1), f"the profile is {profile.length:g} m long, "
                                           f"shorter than the {float(min_length):g} m needed")


def _finish(table, profile, dx, detrend, min_length):
    _check_length(table, profile, min_length)
    if dx is not None:
        profile = profile.resample(dx)
    if detrend not in (None, "none"):
        profile = profile.detrend(detrend)
    return profile


def load_profile(path, *, dx=None, detrend=None, min_points: int = 4, min_length=None,
                 name: str | None = None, progress=None) -> Profile:
    """Read a measured profile: distance and elevation columns with units.

    Parameters
    ----------
    path : str or path-like
        Text table in the format of the module notes, with an elevation column and either a
        distance column or a ``# spacing = <length>`` comment.
    dx : float, optional
        Resample to this uniform spacing [m] (linear interpolation); default as read.
    detrend : {None, "mean", "linear"}
        Subtract the mean or the least-squares line of the elevation [m].
    min_points : int
        Fewest data points accepted.
    min_length : float, optional
        Shortest profile accepted [m], for example the distance a run needs.
    name : str, optional
        Label; default the file name.
    progress : callable(rows, total), optional
        Called as blocks of rows are read (``total`` is the number of lines after the header,
        an upper bound of the rows); the command line draws it as a progress bar.

    Returns
    -------
    Profile
        In SI units; ``meta`` records the source file and the units read.

    Raises
    ------
    RoadError
        Naming the file, the line and the problem.
    """
    t = _read_table(path, progress)
    x, xname = _distances(t, min_points)
    zname = _pick(t, ELEVATION_NAMES, "elevation")
    meta = {"source": t.path, "units": dict(t.units), "columns": (xname, zname)}
    prof = Profile(x, t.columns[zname], name=name or os.path.basename(t.path), meta=meta)
    return _finish(t, prof, dx, detrend, min_length)


def load_file(path, *, progress=None, name: str | None = None) -> Profile:
    """A road file read once: a :class:`Track` when it has left and right strips, else a
    :class:`Profile` (:func:`load_track`, :func:`load_profile`).

    Parameters
    ----------
    path : str or path-like
        A table with units in its header (format in the module notes).
    progress : callable(done, total), optional
        Called per block of rows read.
    name : str, optional
        Label; default the file name.

    Returns
    -------
    Track or Profile
        Distances and elevations in m.

    Raises
    ------
    RoadError
        Naming the file, the line and what is wrong.
    """
    t = _read_table(path, progress)
    x, xname = _distances(t, 4)
    label = name or os.path.basename(t.path)
    lname = _pick(t, _strip_names("left"), "left strip", required=False)
    rname = _pick(t, _strip_names("right"), "right strip", required=False)
    if lname and rname:
        meta = {"source": t.path, "units": dict(t.units), "columns": (xname, lname, rname)}
        return Track.from_strips(x, t.columns[lname], t.columns[rname], name=label, meta=meta)
    zname = _pick(t, ELEVATION_NAMES, "elevation (or left and right strip)")
    meta = {"source": t.path, "units": dict(t.units), "columns": (xname, zname)}
    return Profile(x, t.columns[zname], name=label, meta=meta)


def load_track(path, *, dx=None, detrend=None, min_points: int = 4, min_length=None,
               name: str | None = None, progress=None) -> Track:
    """Read two-strip track ordinates: left and right elevation columns with units.

    For a user who holds the ordinates of a test track (for example those of ISO 5008) as a
    table in the format of the module notes: ``left`` and ``right`` columns and either a
    distance column or a fixed ``# spacing``. Parameters as :func:`load_profile`; resampling
    and detrending act on both strips.

    Returns
    -------
    Track
        Its elevation is the mean of the strips (the half model's input).
    """
    t = _read_table(path, progress)
    x, xname = _distances(t, min_points)
    lname = _pick(t, _strip_names("left"), "left strip")
    rname = _pick(t, _strip_names("right"), "right strip")
    meta = {"source": t.path, "units": dict(t.units), "columns": (xname, lname, rname)}
    label = name or os.path.basename(t.path)
    track = Track.from_strips(x, t.columns[lname], t.columns[rname], name=label, meta=meta)
    _check_length(t, track, min_length)
    left, right = track.strip("left"), track.strip("right")
    if dx is not None:
        left, right = left.resample(dx), right.resample(dx)
    if detrend not in (None, "none"):
        left, right = left.detrend(detrend), right.detrend(detrend)
    if dx is None and detrend in (None, "none"):
        return track
    return Track.from_strips(left.distance, left.elevation, right.elevation, name=label,
                             meta={**meta, "resampled_dx": dx, "detrended": detrend})
