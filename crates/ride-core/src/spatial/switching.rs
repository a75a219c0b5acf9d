//! Switching functions and regimes of the spatial model: per tyre its spring force and its
//! spring-damper force (in contact while both are positive), per cylinder its travel beyond the
//! compression and extension travels, its rate (the direction of the LuGre law) and its stop
//! laws, per circuit its two chambers (full while positive: cavitation, `elements/strut/cavity.rs`).
//! The same functions as the planar model's (`model/switching.rs`), per wheel, per cylinder and
//! per circuit; the solver locates them (`solver/events.rs`; docs/model.md section 8).

use super::{SpatialModel, ModelError, Y_C1, Y_C2, Y_VA, Y_VB};
use crate::elements::strut::{circuit_switches_at, direction, stop_law, Chambers, Stop};

/// Number of switching functions: 2 per tyre, 5 per cylinder, 2 per circuit.
pub const NSW: usize = 22;

/// Regime bit of tyre i's spring force positive (in contact), i in FL, FR, RL, RR.
pub const fn tyre_bit(i: usize) -> u32 {
    1 << i
}
/// Regime bit of tyre i's spring-damper force positive (pushing).
pub const fn pushing_bit(i: usize) -> u32 {
    1 << (4 + i)
}
/// Regime bits of cylinder j (L = 0, R = 1): beyond the compression travel, beyond the
/// extension travel, compressing, the bump stop pushing, the rebound stop pushing.
pub const fn cyl_bits(j: usize) -> [u32; 5] {
    let b = 8 + 5 * j;
    [1 << b, 1 << (b + 1), 1 << (b + 2), 1 << (b + 3), 1 << (b + 4)]
}

/// Regime bits of circuit j (L = 0, R = 1): its chamber 1 full, its chamber 2 full.
pub const fn chamber_bits(j: usize) -> [u32; 2] {
    let b = 18 + 2 * j;
    [1 << b, 1 << (b + 1)]
}

/// The part of a regime that selects the force laws: each tyre in contact with both its bits,
/// each stop engaged with both of its bits, the LuGre direction of each cylinder and each
/// circuit's chambers full.
pub fn effective_regime(r: u32) -> u32 {
    let both = |a: u32, b: u32| (r & (a | b) == (a | b)) as u32;
    let mut e = 0;
    for i in 0..4 {
        e |= both(tyre_bit(i), pushing_bit(i)) << i;
    }
    for j in 0..2 {
        let [c, x, d, bp, rp] = cyl_bits(j);
        let base = 4 + 3 * j;
        e |= both(c, bp) << base | both(x, rp) << (base + 1) | ((r & d != 0) as u32) << (base + 2);
    }
    for j in 0..2 {
        let [f1, f2] = chamber_bits(j);
        e |= ((r & f1 != 0) as u32) << (10 + 2 * j) | ((r & f2 != 0) as u32) << (11 + 2 * j);
    }
    e
}

/// Circuit j's chambers at the state y: their cavity volumes and, in a held regime `lock`,
/// which are held cavitating (their full bits clear).
#[inline(always)]
pub(super) fn chambers(y: &[f64], lock: Option<u32>, j: usize) -> Chambers {
    match lock {
        Some(r) => {
            let [f1, f2] = chamber_bits(j);
            Chambers::held(y[Y_C1[j]], y[Y_C2[j]], r & f1 == 0, r & f2 == 0)
        }
        None => Chambers::of_state(y[Y_C1[j]], y[Y_C2[j]]),
    }
}

/// Whether tyre i carries load in the held regime `r`.
#[inline(always)]
pub(super) fn held_contact(r: u32, i: usize) -> bool {
    let b = tyre_bit(i) | pushing_bit(i);
    r & b == b
}

/// The stop the held regime `r` keeps cylinder j on.
#[inline(always)]
pub(super) fn held_stop(r: u32, j: usize) -> Stop {
    let [c, x, _, bp, rp] = cyl_bits(j);
    if r & (c | bp) == (c | bp) {
        Stop::Bump
    } else if r & (x | rp) == (x | rp) {
        Stop::Rebound
    } else {
        Stop::Free
    }
}

/// Direction of cylinder j's LuGre law: the one held in `lock`, else its rate's.
#[inline(always)]
pub(super) fn lugre_direction(lock: Option<u32>, j: usize, sdot: f64) -> f64 {
    match lock {
        Some(r) => if r & cyl_bits(j)[2] != 0 { 1.0 } else { -1.0 },
        None => direction(sdot),
    }
}

impl SpatialModel {
    /// The switching functions at (t, y) into `g` ([`NSW`] values): the spring forces of the
    /// tyres FL, FR, RL, RR [N], their spring-damper forces [N], then per cylinder (L, R)
    /// s - s_c, -s_e - s [m], the rate [m/s] (LuGre only, else -1), the bump-stop law and minus
    /// the rebound-stop law [N], then per circuit (L, R) its chambers 1 and 2 [Pa], positive
    /// while full ([`circuit_switches_at`]); -1 for the elements the configuration lacks, +1 for
    /// a linear tyre's (the reading of eq. 2 and 19: it never lifts off).
    pub fn switching(&self, t: f64, y: &[f64], road: &crate::road::WheelTracks, g: &mut [f64]) -> Result<(), ModelError> {
        let l = self.lean(t, y, road);
        let cham = self.chamber_values(y, &l.sdot);
        self.switch_values(&l.spring, &l.law, &l.s, &l.sdot, &cham, g);
        if !g[..NSW].iter().all(|v| v.is_finite()) {
            return Err(ModelError { message: "non-finite switching function".into(), quantity: "regime".into() });
        }
        Ok(())
    }

    /// The chambers' switching values (g1, g2) [Pa] of each circuit at the state y with the
    /// cylinder rates `sdot` [m/s] (each circuit's chamber 1 on a cylinder's piston side, its
    /// chamber 2 on the rod side of the same or, cross-connected, the other cylinder); -1
    /// without the front suspension.
    #[inline(always)]
    pub(super) fn chamber_values(&self, y: &[f64], sdot: &[f64; 2]) -> [(f64, f64); 2] {
        let c = &self.cfg;
        if !c.c.sw.front_suspension {
            return [(-1.0, -1.0); 2];
        }
        let cross = c.ssw.cross_connected;
        core::array::from_fn(|j| {
            let p = &c.circuit[j];
            let rod = if cross { 1 - j } else { j };
            circuit_switches_at(p, p.a1 * sdot[j] + p.q_in, p.a2 * sdot[rod], y[Y_VA[j]], y[Y_VB[j]], y[Y_C1[j]], y[Y_C2[j]])
        })
    }

    /// The switching functions from the tyre spring and spring-damper forces [N], the
    /// cylinders' compressions [m] and rates [m/s] and the chambers' values [Pa].
    #[inline(always)]
    pub(super) fn switch_values(&self, spring: &[f64; 4], law: &[f64; 4], s: &[f64; 2], sdot: &[f64; 2], cham: &[(f64, f64); 2], g: &mut [f64]) {
        let c = &self.cfg;
        let p = &c.strut;
        if c.c.tyre_linear {
            // a linear tyre never leaves the ground: its regime does not switch
            g[..8].fill(1.0);
        } else {
            g[..4].copy_from_slice(spring);
            g[4..8].copy_from_slice(law);
        }
        for j in 0..2 {
            let b = 8 + 5 * j;
            if c.c.sw.front_suspension {
                g[b] = s[j] - p.travel_c;
                g[b + 1] = -p.travel_e - s[j];
                g[b + 2] = if c.c.sw.friction && c.c.sw.lugre { if sdot[j] == 0.0 { f64::MIN_POSITIVE } else { sdot[j] } } else { -1.0 };
                g[b + 3] = stop_law(p, s[j], sdot[j], Stop::Bump);
                g[b + 4] = -stop_law(p, s[j], sdot[j], Stop::Rebound);
            } else {
                g[b..b + 5].fill(-1.0);
            }
            (g[18 + 2 * j], g[19 + 2 * j]) = cham[j];
        }
    }
}
