"""Measured records: reading them to SI and comparing them with a simulated channel.

A record is a CSV file with a header ``time [s],seat_acc_z [m/s^2],...`` (units in brackets,
converted to SI); :func:`load_record` reads it and :func:`compare` sets a measured channel
beside a simulated one (PSDs on one grid, RMS and weighted RMS; paper section 3, Figures 10-12).
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..errors import ParameterError, RecordError, UnitError
from ..units import DIMENSIONS, SI_UNIT, parse_quantity
from .metrics import weighted_rms
from ._welch import _peak, _signal, psd

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["Comparison", "compare", "load_record"]


def _rate(t, name: str) -> float:
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 4 or not np.all(np.isfinite(t)):
        raise ParameterError(f"{name}: expected a finite 1-D time array of >= 4 samples [s]")
    dt = np.diff(t)
    if np.any(dt <= 0):
        raise ParameterError(f"{name}: time must increase strictly (sample "
                             f"{int(np.flatnonzero(dt <= 0)[0]) + 1})")
    # uniform to 0.1 % of a step: times written with a few decimals (a 256 Hz record at 1 us
    # resolution varies by 1.3e-4 of its step) are uniform; real gaps and jitter are not
    if np.max(np.abs(dt - dt.mean())) > 1e-3 * dt.mean() + 1e-12:
        raise ParameterError(f"{name}: not uniformly sampled (step {dt.min():.6g} to "
                             f"{dt.max():.6g} s); resample first")
    return 1.0 / float(dt.mean())


@dataclass(frozen=True)
class Comparison:
    """A measured record against a simulated channel (paper section 3, Figures 10-12).

    Attributes: ``frequency`` [Hz] (the measured PSD grid, up to the lower Nyquist frequency),
    ``measured_psd`` and ``simulated_psd`` [unit^2/Hz], ``summary`` (dict of RMS about the mean
    of each [unit], ``rms_difference`` = simulated - measured [unit], ``rms_relative_difference``
    [-], peak frequencies in ``band`` [Hz] and, with a weighting, the weighted RMS [unit]).
    """

    frequency: np.ndarray
    measured_psd: np.ndarray
    simulated_psd: np.ndarray
    summary: dict = field(default_factory=dict)
    unit: str = ""

    def to_frame(self) -> pd.DataFrame:
        import pandas as pd
        u = f"({self.unit})^2/Hz" if self.unit else "1/Hz"
        return pd.DataFrame({"frequency [Hz]": self.frequency,
                             f"measured [{u}]": self.measured_psd,
                             f"simulated [{u}]": self.simulated_psd})

    def to_series(self) -> pd.Series:
        import pandas as pd
        return pd.Series(self.summary, dtype=float)


def compare(measured_time, measured_values, simulated_time, simulated_values, *,
            segment: float = 10.0, band=(0.5, 20.0), weighting: str | None = None,
            unit: str = "") -> Comparison:
    """Compare a measured record with a simulated channel: PSDs, RMS, peaks, weighted RMS.

    Parameters
    ----------
    measured_time, measured_values : array_like
        Measured record, uniformly sampled [s], [unit].
    simulated_time, simulated_values : array_like
        Simulated channel, uniformly sampled [s], [unit] (any rate).
    segment : float
        Welch segment duration [s], the same for both (resolution 1/segment Hz).
    band : (float, float)
        Band for the peak search [Hz].
    weighting : str, optional
        ISO 2631-1 weighting for the weighted RMS of both (e.g. ``"Wk"`` for seat z).
    unit : str
        Unit of the values.

    Returns
    -------
    Comparison
        The simulated PSD is linearly interpolated onto the measured frequency grid.
    """
    fsm, fss = _rate(measured_time, "measured_time"), _rate(simulated_time, "simulated_time")
    xm, xs = _signal(measured_values, "measured_values"), _signal(simulated_values,
                                                                  "simulated_values")
    for t, x, nm in ((measured_time, xm, "measured"), (simulated_time, xs, "simulated")):
        if len(t) != x.size:
            raise ParameterError(f"{nm}_time and {nm}_values: lengths differ ({len(t)} and "
                                 f"{x.size})")
    seg = float(segment)
    if not (math.isfinite(seg) and seg > 0):
        raise ParameterError(f"segment = {segment!r} [s]: must be finite and > 0")
    pm = psd(xm, fsm, nperseg=min(xm.size, max(4, int(round(seg * fsm)))), unit=unit)
    ps = psd(xs, fss, nperseg=min(xs.size, max(4, int(round(seg * fss)))), unit=unit)
    m = pm.frequency <= min(fsm, fss) / 2
    f = pm.frequency[m]
    sim = np.interp(f, ps.frequency, ps.density)
    rm, rs = float(np.std(xm)), float(np.std(xs))
    if rm == 0.0:
        raise ParameterError("measured_values: constant record, the relative difference is "
                             "undefined")
    summary = {"measured_rms": rm, "simulated_rms": rs, "rms_difference": rs - rm,
               "rms_relative_difference": (rs - rm) / rm,
               "measured_peak_frequency": _peak(f, pm.density[m], band),
               "simulated_peak_frequency": _peak(ps.frequency, ps.density, band)}
    if weighting is not None:
        summary["measured_weighted_rms"] = weighted_rms(xm, fsm, weighting)
        summary["simulated_weighted_rms"] = weighted_rms(xs, fss, weighting)
    return Comparison(f, pm.density[m], sim, summary, unit)


# units that tractor_ride.units does not know (yet): (dimension, SI unit, factor to SI)
_LOCAL_UNITS = {"g": ("acceleration", "m/s^2", 9.80665), "mm/s2": ("acceleration", "m/s^2", 1e-3),
                "rad/s2": ("angular_acceleration", "rad/s^2", 1.0),
                "deg/s2": ("angular_acceleration", "rad/s^2", math.pi / 180.0),
                "rad/s": ("angular_velocity", "rad/s", 1.0),
                "deg/s": ("angular_velocity", "rad/s", math.pi / 180.0)}
_ORDER = ("time", "acceleration", "length", "force", "velocity", "angle", "pressure",
          "frequency", "dimensionless")


def _unit_factor(unit: str, where: str) -> tuple[str, float]:
    """(SI unit, factor) for a column unit: local table first, then tractor_ride.units."""
    key = unit.strip().replace("^", "").replace("²", "2").replace(" ", "")
    if key in _LOCAL_UNITS:
        _, si, factor = _LOCAL_UNITS[key]
        return si, factor
    for dim in _ORDER + tuple(d for d in DIMENSIONS if d not in _ORDER):
        try:
            return SI_UNIT[dim], parse_quantity(f"1 {unit}", dim, where)
        except UnitError:
            continue
    raise RecordError(f"{where}: unit [{unit}] is not known; use an SI unit such as m/s^2, "
                      "rad/s^2, m, N, s")


def load_record(path, *, with_units: bool = False, known_units=None):
    """Read a measured record CSV to SI arrays.

    The file may start with ``#`` comment lines; then a header whose first column is time and
    every column is ``name [unit]`` (``time [s],seat_acc_z [m/s^2]``); then one numeric row per
    sample, time strictly increasing.

    Parameters
    ----------
    path : str or path-like
        CSV file.
    with_units : bool
        Also return a dict of channel -> SI unit.
    known_units : mapping of str to str, optional
        The unit of a column whose header names none, by its name (the channels of
        ``tractor-ride simulate``'s table, which carry their units in the docs): a column
        without a unit and not in it is refused.

    Returns
    -------
    time : numpy.ndarray
        Time [s].
    channels : dict of str to numpy.ndarray
        Channels converted to SI (m/s^2, rad/s^2, m, N, ...).
    units : dict of str to str
        Only with ``with_units``.

    Raises
    ------
    RecordError
        Naming the file, the line and the problem.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise RecordError(f"{p}: cannot be read ({exc})") from None
    lines = text.splitlines()
    first = next((ln for ln in lines if ln.strip() and not ln.lstrip().startswith("#")), "")
    # the header's separator: a comma, else a semicolon, else a tab (road files' rule,
    # road/files.py; the exports of loggers that write decimal commas)
    delim = next((c for c in (",", ";", "\t") if c in first), ",")
    rows = [(i + 1, r) for i, r in enumerate(csv.reader(lines, delimiter=delim))
            if r and not r[0].lstrip().startswith("#") and any(c.strip() for c in r)]
    if not rows:
        raise RecordError(f"{p}: no header line (expected 'time [s],<channel> [<unit>],...')")
    hline, header = rows[0]
    names, factors, units = [], [], []
    for j, col in enumerate(header):
        col = col.strip()
        if not (col.endswith("]") and "[" in col):
            if known_units is None or col not in known_units:
                raise RecordError(f"{p}, line {hline}, column {j + 1}: header {col!r} has no "
                                  "unit; expected 'name [unit]'")
            col = f"{col} [{known_units[col]}]"
        name, unit = col[:-1].split("[", 1)
        name = name.strip()
        if not name or name in names:
            raise RecordError(f"{p}, line {hline}, column {j + 1}: empty or duplicate channel "
                              f"name {name!r}")
        si, factor = _unit_factor(unit, f"{p}, line {hline}, column {j + 1} ({name})")
        names.append(name), factors.append(factor), units.append(si)
    if len(names) < 2 or units[0] != "s":
        raise RecordError(f"{p}, line {hline}: the first column must be time in a time unit "
                          "and at least one channel must follow")
    data = np.empty((len(rows) - 1, len(names)))
    for k, (line, row) in enumerate(rows[1:]):
        if len(row) != len(names):
            raise RecordError(f"{p}, line {line}: {len(row)} fields, the header has "
                              f"{len(names)}")
        for j, cell in enumerate(row):
            try:
                v = float(cell)
            except ValueError:
                raise RecordError(f"{p}, line {line}, column {j + 1} ({names[j]}): "
                                  f"{cell.strip()!r} is not a number") from None
            if not math.isfinite(v):
                raise RecordError(f"{p}, line {line}, column {j + 1} ({names[j]}): value "
                                  f"{cell.strip()!r} is not finite")
            data[k, j] = v * factors[j]
    if data.shape[0] < 2:
        raise RecordError(f"{p}: fewer than 2 data lines")
    bad = np.flatnonzero(np.diff(data[:, 0]) <= 0)
    if bad.size:
        raise RecordError(f"{p}, line {rows[int(bad[0]) + 2][0]}: time does not increase "
                          f"({data[bad[0] + 1, 0]} s after {data[bad[0], 0]} s)")
    channels = {n: np.ascontiguousarray(data[:, j]) for j, n in enumerate(names) if j > 0}
    if with_units:
        return data[:, 0].copy(), channels, dict(zip(names[1:], units[1:]))
    return data[:, 0].copy(), channels

