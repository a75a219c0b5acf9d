"""Spectra of ride signals: Welch PSD, one-third-octave band RMS, transmissibility.

All spectra are one-sided (energy of negative frequencies folded in), so that the density
integrates over [0, fs/2] to the variance of the signal (Parseval). The Welch estimate itself
(:func:`psd`, :class:`PSD`) lives in the private ``comfort._welch``, which the records build on
too. Measured records and their comparison with a run are in
:mod:`tractor_ride.comfort.records`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..errors import ParameterError
from ._welch import PSD, _fs, _peak, _segment, _signal, psd  # noqa: F401 (PSD, psd: public here)
from .weighting import weighting_response

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["PSD", "psd", "ThirdOctave", "third_octave_rms", "Transmissibility",
           "transmissibility", "dominant_frequency", "Comparison", "compare", "load_record"]


@dataclass(frozen=True)
class ThirdOctave:
    """One-third-octave band RMS values (base-10 bands of IEC 61260-1).

    Attributes: ``nominal`` and ``centre`` = 10^(n/10) [Hz], band edges ``lower``/``upper`` =
    centre * 10^(-+1/20) [Hz], ``rms`` [unit] of each band, ``unit``.
    """

    nominal: np.ndarray
    centre: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    rms: np.ndarray
    unit: str = ""

    def to_frame(self) -> pd.DataFrame:
        import pandas as pd
        return pd.DataFrame({"nominal [Hz]": self.nominal, "centre [Hz]": self.centre,
                             "lower [Hz]": self.lower, "upper [Hz]": self.upper,
                             f"rms [{self.unit}]": self.rms})


_NOMINAL = (1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0)  # IEC 61260-1 Annex E


def _band_power(p: PSD, lo: float, hi: float) -> float:
    """Integral of the density over [lo, hi] [Hz], bins apportioned by overlap."""
    df = p.frequency[1] - p.frequency[0]
    left = np.maximum(p.frequency - df / 2, lo)
    right = np.minimum(p.frequency + df / 2, hi)
    return float(np.sum(p.density * np.clip(right - left, 0.0, None)))


def third_octave_rms(x, fs: float, *, fmin: float = 0.5, fmax: float = 80.0,
                     nperseg: int | None = None, window: str = "hann",
                     weighting: str | None = None, unit: str = "") -> ThirdOctave:
    """One-third-octave band RMS spectrum by integrating a Welch PSD over each band.

    Parameters
    ----------
    x : array_like
        Signal [unit] at ``fs``.
    fs : float
        Sampling rate [Hz].
    fmin, fmax : float
        Lowest and highest band centre [Hz]; bands whose upper edge exceeds fs/2 are dropped.
    nperseg : int, optional
        Welch segment [samples]; default fine enough for four bins in the lowest band.
    window : str
        Welch window.
    weighting : str, optional
        Multiply each band by the analogue weighting at its centre frequency (ISO 2631-1
        clause 6.4.2, band method).
    unit : str
        Unit of ``x``.

    Returns
    -------
    ThirdOctave
        Band RMS [unit]; their root-sum-square is the RMS within the covered range.
    """
    a = _signal(x, "x")
    fs = _fs(fs)
    if not (0 < float(fmin) <= float(fmax)):
        raise ParameterError(f"fmin = {fmin!r}, fmax = {fmax!r} [Hz]: need 0 < fmin <= fmax")
    k = np.arange(math.floor(10 * math.log10(fmin)) - 1, math.ceil(10 * math.log10(fmax)) + 2)
    centre = 10.0 ** (k / 10.0)
    keep = (centre >= fmin * 10 ** -0.05) & (centre <= fmax * 10 ** 0.05) \
        & (centre * 10 ** 0.05 <= fs / 2)
    k, centre = k[keep], centre[keep]
    if centre.size == 0:
        raise ParameterError(f"fmin = {fmin!r}, fmax = {fmax!r} [Hz]: no band below fs/2 = "
                             f"{fs / 2} Hz")
    if nperseg is None:
        need = 4.0 * fs / (centre[0] * (10 ** 0.05 - 10 ** -0.05))
        nperseg = min(a.size, 2 ** int(math.ceil(math.log2(need))))
    p = psd(a, fs, nperseg=nperseg, window=window, unit=unit)
    lower, upper = centre * 10 ** -0.05, centre * 10 ** 0.05
    band = np.sqrt([_band_power(p, lo, hi) for lo, hi in zip(lower, upper)])
    if weighting is not None:
        band = band * np.abs(weighting_response(weighting, centre))
    nominal = np.array([_NOMINAL[int(i) % 10] * 10.0 ** (int(i) // 10) for i in k])
    return ThirdOctave(nominal, centre, lower, upper, band, unit)


@dataclass(frozen=True)
class Transmissibility:
    """H1 estimate of the frequency response from ``x_in`` to ``x_out``.

    Attributes: ``frequency`` [Hz], ``H`` complex [out unit/in unit], ``magnitude`` [-],
    ``phase`` [rad], ``coherence`` [-] (0..1).
    """

    frequency: np.ndarray
    H: np.ndarray
    coherence: np.ndarray

    @property
    def magnitude(self) -> np.ndarray:
        return np.abs(self.H)

    @property
    def phase(self) -> np.ndarray:
        return np.angle(self.H)

    def to_frame(self) -> pd.DataFrame:
        import pandas as pd
        return pd.DataFrame({"frequency [Hz]": self.frequency, "magnitude [-]": self.magnitude,
                             "phase [rad]": self.phase, "coherence [-]": self.coherence})


def transmissibility(x_in, x_out, fs: float, *, nperseg: int | None = None,
                     window: str = "hann", overlap: float = 0.5) -> Transmissibility:
    """Transmissibility ``H1 = G_xy / G_xx``, ordinary coherence ``|G_xy|^2 / (G_xx G_yy)``.

    Parameters
    ----------
    x_in, x_out : array_like
        Input and output signals of the same length, sampled at ``fs``.
    fs : float
        Sampling rate [Hz].
    nperseg, window, overlap
        Welch settings as in :func:`psd` (several segments are needed for a useful coherence).

    Returns
    -------
    Transmissibility
        H1 is unbiased by noise on the output; coherence near 1 marks reliable frequencies.
    """
    from scipy import signal as _sig
    a, b = _signal(x_in, "x_in"), _signal(x_out, "x_out")
    if a.size != b.size:
        raise ParameterError(f"x_in, x_out: lengths differ ({a.size} and {b.size} samples)")
    fs = _fs(fs)
    if nperseg is None:
        nperseg = min(a.size // 4, 2 ** int(math.ceil(math.log2(10.0 * fs))))
    n, nov = _segment(a.size, fs, nperseg, overlap)
    kw = dict(fs=fs, window=window, nperseg=n, noverlap=nov)
    f, gxx = _sig.welch(a, **kw)
    _, gyy = _sig.welch(b, **kw)
    _, gxy = _sig.csd(a, b, **kw)
    if np.any(gxx[1:] <= 0):
        raise ParameterError("x_in: zero power at some frequency, H1 is undefined there")
    with np.errstate(divide="ignore", invalid="ignore"):
        h = np.where(gxx > 0, gxy / np.where(gxx > 0, gxx, 1.0), 0.0)
        coh = np.where((gxx > 0) & (gyy > 0),
                       np.abs(gxy) ** 2 / np.where(gxx * gyy > 0, gxx * gyy, 1.0), 0.0)
    return Transmissibility(f, h, np.clip(coh, 0.0, 1.0))


def dominant_frequency(x, fs: float, band=(0.5, 20.0), *, nperseg: int | None = None,
                       window: str = "hann") -> float:
    """Frequency of the largest PSD peak in a band (dominant resonance).

    Parameters
    ----------
    x : array_like
        Signal at ``fs``.
    fs : float
        Sampling rate [Hz].
    band : (float, float)
        Search band (fmin, fmax) [Hz].
    nperseg, window
        Welch settings as in :func:`psd`.

    Returns
    -------
    float
        Peak frequency [Hz], refined by a parabola through the log-density of the three bins
        around the maximum.
    """
    p = psd(x, fs, nperseg=nperseg, window=window)
    return _peak(p.frequency, p.density, band)


# measured records and their comparison (tractor_ride.spectra.compare and .load_record, as
# before the package became a family); records builds on the Welch estimate of _welch, not on
# this module, so that neither imports the other back
from .records import Comparison, compare, load_record  # noqa: E402
