//! Output channels of the spatial model: every channel of the planar model under its name and
//! for the same quantity (loads and forces of both sides summed, the strut's travel, rate and
//! pressures the mean of the two cylinders and circuits, its gas volumes and flows summed, so
//! that with identical strips and a symmetric tractor they are the planar model's), then the
//! three axes of the seat and the cabin floor, the roll of chassis, axle and cabin, the lateral
//! accelerations, and the per-wheel and per-cylinder values. Accelerations in world axes.
//!
//! [`SpatialModel::outputs_with`] evaluates the kinematics and every element force at the
//! state and takes the accelerations given (the derivative of the integrator's dense output);
//! [`SpatialModel::outputs_in`] evaluates the equations of motion for them. docs/model.md
//! section 15.

use super::forces::SForces;
use super::kinematics::*;
use super::{SKin, SpatialModel, ModelError, NY, Y_VA, Y_VB};
use crate::road::WheelTracks;

/// Output channels, SI units: the planar model's 32 first, in its order.
pub const CHANNELS: [&str; 68] = [
    // the planar channels (model/outputs.rs), the same quantities
    "seat_acc_z", "cabin_floor_acc_z", "cabin_acc_z", "cabin_acc_pitch", "chassis_acc_x", "chassis_acc_z",
    "chassis_acc_pitch", "implement_acc_z", "implement_acc_pitch", "front_tyre_load", "rear_tyre_load",
    "front_tyre_dynamic_load", "rear_tyre_dynamic_load", "front_tyre_longitudinal_force",
    "rear_tyre_longitudinal_force", "strut_deflection", "strut_velocity", "strut_force", "strut_hydraulic_force",
    "strut_friction_force", "accumulator_a_pressure", "accumulator_b_pressure", "accumulator_a_volume",
    "accumulator_b_volume", "chamber_1_pressure", "chamber_2_pressure", "valve9_flow", "cabin_front_mount_force",
    "cabin_rear_mount_force", "seat_force", "lift_rod_force", "implement_x_acc",
    // the three axes, roll and lateral
    "seat_acc_x", "seat_acc_y", "cabin_floor_acc_x", "cabin_floor_acc_y", "cabin_acc_y", "cabin_acc_roll",
    "chassis_acc_y", "chassis_acc_roll", "axle_acc_z", "axle_acc_roll", "implement_acc_y",
    // per wheel, per side
    "front_left_tyre_load", "front_right_tyre_load", "rear_left_tyre_load", "rear_right_tyre_load",
    "front_left_tyre_dynamic_load", "front_right_tyre_dynamic_load", "rear_left_tyre_dynamic_load",
    "rear_right_tyre_dynamic_load", "front_tyre_lateral_force", "rear_tyre_lateral_force",
    "left_strut_deflection", "right_strut_deflection", "left_strut_force", "right_strut_force",
    "cabin_lateral_mount_force", "seat_lateral_force", "seat_longitudinal_force", "implement_sway",
    "implement_sway_force",
    // what accelerometers fixed to the seat pad and to the cabin floor read: the specific force
    // a - g in the cabin's axes, less its static value (g on z)
    "seat_pad_acc_x", "seat_pad_acc_y", "seat_pad_acc_z", "cabin_floor_sensor_acc_x",
    "cabin_floor_sensor_acc_y", "cabin_floor_sensor_acc_z",
];

/// Number of output channels.
pub const NCH: usize = CHANNELS.len();

impl SpatialModel {
    /// Every channel at (t, y) with the accelerations of the equations of motion, in the regime
    /// `lock`.
    pub fn outputs_in(&self, t: f64, y: &[f64], road: &WheelTracks, lock: Option<u32>, out: &mut [f64]) -> Result<(), ModelError> {
        let mut dy = [0.0; NY];
        let k = self.kin(y);
        if k.hitch_failed {
            return Err(self.hitch_error(y));
        }
        let f = self.finish_with(t, y, road, &k, &mut dy, lock, [None; 2])?;
        self.channels(y, &k, &f, &dy[NQ..2 * NQ], out);
        Ok(())
    }

    /// Every channel at (t, y) with the generalised accelerations `qdd` given, in the regime
    /// `lock` (the element forces are evaluated, the mass matrix is not).
    pub fn outputs_with(&self, t: f64, y: &[f64], qdd: &[f64], road: &WheelTracks, lock: Option<u32>, out: &mut [f64]) -> Result<(), ModelError> {
        let k = self.kin(y);
        if k.hitch_failed {
            return Err(self.hitch_error(y));
        }
        let f = self.forces_with(t, y, &k, road, lock, [None; 2]);
        self.channels(y, &k, &f, qdd, out);
        Ok(())
    }

    fn channels(&self, y: &[f64], k: &SKin, f: &SForces, qdd: &[f64], out: &mut [f64]) {
        let c = &self.cfg;
        let sw = c.c.sw;
        let pre = &self.pre;
        let pt = |p: &SPoint| -> [f64; 3] { core::array::from_fn(|i| p.j[i].dot(qdd) + p.g[i]) };
        let seat = pt(&k.driver);
        let floor = k.cabin.acc_at(k.seat.arm, qdd);
        let cabin = pt(&k.cabin.o);
        let (cabin_roll, cabin_pitch) = k.cabin.angular_acc(qdd);
        out[0] = seat[2];
        out[1] = floor[2];
        out[2] = cabin[2];
        out[3] = cabin_pitch;
        out[4] = qdd[QX];
        out[5] = qdd[QZ];
        out[6] = qdd[QPITCH];
        match &k.hitch {
            Some(h) => {
                let a = pt(&h.implement.o);
                out[7] = a[2];
                out[8] = h.implement.angular_acc(qdd).1;
                out[31] = a[0];
                out[42] = a[1];
                out[30] = f.lift;
                let h0 = self.design().hitch.as_ref().expect("design hitch");
                out[60] = (h.b_imp.r[1] - h0.b_imp.r[1]) - (h.b_link.r[1] - h0.b_link.r[1]);
                out[61] = f.sway;
            }
            None => {
                for i in [7, 8, 31, 42, 30, 60, 61] {
                    out[i] = 0.0;
                }
            }
        }
        out[9] = f.tyre[0] + f.tyre[1];
        out[10] = f.tyre[2] + f.tyre[3];
        out[11] = out[9] - (pre.tyre[0] + pre.tyre[1]);
        out[12] = out[10] - (pre.tyre[2] + pre.tyre[3]);
        out[13] = f.fx[0] + f.fx[1];
        out[14] = f.fx[2] + f.fx[3];
        let (l, r) = (&f.cyl[0], &f.cyl[1]);
        let (cl, cr) = (&f.circ[0], &f.circ[1]);
        if sw.front_suspension {
            out[15] = 0.5 * (l.s + r.s);
            out[16] = 0.5 * (l.sdot + r.sdot);
            out[17] = l.force + r.force;
            out[18] = l.f_hyd + r.f_hyd;
            out[19] = l.f_fric + r.f_fric;
            out[20] = 0.5 * (cl.p_a + cr.p_a);
            out[21] = 0.5 * (cl.p_b + cr.p_b);
            out[24] = 0.5 * (cl.p1 + cr.p1);
            out[25] = 0.5 * (cl.p2 + cr.p2);
            out[26] = cl.q_9 + cr.q_9;
        } else {
            for i in [15, 16, 17, 18, 19, 20, 21, 24, 25, 26] {
                out[i] = 0.0;
            }
        }
        out[22] = y[Y_VA[0]] + y[Y_VA[1]];
        out[23] = y[Y_VB[0]] + y[Y_VB[1]];
        out[27] = f.mount_z[0] + f.mount_z[1];
        out[28] = f.mount_z[2] + f.mount_z[3];
        out[29] = f.seat[2];
        out[32] = seat[0];
        out[33] = seat[1];
        out[34] = floor[0];
        out[35] = floor[1];
        out[36] = cabin[1];
        out[37] = cabin_roll;
        out[38] = qdd[QY];
        out[39] = qdd[QROLL];
        out[40] = pt(&k.axle.o)[2];
        out[41] = k.axle.angular_acc(qdd).0;
        for i in 0..4 {
            out[43 + i] = f.tyre[i];
            out[47 + i] = f.tyre[i] - pre.tyre[i];
        }
        out[51] = f.fy[0] + f.fy[1];
        out[52] = f.fy[2] + f.fy[3];
        out[53] = if sw.front_suspension { l.s } else { 0.0 };
        out[54] = if sw.front_suspension { r.s } else { 0.0 };
        out[55] = if sw.front_suspension { l.force } else { 0.0 };
        out[56] = if sw.front_suspension { r.force } else { 0.0 };
        out[57] = f.mount_y.iter().sum();
        out[58] = f.seat[1];
        out[59] = f.seat[0];
        let g = c.c.g;
        for (base, a) in [(62, seat), (65, floor)] {
            let sensed = sensor_reading(&k.cabin.att, a, g);
            out[base..base + 3].copy_from_slice(&sensed);
        }
    }
}

/// What an accelerometer fixed to a body of attitude `att` reads at a point of world
/// acceleration `a` [m/s^2]: the specific force a - g_vec (g_vec = (0, 0, -g)) in the body's
/// axes, less its value at rest (g on z). Lateral: y'' cos theta + (z'' + g) sin theta, so
/// that a cabin rolled by theta adds g sin theta to the lateral reading (ISO 2631-1 measures
/// on the seat surface, in the axes of the seated body: clause 4 and Figure 1).
#[inline(always)]
pub fn sensor_reading(att: &crate::vec3::Attitude, a: [f64; 3], g: f64) -> [f64; 3] {
    let b = att.unrotate([a[0], a[1], a[2] + g]);
    [b[0], b[1], b[2] - g]
}
