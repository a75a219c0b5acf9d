r"""Equivalent (statistical) linearisation of the strut under a random road, iterated to a fixed point.

A linearisation about rest holds the strut on the laminar slope ``R q_t`` of its orifices and,
with the LuGre law, on a stuck seal bristle: a road's motion sees neither. Statistical
linearisation (Roberts and Spanos, "Random Vibration and Statistical Linearization", Dover
2003, ch. 5) replaces each nonlinear element ``f(x)`` by the gain that minimises the mean
square error under the Gaussian response it sees, which for a zero-mean Gaussian input of
standard deviation sigma is the expected slope (Stein's lemma, ``E[x f(x)] = sigma^2 E[f'(x)]``):

* **orifices** ``dp(q) = R q (|q| + q_t)`` (docs/model.md section 4):
  ``E[dp'(q)] = R (2 sqrt(2/pi) sigma_q + q_t)``, the rest slope ``R q_t`` of a model whose
  transition flow is ``q_t,eq = q_t + 2 sqrt(2/pi) sigma_q`` (set on the core with
  ``CoreModel.with_transition_flows``). The flows by continuity, per cylinder:
  ``q_A = -dV_A/dt``, ``q_B = dV_B/dt`` (the gas volumes' responses) and
  ``q_9 = A_1 sdot - q_A`` (on the planar model the same as ``q_A = A_1 sdot - q_9``,
  ``q_B = A_2 sdot - q_9`` of the channels ``strut_velocity`` and ``valve9_flow``), their
  sigmas from the complex responses combined (the cross terms kept);
* **seal friction**, by default (``seal="lugre"``) the LuGre bristle's own equivalent, its
  state kept: ``zdot = v - sigma_0 |v| z / g(v)`` becomes ``zdot = (1 - beta) v - alpha z``
  with ``alpha = sigma_0 E[|v|/g]`` and ``beta = sigma_0 rho E[|v|/g - v|v|g'/g^2]``,
  ``rho = cov(v, z) / sigma_v^2`` (:func:`~tractor_ride.spectral.gaussian.bristle_expectations`),
  put into the linearisation about rest by :meth:`_Setup.linearise`; it holds the presliding
  at small amplitude approximately (flagged above :data:`PRESLIDING_LEVEL_LUGRE`);
* **seal friction** with ``seal="steady"``: the steady-sliding law ``F(v) = sgn(v) g(v) + f_v v`` (the LuGre law's
  steady state, and the tanh law's for ``v >> v_eps``) has
  ``c_eq = E[v F(v)] / sigma_v^2 = f_v + E[|v| g(|v|)] / sigma_v^2``, in closed form for the
  exponential Stribeck curve (:func:`friction_equivalent_damping`); the model linearised is the tanh
  law (``lugre=False``) with the regularisation ``v_eps,eq = F_s / (c_eq - f_v)``, whose slope
  at rest is ``c_eq``. The LuGre law's presliding (the bristle stuck at small amplitude, a
  spring sigma_0 in series) is left out: it matters when the strut's travel is of the order
  of ``F_c / sigma_0``, which :func:`presliding_index` measures and :data:`PRESLIDING_LEVEL`
  flags;
* **gas springs**: the expected stiffness ``E[k(s)] / k(0)`` over the Gaussian strut travel
  (Gauss-Hermite quadrature of the gas law's stiffness) is reported, not applied;
* **limits of the Gaussian picture**: the probabilities of striking each stop,
  ``P(s > s_c - s_0)`` and ``P(s < -s_e - s_0)``, and of each tyre leaving the ground,
  ``P(F_dyn < -F_static)``; above :data:`VALIDITY_LEVEL` the result is flagged (the time domain
  is then the answer). Not treated: the cross-connected spatial circuits (refused), controlled
  valves, and the mean shift of the asymmetric gas springs and orifices (the response is taken
  zero-mean about rest).

The iteration ``sigma -> coefficients -> linear model -> sigma`` (:func:`equivalent_linearisation`)
stops when no coefficient changes by more than ``tol`` relative. docs/model.md section 18
derives it and validation.md's "Spectral ride metrics" maps its accuracy.

The set-up of a model's elements, the equivalent coefficients, the fixed point and its report
are here; the Gaussian formulas of each element are apart in
:mod:`~tractor_ride.spectral.gaussian`, the linearisations in
:mod:`~tractor_ride.spectral.linearise` and the responses' sigmas in
:mod:`~tractor_ride.spectral.sigmas`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import ModelError, ParameterError
from ..linear import LinearModel
from .gaussian import (_normal_tail, bristle_expectations, friction_equivalent_damping,
                       gas_stiffness_ratio, orifice_equivalent_flow, presliding_index)
from .linearise import _Linearisation
from .roads import RoadSpectrum
from .sigmas import _sigmas, finish_spectrum

__all__ = ["EquivalentLinearisation", "equivalent_linearisation", "VALIDITY_LEVEL",
           "PRESLIDING_LEVEL", "PRESLIDING_LEVEL_LUGRE", "TYRE_FRICTION_LEVEL",
           "TYRE_PROBABILITY_LEVEL", "FRICTION_MODES"]

#: The probability of a stop strike or a tyre lift-off above which a result is flagged [-]
#: (validation.md, "Spectral ride metrics": the seat Wk RMS error grows past 5 % beyond it).
VALIDITY_LEVEL = 0.01
#: The presliding index above which a result is flagged [-] (:func:`presliding_index`;
#: validation.md, "Spectral ride metrics"): with the steady-sliding law, which leaves the
#: presliding out, and with the bristle's own equivalent, which holds it approximately.
PRESLIDING_LEVEL = 0.08
PRESLIDING_LEVEL_LUGRE = 0.3
#: The tyre loads' own flag (``tyre_loads_valid``; validation.md, "Spectral ride metrics"):
#: raised where the seal's Coulomb friction of a cylinder exceeds this share of the RMS of its
#: wheel's dynamic load [-] (the seal then sticks for long spells and the Gaussian equivalent
#: passes too little force to the tyre: with valve 9 open up to 21 % low at ratios 0.37-1.3,
#: within 3 % without the seal), or where a stop strike is more likely than
#: :data:`TYRE_PROBABILITY_LEVEL` (3-9 % low at 0.6-0.8 %).
TYRE_FRICTION_LEVEL = 0.35
TYRE_PROBABILITY_LEVEL = 0.005
#: The seal's equivalent laws: the LuGre bristle's own (its state kept, the presliding in it)
#: and the steady-sliding law's equivalent damping (through the tanh law).
FRICTION_MODES = ("lugre", "steady")
#: The coefficients iterated as they are (they may be zero or negative); the others in logs.
_LINEAR_KEYS = ("bristle_beta",)

@dataclass(frozen=True)
class EquivalentLinearisation:
    """The equivalent linear model of a set-up on a road, and what it took.

    Attributes
    ----------
    linear_model : LinearModel
        The model linearised with the equivalent coefficients.
    coefficients : dict of str to float
        The equivalent values: ``qt_a``, ``qt_b``, ``qt_9`` [m^3/s] (transition flows of the
        planar strut's orifices A, B and valve 9), ``orifice_a_damping``, ``orifice_b_damping``,
        ``valve9_damping`` [Pa s/m^3] (``R q_t,eq``), ``friction_damping`` [N s/m] (c_eq) and
        ``friction_regularisation`` [m/s] (v_eps,eq); at rest the same keys with ``_rest``.
    sigmas : dict of str to float
        The standard deviations they came from: ``strut_velocity`` [m/s], ``flow_a``,
        ``flow_b``, ``valve9_flow`` [m^3/s], ``strut_deflection`` [m].
    gas_stiffness_ratio : float
        ``E[k(s)] / k(0)`` of the gas springs [-] (diagnostic, not applied).
    probabilities : dict of str to float
        ``bump_stop``, ``rebound_stop`` (per side on the spatial model) and
        ``<tyre>_lift_off`` [-].
    presliding : float
        The seal's presliding index [-] (:func:`presliding_index`; 0 without seal friction).
    valid : bool
        No probability above ``level`` and the presliding index not above
        :data:`PRESLIDING_LEVEL`.
    level : float
        The validity level [-].
    iterations : int
        Fixed-point iterations taken.
    change : float
        The last relative change of the coefficients [-].
    history : list of dict
        The coefficients of every iteration.
    spectrum : tuple or None
        ``(grid, psd, eigenvalues)`` of the linear model on the road, as the last iteration
        computed them (the FrequencyGrid, every output's PSD, A's eigenvalues).
    memory : tuple or None
        The iteration's last secant pairs and the coefficients' names.
    friction_ratio : float
        The seal's Coulomb friction per cylinder over the RMS of its front wheel's dynamic
        load, the largest over the wheels [-] (0 without seal friction).
    tyre_loads_valid : bool
        ``valid``, the friction ratio not above :data:`TYRE_FRICTION_LEVEL` and no stop
        strike more likely than :data:`TYRE_PROBABILITY_LEVEL`: the dynamic tyre loads' own
        flag, stricter than ``valid`` (which the seat's accuracy sets).
    """

    linear_model: LinearModel
    coefficients: dict
    sigmas: dict
    gas_stiffness_ratio: float
    probabilities: dict
    presliding: float
    valid: bool
    level: float
    iterations: int
    change: float
    history: list = field(default_factory=list)
    spectrum: tuple | None = field(default=None, repr=False)
    memory: tuple | None = field(default=None, repr=False)
    friction_ratio: float = 0.0
    tyre_loads_valid: bool = True

    def to_dict(self) -> dict:
        """Everything but the linear model and the history, as plain values."""
        return {"coefficients": dict(self.coefficients), "sigmas": dict(self.sigmas),
                "gas_stiffness_ratio": self.gas_stiffness_ratio,
                "probabilities": dict(self.probabilities), "presliding": self.presliding,
                "valid": self.valid, "friction_ratio": self.friction_ratio,
                "tyre_loads_valid": self.tyre_loads_valid,
                "level": self.level, "iterations": self.iterations, "change": self.change}


def _transition_flow(re_t: float, nu: float, area: float) -> float:
    """q_t = Re_t nu pi d / 4 of a circular orifice of area ``area`` (orifice.rs)."""
    if area <= 0:
        return 0.0
    return re_t * nu * math.pi * math.sqrt(4.0 * area / math.pi) / 4.0


def _resistance(p, area: float) -> float:
    if area <= 0:
        return math.inf
    return p["strut.oil_density"] / (2.0 * p["strut.discharge_coefficient"] ** 2 * area ** 2)


class _Setup:
    """What the iteration needs of a built model: its params, the strut's constants, the
    channels' rows, and how to rebuild it with new coefficients."""

    def __init__(self, built, spec: RoadSpectrum, friction: str = "lugre"):
        self.built, self.spec = built, spec
        if friction not in FRICTION_MODES:
            raise ParameterError(f"friction = {friction!r}: allowed "
                                 f"{', '.join(map(repr, FRICTION_MODES))}")
        p = built.params
        self.p = p
        self.spatial = built.model == "spatial"
        sw = built.switches
        self.strut = bool(sw.get("front_suspension", False))
        self.orifices = self.strut and bool(sw.get("orifice_losses", True))
        self.friction = self.strut and bool(sw.get("friction", True))
        if self.spatial and sw.get("cross_connected", False):
            raise ModelError("the equivalent linearisation does not treat the cross-connected "
                             "spatial circuits (cross_connected=True); use method='rest' or "
                             "the time domain")
        self.share = 0.5 if self.spatial else 1.0
        d, dr = p["strut.piston_diameter"], p["strut.rod_diameter"]
        self.a1 = math.pi * d * d / 4
        self.a2 = math.pi * (d * d - dr * dr) / 4
        re_t, nu = p["strut.transition_reynolds"], p["strut.oil_viscosity"]
        self.area9 = p["strut.valve9_area"]
        self.qt_rest = {"qt_a": _transition_flow(re_t, nu, p["strut.orifice_a_area"]),
                        "qt_b": _transition_flow(re_t, nu, p["strut.orifice_b_area"]),
                        "qt_9": _transition_flow(re_t, nu, self.area9)}
        paper = p.choices().get("reading.orifice") == "paper" and self.area9 > 0
        k = 4.0 if paper else 1.0
        self.r = {"qt_a": k * _resistance(p, p["strut.orifice_a_area"]),
                  "qt_b": k * _resistance(p, p["strut.orifice_b_area"]),
                  "qt_9": _resistance(p, self.area9)}
        self.viscous_odd = p.choices().get("reading.friction", "corrected") != "paper"
        self.fric = dict(coulomb=p["strut.coulomb_friction"], static=p["strut.static_friction"],
                         stribeck_velocity=p["strut.stribeck_velocity"],
                         viscous=p["strut.viscous_friction"], viscous_odd=self.viscous_odd)
        self.eq = built.equilibrium()
        if self.friction:
            self.tanh_switches = dict(sw, lugre=False)
            from ..model import _core_numbers

            self.numbers = _core_numbers(p, sw)  # as build gives them the core
            self.choices = p.choices()
        self.sides = ("left_", "right_") if self.spatial else ("",)
        # the LuGre bristle's own equivalent (its state kept), or the steady-sliding law
        self.bristle = (self.friction and friction == "lugre"
                        and bool(sw.get("lugre", True)))
        self.sigma0 = self.share * p["strut.bristle_stiffness"]  # a cylinder's
        self.sigma1 = self.share * p["strut.bristle_damping"]
        self._linearise = _Linearisation(built)
        self.modal_rows = None  # _modal_rows's selection of the rows, for the next models

    def rest_damping(self) -> float:
        """The rest slope F_s / v_eps + f_v of the tanh law with the set's v_eps [N s/m]."""
        visc = self.fric["viscous"] if self.viscous_odd else 0.0
        return self.fric["static"] / self.p["strut.friction_regularisation"] + visc

    def linearise(self, built, coef: dict | None = None) -> LinearModel:
        """The linearisation of ``built`` (a model of :meth:`model_with`), with the bristle's
        equivalent law put in where ``coef`` has it: per cylinder the bristle rate at rest
        ``zdot = sdot`` becomes ``zdot = (1 - beta) sdot - alpha z`` and the seal force
        ``sigma_0 z + sigma_1 zdot + f_v sdot`` follows it through its ``sigma_1 zdot``
        term (``A[:, z] / sigma_0`` is every state's rate per newton of seal force)."""
        lin = self._linearise(built)
        if not (self.bristle and coef and "bristle_relaxation" in coef):
            return lin
        a, c = lin.A.copy(), lin.C.copy()
        alpha, beta = coef["bristle_relaxation"], coef["bristle_beta"]
        for side in self.sides:
            iz = lin.states.index(f"{side}strut_bristle_deflection")
            rate = lin.A[iz].copy()  # d(sdot)/dx: the bristle rate at rest
            new = (1.0 - beta) * rate
            new[iz] -= alpha
            force = self.sigma1 * (new - rate)
            a += np.outer(lin.A[:, iz] / self.sigma0, force)
            c += np.outer(lin.C[:, iz] / self.sigma0, force)
            a[iz] = new
        return LinearModel(a, lin.B, c, lin.D, lin.states, lin.outputs, lin.delay, lin.model)

    def model_with(self, coef: dict):
        """The built model with the equivalent coefficients (the orifices' transition flows;
        the steady-sliding law's regularisation)."""
        built = self.built
        if self.friction and not self.bristle:
            from .. import _core

            visc = self.fric["viscous"] if self.viscous_odd else 0.0
            numbers = dict(self.numbers)
            numbers["strut.friction_regularisation"] = (
                self.fric["static"] / max(coef["friction_damping"] - visc, 1e-300))
            core = _core.CoreModel(numbers, self.tanh_switches, built.speed, self.choices,
                                   built.model)
            built = dataclasses.replace(built, core=core, switches=self.tanh_switches)
        if self.orifices:
            core = built.core.with_transition_flows(
                qt_a=coef["qt_a"], qt_b=coef["qt_b"],
                qt_9=coef["qt_9"] if self.area9 > 0 else None)
            built = dataclasses.replace(built, core=core)
        return built


def _coefficients(sig: dict, setup: _Setup) -> dict:
    """The equivalent coefficients of the sigmas (the planar strut's transition flows: a
    spatial cylinder's flows are half-scale, so its q_t,eq/2 = q_t/2 + 2 sqrt(2/pi) sigma)."""
    c = {}
    scale = 1.0 / setup.share
    if setup.orifices:
        c["qt_a"] = orifice_equivalent_flow(setup.qt_rest["qt_a"], scale * sig["flow_a"])
        c["qt_b"] = orifice_equivalent_flow(setup.qt_rest["qt_b"], scale * sig["flow_b"])
        c["qt_9"] = (orifice_equivalent_flow(setup.qt_rest["qt_9"], scale * sig["valve9_flow"])
                     if setup.area9 > 0 else 0.0)
    if setup.friction:
        c["friction_damping"] = friction_equivalent_damping(
            max(sig["strut_velocity"], 1e-12), **setup.fric)
    if setup.bristle:
        first, second = bristle_expectations(max(sig["strut_velocity"], 1e-12),
                                             coulomb=setup.fric["coulomb"],
                                             static=setup.fric["static"],
                                             stribeck_velocity=setup.fric["stribeck_velocity"])
        sigma0 = setup.sigma0 / setup.share  # sigma_0 / g is a cylinder's as the strut's
        c["bristle_relaxation"] = sigma0 * first
        c["bristle_beta"] = sigma0 * sig.get("velocity_bristle_ratio", 0.0) * second
    return c


def _rest_coefficients(setup: _Setup) -> dict:
    c = {}
    if setup.orifices:
        c.update(setup.qt_rest)
    if setup.bristle:  # at rest the bristle follows the strut: zdot = sdot
        c["bristle_relaxation"] = 0.0
        c["bristle_beta"] = 0.0
    elif setup.friction:
        c["friction_damping"] = setup.rest_damping()
    return c


def equivalent_linearisation(built, spec: RoadSpectrum, *, tol: float = 1e-4,
                             max_iterations: int = 100, relaxation: float = 1.0,
                             level: float = VALIDITY_LEVEL, per_decade: int = 3,
                             order: int = 5, start=None,
                             seal: str = "lugre") -> EquivalentLinearisation:
    """The equivalent linear model of a built set-up on a road, iterated to a fixed point.

    Parameters
    ----------
    built : Assembled
        The model (:func:`tractor_ride.model.build`) at the speed of the road's run.
    spec : RoadSpectrum
        The road's spectrum (as for the model: one strip, or two for the spatial model).
    tol : float
        Stop when no coefficient changes by more than ``tol`` relative in an iteration [-]:
        the model returned is the one whose coefficients its own response reproduces to
        ``tol``. With the default the metrics are within 4e-6 of the converged ones (case IV,
        class C, 2 m/s, valve 9 closed and open; 4-5 iterations); the finite differences of
        the linearisation set a floor near 1e-9.
    max_iterations : int
        Refuse (ModelError) beyond this many iterations.
    relaxation : float
        Under-relaxation ``x <- x + r (F(x) - x)`` in (0, 1]; halved automatically when an
        iteration's change grows.
    level : float
        Probability of a stop strike or a tyre lift-off above which ``valid`` is False [-].
    per_decade, order : int
        The frequency grid of the sigmas (:func:`~tractor_ride.spectral.frequency_grid`).
    start : dict or EquivalentLinearisation, optional
        Coefficients to start from (keys ``qt_a``, ``qt_b``, ``qt_9`` [m^3/s],
        ``bristle_relaxation`` [1/s] and ``bristle_beta`` [-], or ``friction_damping``
        [N s/m]), or a neighbouring set-up's result, whose fixed point and secant pairs start
        the iteration (a sweep's warm start; from rest again if it leads astray); default: the
        coefficients of the response of the model at rest.
    seal : {"lugre", "steady"}
        The seal friction's equivalent (:func:`tractor_ride.spectral.ride_spectrum`).

    Returns
    -------
    EquivalentLinearisation

    Raises
    ------
    ModelError
        If the iteration does not converge (its last change given), or for a set-up it does
        not treat (the spatial model's cross-connected circuits).

    Notes
    -----
    Iterated on the coefficients: ``x_0`` the rest values' sigmas' coefficients, then
    ``x_{k+1} = x_k + r (C(sigma(L(x_k))) - x_k)`` with L the linearisation and C the Gaussian
    formulas of the module notes; in the log of the coefficients (all positive), where the
    map is close to linear. The mean drift of the asymmetric gas springs and orifices
    (Gaussian response assumed zero-mean about rest) is left out.

    References
    ----------
    Roberts and Spanos, "Random Vibration and Statistical Linearization", Dover 2003,
    ch. 5-6 (the iteration for multi-degree-of-freedom systems).
    """
    if not (0 < relaxation <= 1):
        raise ParameterError(f"relaxation = {relaxation!r}: must be in (0, 1]")
    setup = _Setup(built, spec, seal)
    speed = built.speed
    rest = _rest_coefficients(setup)
    keys = sorted(k for k in rest if not (k == "qt_9" and setup.area9 <= 0))
    history = []
    change, it = 0.0, 0
    x = {}
    # a neighbour's fixed point and its secant pairs (a quasi-Newton start: over the
    # 10 164-point benchmark sweep 3.3 iterations a point against 4.0 without the pairs,
    # though on single points they can make the bristle's beta oscillate for a while)
    prior = None
    if isinstance(start, EquivalentLinearisation):
        if start.memory is not None and list(start.memory[0]) and start.memory[2] == keys:
            prior = start.memory[:2]
        start = start.coefficients
    warm = start is not None and all(
        isinstance(start.get(k), (int, float)) and math.isfinite(start[k])
        and (start[k] > 0 or k in _LINEAR_KEYS) for k in keys)
    lin = sig = memory = None
    if not (keys and warm):  # the model at rest: the answer without losses, or the start
        lin = setup.linearise(built)
        # without losses the model at rest is the answer: its spectrum on the Schur path
        sig = _sigmas(lin, setup, speed, per_decade, order, full=not keys, modal=bool(keys))
    if keys:
        x0 = {k: float(start[k]) for k in keys} if warm else _coefficients(sig, setup)
        try:
            x, lin, sig, it, change, history, pairs = _iterate(setup, keys, x0, tol,
                                                               max_iterations, relaxation,
                                                               per_decade, order,
                                                               prior if warm else None)
        except ModelError:
            if not warm:
                raise
            # a neighbour's start that led astray: once more from the model at rest
            lin = setup.linearise(built)
            sig = _sigmas(lin, setup, speed, per_decade, order, full=False)
            x, lin, sig, it, change, history, pairs = _iterate(setup, keys,
                                                               _coefficients(sig, setup), tol,
                                                               max_iterations, relaxation,
                                                               per_decade, order)
        memory = (pairs[0], pairs[1], keys)
    coef = _report(x, rest, setup)
    probs, gas, sigmas = _limits(sig, lin, setup)
    slide = 0.0
    if setup.friction and setup.built.switches.get("lugre", True):  # LuGre in the time domain
        c_o = (setup.a1 ** 2 * coef.get("orifice_a_damping", 0.0)
               + setup.a2 ** 2 * coef.get("orifice_b_damping", 0.0))
        c_f = coef.get("friction_damping") or friction_equivalent_damping(
            max(sigmas["strut_velocity"], 1e-12), **setup.fric)
        slide = presliding_index(sigmas["strut_deflection"], coulomb=setup.fric["coulomb"],
                                 bristle_stiffness=setup.p["strut.bristle_stiffness"],
                                 friction_damping=c_f, orifice_damping=c_o)
    # the steady-sliding law leaves the presliding out: flagged where it matters; the
    # bristle's own equivalent holds it, up to a larger index
    most = PRESLIDING_LEVEL_LUGRE if setup.bristle else PRESLIDING_LEVEL
    valid = all(v <= level for v in probs.values()) and slide <= most
    ratio = _friction_ratio(sig, setup)
    stops = max((v for k, v in probs.items() if k.endswith("_stop")), default=0.0)
    tyres = valid and ratio <= TYRE_FRICTION_LEVEL and stops <= TYRE_PROBABILITY_LEVEL
    return EquivalentLinearisation(lin, coef, sigmas, gas, probs, float(slide), valid,
                                   float(level), it, float(change), history,
                                   sig.get("_spectrum"), memory, float(ratio), bool(tyres))


def _friction_ratio(sig: dict, setup: _Setup) -> float:
    """The seal's Coulomb friction per cylinder over its front wheel's dynamic-load RMS, the
    largest over the wheels [-]."""
    if not setup.friction:
        return 0.0
    names = (["front_left_tyre_dynamic_load", "front_right_tyre_dynamic_load"]
             if setup.spatial else ["front_tyre_dynamic_load"])
    force = setup.share * setup.fric["coulomb"]
    loads = [sig["_tyres"].get(n, 0.0) for n in names]
    return max((force / x if x > 0 else math.inf) for x in loads)


_MEMORY = 4  # Anderson's memory (secant pairs)
_MAX_STEP = 1.0  # the largest change of a log-coefficient in one iteration


def _iterate(setup: _Setup, keys, x0: dict, tol, max_iterations, relaxation, per_decade, order,
             prior=None):
    """The fixed point of ``x = C(sigma(L(x)))`` in ``y = ln x``: Anderson acceleration
    (Walker and Ni, SIAM J. Numer. Anal. 49(4), 2011) of the relaxed map ``y + r (G(y) - y)``
    with the last :data:`_MEMORY` secant pairs (``prior``: a neighbouring fixed point's, a
    quasi-Newton start), restarted when a step does not reduce the residual. Returns the
    coefficients, the linear model, the sigmas, the iterations, the last change, the history
    and the secant pairs."""
    speed = setup.built.speed

    def evaluate(y):
        x = back(y)
        lin = setup.linearise(setup.model_with(x), x)
        sig = _sigmas(lin, setup, speed, per_decade, order, full=False)
        new = _coefficients(sig, setup)
        if not all(math.isfinite(new[k]) and (new[k] > 0 or k in _LINEAR_KEYS) for k in keys):
            raise ModelError(f"equivalent linearisation: the model with the coefficients "
                             f"{x} has no finite response on this road (an unstable or "
                             f"undamped mode); use method='rest' or the time domain")
        return fwd(new), lin, sig

    def fwd(c):
        return np.array([c[k] if k in _LINEAR_KEYS else math.log(c[k]) for k in keys])

    def back(y):
        return {k: (v if k in _LINEAR_KEYS else math.exp(v)) for k, v in zip(keys, y)}

    y = fwd(x0)
    dys, dfs = ([], []) if prior is None else (list(prior[0]), list(prior[1]))
    history = []
    best = math.inf
    change = math.inf
    last = None
    norms: list[float] = []
    for it in range(1, max_iterations + 1):
        g, lin, sig = evaluate(y)
        res = g - y
        history.append(back(y))
        if last is not None:
            dys.append(y - last[0])
            dfs.append(res - last[1])
            dys, dfs = dys[-_MEMORY:], dfs[-_MEMORY:]
        change = float(np.max([abs(r) if k in _LINEAR_KEYS else abs(math.expm1(r))
                               for k, r in zip(keys, res)]))
        if change < tol:  # the model at y: its coefficients reproduce themselves to tol;
            # its every output's spectrum from the step's own modal form and grid
            finish_spectrum(sig, setup.spec)
            return history[-1], lin, sig, it, change, history, (dys, dfs)
        norm = float(np.linalg.norm(res))
        norms.append(norm)
        damp = 1.0
        if norm > 2.0 * best:  # the extrapolation went astray: restart it from here
            dys, dfs = [], []
        elif len(norms) >= 3 and norm > 0.5 * norms[-3]:
            # stalled (less than halved over two steps: the secant pairs, a neighbour's or
            # their own, make a coefficient oscillate): restart from here with a halved step
            dys, dfs = [], []
            damp = 0.5
            norms = [norm]
        best = min(best, norm)
        last = (y.copy(), res.copy())
        step = damp * relaxation * res
        if dfs:
            df, dy = np.array(dfs).T, np.array(dys).T
            gamma, *_ = np.linalg.lstsq(df, res, rcond=None)
            step = relaxation * res - (dy + relaxation * df) @ gamma
        largest = float(np.max(np.abs(step)))
        if not math.isfinite(largest):
            step, dys, dfs = relaxation * res, [], []
            largest = float(np.max(np.abs(step)))
        if largest > _MAX_STEP:  # at most a factor e^MAX_STEP per coefficient and iteration
            step *= _MAX_STEP / largest
        y = y + step
    raise ModelError(f"equivalent linearisation: no fixed point within max_iterations = "
                     f"{max_iterations} (last relative change {change:.3g}, tol = {tol:g}); "
                     f"raise max_iterations, lower relaxation, or use method='rest' or the "
                     f"time domain")


def _report(x: dict, rest: dict, setup: _Setup) -> dict:
    out = {}
    names = {"qt_a": "orifice_a_damping", "qt_b": "orifice_b_damping", "qt_9": "valve9_damping"}
    for k in ("qt_a", "qt_b", "qt_9"):
        if k in x and not (k == "qt_9" and setup.area9 <= 0):
            out[k] = x[k]
            out[f"{k}_rest"] = rest[k]
            out[names[k]] = setup.r[k] * x[k]
            out[f"{names[k]}_rest"] = setup.r[k] * rest[k]
    if "friction_damping" in x:
        visc = setup.fric["viscous"] if setup.viscous_odd else 0.0
        out["friction_damping"] = x["friction_damping"]
        out["friction_damping_rest"] = rest["friction_damping"]
        out["friction_regularisation"] = setup.fric["static"] / (x["friction_damping"] - visc)
        out["friction_regularisation_rest"] = setup.p["strut.friction_regularisation"]
    if "bristle_relaxation" in x:
        out["bristle_relaxation"] = x["bristle_relaxation"]
        out["bristle_beta"] = x["bristle_beta"]
        out["bristle_relaxation_rest"] = rest["bristle_relaxation"]
        out["bristle_beta_rest"] = rest["bristle_beta"]
    return out


def _limits(sig, lin: LinearModel, setup: _Setup):
    """The probabilities of the stops and lift-offs, the gas-spring ratio, the sigmas."""
    probs = {}
    sigmas = {}
    gas = 1.0
    eq = setup.eq
    for c, s in sig["_tyres"].items():
        load = eq.get(c.replace("_dynamic_load", "_load"))
        if load is None or (setup.spatial and c in ("front_tyre_dynamic_load",
                                                    "rear_tyre_dynamic_load")):
            continue  # the spatial model's axle sums: their wheels are judged one by one
        probs[c.replace("_dynamic_load", "_lift_off")] = (_normal_tail(load / s) if s > 0
                                                            else 0.0)
    if setup.strut:
        sigmas = {k: v for k, v in sig.items() if not k.startswith("_")}
        p = setup.p
        s0 = eq.get("strut_deflection", 0.0)
        sc, se = p["strut.compression_travel"], p["strut.extension_travel"]
        for side, ss in zip(setup.sides, sig["_sides"]):
            s = ss["strut_deflection"]
            probs[f"{side}bump_stop"] = _normal_tail((sc - s0) / s) if s > 0 else 0.0
            probs[f"{side}rebound_stop"] = _normal_tail((se + s0) / s) if s > 0 else 0.0
        n = p["strut.polytropic_exponent"]
        va, vb = eq["accumulator_a_volume"], eq["accumulator_b_volume"]
        pa, pb = eq["accumulator_a_pressure"], eq["accumulator_b_pressure"]
        sh = setup.share
        if setup.area9 > 0:  # quasi-static: one gas at one pressure, the rod-area volume
            gas = gas_stiffness_ratio(sig["strut_deflection"], areas=[sh * (setup.a1 - setup.a2)],
                                      pressures=[pa], volumes=[sh * (va + vb)], exponent=n)
        else:
            gas = gas_stiffness_ratio(sig["strut_deflection"], areas=[sh * setup.a1, -sh * setup.a2],
                                      pressures=[pa, pb], volumes=[sh * va, sh * vb], exponent=n)
    return probs, float(gas), sigmas
