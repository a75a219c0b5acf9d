//! Implicit stages of the strut's stiff states, for an IMEX method (`solver/ark4.rs`): the LuGre
//! bristle deflection in closed form, the two accumulator gas volumes coupled by the valve-9
//! loop (Newton on one strictly monotone equation), and the valve-9 flow the solved stage
//! implies, which the strut force can then take instead of solving the loop again.
//!
//! The laws solved here are in `friction.rs`, `gas.rs` and `orifice.rs`; the model's stage that
//! calls them is `Model::implicit_stage` (`model/assembly.rs`); docs/model.md section 8.

use super::{gas_pressure, orifice_dp, orifice_flow, stribeck, valve9_flow, valve9_slope, StrutParams};

/// Implicit stage of the LuGre bristle: z solving z = c + g dz/dt(sdot, z), with the bristle
/// rate dz/dt = v - sigma0 |v| z / g(v) linear in z (see [`lugre_friction`](super::lugre_friction)):
/// z = (c + g v) / (1 + g sigma0 |v| / g(v)) [m], for a stage coefficient g = gamma h [s], with
/// |v| taken as max(`dir` v, 0) ([`lugre_friction_dir`](super::lugre_friction_dir)).
#[inline]
pub fn lugre_implicit(p: &StrutParams, sdot: f64, c: f64, g: f64, dir: f64) -> f64 {
    if !p.friction {
        return c;
    }
    (c + g * sdot) / (1.0 + g * p.sigma0 * (dir * sdot).max(0.0) / stribeck(p, sdot))
}

/// Implicit stage of the accumulator gas volumes: (V_A, V_B) [m^3] solving
/// V_A = c_A + g (q_9 - A_1 sdot), V_B = c_B + g (A_2 sdot - q_9), the volume rates of the run
/// (dV_A/dt = -q_A, dV_B/dt = q_B), with q_9 the valve-9 flow at the pressures of V_A, V_B
/// (eq. 8) and the strut rate sdot [m/s]. The sum V_A + V_B = c_A + c_B + g (A_2 - A_1) sdot
/// is linear, and the first equation gives the flow as q_9 = A_1 sdot + (V_A - c_A) / g; what
/// is left is the loop equation of valve 9 (see [`valve9_flow`](super::valve9_flow)) as one equation in V_A,
/// R(V_A) = p_A - p_B + dp_A(q_A) + dp_B(q_B) - dp_9(q_9) = 0, strictly decreasing (slope
/// -n (p_A/V_A + p_B/V_B) + (dh/dq)/g < 0). Newton's method, safeguarded by bisection on
/// (0, V_A + V_B), solves it to 1e-12 of the total volume from `guess` (a predictor of V_A,
/// e.g. from the previous stage's rates; NaN starts from c_A); no inner solve for q_9 is needed.
/// g = 0 returns (c_A, c_B). `None` when the volumes admit no solution with both positive (a
/// stage far outside the physical range) or g < 0.
pub fn gas_volumes_implicit(p: &StrutParams, sdot: f64, c_a: f64, c_b: f64, g: f64, guess: f64) -> Option<(f64, f64)> {
    gas_volumes_implicit_rates(p, p.a1 * sdot + p.q_in, p.a2 * sdot, c_a, c_b, g, guess)
}

/// [`gas_volumes_implicit`] for a circuit with the chamber displacement rates `a1` (out of
/// chamber 1) and `a2` (into chamber 2) [m^3/s] ([`super::circuit`]).
#[allow(clippy::too_many_arguments)]
pub fn gas_volumes_implicit_rates(p: &StrutParams, a1: f64, a2: f64, c_a: f64, c_b: f64, g: f64, guess: f64) -> Option<(f64, f64)> {
    if !p.r_9.is_finite() {
        let (va, vb) = (c_a - g * a1, c_b + g * a2);
        return if va > 0.0 && vb > 0.0 { Some((va, vb)) } else { None };
    }
    if g == 0.0 {
        // a stage without an implicit part: the volumes are the known part
        return if c_a > 0.0 && c_b > 0.0 { Some((c_a, c_b)) } else { None };
    }
    let total = c_a + c_b + g * (a2 - a1);
    if !(total > 0.0 && g > 0.0) {
        return None;
    }
    let residual = |va: f64| -> (f64, f64) {
        let vb = total - va;
        let pa = gas_pressure(p.p_a0, p.v_a0, p.n, va);
        let pb = gas_pressure(p.p_b0, p.v_b0, p.n, vb);
        let q = a1 + (va - c_a) / g;
        let r = pa - pb + orifice_dp(p.r_a, p.qt_a, a1 - q) + orifice_dp(p.r_b, p.qt_b, a2 - q) - orifice_dp(p.r_9, p.qt_9, q);
        let slope = -p.n * (pa / va + pb / vb) + valve9_slope(p, q, a1, a2) / g;
        (r, slope)
    };
    let (mut lo, mut hi) = (0.0, total);
    let tol = 1e-12 * total;
    let start = if guess.is_finite() { guess } else { c_a };
    let mut x = start.clamp(0.05 * total, 0.95 * total);
    for _ in 0..200 {
        let (r, d) = residual(x);
        let step = r / d;
        if step.abs() <= tol {
            return Some((x - step, total - x + step));
        }
        // R decreases: a positive residual means the root lies above x
        if r > 0.0 { lo = x } else { hi = x }
        let next = x - step;
        x = if next > lo && next < hi { next } else { 0.5 * (lo + hi) };
    }
    None
}

/// Implicit stage of the accumulator gas volumes with chamber 1 (`cav1`) and/or chamber 2
/// (`cav2`) cavitating (`cavity.rs`): (V_A, V_B) [m^3] solving V_A = c_A + g dV_A/dt,
/// V_B = c_B + g dV_B/dt with the rates of that regime ([`super::cavitating_flows`]). A
/// cavitating chamber sits at p_v, which decouples the two circuits: each equation holds one
/// volume (accumulator A passes oil at the pressure difference to p_v or to chamber 1's
/// pressure, B likewise), its rate falls as its volume grows, so each is one strictly increasing
/// equation on (0, inf), solved by regula falsi (Illinois) on a bracket about the known part to
/// 1e-12 of it. None for g < 0 or a bracket not found.
pub fn gas_volumes_implicit_cavitating(p: &StrutParams, sdot: f64, c_a: f64, c_b: f64, g: f64, cav1: bool, cav2: bool) -> Option<(f64, f64)> {
    gas_volumes_implicit_cavitating_rates(p, p.a1 * sdot + p.q_in, p.a2 * sdot, c_a, c_b, g, cav1, cav2)
}

/// [`gas_volumes_implicit_cavitating`] for a circuit with the chamber displacement rates `a1`
/// (out of chamber 1) and `a2` (into chamber 2) [m^3/s] (`super::circuit`).
#[allow(clippy::too_many_arguments)]
pub fn gas_volumes_implicit_cavitating_rates(p: &StrutParams, a1: f64, a2: f64, c_a: f64, c_b: f64, g: f64, cav1: bool, cav2: bool) -> Option<(f64, f64)> {
    if !(g >= 0.0 && c_a > 0.0 && c_b > 0.0) {
        return None;
    }
    if g == 0.0 {
        return Some((c_a, c_b));
    }
    let open = p.r_9.is_finite();
    let rate_a = |va: f64| -> f64 {
        let pa = gas_pressure(p.p_a0, p.v_a0, p.n, va);
        if cav1 {
            -orifice_flow(p.r_a, p.qt_a, p.p_cav - pa)
        } else {
            // chamber 1 full, chamber 2 at p_v: q_9 of p_A - p_v + dp_A(a1 - q) - dp_9(q) = 0
            let q9 = if open { valve9_flow(&StrutParams { r_b: 0.0, qt_b: 0.0, ..*p }, pa, p.p_cav, a1, a1) } else { 0.0 };
            q9 - a1
        }
    };
    let rate_b = |vb: f64| -> f64 {
        let pb = gas_pressure(p.p_b0, p.v_b0, p.n, vb);
        if cav2 {
            orifice_flow(p.r_b, p.qt_b, pb - p.p_cav)
        } else {
            // chamber 2 full, chamber 1 at p_v: q_9 of p_v - p_B + dp_B(a2 - q) - dp_9(q) = 0
            let q9 = if open { valve9_flow(&StrutParams { r_a: 0.0, qt_a: 0.0, ..*p }, p.p_cav, pb, a2, a2) } else { 0.0 };
            a2 - q9
        }
    };
    let va = increasing_root(|v| v - c_a - g * rate_a(v), c_a)?;
    let vb = increasing_root(|v| v - c_b - g * rate_b(v), c_b)?;
    Some((va, vb))
}

/// The root of a function `f` strictly increasing on (0, inf) that tends to -inf at 0 and +inf
/// at inf, near `x0` > 0: a bracket grown by factors of 2 from x0, then regula falsi (Illinois)
/// to 1e-12 x0. None if no bracket is found within 60 doublings.
fn increasing_root<F: Fn(f64) -> f64>(f: F, x0: f64) -> Option<f64> {
    let f0 = f(x0);
    if f0 == 0.0 {
        return Some(x0);
    }
    let (mut a, mut fa, mut b, mut fb) = if f0 < 0.0 { (x0, f0, 2.0 * x0, f(2.0 * x0)) } else { (0.5 * x0, f(0.5 * x0), x0, f0) };
    for _ in 0..60 {
        if fa < 0.0 && fb > 0.0 {
            break;
        }
        if fa >= 0.0 {
            (b, fb) = (a, fa);
            a *= 0.5;
            fa = f(a);
        } else {
            (a, fa) = (b, fb);
            b *= 2.0;
            fb = f(b);
        }
    }
    if !(fa < 0.0 && fb > 0.0) {
        return None;
    }
    let tol = 1e-12 * x0;
    let mut last = 0i8;
    for _ in 0..200 {
        let m = {
            let m = a - fa * (b - a) / (fb - fa);
            if m > a && m < b { m } else { 0.5 * (a + b) }
        };
        let fm = f(m);
        if fm == 0.0 || b - a <= tol {
            return Some(m);
        }
        if fm < 0.0 {
            (a, fa) = (m, fm);
            if last == -1 {
                fb *= 0.5;
            }
            last = -1;
        } else {
            (b, fb) = (m, fm);
            if last == 1 {
                fa *= 0.5;
            }
            last = 1;
        }
        if (b - a) <= tol {
            return Some(0.5 * (a + b));
        }
    }
    Some(0.5 * (a + b))
}

/// Smallest stage coefficient g [s] for which [`stage_valve9_flow`] takes the flow from the
/// solved volumes: the cancellation in (V_A - c_A)/g costs about an ulp of the volume over g
/// (5e-20 m^3 / 1e-5 s = 5e-15 m^3/s, 3e-9 of the piston's displacement rate at 1 mm/s); the
/// ARK4 stages of a ride run have g = h/4 of about 1e-4 to 1e-3 s.
pub const STAGE_FLOW_MIN_G: f64 = 1e-5;

/// The valve-9 flow [m^3/s] of an implicit stage whose gas volumes [`gas_volumes_implicit`]
/// solved (strut rate `sdot` [m/s], known part `c_a` and solution `v_a` of V_A [m^3], stage
/// coefficient `g` [s]): from V_A' = -(A_1 sdot - q_9) = (V_A - c_A)/g, the flow of the loop
/// equation at the solved pressures to the solve's tolerance. None (solve it from the pressures,
/// [`valve9_flow`](super::valve9_flow)) with valve 9 closed or for g below [`STAGE_FLOW_MIN_G`].
#[inline]
pub fn stage_valve9_flow(p: &StrutParams, sdot: f64, c_a: f64, v_a: f64, g: f64) -> Option<f64> {
    stage_valve9_flow_rates(p, p.a1 * sdot + p.q_in, c_a, v_a, g)
}

/// [`stage_valve9_flow`] for a circuit whose chamber 1 delivers `a1` [m^3/s].
#[inline]
pub fn stage_valve9_flow_rates(p: &StrutParams, a1: f64, c_a: f64, v_a: f64, g: f64) -> Option<f64> {
    if p.r_9.is_finite() && g >= STAGE_FLOW_MIN_G {
        Some(a1 + (v_a - c_a) / g)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_params as params;
    use super::super::*;

    #[test]
    fn implicit_stages_solve_their_equations() {
        for &a9 in &[0.0, std::f64::consts::PI * 0.003f64.powi(2) / 4.0, std::f64::consts::PI * 0.005f64.powi(2) / 4.0] {
            let mut p = params(a9);
            p.n = 1.4;
            for &sdot in &[0.0, 1e-5, 0.03, -0.2, 0.6] {
                for &(c_a, c_b) in &[(2.6e-4, 2.6e-4), (2.2e-4, 3.1e-4), (4.0e-4, 1.5e-4)] {
                    for &g in &[1e-5, 1e-3, 0.05] {
                        let (va, vb) = gas_volumes_implicit(&p, sdot, c_a, c_b, g, f64::NAN).unwrap();
                        let pa = gas_pressure(p.p_a0, p.v_a0, p.n, va);
                        let pb = gas_pressure(p.p_b0, p.v_b0, p.n, vb);
                        let st = evaluate(&p, 0.0, sdot, va, vb, 0.0, Stop::Free, direction(sdot), false);
                        assert_eq!((st.p_a, st.p_b), (pa, pb));
                        // V_A = c_A + g dV_A/dt, V_B = c_B + g dV_B/dt with the rates of the run
                        let ra = va - c_a - g * (-st.q_a);
                        let rb = vb - c_b - g * st.q_b;
                        assert!(ra.abs() < 1e-11 * (c_a + c_b) && rb.abs() < 1e-11 * (c_a + c_b), "{a9} {sdot} {g}: {ra:e} {rb:e}");

                        // any start, near or far, reaches the same solution
                        for guess in [va * (1.0 + 1e-6), 0.5 * (c_a + c_b), -1.0, 1.0] {
                            let (va2, vb2) = gas_volumes_implicit(&p, sdot, c_a, c_b, g, guess).unwrap();
                            assert!((va2 - va).abs() < 1e-11 * (c_a + c_b) && (vb2 - vb).abs() < 1e-11 * (c_a + c_b), "start {guess}");
                        }
                    }
                }
            }
        }
        // the valve-9 flow a stage passes on (Model::implicit_stage: from the solved volumes) is
        // the loop equation's at the solved pressures, to 1e-8 of the flow scale, down to the
        // smallest g it is used for; below, and with valve 9 closed, it is not used
        for &a9 in &[0.0, std::f64::consts::PI * 0.003f64.powi(2) / 4.0, std::f64::consts::PI * 0.005f64.powi(2) / 4.0] {
            let p = params(a9);
            for &sdot in &[0.0, 1e-5, 0.03, -0.2, 0.6] {
                for &(c_a, c_b) in &[(2.6e-4, 2.6e-4), (2.2e-4, 3.1e-4)] {
                    for &g in &[1e-12, 1e-9, 1e-6, 0.99e-5, STAGE_FLOW_MIN_G, 1e-4, 1e-3, 0.05] {
                        let (va, vb) = gas_volumes_implicit(&p, sdot, c_a, c_b, g, f64::NAN).unwrap();
                        let solved = evaluate(&p, 0.0, sdot, va, vb, 0.0, Stop::Free, direction(sdot), false);
                        match stage_valve9_flow(&p, sdot, c_a, va, g) {
                            None => assert!(a9 == 0.0 || g < STAGE_FLOW_MIN_G, "{a9} {g}"),
                            Some(q9) => {
                                assert!(a9 > 0.0 && g >= STAGE_FLOW_MIN_G);
                                // the flow scale: the piston's displacement rate at 1 mm/s
                                let scale = solved.q_9.abs().max(p.a1 * 1e-3);
                                assert!((q9 - solved.q_9).abs() < 1e-8 * scale, "{a9} {sdot} {g}: {q9:e} vs {:e}", solved.q_9);
                                let with = evaluate_with(&p, 0.0, sdot, va, vb, 0.0, Stop::Free, direction(sdot), false, Some(q9));
                                assert!((with.force - solved.force).abs() < 1e-6, "{} vs {} N", with.force, solved.force);
                            }
                        }
                    }
                }
            }
        }
        // no positive solution: refused, not NaN; no implicit part: the known part
        assert!(gas_volumes_implicit(&params(0.0), 10.0, 1e-5, 2.6e-4, 1.0, f64::NAN).is_none());
        let open = params(std::f64::consts::PI * 0.005f64.powi(2) / 4.0);
        assert_eq!(gas_volumes_implicit(&open, 0.03, 2.2e-4, 3.1e-4, 0.0, f64::NAN), Some((2.2e-4, 3.1e-4)));
        assert!(gas_volumes_implicit(&open, 0.03, 2.2e-4, 3.1e-4, -1e-3, f64::NAN).is_none());
        let p = params(0.0);
        for &sdot in &[0.0, 1e-4, -0.05, 0.4] {
            for &g in &[1e-6, 1e-3, 0.1] {
                let z = lugre_implicit(&p, sdot, 1e-5, g, direction(sdot));
                let (_, dz) = lugre_friction(&p, sdot, z);
                assert!((z - 1e-5 - g * dz).abs() < 1e-15, "{sdot} {g}");
            }
        }
    }
}
