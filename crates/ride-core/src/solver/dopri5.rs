//! Dormand-Prince 5(4) embedded Runge-Kutta pair (Dormand & Prince 1980) with the PI step-size
//! controller and the 4th-order continuous extension described by Hairer, Norsett & Wanner,
//! "Solving Ordinary Differential Equations I", 2nd ed., section II.5-II.6. The extension
//! interpolates y and f = y' at both ends of a step (Hermite); the outputs' derivative is its
//! time derivative.

use super::events::Verdict;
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
            // dense output coefficients
            for i in 0..n {
                let ydiff = y1[i] - y[i];
                let bspl = h * k1[i] - ydiff;
                rc[i] = y[i];
                rc[n + i] = ydiff;
                rc[2 * n + i] = bspl;
                rc[3 * n + i] = ydiff - h * k7[i] - bspl;
                rc[4 * n + i] = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
            }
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
                let th = (to - t) / h;
                let th1 = 1.0 - th;
                let inv_h = 1.0 / h;
                for i in 0..n {
                    // u = r0 + th (r1 + th1 (r2 + th (r3 + th1 r4))) and its derivative in th
                    let c = rc[3 * n + i] + th1 * rc[4 * n + i];
                    let b = rc[2 * n + i] + th * c;
                    let a = rc[n + i] + th1 * b;
                    yi[i] = rc[i] + th * a;
                }
                for i in dyn_range.clone() {
                    let c = rc[3 * n + i] + th1 * rc[4 * n + i];
                    let b = rc[2 * n + i] + th * c;
                    let a = rc[n + i] + th1 * b;
                    let db = c - th * rc[4 * n + i];
                    let da = th1 * db - b;
                    ypi[i] = (a + th * da) * inv_h;
                }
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
