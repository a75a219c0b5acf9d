//! Control laws of a semi-active damper: from the sensor signals of one control update to the
//! damping coefficient the valves should give, within [c_min, c_max] (a semi-active damper only
//! dissipates: it cannot push where its relative velocity does not let it).
//!
//! - Passive: a fixed valve command.
//! - Skyhook (Karnopp, Crosby and Harwood, "Vibration control using semi-active force
//!   generators", J. Eng. Ind. 96, 1974): the force -c_sky v_body of a damper to the sky,
//!   realised where v_body v_rel > 0 with c = c_sky v_body / v_rel (continuous) or c_max
//!   (on-off), else c_min.
//! - Groundhook (Valasek, Novak, Sika and Vaculin, "Extended ground-hook - new concept of
//!   semi-active control of truck's suspension", Vehicle System Dynamics 27, 1997): the force
//!   -c_gnd v_axle on the axle, realised where -v_axle v_rel > 0 with c = -c_gnd v_axle / v_rel
//!   or c_max, else c_min: road holding.
//! - Hybrid (Ahmadian, Song and Reichert, "No-jerk skyhook control methods for semiactive
//!   suspensions", J. Vib. Acoust. 126, 2004; Goncalves and Ahmadian 2003): alpha times the
//!   skyhook demand plus (1 - alpha) times the groundhook demand, each 0 where it is not
//!   realised, with one gain c_h, then limited.
//! - Acceleration-driven damping, ADD (Savaresi, Silani and Bittanti, "Acceleration-Driven-
//!   Damper (ADD): an optimal control algorithm for comfort-oriented semiactive suspensions",
//!   J. Dyn. Sys., Meas., Control 127, 2005): c_max where a_body v_rel > 0, else c_min.
//!
//! Sign conventions: [`super`] (velocities positive up, v_rel = v_body - v_axle).

/// The signals of one control update, as the sensors read them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Signals {
    /// Absolute vertical velocity of the chassis at the axle [m/s].
    pub v_body: f64,
    /// Absolute vertical velocity of the axle [m/s].
    pub v_axle: f64,
    /// v_body - v_axle [m/s] (the strut's extension rate).
    pub v_rel: f64,
    /// Absolute vertical acceleration of the chassis at the axle [m/s^2].
    pub a_body: f64,
}

/// A damping law and its gains [N s/m].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Law {
    /// The valves held at `command` in [0, 1].
    Passive { command: f64 },
    /// Skyhook of gain `c_sky`; `on_off` switches between c_min and c_max.
    Skyhook { c_sky: f64, on_off: bool },
    /// Groundhook of gain `c_gnd`.
    Groundhook { c_gnd: f64, on_off: bool },
    /// Hybrid of gain `c_h` and skyhook share `alpha` in [0, 1].
    Hybrid { c_h: f64, alpha: f64, on_off: bool },
    /// Acceleration-driven damping.
    Add,
}

/// The demanded damping coefficient [N s/m] of `law` at the signals `s`, within
/// [`c_min`, `c_max`]; None for [`Law::Passive`] (no demand: a fixed command).
pub fn damping_demand(law: &Law, s: &Signals, c_min: f64, c_max: f64) -> Option<f64> {
    let limit = |c: f64| if c.is_nan() { c_min } else { c.clamp(c_min, c_max) };
    // the damping num / v_rel that gives the demanded force num at the rate v_rel (of the same
    // sign where realised), found without dividing by a rate near zero: c_max where a damper
    // cannot give the force at that rate, 0 where no force is demanded (a gain of 0: the
    // valves open, whatever round-off the signals carry at rest)
    let ratio = |num: f64| {
        let (f, v) = (num.abs(), s.v_rel.abs());
        if f >= c_max * v {
            if f > 0.0 { c_max } else { 0.0 }
        } else {
            f / v
        }
    };
    match *law {
        Law::Passive { .. } => None,
        Law::Skyhook { c_sky, on_off } => Some(if s.v_body * s.v_rel > 0.0 {
            if on_off { c_max } else { limit(ratio(c_sky * s.v_body)) }
        } else {
            c_min
        }),
        Law::Groundhook { c_gnd, on_off } => Some(if -s.v_axle * s.v_rel > 0.0 {
            if on_off { c_max } else { limit(ratio(-c_gnd * s.v_axle)) }
        } else {
            c_min
        }),
        Law::Hybrid { c_h, alpha, on_off } => {
            let sky = if s.v_body * s.v_rel > 0.0 { if on_off { c_max } else { ratio(c_h * s.v_body).max(0.0) } } else { 0.0 };
            let gnd = if -s.v_axle * s.v_rel > 0.0 { if on_off { c_max } else { ratio(-c_h * s.v_axle).max(0.0) } } else { 0.0 };
            Some(limit(alpha * sky + (1.0 - alpha) * gnd))
        }
        Law::Add => Some(if s.a_body * s.v_rel > 0.0 { c_max } else { c_min }),
    }
}

/// Resolution of [`command_for_damping`] in the command [-]: far below any valve's.
pub const COMMAND_TOL: f64 = 1e-7;

/// The valve command u in [0, 1] at which the damping `damping(u)` [N s/m] of a strut (strictly
/// decreasing in u: a larger area damps less) equals `demand`: u = 0 where the demand is at or
/// above damping(0) = `c_max`, 1 where at or below damping(1) = `c_min`, else the root to
/// [`COMMAND_TOL`] by regula falsi (Illinois) on [0, 1], which a monotone damping law brings
/// there in a few evaluations.
pub fn command_for_damping<F: Fn(f64) -> f64>(damping: F, demand: f64, c_min: f64, c_max: f64) -> f64 {
    if !(demand < c_max) {
        return 0.0;
    }
    if !(demand > c_min) {
        return 1.0;
    }
    // f(u) = damping(u) - demand: positive at 0, negative at 1
    let (mut a, mut fa, mut b, mut fb) = (0.0f64, c_max - demand, 1.0f64, c_min - demand);
    let mut side = 0i8;
    for _ in 0..100 {
        let m = (a * fb - b * fa) / (fb - fa);
        let fm = damping(m) - demand;
        if fm > 0.0 {
            (a, fa) = (m, fm);
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        } else {
            (b, fb) = (m, fm);
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        }
        if b - a < COMMAND_TOL || fm == 0.0 {
            return m;
        }
    }
    0.5 * (a + b)
}

/// The linear damping [N s/m] an orifice of resistance R = rho / (2 C_d^2 A^2) and transition
/// flow q_t gives a piston of area `piston` [m^2] at the rate `rate` [m/s]: the force A dp over
/// the rate, with dp = R q (|q| + q_t) at q = A v, so c = A^2 R (A |v| + q_t) (the equivalent
/// coefficient of the strut's orifice law at that rate, docs/model.md section 4).
#[inline]
pub fn orifice_damping(piston: f64, resistance: f64, transition_flow: f64, rate: f64) -> f64 {
    piston * piston * resistance * (piston * rate.abs() + transition_flow)
}

#[cfg(test)]
mod tests {
    use super::*;

    const C: (f64, f64) = (500.0, 8000.0);

    fn sig(v_body: f64, v_axle: f64) -> Signals {
        Signals { v_body, v_axle, v_rel: v_body - v_axle, a_body: 0.0 }
    }

    #[test]
    fn skyhook_gives_the_sky_force_where_a_damper_can() {
        let law = Law::Skyhook { c_sky: 3000.0, on_off: false };
        // body up, strut extending faster: realisable, c v_rel = c_sky v_body
        let s = sig(0.2, -0.1);
        let c = damping_demand(&law, &s, C.0, C.1).unwrap();
        assert!((c * s.v_rel - 3000.0 * 0.2).abs() < 1e-9);
        // body up, strut compressing: a damper would push the body up; the least damping
        assert_eq!(damping_demand(&law, &sig(0.2, 0.5), C.0, C.1), Some(C.0));
        // the demand is limited to the damper's range
        assert_eq!(damping_demand(&law, &sig(0.2, 0.19), C.0, C.1), Some(C.1));
        let on_off = Law::Skyhook { c_sky: 3000.0, on_off: true };
        assert_eq!(damping_demand(&on_off, &s, C.0, C.1), Some(C.1));
        assert_eq!(damping_demand(&on_off, &sig(0.2, 0.5), C.0, C.1), Some(C.0));
    }

    #[test]
    fn groundhook_holds_the_axle_and_hybrid_spans_both() {
        let g = Law::Groundhook { c_gnd: 2000.0, on_off: false };
        // axle down, strut extending: realisable, the damper pulls the axle up with c v_rel
        let s = sig(0.1, -0.2);
        let c = damping_demand(&g, &s, C.0, C.1).unwrap();
        assert!((c * s.v_rel - 2000.0 * 0.2).abs() < 1e-9);
        assert_eq!(damping_demand(&g, &sig(0.1, 0.05), C.0, C.1), Some(C.0));
        // hybrid at alpha = 1 is skyhook, at 0 groundhook (same gain), where each is realised
        for s in [sig(0.2, -0.1), sig(0.1, -0.2), sig(-0.3, 0.1), sig(0.05, 0.2)] {
            let sky = damping_demand(&Law::Skyhook { c_sky: 2500.0, on_off: false }, &s, C.0, C.1).unwrap();
            let gnd = damping_demand(&Law::Groundhook { c_gnd: 2500.0, on_off: false }, &s, C.0, C.1).unwrap();
            let h1 = damping_demand(&Law::Hybrid { c_h: 2500.0, alpha: 1.0, on_off: false }, &s, C.0, C.1).unwrap();
            let h0 = damping_demand(&Law::Hybrid { c_h: 2500.0, alpha: 0.0, on_off: false }, &s, C.0, C.1).unwrap();
            assert!((h1 - sky).abs() < 1e-9 && (h0 - gnd).abs() < 1e-9, "{s:?}");
        }
    }

    #[test]
    fn a_demand_at_a_rate_near_zero_is_the_force_over_the_rate() {
        // reference: the demand's definition, gain v_body / v_rel within [c_min, c_max]: at a
        // rate of round-off a gain of 0 demands nothing (the valves open) and any other gain
        // more than a damper gives (c_max); no division by the rate
        let (c_min, c_max) = (1e3, 1e5);
        let rest = Signals { v_body: 1e-17, v_axle: 0.0, v_rel: 1e-17, a_body: 0.0 };
        let zero = Law::Skyhook { c_sky: 0.0, on_off: false };
        assert_eq!(damping_demand(&zero, &rest, c_min, c_max), Some(c_min));
        let sky = Law::Skyhook { c_sky: 4e3, on_off: false };
        let slow = Signals { v_body: 0.1, v_axle: 0.1, v_rel: 1e-12, a_body: 0.0 };
        assert_eq!(damping_demand(&sky, &slow, c_min, c_max), Some(c_max));
        let s = Signals { v_body: 0.1, v_axle: 0.05, v_rel: 0.05, a_body: 0.0 };
        assert_eq!(damping_demand(&sky, &s, c_min, c_max), Some(4e3 * 0.1 / 0.05));
        let gnd = Law::Groundhook { c_gnd: 0.0, on_off: false };
        let g = Signals { v_body: 0.0, v_axle: -1e-17, v_rel: 1e-17, a_body: 0.0 };
        assert_eq!(damping_demand(&gnd, &g, c_min, c_max), Some(c_min));
    }

    #[test]
    fn add_switches_on_the_body_acceleration_and_passive_demands_nothing() {
        let s = Signals { v_body: 0.0, v_axle: -0.1, v_rel: 0.1, a_body: 2.0 };
        assert_eq!(damping_demand(&Law::Add, &s, C.0, C.1), Some(C.1));
        let s = Signals { a_body: -2.0, ..s };
        assert_eq!(damping_demand(&Law::Add, &s, C.0, C.1), Some(C.0));
        assert_eq!(damping_demand(&Law::Passive { command: 0.4 }, &s, C.0, C.1), None);
    }

    #[test]
    fn the_command_inverts_the_strut_damping() {
        // c(u) of an orifice whose area runs 1-9 mm^2 with u (the law of orifice_damping)
        let (piston, rho, cd) = (1.96e-3, 870.0, 0.7);
        let c = |u: f64| {
            let a = 1e-6 + u * 8e-6;
            orifice_damping(piston, rho / (2.0 * cd * cd * a * a), 1e-6, 0.05)
        };
        let (c_min, c_max) = (c(1.0), c(0.0));
        for u in [0.013, 0.5, 0.77, 0.999] {
            let got = command_for_damping(c, c(u), c_min, c_max);
            assert!((got - u).abs() < 1e-6, "{u}: {got}");
        }
        assert_eq!(command_for_damping(c, c_max, c_min, c_max), 0.0);
        assert_eq!(command_for_damping(c, 1e12, c_min, c_max), 0.0);
        assert_eq!(command_for_damping(c, 0.0, c_min, c_max), 1.0);
        // few evaluations: the law's cost at every update
        let n = std::cell::Cell::new(0);
        let counted = |u: f64| {
            n.set(n.get() + 1);
            c(u)
        };
        command_for_damping(counted, c(0.3), c_min, c_max);
        assert!(n.get() <= 12, "{} evaluations", n.get());
        // the linear damping of the quadratic law: F / v with F = A dp, dp = R q (|q| + q_t)
        let (r, qt, v) = (3.0e12, 2e-6, 0.08);
        let q = piston * v;
        assert!((orifice_damping(piston, r, qt, v) * v - piston * r * q * (q.abs() + qt)).abs() < 1e-6);
    }
}
