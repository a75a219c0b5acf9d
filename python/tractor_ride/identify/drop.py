"""Drop test (free decay) of a single-degree-of-freedom system: paper eq. 26-28.

Helper of :mod:`tractor_ride.identify`, which documents the method and re-exports
:func:`drop_test` and :class:`DropTestResult`.

At about 540 lines this module is longer than the others on purpose: it is one method,
its result object and the helpers only it uses, read together.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import optimize, signal

from ..errors import ParameterError, RecordError
from .checks import (check_clipping, check_signal, locator, positive, propagate,
                     sample_rate)
from .fragments import check_target, stiffness_damping_params
from .records import as_record

__all__ = ["drop_test", "DropTestResult", "SDOFEstimate", "DropCycles"]

_TWO_PI = 2.0 * math.pi
#: Estimates of a drop test by name: the whole-record fit, the paper's log decrement.
METHODS = {"fit": "fit", "log_decrement": "log_decrement", "paper": "log_decrement"}


@dataclass(frozen=True)
class SDOFEstimate:
    """Modal and physical parameters of a single-degree-of-freedom system, with uncertainty.

    Attributes
    ----------
    method : str
        ``"log_decrement"`` (paper eq. 26-28) or ``"least_squares"`` (fit of the damped
        response to the whole record).
    damped_period, damped_period_std : float
        Damped period T [s].
    log_decrement, log_decrement_std : float
        Logarithmic decrement delta per cycle [-] (eq. 26).
    damping_ratio, damping_ratio_std : float
        Damping ratio xi [-] (eq. 27).
    natural_frequency : float
        Undamped natural frequency sqrt(k/m)/(2 pi) [Hz].
    stiffness, stiffness_std : float
        k [N/m] (eq. 28).
    damping, damping_std : float
        c [N s/m] (eq. 28).
    """

    method: str
    damped_period: float
    damped_period_std: float
    log_decrement: float
    log_decrement_std: float
    damping_ratio: float
    damping_ratio_std: float
    natural_frequency: float
    stiffness: float
    stiffness_std: float
    damping: float
    damping_std: float


@dataclass(frozen=True, eq=False)
class DropCycles:
    """The decaying cycles used by the logarithmic-decrement method.

    Attributes
    ----------
    times : numpy.ndarray
        Times of the successive extrema (peaks and troughs, alternating) [s].
    values : numpy.ndarray
        Acceleration at those extrema, offset included [m/s^2].
    amplitudes : numpy.ndarray
        Peak-to-peak amplitude of each half cycle, ``|values[m] - values[m+1]|`` [m/s^2]; free
        of any offset, they fall by exp(-delta/2) per half cycle.
    pair_decrements : numpy.ndarray
        Eq. 26 on each pair of amplitudes one cycle apart, ``ln(A_m / A_{m+2})`` [-].
    noise_rms : float
        Noise level of the record, estimated from its high-frequency residual [m/s^2].
    """

    times: np.ndarray
    values: np.ndarray
    amplitudes: np.ndarray
    pair_decrements: np.ndarray
    noise_rms: float

    @property
    def n_cycles(self) -> float:
        """Number of cycles spanned [-] (half cycles / 2)."""
        return (self.times.size - 1) / 2.0


@dataclass(frozen=True, eq=False)
class DropTestResult:
    """Result of :func:`drop_test`.

    Attributes
    ----------
    mass : float
        Mass of the system [kg].
    fs : float
        Sampling rate [Hz].
    time, acc : numpy.ndarray
        The record: time [s] and acceleration [m/s^2].
    log_decrement : SDOFEstimate
        The paper's method (eq. 26-28) on the cycles in ``cycles``.
    fit : SDOFEstimate
        Least-squares fit of a damped sine with offset to the record from the first used
        extremum to its end.
    fit_coefficients : dict
        ``decay_rate`` [1/s], ``omega_d`` [rad/s], ``a``, ``b``, ``offset`` [m/s^2], ``t0``
        [s]: the fitted response ``exp(-r (t - t0)) (a cos wd (t - t0) + b sin wd (t - t0))
        + offset`` for ``t >= t0``.
    cycles : DropCycles
        Extrema and amplitudes used.
    residual_rms : float
        RMS of the fit residual [m/s^2].
    method : str
        Which estimate :attr:`stiffness`, :attr:`damping` and :meth:`to_params` use: ``"fit"``
        (default) or ``"log_decrement"``.
    target : str or None
        Default parameter target of :meth:`to_params` (``"tyre_front"``, ...).
    """

    mass: float
    fs: float
    time: np.ndarray
    acc: np.ndarray
    log_decrement: SDOFEstimate
    fit: SDOFEstimate
    fit_coefficients: dict
    cycles: DropCycles
    residual_rms: float
    method: str = "fit"
    target: str | None = None
    meta: dict = field(default_factory=dict)

    def _chosen(self, method: str | None) -> SDOFEstimate:
        m = METHODS.get(method or self.method)
        if m == "fit":
            return self.fit
        if m == "log_decrement":
            return self.log_decrement
        raise ParameterError(f"method = {method!r}: allowed {', '.join(map(repr, METHODS))}")

    @property
    def stiffness(self) -> float:
        """Identified stiffness k [N/m] (from :attr:`method`)."""
        return self._chosen(None).stiffness

    @property
    def damping(self) -> float:
        """Identified damping c [N s/m] (from :attr:`method`)."""
        return self._chosen(None).damping

    @property
    def stiffness_std(self) -> float:
        """Standard uncertainty of :attr:`stiffness` [N/m]."""
        return self._chosen(None).stiffness_std

    @property
    def damping_std(self) -> float:
        """Standard uncertainty of :attr:`damping` [N s/m]."""
        return self._chosen(None).damping_std

    def fitted(self, t=None) -> np.ndarray:
        """Fitted acceleration [m/s^2] at times ``t`` [s] (default the record's, NaN before t0)."""
        t = self.time if t is None else np.asarray(t, dtype=float)
        fc = self.fit_coefficients
        tau = t - fc["t0"]
        y = (np.exp(-fc["decay_rate"] * tau)
             * (fc["a"] * np.cos(fc["omega_d"] * tau) + fc["b"] * np.sin(fc["omega_d"] * tau))
             + fc["offset"])
        return np.where(tau >= 0, y, np.nan)

    def to_params(self, prefix: str | None = None, *, method: str | None = None,
                  stiffness_key: str | None = None, damping_key: str | None = None) -> dict:
        """Parameter fragment ``{prefix: {"stiffness": k [N/m], "damping": c [N s/m]}}``.

        Parameters
        ----------
        prefix : str, optional
            Target: ``"tyre_front"``, ``"tyre_rear"``, ``"seat"``, ``"cabin.front_mount"``,
            ``"cabin.rear_mount"``; default the ``target`` given to :func:`drop_test`.
        method : str, optional
            ``"fit"`` or ``"log_decrement"``; default :attr:`method`.
        stiffness_key, damping_key : str, optional
            Full dotted parameter names instead of a prefix.
        """
        est = self._chosen(method)
        return stiffness_damping_params(est.stiffness, est.damping, prefix or self.target,
                                        stiffness_key, damping_key)

    def to_toml(self, prefix: str | None = None, **kwargs) -> str:
        """TOML text of :meth:`to_params` (SI values), readable by ``tractor_ride.load_params``."""
        import tomli_w

        return tomli_w.dumps(self.to_params(prefix, **kwargs))

    def plot(self, ax=None):
        """Plot the record, the fitted response and the extrema used.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw in; a new figure is made when omitted.

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(8, 4))
        ax.plot(self.time, self.acc, lw=0.6, color="0.5", label="record")
        ax.plot(self.time, self.fitted(), lw=1.2, color="C0",
                label=(f"fit: k = {self.fit.stiffness:.4g} N/m, "
                       f"c = {self.fit.damping:.4g} N s/m"))
        ax.plot(self.cycles.times, self.cycles.values, "o", ms=4, color="C3",
                label=(f"extrema used: k = {self.log_decrement.stiffness:.4g} N/m, "
                       f"c = {self.log_decrement.damping:.4g} N s/m"))
        ax.set_xlabel("time [s]")
        ax.set_ylabel("acceleration [m/s$^2$]")
        ax.set_title(f"drop test, m = {self.mass:.4g} kg")
        ax.legend(loc="upper right", fontsize="small")
        return ax


def _estimate(method, mass, period, period_std, delta, delta_std) -> SDOFEstimate:
    """Eq. 27 and 28 from the damped period and log decrement, with first-order uncertainty."""

    def phys(p):
        t, d = p
        xi = d / math.sqrt(d * d + _TWO_PI ** 2)                       # eq. 27
        k = (_TWO_PI / t) ** 2 * mass / (1.0 - xi * xi)                 # eq. 28
        c = 2.0 * xi * math.sqrt(k * mass)                              # eq. 28
        return np.array([xi, k, c])

    cov = np.diag([period_std ** 2, delta_std ** 2])
    (xi, k, c), (u_xi, u_k, u_c) = propagate(phys, np.array([period, delta]), cov)
    return SDOFEstimate(method=method, damped_period=float(period),
                        damped_period_std=float(period_std), log_decrement=float(delta),
                        log_decrement_std=float(delta_std), damping_ratio=float(xi),
                        damping_ratio_std=float(u_xi),
                        natural_frequency=math.sqrt(k / mass) / _TWO_PI,
                        stiffness=float(k), stiffness_std=float(u_k), damping=float(c),
                        damping_std=float(u_c))


def _dominant_frequency(x: np.ndarray, fs: float) -> tuple[float, float]:
    """Frequency [Hz] of the largest spectral peak of ``x`` above the lowest bins, and its
    prominence: peak power over the median power of the spectrum [-]."""
    n = x.size
    nfft = 1 << int(math.ceil(math.log2(8 * n)))
    spec = np.abs(np.fft.rfft(x - x.mean(), nfft))
    f = np.fft.rfftfreq(nfft, 1.0 / fs)
    spec[f < 1.5 * fs / n] = 0.0   # below 1.5 cycles over the record
    ip = int(np.argmax(spec))
    return float(f[ip]), float(spec[ip] ** 2 / max(np.median(spec) ** 2, 1e-300))


def _local_extremum(t: np.ndarray, x: np.ndarray, i: int, w: int) -> tuple[float, float]:
    """Time [s] and value of the vertex of a parabola fitted to x[i-w : i+w+1]."""
    sl = slice(i - w, i + w + 1)
    tc = t[i]
    c2, c1, c0 = np.polyfit(t[sl] - tc, x[sl], 2)
    tv = -c1 / (2 * c2) if c2 != 0 else 0.0
    if not abs(tv) <= (w + 0.5) * (t[1] - t[0]):
        tv = 0.0   # vertex outside the window: keep the window centre
    return tc + tv, c0 + c1 * tv + c2 * tv * tv


def drop_test(acc, fs=None, mass=None, *, channel: str | None = None, start=None,
              min_cycles: int = 3, max_cycles: int | None = None, min_snr: float = 5.0,
              method: str = "fit", target: str | None = None) -> DropTestResult:
    """Stiffness and damping from a free-decay (drop test) acceleration record.

    The tyre (or any single-degree-of-freedom system) of mass ``m`` is dropped and rings
    down freely. The decaying cycles after the impact are found, then:

    * the paper's method: damped period T from the spacing of the extrema, logarithmic
      decrement (eq. 26) ``delta = ln(A_i / A_j) / (j - i)`` as the weighted least-squares
      slope of ``ln A`` over all used cycles (eq. 26 for every pair at once), damping ratio
      (eq. 27) ``xi = delta / sqrt(delta^2 + (2 pi)^2)``, and (eq. 28)
      ``k = (2 pi / T)^2 m / (1 - xi^2)``, ``c = 2 xi sqrt(k m)``;
    * beyond the paper: a least-squares fit of ``exp(-r t)(a cos wd t + b sin wd t) + offset``
      to the whole record from the first used extremum on, giving ``k = m (r^2 + wd^2)``,
      ``c = 2 m r`` (the same eq. 28 with ``T = 2 pi / wd``, ``xi = r / sqrt(r^2 + wd^2)``).

    Parameters
    ----------
    acc : array_like, RigRecord, str or os.PathLike
        Acceleration of the mass [m/s^2], uniformly sampled; or a record / CSV file with a
        time column and an acceleration channel.
    fs : float, optional
        Sampling rate [Hz]; required for arrays, taken from the time base of a record.
    mass : float or str
        Mass of the system [kg] (``"1200 kg"`` accepted), for a tyre the load on it.
    channel : str, optional
        Acceleration channel of a record; default its only acceleration channel.
    start : float, optional
        Time [s] (from the first sample) before which the record is ignored. The impact is
        the first sample after it that departs from the starting level by half the largest
        departure; the cycles are taken after it.
    min_cycles : int
        Fewest decaying cycles accepted [-].
    max_cycles : int, optional
        Most cycles used by the logarithmic decrement [-]; default all above the noise.
    min_snr : float
        A half cycle is used while its peak-to-peak amplitude is at least ``min_snr`` times
        the noise RMS of the record [-].
    method : str
        Estimate reported by ``.stiffness``/``.damping``/``.to_params``: ``"fit"`` (the
        whole-record fit) or ``"log_decrement"`` (the paper's eq. 26-28; ``"paper"`` is the
        same).
    target : str, optional
        Default parameter target of ``.to_params()``, e.g. ``"tyre_front"``.

    Returns
    -------
    DropTestResult

    Raises
    ------
    RecordError
        A record that is too short, non-finite, clipped, has no decaying oscillation or does
        not decay.
    ParameterError
        A missing or non-positive mass or sampling rate, or a target that is not one of
        :data:`~tractor_ride.identify.fragments.TARGETS` (checked before the record is read).
    """
    if not isinstance(method, str) or method not in METHODS:
        raise ParameterError(f"method = {method!r}: allowed {', '.join(map(repr, METHODS))}")
    method = METHODS[method]
    check_target(target)
    m = positive(mass, "mass", "mass")
    rec = as_record(acc)
    if rec is not None:
        if channel is None:
            names = rec.names("acceleration")
            if len(names) != 1:
                raise RecordError(
                    f"{rec.source}: {len(names)} acceleration channels "
                    f"({', '.join(map(repr, names))}); choose one with channel=")
            channel = names[0]
        x = rec.channel(channel, "acceleration")
        f_rec = rec.fs
        if fs is not None and abs(sample_rate(fs) - f_rec) > 0.01 * f_rec:
            raise RecordError(f"{rec.source}: fs = {fs} Hz given, the time base says "
                              f"{f_rec:.6g} Hz")
        fs = f_rec
        name = f"{rec.source} channel {channel!r}"
    else:
        if fs is None:
            raise RecordError("drop_test: fs [Hz] is required when acc is an array")
        fs = sample_rate(fs)
        name = "acc"
        x = acc
    where = locator(name, fs, rec)
    # clipping is looked for from the impact on (a flat pre-trigger is not a saturation)
    x = check_signal(x, name, where, min_samples=64, clip_check=False)
    n = x.size
    t = np.arange(n) / fs
    if rec is not None:
        t = rec.time - rec.time[0]

    # ---- start of the decay and dominant frequency
    if start is not None:
        i_lo = int(np.searchsorted(t, float(start)))
        if not 0 <= i_lo < n - 64:
            raise RecordError(f"{name}: start = {start} s leaves fewer than 64 samples")
    else:
        i_lo = 0
    # the impact: the first sample that departs from the level at the start of the record
    # (free fall, pre-trigger) by half the largest departure; everything before is ignored. A
    # record may hold two levels before it (the tyre hanging at rest, +g, then falling, 0):
    # where the signal is flat again for 20 ms after a departure, that was the release, and
    # the impact is looked for from the new level on
    seg0 = x[i_lo:]
    check_clipping(seg0, name, lambda i: where(i_lo + i), ignore_leading=True)
    i_start, flat = i_lo, max(8, int(round(0.02 * fs)))
    for _ in range(3):
        part = x[i_start:]
        lvl0 = float(np.median(part[:max(8, part.size // 50)]))
        dev = np.abs(part - lvl0)
        i0 = i_start + int(np.argmax(dev > 0.5 * dev.max()))
        after = x[i0 + 2:i0 + 2 + flat]
        if after.size == flat and np.ptp(after) < 0.05 * dev.max():
            i_start = i0 + 2
            continue
        break
    seg = x[i0:]
    if seg.size < 64:
        raise RecordError(
            f"{where(i0)}: record too short after the impact ({seg.size} samples); no decay "
            f"can be found")
    f0, prominence = _dominant_frequency(seg, fs)
    if prominence < 100.0:
        raise RecordError(
            f"{where(i0)}: no decay found: no oscillation stands out of the noise after the "
            f"impact (spectral peak {prominence:.3g} times the median); is this a free-decay "
            f"record?")
    if f0 > fs / 8:
        raise RecordError(
            f"{name}: dominant frequency {f0:.4g} Hz is sampled too slowly at fs = {fs:.6g} "
            f"Hz; at least 8 samples per cycle are needed")
    fc = min(3.0 * f0, 0.4 * fs)
    sos = signal.butter(4, fc, fs=fs, output="sos")
    smooth = signal.sosfiltfilt(sos, seg - seg.mean()) + seg.mean()
    resid = seg - smooth
    mad = np.median(np.abs(resid - np.median(resid)))
    noise = 1.4826 * mad / math.sqrt(max(1.0 - 2.0 * fc / fs, 0.05))

    # ---- walk the extrema of the smoothed signal while they stay regular and above noise
    period0 = 1.0 / f0
    w = max(2, int(round(period0 * fs / 8)))
    d = np.diff(smooth)
    cand = np.flatnonzero(np.sign(d[1:]) * np.sign(d[:-1]) < 0) + 1
    cand = cand[(cand > w + 1) & (cand < seg.size - w - 1)]
    # the longest run of extrema that alternate, are half a period apart and stand out of
    # the noise is the free decay (what comes before or after it is not)
    best: tuple[list, list] = ([], [])
    times, values = [], []
    for j in cand:
        tj, vj = _local_extremum(t[i0:], seg, int(j), w)
        if times:
            gap = tj - times[-1]
            swing = vj - values[-1]
            alternates = len(values) < 2 or swing * (values[-1] - values[-2]) < 0
            if not (0.35 * period0 <= gap <= 0.65 * period0 and alternates
                    and abs(swing) >= min_snr * noise):
                if len(times) > len(best[0]):
                    best = (times, values)
                times, values = [], []
        times.append(tj)
        values.append(vj)
        if max_cycles is not None and len(times) >= 2 * max_cycles + 1:
            break
    if len(times) > len(best[0]):
        best = (times, values)
    times, values = best
    times_a = np.array(times)
    values_a = np.array(values)
    amps = np.abs(np.diff(values_a))
    n_half = amps.size
    if n_half < 2 * min_cycles:
        raise RecordError(
            f"{where(i0)}: no decay found: {n_half / 2:g} regular decaying cycle(s) above the "
            f"noise after the impact, at least {min_cycles} needed (noise rms "
            f"{noise:.3g} m/s^2, dominant frequency {f0:.4g} Hz); is this a free-decay record?")

    # ---- paper's method: period from the extremum spacing, eq. 26 by weighted regression
    idx = np.arange(times_a.size)
    p_t, cov_t = np.polyfit(idx, times_a, 1, cov=True)
    period = 2.0 * p_t[0]
    period_std = 2.0 * math.sqrt(max(cov_t[0, 0], 0.0))
    cyc = np.arange(n_half) / 2.0
    wts = amps / amps.max()           # ln A has noise ~ sigma / A: weights A (polyfit squares)
    p_a, cov_a = np.polyfit(cyc, np.log(amps), 1, w=wts, cov="unscaled")
    res_a = np.log(amps) - np.polyval(p_a, cyc)
    dof = max(n_half - 2, 1)
    s2 = float(np.sum((wts * res_a) ** 2) / dof)
    delta = -p_a[0]
    u_scatter = math.sqrt(max(cov_a[0, 0] * s2, 0.0))
    # the half-cycle amplitudes share their extrema, so their errors are correlated: also
    # propagate the noise of each extremum value (parabola vertex) through the regression
    W = wts ** 2
    xm = float(np.sum(W * cyc) / np.sum(W))
    a_coef = W * (cyc - xm) / float(np.sum(W * (cyc - xm) ** 2))   # slope = sum a_m ln A_m
    sgn = np.sign(values_a[:-1] - values_a[1:])                    # d A_m = sgn (e_m - e_m+1)
    g = a_coef * sgn / amps
    b_coef = np.concatenate((g, [0.0])) - np.concatenate(([0.0], g))
    tw = (np.arange(-w, w + 1) / fs)
    design = np.column_stack([np.ones_like(tw), tw, tw * tw])
    s_e = noise * math.sqrt(float(np.linalg.inv(design.T @ design)[0, 0]))
    u_noise = s_e * float(np.sqrt(np.sum(b_coef ** 2)))
    delta_std = max(u_scatter, u_noise)
    pairs = np.log(amps[:-2] / amps[2:]) if n_half > 2 else np.empty(0)
    if not delta > max(3.0 * delta_std, 1e-4):
        raise RecordError(
            f"{name}: no decay: the cycle amplitudes do not decrease (log decrement "
            f"{delta:.3g} +- {delta_std:.2g} over {n_half / 2:g} cycles); a drop test must "
            f"ring down freely")
    logdec = _estimate("log_decrement", m, period, period_std, delta, delta_std)

    # ---- least-squares fit of the damped response from the first used extremum to the end
    k0 = i0 + int(np.searchsorted(t[i0:], times_a[0])) - w
    k0 = max(k0, i0 + 1)
    tt = t[k0:] - t[k0]
    y = x[k0:]
    r0 = delta / period
    wd0 = _TWO_PI / period

    def basis(r, wd):
        e = np.exp(-r * tt)
        return np.column_stack([e * np.cos(wd * tt), e * np.sin(wd * tt), np.ones_like(tt)])

    lin, *_ = np.linalg.lstsq(basis(r0, wd0), y, rcond=None)

    def resid_fn(p):
        r, wd, a, b, off = p
        e = np.exp(-r * tt)
        return e * (a * np.cos(wd * tt) + b * np.sin(wd * tt)) + off - y

    sol = optimize.least_squares(resid_fn, np.array([r0, wd0, lin[0], lin[1], lin[2]]),
                                 x_scale=np.array([r0, wd0, np.abs(lin[:2]).max(),
                                                   np.abs(lin[:2]).max(), max(noise, 1e-12)]),
                                 method="lm")
    r, wd, a, b, off = sol.x
    dof = max(tt.size - 5, 1)
    s2 = float(np.sum(sol.fun ** 2) / dof)
    jtj = sol.jac.T @ sol.jac
    try:
        cov = np.linalg.inv(jtj) * s2
    except np.linalg.LinAlgError:
        cov = np.full((5, 5), np.nan)
    resid_rms = math.sqrt(float(np.mean(sol.fun ** 2)))
    amp0 = math.hypot(a, b)
    if not (sol.success and r > 0 and wd > 0) or resid_rms > 0.3 * amp0:
        raise RecordError(
            f"{name}: the damped-sine model does not fit the record (decay rate {r:.3g} 1/s, "
            f"residual rms {resid_rms:.3g} m/s^2 against amplitude {amp0:.3g} m/s^2); the "
            f"record is not the free decay of a single-degree-of-freedom system")

    def phys_fit(p):
        rr, ww = p
        return np.array([_TWO_PI / ww, _TWO_PI * rr / ww,
                         rr / math.hypot(rr, ww), m * (rr * rr + ww * ww), 2.0 * m * rr])

    (T_f, d_f, xi_f, k_f, c_f), (uT, ud, uxi, uk, uc) = propagate(
        phys_fit, np.array([r, wd]), cov[:2, :2])
    fit = SDOFEstimate(method="least_squares", damped_period=float(T_f),
                       damped_period_std=float(uT), log_decrement=float(d_f),
                       log_decrement_std=float(ud), damping_ratio=float(xi_f),
                       damping_ratio_std=float(uxi),
                       natural_frequency=math.sqrt(k_f / m) / _TWO_PI, stiffness=float(k_f),
                       stiffness_std=float(uk), damping=float(c_f), damping_std=float(uc))
    for arr in (times_a, values_a, amps, pairs):
        arr.setflags(write=False)
    x_ro = x.copy()
    x_ro.setflags(write=False)
    t.setflags(write=False)
    return DropTestResult(
        mass=m, fs=float(fs), time=t, acc=x_ro, log_decrement=logdec, fit=fit,
        fit_coefficients={"decay_rate": float(r), "omega_d": float(wd), "a": float(a),
                          "b": float(b), "offset": float(off), "t0": float(t[k0])},
        cycles=DropCycles(times=times_a, values=values_a, amplitudes=amps,
                          pair_decrements=pairs, noise_rms=float(noise)),
        residual_rms=resid_rms, method=method, target=target,
        meta={"source": name, "impact_index": i0, "dominant_frequency": f0})
