//! The FMI 2.0 Co-Simulation layer: translates between the C interface and the physics; no
//! flight mechanics here.
//!
//! `modelDescription/modelDescription.xml` is the one source of truth for the interface
//! (DESIGN.md 6); `build.rs` generates [`variables`] from it and checks it against the Rust
//! enums of [`names`] and [`crate::physics::output_names::Output`].
//!
//! - [`ffi`]: the C entry points (pointers in, statuses out, panics caught);
//! - [`instance`]: the co-simulation slave in plain Rust, testable without FFI;
//! - [`state_machine`]: the calling sequence (states, allowed functions);
//! - [`logger`]: statuses, log categories, the message format;
//! - [`parameters`]: parameter values and their checks;
//! - [`start`]: the start point: the initialization trim or the untrimmed start;
//! - [`envelope`]: when a step is discarded;
//! - [`serialize`]: FMU states and their byte format;
//! - [`uri`]: `fmuResourceLocation` to a path;
//! - [`names`]: the parameters, inputs and trim outputs this FMU serves;
//! - [`variables`]: the generated variable table and value-reference map.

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
