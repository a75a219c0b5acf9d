//! Additive (IMEX) Runge-Kutta ARK4(3)6L[2]SA of Kennedy & Carpenter, "Additive Runge-Kutta
//! schemes for convection-diffusion-reaction equations", Appl. Numer. Math. 44 (2003)
//! 139-181, Tables 5-6: a six-stage explicit method for the non-stiff components paired with an
//! L-stable, stiffly accurate ESDIRK (diagonal 1/4) for the stiff ones, order 4 with an
//! embedded order-3 solution shared by both parts.
//!
//! The split is by component: `f_E` is `f` on the explicit components and zero on the implicit
//! ones, `f_I` the converse. Stage i is then
//!   Y_i[E] = y_n[E] + h sum_{j<i} aE_ij F_j[E]
//!   Y_i[I] = y_n[I] + h sum_{j<i} aI_ij F_j[I] + h gamma f_I(t_i, Y_i),
//! whose implicit part the system solves itself ([`OdeSystem::implicit_stage`]), with the
//! explicit components of Y_i already known. The step is y_{n+1} = y_n + h sum b_j F_j on the
//! explicit components and Y_6 on the implicit ones (stiffly accurate), the error estimate
//! h sum (b_j - d_j) F_j, the output the method's 3rd-order continuous extension
//! y(t_n + theta h) = y_n + h sum b_j(theta) F_j (PETSc's TSARKIMEX4 carries the same
//! coefficients).
//! Six evaluations of f per step: stages 2-6 and f(y_{n+1}), the first stage of the next step.

use super::events::Verdict;
use super::{begin_integration, begin_step, check_finite, err_norm, initial_step, OdeSystem, Options, PiController, SolveError, Stats};

pub const STAGES: usize = 6;
pub const GAMMA: f64 = 0.25;

/// Nodes c_i.
pub const C: [f64; STAGES] = [0.0, 0.5, 83.0 / 250.0, 31.0 / 50.0, 17.0 / 20.0, 1.0];

/// Explicit tableau aE (strictly lower triangular).
pub const AE: [[f64; STAGES]; STAGES] = [
    [0.0; STAGES],
    [0.5, 0.0, 0.0, 0.0, 0.0, 0.0],
    [13861.0 / 62500.0, 6889.0 / 62500.0, 0.0, 0.0, 0.0, 0.0],
    [-116923316275.0 / 2393684061468.0, -2731218467317.0 / 15368042101831.0, 9408046702089.0 / 11113171139209.0, 0.0, 0.0, 0.0],
    [-451086348788.0 / 2902428689909.0, -2682348792572.0 / 7519795681897.0, 12662868775082.0 / 11960479115383.0, 3355817975965.0 / 11060851509271.0, 0.0, 0.0],
    [647845179188.0 / 3216320057751.0, 73281519250.0 / 8382639484533.0, 552539513391.0 / 3454668386233.0, 3354512671639.0 / 8306763924573.0, 4040.0 / 17871.0, 0.0],
];

/// Implicit tableau aI (lower triangular, aI_11 = 0, aI_ii = GAMMA, last row = B).
pub const AI: [[f64; STAGES]; STAGES] = [
    [0.0; STAGES],
    [0.25, 0.25, 0.0, 0.0, 0.0, 0.0],
    [8611.0 / 62500.0, -1743.0 / 31250.0, 0.25, 0.0, 0.0, 0.0],
    [5012029.0 / 34652500.0, -654441.0 / 2922500.0, 174375.0 / 388108.0, 0.25, 0.0, 0.0],
    [15267082809.0 / 155376265600.0, -71443401.0 / 120774400.0, 730878875.0 / 902184768.0, 2285395.0 / 8070912.0, 0.25, 0.0],
    [82889.0 / 524892.0, 0.0, 15625.0 / 83664.0, 69875.0 / 102672.0, -2260.0 / 8211.0, 0.25],
];

/// Weights of the 4th-order solution (both parts).
pub const B: [f64; STAGES] = [82889.0 / 524892.0, 0.0, 15625.0 / 83664.0, 69875.0 / 102672.0, -2260.0 / 8211.0, 0.25];

/// Weights of the embedded 3rd-order solution (both parts).
pub const D: [f64; STAGES] = [
    4586570599.0 / 29645900160.0,
    0.0,
    178811875.0 / 945068544.0,
    814220225.0 / 1159782912.0,
    -3700637.0 / 11593932.0,
    61727.0 / 225920.0,
];

/// Dense output b_j(theta) = sum_k BI[j][k] theta^(k+1), order 3 (Kennedy & Carpenter 2003,
/// the continuous extension of ARK4(3)6L[2]SA); b_j(1) = B[j].
pub const BI: [[f64; 3]; STAGES] = [
    [6943876665148.0 / 7220017795957.0, -54480133.0 / 30881146.0, 6818779379841.0 / 7100303317025.0],
    [0.0, 0.0, 0.0],
    [7640104374378.0 / 9702883013639.0, -11436875.0 / 14766696.0, 2173542590792.0 / 12501825683035.0],
    [-20649996744609.0 / 7521556579894.0, 174696575.0 / 18121608.0, -31592104683404.0 / 5083833661969.0],
    [8854892464581.0 / 2390941311638.0, -12120380.0 / 966161.0, 61146701046299.0 / 7138195549469.0],
    [-11397109935349.0 / 6675773540249.0, 3843.0 / 706.0, -17219254887155.0 / 4939391667607.0],
];

/// The coefficients P_m = h sum_j BI_jm F_j (m = 0, 1, 2) of the dense output of a step
/// `y(t + th h) = y + th (P0 + th (P1 + th P2))` from its stage derivatives `k`.
fn dense_coefficients(k: &[Vec<f64>], h: f64, pc: &mut [Vec<f64>; 3]) {
    let mut w = [[0.0; STAGES]; 3];
    for j in 0..STAGES {
        for m in 0..3 {
            w[m][j] = h * BI[j][m];
        }
    }
    for i in 0..pc[0].len() {
        for m in 0..3 {
            let mut v = 0.0;
            for j in 0..STAGES {
                v += w[m][j] * k[j][i];
            }
            pc[m][i] = v;
        }
    }
}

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
    let mut implicit = vec![false; n];
    for i in sys.implicit_components() {
        if i < n {
            implicit[i] = true;
        }
    }
    let mut stats = Stats { h_smallest: f64::INFINITY, ..Default::default() };
    let mut t = t0;
    let mut y = y0.to_vec();
    let mut k: Vec<Vec<f64>> = (0..STAGES).map(|_| vec![0.0; n]).collect();
    let mut yt = vec![0.0; n];
    let mut y1 = vec![0.0; n];
    let mut f1 = vec![0.0; n];
    let mut err = vec![0.0; n];
    let mut yi = vec![0.0; n];
    let mut ypi = vec![0.0; n];
    let dyn_range = sys.output_derivative();
    let mut pc: [Vec<f64>; 3] = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
    let (mut next_out, mut sw) = begin_integration(sys, t0, &y, &mut k[0], t_out, &mut stats, &mut output, true)?;
    let mut h = if opts.h0 > 0.0 { opts.h0.min(opts.h_max) } else { initial_step(sys, t, &y, &k[0], opts, 4, &mut stats)? };
    // the controller's exponents for an error estimate of order 4 (embedded order 3)
    let mut control = PiController::new(4.0);
    while t < t_end {
        let last = begin_step(sys, t, t_end, &mut h, sw.cut_pending(), opts, &mut stats, &err, &y, &y1)?;
        let mut stage_failed = None;
        for s in 1..STAGES {
            // Y_s = y + h sum_j a_sj F_j, with aI on the implicit components and aE on the others
            // (summed per component: a sweep over the stages per component keeps the sum in a
            // register where one over the components per stage stored and reloaded it)
            let mut ae = [0.0; STAGES];
            let mut ai = [0.0; STAGES];
            for j in 0..s {
                ae[j] = h * AE[s][j];
                ai[j] = h * AI[s][j];
            }
            for i in 0..n {
                let a = if implicit[i] { &ai } else { &ae };
                let mut v = y[i];
                for j in 0..s {
                    v += a[j] * k[j][i];
                }
                yt[i] = v;
            }
            // the previous stage's derivative is the predictor the system may start from
            let (prev, cur) = k.split_at_mut(s);
            cur[0].copy_from_slice(&prev[s - 1]);
            if let Err(e) = sys.implicit_stage(t + C[s] * h, GAMMA * h, &mut yt, &mut k[s]) {
                stage_failed = Some(e);
                break;
            }
            stats.n_rhs += 1;
            if s == STAGES - 1 {
                // stiffly accurate: the implicit components of y_{n+1} are those of the last stage
                for i in 0..n {
                    if implicit[i] {
                        y1[i] = yt[i];
                    }
                }
            }
        }
        let e = if let Some(fail) = stage_failed {
            // a stage the model cannot evaluate (an implicit solve without a solution, a
            // state outside its domain): retry with a smaller step, fail on underflow
            if h <= opts.h_min * t.abs().max(1.0) * 10.0 {
                return Err(fail);
            }
            1e10
        } else {
            // explicit components of y_{n+1} (the implicit ones are the last stage's) and the
            // error estimate h sum (b_j - d_j) F_j
            let mut b = [0.0; STAGES];
            let mut be = [0.0; STAGES];
            for j in 0..STAGES {
                b[j] = h * B[j];
                be[j] = h * (B[j] - D[j]);
            }
            for i in 0..n {
                let (mut v, mut ev) = (y[i], 0.0);
                for j in 0..STAGES {
                    v += b[j] * k[j][i];
                    ev += be[j] * k[j][i];
                }
                if !implicit[i] {
                    y1[i] = v;
                }
                err[i] = ev;
            }
            let e = err_norm(&err, &y, &y1, opts);
            if e.is_finite() { e } else { 1e10 }
        };
        // the verdict on the switches of a step the error test accepted
        let verdict = if e <= 1.0 {
            check_finite(sys, t + h, &y1, "state")?;
            // the dense output y(t + th h) = y + th (P0 + th (P1 + th P2)), P_m = h sum_j BI_jm F_j
            dense_coefficients(&k, h, &mut pc);
            Some(if sw.active() {
                let (pr, yr) = (&pc, &y);
                sw.check(sys, t, h, &y1, |th, out| {
                    for i in 0..n {
                        out[i] = yr[i] + th * (pr[0][i] + th * (pr[1][i] + th * pr[2][i]));
                    }
                }, &mut stats)?
            } else {
                Verdict::Keep
            })
        } else {
            None
        };
        if let Some(v) = verdict {
            if let Some(h_retry) = v.retry(sys, t, &y, &mut k[0], h, &mut stats)? {
                h = h_retry;
                continue;
            }
        }
        if e <= 1.0 {
            sys.check(t + h, &y1)?;
            stats.accepted(h);
            let t_new = if last { t_end } else { t + h };
            while next_out < t_out.len() && t_out[next_out] <= t_new {
                let to = t_out[next_out];
                let th = (to - t) / h;
                let inv_h = 1.0 / h;
                for i in 0..n {
                    let (p0, p1, p2) = (pc[0][i], pc[1][i], pc[2][i]);
                    yi[i] = y[i] + th * (p0 + th * (p1 + th * p2));
                }
                for i in dyn_range.clone() {
                    let (p0, p1, p2) = (pc[0][i], pc[1][i], pc[2][i]);
                    ypi[i] = (p0 + th * (2.0 * p1 + th * 3.0 * p2)) * inv_h;
                }
                output(to, &yi, &ypi)?;
                next_out += 1;
            }
            // f at the end, in the regime of the next step: the first stage of the next step
            let (_, h_next) = sw.advance(sys, &mut stats, control.accept(e, h, opts.h_max), opts.h_max);
            sys.rhs(t_new, &y1, &mut f1)?;
            stats.n_rhs += 1;
            check_finite(sys, t_new, &f1, "derivative")?;
            std::mem::swap(&mut k[0], &mut f1);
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
