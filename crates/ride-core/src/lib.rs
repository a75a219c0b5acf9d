//! ride-core: the ride-vibration model of an agricultural tractor with a mounted implement on a
//! three-point hitch, a hydropneumatic front-axle strut, a cabin on silent blocks and a seat.
//!
//! Pure Rust, no Python: bodies and kinematics ([`kinematics`], [`fourbar`]), force elements
//! ([`strut`], tyres and springs in [`model`]), configuration ([`config`]), static equilibrium
//! and equations of motion ([`model`]), integrators ([`solver`]), runs and batches ([`simulate`]).
//! docs/model.md derives the equations.

pub mod config;
pub mod fourbar;
pub mod kinematics;
pub mod linalg;
pub mod mass;
pub mod model;
pub mod outputs;
pub mod road;
pub mod simulate;
pub mod solver;
pub mod strut;
pub mod vec2;

pub const VERSION: &str = env!("CARGO_PKG_VERSION");
