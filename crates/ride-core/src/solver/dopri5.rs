//! Dormand-Prince 5(4) embedded Runge-Kutta pair (Dormand & Prince 1980) with the PI step-size
//! controller and the 4th-order continuous extension described by Hairer, Norsett & Wanner,
//! "Solving Ordinary Differential Equations I", 2nd ed., section II.5-II.6. The extension
//! interpolates y and f = y' at both ends of a step (Hermite); the outputs' derivative is its
//! time derivative.
//!
//! [`integrate`] runs one integration from start to end. [`Dopri5`] is the same method as an
//! integrator that lives on across the pieces of a run (a controlled run: one piece per control
//! period, `simulate::run_pieces`): it keeps its step-size controller (the proposed step and
//! the PI controller's memory) from one piece to the next, plans the steps of a piece so that
//! they land on its end without a sliver, and, where the right-hand side of the next piece is
//! the previous one's, goes on with the derivative it has at the end (first same as last)
//! instead of restarting.

use super::events::{Switching, Verdict};
use super::{begin_integration, begin_step, check_finite, err_norm, initial_step, OdeSystem, Options, PiController, SolveError, Stats};

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// A step that lands on the end of a piece ([`Dopri5::run_to`] with `land`) takes the whole
/// rest at once where the error of the last accepted step, scaled by the local order
/// (e (rest / h)^5), predicts at most this error norm: the controller's own proposal aims
/// lower (its safety factor and its memory), and a control period near the step size the
/// accuracy allows would otherwise take two steps. Measured on the skyhook at 200 Hz of
/// benchmarks/control.py (steps, rejected, evaluations): 0.2: 14 210, 518, 96 021; 0.4:
/// 13 526, 564, 91 917; 0.6: 13 320, 663, 90 681; 0.7: 13 308, 734, 90 609; 1.0: 13 363, 985,
/// 90 939; without the rule (the rest in the fewest steps no longer than the proposal): 24 296,
/// 384, 156 539.
pub const LAND_ERROR: f64 = 0.6;

/// One integration from (t0, y0) to `t_end` (the run in one piece). [`Dopri5`] takes the same
/// steps (`tests.rs`: the same numbers, bit for bit); this loop is kept apart from it, over
/// vectors of its own, because the compiler keeps its component loops tighter than over an
/// integrator's arrays (3.5 % fewer instructions on the 50-s run: the run in one piece is every
/// uncontrolled run's).
pub fn integrate<S: OdeSystem, F: FnMut(f64, &[f64], &[f64]) -> Result<(), SolveError>>(
    sys: &S,
    t0: f64,
    y0: &[f64],
    t_end: f64,
    t_out: &[f64],
    opts: &Options,
    mut output: F,
) -> Result<Stats, SolveError> {
    let n = sys.dim();
    let mut stats = Stats { h_smallest: f64::INFINITY, ..Default::default() };
    let mut t = t0;
    let mut y = y0.to_vec();
    let mut k1 = vec![0.0; n];
    let (mut k2, mut k3, mut k4, mut k5, mut k6, mut k7) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut yt = vec![0.0; n];
    let mut y1 = vec![0.0; n];
    let mut err = vec![0.0; n];
    let mut rc = vec![0.0; 5 * n];
    let mut yi = vec![0.0; n];
    let mut ypi = vec![0.0; n];
    let dyn_range = sys.output_derivative();
    let (mut next_out, mut sw) = begin_integration(sys, t0, &y, &mut k1, t_out, &mut stats, &mut output, true)?;
    let mut h = if opts.h0 > 0.0 { opts.h0.min(opts.h_max) } else { initial_step(sys, t, &y, &k1, opts, 5, &mut stats)? };
    let mut control = PiController::new(5.0);
    while t < t_end {
        let last = begin_step(sys, t, t_end, &mut h, sw.cut_pending(), opts, &mut stats, &err, &y, &y1)?;
        for i in 0..n { yt[i] = y[i] + h * A21 * k1[i]; }
        sys.rhs(t + C2 * h, &yt, &mut k2)?;
        for i in 0..n { yt[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]); }
        sys.rhs(t + C3 * h, &yt, &mut k3)?;
        for i in 0..n { yt[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]); }
        sys.rhs(t + C4 * h, &yt, &mut k4)?;
        for i in 0..n { yt[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]); }
        sys.rhs(t + C5 * h, &yt, &mut k5)?;
        for i in 0..n { yt[i] = y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]); }
        sys.rhs(t + h, &yt, &mut k6)?;
        for i in 0..n { y1[i] = y[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]); }
        sys.rhs(t + h, &y1, &mut k7)?;
        stats.n_rhs += 6;
        for i in 0..n {
            err[i] = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
        }
        let mut e = err_norm(&err, &y, &y1, opts);
        if !e.is_finite() {
            e = 1e10;
        }
        if e <= 1.0 {
            check_finite(sys, t + h, &y1, "state")?;
            check_finite(sys, t + h, &k7, "derivative")?;
            dense_coefficients(&mut rc, h, &y, &y1, [&k1, &k3, &k4, &k5, &k6, &k7]);
            let verdict = if sw.active() {
                sw.check(sys, t, h, &y1, |th, out| {
                    let th1 = 1.0 - th;
                    for i in 0..n {
                        out[i] = rc[i] + th * (rc[n + i] + th1 * (rc[2 * n + i] + th * (rc[3 * n + i] + th1 * rc[4 * n + i])));
                    }
                }, &mut stats)?
            } else {
                Verdict::Keep
            };
            if let Some(h_retry) = verdict.retry(sys, t, &y, &mut k1, h, &mut stats)? {
                h = h_retry;
                continue;
            }
            sys.check(t + h, &y1)?;
            stats.accepted(h);
            let t_new = if last { t_end } else { t + h };
            while next_out < t_out.len() && t_out[next_out] <= t_new {
                let to = t_out[next_out];
                dense_output(&rc, n, (to - t) / h, 1.0 / h, dyn_range.clone(), &mut yi, &mut ypi);
                output(to, &yi, &ypi)?;
                next_out += 1;
            }
            let (switched, h_next) = sw.advance(sys, &mut stats, control.accept(e, h, opts.h_max), opts.h_max);
            if switched {
                // restart in the new regime
                sys.rhs(t_new, &y1, &mut k7)?;
                stats.n_rhs += 1;
                check_finite(sys, t_new, &k7, "derivative")?;
            }
            std::mem::swap(&mut k1, &mut k7);
            std::mem::swap(&mut y, &mut y1);
            t = t_new;
            h = h_next;
        } else {
            stats.n_rejected += 1;
            h = control.reject(e, h);
        }
    }
    stats.h_next = h;
    Ok(stats)
}

/// The Dormand-Prince integrator with its state between steps: the time, the state and its
/// derivative there (the first stage of the next step), the step the controller proposes next,
/// the PI controller's memory, the switching state, and the work arrays.
pub struct Dopri5 {
    t: f64,
    y: Vec<f64>,
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    k5: Vec<f64>,
    k6: Vec<f64>,
    k7: Vec<f64>,
    yt: Vec<f64>,
    y1: Vec<f64>,
    err: Vec<f64>,
    rc: Vec<f64>,
    yi: Vec<f64>,
    ypi: Vec<f64>,
    control: PiController,
    /// The step to try next [s] (before it is cut to land on an end).
    h: f64,
    sw: Switching,
    /// The last accepted step [s] and its error norm (the landing's prediction, [`LAND_ERROR`]).
    last_err: (f64, f64),
}

impl Dopri5 {
    /// Begin at (t0, y0) ([`begin_integration`]: the initial state and f checked, the regime
    /// held, the outputs of `t_out` at or before t0 delivered), the first step `opts.h0` or the
    /// initial-step estimate. Returns the integrator and the index of the next output.
    pub fn begin<S: OdeSystem, F: FnMut(f64, &[f64], &[f64]) -> Result<(), SolveError>>(sys: &S, t0: f64, y0: &[f64], t_out: &[f64], opts: &Options, stats: &mut Stats, output: &mut F) -> Result<(Dopri5, usize), SolveError> {
        let n = sys.dim();
        let y = y0.to_vec();
        let mut k1 = vec![0.0; n];
        let (next_out, sw) = begin_integration(sys, t0, &y, &mut k1, t_out, stats, output, true)?;
        let h = if opts.h0 > 0.0 { opts.h0.min(opts.h_max) } else { initial_step(sys, t0, &y, &k1, opts, 5, stats)? };
        let z = || vec![0.0; n];
        let d = Dopri5 { t: t0, y, k1, k2: z(), k3: z(), k4: z(), k5: z(), k6: z(), k7: z(), yt: z(), y1: z(), err: z(), rc: vec![0.0; 5 * n], yi: z(), ypi: z(), control: PiController::new(5.0), h, sw, last_err: (0.0, 0.0) };
        Ok((d, next_out))
    }

    /// The time reached [s].
    pub fn t(&self) -> f64 {
        self.t
    }

    /// The state reached.
    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// The step the controller proposes next [s].
    pub fn h_next(&self) -> f64 {
        self.h
    }

    /// Go on from the time reached with the system `sys` (the next piece of a run), keeping the
    /// step size controller's state. `restart` (the right-hand side changed at this instant, or
    /// the state was set anew to `y`): the state checked, the switching functions evaluated
    /// and their regime held, f evaluated there. Otherwise the right-hand side is the one the
    /// last step was taken in, so f at the end of that step is f here (first same as last),
    /// and the regime held is held on `sys` again (a new system object of the same equations).
    /// Then the outputs of `t_out` at or before the time reached are delivered; returns the
    /// index of the next output.
    #[allow(clippy::too_many_arguments)]
    pub fn resume<S: OdeSystem, F: FnMut(f64, &[f64], &[f64]) -> Result<(), SolveError>>(&mut self, sys: &S, y: Option<&[f64]>, restart: bool, t_out: &[f64], stats: &mut Stats, output: &mut F) -> Result<usize, SolveError> {
        let t = self.t;
        if let Some(y) = y {
            self.y.copy_from_slice(y);
        }
        if restart || y.is_some() {
            check_finite(sys, t, &self.y, "initial state")?;
            self.sw.reset(sys, t, &self.y)?;
            sys.rhs(t, &self.y, &mut self.k1)?;
            stats.n_rhs += 1;
            check_finite(sys, t, &self.k1, "derivative")?;
        } else {
            self.sw.rehold(sys);
        }
        let mut next_out = 0usize;
        while next_out < t_out.len() && t_out[next_out] <= t {
            output(t, &self.y, &self.k1)?;
            next_out += 1;
        }
        Ok(next_out)
    }

    /// Integrate from the time reached to `t_end`, delivering the outputs `t_out[next_out..]`
    /// (sorted, within the interval). With `land`, the steps are planned to land on `t_end`:
    /// the rest is taken in one step where the proposed step reaches it (within 1 %) or the
    /// last accepted step's error predicts that it passes ([`LAND_ERROR`]; not right after a
    /// rejected try), else it is divided into the fewest equal steps no longer than the
    /// proposed one (no sliver of a step before the end); the step proposed after the last is
    /// at least the one that was proposed before it was cut to land (a short last step's
    /// error says little about the next piece).
    #[allow(clippy::too_many_arguments)]
    pub fn run_to<S: OdeSystem, F: FnMut(f64, &[f64], &[f64]) -> Result<(), SolveError>>(&mut self, sys: &S, t_end: f64, t_out: &[f64], next_out: usize, opts: &Options, land: bool, stats: &mut Stats, output: &mut F) -> Result<(), SolveError> {
        let mut st = Steps { t: self.t, h: self.h, last_err: self.last_err };
        let r = {
            let Dopri5 { y, k1, k2, k3, k4, k5, k6, k7, yt, y1, err, rc, yi, ypi, control, sw, .. } = &mut *self;
            let w = Work { y, y1, k1, k7, k2, k3, k4, k5, k6, yt, err, rc, yi, ypi };
            steps(sys, t_end, t_out, next_out, opts, land, stats, output, control, sw, w, &mut st)
        };
        (self.t, self.h, self.last_err) = (st.t, st.h, st.last_err);
        r
    }
}

/// The scalars of [`steps`]: the time, the next step, the last accepted step and its error
/// norm.
struct Steps {
    t: f64,
    h: f64,
    last_err: (f64, f64),
}

/// The work arrays of [`steps`], each of the state's length (`rc` five times that).
struct Work<'a> {
    y: &'a mut [f64],
    y1: &'a mut [f64],
    k1: &'a mut [f64],
    k7: &'a mut [f64],
    k2: &'a mut [f64],
    k3: &'a mut [f64],
    k4: &'a mut [f64],
    k5: &'a mut [f64],
    k6: &'a mut [f64],
    yt: &'a mut [f64],
    err: &'a mut [f64],
    rc: &'a mut [f64],
    yi: &'a mut [f64],
    ypi: &'a mut [f64],
}

/// The steps of [`Dopri5::run_to`] on the integrator's work arrays, each of the state's length
/// (`rc` five times that). An accepted step copies its end into the state and its derivative
/// (swapping the arrays, as one integration of its own does with its vectors, left the
/// compiler unable to tell the arrays apart: the component loops lost their vectorisation,
/// 6 % more instructions on a run).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn steps<S: OdeSystem, F: FnMut(f64, &[f64], &[f64]) -> Result<(), SolveError>>(sys: &S, t_end: f64, t_out: &[f64], next_out: usize, opts: &Options, land: bool, stats: &mut Stats, output: &mut F, control: &mut PiController, sw: &mut Switching, w: Work, st: &mut Steps) -> Result<(), SolveError> {
    let n = w.y.len();
    let Work { y, y1, k1, k7, k2, k3, k4, k5, k6, yt, err, rc, yi, ypi } = w;
    steps_on(sys, t_end, t_out, next_out, opts, land, stats, output, control, sw, st, &mut y[..n], &mut y1[..n], &mut k1[..n], &mut k7[..n], &mut k2[..n], &mut k3[..n], &mut k4[..n], &mut k5[..n], &mut k6[..n], &mut yt[..n], &mut err[..n], &mut rc[..5 * n], &mut yi[..n], &mut ypi[..n])
}

/// The five coefficient rows of the continuous extension of an accepted step of `h` [s] from
/// `y` to `y1` into `rc` (5 n): y, y1 - y, h k1 - (y1 - y), the rest of the cubic Hermite part
/// and the fifth-order correction from the stages `k` = [k1, k3, k4, k5, k6, k7] (Hairer,
/// Norsett and Wanner, vol. I, II.6). Inlined into both step loops, as [`dense_output`].
#[inline(always)]
fn dense_coefficients(rc: &mut [f64], h: f64, y: &[f64], y1: &[f64], k: [&[f64]; 6]) {
    let n = y.len();
    let [k1, k3, k4, k5, k6, k7] = k;
    let (rc0, rest) = rc.split_at_mut(n);
    let (rc1, rest) = rest.split_at_mut(n);
    let (rc2, rest) = rest.split_at_mut(n);
    let (rc3, rc4) = rest.split_at_mut(n);
    for i in 0..n {
        let ydiff = y1[i] - y[i];
        let bspl = h * k1[i] - ydiff;
        rc0[i] = y[i];
        rc1[i] = ydiff;
        rc2[i] = bspl;
        rc3[i] = ydiff - h * k7[i] - bspl;
        rc4[i] = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
    }
}

/// The continuous extension at `th` (0-1 of the step) into `yi`, and its derivative on the
/// states `dyn_range` into `ypi` (`inv_h` = 1/h): `u = r0 + th (r1 + th1 (r2 + th (r3 + th1
/// r4)))` with th1 = 1 - th, `rc` the five coefficient rows of n (Hairer, Norsett and Wanner,
/// vol. I, II.6, the dense output of DOPRI5). Inlined into both step loops.
#[inline(always)]
fn dense_output(rc: &[f64], n: usize, th: f64, inv_h: f64, dyn_range: std::ops::Range<usize>, yi: &mut [f64], ypi: &mut [f64]) {
    let th1 = 1.0 - th;
    for i in 0..n {
        let c = rc[3 * n + i] + th1 * rc[4 * n + i];
        let b = rc[2 * n + i] + th * c;
        let a = rc[n + i] + th1 * b;
        yi[i] = rc[i] + th * a;
    }
    for i in dyn_range {
        let c = rc[3 * n + i] + th1 * rc[4 * n + i];
        let b = rc[2 * n + i] + th * c;
        let a = rc[n + i] + th1 * b;
        let db = c - th * rc[4 * n + i];
        let da = th1 * db - b;
        ypi[i] = (a + th * da) * inv_h;
    }
}

#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn steps_on<S: OdeSystem, F: FnMut(f64, &[f64], &[f64]) -> Result<(), SolveError>>(sys: &S, t_end: f64, t_out: &[f64], mut next_out: usize, opts: &Options, land: bool, stats: &mut Stats, output: &mut F, control: &mut PiController, sw: &mut Switching, st: &mut Steps, y: &mut [f64], y1: &mut [f64], k1: &mut [f64], k7: &mut [f64], k2: &mut [f64], k3: &mut [f64], k4: &mut [f64], k5: &mut [f64], k6: &mut [f64], yt: &mut [f64], err: &mut [f64], rc: &mut [f64], yi: &mut [f64], ypi: &mut [f64]) -> Result<(), SolveError> {
    let n = y.len();
    assert!(y1.len() == n && k1.len() == n && k7.len() == n && k2.len() == n && k3.len() == n && k4.len() == n && k5.len() == n && k6.len() == n && yt.len() == n && err.len() == n && rc.len() == 5 * n && yi.len() == n && ypi.len() == n);
    let (mut t, mut h) = (st.t, st.h);
    let dyn_range = sys.output_derivative();
    let mut retry = false;
    let mut self_e = st.last_err;
    while t < t_end {
        let proposed = h;
        if land && !sw.cut_pending() {
            let rest = t_end - t;
            let stretch_ok = !retry && self_e.0 > 0.0 && self_e.1 * (rest / self_e.0).powi(5) <= LAND_ERROR;
            if stretch_ok || 1.01 * h >= rest {
                h = rest;
            } else {
                h = rest / (rest / h).ceil();
            }
        }
        let last = begin_step(sys, t, t_end, &mut h, sw.cut_pending(), opts, stats, err, y, y1)?;
        let (t0, hs) = (t, h);
        for i in 0..n { yt[i] = y[i] + hs * A21 * k1[i]; }
        sys.rhs(t0 + C2 * hs, yt, k2)?;
        for i in 0..n { yt[i] = y[i] + hs * (A31 * k1[i] + A32 * k2[i]); }
        sys.rhs(t0 + C3 * hs, yt, k3)?;
        for i in 0..n { yt[i] = y[i] + hs * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]); }
        sys.rhs(t0 + C4 * hs, yt, k4)?;
        for i in 0..n { yt[i] = y[i] + hs * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]); }
        sys.rhs(t0 + C5 * hs, yt, k5)?;
        for i in 0..n { yt[i] = y[i] + hs * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]); }
        sys.rhs(t0 + hs, yt, k6)?;
        for i in 0..n { y1[i] = y[i] + hs * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]); }
        sys.rhs(t0 + hs, y1, k7)?;
        stats.n_rhs += 6;
        for i in 0..n {
            err[i] = hs * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
        }
        let mut e = err_norm(err, y, y1, opts);
        if !e.is_finite() {
            e = 1e10;
        }
        if e <= 1.0 {
            check_finite(sys, t0 + hs, y1, "state")?;
            check_finite(sys, t0 + hs, k7, "derivative")?;
            dense_coefficients(rc, hs, y, y1, [k1, k3, k4, k5, k6, k7]);
            let verdict = if sw.active() {
                let rc = &*rc;
                sw.check(sys, t0, hs, y1, |th, out| {
                    let th1 = 1.0 - th;
                    for i in 0..n {
                        out[i] = rc[i] + th * (rc[n + i] + th1 * (rc[2 * n + i] + th * (rc[3 * n + i] + th1 * rc[4 * n + i])));
                    }
                }, stats)?
            } else {
                Verdict::Keep
            };
            if let Some(h_retry) = verdict.retry(sys, t0, y, k1, hs, stats)? {
                h = h_retry;
                retry = true;
                continue;
            }
            retry = false;
            sys.check(t0 + hs, y1)?;
            stats.accepted(hs);
            let t_new = if last { t_end } else { t0 + hs };
            while next_out < t_out.len() && t_out[next_out] <= t_new {
                let to = t_out[next_out];
                dense_output(rc, n, (to - t0) / hs, 1.0 / hs, dyn_range.clone(), yi, ypi);
                output(to, yi, ypi)?;
                next_out += 1;
            }
            self_e = (hs, e);
            let (switched, mut h_next) = sw.advance(sys, stats, control.accept(e, hs, opts.h_max), opts.h_max);
            if switched {
                // restart in the new regime
                sys.rhs(t_new, y1, k7)?;
                stats.n_rhs += 1;
                check_finite(sys, t_new, k7, "derivative")?;
            }
            if land && last {
                h_next = h_next.max(proposed.min(opts.h_max));
            }
            k1.copy_from_slice(k7);
            y.copy_from_slice(y1);
            t = t_new;
            h = h_next;
        } else {
            stats.n_rejected += 1;
            h = control.reject(e, hs);
            retry = true;
        }
    }
    (st.t, st.h, st.last_err) = (t, h, self_e);
    Ok(())
}
