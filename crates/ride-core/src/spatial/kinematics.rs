//! Velocity transformation of the spatial model: its coordinates, the frames of its bodies and
//! the points where forces act.
//!
//! Every body has the attitude R = R_x(theta) R_y(phi) (roll after pitch, [`Attitude`]) with a
//! roll rate row `jt` and a pitch rate row `jp` (Jacobian rows of thetadot and phidot: a
//! coordinate's unit row, or for a hitch body the chassis pitch less the four-bar's rotation);
//! its world angular velocity is thetadot e_x + phidot n, n = R_x(theta) e_y, and its body-frame
//! angular velocity (thetadot cos phi, phidot, thetadot sin phi). A frame's origin carries its
//! world x, y, z rows (tree rows of [`crate::tree`]: base = the chassis coordinates) and its
//! convective acceleration. Because the x coordinate of a body point depends on the pitch only,
//! the x row of a point of any frame holds at most the frame's pitch leaf, so the driver and the
//! axle can be guided by points of the cabin and the chassis without leaving the tree
//! structure; the y and z rows of points of the suspended cabin would hold two leaves and are
//! never built (those points act through the cabin's [`Wrench3`]). docs/model.md section 13.

use crate::tree::TRow;
use crate::vec3::{add, cross, dot, scale, Attitude, V3};

/// Number of generalised coordinates of the spatial model.
pub const NQ: usize = 16;
/// Base coordinates: the chassis.
pub const NB: usize = 5;
/// Leaves.
pub const NL: usize = NQ - NB;
pub const QX: usize = 0;
pub const QY: usize = 1;
pub const QZ: usize = 2;
pub const QROLL: usize = 3;
pub const QPITCH: usize = 4;
pub const QZE: usize = 5;
pub const QRE: usize = 6;
pub const QZC: usize = 7;
pub const QPC: usize = 8;
pub const QRC: usize = 9;
pub const QYC: usize = 10;
pub const QZD: usize = 11;
pub const QYD: usize = 12;
pub const QXD: usize = 13;
pub const QPSI: usize = 14;
pub const QYA: usize = 15;

/// A tree Jacobian row of the spatial model.
pub type SRow = TRow<NB, NQ>;

/// A point with its Jacobian: world position, velocity, x, y, z rows and convective
/// acceleration.
#[derive(Clone, Copy, Debug)]
pub struct SPoint {
    pub r: V3,
    pub v: V3,
    pub j: [SRow; 3],
    pub g: V3,
}

/// A point fixed in a frame, without its Jacobian: position, velocity, and the arm from the
/// frame origin (world axes).
#[derive(Clone, Copy, Debug)]
pub struct Loc3 {
    pub r: V3,
    pub v: V3,
    pub arm: V3,
}

/// A body frame: origin, attitude, roll and pitch rows, rates and the convective parts of
/// their accelerations.
#[derive(Clone, Copy, Debug)]
pub struct SFrame {
    pub o: SPoint,
    pub att: Attitude,
    pub jt: SRow,
    pub jp: SRow,
    pub td: f64,
    pub pd: f64,
    pub gt: f64,
    pub gp: f64,
}

impl SFrame {
    /// World angular velocity thetadot e_x + phidot n.
    #[inline(always)]
    pub fn w(&self) -> V3 {
        [self.td, self.pd * self.att.ct, self.pd * self.att.st]
    }

    /// The convective part of the world angular acceleration: gt e_x + gp n + phidot thetadot
    /// dn/dtheta.
    #[inline(always)]
    fn alpha_conv(&self) -> V3 {
        let a = &self.att;
        let q = self.pd * self.td;
        [self.gt, self.gp * a.ct - q * a.st, self.gp * a.st + q * a.ct]
    }

    /// The point fixed at body-frame coordinates `p`, without its Jacobian.
    #[inline(always)]
    pub fn locate(&self, p: V3) -> Loc3 {
        let arm = self.att.rotate(p);
        Loc3 { r: add(self.o.r, arm), v: add(self.o.v, cross(self.w(), arm)), arm }
    }

    /// The lowest point of a wheel of radius `r` [m] whose hub is fixed in this frame at
    /// body-frame coordinates `p` and which turns with the frame (its spin relative to the frame
    /// held by the driveline): r below the hub in world axes, with the velocity of that material
    /// point of the wheel, v_hub + w x (0, 0, -r), and its arm from the frame origin. A tyre's
    /// longitudinal and lateral forces act there (docs/model.md sections 3 and 13; the planar
    /// model's `Frame::below`).
    #[inline(always)]
    pub fn below(&self, p: V3, r: f64) -> Loc3 {
        let hub = self.locate(p);
        let w = self.w();
        Loc3 {
            r: [hub.r[0], hub.r[1], hub.r[2] - r],
            v: [hub.v[0] - r * w[1], hub.v[1] + r * w[0], hub.v[2]],
            arm: [hub.arm[0], hub.arm[1], hub.arm[2] - r],
        }
    }

    /// The lowest point of a wheel of radius `r` [m] in the wheel's own plane, its hub fixed in
    /// this frame at `p` and the wheel turning with the frame: the lowest point of the disc,
    /// r (0, sin theta, -cos theta) from the hub for the frame's roll theta (a cambered wheel
    /// touches the ground r sin theta aside of the hub; the pitch turns the disc in its plane
    /// and leaves its lowest point under the hub), with the velocity of that material point
    /// v_hub + w x d and its arm (the switch `wheel_plane_contact`, docs/model.md section 13).
    #[inline(always)]
    pub fn below_in_plane(&self, p: V3, r: f64) -> Loc3 {
        let hub = self.locate(p);
        let d = [0.0, r * self.att.st, -r * self.att.ct];
        Loc3 { r: add(hub.r, d), v: add(hub.v, cross(self.w(), d)), arm: add(hub.arm, d) }
    }

    /// The point fixed at `p` with its Jacobian rows: J_o + (e_x x a) jt + (n x a) jp, and its
    /// convective acceleration gamma_o + alpha_conv x a + w x (w x a). Only for frames whose
    /// roll and pitch rows do not carry two different leaves (the chassis, the axle, the hitch
    /// bodies): a suspended-cabin point has none.
    #[inline(always)]
    pub fn point(&self, p: V3) -> SPoint {
        let l = self.locate(p);
        let a = l.arm;
        let (ct, st) = (self.att.ct, self.att.st);
        let jx = self.o.j[0].plus(ct * a[2] - st * a[1], &self.jp);
        let jy = self.o.j[1].plus(-a[2], &self.jt).plus(st * a[0], &self.jp);
        let jz = self.o.j[2].plus(a[1], &self.jt).plus(-ct * a[0], &self.jp);
        let w = self.w();
        let g = add(add(self.o.g, cross(self.alpha_conv(), a)), cross(w, cross(w, a)));
        SPoint { r: l.r, v: l.v, j: [jx, jy, jz], g }
    }

    /// The x coordinate of the point fixed at `p`: position, velocity, row (J_o,x plus the pitch
    /// row; x does not depend on the roll) and convective acceleration. Valid for every frame.
    #[inline(always)]
    pub fn guide_x(&self, p: V3) -> (f64, f64, SRow, f64) {
        let l = self.locate(p);
        let a = l.arm;
        let (ct, st) = (self.att.ct, self.att.st);
        let row = self.o.j[0].plus(ct * a[2] - st * a[1], &self.jp);
        let w = self.w();
        let g = self.o.g[0] + cross(self.alpha_conv(), a)[0] + cross(w, cross(w, a))[0];
        (l.r[0], l.v[0], row, g)
    }

    /// Acceleration of the point at world arm `arm` for the generalised accelerations `qdd`:
    /// a_o + alpha x arm + w x (w x arm).
    #[inline]
    pub fn acc_at(&self, arm: V3, qdd: &[f64]) -> V3 {
        let ao = [self.o.j[0].dot(qdd) + self.o.g[0], self.o.j[1].dot(qdd) + self.o.g[1], self.o.j[2].dot(qdd) + self.o.g[2]];
        let (tdd, pdd) = (self.jt.dot(qdd) + self.gt, self.jp.dot(qdd) + self.gp);
        let q = self.pd * self.td;
        let a = &self.att;
        let alpha = [tdd, pdd * a.ct - q * a.st, pdd * a.st + q * a.ct];
        let w = self.w();
        add(add(ao, cross(alpha, arm)), cross(w, cross(w, arm)))
    }

    /// Roll and pitch accelerations [rad/s^2] of the frame for `qdd`.
    #[inline]
    pub fn angular_acc(&self, qdd: &[f64]) -> (f64, f64) {
        (self.jt.dot(qdd) + self.gt, self.jp.dot(qdd) + self.gp)
    }

    /// A frame moving in this frame along the hitch coordinate psi (rate `psid`): origin at
    /// body-frame position `p` with derivatives `dp`, `ddp` by psi; relative rotation about the
    /// body y axis by the counter-clockwise (x-z plane) angle of (cos, sin) `cs` with
    /// derivatives `dth`, `ddth` by psi, i.e. the pitch less that angle (docs/model.md section
    /// 12). For a frame whose pitch row is a base row (the chassis).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn moving(&self, psid: f64, p: V3, dp: V3, ddp: V3, cs: (f64, f64), dth: f64, ddth: f64) -> SFrame {
        let mut o = self.point(p);
        let rdp = self.att.rotate(dp);
        let rddp = self.att.rotate(ddp);
        for k in 0..3 {
            o.j[k].bump(QPSI, rdp[k]);
        }
        o.v = add(o.v, scale(rdp, psid));
        o.g = add(add(o.g, scale(cross(self.w(), rdp), 2.0 * psid)), scale(rddp, psid * psid));
        let (c, s) = cs;
        let a = &self.att;
        // pitch phi - angle: cos = cp c + sp s, sin = sp c - cp s
        let att = Attitude { ct: a.ct, st: a.st, cp: a.cp * c + a.sp * s, sp: a.sp * c - a.cp * s };
        let mut jp = self.jp;
        jp.bump(QPSI, -dth);
        SFrame { o, att, jt: self.jt, jp, td: self.td, pd: self.pd - dth * psid, gt: self.gt, gp: self.gp - ddth * psid * psid }
    }
}

/// The chassis frame: origin at the chassis CG displaced by (x_b, y_b, z_b) from `r0`, roll
/// theta_b and pitch phi_b.
#[inline(always)]
pub fn chassis_frame(q: &[f64], qd: &[f64], r0: V3) -> SFrame {
    let o = SPoint {
        r: [r0[0] + q[QX], r0[1] + q[QY], r0[2] + q[QZ]],
        v: [qd[QX], qd[QY], qd[QZ]],
        j: [SRow::unit(QX, 1.0), SRow::unit(QY, 1.0), SRow::unit(QZ, 1.0)],
        g: [0.0; 3],
    };
    SFrame { o, att: Attitude::new(q[QROLL], q[QPITCH]), jt: SRow::unit(QROLL, 1.0), jp: SRow::unit(QPITCH, 1.0), td: qd[QROLL], pd: qd[QPITCH], gt: 0.0, gp: 0.0 }
}

/// Resultant force `f` [N] and moment `m` [N m] (world axes) about a frame origin of forces at
/// points of the frame.
#[derive(Clone, Copy, Debug, Default)]
pub struct Wrench3 {
    pub f: V3,
    pub m: V3,
}

impl Wrench3 {
    /// Add the force `f` acting at world arm `arm` from the origin.
    #[inline(always)]
    pub fn add(&mut self, arm: V3, f: V3) {
        self.f = add(self.f, f);
        self.m = add(self.m, cross(arm, f));
    }

    /// Add the vertical force `fz` acting at `arm` ([`Wrench3::add`] with the zero products left out).
    #[inline(always)]
    pub fn add_z(&mut self, arm: V3, fz: f64) {
        self.f[2] += fz;
        self.m[0] += arm[1] * fz;
        self.m[1] -= arm[0] * fz;
    }

    /// Add the horizontal force (`fx`, `fy`) acting at `arm`.
    #[inline(always)]
    pub fn add_xy(&mut self, arm: V3, fx: f64, fy: f64) {
        self.f[0] += fx;
        self.f[1] += fy;
        self.m[0] -= arm[2] * fy;
        self.m[1] += arm[2] * fx;
        self.m[2] += arm[0] * fy - arm[1] * fx;
    }

    /// Add the generalised force of the wrench on `frame` to `q`: the virtual power of f and m
    /// is f . v_o + m . w, with w = thetadot e_x + phidot n, so J_o^T f + m_x jt + (n . m) jp.
    #[inline(always)]
    pub fn apply(&self, frame: &SFrame, q: &mut [f64; NQ]) {
        // the base entries a row kind can have (assembly.rs): x rows x_b and the pitch, y and z
        // rows their translation, the roll and the pitch, the angular rows their own
        let add = |u: &SRow, s: f64, idx: &[usize], q: &mut [f64; NQ]| {
            for &a in idx {
                q[a] += s * u.base[a];
            }
            if u.leaf != NQ {
                q[u.leaf] += s * u.v;
            }
        };
        add(&frame.o.j[0], self.f[0], &[QX, QPITCH], q);
        add(&frame.o.j[1], self.f[1], &[QY, QROLL, QPITCH], q);
        add(&frame.o.j[2], self.f[2], &[QZ, QROLL, QPITCH], q);
        add(&frame.jt, self.m[0], &[QROLL], q);
        add(&frame.jp, dot(frame.att.pitch_axis(), self.m), &[QPITCH], q);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A state of the chassis and the hitch: positions and rates.
    fn state() -> ([f64; NQ], [f64; NQ]) {
        let mut q = [0.0; NQ];
        let mut qd = [0.0; NQ];
        for i in 0..NQ {
            q[i] = 0.03 * ((i as f64) * 1.7).sin();
            qd[i] = 0.4 * ((i as f64) * 0.9 + 0.3).cos();
        }
        (q, qd)
    }

    #[test]
    fn point_rows_and_convective_terms_match_finite_differences() {
        let (q, qd) = state();
        let p = [0.7, -0.35, 0.42];
        let pos = |q: &[f64; NQ]| chassis_frame(q, &[0.0; NQ], [0.1, 0.0, 0.8]).locate(p).r;
        // velocity: J qd from the rows, and from a difference of positions along qd
        let fr = chassis_frame(&q, &qd, [0.1, 0.0, 0.8]);
        let pt = fr.point(p);
        let h = 1e-6;
        let step = |s: f64| -> [f64; NQ] { core::array::from_fn(|i| q[i] + s * qd[i]) };
        let (rp, rm) = (pos(&step(h)), pos(&step(-h)));
        for k in 0..3 {
            let fd = (rp[k] - rm[k]) / (2.0 * h);
            assert!((pt.j[k].dot(&qd) - fd).abs() < 1e-8, "{k}: {} vs {fd}", pt.j[k].dot(&qd));
            assert!((pt.v[k] - fd).abs() < 1e-8);
        }
        // acceleration along a path with zero generalised acceleration: the convective term
        let (r2, r0) = (pos(&step(2e-4)), pos(&step(0.0)));
        let r1 = pos(&step(-2e-4));
        for k in 0..3 {
            let fd = (r2[k] - 2.0 * r0[k] + r1[k]) / 4e-8;
            assert!((pt.g[k] - fd).abs() < 1e-5, "{k}: {} vs {fd}", pt.g[k]);
        }
    }

    #[test]
    fn a_wrench_does_the_virtual_work_of_its_forces() {
        let (q, qd) = state();
        let ch = chassis_frame(&q, &qd, [0.0; 3]);
        let fr = ch.moving(qd[QPSI], [-0.9, 0.0, -0.2], [0.1, 0.0, 0.3], [-0.2, 0.0, 0.05], (0.99, 0.141), 0.7, -0.2);
        let pts = [([0.3, 0.2, -0.1], [120.0, 35.0, -40.0]), ([-0.25, -0.5, 0.4], [-15.0, -60.0, 300.0])];
        let mut w = Wrench3::default();
        let mut dense = [0.0; NQ];
        for (p, f) in pts {
            let point = fr.point(p);
            w.add(fr.locate(p).arm, f);
            for k in 0..3 {
                point.j[k].add_to(f[k], &mut dense);
            }
        }
        // the special forms of add agree with it
        let mut w2 = Wrench3::default();
        w2.add_z(pts[0].0, 7.0);
        w2.add_xy(pts[1].0, -3.0, 5.0);
        let mut w3 = Wrench3::default();
        w3.add(pts[0].0, [0.0, 0.0, 7.0]);
        w3.add(pts[1].0, [-3.0, 5.0, 0.0]);
        for k in 0..3 {
            assert!((w2.f[k] - w3.f[k]).abs() < 1e-14 && (w2.m[k] - w3.m[k]).abs() < 1e-14);
        }
        let mut qw = [0.0; NQ];
        w.apply(&fr, &mut qw);
        for i in 0..NQ {
            assert!((qw[i] - dense[i]).abs() < 1e-12, "{i}: {} vs {}", qw[i], dense[i]);
        }
        // the x guide agrees with the point's x row
        let (x, vx, row, gx) = fr.guide_x([0.3, 0.2, -0.1]);
        let pt = fr.point([0.3, 0.2, -0.1]);
        assert_eq!((x, vx, gx), (pt.r[0], pt.v[0], pt.g[0]));
        assert_eq!(row, pt.j[0]);
        // and a located point's acceleration is J qdd + gamma
        let qdd: [f64; NQ] = core::array::from_fn(|i| (i as f64 * 0.37).sin());
        let a = fr.acc_at(fr.locate([0.3, 0.2, -0.1]).arm, &qdd);
        for k in 0..3 {
            assert!((a[k] - (pt.j[k].dot(&qdd) + pt.g[k])).abs() < 1e-12);
        }
    }
}
