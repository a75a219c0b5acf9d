"""Integration settings of a run: the method, the tolerances and the accuracy they are chosen for
(docs/model.md section 8)."""

from __future__ import annotations

import math
from dataclasses import dataclass


from ..errors import ParameterError
from ..units import scalar


@dataclass(frozen=True)
class SolverOptions:
    """Integration settings.

    Parameters
    ----------
    method : {"auto", "dopri5", "ark4", "rk4"}
        ``"dopri5"``: adaptive Dormand-Prince 5(4) with 4th-order dense output, explicit;
        ``"ark4"``: adaptive IMEX Runge-Kutta ARK4(3)6L[2]SA (Kennedy & Carpenter 2003),
        implicit (L-stable) on the gas volumes and the seal bristle, explicit on the rest;
        ``"rk4"``: fixed-step classical RK4. ``"auto"`` (default) picks ``"ark4"`` for a model
        with valve 9 open, whose oil transfer between the accumulators is stiff (rate
        :func:`transfer_rate`, about 1600 1/s), and ``"dopri5"`` otherwise (docs/model.md,
        section 8). The method a run used is in ``res.meta["solver"]["method"]``.
    rtol : float, optional
        Relative tolerance of the adaptive methods [-]; default the method's: 1e-5 for
        ``"dopri5"``, 7e-7 for ``"ark4"`` (whose error estimate is of order 3), chosen so that
        halving them moves no channel of the case-IV runs by more than about 0.8 % of its RMS
        (docs/model.md, section 8).
    atol : float, optional
        Absolute tolerance [m, m/s, rad, rad/s; gas volumes relative to their precharge volume];
        default rtol / 50.
    h : float
        Fixed step of ``"rk4"`` or first step of the adaptive methods [s]; 0 = automatic.
    h_max : float
        Largest step [s].
    max_steps : int
        Work budget: the run fails beyond this many steps.
    accuracy : {"histories", "metrics"}
        What the default tolerances (rtol None) are chosen for: ``"histories"`` (default) the
        time histories, as above; ``"metrics"`` run metrics (RMS, VDV, MTVV, crest factor of
        ``Response.comfort()``): rtol 2e-4 for ``"dopri5"``, 2e-5 for ``"ark4"``, each metric
        within about 0.02 % of a converged run (docs/model.md, section 8); the studies' default.
    axle_tol_factor : float, optional
        Factor on the tolerance of the axle rate [-] (docs/model.md, section 8, "The axle
        rate"): the strut and the tyre damp the axle within milliseconds, so its local errors
        fade before they reach the other states. Default: with the default tolerances (rtol
        None) the method's for the accuracy asked (``_core.AXLE_TOL_DEFAULTS``: 10 for
        ``"dopri5"`` and 1 for ``"ark4"`` for time histories, 1 and 10 for metrics), with
        tolerances given 1. The factor a run used is in ``res.meta["solver"]``.
    """

    method: str = "auto"
    rtol: float | None = None
    atol: float | None = None
    h: float = 0.0
    h_max: float = 0.02
    max_steps: int = 20_000_000
    accuracy: str = "histories"
    axle_tol_factor: float | None = None

    def __post_init__(self):
        for name in ("rtol", "atol", "h", "h_max", "max_steps", "axle_tol_factor"):
            v = scalar(getattr(self, name))  # a numpy scalar or 0-d array: the number it holds
            object.__setattr__(self, name, v)
        if self.method not in ("auto", "dopri5", "ark4", "rk4"):
            raise ParameterError(f"solver method = {self.method!r}: allowed 'auto', 'dopri5', 'ark4', 'rk4'")
        for name in ("rtol", "atol"):
            v = getattr(self, name)
            if v is not None and not (isinstance(v, (int, float)) and math.isfinite(v) and 0 < v < 1):
                raise ParameterError(f"solver {name} = {v!r}: allowed (0, 1) or None (the method's default)")
        f = self.axle_tol_factor
        if f is not None and not (isinstance(f, (int, float)) and math.isfinite(f) and 0 < f <= 1e6):
            raise ParameterError(f"solver axle_tol_factor = {f!r}: allowed (0, 1e6] or None (the default)")
        if self.accuracy not in ("histories", "metrics"):
            raise ParameterError(f"solver accuracy = {self.accuracy!r}: allowed 'histories', 'metrics'")
        if self.method == "rk4" and not self.h > 0:
            raise ParameterError("solver h: the fixed-step method 'rk4' needs a step h > 0 [s]")
        if not (self.h >= 0 and self.h_max > 0 and self.max_steps > 0):
            raise ParameterError("solver h, h_max, max_steps must be >= 0, > 0 and > 0")

    def as_core(self, fs: float, duration: float) -> dict[str, float]:
        # 0 = the method's default, resolved in the core per model
        return {"rtol": self.rtol or 0.0, "atol": self.atol or 0.0, "h": self.h, "h_max": self.h_max,
                "max_steps": float(self.max_steps), "fs": fs, "duration": duration,
                "metrics_accuracy": float(self.accuracy == "metrics"),
                "axle_tol_factor": float(self.axle_tol_factor or 0.0)}


def _check_solver(solver) -> "SolverOptions":
    if solver is None:
        return SolverOptions()
    if not isinstance(solver, SolverOptions):
        raise ParameterError(f"solver = {solver!r}: expected a tractor_ride.SolverOptions or None")
    return solver
