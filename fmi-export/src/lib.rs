//! fmi-export: export a Rust model as an FMU (FMI 2.0 and FMI 3.0, Co-Simulation and Model
//! Exchange).
//!
//! A model implements [`core::model::FmuModel`] (variables by value reference, a step, a
//! snapshot for FMU states, optionally continuous states and directional derivatives); the
//! version-neutral [`core`] does the rest in plain Rust (calling sequence, logging, parameters,
//! FMU states and their byte format, status functions), and one macro per FMI version emits
//! the C entry points of a binary: [`export_fmi2!`] and [`export_fmi3!`].
//!
//! Each binary must export exactly its version's functions, and a cdylib exports the
//! `#[no_mangle]` functions of every crate it links, so each FMI version of a model is a cdylib
//! crate of its own whose whole source is one macro call:
//!
//! ```ignore
//! // my-model-fmi2/src/lib.rs (crate-type = ["cdylib"])
//! #![allow(non_snake_case, clippy::missing_safety_doc)]
//! fmi_export::export_fmi2!(my_model::MyModel);
//! ```
//!
//! The companion crate `fmi-export-build` reads and checks the model description in the
//! model's `build.rs` (generating its variable table, so an unserved variable does not
//! compile) and, with its feature `package`, packs the `.fmu` archive. The README of this crate
//! and `examples/` show a complete FMU.
//!
//! - [`core`]: the slave in plain Rust, generic over the model, testable without FFI;
//! - [`cabi`]: what the C ABI of both versions shares (instance boxes, FMU-state boxes, the
//!   panic guard, pointer and string conversions);
//! - [`fmi2`], [`fmi3`]: the macros of each version.

#![deny(missing_docs)]

pub mod cabi;
pub mod core;
pub mod fmi2;
pub mod fmi3;
