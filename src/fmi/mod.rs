//! The FMI layer: the rotorcraft model as an FMU model ([`rotorcraft`]) over the exporter crate
//! `fmi-export`, whose modules are re-exported here under their former paths:
//!
//! - [`core`]: the version-neutral co-simulation slave in plain Rust, generic over the model
//!   it serves, testable without FFI (calling sequence, parameters, logging, FMU states, Model
//!   Exchange modes);
//! - [`rotorcraft`]: the rotorcraft model as one such model (`FmuModel`);
//! - [`fmi2`], [`fmi3`], [`cabi`]: the C ABI macros (`export_fmi2!`, `export_fmi3!`) and what they
//!   share. This library invokes neither: the rotorcraft FMU's binaries are the thin cdylib
//!   crates `fmus/rotorcraft-fmi2` (FMI 2.0) and `fmi3/` (FMI 3.0), one macro call each, so that
//!   each exports exactly the functions of its standard.

pub use fmi_export::{cabi, core, fmi2, fmi3};
pub mod rotorcraft;
