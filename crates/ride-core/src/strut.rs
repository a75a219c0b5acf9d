//! Hydropneumatic front-axle strut: chambers, orifices, accumulators, seal friction, stops.
//!
//! Compression s > 0 shortens the strut. Chamber 1 (piston side, area A_1) delivers
//! a_1 = A_1 sdot and chamber 2 (rod side, annulus A_2) takes a_2 = A_2 sdot. With incompressible
//! oil the flows q_A (chamber 1 -> accumulator A, valves 5+6), q_B (accumulator B -> chamber 2,
//! valves 7+8) and q_9 (chamber 1 -> chamber 2, valve 9) satisfy q_A + q_9 = a_1 and
//! q_B + q_9 = a_2 (paper eq. 5, corrected). Each orifice drops dp(q) = R q (|q| + q_t) with
//! R = rho / (2 C_d^2 A^2) (eq. 4 solved for dp) plus a laminar part below the transition flow
//! q_t. The loop p_1 - p_2 = dp_9(q_9) closes the system; it is one scalar equation in q_9,
//! piecewise quadratic and strictly decreasing, solved exactly. The gas follows
//! p V^n = p_0 V_0^n (eq. 8 with a polytropic exponent). The strut force pushing chassis and
//! axle apart is F = p_1 A_1 - p_2 A_2 + F_f(sdot) + F_stop(s, sdot) (eq. 3, 12, 13 corrected).

/// Parameters of the strut in SI units.
#[derive(Clone, Copy, Debug)]
pub struct StrutParams {
    pub a1: f64,
    pub a2: f64,
    pub p_a0: f64,
    pub v_a0: f64,
    pub p_b0: f64,
    pub v_b0: f64,
    pub n: f64,
    /// Orifice resistances R = rho / (2 Cd^2 A^2) [Pa s^2 / m^6]; 0 = lossless; r9 = inf closed.
    pub r_a: f64,
    pub r_b: f64,
    pub r_9: f64,
    /// Laminar transition flows [m^3/s].
    pub qt_a: f64,
    pub qt_b: f64,
    pub qt_9: f64,
    pub f_c: f64,
    pub f_s: f64,
    pub v_s: f64,
    pub f_v: f64,
    pub v_eps: f64,
    pub friction: bool,
    /// LuGre bristle model (else the tanh-regularised Stribeck law).
    pub lugre: bool,
    pub sigma0: f64,
    pub sigma1: f64,
    pub travel_c: f64,
    pub travel_e: f64,
    pub k_stop: f64,
    pub c_stop: f64,
}

/// Everything the strut computes at one instant.
#[derive(Clone, Copy, Debug, Default)]
pub struct StrutState {
    pub p_a: f64,
    pub p_b: f64,
    pub p1: f64,
    pub p2: f64,
    pub q_a: f64,
    pub q_b: f64,
    pub q_9: f64,
    pub f_hyd: f64,
    pub f_fric: f64,
    pub f_stop: f64,
    pub force: f64,
    /// Rate of the LuGre bristle deflection [m/s].
    pub dz: f64,
}

/// Orifice resistance R = rho / (2 Cd^2 A^2) [Pa s^2/m^6] of flow area `area` [m^2] (eq. 4).
pub fn orifice_resistance(rho: f64, cd: f64, area: f64) -> f64 {
    rho / (2.0 * cd * cd * area * area)
}

/// Laminar transition flow q_t = Re_t nu pi d / 4 [m^3/s] of a circular orifice of area `area`.
pub fn transition_flow(re_t: f64, nu: f64, area: f64) -> f64 {
    let d = (4.0 * area / std::f64::consts::PI).sqrt();
    re_t * nu * std::f64::consts::PI * d / 4.0
}

/// Pressure drop dp = R q (|q| + q_t) [Pa] for flow q [m^3/s].
#[inline]
pub fn orifice_dp(r: f64, qt: f64, q: f64) -> f64 {
    r * q * (q.abs() + qt)
}

/// Gas pressure [Pa] at volume v [m^3] from the polytropic law p v^n = p0 v0^n (eq. 8).
#[inline]
pub fn gas_pressure(p0: f64, v0: f64, n: f64, v: f64) -> f64 {
    if n == 1.0 {
        p0 * v0 / v
    } else {
        p0 * (v0 / v).powf(n)
    }
}

/// Gas volume [m^3] at pressure p [Pa] (inverse of [`gas_pressure`]).
pub fn gas_volume(p0: f64, v0: f64, n: f64, p: f64) -> f64 {
    v0 * (p0 / p).powf(1.0 / n)
}

/// Energy stored in the gas relative to volume `v_ref` [J]: -integral of p dV from v_ref to v.
pub fn gas_energy(p0: f64, v0: f64, n: f64, v: f64, v_ref: f64) -> f64 {
    let c = p0 * v0.powf(n);
    if n == 1.0 {
        c * (v_ref / v).ln()
    } else {
        c * (v.powf(1.0 - n) - v_ref.powf(1.0 - n)) / (n - 1.0)
    }
}

/// Seal friction F_f(sdot) [N] opposing the compression rate: regularised Stribeck law
/// tanh(sdot/v_eps) [F_c + (F_s - F_c) exp(-(sdot/v_s)^2)] + f_v sdot (eq. 12, corrected).
pub fn seal_friction(p: &StrutParams, sdot: f64) -> f64 {
    if !p.friction {
        return 0.0;
    }
    (sdot / p.v_eps).tanh() * stribeck(p, sdot) + p.f_v * sdot
}

/// Stribeck curve g(v) = F_c + (F_s - F_c) exp(-(v/v_s)^2) [N] (eq. 12).
#[inline]
pub fn stribeck(p: &StrutParams, v: f64) -> f64 {
    let x2 = (v / p.v_s) * (v / p.v_s);
    // beyond x^2 = 708, exp(-x^2) < 3.3e-308 and F_c + (F_s - F_c) exp(-x^2) rounds to F_c to
    // the last bit for any F_c > 0 (with F_s < 1e290 F_c); libm's path near underflow is slow.
    // (F_c = 0 keeps the computed value.)
    if x2 > 708.0 && p.f_c > 0.0 {
        return p.f_c;
    }
    p.f_c + (p.f_s - p.f_c) * (-x2).exp()
}

/// LuGre seal friction (Canudas de Wit et al. 1995): bristle rate
/// dz/dt = v - sigma0 |v| z / g(v), force F = sigma0 z + sigma1 dz/dt + f_v v; in steady
/// sliding F = sgn(v) g(v) + f_v v, the Stribeck law of eq. 12 (corrected). Returns (F, dz/dt).
#[inline]
pub fn lugre_friction(p: &StrutParams, v: f64, z: f64) -> (f64, f64) {
    lugre_friction_dir(p, v, z, direction(v))
}

/// Direction of a strut rate: +1 compressing (v >= 0), -1 extending.
#[inline]
pub fn direction(v: f64) -> f64 {
    if v >= 0.0 { 1.0 } else { -1.0 }
}

/// [`lugre_friction`] with |v| taken as max(`dir` v, 0): the law of the direction `dir` (+1 or
/// -1), continued past a reversal of v without its sliding term (an integrator that locates
/// the reversals holds the direction over a step and evaluates the continuation only in a step
/// it then repeats up to the reversal; continued as `dir` v instead, the sliding term would
/// feed the bristle deflection back at sigma0 |v| / g(v), an unstable continuation); with `dir`
/// = [`direction`] of v it is [`lugre_friction`] (docs/model.md section 8).
#[inline]
pub fn lugre_friction_dir(p: &StrutParams, v: f64, z: f64, dir: f64) -> (f64, f64) {
    if !p.friction {
        return (0.0, 0.0);
    }
    let dz = v - p.sigma0 * (dir * v).max(0.0) * z / stribeck(p, v);
    (p.sigma0 * z + p.sigma1 * dz + p.f_v * v, dz)
}

/// Steady-sliding bristle deflection z = sgn(v) g(v) / sigma0 [m].
pub fn lugre_steady(p: &StrutParams, v: f64) -> f64 {
    if v == 0.0 { 0.0 } else { v.signum() * stribeck(p, v) / p.sigma0 }
}

/// The stop a strut at compression `s` [m] is on: the bump stop beyond the compression travel
/// (s > travel_c), the rebound stop beyond the extension travel (s < -travel_e), or neither.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    Free,
    Bump,
    Rebound,
}

/// The stop engaged at compression `s` [m].
#[inline]
pub fn stop_at(p: &StrutParams, s: f64) -> Stop {
    if s > p.travel_c {
        Stop::Bump
    } else if s < -p.travel_e {
        Stop::Rebound
    } else {
        Stop::Free
    }
}

/// Bump (s > travel_c) and rebound (s < -travel_e) stop force [N], positive pushing apart;
/// a stop pushes, never pulls.
pub fn stop_force(p: &StrutParams, s: f64, sdot: f64) -> f64 {
    stop_force_on(p, s, sdot, stop_at(p, s))
}

/// Force [N] of the stop `stop` at compression `s` and rate `sdot`, whether or not `s` is beyond
/// its travel: the spring-damper law of an engaged stop, clipped so that it never pulls, 0 for
/// [`Stop::Free`]. With `stop` the stop the state is on it is [`stop_force`].
#[inline]
pub fn stop_force_on(p: &StrutParams, s: f64, sdot: f64, stop: Stop) -> f64 {
    match stop {
        Stop::Bump => stop_law(p, s, sdot, stop).max(0.0),
        Stop::Rebound => stop_law(p, s, sdot, stop).min(0.0),
        Stop::Free => 0.0,
    }
}

/// The spring-damper law of the stop `stop` [N], unclipped: k_stop (s - travel_c) + c_stop sdot
/// for the bump stop, k_stop (s + travel_e) + c_stop sdot for the rebound stop, 0 for
/// [`Stop::Free`]. An integrator that locates the switches holds the regime of a step (stop
/// engaged and pushing, or not) and evaluates this law, continued smoothly past the switches,
/// while the stop is held engaged (docs/model.md section 8).
#[inline]
pub fn stop_law(p: &StrutParams, s: f64, sdot: f64, stop: Stop) -> f64 {
    match stop {
        Stop::Bump => p.k_stop * (s - p.travel_c) + p.c_stop * sdot,
        Stop::Rebound => p.k_stop * (s + p.travel_e) + p.c_stop * sdot,
        Stop::Free => 0.0,
    }
}

/// Energy stored in the stops [J].
pub fn stop_energy(p: &StrutParams, s: f64) -> f64 {
    let over = if s > p.travel_c { s - p.travel_c } else if s < -p.travel_e { s + p.travel_e } else { 0.0 };
    0.5 * p.k_stop * over * over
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

/// Implicit stage of the LuGre bristle: z solving z = c + g dz/dt(sdot, z), with the bristle
/// rate dz/dt = v - sigma0 |v| z / g(v) linear in z (see [`lugre_friction`]):
/// z = (c + g v) / (1 + g sigma0 |v| / g(v)) [m], for a stage coefficient g = gamma h [s], with
/// |v| taken as max(`dir` v, 0) ([`lugre_friction_dir`]).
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
/// is left is the loop equation of valve 9 (see [`valve9_flow`]) as one equation in V_A,
/// R(V_A) = p_A - p_B + dp_A(q_A) + dp_B(q_B) - dp_9(q_9) = 0, strictly decreasing (slope
/// -n (p_A/V_A + p_B/V_B) + (dh/dq)/g < 0). Newton's method, safeguarded by bisection on
/// (0, V_A + V_B), solves it to 1e-12 of the total volume from `guess` (a predictor of V_A,
/// e.g. from the previous stage's rates; NaN starts from c_A); no inner solve for q_9 is needed.
/// g = 0 returns (c_A, c_B). `None` when the volumes admit no solution with both positive (a
/// stage far outside the physical range) or g < 0.
pub fn gas_volumes_implicit(p: &StrutParams, sdot: f64, c_a: f64, c_b: f64, g: f64, guess: f64) -> Option<(f64, f64)> {
    let a1 = p.a1 * sdot;
    let a2 = p.a2 * sdot;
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

/// Evaluate the strut at compression `s` [m], rate `sdot` [m/s], gas volumes `v_a`, `v_b` [m^3]
/// and LuGre bristle deflection `z` [m] (ignored by the Stribeck law), on the stop `stop` and in
/// the direction `dir` of the LuGre law: with `held` false the stop force is
/// [`stop_force_on`] (with `stop` = [`stop_at`] of `s` and `dir` = [`direction`] of `sdot`,
/// the strut of the state), with `held` true the regime an integrator holds over a step, the
/// unclipped [`stop_law`] ([`lugre_friction_dir`]).
#[allow(clippy::too_many_arguments)]
pub fn evaluate(p: &StrutParams, s: f64, sdot: f64, v_a: f64, v_b: f64, z: f64, stop: Stop, dir: f64, held: bool) -> StrutState {
    evaluate_with(p, s, sdot, v_a, v_b, z, stop, dir, held, None)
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
/// [`valve9_flow`]) with valve 9 closed or for g below [`STAGE_FLOW_MIN_G`].
#[inline]
pub fn stage_valve9_flow(p: &StrutParams, sdot: f64, c_a: f64, v_a: f64, g: f64) -> Option<f64> {
    if p.r_9.is_finite() && g >= STAGE_FLOW_MIN_G {
        Some(p.a1 * sdot + (v_a - c_a) / g)
    } else {
        None
    }
}

/// [`evaluate`] with the valve-9 flow `q_9` [m^3/s] given when known (an implicit stage has
/// just solved the loop equation for it, [`gas_volumes_implicit`]), else solved from the
/// pressures ([`valve9_flow`]).
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn evaluate_with(p: &StrutParams, s: f64, sdot: f64, v_a: f64, v_b: f64, z: f64, stop: Stop, dir: f64, held: bool, q_9: Option<f64>) -> StrutState {
    let p_a = gas_pressure(p.p_a0, p.v_a0, p.n, v_a);
    let p_b = gas_pressure(p.p_b0, p.v_b0, p.n, v_b);
    let a1 = p.a1 * sdot;
    let a2 = p.a2 * sdot;
    let q_9 = match q_9 {
        Some(q) => q,
        None if p.r_9.is_finite() => valve9_flow(p, p_a, p_b, a1, a2),
        None => 0.0,
    };
    let q_a = a1 - q_9;
    let q_b = a2 - q_9;
    let p1 = p_a + orifice_dp(p.r_a, p.qt_a, q_a);
    let p2 = p_b - orifice_dp(p.r_b, p.qt_b, q_b);
    let f_hyd = p1 * p.a1 - p2 * p.a2;
    let (f_fric, dz) = if p.lugre { lugre_friction_dir(p, sdot, z, dir) } else { (seal_friction(p, sdot), 0.0) };
    let f_stop = if held { stop_law(p, s, sdot, stop) } else { stop_force_on(p, s, sdot, stop) };
    StrutState { p_a, p_b, p1, p2, q_a, q_b, q_9, f_hyd, f_fric, f_stop, force: f_hyd + f_fric + f_stop, dz }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params(a9: f64) -> StrutParams {
        let a1 = std::f64::consts::PI * 0.05f64.powi(2) / 4.0;
        let a2 = std::f64::consts::PI * (0.05f64.powi(2) - 0.032f64.powi(2)) / 4.0;
        let r = orifice_resistance(900.0, 0.7, 4.52e-6);
        StrutParams {
            a1, a2, p_a0: 6e6, v_a0: 5e-4, p_b0: 6e6, v_b0: 5e-4, n: 1.0,
            r_a: r, r_b: r,
            r_9: if a9 > 0.0 { orifice_resistance(900.0, 0.7, a9) } else { f64::INFINITY },
            qt_a: transition_flow(10.0, 32e-6, 4.52e-6), qt_b: transition_flow(10.0, 32e-6, 4.52e-6),
            qt_9: if a9 > 0.0 { transition_flow(10.0, 32e-6, a9) } else { 0.0 },
            f_c: 100.0, f_s: 220.0, v_s: 0.003, f_v: 2.0, v_eps: 1e-3, friction: true,
            lugre: true, sigma0: 1e6, sigma1: 1e3,
            travel_c: 0.045, travel_e: 0.045, k_stop: 2e6, c_stop: 2e3,
        }
    }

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

    #[test]
    fn friction_is_odd_and_bounded() {
        let p = params(0.0);
        for &v in &[1e-5, 1e-3, 0.01, 0.3] {
            assert!((seal_friction(&p, v) + seal_friction(&p, -v)).abs() < 1e-12);
            assert!(seal_friction(&p, v) <= p.f_s + p.f_v * v + 1e-12);
        }
        assert_eq!(seal_friction(&p, 0.0), 0.0);
    }

    #[test]
    fn lugre_steady_sliding_is_the_stribeck_law() {
        let mut p = params(0.0);
        for &v in &[-0.2, -0.004, 1e-4, 0.003, 0.05] {
            let z = lugre_steady(&p, v);
            let (f, dz) = lugre_friction(&p, v, z);
            assert!(dz.abs() < 1e-12 * v.abs().max(1e-3));
            p.lugre = false;
            // the tanh regularisation differs from sgn only for |v| within a few v_eps
            let reference = v.signum() * stribeck(&p, v) + p.f_v * v;
            assert!((f - reference).abs() < 1e-9 * reference.abs(), "{f} vs {reference}");
            p.lugre = true;
        }
    }

    #[test]
    fn gas_energy_is_the_work_of_the_pressure() {
        for &n in &[1.0, 1.4] {
            let (v0, v1) = (3e-4, 2e-4);
            let m = 20000;
            let mut w = 0.0;
            for i in 0..m {
                let v = v0 + (v1 - v0) * (i as f64 + 0.5) / m as f64;
                w -= gas_pressure(6e6, 5e-4, n, v) * (v1 - v0) / m as f64;
            }
            let e = gas_energy(6e6, 5e-4, n, v1, v0);
            assert!((w - e).abs() < 1e-7 * e.abs(), "{w} vs {e}");
        }
    }
}
