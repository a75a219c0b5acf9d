//! Integrators and their contract.
//!
//! Contract (after scipy's `integrate._ivp`): a solver advances `y' = f(t, y)` from `t0` to
//! `t_end` and calls `output(t, y, yp)` at every requested output time, in increasing order,
//! with the state `y` interpolated by the method's own dense output and `yp` the time
//! derivative of that interpolant (at `t0`, and for the Hermite outputs of Dopri5 and Rk4 at
//! every step end, exactly f(t, y)) for the components of [`OdeSystem::output_derivative`]
//! (default all; the adaptive methods leave the others 0). The adaptive methods keep the local
//! error estimate `err_i` of every accepted step within `atol_i + rtol * max(|y_i|, |y_new,i|)`
//! in the RMS norm. A step size below `h_min` (step underflow), a non-finite state or
//! derivative, a failing physical check or exhausting `max_steps` stops the integration with a
//! [`SolveError`] naming the time and the quantity; NaN is never returned.
//!
//! The IMEX method ([`Method::Ark4`]) integrates the components a system declares in
//! [`OdeSystem::implicit_components`] implicitly and the others explicitly; the system solves
//! its own implicit stage equations ([`OdeSystem::implicit_stage`]) to a precision far below
//! any tolerance, so that the solver never iterates.

pub mod ark4;
pub mod dopri5;
pub mod events;
pub mod rk4;

use events::Switching;

/// An ODE system y' = f(t, y).
pub trait OdeSystem {
    fn dim(&self) -> usize;
    /// Evaluate f(t, y) into dy.
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), SolveError>;
    /// Physical checks of an accepted state (default: none).
    fn check(&self, _t: f64, _y: &[f64]) -> Result<(), SolveError> {
        Ok(())
    }
    /// The components whose time derivative the outputs need (`yp` of the output callback);
    /// default all. The others are left 0, which saves their share of the dense output's
    /// derivative at every output.
    fn output_derivative(&self) -> std::ops::Range<usize> {
        0..self.dim()
    }
    /// Name of state component i, for error messages.
    fn state_name(&self, i: usize) -> String {
        format!("y[{i}]")
    }
    /// The components an IMEX method treats implicitly (default: none, every component is
    /// explicit).
    fn implicit_components(&self) -> Vec<usize> {
        Vec::new()
    }
    /// A stage of an IMEX method. On entry the explicit components of `y` hold their stage
    /// values, the implicit components `I` hold the known part `c`, and `dy` holds a predictor
    /// of the derivative (the previous stage's) that the system may use to start its solve; on
    /// exit `y_I` solves `y_I = c + g f_I(t, y)` and `dy = f(t, y)` at the solved `y`. The
    /// default (no implicit components) only evaluates `dy = f(t, y)`.
    fn implicit_stage(&self, t: f64, g: f64, y: &mut [f64], dy: &mut [f64]) -> Result<(), SolveError> {
        let _ = g;
        self.rhs(t, y, dy)
    }
    /// Number of switching functions of a piecewise-smooth system (default 0: smooth). The
    /// adaptive methods locate their sign changes and hold the regime over each step
    /// ([`events`]); the fixed-step method ignores them.
    fn n_switches(&self) -> usize {
        0
    }
    /// The switching functions at (t, y) into `g` (continuous in y; their signs are the
    /// regime).
    fn switches(&self, _t: f64, _y: &[f64], _g: &mut [f64]) -> Result<(), SolveError> {
        Ok(())
    }
    /// Evaluate f in the regime `regime` (bit i set: g_i > 0) until told otherwise, whatever
    /// the signs of g at the state evaluated (the smooth continuation of each regime).
    fn hold(&self, _regime: u32) {}
    /// Evaluate f in the regime of each state evaluated, until the next [`OdeSystem::hold`]
    /// (a step across switches that chatter).
    fn release(&self) {}
    /// The part of a regime that selects f: two regimes with the same value evaluate the same
    /// f (default: the regime itself). A switch that leaves it unchanged is made without being
    /// located.
    fn effective(&self, regime: u32) -> u32 {
        regime
    }
}

#[derive(Clone, Debug)]
pub struct SolveError {
    pub message: String,
    pub time: f64,
    pub quantity: String,
}

impl std::fmt::Display for SolveError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} (t = {:.6} s, {})", self.message, self.time, self.quantity)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Method {
    /// Dormand-Prince 5(4) with PI step control and 4th-order dense output.
    Dopri5,
    /// Classical 4th-order Runge-Kutta with fixed step and cubic Hermite output.
    Rk4,
    /// Kennedy & Carpenter ARK4(3)6L[2]SA additive (IMEX) Runge-Kutta: explicit on the
    /// non-stiff components, L-stable ESDIRK on the stiff ones; 3rd-order dense output.
    Ark4,
    /// Chosen by the caller for the system (the runs of `simulate` pick Ark4 for a model with a
    /// stiff valve-9 transfer, Dopri5 otherwise); [`integrate`] refuses it unresolved.
    Auto,
}

impl Method {
    pub fn name(&self) -> &'static str {
        match self {
            Method::Dopri5 => "dopri5",
            Method::Rk4 => "rk4",
            Method::Ark4 => "ark4",
            Method::Auto => "auto",
        }
    }
}

#[derive(Clone, Debug)]
pub struct Options {
    pub method: Method,
    pub rtol: f64,
    /// Absolute tolerance per component.
    pub atol: Vec<f64>,
    /// Factor on the whole tolerance of each component, `f_i (atol_i + rtol |y_i|)` (empty:
    /// 1 for every component): a component whose local error the system damps faster than
    /// the others can carry a larger one (docs/model.md section 8, the axle rate).
    pub tol_factor: Vec<f64>,
    /// Initial step (adaptive) or the fixed step (Rk4); <= 0 = automatic.
    pub h0: f64,
    pub h_max: f64,
    pub h_min: f64,
    pub max_steps: usize,
}

#[derive(Clone, Copy, Debug, Default)]
pub struct Stats {
    pub n_rhs: usize,
    pub n_steps: usize,
    pub n_accepted: usize,
    pub n_rejected: usize,
    pub h_smallest: f64,
    pub h_largest: f64,
    /// Changes of the force laws made at located switches ([`events`]; each law of
    /// [`OdeSystem::effective`] that changed counts once; sign changes that change no law do
    /// not count).
    pub n_switches: usize,
    /// The step the adaptive method would take next [s] (the first step of an integration that
    /// continues from the end; 0 for the fixed-step method).
    pub h_next: f64,
}

pub(crate) fn check_finite<S: OdeSystem>(sys: &S, t: f64, v: &[f64], what: &str) -> Result<(), SolveError> {
    // x * 0 is +-0 for a finite x and NaN otherwise: one sum tells whether all are finite
    if v.iter().fold(0.0, |a, x| a + x * 0.0) == 0.0 {
        return Ok(());
    }
    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
        return Err(SolveError {
            message: format!("non-finite {what} {}", v[i]),
            time: t,
            quantity: sys.state_name(i),
        });
    }
    Ok(())
}

/// Tolerance of component i for a state of size `y`: f_i (atol_i + rtol |y|)
/// ([`Options::tol_factor`]).
#[inline(always)]
pub(crate) fn tolerance(opts: &Options, i: usize, y: f64) -> f64 {
    let sc = opts.atol[i] + opts.rtol * y;
    match opts.tol_factor.get(i) {
        Some(f) => f * sc,
        None => sc,
    }
}

/// Error norm of a step: RMS of err_i / (f_i (atol_i + rtol max(|y0_i|, |y1_i|))).
pub(crate) fn err_norm(err: &[f64], y0: &[f64], y1: &[f64], opts: &Options) -> f64 {
    let mut s = 0.0;
    for i in 0..err.len() {
        let sc = tolerance(opts, i, y0[i].abs().max(y1[i].abs()));
        let e = err[i] / sc;
        s += e * e;
    }
    (s / err.len() as f64).sqrt()
}

/// Initial step size for a method whose error estimate is of order `order` (the local error
/// of the embedded solution is O(h^order)) (Hairer, Norsett & Wanner, II.4).
pub(crate) fn initial_step<S: OdeSystem>(sys: &S, t0: f64, y0: &[f64], f0: &[f64], opts: &Options, order: i32, stats: &mut Stats) -> Result<f64, SolveError> {
    let n = y0.len();
    let sc: Vec<f64> = (0..n).map(|i| tolerance(opts, i, y0[i].abs())).collect();
    let d0 = (y0.iter().zip(&sc).map(|(y, s)| (y / s).powi(2)).sum::<f64>() / n as f64).sqrt();
    let d1 = (f0.iter().zip(&sc).map(|(f, s)| (f / s).powi(2)).sum::<f64>() / n as f64).sqrt();
    let mut h0 = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 };
    h0 = h0.min(opts.h_max);
    let y1: Vec<f64> = (0..n).map(|i| y0[i] + h0 * f0[i]).collect();
    let mut f1 = vec![0.0; n];
    sys.rhs(t0 + h0, &y1, &mut f1)?;
    stats.n_rhs += 1;
    let d2 = ((0..n).map(|i| ((f1[i] - f0[i]) / sc[i]).powi(2)).sum::<f64>() / n as f64).sqrt() / h0;
    let h1 = if d1.max(d2) <= 1e-15 { (h0 * 1e-3).max(1e-6) } else { (0.01 / d1.max(d2)).powf(1.0 / order as f64) };
    Ok((100.0 * h0).min(h1).min(opts.h_max))
}

/// PI step-size control with the Lund stabilisation beta = 0.08 (Hairer, Norsett & Wanner I,
/// section IV.2 and the DOPRI5 code: safety 0.9, step ratio within [0.2, 10]), for an error
/// estimate of local order `order` (5 for Dopri5, 4 for Ark4). beta = 0.08 is the value Hairer
/// recommends for more stability than 0.04; on the tractor model it halves the rejected steps
/// of Dopri5 (benchmarks/simulate.py).
pub(crate) struct PiController {
    beta: f64,
    expo1: f64,
    facold: f64,
    last_rejected: bool,
}

impl PiController {
    pub(crate) fn new(order: f64) -> Self {
        let beta = 0.08;
        PiController { beta, expo1: 1.0 / order - 0.75 * beta, facold: 1e-4, last_rejected: false }
    }

    /// The step after an accepted step of size `h` with error norm `e` <= 1, at most `h_max`
    /// (and not larger than `h` right after a rejection).
    pub(crate) fn accept(&mut self, e: f64, h: f64, h_max: f64) -> f64 {
        let fac = (e.powf(self.expo1) / self.facold.powf(self.beta) / 0.9).clamp(1.0 / 10.0, 1.0 / 0.2);
        self.facold = e.max(1e-4);
        let hnew = h / fac;
        let hn = if self.last_rejected { hnew.min(h) } else { hnew };
        self.last_rejected = false;
        hn.min(h_max)
    }

    /// The step to retry with after a rejected step of size `h` with error norm `e` > 1.
    pub(crate) fn reject(&mut self, e: f64, h: f64) -> f64 {
        self.last_rejected = true;
        h / (e.powf(self.expo1) / 0.9).min(1.0 / 0.2)
    }
}

/// Start of an integration from (t0, y0): checks the initial state, holds the regime of the
/// switching functions there (when the system has any and `locate`), evaluates f(t0, y0) into `f0` and
/// checks it, and delivers the outputs requested at or before t0. Returns the index of the next
/// output time and the switching state.
pub(crate) fn begin_integration<S: OdeSystem, F: FnMut(f64, &[f64], &[f64]) -> Result<(), SolveError>>(
    sys: &S,
    t0: f64,
    y0: &[f64],
    f0: &mut [f64],
    t_out: &[f64],
    stats: &mut Stats,
    output: &mut F,
    locate: bool,
) -> Result<(usize, Switching), SolveError> {
    check_finite(sys, t0, y0, "initial state")?;
    let sw = Switching::start(sys, t0, y0, locate)?;
    sys.rhs(t0, y0, f0)?;
    stats.n_rhs += 1;
    check_finite(sys, t0, f0, "derivative")?;
    let mut next_out = 0usize;
    while next_out < t_out.len() && t_out[next_out] <= t0 {
        output(t0, y0, f0)?;
        next_out += 1;
    }
    Ok((next_out, sw))
}

/// Start of an adaptive step from `t` with the proposed step `h`: enforces the work budget,
/// shortens `h` to land on `t_end` (returns whether this is the last step; with `exact` a
/// step within 1 % of `t_end` is not stretched to it: a step cut to reach a switch) and fails
/// on step underflow, naming the component with the largest error of the last attempt.
#[allow(clippy::too_many_arguments)]
pub(crate) fn begin_step<S: OdeSystem>(sys: &S, t: f64, t_end: f64, h: &mut f64, exact: bool, opts: &Options, stats: &mut Stats, err: &[f64], y: &[f64], y1: &[f64]) -> Result<bool, SolveError> {
    if stats.n_steps >= opts.max_steps {
        return Err(SolveError { message: format!("work budget of {} steps exhausted", opts.max_steps), time: t, quantity: "steps".into() });
    }
    let mut last = false;
    if t + if exact { 1.0 } else { 1.01 } * *h >= t_end {
        *h = t_end - t;
        last = true;
    }
    if *h < opts.h_min * t.abs().max(1.0) {
        return Err(SolveError { message: format!("step size {:.3e} s underflow", *h), time: t, quantity: worst_component(sys, err, y, y1, opts) });
    }
    stats.n_steps += 1;
    Ok(last)
}

impl Stats {
    /// Count an accepted step of size `h`.
    pub(crate) fn accepted(&mut self, h: f64) {
        self.n_accepted += 1;
        self.h_smallest = self.h_smallest.min(h);
        self.h_largest = self.h_largest.max(h);
    }
}

/// Name of the component with the largest normalised error (for step-underflow messages).
pub(crate) fn worst_component<S: OdeSystem>(sys: &S, err: &[f64], y0: &[f64], y1: &[f64], opts: &Options) -> String {
    let mut worst = 0usize;
    let mut wv = -1.0;
    for i in 0..err.len() {
        let sc = tolerance(opts, i, y0[i].abs().max(y1[i].abs()));
        let v = (err[i] / sc).abs();
        if v > wv {
            wv = v;
            worst = i;
        }
    }
    sys.state_name(worst)
}

/// Integrate with the chosen method; `output` is called at each time of `t_out` (sorted, within
/// [t0, t_end]).
pub fn integrate<S: OdeSystem, F: FnMut(f64, &[f64], &[f64]) -> Result<(), SolveError>>(
    sys: &S,
    t0: f64,
    y0: &[f64],
    t_end: f64,
    t_out: &[f64],
    opts: &Options,
    output: F,
) -> Result<Stats, SolveError> {
    match opts.method {
        Method::Dopri5 => dopri5::integrate(sys, t0, y0, t_end, t_out, opts, output),
        Method::Rk4 => rk4::integrate(sys, t0, y0, t_end, t_out, opts, output),
        Method::Ark4 => ark4::integrate(sys, t0, y0, t_end, t_out, opts, output),
        Method::Auto => Err(SolveError { message: "method 'auto' must be resolved before integrating".into(), time: t0, quantity: "method".into() }),
    }
}

#[cfg(test)]
mod tests;
