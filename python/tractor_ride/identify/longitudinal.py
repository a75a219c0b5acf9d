"""Longitudinal tyre relaxation model from a force response to slip: paper eq. 29-30.

Helper of :mod:`tractor_ride.identify`, which documents the method and re-exports
:func:`longitudinal_tyre` and :class:`LongitudinalTyreResult`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import optimize, signal

from ..errors import ParameterError, RecordError
from .checks import check_same_length, check_signal, locator, positive
from .fragments import TYRE_TARGETS, _nest, check_target
from .records import as_record

__all__ = ["longitudinal_tyre", "LongitudinalTyreResult", "relaxation_response"]


def relaxation_response(slip, dt: float, slip_stiffness: float, time_constant: float,
                        force0: float = 0.0) -> np.ndarray:
    """Force of the first-order relaxation model (eq. 29) driven by a sampled slip.

    Solves ``tau dF/dt + F = C slip`` exactly for a slip that is linear between samples
    (first-order hold), so the result does not depend on the step beyond that assumption.

    Parameters
    ----------
    slip : array_like
        Longitudinal slip at uniform times [-].
    dt : float
        Sample spacing [s].
    slip_stiffness : float
        C [N].
    time_constant : float
        ``tau = sigma / v`` [s].
    force0 : float
        Force at the first sample [N].

    Returns
    -------
    numpy.ndarray
        Force at the sample times [N].
    """
    g = np.asarray(slip, dtype=float)
    e = math.exp(-dt / time_constant)
    b0 = 1.0 - time_constant * (1.0 - e) / dt
    b1 = (1.0 - e) - b0
    out = np.empty_like(g)
    out[0] = force0
    if g.size > 1:
        zi = np.array([slip_stiffness * b1 * g[0] + e * force0])
        out[1:], _ = signal.lfilter([slip_stiffness * b0, slip_stiffness * b1], [1.0, -e],
                                    g[1:], zi=zi)
    return out


@dataclass(frozen=True, eq=False)
class LongitudinalTyreResult:
    """Result of :func:`longitudinal_tyre`.

    Attributes
    ----------
    slip_stiffness, slip_stiffness_std : float
        C_gamma [N] (force per unit slip).
    relaxation_length, relaxation_length_std : float
        sigma_gamma [m].
    speed : float
        Forward speed v of the test [m/s].
    time_constant : float
        sigma / v [s].
    force_offset : float
        Fitted zero offset of the force channel [N].
    residual_rms : float
        RMS of the force residual [N].
    time, slip, force, fitted_force : numpy.ndarray
        The record [s], [-], [N] and the fitted force [N].
    target : str or None
        Default target of :meth:`to_params` (``"tyre_front"`` or ``"tyre_rear"``).
    """

    slip_stiffness: float
    slip_stiffness_std: float
    relaxation_length: float
    relaxation_length_std: float
    speed: float
    time_constant: float
    force_offset: float
    residual_rms: float
    time: np.ndarray
    slip: np.ndarray
    force: np.ndarray
    fitted_force: np.ndarray
    target: str | None = None
    meta: dict = field(default_factory=dict)

    @property
    def longitudinal_stiffness(self) -> float:
        """k_x = C / sigma [N/m] (eq. 30)."""
        return self.slip_stiffness / self.relaxation_length

    @property
    def longitudinal_damping(self) -> float:
        """c_x = C / v [N s/m] at the test speed (eq. 30)."""
        return self.slip_stiffness / self.speed

    def at_speed(self, speed) -> tuple[float, float]:
        """(k_x [N/m], c_x [N s/m]) of eq. 30 at another forward speed [m/s]."""
        v = positive(speed, "velocity", "speed")
        return self.longitudinal_stiffness, self.slip_stiffness / v

    def to_params(self, prefix: str | None = None) -> dict:
        """Fragment ``{prefix: {"slip_stiffness": C [N], "relaxation_length": sigma [m]}}``.

        Parameters
        ----------
        prefix : str, optional
            ``"tyre_front"`` or ``"tyre_rear"``; default the ``target`` given to
            :func:`longitudinal_tyre`.
        """
        prefix = prefix or self.target
        if prefix not in TYRE_TARGETS:
            raise ParameterError(
                f"target {prefix!r}: the longitudinal tyre parameters belong to one of "
                f"{', '.join(map(repr, TYRE_TARGETS))}")
        for v, what, unit in ((self.slip_stiffness, "slip_stiffness", "N"),
                              (self.relaxation_length, "relaxation_length", "m")):
            if not (math.isfinite(v) and v > 0):
                raise ParameterError(f"{prefix}.{what} = {v!r} {unit}: not a finite positive "
                                     f"value, it cannot be used as a parameter")
        return _nest({f"{prefix}.slip_stiffness": self.slip_stiffness,
                      f"{prefix}.relaxation_length": self.relaxation_length})

    def to_toml(self, prefix: str | None = None) -> str:
        """TOML text of :meth:`to_params` (SI values), readable by ``tractor_ride.load_params``."""
        import tomli_w

        return tomli_w.dumps(self.to_params(prefix))

    def plot(self, ax=None):
        """Plot the measured and fitted force, with the slip on a second axis.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw in; a new figure is made when omitted.

        Returns
        -------
        matplotlib.axes.Axes
            The force axes (the slip axes is its twin).
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(8, 4))
        ax.plot(self.time, self.force, lw=0.6, color="0.5", label="measured force")
        ax.plot(self.time, self.fitted_force, lw=1.2, color="C0",
                label=(f"fit: C = {self.slip_stiffness:.4g} N, "
                       f"sigma = {self.relaxation_length:.3g} m"))
        ax2 = ax.twinx()
        ax2.plot(self.time, self.slip, lw=0.8, color="C1", alpha=0.7)
        ax2.set_ylabel("slip [-]", color="C1")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("longitudinal force [N]")
        ax.set_title(f"longitudinal tyre, v = {self.speed:.3g} m/s")
        ax.legend(loc="upper left", fontsize="small")
        return ax


def longitudinal_tyre(time, slip=None, force=None, speed=None, *, channels=None,
                      target: str | None = None) -> LongitudinalTyreResult:
    """Slip stiffness and relaxation length from a longitudinal force response (eq. 29-30).

    Fits the first-order relaxation model (eq. 29) ``(sigma / v) dF/dt + F = C slip`` to the
    measured force: the model force is computed exactly from the measured slip (taken linear
    between samples) with an unknown initial force, plus a constant offset of the force
    channel; C and ``tau = sigma / v`` are found by nonlinear least squares (C, the initial
    force and the offset enter linearly and are solved exactly at each tau, then all four
    are refined together for the covariance). Then eq. 30: ``k_x = C / sigma``,
    ``c_x = C / v``.

    Parameters
    ----------
    time : array_like, RigRecord, str or os.PathLike
        Sample times [s] (uniform), or a record / CSV file with slip and force channels,
        e.g. ``time [s],slip [%],force [kN]``.
    slip : array_like, optional
        Longitudinal slip gamma = (r theta' - x') / v at the sample times [-]; omitted for a
        record.
    force : array_like, optional
        Longitudinal tyre force [N]; omitted for a record.
    speed : float or str
        Constant forward speed v of the test [m/s] (``"7.2 km/h"`` accepted).
    channels : (str, str), optional
        Slip and force channel names of a record; default its dimensionless channel and its
        force channel.
    target : str, optional
        Default target of ``.to_params()``: ``"tyre_front"`` or ``"tyre_rear"``.

    Returns
    -------
    LongitudinalTyreResult

    Raises
    ------
    RecordError
        Records too short, non-finite, clipped, of mismatched lengths, with a slip that does
        not vary, or a relaxation too fast or too slow to resolve in the record.
    ParameterError
        A missing or non-positive speed, or a target that is neither ``"tyre_front"`` nor
        ``"tyre_rear"`` (checked before the record is read).
    """
    check_target(target, longitudinal=True)
    v = positive(speed, "velocity", "speed")
    rec = as_record(time)
    if rec is not None:
        if channels is None:
            sn, fn = rec.names("dimensionless"), rec.names("force")
            if len(sn) != 1 or len(fn) != 1:
                raise RecordError(
                    f"{rec.source}: expected one slip channel (unit '-' or '%') and one force "
                    f"channel, found {sn} and {fn}; name them with channels=(slip, force)")
            channels = (sn[0], fn[0])
        slip = rec.channel(channels[0], "dimensionless")
        force = rec.channel(channels[1], "force")
        t = rec.time
        where = rec.where
        label = rec.source
    else:
        if slip is None or force is None:
            raise RecordError("longitudinal_tyre: time, slip and force are all required")
        label = "record"
        t = check_signal(time, "time", lambda i: f"time: sample {i}", 20, clip_check=False)
        dt_all = np.diff(t)
        if np.any(~(dt_all > 0)):
            i = int(np.flatnonzero(~(dt_all > 0))[0]) + 1
            raise RecordError(f"time: sample {i} ({t[i]!r} s) does not exceed the previous "
                              f"one; time must be strictly increasing")
        med = float(np.median(dt_all))
        if np.any(np.abs(dt_all - med) > 0.01 * med):
            raise RecordError("time: non-uniform sampling; resample to a uniform time base")
        where = locator(label, 1.0 / med, None)
    slip = check_signal(slip, f"{label} slip", where, 20, clip_check=False)
    force = check_signal(force, f"{label} force", where, 20)
    check_same_length(np.asarray(t), slip, "time", "slip")
    check_same_length(slip, force, "slip", "force")
    t = np.asarray(t, dtype=float)
    t = t - t[0]
    n = t.size
    dt = float(t[-1] / (n - 1))
    span = float(np.ptp(slip))
    if not span > 1e-9 * max(1.0, float(np.abs(slip).max())):
        raise RecordError(
            f"{label}: the slip does not vary (range {span:.3g}); a constant slip cannot "
            f"separate the slip stiffness from an offset, nor show the relaxation")

    def design(tau):
        e = np.exp(-t / tau)
        return np.column_stack([relaxation_response(slip, dt, 1.0, tau, 0.0), e,
                                np.ones(n)])

    def linear_fit(tau):
        A = design(tau)
        coef, *_ = np.linalg.lstsq(A, force, rcond=None)
        r = A @ coef - force
        return float(r @ r), coef

    lo, hi = 0.1 * dt, 0.5 * t[-1]
    grid = np.geomspace(lo, hi, 60)
    costs = [linear_fit(tau)[0] for tau in grid]
    j = int(np.argmin(costs))
    if j in (0, grid.size - 1):
        which = "faster than the sampling" if j == 0 else "slower than the record"
        raise RecordError(
            f"{label}: the relaxation is {which}: the best time constant sigma/v is at the "
            f"edge of [{lo:.3g}, {hi:.3g}] s; sample faster or record longer")
    res = optimize.minimize_scalar(lambda lt: linear_fit(math.exp(lt))[0],
                                   bracket=(math.log(grid[j - 1]), math.log(grid[j]),
                                            math.log(grid[j + 1])))
    tau = math.exp(res.x)
    _, (C, F0, off) = linear_fit(tau)

    def resid(p):
        c_, tau_, f0_, off_ = p
        return relaxation_response(slip, dt, c_, tau_, f0_) + off_ - force

    x0 = np.array([C, tau, F0 + 0.0, off])
    scale = np.array([abs(C) or 1.0, tau, max(abs(F0), abs(C) * span, 1.0),
                      max(abs(off), abs(C) * span, 1.0)])
    sol = optimize.least_squares(resid, x0, x_scale=scale, method="lm")
    C, tau, F0, off = sol.x
    dof = max(n - 4, 1)
    s2 = float(sol.fun @ sol.fun) / dof
    try:
        cov = np.linalg.inv(sol.jac.T @ sol.jac) * s2
    except np.linalg.LinAlgError:
        cov = np.full((4, 4), np.nan)
    if not (C > 0 and tau > 0):
        raise RecordError(
            f"{label}: the fit gives a slip stiffness {C:.3g} N and time constant {tau:.3g} s; "
            f"the force does not follow the slip as a tyre does")
    u_C = math.sqrt(max(cov[0, 0], 0.0))
    u_tau = math.sqrt(max(cov[1, 1], 0.0))
    fitted = relaxation_response(slip, dt, C, tau, F0) + off
    for a in (t, slip, force, fitted):
        a.setflags(write=False)
    return LongitudinalTyreResult(
        slip_stiffness=float(C), slip_stiffness_std=u_C, relaxation_length=float(tau * v),
        relaxation_length_std=u_tau * v, speed=v, time_constant=float(tau),
        force_offset=float(off), residual_rms=math.sqrt(float(np.mean(sol.fun ** 2))),
        time=t, slip=slip, force=force, fitted_force=fitted, target=target,
        meta={"source": label, "initial_force": float(F0), "dt": dt})
