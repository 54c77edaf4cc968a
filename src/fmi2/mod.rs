//! The FMI 2.0 Co-Simulation layer: translates between the C interface and the physics.
//!
//! `modelDescription/modelDescription.xml` is the one source of truth for the interface
//! (DESIGN.md 6); `build.rs` generates [`variables`] from it and checks it against the Rust
//! enums of [`names`] and [`crate::physics::output_names::Output`].
//!
//! - [`names`]: the parameters, inputs and trim outputs this FMU serves;
//! - [`variables`]: the generated variable table and value-reference map;
pub mod envelope;
pub mod ffi;
pub mod instance;
pub mod logger;
pub mod names;
pub mod parameters;
pub mod serialize;
pub mod start;
pub mod state_machine;
pub mod uri;
pub mod variables;
