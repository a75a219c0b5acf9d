//! Orifice laws of the strut: the resistance R = rho / (2 C_d^2 A^2) of eq. 4, the laminar
//! transition flow, the pressure drop dp(q) = R q (|q| + q_t), and the loop equation of valve 9
//! between the chambers (one scalar, piecewise-quadratic, strictly decreasing equation in q_9,
//! solved exactly: [`valve9_flow`]) with its slope.
//!
//! The implicit stage that solves the gas volumes together with this loop is in `stage.rs`; the
//! strut force that uses the flows is [`super::evaluate_with`]; docs/model.md section 4 derives
//! the equations.

use super::StrutParams;

/// Orifice resistance R = rho / (2 Cd^2 A^2) [Pa s^2/m^6] of flow area `area` [m^2] (eq. 4).
pub fn orifice_resistance(rho: f64, cd: f64, area: f64) -> f64 {
    rho / (2.0 * cd * cd * area * area)
}

/// Laminar transition flow q_t = Re_t nu pi d / 4 [m^3/s] of a circular orifice of area `area`.
pub fn transition_flow(re_t: f64, nu: f64, area: f64) -> f64 {
    let d = (4.0 * area / std::f64::consts::PI).sqrt();
    re_t * nu * std::f64::consts::PI * d / 4.0
}

/// Two orifices in series, (R_1, q_t1) and (R_2, q_t2), as one: the drops add at the same
/// flow, R_1 q (|q| + q_t1) + R_2 q (|q| + q_t2) = R q (|q| + q_t) with R = R_1 + R_2 and
/// q_t = (R_1 q_t1 + R_2 q_t2) / R (exactly; (0, 0) for two lossless orifices).
pub fn series(r1: f64, qt1: f64, r2: f64, qt2: f64) -> (f64, f64) {
    let r = r1 + r2;
    if r > 0.0 {
        (r, (r1 * qt1 + r2 * qt2) / r)
    } else {
        (0.0, 0.0)
    }
}

/// The resistance and transition flow of valve 9 at flow area `area` [m^2] of the planar strut
/// for a strut that is its share `k` ([`super::StrutParams::scaled`]): R / k^2 and k q_t of the
/// orifice (eq. 4); closed (infinite resistance, no transition flow) at area 0.
pub fn valve9_orifice(area: f64, rho: f64, cd: f64, nu: f64, re_t: f64, k: f64) -> (f64, f64) {
    if area > 0.0 {
        (orifice_resistance(rho, cd, area) / (k * k), k * transition_flow(re_t, nu, area))
    } else {
        (f64::INFINITY, 0.0)
    }
}

/// Pressure drop dp = R q (|q| + q_t) [Pa] for flow q [m^3/s].
#[inline]
pub fn orifice_dp(r: f64, qt: f64, q: f64) -> f64 {
    r * q * (q.abs() + qt)
}

/// Solve the valve-9 flow q_9 [m^3/s] from the loop equation
/// h(q) = p_A - p_B + dp_A(a1 - q) + dp_B(a2 - q) - dp_9(q) = 0.
/// h is strictly decreasing and quadratic between its breakpoints {0, a1, a2}; the root is found
/// exactly on the bracketing piece, then polished by one Newton step.
pub fn valve9_flow(p: &StrutParams, p_a: f64, p_b: f64, a1: f64, a2: f64) -> f64 {
    let h = |q: f64| {
        p_a - p_b + orifice_dp(p.r_a, p.qt_a, a1 - q) + orifice_dp(p.r_b, p.qt_b, a2 - q)
            - orifice_dp(p.r_9, p.qt_9, q)
    };
    let dh = |q: f64| {
        -(p.r_a * (2.0 * (a1 - q).abs() + p.qt_a)
            + p.r_b * (2.0 * (a2 - q).abs() + p.qt_b)
            + p.r_9 * (2.0 * q.abs() + p.qt_9))
    };
    // the three breakpoints in increasing order (a1 and a2 share the sign of sdot)
    let (b_lo, b_hi) = if a1 <= a2 { (a1, a2) } else { (a2, a1) };
    let bp = if b_lo >= 0.0 { [0.0, b_lo, b_hi] } else if b_hi <= 0.0 { [b_lo, b_hi, 0.0] } else { [b_lo, 0.0, b_hi] };
    // locate the piece: h decreasing, so the root lies after the last breakpoint with h >= 0
    let mut lo = f64::NEG_INFINITY;
    let mut hi = f64::INFINITY;
    for &b in &bp {
        let hb = h(b);
        if hb == 0.0 {
            return b;
        }
        if hb > 0.0 {
            lo = b;
        } else {
            hi = b;
            break;
        }
    }
    // sample point inside the piece fixes the signs of each term
    let mid = if lo.is_finite() && hi.is_finite() {
        0.5 * (lo + hi)
    } else if lo.is_finite() {
        lo + 1.0
    } else {
        hi - 1.0
    };
    let sa = (a1 - mid).signum();
    let sb = (a2 - mid).signum();
    let s9 = mid.signum();
    let c2 = p.r_a * sa + p.r_b * sb - p.r_9 * s9;
    let c1 = -2.0 * p.r_a * sa * a1 - p.r_a * p.qt_a - 2.0 * p.r_b * sb * a2 - p.r_b * p.qt_b - p.r_9 * p.qt_9;
    let c0 = p_a - p_b + p.r_a * (sa * a1 * a1 + p.qt_a * a1) + p.r_b * (sb * a2 * a2 + p.qt_b * a2);
    let in_piece = |q: f64| q >= lo && q <= hi;
    let mut root = f64::NAN;
    if c2.abs() <= 1e-14 * c1.abs().max(1e-300) {
        root = -c0 / c1;
    } else {
        let disc = c1 * c1 - 4.0 * c2 * c0;
        if disc >= 0.0 {
            let sq = disc.sqrt();
            let qq = -0.5 * (c1 + c1.signum() * sq);
            let r1 = qq / c2;
            let r2 = if qq != 0.0 { c0 / qq } else { r1 };
            root = match (in_piece(r1), in_piece(r2)) {
                (true, false) => r1,
                (false, true) => r2,
                (true, true) => if h(r1).abs() <= h(r2).abs() { r1 } else { r2 },
                _ => f64::NAN,
            };
        }
    }
    if !root.is_finite() {
        // fall back to bisection on the bracket (never expected; kept for robustness)
        let (mut a, mut b) = (if lo.is_finite() { lo } else { hi - 1.0 }, if hi.is_finite() { hi } else { lo + 1.0 });
        while h(a) < 0.0 { a -= 2.0 * (b - a).abs().max(1e-12); }
        while h(b) > 0.0 { b += 2.0 * (b - a).abs().max(1e-12); }
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if h(m) > 0.0 { a = m } else { b = m }
        }
        root = 0.5 * (a + b);
    }
    let d = dh(root);
    if d != 0.0 {
        let polished = root - h(root) / d;
        if in_piece(polished) || !(lo.is_finite() || hi.is_finite()) {
            root = polished;
        }
    }
    root
}

/// Slope dh/dq [Pa s/m^3] of the valve-9 loop residual h of [`valve9_flow`] at flow q; h is
/// strictly decreasing, so the slope is negative (the flow rises with p_A - p_B:
/// dq_9/dp_A = -1/(dh/dq)).
#[inline]
pub fn valve9_slope(p: &StrutParams, q: f64, a1: f64, a2: f64) -> f64 {
    -(p.r_a * (2.0 * (a1 - q).abs() + p.qt_a) + p.r_b * (2.0 * (a2 - q).abs() + p.qt_b) + p.r_9 * (2.0 * q.abs() + p.qt_9))
}

#[cfg(test)]
mod tests {
    use super::super::test_params as params;
    use super::super::*;

    #[test]
    fn valve9_flow_satisfies_the_loop_equation() {
        let p = params(std::f64::consts::PI * 0.005f64.powi(2) / 4.0);
        for &(pa, pb, sdot) in &[(1.1e7, 1.1e7, 0.0), (1.2e7, 1.1e7, 0.05), (1.0e7, 1.3e7, -0.2), (1.16e7, 1.16e7, 0.3), (1.1e7, 1.1e7 + 1.0, 1e-6)] {
            let a1 = p.a1 * sdot;
            let a2 = p.a2 * sdot;
            let q = valve9_flow(&p, pa, pb, a1, a2);
            let res = pa - pb + orifice_dp(p.r_a, p.qt_a, a1 - q) + orifice_dp(p.r_b, p.qt_b, a2 - q) - orifice_dp(p.r_9, p.qt_9, q);
            let scale = pa.abs() + pb.abs();
            assert!(res.abs() < 1e-9 * scale, "residual {res} at {pa} {pb} {sdot}");
        }
    }
}
