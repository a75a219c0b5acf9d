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
//!
//! A chamber whose pressure would fall below the oil's cavitation pressure p_v holds a cavity at
//! p_v instead ([`evaluate_chambers`], `cavity.rs`).
//!
//! Files: the parameters, the state and the strut force ([`evaluate_chambers`], and
//! [`evaluate_with`] with both chambers held full) here; the orifice laws and the valve-9 loop in
//! `orifice.rs`, cavitation in `cavity.rs`, the gas in `gas.rs`, the seal friction in
//! `friction.rs`, the stops in `stop.rs`, the implicit stages of the gas volumes and the bristle
//! in `stage.rs`. Every function takes strut-local quantities (compression, rate, volumes,
//! bristle deflection) and knows nothing of the vehicle; the planar model places the strut
//! between the chassis and the axle (`model/forces.rs`). docs/model.md section 4.

mod cavity;
mod friction;
mod gas;
mod orifice;
mod stage;
mod stop;

pub use cavity::*;
pub use friction::*;
pub use gas::*;
pub use orifice::*;
pub use stage::*;
pub use stop::*;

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
    /// The viscous seal-friction term as eq. 12 prints it, even (f_v |v|), instead of odd
    /// (f_v v; D6): reading.friction = "paper" (docs/model.md section 11).
    pub viscous_even: bool,
    /// LuGre bristle model (else the tanh-regularised Stribeck law).
    pub lugre: bool,
    pub sigma0: f64,
    pub sigma1: f64,
    pub travel_c: f64,
    pub travel_e: f64,
    pub k_stop: f64,
    pub c_stop: f64,
    /// Cavitation pressure of the oil [Pa] (absolute): a chamber does not fall below it
    /// (`cavity.rs`).
    pub p_cav: f64,
    /// Cavity volume [m^3] below which a chamber counts as full ([`CAVITY_CLOSED`] for the
    /// planar strut; a scaled strut's scaled with its volumes, [`StrutParams::scaled`]).
    pub c_closed: f64,
    /// Oil a levelling pump delivers into chamber 1 [m^3/s] (negative: drained to the tank;
    /// 0 without level control): chamber 1's continuity is A_1 sdot + q_in = q_A + q_9, so it
    /// adds to the chamber's displacement rate wherever that enters the circuit.
    pub q_in: f64,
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
    /// Rates of the cavity volumes of chambers 1 and 2 [m^3/s] ([`cavity_rates`]).
    pub dc1: f64,
    pub dc2: f64,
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

/// [`evaluate`] with the valve-9 flow `q_9` [m^3/s] given when known (an implicit stage has
/// just solved the loop equation for it, [`gas_volumes_implicit`]), else solved from the
/// pressures ([`valve9_flow`]); both chambers full (no cavitation: [`evaluate_chambers`] with
/// the chambers held full).
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn evaluate_with(p: &StrutParams, s: f64, sdot: f64, v_a: f64, v_b: f64, z: f64, stop: Stop, dir: f64, held: bool, q_9: Option<f64>) -> StrutState {
    evaluate_chambers(p, s, sdot, v_a, v_b, z, Chambers::held(0.0, 0.0, false, false), stop, dir, held, q_9)
}

/// [`evaluate_with`] with the chambers `ch`: their cavity volumes [m^3] and the regime held
/// (which chambers cavitate) or, with `ch.held` false, the regime of the state
/// ([`chamber_switches`]). A cavitating chamber is at p_v with the flows of
/// [`cavitating_flows`]; `q_9`, when given, is the valve-9 flow of both chambers full.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn evaluate_chambers(p: &StrutParams, s: f64, sdot: f64, v_a: f64, v_b: f64, z: f64, ch: Chambers, stop: Stop, dir: f64, held: bool, q_9: Option<f64>) -> StrutState {
    let h = circuit(p, p.a1 * sdot + p.q_in, p.a2 * sdot, v_a, v_b, ch, q_9);
    let f_hyd = h.p1 * p.a1 - h.p2 * p.a2;
    let (f_fric, f_stop, dz) = seal_and_stop(p, s, sdot, z, stop, dir, held);
    StrutState { p_a: h.p_a, p_b: h.p_b, p1: h.p1, p2: h.p2, q_a: h.q_a, q_b: h.q_b, q_9: h.q_9, f_hyd, f_fric, f_stop, force: f_hyd + f_fric + f_stop, dz, dc1: h.dc1, dc2: h.dc2 }
}

/// The hydraulic circuit of the strut: pressures and flows of its chambers, orifices and
/// accumulators and the rates of the chambers' cavities at the chamber displacement rates `a1`
/// (out of chamber 1) and `a2` (into chamber 2) [m^3/s], gas volumes `v_a`, `v_b` [m^3] and
/// chambers `ch` ([`evaluate_chambers`]), with the valve-9 flow `q_9` of both chambers full
/// given (an implicit stage solved it) or solved from the pressures ([`valve9_flow`]). A single
/// strut has a1 = A_1 sdot and a2 = A_2 sdot ([`evaluate_chambers`]); a circuit whose chambers
/// belong to two cylinders (the cross-connected front axle of the spatial model,
/// docs/model.md section 13) has the rates of each.
#[derive(Clone, Copy, Debug, Default)]
pub struct Circuit {
    pub p_a: f64,
    pub p_b: f64,
    pub p1: f64,
    pub p2: f64,
    pub q_a: f64,
    pub q_b: f64,
    pub q_9: f64,
    /// Rates of the cavity volumes of chambers 1 and 2 [m^3/s] ([`cavity_rates`]).
    pub dc1: f64,
    pub dc2: f64,
}

/// The [`Circuit`] at chamber rates `a1`, `a2` [m^3/s], gas volumes `v_a`, `v_b` [m^3] and
/// chambers `ch`.
#[inline(always)]
pub fn circuit(p: &StrutParams, a1: f64, a2: f64, v_a: f64, v_b: f64, ch: Chambers, q_9: Option<f64>) -> Circuit {
    let p_a = gas_pressure(p.p_a0, p.v_a0, p.n, v_a);
    let p_b = gas_pressure(p.p_b0, p.v_b0, p.n, v_b);
    let q_9 = match q_9 {
        Some(q) => q,
        None if p.r_9.is_finite() => valve9_flow(p, p_a, p_b, a1, a2),
        None => 0.0,
    };
    let q_a = a1 - q_9;
    let q_b = a2 - q_9;
    let p1 = p_a + orifice_dp(p.r_a, p.qt_a, q_a);
    let p2 = p_b - orifice_dp(p.r_b, p.qt_b, q_b);
    // the switching values decide the regime of the state; a held regime needs none
    let (cav1, cav2) = if ch.held {
        (ch.cav1, ch.cav2)
    } else {
        let (g1, g2) = chamber_switches(p, &ch, p_a, p_b, a1, a2, (p1, p2));
        (!(g1 > 0.0), !(g2 > 0.0))
    };
    let (q_a, q_b, q_9, p1, p2) = if cav1 || cav2 { cavitating_flows(p, p_a, p_b, a1, a2, cav1, cav2) } else { (q_a, q_b, q_9, p1, p2) };
    let (dc1, dc2) = cavity_rates(&ch, a1, a2, q_a, q_b, q_9, cav1, cav2);
    Circuit { p_a, p_b, p1, p2, q_a, q_b, q_9, dc1, dc2 }
}

/// Seal friction [N], stop force [N] and bristle rate [m/s] of the strut at compression `s`
/// [m], rate `sdot` [m/s] and bristle deflection `z` [m], on the stop `stop` in the direction
/// `dir` of the LuGre law, held or not ([`evaluate`]).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn seal_and_stop(p: &StrutParams, s: f64, sdot: f64, z: f64, stop: Stop, dir: f64, held: bool) -> (f64, f64, f64) {
    let (f_fric, dz) = if p.lugre { lugre_friction_dir(p, sdot, z, dir) } else { (seal_friction(p, sdot), 0.0) };
    let f_stop = if held { stop_law(p, s, sdot, stop) } else { stop_force_on(p, s, sdot, stop) };
    (f_fric, f_stop, dz)
}

/// The chamber switching values (g1, g2) [Pa] of the state ([`chamber_switches`]: positive
/// while full) at strut rate `sdot` [m/s], gas volumes `v_a`, `v_b` [m^3] and cavity volumes
/// `c1`, `c2` [m^3], without the rest of the strut (the switching functions of a model).
#[inline(always)]
pub fn chamber_switches_at(p: &StrutParams, sdot: f64, v_a: f64, v_b: f64, c1: f64, c2: f64) -> (f64, f64) {
    circuit_switches_at(p, p.a1 * sdot + p.q_in, p.a2 * sdot, v_a, v_b, c1, c2)
}

/// [`chamber_switches_at`] of a circuit at chamber rates `a1`, `a2` [m^3/s] ([`circuit`]).
#[inline(always)]
pub fn circuit_switches_at(p: &StrutParams, a1: f64, a2: f64, v_a: f64, v_b: f64, c1: f64, c2: f64) -> (f64, f64) {
    if !can_cavitate(p) {
        return (1.0, 1.0);
    }
    let p_a = gas_pressure(p.p_a0, p.v_a0, p.n, v_a);
    let p_b = gas_pressure(p.p_b0, p.v_b0, p.n, v_b);
    let ch = Chambers::of_state(c1, c2);
    let full = if c1 > p.c_closed || c2 > p.c_closed {
        (0.0, 0.0) // not used
    } else {
        let q_9 = if p.r_9.is_finite() { valve9_flow(p, p_a, p_b, a1, a2) } else { 0.0 };
        (p_a + orifice_dp(p.r_a, p.qt_a, a1 - q_9), p_b - orifice_dp(p.r_b, p.qt_b, a2 - q_9))
    };
    chamber_switches(p, &ch, p_a, p_b, a1, a2, full)
}

impl StrutParams {
    /// The strut with the proportional valves 5 and 7 of flow areas `area_5`, `area_7` [m^2]
    /// in series with its orifices (valves 5+6 and 7+8 as printed become the throttles 6 and 8;
    /// [`series`]), the valves' resistances and transition flows from the oil `rho` [kg/m^3],
    /// `cd` [-], `nu` [m^2/s], `re_t` [-] with the path factor `path` of the orifice reading,
    /// for a strut that is the share `k` of the planar one ([`StrutParams::scaled`]: the
    /// spatial model's cylinders have k = 1/2, and the areas are the planar strut's). None for
    /// an area of None (that valve absent, fully open).
    #[allow(clippy::too_many_arguments)]
    pub fn with_valves(&self, area_5: Option<f64>, area_7: Option<f64>, rho: f64, cd: f64, nu: f64, re_t: f64, path: f64, k: f64) -> StrutParams {
        let valve = |area: f64| (path * orifice_resistance(rho, cd, area) / (k * k), k * transition_flow(re_t, nu, area));
        let mut p = *self;
        if let Some(a) = area_5 {
            let (r, qt) = valve(a);
            (p.r_a, p.qt_a) = series(self.r_a, self.qt_a, r, qt);
        }
        if let Some(a) = area_7 {
            let (r, qt) = valve(a);
            (p.r_b, p.qt_b) = series(self.r_b, self.qt_b, r, qt);
        }
        p
    }

    /// The strut scaled to carry the share `k` of the load at the same pressures: piston and
    /// rod areas, gas volumes and the transition flows times k, orifice resistances over k^2
    /// (each orifice is k of the original, as k identical copies in parallel carry the flow
    /// at the same pressure drop), seal friction (Coulomb, static, viscous, the LuGre bristle
    /// stiffness and damping), the stops and the cavity volume of a closed chamber times k; the
    /// cavitation pressure is the same. At
    /// equal compression and rate the scaled strut has the same pressures and the share k of
    /// every flow and force (exactly, for k a power of two); the spatial model's two cylinders
    /// are the planar strut with k = 1/2 (docs/model.md section 13).
    pub fn scaled(&self, k: f64) -> StrutParams {
        let k2 = k * k;
        StrutParams {
            a1: self.a1 * k,
            a2: self.a2 * k,
            v_a0: self.v_a0 * k,
            v_b0: self.v_b0 * k,
            r_a: self.r_a / k2,
            r_b: self.r_b / k2,
            r_9: self.r_9 / k2,
            qt_a: self.qt_a * k,
            qt_b: self.qt_b * k,
            qt_9: self.qt_9 * k,
            f_c: self.f_c * k,
            f_s: self.f_s * k,
            f_v: self.f_v * k,
            sigma0: self.sigma0 * k,
            sigma1: self.sigma1 * k,
            k_stop: self.k_stop * k,
            c_stop: self.c_stop * k,
            c_closed: self.c_closed * k,
            q_in: self.q_in * k,
            ..*self
        }
    }
}

/// The strut of the unit tests: 50/32 mm piston and rod, 0.5-L accumulators at 6 MPa, 2.4-mm
/// orifices, valve 9 of area `a9` [m^2] (0: closed).
#[cfg(test)]
fn test_params(a9: f64) -> StrutParams {
    let a1 = std::f64::consts::PI * 0.05f64.powi(2) / 4.0;
    let a2 = std::f64::consts::PI * (0.05f64.powi(2) - 0.032f64.powi(2)) / 4.0;
    let r = orifice_resistance(900.0, 0.7, 4.52e-6);
    StrutParams {
        a1, a2, p_a0: 6e6, v_a0: 5e-4, p_b0: 6e6, v_b0: 5e-4, n: 1.0,
        r_a: r, r_b: r,
        r_9: if a9 > 0.0 { orifice_resistance(900.0, 0.7, a9) } else { f64::INFINITY },
        qt_a: transition_flow(10.0, 32e-6, 4.52e-6), qt_b: transition_flow(10.0, 32e-6, 4.52e-6),
        qt_9: if a9 > 0.0 { transition_flow(10.0, 32e-6, a9) } else { 0.0 },
        f_c: 100.0, f_s: 220.0, v_s: 0.003, f_v: 2.0, v_eps: 1e-3, friction: true, viscous_even: false,
        lugre: true, sigma0: 1e6, sigma1: 1e3,
        travel_c: 0.045, travel_e: 0.045, k_stop: 2e6, c_stop: 2e3, p_cav: 5e3, c_closed: CAVITY_CLOSED, q_in: 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_half_strut_has_the_same_pressures_and_half_the_forces_and_flows() {
        for a9 in [0.0, std::f64::consts::PI * 0.003f64.powi(2) / 4.0] {
            let p = test_params(a9);
            let h = p.scaled(0.5);
            for &(s, sdot, va, vb, z) in &[(0.0, 0.0, 2.6e-4, 2.6e-4, 0.0), (0.01, 0.12, 2.4e-4, 2.7e-4, 1e-4), (-0.05, -0.3, 2.9e-4, 2.3e-4, -2e-4), (0.047, 0.02, 2.2e-4, 2.9e-4, 5e-5)] {
                let full = evaluate(&p, s, sdot, va, vb, z, stop_at(&p, s), direction(sdot), false);
                let half = evaluate(&h, s, sdot, 0.5 * va, 0.5 * vb, z, stop_at(&h, s), direction(sdot), false);
                assert_eq!((half.p_a, half.p_b, half.p1, half.p2), (full.p_a, full.p_b, full.p1, full.p2));
                assert_eq!((2.0 * half.q_a, 2.0 * half.q_b, 2.0 * half.q_9), (full.q_a, full.q_b, full.q_9));
                assert_eq!((2.0 * half.f_hyd, 2.0 * half.f_fric, 2.0 * half.f_stop, 2.0 * half.force), (full.f_hyd, full.f_fric, full.f_stop, full.force));
                assert_eq!(half.dz, full.dz);
            }
        }
    }
}
