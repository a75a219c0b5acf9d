//! The assembled model: state vector, equations of motion, outputs and energy.
//!
//! State y (NY = 20): generalised coordinates q (8) = x_b, z_b, phi_b, z_e, z_c, phi_c, z_d,
//! psi_1, their rates (8), the gas volumes V_A, V_B of the accumulators and the deflections
//! e_f, e_r of the longitudinal tyre springs. All displacements are measured from the static
//! equilibrium; pitch angles are positive nose-down. The equations of motion are
//! M(q) qddot = Q(q, qdot, t) - sum_i J_i^T M_i gamma_i (velocity transformation of the bodies;
//! docs/model.md, section "Equations of motion").

use crate::config::{Config, ConfigError, Switches};
use crate::fourbar::HitchPose;
use crate::kinematics::*;
use crate::mass::TreeMass;
use crate::road::RoadInput;
use crate::solver::events::regime_of;
use crate::strut::{direction, evaluate_with as strut_eval, gas_energy, gas_volume, gas_volumes_implicit, lugre_implicit, stage_valve9_flow, stop_at, stop_energy, Stop, StrutState};
use crate::vec2::{dot, norm, scale, sub, V2};

pub const NY: usize = 21;
/// Largest |lambda h| allowed on the real axis for the explicit method (DOPRI5 is stable to
/// 3.3; closer to that edge the error estimate is noisy and the tolerance-halving study fails).
pub const STABILITY_FACTOR: f64 = 2.0;
pub const Y_Z: usize = 20;
pub const Y_VA: usize = 16;
pub const Y_VB: usize = 17;
pub const Y_EF: usize = 18;
pub const Y_ER: usize = 19;

pub const STATE_NAMES: [&str; NY] = [
    "chassis_x", "chassis_z", "chassis_pitch", "axle_z", "cabin_z", "cabin_pitch", "driver_z", "lower_link_angle",
    "chassis_vel_x", "chassis_vel_z", "chassis_vel_pitch", "axle_vel_z", "cabin_vel_z", "cabin_vel_pitch",
    "driver_vel_z", "lower_link_rate", "accumulator_a_volume", "accumulator_b_volume",
    "front_tyre_longitudinal_deflection", "rear_tyre_longitudinal_deflection", "strut_bristle_deflection",
];

pub use crate::outputs::CHANNELS;

/// Static forces of the elements at the equilibrium [N].
#[derive(Clone, Copy, Debug, Default)]
pub struct Preloads {
    pub tyre_front: f64,
    pub tyre_rear: f64,
    pub mount_front: f64,
    pub mount_rear: f64,
    pub seat: f64,
    pub strut: f64,
    pub lift: f64,
}

/// Static state of the strut.
#[derive(Clone, Copy, Debug, Default)]
pub struct StrutStatic {
    pub pressure: f64,
    pub v_a: f64,
    pub v_b: f64,
}

/// Every body, point and force at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Kin {
    pub chassis: Frame,
    pub axle: Point,
    pub strut_top: Point,
    /// Tyre contacts: located on the chassis (lever arms from its origin); the front one moves
    /// vertically with the axle when the front suspension is on.
    pub front_contact: Loc,
    pub rear_contact: Loc,
    pub cabin: Frame,
    /// The seat base on the cabin floor, and the driver guided horizontally by it.
    pub seat_point: Loc,
    pub driver: Point,
    /// Silent-block ends: on the chassis (lo) and on the cabin (hi).
    pub mount_f_lo: Loc,
    pub mount_f_hi: Loc,
    pub mount_r_lo: Loc,
    pub mount_r_hi: Loc,
    /// Lower link, upper link, implement, lift-rod point E on the lower link, lift-arm point F
    /// on the chassis.
    pub hitch: Option<(Frame, Frame, Frame, Loc, Loc)>,
    pub hitch_failed: bool,
}

#[derive(Clone, Copy, Debug, Default)]
pub struct Forces {
    pub tyre_front: f64,
    pub tyre_rear: f64,
    pub fx_front: f64,
    pub fx_rear: f64,
    pub mount_front: f64,
    pub mount_rear: f64,
    pub seat: f64,
    /// Lift-rod tension [N] and its direction on E (unit vector from E to F).
    pub lift: f64,
    pub lift_dir: V2,
    pub strut: StrutState,
    pub s: f64,
    pub sdot: f64,
    /// The regime the forces were evaluated in ([`REGIME_FRONT_TYRE`], ...: the signs of the
    /// switching functions, [`Model::switching`]; the held one when given): where it changes
    /// the forces may jump (a tyre landing, a stop engaging with its damper term) or kink.
    pub regime: u32,
}

/// Tyre spring and spring-damper forces [N], strut compression [m] and rate [m/s]
/// ([`Model::contact_and_strut`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct ContactStrut {
    pub spring_f: f64,
    pub law_f: f64,
    pub spring_r: f64,
    pub law_r: f64,
    pub s: f64,
    pub sdot: f64,
}

/// Number of switching functions ([`Model::switching`]).
pub const NSW: usize = 9;

/// [`Forces::regime`] bits, one per switching function ([`Model::switching`]): front tyre spring
/// force positive (the tyre touches the ground).
pub const REGIME_FRONT_TYRE: u32 = 1;
/// Rear tyre spring force positive.
pub const REGIME_REAR_TYRE: u32 = 1 << 1;
/// Strut beyond its compression travel (on the bump stop).
pub const REGIME_STOP_COMPRESSION: u32 = 1 << 2;
/// Strut beyond its extension travel (on the rebound stop).
pub const REGIME_STOP_EXTENSION: u32 = 1 << 3;
/// Strut compressing (its rate positive; sets |sdot| in the LuGre friction law).
pub const REGIME_COMPRESSING: u32 = 1 << 4;
/// Front tyre spring-damper force positive (the tyre pushes; with the spring force positive,
/// it carries load).
pub const REGIME_FRONT_PUSHING: u32 = 1 << 5;
/// Rear tyre spring-damper force positive.
pub const REGIME_REAR_PUSHING: u32 = 1 << 6;
/// Bump-stop spring-damper force positive (with the strut beyond its travel, the stop pushes).
pub const REGIME_BUMP_PUSHING: u32 = 1 << 7;
/// Rebound-stop spring-damper force negative (with the strut beyond its extension travel, the
/// stop holds it back).
pub const REGIME_REBOUND_PUSHING: u32 = 1 << 8;

/// The part of a regime ([`Forces::regime`] bits) that selects the force laws
/// ([`Model::forces_in`]): each tyre carries load with both its bits set, a stop with both of
/// its bits, and the direction of the LuGre law.
pub fn effective_regime(r: u32) -> u32 {
    let both = |a: u32, b: u32| r & (a | b) == (a | b);
    (both(REGIME_FRONT_TYRE, REGIME_FRONT_PUSHING) as u32)
        | (both(REGIME_REAR_TYRE, REGIME_REAR_PUSHING) as u32) << 1
        | (both(REGIME_STOP_COMPRESSION, REGIME_BUMP_PUSHING) as u32) << 2
        | (both(REGIME_STOP_EXTENSION, REGIME_REBOUND_PUSHING) as u32) << 3
        | ((r & REGIME_COMPRESSING != 0) as u32) << 4
}


#[derive(Clone, Debug)]
pub struct ModelError {
    pub message: String,
    pub quantity: String,
}

#[derive(Clone)]
pub struct Model {
    pub cfg: Config,
    pub pre: Preloads,
    pub strut_static: StrutStatic,
    active: [bool; NQ],
    design: Option<Kin>,
}

/// Generalised force [N, N m] of the force `f` acting at lever arm `arm` of `frame`.
fn force_row(frame: &Frame, arm: V2, f: V2) -> Row {
    let mut w = Wrench::default();
    w.add(arm, f);
    let mut q = [0.0; NQ];
    w.apply(frame, &mut q);
    q
}

impl Model {
    /// Assemble the model and solve the static equilibrium (element preloads, gas state).
    pub fn new(cfg: Config) -> Result<Model, ConfigError> {
        let sw = cfg.sw;
        let mut active = [false; NQ];
        active[QX] = true;
        active[QZ] = true;
        active[QPHI] = true;
        active[QZD] = true;
        active[QZE] = sw.front_suspension;
        active[QZC] = sw.cabin_suspension;
        active[QPHIC] = sw.cabin_suspension;
        active[QPSI] = sw.implement;
        let mut model = Model { cfg, pre: Preloads::default(), strut_static: StrutStatic::default(), active, design: None };
        let zero = [0.0; NY];
        let kin = model.kinematics(&zero).map_err(|e| ConfigError(e.message))?;
        model.design = Some(kin);
        model.solve_preloads(&kin)?;
        Ok(model)
    }

    pub fn switches(&self) -> Switches {
        self.cfg.sw
    }

    /// Initial state: the static equilibrium.
    pub fn initial_state(&self) -> [f64; NY] {
        let mut y = [0.0; NY];
        y[Y_VA] = self.strut_static.v_a;
        y[Y_VB] = self.strut_static.v_b;
        y
    }

    /// Positions, velocities, Jacobians and convective accelerations of everything.
    #[inline(always)]
    pub fn kinematics(&self, y: &[f64]) -> Result<Kin, ModelError> {
        let k = self.kin(y);
        if k.hitch_failed {
            return Err(self.hitch_error(y));
        }
        Ok(k)
    }

    #[cold]
    pub(crate) fn hitch_error(&self, y: &[f64]) -> ModelError {
        ModelError {
            message: format!("hitch: the links cannot close at lower-link rotation {:.4} rad", y[QPSI]),
            quantity: "lower_link_angle".into(),
        }
    }

    /// The kinematics by value (no Result wrapper, so it is built in place); a hitch that cannot
    /// close sets `hitch_failed`.
    #[inline(always)]
    pub(crate) fn kin(&self, y: &[f64]) -> Kin {
        let c = &self.cfg;
        let sw = c.sw;
        let q = &y[0..NQ];
        let qd = &y[NQ..2 * NQ];
        let chassis = chassis_frame(q, qd, [0.0, 0.0]);
        let hub = chassis.point(c.p_front_hub);
        let fc = chassis.locate(c.p_front_contact);
        let (axle, front_contact) = if sw.front_suspension {
            let axle = guided_point(&hub.guide(), QZE, c.p_front_hub[1], q, qd);
            let mut contact = fc;
            contact.r[1] = axle.r[1] - (c.p_front_hub[1] - c.p_front_contact[1]);
            contact.v[1] = axle.v[1];
            (axle, contact)
        } else {
            (hub, fc)
        };
        let rear_contact = chassis.locate(c.p_rear_contact);
        let cabin = self.cabin_frame(&chassis, q, qd);
        let seat_point = cabin.locate(c.p_seat_cabin);
        let driver = self.driver_point(&cabin, q, qd);
        let mut hitch_failed = false;
        let hitch = if sw.implement {
            let pose: HitchPose = match c.hitch.pose(q[QPSI]) {
                Some(p) => p,
                None => {
                    hitch_failed = true;
                    c.hitch.pose(0.0).expect("static hitch pose")
                }
            };
            let lower = link_frame(&chassis, &pose.lower, qd[QPSI]);
            let upper = link_frame(&chassis, &pose.upper, qd[QPSI]);
            let implement = link_frame(&chassis, &pose.implement, qd[QPSI]);
            let e = lower.locate(c.hitch.e_on_lower());
            let f = chassis.locate(c.p_lift_arm);
            Some((lower, upper, implement, e, f))
        } else {
            None
        };
        Kin {
            chassis,
            axle,
            strut_top: hub,
            front_contact,
            rear_contact,
            cabin,
            seat_point,
            driver,
            mount_f_lo: chassis.locate(c.p_mount_f_chassis),
            mount_f_hi: cabin.locate(c.p_mount_f_cabin),
            mount_r_lo: chassis.locate(c.p_mount_r_chassis),
            mount_r_hi: cabin.locate(c.p_mount_r_cabin),
            hitch,
            hitch_failed,
        }
    }

    /// The cabin frame: suspended (guided horizontally by the chassis, free height and pitch)
    /// or, without its suspension, the chassis frame moved to the cabin centre of gravity.
    #[inline(always)]
    pub(crate) fn cabin_frame(&self, chassis: &Frame, q: &[f64], qd: &[f64]) -> Frame {
        let c = &self.cfg;
        if c.sw.cabin_suspension {
            guided_frame(&chassis.guide(c.p_cabin), QZC, QPHIC, c.p_cabin[1], 0.0, q, qd)
        } else {
            Frame { o: chassis.point(c.p_cabin), cs: chassis.cs, w: chassis.w, ja: chassis.ja, ga: chassis.ga }
        }
    }

    /// The driver: guided horizontally by the seat base on the cabin floor, free height z_d.
    #[inline(always)]
    pub(crate) fn driver_point(&self, cabin: &Frame, q: &[f64], qd: &[f64]) -> Point {
        let c = &self.cfg;
        guided_point(&cabin.guide(c.p_seat_cabin), QZD, c.p_cabin[1] + c.p_seat_cabin[1] + c.driver_height, q, qd)
    }

    pub(crate) fn design(&self) -> &Kin {
        self.design.as_ref().expect("design pose")
    }

    /// Bodies as (frame origin point, angle row/gamma if it has inertia, mass, inertia).
    fn for_each_body<F: FnMut(&Point, Option<(&TRow, f64)>, f64, f64)>(&self, k: &Kin, mut f: F) {
        let c = &self.cfg;
        f(&k.chassis.o, Some((&k.chassis.ja, k.chassis.ga)), c.m_b, c.i_b);
        self.for_each_carried_body(k, f);
    }

    /// The bodies other than the chassis, as [`Model::for_each_body`].
    #[inline(always)]
    fn for_each_carried_body<F: FnMut(&Point, Option<(&TRow, f64)>, f64, f64)>(&self, k: &Kin, mut f: F) {
        let c = &self.cfg;
        f(&k.axle, None, c.m_e, 0.0);
        f(&k.cabin.o, Some((&k.cabin.ja, k.cabin.ga)), c.m_c, c.i_c);
        f(&k.driver, None, c.m_d, 0.0);
        if let Some((lower, upper, implement, _, _)) = &k.hitch {
            f(&lower.o, Some((&lower.ja, lower.ga)), c.m_1, c.i_1);
            f(&upper.o, Some((&upper.ja, upper.ga)), c.m_2, c.i_2);
            f(&implement.o, Some((&implement.ja, implement.ga)), c.m_a, c.i_a);
        }
    }

    /// The mass matrix at state y (8 x 8, row-major; inactive coordinates have a unit
    /// diagonal).
    pub fn mass_matrix(&self, y: &[f64]) -> Result<[[f64; NQ]; NQ], ModelError> {
        let k = self.kinematics(y)?;
        let (m, _) = self.assemble(&k, &Forces::default());
        Ok(m.dense())
    }

    /// Unit generalised-force directions of the elements at the design pose and gravity.
    fn solve_preloads(&mut self, k: &Kin) -> Result<(), ConfigError> {
        let c = &self.cfg;
        let sw = c.sw;
        // generalised gravity force
        let mut qg = [0.0; NQ];
        self.for_each_body(k, |p, _, m, _| p.jz.add_to(-m * c.g, &mut qg));
        // element directions (force of 1 N)
        let up = [0.0, 1.0];
        let (ch, cb) = (&k.chassis, &k.cabin);
        let mut dirs: Vec<(&str, Row)> = Vec::new();
        let front_contact = if sw.front_suspension { k.axle.jz.to_row() } else { force_row(ch, k.front_contact.arm, up) };
        dirs.push(("tyre_front", front_contact));
        dirs.push(("tyre_rear", force_row(ch, k.rear_contact.arm, up)));
        if sw.front_suspension {
            dirs.push(("strut", diff(&k.strut_top.jz.to_row(), &k.axle.jz.to_row())));
        }
        if sw.cabin_suspension {
            dirs.push(("mount_front", diff(&force_row(cb, k.mount_f_hi.arm, up), &force_row(ch, k.mount_f_lo.arm, up))));
            dirs.push(("mount_rear", diff(&force_row(cb, k.mount_r_hi.arm, up), &force_row(ch, k.mount_r_lo.arm, up))));
        }
        dirs.push(("seat", diff(&k.driver.jz.to_row(), &force_row(cb, k.seat_point.arm, up))));
        if let Some((lower, _, _, e, f)) = &k.hitch {
            // a unit tension along F - E: +u on E (lower link), -u on F (chassis)
            let u = lift_rod(e, f).0;
            dirs.push(("lift", diff(&force_row(lower, e.arm, u), &force_row(ch, f.arm, u))));
        }
        // equations: every active coordinate except x_b (no horizontal static force exists)
        let rows: Vec<usize> = (0..NQ).filter(|&i| self.active[i] && i != QX).collect();
        let n = dirs.len();
        if rows.len() != n {
            return Err(ConfigError(format!("internal: {} equilibrium equations for {} preloads", rows.len(), n)));
        }
        let mut a = vec![0.0; n * n];
        let mut b = vec![0.0; n];
        for (r, &i) in rows.iter().enumerate() {
            for (col, (_, d)) in dirs.iter().enumerate() {
                a[r * n + col] = d[i];
            }
            b[r] = -qg[i];
        }
        let x = crate::linalg::solve_dense(&mut a, &mut b, n)
            .ok_or_else(|| ConfigError("static equilibrium: the support is singular".into()))?;
        let mut pre = Preloads::default();
        for ((name, _), v) in dirs.iter().zip(x.iter()) {
            match *name {
                "tyre_front" => pre.tyre_front = *v,
                "tyre_rear" => pre.tyre_rear = *v,
                "strut" => pre.strut = *v,
                "mount_front" => pre.mount_front = *v,
                "mount_rear" => pre.mount_rear = *v,
                "seat" => pre.seat = *v,
                "lift" => pre.lift = *v,
                _ => {}
            }
        }
        if pre.tyre_front <= 0.0 {
            return Err(ConfigError(format!(
                "static equilibrium: front tyre load {:.1} N is not positive: the tractor would tip backwards \
                 (implement too heavy or too far behind for chassis.front_axle_distance)",
                pre.tyre_front
            )));
        }
        if pre.tyre_rear <= 0.0 {
            return Err(ConfigError(format!(
                "static equilibrium: rear tyre load {:.1} N is not positive: the tractor would tip forwards",
                pre.tyre_rear
            )));
        }
        self.pre = pre;
        if sw.front_suspension {
            let s = &c.strut;
            if pre.strut <= 0.0 {
                return Err(ConfigError(format!(
                    "static equilibrium: strut load {:.1} N is not compressive; the strut cannot carry the front axle",
                    pre.strut
                )));
            }
            let p = pre.strut / (s.a1 - s.a2);
            for (name, p0) in [("strut.accumulator_a_precharge", s.p_a0), ("strut.accumulator_b_precharge", s.p_b0)] {
                if p <= p0 {
                    return Err(ConfigError(format!(
                        "static equilibrium: the static strut pressure {:.3} MPa (load {:.1} N over the rod area) \
                         does not exceed {name} = {:.3} MPa: the accumulator would sit below its precharge; \
                         lower the precharge below {:.3} MPa",
                        p / 1e6, pre.strut, p0 / 1e6, p / 1e6
                    )));
                }
            }
            let v_a = gas_volume(s.p_a0, s.v_a0, s.n, p);
            let v_b = gas_volume(s.p_b0, s.v_b0, s.n, p);
            // with valve 9 closed, chamber 1 feeds A and B feeds chamber 2 one to one
            let checks = [
                (v_a - s.a1 * s.travel_c, "accumulator A would be compressed to zero gas volume within strut.compression_travel"),
                (v_b - s.a2 * s.travel_e, "accumulator B would be compressed to zero gas volume within strut.extension_travel"),
                (s.v_a0 - (v_a + s.a1 * s.travel_e), "accumulator A would empty of oil within strut.extension_travel"),
                (s.v_b0 - (v_b + s.a2 * s.travel_c), "accumulator B would empty of oil within strut.compression_travel"),
            ];
            for (margin, what) in checks {
                if margin <= 0.0 {
                    return Err(ConfigError(format!(
                        "static equilibrium: the strut cannot carry its static load {:.1} N within its travel: {what} \
                         (static gas volumes A {:.4} L, B {:.4} L at {:.3} MPa)",
                        pre.strut, v_a * 1e3, v_b * 1e3, p / 1e6
                    )));
                }
            }
            self.strut_static = StrutStatic { pressure: p, v_a, v_b };
        }
        Ok(())
    }

    /// Element forces at state y and time t, each element in the regime the state puts it in.
    #[inline(always)]
    pub fn forces(&self, t: f64, y: &[f64], k: &Kin, road: &RoadInput) -> Forces {
        self.forces_in(t, y, k, road, None)
    }

    /// Element forces at state y and time t in the regime `lock` ([`Forces::regime`] bits) when
    /// given: a tyre held in contact (spring and spring-damper force positive) keeps its
    /// spring-damper law, unclipped, past the points where either vanishes, a tyre held off
    /// the ground carries nothing, a stop held engaged and pushing keeps its law past its
    /// contact point ([`crate::strut::stop_law`]), the LuGre law keeps the direction held: the
    /// smooth continuation of the regime, which the integrator evaluates only up to the switch
    /// it then locates.
    /// An integrator that locates the switches holds the regime over a step (docs/model.md
    /// section 8). `None`: the regime of the state.
    #[inline(always)]
    pub fn forces_in(&self, t: f64, y: &[f64], k: &Kin, road: &RoadInput, lock: Option<u32>) -> Forces {
        self.forces_with(t, y, k, road, lock, None)
    }

    /// [`Model::forces_in`] with the valve-9 flow given when an implicit stage has solved it.
    #[inline(always)]
    fn forces_with(&self, t: f64, y: &[f64], k: &Kin, road: &RoadInput, lock: Option<u32>, q_9: Option<f64>) -> Forces {
        let c = &self.cfg;
        let sw = c.sw;
        let d = self.design();
        let mut f = Forces::default();
        // (force, spring force, spring-damper force): the tyre carries load while its spring
        // force is positive, and pushes only (held in contact: while both are)
        let tyre = |contact: &Loc, design: &Loc, z: (f64, f64), f0: f64, kt: f64, ct: f64, bits: u32| -> (f64, f64, f64) {
            let spring = f0 + kt * (z.0 - (contact.r[1] - design.r[1]));
            let law = spring + ct * (z.1 - contact.v[1]);
            (tyre_force(spring, law, lock, bits), spring, law)
        };
        let (front, spring_f, law_f) = tyre(&k.front_contact, &d.front_contact, road.front.eval(t), self.pre.tyre_front, c.k_tf, c.c_tf, REGIME_FRONT_TYRE | REGIME_FRONT_PUSHING);
        let (rear, spring_r, law_r) = tyre(&k.rear_contact, &d.rear_contact, road.rear.eval(t), self.pre.tyre_rear, c.k_tr, c.c_tr, REGIME_REAR_TYRE | REGIME_REAR_PUSHING);
        f.tyre_front = front;
        f.tyre_rear = rear;
        f.fx_front = -c.kx_f * y[Y_EF];
        f.fx_rear = -c.kx_r * y[Y_ER];
        if sw.cabin_suspension {
            (f.mount_front, f.mount_rear) = self.mount_forces(&k.mount_f_lo, &k.mount_f_hi, &k.mount_r_lo, &k.mount_r_hi);
        }
        f.seat = self.seat_force(&k.seat_point, (k.driver.r, k.driver.v));
        if sw.front_suspension {
            f.s = (k.axle.r[1] - d.axle.r[1]) - (k.strut_top.r[1] - d.strut_top.r[1]);
            f.sdot = k.axle.v[1] - k.strut_top.v[1];
            f.strut = self.strut_in(f.s, f.sdot, y, lock, q_9);
        }
        f.regime = match lock {
            Some(r) => r,
            None => {
                let mut g = [0.0; NSW];
                self.switch_values(spring_f, law_f, spring_r, law_r, f.s, f.sdot, &mut g);
                regime_of(&g)
            }
        };
        if let Some((_, _, _, e, fp)) = &k.hitch {
            (f.lift, f.lift_dir) = self.lift_force(e, fp);
        }
        f
    }

    /// Forces of the front and rear silent blocks [N] from their ends on the chassis (lo) and
    /// the cabin (hi): vertical spring-dampers about their preloads (docs/model.md section 3).
    #[inline(always)]
    pub(crate) fn mount_forces(&self, f_lo: &Loc, f_hi: &Loc, r_lo: &Loc, r_hi: &Loc) -> (f64, f64) {
        let c = &self.cfg;
        let d = self.design();
        (
            vertical_spring((f_lo.r, f_lo.v), (f_hi.r, f_hi.v), d.mount_f_lo.r, d.mount_f_hi.r, self.pre.mount_front, c.k_mf, c.c_mf),
            vertical_spring((r_lo.r, r_lo.v), (r_hi.r, r_hi.v), d.mount_r_lo.r, d.mount_r_hi.r, self.pre.mount_rear, c.k_mr, c.c_mr),
        )
    }

    /// Seat force [N] between the seat base on the cabin floor and the driver (position,
    /// velocity).
    #[inline(always)]
    pub(crate) fn seat_force(&self, seat: &Loc, driver: (V2, V2)) -> f64 {
        let c = &self.cfg;
        let d = self.design();
        vertical_spring((seat.r, seat.v), driver, d.seat_point.r, d.driver.r, self.pre.seat, c.k_d, c.c_d)
    }

    /// The strut at compression s [m] and rate sdot [m/s] with the gas volumes and the bristle
    /// of y, in the regime `lock` when given (the stop and the direction of the LuGre law held),
    /// else in the state's ([`Model::forces_in`]).
    #[inline(always)]
    pub(crate) fn strut_in(&self, s: f64, sdot: f64, y: &[f64], lock: Option<u32>, q_9: Option<f64>) -> StrutState {
        let c = &self.cfg;
        let (bump, rebound) = (REGIME_STOP_COMPRESSION | REGIME_BUMP_PUSHING, REGIME_STOP_EXTENSION | REGIME_REBOUND_PUSHING);
        let stop = match lock {
            Some(r) if r & bump == bump => Stop::Bump,
            Some(r) if r & rebound == rebound => Stop::Rebound,
            Some(_) => Stop::Free,
            None => stop_at(&c.strut, s),
        };
        let dir = lugre_direction(lock, sdot);
        strut_eval(&c.strut, s, sdot, y[Y_VA], y[Y_VB], y[Y_Z], stop, dir, lock.is_some(), q_9)
    }

    /// Lift-rod tension [N] and its direction on E (unit vector E -> F) from the rod's end E on
    /// the lower link and F on the lift arm.
    #[inline(always)]
    pub(crate) fn lift_force(&self, e: &Loc, fp: &Loc) -> (f64, V2) {
        let c = &self.cfg;
        let (e0, f0p) = match &self.design().hitch {
            Some((_, _, _, e0, f0p)) => (e0, f0p),
            None => return (0.0, [0.0, 0.0]),
        };
        let (dir, l) = lift_rod(e, fp);
        let l0 = lift_rod(e0, f0p).1;
        let rate = dot(dir, sub(fp.v, e.v));
        (self.pre.lift + c.k_l * (l - l0) + c.c_l * rate, dir)
    }

    /// Switching functions at (t, y) into `g` ([`NSW`] values, continuous in the state; the
    /// regime [`regime_of`] has bit i set where g_i > 0, the `REGIME_*` bits): the spring
    /// forces of the front and rear tyres [N] (in contact while positive), the strut
    /// compression beyond the compression travel s - travel_c and beyond the extension travel
    /// -travel_e - s [m] (on the stop while positive), with LuGre friction the strut rate sdot
    /// [m/s] (compressing while positive: the direction of the LuGre law, which has |sdot|),
    /// the spring-damper forces of the tyres [N] and of the bump stop (and minus that of the
    /// rebound stop) [N], positive while they push (where they reach zero the force law
    /// is clipped: a kink in the force). -1 for the elements absent from the configuration.
    pub fn switching(&self, t: f64, y: &[f64], road: &RoadInput, g: &mut [f64]) -> Result<(), ModelError> {
        let chassis = chassis_frame(&y[0..NQ], &y[NQ..2 * NQ], [0.0, 0.0]);
        let l = self.contact_and_strut(t, y, road, &chassis);
        self.switch_values(l.spring_f, l.law_f, l.spring_r, l.law_r, l.s, l.sdot, g);
        if !(g[..NSW].iter().all(|v| v.is_finite())) {
            return Err(ModelError { message: "non-finite switching function".into(), quantity: "regime".into() });
        }
        Ok(())
    }

    /// The tyre spring and spring-damper forces [N] and the strut compression s [m] and rate
    /// sdot [m/s] from the few points they need, placed as [`Model::kin`] places them (the hub
    /// and the contacts on the chassis frame; the axle height is z0 + z_e): the lean
    /// kinematics of [`Model::switching`] and of the lean outputs. s and sdot are meaningful
    /// only with the front suspension.
    #[inline(always)]
    pub(crate) fn contact_and_strut(&self, t: f64, y: &[f64], road: &RoadInput, chassis: &Frame) -> ContactStrut {
        let c = &self.cfg;
        let d = self.design();
        let q = &y[0..NQ];
        let qd = &y[NQ..2 * NQ];
        let hub = chassis.locate(c.p_front_hub);
        let axle_z = c.p_front_hub[1] + q[QZE];
        let front_z = if c.sw.front_suspension {
            axle_z - (c.p_front_hub[1] - c.p_front_contact[1])
        } else {
            chassis.locate(c.p_front_contact).r[1]
        };
        let front_v = if c.sw.front_suspension { qd[QZE] } else { chassis.locate(c.p_front_contact).v[1] };
        let rear = chassis.locate(c.p_rear_contact);
        let (zf, zf_rate) = road.front.eval(t);
        let (zr, zr_rate) = road.rear.eval(t);
        let spring_f = self.pre.tyre_front + c.k_tf * (zf - (front_z - d.front_contact.r[1]));
        let spring_r = self.pre.tyre_rear + c.k_tr * (zr - (rear.r[1] - d.rear_contact.r[1]));
        ContactStrut {
            spring_f,
            law_f: spring_f + c.c_tf * (zf_rate - front_v),
            spring_r,
            law_r: spring_r + c.c_tr * (zr_rate - rear.v[1]),
            s: (axle_z - d.axle.r[1]) - (hub.r[1] - d.strut_top.r[1]),
            sdot: qd[QZE] - hub.v[1],
        }
    }

    /// The switching functions ([`Model::switching`]) from the tyre spring and spring-damper
    /// forces [N] and the strut compression s [m] and rate sdot [m/s].
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn switch_values(&self, spring_f: f64, law_f: f64, spring_r: f64, law_r: f64, s: f64, sdot: f64, g: &mut [f64]) {
        let c = &self.cfg;
        let p = &c.strut;
        g[0] = spring_f;
        g[1] = spring_r;
        g[5] = law_f;
        g[6] = law_r;
        if c.sw.front_suspension {
            g[2] = s - p.travel_c;
            g[3] = -p.travel_e - s;
            // direction 0 counts as compressing
            g[4] = if c.sw.friction && c.sw.lugre { if sdot == 0.0 { f64::MIN_POSITIVE } else { sdot } } else { -1.0 };
            g[7] = p.k_stop * (s - p.travel_c) + p.c_stop * sdot;
            g[8] = -(p.k_stop * (s + p.travel_e) + p.c_stop * sdot);
        } else {
            for i in [2, 3, 4, 7, 8] {
                g[i] = -1.0;
            }
        }
    }

    /// Generalised forces of the elements and gravity with the convective terms moved to the
    /// right side, and the mass matrix in its tree blocks ([`TreeMass`]). Returns (M, rhs).
    #[inline(always)]
    fn assemble(&self, k: &Kin, f: &Forces) -> (TreeMass, [f64; NQ]) {
        let c = &self.cfg;
        let sw = c.sw;
        // the chassis: its rows are the unit rows of x_b, z_b, -phi_b and its convective terms
        // vanish (kinematics::chassis_frame), so it adds m_b, m_b, I_b to the diagonal and its
        // weight to the z_b force
        let mut m = TreeMass::default();
        m.k[0][0] = c.m_b;
        m.k[1][1] = c.m_b;
        m.k[2][2] = c.i_b;
        let mut r = [0.0; NQ];
        r[QZ] = -c.m_b * c.g;
        // the rows of a body have the structure of docs/model.md section 5 (TreeMass::add_x)
        // (the bodies of for_each_carried_body, written out: through its closure, not inlined,
        // the 50-s valve-closed run took 48.5 ms instead of 43.2 in rhs_bench)
        let g = c.g;
        add_body(&mut m, &mut r, g, &k.axle, None, c.m_e, 0.0);
        add_body(&mut m, &mut r, g, &k.cabin.o, Some((&k.cabin.ja, k.cabin.ga)), c.m_c, c.i_c);
        add_body(&mut m, &mut r, g, &k.driver, None, c.m_d, 0.0);
        if let Some((lower, upper, implement, _, _)) = &k.hitch {
            add_body(&mut m, &mut r, g, &lower.o, Some((&lower.ja, lower.ga)), c.m_1, c.i_1);
            add_body(&mut m, &mut r, g, &upper.o, Some((&upper.ja, upper.ga)), c.m_2, c.i_2);
            add_body(&mut m, &mut r, g, &implement.o, Some((&implement.ja, implement.ga)), c.m_a, c.i_a);
        }
        // forces at located points collect on the chassis, cabin and lower-link wrenches
        let mut on_chassis = Wrench::default();
        let mut on_cabin = Wrench::default();
        if sw.front_suspension {
            // the contact moves vertically with the axle and horizontally with the chassis
            k.axle.jz.add_to(f.tyre_front, &mut r);
            on_chassis.add(k.front_contact.arm, [f.fx_front, 0.0]);
        } else {
            on_chassis.add(k.front_contact.arm, [f.fx_front, f.tyre_front]);
        }
        on_chassis.add(k.rear_contact.arm, [f.fx_rear, f.tyre_rear]);
        if sw.front_suspension {
            k.strut_top.jz.add_to(f.strut.force, &mut r);
            k.axle.jz.add_to(-f.strut.force, &mut r);
        }
        if sw.cabin_suspension {
            on_cabin.add(k.mount_f_hi.arm, [0.0, f.mount_front]);
            on_chassis.add(k.mount_f_lo.arm, [0.0, -f.mount_front]);
            on_cabin.add(k.mount_r_hi.arm, [0.0, f.mount_rear]);
            on_chassis.add(k.mount_r_lo.arm, [0.0, -f.mount_rear]);
        }
        k.driver.jz.add_to(f.seat, &mut r);
        on_cabin.add(k.seat_point.arm, [0.0, -f.seat]);
        if let Some((lower, _, _, e, fp)) = &k.hitch {
            let u = scale(f.lift_dir, f.lift);
            let mut on_lower = Wrench::default();
            on_lower.add(e.arm, u);
            on_lower.apply(lower, &mut r);
            on_chassis.add(fp.arm, [-u[0], -u[1]]);
        }
        on_chassis.apply(&k.chassis, &mut r);
        // without its suspension the cabin frame is the chassis frame moved to the cabin
        on_cabin.apply(&k.cabin, &mut r);
        for i in 0..NQ {
            if !self.active[i] {
                m.fix(i);
                r[i] = 0.0;
            }
        }
        (m, r)
    }

    /// Right-hand side dy/dt; also returns the kinematics and the element forces.
    pub fn derivatives(&self, t: f64, y: &[f64], road: &RoadInput, dy: &mut [f64]) -> Result<(Kin, Forces), ModelError> {
        let k = self.kinematics(y)?;
        let f = self.finish(t, y, road, &k, dy, None)?;
        Ok((k, f))
    }

    /// Right-hand side dy/dt only (the integrators' hot path); returns the regime of the
    /// non-smooth elements ([`Forces::regime`]).
    #[inline]
    pub fn rhs(&self, t: f64, y: &[f64], road: &RoadInput, dy: &mut [f64]) -> Result<u32, ModelError> {
        self.rhs_in(t, y, road, dy, None)
    }

    /// [`Model::rhs`] with the regime held at `lock` ([`Model::forces_in`]).
    #[inline]
    pub fn rhs_in(&self, t: f64, y: &[f64], road: &RoadInput, dy: &mut [f64], lock: Option<u32>) -> Result<u32, ModelError> {
        let k = self.kin(y);
        if k.hitch_failed {
            return Err(self.hitch_error(y));
        }
        self.finish(t, y, road, &k, dy, lock).map(|f| f.regime)
    }

    #[inline]
    pub(crate) fn finish(&self, t: f64, y: &[f64], road: &RoadInput, k: &Kin, dy: &mut [f64], lock: Option<u32>) -> Result<Forces, ModelError> {
        self.finish_with(t, y, road, k, dy, lock, None)
    }

    /// [`Model::finish`] with the valve-9 flow given when an implicit stage has solved it.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn finish_with(&self, t: f64, y: &[f64], road: &RoadInput, k: &Kin, dy: &mut [f64], lock: Option<u32>, q_9: Option<f64>) -> Result<Forces, ModelError> {
        let f = self.forces_with(t, y, k, road, lock, q_9);
        let (m, mut r) = self.assemble(k, &f);
        if !m.solve(&mut r) {
            return Err(ModelError { message: "mass matrix is not positive definite".into(), quantity: "mass_matrix".into() });
        }
        dy[..NQ].copy_from_slice(&y[NQ..2 * NQ]);
        dy[NQ..2 * NQ].copy_from_slice(&r);
        if self.cfg.sw.front_suspension {
            dy[Y_VA] = -f.strut.q_a;
            dy[Y_VB] = f.strut.q_b;
            dy[Y_Z] = f.strut.dz;
        } else {
            dy[Y_VA] = 0.0;
            dy[Y_VB] = 0.0;
            dy[Y_Z] = 0.0;
        }
        let (rate_f, rate_r) = if self.cfg.sw.tyre_relaxation {
            (self.cfg.speed / self.cfg.sigma_f, self.cfg.speed / self.cfg.sigma_r)
        } else {
            (0.0, 0.0)
        };
        dy[Y_EF] = k.front_contact.v[0] - rate_f * y[Y_EF];
        dy[Y_ER] = k.rear_contact.v[0] - rate_r * y[Y_ER];
        Ok(f)
    }

    /// The states an IMEX method integrates implicitly: with the front suspension, the gas
    /// volumes (the oil transfer through valve 9 relaxes at up to [`Model::transfer_rate`])
    /// and, with LuGre friction, the bristle deflection (rate sigma0 |sdot| / g(sdot)).
    pub fn implicit_states(&self) -> Vec<usize> {
        let sw = self.cfg.sw;
        let mut v = Vec::new();
        if sw.front_suspension {
            v.push(Y_VA);
            v.push(Y_VB);
            if sw.friction && sw.lugre {
                v.push(Y_Z);
            }
        }
        v
    }

    /// An IMEX stage (see `solver::OdeSystem::implicit_stage`): with the coordinates and
    /// rates of `y` given, solve y_I = c + g f_I for the implicit states (entering as c), in
    /// closed form for the bristle and by [`gas_volumes_implicit`] for the gas volumes (started
    /// from c + g dy, the predictor the solver passes in `dy`), then evaluate dy = f(t, y).
    /// Returns the regime as [`Model::rhs`]; `lock` as [`Model::rhs_in`].
    pub fn implicit_stage(&self, t: f64, g: f64, y: &mut [f64], road: &RoadInput, dy: &mut [f64], lock: Option<u32>) -> Result<u32, ModelError> {
        let k = self.kin(y);
        if k.hitch_failed {
            return Err(self.hitch_error(y));
        }
        let sw = self.cfg.sw;
        if sw.front_suspension {
            let sdot = k.axle.v[1] - k.strut_top.v[1];
            let p = &self.cfg.strut;
            if sw.friction && sw.lugre {
                y[Y_Z] = lugre_implicit(p, sdot, y[Y_Z], g, lugre_direction(lock, sdot));
            }
            // predictor: the known part plus g times the rate the solver passes in dy
            let (c_a, guess) = (y[Y_VA], y[Y_VA] + g * dy[Y_VA]);
            match gas_volumes_implicit(p, sdot, y[Y_VA], y[Y_VB], g, guess) {
                Some((va, vb)) => {
                    y[Y_VA] = va;
                    y[Y_VB] = vb;
                }
                None => {
                    return Err(ModelError {
                        message: format!("no positive gas volumes solve the implicit stage (strut rate {sdot:.4} m/s)"),
                        quantity: "accumulator_a_volume".into(),
                    })
                }
            }
            // the valve-9 flow of the solved loop equation: the strut need not solve it again
            if let Some(q_9) = stage_valve9_flow(p, sdot, c_a, y[Y_VA], g) {
                return self.finish_with(t, y, road, &k, dy, lock, Some(q_9)).map(|f| f.regime);
            }
        }
        self.finish(t, y, road, &k, dy, lock).map(|f| f.regime)
    }

    /// Which of the NY states evolve in this configuration (the others stay at their
    /// equilibrium value): the active coordinates and their rates, the gas volumes and the
    /// bristle deflection with the front suspension (the latter with LuGre friction), the
    /// longitudinal tyre deflections always.
    pub fn live_states(&self) -> [bool; NY] {
        let sw = self.cfg.sw;
        let mut live = [false; NY];
        for i in 0..NQ {
            live[i] = self.active[i];
            live[NQ + i] = self.active[i];
        }
        live[Y_VA] = sw.front_suspension;
        live[Y_VB] = sw.front_suspension;
        live[Y_EF] = true;
        live[Y_ER] = true;
        live[Y_Z] = sw.front_suspension && sw.friction && sw.lugre;
        live
    }

    /// Rate [1/s] of the oil transfer between the accumulators through valve 9 at rest: a
    /// pressure difference p_A - p_B relaxes through the orifices 5+6, 9 and 7+8 in series,
    /// linear below the laminar transition,
    /// lambda = n p_s (1/V_A + 1/V_B) / (R_A q_tA + R_B q_tB + R_9 q_t9) (docs/model.md,
    /// section 8). 0 when valve 9 is closed or the front suspension is off.
    pub fn transfer_rate(&self) -> f64 {
        let s = &self.cfg.strut;
        if !self.cfg.sw.front_suspension || !s.r_9.is_finite() {
            return 0.0;
        }
        let r_tot = s.r_a * s.qt_a + s.r_b * s.qt_b + s.r_9 * s.qt_9;
        let st = &self.strut_static;
        s.n * st.pressure * (1.0 / st.v_a + 1.0 / st.v_b) / r_tot
    }

    /// Largest step [s] that keeps the explicit method stable on the valve-9 transfer:
    /// STABILITY_FACTOR / lambda (infinite when there is no transfer).
    pub fn stable_step(&self) -> f64 {
        let lam = self.transfer_rate();
        if lam > 0.0 { STABILITY_FACTOR / lam } else { f64::INFINITY }
    }

    /// Check that the state is physical: gas volumes positive and within the accumulators.
    pub fn check_state(&self, y: &[f64]) -> Result<(), ModelError> {
        if !self.cfg.sw.front_suspension {
            return Ok(());
        }
        let s = &self.cfg.strut;
        for (i, v0, name) in [(Y_VA, s.v_a0, "accumulator_a_volume"), (Y_VB, s.v_b0, "accumulator_b_volume")] {
            if !(y[i] > 0.0) {
                return Err(ModelError { message: format!("{name} = {:.4e} m^3: gas compressed to zero", y[i]), quantity: name.into() });
            }
            if y[i] > v0 {
                return Err(ModelError {
                    message: format!("{name} = {:.4} L exceeds its precharge volume {:.4} L: the accumulator emptied of oil", y[i] * 1e3, v0 * 1e3),
                    quantity: name.into(),
                });
            }
        }
        Ok(())
    }

    /// Total mechanical energy [J] relative to the static equilibrium: kinetic, gravity, elastic
    /// (tyres in contact, silent blocks, seat, lift, longitudinal tyre springs, stops) and gas.
    /// Meaningful for a flat road (road elevation 0).
    pub fn energy(&self, y: &[f64]) -> Result<f64, ModelError> {
        let c = &self.cfg;
        let sw = c.sw;
        let k = self.kinematics(y)?;
        let d = self.design();
        let qd = &y[NQ..2 * NQ];
        let mut e = 0.0;
        self.for_each_body(&k, |p, ang, m, i| {
            e += 0.5 * m * (p.v[0] * p.v[0] + p.v[1] * p.v[1]);
            if let Some((ja, _)) = ang {
                let w = ja.dot(qd);
                e += 0.5 * i * w * w;
            }
        });
        self.for_each_body(d, |p, _, m, _| e -= m * c.g * p.r[1]);
        self.for_each_body(&k, |p, _, m, _| e += m * c.g * p.r[1]);
        let el = |s: f64, f0: f64, ks: f64| f0 * s + 0.5 * ks * s * s;
        // a tyre stores energy only while its spring force F0 + k delta is positive
        let tyre = |s: f64, f0: f64, ks: f64| el(s.max(-f0 / ks), f0, ks);
        e += tyre(-(k.front_contact.r[1] - d.front_contact.r[1]), self.pre.tyre_front, c.k_tf);
        e += tyre(-(k.rear_contact.r[1] - d.rear_contact.r[1]), self.pre.tyre_rear, c.k_tr);
        e += 0.5 * c.kx_f * y[Y_EF] * y[Y_EF] + 0.5 * c.kx_r * y[Y_ER] * y[Y_ER];
        let comp = |lo: &Loc, hi: &Loc, lo0: &Loc, hi0: &Loc| (lo.r[1] - lo0.r[1]) - (hi.r[1] - hi0.r[1]);
        if sw.cabin_suspension {
            e += el(comp(&k.mount_f_lo, &k.mount_f_hi, &d.mount_f_lo, &d.mount_f_hi), self.pre.mount_front, c.k_mf);
            e += el(comp(&k.mount_r_lo, &k.mount_r_hi, &d.mount_r_lo, &d.mount_r_hi), self.pre.mount_rear, c.k_mr);
        }
        e += el((k.seat_point.r[1] - d.seat_point.r[1]) - (k.driver.r[1] - d.driver.r[1]), self.pre.seat, c.k_d);
        if let (Some((_, _, _, ee, fp)), Some((_, _, _, e0, f0p))) = (&k.hitch, &d.hitch) {
            let dl = lift_rod(ee, fp).1 - lift_rod(e0, f0p).1;
            e += el(dl, self.pre.lift, c.k_l);
        }
        if sw.front_suspension {
            let s = &c.strut;
            e += gas_energy(s.p_a0, s.v_a0, s.n, y[Y_VA], self.strut_static.v_a);
            e += gas_energy(s.p_b0, s.v_b0, s.n, y[Y_VB], self.strut_static.v_b);
            let defl = (k.axle.r[1] - d.axle.r[1]) - (k.strut_top.r[1] - d.strut_top.r[1]);
            e += stop_energy(s, defl);
            if s.friction && s.lugre {
                e += 0.5 * s.sigma0 * y[Y_Z] * y[Y_Z];
            }
        }
        Ok(e)
    }
}

fn diff(a: &Row, b: &Row) -> Row {
    let mut r = [0.0; NQ];
    for i in 0..NQ {
        r[i] = a[i] - b[i];
    }
    r
}

/// The vertical force of a tyre [N] from its spring force F_0 + k delta and its spring-damper
/// force `law` [N]: it carries load while the spring force is positive and pushes only; in a
/// held regime `lock` (bits `bits` set: in contact and pushing) the law is continued smoothly,
/// unclipped, past its switches ([`Model::forces_in`]).
#[inline(always)]
pub(crate) fn tyre_force(spring: f64, law: f64, lock: Option<u32>, bits: u32) -> f64 {
    match lock {
        Some(r) => if r & bits == bits { law } else { 0.0 },
        None => if spring > 0.0 { law.max(0.0) } else { 0.0 },
    }
}

/// The frame of a hitch body (lower link, upper link, implement) at its pose relative to the
/// chassis, moving with the lower-link rotation psi_1 at the rate `psi_rate` [rad/s].
#[inline(always)]
pub(crate) fn link_frame(chassis: &Frame, r: &crate::fourbar::RelPose, psi_rate: f64) -> Frame {
    chassis.moving(QPSI, psi_rate, r.p, r.dp, r.ddp, (r.cth, r.sth), r.dth, r.ddth)
}

/// Direction of the LuGre law (+1 compressing): the one held in `lock`, else the strut rate's.
#[inline(always)]
fn lugre_direction(lock: Option<u32>, sdot: f64) -> f64 {
    match lock {
        Some(r) => if r & REGIME_COMPRESSING != 0 { 1.0 } else { -1.0 },
        None => direction(sdot),
    }
}

/// Add a body (origin point `p`, angular row and convective angular acceleration `ang` when it
/// has inertia, mass, inertia) to the mass matrix and its convective and gravity terms (g the
/// gravitational acceleration) to the generalised forces r ([`Model::assemble`]).
#[inline(always)]
fn add_body(m: &mut TreeMass, r: &mut [f64; NQ], g: f64, p: &Point, ang: Option<(&TRow, f64)>, mass: f64, inertia: f64) {
    m.add_x(mass, &p.jx);
    m.add_z(mass, &p.jz);
    p.jx.add_to(-mass * p.g[0], r);
    p.jz.add_to(-mass * (p.g[1] + g), r);
    if let Some((ja, ga)) = ang {
        m.add_angle(inertia, ja);
        ja.add_to(-inertia * ga, r);
    }
}

/// Force [N] of a vertical spring-damper (stiffness ks [N/m], damping cs [N s/m], preload f0
/// [N]) between a lower and an upper end given as (position, velocity), with the positions at
/// the design pose lo0, hi0: positive when it pushes the ends apart.
#[inline(always)]
fn vertical_spring(lo: (V2, V2), hi: (V2, V2), lo0: V2, hi0: V2, f0: f64, ks: f64, cs: f64) -> f64 {
    let s = (lo.0[1] - lo0[1]) - (hi.0[1] - hi0[1]);
    let sd = lo.1[1] - hi.1[1];
    f0 + ks * s + cs * sd
}

/// The lift rod from its end E on the lower link to the lift-arm point F: the unit vector E -> F
/// (the direction of the rod tension on E) and the length [m].
fn lift_rod(e: &Loc, f: &Loc) -> (V2, f64) {
    let d = sub(f.r, e.r);
    let l = norm(d);
    (scale(d, 1.0 / l), l)
}
