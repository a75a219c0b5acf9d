r"""The laboratory seat tests' table motions: the standards' band-limited random inputs and a
logarithmic sine sweep.

The random inputs
-----------------
Each input class of ISO 5007:2003 (agricultural wheeled tractors: ``ag1``-``ag3``), ISO
7096:2000 (earth-moving machinery: ``em1``-``em9``) and EN 13490:2001 (industrial trucks:
``it1``-``it4``) is a vertical acceleration of the seat's base: Gaussian white noise through a
Butterworth high-pass of ``highpass_order`` poles at ``highpass_corner`` and a Butterworth
low-pass of ``lowpass_order`` poles at ``lowpass_corner``, scaled to ``rms`` [m/s^2] in the band
``band`` [Hz]. :data:`INPUTS` holds the definitions; :func:`table_input` synthesises one,
:func:`table_motion` adds the table's velocity and displacement, :func:`target_psd` is the
acceleration PSD the class aims at.

The definitions are those of the HVLab HRV Toolbox of the Institute of Sound and Vibration
Research, University of Southampton (C. Lewis): ``hvtestsignal.m`` issue 2.1 (14/07/10), which
synthesises the signals (filter orders, corners, target RMS and band), and
``hvtestspectrum.m`` issue 1.1 (04/12/09), which gives each class's target PSD as the same
filters' squared modulus times a level [(m/s^2)^2/Hz] (:attr:`TableInput.psd_level`); both
cite EN ISO 7096:2000, EN 13490:2001 and BS ISO 5007:2003. They were read as the toolbox's
public source text; the standards' own tables were not available to the project, so the numbers
are the toolbox's reading of them. The two files agree with each other: the band RMS of every
class's target PSD is its ``rms`` within 0.5 %, except ``em7``, whose target PSD in
``hvtestspectrum.m`` (filters and level identical to ``ag1``'s) implies 2.26 m/s^2 where
``hvtestsignal.m`` scales to 2.36 m/s^2 (:attr:`TableInput.note`; tests/test_seat_inputs.py
measures both). The ISO 5007 tractor classes by mass (class 1 up to 3 600 kg, class 2 3 600 to
6 500 kg, class 3 over 6 500 kg) are the standard's scope as its catalogue abstract states it
(ISO 5007:2003 abstract, standards.iteh.ai); that ``ag1``-``ag3`` are classes 1-3 in that order is the toolbox's numbering, read
so. No class is left out: the toolbox defines all sixteen.

Synthesis and the band RMS
--------------------------
:func:`table_input` draws ``numpy.random.default_rng(seed).standard_normal`` for the record,
shapes its spectrum (one real FFT) by the analogue responses of the two Butterworth filters,
``Hh(f) Hl(f)`` (:func:`scipy.signal.butter` with ``analog=True``), transforms back, applies
raised-cosine tapers of ``taper`` seconds at both ends (the toolbox's default 0.5 s), and scales
the record so that its band RMS is ``rms`` exactly. The band RMS (:func:`band_rms`) is the
toolbox's: the signal through an 8-pole Butterworth high-pass at the band's lower edge and an
8-pole Butterworth low-pass at its upper edge (digital, second-order sections of the bilinear
transform pre-warped at the edges, applied causally by :func:`scipy.signal.sosfilt`), then the
root-mean-square about the mean. Two departures from the toolbox, both measured in
tests/test_seat_inputs.py: (1) the toolbox filters the noise with the digital (bilinear)
filters, whose shape falls below the analogue target away from the corners (``em9``'s PSD at
14 Hz is 22 % low at 100 samples/s, 6 % at 200 samples/s); shaping the
spectrum gives the target PSD's shape (:func:`target_psd`) at any rate, the record being one
period of a stationary Gaussian process; (2) the toolbox scales before it tapers, so its
tapered record is about 0.5 % below target for 60 s; here the scaling comes last and the record
meets its target. The same seed, duration and rate give a bit-identical record on one
installation.

Velocity and displacement (:func:`table_motion`) are integrated in the frequency domain over
the record as one period: the zero-mean velocity and displacement whose derivatives are the
acceleration less its mean (the tapers make the periodic continuation smooth).

The sine sweep
--------------
:func:`sine_sweep` is a constant-amplitude acceleration whose frequency rises (or falls)
exponentially from ``f0`` to ``f1`` over ``duration`` (:func:`sweep_frequency`): the same time
per octave at every frequency (so the number of cycles per octave grows in proportion to the
frequency).

The seated human models are in :mod:`tractor_ride.seat.human`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import signal

from ..errors import ParameterError
from ..limits import array_bytes, check_budget, integer, quantity

__all__ = ["TableInput", "INPUTS", "FS_MIN", "table_input", "table_motion", "integrate_acceleration", "band_rms",
           "target_psd", "sine_sweep", "sweep_frequency"]

#: Lowest sample rate of a table input [Hz]: the toolbox's (hvtestsignal.m refuses less than
#: 100 samples/s for seat testing); the band edges (17.78 Hz at most) stay well below fs/2.
FS_MIN: float = 100.0
#: Order of the band-limiting filters of the band RMS (hvtestsignal.m ``bandrms``).
_BAND_ORDER = 8

_HVLAB = ("HVLab HRV Toolbox (ISVR, University of Southampton), hvtestsignal.m issue 2.1 "
          "(14/07/10) and hvtestspectrum.m issue 1.1 (04/12/09), C. Lewis")


@dataclass(frozen=True)
class TableInput:
    """The definition of one laboratory seat-test input class.

    Attributes
    ----------
    name : str
        Class name (``"ag1"``).
    standard : str
        The standard that defines it.
    machines : str
        The machines it stands for, where the source says so ("" otherwise).
    highpass_order, lowpass_order : int
        Poles of the Butterworth high-pass and low-pass [-].
    highpass_corner, lowpass_corner : float
        Their -3 dB frequencies [Hz].
    rms : float
        Target RMS acceleration in :attr:`band` [m/s^2].
    band : tuple of float
        Band of the RMS, (lower, upper) [Hz].
    psd_level : float
        Level of the target PSD, ``G(f) = psd_level |H(f)|^2`` [(m/s^2)^2/Hz], as
        hvtestspectrum.m gives it.
    note : str
        What the sources leave uncertain ("" if nothing).
    source : str
        Where the numbers come from.
    """

    name: str
    standard: str
    machines: str
    highpass_order: int
    highpass_corner: float
    lowpass_order: int
    lowpass_corner: float
    rms: float
    band: tuple[float, float]
    psd_level: float
    note: str = ""
    source: str = _HVLAB


def _entry(name, standard, hp, fh, lp, fl, rms, upper, level, machines="", note=""):
    return name, TableInput(name, standard, machines, hp, fh, lp, fl, rms, (0.89, upper),
                            level, note)


_ISO7096 = "ISO 7096:2000 (EN ISO 7096)"
_EN13490 = "EN 13490:2001"
_ISO5007 = "ISO 5007:2003"
_EM7 = ("hvtestspectrum.m gives em7 the filters and PSD level of ag1 (9.25 (m/s^2)^2/Hz), "
        "whose band RMS is 2.26 m/s^2, not the 2.36 m/s^2 hvtestsignal.m scales to; the "
        "synthesised signal follows hvtestsignal.m. Not checked against ISO 7096 itself.")

#: The input classes, by name (``INPUTS["ag1"]``): :class:`TableInput` records from the HVLab
#: toolbox (module docstring). Band 0.89-11.22 Hz or 0.89-17.78 Hz as the toolbox gives it.
INPUTS: dict[str, TableInput] = dict([
    _entry("ag1", _ISO5007, 8, 3.0, 8, 3.5, 2.26, 11.22, 9.25,
           "class 1: tractors of up to 3 600 kg"),
    _entry("ag2", _ISO5007, 8, 2.1, 8, 2.6, 1.94, 11.22, 7.22,
           "class 2: tractors of 3 600 kg to 6 500 kg"),
    _entry("ag3", _ISO5007, 8, 1.95, 8, 2.45, 1.74, 11.22, 5.85,
           "class 3: tractors of over 6 500 kg"),
    _entry("em1", _ISO7096, 4, 1.5, 4, 2.5, 1.71, 11.22, 2.82),
    _entry("em2", _ISO7096, 4, 1.5, 4, 3.0, 2.05, 11.22, 2.72),
    _entry("em3", _ISO7096, 4, 1.5, 4, 3.0, 1.73, 11.22, 1.93),
    _entry("em4", _ISO7096, 4, 1.5, 4, 3.0, 0.96, 11.22, 0.60),
    _entry("em5", _ISO7096, 4, 1.5, 1, 3.5, 1.94, 17.78, 1.11),
    _entry("em6", _ISO7096, 2, 6.5, 2, 9.0, 1.65, 17.78, 0.79),
    _entry("em7", _ISO7096, 8, 3.0, 8, 3.5, 2.36, 11.22, 9.25, note=_EM7),
    _entry("em8", _ISO7096, 4, 3.0, 2, 3.0, 1.05, 17.78, 1.45),
    _entry("em9", _ISO7096, 4, 3.5, 2, 4.0, 1.63, 17.78, 2.10),
    _entry("it1", _EN13490, 4, 4.5, 2, 5.0, 1.58, 17.78, 1.66),
    _entry("it2", _EN13490, 4, 3.0, 2, 3.0, 1.05, 17.78, 1.45),
    _entry("it3", _EN13490, 4, 1.5, 4, 3.0, 0.96, 11.22, 0.60),
    _entry("it4", _EN13490, 4, 1.5, 4, 3.0, 1.59, 17.78, 1.64),
])


def _spec(name) -> TableInput:
    key = name.strip().lower() if isinstance(name, str) else name
    if key not in INPUTS:
        raise ParameterError(f"input = {name!r}: not a seat-test input class; allowed: "
                             f"{', '.join(INPUTS)}")
    return INPUTS[key]


def _rate(fs) -> float:
    return quantity(fs, "frequency", "fs", FS_MIN, low_open=False,
                    why="the HVLab toolbox's lowest rate for seat testing")


def _samples(duration, fs, what) -> int:
    n = int(round(duration * fs))
    if n < 2:
        raise ParameterError(f"duration = {duration:g} s at fs = {fs:g} Hz: {what} needs at "
                             f"least 2 samples")
    check_budget(array_bytes(n, 4), f"{what} of {n} samples",
                 "shorten the duration or lower fs")
    return n


def band_rms(acc, fs, band=(0.89, 11.22)) -> float:
    """RMS of an acceleration in a frequency band, the way the seat-test inputs define it.

    The signal through an 8-pole Butterworth high-pass at ``band[0]`` and an 8-pole Butterworth
    low-pass at ``band[1]`` (digital, bilinear transform pre-warped at the edges, causal), then
    the root-mean-square about its mean (the HVLab toolbox's ``bandrms``, hvtestsignal.m).

    Parameters
    ----------
    acc : array_like
        Acceleration samples [m/s^2].
    fs : float or str
        Sample rate [Hz]; the band's upper edge must be below fs/2.
    band : tuple of float
        (lower, upper) edges [Hz]; default 0.89-11.22 Hz.

    Returns
    -------
    float
        Band RMS [m/s^2].

    References
    ----------
    HVLab HRV Toolbox, hvtestsignal.m issue 2.1 (ISVR, University of Southampton).
    """
    fs = quantity(fs, "frequency", "fs")
    lo = quantity(band[0], "frequency", "band[0]")
    hi = quantity(band[1], "frequency", "band[1]", lo, fs / 2.0, low_open=True,
                  why="above the lower edge and below fs/2")
    a = np.asarray(acc, dtype=float)
    if a.ndim != 1 or a.size < 2 or not np.all(np.isfinite(a)):
        raise ParameterError(f"acc: expected a 1-D array of at least 2 finite samples "
                             f"[m/s^2], got shape {a.shape}")
    y = signal.sosfilt(signal.butter(_BAND_ORDER, lo, "highpass", fs=fs, output="sos"), a)
    y = signal.sosfilt(signal.butter(_BAND_ORDER, hi, "lowpass", fs=fs, output="sos"), y)
    return float(np.std(y))


def _taper(x: np.ndarray, m: int) -> None:
    """Raised-cosine tapers of ``m`` samples at both ends, in place (hvtestsignal.m TAPER)."""
    if m > 1:
        w = 0.5 * (1.0 - np.cos(np.pi * np.arange(m) / (m - 1)))
        x[:m] *= w
        x[-m:] *= w[::-1]


def table_input(name: str, duration=60.0, fs=200.0, seed: int = 0, taper=0.5):
    """Synthesise a seat-test table acceleration of an input class, seeded.

    Parameters
    ----------
    name : str
        Input class, one of :data:`INPUTS` (``"ag1"``-``"ag3"``, ``"em1"``-``"em9"``,
        ``"it1"``-``"it4"``), case-insensitive.
    duration : float or str
        Record length [s] (default 60 s), more than twice ``taper``.
    fs : float or str
        Sample rate [Hz], at least :data:`FS_MIN` (100 Hz; default 200 Hz).
    seed : int
        Seed of ``numpy.random.default_rng`` (>= 0).
    taper : float or str
        Length of the raised-cosine taper at each end [s] (default 0.5 s; 0 for none).

    Returns
    -------
    t : numpy.ndarray
        Time [s], ``k / fs``.
    acc : numpy.ndarray
        Vertical table acceleration [m/s^2]; its :func:`band_rms` in the class's band is the
        class's ``rms``.

    Raises
    ------
    ParameterError
        For an unknown class (the message lists the valid ones) or an argument out of range.

    References
    ----------
    HVLab HRV Toolbox (ISVR), hvtestsignal.m issue 2.1: filters, target RMS, band, taper;
    ISO 5007:2003, ISO 7096:2000, EN 13490:2001 (module docstring).

    Examples
    --------
    >>> from tractor_ride.seat import inputs
    >>> t, acc = inputs.table_input("ag1", duration=60, fs=200, seed=1)
    >>> round(inputs.band_rms(acc, 200, (0.89, 11.22)), 6)
    2.26
    """
    spec = _spec(name)
    fs = _rate(fs)
    duration = quantity(duration, "time", "duration")
    taper = quantity(taper, "time", "taper", 0.0, low_open=False)
    seed = integer(seed, "seed", 0)
    if not 2.0 * taper < duration:
        raise ParameterError(f"duration = {duration:g} s: must be longer than twice the "
                             f"taper ({taper:g} s)")
    n = _samples(duration, fs, f"the {spec.name} input")
    noise = np.random.default_rng(seed).standard_normal(n)
    f = np.fft.rfftfreq(n, 1.0 / fs)
    shape = (_butter_response(spec.highpass_order, spec.highpass_corner, f, True)
             * _butter_response(spec.lowpass_order, spec.lowpass_corner, f, False))
    acc = np.fft.irfft(np.fft.rfft(noise) * shape, n)
    _taper(acc, int(round(taper * fs)))
    acc *= spec.rms / band_rms(acc, fs, spec.band)
    return np.arange(n) / fs, acc


def table_motion(name: str, duration=60.0, fs=200.0, seed: int = 0, taper=0.5):
    """A seat-test input as table displacement, velocity and acceleration.

    The acceleration of :func:`table_input` (same arguments, same record) less its mean; the
    velocity and displacement integrated from it in the frequency domain over the record as
    one period, ``V = A / (j 2 pi f)``, ``Z = V / (j 2 pi f)``, zero at 0 Hz (zero mean) and
    below a quarter of the class's band's lower edge (:data:`TABLE_LOW_FRACTION`): the
    tapers leak a little of the record into the lowest bins (2.5e-5 of the acceleration's
    variance below 1 Hz on ag2), which the double integration amplifies by (2 pi f)^-2 into a
    drift that held 90-97 % of the displacement's variance (ag2, 60 s, seeds 1-3: 29-58 mm
    RMS, 71-146 mm peak, against 9.0-9.4 mm and 29-35 mm for the untapered record); without
    it the displacement RMS is the untapered record's within 2 % on ag2 and within 5 % on
    every class (seeds 1-3).

    Parameters
    ----------
    name, duration, fs, seed, taper
        As :func:`table_input`: class, record length [s], sample rate [Hz], seed, taper [s].

    Returns
    -------
    t : numpy.ndarray
        Time [s].
    z : numpy.ndarray
        Table displacement [m], zero mean.
    v : numpy.ndarray
        Table velocity [m/s], zero mean.
    a : numpy.ndarray
        Table acceleration [m/s^2], zero mean.
    """
    t, a = table_input(name, duration, fs, seed, taper)
    z, v, a = integrate_acceleration(a, _rate(fs), f_low=TABLE_LOW_FRACTION * _spec(name).band[0])
    return t, z, v, a


#: The table displacement and velocity of a test input leave out its content below this
#: fraction of the class's band's lower edge [-] (:func:`table_motion`; 0.22 Hz for a band
#: from 0.89 Hz).
TABLE_LOW_FRACTION = 0.25


def integrate_acceleration(acc, fs, f_low=0.0):
    """Displacement and velocity of an acceleration record, integrated in the frequency domain
    over the record as one period: ``V = A / (j 2 pi f)``, ``Z = V / (j 2 pi f)``, zero at 0 Hz
    (zero mean), below ``f_low`` and at the Nyquist bin of an even-length record (where a real
    signal's derivative is not defined).

    Parameters
    ----------
    acc : array_like
        Acceleration [m/s^2] at a uniform rate.
    fs : float
        Its sample rate [Hz].
    f_low : float
        Frequency [Hz] below which the velocity and displacement leave the record's content
        out (default 0: only the mean); the acceleration returned keeps it.

    Returns
    -------
    z, v, a : numpy.ndarray
        Displacement [m], velocity [m/s] and the acceleration less its mean [m/s^2].
    """
    a = np.asarray(acc, dtype=float)
    a = a - a.mean()
    spec = np.fft.rfft(a)
    f = np.fft.rfftfreq(a.size, 1.0 / fs)
    jw = 2j * np.pi * f
    jw[0] = 1.0
    v_spec = spec / jw
    v_spec[0] = 0.0
    v_spec[f < f_low] = 0.0
    z_spec = v_spec / jw
    z_spec[0] = 0.0
    if a.size % 2 == 0:
        v_spec[-1] = 0.0
        z_spec[-1] = 0.0
    return np.fft.irfft(z_spec, a.size), np.fft.irfft(v_spec, a.size), a


def _butter_response(order: int, corner: float, f: np.ndarray, highpass: bool) -> np.ndarray:
    """Analogue Butterworth response at ``f`` [Hz]: order-n high-pass or low-pass at ``corner``."""
    b, a = signal.butter(order, 2.0 * np.pi * corner, "highpass" if highpass else "lowpass",
                         analog=True)
    return signal.freqs(b, a, 2.0 * np.pi * f)[1]


def target_psd(name: str, f) -> np.ndarray:
    """Target acceleration PSD of an input class, ``G(f) = psd_level |Hh(f) Hl(f)|^2``.

    ``Hh``, ``Hl`` are the class's analogue Butterworth high-pass and low-pass; the level is
    :attr:`TableInput.psd_level` (hvtestspectrum.m). Its band RMS is the class's ``rms`` within
    0.5 % for every class but ``em7`` (:attr:`TableInput.note`).

    Parameters
    ----------
    name : str
        Input class (:data:`INPUTS`).
    f : array_like
        Frequencies [Hz], >= 0.

    Returns
    -------
    numpy.ndarray
        One-sided PSD [(m/s^2)^2/Hz].

    References
    ----------
    HVLab HRV Toolbox (ISVR), hvtestspectrum.m issue 1.1.
    """
    spec = _spec(name)
    f = np.asarray(f, dtype=float)
    if not np.all(np.isfinite(f)) or np.any(f < 0):
        raise ParameterError("f: frequencies must be finite and >= 0 [Hz]")
    h = (_butter_response(spec.highpass_order, spec.highpass_corner, f, True)
         * _butter_response(spec.lowpass_order, spec.lowpass_corner, f, False))
    return spec.psd_level * np.abs(h) ** 2


def sweep_frequency(t, f0, f1, duration) -> np.ndarray:
    """Instantaneous frequency of :func:`sine_sweep`, ``f(t) = f0 (f1/f0)^(t/T)`` [Hz].

    Parameters
    ----------
    t : array_like
        Time [s].
    f0, f1 : float or str
        Start and end frequencies [Hz].
    duration : float or str
        Sweep time T [s].

    Returns
    -------
    numpy.ndarray
        Frequency [Hz].
    """
    f0, f1, duration = _sweep_args(f0, f1, duration)
    return f0 * (f1 / f0) ** (np.asarray(t, dtype=float) / duration)


def _sweep_args(f0, f1, duration):
    f0 = quantity(f0, "frequency", "f0")
    f1 = quantity(f1, "frequency", "f1")
    if f0 == f1:
        raise ParameterError(f"f0 = f1 = {f0:g} Hz: a sweep needs two different frequencies")
    return f0, f1, quantity(duration, "time", "duration")


def sine_sweep(f0, f1, duration, amplitude, fs):
    """A logarithmic sine sweep of the table acceleration, for transmissibility tests.

    ``a(t) = A sin(phi(t))`` with ``phi(t) = 2 pi f0 T / ln(f1/f0) ((f1/f0)^(t/T) - 1)``, whose
    frequency ``phi'(t) / 2 pi = f0 (f1/f0)^(t/T)`` (:func:`sweep_frequency`) goes from ``f0``
    at ``t = 0`` to ``f1`` at ``t = T`` in the same time per octave throughout; a downward
    sweep (``f1 < f0``) is allowed. The amplitude is constant in acceleration; no taper.

    Parameters
    ----------
    f0, f1 : float or str
        Start and end frequencies [Hz], > 0, different, both below fs/2.
    duration : float or str
        Sweep time T [s].
    amplitude : float or str
        Acceleration amplitude A [m/s^2] (``"1.5 m/s2"``).
    fs : float or str
        Sample rate [Hz].

    Returns
    -------
    t : numpy.ndarray
        Time [s], ``k / fs`` for ``0 <= t <= T``.
    acc : numpy.ndarray
        Table acceleration [m/s^2].

    Examples
    --------
    >>> from tractor_ride.seat.inputs import sine_sweep
    >>> t, acc = sine_sweep(0.5, 20.0, 120.0, 1.0, 200.0)
    >>> float(t[-1]), round(float(abs(acc).max()), 3)
    (120.0, 1.0)
    """
    f0, f1, duration = _sweep_args(f0, f1, duration)
    amplitude = quantity(amplitude, "acceleration", "amplitude")
    fs = quantity(fs, "frequency", "fs", 2.0 * max(f0, f1), why="above twice the highest "
                  "frequency of the sweep")
    n = _samples(duration, fs, "the sine sweep") + 1
    t = np.arange(n) / fs
    ratio = f1 / f0
    phase = 2.0 * np.pi * f0 * duration / math.log(ratio) * (ratio ** (t / duration) - 1.0)
    return t, amplitude * np.sin(phase)
