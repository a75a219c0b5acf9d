//! Control of the strut's valves (issue 22): the laws that turn sensor signals into a damping
//! demand ([`laws`]), the sensors' own dynamics ([`sensor`]), and the command that makes a
//! strut's orifices give a demanded damping ([`laws::command_for_damping`]).
//!
//! Sign conventions (the strut of `elements/strut`): velocities are vertical and positive up;
//! `v_body` is the chassis' absolute velocity at the axle, `v_axle` the axle's, and the relative
//! velocity `v_rel = v_body - v_axle` is positive while the strut extends. A damper of
//! coefficient c pushes the body with -c v_rel and the axle with +c v_rel.
//!
//! The laws are pure functions of one control update; the control loop (a fixed rate, the
//! command held between updates, the valves' dynamics of `elements/valve.rs`) is the run's.

pub mod laws;
pub mod sensor;
