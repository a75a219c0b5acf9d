"""Base excitation of a mass on a spring-damper (seat, cabin silent block): paper eq. 31.

Helper of :mod:`tractor_ride.identify`, which documents the method and re-exports
:func:`base_excitation` and :class:`BaseExcitationResult`.

At about 540 lines this module is longer than the others on purpose: it is one method,
its result object and the helpers only it uses, read together.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field

import numpy as np
from scipy import optimize, signal

from ..errors import ParameterError, RecordError
from .checks import (check_same_length, check_signal, locator, positive, propagate,
                     sample_rate)
from .fragments import check_target, stiffness_damping_params
from .records import as_record

__all__ = ["base_excitation", "BaseExcitationResult", "eq31", "transmissibility"]

_TWO_PI = 2.0 * math.pi


def transmissibility(f, stiffness: float, damping: float, mass: float) -> np.ndarray:
    """Complex acceleration (or displacement) transmissibility of a base-excited mass.

    ``m x'' = -k (x - y) - c (x' - y')`` gives ``X / Y = (k + i w c) / (k - m w^2 + i w c)``.

    Parameters
    ----------
    f : array_like
        Frequency [Hz].
    stiffness, damping, mass : float
        k [N/m], c [N s/m], m [kg].

    Returns
    -------
    numpy.ndarray
        ``H = alpha exp(-i phi)``: alpha the amplitude ratio, phi the phase lag of the mass
        behind the base [rad], 0 < phi < pi.
    """
    w = _TWO_PI * np.asarray(f, dtype=float)
    return (stiffness + 1j * w * damping) / (stiffness - mass * w * w + 1j * w * damping)


def eq31(alpha, phi, omega, mass):
    """Stiffness and damping from amplitude ratio and phase lag (paper eq. 31).

    ``k = m w^2 (a^2 - a cos p) / (a^2 - 2 a cos p + 1)``,
    ``c = m w a sin p / (a^2 - 2 a cos p + 1)``, the exact inverse of
    :func:`transmissibility` with ``H = a exp(-i p)``.

    Parameters
    ----------
    alpha : array_like
        Amplitude ratio of mass to base acceleration [-].
    phi : array_like
        Phase lag of the mass acceleration behind the base acceleration [rad] (positive when
        the mass lags, as it does at every frequency for a passive mount).
    omega : array_like
        Excitation angular frequency [rad/s].
    mass : float
        Mass on the mount [kg].

    Returns
    -------
    k, c : numpy.ndarray
        Stiffness [N/m] and damping [N s/m].
    """
    a = np.asarray(alpha, dtype=float)
    p = np.asarray(phi, dtype=float)
    w = np.asarray(omega, dtype=float)
    den = a * a - 2.0 * a * np.cos(p) + 1.0
    k = mass * w * w * (a * a - a * np.cos(p)) / den
    c = mass * w * a * np.sin(p) / den
    return k, c


@dataclass(frozen=True, eq=False)
class BaseExcitationResult:
    """Result of :func:`base_excitation`.

    Attributes
    ----------
    kind : str
        ``"stepped"`` (one steady-state record per frequency) or ``"sweep"`` (H1 estimate).
    mass : float
        Mass on the mount [kg].
    band : tuple of float
        Band over which the per-frequency values are averaged [Hz].
    frequency : numpy.ndarray
        Excitation frequencies (stepped) or spectral lines (sweep) [Hz].
    alpha, alpha_std : numpy.ndarray
        Amplitude ratio mass/base acceleration [-].
    phase, phase_std : numpy.ndarray
        Phase lag of the mass behind the base [rad].
    coherence : numpy.ndarray
        Ordinary coherence (sweep) or 1 - residual/total power of the mass channel's sine fit
        (stepped) [-].
    stiffness_f, stiffness_f_std, damping_f, damping_f_std : numpy.ndarray
        Eq. 31 at each frequency [N/m], [N s/m].
    in_band : numpy.ndarray of bool
        Frequencies used for the mean.
    stiffness, damping : float
        Mean over the band (paper's rule) [N/m], [N s/m].
    stiffness_std, damping_std : float
        Standard uncertainty of the means: the larger of the spread over the band divided by
        sqrt(n) and the propagated measurement uncertainty [N/m], [N s/m].
    stiffness_spread, damping_spread : float
        Standard deviation of the per-frequency values over the band [N/m], [N s/m]; a large
        spread means the mount is not a linear spring-damper (frequency-dependent rubber).
    target : str or None
        Default target of :meth:`to_params`.
    """

    kind: str
    mass: float
    band: tuple
    frequency: np.ndarray
    alpha: np.ndarray
    alpha_std: np.ndarray
    phase: np.ndarray
    phase_std: np.ndarray
    coherence: np.ndarray
    stiffness_f: np.ndarray
    stiffness_f_std: np.ndarray
    damping_f: np.ndarray
    damping_f_std: np.ndarray
    in_band: np.ndarray
    stiffness: float
    damping: float
    stiffness_std: float
    damping_std: float
    stiffness_spread: float
    damping_spread: float
    target: str | None = None
    meta: dict = field(default_factory=dict)

    def to_frame(self):
        """Per-frequency table as a pandas DataFrame (units in the column names)."""
        import pandas as pd

        return pd.DataFrame({
            "frequency [Hz]": self.frequency, "alpha [-]": self.alpha,
            "alpha_std [-]": self.alpha_std, "phase [rad]": self.phase,
            "phase_std [rad]": self.phase_std, "coherence [-]": self.coherence,
            "stiffness [N/m]": self.stiffness_f, "stiffness_std [N/m]": self.stiffness_f_std,
            "damping [N s/m]": self.damping_f, "damping_std [N s/m]": self.damping_f_std,
            "in_band": self.in_band})

    def to_params(self, prefix: str | None = None, *, stiffness_key: str | None = None,
                  damping_key: str | None = None) -> dict:
        """Parameter fragment of the band means, e.g. ``{"seat": {"stiffness": k, "damping": c}}``.

        Parameters
        ----------
        prefix : str, optional
            ``"seat"``, ``"cabin.front_mount"``, ``"cabin.rear_mount"`` (or a tyre target);
            default the ``target`` given to :func:`base_excitation`.
        stiffness_key, damping_key : str, optional
            Full dotted parameter names, e.g. ``"cabin.front_mount_stiffness"``.
        """
        return stiffness_damping_params(self.stiffness, self.damping, prefix or self.target,
                                        stiffness_key, damping_key)

    def to_toml(self, prefix: str | None = None, **kwargs) -> str:
        """TOML text of :meth:`to_params` (SI values), readable by ``tractor_ride.load_params``."""
        import tomli_w

        return tomli_w.dumps(self.to_params(prefix, **kwargs))

    def plot(self, fig=None):
        """Amplitude ratio and phase lag: measured, and the model with the band-mean k, c.

        Parameters
        ----------
        fig : matplotlib.figure.Figure, optional
            Figure to draw in (two axes are added); a new one is made when omitted.

        Returns
        -------
        matplotlib.figure.Figure
        """
        import matplotlib.pyplot as plt

        if fig is None:
            fig = plt.figure(figsize=(7, 6))
        ax1, ax2 = fig.subplots(2, 1, sharex=True)
        lo = min(float(self.frequency.min()), self.band[0])
        hi = max(float(self.frequency.max()), self.band[1])
        f = np.linspace(max(lo * 0.8, 1e-3), hi * 1.2, 400)
        h = transmissibility(f, self.stiffness, self.damping, self.mass)
        style = "o" if self.kind == "stepped" else "."
        for ax in (ax1, ax2):
            ax.axvspan(*self.band, color="0.92", label=f"band {self.band[0]:g}-"
                                                       f"{self.band[1]:g} Hz")
        ax1.plot(self.frequency, self.alpha, style, ms=4, color="C3", label="measured")
        ax1.plot(f, np.abs(h), color="C0",
                 label=f"model: k = {self.stiffness:.4g} N/m, c = {self.damping:.4g} N s/m")
        ax2.plot(self.frequency, np.degrees(self.phase), style, ms=4, color="C3")
        ax2.plot(f, np.degrees(-np.angle(h)), color="C0")
        ax1.set_ylabel("amplitude ratio [-]")
        ax2.set_ylabel("phase lag [deg]")
        ax2.set_xlabel("frequency [Hz]")
        ax1.set_title(f"base excitation ({self.kind}), m = {self.mass:.4g} kg")
        ax1.legend(fontsize="small")
        return fig


# ---------------------------------------------------------------------------------------------


def _tone_frequency(x: np.ndarray, fs: float) -> tuple[float, float]:
    """Frequency [Hz] of the strongest sine in ``x`` and the fraction of power near it."""
    n = x.size
    xd = x - x.mean()
    win = np.hanning(n)
    nfft = 1 << int(math.ceil(math.log2(4 * n)))
    spec = np.abs(np.fft.rfft(xd * win, nfft)) ** 2
    f = np.fft.rfftfreq(nfft, 1.0 / fs)
    spec[0] = 0.0
    ip = int(np.argmax(spec))
    bin_hz = fs / n
    near = np.abs(f - f[ip]) <= 3 * bin_hz
    frac = float(spec[near].sum() / max(spec.sum(), 1e-300))
    t = np.arange(n) / fs

    def neg_power(fr):
        return -abs(np.dot(xd, np.exp(-2j * math.pi * fr * t)))

    lo, hi = max(f[ip] - bin_hz, 0.1 * bin_hz), f[ip] + bin_hz
    res = optimize.minimize_scalar(neg_power, bounds=(lo, hi), method="bounded",
                                   options={"xatol": 1e-6 * bin_hz})
    return float(res.x), frac


def _sine_fit(x: np.ndarray, t: np.ndarray, omega: float):
    """Least-squares ``p cos wt + q sin wt + d``: (p, q), their covariance, residual power."""
    A = np.column_stack([np.cos(omega * t), np.sin(omega * t), np.ones_like(t)])
    coef, *_ = np.linalg.lstsq(A, x, rcond=None)
    res = x - A @ coef
    s2 = float(res @ res) / max(t.size - 3, 1)
    cov = np.linalg.inv(A.T @ A) * s2
    return coef[:2], cov[:2, :2], float(np.mean(res * res))


def _stepped_one(xb, xm, fs, mass, f_given, label):
    """Amplitude ratio, phase lag, k, c and uncertainties of one steady-state sine record."""
    n = xb.size
    f_est, frac = _tone_frequency(xb, fs)
    if frac < 0.5:
        raise RecordError(
            f"{label}: the base acceleration is not a single sine ({frac:.0%} of its power "
            f"near {f_est:.4g} Hz); pass a sweep as one record, stepped sines one per record")
    f = f_est
    if f_given is not None:
        if abs(f_est - f_given) > 0.02 * f_given + fs / n:
            raise RecordError(
                f"{label}: base excitation is at {f_est:.4g} Hz, but frequencies gives "
                f"{f_given:.4g} Hz")
        f = f_given
    cycles = f * n / fs
    if cycles < 3:
        raise RecordError(
            f"{label}: record too short, {cycles:.2g} cycles of {f:.4g} Hz; at least 3 needed")
    if f > fs / 4:
        raise RecordError(f"{label}: {f:.4g} Hz is sampled too slowly at fs = {fs:.6g} Hz "
                          f"(at least 4 samples per cycle)")
    t = np.arange(n) / fs
    w = _TWO_PI * f
    cb, covb, resb = _sine_fit(xb, t, w)
    cm, covm, resm = _sine_fit(xm, t, w)
    amp_b = math.hypot(*cb)
    if amp_b < 10.0 * math.sqrt(resb):
        raise RecordError(
            f"{label}: no excitation: base sine amplitude {amp_b:.3g} m/s^2 is buried in "
            f"{math.sqrt(resb):.3g} m/s^2 rms of other content")
    cov = np.zeros((4, 4))
    cov[:2, :2], cov[2:, 2:] = covb, covm

    def fn(p):
        hb = p[0] - 1j * p[1]
        hm = p[2] - 1j * p[3]
        h = hm / hb
        alpha, phi = abs(h), -np.angle(h)
        k, c = eq31(alpha, phi, w, mass)
        return np.array([alpha, phi, k, c])

    vals, stds = propagate(fn, np.concatenate([cb, cm]), cov)
    coh = 1.0 - resm / max(float(np.var(xm)), 1e-300)
    return f, vals, stds, coh


def _sweep(xb, xm, fs, mass, band, nperseg, min_coherence, label):
    """H1 estimate of a swept or broadband record: per spectral line alpha, phi, k, c."""
    n = xb.size
    if nperseg is None:
        nperseg = 1 << int(round(math.log2(4.0 * fs)))   # about 0.25 Hz resolution
        while nperseg > 64 and n < 4.5 * nperseg:
            nperseg //= 2
    nperseg = int(nperseg)
    df = fs / nperseg
    if n < 2 * nperseg or df > (band[1] - band[0]) / 4:
        raise RecordError(
            f"{label}: record too short for a sweep: {n / fs:.3g} s gives a resolution of "
            f"{df:.3g} Hz with enough averages; at least {(band[1] - band[0]) / 4:.3g} Hz is "
            f"needed over the band {band[0]:g}-{band[1]:g} Hz")
    kw = dict(fs=fs, nperseg=nperseg, detrend="constant")
    f, pxx = signal.welch(xb, **kw)
    _, pxy = signal.csd(xb, xm, **kw)
    _, coh = signal.coherence(xb, xm, **kw)
    n_avg = max(1, int(2 * n / nperseg) - 1)
    inb = (f >= band[0]) & (f <= band[1])
    good = (pxx >= 1e-3 * pxx[1:].max()) & (coh >= min_coherence) & (f > 0)
    if np.count_nonzero(inb & good) < 3:
        share = float(pxx[inb].sum() / max(pxx[1:].sum(), 1e-300))
        raise RecordError(
            f"{label}: excitation outside the band: only {np.count_nonzero(inb & good)} "
            f"spectral line(s) in {band[0]:g}-{band[1]:g} Hz carry base excitation with "
            f"coherence >= {min_coherence:g} ({share:.1%} of the base power is in the band); "
            f"sweep through the band")
    f, pxx, pxy, coh, inb = f[good], pxx[good], pxy[good], coh[good], inb[good]
    h = pxy / pxx
    alpha, phi = np.abs(h), -np.angle(h)
    # Bendat & Piersol: random error of |H| (relative) and of its phase [rad]
    eps = np.sqrt(1.0 - coh) / np.sqrt(coh * 2.0 * n_avg)
    w = _TWO_PI * f
    k, c = eq31(alpha, phi, w, mass)
    uk, uc = np.empty_like(k), np.empty_like(c)
    for i in range(f.size):
        cov = np.diag([(eps[i] * alpha[i]) ** 2, eps[i] ** 2])
        _, s = propagate(lambda p: np.array(eq31(p[0], p[1], w[i], mass)),
                         np.array([alpha[i], phi[i]]), cov)
        uk[i], uc[i] = s
    return f, np.vstack([alpha, phi, k, c]), np.vstack([eps * alpha, eps, uk, uc]), coh, inb, \
        nperseg


def _is_sequence_of_records(x) -> bool:
    """True for a list/tuple of records (arrays, paths), False for one record."""
    return isinstance(x, (list, tuple)) and len(x) > 0 and not isinstance(x[0], numbers.Real)


def _as_pair(src, fs, channels, label):
    """(base, mass, fs, where) from a record/path, or None when src is an array."""
    rec = as_record(src)
    if rec is None:
        return None
    names = list(channels) if channels else rec.names("acceleration")
    if len(names) != 2:
        raise RecordError(
            f"{rec.source}: {len(names)} acceleration channels; a base-excitation record has "
            f"two (base, then mass) or name them with channels=(base, mass)")
    xb = rec.channel(names[0], "acceleration")
    xm = rec.channel(names[1], "acceleration")
    if fs is not None and abs(sample_rate(fs) - rec.fs) > 0.01 * rec.fs:
        raise RecordError(f"{rec.source}: fs = {fs} Hz given, the time base says "
                          f"{rec.fs:.6g} Hz")
    return xb, xm, rec.fs, rec.where, rec.source


def base_excitation(base_acc, mass_acc=None, fs=None, mass=None, band=(4.0, 8.0), *,
                    frequencies=None, mode: str = "auto", channels=None, discard: float = 0.0,
                    nperseg: int | None = None, min_coherence: float = 0.9,
                    target: str | None = None) -> BaseExcitationResult:
    """Stiffness and damping of a mount from base excitation of a mass on it (paper eq. 31).

    The rig shakes the base of the mount (seat, cabin silent block) and both the base and the
    mass accelerations are recorded. At each excitation frequency the complex ratio
    ``H = alpha exp(-i phi)`` of mass to base acceleration gives (eq. 31)
    ``k = m w^2 (alpha^2 - alpha cos phi) / (alpha^2 - 2 alpha cos phi + 1)`` and
    ``c = m w alpha sin phi / (alpha^2 - 2 alpha cos phi + 1)``, where phi is the phase
    *lag* of the mass behind the base (0 < phi < pi for a passive mount); the results are
    averaged over ``band`` (4-8 Hz in the paper).

    Two kinds of test are read:

    * stepped sine: ``base_acc`` and ``mass_acc`` are sequences of arrays, one steady-state
      record per excitation frequency (or one pair of arrays holding a single sine). The
      frequency of each record is found from the base signal, or taken from ``frequencies``
      (checked against the signal); amplitude and phase by a least-squares sine fit at that
      frequency on both channels (offsets removed).
    * sweep (chirp or broadband): one pair of arrays; ``H1 = G_bm / G_bb`` (Welch cross and
      auto spectra), used at the spectral lines with coherence >= ``min_coherence``.

    Parameters
    ----------
    base_acc : array_like, sequence of array_like, RigRecord, path or sequence of those
        Base (input) acceleration [m/s^2]. A record or CSV file holds both channels (the
        first acceleration channel is the base, the second the mass, or name them with
        ``channels``); ``mass_acc`` is then omitted.
    mass_acc : array_like or sequence of array_like
        Mass (output) acceleration [m/s^2], matching ``base_acc``.
    fs : float
        Sampling rate [Hz]; taken from the time base of records.
    mass : float or str
        Mass on the mount [kg].
    band : (float, float)
        Averaging band [Hz].
    frequencies : sequence of float, optional
        Excitation frequency of each stepped record [Hz].
    mode : str
        ``"auto"`` (sequence -> stepped; one record -> stepped when it is a single sine, else
        sweep), ``"stepped"`` or ``"sweep"``.
    channels : (str, str), optional
        Base and mass channel names of records.
    discard : float
        Time at the start of each record dropped as the settling transient [s].
    nperseg : int, optional
        Welch segment length of a sweep [samples]; default about 4 s (0.25 Hz lines).
    min_coherence : float
        Lowest coherence of a spectral line used from a sweep [-].
    target : str, optional
        Default target of ``.to_params()``, e.g. ``"seat"`` or ``"cabin.front_mount"``.

    Returns
    -------
    BaseExcitationResult

    Raises
    ------
    RecordError
        Records too short, non-finite, clipped, of mismatched lengths, not a sine where a
        stepped sine is expected, or with no excitation inside ``band``.
    ParameterError
        A missing or non-positive mass or sampling rate, a bad band, or a target that is not
        one of :data:`~tractor_ride.identify.fragments.TARGETS`.
    """
    check_target(target)
    m = positive(mass, "mass", "mass")
    try:
        f1, f2 = (float(b) for b in band)
    except (TypeError, ValueError):
        raise ParameterError(f"band = {band!r} Hz: expected (low, high)") from None
    if not (0 < f1 < f2 and math.isfinite(f2)):
        raise ParameterError(f"band = {band!r} Hz: expected 0 < low < high")
    if mode not in ("auto", "stepped", "sweep"):
        raise ParameterError(f"mode = {mode!r}: expected 'auto', 'stepped' or 'sweep'")

    # ---- gather (base, mass, fs, where, label) pairs
    multi = _is_sequence_of_records(base_acc)
    srcs_b = list(base_acc) if multi else [base_acc]
    if mass_acc is None:
        srcs_m = [None] * len(srcs_b)
    else:
        multi_m = _is_sequence_of_records(mass_acc)
        srcs_m = list(mass_acc) if multi_m else [mass_acc]
        if multi != multi_m or len(srcs_m) != len(srcs_b):
            raise RecordError(
                f"mismatched lengths: {len(srcs_b)} base record(s) and {len(srcs_m)} mass "
                f"record(s)")
    pairs = []
    for i, (sb, sm) in enumerate(zip(srcs_b, srcs_m)):
        label = f"record {i}" if multi else "record"
        got = _as_pair(sb, fs, channels, label) if sm is None else None
        if got is not None:
            xb, xm, fsi, where, label = got
        else:
            if sm is None:
                raise RecordError(f"{label}: mass_acc is required when base_acc is an array")
            if fs is None:
                raise RecordError("base_excitation: fs [Hz] is required for arrays")
            fsi = sample_rate(fs)
            where = locator(label, fsi, None)
            xb, xm = sb, sm
        xb = check_signal(xb, f"{label} base acceleration", where, min_samples=32)
        xm = check_signal(xm, f"{label} mass acceleration", where, min_samples=32)
        check_same_length(xb, xm, f"{label} base acceleration", f"{label} mass acceleration")
        i0 = int(round(float(discard) * fsi))
        if xb.size - i0 < 32:
            raise RecordError(f"{label}: record too short, {xb.size - i0} samples after "
                              f"discarding {discard} s; at least 32 needed")
        pairs.append((xb[i0:], xm[i0:], fsi, label))
    if frequencies is not None:
        frequencies = [float(v) for v in np.atleast_1d(frequencies)]
        if len(frequencies) != len(pairs):
            raise RecordError(f"mismatched lengths: {len(frequencies)} frequencies for "
                              f"{len(pairs)} record(s)")
        if not all(math.isfinite(v) and v > 0 for v in frequencies):
            raise ParameterError(f"frequencies = {frequencies!r} Hz: must be finite positive")

    kind = mode
    if mode == "auto":
        if multi or frequencies is not None:
            kind = "stepped"
        else:
            _, frac = _tone_frequency(pairs[0][0], pairs[0][2])
            kind = "stepped" if frac >= 0.9 else "sweep"
    if kind == "sweep" and len(pairs) != 1:
        raise RecordError(f"a sweep is one record, got {len(pairs)}")

    if kind == "stepped":
        rows, stds, cohs, freqs = [], [], [], []
        for i, (xb, xm, fsi, label) in enumerate(pairs):
            fg = frequencies[i] if frequencies is not None else None
            f, vals, sd, coh = _stepped_one(xb, xm, fsi, m, fg, label)
            freqs.append(f)
            rows.append(vals)
            stds.append(sd)
            cohs.append(coh)
        order = np.argsort(freqs)
        freq = np.asarray(freqs)[order]
        vals = np.asarray(rows)[order].T
        sds = np.asarray(stds)[order].T
        coh = np.asarray(cohs)[order]
        # a step set at a band edge counts as inside although its estimate may fall a hair
        # outside: 0.5 % tolerance on the frequency
        inb = (freq >= f1 * (1 - 5e-3)) & (freq <= f2 * (1 + 5e-3))
        if not inb.any():
            raise RecordError(
                f"excitation outside the band: the records are at "
                f"{', '.join(f'{v:.4g}' for v in freq)} Hz, none in {f1:g}-{f2:g} Hz")
        meta = {"fs": [p[2] for p in pairs]}
    else:
        xb, xm, fsi, label = pairs[0]
        freq, vals, sds, coh, inb, nps = _sweep(xb, xm, fsi, m, (f1, f2), nperseg,
                                                min_coherence, label)
        meta = {"fs": fsi, "nperseg": nps}

    kf, cf = vals[2][inb], vals[3][inb]
    n_in = kf.size
    k_mean, c_mean = float(kf.mean()), float(cf.mean())
    k_spread = float(kf.std(ddof=1)) if n_in > 1 else 0.0
    c_spread = float(cf.std(ddof=1)) if n_in > 1 else 0.0
    u_k = max(k_spread / math.sqrt(n_in), float(np.sqrt(np.sum(sds[2][inb] ** 2))) / n_in)
    u_c = max(c_spread / math.sqrt(n_in), float(np.sqrt(np.sum(sds[3][inb] ** 2))) / n_in)
    arrays = [freq, vals[0], sds[0], vals[1], sds[1], np.asarray(coh, dtype=float), vals[2],
              sds[2], vals[3], sds[3], inb]
    arrays = [np.array(a) for a in arrays]
    for a in arrays:
        a.setflags(write=False)
    return BaseExcitationResult(
        kind, m, (f1, f2), *arrays, stiffness=k_mean, damping=c_mean, stiffness_std=u_k,
        damping_std=u_c, stiffness_spread=k_spread, damping_spread=c_spread, target=target,
        meta=meta)
