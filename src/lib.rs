//! rotorcraft: a nonlinear helicopter flight-mechanics model with individual-blade
//! flapping dynamics and the method of discrete rotating virtual blades.
//!
//! Conventions (Padfield): SI units and radians; body axes x forward, y right, z down;
//! NED earth axes; Euler angles 3-2-1. See `DESIGN.md` for the equations.

pub mod fmi2;
pub mod physics;

pub use physics::config::{AircraftConfig, ConfigError};
pub use physics::model::{Controls, Model, ModelError};
pub use physics::rotor::mbc::BladeMode;
