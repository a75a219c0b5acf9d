//! Classical 4th-order Runge-Kutta with a fixed step and cubic Hermite dense output
//! (Hairer, Norsett & Wanner, section II.1 and II.6).

use super::{begin_integration, check_finite, OdeSystem, Options, SolveError, Stats};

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
    if !(opts.h0 > 0.0) {
        return Err(SolveError { message: "the fixed-step method needs a step h > 0".into(), time: t0, quantity: "step".into() });
    }
    let steps = ((t_end - t0) / opts.h0).ceil().max(1.0) as usize;
    if steps > opts.max_steps {
        return Err(SolveError { message: format!("{steps} steps exceed the work budget of {}", opts.max_steps), time: t0, quantity: "steps".into() });
    }
    let h = (t_end - t0) / steps as f64;
    let mut stats = Stats { h_smallest: h, h_largest: h, ..Default::default() };
    let mut y = y0.to_vec();
    let (mut k1, mut k2, mut k3, mut k4) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut yt = vec![0.0; n];
    let mut y1 = vec![0.0; n];
    let mut f1 = vec![0.0; n];
    let mut yi = vec![0.0; n];
    let mut ypi = vec![0.0; n];
    let (mut next_out, _) = begin_integration(sys, t0, &y, &mut k1, t_out, &mut stats, &mut output, false)?;
    for step in 0..steps {
        let t = t0 + step as f64 * h;
        for i in 0..n { yt[i] = y[i] + 0.5 * h * k1[i]; }
        sys.rhs(t + 0.5 * h, &yt, &mut k2)?;
        for i in 0..n { yt[i] = y[i] + 0.5 * h * k2[i]; }
        sys.rhs(t + 0.5 * h, &yt, &mut k3)?;
        for i in 0..n { yt[i] = y[i] + h * k3[i]; }
        sys.rhs(t + h, &yt, &mut k4)?;
        for i in 0..n { y1[i] = y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]); }
        let t_new = if step + 1 == steps { t_end } else { t + h };
        sys.rhs(t_new, &y1, &mut f1)?;
        stats.n_rhs += 4;
        stats.n_steps += 1;
        stats.n_accepted += 1;
        check_finite(sys, t_new, &y1, "state")?;
        check_finite(sys, t_new, &f1, "derivative")?;
        sys.check(t_new, &y1)?;
        while next_out < t_out.len() && t_out[next_out] <= t_new {
            let s = (t_out[next_out] - t) / h;
            let (h00, h10, h01, h11) = (2.0 * s * s * s - 3.0 * s * s + 1.0, s * s * s - 2.0 * s * s + s, -2.0 * s * s * s + 3.0 * s * s, s * s * s - s * s);
            // and their derivatives in s, over h
            let (d00, d10, d01, d11) = (6.0 * s * s - 6.0 * s, 3.0 * s * s - 4.0 * s + 1.0, -6.0 * s * s + 6.0 * s, 3.0 * s * s - 2.0 * s);
            for i in 0..n {
                yi[i] = h00 * y[i] + h10 * h * k1[i] + h01 * y1[i] + h11 * h * f1[i];
                ypi[i] = (d00 * y[i] + d01 * y1[i]) / h + d10 * k1[i] + d11 * f1[i];
            }
            output(t_out[next_out], &yi, &ypi)?;
            next_out += 1;
        }
        std::mem::swap(&mut y, &mut y1);
        std::mem::swap(&mut k1, &mut f1);
    }
    Ok(stats)
}
