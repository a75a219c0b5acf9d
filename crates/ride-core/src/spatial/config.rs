//! The spatial model's configuration: the planar [`Config`] (every planar parameter and
//! derivation: strut, hitch, masses, tyre coefficients, mount and seat positions) extended by
//! the spatial parameters (track widths, roll and yaw inertias, lateral positions of the
//! cylinders and the silent blocks, lateral tyre, block and seat data, the implement's sway
//! restraint), split per side.
//!
//! The parameters and their sources are listed in docs/model.md section 15; the planar
//! quantities "of both tyres together" (stiffness, damping, slip stiffness) are split half per
//! side, and each front cylinder is the planar strut scaled by 1/2
//! ([`crate::elements::strut::StrutParams::scaled`]; docs/model.md section 13).

use std::collections::HashMap;

use crate::config::{get, Config, ConfigError, Readings, StrutStatic, Switches};
use crate::elements::strut::StrutParams;
use crate::vec3::V3;

/// The wheels, in the order of every per-wheel array: front left, front right, rear left, rear
/// right (left = +y).
pub const WHEELS: [&str; 4] = ["front_left", "front_right", "rear_left", "rear_right"];

/// Switches of the spatial model beyond the planar ones ([`Switches`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialSwitches {
    /// The driver has a fore-aft compliance on the seat (else guided fore-aft by the seat
    /// base, as in the planar model).
    pub seat_fore_aft: bool,
    /// The two cylinders' circuits cross-connected: the piston chamber of each cylinder with
    /// the rod chamber of the other (a roll-stiffening link; docs/model.md section 13).
    pub cross_connected: bool,
    /// The tyres touch the ground at the lowest point of the wheel in its own plane, r sin
    /// theta aside of the hub when the carrier rolls by theta, where the vertical tyre force
    /// then acts (else r below the hub in world axes, the force on the hub's vertical;
    /// docs/model.md section 13).
    pub wheel_plane_contact: bool,
}

impl Default for SpatialSwitches {
    fn default() -> Self {
        SpatialSwitches { seat_fore_aft: true, cross_connected: false, wheel_plane_contact: false }
    }
}

/// Everything the spatial model needs, in SI units, per wheel and per cylinder.
#[derive(Clone, Debug)]
pub struct SpatialConfig {
    /// The planar configuration: switches, masses, the strut, the hitch, the planar geometry.
    pub c: Config,
    pub ssw: SpatialSwitches,
    /// Each front cylinder: the planar strut scaled by 1/2.
    pub strut: StrutParams,
    /// The orifices of each circuit (left, right): the cylinder's ([`SpatialConfig::strut`])
    /// unless controlled valves 5 and 7 are in series with them
    /// (`crate::assembly::RideModel::with_valves`); only the circuits' flows read them.
    pub circuit: [StrutParams; 2],
    /// Roll (body x) and yaw (body z) inertias [kg m^2] of the chassis, the cabin and the
    /// implement, and the roll inertia of the front axle (its only inertia).
    pub i_bx: f64,
    pub i_bz: f64,
    pub i_cx: f64,
    pub i_cz: f64,
    pub i_ax: f64,
    pub i_az: f64,
    pub i_ex: f64,
    /// Per wheel (FL, FR, RL, RR): vertical stiffness [N/m] and damping [N s/m], longitudinal
    /// and lateral relaxation spring stiffness C / sigma [N/m] and relaxation length [m].
    pub k_t: [f64; 4],
    pub c_t: [f64; 4],
    pub kx: [f64; 4],
    pub sigma_x: [f64; 4],
    /// Per wheel: the longitudinal damper C / v [N s/m] of the parallel reading of eq. 29-30
    /// (docs/model.md section 11; 0 with the relaxation damper switched off).
    pub cx: [f64; 4],
    pub ky: [f64; 4],
    pub sigma_y: [f64; 4],
    /// Per block (FL, FR, RL, RR): vertical and lateral stiffness [N/m], damping [N s/m].
    pub k_mz: [f64; 4],
    pub c_mz: [f64; 4],
    pub k_my: [f64; 4],
    pub c_my: [f64; 4],
    /// Seat lateral and fore-aft stiffness [N/m] and damping [N s/m].
    pub k_dy: f64,
    pub c_dy: f64,
    pub k_dx: f64,
    pub c_dx: f64,
    /// Implement sway restraint (check chains, stabilisers) [N/m], [N s/m].
    pub k_sway: f64,
    pub c_sway: f64,
    // geometry, chassis frame (origin chassis CG, x forward, y left, z up) unless stated
    /// Front axle centre (the pendulum pivot, at the hub height).
    pub p_axle: V3,
    /// Rear hubs (RL, RR).
    pub p_rear_hub: [V3; 2],
    /// In the axle frame: front hubs (FL, FR), cylinder bottoms (L, R).
    pub a_front_hub: [V3; 2],
    pub a_cyl: [V3; 2],
    /// Wheel radii per wheel [m]: the contact is the wheel's lowest point, this far below the
    /// hub in world axes ([`crate::spatial::kinematics::SFrame::below`]).
    pub radius: [f64; 4],
    /// Cylinder tops (L, R).
    pub p_cyl: [V3; 2],
    /// Cabin centre of gravity; silent blocks on the chassis (FL, FR, RL, RR) and, in the cabin
    /// frame, on the cabin; the seat base in the cabin frame.
    pub p_cabin: V3,
    pub p_mount_lo: [V3; 4],
    pub c_mount_hi: [V3; 4],
    pub c_seat: V3,
    /// The cabin end of the seat's lateral and fore-aft spring-dampers, in the cabin frame:
    /// `seat.horizontal_spring_height` above the seat base (docs/model.md section 15).
    pub c_seat_horizontal: V3,
    /// Lateral position of the vehicle's centre plane in the chassis frame (minus the lateral
    /// offset of the chassis CG): the plane of the hitch, the cabin and the seat.
    pub y_centre: f64,
}

impl SpatialConfig {
    /// Build from dotted-name SI values, the planar switches, the spatial ones and the forward
    /// speed [m/s], with the default readings.
    pub fn new(m: &HashMap<String, f64>, sw: Switches, ssw: SpatialSwitches, speed: f64) -> Result<SpatialConfig, ConfigError> {
        SpatialConfig::with_readings(m, sw, ssw, speed, Readings::default())
    }

    /// [`SpatialConfig::new`] with the readings of the paper's garbled parts (docs/model.md
    /// section 11): those of the element laws (seal friction, orifices, vertical and
    /// longitudinal tyres) as in the planar model; of the strut's static state only `level`
    /// (one level-controlled pressure in both circuits; the other readings move the planar
    /// model's rest away from its design pose, which the spatial statics do not solve).
    pub fn with_readings(m: &HashMap<String, f64>, sw: Switches, ssw: SpatialSwitches, speed: f64, reading: Readings) -> Result<SpatialConfig, ConfigError> {
        if reading.strut_static != StrutStatic::Level {
            return Err(ConfigError(format!(
                "reading.strut_static = {:?}: the spatial model supports 'level' only (docs/model.md section 14)",
                match reading.strut_static {
                    StrutStatic::Level => "level",
                    StrutStatic::Precharge => "precharge",
                    StrutStatic::RodPrecharge => "rod_precharge",
                    StrutStatic::Paper => "paper",
                }
            )));
        }
        let c = Config::with_readings(m, sw, speed, reading)?;
        let p = |k: &str| get(m, k);
        let damp = |k: &str| -> Result<f64, ConfigError> { if sw.damping { p(k) } else { Ok(0.0) } };
        let half = |v: f64| 0.5 * v;
        let e = p("chassis.cg_lateral_offset")?;
        let yc = -e;
        let (tf, tr) = (p("chassis.front_track")?, p("chassis.rear_track")?);
        if !(tf > 0.0 && tr > 0.0) {
            return Err(ConfigError(format!("chassis.front_track = {tf} m, chassis.rear_track = {tr} m must be > 0")));
        }
        let b_c = p("strut.lateral_position")?;
        let (h_b, l_f, l_r) = (p("chassis.cg_height")?, p("chassis.front_axle_distance")?, p("chassis.rear_axle_distance")?);
        let (r_f, r_r) = (p("tyre_front.radius")?, p("tyre_rear.radius")?);
        let p_axle = [l_f, yc, r_f - h_b];
        let side = [1.0, -1.0];
        let xz = |v: crate::vec2::V2| [v[0], yc, v[1]];
        let (mf_y, mr_y) = (p("cabin.front_mount_y")?, p("cabin.rear_mount_y")?);
        let lo = [c.p_mount_f_chassis, c.p_mount_f_chassis, c.p_mount_r_chassis, c.p_mount_r_chassis];
        let hi = [c.p_mount_f_cabin, c.p_mount_f_cabin, c.p_mount_r_cabin, c.p_mount_r_cabin];
        let my = [mf_y, -mf_y, mr_y, -mr_y];
        let per_axle = |front: f64, rear: f64| [half(front), half(front), half(rear), half(rear)];
        let (cf, cr) = (p("tyre_front.cornering_stiffness")?, p("tyre_rear.cornering_stiffness")?);
        let (syf, syr) = (p("tyre_front.lateral_relaxation_length")?, p("tyre_rear.lateral_relaxation_length")?);
        Ok(SpatialConfig {
            ssw,
            strut: c.strut.scaled(0.5),
            circuit: [c.strut.scaled(0.5); 2],
            i_bx: p("chassis.roll_inertia")?,
            i_bz: p("chassis.yaw_inertia")?,
            i_cx: p("cabin.roll_inertia")?,
            i_cz: p("cabin.yaw_inertia")?,
            i_ax: p("implement.roll_inertia")?,
            i_az: p("implement.yaw_inertia")?,
            i_ex: p("axle.roll_inertia")?,
            k_t: per_axle(c.k_tf, c.k_tr),
            c_t: per_axle(c.c_tf, c.c_tr),
            kx: per_axle(c.kx_f, c.kx_r),
            sigma_x: [c.sigma_f, c.sigma_f, c.sigma_r, c.sigma_r],
            cx: per_axle(c.cx_f, c.cx_r),
            ky: per_axle(cf / syf, cr / syr),
            sigma_y: [syf, syf, syr, syr],
            k_mz: per_axle(c.k_mf, c.k_mr),
            c_mz: per_axle(c.c_mf, c.c_mr),
            k_my: per_axle(p("cabin.front_mount_lateral_stiffness")?, p("cabin.rear_mount_lateral_stiffness")?),
            c_my: per_axle(damp("cabin.front_mount_lateral_damping")?, damp("cabin.rear_mount_lateral_damping")?),
            k_dy: p("seat.lateral_stiffness")?,
            c_dy: damp("seat.lateral_damping")?,
            k_dx: p("seat.longitudinal_stiffness")?,
            c_dx: damp("seat.longitudinal_damping")?,
            k_sway: p("hitch.sway_stiffness")?,
            c_sway: damp("hitch.sway_damping")?,
            p_axle,
            p_rear_hub: side.map(|s| [-l_r, yc + s * 0.5 * tr, r_r - h_b]),
            a_front_hub: side.map(|s| [0.0, s * 0.5 * tf, 0.0]),
            radius: [r_f, r_f, r_r, r_r],
            a_cyl: side.map(|s| [0.0, s * b_c, 0.0]),
            p_cyl: side.map(|s| [l_f, yc + s * b_c, r_f - h_b]),
            p_cabin: xz(c.p_cabin),
            p_mount_lo: core::array::from_fn(|i| [lo[i][0], yc + my[i], lo[i][1]]),
            c_mount_hi: core::array::from_fn(|i| [hi[i][0], my[i], hi[i][1]]),
            c_seat: [c.p_seat_cabin[0], 0.0, c.p_seat_cabin[1]],
            c_seat_horizontal: [c.p_seat_cabin[0], 0.0, c.p_seat_cabin[1] + p("seat.horizontal_spring_height")?],
            y_centre: yc,
            c,
        })
    }
}
