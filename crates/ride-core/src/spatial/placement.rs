//! Placement of the spatial model's bodies and element ends at a state: the chassis, the front
//! axle (guided by the chassis at its pivot, free in height with the front suspension and free
//! in roll), the cabin (guided fore-aft by the chassis, free in height, pitch, roll and
//! lateral), the driver, the hitch bodies (the planar four-bar in the chassis' x-z plane) and
//! the implement (the four-bar's pose, free laterally against its sway restraint), with the
//! tyre, cylinder, block, seat and sway-spring ends ([`SpatialModel::kin`] into [`SKin`]).
//!
//! The frames are built by [`super::kinematics`]; the hitch pose is `fourbar.rs`; docs/model.md
//! section 13.

use super::kinematics::*;
use super::{SpatialModel, Y_EX, Y_EY};
use crate::elements::{lift, tyre};
use crate::road::WheelTracks;
use crate::fourbar::RelPose;
use crate::vec3::{Attitude, V3};

/// The hitch at one instant: lower link, upper link and implement frames; the lower hitch
/// point on the lower links and on the implement (the ends of the sway restraint); the lift rod
/// length [m] and its derivative by the hitch angle [m/rad].
#[derive(Clone, Copy, Debug)]
pub struct SHitch {
    pub lower: SFrame,
    pub upper: SFrame,
    pub implement: SFrame,
    pub b_link: Loc3,
    pub b_imp: Loc3,
    pub lift_length: f64,
    pub lift_slope: f64,
}

/// Every body and element end at one instant.
#[derive(Clone, Copy, Debug)]
pub struct SKin {
    pub chassis: SFrame,
    pub axle: SFrame,
    pub cabin: SFrame,
    pub driver: SPoint,
    /// The seat base on the cabin floor (the cabin end of the seat's vertical spring-damper).
    pub seat: Loc3,
    /// The cabin end of the seat's lateral and fore-aft spring-dampers, `seat.horizontal_spring_height`
    /// above the seat base.
    pub seat_horizontal: Loc3,
    /// Per wheel (FL, FR, RL, RR): the hub and the contact, the wheel's lowest point under the
    /// hub ([`SFrame::below`]; the wheel turns with its carrier: front the axle, rear the
    /// chassis) or, with `wheel_plane_contact`, the lowest point in the wheel's plane
    /// ([`SFrame::below_in_plane`]). The vertical tyre force acts on the vertical through the
    /// hub (through the contact with `wheel_plane_contact`), its deflection the road less that
    /// point's vertical displacement ([`SKin::vertical`]); the longitudinal and lateral forces act
    /// at the contact.
    pub hub: [Loc3; 4],
    pub ground: [Loc3; 4],
    /// Whether the vertical tyre forces act at the contacts (`wheel_plane_contact`), else at
    /// the hubs.
    pub vertical_at_contact: bool,
    /// Cylinder tops on the chassis and bottoms on the axle (L, R).
    pub cyl_top: [Loc3; 2],
    pub cyl_bot: [Loc3; 2],
    /// Silent-block ends on the chassis (lo) and the cabin (hi), FL, FR, RL, RR.
    pub mount_lo: [Loc3; 4],
    pub mount_hi: [Loc3; 4],
    pub hitch: Option<SHitch>,
    pub hitch_failed: bool,
}

impl SKin {
    /// The point of tyre i whose vertical displacement deflects it and where its vertical force
    /// acts: the hub, or the contact with `wheel_plane_contact`.
    #[inline(always)]
    pub fn vertical(&self, i: usize) -> &Loc3 {
        if self.vertical_at_contact { &self.ground[i] } else { &self.hub[i] }
    }
}

/// Tyre spring and spring-damper forces [N] (FL, FR, RL, RR) and cylinder compressions [m] and
/// rates [m/s] (L, R) from the few points they need ([`SpatialModel::lean`]): the switching
/// functions' kinematics.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SLean {
    pub spring: [f64; 4],
    pub law: [f64; 4],
    pub s: [f64; 2],
    pub sdot: [f64; 2],
}

/// Compression [m] and rate [m/s] of a vertical cylinder from its top on the chassis and its
/// bottom on the axle (and their design positions): the bottom's rise less the top's.
#[inline(always)]
pub(crate) fn cylinder_travel(top: &Loc3, bot: &Loc3, top0: &Loc3, bot0: &Loc3) -> (f64, f64) {
    ((bot.r[2] - bot0.r[2]) - (top.r[2] - top0.r[2]), bot.v[2] - top.v[2])
}

/// The frame of a hitch body at its pose `r` relative to the chassis (the chassis plane at lateral
/// position `yc`), moving with the hitch angle at the rate `psid` [rad/s].
#[inline(always)]
fn link_frame(chassis: &SFrame, r: &RelPose, yc: f64, psid: f64) -> SFrame {
    chassis.moving(psid, in_plane(r.p, yc), in_plane(r.dp, 0.0), in_plane(r.ddp, 0.0), (r.cth, r.sth), r.dth, r.ddth)
}

/// A 2-D chassis-plane (x, z) vector as a chassis-frame vector at lateral position `y`.
#[inline(always)]
pub(super) fn in_plane(v: crate::vec2::V2, y: f64) -> V3 {
    [v[0], y, v[1]]
}

impl SpatialModel {
    /// The kinematics by value; a hitch that cannot close sets `hitch_failed`.
    #[inline(always)]
    pub(crate) fn kin(&self, y: &[f64]) -> SKin {
        let c = &self.cfg;
        let sw = c.c.sw;
        let q = &y[0..NQ];
        let qd = &y[NQ..2 * NQ];
        let chassis = chassis_frame(q, qd, [0.0; 3]);
        let axle = self.axle_frame(&chassis, q, qd);
        let cabin = self.cabin_frame(&chassis, q, qd);
        let seat = cabin.locate(c.c_seat);
        let seat_horizontal = cabin.locate(c.c_seat_horizontal);
        let driver = self.driver_point(&cabin, q, qd);
        let hub = [axle.locate(c.a_front_hub[0]), axle.locate(c.a_front_hub[1]), chassis.locate(c.p_rear_hub[0]), chassis.locate(c.p_rear_hub[1])];
        let ground = self.contacts(&axle, &chassis);
        let (mut hitch, mut hitch_failed) = (None, false);
        if sw.implement {
            match self.hitch_at(&chassis, q, qd) {
                Some(h) => hitch = Some(h),
                None => {
                    hitch_failed = true;
                    let mut q0 = [0.0; NQ];
                    q0[..].copy_from_slice(q);
                    q0[QPSI] = 0.0;
                    hitch = self.hitch_at(&chassis, &q0, qd);
                }
            }
        }
        SKin {
            chassis,
            axle,
            cabin,
            driver,
            seat,
            seat_horizontal,
            hub,
            ground,
            vertical_at_contact: c.ssw.wheel_plane_contact,
            cyl_top: [chassis.locate(c.p_cyl[0]), chassis.locate(c.p_cyl[1])],
            cyl_bot: [axle.locate(c.a_cyl[0]), axle.locate(c.a_cyl[1])],
            mount_lo: core::array::from_fn(|i| chassis.locate(c.p_mount_lo[i])),
            mount_hi: core::array::from_fn(|i| cabin.locate(c.c_mount_hi[i])),
            hitch,
            hitch_failed,
        }
    }

    /// The tyre contacts FL, FR, RL, RR: under the hubs in world axes, or in the wheels' planes
    /// with `wheel_plane_contact`.
    #[inline(always)]
    pub(crate) fn contacts(&self, axle: &SFrame, chassis: &SFrame) -> [Loc3; 4] {
        let c = &self.cfg;
        let at = |f: &SFrame, p: V3, r: f64| if c.ssw.wheel_plane_contact { f.below_in_plane(p, r) } else { f.below(p, r) };
        [at(axle, c.a_front_hub[0], c.radius[0]), at(axle, c.a_front_hub[1], c.radius[1]), at(chassis, c.p_rear_hub[0], c.radius[2]), at(chassis, c.p_rear_hub[1], c.radius[3])]
    }

    /// The front axle: its centre guided by the chassis pivot point (x, y), at the height of
    /// that point (rigid) or free, z0 + z_e (suspended); roll theta_e about the world x axis,
    /// the chassis' pitch.
    #[inline(always)]
    pub(crate) fn axle_frame(&self, chassis: &SFrame, q: &[f64], qd: &[f64]) -> SFrame {
        let c = &self.cfg;
        let mut o = chassis.point(c.p_axle);
        if c.c.sw.front_suspension {
            o.r[2] = c.p_axle[2] + q[QZE];
            o.v[2] = qd[QZE];
            o.j[2] = SRow::unit(QZE, 1.0);
            o.g[2] = 0.0;
        }
        let a = chassis.att;
        let (st, ct) = crate::vec2::sin_cos_small(q[QRE]);
        SFrame { o, att: Attitude { ct, st, ..a }, jt: SRow::unit(QRE, 1.0), jp: chassis.jp, td: qd[QRE], pd: chassis.pd, gt: 0.0, gp: chassis.gp }
    }

    /// The cabin: suspended (guided fore-aft by the chassis at its CG, free height, pitch, roll
    /// and lateral position) or, without its suspension, the chassis frame moved to the cabin
    /// centre of gravity.
    #[inline(always)]
    pub(crate) fn cabin_frame(&self, chassis: &SFrame, q: &[f64], qd: &[f64]) -> SFrame {
        let c = &self.cfg;
        if c.c.sw.cabin_suspension {
            let (x, vx, jx, gx) = chassis.guide_x(c.p_cabin);
            let o = SPoint {
                r: [x, c.p_cabin[1] + q[QYC], c.p_cabin[2] + q[QZC]],
                v: [vx, qd[QYC], qd[QZC]],
                j: [jx, SRow::unit(QYC, 1.0), SRow::unit(QZC, 1.0)],
                g: [gx, 0.0, 0.0],
            };
            SFrame { o, att: Attitude::new(q[QRC], q[QPC]), jt: SRow::unit(QRC, 1.0), jp: SRow::unit(QPC, 1.0), td: qd[QRC], pd: qd[QPC], gt: 0.0, gp: 0.0 }
        } else {
            SFrame { o: chassis.point(c.p_cabin), ..*chassis }
        }
    }

    /// The driver: free height z_d and lateral position y_d; fore-aft free (x_d, with the seat's
    /// fore-aft compliance) or guided by the seat base on the cabin floor.
    #[inline(always)]
    pub(crate) fn driver_point(&self, cabin: &SFrame, q: &[f64], qd: &[f64]) -> SPoint {
        let c = &self.cfg;
        let d0 = self.driver0;
        let (x, vx, jx, gx) = if c.ssw.seat_fore_aft { (d0[0] + q[QXD], qd[QXD], SRow::unit(QXD, 1.0), 0.0) } else { cabin.guide_x(c.c_seat) };
        SPoint {
            r: [x, d0[1] + q[QYD], d0[2] + q[QZD]],
            v: [vx, qd[QYD], qd[QZD]],
            j: [jx, SRow::unit(QYD, 1.0), SRow::unit(QZD, 1.0)],
            g: [gx, 0.0, 0.0],
        }
    }

    /// The hitch at the hitch angle psi of q (None if the links cannot close there).
    #[inline(always)]
    pub(crate) fn hitch_at(&self, chassis: &SFrame, q: &[f64], qd: &[f64]) -> Option<SHitch> {
        let c = &self.cfg;
        let h = &c.c.hitch;
        let pose = h.pose(q[QPSI])?;
        let yc = c.y_centre;
        let lower = link_frame(chassis, &pose.lower, yc, qd[QPSI]);
        let upper = link_frame(chassis, &pose.upper, yc, qd[QPSI]);
        let mut implement = link_frame(chassis, &pose.implement, yc, qd[QPSI]);
        // the implement's lateral position is its own coordinate (absolute), restrained by the
        // sway spring at the lower hitch point
        implement.o.r[1] = yc + q[QYA];
        implement.o.v[1] = qd[QYA];
        implement.o.j[1] = SRow::unit(QYA, 1.0);
        implement.o.g[1] = 0.0;
        // B in the lower-link frame (origin at the link centre, axes of the chassis at the
        // static pose): (l_ab - l_am) along the static link direction
        let (c0, s0) = h.theta1_0_cs;
        let b_link = lower.locate([(h.l_ab - h.l_am) * c0, 0.0, (h.l_ab - h.l_am) * s0]);
        let b_imp = implement.locate(in_plane(h.b_imp, 0.0));
        // the lift rod from E on the lower link to the lift arm F, both in the chassis plane
        let e = crate::vec2::add(h.a, crate::vec2::scale([pose.lower.cth * h.theta1_0_cs.0 - pose.lower.sth * h.theta1_0_cs.1, pose.lower.sth * h.theta1_0_cs.0 + pose.lower.cth * h.theta1_0_cs.1], h.l_ae));
        let de = crate::vec2::scale(crate::vec2::perp(crate::vec2::sub(e, h.a)), 1.0);
        let (dir, len) = lift::axis(e, c.c.p_lift_arm);
        Some(SHitch { lower, upper, implement, b_link, b_imp, lift_length: len, lift_slope: -crate::vec2::dot(dir, de) })
    }

    /// The tyre laws and the cylinders' travel and rate at (t, y) from the chassis and axle
    /// frames and the few points they need ([`SLean`]).
    #[inline(always)]
    pub(crate) fn lean(&self, t: f64, y: &[f64], road: &WheelTracks) -> SLean {
        let c = &self.cfg;
        let q = &y[0..NQ];
        let qd = &y[NQ..2 * NQ];
        let chassis = chassis_frame(q, qd, [0.0; 3]);
        let axle = self.axle_frame(&chassis, q, qd);
        let d = self.design();
        let points = if c.ssw.wheel_plane_contact {
            self.contacts(&axle, &chassis)
        } else {
            [axle.locate(c.a_front_hub[0]), axle.locate(c.a_front_hub[1]), chassis.locate(c.p_rear_hub[0]), chassis.locate(c.p_rear_hub[1])]
        };
        let mut spring = [0.0; 4];
        let mut law = [0.0; 4];
        for i in 0..4 {
            (spring[i], law[i]) = self.tyre_laws(t, i, &points[i], d.vertical(i), road);
        }
        let mut s = [0.0; 2];
        let mut sdot = [0.0; 2];
        for j in 0..2 {
            let (top, bot) = (chassis.locate(c.p_cyl[j]), axle.locate(c.a_cyl[j]));
            (s[j], sdot[j]) = cylinder_travel(&top, &bot, &d.cyl_top[j], &d.cyl_bot[j]);
        }
        SLean { spring, law, s, sdot }
    }

    /// Tyre i's spring force F_0 + k delta and spring-damper force [N] at time t for its
    /// vertical point `p` (at the design pose `p0`): the deflection is the road elevation less
    /// the point's vertical displacement.
    #[inline(always)]
    pub(crate) fn tyre_laws(&self, t: f64, i: usize, p: &Loc3, p0: &Loc3, road: &WheelTracks) -> (f64, f64) {
        let c = &self.cfg;
        let (z, zr) = road.tracks[i].eval(t);
        tyre::vertical_laws(self.pre.tyre[i], c.k_t[i], c.c_t[i], z - (p.r[2] - p0.r[2]), zr - p.v[2])
    }

    /// The longitudinal and lateral relaxation deflections of wheel i.
    #[inline(always)]
    pub(crate) fn relax_state(&self, y: &[f64], i: usize) -> (f64, f64) {
        (y[Y_EX + i], y[Y_EY + i])
    }
}
