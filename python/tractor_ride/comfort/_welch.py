"""The Welch estimate of a one-sided PSD (:func:`psd`, :class:`PSD`) and the peak of a
spectrum, which :mod:`tractor_ride.comfort.spectra` (their public home, with the band RMS and
the transmissibility) and :mod:`tractor_ride.comfort.records` (the comparison of a measured
record with a run) both build on (private)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..errors import ParameterError
from ._signal import _as_signal

if TYPE_CHECKING:
    import pandas as pd


def _signal(x, name: str) -> np.ndarray:
    return _as_signal(x, name, min_size=4)


def _fs(fs) -> float:
    v = float(fs)
    if not (math.isfinite(v) and v > 0):
        raise ParameterError(f"fs = {fs!r} [Hz]: must be finite and > 0")
    return v


def _segment(n: int, fs: float, nperseg, overlap: float) -> tuple[int, int]:
    if nperseg is None:
        nperseg = min(n, 2 ** int(math.ceil(math.log2(10.0 * fs))))  # >= 10 s, df <= 0.1 Hz
    if isinstance(nperseg, bool) or int(nperseg) != nperseg or not 4 <= nperseg <= n:
        raise ParameterError(f"nperseg = {nperseg!r} [samples]: must be an integer in "
                             f"[4, {n}] (the signal length)")
    if not (0.0 <= float(overlap) < 1.0):
        raise ParameterError(f"overlap = {overlap!r} [-]: must be in [0, 1)")
    nperseg = int(nperseg)
    return nperseg, min(int(round(overlap * nperseg)), nperseg - 1)


@dataclass(frozen=True)
class PSD:
    """One-sided power spectral density.

    Attributes
    ----------
    frequency : numpy.ndarray
        Frequencies [Hz], from 0 to fs/2 in steps of fs/nperseg.
    density : numpy.ndarray
        PSD [unit^2/Hz].
    unit : str
        Unit of the signal (density unit is ``unit^2/Hz``).
    fs : float
        Sampling rate [Hz]. ``nperseg`` [samples] and ``window`` record the Welch settings.
    """

    frequency: np.ndarray
    density: np.ndarray
    unit: str = ""
    fs: float = 1.0
    nperseg: int = 0
    window: str = "hann"

    @property
    def density_unit(self) -> str:
        return f"({self.unit})^2/Hz" if self.unit else "1/Hz"

    def rms(self, fmin: float | None = None, fmax: float | None = None) -> float:
        """RMS [unit] in [fmin, fmax] [Hz]: ``sqrt(sum G(f_i) df)`` (Parseval over the band)."""
        df = self.frequency[1] - self.frequency[0]
        lo = -np.inf if fmin is None else float(fmin)
        hi = np.inf if fmax is None else float(fmax)
        if lo > hi:
            raise ParameterError(f"fmin = {fmin!r} > fmax = {fmax!r} [Hz]")
        m = (self.frequency >= lo) & (self.frequency <= hi)
        return float(np.sqrt(np.sum(self.density[m]) * df))

    def to_frame(self) -> pd.DataFrame:
        """The PSD as a DataFrame with columns ``frequency [Hz]`` and ``psd [unit^2/Hz]``."""
        import pandas as pd
        return pd.DataFrame({"frequency [Hz]": self.frequency,
                             f"psd [{self.density_unit}]": self.density})


def psd(x, fs: float, *, nperseg: int | None = None, window: str = "hann",
        overlap: float = 0.5, unit: str = "", detrend: str = "constant") -> PSD:
    """Welch power spectral density, one-sided, density scaling.

    Parameters
    ----------
    x : array_like
        Signal [unit] sampled at ``fs``.
    fs : float
        Sampling rate [Hz].
    nperseg : int, optional
        Segment length [samples]; default the next power of two >= 10 s (resolution
        <= 0.1 Hz), at most the signal length.
    window : str
        Window name accepted by :func:`scipy.signal.get_window` (``"hann"``, ``"boxcar"``...).
    overlap : float
        Segment overlap as a fraction of ``nperseg`` [-], in [0, 1).
    unit : str
        Unit of ``x``, carried to the result.
    detrend : str
        ``"constant"`` (remove each segment's mean), ``"linear"`` or ``"none"``.

    Returns
    -------
    PSD
        ``density`` [unit^2/Hz] at ``frequency`` [Hz]; ``density.sum() * df`` is the variance.
    """
    from scipy import signal as _sig
    a = _signal(x, "x")
    fs = _fs(fs)
    n, nov = _segment(a.size, fs, nperseg, overlap)
    try:
        _sig.get_window(window, n)
    except (ValueError, TypeError) as exc:
        raise ParameterError(f"window = {window!r}: not a scipy window ({exc})") from None
    if detrend not in ("constant", "linear", "none"):
        raise ParameterError(f"detrend = {detrend!r}: allowed 'constant', 'linear', 'none'")
    f, p = _sig.welch(a, fs, window=window, nperseg=n, noverlap=nov,
                      detrend=False if detrend == "none" else detrend,
                      return_onesided=True, scaling="density")
    return PSD(f, p, unit, fs, n, str(window))


def _peak(f: np.ndarray, p: np.ndarray, band) -> float:
    lo, hi = (float(v) for v in band)
    if not (0 <= lo < hi):
        raise ParameterError(f"band = {band!r} [Hz]: need 0 <= fmin < fmax")
    idx = np.flatnonzero((f >= lo) & (f <= hi))
    if idx.size == 0:
        raise ParameterError(f"band = {band!r} [Hz]: holds no frequency of the spectrum "
                             f"(resolution {f[1] - f[0]:.4g} Hz, up to {f[-1]:.4g} Hz)")
    i = int(idx[np.argmax(p[idx])])
    if 0 < i < f.size - 1 and p[i - 1] > 0 and p[i + 1] > 0 and p[i] > 0:
        y0, y1, y2 = np.log(p[i - 1]), np.log(p[i]), np.log(p[i + 1])
        den = y0 - 2 * y1 + y2
        if den < 0:  # parabolic refinement on the log-density
            shift = 0.5 * (y0 - y2) / den
            return float(f[i] + np.clip(shift, -0.5, 0.5) * (f[1] - f[0]))
    return float(f[i])
