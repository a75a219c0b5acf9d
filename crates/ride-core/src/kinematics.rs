//! Velocity transformation from the generalised coordinates to bodies and points.
//!
//! Every body frame and every point where a force acts carries its world position, its velocity,
//! its Jacobian with respect to the generalised velocities (velocity = J qdot) and its convective
//! acceleration gamma = Jdot qdot, so that its acceleration is J qddot + gamma. Generalised forces
//! follow as J^T f (virtual work), which keeps every force element energy-consistent.

use crate::vec2::{add, dot, perp, scale, V2};

/// Number of generalised coordinates: x_b, z_b, phi_b, z_e, z_c, phi_c, z_d, psi_1.
pub const NQ: usize = 8;
pub const QX: usize = 0;
pub const QZ: usize = 1;
pub const QPHI: usize = 2;
pub const QZE: usize = 3;
pub const QZC: usize = 4;
pub const QPHIC: usize = 5;
pub const QZD: usize = 6;
pub const QPSI: usize = 7;

pub type Row = [f64; NQ];

#[inline]
pub fn row_dot(r: &Row, v: &[f64]) -> f64 {
    let mut s = 0.0;
    for i in 0..NQ {
        s += r[i] * v[i];
    }
    s
}

/// A point: world position, velocity, Jacobian rows (x and z) and convective acceleration.
#[derive(Clone, Copy, Debug)]
pub struct Point {
    pub r: V2,
    pub v: V2,
    pub j: [Row; 2],
    pub g: V2,
}

/// A point fixed in a frame, without its Jacobian: world position, velocity and the lever arm
/// from the frame origin (world axes). A force element acting there adds to the frame's
/// [`Wrench`] instead of carrying its own Jacobian rows.
#[derive(Clone, Copy, Debug)]
pub struct Loc {
    pub r: V2,
    pub v: V2,
    pub arm: V2,
}

/// Resultant force `f` [N] and moment `m` [N m] (counter-clockwise) about a frame origin of
/// forces acting at points of the frame.
#[derive(Clone, Copy, Debug, Default)]
pub struct Wrench {
    pub f: V2,
    pub m: f64,
}

impl Wrench {
    /// Add the force `f` acting at lever arm `arm` from the origin.
    #[inline(always)]
    pub fn add(&mut self, arm: V2, f: V2) {
        self.f = add(self.f, f);
        self.m += dot(perp(arm), f);
    }

    /// Add the generalised force of the wrench on `frame` to `q`: a point at lever arm a has
    /// the Jacobian J_o + perp(a) j_a, so the virtual work of a force F there is
    /// (J_o^T F + j_a perp(a).F) qdot, summed to J_o^T f + j_a m.
    #[inline(always)]
    pub fn apply(&self, frame: &Frame, q: &mut Row) {
        for i in 0..NQ {
            q[i] += frame.o.j[0][i] * self.f[0] + frame.o.j[1][i] * self.f[1] + frame.ja[i] * self.m;
        }
    }
}

/// A rigid-body frame: a point (its origin) plus cos and sin `cs` of its counter-clockwise angle,
/// the angular rate `w`, its Jacobian row `ja` and its convective angular acceleration `ga`.
#[derive(Clone, Copy, Debug)]
pub struct Frame {
    pub o: Point,
    pub cs: (f64, f64),
    pub w: f64,
    pub ja: Row,
    pub ga: f64,
}

impl Frame {
    /// The point fixed in this frame at local coordinates `p`.
    #[inline(always)]
    pub fn point(&self, p: V2) -> Point {
        let (c, s) = self.cs;
        let rp = [c * p[0] - s * p[1], s * p[0] + c * p[1]];
        let prp = perp(rp);
        let mut j = self.o.j;
        for i in 0..NQ {
            j[0][i] += prp[0] * self.ja[i];
            j[1][i] += prp[1] * self.ja[i];
        }
        Point {
            r: add(self.o.r, rp),
            v: add(self.o.v, scale(prp, self.w)),
            j,
            g: add(add(self.o.g, scale(prp, self.ga)), scale(rp, -self.w * self.w)),
        }
    }

    /// The point fixed in this frame at local coordinates `p`, without its Jacobian.
    #[inline(always)]
    pub fn locate(&self, p: V2) -> Loc {
        let (c, s) = self.cs;
        let arm = [c * p[0] - s * p[1], s * p[0] + c * p[1]];
        Loc { r: add(self.o.r, arm), v: add(self.o.v, scale(perp(arm), self.w)), arm }
    }

    /// A frame whose origin moves in this frame along a path of coordinate `k`: local position
    /// `p`, first and second derivatives `dp`, `ddp` with respect to q_k; relative rotation with
    /// (cos, sin) `cs_rel` and angle derivatives `dth`, `ddth`. `qd_k` is the current rate of q_k.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn moving(&self, k: usize, qd_k: f64, p: V2, dp: V2, ddp: V2, cs_rel: (f64, f64), dth: f64, ddth: f64) -> Frame {
        let base = self.point(p);
        let (c, s) = self.cs;
        let rdp = [c * dp[0] - s * dp[1], s * dp[0] + c * dp[1]];
        let rddp = [c * ddp[0] - s * ddp[1], s * ddp[0] + c * ddp[1]];
        let mut o = base;
        o.j[0][k] += rdp[0];
        o.j[1][k] += rdp[1];
        o.v = add(o.v, scale(rdp, qd_k));
        let cor = scale(perp(rdp), 2.0 * self.w * qd_k);
        o.g = add(add(o.g, cor), scale(rddp, qd_k * qd_k));
        let mut ja = self.ja;
        ja[k] += dth;
        // compose with the relative rotation (cos, sin) = cs_rel
        let cs = (c * cs_rel.0 - s * cs_rel.1, s * cs_rel.0 + c * cs_rel.1);
        Frame { o, cs, w: self.w + dth * qd_k, ja, ga: self.ga + ddth * qd_k * qd_k }
    }
}

/// The chassis frame: origin at the chassis centre of gravity displaced by (x_b, z_b) from its
/// static position `r0`, pitch phi_b positive nose-down, i.e. counter-clockwise angle -phi_b.
#[inline(always)]
pub fn chassis_frame(q: &[f64], qd: &[f64], r0: V2) -> Frame {
    let mut j = [[0.0; NQ]; 2];
    j[0][QX] = 1.0;
    j[1][QZ] = 1.0;
    let mut ja = [0.0; NQ];
    ja[QPHI] = -1.0;
    Frame {
        o: Point { r: [r0[0] + q[QX], r0[1] + q[QZ]], v: [qd[QX], qd[QZ]], j, g: [0.0, 0.0] },
        cs: { let (s, c) = (-q[QPHI]).sin_cos(); (c, s) },
        w: -qd[QPHI],
        ja,
        ga: 0.0,
    }
}

/// A point whose horizontal motion is that of `guide` and whose height is `z0 + q_k` (axle,
/// driver: guided horizontally by the body that carries them, free vertically).
#[inline(always)]
pub fn guided_point(guide: &Point, k: usize, z0: f64, q: &[f64], qd: &[f64]) -> Point {
    let mut j = [[0.0; NQ]; 2];
    j[0] = guide.j[0];
    j[1][k] = 1.0;
    Point { r: [guide.r[0], z0 + q[k]], v: [guide.v[0], qd[k]], j, g: [guide.g[0], 0.0] }
}

/// A frame guided horizontally by `guide`, with free height `z0 + q_kz` and free pitch q_kphi
/// (positive nose-down) about the design attitude `a0`: the suspended cabin.
#[inline(always)]
pub fn guided_frame(guide: &Point, kz: usize, kphi: usize, z0: f64, a0: f64, q: &[f64], qd: &[f64]) -> Frame {
    let o = guided_point(guide, kz, z0, q, qd);
    let mut ja = [0.0; NQ];
    ja[kphi] = -1.0;
    let (s, c) = (a0 - q[kphi]).sin_cos();
    Frame { o, cs: (c, s), w: -qd[kphi], ja, ga: 0.0 }
}
